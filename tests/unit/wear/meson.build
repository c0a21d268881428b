foreach t : ['test_wear_params', 'test_wear_estimate', 'test_wear_update', 'test_wear_engine',
    'test_wear_table', 'test_wear_checkpoint', 'test_wear_set_state']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'wear'], protocol: 'tap', env: test_env, timeout: 60)
endforeach
