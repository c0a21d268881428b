#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`quasifluid mca loading=tension|shear|cycle`: the quasi-static test's --json contract (keys
and types read from docs/cli.md), its physics (the curve through A and B of the hardening
curve in von Mises terms within 1 %, as check M6; a cycle unloads and reloads along the
elastic slope), bad input refused naming the parameter, the curve as a table and as CSV, and
the default run (no loading) with today's keys and no others.

Usage: test_cli_mca_loading.py QUASIFLUID DOCS_CLI_MD   (output: TAP)
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import check_type  # noqa: E402
from tap import case, run_cases  # noqa: E402

QF, CLI_MD = (os.path.abspath(p) for p in sys.argv[1:3])
BLOCK = ["columns=6", "rows=6", "steps=0"]
PLASTIC = BLOCK + ["plasticity=radial_return"]
# the 480 MPa grade (defaults): A, B of the curve sigma_Y(eps_p), E
SIGMA_Y1, SIGMA_Y2, E = 306e6, 480e6, 206e9
EPS_P_B = 0.015 - SIGMA_Y2 / E


def run(*args):
    return subprocess.run([QF, "mca", *args], capture_output=True, text=True, timeout=60)


def run_json(*args):
    r = run("--json", *args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def documented_keys(block):
    return contract.documented_keys(CLI_MD, block)


def check_object(obj, keys):
    assert list(obj) == [k for k, _ in keys], (list(obj), keys)
    for key, kind in keys:
        check_type(key, kind, obj[key])


TODAY = documented_keys("mca-keys")
LOADING = documented_keys("mca-loading-keys")
POINT = documented_keys("mca-curve-keys")


def tension():
    """The M6 run: 400 increments of 1e-4 to the breaking strain 0.04 (the default)."""
    if not hasattr(tension, "obj"):
        tension.obj = run_json("loading=tension", *PLASTIC)
    return tension.obj


def through_a_and_b(curve, what):
    """sigma_vM at the first plastic increment (A) and where eps_p reaches eps_p(B)."""
    first = next(p for p in curve if p["equivalent_plastic_strain"] > 0)
    assert abs(first["von_mises_stress"] / SIGMA_Y1 - 1) < 0.01, (what, first)
    for a, b in zip(curve, curve[1:]):
        ea, eb = a["equivalent_plastic_strain"], b["equivalent_plastic_strain"]
        if ea <= EPS_P_B <= eb and eb > ea:
            at_b = a["von_mises_stress"] + (b["von_mises_stress"] - a["von_mises_stress"]) * (
                EPS_P_B - ea) / (eb - ea)
            assert abs(at_b / SIGMA_Y2 - 1) < 0.01, (what, at_b)
            return
    raise AssertionError(f"{what}: eps_p(B) = {EPS_P_B} not reached")


@case
def default_run_keeps_todays_keys():
    """No loading: today's keys in today's order, nothing added; steps=0 drops the speed."""
    check_object(run_json("columns=6", "rows=6", "steps=2"), TODAY)
    obj = run_json(*BLOCK)
    assert "automaton_steps_per_second" not in obj
    check_object(obj, [k for k in TODAY if k[0] != "automaton_steps_per_second"])


@case
def loading_json_contract():
    obj = tension()
    check_object(obj, [k for k in TODAY if k[0] != "automaton_steps_per_second"] + LOADING)
    assert obj["loading"] == "tension" and obj["increments"] == 400
    assert obj["strain"] == 0.04 and obj["probe_strain"] == 1e-4
    assert len(obj["curve"]) == 400
    for point in obj["curve"]:
        check_object(point, POINT)
    assert abs(obj["curve"][-1]["strain"] - 0.04) < 1e-15
    # no pair switching: nothing breaks, and the run past the ultimate strength says so
    assert all(p["broken_pairs"] == 0 for p in obj["curve"])
    assert obj["breaking_strain_measured"] is None and obj["residual_strain"] is None
    assert len(obj["warnings"]) == 1 and "pair_switching = 0" in obj["warnings"][0], obj
    assert "ultimate strength" in obj["warnings"][0]


@case
def tension_through_a_and_b():
    through_a_and_b(tension()["curve"], "tension")


@case
def shear_through_a_and_b():
    """The hardening curve is the material's: pure shear meets it at A and B too."""
    obj = run_json("loading=shear", "strain=0.02", "increments=200", *PLASTIC)
    assert obj["loading"] == "shear" and len(obj["curve"]) == 200
    through_a_and_b(obj["curve"], "shear")
    # pure shear: sigma_vM = sqrt(3) sigma_xx while elastic (sigma_zz = 0, sigma_yy = -sigma_xx)
    first = obj["curve"][0]
    assert abs(first["von_mises_stress"] / (math.sqrt(3) * first["stress_xx"]) - 1) < 2e-3


@case
def cycle_unloads_and_reloads_along_the_elastic_slope():
    obj = run_json("loading=cycle", "strain=0.01", "increments=100", *PLASTIC)
    curve = obj["curve"]
    peak = curve[99]
    assert abs(peak["strain"] - 0.01) < 1e-15
    residual = obj["residual_strain"]
    down = [i for i, p in enumerate(curve) if i > 99 and p["strain"] < curve[i - 1]["strain"]]
    last = down[-1]
    assert down == list(range(100, last + 1)), down
    assert curve[last]["strain"] == residual
    assert abs(curve[last]["stress_xx"]) <= 1e-6 * peak["stress_xx"], curve[last]
    # unloading is elastic: eps_p unchanged (its volume mean to round-off), the slope the
    # block's elastic modulus (the validation bound: from the measured modulus to 3 % above
    # it, the stiffening of the stretched lattice)
    ep = peak["equivalent_plastic_strain"]
    assert ep > 0
    for p in curve[100:last + 1]:
        assert abs(p["equivalent_plastic_strain"] / ep - 1) < 1e-12, p
    slope = (peak["stress_xx"] - curve[last]["stress_xx"]) / (peak["strain"] - residual)
    assert obj["modulus"] <= slope <= 1.03 * obj["modulus"], (slope, obj["modulus"])
    # residual strain: what the elastic slope leaves of the peak strain
    assert abs(residual - (peak["strain"] - peak["stress_xx"] / slope)) < 1e-9
    # reloading retraces the unloading line up to the peak and ends in the peak's state
    up = curve[last + 1:]
    assert up and all(b["strain"] > a["strain"] for a, b in zip(up, up[1:]))
    for p in up:
        line = curve[last]["stress_xx"] + slope * (p["strain"] - residual)
        assert abs(p["stress_xx"] - line) < 2e-3 * peak["stress_xx"], (p, line)
        assert abs(p["equivalent_plastic_strain"] / ep - 1) < 1e-12, p
    assert abs(up[-1]["strain"] - 0.01) < 1e-15
    # the same state to the tolerance of the lateral relaxation (1e-7 of the stress)
    assert abs(up[-1]["stress_xx"] / peak["stress_xx"] - 1) < 1e-6
    # the elastic block comes back to zero strain
    elastic = run_json("loading=cycle", "strain=0.002", "increments=20", *BLOCK)
    assert abs(elastic["residual_strain"]) < 1e-9, elastic["residual_strain"]
    assert len(elastic["curve"]) == 60


@case
def loading_past_the_breaking_strain_warns():
    obj = run_json("loading=tension", "strain=0.05", "increments=100", *BLOCK)
    assert len(obj["warnings"]) == 1 and "breaking_strain 0.04" in obj["warnings"][0], obj
    assert obj["breaking_strain_measured"] is None
    assert run_json("loading=tension", "strain=0.03", "increments=100", *BLOCK)["warnings"] == []


@case
def with_pair_switching_the_block_breaks_at_point_c():
    """With switching the plastic block's pairs break (the stress criterion) in the increment
    in which the automata's plastic strain reaches that of point C, all of them at once in the
    homogeneous block, and then carry no tension."""
    eps_p_c = 0.04 - 552e6 / E
    obj = run_json("loading=tension", "pair_switching=1", *PLASTIC)
    curve = obj["curve"]
    first = next(k for k, p in enumerate(curve) if p["broken_pairs"] > 0)
    assert obj["breaking_strain_measured"] == curve[first]["strain"], obj["breaking_strain_measured"]
    assert obj["warnings"] == [], obj["warnings"]
    assert curve[first - 1]["equivalent_plastic_strain"] < eps_p_c, curve[first - 1]
    # the increment's trial state reaches C: the next one would have passed it
    step = curve[first - 1]["equivalent_plastic_strain"] - curve[first - 2]["equivalent_plastic_strain"]
    assert curve[first - 1]["equivalent_plastic_strain"] + step >= eps_p_c, (curve[first - 1], step)
    assert curve[first]["broken_pairs"] == 3 * 36, curve[first]  # every pair of the 6 x 6 block
    # broken and apart, the pairs touch again by their geometric overlap: the block carries
    # no stress beyond round-off (1e-9 of the largest von Mises stress of the curve)
    peak = max(p["von_mises_stress"] for p in curve)
    assert all(abs(p["stress_xx"]) <= 1e-9 * peak for p in curve[first:]), curve[first]


@case
def bad_input_refused_naming_the_parameter():
    cases = [(["loading=bogus"], "loading"), (["loading="], "loading"),
             (["loading=2"], "loading")]
    for value in ["nan", "inf", "-inf", "-0.01", "0", "0.3", "1e300", "x"]:
        cases.append((["loading=tension", "strain=" + value], "strain"))
    for value in ["0", "-1", "nan", "1.5", "1e300", "2000000"]:
        cases.append((["loading=cycle", "increments=" + value], "increments"))
    cases += [(["increments=10"], "increments"),  # without a loading
              (["loading=shear", "strain=0.04", "increments=3"], "increments"),
              (["loading=shear", "strain=1e-4", "increments=200000"], "increments"),
              (["loading=tension", "--svg=x.svg"], "SVG"), (["--csv=x.csv"], "CSV")]
    for args, needle in cases:
        r = run(*BLOCK, *args)
        assert r.returncode == 2 and needle in r.stderr and r.stdout == "", (args, r)


@case
def table_and_csv_of_the_curve():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "curve.csv")
        args = ["loading=cycle", "strain=0.005", "increments=50", *PLASTIC]
        r = run(*args, "--csv=" + path)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        head = next(i for i, line in enumerate(lines) if line.split()[:2] == ["strain",
                                                                            "stress_xx"])
        rows = []
        for line in lines[head + 1:]:
            try:
                rows.append([float(v) for v in line.split()])
            except ValueError:
                break
        obj = run_json(*args)
        assert len(rows) == len(obj["curve"]) > 60, (len(rows), len(obj["curve"]))
        for row, p in zip(rows, obj["curve"]):
            assert abs(row[0] / p["strain"] - 1) < 1e-5 and abs(row[1] * 1e6 - p["stress_xx"]) \
                <= 1e-5 * abs(p["stress_xx"]) + 1, (row, p)
        with open(path, newline="") as f:
            table = list(csv.reader(f))
        assert table[0] == [k for k, _ in POINT]
        assert len(table) == len(obj["curve"]) + 1
        for row, p in zip(table[1:], obj["curve"]):
            assert [float(v) for v in row] == [float(p[k]) for k, _ in POINT], (row, p)
        assert "residual" in r.stdout and "pair_switching = 0: no pair can break" in r.stdout


run_cases()
