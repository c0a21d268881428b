#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the built `quasifluid` program as a user or a toolchain would and checks its contract.

Usage: test_cli.py QUASIFLUID LIST_PARAMS DOCS_CLI_MD DOCS_CHAIN_MD   (output: TAP)

The --json keys are read from the list between the `contract-keys` markers of docs/cli.md, the
parameter names from the library (LIST_PARAMS prints qf_chain_param_info's names), so neither
is copied here. Runs are short (a small chain) to keep the test within a few seconds.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import contract
from contract import check_type
from tap import case, main

QF, LIST_PARAMS, CLI_MD, CHAIN_MD = (os.path.abspath(p) for p in sys.argv[1:5])
# A small chain that still forms a layer quickly: enough for the file and contract checks.
SMALL = ["units=reduced", "layers=12", "duration=400", "ramp_time=100", "average_time=100"]


def run(*args, cwd=None):
    return subprocess.run([QF, *args], capture_output=True, text=True, cwd=cwd, timeout=30)


def documented_keys(block):
    """`- name: type` lines between the <!-- block --> markers of docs/cli.md, in order."""
    return contract.documented_keys(CLI_MD, block)


def observation_keys():
    """The observation's fields: CSV columns in this order and --json keys."""
    keys = documented_keys("observation-keys")
    assert len(keys) >= 13, keys
    return keys


def contract_keys():
    """Every key --json promises: the observation's fields and the chain's own."""
    return observation_keys() + documented_keys("chain-keys")


def library_params():
    out = subprocess.run([LIST_PARAMS], capture_output=True, text=True, check=True).stdout
    names = out.split()
    assert len(names) > 10
    return names


@case
def json_contract():
    r = run("chain", "--json", *SMALL)
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)  # one object and nothing else on stdout
    assert isinstance(obj, dict)
    for key, kind in contract_keys():
        assert key in obj, f"--json lacks contract key {key}"
        check_type(key, kind, obj[key])
    # The values obey the definitions of docs/chain.md.
    assert obj["layers"] == 12 and obj["steps"] == obj["step"] > 0
    assert 0 <= obj["top_sliding_interfaces"] <= obj["sliding_interfaces"] <= obj["layers"] + 1
    assert obj["layer_depth"] == obj["spacing"] * obj["sliding_interfaces"]
    assert obj["surface_layer_depth"] == obj["spacing"] * obj["top_sliding_interfaces"]
    assert obj["surface_layer_depth"] <= obj["moving_depth"] <= obj["spacing"] * 13
    # reduced-unit defaults (m = f0 = k = 1): gamma = damping, v = velocity, exactly
    assert obj["gamma"] == 0.1 and obj["reduced_velocity"] == 50
    assert obj["units"] == "reduced"
    assert obj["estimated_layer_depth"] == 5  # alpha a V0 / f0 = 0.1 x 1 x 50 / 1
    assert obj["layer_depth_ratio"] == obj["layer_depth"] / 5
    assert abs(obj["friction_coefficient"] * obj["normal_stress"] - obj["shear_stress"]) <= \
        1e-12 * abs(obj["shear_stress"])
    assert obj["time"] == 400 and obj["integrator"] == "verlet"
    assert obj["wear_velocity"] is None  # the chain cannot know it: NaN -> null
    assert len(obj["depth"]) == len(obj["mean_velocity"]) == 13
    # Energy ledger W = D + K + U (check C7, docs/physics-chain.md §5: within 1%).
    w = obj["input_work"]
    assert w > 0 and abs(w - obj["dissipated_energy"] - obj["kinetic_energy"]
                         - obj["potential_energy"]) <= 0.01 * w


def ledger_residual(obj):
    terms = [obj["input_work"], obj["dissipated_energy"], obj["kinetic_energy"],
             obj["potential_energy"]]
    scale = max(abs(t) for t in terms)
    rest = terms[0] - terms[1] - terms[2] - terms[3]
    return rest / scale if scale > 0 else 0.0


@case
def energy_residual_relative_to_the_largest_term():
    # A top at 1e-300 m/s puts no work in (W ~ 1e-304): the ledger is the initial noise's
    # potential energy, dissipated. The residual relative to W was 0/0 or huge; relative to the
    # largest term it is the integrator's error: measured 2.8e-4 for verlet (second order,
    # trapezoid ledger) and 3.2e-8 for rk4 at the automatic dt 0.005 s of this run.
    base = ("units=reduced", "layers=4", "duration=120", "velocity=1e-300", "initial_noise=0.3")
    for integrator, bound in (("verlet", 1e-3), ("rk4", 1e-6)):
        obj = json.loads(run("chain", "--json", *base, f"integrator={integrator}").stdout)
        assert obj["input_work"] < 1e-300 and obj["dissipated_energy"] > 0.1, obj
        assert abs(obj["energy_residual"] - ledger_residual(obj)) <= 1e-12, obj
        assert abs(obj["energy_residual"]) < bound, (integrator, obj["energy_residual"])
    # Nothing moves at all: every term is 0 and the ledger closes exactly.
    for arg in ("velocity=1e-300", "duration=1e-300", "ramp_time=1e300"):
        obj = json.loads(run("chain", "--json", "units=reduced", "layers=4", "duration=120", arg).stdout)
        assert obj["input_work"] == 0 and obj["energy_residual"] == 0, (arg, obj)
    # A sliding run: the input is the largest term, the residual the one relative to it.
    obj = json.loads(run("chain", "--json", "units=reduced", "layers=4", "duration=120").stdout)
    rest = obj["input_work"] - obj["dissipated_energy"] - obj["kinetic_energy"] - \
        obj["potential_energy"]
    assert obj["energy_residual"] == rest / obj["input_work"], obj


@case
def deep_slip_plane_is_not_a_surface_layer():
    # N = 10, V0 = 10 ramped over 20 s: interfaces 0 and 4 slide (docs/chain.md, "Where the
    # sliding interfaces sit"); the JSON names the three measures, the summary the deep plane.
    args = ("units=reduced", "layers=10", "velocity=10", "ramp_time=20", "duration=220", "average_time=100")
    obj = json.loads(run("chain", "--json", *args).stdout)
    assert (obj["sliding_interfaces"], obj["top_sliding_interfaces"]) == (2, 1)
    assert (obj["layer_depth"], obj["surface_layer_depth"], obj["moving_depth"]) == (2, 1, 5)
    r = run("chain", "--no-files", *args)
    assert r.returncode == 0, r.stderr
    assert "deep slip planes    1 (interface 4) under locked interfaces, not part of the " \
        "surface layer" in r.stdout
    assert "surface layer       1  (" in r.stdout  # reduced: no unit on the numbers
    assert "units               reduced: every number below is dimensionless" in r.stdout
    assert "dimensionless       gamma = 0.1, v = V/V* = 10 (V* = omega0/k = 1), " \
        "gamma v = 1: eq. (1) expects" in r.stdout


@case
def json_follows_parameters():
    r = run("chain", "--json", *SMALL, "integrator=rk4", "spacing=2.5", "layers=5")
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    assert obj["integrator"] == "rk4" and obj["layers"] == 5 and obj["spacing"] == 2.5
    assert obj["layer_depth"] == 2.5 * obj["sliding_interfaces"]
    # the groups follow docs/chain.md: gamma = alpha/(m omega0), v = k V0/omega0
    r = run("chain", "--json", *SMALL, "sheet_mass=4", "amplitude=9", "period=3.14159265358979",
            "damping=0.3", "velocity=6")
    obj = json.loads(r.stdout)
    omega0 = math.sqrt(9 * 2 / 4)
    assert math.isclose(obj["gamma"], 0.3 / (4 * omega0), rel_tol=1e-12)
    assert math.isclose(obj["reduced_velocity"], 2 * 6 / omega0, rel_tol=1e-12)


@case
def material_default():
    # The default run (units = material): SI quantities, eq. (1)'s estimate next to the layer
    # depth; the layer depth itself is checked against eq. (1) by the validation suite.
    r = run("chain", "--json", "layers=20")
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    assert obj["units"] == "material" and obj["spacing"] == 40e-9
    assert math.isclose(obj["estimated_layer_depth"], 0.41 * 30 / 92e6, rel_tol=1e-12)
    assert math.isclose(obj["layer_depth_ratio"],
                        obj["layer_depth"] / obj["estimated_layer_depth"], rel_tol=1e-12)
    assert obj["normal_stress"] == 60e6 and obj["sliding_velocity"] == 30
    r = run("chain", "--no-files", "layers=20")
    assert "units               material, SI: sheets of d = 40 nm" in r.stdout, r.stdout
    assert "eq. (1)             eta V0 / sigma0 = 133.7 nm; layer depth / eq. (1) = " \
        in r.stdout, r.stdout


@case
def derived_row_given_with_material_units():
    r = run("chain", "--json", "sheet_mass=2")
    assert r.returncode == 2 and r.stdout == "", (r.returncode, r.stdout)
    assert "'sheet_mass' = 2 is given with units = material" in r.stderr, r.stderr
    assert "density x diameter" in r.stderr and "units=reduced" in r.stderr, r.stderr
    r = run("chain", "--json", "units=reduced", "density=7800")
    assert r.returncode == 2 and "'density' = 7800 is given with units = reduced" in r.stderr


@case
def unknown_name_exits_2():
    r = run("chain", "--json", "no_such_parameter=1")
    assert r.returncode == 2, r.returncode
    assert r.stdout == "" and "no_such_parameter" in r.stderr, r.stderr


@case
def bad_values_exit_2_with_library_message():
    for arg, name, value in [("damping=-1", "damping", "-1"),
                             ("integrator=foo", "integrator", "foo"),
                             ("layers=abc", "layers", "abc"),
                             ("duration=inf", "duration", "inf"),
                             ("dt=10", "dt", "10")]:
        r = run("chain", "--json", arg)
        assert r.returncode == 2, (arg, r.returncode)
        assert r.stdout == "", arg
        line = r.stderr.strip()
        assert line.startswith("quasifluid chain: ") and "\n" not in line, line
        assert f"'{name}'" in line and value in line.lower(), (arg, line)


@case
def usage_errors_exit_2():
    for args in [["chain", "notanassignment"], ["chain", "--bogus"], ["nosuchcommand"], [],
                 ["chain", "observe_every=0"], ["chain", "observe_every=x"],
                 ["chain", "--json", "--csv=-"]]:
        r = run(*args)
        assert r.returncode == 2, (args, r.returncode)
        assert r.stderr.strip(), args


@case
def runtime_failure_exits_1():
    r = run("chain", "--json", *SMALL, "--csv=/nonexistent-dir/x.csv")
    assert r.returncode == 1, r.returncode
    assert "/nonexistent-dir/x.csv" in r.stderr


@case
def csv_header_and_rows():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "obs.csv")
        r = run("chain", "--json", *SMALL, "observe_every=700", f"--csv={path}")
        assert r.returncode == 0, r.stderr
        steps = json.loads(r.stdout)["steps"]
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    fields = [k for k, kind in observation_keys()]
    assert rows[0] == fields, rows[0]
    body = rows[1:]
    # A row at step 0, one every 700 steps, and the final state when it is not on the grid.
    expected = 1 + steps // 700 + (1 if steps % 700 else 0)
    assert len(body) == expected, (len(body), expected)
    step_col = [int(row[0]) for row in body]
    assert step_col[0] == 0 and step_col[-1] == steps
    assert all(b > a for a, b in zip(step_col, step_col[1:]))
    assert all(len(row) == len(fields) for row in body)
    for row in body:
        [float(v) for v in row]  # every cell is a number (nan allowed)


@case
def svg_well_formed():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "profile.svg")
        r = run("chain", "--quiet", *SMALL, "--no-files", f"--svg={path}")
        assert r.returncode == 0, r.stderr
        assert r.stdout == "", "--quiet printed something"
        root = ET.parse(path).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    assert root.tag == ns + "svg"
    assert len(root.findall(ns + "circle")) == 13  # one marker per sheet 0..N
    assert root.findall(ns + "path")
    texts = " ".join(t.text or "" for t in root.iter(ns + "text"))
    assert "depth" in texts and "velocity" in texts


@case
def default_run_writes_files_and_summary():
    with tempfile.TemporaryDirectory() as d:
        r = run("chain", *SMALL, cwd=d)
        assert r.returncode == 0, r.stderr
        assert sorted(os.listdir(d)) == ["chain.csv", "chain.svg"], os.listdir(d)
        for word in ["layer depth", "mu =", "sliding interfaces", "verlet", "steps"]:
            assert word in r.stdout, word
    with tempfile.TemporaryDirectory() as d:
        assert run("chain", *SMALL, "--no-files", cwd=d).returncode == 0
        assert run("chain", "--json", *SMALL, cwd=d).returncode == 0
        assert os.listdir(d) == [], os.listdir(d)


@case
def help_lists_every_parameter():
    r = run("chain", "--help")
    assert r.returncode == 0
    lines = r.stdout.splitlines()
    for name in library_params():
        assert any(re.match(rf"\s+{name}\s", line) for line in lines), name
    r = run("chain", "no_such_parameter=1", "--help")  # help wins over a bad argument
    assert r.returncode == 0 and "damping" in r.stdout, r.returncode
    r = run("--help")
    assert r.returncode == 0 and "chain" in r.stdout
    r = run("--version")
    assert r.returncode == 0 and re.search(r"\d+\.\d+\.\d+", r.stdout)


@case
def docs_table_is_current():
    """docs/chain.md holds the output of `quasifluid chain --help-markdown`, verbatim."""
    r = run("chain", "--help-markdown")
    assert r.returncode == 0
    text = open(CHAIN_MD, encoding="utf-8").read()
    m = re.search(r"<!-- chain-help-markdown -->\n(.*?)<!-- /chain-help-markdown -->", text, re.S)
    assert m, "docs/chain.md lacks the chain-help-markdown block"
    assert m.group(1) == r.stdout, "docs/chain.md's table is stale: paste --help-markdown again"
    for name in library_params():
        assert f"| `{name}` |" in r.stdout, name


if __name__ == "__main__":
    sys.exit(main())
