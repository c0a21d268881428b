#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every parameter of every command with hostile values: no silent wrong answer.

Usage: test_cli_sweep.py QUASIFLUID DOCS_DIR SHARD/SHARDS [SANITIZE]   (output: TAP)

The commands come from `quasifluid --help`, their parameters (the model's table as the command
uses it, and the command's own names) from `quasifluid <command> --help`, so a new command or
parameter is swept without a change here. Each parameter gets NaN, +-Inf, 0, -1, +-1e300,
+-1e-300 and the bounds of its table row (every choice and an unknown one for a choice), one
at a time, on top of a short run of the command (small sizes, short durations scaled from the
defaults); the short run itself is a case too. Each run must either
  - exit 0 with a --json object in which every number is finite; a key documented `nullable`
    (docs/*.md) may be null only where the command's short run without the swept value has it
    null too, or where the swept value is 0 or a choice (the documented cases: v = 0, an
    adaptive integrator's infinite stability limit), never from a finite value by overflow;
  - or exit 1 or 2 with a message on stderr that names the parameter.
A crash, a timeout, an exit 0 with a null or non-finite number, or a message that does not
name the parameter fails the case. The cases are split into SHARDS so that each test stays
short; the union of the shards is every case.
"""
import concurrent.futures
import glob
import json
import math
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile

QF = os.path.abspath(sys.argv[1])
DOCS = os.path.abspath(sys.argv[2])
SHARD, SHARDS = (int(x) for x in sys.argv[3].split("/"))
# Under sanitizers the sweep would take minutes: one shard of eight took 20 s of CPU (48 s on
# a loaded machine) with address,undefined against 1.9 s (5.6 s) optimised.
SANITIZED = len(sys.argv) > 4 and sys.argv[4] not in ("", "none")
# A short run takes well under a second of CPU, a bound such as crank_steps=1e7 about two.
# The limit is CPU time, so that a loaded machine does not fail a case; the wall-clock
# timeout only backs it up.
CPU_LIMIT = 10  # s
TIMEOUT = 120  # s

SWEEP = ["nan", "inf", "-inf", "0", "-1", "1e300", "-1e300", "1e-300", "-1e-300"]
# Short runs: sizes named here, durations a fraction of their defaults (see short_run).
SIZES = {
    # The chain's times default to auto (multiples of 1/omega0): a hundredth of the default
    # material run's 150.6 ns, 37.6 ns and 37.6 ns, given explicitly.
    "chain": {"layers": "4", "duration": "1.5e-9", "ramp_time": "3.8e-10",
              "average_time": "3.8e-10"},
    "engine": {"crank_steps": "360", "profile_points": "41"},
    "surface": {"points": "64", "steps": "2"},
    "mca": {"columns": "6", "rows": "6", "steps": "2"},
    "friction": {"columns": "8", "rows": "8"},
}
SHORTEN = ["duration", "ramp_time", "average_time"]  # divided by 100 when they have a default
ROW = re.compile(r"^  (\S+)\s+(\S+)\s+(\S+)\s+([\[(]\S+, \S+[\])]|\S*\|\S*)?")


def limit_cpu():
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT, CPU_LIMIT + 5))  # SIGXCPU, then SIGKILL


def run(command, args, cwd):
    try:
        r = subprocess.run([QF, command, *args], capture_output=True, text=True, cwd=cwd,
                           timeout=TIMEOUT, preexec_fn=limit_cpu)
        return r.returncode, r.stdout, r.stderr
    except subprocess.TimeoutExpired:
        return None, "", ""


def commands():
    """The model commands (the "commands:" list; those on a saved state have no parameters)."""
    out = subprocess.run([QF, "--help"], capture_output=True, text=True).stdout
    return re.findall(r"^  ([a-z]+)\s", out.split("commands:\n")[1].split("\n\n")[0], re.M)


def parameters(command):
    """(name, default, bounds) of the command's --help: table rows it uses and its own names."""
    out = subprocess.run([QF, command, "--help"], capture_output=True, text=True).stdout
    rows, section = [], False
    for line in out.splitlines():
        if line.startswith("parameters of"):
            section = True
        elif not line.startswith("  "):
            section = False
        elif section:
            m = ROW.match(line)
            if m and m.group(1) != "name":
                rows.append((m.group(1), m.group(3), m.group(4) or ""))
    assert len(rows) >= 3, (command, out)
    return rows


def bound_values(bounds):
    """The finite ends of "(lo, hi)" / "[lo, hi]", or every choice and an unknown one."""
    if "|" in bounds:
        return bounds.split("|") + ["no_such_choice"]
    lo, hi = bounds[1:-1].split(", ")
    return [v for v in (lo, hi) if v not in ("inf", "-inf")]


def short_run(command, rows):
    args = dict(SIZES.get(command, {}))
    for name, default, _ in rows:
        if name in SHORTEN and re.fullmatch(r"[0-9.e+-]+", default):
            args[name] = repr(float(default) / 100)
    return args


def documented_nullable():
    keys = set()
    for path in glob.glob(os.path.join(DOCS, "*.md")):
        text = open(path, encoding="utf-8").read()
        keys.update(re.findall(r"^- `([a-z_0-9]+)`: nullable", text, re.M))
    return keys


def bad_numbers(value, path=""):
    """(path, leaf key, value) of every null or non-finite number in a JSON value."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from bad_numbers(v, f"{path}.{k}" if path else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from bad_numbers(v, f"{path}[{i}]")
    elif value is None or (isinstance(value, float) and not math.isfinite(value)):
        leaf = re.sub(r"(\[\d+\])+$", "", path).split(".")[-1]
        yield path, leaf, value


def json_nulls(stdout):
    """The leaf keys that are null or non-finite in a JSON text (None if it is not JSON)."""
    try:
        return {leaf for _, leaf, _ in bad_numbers(json.loads(stdout))}
    except ValueError:
        return None


def judge(case, result, baseline_nulls, nullable):
    """None if the run keeps the contract, else what went wrong (one line)."""
    command, name, value, choice = case
    code, out, err = result
    if code is None:
        return f"no result within {TIMEOUT} s"
    if code == -signal.SIGXCPU:
        return f"more than {CPU_LIMIT} s of CPU for a short run"
    if code < 0:
        return f"killed by signal {-code}"
    if code == 0:
        try:
            obj = json.loads(out)
        except ValueError:
            return "exit 0 without a JSON object on stdout"
        for path, leaf, v in bad_numbers(obj):
            allowed = leaf in nullable and v is None and (
                leaf in baseline_nulls or choice or value in ("0", "-0"))
            if not allowed:
                return f"exit 0 with {path} = {json.dumps(v) if v is None else v}"
        return None
    if code not in (1, 2):
        return f"exit status {code}"
    if name is None:
        return f"exit {code}: {err.strip()}"
    if not re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", err):
        first = err.strip().splitlines()[0] if err.strip() else "(no message)"
        return f"exit {code}, message does not name {name}: {first}"
    return None


def cases():
    out = []
    for command in commands():
        rows = parameters(command)
        out.append((command, None, None, True))  # the short run: documented nulls only
        for name, default, bounds in rows:
            choice = "|" in bounds
            values = ([] if choice else SWEEP) + (bound_values(bounds) if bounds else [])
            for value in dict.fromkeys(values):
                out.append((command, name, value, choice and value != "no_such_choice"))
    return out


def main():
    if SANITIZED:
        print("1..0 # SKIP the sweep runs about 1 100 processes: too slow under sanitizers")
        return 0
    every = cases()
    mine = [c for i, c in enumerate(every) if i % SHARDS == SHARD - 1]
    nullable = documented_nullable()
    with tempfile.TemporaryDirectory() as d:
        short, baseline = {}, {}
        for command in dict.fromkeys(c[0] for c in mine):
            short[command] = short_run(command, parameters(command))
            args = [f"{k}={v}" for k, v in short[command].items()] + ["--json"]
            code, out, err = run(command, args, d)
            baseline[command] = (json_nulls(out) or set()) if code == 0 else set()

        def one(case):
            command, name, value, _ = case
            args = dict(short[command])
            if name is not None:
                args[name] = value
            return run(command, [f"{k}={v}" for k, v in args.items()] + ["--json"], d)

        workers = min(2, os.cpu_count() or 1)
        with concurrent.futures.ThreadPoolExecutor(workers) as pool:
            outcomes = list(pool.map(one, mine))
    print(f"1..{len(mine)}")
    failed = 0
    for i, (case, result) in enumerate(zip(mine, outcomes), 1):
        command, name, value, _ = case
        problem = judge(case, result, baseline[command], nullable)
        label = f"{command} {name}={value}" if name else f"{command} (short run)"
        if problem is None:
            print(f"ok {i} - {label}")
        else:
            failed += 1
            print(f"not ok {i} - {label}: {problem}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
