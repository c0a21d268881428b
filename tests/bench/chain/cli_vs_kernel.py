#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The main job against the kernel: `quasifluid chain` as a user runs it (its default
observation interval, the CSV and the SVG written) against `bench_chain count verlet`, the
same chain stepped by the library with no observer, in CPU time per layer-step.

The case is the benchmarks' (reduced units, damping 0.5 also to the base, sinusoidal base,
top at 0.5 from t = 0, seeded initial displacements of up to 1), N = 1e5, dt = 0.05 over
2000 steps. The two programs run alternately, REPS times each; medians of their CPU times
(children's user + system: robust on a shared machine) divided by N x steps. Both include
their setup; the command-line run also its final analysis and files.

Usage: cli_vs_kernel.py --cli path/to/quasifluid --bench path/to/bench_chain [--layers N]
                        [--steps S] [--reps R]
"""
import argparse
import os
import resource
import statistics
import subprocess
import tempfile


def cpu_of(cmd, cwd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--bench", required=True)
    ap.add_argument("--layers", type=int, default=100000)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args()
    n, steps, dt = args.layers, args.steps, 0.05
    cli = [args.cli, "chain", "units=reduced", f"layers={n}", "damping=0.5",
           "bottom_damping=0.5", "bottom_interface=sinusoid", "velocity=0.5", "ramp_time=0",
           f"dt={dt}", f"duration={steps * dt}", f"average_time={steps * dt}",
           "initial_noise=1", "seed=1"]
    kernel = [args.bench, "count", "verlet", str(n), str(steps)]
    times = {"cli": [], "kernel": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.reps):
            times["kernel"].append(cpu_of(kernel, tmp))
            times["cli"].append(cpu_of(cli, tmp))
        with open(os.path.join(tmp, "chain.csv")) as f:
            rows = sum(1 for _ in f) - 1
    ns = {k: 1e9 * statistics.median(v) / (n * steps) for k, v in times.items()}
    print(f"N = {n}, {steps} steps of dt = {dt}, {args.reps} runs each, alternating; "
          f"load average {os.getloadavg()[0]:.1f}")
    print("| program | median CPU ns per layer-step | runs (CPU s) |\n|---|---|---|")
    print(f"| bench_chain count verlet (kernel, no observer) | {ns['kernel']:.3f} | "
          + ", ".join(f"{t:.3f}" for t in times["kernel"]) + " |")
    print(f"| quasifluid chain (default observation interval, {rows} CSV rows, SVG) | "
          f"{ns['cli']:.3f} | " + ", ".join(f"{t:.3f}" for t in times["cli"]) + " |")
    print(f"\nquasifluid chain / kernel = {ns['cli'] / ns['kernel']:.3f}")


if __name__ == "__main__":
    main()
