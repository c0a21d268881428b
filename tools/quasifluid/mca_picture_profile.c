/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The velocity profile of a friction domain against depth, as the paper's Fig. 4 shows it:
 * the x-averaged v_x of each bin one row high (QF_MCA_VELOCITY_PROFILE, at this instant, not
 * averaged over time), against its depth below the initial interface, and the layer of
 * eq. (1), h = eta V0 / sigma_0, drawn as the profile it predicts: V0 above the layer, 0 below,
 * the linear drop across h centred on the interface.
 *
 * The initial interface is the mean line between the bodies: the lower body and the base fill
 * whole rows from row 0 up, N_lower / columns rows deep on average (the rough interface's
 * removed automata included), and row b is centred at b * pitch, so the line lies at
 * (N_lower / columns - 1/2) pitch.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_svg.h"
#include "mca_picture.h"
#include "mca_snapshot_file.h"
#include "mca_snapshot_state.h"

static double interface_height(const mca_state *s)
{
    size_t below = 0;
    for (size_t i = 0; i < s->n; i++)
        below += s->body[i] == QF_MCA_BODY_LOWER || s->body[i] == QF_MCA_BODY_BASE;
    double pitch = s->cfg.diameter * sqrt(3.0) / 2;
    return ((double)below / (double)s->cfg.columns - 0.5) * pitch;
}

static int plot(const mca_state *s, const double *v, size_t bins, const char *path,
                char *message, size_t size)
{
    double *depth = malloc((bins + 4) * sizeof *depth);
    if (depth == NULL) {
        snprintf(message, size, "out of memory for %zu bins", bins);
        return 1;
    }
    double pitch = s->cfg.diameter * sqrt(3.0) / 2, y0 = interface_height(s);
    for (size_t b = 0; b < bins; b++)
        depth[b] = (y0 - (double)b * pitch) * 1e9;
    /* eq. (1): the layer the viscosity and the ultimate strength predict at V0 */
    double v0 = s->cfg.velocity, h = s->cfg.viscosity * v0 / s->cfg.ultimate_strength;
    double *ramp_x = depth + bins, ramp_y[4] = {v0, v0, 0, 0};
    ramp_x[0] = depth[bins - 1];
    ramp_x[1] = -0.5 * h * 1e9;
    ramp_x[2] = 0.5 * h * 1e9;
    ramp_x[3] = depth[0];
    char ramp_label[96], title[128];
    snprintf(ramp_label, sizeof ramp_label, "eq. (1): drop across h = eta V0/sigma_0 = %.3g nm",
             h * 1e9);
    snprintf(title, sizeof title, "x-averaged velocity at t = %.4g ns", s->time * 1e9);
    cli_svg_series series[2] = {
        {"v_x of each row (this instant)", depth, v, bins, CLI_SVG_LINE | CLI_SVG_MARKERS, NULL},
        {ramp_label, ramp_x, ramp_y, 4, CLI_SVG_LINE, "#7f7f7f"},
    };
    cli_svg_plot p = {title, "depth below the initial interface, nm", "v_x, m/s", 0, 0, series,
                      2, 0, 0};
    /* complete or absent, as the other files: the plot goes to PATH.part, renamed when done */
    char part[4096], reason[512] = "";
    int bad = mca_part_path(path, part, sizeof part, message, size);
    if (!bad && cli_svg_write(part, &p, reason, sizeof reason) != 0) {
        snprintf(message, size, "writing '%s' failed (%s)", path, reason);
        remove(part);
        bad = 1;
    }
    bad = bad || mca_part_commit(part, path, message, size);
    free(depth);
    return bad;
}

int mca_picture_profile_svg(const qf_mca *mca, const char *path, char *message, size_t size)
{
    mca_state s;
    if (mca_state_load(&s, mca, message, size) != 0)
        return 1;
    int bad = 0;
    double *v = NULL;
    size_t bins = 0;
    if (s.cfg.boundary != QF_MCA_BOUNDARY_FRICTION) {
        snprintf(message, size,
                 "cannot write '%s': the velocity profile needs the friction boundary (this "
                 "domain is a periodic block, without an interface)",
                 path);
        bad = 1;
    } else if (qf_mca_copy_array(mca, QF_MCA_VELOCITY_PROFILE, NULL, 0, &bins) != QF_OK ||
               bins == 0 || (v = malloc(bins * sizeof *v)) == NULL ||
               qf_mca_copy_array(mca, QF_MCA_VELOCITY_PROFILE, v, bins, &bins) != QF_OK) {
        snprintf(message, size, "cannot write '%s': no velocity profile (%s)", path,
                 qf_mca_last_error(mca));
        bad = 1;
    } else {
        bad = plot(&s, v, bins, path, message, size);
    }
    free(v);
    mca_state_free(&s);
    return bad;
}
