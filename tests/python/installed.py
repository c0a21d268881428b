# SPDX-License-Identifier: GPL-3.0-or-later
"""Installs the project with `meson install --destdir` into a scratch tree and runs the
package's quick tests there: `import quasifluid` from the installed site directory against
the installed library (exit 77 = skip when pytest is missing).

    installed.py BUILD_ROOT PYTHON_INSTALL_DIR LIBDIR TESTS_DIR [searched|not-searched]
"""
import importlib.util
import os
import subprocess
import sys
import tempfile

build_root, py_dir, libdir, tests_dir = sys.argv[1:5]
# "searched": the build found py_dir on the interpreter's path (a standard prefix)
searched_expected = len(sys.argv) > 5 and sys.argv[5] == "searched"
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
    # The package must land where this interpreter looks without PYTHONPATH: py_dir is on
    # its own sys.path (unless the prefix is one it does not search), and the DESTDIR copy
    # imports when that one entry of sys.path is pointed into the scratch tree.
    plain = {k: v for k, v in env.items() if k != "PYTHONPATH"}
    searched = subprocess.run([sys.executable, "-c", "import sys; print(%r in sys.path)" % py_dir],
                              env=plain, capture_output=True, text=True, check=True).stdout.strip()
    if searched != "True" and searched_expected:
        sys.exit("%s installs to %s, which it does not search (sys.path)" % (sys.executable,
                                                                             py_dir))
    if searched == "True":
        subprocess.run([sys.executable, "-c",
                        "import sys\n"
                        "sys.path[sys.path.index(%r)] = %r\n"
                        "import quasifluid\n"
                        "assert quasifluid.__file__.startswith(%r), quasifluid.__file__\n"
                        "print('imported without PYTHONPATH from', quasifluid.__file__)\n"
                        % (py_dir, site, site)], env=plain, check=True, cwd=dest)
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
