# SPDX-License-Identifier: GPL-3.0-or-later
"""Keyword arguments come from the library's parameter table; every parameter is tried by
name with bad values, and the exception carries the library's own message."""
import math

import pytest

import quasifluid
from quasifluid import errors

ROWS = quasifluid.Chain.parameters()
NAMES = [row.name for row in ROWS]
#: (handle class, row) for every parameter of every model
ALL_ROWS = [(cls, row) for cls in quasifluid.MODELS.values() for row in cls.parameters()]
ALL_IDS = ["%s.%s" % (cls.MODEL, row.name) for cls, row in ALL_ROWS]


def test_every_model_of_the_library_has_a_class():
    from quasifluid import _api
    assert set(quasifluid.MODELS) == set(_api.MODELS)


@pytest.mark.parametrize("model", quasifluid.MODELS.values(), ids=list(quasifluid.MODELS))
def test_the_table_is_the_library_s(model):
    from quasifluid._lib import api
    rows = model.parameters()
    assert len(rows) == api.model(model.MODEL, "param_count")() > 0
    for row in rows:
        assert row.name and row.doc and row.kind in ("real", "integer", "choice")
        if row.kind == "choice":
            assert row.choices and row.default in row.choices
        elif not (row.nan_is_auto and math.isnan(row.default)):
            assert row.lower <= row.default <= row.upper, row
    assert all(row.name in model.__doc__ for row in rows)  # help() lists the table


@pytest.mark.parametrize("cls,row", ALL_ROWS, ids=ALL_IDS)
def test_defaults_read_back(cls, row):
    value = cls.default_config()[row.name]
    if isinstance(row.default, float) and math.isnan(row.default):
        assert math.isnan(value)
    else:
        assert value == row.default and type(value) is type(row.default)


def bad_values(row):
    """(value, expected exception class) pairs that the contract must reject."""
    bad = [(None, errors.WrongTypeError), (True, errors.WrongTypeError),
           ([1.0], errors.WrongTypeError), (object(), errors.WrongTypeError)]
    if not row.nan_is_auto:
        bad.append((math.nan, errors.OutOfRangeError))
    bad += [(math.inf, errors.OutOfRangeError), (-math.inf, errors.OutOfRangeError)]
    if row.kind == "choice":
        bad += [(len(row.choices), errors.OutOfRangeError), (-1, errors.OutOfRangeError),
                (0.5, errors.OutOfRangeError), ("no-such-choice", errors.OutOfRangeError)]
        return bad
    bad.append(("not-a-number", errors.WrongTypeError))
    if row.lower >= 0:
        bad.append((-1.0, errors.OutOfRangeError))  # negative
    if math.isfinite(row.lower):
        bad.append((row.lower if not row.lower_inclusive else row.lower - 1.0,
                    errors.OutOfRangeError))
    if math.isfinite(row.upper):
        bad.append((row.upper * 2.0 if row.upper > 0 else row.upper + 1.0,
                    errors.OutOfRangeError))
    if row.kind == "integer":
        bad.append((row.default + 0.5, errors.OutOfRangeError))
    return bad


CASES = [(model, row, value, cls) for model, row in ALL_ROWS for value, cls in bad_values(row)]


@pytest.mark.parametrize("model,row,value,cls", CASES,
                         ids=["%s.%s=%r" % (m.MODEL, r.name, v) for m, r, v, _ in CASES])
def test_bad_value_raises_with_the_parameter_named(model, row, value, cls):
    cfg = model.default_config()
    before = cfg.as_dict()
    with pytest.raises(cls) as info:
        cfg[row.name] = value
    assert "'%s'" % row.name in info.value.message
    if cls is not errors.WrongTypeError or isinstance(value, str):
        assert info.value.message == cfg.last_error()  # the library's own words
    after = cfg.as_dict()
    assert after.keys() == before.keys()
    for k in before:  # the config is unchanged by the failed call (NaN == NaN here)
        assert after[k] == before[k] or (after[k] != after[k] and before[k] != before[k])
    with pytest.raises(cls):
        model(**{row.name: value})


@pytest.mark.parametrize("model", quasifluid.MODELS.values(), ids=list(quasifluid.MODELS))
def test_unknown_name_gets_the_library_message(model):
    with pytest.raises(errors.UnknownParameterError) as info:
        model(dampin=0.1)
    assert "unknown %s parameter 'dampin'" % model.MODEL in info.value.message
    cfg = model.default_config()
    with pytest.raises(errors.UnknownParameterError):
        cfg.get("dampin")
    with pytest.raises(errors.UnknownParameterError):
        cfg["dampin"] = None  # the name is checked first, even with a wrong-type value


@pytest.mark.parametrize("model", quasifluid.MODELS.values(), ids=list(quasifluid.MODELS))
def test_text_with_a_nul_is_refused_not_cut_short(model):
    # the library reads C strings: "rk4\x00junk" would arrive as "rk4"
    choice = next(row for row in model.parameters() if row.kind == "choice")
    good = choice.choices[-1]
    cfg = model.default_config()
    before = cfg.get(choice.name)
    with pytest.raises(ValueError) as info:
        cfg[choice.name] = good + "\x00junk"
    assert "%s parameter '%s'" % (model.MODEL, choice.name) in str(info.value)
    assert "NUL" in str(info.value)
    assert cfg.get(choice.name) == before
    number = next(row for row in model.parameters() if row.kind == "real")
    with pytest.raises(ValueError) as info:
        model(**{number.name: "1\x002"})
    assert "'%s'" % number.name in str(info.value)
    with pytest.raises(ValueError) as info:
        cfg.get(choice.name + "\x00")
    assert "parameter name" in str(info.value) and "NUL" in str(info.value)


def test_integers_beyond_double_precision_are_not_rounded():
    # refused before C (a double would round 2^53 + 1 to 2^53), whatever the bounds are
    for value in (2 ** 53 + 1, 10 ** 400):
        with pytest.raises(errors.OutOfRangeError) as info:
            quasifluid.Chain(seed=value)
        assert "'seed'" in info.value.message
        assert "not exactly representable" in info.value.message
    top = next(r for r in ROWS if r.name == "seed").upper
    assert quasifluid.Chain.default_config(seed=int(top))["seed"] == int(top)


@pytest.mark.parametrize("model,row", [(m, r) for m, r in ALL_ROWS if r.kind == "choice"],
                         ids=[i for i, (m, r) in zip(ALL_IDS, ALL_ROWS) if r.kind == "choice"])
def test_every_choice_by_name_and_by_index(model, row):
    cfg = model.default_config()
    for index, name in enumerate(row.choices):
        cfg[row.name] = name
        assert cfg[row.name] == name
        cfg[row.name] = index
        assert cfg[row.name] == name


def test_keyword_arguments_reach_the_handle():
    with quasifluid.Chain(layers=7, units="reduced", damping=0.25, integrator="rk4",
                          dt="0.01", bottom_damping="auto") as c:
        cfg = c.config()
    assert cfg["layers"] == 7 and cfg["damping"] == 0.25 and cfg["integrator"] == "rk4"
    assert cfg["dt"] == 0.01
    assert cfg["bottom_damping"] > 0  # automatic value resolved by the library


def test_numpy_scalars_are_numbers():
    np = pytest.importorskip("numpy")
    cfg = quasifluid.Chain.default_config(layers=np.int64(9), units="reduced",
                                               damping=np.float32(0.5))
    assert cfg["layers"] == 9 and cfg["damping"] == 0.5


def test_config_objects_and_dicts():
    base = quasifluid.Chain.default_config(layers=5, units="reduced")
    copy = base.copy()
    copy["layers"] = 6
    assert base["layers"] == 5 and copy["layers"] == 6
    with quasifluid.Chain(base, damping=0.3) as c:
        assert c.config()["layers"] == 5 and c.config()["damping"] == 0.3
    with quasifluid.Chain({"layers": 4}) as c:
        assert c.config()["layers"] == 4
    assert base.validate() is quasifluid.Status.OK
    base["dt"] = 1e3
    with pytest.raises(errors.StepTooLargeError) as info:
        base.validate()
    assert info.value.message == base.last_error()
    assert "Config('chain'" in repr(base)
    with pytest.raises(TypeError):
        quasifluid.Chain(42)


def test_parameter_rows_describe_themselves():
    row = next(r for r in ROWS if r.name == "damping")
    text = row.describe()
    assert "damping" in text and row.unit in text
