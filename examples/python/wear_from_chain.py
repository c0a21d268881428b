#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A wear estimate fed from a chain observer: the layer depth of a sheet chain drives the
wear estimator (v_wear = v c (h/L)^2, Popov & Psakhie 2006), host-connected as the design
says (models never call each other).

The chain is a steel of the paper's Table 1 in the chain's material units (docs/chain.md,
"Material units"): sheets of the automaton size d = 20 nm, interface strength sigma0 = 552 MPa,
viscosity eta = 0.41 Pa s, density 7800 kg/m^3 and E = 206 GPa, nu = 0.3 (the library derives
sheet_mass = rho d, damping = eta / d and the slab's shear stiffness f0 k = G / d), sliding at
V0 = 50 m/s under P = 382.5 MPa. Then gamma = 0.82 (thinner sheets would be overdamped:
gamma = 1.65 at 10 nm) and gamma v = eta V0 / (sigma0 d) = 1.9. Its observer hands every
observation to ``WearEstimator.update(obs, dt)`` with layer_depth_source = observed. Writes
CSV (time, layer depth, wear velocity, worn depth) to stdout and a summary to stderr.

    QUASIFLUID_LIBRARY=build/lib/libquasifluid.so.1 PYTHONPATH=bindings/python \\
        python3 examples/python/wear_from_chain.py
"""
import argparse
import math
import sys

import quasifluid


def chain_params(velocity, pressure, diameter=20e-9, strength=552e6):
    """The chain parameters of the material: Table 1 steel on sheets of thickness d."""
    return dict(units="material", diameter=diameter, ultimate_strength=strength,
                density=7800.0, youngs_modulus=206e9, poisson_ratio=0.3, viscosity=0.41,
                velocity=velocity, pressure=pressure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=2000, help="steps between observations")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    params = chain_params(velocity=50.0, pressure=382.5e6)
    if args.quick:
        params.update(layers=20)
    rows = []
    with quasifluid.Chain(**params) as chain, \
            quasifluid.WearEstimator(velocity=params["velocity"], pressure=params["pressure"],
                                     yield_stress=480e6,  # Table 1's upper sigma_y2
                                     layer_depth_source="observed") as wear:
        config = chain.config()  # the derived rows and the automatic times, resolved
        interval = args.every * config["dt"]

        def observer(obs):
            wear.update(obs, interval)  # another handle: not locked by the chain's step
            w = wear.observe()
            rows.append((obs.time, obs.layer_depth, w.wear_velocity, w.worn_depth))

        chain.set_observer(observer, args.every)
        chain.advance(config["duration"] / (10 if args.quick else 1))
        final = chain.observe()
        estimate = wear.estimate()
    print("time_s,layer_depth_m,wear_velocity_m_per_s,worn_depth_m")
    for row in rows:
        print("%.6g,%.6g,%.6g,%.6g" % row)
    print("chain: %d steps, layer depth %.3g nm (%d sliding interfaces), mu = %.3f\n"
          "wear at the last observed depth: %.3g nm/h (%.3g m/s), contact fraction %.3g, "
          "zone %.3g mm" % (final.step, final.layer_depth * 1e9,
                            round(final.layer_depth / config["spacing"]),
                            final.friction_coefficient, estimate.wear_velocity * 3.6e12,
                            estimate.wear_velocity, estimate.contact_fraction,
                            estimate.zone_length * 1e3), file=sys.stderr)


if __name__ == "__main__":
    main()
