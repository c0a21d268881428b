#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The power spectral density of a generated self-affine surface and its Hurst exponent.

A periodic profile is drawn from the library's PSD model (roll-off, self-affine range with
Hurst exponent H); its PSD is measured per mode, a power law is fitted over the
self-affine band (1.01 q_r ... q_Nyquist/2, as docs/surface.md), and H = (-slope - 1)/2 is compared with the configured value. Writes the
PSD and the model as CSV (stdout or --csv FILE); with --plot FILE and matplotlib installed
also a log-log figure. The fitted line lies about 0.25 decades below the model: per mode,
the fit of a Gaussian-amplitude realisation gives the geometric mean (docs/surface.md).

    QUASIFLUID_LIBRARY=build/lib/libquasifluid.so.1 PYTHONPATH=bindings/python \\
        python3 examples/python/surface_psd.py --plot psd.png
"""
import argparse
import math
import sys

import quasifluid


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=16384)
    parser.add_argument("--hurst", type=float, default=0.8)
    parser.add_argument("--length", type=float, default=1e-3, help="domain side, m")
    parser.add_argument("--csv", metavar="FILE", help="write the CSV here (default stdout)")
    parser.add_argument("--plot", metavar="FILE", help="log-log figure (needs matplotlib)")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    if args.quick:
        args.points = 1024
    # roll-off at L/8, no short cut-off below Nyquist: the band of docs/surface.md (T6)
    params = dict(dimension=1, points=args.points, length=args.length, hurst=args.hurst,
                  rolloff_wavelength=args.length / 8)
    with quasifluid.Surface(**params) as surface:
        q, c, modes = surface.psd(numpy=False)
        stats = surface.stats()
        used = surface.config()
    model = quasifluid.Surface.model_psd(q, numpy=False, **params)
    q_rolloff = 2 * math.pi / used["rolloff_wavelength"]
    q_nyquist = math.pi * used["points"] / used["length"]
    q_short = min(2 * math.pi / used["short_cutoff_wavelength"], q_nyquist)
    q_min, q_max = 1.01 * q_rolloff, q_short / 2  # per mode: unbiased slope
    fit = quasifluid.Surface.fit_psd(q, c, q_min, q_max, dimension=1)
    out = open(args.csv, "w") if args.csv else sys.stdout
    out.write("q,psd,model_psd,modes\n")
    for row in zip(q, c, model, modes):
        out.write("%.9g,%.9g,%.9g,%d\n" % row)
    if args.csv:
        out.close()
    print("h_rms = %.4g m (configured %.4g m); fitted H = %.3f +- %.3f (configured %.3f), "
          "%d points" % (stats.rms_height, used["rms_height"], fit.hurst, fit.hurst_error,
                         args.hurst, fit.points), file=sys.stderr)
    if args.plot:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: no plot (the CSV has the data)", file=sys.stderr)
            return
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.loglog(q, c, ".", ms=3, label="measured PSD")
        ax.loglog(q, model, "-", label="model C(q)")
        band = [x for x in q if q_min <= x <= q_max]
        ax.loglog(band, [fit.prefactor * x ** fit.slope for x in band], "--",
                  label="fit: H = %.3f" % fit.hurst)
        ax.set(xlabel="q [1/m]", ylabel="C(q) [m^3]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot)
        print("wrote %s" % args.plot, file=sys.stderr)


if __name__ == "__main__":
    main()
