# SPDX-License-Identifier: GPL-3.0-or-later
"""Arrays as numpy arrays where numpy is importable, as lists otherwise; numpy lazily."""
import importlib.util
import os
import subprocess
import sys

import pytest

import quasifluid
from quasifluid import errors
from conftest import SMALL

NAMES = list(quasifluid.Chain.ARRAYS)


@pytest.fixture
def stepped(chain):
    chain.advance(40.0)
    return chain


@pytest.mark.parametrize("name", NAMES)
def test_numpy_and_list_paths_agree(stepped, name):
    np = pytest.importorskip("numpy")
    array = stepped.array(name)
    listed = stepped.array(name, numpy=False)
    assert isinstance(array, np.ndarray) and type(listed) is list
    assert array.shape == (SMALL["layers"] + 1,) and len(listed) == SMALL["layers"] + 1
    assert array.dtype == (np.bool_ if name == "sliding" else np.float64)
    assert array.tolist() == listed  # bit for bit: the same library copy
    assert getattr(stepped, name)().tolist() == listed


def test_env_var_forces_lists(stepped, monkeypatch):
    monkeypatch.setenv("QUASIFLUID_NO_NUMPY", "1")
    assert type(stepped.positions()) is list
    assert all(type(v) is bool for v in stepped.sliding())
    monkeypatch.setenv("QUASIFLUID_NO_NUMPY", "0")
    pytest.importorskip("numpy")
    assert type(stepped.positions()) is not list


def test_arrays_are_consistent_with_the_counts(stepped):
    sliding = stepped.sliding(numpy=False)
    total, top = stepped.sliding_interfaces()
    assert sum(sliding) == total
    assert all(sliding[:top]) and (top == len(sliding) or not sliding[top])
    positions = stepped.positions(numpy=False)
    assert positions[0] == pytest.approx(stepped.observe().time * SMALL["velocity"])


def test_unknown_array(stepped):
    with pytest.raises(errors.InvalidArgumentError):
        stepped.array("temperatures")


def run_python(code, **env):
    full = dict(os.environ, **env)
    done = subprocess.run([sys.executable, "-c", code], env=full, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_numpy_is_imported_lazily():
    out = run_python(
        "import sys, quasifluid\n"
        "assert 'numpy' not in sys.modules, 'imported by import quasifluid'\n"
        "c = quasifluid.Chain(layers=3)\n"
        "c.step(2); c.observe(); c.config(); c.positions(numpy=False)\n"
        "assert 'numpy' not in sys.modules, 'imported by the list path'\n"
        "print(type(c.positions()).__name__)\n")
    expected = "ndarray" if importlib.util.find_spec("numpy") else "list"
    assert out.strip() == expected


def test_works_without_numpy_installed():
    # A meta-path finder that makes numpy unimportable, as on a system without it.
    out = run_python(
        "import sys\n"
        "class NoNumpy:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name == 'numpy' or name.startswith('numpy.'):\n"
        "            raise ImportError('numpy blocked for the test')\n"
        "sys.meta_path.insert(0, NoNumpy())\n"
        "import quasifluid\n"
        "c = quasifluid.Chain(layers=3)\n"
        "c.step(5)\n"
        "p = c.positions()\n"
        "assert type(p) is list and len(p) == 4, p\n"
        "try:\n"
        "    c.positions(numpy=True)\n"
        "except ImportError:\n"
        "    print('ok')\n")
    assert out.strip() == "ok"
