foreach t : ['test_surface_params', 'test_surface_handle', 'test_surface_io',
    'test_surface_analyse', 'test_surface_fit', 'test_surface_checkpoint']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'surface'], protocol: 'tap', env: test_env)
endforeach
