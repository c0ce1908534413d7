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
 *   operations: 1777 (add 679, mul 1088, div 0, calls 10)
 */
void puma560_coriolis_matrix(const double q[PUMA560_NQ], const double dq[PUMA560_NQ], const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = ((3.0/500.0))*x0;
    const double x2 = cos(q[1]);
    const double x3 = dq[0]*(-x1 + ((17.0/250.0))*x2);
    const double x4 = -dq[0]*x1 + ((17.0/250.0))*dq[0]*x2;
    const double x5 = x0*x3 + x0*x4;
    const double x6 = p[5]*x5;
    const double x7 = cos(q[2]);
    const double x8 = dq[1] + dq[2];
    const double x9 = sin(q[2]);
    const double x10 = x0*x9;
    const double x11 = x2*x7;
    const double x12 = ((7.0/500.0))*x10 - (7.0/500.0)*x11;
    const double x13 = x0*x7;
    const double x14 = x2*x9;
    const double x15 = -x13 - x14;
    const double x16 = ((7.0/100.0))*x13;
    const double x17 = ((7.0/100.0))*x14;
    const double x18 = dq[0]*x16 + dq[0]*x17;
    const double x19 = x16 + x17;
    const double x20 = dq[0]*x13;
    const double x21 = dq[0]*x14;
    const double x22 = x20 + x21;
    const double x23 = -x22;
    const double x24 = x10 - x11;
    const double x25 = dq[2]*x24;
    const double x26 = dq[1]*x10;
    const double x27 = dq[1]*x11;
    const double x28 = x2*x2;
    const double x29 = 2.0*dq[0];
    const double x30 = p[2]*x29;
    const double x31 = x28*x30;
    const double x32 = x31*x9;
    const double x33 = dq[0]*x11;
    const double x34 = 2.0*p[2];
    const double x35 = x0*x33*x34;
    const double x36 = x32 + x35;
    const double x37 = p[6]*(x12*x8 - x15*x18 - x19*x23 - (7.0/500.0)*x25 - (7.0/500.0)*x26 + ((7.0/500.0))*x27 + x36);
    const double x38 = cos(q[3]);
    const double x39 = x15*x38;
    const double x40 = sin(q[3]);
    const double x41 = x40*x8;
    const double x42 = x23*x38;
    const double x43 = x41 + x42;
    const double x44 = ((19.0/1000.0))*x43;
    const double x45 = ((19.0/1000.0))*x41 + ((19.0/1000.0))*x42;
    const double x46 = x38*x8;
    const double x47 = ((19.0/1000.0))*x23*x40 - (19.0/1000.0)*x46;
    const double x48 = x15*x40;
    const double x49 = x23*x40;
    const double x50 = x46 - x49;
    const double x51 = ((19.0/1000.0))*x50;
    const double x52 = -p[3]*x24 - p[4]*x15;
    const double x53 = dq[0]*x10;
    const double x54 = -x33 + x53;
    const double x55 = -p[3]*x54 - p[4]*x23;
    const double x56 = cos(q[4]);
    const double x57 = x15*x55 + x23*x52 - x36;
    const double x58 = sin(q[4]);
    const double x59 = x2*x34*x53 - x31*x7;
    const double x60 = x24*x55 + x52*x54 + x59;
    const double x61 = dq[1]*x13;
    const double x62 = dq[1]*x14;
    const double x63 = dq[2]*x15;
    const double x64 = x61 + x62 - x63;
    const double x65 = x25 + x26 - x27;
    const double x66 = p[0]*x29;
    const double x67 = p[2]*dq[1];
    const double x68 = p[1]*dq[0];
    const double x69 = x0*x0;
    const double x70 = x0*x67 + x0*(x0*x68 + x67) + 2.0*x28*x68 + x66 + x68*x69;
    const double x71 = p[3]*x15*x8 - p[3]*x64 - p[4]*x24*x8 - p[4]*x65 - x70;
    const double x72 = x38*x60 + x40*x71;
    const double x73 = x56*x57 + x58*x72;
    const double x74 = sin(q[5]);
    const double x75 = cos(q[5]);
    const double x76 = -x24;
    const double x77 = x58*x76;
    const double x78 = x15*x38*x56 - x77;
    const double x79 = x75*x78;
    const double x80 = ((4.0/125.0))*x15*x40*x74 - (4.0/125.0)*x79;
    const double x81 = dq[4] + x50;
    const double x82 = x74*x81;
    const double x83 = dq[3] + x33 - x53;
    const double x84 = x58*x83;
    const double x85 = x43*x56;
    const double x86 = -x84 + x85;
    const double x87 = x75*x86;
    const double x88 = x82 + x87;
    const double x89 = x48*x74;
    const double x90 = x79 - x89;
    const double x91 = -(4.0/125.0)*x82 - (4.0/125.0)*x87;
    const double x92 = ((4.0/125.0))*x75;
    const double x93 = x74*x78;
    const double x94 = -x48*x92 - (4.0/125.0)*x93;
    const double x95 = x74*x86;
    const double x96 = x75*x81 - x95;
    const double x97 = x48*x75;
    const double x98 = -x93 - x97;
    const double x99 = ((4.0/125.0))*x75*x81 - (4.0/125.0)*x95;
    const double x100 = -p[8]*x73 - p[9]*(x73 + x80*x88 + x90*x91 - x94*x96 - x98*x99);
    const double x101 = x56*x72 - x57*x58;
    const double x102 = dq[3]*x38;
    const double x103 = x102*x15;
    const double x104 = x40*x65;
    const double x105 = -x103 - x104;
    const double x106 = ((4.0/125.0))*dq[5];
    const double x107 = x56*x83;
    const double x108 = x43*x58;
    const double x109 = x107 + x108;
    const double x110 = dq[5] + x109;
    const double x111 = x56*x76;
    const double x112 = x39*x58;
    const double x113 = x111 + x112;
    const double x114 = -x64;
    const double x115 = x114*x58;
    const double x116 = -x113;
    const double x117 = dq[4]*x116;
    const double x118 = dq[3]*x40;
    const double x119 = x118*x15;
    const double x120 = -x119 + x38*x65;
    const double x121 = x120*x56;
    const double x122 = -x115 + x117 + x121;
    const double x123 = ((4.0/125.0))*x74;
    const double x124 = x40*x60;
    const double x125 = -x124 + x38*x71;
    const double x126 = x101*x75 + ((4.0/125.0))*x105*x75 - x106*x90 - x110*x80 - x113*x91 - x122*x123 + x125*x74;
    const double x127 = p[9]*x126;
    const double x128 = p[9]*(-x101*x74 - x105*x123 - x106*x98 + x110*x94 + x113*x99 - x122*x92 + x125*x75);
    const double x129 = p[8]*x101 + x127*x75 - x128*x74;
    const double x130 = -p[7]*(x15*x55 + x23*x52 - x32 - x35 + x39*x44 + x39*x45 + x47*x48 - x48*x51) + x100*x56 + x129*x58;
    const double x131 = x130 + x37;
    const double x132 = ((7.0/500.0))*x13;
    const double x133 = ((7.0/500.0))*x14;
    const double x134 = x132 + x133;
    const double x135 = p[6]*(dq[1]*x132 + dq[1]*x133 - x134*x8 + x18*x24 + x19*x54 + x59 - (7.0/500.0)*x63);
    const double x136 = x38*x65;
    const double x137 = ((19.0/1000.0))*x83;
    const double x138 = p[7]*(-(19.0/1000.0)*x119 - x124 + ((19.0/1000.0))*x136 + x137*x48 + x38*x71 + x47*x76);
    const double x139 = p[8]*x125 + x127*x74 + x128*x75 + x138;
    const double x140 = p[7]*(((19.0/1000.0))*x103 + ((19.0/1000.0))*x104 - x137*x39 - x45*x76 + x72);
    const double x141 = -x100*x58 + x129*x56 + x140;
    const double x142 = -x139*x40 + x141*x38;
    const double x143 = x135 + x142;
    const double x144 = x131*x7 + x143*x9;
    const double x145 = p[5]*(-x2*x3 - x2*x4);
    const double x146 = -x131*x9 + x143*x7;
    const double x147 = ((1.0/2.0))*p[0];
    const double x148 = ((29.0/200.0))*x2;
    const double x149 = ((3.0/500.0))*dq[1];
    const double x150 = ((2.0/125.0))*dq[0];
    const double x151 = ((2.0/125.0))*dq[0]*x28 + ((2.0/125.0))*dq[0]*x69 - (17.0/250.0)*dq[1]*x0 - x0*(((17.0/250.0))*dq[1] - x0*x150) - x149*x2 + x2*(-x149 + x150*x2) - x66;
    const double x152 = -(33.0/500.0)*x13 - (33.0/500.0)*x14;
    const double x153 = ((33.0/500.0))*dq[1];
    const double x154 = ((33.0/500.0))*dq[2] + x153;
    const double x155 = x43*x48;
    const double x156 = x39*x50;
    const double x157 = ((9.0/5000.0))*x41 + ((9.0/5000.0))*x42;
    const double x158 = ((9.0/5000.0))*x46 - (9.0/5000.0)*x49;
    const double x159 = x114*x56;
    const double x160 = dq[4]*x78;
    const double x161 = x120*x58;
    const double x162 = ((3.0/10000.0))*x15*x38*x56 - (3.0/10000.0)*x77;
    const double x163 = -(3.0/10000.0)*x84 + ((3.0/10000.0))*x85;
    const double x164 = ((1.0/2500.0))*dq[4] + ((1.0/2500.0))*x46 - (1.0/2500.0)*x49;
    const double x165 = -(3.0/20000.0)*x93 - (3.0/20000.0)*x97;
    const double x166 = x165*x88;
    const double x167 = ((3.0/20000.0))*x75*x81 - (3.0/20000.0)*x95;
    const double x168 = x167*x90;
    const double x169 = ((3.0/20000.0))*x79 - (3.0/20000.0)*x89;
    const double x170 = ((3.0/20000.0))*x82 + ((3.0/20000.0))*x87;
    const double x171 = ((1.0/2500.0))*x15*x40*x86 - (17.0/50000.0)*x159 - (17.0/50000.0)*x160 - (17.0/50000.0)*x161 + x162*x81 - x163*x48 - x164*x78 - x166 - x168 + x169*x96 + x170*x98;
    const double x172 = x171*x56;
    const double x173 = -(3.0/10000.0)*x111 - (3.0/10000.0)*x112;
    const double x174 = -(3.0/10000.0)*x107 - (3.0/10000.0)*x108;
    const double x175 = -x109;
    const double x176 = ((3.0/20000.0))*dq[5];
    const double x177 = ((1.0/25000.0))*dq[5] + ((1.0/25000.0))*x107 + ((1.0/25000.0))*x108;
    const double x178 = ((1.0/25000.0))*x111 + ((1.0/25000.0))*x112;
    const double x179 = ((3.0/20000.0))*x74;
    const double x180 = ((4.0/125.0))*p[9]*x126 + ((3.0/20000.0))*x105*x75 + x110*x169 + x113*x170 - x122*x179 - x176*x90 - x177*x90 - x178*x88;
    const double x181 = ((3.0/20000.0))*x75;
    const double x182 = x105*x179 - x110*x165 - x113*x167 + x122*x181 - (4.0/125.0)*x128 + x176*x98 + x177*x98 + x178*x96;
    const double x183 = -(3.0/10000.0)*x115 + x116*x164 + ((3.0/10000.0))*x117 + ((3.0/10000.0))*x121 - x173*x81 + x174*x48 - (1.0/2500.0)*x175*x48 - x180*x74 + x182*x75;
    const double x184 = x183*x58;
    const double x185 = x139*x38 + x141*x40;
    const double x186 = -p[3]*x185 + ((7.0/500.0))*x135 - x15*x154 + x152*x8 + ((9.0/5000.0))*x155 + ((9.0/5000.0))*x156 - x157*x48 - x158*x39 + x172 + x184 + ((69.0/5000.0))*x61 + ((69.0/5000.0))*x62 - (69.0/5000.0)*x63;
    const double x187 = ((1.0/80.0))*x10 - (1.0/80.0)*x11;
    const double x188 = ((7.0/100.0))*dq[1];
    const double x189 = p[6]*(((7.0/100.0))*dq[1]*x2*x7 - x10*x188 - x12*x54 + x134*x23 + x15*(dq[0]*x132 + dq[0]*x133) - x24*(((7.0/100.0))*dq[2] + x188 - (7.0/500.0)*x33 + ((7.0/500.0))*x53) - (7.0/100.0)*x25 - x70);
    const double x190 = ((13.0/10000.0))*dq[3] + ((13.0/10000.0))*x33 - (13.0/10000.0)*x53;
    const double x191 = x190*x38;
    const double x192 = -(13.0/10000.0)*x10 + ((13.0/10000.0))*x2*x7;
    const double x193 = x162*x175;
    const double x194 = x116*x163;
    const double x195 = -(11.0/5000.0)*x103 - (11.0/5000.0)*x104 - (19.0/1000.0)*x140 - x15*x191 + ((9.0/5000.0))*x15*x38*x83 + x157*x76 + x173*x86 + x174*x78 + x180*x75 + x182*x74 - x192*x43 - x193 - x194;
    const double x196 = ((9.0/5000.0))*x83;
    const double x197 = x190*x40;
    const double x198 = -(9.0/5000.0)*x119 + ((9.0/5000.0))*x136 + ((19.0/1000.0))*x138 - x15*x197 - x158*x76 - x171*x58 + x183*x56 + x192*x50 + x196*x48;
    const double x199 = -p[4]*x185 + ((33.0/500.0))*dq[1]*x0*x9 + ((33.0/500.0))*dq[2]*x24 - x11*x153 + x154*x24 - x187*x8 - (7.0/100.0)*x189 - x195*x40 + x198*x38 - (7.0/500.0)*x37;
    const double x200 = ((1.0/2.0))*x0;
    const double x201 = ((933.0/1000.0))*x0;
    const double x202 = ((1.0/2.0))*x2;
    const double x203 = ((1.0/2.0))*p[2];
    const double x204 = dq[0]*x0;
    const double x205 = ((1.0/2.0))*p[3];
    const double x206 = ((1.0/2.0))*x38;
    const double x207 = ((1.0/2.0))*x40;
    const double x208 = ((1.0/2.0))*p[4];
    const double x209 = x130*x205 + ((7.0/200.0))*x135 + x142*x208 + ((1.0/2.0))*x15*(-(1.0/80.0)*x33 + ((1.0/80.0))*x53) - (1.0/2.0)*x152*x54 + ((1.0/2.0))*x187*x23 + x195*x206 + x198*x207 - (1.0/2.0)*x24*(-(33.0/500.0)*x20 - (33.0/500.0)*x21);
    const double x210 = dq[1]*p[5];
    const double x211 = 2.0*x67;
    const double x212 = x211*x9;
    const double x213 = ((7.0/50.0))*dq[1] + ((7.0/50.0))*dq[2];
    const double x214 = p[6]*(x212 + x213);
    const double x215 = x38*x47;
    const double x216 = 2.0*dq[1] + 2.0*dq[2];
    const double x217 = p[4]*x216;
    const double x218 = x212 + x217;
    const double x219 = -x218;
    const double x220 = x211*x7;
    const double x221 = p[3]*x216;
    const double x222 = -x220 - x221;
    const double x223 = x0*x30;
    const double x224 = p[3]*x22 - p[3]*x23 + 2.0*p[4]*x54;
    const double x225 = -x223 - x224;
    const double x226 = x222*x38 + x225*x40;
    const double x227 = x219*x56 + x226*x58;
    const double x228 = x38*x74;
    const double x229 = x40*x56;
    const double x230 = -(4.0/125.0)*x228 - x229*x92;
    const double x231 = x228 + x229*x75;
    const double x232 = -x123*x229 + ((4.0/125.0))*x38*x75;
    const double x233 = x232*x96;
    const double x234 = -x229*x74 + x38*x75;
    const double x235 = x234*x99;
    const double x236 = -p[8]*x227 - p[9]*(x227 + x230*x88 + x231*x91 - x233 - x235);
    const double x237 = -x219*x58 + x226*x56;
    const double x238 = x222*x40;
    const double x239 = x225*x38 - x238;
    const double x240 = x40*x54;
    const double x241 = -x118 - x240;
    const double x242 = x40*x58;
    const double x243 = dq[4]*x242;
    const double x244 = x23*x58;
    const double x245 = x38*x54;
    const double x246 = x102 + x245;
    const double x247 = -x243 - x244 + x246*x56;
    const double x248 = x106*x231 + x110*x230 + x123*x247 - (4.0/125.0)*x241*x75 + x242*x91;
    const double x249 = x237*x75 + x239*x74 - x248;
    const double x250 = p[9]*x249;
    const double x251 = x106*x234 - x110*x232 + x123*x241 + x247*x92 - x40*x58*x99;
    const double x252 = p[9]*(-x237*x74 + x239*x75 - x251);
    const double x253 = p[8]*x237 + x250*x75 - x252*x74;
    const double x254 = -p[7]*(-x215 - x218 + ((19.0/1000.0))*x38*x50 + ((19.0/1000.0))*x40*x43 + x40*x45) + x236*x56 + x253*x58;
    const double x255 = x214 + x254;
    const double x256 = x255*x9;
    const double x257 = ((19.0/1000.0))*x102 - x137*x38 + ((19.0/1000.0))*x245;
    const double x258 = p[7]*(x225*x38 - x238 + x257);
    const double x259 = p[8]*x239 + x250*x74 + x252*x75 + x258;
    const double x260 = x259*x40;
    const double x261 = ((19.0/1000.0))*x118 - x137*x40 + ((19.0/1000.0))*x240;
    const double x262 = p[7]*(x226 + x261);
    const double x263 = -x236*x58 + x253*x56 + x262;
    const double x264 = -p[6]*x220 - x260 + x263*x38;
    const double x265 = x255*x7 + x264*x9;
    const double x266 = -(3.0/250.0)*dq[0]*x2 - (17.0/125.0)*x204;
    const double x267 = x181*x229 + ((3.0/20000.0))*x228;
    const double x268 = ((1.0/25000.0))*x242;
    const double x269 = -x110*x267 - x170*x40*x58 + x176*x231 + x177*x231 + x179*x247 - (3.0/20000.0)*x241*x75 + x268*x88;
    const double x270 = ((4.0/125.0))*p[9]*x249 - x269;
    const double x271 = -x179*x229 + ((3.0/20000.0))*x38*x75;
    const double x272 = -x110*x271 - x167*x242 + x176*x234 + x177*x234 + x179*x241 + x181*x247 + x268*x96;
    const double x273 = -(4.0/125.0)*x252 + x272;
    const double x274 = x164*x58;
    const double x275 = x174*x38 - (1.0/2500.0)*x175*x38 + ((3.0/10000.0))*x243 + ((3.0/10000.0))*x244 - (3.0/10000.0)*x246*x56 + x274*x40 - (3.0/10000.0)*x40*x58*x81;
    const double x276 = -x270*x74 + x273*x75 - x275;
    const double x277 = x276*x58;
    const double x278 = x259*x38 + x263*x40;
    const double x279 = p[6]*x67*x7;
    const double x280 = x157*x38;
    const double x281 = dq[4]*x56;
    const double x282 = x281*x40;
    const double x283 = x23*x56;
    const double x284 = x246*x58;
    const double x285 = x164*x56;
    const double x286 = x167*x231;
    const double x287 = x271*x88;
    const double x288 = x163*x38 + x170*x234 + x267*x96 - (17.0/50000.0)*x282 - (17.0/50000.0)*x283 - (17.0/50000.0)*x284 - x285*x40 - x286 - x287 - (1.0/2500.0)*x38*x86 + ((3.0/10000.0))*x40*x56*x81;
    const double x289 = x288*x56;
    const double x290 = x40*x50;
    const double x291 = -x158*x40 + ((69.0/5000.0))*x20 + ((69.0/5000.0))*x21 + x280 + x289 + ((9.0/5000.0))*x290 - (9.0/5000.0)*x38*x43;
    const double x292 = -p[3]*x278 + x277 - (7.0/250.0)*x279 + x291;
    const double x293 = x242*x86;
    const double x294 = x175*x229;
    const double x295 = ((11.0/5000.0))*x118 - x163*x40*x58 - x174*x40*x56 + x197 + ((11.0/5000.0))*x240 + ((3.0/10000.0))*x293 + ((3.0/10000.0))*x294 - (9.0/5000.0)*x40*x83;
    const double x296 = -(19.0/1000.0)*x262 + x270*x75 + x273*x74 - x295;
    const double x297 = ((9.0/5000.0))*x102 + x191 - x196*x38 + ((9.0/5000.0))*x245 - x288*x58;
    const double x298 = ((19.0/1000.0))*x258 + x276*x56 + x297;
    const double x299 = -(7.0/50.0)*dq[0]*x2*x7 + ((7.0/50.0))*x53;
    const double x300 = p[6]*(-x223 - x299);
    const double x301 = -(239.0/2000.0)*dq[0]*x0*x9 + ((239.0/2000.0))*x33;
    const double x302 = -p[4]*x278 - (7.0/500.0)*x214 - x296*x40 + x298*x38 - (7.0/100.0)*x300 - x301;
    const double x303 = x205*x254 + x206*x296 + x207*x298 + x208*(-x260 + x263*x38) - (7.0/100.0)*x279;
    const double x304 = -(1.0/2.0)*x158*x40 + ((13.0/20000.0))*x20 + ((13.0/20000.0))*x21 + ((1.0/2.0))*x280 + ((1.0/2.0))*x289 + ((9.0/10000.0))*x290 - (9.0/10000.0)*x38*x43;
    const double x305 = ((1.0/5000.0))*x118 - (1.0/2.0)*x163*x40*x58 - (1.0/2.0)*x174*x40*x56 + ((1.0/5000.0))*x240 + ((3.0/20000.0))*x293 + ((3.0/20000.0))*x294;
    const double x306 = -(1.0/2.0)*x170*x234 - (1.0/2.0)*x267*x96 + ((1.0/50000.0))*x282 + ((1.0/50000.0))*x283 + ((1.0/50000.0))*x284 + ((1.0/2.0))*x286 + ((1.0/2.0))*x287;
    const double x307 = p[6]*x213;
    const double x308 = x221*x38;
    const double x309 = -x224;
    const double x310 = -x308 + x309*x40;
    const double x311 = x217*x56 - x310*x58;
    const double x312 = p[8]*x311 - p[9]*(x230*x88 + x231*x91 - x233 - x235 - x311);
    const double x313 = x217*x58 + x310*x56;
    const double x314 = x221*x40 + x309*x38;
    const double x315 = -x248 + x313*x75 + x314*x74;
    const double x316 = p[9]*x315;
    const double x317 = p[9]*(-x251 - x313*x74 + x314*x75);
    const double x318 = p[8]*x313 + x316*x75 - x317*x74;
    const double x319 = -p[7]*(-x215 - x217 + x38*x51 + x40*x44 + x40*x45) + x312*x56 + x318*x58;
    const double x320 = x307 + x319;
    const double x321 = p[7]*(x257 + x314);
    const double x322 = p[8]*x314 + x316*x74 + x317*x75 + x321;
    const double x323 = p[7]*(x261 - x308 + x309*x40);
    const double x324 = -x312*x58 + x318*x56 + x323;
    const double x325 = -x322*x40 + x324*x38;
    const double x326 = x320*x7 + x325*x9;
    const double x327 = -x320*x9 + x325*x7;
    const double x328 = ((4.0/125.0))*p[9]*x315 - x269;
    const double x329 = x272 - (4.0/125.0)*x317;
    const double x330 = -x275 - x328*x74 + x329*x75;
    const double x331 = x330*x58;
    const double x332 = x322*x38 + x324*x40;
    const double x333 = -p[3]*x332 + x291 + x331;
    const double x334 = -x295 - (19.0/1000.0)*x323 + x328*x75 + x329*x74;
    const double x335 = x297 + ((19.0/1000.0))*x321 + x330*x56;
    const double x336 = -p[6]*x299;
    const double x337 = -p[4]*x332 - x301 - (7.0/500.0)*x307 - x334*x40 + x335*x38 - (7.0/100.0)*x336;
    const double x338 = x205*x319 + x206*x334 + x207*x335 + x208*x325;
    const double x339 = x58*x96;
    const double x340 = x58*x74;
    const double x341 = x58*x75;
    const double x342 = p[9]*(-x123*x339 - x340*x99 - x341*x91 + ((4.0/125.0))*x58*x75*x88);
    const double x343 = -x43;
    const double x344 = -x281 + x50*x56;
    const double x345 = -x106*x340 + ((4.0/125.0))*x110*x58*x74 - x123*x343 - x344*x92 + x56*x99;
    const double x346 = p[9]*x74;
    const double x347 = ((4.0/125.0))*dq[5]*x58*x75 - x110*x58*x92 - x123*x344 + ((4.0/125.0))*x343*x75 - x56*x91;
    const double x348 = p[9]*x347*x75 - x345*x346;
    const double x349 = -x342*x56 + x348*x58;
    const double x350 = p[9]*x75;
    const double x351 = x345*x350 + x346*x347;
    const double x352 = x342*x58 + x348*x56;
    const double x353 = -x351*x40 + x352*x38;
    const double x354 = x349*x7 + x353*x9;
    const double x355 = -x349*x9 + x353*x7;
    const double x356 = ((17.0/50000.0))*x58;
    const double x357 = x167*x341;
    const double x358 = x170*x340;
    const double x359 = dq[4]*x356 - x179*x58*x88 - x181*x339 + x274 - x356*x50 + x357 + x358 - (3.0/10000.0)*x58*x81;
    const double x360 = x359*x56;
    const double x361 = x351*x38 + x352*x40;
    const double x362 = x110*x181;
    const double x363 = x177*x75;
    const double x364 = ((1.0/25000.0))*x56;
    const double x365 = ((4.0/125.0))*p[9];
    const double x366 = x170*x56 + x176*x341 - x179*x344 + x181*x343 + x347*x365 - x362*x58 + x363*x58 - x364*x88;
    const double x367 = x177*x74;
    const double x368 = -x110*x179*x58 - x167*x56 + x176*x340 + x179*x343 + x181*x344 - x345*x365 + x364*x96 + x367*x58;
    const double x369 = -(3.0/10000.0)*x281 - x285 - x366*x74 + x368*x75 + ((3.0/10000.0))*x50*x56 + ((3.0/10000.0))*x56*x81;
    const double x370 = x369*x58;
    const double x371 = -p[3]*x361 + x360 + x370;
    const double x372 = x174*x58;
    const double x373 = x56*x86;
    const double x374 = x163*x56 + ((3.0/10000.0))*x175*x58 + x366*x75 + x368*x74 - x372 - (3.0/10000.0)*x373 - (17.0/10000.0)*x41 - (17.0/10000.0)*x42;
    const double x375 = -x359*x58 + x369*x56 + ((13.0/10000.0))*x46 - (13.0/10000.0)*x49;
    const double x376 = -p[4]*x361 - x374*x40 + x375*x38;
    const double x377 = x205*x349 + x206*x374 + x207*x375 + x208*x353;
    const double x378 = -x106*x74 + ((4.0/125.0))*x110*x74 - x123*x175;
    const double x379 = -x106*x75 + ((4.0/125.0))*x110*x75 - x175*x92;
    const double x380 = -x346*x379 + x350*x378;
    const double x381 = p[9]*(-x123*x88 + x74*x91 - x75*x99 - x92*x96);
    const double x382 = x380*x58 - x381*x56;
    const double x383 = x346*x378 + x350*x379;
    const double x384 = x380*x56 + x381*x58;
    const double x385 = x38*x384 - x383*x40;
    const double x386 = x382*x7 + x385*x9;
    const double x387 = -x382*x9 + x385*x7;
    const double x388 = x167*x74;
    const double x389 = x170*x75 - x181*x88 - x388 + ((11.0/25000.0))*x58*x83 + ((3.0/20000.0))*x74*x96 - (11.0/25000.0)*x85;
    const double x390 = x389*x56;
    const double x391 = ((4.0/125.0))*p[9]*x378 + ((3.0/20000.0))*x110*x74 - x175*x179 - x176*x74 - x367;
    const double x392 = x175*x181 + x176*x75 - x362 + x363 - x365*x379;
    const double x393 = -(1.0/2500.0)*x107 - (1.0/2500.0)*x108 - x391*x74 + x392*x75;
    const double x394 = x393*x58;
    const double x395 = x38*x383 + x384*x40;
    const double x396 = -p[3]*x395 + x390 + x394;
    const double x397 = x392*x74;
    const double x398 = x391*x75;
    const double x399 = x397 + x398;
    const double x400 = -x389*x58 + x393*x56;
    const double x401 = -p[4]*x395 + x38*x400 - x399*x40;
    const double x402 = x205*x382 + x206*x399 + x207*x400 + x208*x385;
    const double x403 = ((1.0/25000.0))*x75*x81 - (1.0/25000.0)*x95;
    const double x404 = -(1.0/25000.0)*x82 - (1.0/25000.0)*x87;
    const double x405 = x403*x75 - x404*x74;
    const double x406 = x405*x58;
    const double x407 = x403*x74;
    const double x408 = x404*x75;
    const double x409 = x407 + x408;
    const double x410 = x38*x405*x56 - x40*x409;
    const double x411 = x206*x409 + x207*x405*x56;
    out[0] = -x147*(-x0*(x144 + x6) + x2*(x145 + x146)) - x200*(-p[1]*x144 - dq[1]*x148 + ((3.0/500.0))*p[5]*x151 + ((2.0/125.0))*p[5]*x5 - x186*x9 + x199*x7) - x202*(-p[2]*(x185 + x189) + p[1]*x146 + dq[1]*x201 - (17.0/250.0)*p[5]*x151 - (2.0/125.0)*x145 + x186*x7 + x199*x9);
    out[1] = x144*x203 - (3.0/1000.0)*x145 + ((197.0/500.0))*x2*x204 + x209 + ((17.0/500.0))*x6;
    out[2] = x209;
    out[3] = ((13.0/20000.0))*dq[2]*x15 + ((1.0/2.0))*x15*x157*x40 + ((1.0/2.0))*x15*x158*x38 - (9.0/10000.0)*x155 - (9.0/10000.0)*x156 - (1.0/2.0)*x172 - (1.0/2.0)*x184 - (13.0/20000.0)*x61 - (13.0/20000.0)*x62;
    out[4] = -(1.0/5000.0)*x103 - (1.0/5000.0)*x104 + ((1.0/2.0))*x173*x86 + ((1.0/2.0))*x174*x78 + ((1.0/2.0))*x180*x75 + ((1.0/2.0))*x182*x74 - (1.0/2.0)*x193 - (1.0/2.0)*x194;
    out[5] = ((1.0/50000.0))*x159 + ((1.0/50000.0))*x160 + ((1.0/50000.0))*x161 + ((1.0/2.0))*x166 + ((1.0/2.0))*x168 - (1.0/2.0)*x169*x96 - (1.0/2.0)*x170*x98;
    out[6] = -x147*(-x0*(-(3.0/250.0)*x210 + x265) + x2*(-(17.0/125.0)*x210 - x256 + x264*x7)) - x200*(-p[1]*x265 - dq[0]*x148 + ((3.0/500.0))*p[5]*x266 - (3.0/15625.0)*x210 - x292*x9 + x302*x7) - x202*(-p[2]*(x278 + x300) + p[1]*(-x256 + x264*x7) + dq[0]*x201 - (17.0/250.0)*p[5]*x266 + ((34.0/15625.0))*x210 + x292*x7 + x302*x9);
    out[7] = x203*x265 + x303;
    out[8] = x303;
    out[9] = -(1.0/2.0)*x277 - x304;
    out[10] = ((1.0/2.0))*x270*x75 + ((1.0/2.0))*x273*x74 - x305;
    out[11] = x306;
    out[12] = -x147*(-x0*x326 + x2*x327) - x200*(-p[1]*x326 - x333*x9 + x337*x7) - x202*(-p[2]*(x332 + x336) + p[1]*x327 + x333*x7 + x337*x9);
    out[13] = x203*x326 + x338;
    out[14] = x338;
    out[15] = -x304 - (1.0/2.0)*x331;
    out[16] = -x305 + ((1.0/2.0))*x328*x75 + ((1.0/2.0))*x329*x74;
    out[17] = x306;
    out[18] = -x147*(-x0*x354 + x2*x355) - x200*(-p[1]*x354 - x371*x9 + x376*x7) - x202*(-p[2]*x361 + p[1]*x355 + x371*x7 + x376*x9);
    out[19] = x203*x354 + x377;
    out[20] = x377;
    out[21] = -(1.0/2.0)*x360 - (1.0/2.0)*x370;
    out[22] = ((1.0/2.0))*x163*x56 + ((3.0/20000.0))*x175*x58 + ((1.0/2.0))*x366*x75 + ((1.0/2.0))*x368*x74 - (1.0/2.0)*x372 - (3.0/20000.0)*x373 - (1.0/5000.0)*x41 - (1.0/5000.0)*x42;
    out[23] = -(1.0/50000.0)*dq[4]*x58 - (1.0/2.0)*x357 - (1.0/2.0)*x358 + ((1.0/50000.0))*x50*x58 + ((3.0/40000.0))*x58*x74*x88 + ((3.0/40000.0))*x58*x75*x96;
    out[24] = -x147*(-x0*x386 + x2*x387) - x200*(-p[1]*x386 - x396*x9 + x401*x7) - x202*(-p[2]*x395 + p[1]*x387 + x396*x7 + x401*x9);
    out[25] = x203*x386 + x402;
    out[26] = x402;
    out[27] = -(1.0/2.0)*x390 - (1.0/2.0)*x394;
    out[28] = ((1.0/2.0))*x397 + ((1.0/2.0))*x398;
    out[29] = -(1.0/2.0)*x170*x75 + ((1.0/2.0))*x388 - (3.0/40000.0)*x74*x96 + ((3.0/40000.0))*x75*x88 - (1.0/50000.0)*x84 + ((1.0/50000.0))*x85;
    out[30] = -x200*(-x406*x9 + x410*x7) - x202*(x406*x7 + x410*x9);
    out[31] = x411;
    out[32] = x411;
    out[33] = -(1.0/2.0)*x406;
    out[34] = ((1.0/2.0))*x407 + ((1.0/2.0))*x408;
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
