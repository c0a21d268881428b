# Chain benchmarks: `meson test --benchmark -C build` (or `ninja -C build benchmark`); they
# never run in a plain `meson test`. Results and commands: docs/performance.md.
if get_option('benchmarks')
  bench_chain = executable('bench_chain', 'bench_chain.c',
    dependencies: [quasifluid_dep, m_dep])
  benchmark('chain', bench_chain, args: ['--csv', meson.current_build_dir() / 'bench_chain.csv'],
    suite: ['bench', 'chain'], timeout: 1800, verbose: true)
endif
