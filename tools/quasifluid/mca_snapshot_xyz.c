/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Extended XYZ of an MCA domain: the format of OVITO and ASE, a count line, a comment line of
 * key=value pairs (Lattice: the cell's three vectors, the third the out-of-plane thickness;
 * Properties: name:type:columns of the row's fields), then one row per automaton. OVITO maps
 * species to the particle type, pos, velo and radius to its standard properties and keeps
 * the others under their names.
 */
#include <inttypes.h>
#include <stdio.h>

#include "mca_snapshot.h"
#include "mca_snapshot_file.h"
#include "mca_snapshot_state.h"

static void write_xyz(mca_out *out, const mca_state *s)
{
    mca_out_printf(out, "%zu\n", s->n);
    mca_out_printf(out,
                   "Lattice=\"%.9g 0 0 0 %.9g 0 0 0 %.9g\" "
                   "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:angle:R:1:body:I:1:"
                   "origin_row:I:1:plastic_strain:R:1:breaks:I:1:welds:I:1:image:I:2 "
                   "pbc=\"T %c F\" Time=%.9g step=%" PRIu64 " units=\"m s rad\"\n",
                   s->cell[0], s->cell[1], s->cfg.thickness, s->periodic_y ? 'T' : 'F', s->time,
                   s->step);
    double radius = 0.5 * s->cfg.diameter;
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "%s %.9g %.9g 0 %.9g %.9g 0 %.9g %.9g %.0f %.0f %.9g %.0f %.0f %ld %ld\n",
                       mca_body_name(s->body[i]), s->wrapped[2 * i], s->wrapped[2 * i + 1],
                       s->velocity[2 * i], s->velocity[2 * i + 1], radius, s->angle[i],
                       s->body[i], s->origin_row[i], s->plastic_strain[i], s->breaks[i],
                       s->welds[i], s->image[2 * i], s->image[2 * i + 1]);
}

int mca_snapshot_write_xyz(const qf_mca *mca, FILE *f, const char *name, char *message,
                           size_t size)
{
    return mca_state_write(mca, write_xyz, f, name, message, size);
}

int mca_snapshot_save_xyz(const qf_mca *mca, const char *path, char *message, size_t size)
{
    return mca_state_save(mca, write_xyz, path, message, size);
}
