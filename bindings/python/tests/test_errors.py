# SPDX-License-Identifier: GPL-3.0-or-later
"""Every qf_status maps to its exception class and back; QF_STOPPED is not an error."""
import re

import pytest

import quasifluid
from quasifluid import errors
from quasifluid._lib import api


def header_statuses(root):
    text = (root / "include" / "quasifluid" / "qf_common.h").read_text()
    return {name: int(value) for name, value in
            re.findall(r"X\((QF_[A-Z_]+),\s*(-?\d+),", text)}


def test_probing_finds_every_status_of_the_header(root):
    listed = header_statuses(root)
    negative = {n: v for n, v in listed.items() if v < 0}
    assert negative, "no status parsed from qf_common.h"
    assert {cls.name: code for code, cls in errors.BY_STATUS.items()} == negative
    assert {s.name: int(s) for s in errors.Status} == {
        n[len("QF_"):]: v for n, v in listed.items() if v >= 0}


@pytest.mark.parametrize("code", sorted(errors.BY_STATUS, reverse=True))
def test_round_trip_of_every_error_status(code):
    cls = errors.BY_STATUS[code]
    name = api.qf_status_name(code).decode()
    assert cls.status == code and cls.name == name
    assert cls.description == api.qf_status_string(code).decode()
    assert issubclass(cls, quasifluid.Error) and cls.__name__.endswith("Error")
    assert getattr(errors, cls.__name__) is cls
    with pytest.raises(cls) as info:
        errors.check(code, lambda: "the handle's message")
    exc = info.value
    assert (exc.status, exc.name, exc.message) == (code, name, "the handle's message")
    assert str(exc) == "%s: the handle's message" % name
    # Without a message the description stands in.
    assert str(errors.error_for(code)) == "%s: %s" % (name, cls.description)


def test_class_names_are_unique_and_pythonic():
    names = [cls.__name__ for cls in errors.BY_STATUS.values()]
    assert len(set(names)) == len(names)
    assert errors.OutOfRangeError.name == "QF_ERR_OUT_OF_RANGE"
    assert errors.ABIMismatchError.name == "QF_ERR_ABI_MISMATCH"
    assert errors.QfIOError.name == "QF_ERR_IO"  # IOError would shadow the builtin


def test_natural_builtin_bases():
    assert issubclass(errors.OutOfRangeError, ValueError)
    assert issubclass(errors.UnknownParameterError, ValueError)
    assert issubclass(errors.WrongTypeError, TypeError)
    assert issubclass(errors.OutOfMemoryError, MemoryError)
    assert issubclass(errors.QfIOError, OSError)
    assert not issubclass(errors.BusyError, ValueError)


def test_non_negative_statuses_are_returned_not_raised():
    assert errors.check(0) is errors.Status.OK
    assert errors.check(1) is errors.Status.STOPPED
    assert not errors.Status.OK and errors.Status.STOPPED  # `if chain.step(n):` = stopped


def test_a_code_outside_the_list_still_raises_the_base_class():
    exc = errors.error_for(-1000, "from a newer library")
    assert type(exc) is quasifluid.Error and exc.status == -1000
    assert "status -1000" in str(exc) and "from a newer library" in str(exc)
    with pytest.raises(quasifluid.Error):
        errors.check(-1000)


def test_errors_raised_by_real_calls_carry_the_library_message(chain):
    with pytest.raises(errors.OutOfRangeError) as info:
        chain.advance(-1.0)
    assert info.value.message == chain.last_error()
    assert "duration = -1" in info.value.message
    with pytest.raises(errors.StepTooLargeError) as info:
        quasifluid.Chain(units="reduced", layers=5, dt=100.0)
    assert "'dt' = 100" in info.value.message and "stability limit" in info.value.message
    with pytest.raises(errors.NotSupportedError) as info:
        quasifluid.Chain(layers=5000, integrator="msbdf")
    assert "msbdf" in info.value.message
