#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads meson's testlog.json of each build directory given and prints one line per
directory and a final plain line "N passed, N failed" for CI to read.

Usage: summary.py [--require-run TEST_NAME ...] BUILD_DIR...
Exit 1 if any test failed, a log is missing, or a --require-run test was skipped or absent.
"""
import json
import os
import sys

PASSED = {"OK", "EXPECTEDFAIL"}
SKIPPED = {"SKIP"}


def main(argv):
    required, dirs = [], []
    args = iter(argv)
    for a in args:
        if a == "--require-run":
            required.append(next(args))
        else:
            dirs.append(a)
    passed = failed = skipped = 0
    ran = {}
    for d in dirs:
        path = os.path.join(d, "meson-logs", "testlog.json")
        if not os.path.exists(path):
            print(f"{d}: no test log (the build or the test run did not happen)")
            failed += 1
            continue
        p = f = s = 0
        with open(path, encoding="utf-8") as log:
            for line in log:
                if not line.strip():
                    continue
                t = json.loads(line)
                name = t["name"].split(" / ")[-1]
                result = t["result"]
                if result in PASSED:
                    p += 1
                elif result in SKIPPED:
                    s += 1
                else:
                    f += 1
                    print(f"{d}: {result}: {t['name']}")
                ran.setdefault(name, set()).add(result)
        print(f"{d}: {p} passed, {f} failed, {s} skipped")
        passed, failed, skipped = passed + p, failed + f, skipped + s
    for name in required:
        if not ran.get(name, set()) & PASSED:
            print(f"required test {name} did not run and pass (results: "
                  f"{sorted(ran.get(name, [])) or 'absent'})")
            failed += 1
    print(f"skipped: {skipped}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
