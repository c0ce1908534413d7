/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560_fixed: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "puma560_fixed_model.h"

const double puma560_fixed_default_params[PUMA560_FIXED_NP] = {
    0.2435,  /* d2 */
    -0.0934,  /* d3 */
    0.4318,  /* a2 */
    -0.0203,  /* a3 */
    0.4331,  /* d4 */
    17.4,  /* m2 */
    4.8,  /* m3 */
    0.82,  /* m4 */
    0.34,  /* m5 */
    0.09,  /* m6 */
    9.81  /* g0 */
};

const char *const puma560_fixed_param_names[PUMA560_FIXED_NP] = {
    "d2",
    "d3",
    "a2",
    "a3",
    "d4",
    "m2",
    "m3",
    "m4",
    "m5",
    "m6",
    "g0"
};

const double puma560_fixed_q_lower[PUMA560_FIXED_NQ] = { -2.7925, -3.927, -0.7854, -1.9199, -1.7453, -4.6426 };
const double puma560_fixed_q_upper[PUMA560_FIXED_NQ] = { 2.7925, 0.7854, 3.927, 2.9671, 1.7453, 4.6426 };

static double puma560_fixed_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/* In-place Cholesky factorisation of the symmetric n x n column-major
 * matrix a (lower triangle used and overwritten by L). Returns 0, or -1
 * if a is not positive definite. */
static int puma560_fixed_cholesky(int n, double *a)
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

/* Solve L L^T x = b in place (b becomes x), L from puma560_fixed_cholesky. */
static void puma560_fixed_cholesky_solve(int n, const double *l, double *b)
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

static int puma560_fixed_all_finite(int n, const double *v)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 104 (add 30, mul 62, div 0, calls 12)
 */
void puma560_fixed_tool_pose(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[4*4])
{
    (void)p;
    const double x0 = sin(q[5]);
    const double x1 = sin(q[0]);
    const double x2 = cos(q[3]);
    const double x3 = sin(q[3]);
    const double x4 = cos(q[0]);
    const double x5 = sin(q[1]);
    const double x6 = sin(q[2]);
    const double x7 = x5*x6;
    const double x8 = cos(q[1]);
    const double x9 = cos(q[2]);
    const double x10 = -x4*x7 + x4*x8*x9;
    const double x11 = -x1*x2 - x10*x3;
    const double x12 = cos(q[5]);
    const double x13 = sin(q[4]);
    const double x14 = x5*x9;
    const double x15 = x6*x8;
    const double x16 = x14*x4 + x15*x4;
    const double x17 = cos(q[4]);
    const double x18 = -x1*x3 + x10*x2;
    const double x19 = -x13*x16 + x17*x18;
    const double x20 = -x1*x7 + x1*x8*x9;
    const double x21 = x2*x4 - x20*x3;
    const double x22 = x1*x14 + x1*x15;
    const double x23 = x2*x20 + x3*x4;
    const double x24 = -x13*x22 + x17*x23;
    const double x25 = -x14 - x15;
    const double x26 = x25*x3;
    const double x27 = x7 - x8*x9;
    const double x28 = -x27;
    const double x29 = -x13*x28 + x17*x2*x25;
    out[0] = x0*x11 + x12*x19;
    out[1] = x0*x21 + x12*x24;
    out[2] = -x0*x26 + x12*x29;
    out[3] = 0.0;
    out[4] = -x0*x19 + x11*x12;
    out[5] = -x0*x24 + x12*x21;
    out[6] = -x0*x29 - x12*x26;
    out[7] = 0.0;
    out[8] = x13*x18 + x16*x17;
    out[9] = x13*x23 + x17*x22;
    out[10] = x13*x2*x25 + x17*x28;
    out[11] = 0.0;
    out[12] = -0.0203*x10 + 0.4331*x16 - 0.1501*x1 + 0.4318*x4*x8;
    out[13] = -0.0203*x20 + 0.4331*x22 + 0.1501*x4 + 0.4318*x1*x8;
    out[14] = -0.0203*x25 - 0.4331*x27 - 0.4318*x5;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 47 (add 14, mul 27, div 0, calls 6)
 */
void puma560_fixed_position(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[3])
{
    (void)p;
    const double x0 = sin(q[0]);
    const double x1 = cos(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = sin(q[1]);
    const double x4 = sin(q[2]);
    const double x5 = x3*x4;
    const double x6 = cos(q[2]);
    const double x7 = x3*x6;
    const double x8 = x2*x4;
    out[0] = -0.0203*(x1*x2*x6 - x1*x5) - 0.1501*x0 - 0.4331*(-x1*x7 - x1*x8) + 0.4318*x1*x2;
    out[1] = -0.0203*(x0*x2*x6 - x0*x5) + 0.1501*x1 - 0.4331*(-x0*x7 - x0*x8) + 0.4318*x0*x2;
    out[2] = -0.0203*(-x7 - x8) - 0.4331*(-x2*x6 + x5) - 0.4318*x3;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 95 (add 29, mul 56, div 0, calls 10)
 */
void puma560_fixed_jacobian(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[6*PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = 0.4318*x2;
    const double x4 = sin(q[1]);
    const double x5 = sin(q[2]);
    const double x6 = x4*x5;
    const double x7 = cos(q[2]);
    const double x8 = x1*x2*x7 - x1*x6;
    const double x9 = x4*x7;
    const double x10 = x2*x5;
    const double x11 = x1*x10 + x1*x9;
    const double x12 = 0.4331*x11 - 0.0203*x8;
    const double x13 = -0.0934*x0 + x1*x3 + x12;
    const double x14 = -0.0934*x1;
    const double x15 = x0*x2*x7 - x0*x6;
    const double x16 = x0*x10 + x0*x9;
    const double x17 = -0.4331*x16;
    const double x18 = -x2*x7 + x6;
    const double x19 = 0.4331*x18;
    const double x20 = -x10 - x9;
    const double x21 = -0.4318*x4 - 0.0203*x20 - x19;
    const double x22 = -0.0203*x15 - x17;
    const double x23 = -x1;
    const double x24 = -0.0203*x20 - x19;
    const double x25 = -x18;
    const double x26 = cos(q[3]);
    const double x27 = sin(q[3]);
    const double x28 = cos(q[4]);
    const double x29 = sin(q[4]);
    out[0] = -0.2435*x0 - x13;
    out[1] = 0.4318*x0*x2 - 0.0203*x15 - 0.2435*x1 - x14 - x17;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = x0*x21;
    out[7] = x1*x21;
    out[8] = -x0*(x0*x3 - x14 + x22) - x1*x13;
    out[9] = x23;
    out[10] = x0;
    out[11] = 0.0;
    out[12] = x0*x24;
    out[13] = x1*x24;
    out[14] = -x0*x22 - x1*x12;
    out[15] = x23;
    out[16] = x0;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = x16;
    out[22] = x11;
    out[23] = x25;
    out[24] = 0.0;
    out[25] = 0.0;
    out[26] = 0.0;
    out[27] = -x1*x26 - x15*x27;
    out[28] = x0*x26 - x27*x8;
    out[29] = -x20*x27;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = x16*x28 + x29*(-x1*x27 + x15*x26);
    out[34] = x11*x28 + x29*(x0*x27 + x26*x8);
    out[35] = x20*x26*x29 + x25*x28;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 62 (add 21, mul 35, div 0, calls 6)
 */
void puma560_fixed_analytic_jacobian(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[3*PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = 0.4318*x2;
    const double x4 = sin(q[1]);
    const double x5 = cos(q[2]);
    const double x6 = x4*x5;
    const double x7 = sin(q[2]);
    const double x8 = x2*x7;
    const double x9 = x1*x6 + x1*x8;
    const double x10 = x4*x7;
    const double x11 = x2*x5;
    const double x12 = x1*x10 - x1*x11;
    const double x13 = x0*x10 - x0*x2*x5;
    const double x14 = -x0*x6 - x0*x8;
    const double x15 = 0.4318*x4;
    const double x16 = 0.4331*x13;
    const double x17 = 0.4331*x12;
    const double x18 = -x9;
    const double x19 = 0.4331*(x6 + x8);
    const double x20 = x10 - x11;
    out[0] = -0.4331*x9 - 0.0203*x12 - 0.1501*x0 - x1*x3;
    out[1] = 0.4318*x0*x2 - 0.4331*x14 + 0.0203*x13 - 0.1501*x1;
    out[2] = 0.0;
    out[3] = -0.0203*x14 - x0*x15 - x16;
    out[4] = -0.0203*x18 - x1*x15 - x17;
    out[5] = -0.0203*x20 - x19 - x3;
    out[6] = -0.0203*x14 - x16;
    out[7] = -0.0203*x18 - x17;
    out[8] = -0.0203*x20 - x19;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 255 (add 95, mul 150, div 0, calls 10)
 */
void puma560_fixed_jacobian_dot_dq(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[6])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = sin(q[2]);
    const double x2 = x0*x1;
    const double x3 = cos(q[1]);
    const double x4 = cos(q[2]);
    const double x5 = x3*x4;
    const double x6 = x2 - x5;
    const double x7 = x0*x4;
    const double x8 = x1*x3;
    const double x9 = x7 + x8;
    const double x10 = 0.4331*x9;
    const double x11 = -0.0203*x6 - x10;
    const double x12 = cos(q[0]);
    const double x13 = dq[1]*x12;
    const double x14 = dq[2]*x12;
    const double x15 = x11*x14;
    const double x16 = sin(q[0]);
    const double x17 = x16*x7 + x16*x8;
    const double x18 = -x17;
    const double x19 = -0.0203*x18;
    const double x20 = x16*x2 - x16*x5;
    const double x21 = 0.4331*x20;
    const double x22 = x19 - x21;
    const double x23 = 0.4318*x3;
    const double x24 = -0.0203*x6 - x10 - x23;
    const double x25 = 0.4318*x0;
    const double x26 = x16*x25 - x19 + x21;
    const double x27 = -x9;
    const double x28 = 0.4331*x6;
    const double x29 = -0.0203*x27 - x28;
    const double x30 = dq[2]*x16;
    const double x31 = -0.0203*x27 - x25 - x28;
    const double x32 = dq[1]*x16;
    const double x33 = x12*x2 - x12*x3*x4;
    const double x34 = -x33;
    const double x35 = x12*x7 + x12*x8;
    const double x36 = -x35;
    const double x37 = x11*x30;
    const double x38 = 0.4331*x33;
    const double x39 = -0.0203*x36 - x38;
    const double x40 = -0.0203*x36 - x12*x25 - x38;
    const double x41 = 0.4331*x17;
    const double x42 = -0.0934*x12 + x16*x23;
    const double x43 = 0.0203*x20 + x41 + x42;
    const double x44 = -x12*x39 - x16*x22;
    const double x45 = dq[2]*x44;
    const double x46 = -x20;
    const double x47 = -0.4331*x18 - 0.0203*x46;
    const double x48 = sin(q[4]);
    const double x49 = cos(q[4]);
    const double x50 = sin(q[3]);
    const double x51 = cos(q[3]);
    const double x52 = -x16*x50 + x34*x51;
    const double x53 = dq[4]*dq[5];
    const double x54 = -x16*x51 - x34*x50;
    const double x55 = dq[5]*x48;
    const double x56 = dq[4]*x50;
    const double x57 = x48*x51;
    const double x58 = dq[3]*x34 + dq[5]*(x34*x49 + x36*x57) - x36*x56;
    const double x59 = x12*x51;
    const double x60 = x12*x50;
    const double x61 = x46*x51 + x60;
    const double x62 = dq[3]*x46 + dq[5]*(x18*x57 + x46*x49) - x18*x56;
    const double x63 = dq[3]*x27 + dq[5]*(x27*x49 + x57*x6) - x56*x6;
    out[0] = dq[0]*(dq[0]*(0.4331*x36 + 0.0203*x34 + 0.1501*x16 - x12*x23) - x29*x30 - x31*x32) + dq[1]*(dq[0]*x26 + x13*x24 + x15) + dq[2]*(-dq[0]*x22 + x11*x13 + x15);
    out[1] = dq[0]*(dq[0]*(-0.2435*x12 - x43) + x13*x31 + x14*x29) + dq[1]*(dq[0]*x40 + x24*x32 + x37) + dq[2]*(dq[0]*x39 + x11*x32 + x37);
    out[2] = dq[0]*(dq[1]*(x12*x43 - x12*(x42 + x47)) + dq[2]*(-x12*x47 - x12*(-0.0203*x20 - x41))) + dq[1]*(dq[1]*(-x12*x40 + x16*x26) + x45) + dq[2]*(dq[1]*x44 + x45);
    out[3] = dq[0]*(dq[3]*x18 + dq[4]*(-x20*x50 - x59) + dq[5]*(x18*x49 + x48*(x20*x51 - x60)) - x13 - x14) + dq[1]*x58 + dq[2]*x58 + dq[3]*(-dq[4]*x52 + x54*x55) + x53*(-x35*x48 + x49*x52);
    out[4] = dq[0]*(dq[3]*x35 + dq[4]*x54 + dq[5]*(x35*x49 + x48*x52) - x30 - x32) + dq[1]*x62 + dq[2]*x62 + dq[3]*(-dq[4]*x61 + x55*(-x46*x50 + x59)) + x53*(-x17*x48 + x49*x61);
    out[5] = dq[1]*x63 + dq[2]*x63 + dq[3]*(-dq[4]*x27*x51 - x27*x50*x55) + x53*(x27*x49*x51 + x48*x6);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 696 (add 275, mul 411, div 0, calls 10)
 */
void puma560_fixed_mass_matrix(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = 0.2435*x0;
    const double x2 = -0.016*x0 + x1;
    const double x3 = 17.4*x2;
    const double x4 = cos(q[2]);
    const double x5 = sin(q[2]);
    const double x6 = cos(q[1]);
    const double x7 = x5*x6;
    const double x8 = x0*x4;
    const double x9 = -0.0934*x0 + x1;
    const double x10 = 0.2435*x6;
    const double x11 = 0.0934*x6 - x10;
    const double x12 = -x11*x5 + x4*x9;
    const double x13 = 4.8*(0.014*x7 + 0.014*x8 + x12);
    const double x14 = -x12;
    const double x15 = cos(q[4]);
    const double x16 = sin(q[4]);
    const double x17 = cos(q[3]);
    const double x18 = x11*x4 + x5*x9;
    const double x19 = sin(q[3]);
    const double x20 = x0*x5;
    const double x21 = x4*x6;
    const double x22 = x20 - x21;
    const double x23 = -x7 - x8;
    const double x24 = 0.4318*x6 + 0.0203*x22 - 0.4331*x23;
    const double x25 = x17*x18 + x19*x24;
    const double x26 = x14*x15 + x16*x25;
    const double x27 = -0.43000000000000005*x26;
    const double x28 = -x14*x16 + x15*x25;
    const double x29 = cos(q[5]);
    const double x30 = x19*x23;
    const double x31 = ((4.0/125.0))*x30;
    const double x32 = sin(q[5]);
    const double x33 = -x22;
    const double x34 = x16*x33;
    const double x35 = x15*x17*x23 - x34;
    const double x36 = ((4.0/125.0))*x35;
    const double x37 = x18*x19;
    const double x38 = x17*x24 - x37;
    const double x39 = x28*x29 - x29*x31 - x32*x36 + x32*x38;
    const double x40 = 0.09*x39;
    const double x41 = 0.09*(-x28*x32 - x29*x36 + x29*x38 + x31*x32);
    const double x42 = 0.34*x28 + x29*x40 - x32*x41;
    const double x43 = -0.82*x14 + x15*x27 + x16*x42;
    const double x44 = x13 + x43;
    const double x45 = 4.8*(0.014*x20 - 0.014*x21 + x18);
    const double x46 = ((19.0/1000.0))*x17;
    const double x47 = 0.82*(x17*x24 + x23*x46 - x37);
    const double x48 = 0.34*x38 + x29*x41 + x32*x40 + x47;
    const double x49 = 0.82*(0.019*x19*x23 + x25);
    const double x50 = x15*x42 - x16*x27 + x49;
    const double x51 = x17*x50 - x19*x48;
    const double x52 = x45 + x51;
    const double x53 = x4*x44 + x5*x52;
    const double x54 = 17.4*(0.016*x6 - x10);
    const double x55 = x4*x52 - x44*x5;
    const double x56 = -0.006*x0 + 0.068*x6;
    const double x57 = x17*x48 + x19*x50;
    const double x58 = ((17.0/50000.0))*x15;
    const double x59 = x17*x23;
    const double x60 = -0.00034*x16*x59 - x33*x58;
    const double x61 = ((3.0/20000.0))*x29;
    const double x62 = ((3.0/20000.0))*x32;
    const double x63 = 0.0028799999999999997*x39 - x30*x61 - x35*x62;
    const double x64 = -0.032*x41 + 0.00015*x29*x35 - x30*x62;
    const double x65 = 0.0003*x15*x17*x23 - 0.0003*x34 + x29*x64 - x32*x63;
    const double x66 = x15*x60 + x16*x65;
    const double x67 = 0.0138*x20 - 0.0138*x21 + 0.014*x45 + 0.0203*x57 + x66;
    const double x68 = 4.8*(0.07*x7 + 0.07*x8 + 0.4318*x6);
    const double x69 = -0.019*x49 - 0.0022*x30 + x29*x63 + x32*x64;
    const double x70 = 0.019*x47 + 0.0018*x59 + x15*x65 - x16*x60;
    const double x71 = -0.07*x68 - 0.066*x7 - 0.066*x8 - 0.014*x13 - 0.4331*x57 + x17*x70 - x19*x69;
    const double x73 = 0.07*x45 - 0.0203*x43 + 0.4331*x51 + x17*x69 + x19*x70;
    const double x74 = ((1.0/25000.0))*x15;
    const double x75 = ((1.0/25000.0))*x16;
    const double x76 = 0.4318*x4;
    const double x77 = 4.8*x76;
    const double x78 = 0.0203 - x76;
    const double x79 = 0.4318*x5;
    const double x80 = 0.4331 + x79;
    const double x81 = x17*x80;
    const double x82 = x15*x78 + x16*x81;
    const double x83 = -0.43000000000000005*x82;
    const double x84 = x15*x81 - x16*x78;
    const double x85 = x19*x80;
    const double x86 = x15*x19;
    const double x87 = ((4.0/125.0))*x86;
    const double x88 = -0.032*x17*x29 + x32*x87;
    const double x89 = 0.09*(x29*x84 - x32*x85 - x88);
    const double x90 = 0.032*x17*x32 + x29*x87;
    const double x91 = 0.09*(-x29*x85 - x32*x84 - x90);
    const double x92 = 0.34*x84 + x29*x89 - x32*x91;
    const double x93 = -0.82*x78 + x15*x83 + x16*x92;
    const double x94 = x77 + x93;
    const double x95 = x5*x94;
    const double x96 = 0.07 + x79;
    const double x97 = 4.8*x96;
    const double x98 = -(19.0/1000.0)*x19;
    const double x99 = 0.82*(-x85 - x98);
    const double x100 = -0.34*x85 + x29*x91 + x32*x89 + x99;
    const double x101 = -x46;
    const double x102 = 0.82*(x101 + x81);
    const double x103 = x102 + x15*x92 - x16*x83;
    const double x104 = -x100*x19 + x103*x17;
    const double x105 = x104 + x97;
    const double x106 = x105*x5 + x4*x94;
    const double x107 = x16*x58;
    const double x108 = x107*x19;
    const double x109 = ((3.0/10000.0))*x86;
    const double x110 = x17*x61 - x62*x86;
    const double x111 = 0.032*x89 + x110;
    const double x112 = x17*x62 + x61*x86;
    const double x113 = -0.032*x91 + x112;
    const double x114 = x109 - x111*x32 + x113*x29;
    const double x115 = x114*x16;
    const double x116 = x100*x17 + x103*x19;
    const double x117 = 0.0672*x96 + 0.0203*x116 - x108 + x115;
    const double x118 = ((11.0/5000.0))*x17;
    const double x119 = x111*x29 + x113*x32;
    const double x120 = -0.019*x102 + x118 + x119;
    const double x121 = 0.00034*x16*x16*x19 + 0.0018*x19;
    const double x122 = 0.019*x99 + x114*x15 + x121;
    const double x123 = -0.014*x77 - 0.4331*x116 - x120*x19 + x122*x17;
    const double x124 = 0.07*x97 - 0.0203*x93 + 0.4331*x104 + x120*x17 + x122*x19;
    const double x125 = -x108;
    const double x126 = ((1.0/2500.0))*x17;
    const double x127 = x19*x75;
    const double x128 = -0.0203*x15;
    const double x129 = 0.4331*x17;
    const double x130 = x128 - x129*x16;
    const double x131 = 0.43000000000000005*x130;
    const double x132 = -0.0203*x16;
    const double x133 = x129*x15;
    const double x134 = x132 + x133;
    const double x135 = 0.4331*x19;
    const double x136 = 0.09*(x134*x29 - x135*x32 - x88);
    const double x137 = 0.09*(-x134*x32 - x135*x29 - x90);
    const double x138 = 0.34*x134 + x136*x29 - x137*x32;
    const double x139 = -0.016645999999999998 + x131*x15 + x138*x16;
    const double x140 = 0.82*(-x135 - x98);
    const double x141 = -0.34*x135 + x136*x32 + x137*x29 + x140;
    const double x142 = 0.82*(x101 + x129);
    const double x143 = -x131*x16 + x138*x15 + x142;
    const double x144 = -x141*x19 + x143*x17;
    const double x145 = 0.33599999999999997 + x144;
    const double x146 = x139*x4 + x145*x5;
    const double x147 = -x139*x5 + x145*x4;
    const double x148 = 0.032*x136 + x110;
    const double x149 = -0.032*x137 + x112;
    const double x150 = x109 - x148*x32 + x149*x29;
    const double x151 = x150*x16;
    const double x152 = x141*x17 + x143*x19;
    const double x153 = 0.004704 + 0.0203*x152 - x108 + x151;
    const double x154 = x148*x29 + x149*x32;
    const double x155 = -0.019*x142 + x118 + x154;
    const double x156 = 0.019*x140 + x121 + x15*x150;
    const double x157 = -0.4331*x152 - x155*x19 + x156*x17;
    const double x158 = 0.02352 - 0.0203*x139 + 0.4331*x144 + x155*x17 + x156*x19;
    const double x160 = 0.0028799999999999997*x32*x32;
    const double x161 = 0.0028799999999999997*x29*x29;
    const double x162 = x16*x160 + x16*x161;
    const double x163 = x162*x19;
    const double x164 = -0.0934*x163;
    const double x165 = x162*x17;
    const double x167 = 9.216e-05*x32;
    const double x168 = x16*x167 + x16*x62;
    const double x169 = 9.216e-05*x29;
    const double x170 = -x16*x169 - x16*x61;
    const double x171 = -0.0003*x16 - x168*x32 + x170*x29;
    const double x172 = 0.00034*x15*x15 - x16*x171;
    const double x173 = -0.0013 + 0.0203*x165 - x172;
    const double x174 = x168*x29 + x170*x32;
    const double x175 = x107 + x15*x171;
    const double x176 = -x129*x162 + x17*x175 - x174*x19;
    const double x177 = x135*x162;
    const double x178 = x160 + x161;
    const double x179 = x16*x178;
    const double x180 = x15*x17*x178*x4 - x179*x5;
    const double x181 = x15*x17*x178*x5 + x179*x4;
    const double x182 = x167 + x62;
    const double x183 = x169 + x61;
    const double x184 = x182*x29 - x183*x32;
    const double x185 = -x16*x184;
    const double x186 = -x128*x178*x19 - x185;
    const double x187 = x182*x32 + x183*x29;
    const double x188 = 0.0004 + x187;
    const double x189 = -x135*x15*x178 + x15*x17*x184 - x188*x19;
    const double x190 = x132*x178 + x133*x178 + x17*x188 + x184*x86;
    const double x191 = x17*x75;
    out[0] = -0.2435*(-x0*(x3 + x53) + x6*(x54 + x55)) + 1.49076360437411 - x0*(0.0934*x53 - 0.13*x0 + 0.2784*x2 + 0.10439999999999999*x56 + x4*x71 - x5*x67) - x6*(-0.016*x54 - 0.0934*x55 - 0.524*x6 - 1.1831999999999998*x56 - 0.4318*(x57 + x68) + x4*x67 + x5*x71);
    out[1] = -0.006*x54 + 0.068*x3 + 0.4318*x53 + x73;
    out[2] = x73;
    out[3] = -0.0013*x20 + 0.0013*x4*x6 - x66;
    out[4] = -0.0004*x30 + x29*x63 + x32*x64;
    out[5] = x33*x74 + x59*x75;
    out[6] = -0.2435*(-x0*(1.1831999999999998 + x106) + x6*(-0.10439999999999999 + x105*x4 - x95)) - x0*(0.0934*x106 + 0.0189312 - x117*x5 + x123*x4) - x6*(-0.0934*(x105*x4 - x95) + 0.0016703999999999998 - 0.4318*x116 + x117*x4 + x123*x5);
    out[7] = 5.440330358025 + 0.4318*x106 + x124;
    out[8] = 0.066 + x124;
    out[9] = -x115 - x125;
    out[10] = x119 + x126;
    out[11] = x127;
    out[12] = -0.2435*(-x0*x146 + x147*x6) - x0*(0.0934*x146 - x153*x5 + x157*x4) - x6*(-0.0934*x147 - 0.4318*x152 + x153*x4 + x157*x5);
    out[13] = 0.066 + 0.4318*x146 + x158;
    out[14] = 0.92842563124731 + x158;
    out[15] = -x125 - x151;
    out[16] = x126 + x154;
    out[17] = x127;
    out[18] = -0.2435*(x163*x20 - x163*x21) - x0*(x164*x5 - x173*x5 + x176*x4) - x6*(-0.4318*x165 - x164*x4 + x173*x4 + x176*x5);
    out[19] = -x163*x79 + x17*x174 + x175*x19 - x177;
    out[20] = x17*x174 + x175*x19 - x177;
    out[21] = 0.2036536943736 + x172;
    out[22] = x174;
    out[23] = x74;
    out[24] = -0.2435*(-x0*x181 + x180*x6) - x0*(0.0934*x181 - x186*x5 + x189*x4) - x6*(-0.0934*x180 - 0.4318*x178*x86 + x186*x4 + x189*x5);
    out[25] = 0.4318*x181 + x190;
    out[26] = x190;
    out[27] = x185;
    out[28] = 0.181452127515 + x187;
    out[29] = 0.0;
    out[30] = -x0*(x191*x4 + x5*x74) - x6*(x191*x5 - x4*x74);
    out[31] = x127;
    out[32] = x127;
    out[33] = x74;
    out[34] = 0.0;
    out[35] = (10293299543.0/50000000000.0);
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 560 (add 220, mul 330, div 0, calls 10)
 */
void puma560_fixed_coriolis(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = dq[0]*x1;
    const double x3 = ((2.0/125.0))*x2;
    const double x4 = ((3.0/500.0))*dq[1];
    const double x5 = x3 - x4;
    const double x6 = dq[0]*x0;
    const double x7 = -0.006*x6 + 0.068*dq[0]*x1;
    const double x8 = -dq[1]*x3 + dq[1]*x5 + x6*x7;
    const double x9 = 17.4*x8;
    const double x10 = cos(q[2]);
    const double x11 = sin(q[2]);
    const double x12 = x11*x6;
    const double x13 = dq[1]*x12;
    const double x14 = dq[0]*dq[0];
    const double x15 = x0*x1*x14;
    const double x16 = 0.4318*x15;
    const double x17 = x10*x16;
    const double x18 = x10*x2;
    const double x19 = x12 - x18;
    const double x20 = dq[2]*x19;
    const double x21 = dq[1] + dq[2];
    const double x22 = ((7.0/100.0))*dq[1];
    const double x23 = 0.014*x12 - 0.014*x18 + 0.07*dq[2] + x22;
    const double x24 = x10*x6;
    const double x25 = x11*x2;
    const double x26 = -x24 - x25;
    const double x27 = 0.07*x24 + 0.07*x25;
    const double x28 = x1*x1*x14;
    const double x29 = 0.4318*dq[1];
    const double x30 = -0.0934*x6 + x29;
    const double x31 = -0.4318*x28 - 0.0934*dq[0]*dq[1]*x0 - dq[1]*x30;
    const double x32 = x11*x31;
    const double x33 = 4.8*(0.014*dq[0]*dq[1]*x1*x10 - 0.014*x13 - 0.014*x20 + x17 + x21*x23 - x26*x27 - x32);
    const double x34 = cos(q[3]);
    const double x35 = x21*x34;
    const double x36 = sin(q[3]);
    const double x37 = x26*x36;
    const double x38 = x35 - x37;
    const double x39 = 0.019*x26*x36 - 0.019*x35;
    const double x40 = x21*x36;
    const double x41 = x26*x34;
    const double x42 = x40 + x41;
    const double x43 = 0.019*x40 + 0.019*x41;
    const double x44 = x21*x21;
    const double x45 = -0.4331*x26 + 0.0203*x19;
    const double x46 = 0.4331*x44 + x17 - x26*x45 - x32;
    const double x47 = cos(q[4]);
    const double x48 = -x46;
    const double x49 = sin(q[4]);
    const double x50 = x10*x31 + x11*x16;
    const double x51 = 0.0203*x44 + x19*x45 + x50;
    const double x52 = dq[1]*x24;
    const double x53 = dq[1]*x25;
    const double x54 = dq[2]*x26;
    const double x55 = x52 + x53 - x54;
    const double x56 = -dq[1]*x18 + x13 + x20;
    const double x57 = 0.2435*x14;
    const double x58 = -0.0934*x28 + x29*x6 + x30*x6 + x57;
    const double x59 = -0.4331*x19*x21 - 0.4331*x56 - 0.0203*x21*x26 + 0.0203*x55 - x58;
    const double x60 = x34*x51 + x36*x59;
    const double x61 = x47*x48 + x49*x60;
    const double x62 = sin(q[5]);
    const double x63 = dq[4] + x38;
    const double x64 = x62*x63;
    const double x65 = cos(q[5]);
    const double x66 = dq[3] - x12 + x18;
    const double x67 = x49*x66;
    const double x68 = x42*x47;
    const double x69 = -x67 + x68;
    const double x70 = x65*x69;
    const double x71 = x64 + x70;
    const double x72 = -0.032*x64 - 0.032*x70;
    const double x73 = x62*x69;
    const double x74 = x63*x65 - x73;
    const double x75 = 0.032*x63*x65 - 0.032*x73;
    const double x76 = -0.34*x61 - 0.09*(x61 + x71*x72 - x74*x75);
    const double x77 = x47*x60 - x48*x49;
    const double x78 = dq[3]*x42;
    const double x79 = x36*x56;
    const double x80 = -x78 - x79;
    const double x81 = ((4.0/125.0))*dq[5];
    const double x82 = x47*x66;
    const double x83 = x42*x49;
    const double x84 = x82 + x83;
    const double x85 = dq[5] + x84;
    const double x86 = -x55;
    const double x87 = x49*x86;
    const double x88 = -x84;
    const double x89 = dq[4]*x88;
    const double x90 = dq[3]*x38;
    const double x91 = x34*x56;
    const double x92 = x90 + x91;
    const double x93 = x47*x92;
    const double x94 = -x87 + x89 + x93;
    const double x95 = ((4.0/125.0))*x62;
    const double x96 = x36*x51;
    const double x97 = x34*x59 - x96;
    const double x98 = 0.032*x65*x80 + x62*x97 + x65*x77 - x71*x81 - x72*x85 - x94*x95;
    const double x99 = 0.09*x98;
    const double x100 = 0.09*(-0.032*x65*x94 - x62*x77 + x65*x97 - x74*x81 + x75*x85 - x80*x95);
    const double x101 = 0.34*x77 - x100*x62 + x65*x99;
    const double x102 = -0.82*(-x38*x39 + x42*x43 - x46) + x101*x49 + x47*x76;
    const double x103 = x102 + x33;
    const double x104 = ((7.0/500.0))*x24;
    const double x105 = ((7.0/500.0))*x25;
    const double x106 = x104 + x105;
    const double x107 = 4.8*(-0.014*x54 + dq[1]*x104 + dq[1]*x105 - x106*x21 + x19*x27 + x50);
    const double x108 = 0.82*(0.019*x90 + 0.019*x91 + x34*x59 + x39*x66 - x96);
    const double x109 = 0.34*x97 + x100*x65 + x108 + x62*x99;
    const double x110 = 0.82*(0.019*x78 + 0.019*x79 - x43*x66 + x60);
    const double x111 = x101*x47 + x110 - x49*x76;
    const double x112 = -x109*x36 + x111*x34;
    const double x113 = x107 + x112;
    const double x114 = x10*x103 + x11*x113;
    const double x115 = ((2.0/125.0))*x6;
    const double x116 = 0.068*dq[1] - x115;
    const double x117 = 17.4*(-dq[1]*x115 - dq[1]*x116 - x2*x7);
    const double x118 = x10*x113 - x103*x11;
    const double x119 = -0.068*dq[1]*x6 + dq[0]*x1*x5 - x116*x6 - x2*x4 - x57;
    const double x120 = -0.066*x24 - 0.066*x25;
    const double x121 = x109*x34 + x111*x36;
    const double x122 = ((33.0/500.0))*dq[1];
    const double x123 = 0.066*dq[2] + x122;
    const double x124 = 0.0018*x40 + 0.0018*x41;
    const double x125 = 0.0004*dq[4] + 0.0004*x35 - 0.0004*x37;
    const double x126 = -0.0003*x67 + 0.0003*x68;
    const double x127 = dq[4]*x69;
    const double x128 = x49*x92;
    const double x129 = x47*x86;
    const double x130 = 0.00015*x63*x65 - 0.00015*x73;
    const double x131 = 0.00015*x64 + 0.00015*x70;
    const double x132 = x130*x71 - x131*x74;
    const double x133 = -0.00034*x127 - 0.00034*x128 - 0.00034*x129 - x125*x69 + x126*x63 - x132;
    const double x134 = -0.0003*x82 - 0.0003*x83;
    const double x135 = ((3.0/20000.0))*dq[5];
    const double x136 = 4e-05*dq[5] + 4e-05*x82 + 4e-05*x83;
    const double x137 = ((3.0/20000.0))*x62;
    const double x138 = 0.00015*x65*x80 + 0.0028799999999999997*x98 + x131*x85 - x135*x71 - x136*x71 - x137*x94;
    const double x139 = -0.032*x100 + 0.00015*x65*x94 - x130*x85 + x135*x74 + x136*x74 + x137*x80;
    const double x140 = -0.0003*x87 + 0.0003*x89 + 0.0003*x93 + x125*x88 - x134*x63 - x138*x62 + x139*x65;
    const double x141 = 0.0018*x35 - 0.0018*x37;
    const double x142 = x124*x38 + x133*x47 + x140*x49 - x141*x42;
    const double x143 = 0.0138*x52 + 0.0138*x53 - 0.0138*x54 + 0.014*x107 + 0.0203*x121 + x120*x21 - x123*x26 + x142;
    const double x144 = 0.0125*x12 - 0.0125*x18;
    const double x145 = 4.8*(0.07*dq[0]*dq[1]*x1*x10 - 0.07*x20 + x106*x26 - x12*x22 - x19*x23 - x58);
    const double x146 = 0.0013*dq[3] - 0.0013*x12 + 0.0013*x18;
    const double x147 = x126*x88 - x134*x69 - x138*x65 - x139*x62;
    const double x148 = -0.0022*x78 - 0.0022*x79 - 0.019*x110 + x124*x66 - x146*x42 - x147;
    const double x149 = 0.0018*x90 + 0.0018*x91 + 0.019*x108 - x133*x49 + x140*x47 - x141*x66 + x146*x38;
    const double x150 = -0.4331*x121 + 0.066*dq[0]*dq[1]*x0*x11 + 0.066*dq[2]*x19 - 0.014*x33 - 0.07*x145 - x122*x18 + x123*x19 - x144*x21 - x148*x36 + x149*x34;
    const double x151 = 0.4331*x112 + 0.07*x107 - 0.0203*x102 - x120*x19 + x144*x26 + x148*x34 + x149*x36;
    out[0] = -0.2435*(-x0*(x114 + x9) + x1*(x117 + x118)) - x0*(-0.145*dq[1]*x2 + 0.2784*x8 + 0.10439999999999999*x119 + 0.0934*x114 + x10*x150 - x11*x143) - x1*(-0.4318*(x121 + x145) - 0.016*x117 - 1.1831999999999998*x119 + 0.933*dq[1]*x6 - 0.0934*x118 + x10*x143 + x11*x150);
    out[1] = -0.006*x117 + 0.068*x9 + 0.4318*x114 + 0.394*x15 + x151;
    out[2] = x151;
    out[3] = 0.0013*dq[2]*x26 - 0.0013*x52 - 0.0013*x53 - x142;
    out[4] = -0.0004*x78 - 0.0004*x79 - x147;
    out[5] = 4e-05*x127 + 4e-05*x128 + 4e-05*x129 + x132;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1701 (add 643, mul 1048, div 0, calls 10)
 */
void puma560_fixed_coriolis_matrix(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = ((1.0/2.0))*x0;
    const double x2 = ((3.0/500.0))*x0;
    const double x3 = cos(q[1]);
    const double x4 = dq[0]*(0.068*x3 - x2);
    const double x5 = -0.5*dq[0]*x2 + 0.034*dq[0]*x3;
    const double x6 = x0*x5 + x1*x4;
    const double x7 = 17.4*x6;
    const double x8 = cos(q[2]);
    const double x9 = sin(q[2]);
    const double x10 = x0*x9;
    const double x11 = x3*x8;
    const double x12 = 0.014*x10 - 0.014*x11;
    const double x13 = dq[1] + dq[2];
    const double x14 = ((1.0/2.0))*x13;
    const double x15 = x10 - x11;
    const double x16 = dq[2]*x15;
    const double x17 = x0*x8;
    const double x18 = ((7.0/100.0))*x17;
    const double x19 = x3*x9;
    const double x20 = ((7.0/100.0))*x19;
    const double x21 = dq[0]*x18 + dq[0]*x20;
    const double x22 = -x17 - x19;
    const double x23 = ((1.0/2.0))*x22;
    const double x24 = x18 + x20;
    const double x25 = dq[0]*x17;
    const double x26 = dq[0]*x19;
    const double x27 = -x25 - x26;
    const double x28 = ((1.0/2.0))*x27;
    const double x29 = ((7.0/1000.0))*dq[1];
    const double x30 = x3*x3;
    const double x31 = 0.4318*dq[0]*x30;
    const double x32 = x31*x9;
    const double x33 = dq[0]*x11;
    const double x34 = 0.4318*x0*x33;
    const double x35 = x32 + x34;
    const double x36 = 4.8*(-0.007*x16 - x10*x29 + x11*x29 + x12*x14 - x21*x23 - x24*x28 + x35);
    const double x37 = sin(q[3]);
    const double x38 = x13*x37;
    const double x39 = cos(q[3]);
    const double x40 = x27*x39;
    const double x41 = x38 + x40;
    const double x42 = x22*x39;
    const double x43 = ((19.0/2000.0))*x42;
    const double x44 = x13*x39;
    const double x45 = x27*x37;
    const double x46 = x44 - x45;
    const double x47 = x22*x37;
    const double x48 = ((19.0/2000.0))*x47;
    const double x49 = 0.019*x38 + 0.019*x40;
    const double x50 = x23*x39;
    const double x51 = 0.019*x27*x37 - 0.019*x44;
    const double x52 = x23*x37;
    const double x53 = -0.4331*x22 + 0.0203*x15;
    const double x54 = dq[0]*x10;
    const double x55 = -x33 + x54;
    const double x56 = -0.4331*x27 + 0.0203*x55;
    const double x57 = cos(q[4]);
    const double x58 = 0.5*x22*x56 + 0.5*x27*x53 - x35;
    const double x59 = sin(q[4]);
    const double x60 = ((1.0/2.0))*x15;
    const double x61 = ((1.0/2.0))*x55;
    const double x62 = 0.4318*x3*x54 - x31*x8;
    const double x63 = x53*x61 + x56*x60 + x62;
    const double x64 = ((1.0/2.0))*dq[1];
    const double x65 = dq[2]*x22;
    const double x66 = -0.5*x65 + x17*x64 + x19*x64;
    const double x67 = dq[2]*x60 + x10*x64 - x11*x64;
    const double x68 = 0.4331*x13;
    const double x69 = 0.2435*dq[0];
    const double x70 = 0.4318*dq[1];
    const double x71 = -0.0934*dq[0];
    const double x72 = x0*x0;
    const double x73 = 0.5*x71*x72 + x1*x70 + x1*(x0*x71 + x70) + x30*x71 + x69;
    const double x74 = -0.4331*x67 - 0.01015*x13*x22 + 0.0203*x66 - x60*x68 - x73;
    const double x75 = x37*x74 + x39*x63;
    const double x76 = x57*x58 + x59*x75;
    const double x77 = sin(q[5]);
    const double x78 = cos(q[5]);
    const double x79 = -x15;
    const double x80 = x59*x79;
    const double x81 = x22*x39*x57 - x80;
    const double x82 = x78*x81;
    const double x83 = 0.032*x22*x37*x77 - 0.032*x82;
    const double x84 = dq[4] + x46;
    const double x85 = x77*x84;
    const double x86 = dq[3] + x33 - x54;
    const double x87 = x59*x86;
    const double x88 = x41*x57;
    const double x89 = -x87 + x88;
    const double x90 = x78*x89;
    const double x91 = x85 + x90;
    const double x92 = ((1.0/2.0))*x91;
    const double x93 = -0.032*x85 - 0.032*x90;
    const double x94 = x47*x77;
    const double x95 = x82 - x94;
    const double x96 = ((1.0/2.0))*x95;
    const double x97 = ((4.0/125.0))*x78;
    const double x98 = x77*x81;
    const double x99 = -0.032*x98 - x47*x97;
    const double x100 = x77*x89;
    const double x101 = -x100 + x78*x84;
    const double x102 = ((1.0/2.0))*x101;
    const double x103 = -0.032*x100 + 0.032*x78*x84;
    const double x104 = x47*x78;
    const double x105 = -x104 - x98;
    const double x106 = ((1.0/2.0))*x105;
    const double x107 = -0.34*x76 - 0.09*(-x102*x99 - x103*x106 + x76 + x83*x92 + x93*x96);
    const double x108 = x57*x75 - x58*x59;
    const double x109 = x37*x67;
    const double x110 = -dq[3]*x50 - x109;
    const double x111 = ((2.0/125.0))*dq[5];
    const double x112 = x57*x86;
    const double x113 = x41*x59;
    const double x114 = x112 + x113;
    const double x115 = dq[5] + x114;
    const double x116 = ((1.0/2.0))*x115;
    const double x117 = x57*x79;
    const double x118 = x42*x59;
    const double x119 = x117 + x118;
    const double x120 = ((1.0/2.0))*x119;
    const double x121 = -x66;
    const double x122 = x121*x59;
    const double x123 = -x119;
    const double x124 = ((1.0/2.0))*x123;
    const double x125 = dq[3]*x37;
    const double x126 = -x125*x23 + x39*x67;
    const double x127 = x126*x57;
    const double x128 = dq[4]*x124 - x122 + x127;
    const double x129 = ((4.0/125.0))*x77;
    const double x130 = x37*x63;
    const double x131 = -x130 + x39*x74;
    const double x132 = 0.032*x110*x78 + x108*x78 - x111*x95 - x116*x83 - x120*x93 - x128*x129 + x131*x77;
    const double x133 = 0.09*x132;
    const double x134 = 0.09*(0.5*x103*x119 + 0.5*x115*x99 - x105*x111 - x108*x77 - x110*x129 - x128*x97 + x131*x78);
    const double x135 = 0.34*x108 + x133*x78 - x134*x77;
    const double x136 = -0.82*(x23*x56 + x28*x53 - x32 - x34 + x41*x43 - x46*x48 + x49*x50 + x51*x52) + x107*x57 + x135*x59;
    const double x137 = x136 + x36;
    const double x138 = ((7.0/500.0))*x17;
    const double x139 = ((7.0/500.0))*x19;
    const double x140 = x138 + x139;
    const double x141 = 4.8*(-0.007*x65 - x14*x140 + x17*x29 + x19*x29 + x21*x60 + x24*x61 + x62);
    const double x142 = x39*x67;
    const double x143 = ((1.0/2.0))*x79;
    const double x144 = 0.82*(0.019*x142 - dq[3]*x48 - x130 + x143*x51 + x39*x74 + x48*x86);
    const double x145 = 0.34*x131 + x133*x77 + x134*x78 + x144;
    const double x146 = 0.82*(0.019*x109 + dq[3]*x43 - x143*x49 - x43*x86 + x75);
    const double x147 = -x107*x59 + x135*x57 + x146;
    const double x148 = -x145*x37 + x147*x39;
    const double x149 = x141 + x148;
    const double x150 = x137*x8 + x149*x9;
    const double x151 = 17.4*(-0.5*x3*x4 - x3*x5);
    const double x152 = -x137*x9 + x149*x8;
    const double x153 = dq[1]*x3;
    const double x154 = dq[1]*x0;
    const double x155 = ((2.0/125.0))*dq[0];
    const double x156 = ((3.0/500.0))*dq[1];
    const double x157 = 0.5*x3*(x155*x3 - x156) - 0.003*x153 + 0.008*dq[0]*x30 + 0.008*dq[0]*x72 - 0.034*x154 - x1*(0.068*dq[1] - x0*x155) - x69;
    const double x158 = -0.066*x17 - 0.066*x19;
    const double x159 = x145*x39 + x147*x37;
    const double x160 = 0.066*dq[1] + 0.066*dq[2];
    const double x161 = ((69.0/10000.0))*dq[1];
    const double x162 = ((3.0/20000.0))*dq[4];
    const double x163 = -0.0003*x117 - 0.0003*x118;
    const double x164 = -x114;
    const double x165 = -0.0003*x112 - 0.0003*x113;
    const double x166 = 0.0004*dq[4] + 0.0004*x44 - 0.0004*x45;
    const double x167 = ((3.0/40000.0))*dq[5];
    const double x168 = 0.00015*x82 - 0.00015*x94;
    const double x169 = 4e-05*dq[5] + 4e-05*x112 + 4e-05*x113;
    const double x170 = 0.00015*x85 + 0.00015*x90;
    const double x171 = 4e-05*x117 + 4e-05*x118;
    const double x172 = ((3.0/20000.0))*x77;
    const double x173 = 0.5*x115*x168 + 0.5*x119*x170 + 0.00015*x110*x78 + 0.0028799999999999997*x132 - x128*x172 - x167*x95 - x169*x96 - x171*x92;
    const double x174 = -0.00015*x104 - 0.00015*x98;
    const double x175 = -0.00015*x100 + 0.00015*x78*x84;
    const double x176 = ((3.0/20000.0))*x78;
    const double x177 = -0.032*x134 + x102*x171 + x105*x167 + x106*x169 + x110*x172 - x116*x174 - x120*x175 + x128*x176;
    const double x178 = -0.5*x163*x84 - 0.0003*x122 + 0.0003*x127 - 0.0002*x164*x47 + x123*x162 + x124*x166 + x165*x52 - x173*x77 + x177*x78;
    const double x179 = 0.0003*x22*x39*x57 - 0.0003*x80;
    const double x180 = x126*x59;
    const double x181 = x121*x57;
    const double x182 = dq[4]*x81;
    const double x183 = -0.0003*x87 + 0.0003*x88;
    const double x184 = -x102*x168 - x106*x170 + x174*x92 + x175*x96;
    const double x185 = -0.5*x166*x81 + 0.5*x179*x84 + 0.0002*x22*x37*x89 - 0.00034*x180 - 0.00034*x181 - 0.00017*x182 - x183*x52 - x184;
    const double x186 = 0.0018*x44 - 0.0018*x45;
    const double x187 = 0.0018*x38 + 0.0018*x40;
    const double x188 = ((9.0/10000.0))*x47;
    const double x189 = 0.0009*x42*x46 + x178*x59 + x185*x57 - x186*x50 - x187*x52 + x188*x41;
    const double x190 = -0.0069*x65 + 0.014*x141 + 0.0203*x159 + x14*x158 - x160*x23 + x161*x17 + x161*x19 + x189;
    const double x191 = 0.0125*x10 - 0.0125*x11;
    const double x192 = 0.07*dq[1] + 0.07*dq[2];
    const double x193 = 4.8*(0.5*x140*x27 + 0.5*x22*(dq[0]*x138 + dq[0]*x139) - 0.035*dq[1]*x10 + 0.035*dq[1]*x3*x8 - 0.035*x16 - x12*x61 - x60*(-0.014*x33 + 0.014*x54 + x192) - x73);
    const double x194 = -0.00065*x10 + 0.00065*x3*x8;
    const double x195 = 0.0013*dq[3] + 0.0013*x33 - 0.0013*x54;
    const double x196 = dq[3]*x42;
    const double x197 = -0.5*x163*x89 + 0.5*x164*x179 - 0.5*x165*x81 + x124*x183 - x173*x78 - x177*x77;
    const double x198 = 0.5*x187*x79 + 0.0009*x22*x39*x86 - 0.0022*x109 - 0.0011*x196 - 0.019*x146 - x194*x41 - x195*x50 - x197;
    const double x199 = 0.0018*x142 + 0.019*x144 - dq[3]*x188 - x143*x186 + x178*x57 - x185*x59 + x188*x86 + x194*x46 - x195*x52;
    const double x200 = 0.5*x15*x160 - 0.4331*x159 - 0.07*x193 + 0.033*dq[1]*x0*x9 - 0.033*dq[1]*x11 + 0.033*dq[2]*x15 - 0.014*x36 - x14*x191 - x198*x37 + x199*x39;
    const double x201 = dq[0]*x0;
    const double x202 = 0.4331*x148 + 0.07*x141 - 0.0203*x136 - x158*x61 + x191*x28 + x198*x39 + x199*x37 + x23*(-0.0125*x33 + 0.0125*x54) - x60*(-0.066*x25 - 0.066*x26);
    const double x203 = ((13.0/20000.0))*dq[1];
    const double x204 = x70*x9;
    const double x205 = 4.8*(x192 + x204);
    const double x206 = ((1.0/2.0))*x39;
    const double x207 = x206*x51;
    const double x208 = x204 + x68;
    const double x209 = -x208;
    const double x210 = x70*x8;
    const double x211 = 0.0203*x13 - x210;
    const double x212 = 0.4318*x201;
    const double x213 = 0.5*x25 + 0.5*x26;
    const double x214 = -0.5*x33 + 0.5*x54;
    const double x215 = 0.4331*x214 + 0.4331*x61 + 0.01015*x27 - 0.0203*x213;
    const double x216 = -x212 - x215;
    const double x217 = x211*x39 + x216*x37;
    const double x218 = x209*x57 + x217*x59;
    const double x219 = x39*x77;
    const double x220 = x37*x57;
    const double x221 = -0.032*x219 - x220*x97;
    const double x222 = x219 + x220*x78;
    const double x223 = ((1.0/2.0))*x222;
    const double x224 = 0.032*x39*x78 - x129*x220;
    const double x225 = x102*x224;
    const double x226 = -x220*x77 + x39*x78;
    const double x227 = ((1.0/2.0))*x226;
    const double x228 = x103*x227;
    const double x229 = -0.34*x218 - 0.09*(x218 + x221*x92 + x223*x93 - x225 - x228);
    const double x230 = -x209*x59 + x217*x57;
    const double x231 = x211*x37;
    const double x232 = x216*x39 - x231;
    const double x233 = ((1.0/2.0))*dq[3];
    const double x234 = x214*x37;
    const double x235 = -x233*x37 - x234;
    const double x236 = ((1.0/2.0))*x37;
    const double x237 = dq[4]*x59;
    const double x238 = -x213;
    const double x239 = x238*x59;
    const double x240 = x214*x39;
    const double x241 = x233*x39 + x240;
    const double x242 = -x236*x237 - x239 + x241*x57;
    const double x243 = x236*x59;
    const double x244 = -0.032*x235*x78 + x111*x222 + x116*x221 + x129*x242 + x243*x93;
    const double x245 = x230*x78 + x232*x77 - x244;
    const double x246 = 0.09*x245;
    const double x247 = -0.5*x103*x37*x59 - 0.5*x115*x224 + x111*x226 + x129*x235 + x242*x97;
    const double x248 = 0.09*(-x230*x77 + x232*x78 - x247);
    const double x249 = 0.34*x230 + x246*x78 - x248*x77;
    const double x250 = -0.82*(0.5*x37*x49 + 0.0095*x37*x41 + 0.0095*x39*x46 - x207 - x208) + x229*x57 + x249*x59;
    const double x251 = x205 + x250;
    const double x252 = x251*x9;
    const double x253 = 4.8*x210;
    const double x254 = ((19.0/2000.0))*x39;
    const double x255 = 0.019*x240 + dq[3]*x254 - x254*x86;
    const double x256 = 0.82*(x216*x39 - x231 + x255);
    const double x257 = 0.34*x232 + x246*x77 + x248*x78 + x256;
    const double x258 = x257*x37;
    const double x259 = ((19.0/2000.0))*x37;
    const double x260 = 0.019*x234 + dq[3]*x259 - x259*x86;
    const double x261 = 0.82*(x217 + x260);
    const double x262 = -x229*x59 + x249*x57 + x261;
    const double x263 = -x253 - x258 + x262*x39;
    const double x264 = x251*x8 + x263*x9;
    const double x265 = 17.4*dq[1];
    const double x266 = dq[0]*x3;
    const double x267 = -0.068*x201 - 0.006*x266;
    const double x268 = x257*x39 + x262*x37;
    const double x269 = 0.00015*x219 + x176*x220;
    const double x270 = x37*x59;
    const double x271 = ((1.0/50000.0))*x270;
    const double x272 = -0.5*x115*x269 - 0.5*x170*x37*x59 - 0.00015*x235*x78 + x167*x222 + x169*x223 + x172*x242 + x271*x91;
    const double x273 = 0.0028799999999999997*x245 - x272;
    const double x274 = 0.00015*x39*x78 - x172*x220;
    const double x275 = x101*x271 - x116*x274 + x167*x226 + x169*x227 + x172*x235 - x175*x243 + x176*x242;
    const double x276 = -0.032*x248 + x275;
    const double x277 = 0.0003*x239 - 0.0003*x241*x57 - 0.00015*x37*x59*x84 - 0.0002*x164*x39 + x162*x270 + x165*x206 + x166*x243;
    const double x278 = -x273*x77 + x276*x78 - x277;
    const double x279 = x241*x59;
    const double x280 = x238*x57;
    const double x281 = dq[4]*x220;
    const double x282 = -x102*x269 - x170*x227 + x175*x223 + x274*x92;
    const double x283 = -0.5*x166*x220 + 0.5*x183*x39 + 0.00015*x37*x57*x84 - 0.0002*x39*x89 - 0.00034*x279 - 0.00034*x280 - 0.00017*x281 - x282;
    const double x284 = ((9.0/10000.0))*x39;
    const double x285 = 0.0009*x37*x46 - x186*x236 + x187*x206 + x283*x57 - x284*x41;
    const double x286 = x278*x59 + x285;
    const double x287 = 0.0069*x25 + 0.0069*x26;
    const double x288 = -0.014*x253 + 0.0203*x268 + x286 + x287;
    const double x289 = -x273*x78 - x276*x77;
    const double x290 = ((3.0/20000.0))*x89;
    const double x291 = -0.5*x165*x37*x57 - 0.5*x183*x37*x59 + 0.00015*x164*x220 + x270*x290;
    const double x292 = -0.0009*x37*x86 + 0.0022*x234 + 0.0011*x125 + x195*x236 + x291;
    const double x293 = -0.019*x261 - x289 - x292;
    const double x294 = 0.0018*x240 + dq[3]*x284 + x195*x206 - x283*x59 - x284*x86;
    const double x295 = 0.019*x256 + x278*x57 + x294;
    const double x296 = -0.07*dq[0]*x3*x8 + 0.07*x54;
    const double x297 = 4.8*(-x212 - x296);
    const double x298 = -0.05975*dq[0]*x0*x9 + 0.05975*x33;
    const double x299 = -0.4331*x268 - 0.07*x297 - 0.014*x205 - x293*x37 + x295*x39 - x298;
    const double x300 = 0.4331*(-x258 + x262*x39) - 0.07*x253 - 0.0203*x250 + x293*x39 + x295*x37;
    const double x301 = 0.00065*x25 + 0.00065*x26;
    const double x302 = 0.0004*x234 + 0.0002*x125 + x291;
    const double x303 = 4e-05*x279 + 4e-05*x280 + 2e-05*x281 + x282;
    const double x304 = 4.8*x192;
    const double x305 = -0.0203*x44;
    const double x306 = -x215;
    const double x307 = -x305 + x306*x37;
    const double x308 = -x307*x59 + x57*x68;
    const double x309 = 0.34*x308 - 0.09*(0.5*x221*x91 + 0.5*x222*x93 - x225 - x228 - x308);
    const double x310 = x307*x57 + x59*x68;
    const double x311 = -0.0203*x38 + x306*x39;
    const double x312 = -x244 + x310*x78 + x311*x77;
    const double x313 = 0.09*x312;
    const double x314 = 0.09*(-x247 - x310*x77 + x311*x78);
    const double x315 = 0.34*x310 + x313*x78 - x314*x77;
    const double x316 = -0.82*(-x207 + x236*x49 + x254*x46 + x259*x41 - x68) + x309*x57 + x315*x59;
    const double x317 = x304 + x316;
    const double x318 = 0.82*(x255 + x311);
    const double x319 = 0.34*x311 + x313*x77 + x314*x78 + x318;
    const double x320 = 0.82*(x260 - x305 + x306*x37);
    const double x321 = -x309*x59 + x315*x57 + x320;
    const double x322 = -x319*x37 + x321*x39;
    const double x323 = x317*x8 + x322*x9;
    const double x324 = -x317*x9 + x322*x8;
    const double x325 = x319*x39 + x321*x37;
    const double x326 = 0.0028799999999999997*x312 - x272;
    const double x327 = -0.032*x314 + x275;
    const double x328 = -x277 - x326*x77 + x327*x78;
    const double x329 = x285 + x328*x59;
    const double x330 = 0.0203*x325 + x287 + x329;
    const double x331 = -x326*x78 - x327*x77;
    const double x332 = -0.019*x320 - x292 - x331;
    const double x333 = 0.019*x318 + x294 + x328*x57;
    const double x334 = -4.8*x296;
    const double x335 = -0.4331*x325 - 0.07*x334 - 0.014*x304 - x298 - x332*x37 + x333*x39;
    const double x336 = 0.4331*x322 - 0.0203*x316 + x332*x39 + x333*x37;
    const double x337 = ((2.0/125.0))*x77;
    const double x338 = ((1.0/2.0))*x59;
    const double x339 = x338*x77;
    const double x340 = x338*x78;
    const double x341 = 0.09*(0.016*x59*x78*x91 - x101*x337*x59 - x103*x339 - x340*x93);
    const double x342 = x111*x77;
    const double x343 = -0.5*x38 - 0.5*x40;
    const double x344 = ((1.0/2.0))*x57;
    const double x345 = 0.5*x44 - 0.5*x45;
    const double x346 = -dq[4]*x344 + x345*x57;
    const double x347 = 0.5*x103*x57 + 0.016*x115*x59*x77 - x129*x343 - x342*x59 - x346*x97;
    const double x348 = 0.09*x77;
    const double x349 = 0.032*x343*x78 + 0.016*dq[5]*x59*x78 - 0.016*x115*x59*x78 - x129*x346 - x344*x93;
    const double x350 = 0.09*x349*x78 - x347*x348;
    const double x351 = -x341*x57 + x350*x59;
    const double x352 = 0.09*x78;
    const double x353 = x347*x352 + x348*x349;
    const double x354 = x341*x59 + x350*x57;
    const double x355 = -x353*x37 + x354*x39;
    const double x356 = x351*x8 + x355*x9;
    const double x357 = -x351*x9 + x355*x8;
    const double x358 = x353*x39 + x354*x37;
    const double x359 = ((3.0/40000.0))*x91;
    const double x360 = ((3.0/40000.0))*x101;
    const double x361 = x170*x339 + x175*x340 - x359*x59*x77 - x360*x59*x78;
    const double x362 = -0.00015*x59*x84 - 0.00034*x345*x59 + 0.00017*x237 + x166*x338 + x361;
    const double x363 = x167*x78;
    const double x364 = ((3.0/40000.0))*x115;
    const double x365 = x364*x78;
    const double x366 = ((1.0/50000.0))*x57;
    const double x368 = 0.0028799999999999997*x349 + x169*x340 + x170*x344 - x172*x346 + x176*x343 + x363*x59 - x365*x59 - x366*x91;
    const double x369 = x167*x77;
    const double x370 = -0.0028799999999999997*x347 + x101*x366 + x169*x339 + x172*x343 - x175*x344 + x176*x346 - x364*x59*x77 + x369*x59;
    const double x371 = 0.0003*x345*x57 + 0.00015*x57*x84 - x162*x57 - x166*x344 - x368*x77 + x370*x78;
    const double x372 = x362*x57 + x371*x59;
    const double x373 = 0.0203*x358 + x372;
    const double x374 = -0.5*x183*x57 - 0.00015*x164*x59 + x165*x338 + x290*x57 - x368*x78 - x370*x77;
    const double x375 = -0.00085*x38 - 0.00085*x40 - x374;
    const double x376 = 0.00065*x44 - 0.00065*x45 - x362*x59 + x371*x57;
    const double x377 = -0.4331*x358 - x37*x375 + x376*x39;
    const double x378 = 0.4331*x355 - 0.0203*x351 + x37*x376 + x375*x39;
    const double x379 = -0.5*x112 - 0.5*x113;
    const double x380 = 0.016*x115*x77 - x129*x379 - x342;
    const double x381 = 0.016*x115*x78 - x111*x78 - x379*x97;
    const double x382 = -x348*x381 + x352*x380;
    const double x383 = ((1.0/2.0))*x78;
    const double x384 = 0.09*(0.5*x77*x93 - 0.016*x101*x78 - x103*x383 - x337*x91);
    const double x385 = x382*x59 - x384*x57;
    const double x386 = x348*x380 + x352*x381;
    const double x387 = x382*x57 + x384*x59;
    const double x388 = -x37*x386 + x387*x39;
    const double x389 = x385*x8 + x388*x9;
    const double x390 = -x385*x9 + x388*x8;
    const double x391 = x37*x387 + x386*x39;
    const double x392 = ((1.0/2.0))*x77;
    const double x393 = -x170*x383 + x175*x392 + x359*x78 - x360*x77;
    const double x394 = 0.00022*x59*x86 - 0.00022*x88 - x393;
    const double x395 = 0.0028799999999999997*x380 + 7.5e-05*x115*x77 - x169*x392 - x172*x379 - x369;
    const double x396 = -0.0028799999999999997*x381 + x169*x383 + x176*x379 + x363 - x365;
    const double x397 = -0.0002*x112 - 0.0002*x113 - x395*x77 + x396*x78;
    const double x398 = x394*x57 + x397*x59;
    const double x399 = 0.0203*x391 + x398;
    const double x400 = x395*x78 + x396*x77;
    const double x401 = -x394*x59 + x397*x57;
    const double x402 = -0.4331*x391 - x37*x400 + x39*x401;
    const double x403 = 0.4331*x388 - 0.0203*x385 + x37*x401 + x39*x400;
    const double x404 = -2e-05*x100 + 2e-05*x78*x84;
    const double x405 = -2e-05*x85 - 2e-05*x90;
    const double x406 = x404*x78 - x405*x77;
    const double x407 = x406*x59;
    const double x408 = x404*x77 + x405*x78;
    const double x409 = -x37*x408 + x39*x406*x57;
    const double x410 = x220*x406 + x39*x408;
    out[0] = -0.2435*(-x0*(x150 + x7) + x3*(x151 + x152)) - x0*(0.0934*x150 - 0.0725*x153 + 0.2784*x6 + 0.10439999999999999*x157 - x190*x9 + x200*x8) - x3*(-0.0934*x152 - 0.016*x151 - 0.4318*(x159 + x193) + 0.4665*x154 - 1.1831999999999998*x157 + x190*x8 + x200*x9);
    out[1] = 0.068*x7 - 0.006*x151 + 0.4318*x150 + 0.394*x201*x3 + x202;
    out[2] = x202;
    out[3] = 0.00065*dq[2]*x22 - x17*x203 - x189 - x19*x203;
    out[4] = -0.0004*x109 - 0.0002*x196 - x197;
    out[5] = 4e-05*x180 + 4e-05*x181 + 2e-05*x182 + x184;
    out[6] = -0.2435*(-x0*(-17.4*x156 + x264) + x3*(-1.1831999999999998*dq[1] - x252 + x263*x8)) - x0*(0.0934*x264 - 0.0725*x266 + 0.10439999999999999*x267 - 9.6e-05*x265 - x288*x9 + x299*x8) - x3*(-0.0934*(-x252 + x263*x8) - 0.4318*(x268 + x297) + 0.4665*x201 - 1.1831999999999998*x267 + 0.001088*x265 + x288*x8 + x299*x9);
    out[7] = 0.4318*x264 + x300;
    out[8] = x300;
    out[9] = -x286 - x301;
    out[10] = -x289 - x302;
    out[11] = x303;
    out[12] = -0.2435*(-x0*x323 + x3*x324) - x0*(0.0934*x323 - x330*x9 + x335*x8) - x3*(-0.0934*x324 - 0.4318*(x325 + x334) + x330*x8 + x335*x9);
    out[13] = 0.4318*x323 + x336;
    out[14] = x336;
    out[15] = -x301 - x329;
    out[16] = -x302 - x331;
    out[17] = x303;
    out[18] = -0.2435*(-x0*x356 + x3*x357) - x0*(0.0934*x356 - x373*x9 + x377*x8) - x3*(-0.0934*x357 - 0.4318*x358 + x373*x8 + x377*x9);
    out[19] = 0.4318*x356 + x378;
    out[20] = x378;
    out[21] = -x372;
    out[22] = -0.0002*x38 - 0.0002*x40 - x374;
    out[23] = 4e-05*x345*x59 - 2e-05*x237 - x361;
    out[24] = -0.2435*(-x0*x389 + x3*x390) - x0*(0.0934*x389 - x399*x9 + x402*x8) - x3*(-0.0934*x390 - 0.4318*x391 + x399*x8 + x402*x9);
    out[25] = 0.4318*x389 + x403;
    out[26] = x403;
    out[27] = -x398;
    out[28] = x400;
    out[29] = -2e-05*x87 + 2e-05*x88 + x393;
    out[30] = -x0*(-x407*x9 + x409*x8) - x3*(x407*x8 + x409*x9);
    out[31] = x410;
    out[32] = x410;
    out[33] = -x407;
    out[34] = x408;
    out[35] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 148 (add 50, mul 88, div 0, calls 10)
 */
void puma560_fixed_gravity(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = cos(q[1]);
    const double x1 = sin(q[1]);
    const double x2 = 9.81*x1;
    const double x3 = 17.4*x2;
    const double x4 = sin(q[2]);
    const double x5 = cos(q[2]);
    const double x6 = -9.81*x0*x5 + x2*x4;
    const double x7 = 4.8*x6;
    const double x8 = -x6;
    const double x9 = cos(q[4]);
    const double x10 = sin(q[4]);
    const double x11 = 9.81*x0;
    const double x12 = -x11*x4 - x2*x5;
    const double x13 = cos(q[3]);
    const double x14 = x12*x13;
    const double x15 = x10*x14 + x8*x9;
    const double x16 = -0.43000000000000005*x15;
    const double x17 = -x10*x8 + x12*x13*x9;
    const double x18 = cos(q[5]);
    const double x19 = sin(q[5]);
    const double x20 = sin(q[3]);
    const double x21 = x12*x20;
    const double x22 = x17*x18 - x19*x21;
    const double x23 = 0.09*x22;
    const double x24 = -x17*x19 - x18*x21;
    const double x25 = 0.09*x24;
    const double x26 = x19*x25;
    const double x27 = 0.34*x17 + x18*x23 - x26;
    const double x28 = -0.82*x8 + x10*x27 + x16*x9;
    const double x29 = x28 + x7;
    const double x30 = x29*x4;
    const double x31 = 4.8*x12;
    const double x32 = 0.82*x21;
    const double x33 = 0.09*x18*x24 + 0.09*x19*x22 - 0.34*x21 - x32;
    const double x34 = 0.82*x14;
    const double x35 = -x10*x16 + x27*x9 + x34;
    const double x36 = x13*x35 - x20*x33;
    const double x37 = x31 + x36;
    const double x38 = 17.4*x11;
    const double x39 = x29*x5 + x37*x4;
    const double x40 = -0.032*x18*x25 - 0.032*x19*x23;
    const double x41 = x10*x40;
    const double x42 = x13*x33 + x20*x35;
    const double x43 = 0.014*x31 + 0.0203*x42 + x41;
    const double x44 = -0.0028799999999999997*x18*x22 + 0.032*x26;
    const double x45 = -0.019*x34 - x44;
    const double x46 = -0.019*x32 + x40*x9;
    const double x47 = -0.4331*x42 - 0.014*x7 + x13*x46 - x20*x45;
    const double x48 = 0.4331*x36 + 0.07*x31 - 0.0203*x28 + x13*x45 + x20*x46;
    out[0] = -0.2435*(x0*(-x3 - x30 + x37*x5) - x1*(-x38 + x39)) - x0*(0.016*x3 - 0.0934*(-x30 + x37*x5) - 0.4318*x42 + x4*x47 + x43*x5) - x1*(-0.016*x38 + 0.0934*x39 - x4*x43 + x47*x5);
    out[1] = 0.4318*x39 - 0.068*x38 + 0.006*x3 + x48;
    out[2] = x48;
    out[3] = -x41;
    out[4] = -x44;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_fixed_friction(const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = puma560_fixed_sign(dq[0]);
    const double x1 = puma560_fixed_sign(dq[1]);
    const double x2 = puma560_fixed_sign(dq[2]);
    const double x3 = puma560_fixed_sign(dq[3]);
    const double x4 = puma560_fixed_sign(dq[4]);
    const double x5 = puma560_fixed_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0];
    out[1] = 2.9649125*x1*x1 + 10.6197775*x1 + 9.496868641825*dq[1];
    out[2] = 0.72503505*x2*x2 + 6.36419655*x2 + 3.9804259903722*dq[2];
    out[3] = 1.06831142*x3 + 0.411645229697152*dq[3] - 0.21670374*x3*x3;
    out[4] = -0.18843826*x4*x4 + 0.85444524*x4 + 0.4272830209354*dq[4];
    out[5] = -0.25076322*x5*x5 + 0.55443978*x5 + 0.2158232532732*dq[5];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 621 (add 245, mul 360, div 0, calls 16)
 */
void puma560_fixed_bias(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = puma560_fixed_sign(dq[0]);
    const double x1 = sin(q[1]);
    const double x2 = cos(q[1]);
    const double x3 = 9.81*x2;
    const double x4 = dq[0]*x2;
    const double x5 = ((2.0/125.0))*x4;
    const double x6 = ((3.0/500.0))*dq[1];
    const double x7 = x5 - x6;
    const double x8 = dq[0]*x1;
    const double x9 = -0.006*x8 + 0.068*dq[0]*x2;
    const double x10 = dq[0]*x1*x9 - dq[1]*x5 + dq[1]*x7 - x3;
    const double x11 = 17.4*x10;
    const double x12 = cos(q[2]);
    const double x13 = sin(q[2]);
    const double x14 = x13*x8;
    const double x15 = dq[1]*x14;
    const double x16 = x12*x4;
    const double x17 = x14 - x16;
    const double x18 = dq[2]*x17;
    const double x19 = dq[0]*dq[0];
    const double x20 = x1*x19*x2;
    const double x21 = 0.4318*x20 - x3;
    const double x22 = x12*x21;
    const double x23 = dq[1] + dq[2];
    const double x24 = ((7.0/100.0))*dq[1];
    const double x25 = 0.014*x14 - 0.014*x16 + 0.07*dq[2] + x24;
    const double x26 = x12*x8;
    const double x27 = x13*x4;
    const double x28 = -x26 - x27;
    const double x29 = 0.07*x26 + 0.07*x27;
    const double x30 = 9.81*x1;
    const double x31 = x19*x2*x2;
    const double x32 = 0.4318*dq[1];
    const double x33 = -0.0934*x8 + x32;
    const double x34 = -0.4318*x31 - 0.0934*dq[0]*dq[1]*x1 - dq[1]*x33 - x30;
    const double x35 = x13*x34;
    const double x36 = 4.8*(0.014*dq[0]*dq[1]*x12*x2 - 0.014*x15 - 0.014*x18 + x22 + x23*x25 - x28*x29 - x35);
    const double x37 = cos(q[3]);
    const double x38 = x23*x37;
    const double x39 = sin(q[3]);
    const double x40 = x28*x39;
    const double x41 = x38 - x40;
    const double x42 = 0.019*x28*x39 - 0.019*x38;
    const double x43 = x23*x39;
    const double x44 = x28*x37;
    const double x45 = x43 + x44;
    const double x46 = 0.019*x43 + 0.019*x44;
    const double x47 = x23*x23;
    const double x48 = 0.0203*x17 - 0.4331*x28;
    const double x49 = 0.4331*x47 + x22 - x28*x48 - x35;
    const double x50 = cos(q[4]);
    const double x51 = -x49;
    const double x52 = sin(q[4]);
    const double x53 = x12*x34 + x13*x21;
    const double x54 = 0.0203*x47 + x17*x48 + x53;
    const double x55 = dq[1]*x26;
    const double x56 = dq[1]*x27;
    const double x57 = dq[2]*x28;
    const double x58 = x55 + x56 - x57;
    const double x59 = -dq[1]*x16 + x15 + x18;
    const double x60 = 0.2435*x19;
    const double x61 = -0.0934*x31 + x32*x8 + x33*x8 + x60;
    const double x62 = -0.0203*x23*x28 + 0.0203*x58 - 0.4331*x17*x23 - 0.4331*x59 - x61;
    const double x63 = x37*x54 + x39*x62;
    const double x64 = x50*x51 + x52*x63;
    const double x65 = sin(q[5]);
    const double x66 = dq[4] + x41;
    const double x67 = x65*x66;
    const double x68 = cos(q[5]);
    const double x69 = dq[3] - x14 + x16;
    const double x70 = x52*x69;
    const double x71 = x45*x50;
    const double x72 = -x70 + x71;
    const double x73 = x68*x72;
    const double x74 = x67 + x73;
    const double x75 = -0.032*x67 - 0.032*x73;
    const double x76 = x65*x72;
    const double x77 = x66*x68 - x76;
    const double x78 = 0.032*x66*x68 - 0.032*x76;
    const double x79 = -0.34*x64 - 0.09*(x64 + x74*x75 - x77*x78);
    const double x80 = x50*x63 - x51*x52;
    const double x81 = dq[3]*x45;
    const double x82 = x39*x59;
    const double x83 = -x81 - x82;
    const double x84 = ((4.0/125.0))*dq[5];
    const double x85 = x50*x69;
    const double x86 = x45*x52;
    const double x87 = x85 + x86;
    const double x88 = dq[5] + x87;
    const double x89 = -x58;
    const double x90 = x52*x89;
    const double x91 = -x87;
    const double x92 = dq[4]*x91;
    const double x93 = dq[3]*x41;
    const double x94 = x37*x59;
    const double x95 = x93 + x94;
    const double x96 = x50*x95;
    const double x97 = -x90 + x92 + x96;
    const double x98 = ((4.0/125.0))*x65;
    const double x99 = x39*x54;
    const double x100 = x37*x62 - x99;
    const double x101 = 0.032*x68*x83 + x100*x65 + x68*x80 - x74*x84 - x75*x88 - x97*x98;
    const double x102 = 0.09*x101;
    const double x103 = 0.09*(-0.032*x68*x97 + x100*x68 - x65*x80 - x77*x84 + x78*x88 - x83*x98);
    const double x104 = 0.34*x80 + x102*x68 - x103*x65;
    const double x105 = -0.82*(-x41*x42 + x45*x46 - x49) + x104*x52 + x50*x79;
    const double x106 = x105 + x36;
    const double x107 = ((7.0/500.0))*x26;
    const double x108 = ((7.0/500.0))*x27;
    const double x109 = x107 + x108;
    const double x110 = 4.8*(-0.014*x57 + dq[1]*x107 + dq[1]*x108 - x109*x23 + x17*x29 + x53);
    const double x111 = 0.82*(0.019*x93 + 0.019*x94 + x37*x62 + x42*x69 - x99);
    const double x112 = 0.34*x100 + x102*x65 + x103*x68 + x111;
    const double x113 = 0.82*(0.019*x81 + 0.019*x82 - x46*x69 + x63);
    const double x114 = x104*x50 + x113 - x52*x79;
    const double x115 = -x112*x39 + x114*x37;
    const double x116 = x110 + x115;
    const double x117 = x106*x12 + x116*x13;
    const double x118 = ((2.0/125.0))*x8;
    const double x119 = 0.068*dq[1] - x118;
    const double x120 = 17.4*(-dq[1]*x118 - dq[1]*x119 - x30 - x4*x9);
    const double x121 = -x106*x13 + x116*x12;
    const double x122 = -0.068*dq[1]*x8 + dq[0]*x2*x7 - x119*x8 - x4*x6 - x60;
    const double x123 = -0.066*x26 - 0.066*x27;
    const double x124 = x112*x37 + x114*x39;
    const double x125 = ((33.0/500.0))*dq[1];
    const double x126 = 0.066*dq[2] + x125;
    const double x127 = 0.0018*x43 + 0.0018*x44;
    const double x128 = 0.0004*dq[4] + 0.0004*x38 - 0.0004*x40;
    const double x129 = -0.0003*x70 + 0.0003*x71;
    const double x130 = dq[4]*x72;
    const double x131 = x52*x95;
    const double x132 = x50*x89;
    const double x133 = 0.00015*x66*x68 - 0.00015*x76;
    const double x134 = 0.00015*x67 + 0.00015*x73;
    const double x135 = x133*x74 - x134*x77;
    const double x136 = -0.00034*x130 - 0.00034*x131 - 0.00034*x132 - x128*x72 + x129*x66 - x135;
    const double x137 = -0.0003*x85 - 0.0003*x86;
    const double x138 = ((3.0/20000.0))*dq[5];
    const double x139 = 4e-05*dq[5] + 4e-05*x85 + 4e-05*x86;
    const double x140 = ((3.0/20000.0))*x65;
    const double x141 = 0.00015*x68*x83 + 0.0028799999999999997*x101 + x134*x88 - x138*x74 - x139*x74 - x140*x97;
    const double x142 = -0.032*x103 + 0.00015*x68*x97 - x133*x88 + x138*x77 + x139*x77 + x140*x83;
    const double x143 = -0.0003*x90 + 0.0003*x92 + 0.0003*x96 + x128*x91 - x137*x66 - x141*x65 + x142*x68;
    const double x144 = 0.0018*x38 - 0.0018*x40;
    const double x145 = x127*x41 + x136*x50 + x143*x52 - x144*x45;
    const double x146 = 0.0203*x124 + 0.0138*x55 + 0.0138*x56 - 0.0138*x57 + 0.014*x110 + x123*x23 - x126*x28 + x145;
    const double x147 = 0.0125*x14 - 0.0125*x16;
    const double x148 = 4.8*(0.07*dq[0]*dq[1]*x12*x2 - 0.07*x18 + x109*x28 - x14*x24 - x17*x25 - x61);
    const double x149 = 0.0013*dq[3] - 0.0013*x14 + 0.0013*x16;
    const double x150 = x129*x91;
    const double x151 = -0.0022*x81 - 0.0022*x82 - 0.019*x113 + x127*x69 + x137*x72 + x141*x68 + x142*x65 - x149*x45 - x150;
    const double x152 = 0.0018*x93 + 0.0018*x94 + 0.019*x111 - x136*x52 + x143*x50 - x144*x69 + x149*x41;
    const double x153 = -0.4331*x124 + 0.066*dq[0]*dq[1]*x1*x13 + 0.066*dq[2]*x17 - 0.014*x36 - 0.07*x148 - x125*x16 + x126*x17 - x147*x23 - x151*x39 + x152*x37;
    const double x154 = puma560_fixed_sign(dq[1]);
    const double x155 = -0.0203*x105 + 0.4331*x115 + 0.07*x110 - x123*x17 + x147*x28 + x151*x37 + x152*x39;
    const double x156 = puma560_fixed_sign(dq[2]);
    const double x157 = puma560_fixed_sign(dq[3]);
    const double x158 = puma560_fixed_sign(dq[4]);
    const double x159 = puma560_fixed_sign(dq[5]);
    out[0] = -0.2435*(-x1*(x11 + x117) + x2*(x120 + x121)) - 1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0] - x1*(-0.145*dq[1]*x4 + 0.2784*x10 + 0.10439999999999999*x122 + 0.0934*x117 + x12*x153 - x13*x146) - x2*(-0.016*x120 - 1.1831999999999998*x122 + 0.933*dq[1]*x8 - 0.4318*(x124 + x148) - 0.0934*x121 + x12*x146 + x13*x153);
    out[1] = -0.006*x120 + 0.068*x11 + 0.394*x20 + 2.9649125*x154*x154 + 0.4318*x117 + 10.6197775*x154 + 9.496868641825*dq[1] + x155;
    out[2] = 0.72503505*x156*x156 + 6.36419655*x156 + 3.9804259903722*dq[2] + x155;
    out[3] = 0.0013*dq[2]*x28 - 0.0013*x55 - 0.0013*x56 - 0.21670374*x157*x157 + 1.06831142*x157 + 0.411645229697152*dq[3] - x145;
    out[4] = -0.0004*x81 - 0.0004*x82 - 0.18843826*x158*x158 + 0.85444524*x158 + 0.4272830209354*dq[4] + x137*x72 + x141*x68 + x142*x65 - x150;
    out[5] = 4e-05*x130 + 4e-05*x131 + 4e-05*x132 - 0.25076322*x159*x159 + 0.55443978*x159 + 0.2158232532732*dq[5] + x135;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need [kg m^2 (columns 1..n), N m (column n+1)]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1304 (add 520, mul 768, div 0, calls 16)
 */
void puma560_fixed_mass_matrix_bias(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ*(PUMA560_FIXED_NQ+1)])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = 0.2435*x0;
    const double x2 = ((2.0/125.0))*x0;
    const double x3 = x1 - x2;
    const double x4 = 17.4*x3;
    const double x5 = cos(q[2]);
    const double x6 = sin(q[2]);
    const double x7 = cos(q[1]);
    const double x8 = x6*x7;
    const double x9 = ((7.0/500.0))*x8;
    const double x10 = x0*x5;
    const double x11 = ((7.0/500.0))*x10;
    const double x12 = -0.0934*x0;
    const double x13 = x1 + x12;
    const double x14 = 0.2435*x7;
    const double x15 = 0.0934*x7 - x14;
    const double x16 = x13*x5 - x15*x6;
    const double x17 = 4.8*(x11 + x16 + x9);
    const double x18 = -x16;
    const double x19 = cos(q[4]);
    const double x20 = sin(q[4]);
    const double x21 = cos(q[3]);
    const double x22 = x13*x6 + x15*x5;
    const double x23 = sin(q[3]);
    const double x24 = x0*x6;
    const double x25 = x5*x7;
    const double x26 = x24 - x25;
    const double x27 = -x10 - x8;
    const double x28 = 0.4318*x7 + 0.0203*x26 - 0.4331*x27;
    const double x29 = x21*x22 + x23*x28;
    const double x30 = x18*x19 + x20*x29;
    const double x31 = -0.43000000000000005*x30;
    const double x32 = -x18*x20 + x19*x29;
    const double x33 = cos(q[5]);
    const double x34 = x23*x27;
    const double x35 = ((4.0/125.0))*x33;
    const double x36 = sin(q[5]);
    const double x37 = -x26;
    const double x38 = x20*x37;
    const double x39 = x19*x21*x27 - x38;
    const double x40 = ((4.0/125.0))*x39;
    const double x41 = x22*x23;
    const double x42 = x21*x28 - x41;
    const double x43 = x32*x33 - x34*x35 - x36*x40 + x36*x42;
    const double x44 = 0.09*x43;
    const double x45 = ((4.0/125.0))*x36;
    const double x46 = 0.09*(-x32*x36 - x33*x40 + x33*x42 + x34*x45);
    const double x47 = 0.34*x32 + x33*x44 - x36*x46;
    const double x48 = -0.82*x18 + x19*x31 + x20*x47;
    const double x49 = x17 + x48;
    const double x50 = ((7.0/500.0))*x25;
    const double x51 = ((7.0/500.0))*x24;
    const double x52 = 4.8*(x22 - x50 + x51);
    const double x53 = ((19.0/1000.0))*x21;
    const double x54 = 0.82*(x21*x28 + x27*x53 - x41);
    const double x55 = 0.34*x42 + x33*x46 + x36*x44 + x54;
    const double x56 = ((19.0/1000.0))*x23;
    const double x57 = 0.82*(x27*x56 + x29);
    const double x58 = x19*x47 - x20*x31 + x57;
    const double x59 = x21*x58 - x23*x55;
    const double x60 = x52 + x59;
    const double x61 = x49*x5 + x6*x60;
    const double x62 = 17.4*(0.016*x7 - x14);
    const double x63 = -x49*x6 + x5*x60;
    const double x64 = ((3.0/500.0))*x0;
    const double x65 = 0.068*x7 - x64;
    const double x66 = x21*x55 + x23*x58;
    const double x67 = ((17.0/50000.0))*x19;
    const double x68 = x21*x27;
    const double x69 = ((17.0/50000.0))*x20;
    const double x70 = -x37*x67 - x68*x69;
    const double x71 = ((3.0/20000.0))*x33;
    const double x72 = ((3.0/20000.0))*x36;
    const double x73 = 0.0028799999999999997*x43 - x34*x71 - x39*x72;
    const double x74 = -0.032*x46 + 0.00015*x33*x39 - x34*x72;
    const double x75 = 0.0003*x19*x21*x27 - 0.0003*x38 + x33*x74 - x36*x73;
    const double x76 = x19*x70 + x20*x75;
    const double x77 = 0.0138*x24 - 0.0138*x25 + 0.014*x52 + 0.0203*x66 + x76;
    const double x78 = ((33.0/500.0))*x10;
    const double x79 = ((33.0/500.0))*x8;
    const double x80 = 0.4318*x7;
    const double x81 = ((7.0/100.0))*x10;
    const double x82 = ((7.0/100.0))*x8;
    const double x83 = 4.8*(x80 + x81 + x82);
    const double x84 = -0.019*x57 - 0.0022*x34 + x33*x73 + x36*x74;
    const double x85 = 0.019*x54 + 0.0018*x68 + x19*x75 - x20*x70;
    const double x86 = -0.014*x17 - 0.07*x83 - 0.4331*x66 + x21*x85 - x23*x84 - x78 - x79;
    const double x88 = 0.07*x52 - 0.0203*x48 + 0.4331*x59 + x21*x84 + x23*x85;
    const double x89 = ((13.0/10000.0))*x24;
    const double x90 = ((1.0/25000.0))*x19;
    const double x91 = ((1.0/25000.0))*x20;
    const double x93 = 0.4318*x5;
    const double x94 = 4.8*x93;
    const double x95 = 0.0203 - x93;
    const double x96 = 0.4318*x6;
    const double x97 = 0.4331 + x96;
    const double x98 = x21*x97;
    const double x99 = x19*x95 + x20*x98;
    const double x100 = -0.43000000000000005*x99;
    const double x101 = x19*x98 - x20*x95;
    const double x102 = x23*x97;
    const double x103 = x19*x23;
    const double x104 = -0.032*x21*x33 + x103*x45;
    const double x105 = 0.09*(x101*x33 - x102*x36 - x104);
    const double x106 = 0.032*x21*x36 + x103*x35;
    const double x107 = 0.09*(-x101*x36 - x102*x33 - x106);
    const double x108 = 0.34*x101 + x105*x33 - x107*x36;
    const double x109 = -0.82*x95 + x100*x19 + x108*x20;
    const double x110 = x109 + x94;
    const double x111 = x110*x6;
    const double x112 = 0.07 + x96;
    const double x113 = 4.8*x112;
    const double x114 = -(19.0/1000.0)*x23;
    const double x115 = 0.82*(-x102 - x114);
    const double x116 = -0.34*x102 + x105*x36 + x107*x33 + x115;
    const double x117 = -x53;
    const double x118 = 0.82*(x117 + x98);
    const double x119 = -x100*x20 + x108*x19 + x118;
    const double x120 = -x116*x23 + x119*x21;
    const double x121 = x113 + x120;
    const double x122 = x110*x5 + x121*x6;
    const double x123 = x20*x67;
    const double x124 = x123*x23;
    const double x125 = ((3.0/10000.0))*x103;
    const double x126 = -x103*x72 + x21*x71;
    const double x127 = 0.032*x105 + x126;
    const double x128 = x103*x71 + x21*x72;
    const double x129 = -0.032*x107 + x128;
    const double x130 = x125 - x127*x36 + x129*x33;
    const double x131 = x130*x20;
    const double x132 = x116*x21 + x119*x23;
    const double x133 = 0.0672*x112 + 0.0203*x132 - x124 + x131;
    const double x134 = ((11.0/5000.0))*x21;
    const double x135 = x127*x33 + x129*x36;
    const double x136 = -0.019*x118 + x134 + x135;
    const double x137 = ((9.0/5000.0))*x23;
    const double x138 = 0.00034*x20*x20*x23 + x137;
    const double x139 = 0.019*x115 + x130*x19 + x138;
    const double x140 = -0.014*x94 - 0.4331*x132 - x136*x23 + x139*x21;
    const double x141 = 0.07*x113 - 0.0203*x109 + 0.4331*x120 + x136*x21 + x139*x23;
    const double x142 = -x124;
    const double x143 = ((1.0/2500.0))*x21;
    const double x144 = x23*x91;
    const double x145 = -0.0203*x19;
    const double x146 = 0.4331*x21;
    const double x147 = x145 - x146*x20;
    const double x148 = 0.43000000000000005*x147;
    const double x149 = -0.0203*x20;
    const double x150 = x146*x19;
    const double x151 = x149 + x150;
    const double x152 = 0.4331*x23;
    const double x153 = 0.09*(-x104 + x151*x33 - x152*x36);
    const double x154 = 0.09*(-x106 - x151*x36 - x152*x33);
    const double x155 = 0.34*x151 + x153*x33 - x154*x36;
    const double x156 = -0.016645999999999998 + x148*x19 + x155*x20;
    const double x158 = 0.82*(-x114 - x152);
    const double x159 = -0.34*x152 + x153*x36 + x154*x33 + x158;
    const double x160 = 0.82*(x117 + x146);
    const double x161 = -x148*x20 + x155*x19 + x160;
    const double x162 = -x159*x23 + x161*x21;
    const double x163 = 0.33599999999999997 + x162;
    const double x164 = x156*x5 + x163*x6;
    const double x165 = -x156*x6 + x163*x5;
    const double x166 = 0.032*x153 + x126;
    const double x167 = -0.032*x154 + x128;
    const double x168 = x125 - x166*x36 + x167*x33;
    const double x169 = x168*x20;
    const double x170 = x159*x21 + x161*x23;
    const double x171 = 0.004704 + 0.0203*x170 - x124 + x169;
    const double x172 = x166*x33 + x167*x36;
    const double x173 = -0.019*x160 + x134 + x172;
    const double x174 = 0.019*x158 + x138 + x168*x19;
    const double x175 = -0.4331*x170 - x173*x23 + x174*x21;
    const double x176 = 0.02352 - 0.0203*x156 + 0.4331*x162 + x173*x21 + x174*x23;
    const double x178 = 0.0028799999999999997*x36*x36;
    const double x179 = 0.0028799999999999997*x33*x33;
    const double x180 = x178*x20 + x179*x20;
    const double x181 = x180*x23;
    const double x182 = -0.0934*x181;
    const double x183 = x180*x21;
    const double x184 = ((3.0/10000.0))*x20;
    const double x186 = 9.216e-05*x36;
    const double x187 = x186*x20 + x20*x72;
    const double x188 = 9.216e-05*x33;
    const double x189 = -x188*x20 - x20*x71;
    const double x190 = -x184 - x187*x36 + x189*x33;
    const double x191 = 0.00034*x19*x19 - x190*x20;
    const double x192 = -0.0013 + 0.0203*x183 - x191;
    const double x193 = x187*x33 + x189*x36;
    const double x194 = x123 + x19*x190;
    const double x195 = -x146*x180 - x193*x23 + x194*x21;
    const double x196 = x152*x180;
    const double x197 = x178 + x179;
    const double x198 = x197*x20;
    const double x199 = x19*x197*x21*x5 - x198*x6;
    const double x200 = x19*x197*x21*x6 + x198*x5;
    const double x201 = x186 + x72;
    const double x202 = x188 + x71;
    const double x203 = x201*x33 - x202*x36;
    const double x204 = -x20*x203;
    const double x205 = -x145*x197*x23 - x204;
    const double x206 = x201*x36 + x202*x33;
    const double x207 = 0.0004 + x206;
    const double x208 = -x152*x19*x197 + x19*x203*x21 - x207*x23;
    const double x209 = x103*x203 + x149*x197 + x150*x197 + x207*x21;
    const double x210 = x21*x91;
    const double x211 = puma560_fixed_sign(dq[0]);
    const double x212 = 9.81*x7;
    const double x213 = ((2.0/125.0))*dq[0]*x7;
    const double x214 = ((3.0/500.0))*dq[1];
    const double x215 = x213 - x214;
    const double x216 = 0.068*dq[0]*x7 - dq[0]*x64;
    const double x217 = dq[0]*x0*x216 - dq[1]*x213 + dq[1]*x215 - x212;
    const double x218 = dq[0]*x51;
    const double x219 = dq[0]*x24;
    const double x220 = dq[0]*x25;
    const double x221 = x219 - x220;
    const double x222 = dq[2]*x221;
    const double x223 = dq[0]*dq[0];
    const double x224 = x0*x223;
    const double x225 = -x212 + x224*x80;
    const double x226 = x225*x5;
    const double x227 = dq[1] + dq[2];
    const double x228 = ((7.0/100.0))*dq[1];
    const double x229 = 0.07*dq[2] - dq[0]*x50 + x218 + x228;
    const double x230 = dq[0]*x10;
    const double x231 = dq[0]*x8;
    const double x232 = -x230 - x231;
    const double x233 = dq[0]*x81 + dq[0]*x82;
    const double x234 = 9.81*x0;
    const double x235 = x223*x7*x7;
    const double x236 = 0.4318*dq[1];
    const double x237 = dq[0]*x12 + x236;
    const double x238 = -0.0934*dq[0]*dq[1]*x0 - 0.4318*x235 - dq[1]*x237 - x234;
    const double x239 = x238*x6;
    const double x240 = 4.8*(0.014*dq[0]*dq[1]*x5*x7 - 0.014*x222 - dq[1]*x218 + x226 + x227*x229 - x232*x233 - x239);
    const double x241 = x21*x227;
    const double x242 = x23*x232;
    const double x243 = x241 - x242;
    const double x244 = 0.019*x23*x232 - x227*x53;
    const double x245 = x21*x232;
    const double x246 = x227*x23 + x245;
    const double x247 = x227*x56 + x232*x53;
    const double x248 = x227*x227;
    const double x249 = 0.0203*x221 - 0.4331*x232;
    const double x250 = 0.4331*x248 + x226 - x232*x249 - x239;
    const double x251 = -x250;
    const double x252 = x225*x6 + x238*x5;
    const double x253 = 0.0203*x248 + x221*x249 + x252;
    const double x254 = dq[1]*x230;
    const double x255 = dq[1]*x231;
    const double x256 = dq[2]*x232;
    const double x257 = x254 + x255 - x256;
    const double x258 = dq[1]*x219 - dq[1]*x220 + x222;
    const double x259 = 0.2435*x223;
    const double x260 = dq[0]*x0;
    const double x261 = -0.0934*x235 + x236*x260 + x237*x260 + x259;
    const double x262 = -0.0203*x227*x232 + 0.0203*x257 - 0.4331*x221*x227 - 0.4331*x258 - x261;
    const double x263 = x21*x253 + x23*x262;
    const double x264 = x19*x251 + x20*x263;
    const double x265 = dq[4] + x243;
    const double x266 = x265*x36;
    const double x267 = dq[3] - x219 + x220;
    const double x268 = x19*x246;
    const double x269 = -x20*x267 + x268;
    const double x270 = x269*x33;
    const double x271 = x266 + x270;
    const double x272 = -0.032*x266 - 0.032*x270;
    const double x273 = x269*x36;
    const double x274 = x265*x33 - x273;
    const double x275 = 0.032*x265*x33 - 0.032*x273;
    const double x276 = -0.09*(x264 + x271*x272 - x274*x275) - 0.34*x264;
    const double x277 = x19*x263 - x20*x251;
    const double x278 = dq[3]*x246;
    const double x279 = x23*x258;
    const double x280 = -x278 - x279;
    const double x281 = ((4.0/125.0))*dq[5];
    const double x282 = x19*x267;
    const double x283 = x20*x246;
    const double x284 = x282 + x283;
    const double x285 = dq[5] + x284;
    const double x286 = -x257;
    const double x287 = -x284;
    const double x288 = dq[4]*x287;
    const double x289 = dq[3]*x243;
    const double x290 = x21*x258;
    const double x291 = x289 + x290;
    const double x292 = x19*x291;
    const double x293 = -x20*x286 + x288 + x292;
    const double x294 = x23*x253;
    const double x295 = x21*x262 - x294;
    const double x296 = 0.032*x280*x33 - x271*x281 - x272*x285 + x277*x33 - x293*x45 + x295*x36;
    const double x297 = 0.09*x296;
    const double x298 = -x274*x281 + x275*x285 - x277*x36 - x280*x45 - x293*x35 + x295*x33;
    const double x299 = 0.09*x298;
    const double x300 = 0.34*x277 + x297*x33 - x299*x36;
    const double x301 = -0.82*(-x243*x244 + x246*x247 - x250) + x19*x276 + x20*x300;
    const double x302 = x240 + x301;
    const double x303 = dq[0]*x11;
    const double x304 = dq[0]*x9;
    const double x305 = x303 + x304;
    const double x306 = -0.014*x256 + dq[1]*x303 + dq[1]*x304 + x221*x233 - x227*x305 + x252;
    const double x307 = 4.8*x306;
    const double x308 = 0.82*(0.019*x289 + x21*x262 + x244*x267 + x258*x53 - x294);
    const double x309 = 0.34*x295 + x297*x36 + x299*x33 + x308;
    const double x310 = 0.82*(0.019*x278 - x247*x267 + x258*x56 + x263);
    const double x311 = x19*x300 - x20*x276 + x310;
    const double x312 = x21*x311 - x23*x309;
    const double x313 = x307 + x312;
    const double x314 = x302*x5 + x313*x6;
    const double x315 = dq[0]*x2;
    const double x316 = 0.068*dq[1] - x315;
    const double x317 = -dq[0]*x216*x7 - dq[1]*x315 - dq[1]*x316 - x234;
    const double x318 = 17.4*x317;
    const double x319 = -x302*x6 + x313*x5;
    const double x320 = dq[0]*x7;
    const double x321 = -0.068*dq[1]*x260 + dq[0]*x215*x7 - x214*x320 - x259 - x260*x316;
    const double x322 = -dq[0]*x78 - dq[0]*x79;
    const double x323 = x21*x309 + x23*x311;
    const double x324 = ((33.0/500.0))*dq[1];
    const double x325 = 0.066*dq[2] + x324;
    const double x326 = 0.0018*x245 + x137*x227;
    const double x327 = 0.0004*dq[4] - 0.0004*x242 + x143*x227;
    const double x328 = 0.0003*x268 - x184*x267;
    const double x329 = dq[4]*x269;
    const double x330 = 0.00015*x265*x33 - x269*x72;
    const double x331 = x265*x72 + x269*x71;
    const double x332 = x271*x330 - x274*x331;
    const double x333 = -0.00034*x329 + x265*x328 - x269*x327 - x286*x67 - x291*x69 - x332;
    const double x334 = -0.0003*x282 - x184*x246;
    const double x335 = ((3.0/20000.0))*dq[5];
    const double x336 = 4e-05*dq[5] + 4e-05*x283 + x267*x90;
    const double x337 = 0.0028799999999999997*x296 + 0.00015*x280*x33 - x271*x335 - x271*x336 + x285*x331 - x293*x72;
    const double x338 = -0.0028799999999999997*x298 + x274*x335 + x274*x336 + x280*x72 - x285*x330 + x293*x71;
    const double x339 = 0.0003*x288 + 0.0003*x292 - x184*x286 - x265*x334 + x287*x327 + x33*x338 - x337*x36;
    const double x340 = 0.0018*x241 - x137*x232;
    const double x341 = x19*x333 + x20*x339 + x243*x326 - x246*x340;
    const double x342 = 0.0138*x254 + 0.0138*x255 - 0.0138*x256 + 0.014*x307 + 0.0203*x323 + x227*x322 - x232*x325 + x341;
    const double x343 = 0.0125*x219 - 0.0125*x220;
    const double x344 = 0.07*dq[0]*dq[1]*x5*x7 - 0.07*x222 - x219*x228 - x221*x229 + x232*x305 - x261;
    const double x345 = 0.0013*dq[0]*x25 + 0.0013*dq[3] - dq[0]*x89;
    const double x346 = x287*x328;
    const double x347 = -0.019*x310 - 0.0022*x278 - 0.0022*x279 - x246*x345 + x267*x326 + x269*x334 + x33*x337 + x338*x36 - x346;
    const double x348 = 0.019*x308 + 0.0018*x289 + 0.0018*x290 + x19*x339 - x20*x333 + x243*x345 - x267*x340;
    const double x349 = -0.014*x240 - 0.33599999999999997*x344 + 0.066*dq[0]*dq[1]*x0*x6 + 0.066*dq[2]*x221 - 0.4331*x323 + x21*x348 - x220*x324 + x221*x325 - x227*x343 - x23*x347;
    const double x350 = puma560_fixed_sign(dq[1]);
    const double x351 = 0.33599999999999997*x306 - 0.0203*x301 + 0.4331*x312 + x21*x347 - x221*x322 + x23*x348 + x232*x343;
    const double x352 = puma560_fixed_sign(dq[2]);
    const double x353 = puma560_fixed_sign(dq[3]);
    const double x354 = puma560_fixed_sign(dq[4]);
    const double x355 = puma560_fixed_sign(dq[5]);
    out[0] = -0.2435*(-x0*(x4 + x61) + x7*(x62 + x63)) + 1.49076360437411 - x0*(0.0934*x61 - 0.13*x0 + 0.2784*x3 + 0.10439999999999999*x65 + x5*x86 - x6*x77) - x7*(-0.016*x62 - 0.0934*x63 - 0.4318*(x66 + x83) - 0.524*x7 - 1.1831999999999998*x65 + x5*x77 + x6*x86);
    out[1] = 0.068*x4 + 0.4318*x61 - 0.006*x62 + x88;
    out[2] = x88;
    out[3] = 0.0013*x5*x7 - x76 - x89;
    out[4] = -0.0004*x34 + x33*x73 + x36*x74;
    out[5] = x37*x90 + x68*x91;
    out[6] = -0.2435*(-x0*(1.1831999999999998 + x122) + x7*(-0.10439999999999999 - x111 + x121*x5)) - x0*(0.0934*x122 + 0.0189312 - x133*x6 + x140*x5) - x7*(-0.0934*(-x111 + x121*x5) - 0.4318*x132 + 0.0016703999999999998 + x133*x5 + x140*x6);
    out[7] = 0.4318*x122 + 5.440330358025 + x141;
    out[8] = 0.066 + x141;
    out[9] = -x131 - x142;
    out[10] = x135 + x143;
    out[11] = x144;
    out[12] = -0.2435*(-x0*x164 + x165*x7) - x0*(0.0934*x164 - x171*x6 + x175*x5) - x7*(-0.0934*x165 - 0.4318*x170 + x171*x5 + x175*x6);
    out[13] = 0.066 + 0.4318*x164 + x176;
    out[14] = 0.92842563124731 + x176;
    out[15] = -x142 - x169;
    out[16] = x143 + x172;
    out[17] = x144;
    out[18] = -0.2435*(x181*x24 - x181*x25) - x0*(x182*x6 - x192*x6 + x195*x5) - x7*(-0.4318*x183 - x182*x5 + x192*x5 + x195*x6);
    out[19] = -x181*x96 + x193*x21 + x194*x23 - x196;
    out[20] = x193*x21 + x194*x23 - x196;
    out[21] = 0.2036536943736 + x191;
    out[22] = x193;
    out[23] = x90;
    out[24] = -0.2435*(-x0*x200 + x199*x7) - x0*(0.0934*x200 - x205*x6 + x208*x5) - x7*(-0.0934*x199 - 0.4318*x103*x197 + x205*x5 + x208*x6);
    out[25] = 0.4318*x200 + x209;
    out[26] = x209;
    out[27] = x204;
    out[28] = 0.181452127515 + x206;
    out[29] = 0.0;
    out[30] = -x0*(x210*x5 + x6*x90) - x7*(x210*x6 - x5*x90);
    out[31] = x144;
    out[32] = x144;
    out[33] = x90;
    out[34] = 0.0;
    out[35] = (10293299543.0/50000000000.0);
    out[36] = -0.2435*(-x0*(17.4*x217 + x314) + x7*(x318 + x319)) - 1.252222*x211*x211 + 25.9836065*x211 + 5.8018217679508*dq[0] - x0*(0.0934*x314 + 0.2784*x217 + 0.10439999999999999*x321 - 0.145*dq[1]*x320 - x342*x6 + x349*x5) - x7*(-0.016*x318 - 0.0934*x319 - 0.4318*(4.8*x344 + x323) - 1.1831999999999998*x321 + 0.933*dq[1]*x260 + x342*x5 + x349*x6);
    out[37] = -0.10439999999999999*x317 + 0.4318*x314 + 1.1831999999999998*x217 + 2.9649125*x350*x350 + 10.6197775*x350 + 9.496868641825*dq[1] + 0.394*x224*x7 + x351;
    out[38] = 0.72503505*x352*x352 + 6.36419655*x352 + 3.9804259903722*dq[2] + x351;
    out[39] = 0.0013*dq[2]*x232 - 0.0013*x254 - 0.0013*x255 - 0.21670374*x353*x353 + 1.06831142*x353 + 0.411645229697152*dq[3] - x341;
    out[40] = -0.0004*x278 - 0.0004*x279 - 0.18843826*x354*x354 + 0.85444524*x354 + 0.4272830209354*dq[4] + x269*x334 + x33*x337 + x338*x36 - x346;
    out[41] = 4e-05*x329 - 0.25076322*x355*x355 + 0.55443978*x355 + 0.2158232532732*dq[5] + x286*x90 + x291*x91 + x332;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 687 (add 282, mul 389, div 0, calls 16)
 */
void puma560_fixed_inverse_dynamics(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double ddq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
    const double x0 = puma560_fixed_sign(dq[0]);
    const double x1 = sin(q[1]);
    const double x2 = ((3.0/500.0))*dq[1];
    const double x3 = cos(q[1]);
    const double x4 = dq[0]*x3;
    const double x5 = 0.016*x4 - x2;
    const double x6 = ddq[0]*x1;
    const double x7 = dq[0]*x1;
    const double x8 = -0.006*x7 + 0.068*dq[0]*x3;
    const double x9 = dq[1]*x4;
    const double x10 = 0.2435*x6 - 9.81*x3;
    const double x11 = -0.016*x6 - 0.016*x9 + 0.068*ddq[1] + dq[1]*x5 + x10 + x7*x8;
    const double x12 = 17.4*x11;
    const double x13 = cos(q[2]);
    const double x14 = sin(q[2]);
    const double x15 = ddq[0]*x3;
    const double x16 = dq[0]*dq[1]*x1 - x15;
    const double x17 = x14*x16;
    const double x18 = -x6 - x9;
    const double x19 = x13*x18;
    const double x20 = x14*x7;
    const double x21 = x13*x4;
    const double x22 = x20 - x21;
    const double x23 = dq[2]*x22;
    const double x24 = dq[1] + dq[2];
    const double x25 = 0.014*x20 - 0.014*x21 + 0.07*dq[1] + 0.07*dq[2];
    const double x26 = x13*x7;
    const double x27 = x14*x4;
    const double x28 = -x26 - x27;
    const double x29 = 0.07*x26 + 0.07*x27;
    const double x30 = dq[0]*dq[0];
    const double x31 = x1*x3*x30;
    const double x32 = 0.4318*ddq[1] + 0.4318*x31 + 0.0934*x18 + 0.0934*x9 + x10;
    const double x33 = x13*x32;
    const double x34 = 0.4318*dq[1] - 0.0934*x7;
    const double x35 = x3*x3*x30;
    const double x36 = 0.2435*x15 + 9.81*x1;
    const double x37 = -0.4318*x35 - 0.0934*x16 - dq[1]*x34 - x36;
    const double x38 = x14*x37;
    const double x39 = 4.8*(-0.014*x17 - 0.014*x19 - 0.014*x23 + x24*x25 - x28*x29 + x33 - x38);
    const double x40 = cos(q[3]);
    const double x41 = x24*x40;
    const double x42 = sin(q[3]);
    const double x43 = x28*x42;
    const double x44 = x41 - x43;
    const double x45 = 0.019*x28*x42 - 0.019*x41;
    const double x46 = x24*x42;
    const double x47 = x28*x40;
    const double x48 = x46 + x47;
    const double x49 = 0.019*x46 + 0.019*x47;
    const double x50 = ddq[1] + ddq[2];
    const double x51 = x24*x24;
    const double x52 = 0.0203*x22 - 0.4331*x28;
    const double x53 = -0.0203*x50 + 0.4331*x51 - x28*x52 + x33 - x38;
    const double x54 = cos(q[4]);
    const double x55 = -x53;
    const double x56 = sin(q[4]);
    const double x57 = x13*x37 + x14*x32;
    const double x58 = 0.0203*x51 + 0.4331*x50 + x22*x52 + x57;
    const double x59 = x14*x18;
    const double x60 = x13*x16;
    const double x61 = dq[2]*x28;
    const double x62 = x59 - x60 + x61;
    const double x63 = x17 + x19 + x23;
    const double x64 = 0.2435*x30;
    const double x65 = 0.4318*x16 - 0.0934*x35 + x34*x7 + x64;
    const double x66 = -0.0203*x24*x28 - 0.0203*x62 - 0.4331*x22*x24 - 0.4331*x63 - x65;
    const double x67 = x40*x58 + x42*x66;
    const double x68 = x54*x55 + x56*x67;
    const double x69 = sin(q[5]);
    const double x70 = dq[4] + x44;
    const double x71 = x69*x70;
    const double x72 = cos(q[5]);
    const double x73 = dq[3] - x20 + x21;
    const double x74 = x56*x73;
    const double x75 = x48*x54;
    const double x76 = -x74 + x75;
    const double x77 = x72*x76;
    const double x78 = x71 + x77;
    const double x79 = -0.032*x71 - 0.032*x77;
    const double x80 = x69*x76;
    const double x81 = x70*x72 - x80;
    const double x82 = 0.032*x70*x72 - 0.032*x80;
    const double x83 = -0.34*x68 - 0.09*(x68 + x78*x79 - x81*x82);
    const double x84 = x54*x67 - x55*x56;
    const double x85 = ((4.0/125.0))*dq[5];
    const double x86 = x40*x50;
    const double x87 = dq[3]*x48;
    const double x88 = x42*x63;
    const double x89 = ddq[4] + x86 - x87 - x88;
    const double x90 = x54*x73;
    const double x91 = x48*x56;
    const double x92 = x90 + x91;
    const double x93 = dq[5] + x92;
    const double x94 = -x92;
    const double x95 = dq[4]*x94;
    const double x96 = ddq[3] + x62;
    const double x97 = x56*x96;
    const double x98 = x42*x50;
    const double x99 = dq[3]*x44;
    const double x100 = x40*x63;
    const double x101 = x100 + x98 + x99;
    const double x102 = x101*x54;
    const double x103 = x102 + x95 - x97;
    const double x104 = ((4.0/125.0))*x103;
    const double x105 = x42*x58;
    const double x106 = -x105 + x40*x66;
    const double x107 = 0.032*x72*x89 - x104*x69 + x106*x69 + x72*x84 - x78*x85 - x79*x93;
    const double x108 = 0.09*x107;
    const double x109 = 0.09*(-0.032*x69*x89 - x104*x72 + x106*x72 - x69*x84 - x81*x85 + x82*x93);
    const double x110 = 0.34*x84 + x108*x72 - x109*x69;
    const double x111 = -0.82*(-x44*x45 + x48*x49 - x53) + x110*x56 + x54*x83;
    const double x112 = x111 + x39;
    const double x113 = 0.014*x26 + 0.014*x27;
    const double x114 = -0.014*x59 + 0.014*x60 - 0.014*x61 + 0.07*ddq[1] + 0.07*ddq[2] - x113*x24 + x22*x29 + x57;
    const double x115 = 4.8*x114;
    const double x116 = 0.82*(0.019*x100 + 0.019*x98 + 0.019*x99 - x105 + x40*x66 + x45*x73);
    const double x117 = 0.34*x106 + x108*x69 + x109*x72 + x116;
    const double x118 = 0.82*(-0.019*x86 + 0.019*x87 + 0.019*x88 - x49*x73 + x67);
    const double x119 = x110*x54 + x118 - x56*x83;
    const double x120 = -x117*x42 + x119*x40;
    const double x121 = x115 + x120;
    const double x122 = x112*x13 + x121*x14;
    const double x123 = ((2.0/125.0))*x7;
    const double x124 = 0.068*dq[1] - x123;
    const double x125 = 17.4*(0.016*ddq[0]*x3 - 0.006*ddq[1] - dq[1]*x123 - dq[1]*x124 - x36 - x4*x8);
    const double x126 = -x112*x14 + x121*x13;
    const double x127 = -0.006*x6 + 0.068*ddq[0]*x3 - 0.068*dq[1]*x7 + dq[0]*x3*x5 - x124*x7 - x2*x4 - x64;
    const double x128 = x117*x40 + x119*x42;
    const double x129 = 0.066*dq[1] + 0.066*dq[2];
    const double x130 = -0.066*x26 - 0.066*x27;
    const double x131 = 0.0018*x41 - 0.0018*x43;
    const double x132 = 0.0018*x46 + 0.0018*x47;
    const double x133 = -0.0003*x90 - 0.0003*x91;
    const double x134 = 0.0004*dq[4] + 0.0004*x41 - 0.0004*x43;
    const double x135 = ((3.0/20000.0))*dq[5];
    const double x136 = 0.00015*x71 + 0.00015*x77;
    const double x137 = 4e-05*dq[5] + 4e-05*x90 + 4e-05*x91;
    const double x138 = ((3.0/20000.0))*x103;
    const double x139 = 0.00015*x72*x89 + 0.0028799999999999997*x107 - x135*x78 + x136*x93 - x137*x78 - x138*x69;
    const double x140 = 0.00015*x70*x72 - 0.00015*x80;
    const double x141 = -0.032*x109 + 0.00015*x69*x89 + x135*x81 + x137*x81 + x138*x72 - x140*x93;
    const double x142 = 0.0003*x102 + 0.0003*x95 - 0.0003*x97 - x133*x70 + x134*x94 - x139*x69 + x141*x72;
    const double x143 = -0.0003*x74 + 0.0003*x75;
    const double x144 = dq[4]*x76;
    const double x145 = x101*x56;
    const double x146 = x54*x96;
    const double x147 = -x136*x81 + x140*x78;
    const double x148 = -4e-05*ddq[5] - 0.00034*x144 - 0.00034*x145 - 0.00034*x146 - x134*x76 + x143*x70 - x147;
    const double x149 = x131*x48 - x132*x44 - x142*x56 - x148*x54;
    const double x150 = 0.0203*x128 + 0.0138*x13*x16 - 0.0138*x59 - 0.0138*x61 - 0.0013*ddq[3] + 0.0672*x114 - x129*x28 + x130*x24 - x149;
    const double x151 = 0.0125*x20 - 0.0125*x21;
    const double x152 = 4.8*(-0.07*x17 - 0.07*x19 - 0.07*x23 + x113*x28 - x22*x25 - x65);
    const double x153 = 0.0013*dq[3] - 0.0013*x20 + 0.0013*x21;
    const double x154 = x133*x76 + x139*x72 + x141*x69 - x143*x94;
    const double x155 = -0.019*x118 + 0.0004*ddq[4] + 0.0022*x86 - 0.0022*x87 - 0.0022*x88 + x132*x73 - x153*x48 + x154;
    const double x156 = 0.019*x116 + 0.0018*x100 + 0.0018*x98 + 0.0018*x99 - x131*x73 + x142*x54 - x148*x56 + x153*x44;
    const double x157 = -0.4331*x128 + 0.066*dq[2]*x22 + 0.066*x13*x18 + 0.066*x14*x16 - 0.014*x39 - 0.07*x152 + x129*x22 - x151*x24 - x155*x42 + x156*x40;
    const double x158 = puma560_fixed_sign(dq[1]);
    const double x159 = -0.0203*x111 + 0.4331*x120 + 0.07*x115 - x130*x22 + x151*x28 + x155*x40 + x156*x42;
    const double x160 = puma560_fixed_sign(dq[2]);
    const double x161 = puma560_fixed_sign(dq[3]);
    const double x162 = puma560_fixed_sign(dq[4]);
    const double x163 = puma560_fixed_sign(dq[5]);
    out[0] = -0.2435*(-x1*(x12 + x122) + x3*(x125 + x126)) - 1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0] + 1.49076360437411*ddq[0] - x1*(-0.145*x9 - 0.13*x6 + 0.2784*x11 + 0.10439999999999999*x127 + 0.0934*x122 + x13*x157 - x14*x150) - x3*(-0.016*x125 - 0.524*x15 - 1.1831999999999998*x127 + 0.933*dq[0]*dq[1]*x1 - 0.4318*(x128 + x152) - 0.0934*x126 + x13*x150 + x14*x157);
    out[1] = -0.006*x125 + 0.066*ddq[2] + 0.068*x12 + 0.394*x31 + 2.9649125*x158*x158 + 10.6197775*x158 + 5.359246358025*ddq[1] + 9.496868641825*dq[1] + 0.4318*x122 + x159;
    out[2] = 0.066*ddq[1] + 0.72503505*x160*x160 + 6.36419655*x160 + 3.9804259903722*dq[2] + 0.92842563124731*ddq[2] + x159;
    out[3] = 0.0013*x59 - 0.0013*x60 + 0.0013*x61 - 0.21670374*x161*x161 + 1.06831142*x161 + 0.2036536943736*ddq[3] + 0.411645229697152*dq[3] + x149;
    out[4] = 0.0004*x86 - 0.0004*x87 - 0.0004*x88 - 0.18843826*x162*x162 + 0.85444524*x162 + 0.181452127515*ddq[4] + 0.4272830209354*dq[4] + x154;
    out[5] = 4e-05*x144 + 4e-05*x145 + 4e-05*x146 - 0.25076322*x163*x163 + 0.55443978*x163 + 0.20586599086*ddq[5] + 0.2158232532732*dq[5] + x147;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 271 (add 99, mul 162, div 0, calls 10)
 */
void puma560_fixed_kinetic_energy(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1])
{
    (void)p;
    const double x0 = dq[0]*dq[0];
    const double x1 = sin(q[1]);
    const double x2 = cos(q[1]);
    const double x3 = dq[1] + dq[2];
    const double x4 = sin(q[2]);
    const double x5 = dq[0]*x1;
    const double x6 = x4*x5;
    const double x7 = cos(q[2]);
    const double x8 = dq[0]*x2;
    const double x9 = x7*x8;
    const double x10 = x6 - x9;
    const double x11 = x5*x7;
    const double x12 = x4*x8;
    const double x13 = -x11 - x12;
    const double x14 = dq[3] - x6 + x9;
    const double x15 = 0.2435*x5;
    const double x16 = 0.2435*x8;
    const double x17 = sin(q[3]);
    const double x18 = x17*x3;
    const double x19 = cos(q[3]);
    const double x20 = x13*x19;
    const double x21 = x18 + x20;
    const double x22 = x19*x3;
    const double x23 = x13*x17;
    const double x24 = x22 - x23;
    const double x25 = dq[4] + x24;
    const double x26 = sin(q[4]);
    const double x27 = x14*x26;
    const double x28 = cos(q[4]);
    const double x29 = x21*x28;
    const double x30 = -x27 + x29;
    const double x31 = x14*x28;
    const double x32 = x21*x26;
    const double x33 = x31 + x32;
    const double x34 = -0.0934*x5 + 0.4318*dq[1] + x15;
    const double x35 = 0.0934*x8 - x16;
    const double x36 = x34*x7 - x35*x4;
    const double x37 = x34*x4 + x35*x7;
    const double x38 = sin(q[5]);
    const double x39 = x25*x38;
    const double x40 = cos(q[5]);
    const double x41 = x30*x40;
    const double x42 = x30*x38;
    const double x43 = 0.0203*x3 - x36;
    const double x44 = 0.4331*x3 + x37;
    const double x45 = 0.4318*dq[0]*x2 + 0.0203*x10 - 0.4331*x13;
    const double x46 = x17*x45 + x19*x44;
    const double x47 = x17*x44;
    const double x48 = x19*x45 - x47;
    const double x49 = -x26*x43 + x28*x46;
    const double x50 = x26*x46 + x28*x43;
    out[0] = 0.745381802187055*x0 + 0.5*x10*(0.0125*x6 - 0.0125*x9) + 0.5*x13*(-0.066*x11 - 0.066*x12) + 0.5*x14*(0.0013*dq[3] - 0.0013*x6 + 0.0013*x9) + 0.5*x21*(0.0018*x18 + 0.0018*x20) + 0.5*x24*(0.0018*x22 - 0.0018*x23) + 0.5*x25*(0.0004*dq[4] + 0.0004*x22 - 0.0004*x23) + 0.5*x3*(0.066*dq[1] + 0.066*dq[2]) + 0.5*x30*(-0.0003*x27 + 0.0003*x29) - 0.5*x33*(-0.0003*x31 - 0.0003*x32) + 0.5*(dq[5] + x33)*(4e-05*dq[5] + 4e-05*x31 + 4e-05*x32) + 0.5*(x39 + x41)*(0.00015*x39 + 0.00015*x41) + 0.5*(x25*x40 - x42)*(0.00015*x25*x40 - 0.00015*x42) + 8.7*((-0.006*x5 + 0.068*dq[0]*x2)*(-0.006*x5 + 0.068*dq[0]*x2) + (-0.006*dq[1] + 0.016*dq[0]*x2 - x16)*(-0.006*dq[1] + 0.016*dq[0]*x2 - x16) + (0.068*dq[1] - 0.016*x5 + x15)*(0.068*dq[1] - 0.016*x5 + x15)) + 2.4*((0.4318*x8 + 0.07*x11 + 0.07*x12)*(0.4318*x8 + 0.07*x11 + 0.07*x12) + (0.014*x11 + 0.014*x12 + x36)*(0.014*x11 + 0.014*x12 + x36) + (0.014*x6 - 0.014*x9 + 0.07*dq[1] + 0.07*dq[2] + x37)*(0.014*x6 - 0.014*x9 + 0.07*dq[1] + 0.07*dq[2] + x37)) + 0.41*(x43*x43 + (-0.019*x22 + 0.019*x23 + x46)*(-0.019*x22 + 0.019*x23 + x46) + (0.019*x18 + 0.019*x20 + x19*x45 - x47)*(0.019*x18 + 0.019*x20 + x19*x45 - x47)) + 0.17*(x48*x48 + x49*x49 + x50*x50) + 0.045*(x50*x50 + (-0.032*x39 - 0.032*x41 - x38*x49 + x40*x48)*(-0.032*x39 - 0.032*x41 - x38*x49 + x40*x48) + (0.032*x25*x40 - 0.032*x42 + x38*x48 + x40*x49)*(0.032*x25*x40 - 0.032*x42 + x38*x48 + x40*x49)) + 0.065*x0*x1*x1 + 0.262*x0*x2*x2 + 0.10291299543*dq[5]*dq[5] + 0.0905260637575*dq[4]*dq[4] + 2.6466231790125*dq[1]*dq[1] + 0.1011768471868*dq[3]*dq[3] + 0.431212815623655*dq[2]*dq[2];
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 42 (add 13, mul 22, div 0, calls 7)
 */
void puma560_fixed_potential_energy(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1])
{
    (void)p;
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = 0.4318*x0;
    const double x3 = sin(q[2]);
    const double x4 = cos(q[2]);
    const double x5 = x0*x3 - x1*x4;
    const double x6 = -x0*x4 - x1*x3;
    const double x7 = -0.0203*x6 - 0.4331*x5 - x2;
    const double x8 = -x5;
    const double x9 = 9.81*x7;
    out[0] = -0.82*(0.18639*x8 - x9) - 0.09*(-0.31392000000000003*(x6*sin(q[4])*cos(q[3]) + x8*cos(q[4])) - x9) + 3.3354000000000004*x7 - 17.4*(0.05886*x1 + 0.66708*x0) - 4.8*(9.81*x2 + 0.6867000000000001*x5);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1, N m/A, V s/rad, ohm, H, A]
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void puma560_fixed_drive_constants(const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ*6])
{
    (void)p;
    out[0] = (626111.0/10000.0);
    out[1] = (21563.0/200.0);
    out[2] = (537063.0/10000.0);
    out[3] = (190091.0/2500.0);
    out[4] = (71923.0/1000.0);
    out[5] = (38343.0/500.0);
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
    out[24] = 0.0;
    out[25] = 0.0;
    out[26] = 0.0;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = 0.0;
    out[34] = 0.0;
    out[35] = 0.0;
}

void puma560_fixed_jacobian_det(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1])
{
    static const int rows[PUMA560_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_FIXED_NQ];
    double a[PUMA560_FIXED_NTASK * PUMA560_FIXED_NTASK];
    double det = 1.0;
    int i, j, k;
    puma560_fixed_jacobian(q, p, jac);
    for (j = 0; j < PUMA560_FIXED_NTASK; ++j) {
        for (i = 0; i < PUMA560_FIXED_NTASK; ++i) {
            a[i + PUMA560_FIXED_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    for (k = 0; k < PUMA560_FIXED_NTASK; ++k) {
        int pivot = k;
        double best = fabs(a[k + PUMA560_FIXED_NTASK * k]);
        for (i = k + 1; i < PUMA560_FIXED_NTASK; ++i) {
            if (fabs(a[i + PUMA560_FIXED_NTASK * k]) > best) {
                best = fabs(a[i + PUMA560_FIXED_NTASK * k]);
                pivot = i;
            }
        }
        if (best == 0.0) {
            out[0] = 0.0;
            return;
        }
        if (pivot != k) {
            for (j = 0; j < PUMA560_FIXED_NTASK; ++j) {
                double t = a[k + PUMA560_FIXED_NTASK * j];
                a[k + PUMA560_FIXED_NTASK * j] = a[pivot + PUMA560_FIXED_NTASK * j];
                a[pivot + PUMA560_FIXED_NTASK * j] = t;
            }
            det = -det;
        }
        det *= a[k + PUMA560_FIXED_NTASK * k];
        for (i = k + 1; i < PUMA560_FIXED_NTASK; ++i) {
            double f = a[i + PUMA560_FIXED_NTASK * k] / a[k + PUMA560_FIXED_NTASK * k];
            for (j = k + 1; j < PUMA560_FIXED_NTASK; ++j) {
                a[i + PUMA560_FIXED_NTASK * j] -= f * a[k + PUMA560_FIXED_NTASK * j];
            }
        }
    }
    out[0] = det;
}

void puma560_fixed_manipulability(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1])
{
    static const int rows[PUMA560_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_FIXED_NQ];
    double gram[PUMA560_FIXED_NTASK * PUMA560_FIXED_NTASK];
    double w = 1.0;
    int i, j, k;
    puma560_fixed_jacobian(q, p, jac);
    for (i = 0; i < PUMA560_FIXED_NTASK; ++i) {
        for (j = 0; j < PUMA560_FIXED_NTASK; ++j) {
            double s = 0.0;
            for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
                s += jac[rows[i] + 6 * k] * jac[rows[j] + 6 * k];
            }
            gram[i + PUMA560_FIXED_NTASK * j] = s;
        }
    }
    if (puma560_fixed_cholesky(PUMA560_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < PUMA560_FIXED_NTASK; ++i) {
        w *= gram[i + PUMA560_FIXED_NTASK * i];
    }
    out[0] = w;
}

int puma560_fixed_forward_dynamics(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double tau[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    double mass_bias[PUMA560_FIXED_NQ * (PUMA560_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + PUMA560_FIXED_NQ * PUMA560_FIXED_NQ;
    int i;
    if (!puma560_fixed_all_finite(PUMA560_FIXED_NQ, q) || !puma560_fixed_all_finite(PUMA560_FIXED_NQ, dq) || !puma560_fixed_all_finite(PUMA560_FIXED_NQ, tau)) {
        for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
        return PUMA560_FIXED_BAD_INPUT;
    }
    puma560_fixed_mass_matrix_bias(q, dq, p, mass_bias);
    if (puma560_fixed_cholesky(PUMA560_FIXED_NQ, mass) != 0) {
        for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
        return PUMA560_FIXED_NOT_POSITIVE;
    }
    for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
        out[i] = tau[i] - bias[i];
    }
    puma560_fixed_cholesky_solve(PUMA560_FIXED_NQ, mass, out);
    return PUMA560_FIXED_OK;
}

static double puma560_fixed_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static double puma560_fixed_position_error(const double target[3], const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double e[3])
{
    double r[3];
    puma560_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

int puma560_fixed_ik_numeric(const double target[3], const double q0[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], int max_iterations, double tolerance, double q[PUMA560_FIXED_NQ], double *residual)
{
    double e[3], e_new[3], y[3], a[9], cand[PUMA560_FIXED_NQ];
    double jac[6 * PUMA560_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!puma560_fixed_all_finite(3, target) || !puma560_fixed_all_finite(PUMA560_FIXED_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return PUMA560_FIXED_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
        q[i] = puma560_fixed_clamp(q0[i], puma560_fixed_q_lower[i], puma560_fixed_q_upper[i]);
    }
    norm = puma560_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        puma560_fixed_jacobian(q, p, jac);
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < 3; ++j) {
                double s = (i == j) ? lambda * lambda : 0.0;
                for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
                    s += jac[i + 6 * k] * jac[j + 6 * k];
                }
                a[i + 3 * j] = s;
            }
            y[i] = e[i];
        }
        if (puma560_fixed_cholesky(3, a) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        puma560_fixed_cholesky_solve(3, a, y);
        for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = puma560_fixed_clamp(q[k] + step, puma560_fixed_q_lower[k], puma560_fixed_q_upper[k]);
        }
        norm_new = puma560_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
                q[k] = cand[k];
            }
            e[0] = e_new[0];
            e[1] = e_new[1];
            e[2] = e_new[2];
            norm = norm_new;
            lambda = lambda * 0.3 > 1e-9 ? lambda * 0.3 : 1e-9;
        } else {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 : 1e3;
        }
    }
    *residual = norm;
    return norm <= tolerance ? PUMA560_FIXED_OK : PUMA560_FIXED_NOT_CONVERGED;
}
