/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Snapshots of an MCA domain in the formats the field's viewers read, written from the public
 * API only, so that a command can call them every N steps:
 *
 * - extended XYZ (OVITO, ASE): a count line, a comment line with Lattice=, Properties=, pbc=,
 *   Time= and step=, then one row per automaton: species (its body of origin), position (z =
 *   0), velocity (z = 0), radius, angle, body, row of origin, plastic strain, pair breaks and
 *   welds, periodic image;
 * - legacy VTK polydata (ParaView, VisIt): the automata as points with the same point data,
 *   one vertex cell per automaton and one line cell per linked pair with its normal and shear
 *   stress and tangential displacement.
 *
 * Positions are wrapped into the periodic cell, with the image (the cell lengths taken off)
 * as a property, so unwrapped = position + image * cell length. A linked pair across a
 * periodic seam joins points on the two sides of the cell: it is left out of the lines (the
 * VTK header says how many), so no line crosses the picture.
 *
 * Every function returns 0, or 1 with a message naming the file and the reason. The _save
 * forms write PATH.part and rename it over PATH only when every write succeeded, so a file
 * at PATH is always complete.
 */
#ifndef QF_CLI_MCA_SNAPSHOT_H
#define QF_CLI_MCA_SNAPSHOT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "quasifluid/qf_mca.h"

/** Writes the domain's state now as extended XYZ to `f` (`name` is for messages). */
int mca_snapshot_write_xyz(const qf_mca *mca, FILE *f, const char *name, char *message,
                           size_t size);
/** Writes the domain's state now as extended XYZ to `path`, complete or not at all. */
int mca_snapshot_save_xyz(const qf_mca *mca, const char *path, char *message, size_t size);
/** Writes the domain's state now as legacy VTK polydata to `f`. */
int mca_snapshot_write_vtk(const qf_mca *mca, FILE *f, const char *name, char *message,
                           size_t size);
/** Writes the domain's state now as legacy VTK polydata to `path`, complete or not at all. */
int mca_snapshot_save_vtk(const qf_mca *mca, const char *path, char *message, size_t size);

/**
 * The file name of the snapshot at `step` from `pattern`: its one run of '#' is replaced by
 * the step number, zero-padded to the run's length ("snap_######.xyz", step 250:
 * "snap_000250.xyz"; a longer number is written whole), the form the viewers group into a
 * time series. A pattern without a '#', with two runs of them, or a result longer than
 * `path_size` is refused with the reason in `message`.
 */
int mca_snapshot_path(const char *pattern, uint64_t step, char *path, size_t path_size,
                      char *message, size_t size);

#endif
