# Benchmarks (meson benchmark): one subdirectory per model.
foreach model : ['chain', 'wear', 'surface', 'mca', 'checkpoint']
  if fs.exists(model / 'meson.build')
    subdir(model)
  endif
endforeach
