/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "puma560_model.h"
#include "robogen_numeric.h"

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

const char *const puma560_regressor_names[PUMA560_NR] = {
    "m1",
    "mx1",
    "my1",
    "mz1",
    "xx1",
    "xy1",
    "xz1",
    "yy1",
    "yz1",
    "zz1",
    "m2",
    "mx2",
    "my2",
    "mz2",
    "xx2",
    "xy2",
    "xz2",
    "yy2",
    "yz2",
    "zz2",
    "m3",
    "mx3",
    "my3",
    "mz3",
    "xx3",
    "xy3",
    "xz3",
    "yy3",
    "yz3",
    "zz3",
    "m4",
    "mx4",
    "my4",
    "mz4",
    "xx4",
    "xy4",
    "xz4",
    "yy4",
    "yz4",
    "zz4",
    "m5",
    "mx5",
    "my5",
    "mz5",
    "xx5",
    "xy5",
    "xz5",
    "yy5",
    "yz5",
    "zz5",
    "m6",
    "mx6",
    "my6",
    "mz6",
    "xx6",
    "xy6",
    "xz6",
    "yy6",
    "yz6",
    "zz6",
    "ia1",
    "fv1",
    "fc1",
    "fo1",
    "ia2",
    "fv2",
    "fc2",
    "fo2",
    "ia3",
    "fv3",
    "fc3",
    "fo3",
    "ia4",
    "fv4",
    "fc4",
    "fo4",
    "ia5",
    "fv5",
    "fc5",
    "fo5",
    "ia6",
    "fv6",
    "fc6",
    "fo6"
};

const char *const puma560_base_regressor_names[PUMA560_NB] = {
    "zz1R",
    "mx2R",
    "my2",
    "xx2R",
    "xy2",
    "xz2R",
    "yz2",
    "zz2R",
    "mx3R",
    "my3R",
    "xx3R",
    "xy3R",
    "xz3",
    "yz3",
    "zz3R",
    "mx4",
    "my4R",
    "xx4R",
    "xy4",
    "xz4",
    "yz4",
    "zz4R",
    "mx5",
    "my5R",
    "xx5R",
    "xy5",
    "xz5",
    "yz5",
    "zz5R",
    "mx6",
    "my6",
    "xx6R",
    "xy6",
    "xz6",
    "yz6",
    "zz6",
    "fv1",
    "fc1",
    "fo1",
    "fv2",
    "fc2",
    "fo2",
    "ia3",
    "fv3",
    "fc3",
    "fo3",
    "ia4",
    "fv4",
    "fc4",
    "fo4",
    "ia5",
    "fv5",
    "fc5",
    "fo5",
    "ia6",
    "fv6",
    "fc6",
    "fo6"
};

const double puma560_q_lower[PUMA560_NQ] = { -2.7925, -3.927, -0.7854, -1.9199, -1.7453, -4.6426 };
const double puma560_q_upper[PUMA560_NQ] = { 2.7925, 0.7854, 3.927, 2.9671, 1.7453, 4.6426 };

static double puma560_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 105 (add 32, mul 61, div 0, calls 12)
 */
void puma560_tool_pose(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[4*4])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = c3*c2;
    const double x1 = s3*s2;
    const double x2 = c1*x0 - c1*x1;
    const double x3 = -c4*s1 - s4*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = c1*x4 + c1*x5;
    const double x7 = c4*x2 - s4*s1;
    const double x8 = c5*x7 - s5*x6;
    const double x9 = s1*x0 - s1*x1;
    const double x10 = c4*c1 - s4*x9;
    const double x11 = s1*x4 + s1*x5;
    const double x12 = c4*x9 + c1*s4;
    const double x13 = c5*x12 - s5*x11;
    const double x14 = -x4 - x5;
    const double x15 = s4*x14;
    const double x16 = x0 - x1;
    const double x17 = c4*x14;
    const double x18 = c5*x17 - s5*x16;
    out[0] = c6*x8 + s6*x3;
    out[1] = c6*x13 + s6*x10;
    out[2] = c6*x18 - s6*x15;
    out[3] = 0.0;
    out[4] = c6*x3 - s6*x8;
    out[5] = c6*x10 - s6*x13;
    out[6] = -c6*x15 - s6*x18;
    out[7] = 0.0;
    out[8] = c5*x6 + s5*x7;
    out[9] = c5*x11 + s5*x12;
    out[10] = c5*x16 + s5*x17;
    out[11] = 0.0;
    out[12] = a2*c2*c1 + a3*x2 - d2*s1 - d3*s1 + d4*x6;
    out[13] = a2*c2*s1 + a3*x9 + c1*d2 + c1*d3 + d4*x11;
    out[14] = -a2*s2 + a3*x14 + d4*x16;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 50 (add 16, mul 28, div 0, calls 6)
 */
void puma560_position(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[3])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = c3*c2;
    const double x1 = s3*s2;
    const double x2 = c3*s2;
    const double x3 = c2*s3;
    out[0] = a2*c2*c1 + a3*(c1*x0 - c1*x1) - d2*s1 - d3*s1 - d4*(-c1*x2 - c1*x3);
    out[1] = a2*c2*s1 + a3*(s1*x0 - s1*x1) + c1*d2 + c1*d3 - d4*(-s1*x2 - s1*x3);
    out[2] = -a2*s2 + a3*(-x2 - x3) - d4*(s3*s2 - x0);
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 94 (add 29, mul 55, div 0, calls 10)
 */
void puma560_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                      double out[6*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = a2*c2;
    const double x1 = c3*c2;
    const double x2 = s3*s2;
    const double x3 = s1*x1 - s1*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = s1*x4 + s1*x5;
    const double x7 = a3*x3 + d4*x6;
    const double x8 = c1*d3 + s1*x0 + x7;
    const double x9 = d3*s1;
    const double x10 = c1*x1 - c1*x2;
    const double x11 = c1*x4 + c1*x5;
    const double x12 = -d4*x11;
    const double x13 = -s3*s2 + x1;
    const double x14 = -d4*x13;
    const double x15 = -x4 - x5;
    const double x16 = -a2*s2 + a3*x15 - x14;
    const double x17 = a3*x10 - x12;
    const double x18 = -s1;
    const double x19 = a3*x15 - x14;
    out[0] = -c1*d2 - x8;
    out[1] = a2*c2*c1 + a3*x10 - d2*s1 - x12 - x9;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = c1*x16;
    out[7] = s1*x16;
    out[8] = -c1*(c1*x0 + x17 - x9) - s1*x8;
    out[9] = x18;
    out[10] = c1;
    out[11] = 0.0;
    out[12] = c1*x19;
    out[13] = s1*x19;
    out[14] = -c1*x17 - s1*x7;
    out[15] = x18;
    out[16] = c1;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = x11;
    out[22] = x6;
    out[23] = x13;
    out[24] = 0.0;
    out[25] = 0.0;
    out[26] = 0.0;
    out[27] = -c4*s1 - s4*x10;
    out[28] = c4*c1 - s4*x3;
    out[29] = -s4*x15;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = c5*x11 + s5*(c4*x10 - s4*s1);
    out[34] = c5*x6 + s5*(c4*x3 + c1*s4);
    out[35] = c5*x13 + c4*s5*x15;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 67 (add 23, mul 38, div 0, calls 6)
 */
void puma560_analytic_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                               double out[3*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = a2*c2;
    const double x1 = c3*s2;
    const double x2 = c2*s3;
    const double x3 = s1*x1 + s1*x2;
    const double x4 = c3*c2;
    const double x5 = s3*s2*s1 - s1*x4;
    const double x6 = -c1*s3*s2 + c1*x4;
    const double x7 = -c1*x1 - c1*x2;
    const double x8 = a2*s2;
    const double x9 = -d4*x6;
    const double x10 = d4*x5;
    const double x11 = -x3;
    const double x12 = d4*(x1 + x2);
    const double x13 = s3*s2 - x4;
    out[0] = a3*x5 - c1*d2 - c1*d3 - d4*x3 - s1*x0;
    out[1] = a2*c2*c1 + a3*x6 - d2*s1 - d3*s1 - d4*x7;
    out[2] = 0.0;
    out[3] = a3*x7 - c1*x8 - x9;
    out[4] = a3*x11 - s1*x8 - x10;
    out[5] = a3*x13 - x0 - x12;
    out[6] = a3*x7 - x9;
    out[7] = a3*x11 - x10;
    out[8] = a3*x13 - x12;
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
 *   operations: 288 (add 106, mul 172, div 0, calls 10)
 */
void puma560_jacobian_dot_dq(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double p[PUMA560_NP], double out[6])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = c3*s2;
    const double x1 = c2*s3;
    const double x2 = -x0 - x1;
    const double x3 = c3*c2;
    const double x4 = -s3*s2 + x3;
    const double x5 = -d4*x4;
    const double x6 = a3*x2 - x5;
    const double x7 = dq[0]*s1;
    const double x8 = dq[2]*x7;
    const double x9 = a2*s2;
    const double x10 = a3*x2 - x5 - x9;
    const double x11 = dq[1]*x7;
    const double x12 = dq[1]*x0;
    const double x13 = dq[2]*x0;
    const double x14 = dq[1]*x1;
    const double x15 = dq[2]*x1;
    const double x16 = x12 + x13 + x14 + x15;
    const double x17 = d4*x16;
    const double x18 = dq[1]*x3;
    const double x19 = dq[2]*x3;
    const double x20 = dq[1]*s3*s2 + dq[2]*s3*s2 - x18 - x19;
    const double x21 = dq[2]*(a3*x20 - x17);
    const double x22 = a2*c2;
    const double x23 = dq[1]*(a3*x20 - dq[1]*x22 - x17);
    const double x24 = d2*dq[0];
    const double x25 = d3*s1;
    const double x26 = dq[1]*x9;
    const double x27 = c1*x22;
    const double x28 = c1*x0;
    const double x29 = c1*x1;
    const double x30 = dq[0]*x28 + dq[0]*x29 - dq[1]*s3*s2*s1 - dq[2]*s3*s2*s1 + s1*x18 + s1*x19;
    const double x31 = -d4*x30;
    const double x32 = s3*s2;
    const double x33 = c1*x32;
    const double x34 = c3*c2*c1*dq[0] - dq[0]*x33 - s1*x12 - s1*x13 - s1*x14 - s1*x15;
    const double x35 = a3*x34;
    const double x36 = dq[0]*x25 - dq[0]*x27 + s1*x26 + x31 - x35;
    const double x37 = c1*dq[0];
    const double x38 = dq[2]*x37;
    const double x39 = dq[1]*x37;
    const double x40 = c1*d3;
    const double x41 = c1*dq[1]*x32 + c1*dq[2]*x32 - c1*x18 - c1*x19 + x0*x7 + x1*x7;
    const double x42 = d4*x41;
    const double x43 = -c1*x12 - c1*x13 - c1*x14 - c1*x15 + dq[0]*s3*s2*s1 - x3*x7;
    const double x44 = -a3*x43 + c1*x26 + dq[0]*x40 + x22*x7 + x42;
    const double x45 = s1*x3 - s1*x32;
    const double x46 = s1*x0 + s1*x1;
    const double x47 = a3*x45 + d4*x46;
    const double x48 = c1*x3 - x33;
    const double x49 = x28 + x29;
    const double x50 = a3*x48 + d4*x49;
    const double x51 = -x41;
    const double x52 = c4*x48;
    const double x53 = dq[4]*s5;
    const double x54 = s4*s1;
    const double x55 = c5*dq[4];
    const double x56 = c4*dq[3];
    const double x57 = c1*s4;
    const double x58 = dq[3]*s4;
    const double x59 = c4*x45;
    const double x60 = -x16;
    out[0] = c1*x21 + c1*x23 + dq[0]*(s1*x24 + x36) - x10*x11 - x6*x8;
    out[1] = dq[0]*(-c1*x24 - x44) + s1*x21 + s1*x23 + x10*x39 + x38*x6;
    out[2] = dq[1]*(c1*x44 + dq[0]*s1*(-x25 + x27 + x50) + s1*x36 - x37*(s1*x22 + x40 + x47))
        + dq[2]*(-c1*(a3*x43 - x42) + dq[0]*s1*x50 - s1*(-x31 + x35) - x37*x47);
    out[3] = dq[3]*x51 + dq[4]*(-c4*x37 + dq[3]*s4*s1 - dq[3]*x52 - s4*x43) + dq[5]*(c5*x51
        + s5*(c4*x43 - dq[0]*x57 - s1*x56 - x48*x58) - x49*x53 + x55*(x52 - x54)) - x38 - x39;
    out[4] = dq[3]*x30 + dq[4]*(-c4*x7 - dq[3]*x57 - dq[3]*x59 - s4*x34) + dq[5]*(c5*x30
        + s5*(c4*x34 + c1*x56 - dq[0]*x54 - x45*x58) - x46*x53 + x55*(x57 + x59)) - x11 - x8;
    out[5] = dq[3]*x60 - dq[4]*s4*x20 - dq[4]*x2*x56 + dq[5]*(c5*x60 + c4*s5*x20 + c4*x2*x55
        - s5*x2*x58 - x4*x53);
}

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 150 (add 47, mul 93, div 0, calls 10)
 */
void puma560_jacobian_derivatives(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                                  double out[6*PUMA560_NQ*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = a2*c2;
    const double x1 = c3*c2;
    const double x2 = -c1*s3*s2 + c1*x1;
    const double x3 = c3*s2;
    const double x4 = c2*s3;
    const double x5 = c1*x3 + c1*x4;
    const double x6 = -x5;
    const double x7 = s1*x3 + s1*x4;
    const double x8 = d4*x7;
    const double x9 = -s3*s2*s1 + s1*x1;
    const double x10 = -x9;
    const double x11 = c1*d3 + s1*x0;
    const double x12 = -a3*x10 + x11 + x8;
    const double x13 = a2*s2;
    const double x14 = -s3*s2 + x1;
    const double x15 = -x14;
    const double x16 = d4*x15;
    const double x17 = x3 + x4;
    const double x18 = -x17;
    const double x19 = a3*x18 - x13 - x16;
    const double x20 = -x7;
    const double x21 = a3*x9 - d4*x20;
    const double x22 = -c1;
    const double x23 = -s1;
    const double x24 = a3*x18 - x16;
    const double x25 = c4*c1;
    const double x26 = -c4*s1 - s4*x2;
    const double x27 = c1*s4;
    const double x28 = c4*x2 - s4*s1;
    const double x29 = d4*x10;
    const double x30 = a3*x20;
    const double x31 = s1*x13 + x29 - x30;
    const double x32 = -d4*x2;
    const double x33 = a3*x6 - c1*x13 - x32;
    const double x34 = d4*x17;
    const double x35 = a3*x15 - x0 - x34;
    const double x36 = a3*x15 - x34;
    const double x37 = c1*x36;
    const double x38 = s1*x36;
    const double x39 = a3*x6 - x32;
    const double x40 = -x29 + x30;
    const double x41 = -c1*x39 - s1*x40;
    const double x42 = -s4*x6;
    const double x43 = -s4*x20;
    const double x44 = -s4*x15;
    const double x45 = c4*s5;
    const double x46 = c5*x2 + x45*x6;
    const double x47 = c5*x9 + x20*x45;
    const double x48 = c5*x18;
    const double x49 = x15*x45 + x48;
    const double x50 = c4*x9 + x27;
    out[0] = -a3*x2 - c1*x0 + d2*s1 + d3*s1 + d4*x6;
    out[1] = -c1*d2 - x12;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -s1*x19;
    out[7] = c1*x19;
    out[8] = c1*x12 - c1*(x11 + x21);
    out[9] = x22;
    out[10] = x23;
    out[11] = 0.0;
    out[12] = -s1*x24;
    out[13] = c1*x24;
    out[14] = -c1*x21 - c1*(a3*x10 - x8);
    out[15] = x22;
    out[16] = x23;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = x20;
    out[22] = x5;
    out[23] = 0.0;
    out[24] = 0.0;
    out[25] = 0.0;
    out[26] = 0.0;
    out[27] = -s4*x10 - x25;
    out[28] = x26;
    out[29] = 0.0;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = c5*x20 + s5*(c4*x10 - x27);
    out[34] = c5*x5 + s5*x28;
    out[35] = 0.0;
    out[36] = x31;
    out[37] = x33;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = c1*x35;
    out[43] = s1*x35;
    out[44] = -c1*x33 + s1*x31;
    out[45] = 0.0;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = x37;
    out[49] = x38;
    out[50] = x41;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = 0.0;
    out[55] = 0.0;
    out[56] = 0.0;
    out[57] = x2;
    out[58] = x9;
    out[59] = x18;
    out[60] = 0.0;
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = x42;
    out[64] = x43;
    out[65] = x44;
    out[66] = 0.0;
    out[67] = 0.0;
    out[68] = 0.0;
    out[69] = x46;
    out[70] = x47;
    out[71] = x49;
    out[72] = -x40;
    out[73] = x39;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = x37;
    out[79] = x38;
    out[80] = x41;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = x37;
    out[85] = x38;
    out[86] = x41;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = 0.0;
    out[91] = 0.0;
    out[92] = 0.0;
    out[93] = x2;
    out[94] = x9;
    out[95] = x18;
    out[96] = 0.0;
    out[97] = 0.0;
    out[98] = 0.0;
    out[99] = x42;
    out[100] = x43;
    out[101] = x44;
    out[102] = 0.0;
    out[103] = 0.0;
    out[104] = 0.0;
    out[105] = x46;
    out[106] = x47;
    out[107] = x49;
    out[108] = 0.0;
    out[109] = 0.0;
    out[110] = 0.0;
    out[111] = 0.0;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = 0.0;
    out[115] = 0.0;
    out[116] = 0.0;
    out[117] = 0.0;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = 0.0;
    out[121] = 0.0;
    out[122] = 0.0;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = 0.0;
    out[127] = 0.0;
    out[128] = 0.0;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = 0.0;
    out[133] = 0.0;
    out[134] = 0.0;
    out[135] = -x28;
    out[136] = -x50;
    out[137] = -c4*x18;
    out[138] = 0.0;
    out[139] = 0.0;
    out[140] = 0.0;
    out[141] = s5*x26;
    out[142] = s5*(-s4*x9 + x25);
    out[143] = -s5*s4*x18;
    out[144] = 0.0;
    out[145] = 0.0;
    out[146] = 0.0;
    out[147] = 0.0;
    out[148] = 0.0;
    out[149] = 0.0;
    out[150] = 0.0;
    out[151] = 0.0;
    out[152] = 0.0;
    out[153] = 0.0;
    out[154] = 0.0;
    out[155] = 0.0;
    out[156] = 0.0;
    out[157] = 0.0;
    out[158] = 0.0;
    out[159] = 0.0;
    out[160] = 0.0;
    out[161] = 0.0;
    out[162] = 0.0;
    out[163] = 0.0;
    out[164] = 0.0;
    out[165] = 0.0;
    out[166] = 0.0;
    out[167] = 0.0;
    out[168] = 0.0;
    out[169] = 0.0;
    out[170] = 0.0;
    out[171] = 0.0;
    out[172] = 0.0;
    out[173] = 0.0;
    out[174] = 0.0;
    out[175] = 0.0;
    out[176] = 0.0;
    out[177] = c5*x28 - s5*x5;
    out[178] = c5*x50 - s5*x7;
    out[179] = c4*x48 - s5*x14;
    out[180] = 0.0;
    out[181] = 0.0;
    out[182] = 0.0;
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = 0.0;
    out[187] = 0.0;
    out[188] = 0.0;
    out[189] = 0.0;
    out[190] = 0.0;
    out[191] = 0.0;
    out[192] = 0.0;
    out[193] = 0.0;
    out[194] = 0.0;
    out[195] = 0.0;
    out[196] = 0.0;
    out[197] = 0.0;
    out[198] = 0.0;
    out[199] = 0.0;
    out[200] = 0.0;
    out[201] = 0.0;
    out[202] = 0.0;
    out[203] = 0.0;
    out[204] = 0.0;
    out[205] = 0.0;
    out[206] = 0.0;
    out[207] = 0.0;
    out[208] = 0.0;
    out[209] = 0.0;
    out[210] = 0.0;
    out[211] = 0.0;
    out[212] = 0.0;
    out[213] = 0.0;
    out[214] = 0.0;
    out[215] = 0.0;
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 326 (add 129, mul 187, div 0, calls 10)
 */
void puma560_mass_matrix(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                         double out[PUMA560_NQ*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = m4 + m5 + m6;
    const double x1 = m3 + x0;
    const double x2 = -0.016*m2;
    const double x3 = d3*x1;
    const double x4 = 0.032*m6;
    const double x5 = s5*s4;
    const double x6 = x4*x5;
    const double x7 = 0.014*m3 + x6;
    const double x8 = d3*d3;
    const double x9 = 2.0*d3*x7;
    const double x13 = a3*a3;
    const double x14 = s5*x4;
    const double x15 = c4*x14;
    const double x16 = a3*x15;
    const double x17 = 2.0*x16;
    const double x18 = c5*c5;
    const double x20 = s5*s5;
    const double x21 = 0.00015 + 0.001024*m6;
    const double x22 = c6*c6*x21 + s6*s6*x21;
    const double x23 = 0.0003 + x22;
    const double x24 = 0.0013 + 0.00033999999999999997*x18 + x20*x23;
    const double x25 = 0.0125 + 0.00019600000000000002*m3 + x0*x13 + x17 + x24;
    const double x26 = c5*x4;
    const double x27 = -0.019*m4 + x26;
    const double x28 = -x27;
    const double x29 = a3*x0;
    const double x30 = c5*s5;
    const double x31 = 0.00033999999999999997*x30 - x23*x30;
    const double x32 = -c4*x31 + d4*x15;
    const double x33 = -a3*x28 + d4*x29 + x32;
    const double x34 = c3*x33;
    const double x35 = -s3*x25 + x34;
    const double x36 = s3*x33;
    const double x37 = c4*c4;
    const double x38 = 0.0018 + 0.000361*m4;
    const double x39 = 0.00033999999999999997*x20 + x18*x23 + x38;
    const double x40 = s4*s4;
    const double x41 = 0.0004 + x22;
    const double x42 = x38 + x41;
    const double x43 = d4*d4;
    const double x45 = 0.066 - 2.0*d4*x28;
    const double x46 = 0.005096000000000001*m3 + x0*x43 + x37*x39 + x40*x42 + x45;
    const double x47 = c3*x46 - x36;
    const double x48 = 0.006*m2;
    const double x49 = x15 + x29;
    const double x50 = s3*x49;
    const double x51 = 0.07*m3 + d4*x0 + x27;
    const double x52 = -x51;
    const double x53 = c3*x52 + x50;
    const double x54 = -0.068*x48 - a2*x53 + c3*x35 + s3*x47;
    const double x56 = a2*a2;
    const double x57 = c3*x49;
    const double x58 = -s3*x52 + x57;
    const double x59 = 2.0*a2*x58;
    const double x60 = d4*x6;
    const double x61 = 0.0009800000000000002*m3 - s4*x31 + x60;
    const double x62 = -a3*x6 + c4*s4*x39 - c4*s4*x42;
    const double x63 = -c3*x62 + s3*x61;
    const double x64 = -c2*(-0.006*x2 + c3*x61 - d3*x53 + s3*x62) - d2*(c2*(-x48 - x53)
        - s2*(0.068*m2 + a2*x1 + x58)) - s2*(-0.068*x2 - a2*x3 - a2*x7 - d3*x58 - x63);
    const double x65 = c3*x51 - x50;
    const double x66 = s3*x51 + x57;
    const double x67 = -c2*(c3*x61 + d3*x65 + s3*x62) - d2*(c2*x65 - s2*x66) - s2*(-d3*x66 - x63);
    const double x68 = d3*x6;
    const double x69 = -x32;
    const double x70 = -x16 - x24;
    const double x71 = -c2*(-a2*x15 - c3*x68 + c3*x70 + s3*x69) - d2*(0.032*m6*s5*s4*s3*s2
        - c3*c2*x6) - s2*(c3*x69 + s3*x68 - s3*x70);
    const double x72 = c4*c3;
    const double x73 = -s3*x14 + x26*x72;
    const double x74 = c4*s3*x26 + c3*x14;
    const double x75 = s4*x26;
    const double x76 = a3*x75;
    const double x77 = -d4*x75 - s4*x41;
    const double x78 = -c2*(-a2*x75 - c3*x76 + d3*x73 + s3*x77) - d2*(c2*x73 - s2*x74) - s2*(c3*x77
        - d3*x74 + s3*x76);
    const double x79 = 4e-05*c5;
    const double x80 = -c2*(4e-05*c4*s5*s3 - c3*x79) - s2*(4e-05*s5*x72 + s3*x79);
    const double x81 = 0.004900000000000001*m3 - x0*(-x13 - x43) + x17 + x37*x42 + x39*x40 + x45;
    const double x82 = a2*x66 + x81;
    const double x83 = -s4*x31 + x60;
    const double x84 = -a2*s3*x6 - x83;
    const double x85 = a3*x14 + c4*d4*x26 + c4*x41;
    const double x86 = a2*x74 + x85;
    const double x87 = 4e-05*x5;
    const double x88 = -x83;
    out[0] = 2.0*d2*(x2 + x3 + x7) + 1.49076360437411 - c2*(-c2*(0.524 + 0.004880000000000001*m2
        + c3*(c3*x25 + x36) + s3*(s3*x46 + x34) - x1*(-x56 - x8) + x59 + x9) - s2*x54) + d2*d2*(m2
        + x1) - s2*(-c2*x54 - s2*(0.13 + 0.000292*m2 + c3*x47 - s3*x35 + x1*x8 + x9));
    out[1] = x64;
    out[2] = x67;
    out[3] = x71;
    out[4] = x78;
    out[5] = x80;
    out[6] = x64;
    out[7] = 5.293246358025 + 0.004660000000000001*m2 + x1*x56 + x59 + x81;
    out[8] = x82;
    out[9] = x84;
    out[10] = x86;
    out[11] = x87;
    out[12] = x67;
    out[13] = x82;
    out[14] = 0.86242563124731 + x81;
    out[15] = x88;
    out[16] = x85;
    out[17] = x87;
    out[18] = x71;
    out[19] = x84;
    out[20] = x88;
    out[21] = 0.2023536943736 + x24;
    out[22] = 0.0;
    out[23] = x79;
    out[24] = x78;
    out[25] = x86;
    out[26] = x85;
    out[27] = 0.0;
    out[28] = 0.181052127515 + x41;
    out[29] = 0.0;
    out[30] = x80;
    out[31] = x87;
    out[32] = x87;
    out[33] = x79;
    out[34] = 0.0;
    out[35] = 0.20586599086;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 565 (add 221, mul 334, div 0, calls 10)
 */
void puma560_coriolis(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                      const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = c2*dq[0];
    const double x1 = ((2.0/125.0))*x0;
    const double x2 = ((3.0/500.0))*dq[1];
    const double x3 = x1 - x2;
    const double x4 = dq[0]*s2;
    const double x5 = -0.006*x4 + 0.068*x0;
    const double x6 = m2*(-dq[1]*x1 + dq[1]*x3 + x4*x5);
    const double x7 = dq[0]*s3;
    const double x8 = s2*x7;
    const double x9 = dq[1]*x8;
    const double x10 = dq[0]*dq[0];
    const double x11 = c2*s2*x10;
    const double x12 = a2*x11;
    const double x13 = c3*x12;
    const double x14 = c3*dq[0];
    const double x15 = c2*x14;
    const double x16 = x15 - x8;
    const double x17 = -x16;
    const double x18 = dq[2]*x17;
    const double x19 = dq[1] + dq[2];
    const double x20 = ((7.0/100.0))*dq[1];
    const double x21 = -0.014*x15 + 0.014*x8 + 0.07*dq[2] + x20;
    const double x22 = s2*x14;
    const double x23 = c2*x7;
    const double x24 = -x22 - x23;
    const double x25 = 0.07*x22 + 0.07*x23;
    const double x26 = c2*c2*x10;
    const double x27 = a2*dq[1];
    const double x28 = d3*x4 + x27;
    const double x29 = -a2*x26 + d3*dq[0]*dq[1]*s2 - dq[1]*x28;
    const double x30 = s3*x29;
    const double x31 = m3*(0.014*c3*c2*dq[0]*dq[1] - 0.014*x18 - 0.014*x9 + x13 + x19*x21 - x24*x25
        - x30);
    const double x32 = c4*x19;
    const double x33 = s4*x24;
    const double x34 = x32 - x33;
    const double x35 = 0.019*s4*x24 - 0.019*x32;
    const double x36 = s4*x19;
    const double x37 = c4*x24;
    const double x38 = x36 + x37;
    const double x39 = 0.019*x36 + 0.019*x37;
    const double x40 = x19*x19;
    const double x41 = -a3*x17 - d4*x24;
    const double x42 = d4*x40 + x13 - x24*x41 - x30;
    const double x43 = -x42;
    const double x44 = c3*x29 + s3*x12;
    const double x45 = -a3*x40 + x17*x41 + x44;
    const double x46 = dq[1]*x22;
    const double x47 = dq[1]*x23;
    const double x48 = -dq[2]*x24 + x46 + x47;
    const double x49 = -dq[1]*x15 + x18 + x9;
    const double x50 = d2*x10;
    const double x51 = d3*x26 + x27*x4 + x28*x4 + x50;
    const double x52 = a3*x19*x24 - a3*x48 - d4*x17*x19 - d4*x49 - x51;
    const double x53 = c4*x45 + s4*x52;
    const double x54 = c5*x43 + s5*x53;
    const double x55 = dq[4] + x34;
    const double x56 = s6*x55;
    const double x57 = dq[3] + x16;
    const double x58 = s5*x57;
    const double x59 = c5*x38;
    const double x60 = -x58 + x59;
    const double x61 = c6*x60;
    const double x62 = x56 + x61;
    const double x63 = -0.032*x56 - 0.032*x61;
    const double x64 = c6*x55;
    const double x65 = s6*x60;
    const double x66 = x64 - x65;
    const double x67 = 0.032*x64 - 0.032*x65;
    const double x68 = -m5*x54 - m6*(x54 + x62*x63 - x66*x67);
    const double x69 = c5*x53 - s5*x43;
    const double x70 = dq[3]*x38;
    const double x71 = s4*x49;
    const double x72 = -x70 - x71;
    const double x73 = c6*x72;
    const double x74 = dq[5]*x62;
    const double x75 = c5*x57;
    const double x76 = s5*x38;
    const double x77 = x75 + x76;
    const double x78 = dq[5] + x77;
    const double x79 = -x48;
    const double x80 = s5*x79;
    const double x81 = -x77;
    const double x82 = dq[4]*x81;
    const double x83 = dq[3]*x34;
    const double x84 = c4*x49;
    const double x85 = x83 + x84;
    const double x86 = c5*x85;
    const double x87 = -x80 + x82 + x86;
    const double x88 = s6*x87;
    const double x89 = c4*x52 - s4*x45;
    const double x90 = 0.032*x73 - 0.032*x74 - 0.032*x88 + c6*x69 + s6*x89 - x63*x78;
    const double x91 = c6*m6;
    const double x92 = s6*x72;
    const double x93 = dq[5]*x66;
    const double x94 = c6*x87;
    const double x95 = -0.032*x92 - 0.032*x93 - 0.032*x94 + c6*x89 - s6*x69 + x67*x78;
    const double x96 = m6*s6;
    const double x97 = m5*x69 + x90*x91 - x95*x96;
    const double x98 = c5*x68 - m4*(-x34*x35 + x38*x39 - x42) + s5*x97;
    const double x99 = x31 + x98;
    const double x100 = 0.014*x22 + 0.014*x23;
    const double x101 = dq[2]*x24;
    const double x102 = m3*(-0.014*x101 + 0.014*x46 + 0.014*x47 - x100*x19 + x17*x25 + x44);
    const double x103 = m4*(0.019*x83 + 0.019*x84 + x35*x57 + x89);
    const double x104 = m5*x89 + x103 + x90*x96 + x91*x95;
    const double x105 = m4*(0.019*x70 + 0.019*x71 - x39*x57 + x53);
    const double x106 = c5*x97 - s5*x68 + x105;
    const double x107 = c4*x106 - s4*x104;
    const double x108 = x102 + x107;
    const double x109 = c3*x99 + s3*x108;
    const double x110 = ((2.0/125.0))*x4;
    const double x111 = 0.068*dq[1] - x110;
    const double x112 = m2*(-dq[1]*x110 - dq[1]*x111 - x0*x5);
    const double x113 = c3*x108 - s3*x99;
    const double x114 = m2*(-0.068*dq[1]*x4 + c2*dq[0]*x3 - x0*x2 - x111*x4 - x50);
    const double x115 = -0.066*x22 - 0.066*x23;
    const double x116 = c4*x104 + s4*x106;
    const double x117 = ((33.0/500.0))*dq[1];
    const double x118 = 0.066*dq[2] + x117;
    const double x119 = 0.0004*dq[4] + 0.0004*x32 - 0.0004*x33;
    const double x120 = -0.0003*x58 + 0.0003*x59;
    const double x121 = c5*x79;
    const double x122 = s5*x85;
    const double x123 = dq[4]*x60;
    const double x124 = 0.00015*x64 - 0.00015*x65;
    const double x125 = 0.00015*x56 + 0.00015*x61;
    const double x126 = x124*x62 - x125*x66;
    const double x127 = -0.00034*x121 - 0.00034*x122 - 0.00034*x123 - x119*x60 + x120*x55 - x126;
    const double x128 = -0.0003*x75 - 0.0003*x76;
    const double x129 = 4e-05*dq[5] + 4e-05*x75 + 4e-05*x76;
    const double x130 = ((4.0/125.0))*m6;
    const double x131 = 0.00015*x73 - 0.00015*x74 - 0.00015*x88 + x125*x78 - x129*x62 + x130*x90;
    const double x132 = 0.00015*x92 + 0.00015*x93 + 0.00015*x94 - x124*x78 + x129*x66 - x130*x95;
    const double x133 = -0.0003*x80 + 0.0003*x82 + 0.0003*x86 + c6*x132 - s6*x131 + x119*x81
        - x128*x55;
    const double x134 = 0.0018*x36 + 0.0018*x37;
    const double x135 = 0.0018*x32 - 0.0018*x33;
    const double x136 = c5*x127 + s5*x133 + x134*x34 - x135*x38;
    const double x137 = -0.0138*x101 + 0.0138*x46 + 0.0138*x47 + 0.014*x102 - a3*x116 + x115*x19
        - x118*x24 + x136;
    const double x138 = 0.0125*dq[0]*s3*s2 - 0.0125*x15;
    const double x139 = m3*(0.07*c3*c2*dq[0]*dq[1] - 0.07*x18 + x100*x24 - x17*x21 - x20*x8 - x51);
    const double x140 = 0.0013*dq[3] + 0.0013*x15 - 0.0013*x8;
    const double x141 = x120*x81;
    const double x142 = -0.0022*x70 - 0.0022*x71 - 0.019*x105 + c6*x131 + s6*x132 + x128*x60
        + x134*x57 - x140*x38 - x141;
    const double x143 = 0.0018*x83 + 0.0018*x84 + 0.019*x103 + c5*x133 - s5*x127 - x135*x57
        + x140*x34;
    const double x144 = -0.014*x31 - 0.07*x139 + 0.066*dq[0]*dq[1]*s3*s2 + 0.066*dq[2]*x17 + c4*x143
        - d4*x116 - s4*x142 - x117*x15 + x118*x17 - x138*x19;
    const double x145 = 0.07*x102 + a3*x98 + c4*x142 + d4*x107 + s4*x143 - x115*x17 + x138*x24;
    out[0] = -c2*(-0.068*x114 - 0.016*x112 + 0.933*dq[1]*x4 - a2*(x116 + x139) + c3*x137 + d3*x113
        + s3*x144) - d2*(c2*(x112 + x113) - s2*(x109 + x6)) - s2*(0.006*x114 + 0.016*x6
        - 0.145*dq[1]*x0 + c3*x144 - d3*x109 - s3*x137);
    out[1] = -0.006*x112 + 0.068*x6 + 0.394*x11 + a2*x109 + x145;
    out[2] = x145;
    out[3] = 0.0013*dq[2]*x24 - 0.0013*x46 - 0.0013*x47 - x136;
    out[4] = -0.0004*x70 - 0.0004*x71 + c6*x131 + s6*x132 + x128*x60 - x141;
    out[5] = 4e-05*x121 + 4e-05*x122 + 4e-05*x123 + x126;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1719 (add 651, mul 1058, div 0, calls 10)
 */
void puma560_coriolis_matrix(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = ((1.0/2.0))*c2;
    const double x1 = ((17.0/250.0))*c2;
    const double x2 = ((3.0/500.0))*s2;
    const double x3 = dq[0]*(x1 - x2);
    const double x4 = dq[0]*x1 - dq[0]*x2;
    const double x5 = m2*(-x0*x3 - x0*x4);
    const double x6 = c3*c2;
    const double x7 = 0.014*s3*s2 - 0.014*x6;
    const double x8 = dq[1] + dq[2];
    const double x9 = ((1.0/2.0))*x8;
    const double x10 = s3*s2;
    const double x11 = -x10 + x6;
    const double x12 = -x11;
    const double x13 = dq[2]*x12;
    const double x14 = c3*s2;
    const double x15 = dq[0]*x14;
    const double x16 = c2*s3;
    const double x17 = dq[0]*x16;
    const double x18 = 0.07*x15 + 0.07*x17;
    const double x19 = -x14 - x16;
    const double x20 = ((1.0/2.0))*x19;
    const double x21 = 0.07*x14 + 0.07*x16;
    const double x22 = -x15 - x17;
    const double x23 = ((1.0/2.0))*x22;
    const double x24 = ((7.0/1000.0))*dq[1];
    const double x25 = c2*c2;
    const double x26 = a2*dq[0]*x25;
    const double x27 = s3*x26;
    const double x28 = dq[0]*x6;
    const double x29 = a2*s2*x28;
    const double x30 = x27 + x29;
    const double x31 = m3*(-0.007*x13 - x10*x24 - x18*x20 - x21*x23 + x24*x6 + x30 + x7*x9);
    const double x32 = s4*x8;
    const double x33 = c4*x22;
    const double x34 = x32 + x33;
    const double x35 = c4*x19;
    const double x36 = ((19.0/2000.0))*x35;
    const double x37 = c4*x8;
    const double x38 = s4*x22;
    const double x39 = x37 - x38;
    const double x40 = s4*x19;
    const double x41 = ((19.0/2000.0))*x40;
    const double x42 = 0.019*x32 + 0.019*x33;
    const double x43 = ((1.0/2.0))*x35;
    const double x44 = 0.019*s4*x22 - 0.019*x37;
    const double x45 = ((1.0/2.0))*x40;
    const double x46 = -a3*x12 - d4*x19;
    const double x47 = ((1.0/2.0))*x46;
    const double x48 = dq[0]*x10;
    const double x49 = x28 - x48;
    const double x50 = -x49;
    const double x51 = -a3*x50 - d4*x22;
    const double x52 = ((1.0/2.0))*x51;
    const double x53 = 0.5*x19*x51 + 0.5*x22*x46 - x30;
    const double x54 = a2*c2*x48 - c3*x26;
    const double x55 = x12*x52 + x47*x50 + x54;
    const double x56 = ((1.0/2.0))*dq[1];
    const double x57 = -0.5*dq[2]*x19 + x14*x56 + x16*x56;
    const double x58 = 0.5*dq[2]*x12 + x10*x56 - x56*x6;
    const double x59 = d4*x8;
    const double x60 = ((1.0/2.0))*x12;
    const double x61 = d2*dq[0];
    const double x62 = a2*dq[1];
    const double x63 = d3*dq[0];
    const double x64 = ((1.0/2.0))*s2;
    const double x65 = s2*s2;
    const double x66 = 0.5*x63*x65 + x25*x63 + x61 + x62*x64 + x64*(s2*x63 + x62);
    const double x67 = 0.5*a3*x19*x8 - a3*x57 - d4*x58 - x59*x60 - x66;
    const double x68 = c4*x55 + s4*x67;
    const double x69 = c5*x53 + s5*x68;
    const double x70 = s5*x11;
    const double x71 = c5*x35;
    const double x72 = -x70 + x71;
    const double x73 = c6*x72;
    const double x74 = 0.032*s6*s4*x19 - 0.032*x73;
    const double x75 = dq[4] + x39;
    const double x76 = s6*x75;
    const double x77 = dq[3] + x49;
    const double x78 = s5*x77;
    const double x79 = c5*x34;
    const double x80 = -x78 + x79;
    const double x81 = c6*x80;
    const double x82 = x76 + x81;
    const double x83 = ((1.0/2.0))*x82;
    const double x84 = -0.032*x76 - 0.032*x81;
    const double x85 = s6*x40;
    const double x86 = x73 - x85;
    const double x87 = ((1.0/2.0))*x86;
    const double x88 = c6*x40;
    const double x89 = s6*x72;
    const double x90 = -0.032*x88 - 0.032*x89;
    const double x91 = c6*x75;
    const double x92 = s6*x80;
    const double x93 = x91 - x92;
    const double x94 = ((1.0/2.0))*x93;
    const double x95 = 0.032*x91 - 0.032*x92;
    const double x96 = -x88 - x89;
    const double x97 = ((1.0/2.0))*x96;
    const double x98 = -m5*x69 - m6*(x69 + x74*x83 + x84*x87 - x90*x94 - x95*x97);
    const double x99 = c5*x68 - s5*x53;
    const double x100 = ((1.0/2.0))*dq[3];
    const double x101 = s4*x58;
    const double x102 = -x100*x35 - x101;
    const double x103 = dq[5]*x86;
    const double x104 = c5*x77;
    const double x105 = s5*x34;
    const double x106 = x104 + x105;
    const double x107 = dq[5] + x106;
    const double x108 = ((1.0/2.0))*x107;
    const double x109 = c5*x11;
    const double x110 = s5*x35;
    const double x111 = x109 + x110;
    const double x112 = ((1.0/2.0))*x111;
    const double x113 = -x57;
    const double x114 = s5*x113;
    const double x115 = -x111;
    const double x116 = dq[4]*x115;
    const double x117 = c4*x58;
    const double x118 = -x100*x40 + x117;
    const double x119 = c5*x118;
    const double x120 = 0.5*x116 - x114 + x119;
    const double x121 = s6*x120;
    const double x122 = c4*x67 - s4*x55;
    const double x123 = 0.032*c6*x102 - 0.032*x121 - 0.016*x103 + c6*x99 + s6*x122 - x108*x74
        - x112*x84;
    const double x124 = c6*m6;
    const double x125 = s6*x102;
    const double x126 = dq[5]*x96;
    const double x127 = c6*x120;
    const double x128 = 0.5*x107*x90 + 0.5*x111*x95 - 0.032*x125 - 0.032*x127 - 0.016*x126 + c6*x122
        - s6*x99;
    const double x129 = m6*s6;
    const double x130 = m5*x99 + x123*x124 - x128*x129;
    const double x131 = c5*x98 - m4*(x19*x52 + x22*x47 - x27 - x29 + x34*x36 - x39*x41 + x42*x43
        + x44*x45) + s5*x130;
    const double x132 = x131 + x31;
    const double x133 = ((1.0/2.0))*x50;
    const double x134 = dq[2]*x19;
    const double x135 = 0.014*x14 + 0.014*x16;
    const double x136 = m3*(-0.007*x134 + x133*x21 - x135*x9 + x14*x24 + x16*x24 + x18*x60 + x54);
    const double x137 = ((1.0/2.0))*x11;
    const double x138 = m4*(0.019*x117 - dq[3]*x41 + x122 + x137*x44 + x41*x77);
    const double x139 = m5*x122 + x123*x129 + x124*x128 + x138;
    const double x140 = m4*(0.019*x101 + dq[3]*x36 - x137*x42 - x36*x77 + x68);
    const double x141 = c5*x130 - s5*x98 + x140;
    const double x142 = c4*x141 - s4*x139;
    const double x143 = x136 + x142;
    const double x144 = c3*x143 - s3*x132;
    const double x145 = m2*(x3*x64 + x4*x64);
    const double x146 = c3*x132 + s3*x143;
    const double x147 = c2*dq[1];
    const double x148 = dq[1]*s2;
    const double x149 = ((3.0/500.0))*dq[1];
    const double x150 = ((2.0/125.0))*dq[0];
    const double x151 = m2*(0.008*dq[0]*x25 + 0.008*dq[0]*x65 + 0.5*c2*(c2*x150 - x149) - 0.034*x148
        - 0.003*x147 - x61 - x64*(0.068*dq[1] - s2*x150));
    const double x152 = -0.066*x14 - 0.066*x16;
    const double x153 = c4*x139 + s4*x141;
    const double x154 = 0.066*dq[1] + 0.066*dq[2];
    const double x155 = ((69.0/10000.0))*dq[1];
    const double x156 = 0.0002*dq[4] + 0.0002*x37 - 0.0002*x38;
    const double x157 = -0.0003*x70 + 0.0003*x71;
    const double x158 = c5*x113;
    const double x159 = s5*x118;
    const double x160 = dq[4]*x72;
    const double x161 = -0.0003*x78 + 0.0003*x79;
    const double x162 = ((1.0/2.0))*x161;
    const double x163 = -7.5e-05*x88 - 7.5e-05*x89;
    const double x164 = 7.5e-05*x91 - 7.5e-05*x92;
    const double x165 = 0.00015*x73 - 0.00015*x85;
    const double x166 = 0.00015*x76 + 0.00015*x81;
    const double x167 = x163*x82 + x164*x86 - x165*x94 - x166*x97;
    const double x168 = 0.0002*s4*x19*x80 - 0.00034*x158 - 0.00034*x159 - 0.00017*x160
        + 0.5*x157*x75 - x156*x72 - x162*x40 - x167;
    const double x169 = -0.0003*x109 - 0.0003*x110;
    const double x170 = -x106;
    const double x171 = -0.0003*x104 - 0.0003*x105;
    const double x172 = ((1.0/2.0))*x171;
    const double x173 = 4e-05*dq[5] + 4e-05*x104 + 4e-05*x105;
    const double x174 = 4e-05*x109 + 4e-05*x110;
    const double x175 = ((4.0/125.0))*m6;
    const double x176 = -7.5e-05*x103 + 0.00015*c6*x102 - 0.00015*x121 + x108*x165 + x112*x166
        + x123*x175 - x173*x87 - x174*x83;
    const double x177 = 7.5e-05*x126 + 0.00015*x125 + 0.00015*x127 - x107*x163 - x111*x164
        - x128*x175 + x173*x97 + x174*x94;
    const double x178 = -0.0002*x170*x40 - 0.0003*x114 + 0.0003*x119 + 0.00015*x116 - 0.5*x169*x75
        + c6*x177 - s6*x176 + x115*x156 + x172*x40;
    const double x179 = 0.0018*x37 - 0.0018*x38;
    const double x180 = 0.0018*x32 + 0.0018*x33;
    const double x181 = ((9.0/10000.0))*x40;
    const double x182 = 0.0009*x35*x39 + c5*x168 + s5*x178 - x179*x43 - x180*x45 + x181*x34;
    const double x183 = 0.014*x136 - 0.0069*x134 - 0.5*x154*x19 - a3*x153 + x14*x155 + x152*x9
        + x155*x16 + x182;
    const double x184 = 0.0125*s3*s2 - 0.0125*x6;
    const double x185 = 0.07*dq[1] + 0.07*dq[2];
    const double x186 = m3*(0.035*c3*c2*dq[1] - 0.035*dq[1]*x10 - 0.035*x13 + 0.5*x135*x22
        + 0.5*x19*(0.014*x15 + 0.014*x17) - x133*x7 - x60*(-0.014*x28 + 0.014*x48 + x185) - x66);
    const double x187 = dq[3]*x35;
    const double x188 = 0.0013*dq[3] + 0.0013*x28 - 0.0013*x48;
    const double x189 = -0.00065*x10 + 0.00065*x6;
    const double x190 = x115*x162;
    const double x191 = ((1.0/2.0))*x157*x170;
    const double x192 = 0.0009*c4*x19*x77 - 0.0022*x101 - 0.0011*x187 - 0.019*x140 + 0.5*x11*x180
        + 0.5*x169*x80 + 0.5*x171*x72 + c6*x176 + s6*x177 - x188*x43 - x189*x34 - x190 - x191;
    const double x193 = 0.0018*x117 + 0.019*x138 + c5*x178 - dq[3]*x181 - s5*x168 - x137*x179
        + x181*x77 - x188*x45 + x189*x39;
    const double x194 = -0.014*x31 - 0.07*x186 + 0.033*dq[1]*s3*s2 - 0.033*dq[1]*x6
        + 0.033*dq[2]*x12 + 0.5*x12*x154 + c4*x193 - d4*x153 - s4*x192 - x184*x9;
    const double x195 = dq[0]*s2;
    const double x196 = 0.07*x136 + a3*x131 + c4*x192 + d4*x142 + s4*x193 - x133*x152 + x184*x23
        + x20*(0.0125*dq[0]*s3*s2 - 0.0125*x28) - x60*(-0.066*x15 - 0.066*x17);
    const double x197 = ((13.0/20000.0))*dq[1];
    const double x198 = s3*x62;
    const double x199 = m3*(x185 + x198);
    const double x200 = ((1.0/2.0))*c4;
    const double x201 = x200*x44;
    const double x202 = x198 + x59;
    const double x203 = -x202;
    const double x204 = c3*x62;
    const double x205 = -a3*x8 - x204;
    const double x206 = a2*x195;
    const double x207 = 0.5*x15 + 0.5*x17;
    const double x208 = 0.5*dq[0]*s3*s2 - 0.5*x28;
    const double x209 = -0.5*a3*x22 + a3*x207 + d4*x133 + d4*x208;
    const double x210 = -x206 - x209;
    const double x211 = c4*x205 + s4*x210;
    const double x212 = c5*x203 + s5*x211;
    const double x213 = c4*s6;
    const double x214 = c5*s4;
    const double x215 = c6*x214;
    const double x216 = -0.032*x213 - 0.032*x215;
    const double x217 = x213 + x215;
    const double x218 = ((1.0/2.0))*x217;
    const double x219 = c6*c4;
    const double x220 = s6*x214;
    const double x221 = x219 - x220;
    const double x222 = ((1.0/2.0))*x221;
    const double x223 = x222*x95;
    const double x224 = 0.032*x219 - 0.032*x220;
    const double x225 = x224*x94;
    const double x226 = -m5*x212 - m6*(x212 + x216*x83 + x218*x84 - x223 - x225);
    const double x227 = c5*x211 - s5*x203;
    const double x228 = c4*x210 - s4*x205;
    const double x229 = s4*x208;
    const double x230 = -s4*x100 - x229;
    const double x231 = dq[5]*x217;
    const double x232 = ((1.0/2.0))*s4;
    const double x233 = dq[4]*s5;
    const double x234 = -x207;
    const double x235 = s5*x234;
    const double x236 = c4*x208;
    const double x237 = c4*x100 + x236;
    const double x238 = c5*x237 - x232*x233 - x235;
    const double x239 = s6*x238;
    const double x240 = s5*x232;
    const double x241 = -0.032*c6*x230 + 0.032*x239 + 0.016*x231 + x108*x216 + x240*x84;
    const double x242 = c6*x227 + s6*x228 - x241;
    const double x243 = dq[5]*x221;
    const double x244 = c6*x238;
    const double x245 = s6*x230;
    const double x246 = -0.5*s5*s4*x95 - 0.5*x107*x224 + 0.032*x244 + 0.032*x245 + 0.016*x243;
    const double x247 = c6*x228 - s6*x227 - x246;
    const double x248 = m5*x227 + x124*x242 - x129*x247;
    const double x249 = c5*x226 - m4*(0.0095*c4*x39 + 0.0095*s4*x34 + 0.5*s4*x42 - x201 - x202)
        + s5*x248;
    const double x250 = x199 + x249;
    const double x251 = s3*x250;
    const double x252 = m3*x204;
    const double x253 = ((19.0/2000.0))*c4;
    const double x254 = 0.019*x236 + dq[3]*x253 - x253*x77;
    const double x255 = m4*(x228 + x254);
    const double x256 = m5*x228 + x124*x247 + x129*x242 + x255;
    const double x257 = s4*x256;
    const double x258 = ((19.0/2000.0))*s4;
    const double x259 = 0.019*x229 + dq[3]*x258 - x258*x77;
    const double x260 = m4*(x211 + x259);
    const double x261 = c5*x248 - s5*x226 + x260;
    const double x262 = c4*x261 - x252 - x257;
    const double x263 = c3*x250 + s3*x262;
    const double x264 = c2*dq[0];
    const double x265 = dq[1]*m2;
    const double x266 = -0.006*x264 - 0.068*x195;
    const double x267 = c4*x256 + s4*x261;
    const double x268 = 0.00015*x213 + 0.00015*x215;
    const double x269 = s5*s4;
    const double x270 = ((1.0/50000.0))*x269;
    const double x271 = -7.5e-05*x231 + 0.00015*c6*x230 - 0.00015*x239 + x108*x268 + x166*x240
        - x173*x218 - x270*x82;
    const double x272 = x175*x242 + x271;
    const double x273 = 0.00015*x219 - 0.00015*x220;
    const double x274 = 7.5e-05*x243 + 0.00015*x244 + 0.00015*x245 - x108*x273 - x164*x269
        + x173*x222 + x270*x93;
    const double x275 = -x175*x247 + x274;
    const double x276 = s5*x156;
    const double x277 = -0.0002*c4*x170 - 0.0003*c5*x237 + 0.0003*x235 - 0.00015*s5*s4*x75
        + 0.00015*s4*x233 + c4*x172 + s4*x276;
    const double x278 = c6*x275 - s6*x272 - x277;
    const double x279 = c5*x234;
    const double x280 = s5*x237;
    const double x281 = dq[4]*x214;
    const double x282 = x164*x217 - x166*x222 - x268*x94 + x273*x83;
    const double x283 = -0.0002*c4*x80 + 0.00015*c5*s4*x75 - 0.00034*x279 - 0.00034*x280
        - 0.00017*x281 + 0.5*c4*x161 - x156*x214 - x282;
    const double x284 = ((9.0/10000.0))*c4;
    const double x285 = 0.0009*s4*x39 + c5*x283 - x179*x232 + x180*x200 - x284*x34;
    const double x286 = s5*x278 + x285;
    const double x287 = 0.0069*x15 + 0.0069*x17;
    const double x288 = -0.014*x252 - a3*x267 + x286 + x287;
    const double x289 = dq[3]*s4;
    const double x290 = ((3.0/20000.0))*x170;
    const double x291 = x214*x290;
    const double x292 = ((3.0/20000.0))*x269*x80;
    const double x293 = -0.0009*s4*x77 + 0.0022*x229 + 0.0011*x289 - 0.5*c5*s4*x171 - 0.5*s5*s4*x161
        + x188*x232 + x291 + x292;
    const double x294 = -0.019*x260 + c6*x272 + s6*x275 - x293;
    const double x295 = 0.0018*x236 + dq[3]*x284 - s5*x283 + x188*x200 - x284*x77;
    const double x296 = 0.019*x255 + c5*x278 + x295;
    const double x297 = ((7.0/100.0))*x48;
    const double x298 = m3*(0.07*c3*c2*dq[0] - x206 - x297);
    const double x299 = -0.05975*dq[0]*s3*s2 + 0.05975*x28;
    const double x300 = -0.014*x199 - 0.07*x298 + c4*x296 - d4*x267 - s4*x294 - x299;
    const double x301 = -0.07*x252 + a3*x249 + c4*x294 + d4*(c4*x261 - x257) + s4*x296;
    const double x302 = 0.00065*x15 + 0.00065*x17;
    const double x303 = -0.0002*x289 - 0.0004*x229 + x162*x269 + x172*x214 - x291 - x292;
    const double x304 = 4e-05*x279 + 4e-05*x280 + 2e-05*x281 + x282;
    const double x305 = m3*x185;
    const double x306 = a3*x37;
    const double x307 = -x209;
    const double x308 = s4*x307 - x306;
    const double x309 = c5*x59 - s5*x308;
    const double x310 = m5*x309 - m6*(0.5*x216*x82 + 0.5*x217*x84 - x223 - x225 - x309);
    const double x311 = c5*x308 + s5*x59;
    const double x312 = a3*x32 + c4*x307;
    const double x313 = c6*x311 + s6*x312 - x241;
    const double x314 = c6*x312 - s6*x311 - x246;
    const double x315 = m5*x311 + x124*x313 - x129*x314;
    const double x316 = c5*x310 - m4*(-x201 + x232*x42 + x253*x39 + x258*x34 - x59) + s5*x315;
    const double x317 = x305 + x316;
    const double x318 = m4*(x254 + x312);
    const double x319 = m5*x312 + x124*x314 + x129*x313 + x318;
    const double x320 = m4*(s4*x307 + x259 - x306);
    const double x321 = c5*x315 - s5*x310 + x320;
    const double x322 = c4*x321 - s4*x319;
    const double x323 = c3*x322 - s3*x317;
    const double x324 = c3*x317 + s3*x322;
    const double x325 = c4*x319 + s4*x321;
    const double x326 = x175*x313 + x271;
    const double x327 = -x175*x314 + x274;
    const double x328 = c6*x327 - s6*x326 - x277;
    const double x329 = s5*x328 + x285;
    const double x330 = -a3*x325 + x287 + x329;
    const double x331 = -0.019*x320 + c6*x326 + s6*x327 - x293;
    const double x332 = 0.019*x318 + c5*x328 + x295;
    const double x333 = m3*(0.07*x28 - x297);
    const double x334 = -0.014*x305 - 0.07*x333 + c4*x332 - d4*x325 - s4*x331 - x299;
    const double x335 = a3*x316 + c4*x331 + d4*x322 + s4*x332;
    const double x336 = ((2.0/125.0))*s6;
    const double x337 = s5*x93;
    const double x338 = ((1.0/2.0))*c6;
    const double x339 = ((1.0/2.0))*s6;
    const double x340 = s5*x339;
    const double x341 = m6*(0.016*c6*s5*x82 - s5*x338*x84 - x336*x337 - x340*x95);
    const double x342 = -0.5*x32 - 0.5*x33;
    const double x343 = ((1.0/2.0))*c5;
    const double x344 = 0.5*x37 - 0.5*x38;
    const double x345 = c5*x344 - dq[4]*x343;
    const double x346 = s6*x345;
    const double x347 = ((2.0/125.0))*c6;
    const double x348 = 0.032*c6*x342 - 0.032*x346 + 0.016*c6*dq[5]*s5 - s5*x107*x347 - x343*x84;
    const double x349 = dq[5]*x336;
    const double x350 = s6*x342;
    const double x351 = c6*x345;
    const double x352 = 0.5*c5*x95 - 0.032*x350 - 0.032*x351 + 0.016*s6*s5*x107 - s5*x349;
    const double x353 = x124*x348 - x129*x352;
    const double x354 = -c5*x341 + s5*x353;
    const double x355 = x124*x352 + x129*x348;
    const double x356 = c5*x353 + s5*x341;
    const double x357 = c4*x356 - s4*x355;
    const double x358 = c3*x357 - s3*x354;
    const double x359 = c3*x354 + s3*x357;
    const double x360 = c4*x355 + s4*x356;
    const double x361 = ((3.0/20000.0))*x75;
    const double x362 = ((3.0/40000.0))*c6;
    const double x363 = ((3.0/40000.0))*s6;
    const double x364 = c6*s5*x164 - s5*x363*x82 + x166*x340 - x337*x362;
    const double x365 = -0.00034*s5*x344 + 0.00017*x233 - s5*x361 + x276 + x364;
    const double x366 = ((3.0/20000.0))*c5;
    const double x367 = dq[5]*x363;
    const double x368 = x173*x339;
    const double x369 = ((1.0/50000.0))*c5;
    const double x370 = 0.00015*x350 + 0.00015*x351 - c5*x164 - s5*x107*x363 + s5*x367 + s5*x368
        - x175*x352 + x369*x93;
    const double x371 = dq[5]*x362;
    const double x372 = x107*x362;
    const double x373 = x173*x338;
    const double x374 = 0.00015*c6*x342 - 0.00015*x346 + s5*x371 - s5*x372 + s5*x373 + x166*x343
        + x175*x348 - x369*x82;
    const double x375 = 0.0003*c5*x344 + c6*x370 - c5*x156 + c5*x361 - dq[4]*x366 - s6*x374;
    const double x376 = c5*x365 + s5*x375;
    const double x377 = -a3*x360 + x376;
    const double x378 = c6*x374 + c5*x162 + s6*x370 - s5*x172 + s5*x290 - x366*x80;
    const double x379 = -0.00085*x32 - 0.00085*x33 + x378;
    const double x380 = 0.00065*x37 - 0.00065*x38 + c5*x375 - s5*x365;
    const double x381 = c4*x380 - d4*x360 - s4*x379;
    const double x382 = a3*x354 + c4*x379 + d4*x357 + s4*x380;
    const double x383 = -0.5*x104 - 0.5*x105;
    const double x384 = s6*x383;
    const double x385 = -0.032*x384 + 0.016*s6*x107 - x349;
    const double x386 = c6*x383;
    const double x387 = -0.032*x386 + 0.016*c6*x107 - dq[5]*x347;
    const double x388 = x124*x385 - x129*x387;
    const double x389 = m6*(0.5*s6*x84 - x336*x82 - x338*x95 - x347*x93);
    const double x390 = -c5*x389 + s5*x388;
    const double x391 = x124*x387 + x129*x385;
    const double x392 = c5*x388 + s5*x389;
    const double x393 = c4*x392 - s4*x391;
    const double x394 = c3*x393 - s3*x390;
    const double x395 = c3*x390 + s3*x393;
    const double x396 = c4*x391 + s4*x392;
    const double x397 = -s6*x164 + x166*x338 - x362*x82 + x363*x93;
    const double x398 = 0.00022*x78 - 0.00022*x79 + x397;
    const double x399 = 7.5e-05*s6*x107 - 0.00015*x384 + 0.032*m6*x385 - x367 - x368;
    const double x400 = 0.00015*x386 - x175*x387 + x371 - x372 + x373;
    const double x401 = -0.0002*x104 - 0.0002*x105 + c6*x400 - s6*x399;
    const double x402 = c5*x398 + s5*x401;
    const double x403 = -a3*x396 + x402;
    const double x404 = c6*x399 + s6*x400;
    const double x405 = c5*x401 - s5*x398;
    const double x406 = c4*x405 - d4*x396 - s4*x404;
    const double x407 = a3*x390 + c4*x404 + d4*x393 + s4*x405;
    const double x408 = 2e-05*x91 - 2e-05*x92;
    const double x409 = -2e-05*x76 - 2e-05*x81;
    const double x410 = c6*x408 - s6*x409;
    const double x411 = s5*x410;
    const double x412 = c6*x409 + s6*x408;
    const double x413 = c5*c4*x410 - s4*x412;
    const double x414 = c4*x412 + x214*x410;
    out[0] = -c2*(0.4665*x148 - 0.016*x5 - 0.068*x151 - a2*(x153 + x186) + c3*x183 + d3*x144
        + s3*x194) - d2*(c2*(x144 + x5) - s2*(x145 + x146)) - s2*(0.006*x151 - 0.0725*x147
        + 0.016*x145 + c3*x194 - d3*x146 - s3*x183);
    out[1] = -0.006*x5 + 0.394*c2*x195 + 0.068*x145 + a2*x146 + x196;
    out[2] = x196;
    out[3] = 0.00065*dq[2]*x19 - x14*x197 - x16*x197 - x182;
    out[4] = -0.0002*x187 - 0.0004*x101 + 0.5*x169*x80 + c6*x176 + s6*x177 + x172*x72 - x190 - x191;
    out[5] = 4e-05*x158 + 4e-05*x159 + 2e-05*x160 + x167;
    out[6] = -c2*(0.4665*x195 + 0.001088*x265 - 0.068*m2*x266 - a2*(x267 + x298) + c3*x288
        + d3*(c3*x262 - x251) + s3*x300) - d2*(c2*(-0.068*dq[1]*m2 + c3*x262 - x251) - s2*(-m2*x149
        + x263)) - s2*(0.006*m2*x266 - 0.0725*x264 - 9.6e-05*x265 + c3*x300 - d3*x263 - s3*x288);
    out[7] = a2*x263 + x301;
    out[8] = x301;
    out[9] = -x286 - x302;
    out[10] = c6*x272 + s6*x275 + x303;
    out[11] = x304;
    out[12] = -c2*(-a2*(x325 + x333) + c3*x330 + d3*x323 + s3*x334) - d2*(c2*x323 - s2*x324)
        - s2*(c3*x334 - d3*x324 - s3*x330);
    out[13] = a2*x324 + x335;
    out[14] = x335;
    out[15] = -x302 - x329;
    out[16] = c6*x326 + s6*x327 + x303;
    out[17] = x304;
    out[18] = -c2*(-a2*x360 + c3*x377 + d3*x358 + s3*x381) - d2*(c2*x358 - s2*x359) - s2*(c3*x381
        - d3*x359 - s3*x377);
    out[19] = a2*x359 + x382;
    out[20] = x382;
    out[21] = -x376;
    out[22] = -0.0002*x32 - 0.0002*x33 + x378;
    out[23] = 4e-05*s5*x344 - 2e-05*x233 - x364;
    out[24] = -c2*(-a2*x396 + c3*x403 + d3*x394 + s3*x406) - d2*(c2*x394 - s2*x395) - s2*(c3*x406
        - d3*x395 - s3*x403);
    out[25] = a2*x395 + x407;
    out[26] = x407;
    out[27] = -x402;
    out[28] = x404;
    out[29] = 2e-05*c5*x34 - 2e-05*x78 - x397;
    out[30] = -c2*(c3*x411 + s3*x413) - s2*(c3*x413 - s3*x411);
    out[31] = x414;
    out[32] = x414;
    out[33] = -x411;
    out[34] = x412;
    out[35] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 148 (add 52, mul 86, div 0, calls 10)
 */
void puma560_gravity(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                     double out[PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = g0*m2;
    const double x1 = s2*x0;
    const double x2 = c3*g0;
    const double x3 = g0*s3;
    const double x4 = c2*x2 - s2*x3;
    const double x5 = -m3*x4;
    const double x6 = -c2*x3 - s2*x2;
    const double x7 = c4*x6;
    const double x8 = c5*x4 + s5*x7;
    const double x9 = -m5*x8 - m6*x8;
    const double x10 = c5*x7 - s5*x4;
    const double x11 = s4*x6;
    const double x12 = c6*x10 - s6*x11;
    const double x13 = c6*m6;
    const double x14 = x12*x13;
    const double x15 = -c6*x11 - s6*x10;
    const double x16 = m6*s6;
    const double x17 = x15*x16;
    const double x18 = m5*x10 + x14 - x17;
    const double x19 = c5*x9 - m4*x4 + s5*x18;
    const double x20 = x19 + x5;
    const double x21 = s3*x20;
    const double x22 = m3*x6;
    const double x23 = m4*x11;
    const double x24 = x12*x16;
    const double x25 = x13*x15;
    const double x26 = -m5*x11 - x23 + x24 + x25;
    const double x27 = m4*x7;
    const double x28 = c5*x18 - s5*x9 + x27;
    const double x29 = c4*x28 - s4*x26;
    const double x30 = x22 + x29;
    const double x31 = c2*x0;
    const double x32 = c3*x20 + s3*x30;
    const double x33 = -0.032*x24 - 0.032*x25;
    const double x34 = s5*x33;
    const double x35 = c4*x26 + s4*x28;
    const double x36 = 0.014*x22 - a3*x35 + x34;
    const double x37 = ((4.0/125.0))*x17;
    const double x38 = 0.032*c6*m6*x12 - 0.019*x27 - x37;
    const double x39 = -0.019*x23 + c5*x33;
    const double x40 = -0.014*x5 + c4*x39 - d4*x35 - s4*x38;
    const double x41 = 0.07*x22 + a3*x19 + c4*x38 + d4*x29 + s4*x39;
    out[0] = -c2*(0.016*x1 - a2*x35 + c3*x36 + d3*(c3*x30 - x21) + s3*x40) - d2*(c2*(c3*x30 - x1
        - x21) - s2*(-x31 + x32)) - s2*(-0.016*x31 + c3*x40 - d3*x32 - s3*x36);
    out[1] = -0.068*x31 + 0.006*x1 + a2*x32 + x41;
    out[2] = x41;
    out[3] = -x34;
    out[4] = 0.032*x14 - x37;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_friction(const double dq[PUMA560_NQ], const double p[PUMA560_NP],
                      double out[PUMA560_NQ])
{
    (void)p;
    const double x0 = puma560_sign(dq[0]);
    const double x1 = puma560_sign(dq[1]);
    const double x2 = puma560_sign(dq[2]);
    const double x3 = puma560_sign(dq[3]);
    const double x4 = puma560_sign(dq[4]);
    const double x5 = puma560_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0];
    out[1] = 2.9649125*x1*x1 + 10.6197775*x1 + 9.496868641825*dq[1];
    out[2] = 0.72503505*x2*x2 + 6.36419655*x2 + 3.9804259903722*dq[2];
    out[3] = 1.06831142*x3 + 0.411645229697152*dq[3] - 0.21670374*x3*x3;
    out[4] = -0.18843826*x4*x4 + 0.85444524*x4 + 0.4272830209354*dq[4];
    out[5] = -0.25076322*x5*x5 + 0.55443978*x5 + 0.2158232532732*dq[5];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 470 (add 181, mul 273, div 0, calls 16)
 */
void puma560_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                  const double p[PUMA560_NP], double out[PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = puma560_sign(dq[0]);
    const double x1 = g0*s2;
    const double x2 = 0.068*dq[1];
    const double x3 = dq[0]*s2;
    const double x4 = -0.016*x3 + x2;
    const double x5 = c2*dq[0];
    const double x6 = 0.068*x5 - 0.006*x3;
    const double x7 = m2*(-0.016*dq[0]*dq[1]*s2 - dq[1]*x4 - x1 - x5*x6);
    const double x8 = c3*x3;
    const double x9 = s3*x5;
    const double x10 = -x8 - x9;
    const double x11 = x10*x10;
    const double x12 = -c2*g0;
    const double x13 = dq[0]*dq[0];
    const double x14 = c2*s2*x13;
    const double x15 = a2*x14 + x12;
    const double x16 = c3*x15;
    const double x17 = dq[1] + dq[2];
    const double x18 = c3*x5;
    const double x19 = s3*x3;
    const double x20 = x18 - x19;
    const double x21 = -x20;
    const double x22 = 0.014*x21 + 0.07*x17;
    const double x23 = -dq[1]*x18 + dq[1]*x19 + dq[2]*x21;
    const double x24 = c2*c2*x13;
    const double x25 = a2*dq[1];
    const double x26 = d3*x3 + x25;
    const double x27 = -a2*x24 + d3*dq[0]*dq[1]*s2 - dq[1]*x26 - x1;
    const double x28 = s3*x27;
    const double x29 = m3*(-0.014*x23 + 0.07*x11 + x16 + x17*x22 - x28);
    const double x30 = c4*x17 - s4*x10;
    const double x31 = c4*x10 + s4*x17;
    const double x32 = x17*x17;
    const double x33 = -a3*x21 - d4*x10;
    const double x34 = d4*x32 - x10*x33 + x16 - x28;
    const double x35 = -x34;
    const double x36 = c5*x35;
    const double x37 = c3*x27 + s3*x15;
    const double x38 = -a3*x32 + x21*x33 + x37;
    const double x39 = dq[1]*x8 + dq[1]*x9 - dq[2]*x10;
    const double x40 = x17*x21;
    const double x41 = d2*x13;
    const double x42 = d3*x24 + x25*x3 + x26*x3 + x41;
    const double x43 = a3*x10*x17 - a3*x39 - d4*x23 - d4*x40 - x42;
    const double x44 = c4*x38 + s4*x43;
    const double x45 = s5*x44;
    const double x46 = dq[4] + x30;
    const double x47 = dq[3] + x20;
    const double x48 = c5*x31 - s5*x47;
    const double x49 = c6*x48 + s6*x46;
    const double x50 = c6*x46 - s6*x48;
    const double x51 = m5*(-x36 - x45) - m6*(-0.032*x49*x49 - 0.032*x50*x50 + x36 + x45);
    const double x52 = c5*x44 - s5*x35;
    const double x53 = c5*x47 + s5*x31;
    const double x54 = dq[5] + x53;
    const double x55 = x49*x54;
    const double x56 = c4*x43 - s4*x38;
    const double x57 = -dq[3]*x31 - s4*x23;
    const double x58 = -x39;
    const double x59 = -x53;
    const double x60 = c4*x23 + dq[3]*x30;
    const double x61 = c5*x60 + dq[4]*x59 - s5*x58;
    const double x62 = c6*x57 - dq[5]*x49 - s6*x61;
    const double x63 = 0.032*x55 + 0.032*x62 + c6*x52 + s6*x56;
    const double x64 = c6*m6;
    const double x65 = x50*x54;
    const double x66 = c6*x61 + dq[5]*x50 + s6*x57;
    const double x67 = 0.032*x65 - 0.032*x66 + c6*x56 - s6*x52;
    const double x68 = m6*s6;
    const double x69 = m5*x52 + x63*x64 - x67*x68;
    const double x70 = c5*x51 - m4*(0.019*x30*x30 + 0.019*x31*x31 - x34) + s5*x69;
    const double x71 = x29 + x70;
    const double x72 = x10*x21;
    const double x73 = m3*(0.014*x10*x17 + 0.014*x39 - 0.07*x72 + x37);
    const double x74 = -0.019*x47;
    const double x75 = m4*(0.019*x60 + x30*x74 + x56);
    const double x76 = m5*x56 + x63*x68 + x64*x67 + x75;
    const double x77 = m4*(-0.019*x57 + x31*x74 + x44);
    const double x78 = c5*x69 - s5*x51 + x77;
    const double x79 = c4*x78 - s4*x76;
    const double x80 = x73 + x79;
    const double x81 = c3*x80 - s3*x71;
    const double x82 = -0.016*x5;
    const double x83 = 0.006*dq[1];
    const double x84 = -x82 - x83;
    const double x85 = m2*(dq[1]*x82 + dq[1]*x84 + x12 + x3*x6);
    const double x86 = c3*x71 + s3*x80;
    const double x87 = dq[1]*x5;
    const double x88 = c2*dq[0]*x84 - x2*x3 - x3*x4 - x41 - x5*x83;
    const double x89 = 0.0013*x58;
    const double x90 = x46*x48;
    const double x91 = c5*x58 + dq[4]*x48 + s5*x60;
    const double x92 = 4e-05*x91;
    const double x93 = -0.0003*x91 - 0.00010000000000000005*x90 - x92;
    const double x94 = c5*x93;
    const double x95 = x46*x59;
    const double x96 = 0.032*m6;
    const double x97 = 0.00010999999999999999*x55 + 0.00015*x62 + x63*x96;
    const double x98 = -0.00015*x65 + 0.00015*x66 + 4e-05*x50*x54 - x67*x96;
    const double x99 = 0.0003*x61 + 0.00010000000000000005*x95 + c6*x98 - s6*x97;
    const double x100 = s5*x99;
    const double x101 = c4*x76 + s4*x78;
    const double x102 = 0.0125*x39 + 0.014*x73 - a3*x101 + x100 - x89 + x94;
    const double x103 = m3*(-0.014*x11 - 0.07*x23 - x21*x22 - x42);
    const double x104 = x31*x47;
    const double x105 = 0.0004*x57 + c6*x97 + s6*x98;
    const double x106 = 0.0005*x104 + 0.0018*x57 - 0.019*x77 + x105;
    const double x107 = -0.0005*x30*x47 + 0.0018*x60 + 0.019*x75 + c5*x99 - s5*x93;
    const double x108 = 0.066*x23 + 0.053500000000000006*x40 - 0.014*x29 - 0.07*x103 + c4*x107
        - d4*x101 - s4*x106;
    const double x109 = dq[1]*x3;
    const double x110 = puma560_sign(dq[1]);
    const double x111 = -0.053500000000000006*x72 + 0.07*x73 + a3*x70 + c4*x106 + d4*x79 + s4*x107;
    const double x112 = puma560_sign(dq[2]);
    const double x113 = puma560_sign(dq[3]);
    const double x114 = puma560_sign(dq[4]);
    const double x115 = puma560_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0] - c2*(-0.068*m2*x88 - 0.016*x7
        + 0.933*x109 - a2*(x101 + x103) + c3*x102 + d3*x81 + s3*x108) - d2*(c2*(x7 + x81) - s2*(x85
        + x86)) - s2*(0.016*x85 + 0.006*m2*x88 - 0.669*x87 + 0.524*c2*dq[0]*dq[1] + c3*x108 - d3*x86
        - s3*x102);
    out[1] = 0.068*x85 - 0.006*x7 + 2.9649125*x110*x110 + 10.6197775*x110 + 9.496868641825*dq[1]
        + 0.394*x14 + a2*x86 + x111;
    out[2] = 0.72503505*x112*x112 + 6.36419655*x112 + 3.9804259903722*dq[2] + x111;
    out[3] = -0.21670374*x113*x113 + 1.06831142*x113 + 0.411645229697152*dq[3] - x100 + x89 - x94;
    out[4] = -0.18843826*x114*x114 + 0.85444524*x114 + 0.4272830209354*dq[4] + x105;
    out[5] = -0.25076322*x115*x115 + 0.55443978*x115 + 0.2158232532732*dq[5] + x92;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 785 (add 310, mul 459, div 0, calls 16)
 */
void puma560_mass_matrix_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                              const double p[PUMA560_NP], double out[PUMA560_NQ*(PUMA560_NQ+1)])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = m4 + m5 + m6;
    const double x1 = m3 + x0;
    const double x2 = -0.016*m2;
    const double x3 = d3*x1;
    const double x4 = 0.014*m3;
    const double x5 = 0.032*m6;
    const double x6 = s5*s4;
    const double x7 = x5*x6;
    const double x8 = x4 + x7;
    const double x9 = d3*d3;
    const double x10 = 2.0*d3*x8;
    const double x14 = a3*a3;
    const double x15 = s5*x5;
    const double x16 = c4*x15;
    const double x17 = a3*x16;
    const double x18 = 2.0*x17;
    const double x19 = c5*c5;
    const double x21 = s5*s5;
    const double x22 = 0.00015 + 0.001024*m6;
    const double x23 = c6*c6*x22 + s6*s6*x22;
    const double x24 = 0.0003 + x23;
    const double x25 = 0.0013 + 0.00033999999999999997*x19 + x21*x24;
    const double x26 = 0.0125 + 0.00019600000000000002*m3 + x0*x14 + x18 + x25;
    const double x27 = -0.019*m4;
    const double x28 = c5*x5;
    const double x29 = x27 + x28;
    const double x30 = -x29;
    const double x31 = a3*x0;
    const double x32 = c5*s5;
    const double x33 = 0.00033999999999999997*x32 - x24*x32;
    const double x34 = -c4*x33 + d4*x16;
    const double x35 = -a3*x30 + d4*x31 + x34;
    const double x36 = c3*x35;
    const double x37 = -s3*x26 + x36;
    const double x38 = s3*x35;
    const double x39 = c4*c4;
    const double x40 = 0.0018 + 0.000361*m4;
    const double x41 = 0.00033999999999999997*x21 + x19*x24 + x40;
    const double x42 = s4*s4;
    const double x43 = 0.0004 + x23;
    const double x44 = x40 + x43;
    const double x45 = d4*d4;
    const double x47 = 0.066 - 2.0*d4*x30;
    const double x48 = 0.005096000000000001*m3 + x0*x45 + x39*x41 + x42*x44 + x47;
    const double x49 = c3*x48 - x38;
    const double x50 = 0.006*m2;
    const double x51 = x16 + x31;
    const double x52 = s3*x51;
    const double x53 = 0.07*m3 + d4*x0 + x29;
    const double x54 = -x53;
    const double x55 = c3*x54 + x52;
    const double x56 = -0.068*x50 - a2*x55 + c3*x37 + s3*x49;
    const double x58 = a2*a2;
    const double x59 = c3*x51;
    const double x60 = -s3*x54 + x59;
    const double x61 = 2.0*a2*x60;
    const double x62 = 0.068*m2;
    const double x63 = -0.07*m3;
    const double x64 = d4*x7;
    const double x65 = -0.014*x63 - s4*x33 + x64;
    const double x66 = -a3*x7 + c4*s4*x41 - c4*s4*x44;
    const double x67 = -c3*x66 + s3*x65;
    const double x68 = -c2*(-0.006*x2 + c3*x65 - d3*x55 + s3*x66) - d2*(c2*(-x50 - x55) - s2*(a2*x1
        + x60 + x62)) - s2*(-0.068*x2 - a2*x3 - a2*x8 - d3*x60 - x67);
    const double x69 = c3*x53 - x52;
    const double x70 = s3*x53 + x59;
    const double x71 = -c2*(c3*x65 + d3*x69 + s3*x66) - d2*(c2*x69 - s2*x70) - s2*(-d3*x70 - x67);
    const double x72 = d3*x7;
    const double x73 = -x34;
    const double x74 = -x17 - x25;
    const double x75 = -c2*(-a2*x16 - c3*x72 + c3*x74 + s3*x73) - d2*(0.032*m6*s5*s4*s3*s2
        - c3*c2*x7) - s2*(c3*x73 + s3*x72 - s3*x74);
    const double x76 = c4*c3;
    const double x77 = -s3*x15 + x28*x76;
    const double x78 = c4*s3*x28 + c3*x15;
    const double x79 = s4*x28;
    const double x80 = a3*x79;
    const double x81 = -d4*x79 - s4*x43;
    const double x82 = -c2*(-a2*x79 - c3*x80 + d3*x77 + s3*x81) - d2*(c2*x77 - s2*x78) - s2*(c3*x81
        - d3*x78 + s3*x80);
    const double x83 = 4e-05*c5;
    const double x84 = -c2*(4e-05*c4*s5*s3 - c3*x83) - s2*(4e-05*s5*x76 + s3*x83);
    const double x85 = 0.004900000000000001*m3 - x0*(-x14 - x45) + x18 + x39*x44 + x41*x42 + x47;
    const double x86 = a2*x70 + x85;
    const double x87 = -s4*x33 + x64;
    const double x88 = -a2*s3*x7 - x87;
    const double x89 = a3*x15 + c4*d4*x28 + c4*x43;
    const double x90 = a2*x78 + x89;
    const double x91 = 4e-05*x6;
    const double x92 = -x87;
    const double x93 = puma560_sign(dq[0]);
    const double x94 = g0*s2;
    const double x95 = 0.068*dq[1];
    const double x96 = dq[0]*s2;
    const double x97 = -0.016*x96 + x95;
    const double x98 = c2*dq[0];
    const double x99 = -0.006*x96 + 0.068*x98;
    const double x100 = -0.016*dq[0]*dq[1]*s2 - dq[1]*x97 - x94 - x98*x99;
    const double x101 = c3*x96;
    const double x102 = s3*x98;
    const double x103 = -x101 - x102;
    const double x104 = x103*x103;
    const double x105 = -c2*g0;
    const double x106 = dq[0]*dq[0];
    const double x107 = c2*s2*x106;
    const double x108 = a2*x107 + x105;
    const double x109 = c3*x108;
    const double x110 = dq[1] + dq[2];
    const double x111 = c3*x98;
    const double x112 = s3*x96;
    const double x113 = x111 - x112;
    const double x114 = -x113;
    const double x115 = 0.014*x114 + 0.07*x110;
    const double x116 = -dq[1]*x111 + dq[1]*x112 + dq[2]*x114;
    const double x117 = c2*c2*x106;
    const double x118 = a2*dq[1];
    const double x119 = d3*x96 + x118;
    const double x120 = -a2*x117 + d3*dq[0]*dq[1]*s2 - dq[1]*x119 - x94;
    const double x121 = s3*x120;
    const double x122 = -0.014*x116 + 0.07*x104 + x109 + x110*x115 - x121;
    const double x123 = c4*x110 - s4*x103;
    const double x124 = c4*x103 + s4*x110;
    const double x125 = x110*x110;
    const double x126 = -a3*x114 - d4*x103;
    const double x127 = d4*x125 - x103*x126 + x109 - x121;
    const double x128 = -x127;
    const double x129 = c5*x128;
    const double x130 = c3*x120 + s3*x108;
    const double x131 = -a3*x125 + x114*x126 + x130;
    const double x132 = dq[1]*x101 + dq[1]*x102 - dq[2]*x103;
    const double x133 = x110*x114;
    const double x134 = d2*x106;
    const double x135 = d3*x117 + x118*x96 + x119*x96 + x134;
    const double x136 = a3*x103*x110 - a3*x132 - d4*x116 - d4*x133 - x135;
    const double x137 = c4*x131 + s4*x136;
    const double x138 = s5*x137;
    const double x139 = dq[4] + x123;
    const double x140 = dq[3] + x113;
    const double x141 = c5*x124 - s5*x140;
    const double x142 = c6*x141 + s6*x139;
    const double x143 = c6*x139 - s6*x141;
    const double x144 = m5*(-x129 - x138) - m6*(-0.032*x142*x142 - 0.032*x143*x143 + x129 + x138);
    const double x145 = c5*x137 - s5*x128;
    const double x146 = c5*x140 + s5*x124;
    const double x147 = dq[5] + x146;
    const double x148 = x142*x147;
    const double x149 = c4*x136 - s4*x131;
    const double x150 = -dq[3]*x124 - s4*x116;
    const double x151 = -x132;
    const double x152 = -x146;
    const double x153 = c4*x116 + dq[3]*x123;
    const double x154 = c5*x153 + dq[4]*x152 - s5*x151;
    const double x155 = c6*x150 - dq[5]*x142 - s6*x154;
    const double x156 = 0.032*x148 + 0.032*x155 + c6*x145 + s6*x149;
    const double x157 = c6*m6;
    const double x158 = x143*x147;
    const double x159 = c6*x154 + dq[5]*x143 + s6*x150;
    const double x160 = 0.032*x158 - 0.032*x159 + c6*x149 - s6*x145;
    const double x161 = m6*s6;
    const double x162 = m5*x145 + x156*x157 - x160*x161;
    const double x163 = c5*x144 - m4*(0.019*x123*x123 + 0.019*x124*x124 - x127) + s5*x162;
    const double x164 = m3*x122 + x163;
    const double x165 = x103*x114;
    const double x166 = 0.014*x103*x110 + 0.014*x132 - 0.07*x165 + x130;
    const double x167 = -0.019*x140;
    const double x168 = 0.019*x153 + x123*x167 + x149;
    const double x169 = m4*x168 + m5*x149 + x156*x161 + x157*x160;
    const double x170 = -0.019*x150 + x124*x167 + x137;
    const double x171 = c5*x162 + m4*x170 - s5*x144;
    const double x172 = c4*x171 - s4*x169;
    const double x173 = m3*x166 + x172;
    const double x174 = c3*x173 - s3*x164;
    const double x175 = -0.016*x98;
    const double x176 = 0.006*dq[1];
    const double x177 = -x175 - x176;
    const double x178 = dq[1]*x175 + dq[1]*x177 + x105 + x96*x99;
    const double x179 = c3*x164 + s3*x173;
    const double x180 = dq[1]*x98;
    const double x181 = c2*dq[0]*x177 - x134 - x176*x98 - x95*x96 - x96*x97;
    const double x182 = 0.0013*x151;
    const double x183 = x139*x141;
    const double x184 = c5*x151 + dq[4]*x141 + s5*x153;
    const double x185 = 4e-05*x184;
    const double x186 = -0.00010000000000000005*x183 - 0.0003*x184 - x185;
    const double x187 = c5*x186;
    const double x188 = x139*x152;
    const double x189 = 0.00010999999999999999*x148 + 0.00015*x155 + x156*x5;
    const double x190 = 4e-05*x143*x147 - 0.00015*x158 + 0.00015*x159 - x160*x5;
    const double x191 = 0.00010000000000000005*x188 + 0.0003*x154 + c6*x190 - s6*x189;
    const double x192 = s5*x191;
    const double x193 = c4*x169 + s4*x171;
    const double x194 = 0.0125*x132 - a3*x193 + x166*x4 - x182 + x187 + x192;
    const double x195 = -0.014*x104 - 0.07*x116 - x114*x115 - x135;
    const double x196 = x124*x140;
    const double x197 = 0.0004*x150 + c6*x189 + s6*x190;
    const double x198 = 0.0018*x150 + 0.0005*x196 + x170*x27 + x197;
    const double x199 = 0.0018*x153 - 0.0005*x123*x140 + c5*x191 - s5*x186 - x168*x27;
    const double x200 = 0.066*x116 + 0.053500000000000006*x133 + c4*x199 - d4*x193 - s4*x198
        - x122*x4 + x195*x63;
    const double x201 = dq[1]*x96;
    const double x202 = puma560_sign(dq[1]);
    const double x203 = -0.053500000000000006*x165 + a3*x163 + c4*x198 + d4*x172 + s4*x199
        - x166*x63;
    const double x204 = puma560_sign(dq[2]);
    const double x205 = puma560_sign(dq[3]);
    const double x206 = puma560_sign(dq[4]);
    const double x207 = puma560_sign(dq[5]);
    out[0] = 2.0*d2*(x2 + x3 + x8) + 1.49076360437411 - c2*(-c2*(0.524 + 0.004880000000000001*m2
        + c3*(c3*x26 + x38) + s3*(s3*x48 + x36) - x1*(-x58 - x9) + x10 + x61) - s2*x56) + d2*d2*(m2
        + x1) - s2*(-c2*x56 - s2*(0.13 + 0.000292*m2 + c3*x49 - s3*x37 + x1*x9 + x10));
    out[1] = x68;
    out[2] = x71;
    out[3] = x75;
    out[4] = x82;
    out[5] = x84;
    out[6] = x68;
    out[7] = 5.293246358025 + 0.004660000000000001*m2 + x1*x58 + x61 + x85;
    out[8] = x86;
    out[9] = x88;
    out[10] = x90;
    out[11] = x91;
    out[12] = x71;
    out[13] = x86;
    out[14] = 0.86242563124731 + x85;
    out[15] = x92;
    out[16] = x89;
    out[17] = x91;
    out[18] = x75;
    out[19] = x88;
    out[20] = x92;
    out[21] = 0.2023536943736 + x25;
    out[22] = 0.0;
    out[23] = x83;
    out[24] = x82;
    out[25] = x90;
    out[26] = x89;
    out[27] = 0.0;
    out[28] = 0.181052127515 + x43;
    out[29] = 0.0;
    out[30] = x84;
    out[31] = x91;
    out[32] = x91;
    out[33] = x83;
    out[34] = 0.0;
    out[35] = 0.20586599086;
    out[36] = -1.252222*x93*x93 + 25.9836065*x93 + 5.8018217679508*dq[0] - c2*(0.933*x201
        - a2*(m3*x195 + x193) + c3*x194 + d3*x174 + s3*x200 + x100*x2 - x181*x62) - d2*(c2*(m2*x100
        + x174) - s2*(m2*x178 + x179)) - s2*(0.006*m2*x181 + 0.524*c2*dq[0]*dq[1] - 0.669*x180
        + c3*x200 - d3*x179 - s3*x194 - x178*x2);
    out[37] = 2.9649125*x202*x202 + 10.6197775*x202 + 9.496868641825*dq[1] + 0.394*x107 + a2*x179
        - x100*x50 + x178*x62 + x203;
    out[38] = 0.72503505*x204*x204 + 6.36419655*x204 + 3.9804259903722*dq[2] + x203;
    out[39] = -0.21670374*x205*x205 + 1.06831142*x205 + 0.411645229697152*dq[3] + x182 - x187
        - x192;
    out[40] = -0.18843826*x206*x206 + 0.85444524*x206 + 0.4272830209354*dq[4] + x197;
    out[41] = -0.25076322*x207*x207 + 0.55443978*x207 + 0.2158232532732*dq[5] + x185;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 517 (add 209, mul 292, div 0, calls 16)
 */
void puma560_inverse_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                              const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                              double out[PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = puma560_sign(dq[0]);
    const double x1 = dq[0]*s2;
    const double x2 = 0.068*dq[1] - 0.016*x1;
    const double x3 = c2*ddq[0];
    const double x4 = dq[0]*dq[1]*s2 - x3;
    const double x5 = c2*dq[0];
    const double x6 = 0.068*x5 - 0.006*x1;
    const double x7 = d2*x3 + g0*s2;
    const double x8 = m2*(-0.016*x4 - 0.006*ddq[1] - dq[1]*x2 - x5*x6 - x7);
    const double x9 = -c3*x1 - s3*x5;
    const double x10 = x9*x9;
    const double x11 = dq[1] + dq[2];
    const double x12 = c3*x5 - s3*x1;
    const double x13 = -x12;
    const double x14 = 0.014*x13 + 0.07*x11;
    const double x15 = ddq[0]*s2;
    const double x16 = dq[0]*dq[1];
    const double x17 = c2*x16;
    const double x18 = -x15 - x17;
    const double x19 = c3*x18 + dq[2]*x13 + s3*x4;
    const double x20 = dq[0]*dq[0];
    const double x21 = c2*s2*x20;
    const double x22 = -c2*g0 + d2*x15;
    const double x23 = a2*ddq[1] + a2*x21 - d3*x17 - d3*x18 + x22;
    const double x24 = c3*x23;
    const double x25 = a2*dq[1] + d3*x1;
    const double x26 = c2*c2*x20;
    const double x27 = -a2*x26 + d3*x4 - dq[1]*x25 - x7;
    const double x28 = s3*x27;
    const double x29 = m3*(-0.014*x19 + 0.07*x10 + x11*x14 + x24 - x28);
    const double x30 = c4*x11 - s4*x9;
    const double x31 = c4*x9 + s4*x11;
    const double x32 = ddq[1] + ddq[2];
    const double x33 = x11*x11;
    const double x34 = -a3*x13 - d4*x9;
    const double x35 = a3*x32 + d4*x33 + x24 - x28 - x34*x9;
    const double x36 = -x35;
    const double x37 = c5*x36;
    const double x38 = c3*x27 + s3*x23;
    const double x39 = -a3*x33 + d4*x32 + x13*x34 + x38;
    const double x40 = -c3*x4 + dq[2]*x9 + s3*x18;
    const double x41 = -x40;
    const double x42 = x11*x13;
    const double x43 = d2*x20;
    const double x44 = a2*x4 + d3*x26 + x1*x25 + x43;
    const double x45 = a3*x11*x9 - a3*x41 - d4*x19 - d4*x42 - x44;
    const double x46 = c4*x39 + s4*x45;
    const double x47 = s5*x46;
    const double x48 = dq[4] + x30;
    const double x49 = dq[3] + x12;
    const double x50 = c5*x31 - s5*x49;
    const double x51 = c6*x50 + s6*x48;
    const double x52 = c6*x48 - s6*x50;
    const double x53 = m5*(-x37 - x47) - m6*(-0.032*x51*x51 - 0.032*x52*x52 + x37 + x47);
    const double x54 = c5*x46 - s5*x36;
    const double x55 = c5*x49 + s5*x31;
    const double x56 = dq[5] + x55;
    const double x57 = x51*x56;
    const double x58 = dq[3]*x31;
    const double x59 = s4*x19;
    const double x60 = c4*x32 + ddq[4] - x58 - x59;
    const double x61 = -x55;
    const double x62 = ddq[3] + x40;
    const double x63 = c4*x19 + dq[3]*x30 + s4*x32;
    const double x64 = c5*x63 + dq[4]*x61 - s5*x62;
    const double x65 = c6*x60 - dq[5]*x51 - s6*x64;
    const double x66 = c4*x45 - s4*x39;
    const double x67 = 0.032*x57 + 0.032*x65 + c6*x54 + s6*x66;
    const double x68 = c6*m6;
    const double x69 = x52*x56;
    const double x70 = c6*x64 + dq[5]*x52 + s6*x60;
    const double x71 = 0.032*x69 - 0.032*x70 + c6*x66 - s6*x54;
    const double x72 = m6*s6;
    const double x73 = m5*x54 + x67*x68 - x71*x72;
    const double x74 = c5*x53 - m4*(0.019*x30*x30 + 0.019*x31*x31 - x35) + s5*x73;
    const double x75 = x29 + x74;
    const double x76 = x13*x9;
    const double x77 = m3*(0.014*x11*x9 + 0.014*x41 + 0.07*x32 - 0.07*x76 + x38);
    const double x78 = -0.019*x49;
    const double x79 = m4*(0.019*x63 + x30*x78 + x66);
    const double x80 = m5*x66 + x67*x72 + x68*x71 + x79;
    const double x81 = c4*x32 - x58 - x59;
    const double x82 = m4*(-0.019*x81 + x31*x78 + x46);
    const double x83 = c5*x73 - s5*x53 + x82;
    const double x84 = c4*x83 - s4*x80;
    const double x85 = x77 + x84;
    const double x86 = c3*x85 - s3*x75;
    const double x87 = 0.016*x5 - 0.006*dq[1];
    const double x88 = m2*(0.068*ddq[1] + 0.016*x18 + dq[1]*x87 + x1*x6 + x22);
    const double x89 = c3*x75 + s3*x85;
    const double x90 = m2*(-0.068*x4 + 0.006*x18 + c2*dq[0]*x87 - x1*x2 - x43);
    const double x91 = 0.0013*x62;
    const double x92 = x48*x50;
    const double x93 = c5*x62 + dq[4]*x50 + s5*x63;
    const double x94 = 4e-05*(ddq[5] + x93);
    const double x95 = -0.0003*x93 - 0.00010000000000000005*x92 - x94;
    const double x96 = c5*x95;
    const double x97 = x48*x61;
    const double x98 = 0.032*m6;
    const double x99 = 0.00010999999999999999*x57 + 0.00015*x65 + x67*x98;
    const double x100 = -0.00015*x69 + 0.00015*x70 + 4e-05*x52*x56 - x71*x98;
    const double x101 = 0.0003*x64 + 0.00010000000000000005*x97 + c6*x100 - s6*x99;
    const double x102 = s5*x101;
    const double x103 = c4*x80 + s4*x83;
    const double x104 = 0.0125*x41 + 0.014*x77 - a3*x103 + x102 - x91 + x96;
    const double x105 = m3*(-0.014*x10 - 0.07*x19 - x13*x14 - x44);
    const double x106 = x31*x49;
    const double x107 = 0.0004*x60 + c6*x99 + s6*x100;
    const double x108 = 0.0005*x106 + 0.0018*x81 - 0.019*x82 + x107;
    const double x109 = -0.0005*x30*x49 + 0.0018*x63 + 0.019*x79 + c5*x101 - s5*x95;
    const double x110 = 0.066*x19 + 0.053500000000000006*x42 - 0.014*x29 - 0.07*x105 + c4*x109
        - d4*x103 - s4*x108;
    const double x111 = s2*x16;
    const double x112 = puma560_sign(dq[1]);
    const double x113 = 0.066*x32 - 0.053500000000000006*x76 + 0.07*x77 + a3*x74 + c4*x108 + d4*x84
        + s4*x109;
    const double x114 = puma560_sign(dq[2]);
    const double x115 = puma560_sign(dq[3]);
    const double x116 = puma560_sign(dq[4]);
    const double x117 = puma560_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0] + 1.49076360437411*ddq[0]
        - c2*(-0.068*x90 - 0.016*x8 + 0.524*x4 + 0.40900000000000003*x111 - a2*(x103 + x105)
        + c3*x104 + d3*x86 + s3*x110) - d2*(c2*(x8 + x86) - s2*(x88 + x89)) - s2*(0.016*x88
        + 0.006*x90 + 0.13*x18 - 0.015000000000000013*x17 + c3*x110 - d3*x89 - s3*x104);
    out[1] = 0.068*x88 - 0.006*x8 + 2.9649125*x112*x112 + 10.6197775*x112 + 5.293246358025*ddq[1]
        + 9.496868641825*dq[1] + 0.394*x21 + a2*x89 + x113;
    out[2] = 0.72503505*x114*x114 + 6.36419655*x114 + 3.9804259903722*dq[2]
        + 0.86242563124731*ddq[2] + x113;
    out[3] = -0.21670374*x115*x115 + 1.06831142*x115 + 0.2023536943736*ddq[3]
        + 0.411645229697152*dq[3] - x102 + x91 - x96;
    out[4] = -0.18843826*x116*x116 + 0.85444524*x116 + 0.181052127515*ddq[4] + 0.4272830209354*dq[4]
        + x107;
    out[5] = -0.25076322*x117*x117 + 0.55443978*x117 + 0.20582599086*ddq[5] + 0.2158232532732*dq[5]
        + x94;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 2784 (add 1152, mul 1622, div 0, calls 10)
 */
void puma560_inverse_dynamics_derivatives(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                                          const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                                          double out[PUMA560_NQ*2*PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = ddq[0]*s2;
    const double x1 = dq[0]*dq[1];
    const double x2 = c2*x1;
    const double x3 = x0 + x2;
    const double x4 = -x3;
    const double x5 = c3*s2;
    const double x6 = dq[0]*x5;
    const double x7 = c2*s3;
    const double x8 = dq[0]*x7;
    const double x9 = x6 + x8;
    const double x10 = -x9;
    const double x11 = x10*x10;
    const double x12 = dq[1] + dq[2];
    const double x13 = -0.07*x12;
    const double x14 = c3*c2;
    const double x15 = s3*s2;
    const double x16 = dq[0]*x14 - dq[0]*x15;
    const double x17 = -x16;
    const double x18 = 0.014*x17 - x13;
    const double x19 = c2*ddq[0];
    const double x20 = dq[0]*dq[1]*s2 - x19;
    const double x21 = dq[2]*x17 + s3*x20;
    const double x22 = c3*x4 + x21;
    const double x23 = a2*s2;
    const double x24 = dq[0]*dq[0];
    const double x25 = c2*x23*x24;
    const double x26 = c2*g0;
    const double x27 = d2*x0 - x26;
    const double x28 = -d3*x2 + x27;
    const double x29 = a2*ddq[1] - d3*x4 + x25 + x28;
    const double x30 = c3*x29;
    const double x31 = a2*dq[1];
    const double x32 = dq[0]*s2;
    const double x33 = d3*x32 + x31;
    const double x34 = c2*c2;
    const double x35 = x24*x34;
    const double x36 = d2*x19 + g0*s2;
    const double x37 = a2*x35 - d3*x20 + x36;
    const double x38 = -dq[1]*x33 - x37;
    const double x39 = s3*x38;
    const double x40 = m3*(0.07*x11 - 0.014*x22 + x12*x18 + x30 - x39);
    const double x41 = c4*x12;
    const double x42 = s4*x10;
    const double x43 = x41 - x42;
    const double x44 = s4*x12;
    const double x45 = c4*x10;
    const double x46 = x44 + x45;
    const double x47 = ddq[1] + ddq[2];
    const double x48 = x12*x12;
    const double x49 = -a3*x17 - d4*x10;
    const double x50 = x30 - x39;
    const double x51 = a3*x47 + d4*x48 - x10*x49 + x50;
    const double x52 = -x51;
    const double x53 = c5*x52;
    const double x54 = x17*x49;
    const double x55 = c3*x38 + s3*x29;
    const double x56 = -a3*x48 + d4*x47 + x54 + x55;
    const double x57 = c3*x20;
    const double x58 = s3*x4;
    const double x59 = dq[2]*x10 - x57 + x58;
    const double x60 = -x59;
    const double x61 = d4*x17;
    const double x62 = d2*x24;
    const double x63 = s2*x33;
    const double x64 = a2*x20 + d3*x35 + dq[0]*x63 + x62;
    const double x65 = a3*x10*x12 - a3*x60 - d4*x22 - x12*x61 - x64;
    const double x66 = c4*x56 + s4*x65;
    const double x67 = s5*x66;
    const double x68 = -x53 - x67;
    const double x69 = m5*x68;
    const double x70 = dq[4] + x43;
    const double x71 = s6*x70;
    const double x72 = dq[3] + x16;
    const double x73 = c5*x46 - s5*x72;
    const double x74 = c6*x73;
    const double x75 = x71 + x74;
    const double x76 = c6*x70;
    const double x77 = s6*x73;
    const double x78 = x76 - x77;
    const double x79 = -m6*(-0.032*x75*x75 - 0.032*x78*x78 + x53 + x67) + x69;
    const double x80 = s5*x52;
    const double x81 = c5*x66;
    const double x82 = -x80 + x81;
    const double x83 = dq[3]*x46;
    const double x84 = s4*x22;
    const double x85 = c4*x47 - x84;
    const double x86 = ddq[4] - x83 + x85;
    const double x87 = c5*x72 + s5*x46;
    const double x88 = -x87;
    const double x89 = ddq[3] + x59;
    const double x90 = c4*x22 + dq[3]*x43 + s4*x47;
    const double x91 = c5*x90 + dq[4]*x88 - s5*x89;
    const double x92 = s6*x91;
    const double x93 = c6*x86 - dq[5]*x75 - x92;
    const double x94 = dq[5] + x87;
    const double x95 = 0.032*x75;
    const double x96 = c4*x65 - s4*x56;
    const double x97 = s6*x96;
    const double x98 = c6*x82 + x97;
    const double x99 = 0.032*x93 + x94*x95 + x98;
    const double x100 = c6*m6;
    const double x101 = c6*x91 + dq[5]*x78 + s6*x86;
    const double x102 = c6*x96;
    const double x103 = x78*x94;
    const double x104 = 0.032*x103 - s6*x82 + x102;
    const double x105 = -0.032*x101 + x104;
    const double x106 = m6*s6;
    const double x107 = x100*x99 - x105*x106;
    const double x108 = m5*x82 + x107;
    const double x109 = c5*x79 + s5*x108;
    const double x110 = -m4*(0.019*x43*x43 + 0.019*x46*x46 - x51) + x109 + x40;
    const double x111 = -0.07*x10;
    const double x112 = 0.014*x10;
    const double x113 = m3*(0.07*x47 + 0.014*x60 + x111*x17 + x112*x12 + x55);
    const double x114 = c4*x47 - x83 - x84;
    const double x115 = -0.019*x46;
    const double x116 = m4*(-0.019*x114 + x115*x72 + x66);
    const double x117 = c5*x108 - s5*x79;
    const double x118 = x116 + x117;
    const double x119 = x43*x72;
    const double x120 = -0.019*x119 + x96;
    const double x121 = m4*(0.019*x90 + x120);
    const double x122 = m5*x96;
    const double x123 = x100*x105 + x106*x99;
    const double x124 = x121 + x122 + x123;
    const double x125 = c4*x118 - s4*x124;
    const double x126 = x113 + x125;
    const double x127 = c3*x110 + s3*x126;
    const double x128 = 0.068*dq[1];
    const double x129 = -0.016*x32 + x128;
    const double x130 = s2*x129;
    const double x131 = 0.006*dq[1];
    const double x132 = c2*dq[0];
    const double x133 = 0.016*x132 - x131;
    const double x134 = m2*(-0.068*x20 + 0.006*x4 + c2*dq[0]*x133 - dq[0]*x130 - x62);
    const double x135 = 0.068*c2;
    const double x136 = 0.006*s2;
    const double x137 = dq[0]*x135 - dq[0]*x136;
    const double x138 = s2*x137;
    const double x139 = m2*(0.068*ddq[1] + 0.016*x4 + dq[0]*x138 + dq[1]*x133 + x27);
    const double x140 = 0.539*x2;
    const double x141 = c4*x124 + s4*x118;
    const double x142 = 0.066*x12;
    const double x143 = m3*(-0.07*x22 - 0.014*x11 - x17*x18 - x64);
    const double x144 = 0.0125*x17;
    const double x145 = 0.0003*x73;
    const double x146 = 0.0004*x73;
    const double x147 = c5*x89 + s5*x90;
    const double x148 = dq[4]*x73 + x147;
    const double x149 = -0.0003*x148 - 4e-05*(ddq[5] + x148) + x145*x70 - x146*x70;
    const double x150 = s5*x149;
    const double x151 = 0.0004*x88;
    const double x152 = x151*x70;
    const double x153 = 0.0003*x70;
    const double x154 = x153*x88;
    const double x155 = 0.032*m6;
    const double x156 = 0.00010999999999999999*x103;
    const double x157 = 0.00015*x101 - x105*x155 - x156;
    const double x158 = 0.00015*x75;
    const double x159 = 4e-05*x75;
    const double x160 = 0.00015*x93 + x155*x99 + x158*x94 - x159*x94;
    const double x161 = c6*x157 - s6*x160;
    const double x162 = 0.0003*x91 + x152 - x154 + x161;
    const double x163 = c5*x162;
    const double x164 = 0.0013*x43;
    const double x165 = 0.0018*x119 - x164*x72;
    const double x166 = 0.0018*x90 + 0.019*x121 - x150 + x163 - x165;
    const double x167 = 0.0018*x46;
    const double x168 = 0.0013*x46;
    const double x169 = c6*x160 + s6*x157;
    const double x170 = 0.0004*x86 + 0.0018*x114 - 0.019*x116 + x167*x72 - x168*x72 + x169;
    const double x171 = c4*x166 - s4*x170;
    const double x172 = -0.07*x143 - 0.014*x40 + 0.066*x22 - d4*x141 - x12*x144 + x142*x17 + x171;
    const double x173 = c5*x149 + s5*x162;
    const double x174 = 0.014*x113 - 0.0013*x89 + 0.0125*x60 - a3*x141 + x173;
    const double x175 = c3*x172 - s3*x174;
    const double x176 = s2*x1;
    const double x177 = 0.539*x176;
    const double x178 = m2*(-0.068*x3 + 0.006*x20 - x129*x132 - x133*x32);
    const double x179 = 0.068*x32;
    const double x180 = 0.006*x132;
    const double x181 = -x179 - x180;
    const double x182 = c2*x137;
    const double x183 = 0.016*x20 + dq[0]*x182 + x36;
    const double x184 = m2*(-0.016*x176 + x181*x32 + x183);
    const double x185 = dq[2]*x9 + x57;
    const double x186 = s3*x3 + x185;
    const double x187 = 2.0*x25 + d3*x3 + x28;
    const double x188 = s2*s2;
    const double x189 = x188*x24;
    const double x190 = -a2*x189 + d3*x176 + x37;
    const double x191 = -c3*x190 + s3*x187;
    const double x192 = 2.0*x6;
    const double x193 = 2.0*x8;
    const double x194 = -x192 - x193;
    const double x195 = -0.07*x17;
    const double x196 = -0.014*x12*x9 + x194*x195;
    const double x197 = m3*(-0.014*x186 - x191 - x196);
    const double x198 = a3*x9;
    const double x199 = -x198 - x61;
    const double x200 = x10*x199 + x54;
    const double x201 = x191 + x200;
    const double x202 = s4*x17;
    const double x203 = 2.0*x41 - 2.0*x42;
    const double x204 = -0.019*x203;
    const double x205 = c4*x17;
    const double x206 = 2.0*x44 + 2.0*x45;
    const double x207 = -0.019*x206;
    const double x208 = x202*x204 - x205*x207;
    const double x209 = c5*x201;
    const double x210 = -c3*x3 + x21;
    const double x211 = -x210;
    const double x212 = d4*x12;
    const double x213 = -a3*x12*x17 + x212*x9;
    const double x214 = a2*x3 - c2*d3*s2*x24 + x132*x33;
    const double x215 = -a3*x211 - d4*x186 - x213 - x214;
    const double x216 = x17*x199 + x49*x9;
    const double x217 = c3*x187 + s3*x190;
    const double x218 = x216 + x217;
    const double x219 = c4*x218 + s4*x215;
    const double x220 = s5*x219;
    const double x221 = s5*x10;
    const double x222 = c5*x205 - x221;
    const double x223 = c6*x222 - s6*x202;
    const double x224 = 0.032*(2.0*x71 + 2.0*x74);
    const double x225 = -c6*x202 - s6*x222;
    const double x226 = 2.0*x76 - 2.0*x77;
    const double x227 = 0.032*x226;
    const double x228 = x223*x224 + x225*x227;
    const double x229 = m5*(-x209 - x220) - m6*(x209 + x220 - x228);
    const double x230 = c5*x219 - s5*x201;
    const double x231 = dq[5]*x223;
    const double x232 = c4*dq[3];
    const double x233 = x17*x232;
    const double x234 = -s4*x186 - x233;
    const double x235 = c5*x10;
    const double x236 = s5*x205 + x235;
    const double x237 = -x236;
    const double x238 = dq[4]*x237;
    const double x239 = dq[3]*s4;
    const double x240 = -x17*x239;
    const double x241 = c4*x186 + x240;
    const double x242 = c5*x241 - s5*x210 + x238;
    const double x243 = c6*x234 - s6*x242 - x231;
    const double x244 = s4*x218;
    const double x245 = c4*x215 - x244;
    const double x246 = x223*x94;
    const double x247 = 0.032*x246 + x236*x95;
    const double x248 = 0.032*x243 + c6*x230 + s6*x245 + x247;
    const double x249 = dq[5]*x225;
    const double x250 = c6*x242 + s6*x234 + x249;
    const double x251 = x236*x78;
    const double x252 = x225*x94;
    const double x253 = 0.032*x251 + 0.032*x252;
    const double x254 = -0.032*x250 + c6*x245 - s6*x230 + x253;
    const double x255 = m5*x230 + x100*x248 - x106*x254;
    const double x256 = c5*x229 - m4*(x201 + x208) + s5*x255;
    const double x257 = x197 + x256;
    const double x258 = x17*x17;
    const double x259 = 0.014*x17;
    const double x260 = -0.07*x258 + x111*x9 + x12*x259;
    const double x261 = m3*(0.014*x211 + x217 + x260);
    const double x262 = -0.019*x72;
    const double x263 = 0.019*x10*x43 + x202*x262;
    const double x264 = m4*(0.019*x241 + c4*x215 - x244 - x263);
    const double x265 = m5*x245 + x100*x254 + x106*x248 + x264;
    const double x266 = x10*x115 + x205*x262;
    const double x267 = m4*(-0.019*x234 + x219 + x266);
    const double x268 = c5*x255 - s5*x229 + x267;
    const double x269 = c4*x268 - s4*x265;
    const double x270 = x261 + x269;
    const double x271 = c3*x257 + s3*x270;
    const double x272 = c4*x265 + s4*x268;
    const double x273 = dq[4]*x222;
    const double x274 = c5*x210 + s5*x241 + x273;
    const double x275 = 4e-05*x274;
    const double x276 = 0.0004*x70;
    const double x277 = -0.0003*x222*x70 - 0.0004*s4*x17*x73 + x145*x202 + x222*x276;
    const double x278 = -0.0003*x274 - x275 - x277;
    const double x279 = -4e-05*x225*x94 - 4e-05*x236*x78 + 0.00015*x251 + 0.00015*x252;
    const double x280 = 0.00015*x250 - x155*x254 - x279;
    const double x281 = 0.00010999999999999999*x246 + x158*x236 - x159*x236;
    const double x282 = 0.00015*x243 + x155*x248 + x281;
    const double x283 = 0.0003*x88;
    const double x284 = -x151*x202 - x153*x237 + x202*x283 + x237*x276;
    const double x285 = 0.0003*x242 + c6*x280 - s6*x282 + x284;
    const double x286 = -0.0013*x210 + c5*x278 + s5*x285;
    const double x287 = 0.014*x261 + 0.0125*x211 - a3*x272 + x286;
    const double x288 = 0.0013*x72;
    const double x289 = -0.0018*s4*x17*x72 + 0.0005*x10*x43 + x202*x288;
    const double x290 = 0.0018*x241 + 0.019*x264 + c5*x285 - s5*x278 - x289;
    const double x291 = 0.0004*x234 + c6*x282 + s6*x280;
    const double x292 = 0.0013*x10;
    const double x293 = 0.0018*x72;
    const double x294 = x10*x167 - x205*x288 + x205*x293 - x292*x46;
    const double x295 = 0.0018*x234 - 0.019*x267 + x291 + x294;
    const double x296 = x18*x9 + x194*x259 + x259*x9;
    const double x297 = m3*(-0.07*x186 - x214 - x296);
    const double x298 = 0.0125*x9;
    const double x299 = -x12*x298 + x142*x9;
    const double x300 = -0.07*x297 - 0.014*x197 + 0.066*x186 + c4*x290 - d4*x272 - s4*x295 + x299;
    const double x301 = c3*x126 - s3*x110;
    const double x302 = m2*(-0.006*ddq[1] - dq[1]*x129 - x183);
    const double x303 = c3*x174 + s3*x172;
    const double x304 = m2*(0.016*x2 - 0.016*x3 + d2*ddq[0]*s2 + dq[0]*s2*x137 - x132*x181 - x26);
    const double x305 = c3*x270 - s3*x257;
    const double x306 = 0.066*x10;
    const double x307 = -0.053500000000000006*x258 + x10*x298 - x306*x9;
    const double x308 = 0.07*x261 + a3*x256 + c4*x295 + d4*x269 + s4*x290 + x307;
    const double x309 = x185 - x58;
    const double x310 = m3*(-0.014*x309 - x196 - x55);
    const double x311 = x200 + x55;
    const double x312 = c5*x311;
    const double x313 = -x22;
    const double x314 = -a3*x313 - d4*x309 - x213;
    const double x315 = x216 + x50;
    const double x316 = c4*x315 + s4*x314;
    const double x317 = s5*x316;
    const double x318 = m5*(-x312 - x317) - m6*(-x228 + x312 + x317);
    const double x319 = c5*x316 - s5*x311;
    const double x320 = -s4*x309 - x233;
    const double x321 = c4*x309 + x240;
    const double x322 = c5*x321 - s5*x22 + x238;
    const double x323 = c6*x320 - s6*x322 - x231;
    const double x324 = s4*x315;
    const double x325 = c4*x314 - x324;
    const double x326 = 0.032*x323 + c6*x319 + s6*x325 + x247;
    const double x327 = c6*x322 + s6*x320 + x249;
    const double x328 = -0.032*x327 + c6*x325 - s6*x319 + x253;
    const double x329 = m5*x319 + x100*x326 - x106*x328;
    const double x330 = c5*x318 - m4*(x208 + x311) + s5*x329;
    const double x331 = x310 + x330;
    const double x332 = m3*(0.014*x313 + x260 + x50);
    const double x333 = m4*(0.019*x321 + c4*x314 - x263 - x324);
    const double x334 = m5*x325 + x100*x328 + x106*x326 + x333;
    const double x335 = m4*(-0.019*x320 + x266 + x316);
    const double x336 = c5*x329 - s5*x318 + x335;
    const double x337 = c4*x336 - s4*x334;
    const double x338 = x332 + x337;
    const double x339 = c3*x331 + s3*x338 + x301;
    const double x340 = c3*x338 - s3*x331 - x127;
    const double x341 = c4*x334 + s4*x336;
    const double x342 = c5*x22 + s5*x321 + x273;
    const double x343 = 4e-05*x342;
    const double x344 = -0.0003*x342 - x277 - x343;
    const double x345 = 0.00015*x327 - x155*x328 - x279;
    const double x346 = 0.00015*x323 + x155*x326 + x281;
    const double x347 = 0.0003*x322 + c6*x345 - s6*x346 + x284;
    const double x348 = -0.0013*x22 + c5*x344 + s5*x347;
    const double x349 = 0.014*x332 + 0.0125*x313 - a3*x341 + x348;
    const double x350 = 0.0018*x321 + 0.019*x333 + c5*x347 - s5*x344 - x289;
    const double x351 = 0.0004*x320 + c6*x346 + s6*x345;
    const double x352 = 0.0018*x320 - 0.019*x335 + x294 + x351;
    const double x353 = m3*(-0.07*x309 - x296);
    const double x354 = -0.07*x353 - 0.014*x310 + 0.066*x309 + c4*x350 - d4*x341 - s4*x352 + x299;
    const double x355 = 0.07*x332 + a3*x330 + c4*x352 + d4*x337 + s4*x350 + x307;
    const double x356 = -x46;
    const double x357 = -0.019*x356;
    const double x358 = s6*x356;
    const double x359 = c5*x43;
    const double x360 = c6*x359 + x358;
    const double x361 = c6*x356;
    const double x362 = -s6*x359 + x361;
    const double x363 = -m6*(s5*x96 - x224*x360 - x227*x362) - s5*x122;
    const double x364 = x360*x94;
    const double x365 = s5*x43;
    const double x366 = -x90;
    const double x367 = dq[4]*s5;
    const double x368 = dq[3]*x356 + x85;
    const double x369 = c5*x368 - x367*x43;
    const double x370 = c6*x366 - dq[5]*x360 - s6*x369;
    const double x371 = -x66;
    const double x372 = 0.032*x364 + 0.032*x370 + c5*x102 + s6*x371 + x365*x95;
    const double x373 = x362*x94;
    const double x374 = x365*x78;
    const double x375 = c6*x369 + dq[5]*x362 + s6*x366;
    const double x376 = 0.032*x373 + 0.032*x374 - 0.032*x375 + c6*x371 - c5*x97;
    const double x377 = c5*x122 + x100*x372 - x106*x376;
    const double x378 = c5*x363 - m4*(0.019*x206*x43 - x203*x357) + s5*x377;
    const double x379 = m4*(-0.019*x356*x72 + 0.019*x368 - x66);
    const double x380 = m5*x371 + x100*x376 + x106*x372 + x379;
    const double x381 = m4*(-0.019*x366 + x120);
    const double x382 = c5*x377 - s5*x363 + x381;
    const double x383 = c4*x382 - s4*x380 - x141;
    const double x384 = c3*x383 - s3*x378;
    const double x385 = c3*x378 + s3*x383;
    const double x386 = c4*x380 + s4*x382 + x125;
    const double x387 = 0.0004*x356;
    const double x388 = dq[4]*x359 + s5*x368;
    const double x389 = 4e-05*x388;
    const double x390 = -0.0003*x388 + x145*x356 + x153*x359 - x276*x359 - x387*x73 - x389;
    const double x391 = 0.00010999999999999999*x364 + 0.00015*x370 + x155*x372 + x158*x365
        - x159*x365;
    const double x392 = 4e-05*s5*x43*x78 + 4e-05*x362*x94 - 0.00015*x373 - 0.00015*x374
        + 0.00015*x375 - x155*x376;
    const double x393 = 0.0003*x369 + c6*x392 - s6*x391 + x153*x365 - x276*x365 - x283*x356
        + x387*x88;
    const double x394 = c5*x390 + s5*x393;
    const double x395 = -a3*x386 + x394;
    const double x396 = 0.0004*x366 + c6*x391 + s6*x392;
    const double x397 = 0.0018*x366 - 0.019*x381 + x165 + x396;
    const double x398 = 0.0018*x356;
    const double x399 = 0.0013*x356*x72 + 0.0018*x368 + 0.019*x379 + c5*x393 - s5*x390 - x398*x72;
    const double x400 = -c4*x170 + c4*x399 - d4*x386 - s4*x166 - s4*x397;
    const double x401 = a3*x378 + c4*x397 + d4*x383 + s4*x399 + x171;
    const double x402 = c6*x88;
    const double x403 = -m5*x82 - m6*(0.032*s6*x226*x88 - x224*x402 - x80 + x81);
    const double x404 = x402*x94;
    const double x405 = c6*dq[5];
    const double x406 = -x73;
    const double x407 = dq[4]*x406 - x147;
    const double x408 = -s6*x407 - x405*x88;
    const double x409 = 0.032*x404 + 0.032*x408 + c6*x68 + x73*x95;
    const double x410 = s6*x88;
    const double x411 = dq[5]*s6;
    const double x412 = c6*x407 - x411*x88;
    const double x413 = -0.032*x410*x94 - 0.032*x412 + 0.032*x73*x78 - s6*x68;
    const double x414 = x100*x409 - x106*x413 + x69;
    const double x415 = c5*x403 + s5*x414 + x117;
    const double x416 = x100*x413 + x106*x409;
    const double x417 = c5*x414 - s5*x403 - x109;
    const double x418 = c4*x417 - s4*x416;
    const double x419 = c3*x418 - s3*x415;
    const double x420 = c3*x415 + s3*x418;
    const double x421 = c4*x416 + s4*x417;
    const double x422 = 4e-05*x91;
    const double x423 = -0.0003*x91 - x152 + x154 - x422;
    const double x424 = 0.0003*x406;
    const double x425 = 4e-05*x94;
    const double x426 = 4e-05*x73;
    const double x427 = 0.00015*x404 + 0.00015*x408 + x155*x409 + x158*x73 - x402*x425 - x426*x75;
    const double x428 = -0.00010999999999999999*x73*x78 + 0.00015*s6*x88*x94 + 0.00015*x412
        - x155*x413 - x410*x425;
    const double x429 = 0.0003*x407 + c6*x428 - s6*x427 + x276*x406 - x424*x70;
    const double x430 = c5*x423 + s5*x429 - x150 + x163;
    const double x431 = -a3*x421 + x430;
    const double x432 = c6*x427 + s6*x428;
    const double x433 = c5*x429 - s5*x423 - x173;
    const double x434 = c4*x433 - d4*x421 - s4*x432;
    const double x435 = a3*x415 + c4*x432 + d4*x418 + s4*x433;
    const double x436 = -x75;
    const double x437 = 0.032*x436;
    const double x438 = m6*(-x224*x78 - x226*x437);
    const double x439 = c6*x86 + dq[5]*x436 - x92;
    const double x440 = 0.032*x436*x94 - 0.032*x439 - x98;
    const double x441 = -x101;
    const double x442 = 0.032*x441 + x104;
    const double x443 = c6*m6*x442 - x106*x440 - x123;
    const double x444 = -c5*x438 + s5*x443;
    const double x445 = x100*x440 + x106*x442 + x107;
    const double x446 = c5*x443 + s5*x438;
    const double x447 = c4*x446 - s4*x445;
    const double x448 = c3*x447 - s3*x444;
    const double x449 = c3*x444 + s3*x447;
    const double x450 = 0.00015*x441 + x155*x442 + x156;
    const double x451 = 0.00015*x436;
    const double x452 = 4e-05*x436*x94 + 0.00015*x439 - x155*x440 - x451*x94;
    const double x453 = c6*x452 - s6*x450 - x169;
    const double x454 = -s5*x453;
    const double x455 = c4*x445 + s4*x446;
    const double x456 = -a3*x455 - x454;
    const double x457 = c6*x450 + s6*x452 + x161;
    const double x458 = c5*c4*x453 - d4*x455 - s4*x457;
    const double x459 = a3*x444 + c5*s4*x453 + c4*x457 + d4*x447;
    const double x460 = x135 - x136;
    const double x461 = m2*(x138 + x32*x460);
    const double x462 = -s3*s2 + x14;
    const double x463 = -x462;
    const double x464 = -dq[1]*x14 + dq[1]*x15 + dq[2]*x463;
    const double x465 = x12*x463;
    const double x466 = -x5 - x7;
    const double x467 = x194*x466;
    const double x468 = 2.0*dq[0];
    const double x469 = x34*x468;
    const double x470 = a2*x469;
    const double x471 = a2*c2*x192 + s3*x470;
    const double x472 = m3*(0.07*x467 - 0.014*x464 + 0.014*x465 + x471);
    const double x473 = c4*x466;
    const double x474 = -a3*x463 - d4*x466;
    const double x475 = -x10*x474 - x466*x49 + x471;
    const double x476 = -x475;
    const double x477 = c5*x476;
    const double x478 = -c3*x470 + x193*x23;
    const double x479 = x17*x474 + x463*x49 + x478;
    const double x480 = dq[1]*x5 + dq[1]*x7 - dq[2]*x466;
    const double x481 = d2*x468;
    const double x482 = dq[0]*x188;
    const double x483 = d3*x469 + d3*x482 + s2*x31 + x481 + x63;
    const double x484 = a3*x12*x466 - a3*x480 - d4*x464 - x212*x463 - x483;
    const double x485 = c4*x479 + s4*x484;
    const double x486 = s5*x485;
    const double x487 = s4*x466;
    const double x488 = c5*x473 - s5*x462;
    const double x489 = c6*x488 - s6*x487;
    const double x490 = -c6*x487 - s6*x488;
    const double x491 = m5*(-x477 - x486) - m6*(-x224*x489 - x227*x490 + x477 + x486);
    const double x492 = c5*x485 - s5*x476;
    const double x493 = x489*x94;
    const double x494 = c5*x462 + s5*x473;
    const double x495 = -s4*x464 - x232*x466;
    const double x496 = -x480;
    const double x497 = -x494;
    const double x498 = c4*x464 - x239*x466;
    const double x499 = c5*x498 + dq[4]*x497 - s5*x496;
    const double x500 = c6*x495 - dq[5]*x489 - s6*x499;
    const double x501 = s4*x479;
    const double x502 = c4*x484 - x501;
    const double x503 = 0.032*x493 + 0.032*x500 + c6*x492 + s6*x502 + x494*x95;
    const double x504 = x490*x94;
    const double x505 = x494*x78;
    const double x506 = c6*x499 + dq[5]*x490 + s6*x495;
    const double x507 = 0.032*x504 + 0.032*x505 - 0.032*x506 + c6*x502 - s6*x492;
    const double x508 = m5*x492 + x100*x503 - x106*x507;
    const double x509 = c5*x491 - m4*(-0.019*s4*x203*x466 - x207*x473 - x475) + s5*x508;
    const double x510 = x472 + x509;
    const double x511 = m3*(0.014*x12*x466 + 0.014*x480 + x111*x463 + x195*x466 + x478);
    const double x512 = m4*(-0.019*x43*x462 + 0.019*x498 + c4*x484 - x262*x487 - x501);
    const double x513 = m5*x502 + x100*x507 + x106*x503 + x512;
    const double x514 = m4*(-0.019*x495 + x115*x462 + x262*x473 + x485);
    const double x515 = c5*x508 - s5*x491 + x514;
    const double x516 = c4*x515 - s4*x513;
    const double x517 = x511 + x516;
    const double x518 = c3*x510 + s3*x517;
    const double x519 = m2*(-x132*x460 - x182);
    const double x520 = c3*x517 - s3*x510;
    const double x521 = c2*dq[1];
    const double x522 = 0.016*dq[0]*x34 + 0.016*x482 - c2*x131 + c2*x133 - s2*x128 - x130 - x481;
    const double x523 = c4*x513 + s4*x515;
    const double x524 = c5*x496 + dq[4]*x488 + s5*x498;
    const double x525 = 4e-05*x524;
    const double x526 = 0.0003*x488*x70 - 0.0003*x524 + 0.0004*s4*x466*x73 - x145*x487 - x276*x488
        - x525;
    const double x527 = 0.00015*x493 + 0.00015*x500 + x155*x503 + x158*x494 - x159*x494 - x425*x489;
    const double x528 = 4e-05*x490*x94 + 4e-05*x494*x78 - 0.00015*x504 - 0.00015*x505 + 0.00015*x506
        - x155*x507;
    const double x529 = 0.0003*x499 + c6*x528 - s6*x527 - x151*x487 - x153*x497 + x276*x497
        + x283*x487;
    const double x530 = -0.0013*x496 + c5*x526 + s5*x529;
    const double x531 = 0.014*x511 + 0.0125*x480 - a3*x523 + x530;
    const double x532 = m3*(-0.07*x464 - 0.014*x467 - x18*x463 - x259*x463 - x483);
    const double x533 = 0.0004*x495 + c6*x527 + s6*x528;
    const double x534 = 0.0018*x495 - 0.019*x514 + x167*x462 - x168*x462 - x288*x473 + x293*x473
        + x533;
    const double x535 = 0.0018*s4*x466*x72 + 0.0018*x498 - 0.0005*x43*x462 + 0.019*x512 + c5*x529
        - s5*x526 - x288*x487;
    const double x536 = -0.07*x532 - 0.014*x472 + 0.066*x464 - 0.0125*x465 + c4*x535 - d4*x523
        - s4*x534 + x142*x463;
    const double x537 = dq[1]*s2;
    const double x538 = 0.13*x32;
    const double x539 = 2.0*c2;
    const double x540 = 0.524*x32;
    const double x541 = 0.066*x17;
    const double x542 = 0.07*x511 + 0.0125*x10*x463 + a3*x509 + c4*x534 + d4*x516 + s4*x535
        + x144*x466 - x306*x463 - x466*x541;
    const double x543 = 2.0*m2;
    const double x544 = x128*x543;
    const double x545 = 2.0*x31;
    const double x546 = s3*x545;
    const double x547 = 2.0*x13;
    const double x548 = m3*(x546 - x547);
    const double x549 = 2.0*dq[1] + 2.0*dq[2];
    const double x550 = d4*x549;
    const double x551 = x546 + x550;
    const double x552 = c4*x204 + s4*x207;
    const double x553 = -x551;
    const double x554 = c5*x553;
    const double x555 = c3*x545;
    const double x556 = a3*x549;
    const double x557 = -x555 - x556;
    const double x558 = 2.0*a2*x32;
    const double x559 = 2.0*x61 - a3*x10 + x198;
    const double x560 = -x558 - x559;
    const double x561 = c4*x557 + s4*x560;
    const double x562 = s5*x561;
    const double x563 = c6*c4;
    const double x564 = c5*s4;
    const double x565 = -s6*x564 + x563;
    const double x566 = c4*s6;
    const double x567 = c6*x564 + x566;
    const double x568 = x224*x567 + x227*x565;
    const double x569 = m5*(-x554 - x562) - m6*(x554 + x562 - x568);
    const double x570 = c5*x561 - s5*x553;
    const double x571 = c4*x560 - s4*x557;
    const double x572 = -x202 - x239;
    const double x573 = x205 + x232;
    const double x574 = c5*x573 - s4*x367 - x221;
    const double x575 = c6*x572 - dq[5]*x567 - s6*x574;
    const double x576 = x567*x94;
    const double x577 = s5*s4;
    const double x578 = 0.032*x575 + 0.032*x576 + x577*x95;
    const double x579 = c6*x570 + s6*x571 + x578;
    const double x580 = c6*x574 + dq[5]*x565 + s6*x572;
    const double x581 = x565*x94;
    const double x582 = x577*x78;
    const double x583 = -0.032*x580 + 0.032*x581 + 0.032*x582;
    const double x584 = c6*x571 - s6*x570 + x583;
    const double x585 = m5*x570 + x100*x579 - x106*x584;
    const double x586 = c5*x569 - m4*(-x551 - x552) + s5*x585;
    const double x587 = x548 + x586;
    const double x588 = s3*x587;
    const double x589 = 0.014*x9 + x112;
    const double x590 = m3*(-x555 + x589);
    const double x591 = 0.019*x573 + c4*x262;
    const double x592 = m4*(x571 + x591);
    const double x593 = m5*x571 + x100*x584 + x106*x579 + x592;
    const double x594 = -0.019*x572 + s4*x262;
    const double x595 = m4*(x561 + x594);
    const double x596 = c5*x585 - s5*x569 + x595;
    const double x597 = c4*x596 - s4*x593;
    const double x598 = x590 + x597;
    const double x599 = x131*x543;
    const double x600 = c3*x587 + s3*x598;
    const double x601 = m2*(-2.0*x179 - 2.0*x180);
    const double x602 = c4*x593 + s4*x596;
    const double x603 = -4e-05*s5*s4*x78 - 4e-05*x565*x94 - 0.00015*x580 + 0.00015*x581
        + 0.00015*x582;
    const double x604 = -x155*x584 - x603;
    const double x605 = 0.00015*x575 + 0.00015*x576 + x158*x577 - x159*x577 - x425*x567;
    const double x606 = x155*x579 + x605;
    const double x607 = s5*x153;
    const double x608 = 0.0003*x574 + c4*x151 - c4*x283 - s5*s4*x276 + s4*x607;
    const double x609 = c6*x604 - s6*x606 + x608;
    const double x610 = c5*dq[4];
    const double x611 = s5*x573 + s4*x610 + x235;
    const double x612 = 4e-05*x611;
    const double x613 = -0.0003*x611 + c4*x145 - c4*x146 + x153*x564 - x276*x564 - x612;
    const double x614 = c5*x613 - x292;
    const double x615 = s5*x609 + x614;
    const double x616 = 0.014*x590 - a3*x602 + x298 + x615;
    const double x617 = 2.0*x195;
    const double x618 = -x558 + x617;
    const double x619 = 0.0004*x572;
    const double x620 = c6*x606 + s6*x604 + x619;
    const double x621 = 0.0018*x572 - s4*x288 + s4*x293;
    const double x622 = -0.019*x595 + x620 + x621;
    const double x623 = -0.0013*c4*x72 - 0.0018*x573 + c4*x293 + s5*x613;
    const double x624 = 0.019*x592 + c5*x609 - x623;
    const double x625 = -0.07*m3*x618 - 0.014*x548 + 0.132*x17 + c4*x624 - d4*x602 - s4*x622 - x144;
    const double x626 = 0.07*x590 + a3*x586 + c4*x622 + d4*x597 + s4*x624;
    const double x627 = m3*x547;
    const double x628 = m4*(-x550 - x552);
    const double x629 = c4*x556;
    const double x630 = -x559;
    const double x631 = s4*x630 - x629;
    const double x632 = c5*x550 - s5*x631;
    const double x633 = m5*x632 - m6*(-x568 - x632);
    const double x634 = c5*x631 + s5*x550;
    const double x635 = c4*x630 + s4*x556;
    const double x636 = c6*x634 + s6*x635 + x578;
    const double x637 = c6*x635 - s6*x634 + x583;
    const double x638 = m5*x634 + x100*x636 - x106*x637;
    const double x639 = c5*x633 + s5*x638 - x627 - x628;
    const double x640 = m3*x589;
    const double x641 = m4*(x591 + x635);
    const double x642 = m5*x635 + x100*x637 + x106*x636 + x641;
    const double x643 = m4*(s4*x630 + x594 - x629);
    const double x644 = c5*x638 - s5*x633 + x643;
    const double x645 = c4*x644 - s4*x642;
    const double x646 = x640 + x645;
    const double x647 = c3*x646 - s3*x639;
    const double x648 = c3*x639 + s3*x646;
    const double x649 = c4*x642 + s4*x644;
    const double x650 = -x155*x637 - x603;
    const double x651 = x155*x636 + x605;
    const double x652 = c6*x650 - s6*x651 + x608;
    const double x653 = s5*x652 + x614;
    const double x654 = 0.014*x640 - a3*x649 + x298 + x653;
    const double x655 = c6*x651 + s6*x650 + x619;
    const double x656 = -0.019*x643 + x621 + x655;
    const double x657 = 0.019*x641 + c5*x652 - x623;
    const double x658 = 0.014*x627 + 2.0*x541 + 0.009800000000000001*m3*x17 + c4*x657 - d4*x649
        - s4*x656 - x144;
    const double x659 = 0.07*x640 + a3*(c5*x633 + s5*x638 - x628) + c4*x656 + d4*x645 + s4*x657;
    const double x660 = m6*(c6*s5*x224 - s6*s5*x227);
    const double x661 = c6*x94;
    const double x662 = 0.032*x661;
    const double x663 = c5*x43 - x610;
    const double x664 = -s6*x663 + s5*x405 + x361;
    const double x665 = 0.032*x664 + c5*x95 - s5*x662;
    const double x666 = s6*x94;
    const double x667 = 0.032*x666;
    const double x668 = c6*x663 + s5*x411 + x358;
    const double x669 = c5*x78;
    const double x670 = -0.032*x668 + 0.032*x669 + s5*x667;
    const double x671 = x100*x665 - x106*x670;
    const double x672 = -c5*x660 + s5*x671;
    const double x673 = x100*x670 + x106*x665;
    const double x674 = m4*(x115 + x357);
    const double x675 = c5*x671 + s5*x660 + x674;
    const double x676 = c4*x675 - s4*x673;
    const double x677 = c3*x676 - s3*x672;
    const double x678 = c3*x672 + s3*x676;
    const double x679 = c4*x673 + s4*x675;
    const double x680 = -x365 + x367;
    const double x681 = -4e-05*x680;
    const double x682 = 0.0003*x680 + 0.0004*s5*x70 - x607 - x681;
    const double x683 = 0.00015*x661;
    const double x684 = 0.00015*x664 + c6*s5*x425 + c5*x158 - c5*x159 - s5*x683 + x155*x665;
    const double x685 = 0.00015*x666;
    const double x686 = 4e-05*c5*x78 + 4e-05*s6*s5*x94 + 0.00015*x668 - 0.00015*x669 - s5*x685
        - x155*x670;
    const double x687 = 0.0003*x663 + c6*x686 + c5*x153 - c5*x276 - s6*x684;
    const double x688 = c5*x682 + s5*x687;
    const double x689 = -a3*x679 + x688;
    const double x690 = c6*x684 + s6*x686 + x387;
    const double x691 = -0.019*x674 + x167 - x168 + x398 + x690;
    const double x692 = c5*x687 - s5*x682 + x164;
    const double x693 = c4*x692 - d4*x679 - s4*x691;
    const double x694 = a3*x672 + c4*x691 + d4*x676 + s4*x692;
    const double x695 = m6*(-c6*x227 - s6*x224);
    const double x696 = -x410 - x411;
    const double x697 = 0.032*x696 + x667;
    const double x698 = x402 + x405;
    const double x699 = -0.032*x698 + x662;
    const double x700 = x100*x697 - x106*x699;
    const double x701 = -c5*x695 + s5*x700;
    const double x702 = x100*x699 + x106*x697;
    const double x703 = c5*x700 + s5*x695;
    const double x704 = c4*x703 - s4*x702;
    const double x705 = c3*x704 - s3*x701;
    const double x706 = c3*x701 + s3*x704;
    const double x707 = c4*x702 + s4*x703;
    const double x708 = x145 - x146 + x424 - x426;
    const double x709 = 4e-05*c6*x94 + 0.00015*x698 - x155*x699 - x683;
    const double x710 = 0.00015*x696 - s6*x425 + x155*x697 + x685;
    const double x711 = c6*x709 - s6*x710 + x151;
    const double x712 = c5*x708 + s5*x711;
    const double x713 = -a3*x707 + x712;
    const double x714 = c6*x710 + s6*x709;
    const double x715 = c5*x711 - s5*x708;
    const double x716 = c4*x715 - d4*x707 - s4*x714;
    const double x717 = a3*x701 + c4*x714 + d4*x704 + s4*x715;
    const double x718 = x437 + x95;
    const double x719 = x100*x718;
    const double x720 = s5*x719;
    const double x721 = m6*x718;
    const double x722 = c5*x563*x721 - s4*x106*x718;
    const double x723 = c3*x722 - s3*x720;
    const double x724 = c3*x720 + s3*x722;
    const double x725 = x564*x719 + x566*x721;
    const double x726 = 4e-05*x78;
    const double x727 = x155*x718 + x158 - x159 + x451;
    const double x728 = c6*x726 - s6*x727;
    const double x729 = -s5*x728;
    const double x730 = -a3*x725 - x729;
    const double x731 = c6*x727 + s6*x726;
    const double x732 = c5*c4*x728 - d4*x725 - s4*x731;
    const double x733 = a3*x720 + c4*x731 + d4*x722 + x564*x728;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -c2*(0.13*x4 + 0.524*x2 + 0.016*x139 + 0.006*x134 - d3*x127 - x140 + x175)
        - c2*(-0.13*x2 + 0.524*x3 - 0.068*x178 - 0.016*x304 - a2*(x272 + x297) + c3*x287 + d3*x305
        + s3*x300 + x140) - d2*(-c2*(x127 + x139) + c2*(x304 + x305) - s2*(x184 + x271) - s2*(x301
        + x302)) + s2*(-0.13*x176 + 0.524*x20 - 0.068*x134 - 0.016*x302 - a2*(x141 + x143) + d3*x301
        + x177 + x303) - s2*(0.13*x20 - 0.524*x176 + 0.016*x184 + 0.006*x178 + c3*x300 - d3*x271
        - s3*x287 + x177);
    out[7] = -0.394*x189 + 0.394*x35 + 0.068*x184 - 0.006*x304 + a2*x271 + x308;
    out[8] = x308;
    out[9] = -x286;
    out[10] = x291;
    out[11] = x275;
    out[12] = -c2*(-a2*(x341 + x353) + c3*x349 + d3*x340 + s3*x354 + x175) - d2*(c2*x340 - s2*x339)
        - s2*(c3*x354 - d3*x339 - s3*x349 - x303);
    out[13] = a2*x339 + x355;
    out[14] = x355;
    out[15] = -x348;
    out[16] = x351;
    out[17] = x343;
    out[18] = -c2*(-a2*x386 + c3*x395 + d3*x384 + s3*x400) - d2*(c2*x384 - s2*x385) - s2*(c3*x400
        - d3*x385 - s3*x395);
    out[19] = a2*x385 + x401;
    out[20] = x401;
    out[21] = -x394;
    out[22] = x396;
    out[23] = x389;
    out[24] = -c2*(-a2*x421 + c3*x431 + d3*x419 + s3*x434) - d2*(c2*x419 - s2*x420) - s2*(c3*x434
        - d3*x420 - s3*x431);
    out[25] = a2*x420 + x435;
    out[26] = x435;
    out[27] = -x430;
    out[28] = x432;
    out[29] = x422;
    out[30] = -c2*(-a2*x455 + c3*x456 + d3*x448 + s3*x458) - d2*(c2*x448 - s2*x449) - s2*(c3*x458
        - d3*x449 - s3*x456);
    out[31] = a2*x449 + x459;
    out[32] = x459;
    out[33] = x454;
    out[34] = x457;
    out[35] = 0.0;
    out[36] = 5.8018217679508 - c2*(0.933*x537 - 0.068*m2*x522 - 0.016*x519 - a2*(x523 + x532)
        + c3*x531 + d3*x520 + s3*x536) - d2*(c2*(x519 + x520) - s2*(x461 + x518))
        - s2*(0.524*c2*dq[1] - 0.669*x521 + 0.016*x461 + 0.006*m2*x522 + c3*x536 - d3*x518
        - s3*x531);
    out[37] = 0.068*x461 - 0.006*x519 + a2*x518 - x538*x539 + x539*x540 + x542;
    out[38] = x542;
    out[39] = -x530;
    out[40] = x533;
    out[41] = x525;
    out[42] = -c2*(-0.068*x601 + 0.016*x544 + 0.539*x32 - a2*(m3*x618 + x602) + c3*x616
        + d3*(c3*x598 - x588) + s3*x625 - x538 + x540) - d2*(c2*(c3*x598 - x544 - x588) - s2*(-x599
        + x600)) - s2*(-0.14500000000000002*x132 - 0.016*x599 + 0.006*x601 + c3*x625 - d3*x600
        - s3*x616);
    out[43] = 9.496868641825 + a2*x600 + x626;
    out[44] = x626;
    out[45] = -x615;
    out[46] = x620;
    out[47] = x612;
    out[48] = -c2*(-a2*(m3*x617 + x649) + c3*x654 + d3*x647 + s3*x658) - d2*(c2*x647 - s2*x648)
        - s2*(c3*x658 - d3*x648 - s3*x654);
    out[49] = a2*x648 + x659;
    out[50] = 3.9804259903722 + x659;
    out[51] = -x653;
    out[52] = x655;
    out[53] = x612;
    out[54] = -c2*(-a2*x679 + c3*x689 + d3*x677 + s3*x693) - d2*(c2*x677 - s2*x678) - s2*(c3*x693
        - d3*x678 - s3*x689);
    out[55] = a2*x678 + x694;
    out[56] = x694;
    out[57] = 0.411645229697152 - x688;
    out[58] = x690;
    out[59] = x681;
    out[60] = -c2*(-a2*x707 + c3*x713 + d3*x705 + s3*x716) - d2*(c2*x705 - s2*x706) - s2*(c3*x716
        - d3*x706 - s3*x713);
    out[61] = a2*x706 + x717;
    out[62] = x717;
    out[63] = -x712;
    out[64] = 0.4272830209354 + x714;
    out[65] = x426;
    out[66] = -c2*(-a2*x725 + c3*x730 + d3*x723 + s3*x732) - d2*(c2*x723 - s2*x724) - s2*(c3*x732
        - d3*x724 - s3*x730);
    out[67] = a2*x724 + x733;
    out[68] = x733;
    out[69] = x729;
    out[70] = x731;
    out[71] = (539558133183.0/2500000000000.0);
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 272 (add 97, mul 165, div 0, calls 10)
 */
void puma560_kinetic_energy(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                            const double p[PUMA560_NP], double out[1])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = dq[1] + dq[2];
    const double x2 = c2*dq[0];
    const double x3 = c3*x2;
    const double x4 = dq[0]*s2;
    const double x5 = s3*x4;
    const double x6 = x3 - x5;
    const double x7 = -x6;
    const double x8 = c3*x4;
    const double x9 = s3*x2;
    const double x10 = -x8 - x9;
    const double x11 = dq[3] + x6;
    const double x12 = s4*x1;
    const double x13 = c4*x10;
    const double x14 = x12 + x13;
    const double x15 = c4*x1;
    const double x16 = s4*x10;
    const double x17 = x15 - x16;
    const double x18 = d2*x4;
    const double x19 = d2*x2;
    const double x20 = dq[4] + x17;
    const double x21 = s5*x11;
    const double x22 = c5*x14;
    const double x23 = -x21 + x22;
    const double x24 = c5*x11;
    const double x25 = s5*x14;
    const double x26 = x24 + x25;
    const double x27 = a2*dq[1] + d3*x4 + x18;
    const double x28 = -d3*x2 - x19;
    const double x29 = c3*x27 - s3*x28;
    const double x30 = c3*x28 + s3*x27;
    const double x31 = s6*x20;
    const double x32 = c6*x23;
    const double x33 = c6*x20;
    const double x34 = s6*x23;
    const double x35 = -a3*x1 - x29;
    const double x36 = a2*c2*dq[0] - a3*x7 - d4*x10;
    const double x37 = d4*x1 + x30;
    const double x38 = c4*x37 + s4*x36;
    const double x39 = c4*x36 - s4*x37;
    const double x40 = c5*x38 - s5*x35;
    const double x41 = c5*x35 + s5*x38;
    out[0] = 0.10291299543*dq[5]*dq[5] + 0.0905260637575*dq[4]*dq[4] + 2.6466231790125*dq[1]*dq[1]
        + 0.065*s2*s2*x0 + 0.262*c2*c2*x0 + 0.1011768471868*dq[3]*dq[3]
        + 0.431212815623655*dq[2]*dq[2] + 0.745381802187055*x0 + 0.5*m2*((-0.006*x4
        + 0.068*x2)*(-0.006*x4 + 0.068*x2) + (-0.006*dq[1] + 0.016*c2*dq[0] - x19)*(-0.006*dq[1]
        + 0.016*c2*dq[0] - x19) + (0.068*dq[1] - 0.016*x4 + x18)*(0.068*dq[1] - 0.016*x4 + x18))
        + 0.5*m3*((0.014*x8 + 0.014*x9 + x29)*(0.014*x8 + 0.014*x9 + x29) + (0.07*x8 + 0.07*x9
        + a2*x2)*(0.07*x8 + 0.07*x9 + a2*x2) + (-0.014*x3 + 0.014*x5 + 0.07*dq[1] + 0.07*dq[2]
        + x30)*(-0.014*x3 + 0.014*x5 + 0.07*dq[1] + 0.07*dq[2] + x30)) + 0.5*m4*(x35*x35
        + (0.019*x12 + 0.019*x13 + x39)*(0.019*x12 + 0.019*x13 + x39) + (-0.019*x15 + 0.019*x16
        + x38)*(-0.019*x15 + 0.019*x16 + x38)) + 0.5*m5*(x39*x39 + x40*x40 + x41*x41)
        + 0.5*m6*(x41*x41 + (-0.032*x31 - 0.032*x32 + c6*x39 - s6*x40)*(-0.032*x31 - 0.032*x32
        + c6*x39 - s6*x40) + (0.032*x33 - 0.032*x34 + c6*x40 + s6*x39)*(0.032*x33 - 0.032*x34
        + c6*x40 + s6*x39)) + 0.5*x1*(0.066*dq[1] + 0.066*dq[2]) + 0.5*x10*(-0.066*x8 - 0.066*x9)
        + 0.5*x11*(0.0013*dq[3] + 0.0013*x3 - 0.0013*x5) + 0.5*x14*(0.0018*x12 + 0.0018*x13)
        + 0.5*x17*(0.0018*x15 - 0.0018*x16) + 0.5*x20*(0.0004*dq[4] + 0.0004*x15 - 0.0004*x16)
        + 0.5*x23*(-0.0003*x21 + 0.0003*x22) - 0.5*x26*(-0.0003*x24 - 0.0003*x25)
        + 0.5*x7*(0.0125*dq[0]*s3*s2 - 0.0125*x3) + 0.5*(dq[5] + x26)*(4e-05*dq[5] + 4e-05*x24
        + 4e-05*x25) + 0.5*(x31 + x32)*(0.00015*x31 + 0.00015*x32) + 0.5*(x33 - x34)*(0.00015*x33
        - 0.00015*x34);
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 48 (add 13, mul 28, div 0, calls 7)
 */
void puma560_potential_energy(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                              double out[1])
{
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    const double c4 = robogen_cos(q[3]);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a2*s2;
    const double x1 = c3*c2 - s3*s2;
    const double x2 = -x1;
    const double x3 = -c3*s2 - c2*s3;
    const double x4 = a3*x3 - d4*x2 - x0;
    const double x5 = g0*x4;
    out[0] = g0*m5*x4 - m2*(0.006*c2*g0 + 0.068*g0*s2) - m3*(0.07*g0*x2 + g0*x0) - m4*(0.019*g0*x1
        - x5) - m6*(-0.032*g0*(c5*x1 + c4*s5*x3) - x5);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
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

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter PUMA560_REG_* = j (the table above)
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x84, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1498 (add 573, mul 909, div 0, calls 16)
 */
void puma560_regressor(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                       const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                       double out[PUMA560_NQ*PUMA560_NR])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = c2*ddq[0];
    const double x1 = d2*x0 + g0*s2;
    const double x2 = -c2*x1;
    const double x3 = c2*g0;
    const double x4 = -d2*ddq[0]*s2 + x3;
    const double x5 = -x4;
    const double x6 = dq[0]*dq[0];
    const double x7 = d2*x6;
    const double x8 = c2*s2;
    const double x9 = x6*x8;
    const double x10 = s2*(ddq[1] + x9);
    const double x11 = dq[1]*dq[1];
    const double x12 = c2*c2;
    const double x13 = x12*x6;
    const double x14 = -ddq[1] + x9;
    const double x15 = s2*s2;
    const double x16 = x15*x6;
    const double x17 = dq[0]*dq[1];
    const double x18 = x17*x8;
    const double x19 = ddq[0]*s2;
    const double x20 = c2*x17;
    const double x21 = -x19 - x20;
    const double x22 = -x11;
    const double x23 = dq[0]*dq[1]*s2 - x0;
    const double x24 = a2*ddq[1] + a2*x9 + d2*x19 - d3*x20 - d3*x21 - x3;
    const double x25 = dq[0]*s2;
    const double x26 = a2*dq[1] + d3*x25;
    const double x27 = -a2*x13 + d3*x23 - dq[1]*x26 - x1;
    const double x28 = c3*x27 + s3*x24;
    const double x29 = s3*x28;
    const double x30 = c3*x24 - s3*x27;
    const double x31 = c3*x30 + x29;
    const double x32 = a2*x23 + d3*x13 + x25*x26 + x7;
    const double x33 = -x32;
    const double x34 = c3*x28;
    const double x35 = -s3*x30 + x34;
    const double x36 = c2*dq[0];
    const double x37 = c3*x36 - s3*x25;
    const double x38 = c3*x25 + s3*x36;
    const double x39 = -x38;
    const double x40 = ddq[1] + ddq[2];
    const double x41 = -x37*x39 + x40;
    const double x42 = dq[1] + dq[2];
    const double x43 = x42*x42;
    const double x44 = -x37;
    const double x45 = x37*x44 - x43;
    const double x46 = c3*x41 + s3*x45;
    const double x47 = c3*x45 - s3*x41;
    const double x48 = x39*x42;
    const double x49 = c3*x23;
    const double x50 = s3*x21;
    const double x51 = dq[2]*x39;
    const double x52 = -x49 + x50 + x51;
    const double x53 = x48 + x52;
    const double x54 = -x42;
    const double x55 = -x39*x39;
    const double x56 = x42*x54 + x55;
    const double x57 = x39*x44;
    const double x58 = -x57;
    const double x59 = x40 + x58;
    const double x60 = -x59;
    const double x61 = c3*x56 + s3*x60;
    const double x62 = c3*x60 - s3*x56;
    const double x63 = c3*x21 + dq[2]*x44 + s3*x23;
    const double x64 = -x38*x42 - x52;
    const double x65 = -x42*x44 + x63;
    const double x66 = -x65;
    const double x67 = c3*x64 - s3*x66;
    const double x68 = c3*x66 + s3*x64;
    const double x69 = -x30;
    const double x70 = x44*x44;
    const double x71 = c3*x48;
    const double x72 = s3*x48;
    const double x73 = x42*x44;
    const double x74 = x63 + x73;
    const double x75 = -x53;
    const double x76 = -x55 - x70;
    const double x77 = x43 + x55;
    const double x78 = x40 + x57;
    const double x79 = -s3*x73;
    const double x80 = -x52;
    const double x81 = c3*x73;
    const double x82 = -x43 + x70;
    const double x83 = x48 + x49 - x50 - x51;
    const double x84 = -a3*x44 - d4*x39;
    const double x85 = a3*x40 + d4*x43 + x30 - x39*x84;
    const double x86 = -a3*x43 + d4*x40 + x28 + x44*x84;
    const double x87 = a3*x39*x42 - a3*x80 - d4*x63 - d4*x73 - x32;
    const double x88 = c4*x86 + s4*x87;
    const double x89 = c4*x88;
    const double x90 = c4*x87 - s4*x86;
    const double x91 = s4*x90;
    const double x92 = -x91;
    const double x93 = x89 + x92;
    const double x94 = c3*x93 - s3*x85;
    const double x95 = c3*x85 + s3*x93;
    const double x96 = s4*x88;
    const double x97 = c4*x90;
    const double x98 = x96 + x97;
    const double x99 = d4*x98;
    const double x100 = a3*x85 + d4*x93;
    const double x101 = dq[3] + x37;
    const double x102 = c4*x39 + s4*x42;
    const double x103 = x101*x102;
    const double x104 = c4*x40;
    const double x105 = dq[3]*x102;
    const double x106 = s4*x63;
    const double x107 = -x104 + x105 + x106;
    const double x108 = -x103 - x107;
    const double x109 = -x101*x101;
    const double x110 = c4*x42 - s4*x39;
    const double x111 = -x110;
    const double x112 = x109 + x110*x111;
    const double x113 = ddq[3] + x52;
    const double x114 = -x102*x111 + x113;
    const double x115 = c4*x112 - s4*x114;
    const double x116 = c3*x115 - s3*x108;
    const double x117 = c3*x108 + s3*x115;
    const double x118 = c4*x114 + s4*x112;
    const double x119 = -d4*x118 - s4*x85;
    const double x120 = -a3*x118 - x90;
    const double x121 = a3*x108 + c4*x85 + d4*x115;
    const double x122 = -x101;
    const double x123 = c4*x63 + dq[3]*x110 + s4*x40;
    const double x124 = x110*x122 - x123;
    const double x125 = x102*x102;
    const double x126 = x101*x122 - x125;
    const double x127 = x102*x110;
    const double x128 = -x127;
    const double x129 = x113 + x128;
    const double x130 = -x129;
    const double x131 = c4*x130 - s4*x126;
    const double x132 = c3*x131 - s3*x124;
    const double x133 = c3*x124 + s3*x131;
    const double x134 = c4*x126 + s4*x130;
    const double x135 = -x85;
    const double x136 = c4*x135 - d4*x134;
    const double x137 = -a3*x134 + x88;
    const double x138 = a3*x124 + d4*x131 + s4*x135;
    const double x139 = x110*x110;
    const double x140 = -x102;
    const double x141 = -x102*x140 + x139;
    const double x142 = -x101*x140 - x107;
    const double x143 = -x101*x110 + x123;
    const double x144 = -x143;
    const double x145 = c4*x142 - s4*x144;
    const double x146 = c3*x145 - s3*x141;
    const double x147 = c3*x141 + s3*x145;
    const double x148 = c4*x144 + s4*x142;
    const double x149 = a3*x148;
    const double x150 = -x90;
    const double x151 = c4*x150 - d4*x148 - x96;
    const double x152 = s4*x150;
    const double x153 = a3*x141 + d4*x145 + x152 + x89;
    const double x154 = c3*x127;
    const double x155 = s4*x103;
    const double x156 = c4*x123 - x155;
    const double x157 = s3*x127;
    const double x158 = c4*x103;
    const double x159 = s4*x123 + x158;
    const double x160 = -x125 + x139;
    const double x161 = x101*x110;
    const double x162 = x123 + x161;
    const double x163 = c4*x108 - s4*x162;
    const double x164 = c4*x162 + s4*x108;
    const double x165 = -x109 - x125;
    const double x166 = x113 + x127;
    const double x167 = c4*x166 - s4*x165;
    const double x168 = c4*x165 + s4*x166;
    const double x169 = c4*x161;
    const double x170 = -x107;
    const double x171 = -s4*x170 - x169;
    const double x172 = -s4*x161;
    const double x173 = c4*x170 + x172;
    const double x174 = x104 - x105 - x106;
    const double x175 = x103 + x174;
    const double x176 = -x175;
    const double x177 = x109 + x139;
    const double x178 = c4*x177 - s4*x129;
    const double x179 = c4*x129 + s4*x177;
    const double x180 = -x113;
    const double x181 = x155 + x169;
    const double x182 = -x158 - x172;
    const double x183 = c5*x88 - s5*x135;
    const double x184 = s5*x183;
    const double x185 = c5*x135 + s5*x88;
    const double x186 = -x185;
    const double x187 = c5*x186;
    const double x188 = x184 + x187;
    const double x189 = c5*x183;
    const double x190 = s5*x186;
    const double x191 = -x190;
    const double x192 = x189 + x191;
    const double x193 = c4*x192 + x92;
    const double x194 = c3*x193 - s3*x188;
    const double x195 = c3*x188 + s3*x193;
    const double x196 = s4*x192 + x97;
    const double x197 = d4*x196;
    const double x198 = a3*x188 + d4*x193;
    const double x199 = dq[4] + x110;
    const double x200 = -x199*x199;
    const double x201 = c5*x101 + s5*x102;
    const double x202 = -x201;
    const double x203 = x200 + x201*x202;
    const double x204 = c5*x102 - s5*x101;
    const double x205 = -ddq[4] + x107;
    const double x206 = -x201*x204 - x205;
    const double x207 = c5*x206 + s5*x203;
    const double x208 = x199*x204;
    const double x209 = c5*x113 + dq[4]*x204 + s5*x123;
    const double x210 = x208 + x209;
    const double x211 = c5*x203 - s5*x206;
    const double x212 = c4*x211 - s4*x210;
    const double x213 = c3*x212 - s3*x207;
    const double x214 = c3*x207 + s3*x212;
    const double x215 = -c5*x150;
    const double x216 = c4*x210 + s4*x211;
    const double x217 = -a3*x216 - x215;
    const double x218 = s4*x186;
    const double x219 = -c4*s5*x150 - d4*x216 - x218;
    const double x220 = c4*x186;
    const double x221 = a3*x207 + d4*x212 - s5*x152 + x220;
    const double x222 = x204*x204;
    const double x223 = -x199;
    const double x224 = x199*x223 - x222;
    const double x225 = x202*x204;
    const double x226 = x205 + x225;
    const double x227 = c5*x224 + s5*x226;
    const double x228 = c5*x123 + dq[4]*x202 - s5*x113;
    const double x229 = -x202*x223 + x228;
    const double x230 = c5*x226 - s5*x224;
    const double x231 = c4*x230 - s4*x229;
    const double x232 = c3*x231 - s3*x227;
    const double x233 = c3*x227 + s3*x231;
    const double x234 = -s5*x90;
    const double x235 = c4*x229 + s4*x230;
    const double x236 = -a3*x235 - x234;
    const double x237 = -x183;
    const double x238 = c5*c4*x90 - d4*x235 - s4*x237;
    const double x239 = a3*x227 + c5*x91 + c4*x237 + d4*x231;
    const double x240 = -x199*x202 + x228;
    const double x241 = -x240;
    const double x242 = -x204;
    const double x243 = -x199*x242 - x209;
    const double x244 = c5*x241 + s5*x243;
    const double x245 = x202*x202;
    const double x246 = -x245;
    const double x247 = x204*x242 + x246;
    const double x248 = c5*x243 - s5*x241;
    const double x249 = c4*x248 - s4*x247;
    const double x250 = c3*x249 - s3*x244;
    const double x251 = c3*x244 + s3*x249;
    const double x252 = c4*x247 + s4*x248;
    const double x253 = s5*x185;
    const double x254 = x189 + x253;
    const double x255 = -a3*x252 + x254;
    const double x256 = c5*x185;
    const double x257 = -x184 + x256;
    const double x258 = c4*x257 - d4*x252;
    const double x259 = a3*x244 + d4*x249 + s4*x257;
    const double x260 = c5*x208;
    const double x261 = s5*x228 + x260;
    const double x262 = s4*x225;
    const double x263 = s5*x208;
    const double x264 = c5*x228 - x263;
    const double x265 = c4*x264 + x262;
    const double x266 = c4*x225;
    const double x267 = s4*x264 - x266;
    const double x268 = x199*x202;
    const double x269 = x228 + x268;
    const double x270 = -x210;
    const double x271 = c5*x269 + s5*x270;
    const double x272 = x222 + x246;
    const double x273 = c5*x270 - s5*x269;
    const double x274 = c4*x273 - s4*x272;
    const double x275 = c4*x272 + s4*x273;
    const double x276 = -x200 - x222;
    const double x277 = ddq[4] + x174;
    const double x278 = x225 + x277;
    const double x279 = c5*x276 + s5*x278;
    const double x280 = c5*x278 - s5*x276;
    const double x281 = c4*x280 - s4*x240;
    const double x282 = c4*x240 + s4*x280;
    const double x283 = -s5*x268;
    const double x284 = -x209;
    const double x285 = c5*x284 + x283;
    const double x286 = c5*x268;
    const double x287 = -s5*x284 - x286;
    const double x288 = c4*x287 - x262;
    const double x289 = s4*x287 + x266;
    const double x290 = x200 + x245;
    const double x291 = -x226;
    const double x292 = c5*x291 + s5*x290;
    const double x293 = x208 - x209;
    const double x294 = c5*x290 - s5*x291;
    const double x295 = c4*x294 - s4*x293;
    const double x296 = c4*x293 + s4*x294;
    const double x297 = x260 + x283;
    const double x298 = -x297;
    const double x299 = x263 + x286;
    const double x300 = c4*x299 - s4*x277;
    const double x301 = c4*x277 + s4*x299;
    const double x302 = c6*x183 + s6*x90;
    const double x303 = c6*x302;
    const double x304 = c6*x90 - s6*x183;
    const double x305 = -s6*x304 + x303;
    const double x306 = s5*x305 + x187;
    const double x307 = s6*x302;
    const double x308 = c6*x304 + x307;
    const double x309 = c5*x305 + x191;
    const double x310 = c4*x309 - s4*x308;
    const double x311 = c3*x310 - s3*x306;
    const double x312 = c3*x306 + s3*x310;
    const double x313 = c4*x308 + s4*x309;
    const double x314 = d4*x313;
    const double x315 = a3*x306 + d4*x310;
    const double x316 = dq[5] + x201;
    const double x317 = c6*x204 + s6*x199;
    const double x318 = x316*x317;
    const double x319 = dq[5]*x317;
    const double x320 = c6*x277;
    const double x321 = s6*x228;
    const double x322 = x319 - x320 + x321;
    const double x323 = -x318 - x322;
    const double x324 = -x316*x316;
    const double x325 = c6*x199 - s6*x204;
    const double x326 = -x325;
    const double x327 = x324 + x325*x326;
    const double x328 = ddq[5] + x209;
    const double x329 = -x317*x326 + x328;
    const double x330 = c6*x327 - s6*x329;
    const double x331 = c5*x323 + s5*x330;
    const double x332 = c6*x329 + s6*x327;
    const double x333 = c5*x330 - s5*x323;
    const double x334 = c4*x333 - s4*x332;
    const double x335 = c3*x334 - s3*x331;
    const double x336 = c3*x331 + s3*x334;
    const double x337 = s6*x190;
    const double x338 = -x304;
    const double x339 = c5*x338;
    const double x340 = c4*x332 + s4*x333;
    const double x341 = -a3*x340 - x337 + x339;
    const double x342 = -s6*x187 - s5*x338;
    const double x343 = -c6*x218 + c4*x342 - d4*x340;
    const double x344 = a3*x331 + c6*x220 + d4*x334 + s4*x342;
    const double x345 = -x316;
    const double x346 = c6*x228 + dq[5]*x325 + s6*x277;
    const double x347 = x325*x345 - x346;
    const double x348 = x317*x317;
    const double x349 = x316*x345 - x348;
    const double x350 = x317*x325;
    const double x351 = -x350;
    const double x352 = x328 + x351;
    const double x353 = -x352;
    const double x354 = c6*x353 - s6*x349;
    const double x355 = c5*x347 + s5*x354;
    const double x356 = c6*x349 + s6*x353;
    const double x357 = c5*x354 - s5*x347;
    const double x358 = c4*x357 - s4*x356;
    const double x359 = c3*x358 - s3*x355;
    const double x360 = c3*x355 + s3*x358;
    const double x361 = c4*x356 + s4*x357;
    const double x362 = c6*x253 + c5*x302;
    const double x363 = -a3*x361 + x362;
    const double x364 = s6*x185;
    const double x365 = c6*x256 - s5*x302;
    const double x366 = c4*x365 - d4*x361 - s4*x364;
    const double x367 = a3*x355 + c4*x364 + d4*x358 + s4*x365;
    const double x368 = x325*x325;
    const double x369 = -x368;
    const double x370 = -x317;
    const double x371 = -x317*x370 - x369;
    const double x372 = -x316*x370 - x322;
    const double x373 = -x316*x325 + x346;
    const double x374 = -x373;
    const double x375 = c6*x372 - s6*x374;
    const double x376 = c5*x371 + s5*x375;
    const double x377 = c6*x374 + s6*x372;
    const double x378 = c5*x375 - s5*x371;
    const double x379 = c4*x378 - s4*x377;
    const double x380 = c3*x379 - s3*x376;
    const double x381 = c3*x376 + s3*x379;
    const double x382 = c6*x338 - x307;
    const double x383 = -s5*x382;
    const double x384 = c4*x377 + s4*x378;
    const double x385 = -a3*x384 - x383;
    const double x386 = s6*x338 + x303;
    const double x387 = c5*c4*x382 - d4*x384 - s4*x386;
    const double x388 = a3*x376 + c5*s4*x382 + c4*x386 + d4*x379;
    const double x389 = c5*x350;
    const double x390 = s6*x318;
    const double x391 = c6*x346 - x390;
    const double x392 = s5*x391 + x389;
    const double x393 = c6*x318;
    const double x394 = s6*x346 + x393;
    const double x395 = s5*x350;
    const double x396 = c5*x391 - x395;
    const double x397 = c4*x396 - s4*x394;
    const double x398 = c4*x394 + s4*x396;
    const double x399 = x348 + x369;
    const double x400 = -x399;
    const double x401 = x316*x325;
    const double x402 = x346 + x401;
    const double x403 = c6*x323 - s6*x402;
    const double x404 = c5*x400 + s5*x403;
    const double x405 = c6*x402 + s6*x323;
    const double x406 = c5*x403 - s5*x400;
    const double x407 = c4*x406 - s4*x405;
    const double x408 = c4*x405 + s4*x406;
    const double x409 = -x324 - x348;
    const double x410 = x328 + x350;
    const double x411 = c6*x410 - s6*x409;
    const double x412 = c5*x374 + s5*x411;
    const double x413 = c6*x409 + s6*x410;
    const double x414 = c5*x411 - s5*x374;
    const double x415 = c4*x414 - s4*x413;
    const double x416 = c4*x413 + s4*x414;
    const double x417 = c6*x401;
    const double x418 = -x322;
    const double x419 = -s6*x418 - x417;
    const double x420 = -s5*x419 + x389;
    const double x421 = -x420;
    const double x422 = -s6*x401;
    const double x423 = c6*x418 + x422;
    const double x424 = c5*x419 + x395;
    const double x425 = c4*x424 - s4*x423;
    const double x426 = c4*x423 + s4*x424;
    const double x427 = x318 - x319 + x320 - x321;
    const double x428 = -x427;
    const double x429 = x324 + x368;
    const double x430 = c6*x429 - s6*x352;
    const double x431 = c5*x428 + s5*x430;
    const double x432 = c6*x352 + s6*x429;
    const double x433 = c5*x430 - s5*x428;
    const double x434 = c4*x433 - s4*x432;
    const double x435 = c4*x432 + s4*x433;
    const double x436 = -x328;
    const double x437 = x390 + x417;
    const double x438 = c5*x436 + s5*x437;
    const double x439 = -x393 - x422;
    const double x440 = c5*x437 - s5*x436;
    const double x441 = c4*x440 - s4*x439;
    const double x442 = c4*x439 + s4*x440;
    const double x443 = puma560_sign(dq[0]);
    const double x444 = puma560_sign(dq[1]);
    const double x445 = puma560_sign(dq[2]);
    const double x446 = puma560_sign(dq[3]);
    const double x447 = puma560_sign(dq[4]);
    const double x448 = puma560_sign(dq[5]);
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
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
    out[36] = 0.0;
    out[37] = 0.0;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = 0.0;
    out[43] = 0.0;
    out[44] = 0.0;
    out[45] = 0.0;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = 0.0;
    out[49] = 0.0;
    out[50] = 0.0;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = ddq[0];
    out[55] = 0.0;
    out[56] = 0.0;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = -d2*(-s2*x5 + x2);
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = -c2*x7 - d2*(c2*(-x11 - x13) - x10);
    out[67] = x5;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = -d2*(c2*x14 - s2*(-x11 - x16)) + s2*x7;
    out[73] = x1;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = -d2*(-ddq[0]*x12 - ddq[0]*x15) - s2*x4 - x2;
    out[79] = 0.0;
    out[80] = 0.0;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = -s2*x21 + x18;
    out[85] = -x9;
    out[86] = 0.0;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = -c2*(-2.0*x20 - x19) - s2*(2.0*dq[0]*dq[1]*s2 - x0);
    out[91] = -x13 + x16;
    out[92] = 0.0;
    out[93] = 0.0;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = -c2*(-x16 - x22) - x10;
    out[97] = -x19;
    out[98] = 0.0;
    out[99] = 0.0;
    out[100] = 0.0;
    out[101] = 0.0;
    out[102] = -c2*x23 - x18;
    out[103] = x9;
    out[104] = 0.0;
    out[105] = 0.0;
    out[106] = 0.0;
    out[107] = 0.0;
    out[108] = c2*x14 - s2*(x13 + x22);
    out[109] = -x0;
    out[110] = 0.0;
    out[111] = 0.0;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = 0.0;
    out[115] = ddq[1];
    out[116] = 0.0;
    out[117] = 0.0;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = -c2*(-a2*x33 + d3*x35) - d2*(c2*x35 - s2*x31) + d3*s2*x31;
    out[121] = a2*x31;
    out[122] = 0.0;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -c2*(-a2*x53 + c3*x32 + d3*x47) - d2*(c2*x47 - s2*x46) - s2*(-d3*x46 - s3*x32);
    out[127] = a2*x46 + x30;
    out[128] = x30;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -c2*(-a2*(-x44*x54 + x63) + d3*x62 + s3*x33) - d2*(c2*x62 - s2*x61) - s2*(c3*x33
        - d3*x61);
    out[133] = a2*x61 - x28;
    out[134] = -x28;
    out[135] = 0.0;
    out[136] = 0.0;
    out[137] = 0.0;
    out[138] = -c2*(-a2*(x38*x39 - x70) + d3*x67 + s3*x69 + x34) - d2*(c2*x67 - s2*x68) - s2*(c3*x69
        - d3*x68 - x29);
    out[139] = a2*x68;
    out[140] = 0.0;
    out[141] = 0.0;
    out[142] = 0.0;
    out[143] = 0.0;
    out[144] = -c2*(s3*x63 + x71) - s2*(c3*x63 - x72);
    out[145] = x58;
    out[146] = x58;
    out[147] = 0.0;
    out[148] = 0.0;
    out[149] = 0.0;
    out[150] = -c2*(c3*x74 + s3*x75) - s2*(c3*x75 - s3*x74);
    out[151] = x76;
    out[152] = x76;
    out[153] = 0.0;
    out[154] = 0.0;
    out[155] = 0.0;
    out[156] = -c2*(c3*x77 + s3*x78) - s2*(c3*x78 - s3*x77);
    out[157] = x65;
    out[158] = x65;
    out[159] = 0.0;
    out[160] = 0.0;
    out[161] = 0.0;
    out[162] = -c2*(c3*x80 + x79) - s2*(-s3*x80 - x81);
    out[163] = x57;
    out[164] = x57;
    out[165] = 0.0;
    out[166] = 0.0;
    out[167] = 0.0;
    out[168] = -c2*(c3*x59 + s3*x82) - s2*(c3*x82 - s3*x59);
    out[169] = x83;
    out[170] = x83;
    out[171] = 0.0;
    out[172] = 0.0;
    out[173] = 0.0;
    out[174] = -c2*(-x71 - x79) - s2*(x72 + x81);
    out[175] = x40;
    out[176] = x40;
    out[177] = 0.0;
    out[178] = 0.0;
    out[179] = 0.0;
    out[180] = -c2*(-a2*x98 - a3*c3*x98 + d3*x94 - s3*x99) - d2*(c2*x94 - s2*x95) - s2*(a3*s3*x98
        - c3*x99 - d3*x95);
    out[181] = a2*x95 + x100;
    out[182] = x100;
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = -c2*(-a2*x118 + c3*x120 + d3*x116 + s3*x119) - d2*(c2*x116 - s2*x117) - s2*(c3*x119
        - d3*x117 - s3*x120);
    out[187] = a2*x117 + x121;
    out[188] = x121;
    out[189] = x90;
    out[190] = 0.0;
    out[191] = 0.0;
    out[192] = -c2*(-a2*x134 + c3*x137 + d3*x132 + s3*x136) - d2*(c2*x132 - s2*x133) - s2*(c3*x136
        - d3*x133 - s3*x137);
    out[193] = a2*x133 + x138;
    out[194] = x138;
    out[195] = -x88;
    out[196] = 0.0;
    out[197] = 0.0;
    out[198] = -c2*(-a2*x148 - c3*x149 + d3*x146 + s3*x151) - d2*(c2*x146 - s2*x147) - s2*(c3*x151
        - d3*x147 + s3*x149);
    out[199] = a2*x147 + x153;
    out[200] = x153;
    out[201] = 0.0;
    out[202] = 0.0;
    out[203] = 0.0;
    out[204] = -c2*(s3*x156 + x154) - s2*(c3*x156 - x157);
    out[205] = x159;
    out[206] = x159;
    out[207] = x128;
    out[208] = 0.0;
    out[209] = 0.0;
    out[210] = -c2*(c3*x160 + s3*x163) - s2*(c3*x163 - s3*x160);
    out[211] = x164;
    out[212] = x164;
    out[213] = -x160;
    out[214] = 0.0;
    out[215] = 0.0;
    out[216] = -c2*(c3*x144 + s3*x167) - s2*(c3*x167 - s3*x144);
    out[217] = x168;
    out[218] = x168;
    out[219] = x143;
    out[220] = 0.0;
    out[221] = 0.0;
    out[222] = -c2*(s3*x171 - x154) - s2*(c3*x171 + x157);
    out[223] = x173;
    out[224] = x173;
    out[225] = x127;
    out[226] = 0.0;
    out[227] = 0.0;
    out[228] = -c2*(c3*x176 + s3*x178) - s2*(c3*x178 - s3*x176);
    out[229] = x179;
    out[230] = x179;
    out[231] = x175;
    out[232] = 0.0;
    out[233] = 0.0;
    out[234] = -c2*(c3*x180 + s3*x181) - s2*(c3*x181 - s3*x180);
    out[235] = x182;
    out[236] = x182;
    out[237] = x113;
    out[238] = 0.0;
    out[239] = 0.0;
    out[240] = -c2*(-a2*x196 - a3*c3*x196 + d3*x194 - s3*x197) - d2*(c2*x194 - s2*x195)
        - s2*(a3*s3*x196 - c3*x197 - d3*x195);
    out[241] = a2*x195 + x198;
    out[242] = x198;
    out[243] = 0.0;
    out[244] = 0.0;
    out[245] = 0.0;
    out[246] = -c2*(-a2*x216 + c3*x217 + d3*x213 + s3*x219) - d2*(c2*x213 - s2*x214) - s2*(c3*x219
        - d3*x214 - s3*x217);
    out[247] = a2*x214 + x221;
    out[248] = x221;
    out[249] = x215;
    out[250] = x186;
    out[251] = 0.0;
    out[252] = -c2*(-a2*x235 + c3*x236 + d3*x232 + s3*x238) - d2*(c2*x232 - s2*x233) - s2*(c3*x238
        - d3*x233 - s3*x236);
    out[253] = a2*x233 + x239;
    out[254] = x239;
    out[255] = x234;
    out[256] = x237;
    out[257] = 0.0;
    out[258] = -c2*(-a2*x252 + c3*x255 + d3*x250 + s3*x258) - d2*(c2*x250 - s2*x251) - s2*(c3*x258
        - d3*x251 - s3*x255);
    out[259] = a2*x251 + x259;
    out[260] = x259;
    out[261] = -x254;
    out[262] = 0.0;
    out[263] = 0.0;
    out[264] = -c2*(c3*x261 + s3*x265) - s2*(c3*x265 - s3*x261);
    out[265] = x267;
    out[266] = x267;
    out[267] = -x261;
    out[268] = -x225;
    out[269] = 0.0;
    out[270] = -c2*(c3*x271 + s3*x274) - s2*(c3*x274 - s3*x271);
    out[271] = x275;
    out[272] = x275;
    out[273] = -x271;
    out[274] = x272;
    out[275] = 0.0;
    out[276] = -c2*(c3*x279 + s3*x281) - s2*(c3*x281 - s3*x279);
    out[277] = x282;
    out[278] = x282;
    out[279] = -x279;
    out[280] = x240;
    out[281] = 0.0;
    out[282] = -c2*(c3*x285 + s3*x288) - s2*(c3*x288 - s3*x285);
    out[283] = x289;
    out[284] = x289;
    out[285] = -x285;
    out[286] = x225;
    out[287] = 0.0;
    out[288] = -c2*(c3*x292 + s3*x295) - s2*(c3*x295 - s3*x292);
    out[289] = x296;
    out[290] = x296;
    out[291] = -x292;
    out[292] = x293;
    out[293] = 0.0;
    out[294] = -c2*(c3*x298 + s3*x300) - s2*(c3*x300 - s3*x298);
    out[295] = x301;
    out[296] = x301;
    out[297] = x297;
    out[298] = x277;
    out[299] = 0.0;
    out[300] = -c2*(-a2*x313 - a3*c3*x313 + d3*x311 - s3*x314) - d2*(c2*x311 - s2*x312)
        - s2*(a3*s3*x313 - c3*x314 - d3*x312);
    out[301] = a2*x312 + x315;
    out[302] = x315;
    out[303] = 0.0;
    out[304] = 0.0;
    out[305] = 0.0;
    out[306] = -c2*(-a2*x340 + c3*x341 + d3*x335 + s3*x343) - d2*(c2*x335 - s2*x336) - s2*(c3*x343
        - d3*x336 - s3*x341);
    out[307] = a2*x336 + x344;
    out[308] = x344;
    out[309] = x337 - x339;
    out[310] = c6*x186;
    out[311] = x304;
    out[312] = -c2*(-a2*x361 + c3*x363 + d3*x359 + s3*x366) - d2*(c2*x359 - s2*x360) - s2*(c3*x366
        - d3*x360 - s3*x363);
    out[313] = a2*x360 + x367;
    out[314] = x367;
    out[315] = -x362;
    out[316] = x364;
    out[317] = -x302;
    out[318] = -c2*(-a2*x384 + c3*x385 + d3*x380 + s3*x387) - d2*(c2*x380 - s2*x381) - s2*(c3*x387
        - d3*x381 - s3*x385);
    out[319] = a2*x381 + x388;
    out[320] = x388;
    out[321] = x383;
    out[322] = x386;
    out[323] = 0.0;
    out[324] = -c2*(c3*x392 + s3*x397) - s2*(c3*x397 - s3*x392);
    out[325] = x398;
    out[326] = x398;
    out[327] = -x392;
    out[328] = x394;
    out[329] = x351;
    out[330] = -c2*(c3*x404 + s3*x407) - s2*(c3*x407 - s3*x404);
    out[331] = x408;
    out[332] = x408;
    out[333] = -x404;
    out[334] = x405;
    out[335] = x399;
    out[336] = -c2*(c3*x412 + s3*x415) - s2*(c3*x415 - s3*x412);
    out[337] = x416;
    out[338] = x416;
    out[339] = -x412;
    out[340] = x413;
    out[341] = x373;
    out[342] = -c2*(c3*x421 + s3*x425) - s2*(c3*x425 - s3*x421);
    out[343] = x426;
    out[344] = x426;
    out[345] = x420;
    out[346] = x423;
    out[347] = x350;
    out[348] = -c2*(c3*x431 + s3*x434) - s2*(c3*x434 - s3*x431);
    out[349] = x435;
    out[350] = x435;
    out[351] = -x431;
    out[352] = x432;
    out[353] = x427;
    out[354] = -c2*(c3*x438 + s3*x441) - s2*(c3*x441 - s3*x438);
    out[355] = x442;
    out[356] = x442;
    out[357] = -x438;
    out[358] = x439;
    out[359] = x328;
    out[360] = ddq[0];
    out[361] = 0.0;
    out[362] = 0.0;
    out[363] = 0.0;
    out[364] = 0.0;
    out[365] = 0.0;
    out[366] = dq[0];
    out[367] = 0.0;
    out[368] = 0.0;
    out[369] = 0.0;
    out[370] = 0.0;
    out[371] = 0.0;
    out[372] = x443;
    out[373] = 0.0;
    out[374] = 0.0;
    out[375] = 0.0;
    out[376] = 0.0;
    out[377] = 0.0;
    out[378] = x443*x443;
    out[379] = 0.0;
    out[380] = 0.0;
    out[381] = 0.0;
    out[382] = 0.0;
    out[383] = 0.0;
    out[384] = 0.0;
    out[385] = ddq[1];
    out[386] = 0.0;
    out[387] = 0.0;
    out[388] = 0.0;
    out[389] = 0.0;
    out[390] = 0.0;
    out[391] = dq[1];
    out[392] = 0.0;
    out[393] = 0.0;
    out[394] = 0.0;
    out[395] = 0.0;
    out[396] = 0.0;
    out[397] = x444;
    out[398] = 0.0;
    out[399] = 0.0;
    out[400] = 0.0;
    out[401] = 0.0;
    out[402] = 0.0;
    out[403] = x444*x444;
    out[404] = 0.0;
    out[405] = 0.0;
    out[406] = 0.0;
    out[407] = 0.0;
    out[408] = 0.0;
    out[409] = 0.0;
    out[410] = ddq[2];
    out[411] = 0.0;
    out[412] = 0.0;
    out[413] = 0.0;
    out[414] = 0.0;
    out[415] = 0.0;
    out[416] = dq[2];
    out[417] = 0.0;
    out[418] = 0.0;
    out[419] = 0.0;
    out[420] = 0.0;
    out[421] = 0.0;
    out[422] = x445;
    out[423] = 0.0;
    out[424] = 0.0;
    out[425] = 0.0;
    out[426] = 0.0;
    out[427] = 0.0;
    out[428] = x445*x445;
    out[429] = 0.0;
    out[430] = 0.0;
    out[431] = 0.0;
    out[432] = 0.0;
    out[433] = 0.0;
    out[434] = 0.0;
    out[435] = ddq[3];
    out[436] = 0.0;
    out[437] = 0.0;
    out[438] = 0.0;
    out[439] = 0.0;
    out[440] = 0.0;
    out[441] = dq[3];
    out[442] = 0.0;
    out[443] = 0.0;
    out[444] = 0.0;
    out[445] = 0.0;
    out[446] = 0.0;
    out[447] = x446;
    out[448] = 0.0;
    out[449] = 0.0;
    out[450] = 0.0;
    out[451] = 0.0;
    out[452] = 0.0;
    out[453] = x446*x446;
    out[454] = 0.0;
    out[455] = 0.0;
    out[456] = 0.0;
    out[457] = 0.0;
    out[458] = 0.0;
    out[459] = 0.0;
    out[460] = ddq[4];
    out[461] = 0.0;
    out[462] = 0.0;
    out[463] = 0.0;
    out[464] = 0.0;
    out[465] = 0.0;
    out[466] = dq[4];
    out[467] = 0.0;
    out[468] = 0.0;
    out[469] = 0.0;
    out[470] = 0.0;
    out[471] = 0.0;
    out[472] = x447;
    out[473] = 0.0;
    out[474] = 0.0;
    out[475] = 0.0;
    out[476] = 0.0;
    out[477] = 0.0;
    out[478] = x447*x447;
    out[479] = 0.0;
    out[480] = 0.0;
    out[481] = 0.0;
    out[482] = 0.0;
    out[483] = 0.0;
    out[484] = 0.0;
    out[485] = ddq[5];
    out[486] = 0.0;
    out[487] = 0.0;
    out[488] = 0.0;
    out[489] = 0.0;
    out[490] = 0.0;
    out[491] = dq[5];
    out[492] = 0.0;
    out[493] = 0.0;
    out[494] = 0.0;
    out[495] = 0.0;
    out[496] = 0.0;
    out[497] = x448;
    out[498] = 0.0;
    out[499] = 0.0;
    out[500] = 0.0;
    out[501] = 0.0;
    out[502] = 0.0;
    out[503] = x448*x448;
}

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter PUMA560_BASE_* = j (the table above)
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x58, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1072 (add 408, mul 648, div 0, calls 16)
 */
void puma560_base_regressor(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                            const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                            double out[PUMA560_NQ*PUMA560_NB])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = d2*x0;
    const double x2 = c2*s2;
    const double x3 = x0*x2;
    const double x4 = s2*(ddq[1] + x3);
    const double x5 = dq[1]*dq[1];
    const double x6 = c2*c2*x0;
    const double x7 = c2*g0;
    const double x8 = -ddq[1] + x3;
    const double x9 = s2*s2*x0;
    const double x10 = c2*ddq[0];
    const double x11 = d2*x10 + g0*s2;
    const double x12 = dq[0]*dq[1];
    const double x13 = ddq[0]*s2;
    const double x14 = c2*x12;
    const double x15 = -x13 - x14;
    const double x16 = -x5;
    const double x17 = dq[0]*dq[1]*s2 - x10;
    const double x18 = dq[0]*s2;
    const double x19 = a2*dq[1] + d3*x18;
    const double x20 = a2*x17 + d3*x6 + x1 + x18*x19;
    const double x21 = c2*dq[0];
    const double x22 = c3*x21 - s3*x18;
    const double x23 = -c3*x18 - s3*x21;
    const double x24 = ddq[1] + ddq[2];
    const double x25 = -x22*x23 + x24;
    const double x26 = dq[1] + dq[2];
    const double x27 = x26*x26;
    const double x28 = -x22;
    const double x29 = x22*x28 - x27;
    const double x30 = c3*x25 + s3*x29;
    const double x31 = c3*x29 - s3*x25;
    const double x32 = x23*x26;
    const double x33 = c3*x17;
    const double x34 = s3*x15;
    const double x35 = dq[2]*x23;
    const double x36 = -x33 + x34 + x35;
    const double x37 = x32 + x36;
    const double x38 = a2*ddq[1] + a2*x3 + d2*x13 - d3*x14 - d3*x15 - x7;
    const double x39 = -a2*x6 + d3*x17 - dq[1]*x19 - x11;
    const double x40 = c3*x38 - s3*x39;
    const double x41 = -x20;
    const double x42 = -x26;
    const double x43 = -x23*x23;
    const double x44 = x26*x42 + x43;
    const double x45 = x23*x28;
    const double x46 = -x45;
    const double x47 = x24 + x46;
    const double x48 = -x47;
    const double x49 = c3*x44 + s3*x48;
    const double x50 = c3*x48 - s3*x44;
    const double x51 = c3*x15 + dq[2]*x28 + s3*x17;
    const double x52 = c3*x39 + s3*x38;
    const double x53 = c3*x32;
    const double x54 = s3*x32;
    const double x55 = x26*x28;
    const double x56 = x51 + x55;
    const double x57 = -x37;
    const double x58 = x28*x28;
    const double x59 = -x43 - x58;
    const double x60 = x27 + x43;
    const double x61 = x24 + x45;
    const double x62 = x51 - x55;
    const double x63 = -x27 + x58;
    const double x64 = x32 + x33 - x34 - x35;
    const double x65 = dq[3] + x22;
    const double x66 = c4*x23 + s4*x26;
    const double x67 = x65*x66;
    const double x68 = s4*x51;
    const double x69 = dq[3]*x66;
    const double x70 = c4*x24;
    const double x71 = x68 + x69 - x70;
    const double x72 = -x67 - x71;
    const double x73 = -x65*x65;
    const double x74 = c4*x26 - s4*x23;
    const double x75 = -x74;
    const double x76 = x73 + x74*x75;
    const double x77 = ddq[3] + x36;
    const double x78 = -x66*x75 + x77;
    const double x79 = c4*x76 - s4*x78;
    const double x80 = c3*x79 - s3*x72;
    const double x81 = c3*x72 + s3*x79;
    const double x82 = -a3*x28 - d4*x23;
    const double x83 = a3*x24 + d4*x27 - x23*x82 + x40;
    const double x84 = c4*x78 + s4*x76;
    const double x85 = -d4*x84 - s4*x83;
    const double x86 = -a3*x27 + d4*x24 + x28*x82 + x52;
    const double x87 = a3*x23*x26 + a3*x36 - d4*x51 - d4*x55 - x20;
    const double x88 = c4*x87 - s4*x86;
    const double x89 = -a3*x84 - x88;
    const double x90 = a3*x72 + c4*x83 + d4*x79;
    const double x91 = -x65;
    const double x92 = c4*x51 + dq[3]*x74 + s4*x24;
    const double x93 = x74*x91 - x92;
    const double x94 = x66*x66;
    const double x95 = x65*x91 - x94;
    const double x96 = x66*x74;
    const double x97 = -x96;
    const double x98 = x77 + x97;
    const double x99 = -x98;
    const double x100 = c4*x99 - s4*x95;
    const double x101 = c3*x100 - s3*x93;
    const double x102 = c3*x93 + s3*x100;
    const double x103 = c4*x95 + s4*x99;
    const double x104 = -x83;
    const double x105 = c4*x104 - d4*x103;
    const double x106 = c4*x86 + s4*x87;
    const double x107 = -a3*x103 + x106;
    const double x108 = a3*x93 + d4*x100 + s4*x104;
    const double x109 = s4*x67;
    const double x110 = c4*x92 - x109;
    const double x111 = c4*x67;
    const double x112 = s4*x92 + x111;
    const double x113 = x74*x74;
    const double x114 = x113 - x94;
    const double x115 = x65*x74;
    const double x116 = x115 + x92;
    const double x117 = c4*x72 - s4*x116;
    const double x118 = c4*x116 + s4*x72;
    const double x119 = -x65*x74 + x92;
    const double x120 = -x119;
    const double x121 = -x73 - x94;
    const double x122 = x77 + x96;
    const double x123 = c4*x122 - s4*x121;
    const double x124 = c4*x121 + s4*x122;
    const double x125 = -x68 - x69 + x70;
    const double x126 = x125 + x67;
    const double x127 = -x126;
    const double x128 = x113 + x73;
    const double x129 = c4*x128 - s4*x98;
    const double x130 = c4*x98 + s4*x128;
    const double x131 = -x77;
    const double x132 = c4*x115 + x109;
    const double x133 = s4*x65*x74 - x111;
    const double x134 = dq[4] + x74;
    const double x135 = -x134*x134;
    const double x136 = c5*x65 + s5*x66;
    const double x137 = -x136;
    const double x138 = x135 + x136*x137;
    const double x139 = c5*x66 - s5*x65;
    const double x140 = -ddq[4] + x71;
    const double x141 = -x136*x139 - x140;
    const double x142 = c5*x141 + s5*x138;
    const double x143 = x134*x139;
    const double x144 = c5*x77 + dq[4]*x139 + s5*x92;
    const double x145 = x143 + x144;
    const double x146 = c5*x138 - s5*x141;
    const double x147 = c4*x146 - s4*x145;
    const double x148 = c3*x147 - s3*x142;
    const double x149 = c3*x142 + s3*x147;
    const double x150 = -x88;
    const double x151 = -c5*x150;
    const double x152 = c4*x145 + s4*x146;
    const double x153 = -a3*x152 - x151;
    const double x154 = s5*x150;
    const double x155 = c5*x104 + s5*x106;
    const double x156 = -x155;
    const double x157 = s4*x156;
    const double x158 = -c4*x154 - d4*x152 - x157;
    const double x159 = c4*x156;
    const double x160 = a3*x142 + d4*x147 - s4*x154 + x159;
    const double x161 = x139*x139;
    const double x162 = -x134;
    const double x163 = x134*x162 - x161;
    const double x164 = x137*x139;
    const double x165 = x140 + x164;
    const double x166 = c5*x163 + s5*x165;
    const double x167 = c5*x92 + dq[4]*x137 - s5*x77;
    const double x168 = -x137*x162 + x167;
    const double x169 = c5*x165 - s5*x163;
    const double x170 = c4*x169 - s4*x168;
    const double x171 = c3*x170 - s3*x166;
    const double x172 = c3*x166 + s3*x170;
    const double x173 = -s5*x88;
    const double x174 = c4*x168 + s4*x169;
    const double x175 = -a3*x174 - x173;
    const double x176 = c5*x106 - s5*x104;
    const double x177 = -x176;
    const double x178 = c5*c4*x88 - d4*x174 - s4*x177;
    const double x179 = a3*x166 + c5*s4*x88 + c4*x177 + d4*x170;
    const double x180 = c5*x143;
    const double x181 = s5*x167 + x180;
    const double x182 = s5*x143;
    const double x183 = c5*x167 - x182;
    const double x184 = c4*x183 + s4*x164;
    const double x185 = -c4*x164 + s4*x183;
    const double x186 = x134*x137;
    const double x187 = x167 + x186;
    const double x188 = -x145;
    const double x189 = c5*x187 + s5*x188;
    const double x190 = x137*x137;
    const double x191 = x161 - x190;
    const double x192 = c5*x188 - s5*x187;
    const double x193 = c4*x192 - s4*x191;
    const double x194 = c4*x191 + s4*x192;
    const double x195 = -x135 - x161;
    const double x196 = ddq[4] + x125;
    const double x197 = x164 + x196;
    const double x198 = c5*x195 + s5*x197;
    const double x199 = x167 - x186;
    const double x200 = c5*x197 - s5*x195;
    const double x201 = c4*x200 - s4*x199;
    const double x202 = c4*x199 + s4*x200;
    const double x203 = x135 + x190;
    const double x204 = -x165;
    const double x205 = c5*x204 + s5*x203;
    const double x206 = x143 - x144;
    const double x207 = c5*x203 - s5*x204;
    const double x208 = c4*x207 - s4*x206;
    const double x209 = c4*x206 + s4*x207;
    const double x210 = -s5*x134*x137 + x180;
    const double x211 = -x210;
    const double x212 = c5*x186 + x182;
    const double x213 = c4*x212 - s4*x196;
    const double x214 = c4*x196 + s4*x212;
    const double x215 = c6*x139 + s6*x134;
    const double x216 = dq[5]*x215;
    const double x217 = c6*x196;
    const double x218 = dq[5] + x136;
    const double x219 = x215*x218;
    const double x220 = s6*x167;
    const double x221 = -x216 + x217 - x219 - x220;
    const double x222 = -x218*x218;
    const double x223 = c6*x134 - s6*x139;
    const double x224 = -x223;
    const double x225 = x222 + x223*x224;
    const double x226 = ddq[5] + x144;
    const double x227 = -x215*x224 + x226;
    const double x228 = c6*x225 - s6*x227;
    const double x229 = c5*x221 + s5*x228;
    const double x230 = c6*x227 + s6*x225;
    const double x231 = c5*x228 - s5*x221;
    const double x232 = c4*x231 - s4*x230;
    const double x233 = c3*x232 - s3*x229;
    const double x234 = c3*x229 + s3*x232;
    const double x235 = s6*x156;
    const double x236 = s5*x235;
    const double x237 = c6*x88 - s6*x176;
    const double x238 = -x237;
    const double x239 = c5*x238;
    const double x240 = c4*x230 + s4*x231;
    const double x241 = -a3*x240 - x236 + x239;
    const double x242 = -c5*x235 - s5*x238;
    const double x243 = -c6*x157 + c4*x242 - d4*x240;
    const double x244 = a3*x229 + c6*x159 + d4*x232 + s4*x242;
    const double x245 = -x218;
    const double x246 = c6*x167 + dq[5]*x223 + s6*x196;
    const double x247 = x223*x245 - x246;
    const double x248 = x215*x215;
    const double x249 = x218*x245 - x248;
    const double x250 = x215*x223;
    const double x251 = -x250;
    const double x252 = x226 + x251;
    const double x253 = -x252;
    const double x254 = c6*x253 - s6*x249;
    const double x255 = c5*x247 + s5*x254;
    const double x256 = c6*x249 + s6*x253;
    const double x257 = c5*x254 - s5*x247;
    const double x258 = c4*x257 - s4*x256;
    const double x259 = c3*x258 - s3*x255;
    const double x260 = c3*x255 + s3*x258;
    const double x261 = c4*x256 + s4*x257;
    const double x262 = c6*x155;
    const double x263 = c6*x176 + s6*x88;
    const double x264 = c5*x263 + s5*x262;
    const double x265 = -a3*x261 + x264;
    const double x266 = s6*x155;
    const double x267 = c5*x262 - s5*x263;
    const double x268 = c4*x267 - d4*x261 - s4*x266;
    const double x269 = a3*x255 + c4*x266 + d4*x258 + s4*x267;
    const double x270 = s6*x219;
    const double x271 = c6*x246 - x270;
    const double x272 = c5*x250 + s5*x271;
    const double x273 = c6*x219;
    const double x274 = s6*x246 + x273;
    const double x275 = c5*x271 - s5*x250;
    const double x276 = c4*x275 - s4*x274;
    const double x277 = c4*x274 + s4*x275;
    const double x278 = x223*x223;
    const double x279 = x248 - x278;
    const double x280 = -x279;
    const double x281 = x218*x223;
    const double x282 = x246 + x281;
    const double x283 = c6*x221 - s6*x282;
    const double x284 = c5*x280 + s5*x283;
    const double x285 = c6*x282 + s6*x221;
    const double x286 = c5*x283 - s5*x280;
    const double x287 = c4*x286 - s4*x285;
    const double x288 = c4*x285 + s4*x286;
    const double x289 = -x222 - x248;
    const double x290 = x226 + x250;
    const double x291 = c6*x290 - s6*x289;
    const double x292 = -x218*x223 + x246;
    const double x293 = -x292;
    const double x294 = c5*x293 + s5*x291;
    const double x295 = c6*x289 + s6*x290;
    const double x296 = c5*x291 - s5*x293;
    const double x297 = c4*x296 - s4*x295;
    const double x298 = c4*x295 + s4*x296;
    const double x299 = -x216 + x217 + x219 - x220;
    const double x300 = -x299;
    const double x301 = x222 + x278;
    const double x302 = c6*x301 - s6*x252;
    const double x303 = c5*x300 + s5*x302;
    const double x304 = c6*x252 + s6*x301;
    const double x305 = c5*x302 - s5*x300;
    const double x306 = c4*x305 - s4*x304;
    const double x307 = c4*x304 + s4*x305;
    const double x308 = -x226;
    const double x309 = c6*x281 + x270;
    const double x310 = c5*x308 + s5*x309;
    const double x311 = s6*x218*x223 - x273;
    const double x312 = c5*x309 - s5*x308;
    const double x313 = c4*x312 - s4*x311;
    const double x314 = c4*x311 + s4*x312;
    const double x315 = puma560_sign(dq[0]);
    const double x316 = puma560_sign(dq[1]);
    const double x317 = puma560_sign(dq[2]);
    const double x318 = puma560_sign(dq[3]);
    const double x319 = puma560_sign(dq[4]);
    const double x320 = puma560_sign(dq[5]);
    out[0] = ddq[0];
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -c2*x1 - d2*(c2*(-x5 - x6) - x4);
    out[7] = d2*ddq[0]*s2 - x7;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = -d2*(c2*x8 - s2*(-x5 - x9)) + s2*x1;
    out[13] = x11;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = -s2*x15 + x12*x2;
    out[19] = -x3;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
    out[24] = -c2*(-2.0*x14 - x13) - s2*(2.0*dq[0]*dq[1]*s2 - x10);
    out[25] = -x6 + x9;
    out[26] = 0.0;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = -c2*(-x16 - x9) - x4;
    out[31] = -x13;
    out[32] = 0.0;
    out[33] = 0.0;
    out[34] = 0.0;
    out[35] = 0.0;
    out[36] = c2*x8 - s2*(x16 + x6);
    out[37] = -x10;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = 0.0;
    out[43] = ddq[1];
    out[44] = 0.0;
    out[45] = 0.0;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = -c2*(-a2*x37 + c3*x20 + d3*x31) - d2*(c2*x31 - s2*x30) - s2*(-d3*x30 - s3*x20);
    out[49] = a2*x30 + x40;
    out[50] = x40;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = -c2*(-a2*(-x28*x42 + x51) + d3*x50 + s3*x41) - d2*(c2*x50 - s2*x49) - s2*(c3*x41
        - d3*x49);
    out[55] = a2*x49 - x52;
    out[56] = -x52;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = -c2*(s3*x51 + x53) - s2*(c3*x51 - x54);
    out[61] = x46;
    out[62] = x46;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = -c2*(c3*x56 + s3*x57) - s2*(c3*x57 - s3*x56);
    out[67] = x59;
    out[68] = x59;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = -c2*(c3*x60 + s3*x61) - s2*(c3*x61 - s3*x60);
    out[73] = x62;
    out[74] = x62;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = -c2*(c3*x47 + s3*x63) - s2*(c3*x63 - s3*x47);
    out[79] = x64;
    out[80] = x64;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = -c2*(s3*x26*x28 - x53) - s2*(c3*x55 + x54);
    out[85] = x24;
    out[86] = x24;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = -c2*(-a2*x84 + c3*x89 + d3*x80 + s3*x85) - d2*(c2*x80 - s2*x81) - s2*(c3*x85 - d3*x81
        - s3*x89);
    out[91] = a2*x81 + x90;
    out[92] = x90;
    out[93] = x88;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = -c2*(-a2*x103 + c3*x107 + d3*x101 + s3*x105) - d2*(c2*x101 - s2*x102) - s2*(c3*x105
        - d3*x102 - s3*x107);
    out[97] = a2*x102 + x108;
    out[98] = x108;
    out[99] = -x106;
    out[100] = 0.0;
    out[101] = 0.0;
    out[102] = -c2*(c3*x96 + s3*x110) - s2*(c3*x110 - s3*x96);
    out[103] = x112;
    out[104] = x112;
    out[105] = x97;
    out[106] = 0.0;
    out[107] = 0.0;
    out[108] = -c2*(c3*x114 + s3*x117) - s2*(c3*x117 - s3*x114);
    out[109] = x118;
    out[110] = x118;
    out[111] = -x114;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = -c2*(c3*x120 + s3*x123) - s2*(c3*x123 - s3*x120);
    out[115] = x124;
    out[116] = x124;
    out[117] = x119;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = -c2*(c3*x127 + s3*x129) - s2*(c3*x129 - s3*x127);
    out[121] = x130;
    out[122] = x130;
    out[123] = x126;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -c2*(c3*x131 + s3*x132) - s2*(c3*x132 - s3*x131);
    out[127] = x133;
    out[128] = x133;
    out[129] = x77;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -c2*(-a2*x152 + c3*x153 + d3*x148 + s3*x158) - d2*(c2*x148 - s2*x149) - s2*(c3*x158
        - d3*x149 - s3*x153);
    out[133] = a2*x149 + x160;
    out[134] = x160;
    out[135] = x151;
    out[136] = x156;
    out[137] = 0.0;
    out[138] = -c2*(-a2*x174 + c3*x175 + d3*x171 + s3*x178) - d2*(c2*x171 - s2*x172) - s2*(c3*x178
        - d3*x172 - s3*x175);
    out[139] = a2*x172 + x179;
    out[140] = x179;
    out[141] = x173;
    out[142] = x177;
    out[143] = 0.0;
    out[144] = -c2*(c3*x181 + s3*x184) - s2*(c3*x184 - s3*x181);
    out[145] = x185;
    out[146] = x185;
    out[147] = -x181;
    out[148] = -x164;
    out[149] = 0.0;
    out[150] = -c2*(c3*x189 + s3*x193) - s2*(c3*x193 - s3*x189);
    out[151] = x194;
    out[152] = x194;
    out[153] = -x189;
    out[154] = x191;
    out[155] = 0.0;
    out[156] = -c2*(c3*x198 + s3*x201) - s2*(c3*x201 - s3*x198);
    out[157] = x202;
    out[158] = x202;
    out[159] = -x198;
    out[160] = x199;
    out[161] = 0.0;
    out[162] = -c2*(c3*x205 + s3*x208) - s2*(c3*x208 - s3*x205);
    out[163] = x209;
    out[164] = x209;
    out[165] = -x205;
    out[166] = x206;
    out[167] = 0.0;
    out[168] = -c2*(c3*x211 + s3*x213) - s2*(c3*x213 - s3*x211);
    out[169] = x214;
    out[170] = x214;
    out[171] = x210;
    out[172] = x196;
    out[173] = 0.0;
    out[174] = -c2*(-a2*x240 + c3*x241 + d3*x233 + s3*x243) - d2*(c2*x233 - s2*x234) - s2*(c3*x243
        - d3*x234 - s3*x241);
    out[175] = a2*x234 + x244;
    out[176] = x244;
    out[177] = x236 - x239;
    out[178] = c6*x156;
    out[179] = x237;
    out[180] = -c2*(-a2*x261 + c3*x265 + d3*x259 + s3*x268) - d2*(c2*x259 - s2*x260) - s2*(c3*x268
        - d3*x260 - s3*x265);
    out[181] = a2*x260 + x269;
    out[182] = x269;
    out[183] = -x264;
    out[184] = x266;
    out[185] = -x263;
    out[186] = -c2*(c3*x272 + s3*x276) - s2*(c3*x276 - s3*x272);
    out[187] = x277;
    out[188] = x277;
    out[189] = -x272;
    out[190] = x274;
    out[191] = x251;
    out[192] = -c2*(c3*x284 + s3*x287) - s2*(c3*x287 - s3*x284);
    out[193] = x288;
    out[194] = x288;
    out[195] = -x284;
    out[196] = x285;
    out[197] = x279;
    out[198] = -c2*(c3*x294 + s3*x297) - s2*(c3*x297 - s3*x294);
    out[199] = x298;
    out[200] = x298;
    out[201] = -x294;
    out[202] = x295;
    out[203] = x292;
    out[204] = -c2*(c3*x303 + s3*x306) - s2*(c3*x306 - s3*x303);
    out[205] = x307;
    out[206] = x307;
    out[207] = -x303;
    out[208] = x304;
    out[209] = x299;
    out[210] = -c2*(c3*x310 + s3*x313) - s2*(c3*x313 - s3*x310);
    out[211] = x314;
    out[212] = x314;
    out[213] = -x310;
    out[214] = x311;
    out[215] = x226;
    out[216] = dq[0];
    out[217] = 0.0;
    out[218] = 0.0;
    out[219] = 0.0;
    out[220] = 0.0;
    out[221] = 0.0;
    out[222] = x315;
    out[223] = 0.0;
    out[224] = 0.0;
    out[225] = 0.0;
    out[226] = 0.0;
    out[227] = 0.0;
    out[228] = x315*x315;
    out[229] = 0.0;
    out[230] = 0.0;
    out[231] = 0.0;
    out[232] = 0.0;
    out[233] = 0.0;
    out[234] = 0.0;
    out[235] = dq[1];
    out[236] = 0.0;
    out[237] = 0.0;
    out[238] = 0.0;
    out[239] = 0.0;
    out[240] = 0.0;
    out[241] = x316;
    out[242] = 0.0;
    out[243] = 0.0;
    out[244] = 0.0;
    out[245] = 0.0;
    out[246] = 0.0;
    out[247] = x316*x316;
    out[248] = 0.0;
    out[249] = 0.0;
    out[250] = 0.0;
    out[251] = 0.0;
    out[252] = 0.0;
    out[253] = 0.0;
    out[254] = ddq[2];
    out[255] = 0.0;
    out[256] = 0.0;
    out[257] = 0.0;
    out[258] = 0.0;
    out[259] = 0.0;
    out[260] = dq[2];
    out[261] = 0.0;
    out[262] = 0.0;
    out[263] = 0.0;
    out[264] = 0.0;
    out[265] = 0.0;
    out[266] = x317;
    out[267] = 0.0;
    out[268] = 0.0;
    out[269] = 0.0;
    out[270] = 0.0;
    out[271] = 0.0;
    out[272] = x317*x317;
    out[273] = 0.0;
    out[274] = 0.0;
    out[275] = 0.0;
    out[276] = 0.0;
    out[277] = 0.0;
    out[278] = 0.0;
    out[279] = ddq[3];
    out[280] = 0.0;
    out[281] = 0.0;
    out[282] = 0.0;
    out[283] = 0.0;
    out[284] = 0.0;
    out[285] = dq[3];
    out[286] = 0.0;
    out[287] = 0.0;
    out[288] = 0.0;
    out[289] = 0.0;
    out[290] = 0.0;
    out[291] = x318;
    out[292] = 0.0;
    out[293] = 0.0;
    out[294] = 0.0;
    out[295] = 0.0;
    out[296] = 0.0;
    out[297] = x318*x318;
    out[298] = 0.0;
    out[299] = 0.0;
    out[300] = 0.0;
    out[301] = 0.0;
    out[302] = 0.0;
    out[303] = 0.0;
    out[304] = ddq[4];
    out[305] = 0.0;
    out[306] = 0.0;
    out[307] = 0.0;
    out[308] = 0.0;
    out[309] = 0.0;
    out[310] = dq[4];
    out[311] = 0.0;
    out[312] = 0.0;
    out[313] = 0.0;
    out[314] = 0.0;
    out[315] = 0.0;
    out[316] = x319;
    out[317] = 0.0;
    out[318] = 0.0;
    out[319] = 0.0;
    out[320] = 0.0;
    out[321] = 0.0;
    out[322] = x319*x319;
    out[323] = 0.0;
    out[324] = 0.0;
    out[325] = 0.0;
    out[326] = 0.0;
    out[327] = 0.0;
    out[328] = 0.0;
    out[329] = ddq[5];
    out[330] = 0.0;
    out[331] = 0.0;
    out[332] = 0.0;
    out[333] = 0.0;
    out[334] = 0.0;
    out[335] = dq[5];
    out[336] = 0.0;
    out[337] = 0.0;
    out[338] = 0.0;
    out[339] = 0.0;
    out[340] = 0.0;
    out[341] = x320;
    out[342] = 0.0;
    out[343] = 0.0;
    out[344] = 0.0;
    out[345] = 0.0;
    out[346] = 0.0;
    out[347] = x320*x320;
}

void puma560_jacobian_det(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    static const int rows[PUMA560_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_NQ];
    double a[PUMA560_NTASK * PUMA560_NTASK];
    int i, j;
    puma560_jacobian(q, p, jac);
    for (j = 0; j < PUMA560_NTASK; ++j) {
        for (i = 0; i < PUMA560_NTASK; ++i) {
            a[i + PUMA560_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    out[0] = robogen_lu_det(PUMA560_NTASK, a);
}

void puma560_manipulability(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1])
{
    static const int rows[PUMA560_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_NQ];
    double gram[PUMA560_NTASK * PUMA560_NTASK];
    double w = 1.0;
    int i;
    puma560_jacobian(q, p, jac);
    robogen_row_gram(PUMA560_NTASK, rows, PUMA560_NQ, jac, 0.0, gram);
    if (robogen_cholesky(PUMA560_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < PUMA560_NTASK; ++i) {
        w *= gram[i + PUMA560_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, tip to base
 * (13 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void puma560_forward_dynamics_unchecked(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                                               const double tau[PUMA560_NQ], const double p[PUMA560_NP],
                                               double out[PUMA560_NQ], double pivots[PUMA560_NQ])
{
    const double d2 = p[PUMA560_P_D2];
    const double d3 = p[PUMA560_P_D3];
    const double a2 = p[PUMA560_P_A2];
    const double a3 = p[PUMA560_P_A3];
    const double d4 = p[PUMA560_P_D4];
    const double m2 = p[PUMA560_P_M2];
    const double m3 = p[PUMA560_P_M3];
    const double m4 = p[PUMA560_P_M4];
    const double m5 = p[PUMA560_P_M5];
    const double m6 = p[PUMA560_P_M6];
    const double g0 = p[PUMA560_P_G0];
    double s6, c6;
    robogen_sincos(q[5], &s6, &c6);
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = m4 + m5 + m6;
    const double x1 = m3 + x0;
    const double x2 = -0.016*m2;
    const double x3 = d3*x1;
    const double x4 = 0.014*m3;
    const double x5 = 0.032*m6;
    const double x6 = s5*s4;
    const double x7 = x5*x6;
    const double x8 = x4 + x7;
    const double x9 = d3*d3;
    const double x10 = 2.0*d3*x8;
    const double x14 = a3*a3;
    const double x15 = s5*x5;
    const double x16 = c4*x15;
    const double x17 = a3*x16;
    const double x18 = 2.0*x17;
    const double x19 = c5*c5;
    const double x21 = s5*s5;
    const double x22 = 0.00015 + 0.001024*m6;
    const double x23 = c6*c6*x22 + s6*s6*x22;
    const double x24 = 0.0003 + x23;
    const double x25 = 0.0013 + 0.00033999999999999997*x19 + x21*x24;
    const double x26 = 0.0125 + 0.00019600000000000002*m3 + x0*x14 + x18 + x25;
    const double x27 = -0.019*m4;
    const double x28 = c5*x5;
    const double x29 = x27 + x28;
    const double x30 = -x29;
    const double x31 = a3*x0;
    const double x32 = c5*s5;
    const double x33 = 0.00033999999999999997*x32 - x24*x32;
    const double x34 = -c4*x33 + d4*x16;
    const double x35 = -a3*x30 + d4*x31 + x34;
    const double x36 = c3*x35;
    const double x37 = -s3*x26 + x36;
    const double x38 = s3*x35;
    const double x39 = c4*c4;
    const double x40 = 0.0018 + 0.000361*m4;
    const double x41 = 0.00033999999999999997*x21 + x19*x24 + x40;
    const double x42 = s4*s4;
    const double x43 = 0.0004 + x23;
    const double x44 = x40 + x43;
    const double x45 = d4*d4;
    const double x47 = 0.066 - 2.0*d4*x30;
    const double x48 = 0.005096000000000001*m3 + x0*x45 + x39*x41 + x42*x44 + x47;
    const double x49 = c3*x48 - x38;
    const double x50 = 0.006*m2;
    const double x51 = x16 + x31;
    const double x52 = s3*x51;
    const double x53 = 0.07*m3 + d4*x0 + x29;
    const double x54 = -x53;
    const double x55 = c3*x54 + x52;
    const double x56 = -0.068*x50 - a2*x55 + c3*x37 + s3*x49;
    const double x58 = a2*a2;
    const double x59 = c3*x51;
    const double x60 = -s3*x54 + x59;
    const double x61 = 2.0*a2*x60;
    const double x62 = 0.068*m2;
    const double x63 = -0.07*m3;
    const double x64 = d4*x7;
    const double x65 = -0.014*x63 - s4*x33 + x64;
    const double x66 = -a3*x7 + c4*s4*x41 - c4*s4*x44;
    const double x67 = -c3*x66 + s3*x65;
    const double x68 = -c2*(-0.006*x2 + c3*x65 - d3*x55 + s3*x66) - d2*(c2*(-x50 - x55) - s2*(a2*x1
        + x60 + x62)) - s2*(-0.068*x2 - a2*x3 - a2*x8 - d3*x60 - x67);
    const double x69 = c3*x53 - x52;
    const double x70 = s3*x53 + x59;
    const double x71 = -c2*(c3*x65 + d3*x69 + s3*x66) - d2*(c2*x69 - s2*x70) - s2*(-d3*x70 - x67);
    const double x72 = d3*x7;
    const double x73 = -x34;
    const double x74 = -x17 - x25;
    const double x75 = -c2*(-a2*x16 - c3*x72 + c3*x74 + s3*x73) - d2*(0.032*m6*s5*s4*s3*s2
        - c3*c2*x7) - s2*(c3*x73 + s3*x72 - s3*x74);
    const double x76 = c4*c3;
    const double x77 = -s3*x15 + x28*x76;
    const double x78 = c4*s3*x28 + c3*x15;
    const double x79 = s4*x28;
    const double x80 = a3*x79;
    const double x81 = -d4*x79 - s4*x43;
    const double x82 = -c2*(-a2*x79 - c3*x80 + d3*x77 + s3*x81) - d2*(c2*x77 - s2*x78) - s2*(c3*x81
        - d3*x78 + s3*x80);
    const double x83 = 4e-05*c5;
    const double x84 = -c2*(4e-05*c4*s5*s3 - c3*x83) - s2*(4e-05*s5*x76 + s3*x83);
    const double x85 = 0.004900000000000001*m3 - x0*(-x14 - x45) + x18 + x39*x44 + x41*x42 + x47;
    const double x86 = a2*x70 + x85;
    const double x87 = -s4*x33 + x64;
    const double x88 = -a2*s3*x7 - x87;
    const double x89 = a3*x15 + c4*d4*x28 + c4*x43;
    const double x90 = a2*x78 + x89;
    const double x91 = 4e-05*x6;
    const double x92 = -x87;
    const double x93 = puma560_sign(dq[0]);
    const double x94 = g0*s2;
    const double x95 = 0.068*dq[1];
    const double x96 = dq[0]*s2;
    const double x97 = -0.016*x96 + x95;
    const double x98 = c2*dq[0];
    const double x99 = -0.006*x96 + 0.068*x98;
    const double x100 = -0.016*dq[0]*dq[1]*s2 - dq[1]*x97 - x94 - x98*x99;
    const double x101 = c3*x96;
    const double x102 = s3*x98;
    const double x103 = -x101 - x102;
    const double x104 = x103*x103;
    const double x105 = -c2*g0;
    const double x106 = dq[0]*dq[0];
    const double x107 = c2*s2*x106;
    const double x108 = a2*x107 + x105;
    const double x109 = c3*x108;
    const double x110 = dq[1] + dq[2];
    const double x111 = c3*x98;
    const double x112 = s3*x96;
    const double x113 = x111 - x112;
    const double x114 = -x113;
    const double x115 = 0.014*x114 + 0.07*x110;
    const double x116 = -dq[1]*x111 + dq[1]*x112 + dq[2]*x114;
    const double x117 = c2*c2*x106;
    const double x118 = a2*dq[1];
    const double x119 = d3*x96 + x118;
    const double x120 = -a2*x117 + d3*dq[0]*dq[1]*s2 - dq[1]*x119 - x94;
    const double x121 = s3*x120;
    const double x122 = -0.014*x116 + 0.07*x104 + x109 + x110*x115 - x121;
    const double x123 = c4*x110 - s4*x103;
    const double x124 = c4*x103 + s4*x110;
    const double x125 = x110*x110;
    const double x126 = -a3*x114 - d4*x103;
    const double x127 = d4*x125 - x103*x126 + x109 - x121;
    const double x128 = -x127;
    const double x129 = c5*x128;
    const double x130 = c3*x120 + s3*x108;
    const double x131 = -a3*x125 + x114*x126 + x130;
    const double x132 = dq[1]*x101 + dq[1]*x102 - dq[2]*x103;
    const double x133 = x110*x114;
    const double x134 = d2*x106;
    const double x135 = d3*x117 + x118*x96 + x119*x96 + x134;
    const double x136 = a3*x103*x110 - a3*x132 - d4*x116 - d4*x133 - x135;
    const double x137 = c4*x131 + s4*x136;
    const double x138 = s5*x137;
    const double x139 = dq[4] + x123;
    const double x140 = dq[3] + x113;
    const double x141 = c5*x124 - s5*x140;
    const double x142 = c6*x141 + s6*x139;
    const double x143 = c6*x139 - s6*x141;
    const double x144 = m5*(-x129 - x138) - m6*(-0.032*x142*x142 - 0.032*x143*x143 + x129 + x138);
    const double x145 = c5*x137 - s5*x128;
    const double x146 = c5*x140 + s5*x124;
    const double x147 = dq[5] + x146;
    const double x148 = x142*x147;
    const double x149 = c4*x136 - s4*x131;
    const double x150 = -dq[3]*x124 - s4*x116;
    const double x151 = -x132;
    const double x152 = -x146;
    const double x153 = c4*x116 + dq[3]*x123;
    const double x154 = c5*x153 + dq[4]*x152 - s5*x151;
    const double x155 = c6*x150 - dq[5]*x142 - s6*x154;
    const double x156 = 0.032*x148 + 0.032*x155 + c6*x145 + s6*x149;
    const double x157 = c6*m6;
    const double x158 = x143*x147;
    const double x159 = c6*x154 + dq[5]*x143 + s6*x150;
    const double x160 = 0.032*x158 - 0.032*x159 + c6*x149 - s6*x145;
    const double x161 = m6*s6;
    const double x162 = m5*x145 + x156*x157 - x160*x161;
    const double x163 = c5*x144 - m4*(0.019*x123*x123 + 0.019*x124*x124 - x127) + s5*x162;
    const double x164 = m3*x122 + x163;
    const double x165 = x103*x114;
    const double x166 = 0.014*x103*x110 + 0.014*x132 - 0.07*x165 + x130;
    const double x167 = -0.019*x140;
    const double x168 = 0.019*x153 + x123*x167 + x149;
    const double x169 = m4*x168 + m5*x149 + x156*x161 + x157*x160;
    const double x170 = -0.019*x150 + x124*x167 + x137;
    const double x171 = c5*x162 + m4*x170 - s5*x144;
    const double x172 = c4*x171 - s4*x169;
    const double x173 = m3*x166 + x172;
    const double x174 = c3*x173 - s3*x164;
    const double x175 = -0.016*x98;
    const double x176 = 0.006*dq[1];
    const double x177 = -x175 - x176;
    const double x178 = dq[1]*x175 + dq[1]*x177 + x105 + x96*x99;
    const double x179 = c3*x164 + s3*x173;
    const double x180 = dq[1]*x98;
    const double x181 = c2*dq[0]*x177 - x134 - x176*x98 - x95*x96 - x96*x97;
    const double x182 = 0.0013*x151;
    const double x183 = x139*x141;
    const double x184 = c5*x151 + dq[4]*x141 + s5*x153;
    const double x185 = 4e-05*x184;
    const double x186 = -0.00010000000000000005*x183 - 0.0003*x184 - x185;
    const double x187 = c5*x186;
    const double x188 = x139*x152;
    const double x189 = 0.00010999999999999999*x148 + 0.00015*x155 + x156*x5;
    const double x190 = 4e-05*x143*x147 - 0.00015*x158 + 0.00015*x159 - x160*x5;
    const double x191 = 0.00010000000000000005*x188 + 0.0003*x154 + c6*x190 - s6*x189;
    const double x192 = s5*x191;
    const double x193 = c4*x169 + s4*x171;
    const double x194 = 0.0125*x132 - a3*x193 + x166*x4 - x182 + x187 + x192;
    const double x195 = -0.014*x104 - 0.07*x116 - x114*x115 - x135;
    const double x196 = x124*x140;
    const double x197 = 0.0004*x150 + c6*x189 + s6*x190;
    const double x198 = 0.0018*x150 + 0.0005*x196 + x170*x27 + x197;
    const double x199 = 0.0018*x153 - 0.0005*x123*x140 + c5*x191 - s5*x186 - x168*x27;
    const double x200 = 0.066*x116 + 0.053500000000000006*x133 + c4*x199 - d4*x193 - s4*x198
        - x122*x4 + x195*x63;
    const double x201 = dq[1]*x96;
    const double x202 = puma560_sign(dq[1]);
    const double x203 = -0.053500000000000006*x165 + a3*x163 + c4*x198 + d4*x172 + s4*x199
        - x166*x63;
    const double x204 = puma560_sign(dq[2]);
    const double x205 = puma560_sign(dq[3]);
    const double x206 = puma560_sign(dq[4]);
    const double x207 = puma560_sign(dq[5]);
    const double fd_m0_0 = 2.0*d2*(x2 + x3 + x8) + 1.49076360437411 - c2*(-c2*(0.524
        + 0.004880000000000001*m2 + c3*(c3*x26 + x38) + s3*(s3*x48 + x36) - x1*(-x58 - x9) + x10
        + x61) - s2*x56) + d2*d2*(m2 + x1) - s2*(-c2*x56 - s2*(0.13 + 0.000292*m2 + c3*x49 - s3*x37
        + x1*x9 + x10));
    const double fd_m1_0 = x68;
    const double fd_m2_0 = x71;
    const double fd_m3_0 = x75;
    const double fd_m4_0 = x82;
    const double fd_m5_0 = x84;
    const double fd_m1_1 = 5.293246358025 + 0.004660000000000001*m2 + x1*x58 + x61 + x85;
    const double fd_m2_1 = x86;
    const double fd_m3_1 = x88;
    const double fd_m4_1 = x90;
    const double fd_m5_1 = x91;
    const double fd_m2_2 = 0.86242563124731 + x85;
    const double fd_m3_2 = x92;
    const double fd_m4_2 = x89;
    const double fd_m5_2 = x91;
    const double fd_m3_3 = 0.2023536943736 + x25;
    const double fd_m5_3 = x83;
    const double fd_m4_4 = 0.181052127515 + x43;
    const double fd_m5_5 = 0.20586599086;
    const double fd_h0 = -1.252222*x93*x93 + 25.9836065*x93 + 5.8018217679508*dq[0] - c2*(0.933*x201
        - a2*(m3*x195 + x193) + c3*x194 + d3*x174 + s3*x200 + x100*x2 - x181*x62) - d2*(c2*(m2*x100
        + x174) - s2*(m2*x178 + x179)) - s2*(0.006*m2*x181 + 0.524*c2*dq[0]*dq[1] - 0.669*x180
        + c3*x200 - d3*x179 - s3*x194 - x178*x2);
    const double fd_h1 = 2.9649125*x202*x202 + 10.6197775*x202 + 9.496868641825*dq[1] + 0.394*x107
        + a2*x179 - x100*x50 + x178*x62 + x203;
    const double fd_h2 = 0.72503505*x204*x204 + 6.36419655*x204 + 3.9804259903722*dq[2] + x203;
    const double fd_h3 = -0.21670374*x205*x205 + 1.06831142*x205 + 0.411645229697152*dq[3] + x182
        - x187 - x192;
    const double fd_h4 = -0.18843826*x206*x206 + 0.85444524*x206 + 0.4272830209354*dq[4] + x197;
    const double fd_h5 = -0.25076322*x207*x207 + 0.55443978*x207 + 0.2158232532732*dq[5] + x185;
    const double fd_d5 = fd_m5_5;
    const double fd_r5 = 1.0/fd_d5;
    const double fd_t3_5 = fd_m5_3;
    const double fd_l3_5 = fd_t3_5*fd_r5;
    const double fd_t2_5 = fd_m5_2;
    const double fd_l2_5 = fd_t2_5*fd_r5;
    const double fd_t1_5 = fd_m5_1;
    const double fd_l1_5 = fd_t1_5*fd_r5;
    const double fd_t0_5 = fd_m5_0;
    const double fd_l0_5 = fd_t0_5*fd_r5;
    const double fd_d4 = fd_m4_4;
    const double fd_r4 = 1.0/fd_d4;
    const double fd_t2_4 = fd_m4_2;
    const double fd_l2_4 = fd_t2_4*fd_r4;
    const double fd_t1_4 = fd_m4_1;
    const double fd_l1_4 = fd_t1_4*fd_r4;
    const double fd_t0_4 = fd_m4_0;
    const double fd_l0_4 = fd_t0_4*fd_r4;
    const double fd_d3 = fd_m3_3 - fd_t3_5*fd_l3_5;
    const double fd_r3 = 1.0/fd_d3;
    const double fd_t2_3 = fd_m3_2 - fd_t2_5*fd_l3_5;
    const double fd_l2_3 = fd_t2_3*fd_r3;
    const double fd_t1_3 = fd_m3_1 - fd_t1_5*fd_l3_5;
    const double fd_l1_3 = fd_t1_3*fd_r3;
    const double fd_t0_3 = fd_m3_0 - fd_t0_5*fd_l3_5;
    const double fd_l0_3 = fd_t0_3*fd_r3;
    const double fd_d2 = fd_m2_2 - fd_t2_5*fd_l2_5 - fd_t2_4*fd_l2_4 - fd_t2_3*fd_l2_3;
    const double fd_r2 = 1.0/fd_d2;
    const double fd_t1_2 = fd_m2_1 - fd_t1_5*fd_l2_5 - fd_t1_4*fd_l2_4 - fd_t1_3*fd_l2_3;
    const double fd_l1_2 = fd_t1_2*fd_r2;
    const double fd_t0_2 = fd_m2_0 - fd_t0_5*fd_l2_5 - fd_t0_4*fd_l2_4 - fd_t0_3*fd_l2_3;
    const double fd_l0_2 = fd_t0_2*fd_r2;
    const double fd_d1 = fd_m1_1 - fd_t1_5*fd_l1_5 - fd_t1_4*fd_l1_4 - fd_t1_3*fd_l1_3
        - fd_t1_2*fd_l1_2;
    const double fd_r1 = 1.0/fd_d1;
    const double fd_t0_1 = fd_m1_0 - fd_t0_5*fd_l1_5 - fd_t0_4*fd_l1_4 - fd_t0_3*fd_l1_3
        - fd_t0_2*fd_l1_2;
    const double fd_l0_1 = fd_t0_1*fd_r1;
    const double fd_d0 = fd_m0_0 - fd_t0_5*fd_l0_5 - fd_t0_4*fd_l0_4 - fd_t0_3*fd_l0_3
        - fd_t0_2*fd_l0_2 - fd_t0_1*fd_l0_1;
    const double fd_r0 = 1.0/fd_d0;
    const double fd_y5 = tau[5] - fd_h5;
    const double fd_y4 = tau[4] - fd_h4;
    const double fd_y3 = tau[3] - fd_h3 - fd_l3_5*fd_y5;
    const double fd_y2 = tau[2] - fd_h2 - fd_l2_5*fd_y5 - fd_l2_4*fd_y4 - fd_l2_3*fd_y3;
    const double fd_y1 = tau[1] - fd_h1 - fd_l1_5*fd_y5 - fd_l1_4*fd_y4 - fd_l1_3*fd_y3
        - fd_l1_2*fd_y2;
    const double fd_y0 = tau[0] - fd_h0 - fd_l0_5*fd_y5 - fd_l0_4*fd_y4 - fd_l0_3*fd_y3
        - fd_l0_2*fd_y2 - fd_l0_1*fd_y1;
    const double fd_ddq0 = fd_y0*fd_r0;
    const double fd_ddq1 = fd_y1*fd_r1 - fd_l0_1*fd_ddq0;
    const double fd_ddq2 = fd_y2*fd_r2 - fd_l1_2*fd_ddq1 - fd_l0_2*fd_ddq0;
    const double fd_ddq3 = fd_y3*fd_r3 - fd_l2_3*fd_ddq2 - fd_l1_3*fd_ddq1 - fd_l0_3*fd_ddq0;
    const double fd_ddq4 = fd_y4*fd_r4 - fd_l2_4*fd_ddq2 - fd_l1_4*fd_ddq1 - fd_l0_4*fd_ddq0;
    const double fd_ddq5 = fd_y5*fd_r5 - fd_l3_5*fd_ddq3 - fd_l2_5*fd_ddq2 - fd_l1_5*fd_ddq1
        - fd_l0_5*fd_ddq0;
    out[0] = fd_ddq0;
    out[1] = fd_ddq1;
    out[2] = fd_ddq2;
    out[3] = fd_ddq3;
    out[4] = fd_ddq4;
    out[5] = fd_ddq5;
    pivots[0] = fd_d5;
    pivots[1] = fd_d4;
    pivots[2] = fd_d3;
    pivots[3] = fd_d2;
    pivots[4] = fd_d1;
    pivots[5] = fd_d0;
}

int puma560_forward_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double tau[PUMA560_NQ], const double p[PUMA560_NP],
                             double out[PUMA560_NQ])
{
    double pivots[PUMA560_NQ];
    int i, status = PUMA560_OK;
    if (!robogen_all_finite(PUMA560_NQ, q) || !robogen_all_finite(PUMA560_NQ, dq)
        || !robogen_all_finite(PUMA560_NQ, tau) || !robogen_all_finite(PUMA560_NP, p)) {
        status = PUMA560_BAD_INPUT;
    } else {
        puma560_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(PUMA560_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = PUMA560_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = PUMA560_NOT_FINITE;
            break;
        }
    }
    if (status != PUMA560_OK) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int puma560_forward_dynamics_derivatives(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                                         const double tau[PUMA560_NQ], const double p[PUMA560_NP],
                                         double out[3*PUMA560_NQ*PUMA560_NQ])
{
    double mass_bias[PUMA560_NQ * (PUMA560_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + PUMA560_NQ * PUMA560_NQ;
    double ddq[PUMA560_NQ];
    int i, k, status = PUMA560_OK;
    if (!robogen_all_finite(PUMA560_NQ, q) || !robogen_all_finite(PUMA560_NQ, dq)
        || !robogen_all_finite(PUMA560_NQ, tau) || !robogen_all_finite(PUMA560_NP, p)) {
        status = PUMA560_BAD_INPUT;
    } else {
        puma560_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(PUMA560_NQ * (PUMA560_NQ + 1), mass_bias)) {
            status = PUMA560_NOT_FINITE;
        } else if (robogen_cholesky(PUMA560_NQ, mass) != 0) {
            status = PUMA560_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < PUMA560_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(PUMA560_NQ, mass, ddq);
            puma560_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * PUMA560_NQ * PUMA560_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * PUMA560_NQ * PUMA560_NQ; i < 3 * PUMA560_NQ * PUMA560_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < PUMA560_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * PUMA560_NQ * PUMA560_NQ + k * (PUMA560_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * PUMA560_NQ; ++k) {
                robogen_cholesky_solve(PUMA560_NQ, mass, out + PUMA560_NQ * k);
            }
            if (!robogen_all_finite(3 * PUMA560_NQ * PUMA560_NQ, out)) {
                status = PUMA560_NOT_FINITE;
            }
        }
    }
    if (status != PUMA560_OK) {
        for (i = 0; i < 3 * PUMA560_NQ * PUMA560_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double puma560_position_error(const double target[3], const double q[PUMA560_NQ],
                                     const double p[PUMA560_NP], double e[3])
{
    double r[3];
    puma560_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int puma560_ik_numeric(const double target[3], const double q0[PUMA560_NQ],
                       const double p[PUMA560_NP], int max_iterations, double tolerance,
                       double q[PUMA560_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[PUMA560_NQ];
    double jac[6 * PUMA560_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(PUMA560_NQ, q0)
        || !robogen_all_finite(PUMA560_NP, p) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return PUMA560_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], puma560_q_lower[i], puma560_q_upper[i]);
    }
    norm = puma560_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        puma560_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, PUMA560_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < PUMA560_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, puma560_q_lower[k], puma560_q_upper[k]);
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
    if (!isfinite(norm) || !robogen_all_finite(PUMA560_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PUMA560_NOT_FINITE;
    }
    return norm <= tolerance ? PUMA560_OK : PUMA560_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double puma560_pose_error(const double target[16], double wp, double wo, const double q[PUMA560_NQ],
                                 const double p[PUMA560_NP], double e[6])
{
    double pose[16];
    int i;
    puma560_tool_pose(q, p, pose);
    for (i = 0; i < 3; ++i) {
        e[i] = wp * (target[12 + i] - pose[12 + i]);
    }
    robogen_rotation_error(target, 4, pose, 4, e + 3);
    for (i = 3; i < 6; ++i) {
        e[i] *= wo;
    }
    return robogen_norm(6, e);
}

/* A usable pose target: finite, last row [0 0 0 1], rotation block orthonormal (within 1e-9 on
 * each entry of R^T R - I) and proper (det R > 0). */
static int puma560_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int puma560_ik_pose(const double target[16], const double q0[PUMA560_NQ], const double p[PUMA560_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[PUMA560_NQ], double *residual)
{
    double e[6], e_new[6], b[PUMA560_NQ], a[PUMA560_NQ * PUMA560_NQ], cand[PUMA560_NQ];
    double jac[6 * PUMA560_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!puma560_valid_pose(target) || !robogen_all_finite(PUMA560_NQ, q0) || !robogen_all_finite(PUMA560_NP, p) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return PUMA560_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], puma560_q_lower[i], puma560_q_upper[i]);
    }
    norm = puma560_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        puma560_jacobian(q, p, jac);
        for (k = 0; k < PUMA560_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < PUMA560_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < PUMA560_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + PUMA560_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(PUMA560_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < PUMA560_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], puma560_q_lower[k], puma560_q_upper[k]);
        }
        norm_new = puma560_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PUMA560_NQ; ++k) {
                q[k] = cand[k];
            }
            for (i = 0; i < 6; ++i) {
                e[i] = e_new[i];
            }
            norm = norm_new;
            lambda = lambda * 0.3 > 1e-9 ? lambda * 0.3 : 1e-9;
        } else {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 : 1e3;
        }
    }
    *residual = norm;
    if (!isfinite(norm) || !robogen_all_finite(PUMA560_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PUMA560_NOT_FINITE;
    }
    return norm <= tolerance ? PUMA560_OK : PUMA560_NOT_CONVERGED;
}
