# SPDX-License-Identifier: GPL-3.0-or-later
"""Finds and opens libquasifluid, then checks that it is the ABI this package mirrors.

Search order (the first library that opens *and* passes the checks wins):

1. the path in the environment variable ``QUASIFLUID_LIBRARY`` (if set, nothing else is
   tried: an explicit choice that fails is an error, not a reason to pick another library);
2. a library file next to the package (``quasifluid/libquasifluid.so.1``), for bundles;
3. ``ctypes.util.find_library('quasifluid')`` (the linker cache);
4. the soname ``libquasifluid.so.1`` (the dynamic loader's own search path).

The checks: ``qf_abi_version()`` equals the package's expected ABI, and every ctypes mirror
has the size the library reports (``qf_observation_size()`` ...), and every model's opaque
config buffer of ``qf_<model>_config_size()`` bytes is accepted by
``qf_<model>_config_init_sized``. A failure names the path and both versions.
"""
import ctypes
import ctypes.util
import os

from ._version import EXPECTED_ABI, SONAME, __version__

ENV_VAR = "QUASIFLUID_LIBRARY"
_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
_BUNDLED_NAMES = (SONAME, "libquasifluid.so")


class LibraryError(ImportError):
    """libquasifluid could not be found, opened, or is not the ABI this package mirrors."""


def candidates(environ=None, package_dir=_PACKAGE_DIR, find_library=None):
    """The (origin, path) pairs to try, in order. ``find_library`` is injectable for tests."""
    environ = os.environ if environ is None else environ
    explicit = environ.get(ENV_VAR)
    if explicit:
        return [("$" + ENV_VAR, explicit)]
    found = []
    for name in _BUNDLED_NAMES:
        path = os.path.join(package_dir, name)
        if os.path.exists(path):
            found.append(("next to the package", path))
    name = (find_library or ctypes.util.find_library)("quasifluid")
    if name:
        found.append(("ctypes.util.find_library", name))
    found.append(("soname", SONAME))
    return found


def check(api, path, expected_abi=EXPECTED_ABI, mirrors=None, models=None):
    """Raises LibraryError unless the library behind ``api`` matches this package.

    ``mirrors`` maps a size function to a ctypes Structure; ``models`` lists the models whose
    config buffers are checked. Both default to the package's own tables.
    """
    from . import _api, _structs

    mirrors = _structs.STRUCT_MIRRORS if mirrors is None else mirrors
    models = _api.MODELS if models is None else models
    found = api.qf_abi_version()
    lib_version = (api.qf_version_string() or b"?").decode()
    versions = ("library %s: libquasifluid %s, ABI %d; this package: quasifluid %s, ABI %d"
                % (path, lib_version, found, __version__, expected_abi))
    if found != expected_abi:
        raise LibraryError("ABI version mismatch: " + versions)
    for size_fn, struct in mirrors.items():
        lib_size = getattr(api, size_fn)()
        if lib_size != ctypes.sizeof(struct):
            raise LibraryError("struct size mismatch: %s() = %d bytes, the package's mirror %s "
                               "has %d bytes (%s)" % (size_fn, lib_size, struct.__name__,
                                                      ctypes.sizeof(struct), versions))
    for model in models:
        size = api.model(model, "config_size")()
        # The config starts with its size_t struct_size and ends with the message buffer.
        minimum = ctypes.sizeof(ctypes.c_size_t) + _structs.ERROR_MESSAGE_SIZE
        buffer = ctypes.create_string_buffer(max(size, minimum))
        status = api.model(model, "config_init_sized")(buffer, size)
        stored = ctypes.c_size_t.from_buffer(buffer).value
        if size < minimum or status != 0 or stored != size:
            raise LibraryError("qf_%s_config_size() = %d bytes is not a config this package can "
                               "handle (init status %d, stored struct_size %d) (%s)"
                               % (model, size, status, stored, versions))


def load(expected_abi=EXPECTED_ABI, environ=None, package_dir=_PACKAGE_DIR,
         find_library=None, mirrors=None):
    """Opens the first acceptable library; returns the checked ``_api.Api`` table object."""
    from . import _api

    tried = []
    for origin, path in candidates(environ, package_dir, find_library):
        try:
            cdll = ctypes.CDLL(path)
        except OSError as exc:
            tried.append("%s (%s): %s" % (path, origin, exc))
            continue
        api = _api.Api(cdll, path)
        try:
            check(api, path, expected_abi, mirrors)
        except LibraryError as exc:
            tried.append("%s (%s): %s" % (path, origin, exc))
            continue
        return api
    raise LibraryError("cannot load libquasifluid for quasifluid %s (ABI %d); tried:\n  %s\n"
                       "Set %s to the path of libquasifluid.so.%d."
                       % (__version__, expected_abi, "\n  ".join(tried), ENV_VAR, expected_abi))
