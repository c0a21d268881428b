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
from ctypes import c_char_p, c_double, c_int, c_int64, c_size_t, c_uint64, c_void_p

#: qf_status is a C enum: an int at the ABI.
c_status = c_int

#: QF_ERROR_MESSAGE_SIZE of qf_common.h: capacity of every message buffer, NUL included.
ERROR_MESSAGE_SIZE = 320


def _structure(name, rows, doc):
    fields = [("struct_size", c_size_t)] + [(r[0], r[1]) for r in rows]
    return type(name, (ctypes.Structure,), {"_fields_": fields, "__doc__": doc,
                                             "ROWS": tuple(rows)})


def _record(name, rows, doc, text_rows=()):
    """A frozen dataclass with one field per row (struct_size left out), then one str field
    per text row (name, unit, doc: a char array of the struct)."""
    py_types = {c_uint64: int, c_int64: int, c_double: float, c_int: int, c_size_t: int}
    rows = list(rows) + [(r[0], str, r[1], r[2]) for r in text_rows]
    cls = dataclasses.make_dataclass(
        name, [(r[0], py_types.get(r[1], r[1])) for r in rows], frozen=True)
    lines = [doc, "", "Fields (SI units; NaN where the model cannot know a value):", ""]
    lines += ["- ``%s`` [%s]: %s" % (r[0], r[2], r[3]) for r in rows]
    cls.__doc__ = "\n".join(lines)
    cls.__module__ = "quasifluid"
    return cls


def record_from(record_cls, struct):
    """Copies a ctypes struct into its frozen record (char arrays decoded as UTF-8)."""
    values = [getattr(struct, f.name) for f in dataclasses.fields(record_cls)]
    return record_cls(*[v.decode("utf-8", "replace") if isinstance(v, bytes) else v
                        for v in values])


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
    ("layer_depth", c_double, "m", "depth of the sliding layer (surface transport h v/2)"),
]
DRIVE_WRITABLE = ("velocity", "shear_stress", "pressure", "layer_depth")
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

# -- qf_chain_layer ------------------------------------------------------------------------
CHAIN_LAYER_ROWS = [
    ("sliding_interfaces", c_uint64, "1", "interfaces that slid over the window, anywhere"),
    ("top_sliding_interfaces", c_uint64, "1", "of them, the block contiguous from the top"),
    ("layer_depth", c_double, "m", "spacing x sliding_interfaces: eq. (1)'s eta V0/sigma0"),
    ("surface_layer_depth", c_double, "m", "spacing x top_sliding_interfaces: the surface layer"),
    ("moving_depth", c_double, "m",
     "depth of the first sheet of the resting bulk, from the mean velocity profile"),
]
ChainLayerStruct = _structure("ChainLayerStruct", CHAIN_LAYER_ROWS, "qf_chain_layer")
ChainLayer = _record("ChainLayer", CHAIN_LAYER_ROWS,
                     "Where a chain slides over its averaging window (qf_chain_layer).")

# -- qf_wear (qf_wear.h) -------------------------------------------------------------------
WEAR_ESTIMATE_ROWS = [
    ("velocity", c_double, "m/s", "v used (magnitude)"),
    ("pressure", c_double, "Pa", "P used"),
    ("yield_stress", c_double, "Pa", "sigma_y"),
    ("zone_length", c_double, "m", "L"),
    ("layer_depth", c_double, "m", "h used (given, eq. 1 or observed)"),
    ("contact_fraction", c_double, "1", "c: P/sigma_y or the host's value"),
    ("step_time", c_double, "s", "h/v: time of one detach/re-weld jump of length h"),
    ("diffusion_coefficient", c_double, "m^2/s", "D = h v / 2"),
    ("escape_time", c_double, "s", "L^2/(h v) (+Inf at v = 0)"),
    ("prefactor", c_double, "1", "1 (analytic) or the Monte Carlo prefactor"),
    ("paper_wear_velocity", c_double, "m/s", "v c (h/L)^2"),
    ("wear_velocity", c_double, "m/s", "prefactor * paper_wear_velocity"),
    ("hardness", c_double, "Pa", "H"),
    ("archard_equivalent_k", c_double, "1", "K with K P v / H = paper_wear_velocity"),
    ("archard_coefficient", c_double, "1", "K used for the Archard rate"),
    ("archard_wear_velocity", c_double, "m/s", "K P v / H"),
    ("sensitivity_velocity", c_double, "1", "d ln v_wear / d ln v"),
    ("sensitivity_pressure", c_double, "1", "d ln v_wear / d ln P"),
    ("sensitivity_yield_stress", c_double, "1", "d ln v_wear / d ln sigma_y"),
    ("sensitivity_zone_length", c_double, "1", "d ln v_wear / d ln L"),
    ("sensitivity_layer_depth", c_double, "1", "d ln v_wear / d ln h"),
    ("sensitivity_viscosity", c_double, "1", "d ln v_wear / d ln eta"),
    ("sensitivity_ultimate_strength", c_double, "1", "d ln v_wear / d ln sigma_0"),
    ("sensitivity_contact_fraction", c_double, "1", "d ln v_wear / d ln c for a host c"),
]
WearEstimateStruct = _structure("WearEstimateStruct", WEAR_ESTIMATE_ROWS, "qf_wear_estimate")
WearEstimate = _record("WearEstimate", WEAR_ESTIMATE_ROWS,
                       "The closed-form wear estimate with every term (qf_wear_estimate).")

WEAR_ACCUMULATORS_ROWS = [
    ("time", c_double, "s", "accumulated time"),
    ("step", c_uint64, "1", "updates taken"),
    ("worn_depth", c_double, "m", "worn depth (removed volume per unit area)"),
]
WearAccumulatorsStruct = _structure("WearAccumulatorsStruct", WEAR_ACCUMULATORS_ROWS,
                                    "qf_wear_accumulators")
WearAccumulators = _record("WearAccumulators", WEAR_ACCUMULATORS_ROWS,
                           "What the wear estimator's updates add to (qf_wear_accumulators).")

WEAR_MC_ROWS = [
    ("particles", c_uint64, "1", "walkers simulated"),
    ("cells", c_uint64, "1", "M = round(L/h): lattice cells across the zone"),
    ("dimension", c_int64, "1", "1 or 2"),
    ("total_steps", c_uint64, "1", "jumps simulated (particle-steps)"),
    ("zone_length", c_double, "m", "M h: the zone actually simulated"),
    ("contact_fraction", c_double, "1", "probability that a jump time is in real contact"),
    ("mean_exit_jumps", c_double, "1", "mean number of jumps until a particle leaves"),
    ("mean_contact_exit_time", c_double, "s", "mean exit time counting only jumps"),
    ("contact_exit_time_std", c_double, "s", "sample standard deviation of that time"),
    ("mean_exit_time", c_double, "s", "mean exit time including out-of-contact waits"),
    ("exit_time_std", c_double, "s", "its sample standard deviation"),
    ("exit_time_stderr", c_double, "s", "standard error of mean_exit_time"),
    ("wear_velocity", c_double, "m/s", "h / mean_exit_time: layer renewal rate"),
    ("wear_velocity_stderr", c_double, "m/s", "its standard error (delta method)"),
    ("paper_wear_velocity", c_double, "m/s", "v c (h/L)^2 for the same inputs"),
    ("prefactor", c_double, "1", "wear_velocity / paper_wear_velocity"),
    ("prefactor_stderr", c_double, "1", "its standard error"),
]
WearMCResultStruct = _structure("WearMCResultStruct", WEAR_MC_ROWS, "qf_wear_mc_result")
WearMCResult = _record("WearMCResult", WEAR_MC_ROWS,
                       "The Monte Carlo of the transport (qf_wear_mc_result).")

ENGINE_POINT_ROWS = [
    ("crank_angle", c_double, "rad", "A (0 = firing TDC)"),
    ("position", c_double, "m", "distance of the ring from its TDC position"),
    ("velocity", c_double, "m/s", "piston velocity dx/dt"),
    ("gas_pressure", c_double, "Pa", "gas pressure behind the ring"),
    ("pressure", c_double, "Pa", "ring-liner pressure ring_pressure + gas_pressure"),
    ("contact_fraction", c_double, "1", "P/sigma_y (or the host's value)"),
    ("boundary_fraction", c_double, "1", "solid-contact share at this speed"),
    ("layer_depth", c_double, "m", "h at this speed"),
    ("ring_wear_velocity", c_double, "m/s", "thickness loss rate of the ring face"),
]
EnginePointStruct = _structure("EnginePointStruct", ENGINE_POINT_ROWS, "qf_wear_engine_point")
EnginePoint = _record("EnginePoint", ENGINE_POINT_ROWS,
                      "The ring-liner contact at one crank angle (qf_wear_engine_point).")

ENGINE_RESULT_ROWS = [
    ("crank_radius", c_double, "m", "r = S/2"),
    ("rod_ratio", c_double, "1", "lambda = r/l"),
    ("revolutions_per_second", c_double, "1/s", "n"),
    ("mean_piston_speed", c_double, "m/s", "c_m = 2 S n"),
    ("max_piston_speed", c_double, "m/s", "max |v| over the cycle"),
    ("max_speed_angle", c_double, "rad", "crank angle of that maximum in (0, pi)"),
    ("mean_pressure", c_double, "Pa", "time average of the ring-liner pressure"),
    ("mean_ring_wear_velocity", c_double, "m/s", "time average of the ring-face wear rate"),
    ("mid_stroke_wear_per_pass", c_double, "m", "liner loss per pass at mid stroke"),
    ("mean_liner_wear_velocity", c_double, "m/s", "liner wear rate over the swept band"),
    ("mean_liner_wear_nm_per_hour", c_double, "nm/h", "the same in nm/h"),
    ("max_liner_wear_velocity", c_double, "m/s", "maximum of the profile"),
    ("max_wear_position", c_double, "m", "where that maximum lies (0 = ring at TDC)"),
    ("reversal_wear_velocity_tdc", c_double, "m/s", "profile maximum within b of TDC"),
    ("reversal_wear_velocity_bdc", c_double, "m/s", "profile maximum within b of BDC"),
    ("mid_stroke_wear_velocity", c_double, "m/s", "profile at mid stroke S/2"),
    ("profile_points", c_uint64, "1", "points of the profile"),
]
EngineResultStruct = _structure("EngineResultStruct", ENGINE_RESULT_ROWS,
                                "qf_wear_engine_result")
EngineResult = _record("EngineResult", ENGINE_RESULT_ROWS,
                       "The engine duty-cycle integral (qf_wear_engine_result).")


# -- qf_surface (qf_surface.h) -------------------------------------------------------------
SURFACE_STATS_ROWS = [
    ("mean_height", c_double, "m", "mean height"),
    ("rms_height", c_double, "m", "h_rms"),
    ("rms_slope", c_double, "1", "rms of dz/dx (1-D) or |grad z| (2-D)"),
    ("rms_curvature", c_double, "1/m", "rms of d2z/dx2 (1-D) or of the mean curvature"),
]
SurfaceStatsStruct = _structure("SurfaceStatsStruct", SURFACE_STATS_ROWS, "qf_surface_stats")
SurfaceStats = _record("SurfaceStats", SURFACE_STATS_ROWS,
                       "Statistics of a surface (spectral derivatives, mean removed).")

SURFACE_FIT_ROWS = [
    ("points", c_size_t, "1", "PSD points used in the band"),
    ("slope", c_double, "1", "d log C / d log q"),
    ("slope_error", c_double, "1", "standard error of the slope"),
    ("hurst", c_double, "1", "H = (-slope - dimension) / 2"),
    ("hurst_error", c_double, "1", "slope_error / 2"),
    ("prefactor", c_double, "units of C", "C at q = 1/m on the fitted line"),
    ("rolloff_wavevector", c_double, "1/m", "where the line meets the plateau below the band, or NaN"),
    ("rolloff_error", c_double, "1/m", "its standard error (NaN with rolloff_wavevector)"),
    ("short_cutoff_wavevector", c_double, "1/m", "first q above which C stays < 1e-3 x line"),
]
SurfaceFitStruct = _structure("SurfaceFitStruct", SURFACE_FIT_ROWS, "qf_surface_fit")
SurfaceFit = _record("SurfaceFit", SURFACE_FIT_ROWS,
                     "Least-squares power-law fit of a PSD (qf_surface_fit).")


class SurfaceDataStruct(ctypes.Structure):
    """qf_surface_data: heights read from text (owned by the library until data_free)."""
    _fields_ = [
        ("struct_size", c_size_t),
        ("nx", c_size_t),
        ("ny", c_size_t),
        ("length_x", c_double),
        ("length_y", c_double),
        ("heights", ctypes.POINTER(c_double)),
    ]

# qf_surface.h has no qf_surface_stats_size() etc.: these mirrors cannot be checked at load;
# the library checks struct_size on every call instead.


# -- qf_mca (qf_mca.h) ---------------------------------------------------------------------
MCA_ENERGY_ROWS = [
    ("kinetic", c_double, "J", "translational + rotational kinetic energy"),
    ("elastic", c_double, "J", "elastic energy of the pairs"),
    ("momentum_x", c_double, "kg m/s", "total linear momentum, x"),
    ("momentum_y", c_double, "kg m/s", "total linear momentum, y"),
    ("input_work", c_double, "J", "drive_work + normal_work + strain_work"),
    ("drive_work", c_double, "J", "work of the top row's prescribed motion in x"),
    ("normal_work", c_double, "J", "work of the normal load on the top"),
    ("strain_work", c_double, "J", "work of the applied strains"),
    ("dissipated_energy", c_double, "J", "viscous_dissipation + plastic_work + released_energy "
     "+ absorbed_energy"),
    ("viscous_dissipation", c_double, "J", "dissipated by the viscous forces"),
    ("plastic_work", c_double, "J", "drop of stored elastic energy at the plastic returns"),
    ("released_energy", c_double, "J", "released by breaking bonds"),
    ("start_energy", c_double, "J", "kinetic + elastic at creation"),
    ("residual", c_double, "J", "input_work - (kinetic + elastic - start_energy) - "
     "dissipated_energy"),
    ("absorbed_energy", c_double, "J", "kinetic energy taken out by the absorbing band"),
]
MCAEnergyStruct = _structure("MCAEnergyStruct", MCA_ENERGY_ROWS, "qf_mca_energy")
MCAEnergy = _record("MCAEnergy", MCA_ENERGY_ROWS,
                    "Energies and energy ledger of an MCA domain, absolute (qf_mca_energy).")
# qf_mca.h has no qf_mca_energy_size(): this mirror cannot be checked at load (the library
# checks struct_size on each call); qf_mca_stats is checked with qf_mca_stats_size().

MCA_STATS_ROWS = [
    ("steps", c_uint64, "1", "steps taken"),
    ("neighbour_rebuilds", c_uint64, "1", "rebuilds of the unlinked-contact candidate lists"),
    ("automata", c_uint64, "1", "automata in the domain"),
    ("linked_pairs", c_uint64, "1", "pairs linked now (fixed without pair_switching)"),
    ("candidate_pairs", c_uint64, "1", "unlinked pairs within cut-off + skin at the last "
     "rebuild"),
    ("contacts", c_uint64, "1", "unlinked pairs in contact at the last force evaluation"),
    ("dt", c_double, "s", "time step"),
    ("stable_dt", c_double, "s", "stability limit, min(elastic, viscous)"),
    ("pair_breaks", c_uint64, "1", "break events since creation (pair_switching)"),
    ("pair_welds", c_uint64, "1", "weld events since creation (pair_switching)"),
]
MCAStatsStruct = _structure("MCAStatsStruct", MCA_STATS_ROWS, "qf_mca_stats")
MCAStats = _record("MCAStats", MCA_STATS_ROWS, "Work counters of an MCA domain (qf_mca_stats).")

MCA_LOAD_STATE_ROWS = [
    ("strain_xx", c_double, "1", "L_x/L_x0 - 1 of the block"),
    ("strain_yy", c_double, "1", "L_y/L_y0 - 1 of the block"),
    ("stress_xx", c_double, "Pa", "homogenised stress over the volume the contact faces enclose"),
    ("stress_yy", c_double, "Pa", "the same, yy"),
    ("stress_xy", c_double, "Pa", "the same, xy"),
    ("stress_zz", c_double, "Pa", "out-of-plane stress of plane strain, volume mean"),
    ("von_mises_stress", c_double, "Pa", "von Mises intensity of the four components"),
    ("equivalent_plastic_strain", c_double, "1", "volume mean of eps_p"),
]
MCALoadStateStruct = _structure("MCALoadStateStruct", MCA_LOAD_STATE_ROWS, "qf_mca_load_state")
MCALoadState = _record("MCALoadState", MCA_LOAD_STATE_ROWS,
                       "Homogenised state of a periodic MCA block under quasi-static loading "
                       "(qf_mca_load_state).")

MCA_READOUTS_ROWS = [
    ("every_n_steps", c_uint64, "1", "sampling interval in steps; 0 = no window"),
    ("samples", c_uint64, "1", "samples taken"),
    ("steady_samples", c_uint64, "1", "samples of the steady part"),
    ("window_start", c_double, "s", "time of the first sample"),
    ("window_end", c_double, "s", "time of the last sample"),
    ("steady", c_int64, "1", "1: a steady part was found"),
    ("steady_from", c_double, "s", "time at which the steady part starts (MSER-5)"),
    ("profile_from", c_double, "s", "time from which the profiles are averaged"),
    ("friction_coefficient", c_double, "1", "steady mean of shear_stress/normal_stress"),
    ("friction_coefficient_error", c_double, "1", "its standard error by block averaging"),
    ("error_settled", c_int64, "1", "1: the block error reached its plateau (else a lower "
     "bound)"),
    ("shear_stress", c_double, "Pa", "steady mean shear stress transmitted to the top"),
    ("shear_stress_error", c_double, "Pa", "its standard error by block averaging"),
    ("normal_stress", c_double, "Pa", "steady mean normal stress"),
    ("sliding_velocity", c_double, "m/s", "steady mean sliding velocity V0"),
    ("layer_depth", c_double, "m", "thickness between the 0.1 V0 and 0.9 V0 heights"),
    ("layer_depth_integral", c_double, "m", "integral thickness 6 Int u(1 - u) dy"),
    ("layer_lower", c_double, "m", "height of the 0.1 V0 crossing above the base row"),
    ("layer_upper", c_double, "m", "height of the 0.9 V0 crossing"),
    ("eq1_layer_depth", c_double, "m", "eta V0 / sigma_0 of eq. (1)"),
    ("break_rate", c_double, "1/s", "pair breaks per second in the profiles' window"),
    ("weld_rate", c_double, "1/s", "pair welds per second in the profiles' window"),
    ("current_friction_coefficient", c_double, "1", "friction coefficient of the last sample"),
]
MCAReadoutsStruct = type("MCAReadoutsStruct", (ctypes.Structure,), {
    "_fields_": [("struct_size", c_size_t)] + [(r[0], r[1]) for r in MCA_READOUTS_ROWS] +
                [("reason", ctypes.c_char * ERROR_MESSAGE_SIZE)],
    "__doc__": "qf_mca_readouts", "ROWS": tuple(MCA_READOUTS_ROWS)})
MCAReadouts = _record("MCAReadouts", MCA_READOUTS_ROWS,
                      "Steady readouts of an MCA friction domain's readout window "
                      "(qf_mca_readouts).",
                      [("reason", "", "why values are NaN; empty when none is")])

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
    "qf_chain_layer_size": ChainLayerStruct,
    "qf_wear_estimate_size": WearEstimateStruct,
    "qf_wear_accumulators_size": WearAccumulatorsStruct,
    "qf_wear_mc_result_size": WearMCResultStruct,
    "qf_wear_engine_point_size": EnginePointStruct,
    "qf_wear_engine_result_size": EngineResultStruct,
    "qf_mca_stats_size": MCAStatsStruct,
    "qf_mca_load_state_size": MCALoadStateStruct,
    "qf_mca_readouts_size": MCAReadoutsStruct,
}
#: Typed NULL function pointers (a CFUNCTYPE argument does not accept None).
NULL_DRIVE_FN = DRIVE_FN()
NULL_OBSERVE_FN = OBSERVE_FN()
