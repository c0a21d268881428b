#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Layer depth of the sheet chain against the sliding velocity (Popov & Psakhie 2006).

For each velocity V0 the chain (units="reduced": m = f0 = k = a = 1, gamma = 0.1,
N = 60) is driven over the configured duration and the sliding interfaces over the trailing
window are counted; the expected count is M ~ gamma v (docs/chain.md). The step is set so that
k V0 dt <= 0.25 (the washboard frequency is resolved). Writes CSV to stdout; with --plot FILE
(and matplotlib installed) also a figure of the depth and of the velocity profile (Fig. 4).

    QUASIFLUID_LIBRARY=build/lib/libquasifluid.so.1 PYTHONPATH=bindings/python \
        python3 examples/python/chain_depth_vs_velocity.py --plot depth.png
"""
import argparse
import math
import sys

import quasifluid


def sweep(velocities, duration, layers):
    rows, profiles = [], {}
    for v0 in velocities:
        params = dict(units="reduced", velocity=v0, layers=layers, duration=duration,
                      ramp_time=duration / 2, average_time=duration / 2)
        cfg = quasifluid.Chain.default_config(**params)
        k = 2 * math.pi / cfg["period"]
        auto_dt = quasifluid.Chain(cfg).config()["dt"]
        params["dt"] = min(auto_dt, 0.25 / (k * v0))
        with quasifluid.Chain(**params) as chain:
            chain.run()
            obs = chain.observe()
            total, top = chain.sliding_interfaces()
            used = chain.config()
            profiles[v0] = chain.mean_velocities(numpy=False)
        omega0 = math.sqrt(used["amplitude"] * k / used["sheet_mass"])
        gamma = used["damping"] / (used["sheet_mass"] * omega0)
        rows.append(dict(velocity=v0, dt=used["dt"], sliding=total, top_contiguous=top,
                         layer_depth=obs.layer_depth, gamma_v=gamma * k * v0 / omega0,
                         friction_coefficient=obs.friction_coefficient))
    return rows, profiles


def plot(rows, profiles, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (the CSV is on stdout)", file=sys.stderr)
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    v = [r["velocity"] for r in rows]
    left.plot(v, [r["layer_depth"] for r in rows], "o-", label="layer depth (all sliding)")
    left.plot(v, [r["top_contiguous"] for r in rows], "s--", label="contiguous from the top")
    left.plot(v, [r["gamma_v"] for r in rows], ":", label=r"$\gamma v$")
    left.set(xlabel="sliding velocity V0 [m/s]", ylabel="depth [m] (spacing a = 1 m)",
             xscale="log")
    left.legend()
    for v0, profile in profiles.items():
        right.plot([p / v0 for p in profile], range(len(profile)), label="V0 = %g" % v0)
    right.set(xlabel="mean velocity / V0", ylabel="sheet n (0 = top)")
    right.invert_yaxis()
    right.legend()
    fig.tight_layout()
    fig.savefig(path)
    print("wrote %s" % path, file=sys.stderr)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--velocities", type=float, nargs="+", default=[10, 20, 50, 100])
    parser.add_argument("--duration", type=float, default=6000.0, help="s per run")
    parser.add_argument("--layers", type=int, default=60)
    parser.add_argument("--plot", metavar="FILE", help="write a figure (needs matplotlib)")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    if args.quick:
        args.velocities, args.duration, args.layers = [20, 50], 300.0, 20
    rows, profiles = sweep(args.velocities, args.duration, args.layers)
    keys = list(rows[0])
    print(",".join(keys))
    for row in rows:
        print(",".join("%.6g" % row[k] for k in keys))
    if args.plot:
        plot(rows, profiles, args.plot)


if __name__ == "__main__":
    main()
