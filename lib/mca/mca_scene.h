/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The scene of the friction set-up (mca_scene.c, docs/mca-scene.md): which lattice site
 * holds an automaton of which body. Flat: row 0 the base, the last row the rigid top, the
 * lower body below the middle, the upper body above it. Rough: two self-affine profiles from
 * qf_surface, one for the lower body's surface and one for the upper's, brought together until
 * they touch; the sites between them are empty. The lattice builder links nearest neighbours
 * of the same body only, and takes the sites as they come (mca_lattice.c).
 */
#ifndef QF_MCA_SCENE_H
#define QF_MCA_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "quasifluid/qf_mca.h"

/* Surface points per automaton along x: the profiles are sampled on a grid this much finer
 * than the automata and read at each automaton's x by linear interpolation (16 points over
 * the shortest wavelength, 4 d). */
#define QF_MCA_SCENE_POINTS_PER_D 4
/* Shortest wavelength of the roughness, in diameters, and the roll-off wavelength as a part
 * of the domain's length (the self-affine range between them). */
#define QF_MCA_SCENE_SHORTEST_D 4.0
#define QF_MCA_SCENE_ROLLOFF_PARTS 4.0
/* Whole rows each body keeps between its rigid row and the rough interface. */
#define QF_MCA_SCENE_BULK_ROWS 2

/* The bodies of the sites (site r*columns + c: column c of row r). */
typedef struct mca_sites {
    size_t count;   /* columns x rows */
    size_t kept;    /* sites with an automaton */
    int32_t *body;  /* per site: a ::qf_mca_body, or -1: empty */
    double lower_min, upper_max; /* rough: the lowest point of the lower body's surface and the
                                  * highest of the upper's, m (NaN when flat) */
} mca_sites;

/* The sites of a resolved config. QF_ERR_OUT_OF_RANGE (the message names roughness and rows)
 * when the rough interface would cut into a body's bulk rows; a refusal of the surface
 * generator passes through, QF_ERR_OUT_OF_MEMORY. */
qf_status qf_mca_scene_sites(const qf_mca_config *full, mca_sites *sites, char *msg,
                             size_t msg_size);
void qf_mca_scene_sites_free(mca_sites *sites);

/* The whole-config checks of the scene's rows (part of qf_mca_resolve): roughness needs the
 * friction boundary and a domain long enough for its wavelengths, and must fit the bodies
 * (the sites are built to see). */
qf_status qf_mca_scene_check(const qf_mca_config *full, char *msg, size_t msg_size);

#endif
