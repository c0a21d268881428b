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
  py3_inst.install_sources(python_package_sources, subdir: 'quasifluid', pure: true)
  python_install_dir = py3_inst.get_install_dir(pure: true)
endif
