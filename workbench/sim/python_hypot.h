/* CPython's math.hypot for two arguments, for the C code that measures distances as the skills
 * do (native.c's motion control, workbench/runtime/trajectory.c's estimates): one definition,
 * included by both.
 *
 * CPython's (3.10 and later: Modules/mathmodule.c, vector_norm), not libm's hypot, which rounds
 * differently in about 1 case in 7000: scaled by a power of two, squared exactly
 * (Veltkamp-Dekker split), summed with compensation, and the square root corrected once.
 * tests/runtime/test_motion.py compares it with math.hypot on 200,000 pairs.
 */
#ifndef WORKBENCH_SIM_PYTHON_HYPOT_H
#define WORKBENCH_SIM_PYTHON_HYPOT_H

#include <float.h>
#include <math.h>

static inline void exact_square_part(double x, double y, double *hi, double *lo) {
    double t = x * 134217729.0; /* 2**27 + 1 */
    double xh = t - (t - x);
    double xl = x - xh;
    t = y * 134217729.0;
    double yh = t - (t - y);
    double yl = y - yh;
    double p = xh * yh;
    double q = xh * yl + xl * yh;
    *hi = p + q;
    *lo = p - *hi + q + xl * yl;
}

static double hypot_as_python(double x, double y) {
    x = fabs(x);
    y = fabs(y);
    double max = x > y ? x : y;
    if (isinf(x) || isinf(y)) return INFINITY;
    if (isnan(x) || isnan(y)) return NAN;
    if (max == 0.0) return max;
    int max_e;
    frexp(max, &max_e);
    if (max_e < -1023) return DBL_MIN * hypot_as_python(x / DBL_MIN, y / DBL_MIN);
    double scale = ldexp(1.0, -max_e);
    double csum = 1.0, frac1 = 0.0, frac2 = 0.0, hi, lo, sum;
    double v[2] = {x * scale, y * scale};
    for (int i = 0; i < 2; i++) {
        exact_square_part(v[i], v[i], &hi, &lo);
        sum = csum + hi;
        frac2 += (csum - sum) + hi;
        csum = sum;
        frac1 += lo;
    }
    double h = sqrt(csum - 1.0 + (frac1 + frac2));
    exact_square_part(-h, h, &hi, &lo);
    sum = csum + hi;
    frac2 += (csum - sum) + hi;
    csum = sum;
    frac1 += lo;
    double c = csum - 1.0 + (frac1 + frac2);
    h += c / (2.0 * h);
    return h / scale;
}

#endif
