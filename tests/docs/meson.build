# The user docs: their wording (check_wording.py: no reference to a physics.md outside the
# repository, issue numbers, the project's process or machine paths, in docs/, README, the
# headers, the Python package, the examples and the CLI help), and their example outputs
# (doc_examples.py: each quoted output of examples.list is rerun and compared, within the
# printed precision; `doc_examples.py --source . --build build --write` refreshes them).
docs_python = find_program('/usr/bin/python3', 'python3', required: false)
docs_root = meson.project_source_root()
if docs_python.found()
  docs_cli = is_variable('quasifluid_exe') ? [quasifluid_exe] : []
  test('docs-wording', docs_python, args: [files('check_wording.py'), docs_root] + docs_cli,
    suite: ['unit', 'docs'], protocol: 'tap', timeout: 30)

  # The examples run the optimised programs (seconds each); under the sanitizers they would
  # take minutes and test nothing the other suites do not, so they are left to that build.
  if get_option('b_sanitize') == 'none' and is_variable('quasifluid_exe') and is_variable(
      'engine_wear_exe') and is_variable('chain_layer_exe') and get_option('python')
    doc_examples = files('doc_examples.py')
    test('doc-examples-index', docs_python,
      args: [doc_examples, '--source', docs_root, '--build', meson.project_build_root(),
        '--expect-ids', files('examples.list')],
      suite: ['unit', 'docs'], protocol: 'tap', timeout: 30)
    foreach id : fs.read('examples.list').strip().split('\n')
      if id != '' and not id.startswith('#')
        test('doc-example-' + id, docs_python,
          args: [doc_examples, '--source', docs_root, '--build', meson.project_build_root(),
            id],
          suite: ['unit', 'docs'], protocol: 'tap', timeout: 60)
      endif
    endforeach
  endif
endif
