/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checkpoints of the MCA domain: the friction set-up (rigid top, contacts that form, break
 * and are rebuilt) and a plastic one, saved part-way and loaded, go on bit for bit: the state
 * hash, the observation and the counters after more steps equal the uninterrupted run's; a
 * clone is independent; a strained periodic block keeps its box.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static qf_mca *make(const char *boundary, const char *plasticity)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_int_equal(qf_mca_config_set_string(&c, "boundary", boundary), QF_OK);
    assert_int_equal(qf_mca_config_set_string(&c, "plasticity", plasticity), QF_OK);
    assert_int_equal(qf_mca_config_set(&c, "columns", 8), QF_OK);
    assert_int_equal(qf_mca_config_set(&c, "rows", 8), QF_OK);
    if (strcmp(boundary, "friction") == 0) {
        assert_int_equal(qf_mca_config_set(&c, "velocity", 20.0), QF_OK);
        assert_int_equal(qf_mca_config_set(&c, "ramp_time", 0.0), QF_OK);
    }
    assert_int_equal(qf_mca_config_set(&c, "velocity_noise", 0.5), QF_OK);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

QF_TEST_DEFINE_HASH_OF(mca)

QF_TEST_DEFINE_RELOAD(mca)

static void assert_same_run(qf_mca *a, qf_mca *b, const char *what)
{
    qf_observation oa = {.struct_size = sizeof oa}, ob = {.struct_size = sizeof ob};
    qf_mca_stats sa = {.struct_size = sizeof sa}, sb = {.struct_size = sizeof sb};
    assert_int_equal(qf_mca_observe(a, &oa), QF_OK);
    assert_int_equal(qf_mca_observe(b, &ob), QF_OK);
    assert_int_equal(qf_mca_stats_get(a, &sa), QF_OK);
    assert_int_equal(qf_mca_stats_get(b, &sb), QF_OK);
    if (hash_of(a) != hash_of(b) || memcmp(&oa, &ob, sizeof oa) != 0 ||
        memcmp(&sa, &sb, sizeof sa) != 0) {
        print_error("%s: the restarted run left the uninterrupted one\n", what);
        fail();
    }
}

static void restart(const char *boundary, const char *plasticity, uint64_t before,
                    uint64_t after)
{
    qf_mca *a = make(boundary, plasticity);
    assert_status(qf_mca_step(a, before), QF_OK, qf_mca_last_error(a));
    qf_mca *b = reload(a);
    assert_same_run(a, b, "at the load");
    qf_mca_stats st = {.struct_size = sizeof st};
    assert_int_equal(qf_mca_stats_get(a, &st), QF_OK);
    uint64_t rebuilds = st.neighbour_rebuilds;
    assert_status(qf_mca_step(a, after), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, after), QF_OK, qf_mca_last_error(b));
    assert_int_equal(qf_mca_stats_get(a, &st), QF_OK);
    print_message("# %s, %s: %llu rebuilds, %llu contacts\n", boundary, plasticity,
                  (unsigned long long)st.neighbour_rebuilds, (unsigned long long)st.contacts);
    assert_true(st.neighbour_rebuilds > rebuilds); /* the lists were rebuilt after the load */
    assert_same_run(a, b, boundary);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void test_friction_restart_is_bit_identical(void **state)
{
    (void)state;
    restart("friction", "none", 400, 600);
}

static void test_plastic_restart_is_bit_identical(void **state)
{
    (void)state;
    restart("friction", "radial_return", 300, 300);
}

/* Every material feature on at once, with thresholds low enough that pairs yield, break and
 * weld in a short run: pair plasticity, pair switching and the absorbing band. The restarted
 * run keeps the pair states, the counters and the energy ledger's sums bit for bit. */
static void test_switching_restart_is_bit_identical(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 16;
    c.rows = 16;
    c.velocity = 10.0;
    c.ramp_time = 0;
    c.velocity_noise = 20.0;
    c.pair_switching = 1;
    c.yield_strain = 0.0028; /* B just beyond the elastic line of the 480 MPa grade */
    c.breaking_strain = 0.004;
    c.weld_overlap = 0.0005;
    c.weld_stress = 20e6;
    c.absorbing_rows = 3;
    assert_int_equal(qf_mca_config_set_string(&c, "plasticity", "pair"), QF_OK);
    qf_mca *a = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(&c, &a, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_step(a, 300), QF_OK, qf_mca_last_error(a));
    qf_mca *b = reload(a);
    assert_same_run(a, b, "at the load");
    assert_status(qf_mca_step(a, 300), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, 300), QF_OK, qf_mca_last_error(b));
    assert_same_run(a, b, "switching");
    qf_mca_stats st = {.struct_size = sizeof st};
    assert_int_equal(qf_mca_stats_get(a, &st), QF_OK);
    qf_mca_energy ea = {.struct_size = sizeof ea}, eb = {.struct_size = sizeof eb};
    assert_int_equal(qf_mca_energy_get(a, &ea), QF_OK);
    assert_int_equal(qf_mca_energy_get(b, &eb), QF_OK);
    print_message("# switching: %llu breaks, %llu welds; plastic work %.3g J, released %.3g J, "
                  "absorbed %.3g J\n",
                  (unsigned long long)st.pair_breaks, (unsigned long long)st.pair_welds,
                  ea.plastic_work, ea.released_energy, ea.absorbed_energy);
    assert_true(st.pair_breaks > 0 && st.pair_welds > 0 && ea.plastic_work > 0 &&
                ea.absorbed_energy > 0);
    assert_memory_equal(&ea, &eb, sizeof ea);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void test_strained_block_and_clone(void **state)
{
    (void)state;
    qf_mca *a = make("periodic", "none");
    assert_int_equal(qf_mca_apply_strain(a, 0.01, -0.005), QF_OK);
    assert_int_equal(qf_mca_step(a, 50), QF_OK);
    qf_mca *b = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_clone(a, &b, msg, sizeof msg), QF_OK, msg);
    uint64_t h = hash_of(a);
    assert_true(hash_of(b) == h);
    assert_int_equal(qf_mca_step(b, 20), QF_OK);
    assert_true(hash_of(a) == h && hash_of(b) != h); /* the clone stepped alone */
    assert_int_equal(qf_mca_step(a, 20), QF_OK);
    assert_same_run(a, b, "strained periodic block");
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_friction_restart_is_bit_identical),
        cmocka_unit_test(test_plastic_restart_is_bit_identical),
        cmocka_unit_test(test_switching_restart_is_bit_identical),
        cmocka_unit_test(test_strained_block_and_clone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
