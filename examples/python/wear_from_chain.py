#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A wear estimate fed from a chain observer: the layer depth of a sheet chain drives the
wear estimator (v_wear = v c (h/L)^2, Popov & Psakhie 2006), host-connected as the design
says (models never call each other).

The chain is set up in SI units with the dimensionless numbers of the reference case
(gamma = alpha/(m omega0) = 0.1, v = k V0/omega0 = 20): sheets a = 5 nm apart, interaction
period a, interface strength f0 = 1 MPa, V0 = 10 m/s, P = 1 MPa. Its observer hands every
observation to ``WearEstimator.update(obs, dt)`` with layer_depth_source = observed. Writes
CSV (time, layer depth, wear velocity, worn depth) to stdout and a summary to stderr.

    QUASIFLUID_LIBRARY=build/lib/libquasifluid.so.1 PYTHONPATH=bindings/python \\
        python3 examples/python/wear_from_chain.py
"""
import argparse
import math
import sys

import quasifluid


def chain_params(velocity, spacing, amplitude, pressure, gamma=0.1, v_reduced=20.0):
    k = 2 * math.pi / spacing  # the interaction period equals the sheet spacing
    omega0 = k * velocity / v_reduced
    mass = amplitude * k / omega0 ** 2
    return dict(velocity=velocity, spacing=spacing, period=spacing, amplitude=amplitude,
                sheet_mass=mass, damping=gamma * mass * omega0, pressure=pressure,
                ramp_time=3000 / omega0, duration=6000 / omega0, average_time=1500 / omega0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=2000, help="steps between observations")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    params = chain_params(velocity=10.0, spacing=5e-9, amplitude=1e6, pressure=1e6)
    if args.quick:
        params.update(layers=20, duration=params["duration"] / 10)
    rows = []
    with quasifluid.Chain(**params) as chain, \
            quasifluid.WearEstimator(velocity=params["velocity"], pressure=params["pressure"],
                                     layer_depth_source="observed") as wear:
        interval = args.every * chain.config()["dt"]

        def observer(obs):
            wear.update(obs, interval)  # another handle: not locked by the chain's step
            w = wear.observe()
            rows.append((obs.time, obs.layer_depth, w.wear_velocity, w.worn_depth))

        chain.set_observer(observer, args.every)
        chain.run()
        final = chain.observe()
        estimate = wear.estimate()
    print("time_s,layer_depth_m,wear_velocity_m_per_s,worn_depth_m")
    for row in rows:
        print("%.6g,%.6g,%.6g,%.6g" % row)
    print("chain: %d steps, layer depth %.3g nm (%d sliding interfaces), mu = %.3f\n"
          "wear at the last observed depth: %.3g nm/h (%.3g m/s), contact fraction %.3g, "
          "zone %.3g mm" % (final.step, final.layer_depth * 1e9,
                            round(final.layer_depth / params["spacing"]),
                            final.friction_coefficient, estimate.wear_velocity * 3.6e12,
                            estimate.wear_velocity, estimate.contact_fraction,
                            estimate.zone_length * 1e3), file=sys.stderr)


if __name__ == "__main__":
    main()
