# The quasifluid command-line program. A subcommand X lives in cmd_X.c; its row in
# commands.c is compiled in when the file exists (QF_CLI_HAVE_X).
cli_sources = files('main.c', 'commands.c', 'cli_params.c', 'cli_json.c', 'cli_csv.c',
  'cli_svg.c', 'cli_observation.c', 'cmd_chain.c')
cli_c_args = []
foreach sub : ['wear', 'engine', 'surface', 'mca', 'snapshot', 'friction']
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

# The MCA domain's snapshot files and pictures (`quasifluid snapshot`, and any command that
# writes snapshots as it runs). PNG needs cairo; without it the pictures are SVG only.
cli_deps = [quasifluid_dep, m_dep]
if fs.exists('cmd_snapshot.c')
  cli_sources += files('mca_snapshot_file.c', 'mca_snapshot_state.c', 'mca_snapshot_xyz.c',
    'mca_snapshot_vtk.c', 'mca_snapshot_path.c', 'mca_picture_layout.c', 'mca_picture_svg.c',
    'mca_picture_png.c', 'mca_picture_profile.c')
  cairo_dep = dependency('cairo', required: get_option('cairo'))
  if cairo_dep.found()
    cli_deps += cairo_dep
    cli_c_args += '-DQF_CLI_HAVE_CAIRO'
    # cairo draws text through fontconfig; the program releases fontconfig's state after a
    # picture when it can reach it
    fontconfig_dep = dependency('fontconfig', required: false)
    if fontconfig_dep.found()
      cli_deps += fontconfig_dep
      cli_c_args += '-DQF_CLI_HAVE_FONTCONFIG'
    endif
  else
    message('cairo not found: quasifluid snapshot writes SVG pictures only, no PNG')
  endif
endif

quasifluid_exe = executable('quasifluid', cli_sources,
  c_args: cli_c_args,
  dependencies: cli_deps,
  install: true)
