# SPDX-License-Identifier: GPL-3.0-or-later
"""The Chain object: life cycle, stepping, the pull observation, stats and effective config."""
import dataclasses
import gc
import math
import weakref

import pytest

import quasifluid
from quasifluid import errors
from conftest import SMALL


def test_context_manager_and_close():
    with quasifluid.Chain(**SMALL) as c:
        assert not c.closed
    assert c.closed and "closed" in repr(c)
    c.close()  # idempotent
    for call in (c.observe, c.state_hash, c.run, c.config, c.stats, lambda: c.step(1),
                 lambda: c.set_drive(None), c.positions):
        with pytest.raises(errors.ClosedError):
            call()
    assert c.last_error() == ""


def test_a_dropped_chain_is_freed_without_the_garbage_collector():
    c = quasifluid.Chain(**SMALL)
    c.set_observer(lambda obs: None, 5)  # thunks hold a weak reference to the chain
    c.set_drive(lambda d: None)
    ref = weakref.ref(c)
    gc.disable()
    try:
        del c
        assert ref() is None
    finally:
        gc.enable()


def test_step_advance_run(chain):
    assert chain.step(10) is quasifluid.Status.OK
    obs = chain.observe()
    dt = chain.config()["dt"]
    assert obs.step == 10 and obs.time == pytest.approx(10 * dt, rel=1e-12)
    assert chain.advance(0.123) is quasifluid.Status.OK
    assert chain.observe().time == pytest.approx(10 * dt + 0.123, rel=1e-12)
    assert chain.step(0) is quasifluid.Status.OK and chain.advance(0.0) is quasifluid.Status.OK
    with quasifluid.Chain(units="reduced", layers=4, duration=3.0) as c:
        assert c.run() is quasifluid.Status.OK
        assert c.observe().time == 3.0  # lands exactly on the configured duration
        assert c.run() is quasifluid.Status.OK and c.observe().time == 3.0


@pytest.mark.parametrize("bad,cls", [(-1, errors.OutOfRangeError), (2 ** 64, errors.OutOfRangeError),
                                     (1.5, errors.WrongTypeError), ("3", errors.WrongTypeError),
                                     (True, errors.WrongTypeError)])
def test_step_count_is_checked(chain, bad, cls):
    with pytest.raises(cls):
        chain.step(bad)
    assert chain.observe().step == 0


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf])
def test_advance_duration_is_checked_by_the_library(chain, bad):
    with pytest.raises(errors.OutOfRangeError) as info:
        chain.advance(bad)
    assert "duration" in info.value.message
    assert chain.step(1) is quasifluid.Status.OK  # still usable


def test_observation_is_a_frozen_dataclass_of_qf_observation(chain):
    from quasifluid import _structs
    chain.advance(5.0)
    obs = chain.observe()
    assert dataclasses.is_dataclass(obs)
    assert [f.name for f in dataclasses.fields(obs)] == [r[0] for r in _structs.OBSERVATION_ROWS]
    with pytest.raises(dataclasses.FrozenInstanceError):
        obs.time = 0.0
    assert isinstance(obs.step, int) and isinstance(obs.time, float)
    assert math.isnan(obs.wear_velocity)  # a chain cannot know the wear
    assert obs.friction_coefficient == pytest.approx(obs.shear_stress / obs.normal_stress)
    # fields land in the right places: compare with what other calls report exactly
    assert obs.step == chain.stats().steps == 250
    assert obs.sliding_velocity == chain.velocities(numpy=False)[0] == SMALL["velocity"]
    assert obs.normal_stress == chain.config()["pressure"]
    assert obs.input_work > 0 and obs.dissipated_energy > 0 and obs.kinetic_energy > 0


def test_stats_and_sliding_interfaces(chain):
    chain.step(100)
    stats = chain.stats()
    assert stats.steps == 100 and stats.internal_steps == 100
    assert stats.dt == chain.config()["dt"] and stats.stable_dt > stats.dt
    assert stats.rhs_evaluations >= 100
    total, top = chain.sliding_interfaces()
    assert 0 <= top <= total <= SMALL["layers"] + 1
    assert chain.observe().layer_depth == pytest.approx(chain.config()["spacing"] * total)


def test_layer_measures_with_a_deep_slip_plane():
    # N = 10, V0 = 10 ramped over 20 s: interfaces 0 and 4 slide at the end, a block of one at
    # the surface and a deep plane under three locked interfaces (the C test's case A).
    with quasifluid.Chain(units="reduced", layers=10, velocity=10, ramp_time=20, duration=220,
                          average_time=100, spacing=0.25) as c:
        c.run()
        layer = c.layer()
        assert isinstance(layer, quasifluid.ChainLayer)
        assert (layer.sliding_interfaces, layer.top_sliding_interfaces) == tuple(
            c.sliding_interfaces()) == (2, 1)
        assert layer.layer_depth == c.observe().layer_depth == 0.5
        assert layer.surface_layer_depth == 0.25
        assert layer.moving_depth == 1.25  # sheets 5..10 at rest


def test_stable_dt_classmethod():
    limit = quasifluid.Chain.stable_dt(layers=10)
    assert 0 < limit < math.inf
    assert quasifluid.Chain.stable_dt(layers=10, integrator="rkf45") == math.inf
    with pytest.raises(errors.OutOfRangeError):
        quasifluid.Chain.stable_dt(damping=-1.0)


def test_effective_config_resolves_automatic_values(chain):
    cfg = chain.config()
    assert list(cfg) == [r.name for r in quasifluid.Chain.parameters()]
    assert math.isfinite(cfg["dt"]) and math.isfinite(cfg["bottom_damping"])
    assert cfg["layers"] == SMALL["layers"] and cfg["velocity"] == SMALL["velocity"]


def test_dop853_from_the_parameter_table():
    """The integrator choice comes from the library's table: dop853 needs no binding code;
    without a dt it takes its own steps (effective dt NaN) and an rtol below its floor is
    refused naming rtol."""
    assert "dop853" in next(r for r in quasifluid.Chain.parameters()
                            if r.name == "integrator").choices
    with quasifluid.Chain(**SMALL, integrator="dop853", rtol=1e-8) as c:
        assert math.isnan(c.config()["dt"])
        c.step(3)
        assert c.stats().steps == 3 and c.stats().internal_steps == 3
        c.advance(1.5)
        assert c.observe().time > 1.5
    with pytest.raises(errors.OutOfRangeError) as info:
        quasifluid.Chain(**SMALL, integrator="dop853", rtol=1e-15)
    assert "'rtol' = 1e-15" in info.value.message and "dop853" in info.value.message


def test_state_hash_is_a_deterministic_function_of_the_seed():
    def run(seed):
        with quasifluid.Chain(units="reduced", layers=8, initial_noise=0.3, seed=seed) as c:
            c.step(300)
            return c.state_hash()
    assert run(3) == run(3)
    assert run(3) != run(4)


def test_repr_shows_the_state(chain):
    chain.step(3)
    assert "step=3" in repr(chain)


@pytest.mark.parametrize("model", quasifluid.MODELS.values(), ids=list(quasifluid.MODELS))
def test_every_model_s_common_shape(model):
    """What every handle class inherits, with the model's defaults."""
    with model() as handle:
        cfg = handle.config()
        assert list(cfg) == [r.name for r in model.parameters()]
        obs = handle.observe()
        assert isinstance(obs, quasifluid.Observation) and obs.step == 0
        assert handle.last_error() == ""
        handle.set_observer(lambda o: None, 3)
        handle.set_observer(None)
        handle.set_drive(lambda d: None)
        handle.set_drive(None)
    with pytest.raises(errors.ClosedError):
        handle.observe()


def test_material_units_by_keyword():
    # units = material (the default): the mechanical rows follow the material rows
    with quasifluid.Chain(layers=4, diameter=25e-9, ultimate_strength=552e6) as c:
        cfg = c.config()
    assert cfg["units"] == "material"
    assert cfg["spacing"] == 25e-9 and cfg["amplitude"] == 552e6
    assert math.isclose(cfg["sheet_mass"], 7800 * 25e-9, rel_tol=1e-15)
    assert math.isclose(cfg["damping"], 0.41 / 25e-9, rel_tol=1e-15)
    # a mechanical row given as well names itself and its source
    with pytest.raises(quasifluid.errors.OutOfRangeError, match="'damping'.*viscosity"):
        quasifluid.Chain(layers=4, damping=0.3)
    with quasifluid.Chain(layers=4, units="reduced", damping=0.3) as c:
        assert c.config()["damping"] == 0.3 and c.config()["spacing"] == 1


def test_set_array_takes_another_chains_state_and_refuses_bad_values(chain):
    with quasifluid.Chain(**SMALL) as other:
        other.step(200)
        chain.set_positions(other.positions(numpy=False))
        chain.set_array("velocities", other.velocities(numpy=False))
        assert chain.positions(numpy=False) == other.positions(numpy=False)
        assert chain.velocities(numpy=False) == other.velocities(numpy=False)
    before = chain.state_hash()
    bad = chain.positions(numpy=False)
    bad[3] = float("nan")
    with pytest.raises(errors.Error) as info:
        chain.set_positions(bad)
    assert "nan" in info.value.message
    with pytest.raises(errors.Error):
        chain.set_positions(bad[:-1])
    with pytest.raises(errors.Error):
        chain.set_array("sliding", [0.0] * len(bad))
    assert chain.state_hash() == before
