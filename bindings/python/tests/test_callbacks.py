# SPDX-License-Identifier: GPL-3.0-or-later
"""Drive and observe callbacks written in Python: the return contract, exceptions inside
callbacks, stopping, the busy lock, and the lifetime of the thunks."""
import dataclasses
import gc
import math
import traceback
import weakref

import pytest

import quasifluid
from quasifluid import errors
from conftest import SMALL


def test_drive_is_called_before_every_step_and_sets_the_velocity(chain):
    seen = []

    def drive(d):
        seen.append((d.step, d.time))
        d.velocity = 2.0 if d.step >= 5 else d.velocity

    chain.set_drive(drive)
    dt = chain.config()["dt"]
    assert chain.step(10) is quasifluid.Status.OK
    assert [s for s, _ in seen] == list(range(10))
    assert [t for _, t in seen] == pytest.approx([i * dt for i in range(10)], rel=1e-12)
    # ramp_time = 0: the top moves at the velocity the drive set
    assert chain.observe().sliding_velocity == 2.0


def test_drive_sets_the_pressure_seen_by_the_observation(chain):
    chain.set_drive(lambda d: setattr(d, "pressure", 3.5))
    chain.step(2)
    assert chain.observe().normal_stress == 3.5


def test_drive_object_fields_and_lifetime(chain):
    kept = []

    def drive(d):
        kept.append(d)
        assert "velocity=" in repr(d)
        with pytest.raises(AttributeError):
            d.step = 3  # read-only
        with pytest.raises(AttributeError):
            d.time = 3.0
        with pytest.raises(AttributeError):
            d.other = 1  # no new attributes
        with pytest.raises(TypeError):
            d.velocity = "fast"

    chain.set_drive(drive)
    chain.step(1)
    with pytest.raises(RuntimeError):
        kept[0].velocity  # the struct belongs to the library: valid only during the call
    assert "expired" in repr(kept[0])


@pytest.mark.parametrize("stop_value", [1, 7, True])
def test_positive_return_stops_cleanly(chain, stop_value):
    chain.set_drive(lambda d: stop_value if d.step == 4 else None)
    assert chain.step(100) is quasifluid.Status.STOPPED
    assert chain.observe().step == 4  # stopped before step 4
    chain.set_drive(None)
    assert chain.step(3) is quasifluid.Status.OK and chain.observe().step == 7


def test_negative_return_aborts(chain):
    chain.set_drive(lambda d: -3 if d.step == 2 else 0)
    with pytest.raises(errors.AbortedError) as info:
        chain.step(10)
    assert "drive callback returned -1 before step 2" in info.value.message
    assert chain.observe().step == 2


def test_drive_values_are_validated_by_the_library(chain):
    chain.set_drive(lambda d: setattr(d, "velocity", math.nan))
    with pytest.raises(errors.InvalidArgumentError) as info:
        chain.step(3)
    assert "velocity = nan" in info.value.message
    chain.set_drive(lambda d: setattr(d, "pressure", -1.0))
    with pytest.raises(errors.InvalidArgumentError) as info:
        chain.step(3)
    assert "pressure = -1" in info.value.message


def test_exception_in_drive_stops_and_is_reraised_with_its_traceback(chain):
    class Boom(Exception):
        pass

    raised = Boom("from the drive")

    def exploding_drive(d):
        if d.step == 3:
            raise raised

    chain.set_drive(exploding_drive)
    with pytest.raises(Boom) as info:
        chain.step(50)
    assert info.value is raised  # the very object, not a copy or an AbortedError
    frames = [f.name for f in traceback.extract_tb(info.value.__traceback__)]
    assert "exploding_drive" in frames
    assert chain.observe().step == 3
    # the handle stays usable and the exception does not leak into later calls
    chain.set_drive(None)
    assert chain.step(2) is quasifluid.Status.OK


def test_exception_in_observer(chain):
    def observer(obs):
        if obs.step == 6:
            1 / 0

    chain.set_observer(observer, 2)
    with pytest.raises(ZeroDivisionError):
        chain.advance(1e3)
    assert chain.observe().step == 6


@pytest.mark.parametrize("exc", [KeyboardInterrupt, SystemExit, GeneratorExit])
def test_base_exceptions_propagate_too(chain, exc):
    def observer(obs):
        raise exc()

    chain.set_observer(observer)
    with pytest.raises(exc):
        chain.step(10)
    assert chain.observe().step == 1


def test_bad_return_value_is_a_type_error(chain):
    chain.set_observer(lambda obs: "stop")
    with pytest.raises(TypeError) as info:
        chain.step(10)
    assert "observe callback returned 'stop'" in str(info.value)


def test_observer_every_n_steps(chain):
    seen = []
    chain.set_observer(seen.append, 3)
    chain.step(10)
    assert [o.step for o in seen] == [3, 6, 9]
    assert all(isinstance(o, quasifluid.Observation) for o in seen)
    with pytest.raises(dataclasses.FrozenInstanceError):
        seen[0].layer_depth = 1.0
    assert seen[-1].time < chain.observe().time


def test_observer_stop(chain):
    chain.set_observer(lambda obs: obs.step >= 4)
    assert chain.step(100) is quasifluid.Status.STOPPED
    assert chain.observe().step == 4


@pytest.mark.parametrize("every,cls", [(0, errors.OutOfRangeError), (-1, errors.OutOfRangeError),
                                       ("2", errors.WrongTypeError), (2.0, errors.WrongTypeError)])
def test_observer_every_is_checked(chain, every, cls):
    with pytest.raises(cls) as info:
        chain.set_observer(lambda obs: None, every)
    assert "every" in info.value.message


def test_not_callable(chain):
    with pytest.raises(TypeError):
        chain.set_drive(42)


def test_mutating_calls_from_a_callback_are_busy(chain):
    results = {}

    def observer(obs):
        for name, call in [("step", lambda: chain.step(1)),
                           ("advance", lambda: chain.advance(1.0)),
                           ("run", chain.run),
                           ("set_drive", lambda: chain.set_drive(None)),
                           ("set_observer", lambda: chain.set_observer(None)),
                           ("close", chain.close)]:
            try:
                call()
                results[name] = None
            except errors.BusyError as exc:
                results[name] = exc.message
        # read-only calls work inside the callback
        results["read"] = (chain.observe().step, chain.state_hash(), len(chain.positions()),
                           chain.config()["layers"], chain.sliding_interfaces(), chain.stats())
        return 1

    chain.set_observer(observer)
    assert chain.step(5) is quasifluid.Status.STOPPED
    for name in ("step", "advance", "run", "set_drive", "set_observer"):
        assert results[name] and "busy" in results[name], name
    assert "close" in results["close"] and not chain.closed
    assert results["read"][0] == 1
    # the observer is still registered (set_observer(None) was refused)
    assert chain.step(5) is quasifluid.Status.STOPPED


def test_uncaught_busy_error_propagates_from_the_outer_step(chain):
    chain.set_drive(lambda d: chain.advance(1.0))
    with pytest.raises(errors.BusyError) as info:
        chain.step(3)
    assert "qf_chain_advance" in info.value.message
    assert chain.observe().step == 0


def test_thunks_are_kept_alive_while_registered(chain):
    calls = []

    def make():
        def local_observer(obs):
            calls.append(obs.step)
        return local_observer

    fn = make()
    ref = weakref.ref(fn)
    chain.set_observer(fn, 2)
    del fn
    gc.collect()
    assert ref() is not None  # the handle keeps the function and its thunk
    chain.step(4)
    assert calls == [2, 4]
    chain.set_observer(None)
    gc.collect()
    assert ref() is None  # released once unregistered
    chain.step(4)
    assert calls == [2, 4]


def test_replacing_a_callback(chain):
    first, second = [], []
    chain.set_observer(first.append)
    chain.step(2)
    chain.set_observer(second.append)
    chain.step(2)
    assert [o.step for o in first] == [1, 2] and [o.step for o in second] == [3, 4]


def test_two_chains_have_independent_callbacks():
    a_seen, b_seen = [], []
    with quasifluid.Chain(**SMALL) as a, quasifluid.Chain(**SMALL) as b:
        a.set_observer(lambda o: a_seen.append(o.step))
        b.set_observer(lambda o: b_seen.append(o.step), 2)

        def drive(d):  # stepping another handle from a callback is allowed
            if d.step == 1:
                b.step(4)

        a.set_drive(drive)
        a.step(3)
    assert a_seen == [1, 2, 3] and b_seen == [2, 4]
