#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs `quasifluid wear` and `quasifluid engine` as a toolchain would and checks their contract.

Usage: test_cli_wear.py QUASIFLUID LIST_WEAR_PARAMS DOCS_WEAR_MD DUTY_CYCLE_CSV   (output: TAP)

The --json keys are read from the `wear-keys` and `engine-keys` blocks of docs/wear.md and the
parameter names from the library (LIST_WEAR_PARAMS), so neither is copied here. The values are
checked against the formulas of docs/physics-wear.md §1 and §6 for the inputs given on the command line.
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import contract
from contract import check_type
from tap import case, main

QF, LIST_PARAMS, WEAR_MD, DUTY = (os.path.abspath(p) for p in sys.argv[1:5])


def run(*args, cwd=None):
    return subprocess.run([QF, *args], capture_output=True, text=True, cwd=cwd, timeout=30)


def documented_keys(block):
    keys = contract.documented_keys(WEAR_MD, block)
    assert len(keys) >= 5, keys
    return keys


def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * abs(b)


@case
def wear_json_contract_and_formula():
    # v = 8.6 m/s, P = 1 MPa, sigma_y = 250 MPa, L = 1.5 mm, h = 20 nm: 22 nm/h (docs/physics-wear.md §2)
    args = ["velocity=8.6", "pressure=1e6", "yield_stress=250e6", "zone_length=1.5e-3",
            "layer_depth=20e-9", "duration=7200"]
    r = run("wear", "--json", *args)
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    for key, kind in documented_keys("wear-keys"):
        assert key in obj, f"--json lacks {key}"
        check_type(key, kind, obj[key])
    v, P, sy, L, h = 8.6, 1e6, 250e6, 1.5e-3, 20e-9
    assert close(obj["wear_velocity"], v * (P / sy) * (h / L) ** 2)
    assert close(obj["diffusion_coefficient"], h * v / 2)
    assert close(obj["escape_time"], L * L / (h * v))
    assert close(obj["contact_fraction"], P / sy)
    assert close(obj["layer_depth"], h)
    assert close(obj["worn_depth"], obj["wear_velocity"] * 7200)
    assert abs(obj["wear_rate_nm_per_hour"] - 22.0) < 0.05
    assert obj["sensitivity"]["zone_length"] == -2 and obj["sensitivity"]["layer_depth"] == 2
    for key in ["shear_stress", "friction_coefficient", "kinetic_energy", "input_work"]:
        assert key not in obj, key  # the wear model does not compute them: no null keys


@case
def wear_eq1_and_montecarlo():
    r = run("wear", "--json", "layer_depth_source=eq1", "velocity=5")
    obj = json.loads(r.stdout)
    assert r.returncode == 0 and close(obj["layer_depth"], 0.41 * 5 / 552e6)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "exit.csv")
        r = run("wear", "--json", "model=montecarlo", "zone_length=64e-8", "layer_depth=1e-8",
                "particles=4000", f"--csv={path}")
        assert r.returncode == 0, r.stderr
        obj = json.loads(r.stdout)
        mc = obj["monte_carlo"]
        # 1D lattice renewal rate of a uniform layer: 6 M/(M+1), M = 64; 5 standard errors
        assert abs(mc["prefactor"] - 6 * 64 / 65) < 5 * mc["prefactor_stderr"], mc
        assert close(obj["prefactor"], mc["prefactor"])
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        assert rows[0] == ["exit_time"] and len(rows) == 4001


@case
def wear_bad_values_exit_2_with_library_message():
    for arg, name in [("velocity=0", "velocity"), ("velocity=-3", "velocity"),
                      ("pressure=nan", "pressure"), ("pressure=5e8", "pressure"),
                      ("zone_length=1e-9", "zone_length"), ("layer_depth=inf", "layer_depth"),
                      ("model=exact", "model"), ("contact_fraction=2", "contact_fraction"),
                      ("no_such=1", "no_such")]:
        r = run("wear", "--json", arg)
        assert r.returncode == 2, (arg, r.returncode)
        assert r.stdout == "", arg
        line = r.stderr.strip()
        assert line.startswith("quasifluid wear: ") and "\n" not in line, line
        assert name in line, (arg, line)
    # the default zone is 75000 cells: over the budget; the refusal names the choice that
    # asked for the run, the budget, and the way to a prefactor for a real zone
    r = run("wear", "model=montecarlo")
    assert r.returncode == 2 and r.stderr.startswith("quasifluid wear: model = montecarlo: "), \
        r.stderr
    for named in ["max_particle_steps = 2e+09", "zone_length", "prefactor=<value>"]:
        assert named in r.stderr, (named, r.stderr)


@case
def engine_json_contract_and_profile():
    r = run("engine", "--json")
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    for key, kind in documented_keys("engine-keys"):
        assert key in obj, f"--json lacks {key}"
        check_type(key, kind, obj[key])
    prof = obj["profile"]
    assert len(prof) == 401 and all(set(p) == {"position", "wear_velocity"} for p in prof)
    # the documented default input set: 0.1-10 nm/h, peak in the TDC zone
    assert 0.1 <= obj["mean_wear_nm_per_hour"] <= 10, obj["mean_wear_nm_per_hour"]
    assert close(obj["mean_wear_nm_per_hour"], obj["mean_wear_velocity"] * 3.6e12)
    top = max(prof, key=lambda p: p["wear_velocity"])
    assert -0.00075 <= top["position"] <= 0.0015, top
    assert close(obj["mean_piston_speed"], 8.6) and abs(obj["max_piston_speed"] - 14.1) < 0.05


@case
def engine_per_pass_law():
    # constant pressure 1 MPa, all boundary contact: mid stroke loses c h^2/b per pass (§9.1)
    r = run("engine", "--json", "ring_pressure=1e6", "gas_pressure_peak=0",
            "boundary_fraction=1", "film_velocity=0", "layer_depth=20e-9", "ring_width=1.5e-3",
            "yield_stress=250e6")  # the grey-iron liner of the worked example
    obj = json.loads(r.stdout)
    dz = (1e6 / 250e6) * (20e-9) ** 2 / 1.5e-3
    assert close(obj["mid_stroke_wear_per_pass"], dz, 1e-4), obj["mid_stroke_wear_per_pass"]
    assert abs(obj["mid_stroke_wear_velocity"] * 3.6e12 - 0.38) < 0.01


@case
def engine_table_files_and_errors():
    with tempfile.TemporaryDirectory() as d:
        r = run("engine", f"pressure_table={DUTY}", cwd=d)
        assert r.returncode == 0, r.stderr
        assert sorted(os.listdir(d)) == ["engine.csv", "engine.svg"], os.listdir(d)
        assert "nm/h" in r.stdout
        with open(os.path.join(d, "engine.csv"), newline="") as f:
            rows = list(csv.reader(f))
        assert rows[0] == ["position", "wear_velocity", "wear_nm_per_hour"] and len(rows) == 402
        root = ET.parse(os.path.join(d, "engine.svg")).getroot()
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        bad = os.path.join(d, "bad.csv")
        with open(bad, "w") as f:
            f.write("crank_angle_deg,gas_pressure_pa\n0,1e6\n360,2e6\n200,1e6\n720,1e6\n")
        r = run("engine", "--json", f"pressure_table={bad}")
        assert r.returncode == 2 and "strictly increasing" in r.stderr, r.stderr
        assert r.stderr.startswith(f"quasifluid engine: pressure_table = '{bad}': "), r.stderr
        # the message names the parameter as typed, and the path once
        for value in [os.path.join(d, "missing.csv"), "nan", "-1", "1e-300"]:
            r = run("engine", "--json", f"pressure_table={value}")
            assert r.returncode == 2 and r.stdout == "", (value, r.returncode)
            assert r.stderr == f"quasifluid engine: pressure_table = '{value}': cannot open: " \
                "No such file or directory\n", r.stderr
    for arg, name in [("rod_length=0.04", "rod_length"), ("rpm=0", "rpm"),
                      ("ring_width=-1", "ring_width"), ("stroke=nan", "stroke"),
                      ("zone_length=1e-3", "ring_width")]:
        r = run("engine", "--json", arg)
        assert r.returncode == 2 and r.stdout == "", arg
        assert r.stderr.startswith("quasifluid engine: ") and name in r.stderr, (arg, r.stderr)
    r = run("engine", "--json", "--csv=/nonexistent-dir/x.csv")
    assert r.returncode == 1 and "/nonexistent-dir/x.csv" in r.stderr


@case
def results_that_cannot_be_finite_are_errors():
    # never exit 0 with a null in the JSON: the overflow is named instead
    for cmd, args, named in [
            ("wear", ["velocity=1e300", "duration=1e300"], "worn depth overflows"),
            ("wear", ["zone_length=1e300"], "escape_time overflows"),
            ("engine", ["ring_width=1e300"], "escape_time overflows"),
            ("wear", ["velocity=1e-320"], "step_time overflows")]:
        r = run(cmd, "--json", *args)
        assert r.returncode != 0 and r.stdout == "", (cmd, args, r.returncode, r.stdout)
        assert named in r.stderr, (cmd, args, r.stderr)
    r = run("engine", "--json", "ring_width=1e-300")  # names what the engine user set
    assert r.returncode == 2 and "'ring_width' = 1e-300" in r.stderr, r.stderr


@case
def prefactor_given_and_reported():
    base = ["velocity=8.6", "zone_length=1.5e-3", "layer_depth=20e-9"]
    one = json.loads(run("wear", "--json", *base).stdout)
    assert one["prefactor"] == 1 and one["prefactor_source"] == "analytic"
    r = run("wear", "--json", *base, "prefactor=5.9")
    assert r.returncode == 0, r.stderr
    six = json.loads(r.stdout)
    assert six["prefactor"] == 5.9 and six["prefactor_source"] == "given"
    assert close(six["wear_velocity"], 5.9 * one["wear_velocity"])
    assert close(six["paper_wear_velocity"], one["paper_wear_velocity"])
    r = run("wear", "model=montecarlo", "prefactor=5.9")
    assert r.returncode == 2 and "'prefactor' = 5.9" in r.stderr, r.stderr
    # the Monte Carlo's advice for a real zone names the parameter that carries its result
    # and, as the engine sets zone_length itself, says where the small zone is run
    r = run("engine", "model=montecarlo")
    assert r.returncode == 2 and "prefactor=" in r.stderr, r.stderr
    assert r.stderr.startswith("quasifluid engine: model = montecarlo: "), r.stderr
    assert "`quasifluid wear model=montecarlo zone_length=<small>`" in r.stderr, r.stderr
    eng = json.loads(run("engine", "--json", "prefactor=5.9").stdout)
    ref = json.loads(run("engine", "--json").stdout)
    assert eng["prefactor_source"] == "given" and ref["prefactor_source"] == "analytic"
    assert close(eng["mean_wear_velocity"], 5.9 * ref["mean_wear_velocity"], 1e-9)
    assert "prefactor 5.9 (given)" in run("engine", "--no-files", "prefactor=5.9").stdout


def engine_with_table(d, name, content):
    path = os.path.join(d, name)
    with open(path, "wb") as f:
        f.write(content)
    return run("engine", "--json", "--no-files", f"pressure_table={path}")


@case
def pressure_tables_that_say_nothing_or_too_much_are_refused():
    with tempfile.TemporaryDirectory() as d:
        for name, content, named in [
                ("empty.csv", b"", "0 data rows"),
                ("header.csv", b"crank_angle_deg,gas_pressure_pa\n", "a header and comments"),
                ("comments.csv", b"# nothing\n\n   \n", "0 data rows"),
                ("one.csv", b"0,1e6\n", "1 data row"),
                ("binary.bin", bytes(range(256)) * 4, "NUL byte"),
                ("control.csv", b"0,1e6\n\x01\x02,3\n720,1e6\n", "byte 0x01"),
                ("three.csv", b"0,1e6\n15,1,2\n720,1e6\n", "line 2: more than 2 fields"),
                ("empty_field.csv", b"0,1e6\n15,\n720,1e6\n", "line 2: an empty field"),
                ("junk.csv", b"0,1e6\n15,2e6x\n720,1e6\n", "line 2, field 2"),
                ("inf.csv", b"0,1e6\n15,inf\n720,1e6\n", "not a finite number"),
                ("huge.csv", b"0,1e6\n15,1e999\n720,1e6\n", "overflows"),
                ("tiny.csv", b"0,1e6\n15,1e-999\n720,1e6\n", "underflows"),
                ("second_header.csv", b"a,b\n0,1e6\nc,d\n720,1e6\n", "line 3, field 1"),
                ("down.csv", b"0,1e6\n360,1e6\n200,1e6\n720,1e6\n", "strictly increasing"),
                ("span.csv", b"0,1e6\n700,1e6\n", "span")]:
            r = engine_with_table(d, name, content)
            assert r.returncode == 2 and r.stdout == "", (name, r.returncode, r.stdout[:80])
            assert named in r.stderr and name in r.stderr, (name, r.stderr)
            assert r.stderr.startswith("quasifluid engine: pressure_table = '"), r.stderr


@case
def pressure_table_separators_and_long_comments():
    # the accepted separators give the same table; a comment of any length stays a comment
    with tempfile.TemporaryDirectory() as d:
        ref = None
        for name, sep in [("comma.csv", ","), ("semicolon.csv", ";"), ("space.txt", " "),
                          ("tab.tsv", "\t"), ("spaced.csv", " , ")]:
            rows = ["angle%sPa" % sep, "0%s0" % sep, "360%s2e6" % sep, "720%s0" % sep]
            r = engine_with_table(d, name, ("\r\n".join(rows) + "\r\n").encode())
            assert r.returncode == 0, (name, r.stderr)
            obj = json.loads(r.stdout)
            ref = ref or obj["mean_pressure"]
            assert obj["mean_pressure"] == ref, (name, obj["mean_pressure"], ref)
        # gas 0 throughout: the mean is the ring pressure (0.25 MPa) however long the comment,
        # even when its tail looks like a row
        comment = b"# " + b"x" * 600 + b" 360,5e6\n"
        r = engine_with_table(d, "long.csv", comment + b"0,0\n" + comment + b"720,0\n")
        assert r.returncode == 0, r.stderr
        assert close(json.loads(r.stdout)["mean_pressure"], 250000, 1e-12)
        # a subnormal is a number
        r = engine_with_table(d, "subnormal.csv", b"0,4e-320\n720,0\n")
        assert r.returncode == 0, r.stderr


@case
def help_lists_every_parameter_and_docs_current():
    names = subprocess.run([LIST_PARAMS], capture_output=True, text=True,
                           check=True).stdout.split()
    assert len(names) > 20
    for command in ["wear", "engine"]:
        r = run(command, "--help")
        assert r.returncode == 0
        for name in names:
            assert any(re.match(rf"\s+{name}\s", line) for line in r.stdout.splitlines()), name
    r = run("wear", "--help-markdown")
    text = open(WEAR_MD, encoding="utf-8").read()
    m = re.search(r"<!-- wear-help-markdown -->\n(.*?)<!-- /wear-help-markdown -->", text, re.S)
    assert m, "docs/wear.md lacks the wear-help-markdown block"
    assert m.group(1) == r.stdout, "docs/wear.md's table is stale: paste --help-markdown again"
    r = run("--help")
    assert "wear" in r.stdout and "engine" in r.stdout


if __name__ == "__main__":
    sys.exit(main())
