# The engine-wear example: built in-tree against the library; out of tree it builds with
#   cc engine_wear.c $(pkg-config --cflags --libs libquasifluid) -lm -o engine-wear
# (see Makefile). The test runs it on the shipped duty cycle.
engine_wear_exe = executable('engine-wear', 'engine_wear.c',
  dependencies: [quasifluid_dep, m_dep])
if get_option('tests')
  test('example_engine_wear', engine_wear_exe,
    args: [files('duty_cycle.csv'), 'example_profile.csv', 'example_profile.svg'],
    suite: ['examples', 'wear'], timeout: 30)
endif
