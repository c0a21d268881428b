#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`quasifluid mca`: the --json contract (the keys and types of the mca-keys block of
docs/cli.md), the measured plane-strain constants within 1 %, the energy ledger of a plastic
loading, and bad input exiting 2 with the library's message. TAP output; python3 standard library only."""
import json
import math
import os
import re
import subprocess
import sys

exe = sys.argv[1]
results = []
CLI_MD = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "docs",
                      "cli.md")


def mca_keys():
    """The --json keys and their types, from the mca-keys block of docs/cli.md."""
    text = open(CLI_MD, encoding="utf-8").read()
    m = re.search(r"<!-- mca-keys -->(.*?)<!-- /mca-keys -->", text, re.S)
    return re.findall(r"^- `([a-z_]+)`: (\w+)", m.group(1), re.M) if m else []


def check(name, ok, detail=""):
    results.append((name, ok, detail))


def run(*args):
    return subprocess.run([exe, "mca", *args], capture_output=True, text=True, timeout=60)


p = run("--json", "columns=8", "rows=8", "steps=50")
check("json run exits 0", p.returncode == 0, p.stderr)
try:
    obj = json.loads(p.stdout)
except ValueError as e:
    obj = {}
    check("json parses", False, str(e))
for key in ["modulus", "poisson_ratio", "automata", "steps", "automaton_steps_per_second"]:
    check("json has " + key, key in obj)
if obj:
    check("modulus 226.37 GPa within 1 %", abs(obj["modulus"] / 226.37e9 - 1) < 0.01,
          str(obj["modulus"]))
    check("poisson 0.42857 within 1 %", abs(obj["poisson_ratio"] / 0.42857 - 1) < 0.01,
          str(obj["poisson_ratio"]))
    check("automata 64, steps 50", obj["automata"] == 64 and obj["steps"] == 50)
    check("speed positive", obj["automaton_steps_per_second"] > 0)
    keys = mca_keys()
    check("docs/cli.md lists the mca keys", len(keys) >= 19, str(keys))
    for key, kind in keys:
        value = obj.get(key)
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        ok = ok and (math.isfinite(value) if kind == "number" else
                     isinstance(value, int) and value >= 0)
        check("json %s is a %s" % (key, kind), ok, repr(value))

# The energy ledger of a plastic loading: the input is the stored energy plus the plastic
# work, up to the trapezoidal rule of the one affine increment (about strain/12 of the input).
p = run("--json", "columns=8", "rows=8", "steps=20", "plasticity=radial_return", "strain=5e-3")
obj = json.loads(p.stdout) if p.returncode == 0 else {}
check("plastic loading runs", bool(obj), p.stderr)
if obj:
    total = (obj["kinetic_energy"] + obj["potential_energy"] + obj["dissipated_energy"] +
             obj["energy_residual"])
    check("ledger terms add up", abs(total - obj["input_work"]) <= 1e-12 * obj["input_work"],
          str((total, obj["input_work"])))
    check("plastic loading dissipates", obj["dissipated_energy"] > 0.5 * obj["input_work"],
          str(obj))
    check("residual within the increment's quadrature",
          abs(obj["energy_residual"]) < 5e-3 / 12 * 2 * obj["input_work"], str(obj))

p = run("--json", "columns=8", "rows=8", "steps=0", "poisson_ratio=0.2")
obj = json.loads(p.stdout) if p.returncode == 0 else {}
check("nu = 0.2 gives 0.25 apparent", obj and abs(obj["poisson_ratio"] / 0.25 - 1) < 0.01)

for args, needle in [(["diameter=-1"], "diameter"), (["rows=7"], "rows"),
                     (["boundary=friction"], "periodic"), (["strain=nan"], "strain"),
                     (["no_such=1"], "no_such")]:
    p = run(*args)
    check("bad %s exits 2 naming it" % args[0], p.returncode == 2 and needle in p.stderr,
          p.stderr.strip())

print("1..%d" % len(results))
for i, (name, ok, detail) in enumerate(results, 1):
    print("%s %d - %s" % ("ok" if ok else "not ok", i, name))
    if not ok and detail:
        print("# " + detail.replace("\n", "\n# "))
sys.exit(0 if all(ok for _, ok, _ in results) else 1)
