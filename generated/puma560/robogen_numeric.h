/* robogen_numeric.h: the robot-independent numerics of the generated C.
 *
 * Hand-written, not generated: robogen copies this file byte for byte from
 * templates/common/robogen_numeric.h into every robot folder, so that each
 * folder stays self-contained. <robot>_model.c, <robot>_fixed_model.c and
 * <robot>_blocks.c include it; every function is static inline, so each
 * translation unit has its own private copy and nothing is exported.
 *
 * C99, only <math.h>, no allocation. Matrices are column-major: element
 * (i, j) of an n x n matrix a is a[i + n * j]. Sizes are arguments.
 */
#ifndef ROBOGEN_NUMERIC_H
#define ROBOGEN_NUMERIC_H

#include <math.h>

#define ROBOGEN_PI 3.14159265358979323846

/* sin x and cos x from one argument reduction (the kernels' trigonometry).
 *
 * A pair of libm calls costs some 170 instructions (gcc 12, glibc 2.36,
 * x86-64); this costs about 90, and both values are within 1.05 ulp of the
 * exact ones (libm: 0.5 ulp), within 0.75 ulp for |x| < 100.
 *
 * x = k pi/2 + r + t with k the nearest integer to x 2/pi: pi/2 is split in
 * three (33 + 33 + 53 bits), so k P1 and k P2 are exact for |k| < 2^20, and
 * t is the rounding error of r carried on (Cody and Waite). On
 * |r| <= pi/4, sin r = r + r^3 S(r^2) and cos r = 1 - r^2/2 + r^4 C(r^2)
 * with S, C of degree 5, fitted to the relative error on Chebyshev nodes at
 * 60 digits (tests/test_trig.py derives the coefficients again and measures
 * the error in ulps against mpmath); their own error is below 1e-17. The
 * quadrant k mod 4 swaps and negates the pair.
 *
 * |x| >= 2^19, infinities and NaN go to libm's sin and cos. Define
 * ROBOGEN_LIBM_TRIG to use libm everywhere (the benchmark's
 * like-for-like rows). */
#define ROBOGEN_TRIG_LIMIT 524288.0

static inline void robogen_sincos(double x, double *sine, double *cosine)
{
#ifdef ROBOGEN_LIBM_TRIG
    *sine = sin(x);
    *cosine = cos(x);
#else
    double y, k, a, b, r, t, z, h, w, s, c, sm, cm;
    unsigned int n;
    if (!(fabs(x) < ROBOGEN_TRIG_LIMIT)) {
        *sine = sin(x);
        *cosine = cos(x);
        return;
    }
    y = x * 0x1.45f306dc9c883p-1; /* x 2/pi, |y| < 2^19 */
    /* k: y rounded to an integer through int, exact whatever precision the
     * compiler evaluates double expressions in (FLT_EVAL_METHOD) */
    k = (double)(int)(y + (y < 0.0 ? -0.5 : 0.5));
    n = (unsigned int)(int)k;
    a = x - k * 0x1.921fb54400000p+0; /* exact */
    b = k * 0x1.0b4611a600000p-34;    /* exact */
    r = a - b;
    t = ((a - r) - b) - k * 0x1.3198a2e037073p-69;
    z = r * r;
    s = r + (r * (z * (-0x1.555555555554ap-3 + z * (0x1.111111110f99cp-7
            + z * (-0x1.a01a019c2fa37p-13 + z * (0x1.71de358e24f1fp-19
            + z * (-0x1.ae5e75bd10884p-26 + z * 0x1.5d970c741d1c1p-33))))))
            + t * (1.0 - 0.5 * z));
    h = 0.5 * z;
    w = 1.0 - h;
    c = w + (((1.0 - w) - h) + (z * z * (0x1.555555555554bp-5 + z * (-0x1.6c16c16c14ffcp-10
            + z * (0x1.a01a019c8e410p-16 + z * (-0x1.27e4f7f198affp-22
            + z * (0x1.1ee9dc20106bfp-29 + z * -0x1.8fa6c8fd5959fp-37))))) - r * t));
    sm = (n & 1u) ? c : s; /* quadrant n: sin x = +-sin r or +-cos r */
    cm = (n & 1u) ? s : c;
    *sine = (n & 2u) ? -sm : sm;
    *cosine = ((n + 1u) & 2u) ? -cm : cm;
#endif
}

/* sin x alone, as robogen_sincos computes it. */
static inline double robogen_sin(double x)
{
    double s, c;
    robogen_sincos(x, &s, &c);
    return s;
}

/* cos x alone, as robogen_sincos computes it. */
static inline double robogen_cos(double x)
{
    double s, c;
    robogen_sincos(x, &s, &c);
    return c;
}

/* 1 if the n entries of v are all finite, else 0: without a branch per
 * entry, as 0 v is 0 for a finite v and NaN for an infinite or NaN one. */
static inline int robogen_all_finite(int n, const double *v)
{
    double zero = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        zero += 0.0 * v[i];
    }
    return zero == 0.0;
}

/* v limited to [lo, hi]. */
static inline double robogen_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Saturation: v limited to [-limit, limit] when limit > 0 (no limit
 * otherwise); *clipped is set to 1 when v was cut, else left untouched. */
static inline double robogen_saturate(double v, double limit, int *clipped)
{
    if (limit > 0.0 && v > limit) {
        *clipped = 1;
        return limit;
    }
    if (limit > 0.0 && v < -limit) {
        *clipped = 1;
        return -limit;
    }
    return v;
}

/* The angle wrapped to (-pi, pi]. */
static inline double robogen_wrap_to_pi(double angle)
{
    double w = remainder(angle, 2.0 * ROBOGEN_PI);
    return w == -ROBOGEN_PI ? ROBOGEN_PI : w;
}

/* angle shifted by a multiple of 2 pi to lie within pi of reference. */
static inline double robogen_unwrap_near(double angle, double reference)
{
    return angle + 2.0 * ROBOGEN_PI * floor((reference - angle) / (2.0 * ROBOGEN_PI) + 0.5);
}

/* Rotation error e (3): the rotation vector (axis * angle, angle in [0, pi])
 * of E = Rd R^T, so that exp([e]x) R = Rd; in the base frame, as the angular
 * rows of the geometric Jacobian. rd and r are 3 x 3 rotations stored
 * column-major with leading dimensions ldd and ldr (3 for a 3 x 3 array, 4
 * for the rotation block of a 4 x 4 pose). Through the quaternion of E
 * (Shepperd's choice of the largest pivot), so it stays accurate near 0 and
 * near pi, where the axis-from-skew-part formula divides 0 by 0. At exactly
 * pi either sign of the axis is a valid answer; this one is deterministic.
 * Returns the angle. Non-finite input gives non-finite e. */
static inline double robogen_rotation_error(const double *rd, int ldd, const double *r, int ldr,
                                            double e[3])
{
    double m[9], w, x, y, z, s, angle, factor;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            double sum = 0.0;
            for (k = 0; k < 3; ++k) {
                sum += rd[i + ldd * k] * r[j + ldr * k];
            }
            m[i + 3 * j] = sum;  /* E = Rd R^T */
        }
    }
    {
        const double t = m[0] + m[4] + m[8];
        if (t >= m[0] && t >= m[4] && t >= m[8]) {
            w = 0.5 * sqrt(fmax(1.0 + t, 0.0));
            x = (m[5] - m[7]) / (4.0 * w);
            y = (m[6] - m[2]) / (4.0 * w);
            z = (m[1] - m[3]) / (4.0 * w);
        } else if (m[0] >= m[4] && m[0] >= m[8]) {
            x = 0.5 * sqrt(fmax(1.0 + m[0] - m[4] - m[8], 0.0));
            w = (m[5] - m[7]) / (4.0 * x);
            y = (m[3] + m[1]) / (4.0 * x);
            z = (m[6] + m[2]) / (4.0 * x);
        } else if (m[4] >= m[8]) {
            y = 0.5 * sqrt(fmax(1.0 - m[0] + m[4] - m[8], 0.0));
            w = (m[6] - m[2]) / (4.0 * y);
            x = (m[3] + m[1]) / (4.0 * y);
            z = (m[7] + m[5]) / (4.0 * y);
        } else {
            z = 0.5 * sqrt(fmax(1.0 - m[0] - m[4] + m[8], 0.0));
            w = (m[1] - m[3]) / (4.0 * z);
            x = (m[6] + m[2]) / (4.0 * z);
            y = (m[7] + m[5]) / (4.0 * z);
        }
    }
    if (w < 0.0) {  /* the quaternion of the shorter rotation: angle <= pi */
        w = -w;
        x = -x;
        y = -y;
        z = -z;
    }
    s = sqrt(x * x + y * y + z * z);
    angle = 2.0 * atan2(s, w);
    factor = s > 1e-12 ? angle / s : 2.0 / w;  /* 2 atan2(s, w) / s -> 2 / w as s -> 0 */
    e[0] = factor * x;
    e[1] = factor * y;
    e[2] = factor * z;
    return angle;
}

/* The Euclidean norm of the n entries of v; when the squares overflow (a
 * far target), by scaling with the largest entry, so that it is inf only
 * when an entry is, and NaN when an entry is. */
static inline double robogen_norm(int n, const double *v)
{
    double sum = 0.0, norm;
    int i;
    for (i = 0; i < n; ++i) {
        sum += v[i] * v[i];
    }
    norm = sqrt(sum);
    if (isinf(norm)) {
        double m = 0.0;
        for (i = 0; i < n; ++i) {
            m = fabs(v[i]) > m ? fabs(v[i]) : m;
        }
        if (isfinite(m)) {
            sum = 0.0;
            for (i = 0; i < n; ++i) {
                sum += (v[i] / m) * (v[i] / m);
            }
            norm = m * sqrt(sum);
        }
    }
    return norm;
}

/* How far the 3 x 3 r (column-major, leading dimension ld: 3, or 4 for the
 * rotation block of a pose) is from a rotation: returns the largest |entry|
 * of r^T r - I (NaN for a NaN entry) and sets *det to det r. */
static inline double robogen_orthonormality_defect(const double *r, int ld, double *det)
{
    double worst = 0.0;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            double dot = i == j ? -1.0 : 0.0;
            for (k = 0; k < 3; ++k) {
                dot += r[k + ld * i] * r[k + ld * j];
            }
            worst = (fabs(dot) > worst || isnan(dot)) && !isnan(worst) ? fabs(dot) : worst;
        }
    }
    *det = r[0] * (r[1 + ld] * r[2 + 2 * ld] - r[2 + ld] * r[1 + 2 * ld])
         - r[ld] * (r[1] * r[2 + 2 * ld] - r[2] * r[1 + 2 * ld])
         + r[2 * ld] * (r[1] * r[2 + ld] - r[2] * r[1 + ld]);
    return worst;
}

/* In-place Cholesky factorisation of the symmetric n x n matrix a (lower
 * triangle read and overwritten by L, a = L L^T; the strict upper triangle
 * is not touched). Returns 0, or -1 if a is not positive definite. */
static inline int robogen_cholesky(int n, double *a)
{
    int i, j, k;
    for (j = 0; j < n; ++j) {
        double d = a[j + n * j];
        for (k = 0; k < j; ++k) {
            d -= a[j + n * k] * a[j + n * k];
        }
        if (!(d > 0.0)) {
            return -1;
        }
        d = sqrt(d);
        a[j + n * j] = d;
        for (i = j + 1; i < n; ++i) {
            double s = a[i + n * j];
            for (k = 0; k < j; ++k) {
                s -= a[i + n * k] * a[j + n * k];
            }
            a[i + n * j] = s / d;
        }
    }
    return 0;
}

/* Solve L L^T x = b in place (b becomes x); l from robogen_cholesky. */
static inline void robogen_cholesky_solve(int n, const double *l, double *b)
{
    int i, k;
    for (i = 0; i < n; ++i) {
        double s = b[i];
        for (k = 0; k < i; ++k) {
            s -= l[i + n * k] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
    for (i = n - 1; i >= 0; --i) {
        double s = b[i];
        for (k = i + 1; k < n; ++k) {
            s -= l[k + n * i] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
}

/* Status of an L D L^T solve from its pivots (in elimination order) and its
 * solution x: 0 if every pivot is finite and positive and x is finite; else 1
 * (the first pivot that fails, or x, is not finite: M, bias or ddq overflowed
 * or was NaN) or 2 (that pivot is finite but not positive). */
static inline int robogen_ldlt_status(int n, const double *pivots, const double *x)
{
    int i, positive = 1;
    for (i = 0; i < n; ++i) { /* the common case, without a branch per pivot */
        positive &= (pivots[i] > 0.0) & (pivots[i] < HUGE_VAL);
    }
    if (positive && robogen_all_finite(n, x)) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (!(pivots[i] > 0.0) || !isfinite(pivots[i])) {
            return isfinite(pivots[i]) ? 2 : 1;
        }
    }
    return robogen_all_finite(n, x) ? 0 : 1;
}

/* Solve the symmetric positive definite system a x = b in place (a becomes
 * its Cholesky factor, b becomes x). Returns 0, or -1 (b untouched). */
static inline int robogen_spd_solve(int n, double *a, double *b)
{
    if (robogen_cholesky(n, a) != 0) {
        return -1;
    }
    robogen_cholesky_solve(n, a, b);
    return 0;
}

/* Damped Gram matrix of selected rows of a 6 x nq column-major Jacobian:
 * out = J_r J_r^T + diagonal I (m x m), J_r the rows rows[0..m-1] of jac.
 * Each diagonal sum starts from `diagonal`, each off-diagonal one from 0. */
static inline void robogen_row_gram(int m, const int *rows, int nq, const double *jac, double diagonal,
                                    double *out)
{
    int i, j, k;
    for (i = 0; i < m; ++i) {
        for (j = 0; j < m; ++j) {
            double s = (i == j) ? diagonal : 0.0;
            for (k = 0; k < nq; ++k) {
                s += jac[rows[i] + 6 * k] * jac[rows[j] + 6 * k];
            }
            out[i + m * j] = s;
        }
    }
}

/* Determinant of the n x n matrix a by LU factorisation with partial
 * pivoting (a is overwritten; 0 for an exactly singular matrix). */
static inline double robogen_lu_det(int n, double *a)
{
    double det = 1.0;
    int i, j, k;
    for (k = 0; k < n; ++k) {
        int pivot = k;
        double best = fabs(a[k + n * k]);
        for (i = k + 1; i < n; ++i) {
            if (fabs(a[i + n * k]) > best) {
                best = fabs(a[i + n * k]);
                pivot = i;
            }
        }
        if (best == 0.0) {
            return 0.0;
        }
        if (pivot != k) {
            for (j = 0; j < n; ++j) {
                double t = a[k + n * j];
                a[k + n * j] = a[pivot + n * j];
                a[pivot + n * j] = t;
            }
            det = -det;
        }
        det *= a[k + n * k];
        for (i = k + 1; i < n; ++i) {
            double f = a[i + n * k] / a[k + n * k];
            for (j = k + 1; j < n; ++j) {
                a[i + n * j] -= f * a[k + n * j];
            }
        }
    }
    return det;
}

#endif /* ROBOGEN_NUMERIC_H */
