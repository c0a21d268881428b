# SPDX-License-Identifier: GPL-3.0-or-later
"""quasifluid: Python bindings (ctypes, no compiled extension) of libquasifluid.

    import quasifluid
    with quasifluid.Chain(layers=60, damping=0.1, integrator="rk4") as chain:
        chain.advance(100.0)
        print(chain.observe().layer_depth)

The library is found as described in :mod:`quasifluid._loader` (``QUASIFLUID_LIBRARY``
first). Errors raise subclasses of :class:`quasifluid.Error` (see :mod:`quasifluid.errors`).
"""
from ._version import EXPECTED_ABI, __version__
from ._lib import api as _library
from ._api import text as _text
from . import errors
from .errors import ClosedError, Error, Status
from ._params import Config, Parameter
from ._structs import (ChainLayer, ChainStats, EnginePoint, EngineResult, MCAEnergy,
                       MCALoadState, MCAReadouts, MCAStats, Observation, SurfaceFit,
                       SurfaceStats, WearAccumulators, WearEstimate, WearMCResult)
from ._callbacks import Drive
from .chain import Chain, SlidingInterfaces
from .wear import MeanSquareDisplacement, WearEstimator, WearProfile
from .surface import PSD, Surface, SurfaceData
from .mca import MCADomain, MeanStress, PairStates, StableDt

#: model name (the C prefix) -> its handle class
MODELS = {cls.MODEL: cls for cls in (Chain, WearEstimator, Surface, MCADomain)}

#: Path (or name) the library was loaded from.
LIBRARY_PATH = _library.path
#: Run-time version of the loaded library, "MAJOR.MINOR.PATCH".
LIBRARY_VERSION = _text(_library.qf_version_string())
#: ABI version of the loaded library.
LIBRARY_ABI = _library.qf_abi_version()

__all__ = [
    "Chain", "ChainLayer", "ChainStats", "ClosedError", "Config", "Drive", "Error", "Observation",
    "Parameter", "SlidingInterfaces", "Status", "errors", "LIBRARY_PATH", "LIBRARY_VERSION",
    "WearEstimator", "WearAccumulators", "WearEstimate", "WearMCResult", "EnginePoint",
    "EngineResult", "MeanSquareDisplacement", "WearProfile", "Surface", "SurfaceStats",
    "SurfaceFit", "SurfaceData", "PSD", "MCADomain", "MCAEnergy", "MCALoadState", "MCAReadouts",
    "MCAStats", "MeanStress",
    "PairStates", "StableDt",
    "LIBRARY_ABI", "EXPECTED_ABI", "MODELS", "__version__",
]
