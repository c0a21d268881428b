# meson test -C build --benchmark --suite wear -v
if get_option('benchmarks')
  benchmark('bench_wear', executable('bench_wear', 'bench_wear.c', dependencies: test_deps),
    suite: ['wear'], timeout: 120)
endif
