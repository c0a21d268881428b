lib_sources += files(
  'chain_params.c',
  'chain_resolve.c',
  'chain_units.c',
  'chain_forces.c',
  'chain_verlet.c',
  'chain_dop853.c',
  'chain_ode.c',
  'chain_window.c',
  'chain_observe.c',
  'chain_checkpoint.c',
  'chain_set_state.c',
  'chain.c',
)
