# C examples build against the library in-tree here; each also builds out of tree with
# `cc $(pkg-config --cflags --libs libquasifluid)` (tested in tests/abi).
foreach part : ['c', 'engine-wear']
  if fs.exists(part / 'meson.build')
    subdir(part)
  endif
endforeach
