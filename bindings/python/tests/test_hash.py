# SPDX-License-Identifier: GPL-3.0-or-later
"""The bindings give the very bits of the C API: the state hash after the same config and
steps equals the one printed by tests/python/hash_ref.c (C only, no Python involved), for
every model with a state hash."""
import os
import subprocess

import pytest

import quasifluid

HASH_REF = os.environ.get("QF_HASH_REF")
pytestmark = pytest.mark.skipif(not HASH_REF or not os.path.exists(HASH_REF),
                                reason="QF_HASH_REF (built by meson) is not available")

CASES = [
    # long enough that the interrupt sentinel observer is installed (> 1024 steps)
    ("steps", 5000, dict(initial_noise=0.2, seed=7)),
    ("steps", 800, dict(layers=20, integrator="rk4", initial_noise=0.05, seed=11)),
    ("advance", 37.3, dict(layers=10, integrator="rkf45", ramp_time=10.0, initial_noise=0.1)),
    ("advance", 20.0, dict(layers=6, drive="stress", shear_stress=0.4, bottom_interface="sinusoid",
                           integrator="rk8pd", initial_noise=0.01, seed=3)),
    ("run", None, dict(layers=5, integrator="msbdf", duration=15.0, damping=2.0, seed=5,
                       initial_noise=0.1)),
]


def reference(mode, amount, params, model="chain"):
    args = [HASH_REF, model, "--" + mode] + ([repr(amount)] if amount is not None else [])
    args += ["%s=%s" % kv for kv in params.items()]
    done = subprocess.run(args, capture_output=True, text=True, timeout=60, check=True)
    value, step = done.stdout.split()
    return int(value), int(step)


def python(mode, amount, params, observe=False, drive=False):
    with quasifluid.Chain(units="reduced", **params) as c:
        if observe:
            c.set_observer(lambda obs: None, 7)  # read-only: must not change a bit
        if drive:
            c.set_drive(lambda d: None)  # leaves the boundary conditions as they are
        method = {"steps": c.step, "advance": c.advance, "run": c.run}[mode]
        method(*([amount] if amount is not None else []))
        return c.state_hash(), c.observe().step


@pytest.mark.parametrize("mode,amount,params", CASES, ids=[c[2].get("integrator", "verlet")
                                                           for c in CASES])
def test_same_hash_as_the_c_api(mode, amount, params):
    expected = reference(mode, amount, params)
    assert expected[1] > 0
    assert python(mode, amount, params) == expected
    assert python(mode, amount, params, observe=True, drive=True) == expected


WEAR_CASES = [
    (50, 0.25, dict()),
    (3000, 1e-3, dict(velocity=3.0, pressure=2e6, layer_depth_source="eq1")),
]


@pytest.mark.parametrize("n,dt,params", WEAR_CASES)
def test_wear_same_hash_as_the_c_api(n, dt, params):
    args = [HASH_REF, "wear", "--steps", str(n), "--dt", repr(dt)]
    args += ["%s=%s" % kv for kv in params.items()]
    done = subprocess.run(args, capture_output=True, text=True, timeout=60, check=True)
    expected = tuple(int(v) for v in done.stdout.split())
    for callbacks in (False, True):
        with quasifluid.WearEstimator(**params) as w:
            if callbacks:
                w.set_observer(lambda obs: None, 3)
                w.set_drive(lambda d: None)
            w.step(n, dt)
            assert (w.state_hash(), w.observe().step) == expected


SURFACE_CASES = [
    ("steps", 40, dict(dimension=1, points=256, seed=9)),
    ("advance", 0.0125, dict(dimension=2, points=32, transport="layer", seed=2)),
    ("run", None, dict(dimension=1, points=128, smoothing_order=4, transport_coefficient=1e-26,
                       duration=0.05, initial="flat")),
]


@pytest.mark.parametrize("mode,amount,params", SURFACE_CASES, ids=[c[0] for c in SURFACE_CASES])
def test_surface_same_hash_as_the_c_api(mode, amount, params):
    expected = reference(mode, amount, params, model="surface")
    assert expected[1] > 0
    for callbacks in (False, True):
        with quasifluid.Surface(**params) as s:
            if callbacks:
                s.set_observer(lambda obs: None, 3)
                s.set_drive(lambda d: None)
            method = {"steps": s.step, "advance": s.advance, "run": s.run}[mode]
            method(*([amount] if amount is not None else []))
            assert (s.state_hash(), s.observe().step) == expected


def test_the_reference_distinguishes_seeds():
    a = reference("steps", 100, dict(initial_noise=0.2, seed=1))
    b = reference("steps", 100, dict(initial_noise=0.2, seed=2))
    assert a[0] != b[0] and a[1] == b[1] == 100
