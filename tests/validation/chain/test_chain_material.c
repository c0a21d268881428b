/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The material default (docs/chain.md, "Material units"): the 92 MPa grade of Table 1 steel
 * on 40 nm sheets at 30 m/s, underdamped (gamma = 0.41), forms a layer whose depth follows
 * eq. (1), h ~ eta V0 / sigma0 = 134 nm. The force balance allows M = gamma v ... gamma v / f_r
 * sliding interfaces and the count is an integer, so eq. (1) holds to a factor, not exactly:
 * within a factor 2 here, with the layer at the surface and the bulk below it at rest.
 */
#include "chain_validation.h"

static void test_material_default_layer(void **state)
{
    (void)state;
    qf_chain_config cfg;
    assert_status(qf_chain_config_init(&cfg), QF_OK, "config_init");
    qf_chain *c = cv_create(&cfg);
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    assert_status(qf_chain_get_config(c, &eff), QF_OK, "get_config");
    assert_true(eff.units == QF_CHAIN_UNITS_MATERIAL);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    qf_chain_layer layer;
    layer.struct_size = sizeof layer;
    assert_status(qf_chain_layer_get(c, &layer), QF_OK, "layer_get");
    double eq1 = eff.viscosity * eff.velocity / eff.ultimate_strength;
    double ratio = layer.layer_depth / eq1;
    print_message("# layer depth %.4g m, eq. (1) eta V0 / sigma0 = %.4g m, ratio %.3g; "
                  "%llu sliding (%llu from the top), moving depth %.4g m\n",
                  layer.layer_depth, eq1, ratio, (unsigned long long)layer.sliding_interfaces,
                  (unsigned long long)layer.top_sliding_interfaces, layer.moving_depth);
    assert_true(ratio >= 0.5 && ratio <= 2.0);
    /* a layer at the surface: the sliding block starts at the top, the bulk below rests */
    assert_true(layer.top_sliding_interfaces >= 1);
    assert_true(layer.surface_layer_depth >= 0.5 * eq1);
    assert_true(layer.moving_depth < 0.5 * (double)eff.layers * eff.spacing);
    /* underdamped, as the layer needs: gamma = eta / (rho d c_s) below the edge 1.19 */
    double g = eff.youngs_modulus / (2 * (1 + eff.poisson_ratio));
    double gamma = eff.viscosity / (eff.density * eff.diameter * sqrt(g / eff.density));
    assert_true(gamma < 1.19);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_material_default_layer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
