# SPDX-License-Identifier: GPL-3.0-or-later
"""The TAP runner of the command-line test scripts: `@case` registers a check, `main()` runs
them in order and prints one `ok`/`not ok` line each (the exception under a failure)."""
results = []


def case(fn):
    results.append(fn)
    return fn


def main():
    print(f"1..{len(results)}")
    failed = 0
    for i, fn in enumerate(results, 1):
        try:
            fn()
            print(f"ok {i} - {fn.__name__}")
        except Exception as e:
            failed += 1
            print(f"not ok {i} - {fn.__name__}")
            for line in repr(e).splitlines():
                print(f"# {line}")
    return 1 if failed else 0
