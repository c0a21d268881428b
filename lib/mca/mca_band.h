/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The absorbing band above the base (mca_band.c, docs/mca-scene.md): the velocities and
 * angular velocities of the automata of rows 1 .. absorbing_rows decay at a rate that falls
 * linearly from absorbing_rate at row 1 to 0 above the band, so that elastic waves that reach
 * the base are damped there instead of being reflected back up into the bulk.
 */
#ifndef QF_MCA_BAND_H
#define QF_MCA_BAND_H

#include "mca_domain.h"

/* Sets up the band of a built domain: band_hi (the automata [free_lo, band_hi) are damped;
 * band_hi = 0 without a band) and their rates. QF_ERR_OUT_OF_MEMORY. */
qf_status qf_mca_band_build(qf_mca *m);
/* After the closing kick of a step h: v *= exp(-rate h) for the free automata of [lo, hi) in
 * the band (an exact decay over the step, split from the pair forces). Returns the kinetic
 * energy it took out, J, for the energy ledger. */
double qf_mca_band_damp(qf_mca *m, size_t lo, size_t hi, double h);
/* The whole-config checks: the band needs the friction boundary and must lie in the lower
 * body's bulk (below the rows the rough interface can reach); resolves the automatic rate. */
qf_status qf_mca_band_check(qf_mca_config *full, char *msg, size_t msg_size);

#endif
