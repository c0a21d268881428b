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


def fill_many(count, how_many, fill, use_numpy=None):
    """Calls ``fill(pointers, capacity)`` on ``how_many`` buffers of ``count`` doubles."""
    np = numpy_module(use_numpy)
    if np is not None:
        arrays = [np.empty(count, dtype=np.float64) for _ in range(how_many)]
        fill([a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in arrays], count)
        return arrays
    buffers = [(ctypes.c_double * count)() for _ in range(how_many)]
    fill(buffers, count)
    return [list(b) for b in buffers]


def doubles_in(values, what="values"):
    """Host data as (pointer to contiguous doubles, count, keep-alive object, shape).

    Accepts a numpy array (any shape, converted to contiguous float64 without a copy when it
    already is one) or a sequence of numbers, or a sequence of equal-length sequences (a
    map, row-major). ``shape`` is (rows, columns) with rows = 1 for a flat sequence.
    """
    np = numpy_module(None) if type(values).__module__.startswith("numpy") else None
    if np is not None:
        array = np.ascontiguousarray(values, dtype=np.float64)
        shape = array.shape if array.ndim == 2 else (1, array.size)
        return (array.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), array.size, array,
                shape)
    rows = list(values)
    if rows and not isinstance(rows[0], (int, float)) and hasattr(rows[0], "__len__"):
        width = len(rows[0])
        if any(len(r) != width for r in rows):
            raise ValueError("%s: rows of unequal length" % what)
        flat = [float(v) for r in rows for v in r]
        shape = (len(rows), width)
    else:
        flat = [float(v) for v in rows]
        shape = (1, len(flat))
    buffer = (ctypes.c_double * len(flat))(*flat)
    return buffer, len(flat), buffer, shape
