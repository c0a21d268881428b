#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`quasifluid chain --checkpoint=PATH checkpoint_every=N` and `--restart=PATH`: saving on
the way changes no result; a run restarted from a checkpoint taken part-way ends with the
uninterrupted run's JSON (every number the same), and says where it started; misuse is an
error naming the option. Usage: test_cli_checkpoint.py QUASIFLUID MAKE_CHECKPOINT"""
import atexit
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tap import case, run_cases  # noqa: E402

QF, MAKE = sys.argv[1], sys.argv[2]
RUN = ["units=reduced", "layers=12", "duration=20"]  # dt 0.005: 4000 steps
DIR = tempfile.mkdtemp(prefix="cli-checkpoint-")
atexit.register(shutil.rmtree, DIR, ignore_errors=True)
RESULT_KEYS = ("started_from", "start_step", "start_time", "checkpoints_written")


def chain(*args, check=True):
    p = subprocess.run([QF, "chain", "--no-files", *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("exit %d: %s" % (p.returncode, p.stderr))
    return p


def results(out):
    j = json.loads(out)
    return {k: v for k, v in j.items() if k not in RESULT_KEYS}, j


@case
def saving_on_the_way_changes_nothing():
    plain, pj = results(chain(*RUN, "--json").stdout)
    path = os.path.join(DIR, "every.qfck")
    saved, sj = results(chain(*RUN, "--json", "--checkpoint=" + path,
                              "checkpoint_every=700").stdout)
    assert plain == saved
    assert pj["checkpoints_written"] == 0 and sj["checkpoints_written"] == 4000 // 700 + 1
    assert pj["started_from"] == "config" and pj["start_step"] == 0
    assert os.path.getsize(path) > 0


@case
def a_restart_ends_as_the_uninterrupted_run():
    plain, _ = results(chain(*RUN, "--json").stdout)
    path = os.path.join(DIR, "part.qfck")
    subprocess.run([MAKE, path, "2100", *RUN], check=True)
    restarted, j = results(chain("--restart=" + path, "--json").stdout)
    assert restarted == plain
    assert j["started_from"] == "checkpoint" and j["start_step"] == 2100
    assert j["start_time"] > 10


@case
def misuse_is_an_error_naming_it():
    p = chain("checkpoint_every=5", check=False)
    assert p.returncode == 2 and "needs --checkpoint" in p.stderr
    path = os.path.join(DIR, "part.qfck")
    p = chain("--restart=" + path, "layers=5", check=False)
    assert p.returncode == 2 and "only duration=" in p.stderr
    p = chain("--restart=" + path, "duration=5", check=False)
    assert p.returncode == 2 and "duration = 5 s ends before" in p.stderr
    p = chain("--restart=" + os.path.join(DIR, "missing.qfck"), check=False)
    assert p.returncode != 0 and "missing.qfck" in p.stderr
    bad = os.path.join(DIR, "bad.qfck")
    with open(path, "rb") as f, open(bad, "wb") as g:
        g.write(f.read()[:-3])
    p = chain("--restart=" + bad, check=False)
    assert p.returncode != 0 and "truncated" in p.stderr
    p = subprocess.run([QF, "wear", "--checkpoint=x"], capture_output=True, text=True)
    assert p.returncode == 2 and "no checkpoints" in p.stderr


run_cases()
