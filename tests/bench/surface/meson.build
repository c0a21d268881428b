if get_option('benchmarks')
  bench_surface = executable('bench_surface', 'bench_surface.c',
    dependencies: [quasifluid_dep, m_dep])
  benchmark('bench_surface', bench_surface, suite: ['bench', 'surface'], timeout: 600)
endif
