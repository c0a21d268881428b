# SPDX-License-Identifier: GPL-3.0-or-later
"""The readout window of an MCA friction domain from Python: the steady readouts as a
record (NaN with the reason before a steady part), the profiles as numpy arrays of one value
per bin, the layer thicknesses recomputed from the velocity profile, the observation's
window means, and the refusals."""
import importlib.util
import math

import pytest

import quasifluid
from quasifluid import errors

HAS_NUMPY = importlib.util.find_spec("numpy") is not None
#: a small scene that slips at once and settles within a few thousand steps
SCENE = dict(columns=16, rows=16, ramp_time=2e-12, velocity_noise=1.0, seed=3, velocity=100.0,
             absorbing_rows=4, plasticity="radial_return", pair_switching=1)


def settled(m, every=10, piece=300, most=9000):
    """Steps on in pieces until the window finds a steady part (MSER-5's verdict comes and
    goes as the series grows: the first piece where it holds)."""
    m.readouts_start(every)
    steps = 0
    while steps < most:
        m.step(piece)
        steps += piece
        r = m.readouts()
        if r.steady:
            return r
    raise AssertionError(m.readouts().reason)


@pytest.mark.skipif(not HAS_NUMPY, reason="numpy is not installed")
def test_profiles_as_numpy_arrays_and_the_layer_they_give():
    import numpy as np
    with quasifluid.MCADomain(**SCENE) as m:
        r = settled(m)
        assert r.reason == "" and r.steady == 1
        assert r.window_start <= r.steady_from <= r.profile_from <= r.window_end
        assert r.friction_coefficient_error > 0 and math.isfinite(r.friction_coefficient)
        prof = m.profiles()
        for name, values in prof.items():
            assert isinstance(values, np.ndarray) and values.dtype == np.float64, name
            assert values.shape == (16,), name
        pitch = 2.5e-9 * math.sqrt(3) / 2
        assert np.allclose(np.diff(prof["depth"]), -pitch, rtol=1e-12, atol=0)
        assert prof["occupancy"].sum() == pytest.approx(m.stats().automata, rel=1e-12)
        assert prof["break_rate"].sum() == pytest.approx(r.break_rate, rel=1e-12)
        # the integral thickness of the linear interpolant of u = v/V0
        u = prof["velocity"] / r.sliding_velocity
        a, b = u[:-1], u[1:]
        integral = 6 * np.sum(pitch * ((a + b) / 2 - (a * a + a * b + b * b) / 3))
        assert integral == pytest.approx(r.layer_depth_integral, rel=1e-9)
        assert 0 < r.layer_depth < 15 * pitch
        obs = m.observe()
        assert obs.layer_depth == r.layer_depth
        assert obs.friction_coefficient == r.friction_coefficient
        assert obs.shear_stress == r.shear_stress


def test_before_a_steady_part_nan_and_the_reason():
    with quasifluid.MCADomain(**SCENE) as m:
        r = m.readouts()
        assert r.every_n_steps == 0 and "no readout window" in r.reason
        with pytest.raises(errors.NotSupportedError):
            m.profile("velocity")
        m.readouts_start(5)
        m.step(50)
        r = m.readouts()
        assert r.samples == 10 and r.steady == 0
        assert math.isnan(r.layer_depth) and math.isnan(r.friction_coefficient)
        assert "samples" in r.reason
        values = m.profile("mixing", numpy=False)
        assert isinstance(values, list) and len(values) == 16
        assert all(math.isnan(v) for v in values)
        assert math.isnan(m.observe().layer_depth)
        with pytest.raises(errors.InvalidArgumentError):
            m.profile("no_such")
        with pytest.raises(errors.InvalidArgumentError):
            m.readouts_start(0)
        m.readouts_stop()
        assert m.readouts().samples == 0


def test_periodic_block_has_no_window():
    with quasifluid.MCADomain(columns=6, rows=4, boundary="periodic") as m:
        with pytest.raises(errors.NotSupportedError, match="boundary = friction"):
            m.readouts_start(10)
