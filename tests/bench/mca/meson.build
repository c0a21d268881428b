# meson test -C build --benchmark --suite mca -v
if get_option('benchmarks')
  bench_mca = executable('bench_mca', 'bench_mca.c', dependencies: test_deps)
  benchmark('bench_mca', bench_mca, suite: ['mca'], timeout: 600)

  # ns per automaton of the plasticity (radial return, pair offsets).
  bench_mca_return = executable('bench_mca_return', 'bench_mca_return.c', dependencies: test_deps)
  benchmark('bench_mca_return', bench_mca_return, suite: ['mca'], timeout: 120, verbose: true)

  # Instructions and simulated memory traffic per automaton-step (cachegrind: repeatable on a
  # shared machine); exits 77 (skipped) without valgrind.
  memory_python = find_program('/usr/bin/python3', 'python3', required: false)
  if memory_python.found()
    benchmark('mca_memory', memory_python,
      args: [files('count_memory.py'), '--bench', bench_mca],
      suite: ['bench', 'mca'], timeout: 900, verbose: true)
  endif

  # Side by side with LAMMPS on the peer deck (docs/performance.md); exits 77 (skipped)
  # without LAMMPS or without ../shared/bench.
  lammps_python = find_program('/usr/bin/python3', 'python3', required: false)
  if lammps_python.found()
    deck = meson.project_source_root() / '..' / 'shared' / 'bench' / 'lammps' / 'in.mca_bonded'
    benchmark('mca_lammps', lammps_python,
      args: [files('compare_lammps.py'), '--bench', bench_mca, '--deck', deck],
      suite: ['bench', 'mca'], timeout: 1800, verbose: true)
    # Links that break and form: LAMMPS create=1 against radial_return and pair switching, at
    # the library's default load (the deck's 5 GPa breaks our block); about 1 min of CPU.
    benchmark('mca_lammps_plastic', lammps_python,
      args: [files('compare_lammps.py'), '--bench', bench_mca, '--deck', deck, '--plastic',
             '--pressure', '3.825e8', '--sizes', '50x24:4000,100x49:4000'],
      suite: ['bench', 'mca'], timeout: 1800, verbose: true)
  endif

  # The friction scene run to see whether a quasi-fluid layer forms (docs/validation-mca.md);
  # run by hand: build/tests/bench/mca/validate_friction preset=soft pair_switching=1 ...
  executable('validate_friction', 'validate_friction.c', dependencies: test_deps)
endif
