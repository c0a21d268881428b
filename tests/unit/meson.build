foreach model : ['core', 'chain', 'wear', 'surface', 'mca', 'scene', 'io', 'cli']
  if fs.exists(model / 'meson.build')
    subdir(model)
  endif
endforeach
