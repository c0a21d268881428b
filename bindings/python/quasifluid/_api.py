# SPDX-License-Identifier: GPL-3.0-or-later
"""The one table of every exported function: name -> (restype, argtypes).

Nothing in the package calls the library except through :class:`Api`, which raises
AttributeError for a name that is not in :data:`FUNCTIONS`, so an undeclared call cannot
slip through with ctypes' default ``int`` conventions. The tests compare the table with the
version script (lib/libquasifluid.map) and with the dynamic symbols of the loaded library.

Models follow one pattern (qf_<model>_config_*, qf_<model>_param_*, a handle with
create/destroy/last_error ...), so a model is declared by listing its families in
:data:`MODELS` and adding its own functions to the table; adding a handle is one entry here,
its struct mirrors in _structs.py and a small class built on _handle.Handle.
"""
import ctypes
from ctypes import POINTER, c_char_p, c_double, c_int, c_size_t, c_uint64, c_void_p

from . import _structs as s

status = s.c_status
_DOUBLE_P = POINTER(c_double)
_SIZE_P = POINTER(c_size_t)
_U64_P = POINTER(c_uint64)

_CORE = {
    "qf_status_string": (c_char_p, [status]),
    "qf_status_name": (c_char_p, [status]),
    "qf_version_string": (c_char_p, []),
    "qf_version_number": (c_int, []),
    "qf_abi_version": (c_int, []),
    "qf_observation_size": (c_size_t, []),
    "qf_drive_size": (c_size_t, []),
    "qf_param_info_size": (c_size_t, []),
}


def config_family(model):
    """The parameter-table functions every model has (config buffers are void *)."""
    p = "qf_%s_" % model
    return {
        p + "config_init_sized": (status, [c_void_p, c_size_t]),
        p + "config_size": (c_size_t, []),
        p + "param_count": (c_size_t, []),
        p + "param_info": (status, [c_size_t, POINTER(s.ParamInfo)]),
        p + "param_find": (status, [c_char_p, _SIZE_P]),
        p + "config_set": (status, [c_void_p, c_char_p, c_double]),
        p + "config_get": (status, [c_void_p, c_char_p, _DOUBLE_P]),
        p + "config_set_string": (status, [c_void_p, c_char_p, c_char_p]),
        p + "config_get_string": (status, [c_void_p, c_char_p, c_char_p, c_size_t]),
        p + "config_validate": (status, [c_void_p]),
        p + "config_last_error": (c_char_p, [c_void_p]),
    }


def handle_family(model, stepping=True, callbacks=True, observe=True, state_hash=True,
                  run=True):
    """The handle functions of the common pattern; a model leaves out what it lacks
    (``run=False``: stepping without a configured duration, as the MCA domain)."""
    p = "qf_%s_" % model
    rows = {
        p + "create": (status, [c_void_p, POINTER(c_void_p), c_char_p, c_size_t]),
        p + "destroy": (None, [c_void_p]),
        p + "last_error": (c_char_p, [c_void_p]),
        p + "get_config": (status, [c_void_p, c_void_p]),
    }
    if callbacks:
        rows[p + "set_drive"] = (status, [c_void_p, s.DRIVE_FN, c_void_p])
        rows[p + "set_observer"] = (status, [c_void_p, s.OBSERVE_FN, c_void_p, c_uint64])
    if stepping:
        rows[p + "step"] = (status, [c_void_p, c_uint64])
        rows[p + "advance"] = (status, [c_void_p, c_double])
        if run:
            rows[p + "run"] = (status, [c_void_p])
    if observe:
        rows[p + "observe"] = (status, [c_void_p, POINTER(s.ObservationStruct)])
    if state_hash:
        rows[p + "state_hash"] = (status, [c_void_p, _U64_P])
    return rows


def checkpoint_family(model):
    """save (size query and buffer), save_file, load, load_file and clone (docs/checkpoint.md)."""
    p = "qf_%s_" % model
    return {
        p + "save": (status, [c_void_p, c_void_p, c_size_t, _SIZE_P]),
        p + "save_file": (status, [c_void_p, c_char_p]),
        p + "load": (status, [c_void_p, c_size_t, POINTER(c_void_p), c_char_p, c_size_t]),
        p + "load_file": (status, [c_char_p, POINTER(c_void_p), c_char_p, c_size_t]),
        p + "clone": (status, [c_void_p, POINTER(c_void_p), c_char_p, c_size_t]),
    }


#: The models with a parameter table and a handle, in the order of the docs.
MODELS = ("chain", "wear", "surface", "mca")

_CHAIN = {
    "qf_chain_stable_dt": (status, [c_void_p, _DOUBLE_P]),
    "qf_chain_copy_array": (status, [c_void_p, c_int, _DOUBLE_P, c_size_t, _SIZE_P]),
    "qf_chain_set_array": (status, [c_void_p, c_int, _DOUBLE_P, c_size_t]),
    "qf_chain_sliding_interfaces": (status, [c_void_p, _U64_P, _U64_P]),
    "qf_chain_stats_get": (status, [c_void_p, POINTER(s.ChainStatsStruct)]),
    "qf_chain_stats_size": (c_size_t, []),
    "qf_chain_layer_get": (status, [c_void_p, POINTER(s.ChainLayerStruct)]),
    "qf_chain_layer_size": (c_size_t, []),
}

_WEAR = {
    "qf_wear_estimate_size": (c_size_t, []),
    "qf_wear_estimate_get": (status, [c_void_p, POINTER(s.WearEstimateStruct)]),
    "qf_wear_evaluate": (status, [c_void_p, c_double, c_double, c_double,
                                  POINTER(s.WearEstimateStruct)]),
    "qf_wear_update": (status, [c_void_p, POINTER(s.ObservationStruct), c_double]),
    "qf_wear_update_inputs": (status, [c_void_p, c_double, c_double, c_double, c_double]),
    "qf_wear_step": (status, [c_void_p, c_uint64, c_double]),
    "qf_wear_reset": (status, [c_void_p]),
    "qf_wear_accumulators_size": (c_size_t, []),
    "qf_wear_accumulators_get": (status, [c_void_p, POINTER(s.WearAccumulatorsStruct)]),
    "qf_wear_accumulators_set": (status, [c_void_p, POINTER(s.WearAccumulatorsStruct)]),
    "qf_wear_mc_result_size": (c_size_t, []),
    "qf_wear_monte_carlo": (status, [c_void_p, POINTER(s.WearMCResultStruct)]),
    "qf_wear_mc_result_get": (status, [c_void_p, POINTER(s.WearMCResultStruct)]),
    "qf_wear_mc_exit_times": (status, [c_void_p, _DOUBLE_P, c_size_t, _SIZE_P]),
    "qf_wear_mc_msd": (status, [c_void_p, c_uint64, c_uint64, _DOUBLE_P, _DOUBLE_P]),
    "qf_wear_set_pressure_table": (status, [c_void_p, _DOUBLE_P, _DOUBLE_P, c_size_t]),
    "qf_wear_parse_pressure_table": (status, [c_void_p, c_char_p, c_size_t]),
    "qf_wear_read_pressure_table": (status, [c_void_p, c_char_p]),
    "qf_wear_engine_point_size": (c_size_t, []),
    "qf_wear_engine_at": (status, [c_void_p, c_double, POINTER(s.EnginePointStruct)]),
    "qf_wear_engine_result_size": (c_size_t, []),
    "qf_wear_engine": (status, [c_void_p, POINTER(s.EngineResultStruct)]),
    "qf_wear_engine_profile": (status, [c_void_p, _DOUBLE_P, _DOUBLE_P, c_size_t, _SIZE_P]),
}

_SURFACE = {
    "qf_surface_model_psd": (status, [c_void_p, _DOUBLE_P, c_size_t, _DOUBLE_P]),
    "qf_surface_generate": (status, [c_void_p]),
    "qf_surface_reset": (status, [c_void_p]),
    "qf_surface_shape": (status, [c_void_p, _SIZE_P, _SIZE_P]),
    "qf_surface_copy_heights": (status, [c_void_p, _DOUBLE_P, c_size_t, _SIZE_P]),
    "qf_surface_set_heights": (status, [c_void_p, _DOUBLE_P, c_size_t]),
    "qf_surface_copy_psd": (status, [c_void_p, _DOUBLE_P, _DOUBLE_P, _DOUBLE_P, c_size_t,
                                     _SIZE_P]),
    "qf_surface_stats_get": (status, [c_void_p, POINTER(s.SurfaceStatsStruct)]),
    "qf_surface_transport_coefficient": (status, [c_void_p, _DOUBLE_P]),
    "qf_surface_analyse_psd": (status, [_DOUBLE_P, c_size_t, c_size_t, c_double, c_double,
                                        c_int, c_size_t, _DOUBLE_P, _DOUBLE_P, _DOUBLE_P,
                                        c_size_t, _SIZE_P, c_char_p, c_size_t]),
    "qf_surface_analyse_stats": (status, [_DOUBLE_P, c_size_t, c_size_t, c_double, c_double,
                                          POINTER(s.SurfaceStatsStruct), c_char_p, c_size_t]),
    "qf_surface_fit_psd": (status, [_DOUBLE_P, _DOUBLE_P, c_size_t, c_double, c_double, c_int,
                                    POINTER(s.SurfaceFitStruct), c_char_p, c_size_t]),
    "qf_surface_parse_text": (status, [c_char_p, c_size_t, c_int, POINTER(s.SurfaceDataStruct),
                                       c_char_p, c_size_t]),
    "qf_surface_read_file": (status, [c_char_p, c_int, POINTER(s.SurfaceDataStruct), c_char_p,
                                      c_size_t]),
    "qf_surface_data_free": (None, [POINTER(s.SurfaceDataStruct)]),
    "qf_surface_write_file": (status, [c_void_p, c_char_p]),
}

_MCA = {
    "qf_mca_config_set_strength_grade": (status, [c_void_p, c_double]),
    "qf_mca_config_set_preset": (status, [c_void_p, c_char_p]),
    "qf_mca_stable_dt": (status, [c_void_p, _DOUBLE_P, _DOUBLE_P]),
    "qf_mca_apply_strain": (status, [c_void_p, c_double, c_double]),
    "qf_mca_copy_array": (status, [c_void_p, c_int, _DOUBLE_P, c_size_t, _SIZE_P]),
    "qf_mca_set_array": (status, [c_void_p, c_int, _DOUBLE_P, c_size_t]),
    "qf_mca_mean_stress": (status, [c_void_p, _DOUBLE_P]),
    "qf_mca_energy_get": (status, [c_void_p, POINTER(s.MCAEnergyStruct)]),
    "qf_mca_stats_get": (status, [c_void_p, POINTER(s.MCAStatsStruct)]),
    "qf_mca_stats_size": (c_size_t, []),
    "qf_mca_load_increment": (status, [c_void_p, c_int, c_double]),
    "qf_mca_load_state_get": (status, [c_void_p, POINTER(s.MCALoadStateStruct)]),
    "qf_mca_load_state_size": (c_size_t, []),
    "qf_mca_readouts_start": (status, [c_void_p, c_uint64]),
    "qf_mca_readouts_stop": (status, [c_void_p]),
    "qf_mca_readouts_get": (status, [c_void_p, POINTER(s.MCAReadoutsStruct)]),
    "qf_mca_readouts_size": (c_size_t, []),
    "qf_mca_profile_copy": (status, [c_void_p, c_int, _DOUBLE_P, c_size_t, _SIZE_P]),
}

#: name -> (restype, argtypes) for every function the package may call.
FUNCTIONS = {}
FUNCTIONS.update(_CORE)
FUNCTIONS.update(config_family("chain"))
FUNCTIONS.update(handle_family("chain"))
FUNCTIONS.update(checkpoint_family("chain"))
FUNCTIONS.update(_CHAIN)
FUNCTIONS.update(config_family("wear"))
FUNCTIONS.update(handle_family("wear", stepping=False))  # its step takes a dt: in _WEAR
FUNCTIONS.update(checkpoint_family("wear"))
FUNCTIONS.update(_WEAR)
FUNCTIONS.update(config_family("surface"))
FUNCTIONS.update(handle_family("surface"))
FUNCTIONS.update(checkpoint_family("surface"))
FUNCTIONS.update(_SURFACE)
FUNCTIONS.update(config_family("mca"))
FUNCTIONS.update(handle_family("mca", run=False))  # no duration: step(n) and advance(T)
FUNCTIONS.update(checkpoint_family("mca"))
FUNCTIONS.update(_MCA)


class Api:
    """The loaded library, seen only through the declarations of :data:`FUNCTIONS`."""

    def __init__(self, cdll, path, table=None):
        self._cdll = cdll
        self._table = FUNCTIONS if table is None else table
        #: the path (or name) the library was opened from
        self.path = path

    def __getattr__(self, name):
        try:
            restype, argtypes = self._table[name]
        except KeyError:
            raise AttributeError("%s is not declared in quasifluid._api.FUNCTIONS: declare its "
                                 "restype and argtypes there before calling it" % name) from None
        fn = getattr(self._cdll, name)
        fn.restype = restype
        fn.argtypes = argtypes
        self.__dict__[name] = fn
        return fn

    def model(self, model, verb):
        """The function qf_<model>_<verb>."""
        return getattr(self, "qf_%s_%s" % (model, verb))

    def declared(self):
        """The names of the table."""
        return frozenset(self._table)

    def bind_all(self):
        """Binds every declared function now (AttributeError names one the library lacks)."""
        for name in self._table:
            getattr(self, name)


def text(value):
    """A C string returned by the library as str ('' for NULL)."""
    return value.decode("utf-8", "replace") if value else ""


#: A size_t for size-query calls.
size_t = c_size_t
#: Address of a ctypes object, for out-parameters.
byref = ctypes.byref
