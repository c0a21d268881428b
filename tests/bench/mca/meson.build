# meson test -C build --benchmark --suite mca -v
if get_option('benchmarks')
  benchmark('bench_mca', executable('bench_mca', 'bench_mca.c', dependencies: test_deps),
    suite: ['mca'], timeout: 600)
endif
