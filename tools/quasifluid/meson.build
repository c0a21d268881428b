# The quasifluid command-line program. A subcommand X lives in cmd_X.c; its row in
# commands.c is compiled in when the file exists (QF_CLI_HAVE_X).
cli_sources = files('main.c', 'commands.c', 'cli_params.c', 'cli_json.c', 'cli_csv.c',
  'cli_svg.c', 'cli_observation.c', 'cmd_chain.c')
cli_c_args = []
foreach sub : ['wear', 'engine', 'surface', 'mca', 'friction']
  if fs.exists('cmd_' + sub + '.c')
    cli_sources += files('cmd_' + sub + '.c')
    cli_c_args += '-DQF_CLI_HAVE_' + sub.to_upper()
  endif
endforeach
if fs.exists('cmd_surface.c')
  cli_sources += files('surface_band.c')
endif
if fs.exists('cmd_mca.c')
  cli_sources += files('mca_loading.c')
endif

quasifluid_exe = executable('quasifluid', cli_sources,
  c_args: cli_c_args,
  dependencies: [quasifluid_dep, m_dep],
  install: true)
