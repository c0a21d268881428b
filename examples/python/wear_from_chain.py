#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A wear estimate fed from a chain observer: the layer depth of a sheet chain drives the
wear estimator (v_wear = v c (h/L)^2, Popov & Psakhie 2006), host-connected as the design
says (models never call each other).

The chain is a steel of the paper's Table 1 mapped onto sheets (docs/chain.md, "Material
units"): slabs d = 20 nm thick (sheet_mass = rho d with rho = 7800 kg/m^3), interface
strength sigma0 = 552 MPa, damping eta / d with eta = 0.41 Pa s, and the interface stiffness
of the slab's shear modulus G = 79.2 GPa (period 2 pi sigma0 d / G = 0.88 nm), sliding at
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


def chain_params(velocity, pressure, cell_size=20e-9, density=7800.0, shear_modulus=79.2e9,
                 strength=552e6, viscosity=0.41):
    """The chain parameters of a material: sheets of thickness d = cell_size."""
    d = cell_size
    k = shear_modulus / (strength * d)  # f0 k = G / d: the slab's shear stiffness
    omega0 = math.sqrt(shear_modulus / density) / d  # shear-wave speed over d
    return dict(velocity=velocity, spacing=d, period=2 * math.pi / k, amplitude=strength,
                sheet_mass=density * d, damping=viscosity / d, pressure=pressure,
                ramp_time=3000 / omega0, duration=6000 / omega0, average_time=1500 / omega0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=2000, help="steps between observations")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    params = chain_params(velocity=50.0, pressure=382.5e6)
    if args.quick:
        params.update(layers=20, duration=params["duration"] / 10)
    rows = []
    with quasifluid.Chain(**params) as chain, \
            quasifluid.WearEstimator(velocity=params["velocity"], pressure=params["pressure"],
                                     yield_stress=480e6,  # Table 1's upper sigma_y2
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
