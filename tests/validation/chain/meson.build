# Physics validation of the sheet chain (physics.md §2 and §8.1, issue 2).
# Each test stays under ~20 s on a loaded 2-core machine; the timeouts leave a 3x margin.
chain_validation_tests = {
  'test_chain_single': 60,
  'test_chain_layer': 60,
  'test_chain_numerics': 60,
}
foreach name, timeout : chain_validation_tests
  test(name, executable(name, name + '.c', include_directories: test_include,
      dependencies: test_deps),
    suite: ['validation', 'chain'], protocol: 'tap', env: test_env, timeout: timeout)
endforeach
