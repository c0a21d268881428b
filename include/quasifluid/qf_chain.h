/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file qf_chain.h
 * @brief The multi-layer Tomlinson-sheet chain, eq. (2) of Popov & Psakhie (2006).
 *
 * Sheets n = 0 ... N (N = `layers`) lie above a rigid base. Sheet 0 is the top: in the
 * `velocity` drive its position is prescribed (x0 = integral of V(t)); in the `stress` drive
 * it is a free sheet pushed by the applied shear stress. Interface i joins sheet i and sheet
 * i+1; interface N joins sheet N and the base. Per unit area, for every free sheet:
 *
 *     m x_n'' = (s_{n-1} + d_{n-1}) - (s_n + d_n)
 *     s_i = f0 sin k(x_i - x_{i+1}),   d_i = alpha (x_i' - x_{i+1}')          (i < N)
 *     s_N = f0 sin k x_N  or  f0 k x_N (unbreakable spring),   d_N = alpha1 x_N'
 *
 * with s_{-1} + d_{-1} the applied shear stress in the stress drive. All quantities are per
 * unit area (SI): m in kg/m^2, f0 in Pa, alpha in Pa*s/m. With units = material (the
 * default) m, f0, k, the spacing and alpha are derived from a material (docs/chain.md,
 * "Material units"); with units = reduced they are given directly. The chain reports the sliding
 * interfaces (net slip of more than one period 2*pi/k over the averaging window), the layer
 * depth `spacing` x (sliding interfaces), the window-averaged top shear stress, the friction
 * coefficient shear/pressure, and the energy ledger
 * input_work = dissipated_energy + kinetic_energy + potential_energy (change since start).
 *
 * A handle is used by one thread at a time; distinct handles are independent.
 */
#ifndef QUASIFLUID_QF_CHAIN_H
#define QUASIFLUID_QF_CHAIN_H

#include "qf_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque handle of a sheet chain. */
typedef struct qf_chain qf_chain;

/** Integrators, chosen by name with qf_chain_config_set_string(cfg, "integrator", name). */
typedef enum qf_chain_integrator {
    QF_CHAIN_VERLET = 0, /**< "verlet": explicit 2nd order, corrected velocity-dependent kick */
    QF_CHAIN_RK4 = 1,    /**< "rk4": classic explicit Runge-Kutta, 4th order, fixed step */
    QF_CHAIN_RKF45 = 2,  /**< "rkf45": GSL odeiv2 adaptive Runge-Kutta-Fehlberg 4(5) */
    QF_CHAIN_RK8PD = 3,  /**< "rk8pd": GSL odeiv2 adaptive Prince-Dormand 8(9) */
    QF_CHAIN_MSBDF = 4,  /**< "msbdf": GSL odeiv2 implicit multistep BDF (stiff damping) */
    QF_CHAIN_DOP853 = 5  /**< "dop853": adaptive Dormand-Prince 8(5,3), vectorised (fastest
                              for errors below about 1e-4) */
} qf_chain_integrator;

/** The interface between the last sheet and the rigid base ("bottom_interface"). */
typedef enum qf_chain_bottom {
    QF_CHAIN_BOTTOM_SPRING = 0,  /**< "spring": unbreakable linear spring f0 k x_N */
    QF_CHAIN_BOTTOM_SINUSOID = 1 /**< "sinusoid": the same periodic interaction as above */
} qf_chain_bottom;

/** How the top is driven ("drive"). */
typedef enum qf_chain_drive_mode {
    QF_CHAIN_DRIVE_VELOCITY = 0, /**< "velocity": x0' = velocity, ramped over ramp_time */
    QF_CHAIN_DRIVE_STRESS = 1    /**< "stress": shear_stress on a free top sheet, ramped */
} qf_chain_drive_mode;

/** The unit system of a configuration ("units"). */
typedef enum qf_chain_units {
    QF_CHAIN_UNITS_MATERIAL = 0, /**< "material": m, f0, k, a, alpha from diameter, density,
                                      youngs_modulus, poisson_ratio, ultimate_strength and
                                      viscosity (docs/chain.md, "Material units"); SI */
    QF_CHAIN_UNITS_REDUCED = 1   /**< "reduced": the mechanical rows given directly; defaults
                                      m = f0 = k = a = 1 (dimensionless numbers) */
} qf_chain_units;

/**
 * Configuration of a chain. Fill with qf_chain_config_init() and change by name with
 * qf_chain_config_set() / qf_chain_config_set_string(); the parameter table
 * (qf_chain_param_info()) documents every field with its unit and bounds. All fields are
 * 8 bytes wide so that appended fields never change the layout of the old ones.
 */
typedef struct qf_chain_config {
    size_t struct_size;     /**< sizeof(qf_chain_config) as the caller knows it */
    int64_t layers;         /**< N: sheets between the top sheet and the base */
    double sheet_mass;      /**< m, kg/m^2 */
    double amplitude;       /**< f0, Pa */
    double period;          /**< 2*pi/k, m */
    double spacing;         /**< a, distance between sheets (for the layer depth), m */
    double damping;         /**< alpha, Pa*s/m */
    double bottom_damping;  /**< alpha1, Pa*s/m; NaN = impedance-matched sqrt(m f0 k) */
    int64_t bottom_interface; /**< a ::qf_chain_bottom */
    double pressure;        /**< P, Pa, for mu = shear/P */
    int64_t drive;          /**< a ::qf_chain_drive_mode */
    double velocity;        /**< V0, m/s */
    double ramp_time;       /**< linear ramp of the drive from 0, s */
    double shear_stress;    /**< applied stress in the stress drive, Pa */
    int64_t integrator;     /**< a ::qf_chain_integrator */
    double dt;              /**< step (fixed-step) or output interval (adaptive), s; NaN=auto
                                 (adaptive: none, they take their own steps) */
    double rtol;            /**< relative tolerance of the adaptive integrators, 1 */
    double atol;            /**< absolute tolerance of the adaptive integrators (m, m/s) */
    double duration;        /**< span run by qf_chain_run(), s */
    double average_time;    /**< trailing window of the time averages, s */
    double initial_noise;   /**< amplitude of random initial displacements, m */
    int64_t seed;           /**< seed of the handle's random number generator */
    char last_error[QF_ERROR_MESSAGE_SIZE]; /**< message of the last failed config call */
    /* Appended: the unit system and the material it maps (a struct without them, from a
     * program built before, is read as units = reduced). */
    int64_t units;            /**< a ::qf_chain_units; default material */
    double diameter;          /**< d, size of the automata one sheet stands for, m */
    double density;           /**< rho, kg/m^3 */
    double youngs_modulus;    /**< E, Pa */
    double poisson_ratio;     /**< nu, 1 */
    double ultimate_strength; /**< sigma0, limiting shear stress of an interface, Pa */
    double viscosity;         /**< eta, Pa*s */
} qf_chain_config;

/** Fills `cfg` (of `size` bytes, the caller's sizeof) with the defaults. */
QF_API qf_status qf_chain_config_init_sized(qf_chain_config *cfg, size_t size);

/** Fills `cfg` with the defaults (inline: records the caller's struct size). */
static inline qf_status qf_chain_config_init(qf_chain_config *cfg)
{
    return qf_chain_config_init_sized(cfg, sizeof *cfg);
}

/** sizeof(qf_chain_config) as compiled into the library. */
QF_API size_t qf_chain_config_size(void);
/** Number of rows of the chain's parameter table. */
QF_API size_t qf_chain_param_count(void);
/** Row `index` of the parameter table (set info->struct_size first). */
QF_API qf_status qf_chain_param_info(size_t index, qf_param_info *info);
/** Index of the parameter called `name`. */
QF_API qf_status qf_chain_param_find(const char *name, size_t *index);

/**
 * Sets a real or integer parameter by name. On error the parameter fields are unchanged and
 * qf_chain_config_last_error() names the parameter, the value and the bound.
 */
QF_API qf_status qf_chain_config_set(qf_chain_config *cfg, const char *name, double value);
/** Reads a parameter by name (a choice reads as the index of its value). */
QF_API qf_status qf_chain_config_get(const qf_chain_config *cfg, const char *name,
                                     double *value);
/**
 * Sets any parameter from text: a choice by its name ("rk4"), a number by its decimal
 * form ("1e-3"; the whole string must be a number).
 */
QF_API qf_status qf_chain_config_set_string(qf_chain_config *cfg, const char *name,
                                            const char *value);
/** Writes a parameter as text (choice name or "%.17g") into `buffer` of `size` bytes. */
QF_API qf_status qf_chain_config_get_string(const qf_chain_config *cfg, const char *name,
                                            char *buffer, size_t size);
/** Checks every field and the combinations; on error the message is in last_error. */
QF_API qf_status qf_chain_config_validate(qf_chain_config *cfg);
/** Message of the last failed call on this config ("" if none). */
QF_API const char *qf_chain_config_last_error(const qf_chain_config *cfg);

/**
 * Largest stable fixed step of the configured integrator, s (from omega_max and zeta_max,
 * bottom damping included, for the scheme's own amplification matrix); +Inf for the
 * adaptive and implicit integrators, which choose their own steps.
 */
QF_API qf_status qf_chain_stable_dt(const qf_chain_config *cfg, double *dt_max);

/**
 * Creates a chain at rest (plus `initial_noise`). On failure `*chain` is NULL and, when
 * `message` is not NULL, the reason is written there (at most `message_size` bytes).
 */
QF_API qf_status qf_chain_create(const qf_chain_config *cfg, qf_chain **chain, char *message,
                                 size_t message_size);
/** Frees the chain; NULL is ignored. Ignored (the chain stays alive) when called from one of
 * the chain's own callbacks during a step: destroy it after the stepping call returns. */
QF_API void qf_chain_destroy(qf_chain *chain);
/** Message of the last failure on this handle ("" if none). */
QF_API const char *qf_chain_last_error(const qf_chain *chain);
/** Copies the effective configuration (automatic values resolved) into `cfg`. */
QF_API qf_status qf_chain_get_config(const qf_chain *chain, qf_chain_config *cfg);

/** Registers the drive callback (NULL removes it). */
QF_API qf_status qf_chain_set_drive(qf_chain *chain, qf_drive_fn fn, void *user);
/** Registers the observe callback, called after every `every_n_steps` steps (>= 1). */
QF_API qf_status qf_chain_set_observer(qf_chain *chain, qf_observe_fn fn, void *user,
                                       uint64_t every_n_steps);

/**
 * Takes `n` steps of `dt` (for adaptive integrators: `n` intervals of `dt`, each integrated
 * to the tolerances; without a `dt`, `n` of their own accepted steps). If the state becomes
 * non-finite, returns ::QF_ERR_UNSTABLE naming the
 * step and restores the state the call started from.
 */
QF_API qf_status qf_chain_step(qf_chain *chain, uint64_t n);
/** Integrates over `duration` seconds (the last step is shortened to land exactly). */
QF_API qf_status qf_chain_advance(qf_chain *chain, double duration);
/** Integrates from the current time up to the configured `duration`. */
QF_API qf_status qf_chain_run(qf_chain *chain);

/** Pull form of the observation (set obs->struct_size first). */
QF_API qf_status qf_chain_observe(const qf_chain *chain, qf_observation *obs);

/** Arrays that can be copied out with qf_chain_copy_array(). */
typedef enum qf_chain_array {
    QF_CHAIN_POSITIONS = 0,       /**< x_n of sheets 0..N, m */
    QF_CHAIN_VELOCITIES = 1,      /**< x_n' of sheets 0..N, m/s */
    QF_CHAIN_MEAN_VELOCITIES = 2, /**< window-averaged velocity of sheets 0..N, m/s */
    QF_CHAIN_MEAN_SLIP_RATES = 3, /**< window-averaged slip rate of interfaces 0..N, m/s */
    QF_CHAIN_SLIDING = 4          /**< 1 where interface 0..N slides over the window, else 0 */
} qf_chain_array;

/**
 * Copies an array into `buffer` (capacity in elements). With `buffer` NULL only `*count`
 * (the needed length, N+1) is set. A too small buffer gives ::QF_ERR_BUFFER_TOO_SMALL.
 */
QF_API qf_status qf_chain_copy_array(const qf_chain *chain, int which, double *buffer,
                                     size_t capacity, size_t *count);

/**
 * Sets the positions (::QF_CHAIN_POSITIONS) or velocities (::QF_CHAIN_VELOCITIES) of all
 * `count` = N+1 sheets, finite, e.g. another program's exact start; in the velocity drive the
 * top sheet's velocity must be the one the drive prescribes now. The verlet scheme's
 * accelerations and the adaptive integrators' history are made afresh and the averaging
 * window starts again here; time, step and the ledgers go on (the potential energy stays
 * relative to the state at creation). ::QF_ERR_INVALID_ARGUMENT or ::QF_ERR_OUT_OF_RANGE
 * with a message naming the bad value leave the chain unchanged.
 */
QF_API qf_status qf_chain_set_array(qf_chain *chain, int which, const double *values,
                                    size_t count);

/** Sliding interfaces over the averaging window: in all, and contiguous from the top. */
QF_API qf_status qf_chain_sliding_interfaces(const qf_chain *chain, uint64_t *total,
                                             uint64_t *top_contiguous);

/**
 * Where the chain slides, over the averaging window: three measures of the layer, each named
 * for what it is (docs/chain.md, "Where the sliding interfaces sit"). They agree when the
 * sliding interfaces form one block at the surface; a deep slip plane (an interface far
 * below the others that keeps sliding after the start) counts in `layer_depth` and sets
 * `moving_depth`, but not `surface_layer_depth`.
 */
typedef struct qf_chain_layer {
    size_t struct_size;              /**< caller sets sizeof(qf_chain_layer) */
    uint64_t sliding_interfaces;     /**< interfaces that slid over the window, anywhere */
    uint64_t top_sliding_interfaces; /**< of them, the block contiguous from the top */
    double layer_depth;         /**< spacing x sliding_interfaces, m: eq. (1)'s eta V0/sigma0
                                     (= qf_observation.layer_depth) */
    double surface_layer_depth; /**< spacing x top_sliding_interfaces, m: the sliding layer
                                     at the surface */
    double moving_depth;        /**< depth n x spacing of the first sheet n of the resting
                                     bulk, read from the window-averaged velocity profile
                                     (sheets n and deeper moved by less than one period), m */
} qf_chain_layer;

/** Copies the three layer measures (set layer->struct_size first). */
QF_API qf_status qf_chain_layer_get(const qf_chain *chain, qf_chain_layer *layer);
/** sizeof(qf_chain_layer) as compiled into the library. */
QF_API size_t qf_chain_layer_size(void);

/** Work counters of the integrator. */
typedef struct qf_chain_stats {
    size_t struct_size;            /**< caller sets sizeof(qf_chain_stats) */
    uint64_t steps;                /**< steps (or output intervals) taken */
    uint64_t internal_steps;       /**< integrator steps (= steps for fixed-step schemes) */
    uint64_t rhs_evaluations;      /**< right-hand-side (force) evaluations */
    uint64_t rejected_steps;       /**< steps the adaptive control rejected */
    uint64_t jacobian_evaluations; /**< Jacobian evaluations (msbdf) */
    double dt;                     /**< configured step or output interval, s (NaN: none) */
    double stable_dt;              /**< stability limit of the fixed-step scheme, s */
} qf_chain_stats;

/** Copies the work counters (set stats->struct_size first). */
QF_API qf_status qf_chain_stats_get(const qf_chain *chain, qf_chain_stats *stats);
/** sizeof(qf_chain_stats) as compiled into the library. */
QF_API size_t qf_chain_stats_size(void);

/**
 * Saves the chain's whole state (config, sheets, ledgers, averaging window, generator, the
 * adaptive integrators' step size) into `buffer` as a checkpoint (docs/checkpoint.md).
 * `*size` is set to the bytes it needs; with `buffer` NULL nothing else is done (the size
 * query), with `capacity` below it ::QF_ERR_BUFFER_TOO_SMALL. Callbacks are not saved.
 * Saving (into a buffer or a file) and cloning restart the msbdf integrator's multistep
 * history, which GSL keeps private, in this chain as in the loaded one, so both go on bit for
 * bit; an msbdf run that saves thus differs from one that does not by the integrator's error
 * (docs/checkpoint.md).
 */
QF_API qf_status qf_chain_save(qf_chain *chain, void *buffer, size_t capacity, size_t *size);
/**
 * Writes the checkpoint to `path` atomically (a temporary file beside it, flushed to disk and
 * renamed over it): a crash leaves the old file or the new one. ::QF_ERR_IO names the reason.
 */
QF_API qf_status qf_chain_save_file(qf_chain *chain, const char *path);
/**
 * Creates a chain from a checkpoint of `size` bytes: it continues bit for bit as the saved one
 * does (every integrator; see qf_chain_save for msbdf). A
 * checkpoint that is truncated, changed, of a newer format or of another model is refused
 * with ::QF_ERR_FORMAT and a message saying what is wrong; `*chain` is then NULL.
 */
QF_API qf_status qf_chain_load(const void *data, size_t size, qf_chain **chain, char *message,
                               size_t message_size);
/** qf_chain_load() from a file written by qf_chain_save_file() (::QF_ERR_IO when unreadable). */
QF_API qf_status qf_chain_load_file(const char *path, qf_chain **chain, char *message,
                                    size_t message_size);
/** An independent chain with the same config, state and generator state; no callbacks. */
QF_API qf_status qf_chain_clone(qf_chain *chain, qf_chain **clone, char *message,
                                size_t message_size);

/** 64-bit hash of the dynamic state (time, step, positions, velocities, ledgers). */
QF_API qf_status qf_chain_state_hash(const qf_chain *chain, uint64_t *hash);

#ifdef __cplusplus
}
#endif

#endif /* QUASIFLUID_QF_CHAIN_H */
