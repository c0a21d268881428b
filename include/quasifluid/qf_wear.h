/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file qf_wear.h
 * @brief The wear estimator: wear as stochastic mass transport out of the friction zone,
 *        after Popov & Psakhie (2006) §5, up to the liner of a combustion engine.
 *
 * The paper's estimate (docs/physics-wear.md §1): particles of the quasi-fluid layer of depth h
 * detach and re-weld with jumps ~h every h/v, i.e. they diffuse with D = h v / 2; a zone of
 * size L is left after t = L^2/(h v), and in that time about one layer h is carried out:
 *
 *     v_wear = v * c * (h/L)^2,      c = P / sigma_y (Bowden-Tabor) or host-supplied.
 *
 * The meaning of L: the size of the friction zone in the sliding direction, i.e. the length a
 * particle must travel inside the real contact to leave it (for a piston ring: the ring's
 * face width b). The handle offers
 *  - the closed form with every term and the logarithmic sensitivities (qf_wear_estimate_get),
 *  - host-driven accumulation of the worn depth (qf_wear_update, qf_wear_step) with drive and
 *    observe callbacks on the shared ::qf_observation,
 *  - a Monte Carlo of the transport itself (qf_wear_monte_carlo): exit times, MSD, and the
 *    O(1) prefactor that the paper leaves open,
 *  - the engine duty cycle (qf_wear_engine): slider-crank kinematics, ring pressure plus gas
 *    pressure behind the ring, and the liner wear profile along the stroke (docs/physics-wear.md §6).
 *
 * Units are SI (m, s, Pa, Pa*s, rad). A handle is used by one thread at a time.
 */
#ifndef QUASIFLUID_QF_WEAR_H
#define QUASIFLUID_QF_WEAR_H

#include "qf_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque handle of a wear estimator. */
typedef struct qf_wear qf_wear;

/** Where the layer depth h comes from ("layer_depth_source"). */
typedef enum qf_wear_layer_source {
    QF_WEAR_LAYER_GIVEN = 0,   /**< "given": the parameter layer_depth */
    QF_WEAR_LAYER_EQ1 = 1,     /**< "eq1": h = viscosity * |v| / ultimate_strength (eq. 1) */
    QF_WEAR_LAYER_OBSERVED = 2 /**< "observed": the layer_depth of the last observation fed
                                    to qf_wear_update (layer_depth until then) */
} qf_wear_layer_source;

/** Which wear velocity the accumulation and the engine use ("model"). */
typedef enum qf_wear_model {
    QF_WEAR_ANALYTIC = 0,  /**< "analytic": the paper's estimate times the parameter prefactor
                                (1 when auto) */
    QF_WEAR_MONTECARLO = 1 /**< "montecarlo": the paper's form times the prefactor measured by
                                a Monte Carlo of the zone at creation */
} qf_wear_model;

/** Where Monte Carlo particles start ("mc_start"). */
typedef enum qf_wear_mc_start {
    QF_WEAR_START_UNIFORM = 0, /**< "uniform": anywhere in the zone (a re-seeded uniform layer) */
    QF_WEAR_START_CENTRE = 1   /**< "centre": at the centre of the zone */
} qf_wear_mc_start;

/** Engine cycle ("cycle"): the period of the gas-pressure trace. */
typedef enum qf_wear_cycle {
    QF_WEAR_FOUR_STROKE = 0, /**< "four_stroke": 4*pi of crank angle, firing TDC at angle 0 */
    QF_WEAR_TWO_STROKE = 1   /**< "two_stroke": 2*pi of crank angle, firing TDC at angle 0 */
} qf_wear_cycle;

/**
 * Configuration of a wear estimator. Fill with qf_wear_config_init(), change by name with
 * qf_wear_config_set() / qf_wear_config_set_string(); the parameter table
 * (qf_wear_param_info()) documents every field with unit and bounds. All fields are 8 bytes.
 */
typedef struct qf_wear_config {
    size_t struct_size;         /**< sizeof(qf_wear_config) as the caller knows it */
    double velocity;            /**< v, sliding velocity, m/s */
    double pressure;            /**< P, nominal normal pressure, Pa */
    double yield_stress;        /**< sigma_y of the softer body, Pa */
    double zone_length;         /**< L, size of the friction zone, m */
    double layer_depth;         /**< h, depth of the quasi-fluid layer, m */
    int64_t layer_depth_source; /**< a ::qf_wear_layer_source */
    double viscosity;           /**< eta of eq. (1), Pa*s */
    double ultimate_strength;   /**< sigma_0 of eq. (1), Pa */
    double contact_fraction;    /**< real-contact fraction, 1; NaN = P / sigma_y */
    double hardness;            /**< H for Archard's law, Pa; NaN = 3 sigma_y */
    double archard_coefficient; /**< K for Archard's law, 1; NaN = the equivalent K */
    int64_t model;              /**< a ::qf_wear_model */
    int64_t particles;          /**< Monte Carlo particles (walkers) */
    int64_t seed;               /**< seed of the handle's random number generator */
    int64_t dimension;          /**< 1 or 2: dimension of the Monte Carlo zone */
    int64_t mc_start;           /**< a ::qf_wear_mc_start */
    double max_particle_steps;  /**< budget of expected Monte Carlo steps per run */
    double stroke;              /**< S, piston stroke, m (crank radius r = S/2) */
    double rod_length;          /**< l, connecting-rod length, m (lambda = r/l) */
    double rpm;                 /**< n, crank speed, revolutions per minute */
    int64_t cycle;              /**< a ::qf_wear_cycle */
    double ring_pressure;       /**< ring-liner pressure from the ring's own tension, Pa */
    double ring_width;          /**< b, ring face width = the zone length L for the liner, m */
    double gas_pressure_peak;   /**< peak of the built-in gas pressure behind the ring, Pa */
    double gas_peak_angle;      /**< crank angle of that peak after firing TDC, rad */
    double gas_peak_width;      /**< standard deviation of the built-in gas peak, rad */
    double boundary_fraction;   /**< share of the load in solid (boundary) contact, 1 */
    double film_velocity;       /**< speed scale of the film collapse near reversals, m/s */
    int64_t crank_steps;        /**< crank-angle steps per revolution of the cycle integral */
    int64_t profile_points;     /**< points of the liner wear profile */
    char last_error[QF_ERROR_MESSAGE_SIZE]; /**< message of the last failed config call */
    /* Appended after the first fields (an older, shorter struct gets the defaults): */
    double prefactor; /**< O(1) factor on the paper's estimate, 1; NaN = per model (1 for
                           analytic, measured by the Monte Carlo for montecarlo) */
} qf_wear_config;

/** Fills `cfg` (of `size` bytes, the caller's sizeof) with the defaults. */
QF_API qf_status qf_wear_config_init_sized(qf_wear_config *cfg, size_t size);

/** Fills `cfg` with the defaults (inline: records the caller's struct size). */
static inline qf_status qf_wear_config_init(qf_wear_config *cfg)
{
    return qf_wear_config_init_sized(cfg, sizeof *cfg);
}

/** sizeof(qf_wear_config) as compiled into the library. */
QF_API size_t qf_wear_config_size(void);
/** Number of rows of the wear parameter table. */
QF_API size_t qf_wear_param_count(void);
/** Row `index` of the parameter table (set info->struct_size first). */
QF_API qf_status qf_wear_param_info(size_t index, qf_param_info *info);
/** Index of the parameter called `name`. */
QF_API qf_status qf_wear_param_find(const char *name, size_t *index);
/** Sets a real or integer parameter by name; on error the config is unchanged. */
QF_API qf_status qf_wear_config_set(qf_wear_config *cfg, const char *name, double value);
/** Reads a parameter by name (a choice reads as the index of its value). */
QF_API qf_status qf_wear_config_get(const qf_wear_config *cfg, const char *name,
                                    double *value);
/** Sets any parameter from text: a choice by name ("eq1"), a number by its decimal form. */
QF_API qf_status qf_wear_config_set_string(qf_wear_config *cfg, const char *name,
                                           const char *value);
/** Writes a parameter as text (choice name or "%.17g") into `buffer` of `size` bytes. */
QF_API qf_status qf_wear_config_get_string(const qf_wear_config *cfg, const char *name,
                                           char *buffer, size_t size);
/**
 * Checks every field and the combinations (P < sigma_y, L > h, lambda < 1, ...); on error
 * the message in last_error names the parameter, its value and the bound.
 */
QF_API qf_status qf_wear_config_validate(qf_wear_config *cfg);
/** Message of the last failed call on this config ("" if none). */
QF_API const char *qf_wear_config_last_error(const qf_wear_config *cfg);

/**
 * Creates an estimator with worn depth 0 at time 0. With model = montecarlo this runs the
 * Monte Carlo once to measure the prefactor. On failure `*wear` is NULL and the reason is
 * written to `message` (at most `message_size` bytes) when it is not NULL.
 */
QF_API qf_status qf_wear_create(const qf_wear_config *cfg, qf_wear **wear, char *message,
                                size_t message_size);
/** Frees the estimator; NULL is ignored. */
QF_API void qf_wear_destroy(qf_wear *wear);
/** Message of the last failure on this handle ("" if none). */
QF_API const char *qf_wear_last_error(const qf_wear *wear);
/** Copies the configuration the handle was created with into `cfg`. */
QF_API qf_status qf_wear_get_config(const qf_wear *wear, qf_wear_config *cfg);

/** Every term of the closed-form estimate (all SI). */
typedef struct qf_wear_estimate {
    size_t struct_size;               /**< caller sets sizeof(qf_wear_estimate) */
    double velocity;                  /**< v used, m/s (magnitude) */
    double pressure;                  /**< P used, Pa */
    double yield_stress;              /**< sigma_y, Pa */
    double zone_length;               /**< L, m */
    double layer_depth;               /**< h used (given, eq. 1 or observed), m */
    double contact_fraction;          /**< c: P/sigma_y or the host's value, 1 */
    double step_time;                 /**< h/v: time of one detach/re-weld jump of length h, s */
    double diffusion_coefficient;     /**< D = h v / 2, m^2/s */
    double escape_time;               /**< L^2/(h v) (+Inf at v = 0), s */
    double prefactor;                 /**< 1 (analytic) or the Monte Carlo prefactor, 1 */
    double paper_wear_velocity;       /**< v c (h/L)^2, m/s */
    double wear_velocity;             /**< prefactor * paper_wear_velocity, m/s */
    double hardness;                  /**< H, Pa */
    double archard_equivalent_k;      /**< K with K P v / H = paper_wear_velocity, 1 */
    double archard_coefficient;       /**< K used for the Archard rate (default: equivalent) */
    double archard_wear_velocity;     /**< K P v / H, m/s */
    double sensitivity_velocity;      /**< d ln v_wear / d ln v (3 with eq. 1, else 1) */
    double sensitivity_pressure;      /**< d ln v_wear / d ln P (1 with c = P/sigma_y, else 0) */
    double sensitivity_yield_stress;  /**< d ln v_wear / d ln sigma_y (-1 or 0) */
    double sensitivity_zone_length;   /**< d ln v_wear / d ln L (-2) */
    double sensitivity_layer_depth;   /**< d ln v_wear / d ln h (2; 0 with eq. 1) */
    double sensitivity_viscosity;     /**< d ln v_wear / d ln eta (2 with eq. 1, else 0) */
    double sensitivity_ultimate_strength; /**< d ln v_wear / d ln sigma_0 (-2 with eq. 1) */
    double sensitivity_contact_fraction;  /**< d ln v_wear / d ln c for a host c (1, else 0) */
} qf_wear_estimate;

/** sizeof(qf_wear_estimate) as compiled into the library. */
QF_API size_t qf_wear_estimate_size(void);

/**
 * The closed form at the handle's current inputs: those of the last successful update
 * (qf_wear_update, qf_wear_update_inputs, a drive callback), before any the config's velocity
 * and pressure with h per layer_depth_source (for "observed": the last observed depth). Its
 * wear_velocity is the one qf_wear_observe() reports. Set est->struct_size.
 */
QF_API qf_status qf_wear_estimate_get(qf_wear *wear, qf_wear_estimate *est);

/**
 * The closed form at explicit inputs (velocity: m/s, its magnitude is used; pressure: Pa;
 * layer_depth: m, NaN = per layer_depth_source; with "eq1" h always comes from eq. (1); with
 * "observed" 0 means no sliding layer and wears nothing). Bad inputs, and a term that
 * overflows (is not a finite number), give ::QF_ERR_OUT_OF_RANGE with a message naming the
 * input or the term; the handle is unchanged.
 */
QF_API qf_status qf_wear_evaluate(qf_wear *wear, double velocity, double pressure,
                                  double layer_depth, qf_wear_estimate *est);

/* ---------------------------------------------------------------------------------------- */
/* Host-driven accumulation                                                                  */
/* ---------------------------------------------------------------------------------------- */

/**
 * Integrates the worn depth over `dt` seconds at the inputs of an observation (e.g. one from
 * qf_chain_observe): |sliding_velocity|, normal_stress and, for layer_depth_source =
 * observed, layer_depth (an observed depth of 0, no sliding layer, wears nothing; a NaN one,
 * not measured, is ::QF_ERR_INVALID_ARGUMENT). A NaN sliding_velocity or normal_stress falls
 * back to the config's value. v = 0 is allowed and wears nothing. A worn depth that would
 * overflow is ::QF_ERR_OUT_OF_RANGE. The inputs become the handle's current inputs. Calls the
 * observe callback. On error the state is unchanged.
 */
QF_API qf_status qf_wear_update(qf_wear *wear, const qf_observation *obs, double dt);

/**
 * As qf_wear_update with explicit inputs (m/s, Pa, m; layer_depth NaN = per source; with
 * "eq1" h always comes from eq. (1)).
 */
QF_API qf_status qf_wear_update_inputs(qf_wear *wear, double velocity, double pressure,
                                       double layer_depth, double dt);

/**
 * Takes `n` updates of `dt` at the current inputs (initially the config's velocity and
 * pressure, then those of the last update); the drive callback, when set, is called before
 * each and may change velocity and pressure.
 */
QF_API qf_status qf_wear_step(qf_wear *wear, uint64_t n, double dt);

/** Registers the drive callback used by qf_wear_step (NULL removes it). */
QF_API qf_status qf_wear_set_drive(qf_wear *wear, qf_drive_fn fn, void *user);
/** Registers the observe callback, called after every `every_n_steps` updates (>= 1). */
QF_API qf_status qf_wear_set_observer(qf_wear *wear, qf_observe_fn fn, void *user,
                                      uint64_t every_n_steps);
/**
 * Pull form of the observation: time, step, sliding_velocity, normal_stress, layer_depth,
 * wear_velocity and worn_depth (= removed volume per unit area) at the current inputs (from
 * creation on: the rate is known before any update); the
 * fields the wear model cannot know (stresses, friction, energies) are NaN.
 */
QF_API qf_status qf_wear_observe(const qf_wear *wear, qf_observation *obs);
/** Sets time, step and worn depth back to zero (callbacks, inputs and their rate stay). */
QF_API qf_status qf_wear_reset(qf_wear *wear);

/** The accumulators of the wear estimator: what the updates add to. */
typedef struct qf_wear_accumulators {
    size_t struct_size; /**< caller sets sizeof(qf_wear_accumulators) */
    double time;        /**< accumulated time, s */
    uint64_t step;      /**< updates taken */
    double worn_depth;  /**< worn depth (removed volume per unit area), m */
} qf_wear_accumulators;

/** sizeof(qf_wear_accumulators) as compiled into the library. */
QF_API size_t qf_wear_accumulators_size(void);
/** Copies time, step and worn depth (set acc->struct_size first). */
QF_API qf_status qf_wear_accumulators_get(const qf_wear *wear, qf_wear_accumulators *acc);
/**
 * Sets time, step and worn depth from the host (set acc->struct_size; time and worn_depth
 * finite and >= 0, else ::QF_ERR_OUT_OF_RANGE naming the field, nothing changed). The inputs, their rate, the generator and the last results stay; updates go on
 * from the set values as from an accumulation that reached them.
 */
QF_API qf_status qf_wear_accumulators_set(qf_wear *wear, const qf_wear_accumulators *acc);

/**
 * Saves the wear estimator's whole state (accumulators, inputs, prefactor, generator, the last Monte Carlo and engine results, the pressure table) into `buffer` as a checkpoint
 * (docs/checkpoint.md). `*size` is set to the bytes it needs; with `buffer` NULL nothing else
 * is done (the size query), with `capacity` below it ::QF_ERR_BUFFER_TOO_SMALL. Callbacks are
 * not saved.
 */
QF_API qf_status qf_wear_save(qf_wear *wear, void *buffer, size_t capacity, size_t *size);
/** Writes the checkpoint to `path` atomically (a temporary file beside it, flushed to disk and
 * renamed over it): a crash leaves the old file or the new one. ::QF_ERR_IO names the reason. */
QF_API qf_status qf_wear_save_file(qf_wear *wear, const char *path);
/**
 * Creates a wear estimator from a checkpoint of `size` bytes; it continues bit for bit as the saved one
 * would. A checkpoint that is truncated, changed, of a newer format or of another model is
 * refused with ::QF_ERR_FORMAT and a message saying what is wrong; `*wear` is then NULL.
 */
QF_API qf_status qf_wear_load(const void *data, size_t size, qf_wear **wear,
                               char *message, size_t message_size);
/** qf_wear_load() from a file written by qf_wear_save_file() (::QF_ERR_IO when unreadable). */
QF_API qf_status qf_wear_load_file(const char *path, qf_wear **wear, char *message,
                                    size_t message_size);
/** An independent wear estimator with the same config, state and generator state; no callbacks. */
QF_API qf_status qf_wear_clone(qf_wear *wear, qf_wear **clone, char *message,
                                size_t message_size);

/**
 * 64-bit hash of the state: time, step, worn depth, the last inputs and rate, the observed
 * depth, the exit times of the last Monte Carlo run and the last engine profile. The same
 * seed, inputs and build give the same hash.
 */
QF_API qf_status qf_wear_state_hash(const qf_wear *wear, uint64_t *hash);

/* ---------------------------------------------------------------------------------------- */
/* Monte Carlo of the transport                                                              */
/* ---------------------------------------------------------------------------------------- */

/** Result of a Monte Carlo run (all SI). */
typedef struct qf_wear_mc_result {
    size_t struct_size;            /**< caller sets sizeof(qf_wear_mc_result) */
    uint64_t particles;            /**< walkers simulated */
    uint64_t cells;                /**< M = round(L/h): lattice cells across the zone */
    int64_t dimension;             /**< 1 or 2 */
    uint64_t total_steps;          /**< jumps simulated (particle-steps) */
    double zone_length;            /**< M h: the zone actually simulated, m */
    double contact_fraction;       /**< c: probability that a jump time is in real contact */
    double mean_exit_jumps;        /**< mean number of jumps until a particle leaves */
    double mean_contact_exit_time; /**< mean exit time counting only jumps (jumps h/v), s */
    double contact_exit_time_std;  /**< sample standard deviation of that time, s */
    double mean_exit_time;         /**< mean exit time including out-of-contact waits, s */
    double exit_time_std;          /**< its sample standard deviation, s */
    double exit_time_stderr;       /**< standard error of mean_exit_time, s */
    double wear_velocity;          /**< h / mean_exit_time: layer renewal rate, m/s */
    double wear_velocity_stderr;   /**< its standard error (delta method), m/s */
    double paper_wear_velocity;    /**< v c (h/L)^2 for the same inputs, m/s */
    double prefactor;              /**< wear_velocity / paper_wear_velocity, 1 */
    double prefactor_stderr;       /**< its standard error, 1 */
} qf_wear_mc_result;

/** sizeof(qf_wear_mc_result) as compiled into the library. */
QF_API size_t qf_wear_mc_result_size(void);

/**
 * Runs `particles` walkers at the config's inputs: lattice spacing h, one jump of +-h (1D)
 * or to one of the 4 neighbours (2D) every h/v of contact time, made with probability c per
 * jump time (the real-contact fraction; the waiting times are negative-binomial). The zone
 * is [0, L] (1D) or [0, L]^2 (2D) with absorbing edges; each particle that leaves counts as
 * wear and a new one is seeded (mc_start). Stores the exit times for
 * qf_wear_mc_exit_times(). Returns ::QF_ERR_NOT_SUPPORTED when the expected work
 * particles * M^2 / 4 jumps (0.3 M^2 in 2D) exceeds max_particle_steps, or M > 1e9.
 */
QF_API qf_status qf_wear_monte_carlo(qf_wear *wear, qf_wear_mc_result *result);

/**
 * The result of the last Monte Carlo run on this handle (with model = montecarlo: the run
 * made at creation, whose prefactor the estimate uses). ::QF_ERR_INVALID_ARGUMENT if no run
 * has been made. Set result->struct_size first.
 */
QF_API qf_status qf_wear_mc_result_get(const qf_wear *wear, qf_wear_mc_result *result);

/**
 * Copies the exit times (s, out-of-contact waits included) of the last Monte Carlo run into
 * `buffer`; with `buffer` NULL only `*count` is set.
 */
QF_API qf_status qf_wear_mc_exit_times(const qf_wear *wear, double *buffer, size_t capacity,
                                       size_t *count);

/**
 * Free random walk (no edges, every jump in contact) of `walkers` particles over `jumps`
 * jumps of length h at one per h/v: mean square displacement (m^2) at t = jumps h/v and its
 * standard error. The law is MSD = h v t (1D and 2D).
 */
QF_API qf_status qf_wear_mc_msd(qf_wear *wear, uint64_t jumps, uint64_t walkers, double *msd,
                                double *msd_stderr);

/* ---------------------------------------------------------------------------------------- */
/* Engine duty cycle                                                                         */
/* ---------------------------------------------------------------------------------------- */

/**
 * Replaces the built-in gas-pressure trace by a host table: crank angle (rad, strictly
 * increasing, first 0, last the cycle length 4*pi or 2*pi) and gas pressure behind the ring
 * (Pa, finite, >= 0), at least 2 points, interpolated linearly (gsl_interp). `count` 0 and
 * NULL arrays restore the built-in trace. On error the old trace stays.
 */
QF_API qf_status qf_wear_set_pressure_table(qf_wear *wear, const double *crank_angle,
                                            const double *gas_pressure, size_t count);

/**
 * Reads a gas-pressure table from text into the handle (then as qf_wear_set_pressure_table).
 * The format: lines of two fields, crank angle in degrees from firing TDC and gas pressure
 * behind the ring in Pa, separated by one ',' or one ';' (blanks around it allowed) or by
 * blanks alone; blank lines and lines starting with '#' are skipped at any length; the first
 * other line may be a header whose first field is not a number. At least 2 and at most
 * 1 000 000 rows, every field a whole finite number, angles strictly increasing from 0 to the
 * cycle length (720 or 360 deg). Anything else (an empty, header-only or binary text, a third
 * field, a control byte) is ::QF_ERR_FORMAT with the line and field; the old trace stays.
 */
QF_API qf_status qf_wear_parse_pressure_table(qf_wear *wear, const char *text, size_t size);

/**
 * qf_wear_parse_pressure_table() on the contents of the file `path` (::QF_ERR_IO if it cannot
 * be read; a file over 64 MiB or with a NUL byte is refused as soon as that is seen).
 */
QF_API qf_status qf_wear_read_pressure_table(qf_wear *wear, const char *path);

/** The state of the ring at one crank angle. */
typedef struct qf_wear_engine_point {
    size_t struct_size;       /**< caller sets sizeof(qf_wear_engine_point) */
    double crank_angle;       /**< A, rad (0 = firing TDC) */
    double position;          /**< distance of the ring from its TDC position, m */
    double velocity;          /**< piston velocity dx/dt, m/s */
    double gas_pressure;      /**< gas pressure behind the ring, Pa */
    double pressure;          /**< ring-liner pressure ring_pressure + gas_pressure, Pa */
    double contact_fraction;  /**< P/sigma_y (or the host's value), 1 */
    double boundary_fraction; /**< solid-contact share at this speed, 1 */
    double layer_depth;       /**< h at this speed, m */
    double ring_wear_velocity; /**< thickness loss rate of the ring face, m/s */
} qf_wear_engine_point;

/** sizeof(qf_wear_engine_point) as compiled into the library. */
QF_API size_t qf_wear_engine_point_size(void);

/** The ring's state at crank angle `crank_angle` (rad, any finite value). */
QF_API qf_status qf_wear_engine_at(qf_wear *wear, double crank_angle,
                                   qf_wear_engine_point *point);

/** Result of the engine duty-cycle integral (all SI, plus the nm/h figure). */
typedef struct qf_wear_engine_result {
    size_t struct_size;               /**< caller sets sizeof(qf_wear_engine_result) */
    double crank_radius;              /**< r = S/2, m */
    double rod_ratio;                 /**< lambda = r/l, 1 */
    double revolutions_per_second;    /**< n, 1/s */
    double mean_piston_speed;         /**< c_m = 2 S n, m/s */
    double max_piston_speed;          /**< max |v| over the cycle, m/s */
    double max_speed_angle;           /**< crank angle of that maximum in (0, pi), rad */
    double mean_pressure;             /**< time average of the ring-liner pressure, Pa */
    double mean_ring_wear_velocity;   /**< time average of the ring-face wear rate, m/s */
    double mid_stroke_wear_per_pass;  /**< liner loss per pass at mid stroke, m */
    double mean_liner_wear_velocity;  /**< liner wear rate averaged over the swept band, m/s */
    double mean_liner_wear_nm_per_hour; /**< the same in nm/h */
    double max_liner_wear_velocity;   /**< maximum of the profile, m/s */
    double max_wear_position;         /**< where that maximum lies (0 = ring at TDC), m */
    double reversal_wear_velocity_tdc; /**< profile maximum within b of the TDC position, m/s */
    double reversal_wear_velocity_bdc; /**< profile maximum within b of the BDC position, m/s */
    double mid_stroke_wear_velocity;  /**< profile at mid stroke S/2, m/s */
    uint64_t profile_points;          /**< points of the profile (qf_wear_engine_profile) */
} qf_wear_engine_result;

/** sizeof(qf_wear_engine_result) as compiled into the library. */
QF_API size_t qf_wear_engine_result_size(void);

/**
 * Integrates the configured duty cycle over one cycle: the ring face wears at
 * v_wear(A) = |v| phi(|v|) c(P) (h/b)^2 with L = b = ring_width; a point y of the liner wears
 * at that rate while the ring face covers it, so per pass it loses phi c h^2 / b
 * (docs/physics-wear.md §6) and the profile is that integral per second. phi = boundary_fraction +
 * (1 - boundary_fraction) exp(-|v|/film_velocity) models the film collapse at the reversals.
 */
QF_API qf_status qf_wear_engine(qf_wear *wear, qf_wear_engine_result *result);

/**
 * Copies the liner wear profile of the last qf_wear_engine call: position y along the liner
 * (m, 0 = ring centre at TDC, from -b/2 to S + b/2) and wear velocity (m/s). Either array may
 * be NULL; with both NULL only `*count` is set.
 */
QF_API qf_status qf_wear_engine_profile(const qf_wear *wear, double *position,
                                        double *wear_velocity, size_t capacity,
                                        size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* QUASIFLUID_QF_WEAR_H */
