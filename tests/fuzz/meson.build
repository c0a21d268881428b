# Fuzz entries: each is run by `meson test` as a seeded replay driver; with a compiler that
# supports -fsanitize=fuzzer a libFuzzer target is built too (run it by hand).
# Each entry lists the library sources it exercises: the libFuzzer build compiles them with
# coverage instrumentation (the static library itself is not instrumented).
fuzz_entries = {
  'fuzz_surface_text': ['../../lib/surface/surface_io.c', '../../lib/core/number.c'],
  'fuzz_pressure_table': ['../../lib/wear/wear_table.c', '../../lib/core/number.c'],
  'fuzz_chain_checkpoint': ['../../lib/core/checkpoint.c', '../../lib/core/checkpoint_file.c',
    '../../lib/core/params.c', '../../lib/chain/chain_checkpoint.c'],
}
foreach f, sources : fuzz_entries
  test(f, executable(f, f + '.c', dependencies: test_deps + [zlib_dep],
    include_directories: test_include),
    suite: ['fuzz'], protocol: 'tap', env: test_env)
  if cc.get_id() == 'clang' and cc.has_argument('-fsanitize=fuzzer')
    executable(f + '_libfuzzer', f + '.c', sources, dependencies: test_deps + [zlib_dep],
      c_args: ['-DQF_LIBFUZZER', '-fsanitize=fuzzer,address,undefined'],
      link_args: ['-fsanitize=fuzzer,address,undefined'])
  endif
endforeach
