# The command-line program, run as a user would: test_cli.py (python3 standard library only)
# runs the built quasifluid and checks the --json contract listed in docs/cli.md, exit
# statuses, the CSV and SVG files, and that --help shows the library's whole table.
python3_prog = find_program('/usr/bin/python3', 'python3', required: false)
if is_variable('quasifluid_exe') and python3_prog.found()
  list_params = executable('list_params', 'list_params.c', dependencies: [quasifluid_dep])
  test('cli', python3_prog,
    args: [files('test_cli.py'), quasifluid_exe, list_params,
      meson.project_source_root() / 'docs' / 'cli.md',
      meson.project_source_root() / 'docs' / 'chain.md'],
    suite: ['unit', 'cli'], protocol: 'tap', env: test_env, timeout: 60)
endif
if is_variable('quasifluid_exe') and python3_prog.found() and fs.exists(
    meson.project_source_root() / 'tools' / 'quasifluid' / 'cmd_surface.c')
  test('cli_surface', python3_prog,
    args: [files('test_cli_surface.py'), quasifluid_exe,
      meson.project_source_root() / 'docs' / 'cli.md',
      meson.project_source_root() / 'docs' / 'surface.md'],
    suite: ['unit', 'cli', 'surface'], protocol: 'tap', env: test_env, timeout: 60)
endif

if is_variable('quasifluid_exe') and python3_prog.found()
  make_checkpoint = executable('make_checkpoint', 'make_checkpoint.c',
    dependencies: [quasifluid_dep])
  test('cli_checkpoint', python3_prog,
    args: [files('test_cli_checkpoint.py'), quasifluid_exe, make_checkpoint],
    suite: ['unit', 'cli'], protocol: 'tap', env: test_env, timeout: 60)
endif

# The writers the subcommands share, compiled from the program's sources.
cli_writer_dir = meson.project_source_root() / 'tools' / 'quasifluid'
test('test_cli_writers', executable('test_cli_writers', 'test_cli_writers.c',
    cli_writer_dir / 'cli_json.c', cli_writer_dir / 'cli_svg.c',
    include_directories: [test_include, include_directories('../../../tools/quasifluid')],
    dependencies: test_deps),
  suite: ['unit', 'cli'], protocol: 'tap', env: test_env)

# The wear and engine subcommands: contract keys read from docs/wear.md.
if is_variable('quasifluid_exe') and python3_prog.found() and fs.exists(
    meson.project_source_root() / 'tools' / 'quasifluid' / 'cmd_wear.c')
  list_wear_params = executable('list_wear_params', 'list_wear_params.c',
    dependencies: [quasifluid_dep])
  test('cli_wear', python3_prog,
    args: [files('test_cli_wear.py'), quasifluid_exe, list_wear_params,
      meson.project_source_root() / 'docs' / 'wear.md',
      meson.project_source_root() / 'examples' / 'engine-wear' / 'duty_cycle.csv'],
    suite: ['unit', 'cli', 'wear'], protocol: 'tap', env: test_env, timeout: 60)
endif

# The flags every subcommand shares, refused and misspelt names, and the plots' legibility
# (with the engine-wear example's own plot when the examples are built).
if is_variable('quasifluid_exe') and python3_prog.found()
  options_args = [files('test_cli_options.py'), quasifluid_exe]
  if is_variable('engine_wear_exe')
    options_args += [engine_wear_exe,
      meson.project_source_root() / 'examples' / 'engine-wear' / 'duty_cycle.csv']
  endif
  test('cli_options', python3_prog, args: options_args,
    suite: ['unit', 'cli'], protocol: 'tap', env: test_env, timeout: 120)
endif

# Every parameter of every command with NaN, +-Inf, 0, -1, +-1e300, +-1e-300 and its bounds:
# success with finite --json numbers, or a failure whose message names the parameter. In
# shards, so that each test stays within a few seconds.
if is_variable('quasifluid_exe') and python3_prog.found()
  sweep_shards = 8
  # No malloc perturbation: it would fill the gigabytes that a bound such as layers=1e9 asks
  # for before the model refuses them, and time the run out.
  sweep_env = environment({'MALLOC_PERTURB_': '0'})
  foreach shard : range(1, sweep_shards + 1)
    test('cli_sweep_@0@'.format(shard), python3_prog,
      args: [files('test_cli_sweep.py'), quasifluid_exe, meson.project_source_root() / 'docs',
        '@0@/@1@'.format(shard, sweep_shards), get_option('b_sanitize')],
      suite: ['unit', 'cli', 'sweep'], protocol: 'tap', env: sweep_env, timeout: 300)
  endforeach
endif

# Step counts the library cannot take: refused with the numbers, never a run reported.
if is_variable('quasifluid_exe') and python3_prog.found()
  test('cli_step_budget', python3_prog,
    args: [files('test_cli_step_budget.py'), quasifluid_exe],
    suite: ['unit', 'cli', 'chain'], protocol: 'tap', env: test_env, timeout: 60)
endif

# The MCA snapshot calls, compiled from the program's sources (no cairo needed).
if fs.exists(cli_writer_dir / 'cmd_snapshot.c')
  test('test_mca_snapshot', executable('test_mca_snapshot', 'test_mca_snapshot.c',
      cli_writer_dir / 'mca_snapshot_file.c', cli_writer_dir / 'mca_snapshot_state.c',
      cli_writer_dir / 'mca_snapshot_xyz.c', cli_writer_dir / 'mca_snapshot_vtk.c',
      cli_writer_dir / 'mca_snapshot_path.c',
      include_directories: [test_include, include_directories('../../../tools/quasifluid')],
      dependencies: test_deps),
    suite: ['unit', 'cli'], protocol: 'tap', env: test_env)
endif
