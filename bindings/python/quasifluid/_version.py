# SPDX-License-Identifier: GPL-3.0-or-later
"""Version of the Python package and the library ABI it was written against."""
#: The package version; tests check it equals the library's qf_version_string().
__version__ = "0.1.0"
#: The ABI (soversion) whose structs and signatures this package mirrors.
EXPECTED_ABI = 1
#: The soname of that ABI, the loader's last resort.
SONAME = "libquasifluid.so.%d" % EXPECTED_ABI
