/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Legacy VTK polydata of an MCA domain (ASCII, file format 3.0, which ParaView and VisIt read):
 * the automata as points (z = 0) with one vertex cell each, so that they show as points, and
 * each linked pair whose ends lie on the same side of every periodic seam as a line cell.
 * Point data: the automaton's fields as in the XYZ snapshot. Cell data (vertices first, then
 * lines, the order of polydata cells): `cell_kind` 0 for an automaton, 1 for a linked pair,
 * and the pair's sigma_n, tau and u_t (0 on the vertex cells).
 */
#include <inttypes.h>
#include <stdio.h>

#include "mca_snapshot.h"
#include "mca_snapshot_state.h"

static void scalars(mca_out *out, const char *name, const char *type, const double *v,
                    size_t n, size_t stride)
{
    mca_out_printf(out, "SCALARS %s %s 1\nLOOKUP_TABLE default\n", name, type);
    int integer = type[0] == 'i';
    for (size_t i = 0; i < n && !out->failed; i++)
        mca_out_printf(out, integer ? "%.0f\n" : "%.9g\n", v[i * stride]);
}

static void point_data(mca_out *out, const mca_state *s)
{
    mca_out_printf(out, "POINT_DATA %zu\n", s->n);
    mca_out_printf(out, "VECTORS velocity double\n");
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "%.9g %.9g 0\n", s->velocity[2 * i], s->velocity[2 * i + 1]);
    mca_out_printf(out, "SCALARS radius double 1\nLOOKUP_TABLE default\n");
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "%.9g\n", 0.5 * s->cfg.diameter);
    scalars(out, "angle", "double", s->angle, s->n, 1);
    scalars(out, "body", "int", s->body, s->n, 1);
    scalars(out, "origin_row", "int", s->origin_row, s->n, 1);
    scalars(out, "plastic_strain", "double", s->plastic_strain, s->n, 1);
    scalars(out, "breaks", "int", s->breaks, s->n, 1);
    scalars(out, "welds", "int", s->welds, s->n, 1);
    mca_out_printf(out, "SCALARS image int 2\nLOOKUP_TABLE default\n");
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "%ld %ld\n", s->image[2 * i], s->image[2 * i + 1]);
}

/* A pair field on the cells: 0 on the vertex cells, the value on each drawn pair's line. */
static void pair_scalars(mca_out *out, const mca_state *s, const char *name, int field)
{
    mca_out_printf(out, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "0\n");
    for (size_t k = 0; k < s->pairs && !out->failed; k++)
        if (mca_state_pair_is_direct(s, k))
            mca_out_printf(out, "%.9g\n", s->pair[MCA_PAIR_VALUES * k + (size_t)field]);
}

static void write_vtk(mca_out *out, const mca_state *s)
{
    size_t lines = 0;
    for (size_t k = 0; k < s->pairs; k++)
        lines += (size_t)mca_state_pair_is_direct(s, k);
    /* the title line: at most 255 characters */
    mca_out_printf(out,
                   "# vtk DataFile Version 3.0\n"
                   "libquasifluid MCA domain, t = %.9g s, step %" PRIu64 ", %zu automata, %zu "
                   "linked pairs (%zu across a periodic seam not drawn)\n"
                   "ASCII\nDATASET POLYDATA\n",
                   s->time, s->step, s->n, s->pairs, s->pairs - lines);
    mca_out_printf(out, "POINTS %zu double\n", s->n);
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "%.9g %.9g 0\n", s->wrapped[2 * i], s->wrapped[2 * i + 1]);
    mca_out_printf(out, "VERTICES %zu %zu\n", s->n, 2 * s->n);
    for (size_t i = 0; i < s->n && !out->failed; i++)
        mca_out_printf(out, "1 %zu\n", i);
    if (lines > 0) {
        mca_out_printf(out, "LINES %zu %zu\n", lines, 3 * lines);
        for (size_t k = 0; k < s->pairs && !out->failed; k++)
            if (mca_state_pair_is_direct(s, k))
                mca_out_printf(out, "2 %.0f %.0f\n", s->pair[MCA_PAIR_VALUES * k],
                               s->pair[MCA_PAIR_VALUES * k + 1]);
    }
    point_data(out, s);
    mca_out_printf(out, "CELL_DATA %zu\n", s->n + lines);
    mca_out_printf(out, "SCALARS cell_kind int 1\nLOOKUP_TABLE default\n");
    for (size_t c = 0; c < s->n + lines && !out->failed; c++)
        mca_out_printf(out, "%d\n", c < s->n ? 0 : 1);
    pair_scalars(out, s, "normal_stress", 2);
    pair_scalars(out, s, "shear_stress", 3);
    pair_scalars(out, s, "tangential_displacement", 4);
}

int mca_snapshot_write_vtk(const qf_mca *mca, FILE *f, const char *name, char *message,
                           size_t size)
{
    return mca_state_write(mca, write_vtk, f, name, message, size);
}

int mca_snapshot_save_vtk(const qf_mca *mca, const char *path, char *message, size_t size)
{
    return mca_state_save(mca, write_vtk, path, message, size);
}
