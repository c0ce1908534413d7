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
 *   operations: 1714 (add 643, mul 1061, div 0, calls 10)
 */
void puma560_coriolis_matrix(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = ((1.0/2.0))*x0;
    const double x2 = ((3.0/500.0))*x0;
    const double x3 = cos(q[1]);
    const double x4 = dq[0]*(-x2 + ((17.0/250.0))*x3);
    const double x5 = -(1.0/2.0)*dq[0]*x2 + ((17.0/500.0))*dq[0]*x3;
    const double x6 = x0*x5 + x1*x4;
    const double x7 = p[5]*x6;
    const double x8 = cos(q[2]);
    const double x9 = sin(q[2]);
    const double x10 = x0*x9;
    const double x11 = x3*x8;
    const double x12 = ((7.0/500.0))*x10 - (7.0/500.0)*x11;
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
    const double x31 = p[2]*dq[0]*x30;
    const double x32 = x31*x9;
    const double x33 = dq[0]*x11;
    const double x34 = p[2]*x0*x33;
    const double x35 = x32 + x34;
    const double x36 = p[6]*(-x10*x29 + x11*x29 + x12*x14 - (7.0/1000.0)*x16 - x21*x23 - x24*x28 + x35);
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
    const double x49 = ((19.0/1000.0))*x38 + ((19.0/1000.0))*x40;
    const double x50 = x23*x39;
    const double x51 = ((19.0/1000.0))*x27*x37 - (19.0/1000.0)*x44;
    const double x52 = x23*x37;
    const double x53 = -p[3]*x15 - p[4]*x22;
    const double x54 = dq[0]*x10;
    const double x55 = -x33 + x54;
    const double x56 = -p[3]*x55 - p[4]*x27;
    const double x57 = cos(q[4]);
    const double x58 = ((1.0/2.0))*x22*x56 + ((1.0/2.0))*x27*x53 - x35;
    const double x59 = sin(q[4]);
    const double x60 = ((1.0/2.0))*x15;
    const double x61 = ((1.0/2.0))*x55;
    const double x62 = p[2]*x3*x54 - x31*x8;
    const double x63 = x53*x61 + x56*x60 + x62;
    const double x64 = ((1.0/2.0))*dq[1];
    const double x65 = dq[2]*x22;
    const double x66 = x17*x64 + x19*x64 - (1.0/2.0)*x65;
    const double x67 = dq[2]*x60 + x10*x64 - x11*x64;
    const double x68 = p[4]*x13;
    const double x69 = p[0]*dq[0];
    const double x70 = p[2]*dq[1];
    const double x71 = p[1]*dq[0];
    const double x72 = x0*x0;
    const double x73 = x1*x70 + x1*(x0*x71 + x70) + x30*x71 + x69 + ((1.0/2.0))*x71*x72;
    const double x74 = ((1.0/2.0))*p[3]*x13*x22 - p[3]*x66 - p[4]*x67 - x60*x68 - x73;
    const double x75 = x37*x74 + x39*x63;
    const double x76 = x57*x58 + x59*x75;
    const double x77 = sin(q[5]);
    const double x78 = cos(q[5]);
    const double x79 = -x15;
    const double x80 = x59*x79;
    const double x81 = x22*x39*x57 - x80;
    const double x82 = x78*x81;
    const double x83 = ((4.0/125.0))*x22*x37*x77 - (4.0/125.0)*x82;
    const double x84 = dq[4] + x46;
    const double x85 = x77*x84;
    const double x86 = dq[3] + x33 - x54;
    const double x87 = x59*x86;
    const double x88 = x41*x57;
    const double x89 = -x87 + x88;
    const double x90 = x78*x89;
    const double x91 = x85 + x90;
    const double x92 = ((1.0/2.0))*x91;
    const double x93 = -(4.0/125.0)*x85 - (4.0/125.0)*x90;
    const double x94 = x47*x77;
    const double x95 = x82 - x94;
    const double x96 = ((1.0/2.0))*x95;
    const double x97 = ((4.0/125.0))*x78;
    const double x98 = x77*x81;
    const double x99 = -x47*x97 - (4.0/125.0)*x98;
    const double x100 = x77*x89;
    const double x101 = -x100 + x78*x84;
    const double x102 = ((1.0/2.0))*x101;
    const double x103 = -(4.0/125.0)*x100 + ((4.0/125.0))*x78*x84;
    const double x104 = x47*x78;
    const double x105 = -x104 - x98;
    const double x106 = ((1.0/2.0))*x105;
    const double x107 = -p[8]*x76 - p[9]*(-x102*x99 - x103*x106 + x76 + x83*x92 + x93*x96);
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
    const double x132 = x108*x78 + ((4.0/125.0))*x110*x78 - x111*x95 - x116*x83 - x120*x93 - x128*x129 + x131*x77;
    const double x133 = p[9]*x132;
    const double x134 = p[9]*(((1.0/2.0))*x103*x119 - x105*x111 - x108*x77 - x110*x129 + ((1.0/2.0))*x115*x99 - x128*x97 + x131*x78);
    const double x135 = p[8]*x108 + x133*x78 - x134*x77;
    const double x136 = -p[7]*(x23*x56 + x28*x53 - x32 - x34 + x41*x43 - x46*x48 + x49*x50 + x51*x52) + x107*x57 + x135*x59;
    const double x137 = x136 + x36;
    const double x138 = ((7.0/500.0))*x17;
    const double x139 = ((7.0/500.0))*x19;
    const double x140 = x138 + x139;
    const double x141 = p[6]*(-x14*x140 + x17*x29 + x19*x29 + x21*x60 + x24*x61 + x62 - (7.0/1000.0)*x65);
    const double x142 = x39*x67;
    const double x143 = ((1.0/2.0))*x79;
    const double x144 = p[7]*(-dq[3]*x48 - x130 + ((19.0/1000.0))*x142 + x143*x51 + x39*x74 + x48*x86);
    const double x145 = p[8]*x131 + x133*x77 + x134*x78 + x144;
    const double x146 = p[7]*(dq[3]*x43 + ((19.0/1000.0))*x109 - x143*x49 - x43*x86 + x75);
    const double x147 = -x107*x59 + x135*x57 + x146;
    const double x148 = -x145*x37 + x147*x39;
    const double x149 = x141 + x148;
    const double x150 = x137*x8 + x149*x9;
    const double x151 = p[5]*(-(1.0/2.0)*x3*x4 - x3*x5);
    const double x152 = -x137*x9 + x149*x8;
    const double x153 = dq[1]*x3;
    const double x154 = dq[1]*x0;
    const double x155 = ((2.0/125.0))*dq[0];
    const double x156 = ((3.0/500.0))*dq[1];
    const double x157 = ((1.0/125.0))*dq[0]*x30 + ((1.0/125.0))*dq[0]*x72 - x1*(((17.0/250.0))*dq[1] - x0*x155) - (3.0/1000.0)*x153 - (17.0/500.0)*x154 + ((1.0/2.0))*x3*(x155*x3 - x156) - x69;
    const double x158 = -(33.0/500.0)*x17 - (33.0/500.0)*x19;
    const double x159 = x145*x39 + x147*x37;
    const double x160 = ((33.0/500.0))*dq[1] + ((33.0/500.0))*dq[2];
    const double x161 = ((69.0/10000.0))*dq[1];
    const double x162 = ((3.0/20000.0))*dq[4];
    const double x163 = -(3.0/10000.0)*x117 - (3.0/10000.0)*x118;
    const double x164 = -x114;
    const double x165 = -(3.0/10000.0)*x112 - (3.0/10000.0)*x113;
    const double x166 = ((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x44 - (1.0/2500.0)*x45;
    const double x167 = ((3.0/40000.0))*dq[5];
    const double x168 = ((3.0/20000.0))*x82 - (3.0/20000.0)*x94;
    const double x169 = ((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x112 + ((1.0/25000.0))*x113;
    const double x170 = ((3.0/20000.0))*x85 + ((3.0/20000.0))*x90;
    const double x171 = ((1.0/25000.0))*x117 + ((1.0/25000.0))*x118;
    const double x172 = ((3.0/20000.0))*x77;
    const double x173 = ((4.0/125.0))*p[9]*x132 + ((3.0/20000.0))*x110*x78 + ((1.0/2.0))*x115*x168 + ((1.0/2.0))*x119*x170 - x128*x172 - x167*x95 - x169*x96 - x171*x92;
    const double x174 = -(3.0/20000.0)*x104 - (3.0/20000.0)*x98;
    const double x175 = -(3.0/20000.0)*x100 + ((3.0/20000.0))*x78*x84;
    const double x176 = ((3.0/20000.0))*x78;
    const double x177 = x102*x171 + x105*x167 + x106*x169 + x110*x172 - x116*x174 - x120*x175 + x128*x176 - (4.0/125.0)*x134;
    const double x178 = -(3.0/10000.0)*x122 + x123*x162 + x124*x166 + ((3.0/10000.0))*x127 - (1.0/2.0)*x163*x84 - (1.0/5000.0)*x164*x47 + x165*x52 - x173*x77 + x177*x78;
    const double x179 = ((3.0/10000.0))*x22*x39*x57 - (3.0/10000.0)*x80;
    const double x180 = x126*x59;
    const double x181 = x121*x57;
    const double x182 = dq[4]*x81;
    const double x183 = -(3.0/10000.0)*x87 + ((3.0/10000.0))*x88;
    const double x184 = -x102*x168 - x106*x170 + x174*x92 + x175*x96;
    const double x185 = -(1.0/2.0)*x166*x81 + ((1.0/2.0))*x179*x84 - (17.0/50000.0)*x180 - (17.0/50000.0)*x181 - (17.0/100000.0)*x182 - x183*x52 - x184 + ((1.0/5000.0))*x22*x37*x89;
    const double x186 = ((9.0/5000.0))*x44 - (9.0/5000.0)*x45;
    const double x187 = ((9.0/5000.0))*x38 + ((9.0/5000.0))*x40;
    const double x188 = ((9.0/10000.0))*x47;
    const double x189 = x178*x59 + x185*x57 - x186*x50 - x187*x52 + x188*x41 + ((9.0/10000.0))*x42*x46;
    const double x190 = -p[3]*x159 + x14*x158 + ((7.0/500.0))*x141 - x160*x23 + x161*x17 + x161*x19 + x189 - (69.0/10000.0)*x65;
    const double x191 = ((1.0/80.0))*x10 - (1.0/80.0)*x11;
    const double x192 = ((7.0/100.0))*dq[1] + ((7.0/100.0))*dq[2];
    const double x193 = p[6]*(-(7.0/200.0)*dq[1]*x10 + ((7.0/200.0))*dq[1]*x3*x8 - x12*x61 + ((1.0/2.0))*x140*x27 - (7.0/200.0)*x16 + ((1.0/2.0))*x22*(dq[0]*x138 + dq[0]*x139) - x60*(x192 - (7.0/500.0)*x33 + ((7.0/500.0))*x54) - x73);
    const double x194 = -(13.0/20000.0)*x10 + ((13.0/20000.0))*x3*x8;
    const double x195 = ((13.0/10000.0))*dq[3] + ((13.0/10000.0))*x33 - (13.0/10000.0)*x54;
    const double x196 = dq[3]*x42;
    const double x197 = x124*x183 - (1.0/2.0)*x163*x89 + ((1.0/2.0))*x164*x179 - (1.0/2.0)*x165*x81 - x173*x78 - x177*x77;
    const double x198 = -(11.0/5000.0)*x109 - (19.0/1000.0)*x146 + ((1.0/2.0))*x187*x79 - x194*x41 - x195*x50 - (11.0/10000.0)*x196 - x197 + ((9.0/10000.0))*x22*x39*x86;
    const double x199 = -dq[3]*x188 + ((9.0/5000.0))*x142 - x143*x186 + ((19.0/1000.0))*x144 + x178*x57 - x185*x59 + x188*x86 + x194*x46 - x195*x52;
    const double x200 = -p[4]*x159 + ((33.0/1000.0))*dq[1]*x0*x9 - (33.0/1000.0)*dq[1]*x11 + ((33.0/1000.0))*dq[2]*x15 - x14*x191 + ((1.0/2.0))*x15*x160 - (7.0/100.0)*x193 - x198*x37 + x199*x39 - (7.0/500.0)*x36;
    const double x201 = dq[0]*x0;
    const double x202 = p[3]*x136 + p[4]*x148 + ((7.0/100.0))*x141 - x158*x61 + x191*x28 + x198*x39 + x199*x37 + x23*(-(1.0/80.0)*x33 + ((1.0/80.0))*x54) - x60*(-(33.0/500.0)*x25 - (33.0/500.0)*x26);
    const double x203 = ((13.0/20000.0))*dq[1];
    const double x204 = x70*x9;
    const double x205 = p[6]*(x192 + x204);
    const double x206 = ((1.0/2.0))*x39;
    const double x207 = x206*x51;
    const double x208 = x204 + x68;
    const double x209 = -x208;
    const double x210 = x70*x8;
    const double x211 = -p[3]*x13 - x210;
    const double x212 = p[2]*x201;
    const double x213 = ((1.0/2.0))*x25 + ((1.0/2.0))*x26;
    const double x214 = -(1.0/2.0)*x33 + ((1.0/2.0))*x54;
    const double x215 = p[3]*x213 - (1.0/2.0)*p[3]*x27 + p[4]*x214 + p[4]*x61;
    const double x216 = -x212 - x215;
    const double x217 = x211*x39 + x216*x37;
    const double x218 = x209*x57 + x217*x59;
    const double x219 = x39*x77;
    const double x220 = x37*x57;
    const double x221 = -(4.0/125.0)*x219 - x220*x97;
    const double x222 = x219 + x220*x78;
    const double x223 = ((1.0/2.0))*x222;
    const double x224 = -x129*x220 + ((4.0/125.0))*x39*x78;
    const double x225 = x102*x224;
    const double x226 = -x220*x77 + x39*x78;
    const double x227 = ((1.0/2.0))*x226;
    const double x228 = x103*x227;
    const double x229 = -p[8]*x218 - p[9]*(x218 + x221*x92 + x223*x93 - x225 - x228);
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
    const double x244 = x111*x222 + x116*x221 + x129*x242 - (4.0/125.0)*x235*x78 + x243*x93;
    const double x245 = x230*x78 + x232*x77 - x244;
    const double x246 = p[9]*x245;
    const double x247 = -(1.0/2.0)*x103*x37*x59 + x111*x226 - (1.0/2.0)*x115*x224 + x129*x235 + x242*x97;
    const double x248 = p[9]*(-x230*x77 + x232*x78 - x247);
    const double x249 = p[8]*x230 + x246*x78 - x248*x77;
    const double x250 = -p[7]*(-x207 - x208 + ((19.0/2000.0))*x37*x41 + ((1.0/2.0))*x37*x49 + ((19.0/2000.0))*x39*x46) + x229*x57 + x249*x59;
    const double x251 = x205 + x250;
    const double x252 = x251*x9;
    const double x253 = p[6]*x210;
    const double x254 = ((19.0/2000.0))*x39;
    const double x255 = dq[3]*x254 + ((19.0/1000.0))*x240 - x254*x86;
    const double x256 = p[7]*(x216*x39 - x231 + x255);
    const double x257 = p[8]*x232 + x246*x77 + x248*x78 + x256;
    const double x258 = x257*x37;
    const double x259 = ((19.0/2000.0))*x37;
    const double x260 = dq[3]*x259 + ((19.0/1000.0))*x234 - x259*x86;
    const double x261 = p[7]*(x217 + x260);
    const double x262 = -x229*x59 + x249*x57 + x261;
    const double x263 = -x253 - x258 + x262*x39;
    const double x264 = x251*x8 + x263*x9;
    const double x265 = dq[1]*p[5];
    const double x266 = dq[0]*x3;
    const double x267 = -(17.0/250.0)*x201 - (3.0/500.0)*x266;
    const double x268 = x257*x39 + x262*x37;
    const double x269 = x176*x220 + ((3.0/20000.0))*x219;
    const double x270 = x37*x59;
    const double x271 = ((1.0/50000.0))*x270;
    const double x272 = -(1.0/2.0)*x115*x269 + x167*x222 + x169*x223 - (1.0/2.0)*x170*x37*x59 + x172*x242 - (3.0/20000.0)*x235*x78 + x271*x91;
    const double x273 = ((4.0/125.0))*p[9]*x245 - x272;
    const double x274 = -x172*x220 + ((3.0/20000.0))*x39*x78;
    const double x275 = x101*x271 - x116*x274 + x167*x226 + x169*x227 + x172*x235 - x175*x243 + x176*x242;
    const double x276 = -(4.0/125.0)*x248 + x275;
    const double x277 = x162*x270 - (1.0/5000.0)*x164*x39 + x165*x206 + x166*x243 + ((3.0/10000.0))*x239 - (3.0/10000.0)*x241*x57 - (3.0/20000.0)*x37*x59*x84;
    const double x278 = -x273*x77 + x276*x78 - x277;
    const double x279 = x241*x59;
    const double x280 = x238*x57;
    const double x281 = dq[4]*x220;
    const double x282 = -x102*x269 - x170*x227 + x175*x223 + x274*x92;
    const double x283 = -(1.0/2.0)*x166*x220 + ((1.0/2.0))*x183*x39 - (17.0/50000.0)*x279 - (17.0/50000.0)*x280 - (17.0/100000.0)*x281 - x282 + ((3.0/20000.0))*x37*x57*x84 - (1.0/5000.0)*x39*x89;
    const double x284 = ((9.0/10000.0))*x39;
    const double x285 = -x186*x236 + x187*x206 + x283*x57 - x284*x41 + ((9.0/10000.0))*x37*x46;
    const double x286 = x278*x59 + x285;
    const double x287 = ((69.0/10000.0))*x25 + ((69.0/10000.0))*x26;
    const double x288 = -p[3]*x268 - (7.0/500.0)*x253 + x286 + x287;
    const double x289 = -x273*x78 - x276*x77;
    const double x290 = ((3.0/20000.0))*x89;
    const double x291 = ((3.0/20000.0))*x164*x220 - (1.0/2.0)*x165*x37*x57 - (1.0/2.0)*x183*x37*x59 + x270*x290;
    const double x292 = ((11.0/10000.0))*x125 + x195*x236 + ((11.0/5000.0))*x234 + x291 - (9.0/10000.0)*x37*x86;
    const double x293 = -(19.0/1000.0)*x261 - x289 - x292;
    const double x294 = dq[3]*x284 + x195*x206 + ((9.0/5000.0))*x240 - x283*x59 - x284*x86;
    const double x295 = ((19.0/1000.0))*x256 + x278*x57 + x294;
    const double x296 = -(7.0/100.0)*dq[0]*x3*x8 + ((7.0/100.0))*x54;
    const double x297 = p[6]*(-x212 - x296);
    const double x298 = -(239.0/4000.0)*dq[0]*x0*x9 + ((239.0/4000.0))*x33;
    const double x299 = -p[4]*x268 - (7.0/500.0)*x205 - x293*x37 + x295*x39 - (7.0/100.0)*x297 - x298;
    const double x300 = p[3]*x250 + p[4]*(-x258 + x262*x39) - (7.0/100.0)*x253 + x293*x39 + x295*x37;
    const double x301 = ((13.0/20000.0))*x25 + ((13.0/20000.0))*x26;
    const double x302 = ((1.0/5000.0))*x125 + ((1.0/2500.0))*x234 + x291;
    const double x303 = ((1.0/25000.0))*x279 + ((1.0/25000.0))*x280 + ((1.0/50000.0))*x281 + x282;
    const double x304 = p[6]*x192;
    const double x305 = p[3]*x44;
    const double x306 = -x215;
    const double x307 = -x305 + x306*x37;
    const double x308 = -x307*x59 + x57*x68;
    const double x309 = p[8]*x308 - p[9]*(((1.0/2.0))*x221*x91 + ((1.0/2.0))*x222*x93 - x225 - x228 - x308);
    const double x310 = x307*x57 + x59*x68;
    const double x311 = p[3]*x38 + x306*x39;
    const double x312 = -x244 + x310*x78 + x311*x77;
    const double x313 = p[9]*x312;
    const double x314 = p[9]*(-x247 - x310*x77 + x311*x78);
    const double x315 = p[8]*x310 + x313*x78 - x314*x77;
    const double x316 = -p[7]*(-x207 + x236*x49 + x254*x46 + x259*x41 - x68) + x309*x57 + x315*x59;
    const double x317 = x304 + x316;
    const double x318 = p[7]*(x255 + x311);
    const double x319 = p[8]*x311 + x313*x77 + x314*x78 + x318;
    const double x320 = p[7]*(x260 - x305 + x306*x37);
    const double x321 = -x309*x59 + x315*x57 + x320;
    const double x322 = -x319*x37 + x321*x39;
    const double x323 = x317*x8 + x322*x9;
    const double x324 = -x317*x9 + x322*x8;
    const double x325 = x319*x39 + x321*x37;
    const double x326 = ((4.0/125.0))*p[9]*x312 - x272;
    const double x327 = x275 - (4.0/125.0)*x314;
    const double x328 = -x277 - x326*x77 + x327*x78;
    const double x329 = x285 + x328*x59;
    const double x330 = -p[3]*x325 + x287 + x329;
    const double x331 = -x326*x78 - x327*x77;
    const double x332 = -x292 - (19.0/1000.0)*x320 - x331;
    const double x333 = x294 + ((19.0/1000.0))*x318 + x328*x57;
    const double x334 = -p[6]*x296;
    const double x335 = -p[4]*x325 - x298 - (7.0/500.0)*x304 - x332*x37 + x333*x39 - (7.0/100.0)*x334;
    const double x336 = p[3]*x316 + p[4]*x322 + x332*x39 + x333*x37;
    const double x337 = ((2.0/125.0))*x77;
    const double x338 = ((1.0/2.0))*x59;
    const double x339 = x338*x77;
    const double x340 = x338*x78;
    const double x341 = p[9]*(-x101*x337*x59 - x103*x339 - x340*x93 + ((2.0/125.0))*x59*x78*x91);
    const double x342 = x111*x77;
    const double x343 = -(1.0/2.0)*x38 - (1.0/2.0)*x40;
    const double x344 = ((1.0/2.0))*x57;
    const double x345 = ((1.0/2.0))*x44 - (1.0/2.0)*x45;
    const double x346 = -dq[4]*x344 + x345*x57;
    const double x347 = ((1.0/2.0))*x103*x57 + ((2.0/125.0))*x115*x59*x77 - x129*x343 - x342*x59 - x346*x97;
    const double x348 = p[9]*x77;
    const double x349 = ((2.0/125.0))*dq[5]*x59*x78 - (2.0/125.0)*x115*x59*x78 - x129*x346 + ((4.0/125.0))*x343*x78 - x344*x93;
    const double x350 = p[9]*x349*x78 - x347*x348;
    const double x351 = -x341*x57 + x350*x59;
    const double x352 = p[9]*x78;
    const double x353 = x347*x352 + x348*x349;
    const double x354 = x341*x59 + x350*x57;
    const double x355 = -x353*x37 + x354*x39;
    const double x356 = x351*x8 + x355*x9;
    const double x357 = -x351*x9 + x355*x8;
    const double x358 = x353*x39 + x354*x37;
    const double x359 = ((3.0/40000.0))*x91;
    const double x360 = ((3.0/40000.0))*x101;
    const double x361 = x170*x339 + x175*x340 - x359*x59*x77 - x360*x59*x78;
    const double x362 = x166*x338 + ((17.0/100000.0))*x237 - (17.0/50000.0)*x345*x59 + x361 - (3.0/20000.0)*x59*x84;
    const double x363 = x167*x78;
    const double x364 = ((3.0/40000.0))*x115;
    const double x365 = x364*x78;
    const double x366 = ((1.0/50000.0))*x57;
    const double x367 = ((4.0/125.0))*p[9];
    const double x368 = x169*x340 + x170*x344 - x172*x346 + x176*x343 + x349*x367 + x363*x59 - x365*x59 - x366*x91;
    const double x369 = x167*x77;
    const double x370 = x101*x366 + x169*x339 + x172*x343 - x175*x344 + x176*x346 - x347*x367 - x364*x59*x77 + x369*x59;
    const double x371 = -x162*x57 - x166*x344 + ((3.0/10000.0))*x345*x57 - x368*x77 + x370*x78 + ((3.0/20000.0))*x57*x84;
    const double x372 = x362*x57 + x371*x59;
    const double x373 = -p[3]*x358 + x372;
    const double x374 = -(3.0/20000.0)*x164*x59 + x165*x338 - (1.0/2.0)*x183*x57 + x290*x57 - x368*x78 - x370*x77;
    const double x375 = -x374 - (17.0/20000.0)*x38 - (17.0/20000.0)*x40;
    const double x376 = -x362*x59 + x371*x57 + ((13.0/20000.0))*x44 - (13.0/20000.0)*x45;
    const double x377 = -p[4]*x358 - x37*x375 + x376*x39;
    const double x378 = p[3]*x351 + p[4]*x355 + x37*x376 + x375*x39;
    const double x379 = -(1.0/2.0)*x112 - (1.0/2.0)*x113;
    const double x380 = ((2.0/125.0))*x115*x77 - x129*x379 - x342;
    const double x381 = -x111*x78 + ((2.0/125.0))*x115*x78 - x379*x97;
    const double x382 = -x348*x381 + x352*x380;
    const double x383 = ((1.0/2.0))*x78;
    const double x384 = p[9]*(-(2.0/125.0)*x101*x78 - x103*x383 - x337*x91 + ((1.0/2.0))*x77*x93);
    const double x385 = x382*x59 - x384*x57;
    const double x386 = x348*x380 + x352*x381;
    const double x387 = x382*x57 + x384*x59;
    const double x388 = -x37*x386 + x387*x39;
    const double x389 = x385*x8 + x388*x9;
    const double x390 = -x385*x9 + x388*x8;
    const double x391 = x37*x387 + x386*x39;
    const double x392 = ((1.0/2.0))*x77;
    const double x393 = -x170*x383 + x175*x392 + x359*x78 - x360*x77;
    const double x394 = -x393 + ((11.0/50000.0))*x59*x86 - (11.0/50000.0)*x88;
    const double x395 = ((4.0/125.0))*p[9]*x380 + ((3.0/40000.0))*x115*x77 - x169*x392 - x172*x379 - x369;
    const double x396 = x169*x383 + x176*x379 + x363 - x365 - x367*x381;
    const double x397 = -(1.0/5000.0)*x112 - (1.0/5000.0)*x113 - x395*x77 + x396*x78;
    const double x398 = x394*x57 + x397*x59;
    const double x399 = -p[3]*x391 + x398;
    const double x400 = x395*x78 + x396*x77;
    const double x401 = -x394*x59 + x397*x57;
    const double x402 = -p[4]*x391 - x37*x400 + x39*x401;
    const double x403 = p[3]*x385 + p[4]*x388 + x37*x401 + x39*x400;
    const double x404 = -(1.0/50000.0)*x100 + ((1.0/50000.0))*x78*x84;
    const double x405 = -(1.0/50000.0)*x85 - (1.0/50000.0)*x90;
    const double x406 = x404*x78 - x405*x77;
    const double x407 = x406*x59;
    const double x408 = x404*x77 + x405*x78;
    const double x409 = -x37*x408 + x39*x406*x57;
    const double x410 = x220*x406 + x39*x408;
    out[0] = -p[0]*(-x0*(x150 + x7) + x3*(x151 + x152)) - x0*(-p[1]*x150 + ((3.0/500.0))*p[5]*x157 + ((2.0/125.0))*p[5]*x6 - (29.0/400.0)*x153 - x190*x9 + x200*x8) - x3*(-p[2]*(x159 + x193) + p[1]*x152 - (17.0/250.0)*p[5]*x157 - (2.0/125.0)*x151 + ((933.0/2000.0))*x154 + x190*x8 + x200*x9);
    out[1] = p[2]*x150 - (3.0/500.0)*x151 + ((197.0/500.0))*x201*x3 + x202 + ((17.0/250.0))*x7;
    out[2] = x202;
    out[3] = ((13.0/20000.0))*dq[2]*x22 - x17*x203 - x189 - x19*x203;
    out[4] = -(1.0/2500.0)*x109 - (1.0/5000.0)*x196 - x197;
    out[5] = ((1.0/25000.0))*x180 + ((1.0/25000.0))*x181 + ((1.0/50000.0))*x182 + x184;
    out[6] = -p[0]*(-x0*(-p[5]*x156 + x264) + x3*(-(17.0/250.0)*dq[1]*p[5] - x252 + x263*x8)) - x0*(-p[1]*x264 + ((3.0/500.0))*p[5]*x267 - (3.0/31250.0)*x265 - (29.0/400.0)*x266 - x288*x9 + x299*x8) - x3*(-p[2]*(x268 + x297) + p[1]*(-x252 + x263*x8) - (17.0/250.0)*p[5]*x267 + ((933.0/2000.0))*x201 + ((17.0/15625.0))*x265 + x288*x8 + x299*x9);
    out[7] = p[2]*x264 + x300;
    out[8] = x300;
    out[9] = -x286 - x301;
    out[10] = -x289 - x302;
    out[11] = x303;
    out[12] = -p[0]*(-x0*x323 + x3*x324) - x0*(-p[1]*x323 - x330*x9 + x335*x8) - x3*(-p[2]*(x325 + x334) + p[1]*x324 + x330*x8 + x335*x9);
    out[13] = p[2]*x323 + x336;
    out[14] = x336;
    out[15] = -x301 - x329;
    out[16] = -x302 - x331;
    out[17] = x303;
    out[18] = -p[0]*(-x0*x356 + x3*x357) - x0*(-p[1]*x356 - x373*x9 + x377*x8) - x3*(-p[2]*x358 + p[1]*x357 + x373*x8 + x377*x9);
    out[19] = p[2]*x356 + x378;
    out[20] = x378;
    out[21] = -x372;
    out[22] = -x374 - (1.0/5000.0)*x38 - (1.0/5000.0)*x40;
    out[23] = -(1.0/50000.0)*x237 + ((1.0/25000.0))*x345*x59 - x361;
    out[24] = -p[0]*(-x0*x389 + x3*x390) - x0*(-p[1]*x389 - x399*x9 + x402*x8) - x3*(-p[2]*x391 + p[1]*x390 + x399*x8 + x402*x9);
    out[25] = p[2]*x389 + x403;
    out[26] = x403;
    out[27] = -x398;
    out[28] = x400;
    out[29] = x393 - (1.0/50000.0)*x87 + ((1.0/50000.0))*x88;
    out[30] = -x0*(-x407*x9 + x409*x8) - x3*(x407*x8 + x409*x9);
    out[31] = x410;
    out[32] = x410;
    out[33] = -x407;
    out[34] = x408;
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
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need [kg m^2 (columns 1..n), N m (column n+1)]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1329 (add 524, mul 789, div 0, calls 16)
 */
void puma560_mass_matrix_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ*(PUMA560_NQ+1)])
{
    const double x0 = sin(q[1]);
    const double x1 = p[0]*x0;
    const double x2 = ((2.0/125.0))*x0;
    const double x3 = x1 - x2;
    const double x4 = p[5]*x3;
    const double x5 = cos(q[2]);
    const double x6 = sin(q[2]);
    const double x7 = cos(q[1]);
    const double x8 = x6*x7;
    const double x9 = ((7.0/500.0))*x8;
    const double x10 = x0*x5;
    const double x11 = ((7.0/500.0))*x10;
    const double x12 = p[1]*x0;
    const double x13 = x1 + x12;
    const double x14 = p[0]*x7;
    const double x15 = -p[1]*x7 - x14;
    const double x16 = x13*x5 - x15*x6;
    const double x17 = p[6]*(x11 + x16 + x9);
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
    const double x28 = p[2]*x7 - p[3]*x26 - p[4]*x27;
    const double x29 = x21*x22 + x23*x28;
    const double x30 = x18*x19 + x20*x29;
    const double x31 = -p[8]*x30 - p[9]*x30;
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
    const double x44 = p[9]*x43;
    const double x45 = ((4.0/125.0))*x36;
    const double x46 = p[9]*(-x32*x36 - x33*x40 + x33*x42 + x34*x45);
    const double x47 = p[8]*x32 + x33*x44 - x36*x46;
    const double x48 = -p[7]*x18 + x19*x31 + x20*x47;
    const double x49 = x17 + x48;
    const double x50 = ((7.0/500.0))*x25;
    const double x51 = ((7.0/500.0))*x24;
    const double x52 = p[6]*(x22 - x50 + x51);
    const double x53 = ((19.0/1000.0))*x21;
    const double x54 = p[7]*(x21*x28 + x27*x53 - x41);
    const double x55 = p[8]*x42 + x33*x46 + x36*x44 + x54;
    const double x56 = ((19.0/1000.0))*x23;
    const double x57 = p[7]*(x27*x56 + x29);
    const double x58 = x19*x47 - x20*x31 + x57;
    const double x59 = x21*x58 - x23*x55;
    const double x60 = x52 + x59;
    const double x61 = x49*x5 + x6*x60;
    const double x62 = p[5]*(-x14 + ((2.0/125.0))*x7);
    const double x63 = -x49*x6 + x5*x60;
    const double x64 = ((3.0/500.0))*x0;
    const double x65 = -x64 + ((17.0/250.0))*x7;
    const double x66 = x21*x55 + x23*x58;
    const double x67 = ((17.0/50000.0))*x19;
    const double x68 = x21*x27;
    const double x69 = ((17.0/50000.0))*x20;
    const double x70 = -x37*x67 - x68*x69;
    const double x71 = ((3.0/20000.0))*x33;
    const double x72 = ((3.0/20000.0))*x36;
    const double x73 = ((4.0/125.0))*p[9]*x43 - x34*x71 - x39*x72;
    const double x74 = ((3.0/20000.0))*x33*x39 - x34*x72 - (4.0/125.0)*x46;
    const double x75 = ((3.0/10000.0))*x19*x21*x27 + x33*x74 - x36*x73 - (3.0/10000.0)*x38;
    const double x76 = x19*x70 + x20*x75;
    const double x77 = -p[3]*x66 + ((69.0/5000.0))*x24 - (69.0/5000.0)*x25 + ((7.0/500.0))*x52 + x76;
    const double x78 = ((33.0/500.0))*x10;
    const double x79 = ((33.0/500.0))*x8;
    const double x80 = p[2]*x7;
    const double x81 = ((7.0/100.0))*x10;
    const double x82 = ((7.0/100.0))*x8;
    const double x83 = p[6]*(x80 + x81 + x82);
    const double x84 = x33*x73 - (11.0/5000.0)*x34 + x36*x74 - (19.0/1000.0)*x57;
    const double x85 = x19*x75 - x20*x70 + ((19.0/1000.0))*x54 + ((9.0/5000.0))*x68;
    const double x86 = -p[4]*x66 - (7.0/500.0)*x17 + x21*x85 - x23*x84 - x78 - x79 - (7.0/100.0)*x83;
    const double x87 = ((17.0/250.0))*p[5];
    const double x88 = p[3]*x48 + p[4]*x59 + x21*x84 + x23*x85 + ((7.0/100.0))*x52;
    const double x89 = ((13.0/10000.0))*x24;
    const double x90 = ((1.0/25000.0))*x19;
    const double x91 = ((1.0/25000.0))*x20;
    const double x92 = ((3.0/500.0))*p[5];
    const double x93 = p[2]*x5;
    const double x94 = p[6]*x93;
    const double x95 = -p[3] - x93;
    const double x96 = p[2]*x6;
    const double x97 = p[4] + x96;
    const double x98 = x21*x97;
    const double x99 = x19*x95 + x20*x98;
    const double x100 = -p[8]*x99 - p[9]*x99;
    const double x101 = x19*x98 - x20*x95;
    const double x102 = x23*x97;
    const double x103 = x19*x23;
    const double x104 = x103*x45 - (4.0/125.0)*x21*x33;
    const double x105 = p[9]*(x101*x33 - x102*x36 - x104);
    const double x106 = x103*x35 + ((4.0/125.0))*x21*x36;
    const double x107 = p[9]*(-x101*x36 - x102*x33 - x106);
    const double x108 = p[8]*x101 + x105*x33 - x107*x36;
    const double x109 = -p[7]*x95 + x100*x19 + x108*x20;
    const double x110 = x109 + x94;
    const double x111 = x110*x6;
    const double x112 = x96 + (7.0/100.0);
    const double x113 = p[6]*x112;
    const double x114 = -(19.0/1000.0)*x23;
    const double x115 = p[7]*(-x102 - x114);
    const double x116 = -p[8]*x102 + x105*x36 + x107*x33 + x115;
    const double x117 = -x53;
    const double x118 = p[7]*(x117 + x98);
    const double x119 = -x100*x20 + x108*x19 + x118;
    const double x120 = -x116*x23 + x119*x21;
    const double x121 = x113 + x120;
    const double x122 = x110*x5 + x121*x6;
    const double x123 = x20*x67;
    const double x124 = x123*x23;
    const double x125 = ((3.0/10000.0))*x103;
    const double x126 = -x103*x72 + x21*x71;
    const double x127 = ((4.0/125.0))*x105 + x126;
    const double x128 = x103*x71 + x21*x72;
    const double x129 = -(4.0/125.0)*x107 + x128;
    const double x130 = x125 - x127*x36 + x129*x33;
    const double x131 = x130*x20;
    const double x132 = x116*x21 + x119*x23;
    const double x133 = -p[3]*x132 + ((7.0/500.0))*p[6]*x112 - x124 + x131;
    const double x134 = ((11.0/5000.0))*x21;
    const double x135 = x127*x33 + x129*x36;
    const double x136 = -(19.0/1000.0)*x118 + x134 + x135;
    const double x137 = ((9.0/5000.0))*x23;
    const double x138 = x137 + ((17.0/50000.0))*x20*x20*x23;
    const double x139 = ((19.0/1000.0))*x115 + x130*x19 + x138;
    const double x140 = -p[4]*x132 - x136*x23 + x139*x21 - (7.0/500.0)*x94;
    const double x141 = p[3]*x109 + p[4]*x120 + ((7.0/100.0))*x113 + x136*x21 + x139*x23;
    const double x142 = -x124;
    const double x143 = ((1.0/2500.0))*x21;
    const double x144 = x23*x91;
    const double x145 = p[3]*x19;
    const double x146 = p[4]*x21;
    const double x147 = x145 - x146*x20;
    const double x148 = p[8]*x147 + p[9]*x147;
    const double x149 = p[3]*x20;
    const double x150 = x146*x19;
    const double x151 = x149 + x150;
    const double x152 = p[4]*x23;
    const double x153 = p[9]*(-x104 + x151*x33 - x152*x36);
    const double x154 = p[9]*(-x106 - x151*x36 - x152*x33);
    const double x155 = p[8]*x151 + x153*x33 - x154*x36;
    const double x156 = p[3]*p[7] + x148*x19 + x155*x20;
    const double x157 = ((7.0/100.0))*p[6];
    const double x158 = p[7]*(-x114 - x152);
    const double x159 = -p[8]*x152 + x153*x36 + x154*x33 + x158;
    const double x160 = p[7]*(x117 + x146);
    const double x161 = -x148*x20 + x155*x19 + x160;
    const double x162 = -x159*x23 + x161*x21;
    const double x163 = x157 + x162;
    const double x164 = x156*x5 + x163*x6;
    const double x165 = -x156*x6 + x163*x5;
    const double x166 = x126 + ((4.0/125.0))*x153;
    const double x167 = x128 - (4.0/125.0)*x154;
    const double x168 = x125 - x166*x36 + x167*x33;
    const double x169 = x168*x20;
    const double x170 = x159*x21 + x161*x23;
    const double x171 = -p[3]*x170 + ((49.0/50000.0))*p[6] - x124 + x169;
    const double x172 = x166*x33 + x167*x36;
    const double x173 = x134 - (19.0/1000.0)*x160 + x172;
    const double x174 = x138 + ((19.0/1000.0))*x158 + x168*x19;
    const double x175 = -p[4]*x170 - x173*x23 + x174*x21;
    const double x176 = p[3]*x156 + p[4]*x162 + ((49.0/10000.0))*p[6] + x173*x21 + x174*x23;
    const double x177 = ((4.0/125.0))*p[9];
    const double x178 = x177*x36*x36;
    const double x179 = x177*x33*x33;
    const double x180 = x178*x20 + x179*x20;
    const double x181 = x180*x23;
    const double x182 = p[1]*x181;
    const double x183 = x180*x21;
    const double x184 = ((3.0/10000.0))*x20;
    const double x185 = ((16.0/15625.0))*p[9];
    const double x186 = x185*x36;
    const double x187 = x186*x20 + x20*x72;
    const double x188 = x185*x33;
    const double x189 = -x188*x20 - x20*x71;
    const double x190 = -x184 - x187*x36 + x189*x33;
    const double x191 = ((17.0/50000.0))*x19*x19 - x190*x20;
    const double x192 = -p[3]*x183 - x191 + (-13.0/10000.0);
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
    const double x207 = x206 + (1.0/2500.0);
    const double x208 = -x152*x19*x197 + x19*x203*x21 - x207*x23;
    const double x209 = x103*x203 + x149*x197 + x150*x197 + x207*x21;
    const double x210 = x21*x91;
    const double x211 = puma560_sign(dq[0]);
    const double x212 = p[10]*x7;
    const double x213 = ((2.0/125.0))*dq[0]*x7;
    const double x214 = ((3.0/500.0))*dq[1];
    const double x215 = x213 - x214;
    const double x216 = -dq[0]*x64 + ((17.0/250.0))*dq[0]*x7;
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
    const double x229 = -dq[0]*x50 + ((7.0/100.0))*dq[2] + x218 + x228;
    const double x230 = dq[0]*x10;
    const double x231 = dq[0]*x8;
    const double x232 = -x230 - x231;
    const double x233 = dq[0]*x81 + dq[0]*x82;
    const double x234 = p[10]*x0;
    const double x235 = x223*x7*x7;
    const double x236 = p[2]*dq[1];
    const double x237 = dq[0]*x12 + x236;
    const double x238 = -p[2]*x235 + p[1]*dq[0]*dq[1]*x0 - dq[1]*x237 - x234;
    const double x239 = x238*x6;
    const double x240 = p[6]*(((7.0/500.0))*dq[0]*dq[1]*x5*x7 - dq[1]*x218 - (7.0/500.0)*x222 + x226 + x227*x229 - x232*x233 - x239);
    const double x241 = x21*x227;
    const double x242 = x23*x232;
    const double x243 = x241 - x242;
    const double x244 = -x227*x53 + ((19.0/1000.0))*x23*x232;
    const double x245 = x21*x232;
    const double x246 = x227*x23 + x245;
    const double x247 = x227*x56 + x232*x53;
    const double x248 = x227*x227;
    const double x249 = -p[3]*x221 - p[4]*x232;
    const double x250 = p[4]*x248 + x226 - x232*x249 - x239;
    const double x251 = -x250;
    const double x252 = x225*x6 + x238*x5;
    const double x253 = -p[3]*x248 + x221*x249 + x252;
    const double x254 = dq[1]*x230;
    const double x255 = dq[1]*x231;
    const double x256 = dq[2]*x232;
    const double x257 = x254 + x255 - x256;
    const double x258 = dq[1]*x219 - dq[1]*x220 + x222;
    const double x259 = p[0]*x223;
    const double x260 = dq[0]*x0;
    const double x261 = p[1]*x235 + x236*x260 + x237*x260 + x259;
    const double x262 = p[3]*x227*x232 - p[3]*x257 - p[4]*x221*x227 - p[4]*x258 - x261;
    const double x263 = x21*x253 + x23*x262;
    const double x264 = x19*x251 + x20*x263;
    const double x265 = dq[4] + x243;
    const double x266 = x265*x36;
    const double x267 = dq[3] - x219 + x220;
    const double x268 = x19*x246;
    const double x269 = -x20*x267 + x268;
    const double x270 = x269*x33;
    const double x271 = x266 + x270;
    const double x272 = -(4.0/125.0)*x266 - (4.0/125.0)*x270;
    const double x273 = x269*x36;
    const double x274 = x265*x33 - x273;
    const double x275 = ((4.0/125.0))*x265*x33 - (4.0/125.0)*x273;
    const double x276 = -p[8]*x264 - p[9]*(x264 + x271*x272 - x274*x275);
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
    const double x296 = -x271*x281 - x272*x285 + x277*x33 + ((4.0/125.0))*x280*x33 - x293*x45 + x295*x36;
    const double x297 = p[9]*x296;
    const double x298 = -x274*x281 + x275*x285 - x277*x36 - x280*x45 - x293*x35 + x295*x33;
    const double x299 = p[9]*x298;
    const double x300 = p[8]*x277 + x297*x33 - x299*x36;
    const double x301 = -p[7]*(-x243*x244 + x246*x247 - x250) + x19*x276 + x20*x300;
    const double x302 = x240 + x301;
    const double x303 = dq[0]*x11;
    const double x304 = dq[0]*x9;
    const double x305 = x303 + x304;
    const double x306 = dq[1]*x303 + dq[1]*x304 + x221*x233 - x227*x305 + x252 - (7.0/500.0)*x256;
    const double x307 = p[6]*x306;
    const double x308 = p[7]*(x21*x262 + x244*x267 + x258*x53 + ((19.0/1000.0))*x289 - x294);
    const double x309 = p[8]*x295 + x297*x36 + x299*x33 + x308;
    const double x310 = p[7]*(-x247*x267 + x258*x56 + x263 + ((19.0/1000.0))*x278);
    const double x311 = x19*x300 - x20*x276 + x310;
    const double x312 = x21*x311 - x23*x309;
    const double x313 = x307 + x312;
    const double x314 = x302*x5 + x313*x6;
    const double x315 = dq[0]*x2;
    const double x316 = ((17.0/250.0))*dq[1] - x315;
    const double x317 = -dq[0]*x216*x7 - dq[1]*x315 - dq[1]*x316 - x234;
    const double x318 = p[5]*x317;
    const double x319 = -x302*x6 + x313*x5;
    const double x320 = dq[0]*x7;
    const double x321 = dq[0]*x215*x7 - (17.0/250.0)*dq[1]*x260 - x214*x320 - x259 - x260*x316;
    const double x322 = -dq[0]*x78 - dq[0]*x79;
    const double x323 = x21*x309 + x23*x311;
    const double x324 = ((33.0/500.0))*dq[1];
    const double x325 = ((33.0/500.0))*dq[2] + x324;
    const double x326 = x137*x227 + ((9.0/5000.0))*x245;
    const double x327 = ((1.0/2500.0))*dq[4] + x143*x227 - (1.0/2500.0)*x242;
    const double x328 = -x184*x267 + ((3.0/10000.0))*x268;
    const double x329 = dq[4]*x269;
    const double x330 = ((3.0/20000.0))*x265*x33 - x269*x72;
    const double x331 = x265*x72 + x269*x71;
    const double x332 = x271*x330 - x274*x331;
    const double x333 = x265*x328 - x269*x327 - x286*x67 - x291*x69 - (17.0/50000.0)*x329 - x332;
    const double x334 = -x184*x246 - (3.0/10000.0)*x282;
    const double x335 = ((3.0/20000.0))*dq[5];
    const double x336 = ((1.0/25000.0))*dq[5] + x267*x90 + ((1.0/25000.0))*x283;
    const double x337 = ((4.0/125.0))*p[9]*x296 - x271*x335 - x271*x336 + ((3.0/20000.0))*x280*x33 + x285*x331 - x293*x72;
    const double x338 = -x177*x298 + x274*x335 + x274*x336 + x280*x72 - x285*x330 + x293*x71;
    const double x339 = -x184*x286 - x265*x334 + x287*x327 + ((3.0/10000.0))*x288 + ((3.0/10000.0))*x292 + x33*x338 - x337*x36;
    const double x340 = -x137*x232 + ((9.0/5000.0))*x241;
    const double x341 = x19*x333 + x20*x339 + x243*x326 - x246*x340;
    const double x342 = -p[3]*x323 + x227*x322 - x232*x325 + ((69.0/5000.0))*x254 + ((69.0/5000.0))*x255 - (69.0/5000.0)*x256 + ((7.0/500.0))*x307 + x341;
    const double x343 = ((1.0/80.0))*x219 - (1.0/80.0)*x220;
    const double x344 = ((7.0/100.0))*dq[0]*dq[1]*x5*x7 - x219*x228 - x221*x229 - (7.0/100.0)*x222 + x232*x305 - x261;
    const double x345 = ((13.0/10000.0))*dq[0]*x25 - dq[0]*x89 + ((13.0/10000.0))*dq[3];
    const double x346 = x287*x328;
    const double x347 = -x246*x345 + x267*x326 + x269*x334 - (11.0/5000.0)*x278 - (11.0/5000.0)*x279 - (19.0/1000.0)*x310 + x33*x337 + x338*x36 - x346;
    const double x348 = x19*x339 - x20*x333 + x243*x345 - x267*x340 + ((9.0/5000.0))*x289 + ((9.0/5000.0))*x290 + ((19.0/1000.0))*x308;
    const double x349 = -p[4]*x323 + ((33.0/500.0))*dq[0]*dq[1]*x0*x6 + ((33.0/500.0))*dq[2]*x221 - x157*x344 + x21*x348 - x220*x324 + x221*x325 - x227*x343 - x23*x347 - (7.0/500.0)*x240;
    const double x350 = puma560_sign(dq[1]);
    const double x351 = p[3]*x301 + p[4]*x312 + x157*x306 + x21*x347 - x221*x322 + x23*x348 + x232*x343;
    const double x352 = puma560_sign(dq[2]);
    const double x353 = puma560_sign(dq[3]);
    const double x354 = puma560_sign(dq[4]);
    const double x355 = puma560_sign(dq[5]);
    out[0] = -p[0]*(-x0*(x4 + x61) + x7*(x62 + x63)) - x0*(-p[1]*x61 + ((2.0/125.0))*p[5]*x3 + ((3.0/500.0))*p[5]*x65 - (13.0/100.0)*x0 + x5*x86 - x6*x77) - x7*(-p[2]*(x66 + x83) + p[1]*x63 + x5*x77 + x6*x86 - (2.0/125.0)*x62 - x65*x87 - (131.0/250.0)*x7) + (149076360437411.0/100000000000000.0);
    out[1] = p[2]*x61 + ((17.0/250.0))*x4 - (3.0/500.0)*x62 + x88;
    out[2] = x88;
    out[3] = ((13.0/10000.0))*x5*x7 - x76 - x89;
    out[4] = x33*x73 - (1.0/2500.0)*x34 + x36*x74;
    out[5] = x37*x90 + x68*x91;
    out[6] = -p[0]*(-x0*(x122 + x87) + x7*(-x111 + x121*x5 - x92)) - x0*(-p[1]*x122 + ((17.0/15625.0))*p[5] - x133*x6 + x140*x5) - x7*(-p[2]*x132 + p[1]*(-x111 + x121*x5) + ((3.0/31250.0))*p[5] + x133*x5 + x140*x6);
    out[7] = p[2]*x122 + ((233.0/50000.0))*p[5] + x141 + (214369854321.0/40000000000.0);
    out[8] = x141 + (33.0/500.0);
    out[9] = -x131 - x142;
    out[10] = x135 + x143;
    out[11] = x144;
    out[12] = -p[0]*(-x0*x164 + x165*x7) - x0*(-p[1]*x164 - x171*x6 + x175*x5) - x7*(-p[2]*x170 + p[1]*x165 + x171*x5 + x175*x6);
    out[13] = p[2]*x164 + x176 + (33.0/500.0);
    out[14] = x176 + (92842563124731.0/100000000000000.0);
    out[15] = -x142 - x169;
    out[16] = x143 + x172;
    out[17] = x144;
    out[18] = -p[0]*(x181*x24 - x181*x25) - x0*(x182*x6 - x192*x6 + x195*x5) - x7*(-p[2]*x183 - x182*x5 + x192*x5 + x195*x6);
    out[19] = -x181*x96 + x193*x21 + x194*x23 - x196;
    out[20] = x193*x21 + x194*x23 - x196;
    out[21] = x191 + (254567117967.0/1250000000000.0);
    out[22] = x193;
    out[23] = x90;
    out[24] = -p[0]*(-x0*x200 + x199*x7) - x0*(-p[1]*x200 - x205*x6 + x208*x5) - x7*(-p[2]*x103*x197 + p[1]*x199 + x205*x5 + x208*x6);
    out[25] = p[2]*x200 + x209;
    out[26] = x209;
    out[27] = x204;
    out[28] = x206 + (36290425503.0/200000000000.0);
    out[29] = 0.0;
    out[30] = -x0*(x210*x5 + x6*x90) - x7*(x210*x6 - x5*x90);
    out[31] = x144;
    out[32] = x144;
    out[33] = x90;
    out[34] = 0.0;
    out[35] = (10293299543.0/50000000000.0);
    out[36] = -p[0]*(-x0*(p[5]*x217 + x314) + x7*(x318 + x319)) + ((14504554419877.0/2500000000000.0))*dq[0] - x0*(-p[1]*x314 - (29.0/200.0)*dq[1]*x320 + ((2.0/125.0))*p[5]*x217 + ((3.0/500.0))*p[5]*x321 - x342*x6 + x349*x5) - (626111.0/500000.0)*x211*x211 + ((51967213.0/2000000.0))*x211 - x7*(-p[2]*(p[6]*x344 + x323) + p[1]*x319 + ((933.0/1000.0))*dq[1]*x260 - (2.0/125.0)*x318 - x321*x87 + x342*x5 + x349*x6);
    out[37] = p[2]*x314 + ((379874745673.0/40000000000.0))*dq[1] + x217*x87 + ((197.0/500.0))*x224*x7 - x317*x92 + ((237193.0/80000.0))*x350*x350 + ((4247911.0/400000.0))*x350 + x351;
    out[38] = ((19902129951861.0/5000000000000.0))*dq[2] + x351 + ((14500701.0/20000000.0))*x352*x352 + ((127283931.0/20000000.0))*x352;
    out[39] = ((13.0/10000.0))*dq[2]*x232 + ((3215978357009.0/7812500000000.0))*dq[3] - (13.0/10000.0)*x254 - (13.0/10000.0)*x255 - x341 - (10835187.0/50000000.0)*x353*x353 + ((53415571.0/50000000.0))*x353;
    out[40] = ((2136415104677.0/5000000000000.0))*dq[4] + x269*x334 - (1.0/2500.0)*x278 - (1.0/2500.0)*x279 + x33*x337 + x338*x36 - x346 - (9421913.0/50000000.0)*x354*x354 + ((21361131.0/25000000.0))*x354;
    out[41] = ((539558133183.0/2500000000000.0))*dq[5] + x286*x90 + x291*x91 + ((1.0/25000.0))*x329 + x332 - (12538161.0/50000000.0)*x355*x355 + ((27721989.0/50000000.0))*x355;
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
 *   operations: 48 (add 13, mul 28, div 0, calls 7)
 */
void puma560_potential_energy(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    const double x0 = sin(q[1]);
    const double x1 = cos(q[1]);
    const double x2 = p[2]*x0;
    const double x3 = sin(q[2]);
    const double x4 = cos(q[2]);
    const double x5 = x0*x3 - x1*x4;
    const double x6 = -x0*x4 - x1*x3;
    const double x7 = p[3]*x6 - p[4]*x5 - x2;
    const double x8 = -x5;
    const double x9 = p[10]*x7;
    out[0] = p[10]*p[8]*x7 - p[5]*(((17.0/250.0))*p[10]*x0 + ((3.0/500.0))*p[10]*x1) - p[6]*(p[10]*x2 + ((7.0/100.0))*p[10]*x5) - p[7]*(((19.0/1000.0))*p[10]*x8 - x9) - p[9]*(-(4.0/125.0)*p[10]*(x6*sin(q[4])*cos(q[3]) + x8*cos(q[4])) - x9);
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
    double mass_bias[PUMA560_NQ * (PUMA560_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + PUMA560_NQ * PUMA560_NQ;
    int i;
    if (!puma560_all_finite(PUMA560_NQ, q) || !puma560_all_finite(PUMA560_NQ, dq) || !puma560_all_finite(PUMA560_NQ, tau)) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            out[i] = 0.0;
        }
        return PUMA560_BAD_INPUT;
    }
    puma560_mass_matrix_bias(q, dq, p, mass_bias);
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
