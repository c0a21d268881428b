foreach t : ['test_mca_params', 'test_mca_elastic', 'test_mca_api']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'mca'], protocol: 'tap', env: test_env)
endforeach
