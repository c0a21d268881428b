lib_sources += files(
  'wear_params.c',
  'wear_estimate.c',
  'wear.c',
  'wear_mc.c',
  'wear_engine.c',
  'wear_table.c',
  'wear_checkpoint.c',
  'wear_set_state.c',
)
