# The Python suite: pytest over bindings/python/tests against the freshly built shared
# library (QUASIFLUID_LIBRARY) and the package in the source tree (PYTHONPATH). Debian's
# /usr/bin/python3 with python3-pytest; without pytest the tests exit 77 (skipped).
py3_test = find_program('/usr/bin/python3', required: false)
if not py3_test.found() or not get_option('python')
  subdir_done()
endif

hash_ref = executable('hash_ref', 'hash_ref.c', dependencies: quasifluid_dep)
python_tests_dir = meson.project_source_root() / 'bindings' / 'python' / 'tests'
# A sanitized library cannot be dlopen()ed by an uninstrumented python3 unless the ASan
# runtime is preloaded. Python's own allocations at exit are not ours to report
# (detect_leaks=0: the leak test measures the resident size instead), and a small
# quarantine keeps that measure meaningful while use-after-free is still caught.
sanitizer_env = {}
if get_option('b_sanitize').contains('address')
  libasan = run_command(cc.cmd_array() + ['-print-file-name=libasan.so'], check: true).stdout().strip()
  sanitizer_env = {'LD_PRELOAD': libasan, 'ASAN_OPTIONS': 'detect_leaks=0:quarantine_size_mb=4',
                   'QF_LEAK_ITERATIONS': '20000'}
endif
python_env = environment(sanitizer_env + {
  'QUASIFLUID_LIBRARY': libquasifluid_shared.full_path(),
  'PYTHONPATH': meson.project_source_root() / 'bindings' / 'python',
  'PYTHONDONTWRITEBYTECODE': '1',
  'QF_HASH_REF': hash_ref.full_path(),
  'QF_SOURCE_ROOT': meson.project_source_root(),
} + (is_variable('quasifluid_exe') ? {'QF_CLI': quasifluid_exe.full_path()} : {}))

foreach t : ['test_loader', 'test_api', 'test_errors', 'test_params', 'test_chain',
             'test_callbacks', 'test_interrupt', 'test_arrays', 'test_hash', 'test_leak',
             'test_wear', 'test_surface', 'test_mca', 'test_mca_readouts', 'test_checkpoint']
  test(t, py3_test,
    args: [files('run_pytest.py'), python_tests_dir / t + '.py'],
    env: python_env, suite: 'python',
    depends: [libquasifluid_shared, hash_ref] + (is_variable('quasifluid_exe') ? [quasifluid_exe] : []),
    timeout: t == 'test_leak' ? 300 : 60)
endforeach

# The guard itself: a selection that collects nothing must fail, not pass.
test('pytest-empty-selection-fails', py3_test,
  args: [files('run_pytest.py'), '-k', 'no_test_is_called_like_this',
         python_tests_dir / 'test_errors.py'],
  env: python_env, suite: 'python', depends: [libquasifluid_shared], should_fail: true)

# The same package installed by `meson install --destdir` into a scratch tree, imported
# from there against the installed library.
if is_variable('python_install_dir')
  test('installed', py3_test,
    args: [files('installed.py'), meson.project_build_root(), python_install_dir,
           get_option('prefix') / get_option('libdir'), python_tests_dir,
           python_dir_searched ? 'searched' : 'not-searched'],
    env: sanitizer_env + {'PYTHONDONTWRITEBYTECODE': '1', 'QF_HASH_REF': hash_ref.full_path(),
          'QF_SOURCE_ROOT': meson.project_source_root()} +
         (is_variable('quasifluid_exe') ? {'QF_CLI': quasifluid_exe.full_path()} : {}),
    suite: 'python', timeout: 120, is_parallel: false,
    depends: [libquasifluid_shared, hash_ref] + (is_variable('quasifluid_exe') ? [quasifluid_exe] : []))
endif

# `pip install bindings/python` (offline, system setuptools) into a scratch target.
test('pip-install', py3_test,
  args: [files('pip_install.py'), meson.project_source_root() / 'bindings' / 'python',
         libquasifluid_shared.full_path()],
  env: sanitizer_env + {'PYTHONDONTWRITEBYTECODE': '1'},
  suite: 'python', depends: [libquasifluid_shared], timeout: 120)

# The examples keep working: each runs its --quick form against the built library.
python_examples = {
  'example-chain-depth': 'chain_depth_vs_velocity.py',
  'example-wear-from-chain': 'wear_from_chain.py',
  'example-surface-psd': 'surface_psd.py',
  'example-mca-modulus': 'mca_modulus.py',
}
foreach name, script : python_examples
  test(name, py3_test,
    args: [meson.project_source_root() / 'examples' / 'python' / script, '--quick'],
    env: python_env, suite: 'python', depends: [libquasifluid_shared], timeout: 60)
endforeach
