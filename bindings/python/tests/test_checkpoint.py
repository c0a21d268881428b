# SPDX-License-Identifier: GPL-3.0-or-later
"""Copies of handles: copy, deepcopy and pickle go through the library's clone and
checkpoint, so the copy is independent and continues bit for bit; pickles load in another
process and travel to multiprocessing workers; no sequence of calls on a handle object
(closed, copied, pickled, used from two threads) crashes the interpreter: it raises."""
import copy
import gc
import multiprocessing
import os
import pickle
import subprocess
import sys
import threading

import pytest

import quasifluid
from quasifluid import errors
from conftest import SMALL

NOISY = dict(SMALL, initial_noise=0.2, seed=7)


def handles():
    """One small handle of each model that has a checkpoint, stepped a little."""
    chain = quasifluid.Chain(**NOISY)
    chain.step(20)
    surface = quasifluid.Surface(dimension=1, points=64)
    surface.step(5)
    wear = quasifluid.WearEstimator()
    wear.step(4, 0.01)
    mca = quasifluid.MCADomain(columns=6, rows=6, velocity=20.0, ramp_time=0.0)
    mca.step(30)
    return [chain, surface, wear, mca]


def advance(h):
    if isinstance(h, quasifluid.WearEstimator):
        h.step(3, 0.01)
    else:
        h.step(7)


@pytest.mark.parametrize("how", ["copy", "deepcopy", "clone", "pickle", "save"])
def test_copies_are_independent_and_continue_alike(how):
    for h in handles():
        if how == "copy":
            d = copy.copy(h)
        elif how == "deepcopy":
            d = copy.deepcopy(h)
        elif how == "clone":
            d = h.clone()
        elif how == "pickle":
            d = pickle.loads(pickle.dumps(h))
        else:
            d = type(h).load(h.save())
        before = h.state_hash()
        assert d.state_hash() == before and type(d) is type(h)
        advance(d)
        assert h.state_hash() == before  # stepping the copy left the original
        advance(h)
        assert h.state_hash() == d.state_hash()
        d.close()
        h.close()


def test_a_dropped_copy_leaves_the_original_working():
    chain = quasifluid.Chain(**SMALL)
    d = copy.copy(chain)
    del d
    gc.collect()
    chain.step(3)
    assert chain.observe().step == 3
    chain.close()


def test_save_to_a_file_and_load(tmp_path):
    path = tmp_path / "run.qfck"
    with quasifluid.Chain(**NOISY) as c:
        c.step(11)
        assert c.save(path) is None
        with quasifluid.Chain.load_file(path) as d:
            assert d.state_hash() == c.state_hash()


def test_bad_checkpoints_raise_format_error(tmp_path):
    with quasifluid.Chain(**SMALL) as c:
        data = bytearray(c.save())
    with pytest.raises(errors.FormatError, match="truncated"):
        quasifluid.Chain.load(data[:-1])
    data[len(data) // 2] ^= 1
    with pytest.raises(errors.FormatError, match="checksum"):
        quasifluid.Chain.load(data)
    with quasifluid.Surface(points=64) as s:
        with pytest.raises(errors.FormatError, match="surface"):
            quasifluid.Chain.load(s.save())
    with pytest.raises(errors.QfIOError, match="missing.qfck"):
        quasifluid.Chain.load_file(tmp_path / "missing.qfck")


def test_closed_handles_raise():
    for c in handles():
        c.close()
        for call in (lambda: copy.copy(c), lambda: copy.deepcopy(c), lambda: pickle.dumps(c),
                     c.save, c.clone):
            with pytest.raises(errors.ClosedError):
                call()


def test_pickle_loads_in_another_process():
    with quasifluid.Chain(**NOISY) as c:
        c.step(9)
        data = pickle.dumps(c)
        c.step(5)
        expected = c.state_hash()
    code = ("import pickle, sys; c = pickle.loads(sys.stdin.buffer.read()); c.step(5); "
            "print(c.state_hash())")
    out = subprocess.run([sys.executable, "-c", code], input=data, capture_output=True,
                         check=True, env=os.environ.copy())
    assert int(out.stdout) == expected


def _step_and_hash(chain):
    chain.step(6)
    return chain.state_hash()


def test_multiprocessing_ships_handles_to_two_workers():
    chains = []
    for seed in (3, 4):
        c = quasifluid.Chain(**dict(NOISY, seed=seed))
        c.step(4)
        chains.append(c)
    # fork: the workers have this module (spawn would import it by a path pytest set up);
    # the chains still travel to them as pickles, and their hashes come back
    context = multiprocessing.get_context("fork")
    with context.Pool(2) as pool:
        hashes = pool.map(_step_and_hash, chains)
    assert hashes == [_step_and_hash(c) for c in chains]
    assert hashes[0] != hashes[1]
    for c in chains:
        c.close()


def test_two_threads_raise_instead_of_racing():
    c = quasifluid.Chain(**dict(SMALL, layers=400))
    started = threading.Event()
    outcome = []

    def observer(obs):
        started.set()
        threading.Event().wait(0.001)  # keep the step running while the other thread tries

    c.set_observer(observer, 1)

    def stepper():
        outcome.append(c.step(200))

    t = threading.Thread(target=stepper)
    t.start()
    started.wait(10)
    refused = 0
    for call in (c.close, c.clone, c.save, lambda: c.step(1), lambda: copy.copy(c)):
        try:
            call()
        except errors.BusyError:
            refused += 1
    t.join()
    assert refused == 5 and outcome == [quasifluid.Status.OK]
    c.set_observer(None)
    c.close()
