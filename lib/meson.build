# Each model's directory adds its sources to lib_sources (lib/<model>/meson.build).
lib_sources = []
foreach part : ['core', 'chain', 'wear', 'surface', 'mca', 'scene', 'io']
  if fs.exists(part / 'meson.build')
    subdir(part)
  endif
endforeach

lib_c_args = ['-DQF_BUILDING_LIBRARY']
if get_option('vector_sin')
  lib_c_args += '-DQF_USE_VECTOR_SIN'
endif
# The clones are chosen by IFUNC resolvers that the dynamic loader runs while it relocates the
# library, before any sanitizer runtime is initialised; instrumented, they crash the program at
# load (a -Db_sanitize=thread build segfaults in _dl_relocate_object). Sanitized builds
# therefore compile one baseline copy of each kernel (docs/performance.md).
multiversion = get_option('multiversion') and get_option('b_sanitize') == 'none'
if get_option('multiversion') and not multiversion
  message('multiversion off: IFUNC resolvers cannot run under -Db_sanitize=' +
    get_option('b_sanitize'))
endif
if multiversion and host_machine.cpu_family() == 'x86_64' and cc.compiles('''
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
    int f(int x) { return x + 1; }
    int main(void) { return f(0) - 1; }''', name: 'target_clones with x86-64 levels')
  lib_c_args += '-DQF_HAVE_TARGET_CLONES'
endif

# The public headers live in include/quasifluid; the generated qf_version.h in the build dir.
public_include = include_directories('../include', '../include/quasifluid')
private_include = include_directories('.')

map_file = meson.current_source_dir() / 'libquasifluid.map'

libquasifluid_shared = shared_library('quasifluid', lib_sources, version_h,
  c_args: lib_c_args,
  include_directories: [public_include, private_include],
  dependencies: [gsl_dep, zlib_dep, m_dep],
  gnu_symbol_visibility: 'hidden',
  link_args: ['-Wl,--version-script=' + map_file, '-Wl,--no-undefined'],
  link_depends: map_file,
  version: '@0@.@1@.@2@'.format(abi_version, version_parts[1], version_parts[2]),
  soversion: abi_version,
  install: true)

libquasifluid_static = static_library('quasifluid', lib_sources, version_h,
  c_args: lib_c_args,
  include_directories: [public_include, private_include],
  dependencies: [gsl_dep, zlib_dep, m_dep],
  gnu_symbol_visibility: 'hidden',
  install: true)

install_headers(public_headers, version_h, subdir: 'quasifluid')

quasifluid_dep = declare_dependency(link_with: libquasifluid_shared,
  include_directories: public_include,
  sources: version_h,
  dependencies: [m_dep])
meson.override_dependency('libquasifluid', quasifluid_dep)

# For tests that reach private functions: the static archive and lib/ headers.
quasifluid_internal_dep = declare_dependency(link_with: libquasifluid_static,
  include_directories: [public_include, private_include],
  sources: version_h,
  dependencies: [gsl_dep, zlib_dep, m_dep])

# The pkg-config file, written from lib/libquasifluid.pc.in rather than by meson's pkgconfig
# module: that one derives libdir and includedir from ${prefix}, which `pkg-config
# --define-prefix` recomputes wrongly under a multiarch libdir (lib/x86_64-linux-gnu). Paths
# relative to the file (${pcfiledir}) hold wherever the tree is installed or moved.
pc_dir = get_option('libdir') / 'pkgconfig'
# From the .pc file's directory up to the prefix: one '..' per component of libdir/pkgconfig.
pc_to_prefix = []
foreach part : pc_dir.split('/')
  if part != ''
    pc_to_prefix += '..'
  endif
endforeach
pc_to_prefix = '/'.join(pc_to_prefix)
if pc_dir.startswith('/') or get_option('includedir').startswith('/')
  error('libdir and includedir must be relative to the prefix for the pkg-config file')
endif
configure_file(input: 'libquasifluid.pc.in', output: 'libquasifluid.pc',
  configuration: {
    'prefix': get_option('prefix'),
    'pc_to_libdir': '..',
    'pc_to_includedir': pc_to_prefix / get_option('includedir'),
    'version': meson.project_version(),
  },
  install_dir: pc_dir)
