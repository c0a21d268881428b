# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs pytest for `meson test`: exit 77 (skip) when pytest is missing, and treats
"no tests collected" (pytest exit 5) as a failure, so a broken selection cannot pass."""
import sys

try:
    import pytest
except ImportError:
    print("pytest is not installed for %s: skipping" % sys.executable)
    sys.exit(77)

code = pytest.main(["-p", "no:cacheprovider", "-q", "-rs"] + sys.argv[1:])
if code == 5:
    print("pytest collected no tests: failing")
    sys.exit(1)
sys.exit(int(code))
