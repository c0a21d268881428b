#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Side by side with LAMMPS: particle-steps per second of the same bonded-disc friction block.

Peer: the workload shared/bench/lammps/in.mca_bonded (Debian's `lammps` package, binary `lmp`):
a 2D hexagonal block of 5 nm steel discs, every nearest-neighbour pair linked (6 per interior
disc) by a harmonic bond, frictional damped granular contacts (gran/hooke/history), a rigid top
layer at 5 m/s under a 5 GPa normal load, fixed bottom, periodic in x. Ours: the MCA friction
set-up (tests/bench/mca/bench_mca run): 5 nm automata, 6 linked neighbours on the hexagonal
lattice, rigid top at 5 m/s under the same pressure, fixed base row, periodic x, rotation and
viscous contacts on. Both get the same number of particles (LAMMPS nx x (ny+2) x 2 = our
columns x rows) and the same number of steps.

What each computes per pair is not the same: Debian's LAMMPS (2022) predates the BPM package,
so its bonds are central springs (no shear, no bending, no many-body volumetric term), while
our linked pairs carry the normal stress with the many-body term, the shear stress from the
pair rotation and the torques. The ratio is therefore a conservative one for us.

--plastic compares the runs in which links break and form again: LAMMPS with the deck's
create=1 (fix bond/break every 10 steps at 0.5 % tensile strain, fix bond/create every 10 steps
for unlinked pairs closer than 0.995 d), ours with plasticity=radial_return pair_switching=1
(von Mises plasticity of every automaton, pairs that break at the breaking criteria and weld
under compression, tested every step). --pressure sets the normal load of both (the deck's pn).

Runs alternate (LAMMPS, ours, LAMMPS, ours, ...) so that load changes of the shared machine hit
both; each figure is the median of --repeat runs. LAMMPS's figure is N S / T with T its "Loop
time" (wall; its CPU share is printed next to it); ours is wall and process CPU time of the
stepping only (creation and a short warm-up excluded, as LAMMPS's loop time excludes setup).

Usage: compare_lammps.py --bench build/tests/bench/mca/bench_mca --deck in.mca_bonded
           [--lmp lmp] [--repeat 3] [--sizes 100x50:4000,200x100:1000] [--plastic]
           [--pressure PA]
Exit 77 (skipped) when LAMMPS or the deck is missing.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile


def run_lammps(lmp, deck, nx, ny, steps, workdir, pressure, create):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    out = subprocess.run([lmp, "-in", deck, "-var", "nx", str(nx), "-var", "ny", str(ny),
                          "-var", "nsteps", str(steps), "-var", "pn", "%g" % pressure,
                          "-var", "create", "1" if create else "0", "-log", "none"],
                         cwd=workdir, env=env, capture_output=True, text=True, check=False)
    text = out.stdout + out.stderr
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                  text)
    if out.returncode != 0 or not m:
        sys.exit("compare_lammps: LAMMPS failed (exit %d):\n%s" % (out.returncode, text[-2000:]))
    loop, procs, s, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    c = re.search(r"([0-9.]+)% CPU use", text)
    cpu = loop * float(c.group(1)) / 100.0 if c else float("nan")
    # The bonds at the start (the thermo line of step 0) and at the end (the deck's BENCH line).
    b0 = re.search(r"^\s+0\s+\d+\s+(\d+)\s", text, re.M)
    b1 = re.search(r"bonds_now=(\d+)", text)
    if not b0 or not b1:
        sys.exit("compare_lammps: no bond count at the start or the end in LAMMPS's output:\n%s"
                 % text[-2000:])
    return atoms, s, loop, cpu, procs, (int(b0.group(1)), int(b1.group(1)))


def run_ours(bench, columns, rows, steps, pressure, plastic):
    extra = ["plasticity=radial_return", "pair_switching=1"] if plastic else []
    out = subprocess.run([bench, "run", str(columns), str(rows), str(steps),
                          "pressure=%g" % pressure] + extra,
                         capture_output=True, text=True, check=False)
    m = re.search(r"automata=(\d+) steps=(\d+) wall=([0-9.eE+-]+) cpu=([0-9.eE+-]+)"
                  r" bytes_per_automaton=(\d+)", out.stdout)
    e = re.search(r"events_per_step=([0-9.eE+-]+)", out.stdout)
    if out.returncode != 0 or not m or not e:
        sys.exit("compare_lammps: bench_mca failed (exit %d):\n%s%s"
                 % (out.returncode, out.stdout, out.stderr))
    return (int(m.group(1)), int(m.group(2)), float(m.group(3)), float(m.group(4)),
            int(m.group(5)), float(e.group(1)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", required=True, help="path to bench_mca")
    ap.add_argument("--deck", help="path to shared/bench/lammps/in.mca_bonded")
    ap.add_argument("--lmp", default=None, help="LAMMPS binary (default: lmp or lmp_serial)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--sizes", default="100x50:4000,200x100:4000",
                    help="LAMMPS nx x ny : steps, comma separated (N = nx (ny+2) 2)")
    ap.add_argument("--pressure", type=float, default=5e9,
                    help="normal load of both, Pa (deck: 5 GPa)")
    ap.add_argument("--plastic", action="store_true",
                    help="links break and form: LAMMPS create=1, ours radial_return and "
                         "pair_switching")
    a = ap.parse_args()
    lmp = a.lmp or shutil.which("lmp") or shutil.which("lmp_serial")
    if not lmp or not shutil.which(lmp):
        print("compare_lammps: LAMMPS (lmp) not installed: skipped (apt-get install lammps)")
        return 77
    if not a.deck or not os.path.exists(a.deck):
        print("compare_lammps: peer deck in.mca_bonded not found: skipped")
        return 77
    if a.repeat < 1:
        sys.exit("compare_lammps: --repeat must be >= 1")
    deck = os.path.abspath(a.deck)
    print("LAMMPS %s, deck %s, %d alternating runs per size, medians; pressure %g Pa; %s"
          % (lmp, deck, a.repeat, a.pressure,
             "LAMMPS create=1, ours plasticity=radial_return pair_switching=1" if a.plastic
             else "LAMMPS create=0, ours elastic with fixed pairs"))
    print("%8s %6s | %12s %12s | %12s %12s | %7s %7s | %s | %s"
          % ("N", "steps", "LAMMPS wall", "LAMMPS cpu", "ours wall", "ours cpu",
             "ratio w", "ratio c", "bytes/automaton",
             "LAMMPS bonds start -> end, ours events/step"))
    with tempfile.TemporaryDirectory() as work:
        for spec in a.sizes.split(","):
            dims, steps = spec.split(":")
            nx, ny = (int(v) for v in dims.split("x"))
            steps = int(steps)
            # LAMMPS's hex lattice: nx discs per row (pitch d), 2 rows per cell, the block's
            # ny cells plus the slider's cell: 2 (ny + 1) rows, N = nx (ny + 1) 2 (its
            # "ny + 2" region spans y = -0.5 ... ny + 1.5 cells). Ours: the same rows.
            columns, rows = nx, 2 * (ny + 1)
            lw, lc, ow, oc = [], [], [], []
            n_l = n_o = None
            mem = 0
            bonds, events = (0, 0), 0.0
            for _ in range(a.repeat):
                n_l, s_l, t, c, _p, bonds = run_lammps(lmp, deck, nx, ny, steps, work,
                                                       a.pressure, a.plastic)
                lw.append(n_l * s_l / t)
                lc.append(n_l * s_l / c)
                n_o, s_o, t, c, mem, events = run_ours(a.bench, columns, rows, steps,
                                                       a.pressure, a.plastic)
                ow.append(n_o * s_o / t)
                oc.append(n_o * s_o / c)
            ml, mlc = statistics.median(lw), statistics.median(lc)
            mo, moc = statistics.median(ow), statistics.median(oc)
            print("%8d %6d | %12.4g %12.4g | %12.4g %12.4g | %7.2f %7.2f | %d | %d -> %d, %.3g"
                  % (n_o, steps, ml, mlc, mo, moc, mo / ml, moc / mlc, mem, bonds[0],
                     bonds[1], events), flush=True)
            if n_l != n_o:
                print("  (LAMMPS has %d atoms, ours %d automata)" % (n_l, n_o))
    print("particle-steps per second on one core; ratio = ours / LAMMPS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
