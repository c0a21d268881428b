#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The verlet kernel must give the same state bits in every build: runs each program
(`bench_chain hash LEVEL`) and compares the hashes. Arguments: LEVEL PROGRAM pairs; a program
whose instruction set this CPU lacks exits 77 and is skipped. Prints TAP."""
import subprocess
import sys

pairs = list(zip(sys.argv[1::2], sys.argv[2::2]))
print(f"1..{len(pairs)}")
first = None
failed = False
for i, (level, program) in enumerate(pairs, 1):
    arch = level.split("-tile")[0]
    run = subprocess.run([program, "hash", arch], capture_output=True, text=True, timeout=50)
    out = run.stdout.strip()
    if run.returncode == 77:
        print(f"ok {i} - {level} # SKIP this CPU lacks {level}")
        continue
    if run.returncode != 0:
        print(f"not ok {i} - {level}: exit {run.returncode}: {run.stderr.strip()}")
        failed = True
        continue
    if first is None:
        first = (level, out)
    same = out == first[1]
    failed |= not same
    print(f"{'ok' if same else 'not ok'} {i} - {level}: hash {out} "
          f"({'equal to' if same else 'differs from'} {first[0]} {first[1]})")
sys.exit(1 if failed else 0)
