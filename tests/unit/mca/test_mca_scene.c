/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The friction scene (lib/mca/mca_scene.h; docs/mca-scene.md):
 * - the rough interface: the domain holds exactly the scene's sites, in site order; every
 *   column of sites goes base, lower body, gap, upper body, top; no linked pair joins the two
 *   bodies; both surfaces remove automata; the scene is the same in units of d at
 *   d = 2.5 nm and 10 nm (roughness is given in diameters), and another seed gives another;
 * - a rough domain steps, and one call of n steps gives the bits of n calls of one;
 * - refusals naming roughness: the periodic boundary, a domain too short for the wavelengths,
 *   roughness that would cut into a body's bulk rows;
 * - the absorbing band: after one step the velocities of its rows are those of the same
 *   domain without it times exp(-rate(row) dt), the rate falling linearly from the base, and
 *   nothing else differs; with it one call of n steps gives the bits of n calls of one; the
 *   automatic rate 2 c_p/(band height); refusals;
 * - the presets: fig2 and soft hold the values they promise (eq. (1) gives 3.7 nm and
 *   44.6 nm = 4.5 d from them), validate and create; an unknown name or an old struct is
 *   refused and changes nothing.
 */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_domain.h"
#include "mca/mca_scene.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca_config rough(double d, int64_t seed)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.diameter = d;
    c.columns = 40;
    c.rows = 24;
    c.roughness = 0.8;
    c.roughness_seed = seed;
    return c;
}

static qf_mca *create(const qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static void test_rough_sites(void **state)
{
    (void)state;
    qf_mca_config c = rough(2.5e-9, 1), full = c;
    qf_mca *m = create(&c);
    assert_status(qf_mca_get_config(m, &full), QF_OK, "config");
    mca_sites s;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_scene_sites(&full, &s, msg, sizeof msg), QF_OK, msg);
    size_t nc = 40, nr = 24;
    assert_int_equal(m->n, s.kept);
    assert_true(s.kept < s.count);
    /* The automata are the kept sites in site order. */
    double d = c.diameter, pitch = d * sqrt(3.0) / 2;
    size_t k = 0, lower = 0, upper = 0;
    for (size_t r = 0; r < nr; r++)
        for (size_t col = 0; col < nc; col++) {
            int32_t b = s.body[r * nc + col];
            if (b < 0)
                continue;
            assert_int_equal(m->body[k], b);
            assert_int_equal(m->row[k], r);
            assert_close(m->x0[k], (col + 0.5 * (r % 2)) * d, 1e-25, 1e-15);
            assert_close(m->y0[k], r * pitch, 1e-25, 1e-15);
            lower += b == QF_MCA_BODY_LOWER;
            upper += b == QF_MCA_BODY_UPPER;
            k++;
        }
    /* The flat scene has (nr/2 - 1) nc sites in each body: both rough surfaces take some. */
    print_message("# rough 0.8 d: %zu of %zu sites kept; lower %zu, upper %zu of %zu each; "
                  "surfaces from %.2f to %.2f rows\n",
                  s.kept, s.count, lower, upper, (nr / 2 - 1) * nc, s.lower_min / pitch,
                  s.upper_max / pitch);
    assert_true(lower < (nr / 2 - 1) * nc && upper < (nr / 2 - 1) * nc);
    /* Going up a column of sites (rows of one parity share x): base, lower, empty, upper, top,
     * each at most once and in this order. */
    for (size_t col = 0; col < nc; col++)
        for (size_t parity = 0; parity < 2; parity++) {
            static const int32_t order[] = {QF_MCA_BODY_BASE, QF_MCA_BODY_LOWER, -1,
                                            QF_MCA_BODY_UPPER, QF_MCA_BODY_TOP};
            size_t stage = 0;
            for (size_t r = parity; r < nr; r += 2) {
                int32_t b = r == 0 ? QF_MCA_BODY_BASE : s.body[r * nc + col];
                while (stage < 5 && order[stage] != b)
                    stage++;
                assert_true(stage < 5);
            }
        }
    /* No linked pair joins the two bodies. */
    size_t count = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_PAIRS, NULL, 0, &count), QF_OK, "pairs");
    double *pairs = malloc(count * sizeof *pairs);
    assert_status(qf_mca_copy_array(m, QF_MCA_PAIRS, pairs, count, &count), QF_OK, "pairs");
    for (size_t b = 0; b < count / 5; b++) {
        int32_t bi = m->body[(size_t)pairs[5 * b]], bj = m->body[(size_t)pairs[5 * b + 1]];
        assert_false((bi == QF_MCA_BODY_LOWER && bj == QF_MCA_BODY_UPPER) ||
                     (bi == QF_MCA_BODY_UPPER && bj == QF_MCA_BODY_LOWER));
    }
    free(pairs);
    /* In units of d: the same scene at d = 10 nm; another seed, another scene. */
    qf_mca_config c10 = rough(10e-9, 1), c2 = rough(2.5e-9, 2), f10 = c10, f2 = c2;
    qf_mca *m10 = create(&c10), *m2 = create(&c2);
    qf_mca_get_config(m10, &f10);
    qf_mca_get_config(m2, &f2);
    mca_sites s10, s2;
    assert_status(qf_mca_scene_sites(&f10, &s10, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_scene_sites(&f2, &s2, msg, sizeof msg), QF_OK, msg);
    assert_memory_equal(s.body, s10.body, s.count * sizeof *s.body);
    assert_true(memcmp(s.body, s2.body, s.count * sizeof *s.body) != 0);
    qf_mca_scene_sites_free(&s);
    qf_mca_scene_sites_free(&s10);
    qf_mca_scene_sites_free(&s2);
    qf_mca_destroy(m);
    qf_mca_destroy(m10);
    qf_mca_destroy(m2);
}

/* One call of 60 steps and 60 calls of one give the same bits. */
static void assert_split_invariant(const qf_mca_config *c)
{
    qf_mca *a = create(c), *b = create(c);
    assert_status(qf_mca_step(a, 60), QF_OK, qf_mca_last_error(a));
    for (int k = 0; k < 60; k++)
        assert_status(qf_mca_step(b, 1), QF_OK, qf_mca_last_error(b));
    uint64_t ha, hb;
    qf_mca_state_hash(a, &ha);
    qf_mca_state_hash(b, &hb);
    assert_true(ha == hb);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void test_rough_steps(void **state)
{
    (void)state;
    qf_mca_config c = rough(2.5e-9, 3);
    c.velocity_noise = 1.0;
    assert_split_invariant(&c);
}

static void test_refusals(void **state)
{
    (void)state;
    qf_mca_config c = rough(2.5e-9, 1);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_mca_config_set_string(&c, "boundary", "periodic");
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(msg, "'roughness' = 0.8"));
    assert_non_null(strstr(msg, "boundary = friction"));
    c = rough(2.5e-9, 1);
    c.columns = 16;
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(msg, "'columns' = 16"));
    c = rough(2.5e-9, 1);
    c.rows = 12;
    c.roughness = 3;
    assert_int_equal(qf_mca_config_validate(&c), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_mca_config_last_error(&c), "use more rows or less roughness"));
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_null(m);
    assert_int_equal(qf_mca_config_set(&c, "roughness", -0.1), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_mca_config_set(&c, "roughness_hurst", 0), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_mca_config_set(&c, "roughness_seed", 0), QF_ERR_OUT_OF_RANGE);
}

static void test_band_one_step(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 10;
    c.rows = 16;
    c.velocity_noise = 2.0;
    qf_mca_config b = c;
    b.absorbing_rows = 3;
    qf_mca *plain = create(&c), *band = create(&b);
    qf_mca_config full = b;
    qf_mca_get_config(band, &full);
    /* Automatic rate: 2 c_p over the band's height. */
    double E = c.youngs_modulus, nu = c.poisson_ratio;
    double cp = sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / c.density);
    assert_close(full.absorbing_rate, 2 * cp / (3 * c.diameter * sqrt(3.0) / 2), 0, 1e-12);
    assert_status(qf_mca_step(plain, 1), QF_OK, qf_mca_last_error(plain));
    assert_status(qf_mca_step(band, 1), QF_OK, qf_mca_last_error(band));
    size_t damped = 0;
    double taken = 0.0; /* the kinetic energy the band took out of the undamped velocities */
    for (size_t k = 0; k < plain->n; k++) {
        int32_t r = plain->row[k];
        if (r >= 1 && r <= 3) {
            taken += 0.5 * band->coeffs.m *
                         (plain->vx[k] * plain->vx[k] + plain->vy[k] * plain->vy[k] -
                          band->vx[k] * band->vx[k] - band->vy[k] * band->vy[k]) +
                     0.5 * band->coeffs.J *
                         (plain->omega[k] * plain->omega[k] - band->omega[k] * band->omega[k]);
            double f = exp(-full.absorbing_rate * (1.0 - (r - 1) / 3.0) * full.dt);
            assert_close(band->vx[k], plain->vx[k] * f, 0, 1e-15);
            assert_close(band->vy[k], plain->vy[k] * f, 0, 1e-15);
            assert_close(band->omega[k], plain->omega[k] * f, 0, 1e-15);
            damped += band->vx[k] != plain->vx[k];
        } else {
            assert_true(band->vx[k] == plain->vx[k] && band->vy[k] == plain->vy[k] &&
                        band->omega[k] == plain->omega[k]);
        }
        assert_true(band->x[k] == plain->x[k] && band->y[k] == plain->y[k]);
    }
    assert_int_equal(damped, 3 * 10);
    /* The energy ledger books what the band takes out as dissipated. */
    qf_mca_energy e = {.struct_size = sizeof e}, e0 = {.struct_size = sizeof e0};
    assert_status(qf_mca_energy_get(band, &e), QF_OK, qf_mca_last_error(band));
    assert_status(qf_mca_energy_get(plain, &e0), QF_OK, qf_mca_last_error(plain));
    assert_true(taken > 0 && e0.absorbed_energy == 0.0);
    assert_close(e.absorbed_energy, taken, 0, 1e-9);
    assert_close(e.dissipated_energy - e0.dissipated_energy, taken, 0, 1e-9);
    qf_mca_destroy(plain);
    qf_mca_destroy(band);
}

static void test_band_steps_and_refusals(void **state)
{
    (void)state;
    qf_mca_config c = rough(2.5e-9, 4);
    c.velocity_noise = 1.0;
    c.absorbing_rows = 4;
    c.absorbing_rate = 5e11;
    assert_split_invariant(&c);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    /* rows = 24 rough: the lower body's rows 1 .. 11 less 2 bulk rows. */
    c.absorbing_rows = 10;
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(msg, "'absorbing_rows' = 10"));
    assert_non_null(strstr(msg, "at most 9 rows"));
    c.roughness = 0;
    c.absorbing_rows = 11;
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    qf_mca_config_set_string(&c, "boundary", "periodic");
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(msg, "'absorbing_rows' = 11"));
    assert_int_equal(qf_mca_config_set(&c, "absorbing_rate", 0), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_mca_config_set(&c, "absorbing_rows", -1), QF_ERR_OUT_OF_RANGE);
}

static void test_presets(void **state)
{
    (void)state;
    static const struct {
        const char *name;
        double sigma0, pressure, v0, d, eq1;
        int64_t columns, rows;
    } want[] = {{"fig2", 552e6, 382.5e6, 5, 2.5e-9, 3.71e-9, 64, 48},
                {"soft", 92e6, 60e6, 10, 10e-9, 44.6e-9, 32, 40}};
    for (size_t k = 0; k < 2; k++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        assert_status(qf_mca_config_set_preset(&c, want[k].name), QF_OK,
                      qf_mca_config_last_error(&c));
        assert_close(c.ultimate_strength, want[k].sigma0, 0, 0);
        assert_close(c.yield_stress, want[k].sigma0 / 1.15, 0, 1e-15);
        assert_close(c.elastic_limit, 0.6375 * want[k].sigma0 / 1.15, 0, 1e-15);
        assert_close(c.pressure, want[k].pressure, 0, 0);
        assert_close(c.velocity, want[k].v0, 0, 0);
        assert_close(c.diameter, want[k].d, 0, 0);
        assert_int_equal(c.columns, want[k].columns);
        assert_int_equal(c.rows, want[k].rows);
        assert_close(c.roughness, 0.8, 0, 0);
        assert_int_equal(c.plasticity, QF_MCA_PLASTICITY_RADIAL_RETURN);
        assert_int_equal(c.absorbing_rows, 4);
        /* Eq. (1), h = eta V0/sigma_0, to the digits the paper's numbers carry. */
        assert_close(c.viscosity * c.velocity / c.ultimate_strength, want[k].eq1, 0, 2e-3);
        assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
        qf_mca *m = create(&c);
        qf_mca_destroy(m);
    }
    qf_mca_config c, before;
    qf_mca_config_init(&c);
    before = c;
    assert_int_equal(qf_mca_config_set_preset(&c, "fig3"), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(qf_mca_config_last_error(&c), "'fig3': unknown; the presets are "
                                                         "fig2 and soft"));
    memset(c.last_error, 0, sizeof c.last_error); /* the message aside, nothing changed */
    assert_memory_equal(&c, &before, sizeof c);
    assert_int_equal(qf_mca_config_set_preset(&c, NULL), QF_ERR_INVALID_ARGUMENT);
    assert_int_equal(qf_mca_config_set_preset(NULL, "fig2"), QF_ERR_NULL_ARGUMENT);
    /* A config of the first release's size cannot hold the roughness and the band. */
    qf_mca_config old;
    assert_status(qf_mca_config_init_sized(&old, offsetof(qf_mca_config, plasticity)), QF_OK,
                  "init");
    assert_int_equal(qf_mca_config_set_preset(&old, "soft"), QF_ERR_ABI_MISMATCH);
    assert_close(old.diameter, 2.5e-9, 0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rough_sites),
        cmocka_unit_test(test_rough_steps),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_band_one_step),
        cmocka_unit_test(test_band_steps_and_refusals),
        cmocka_unit_test(test_presets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
