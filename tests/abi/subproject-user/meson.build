# A host project that builds libquasifluid as a meson subproject: subproject_test.sh copies
# this file and outside.c into a temporary directory whose subprojects/libquasifluid is the
# source tree, and configures with --force-fallback-for=libquasifluid.
project('subproject-user', 'c',
  default_options: ['c_std=c11', 'warning_level=3', 'werror=true'])

# Found through meson.override_dependency('libquasifluid', ...) in the library's lib/meson.build.
qf_dep = dependency('libquasifluid', fallback: 'libquasifluid',
  default_options: ['tests=false', 'tools=false', 'examples=false', 'benchmarks=false'])

executable('outside', 'outside.c', dependencies: qf_dep)
