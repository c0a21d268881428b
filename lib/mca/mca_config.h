/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA domain's configuration: its parameter table (mca_params.c), the whole-config checks
 * and automatic values, the coefficients derived from a config and the stability limits of the
 * step (mca_resolve.c). */
#ifndef QF_MCA_CONFIG_H
#define QF_MCA_CONFIG_H

#include <stdint.h>

#include "core/params.h"
#include "quasifluid/qf_mca.h"

extern const qf_param_table qf_mca_param_table;

/* Safety factor of the automatic step on the stability limit. */
#define QF_MCA_DT_SAFETY 0.5

/* The domain budget, checked before anything is allocated: 2^24 automata, 15-19 GB at the
 * measured upper end of the memory per automaton of the configured mode (docs/mca.md), and at
 * ~3e7 automaton-steps per second still a few steps per second. A larger request is refused,
 * not left to run for minutes or to exhaust the memory. */
#define QF_MCA_MAX_AUTOMATA (INT64_C(1) << 24)

/* The memory per automaton at its measured upper end, the smallest domains (there the sweep's
 * ring spans every pair; tests/bench/mca/bench_mca run prints it): the elastic domain, and
 * what each feature adds to it (measured 862, radial_return +192, pair +144, switching +48
 * bytes at 2 500 automata; 667 ... 934 at 160 000). */
#define QF_MCA_BYTES_ELASTIC 870
#define QF_MCA_BYTES_RADIAL_RETURN 192 /* plastic state of automata and pairs, saved copies */
#define QF_MCA_BYTES_PAIR_PLASTIC 144  /* three doubles per pair and their saved copies */
#define QF_MCA_BYTES_SWITCHING 48      /* pair-state column, event counters, saved copies */

/* The constants of the pair law and of the automata, from a resolved config. */
typedef struct mca_coeffs {
    double G, lambda, eta, d, tz, S, m, J, lx, ly, rc;
    int periodic_y, viscous, rotation, friction;
    int plastic;      /* plasticity = radial_return */
    int pair_plastic; /* plasticity = pair */
    /* pair_switching: a linked pair breaks beyond breaking_strain (or, plastic, at
     * ultimate_strength with an end beyond point C), an unlinked one welds at a strain
     * <= weld_strain (= -weld_overlap) under a compressive stress >= weld_stress. */
    int switching;
    double breaking_strain, ultimate_strength, weld_strain, weld_stress;
} mca_coeffs;

qf_status qf_mca_resolve(const qf_mca_config *cfg, qf_mca_config *full, char *msg, size_t msg_size);
void qf_mca_coeffs_from(const qf_mca_config *cfg, mca_coeffs *coeffs);
double qf_mca_viscous_dt(const qf_mca_config *cfg);
/* The memory per automaton of cfg's mode at its measured upper end, bytes. */
int qf_mca_bytes_per_automaton(const qf_mca_config *cfg);
/* Elastic limit 2/omega_max from the stiffness of a small periodic lattice; NaN when out of
 * memory, 0 when the stiffness is not finite and positive. */
double qf_mca_elastic_dt(const qf_mca_config *cfg);

#endif
