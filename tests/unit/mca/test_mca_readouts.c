/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The friction readouts on synthetic data with known answers (lib/mca/mca_layer.h,
 * mca_profile.h; docs/mca-readouts.md):
 * - layer thickness: a linear ramp (integral = full width = 1.25 x the 10-90 % width, exactly
 *   when the kinks lie on bins), a tanh profile on fine bins (2 atanh(0.8) delta and 3 delta)
 *   and on coarse bins (the integral's discretisation error as derived), empty bins skipped,
 *   a reversed sliding direction, the refusals;
 * - the window accumulator: mean velocity and kinetic energy over samples, mixing against the
 *   majority body at t = 0, mean square vertical displacement per initial row, plastic strain,
 *   break and weld rates from cumulative per-automaton counters (each event half at each end,
 *   the bins summing to the domain's rate), and the refusals that leave the window unchanged;
 * - a friction domain seen by the window: one sample is the domain's own instantaneous
 *   velocity profile, bit for bit; over a short sliding window the base and top bins move at
 *   0 and V0 exactly, nothing has mixed, and the layer measure accepts the profile.
 */
#include <stdlib.h>
#include <string.h>

#include "mca/mca_layer.h"
#include "mca/mca_profile.h"
#include "mca/mca_window.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static void test_layer_linear(void **state)
{
    (void)state;
    /* u = 0 up to y = 10 p, linear to 1 at 30 p, then 1: W = 20 p. */
    const double p = 2.165e-9;
    double y[40], v[40], v0 = 5.0;
    for (size_t k = 0; k < 40; k++) {
        y[k] = (double)k * p;
        double u = ((double)k - 10.0) / 20.0;
        v[k] = v0 * fmin(fmax(u, 0.0), 1.0);
    }
    mca_layer l;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_layer_measure(y, v, 40, v0, &l, msg, sizeof msg), QF_OK, msg);
    assert_close(l.lower, 12 * p, 0, 1e-12);
    assert_close(l.upper, 28 * p, 0, 1e-12);
    assert_close(l.width, 16 * p, 0, 1e-12);
    assert_close(l.integral, 20 * p, 0, 1e-12);
    assert_close(l.integral / l.width, 1.25, 0, 1e-12);
    /* Empty bins inside the ramp change nothing: the profile between the others is linear. */
    v[15] = v[22] = NAN;
    assert_status(qf_mca_layer_measure(y, v, 40, v0, &l, msg, sizeof msg), QF_OK, msg);
    assert_close(l.width, 16 * p, 0, 1e-12);
    assert_close(l.integral, 20 * p, 0, 1e-12);
    /* Sliding the other way: u = v/V0 is the same profile. */
    for (size_t k = 0; k < 40; k++)
        v[k] = -v[k];
    assert_status(qf_mca_layer_measure(y, v, 40, -v0, &l, msg, sizeof msg), QF_OK, msg);
    assert_close(l.width, 16 * p, 0, 1e-12);
    assert_close(l.integral, 20 * p, 0, 1e-12);
}

/* u = (1 + tanh((y - c)/delta))/2 on bins of pitch p from -half to +half about c. */
static double tanh_layer(double delta, double p, double shift, double *width)
{
    size_t n = (size_t)(30 * delta / p) + 1;
    double *y = malloc(n * sizeof *y), *v = malloc(n * sizeof *v);
    for (size_t k = 0; k < n; k++) {
        y[k] = (double)k * p;
        v[k] = 0.5 * (1 + tanh((y[k] - 15 * delta - shift) / delta));
    }
    mca_layer l;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_layer_measure(y, v, n, 1.0, &l, msg, sizeof msg), QF_OK, msg);
    free(y);
    free(v);
    *width = l.width;
    return l.integral;
}

static void test_layer_tanh(void **state)
{
    (void)state;
    const double delta = 3e-9, w_exact = 2 * atanh(0.8) * delta, h_exact = 3 * delta;
    double w, h = tanh_layer(delta, delta / 50, 0.3 * delta / 50, &w);
    /* Linear interpolation on bins of delta/50: the crossings move by ~ (p^2/8)|u''/u'|
     * ~ 1e-4 delta, the integral by p^2/(3 delta) = 4e-5 relative (below). */
    assert_close(w, w_exact, 0, 1e-4);
    assert_close(h, h_exact, 0, 1e-4);
    /* On coarse bins the integral of the interpolated profile is high by p^2/(3 delta) to
     * leading order (6 Int (1 - 2u) e dy with the interpolation error e = (p^2/12) u'' on
     * average, the chord above a convex curve, and Int (1 - 2u) u'' dy = 2 Int u'^2 dy =
     * 2/(3 delta)): +0.44 % at p = delta/5, whatever the position of the bins. */
    for (int s = 0; s < 4; s++) {
        double p = delta / 5;
        h = tanh_layer(delta, p, 0.25 * s * p, &w);
        print_message("# tanh, bins of delta/5 shifted by %.2f bin: h_int/3 delta - 1 = %.5f "
                      "(predicted %.5f), width/exact - 1 = %.5f\n",
                      0.25 * s, h / h_exact - 1, (p * p) / (3 * delta) / h_exact,
                      w / w_exact - 1);
        assert_close(h / h_exact - 1, (p * p) / (3 * delta) / h_exact, 1e-4, 0);
    }
}

static void test_layer_refusals(void **state)
{
    (void)state;
    double y[4] = {0, 1, 2, 3}, v[4] = {0, 0.3, 0.7, 1};
    mca_layer l;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_int_equal(qf_mca_layer_measure(y, v, 4, 0.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "sliding velocity 0"));
    double ybad[4] = {0, 1, 1, 3};
    assert_int_equal(qf_mca_layer_measure(ybad, v, 4, 1.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "height 2"));
    /* The whole profile above 0.1 V0: the lower edge of the layer is outside it. */
    double vhigh[4] = {0.2, 0.5, 0.8, 1};
    assert_int_equal(qf_mca_layer_measure(y, vhigh, 4, 1.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "u = 0.2 at its lowest"));
    double vlow[4] = {0, 0.5, 0.8, 0.85};
    assert_int_equal(qf_mca_layer_measure(y, vlow, 4, 1.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    double vnan[4] = {NAN, NAN, NAN, 1};
    assert_int_equal(qf_mca_layer_measure(y, vnan, 4, 1.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "1 bins"));
    double vinf[4] = {0, INFINITY, 0.5, 1};
    assert_int_equal(qf_mca_layer_measure(y, vinf, 4, 1.0, &l, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "velocity 1"));
}

/* A block of R rows of C automata at heights r p: rows 0 .. 4 body 2 (lower), 5 .. 9 body 1. */
enum { R = 10, C = 8, N = R * C };
static const double P = 2e-9, MASS = 3e-22, INERTIA = 5e-40;

typedef struct block {
    double y0[N], y[N], vx[N], vy[N], omega[N], eps[N];
    int32_t body[N], row[N];
    uint64_t breaks[N], welds[N];
    mca_profile_layout layout;
} block;

static void block_init(block *b)
{
    memset(b, 0, sizeof *b);
    for (size_t i = 0; i < N; i++) {
        int32_t r = (int32_t)(i / C);
        b->row[i] = r;
        b->body[i] = r < 5 ? 2 : 1;
        b->y0[i] = b->y[i] = r * P;
    }
    b->layout = (mca_profile_layout){.n = N, .bins = R, .origin = 0, .pitch = P,
                                     .mass = MASS, .inertia = INERTIA, .y0 = b->y0,
                                     .body = b->body, .row = b->row, .rows = R};
}

/* A fresh block and a window over it. */
static void start(block *b, mca_profile *p)
{
    block_init(b);
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_profile_init(p, &b->layout, msg, sizeof msg), QF_OK, msg);
}

static mca_profile_sample sample_of(block *b, double t, int counters)
{
    return (mca_profile_sample){.time = t, .y = b->y, .vx = b->vx, .vy = b->vy,
                                .omega = b->omega, .plastic_strain = b->eps,
                                .breaks = counters ? b->breaks : NULL,
                                .welds = counters ? b->welds : NULL};
}

static void get(const mca_profile *p, int which, double *out, size_t expect)
{
    size_t count = 0;
    assert_int_equal(qf_mca_profile_get(p, which, NULL, 0, &count), QF_OK);
    assert_int_equal(count, expect);
    assert_int_equal(qf_mca_profile_get(p, which, out, count, &count), QF_OK);
}

static void test_profile_velocity_energy(void **state)
{
    (void)state;
    static block b;
    mca_profile p;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    start(&b, &p);
    /* Two samples: vx = a r, then 2 a r, vy = 1 m/s, omega = 1e9 rad/s, eps_p = 0.01 r; the
     * heights jitter by less than half a pitch (the same bins). */
    const double a = 0.5, w = 1e9;
    for (int s = 1; s <= 2; s++) {
        for (size_t i = 0; i < N; i++) {
            b.vx[i] = s * a * b.row[i];
            b.vy[i] = 1.0;
            b.omega[i] = w;
            b.eps[i] = 0.01 * b.row[i];
            b.y[i] = b.y0[i] + (s == 1 ? 0.49 : -0.49) * P * ((i % 3) - 1.0);
        }
        assert_status(qf_mca_profile_add(&p, &(mca_profile_sample){.time = s * 1e-9,
                                                                     .y = b.y, .vx = b.vx,
                                                                     .vy = b.vy,
                                                                     .omega = b.omega,
                                                                     .plastic_strain = b.eps},
                                         msg, sizeof msg),
                      QF_OK, msg);
    }
    double v[R], ke[R], occ[R], eps[R], mix[R], rate[R];
    get(&p, MCA_PROFILE_VELOCITY, v, R);
    get(&p, MCA_PROFILE_KINETIC_ENERGY, ke, R);
    get(&p, MCA_PROFILE_OCCUPANCY, occ, R);
    get(&p, MCA_PROFILE_PLASTIC_STRAIN, eps, R);
    get(&p, MCA_PROFILE_MIXING, mix, R);
    get(&p, MCA_PROFILE_BREAK_RATE, rate, R);
    for (int r = 0; r < R; r++) {
        double v1 = a * r, v2 = 2 * a * r;
        double k = 0.5 * MASS * (0.5 * (v1 * v1 + v2 * v2) + 1.0) + 0.5 * INERTIA * w * w;
        assert_close(v[r], 1.5 * a * r, 0, 1e-15);
        assert_close(ke[r], k, 0, 1e-14);
        assert_close(occ[r], C, 0, 0);
        assert_close(eps[r], 0.01 * r, 1e-18, 1e-15);
        assert_close(mix[r], 0, 0, 0);
        assert_true(isnan(rate[r])); /* no counters: no rates */
    }
    /* Out of the bins: below the first counts in the first, above the last in the last. */
    qf_mca_profile_free(&p);
    assert_status(qf_mca_profile_init(&p, &b.layout, msg, sizeof msg), QF_OK, msg);
    for (size_t i = 0; i < N; i++) {
        b.y[i] = b.row[i] < 5 ? -7 * P : 20 * P;
        b.vx[i] = b.row[i] < 5 ? 0.0 : 5.0;
    }
    assert_status(qf_mca_profile_add(&p, &(mca_profile_sample){.time = 0, .y = b.y,
                                                                 .vx = b.vx, .vy = b.vy},
                                     msg, sizeof msg),
                  QF_OK, msg);
    get(&p, MCA_PROFILE_OCCUPANCY, occ, R);
    get(&p, MCA_PROFILE_VELOCITY, v, R);
    assert_close(occ[0], N / 2, 0, 0);
    assert_close(occ[R - 1], N / 2, 0, 0);
    assert_close(v[R - 1], 5.0, 0, 0);
    assert_true(isnan(v[4])); /* an empty bin */
    qf_mca_profile_free(&p);
}

static void test_profile_mixing_displacement(void **state)
{
    (void)state;
    static block b;
    mca_profile p;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    start(&b, &p);
    /* Sample 1: two automata of row 4 (lower body) move up to row 6, two of row 6 (upper)
     * down to row 4. Sample 2: all back in place. */
    size_t up[2] = {4 * C + 1, 4 * C + 5}, down[2] = {6 * C + 2, 6 * C + 3};
    for (int k = 0; k < 2; k++) {
        b.y[up[k]] = 6 * P;
        b.y[down[k]] = 4 * P;
    }
    assert_status(qf_mca_profile_add(&p, &(mca_profile_sample){.time = 0, .y = b.y,
                                                                 .vx = b.vx, .vy = b.vy},
                                     msg, sizeof msg),
                  QF_OK, msg);
    memcpy(b.y, b.y0, sizeof b.y);
    assert_status(qf_mca_profile_add(&p, &(mca_profile_sample){.time = 1, .y = b.y,
                                                                 .vx = b.vx, .vy = b.vy},
                                     msg, sizeof msg),
                  QF_OK, msg);
    double mix[R], msd[R];
    get(&p, MCA_PROFILE_MIXING, mix, R);
    get(&p, MCA_PROFILE_ROW_DISPLACEMENT, msd, R);
    for (int r = 0; r < R; r++) {
        /* Rows 4 and 6: 2 foreign of C in one sample of two; rows 4 and 6 moved 2 automata by
         * 2 pitches in one sample of two. */
        double m = (r == 4 || r == 6) ? 2.0 / C / 2 : 0.0;
        double d = (r == 4 || r == 6) ? 2 * (2 * P) * (2 * P) / C / 2 : 0.0;
        assert_close(mix[r], m, 0, 1e-15);
        assert_close(msd[r], d, 0, 1e-15);
    }
    qf_mca_profile_free(&p);
    /* The majority at t = 0 decides, not the body's side: a bin whose automata are 5 of
     * body 1 and 3 of body 2 at t = 0 has mixing 3/8 while they stay. */
    block_init(&b);
    for (size_t c = 0; c < 3; c++)
        b.body[5 * C + c] = 2;
    assert_status(qf_mca_profile_init(&p, &b.layout, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_profile_add(&p, &(mca_profile_sample){.time = 0, .y = b.y,
                                                                 .vx = b.vx, .vy = b.vy},
                                     msg, sizeof msg),
                  QF_OK, msg);
    get(&p, MCA_PROFILE_MIXING, mix, R);
    assert_close(mix[5], 3.0 / C, 0, 1e-15);
    assert_close(mix[4], 0, 0, 0);
    qf_mca_profile_free(&p);
}

static void test_profile_rates(void **state)
{
    (void)state;
    static block b;
    mca_profile p;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    start(&b, &p);
    /* The baseline: counters from before the window (not counted). */
    for (size_t i = 0; i < N; i++)
        b.breaks[i] = b.welds[i] = 7;
    mca_profile_sample s = sample_of(&b, 1e-9, 1);
    assert_status(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_OK, msg);
    /* By t = 2 ns: one break between an automaton of row 3 and one of row 7; one weld of two
     * automata of row 5. By t = 5 ns: two more breaks of a pair in row 5. */
    b.breaks[3 * C]++;
    b.breaks[7 * C + 1]++;
    b.welds[5 * C]++;
    b.welds[5 * C + 1]++;
    s.time = 2e-9;
    assert_status(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_OK, msg);
    b.breaks[5 * C + 2] += 2;
    b.breaks[5 * C + 3] += 2;
    s.time = 5e-9;
    assert_status(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_OK, msg);
    double br[R], wr[R], span = 4e-9;
    get(&p, MCA_PROFILE_BREAK_RATE, br, R);
    get(&p, MCA_PROFILE_WELD_RATE, wr, R);
    double total_b = 0, total_w = 0;
    for (int r = 0; r < R; r++) {
        double eb = r == 3 || r == 7 ? 0.5 / span : r == 5 ? 2.0 / span : 0.0;
        double ew = r == 5 ? 1.0 / span : 0.0;
        assert_close(br[r], eb, 0, 1e-15);
        assert_close(wr[r], ew, 0, 1e-15);
        total_b += br[r];
        total_w += wr[r];
    }
    assert_close(total_b * span, 3.0, 0, 1e-15); /* three breaks in the window */
    assert_close(total_w * span, 1.0, 0, 1e-15);
    /* Refusals leave the window as it was. */
    b.breaks[0]--;
    s.time = 6e-9;
    assert_int_equal(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "automaton 0 decreased"));
    b.breaks[0]++;
    s.time = 5e-9;
    assert_int_equal(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "after the previous"));
    mca_profile_sample none = sample_of(&b, 7e-9, 0);
    assert_int_equal(qf_mca_profile_add(&p, &none, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "every sample"));
    s.time = 8e-9;
    b.y[17] = NAN;
    assert_int_equal(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "automaton 17"));
    get(&p, MCA_PROFILE_BREAK_RATE, br, R);
    assert_close(br[5], 2.0 / span, 0, 1e-15);
    assert_int_equal(p.samples, 3);
    size_t count;
    assert_int_equal(qf_mca_profile_get(&p, MCA_PROFILE_VELOCITY, br, R - 1, &count),
                     QF_ERR_BUFFER_TOO_SMALL);
    assert_int_equal(qf_mca_profile_get(&p, MCA_PROFILE_READOUTS, br, R, &count),
                     QF_ERR_INVALID_ARGUMENT);
    qf_mca_profile_free(&p);
}

/* Windows laid end to end (qf_mca_profile_continue) and merged give the readouts of one
 * window over the same samples: means over all of them, rates over the whole span with no
 * event lost at the seams. */
static void test_profile_parts_merge(void **state)
{
    (void)state;
    static block b;
    mca_profile whole, parts[3], merged;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    start(&b, &whole);
    for (int k = 0; k < 3; k++)
        assert_status(qf_mca_profile_init(&parts[k], &b.layout, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_profile_init(&merged, &b.layout, msg, sizeof msg), QF_OK, msg);
    for (int t = 0; t < 9; t++) {
        /* Samples 0-2 in part 0, 3-5 in part 1, 6-8 in part 2; events in every interval,
         * the seams included. */
        int k = t / 3;
        if (t % 3 == 0 && k > 0)
            qf_mca_profile_continue(&parts[k], &parts[k - 1]);
        for (size_t i = 0; i < N; i++) {
            b.vx[i] = (double)(t + 1) * (double)b.row[i];
            b.y[i] = b.y0[i] + 0.1 * P * sin((double)(t * (int)i));
            b.eps[i] = 1e-3 * (double)t;
        }
        b.breaks[(size_t)t * C] += 2;
        b.welds[(size_t)t * C + 1] += 1;
        mca_profile_sample s = sample_of(&b, 1e-9 * (t + 1), 1);
        assert_status(qf_mca_profile_add(&whole, &s, msg, sizeof msg), QF_OK, msg);
        assert_status(qf_mca_profile_add(&parts[k], &s, msg, sizeof msg), QF_OK, msg);
    }
    for (int k = 0; k < 3; k++)
        qf_mca_profile_merge(&merged, &parts[k]);
    assert_int_equal(merged.samples, 9);
    assert_close(merged.first_time, whole.first_time, 0, 0);
    assert_close(merged.last_time, whole.last_time, 0, 0);
    for (int which = 0; which < MCA_PROFILE_READOUTS; which++) {
        double a[R], m[R]; /* R bins and R initial rows */
        get(&whole, which, a, R);
        get(&merged, which, m, R);
        for (size_t r = 0; r < R; r++) {
            if (isnan(a[r])) {
                assert_true(isnan(m[r]));
                continue;
            }
            assert_close(m[r], a[r], 1e-300, 1e-13);
        }
    }
    /* The later parts alone: their rates start at the seam, the previous part's last sample. */
    mca_profile tail;
    assert_status(qf_mca_profile_init(&tail, &b.layout, msg, sizeof msg), QF_OK, msg);
    qf_mca_profile_merge(&tail, &parts[1]);
    qf_mca_profile_merge(&tail, &parts[2]);
    double br[R], total = 0.0;
    get(&tail, MCA_PROFILE_BREAK_RATE, br, R);
    for (int r = 0; r < R; r++)
        total += br[r];
    /* Samples 3-8, from the seam at sample 2 (3 ns) to 9 ns: one automaton's counter rose by
     * 2 at each of the 6 samples, each event counting half at each of its automata: 6 breaks
     * in 6 ns. */
    assert_close(total, 6.0 / 6e-9, 0, 1e-13);
    qf_mca_profile_free(&tail);
    qf_mca_profile_free(&merged);
    for (int k = 0; k < 3; k++)
        qf_mca_profile_free(&parts[k]);
    qf_mca_profile_free(&whole);
}

static void test_profile_layout_refusals(void **state)
{
    (void)state;
    static block b;
    block_init(&b);
    mca_profile p;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    mca_profile_layout l = b.layout;
    l.pitch = 0;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "pitch = 0"));
    l = b.layout;
    l.bins = 0;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "bins = 0"));
    l = b.layout;
    b.row[12] = R;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "automaton 12 has row 10"));
    b.row[12] = 1;
    b.body[3] = -1;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "automaton 3 has body -1"));
    b.body[3] = 2;
    b.y0[5] = INFINITY;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "automaton 5"));
    l.y0 = NULL;
    assert_int_equal(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_ERR_NULL_ARGUMENT);
    qf_mca_profile_free(&p); /* an accumulator that failed to start frees as empty */
}

static void test_window_of_a_domain(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 8;
    c.rows = 12;
    c.velocity_noise = 2.0;
    c.ramp_time = 0;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    mca_profile_layout l;
    assert_status(qf_mca_window_layout(m, &l, msg, sizeof msg), QF_OK, msg);
    mca_profile p;
    assert_status(qf_mca_profile_init(&p, &l, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_step(m, 50), QF_OK, qf_mca_last_error(m));
    mca_profile_sample s;
    qf_mca_window_sample(m, &s);
    assert_status(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_OK, msg);
    double mine[12], theirs[12], occ[12];
    size_t count;
    get(&p, MCA_PROFILE_VELOCITY, mine, 12);
    assert_status(qf_mca_copy_array(m, QF_MCA_VELOCITY_PROFILE, theirs, 12, &count), QF_OK,
                  "profile");
    assert_memory_equal(mine, theirs, sizeof mine);
    for (int k = 0; k < 20; k++) {
        assert_status(qf_mca_step(m, 10), QF_OK, qf_mca_last_error(m));
        qf_mca_window_sample(m, &s);
        assert_status(qf_mca_profile_add(&p, &s, msg, sizeof msg), QF_OK, msg);
    }
    double mix[12];
    get(&p, MCA_PROFILE_VELOCITY, mine, 12);
    get(&p, MCA_PROFILE_MIXING, mix, 12);
    get(&p, MCA_PROFILE_OCCUPANCY, occ, 12);
    assert_close(mine[0], 0.0, 0, 0);
    assert_close(mine[11], c.velocity, 0, 1e-15);
    for (int r = 0; r < 12; r++) {
        assert_close(mix[r], 0.0, 0, 0);
        assert_close(occ[r], 8, 0, 0);
    }
    double y[12];
    for (int r = 0; r < 12; r++)
        y[r] = r * l.pitch;
    mca_layer layer;
    assert_status(qf_mca_layer_measure(y, mine, 12, c.velocity, &layer, msg, sizeof msg), QF_OK,
                  msg);
    assert_true(layer.width > 0 && layer.integral > 0);
    qf_mca_profile_free(&p);
    qf_mca_destroy(m);
    /* The periodic boundary has no interface to profile. */
    qf_mca_config_set_string(&c, "boundary", "periodic");
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(qf_mca_window_layout(m, &l, msg, sizeof msg), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(msg, "boundary = friction"));
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_layer_linear),
        cmocka_unit_test(test_layer_tanh),
        cmocka_unit_test(test_layer_refusals),
        cmocka_unit_test(test_profile_velocity_energy),
        cmocka_unit_test(test_profile_mixing_displacement),
        cmocka_unit_test(test_profile_rates),
        cmocka_unit_test(test_profile_parts_merge),
        cmocka_unit_test(test_profile_layout_refusals),
        cmocka_unit_test(test_window_of_a_domain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
