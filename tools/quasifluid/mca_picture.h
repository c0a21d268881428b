/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pictures of an MCA domain, from the public API only:
 *
 * - the domain in the manner of Fig. 2 of Popov & Psakhie (2006): every automaton a disc of
 *   its diameter at its position (wrapped into the periodic cell, with the discs on a seam
 *   drawn on both sides), coloured by its body of origin, darker the larger its equivalent
 *   plastic strain (log scale, nearly black at the picture's largest), with a black rim when one of its
 *   pairs has broken; as SVG (one <circle> per automaton) or, when the program is built with
 *   cairo, as PNG;
 * - the x-averaged velocity against depth below the initial interface (the paper's Fig. 4)
 *   with the layer of eq. (1), h = eta V0 / sigma_0 (viscosity, velocity, ultimate_strength),
 *   drawn as the linear drop from V0 to 0 across h, as SVG.
 *
 * Each returns 0, or 1 with a message naming the path and the reason; a file at the path is
 * complete (written beside it and renamed).
 */
#ifndef QF_CLI_MCA_PICTURE_H
#define QF_CLI_MCA_PICTURE_H

#include <stddef.h>

#include "quasifluid/qf_mca.h"

/** 1 when the program can write PNG (built with cairo), else 0. */
extern const int mca_picture_have_png;

/** The domain as SVG. */
int mca_picture_svg(const qf_mca *mca, const char *path, char *message, size_t size);
/** The domain as PNG; without cairo an error saying so. */
int mca_picture_png(const qf_mca *mca, const char *path, char *message, size_t size);
/** The velocity profile against depth with eq. (1)'s layer, as SVG (friction boundary). */
int mca_picture_profile_svg(const qf_mca *mca, const char *path, char *message, size_t size);

#endif
