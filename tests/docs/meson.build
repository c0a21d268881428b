# The user docs: their wording (check_wording.py: no reference to a physics.md outside the
# repository, issue numbers, the project's process or machine paths, in docs/, README, the
# headers, the Python package, the examples and the CLI help), and their example outputs
# (doc_examples.py: each quoted output of examples.list is rerun and compared, within the
# printed precision, and the commands the docs show are run; `doc_examples.py --source .
# --build build --write` refreshes the quoted outputs).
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
    foreach entry : fs.read('examples.list').strip().split('\n')
      words = entry.strip().split(' ')
      if entry.strip() == '' or entry.startswith('#')
        continue
      elif words[0] == 'commands'
        test('doc-commands-' + fs.stem(words[1]), docs_python,
          args: [doc_examples, '--source', docs_root, '--build', meson.project_build_root(),
            '--commands', words[1]],
          suite: ['unit', 'docs'], protocol: 'tap', timeout: 60)
      else
        test('doc-example-' + words[0], docs_python,
          args: [doc_examples, '--source', docs_root, '--build', meson.project_build_root(),
            words[0]],
          suite: ['unit', 'docs'], protocol: 'tap', timeout: 60)
      endif
    endforeach
  endif
endif
