# ABI suite: the exported symbols, the abidiff baseline and the installed library.
# The scripts use only bash and the Python standard library.
python3 = find_program('/usr/bin/python3', 'python3')
nm = find_program('nm')
readelf = find_program('readelf')
bash = find_program('bash')
abi_headers = meson.project_source_root() / 'include' / 'quasifluid'
abi_build_headers = meson.project_build_root() / 'include' / 'quasifluid'

# The checker's parsers on tricky input (so that the symbol test can fail).
test('abi-symbols-parser', python3,
  args: [files('check_symbols.py'), '--self-test'],
  suite: 'abi', protocol: 'tap')

# Exported symbols == version script == QF_API declarations; qf_ prefix; SONAME; .a.
test('abi-symbols', python3,
  args: [files('check_symbols.py'),
    '--shared', libquasifluid_shared, '--static', libquasifluid_static,
    '--map', map_file, '--headers', abi_headers,
    '--abi-version', abi_version.to_string(),
    '--nm', nm.full_path(), '--readelf', readelf.full_path()],
  suite: 'abi', protocol: 'tap')

# abidiff of tests/abi/libquasifluid.abi against this build; any non-zero exit fails,
# exit 77 (skip) only when abidw/abidiff are not installed.
test('abi-diff', bash,
  args: [files('abi_diff.sh'), files('libquasifluid.abi'), libquasifluid_shared,
    abi_headers, abi_build_headers],
  suite: 'abi', timeout: 60)

# meson install --destdir, then outside programs built with pkg-config only.
test('abi-install', bash,
  args: [files('install_test.sh'), meson.project_build_root(), meson.project_source_root(),
    get_option('b_sanitize')],
  env: {'CC': cc.cmd_array()[0]},
  depends: [libquasifluid_shared, libquasifluid_static],
  suite: 'abi', protocol: 'tap', timeout: 120)

# A host meson project gets the library as a subproject (meson.override_dependency).
test('abi-subproject', bash,
  args: [files('subproject_test.sh'), meson.project_source_root()],
  suite: 'abi', timeout: 180)
