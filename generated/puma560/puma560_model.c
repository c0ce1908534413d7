/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "puma560_model.h"

const double puma560_default_params[PUMA560_NP] = {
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

const char *const puma560_param_names[PUMA560_NP] = {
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

const double puma560_q_lower[PUMA560_NQ] = { -2.7925, -3.927, -0.7854, -1.9199, -1.7453, -4.6426 };
const double puma560_q_upper[PUMA560_NQ] = { 2.7925, 0.7854, 3.927, 2.9671, 1.7453, 4.6426 };

static double puma560_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/* In-place Cholesky factorisation of the symmetric n x n column-major
 * matrix a (lower triangle used and overwritten by L). Returns 0, or -1
 * if a is not positive definite. */
static int puma560_cholesky(int n, double *a)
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

/* Solve L L^T x = b in place (b becomes x), L from puma560_cholesky. */
static void puma560_cholesky_solve(int n, const double *l, double *b)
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

static int puma560_all_finite(int n, const double *v)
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
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 108 (add 32, mul 64, div 0, calls 12)
 */
void puma560_tool_pose(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[4*4])
{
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
    out[12] = p[2]*x4*x8 + p[3]*x10 - p[0]*x1 - p[1]*x1 + p[4]*x16;
    out[13] = p[2]*x1*x8 + p[3]*x20 + p[0]*x4 + p[1]*x4 + p[4]*x22;
    out[14] = -p[2]*x5 + p[3]*x25 - p[4]*x27;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 51 (add 16, mul 29, div 0, calls 6)
 */
void puma560_position(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[3])
{
    const double x0 = sin(q[0]);
    const double x1 = cos(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = sin(q[1]);
    const double x4 = sin(q[2]);
    const double x5 = x3*x4;
    const double x6 = cos(q[2]);
    const double x7 = x3*x6;
    const double x8 = x2*x4;
    out[0] = p[2]*x1*x2 + p[3]*(x1*x2*x6 - x1*x5) - p[0]*x0 - p[1]*x0 - p[4]*(-x1*x7 - x1*x8);
    out[1] = p[2]*x0*x2 + p[3]*(x0*x2*x6 - x0*x5) + p[0]*x1 + p[1]*x1 - p[4]*(-x0*x7 - x0*x8);
    out[2] = -p[2]*x3 + p[3]*(-x7 - x8) - p[4]*(-x2*x6 + x5);
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 95 (add 29, mul 56, div 0, calls 10)
 */
void puma560_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[6*PUMA560_NQ])
{
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = p[2]*x2;
    const double x4 = sin(q[1]);
    const double x5 = sin(q[2]);
    const double x6 = x4*x5;
    const double x7 = cos(q[2]);
    const double x8 = x1*x2*x7 - x1*x6;
    const double x9 = x4*x7;
    const double x10 = x2*x5;
    const double x11 = x1*x10 + x1*x9;
    const double x12 = p[3]*x8 + p[4]*x11;
    const double x13 = p[1]*x0 + x1*x3 + x12;
    const double x14 = p[1]*x1;
    const double x15 = x0*x2*x7 - x0*x6;
    const double x16 = x0*x10 + x0*x9;
    const double x17 = -p[4]*x16;
    const double x18 = -x2*x7 + x6;
    const double x19 = p[4]*x18;
    const double x20 = -x10 - x9;
    const double x21 = -p[2]*x4 + p[3]*x20 - x19;
    const double x22 = p[3]*x15 - x17;
    const double x23 = -x1;
    const double x24 = p[3]*x20 - x19;
    const double x25 = -x18;
    const double x26 = cos(q[3]);
    const double x27 = sin(q[3]);
    const double x28 = cos(q[4]);
    const double x29 = sin(q[4]);
    out[0] = -p[0]*x0 - x13;
    out[1] = p[2]*x0*x2 + p[3]*x15 - p[0]*x1 - x14 - x17;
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
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 66 (add 23, mul 37, div 0, calls 6)
 */
void puma560_analytic_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[3*PUMA560_NQ])
{
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = cos(q[1]);
    const double x3 = p[2]*x2;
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
    const double x15 = p[2]*x4;
    const double x16 = p[4]*x13;
    const double x17 = p[4]*x12;
    const double x18 = -x9;
    const double x19 = p[4]*(x6 + x8);
    const double x20 = x10 - x11;
    out[0] = p[3]*x12 - p[0]*x0 - p[1]*x0 - p[4]*x9 - x1*x3;
    out[1] = p[2]*x0*x2 - p[3]*x13 - p[0]*x1 - p[1]*x1 - p[4]*x14;
    out[2] = 0.0;
    out[3] = p[3]*x14 - x0*x15 - x16;
    out[4] = p[3]*x18 - x1*x15 - x17;
    out[5] = p[3]*x20 - x19 - x3;
    out[6] = p[3]*x14 - x16;
    out[7] = p[3]*x18 - x17;
    out[8] = p[3]*x20 - x19;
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
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 257 (add 96, mul 151, div 0, calls 10)
 */
void puma560_jacobian_dot_dq(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[6])
{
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
    const double x10 = p[4]*x9;
    const double x11 = p[3]*x6 - x10;
    const double x12 = cos(q[0]);
    const double x13 = dq[1]*x12;
    const double x14 = dq[2]*x12;
    const double x15 = x11*x14;
    const double x16 = sin(q[0]);
    const double x17 = x16*x7 + x16*x8;
    const double x18 = -x17;
    const double x19 = p[3]*x18;
    const double x20 = x16*x2 - x16*x5;
    const double x21 = p[4]*x20;
    const double x22 = x19 - x21;
    const double x23 = p[2]*x3;
    const double x24 = p[3]*x6 - x10 - x23;
    const double x25 = p[2]*x0;
    const double x26 = x16*x25 - x19 + x21;
    const double x27 = -x9;
    const double x28 = p[4]*x6;
    const double x29 = p[3]*x27 - x28;
    const double x30 = dq[2]*x16;
    const double x31 = p[3]*x27 - x25 - x28;
    const double x32 = dq[1]*x16;
    const double x33 = x12*x2 - x12*x3*x4;
    const double x34 = -x33;
    const double x35 = x12*x7 + x12*x8;
    const double x36 = -x35;
    const double x37 = x11*x30;
    const double x38 = p[4]*x33;
    const double x39 = p[3]*x36 - x38;
    const double x40 = p[3]*x36 - x12*x25 - x38;
    const double x41 = p[4]*x17;
    const double x42 = p[1]*x12 + x16*x23;
    const double x43 = -p[3]*x20 + x41 + x42;
    const double x44 = -x12*x39 - x16*x22;
    const double x45 = dq[2]*x44;
    const double x46 = -x20;
    const double x47 = p[3]*x46 - p[4]*x18;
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
    out[0] = dq[0]*(dq[0]*(-p[3]*x34 + p[0]*x16 + p[1]*x16 + p[4]*x36 - x12*x23) - x29*x30 - x31*x32) + dq[1]*(dq[0]*x26 + x13*x24 + x15) + dq[2]*(-dq[0]*x22 + x11*x13 + x15);
    out[1] = dq[0]*(dq[0]*(-p[0]*x12 - x43) + x13*x31 + x14*x29) + dq[1]*(dq[0]*x40 + x24*x32 + x37) + dq[2]*(dq[0]*x39 + x11*x32 + x37);
    out[2] = dq[0]*(dq[1]*(x12*x43 - x12*(x42 + x47)) + dq[2]*(-x12*x47 - x12*(p[3]*x20 - x41))) + dq[1]*(dq[1]*(-x12*x40 + x16*x26) + x45) + dq[2]*(dq[1]*x44 + x45);
    out[3] = dq[0]*(dq[3]*x18 + dq[4]*(-x20*x50 - x59) + dq[5]*(x18*x49 + x48*(x20*x51 - x60)) - x13 - x14) + dq[1]*x58 + dq[2]*x58 + dq[3]*(-dq[4]*x52 + x54*x55) + x53*(-x35*x48 + x49*x52);
    out[4] = dq[0]*(dq[3]*x35 + dq[4]*x54 + dq[5]*(x35*x49 + x48*x52) - x30 - x32) + dq[1]*x62 + dq[2]*x62 + dq[3]*(-dq[4]*x61 + x55*(-x46*x50 + x59)) + x53*(-x17*x48 + x49*x61);
    out[5] = dq[1]*x63 + dq[2]*x63 + dq[3]*(-dq[4]*x27*x51 - x27*x50*x55) + x53*(x27*x49*x51 + x48*x6);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 718 (add 279, mul 429, div 0, calls 10)
 */
void puma560_mass_matrix(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = p[0]*x0;
    const double x2 = -(2.0/125.0)*x0 + x1;
    const double x3 = p[5]*x2;
    const double x4 = cos(q[2]);
    const double x5 = sin(q[2]);
    const double x6 = cos(q[1]);
    const double x7 = x5*x6;
    const double x8 = x0*x4;
    const double x9 = p[1]*x0 + x1;
    const double x10 = p[0]*x6;
    const double x11 = -p[1]*x6 - x10;
    const double x12 = -x11*x5 + x4*x9;
    const double x13 = p[6]*(x12 + ((7.0/500.0))*x7 + ((7.0/500.0))*x8);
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
    const double x24 = p[2]*x6 - p[3]*x22 - p[4]*x23;
    const double x25 = x17*x18 + x19*x24;
    const double x26 = x14*x15 + x16*x25;
    const double x27 = -p[8]*x26 - p[9]*x26;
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
    const double x40 = p[9]*x39;
    const double x41 = p[9]*(-x28*x32 - x29*x36 + x29*x38 + x31*x32);
    const double x42 = p[8]*x28 + x29*x40 - x32*x41;
    const double x43 = -p[7]*x14 + x15*x27 + x16*x42;
    const double x44 = x13 + x43;
    const double x45 = p[6]*(x18 + ((7.0/500.0))*x20 - (7.0/500.0)*x21);
    const double x46 = ((19.0/1000.0))*x17;
    const double x47 = p[7]*(x17*x24 + x23*x46 - x37);
    const double x48 = p[8]*x38 + x29*x41 + x32*x40 + x47;
    const double x49 = p[7]*(((19.0/1000.0))*x19*x23 + x25);
    const double x50 = x15*x42 - x16*x27 + x49;
    const double x51 = x17*x50 - x19*x48;
    const double x52 = x45 + x51;
    const double x53 = x4*x44 + x5*x52;
    const double x54 = p[5]*(-x10 + ((2.0/125.0))*x6);
    const double x55 = x4*x52 - x44*x5;
    const double x56 = -(3.0/500.0)*x0 + ((17.0/250.0))*x6;
    const double x57 = x17*x48 + x19*x50;
    const double x58 = ((17.0/50000.0))*x15;
    const double x59 = x17*x23;
    const double x60 = -(17.0/50000.0)*x16*x59 - x33*x58;
    const double x61 = ((3.0/20000.0))*x29;
    const double x62 = ((3.0/20000.0))*x32;
    const double x63 = ((4.0/125.0))*p[9]*x39 - x30*x61 - x35*x62;
    const double x64 = ((3.0/20000.0))*x29*x35 - x30*x62 - (4.0/125.0)*x41;
    const double x65 = ((3.0/10000.0))*x15*x17*x23 + x29*x64 - x32*x63 - (3.0/10000.0)*x34;
    const double x66 = x15*x60 + x16*x65;
    const double x67 = -p[3]*x57 + ((69.0/5000.0))*x20 - (69.0/5000.0)*x21 + ((7.0/500.0))*x45 + x66;
    const double x68 = p[6]*(p[2]*x6 + ((7.0/100.0))*x7 + ((7.0/100.0))*x8);
    const double x69 = x29*x63 - (11.0/5000.0)*x30 + x32*x64 - (19.0/1000.0)*x49;
    const double x70 = x15*x65 - x16*x60 + ((19.0/1000.0))*x47 + ((9.0/5000.0))*x59;
    const double x71 = -p[4]*x57 - (7.0/500.0)*x13 + x17*x70 - x19*x69 - (7.0/100.0)*x68 - (33.0/500.0)*x7 - (33.0/500.0)*x8;
    const double x72 = ((17.0/250.0))*p[5];
    const double x73 = p[3]*x43 + p[4]*x51 + x17*x69 + x19*x70 + ((7.0/100.0))*x45;
    const double x74 = ((1.0/25000.0))*x15;
    const double x75 = ((1.0/25000.0))*x16;
    const double x76 = p[2]*x4;
    const double x77 = p[6]*x76;
    const double x78 = -p[3] - x76;
    const double x79 = p[2]*x5;
    const double x80 = p[4] + x79;
    const double x81 = x17*x80;
    const double x82 = x15*x78 + x16*x81;
    const double x83 = -p[8]*x82 - p[9]*x82;
    const double x84 = x15*x81 - x16*x78;
    const double x85 = x19*x80;
    const double x86 = x15*x19;
    const double x87 = ((4.0/125.0))*x86;
    const double x88 = -(4.0/125.0)*x17*x29 + x32*x87;
    const double x89 = p[9]*(x29*x84 - x32*x85 - x88);
    const double x90 = ((4.0/125.0))*x17*x32 + x29*x87;
    const double x91 = p[9]*(-x29*x85 - x32*x84 - x90);
    const double x92 = p[8]*x84 + x29*x89 - x32*x91;
    const double x93 = -p[7]*x78 + x15*x83 + x16*x92;
    const double x94 = x77 + x93;
    const double x95 = x5*x94;
    const double x96 = x79 + (7.0/100.0);
    const double x97 = p[6]*x96;
    const double x98 = -(19.0/1000.0)*x19;
    const double x99 = p[7]*(-x85 - x98);
    const double x100 = -p[8]*x85 + x29*x91 + x32*x89 + x99;
    const double x101 = -x46;
    const double x102 = p[7]*(x101 + x81);
    const double x103 = x102 + x15*x92 - x16*x83;
    const double x104 = -x100*x19 + x103*x17;
    const double x105 = x104 + x97;
    const double x106 = x105*x5 + x4*x94;
    const double x107 = x16*x58;
    const double x108 = x107*x19;
    const double x109 = ((3.0/10000.0))*x86;
    const double x110 = x17*x61 - x62*x86;
    const double x111 = x110 + ((4.0/125.0))*x89;
    const double x112 = x17*x62 + x61*x86;
    const double x113 = x112 - (4.0/125.0)*x91;
    const double x114 = x109 - x111*x32 + x113*x29;
    const double x115 = x114*x16;
    const double x116 = x100*x17 + x103*x19;
    const double x117 = -p[3]*x116 + ((7.0/500.0))*p[6]*x96 - x108 + x115;
    const double x118 = ((11.0/5000.0))*x17;
    const double x119 = x111*x29 + x113*x32;
    const double x120 = -(19.0/1000.0)*x102 + x118 + x119;
    const double x121 = ((17.0/50000.0))*x16*x16*x19 + ((9.0/5000.0))*x19;
    const double x122 = x114*x15 + x121 + ((19.0/1000.0))*x99;
    const double x123 = -p[4]*x116 - x120*x19 + x122*x17 - (7.0/500.0)*x77;
    const double x124 = p[3]*x93 + p[4]*x104 + x120*x17 + x122*x19 + ((7.0/100.0))*x97;
    const double x125 = -x108;
    const double x126 = ((1.0/2500.0))*x17;
    const double x127 = x19*x75;
    const double x128 = p[3]*x15;
    const double x129 = p[4]*x17;
    const double x130 = x128 - x129*x16;
    const double x131 = p[8]*x130 + p[9]*x130;
    const double x132 = p[3]*x16;
    const double x133 = x129*x15;
    const double x134 = x132 + x133;
    const double x135 = p[4]*x19;
    const double x136 = p[9]*(x134*x29 - x135*x32 - x88);
    const double x137 = p[9]*(-x134*x32 - x135*x29 - x90);
    const double x138 = p[8]*x134 + x136*x29 - x137*x32;
    const double x139 = p[3]*p[7] + x131*x15 + x138*x16;
    const double x140 = p[7]*(-x135 - x98);
    const double x141 = -p[8]*x135 + x136*x32 + x137*x29 + x140;
    const double x142 = p[7]*(x101 + x129);
    const double x143 = -x131*x16 + x138*x15 + x142;
    const double x144 = -x141*x19 + x143*x17;
    const double x145 = ((7.0/100.0))*p[6] + x144;
    const double x146 = x139*x4 + x145*x5;
    const double x147 = -x139*x5 + x145*x4;
    const double x148 = x110 + ((4.0/125.0))*x136;
    const double x149 = x112 - (4.0/125.0)*x137;
    const double x150 = x109 - x148*x32 + x149*x29;
    const double x151 = x150*x16;
    const double x152 = x141*x17 + x143*x19;
    const double x153 = -p[3]*x152 + ((49.0/50000.0))*p[6] - x108 + x151;
    const double x154 = x148*x29 + x149*x32;
    const double x155 = x118 - (19.0/1000.0)*x142 + x154;
    const double x156 = x121 + ((19.0/1000.0))*x140 + x15*x150;
    const double x157 = -p[4]*x152 - x155*x19 + x156*x17;
    const double x158 = p[3]*x139 + p[4]*x144 + ((49.0/10000.0))*p[6] + x155*x17 + x156*x19;
    const double x159 = ((4.0/125.0))*p[9];
    const double x160 = x159*x32*x32;
    const double x161 = x159*x29*x29;
    const double x162 = x16*x160 + x16*x161;
    const double x163 = x162*x19;
    const double x164 = p[1]*x163;
    const double x165 = x162*x17;
    const double x166 = ((16.0/15625.0))*p[9];
    const double x167 = x166*x32;
    const double x168 = x16*x167 + x16*x62;
    const double x169 = x166*x29;
    const double x170 = -x16*x169 - x16*x61;
    const double x171 = -(3.0/10000.0)*x16 - x168*x32 + x170*x29;
    const double x172 = ((17.0/50000.0))*x15*x15 - x16*x171;
    const double x173 = -p[3]*x165 - x172 + (-13.0/10000.0);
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
    const double x188 = x187 + (1.0/2500.0);
    const double x189 = -x135*x15*x178 + x15*x17*x184 - x188*x19;
    const double x190 = x132*x178 + x133*x178 + x17*x188 + x184*x86;
    const double x191 = x17*x75;
    out[0] = -p[0]*(-x0*(x3 + x53) + x6*(x54 + x55)) - x0*(-p[1]*x53 + ((2.0/125.0))*p[5]*x2 + ((3.0/500.0))*p[5]*x56 - (13.0/100.0)*x0 + x4*x71 - x5*x67) - x6*(-p[2]*(x57 + x68) + p[1]*x55 + x4*x67 + x5*x71 - (2.0/125.0)*x54 - x56*x72 - (131.0/250.0)*x6) + (149076360437411.0/100000000000000.0);
    out[1] = p[2]*x53 + ((17.0/250.0))*x3 - (3.0/500.0)*x54 + x73;
    out[2] = x73;
    out[3] = -(13.0/10000.0)*x20 + ((13.0/10000.0))*x4*x6 - x66;
    out[4] = x29*x63 - (1.0/2500.0)*x30 + x32*x64;
    out[5] = x33*x74 + x59*x75;
    out[6] = -p[0]*(-x0*(x106 + x72) + x6*(-(3.0/500.0)*p[5] + x105*x4 - x95)) - x0*(-p[1]*x106 + ((17.0/15625.0))*p[5] - x117*x5 + x123*x4) - x6*(-p[2]*x116 + p[1]*(x105*x4 - x95) + ((3.0/31250.0))*p[5] + x117*x4 + x123*x5);
    out[7] = p[2]*x106 + ((233.0/50000.0))*p[5] + x124 + (214369854321.0/40000000000.0);
    out[8] = x124 + (33.0/500.0);
    out[9] = -x115 - x125;
    out[10] = x119 + x126;
    out[11] = x127;
    out[12] = -p[0]*(-x0*x146 + x147*x6) - x0*(-p[1]*x146 - x153*x5 + x157*x4) - x6*(-p[2]*x152 + p[1]*x147 + x153*x4 + x157*x5);
    out[13] = p[2]*x146 + x158 + (33.0/500.0);
    out[14] = x158 + (92842563124731.0/100000000000000.0);
    out[15] = -x125 - x151;
    out[16] = x126 + x154;
    out[17] = x127;
    out[18] = -p[0]*(x163*x20 - x163*x21) - x0*(x164*x5 - x173*x5 + x176*x4) - x6*(-p[2]*x165 - x164*x4 + x173*x4 + x176*x5);
    out[19] = -x163*x79 + x17*x174 + x175*x19 - x177;
    out[20] = x17*x174 + x175*x19 - x177;
    out[21] = x172 + (254567117967.0/1250000000000.0);
    out[22] = x174;
    out[23] = x74;
    out[24] = -p[0]*(-x0*x181 + x180*x6) - x0*(-p[1]*x181 - x186*x5 + x189*x4) - x6*(-p[2]*x178*x86 + p[1]*x180 + x186*x4 + x189*x5);
    out[25] = p[2]*x181 + x190;
    out[26] = x190;
    out[27] = x185;
    out[28] = x187 + (36290425503.0/200000000000.0);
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
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 564 (add 220, mul 334, div 0, calls 10)
 */
void puma560_coriolis(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = dq[0]*x1;
    const double x3 = ((2.0/125.0))*x2;
    const double x4 = ((3.0/500.0))*dq[1];
    const double x5 = x3 - x4;
    const double x6 = dq[0]*x0;
    const double x7 = ((17.0/250.0))*dq[0]*x1 - (3.0/500.0)*x6;
    const double x8 = -dq[1]*x3 + dq[1]*x5 + x6*x7;
    const double x9 = p[5]*x8;
    const double x10 = cos(q[2]);
    const double x11 = sin(q[2]);
    const double x12 = x11*x6;
    const double x13 = dq[1]*x12;
    const double x14 = dq[0]*dq[0];
    const double x15 = x0*x1*x14;
    const double x16 = p[2]*x15;
    const double x17 = x10*x16;
    const double x18 = x10*x2;
    const double x19 = x12 - x18;
    const double x20 = dq[2]*x19;
    const double x21 = dq[1] + dq[2];
    const double x22 = ((7.0/100.0))*dq[1];
    const double x23 = ((7.0/100.0))*dq[2] + ((7.0/500.0))*x12 - (7.0/500.0)*x18 + x22;
    const double x24 = x10*x6;
    const double x25 = x11*x2;
    const double x26 = -x24 - x25;
    const double x27 = ((7.0/100.0))*x24 + ((7.0/100.0))*x25;
    const double x28 = x1*x1*x14;
    const double x29 = p[2]*dq[1];
    const double x30 = p[1]*x6 + x29;
    const double x31 = -p[2]*x28 + p[1]*dq[0]*dq[1]*x0 - dq[1]*x30;
    const double x32 = x11*x31;
    const double x33 = p[6]*(((7.0/500.0))*dq[0]*dq[1]*x1*x10 - (7.0/500.0)*x13 + x17 - (7.0/500.0)*x20 + x21*x23 - x26*x27 - x32);
    const double x34 = cos(q[3]);
    const double x35 = x21*x34;
    const double x36 = sin(q[3]);
    const double x37 = x26*x36;
    const double x38 = x35 - x37;
    const double x39 = ((19.0/1000.0))*x26*x36 - (19.0/1000.0)*x35;
    const double x40 = x21*x36;
    const double x41 = x26*x34;
    const double x42 = x40 + x41;
    const double x43 = ((19.0/1000.0))*x40 + ((19.0/1000.0))*x41;
    const double x44 = x21*x21;
    const double x45 = -p[3]*x19 - p[4]*x26;
    const double x46 = p[4]*x44 + x17 - x26*x45 - x32;
    const double x47 = cos(q[4]);
    const double x48 = -x46;
    const double x49 = sin(q[4]);
    const double x50 = x10*x31 + x11*x16;
    const double x51 = -p[3]*x44 + x19*x45 + x50;
    const double x52 = dq[1]*x24;
    const double x53 = dq[1]*x25;
    const double x54 = dq[2]*x26;
    const double x55 = x52 + x53 - x54;
    const double x56 = -dq[1]*x18 + x13 + x20;
    const double x57 = p[0]*x14;
    const double x58 = p[1]*x28 + x29*x6 + x30*x6 + x57;
    const double x59 = p[3]*x21*x26 - p[3]*x55 - p[4]*x19*x21 - p[4]*x56 - x58;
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
    const double x72 = -(4.0/125.0)*x64 - (4.0/125.0)*x70;
    const double x73 = x62*x69;
    const double x74 = x63*x65 - x73;
    const double x75 = ((4.0/125.0))*x63*x65 - (4.0/125.0)*x73;
    const double x76 = -p[8]*x61 - p[9]*(x61 + x71*x72 - x74*x75);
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
    const double x98 = x62*x97 + x65*x77 + ((4.0/125.0))*x65*x80 - x71*x81 - x72*x85 - x94*x95;
    const double x99 = p[9]*x98;
    const double x100 = p[9]*(-x62*x77 - (4.0/125.0)*x65*x94 + x65*x97 - x74*x81 + x75*x85 - x80*x95);
    const double x101 = p[8]*x77 - x100*x62 + x65*x99;
    const double x102 = -p[7]*(-x38*x39 + x42*x43 - x46) + x101*x49 + x47*x76;
    const double x103 = x102 + x33;
    const double x104 = ((7.0/500.0))*x24;
    const double x105 = ((7.0/500.0))*x25;
    const double x106 = x104 + x105;
    const double x107 = p[6]*(dq[1]*x104 + dq[1]*x105 - x106*x21 + x19*x27 + x50 - (7.0/500.0)*x54);
    const double x108 = p[7]*(x34*x59 + x39*x66 + ((19.0/1000.0))*x90 + ((19.0/1000.0))*x91 - x96);
    const double x109 = p[8]*x97 + x100*x65 + x108 + x62*x99;
    const double x110 = p[7]*(-x43*x66 + x60 + ((19.0/1000.0))*x78 + ((19.0/1000.0))*x79);
    const double x111 = x101*x47 + x110 - x49*x76;
    const double x112 = -x109*x36 + x111*x34;
    const double x113 = x107 + x112;
    const double x114 = x10*x103 + x11*x113;
    const double x115 = ((2.0/125.0))*x6;
    const double x116 = ((17.0/250.0))*dq[1] - x115;
    const double x117 = p[5]*(-dq[1]*x115 - dq[1]*x116 - x2*x7);
    const double x118 = x10*x113 - x103*x11;
    const double x119 = dq[0]*x1*x5 - (17.0/250.0)*dq[1]*x6 - x116*x6 - x2*x4 - x57;
    const double x120 = -(33.0/500.0)*x24 - (33.0/500.0)*x25;
    const double x121 = x109*x34 + x111*x36;
    const double x122 = ((33.0/500.0))*dq[1];
    const double x123 = ((33.0/500.0))*dq[2] + x122;
    const double x124 = ((9.0/5000.0))*x40 + ((9.0/5000.0))*x41;
    const double x125 = ((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x35 - (1.0/2500.0)*x37;
    const double x126 = -(3.0/10000.0)*x67 + ((3.0/10000.0))*x68;
    const double x127 = dq[4]*x69;
    const double x128 = x49*x92;
    const double x129 = x47*x86;
    const double x130 = ((3.0/20000.0))*x63*x65 - (3.0/20000.0)*x73;
    const double x131 = ((3.0/20000.0))*x64 + ((3.0/20000.0))*x70;
    const double x132 = x130*x71 - x131*x74;
    const double x133 = -x125*x69 + x126*x63 - (17.0/50000.0)*x127 - (17.0/50000.0)*x128 - (17.0/50000.0)*x129 - x132;
    const double x134 = -(3.0/10000.0)*x82 - (3.0/10000.0)*x83;
    const double x135 = ((3.0/20000.0))*dq[5];
    const double x136 = ((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x82 + ((1.0/25000.0))*x83;
    const double x137 = ((3.0/20000.0))*x62;
    const double x138 = ((4.0/125.0))*p[9]*x98 + x131*x85 - x135*x71 - x136*x71 - x137*x94 + ((3.0/20000.0))*x65*x80;
    const double x139 = -(4.0/125.0)*x100 - x130*x85 + x135*x74 + x136*x74 + x137*x80 + ((3.0/20000.0))*x65*x94;
    const double x140 = x125*x88 - x134*x63 - x138*x62 + x139*x65 - (3.0/10000.0)*x87 + ((3.0/10000.0))*x89 + ((3.0/10000.0))*x93;
    const double x141 = ((9.0/5000.0))*x35 - (9.0/5000.0)*x37;
    const double x142 = x124*x38 + x133*x47 + x140*x49 - x141*x42;
    const double x143 = -p[3]*x121 + ((7.0/500.0))*x107 + x120*x21 - x123*x26 + x142 + ((69.0/5000.0))*x52 + ((69.0/5000.0))*x53 - (69.0/5000.0)*x54;
    const double x144 = ((1.0/80.0))*x12 - (1.0/80.0)*x18;
    const double x145 = p[6]*(((7.0/100.0))*dq[0]*dq[1]*x1*x10 + x106*x26 - x12*x22 - x19*x23 - (7.0/100.0)*x20 - x58);
    const double x146 = ((13.0/10000.0))*dq[3] - (13.0/10000.0)*x12 + ((13.0/10000.0))*x18;
    const double x147 = x126*x88 - x134*x69 - x138*x65 - x139*x62;
    const double x148 = -(19.0/1000.0)*x110 + x124*x66 - x146*x42 - x147 - (11.0/5000.0)*x78 - (11.0/5000.0)*x79;
    const double x149 = ((19.0/1000.0))*x108 - x133*x49 + x140*x47 - x141*x66 + x146*x38 + ((9.0/5000.0))*x90 + ((9.0/5000.0))*x91;
    const double x150 = -p[4]*x121 + ((33.0/500.0))*dq[0]*dq[1]*x0*x11 + ((33.0/500.0))*dq[2]*x19 - x122*x18 + x123*x19 - x144*x21 - (7.0/100.0)*x145 - x148*x36 + x149*x34 - (7.0/500.0)*x33;
    const double x151 = p[3]*x102 + p[4]*x112 + ((7.0/100.0))*x107 - x120*x19 + x144*x26 + x148*x34 + x149*x36;
    out[0] = -p[0]*(-x0*(x114 + x9) + x1*(x117 + x118)) - x0*(-p[1]*x114 - (29.0/200.0)*dq[1]*x2 + ((3.0/500.0))*p[5]*x119 + ((2.0/125.0))*p[5]*x8 + x10*x150 - x11*x143) - x1*(-p[2]*(x121 + x145) + p[1]*x118 + ((933.0/1000.0))*dq[1]*x6 - (17.0/250.0)*p[5]*x119 + x10*x143 + x11*x150 - (2.0/125.0)*x117);
    out[1] = p[2]*x114 - (3.0/500.0)*x117 + ((197.0/500.0))*x15 + x151 + ((17.0/250.0))*x9;
    out[2] = x151;
    out[3] = ((13.0/10000.0))*dq[2]*x26 - x142 - (13.0/10000.0)*x52 - (13.0/10000.0)*x53;
    out[4] = -x147 - (1.0/2500.0)*x78 - (1.0/2500.0)*x79;
    out[5] = ((1.0/25000.0))*x127 + ((1.0/25000.0))*x128 + ((1.0/25000.0))*x129 + x132;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 4108 (add 1788, mul 2310, div 0, calls 10)
 */
void puma560_coriolis_matrix(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = dq[0] - 1.0;
    const double x3 = x1*x2;
    const double x4 = ((3.0/500.0))*dq[1];
    const double x5 = ((2.0/125.0))*x1*x2 - x4;
    const double x6 = x0*x2;
    const double x7 = ((17.0/250.0))*x1*x2 - (3.0/500.0)*x6;
    const double x8 = -(2.0/125.0)*dq[1]*x3 + dq[1]*x5 + x6*x7;
    const double x9 = p[5]*x8;
    const double x10 = cos(q[2]);
    const double x11 = sin(q[2]);
    const double x12 = x11*x6;
    const double x13 = dq[1]*x12;
    const double x14 = x2*x2;
    const double x15 = x0*x1;
    const double x16 = p[2]*x15;
    const double x17 = x14*x16;
    const double x18 = x10*x17;
    const double x19 = x10*x3;
    const double x20 = x12 - x19;
    const double x21 = dq[2]*x20;
    const double x22 = dq[1] + dq[2];
    const double x23 = ((7.0/100.0))*dq[1];
    const double x24 = ((7.0/100.0))*dq[2];
    const double x25 = x23 + x24;
    const double x26 = ((7.0/500.0))*x12 - (7.0/500.0)*x19 + x25;
    const double x27 = x1*x1;
    const double x28 = x14*x27;
    const double x29 = p[2]*dq[1];
    const double x30 = p[1]*x6 + x29;
    const double x31 = -p[2]*x28 + p[1]*dq[1]*x0*x2 - dq[1]*x30;
    const double x32 = x11*x31;
    const double x33 = x10*x6;
    const double x34 = x11*x3;
    const double x35 = -x33 - x34;
    const double x36 = ((7.0/100.0))*x33 + ((7.0/100.0))*x34;
    const double x37 = p[6]*(((7.0/500.0))*dq[1]*x1*x10*x2 - (7.0/500.0)*x13 + x18 - (7.0/500.0)*x21 + x22*x26 - x32 - x35*x36);
    const double x38 = cos(q[3]);
    const double x39 = x22*x38;
    const double x40 = sin(q[3]);
    const double x41 = x35*x40;
    const double x42 = x39 - x41;
    const double x43 = ((19.0/1000.0))*x39;
    const double x44 = ((19.0/1000.0))*x35*x40 - x43;
    const double x45 = x22*x40;
    const double x46 = x35*x38;
    const double x47 = x45 + x46;
    const double x48 = ((19.0/1000.0))*x45;
    const double x49 = ((19.0/1000.0))*x46 + x48;
    const double x50 = x22*x22;
    const double x51 = p[4]*x50;
    const double x52 = -p[3]*x20 - p[4]*x35;
    const double x53 = x18 - x32 - x35*x52 + x51;
    const double x54 = cos(q[4]);
    const double x55 = -x53;
    const double x56 = sin(q[4]);
    const double x57 = -p[3]*x50;
    const double x58 = x10*x31 + x11*x17;
    const double x59 = x20*x52 + x57 + x58;
    const double x60 = dq[1]*x33;
    const double x61 = dq[1]*x34;
    const double x62 = dq[2]*x35;
    const double x63 = x60 + x61 - x62;
    const double x64 = -dq[1]*x19 + x13 + x21;
    const double x65 = p[4]*x22;
    const double x66 = p[0]*x14;
    const double x67 = p[1]*x28 + x29*x6 + x30*x6 + x66;
    const double x68 = p[3]*x22*x35 - p[3]*x63 - p[4]*x64 - x20*x65 - x67;
    const double x69 = x38*x59 + x40*x68;
    const double x70 = x54*x55 + x56*x69;
    const double x71 = sin(q[5]);
    const double x72 = dq[4] + x42;
    const double x73 = x71*x72;
    const double x74 = cos(q[5]);
    const double x75 = dq[3] - x12 + x19;
    const double x76 = x56*x75;
    const double x77 = x47*x54;
    const double x78 = -x76 + x77;
    const double x79 = x74*x78;
    const double x80 = x73 + x79;
    const double x81 = -(4.0/125.0)*x73 - (4.0/125.0)*x79;
    const double x82 = x71*x78;
    const double x83 = x72*x74 - x82;
    const double x84 = ((4.0/125.0))*x72*x74 - (4.0/125.0)*x82;
    const double x85 = -p[8]*x70 - p[9]*(x70 + x80*x81 - x83*x84);
    const double x86 = x54*x69 - x55*x56;
    const double x87 = dq[3]*x47;
    const double x88 = x40*x64;
    const double x89 = -x87 - x88;
    const double x90 = ((4.0/125.0))*dq[5];
    const double x91 = x54*x75;
    const double x92 = x47*x56;
    const double x93 = x91 + x92;
    const double x94 = dq[5] + x93;
    const double x95 = -x63;
    const double x96 = x56*x95;
    const double x97 = -x93;
    const double x98 = dq[4]*x97;
    const double x99 = dq[3]*x42;
    const double x100 = x38*x64;
    const double x101 = x100 + x99;
    const double x102 = x101*x54;
    const double x103 = x102 - x96 + x98;
    const double x104 = ((4.0/125.0))*x71;
    const double x105 = x40*x59;
    const double x106 = -x105 + x38*x68;
    const double x107 = -x103*x104 + x106*x71 + x74*x86 + ((4.0/125.0))*x74*x89 - x80*x90 - x81*x94;
    const double x108 = p[9]*x107;
    const double x109 = ((4.0/125.0))*x74;
    const double x110 = p[9]*(-x103*x109 - x104*x89 + x106*x74 - x71*x86 - x83*x90 + x84*x94);
    const double x111 = p[8]*x86 + x108*x74 - x110*x71;
    const double x112 = -p[7]*(-x42*x44 + x47*x49 - x53) + x111*x56 + x54*x85;
    const double x113 = x112 + x37;
    const double x114 = ((7.0/500.0))*x33;
    const double x115 = ((7.0/500.0))*x34;
    const double x116 = x114 + x115;
    const double x117 = p[6]*(dq[1]*x114 + dq[1]*x115 - x116*x22 + x20*x36 + x58 - (7.0/500.0)*x62);
    const double x118 = p[7]*(((19.0/1000.0))*x100 - x105 + x38*x68 + x44*x75 + ((19.0/1000.0))*x99);
    const double x119 = p[8]*x106 + x108*x71 + x110*x74 + x118;
    const double x120 = p[7]*(-x49*x75 + x69 + ((19.0/1000.0))*x87 + ((19.0/1000.0))*x88);
    const double x121 = x111*x54 + x120 - x56*x85;
    const double x122 = -x119*x40 + x121*x38;
    const double x123 = x117 + x122;
    const double x124 = x10*x113 + x11*x123;
    const double x125 = ((2.0/125.0))*x6;
    const double x126 = ((17.0/250.0))*dq[1];
    const double x127 = -x125 + x126;
    const double x128 = -dq[1]*x125 - dq[1]*x127 - x3*x7;
    const double x129 = p[5]*x128;
    const double x130 = x10*x123 - x11*x113;
    const double x131 = ((1.0/4.0))*p[0];
    const double x132 = dq[0] + 1.0;
    const double x133 = x1*x132;
    const double x134 = ((2.0/125.0))*x1*x132 - x4;
    const double x135 = x0*x132;
    const double x136 = ((17.0/250.0))*x1*x132 - (3.0/500.0)*x135;
    const double x137 = -(2.0/125.0)*dq[1]*x133 + dq[1]*x134 + x135*x136;
    const double x138 = x11*x135;
    const double x139 = dq[1]*x138;
    const double x140 = x132*x132;
    const double x141 = x140*x16;
    const double x142 = x10*x141;
    const double x143 = x10*x133;
    const double x144 = x138 - x143;
    const double x145 = dq[2]*x144;
    const double x146 = ((7.0/500.0))*x138 - (7.0/500.0)*x143 + x25;
    const double x147 = x140*x27;
    const double x148 = p[1]*x135 + x29;
    const double x149 = -p[2]*x147 + p[1]*dq[1]*x0*x132 - dq[1]*x148;
    const double x150 = x11*x149;
    const double x151 = x10*x135;
    const double x152 = x11*x133;
    const double x153 = -x151 - x152;
    const double x154 = ((7.0/100.0))*x151 + ((7.0/100.0))*x152;
    const double x155 = p[6]*(((7.0/500.0))*dq[1]*x1*x10*x132 - (7.0/500.0)*x139 + x142 - (7.0/500.0)*x145 + x146*x22 - x150 - x153*x154);
    const double x156 = x153*x40;
    const double x157 = -x156 + x39;
    const double x158 = ((19.0/1000.0))*x153*x40 - x43;
    const double x159 = x153*x38;
    const double x160 = x159 + x45;
    const double x161 = ((19.0/1000.0))*x159 + x48;
    const double x162 = -p[3]*x144 - p[4]*x153;
    const double x163 = x142 - x150 - x153*x162 + x51;
    const double x164 = -x163;
    const double x165 = x10*x149 + x11*x141;
    const double x166 = x144*x162 + x165 + x57;
    const double x167 = dq[1]*x151;
    const double x168 = dq[1]*x152;
    const double x169 = dq[2]*x153;
    const double x170 = x167 + x168 - x169;
    const double x171 = -dq[1]*x143 + x139 + x145;
    const double x172 = p[0]*x140;
    const double x173 = p[1]*x147 + x135*x148 + x135*x29 + x172;
    const double x174 = p[3]*x153*x22 - p[3]*x170 - p[4]*x171 - x144*x65 - x173;
    const double x175 = x166*x38 + x174*x40;
    const double x176 = x164*x54 + x175*x56;
    const double x177 = dq[4] + x157;
    const double x178 = x177*x71;
    const double x179 = dq[3] - x138 + x143;
    const double x180 = x179*x56;
    const double x181 = x160*x54;
    const double x182 = -x180 + x181;
    const double x183 = x182*x74;
    const double x184 = x178 + x183;
    const double x185 = -(4.0/125.0)*x178 - (4.0/125.0)*x183;
    const double x186 = x182*x71;
    const double x187 = x177*x74 - x186;
    const double x188 = ((4.0/125.0))*x177*x74 - (4.0/125.0)*x186;
    const double x189 = -p[8]*x176 - p[9]*(x176 + x184*x185 - x187*x188);
    const double x190 = -x164*x56 + x175*x54;
    const double x191 = dq[3]*x160;
    const double x192 = x171*x40;
    const double x193 = -x191 - x192;
    const double x194 = x179*x54;
    const double x195 = x160*x56;
    const double x196 = x194 + x195;
    const double x197 = dq[5] + x196;
    const double x198 = -x170;
    const double x199 = x198*x56;
    const double x200 = -x196;
    const double x201 = dq[4]*x200;
    const double x202 = dq[3]*x157;
    const double x203 = x171*x38;
    const double x204 = x202 + x203;
    const double x205 = x204*x54;
    const double x206 = -x199 + x201 + x205;
    const double x207 = x166*x40;
    const double x208 = x174*x38 - x207;
    const double x209 = -x104*x206 - x184*x90 - x185*x197 + x190*x74 + ((4.0/125.0))*x193*x74 + x208*x71;
    const double x210 = p[9]*x209;
    const double x211 = p[9]*(-x104*x193 - x109*x206 - x187*x90 + x188*x197 - x190*x71 + x208*x74);
    const double x212 = p[8]*x190 + x210*x74 - x211*x71;
    const double x213 = -p[7]*(-x157*x158 + x160*x161 - x163) + x189*x54 + x212*x56;
    const double x214 = x155 + x213;
    const double x215 = ((7.0/500.0))*x151;
    const double x216 = ((7.0/500.0))*x152;
    const double x217 = x215 + x216;
    const double x218 = dq[1]*x215 + dq[1]*x216 + x144*x154 + x165 - (7.0/500.0)*x169 - x217*x22;
    const double x219 = p[6]*x218;
    const double x220 = p[7]*(x158*x179 + x174*x38 + ((19.0/1000.0))*x202 + ((19.0/1000.0))*x203 - x207);
    const double x221 = p[8]*x208 + x210*x71 + x211*x74 + x220;
    const double x222 = p[7]*(-x161*x179 + x175 + ((19.0/1000.0))*x191 + ((19.0/1000.0))*x192);
    const double x223 = -x189*x56 + x212*x54 + x222;
    const double x224 = -x221*x40 + x223*x38;
    const double x225 = x219 + x224;
    const double x226 = x10*x214 + x11*x225;
    const double x227 = ((2.0/125.0))*x135;
    const double x228 = x126 - x227;
    const double x229 = p[5]*(-dq[1]*x227 - dq[1]*x228 - x133*x136);
    const double x230 = x10*x225 - x11*x214;
    const double x231 = ((29.0/200.0))*dq[1];
    const double x232 = x1*x2*x5 - x126*x6 - x127*x6 - x3*x4 - x66;
    const double x233 = -(33.0/500.0)*x33 - (33.0/500.0)*x34;
    const double x234 = ((33.0/500.0))*dq[1];
    const double x235 = ((33.0/500.0))*dq[2] + x234;
    const double x236 = ((9.0/5000.0))*x45;
    const double x237 = x236 + ((9.0/5000.0))*x46;
    const double x238 = x237*x42;
    const double x239 = ((9.0/5000.0))*x39;
    const double x240 = x239 - (9.0/5000.0)*x41;
    const double x241 = x240*x47;
    const double x242 = ((17.0/50000.0))*x54;
    const double x243 = ((17.0/50000.0))*dq[4];
    const double x244 = ((17.0/50000.0))*x56;
    const double x245 = -(3.0/10000.0)*x76 + ((3.0/10000.0))*x77;
    const double x246 = ((1.0/2500.0))*dq[4];
    const double x247 = x246 + ((1.0/2500.0))*x39;
    const double x248 = x247 - (1.0/2500.0)*x41;
    const double x249 = ((3.0/20000.0))*x72*x74 - (3.0/20000.0)*x82;
    const double x250 = x249*x80;
    const double x251 = ((3.0/20000.0))*x73 + ((3.0/20000.0))*x79;
    const double x252 = -x101*x244 - x242*x95 - x243*x78 + x245*x72 - x248*x78 - x250 + x251*x83;
    const double x253 = x252*x54;
    const double x254 = -(3.0/10000.0)*x91 - (3.0/10000.0)*x92;
    const double x255 = ((3.0/20000.0))*dq[5];
    const double x256 = ((1.0/25000.0))*dq[5];
    const double x257 = x256 + ((1.0/25000.0))*x91 + ((1.0/25000.0))*x92;
    const double x258 = ((3.0/20000.0))*x71;
    const double x259 = ((4.0/125.0))*p[9]*x107 - x103*x258 + x251*x94 - x255*x80 - x257*x80 + ((3.0/20000.0))*x74*x89;
    const double x260 = ((3.0/20000.0))*x74;
    const double x261 = x103*x260 - (4.0/125.0)*x110 - x249*x94 + x255*x83 + x257*x83 + x258*x89;
    const double x262 = ((3.0/10000.0))*x102 + x248*x97 - x254*x72 - x259*x71 + x261*x74 - (3.0/10000.0)*x96 + ((3.0/10000.0))*x98;
    const double x263 = x262*x56;
    const double x264 = x119*x38 + x121*x40;
    const double x265 = -p[3]*x264 + ((7.0/500.0))*x117 + x22*x233 - x235*x35 + x238 - x241 + x253 + x263 + ((69.0/5000.0))*x60 + ((69.0/5000.0))*x61 - (69.0/5000.0)*x62;
    const double x266 = ((1.0/80.0))*x12 - (1.0/80.0)*x19;
    const double x267 = p[6]*(((7.0/100.0))*dq[1]*x1*x10*x2 + x116*x35 - x12*x23 - x20*x24 - x20*x26 - x67);
    const double x268 = ((13.0/10000.0))*dq[3];
    const double x269 = -(13.0/10000.0)*x12 + ((13.0/10000.0))*x19 + x268;
    const double x270 = x245*x97;
    const double x271 = -(19.0/1000.0)*x120 + x237*x75 + x254*x78 + x259*x74 + x261*x71 - x269*x47 - x270 - (11.0/5000.0)*x87 - (11.0/5000.0)*x88;
    const double x272 = ((9.0/5000.0))*x100 + ((19.0/1000.0))*x118 - x240*x75 - x252*x56 + x262*x54 + x269*x42 + ((9.0/5000.0))*x99;
    const double x273 = -p[4]*x264 + ((33.0/500.0))*dq[1]*x0*x11*x2 + ((33.0/500.0))*dq[2]*x20 - x19*x234 + x20*x235 - x22*x266 - (7.0/100.0)*x267 - x271*x40 + x272*x38 - (7.0/500.0)*x37;
    const double x274 = ((1.0/4.0))*x0;
    const double x275 = x1*x132*x134 - x126*x135 - x133*x4 - x135*x228 - x172;
    const double x276 = -(33.0/500.0)*x151 - (33.0/500.0)*x152;
    const double x277 = ((9.0/5000.0))*x159 + x236;
    const double x278 = x157*x277;
    const double x279 = -(9.0/5000.0)*x156 + x239;
    const double x280 = x160*x279;
    const double x281 = -(3.0/10000.0)*x180 + ((3.0/10000.0))*x181;
    const double x282 = -(1.0/2500.0)*x156 + x247;
    const double x283 = ((3.0/20000.0))*x177*x74 - (3.0/20000.0)*x186;
    const double x284 = ((3.0/20000.0))*x178 + ((3.0/20000.0))*x183;
    const double x285 = x177*x281 - x182*x243 - x182*x282 - x184*x283 + x187*x284 - x198*x242 - x204*x244;
    const double x286 = x285*x54;
    const double x287 = -(3.0/10000.0)*x194 - (3.0/10000.0)*x195;
    const double x288 = ((1.0/25000.0))*x194 + ((1.0/25000.0))*x195 + x256;
    const double x289 = ((4.0/125.0))*p[9]*x209 - x184*x255 - x184*x288 + ((3.0/20000.0))*x193*x74 + x197*x284 - x206*x258;
    const double x290 = x187*x255 + x187*x288 + x193*x258 - x197*x283 + x206*x260 - (4.0/125.0)*x211;
    const double x291 = -x177*x287 - (3.0/10000.0)*x199 + x200*x282 + ((3.0/10000.0))*x201 + ((3.0/10000.0))*x205 - x289*x71 + x290*x74;
    const double x292 = x291*x56;
    const double x293 = x221*x38 + x223*x40;
    const double x294 = -p[3]*x293 - x153*x235 + ((69.0/5000.0))*x167 + ((69.0/5000.0))*x168 - (69.0/5000.0)*x169 + ((7.0/500.0))*x219 + x22*x276 + x278 - x280 + x286 + x292;
    const double x295 = ((1.0/80.0))*x138 - (1.0/80.0)*x143;
    const double x296 = p[6]*(((7.0/100.0))*dq[1]*x1*x10*x132 - x138*x23 - x144*x146 - (7.0/100.0)*x145 + x153*x217 - x173);
    const double x297 = -(13.0/10000.0)*x138 + ((13.0/10000.0))*x143 + x268;
    const double x298 = x200*x281;
    const double x299 = -x160*x297 + x179*x277 + x182*x287 - (11.0/5000.0)*x191 - (11.0/5000.0)*x192 - (19.0/1000.0)*x222 + x289*x74 + x290*x71 - x298;
    const double x300 = x157*x297 - x179*x279 + ((9.0/5000.0))*x202 + ((9.0/5000.0))*x203 + ((19.0/1000.0))*x220 - x285*x56 + x291*x54;
    const double x301 = -p[4]*x293 + ((33.0/500.0))*dq[1]*x0*x11*x132 + ((33.0/500.0))*dq[2]*x144 - x143*x234 + x144*x235 - (7.0/500.0)*x155 - x22*x295 - (7.0/100.0)*x296 - x299*x40 + x300*x38;
    const double x302 = ((933.0/1000.0))*dq[1];
    const double x303 = ((1.0/4.0))*x1;
    const double x304 = ((1.0/4.0))*p[2];
    const double x305 = ((1.0/4.0))*p[3];
    const double x306 = ((1.0/4.0))*x38;
    const double x307 = ((1.0/4.0))*x40;
    const double x308 = ((1.0/4.0))*p[4];
    const double x309 = -(1.0/4.0)*p[3]*x213 - (1.0/4.0)*p[4]*x224 - (7.0/400.0)*p[6]*x218 + x112*x305 + ((7.0/400.0))*x117 + x122*x308 + ((1.0/4.0))*x144*x276 - (1.0/4.0)*x153*x295 - (1.0/4.0)*x20*x233 + ((1.0/4.0))*x266*x35 + x271*x306 + x272*x307 - (1.0/4.0)*x299*x38 - (1.0/4.0)*x300*x40;
    const double x310 = ((1.0/100000.0))*x54;
    const double x311 = ((1.0/100000.0))*dq[4];
    const double x312 = ((1.0/100000.0))*x56;
    const double x313 = dq[1] - 1.0;
    const double x314 = dq[0]*x1;
    const double x315 = ((2.0/125.0))*x314;
    const double x316 = x315 - x4;
    const double x317 = x316 + (3.0/500.0);
    const double x318 = dq[0]*x0;
    const double x319 = ((17.0/250.0))*dq[0]*x1 - (3.0/500.0)*x318;
    const double x320 = x318*x319;
    const double x321 = p[5]*(-x313*x315 + x313*x317 + x320);
    const double x322 = dq[0]*dq[0];
    const double x323 = x27*x322;
    const double x324 = p[2]*x323;
    const double x325 = p[2]*x313;
    const double x326 = p[1]*x318;
    const double x327 = x325 + x326;
    const double x328 = p[1]*dq[0]*x0*x313 - x313*x327 - x324;
    const double x329 = x11*x328;
    const double x330 = x22 - 1.0;
    const double x331 = x10*x314;
    const double x332 = x11*x318;
    const double x333 = ((7.0/500.0))*x332;
    const double x334 = x25 - (7.0/500.0)*x331 + x333;
    const double x335 = x334 + (-7.0/100.0);
    const double x336 = -x330*x335;
    const double x337 = -x331 + x332;
    const double x338 = dq[2]*x337;
    const double x339 = x10*x318;
    const double x340 = x11*x314;
    const double x341 = -x339 - x340;
    const double x342 = ((7.0/100.0))*x339 + ((7.0/100.0))*x340;
    const double x343 = x16*x322;
    const double x344 = x10*x343;
    const double x345 = x341*x342 - x344;
    const double x346 = ((7.0/500.0))*x338 + x345;
    const double x347 = p[6]*(((7.0/500.0))*dq[0]*x1*x10*x313 - x313*x333 - x329 - x336 - x346);
    const double x348 = x330*x330;
    const double x349 = -p[3]*x337 - p[4]*x341;
    const double x350 = -x341*x349 + x344;
    const double x351 = p[4]*x348 + x350;
    const double x352 = -x329 + x351;
    const double x353 = x341*x40;
    const double x354 = x330*x38 - x353;
    const double x355 = x330*x38;
    const double x356 = ((19.0/1000.0))*x353;
    const double x357 = -(19.0/1000.0)*x355 + x356;
    const double x358 = x330*x40;
    const double x359 = x341*x38;
    const double x360 = x358 + x359;
    const double x361 = ((19.0/1000.0))*x359;
    const double x362 = ((19.0/1000.0))*x358 + x361;
    const double x363 = x354*x357 - x360*x362;
    const double x364 = -x352;
    const double x365 = x10*x328;
    const double x366 = x11*x343;
    const double x367 = x337*x349 + x366;
    const double x368 = -p[3]*x348 + x367;
    const double x369 = x365 + x368;
    const double x370 = x313*x339;
    const double x371 = x313*x340;
    const double x372 = dq[2]*x341;
    const double x373 = -x372;
    const double x374 = x370 + x371 + x373;
    const double x375 = x313*x332;
    const double x376 = x313*x331;
    const double x377 = x338 + x375 - x376;
    const double x378 = p[4]*x337;
    const double x379 = p[0]*x322;
    const double x380 = p[1]*x323 + x379;
    const double x381 = -p[3]*x330*x341 + x330*x378 + x380;
    const double x382 = x318*x325 + x318*x327;
    const double x383 = -p[3]*x374 - p[4]*x377 - x381 - x382;
    const double x384 = x369*x38 + x383*x40;
    const double x385 = x364*x54 + x384*x56;
    const double x386 = -x353;
    const double x387 = dq[4] + x386;
    const double x388 = x355 + x387;
    const double x389 = x388*x71;
    const double x390 = x331 - x332;
    const double x391 = dq[3] + x390;
    const double x392 = x391*x56;
    const double x393 = -x392;
    const double x394 = x360*x54;
    const double x395 = x393 + x394;
    const double x396 = x395*x74;
    const double x397 = x389 + x396;
    const double x398 = -(4.0/125.0)*x389 - (4.0/125.0)*x396;
    const double x399 = x395*x71;
    const double x400 = x388*x74 - x399;
    const double x401 = ((4.0/125.0))*x388*x74 - (4.0/125.0)*x399;
    const double x402 = x397*x398 - x400*x401;
    const double x403 = -p[8]*x385 - p[9]*(x385 + x402);
    const double x404 = -x364*x56 + x384*x54;
    const double x405 = x369*x40;
    const double x406 = x38*x383 - x405;
    const double x407 = dq[3]*x360;
    const double x408 = x377*x40;
    const double x409 = -x407 - x408;
    const double x410 = -x374;
    const double x411 = x410*x56;
    const double x412 = x391*x54;
    const double x413 = x360*x56;
    const double x414 = x412 + x413;
    const double x415 = -x414;
    const double x416 = dq[4]*x415;
    const double x417 = dq[3]*x354;
    const double x418 = x377*x38;
    const double x419 = x417 + x418;
    const double x420 = x419*x54;
    const double x421 = -x411 + x416 + x420;
    const double x422 = dq[5] + x414;
    const double x423 = x397*x90 + x398*x422;
    const double x424 = -x104*x421 + x404*x74 + x406*x71 + ((4.0/125.0))*x409*x74 - x423;
    const double x425 = p[9]*x424;
    const double x426 = x400*x90 - x401*x422;
    const double x427 = p[9]*(-x104*x409 - x109*x421 - x404*x71 + x406*x74 - x426);
    const double x428 = p[8]*x404 + x425*x74 - x427*x71;
    const double x429 = -p[7]*(-x352 - x363) + x403*x54 + x428*x56;
    const double x430 = x347 + x429;
    const double x431 = ((7.0/500.0))*x339;
    const double x432 = ((7.0/500.0))*x340;
    const double x433 = x431 + x432;
    const double x434 = -x330*x433;
    const double x435 = x337*x342 + x366;
    const double x436 = -(7.0/500.0)*x372 + x435;
    const double x437 = p[6]*(x313*x431 + x313*x432 + x365 + x434 + x436);
    const double x438 = x357*x391 + ((19.0/1000.0))*x417;
    const double x439 = p[7]*(x38*x383 - x405 + ((19.0/1000.0))*x418 + x438);
    const double x440 = p[8]*x406 + x425*x71 + x427*x74 + x439;
    const double x441 = -x362*x391 + ((19.0/1000.0))*x407;
    const double x442 = p[7]*(x384 + ((19.0/1000.0))*x408 + x441);
    const double x443 = -x403*x56 + x428*x54 + x442;
    const double x444 = x38*x443 - x40*x440;
    const double x445 = x437 + x444;
    const double x446 = x10*x430 + x11*x445;
    const double x447 = ((2.0/125.0))*x318;
    const double x448 = -(17.0/250.0)*dq[1] + x447;
    const double x449 = -x448 + (-17.0/250.0);
    const double x450 = x314*x319;
    const double x451 = -x313*x447 - x313*x449 - x450;
    const double x452 = p[5]*x451;
    const double x453 = x10*x445 - x11*x430;
    const double x454 = dq[1] + 1.0;
    const double x455 = ((2.0/125.0))*dq[0]*x1 - x4 + (-3.0/500.0);
    const double x456 = -x315*x454 + x320 + x454*x455;
    const double x457 = p[5]*x456;
    const double x458 = p[2]*x454;
    const double x459 = x326 + x458;
    const double x460 = p[1]*dq[0]*x0*x454 - x324 - x454*x459;
    const double x461 = x11*x460;
    const double x462 = x22 + 1.0;
    const double x463 = x334 + (7.0/100.0);
    const double x464 = -x462*x463;
    const double x465 = x332*x454;
    const double x466 = p[6]*(((7.0/500.0))*dq[0]*x1*x10*x454 - x346 - x461 - x464 - (7.0/500.0)*x465);
    const double x467 = x462*x462;
    const double x468 = p[4]*x467 + x350;
    const double x469 = -x461 + x468;
    const double x470 = -x353 + x38*x462;
    const double x471 = x38*x462;
    const double x472 = x356 - (19.0/1000.0)*x471;
    const double x473 = x40*x462;
    const double x474 = x359 + x473;
    const double x475 = x361 + ((19.0/1000.0))*x473;
    const double x476 = x470*x472 - x474*x475;
    const double x477 = -x469;
    const double x478 = x10*x460;
    const double x479 = -p[3]*x467 + x367;
    const double x480 = x478 + x479;
    const double x481 = x339*x454;
    const double x482 = x340*x454;
    const double x483 = x373 + x481 + x482;
    const double x484 = x331*x454;
    const double x485 = x338 + x465 - x484;
    const double x486 = -p[3]*x341*x462 + x378*x462 + x380;
    const double x487 = x318*x458 + x318*x459;
    const double x488 = -p[3]*x483 - p[4]*x485 - x486 - x487;
    const double x489 = x38*x480 + x40*x488;
    const double x490 = x477*x54 + x489*x56;
    const double x491 = x387 + x471;
    const double x492 = x491*x71;
    const double x493 = x474*x54;
    const double x494 = x393 + x493;
    const double x495 = x494*x74;
    const double x496 = x492 + x495;
    const double x497 = -(4.0/125.0)*x492 - (4.0/125.0)*x495;
    const double x498 = x494*x71;
    const double x499 = x491*x74 - x498;
    const double x500 = ((4.0/125.0))*x491*x74 - (4.0/125.0)*x498;
    const double x501 = x496*x497 - x499*x500;
    const double x502 = -p[8]*x490 - p[9]*(x490 + x501);
    const double x503 = -x477*x56 + x489*x54;
    const double x504 = x40*x480;
    const double x505 = x38*x488 - x504;
    const double x506 = dq[3]*x474;
    const double x507 = x40*x485;
    const double x508 = -x506 - x507;
    const double x509 = -x483;
    const double x510 = x509*x56;
    const double x511 = x474*x56;
    const double x512 = x412 + x511;
    const double x513 = -x512;
    const double x514 = dq[4]*x513;
    const double x515 = dq[3]*x470;
    const double x516 = x38*x485;
    const double x517 = x515 + x516;
    const double x518 = x517*x54;
    const double x519 = -x510 + x514 + x518;
    const double x520 = dq[5] + x512;
    const double x521 = x496*x90 + x497*x520;
    const double x522 = -x104*x519 + x503*x74 + x505*x71 + ((4.0/125.0))*x508*x74 - x521;
    const double x523 = p[9]*x522;
    const double x524 = x499*x90 - x500*x520;
    const double x525 = p[9]*(-x104*x508 - x109*x519 - x503*x71 + x505*x74 - x524);
    const double x526 = p[8]*x503 + x523*x74 - x525*x71;
    const double x527 = -p[7]*(-x469 - x476) + x502*x54 + x526*x56;
    const double x528 = x466 + x527;
    const double x529 = -x433*x462;
    const double x530 = x431*x454 + x432*x454 + x436 + x478 + x529;
    const double x531 = p[6]*x530;
    const double x532 = x391*x472 + ((19.0/1000.0))*x515;
    const double x533 = p[7]*(x38*x488 - x504 + ((19.0/1000.0))*x516 + x532);
    const double x534 = p[8]*x505 + x523*x71 + x525*x74 + x533;
    const double x535 = -x391*x475 + ((19.0/1000.0))*x506;
    const double x536 = p[7]*(x489 + ((19.0/1000.0))*x507 + x535);
    const double x537 = -x502*x56 + x526*x54 + x536;
    const double x538 = x38*x537 - x40*x534;
    const double x539 = x531 + x538;
    const double x540 = x10*x528 + x11*x539;
    const double x541 = x126 - x447 + (17.0/250.0);
    const double x542 = p[5]*(-x447*x454 - x450 - x454*x541);
    const double x543 = x10*x539 - x11*x528;
    const double x544 = x313*x314;
    const double x545 = ((539.0/1000.0))*dq[1];
    const double x546 = x545 + (-539.0/1000.0);
    const double x547 = x313*x318;
    const double x548 = p[5]*(dq[0]*x1*x317 - x318*x449 - x379 - (3.0/500.0)*x544 - (17.0/250.0)*x547);
    const double x549 = -(69.0/5000.0)*x372;
    const double x550 = ((3.0/20000.0))*x388*x74 - (3.0/20000.0)*x399;
    const double x551 = x397*x550;
    const double x552 = -(1.0/2500.0)*x353;
    const double x553 = x246 + x552;
    const double x554 = ((1.0/2500.0))*x355 + x553;
    const double x555 = ((3.0/20000.0))*x389 + ((3.0/20000.0))*x396;
    const double x556 = -(3.0/10000.0)*x392;
    const double x557 = ((3.0/10000.0))*x394 + x556;
    const double x558 = x243*x395 - x388*x557 + x395*x554 - x400*x555 + x551;
    const double x559 = -x242*x410 - x244*x419 - x558;
    const double x560 = x54*x559;
    const double x561 = x256 + ((1.0/25000.0))*x412;
    const double x562 = ((1.0/25000.0))*x413 + x561;
    const double x563 = x255*x400 + x400*x562 - x422*x550;
    const double x564 = x258*x409 + x260*x421 - (4.0/125.0)*x427 + x563;
    const double x565 = x255*x397 + x397*x562 - x422*x555;
    const double x566 = ((4.0/125.0))*p[9]*x424 - x258*x421 + ((3.0/20000.0))*x409*x74 - x565;
    const double x567 = ((3.0/10000.0))*x412;
    const double x568 = -(3.0/10000.0)*x413 - x567;
    const double x569 = -x388*x568 + x415*x554 + ((3.0/10000.0))*x416;
    const double x570 = -(3.0/10000.0)*x411 + ((3.0/10000.0))*x420 + x564*x74 - x566*x71 + x569;
    const double x571 = x56*x570;
    const double x572 = x38*x440 + x40*x443;
    const double x573 = ((9.0/5000.0))*x359;
    const double x574 = ((9.0/5000.0))*x358 + x573;
    const double x575 = x354*x574;
    const double x576 = -(33.0/500.0)*x339 - (33.0/500.0)*x340;
    const double x577 = ((9.0/5000.0))*x353;
    const double x578 = ((9.0/5000.0))*x330*x38 - x577;
    const double x579 = x360*x578;
    const double x580 = x235 + (-33.0/500.0);
    const double x581 = x330*x576 - x341*x580 + x575 - x579;
    const double x582 = -p[3]*x572 + ((69.0/5000.0))*x370 + ((69.0/5000.0))*x371 + ((7.0/500.0))*x437 + x549 + x560 + x571 + x581;
    const double x583 = -(33.0/500.0)*dq[2]*x337;
    const double x584 = ((13.0/10000.0))*x332;
    const double x585 = x268 + ((13.0/10000.0))*x331 - x584;
    const double x586 = x415*x557;
    const double x587 = x360*x585 - x391*x574 - x395*x568 + ((11.0/5000.0))*x407 + x586;
    const double x588 = -(11.0/5000.0)*x408 - (19.0/1000.0)*x442 + x564*x71 + x566*x74 - x587;
    const double x589 = x354*x585 - x391*x578 + ((9.0/5000.0))*x417;
    const double x590 = ((9.0/5000.0))*x418 + ((19.0/1000.0))*x439 + x54*x570 - x559*x56 + x589;
    const double x591 = x24*x337;
    const double x592 = x380 + x591;
    const double x593 = -x341*x433;
    const double x594 = x335*x337 + x593;
    const double x595 = p[6]*(((7.0/100.0))*dq[0]*x1*x10*x313 - (7.0/100.0)*x375 - x382 - x592 - x594);
    const double x596 = -(1.0/80.0)*x331 + ((1.0/80.0))*x332;
    const double x597 = x330*x596 - x337*x580;
    const double x598 = -p[4]*x572 + ((33.0/500.0))*dq[0]*x0*x11*x313 - (7.0/500.0)*x347 - (33.0/500.0)*x376 + x38*x590 - x40*x588 - x583 - (7.0/100.0)*x595 - x597;
    const double x599 = x314*x454;
    const double x600 = x545 + (539.0/1000.0);
    const double x601 = x318*x454;
    const double x602 = p[5]*(dq[0]*x1*x455 - x318*x541 - x379 - (3.0/500.0)*x599 - (17.0/250.0)*x601);
    const double x603 = ((3.0/20000.0))*x491*x74 - (3.0/20000.0)*x498;
    const double x604 = ((1.0/2500.0))*x471 + x553;
    const double x605 = ((3.0/20000.0))*x492 + ((3.0/20000.0))*x495;
    const double x606 = ((3.0/10000.0))*x493 + x556;
    const double x607 = x243*x494 - x491*x606 + x494*x604 + x496*x603 - x499*x605;
    const double x608 = -x242*x509 - x244*x517 - x607;
    const double x609 = x54*x608;
    const double x610 = ((1.0/25000.0))*x511 + x561;
    const double x611 = x255*x499 + x499*x610 - x520*x603;
    const double x612 = x258*x508 + x260*x519 - (4.0/125.0)*x525 + x611;
    const double x613 = x255*x496 + x496*x610 - x520*x605;
    const double x614 = ((4.0/125.0))*p[9]*x522 - x258*x519 + ((3.0/20000.0))*x508*x74 - x613;
    const double x615 = -(3.0/10000.0)*x511 - x567;
    const double x616 = -x491*x615 + x513*x604 + ((3.0/10000.0))*x514;
    const double x617 = -(3.0/10000.0)*x510 + ((3.0/10000.0))*x518 + x612*x74 - x614*x71 + x616;
    const double x618 = x56*x617;
    const double x619 = x38*x534 + x40*x537;
    const double x620 = ((9.0/5000.0))*x473 + x573;
    const double x621 = x470*x620;
    const double x622 = ((9.0/5000.0))*x38*x462 - x577;
    const double x623 = x474*x622;
    const double x624 = x235 + (33.0/500.0);
    const double x625 = -x341*x624 + x462*x576 + x621 - x623;
    const double x626 = -p[3]*x619 + ((69.0/5000.0))*x481 + ((69.0/5000.0))*x482 + ((7.0/500.0))*x531 + x549 + x609 + x618 + x625;
    const double x627 = x513*x606;
    const double x628 = -x391*x620 + x474*x585 - x494*x615 + ((11.0/5000.0))*x506 + x627;
    const double x629 = -(11.0/5000.0)*x507 - (19.0/1000.0)*x536 + x612*x71 + x614*x74 - x628;
    const double x630 = -x391*x622 + x470*x585 + ((9.0/5000.0))*x515;
    const double x631 = ((9.0/5000.0))*x516 + ((19.0/1000.0))*x533 + x54*x617 - x56*x608 + x630;
    const double x632 = x337*x463 + x593;
    const double x633 = p[6]*(((7.0/100.0))*dq[0]*x1*x10*x454 - (7.0/100.0)*x465 - x487 - x592 - x632);
    const double x634 = -x337*x624 + x462*x596;
    const double x635 = -p[4]*x619 + ((33.0/500.0))*dq[0]*x0*x11*x454 + x38*x631 - x40*x629 - (7.0/500.0)*x466 - (33.0/500.0)*x484 - x583 - (7.0/100.0)*x633 - x634;
    const double x636 = -(1.0/4.0)*p[3]*x527 - (1.0/4.0)*p[4]*x538 - (7.0/400.0)*p[6]*x530 + x305*x429 + x306*x588 + x307*x590 + x308*x444 - (1.0/4.0)*x38*x629 - (1.0/4.0)*x40*x631 + ((7.0/400.0))*x437;
    const double x637 = ((1.0/4.0))*x579;
    const double x638 = ((1.0/4.0))*x621;
    const double x639 = -(1.0/4.0)*x395*x568 + ((1.0/10000.0))*x407 + ((1.0/4.0))*x494*x615 - (1.0/10000.0)*x506 + ((1.0/4.0))*x586 - (1.0/4.0)*x627;
    const double x640 = -(1.0/100000.0)*dq[4]*x494 + x311*x395 - (1.0/4.0)*x400*x555 - (1.0/4.0)*x496*x603 + ((1.0/4.0))*x499*x605 + ((1.0/4.0))*x551;
    const double x641 = -dq[1]*x315 + dq[1]*x316 + x320;
    const double x642 = p[5]*x641;
    const double x643 = dq[2] - 1.0;
    const double x644 = x337*x643;
    const double x645 = x29 + x326;
    const double x646 = p[1]*dq[0]*dq[1]*x0 - dq[1]*x645 - x324;
    const double x647 = x11*x646;
    const double x648 = -(7.0/500.0)*dq[0]*dq[1]*x1*x10 + dq[1]*x333 + x647;
    const double x649 = x345 + x648;
    const double x650 = p[6]*(-x336 - (7.0/500.0)*x644 - x649);
    const double x651 = -x647;
    const double x652 = x351 + x651;
    const double x653 = -x652;
    const double x654 = x10*x646;
    const double x655 = x368 + x654;
    const double x656 = x341*x643;
    const double x657 = dq[1]*x340;
    const double x658 = dq[1]*x339;
    const double x659 = x657 + x658;
    const double x660 = -x656 + x659;
    const double x661 = -dq[1]*x331 + dq[1]*x332;
    const double x662 = x644 + x661;
    const double x663 = x29*x318 + x318*x645;
    const double x664 = -p[3]*x660 - p[4]*x662 - x381 - x663;
    const double x665 = x38*x655 + x40*x664;
    const double x666 = x54*x653 + x56*x665;
    const double x667 = -p[8]*x666 - p[9]*(x402 + x666);
    const double x668 = x54*x665 - x56*x653;
    const double x669 = x40*x655;
    const double x670 = x38*x664 - x669;
    const double x671 = x40*x662;
    const double x672 = -x407 - x671;
    const double x673 = -x660;
    const double x674 = x56*x673;
    const double x675 = x38*x662;
    const double x676 = x417 + x675;
    const double x677 = x54*x676;
    const double x678 = x416 - x674 + x677;
    const double x679 = -x104*x678 - x423 + x668*x74 + x670*x71 + ((4.0/125.0))*x672*x74;
    const double x680 = p[9]*x679;
    const double x681 = p[9]*(-x104*x672 - x109*x678 - x426 - x668*x71 + x670*x74);
    const double x682 = p[8]*x668 + x680*x74 - x681*x71;
    const double x683 = -p[7]*(-x363 - x652) + x54*x667 + x56*x682;
    const double x684 = x650 + x683;
    const double x685 = dq[1]*x431 + dq[1]*x432 + x654;
    const double x686 = x435 + x685;
    const double x687 = p[6]*(x434 - (7.0/500.0)*x656 + x686);
    const double x688 = p[7]*(x38*x664 + x438 - x669 + ((19.0/1000.0))*x675);
    const double x689 = p[8]*x670 + x680*x71 + x681*x74 + x688;
    const double x690 = p[7]*(x441 + x665 + ((19.0/1000.0))*x671);
    const double x691 = x54*x682 - x56*x667 + x690;
    const double x692 = x38*x691 - x40*x689;
    const double x693 = x687 + x692;
    const double x694 = x10*x684 + x11*x693;
    const double x695 = -x448;
    const double x696 = p[5]*(-dq[1]*x447 - dq[1]*x695 - x450);
    const double x697 = x10*x693 - x11*x684;
    const double x698 = dq[2] + 1.0;
    const double x699 = x337*x698;
    const double x700 = p[6]*(-x464 - x649 - (7.0/500.0)*x699);
    const double x701 = x468 + x651;
    const double x702 = -x701;
    const double x703 = x479 + x654;
    const double x704 = x341*x698;
    const double x705 = x659 - x704;
    const double x706 = x661 + x699;
    const double x707 = -p[3]*x705 - p[4]*x706 - x486 - x663;
    const double x708 = x38*x703 + x40*x707;
    const double x709 = x54*x702 + x56*x708;
    const double x710 = -p[8]*x709 - p[9]*(x501 + x709);
    const double x711 = x54*x708 - x56*x702;
    const double x712 = x40*x703;
    const double x713 = x38*x707 - x712;
    const double x714 = x40*x706;
    const double x715 = -x506 - x714;
    const double x716 = -x705;
    const double x717 = x56*x716;
    const double x718 = x38*x706;
    const double x719 = x515 + x718;
    const double x720 = x54*x719;
    const double x721 = x514 - x717 + x720;
    const double x722 = -x104*x721 - x521 + x71*x713 + x711*x74 + ((4.0/125.0))*x715*x74;
    const double x723 = p[9]*x722;
    const double x724 = p[9]*(-x104*x715 - x109*x721 - x524 - x71*x711 + x713*x74);
    const double x725 = p[8]*x711 - x71*x724 + x723*x74;
    const double x726 = -p[7]*(-x476 - x701) + x54*x710 + x56*x725;
    const double x727 = x700 + x726;
    const double x728 = x529 + x686 - (7.0/500.0)*x704;
    const double x729 = p[6]*x728;
    const double x730 = p[7]*(x38*x707 + x532 - x712 + ((19.0/1000.0))*x718);
    const double x731 = p[8]*x713 + x71*x723 + x724*x74 + x730;
    const double x732 = p[7]*(x535 + x708 + ((19.0/1000.0))*x714);
    const double x733 = x54*x725 - x56*x710 + x732;
    const double x734 = x38*x733 - x40*x731;
    const double x735 = x729 + x734;
    const double x736 = x10*x727 + x11*x735;
    const double x737 = x10*x735 - x11*x727;
    const double x738 = -x242*x673 - x244*x676 - x558;
    const double x739 = x258*x672 + x260*x678 + x563 - (4.0/125.0)*x681;
    const double x740 = ((4.0/125.0))*p[9]*x679 - x258*x678 - x565 + ((3.0/20000.0))*x672*x74;
    const double x741 = x569 - (3.0/10000.0)*x674 + ((3.0/10000.0))*x677 - x71*x740 + x739*x74;
    const double x742 = x38*x689 + x40*x691;
    const double x743 = ((69.0/5000.0))*x657 + ((69.0/5000.0))*x658;
    const double x744 = -p[3]*x742 + x54*x738 + x56*x741 + x581 - (69.0/5000.0)*x656 + ((7.0/500.0))*x687 + x743;
    const double x745 = -x587 - (11.0/5000.0)*x671 - (19.0/1000.0)*x690 + x71*x739 + x74*x740;
    const double x746 = x54*x741 - x56*x738 + x589 + ((9.0/5000.0))*x675 + ((19.0/1000.0))*x688;
    const double x747 = x380 + x663;
    const double x748 = -(7.0/100.0)*dq[0]*dq[1]*x1*x10 + x23*x332 + x747;
    const double x749 = p[6]*(-x594 - (7.0/100.0)*x644 - x748);
    const double x750 = -(33.0/500.0)*dq[0]*dq[1]*x0*x11 + x234*x331;
    const double x751 = -p[4]*x742 + ((33.0/500.0))*x337*x643 + x38*x746 - x40*x745 - x597 - (7.0/500.0)*x650 - (7.0/100.0)*x749 - x750;
    const double x752 = dq[0]*x1*x316 - x126*x318 - x314*x4 - x318*x695 - x379;
    const double x753 = -(2.0/125.0)*p[5]*x641 - (3.0/500.0)*p[5]*x752 + x231*x314;
    const double x754 = -x242*x716 - x244*x719 - x607;
    const double x755 = x54*x754;
    const double x756 = x258*x715 + x260*x721 + x611 - (4.0/125.0)*x724;
    const double x757 = ((4.0/125.0))*p[9]*x722 - x258*x721 - x613 + ((3.0/20000.0))*x715*x74;
    const double x758 = x616 - x71*x757 - (3.0/10000.0)*x717 + ((3.0/10000.0))*x720 + x74*x756;
    const double x759 = x56*x758;
    const double x760 = x38*x731 + x40*x733;
    const double x761 = -p[3]*x760 + x625 - (69.0/5000.0)*x704 + ((7.0/500.0))*x729 + x743 + x755 + x759;
    const double x762 = -x628 + x71*x756 - (11.0/5000.0)*x714 - (19.0/1000.0)*x732 + x74*x757;
    const double x763 = x54*x758 - x56*x754 + x630 + ((9.0/5000.0))*x718 + ((19.0/1000.0))*x730;
    const double x764 = p[6]*(-x632 - (7.0/100.0)*x699 - x748);
    const double x765 = -p[4]*x760 + ((33.0/500.0))*x337*x698 + x38*x763 - x40*x762 - x634 - (7.0/500.0)*x700 - x750 - (7.0/100.0)*x764;
    const double x766 = -(17.0/250.0)*p[5]*x752 + x302*x318 - (2.0/125.0)*x696;
    const double x767 = -(1.0/4.0)*p[3]*x726 - (1.0/4.0)*p[4]*x734 - (7.0/400.0)*p[6]*x728 + x305*x683 + x306*x745 + x307*x746 + x308*x692 - (1.0/4.0)*x38*x762 - (1.0/4.0)*x40*x763 + ((7.0/400.0))*x687;
    const double x768 = p[6]*(x22*x334 - x346 - x648);
    const double x769 = x386 + x39;
    const double x770 = ((19.0/1000.0))*x341*x40 - x43;
    const double x771 = x359 + x45;
    const double x772 = x361 + x48;
    const double x773 = x350 + x51 + x651;
    const double x774 = -p[7]*(-x769*x770 + x771*x772 - x773);
    const double x775 = -x773;
    const double x776 = x367 + x57 + x654;
    const double x777 = x373 + x659;
    const double x778 = x338 + x661;
    const double x779 = p[3]*x22*x341 - p[3]*x777 - p[4]*x778 - x337*x65 - x747;
    const double x780 = x38*x776 + x40*x779;
    const double x781 = x54*x775 + x56*x780;
    const double x782 = -p[8]*x781;
    const double x783 = dq[4] + x769;
    const double x784 = x71*x783;
    const double x785 = dq[3] - x337 - 1.0;
    const double x786 = x56*x785;
    const double x787 = x54*x771;
    const double x788 = -x786 + x787;
    const double x789 = x74*x788;
    const double x790 = x784 + x789;
    const double x791 = ((4.0/125.0))*x784;
    const double x792 = -(4.0/125.0)*x789 - x791;
    const double x793 = -x74*x783;
    const double x794 = x71*x788;
    const double x795 = -x793 - x794;
    const double x796 = -(4.0/125.0)*x74*x783;
    const double x797 = -(4.0/125.0)*x794 - x796;
    const double x798 = -p[9]*(x781 + x790*x792 - x795*x797) + x782;
    const double x799 = x54*x780 - x56*x775;
    const double x800 = p[8]*x799;
    const double x801 = x54*x785;
    const double x802 = x56*x771;
    const double x803 = x801 + x802;
    const double x804 = dq[5] + x803;
    const double x805 = dq[3] - 1.0;
    const double x806 = x771*x805;
    const double x807 = x40*x778;
    const double x808 = -x806 - x807;
    const double x809 = -x777;
    const double x810 = x56*x809;
    const double x811 = -x810;
    const double x812 = -x803;
    const double x813 = dq[4]*x812;
    const double x814 = x769*x805;
    const double x815 = x38*x778;
    const double x816 = x814 + x815;
    const double x817 = x54*x816;
    const double x818 = x811 + x813 + x817;
    const double x819 = x40*x776;
    const double x820 = x38*x779 - x819;
    const double x821 = -x71*x820 - x74*x799;
    const double x822 = -x104*x818 + ((4.0/125.0))*x74*x808 - x790*x90 - x792*x804 - x821;
    const double x823 = p[9]*x822;
    const double x824 = x71*x799 - x74*x820;
    const double x825 = p[9]*(-x104*x808 - x109*x818 - x795*x90 + x797*x804 - x824);
    const double x826 = -x71*x825 + x74*x823 + x800;
    const double x827 = x54*x798 + x56*x826 + x774;
    const double x828 = x768 + x827;
    const double x829 = p[6]*(-x22*x433 + x436 + x685);
    const double x830 = p[8]*x820;
    const double x831 = x38*x779 + ((19.0/1000.0))*x815 - x819;
    const double x832 = p[7]*(x770*x785 + ((19.0/1000.0))*x814 + x831);
    const double x833 = x71*x823 + x74*x825 + x830 + x832;
    const double x834 = x780 + ((19.0/1000.0))*x807;
    const double x835 = p[7]*(-x772*x785 + ((19.0/1000.0))*x806 + x834);
    const double x836 = x54*x826 - x56*x798 + x835;
    const double x837 = x38*x836 - x40*x833;
    const double x838 = x829 + x837;
    const double x839 = x10*x828 + x11*x838;
    const double x840 = x10*x838 - x11*x828;
    const double x841 = dq[3] + 1.0;
    const double x842 = x390 + x841;
    const double x843 = x56*x842;
    const double x844 = x787 - x843;
    const double x845 = x74*x844;
    const double x846 = x784 + x845;
    const double x847 = -x791 - (4.0/125.0)*x845;
    const double x848 = x71*x844;
    const double x849 = -x793 - x848;
    const double x850 = -x796 - (4.0/125.0)*x848;
    const double x851 = -p[9]*(x781 + x846*x847 - x849*x850) + x782;
    const double x852 = x54*x842;
    const double x853 = x802 + x852;
    const double x854 = dq[5] + x853;
    const double x855 = x771*x841;
    const double x856 = -x807 - x855;
    const double x857 = -x853;
    const double x858 = dq[4]*x857;
    const double x859 = x769*x841;
    const double x860 = x815 + x859;
    const double x861 = x54*x860;
    const double x862 = x811 + x858 + x861;
    const double x863 = -x104*x862 + ((4.0/125.0))*x74*x856 - x821 - x846*x90 - x847*x854;
    const double x864 = p[9]*x863;
    const double x865 = p[9]*(-x104*x856 - x109*x862 - x824 - x849*x90 + x850*x854);
    const double x866 = -x71*x865 + x74*x864 + x800;
    const double x867 = x54*x851 + x56*x866 + x774;
    const double x868 = x768 + x867;
    const double x869 = p[7]*(x770*x842 + x831 + ((19.0/1000.0))*x859);
    const double x870 = x71*x864 + x74*x865 + x830 + x869;
    const double x871 = p[7]*(-x772*x842 + x834 + ((19.0/1000.0))*x855);
    const double x872 = x54*x866 - x56*x851 + x871;
    const double x873 = x38*x872 - x40*x870;
    const double x874 = x829 + x873;
    const double x875 = x10*x868 + x11*x874;
    const double x876 = x10*x874 - x11*x868;
    const double x877 = x242*x809;
    const double x878 = ((3.0/10000.0))*x787;
    const double x879 = -(3.0/10000.0)*x786 + x878;
    const double x880 = x247 + x552;
    const double x881 = -(3.0/20000.0)*x74*x783;
    const double x882 = -(3.0/20000.0)*x794 - x881;
    const double x883 = x790*x882;
    const double x884 = ((3.0/20000.0))*x784;
    const double x885 = ((3.0/20000.0))*x789 + x884;
    const double x886 = -x243*x788 - x244*x816 + x783*x879 - x788*x880 + x795*x885 - x877 - x883;
    const double x887 = x54*x886;
    const double x888 = -(3.0/10000.0)*x810;
    const double x889 = ((3.0/10000.0))*x802;
    const double x890 = -(3.0/10000.0)*x801 - x889;
    const double x891 = ((1.0/25000.0))*x802;
    const double x892 = x256 + x891;
    const double x893 = ((1.0/25000.0))*x801 + x892;
    const double x894 = ((4.0/125.0))*p[9]*x822 - x255*x790 - x258*x818 + ((3.0/20000.0))*x74*x808 - x790*x893 + x804*x885;
    const double x895 = x255*x795 + x258*x808 + x260*x818 + x795*x893 - x804*x882 - (4.0/125.0)*x825;
    const double x896 = -x71*x894 + x74*x895 - x783*x890 + x812*x880 + ((3.0/10000.0))*x813 + ((3.0/10000.0))*x817 + x888;
    const double x897 = x56*x896;
    const double x898 = x38*x833 + x40*x836;
    const double x899 = x236 + x573;
    const double x900 = x239 - x577;
    const double x901 = x22*x576 - x235*x341 + x549 + x743 + x769*x899 - x771*x900 + ((7.0/500.0))*x829;
    const double x902 = -p[3]*x898 + x887 + x897 + x901;
    const double x903 = ((11.0/5000.0))*x807;
    const double x904 = ((13.0/10000.0))*dq[0]*x1*x10 + ((13.0/10000.0))*dq[3] - x584 + (-13.0/10000.0);
    const double x905 = x812*x879;
    const double x906 = x71*x895 + x74*x894 - x771*x904 + x785*x899 + x788*x890 - (11.0/5000.0)*x806 - (19.0/1000.0)*x835 - x903 - x905;
    const double x907 = ((9.0/5000.0))*x815;
    const double x908 = x54*x896 - x56*x886 + x769*x904 - x785*x900 + ((9.0/5000.0))*x814 + ((19.0/1000.0))*x832 + x907;
    const double x909 = p[6]*(-x334*x337 - x591 - x593 - x748);
    const double x910 = x22*x596 - x235*x337 + x583 + x750 + ((7.0/500.0))*x768 + ((7.0/100.0))*x909;
    const double x911 = -p[4]*x898 + x38*x908 - x40*x906 - x910;
    const double x912 = -(3.0/10000.0)*x843 + x878;
    const double x913 = -(3.0/20000.0)*x848 - x881;
    const double x914 = ((3.0/20000.0))*x845 + x884;
    const double x915 = -x243*x844 - x244*x860 + x783*x912 - x844*x880 - x846*x913 + x849*x914 - x877;
    const double x916 = x54*x915;
    const double x917 = -(3.0/10000.0)*x852 - x889;
    const double x918 = ((1.0/25000.0))*x852 + x892;
    const double x919 = ((4.0/125.0))*p[9]*x863 - x255*x846 - x258*x862 + ((3.0/20000.0))*x74*x856 - x846*x918 + x854*x914;
    const double x920 = x255*x849 + x258*x856 + x260*x862 + x849*x918 - x854*x913 - (4.0/125.0)*x865;
    const double x921 = -x71*x919 + x74*x920 - x783*x917 + x857*x880 + ((3.0/10000.0))*x858 + ((3.0/10000.0))*x861 + x888;
    const double x922 = x56*x921;
    const double x923 = x38*x870 + x40*x872;
    const double x924 = -p[3]*x923 + x901 + x916 + x922;
    const double x925 = x585 + (13.0/10000.0);
    const double x926 = x857*x912;
    const double x927 = x71*x920 + x74*x919 - x771*x925 + x842*x899 + x844*x917 - (11.0/5000.0)*x855 - (19.0/1000.0)*x871 - x903 - x926;
    const double x928 = x54*x921 - x56*x915 + x769*x925 - x842*x900 + ((9.0/5000.0))*x859 + ((19.0/1000.0))*x869 + x907;
    const double x929 = -p[4]*x923 + x38*x928 - x40*x927 - x910;
    const double x930 = -(1.0/4.0)*p[3]*x867 - (1.0/4.0)*p[4]*x873 + x305*x827 + x306*x906 + x307*x908 + x308*x837 - (1.0/4.0)*x38*x927 - (1.0/4.0)*x40*x928;
    const double x931 = dq[4] - 1.0;
    const double x932 = x769 + x931;
    const double x933 = x71*x932;
    const double x934 = x393 + x787;
    const double x935 = x74*x934;
    const double x936 = x933 + x935;
    const double x937 = ((4.0/125.0))*x935;
    const double x938 = -(4.0/125.0)*x933 - x937;
    const double x939 = x71*x934;
    const double x940 = x74*x932 - x939;
    const double x941 = ((4.0/125.0))*x939;
    const double x942 = ((4.0/125.0))*x74*x932 - x941;
    const double x943 = -p[9]*(x781 + x936*x938 - x940*x942) + x782;
    const double x944 = x412 + x802;
    const double x945 = dq[5] + x944;
    const double x946 = -x944;
    const double x947 = x931*x946;
    const double x948 = dq[3]*x769;
    const double x949 = x815 + x948;
    const double x950 = x54*x949;
    const double x951 = x811 + x950;
    const double x952 = x947 + x951;
    const double x953 = dq[3]*x771;
    const double x954 = -x807 - x953;
    const double x955 = -(4.0/125.0)*x74*x954 + x821;
    const double x956 = -x104*x952 - x90*x936 - x938*x945 - x955;
    const double x957 = p[9]*x956;
    const double x958 = x104*x954 + x824;
    const double x959 = p[9]*(-x109*x952 - x90*x940 + x942*x945 - x958);
    const double x960 = -x71*x959 + x74*x957 + x800;
    const double x961 = x54*x943 + x56*x960 + x774;
    const double x962 = x768 + x961;
    const double x963 = p[7]*(x391*x770 + x831 + ((19.0/1000.0))*x948);
    const double x964 = x830 + x963;
    const double x965 = x71*x957 + x74*x959 + x964;
    const double x966 = p[7]*(-x391*x772 + x834 + ((19.0/1000.0))*x953);
    const double x967 = x54*x960 - x56*x943 + x966;
    const double x968 = x38*x967 - x40*x965;
    const double x969 = x829 + x968;
    const double x970 = x10*x962 + x11*x969;
    const double x971 = x10*x969 - x11*x962;
    const double x972 = dq[4] + 1.0;
    const double x973 = x769 + x972;
    const double x974 = x71*x973;
    const double x975 = x935 + x974;
    const double x976 = -x937 - (4.0/125.0)*x974;
    const double x977 = x74*x973 - x939;
    const double x978 = ((4.0/125.0))*x74*x973 - x941;
    const double x979 = -p[9]*(x781 + x975*x976 - x977*x978) + x782;
    const double x980 = x946*x972;
    const double x981 = x951 + x980;
    const double x982 = -x104*x981 - x90*x975 - x945*x976 - x955;
    const double x983 = p[9]*x982;
    const double x984 = p[9]*(-x109*x981 - x90*x977 + x945*x978 - x958);
    const double x985 = -x71*x984 + x74*x983 + x800;
    const double x986 = x54*x979 + x56*x985 + x774;
    const double x987 = x768 + x986;
    const double x988 = x71*x983 + x74*x984 + x964;
    const double x989 = x54*x985 - x56*x979 + x966;
    const double x990 = x38*x989 - x40*x988;
    const double x991 = x829 + x990;
    const double x992 = x10*x987 + x11*x991;
    const double x993 = x10*x991 - x11*x987;
    const double x994 = x880 + (-1.0/2500.0);
    const double x995 = ((3.0/20000.0))*x939;
    const double x996 = ((3.0/20000.0))*x74*x932 - x995;
    const double x997 = x936*x996;
    const double x998 = ((3.0/20000.0))*x935;
    const double x999 = ((3.0/20000.0))*x933 + x998;
    const double x1000 = x556 + x878;
    const double x1001 = ((17.0/50000.0))*x934;
    const double x1002 = x244*x949 + x877;
    const double x1003 = x1000*x932 - x1001*x931 - x1002 - x934*x994 + x940*x999 - x997;
    const double x1004 = x1003*x54;
    const double x1005 = x258*x954;
    const double x1006 = x561 + x891;
    const double x1007 = x1005 + x1006*x940 + x255*x940 + x260*x952 - x945*x996 - (4.0/125.0)*x959;
    const double x1008 = -x567 - x889;
    const double x1009 = -(3.0/20000.0)*x74*x954;
    const double x1010 = ((4.0/125.0))*p[9]*x956 - x1006*x936 - x1009 - x255*x936 - x258*x952 + x945*x999;
    const double x1011 = x888 + ((3.0/10000.0))*x950;
    const double x1012 = x1007*x74 - x1008*x932 - x1010*x71 + x1011 + x946*x994 + ((3.0/10000.0))*x947;
    const double x1013 = x1012*x56;
    const double x1014 = x38*x965 + x40*x967;
    const double x1015 = -p[3]*x1014 + x1004 + x1013 + x901;
    const double x1016 = x1000*x946 - x1008*x934 - x391*x899 + x585*x771 + x903 + ((11.0/5000.0))*x953 + ((19.0/1000.0))*x966;
    const double x1017 = x1007*x71 + x1010*x74 - x1016;
    const double x1018 = -x391*x900 + x585*x769 + x907 + ((9.0/5000.0))*x948 + ((19.0/1000.0))*x963;
    const double x1019 = -x1003*x56 + x1012*x54 + x1018;
    const double x1020 = -p[4]*x1014 - x1017*x40 + x1019*x38 - x910;
    const double x1021 = x880 + (1.0/2500.0);
    const double x1022 = ((3.0/20000.0))*x74*x973 - x995;
    const double x1023 = ((3.0/20000.0))*x974 + x998;
    const double x1024 = x1000*x973 - x1001*x972 - x1002 - x1021*x934 - x1022*x975 + x1023*x977;
    const double x1025 = x1024*x54;
    const double x1026 = x1005 + x1006*x977 - x1022*x945 + x255*x977 + x260*x981 - (4.0/125.0)*x984;
    const double x1027 = ((4.0/125.0))*p[9]*x982 - x1006*x975 - x1009 + x1023*x945 - x255*x975 - x258*x981;
    const double x1028 = -x1008*x973 + x1011 + x1021*x946 + x1026*x74 - x1027*x71 + ((3.0/10000.0))*x980;
    const double x1029 = x1028*x56;
    const double x1030 = x38*x988 + x40*x989;
    const double x1031 = -p[3]*x1030 + x1025 + x1029 + x901;
    const double x1032 = -x1016 + x1026*x71 + x1027*x74;
    const double x1033 = x1018 - x1024*x56 + x1028*x54;
    const double x1034 = -p[4]*x1030 - x1032*x40 + x1033*x38 - x910;
    const double x1035 = -(1.0/4.0)*p[3]*x986 - (1.0/4.0)*p[4]*x990 + x1017*x306 + x1019*x307 - (1.0/4.0)*x1032*x38 - (1.0/4.0)*x1033*x40 + x305*x961 + x308*x968;
    const double x1036 = dq[5] - 1.0;
    const double x1037 = x1036 + x944;
    const double x1038 = -x791 - x937;
    const double x1039 = x784 + x935;
    const double x1040 = ((4.0/125.0))*x1036;
    const double x1041 = dq[4]*x946;
    const double x1042 = x1041 + x951;
    const double x1043 = x104*x1042 + x955;
    const double x1044 = p[9]*(-x1037*x1038 - x1039*x1040 - x1043);
    const double x1045 = -x796 - x941;
    const double x1046 = -x793 - x939;
    const double x1047 = x1042*x109 + x958;
    const double x1048 = p[9]*(x1037*x1045 - x1040*x1046 - x1047);
    const double x1049 = x1044*x74 - x1048*x71 + x800;
    const double x1050 = -p[9]*(x1038*x1039 - x1045*x1046 + x781) + x782;
    const double x1051 = x1050*x54 + x774;
    const double x1052 = x1049*x56 + x1051;
    const double x1053 = x1052 + x768;
    const double x1054 = x1044*x71 + x1048*x74 + x964;
    const double x1055 = -x1050*x56 + x966;
    const double x1056 = x1049*x54 + x1055;
    const double x1057 = -x1054*x40 + x1056*x38;
    const double x1058 = x1057 + x829;
    const double x1059 = x10*x1053 + x1058*x11;
    const double x1060 = x10*x1058 - x1053*x11;
    const double x1061 = dq[5] + 1.0;
    const double x1062 = x1061 + x944;
    const double x1063 = ((4.0/125.0))*x1061;
    const double x1064 = p[9]*(-x1038*x1062 - x1039*x1063 - x1043);
    const double x1065 = p[9]*(x1045*x1062 - x1046*x1063 - x1047);
    const double x1066 = x1064*x74 - x1065*x71 + x800;
    const double x1067 = x1051 + x1066*x56;
    const double x1068 = x1067 + x768;
    const double x1069 = x1064*x71 + x1065*x74 + x964;
    const double x1070 = x1055 + x1066*x54;
    const double x1071 = -x1069*x40 + x1070*x38;
    const double x1072 = x1071 + x829;
    const double x1073 = x10*x1068 + x1072*x11;
    const double x1074 = x10*x1072 - x1068*x11;
    const double x1075 = x1006 + (-1.0/25000.0);
    const double x1076 = -x881 - x995;
    const double x1077 = ((3.0/20000.0))*x1036;
    const double x1078 = x1005 + x1042*x260;
    const double x1079 = -x1037*x1076 + x1046*x1075 + x1046*x1077 - (4.0/125.0)*x1048 + x1078;
    const double x1080 = x884 + x998;
    const double x1081 = -x1042*x258 + x260*x954;
    const double x1082 = x1037*x1080 - x1039*x1075 - x1039*x1077 + ((4.0/125.0))*x1044 + x1081;
    const double x1083 = -x1008*x783 + x1011 + ((3.0/10000.0))*x1041 + x880*x946;
    const double x1084 = x1079*x74 - x1082*x71 + x1083;
    const double x1085 = x1084*x56;
    const double x1086 = x1054*x38 + x1056*x40;
    const double x1087 = x1000*x783 - x1002 - x1039*x1076 + x1046*x1080 - x243*x934 - x880*x934;
    const double x1088 = x1087*x54 + x901;
    const double x1089 = -p[3]*x1086 + x1085 + x1088;
    const double x1090 = -x1016 + x1079*x71 + x1082*x74;
    const double x1091 = x1018 - x1087*x56;
    const double x1092 = x1084*x54 + x1091;
    const double x1093 = -p[4]*x1086 - x1090*x40 + x1092*x38 - x910;
    const double x1094 = x1006 + (1.0/25000.0);
    const double x1095 = ((3.0/20000.0))*x1061;
    const double x1096 = x1046*x1094 + x1046*x1095 - x1062*x1076 - (4.0/125.0)*x1065 + x1078;
    const double x1097 = -x1039*x1094 - x1039*x1095 + x1062*x1080 + ((4.0/125.0))*x1064 + x1081;
    const double x1098 = x1083 + x1096*x74 - x1097*x71;
    const double x1099 = x1098*x56;
    const double x1100 = x1069*x38 + x1070*x40;
    const double x1101 = -p[3]*x1100 + x1088 + x1099;
    const double x1102 = -x1016 + x1096*x71 + x1097*x74;
    const double x1103 = x1091 + x1098*x54;
    const double x1104 = -p[4]*x1100 - x1102*x40 + x1103*x38 - x910;
    const double x1105 = -(1.0/4.0)*p[3]*x1067 - (1.0/4.0)*p[4]*x1071 + x1052*x305 + x1057*x308 + x1090*x306 + x1092*x307 - (1.0/4.0)*x1102*x38 - (1.0/4.0)*x1103*x40;
    out[0] = x131*(-x0*(x124 + x9) + x1*(x129 + x130)) - x131*(-x0*(p[5]*x137 + x226) + x1*(x229 + x230)) + x274*(-p[1]*x124 + ((3.0/500.0))*p[5]*x232 + ((2.0/125.0))*p[5]*x8 + x10*x273 - x11*x265 - x231*x3) - x274*(-p[1]*x226 + ((2.0/125.0))*p[5]*x137 + ((3.0/500.0))*p[5]*x275 + x10*x301 - x11*x294 - x133*x231) + x303*(-p[2]*(x264 + x267) + p[1]*x130 - (17.0/250.0)*p[5]*x232 + x10*x265 + x11*x273 - (2.0/125.0)*x129 + x302*x6) - x303*(-p[2]*(x293 + x296) + p[1]*x230 - (17.0/250.0)*p[5]*x275 + x10*x294 + x11*x301 + x135*x302 - (2.0/125.0)*x229);
    out[1] = ((1.0/4.0))*p[2]*x226 + ((3.0/2000.0))*p[5]*x128 + ((17.0/1000.0))*p[5]*x137 + ((197.0/2000.0))*x0*x1*x140 - x124*x304 - (197.0/2000.0)*x14*x15 - (3.0/2000.0)*x229 - x309 - (17.0/1000.0)*x9;
    out[2] = -x309;
    out[3] = -(13.0/40000.0)*x167 - (13.0/40000.0)*x168 + ((13.0/40000.0))*x169 + ((1.0/4.0))*x238 - (1.0/4.0)*x241 + ((1.0/4.0))*x253 + ((1.0/4.0))*x263 - (1.0/4.0)*x278 + ((1.0/4.0))*x280 - (1.0/4.0)*x286 - (1.0/4.0)*x292 + ((13.0/40000.0))*x60 + ((13.0/40000.0))*x61 - (13.0/40000.0)*x62;
    out[4] = ((1.0/4.0))*x182*x287 - (1.0/10000.0)*x191 - (1.0/10000.0)*x192 - (1.0/4.0)*x254*x78 - (1.0/4.0)*x259*x74 - (1.0/4.0)*x261*x71 + ((1.0/4.0))*x270 + ((1.0/4.0))*x289*x74 + ((1.0/4.0))*x290*x71 - (1.0/4.0)*x298 + ((1.0/10000.0))*x87 + ((1.0/10000.0))*x88;
    out[5] = ((1.0/100000.0))*dq[4]*x182 - x101*x312 + ((1.0/4.0))*x184*x283 - (1.0/4.0)*x187*x284 + ((1.0/100000.0))*x198*x54 + ((1.0/100000.0))*x204*x56 - (1.0/4.0)*x250 + ((1.0/4.0))*x251*x83 - x310*x95 - x311*x78;
    out[6] = x131*(-x0*(x321 + x446) + x1*(x452 + x453)) - x131*(-x0*(x457 + x540) + x1*(x542 + x543)) + x274*(-p[1]*x446 + x10*x598 - x11*x582 - x314*x546 + ((2.0/125.0))*x321 + ((197.0/500.0))*x544 + ((3.0/500.0))*x548) - x274*(-p[1]*x540 + x10*x635 - x11*x626 - x314*x600 + ((2.0/125.0))*x457 + ((197.0/500.0))*x599 + ((3.0/500.0))*x602) + x303*(-p[2]*(x572 + x595) + p[1]*x453 + x10*x582 + x11*x598 + x318*x546 - (2.0/125.0)*x452 + ((197.0/500.0))*x547 - (17.0/250.0)*x548) - x303*(-p[2]*(x619 + x633) + p[1]*x543 + x10*x626 + x11*x635 + x318*x600 - (2.0/125.0)*x542 + ((197.0/500.0))*x601 - (17.0/250.0)*x602);
    out[7] = ((1.0/4.0))*p[2]*x540 + ((3.0/2000.0))*p[5]*x451 + ((17.0/1000.0))*p[5]*x456 - x304*x446 - (17.0/1000.0)*x321 - (3.0/2000.0)*x542 - x636;
    out[8] = -x636;
    out[9] = ((13.0/40000.0))*x370 + ((13.0/40000.0))*x371 - (13.0/40000.0)*x481 - (13.0/40000.0)*x482 + ((1.0/4.0))*x560 + ((1.0/4.0))*x571 + ((1.0/4.0))*x575 - (1.0/4.0)*x609 - (1.0/4.0)*x618 + ((1.0/4.0))*x623 - x637 - x638;
    out[10] = ((1.0/10000.0))*x408 - (1.0/10000.0)*x507 - (1.0/4.0)*x564*x71 - (1.0/4.0)*x566*x74 + ((1.0/4.0))*x612*x71 + ((1.0/4.0))*x614*x74 + x639;
    out[11] = -x310*x410 - x312*x419 + ((1.0/100000.0))*x509*x54 + ((1.0/100000.0))*x517*x56 - x640;
    out[12] = x131*(-x0*(x642 + x694) + x1*(x696 + x697)) - x131*(-x0*(x642 + x736) + x1*(x696 + x737)) + x274*(-p[1]*x694 + x10*x751 - x11*x744 - x753) - x274*(-p[1]*x736 + x10*x765 - x11*x761 - x753) + x303*(-p[2]*(x742 + x749) + p[1]*x697 + x10*x744 + x11*x751 + x766) - x303*(-p[2]*(x760 + x764) + p[1]*x737 + x10*x761 + x11*x765 + x766);
    out[13] = ((1.0/4.0))*p[2]*x736 - x304*x694 - x767;
    out[14] = -x767;
    out[15] = ((13.0/40000.0))*x341*x698 + ((1.0/4.0))*x354*x574 + ((1.0/4.0))*x474*x622 + ((1.0/4.0))*x54*x738 + ((1.0/4.0))*x56*x741 - x637 - x638 - (13.0/40000.0)*x656 - (1.0/4.0)*x755 - (1.0/4.0)*x759;
    out[16] = x639 + ((1.0/10000.0))*x671 - (1.0/4.0)*x71*x739 + ((1.0/4.0))*x71*x756 - (1.0/10000.0)*x714 - (1.0/4.0)*x74*x740 + ((1.0/4.0))*x74*x757;
    out[17] = -x310*x673 - x312*x676 + ((1.0/100000.0))*x54*x716 + ((1.0/100000.0))*x56*x719 - x640;
    out[18] = x131*(-x0*(x642 + x839) + x1*(x696 + x840)) - x131*(-x0*(x642 + x875) + x1*(x696 + x876)) + x274*(-p[1]*x839 + x10*x911 - x11*x902 - x753) - x274*(-p[1]*x875 + x10*x929 - x11*x924 - x753) + x303*(-p[2]*(x898 + x909) + p[1]*x840 + x10*x902 + x11*x911 + x766) - x303*(-p[2]*(x909 + x923) + p[1]*x876 + x10*x924 + x11*x929 + x766);
    out[19] = ((1.0/4.0))*p[2]*x875 - x304*x839 - x930;
    out[20] = -x930;
    out[21] = ((1.0/4.0))*x887 + ((1.0/4.0))*x897 - (1.0/4.0)*x916 - (1.0/4.0)*x922;
    out[22] = -(1.0/4.0)*x71*x895 + ((1.0/4.0))*x71*x920 - (1.0/4.0)*x74*x894 + ((1.0/4.0))*x74*x919 - (1.0/4.0)*x788*x890 + ((1.0/10000.0))*x806 + ((1.0/4.0))*x844*x917 - (1.0/10000.0)*x855 + ((1.0/4.0))*x905 - (1.0/4.0)*x926;
    out[23] = ((1.0/100000.0))*dq[4]*x844 - x311*x788 - x312*x816 + ((1.0/100000.0))*x56*x860 + ((1.0/4.0))*x795*x885 + ((1.0/4.0))*x846*x913 - (1.0/4.0)*x849*x914 - (1.0/4.0)*x883;
    out[24] = x131*(-x0*(x642 + x970) + x1*(x696 + x971)) - x131*(-x0*(x642 + x992) + x1*(x696 + x993)) + x274*(-p[1]*x970 + x10*x1020 - x1015*x11 - x753) - x274*(-p[1]*x992 + x10*x1034 - x1031*x11 - x753) + x303*(-p[2]*(x1014 + x909) + p[1]*x971 + x10*x1015 + x1020*x11 + x766) - x303*(-p[2]*(x1030 + x909) + p[1]*x993 + x10*x1031 + x1034*x11 + x766);
    out[25] = ((1.0/4.0))*p[2]*x992 - x1035 - x304*x970;
    out[26] = -x1035;
    out[27] = ((1.0/4.0))*x1004 + ((1.0/4.0))*x1013 - (1.0/4.0)*x1025 - (1.0/4.0)*x1029;
    out[28] = -(1.0/4.0)*x1007*x71 - (1.0/4.0)*x1010*x74 + ((1.0/4.0))*x1026*x71 + ((1.0/4.0))*x1027*x74;
    out[29] = ((1.0/4.0))*x1022*x975 - (1.0/4.0)*x1023*x977 - (1.0/100000.0)*x931*x934 + ((1.0/100000.0))*x934*x972 + ((1.0/4.0))*x940*x999 - (1.0/4.0)*x997;
    out[30] = x131*(-x0*(x1059 + x642) + x1*(x1060 + x696)) - x131*(-x0*(x1073 + x642) + x1*(x1074 + x696)) + x274*(-p[1]*x1059 + x10*x1093 - x1089*x11 - x753) - x274*(-p[1]*x1073 + x10*x1104 - x11*x1101 - x753) + x303*(-p[2]*(x1086 + x909) + p[1]*x1060 + x10*x1089 + x1093*x11 + x766) - x303*(-p[2]*(x1100 + x909) + p[1]*x1074 + x10*x1101 + x11*x1104 + x766);
    out[31] = ((1.0/4.0))*p[2]*x1073 - x1059*x304 - x1105;
    out[32] = -x1105;
    out[33] = ((1.0/4.0))*x1085 - (1.0/4.0)*x1099;
    out[34] = -(1.0/4.0)*x1079*x71 - (1.0/4.0)*x1082*x74 + ((1.0/4.0))*x1096*x71 + ((1.0/4.0))*x1097*x74;
    out[35] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 151 (add 51, mul 90, div 0, calls 10)
 */
void puma560_gravity(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double x0 = cos(q[1]);
    const double x1 = sin(q[1]);
    const double x2 = p[10]*x1;
    const double x3 = p[5]*x2;
    const double x4 = sin(q[2]);
    const double x5 = cos(q[2]);
    const double x6 = -p[10]*x0*x5 + x2*x4;
    const double x7 = p[6]*x6;
    const double x8 = -x6;
    const double x9 = cos(q[4]);
    const double x10 = sin(q[4]);
    const double x11 = p[10]*x0;
    const double x12 = -x11*x4 - x2*x5;
    const double x13 = cos(q[3]);
    const double x14 = x12*x13;
    const double x15 = x10*x14 + x8*x9;
    const double x16 = -p[8]*x15 - p[9]*x15;
    const double x17 = -x10*x8 + x12*x13*x9;
    const double x18 = cos(q[5]);
    const double x19 = sin(q[5]);
    const double x20 = sin(q[3]);
    const double x21 = x12*x20;
    const double x22 = x17*x18 - x19*x21;
    const double x23 = p[9]*x22;
    const double x24 = -x17*x19 - x18*x21;
    const double x25 = p[9]*x24;
    const double x26 = x19*x25;
    const double x27 = p[8]*x17 + x18*x23 - x26;
    const double x28 = -p[7]*x8 + x10*x27 + x16*x9;
    const double x29 = x28 + x7;
    const double x30 = x29*x4;
    const double x31 = p[6]*x12;
    const double x32 = p[7]*x21;
    const double x33 = -p[8]*x21 + p[9]*x18*x24 + p[9]*x19*x22 - x32;
    const double x34 = p[7]*x14;
    const double x35 = -x10*x16 + x27*x9 + x34;
    const double x36 = x13*x35 - x20*x33;
    const double x37 = x31 + x36;
    const double x38 = p[5]*x11;
    const double x39 = x29*x5 + x37*x4;
    const double x40 = -(4.0/125.0)*x18*x25 - (4.0/125.0)*x19*x23;
    const double x41 = x10*x40;
    const double x42 = x13*x33 + x20*x35;
    const double x43 = -p[3]*x42 + ((7.0/500.0))*x31 + x41;
    const double x44 = -(4.0/125.0)*p[9]*x18*x22 + ((4.0/125.0))*x26;
    const double x45 = -(19.0/1000.0)*x34 - x44;
    const double x46 = -(19.0/1000.0)*x32 + x40*x9;
    const double x47 = -p[4]*x42 + x13*x46 - x20*x45 - (7.0/500.0)*x7;
    const double x48 = p[3]*x28 + p[4]*x36 + x13*x45 + x20*x46 + ((7.0/100.0))*x31;
    out[0] = -p[0]*(x0*(-x3 - x30 + x37*x5) - x1*(-x38 + x39)) - x0*(-p[2]*x42 + p[1]*(-x30 + x37*x5) + ((2.0/125.0))*x3 + x4*x47 + x43*x5) - x1*(-p[1]*x39 - (2.0/125.0)*x38 - x4*x43 + x47*x5);
    out[1] = p[2]*x39 + ((3.0/500.0))*x3 - (17.0/250.0)*x38 + x48;
    out[2] = x48;
    out[3] = -x41;
    out[4] = -x44;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_friction(const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    (void)p;
    const double x0 = puma560_sign(dq[0]);
    const double x1 = puma560_sign(dq[1]);
    const double x2 = puma560_sign(dq[2]);
    const double x3 = puma560_sign(dq[3]);
    const double x4 = puma560_sign(dq[4]);
    const double x5 = puma560_sign(dq[5]);
    out[0] = ((14504554419877.0/2500000000000.0))*dq[0] - (626111.0/500000.0)*x0*x0 + ((51967213.0/2000000.0))*x0;
    out[1] = ((379874745673.0/40000000000.0))*dq[1] + ((237193.0/80000.0))*x1*x1 + ((4247911.0/400000.0))*x1;
    out[2] = ((19902129951861.0/5000000000000.0))*dq[2] + ((14500701.0/20000000.0))*x2*x2 + ((127283931.0/20000000.0))*x2;
    out[3] = ((3215978357009.0/7812500000000.0))*dq[3] - (10835187.0/50000000.0)*x3*x3 + ((53415571.0/50000000.0))*x3;
    out[4] = ((2136415104677.0/5000000000000.0))*dq[4] - (9421913.0/50000000.0)*x4*x4 + ((21361131.0/25000000.0))*x4;
    out[5] = ((539558133183.0/2500000000000.0))*dq[5] - (12538161.0/50000000.0)*x5*x5 + ((27721989.0/50000000.0))*x5;
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 625 (add 245, mul 364, div 0, calls 16)
 */
void puma560_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double x0 = puma560_sign(dq[0]);
    const double x1 = sin(q[1]);
    const double x2 = cos(q[1]);
    const double x3 = p[10]*x2;
    const double x4 = dq[0]*x2;
    const double x5 = ((2.0/125.0))*x4;
    const double x6 = ((3.0/500.0))*dq[1];
    const double x7 = x5 - x6;
    const double x8 = dq[0]*x1;
    const double x9 = ((17.0/250.0))*dq[0]*x2 - (3.0/500.0)*x8;
    const double x10 = dq[0]*x1*x9 - dq[1]*x5 + dq[1]*x7 - x3;
    const double x11 = p[5]*x10;
    const double x12 = cos(q[2]);
    const double x13 = sin(q[2]);
    const double x14 = x13*x8;
    const double x15 = dq[1]*x14;
    const double x16 = x12*x4;
    const double x17 = x14 - x16;
    const double x18 = dq[2]*x17;
    const double x19 = dq[0]*dq[0];
    const double x20 = x1*x19*x2;
    const double x21 = p[2]*x20 - x3;
    const double x22 = x12*x21;
    const double x23 = dq[1] + dq[2];
    const double x24 = ((7.0/100.0))*dq[1];
    const double x25 = ((7.0/100.0))*dq[2] + ((7.0/500.0))*x14 - (7.0/500.0)*x16 + x24;
    const double x26 = x12*x8;
    const double x27 = x13*x4;
    const double x28 = -x26 - x27;
    const double x29 = ((7.0/100.0))*x26 + ((7.0/100.0))*x27;
    const double x30 = p[10]*x1;
    const double x31 = x19*x2*x2;
    const double x32 = p[2]*dq[1];
    const double x33 = p[1]*x8 + x32;
    const double x34 = -p[2]*x31 + p[1]*dq[0]*dq[1]*x1 - dq[1]*x33 - x30;
    const double x35 = x13*x34;
    const double x36 = p[6]*(((7.0/500.0))*dq[0]*dq[1]*x12*x2 - (7.0/500.0)*x15 - (7.0/500.0)*x18 + x22 + x23*x25 - x28*x29 - x35);
    const double x37 = cos(q[3]);
    const double x38 = x23*x37;
    const double x39 = sin(q[3]);
    const double x40 = x28*x39;
    const double x41 = x38 - x40;
    const double x42 = ((19.0/1000.0))*x28*x39 - (19.0/1000.0)*x38;
    const double x43 = x23*x39;
    const double x44 = x28*x37;
    const double x45 = x43 + x44;
    const double x46 = ((19.0/1000.0))*x43 + ((19.0/1000.0))*x44;
    const double x47 = x23*x23;
    const double x48 = -p[3]*x17 - p[4]*x28;
    const double x49 = p[4]*x47 + x22 - x28*x48 - x35;
    const double x50 = cos(q[4]);
    const double x51 = -x49;
    const double x52 = sin(q[4]);
    const double x53 = x12*x34 + x13*x21;
    const double x54 = -p[3]*x47 + x17*x48 + x53;
    const double x55 = dq[1]*x26;
    const double x56 = dq[1]*x27;
    const double x57 = dq[2]*x28;
    const double x58 = x55 + x56 - x57;
    const double x59 = -dq[1]*x16 + x15 + x18;
    const double x60 = p[0]*x19;
    const double x61 = p[1]*x31 + x32*x8 + x33*x8 + x60;
    const double x62 = p[3]*x23*x28 - p[3]*x58 - p[4]*x17*x23 - p[4]*x59 - x61;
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
    const double x75 = -(4.0/125.0)*x67 - (4.0/125.0)*x73;
    const double x76 = x65*x72;
    const double x77 = x66*x68 - x76;
    const double x78 = ((4.0/125.0))*x66*x68 - (4.0/125.0)*x76;
    const double x79 = -p[8]*x64 - p[9]*(x64 + x74*x75 - x77*x78);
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
    const double x101 = x100*x65 + x68*x80 + ((4.0/125.0))*x68*x83 - x74*x84 - x75*x88 - x97*x98;
    const double x102 = p[9]*x101;
    const double x103 = p[9]*(x100*x68 - x65*x80 - (4.0/125.0)*x68*x97 - x77*x84 + x78*x88 - x83*x98);
    const double x104 = p[8]*x80 + x102*x68 - x103*x65;
    const double x105 = -p[7]*(-x41*x42 + x45*x46 - x49) + x104*x52 + x50*x79;
    const double x106 = x105 + x36;
    const double x107 = ((7.0/500.0))*x26;
    const double x108 = ((7.0/500.0))*x27;
    const double x109 = x107 + x108;
    const double x110 = p[6]*(dq[1]*x107 + dq[1]*x108 - x109*x23 + x17*x29 + x53 - (7.0/500.0)*x57);
    const double x111 = p[7]*(x37*x62 + x42*x69 + ((19.0/1000.0))*x93 + ((19.0/1000.0))*x94 - x99);
    const double x112 = p[8]*x100 + x102*x65 + x103*x68 + x111;
    const double x113 = p[7]*(-x46*x69 + x63 + ((19.0/1000.0))*x81 + ((19.0/1000.0))*x82);
    const double x114 = x104*x50 + x113 - x52*x79;
    const double x115 = -x112*x39 + x114*x37;
    const double x116 = x110 + x115;
    const double x117 = x106*x12 + x116*x13;
    const double x118 = ((2.0/125.0))*x8;
    const double x119 = ((17.0/250.0))*dq[1] - x118;
    const double x120 = p[5]*(-dq[1]*x118 - dq[1]*x119 - x30 - x4*x9);
    const double x121 = -x106*x13 + x116*x12;
    const double x122 = dq[0]*x2*x7 - (17.0/250.0)*dq[1]*x8 - x119*x8 - x4*x6 - x60;
    const double x123 = -(33.0/500.0)*x26 - (33.0/500.0)*x27;
    const double x124 = x112*x37 + x114*x39;
    const double x125 = ((33.0/500.0))*dq[1];
    const double x126 = ((33.0/500.0))*dq[2] + x125;
    const double x127 = ((9.0/5000.0))*x43 + ((9.0/5000.0))*x44;
    const double x128 = ((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x38 - (1.0/2500.0)*x40;
    const double x129 = -(3.0/10000.0)*x70 + ((3.0/10000.0))*x71;
    const double x130 = dq[4]*x72;
    const double x131 = x52*x95;
    const double x132 = x50*x89;
    const double x133 = ((3.0/20000.0))*x66*x68 - (3.0/20000.0)*x76;
    const double x134 = ((3.0/20000.0))*x67 + ((3.0/20000.0))*x73;
    const double x135 = x133*x74 - x134*x77;
    const double x136 = -x128*x72 + x129*x66 - (17.0/50000.0)*x130 - (17.0/50000.0)*x131 - (17.0/50000.0)*x132 - x135;
    const double x137 = -(3.0/10000.0)*x85 - (3.0/10000.0)*x86;
    const double x138 = ((3.0/20000.0))*dq[5];
    const double x139 = ((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x85 + ((1.0/25000.0))*x86;
    const double x140 = ((3.0/20000.0))*x65;
    const double x141 = ((4.0/125.0))*p[9]*x101 + x134*x88 - x138*x74 - x139*x74 - x140*x97 + ((3.0/20000.0))*x68*x83;
    const double x142 = -(4.0/125.0)*x103 - x133*x88 + x138*x77 + x139*x77 + x140*x83 + ((3.0/20000.0))*x68*x97;
    const double x143 = x128*x91 - x137*x66 - x141*x65 + x142*x68 - (3.0/10000.0)*x90 + ((3.0/10000.0))*x92 + ((3.0/10000.0))*x96;
    const double x144 = ((9.0/5000.0))*x38 - (9.0/5000.0)*x40;
    const double x145 = x127*x41 + x136*x50 + x143*x52 - x144*x45;
    const double x146 = -p[3]*x124 + ((7.0/500.0))*x110 + x123*x23 - x126*x28 + x145 + ((69.0/5000.0))*x55 + ((69.0/5000.0))*x56 - (69.0/5000.0)*x57;
    const double x147 = ((1.0/80.0))*x14 - (1.0/80.0)*x16;
    const double x148 = p[6]*(((7.0/100.0))*dq[0]*dq[1]*x12*x2 + x109*x28 - x14*x24 - x17*x25 - (7.0/100.0)*x18 - x61);
    const double x149 = ((13.0/10000.0))*dq[3] - (13.0/10000.0)*x14 + ((13.0/10000.0))*x16;
    const double x150 = x129*x91;
    const double x151 = -(19.0/1000.0)*x113 + x127*x69 + x137*x72 + x141*x68 + x142*x65 - x149*x45 - x150 - (11.0/5000.0)*x81 - (11.0/5000.0)*x82;
    const double x152 = ((19.0/1000.0))*x111 - x136*x52 + x143*x50 - x144*x69 + x149*x41 + ((9.0/5000.0))*x93 + ((9.0/5000.0))*x94;
    const double x153 = -p[4]*x124 + ((33.0/500.0))*dq[0]*dq[1]*x1*x13 + ((33.0/500.0))*dq[2]*x17 - x125*x16 + x126*x17 - x147*x23 - (7.0/100.0)*x148 - x151*x39 + x152*x37 - (7.0/500.0)*x36;
    const double x154 = puma560_sign(dq[1]);
    const double x155 = p[3]*x105 + p[4]*x115 + ((7.0/100.0))*x110 - x123*x17 + x147*x28 + x151*x37 + x152*x39;
    const double x156 = puma560_sign(dq[2]);
    const double x157 = puma560_sign(dq[3]);
    const double x158 = puma560_sign(dq[4]);
    const double x159 = puma560_sign(dq[5]);
    out[0] = -p[0]*(-x1*(x11 + x117) + x2*(x120 + x121)) + ((14504554419877.0/2500000000000.0))*dq[0] - (626111.0/500000.0)*x0*x0 + ((51967213.0/2000000.0))*x0 - x1*(-p[1]*x117 - (29.0/200.0)*dq[1]*x4 + ((2.0/125.0))*p[5]*x10 + ((3.0/500.0))*p[5]*x122 + x12*x153 - x13*x146) - x2*(-p[2]*(x124 + x148) + p[1]*x121 + ((933.0/1000.0))*dq[1]*x8 - (17.0/250.0)*p[5]*x122 + x12*x146 - (2.0/125.0)*x120 + x13*x153);
    out[1] = p[2]*x117 + ((379874745673.0/40000000000.0))*dq[1] + ((17.0/250.0))*x11 - (3.0/500.0)*x120 + ((237193.0/80000.0))*x154*x154 + ((4247911.0/400000.0))*x154 + x155 + ((197.0/500.0))*x20;
    out[2] = ((19902129951861.0/5000000000000.0))*dq[2] + x155 + ((14500701.0/20000000.0))*x156*x156 + ((127283931.0/20000000.0))*x156;
    out[3] = ((13.0/10000.0))*dq[2]*x28 + ((3215978357009.0/7812500000000.0))*dq[3] - x145 - (10835187.0/50000000.0)*x157*x157 + ((53415571.0/50000000.0))*x157 - (13.0/10000.0)*x55 - (13.0/10000.0)*x56;
    out[4] = ((2136415104677.0/5000000000000.0))*dq[4] + x137*x72 + x141*x68 + x142*x65 - x150 - (9421913.0/50000000.0)*x158*x158 + ((21361131.0/25000000.0))*x158 - (1.0/2500.0)*x81 - (1.0/2500.0)*x82;
    out[5] = ((539558133183.0/2500000000000.0))*dq[5] + ((1.0/25000.0))*x130 + ((1.0/25000.0))*x131 + ((1.0/25000.0))*x132 + x135 - (12538161.0/50000000.0)*x159*x159 + ((27721989.0/50000000.0))*x159;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 692 (add 282, mul 394, div 0, calls 16)
 */
void puma560_inverse_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double ddq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double x0 = puma560_sign(dq[0]);
    const double x1 = sin(q[1]);
    const double x2 = ((3.0/500.0))*dq[1];
    const double x3 = cos(q[1]);
    const double x4 = dq[0]*x3;
    const double x5 = -x2 + ((2.0/125.0))*x4;
    const double x6 = ddq[0]*x1;
    const double x7 = dq[0]*x1;
    const double x8 = ((17.0/250.0))*dq[0]*x3 - (3.0/500.0)*x7;
    const double x9 = dq[1]*x4;
    const double x10 = p[0]*x6 - p[10]*x3;
    const double x11 = ((17.0/250.0))*ddq[1] + dq[1]*x5 + x10 - (2.0/125.0)*x6 + x7*x8 - (2.0/125.0)*x9;
    const double x12 = p[5]*x11;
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
    const double x25 = ((7.0/100.0))*dq[1] + ((7.0/100.0))*dq[2] + ((7.0/500.0))*x20 - (7.0/500.0)*x21;
    const double x26 = x13*x7;
    const double x27 = x14*x4;
    const double x28 = -x26 - x27;
    const double x29 = ((7.0/100.0))*x26 + ((7.0/100.0))*x27;
    const double x30 = dq[0]*dq[0];
    const double x31 = x1*x3*x30;
    const double x32 = p[2]*ddq[1] + p[2]*x31 - p[1]*x18 - p[1]*x9 + x10;
    const double x33 = x13*x32;
    const double x34 = p[2]*dq[1] + p[1]*x7;
    const double x35 = x3*x3*x30;
    const double x36 = p[0]*x15 + p[10]*x1;
    const double x37 = -p[2]*x35 + p[1]*x16 - dq[1]*x34 - x36;
    const double x38 = x14*x37;
    const double x39 = p[6]*(-(7.0/500.0)*x17 - (7.0/500.0)*x19 - (7.0/500.0)*x23 + x24*x25 - x28*x29 + x33 - x38);
    const double x40 = cos(q[3]);
    const double x41 = x24*x40;
    const double x42 = sin(q[3]);
    const double x43 = x28*x42;
    const double x44 = x41 - x43;
    const double x45 = ((19.0/1000.0))*x28*x42 - (19.0/1000.0)*x41;
    const double x46 = x24*x42;
    const double x47 = x28*x40;
    const double x48 = x46 + x47;
    const double x49 = ((19.0/1000.0))*x46 + ((19.0/1000.0))*x47;
    const double x50 = ddq[1] + ddq[2];
    const double x51 = x24*x24;
    const double x52 = -p[3]*x22 - p[4]*x28;
    const double x53 = p[3]*x50 + p[4]*x51 - x28*x52 + x33 - x38;
    const double x54 = cos(q[4]);
    const double x55 = -x53;
    const double x56 = sin(q[4]);
    const double x57 = x13*x37 + x14*x32;
    const double x58 = -p[3]*x51 + p[4]*x50 + x22*x52 + x57;
    const double x59 = x14*x18;
    const double x60 = x13*x16;
    const double x61 = dq[2]*x28;
    const double x62 = x59 - x60 + x61;
    const double x63 = x17 + x19 + x23;
    const double x64 = p[0]*x30;
    const double x65 = p[2]*x16 + p[1]*x35 + x34*x7 + x64;
    const double x66 = p[3]*x24*x28 + p[3]*x62 - p[4]*x22*x24 - p[4]*x63 - x65;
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
    const double x79 = -(4.0/125.0)*x71 - (4.0/125.0)*x77;
    const double x80 = x69*x76;
    const double x81 = x70*x72 - x80;
    const double x82 = ((4.0/125.0))*x70*x72 - (4.0/125.0)*x80;
    const double x83 = -p[8]*x68 - p[9]*(x68 + x78*x79 - x81*x82);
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
    const double x107 = -x104*x69 + x106*x69 + x72*x84 + ((4.0/125.0))*x72*x89 - x78*x85 - x79*x93;
    const double x108 = p[9]*x107;
    const double x109 = p[9]*(-x104*x72 + x106*x72 - x69*x84 - (4.0/125.0)*x69*x89 - x81*x85 + x82*x93);
    const double x110 = p[8]*x84 + x108*x72 - x109*x69;
    const double x111 = -p[7]*(-x44*x45 + x48*x49 - x53) + x110*x56 + x54*x83;
    const double x112 = x111 + x39;
    const double x113 = ((7.0/500.0))*x26 + ((7.0/500.0))*x27;
    const double x114 = ((7.0/100.0))*ddq[1] + ((7.0/100.0))*ddq[2] - x113*x24 + x22*x29 + x57 - (7.0/500.0)*x59 + ((7.0/500.0))*x60 - (7.0/500.0)*x61;
    const double x115 = p[6]*x114;
    const double x116 = p[7]*(((19.0/1000.0))*x100 - x105 + x40*x66 + x45*x73 + ((19.0/1000.0))*x98 + ((19.0/1000.0))*x99);
    const double x117 = p[8]*x106 + x108*x69 + x109*x72 + x116;
    const double x118 = p[7]*(-x49*x73 + x67 - (19.0/1000.0)*x86 + ((19.0/1000.0))*x87 + ((19.0/1000.0))*x88);
    const double x119 = x110*x54 + x118 - x56*x83;
    const double x120 = -x117*x42 + x119*x40;
    const double x121 = x115 + x120;
    const double x122 = x112*x13 + x121*x14;
    const double x123 = ((2.0/125.0))*x7;
    const double x124 = ((17.0/250.0))*dq[1] - x123;
    const double x125 = p[5]*(((2.0/125.0))*ddq[0]*x3 - (3.0/500.0)*ddq[1] - dq[1]*x123 - dq[1]*x124 - x36 - x4*x8);
    const double x126 = -x112*x14 + x121*x13;
    const double x127 = ((17.0/250.0))*ddq[0]*x3 + dq[0]*x3*x5 - (17.0/250.0)*dq[1]*x7 - x124*x7 - x2*x4 - (3.0/500.0)*x6 - x64;
    const double x128 = x117*x40 + x119*x42;
    const double x129 = ((33.0/500.0))*dq[1] + ((33.0/500.0))*dq[2];
    const double x130 = -(33.0/500.0)*x26 - (33.0/500.0)*x27;
    const double x131 = ((9.0/5000.0))*x41 - (9.0/5000.0)*x43;
    const double x132 = ((9.0/5000.0))*x46 + ((9.0/5000.0))*x47;
    const double x133 = -(3.0/10000.0)*x90 - (3.0/10000.0)*x91;
    const double x134 = ((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x41 - (1.0/2500.0)*x43;
    const double x135 = ((3.0/20000.0))*dq[5];
    const double x136 = ((3.0/20000.0))*x71 + ((3.0/20000.0))*x77;
    const double x137 = ((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x90 + ((1.0/25000.0))*x91;
    const double x138 = ((3.0/20000.0))*x103;
    const double x139 = ((4.0/125.0))*p[9]*x107 - x135*x78 + x136*x93 - x137*x78 - x138*x69 + ((3.0/20000.0))*x72*x89;
    const double x140 = ((3.0/20000.0))*x70*x72 - (3.0/20000.0)*x80;
    const double x141 = -(4.0/125.0)*x109 + x135*x81 + x137*x81 + x138*x72 - x140*x93 + ((3.0/20000.0))*x69*x89;
    const double x142 = ((3.0/10000.0))*x102 - x133*x70 + x134*x94 - x139*x69 + x141*x72 + ((3.0/10000.0))*x95 - (3.0/10000.0)*x97;
    const double x143 = -(3.0/10000.0)*x74 + ((3.0/10000.0))*x75;
    const double x144 = dq[4]*x76;
    const double x145 = x101*x56;
    const double x146 = x54*x96;
    const double x147 = -x136*x81 + x140*x78;
    const double x148 = -(1.0/25000.0)*ddq[5] - x134*x76 + x143*x70 - (17.0/50000.0)*x144 - (17.0/50000.0)*x145 - (17.0/50000.0)*x146 - x147;
    const double x149 = x131*x48 - x132*x44 - x142*x56 - x148*x54;
    const double x150 = -p[3]*x128 - (13.0/10000.0)*ddq[3] + ((7.0/500.0))*p[6]*x114 - x129*x28 + ((69.0/5000.0))*x13*x16 + x130*x24 - x149 - (69.0/5000.0)*x59 - (69.0/5000.0)*x61;
    const double x151 = ((1.0/80.0))*x20 - (1.0/80.0)*x21;
    const double x152 = p[6]*(x113*x28 - (7.0/100.0)*x17 - (7.0/100.0)*x19 - x22*x25 - (7.0/100.0)*x23 - x65);
    const double x153 = ((13.0/10000.0))*dq[3] - (13.0/10000.0)*x20 + ((13.0/10000.0))*x21;
    const double x154 = x133*x76 + x139*x72 + x141*x69 - x143*x94;
    const double x155 = ((1.0/2500.0))*ddq[4] - (19.0/1000.0)*x118 + x132*x73 - x153*x48 + x154 + ((11.0/5000.0))*x86 - (11.0/5000.0)*x87 - (11.0/5000.0)*x88;
    const double x156 = ((9.0/5000.0))*x100 + ((19.0/1000.0))*x116 - x131*x73 + x142*x54 - x148*x56 + x153*x44 + ((9.0/5000.0))*x98 + ((9.0/5000.0))*x99;
    const double x157 = -p[4]*x128 + ((33.0/500.0))*dq[2]*x22 + x129*x22 + ((33.0/500.0))*x13*x18 + ((33.0/500.0))*x14*x16 - x151*x24 - (7.0/100.0)*x152 - x155*x42 + x156*x40 - (7.0/500.0)*x39;
    const double x158 = puma560_sign(dq[1]);
    const double x159 = p[3]*x111 + p[4]*x120 + ((7.0/100.0))*x115 - x130*x22 + x151*x28 + x155*x40 + x156*x42;
    const double x160 = puma560_sign(dq[2]);
    const double x161 = puma560_sign(dq[3]);
    const double x162 = puma560_sign(dq[4]);
    const double x163 = puma560_sign(dq[5]);
    out[0] = -p[0]*(-x1*(x12 + x122) + x3*(x125 + x126)) + ((149076360437411.0/100000000000000.0))*ddq[0] + ((14504554419877.0/2500000000000.0))*dq[0] - (626111.0/500000.0)*x0*x0 + ((51967213.0/2000000.0))*x0 - x1*(-p[1]*x122 + ((2.0/125.0))*p[5]*x11 + ((3.0/500.0))*p[5]*x127 + x13*x157 - x14*x150 - (13.0/100.0)*x6 - (29.0/200.0)*x9) - x3*(-p[2]*(x128 + x152) + p[1]*x126 + ((933.0/1000.0))*dq[0]*dq[1]*x1 - (17.0/250.0)*p[5]*x127 - (2.0/125.0)*x125 + x13*x150 + x14*x157 - (131.0/250.0)*x15);
    out[1] = p[2]*x122 + ((214369854321.0/40000000000.0))*ddq[1] + ((33.0/500.0))*ddq[2] + ((379874745673.0/40000000000.0))*dq[1] + ((17.0/250.0))*x12 - (3.0/500.0)*x125 + ((237193.0/80000.0))*x158*x158 + ((4247911.0/400000.0))*x158 + x159 + ((197.0/500.0))*x31;
    out[2] = ((33.0/500.0))*ddq[1] + ((92842563124731.0/100000000000000.0))*ddq[2] + ((19902129951861.0/5000000000000.0))*dq[2] + x159 + ((14500701.0/20000000.0))*x160*x160 + ((127283931.0/20000000.0))*x160;
    out[3] = ((254567117967.0/1250000000000.0))*ddq[3] + ((3215978357009.0/7812500000000.0))*dq[3] + x149 - (10835187.0/50000000.0)*x161*x161 + ((53415571.0/50000000.0))*x161 + ((13.0/10000.0))*x59 - (13.0/10000.0)*x60 + ((13.0/10000.0))*x61;
    out[4] = ((36290425503.0/200000000000.0))*ddq[4] + ((2136415104677.0/5000000000000.0))*dq[4] + x154 - (9421913.0/50000000.0)*x162*x162 + ((21361131.0/25000000.0))*x162 + ((1.0/2500.0))*x86 - (1.0/2500.0)*x87 - (1.0/2500.0)*x88;
    out[5] = ((10293299543.0/50000000000.0))*ddq[5] + ((539558133183.0/2500000000000.0))*dq[5] + ((1.0/25000.0))*x144 + ((1.0/25000.0))*x145 + ((1.0/25000.0))*x146 + x147 - (12538161.0/50000000.0)*x163*x163 + ((27721989.0/50000000.0))*x163;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 276 (add 99, mul 167, div 0, calls 10)
 */
void puma560_kinetic_energy(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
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
    const double x15 = p[0]*x5;
    const double x16 = p[0]*x8;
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
    const double x34 = p[2]*dq[1] + p[1]*x5 + x15;
    const double x35 = -p[1]*x8 - x16;
    const double x36 = x34*x7 - x35*x4;
    const double x37 = x34*x4 + x35*x7;
    const double x38 = sin(q[5]);
    const double x39 = x25*x38;
    const double x40 = cos(q[5]);
    const double x41 = x30*x40;
    const double x42 = x30*x38;
    const double x43 = -p[3]*x3 - x36;
    const double x44 = p[4]*x3 + x37;
    const double x45 = p[2]*dq[0]*x2 - p[3]*x10 - p[4]*x13;
    const double x46 = x17*x45 + x19*x44;
    const double x47 = x17*x44;
    const double x48 = x19*x45 - x47;
    const double x49 = -x26*x43 + x28*x46;
    const double x50 = x26*x46 + x28*x43;
    out[0] = ((211729854321.0/80000000000.0))*dq[1]*dq[1] + ((86242563124731.0/200000000000000.0))*dq[2]*dq[2] + ((252942117967.0/2500000000000.0))*dq[3]*dq[3] + ((36210425503.0/400000000000.0))*dq[4]*dq[4] + ((10291299543.0/100000000000.0))*dq[5]*dq[5] + ((1.0/2.0))*p[5]*((((17.0/250.0))*dq[0]*x2 - (3.0/500.0)*x5)*(((17.0/250.0))*dq[0]*x2 - (3.0/500.0)*x5) + (((17.0/250.0))*dq[1] + x15 - (2.0/125.0)*x5)*(((17.0/250.0))*dq[1] + x15 - (2.0/125.0)*x5) + (((2.0/125.0))*dq[0]*x2 - (3.0/500.0)*dq[1] - x16)*(((2.0/125.0))*dq[0]*x2 - (3.0/500.0)*dq[1] - x16)) + ((1.0/2.0))*p[6]*((((7.0/500.0))*x11 + ((7.0/500.0))*x12 + x36)*(((7.0/500.0))*x11 + ((7.0/500.0))*x12 + x36) + (p[2]*x8 + ((7.0/100.0))*x11 + ((7.0/100.0))*x12)*(p[2]*x8 + ((7.0/100.0))*x11 + ((7.0/100.0))*x12) + (((7.0/100.0))*dq[1] + ((7.0/100.0))*dq[2] + x37 + ((7.0/500.0))*x6 - (7.0/500.0)*x9)*(((7.0/100.0))*dq[1] + ((7.0/100.0))*dq[2] + x37 + ((7.0/500.0))*x6 - (7.0/500.0)*x9)) + ((1.0/2.0))*p[7]*(x43*x43 + (-(19.0/1000.0)*x22 + ((19.0/1000.0))*x23 + x46)*(-(19.0/1000.0)*x22 + ((19.0/1000.0))*x23 + x46) + (((19.0/1000.0))*x18 + x19*x45 + ((19.0/1000.0))*x20 - x47)*(((19.0/1000.0))*x18 + x19*x45 + ((19.0/1000.0))*x20 - x47)) + ((1.0/2.0))*p[8]*(x48*x48 + x49*x49 + x50*x50) + ((1.0/2.0))*p[9]*(x50*x50 + (((4.0/125.0))*x25*x40 + x38*x48 + x40*x49 - (4.0/125.0)*x42)*(((4.0/125.0))*x25*x40 + x38*x48 + x40*x49 - (4.0/125.0)*x42) + (-x38*x49 - (4.0/125.0)*x39 + x40*x48 - (4.0/125.0)*x41)*(-x38*x49 - (4.0/125.0)*x39 + x40*x48 - (4.0/125.0)*x41)) + ((13.0/200.0))*x0*x1*x1 + ((131.0/500.0))*x0*x2*x2 + ((149076360437411.0/200000000000000.0))*x0 + ((1.0/2.0))*x10*(((1.0/80.0))*x6 - (1.0/80.0)*x9) + ((1.0/2.0))*x13*(-(33.0/500.0)*x11 - (33.0/500.0)*x12) + ((1.0/2.0))*x14*(((13.0/10000.0))*dq[3] - (13.0/10000.0)*x6 + ((13.0/10000.0))*x9) + ((1.0/2.0))*x21*(((9.0/5000.0))*x18 + ((9.0/5000.0))*x20) + ((1.0/2.0))*x24*(((9.0/5000.0))*x22 - (9.0/5000.0)*x23) + ((1.0/2.0))*x25*(((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x22 - (1.0/2500.0)*x23) + ((1.0/2.0))*x3*(((33.0/500.0))*dq[1] + ((33.0/500.0))*dq[2]) + ((1.0/2.0))*x30*(-(3.0/10000.0)*x27 + ((3.0/10000.0))*x29) - (1.0/2.0)*x33*(-(3.0/10000.0)*x31 - (3.0/10000.0)*x32) + ((1.0/2.0))*(dq[5] + x33)*(((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x31 + ((1.0/25000.0))*x32) + ((1.0/2.0))*(((3.0/20000.0))*x39 + ((3.0/20000.0))*x41)*(x39 + x41) + ((1.0/2.0))*(((3.0/20000.0))*x25*x40 - (3.0/20000.0)*x42)*(x25*x40 - x42);
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 55 (add 17, mul 31, div 0, calls 7)
 */
void puma560_potential_energy(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = p[2]*x0;
    const double x3 = sin(q[2]);
    const double x4 = x0*x3;
    const double x5 = cos(q[2]);
    const double x6 = x1*x5;
    const double x7 = x4 - x6;
    const double x8 = p[4]*x7;
    const double x9 = -x0*x5 - x1*x3;
    const double x10 = -p[3]*x9 + x2 + x8;
    out[0] = p[10]*p[5]*(-(17.0/250.0)*x0 - (3.0/500.0)*x1) + p[10]*p[6]*(((7.0/100.0))*x1*x5 - x2 - (7.0/100.0)*x4) + p[10]*p[7]*(((19.0/1000.0))*x0*x3 - x10 - (19.0/1000.0)*x6) - p[10]*p[8]*x10 + p[10]*p[9]*(p[3]*x9 - x2 - (4.0/125.0)*x7*cos(q[4]) - x8 + ((4.0/125.0))*x9*sin(q[4])*cos(q[3]));
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1, N m/A, V s/rad, ohm, H, A]
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void puma560_drive_constants(const double p[PUMA560_NP], double out[PUMA560_NQ*6])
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

void puma560_jacobian_det(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    static const int rows[PUMA560_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_NQ];
    double a[PUMA560_NTASK * PUMA560_NTASK];
    double det = 1.0;
    int i, j, k;
    puma560_jacobian(q, p, jac);
    for (j = 0; j < PUMA560_NTASK; ++j) {
        for (i = 0; i < PUMA560_NTASK; ++i) {
            a[i + PUMA560_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    for (k = 0; k < PUMA560_NTASK; ++k) {
        int pivot = k;
        double best = fabs(a[k + PUMA560_NTASK * k]);
        for (i = k + 1; i < PUMA560_NTASK; ++i) {
            if (fabs(a[i + PUMA560_NTASK * k]) > best) {
                best = fabs(a[i + PUMA560_NTASK * k]);
                pivot = i;
            }
        }
        if (best == 0.0) {
            out[0] = 0.0;
            return;
        }
        if (pivot != k) {
            for (j = 0; j < PUMA560_NTASK; ++j) {
                double t = a[k + PUMA560_NTASK * j];
                a[k + PUMA560_NTASK * j] = a[pivot + PUMA560_NTASK * j];
                a[pivot + PUMA560_NTASK * j] = t;
            }
            det = -det;
        }
        det *= a[k + PUMA560_NTASK * k];
        for (i = k + 1; i < PUMA560_NTASK; ++i) {
            double f = a[i + PUMA560_NTASK * k] / a[k + PUMA560_NTASK * k];
            for (j = k + 1; j < PUMA560_NTASK; ++j) {
                a[i + PUMA560_NTASK * j] -= f * a[k + PUMA560_NTASK * j];
            }
        }
    }
    out[0] = det;
}

void puma560_manipulability(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    static const int rows[PUMA560_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_NQ];
    double gram[PUMA560_NTASK * PUMA560_NTASK];
    double w = 1.0;
    int i, j, k;
    puma560_jacobian(q, p, jac);
    for (i = 0; i < PUMA560_NTASK; ++i) {
        for (j = 0; j < PUMA560_NTASK; ++j) {
            double s = 0.0;
            for (k = 0; k < PUMA560_NQ; ++k) {
                s += jac[rows[i] + 6 * k] * jac[rows[j] + 6 * k];
            }
            gram[i + PUMA560_NTASK * j] = s;
        }
    }
    if (puma560_cholesky(PUMA560_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < PUMA560_NTASK; ++i) {
        w *= gram[i + PUMA560_NTASK * i];
    }
    out[0] = w;
}

int puma560_forward_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double tau[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    double mass[PUMA560_NQ * PUMA560_NQ];
    double bias[PUMA560_NQ];
    int i;
    if (!puma560_all_finite(PUMA560_NQ, q) || !puma560_all_finite(PUMA560_NQ, dq) || !puma560_all_finite(PUMA560_NQ, tau)) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            out[i] = 0.0;
        }
        return PUMA560_BAD_INPUT;
    }
    puma560_mass_matrix(q, p, mass);
    puma560_bias(q, dq, p, bias);
    if (puma560_cholesky(PUMA560_NQ, mass) != 0) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            out[i] = 0.0;
        }
        return PUMA560_NOT_POSITIVE;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        out[i] = tau[i] - bias[i];
    }
    puma560_cholesky_solve(PUMA560_NQ, mass, out);
    return PUMA560_OK;
}

static double puma560_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static double puma560_position_error(const double target[3], const double q[PUMA560_NQ], const double p[PUMA560_NP], double e[3])
{
    double r[3];
    puma560_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

int puma560_ik_numeric(const double target[3], const double q0[PUMA560_NQ], const double p[PUMA560_NP], int max_iterations, double tolerance, double q[PUMA560_NQ], double *residual)
{
    double e[3], e_new[3], y[3], a[9], cand[PUMA560_NQ];
    double jac[6 * PUMA560_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!puma560_all_finite(3, target) || !puma560_all_finite(PUMA560_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return PUMA560_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        q[i] = puma560_clamp(q0[i], puma560_q_lower[i], puma560_q_upper[i]);
    }
    norm = puma560_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        puma560_jacobian(q, p, jac);
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < 3; ++j) {
                double s = (i == j) ? lambda * lambda : 0.0;
                for (k = 0; k < PUMA560_NQ; ++k) {
                    s += jac[i + 6 * k] * jac[j + 6 * k];
                }
                a[i + 3 * j] = s;
            }
            y[i] = e[i];
        }
        if (puma560_cholesky(3, a) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        puma560_cholesky_solve(3, a, y);
        for (k = 0; k < PUMA560_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = puma560_clamp(q[k] + step, puma560_q_lower[k], puma560_q_upper[k]);
        }
        norm_new = puma560_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PUMA560_NQ; ++k) {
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
    return norm <= tolerance ? PUMA560_OK : PUMA560_NOT_CONVERGED;
}
