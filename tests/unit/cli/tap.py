# SPDX-License-Identifier: GPL-3.0-or-later
"""The TAP runner the command-line tests share: @case registers a check, main() runs them all
and prints one `ok`/`not ok` line each (with the exception of a failing one as comments)."""
import sys

_cases = []


def case(fn):
    _cases.append(fn)
    return fn


def main():
    print(f"1..{len(_cases)}")
    failed = 0
    for i, fn in enumerate(_cases, 1):
        try:
            fn()
            print(f"ok {i} - {fn.__name__}")
        except Exception as e:
            failed += 1
            print(f"not ok {i} - {fn.__name__}")
            for line in repr(e).splitlines():
                print(f"# {line}")
    return 1 if failed else 0


def run_cases():
    sys.exit(main())
