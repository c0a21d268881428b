/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file qf_common.h
 * @brief Conventions shared by every libquasifluid model: export macro, status codes,
 *        version, parameter introspection, the observation record and callback types.
 *
 * Units are SI throughout. Every fallible call returns a ::qf_status; the handle that failed
 * keeps a message naming the parameter, its value and the bound (`qf_<model>_last_error`).
 * The library never prints, never exits or aborts, and keeps no global mutable state.
 */
#ifndef QUASIFLUID_QF_COMMON_H
#define QUASIFLUID_QF_COMMON_H

#include <stddef.h>
#include <stdint.h>

#include "qf_version.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Marks every public declaration; everything else in the library is hidden. */
#if defined(QF_STATIC)
#define QF_API
#elif defined(QF_BUILDING_LIBRARY) && defined(__GNUC__)
#define QF_API __attribute__((visibility("default")))
#else
#define QF_API
#endif

/**
 * The status codes, one X-macro list: name, value (stable forever), description.
 * 0 is success, positive values are informational, negative values are errors.
 */
#define QF_STATUS_LIST(X)                                                                      \
    X(QF_OK, 0, "success")                                                                     \
    X(QF_STOPPED, 1, "stopped cleanly: a callback asked to stop")                              \
    X(QF_ERR_INVALID_ARGUMENT, -1, "invalid argument")                                         \
    X(QF_ERR_NULL_ARGUMENT, -2, "a required pointer argument is NULL")                         \
    X(QF_ERR_UNKNOWN_PARAMETER, -3, "unknown parameter name")                                  \
    X(QF_ERR_OUT_OF_RANGE, -4, "value outside the parameter's bounds")                         \
    X(QF_ERR_WRONG_TYPE, -5, "value of the wrong kind for this parameter")                     \
    X(QF_ERR_OUT_OF_MEMORY, -6, "out of memory")                                               \
    X(QF_ERR_UNSTABLE, -7, "numerically unstable: the state became non-finite")               \
    X(QF_ERR_STEP_TOO_LARGE, -8, "time step beyond the stability limit")                      \
    X(QF_ERR_SOLVER, -9, "the ODE solver failed")                                              \
    X(QF_ERR_BUSY, -10, "handle is busy: a step is running (mutating call from a callback)")   \
    X(QF_ERR_ABORTED, -11, "aborted: a callback returned a negative value")                    \
    X(QF_ERR_BUFFER_TOO_SMALL, -12, "caller's buffer is too small")                            \
    X(QF_ERR_IO, -13, "input/output error")                                                    \
    X(QF_ERR_FORMAT, -14, "malformed input")                                                   \
    X(QF_ERR_ABI_MISMATCH, -15, "struct size or ABI version mismatch")                         \
    X(QF_ERR_NOT_SUPPORTED, -16, "combination of options not supported")                      \
    X(QF_ERR_LOST, -17, "an element left the domain")

/** Status returned by every fallible call. */
typedef enum qf_status {
#define QF_STATUS_ENUM_(name, value, text) name = value,
    QF_STATUS_LIST(QF_STATUS_ENUM_)
#undef QF_STATUS_ENUM_
} qf_status;

/** Static description of a status ("success", "unknown parameter name", ...); never NULL. */
QF_API const char *qf_status_string(qf_status status);
/** The enumerator's name ("QF_ERR_OUT_OF_RANGE"), or NULL for a value not in the list. */
QF_API const char *qf_status_name(qf_status status);

/** Run-time version of the library, "MAJOR.MINOR.PATCH". */
QF_API const char *qf_version_string(void);
/** Run-time version as MAJOR*10000 + MINOR*100 + PATCH. */
QF_API int qf_version_number(void);
/** The ABI version (the shared library's soversion); bindings compare it with theirs. */
QF_API int qf_abi_version(void);

/** Capacity of every per-handle error message buffer, including the terminating NUL. */
#define QF_ERROR_MESSAGE_SIZE 320

/**
 * The most steps one stepping call takes: 2^42 (4.4e12). A call whose span or step count
 * needs more is refused with ::QF_ERR_OUT_OF_RANGE before it takes a step, and so is a step
 * dt below 2^-42 of the time the call ends at: the clock (a double, spaced at most 2^-52 t)
 * then keeps each step to 1/1024 of its length.
 */
#define QF_MAX_STEPS_PER_CALL 4398046511104ull

/* ---------------------------------------------------------------------------------------- */
/* Parameter introspection                                                                   */
/* ---------------------------------------------------------------------------------------- */

/** How a parameter's value is given. */
typedef enum qf_param_kind {
    QF_PARAM_REAL = 0,    /**< a real number in the stated SI unit */
    QF_PARAM_INTEGER = 1, /**< an integer (set and read as a double holding an integer) */
    QF_PARAM_CHOICE = 2   /**< one name out of a list (set with `_config_set_string`) */
} qf_param_kind;

/** Flags of a parameter (bitwise or). */
enum qf_param_flags {
    QF_PARAM_LOWER_INCLUSIVE = 1 << 0, /**< the value may equal the lower bound */
    QF_PARAM_UPPER_INCLUSIVE = 1 << 1, /**< the value may equal the upper bound */
    QF_PARAM_NAN_IS_AUTO = 1 << 2      /**< NaN selects the documented automatic value */
};

/**
 * One row of a model's parameter table. All strings are static; the record is a copy.
 * Set `struct_size = sizeof(qf_param_info)` before asking for a row.
 */
typedef struct qf_param_info {
    size_t struct_size;    /**< caller sets sizeof(qf_param_info) */
    const char *name;      /**< the parameter's name: config key, CLI `name=value`, scene key */
    const char *unit;      /**< SI unit ("m", "Pa*s/m", "1" for dimensionless, "" for choices) */
    const char *doc;       /**< one-line description */
    int kind;              /**< a ::qf_param_kind */
    int flags;             /**< ::qf_param_flags */
    double default_value;  /**< default (NaN for automatic; index of the default choice) */
    double lower;          /**< lower bound (-HUGE_VAL when none) */
    double upper;          /**< upper bound (HUGE_VAL when none) */
    const char *choices;   /**< for choices: the names separated by '|'; else NULL */
} qf_param_info;

/* ---------------------------------------------------------------------------------------- */
/* Observation and callbacks                                                                 */
/* ---------------------------------------------------------------------------------------- */

/**
 * What a model reports, shared by all models. NaN where the model cannot know a value.
 * Energies are per unit nominal contact area (J/m^2). Appended fields keep old binaries
 * working: the library writes only `struct_size` bytes of a caller's record.
 */
typedef struct qf_observation {
    size_t struct_size;          /**< sizeof(qf_observation) (set by the caller for pulls) */
    uint64_t step;               /**< steps taken since creation */
    double time;                 /**< model time, s */
    double sliding_velocity;     /**< imposed or resulting sliding velocity of the top, m/s */
    double normal_stress;        /**< normal pressure P, Pa */
    double shear_stress;         /**< shear stress at the top, averaged over the window, Pa */
    double friction_coefficient; /**< shear_stress / normal_stress, 1 */
    double layer_depth;          /**< depth of the sliding (quasi-fluid) layer, m */
    double wear_velocity;        /**< rate of loss of thickness, m/s */
    double worn_depth;           /**< accumulated worn depth, m */
    double kinetic_energy;       /**< J/m^2 */
    double potential_energy;     /**< elastic/interaction energy relative to the start, J/m^2 */
    double input_work;           /**< work done by the drive since the start, J/m^2 */
    double dissipated_energy;    /**< energy dissipated since the start, J/m^2 */
} qf_observation;

/**
 * Boundary conditions for the coming step, handed to a drive callback, which may change
 * them. Values a model does not use are ignored; the model validates what comes back.
 */
typedef struct qf_drive {
    size_t struct_size;  /**< sizeof(qf_drive) as the library knows it */
    uint64_t step;       /**< index of the coming step */
    double time;         /**< time at the start of the coming step, s */
    double velocity;     /**< sliding velocity of the top (before any ramp), m/s */
    double shear_stress; /**< applied shear stress in stress-driven mode (before ramp), Pa */
    double pressure;     /**< normal pressure, Pa */
    double layer_depth;  /**< depth of the sliding layer (surface transport D_s = h v/2), m */
} qf_drive;

/**
 * Drive callback: called before every step. Return 0 to continue, > 0 to stop cleanly
 * before the step (the stepping call returns ::QF_STOPPED), < 0 to abort (::QF_ERR_ABORTED).
 */
typedef int (*qf_drive_fn)(qf_drive *drive, void *user);

/**
 * Observe callback: called every N steps with a read-only observation that is valid only
 * during the call. Return values as for ::qf_drive_fn. The handle is locked during the
 * call: read-only functions work, mutating ones return ::QF_ERR_BUSY.
 */
typedef int (*qf_observe_fn)(const qf_observation *observation, void *user);

/** sizeof(qf_observation) as compiled into the library (for bindings' struct mirrors). */
QF_API size_t qf_observation_size(void);
/** sizeof(qf_drive) as compiled into the library. */
QF_API size_t qf_drive_size(void);
/** sizeof(qf_param_info) as compiled into the library. */
QF_API size_t qf_param_info_size(void);

#ifdef __cplusplus
}
#endif

#endif /* QUASIFLUID_QF_COMMON_H */
