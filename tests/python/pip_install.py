# SPDX-License-Identifier: GPL-3.0-or-later
"""`pip install bindings/python` works offline with the system's setuptools, and the result
imports against the built library. The source is copied first: setuptools builds in-tree
and would leave build/ and *.egg-info in the project. Exit 77 (skip) without pip/setuptools.

    pip_install.py PACKAGE_SOURCE_DIR LIBRARY
"""
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile

source, library = sys.argv[1:3]
for module in ("pip", "setuptools"):
    if importlib.util.find_spec(module) is None:
        print("%s is not installed for %s: skipping" % (module, sys.executable))
        sys.exit(77)

with tempfile.TemporaryDirectory(prefix="qf-pip-") as tmp:
    copy = os.path.join(tmp, "src")
    shutil.copytree(source, copy, ignore=shutil.ignore_patterns(
        "__pycache__", "build", "*.egg-info", "tests"))
    target = os.path.join(tmp, "site")
    env = dict(os.environ, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PIP_ROOT_USER_ACTION="ignore")
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-build-isolation",
                    "--no-deps", "--target", target, copy], check=True, env=env)
    env = dict(os.environ, PYTHONPATH=target, QUASIFLUID_LIBRARY=library,
               PYTHONDONTWRITEBYTECODE="1")
    subprocess.run([sys.executable, "-c",
                    "import quasifluid\n"
                    "assert quasifluid.__file__.startswith(%r), quasifluid.__file__\n"
                    "with quasifluid.Chain(layers=3) as c:\n"
                    "    c.step(5)\n"
                    "print('pip-installed quasifluid', quasifluid.__version__, 'OK')\n"
                    % target], check=True, env=env, cwd=tmp)
