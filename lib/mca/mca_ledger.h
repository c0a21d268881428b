/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The energy ledger of an MCA domain (docs/physics-mca.md, "Energy ledger"): what the drive and
 * the loading put in and what the viscous forces and plasticity take out (the energy breaking
 * releases is pair switching's: mca_released_energy.h), each summed from its
 * own definition as the domain runs, against the kinetic and stored elastic energy the domain
 * holds. Every sum is in J (absolute, like qf_mca_energy) and is saved and restored with the
 * other dynamic scalars, so a rolled-back call leaves it as it was.
 */
#ifndef QF_MCA_LEDGER_H
#define QF_MCA_LEDGER_H

typedef struct mca_ledger {
    double drive_work;  /* the top row's prescribed x motion on the bodies: -F_x,top dx, J */
    double normal_work; /* the normal load on the top: -F_N dy_top, J */
    double strain_work; /* applied homogeneous strains (qf_mca_apply_strain), J */
    double viscous;     /* dissipated by the viscous forces of unlinked pairs, J */
    double plastic;     /* plastic work: the drop of stored energy at the returns, J */
    double absorbed;    /* kinetic energy taken out by the absorbing band above the base, J */
    double start_kinetic, start_elastic; /* kinetic and stored elastic energy at creation, J */
    /* Within a step: the top's x shift (its closing half of the drive work) and the power the
     * viscous forces dissipate at the step's two half kicks (mca_sweep.h), W. */
    double top_shift, viscous_power;
} mca_ledger;

#endif
