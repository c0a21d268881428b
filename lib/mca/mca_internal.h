/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA domain's private state, shared by the files of lib/mca/. */
#ifndef QF_MCA_INTERNAL_H
#define QF_MCA_INTERNAL_H

#include <gsl/gsl_rng.h>

#include "core/handle.h"
#include "core/params.h"
#include "quasifluid/qf_mca.h"

extern const qf_param_table qf_mca_param_table;

/* Hot loops compiled for AVX-512, AVX2 and baseline x86-64, chosen at load time. ISO C mode
 * (no contraction, no reassociation) gives the same bits in every clone. */
#if defined(QF_HAVE_TARGET_CLONES)
#define QF_MCA_MULTIVERSIONED                                                                 \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define QF_MCA_MULTIVERSIONED
#endif

/* Safety factor of the automatic step on the stability limit. */
#define QF_MCA_DT_SAFETY 0.5
/* A linked pair stretched or squeezed beyond this strain means the step blew up (part 1
 * has no fracture; physical strains stay below the breaking strain 0.04). */
#define QF_MCA_BLOWUP_STRAIN 0.5
/* Bonds per automaton in a perfect hexagonal packing. */
#define QF_MCA_MAX_BONDS 6

/* Kinds of automata for the integrator. */
enum { MCA_FREE = 0, MCA_TOP = 1, MCA_FIXED = 2 };

/* A pair: linked (bond) or unlinked contact candidate. Geometry of the last evaluation. */
typedef struct mca_pair {
    int32_t i, j;
    double r0;       /* reference distance */
    double ut;       /* relative tangential displacement at the contact, m */
    double phi;      /* bond rotation since linking, rad (accumulated continuously) */
    double th0;      /* theta_i + theta_j at linking, rad */
    double sn, tau;  /* normal and shear stress, Pa */
    double eps;      /* central strain (r - r0)/r0 */
    double nx, ny;   /* unit normal i -> j */
    double r;        /* current distance */
    int32_t active;  /* contacts: 1 when touching at the last evaluation */
} mca_pair;

/* Dynamic per-pair fields of the linked pairs, stored as one block of MCA_BOND_FIELDS arrays
 * (saved and restored as a whole). */
#define MCA_BOND_FIELDS 6

/* The linked pairs as a structure of arrays: the hot loops stream them and the compiler
 * vectorises them. Part 1 never switches a pair, so the list, its order and the incidence
 * lists are fixed once qf_mca_build (or qf_mca_index_bonds after an edit) has run. Fields as
 * in mca_pair. */
typedef struct mca_bonds {
    int32_t *i, *j;
    double *r0, *th0;
    double *phi, *ut, *nx, *ny, *r, *eps; /* views into state; sigma_n and tau are not
                                           * stored: qf_mca_bond_sn/_tau recompute them */
    double *state, *backup;   /* MCA_BOND_FIELDS x cap */
    /* Scratch: fx[2b] the force of pair b on its i end, fx[2b + 1] = -fx[2b] on its j end
     * (likewise fy; indexed by the incidence entries), tq[b] its torque on both ends. */
    double *fx, *fy, *tq;
    /* Per automaton k, its pairs in increasing pair index in QF_MCA_MAX_BONDS slots:
     * inc[6k + s] holds 2b + 1 where k is the pair's j end, 2b where it is the i end; unused
     * slots point at the padding pair nbonds, whose eps and forces are +0. Summing forces
     * along them adds the same terms in the same order as a scatter over the pairs in index
     * order would (adding +0 to a sum that is never -0 changes no bit). nlinks[k] is the
     * number of used slots. */
    int32_t *inc, *nlinks;
    size_t cap; /* >= nbonds + 1 (the padding pair) */
} mca_bonds;

typedef struct mca_coeffs {
    double G, lambda, eta, d, tz, S, m, J, lx, ly, rc;
    int periodic_y, viscous, rotation, friction;
} mca_coeffs;

/* Dynamic scalars; everything a rollback restores besides the arrays. */
typedef struct mca_scalars {
    double time;
    uint64_t step;
    double top_x, top_y, top_vy; /* rigid top: x offset, y offset, y velocity */
    double top_fx, top_fy;       /* pair forces on the top row from the bodies, N */
    double lx, ly;               /* box lengths (changed by qf_mca_apply_strain) */
} mca_scalars;

struct qf_mca {
    qf_mca_config cfg; /* resolved */
    mca_coeffs co;
    mca_scalars sc;
    size_t n;
    double *x, *y, *vx, *vy, *th, *om, *fx, *fy, *tq;
    double *x0, *y0;       /* initial positions (top row reference) */
    double *xref, *yref;   /* positions at the last neighbour rebuild */
    double *esum;          /* per automaton: sum of pair strains; */
    double *theta;         /* in-plane volumetric strain */
    int32_t *ncount;       /* contacting pairs */
    int32_t *bond_of;      /* n x QF_MCA_MAX_BONDS partners, -1 padded */
    unsigned char *kind;
    int32_t *body, *row;
    mca_bonds bond;
    size_t nbonds;
    mca_pair *contacts;
    size_t ncontacts, contacts_cap, active_contacts;
    int32_t *cell_head, *cell_next; /* cell lists */
    size_t cells_cap;
    size_t ntop;           /* automata in the top row */
    size_t free_lo, free_hi; /* the free automata are [free_lo, free_hi) when free_range */
    int free_range;
    double top_mass;
    double *backup;        /* dynamic arrays at the start of a call */
    mca_pair *backup_contacts;
    size_t backup_ncontacts;
    mca_scalars backup_sc;
    qf_drive drive;
    qf_handle core; /* callbacks, busy flag, last error */
    double dt, stable_dt;
    double worst_strain;  /* largest |eps| of a linked pair at the last evaluation when some
                           * |eps| exceeds QF_MCA_BLOWUP_STRAIN (or is NaN), else 0 */
    int32_t worst_pair_i; /* an automaton of that pair (-1 when not searched) */
    gsl_rng *rng;
    qf_mca_stats stats;
};

/* mca_resolve.c */
qf_status qf_mca_resolve(const qf_mca_config *cfg, qf_mca_config *full, char *msg,
                         size_t msg_size);
void qf_mca_coeffs_from(const qf_mca_config *cfg, mca_coeffs *co);
double qf_mca_viscous_dt(const qf_mca_config *cfg);
/* Elastic limit 2/omega_max from the stiffness of a small periodic lattice; NaN on failure. */
double qf_mca_elastic_dt(const qf_mca_config *cfg);

/* mca_lattice.c: allocation, packing, bonds. */
qf_status qf_mca_build(qf_mca *m);
void qf_mca_free_arrays(qf_mca *m);
/* (Re)builds the incidence lists of the linked pairs after the pair list changed. */
qf_status qf_mca_index_bonds(qf_mca *m);
/* Copies linked pair from into slot to (all fields; for editing the list). */
void qf_mca_bond_copy(qf_mca *m, size_t to, size_t from);

/* mca_neighbours.c */
qf_status qf_mca_rebuild_contacts(qf_mca *m);
/* 1 when some automaton moved more than skin/2 since the last rebuild. */
int qf_mca_needs_rebuild(const qf_mca *m);
double qf_mca_min_image(double d, double l);

/* mca_forces.c: pair kinematics (advancing each bond's rotation from its last normal) and
 * forces and torques at the current positions and angles. */
void qf_mca_forces(qf_mca *m);
/* Pair stresses, forces and torques from the stored pair kinematics (eps, n, ut, r). */
void qf_mca_pair_stresses(qf_mca *m);
/* Normal and shear stress of linked pair b at the last evaluation (from its eps, u_t and the
 * automata's theta: the same expressions, hence the same bits, as in the force loop). */
double qf_mca_bond_sn(const qf_mca *m, size_t b);
double qf_mca_bond_tau(const qf_mca *m, size_t b);
/* Homogenised (Love-Weber) stress sxx, syy, sxy of every automaton into s[3n]. */
void qf_mca_all_stresses(const qf_mca *m, double *s);
double qf_mca_elastic_energy(const qf_mca *m);
double qf_mca_kinetic_energy(const qf_mca *m);
double qf_mca_ramp(const qf_mca *m, double t);
double qf_mca_ramp_integral(const qf_mca *m, double t);

/* mca_observe.c */
void qf_mca_fill_observation(const qf_mca *m, qf_observation *o);

#endif
