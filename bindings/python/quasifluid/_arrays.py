# SPDX-License-Identifier: GPL-3.0-or-later
"""Array results as numpy arrays when numpy is importable, else as lists.

numpy is imported lazily, on the first array a caller asks for, never at ``import
quasifluid``. The list path is forced per call (``numpy=False``) or for the process with
the environment variable ``QUASIFLUID_NO_NUMPY=1`` (read at each call, so tests can flip it).
With numpy the library copies straight into the array's memory (one copy, no list).
"""
import ctypes
import os

ENV_NO_NUMPY = "QUASIFLUID_NO_NUMPY"
_numpy = None


def numpy_module(use_numpy=None):
    """numpy, or None when the list path is asked for or numpy is missing.

    ``use_numpy``: None = automatic, False = lists, True = numpy (ImportError if missing).
    """
    global _numpy
    if use_numpy is False:
        return None
    if use_numpy is None and os.environ.get(ENV_NO_NUMPY, "") not in ("", "0"):
        return None
    if _numpy is None:
        try:
            import numpy
        except ImportError:
            if use_numpy:
                raise
            return None
        _numpy = numpy
    return _numpy


def fill_doubles(count, fill, use_numpy=None, as_bool=False):
    """Calls ``fill(pointer, capacity)`` on a buffer of ``count`` doubles and returns it."""
    np = numpy_module(use_numpy)
    if np is not None:
        array = np.empty(count, dtype=np.float64)
        fill(array.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), count)
        return array != 0.0 if as_bool else array
    buffer = (ctypes.c_double * count)()
    fill(buffer, count)
    return [v != 0.0 for v in buffer] if as_bool else list(buffer)
