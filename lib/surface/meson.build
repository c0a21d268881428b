lib_sources += files(
  'surface_params.c',
  'surface_fft.c',
  'surface_model.c',
  'surface_analyse.c',
  'surface.c',
  'surface_evolve.c',
  'surface_io.c',
  'surface_checkpoint.c',
)
