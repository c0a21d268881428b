foreach t : ['test_surface_generation', 'test_surface_evolution']
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['validation', 'surface'], protocol: 'tap', env: test_env, timeout: 60)
endforeach
