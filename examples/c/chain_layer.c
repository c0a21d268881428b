/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * chain_layer: a host program that drives the sheet chain through the callbacks.
 *
 * The drive callback imposes a piecewise-linear velocity schedule on the top sheet (ramp to
 * v = 20, hold, ramp to v = 50, hold, in the reduced units of the library's defaults:
 * m = f0 = k = a = 1, gamma = 0.1); the observer prints the time, the velocity, the layer
 * depth, the sliding interfaces and the friction coefficient every 500 s. At the end of each
 * plateau the layer has grown with the velocity (M ~ gamma v + 0 to 2: 3 sliding interfaces
 * at v = 20, 8 at v = 50). It prints, among its other lines:
 *
 * <!-- example-output c-chain-layer: chain_layer -->
 *   time/s  V/(m/s)      depth/m         mu
 *     5000    20.00            3     0.6670
 *     ...
 *     9000    50.00            8     0.6254
 * final: 8 sliding interfaces (7 contiguous from the top), layer depth 8 m
 * <!-- /example-output -->
 *
 * Build out of tree against an installed libquasifluid:
 *
 *     cc -std=c11 -o chain_layer chain_layer.c $(pkg-config --cflags --libs libquasifluid)
 *     ./chain_layer
 *
 * (in-tree it is built by examples/c/meson.build as build/examples/c/chain_layer).
 */
#include <stdio.h>

#include <quasifluid/quasifluid.h>

/* The velocity schedule: (time s, velocity m/s) corners, linear in between. */
static const double schedule[][2] = {
    {0, 0}, {2000, 20}, {5000, 20}, {6000, 50}, {9000, 50},
};
#define CORNERS (sizeof schedule / sizeof schedule[0])

static double velocity_at(double t)
{
    for (size_t i = 1; i < CORNERS; i++)
        if (t < schedule[i][0]) {
            double f = (t - schedule[i - 1][0]) / (schedule[i][0] - schedule[i - 1][0]);
            return schedule[i - 1][1] + f * (schedule[i][1] - schedule[i - 1][1]);
        }
    return schedule[CORNERS - 1][1];
}

/* Called before every step: set the velocity of the coming step. Return 0 to go on. */
static int drive(qf_drive *d, void *user)
{
    (void)user;
    d->velocity = velocity_at(d->time);
    return 0;
}

/* Called every N steps with a read-only observation (valid during the call only). */
static int observe(const qf_observation *o, void *user)
{
    unsigned *lines = user;
    if ((*lines)++ == 0)
        printf("%8s %8s %12s %10s\n", "time/s", "V/(m/s)", "depth/m", "mu");
    printf("%8.0f %8.2f %12.0f %10.4f\n", o->time, o->sliding_velocity, o->layer_depth,
           o->friction_coefficient);
    return 0;
}

int main(void)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    /* Reduced units (m = f0 = k = a = 1); the schedule does the ramping, and averages run
     * over the last 1500 time units. */
    if (qf_chain_config_set_string(&cfg, "units", "reduced") != QF_OK ||
        qf_chain_config_set(&cfg, "ramp_time", 0) != QF_OK ||
        qf_chain_config_set(&cfg, "average_time", 1500) != QF_OK ||
        qf_chain_config_set_string(&cfg, "integrator", "verlet") != QF_OK) {
        fprintf(stderr, "chain_layer: %s\n", qf_chain_config_last_error(&cfg));
        return 1;
    }
    char message[QF_ERROR_MESSAGE_SIZE];
    qf_chain *chain = NULL;
    qf_status status = qf_chain_create(&cfg, &chain, message, sizeof message);
    if (status != QF_OK) {
        fprintf(stderr, "chain_layer: %s (%s)\n", message, qf_status_string(status));
        return 1;
    }
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    qf_chain_get_config(chain, &eff); /* the automatic dt, resolved */
    unsigned lines = 0;
    uint64_t every = (uint64_t)(500.0 / eff.dt + 0.5);
    qf_chain_set_drive(chain, drive, NULL);
    qf_chain_set_observer(chain, observe, &lines, every);

    status = qf_chain_advance(chain, schedule[CORNERS - 1][0]);
    if (status != QF_OK) {
        fprintf(stderr, "chain_layer: %s (%s)\n", qf_chain_last_error(chain),
                qf_status_string(status));
        qf_chain_destroy(chain);
        return 1;
    }
    uint64_t total = 0, top = 0;
    qf_chain_sliding_interfaces(chain, &total, &top);
    printf("final: %llu sliding interfaces (%llu contiguous from the top), layer depth %g m\n",
           (unsigned long long)total, (unsigned long long)top, (double)total * eff.spacing);
    qf_chain_destroy(chain);
    return 0;
}
