#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The elastic constants of a periodic MCA block, measured as `quasifluid mca` does.

A doubly periodic block of automata is loaded quasi-statically in plane strain with
MCADomain.apply_strain: two affine probes (exx = e, then eyy = e) give the response, linear
superposition with sigma_yy = 0 fixes the lateral strain, and the block strained by
(e, lateral) is measured: modulus = sigma_xx / e (expected E/(1-nu^2)), apparent Poisson
ratio = -lateral / e (expected nu/(1-nu)). The loaded block is then stepped to show that it
is an equilibrium (the stress does not move). --json prints the keys of `quasifluid mca
--json` that do not depend on the timing.

    QUASIFLUID_LIBRARY=build/lib/libquasifluid.so.1 PYTHONPATH=bindings/python \\
        python3 examples/python/mca_modulus.py columns=8 rows=8 --strain 1e-4
"""
import argparse
import json

import quasifluid


def strained_stress(cfg, exx, eyy):
    """The mean stress of a fresh block of ``cfg`` strained by (exx, eyy)."""
    with quasifluid.MCADomain(cfg) as block:
        block.apply_strain(exx, eyy)
        return block.mean_stress()


def measure(cfg, strain, steps):
    """The quantities `quasifluid mca --json` reports (timing left out)."""
    sx = strained_stress(cfg, strain, 0.0)
    sy = strained_stress(cfg, 0.0, strain)
    lateral = -sx.syy / sy.syy * strain  # superposition: sigma_yy = 0
    with quasifluid.MCADomain(cfg) as block:
        block.apply_strain(strain, lateral)
        loaded = block.mean_stress()
        block.step(steps)
        after = block.mean_stress()
        stats = block.stats()
    e, nu = cfg["youngs_modulus"], cfg["poisson_ratio"]
    return {
        "modulus": loaded.sxx / strain,
        "poisson_ratio": -lateral / strain,
        "expected_modulus": e / (1 - nu * nu),
        "expected_poisson_ratio": nu / (1 - nu),
        "strain": strain,
        "sigma_xx": loaded.sxx,
        "sigma_yy": loaded.syy,
        "sigma_xx_after_steps": after.sxx,
        "sigma_yy_after_steps": after.syy,
        "automata": stats.automata,
        "steps": stats.steps,
        "dt": stats.dt,
        "stable_dt": stats.stable_dt,
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("params", nargs="*", metavar="name=value",
                        help="MCA parameters by the library's names (boundary stays periodic)")
    parser.add_argument("--strain", type=float, default=1e-4, help="uniaxial strain eps_xx")
    parser.add_argument("--steps", type=int, default=1000, help="Verlet steps of the loaded "
                        "block")
    parser.add_argument("--json", action="store_true", help="print JSON like quasifluid mca")
    parser.add_argument("--quick", action="store_true", help="a short smoke run (tests)")
    args = parser.parse_args(argv)
    params = dict(p.split("=", 1) for p in args.params)
    if args.quick:
        params.setdefault("columns", "6")
        params.setdefault("rows", "4")
        args.steps = min(args.steps, 10)
    cfg = quasifluid.MCADomain.default_config(boundary="periodic", **params)
    r = measure(cfg, args.strain, args.steps)
    if args.json:
        print(json.dumps(r, indent=2))
        return 0
    print("periodic block of %d automata, uniaxial strain %g" % (r["automata"], args.strain))
    print("  modulus        %.6g Pa (plane strain E/(1-nu^2) = %.6g Pa)"
          % (r["modulus"], r["expected_modulus"]))
    print("  Poisson ratio  %.6g (apparent nu/(1-nu) = %.6g)"
          % (r["poisson_ratio"], r["expected_poisson_ratio"]))
    print("  stress         sxx = %.6g Pa, syy = %.3g Pa; after %d steps %.6g, %.3g Pa"
          % (r["sigma_xx"], r["sigma_yy"], r["steps"], r["sigma_xx_after_steps"],
             r["sigma_yy_after_steps"]))
    print("  dt = %.4g s (limit %.4g s)" % (r["dt"], r["stable_dt"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
