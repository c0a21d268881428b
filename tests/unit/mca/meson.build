foreach t : ['test_mca_params', 'test_mca_elastic', 'test_mca_api', 'test_mca_sweep', 'test_mca_fused',
    'test_mca_plastic', 'test_mca_pair_plastic', 'test_mca_switch', 'test_mca_load',
    'test_mca_readouts', 'test_mca_window_api', 'test_mca_scene', 'test_mca_checkpoint',
    'test_mca_set_state', 'test_mca_candidate_weld', 'test_mca_broken_contact']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'mca'], protocol: 'tap', env: test_env)
endforeach

# The `quasifluid mca` subcommand, run as a user would.
mca_python = find_program('/usr/bin/python3', 'python3', required: false)
if is_variable('quasifluid_exe') and mca_python.found()
  test('cli_mca', mca_python, args: [files('test_cli_mca.py'), quasifluid_exe],
    suite: ['unit', 'mca'], protocol: 'tap', env: test_env, timeout: 60)
endif

# The quasi-static test of `quasifluid mca loading=...`: its contract is read from docs/cli.md.
if is_variable('quasifluid_exe') and mca_python.found()
  test('cli_mca_loading', mca_python,
    args: [files('test_cli_mca_loading.py'), quasifluid_exe,
      meson.project_source_root() / 'docs' / 'cli.md'],
    suite: ['unit', 'mca'], protocol: 'tap', env: test_env, timeout: 60)
endif

# `quasifluid snapshot`: the XYZ, VTK, PNG and SVG it writes from checkpoints that
# mca_checkpoint_tool makes, parsed and compared with the same checkpoint's arrays.
if is_variable('quasifluid_exe') and mca_python.found() and fs.exists(
    meson.project_source_root() / 'tools' / 'quasifluid' / 'cmd_snapshot.c')
  mca_checkpoint_tool = executable('mca_checkpoint_tool', 'mca_checkpoint_tool.c',
    dependencies: [quasifluid_dep, m_dep])
  test('cli_snapshot', mca_python,
    args: [files('test_cli_snapshot.py'), quasifluid_exe, mca_checkpoint_tool],
    suite: ['unit', 'mca', 'cli'], protocol: 'tap', env: test_env, timeout: 60)
endif

# `quasifluid friction`: its --json contract is read from docs/cli.md; SIGINT sent to a child.
if is_variable('quasifluid_exe') and mca_python.found()
  test('cli_friction', mca_python,
    args: [files('test_cli_friction.py'), quasifluid_exe,
      meson.project_source_root() / 'docs' / 'cli.md'],
    suite: ['unit', 'mca'], protocol: 'tap', env: test_env, timeout: 120)
endif
