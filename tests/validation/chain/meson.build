# Physics validation of the sheet chain (docs/physics-chain.md); results and
# commands in docs/validation-chain.md. Each test takes 1-8 s alone on this machine and stays
# under ~20 s when loaded; the timeouts leave a 3x margin on that.
chain_validation_tests = {
  'test_chain_single': 60,    # C1-C4: one interface
  'test_chain_layer': 120,    # C5-C7: the N = 60 chain (45 s under address,undefined)
  'test_chain_numerics': 60,  # C8 scaling, convergence orders
  'test_chain_material': 60,  # the material default: a layer as eq. (1) says
  'test_chain_stability': 60, # alpha -> 0, stiff alpha, V0 range, N = 1 and 1e5, blow-ups
}
foreach name, timeout : chain_validation_tests
  exe = executable(name, name + '.c', include_directories: test_include,
    dependencies: test_deps)
  test(name, exe, suite: ['validation', 'chain'], protocol: 'tap', env: test_env,
    timeout: timeout)
endforeach

