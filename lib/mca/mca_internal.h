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
    double fx, fy;   /* contacts: force on the i end at the last evaluation (-f on j), N */
    double tq;       /* contacts: torque on both ends, N m */
    int32_t active;  /* contacts: 1 when touching at the last evaluation */
} mca_pair;

/* Dynamic per-pair fields of the linked pairs, stored as one block of MCA_BOND_FIELDS arrays
 * (saved and restored as a whole). */
#define MCA_BOND_FIELDS 6

/* The linked pairs as a structure of arrays: the hot loops stream them and the compiler
 * vectorises them. The list is kept in increasing order of the i end (the sweep of
 * mca_sweep.c walks it with the automata; qf_mca_index_bonds refuses another order). Part 1
 * never switches a pair, so the list, its order and the incidence lists are fixed once
 * qf_mca_build (or qf_mca_index_bonds after an edit) has run. Fields as in mca_pair. */
typedef struct mca_bonds {
    int32_t *i, *j;
    double *r0, *th0;
    double *phi, *ut, *nx, *ny, *r, *eps; /* views into state; sigma_n and tau are not
                                           * stored: qf_mca_bond_sn/_tau recompute them.
                                           * ut, r and eps are as of the last
                                           * qf_mca_measure_pairs (the stepping sweep keeps
                                           * them in its ring only) */
    double *state, *backup;   /* MCA_BOND_FIELDS x cap */
    /* start[k]: the first pair whose i end is >= k (n + 1 entries). */
    int32_t *start;
    /* Scratch ring of the sweep: for pair b in slot s = b & ring_mask, fx[2s] its force on
     * its i end, fx[2s + 1] = -fx[2s] on its j end (likewise fy), tq[s] its torque on both
     * ends. The ring holds the pairs between their force and their last gather (about 2
     * reaches of automata), so it stays in cache; with a reach of the whole domain it holds
     * every pair. The slot after the ring (fx[2 ring], tq[ring]) holds +0 for the
     * padding pair. */
    double *fx, *fy, *tq;
    double *reps, *rut, *rr; /* r, eps and u_t of pair b in slot b & ring_mask (+0 at slot
                              * ring: the padding pair's strain) */
    size_t ring_mask;        /* ring size - 1, a power of two minus one */
    /* Per automaton k, its pairs in increasing pair index in QF_MCA_MAX_BONDS slots:
     * inc[6k + s] holds 2b + 1 where k is the pair's j end, 2b where it is the i end; unused
     * slots point at the padding pair nbonds, whose eps and forces are +0. Summing forces
     * along them adds the same terms in the same order as a scatter over the pairs in index
     * order would (adding +0 to a sum that is never -0 changes no bit). nlinks[k] is the
     * number of used slots. */
    int32_t *inc, *nlinks;
    int32_t *rinc; /* per incidence slot, its entry in the ring of the sweep (below) */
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

/* The dynamic arrays of n saved at the start of a call. */
#define MCA_BACKUP_ARRAYS 11
/* The next step's rebuild test as the closing sweep of a step ran it on the free automata,
 * at the positions the next drift will give for a step h: the largest squared displacement
 * since the rebuild (moved2; beyond qf_mca_skin_limit2 the next step rebuilds) and of that
 * drift (stride2). Valid until any other change of the state. */
typedef struct mca_prediction {
    int valid;
    double h, moved2, stride2;
} mca_prediction;
/* The most steps per fused sweep by default: enough for the cache to serve every step of a
 * block but the first (docs/performance.md). */
#define QF_MCA_FUSE_DEFAULT 4
/* plan_block's default safety factor. */
#define QF_MCA_FUSE_MARGIN 2.0

struct qf_mca {
    qf_mca_config cfg; /* resolved */
    mca_coeffs co;
    mca_scalars sc;
    size_t n;
    double *x, *y, *vx, *vy, *th, *om, *fx, *fy, *tq;
    double *x0, *y0;       /* initial positions (top row reference) */
    double *xref, *yref;   /* positions at the last neighbour rebuild */
    double *theta;         /* in-plane volumetric strain */
    int32_t *ncount;       /* contacting pairs */
    int32_t *bond_of;      /* n x QF_MCA_MAX_BONDS partners, -1 padded */
    unsigned char *kind;
    int32_t *body, *row;
    mca_bonds bond;
    size_t nbonds;
    mca_pair *contacts;
    size_t ncontacts, contacts_cap, active_contacts;
    /* Contacts of each automaton in list order: cinc[cstart[k] .. cstart[k + 1]) holds 2c
     * where k is the i end of contact c, 2c + 1 where it is the j end. */
    int32_t *cstart, *cinc;
    size_t cinc_cap;
    /* The largest index distance |i - j| of a linked pair (bond_reach) and of any pair
     * (reach): the lag between the stages of the sweep. */
    size_t bond_reach, reach;
    size_t min_reach; /* the stages at least this far apart (tests: n makes them separate
                       * passes over the whole domain); 0 by default */
    int32_t *cell_head, *cell_next; /* cell lists */
    size_t cells_cap;
    size_t ntop;           /* automata in the top row */
    size_t free_lo, free_hi; /* the free automata are [free_lo, free_hi) when free_range */
    int free_range;
    double top_mass;
    double *backup; /* MCA_BACKUP_ARRAYS arrays of n at the start of a call: x, y, vx,
                     * vy, th, om, fx, fy, tq, xref, yref */
    mca_pair *backup_contacts;
    size_t backup_ncontacts;
    mca_scalars backup_sc;
    qf_mca_stats backup_stats;
    mca_prediction backup_next;
    qf_drive drive;
    qf_handle core; /* callbacks, busy flag, last error */
    mca_prediction next;   /* the next step's rebuild test, as the last sweep predicted it */
    int fuse_steps;        /* the most steps per fused sweep (1: none); sizes the ring */
    double fuse_margin;    /* plan_block's safety factor on the skin test (2; tests: 0 plans
                            * blocks that ignore the test, to exercise the reruns) */
    uint64_t replay_until; /* after a failed fused block, single steps up to this step */
    int ring_short;        /* the sweep's ring could not grow to the reach (out of memory) */
    uint64_t observed;     /* the last step the observer has seen in this call */
    uint64_t fused_reruns; /* calls run again after a failed block (bench, tests) */
    uint64_t fused_steps;  /* steps run in fused blocks (bench, tests) */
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
/* (Re)builds the incidence lists, start offsets and reach of the linked pairs after the pair
 * list changed; QF_ERR_INVALID_ARGUMENT when the list is not in increasing i order or not a
 * hexagonal packing. */
qf_status qf_mca_index_bonds(qf_mca *m);
/* Copies linked pair from into slot to (all fields; for editing the list). */
void qf_mca_bond_copy(qf_mca *m, size_t to, size_t from);

/* mca_neighbours.c */
qf_status qf_mca_rebuild_contacts(qf_mca *m);
/* The contacts of each automaton, the reach and the ring of the sweep for the contact list as
 * it is (after it was rebuilt or restored). */
qf_status qf_mca_index_contacts(qf_mca *m);
/* Sets the most steps per fused sweep (1 ... QF_MCA_FUSE_MAX; 1: none) and sizes the ring. */
qf_status qf_mca_set_fuse_steps(qf_mca *m, int steps);
/* 1 when some automaton moved more than skin/2 since the last rebuild. */
int qf_mca_needs_rebuild(const qf_mca *m);
/* The same test on the automata [lo, hi) at positions x, y. */
int qf_mca_moved_beyond(const qf_mca *m, const double *x, const double *y, size_t lo, size_t hi);
/* The squared displacement since the last rebuild beyond which the contacts are rebuilt. */
double qf_mca_skin_limit2(const qf_mca *m);
double qf_mca_min_image(double d, double l);

/* mca_sweep.c: the sweep. One pass over the automata in index order runs, stage after stage
 * a reach apart, the opening half kick and drift (optional), the pair kinematics, the
 * volumetric strains, the pair forces and the automata's forces with (optionally) the
 * closing half kick and the state screen; the per-pair values between the stages live in a
 * ring that stays in cache. */
/* What a sweep found in one of its steps. */
typedef struct mca_tally {
    int beyond, suspect; /* a strain beyond the blow-up limit; an automaton to look at */
    size_t active;       /* touching contacts */
    double ymax;         /* fused: the largest y of the automata (for the lost test) */
    double moved2;       /* the largest squared displacement since the rebuild at the
                          * positions the next step's drift will give (free automata) */
    double stride2;      /* the largest squared displacement of that drift */
} mca_tally;
typedef struct mca_sweep mca_sweep;
/* What the caller of a fused sweep does between steps t and t + 1 (with opens_next, else
 * after its last step), tally what step t found: closes step t (the rigid top's update and
 * screen, the lost test, the time and step count) and opens step t + 1 (the top's opening
 * update); returns 1 when the block must be run again step by step (a failed screen, or a
 * step that needs a rebuild of the contacts). */
typedef int mca_between_steps(void *context, const mca_sweep *how, const mca_tally *tally,
                              int opens_next);
struct mca_sweep {
    int drift;      /* the opening half kick and drift of the free automata (free_range) */
    int kinematics; /* advance the pair kinematics from the positions (else use the stored) */
    int kick;       /* the closing half kick of velocity Verlet, the state screen and the
                     * prediction of the next step's rebuild test (free_range) */
    double h;       /* the step, s */
    double hm, hj;  /* half-kick factors h/(2m), h/(2J) */
    double vmax, wmax, ylo, yhi; /* state screen bounds (see check_state in mca.c) */
    int fused; /* steps > 1 in one pass (qf_mca_sweep_steps; needs drift, kinematics,
                * kick and free_range); the steps are closed by between_steps */
    int steps; /* steps of a fused sweep, 1 ... QF_MCA_FUSE_MAX */
    mca_between_steps *between_steps; /* fused: called with context between the steps */
    void *context;
};
/* The most steps a fused sweep runs in one pass. */
#define QF_MCA_FUSE_MAX 16
/* Runs a sweep; returns 1 when the state screen found an automaton to look at. */
int qf_mca_sweep(qf_mca *m, const mca_sweep *how);
/* Runs how->steps steps in one pass when how->fused (else one sweep), tally[t] what step t
 * found; returns -1 when a fused block stopped because a step needs to run on its own (a
 * rebuild of the contacts, a blow-up, a lost automaton: the state is then part-way and must
 * be restored), else as qf_mca_sweep. */
int qf_mca_sweep_steps(qf_mca *m, const mca_sweep *how, mca_tally *tally);
/* 1 when some automaton of [lo, hi) fails the state screen. */
int qf_mca_state_suspect(const qf_mca *m, size_t lo, size_t hi, const mca_sweep *how);
/* Pair kinematics (advancing each bond's rotation from its last normal) and forces and
 * torques at the current positions and angles. */
void qf_mca_forces(qf_mca *m);
/* Pair stresses, forces and torques from the stored pair kinematics (eps, n, ut, r). */
void qf_mca_pair_stresses(qf_mca *m);
/* Stores r, eps and u_t of every linked pair at the current positions (the same bits as the
 * sweep computed): what the observers read. */
void qf_mca_measure_pairs(qf_mca *m);
/* Sizes the ring of the sweep for the current pairs and reach (after the lists changed);
 * without the memory for it, sets ring_short (no sweep runs until a later call succeeds). */
qf_status qf_mca_size_ring(qf_mca *m);
/* The index distance between consecutive steps of a fused sweep. */
int64_t qf_mca_step_lag(const qf_mca *m);

/* mca_stress.c: what the observers compute from the stored pair state.
 * Normal and shear stress of linked pair b at the last evaluation (from its eps, u_t and the
 * automata's theta: the same expressions, hence the same bits, as in the force loop). */
double qf_mca_bond_sn(const qf_mca *m, size_t b);
double qf_mca_bond_tau(const qf_mca *m, size_t b);
/* Homogenised (Love-Weber) stress sxx, syy, sxy of every automaton into s[3n]. */
void qf_mca_all_stresses(const qf_mca *m, double *s);
double qf_mca_elastic_energy(const qf_mca *m);
double qf_mca_kinetic_energy(const qf_mca *m);

/* mca_observe.c */
void qf_mca_fill_observation(const qf_mca *m, qf_observation *o);

#endif
