# SPDX-License-Identifier: GPL-3.0-or-later
"""The MCA domain from Python: arrays (numpy and lists), the quasi-static strain and the
elastic constants, the strength-grade preset, the stability limits, callbacks and the busy
lock, and the state hash equal to the C API's (tests/python/hash_ref.c, mca mode)."""
import importlib.util
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

import quasifluid
from quasifluid import errors
from quasifluid.mca import BODIES, set_preset, set_strength_grade

HAS_NUMPY = importlib.util.find_spec("numpy") is not None
#: a small doubly periodic block (rows must be even) and a small friction set-up
BLOCK = dict(columns=6, rows=4, boundary="periodic")
FRICTION = dict(columns=6, rows=6, velocity=20.0, ramp_time=0.0)


@pytest.fixture
def block():
    with quasifluid.MCADomain(**BLOCK) as m:
        yield m


@pytest.fixture
def friction():
    with quasifluid.MCADomain(**FRICTION) as m:
        yield m


# -- arrays --------------------------------------------------------------------------------
def test_array_shapes_follow_the_counts(friction):
    friction.step(5)
    stats = friction.stats()
    n = stats.automata
    assert n == 6 * 6 and stats.steps == 5
    for name, (_, width, _) in quasifluid.MCADomain.ARRAYS.items():
        values = friction.array(name, numpy=False)
        if name == "pairs":
            assert len(values) == stats.linked_pairs > 0
        elif name == "velocity_profile":
            assert len(values) == FRICTION["rows"]
        else:
            assert len(values) == n, name
        assert all(len(v) == width for v in values) if width > 1 else True
    bodies = friction.body_ids(numpy=False)
    assert set(bodies) <= set(BODIES.values())
    assert bodies.count(BODIES["top"]) == bodies.count(BODIES["base"]) == 6  # one row each
    assert sorted(set(friction.origin_rows(numpy=False))) == list(range(6))


def test_plasticity_readouts():
    # A block stretched beyond yield in plane strain (eps_yy = 0) yields homogeneously: the
    # same plastic strain everywhere, and sigma_zz above its elastic value lambda theta (the
    # return draws it towards the mean stress, which lies above it under this stretch).
    with quasifluid.MCADomain(plasticity="radial_return", **BLOCK) as m:
        assert m.config()["plasticity"] == "radial_return"
        assert m.plastic_strain(numpy=False) == [0.0] * 24
        m.apply_strain(4e-3, 0.0)
        ep = m.plastic_strain(numpy=False)
        assert min(ep) > 0 and max(ep) - min(ep) < 1e-12
        with quasifluid.MCADomain(**BLOCK) as elastic:
            elastic.apply_strain(4e-3, 0.0)
            assert elastic.plastic_strain(numpy=False) == [0.0] * 24
            szz_elastic = elastic.stress_zz(numpy=False)
        szz = m.stress_zz(numpy=False)
        assert all(a > b for a, b in zip(szz, szz_elastic))
    # plasticity = pair: the x pairs (two of each automaton's six) are bars on the uniaxial
    # curve and yield, the diagonals do not; their offset d solves E (exx - d) = sigma_y1 + H d
    # on the A-B segment, and the readout is the mean over the six pairs, d / 3. No
    # out-of-plane plastic strain: sigma_zz is the elastic lambda theta.
    with quasifluid.MCADomain(plasticity="pair", **BLOCK) as m:
        c = m.config()
        E, s1, s2 = c["youngs_modulus"], c["elastic_limit"], c["yield_stress"]
        hardening = (s2 - s1) / (c["yield_strain"] - s2 / E)
        m.apply_strain(4e-3, 0.0)
        ep = m.plastic_strain(numpy=False)
        expected = (E * 4e-3 - s1) / (E + hardening) / 3
        assert all(abs(v - expected) < 1e-9 * expected for v in ep)
        assert m.stress_zz(numpy=False) == szz_elastic
    with pytest.raises(errors.Error, match="plasticity"):
        quasifluid.MCADomain(plasticity="plastic", **BLOCK)


def test_periodic_block_is_one_body(block):
    assert set(block.body_ids(numpy=False)) == {BODIES["upper"]}


def test_pairs_columns(block):
    pairs = block.pairs(numpy=False)
    n = block.stats().automata
    assert len(pairs.i) == len(pairs.j) == len(pairs.sigma_n) == block.stats().linked_pairs
    assert all(isinstance(v, int) and 0 <= v < n for v in pairs.i + pairs.j)
    assert all(a != b for a, b in zip(pairs.i, pairs.j))
    # the unstrained lattice is at rest: no normal stress in any pair (rounding only)
    assert max(abs(v) for v in pairs.sigma_n) < 1e-6 * block.config()["youngs_modulus"]


@pytest.mark.skipif(not HAS_NUMPY, reason="numpy is not installed")
@pytest.mark.parametrize("name", list(quasifluid.MCADomain.ARRAYS))
def test_numpy_and_list_paths_agree(friction, name):
    import numpy as np
    friction.set_drive(None)
    friction.step(20)
    as_list = friction.array(name, numpy=False)
    as_array = friction.array(name, numpy=True)
    width, integral = quasifluid.MCADomain.ARRAYS[name][1:]
    assert isinstance(as_array, np.ndarray)
    assert as_array.dtype == (np.int64 if integral else np.float64)
    assert as_array.shape == ((len(as_list), width) if width > 1 else (len(as_list),))
    np.testing.assert_array_equal(as_array, np.array(as_list, dtype=as_array.dtype))


@pytest.mark.skipif(not HAS_NUMPY, reason="numpy is not installed")
def test_pairs_numpy_columns(block):
    import numpy as np
    block.apply_strain(1e-4, 0.0)
    a, b = block.pairs(numpy=True), block.pairs(numpy=False)
    for column, values in zip(a, b):
        np.testing.assert_array_equal(column, np.array(values, dtype=column.dtype))
    assert a.i.dtype == np.int64 and a.sigma_n.dtype == np.float64


def test_env_var_forces_lists(block, monkeypatch):
    monkeypatch.setenv("QUASIFLUID_NO_NUMPY", "1")
    assert isinstance(block.positions(), list) and isinstance(block.positions()[0], list)
    assert isinstance(block.body_ids()[0], int)
    assert isinstance(block.pairs().i, list)


def test_unknown_array(block):
    with pytest.raises(errors.InvalidArgumentError, match="unknown mca array 'heights'"):
        block.array("heights")


# -- quasi-static strain and elastic constants ---------------------------------------------
def test_load_increment_uniaxial_and_pure_shear():
    """The library's quasi-static increments: uniaxial stress gives the M2 constants
    (E/(1 - nu^2) = 226.37 GPa, nu/(1 - nu) = 0.42857, 1 %) with sigma_yy relaxed; pure shear
    keeps the area; a bad path or strain is refused naming it."""
    with quasifluid.MCADomain(columns=8, rows=8, boundary="periodic") as m:
        m.load_increment(1e-4)
        st = m.load_state()
        assert isinstance(st, quasifluid.MCALoadState)
        assert st.stress_xx / st.strain_xx == pytest.approx(226.37e9, rel=0.01)
        assert -st.strain_yy / st.strain_xx == pytest.approx(0.42857, rel=0.01)
        assert abs(st.stress_yy) < 1e-6 * st.stress_xx
    with quasifluid.MCADomain(columns=8, rows=8, boundary="periodic") as m:
        m.load_increment(1e-4, path="pure_shear")
        st = m.load_state()
        assert (1 + st.strain_xx) * (1 + st.strain_yy) == pytest.approx(1, abs=1e-15)
        assert st.von_mises_stress == pytest.approx(math.sqrt(3) * st.stress_xx, rel=2e-3)
        with pytest.raises(ValueError, match="path = 'simple'"):
            m.load_increment(1e-4, path="simple")
        with pytest.raises(errors.OutOfRangeError, match="strain = 0.5"):
            m.load_increment(0.5)


def test_uniaxial_strain_energy_and_stress(block):
    """A uniaxial strain e stores W = sigma_xx e V / 2 (linear elasticity; the law's
    geometric nonlinearity is O(e) = 1e-4 relative, the tolerance 1e-3 is ten times that).
    Velocities are untouched: no kinetic energy, no momentum."""
    e = 1e-4
    block.apply_strain(e, 0.0)
    cfg = block.config()
    n = block.stats().automata
    volume = n * math.sqrt(3) / 2 * cfg["diameter"] ** 2 * cfg["thickness"]
    stress = block.mean_stress()
    energy = block.energy()
    assert energy.kinetic == 0.0 and energy.momentum_x == 0.0 and energy.momentum_y == 0.0
    assert energy.elastic == pytest.approx(0.5 * stress.sxx * e * volume, rel=1e-3)
    # The ledger: the strain's work is what the block stores, up to the trapezoidal rule of
    # the one increment (about e/12 of it); nothing else comes in or goes out.
    assert energy.input_work == energy.strain_work and energy.dissipated_energy == 0.0
    assert energy.residual == pytest.approx(
        energy.input_work - energy.elastic + energy.start_energy, abs=1e-15 * energy.elastic)
    assert abs(energy.residual) < e / 12 * 2 * energy.input_work
    # sigma_xx = (lambda + 2G) e in plane strain; the hexagonal lattice is isotropic
    E, nu = cfg["youngs_modulus"], cfg["poisson_ratio"]
    c11 = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))
    assert stress.sxx == pytest.approx(c11 * e, rel=1e-3)
    assert abs(stress.sxy) < 1e-9 * abs(stress.sxx)
    per_automaton = block.stress(numpy=False)
    mean_sxx = sum(s[0] for s in per_automaton) / n  # all automata are mobile here
    assert mean_sxx == pytest.approx(stress.sxx, rel=1e-9)


def test_example_gives_the_cli_s_numbers():
    """examples/python/mca_modulus.py reproduces `quasifluid mca --json` (same C calls, the
    same arithmetic for the lateral strain: equal to rounding), and the modulus is the
    plane-strain E/(1-nu^2) to the docs' M2 accuracy (1.5e-4 at this strain)."""
    cli = os.environ.get("QF_CLI")
    root = os.environ.get("QF_SOURCE_ROOT")
    if not cli or not os.path.exists(cli) or not root:
        pytest.skip("QF_CLI / QF_SOURCE_ROOT (set by meson) are not available")
    args = ["columns=8", "rows=8", "poisson_ratio=0.25"]
    c = json.loads(subprocess.run([cli, "mca", "--json", "steps=20"] + args, check=True,
                                  capture_output=True, text=True, timeout=60).stdout)
    script = pathlib.Path(root) / "examples" / "python" / "mca_modulus.py"
    p = json.loads(subprocess.run([sys.executable, str(script), "--json", "--steps", "20"] +
                                  args, check=True, capture_output=True, text=True,
                                  timeout=60).stdout)
    for key in p:
        assert p[key] == pytest.approx(c[key], rel=1e-12, abs=1e-300), key
    assert p["modulus"] == pytest.approx(p["expected_modulus"], rel=1e-3)
    assert p["poisson_ratio"] == pytest.approx(p["expected_poisson_ratio"], rel=1e-3)
    assert p["steps"] == 20 and p["automata"] == 64


def test_strain_needs_the_periodic_boundary(friction):
    before = friction.state_hash()
    with pytest.raises(errors.NotSupportedError) as info:
        friction.apply_strain(1e-4, 0.0)
    assert "periodic" in info.value.message and info.value.message == friction.last_error()
    assert friction.state_hash() == before
    friction.step(1)  # still usable


@pytest.mark.parametrize("exx,eyy,cls", [
    (math.nan, 0.0, errors.OutOfRangeError), (0.0, math.inf, errors.OutOfRangeError),
    (0.2, 0.0, errors.OutOfRangeError), (0.0, -0.11, errors.OutOfRangeError),
    (None, 0.0, errors.WrongTypeError), (0.0, "1e-3", errors.WrongTypeError),
    (True, 0.0, errors.WrongTypeError)])
def test_bad_strains_leave_the_block_unchanged(block, exx, eyy, cls):
    before = block.state_hash()
    with pytest.raises(cls) as info:
        block.apply_strain(exx, eyy)
    if cls is errors.OutOfRangeError:
        assert "exx" in info.value.message and "0.1" in info.value.message
    else:
        assert "apply_strain" in str(info.value)
    assert block.state_hash() == before
    block.apply_strain(1e-4, 0.0)


# -- configuration helpers -----------------------------------------------------------------
def test_strength_grade_preset():
    cfg = quasifluid.MCADomain.strength_grade_config(160e6, columns=5)
    assert cfg["yield_stress"] == 160e6 and cfg["columns"] == 5
    assert cfg["elastic_limit"] == pytest.approx(0.6375 * 160e6, rel=1e-15)
    assert cfg["ultimate_strength"] == pytest.approx(1.15 * 160e6, rel=1e-15)
    override = quasifluid.MCADomain.strength_grade_config(160e6, yield_stress=200e6)
    assert override["yield_stress"] == 200e6
    with quasifluid.MCADomain(cfg, rows=4) as m:
        assert m.config()["yield_stress"] == 160e6


@pytest.mark.parametrize("value,cls", [
    (0.0, errors.OutOfRangeError), (-80e6, errors.OutOfRangeError),
    (math.nan, errors.OutOfRangeError), (math.inf, errors.OutOfRangeError),
    (None, errors.WrongTypeError), ("80e6", errors.WrongTypeError)])
def test_bad_strength_grades(value, cls):
    cfg = quasifluid.MCADomain.default_config()
    before = cfg.as_dict()
    with pytest.raises(cls) as info:
        set_strength_grade(cfg, value)
    if cls is errors.OutOfRangeError:
        assert "sigma_y2" in info.value.message and info.value.message == cfg.last_error()
    assert cfg.as_dict() == before
    with pytest.raises(TypeError):
        set_strength_grade(quasifluid.Chain.default_config(), 80e6)


def test_stable_dt():
    cfg = quasifluid.MCADomain.default_config(**BLOCK)
    limits = quasifluid.MCADomain.stable_dt(cfg)
    rho, d, eta = cfg["density"], cfg["diameter"], cfg["viscosity"]
    assert limits.viscous == pytest.approx(0.25 * rho * d * d / eta, rel=1e-12)
    assert 0 < limits.elastic < math.inf
    assert quasifluid.MCADomain.stable_dt(cfg, viscous_forces=0).viscous == math.inf
    with quasifluid.MCADomain(cfg) as m:
        stats = m.stats()
        assert stats.stable_dt == min(limits)
        assert stats.dt == pytest.approx(0.5 * min(limits), rel=1e-12)  # dt auto
    with pytest.raises(errors.OutOfRangeError, match="'diameter'"):
        quasifluid.MCADomain.stable_dt(diameter=-1.0)


def test_there_is_no_run(block):
    with pytest.raises(errors.NotSupportedError, match="step"):
        block.run()
    block.close()
    with pytest.raises(errors.ClosedError):
        block.run()
    for call in (block.positions, block.mean_stress, block.energy, block.stats,
                 lambda: block.apply_strain(0, 0), lambda: block.step(1)):
        with pytest.raises(errors.ClosedError):
            call()


def test_advance_lands_on_the_time(block):
    dt = block.stats().dt
    assert block.advance(10.5 * dt) is quasifluid.Status.OK
    obs = block.observe()
    assert obs.step == 11 and obs.time == pytest.approx(10.5 * dt, rel=1e-12)


# -- callbacks -----------------------------------------------------------------------------
def test_drive_sets_velocity_and_pressure(friction):
    seen = []

    def drive(d):
        seen.append(d.step)
        d.velocity = 35.0
        d.pressure = 2e8

    friction.set_drive(drive)
    assert friction.step(4) is quasifluid.Status.OK
    assert seen == [0, 1, 2, 3]
    obs = friction.observe()
    assert obs.sliding_velocity == 35.0 and obs.normal_stress == 2e8


def test_observer_every_and_stop(friction):
    steps = []
    friction.set_observer(lambda obs: steps.append(obs.step), every=3)
    friction.step(10)
    assert steps == [3, 6, 9]
    friction.set_observer(lambda obs: 1 if obs.step >= 14 else None, every=2)
    assert friction.step(100) is quasifluid.Status.STOPPED
    assert friction.observe().step == 14


def test_negative_return_aborts(friction):
    friction.set_observer(lambda obs: -1)
    with pytest.raises(errors.AbortedError):
        friction.step(3)
    friction.set_observer(None)
    friction.step(1)


def test_exception_in_drive_is_reraised(friction):
    boom = ValueError("boom")

    def drive(d):
        if d.step == 2:
            raise boom

    friction.set_drive(drive)
    with pytest.raises(ValueError) as info:
        friction.step(10)
    assert info.value is boom
    assert friction.observe().step == 2  # the C step stopped at once
    friction.set_drive(None)
    friction.step(1)


def test_mutating_calls_from_a_callback_are_busy(block):
    results = {}

    def observer(obs):
        results["read"] = (block.state_hash(), len(block.positions(numpy=False)),
                           block.mean_stress(), block.energy(), block.stats())
        for name, call in (("step", lambda: block.step(1)),
                           ("advance", lambda: block.advance(1e-15)),
                           ("apply_strain", lambda: block.apply_strain(1e-4, 0.0)),
                           ("set_drive", lambda: block.set_drive(None)),
                           ("close", block.close)):
            try:
                call()
            except errors.BusyError:
                results[name] = "busy"
        return 1

    block.set_observer(observer)
    assert block.step(5) is quasifluid.Status.STOPPED
    assert {k: v for k, v in results.items() if k != "read"} == dict.fromkeys(
        ("step", "advance", "apply_strain", "set_drive", "close"), "busy")
    assert results["read"][1] == block.stats().automata
    assert not block.closed


# -- bits: the same as the C API -----------------------------------------------------------
HASH_REF = os.environ.get("QF_HASH_REF")
HASH_CASES = [
    # friction set-up, noisy start; > 1024 steps so that the interrupt sentinel is installed
    ("steps", 1500, None, dict(columns=8, rows=6, velocity_noise=1.0, seed=3)),
    ("steps", 300, None, dict(columns=6, rows=8, rotation=0, viscous_forces=0, velocity=-10.0,
                              ramp_time=1e-12)),
    ("advance", 1e-11, (1e-3, -2e-4), dict(boundary="periodic", columns=6, rows=4,
                                           velocity_noise=0.5, seed=9)),
]


def c_reference(mode, amount, strain, params):
    args = [HASH_REF, "mca", "--" + mode, repr(amount)]
    if strain is not None:
        args += ["--strain", repr(strain[0]), repr(strain[1])]
    args += ["%s=%s" % kv for kv in params.items()]
    done = subprocess.run(args, capture_output=True, text=True, timeout=60, check=True)
    return tuple(int(v) for v in done.stdout.split())


@pytest.mark.skipif(not HASH_REF or not os.path.exists(HASH_REF),
                    reason="QF_HASH_REF (built by meson) is not available")
@pytest.mark.parametrize("mode,amount,strain,params", HASH_CASES,
                         ids=["friction-noise", "friction-plain", "periodic-strained"])
def test_same_hash_as_the_c_api(mode, amount, strain, params):
    expected = c_reference(mode, amount, strain, params)
    assert expected[1] > 0
    for callbacks in (False, True):
        with quasifluid.MCADomain(**params) as m:
            if strain is not None:
                m.apply_strain(*strain)
            if callbacks:
                m.set_observer(lambda obs: None, 7)  # read-only: must not change a bit
                m.set_drive(lambda d: None)  # leaves velocity and pressure as they are
            {"steps": m.step, "advance": m.advance}[mode](amount)
            assert (m.state_hash(), m.observe().step) == expected


@pytest.mark.skipif(not HASH_REF or not os.path.exists(HASH_REF),
                    reason="QF_HASH_REF (built by meson) is not available")
def test_the_mca_reference_distinguishes_seeds():
    a = c_reference("steps", 50, None, dict(columns=6, rows=6, velocity_noise=1.0, seed=1))
    b = c_reference("steps", 50, None, dict(columns=6, rows=6, velocity_noise=1.0, seed=2))
    assert a[0] != b[0] and a[1] == b[1] == 50


def test_preset():
    cfg = quasifluid.MCADomain.default_config()
    set_preset(cfg, "soft")
    assert cfg.get("diameter") == 10e-9
    assert cfg.get("ultimate_strength") == 92e6
    assert cfg.get("roughness") == 0.8
    before = cfg.as_dict()
    with pytest.raises(errors.Error) as info:
        set_preset(cfg, "fig3")
    assert "the presets are fig2 and soft" in info.value.message
    assert cfg.as_dict() == before


# -- a state from the host -----------------------------------------------------------------
def test_set_what_a_copy_gave_changes_no_bit():
    with quasifluid.MCADomain(**FRICTION) as a, quasifluid.MCADomain(**FRICTION) as r:
        a.step(50)
        r.step(50)
        for name in a.SETTABLE:
            a.set_array(name, a.array(name, numpy=False))
        assert a.state_hash() == r.state_hash()
        a.step(50)
        r.step(50)
        assert a.state_hash() == r.state_hash()


def test_set_state_into_a_clone_continues_like_the_original():
    with quasifluid.MCADomain(**FRICTION, viscous_forces=0) as a:
        a.step(50)
        b = a.clone()
        body = b.body_ids(numpy=False)
        b.set_velocities([[vx * 0.5, vy + 1.0] if body[k] in (1, 2) else [vx, vy]
                          for k, (vx, vy) in enumerate(b.velocities(numpy=False))])
        assert b.state_hash() != a.state_hash()
        b.set_velocities(a.velocities(numpy=False))
        b.set_omegas(a.omegas(numpy=False))
        assert b.state_hash() == a.state_hash()
        a.step(40)
        b.step(40)
        assert b.state_hash() == a.state_hash()
        b.close()


@pytest.mark.skipif(not HAS_NUMPY, reason="numpy is not installed")
def test_set_velocities_from_numpy_moves_the_block():
    with quasifluid.MCADomain(**BLOCK) as m:
        v = m.velocities(numpy=True)
        v[:, 0] = 2.0
        v[:, 1] = 0.0
        m.set_velocities(v)
        assert m.velocities(numpy=True)[:, 0].tolist() == [2.0] * len(v)
        e = m.energy()  # at rest but for vx = 2 m/s: p = n m vx = 2 K / vx
        assert e.momentum_x == pytest.approx(2.0 * e.kinetic / 2.0, rel=1e-12)


def test_set_array_refusals_name_the_value_and_change_nothing(friction):
    friction.step(5)
    before = friction.state_hash()
    x = friction.positions(numpy=False)
    body = friction.body_ids(numpy=False)
    k = body.index(BODIES["lower"])
    bad = [list(p) for p in x]
    bad[k][1] = float("nan")
    with pytest.raises(errors.OutOfRangeError) as info:
        friction.set_positions(bad)
    assert "positions[%d] = nan" % (2 * k + 1) in info.value.message
    base = body.index(BODIES["base"])
    bad = [list(p) for p in x]
    bad[base][0] += 1e-12
    with pytest.raises(errors.InvalidArgumentError) as info:
        friction.set_positions(bad)
    assert "fixed base row" in info.value.message
    with pytest.raises(errors.InvalidArgumentError) as info:
        friction.set_positions(x[:-1])
    assert "positions for a domain of" in info.value.message
    with pytest.raises(errors.InvalidArgumentError):
        friction.set_array("stress", friction.stress(numpy=False))
    assert friction.state_hash() == before
    friction.step(5)


def test_set_array_from_a_callback_is_busy(block):
    results = {}

    def observer(obs):
        try:
            block.set_positions(block.positions(numpy=False))
        except errors.BusyError:
            results["set"] = "busy"
        return 1

    block.set_observer(observer)
    assert block.step(5) is quasifluid.Status.STOPPED
    assert results == {"set": "busy"}
