if fs.exists('quasifluid/meson.build')
  subdir('quasifluid')
endif
