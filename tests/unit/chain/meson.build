# Contract tests of the chain API and the core conventions it carries.
chain_contract_tests = [
  'test_chain_param_table',
  'test_chain_bad_input',
  'test_chain_cross_field',
  'test_chain_callbacks',
  'test_chain_sizes',
  'test_chain_reproducible',
  'test_chain_ledger',
  'test_chain_rollback',
  'test_chain_drive_step',
  'test_chain_units',
  'test_chain_free_steps',
  'test_chain_checkpoint',
]
foreach t : chain_contract_tests
  test(t, executable(t, t + '.c', include_directories: test_include, dependencies: test_deps),
    suite: ['unit', 'chain'], protocol: 'tap', env: test_env, timeout: 60)
endforeach
