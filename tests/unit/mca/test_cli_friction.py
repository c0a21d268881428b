#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`quasifluid friction`: the --json contract (keys and types read from docs/cli.md), the
readouts against the profile they come from, the CSV of observations, no progress line off a
terminal and one on a terminal, a run without a steady part (nulls and the reason on stderr),
bad input, and SIGINT sent to a running child (status 130, the JSON of what it had).

Usage: test_cli_friction.py QUASIFLUID DOCS_CLI_MD   (output: TAP)
"""
import csv
import json
import math
import os
import pty
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
import contract  # noqa: E402
from contract import check_type  # noqa: E402
from tap import case, run_cases  # noqa: E402

QF, CLI_MD = (os.path.abspath(p) for p in sys.argv[1:3])
# A small scene that slips at once and settles within 8 000 steps (16 x 16 automata,
# V0 = 100 m/s, plasticity and pair switching, an absorbing band): its bonds break within the
# first 40 ps and a few weld.
SCENE = ["columns=16", "rows=16", "ramp_time=2e-12", "velocity_noise=1", "seed=3",
         "velocity=100", "absorbing_rows=4", "plasticity=radial_return", "pair_switching=1",
         "sample_every=10"]
STEADY = SCENE + ["duration=1.2e-10"]
KEYS = contract.documented_keys(CLI_MD, "friction-keys")
PROFILE_KEYS = contract.documented_keys(CLI_MD, "friction-profile-keys")


def run(*args, **kw):
    return subprocess.run([QF, "friction", *args], capture_output=True, text=True, timeout=60,
                          **kw)


def check_object(obj, keys):
    assert list(obj) == [k for k, _ in keys], (list(obj), keys)
    for key, kind in keys:
        check_type(key, kind, obj[key])


def steady():
    """The steady run's JSON and its CSV rows (one run for the cases that read them)."""
    if not hasattr(steady, "obj"):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "obs.csv")
            r = run("--json", "--csv=" + path, *STEADY)
            assert r.returncode == 0, r.stderr
            assert r.stderr == "", r.stderr  # no progress line off a terminal
            steady.obj = json.loads(r.stdout)
            steady.rows = list(csv.DictReader(open(path)))
    return steady.obj


@case
def json_keys_are_the_documented_ones():
    obj = steady()
    check_object(obj, KEYS)
    assert obj["profile"], obj
    for point in obj["profile"]:
        check_object(point, PROFILE_KEYS)
    assert len(obj["profile"]) == 16


@case
def readouts_are_those_of_the_run():
    obj = steady()
    # whole steps of dt, the last at or after the duration
    dt = obj["simulated_time"] / obj["steps"]
    assert 1.2e-10 <= obj["simulated_time"] < 1.2e-10 + dt * (1 + 1e-9), obj["simulated_time"]
    assert obj["automata"] == 256
    assert obj["steps"] > 0 and obj["automaton_steps_per_second"] > 0
    assert 0 < obj["steady_from"] < obj["simulated_time"]
    assert obj["friction_coefficient_error"] > 0
    assert obj["breaks"] > 0 and obj["welds"] > 0
    # eq. (1) at the defaults' viscosity and ultimate strength, V0 = 100 m/s
    assert abs(obj["eq1_layer_depth"] / (0.41 * 100 / 552e6) - 1) < 1e-12, obj
    # the thicknesses are those of the printed velocity profile (linear between bins)
    prof = obj["profile"]
    depth = [p["depth"] for p in prof]
    pitch = depth[0] - depth[1]
    assert abs(pitch / (2.5e-9 * math.sqrt(3) / 2) - 1) < 1e-12
    u = [p["velocity"] / 100.0 for p in prof]
    integral = 0.0
    for k in range(15):
        a, b = u[k], u[k + 1]
        integral += pitch * ((a + b) / 2 - (a * a + a * b + b * b) / 3)
    assert abs(6 * integral / obj["layer_depth_integral"] - 1) < 1e-9, (6 * integral, obj)
    lo = next(k for k in range(16) if u[k] >= 0.1)
    hi = next(k for k in range(15, -1, -1) if u[k] <= 0.9)
    ylo = (lo - 1 + (0.1 - u[lo - 1]) / (u[lo] - u[lo - 1])) * pitch
    yhi = (hi + (0.9 - u[hi]) / (u[hi + 1] - u[hi])) * pitch
    assert abs((yhi - ylo) / obj["layer_depth"] - 1) < 1e-9, (yhi - ylo, obj["layer_depth"])
    # the layer lies inside the domain; the base does not move
    assert 0 < obj["layer_depth"] < 15 * pitch
    assert abs(prof[0]["velocity"]) < 0.1


@case
def observations_as_csv():
    obj = steady()
    rows = steady.rows
    assert len(rows) == obj["steps"] // 10, len(rows)
    assert [float(r["step"]) for r in rows[:2]] == [10, 20]
    assert math.isnan(float(rows[0]["layer_depth"]))  # no steady window yet
    last = rows[-1]
    assert float(last["time"]) <= obj["simulated_time"]
    # the last row is the window's steady means as the run had them then
    assert math.isfinite(float(last["friction_coefficient"])), last


@case
def text_summary_and_progress_on_a_terminal():
    # stderr a terminal: the progress line (always written once at the end)
    master, slave = pty.openpty()
    p = subprocess.Popen([QF, "friction", *STEADY], stdout=subprocess.PIPE, stderr=slave,
                         text=True)
    os.close(slave)
    out = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    summary = p.stdout.read()
    assert p.wait(timeout=60) == 0
    os.close(master)
    assert "friction       mu = " in summary and "layer" in summary, summary
    text = out.decode()
    assert "\rfriction: t = " in text and "steps/s" in text and "left, mu = " in text, text
    assert "h = " in text


@case
def no_steady_part_is_null_with_its_reason():
    r = run("--json", *SCENE, "duration=3e-12")
    assert r.returncode == 0, (r.returncode, r.stderr)
    assert "no steady readouts" in r.stderr and "samples" in r.stderr, r.stderr
    obj = json.loads(r.stdout)
    check_object(obj, KEYS)
    for key in ("layer_depth", "layer_depth_integral", "friction_coefficient",
                "friction_coefficient_error", "shear_stress", "steady_from"):
        assert obj[key] is None, (key, obj[key])
    assert all(p["velocity"] is None for p in obj["profile"])


@case
def snapshots_every_n_steps_change_no_result():
    args = [*SCENE, "duration=1e-11"]
    plain = run("--json", *args)
    assert plain.returncode == 0, plain.stderr
    with tempfile.TemporaryDirectory() as tmp:
        pattern = os.path.join(tmp, "snap_#####.xyz")
        r = run("--json", "snapshot=" + pattern, "snapshot_every=15", *args)
        assert r.returncode == 0, r.stderr
        obj = json.loads(r.stdout)
        names = sorted(os.listdir(tmp))
        # the start and every 15 steps of the run (sample_every = 10: the observer runs every 5)
        steps = [int(n[5:10]) for n in names]
        assert steps == list(range(0, obj["steps"] + 1, 15)), (steps, obj["steps"])
        with open(os.path.join(tmp, names[-1])) as f:
            count = int(f.readline())
            header = f.readline()
            rows = f.read().splitlines()
        assert count == obj["automata"] and len(rows) == count, (count, len(rows))
        assert "step=%d" % steps[-1] in header and "Lattice=" in header, header
        vtk = run("snapshot=" + os.path.join(tmp, "v_#.vtk"), "snapshot_every=1000", *args)
        assert vtk.returncode == 0, vtk.stderr
        with open(os.path.join(tmp, "v_0.vtk")) as f:
            assert f.readline().startswith("# vtk DataFile")
    ignore = ("automaton_steps_per_second",)  # wall time
    assert {k: v for k, v in obj.items() if k not in ignore} == \
        {k: v for k, v in json.loads(plain.stdout).items() if k not in ignore}
    for args, words in ((["snapshot=a_#.xyz"], "snapshot_every"),
                        (["snapshot_every=10"], "snapshot"),
                        (["snapshot=a.xyz", "snapshot_every=10"], "#"),
                        (["snapshot=a_#.png", "snapshot_every=10"], ".xyz"),
                        (["snapshot=a_#.xyz", "snapshot_every=0"], "snapshot_every")):
        r = run(*SCENE, "duration=1e-12", *args)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        assert words in r.stderr and r.stdout == "", (args, r.stderr)
    r = run(*SCENE, "duration=1e-12", "snapshot=/nonexistent/dir/a_#.xyz", "snapshot_every=5")
    assert r.returncode == 1 and "/nonexistent/dir" in r.stderr, (r.returncode, r.stderr)


@case
def a_run_split_at_a_checkpoint_goes_on_bit_for_bit():
    with tempfile.TemporaryDirectory() as tmp:
        whole, first, second = (os.path.join(tmp, n) for n in ("a.qfc", "b.qfc", "c.qfc"))
        r = run("--json", "--checkpoint=" + whole, *SCENE, "duration=2e-11")
        assert r.returncode == 0, r.stderr
        a = json.loads(r.stdout)
        assert a["started_from"] == "config" and a["checkpoints_written"] == 1
        r = run("--json", "--checkpoint=" + first, "checkpoint_every=7", *SCENE,
                "duration=1e-11")
        assert r.returncode == 0, r.stderr
        b = json.loads(r.stdout)
        assert b["checkpoints_written"] == -(-b["steps"] // 7), b  # every 7 steps and the end
        r = run("--json", "--restart=" + first, "--checkpoint=" + second, "duration=2e-11")
        assert r.returncode == 0, r.stderr
        c = json.loads(r.stdout)
        assert c["started_from"] == "checkpoint" and c["steps"] == a["steps"], (a, c)
        assert c["simulated_time"] == a["simulated_time"]
        assert open(whole, "rb").read() == open(second, "rb").read()  # the same state, bit for bit
        for args, words in ((["--restart=" + first, "duration=2e-11", "columns=8"], "config"),
                            (["--restart=" + first, "duration=2e-11", "preset=soft"], "config"),
                            (["--restart=" + first], "duration="),
                            (["--restart=" + first, "duration=5e-12"], "ends before"),
                            (["checkpoint_every=5", *SCENE], "--checkpoint"),
                            (["--restart=" + os.path.join(tmp, "none.qfc"), "duration=1"],
                             "none.qfc")):
            r = run(*args)
            assert r.returncode in (1, 2) and words in r.stderr, (args, r.returncode, r.stderr)
            assert r.stdout == "", (args, r.stdout)


@case
def bad_input_is_refused():
    for args, words in ((["preset=bogus"], "fig2 and soft"),
                        (["sample_every=0"], "sample_every"),
                        (["duration=-1"], "duration"),
                        (["boundary=periodic"], "boundary"),
                        (["columns=-3"], "columns"),
                        (["no_such=1"], "no_such"),
                        (["dt=1e-300"], "max_steps"),
                        (["youngs_modulus=1e24"], "youngs_modulus"),
                        (["preset=soft", "columns=8"], "preset = soft")):
        r = run(*args)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        assert words in r.stderr and r.stdout == "", (args, r.stderr)


@case
def sigint_stops_cleanly_and_writes_what_it_has():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "obs.csv")
        p = subprocess.Popen([QF, "friction", "--json", "--csv=" + path, *SCENE,
                              "duration=1e-6"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        # wait for the run to be under way (the CSV has rows), then interrupt it
        deadline = time.time() + 30
        while time.time() < deadline:
            if os.path.exists(path) and os.path.getsize(path) > 2000:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        rows = list(csv.DictReader(open(path)))
    assert p.returncode == 130, (p.returncode, err)
    assert "interrupted at t = " in err, err
    obj = json.loads(out)
    check_object(obj, KEYS)
    assert 0 < obj["simulated_time"] < 1e-6
    assert obj["steps"] > 0 and rows
    assert float(rows[-1]["step"]) <= obj["steps"]


run_cases()
