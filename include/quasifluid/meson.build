version_conf = configuration_data()
version_conf.set('QF_VERSION_MAJOR', version_parts[0])
version_conf.set('QF_VERSION_MINOR', version_parts[1])
version_conf.set('QF_VERSION_PATCH', version_parts[2])
version_conf.set('QF_VERSION_STRING', meson.project_version())
version_conf.set('QF_ABI_VERSION', abi_version)
version_h = configure_file(input: 'qf_version.h.in',
  output: 'qf_version.h', configuration: version_conf)

public_headers = files(
  'quasifluid.h',
  'qf_common.h',
  'qf_chain.h',
  'qf_mca.h',
  'qf_surface.h',
  'qf_wear.h',
)
