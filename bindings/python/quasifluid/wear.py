# SPDX-License-Identifier: GPL-3.0-or-later
"""The wear estimator (qf_wear.h): v_wear = v c (h/L)^2 from the layer depth h, host-driven
accumulation (e.g. fed from a chain observer), the Monte Carlo of the transport and the
engine duty cycle."""
import collections
import ctypes
import dataclasses
import os

from . import _arrays
from . import _structs as s
from ._handle import Handle, check_count, check_real
from ._lib import api

#: (msd [m^2], msd_stderr [m^2]) of the free random walk
MeanSquareDisplacement = collections.namedtuple("MeanSquareDisplacement", "msd stderr")
#: the liner wear profile: positions [m] and wear velocities [m/s]
WearProfile = collections.namedtuple("WearProfile", "position wear_velocity")


def _observation_struct(observation):
    """An ObservationStruct from an Observation (or a struct given as is)."""
    if isinstance(observation, s.ObservationStruct):
        return observation
    if not isinstance(observation, s.Observation):
        raise TypeError("expected a quasifluid.Observation, not %r" % (observation,))
    struct = s.ObservationStruct(struct_size=ctypes.sizeof(s.ObservationStruct))
    for field in dataclasses.fields(observation):
        setattr(struct, field.name, getattr(observation, field.name))
    return struct


class WearEstimator(Handle):
    """A wear estimator: ``WearEstimator(velocity=1.0, pressure=1e6, layer_depth_source='observed')``.

    Feed it observations of a chain (``update(obs, dt)``) or explicit inputs
    (``update_inputs``), or let it take ``step(n, dt)`` at its current inputs with an
    optional drive callback. ``observe()`` reports wear_velocity and worn_depth.
    """

    MODEL = "wear"

    def _record(self, verb, struct_cls, record_cls, *args):
        struct = struct_cls(struct_size=ctypes.sizeof(struct_cls))
        self._call(verb, *args, ctypes.byref(struct))
        return s.record_from(record_cls, struct)

    def estimate(self):
        """The closed form at the current inputs, every term (:class:`WearEstimate`)."""
        return self._record("estimate_get", s.WearEstimateStruct, s.WearEstimate)

    def evaluate(self, velocity, pressure, layer_depth=float("nan")):
        """The closed form at explicit inputs (m/s, Pa, m; NaN depth = per its source)."""
        return self._record("evaluate", s.WearEstimateStruct, s.WearEstimate,
                            check_real("velocity", velocity), check_real("pressure", pressure),
                            check_real("layer_depth", layer_depth))

    def update(self, observation, dt):
        """Integrates the worn depth over ``dt`` s at the inputs of an Observation."""
        struct = _observation_struct(observation)
        return self._stepping("update", ctypes.byref(struct), check_real("dt", dt), long=False)

    def update_inputs(self, velocity, pressure, layer_depth, dt):
        """As :meth:`update` with explicit inputs (m/s, Pa, m (NaN = per source), s)."""
        return self._stepping("update_inputs", check_real("velocity", velocity),
                              check_real("pressure", pressure),
                              check_real("layer_depth", layer_depth), check_real("dt", dt),
                              long=False)

    def step(self, n, dt):
        """Takes ``n`` updates of ``dt`` s at the current inputs (drive callback first)."""
        n = check_count("step: n", n)
        return self._stepping("step", n, check_real("dt", dt), long=n > 1024)

    def state_hash(self):
        """64-bit hash of the accumulated state (equal for equal inputs and builds)."""
        value = ctypes.c_uint64()
        self._call("state_hash", ctypes.byref(value))
        return value.value

    def reset(self):
        """Time, step and worn depth back to zero (callbacks and inputs stay)."""
        return self._call("reset")

    def accumulators(self):
        """Time, step and worn depth (:class:`WearAccumulators`)."""
        return self._record("accumulators_get", s.WearAccumulatorsStruct, s.WearAccumulators)

    def set_accumulators(self, accumulators=None, /, **fields):
        """Sets time (s), step and worn depth (m): from a :class:`WearAccumulators`, or by
        name (``set_accumulators(time=2.0, step=100, worn_depth=1e-9)``; fields not given
        keep their values). Time and worn depth must be finite and >= 0; the inputs and
        their rate stay, and updates go on from the set values."""
        if accumulators is None:
            accumulators = self.accumulators()
        elif not isinstance(accumulators, s.WearAccumulators):
            raise TypeError("set_accumulators: expected a quasifluid.WearAccumulators, not %r"
                            % (accumulators,))
        accumulators = dataclasses.replace(accumulators, **fields)
        step = check_count("set_accumulators: step", accumulators.step)
        struct = s.WearAccumulatorsStruct(
            struct_size=ctypes.sizeof(s.WearAccumulatorsStruct),
            time=check_real("set_accumulators: time", accumulators.time), step=step,
            worn_depth=check_real("set_accumulators: worn_depth", accumulators.worn_depth))
        with self._exclusive("set_accumulators"):
            return self._call("accumulators_set", ctypes.byref(struct))

    def monte_carlo(self):
        """Runs the Monte Carlo of the transport now (:class:`WearMCResult`)."""
        return self._record("monte_carlo", s.WearMCResultStruct, s.WearMCResult)

    def mc_result(self):
        """The last Monte Carlo result (the one made at creation for model=montecarlo)."""
        return self._record("mc_result_get", s.WearMCResultStruct, s.WearMCResult)

    def mc_exit_times(self, numpy=None):
        """Exit times of the last Monte Carlo, s."""
        handle = self._handle()
        count = ctypes.c_size_t()
        self._check(api.qf_wear_mc_exit_times(handle, None, 0, ctypes.byref(count)))

        def fill(pointer, capacity):
            self._check(api.qf_wear_mc_exit_times(handle, pointer, capacity,
                                                  ctypes.byref(count)))

        return _arrays.fill_doubles(count.value, fill, numpy)

    def mc_msd(self, jumps, walkers):
        """Mean square displacement of a free walk after ``jumps`` jumps (and its error)."""
        msd, err = ctypes.c_double(), ctypes.c_double()
        self._call("mc_msd", check_count("jumps", jumps), check_count("walkers", walkers),
                   ctypes.byref(msd), ctypes.byref(err))
        return MeanSquareDisplacement(msd.value, err.value)

    def set_pressure_table(self, crank_angle, gas_pressure):
        """Replaces the built-in gas pressure by a table (rad, Pa) of equal length."""
        angles, n_a, keep_a, _ = _arrays.doubles_in(crank_angle, "crank_angle")
        press, n_p, keep_p, _ = _arrays.doubles_in(gas_pressure, "gas_pressure")
        if n_a != n_p:
            raise ValueError("crank_angle has %d values, gas_pressure %d" % (n_a, n_p))
        return self._call("set_pressure_table", angles, press, n_a)

    def parse_pressure_table(self, text_value):
        """Sets the gas-pressure table from text: rows of crank angle (deg) and gas pressure
        (Pa), the format of docs/wear.md (str or bytes). A text with no rows is an error."""
        raw = text_value.encode("utf-8") if isinstance(text_value, str) else bytes(text_value)
        return self._call("parse_pressure_table", raw, len(raw))

    def read_pressure_table(self, path):
        """Sets the gas-pressure table from a text file (see :meth:`parse_pressure_table`)."""
        raw = os.fsencode(path)
        if b"\0" in raw:
            raise ValueError("read_pressure_table: the path contains a NUL character")
        return self._call("read_pressure_table", raw)

    def engine_at(self, crank_angle):
        """The ring-liner contact at one crank angle, rad (:class:`EnginePoint`)."""
        return self._record("engine_at", s.EnginePointStruct, s.EnginePoint,
                            check_real("crank_angle", crank_angle))

    def engine(self):
        """Integrates the duty cycle (:class:`EngineResult`)."""
        return self._record("engine", s.EngineResultStruct, s.EngineResult)

    def engine_profile(self, numpy=None):
        """The liner wear profile of the last :meth:`engine` call: (position, wear_velocity)."""
        handle = self._handle()
        count = ctypes.c_size_t()
        self._check(api.qf_wear_engine_profile(handle, None, None, 0, ctypes.byref(count)))

        def fill(pointers, capacity):
            self._check(api.qf_wear_engine_profile(handle, pointers[0], pointers[1], capacity,
                                                   ctypes.byref(count)))

        return WearProfile(*_arrays.fill_many(count.value, 2, fill, numpy))
