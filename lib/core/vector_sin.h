/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A branch-free sine that the compiler's loop vectoriser can turn into SIMD code (libm's sin
 * is an opaque call that blocks vectorisation). Cody-Waite reduction by pi/2 in three parts
 * (exact products for |x| < QF_VSIN_LIMIT), then the classic minimax kernels on [-pi/4, pi/4]
 * selected by the quadrant. Error below 2 ulp of 1 against libm in that range (tested in
 * tests/unit/test_vector_sin.c). Callers check the range and fall back to libm beyond it.
 * Only IEEE double operations in a fixed order: the same bits with or without SIMD.
 */
#ifndef QF_CORE_VECTOR_SIN_H
#define QF_CORE_VECTOR_SIN_H

#include <stdint.h>
#include <string.h>

/** |x| below which qf_vsin is accurate (quadrant index below 2^19). */
#define QF_VSIN_LIMIT 8.0e5

static inline double qf_vsin(double x)
{
    const double two_over_pi = 6.36619772367581382433e-01;
    const double pio2_1 = 1.57079632673412561417e+00;  /* first 33 bits of pi/2 */
    const double pio2_2 = 6.07710050630396597660e-11;  /* next 33 bits */
    const double pio2_3 = 2.02226624871116645580e-21;  /* the rest */
    const double shifter = 6755399441055744.0;         /* 1.5 * 2^52: rounds to integer */
    double shifted = x * two_over_pi + shifter;
    double j = shifted - shifter;
    uint64_t bits;
    memcpy(&bits, &shifted, sizeof bits);
    uint64_t quadrant = bits & 3u;
    double r = ((x - j * pio2_1) - j * pio2_2) - j * pio2_3;
    double z = r * r;
    double s = r + r * z *
                       (-1.66666666666666324348e-01 +
                        z * (8.33333333332248946124e-03 +
                             z * (-1.98412698298579493134e-04 +
                                  z * (2.75573137070700676789e-06 +
                                       z * (-2.50507602534068634195e-08 +
                                            z * 1.58969099521155010221e-10)))));
    double c = 1.0 - 0.5 * z +
               z * z *
                   (4.16666666666666019037e-02 +
                    z * (-1.38888888888741095749e-03 +
                         z * (2.48015872894767294178e-05 +
                              z * (-2.75573143513906633035e-07 +
                                   z * (2.08757232129817482790e-09 +
                                        z * -1.13596475577881948265e-11)))));
    /* Quadrant selection and sign flip on the bit patterns (exact, like the ternaries it
     * replaces): integer masks vectorise with AVX2 too, where a select on doubles chosen by
     * a 64-bit integer condition is "control flow" to GCC's vectoriser. */
    uint64_t s_bits, c_bits;
    memcpy(&s_bits, &s, sizeof s_bits);
    memcpy(&c_bits, &c, sizeof c_bits);
    uint64_t pick_c = (uint64_t)0 - (quadrant & 1u);
    uint64_t out = ((c_bits & pick_c) | (s_bits & ~pick_c)) ^ ((quadrant & 2u) << 62);
    double result;
    memcpy(&result, &out, sizeof result);
    return result;
}

#endif
