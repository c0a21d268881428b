# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter tables and opaque config buffers, shared by every model.

Python never mirrors a config struct: a config is a buffer of ``qf_<model>_config_size()``
bytes, filled with the defaults by ``qf_<model>_config_init_sized`` and changed by name
(``qf_<model>_config_set`` / ``_set_string``), so the names, units, bounds and docs are the
library's own table and an appended C field needs no change here.

Values: a ``str`` goes to ``_config_set_string`` (a choice by name, a number in decimal,
"auto" = NaN where allowed); an ``int`` or ``float`` (or any ``numbers.Real``, numpy
scalars included) goes to ``_config_set`` as a double. Anything else (None, bool, lists)
raises :class:`~quasifluid.errors.WrongTypeError` naming the parameter, before the library
is called, because C has no way to receive it; an int that a double cannot hold exactly
raises OutOfRangeError rather than being rounded. Every other check is the library's.
"""
import ctypes
import dataclasses
import math
import numbers

from . import _structs as s
from . import errors
from ._api import text
from ._lib import api

_KINDS = {s.PARAM_REAL: "real", s.PARAM_INTEGER: "integer", s.PARAM_CHOICE: "choice"}


@dataclasses.dataclass(frozen=True)
class Parameter:
    """One row of a model's parameter table (from ``qf_<model>_param_info``)."""

    name: str
    unit: str
    doc: str
    kind: str  #: "real", "integer" or "choice"
    default: object  #: float, int, or the name of the default choice; NaN = automatic
    lower: float
    upper: float
    lower_inclusive: bool
    upper_inclusive: bool
    nan_is_auto: bool  #: NaN (or "auto") selects the documented automatic value
    choices: tuple  #: names of a choice parameter, else ()

    def describe(self):
        """One line: name, unit, bounds, default and doc."""
        if self.kind == "choice":
            rng = "one of " + "|".join(self.choices)
        else:
            rng = "%s%g, %g%s" % ("[" if self.lower_inclusive else "(", self.lower, self.upper,
                                  "]" if self.upper_inclusive else ")")
        unit = " [%s]" % self.unit if self.unit and self.unit != "1" else ""
        auto = " (NaN/'auto' = automatic)" if self.nan_is_auto else ""
        return "%s%s: %s; %s, default %s%s" % (self.name, unit, self.doc, rng, self.default, auto)


def _parameter(info):
    kind = _KINDS.get(info.kind, str(info.kind))
    choices = tuple(text(info.choices).split("|")) if info.choices else ()
    default = info.default_value
    if kind == "choice":
        default = choices[int(default)]
    elif kind == "integer":
        default = int(default)
    return Parameter(
        name=text(info.name), unit=text(info.unit), doc=text(info.doc), kind=kind,
        default=default, lower=info.lower, upper=info.upper,
        lower_inclusive=bool(info.flags & s.PARAM_LOWER_INCLUSIVE),
        upper_inclusive=bool(info.flags & s.PARAM_UPPER_INCLUSIVE),
        nan_is_auto=bool(info.flags & s.PARAM_NAN_IS_AUTO), choices=choices)


_TABLES = {}


def parameters(model):
    """The model's parameter table as a tuple of :class:`Parameter` (read once)."""
    table = _TABLES.get(model)
    if table is None:
        rows = []
        for index in range(api.model(model, "param_count")()):
            info = s.ParamInfo(struct_size=ctypes.sizeof(s.ParamInfo))
            errors.check(api.model(model, "param_info")(index, ctypes.byref(info)))
            rows.append(_parameter(info))
        table = _TABLES[model] = tuple(rows)
    return table


def parameter(model, name):
    """The row called ``name`` or None."""
    for row in parameters(model):
        if row.name == name:
            return row
    return None


def c_text(what, value):
    """``value`` (str, as UTF-8, or bytes) for a C string argument: the library would read a
    NUL inside it as the end, silently dropping the rest, so a NUL is refused, naming
    ``what``."""
    data = value.encode("utf-8") if isinstance(value, str) else value
    if b"\0" in data:
        raise errors.error_for(-1, "%s = %r: must not contain a NUL character" % (what, value))
    return data


def _encode(name):
    if not isinstance(name, str):
        raise errors.error_for(-5, "parameter name %r: must be a str" % (name,))
    return c_text("parameter name", name)


def parse_value(row, value_text):
    """The typed Python value of a parameter written by ``_config_get_string``."""
    if row is None or row.kind == "choice":
        return value_text
    if row.kind == "integer":
        return int(value_text)
    return math.nan if value_text == "auto" else float(value_text)


class Config:
    """An opaque config buffer of one model, set and read by parameter name.

    ``Config(model, base=None, **params)`` starts from the library's defaults (or a copy of
    ``base``) and applies ``params`` in order; the first bad one raises and names itself.
    """

    __slots__ = ("model", "_buffer")

    def __init__(self, model, base=None, /, **params):
        self.model = model
        size = api.model(model, "config_size")()
        self._buffer = ctypes.create_string_buffer(size)
        if base is not None:
            if not isinstance(base, Config) or base.model != model:
                raise TypeError("config must be a %s config, not %r" % (model, base))
            ctypes.memmove(self._buffer, base._buffer, size)
        else:
            self._check(api.model(model, "config_init_sized")(self._buffer, size))
        for name, value in params.items():
            self.set(name, value)

    def _check(self, status):
        return errors.check(status, self.last_error)

    @property
    def buffer(self):
        """The ctypes buffer (pass as the ``const qf_<model>_config *``)."""
        return self._buffer

    def last_error(self):
        """The library's message of the last failed call on this config."""
        return text(api.model(self.model, "config_last_error")(self._buffer))

    def set(self, name, value):
        """Sets one parameter (see the module doc for the accepted types)."""
        key = _encode(name)
        if isinstance(value, str):
            encoded = c_text("%s parameter '%s'" % (self.model, name), value)
            return self._check(api.model(self.model, "config_set_string")(
                self._buffer, key, encoded))
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            self._wrong_type(name, value)
        if isinstance(value, numbers.Integral):
            try:
                exact = float(value) == value
            except OverflowError:
                exact = False
            if not exact:
                raise errors.error_for(-4, "%s parameter '%s' = %d: not exactly representable "
                                       "as a double (integers travel as doubles; magnitude at "
                                       "most 2^53)" % (self.model, name, value))
        return self._check(api.model(self.model, "config_set")(self._buffer, key, float(value)))

    def _wrong_type(self, name, value):
        row = parameter(self.model, name)
        if row is None:  # let the library word the unknown name
            self._check(api.model(self.model, "config_set_string")(
                self._buffer, _encode(name), b"0"))
        expected = ("a number or one of %s" % "|".join(row.choices) if row.kind == "choice"
                    else "a number (%s%s)" % (row.kind, ", unit " + row.unit if row.unit else ""))
        raise errors.error_for(-5, "%s parameter '%s' = %r (%s): must be %s" % (
            self.model, name, value, type(value).__name__, expected))

    def get(self, name):
        """The value of one parameter: float, int, or the name of a choice."""
        buffer = ctypes.create_string_buffer(64)
        self._check(api.model(self.model, "config_get_string")(
            self._buffer, _encode(name), buffer, len(buffer)))
        return parse_value(parameter(self.model, name), text(buffer.value))

    def validate(self):
        """Checks every field and their combinations (raises with the library's message)."""
        return self._check(api.model(self.model, "config_validate")(self._buffer))

    def as_dict(self):
        """Every parameter by name, in table order."""
        return {row.name: self.get(row.name) for row in parameters(self.model)}

    def copy(self):
        return Config(self.model, self)

    __getitem__ = get
    __setitem__ = set

    def __repr__(self):
        items = ", ".join("%s=%r" % kv for kv in self.as_dict().items())
        return "Config(%r, %s)" % (self.model, items)
