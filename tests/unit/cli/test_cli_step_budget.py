#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs `quasifluid chain` with settings whose step count cannot be taken and checks that each
fails with a message naming the numbers instead of reporting a run that did not happen.

Usage: test_cli_step_budget.py QUASIFLUID   (output: TAP)

Before, `chain dt=1e-300 --json` exited 0 with "steps": 1 and "time": 12000: the step count
overflowed to 0 and one step covered the whole span. A stepping call takes at most 2^42
steps (QF_MAX_STEPS_PER_CALL, docs/api.md).
"""
import json
import subprocess
import sys

from tap import case, main

QF = sys.argv[1]
BUDGET = "at most 2^42 = 4398046511104 steps"


def run(*args):
    return subprocess.run([QF, *args], capture_output=True, text=True, timeout=30)


def refused(args, needles):
    r = run("chain", "units=reduced", *args, "--json")
    assert r.returncode != 0, f"{args}: exit 0 with {r.stdout[:200]}"
    assert r.stdout.strip() == "", f"{args}: printed a result {r.stdout[:200]}"
    for needle in needles:
        assert needle in r.stderr, f"{args}: {r.stderr!r} lacks {needle!r}"


@case
def fixed_tiny_step():
    refused(["dt=1e-300"], ["(fixed dt)", "12000 s in steps of dt = 1e-300 s", "1.2e+304 steps",
                            BUDGET])
    refused(["dt=1e-300", "integrator=rkf45"], ["1.2e+304 steps", BUDGET])  # output interval
    refused(["dt=1e-300", "integrator=rk8pd"], ["1.2e+304 steps", BUDGET])


@case
def automatic_step_made_tiny():
    # period, bottom damping and sheet mass that make the automatic dt ~1e-300 s, over the
    # default reduced span (the automatic one follows 1/omega0, so it is given)
    for arg in ["period=1e-300", "bottom_damping=1e300", "sheet_mass=1e-300", "velocity=1e300"]:
        refused(["duration=12000", arg], ["(automatic dt)", "12000 s in steps of dt = ", BUDGET])


@case
def the_message_names_what_made_the_automatic_step_tiny():
    # The limit that set dt and its parameters, the binding group of the stability limit
    # (stiffness or damping) named by the value that made it bind.
    causes = {
        "amplitude=1e300": "0.02 rad of omega0 from amplitude = 1e+300",
        "period=1e-300": "0.25 rad of k |V| from velocity = 50, period = 1e-300",
        "velocity=1e300": "0.25 rad of k |V| from velocity = 1e+300",
        "velocity=-1e300": "0.25 rad of k |V| from velocity = -1e+300",
        "damping=1e300": "half the stability limit of damping = 1e+300",
        "bottom_damping=1e300": "half the stability limit of damping = 0.1, bottom_damping = 1e+300",
        "sheet_mass=1e-300": "half the stability limit of damping = 0.1, bottom_damping = 1e-150, "
                             "sheet_mass = 1e-300",
    }
    for arg, cause in causes.items():
        refused(["layers=4", "duration=12000", arg],
                ["(automatic dt)", BUDGET, "; automatic dt = ", cause])


@case
def the_message_names_a_fixed_step():
    refused(["dt=1e-300"], [BUDGET, "; dt = 1e-300 s as configured"])


@case
def spans_beyond_the_budget():
    refused(["duration=1e17"], ["1e+17 s in steps of dt = 0.005 s is 2e+19 steps", BUDGET,
                                "the span is duration = 1e+17 s"])
    refused(["duration=1e30"], ["1e+30 s", BUDGET, "the span is duration = 1e+30 s"])


@case
def a_span_within_the_budget_still_runs():
    r = run("chain", "units=reduced", "layers=4", "duration=2", "average_time=1", "ramp_time=0", "--json")
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    assert obj["steps"] == 400 and obj["time"] == 2, (obj["steps"], obj["time"])


if __name__ == "__main__":
    sys.exit(main())
