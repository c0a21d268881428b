# SPDX-License-Identifier: GPL-3.0-or-later
"""Rough surfaces (qf_surface.h): self-affine generation from a PSD model, the PSD and
statistics of the handle's or any host's heights, power-law fits, plain-text profiles and
maps, and the stochastic evolution driven by the layer transport."""
import collections
import ctypes
import math
import os

from . import _arrays
from . import _params
from . import _structs as s
from . import errors
from ._api import text
from ._handle import SteppingHandle, check_count, check_real
from ._lib import api

#: a PSD: wave vectors q [1/m], C(q) [m^3 or m^4], modes per bin
PSD = collections.namedtuple("PSD", "q c modes")
#: heights read from text: row-major heights [m], nx, ny, length_x, length_y [m]
SurfaceData = collections.namedtuple("SurfaceData", "heights nx ny length_x length_y")
_WINDOWS = {"none": 0, "hann": 1}


def _message_call(fn, *args):
    """Calls a function taking (..., char *message, size_t size) last; raises with it."""
    message = ctypes.create_string_buffer(s.ERROR_MESSAGE_SIZE)
    return errors.check(fn(*args, message, len(message)), lambda: text(message.value))


def _shaped(flat, nx, ny, use_numpy):
    """Row-major heights as a 1-D (profile) or ny x nx (map) array / list of rows."""
    np = _arrays.numpy_module(use_numpy)
    if np is not None:
        array = np.asarray(flat, dtype=np.float64)
        return array if ny == 1 else array.reshape(ny, nx)
    flat = list(flat)
    return flat if ny == 1 else [flat[i * nx:(i + 1) * nx] for i in range(ny)]


def _window(window):
    if isinstance(window, str):
        try:
            return _WINDOWS[window]
        except KeyError:
            raise errors.error_for(-4, "window = %r: must be one of %s"
                                   % (window, "|".join(_WINDOWS))) from None
    return check_count("window", window)


def _psd_out(count_fn, fill_fn, use_numpy):
    count = ctypes.c_size_t()
    count_fn(ctypes.byref(count))
    q, c, modes = _arrays.fill_many(count.value, 3, lambda p, n: fill_fn(p, n, ctypes.byref(
        count)), use_numpy)
    return PSD(q, c, modes)


class Surface(SteppingHandle):
    """A periodic rough surface: ``Surface(dimension=1, points=1024, hurst=0.8)``.

    ``heights()`` and ``psd()`` read it, ``step``/``advance``/``run`` evolve it (the drive
    callback's velocity and layer depth feed the transport), ``stats()`` summarises it.
    """

    MODEL = "surface"

    # -- the handle's surface ---------------------------------------------------------------
    def generate(self):
        """Draws a new realisation of the PSD model (time is kept)."""
        return self._call("generate")

    def reset(self):
        """Back to the initial state (new realisation or flat), time and step 0."""
        return self._call("reset")

    def shape(self):
        """(nx, ny): points per side; ny = 1 for a profile."""
        nx, ny = ctypes.c_size_t(), ctypes.c_size_t()
        self._call("shape", ctypes.byref(nx), ctypes.byref(ny))
        return nx.value, ny.value

    def heights(self, numpy=None):
        """The heights, m: 1-D for a profile, ny x nx (row-major) for a map."""
        handle = self._handle()
        nx, ny = self.shape()
        count = ctypes.c_size_t()
        self._check(api.qf_surface_copy_heights(handle, None, 0, ctypes.byref(count)))

        def fill(pointer, capacity):
            self._check(api.qf_surface_copy_heights(handle, pointer, capacity,
                                                    ctypes.byref(count)))

        flat = _arrays.fill_doubles(count.value, fill, numpy)
        return _shaped(flat, nx, ny, numpy)

    def set_heights(self, heights):
        """Replaces the heights (nx*ny finite values, m; flat or rows, numpy or lists)."""
        pointer, count, keep, _ = _arrays.doubles_in(heights, "heights")
        return self._call("set_heights", pointer, count)

    def psd(self, numpy=None):
        """The PSD of the current surface with the configured window and bins."""
        handle = self._handle()
        return _psd_out(
            lambda count: self._check(api.qf_surface_copy_psd(handle, None, None, None, 0,
                                                              count)),
            lambda p, n, count: self._check(api.qf_surface_copy_psd(handle, p[0], p[1], p[2],
                                                                    n, count)),
            numpy)

    def stats(self):
        """Statistics of the current surface (:class:`SurfaceStats`)."""
        struct = s.SurfaceStatsStruct(struct_size=ctypes.sizeof(s.SurfaceStatsStruct))
        self._call("stats_get", ctypes.byref(struct))
        return s.record_from(s.SurfaceStats, struct)

    def transport_coefficient(self):
        """D of the coming step (m^2/s for order 2, m^4/s for order 4)."""
        value = ctypes.c_double()
        self._call("transport_coefficient", ctypes.byref(value))
        return value.value

    def write_file(self, path):
        """Writes the surface as text (the format :meth:`read_file` reads)."""
        return self._call("write_file", _params.c_text("path", os.fsencode(path)))

    # -- without a handle -------------------------------------------------------------------
    @classmethod
    def model_psd(cls, q, config=None, numpy=None, **params):
        """The PSD model C(q) of a configuration at wave vectors q, 1/m."""
        cfg = _params.Config(cls.MODEL, config, **params)
        pointer, count, keep, _ = _arrays.doubles_in(q, "q")

        def fill(out, capacity):
            errors.check(api.qf_surface_model_psd(cfg.buffer, pointer, count, out),
                         cfg.last_error)

        return _arrays.fill_doubles(count, fill, numpy)

    @staticmethod
    def analyse_psd(heights, length_x, length_y=math.nan, window="none", bins=0, numpy=None):
        """The PSD of host heights (1-D sequence = profile, rows/2-D array = map)."""
        z, count, keep, (ny, nx) = _arrays.doubles_in(heights, "heights")
        args = (z, nx, ny, check_real("length_x", length_x), check_real("length_y", length_y),
                _window(window), check_count("bins", bins))
        message = ctypes.create_string_buffer(s.ERROR_MESSAGE_SIZE)

        def run(q, c, modes, capacity, out_count):
            errors.check(api.qf_surface_analyse_psd(*args, q, c, modes, capacity, out_count,
                                                    message, len(message)),
                         lambda: text(message.value))

        return _psd_out(lambda count: run(None, None, None, 0, count),
                        lambda p, n, count: run(p[0], p[1], p[2], n, count), numpy)

    @staticmethod
    def analyse_stats(heights, length_x, length_y=math.nan):
        """Statistics of host heights (:class:`SurfaceStats`)."""
        z, count, keep, (ny, nx) = _arrays.doubles_in(heights, "heights")
        struct = s.SurfaceStatsStruct(struct_size=ctypes.sizeof(s.SurfaceStatsStruct))
        _message_call(api.qf_surface_analyse_stats, z, nx, ny,
                      check_real("length_x", length_x), check_real("length_y", length_y),
                      ctypes.byref(struct))
        return s.record_from(s.SurfaceStats, struct)

    @staticmethod
    def fit_psd(q, c, q_min, q_max, dimension=1):
        """Power-law fit C = prefactor q^slope over [q_min, q_max] (:class:`SurfaceFit`)."""
        qp, nq, keep_q, _ = _arrays.doubles_in(q, "q")
        cp, nc, keep_c, _ = _arrays.doubles_in(c, "c")
        if nq != nc:
            raise ValueError("q has %d values, c %d" % (nq, nc))
        struct = s.SurfaceFitStruct(struct_size=ctypes.sizeof(s.SurfaceFitStruct))
        _message_call(api.qf_surface_fit_psd, qp, cp, nq, check_real("q_min", q_min),
                      check_real("q_max", q_max), check_count("dimension", dimension),
                      ctypes.byref(struct))
        return s.record_from(s.SurfaceFit, struct)

    @staticmethod
    def _data(call, numpy):
        data = s.SurfaceDataStruct(struct_size=ctypes.sizeof(s.SurfaceDataStruct))
        call(ctypes.byref(data))
        try:
            count = data.nx * data.ny
            flat = _arrays.fill_doubles(
                count, lambda out, n: ctypes.memmove(out, data.heights, n * 8), numpy)
            return SurfaceData(_shaped(flat, data.nx, data.ny, numpy), data.nx, data.ny,
                               data.length_x, data.length_y)
        finally:
            api.qf_surface_data_free(ctypes.byref(data))

    @classmethod
    def parse_text(cls, text_value, dimension=1, numpy=None):
        """Heights from text: profile lines "x z" (dimension 1) or rows of a map (2)."""
        raw = text_value.encode("utf-8") if isinstance(text_value, str) else bytes(text_value)
        return cls._data(lambda data: _message_call(
            api.qf_surface_parse_text, raw, len(raw), check_count("dimension", dimension),
            data), numpy)

    @classmethod
    def read_file(cls, path, dimension=1, numpy=None):
        """Heights from a text file (see :meth:`parse_text`)."""
        return cls._data(lambda data: _message_call(
            api.qf_surface_read_file, _params.c_text("path", os.fsencode(path)),
            check_count("dimension", dimension),
            data), numpy)
