# SPDX-License-Identifier: GPL-3.0-or-later
"""Installs the project with `meson install --destdir` into a scratch tree and runs the
package's quick tests there: `import quasifluid` from the installed site directory against
the installed library (exit 77 = skip when pytest is missing).

    installed.py BUILD_ROOT PYTHON_INSTALL_DIR LIBDIR TESTS_DIR
"""
import importlib.util
import os
import subprocess
import sys
import tempfile

build_root, py_dir, libdir, tests_dir = sys.argv[1:5]
if importlib.util.find_spec("pytest") is None:
    print("pytest is not installed for %s: skipping" % sys.executable)
    sys.exit(77)

with tempfile.TemporaryDirectory(prefix="qf-installed-") as dest:
    subprocess.run(["meson", "install", "-C", build_root, "--no-rebuild", "--quiet",
                    "--destdir", dest], check=True, stdout=subprocess.DEVNULL)
    site = dest + py_dir
    library = os.path.join(dest + libdir, "libquasifluid.so.1")
    for path in (os.path.join(site, "quasifluid", "__init__.py"), library):
        if not os.path.exists(path):
            sys.exit("not installed: %s" % path)
    env = dict(os.environ, PYTHONPATH=site, QUASIFLUID_LIBRARY=library,
               PYTHONDONTWRITEBYTECODE="1")
    # the smoke check first: the installed package and library are the ones imported
    subprocess.run([sys.executable, "-c",
                    "import quasifluid, sys\n"
                    "assert quasifluid.__file__.startswith(%r), quasifluid.__file__\n"
                    "assert quasifluid.LIBRARY_PATH == %r\n"
                    "with quasifluid.Chain(layers=4) as c:\n"
                    "    c.step(10)\n"
                    "    print('installed quasifluid', quasifluid.__version__, c.state_hash())\n"
                    % (site, library)], env=env, check=True, cwd=dest)
    tests = [os.path.join(tests_dir, t + ".py") for t in
             ("test_errors", "test_params", "test_chain", "test_callbacks", "test_hash", "test_wear", "test_surface",
              "test_mca", "test_api")]
    code = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__),
                                                         "run_pytest.py")] + tests,
                          env=env, cwd=dest).returncode
    sys.exit(code)
