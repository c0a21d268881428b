foreach t : ['test_wear_mc', 'test_wear_engine_check']
  test(t, executable(t, t + '.c', include_directories: test_include,
      dependencies: test_deps + [gsl_dep]),
    suite: ['validation', 'wear'], protocol: 'tap', env: test_env, timeout: 60)
endforeach
