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
#include "robogen_numeric.h"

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

const char *const puma560_fixed_regressor_names[PUMA560_FIXED_NR] = {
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

const char *const puma560_fixed_base_regressor_names[PUMA560_FIXED_NB] = {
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

const double puma560_fixed_q_lower[PUMA560_FIXED_NQ] = { -2.7925, -3.927, -0.7854, -1.9199, -1.7453,
                                                         -4.6426 };
const double puma560_fixed_q_upper[PUMA560_FIXED_NQ] = { 2.7925, 0.7854, 3.927, 2.9671, 1.7453,
                                                         4.6426 };

static double puma560_fixed_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 101 (add 30, mul 59, div 0, calls 12)
 */
void puma560_fixed_tool_pose(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                             double out[4*4])
{
    (void)p;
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
    out[12] = -0.0203*x2 + 0.4331*x6 - 0.1501*s1 + 0.4318*c2*c1;
    out[13] = -0.0203*x9 + 0.4331*x11 + 0.1501*c1 + 0.4318*c2*s1;
    out[14] = -0.0203*x14 + 0.4331*x16 - 0.4318*s2;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 46 (add 14, mul 26, div 0, calls 6)
 */
void puma560_fixed_position(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[3])
{
    (void)p;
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
    out[0] = -0.0203*(c1*x0 - c1*x1) - 0.1501*s1 - 0.4331*(-c1*x2 - c1*x3) + 0.4318*c2*c1;
    out[1] = -0.0203*(s1*x0 - s1*x1) + 0.1501*c1 - 0.4331*(-s1*x2 - s1*x3) + 0.4318*c2*s1;
    out[2] = -0.0203*(-x2 - x3) - 0.4331*(s3*s2 - x0) - 0.4318*s2;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 94 (add 29, mul 55, div 0, calls 10)
 */
void puma560_fixed_jacobian(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[6*PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = 0.4318*c2;
    const double x1 = c3*c2;
    const double x2 = s3*s2;
    const double x3 = s1*x1 - s1*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = s1*x4 + s1*x5;
    const double x7 = -0.0203*x3 + 0.4331*x6;
    const double x8 = -0.0934*c1 + s1*x0 + x7;
    const double x9 = -0.0934*s1;
    const double x10 = c1*x1 - c1*x2;
    const double x11 = c1*x4 + c1*x5;
    const double x12 = -0.4331*x11;
    const double x13 = -s3*s2 + x1;
    const double x14 = -0.4331*x13;
    const double x15 = -x4 - x5;
    const double x16 = -0.4318*s2 - 0.0203*x15 - x14;
    const double x17 = -0.0203*x10 - x12;
    const double x18 = -s1;
    const double x19 = -0.0203*x15 - x14;
    out[0] = -0.2435*c1 - x8;
    out[1] = 0.4318*c2*c1 - 0.0203*x10 - 0.2435*s1 - x12 - x9;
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
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 63 (add 21, mul 36, div 0, calls 6)
 */
void puma560_fixed_analytic_jacobian(const double q[PUMA560_FIXED_NQ],
                                     const double p[PUMA560_FIXED_NP],
                                     double out[3*PUMA560_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 0.4318*c2;
    const double x1 = c3*s2;
    const double x2 = c2*s3;
    const double x3 = s1*x1 + s1*x2;
    const double x4 = c3*c2;
    const double x5 = s3*s2*s1 - s1*x4;
    const double x6 = -c1*s3*s2 + c1*x4;
    const double x7 = -c1*x1 - c1*x2;
    const double x8 = 0.4318*s2;
    const double x9 = -0.4331*x6;
    const double x10 = 0.4331*x5;
    const double x11 = -x3;
    const double x12 = 0.4331*(x1 + x2);
    const double x13 = s3*s2 - x4;
    out[0] = -0.4331*x3 - 0.0203*x5 - 0.1501*c1 - s1*x0;
    out[1] = 0.4318*c2*c1 - 0.4331*x7 - 0.0203*x6 - 0.1501*s1;
    out[2] = 0.0;
    out[3] = -0.0203*x7 - c1*x8 - x9;
    out[4] = -0.0203*x11 - s1*x8 - x10;
    out[5] = -0.0203*x13 - x0 - x12;
    out[6] = -0.0203*x7 - x9;
    out[7] = -0.0203*x11 - x10;
    out[8] = -0.0203*x13 - x12;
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
 *   operations: 288 (add 106, mul 172, div 0, calls 10)
 */
void puma560_fixed_jacobian_dot_dq(const double q[PUMA560_FIXED_NQ],
                                   const double dq[PUMA560_FIXED_NQ],
                                   const double p[PUMA560_FIXED_NP], double out[6])
{
    (void)p;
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
    const double x5 = -0.4331*x4;
    const double x6 = -0.0203*x2 - x5;
    const double x7 = dq[0]*s1;
    const double x8 = dq[2]*x7;
    const double x9 = 0.4318*s2;
    const double x10 = -0.0203*x2 - x5 - x9;
    const double x11 = dq[1]*x7;
    const double x12 = dq[1]*x0;
    const double x13 = dq[2]*x0;
    const double x14 = dq[1]*x1;
    const double x15 = dq[2]*x1;
    const double x16 = x12 + x13 + x14 + x15;
    const double x17 = 0.4331*x16;
    const double x18 = dq[1]*x3;
    const double x19 = dq[2]*x3;
    const double x20 = dq[1]*s3*s2 + dq[2]*s3*s2 - x18 - x19;
    const double x21 = dq[2]*(-0.0203*x20 - x17);
    const double x22 = 0.4318*c2;
    const double x23 = dq[1]*(-0.0203*x20 - dq[1]*x22 - x17);
    const double x24 = 0.2435*dq[0];
    const double x25 = -0.0934*s1;
    const double x26 = dq[1]*x9;
    const double x27 = c1*x22;
    const double x28 = c1*x0;
    const double x29 = c1*x1;
    const double x30 = dq[0]*x28 + dq[0]*x29 - dq[1]*s3*s2*s1 - dq[2]*s3*s2*s1 + s1*x18 + s1*x19;
    const double x31 = -0.4331*x30;
    const double x32 = s3*s2;
    const double x33 = c1*x32;
    const double x34 = c3*c2*c1*dq[0] - dq[0]*x33 - s1*x12 - s1*x13 - s1*x14 - s1*x15;
    const double x35 = -0.0203*x34;
    const double x36 = dq[0]*x25 - dq[0]*x27 + s1*x26 + x31 - x35;
    const double x37 = c1*dq[0];
    const double x38 = dq[2]*x37;
    const double x39 = dq[1]*x37;
    const double x40 = -0.0934*c1;
    const double x41 = c1*dq[1]*x32 + c1*dq[2]*x32 - c1*x18 - c1*x19 + x0*x7 + x1*x7;
    const double x42 = 0.4331*x41;
    const double x43 = -c1*x12 - c1*x13 - c1*x14 - c1*x15 + dq[0]*s3*s2*s1 - x3*x7;
    const double x44 = 0.0203*x43 + c1*x26 + dq[0]*x40 + x22*x7 + x42;
    const double x45 = s1*x3 - s1*x32;
    const double x46 = s1*x0 + s1*x1;
    const double x47 = 0.4331*x46 - 0.0203*x45;
    const double x48 = c1*x3 - x33;
    const double x49 = x28 + x29;
    const double x50 = 0.4331*x49 - 0.0203*x48;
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
        + dq[2]*(-c1*(-0.0203*x43 - x42) + dq[0]*s1*x50 - s1*(-x31 + x35) - x37*x47);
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
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 148 (add 46, mul 92, div 0, calls 10)
 */
void puma560_fixed_jacobian_derivatives(const double q[PUMA560_FIXED_NQ],
                                        const double p[PUMA560_FIXED_NP],
                                        double out[6*PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = 0.4318*c2;
    const double x1 = c3*c2;
    const double x2 = -c1*s3*s2 + c1*x1;
    const double x3 = c3*s2;
    const double x4 = c2*s3;
    const double x5 = c1*x3 + c1*x4;
    const double x6 = -x5;
    const double x7 = s1*x3 + s1*x4;
    const double x8 = 0.4331*x7;
    const double x9 = -s3*s2*s1 + s1*x1;
    const double x10 = -x9;
    const double x11 = -0.0934*c1 + s1*x0;
    const double x12 = 0.0203*x10 + x11 + x8;
    const double x13 = 0.4318*s2;
    const double x14 = -s3*s2 + x1;
    const double x15 = -x14;
    const double x16 = 0.4331*x15;
    const double x17 = x3 + x4;
    const double x18 = -x17;
    const double x19 = -0.0203*x18 - x13 - x16;
    const double x20 = -x7;
    const double x21 = -0.4331*x20 - 0.0203*x9;
    const double x22 = -c1;
    const double x23 = -s1;
    const double x24 = -0.0203*x18 - x16;
    const double x25 = c4*c1;
    const double x26 = -c4*s1 - s4*x2;
    const double x27 = c1*s4;
    const double x28 = c4*x2 - s4*s1;
    const double x29 = 0.4331*x10;
    const double x30 = -0.0203*x20;
    const double x31 = s1*x13 + x29 - x30;
    const double x32 = -0.4331*x2;
    const double x33 = -0.0203*x6 - c1*x13 - x32;
    const double x34 = 0.4331*x17;
    const double x35 = -0.0203*x15 - x0 - x34;
    const double x36 = -0.0203*x15 - x34;
    const double x37 = c1*x36;
    const double x38 = s1*x36;
    const double x39 = -0.0203*x6 - x32;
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
    out[0] = 0.4331*x6 + 0.0203*x2 + 0.1501*s1 - c1*x0;
    out[1] = -0.2435*c1 - x12;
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
    out[14] = -c1*x21 - c1*(-0.0203*x10 - x8);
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
 *   composite rigid body algorithm in base parameters
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 240 (add 94, mul 138, div 0, calls 8)
 */
void puma560_fixed_mass_matrix(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                               double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    (void)p;
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = -0.002880000000000001*s5;
    const double x1 = s4*x0;
    const double x2 = 2.0*x1;
    const double x3 = 0.0934*x2;
    const double x4 = c4*x0;
    const double x5 = 0.0406*x4;
    const double x6 = s5*s5;
    const double x7 = c5*c5;
    const double x8 = 0.0015999999999999999 + 0.00024215999999999994*x6 + 4e-05*x7;
    const double x9 = x5 + x8;
    const double x10 = -0.002880000000000001*c5;
    const double x11 = -0.0203*x10;
    const double x12 = 0.00020215999999999995*c5*s5;
    const double x13 = -x12;
    const double x14 = 0.4331*x4 + c4*x13;
    const double x15 = -0.010673638500000165 - x11 - x14;
    const double x16 = c3*x15;
    const double x17 = -s3*x9 + x16;
    const double x18 = s3*x15;
    const double x19 = s4*s4;
    const double x20 = 0.4331*x10;
    const double x21 = -2.0*x20;
    const double x22 = c4*c4;
    const double x23 = 0.00030000000000000035 + 0.00024215999999999994*x7 + 4e-05*x6;
    const double x24 = 0.29957502400000086 + 0.0006421600000000001*x19 + x21 + x22*x23;
    const double x25 = c3*x24 - x18;
    const double x26 = -0.8617949999999996 + x10;
    const double x27 = -0.025375000000000317 - x4;
    const double x28 = s3*x27;
    const double x29 = c3*x26 + x28;
    const double x30 = -0.007099199999999999 - 0.4318*x29 + c3*x17 + s3*x25;
    const double x31 = c3*x27;
    const double x32 = -s3*x26 + x31;
    const double x33 = 0.8636*x32;
    const double x34 = 0.4331*x1;
    const double x35 = 0.004704 + s4*x12 - x34;
    const double x36 = 0.0006421600000000001*s4;
    const double x37 = -0.0203*x0;
    const double x38 = c4*s4*x23 - c4*x36 + s4*x37;
    const double x39 = c3*x35 + s3*x38;
    const double x40 = s3*x35;
    const double x41 = -0.2435*(c2*(-0.10439999999999999 - x29) - s2*(3.795589999999999 + x32))
        - c2*(0.0934*x29 + 0.0016703999999999998 + x39) - s2*(0.0934*x32 + 0.4318*x1
        + 0.23391146599999968 + c3*x38 - x40);
    const double x42 = -x26;
    const double x43 = c3*x42 - x28;
    const double x44 = s3*x42 + x31;
    const double x45 = -0.2435*(c2*x43 - s2*x44) - c2*(-0.0934*x43 + x39) - s2*(0.0934*x44 + c3*x38
        - x40);
    const double x46 = c3*x0;
    const double x47 = s3*x0;
    const double x48 = -0.0934*s4;
    const double x49 = 5.8464000000000015e-05*c4*s5 - x8;
    const double x50 = -0.2435*(c2*s4*x46 - s4*s2*x47) - c2*(0.4318*x4 + c3*x49 + s3*x14 + x46*x48)
        - s2*(c3*x14 - s3*x49 - x47*x48);
    const double x51 = c4*x10;
    const double x52 = -0.002880000000000001*s5*s3 - c3*x51;
    const double x53 = -s3*x51 - x46;
    const double x54 = s4*x11;
    const double x55 = s4*x20 - x36;
    const double x56 = 0.4318*s4;
    const double x57 = -0.2435*(c2*x52 - s2*x53) - c2*(-0.0934*x52 + c3*x54 + s3*x55 + x10*x56)
        - s2*(0.0934*x53 + c3*x55 - s3*x54);
    const double x58 = 4e-05*c5;
    const double x59 = 4e-05*s5;
    const double x60 = -c2*(4e-05*c4*s5*s3 - c3*x58) - s2*(c4*c3*x59 + s3*x58);
    const double x61 = 0.0006421600000000001*x22 + 0.313105249 + x19*x23 + x21 + x5;
    const double x62 = 0.4318*x44 + x61;
    const double x63 = s4*x13 + x34;
    const double x64 = x47*x56 + x63;
    const double x65 = -0.0006421600000000001*c4 + c4*x20 + x37;
    const double x66 = 0.4318*x53 - x65;
    const double x67 = s4*x59;
    const double x68 = -x65;
    out[0] = -0.2435*x2 + 4.294245869374112 - c2*(-c2*(c3*(c3*x9 + x18) + s3*(s3*x24 + x16) + x3
        + x33) - s2*x30) - s2*(-c2*x30 - s2*(-1.6018612020000011 + c3*x25 - s3*x17 + x3));
    out[1] = x41;
    out[2] = x45;
    out[3] = x50;
    out[4] = x57;
    out[5] = x60;
    out[6] = x41;
    out[7] = 6.502360360024999 + x33 + x61;
    out[8] = x62;
    out[9] = x64;
    out[10] = x66;
    out[11] = x67;
    out[12] = x45;
    out[13] = x62;
    out[14] = 0.86242563124731 + x61;
    out[15] = x63;
    out[16] = x68;
    out[17] = x67;
    out[18] = x50;
    out[19] = x64;
    out[20] = x63;
    out[21] = 0.2023536943736 + x8;
    out[22] = 0.0;
    out[23] = x58;
    out[24] = x57;
    out[25] = x66;
    out[26] = x68;
    out[27] = 0.0;
    out[28] = 0.181694287515;
    out[29] = 0.0;
    out[30] = x60;
    out[31] = x67;
    out[32] = x67;
    out[33] = x58;
    out[34] = 0.0;
    out[35] = 0.20586599086;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 564 (add 221, mul 333, div 0, calls 10)
 */
void puma560_fixed_coriolis(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                            const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x6 = 17.4*(-dq[1]*x1 + dq[1]*x3 + x4*x5);
    const double x7 = dq[0]*s3;
    const double x8 = s2*x7;
    const double x9 = dq[1]*x8;
    const double x10 = dq[0]*dq[0];
    const double x11 = c2*s2*x10;
    const double x12 = 0.4318*x11;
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
    const double x27 = 0.4318*dq[1];
    const double x28 = -0.0934*x4 + x27;
    const double x29 = -0.4318*x26 - 0.0934*dq[0]*dq[1]*s2 - dq[1]*x28;
    const double x30 = s3*x29;
    const double x31 = 4.8*(0.014*c3*c2*dq[0]*dq[1] - 0.014*x18 - 0.014*x9 + x13 + x19*x21 - x24*x25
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
    const double x41 = -0.4331*x24 + 0.0203*x17;
    const double x42 = 0.4331*x40 + x13 - x24*x41 - x30;
    const double x43 = -x42;
    const double x44 = c3*x29 + s3*x12;
    const double x45 = 0.0203*x40 + x17*x41 + x44;
    const double x46 = dq[1]*x22;
    const double x47 = dq[1]*x23;
    const double x48 = -dq[2]*x24 + x46 + x47;
    const double x49 = -dq[1]*x15 + x18 + x9;
    const double x50 = 0.2435*x10;
    const double x51 = -0.0934*x26 + x27*x4 + x28*x4 + x50;
    const double x52 = -0.4331*x17*x19 - 0.4331*x49 - 0.0203*x19*x24 + 0.0203*x48 - x51;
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
    const double x68 = -0.34*x54 - 0.09*(x54 + x62*x63 - x66*x67);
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
    const double x91 = 0.09*c6;
    const double x92 = s6*x72;
    const double x93 = dq[5]*x66;
    const double x94 = c6*x87;
    const double x95 = -0.032*x92 - 0.032*x93 - 0.032*x94 + c6*x89 - s6*x69 + x67*x78;
    const double x96 = 0.09*s6;
    const double x97 = 0.34*x69 + x90*x91 - x95*x96;
    const double x98 = -0.82*(-x34*x35 + x38*x39 - x42) + c5*x68 + s5*x97;
    const double x99 = x31 + x98;
    const double x100 = 0.014*x22 + 0.014*x23;
    const double x101 = dq[2]*x24;
    const double x102 = 4.8*(-0.014*x101 + 0.014*x46 + 0.014*x47 - x100*x19 + x17*x25 + x44);
    const double x103 = 0.82*(0.019*x83 + 0.019*x84 + x35*x57 + x89);
    const double x104 = 0.34*x89 + x103 + x90*x96 + x91*x95;
    const double x105 = 0.82*(0.019*x70 + 0.019*x71 - x39*x57 + x53);
    const double x106 = c5*x97 - s5*x68 + x105;
    const double x107 = c4*x106 - s4*x104;
    const double x108 = x102 + x107;
    const double x109 = c3*x99 + s3*x108;
    const double x110 = ((2.0/125.0))*x4;
    const double x111 = 0.068*dq[1] - x110;
    const double x112 = 17.4*(-dq[1]*x110 - dq[1]*x111 - x0*x5);
    const double x113 = c3*x108 - s3*x99;
    const double x114 = 17.4*(-0.068*dq[1]*x4 + c2*dq[0]*x3 - x0*x2 - x111*x4 - x50);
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
    const double x131 = 0.00015*x73 - 0.00015*x74 - 0.00015*x88 + 0.0028799999999999997*x90
        + x125*x78 - x129*x62;
    const double x132 = 0.00015*x92 + 0.00015*x93 + 0.00015*x94 - 0.0028799999999999997*x95
        - x124*x78 + x129*x66;
    const double x133 = -0.0003*x80 + 0.0003*x82 + 0.0003*x86 + c6*x132 - s6*x131 + x119*x81
        - x128*x55;
    const double x134 = 0.0018*x36 + 0.0018*x37;
    const double x135 = 0.0018*x32 - 0.0018*x33;
    const double x136 = c5*x127 + s5*x133 + x134*x34 - x135*x38;
    const double x137 = -0.0138*x101 + 0.0138*x46 + 0.0138*x47 + 0.014*x102 + 0.0203*x116 + x115*x19
        - x118*x24 + x136;
    const double x138 = 0.0125*dq[0]*s3*s2 - 0.0125*x15;
    const double x139 = 4.8*(0.07*c3*c2*dq[0]*dq[1] - 0.07*x18 + x100*x24 - x17*x21 - x20*x8 - x51);
    const double x140 = 0.0013*dq[3] + 0.0013*x15 - 0.0013*x8;
    const double x141 = x120*x81;
    const double x142 = -0.0022*x70 - 0.0022*x71 - 0.019*x105 + c6*x131 + s6*x132 + x128*x60
        + x134*x57 - x140*x38 - x141;
    const double x143 = 0.0018*x83 + 0.0018*x84 + 0.019*x103 + c5*x133 - s5*x127 - x135*x57
        + x140*x34;
    const double x144 = -0.4331*x116 + 0.066*dq[0]*dq[1]*s3*s2 + 0.066*dq[2]*x17 - 0.014*x31
        - 0.07*x139 + c4*x143 - s4*x142 - x117*x15 + x118*x17 - x138*x19;
    const double x145 = 0.4331*x107 + 0.07*x102 - 0.0203*x98 + c4*x142 + s4*x143 - x115*x17
        + x138*x24;
    out[0] = -0.2435*(c2*(x112 + x113) - s2*(x109 + x6)) - c2*(-0.068*x114 - 0.016*x112
        + 0.933*dq[1]*x4 - 0.4318*(x116 + x139) - 0.0934*x113 + c3*x137 + s3*x144) - s2*(0.006*x114
        + 0.016*x6 - 0.145*dq[1]*x0 + 0.0934*x109 + c3*x144 - s3*x137);
    out[1] = -0.006*x112 + 0.068*x6 + 0.4318*x109 + 0.394*x11 + x145;
    out[2] = x145;
    out[3] = 0.0013*dq[2]*x24 - 0.0013*x46 - 0.0013*x47 - x136;
    out[4] = -0.0004*x70 - 0.0004*x71 + c6*x131 + s6*x132 + x128*x60 - x141;
    out[5] = 4e-05*x121 + 4e-05*x122 + 4e-05*x123 + x126;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1712 (add 651, mul 1051, div 0, calls 10)
 */
void puma560_fixed_coriolis_matrix(const double q[PUMA560_FIXED_NQ],
                                   const double dq[PUMA560_FIXED_NQ],
                                   const double p[PUMA560_FIXED_NP],
                                   double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x5 = 17.4*(-x0*x3 - x0*x4);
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
    const double x26 = 0.4318*dq[0]*x25;
    const double x27 = s3*x26;
    const double x28 = dq[0]*x6;
    const double x29 = 0.4318*s2*x28;
    const double x30 = x27 + x29;
    const double x31 = 4.8*(-0.007*x13 - x10*x24 - x18*x20 - x21*x23 + x24*x6 + x30 + x7*x9);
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
    const double x46 = 0.0203*x12 - 0.4331*x19;
    const double x47 = ((1.0/2.0))*x46;
    const double x48 = dq[0]*x10;
    const double x49 = x28 - x48;
    const double x50 = -x49;
    const double x51 = 0.0203*x50 - 0.4331*x22;
    const double x52 = ((1.0/2.0))*x51;
    const double x53 = 0.5*x19*x51 + 0.5*x22*x46 - x30;
    const double x54 = 0.4318*c2*x48 - c3*x26;
    const double x55 = x12*x52 + x47*x50 + x54;
    const double x56 = ((1.0/2.0))*dq[1];
    const double x57 = -0.5*dq[2]*x19 + x14*x56 + x16*x56;
    const double x58 = 0.5*dq[2]*x12 + x10*x56 - x56*x6;
    const double x59 = 0.4331*x8;
    const double x60 = ((1.0/2.0))*x12;
    const double x61 = 0.2435*dq[0];
    const double x62 = 0.4318*dq[1];
    const double x63 = -0.0934*dq[0];
    const double x64 = ((1.0/2.0))*s2;
    const double x65 = s2*s2;
    const double x66 = 0.5*x63*x65 + x25*x63 + x61 + x62*x64 + x64*(s2*x63 + x62);
    const double x67 = -0.01015*x19*x8 + 0.0203*x57 - 0.4331*x58 - x59*x60 - x66;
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
    const double x98 = -0.34*x69 - 0.09*(x69 + x74*x83 + x84*x87 - x90*x94 - x95*x97);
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
    const double x124 = 0.09*c6;
    const double x125 = s6*x102;
    const double x126 = dq[5]*x96;
    const double x127 = c6*x120;
    const double x128 = -0.032*x125 - 0.032*x127 - 0.016*x126 + 0.5*x107*x90 + 0.5*x111*x95
        + c6*x122 - s6*x99;
    const double x129 = 0.09*s6;
    const double x130 = 0.34*x99 + x123*x124 - x128*x129;
    const double x131 = -0.82*(x19*x52 + x22*x47 - x27 - x29 + x34*x36 - x39*x41 + x42*x43
        + x44*x45) + c5*x98 + s5*x130;
    const double x132 = x131 + x31;
    const double x133 = ((1.0/2.0))*x50;
    const double x134 = dq[2]*x19;
    const double x135 = 0.014*x14 + 0.014*x16;
    const double x136 = 4.8*(-0.007*x134 + x133*x21 - x135*x9 + x14*x24 + x16*x24 + x18*x60 + x54);
    const double x137 = ((1.0/2.0))*x11;
    const double x138 = 0.82*(0.019*x117 - dq[3]*x41 + x122 + x137*x44 + x41*x77);
    const double x139 = 0.34*x122 + x123*x129 + x124*x128 + x138;
    const double x140 = 0.82*(0.019*x101 + dq[3]*x36 - x137*x42 - x36*x77 + x68);
    const double x141 = c5*x130 - s5*x98 + x140;
    const double x142 = c4*x141 - s4*x139;
    const double x143 = x136 + x142;
    const double x144 = c3*x143 - s3*x132;
    const double x145 = 17.4*(x3*x64 + x4*x64);
    const double x146 = c3*x132 + s3*x143;
    const double x147 = c2*dq[1];
    const double x148 = dq[1]*s2;
    const double x149 = ((3.0/500.0))*dq[1];
    const double x150 = ((2.0/125.0))*dq[0];
    const double x151 = 17.4*(-0.034*x148 - 0.003*x147 + 0.008*dq[0]*x25 + 0.008*dq[0]*x65
        + 0.5*c2*(c2*x150 - x149) - x61 - x64*(0.068*dq[1] - s2*x150));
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
    const double x176 = -7.5e-05*x103 + 0.00015*c6*x102 - 0.00015*x121 + 0.0028799999999999997*x123
        + x108*x165 + x112*x166 - x173*x87 - x174*x83;
    const double x177 = 7.5e-05*x126 + 0.00015*x125 + 0.00015*x127 - 0.0028799999999999997*x128
        - x107*x163 - x111*x164 + x173*x97 + x174*x94;
    const double x178 = -0.0002*x170*x40 - 0.0003*x114 + 0.0003*x119 + 0.00015*x116 - 0.5*x169*x75
        + c6*x177 - s6*x176 + x115*x156 + x172*x40;
    const double x179 = 0.0018*x37 - 0.0018*x38;
    const double x180 = 0.0018*x32 + 0.0018*x33;
    const double x181 = ((9.0/10000.0))*x40;
    const double x182 = 0.0009*x35*x39 + c5*x168 + s5*x178 - x179*x43 - x180*x45 + x181*x34;
    const double x183 = 0.014*x136 - 0.0069*x134 + 0.0203*x153 - 0.5*x154*x19 + x14*x155 + x152*x9
        + x155*x16 + x182;
    const double x184 = 0.0125*s3*s2 - 0.0125*x6;
    const double x185 = 0.07*dq[1] + 0.07*dq[2];
    const double x186 = 4.8*(0.035*c3*c2*dq[1] - 0.035*dq[1]*x10 - 0.035*x13 + 0.5*x135*x22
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
        + 0.033*dq[2]*x12 - 0.4331*x153 + 0.5*x12*x154 + c4*x193 - s4*x192 - x184*x9;
    const double x195 = dq[0]*s2;
    const double x196 = 0.07*x136 - 0.0203*x131 + 0.4331*x142 + c4*x192 + s4*x193 - x133*x152
        + x184*x23 + x20*(0.0125*dq[0]*s3*s2 - 0.0125*x28) - x60*(-0.066*x15 - 0.066*x17);
    const double x197 = ((13.0/20000.0))*dq[1];
    const double x198 = s3*x62;
    const double x199 = 4.8*(x185 + x198);
    const double x200 = ((1.0/2.0))*c4;
    const double x201 = x200*x44;
    const double x202 = x198 + x59;
    const double x203 = -x202;
    const double x204 = c3*x62;
    const double x205 = 0.0203*x8 - x204;
    const double x206 = 0.4318*x195;
    const double x207 = 0.5*x15 + 0.5*x17;
    const double x208 = 0.5*dq[0]*s3*s2 - 0.5*x28;
    const double x209 = 0.01015*x22 - 0.0203*x207 + 0.4331*x133 + 0.4331*x208;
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
    const double x226 = -0.34*x212 - 0.09*(x212 + x216*x83 + x218*x84 - x223 - x225);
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
    const double x246 = 0.032*x244 + 0.032*x245 + 0.016*x243 - 0.5*s5*s4*x95 - 0.5*x107*x224;
    const double x247 = c6*x228 - s6*x227 - x246;
    const double x248 = 0.34*x227 + x124*x242 - x129*x247;
    const double x249 = -0.82*(0.0095*c4*x39 + 0.0095*s4*x34 + 0.5*s4*x42 - x201 - x202) + c5*x226
        + s5*x248;
    const double x250 = x199 + x249;
    const double x251 = s3*x250;
    const double x252 = 4.8*x204;
    const double x253 = ((19.0/2000.0))*c4;
    const double x254 = 0.019*x236 + dq[3]*x253 - x253*x77;
    const double x255 = 0.82*(x228 + x254);
    const double x256 = 0.34*x228 + x124*x247 + x129*x242 + x255;
    const double x257 = s4*x256;
    const double x258 = ((19.0/2000.0))*s4;
    const double x259 = 0.019*x229 + dq[3]*x258 - x258*x77;
    const double x260 = 0.82*(x211 + x259);
    const double x261 = c5*x248 - s5*x226 + x260;
    const double x262 = c4*x261 - x252 - x257;
    const double x263 = c3*x250 + s3*x262;
    const double x264 = c2*dq[0];
    const double x265 = 17.4*dq[1];
    const double x266 = -0.068*x195 - 0.006*x264;
    const double x267 = c4*x256 + s4*x261;
    const double x268 = 0.00015*x213 + 0.00015*x215;
    const double x269 = s5*s4;
    const double x270 = ((1.0/50000.0))*x269;
    const double x271 = -7.5e-05*x231 + 0.00015*c6*x230 - 0.00015*x239 + x108*x268 + x166*x240
        - x173*x218 - x270*x82;
    const double x272 = 0.0028799999999999997*x242 + x271;
    const double x273 = 0.00015*x219 - 0.00015*x220;
    const double x274 = 7.5e-05*x243 + 0.00015*x244 + 0.00015*x245 - x108*x273 - x164*x269
        + x173*x222 + x270*x93;
    const double x275 = -0.0028799999999999997*x247 + x274;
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
    const double x288 = -0.014*x252 + 0.0203*x267 + x286 + x287;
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
    const double x298 = 4.8*(0.07*c3*c2*dq[0] - x206 - x297);
    const double x299 = -0.05975*dq[0]*s3*s2 + 0.05975*x28;
    const double x300 = -0.014*x199 - 0.07*x298 - 0.4331*x267 + c4*x296 - s4*x294 - x299;
    const double x301 = -0.07*x252 - 0.0203*x249 + 0.4331*(c4*x261 - x257) + c4*x294 + s4*x296;
    const double x302 = 0.00065*x15 + 0.00065*x17;
    const double x303 = -0.0002*x289 - 0.0004*x229 + x162*x269 + x172*x214 - x291 - x292;
    const double x304 = 4e-05*x279 + 4e-05*x280 + 2e-05*x281 + x282;
    const double x305 = 4.8*x185;
    const double x306 = -0.0203*x37;
    const double x307 = -x209;
    const double x308 = s4*x307 - x306;
    const double x309 = c5*x59 - s5*x308;
    const double x310 = 0.34*x309 - 0.09*(0.5*x216*x82 + 0.5*x217*x84 - x223 - x225 - x309);
    const double x311 = c5*x308 + s5*x59;
    const double x312 = -0.0203*x32 + c4*x307;
    const double x313 = c6*x311 + s6*x312 - x241;
    const double x314 = c6*x312 - s6*x311 - x246;
    const double x315 = 0.34*x311 + x124*x313 - x129*x314;
    const double x316 = -0.82*(-x201 + x232*x42 + x253*x39 + x258*x34 - x59) + c5*x310 + s5*x315;
    const double x317 = x305 + x316;
    const double x318 = 0.82*(x254 + x312);
    const double x319 = 0.34*x312 + x124*x314 + x129*x313 + x318;
    const double x320 = 0.82*(s4*x307 + x259 - x306);
    const double x321 = c5*x315 - s5*x310 + x320;
    const double x322 = c4*x321 - s4*x319;
    const double x323 = c3*x322 - s3*x317;
    const double x324 = c3*x317 + s3*x322;
    const double x325 = c4*x319 + s4*x321;
    const double x326 = 0.0028799999999999997*x313 + x271;
    const double x327 = -0.0028799999999999997*x314 + x274;
    const double x328 = c6*x327 - s6*x326 - x277;
    const double x329 = s5*x328 + x285;
    const double x330 = 0.0203*x325 + x287 + x329;
    const double x331 = -0.019*x320 + c6*x326 + s6*x327 - x293;
    const double x332 = 0.019*x318 + c5*x328 + x295;
    const double x333 = 4.8*(0.07*x28 - x297);
    const double x334 = -0.014*x305 - 0.07*x333 - 0.4331*x325 + c4*x332 - s4*x331 - x299;
    const double x335 = -0.0203*x316 + 0.4331*x322 + c4*x331 + s4*x332;
    const double x336 = ((2.0/125.0))*s6;
    const double x337 = s5*x93;
    const double x338 = ((1.0/2.0))*c6;
    const double x339 = ((1.0/2.0))*s6;
    const double x340 = s5*x339;
    const double x341 = 0.09*(0.016*c6*s5*x82 - s5*x338*x84 - x336*x337 - x340*x95);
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
    const double x352 = -0.032*x350 - 0.032*x351 + 0.016*s6*s5*x107 + 0.5*c5*x95 - s5*x349;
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
    const double x370 = 0.00015*x350 + 0.00015*x351 - 0.0028799999999999997*x352 - c5*x164
        - s5*x107*x363 + s5*x367 + s5*x368 + x369*x93;
    const double x371 = dq[5]*x362;
    const double x372 = x107*x362;
    const double x373 = x173*x338;
    const double x374 = 0.00015*c6*x342 - 0.00015*x346 + 0.0028799999999999997*x348 + s5*x371
        - s5*x372 + s5*x373 + x166*x343 - x369*x82;
    const double x375 = 0.0003*c5*x344 + c6*x370 - c5*x156 + c5*x361 - dq[4]*x366 - s6*x374;
    const double x376 = c5*x365 + s5*x375;
    const double x377 = 0.0203*x360 + x376;
    const double x378 = c6*x374 + c5*x162 + s6*x370 - s5*x172 + s5*x290 - x366*x80;
    const double x379 = -0.00085*x32 - 0.00085*x33 + x378;
    const double x380 = 0.00065*x37 - 0.00065*x38 + c5*x375 - s5*x365;
    const double x381 = -0.4331*x360 + c4*x380 - s4*x379;
    const double x382 = -0.0203*x354 + 0.4331*x357 + c4*x379 + s4*x380;
    const double x383 = -0.5*x104 - 0.5*x105;
    const double x384 = s6*x383;
    const double x385 = -0.032*x384 + 0.016*s6*x107 - x349;
    const double x386 = c6*x383;
    const double x387 = -0.032*x386 + 0.016*c6*x107 - dq[5]*x347;
    const double x388 = x124*x385 - x129*x387;
    const double x389 = 0.09*(0.5*s6*x84 - x336*x82 - x338*x95 - x347*x93);
    const double x390 = -c5*x389 + s5*x388;
    const double x391 = x124*x387 + x129*x385;
    const double x392 = c5*x388 + s5*x389;
    const double x393 = c4*x392 - s4*x391;
    const double x394 = c3*x393 - s3*x390;
    const double x395 = c3*x390 + s3*x393;
    const double x396 = c4*x391 + s4*x392;
    const double x397 = -s6*x164 + x166*x338 - x362*x82 + x363*x93;
    const double x398 = 0.00022*x78 - 0.00022*x79 + x397;
    const double x399 = 7.5e-05*s6*x107 - 0.00015*x384 + 0.0028799999999999997*x385 - x367 - x368;
    const double x400 = 0.00015*x386 - 0.0028799999999999997*x387 + x371 - x372 + x373;
    const double x401 = -0.0002*x104 - 0.0002*x105 + c6*x400 - s6*x399;
    const double x402 = c5*x398 + s5*x401;
    const double x403 = 0.0203*x396 + x402;
    const double x404 = c6*x399 + s6*x400;
    const double x405 = c5*x401 - s5*x398;
    const double x406 = -0.4331*x396 + c4*x405 - s4*x404;
    const double x407 = -0.0203*x390 + 0.4331*x393 + c4*x404 + s4*x405;
    const double x408 = 2e-05*x91 - 2e-05*x92;
    const double x409 = -2e-05*x76 - 2e-05*x81;
    const double x410 = c6*x408 - s6*x409;
    const double x411 = s5*x410;
    const double x412 = c6*x409 + s6*x408;
    const double x413 = c5*c4*x410 - s4*x412;
    const double x414 = c4*x412 + x214*x410;
    out[0] = -0.2435*(c2*(x144 + x5) - s2*(x145 + x146)) - c2*(-0.0934*x144 - 0.016*x5 - 0.068*x151
        - 0.4318*(x153 + x186) + 0.4665*x148 + c3*x183 + s3*x194) - s2*(0.0934*x146 + 0.016*x145
        + 0.006*x151 - 0.0725*x147 + c3*x194 - s3*x183);
    out[1] = 0.068*x145 + 0.4318*x146 - 0.006*x5 + 0.394*c2*x195 + x196;
    out[2] = x196;
    out[3] = 0.00065*dq[2]*x19 - x14*x197 - x16*x197 - x182;
    out[4] = -0.0002*x187 - 0.0004*x101 + 0.5*x169*x80 + c6*x176 + s6*x177 + x172*x72 - x190 - x191;
    out[5] = 4e-05*x158 + 4e-05*x159 + 2e-05*x160 + x167;
    out[6] = -0.2435*(c2*(-1.1831999999999998*dq[1] + c3*x262 - x251) - s2*(-17.4*x149 + x263))
        - c2*(-0.0934*(c3*x262 - x251) - 0.4318*(x267 + x298) + 0.4665*x195 + 0.001088*x265
        - 1.1831999999999998*x266 + c3*x288 + s3*x300) - s2*(0.0934*x263 - 0.0725*x264
        - 9.6e-05*x265 + 0.10439999999999999*x266 + c3*x300 - s3*x288);
    out[7] = 0.4318*x263 + x301;
    out[8] = x301;
    out[9] = -x286 - x302;
    out[10] = c6*x272 + s6*x275 + x303;
    out[11] = x304;
    out[12] = -0.2435*(c2*x323 - s2*x324) - c2*(-0.0934*x323 - 0.4318*(x325 + x333) + c3*x330
        + s3*x334) - s2*(0.0934*x324 + c3*x334 - s3*x330);
    out[13] = 0.4318*x324 + x335;
    out[14] = x335;
    out[15] = -x302 - x329;
    out[16] = c6*x326 + s6*x327 + x303;
    out[17] = x304;
    out[18] = -0.2435*(c2*x358 - s2*x359) - c2*(-0.0934*x358 - 0.4318*x360 + c3*x377 + s3*x381)
        - s2*(0.0934*x359 + c3*x381 - s3*x377);
    out[19] = 0.4318*x359 + x382;
    out[20] = x382;
    out[21] = -x376;
    out[22] = -0.0002*x32 - 0.0002*x33 + x378;
    out[23] = 4e-05*s5*x344 - 2e-05*x233 - x364;
    out[24] = -0.2435*(c2*x394 - s2*x395) - c2*(-0.0934*x394 - 0.4318*x396 + c3*x403 + s3*x406)
        - s2*(0.0934*x395 + c3*x406 - s3*x403);
    out[25] = 0.4318*x395 + x407;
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
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 144 (add 51, mul 83, div 0, calls 10)
 */
void puma560_fixed_gravity(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                           double out[PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x1 = 170.694*s2;
    const double x2 = 9.81*c3;
    const double x3 = 9.81*s3;
    const double x4 = c2*x2 - s2*x3;
    const double x5 = -4.8*x4;
    const double x6 = -c2*x3 - s2*x2;
    const double x7 = c4*x6;
    const double x8 = c5*x4 + s5*x7;
    const double x9 = -0.43000000000000005*x8;
    const double x10 = c5*x7 - s5*x4;
    const double x11 = s4*x6;
    const double x12 = c6*x10 - s6*x11;
    const double x13 = 0.09*c6;
    const double x14 = x12*x13;
    const double x15 = -c6*x11 - s6*x10;
    const double x16 = 0.09*s6;
    const double x17 = x15*x16;
    const double x18 = 0.34*x10 + x14 - x17;
    const double x19 = -0.82*x4 + c5*x9 + s5*x18;
    const double x20 = x19 + x5;
    const double x21 = s3*x20;
    const double x22 = 4.8*x6;
    const double x23 = 0.82*x11;
    const double x24 = x12*x16;
    const double x25 = x13*x15;
    const double x26 = -0.34*x11 - x23 + x24 + x25;
    const double x27 = 0.82*x7;
    const double x28 = c5*x18 - s5*x9 + x27;
    const double x29 = c4*x28 - s4*x26;
    const double x30 = x22 + x29;
    const double x31 = 170.694*c2;
    const double x32 = c3*x20 + s3*x30;
    const double x33 = -0.032*x24 - 0.032*x25;
    const double x34 = s5*x33;
    const double x35 = c4*x26 + s4*x28;
    const double x36 = 0.014*x22 + 0.0203*x35 + x34;
    const double x37 = ((4.0/125.0))*x17;
    const double x38 = -0.019*x27 + 0.0028799999999999997*c6*x12 - x37;
    const double x39 = -0.019*x23 + c5*x33;
    const double x40 = -0.4331*x35 - 0.014*x5 + c4*x39 - s4*x38;
    const double x41 = 0.4331*x29 + 0.07*x22 - 0.0203*x19 + c4*x38 + s4*x39;
    out[0] = -0.2435*(c2*(c3*x30 - x1 - x21) - s2*(-x31 + x32)) - c2*(0.016*x1 - 0.0934*(c3*x30
        - x21) - 0.4318*x35 + c3*x36 + s3*x40) - s2*(-0.016*x31 + 0.0934*x32 + c3*x40 - s3*x36);
    out[1] = 0.4318*x32 - 0.068*x31 + 0.006*x1 + x41;
    out[2] = x41;
    out[3] = -x34;
    out[4] = 0.032*x14 - x37;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_fixed_friction(const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[PUMA560_FIXED_NQ])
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
 *   operations: 417 (add 157, mul 244, div 0, calls 16)
 */
void puma560_fixed_bias(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                        const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = puma560_fixed_sign(dq[0]);
    const double x1 = dq[1]*dq[1];
    const double x2 = c2*dq[0];
    const double x3 = dq[0]*s2;
    const double x4 = 3.795589999999999*x2 - 0.10439999999999999*x3;
    const double x5 = dq[1] + dq[2];
    const double x6 = x5*x5;
    const double x7 = c3*x3;
    const double x8 = s3*x2;
    const double x9 = -x7 - x8;
    const double x10 = c3*x2;
    const double x11 = s3*x3;
    const double x12 = x10 - x11;
    const double x13 = -x12;
    const double x14 = -0.8617949999999996*x9 + 0.025375000000000317*x13;
    const double x15 = c4*x5 - s4*x9;
    const double x16 = dq[4] + x15;
    const double x17 = dq[3] + x12;
    const double x18 = c4*x9 + s4*x5;
    const double x19 = c5*x18 - s5*x17;
    const double x20 = 0.002880000000000001*x16*x16 + 0.002880000000000001*x19*x19;
    const double x21 = -dq[1]*x10 + dq[1]*x11 + dq[2]*x13;
    const double x22 = -dq[3]*x18 - s4*x21;
    const double x23 = c5*x17 + s5*x18;
    const double x24 = -x23;
    const double x25 = x19*x24;
    const double x26 = 0.002880000000000001*x22 - 0.002880000000000001*x25;
    const double x27 = 0.8617949999999996*x6 + c5*x20 + s5*x26 - x14*x9;
    const double x28 = x16*x24;
    const double x29 = dq[1]*x7 + dq[1]*x8 - dq[2]*x9;
    const double x30 = -x29;
    const double x31 = c4*x21 + dq[3]*x15;
    const double x32 = c5*x31 + dq[4]*x24 - s5*x30;
    const double x33 = -0.002880000000000001*x28 - 0.002880000000000001*x32;
    const double x34 = s4*x33;
    const double x35 = c5*x26 - s5*x20;
    const double x36 = 0.025375000000000317*x6 + c4*x35 + x13*x14 - x34;
    const double x37 = c3*x27 + s3*x36;
    const double x38 = s3*x27;
    const double x39 = dq[0]*dq[0];
    const double x40 = 0.2435*x39;
    const double x41 = 0.0016703999999999998*dq[1] + 0.007099199999999999*x3;
    const double x42 = -0.0016703999999999998*x2 + 1.748114001999999*dq[1] - 0.23391146599999968*x3;
    const double x43 = 0.29957502400000086*x9 - 0.010673638500000165*x13;
    const double x44 = 0.4318*dq[1];
    const double x45 = c2*c2*x39;
    const double x46 = -0.0934*x3 + x44;
    const double x47 = -0.0934*x45 + x3*x44 + x3*x46 + x40;
    const double x48 = -x47;
    const double x49 = c4*x33 + s4*x35;
    const double x50 = 0.004704*x13 + 0.313105249*x5;
    const double x51 = 4e-05*(c5*x30 + dq[4]*x19 + s5*x31);
    const double x52 = -0.0004000000000000002*x16*x19 - x51;
    const double x53 = dq[5] + x23;
    const double x54 = 4e-05*x53;
    const double x55 = x54*(c6*x19 + s6*x16);
    const double x56 = c6*x16 - s6*x19;
    const double x57 = 0.0203*x13 - 0.4331*x9;
    const double x58 = 9.81*c2;
    const double x59 = 0.4318*c2*s2*x39 - x58;
    const double x60 = 9.81*s2;
    const double x61 = -0.4318*x45 - 0.0934*dq[0]*dq[1]*s2 - dq[1]*x46 - x60;
    const double x62 = c3*x61 + s3*x59;
    const double x63 = 0.0203*x6 + x13*x57 + x62;
    const double x64 = x13*x5;
    const double x65 = 0.0203*x29 - 0.0203*x5*x9 - 0.4331*x21 - 0.4331*x64 - x47;
    const double x66 = 0.00024215999999999994*x32 + 0.0006421600000000001*x28
        - 0.002880000000000001*(c4*x65 - s4*x63) + c6*x54*x56 + s6*x55;
    const double x67 = -0.0015999999999999999*x30 + 0.00030000000000000035*x15*x18 + c5*x52
        + s5*x66;
    const double x68 = -0.010673638500000165*x21 + 0.0203*x49 + 0.025375000000000317*x48 + x43*x5
        - x50*x9 + x67;
    const double x69 = -0.010673638500000165*x9 + 0.004704*x5;
    const double x70 = 0.0015999999999999999*x17;
    const double x71 = c3*x59 - s3*x61;
    const double x72 = -4e-05*s6*x53*x56 + 0.00024215999999999994*x25 - 0.0006421600000000001*x22
        - 0.002880000000000001*(c5*(c4*x63 + s4*x65) - s5*(-0.4331*x6 + x57*x9 - x71)) + c6*x55;
    const double x73 = 0.00030000000000000035*x17*x18 - x18*x70 - x72;
    const double x74 = 0.00030000000000000035*x31 + c5*x66 - s5*x52 + x15*x70;
    const double x75 = 0.29957502400000086*x21 - 0.010673638500000165*x29 - 0.4331*x49
        - 0.8617949999999996*x48 + c4*x74 - s4*x73 + x13*x50 - x5*x69;
    const double x76 = -0.007099199999999999*x2;
    const double x77 = 1.6018612020000011*x3 + 0.23391146599999968*dq[1] - x76;
    const double x78 = puma560_fixed_sign(dq[1]);
    const double x79 = 0.004704*x29 - 0.0203*(c5*x20 + s5*x26) + 0.4331*(c4*x35 - x34)
        + 0.8617949999999996*x62 - 0.025375000000000317*x71 + c4*x73 + s4*x74 - x13*x43 + x69*x9;
    const double x80 = puma560_fixed_sign(dq[2]);
    const double x81 = puma560_fixed_sign(dq[3]);
    const double x82 = puma560_fixed_sign(dq[4]);
    const double x83 = puma560_fixed_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0]
        - 0.2435*(c2*(-3.795589999999999*x1 + c3*x36 - x2*x4 - x38) - s2*(-0.10439999999999999*x1
        + x3*x4 + x37)) - c2*(3.795589999999999*x40 - 0.4318*(-0.8617949999999996*x21
        - 0.8617949999999996*x64 + 0.025375000000000317*x29 - 0.025375000000000317*x5*x9 + x49)
        - 0.0934*(c3*x36 - x38) + c3*x68 - dq[1]*x76 + dq[1]*x77 + s3*x75 + x3*x42)
        - s2*(-0.10439999999999999*x40 + 0.0934*x37 + 1.6018612020000011*dq[1]*x2
        - 0.007099199999999999*dq[0]*dq[1]*s2 + c3*x75 - dq[1]*x41 - s3*x68 - x2*x42);
    out[1] = -3.795589999999999*x58 + 0.10439999999999999*x60 + 0.4318*x37 + 2.9649125*x78*x78
        + 10.6197775*x78 + 9.496868641825*dq[1] + 0.0016703999999999998*dq[1]*x3
        - 0.23391146599999968*dq[1]*x2 + x2*x77 - x3*x41 + x79;
    out[2] = 0.72503505*x80*x80 + 6.36419655*x80 + 3.9804259903722*dq[2] + x79;
    out[3] = -0.21670374*x81*x81 + 1.06831142*x81 + 0.411645229697152*dq[3] - x67;
    out[4] = -0.18843826*x82*x82 + 0.85444524*x82 + 0.4272830209354*dq[4] - x72;
    out[5] = -0.25076322*x83*x83 + 0.55443978*x83 + 0.2158232532732*dq[5] + x51;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm in base parameters
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 649 (add 251, mul 382, div 0, calls 16)
 */
void puma560_fixed_mass_matrix_bias(const double q[PUMA560_FIXED_NQ],
                                    const double dq[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP],
                                    double out[PUMA560_FIXED_NQ*(PUMA560_FIXED_NQ+1)])
{
    (void)p;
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
    const double x0 = -0.002880000000000001*s5;
    const double x1 = s4*x0;
    const double x2 = 2.0*x1;
    const double x3 = 0.0934*x2;
    const double x4 = c4*x0;
    const double x5 = 0.0406*x4;
    const double x6 = s5*s5;
    const double x7 = c5*c5;
    const double x8 = 0.0015999999999999999 + 0.00024215999999999994*x6 + 4e-05*x7;
    const double x9 = x5 + x8;
    const double x10 = -0.002880000000000001*c5;
    const double x11 = -0.0203*x10;
    const double x12 = 0.00020215999999999995*c5*s5;
    const double x13 = -x12;
    const double x14 = 0.4331*x4 + c4*x13;
    const double x15 = -0.010673638500000165 - x11 - x14;
    const double x16 = c3*x15;
    const double x17 = -s3*x9 + x16;
    const double x18 = s3*x15;
    const double x19 = s4*s4;
    const double x20 = 0.4331*x10;
    const double x21 = -2.0*x20;
    const double x22 = c4*c4;
    const double x23 = 0.00030000000000000035 + 0.00024215999999999994*x7 + 4e-05*x6;
    const double x24 = 0.29957502400000086 + 0.0006421600000000001*x19 + x21 + x22*x23;
    const double x25 = c3*x24 - x18;
    const double x26 = -0.8617949999999996 + x10;
    const double x27 = -0.025375000000000317 - x4;
    const double x28 = s3*x27;
    const double x29 = c3*x26 + x28;
    const double x30 = -0.007099199999999999 - 0.4318*x29 + c3*x17 + s3*x25;
    const double x31 = c3*x27;
    const double x32 = -s3*x26 + x31;
    const double x33 = 0.8636*x32;
    const double x34 = 0.4331*x1;
    const double x35 = 0.004704 + s4*x12 - x34;
    const double x36 = 0.0006421600000000001*s4;
    const double x37 = -0.0203*x0;
    const double x38 = c4*s4*x23 - c4*x36 + s4*x37;
    const double x39 = c3*x35 + s3*x38;
    const double x40 = s3*x35;
    const double x41 = -0.2435*(c2*(-0.10439999999999999 - x29) - s2*(3.795589999999999 + x32))
        - c2*(0.0934*x29 + 0.0016703999999999998 + x39) - s2*(0.0934*x32 + 0.4318*x1
        + 0.23391146599999968 + c3*x38 - x40);
    const double x42 = -x26;
    const double x43 = c3*x42 - x28;
    const double x44 = s3*x42 + x31;
    const double x45 = -0.2435*(c2*x43 - s2*x44) - c2*(-0.0934*x43 + x39) - s2*(0.0934*x44 + c3*x38
        - x40);
    const double x46 = c3*x0;
    const double x47 = s3*x0;
    const double x48 = -0.0934*s4;
    const double x49 = 5.8464000000000015e-05*c4*s5 - x8;
    const double x50 = -0.2435*(c2*s4*x46 - s4*s2*x47) - c2*(0.4318*x4 + c3*x49 + s3*x14 + x46*x48)
        - s2*(c3*x14 - s3*x49 - x47*x48);
    const double x51 = c4*x10;
    const double x52 = -0.002880000000000001*s5*s3 - c3*x51;
    const double x53 = -s3*x51 - x46;
    const double x54 = s4*x11;
    const double x55 = s4*x20 - x36;
    const double x56 = 0.4318*s4;
    const double x57 = -0.2435*(c2*x52 - s2*x53) - c2*(-0.0934*x52 + c3*x54 + s3*x55 + x10*x56)
        - s2*(0.0934*x53 + c3*x55 - s3*x54);
    const double x58 = 4e-05*c5;
    const double x59 = 4e-05*s5;
    const double x60 = -c2*(4e-05*c4*s5*s3 - c3*x58) - s2*(c4*c3*x59 + s3*x58);
    const double x61 = 0.0006421600000000001*x22 + 0.313105249 + x19*x23 + x21 + x5;
    const double x62 = 0.4318*x44 + x61;
    const double x63 = s4*x13 + x34;
    const double x64 = x47*x56 + x63;
    const double x65 = -0.0006421600000000001*c4 + c4*x20 + x37;
    const double x66 = 0.4318*x53 - x65;
    const double x67 = s4*x59;
    const double x68 = -x65;
    const double x69 = puma560_fixed_sign(dq[0]);
    const double x70 = dq[1]*dq[1];
    const double x71 = c2*dq[0];
    const double x72 = dq[0]*s2;
    const double x73 = -0.10439999999999999*x72 + 3.795589999999999*x71;
    const double x74 = dq[1] + dq[2];
    const double x75 = x74*x74;
    const double x76 = c3*x72;
    const double x77 = s3*x71;
    const double x78 = -x76 - x77;
    const double x79 = c3*x71;
    const double x80 = s3*x72;
    const double x81 = x79 - x80;
    const double x82 = -x81;
    const double x83 = -0.8617949999999996*x78 + 0.025375000000000317*x82;
    const double x84 = c4*x74 - s4*x78;
    const double x85 = dq[4] + x84;
    const double x86 = dq[3] + x81;
    const double x87 = c4*x78 + s4*x74;
    const double x88 = c5*x87 - s5*x86;
    const double x89 = 0.002880000000000001*x85*x85 + 0.002880000000000001*x88*x88;
    const double x90 = -dq[1]*x79 + dq[1]*x80 + dq[2]*x82;
    const double x91 = -dq[3]*x87 - s4*x90;
    const double x92 = c5*x86 + s5*x87;
    const double x93 = -x92;
    const double x94 = x88*x93;
    const double x95 = 0.002880000000000001*x91 - 0.002880000000000001*x94;
    const double x96 = 0.8617949999999996*x75 + c5*x89 + s5*x95 - x78*x83;
    const double x97 = x85*x93;
    const double x98 = dq[1]*x76 + dq[1]*x77 - dq[2]*x78;
    const double x99 = -x98;
    const double x100 = c4*x90 + dq[3]*x84;
    const double x101 = c5*x100 + dq[4]*x93 - s5*x99;
    const double x102 = -0.002880000000000001*x101 - 0.002880000000000001*x97;
    const double x103 = s4*x102;
    const double x104 = c5*x95 - s5*x89;
    const double x105 = 0.025375000000000317*x75 + c4*x104 - x103 + x82*x83;
    const double x106 = c3*x96 + s3*x105;
    const double x107 = s3*x96;
    const double x108 = dq[0]*dq[0];
    const double x109 = 0.2435*x108;
    const double x110 = 0.007099199999999999*x72 + 0.0016703999999999998*dq[1];
    const double x111 = -0.0016703999999999998*x71 - 0.23391146599999968*x72
        + 1.748114001999999*dq[1];
    const double x112 = 0.29957502400000086*x78 - 0.010673638500000165*x82;
    const double x113 = 0.4318*dq[1];
    const double x114 = c2*c2*x108;
    const double x115 = -0.0934*x72 + x113;
    const double x116 = -0.0934*x114 + x109 + x113*x72 + x115*x72;
    const double x117 = -x116;
    const double x118 = c4*x102 + s4*x104;
    const double x119 = 0.004704*x82 + 0.313105249*x74;
    const double x120 = 4e-05*(c5*x99 + dq[4]*x88 + s5*x100);
    const double x121 = -0.0004000000000000002*x85*x88 - x120;
    const double x122 = dq[5] + x92;
    const double x123 = 4e-05*x122;
    const double x124 = x123*(c6*x88 + s6*x85);
    const double x125 = c6*x85 - s6*x88;
    const double x126 = 0.0203*x82 - 0.4331*x78;
    const double x127 = 9.81*c2;
    const double x128 = 0.4318*c2*s2*x108 - x127;
    const double x129 = 9.81*s2;
    const double x130 = -0.0934*dq[0]*dq[1]*s2 - 0.4318*x114 - dq[1]*x115 - x129;
    const double x131 = c3*x130 + s3*x128;
    const double x132 = 0.0203*x75 + x126*x82 + x131;
    const double x133 = x74*x82;
    const double x134 = -0.0203*x74*x78 + 0.0203*x98 - 0.4331*x133 - 0.4331*x90 - x116;
    const double x135 = -0.002880000000000001*(c4*x134 - s4*x132) + 0.0006421600000000001*x97
        + 0.00024215999999999994*x101 + c6*x123*x125 + s6*x124;
    const double x136 = 0.00030000000000000035*x84*x87 - 0.0015999999999999999*x99 + c5*x121
        + s5*x135;
    const double x137 = 0.025375000000000317*x117 + 0.0203*x118 - 0.010673638500000165*x90
        + x112*x74 - x119*x78 + x136;
    const double x138 = 0.004704*x74 - 0.010673638500000165*x78;
    const double x139 = 0.0015999999999999999*x86;
    const double x140 = c3*x128 - s3*x130;
    const double x141 = -0.002880000000000001*(c5*(c4*x132 + s4*x134) - s5*(-0.4331*x75 + x126*x78
        - x140)) - 0.0006421600000000001*x91 + 0.00024215999999999994*x94 - 4e-05*s6*x122*x125
        + c6*x124;
    const double x142 = 0.00030000000000000035*x86*x87 - x139*x87 - x141;
    const double x143 = 0.00030000000000000035*x100 + c5*x135 - s5*x121 + x139*x84;
    const double x144 = 0.29957502400000086*x90 - 0.8617949999999996*x117 - 0.4331*x118
        - 0.010673638500000165*x98 + c4*x143 - s4*x142 + x119*x82 - x138*x74;
    const double x145 = -0.007099199999999999*x71;
    const double x146 = 0.23391146599999968*dq[1] + 1.6018612020000011*x72 - x145;
    const double x147 = puma560_fixed_sign(dq[1]);
    const double x148 = 0.8617949999999996*x131 - 0.025375000000000317*x140 + 0.004704*x98
        - 0.0203*(c5*x89 + s5*x95) + 0.4331*(c4*x104 - x103) + c4*x142 + s4*x143 - x112*x82
        + x138*x78;
    const double x149 = puma560_fixed_sign(dq[2]);
    const double x150 = puma560_fixed_sign(dq[3]);
    const double x151 = puma560_fixed_sign(dq[4]);
    const double x152 = puma560_fixed_sign(dq[5]);
    out[0] = -0.2435*x2 + 4.294245869374112 - c2*(-c2*(c3*(c3*x9 + x18) + s3*(s3*x24 + x16) + x3
        + x33) - s2*x30) - s2*(-c2*x30 - s2*(-1.6018612020000011 + c3*x25 - s3*x17 + x3));
    out[1] = x41;
    out[2] = x45;
    out[3] = x50;
    out[4] = x57;
    out[5] = x60;
    out[6] = x41;
    out[7] = 6.502360360024999 + x33 + x61;
    out[8] = x62;
    out[9] = x64;
    out[10] = x66;
    out[11] = x67;
    out[12] = x45;
    out[13] = x62;
    out[14] = 0.86242563124731 + x61;
    out[15] = x63;
    out[16] = x68;
    out[17] = x67;
    out[18] = x50;
    out[19] = x64;
    out[20] = x63;
    out[21] = 0.2023536943736 + x8;
    out[22] = 0.0;
    out[23] = x58;
    out[24] = x57;
    out[25] = x66;
    out[26] = x68;
    out[27] = 0.0;
    out[28] = 0.181694287515;
    out[29] = 0.0;
    out[30] = x60;
    out[31] = x67;
    out[32] = x67;
    out[33] = x58;
    out[34] = 0.0;
    out[35] = 0.20586599086;
    out[36] = -0.2435*(c2*(-3.795589999999999*x70 + c3*x105 - x107 - x71*x73)
        - s2*(-0.10439999999999999*x70 + x106 + x72*x73)) - 1.252222*x69*x69 + 25.9836065*x69
        + 5.8018217679508*dq[0] - c2*(-0.0934*(c3*x105 - x107) - 0.4318*(-0.8617949999999996*x133
        - 0.8617949999999996*x90 - 0.025375000000000317*x74*x78 + 0.025375000000000317*x98 + x118)
        + 3.795589999999999*x109 + c3*x137 - dq[1]*x145 + dq[1]*x146 + s3*x144 + x111*x72)
        - s2*(0.0934*x106 - 0.007099199999999999*dq[0]*dq[1]*s2 - 0.10439999999999999*x109
        + 1.6018612020000011*dq[1]*x71 + c3*x144 - dq[1]*x110 - s3*x137 - x111*x71);
    out[37] = 0.4318*x106 + 0.0016703999999999998*dq[1]*x72 - 0.23391146599999968*dq[1]*x71
        + 0.10439999999999999*x129 - 3.795589999999999*x127 + 2.9649125*x147*x147 + 10.6197775*x147
        + 9.496868641825*dq[1] - x110*x72 + x146*x71 + x148;
    out[38] = 0.72503505*x149*x149 + 6.36419655*x149 + 3.9804259903722*dq[2] + x148;
    out[39] = -0.21670374*x150*x150 + 1.06831142*x150 + 0.411645229697152*dq[3] - x136;
    out[40] = -0.18843826*x151*x151 + 0.85444524*x151 + 0.4272830209354*dq[4] - x141;
    out[41] = -0.25076322*x152*x152 + 0.55443978*x152 + 0.2158232532732*dq[5] + x120;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 474 (add 190, mul 268, div 0, calls 16)
 */
void puma560_fixed_inverse_dynamics(const double q[PUMA560_FIXED_NQ],
                                    const double dq[PUMA560_FIXED_NQ],
                                    const double ddq[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = puma560_fixed_sign(dq[0]);
    const double x1 = dq[1]*dq[1];
    const double x2 = c2*dq[0];
    const double x3 = dq[0]*s2;
    const double x4 = 3.795589999999999*x2 - 0.10439999999999999*x3;
    const double x5 = ddq[1] + ddq[2];
    const double x6 = dq[1] + dq[2];
    const double x7 = x6*x6;
    const double x8 = -c3*x3 - s3*x2;
    const double x9 = c3*x2 - s3*x3;
    const double x10 = -x9;
    const double x11 = -0.8617949999999996*x8 + 0.025375000000000317*x10;
    const double x12 = c4*x6 - s4*x8;
    const double x13 = dq[4] + x12;
    const double x14 = dq[3] + x9;
    const double x15 = c4*x8 + s4*x6;
    const double x16 = c5*x15 - s5*x14;
    const double x17 = 0.002880000000000001*x13*x13 + 0.002880000000000001*x16*x16;
    const double x18 = c2*ddq[0];
    const double x19 = dq[0]*dq[1]*s2 - x18;
    const double x20 = ddq[0]*s2;
    const double x21 = c2*dq[0]*dq[1];
    const double x22 = -x20 - x21;
    const double x23 = c3*x22 + dq[2]*x10 + s3*x19;
    const double x24 = c4*x5 + ddq[4] - dq[3]*x15 - s4*x23;
    const double x25 = c5*x14 + s5*x15;
    const double x26 = -x25;
    const double x27 = x16*x26;
    const double x28 = 0.002880000000000001*x24 - 0.002880000000000001*x27;
    const double x29 = c5*x17 + s5*x28;
    const double x30 = 0.8617949999999996*x7 - 0.025375000000000317*x5 - x11*x8 + x29;
    const double x31 = x13*x26;
    const double x32 = -c3*x19 + dq[2]*x8 + s3*x22;
    const double x33 = ddq[3] + x32;
    const double x34 = c4*x23 + dq[3]*x12 + s4*x5;
    const double x35 = c5*x34 + dq[4]*x26 - s5*x33;
    const double x36 = -0.002880000000000001*x31 - 0.002880000000000001*x35;
    const double x37 = s4*x36;
    const double x38 = c5*x28 - s5*x17;
    const double x39 = 0.8617949999999996*x5 + 0.025375000000000317*x7 + c4*x38 + x10*x11 - x37;
    const double x40 = c3*x30 + s3*x39;
    const double x41 = s3*x30;
    const double x42 = dq[0]*dq[0];
    const double x43 = 0.2435*x42;
    const double x44 = 0.0016703999999999998*dq[1] + 0.007099199999999999*x3;
    const double x45 = -0.0016703999999999998*x2 + 1.748114001999999*dq[1] - 0.23391146599999968*x3;
    const double x46 = 0.29957502400000086*x8 - 0.010673638500000165*x10;
    const double x47 = c2*c2*x42;
    const double x48 = -0.0934*x3 + 0.4318*dq[1];
    const double x49 = -0.0934*x47 + 0.4318*x19 + x3*x48 + x43;
    const double x50 = -x49;
    const double x51 = c4*x36 + s4*x38;
    const double x52 = 0.004704*x10 + 0.313105249*x6;
    const double x53 = 4e-05*(c5*x33 + ddq[5] + dq[4]*x16 + s5*x34);
    const double x54 = -0.0004000000000000002*x13*x16 - x53;
    const double x55 = dq[5] + x25;
    const double x56 = 4e-05*x55;
    const double x57 = x56*(c6*x16 + s6*x13);
    const double x58 = c6*x13 - s6*x16;
    const double x59 = x56*x58;
    const double x60 = 0.0203*x10 - 0.4331*x8;
    const double x61 = 9.81*c2;
    const double x62 = 0.0934*x21 + 0.0934*x22 + 0.4318*c2*s2*x42 + 0.4318*ddq[1] + 0.2435*x20
        - x61;
    const double x63 = 9.81*s2 + 0.2435*x18;
    const double x64 = -0.0934*x19 - 0.4318*x47 - dq[1]*x48 - x63;
    const double x65 = c3*x64 + s3*x62;
    const double x66 = 0.0203*x7 + 0.4331*x5 + x10*x60 + x65;
    const double x67 = -x32;
    const double x68 = x10*x6;
    const double x69 = -0.0203*x6*x8 + 0.0203*x67 - 0.4331*x23 - 0.4331*x68 - x49;
    const double x70 = 0.00024215999999999994*x35 + 0.0006421600000000001*x31
        - 0.002880000000000001*(c4*x69 - s4*x66) + c6*x59 + s6*x57;
    const double x71 = -0.0015999999999999999*x33 + 0.00030000000000000035*x12*x15 + c5*x54
        + s5*x70;
    const double x72 = -0.010673638500000165*x23 + 0.004704*x5 + 0.0203*x51
        + 0.025375000000000317*x50 + x46*x6 - x52*x8 + x71;
    const double x73 = -0.010673638500000165*x8 + 0.004704*x6;
    const double x74 = 0.0015999999999999999*x14;
    const double x75 = 0.00024215999999999994*x27;
    const double x76 = c6*x57;
    const double x77 = c3*x62 - s3*x64;
    const double x78 = -0.002880000000000001*(c5*(c4*x66 + s4*x69) - s5*(0.0203*x5 - 0.4331*x7
        + x60*x8 - x77));
    const double x79 = 4e-05*s6*x55*x58 + 0.0006421600000000001*x24 + 0.00030000000000000035*x14*x15
        - x15*x74 - x75 - x76 - x78;
    const double x80 = 0.00030000000000000035*x34 + c5*x70 - s5*x54 + x12*x74;
    const double x81 = 0.29957502400000086*x23 - 0.010673638500000165*x67 - 0.4331*x51
        - 0.8617949999999996*x50 + c4*x80 - s4*x79 + x10*x52 - x6*x73;
    const double x82 = 1.6018612020000011*x3 + 0.007099199999999999*x2 + 0.23391146599999968*dq[1];
    const double x83 = puma560_fixed_sign(dq[1]);
    const double x84 = 0.004704*x67 + 0.313105249*x5 - 0.0203*x29 + 0.4331*(c4*x38 - x37)
        + 0.8617949999999996*x65 - 0.025375000000000317*x77 + c4*x79 + s4*x80 - x10*x46 + x73*x8;
    const double x85 = puma560_fixed_sign(dq[2]);
    const double x86 = puma560_fixed_sign(dq[3]);
    const double x87 = puma560_fixed_sign(dq[4]);
    const double x88 = puma560_fixed_sign(dq[5]);
    out[0] = -1.252222*x0*x0 + 25.9836065*x0 + 5.8018217679508*dq[0] + 4.294245869374112*ddq[0]
        - 0.2435*(c2*(-3.795589999999999*x1 - 0.10439999999999999*ddq[1] + c3*x39 - x2*x4 - x41)
        - s2*(3.795589999999999*ddq[1] - 0.10439999999999999*x1 + x3*x4 + x40))
        - c2*(3.795589999999999*x43 - 0.0934*(c3*x39 - x41) - 0.4318*(-0.8617949999999996*x23
        - 0.8617949999999996*x68 - 0.025375000000000317*x6*x8 + 0.025375000000000317*x67 + x51)
        + 0.0016703999999999998*ddq[1] - 0.007099199999999999*x22 + c3*x72 + dq[1]*x82 + s3*x81
        + x3*x45) - s2*(-0.10439999999999999*x43 + 0.0934*x40 - 1.6018612020000011*x22
        - 0.007099199999999999*x19 + 0.23391146599999968*ddq[1] + c3*x81 - dq[1]*x44 - s3*x72
        - x2*x45);
    out[1] = 3.795589999999999*(0.2435*ddq[0]*s2 - x61) + 0.10439999999999999*x63 + 0.4318*x40
        + 2.9649125*x83*x83 + 10.6197775*x83 + 6.502360360024999*ddq[1] + 9.496868641825*dq[1]
        + 0.0016703999999999998*x19 + 0.23391146599999968*x22 + x2*x82 - x3*x44 + x84;
    out[2] = 0.72503505*x85*x85 + 6.36419655*x85 + 3.9804259903722*dq[2] + 0.86242563124731*ddq[2]
        + x84;
    out[3] = -0.21670374*x86*x86 + 1.06831142*x86 + 0.2023536943736*ddq[3] + 0.411645229697152*dq[3]
        - x71;
    out[4] = 0.0006421600000000001*x24 - 0.18843826*x87*x87 + 0.85444524*x87 + 0.181052127515*ddq[4]
        + 0.4272830209354*dq[4] + s6*x59 - x75 - x76 - x78;
    out[5] = -0.25076322*x88*x88 + 0.55443978*x88 + 0.20582599086*ddq[5] + 0.2158232532732*dq[5]
        + x53;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 2047 (add 843, mul 1194, div 0, calls 10)
 */
void puma560_fixed_inverse_dynamics_derivatives(const double q[PUMA560_FIXED_NQ],
                                                const double dq[PUMA560_FIXED_NQ],
                                                const double ddq[PUMA560_FIXED_NQ],
                                                const double p[PUMA560_FIXED_NP],
                                                double out[PUMA560_FIXED_NQ*2*PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = 3.795589999999999*c2;
    const double x1 = 0.10439999999999999*s2;
    const double x2 = dq[0]*x0 - dq[0]*x1;
    const double x3 = s2*x2;
    const double x4 = dq[0]*x3;
    const double x5 = dq[1]*dq[1];
    const double x6 = ddq[1] + ddq[2];
    const double x7 = dq[1] + dq[2];
    const double x8 = x7*x7;
    const double x9 = c3*s2;
    const double x10 = c2*s3;
    const double x11 = dq[0]*x10 + dq[0]*x9;
    const double x12 = -x11;
    const double x13 = c3*c2;
    const double x14 = dq[0]*x13;
    const double x15 = s3*s2;
    const double x16 = dq[0]*x15;
    const double x17 = x14 - x16;
    const double x18 = -x17;
    const double x19 = -0.025375000000000317*x18;
    const double x20 = -0.8617949999999996*x12 - x19;
    const double x21 = c4*x7;
    const double x22 = s4*x12;
    const double x23 = x21 - x22;
    const double x24 = dq[4] + x23;
    const double x25 = dq[3] + x17;
    const double x26 = s5*x25;
    const double x27 = c4*x12 + s4*x7;
    const double x28 = c5*x27;
    const double x29 = -x26 + x28;
    const double x30 = 0.002880000000000001*x24*x24 + 0.002880000000000001*x29*x29;
    const double x31 = c5*x30;
    const double x32 = ddq[0]*s2;
    const double x33 = dq[0]*dq[1];
    const double x34 = c2*x33;
    const double x35 = x32 + x34;
    const double x36 = -x35;
    const double x37 = c2*ddq[0];
    const double x38 = dq[0]*dq[1]*s2 - x37;
    const double x39 = dq[2]*x18 + s3*x38;
    const double x40 = c3*x36 + x39;
    const double x41 = c4*x6 - s4*x40;
    const double x42 = ddq[4] - dq[3]*x27 + x41;
    const double x43 = c5*x25 + s5*x27;
    const double x44 = -x43;
    const double x45 = -0.002880000000000001*x44;
    const double x46 = 0.002880000000000001*x42 + x29*x45;
    const double x47 = s5*x46;
    const double x48 = -0.025375000000000317*x6 + 0.8617949999999996*x8 - x12*x20 + x31 + x47;
    const double x49 = -x18*x20;
    const double x50 = c3*x38;
    const double x51 = s3*x36;
    const double x52 = dq[2]*x12 - x50 + x51;
    const double x53 = ddq[3] + x52;
    const double x54 = c4*x40 + dq[3]*x23 + s4*x6;
    const double x55 = c5*x54 + dq[4]*x44 - s5*x53;
    const double x56 = -0.002880000000000001*x55 + x24*x45;
    const double x57 = s4*x56;
    const double x58 = s5*x30;
    const double x59 = c5*x46 - x58;
    const double x60 = 0.025375000000000317*x8 + 0.8617949999999996*x6 + c4*x59 - x49 - x57;
    const double x61 = c3*x48 + s3*x60;
    const double x62 = c2*x2;
    const double x63 = dq[0]*x62;
    const double x64 = s3*x48;
    const double x65 = dq[0]*s2;
    const double x66 = c2*dq[0];
    const double x67 = -3.795589999999999*x65 - 0.10439999999999999*x66;
    const double x68 = s4*x18;
    const double x69 = 2.0*dq[4] + 2.0*x21 - 2.0*x22;
    const double x70 = -0.002880000000000001*x69;
    const double x71 = c4*x18;
    const double x72 = s5*x12;
    const double x73 = c5*x71 - x72;
    const double x74 = -2.0*x26 + 2.0*x28;
    const double x75 = -0.002880000000000001*x74;
    const double x76 = x68*x70 - x73*x75;
    const double x77 = c5*x76;
    const double x78 = c4*dq[3];
    const double x79 = x18*x78;
    const double x80 = dq[2]*x11 + x50;
    const double x81 = s3*x35 + x80;
    const double x82 = -s4*x81 - x79;
    const double x83 = c5*x12;
    const double x84 = s5*x71 + x83;
    const double x85 = -x84;
    const double x86 = -0.002880000000000001*x29;
    const double x87 = x45*x73 + x85*x86;
    const double x88 = 0.002880000000000001*x82 + x87;
    const double x89 = s5*x88 + x77;
    const double x90 = -0.025375000000000317*x11;
    const double x91 = -0.8617949999999996*x18 - x90;
    const double x92 = -x12*x91 + x49;
    const double x93 = x89 + x92;
    const double x94 = dq[4]*x85;
    const double x95 = -c3*x35 + x39;
    const double x96 = dq[3]*s4;
    const double x97 = -x18*x96;
    const double x98 = c4*x81 + x97;
    const double x99 = c5*x98 - s5*x95 + x94;
    const double x100 = x24*x85;
    const double x101 = -0.002880000000000001*x100 - x45*x68;
    const double x102 = -0.002880000000000001*x99 + x101;
    const double x103 = -s5*x76;
    const double x104 = c5*x88 + x103;
    const double x105 = c4*x104 - s4*x102;
    const double x106 = x11*x20 + x18*x91;
    const double x107 = x105 + x106;
    const double x108 = c3*x93 + s3*x107;
    const double x109 = c3*x107 - s3*x93;
    const double x110 = dq[0]*dq[0];
    const double x111 = 0.2435*x110;
    const double x112 = -0.007099199999999999*x65;
    const double x113 = 0.0016703999999999998*dq[1] - x112;
    const double x114 = 0.23391146599999968*s2;
    const double x115 = 0.0016703999999999998*c2;
    const double x116 = 1.748114001999999*dq[1] - dq[0]*x114 - dq[0]*x115;
    const double x117 = c2*x116;
    const double x118 = dq[0]*x117;
    const double x119 = -0.010673638500000165*x18;
    const double x120 = 0.29957502400000086*x12;
    const double x121 = x119 + x120;
    const double x122 = c2*c2;
    const double x123 = x110*x122;
    const double x124 = 0.4318*dq[1];
    const double x125 = -0.0934*x65 + x124;
    const double x126 = s2*x125;
    const double x127 = 0.4318*x38 - 0.0934*x123 + dq[0]*x126 + x111;
    const double x128 = -x127;
    const double x129 = c4*x56 + s4*x59;
    const double x130 = 0.004704*x18;
    const double x131 = 0.313105249*x7 + x130;
    const double x132 = 0.00030000000000000035*x23;
    const double x133 = 0.0006421600000000001*x29;
    const double x134 = c5*x53 + s5*x54;
    const double x135 = -4e-05*(ddq[5] + dq[4]*x29 + x134) + 0.00024215999999999994*x24*x29
        - x133*x24;
    const double x136 = 0.0006421600000000001*x44;
    const double x137 = x136*x24;
    const double x138 = c6*x29;
    const double x139 = s6*x24 + x138;
    const double x140 = dq[5] + x43;
    const double x141 = 4e-05*x140;
    const double x142 = x139*x141;
    const double x143 = s6*x142;
    const double x144 = s6*x29;
    const double x145 = c6*x24 - x144;
    const double x146 = -0.4331*x12 + 0.0203*x18;
    const double x147 = x146*x18;
    const double x148 = 0.4318*x110;
    const double x149 = c2*s2*x148;
    const double x150 = 9.81*c2;
    const double x151 = 0.0934*x34 + 0.2435*x32 - x150;
    const double x152 = 0.4318*ddq[1] + 0.0934*x36 + x149 + x151;
    const double x153 = 9.81*s2 + 0.2435*x37;
    const double x154 = 0.4318*x123 + 0.0934*x38 + x153;
    const double x155 = -dq[1]*x125 - x154;
    const double x156 = c3*x155 + s3*x152;
    const double x157 = 0.4331*x6 + 0.0203*x8 + x147 + x156;
    const double x158 = -x52;
    const double x159 = 0.4331*x18;
    const double x160 = -0.4331*x40 - 0.0203*x12*x7 + 0.0203*x158 - x127 - x159*x7;
    const double x161 = -0.002880000000000001*(c4*x160 - s4*x157);
    const double x162 = 0.00024215999999999994*x55 + c6*x141*x145 + x137 + x143 + x161;
    const double x163 = c5*x135 + s5*x162;
    const double x164 = -0.010673638500000165*x40 + 0.004704*x6 + 0.025375000000000317*x128
        + 0.0203*x129 - 0.0015999999999999999*x53 - x12*x131 + x121*x7 + x132*x27 + x163;
    const double x165 = s3*x164;
    const double x166 = x131*x18;
    const double x167 = 0.004704*x7;
    const double x168 = -0.010673638500000165*x12;
    const double x169 = x167 + x168;
    const double x170 = 0.0015999999999999999*x23;
    const double x171 = x170*x25;
    const double x172 = c5*x162 - s5*x135;
    const double x173 = 0.00030000000000000035*x54 + x171 + x172;
    const double x174 = 0.0015999999999999999*x27;
    const double x175 = 0.00024215999999999994*x29;
    const double x176 = c6*x142;
    const double x177 = c3*x152 - s3*x155;
    const double x178 = -0.4331*x8 + 0.0203*x6 + x12*x146 - x177;
    const double x179 = c4*x157 + s4*x160;
    const double x180 = 0.00030000000000000035*x25*x27 + 0.0006421600000000001*x42
        + 4e-05*s6*x140*x145 + 0.002880000000000001*(c5*x179 - s5*x178) - x174*x25 - x175*x44
        - x176;
    const double x181 = c4*x173 - s4*x180;
    const double x182 = -0.010673638500000165*x158 + 0.29957502400000086*x40 - 0.4331*x129
        - 0.8617949999999996*x128 + x166 - x169*x7 + x181;
    const double x183 = s2*x116;
    const double x184 = dq[0]*x183;
    const double x185 = c3*x60 - x64;
    const double x186 = -1.6018612020000011*s2;
    const double x187 = dq[0]*x186;
    const double x188 = -0.007099199999999999*c2;
    const double x189 = dq[0]*x188;
    const double x190 = 0.23391146599999968*dq[1] - x187 - x189;
    const double x191 = -0.025375000000000317*x12;
    const double x192 = -0.8617949999999996*x18;
    const double x193 = c3*x164 + s3*x182;
    const double x194 = 0.0016703999999999998*dq[0]*s2 - 0.23391146599999968*x66;
    const double x195 = 0.004704*x11;
    const double x196 = x12*x195;
    const double x197 = -0.010673638500000165*x11 + 0.29957502400000086*x18;
    const double x198 = 0.00030000000000000035*x27;
    const double x199 = x198*x68;
    const double x200 = 0.4318*x35 + 0.0934*c2*s2*x110 + x125*x66;
    const double x201 = -x200;
    const double x202 = x132*x71;
    const double x203 = 0.0015999999999999999*x95;
    const double x204 = dq[4]*x73;
    const double x205 = 4e-05*(c5*x95 + s5*x98 + x204);
    const double x206 = -0.0006421600000000001*s4*x18*x29 + 0.0004000000000000002*x24*x73
        + x175*x68;
    const double x207 = -x205 - x206;
    const double x208 = c5*x207;
    const double x209 = c4*x102 + s4*x104;
    const double x210 = -x95;
    const double x211 = x11*x7;
    const double x212 = 0.4331*x211 + 0.0203*x18*x7;
    const double x213 = -0.4331*x81 + 0.0203*x210 - x200 - x212;
    const double x214 = -0.0934*x35 + 2.0*x149 + x151;
    const double x215 = s2*s2;
    const double x216 = -0.0934*s2*x33 - x148*x215 + x154;
    const double x217 = c3*x214 + s3*x216;
    const double x218 = -0.0203*x11;
    const double x219 = -x159 - x218;
    const double x220 = x11*x146 + x18*x219;
    const double x221 = x217 + x220;
    const double x222 = 4e-05*x145;
    const double x223 = c6*x222;
    const double x224 = -c6*x68 - s6*x73;
    const double x225 = 4e-05*x139;
    const double x226 = s6*x225;
    const double x227 = x141*(c6*x73 - s6*x68);
    const double x228 = 0.0006421600000000001*x100 + c6*x141*x224 + s6*x227 - x136*x68 + x223*x84
        + x226*x84;
    const double x229 = 0.00024215999999999994*x99 - 0.002880000000000001*(c4*x213 - s4*x221)
        + x228;
    const double x230 = s5*x229;
    const double x231 = -0.010673638500000165*x81 + 0.025375000000000317*x201 + 0.0203*x209 - x166
        - x196 + x197*x7 - x199 + x202 - x203 + x208 + x230;
    const double x232 = 0.0015999999999999999*x12;
    const double x233 = 0.0015999999999999999*x25;
    const double x234 = x23*x232 - x233*x68;
    const double x235 = 0.00030000000000000035*x98 + c5*x229 - s5*x207 + x234;
    const double x236 = s3*x214;
    const double x237 = c3*x216;
    const double x238 = x12*x219 + x147;
    const double x239 = 0.00024215999999999994*x44;
    const double x240 = c6*x225;
    const double x241 = -4e-05*s6*x140*x224 - 4e-05*s6*x145*x84 + c6*x227 + x175*x85 + x239*x73
        + x240*x84;
    const double x242 = -0.0006421600000000001*x82 - 0.002880000000000001*(c5*(c4*x221 + s4*x213)
        - s5*(x236 - x237 + x238)) + x241;
    const double x243 = -0.00030000000000000035*c4*x18*x25 - 0.00030000000000000035*x12*x27
        + x232*x27 + x233*x71;
    const double x244 = -x242 - x243;
    const double x245 = x11*x130 + x11*x131 - x119*x7;
    const double x246 = -0.010673638500000165*x210 + 0.29957502400000086*x81 - 0.4331*x209
        - 0.8617949999999996*x201 + c4*x235 - s4*x244 + x245;
    const double x247 = -1.6018612020000011*x66;
    const double x248 = x112 - x247;
    const double x249 = -0.8617949999999996*x211 + x19*x7;
    const double x250 = -x11*x121 + x119*x12 + x169*x18 - x18*x197;
    const double x251 = 0.004704*x210 - 0.025375000000000317*(-x236 + x237) + 0.4331*x105
        - 0.0203*x89 + 0.8617949999999996*x217 + c4*x244 + s4*x235 + x250;
    const double x252 = -x199 + x202;
    const double x253 = -x51 + x80;
    const double x254 = -s4*x253 - x79;
    const double x255 = 0.002880000000000001*x254 + x87;
    const double x256 = s5*x255 + x77;
    const double x257 = x256 + x92;
    const double x258 = c4*x253 + x97;
    const double x259 = c5*x258 - s5*x40 + x94;
    const double x260 = -0.002880000000000001*x259 + x101;
    const double x261 = c5*x255 + x103;
    const double x262 = c4*x261 - s4*x260;
    const double x263 = x106 + x262;
    const double x264 = c3*x257 + s3*x263 + x185;
    const double x265 = c3*x263 - s3*x257 - x61;
    const double x266 = c4*x260 + s4*x261;
    const double x267 = 4e-05*(c5*x40 + s5*x258 + x204);
    const double x268 = -x206 - x267;
    const double x269 = -x40;
    const double x270 = -0.4331*x253 + 0.0203*x269 - x212;
    const double x271 = x177 + x220;
    const double x272 = 0.00024215999999999994*x259 - 0.002880000000000001*(c4*x270 - s4*x271)
        + x228;
    const double x273 = -0.0015999999999999999*x40 + c5*x268 + s5*x272 + x252;
    const double x274 = -0.010673638500000165*x253 + 0.0203*x266 - x166 - x196 + x197*x7 + x273;
    const double x275 = 0.00030000000000000035*x258 + c5*x272 - s5*x268 + x234;
    const double x276 = -0.0006421600000000001*x254 - 0.002880000000000001*(c5*(c4*x271 + s4*x270)
        - s5*(x156 + x238)) + x241;
    const double x277 = -x243 - x276;
    const double x278 = -0.010673638500000165*x269 + 0.29957502400000086*x253 - 0.4331*x266
        + c4*x275 - s4*x277 + x245;
    const double x279 = 0.004704*x269 + 0.025375000000000317*x156 + 0.4331*x262 - 0.0203*x256
        + 0.8617949999999996*x177 + c4*x277 + s4*x275 + x250;
    const double x280 = -x27;
    const double x281 = -0.002880000000000001*x280;
    const double x282 = c5*x23;
    const double x283 = -x281*x69 - x282*x75;
    const double x284 = s5*x23;
    const double x285 = -x54;
    const double x286 = -0.002880000000000001*c5*x23*x44 + 0.002880000000000001*x285 - x284*x86;
    const double x287 = c5*x283 + s5*x286;
    const double x288 = x24*x284;
    const double x289 = dq[3]*x280 + x41;
    const double x290 = c5*x289 - dq[4]*x284;
    const double x291 = 0.002880000000000001*x288 - 0.002880000000000001*x290 + x281*x44;
    const double x292 = c5*x286 - s5*x283;
    const double x293 = c4*x292 - s4*x291 - x129;
    const double x294 = c3*x293 - s3*x287;
    const double x295 = c3*x287 + s3*x293;
    const double x296 = c4*x291 + c4*x59 + s4*x292 - x57;
    const double x297 = 0.0006421600000000001*x280;
    const double x298 = 4e-05*(dq[4]*x282 + s5*x289);
    const double x299 = -0.0006421600000000001*x24*x282 + 0.00024215999999999994*c5*x23*x24
        + 0.00024215999999999994*x280*x29 - x29*x297 - x298;
    const double x300 = x141*(c6*x282 + s6*x280);
    const double x301 = c6*x280 - s6*x282;
    const double x302 = x141*x301;
    const double x303 = -0.0006421600000000001*x288 + 0.00024215999999999994*x290
        + 0.002880000000000001*x179 + c6*x302 + s6*x300 + x223*x284 + x226*x284 + x297*x44;
    const double x304 = 0.00030000000000000035*x23*x23 + c5*x299 + s5*x303 + x198*x280;
    const double x305 = 0.0203*x296 + x304;
    const double x306 = x239*x282;
    const double x307 = c6*x300;
    const double x308 = x240*x284;
    const double x309 = s6*x222;
    const double x310 = c5*x161;
    const double x311 = 0.0006421600000000001*x285 + s6*x302 + x132*x25 - x171 + x175*x284
        + x284*x309 - x306 - x307 - x308 - x310;
    const double x312 = 0.00030000000000000035*x289 + c5*x303 - s5*x299 + x233*x280;
    const double x313 = -0.4331*x296 - c4*x180 + c4*x312 - s4*x173 - s4*x311;
    const double x314 = 0.4331*x293 - 0.0203*x287 + c4*x311 + s4*x312 + x181;
    const double x315 = x44*x44;
    const double x316 = -x29;
    const double x317 = -0.002880000000000001*x315 + x316*x86;
    const double x318 = -c5*x45*x74 + c5*x46 + s5*x317 - x58;
    const double x319 = x24*x316;
    const double x320 = dq[4]*x316 - x134;
    const double x321 = -0.002880000000000001*x319 - 0.002880000000000001*x320;
    const double x322 = s5*x45;
    const double x323 = c5*x317 - x31 + x322*x74 - x47;
    const double x324 = c4*x323 - s4*x321;
    const double x325 = c3*x324 - s3*x318;
    const double x326 = c3*x318 + s3*x324;
    const double x327 = c4*x321 + s4*x323;
    const double x328 = 4e-05*x55;
    const double x329 = 0.00024215999999999994*x24*x44 - x137 - x328;
    const double x330 = 0.0006421600000000001*x319 + 0.00024215999999999994*x320 + x138*x222
        + x144*x225;
    const double x331 = c5*x329 + s5*x330 + x172;
    const double x332 = 0.0203*x327 + x331;
    const double x333 = c6*c6*x141;
    const double x334 = s6*s6*x141;
    const double x335 = 4e-05*s6*x145*x29 - 0.00024215999999999994*x315
        + 0.002880000000000001*(-c5*x178 - s5*x179) - x138*x225 - x175*x316 - x333*x44 - x334*x44;
    const double x336 = c5*x330 - s5*x329 - x163;
    const double x337 = -0.4331*x327 + c4*x336 - s4*x335;
    const double x338 = 0.4331*x324 - 0.0203*x318 + c4*x335 + s4*x336;
    const double x339 = -x139*x141;
    const double x340 = c6*x339 + x176;
    const double x341 = s5*x340;
    const double x342 = s6*x339 + x143;
    const double x343 = c5*x340;
    const double x344 = c4*x343 - s4*x342;
    const double x345 = c4*x342 + s4*x343;
    const double x346 = x0 - x1;
    const double x347 = -s3*s2 + x13;
    const double x348 = -x347;
    const double x349 = -x10 - x9;
    const double x350 = 0.025375000000000317*x348 - 0.8617949999999996*x349;
    const double x351 = s4*x349;
    const double x352 = c4*x349;
    const double x353 = c5*x352 - s5*x347;
    const double x354 = x351*x70 - x353*x75;
    const double x355 = -dq[1]*x13 + dq[1]*x15 + dq[2]*x348;
    const double x356 = -s4*x355 - x349*x78;
    const double x357 = c5*x347 + s5*x352;
    const double x358 = -x357;
    const double x359 = 0.002880000000000001*x356 + x353*x45 + x358*x86;
    const double x360 = c5*x354 + s5*x359;
    const double x361 = -x12*x350 - x20*x349 + x360;
    const double x362 = x24*x358;
    const double x363 = dq[1]*x10 + dq[1]*x9 - dq[2]*x349;
    const double x364 = -x363;
    const double x365 = c4*x355 - x349*x96;
    const double x366 = c5*x365 + dq[4]*x358 - s5*x364;
    const double x367 = -0.002880000000000001*x362 - 0.002880000000000001*x366 - x351*x45;
    const double x368 = c5*x359 - s5*x354;
    const double x369 = c4*x368 - s4*x367;
    const double x370 = x18*x350 + x20*x348 + x369;
    const double x371 = c3*x361 + s3*x370;
    const double x372 = s3*x361;
    const double x373 = 2.0*dq[0];
    const double x374 = 0.2435*x373;
    const double x375 = -x114 - x115;
    const double x376 = 0.004704*x12;
    const double x377 = 0.0015999999999999999*x364;
    const double x378 = -0.010673638500000165*x348 + 0.29957502400000086*x349;
    const double x379 = x198*x351;
    const double x380 = x132*x352;
    const double x381 = dq[0]*x215;
    const double x382 = x122*x373;
    const double x383 = -0.0934*x381 - 0.0934*x382 + s2*x124 + x126 + x374;
    const double x384 = -x383;
    const double x385 = 4e-05*(c5*x364 + dq[4]*x353 + s5*x365);
    const double x386 = 0.0006421600000000001*s4*x29*x349 - 0.0004000000000000002*x24*x353
        - x175*x351 - x385;
    const double x387 = c5*x386;
    const double x388 = c4*x367 + s4*x368;
    const double x389 = x141*(c6*x353 - s6*x351);
    const double x390 = -c6*x351 - s6*x353;
    const double x392 = 0.4318*x382;
    const double x393 = c3*x392;
    const double x394 = -0.4331*x349 + 0.0203*x348;
    const double x395 = 0.8636*c2*x16 + x146*x348 + x18*x394 - x393;
    const double x396 = x348*x7;
    const double x397 = -0.4331*x355 - 0.4331*x396 - 0.0203*x349*x7 + 0.0203*x363 - x383;
    const double x398 = 0.0006421600000000001*x362 + 0.00024215999999999994*x366
        - 0.002880000000000001*(c4*x397 - s4*x395) + c6*x141*x390 + s6*x389 - x136*x351 + x223*x357
        + x226*x357;
    const double x399 = s5*x398;
    const double x400 = -0.010673638500000165*x355 + 0.025375000000000317*x384 + 0.0203*x388
        - x131*x349 - x348*x376 - x377 + x378*x7 - x379 + x380 + x387 + x399;
    const double x401 = x349*x7;
    const double x402 = 0.8636*s2*x14 + s3*x392;
    const double x403 = -0.0006421600000000001*x356 - 4e-05*s6*x140*x390 - 4e-05*s6*x145*x357
        - 0.002880000000000001*(c5*(c4*x395 + s4*x397) - s5*(x12*x394 + x146*x349 - x402)) + c6*x389
        + x175*x358 + x239*x353 + x240*x357;
    const double x404 = 0.00030000000000000035*c4*x25*x349 + 0.00030000000000000035*x27*x347
        - x174*x347 - x233*x352 - x403;
    const double x405 = 0.00030000000000000035*x365 + c5*x398 - s5*x386 + x170*x347 - x233*x351;
    const double x406 = -0.010673638500000165*x363 + 0.010673638500000165*x401
        + 0.29957502400000086*x355 - 0.4331*x388 - 0.8617949999999996*x384 + c4*x405 - s4*x404
        + x130*x348 + x131*x348;
    const double x407 = -x186 - x188;
    const double x408 = 0.0016703999999999998*dq[1];
    const double x409 = 0.23391146599999968*dq[1];
    const double x410 = 0.004704*x363 - 0.025375000000000317*x402 + 0.4331*x369 - 0.0203*x360
        + 0.8617949999999996*(0.8636*c2*dq[0]*s3*s2 - x393) + c4*x404 + s4*x405 - x121*x348
        + x168*x349 + x169*x349 - x18*x378;
    const double x411 = 2.0*dq[1];
    const double x412 = 2.0*dq[2] + x411;
    const double x413 = c4*x70;
    const double x414 = c5*s4;
    const double x415 = -x413 - x414*x75;
    const double x416 = -x68 - x96;
    const double x417 = s5*s4;
    const double x418 = -0.002880000000000001*c5*s4*x44 + 0.002880000000000001*x416 - x417*x86;
    const double x419 = c5*x415 + s5*x418;
    const double x420 = 0.8617949999999996*x412 + x419;
    const double x421 = s3*x420;
    const double x422 = s5*x24;
    const double x423 = dq[4]*s5;
    const double x424 = x71 + x78;
    const double x425 = c5*x424 - s4*x423 - x72;
    const double x426 = c4*x45;
    const double x427 = 0.002880000000000001*s4*x422 - 0.002880000000000001*x425 + x426;
    const double x428 = s4*x427;
    const double x429 = c5*x418 - s5*x415;
    const double x430 = 0.025375000000000317*x412 + c4*x429 - x428;
    const double x431 = c3*x420 + s3*x430;
    const double x432 = -0.0934*x431;
    const double x433 = 0.8636*x65;
    const double x434 = 2.0*x124;
    const double x435 = c3*x434;
    const double x436 = -0.0203*x412;
    const double x437 = -x435 - x436;
    const double x438 = 0.0203*x12 + 2.0*x159 + x218;
    const double x439 = -x433 - x438;
    const double x440 = c6*c4 - s6*x414;
    const double x441 = x141*x440;
    const double x442 = x141*(c6*x414 + c4*s6);
    const double x443 = -0.0006421600000000001*s4*x422 + 0.00024215999999999994*x425 + c6*x441
        + c4*x136 + s6*x442 + x223*x417 + x226*x417;
    const double x444 = -0.002880000000000001*(c4*x439 - s4*x437) + x443;
    const double x445 = c5*dq[4];
    const double x446 = 4e-05*(s5*x424 + s4*x445 + x83);
    const double x447 = -0.0006421600000000001*x24*x414 + 0.00024215999999999994*c5*s4*x24
        + 0.00024215999999999994*c4*x29 - c4*x133 - x446;
    const double x448 = c5*x447 + c4*x198 + s4*x132 - x232;
    const double x449 = s5*x444 + x448;
    const double x450 = c4*x427 + s4*x429;
    const double x451 = -0.313105249*x12 + 0.0203*x450 + 2.0*x119 + x120;
    const double x452 = -0.025375000000000317*x433 + x449 + x451;
    const double x453 = 2.0*x167;
    const double x454 = 0.4331*x450;
    const double x455 = s3*x434;
    const double x456 = 0.4331*x412;
    const double x457 = -0.002880000000000001*(c5*(c4*x437 + s4*x439) - s5*(-x455 - x456));
    const double x458 = x239*x414;
    const double x459 = c6*x442;
    const double x460 = x240*x417;
    const double x461 = 0.00030000000000000035*s4*x25 + 0.0006421600000000001*x416 + s6*x441
        - s4*x233 + x175*x417 + x309*x417 - x458 - x459 - x460;
    const double x462 = -x457 + x461;
    const double x463 = 0.00030000000000000035*x424 + c4*x233 - s5*x447;
    const double x464 = c5*x444 + x463;
    const double x465 = -0.010673638500000165*x11 + 0.6126802730000008*x18 + 0.8617949999999996*x433
        + c4*x464 - s4*x462 - x168 - x453 - x454;
    const double x466 = c3*x430 - x421;
    const double x467 = -0.4318*(2.0*x192 + x191 + x450 - x90) - 0.0934*x466;
    const double x468 = 0.4331*(c4*x429 - x428) - 0.0203*x419 + x195 + x376;
    const double x469 = 0.4318*x431 + x468;
    const double x470 = -0.025375000000000317*x455 - 0.8617949999999996*x435 + c4*x462 + s4*x464;
    const double x471 = -0.0006421600000000001*x416 - 4e-05*s6*s5*s4*x145 - 4e-05*s6*x140*x440
        - 0.00024215999999999994*s5*s4*x29 + x458 + x459 + x460;
    const double x472 = -x438;
    const double x473 = -0.002880000000000001*(c4*x472 + s4*x436) + x443;
    const double x474 = s5*x473 + x448;
    const double x475 = x451 + x474;
    const double x476 = c5*x473 + x463;
    const double x477 = -0.002880000000000001*(c5*(-c4*x436 + s4*x472) + s5*x456);
    const double x478 = x461 - x477;
    const double x479 = 0.313105249*x18 + c4*x476 - s4*x478 - x168 + x197 - x453 - x454;
    const double x480 = c4*x478 + s4*x476;
    const double x481 = -c5*x86 - x281 - x322;
    const double x482 = c5*s5*x75 + s5*x481;
    const double x483 = c5*x24;
    const double x484 = c5*x23 - x445;
    const double x485 = 0.002880000000000001*x483 - 0.002880000000000001*x484;
    const double x486 = c5*x481 - s5*s5*x75;
    const double x487 = c4*x486 - s4*x485;
    const double x488 = c3*x487 - s3*x482;
    const double x489 = c3*x482 + s3*x487;
    const double x490 = c4*x485 + s4*x486;
    const double x491 = 4e-05*(s5*x23 - x423);
    const double x492 = 0.0006421600000000001*s5*x24 - 0.00024215999999999994*x422 - x491;
    const double x493 = -0.0006421600000000001*x483 + 0.00024215999999999994*x484 + c5*x223
        + c5*x226;
    const double x494 = c5*x492 + s5*x493;
    const double x495 = 0.0203*x490 + x494;
    const double x496 = c5*x493 - s5*x492 + x132 + x170;
    const double x497 = c5*x175 - c5*x240 + c5*x309 + s5*x239 + s5*x333 + s5*x334 + x297;
    const double x498 = -x174 + x198 + x497;
    const double x499 = -0.4331*x490 + c4*x496 - s4*x498;
    const double x500 = 0.4331*x487 - 0.0203*x482 + c4*x498 + s4*x496;
    const double x501 = c5*x70;
    const double x502 = -2.0*s4*x45 + s5*x413;
    const double x503 = c3*x502 + s3*x501;
    const double x504 = -c3*x501 + s3*x502;
    const double x505 = 2.0*x426 + x417*x70;
    const double x506 = 4e-05*x29;
    const double x507 = 0.00024215999999999994*x29 - x133 - x506;
    const double x508 = x136 + x239 + x333 + x334;
    const double x509 = c5*x507 + s5*x508;
    const double x510 = 0.0203*x505 + x509;
    const double x511 = c5*x508 - s5*x507;
    const double x512 = -0.4331*x505 + c4*x511;
    const double x513 = 0.4331*x502 + 0.0203*x501 + s4*x511;
    const double x514 = x223 + x226;
    const double x515 = s5*x514;
    const double x516 = 4e-05*s6*x145 - x240;
    const double x517 = c5*c4*x514 - s4*x516;
    const double x518 = c4*x516 + x414*x514;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -0.2435*(c2*(x109 + x4 - x66*x67) - c2*(3.795589999999999*ddq[1]
        - 0.10439999999999999*x5 + x4 + x61) - s2*(x108 + x63 + x65*x67) - s2*(-3.795589999999999*x5
        - 0.10439999999999999*ddq[1] + c3*x60 - x63 - x64)) - c2*(-0.4318*(0.025375000000000317*x210
        - 0.8617949999999996*x81 + x209 + x249) - 0.0934*x109 - 0.007099199999999999*x38 + c3*x231
        + dq[1]*x248 + s3*x246 + x118 + x194*x65) - c2*(-0.10439999999999999*x111 + 0.0934*x61
        - 1.6018612020000011*x36 - 0.007099199999999999*x38 + 0.23391146599999968*ddq[1] + c3*x182
        - dq[1]*x113 - x118 - x165) + s2*(3.795589999999999*x111 - 0.4318*(0.025375000000000317*x158
        - 0.8617949999999996*x40 + x129 + x191*x7 + x192*x7) - 0.0934*x185
        - 0.007099199999999999*x36 + 0.0016703999999999998*ddq[1] + dq[1]*x190 + x184 + x193)
        - s2*(0.0934*x108 - 1.6018612020000011*x38 - 0.007099199999999999*x35 + c3*x246 - s3*x231
        + x184 + x188*x33 - x194*x66);
    out[7] = 3.795589999999999*x153 - 0.10439999999999999*(0.2435*ddq[0]*s2 - x150) + 0.4318*x108
        + 0.0016703999999999998*x35 + 0.23391146599999968*x38 + s2*x110*x188 - x113*x66 - x190*x65
        + x248*x66 + x251;
    out[8] = x251;
    out[9] = x203 - x208 - x230 - x252;
    out[10] = -x242;
    out[11] = x205;
    out[12] = -0.2435*(c2*x265 - s2*x264) - c2*(-0.4318*(0.025375000000000317*x269
        - 0.8617949999999996*x253 + x249 + x266) - 0.0934*x265 + c3*x182 + c3*x274 + s3*x278 - x165)
        - s2*(0.0934*x264 + c3*x278 - s3*x274 - x193);
    out[13] = 0.4318*x264 + x279;
    out[14] = x279;
    out[15] = -x273;
    out[16] = -x276;
    out[17] = x267;
    out[18] = -0.2435*(c2*x294 - s2*x295) - c2*(-0.4318*x296 - 0.0934*x294 + c3*x305 + s3*x313)
        - s2*(0.0934*x295 + c3*x313 - s3*x305);
    out[19] = 0.4318*x295 + x314;
    out[20] = x314;
    out[21] = -x304;
    out[22] = 0.0006421600000000001*x285 + 4e-05*s6*s5*x145*x23 + 4e-05*s6*x140*x301
        + 0.00024215999999999994*s5*x23*x29 - x306 - x307 - x308 - x310;
    out[23] = x298;
    out[24] = -0.2435*(c2*x325 - s2*x326) - c2*(-0.4318*x327 - 0.0934*x325 + c3*x332 + s3*x337)
        - s2*(0.0934*x326 + c3*x337 - s3*x332);
    out[25] = 0.4318*x326 + x338;
    out[26] = x338;
    out[27] = -x331;
    out[28] = x335;
    out[29] = x328;
    out[30] = -c2*(c3*x341 + s3*x344) - s2*(c3*x344 - s3*x341);
    out[31] = x345;
    out[32] = x345;
    out[33] = -x341;
    out[34] = x342;
    out[35] = 0.0;
    out[36] = 5.8018217679508 - 0.2435*(c2*(c3*x370 - x346*x66 - x372 - x62) - s2*(x3 + x346*x65
        + x371)) - c2*(3.795589999999999*x374 - 0.4318*(0.025375000000000317*x363
        - 0.025375000000000317*x401 - 0.8617949999999996*x355 - 0.8617949999999996*x396 + x388)
        - 0.0934*(c3*x370 - x372) + c3*x400 - dq[1]*x188 + dq[1]*x407 + s3*x406 + x183 + x375*x65)
        - s2*(-0.10439999999999999*x374 + 0.0934*x371 + 1.6018612020000011*c2*dq[1]
        - 0.014198399999999998*dq[1]*s2 + c3*x406 - s3*x400 - x117 - x375*x66);
    out[37] = 0.4318*x371 - 0.007099199999999999*x381 + c2*x190 - c2*x409 - s2*x113 + s2*x408
        + x407*x66 + x410;
    out[38] = x410;
    out[39] = x377 + x379 - x380 - x387 - x399;
    out[40] = -x403;
    out[41] = x385;
    out[42] = -0.2435*(c2*(-3.795589999999999*x411 + c3*x430 - x421) - s2*(-0.10439999999999999*x411
        + x431)) - c2*(1.748114001999999*x65 - 2.0*x189 + 2.0*x409 + c3*x452 + s3*x465 - x187
        + x467) - s2*(-1.748114001999999*x66 - 0.014198399999999998*dq[0]*s2 - 2.0*x408 + c3*x465
        - s3*x452 - x247 - x432);
    out[43] = 9.496868641825 + x469 + x470;
    out[44] = x468 + x470;
    out[45] = -x449;
    out[46] = -x457 - x471;
    out[47] = x446;
    out[48] = -0.2435*(c2*x466 - s2*x431) - c2*(c3*x475 + s3*x479 + x467) - s2*(c3*x479 - s3*x475
        - x432);
    out[49] = x469 + x480;
    out[50] = 3.9804259903722 + x468 + x480;
    out[51] = -x474;
    out[52] = -x471 - x477;
    out[53] = x446;
    out[54] = -0.2435*(c2*x488 - s2*x489) - c2*(-0.4318*x490 - 0.0934*x488 + c3*x495 + s3*x499)
        - s2*(0.0934*x489 + c3*x499 - s3*x495);
    out[55] = 0.4318*x489 + x500;
    out[56] = x500;
    out[57] = 0.411645229697152 - x494;
    out[58] = x497;
    out[59] = x491;
    out[60] = -0.2435*(c2*x503 - s2*x504) - c2*(-0.4318*x505 - 0.0934*x503 + c3*x510 + s3*x512)
        - s2*(0.0934*x504 + c3*x512 - s3*x510);
    out[61] = 0.4318*x504 + x513;
    out[62] = x513;
    out[63] = -x509;
    out[64] = (2136415104677.0/5000000000000.0);
    out[65] = x506;
    out[66] = -c2*(c3*x515 + s3*x517) - s2*(c3*x517 - s3*x515);
    out[67] = x518;
    out[68] = x518;
    out[69] = -x515;
    out[70] = x516;
    out[71] = (539558133183.0/2500000000000.0);
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 267 (add 97, mul 160, div 0, calls 10)
 */
void puma560_fixed_kinetic_energy(const double q[PUMA560_FIXED_NQ],
                                  const double dq[PUMA560_FIXED_NQ],
                                  const double p[PUMA560_FIXED_NP], double out[1])
{
    (void)p;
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
    const double x18 = 0.2435*x4;
    const double x19 = 0.2435*x2;
    const double x20 = dq[4] + x17;
    const double x21 = s5*x11;
    const double x22 = c5*x14;
    const double x23 = -x21 + x22;
    const double x24 = c5*x11;
    const double x25 = s5*x14;
    const double x26 = x24 + x25;
    const double x27 = -0.0934*x4 + 0.4318*dq[1] + x18;
    const double x28 = 0.0934*x2 - x19;
    const double x29 = c3*x27 - s3*x28;
    const double x30 = c3*x28 + s3*x27;
    const double x31 = s6*x20;
    const double x32 = c6*x23;
    const double x33 = c6*x20;
    const double x34 = s6*x23;
    const double x35 = 0.0203*x1 - x29;
    const double x36 = 0.4318*c2*dq[0] + 0.0203*x7 - 0.4331*x10;
    const double x37 = 0.4331*x1 + x30;
    const double x38 = c4*x37 + s4*x36;
    const double x39 = c4*x36 - s4*x37;
    const double x40 = c5*x38 - s5*x35;
    const double x41 = c5*x35 + s5*x38;
    out[0] = 0.745381802187055*x0 + 0.5*x1*(0.066*dq[1] + 0.066*dq[2]) + 0.5*x10*(-0.066*x8
        - 0.066*x9) + 0.5*x11*(0.0013*dq[3] + 0.0013*x3 - 0.0013*x5) + 0.5*x14*(0.0018*x12
        + 0.0018*x13) + 0.5*x17*(0.0018*x15 - 0.0018*x16) + 0.5*x20*(0.0004*dq[4] + 0.0004*x15
        - 0.0004*x16) + 0.5*x23*(-0.0003*x21 + 0.0003*x22) - 0.5*x26*(-0.0003*x24 - 0.0003*x25)
        + 0.5*x7*(0.0125*dq[0]*s3*s2 - 0.0125*x3) + 0.5*(dq[5] + x26)*(4e-05*dq[5] + 4e-05*x24
        + 4e-05*x25) + 0.5*(x31 + x32)*(0.00015*x31 + 0.00015*x32) + 0.5*(x33 - x34)*(0.00015*x33
        - 0.00015*x34) + 8.7*((-0.006*x4 + 0.068*x2)*(-0.006*x4 + 0.068*x2) + (-0.006*dq[1]
        + 0.016*c2*dq[0] - x19)*(-0.006*dq[1] + 0.016*c2*dq[0] - x19) + (0.068*dq[1] - 0.016*x4
        + x18)*(0.068*dq[1] - 0.016*x4 + x18)) + 2.4*((0.4318*x2 + 0.07*x8 + 0.07*x9)*(0.4318*x2
        + 0.07*x8 + 0.07*x9) + (0.014*x8 + 0.014*x9 + x29)*(0.014*x8 + 0.014*x9 + x29) + (-0.014*x3
        + 0.014*x5 + 0.07*dq[1] + 0.07*dq[2] + x30)*(-0.014*x3 + 0.014*x5 + 0.07*dq[1] + 0.07*dq[2]
        + x30)) + 0.41*(x35*x35 + (0.019*x12 + 0.019*x13 + x39)*(0.019*x12 + 0.019*x13 + x39)
        + (-0.019*x15 + 0.019*x16 + x38)*(-0.019*x15 + 0.019*x16 + x38)) + 0.17*(x39*x39 + x40*x40
        + x41*x41) + 0.045*(x41*x41 + (-0.032*x31 - 0.032*x32 + c6*x39 - s6*x40)*(-0.032*x31
        - 0.032*x32 + c6*x39 - s6*x40) + (0.032*x33 - 0.032*x34 + c6*x40 + s6*x39)*(0.032*x33
        - 0.032*x34 + c6*x40 + s6*x39)) + 0.065*s2*s2*x0 + 0.262*c2*c2*x0
        + 0.10291299543*dq[5]*dq[5] + 0.0905260637575*dq[4]*dq[4] + 2.6466231790125*dq[1]*dq[1]
        + 0.1011768471868*dq[3]*dq[3] + 0.431212815623655*dq[2]*dq[2];
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 42 (add 13, mul 22, div 0, calls 7)
 */
void puma560_fixed_potential_energy(const double q[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP], double out[1])
{
    (void)p;
    double s5, c5;
    robogen_sincos(q[4], &s5, &c5);
    const double c4 = robogen_cos(q[3]);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = 0.4318*s2;
    const double x1 = c3*c2 - s3*s2;
    const double x2 = -x1;
    const double x3 = -c3*s2 - c2*s3;
    const double x4 = -0.0203*x3 - 0.4331*x2 - x0;
    const double x5 = 9.81*x4;
    out[0] = -0.82*(0.18639*x1 - x5) - 0.09*(-0.31392000000000003*(c5*x1 + c4*s5*x3) - x5)
        + 3.3354000000000004*x4 - 17.4*(0.05886*c2 + 0.66708*s2) - 4.8*(9.81*x0
        + 0.6867000000000001*x2);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void puma560_fixed_drive_constants(const double p[PUMA560_FIXED_NP],
                                   double out[PUMA560_FIXED_NQ*6])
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
 *   column's parameter]; column j is the parameter PUMA560_FIXED_REG_* = j (the table above)
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x84, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1498 (add 573, mul 909, div 0, calls 16)
 */
void puma560_fixed_regressor(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                             const double ddq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                             double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NR])
{
    (void)p;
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
    const double x1 = 9.81*s2 + 0.2435*x0;
    const double x2 = -c2*x1;
    const double x3 = 9.81*c2;
    const double x4 = -0.2435*ddq[0]*s2 + x3;
    const double x5 = -x4;
    const double x6 = dq[0]*dq[0];
    const double x7 = 0.2435*x6;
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
    const double x24 = 0.2435*x19 + 0.4318*ddq[1] + 0.4318*x9 + 0.0934*x20 + 0.0934*x21 - x3;
    const double x25 = dq[0]*s2;
    const double x26 = 0.4318*dq[1] - 0.0934*x25;
    const double x27 = -0.4318*x13 - 0.0934*x23 - dq[1]*x26 - x1;
    const double x28 = c3*x27 + s3*x24;
    const double x29 = s3*x28;
    const double x30 = c3*x24 - s3*x27;
    const double x31 = c3*x30 + x29;
    const double x32 = 0.4318*x23 - 0.0934*x13 + x25*x26 + x7;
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
    const double x84 = -0.4331*x39 + 0.0203*x44;
    const double x85 = 0.4331*x43 - 0.0203*x40 + x30 - x39*x84;
    const double x86 = 0.4331*x40 + 0.0203*x43 + x28 + x44*x84;
    const double x87 = -0.4331*x63 - 0.4331*x73 - 0.0203*x39*x42 + 0.0203*x80 - x32;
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
    const double x99 = 0.4331*x98;
    const double x100 = 0.4331*x93 - 0.0203*x85;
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
    const double x119 = -0.4331*x118 - s4*x85;
    const double x120 = 0.0203*x118 - x90;
    const double x121 = 0.4331*x115 - 0.0203*x108 + c4*x85;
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
    const double x136 = -0.4331*x134 + c4*x135;
    const double x137 = 0.0203*x134 + x88;
    const double x138 = 0.4331*x131 - 0.0203*x124 + s4*x135;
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
    const double x149 = -0.0203*x148;
    const double x150 = -x90;
    const double x151 = -0.4331*x148 + c4*x150 - x96;
    const double x152 = s4*x150;
    const double x153 = 0.4331*x145 - 0.0203*x141 + x152 + x89;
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
    const double x197 = 0.4331*x196;
    const double x198 = 0.4331*x193 - 0.0203*x188;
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
    const double x217 = 0.0203*x216 - x215;
    const double x218 = s4*x186;
    const double x219 = -0.4331*x216 - c4*s5*x150 - x218;
    const double x220 = c4*x186;
    const double x221 = 0.4331*x212 - 0.0203*x207 - s5*x152 + x220;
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
    const double x236 = 0.0203*x235 - x234;
    const double x237 = -x183;
    const double x238 = -0.4331*x235 + c5*c4*x90 - s4*x237;
    const double x239 = 0.4331*x231 - 0.0203*x227 + c5*x91 + c4*x237;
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
    const double x255 = 0.0203*x252 + x254;
    const double x256 = c5*x185;
    const double x257 = -x184 + x256;
    const double x258 = -0.4331*x252 + c4*x257;
    const double x259 = 0.4331*x249 - 0.0203*x244 + s4*x257;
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
    const double x314 = 0.4331*x313;
    const double x315 = 0.4331*x310 - 0.0203*x306;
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
    const double x341 = 0.0203*x340 - x337 + x339;
    const double x342 = -s6*x187 - s5*x338;
    const double x343 = -0.4331*x340 - c6*x218 + c4*x342;
    const double x344 = 0.4331*x334 - 0.0203*x331 + c6*x220 + s4*x342;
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
    const double x363 = 0.0203*x361 + x362;
    const double x364 = s6*x185;
    const double x365 = c6*x256 - s5*x302;
    const double x366 = -0.4331*x361 + c4*x365 - s4*x364;
    const double x367 = 0.4331*x358 - 0.0203*x355 + c4*x364 + s4*x365;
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
    const double x385 = 0.0203*x384 - x383;
    const double x386 = s6*x338 + x303;
    const double x387 = -0.4331*x384 + c5*c4*x382 - s4*x386;
    const double x388 = 0.4331*x379 - 0.0203*x376 + c5*s4*x382 + c4*x386;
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
    const double x443 = puma560_fixed_sign(dq[0]);
    const double x444 = puma560_fixed_sign(dq[1]);
    const double x445 = puma560_fixed_sign(dq[2]);
    const double x446 = puma560_fixed_sign(dq[3]);
    const double x447 = puma560_fixed_sign(dq[4]);
    const double x448 = puma560_fixed_sign(dq[5]);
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
    out[60] = -0.2435*(-s2*x5 + x2);
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = -0.2435*(c2*(-x11 - x13) - x10) - c2*x7;
    out[67] = x5;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = -0.2435*(c2*x14 - s2*(-x11 - x16)) + s2*x7;
    out[73] = x1;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = -0.2435*(-ddq[0]*x12 - ddq[0]*x15) - s2*x4 - x2;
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
    out[120] = -0.2435*(c2*x35 - s2*x31) - 0.0934*s2*x31 - c2*(-0.4318*x33 - 0.0934*x35);
    out[121] = 0.4318*x31;
    out[122] = 0.0;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -0.2435*(c2*x47 - s2*x46) - c2*(-0.4318*x53 - 0.0934*x47 + c3*x32) - s2*(0.0934*x46
        - s3*x32);
    out[127] = 0.4318*x46 + x30;
    out[128] = x30;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -0.2435*(c2*x62 - s2*x61) - c2*(-0.4318*(-x44*x54 + x63) - 0.0934*x62 + s3*x33)
        - s2*(0.0934*x61 + c3*x33);
    out[133] = 0.4318*x61 - x28;
    out[134] = -x28;
    out[135] = 0.0;
    out[136] = 0.0;
    out[137] = 0.0;
    out[138] = -0.2435*(c2*x67 - s2*x68) - c2*(-0.4318*(x38*x39 - x70) - 0.0934*x67 + s3*x69 + x34)
        - s2*(0.0934*x68 + c3*x69 - x29);
    out[139] = 0.4318*x68;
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
    out[180] = -0.2435*(c2*x94 - s2*x95) - c2*(-0.4318*x98 - 0.0934*x94 + 0.0203*c3*x98 - s3*x99)
        - s2*(0.0934*x95 - 0.0203*s3*x98 - c3*x99);
    out[181] = 0.4318*x95 + x100;
    out[182] = x100;
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = -0.2435*(c2*x116 - s2*x117) - c2*(-0.4318*x118 - 0.0934*x116 + c3*x120 + s3*x119)
        - s2*(0.0934*x117 + c3*x119 - s3*x120);
    out[187] = 0.4318*x117 + x121;
    out[188] = x121;
    out[189] = x90;
    out[190] = 0.0;
    out[191] = 0.0;
    out[192] = -0.2435*(c2*x132 - s2*x133) - c2*(-0.4318*x134 - 0.0934*x132 + c3*x137 + s3*x136)
        - s2*(0.0934*x133 + c3*x136 - s3*x137);
    out[193] = 0.4318*x133 + x138;
    out[194] = x138;
    out[195] = -x88;
    out[196] = 0.0;
    out[197] = 0.0;
    out[198] = -0.2435*(c2*x146 - s2*x147) - c2*(-0.4318*x148 - 0.0934*x146 - c3*x149 + s3*x151)
        - s2*(0.0934*x147 + c3*x151 + s3*x149);
    out[199] = 0.4318*x147 + x153;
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
    out[240] = -0.2435*(c2*x194 - s2*x195) - c2*(-0.4318*x196 - 0.0934*x194 + 0.0203*c3*x196
        - s3*x197) - s2*(0.0934*x195 - 0.0203*s3*x196 - c3*x197);
    out[241] = 0.4318*x195 + x198;
    out[242] = x198;
    out[243] = 0.0;
    out[244] = 0.0;
    out[245] = 0.0;
    out[246] = -0.2435*(c2*x213 - s2*x214) - c2*(-0.4318*x216 - 0.0934*x213 + c3*x217 + s3*x219)
        - s2*(0.0934*x214 + c3*x219 - s3*x217);
    out[247] = 0.4318*x214 + x221;
    out[248] = x221;
    out[249] = x215;
    out[250] = x186;
    out[251] = 0.0;
    out[252] = -0.2435*(c2*x232 - s2*x233) - c2*(-0.4318*x235 - 0.0934*x232 + c3*x236 + s3*x238)
        - s2*(0.0934*x233 + c3*x238 - s3*x236);
    out[253] = 0.4318*x233 + x239;
    out[254] = x239;
    out[255] = x234;
    out[256] = x237;
    out[257] = 0.0;
    out[258] = -0.2435*(c2*x250 - s2*x251) - c2*(-0.4318*x252 - 0.0934*x250 + c3*x255 + s3*x258)
        - s2*(0.0934*x251 + c3*x258 - s3*x255);
    out[259] = 0.4318*x251 + x259;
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
    out[300] = -0.2435*(c2*x311 - s2*x312) - c2*(-0.4318*x313 - 0.0934*x311 + 0.0203*c3*x313
        - s3*x314) - s2*(0.0934*x312 - 0.0203*s3*x313 - c3*x314);
    out[301] = 0.4318*x312 + x315;
    out[302] = x315;
    out[303] = 0.0;
    out[304] = 0.0;
    out[305] = 0.0;
    out[306] = -0.2435*(c2*x335 - s2*x336) - c2*(-0.4318*x340 - 0.0934*x335 + c3*x341 + s3*x343)
        - s2*(0.0934*x336 + c3*x343 - s3*x341);
    out[307] = 0.4318*x336 + x344;
    out[308] = x344;
    out[309] = x337 - x339;
    out[310] = c6*x186;
    out[311] = x304;
    out[312] = -0.2435*(c2*x359 - s2*x360) - c2*(-0.4318*x361 - 0.0934*x359 + c3*x363 + s3*x366)
        - s2*(0.0934*x360 + c3*x366 - s3*x363);
    out[313] = 0.4318*x360 + x367;
    out[314] = x367;
    out[315] = -x362;
    out[316] = x364;
    out[317] = -x302;
    out[318] = -0.2435*(c2*x380 - s2*x381) - c2*(-0.4318*x384 - 0.0934*x380 + c3*x385 + s3*x387)
        - s2*(0.0934*x381 + c3*x387 - s3*x385);
    out[319] = 0.4318*x381 + x388;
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
 *   column j is the base parameter PUMA560_FIXED_BASE_* = j (the table above)
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x58, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1072 (add 408, mul 648, div 0, calls 16)
 */
void puma560_fixed_base_regressor(const double q[PUMA560_FIXED_NQ],
                                  const double dq[PUMA560_FIXED_NQ],
                                  const double ddq[PUMA560_FIXED_NQ],
                                  const double p[PUMA560_FIXED_NP],
                                  double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NB])
{
    (void)p;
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
    const double x1 = 0.2435*x0;
    const double x2 = c2*s2;
    const double x3 = x0*x2;
    const double x4 = s2*(ddq[1] + x3);
    const double x5 = dq[1]*dq[1];
    const double x6 = c2*c2*x0;
    const double x7 = 9.81*c2;
    const double x8 = -ddq[1] + x3;
    const double x9 = s2*s2*x0;
    const double x10 = c2*ddq[0];
    const double x11 = 0.2435*x10 + 9.81*s2;
    const double x12 = dq[0]*dq[1];
    const double x13 = ddq[0]*s2;
    const double x14 = c2*x12;
    const double x15 = -x13 - x14;
    const double x16 = -x5;
    const double x17 = dq[0]*dq[1]*s2 - x10;
    const double x18 = dq[0]*s2;
    const double x19 = -0.0934*x18 + 0.4318*dq[1];
    const double x20 = -0.0934*x6 + 0.4318*x17 + x1 + x18*x19;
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
    const double x38 = 0.2435*x13 + 0.0934*x14 + 0.0934*x15 + 0.4318*ddq[1] + 0.4318*x3 - x7;
    const double x39 = -0.0934*x17 - 0.4318*x6 - dq[1]*x19 - x11;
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
    const double x82 = -0.4331*x23 + 0.0203*x28;
    const double x83 = 0.4331*x27 - 0.0203*x24 - x23*x82 + x40;
    const double x84 = c4*x78 + s4*x76;
    const double x85 = -0.4331*x84 - s4*x83;
    const double x86 = 0.4331*x24 + 0.0203*x27 + x28*x82 + x52;
    const double x87 = -0.4331*x51 - 0.4331*x55 - 0.0203*x23*x26 - 0.0203*x36 - x20;
    const double x88 = c4*x87 - s4*x86;
    const double x89 = 0.0203*x84 - x88;
    const double x90 = 0.4331*x79 - 0.0203*x72 + c4*x83;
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
    const double x105 = -0.4331*x103 + c4*x104;
    const double x106 = c4*x86 + s4*x87;
    const double x107 = 0.0203*x103 + x106;
    const double x108 = 0.4331*x100 - 0.0203*x93 + s4*x104;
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
    const double x153 = 0.0203*x152 - x151;
    const double x154 = s5*x150;
    const double x155 = c5*x104 + s5*x106;
    const double x156 = -x155;
    const double x157 = s4*x156;
    const double x158 = -0.4331*x152 - c4*x154 - x157;
    const double x159 = c4*x156;
    const double x160 = 0.4331*x147 - 0.0203*x142 - s4*x154 + x159;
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
    const double x175 = 0.0203*x174 - x173;
    const double x176 = c5*x106 - s5*x104;
    const double x177 = -x176;
    const double x178 = -0.4331*x174 + c5*c4*x88 - s4*x177;
    const double x179 = 0.4331*x170 - 0.0203*x166 + c5*s4*x88 + c4*x177;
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
    const double x241 = 0.0203*x240 - x236 + x239;
    const double x242 = -c5*x235 - s5*x238;
    const double x243 = -0.4331*x240 - c6*x157 + c4*x242;
    const double x244 = 0.4331*x232 - 0.0203*x229 + c6*x159 + s4*x242;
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
    const double x265 = 0.0203*x261 + x264;
    const double x266 = s6*x155;
    const double x267 = c5*x262 - s5*x263;
    const double x268 = -0.4331*x261 + c4*x267 - s4*x266;
    const double x269 = 0.4331*x258 - 0.0203*x255 + c4*x266 + s4*x267;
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
    const double x315 = puma560_fixed_sign(dq[0]);
    const double x316 = puma560_fixed_sign(dq[1]);
    const double x317 = puma560_fixed_sign(dq[2]);
    const double x318 = puma560_fixed_sign(dq[3]);
    const double x319 = puma560_fixed_sign(dq[4]);
    const double x320 = puma560_fixed_sign(dq[5]);
    out[0] = ddq[0];
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -0.2435*(c2*(-x5 - x6) - x4) - c2*x1;
    out[7] = 0.2435*ddq[0]*s2 - x7;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = -0.2435*(c2*x8 - s2*(-x5 - x9)) + s2*x1;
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
    out[48] = -0.2435*(c2*x31 - s2*x30) - c2*(-0.0934*x31 - 0.4318*x37 + c3*x20) - s2*(0.0934*x30
        - s3*x20);
    out[49] = 0.4318*x30 + x40;
    out[50] = x40;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = -0.2435*(c2*x50 - s2*x49) - c2*(-0.0934*x50 - 0.4318*(-x28*x42 + x51) + s3*x41)
        - s2*(0.0934*x49 + c3*x41);
    out[55] = 0.4318*x49 - x52;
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
    out[90] = -0.2435*(c2*x80 - s2*x81) - c2*(-0.0934*x80 - 0.4318*x84 + c3*x89 + s3*x85)
        - s2*(0.0934*x81 + c3*x85 - s3*x89);
    out[91] = 0.4318*x81 + x90;
    out[92] = x90;
    out[93] = x88;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = -0.2435*(c2*x101 - s2*x102) - c2*(-0.0934*x101 - 0.4318*x103 + c3*x107 + s3*x105)
        - s2*(0.0934*x102 + c3*x105 - s3*x107);
    out[97] = 0.4318*x102 + x108;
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
    out[132] = -0.2435*(c2*x148 - s2*x149) - c2*(-0.0934*x148 - 0.4318*x152 + c3*x153 + s3*x158)
        - s2*(0.0934*x149 + c3*x158 - s3*x153);
    out[133] = 0.4318*x149 + x160;
    out[134] = x160;
    out[135] = x151;
    out[136] = x156;
    out[137] = 0.0;
    out[138] = -0.2435*(c2*x171 - s2*x172) - c2*(-0.0934*x171 - 0.4318*x174 + c3*x175 + s3*x178)
        - s2*(0.0934*x172 + c3*x178 - s3*x175);
    out[139] = 0.4318*x172 + x179;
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
    out[174] = -0.2435*(c2*x233 - s2*x234) - c2*(-0.0934*x233 - 0.4318*x240 + c3*x241 + s3*x243)
        - s2*(0.0934*x234 + c3*x243 - s3*x241);
    out[175] = 0.4318*x234 + x244;
    out[176] = x244;
    out[177] = x236 - x239;
    out[178] = c6*x156;
    out[179] = x237;
    out[180] = -0.2435*(c2*x259 - s2*x260) - c2*(-0.0934*x259 - 0.4318*x261 + c3*x265 + s3*x268)
        - s2*(0.0934*x260 + c3*x268 - s3*x265);
    out[181] = 0.4318*x260 + x269;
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

void puma560_fixed_jacobian_det(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                                double out[1])
{
    static const int rows[PUMA560_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_FIXED_NQ];
    double a[PUMA560_FIXED_NTASK * PUMA560_FIXED_NTASK];
    int i, j;
    puma560_fixed_jacobian(q, p, jac);
    for (j = 0; j < PUMA560_FIXED_NTASK; ++j) {
        for (i = 0; i < PUMA560_FIXED_NTASK; ++i) {
            a[i + PUMA560_FIXED_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    out[0] = robogen_lu_det(PUMA560_FIXED_NTASK, a);
}

void puma560_fixed_manipulability(const double q[PUMA560_FIXED_NQ],
                                  const double p[PUMA560_FIXED_NP], double out[1])
{
    static const int rows[PUMA560_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * PUMA560_FIXED_NQ];
    double gram[PUMA560_FIXED_NTASK * PUMA560_FIXED_NTASK];
    double w = 1.0;
    int i;
    puma560_fixed_jacobian(q, p, jac);
    robogen_row_gram(PUMA560_FIXED_NTASK, rows, PUMA560_FIXED_NQ, jac, 0.0, gram);
    if (robogen_cholesky(PUMA560_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < PUMA560_FIXED_NTASK; ++i) {
        w *= gram[i + PUMA560_FIXED_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, tip to base
 * (13 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void puma560_fixed_forward_dynamics_unchecked(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                                                     const double tau[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                                                     double out[PUMA560_FIXED_NQ], double pivots[PUMA560_FIXED_NQ])
{
    (void)p;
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
    const double x0 = -0.002880000000000001*s5;
    const double x1 = s4*x0;
    const double x2 = 2.0*x1;
    const double x3 = 0.0934*x2;
    const double x4 = c4*x0;
    const double x5 = 0.0406*x4;
    const double x6 = s5*s5;
    const double x7 = c5*c5;
    const double x8 = 0.0015999999999999999 + 0.00024215999999999994*x6 + 4e-05*x7;
    const double x9 = x5 + x8;
    const double x10 = -0.002880000000000001*c5;
    const double x11 = -0.0203*x10;
    const double x12 = 0.00020215999999999995*c5*s5;
    const double x13 = -x12;
    const double x14 = 0.4331*x4 + c4*x13;
    const double x15 = -0.010673638500000165 - x11 - x14;
    const double x16 = c3*x15;
    const double x17 = -s3*x9 + x16;
    const double x18 = s3*x15;
    const double x19 = s4*s4;
    const double x20 = 0.4331*x10;
    const double x21 = -2.0*x20;
    const double x22 = c4*c4;
    const double x23 = 0.00030000000000000035 + 0.00024215999999999994*x7 + 4e-05*x6;
    const double x24 = 0.29957502400000086 + 0.0006421600000000001*x19 + x21 + x22*x23;
    const double x25 = c3*x24 - x18;
    const double x26 = -0.8617949999999996 + x10;
    const double x27 = -0.025375000000000317 - x4;
    const double x28 = s3*x27;
    const double x29 = c3*x26 + x28;
    const double x30 = -0.007099199999999999 - 0.4318*x29 + c3*x17 + s3*x25;
    const double x31 = c3*x27;
    const double x32 = -s3*x26 + x31;
    const double x33 = 0.8636*x32;
    const double x34 = 0.4331*x1;
    const double x35 = 0.004704 + s4*x12 - x34;
    const double x36 = 0.0006421600000000001*s4;
    const double x37 = -0.0203*x0;
    const double x38 = c4*s4*x23 - c4*x36 + s4*x37;
    const double x39 = c3*x35 + s3*x38;
    const double x40 = s3*x35;
    const double x41 = -0.2435*(c2*(-0.10439999999999999 - x29) - s2*(3.795589999999999 + x32))
        - c2*(0.0934*x29 + 0.0016703999999999998 + x39) - s2*(0.0934*x32 + 0.4318*x1
        + 0.23391146599999968 + c3*x38 - x40);
    const double x42 = -x26;
    const double x43 = c3*x42 - x28;
    const double x44 = s3*x42 + x31;
    const double x45 = -0.2435*(c2*x43 - s2*x44) - c2*(-0.0934*x43 + x39) - s2*(0.0934*x44 + c3*x38
        - x40);
    const double x46 = c3*x0;
    const double x47 = s3*x0;
    const double x48 = -0.0934*s4;
    const double x49 = 5.8464000000000015e-05*c4*s5 - x8;
    const double x50 = -0.2435*(c2*s4*x46 - s4*s2*x47) - c2*(0.4318*x4 + c3*x49 + s3*x14 + x46*x48)
        - s2*(c3*x14 - s3*x49 - x47*x48);
    const double x51 = c4*x10;
    const double x52 = -0.002880000000000001*s5*s3 - c3*x51;
    const double x53 = -s3*x51 - x46;
    const double x54 = s4*x11;
    const double x55 = s4*x20 - x36;
    const double x56 = 0.4318*s4;
    const double x57 = -0.2435*(c2*x52 - s2*x53) - c2*(-0.0934*x52 + c3*x54 + s3*x55 + x10*x56)
        - s2*(0.0934*x53 + c3*x55 - s3*x54);
    const double x58 = 4e-05*c5;
    const double x59 = 4e-05*s5;
    const double x60 = -c2*(4e-05*c4*s5*s3 - c3*x58) - s2*(c4*c3*x59 + s3*x58);
    const double x61 = 0.0006421600000000001*x22 + 0.313105249 + x19*x23 + x21 + x5;
    const double x62 = 0.4318*x44 + x61;
    const double x63 = s4*x13 + x34;
    const double x64 = x47*x56 + x63;
    const double x65 = -0.0006421600000000001*c4 + c4*x20 + x37;
    const double x66 = 0.4318*x53 - x65;
    const double x67 = s4*x59;
    const double x68 = -x65;
    const double x69 = puma560_fixed_sign(dq[0]);
    const double x70 = dq[1]*dq[1];
    const double x71 = c2*dq[0];
    const double x72 = dq[0]*s2;
    const double x73 = -0.10439999999999999*x72 + 3.795589999999999*x71;
    const double x74 = dq[1] + dq[2];
    const double x75 = x74*x74;
    const double x76 = c3*x72;
    const double x77 = s3*x71;
    const double x78 = -x76 - x77;
    const double x79 = c3*x71;
    const double x80 = s3*x72;
    const double x81 = x79 - x80;
    const double x82 = -x81;
    const double x83 = -0.8617949999999996*x78 + 0.025375000000000317*x82;
    const double x84 = c4*x74 - s4*x78;
    const double x85 = dq[4] + x84;
    const double x86 = dq[3] + x81;
    const double x87 = c4*x78 + s4*x74;
    const double x88 = c5*x87 - s5*x86;
    const double x89 = 0.002880000000000001*x85*x85 + 0.002880000000000001*x88*x88;
    const double x90 = -dq[1]*x79 + dq[1]*x80 + dq[2]*x82;
    const double x91 = -dq[3]*x87 - s4*x90;
    const double x92 = c5*x86 + s5*x87;
    const double x93 = -x92;
    const double x94 = x88*x93;
    const double x95 = 0.002880000000000001*x91 - 0.002880000000000001*x94;
    const double x96 = 0.8617949999999996*x75 + c5*x89 + s5*x95 - x78*x83;
    const double x97 = x85*x93;
    const double x98 = dq[1]*x76 + dq[1]*x77 - dq[2]*x78;
    const double x99 = -x98;
    const double x100 = c4*x90 + dq[3]*x84;
    const double x101 = c5*x100 + dq[4]*x93 - s5*x99;
    const double x102 = -0.002880000000000001*x101 - 0.002880000000000001*x97;
    const double x103 = s4*x102;
    const double x104 = c5*x95 - s5*x89;
    const double x105 = 0.025375000000000317*x75 + c4*x104 - x103 + x82*x83;
    const double x106 = c3*x96 + s3*x105;
    const double x107 = s3*x96;
    const double x108 = dq[0]*dq[0];
    const double x109 = 0.2435*x108;
    const double x110 = 0.007099199999999999*x72 + 0.0016703999999999998*dq[1];
    const double x111 = -0.0016703999999999998*x71 - 0.23391146599999968*x72
        + 1.748114001999999*dq[1];
    const double x112 = 0.29957502400000086*x78 - 0.010673638500000165*x82;
    const double x113 = 0.4318*dq[1];
    const double x114 = c2*c2*x108;
    const double x115 = -0.0934*x72 + x113;
    const double x116 = -0.0934*x114 + x109 + x113*x72 + x115*x72;
    const double x117 = -x116;
    const double x118 = c4*x102 + s4*x104;
    const double x119 = 0.004704*x82 + 0.313105249*x74;
    const double x120 = 4e-05*(c5*x99 + dq[4]*x88 + s5*x100);
    const double x121 = -0.0004000000000000002*x85*x88 - x120;
    const double x122 = dq[5] + x92;
    const double x123 = 4e-05*x122;
    const double x124 = x123*(c6*x88 + s6*x85);
    const double x125 = c6*x85 - s6*x88;
    const double x126 = 0.0203*x82 - 0.4331*x78;
    const double x127 = 9.81*c2;
    const double x128 = 0.4318*c2*s2*x108 - x127;
    const double x129 = 9.81*s2;
    const double x130 = -0.0934*dq[0]*dq[1]*s2 - 0.4318*x114 - dq[1]*x115 - x129;
    const double x131 = c3*x130 + s3*x128;
    const double x132 = 0.0203*x75 + x126*x82 + x131;
    const double x133 = x74*x82;
    const double x134 = -0.0203*x74*x78 + 0.0203*x98 - 0.4331*x133 - 0.4331*x90 - x116;
    const double x135 = -0.002880000000000001*(c4*x134 - s4*x132) + 0.0006421600000000001*x97
        + 0.00024215999999999994*x101 + c6*x123*x125 + s6*x124;
    const double x136 = 0.00030000000000000035*x84*x87 - 0.0015999999999999999*x99 + c5*x121
        + s5*x135;
    const double x137 = 0.025375000000000317*x117 + 0.0203*x118 - 0.010673638500000165*x90
        + x112*x74 - x119*x78 + x136;
    const double x138 = 0.004704*x74 - 0.010673638500000165*x78;
    const double x139 = 0.0015999999999999999*x86;
    const double x140 = c3*x128 - s3*x130;
    const double x141 = -0.002880000000000001*(c5*(c4*x132 + s4*x134) - s5*(-0.4331*x75 + x126*x78
        - x140)) - 0.0006421600000000001*x91 + 0.00024215999999999994*x94 - 4e-05*s6*x122*x125
        + c6*x124;
    const double x142 = 0.00030000000000000035*x86*x87 - x139*x87 - x141;
    const double x143 = 0.00030000000000000035*x100 + c5*x135 - s5*x121 + x139*x84;
    const double x144 = 0.29957502400000086*x90 - 0.8617949999999996*x117 - 0.4331*x118
        - 0.010673638500000165*x98 + c4*x143 - s4*x142 + x119*x82 - x138*x74;
    const double x145 = -0.007099199999999999*x71;
    const double x146 = 0.23391146599999968*dq[1] + 1.6018612020000011*x72 - x145;
    const double x147 = puma560_fixed_sign(dq[1]);
    const double x148 = 0.8617949999999996*x131 - 0.025375000000000317*x140 + 0.004704*x98
        - 0.0203*(c5*x89 + s5*x95) + 0.4331*(c4*x104 - x103) + c4*x142 + s4*x143 - x112*x82
        + x138*x78;
    const double x149 = puma560_fixed_sign(dq[2]);
    const double x150 = puma560_fixed_sign(dq[3]);
    const double x151 = puma560_fixed_sign(dq[4]);
    const double x152 = puma560_fixed_sign(dq[5]);
    const double fd_m0_0 = -0.2435*x2 + 4.294245869374112 - c2*(-c2*(c3*(c3*x9 + x18) + s3*(s3*x24
        + x16) + x3 + x33) - s2*x30) - s2*(-c2*x30 - s2*(-1.6018612020000011 + c3*x25 - s3*x17
        + x3));
    const double fd_m1_0 = x41;
    const double fd_m2_0 = x45;
    const double fd_m3_0 = x50;
    const double fd_m4_0 = x57;
    const double fd_m5_0 = x60;
    const double fd_m1_1 = 6.502360360024999 + x33 + x61;
    const double fd_m2_1 = x62;
    const double fd_m3_1 = x64;
    const double fd_m4_1 = x66;
    const double fd_m5_1 = x67;
    const double fd_m2_2 = 0.86242563124731 + x61;
    const double fd_m3_2 = x63;
    const double fd_m4_2 = x68;
    const double fd_m5_2 = x67;
    const double fd_m3_3 = 0.2023536943736 + x8;
    const double fd_m5_3 = x58;
    const double fd_m4_4 = 0.181694287515;
    const double fd_m5_5 = 0.20586599086;
    const double fd_h0 = -0.2435*(c2*(-3.795589999999999*x70 + c3*x105 - x107 - x71*x73)
        - s2*(-0.10439999999999999*x70 + x106 + x72*x73)) - 1.252222*x69*x69 + 25.9836065*x69
        + 5.8018217679508*dq[0] - c2*(-0.0934*(c3*x105 - x107) - 0.4318*(-0.8617949999999996*x133
        - 0.8617949999999996*x90 - 0.025375000000000317*x74*x78 + 0.025375000000000317*x98 + x118)
        + 3.795589999999999*x109 + c3*x137 - dq[1]*x145 + dq[1]*x146 + s3*x144 + x111*x72)
        - s2*(0.0934*x106 - 0.007099199999999999*dq[0]*dq[1]*s2 - 0.10439999999999999*x109
        + 1.6018612020000011*dq[1]*x71 + c3*x144 - dq[1]*x110 - s3*x137 - x111*x71);
    const double fd_h1 = 0.4318*x106 + 0.0016703999999999998*dq[1]*x72
        - 0.23391146599999968*dq[1]*x71 + 0.10439999999999999*x129 - 3.795589999999999*x127
        + 2.9649125*x147*x147 + 10.6197775*x147 + 9.496868641825*dq[1] - x110*x72 + x146*x71 + x148;
    const double fd_h2 = 0.72503505*x149*x149 + 6.36419655*x149 + 3.9804259903722*dq[2] + x148;
    const double fd_h3 = -0.21670374*x150*x150 + 1.06831142*x150 + 0.411645229697152*dq[3] - x136;
    const double fd_h4 = -0.18843826*x151*x151 + 0.85444524*x151 + 0.4272830209354*dq[4] - x141;
    const double fd_h5 = -0.25076322*x152*x152 + 0.55443978*x152 + 0.2158232532732*dq[5] + x120;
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

int puma560_fixed_forward_dynamics(const double q[PUMA560_FIXED_NQ],
                                   const double dq[PUMA560_FIXED_NQ],
                                   const double tau[PUMA560_FIXED_NQ],
                                   const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ])
{
    double pivots[PUMA560_FIXED_NQ];
    int i, status = PUMA560_FIXED_OK;
    if (!robogen_all_finite(PUMA560_FIXED_NQ, q) || !robogen_all_finite(PUMA560_FIXED_NQ, dq)
        || !robogen_all_finite(PUMA560_FIXED_NQ, tau)) {
        status = PUMA560_FIXED_BAD_INPUT;
    } else {
        puma560_fixed_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(PUMA560_FIXED_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = PUMA560_FIXED_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = PUMA560_FIXED_NOT_FINITE;
            break;
        }
    }
    if (status != PUMA560_FIXED_OK) {
        for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int puma560_fixed_forward_dynamics_derivatives(const double q[PUMA560_FIXED_NQ],
                                               const double dq[PUMA560_FIXED_NQ],
                                               const double tau[PUMA560_FIXED_NQ],
                                               const double p[PUMA560_FIXED_NP],
                                               double out[3*PUMA560_FIXED_NQ*PUMA560_FIXED_NQ])
{
    double mass_bias[PUMA560_FIXED_NQ * (PUMA560_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + PUMA560_FIXED_NQ * PUMA560_FIXED_NQ;
    double ddq[PUMA560_FIXED_NQ];
    int i, k, status = PUMA560_FIXED_OK;
    if (!robogen_all_finite(PUMA560_FIXED_NQ, q) || !robogen_all_finite(PUMA560_FIXED_NQ, dq)
        || !robogen_all_finite(PUMA560_FIXED_NQ, tau)) {
        status = PUMA560_FIXED_BAD_INPUT;
    } else {
        puma560_fixed_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(PUMA560_FIXED_NQ * (PUMA560_FIXED_NQ + 1), mass_bias)) {
            status = PUMA560_FIXED_NOT_FINITE;
        } else if (robogen_cholesky(PUMA560_FIXED_NQ, mass) != 0) {
            status = PUMA560_FIXED_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(PUMA560_FIXED_NQ, mass, ddq);
            puma560_fixed_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ; i < 3 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ + k * (PUMA560_FIXED_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * PUMA560_FIXED_NQ; ++k) {
                robogen_cholesky_solve(PUMA560_FIXED_NQ, mass, out + PUMA560_FIXED_NQ * k);
            }
            if (!robogen_all_finite(3 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ, out)) {
                status = PUMA560_FIXED_NOT_FINITE;
            }
        }
    }
    if (status != PUMA560_FIXED_OK) {
        for (i = 0; i < 3 * PUMA560_FIXED_NQ * PUMA560_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double puma560_fixed_position_error(const double target[3], const double q[PUMA560_FIXED_NQ],
                                           const double p[PUMA560_FIXED_NP], double e[3])
{
    double r[3];
    puma560_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int puma560_fixed_ik_numeric(const double target[3], const double q0[PUMA560_FIXED_NQ],
                             const double p[PUMA560_FIXED_NP], int max_iterations, double tolerance,
                             double q[PUMA560_FIXED_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[PUMA560_FIXED_NQ];
    double jac[6 * PUMA560_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(PUMA560_FIXED_NQ, q0)
        || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return PUMA560_FIXED_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], puma560_fixed_q_lower[i], puma560_fixed_q_upper[i]);
    }
    norm = puma560_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        puma560_fixed_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, PUMA560_FIXED_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, puma560_fixed_q_lower[k],
                                    puma560_fixed_q_upper[k]);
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
    if (!isfinite(norm) || !robogen_all_finite(PUMA560_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PUMA560_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? PUMA560_FIXED_OK : PUMA560_FIXED_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double puma560_fixed_pose_error(const double target[16], double wp, double wo, const double q[PUMA560_FIXED_NQ],
                                 const double p[PUMA560_FIXED_NP], double e[6])
{
    double pose[16];
    int i;
    puma560_fixed_tool_pose(q, p, pose);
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
static int puma560_fixed_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int puma560_fixed_ik_pose(const double target[16], const double q0[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[PUMA560_FIXED_NQ], double *residual)
{
    double e[6], e_new[6], b[PUMA560_FIXED_NQ], a[PUMA560_FIXED_NQ * PUMA560_FIXED_NQ],
           cand[PUMA560_FIXED_NQ];
    double jac[6 * PUMA560_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!puma560_fixed_valid_pose(target) || !robogen_all_finite(PUMA560_FIXED_NQ, q0) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return PUMA560_FIXED_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], puma560_fixed_q_lower[i], puma560_fixed_q_upper[i]);
    }
    norm = puma560_fixed_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        puma560_fixed_jacobian(q, p, jac);
        for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < PUMA560_FIXED_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + PUMA560_FIXED_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(PUMA560_FIXED_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], puma560_fixed_q_lower[k],
                                    puma560_fixed_q_upper[k]);
        }
        norm_new = puma560_fixed_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PUMA560_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(PUMA560_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PUMA560_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? PUMA560_FIXED_OK : PUMA560_FIXED_NOT_CONVERGED;
}
