/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A host program coupling two handles: the sheet chain forms a quasi-fluid layer, and its
 * observed layer depth h and sliding velocity v drive the surface's stochastic transport
 * through the drive callback (transport = layer: D = h |v| / 2, docs/physics-surface.md §4, a proposal). The
 * surface starts flat and roughens; the program prints h, D and h_rms as the run goes.
 * Reduced units (the chain's units = reduced: m = f0 = k = a = 1).
 *
 * Out of tree: cc -std=c11 surface_on_chain.c $(pkg-config --cflags --libs libquasifluid)
 */
#include <stdio.h>

#include <quasifluid/quasifluid.h>

typedef struct coupling {
    double layer_depth; /* from the chain's last observation */
    double velocity;
} coupling;

static int feed_surface(qf_drive *drive, void *user)
{
    const coupling *c = user;
    drive->layer_depth = c->layer_depth;
    drive->velocity = c->velocity;
    return 0;
}

int main(void)
{
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_chain_config ccfg;
    qf_chain_config_init(&ccfg);
    qf_chain_config_set_string(&ccfg, "units", "reduced");
    qf_chain *chain = NULL;
    if (qf_chain_create(&ccfg, &chain, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "chain: %s\n", msg);
        return 1;
    }
    qf_surface_config scfg;
    qf_surface_config_init(&scfg);
    qf_surface_config_set(&scfg, "points", 256);
    qf_surface_config_set(&scfg, "length", 256); /* one automaton per point, spacing a = 1 */
    qf_surface_config_set_string(&scfg, "initial", "flat");
    qf_surface_config_set_string(&scfg, "transport", "layer");
    qf_surface_config_set(&scfg, "noise_strength", 1e-3);
    qf_surface_config_set(&scfg, "dt", 10);
    qf_surface *surface = NULL;
    if (qf_surface_create(&scfg, &surface, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "surface: %s\n", msg);
        qf_chain_destroy(chain);
        return 1;
    }
    coupling c = {0.0, 0.0};
    qf_surface_set_drive(surface, feed_surface, &c);
    printf("#  time      layer_depth  D = h v/2   h_rms\n");
    int status = 0;
    for (int i = 1; i <= 20 && status == 0; i++) {
        if (qf_chain_advance(chain, 300) != QF_OK) {
            fprintf(stderr, "chain: %s\n", qf_chain_last_error(chain));
            status = 1;
            break;
        }
        qf_observation obs = {.struct_size = sizeof obs};
        qf_chain_observe(chain, &obs);
        c.layer_depth = obs.layer_depth;
        c.velocity = obs.sliding_velocity;
        if (qf_surface_advance(surface, 300) != QF_OK) {
            fprintf(stderr, "surface: %s\n", qf_surface_last_error(surface));
            status = 1;
            break;
        }
        double d = 0;
        qf_surface_transport_coefficient(surface, &d);
        qf_surface_stats st = {.struct_size = sizeof st};
        qf_surface_stats_get(surface, &st);
        printf("%8.0f  %10.3g  %10.4g  %10.4g\n", obs.time, c.layer_depth, d, st.rms_height);
    }
    qf_surface_destroy(surface);
    qf_chain_destroy(chain);
    return status;
}
