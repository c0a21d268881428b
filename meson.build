project('libquasifluid', 'c',
  version: '0.1.0',
  license: 'GPL-3.0-or-later',
  meson_version: '>= 1.0',
  default_options: ['c_std=c11', 'warning_level=3', 'optimization=3', 'debug=true', 'b_ndebug=if-release'])

# The ABI version is the soversion: bump it (and say so in docs/abi.md) when the ABI breaks.
abi_version = 1

cc = meson.get_compiler('c')
fs = import('fs')
version_parts = meson.project_version().split('.')

m_dep = cc.find_library('m', required: false)
gsl_dep = dependency('gsl')
# zlib's CRC-32 is the checkpoint checksum (docs/checkpoint.md).
zlib_dep = dependency('zlib')
thread_dep = dependency('threads')

add_project_arguments('-D_POSIX_C_SOURCE=200809L', language: 'c')
# optimization=3 (default) for the vectoriser; ISO C keeps -ffp-contract=off, so results do not depend on FMA.
add_project_arguments(cc.get_supported_arguments(['-fno-math-errno']), language: 'c')

subdir('include/quasifluid')


subdir('lib')
if get_option('python') and fs.exists('bindings/python/meson.build')
  subdir('bindings/python')
endif

if get_option('tools')
  subdir('tools')
endif
if get_option('examples')
  subdir('examples')
endif

# Under share/: the manual page, the documentation and the examples (sources, as a user builds
# them out of tree: see examples/engine-wear/Makefile).
doc_dir = get_option('datadir') / 'doc' / meson.project_name()
if get_option('tools')
  install_man('docs/man/quasifluid.1')
endif
install_data('README.md', 'LICENSE', install_dir: doc_dir)
install_subdir('docs', install_dir: doc_dir, exclude_directories: ['man'])
install_subdir('examples', install_dir: doc_dir,
  exclude_files: ['meson.build', 'c/meson.build', 'engine-wear/meson.build'])

if get_option('tests')
  subdir('tests')
endif
