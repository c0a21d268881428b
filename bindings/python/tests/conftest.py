# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures. The package under test is whatever `import quasifluid` finds
(PYTHONPATH: the source tree from `meson test`, the install tree from the installed test);
the library is QUASIFLUID_LIBRARY when set."""
import os
import pathlib

import pytest

import quasifluid

#: A small chain that steps fast but still forms a layer (defaults otherwise).
SMALL = dict(units="reduced", layers=12, ramp_time=0.0, velocity=5.0, average_time=20.0)


def source_root():
    """The project's source tree (for the map file and headers), or None."""
    root = os.environ.get("QF_SOURCE_ROOT")
    if root:
        return pathlib.Path(root)
    guess = pathlib.Path(__file__).resolve().parents[3]
    return guess if (guess / "lib" / "libquasifluid.map").exists() else None


@pytest.fixture
def chain():
    with quasifluid.Chain(**SMALL) as c:
        yield c


@pytest.fixture
def root():
    r = source_root()
    if r is None:
        pytest.skip("the project's source tree is not available")
    return r
