/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file qf_mca.h
 * @brief The 2-D Movable Cellular Automata (MCA) domain of Popov & Psakhie (2006), §2.
 *
 * Part 1: the elastic medium. Monodisperse automata of diameter d in hexagonal packing (rows
 * parallel to x, row pitch d*sqrt(3)/2, odd rows shifted by d/2), out-of-plane thickness t_z,
 * mass m = rho*(sqrt(3)/2)*d^2*t_z, moment of inertia J = m*d^2/8. Linked pairs carry the
 * many-body elastic law (docs/mca.md):
 *
 *     sigma_n = 2G eps_ij + lambda (theta_i + theta_j)/2,  theta_i = (2/N_i) sum_j eps_ij
 *     tau     = 2G u_t / r0,   u_t = integral of v_t dt,
 *     v_t     = (V_j - V_i).t - (q_ij w_i + q_ji w_j)
 *
 * with force S*(sigma_n n + tau t) on i (S = t_z d/sqrt(3)) and torques q*tau*S on both.
 * Unlinked contacting pairs repel in compression only and, with `viscous_forces`, feel
 * eta*(S/r)*(relative contact-point velocity). Velocity Verlet, cell lists with a Verlet
 * skin. Boundaries: `friction` (fixed bottom row, rigid top row driven at `velocity` in x and
 * free in y as one body under the normal force pressure*L_x*t_z, periodic in x) or `periodic`
 * (periodic in x and y, for elastic checks).
 *
 * A handle is used by one thread at a time; distinct handles are independent.
 */
#ifndef QUASIFLUID_QF_MCA_H
#define QUASIFLUID_QF_MCA_H

#include "qf_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque handle of an MCA domain. */
typedef struct qf_mca qf_mca;

/** Boundary conditions ("boundary"). */
typedef enum qf_mca_boundary {
    QF_MCA_BOUNDARY_FRICTION = 0, /**< "friction": Fig. 1 of the paper, periodic in x */
    QF_MCA_BOUNDARY_PERIODIC = 1  /**< "periodic": periodic in x and y (rows must be even) */
} qf_mca_boundary;

/** What an automaton belongs to (`body_id`, docs/physics-mca.md §5). */
typedef enum qf_mca_body {
    QF_MCA_BODY_TOP = 0,   /**< rigid top row (friction boundary) */
    QF_MCA_BODY_UPPER = 1, /**< upper body (all automata of the periodic boundary) */
    QF_MCA_BODY_LOWER = 2, /**< lower body */
    QF_MCA_BODY_BASE = 3   /**< fixed bottom row */
} qf_mca_body;

/** Material response of the automata ("plasticity"). */
typedef enum qf_mca_plasticity {
    QF_MCA_PLASTICITY_NONE = 0,          /**< "none": elastic automata */
    QF_MCA_PLASTICITY_RADIAL_RETURN = 1, /**< "radial_return": von Mises plasticity of each
                                          *   automaton's averaged stress, hardening curve from
                                          *   elastic_limit, yield_stress, yield_strain,
                                          *   ultimate_strength, breaking_strain */
    QF_MCA_PLASTICITY_PAIR = 2           /**< "pair": each linked pair a bar of the material
                                          *   whose elastic strain times E follows the same
                                          *   uniaxial curve, with its own plastic strain;
                                          *   the pair's shear stays elastic */
} qf_mca_plasticity;

/**
 * Configuration of an MCA domain. Fill with qf_mca_config_init() and change by name with
 * qf_mca_config_set() / qf_mca_config_set_string(); qf_mca_param_info() documents every field
 * with unit and bounds. All fields are 8 bytes wide.
 */
typedef struct qf_mca_config {
    size_t struct_size;        /**< sizeof(qf_mca_config) as the caller knows it */
    double youngs_modulus;     /**< E, Pa */
    double poisson_ratio;      /**< nu, 1 */
    double density;            /**< rho, kg/m^3 */
    double elastic_limit;      /**< sigma_y1, Pa (plasticity) */
    double yield_stress;       /**< sigma_y2, Pa (plasticity) */
    double yield_strain;       /**< eps_y2, 1 (plasticity) */
    double ultimate_strength;  /**< sigma_0, Pa (plasticity, pair switching) */
    double breaking_strain;    /**< eps_c, 1 (plasticity, pair switching) */
    double viscosity;          /**< eta, Pa*s */
    double diameter;           /**< d, m */
    int64_t columns;           /**< automata per row */
    int64_t rows;              /**< rows of automata */
    double thickness;          /**< t_z, m; NaN = diameter */
    double velocity;           /**< V0 of the top row, m/s */
    double ramp_time;          /**< linear ramp of V0 from 0, s */
    double pressure;           /**< P, Pa */
    double dt;                 /**< time step, s; NaN = automatic */
    int64_t boundary;          /**< a ::qf_mca_boundary */
    int64_t viscous_forces;    /**< 1: viscous forces between unlinked contacting pairs */
    int64_t rotation;          /**< 1: rotational degrees of freedom and torques */
    int64_t pair_switching;    /**< 1: linked pairs break and unlinked pairs weld */
    double top_mass_factor;    /**< mass of the rigid top as a multiple of one row's mass */
    int64_t seed;              /**< seed of the handle's random number generator */
    double skin;               /**< Verlet skin of the neighbour lists, m; NaN = 0.1 d */
    double velocity_noise;     /**< amplitude of uniform random initial velocities, m/s */
    double length;             /**< L_x, m; NaN = columns x d; given: sets columns */
    double height;             /**< L_y, m; NaN = rows x row pitch; given: sets rows */
    char last_error[QF_ERROR_MESSAGE_SIZE]; /**< message of the last failed config call */
    /* Appended after the first release's fields (older callers pass a smaller struct_size
     * and get the defaults of these). */
    int64_t plasticity; /**< a ::qf_mca_plasticity (default none) */
    double weld_overlap; /**< welding overlap h_w as a fraction of r0 (pair_switching), 1 */
    double weld_stress;  /**< welding compressive normal stress sigma_w, Pa; NaN = elastic_limit */
    /* The rough interface of the friction set-up (appended; 0 = the flat interface). */
    double roughness;         /**< rms height of each facing surface in units of d; 0 = flat */
    double roughness_hurst;   /**< Hurst exponent H of the two surfaces */
    int64_t roughness_seed;   /**< seed of the surfaces' generator (independent of `seed`) */
    /* The absorbing band above the base (appended; 0 rows = none, no cost). */
    int64_t absorbing_rows; /**< damped rows of the lower body above the base; 0 = none */
    double absorbing_rate;  /**< damping rate at the base, 1/s; NaN = 2 c_p/(band height) */
} qf_mca_config;

/** Fills `cfg` (of `size` bytes, the caller's sizeof) with the defaults. */
QF_API qf_status qf_mca_config_init_sized(qf_mca_config *cfg, size_t size);

/** Fills `cfg` with the defaults (inline: records the caller's struct size). */
static inline qf_status qf_mca_config_init(qf_mca_config *cfg)
{
    return qf_mca_config_init_sized(cfg, sizeof *cfg);
}

/** sizeof(qf_mca_config) as compiled into the library. */
QF_API size_t qf_mca_config_size(void);
/** Number of rows of the MCA parameter table. */
QF_API size_t qf_mca_param_count(void);
/** Row `index` of the parameter table (set info->struct_size first). */
QF_API qf_status qf_mca_param_info(size_t index, qf_param_info *info);
/** Index of the parameter called `name`. */
QF_API qf_status qf_mca_param_find(const char *name, size_t *index);
/** Sets a real or integer parameter by name; on error nothing changes (see last_error). */
QF_API qf_status qf_mca_config_set(qf_mca_config *cfg, const char *name, double value);
/** Reads a parameter by name (a choice reads as the index of its value). */
QF_API qf_status qf_mca_config_get(const qf_mca_config *cfg, const char *name, double *value);
/** Sets any parameter from text (a choice by name, a number by its decimal form). */
QF_API qf_status qf_mca_config_set_string(qf_mca_config *cfg, const char *name,
                                          const char *value);
/** Writes a parameter as text into `buffer` of `size` bytes. */
QF_API qf_status qf_mca_config_get_string(const qf_mca_config *cfg, const char *name,
                                          char *buffer, size_t size);
/** Checks every field and the combinations (and the time step against its limit). */
QF_API qf_status qf_mca_config_validate(qf_mca_config *cfg);
/** Message of the last failed call on this config ("" if none). */
QF_API const char *qf_mca_config_last_error(const qf_mca_config *cfg);

/**
 * Strength-grade preset of the paper's Table 1: sets yield_stress = sigma_y2,
 * elastic_limit = 0.6375 sigma_y2 and ultimate_strength = 1.15 sigma_y2 (the table's fixed
 * ratios; its grades are sigma_y2 = 80, 160, ..., 480 MPa). `sigma_y2` in Pa, finite, > 0.
 */
QF_API qf_status qf_mca_config_set_strength_grade(qf_mca_config *cfg, double sigma_y2);

/**
 * Named friction scene (docs/mca-scene.md), set on top of the current values:
 * "fig2", the paper's Fig. 2 case (480 MPa grade, sigma_0 = 552 MPa, P = 382.5 MPa,
 * V0 = 5 m/s, d = 2.5 nm, 64 x 48 automata); "soft" (80 MPa grade, sigma_0 = 92 MPa,
 * P = 60 MPa, V0 = 10 m/s, d = 10 nm, 32 x 40 automata). Both: roughness 0.8 d, H = 0.8, a
 * 1 ns ramp, radial-return plasticity, 4 absorbing rows. An unknown name gives
 * ::QF_ERR_INVALID_ARGUMENT naming the presets; on any error nothing changes.
 */
QF_API qf_status qf_mca_config_set_preset(qf_mca_config *cfg, const char *name);

/**
 * Stability limits of velocity Verlet for this config, s: `elastic` = 2/omega_max of the
 * periodic hexagonal lattice (largest eigenfrequency of its stiffness, rotations included
 * when enabled); `viscous` = 0.25 rho d^2/eta (docs/physics-mca.md §6; +Inf without viscous
 * forces). Either pointer may be NULL.
 */
QF_API qf_status qf_mca_stable_dt(const qf_mca_config *cfg, double *elastic, double *viscous);

/** Creates a domain; on failure `*mca` is NULL and the reason goes to `message`. */
QF_API qf_status qf_mca_create(const qf_mca_config *cfg, qf_mca **mca, char *message,
                               size_t message_size);
/** Frees the domain; NULL is ignored. */
QF_API void qf_mca_destroy(qf_mca *mca);
/** Message of the last failure on this handle ("" if none). */
QF_API const char *qf_mca_last_error(const qf_mca *mca);
/** Copies the effective configuration (automatic values resolved) into `cfg`. */
QF_API qf_status qf_mca_get_config(const qf_mca *mca, qf_mca_config *cfg);

/** Registers the drive callback (may change velocity and pressure before every step). */
QF_API qf_status qf_mca_set_drive(qf_mca *mca, qf_drive_fn fn, void *user);
/** Registers the observe callback, called after every `every_n_steps` steps (>= 1). */
QF_API qf_status qf_mca_set_observer(qf_mca *mca, qf_observe_fn fn, void *user,
                                     uint64_t every_n_steps);

/**
 * Takes `n` steps of dt. A non-finite state gives ::QF_ERR_UNSTABLE and an automaton leaving
 * the domain through a non-periodic side ::QF_ERR_LOST, both naming the step and the
 * automaton; the state of the start of the call is then restored. The result does not depend
 * on how the steps are split into calls: one call of n steps and n calls of one give the same
 * bits (a long call runs several steps per pass over the domain where no callback needs the
 * state in between, which is faster on domains larger than the cache).
 */
QF_API qf_status qf_mca_step(qf_mca *mca, uint64_t n);
/** Integrates over `duration` seconds (the last step is shortened to land exactly). */
QF_API qf_status qf_mca_advance(qf_mca *mca, double duration);

/**
 * Deforms a `periodic` block affinely by the normal strains exx, eyy (positions, box lengths
 * and the pair tangential displacements t.(eps.r) the deformation implies), as a quasi-static
 * loading step; velocities are unchanged. ::QF_ERR_NOT_SUPPORTED for the friction boundary.
 */
QF_API qf_status qf_mca_apply_strain(qf_mca *mca, double exx, double eyy);

/** The paths of a quasi-static loading increment of a `periodic` block (qf_mca_load_increment). */
typedef enum qf_mca_load_path {
    /** Uniaxial stress in the plane (sigma_yy = 0, sigma_zz from plane strain): the block is
     *  stretched by 1 + strain in x, then its lateral strain is corrected by affine increments
     *  in y (secant iteration, at most 40) until |sigma_yy| <= 1e-7 of the largest of
     *  |sigma_xx|, |sigma_xy|, |sigma_zz| plus 1e-12 (lambda + 2G), the round-off of the
     *  positions. */
    QF_MCA_LOAD_UNIAXIAL = 0,
    /** Pure shear, area kept: stretches 1 + strain in x and 1/(1 + strain) in y, the shear of
     *  the planes at 45 degrees to the axes. */
    QF_MCA_LOAD_PURE_SHEAR = 1
} qf_mca_load_path;

/**
 * The homogenised state of a `periodic` block under quasi-static loading. The stress is the
 * Love-Weber sum of the pair forces of the automata over the volume their contact faces
 * enclose (the stress their radial return acts on, docs/mca-plasticity.md; an automaton
 * without linked pairs counts with its cell's volume). qf_mca_mean_stress divides by the
 * undeformed cell's volume instead: the two differ by the stretch of the pairs (at a uniaxial
 * strain of 1.5 %: 0.4 % in the elastic block, 0.08 % in plastic flow, which keeps the volume).
 */
typedef struct qf_mca_load_state {
    size_t struct_size;      /**< caller sets sizeof(qf_mca_load_state) */
    double strain_xx;        /**< L_x/L_x0 - 1 of the block, 1 */
    double strain_yy;        /**< L_y/L_y0 - 1 of the block, 1 */
    double stress_xx;        /**< Pa */
    double stress_yy;        /**< Pa */
    double stress_xy;        /**< Pa */
    double stress_zz;        /**< out-of-plane stress of plane strain, volume mean, Pa */
    double von_mises_stress; /**< von Mises intensity of the four components above, Pa */
    double equivalent_plastic_strain; /**< volume mean of eps_p (0 without plasticity), 1 */
} qf_mca_load_state;

/**
 * One quasi-static loading increment of a `periodic` block along `path` (a
 * ::qf_mca_load_path): `strain` is the relative stretch of the increment in x, finite with
 * magnitude <= 0.1 (negative unloads). Built from qf_mca_apply_strain, so with plasticity the
 * automata return to their yield surfaces after each affine part. The block stays homogeneous
 * (every automaton of the perfect packing alike, no forces), so no steps are needed.
 * ::QF_ERR_NOT_SUPPORTED for the friction boundary, ::QF_ERR_INVALID_ARGUMENT for an unknown
 * path, ::QF_ERR_OUT_OF_RANGE for a bad strain (nothing changed then); ::QF_ERR_SOLVER when
 * sigma_yy does not converge (the block keeps its last correction).
 */
QF_API qf_status qf_mca_load_increment(qf_mca *mca, int path, double strain);
/** Copies the homogenised loading state (set state->struct_size first). */
QF_API qf_status qf_mca_load_state_get(const qf_mca *mca, qf_mca_load_state *state);
/** sizeof(qf_mca_load_state) as compiled into the library. */
QF_API size_t qf_mca_load_state_size(void);

/** Pull form of the observation (set obs->struct_size first). */
QF_API qf_status qf_mca_observe(const qf_mca *mca, qf_observation *obs);

/** Arrays that can be copied out with qf_mca_copy_array(). */
typedef enum qf_mca_array {
    QF_MCA_POSITIONS = 0,  /**< x0, y0, x1, y1, ... (unwrapped), m; 2 per automaton */
    QF_MCA_VELOCITIES = 1, /**< vx, vy per automaton, m/s; 2 per automaton */
    QF_MCA_ANGLES = 2,     /**< rotation angle per automaton, rad */
    QF_MCA_OMEGAS = 3,     /**< angular velocity per automaton, rad/s */
    QF_MCA_STRESS = 4,     /**< homogenised sxx, syy, sxy per automaton, Pa; 3 each */
    QF_MCA_BODY_IDS = 5,   /**< ::qf_mca_body per automaton */
    QF_MCA_ORIGIN_ROWS = 6, /**< initial row index per automaton */
    /** per pair of the initial lattice: i, j, sigma_n (Pa), tau (Pa), u_t (m); 5 each. With
     *  pair_switching the broken ones are listed too (their contact stresses); welded
     *  neighbour-search pairs are not (the break and weld counters count them) */
    QF_MCA_PAIRS = 7,
    /** x-averaged vx in bins one row high (bin b: current y within half a row pitch of
     *  b*pitch, periodic y wrapped), m/s; `rows` values, NaN for an empty bin */
    QF_MCA_VELOCITY_PROFILE = 8,
    /** equivalent (von Mises) plastic strain per automaton, 1 (0 without plasticity); with
     *  plasticity = pair the mean accumulated plastic strain of the automaton's linked pairs */
    QF_MCA_PLASTIC_STRAIN = 9,
    /** out-of-plane stress sigma_zz = lambda theta - 2G eps_p,zz per automaton (plane
     *  strain), Pa */
    QF_MCA_STRESS_ZZ = 10,
    /** break events (linked -> unlinked) of the pairs of each automaton since creation
     *  (pair_switching; 0 without) */
    QF_MCA_PAIR_BREAKS = 11,
    /** weld events (unlinked -> linked) of the pairs of each automaton since creation */
    QF_MCA_PAIR_WELDS = 12
} qf_mca_array;

/**
 * Copies an array into `buffer` (capacity in doubles). With `buffer` NULL only `*count` (the
 * needed length) is set; a too small buffer gives ::QF_ERR_BUFFER_TOO_SMALL.
 */
QF_API qf_status qf_mca_copy_array(const qf_mca *mca, int which, double *buffer,
                                   size_t capacity, size_t *count);

/**
 * Sets the state of all automata from the host: `which` is ::QF_MCA_POSITIONS or
 * ::QF_MCA_VELOCITIES (2 values per automaton), ::QF_MCA_ANGLES or ::QF_MCA_OMEGAS (1 each),
 * in the layout qf_mca_copy_array() gives; `count` must be that length. The values must be
 * finite; the entries of the rigid rows (the driven top and the fixed base of the friction
 * set-up) must hold the values the domain has for them now; a free automaton's y must lie in
 * the range the step keeps (two diameters beyond the base and the top), its speed within
 * d/(2 dt) per component, its spin within 1/dt; without rotation angles and spins stay 0; no
 * linked pair may be strained beyond 0.5. A refused call (::QF_ERR_INVALID_ARGUMENT,
 * ::QF_ERR_OUT_OF_RANGE, naming the array, the index, the value and the bound) changes
 * nothing. After a set the contact list is rebuilt if the skin test asks for it, the forces,
 * torques and pair strains are those of the set state, and the energy ledger's start energy
 * moves with the set so that its residual stays; time, step, the pairs' history (u_t follows
 * the pairs' turn to the new positions), plastic strains and counters go on
 * (docs/checkpoint.md).
 */
QF_API qf_status qf_mca_set_array(qf_mca *mca, int which, const double *values, size_t count);

/** Block-averaged homogenised stress (sxx, syy, sxy) over the mobile automata, Pa. */
QF_API qf_status qf_mca_mean_stress(const qf_mca *mca, double stress[3]);

/**
 * Energies and momentum of the domain (absolute, not per area) and its energy ledger since
 * creation (docs/physics-mca.md, "Energy ledger"): what the loading put in, what was
 * dissipated, and the residual
 *
 *     residual = input_work - (kinetic + elastic - start_energy) - dissipated_energy,
 *
 * zero for an exact balance. The kinetic energy counts the free automata and the rigid top's
 * motion in y; the top's prescribed motion in x is the drive, not kinetic energy.
 */
typedef struct qf_mca_energy {
    size_t struct_size; /**< caller sets sizeof(qf_mca_energy) */
    double kinetic;     /**< translational + rotational kinetic energy, J */
    double elastic;     /**< elastic energy of the pairs, J */
    double momentum_x;  /**< total linear momentum, kg m/s */
    double momentum_y;  /**< total linear momentum, kg m/s */
    /* Appended after the first release's fields (older callers pass a smaller struct_size). */
    double input_work;  /**< drive_work + normal_work + strain_work, J */
    double drive_work;  /**< work of the top row's prescribed motion in x on the bodies, the
                         *   trapezoidal sum of -F_x,top dx over the steps, J */
    double normal_work; /**< work of the normal load on the top, sum of -F_N dy_top, J */
    double strain_work; /**< work of the strains applied by qf_mca_apply_strain: the pairs'
                         *   virial integrated along each affine path (trapezoidal rule), J */
    double dissipated_energy;   /**< viscous_dissipation + plastic_work + released_energy +
                                 *   absorbed_energy, J */
    double viscous_dissipation; /**< work taken out by the viscous forces of the touching
                                 *   unlinked pairs: each force's power at the velocities of
                                 *   the two half kicks it acts in, times dt/2, J */
    double plastic_work;    /**< the drop of stored elastic energy at every radial return, J */
    double released_energy; /**< elastic energy released by breaking bonds, J (0 without
                             *   pair switching) */
    double start_energy;    /**< kinetic + elastic at creation, J */
    double residual;        /**< the ledger's residual (above), J */
    double absorbed_energy; /**< kinetic energy taken out by the absorbing band above the base
                             *   (absorbing_rows), part of dissipated_energy, J */
} qf_mca_energy;

/** Copies the energies and the ledger (set energy->struct_size first). */
QF_API qf_status qf_mca_energy_get(const qf_mca *mca, qf_mca_energy *energy);

/** Work counters. */
typedef struct qf_mca_stats {
    size_t struct_size;         /**< caller sets sizeof(qf_mca_stats) */
    uint64_t steps;             /**< steps taken */
    uint64_t neighbour_rebuilds; /**< rebuilds of the unlinked-contact candidate lists */
    uint64_t automata;          /**< automata in the domain */
    uint64_t linked_pairs;      /**< pairs linked now (fixed without pair_switching) */
    uint64_t candidate_pairs;   /**< unlinked pairs within cut-off + skin at the last rebuild */
    uint64_t contacts;          /**< unlinked pairs in contact at the last force evaluation */
    double dt;                  /**< time step, s */
    double stable_dt;           /**< stability limit, min(elastic, viscous), s */
    /* Appended after the first release's fields. */
    uint64_t pair_breaks;       /**< break events since creation (pair_switching) */
    uint64_t pair_welds;        /**< weld events since creation (pair_switching) */
} qf_mca_stats;

/** Copies the work counters (set stats->struct_size first). */
QF_API qf_status qf_mca_stats_get(const qf_mca *mca, qf_mca_stats *stats);
/** sizeof(qf_mca_stats) as compiled into the library. */
QF_API size_t qf_mca_stats_size(void);

/* ---------------------------------------------------------------------------------------- */
/* Readouts of the friction layer (docs/mca-readouts.md)                                      */
/* ---------------------------------------------------------------------------------------- */

/**
 * Opens the readout window of a `friction` domain: from now on the domain is sampled after
 * every step whose number is a multiple of `every_n_steps` (>= 1), as the steps are taken.
 * Each sample adds the friction coefficient, the shear stress at the top, the normal stress
 * and the sliding velocity to their time series, and the automata to the profiles (in bins
 * one row high, averaged over x and over the samples). A window already open is discarded
 * and a new one begins. The window is not part of a checkpoint or a clone. A stepping call
 * that fails and restores its starting state (::QF_ERR_UNSTABLE, ::QF_ERR_LOST,
 * ::QF_ERR_OUT_OF_MEMORY) discards the samples of the window (their states are undone).
 * ::QF_ERR_NOT_SUPPORTED for the periodic boundary, ::QF_ERR_INVALID_ARGUMENT for 0,
 * ::QF_ERR_BUSY from a callback.
 */
QF_API qf_status qf_mca_readouts_start(qf_mca *mca, uint64_t every_n_steps);
/** Closes the readout window and frees it; the readouts then read as without one. */
QF_API qf_status qf_mca_readouts_stop(qf_mca *mca);

/**
 * The steady readouts of the window. The start of the steady state is found on the friction
 * coefficient's series from the end of the velocity ramp on, by MSER-5 (it must lie in the
 * first half of that series); the means and their block-averaged errors are over the samples
 * from there on, the profiles and the layer thicknesses over the samples from `profile_from`
 * on (the first boundary of the profiles' accumulation at or after the steady start: they are
 * summed in up to 64 consecutive parts of equal length). Every value that cannot be had is
 * NaN and `reason` says why: no window, fewer than 50 samples (after the ramp), no steady
 * part in the first half of the series, a steady part too short for the block error, no layer
 * inside the velocity profile.
 */
typedef struct qf_mca_readouts {
    size_t struct_size;      /**< caller sets sizeof(qf_mca_readouts) */
    uint64_t every_n_steps;  /**< sampling interval in steps; 0 = no window */
    uint64_t samples;        /**< samples taken */
    uint64_t steady_samples; /**< samples of the steady part */
    double window_start;     /**< time of the first sample, s */
    double window_end;       /**< time of the last sample, s */
    int64_t steady;          /**< 1: a steady part was found */
    double steady_from;      /**< time at which the steady part starts, s */
    double profile_from;     /**< time from which the profiles are averaged, s */
    double friction_coefficient;       /**< mean of shear_stress/normal_stress, 1 */
    double friction_coefficient_error; /**< its standard error by block averaging, 1 */
    int64_t error_settled;   /**< 1: the block error reached its plateau; 0: the steady part
                              *   is too short for its correlation time and the error is a
                              *   lower bound */
    double shear_stress;       /**< mean shear stress transmitted to the top, Pa */
    double shear_stress_error; /**< its standard error by block averaging, Pa */
    double normal_stress;      /**< mean normal stress, Pa */
    double sliding_velocity;   /**< mean sliding velocity V0 of the top, m/s */
    double layer_depth;        /**< thickness between the heights where the mean velocity is
                                *   0.1 V0 and 0.9 V0, m */
    double layer_depth_integral; /**< integral thickness 6 Int u(1 - u) dy, u = v/V0, m */
    double layer_lower;        /**< height of the 0.1 V0 crossing above the base row, m */
    double layer_upper;        /**< height of the 0.9 V0 crossing, m */
    double eq1_layer_depth;    /**< eta V0/sigma_0 of eq. (1) (viscosity, the current drive
                                *   velocity, ultimate_strength), m */
    double break_rate;         /**< pair breaks per second in the profiles' window */
    double weld_rate;          /**< pair welds per second in the profiles' window */
    double current_friction_coefficient; /**< of the last sample, 1 */
    char reason[QF_ERROR_MESSAGE_SIZE]; /**< why values are NaN; "" when none is */
} qf_mca_readouts;

/** Copies the readouts (set readouts->struct_size first). Read-only: callable from callbacks. */
QF_API qf_status qf_mca_readouts_get(const qf_mca *mca, qf_mca_readouts *readouts);
/** sizeof(qf_mca_readouts) as compiled into the library. */
QF_API size_t qf_mca_readouts_size(void);

/** The profiles of the readout window (qf_mca_profile_copy): one value per bin one row high
 *  (bin b: current height within half a row pitch of b x pitch; `rows` bins) unless said; NaN
 *  where nothing was counted. */
typedef enum qf_mca_profile_kind {
    /** depth of the bin's centre below the mean height of the initial interface (between
     *  rows rows/2 - 1 and rows/2), m: positive in the lower body, negative in the upper */
    QF_MCA_PROFILE_DEPTH = 0,
    QF_MCA_PROFILE_VELOCITY = 1,       /**< mean v_x, m/s */
    QF_MCA_PROFILE_MIXING = 2,         /**< share of automata whose body of origin is not the
                                        *   bin's majority body at the start, 1 */
    QF_MCA_PROFILE_PLASTIC_STRAIN = 3, /**< mean equivalent plastic strain, 1 */
    QF_MCA_PROFILE_KINETIC_ENERGY = 4, /**< mean kinetic energy of one automaton, J */
    QF_MCA_PROFILE_BREAK_RATE = 5,     /**< pair breaks per second in the bin (each event
                                        *   half in the bin of each of its automata) */
    QF_MCA_PROFILE_WELD_RATE = 6,      /**< pair welds per second in the bin */
    QF_MCA_PROFILE_OCCUPANCY = 7,      /**< mean number of automata in the bin */
    /** per initial row (`rows` values): mean square vertical displacement, m^2 */
    QF_MCA_PROFILE_ROW_DISPLACEMENT = 8
} qf_mca_profile_kind;

/**
 * Copies a profile of the steady window into `buffer` (capacity in doubles), with the size
 * query of qf_mca_copy_array: `buffer` NULL sets only `*count`. Without a steady part every
 * value but the depths is NaN (qf_mca_readouts_get says why). ::QF_ERR_INVALID_ARGUMENT for
 * an unknown profile, ::QF_ERR_NOT_SUPPORTED without a window.
 */
QF_API qf_status qf_mca_profile_copy(const qf_mca *mca, int which, double *buffer,
                                     size_t capacity, size_t *count);

/**
 * Saves the domain's whole state (automata, pairs and contacts, the rigid top, the clock, the drive, the counters) into `buffer` as a checkpoint
 * (docs/checkpoint.md). `*size` is set to the bytes it needs; with `buffer` NULL nothing else
 * is done (the size query), with `capacity` below it ::QF_ERR_BUFFER_TOO_SMALL. Callbacks are
 * not saved.
 */
QF_API qf_status qf_mca_save(qf_mca *mca, void *buffer, size_t capacity, size_t *size);
/** Writes the checkpoint to `path` atomically (a temporary file beside it, flushed to disk and
 * renamed over it): a crash leaves the old file or the new one. ::QF_ERR_IO names the reason. */
QF_API qf_status qf_mca_save_file(qf_mca *mca, const char *path);
/**
 * Creates a domain from a checkpoint of `size` bytes; it continues bit for bit as the saved one
 * would. A checkpoint that is truncated, changed, of a newer format or of another model is
 * refused with ::QF_ERR_FORMAT and a message saying what is wrong; `*mca` is then NULL.
 */
QF_API qf_status qf_mca_load(const void *data, size_t size, qf_mca **mca, char *message,
                             size_t message_size);
/** qf_mca_load() from a file written by qf_mca_save_file() (::QF_ERR_IO when unreadable). */
QF_API qf_status qf_mca_load_file(const char *path, qf_mca **mca, char *message,
                                  size_t message_size);
/** An independent domain with the same config and state; no callbacks. */
QF_API qf_status qf_mca_clone(qf_mca *mca, qf_mca **clone, char *message, size_t message_size);

/** 64-bit hash of the dynamic state (time, step, positions, velocities, angles, pairs; with
 *  plasticity also the plastic strains of the automata and the pairs' plastic offsets). */
QF_API qf_status qf_mca_state_hash(const qf_mca *mca, uint64_t *hash);

#ifdef __cplusplus
}
#endif

#endif /* QUASIFLUID_QF_MCA_H */
