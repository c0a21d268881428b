#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Side-by-side: libquasifluid's chain against scipy's solve_ivp (RK45, DOP853, LSODA) at
equal error of the final state, and against a numpy Verlet loop in ns per layer-step.

The case is the one of the peer workload shared/bench/scipy/chain_scipy.py: m = f0 = k = 1,
damping a = 0.5 between sheets and from the last sheet to the fixed base (x = 0), sinusoidal
base interface, top driven at V = 0.5 from t = 0 (no ramp), and the peer's start: at rest,
displaced by 1e-3 sin(n) (n = 1 ... N from the base). Both sides start from exactly that state:
ours through qf_chain_set_array (positions; the velocities are 0 at creation, the top's the
drive's). Cases (--case DAMPING, repeatable): the peer's damping 0.5 and an overdamped 5, short
horizon 20. The peer numbers sheets from the base (x_1 ... x_N, top x_{N+1} = V t),
libquasifluid from the top (x_0 = V t, x_1 ... x_N): our sheet n is the peer's sheet N + 1 - n.

Errors: max over sheets of |x - x_ref| at the horizon, against a tight reference (scipy
DOP853 rtol 1e-13; our rk8pd at rtol 1e-12 is checked against it, which also checks the
mapping). Equal-error cost: each side's cheapest run (CPU time, process time: robust on a
shared, loaded machine; wall time is printed too) whose error is at most the target, split
into the two factors: right-hand-side evaluations needed, and CPU time per evaluation. Our
adaptive integrators run without a dt (their own steps, the last landing on the horizon), as
solve_ivp does. Times are medians of repeated runs (setup excluded).

Usage: compare_scipy.py --lib path/to/libquasifluid.so [--peer chain_scipy.py] [--csv FILE]
                        [--quick] [--layers N ...] [--horizon T] [--case DAMPING ...]
Exit 77 (skipped) when numpy or scipy is missing.
"""
import argparse
import ctypes
import math
import os
import statistics
import subprocess
import sys
import time

try:
    import numpy as np
    from scipy.integrate import solve_ivp
except ImportError as e:  # pragma: no cover - depends on the machine
    print(f"skipped: {e}")
    sys.exit(77)

M, F0, K, V = 1.0, 1.0, 1.0, 0.5
A = 0.5  # damping; --case changes it (the overdamped variant)


def peer_start(n):
    """The peer's initial positions, its sheets 1 ... N from the base."""
    return 1e-3 * np.sin(np.arange(1, n + 1))


# ---- libquasifluid through its C API (ctypes) ----
class Library:
    def __init__(self, path):
        lib = ctypes.CDLL(path)
        self.lib = lib
        lib.qf_chain_config_size.restype = ctypes.c_size_t
        lib.qf_chain_config_init_sized.argtypes = [ctypes.c_void_p, ctypes.c_size_t]
        lib.qf_chain_config_set.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double]
        lib.qf_chain_config_set_string.argtypes = [ctypes.c_void_p, ctypes.c_char_p,
                                                   ctypes.c_char_p]
        lib.qf_chain_config_last_error.argtypes = [ctypes.c_void_p]
        lib.qf_chain_config_last_error.restype = ctypes.c_char_p
        lib.qf_chain_create.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p),
                                        ctypes.c_char_p, ctypes.c_size_t]
        lib.qf_chain_destroy.argtypes = [ctypes.c_void_p]
        lib.qf_chain_run.argtypes = [ctypes.c_void_p]
        lib.qf_chain_step.argtypes = [ctypes.c_void_p, ctypes.c_uint64]
        lib.qf_chain_last_error.argtypes = [ctypes.c_void_p]
        lib.qf_chain_last_error.restype = ctypes.c_char_p
        lib.qf_chain_copy_array.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                                            ctypes.c_size_t, ctypes.POINTER(ctypes.c_size_t)]
        lib.qf_chain_set_array.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                                           ctypes.c_size_t]
        lib.qf_chain_stats_size.restype = ctypes.c_size_t
        lib.qf_chain_stats_get.argtypes = [ctypes.c_void_p, ctypes.c_void_p]

    def evaluations(self, chain):
        """Right-hand-side evaluations so far (qf_chain_stats: size, steps, internal steps,
        rhs evaluations, ...)."""
        buf = (ctypes.c_uint64 * (self.lib.qf_chain_stats_size() // 8))()
        buf[0] = ctypes.sizeof(buf)
        self.lib.qf_chain_stats_get(chain, buf)
        return int(buf[3])

    def create(self, n, horizon, integrator, dt=None, rtol=None):
        lib = self.lib
        cfg = ctypes.create_string_buffer(lib.qf_chain_config_size())
        lib.qf_chain_config_init_sized(cfg, len(cfg))
        values = {"layers": n, "sheet_mass": M, "amplitude": F0, "period": 2 * math.pi / K,
                  "damping": A, "bottom_damping": A, "velocity": V, "ramp_time": 0.0,
                  "duration": horizon, "average_time": horizon}
        if dt is not None:
            values["dt"] = dt
        if rtol is not None:
            values["rtol"] = rtol
            values["atol"] = 1e-3 * rtol
        strings = {"units": "reduced", "bottom_interface": "sinusoid", "drive": "velocity",
                   "integrator": integrator}
        for name, value in values.items():
            if lib.qf_chain_config_set(cfg, name.encode(), float(value)) != 0:
                raise RuntimeError(lib.qf_chain_config_last_error(cfg).decode())
        for name, value in strings.items():
            if lib.qf_chain_config_set_string(cfg, name.encode(), value.encode()) != 0:
                raise RuntimeError(lib.qf_chain_config_last_error(cfg).decode())
        chain = ctypes.c_void_p()
        msg = ctypes.create_string_buffer(512)
        if lib.qf_chain_create(cfg, ctypes.byref(chain), msg, len(msg)) != 0:
            raise RuntimeError(msg.value.decode())
        # the peer's start: our sheets 1..N are its sheets N..1, the top at x = 0
        x = np.concatenate(([0.0], peer_start(n)[::-1]))
        buf = (ctypes.c_double * (n + 1))(*x)
        if lib.qf_chain_set_array(chain, 0, buf, n + 1) != 0:
            msg = lib.qf_chain_last_error(chain).decode()
            lib.qf_chain_destroy(chain)
            raise RuntimeError(msg)
        return chain

    def positions(self, chain, n):
        buf = (ctypes.c_double * (n + 1))()
        count = ctypes.c_size_t()
        self.lib.qf_chain_copy_array(chain, 0, buf, n + 1, ctypes.byref(count))
        return np.frombuffer(buf, dtype=np.float64).copy()

    def run(self, n, horizon, integrator, dt=None, rtol=None):
        """(wall, CPU) time of qf_chain_run and the final positions in the peer's order."""
        chain = self.create(n, horizon, integrator, dt, rtol)
        t0, c0 = time.perf_counter(), time.process_time()
        status = self.lib.qf_chain_run(chain)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        if status != 0:
            msg = self.lib.qf_chain_last_error(chain).decode()
            self.lib.qf_chain_destroy(chain)
            raise RuntimeError(msg)
        x = self.positions(chain, n)
        nfev = self.evaluations(chain)
        self.lib.qf_chain_destroy(chain)
        # our sheets 1..N, reversed: the peer's sheets 1..N
        return (wall, cpu), x[1:][::-1], nfev

    def step_rate(self, n, dt, min_s):
        """(wall, CPU) ns per layer-step of verlet: one block of qf_chain_step >= min_s."""
        chain = self.create(n, 1e9, "verlet", dt)
        steps = 1
        while True:
            t0, c0 = time.perf_counter(), time.process_time()
            self.lib.qf_chain_step(chain, steps)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            if wall >= min_s:
                break
            steps = max(steps + 1, int(steps * 1.3 * min_s / max(wall, 1e-6)))
        self.lib.qf_chain_destroy(chain)
        return 1e9 * wall / (steps * n), 1e9 * cpu / (steps * n)


# ---- the scipy side: the peer's right-hand side, written the same way ----
def make_rhs(n):
    xf = np.zeros(n + 2)
    vf = np.zeros(n + 2)
    out = np.empty(2 * n)

    def rhs(t, y):
        xf[1:-1] = y[:n]
        xf[-1] = V * t
        vf[1:-1] = y[n:]
        vf[-1] = V
        s = F0 * np.sin(K * np.diff(xf))  # n + 1 bond forces, base to top
        out[:n] = y[n:]
        out[n:] = (s[1:] - s[:-1] - A * (2.0 * vf[1:-1] - vf[2:] - vf[:-2])) / M
        return out
    return rhs


def scipy_run(n, horizon, method, rtol):
    """(wall, CPU), final positions and RHS evaluations of solve_ivp (LSODA's count includes
    the evaluations of its finite-difference Jacobian)."""
    y0 = np.concatenate((peer_start(n), np.zeros(n)))
    t0, c0 = time.perf_counter(), time.process_time()
    sol = solve_ivp(make_rhs(n), (0.0, horizon), y0, method=method, rtol=rtol,
                    atol=1e-3 * rtol)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if not sol.success:
        raise RuntimeError(sol.message)
    return (wall, cpu), sol.y[:n, -1], sol.nfev


def timed(fn, budget_s, max_reps):
    """Median (wall, CPU) times over repetitions (at least 3, more while within budget; a
    single run when it alone exceeds the budget)."""
    walls, cpus, result = [], [], None
    while True:
        (wall, cpu), *result = fn()
        walls.append(wall)
        cpus.append(cpu)
        if len(walls) >= max_reps or (len(walls) >= 3 and sum(walls) > budget_s):
            break
        if wall > budget_s:
            break
    return (statistics.median(walls), statistics.median(cpus)), len(walls), result


def cheapest_at(points, target):
    """The cheapest run (CPU time) whose error is at most `target`, as (cpu, nfev), or None
    when no run reaches it."""
    runs = [(cpu, nfev) for err, cpu, nfev in points if err <= target]
    return min(runs) if runs else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--peer", default=None)
    ap.add_argument("--csv", default="compare_scipy.csv")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--layers", type=int, action="append",
                    help="chain length (repeatable); default 1000 and 100000")
    ap.add_argument("--horizon", type=float, default=20.0)
    ap.add_argument("--case", action="append", metavar="DAMPING",
                    help="damping (repeatable); default 0.5 (the peer's case) and 5 "
                         "(overdamped)")
    args = ap.parse_args()
    lib = Library(args.lib)
    rows = []

    def row(*fields):
        rows.append(",".join(str(f) for f in fields))

    for n in args.layers or [1000, 100000]:
        for case in args.case or ["0.5", "5"]:
            run_case(lib, args, n, float(case), row)
    numpy_verlet(lib, args, row)
    with open(args.csv, "w") as f:
        f.write("section,method,N,damping,dt_or_rtol,metric,value\n")
        f.write("\n".join(rows) + "\n")
    print(f"\nCSV written to {args.csv}")


def run_case(lib, args, n, damping, case_row):
    global A
    A = damping
    horizon = args.horizon
    # both start from the peer's state: check that ours holds it
    chain = lib.create(n, horizon, "verlet", 0.05)
    start_gap = float(np.max(np.abs(lib.positions(chain, n)[1:][::-1] - peer_start(n))))
    lib.lib.qf_chain_destroy(chain)
    if start_gap != 0.0:
        raise RuntimeError(f"our start differs from the peer's by {start_gap:g}")
    big = n > 10000

    def row(section, method, nn, par, metric, value):
        case_row(section, method, nn, damping, par, metric, value)

    # references
    (w_ref, _), x_ref, nfev_ref = scipy_run(n, horizon, "DOP853", 1e-13)
    check = "dop853" if big else "rk8pd"  # GSL's rk8pd would take minutes at N = 1e5
    _, x_ours_ref, _ = lib.run(n, horizon, check, None, 1e-12)
    scale = float(np.max(np.abs(x_ref)))
    ref_gap = float(np.max(np.abs(x_ours_ref - x_ref)))
    print(f"## libquasifluid against scipy solve_ivp (N = {n}, damping {A:g}, horizon "
          f"{horizon:g}, both from the peer's start 1e-3 sin(n))\n")
    print(f"Reference: scipy DOP853 rtol 1e-13 ({w_ref:.2f} s, {nfev_ref} RHS evaluations); "
          f"max |x_ref| = {scale:.4g}. Our {check} at rtol 1e-12 differs from it by "
          f"{ref_gap:.2e} (the two models agree: the sheet mapping is right).\n")
    row("reference", f"{check}_vs_dop853", n, 1e-12, "max_abs_x_difference", f"{ref_gap:.6g}")

    ours = {"verlet": ("dt", [0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, 0.00625, 0.003125]),
            "rk4": ("dt", [0.4, 0.2, 0.1, 0.05, 0.025, 0.0125]),
            "dop853": ("rtol", [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7,
                                3e-8, 1e-8, 3e-9, 1e-9, 1e-10]),
            "rkf45": ("rtol", [1e-4, 1e-6, 1e-8]),
            "rk8pd": ("rtol", [1e-4, 1e-6, 1e-8, 1e-10])}
    theirs = {"RK45": [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9],
              "DOP853": [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11],
              "LSODA": [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11]}
    if big:
        # LSODA's stiff mode forms a dense Jacobian: (2N)^2 doubles, 320 GB at N = 1e5; GSL's
        # adaptive integrators (62-78 ns per layer and evaluation) are slower than dop853 at
        # every error and take minutes there
        del theirs["LSODA"], ours["rkf45"], ours["rk8pd"]
    if args.quick:
        ours = {k: (p, v[:3]) for k, (p, v) in ours.items()}
        theirs = {k: v[:3] for k, v in theirs.items()}
    points = {}
    print("| code | method | dt or rtol | reps | median wall s | median CPU s | RHS evaluations | "
          "max abs x error |\n|---|---|---|---|---|---|---|---|")
    for integ, (kind, values) in ours.items():
        for value in values:
            kw = {"dt": value} if kind == "dt" else {"rtol": value}
            try:
                (wall, cpu), reps, (x, nfev) = timed(lambda: lib.run(n, horizon, integ, **kw),
                                                     1.0 if big else 0.3, 5 if big else 50)
            except RuntimeError as e:
                print(f"| libquasifluid | {integ} | {kind} {value} | - | refused: {e} | | | |")
                continue
            err = float(np.max(np.abs(x - x_ref)))
            points.setdefault(("ours", integ), []).append((err, cpu, nfev))
            print(f"| libquasifluid | {integ} | {kind} {value} | {reps} | {wall:.5f} | "
                  f"{cpu:.5f} | {nfev} | {err:.3e} |")
            row("workprec", integ, n, value, "wall_s", f"{wall:.6g}")
            row("workprec", integ, n, value, "cpu_s", f"{cpu:.6g}")
            row("workprec", integ, n, value, "rhs_evaluations", nfev)
            row("workprec", integ, n, value, "max_abs_x_error", f"{err:.6g}")
    for method, rtols in theirs.items():
        for rtol in rtols:
            (wall, cpu), reps, (x, nfev) = timed(lambda: scipy_run(n, horizon, method, rtol),
                                                 3.0 if big else 1.0, 3 if big else 5)
            err = float(np.max(np.abs(x - x_ref)))
            points.setdefault(("scipy", method), []).append((err, cpu, nfev))
            print(f"| scipy | {method} | rtol {rtol} | {reps} | {wall:.5f} | {cpu:.5f} | "
                  f"{nfev} | {err:.3e} |")
            row("workprec", "scipy_" + method, n, rtol, "wall_s", f"{wall:.6g}")
            row("workprec", "scipy_" + method, n, rtol, "cpu_s", f"{cpu:.6g}")
            row("workprec", "scipy_" + method, n, rtol, "rhs_evaluations", nfev)
            row("workprec", "scipy_" + method, n, rtol, "max_abs_x_error", f"{err:.6g}")

    names = [m for m in ("RK45", "DOP853", "LSODA") if m in theirs]
    print(f"\n### Cheapest run reaching each error (N = {n}, damping {A:g}): CPU time, RHS "
          "evaluations, and the two factors against scipy's cheapest\n")
    print("| max abs x error | ours: method, CPU s, evaluations | " +
          " | ".join(f"{m}: CPU s, evaluations" for m in names) +
          " | scipy's cheapest / ours: time = evaluations x cost per evaluation |\n|" +
          "---|" * (len(names) + 3))
    for target in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9]:
        best = None
        for (who, m), pts in points.items():
            if who == "ours":
                c = cheapest_at(pts, target)
                if c is not None and (best is None or c[0] < best[0]):
                    best = (c[0], c[1], m)
        cells, cheapest = [], None
        for name in names:
            c = cheapest_at(points.get(("scipy", name), []), target)
            if c is None:
                cells.append("not reached")
                continue
            cells.append(f"{c[0]:.4g}, {c[1]}")
            if cheapest is None or c[0] < cheapest[0]:
                cheapest = (c[0], c[1], name)
        if best is None:
            print(f"| {target:g} | not reached | " + " | ".join(cells) + " | - |")
            continue
        ours_cell = f"{best[2]}, {best[0]:.4g}, {best[1]}"
        if cheapest is None:
            print(f"| {target:g} | {ours_cell} | " + " | ".join(cells) + " | scipy: none |")
            continue
        time_ratio = cheapest[0] / best[0]
        eval_ratio = cheapest[1] / best[1]
        cost_ratio = (cheapest[0] / cheapest[1]) / (best[0] / best[1])
        print(f"| {target:g} | {ours_cell} | " + " | ".join(cells) +
              f" | {cheapest[2]}: {time_ratio:.1f}x = {eval_ratio:.2f} x {cost_ratio:.1f} |")
        row("equal_error", f"scipy_{cheapest[2]}_over_{best[2]}", n, target, "time_ratio",
            f"{time_ratio:.6g}")
        row("equal_error", f"scipy_{cheapest[2]}_over_{best[2]}", n, target,
            "evaluations_ratio", f"{eval_ratio:.6g}")
        row("equal_error", f"scipy_{cheapest[2]}_over_{best[2]}", n, target,
            "cost_per_evaluation_ratio", f"{cost_ratio:.6g}")
    print()


def numpy_verlet(lib, args, row):
    """The peer script's numpy Verlet, unchanged, against ours, ns per layer-step."""
    global A
    A = 0.5
    print("\n### Verlet loops: numpy (peer script) against libquasifluid, ns per layer-step\n")
    print("(the peer's numpy Verlet evaluates the damping at the half-step velocity: one force "
          "evaluation per step like ours, ours adds the predictor-corrector kick.)\n")
    print("| N | numpy verlet ns (wall, peer's own timer) | ours ns (wall) | ours ns (CPU) | "
          "numpy / ours (wall) |\n|---|---|---|---|---|")
    for nn in ([1000] if args.quick else [1000, 100000]):
        rates = [lib.step_rate(nn, 0.05, 0.2) for _ in range(5)]
        ours_ns = statistics.median(r[0] for r in rates)
        ours_cpu = statistics.median(r[1] for r in rates)
        numpy_ns = None
        if args.peer and os.path.exists(args.peer):
            steps_t = 2000.0 if nn <= 1000 else 20.0  # about 1 s of numpy work
            out = subprocess.run([sys.executable, args.peer, "verlet", str(nn), str(steps_t),
                                  "0.05"], capture_output=True, text=True, timeout=600).stdout
            for tok in out.split():
                if tok.startswith("layer_steps_per_s="):
                    numpy_ns = 1e9 / float(tok.split("=")[1])
        if numpy_ns is None:
            print(f"| {nn} | skipped (peer script not found) | {ours_ns:.3f} | {ours_cpu:.3f} "
                  f"| - |")
            continue
        print(f"| {nn} | {numpy_ns:.3f} | {ours_ns:.3f} | {ours_cpu:.3f} | "
              f"{numpy_ns / ours_ns:.1f}x |")
        row("numpy_verlet", "verlet_cpu", nn, A, 0.05, "ns_per_layer_step", f"{ours_cpu:.6g}")
        row("numpy_verlet", "numpy", nn, A, 0.05, "ns_per_layer_step", f"{numpy_ns:.6g}")
        row("numpy_verlet", "verlet", nn, A, 0.05, "ns_per_layer_step", f"{ours_ns:.6g}")


if __name__ == "__main__":
    main()
