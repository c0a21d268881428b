#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Instructions and simulated memory traffic per automaton-step of the MCA friction set-up.

Timings on a shared machine move by 10-30 % from run to run; cachegrind's counts do not. For
each N of bench_mca's scaling table (square blocks of 50, 100, 200, 400 columns) this runs
`bench_mca run SIDE SIDE S` under `valgrind --tool=cachegrind --cache-sim=yes` for two step
counts and takes the difference, so that creation, warm-up and the first touch of the memory
cancel. Per automaton-step it prints the instructions, the first-level data misses (64-byte
lines) and the last-level misses in bytes: the traffic from memory once the state exceeds the
last-level cache (write-backs are not counted by cachegrind). The caches simulated are this
machine's L1d (48 KiB, 12-way) and, as the last level, --llc bytes (default 32 MiB, 16-way: one
L3 slice of an AMD EPYC); pass --llc 1048576 to see the traffic out of the 1 MiB L2.

Instruction counts that stay flat in N show that the work per automaton is O(1) (the algorithm
is linear); last-level misses that rise with N are the memory-bound share of the cost.

Usage: count_memory.py --bench build/tests/bench/mca/bench_mca [--llc BYTES] [--sizes 50,100]
           [name=value ...]    (passed to bench_mca run: plasticity=radial_return pair_switching=1)
Exit 77 (skipped) when valgrind is missing.
"""
import argparse
import math
import re
import shutil
import subprocess
import sys

# Steps per size: the difference of the two counts is what is reported.
STEPS = {50: (200, 400), 100: (50, 100), 200: (12, 24), 400: (4, 8)}


def counts(valgrind, bench, side, steps, llc, extra):
    cmd = [valgrind, "--tool=cachegrind", "--cache-sim=yes", "--cachegrind-out-file=/dev/null",
           "--I1=32768,8,64", "--D1=49152,12,64", "--LL=%d,16,64" % llc,
           bench, "run", str(side), str(side), str(steps)] + extra
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit("count_memory: %s failed:\n%s" % (" ".join(cmd), out.stderr[-2000:]))

    def field(name):
        m = re.search(r"==\d+== %s:\s+([0-9,]+)" % r"\s+".join(name.split()), out.stderr)
        if not m:
            sys.exit("count_memory: no '%s' in cachegrind's output" % name)
        return int(m.group(1).replace(",", ""))

    return field("I refs"), field("D1 misses"), field("LL misses")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True, help="build/tests/bench/mca/bench_mca")
    ap.add_argument("--llc", type=int, default=32 << 20, help="last-level cache bytes")
    ap.add_argument("--sizes", default="50,100,200,400", help="columns (= rows) per block")
    ap.add_argument("settings", nargs="*", metavar="name=value",
                    help="parameters of the set-up, passed to bench_mca run")
    args = ap.parse_args()
    valgrind = shutil.which("valgrind")
    if not valgrind:
        print("count_memory: valgrind not installed: skipped")
        return 77
    sides = [int(s) for s in args.sizes.split(",")]
    print("friction set-up (bench_mca run: 5 nm, 5 m/s, rotation and viscosity on%s), per "
          "automaton-step, last level %d KiB:"
          % ("".join(", " + v for v in args.settings), args.llc >> 10))
    print("%8s %14s %18s %18s" % ("N", "instructions", "L1d misses (B)", "LL misses (B)"))
    xs, ys = [], []
    for side in sides:
        a, b = STEPS.get(side, (4, 8))
        ca = counts(valgrind, args.bench, side, a, args.llc, args.settings)
        cb = counts(valgrind, args.bench, side, b, args.llc, args.settings)
        # bench_mca run steps S after a warm-up of S/20 + 1 steps.
        steps = (b + b // 20) - (a + a // 20)
        n = side * side
        per = [(y - x) / (n * steps) for x, y in zip(ca, cb)]
        print("%8d %14.1f %18.1f %18.1f" % (n, per[0], 64 * per[1], 64 * per[2]))
        xs.append(math.log(n))
        ys.append(math.log(n * per[0]))
    if len(xs) > 1:
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = (sum((x - mx) * (y - my) for x, y in zip(xs, ys)) /
                 sum((x - mx) ** 2 for x in xs))
        print("instructions per step ~ N^%.3f" % slope)
    return 0


if __name__ == "__main__":
    sys.exit(main())
