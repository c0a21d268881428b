# SPDX-License-Identifier: GPL-3.0-or-later
"""The WearEstimator: closed form, host-driven accumulation (fed from a chain), stepping
with callbacks, Monte Carlo and engine duty cycle, through the bindings."""
import dataclasses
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


def test_one_rate_from_one_set_of_inputs():
    # observe() and estimate() report the rate of the same inputs: the last update's
    with quasifluid.WearEstimator(layer_depth_source="observed") as w:
        fresh = w.observe()  # known before any update: the config's inputs
        assert fresh.wear_velocity == pytest.approx(w.estimate().wear_velocity, rel=1e-15)
        assert math.isfinite(fresh.wear_velocity) and fresh.wear_velocity > 0
        w.update_inputs(20.0, 1e6, 25e-9, 1.0)
        observed, est = w.observe().wear_velocity, w.estimate()
        assert (est.velocity, est.pressure, est.layer_depth) == (20.0, 1e6, 25e-9)
        assert observed == est.wear_velocity
        assert observed == pytest.approx(
            20.0 * (1e6 / w.config()["yield_stress"]) * (25e-9 / 1.5e-3) ** 2, rel=1e-12)
        w.step(1, 1.0)  # continues from the same inputs
        assert w.observe().wear_velocity == observed
        w.reset()  # keeps the inputs and their rate
        assert w.observe().wear_velocity == observed and w.observe().worn_depth == 0


def test_missing_observed_depth_is_an_error():
    with quasifluid.WearEstimator(layer_depth_source="observed") as w:
        obs = w.observe()
        fed = dataclasses.replace(obs, sliding_velocity=5.0, normal_stress=1e6,
                                  layer_depth=math.nan)
        with pytest.raises(errors.Error) as info:
            w.update(fed, 1.0)
        assert "layer_depth" in info.value.message and "NaN" in info.value.message
        assert w.observe().step == 0  # nothing changed


def test_mca_defaults_feed_a_default_estimator():
    # the two defaults describe one material: the MCA's pressure is below sigma_y
    with quasifluid.MCADomain() as mca, quasifluid.WearEstimator() as w:
        assert w.config()["yield_stress"] == mca.config()["yield_stress"]
        obs = w.observe()
        fed = dataclasses.replace(obs, sliding_velocity=5.0,
                                  normal_stress=mca.config()["pressure"])
        w.update(fed, 1e-9)
        assert w.observe().step == 1


def test_prefactor_parameter_and_overflow():
    with quasifluid.WearEstimator(prefactor=5.9) as w:
        assert w.estimate().prefactor == 5.9
    with quasifluid.WearEstimator() as w:
        with pytest.raises(errors.OutOfRangeError) as info:
            w.update_inputs(1e300, 1e6, math.nan, 1e300)
        assert "overflows" in info.value.message
        assert w.observe().step == 0 and w.observe().worn_depth == 0
        w.step(1, 1.0)  # still usable, and finite
        assert math.isfinite(w.observe().worn_depth)


def test_pressure_table_text():
    with quasifluid.WearEstimator() as w:
        w.parse_pressure_table("crank_angle_deg;gas_pressure_pa\n0;0\n360;2e6\n720;0\n")
        assert w.engine_at(math.pi).gas_pressure == pytest.approx(1e6, rel=1e-12)
        for bad in ["", "angle,Pa\n", "0,0\n15,1,2\n720,0\n", b"\x00\x01"]:
            with pytest.raises(errors.Error):
                w.parse_pressure_table(bad)
        assert w.engine_at(math.pi).gas_pressure == pytest.approx(1e6, rel=1e-12)  # kept
        with pytest.raises(ValueError):
            w.read_pressure_table("table\0.csv")


def test_accumulators_set_and_go_on(wear):
    wear.step(10, 1e-3)
    acc = wear.accumulators()
    assert acc.step == 10 and acc.worn_depth > 0
    other = wear.clone()
    other.step(5, 1e-3)
    other.set_accumulators(acc)
    assert other.state_hash() == wear.state_hash()
    other.set_accumulators(time=1.0, worn_depth=2e-9)
    assert other.accumulators() == quasifluid.WearAccumulators(1.0, 10, 2e-9)
    rate = other.estimate().wear_velocity
    other.update_inputs(other.estimate().velocity, other.estimate().pressure,
                        float("nan"), 0.5)
    assert other.accumulators() == quasifluid.WearAccumulators(1.5, 11, 2e-9 + rate * 0.5)
    other.close()


def test_accumulators_refusals_change_nothing(wear):
    wear.step(3, 1e-3)
    before = wear.state_hash()
    with pytest.raises(errors.OutOfRangeError) as info:
        wear.set_accumulators(worn_depth=-1.0)
    assert "worn_depth = -1 m" in info.value.message
    with pytest.raises(errors.OutOfRangeError):
        wear.set_accumulators(time=float("inf"))
    with pytest.raises(errors.OutOfRangeError):
        wear.set_accumulators(step=-1)
    with pytest.raises(TypeError):
        wear.set_accumulators((1.0, 2, 3.0))
    assert wear.state_hash() == before
