# Chain benchmarks: `meson test --benchmark -C build` (or `ninja -C build benchmark`); they
# never run in a plain `meson test`. Results and commands: docs/performance.md.
if get_option('benchmarks')
  bench_chain = executable('bench_chain', 'bench_chain.c',
    dependencies: [quasifluid_dep, m_dep])
  benchmark('chain', bench_chain, args: ['--csv', meson.current_build_dir() / 'bench_chain.csv'],
    suite: ['bench', 'chain'], timeout: 1800, verbose: true)

  # Against scipy's solve_ivp and the numpy Verlet of the peer workload (exits 77, skipped,
  # without numpy/scipy). The peer script is used when ../shared/bench is present.
  bench_python = find_program('/usr/bin/python3', 'python3', required: false)
  if bench_python.found()
    peer = meson.project_source_root() / '..' / 'shared' / 'bench' / 'scipy' / 'chain_scipy.py'
    scipy_args = [files('compare_scipy.py'), '--lib', libquasifluid_shared,
      '--csv', meson.current_build_dir() / 'compare_scipy.csv']
    if fs.exists(peer)
      scipy_args += ['--peer', peer]
    endif
    benchmark('chain_scipy', bench_python, args: scipy_args,
      suite: ['bench', 'chain'], timeout: 1800, verbose: true)
  endif
endif

# Same bits from every kernel build: the verlet kernel compiled alone for baseline x86-64
# (= -Dmultiversion=false), x86-64-v3 and x86-64-v4 (no clones), and for v4 with 8-sheet
# tiles, linked with the other library objects, must give the state hash of the dispatched
# library (36 runs: both drives and base interfaces, sizes around the tile edges). Cheap (one file
# compiled three times, a 0.1 s run each), so it is a test in suite 'bench-check'.
if host_machine.cpu_family() == 'x86_64' and lib_c_args.contains('-DQF_HAVE_TARGET_CLONES')
  other_sources = []
  foreach f : lib_sources
    if fs.name(f) != 'chain_verlet.c'
      other_sources += f
    endif
  endforeach
  other_objects = libquasifluid_static.extract_objects(other_sources)
  # the variants keep every library define except the clone switch
  variant_args = []
  foreach a : lib_c_args
    if a != '-DQF_HAVE_TARGET_CLONES'
      variant_args += a
    endif
  endforeach
  bits_args = ['dispatched', executable('bench_chain_bits_dispatched', 'bench_chain.c',
    dependencies: [quasifluid_internal_dep])]
  # 'x86-64-v4-tile8': the v4 kernel with 8-sheet tiles: the result must not depend on it
  foreach level : ['x86-64', 'x86-64-v3', 'x86-64-v4', 'x86-64-v4-tile8']
    arch = level.split('-tile')[0]
    tile = level.endswith('-tile8') ? ['-DQF_VERLET_TILE=8'] : []
    kernel = static_library('chain_verlet_' + level.underscorify(),
      '../../../lib/chain/chain_verlet.c', version_h,
      c_args: variant_args + ['-march=' + arch] + tile,
      include_directories: [public_include, private_include],
      dependencies: [gsl_dep, m_dep])
    exe = executable('bench_chain_bits_' + level.underscorify(), 'bench_chain.c',
      objects: other_objects, link_with: kernel,
      include_directories: [public_include, private_include],
      dependencies: [gsl_dep, zlib_dep, m_dep])
    bits_args += [level, exe]
  endforeach
  check_python = find_program('/usr/bin/python3', 'python3', required: false)
  if check_python.found()
    test('kernel_bits', check_python, args: [files('check_bits.py')] + bits_args,
      suite: ['bench-check'], protocol: 'tap', timeout: 60)
  endif
endif
