# The pure-Python ctypes package: installed into the Python 3 site directory (no extension).
# Debian's python3 first: a pyenv or venv python3 earlier in PATH would install elsewhere.
py_mod = import('python')
py3_inst = py_mod.find_installation('/usr/bin/python3', required: false)
if not py3_inst.found()
  py3_inst = py_mod.find_installation('python3', required: false)
endif
python_package_sources = files(
  'quasifluid/__init__.py',
  'quasifluid/_api.py',
  'quasifluid/_arrays.py',
  'quasifluid/_callbacks.py',
  'quasifluid/_handle.py',
  'quasifluid/_lib.py',
  'quasifluid/_loader.py',
  'quasifluid/_params.py',
  'quasifluid/_structs.py',
  'quasifluid/_version.py',
  'quasifluid/chain.py',
  'quasifluid/errors.py',
  'quasifluid/mca.py',
  'quasifluid/surface.py',
  'quasifluid/wear.py',
)
if py3_inst.found()
  # Where this interpreter imports from under the prefix: the first of its site directories
  # inside the prefix (Debian's python3: /usr/local/lib/python3.X/dist-packages for
  # /usr/local, /usr/lib/python3/dist-packages for /usr). meson's own choice for Debian,
  # lib/python3/dist-packages, is not searched under /usr/local. A prefix the interpreter does
  # not search gets its purelib scheme (lib/python3.X/site-packages), for PYTHONPATH.
  site_query = run_command(py3_inst, '-c', '''
import site, sys, sysconfig
prefix = sys.argv[1].rstrip("/")
for d in site.getsitepackages():
    if d.startswith(prefix + "/"):
        print(d, "searched")
        break
else:
    print(sysconfig.get_path("purelib", "posix_prefix", vars={"base": prefix}), "not-searched")
''', get_option('prefix'), check: true).stdout().strip().split(' ')
  python_install_dir = site_query[0]
  python_dir_searched = site_query[1] == 'searched'
  if not python_dir_searched
    message('the Python package goes to @0@, which @1@ does not search: add it to PYTHONPATH'
      .format(python_install_dir, py3_inst.full_path()))
  endif
  install_data(python_package_sources, install_dir: python_install_dir / 'quasifluid')
endif
