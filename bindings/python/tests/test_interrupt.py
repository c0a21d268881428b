# SPDX-License-Identifier: GPL-3.0-or-later
"""Ctrl-C (SIGINT) stops a long run cleanly: the stepping call raises KeyboardInterrupt,
the handle stays usable, and the host's SIGINT handler is restored or left alone."""
import os
import signal
import threading
import time

import pytest

import quasifluid
from quasifluid import _callbacks, errors

pytestmark = pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                                reason="signals are delivered to the main thread")


@pytest.fixture(autouse=True)
def default_sigint():
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def test_sigint_from_an_observer_stops_within_one_step(chain):
    def observer(obs):
        assert signal.getsignal(signal.SIGINT) is not signal.default_int_handler
        if obs.step == 50:
            os.kill(os.getpid(), signal.SIGINT)

    chain.set_observer(observer)
    with pytest.raises(KeyboardInterrupt):
        chain.step(10 ** 9)
    assert 50 <= chain.observe().step <= 51
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # restored
    assert not _callbacks.interrupt.flag
    chain.set_observer(None)
    assert chain.step(5) is quasifluid.Status.OK  # usable, and no stale interrupt


def test_sigint_during_a_bare_run_without_callbacks():
    """No Python callback registered: a read-only sentinel observer checks the flag every
    INTERRUPT_CHECK_EVERY steps, so a long C loop still stops."""
    every = _callbacks.INTERRUPT_CHECK_EVERY
    with quasifluid.Chain(units="reduced", layers=60, duration=1e9) as c:  # ~5e10 steps: hours uninterrupted
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                c.run()
        finally:
            timer.cancel()
        elapsed = time.monotonic() - start
        step = c.observe().step
        assert elapsed < 10.0
        assert step > 0 and step % every == 0  # stopped by the sentinel after a whole step
        assert c.step(3) is quasifluid.Status.OK and c.observe().step == step + 3


def test_the_handler_is_installed_only_when_python_runs_inside_c(chain, monkeypatch):
    """A short call without callbacks runs no Python inside C: Python's own handler raises
    KeyboardInterrupt right after it, so nothing is installed (and step(1) stays cheap)."""
    calls = []
    real = _callbacks.install_sigint
    monkeypatch.setattr(_callbacks, "install_sigint", lambda: calls.append(1) or real())
    chain.step(10)
    assert calls == []
    chain.step(_callbacks.INTERRUPT_CHECK_EVERY + 1)
    chain.advance(0.1)
    assert calls == [1, 1]
    chain.set_observer(lambda obs: None)
    chain.step(1)
    assert calls == [1, 1, 1]


def test_the_host_s_own_handler_is_left_alone(chain):
    calls = []

    def host_handler(signum, frame):
        calls.append(signum)

    signal.signal(signal.SIGINT, host_handler)

    def observer(obs):
        assert signal.getsignal(signal.SIGINT) is host_handler
        if obs.step == 5:
            os.kill(os.getpid(), signal.SIGINT)

    chain.set_observer(observer)
    assert chain.step(20) is quasifluid.Status.OK  # the host decided not to stop
    assert calls == [signal.SIGINT]


def test_callback_raising_keyboard_interrupt(chain):
    def drive(d):
        if d.step == 7:
            raise KeyboardInterrupt

    chain.set_drive(drive)
    with pytest.raises(KeyboardInterrupt):
        chain.advance(1e6)
    assert chain.observe().step == 7


def test_no_handler_is_installed_off_the_main_thread(chain):
    seen = []
    chain.set_observer(lambda obs: seen.append(signal.getsignal(signal.SIGINT)))
    worker = threading.Thread(target=chain.step, args=(3,))
    worker.start()
    worker.join(30)
    assert seen == [signal.default_int_handler] * 3


def test_sigint_stops_a_long_mca_advance():
    """The same sentinel for the MCA domain: advance(1 ms) would take ~7e10 steps (1 s, ~7e13
    steps of 1.5e-14 s, is refused up front: a call takes at most 2^42 steps)."""
    every = _callbacks.INTERRUPT_CHECK_EVERY
    with quasifluid.MCADomain(columns=6, rows=6) as m:
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                m.advance(1e-3)
        finally:
            timer.cancel()
        assert time.monotonic() - start < 10.0
        step = m.observe().step
        assert step > 0 and step % every == 0
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
        assert m.step(3) is quasifluid.Status.OK and m.observe().step == step + 3
        with pytest.raises(errors.OutOfRangeError) as info:
            m.advance(1.0)
        assert "at most 2^42" in info.value.message
        assert m.observe().step == step + 3
