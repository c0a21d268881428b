foreach t : ['test_status', 'test_vector_sin', 'test_message', 'test_params', 'test_handle',
    'test_stepping_contract', 'test_series', 'test_checkpoint_kill']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'core'], protocol: 'tap', env: test_env)
endforeach
