# C examples, built in-tree; each also builds out of tree with
# `cc -std=c11 X.c $(pkg-config --cflags --libs libquasifluid)` (see the comment at its top).
chain_layer_exe = executable('chain_layer', 'chain_layer.c', dependencies: [quasifluid_dep])
test('example-chain_layer', chain_layer_exe, suite: ['examples'], timeout: 30)
surface_on_chain_exe = executable('surface_on_chain', 'surface_on_chain.c',
  dependencies: [quasifluid_dep])
test('example-surface_on_chain', surface_on_chain_exe, suite: ['examples'], timeout: 30)
