lib_sources += files(
  'mca_params.c',
  'mca_resolve.c',
  'mca_lattice.c',
  'mca_neighbours.c',
  'mca_kernels.c',
  'mca_sweep.c',
  'mca_stress.c',
  'mca_top.c',
  'mca_testing.c',
  'mca.c',
  'mca_observe.c',
)
