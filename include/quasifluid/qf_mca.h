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
    QF_MCA_PLASTICITY_PAIR = 2           /**< "pair": the pair-level response (refused: not
                                          *   implemented yet) */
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
    double elastic_limit;      /**< sigma_y1, Pa (used by part 2) */
    double yield_stress;       /**< sigma_y2, Pa (used by part 2) */
    double yield_strain;       /**< eps_y2, 1 (used by part 2) */
    double ultimate_strength;  /**< sigma_0, Pa (used by part 2) */
    double breaking_strain;    /**< eps_c, 1 (used by part 2) */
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
    int64_t pair_switching;    /**< 1: linked/unlinked switching (part 2; 1 is refused now) */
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
    QF_MCA_PAIRS = 7,      /**< per linked pair: i, j, sigma_n (Pa), tau (Pa), u_t (m); 5 each */
    /** x-averaged vx in bins one row high (bin b: current y within half a row pitch of
     *  b*pitch, periodic y wrapped), m/s; `rows` values, NaN for an empty bin */
    QF_MCA_VELOCITY_PROFILE = 8,
    /** equivalent (von Mises) plastic strain per automaton, 1 (0 without plasticity) */
    QF_MCA_PLASTIC_STRAIN = 9,
    /** out-of-plane stress sigma_zz = lambda theta - 2G eps_p,zz per automaton (plane
     *  strain), Pa */
    QF_MCA_STRESS_ZZ = 10
} qf_mca_array;

/**
 * Copies an array into `buffer` (capacity in doubles). With `buffer` NULL only `*count` (the
 * needed length) is set; a too small buffer gives ::QF_ERR_BUFFER_TOO_SMALL.
 */
QF_API qf_status qf_mca_copy_array(const qf_mca *mca, int which, double *buffer,
                                   size_t capacity, size_t *count);

/** Block-averaged homogenised stress (sxx, syy, sxy) over the mobile automata, Pa. */
QF_API qf_status qf_mca_mean_stress(const qf_mca *mca, double stress[3]);

/** Energies and momentum of the domain (absolute, not per area). */
typedef struct qf_mca_energy {
    size_t struct_size; /**< caller sets sizeof(qf_mca_energy) */
    double kinetic;     /**< translational + rotational kinetic energy, J */
    double elastic;     /**< elastic energy of the pairs, J */
    double momentum_x;  /**< total linear momentum, kg m/s */
    double momentum_y;  /**< total linear momentum, kg m/s */
} qf_mca_energy;

/** Copies the energies (set energy->struct_size first). */
QF_API qf_status qf_mca_energy_get(const qf_mca *mca, qf_mca_energy *energy);

/** Work counters. */
typedef struct qf_mca_stats {
    size_t struct_size;         /**< caller sets sizeof(qf_mca_stats) */
    uint64_t steps;             /**< steps taken */
    uint64_t neighbour_rebuilds; /**< rebuilds of the unlinked-contact candidate lists */
    uint64_t automata;          /**< automata in the domain */
    uint64_t linked_pairs;      /**< linked pairs */
    uint64_t candidate_pairs;   /**< unlinked pairs within cut-off + skin at the last rebuild */
    uint64_t contacts;          /**< unlinked pairs in contact at the last force evaluation */
    double dt;                  /**< time step, s */
    double stable_dt;           /**< stability limit, min(elastic, viscous), s */
} qf_mca_stats;

/** Copies the work counters (set stats->struct_size first). */
QF_API qf_status qf_mca_stats_get(const qf_mca *mca, qf_mca_stats *stats);
/** sizeof(qf_mca_stats) as compiled into the library. */
QF_API size_t qf_mca_stats_size(void);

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
