lib_sources += files('status.c', 'version.c', 'message.c', 'hash.c', 'params.c', 'handle.c', 'sized.c',
  'number.c', 'series.c', 'checkpoint.c', 'checkpoint_file.c')
