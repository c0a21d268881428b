# SPDX-License-Identifier: GPL-3.0-or-later
"""The multi-layer Tomlinson-sheet chain (qf_chain.h), eq. (2) of Popov & Psakhie (2006)."""
import collections
import ctypes

from . import _arrays
from . import _params
from . import _structs as s
from . import errors
from ._handle import SteppingHandle
from ._lib import api

#: (total, top_contiguous): sliding interfaces over the averaging window
SlidingInterfaces = collections.namedtuple("SlidingInterfaces", "total top_contiguous")


class Chain(SteppingHandle):
    """A sheet chain: ``Chain(layers=60, damping=0.1, integrator='rk4')``.

    Sheets 0 (top) ... N = ``layers`` above a rigid base; all quantities per unit area, SI.
    Use as a context manager or call :meth:`close`. ``config`` may be a
    :class:`quasifluid.Config` of the chain or a dict; keyword arguments override it.
    """

    MODEL = "chain"
    #: name -> qf_chain_array value (sheets 0..N, or interfaces 0..N)
    ARRAYS = {
        "positions": 0,
        "velocities": 1,
        "mean_velocities": 2,
        "mean_slip_rates": 3,
        "sliding": 4,
    }

    @classmethod
    def stable_dt(cls, config=None, /, **params):
        """Largest stable fixed step of the configured integrator, s (inf when adaptive)."""
        cfg = _params.Config(cls.MODEL, config, **params)
        value = ctypes.c_double()
        errors.check(api.qf_chain_stable_dt(cfg.buffer, ctypes.byref(value)), cfg.last_error)
        return value.value

    def array(self, name, numpy=None):
        """A copy of the array ``name`` (see :data:`ARRAYS`): numpy array or list.

        ``numpy``: None = numpy when importable (unless QUASIFLUID_NO_NUMPY=1), False = list.
        ``sliding`` is boolean; the others are floats in SI units.
        """
        try:
            which = self.ARRAYS[name]
        except KeyError:
            raise errors.error_for(-1, "unknown chain array %r (one of %s)"
                                   % (name, ", ".join(self.ARRAYS))) from None
        handle = self._handle()
        count = ctypes.c_size_t()
        self._check(api.qf_chain_copy_array(handle, which, None, 0, ctypes.byref(count)))

        def fill(pointer, capacity):
            self._check(api.qf_chain_copy_array(handle, which, pointer, capacity,
                                                ctypes.byref(count)))

        return _arrays.fill_doubles(count.value, fill, numpy, as_bool=(name == "sliding"))

    #: the arrays a host can set (qf_chain_set_array)
    SETTABLE = ("positions", "velocities")

    def set_array(self, name, values):
        """Sets ``positions`` (m) or ``velocities`` (m/s) of sheets 0..N from the host: N + 1
        finite values, numpy or a sequence (another program's exact start, for example). In
        the velocity drive the top sheet's velocity must be the one the drive prescribes now.
        Bad values raise (naming the value) and change nothing; time, step and the ledgers
        go on, the averaging window starts again (docs/checkpoint.md).
        """
        if name not in self.SETTABLE:
            raise errors.error_for(-1, "set_array: %r cannot be set (one of %s)"
                                   % (name, ", ".join(self.SETTABLE)))
        pointer, count, keep, _ = _arrays.doubles_in(values, name)
        with self._exclusive("set_array"):
            return self._call("set_array", self.ARRAYS[name], pointer, count)

    def set_positions(self, values):
        """x_n of sheets 0..N, m (see :meth:`set_array`)."""
        return self.set_array("positions", values)

    def set_velocities(self, values):
        """x_n' of sheets 0..N, m/s (see :meth:`set_array`)."""
        return self.set_array("velocities", values)

    def positions(self, numpy=None):
        """x_n of sheets 0..N, m."""
        return self.array("positions", numpy)

    def velocities(self, numpy=None):
        """x_n' of sheets 0..N, m/s."""
        return self.array("velocities", numpy)

    def mean_velocities(self, numpy=None):
        """Window-averaged velocity of sheets 0..N, m/s."""
        return self.array("mean_velocities", numpy)

    def mean_slip_rates(self, numpy=None):
        """Window-averaged slip rate of interfaces 0..N, m/s."""
        return self.array("mean_slip_rates", numpy)

    def sliding(self, numpy=None):
        """True where interface 0..N slid over the averaging window."""
        return self.array("sliding", numpy)

    def sliding_interfaces(self):
        """Sliding interfaces over the window: ``(total, top_contiguous)``."""
        total, top = ctypes.c_uint64(), ctypes.c_uint64()
        self._call("sliding_interfaces", ctypes.byref(total), ctypes.byref(top))
        return SlidingInterfaces(total.value, top.value)

    def layer(self):
        """Where the chain slides, as a frozen :class:`quasifluid.ChainLayer`: the sliding
        interfaces in all and from the top, and the layer depth, the surface layer depth and
        the moving depth (m) that they and the mean velocity profile give."""
        struct = s.ChainLayerStruct(struct_size=ctypes.sizeof(s.ChainLayerStruct))
        self._call("layer_get", ctypes.byref(struct))
        return s.record_from(s.ChainLayer, struct)

    def stats(self):
        """Work counters of the integrator as a frozen :class:`quasifluid.ChainStats`."""
        struct = s.ChainStatsStruct(struct_size=ctypes.sizeof(s.ChainStatsStruct))
        self._call("stats_get", ctypes.byref(struct))
        return s.record_from(s.ChainStats, struct)
