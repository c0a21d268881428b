# SPDX-License-Identifier: GPL-3.0-or-later
"""Exceptions mapped from qf_status: one class per negative status of the library.

The classes are generated at import by probing the library's stable codes (-1 ... -64)
with ``qf_status_name`` / ``qf_status_string``, so the list cannot drift from the C X-macro
list. ``QF_ERR_OUT_OF_RANGE`` becomes ``OutOfRangeError`` (acronyms stay capitals:
``ABIMismatchError``; a name that would shadow a builtin gets a ``Qf`` prefix:
``QfIOError``). Every class derives from :class:`Error`, and where Python has a natural
counterpart also from it (``OutOfRangeError`` is a ``ValueError``, ``WrongTypeError`` a
``TypeError``, ``OutOfMemoryError`` a ``MemoryError``, ``QfIOError`` an ``OSError``), so
ordinary ``except ValueError`` code works.

Positive statuses are not errors: ``QF_STOPPED`` (a callback asked to stop) is returned by
the stepping calls as :data:`Status.STOPPED`.
"""
import builtins
import enum

from ._api import text
from ._lib import api

#: The probed range: the C list reserves these codes; new ones get a class automatically.
PROBED_CODES = range(-1, -65, -1)
_ACRONYMS = {"IO", "ABI", "ODE", "RNG", "PSD", "MCA", "CSV", "JSON"}
_EXTRA_BASES = {
    "QF_ERR_INVALID_ARGUMENT": ValueError,
    "QF_ERR_NULL_ARGUMENT": ValueError,
    "QF_ERR_UNKNOWN_PARAMETER": ValueError,
    "QF_ERR_OUT_OF_RANGE": ValueError,
    "QF_ERR_WRONG_TYPE": TypeError,
    "QF_ERR_OUT_OF_MEMORY": MemoryError,
    "QF_ERR_IO": OSError,
    "QF_ERR_FORMAT": ValueError,
}


class Error(Exception):
    """A libquasifluid call failed.

    Attributes: ``status`` (the negative qf_status code), ``name`` ("QF_ERR_OUT_OF_RANGE"),
    ``description`` (qf_status_string) and ``message`` (the handle's or config's last error
    message, naming the parameter, its value and the bound; may be "").
    """

    status = None
    name = None
    description = None

    def __init__(self, message="", status=None):
        if status is not None and status != type(self).status:
            self.status = status
            self.name = text(api.qf_status_name(status)) or "status %d" % status
            self.description = text(api.qf_status_string(status))
        self.message = message
        super().__init__(message)

    def __str__(self):
        return "%s: %s" % (self.name, self.message or self.description)


def _class_name(status_name):
    words = status_name[len("QF_ERR_"):].split("_")
    name = "".join(w if w in _ACRONYMS else w.capitalize() for w in words) + "Error"
    return "Qf" + name if hasattr(builtins, name) else name


def _make_classes():
    classes = {}
    for code in PROBED_CODES:
        status_name = text(api.qf_status_name(code))
        if not status_name:
            continue
        bases = (Error,) + ((_EXTRA_BASES[status_name],) if status_name in _EXTRA_BASES else ())
        cls = type(_class_name(status_name), bases, {
            "status": code,
            "name": status_name,
            "description": text(api.qf_status_string(code)),
            "__doc__": "%s (%d): %s." % (status_name, code, text(api.qf_status_string(code))),
            "__module__": __name__,
        })
        classes[code] = cls
    return classes


#: negative status code -> exception class
BY_STATUS = _make_classes()
globals().update({cls.__name__: cls for cls in BY_STATUS.values()})
#: the class names, for ``from quasifluid.errors import *``
__all__ = ["Error", "Status", "ClosedError", "error_for", "check", "BY_STATUS"] + sorted(
    cls.__name__ for cls in BY_STATUS.values())

#: The non-negative statuses (QF_OK, QF_STOPPED ...), probed the same way.
Status = enum.IntEnum("Status", {
    text(api.qf_status_name(code))[len("QF_"):]: code
    for code in range(0, 65) if api.qf_status_name(code)
}, module=__name__)


class ClosedError(ValueError):
    """An operation on a handle after close() (like I/O on a closed file)."""


def error_for(status, message=""):
    """The exception for a negative status (an :class:`Error` for a code not probed)."""
    cls = BY_STATUS.get(status)
    return cls(message) if cls is not None else Error(message, status=status)


def check(status, message_fn=None):
    """Returns Status(status) for status >= 0; raises the mapped exception otherwise.

    ``message_fn()`` is called only on failure and gives the handle's last error message.
    """
    if status >= 0:
        try:
            return Status(status)
        except ValueError:
            return status
    raise error_for(status, message_fn() if message_fn is not None else "")
