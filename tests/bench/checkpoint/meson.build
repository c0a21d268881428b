# Checkpoint save and load cost: `meson test --benchmark -C build checkpoint`. Results and the
# command: docs/performance.md ("Checkpoints").
if get_option('benchmarks')
  benchmark('checkpoint', executable('bench_checkpoint', 'bench_checkpoint.c',
      dependencies: [quasifluid_dep, m_dep]),
    args: [meson.current_build_dir()], suite: ['bench', 'checkpoint'], timeout: 600,
    verbose: true)
endif
