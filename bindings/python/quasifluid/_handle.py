# SPDX-License-Identifier: GPL-3.0-or-later
"""The common Python shape of every libquasifluid handle.

A model class sets ``MODEL = "<model>"`` (the C prefix) and inherits construction from
keyword arguments of the model's parameter table, ``close()`` and the context manager,
the last error message, the effective config, callbacks and the pull observation
(:class:`Handle`); a model with the common step/advance/run/state_hash functions derives
from :class:`SteppingHandle`. It adds only its own functions (see chain.py); a model whose
stepping differs (the wear estimator's step takes a dt) builds it on ``_stepping``.
"""
import collections.abc
import ctypes
import numbers
import os
import threading
import weakref

from . import _callbacks
from . import _params
from . import _structs as s
from . import errors
from ._api import text
from ._lib import api


class Handle:
    """Base class of the handle objects (not instantiated directly)."""

    MODEL = None

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if cls.MODEL is None:
            return
        rows = _params.parameters(cls.MODEL)
        cls.__doc__ = (cls.__doc__ or "") + "\n\nKeyword arguments (the library's table):\n\n" + \
            "\n".join("- " + row.describe() for row in rows) + "\n"

    def __init__(self, config=None, /, **params):
        self._adopt(None)
        if isinstance(config, collections.abc.Mapping):
            params = dict(config, **params)
            config = None
        cfg = _params.Config(self.MODEL, config, **params)
        handle = ctypes.c_void_p()
        message = ctypes.create_string_buffer(s.ERROR_MESSAGE_SIZE)
        status = api.model(self.MODEL, "create")(cfg.buffer, ctypes.byref(handle), message,
                                                  len(message))
        errors.check(status, lambda: text(message.value))
        self._h = handle.value

    def _adopt(self, pointer):
        self._h = pointer
        self._callbacks = {}
        self._depth = 0
        self._pending = None
        # held by a stepping call, close and the copies: another thread that tries one of
        # them meanwhile gets BusyError instead of racing the library (read-only calls go on)
        self._lock = threading.RLock()

    @classmethod
    def _from_pointer(cls, pointer):
        obj = cls.__new__(cls)
        obj._adopt(pointer)
        return obj

    # -- life cycle --------------------------------------------------------------------------
    @classmethod
    def parameters(cls):
        """The model's parameter table: a tuple of :class:`quasifluid.Parameter`."""
        return _params.parameters(cls.MODEL)

    @classmethod
    def default_config(cls, **params):
        """A :class:`quasifluid.Config` of this model with the defaults and ``params``."""
        return _params.Config(cls.MODEL, None, **params)

    @property
    def closed(self):
        return self._h is None

    def close(self):
        """Destroys the handle (idempotent). Not allowed from inside its own callbacks."""
        if self._h is None:
            return
        if self._depth:
            raise errors.error_for(-10, "%s.close() called from a callback during a step: the "
                                   "handle is busy" % type(self).__name__)
        with self._exclusive("close"):
            if self._h is None:
                return
            handle, self._h = self._h, None
            api.model(self.MODEL, "destroy")(handle)
            self._callbacks.clear()

    def _exclusive(self, what):
        """The handle's lock, or BusyError when another thread holds it (a step running)."""
        lock = self._lock
        if not lock.acquire(blocking=False):
            raise errors.error_for(-10, "%s.%s: the handle is busy in another thread"
                                   % (type(self).__name__, what))
        return _Release(lock)

    # -- checkpoints (docs/checkpoint.md) ------------------------------------------------------
    def save(self, path=None):
        """The checkpoint as bytes, or written atomically to ``path`` (then None)."""
        with self._exclusive("save"):
            handle = self._handle()
            if path is not None:
                self._check(self._fn("save_file")(handle, os.fsencode(path)))
                return None
            size = ctypes.c_size_t()
            self._check(self._fn("save")(handle, None, 0, ctypes.byref(size)))
            buffer = ctypes.create_string_buffer(size.value)
            self._check(self._fn("save")(handle, buffer, size.value, ctypes.byref(size)))
            return buffer.raw[:size.value]

    @classmethod
    def load(cls, data):
        """A new handle from checkpoint bytes (FormatError when they are not one of this
        model's, naming what is wrong)."""
        data = bytes(data)
        return cls._new_from("load", data, len(data))

    @classmethod
    def load_file(cls, path):
        """A new handle from a checkpoint file written by :meth:`save`."""
        return cls._new_from("load_file", os.fsencode(path))

    @classmethod
    def _new_from(cls, verb, *args):
        handle = ctypes.c_void_p()
        message = ctypes.create_string_buffer(s.ERROR_MESSAGE_SIZE)
        status = api.model(cls.MODEL, verb)(*args, ctypes.byref(handle), message, len(message))
        errors.check(status, lambda: text(message.value))
        return cls._from_pointer(handle.value)

    def clone(self):
        """An independent handle with the same config, state and generator (no callbacks)."""
        with self._exclusive("clone"):
            handle = ctypes.c_void_p()
            message = ctypes.create_string_buffer(s.ERROR_MESSAGE_SIZE)
            status = self._fn("clone")(self._handle(), ctypes.byref(handle), message,
                                       len(message))
            errors.check(status, lambda: text(message.value))
            return type(self)._from_pointer(handle.value)

    def __copy__(self):
        return self.clone()

    def __deepcopy__(self, memo):
        return self.clone()

    def __reduce__(self):
        return (_restore, (type(self), self.save()))

    def __enter__(self):
        self._handle()
        return self

    def __exit__(self, *exc_info):
        self.close()

    def __del__(self):
        try:
            if getattr(self, "_h", None) is not None and not self._depth:
                self.close()
        except Exception:  # interpreter shutdown: the library may already be gone
            pass

    def _handle(self):
        if self._h is None:
            raise errors.ClosedError("operation on a closed %s" % type(self).__name__)
        return self._h

    def _fn(self, verb):
        return api.model(self.MODEL, verb)

    def _check(self, status):
        return errors.check(status, self.last_error)

    def _call(self, verb, *args):
        return self._check(self._fn(verb)(self._handle(), *args))

    def last_error(self):
        """The library's message of the last failure on this handle ("" if none)."""
        return text(self._fn("last_error")(self._h)) if self._h is not None else ""

    def config(self):
        """The effective configuration (automatic values resolved) as a dict by name."""
        cfg = _params.Config(self.MODEL)
        self._call("get_config", cfg.buffer)
        return cfg.as_dict()

    def observe(self):
        """The current state as a frozen :class:`quasifluid.Observation`."""
        struct = s.ObservationStruct(struct_size=ctypes.sizeof(s.ObservationStruct))
        self._call("observe", ctypes.byref(struct))
        return s.record_from(s.Observation, struct)

    # -- callbacks ---------------------------------------------------------------------------
    def set_drive(self, fn):
        """Registers ``fn(drive)``, called before every step (None removes it).

        ``fn`` may assign ``drive.velocity``, ``drive.shear_stress``, ``drive.pressure`` and
        returns None or 0 to continue, > 0 to stop cleanly (the stepping call returns
        Status.STOPPED), < 0 to abort (AbortedError). An exception raised in ``fn`` stops the
        step and propagates from the stepping call.
        """
        self._register("drive", fn, None)

    def set_observer(self, fn, every=1):
        """Registers ``fn(observation)``, called after every ``every`` steps (None removes).

        Return values and exceptions as for :meth:`set_drive`. The handle is locked during
        the call: read-only methods work, mutating ones raise BusyError.
        """
        if isinstance(every, bool) or not isinstance(every, numbers.Integral):
            raise errors.error_for(-5, "set_observer: every = %r: must be an int >= 1" % (every,))
        if every < 0 or every >= 2 ** 64:
            raise errors.error_for(-4, "set_observer: every = %d: must be >= 1 and < 2^64"
                                   % every)
        self._register("observer", fn, int(every))

    def _register(self, kind, fn, every):
        handle = self._handle()
        if fn is not None and not callable(fn):
            raise TypeError("%s callback must be callable or None, not %r" % (kind, fn))
        ref = weakref.ref(self)
        if kind == "drive":
            thunk = _callbacks.drive_thunk(ref, fn) if fn is not None else s.NULL_DRIVE_FN
            status = self._fn("set_drive")(handle, thunk, None)
        else:
            thunk = _callbacks.observe_thunk(ref, fn) if fn is not None else s.NULL_OBSERVE_FN
            status = self._fn("set_observer")(handle, thunk, None, every)
        self._check(status)  # on failure the old thunk stays registered and alive
        if fn is None:
            self._callbacks.pop(kind, None)
        else:
            self._callbacks[kind] = (fn, thunk)

    # -- stepping (the C call that may run callbacks) -----------------------------------------
    def _stepping(self, verb, *args, long=True):
        handle = self._handle()
        fn = self._fn(verb)
        if self._depth:  # called from one of our callbacks: the library answers QF_ERR_BUSY
            return self._check(fn(handle, *args))
        with self._exclusive(verb):
            return self._stepping_locked(handle, fn, verb, args, long)

    def _stepping_locked(self, handle, fn, verb, args, long):
        sentinel = long and not self._callbacks
        restore = _callbacks.install_sigint() if (long or self._callbacks) else None
        if restore is not None:
            _callbacks.interrupt.flag = False
        self._pending = None
        self._depth = 1
        try:
            if sentinel:
                self._check(self._fn("set_observer")(handle, _callbacks.SENTINEL, None,
                                                     _callbacks.INTERRUPT_CHECK_EVERY))
            try:
                status = fn(handle, *args)
            finally:
                if sentinel:
                    self._fn("set_observer")(handle, s.NULL_OBSERVE_FN, None, 1)
        finally:
            self._depth = 0
            if restore is not None:
                restore()
        interrupted = restore is not None and _callbacks.interrupt.flag
        if restore is not None:
            _callbacks.interrupt.flag = False
        pending, self._pending = self._pending, None
        if pending is not None:
            raise pending
        if interrupted:
            raise KeyboardInterrupt("%s.%s stopped by SIGINT after step %d"
                                    % (type(self).__name__, verb, self.observe().step))
        return self._check(status)

    def __repr__(self):
        if self._h is None:
            return "<quasifluid.%s (closed)>" % type(self).__name__
        obs = self.observe()
        return "<quasifluid.%s step=%d time=%g s>" % (type(self).__name__, obs.step, obs.time)


class _Release:
    """Releases a lock acquired by Handle._exclusive at the end of a with block."""

    def __init__(self, lock):
        self._lock = lock

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self._lock.release()


def _restore(cls, data):
    """Unpickles a handle from its checkpoint."""
    return cls.load(data)


def check_count(what, n):
    """n as an int in [0, 2^64) or the WrongType/OutOfRange error naming ``what``."""
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        raise errors.error_for(-5, "%s = %r: must be an int >= 0" % (what, n))
    if n < 0 or n >= 2 ** 64:
        raise errors.error_for(-4, "%s = %d: must be >= 0 and < 2^64" % (what, n))
    return int(n)


def check_real(what, value):
    """value as a float or the WrongTypeError naming ``what`` (bounds are the library's)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise errors.error_for(-5, "%s = %r: must be a number" % (what, value))
    return float(value)


class SteppingHandle(Handle):
    """A handle with the host-driven time of the common pattern: qf_<model>_step(h, n),
    _advance(h, duration), _run(h) and _state_hash (see _api.handle_family)."""

    MODEL = None

    def step(self, n=1):
        """Takes ``n`` steps; returns Status.OK, or Status.STOPPED if a callback stopped."""
        n = check_count("step: n", n)
        return self._stepping("step", n, long=n > _callbacks.INTERRUPT_CHECK_EVERY)

    def advance(self, duration):
        """Integrates over ``duration`` seconds; returns Status.OK or Status.STOPPED."""
        return self._stepping("advance", check_real("advance: duration (s)", duration))

    def run(self):
        """Integrates up to the configured ``duration``; returns Status.OK or STOPPED."""
        return self._stepping("run")

    def state_hash(self):
        """64-bit hash of the dynamic state (equal for equal seeds and builds)."""
        value = ctypes.c_uint64()
        self._call("state_hash", ctypes.byref(value))
        return value.value
