/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The friction scene run to see whether a quasi-fluid layer forms (docs/validation-mca.md):
 *
 *   validate_friction [preset=soft] [duration=3e-8] [segments=6] [sample=1e-10]
 *                     [load_time=0] [name=value ...]
 *
 * runs a named scene (the MCA parameters by name override it; pair_switching is not set here,
 * give it) for `duration` seconds of simulated time and prints
 *  - the layer thicknesses (10-90 % width and integral 6 Int u(1 - u) dy) of the velocity
 *    profile averaged over each of `segments` equal parts of the run, so that a layer that
 *    keeps spreading shows as a growing h;
 *  - the window, the second half of the run: the profile v_x/V0, mixing, plastic strain
 *    and the break and weld rates per row, both thicknesses, the largest |u| further than 3 h
 *    below the initial interface and |1 - u| further than 3 h above it (h the integral
 *    thickness, and again with eq. (1)'s eta V0/sigma_0), the breaks and welds of the window;
 *  - the friction coefficient: the mean shear force on the top row over each `sample`
 *    interval after the ramp (the drive's work over the interval / (V0 interval L_x t_z P),
 *    an exact time mean, not a snapshot), the start of its steady part (MSER-5) and its mean
 *    with the block-averaged error;
 *  - the wall time.
 * The profiles are sampled every `sample` seconds. With load_time > 0 the pressure rises
 * linearly over load_time before the velocity ramp starts (the scene's ramp_time then counts
 * from load_time); with duration = load_time nothing slides. Exits non-zero only if the
 * library fails (a step that fails prints the lattice pairs of the last good step).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/series.h"
#include "mca/mca_layer.h"
#include "mca/mca_profile.h"
#include "mca/mca_window.h"
#include "quasifluid/quasifluid.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int fail(const char *what, const char *msg)
{
    fprintf(stderr, "validate_friction: %s: %s\n", what, msg);
    return 1;
}

/* The per-automaton break and weld counters as the profile takes them. */
typedef struct counters {
    double *buf;
    uint64_t *breaks, *welds;
} counters;

static int read_counters(const qf_mca *m, counters *c, size_t n)
{
    size_t count = 0;
    if (qf_mca_copy_array(m, QF_MCA_PAIR_BREAKS, c->buf, n, &count) != QF_OK)
        return 1;
    for (size_t i = 0; i < n; i++)
        c->breaks[i] = (uint64_t)c->buf[i];
    if (qf_mca_copy_array(m, QF_MCA_PAIR_WELDS, c->buf, n, &count) != QF_OK)
        return 1;
    for (size_t i = 0; i < n; i++)
        c->welds[i] = (uint64_t)c->buf[i];
    return 0;
}

static qf_status add_sample(const qf_mca *m, mca_profile *p, const counters *c, char *msg,
                            size_t size)
{
    mca_profile_sample s;
    qf_mca_window_sample(m, &s);
    s.breaks = c->breaks;
    s.welds = c->welds;
    return qf_mca_profile_add(p, &s, msg, size);
}

/* Both thicknesses of a window's velocity profile; NaN where no layer lies inside it. */
static void thickness(const mca_profile *p, const double *y, double v0, mca_layer *l)
{
    size_t bins = p->layout.bins, count = 0;
    double *v = malloc(bins * sizeof *v);
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_mca_profile_get(p, MCA_PROFILE_VELOCITY, v, bins, &count);
    if (qf_mca_layer_measure(y, v, bins, v0, l, msg, sizeof msg) != QF_OK)
        *l = (mca_layer){NAN, NAN, NAN, NAN};
    free(v);
}

/* Largest |u| below y_lo and |1 - u| above y_hi (u = v/V0), empty bins skipped. */
static void rigidity(const double *y, const double *v, size_t bins, double v0, double y_lo,
                     double y_hi, double *below, double *above)
{
    *below = *above = 0;
    for (size_t b = 0; b < bins; b++) {
        if (isnan(v[b]))
            continue;
        if (y[b] < y_lo)
            *below = fmax(*below, fabs(v[b] / v0));
        if (y[b] > y_hi)
            *above = fmax(*above, fabs(1 - v[b] / v0));
    }
}

/* The normal load applied gradually (load_time > 0): the pressure rises linearly over
 * load_time, then the sliding velocity over ramp; the callback is dropped once both are full,
 * so that the steps fuse again. */
typedef struct loading {
    double pressure, velocity, load_time, ramp;
} loading;

static int load_drive(qf_drive *drive, void *user)
{
    const loading *l = user;
    double t = drive->time;
    drive->pressure = l->pressure * fmax(fmin(t / l->load_time, 1.0), 1e-3);
    double u = l->ramp > 0 ? (t - l->load_time) / l->ramp : (t >= l->load_time ? 1.0 : 0.0);
    drive->velocity = l->velocity * fmax(fmin(u, 1.0), 0.0);
    return 0;
}

/* A profile window and the domain's counters and time at its start. */
typedef struct window {
    mca_profile p;
    uint64_t breaks, welds;
    double t0;
    int open;
} window;

static int open_window(const qf_mca *m, const mca_profile_layout *layout, double t, window *w,
                       char *msg, size_t size)
{
    if (qf_mca_profile_init(&w->p, layout, msg, size) != QF_OK)
        return 1;
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    w->breaks = st.pair_breaks;
    w->welds = st.pair_welds;
    w->t0 = t;
    w->open = 1;
    return 0;
}

/* The lattice pairs now: the most stretched and the most compressed, (r - d)/d with r the
 * minimum-image distance, and how many are apart (r > 1.05 d: broken, as a linked pair breaks
 * at 1.04 d, and out of contact, so that they cannot weld until they meet again). */
static void census(const qf_mca *m, size_t n, double lx, double d, const char *when)
{
    size_t count = 0, np = 0, apart = 0, at_lo = 0, at_hi = 0;
    qf_mca_copy_array(m, QF_MCA_PAIRS, NULL, 0, &np);
    double *pairs = malloc((np + 1) * sizeof *pairs), *pos = malloc(2 * n * sizeof *pos);
    qf_mca_copy_array(m, QF_MCA_PAIRS, pairs, np, &count);
    qf_mca_copy_array(m, QF_MCA_POSITIONS, pos, 2 * n, &count);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t k = 0; k + 5 <= np; k += 5) {
        size_t i = (size_t)pairs[k], j = (size_t)pairs[k + 1];
        double dx = pos[2 * j] - pos[2 * i], dy = pos[2 * j + 1] - pos[2 * i + 1];
        dx -= lx * round(dx / lx);
        double e = (sqrt(dx * dx + dy * dy) - d) / d;
        apart += e > 0.05;
        if (e < lo)
            lo = e, at_lo = k;
        if (e > hi)
            hi = e, at_hi = k;
    }
    printf("%s: lattice pairs %zu, apart %zu; strain from %.3f (sigma_n %.3g Pa) to %.3f "
           "(sigma_n %.3g Pa)\n",
           when, np / 5, apart, lo, np ? pairs[at_lo + 2] : NAN, hi, np ? pairs[at_hi + 2] : NAN);
    free(pairs);
    free(pos);
}

/* Steps one by one up to the step that fails, and prints the census of the last good one. */
static void last_good(qf_mca *m, size_t n, double lx, double d)
{
    while (qf_mca_step(m, 1) == QF_OK)
        continue;
    census(m, n, lx, d, "last good step");
}

int main(int argc, char **argv)
{
    const char *preset = "soft";
    double duration = 3e-8, sample = 1e-10, load_time = 0;
    int segments = 6;
    for (int k = 1; k < argc; k++)
        if (strncmp(argv[k], "preset=", 7) == 0)
            preset = argv[k] + 7;
    qf_mca_config c;
    qf_mca_config_init(&c);
    if (qf_mca_config_set_preset(&c, preset) != QF_OK)
        return fail("preset", qf_mca_config_last_error(&c));
    for (int k = 1; k < argc; k++) {
        const char *eq = strchr(argv[k], '=');
        if (eq == NULL) {
            fprintf(stderr, "usage: validate_friction [preset=NAME] [duration=S] [segments=K] "
                            "[sample=S] [load_time=S] [name=value ...]\n");
            return 2;
        }
        if (strncmp(argv[k], "preset=", 7) == 0)
            continue;
        if (strncmp(argv[k], "duration=", 9) == 0) {
            duration = atof(eq + 1);
        } else if (strncmp(argv[k], "segments=", 9) == 0) {
            segments = atoi(eq + 1);
        } else if (strncmp(argv[k], "sample=", 7) == 0) {
            sample = atof(eq + 1);
        } else if (strncmp(argv[k], "load_time=", 10) == 0) {
            load_time = atof(eq + 1);
        } else {
            char name[64];
            size_t len = (size_t)(eq - argv[k]);
            if (len >= sizeof name)
                return fail(argv[k], "name too long");
            memcpy(name, argv[k], len);
            name[len] = '\0';
            if (qf_mca_config_set_string(&c, name, eq + 1) != QF_OK)
                return fail(argv[k], qf_mca_config_last_error(&c));
        }
    }
    if (!(duration > 0) || segments < 1 || !(sample > 0) || !(load_time >= 0))
        return fail("arguments",
                    "duration and sample must be > 0, segments >= 1, load_time >= 0");
    /* With a gradual load the drive ramps the velocity after it; the library's ramp is off. */
    loading load = {c.pressure, c.velocity, load_time, c.ramp_time};
    if (load_time > 0)
        c.ramp_time = 0;

    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_mca *m = NULL;
    if (qf_mca_create(&c, &m, msg, sizeof msg) != QF_OK)
        return fail("create", msg);
    qf_mca_config full;
    full.struct_size = sizeof full;
    qf_mca_get_config(m, &full);
    /* The time from which the top slides at V0 with the full load. */
    double sliding_from = full.ramp_time;
    if (load_time > 0) {
        full.ramp_time = load.ramp;
        sliding_from = load_time + load.ramp;
        if (qf_mca_set_drive(m, load_drive, &load) != QF_OK)
            return fail("drive", qf_mca_last_error(m));
    }
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    size_t n = (size_t)st.automata;
    double dt = st.dt, v0 = full.velocity, d = full.diameter;
    double area = full.length * full.thickness;
    double eq1 = full.viscosity * fabs(v0) / full.ultimate_strength;
    uint64_t per_sample = (uint64_t)fmax(1.0, round(sample / dt));
    uint64_t samples = (uint64_t)ceil(duration / (dt * (double)per_sample));
    uint64_t per_segment = (samples + (uint64_t)segments - 1) / (uint64_t)segments;
    printf("# preset=%s d=%.3g m V0=%.3g m/s sigma_0=%.4g Pa P=%.4g Pa eta=%.3g Pa s "
           "columns=%lld rows=%lld automata=%zu dt=%.4g s pair_switching=%lld plasticity=%lld "
           "absorbing_rows=%lld roughness=%.3g seed=%lld load_time=%.3g s\n",
           preset, d, v0, full.ultimate_strength, full.pressure, full.viscosity,
           (long long)full.columns, (long long)full.rows, n, dt, (long long)full.pair_switching,
           (long long)full.plasticity, (long long)full.absorbing_rows, full.roughness,
           (long long)full.roughness_seed, load_time);
    printf("# eq. (1) h = eta V0/sigma_0 = %.4g m = %.3g d; %llu samples of %llu steps "
           "(%.4g s), duration %.4g s\n",
           eq1, eq1 / d, (unsigned long long)samples, (unsigned long long)per_sample,
           (double)per_sample * dt, (double)(samples * per_sample) * dt);

    mca_profile_layout layout;
    if (qf_mca_window_layout(m, &layout, msg, sizeof msg) != QF_OK)
        return fail("layout", msg);
    size_t bins = layout.bins;
    double *y = malloc(bins * sizeof *y);
    for (size_t b = 0; b < bins; b++)
        y[b] = layout.origin + (double)b * layout.pitch;
    /* The flat interface lies between rows rows/2 - 1 and rows/2. */
    double y_int = layout.origin + ((double)full.rows / 2 - 0.5) * layout.pitch;
    counters cnt = {malloc(n * sizeof(double)), malloc(n * sizeof(uint64_t)),
                    malloc(n * sizeof(uint64_t))};
    double *mu = malloc(samples * sizeof *mu);
    size_t mu_n = 0;
    double mu_from = 0; /* start of the first interval of the series, s */
    window seg = {.open = 0}, steady = {.open = 0};
    qf_mca_energy e = {.struct_size = sizeof e};
    qf_mca_energy_get(m, &e);
    double last_work = e.drive_work, wall0 = now();
    printf("# segment t_from_ns t_to_ns h_10_90/d h_int/d breaks welds\n");
    for (uint64_t s = 0; s < samples; s++) {
        double t_now = (double)(s * per_sample) * dt;
        if (s % per_segment == 0 && open_window(m, &layout, t_now, &seg, msg, sizeof msg))
            return fail("profile", msg);
        if (s == samples / 2 && open_window(m, &layout, t_now, &steady, msg, sizeof msg))
            return fail("profile", msg);
        /* Full load and speed from here on: the callback's last call (the step before) set
         * them, and the domain keeps them. */
        if (load_time > 0 && t_now - dt >= sliding_from)
            qf_mca_set_drive(m, NULL, NULL);
        if (qf_mca_step(m, per_sample) != QF_OK) {
            fprintf(stderr, "validate_friction: step: %s\n", qf_mca_last_error(m));
            last_good(m, n, full.length, d);
            return 1;
        }
        qf_mca_energy_get(m, &e);
        double t = (double)(s + 1) * (double)per_sample * dt;
        /* The drive's work over the interval is the time integral of -F_x V(t): after the
         * ramp V = V0, and the mean shear force follows exactly. */
        if (t - (double)per_sample * dt >= sliding_from) {
            if (mu_n == 0)
                mu_from = t - (double)per_sample * dt;
            mu[mu_n++] = (e.drive_work - last_work) /
                         (v0 * (double)per_sample * dt * area * full.pressure);
        }
        last_work = e.drive_work;
        if (read_counters(m, &cnt, n))
            return fail("counters", qf_mca_last_error(m));
        if (add_sample(m, &seg.p, &cnt, msg, sizeof msg) != QF_OK)
            return fail("sample", msg);
        if (steady.open && add_sample(m, &steady.p, &cnt, msg, sizeof msg) != QF_OK)
            return fail("sample", msg);
        if ((s + 1) % per_segment == 0 || s + 1 == samples) {
            mca_layer l;
            thickness(&seg.p, y, v0, &l);
            qf_mca_stats_get(m, &st);
            printf("segment %6.2f %6.2f %7.3f %7.3f %8llu %8llu\n", seg.t0 * 1e9, t * 1e9,
                   l.width / d, l.integral / d,
                   (unsigned long long)(st.pair_breaks - seg.breaks),
                   (unsigned long long)(st.pair_welds - seg.welds));
            fflush(stdout);
            qf_mca_profile_free(&seg.p);
            seg.open = 0;
        }
    }
    double wall = now() - wall0;

    /* The window: the second half of the run (whether it is steady is for MSER to say). */
    double *v = malloc(bins * sizeof *v), *mix = malloc(bins * sizeof *v),
           *eps = malloc(bins * sizeof *v), *br = malloc(bins * sizeof *v),
           *wr = malloc(bins * sizeof *v), *ke = malloc(bins * sizeof *v);
    size_t count;
    qf_mca_profile_get(&steady.p, MCA_PROFILE_VELOCITY, v, bins, &count);
    qf_mca_profile_get(&steady.p, MCA_PROFILE_MIXING, mix, bins, &count);
    qf_mca_profile_get(&steady.p, MCA_PROFILE_PLASTIC_STRAIN, eps, bins, &count);
    qf_mca_profile_get(&steady.p, MCA_PROFILE_BREAK_RATE, br, bins, &count);
    qf_mca_profile_get(&steady.p, MCA_PROFILE_WELD_RATE, wr, bins, &count);
    qf_mca_profile_get(&steady.p, MCA_PROFILE_KINETIC_ENERGY, ke, bins, &count);
    double t_end = (double)(samples * per_sample) * dt;
    printf("# window (second half of the run) %.2f .. %.2f ns: row (y - y_interface)/d v/V0 "
           "mixing eps_p break_rate_per_ns weld_rate_per_ns kinetic_J\n",
           steady.t0 * 1e9, t_end * 1e9);
    for (size_t b = 0; b < bins; b++)
        printf("row %3zu %7.2f %8.4f %6.3f %8.5f %9.4f %9.4f %.3e\n", b, (y[b] - y_int) / d,
               v[b] / v0, mix[b], eps[b], br[b] * 1e-9, wr[b] * 1e-9, ke[b]);
    mca_layer l;
    thickness(&steady.p, y, v0, &l);
    qf_mca_stats_get(m, &st);
    uint64_t wb = st.pair_breaks - steady.breaks, ww = st.pair_welds - steady.welds;
    printf("layer: h_10_90 = %.4g m = %.3g d (from %.2f d to %.2f d about the interface); "
           "h_int = %.4g m = %.3g d; eq. (1) %.4g m = %.3g d\n",
           l.width, l.width / d, (l.lower - y_int) / d, (l.upper - y_int) / d, l.integral,
           l.integral / d, eq1, eq1 / d);
    double below, above;
    double h_ref[2] = {l.integral, eq1};
    const char *h_name[2] = {"h_int", "eq. (1) h"};
    for (int k = 0; k < 2; k++) {
        if (isnan(h_ref[k]))
            continue;
        double y_lo = y_int - 3 * h_ref[k], y_hi = y_int + 3 * h_ref[k];
        size_t n_lo = 0, n_hi = 0;
        for (size_t b = 0; b < bins; b++)
            n_lo += !isnan(v[b]) && y[b] < y_lo, n_hi += !isnan(v[b]) && y[b] > y_hi;
        rigidity(y, v, bins, v0, y_lo, y_hi, &below, &above);
        if (n_lo == 0 || n_hi == 0)
            printf("rigid bulk beyond 3 %s = %.3g d: the domain has %zu rows below and %zu "
                   "above (none to test on a side means the domain is too small)\n",
                   h_name[k], 3 * h_ref[k] / d, n_lo, n_hi);
        else
            printf("rigid bulk beyond 3 %s = %.3g d: max |u| below %.4f (%zu rows), max "
                   "|1 - u| above %.4f (%zu rows)\n",
                   h_name[k], 3 * h_ref[k] / d, below, n_lo, above, n_hi);
    }
    double span = t_end - steady.t0;
    printf("switching in the window: %llu breaks, %llu welds (%.4g and %.4g per ns), "
           "welds/breaks = %.3f; since creation %llu breaks, %llu welds; linked pairs %llu\n",
           (unsigned long long)wb, (unsigned long long)ww, wb / span * 1e-9, ww / span * 1e-9,
           wb ? (double)ww / (double)wb : NAN, (unsigned long long)st.pair_breaks,
           (unsigned long long)st.pair_welds, (unsigned long long)st.linked_pairs);
    qf_series_steady_mean sm;
    if (qf_series_steady_mean_of(mu, mu_n, &sm, msg, sizeof msg) == QF_OK)
        printf("friction: steady from %.2f ns (%s), mu = %.4f +- %.4f (%zu blocks of %zu, "
               "plateau %d); shear %.4g Pa; h tau/(eta V0) = %.3g (h_int), h sigma_0/(eta V0) "
               "= %.3g\n",
               (mu_from + (double)sm.steady.start * per_sample * dt) * 1e9,
               sm.steady.steady ? "steady" : "NOT steady in the first half", sm.mean.mean,
               sm.mean.error, sm.mean.blocks, sm.mean.block, sm.mean.plateau,
               sm.mean.mean * full.pressure,
               l.integral * sm.mean.mean * full.pressure / (full.viscosity * fabs(v0)),
               l.integral * full.ultimate_strength / (full.viscosity * fabs(v0)));
    else
        printf("friction: %s\n", msg);
    census(m, n, full.length, d, "end");
    printf("energy: input %.4g J, viscous %.4g, plastic %.4g, released %.4g, absorbed %.4g, "
           "residual %.3g (relative %.2g)\n",
           e.input_work, e.viscous_dissipation, e.plastic_work, e.released_energy,
           e.absorbed_energy, e.residual, e.residual / e.input_work);
    printf("wall %.1f s for %llu steps of %zu automata (%.3g automaton-steps/s)\n", wall,
           (unsigned long long)(samples * per_sample), n,
           (double)(samples * per_sample) * (double)n / wall);
    qf_mca_profile_free(&steady.p);
    free(v), free(mix), free(eps), free(br), free(wr), free(ke);
    free(y), free(mu), free(cnt.buf), free(cnt.breaks), free(cnt.welds);
    qf_mca_destroy(m);
    return 0;
}
