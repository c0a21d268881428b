# SPDX-License-Identifier: GPL-3.0-or-later
"""The loader: search order, and failures that name the path and both versions."""
import ctypes
import os
import shutil
import subprocess
import sys

import pytest

import quasifluid
from quasifluid import _loader
from quasifluid._lib import api

LIBRARY = api.path


def test_loaded_library_and_versions():
    assert quasifluid.LIBRARY_ABI == quasifluid.EXPECTED_ABI == 1
    assert quasifluid.LIBRARY_VERSION == quasifluid.__version__  # package and library agree
    if os.environ.get("QUASIFLUID_LIBRARY"):
        assert quasifluid.LIBRARY_PATH == os.environ["QUASIFLUID_LIBRARY"]


def test_search_order(tmp_path):
    env = {"QUASIFLUID_LIBRARY": "/explicit/libquasifluid.so.1"}
    assert _loader.candidates(env, str(tmp_path), lambda name: "libquasifluid.so.1") == [
        ("$QUASIFLUID_LIBRARY", "/explicit/libquasifluid.so.1")]  # nothing else when set
    assert _loader.candidates({}, str(tmp_path), lambda name: None) == [
        ("soname", "libquasifluid.so.1")]
    (tmp_path / "libquasifluid.so.1").write_bytes(b"")
    found = _loader.candidates({"QUASIFLUID_LIBRARY": ""}, str(tmp_path),
                               lambda name: "libquasifluid.so.1" if name == "quasifluid" else None)
    assert found == [("next to the package", str(tmp_path / "libquasifluid.so.1")),
                     ("ctypes.util.find_library", "libquasifluid.so.1"),
                     ("soname", "libquasifluid.so.1")]


def test_missing_explicit_library_names_the_path():
    with pytest.raises(_loader.LibraryError) as info:
        _loader.load(environ={"QUASIFLUID_LIBRARY": "/nonexistent/libquasifluid.so.1"})
    text = str(info.value)
    assert "/nonexistent/libquasifluid.so.1" in text and "ABI 1" in text
    assert quasifluid.__version__ in text and "QUASIFLUID_LIBRARY" in text
    assert isinstance(info.value, ImportError)


def test_abi_mismatch_names_the_path_and_both_versions():
    with pytest.raises(_loader.LibraryError) as info:
        _loader.load(expected_abi=99, environ={"QUASIFLUID_LIBRARY": LIBRARY})
    text = str(info.value)
    assert "ABI version mismatch" in text and LIBRARY in text
    assert "ABI 1;" in text and "ABI 99" in text  # the library's and the package's
    assert "libquasifluid " + quasifluid.LIBRARY_VERSION in text


def test_struct_mirror_mismatch_is_refused():
    class Shorter(ctypes.Structure):
        _fields_ = [("struct_size", ctypes.c_size_t), ("step", ctypes.c_uint64)]

    with pytest.raises(_loader.LibraryError) as info:
        _loader.load(environ={"QUASIFLUID_LIBRARY": LIBRARY},
                     mirrors={"qf_observation_size": Shorter})
    text = str(info.value)
    assert "qf_observation_size() = %d" % api.qf_observation_size() in text
    assert "Shorter has 16 bytes" in text and LIBRARY in text


def test_every_mirror_matches_the_library():
    from quasifluid import _structs
    for size_fn, struct in _structs.STRUCT_MIRRORS.items():
        assert getattr(api, size_fn)() == ctypes.sizeof(struct), size_fn


def run(code, env, cwd=None):
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, timeout=60, cwd=cwd)


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k != "QUASIFLUID_LIBRARY"}
    env.update(extra)
    return env


def test_import_fails_with_the_message(tmp_path):
    done = run("import quasifluid", clean_env(QUASIFLUID_LIBRARY=str(tmp_path / "nope.so")))
    assert done.returncode != 0
    assert "LibraryError" in done.stderr and str(tmp_path / "nope.so") in done.stderr


def test_library_next_to_the_package_is_found(tmp_path):
    package = os.path.dirname(quasifluid.__file__)
    copy = tmp_path / "quasifluid"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__", "*.so*"))
    shutil.copy(os.path.realpath(LIBRARY), copy / "libquasifluid.so.1")
    done = run("import quasifluid; print(quasifluid.LIBRARY_PATH)",
               clean_env(PYTHONPATH=str(tmp_path)), cwd=str(tmp_path))
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == str(copy / "libquasifluid.so.1")
