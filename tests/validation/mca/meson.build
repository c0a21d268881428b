foreach t : ['test_mca_dynamics', 'test_mca_stability', 'test_mca_waves',
    'test_mca_plasticity', 'test_mca_ledger']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['validation', 'mca'], protocol: 'tap', env: test_env, timeout: 60)
endforeach
