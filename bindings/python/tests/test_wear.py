# SPDX-License-Identifier: GPL-3.0-or-later
"""The WearEstimator: closed form, host-driven accumulation (fed from a chain), stepping
with callbacks, Monte Carlo and engine duty cycle, through the bindings."""
import math

import pytest

import quasifluid
from quasifluid import errors
from conftest import SMALL


@pytest.fixture
def wear():
    with quasifluid.WearEstimator() as w:
        yield w


def test_closed_form_terms_are_consistent(wear):
    est = wear.estimate()
    assert isinstance(est, quasifluid.WearEstimate)
    cfg = wear.config()
    assert est.velocity == cfg["velocity"] and est.pressure == cfg["pressure"]
    assert est.layer_depth == cfg["layer_depth"] and est.zone_length == cfg["zone_length"]
    # the header's definitions, recomputed from the record's own fields
    assert est.paper_wear_velocity == pytest.approx(
        est.velocity * est.contact_fraction * (est.layer_depth / est.zone_length) ** 2,
        rel=1e-12)
    assert est.wear_velocity == pytest.approx(est.prefactor * est.paper_wear_velocity,
                                              rel=1e-12)
    assert est.diffusion_coefficient == pytest.approx(est.layer_depth * est.velocity / 2,
                                                      rel=1e-12)


def test_evaluate_at_explicit_inputs(wear):
    est = wear.evaluate(-2.0, 3e6, 1e-8)
    assert (est.velocity, est.pressure, est.layer_depth) == (2.0, 3e6, 1e-8)
    with pytest.raises(errors.OutOfRangeError) as info:
        wear.evaluate(math.nan, 3e6, 1e-8)
    assert "velocity" in info.value.message
    with pytest.raises(errors.WrongTypeError):
        wear.evaluate("fast", 3e6, 1e-8)
    assert wear.estimate() == quasifluid.WearEstimator().estimate()  # handle unchanged


def test_update_from_explicit_inputs_accumulates(wear):
    rate = wear.evaluate(5.0, 2e6, 2e-8).wear_velocity
    wear.update_inputs(5.0, 2e6, 2e-8, 10.0)
    obs = wear.observe()
    assert obs.step == 1 and obs.time == 10.0
    assert obs.worn_depth == pytest.approx(rate * 10.0, rel=1e-12)
    assert math.isnan(obs.friction_coefficient)  # the wear model cannot know it
    wear.reset()
    assert wear.observe().step == 0 and wear.observe().worn_depth == 0


def test_update_from_chain_observations():
    interval = []
    # sheets 2 nm apart: a layer of a few sheets is far thinner than the zone (1.5 mm)
    with quasifluid.Chain(**dict(SMALL, spacing=2e-9)) as chain, \
            quasifluid.WearEstimator(layer_depth_source="observed") as wear:
        every = 50
        dt = every * chain.config()["dt"]

        def observer(obs):
            wear.update(obs, dt)
            interval.append(obs)

        chain.set_observer(observer, every)
        chain.step(500)
        last = interval[-1]
        w = wear.observe()
        assert w.step == len(interval) == 10
        assert w.layer_depth == last.layer_depth
        assert w.sliding_velocity == pytest.approx(abs(last.sliding_velocity))
        assert w.normal_stress == last.normal_stress
    with pytest.raises(TypeError):
        quasifluid.WearEstimator().update("not an observation", 1.0)


def test_step_with_drive_and_observer(wear):
    seen = []
    wear.set_drive(lambda d: setattr(d, "velocity", 2 * d.velocity) if d.step == 0 else None)
    wear.set_observer(lambda obs: seen.append(obs.step) or (obs.step >= 3), 1)
    assert wear.step(10, 1.0) is quasifluid.Status.STOPPED
    assert seen == [1, 2, 3] and wear.observe().step == 3
    wear.set_observer(lambda obs: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        wear.step(5, 1.0)
    with pytest.raises(errors.WrongTypeError):
        wear.step(1.5, 1.0)


def test_monte_carlo(wear):
    with quasifluid.WearEstimator(particles=200, zone_length=2e-7, seed=3) as w:
        result = w.monte_carlo()
        assert isinstance(result, quasifluid.WearMCResult)
        assert result.particles == 200 and result.total_steps > 0
        assert result == w.mc_result()
        times = w.mc_exit_times(numpy=False)
        assert len(times) == 200 and all(t > 0 for t in times)
        array = w.mc_exit_times()
        assert (array.tolist() if hasattr(array, "tolist") else array) == times
        msd = w.mc_msd(100, 500)
        assert msd.msd > 0 and msd.stderr > 0


def test_engine_cycle(wear):
    result = wear.engine()
    assert isinstance(result, quasifluid.EngineResult)
    profile = wear.engine_profile(numpy=False)
    assert len(profile.position) == len(profile.wear_velocity) == result.profile_points
    point = wear.engine_at(math.pi / 2)
    assert isinstance(point, quasifluid.EnginePoint) and point.crank_angle == math.pi / 2
    with pytest.raises(ValueError):
        wear.set_pressure_table([0.0, 1.0], [1e5])
