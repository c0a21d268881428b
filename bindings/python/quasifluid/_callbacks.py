# SPDX-License-Identifier: GPL-3.0-or-later
"""Trampolines between Python callables and the C callback types, and Ctrl-C handling.

A trampoline is a ctypes thunk around a Python function. The handle that registered it
keeps it alive (C only holds the bare function pointer). Inside the thunk every exception,
KeyboardInterrupt and SystemExit included, is caught, stored on the handle, and the thunk
returns -1 so the C step stops at once (QF_ERR_ABORTED); the stepping call then re-raises
the stored exception with its original traceback instead of the AbortedError.

Ctrl-C: while a stepping call runs (and only then), if the process has Python's default
SIGINT handler and the call is on the main thread, a handler that merely sets a flag is
installed; every trampoline checks the flag first and returns 1 (stop cleanly, QF_STOPPED),
and the stepping call raises KeyboardInterrupt once C has returned. Raising from the signal
handler itself would be unsafe: Python runs it at the next bytecode boundary, which may be
the entry of a thunk, outside its try block, where ctypes would print and drop the
exception. A handle with no callback registered gets a read-only sentinel observer every
:data:`INTERRUPT_CHECK_EVERY` steps during long calls (advance, run, step(n) with n above
that) so that even a bare ``run()`` stops; a short call without callbacks runs no Python
code inside C, so Python's own handler raises KeyboardInterrupt right after it returns and
nothing is installed.
A host that installed its own SIGINT handler keeps it untouched.
"""
import numbers
import signal
import threading

try:  # CPython's C module: the same functions without signal.py's enum conversions (~8 us)
    from _signal import getsignal as _getsignal, signal as _setsignal
except ImportError:  # pragma: no cover - other interpreters
    from signal import getsignal as _getsignal, signal as _setsignal

from . import _structs as s

#: Steps between two interrupt checks of a handle without callbacks.
INTERRUPT_CHECK_EVERY = 1024


class _InterruptState:
    flag = False


interrupt = _InterruptState()


def _on_sigint(signum, frame):
    interrupt.flag = True


def install_sigint():
    """Installs the flag handler if allowed; returns a restore function or None."""
    if threading.current_thread() is not threading.main_thread():
        return None
    try:
        previous = _getsignal(signal.SIGINT)
    except (ValueError, OSError):
        return None
    if previous is not signal.default_int_handler:
        return None
    _setsignal(signal.SIGINT, _on_sigint)

    def restore():
        _setsignal(signal.SIGINT, previous)

    return restore


def verdict(result, what):
    """The C return value for a callback's Python result (None/0 go on, >0 stop, <0 abort)."""
    if result is None:
        return 0
    if isinstance(result, int):
        return (result > 0) - (result < 0)
    raise TypeError("%s returned %r: expected None or an int (0 continue, > 0 stop, < 0 abort)"
                    % (what, result))


class Drive:
    """The boundary conditions of the coming step, handed to a drive callback.

    ``step`` and ``time`` are read-only; ``velocity`` [m/s], ``shear_stress`` [Pa] and
    ``pressure`` [Pa] may be assigned and are written into the library's qf_drive. The object
    is valid only during the callback; afterwards any access raises RuntimeError.
    """

    __slots__ = ("_struct",)

    def __init__(self, struct):
        self._struct = struct

    def _live(self):
        if self._struct is None:
            raise RuntimeError("a Drive object is valid only during its callback")
        return self._struct

    def __repr__(self):
        if self._struct is None:
            return "<Drive (expired)>"
        return "Drive(%s)" % ", ".join("%s=%r" % (r[0], getattr(self._struct, r[0]))
                                       for r in s.DRIVE_ROWS)


def _drive_property(row):
    name, unit, doc = row[0], row[2], row[3]

    def getter(self):
        return getattr(self._live(), name)

    def setter(self, value):
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError("drive.%s = %r: must be a number in %s" % (name, value, unit))
        setattr(self._live(), name, float(value))

    writable = name in s.DRIVE_WRITABLE
    return property(getter, setter if writable else None, doc="%s [%s]" % (doc, unit))


for _row in s.DRIVE_ROWS:
    setattr(Drive, _row[0], _drive_property(_row))


def _trampoline(handle_ref, fn, what, wrap):
    def thunk(pointer, user):
        if interrupt.flag:
            return 1
        arg = None
        try:
            arg = wrap(pointer.contents)
            return verdict(fn(arg), what)
        except BaseException as exc:  # noqa: B902 - every exception must stop the C step
            handle = handle_ref()
            if handle is not None and handle._pending is None:
                handle._pending = exc
            return -1
        finally:
            if isinstance(arg, Drive):
                arg._struct = None
    return thunk


def drive_thunk(handle_ref, fn):
    """A qf_drive_fn calling ``fn(drive)`` with a mutable :class:`Drive`."""
    return s.DRIVE_FN(_trampoline(handle_ref, fn, "drive callback", Drive))


def observe_thunk(handle_ref, fn):
    """A qf_observe_fn calling ``fn(observation)`` with a frozen Observation copy."""
    return s.OBSERVE_FN(_trampoline(handle_ref, fn, "observe callback",
                                    lambda st: s.record_from(s.Observation, st)))


def _sentinel(pointer, user):
    return 1 if interrupt.flag else 0


#: The read-only observer of handles without callbacks during long calls.
SENTINEL = s.OBSERVE_FN(_sentinel)
