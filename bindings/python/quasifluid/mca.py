# SPDX-License-Identifier: GPL-3.0-or-later
"""The 2-D movable cellular automata domain (qf_mca.h), §2 of Popov & Psakhie (2006):
hexagonally packed automata linked by the many-body elastic law, with the friction set-up
(fixed base, driven rigid top row) or a doubly periodic block for elastic checks."""
import collections
import ctypes

from . import _arrays
from . import _params
from . import _structs as s
from . import errors
from ._handle import SteppingHandle, check_count, check_real
from ._lib import api

#: Stability limits of velocity Verlet, s: elastic 2/omega_max and viscous 0.25 rho d^2/eta
StableDt = collections.namedtuple("StableDt", "elastic viscous")
#: The linked pairs: automata i, j (ints), sigma_n [Pa], tau [Pa], u_t [m], one entry each
PairStates = collections.namedtuple("PairStates", "i j sigma_n tau u_t")
#: Block-averaged homogenised stress over the mobile automata, Pa
MeanStress = collections.namedtuple("MeanStress", "sxx syy sxy")
#: The profiles of the readout window (qf_mca_profile_kind), by name
PROFILES = {"depth": 0, "velocity": 1, "mixing": 2, "plastic_strain": 3, "kinetic_energy": 4,
            "break_rate": 5, "weld_rate": 6, "occupancy": 7, "row_displacement": 8}
#: qf_mca_body values of body_ids(), by name
BODIES = {"top": 0, "upper": 1, "lower": 2, "base": 3}


class MCADomain(SteppingHandle):
    """An MCA domain: ``MCADomain(columns=20, rows=10, boundary='periodic')``.

    Automata of diameter d in hexagonal packing, SI units throughout. ``step(n)`` and
    ``advance(seconds)`` integrate (there is no configured duration, so no ``run``);
    ``apply_strain(exx, eyy)`` deforms a periodic block quasi-statically; the arrays
    (``positions``, ``velocities``, ``angles``, ``omegas``, ``stress``, ``body_ids``,
    ``origin_rows``, ``pairs``, ``velocity_profile``, ``plastic_strain``, ``stress_zz``,
    ``pair_breaks``, ``pair_welds``) are copies. ``plasticity='radial_return'`` makes the
    automata elastic-plastic (the von Mises return of each automaton), ``plasticity='pair'``
    makes each linked pair a bar on the same uniaxial curve, ``pair_switching=1`` lets pairs
    break and weld. The drive callback may set ``d.velocity`` and ``d.pressure`` of the rigid
    top row (friction boundary).
    """

    MODEL = "mca"
    #: name -> (qf_mca_array value, values per entry, integer-valued)
    ARRAYS = {
        "positions": (0, 2, False),
        "velocities": (1, 2, False),
        "angles": (2, 1, False),
        "omegas": (3, 1, False),
        "stress": (4, 3, False),
        "body_ids": (5, 1, True),
        "origin_rows": (6, 1, True),
        "pairs": (7, 5, False),
        "velocity_profile": (8, 1, False),
        "plastic_strain": (9, 1, False),
        "stress_zz": (10, 1, False),
        "pair_breaks": (11, 1, True),
        "pair_welds": (12, 1, True),
    }

    # -- without a handle -------------------------------------------------------------------
    @classmethod
    def stable_dt(cls, config=None, /, **params):
        """Stability limits of velocity Verlet for a configuration: :class:`StableDt`."""
        cfg = _params.Config(cls.MODEL, config, **params)
        elastic, viscous = ctypes.c_double(), ctypes.c_double()
        errors.check(api.qf_mca_stable_dt(cfg.buffer, ctypes.byref(elastic),
                                          ctypes.byref(viscous)), cfg.last_error)
        return StableDt(elastic.value, viscous.value)

    @classmethod
    def strength_grade_config(cls, sigma_y2, config=None, /, **params):
        """A :class:`quasifluid.Config` with the Table 1 strength grade ``sigma_y2`` [Pa].

        The preset sets yield_stress = sigma_y2, elastic_limit = 0.6375 sigma_y2 and
        ultimate_strength = 1.15 sigma_y2 (qf_mca_config_set_strength_grade); ``params``
        are applied afterwards, so they may override any of the three.
        """
        cfg = _params.Config(cls.MODEL, config)
        set_strength_grade(cfg, sigma_y2)
        for name, value in params.items():
            cfg.set(name, value)
        return cfg

    # -- the handle -------------------------------------------------------------------------
    def run(self):
        """Not available: an MCA domain has no configured duration (use step or advance)."""
        self._handle()
        raise errors.error_for(-16, "MCADomain.run: the mca model has no configured duration; "
                               "use step(n) or advance(seconds)")

    def apply_strain(self, exx, eyy=0.0):
        """Deforms a ``periodic`` block affinely by the normal strains exx, eyy (|e| <= 0.1).

        Positions, box lengths and the pair tangential displacements follow; velocities are
        kept. NotSupportedError for the friction boundary, BusyError from a callback.
        """
        return self._call("apply_strain", check_real("apply_strain: exx", exx),
                          check_real("apply_strain: eyy", eyy))

    #: qf_mca_load_path values of load_increment(), by name
    LOAD_PATHS = {"uniaxial": 0, "pure_shear": 1}

    def load_increment(self, strain, path="uniaxial"):
        """One quasi-static loading increment of a ``periodic`` block (|strain| <= 0.1).

        ``path='uniaxial'``: stretch 1 + strain in x, then sigma_yy relaxed to zero by lateral
        corrections; ``'pure_shear'``: stretches 1 + strain and 1/(1 + strain) (area kept).
        Read the result with :meth:`load_state`.
        """
        if path not in self.LOAD_PATHS:
            raise ValueError("load_increment: path = %r: must be one of %s"
                             % (path, ", ".join(self.LOAD_PATHS)))
        return self._call("load_increment", self.LOAD_PATHS[path],
                          check_real("load_increment: strain", strain))

    def load_state(self):
        """The block's homogenised strain, stress (as the return sees it), von Mises stress
        and equivalent plastic strain (:class:`quasifluid.MCALoadState`)."""
        struct = s.MCALoadStateStruct(struct_size=ctypes.sizeof(s.MCALoadStateStruct))
        self._call("load_state_get", ctypes.byref(struct))
        return s.record_from(s.MCALoadState, struct)

    def mean_stress(self):
        """Block-averaged homogenised stress (sxx, syy, sxy) of the mobile automata, Pa."""
        out = (ctypes.c_double * 3)()
        self._call("mean_stress", out)
        return MeanStress(*out)

    def energy(self):
        """Kinetic and elastic energy and the momentum (:class:`quasifluid.MCAEnergy`)."""
        struct = s.MCAEnergyStruct(struct_size=ctypes.sizeof(s.MCAEnergyStruct))
        self._call("energy_get", ctypes.byref(struct))
        return s.record_from(s.MCAEnergy, struct)

    def stats(self):
        """Work counters (:class:`quasifluid.MCAStats`)."""
        struct = s.MCAStatsStruct(struct_size=ctypes.sizeof(s.MCAStatsStruct))
        self._call("stats_get", ctypes.byref(struct))
        return s.record_from(s.MCAStats, struct)

    def array(self, name, numpy=None):
        """A copy of the array ``name`` (see :data:`ARRAYS`).

        With numpy: float64 arrays, shape (n, width) for the arrays of several values per
        entry (positions, velocities: 2; stress: 3; pairs: 5) and (n,) otherwise;
        ``body_ids`` and ``origin_rows`` as int64. Without numpy: lists (of lists for the
        wide arrays; ints for the integer-valued ones). ``numpy`` as for the chain.
        """
        try:
            which, width, integral = self.ARRAYS[name]
        except KeyError:
            raise errors.error_for(-1, "unknown mca array %r (one of %s)"
                                   % (name, ", ".join(self.ARRAYS))) from None
        handle = self._handle()
        count = ctypes.c_size_t()
        self._check(api.qf_mca_copy_array(handle, which, None, 0, ctypes.byref(count)))

        def fill(pointer, capacity):
            self._check(api.qf_mca_copy_array(handle, which, pointer, capacity,
                                              ctypes.byref(count)))

        flat = _arrays.fill_doubles(count.value, fill, numpy)
        if isinstance(flat, list):
            if integral:
                flat = [int(v) for v in flat]
            return flat if width == 1 else [flat[k:k + width]
                                            for k in range(0, len(flat), width)]
        if integral:
            flat = flat.astype("int64")
        return flat if width == 1 else flat.reshape(-1, width)

    #: the arrays :meth:`set_array` takes
    SETTABLE = ("positions", "velocities", "angles", "omegas")

    def set_array(self, name, values):
        """Sets the array ``name`` (one of :data:`SETTABLE`) of all automata from the host,
        in the layout :meth:`array` gives: (n, 2) or 2n values for positions (m) and
        velocities (m/s), n for angles (rad) and omegas (rad/s); numpy or sequences.

        The entries of the rigid top and base rows must hold their current values; bad
        values raise (naming the array, the index, the value and the bound) and change
        nothing. The forces and contacts follow the set state; time, step and the pairs'
        history go on (docs/checkpoint.md).
        """
        if name not in self.SETTABLE:
            raise errors.error_for(-1, "set_array: %r cannot be set (one of %s)"
                                   % (name, ", ".join(self.SETTABLE)))
        pointer, count, keep, _ = _arrays.doubles_in(values, name)
        with self._exclusive("set_array"):
            return self._call("set_array", self.ARRAYS[name][0], pointer, count)

    def set_positions(self, values):
        """(x, y) of every automaton, unwrapped, m (see :meth:`set_array`)."""
        return self.set_array("positions", values)

    def set_velocities(self, values):
        """(vx, vy) of every automaton, m/s (see :meth:`set_array`)."""
        return self.set_array("velocities", values)

    def set_angles(self, values):
        """Rotation angle of every automaton, rad (see :meth:`set_array`)."""
        return self.set_array("angles", values)

    def set_omegas(self, values):
        """Angular velocity of every automaton, rad/s (see :meth:`set_array`)."""
        return self.set_array("omegas", values)

    def positions(self, numpy=None):
        """(x, y) per automaton, unwrapped, m: shape (n, 2)."""
        return self.array("positions", numpy)

    def velocities(self, numpy=None):
        """(vx, vy) per automaton, m/s: shape (n, 2)."""
        return self.array("velocities", numpy)

    def angles(self, numpy=None):
        """Rotation angle per automaton, rad."""
        return self.array("angles", numpy)

    def omegas(self, numpy=None):
        """Angular velocity per automaton, rad/s."""
        return self.array("omegas", numpy)

    def stress(self, numpy=None):
        """Homogenised (sxx, syy, sxy) per automaton, Pa: shape (n, 3)."""
        return self.array("stress", numpy)

    def body_ids(self, numpy=None):
        """The body of each automaton (values of :data:`BODIES`: top 0, upper 1, lower 2,
        base 3)."""
        return self.array("body_ids", numpy)

    def origin_rows(self, numpy=None):
        """The initial row index of each automaton."""
        return self.array("origin_rows", numpy)

    def pairs(self, numpy=None):
        """The linked pairs as :class:`PairStates` of columns (i, j, sigma_n, tau, u_t)."""
        table = self.array("pairs", numpy)
        if isinstance(table, list):
            columns = [list(c) for c in zip(*table)] if table else [[] for _ in range(5)]
            columns[0] = [int(v) for v in columns[0]]
            columns[1] = [int(v) for v in columns[1]]
            return PairStates(*columns)
        return PairStates(table[:, 0].astype("int64"), table[:, 1].astype("int64"),
                          table[:, 2].copy(), table[:, 3].copy(), table[:, 4].copy())

    def velocity_profile(self, numpy=None):
        """x-averaged vx in bins one row high (``rows`` values, NaN for empty bins), m/s."""
        return self.array("velocity_profile", numpy)

    def plastic_strain(self, numpy=None):
        """Equivalent (von Mises) plastic strain per automaton (0 without plasticity)."""
        return self.array("plastic_strain", numpy)

    def stress_zz(self, numpy=None):
        """Out-of-plane stress sigma_zz per automaton (plane strain), Pa."""
        return self.array("stress_zz", numpy)

    def pair_breaks(self, numpy=None):
        """Break events of each automaton's pairs since creation (pair_switching; else 0)."""
        return self.array("pair_breaks", numpy)

    def pair_welds(self, numpy=None):
        """Weld events of each automaton's pairs since creation (pair_switching; else 0)."""
        return self.array("pair_welds", numpy)

    # -- the readout window (friction boundary) ---------------------------------------------
    def readouts_start(self, every_n_steps):
        """Opens the readout window: the domain is sampled after every step whose number is a
        multiple of ``every_n_steps`` (>= 1) as it runs (a window already open is discarded).
        NotSupportedError for the periodic boundary."""
        return self._call("readouts_start", check_count("readouts_start: every_n_steps",
                                                        every_n_steps))

    def readouts_stop(self):
        """Closes the readout window."""
        return self._call("readouts_stop")

    def readouts(self):
        """The steady readouts (:class:`quasifluid.MCAReadouts`): the start of the steady
        state (MSER-5), the friction coefficient and shear stress with their block errors,
        the two layer thicknesses; NaN where they cannot be had, and ``reason`` says why
        (empty when nothing is missing)."""
        struct = s.MCAReadoutsStruct(struct_size=ctypes.sizeof(s.MCAReadoutsStruct))
        self._call("readouts_get", ctypes.byref(struct))
        return s.record_from(s.MCAReadouts, struct)

    def profile(self, name, numpy=None):
        """A profile of the readout window's steady part (see :data:`PROFILES`): one value per
        bin one row high from the base up (``row_displacement``: per initial row); NaN
        without a steady part, except ``depth``. numpy as for :meth:`array`."""
        try:
            which = PROFILES[name]
        except KeyError:
            raise errors.error_for(-1, "unknown mca profile %r (one of %s)"
                                   % (name, ", ".join(PROFILES))) from None
        handle = self._handle()
        count = ctypes.c_size_t()
        self._check(api.qf_mca_profile_copy(handle, which, None, 0, ctypes.byref(count)))

        def fill(pointer, capacity):
            self._check(api.qf_mca_profile_copy(handle, which, pointer, capacity,
                                                ctypes.byref(count)))

        return _arrays.fill_doubles(count.value, fill, numpy)

    def profiles(self, numpy=None):
        """Every profile of :data:`PROFILES` by name (a dict)."""
        return {name: self.profile(name, numpy) for name in PROFILES}


def set_strength_grade(config, sigma_y2):
    """Applies the Table 1 strength-grade preset to an mca :class:`quasifluid.Config`.

    ``sigma_y2`` in Pa, finite and > 0; on a bad value the config is unchanged and the
    exception carries the library's message.
    """
    if not isinstance(config, _params.Config) or config.model != MCADomain.MODEL:
        raise TypeError("config must be an mca Config, not %r" % (config,))
    return config._check(api.qf_mca_config_set_strength_grade(
        config.buffer, check_real("strength grade sigma_y2 (Pa)", sigma_y2)))


def set_preset(config, name):
    """Applies a named friction scene ("fig2" or "soft", qf_mca_config_set_preset) to an mca
    :class:`quasifluid.Config`; on an unknown name the config is unchanged and the exception
    carries the library's message."""
    if not isinstance(config, _params.Config) or config.model != MCADomain.MODEL:
        raise TypeError("config must be an mca Config, not %r" % (config,))
    if not isinstance(name, str):
        raise TypeError("preset name must be a str, not %r" % (name,))
    return config._check(api.qf_mca_config_set_preset(config.buffer, name.encode()))
