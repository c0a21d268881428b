# SPDX-License-Identifier: GPL-3.0-or-later
"""The process-wide, checked view of libquasifluid (loaded once, on first import)."""
from . import _loader

#: The :class:`quasifluid._api.Api` table object of the loaded library.
api = _loader.load()
