# Physics validation of the sheet chain (physics.md §2 and §8.1, issue 2); results and
# commands in docs/validation-chain.md. Each test takes 1-8 s alone on this machine and stays
# under ~20 s when loaded; the timeouts leave a 3x margin on that.
chain_validation_tests = {
  'test_chain_single': 60,    # C1-C4: one interface
  'test_chain_layer': 60,     # C5-C7: the N = 60 chain
  'test_chain_numerics': 60,  # C8 scaling, convergence orders
  'test_chain_stability': 60, # alpha -> 0, stiff alpha, V0 range, N = 1 and 1e5, blow-ups
}
chain_validation_exes = {}
foreach name, timeout : chain_validation_tests
  exe = executable(name, name + '.c', include_directories: test_include,
    dependencies: test_deps)
  chain_validation_exes += {name: exe}
  test(name, exe, suite: ['validation', 'chain'], protocol: 'tap', env: test_env,
    timeout: timeout)
endforeach

# Known bug, kept visible: the rollback after a blow-up does not restore the window
# averages when the failing call overwrote ring snapshots (chain.c / chain_window.c). Marked
# should_fail: it shows as an unexpected pass, to be unmarked, once fixed.
test('test_chain_known_bug_rollback_window', chain_validation_exes['test_chain_stability'],
  args: ['--known-bugs'], suite: ['validation', 'chain'], env: test_env, timeout: 30,
  should_fail: true)
