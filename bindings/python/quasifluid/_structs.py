# SPDX-License-Identifier: GPL-3.0-or-later
"""ctypes mirrors of the public structs that Python reads field by field.

Each mirror is declared once as a list of (name, ctypes type, unit, doc) rows; the ctypes
Structure and the Python-side record (a frozen dataclass) are both generated from it, so a
field added in C is added here in one place. The loader compares ``ctypes.sizeof`` of every
mirror with the library's ``qf_*_size()`` before anything else is called.

Config structs are *not* mirrored: Python treats them as opaque buffers of
``qf_<model>_config_size()`` bytes and sets fields by name through the parameter table.
"""
import ctypes
import dataclasses
from ctypes import c_char_p, c_double, c_int, c_size_t, c_uint64, c_void_p

#: qf_status is a C enum: an int at the ABI.
c_status = c_int

#: QF_ERROR_MESSAGE_SIZE of qf_common.h: capacity of every message buffer, NUL included.
ERROR_MESSAGE_SIZE = 320


def _structure(name, rows, doc):
    fields = [("struct_size", c_size_t)] + [(r[0], r[1]) for r in rows]
    return type(name, (ctypes.Structure,), {"_fields_": fields, "__doc__": doc,
                                             "ROWS": tuple(rows)})


def _record(name, rows, doc):
    """A frozen dataclass with one field per row (struct_size left out)."""
    py_types = {c_uint64: int, c_double: float, c_int: int, c_size_t: int}
    cls = dataclasses.make_dataclass(
        name, [(r[0], py_types[r[1]]) for r in rows], frozen=True)
    lines = [doc, "", "Fields (SI units; NaN where the model cannot know a value):", ""]
    lines += ["- ``%s`` [%s]: %s" % (r[0], r[2], r[3]) for r in rows]
    cls.__doc__ = "\n".join(lines)
    cls.__module__ = "quasifluid"
    return cls


def record_from(record_cls, struct):
    """Copies a ctypes struct into its frozen record."""
    return record_cls(*[getattr(struct, f.name) for f in dataclasses.fields(record_cls)])


# -- qf_param_info -------------------------------------------------------------------------
class ParamInfo(ctypes.Structure):
    """qf_param_info: one row of a model's parameter table (all strings static)."""
    _fields_ = [
        ("struct_size", c_size_t),
        ("name", c_char_p),
        ("unit", c_char_p),
        ("doc", c_char_p),
        ("kind", c_int),
        ("flags", c_int),
        ("default_value", c_double),
        ("lower", c_double),
        ("upper", c_double),
        ("choices", c_char_p),
    ]


PARAM_REAL, PARAM_INTEGER, PARAM_CHOICE = 0, 1, 2
PARAM_LOWER_INCLUSIVE, PARAM_UPPER_INCLUSIVE, PARAM_NAN_IS_AUTO = 1, 2, 4

# -- qf_observation ------------------------------------------------------------------------
OBSERVATION_ROWS = [
    ("step", c_uint64, "1", "steps taken since creation"),
    ("time", c_double, "s", "model time"),
    ("sliding_velocity", c_double, "m/s", "imposed or resulting sliding velocity of the top"),
    ("normal_stress", c_double, "Pa", "normal pressure P"),
    ("shear_stress", c_double, "Pa", "shear stress at the top, averaged over the window"),
    ("friction_coefficient", c_double, "1", "shear_stress / normal_stress"),
    ("layer_depth", c_double, "m", "depth of the sliding (quasi-fluid) layer"),
    ("wear_velocity", c_double, "m/s", "rate of loss of thickness"),
    ("worn_depth", c_double, "m", "accumulated worn depth"),
    ("kinetic_energy", c_double, "J/m^2", "kinetic energy per unit area"),
    ("potential_energy", c_double, "J/m^2", "interaction energy relative to the start"),
    ("input_work", c_double, "J/m^2", "work done by the drive since the start"),
    ("dissipated_energy", c_double, "J/m^2", "energy dissipated since the start"),
]
ObservationStruct = _structure("ObservationStruct", OBSERVATION_ROWS, "qf_observation")
Observation = _record("Observation", OBSERVATION_ROWS,
                      "What a model reports at one instant (a copy of qf_observation).")

# -- qf_drive ------------------------------------------------------------------------------
DRIVE_ROWS = [
    ("step", c_uint64, "1", "index of the coming step (read-only)"),
    ("time", c_double, "s", "time at the start of the coming step (read-only)"),
    ("velocity", c_double, "m/s", "sliding velocity of the top (before any ramp)"),
    ("shear_stress", c_double, "Pa", "applied shear stress in stress-driven mode"),
    ("pressure", c_double, "Pa", "normal pressure"),
]
DRIVE_WRITABLE = ("velocity", "shear_stress", "pressure")
DriveStruct = _structure("DriveStruct", DRIVE_ROWS, "qf_drive")

# -- qf_chain_stats ------------------------------------------------------------------------
CHAIN_STATS_ROWS = [
    ("steps", c_uint64, "1", "steps (or output intervals) taken"),
    ("internal_steps", c_uint64, "1", "integrator steps (= steps for fixed-step schemes)"),
    ("rhs_evaluations", c_uint64, "1", "right-hand-side (force) evaluations"),
    ("rejected_steps", c_uint64, "1", "steps the adaptive control rejected"),
    ("jacobian_evaluations", c_uint64, "1", "Jacobian evaluations (msbdf)"),
    ("dt", c_double, "s", "configured step or output interval"),
    ("stable_dt", c_double, "s", "stability limit of the fixed-step scheme"),
]
ChainStatsStruct = _structure("ChainStatsStruct", CHAIN_STATS_ROWS, "qf_chain_stats")
ChainStats = _record("ChainStats", CHAIN_STATS_ROWS, "Work counters of a chain's integrator.")

# -- callback types (int fn(T *, void *user)) ----------------------------------------------
DRIVE_FN = ctypes.CFUNCTYPE(c_int, ctypes.POINTER(DriveStruct), c_void_p)
OBSERVE_FN = ctypes.CFUNCTYPE(c_int, ctypes.POINTER(ObservationStruct), c_void_p)

#: Every mirror and the library function that reports the C size; the loader checks them.
#: A model with its own structs adds its rows here.
STRUCT_MIRRORS = {
    "qf_param_info_size": ParamInfo,
    "qf_observation_size": ObservationStruct,
    "qf_drive_size": DriveStruct,
    "qf_chain_stats_size": ChainStatsStruct,
}
#: Typed NULL function pointers (a CFUNCTYPE argument does not accept None).
NULL_DRIVE_FN = DRIVE_FN()
NULL_OBSERVE_FN = OBSERVE_FN()
