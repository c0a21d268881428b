# Test suites: unit, validation, abi, python, fuzz (docs: tests of the user docs, in unit); benchmarks
# under bench (meson benchmark).
# Each model adds its own subdirectory; missing ones are skipped so that suites land alone.
cmocka_dep = dependency('cmocka')
test_include = include_directories('common')
test_deps = [quasifluid_internal_dep, cmocka_dep, m_dep, thread_dep]
test_env = environment()
# Tests run with GSL's default (aborting) error handler in place: the library must never
# reach it.
test_env.set('CMOCKA_MESSAGE_OUTPUT', 'TAP')

foreach suite : ['unit', 'validation', 'abi', 'fuzz', 'python', 'bench', 'docs']
  if fs.is_dir(suite) and fs.exists(suite / 'meson.build')
    subdir(suite)
  endif
endforeach
