# SPDX-License-Identifier: GPL-3.0-or-later
"""No handle leaks: create and destroy many chains under a memory bound.

A million round trips: the test does QF_LEAK_ITERATIONS chain round trips (default
1e6, ~11-40 s depending on the machine's load; one create/close costs ~11-35 us, mostly the
library's own create: arrays, mt19937 seeding), and a tenth / a hundredth of that for the
other models, whose creates cost more. Sanitizer builds set 2e4.

The bound: a chain of 60 layers allocates at least 7 arrays of 61 doubles, the mt19937
state (~5 kB) and the handle struct, > 8 kB. 16 MB of resident growth over 1e5 iterations
allows 168 bytes per iteration: a leaked handle (or even its Python config buffer of ~500
bytes) would exceed it by far, while allocator noise stays well below.
"""
import gc
import os
import resource
import time

import pytest

import quasifluid

ITERATIONS = int(os.environ.get("QF_LEAK_ITERATIONS", "1000000"))
BOUND = 16 * 2 ** 20


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize()


def measure(body, iterations, warm_up=2000):
    for _ in range(warm_up):  # warm up allocator pools and caches
        body()
    gc.collect()
    before = resident_bytes()
    start = time.perf_counter()
    for _ in range(iterations):
        body()
    elapsed = time.perf_counter() - start
    gc.collect()
    return resident_bytes() - before, elapsed


def test_create_close_many_times():
    cfg = quasifluid.Chain.default_config()

    def body():
        quasifluid.Chain(cfg).close()

    growth, elapsed = measure(body, ITERATIONS)
    print("%d create/close: %.2f s (%.1f us each), resident growth %d kB"
          % (ITERATIONS, elapsed, 1e6 * elapsed / ITERATIONS, growth // 1024))
    assert growth < BOUND * ITERATIONS / 100000


@pytest.mark.parametrize("model", [m for m in quasifluid.MODELS.values()
                                   if m not in (quasifluid.Chain, quasifluid.MCADomain)],
                         ids=lambda m: m.MODEL)
def test_other_models_create_close(model):
    """Every other handle, a tenth of the chain's count: each allocates at least its config
    copy and its generator state (kilobytes), far above the same 168 bytes per iteration."""
    iterations = max(1, ITERATIONS // 10)
    cfg = model.default_config()

    def body():
        model(cfg).close()

    growth, elapsed = measure(body, iterations)
    print("%s: %d create/close: %.2f s, resident growth %d kB"
          % (model.MODEL, iterations, elapsed, growth // 1024))
    assert growth < BOUND * iterations / 100000


def test_mca_create_close():
    """The MCA domain costs ~1.5 ms per create (lattice, pair list, cell lists and the
    stability analysis of its stiffness), so a bounded number: a hundredth of the chain's
    count (1000 by default). Even this small block (6 x 4 automata, 72 linked pairs) holds
    its mt19937 state (~5 kB) and a dozen per-automaton and per-pair arrays, so a leaked
    handle would add > 5 kB per iteration; the bound allows 1 kB per iteration of noise."""
    iterations = max(50, ITERATIONS // 100)
    cfg = quasifluid.MCADomain.default_config(columns=6, rows=4, boundary="periodic")

    def body():
        quasifluid.MCADomain(cfg).close()

    growth, elapsed = measure(body, iterations, warm_up=200)
    print("mca: %d create/close: %.2f s (%.0f us each), resident growth %d kB"
          % (iterations, elapsed, 1e6 * elapsed / iterations, growth // 1024))
    assert growth < 1024 * iterations


def test_keyword_construction_callbacks_and_garbage_collection():
    """The full path: kwargs, callbacks registered, a step, and no close(): dropped."""
    iterations = max(1, ITERATIONS // 5)

    def body():
        c = quasifluid.Chain(layers=60, units="reduced", damping=0.2,
                             integrator="verlet")
        c.set_drive(lambda d: None)
        c.set_observer(lambda obs: None)
        c.step(1)

    growth, elapsed = measure(body, iterations)
    print("%d create/step/drop: %.2f s, resident growth %d kB"
          % (iterations, elapsed, growth // 1024))
    assert growth < BOUND * iterations / 100000 + 2 ** 20
