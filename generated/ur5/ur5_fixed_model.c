/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5_fixed: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "ur5_fixed_model.h"
#include "robogen_numeric.h"

const double ur5_fixed_default_params[UR5_FIXED_NP] = {
    0.089159,  /* shoulder_pan_z */
    3.7,  /* shoulder_m */
    0.13585,  /* shoulder_lift_y */
    8.393,  /* upper_arm_m */
    -0.1197,  /* elbow_y */
    0.425,  /* elbow_z */
    2.275,  /* forearm_m */
    0.39225,  /* wrist_1_z */
    1.219,  /* wrist_1_m */
    0.093,  /* wrist_2_y */
    1.219,  /* wrist_2_m */
    0.09465,  /* wrist_3_z */
    0.1879,  /* wrist_3_m */
    0.0823  /* tool_y */
};

const char *const ur5_fixed_param_names[UR5_FIXED_NP] = {
    "shoulder_pan_z",
    "shoulder_m",
    "shoulder_lift_y",
    "upper_arm_m",
    "elbow_y",
    "elbow_z",
    "forearm_m",
    "wrist_1_z",
    "wrist_1_m",
    "wrist_2_y",
    "wrist_2_m",
    "wrist_3_z",
    "wrist_3_m",
    "tool_y"
};

const char *const ur5_fixed_regressor_names[UR5_FIXED_NR] = {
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
    "zz6"
};

const char *const ur5_fixed_base_regressor_names[UR5_FIXED_NB] = {
    "zz1R",
    "mx2",
    "my2R",
    "xx2R",
    "xy2",
    "xz2",
    "yz2R",
    "zz2R",
    "mx3",
    "my3R",
    "xx3R",
    "xy3",
    "xz3",
    "yz3R",
    "zz3R",
    "mx4",
    "my4R",
    "xx4R",
    "xy4",
    "xz4",
    "yz4R",
    "zz4R",
    "mx5",
    "my5R",
    "xx5R",
    "xy5",
    "xz5",
    "yz5R",
    "zz5R",
    "mx6",
    "my6",
    "xx6R",
    "xy6",
    "xz6",
    "yz6",
    "zz6"
};

const double ur5_fixed_q_lower[UR5_FIXED_NQ] = { -6.28318530718, -6.28318530718, -3.14159265359,
                                                 -6.28318530718, -6.28318530718, -6.28318530718 };
const double ur5_fixed_q_upper[UR5_FIXED_NQ] = { 6.28318530718, 6.28318530718, 3.14159265359,
                                                 6.28318530718, 6.28318530718, 6.28318530718 };

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 108 (add 34, mul 62, div 0, calls 12)
 */
void ur5_fixed_tool_pose(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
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
    const double x0 = c3*s2;
    const double x1 = c2*s3;
    const double x2 = -c1*x0 - c1*x1;
    const double x3 = c3*c2;
    const double x4 = s3*s2;
    const double x5 = c1*x3 - c1*x4;
    const double x6 = c4*x2 - s4*x5;
    const double x7 = -c4*x5 - s4*x2;
    const double x8 = c5*x7 - s5*s1;
    const double x9 = -s1*x0 - s1*x1;
    const double x10 = s1*x3 - s1*x4;
    const double x11 = c4*x9 - s4*x10;
    const double x12 = -c4*x10 - s4*x9;
    const double x13 = c5*x12 + c1*s5;
    const double x14 = s3*s2 - x3;
    const double x15 = -x0 - x1;
    const double x16 = c4*x14 - s4*x15;
    const double x17 = -c4*x15 - s4*x14;
    const double x18 = c5*x17;
    const double x19 = -c5*s1 - s5*x7;
    const double x20 = c5*c1 - s5*x12;
    const double x21 = s5*x17;
    const double x22 = 0.425*c2;
    out[0] = c6*x8 - s6*x6;
    out[1] = c6*x13 - s6*x11;
    out[2] = c6*x18 - s6*x16;
    out[3] = 0.0;
    out[4] = -c6*x6 - s6*x8;
    out[5] = -c6*x11 - s6*x13;
    out[6] = -c6*x16 - s6*x18;
    out[7] = 0.0;
    out[8] = x19;
    out[9] = x20;
    out[10] = -x21;
    out[11] = 0.0;
    out[12] = 0.0823*x19 + 0.39225*x5 + 0.09465*x6 - 0.10915*s1 + c1*x22;
    out[13] = 0.0823*x20 + 0.39225*x10 + 0.09465*x11 + 0.10915*c1 + s1*x22;
    out[14] = -0.425*s2 - 0.0823*x21 + 0.39225*x15 + 0.09465*x16 + 0.089159;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 81 (add 26, mul 45, div 0, calls 10)
 */
void ur5_fixed_position(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP], double out[3])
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
    const double x0 = 0.425*c2;
    const double x1 = c3*c2;
    const double x2 = s3*s2;
    const double x3 = c1*x1 - c1*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = -c1*x4 - c1*x5;
    const double x7 = s1*x1 - s1*x2;
    const double x8 = -s1*x4 - s1*x5;
    const double x9 = -x4 - x5;
    const double x10 = s3*s2 - x1;
    out[0] = 0.39225*x3 + 0.0823*(-c5*s1 - s5*(-c4*x3 - s4*x6)) + 0.09465*(c4*x6 - s4*x3)
        - 0.10915*s1 + c1*x0;
    out[1] = 0.39225*x7 + 0.0823*(c5*c1 - s5*(-c4*x7 - s4*x8)) + 0.09465*(c4*x8 - s4*x7)
        + 0.10915*c1 + s1*x0;
    out[2] = -0.425*s2 + 0.39225*x9 - 0.0823*s5*(-c4*x9 - s4*x10) + 0.09465*(c4*x10 - s4*x9)
        + 0.089159;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 116 (add 37, mul 69, div 0, calls 10)
 */
void ur5_fixed_jacobian(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                        double out[6*UR5_FIXED_NQ])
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
    const double x0 = 0.425*c2;
    const double x1 = c3*c2;
    const double x2 = s3*s2;
    const double x3 = s1*x1 - s1*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = -s1*x4 - s1*x5;
    const double x7 = c4*x6 - s4*x3;
    const double x8 = c5*c1 - s5*(-c4*x3 - s4*x6);
    const double x9 = 0.09465*x7 + 0.0823*x8;
    const double x10 = 0.093*c1 + x9;
    const double x11 = 0.39225*x3 + x10;
    const double x12 = -0.1197*c1 + s1*x0 + x11;
    const double x13 = c1*x1 - c1*x2;
    const double x14 = -c1*x4 - c1*x5;
    const double x15 = c4*x14 - s4*x13;
    const double x16 = -c5*s1 - s5*(-c4*x13 - s4*x14);
    const double x17 = 0.09465*x15 + 0.0823*x16;
    const double x18 = -0.093*s1 + x17;
    const double x19 = 0.39225*x13 + x18;
    const double x20 = 0.1197*s1 + c1*x0 + x19;
    const double x21 = -x4 - x5;
    const double x22 = s3*s2 - x1;
    const double x23 = c4*x22 - s4*x21;
    const double x24 = s5*(-c4*x21 - s4*x22);
    const double x25 = 0.0823*x24;
    const double x26 = -0.09465*x23 + x25;
    const double x27 = -0.425*s2 + 0.39225*x21 - x26;
    const double x28 = -s1;
    const double x29 = 0.09465*x23 + 0.39225*x21 - x25;
    const double x30 = -x26;
    out[0] = -0.13585*c1 - x12;
    out[1] = -0.13585*s1 + x20;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = c1*x27;
    out[7] = s1*x27;
    out[8] = -c1*x20 - s1*x12;
    out[9] = x28;
    out[10] = c1;
    out[11] = 0.0;
    out[12] = c1*x29;
    out[13] = s1*x29;
    out[14] = -c1*x19 - s1*x11;
    out[15] = x28;
    out[16] = c1;
    out[17] = 0.0;
    out[18] = c1*x30;
    out[19] = s1*x30;
    out[20] = -c1*x18 - s1*x10;
    out[21] = x28;
    out[22] = c1;
    out[23] = 0.0;
    out[24] = -x23*x9 + x30*x7;
    out[25] = -x15*x30 + x17*x23;
    out[26] = x15*x9 - x17*x7;
    out[27] = x15;
    out[28] = x7;
    out[29] = x23;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = x16;
    out[34] = x8;
    out[35] = -x24;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 142 (add 50, mul 82, div 0, calls 10)
 */
void ur5_fixed_analytic_jacobian(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                                 double out[3*UR5_FIXED_NQ])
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
    const double x0 = 0.425*c2;
    const double x1 = c3*c2;
    const double x2 = -s3*s2*s1 + s1*x1;
    const double x3 = -x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = s1*x4 + s1*x5;
    const double x7 = s4*x3;
    const double x8 = c4*x3;
    const double x9 = -c1*s3*s2 + c1*x1;
    const double x10 = -c1*x4 - c1*x5;
    const double x11 = c4*x10;
    const double x12 = -s4*x9 + x11;
    const double x13 = s4*x10;
    const double x14 = -c4*x9 - x13;
    const double x15 = 0.425*s2;
    const double x16 = -x9;
    const double x17 = c4*x16 - x13;
    const double x18 = 0.0823*s5;
    const double x19 = x18*(-s4*x16 - x11);
    const double x20 = -x6;
    const double x21 = s4*x20;
    const double x22 = -x21 + x8;
    const double x23 = c4*x20;
    const double x24 = x18*(-x23 - x7);
    const double x25 = s3*s2 - x1;
    const double x26 = x4 + x5;
    const double x27 = s4*x25;
    const double x28 = c4*x26 - x27;
    const double x29 = c4*x25;
    const double x30 = x18*(-s4*x26 - x29);
    const double x31 = -c4*x2 - x21;
    const double x32 = -x26;
    const double x33 = -c4*x32 - x27;
    out[0] = 0.0823*(-c5*c1 - s5*(-s4*x6 - x8)) + 0.39225*x3 + 0.09465*(c4*x6 - x7) - 0.10915*c1
        - s1*x0;
    out[1] = 0.0823*(-c5*s1 - s5*x14) + 0.39225*x9 + 0.09465*x12 - 0.10915*s1 + c1*x0;
    out[2] = 0.0;
    out[3] = 0.39225*x10 + 0.09465*x17 - c1*x15 - x19;
    out[4] = 0.39225*x20 + 0.09465*x22 - s1*x15 - x24;
    out[5] = 0.39225*x25 + 0.09465*x28 - x0 - x30;
    out[6] = 0.39225*x10 + 0.09465*x17 - x19;
    out[7] = 0.39225*x20 + 0.09465*x22 - x24;
    out[8] = 0.39225*x25 + 0.09465*x28 - x30;
    out[9] = 0.09465*x14 + x12*x18;
    out[10] = 0.09465*x31 - x18*(s4*x2 - x23);
    out[11] = 0.09465*x33 - x18*(s4*x32 - x29);
    out[12] = 0.0823*(-c5*x14 + s5*s1);
    out[13] = 0.0823*(-c5*x31 - c1*s5);
    out[14] = -0.0823*c5*x33;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 380 (add 145, mul 225, div 0, calls 10)
 */
void ur5_fixed_jacobian_dot_dq(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                               const double p[UR5_FIXED_NP], double out[6])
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
    const double x0 = c3*c2;
    const double x1 = s3*s2 - x0;
    const double x2 = c4*x1;
    const double x3 = c3*s2;
    const double x4 = c2*s3;
    const double x5 = -x3 - x4;
    const double x6 = -s4*x5 + x2;
    const double x7 = s4*x1;
    const double x8 = c4*x5;
    const double x9 = -x7 - x8;
    const double x10 = 0.0823*s5;
    const double x11 = x10*x9;
    const double x12 = -0.09465*x6 + x11;
    const double x13 = -x12;
    const double x14 = dq[0]*s1;
    const double x15 = dq[3]*x14;
    const double x16 = 0.09465*x6 + 0.39225*x5 - x11;
    const double x17 = dq[2]*x14;
    const double x18 = 0.425*s2;
    const double x19 = 0.39225*x5 - x12 - x18;
    const double x20 = dq[1]*x14;
    const double x21 = c5*dq[4];
    const double x22 = x21*x9;
    const double x23 = dq[1]*x3;
    const double x24 = dq[2]*x3;
    const double x25 = dq[1]*x4;
    const double x26 = dq[2]*x4;
    const double x27 = x23 + x24 + x25 + x26;
    const double x28 = dq[1]*x0;
    const double x29 = dq[2]*x0;
    const double x30 = dq[1]*s3*s2 + dq[2]*s3*s2 - x28 - x29;
    const double x31 = c4*x27 - dq[3]*x7 - dq[3]*x8 - s4*x30;
    const double x32 = -c4*x30 + dq[3]*s4*x5 - dq[3]*x2 - s4*x27;
    const double x33 = 0.0823*x22 - 0.09465*x31 + x10*x32;
    const double x34 = -x33;
    const double x35 = dq[3]*x34;
    const double x36 = -0.39225*x30 + x33;
    const double x37 = -dq[2]*x36;
    const double x38 = 0.425*c2;
    const double x39 = dq[1]*(-dq[1]*x38 - x36);
    const double x40 = -0.1197*s1;
    const double x41 = c1*x38;
    const double x42 = dq[1]*x18;
    const double x43 = s1*x3;
    const double x44 = s1*x4;
    const double x45 = s3*s2;
    const double x46 = c1*x45;
    const double x47 = c3*c2*c1*dq[0] - dq[0]*x46 - dq[1]*x43 - dq[1]*x44 - dq[2]*x43 - dq[2]*x44;
    const double x48 = 0.093*s1;
    const double x49 = s1*x0;
    const double x50 = -s1*x45 + x49;
    const double x51 = c4*x50;
    const double x52 = -x43 - x44;
    const double x53 = s4*x52;
    const double x54 = c1*x3;
    const double x55 = c1*x4;
    const double x56 = -dq[0]*x54 - dq[0]*x55 + dq[1]*s3*s2*s1 - dq[1]*x49 + dq[2]*s3*s2*s1
        - dq[2]*x49;
    const double x57 = c4*x56 - dq[3]*x51 - dq[3]*x53 - s4*x47;
    const double x58 = c5*s1;
    const double x59 = -x51 - x53;
    const double x60 = c4*x52;
    const double x61 = -c1*dq[4]*s5 - dq[0]*x58 - s5*(-c4*x47 + dq[3]*s4*x50 - dq[3]*x60 - s4*x56)
        - x21*x59;
    const double x62 = 0.0823*x61 + 0.09465*x57;
    const double x63 = -dq[0]*x48 + x62;
    const double x64 = 0.39225*x47 + x63;
    const double x65 = -dq[0]*x40 + dq[0]*x41 - s1*x42 + x64;
    const double x66 = -s4*x50 + x60;
    const double x67 = c5*c1;
    const double x68 = 0.0823*(-s5*x59 + x67) + 0.09465*x66;
    const double x69 = c1*dq[0];
    const double x70 = dq[3]*x69;
    const double x71 = dq[2]*x69;
    const double x72 = dq[1]*x69;
    const double x73 = -0.1197*c1;
    const double x74 = 0.093*c1;
    const double x75 = dq[0]*x74;
    const double x76 = -c1*x23 - c1*x24 - c1*x25 - c1*x26 + dq[0]*s3*s2*s1 - dq[0]*x49;
    const double x77 = c1*x0 - x46;
    const double x78 = c4*x77;
    const double x79 = -x54 - x55;
    const double x80 = s4*x79;
    const double x81 = c1*dq[1]*x45 + c1*dq[2]*x45 - c1*x28 - c1*x29 + dq[0]*x43 + dq[0]*x44;
    const double x82 = c4*x81 - dq[3]*x78 - dq[3]*x80 - s4*x76;
    const double x83 = -x78 - x80;
    const double x84 = c4*x79;
    const double x85 = -dq[0]*x67 + dq[4]*s5*s1 - s5*(-c4*x76 + dq[3]*s4*x77 - dq[3]*x84 - s4*x81)
        - x21*x83;
    const double x86 = -0.0823*x85 - 0.09465*x82 - 0.39225*x76 + c1*x42 + dq[0]*x73 + x14*x38 + x75;
    const double x87 = -s4*x77 + x84;
    const double x88 = 0.0823*(-s5*x83 - x58) + 0.09465*x87;
    const double x89 = 0.0823*x85 + 0.09465*x82;
    const double x90 = x68 + x74;
    const double x91 = -x48 + x88;
    const double x92 = -x75 + x89;
    const double x93 = 0.39225*x50 + x90;
    const double x94 = 0.39225*x77 + x91;
    out[0] = c1*x35 + c1*x37 + c1*x39 + dq[0]*(0.13585*dq[0]*s1 - x65) + dq[4]*(x13*x57 - x31*x68
        + x34*x66 - x6*x62) - x13*x15 - x16*x17 - x19*x20;
    out[1] = dq[0]*(-0.13585*c1*dq[0] - x86) + dq[4]*(-x13*x82 + x31*x88 - x34*x87 + x6*x89)
        + s1*x35 + s1*x37 + s1*x39 + x13*x70 + x16*x71 + x19*x72;
    out[2] = dq[1]*(c1*x86 + dq[0]*s1*(-x40 + x41 + x94) - s1*x65 - x69*(s1*x38 + x73 + x93))
        + dq[2]*(-c1*(0.39225*x76 + x92) + dq[0]*s1*x94 - s1*x64 - x69*x93) + dq[3]*(-c1*x92
        + dq[0]*s1*x91 - s1*x63 - x69*x90) + dq[4]*(-x57*x88 + x62*x87 - x66*x89 + x68*x82);
    out[3] = dq[4]*x82 + dq[5]*x85 - x70 - x71 - x72;
    out[4] = dq[4]*x57 + dq[5]*x61 - x15 - x17 - x20;
    out[5] = dq[4]*x31 - dq[5]*s5*x32 - dq[5]*x22;
}

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 276 (add 97, mul 169, div 0, calls 10)
 */
void ur5_fixed_jacobian_derivatives(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                                    double out[6*UR5_FIXED_NQ*UR5_FIXED_NQ])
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
    const double x0 = c3*c2;
    const double x1 = -c1*s3*s2 + c1*x0;
    const double x2 = 0.425*c2;
    const double x3 = c3*s2;
    const double x4 = c2*s3;
    const double x5 = -c1*x3 - c1*x4;
    const double x6 = c4*x5;
    const double x7 = -s4*x1 + x6;
    const double x8 = c5*s1;
    const double x9 = s4*x5;
    const double x10 = -c4*x1 - x9;
    const double x11 = -s5*x10 - x8;
    const double x12 = 0.0823*x11 + 0.09465*x7;
    const double x13 = 0.093*c1;
    const double x14 = c5*c1;
    const double x15 = s1*x3 + s1*x4;
    const double x16 = -s3*s2*s1 + s1*x0;
    const double x17 = -x16;
    const double x18 = c4*x17;
    const double x19 = -s5*(-s4*x15 - x18) - x14;
    const double x20 = s4*x17;
    const double x21 = c4*x15 - x20;
    const double x22 = -0.1197*c1 + s1*x2;
    const double x23 = -0.0823*x19 - 0.09465*x21 - 0.39225*x17 + x13 + x22;
    const double x24 = 0.425*s2;
    const double x25 = x3 + x4;
    const double x26 = -x25;
    const double x27 = s3*s2 - x0;
    const double x28 = c4*x27;
    const double x29 = -s4*x26 + x28;
    const double x30 = s4*x27;
    const double x31 = -c4*x26 - x30;
    const double x32 = 0.0823*x31;
    const double x33 = s5*x32;
    const double x34 = -0.09465*x29 + x33;
    const double x35 = 0.39225*x26 - x24 - x34;
    const double x36 = -x15;
    const double x37 = c4*x36;
    const double x38 = -s4*x16 + x37;
    const double x39 = s4*x36;
    const double x40 = -c4*x16 - x39;
    const double x41 = 0.0823*(-s5*x40 + x14) + 0.09465*x38;
    const double x42 = x13 + x41;
    const double x43 = 0.39225*x16 + x42;
    const double x44 = -c1;
    const double x45 = -s1;
    const double x46 = 0.09465*x29 + 0.39225*x26 - x33;
    const double x47 = 0.0823*x19 + 0.09465*x21;
    const double x48 = -x13 + x47;
    const double x49 = -x34;
    const double x50 = 0.39225*x36;
    const double x51 = x18 - x39;
    const double x52 = 0.09465*x51;
    const double x53 = s5*(-x20 - x37);
    const double x54 = 0.0823*x53;
    const double x55 = -x52 + x54;
    const double x56 = s1*x24 - x50 + x55;
    const double x57 = -x1;
    const double x58 = c4*x57 - x9;
    const double x59 = s5*(-s4*x57 - x6);
    const double x60 = 0.0823*x59;
    const double x61 = -0.09465*x58 + x60;
    const double x62 = 0.39225*x5 - c1*x24 - x61;
    const double x63 = c4*x25 - x30;
    const double x64 = s5*(-s4*x25 - x28);
    const double x65 = 0.0823*x64;
    const double x66 = -0.09465*x63 + x65;
    const double x67 = 0.39225*x27 - x2 - x66;
    const double x68 = 0.09465*x63 + 0.39225*x27 - x65;
    const double x69 = c1*x68;
    const double x70 = s1*x68;
    const double x71 = 0.09465*x58 + 0.39225*x5 - x60;
    const double x72 = x50 + x52 - x54;
    const double x73 = -c1*x71 - s1*x72;
    const double x74 = -x66;
    const double x75 = c1*x74;
    const double x76 = s1*x74;
    const double x77 = -x61;
    const double x78 = -x55;
    const double x79 = -c1*x77 - s1*x78;
    const double x80 = -x29*x78 + x38*x74 - x41*x63 + x49*x51;
    const double x81 = x12*x63 + x29*x77 - x49*x58 - x7*x74;
    const double x82 = -x12*x51 - x38*x77 + x41*x58 + x7*x78;
    const double x83 = -x59;
    const double x84 = -x53;
    const double x85 = -x64;
    const double x86 = -s5*x38;
    const double x87 = 0.0823*x86 - 0.09465*x40;
    const double x88 = -s5*x7;
    const double x89 = -0.0823*x88 + 0.09465*x10;
    const double x90 = -s5*x29;
    const double x91 = -0.0823*x90 + 0.09465*x31;
    const double x92 = c1*x91;
    const double x93 = s1*x91;
    const double x94 = -x87;
    const double x95 = -c1*x89 - s1*x94;
    const double x96 = -c5*x40 - c1*s5;
    const double x97 = 0.0823*x96;
    const double x98 = -c5*x10 + s5*s1;
    const double x99 = 0.0823*x98;
    const double x100 = -x14*x32;
    const double x101 = -x32*x8;
    const double x102 = -c1*x99 - s1*x97;
    const double x103 = c5*x31;
    const double x104 = 0.0823*x103;
    out[0] = -0.39225*x1 + 0.10915*s1 - c1*x2 - x12;
    out[1] = -0.13585*c1 - x23;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -s1*x35;
    out[7] = c1*x35;
    out[8] = c1*x23 - c1*(x22 + x43);
    out[9] = x44;
    out[10] = x45;
    out[11] = 0.0;
    out[12] = -s1*x46;
    out[13] = c1*x46;
    out[14] = -c1*x43 - c1*(0.39225*x17 + x48);
    out[15] = x44;
    out[16] = x45;
    out[17] = 0.0;
    out[18] = -s1*x49;
    out[19] = c1*x49;
    out[20] = -c1*x42 - c1*x48;
    out[21] = x44;
    out[22] = x45;
    out[23] = 0.0;
    out[24] = -x12*x29 + x49*x7;
    out[25] = -x21*x49 + x29*x47;
    out[26] = x21*x41 - x38*x47;
    out[27] = x21;
    out[28] = x7;
    out[29] = 0.0;
    out[30] = 0.0;
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = x19;
    out[34] = x11;
    out[35] = 0.0;
    out[36] = x56;
    out[37] = x62;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = c1*x67;
    out[43] = s1*x67;
    out[44] = -c1*x62 + s1*x56;
    out[45] = 0.0;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = x69;
    out[49] = x70;
    out[50] = x73;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = x75;
    out[55] = x76;
    out[56] = x79;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = x80;
    out[61] = x81;
    out[62] = x82;
    out[63] = x58;
    out[64] = x51;
    out[65] = x63;
    out[66] = 0.0;
    out[67] = 0.0;
    out[68] = 0.0;
    out[69] = x83;
    out[70] = x84;
    out[71] = x85;
    out[72] = -x72;
    out[73] = x71;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = x69;
    out[79] = x70;
    out[80] = x73;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = x69;
    out[85] = x70;
    out[86] = x73;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = x75;
    out[91] = x76;
    out[92] = x79;
    out[93] = 0.0;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = x80;
    out[97] = x81;
    out[98] = x82;
    out[99] = x58;
    out[100] = x51;
    out[101] = x63;
    out[102] = 0.0;
    out[103] = 0.0;
    out[104] = 0.0;
    out[105] = x83;
    out[106] = x84;
    out[107] = x85;
    out[108] = x87;
    out[109] = x89;
    out[110] = 0.0;
    out[111] = 0.0;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = x92;
    out[115] = x93;
    out[116] = x95;
    out[117] = 0.0;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = x92;
    out[121] = x93;
    out[122] = x95;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = x92;
    out[127] = x93;
    out[128] = x95;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -x29*x94 - x31*x41 + x38*x91 + x40*x49;
    out[133] = -x10*x49 + x12*x31 + x29*x89 - x7*x91;
    out[134] = x10*x41 - x12*x40 - x38*x89 + x7*x94;
    out[135] = x10;
    out[136] = x40;
    out[137] = x31;
    out[138] = 0.0;
    out[139] = 0.0;
    out[140] = 0.0;
    out[141] = -x88;
    out[142] = -x86;
    out[143] = -x90;
    out[144] = -x97;
    out[145] = x99;
    out[146] = 0.0;
    out[147] = 0.0;
    out[148] = 0.0;
    out[149] = 0.0;
    out[150] = x100;
    out[151] = x101;
    out[152] = x102;
    out[153] = 0.0;
    out[154] = 0.0;
    out[155] = 0.0;
    out[156] = x100;
    out[157] = x101;
    out[158] = x102;
    out[159] = 0.0;
    out[160] = 0.0;
    out[161] = 0.0;
    out[162] = x100;
    out[163] = x101;
    out[164] = x102;
    out[165] = 0.0;
    out[166] = 0.0;
    out[167] = 0.0;
    out[168] = -x104*x38 - x29*x97;
    out[169] = x104*x7 + x29*x99;
    out[170] = 0.0823*x7*x96 - x38*x99;
    out[171] = 0.0;
    out[172] = 0.0;
    out[173] = 0.0;
    out[174] = 0.0;
    out[175] = 0.0;
    out[176] = 0.0;
    out[177] = x98;
    out[178] = x96;
    out[179] = -x103;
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
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 205 (add 79, mul 116, div 0, calls 10)
 */
void ur5_fixed_mass_matrix(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                           double out[UR5_FIXED_NQ*UR5_FIXED_NQ])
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
    const double x0 = -0.01668552685460002*c6*s6;
    const double x1 = c5*x0;
    const double x2 = c4*x1;
    const double x3 = -0.01668552685460002*s6*s6 + 0.25324199999999997;
    const double x4 = s4*x1;
    const double x5 = s5*s5;
    const double x6 = c5*c5;
    const double x7 = -0.01668552685460002*c6*c6 + 0.03382199999999996;
    const double x8 = 0.00460883622974996 + 0.0171364731454*x5 + x6*x7;
    const double x9 = c4*(c4*x8 - x4) - s4*(-s4*x3 + x2);
    const double x10 = -0.01778473500000002*c4;
    const double x11 = -c4*x3 - x4;
    const double x12 = -s4*x8 - x2;
    const double x13 = -0.39225*x10 + c4*x12 - s4*x11;
    const double x14 = s3*x13;
    const double x15 = c3*x13;
    const double x16 = -0.01778473500000002*s4;
    const double x17 = 0.39225*x16;
    const double x18 = 2.0*x17;
    const double x19 = 0.5915569516747496 - c4*x11 - s4*x12 + x18;
    const double x20 = c3*x10;
    const double x21 = -1.5987592750000013 - x16;
    const double x22 = -s3*x21 - x20;
    const double x23 = -s3*x9 + x15;
    const double x24 = c3*x19 - x14;
    const double x25 = 0.425*x22 + c3*x23 + s3*x24;
    const double x26 = s3*x10;
    const double x27 = c3*x21;
    const double x28 = -x26 + x27;
    const double x29 = -0.85*x28;
    const double x30 = s5*x0;
    const double x31 = 0.0016539803549999656 + x30;
    const double x32 = 0.0171364731454*c5;
    const double x33 = c5*s5*x7 - s5*x32;
    const double x34 = c4*x33 - s4*x31;
    const double x35 = 0.051322656824999736 + x34;
    const double x36 = -c4*x31 - s4*x33;
    const double x37 = -c3*x36;
    const double x38 = s3*x35 + x37;
    const double x39 = s3*x36;
    const double x40 = c3*x35 + x39;
    const double x41 = -0.13585*(-c2*x22 - s2*(4.432922500000001 + x26 - x27)) - c2*(0.1197*x22
        - x38) + s2*(-0.19371331274999942 + 0.1197*x28 + x40);
    const double x42 = -x21;
    const double x43 = c3*x42 + x26;
    const double x44 = s3*x42 - x20;
    const double x45 = -0.13585*(-c2*x44 - s2*x43) - c2*(0.1197*x44 - x38) + s2*(-0.1197*x43 + x40);
    const double x46 = c3*x16 + x26;
    const double x47 = -0.01778473500000002*s4*s3 - x20;
    const double x48 = -0.13585*(-c2*x47 - s2*x46) - c2*(0.1197*x47 - s3*x34 - x37)
        + s2*(-0.1197*x46 + c3*x34 + x39);
    const double x49 = -x3;
    const double x50 = -c4*x49 + x4;
    const double x51 = -s4*x49 - x2;
    const double x52 = -c2*(c3*x50 - s3*x51) + s2*(c3*x51 + s3*x50);
    const double x53 = 0.0171364731454*s5;
    const double x54 = c3*x53;
    const double x55 = -c2*(c4*s3*x53 + s4*x54) + s2*(0.0171364731454*s5*s4*s3 - c4*x54);
    const double x56 = 0.22402883622975006 + 0.0171364731454*x6 + x5*x7;
    const double x57 = 0.5956519516747503 + x18 + x56;
    const double x58 = 0.425*x43 + x57;
    const double x59 = x17 + x56;
    const double x60 = 0.425*x46 + x59;
    const double x61 = -x30;
    out[0] = 0.4178498124427509 - c2*(-c2*(1.7550195384100018 + c3*x24 - s3*x23 + x29) + s2*x25)
        + s2*(-c2*x25 + s2*(c3*(c3*x9 + x14) + s3*(s3*x19 + x15)));
    out[1] = x41;
    out[2] = x45;
    out[3] = x48;
    out[4] = x52;
    out[5] = x55;
    out[6] = x41;
    out[7] = 1.7701269384100005 + x29 + x57;
    out[8] = x58;
    out[9] = x60;
    out[10] = x61;
    out[11] = x32;
    out[12] = x45;
    out[13] = x58;
    out[14] = x57;
    out[15] = x59;
    out[16] = x61;
    out[17] = x32;
    out[18] = x48;
    out[19] = x60;
    out[20] = x59;
    out[21] = x56;
    out[22] = x61;
    out[23] = x32;
    out[24] = x52;
    out[25] = x61;
    out[26] = x61;
    out[27] = x61;
    out[28] = x3;
    out[29] = 0.0;
    out[30] = x55;
    out[31] = x32;
    out[32] = x32;
    out[33] = x32;
    out[34] = 0.0;
    out[35] = 0.0171364731454;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 459 (add 175, mul 274, div 0, calls 10)
 */
void ur5_fixed_coriolis(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                        const double p[UR5_FIXED_NP], double out[UR5_FIXED_NQ])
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
    const double x1 = dq[0]*dq[0];
    const double x2 = c2*s2*x1;
    const double x3 = dq[0]*s2;
    const double x4 = c3*x3;
    const double x5 = c2*dq[0];
    const double x6 = s3*x5;
    const double x7 = x4 + x6;
    const double x8 = c3*x5;
    const double x9 = s3*x3;
    const double x10 = 0.25*x8 - 0.25*x9;
    const double x11 = -0.1197*x3;
    const double x12 = c2*c2*x1;
    const double x13 = 0.425*dq[1];
    const double x14 = x11 + x13;
    const double x15 = 0.425*x12 - dq[1]*x11 + dq[1]*x14;
    const double x16 = 0.425*x2;
    const double x17 = c3*x16 + s3*x15;
    const double x18 = x10*x7 + x17;
    const double x19 = dq[0]*s3*s2 - x8;
    const double x20 = 0.39225*x7;
    const double x21 = x17 - x19*x20;
    const double x22 = dq[1] + dq[2];
    const double x23 = c3*x15 - s3*x16;
    const double x24 = 0.39225*x19*x19 + 0.39225*x22*x22 + x23;
    const double x25 = c4*x21 + s4*x24;
    const double x26 = dq[2]*x7;
    const double x27 = dq[1]*x4 + dq[1]*x6 + x26;
    const double x28 = s4*x27;
    const double x29 = dq[1]*x9;
    const double x30 = dq[2]*x19;
    const double x31 = c3*c2*dq[0]*dq[1] - x29 - x30;
    const double x32 = c4*x31;
    const double x33 = s4*x7;
    const double x34 = c4*x19;
    const double x35 = x33 + x34;
    const double x36 = -x35;
    const double x37 = dq[3]*x36;
    const double x38 = -x28 + x32 + x37;
    const double x39 = dq[3] + x22;
    const double x40 = 0.093*x39;
    const double x41 = 0.093*x38 + x25 - x36*x40;
    const double x42 = s5*x39;
    const double x43 = c4*x7;
    const double x44 = s4*x19;
    const double x45 = x43 - x44;
    const double x46 = c5*x45;
    const double x47 = x42 + x46;
    const double x48 = c5*x39;
    const double x49 = s5*x45;
    const double x50 = x48 - x49;
    const double x51 = -0.09465*x47*x47 - 0.09465*x50*x50 + x41;
    const double x52 = dq[4]*x47;
    const double x53 = s5*x38;
    const double x54 = dq[4] + x35;
    const double x55 = 0.09465*x54;
    const double x56 = 0.13585*x1;
    const double x57 = -0.1197*x12 + x13*x3 + x14*x3 + x56;
    const double x58 = 0.39225*x27 + x20*x22 + x57;
    const double x59 = -0.093*x36*x36 - 0.093*x45*x45 - x58;
    const double x60 = c4*x27;
    const double x61 = dq[3]*x45;
    const double x62 = s4*x31;
    const double x63 = x60 + x61 + x62;
    const double x64 = c4*x24 - s4*x21;
    const double x65 = -0.093*x63 + x40*x45 + x64;
    const double x66 = c5*x65 + s5*x59;
    const double x67 = 0.09465*(-x52 - x53) + x47*x55 + x66;
    const double x68 = c6*x67 - s6*x51;
    const double x69 = 0.1879*s6;
    const double x70 = -c6*x51 - s6*x67;
    const double x71 = 0.1879*c6;
    const double x72 = -1.219*x41 + x68*x69 + x70*x71;
    const double x73 = -1.219*x25 + x72;
    const double x74 = c5*x59 - s5*x65;
    const double x75 = dq[4]*x50;
    const double x76 = c5*x38;
    const double x77 = x75 + x76;
    const double x78 = 0.1879*(-0.09465*x77 + x50*x55 + x74);
    const double x79 = 1.219*x74 + x78;
    const double x80 = x68*x71 - x69*x70;
    const double x81 = 1.219*x66 + x80;
    const double x82 = c5*x81 - s5*x79;
    const double x83 = 1.219*x64 + x82;
    const double x84 = c4*x73 + s4*x83;
    const double x85 = 2.275*x18 - x84;
    const double x86 = ((1.0/4.0))*dq[1];
    const double x87 = 0.25*dq[2] + x86;
    const double x88 = 2.275*(-x10*x19 + x22*x87 + x23) + c4*x83 - s4*x73;
    const double x89 = c3*x85 - s3*x88;
    const double x90 = c3*x88 + s3*x85;
    const double x91 = 0.049443313556*dq[0]*s3*s2 - 0.049443313556*x8;
    const double x92 = 0.049443313556*dq[1] + 0.049443313556*dq[2];
    const double x93 = 0.111172755531*x43 - 0.111172755531*x44;
    const double x94 = 0.111172755531*dq[1] + 0.111172755531*dq[2] + 0.111172755531*dq[3];
    const double x95 = 0.111172755531*x42 + 0.111172755531*x46;
    const double x96 = x50*x95;
    const double x97 = 0.111172755531*x48 - 0.111172755531*x49;
    const double x98 = x47*x97;
    const double x99 = s6*x54;
    const double x100 = c6*x47;
    const double x101 = x100 - x99;
    const double x102 = dq[5] + x50;
    const double x103 = 0.0171364731454*x100 - 0.0171364731454*x99;
    const double x104 = ((85682365727.0/5000000000000.0))*dq[5];
    const double x105 = 0.0171364731454*x48 - 0.0171364731454*x49 + x104;
    const double x106 = -0.033822*c6*x63 - 0.033822*dq[5]*x101 - 0.033822*s6*x77 - x101*x105
        + x102*x103;
    const double x107 = c6*x106;
    const double x108 = c6*x54;
    const double x109 = s6*x47;
    const double x110 = -x108 - x109;
    const double x111 = -0.033822*x108 - 0.033822*x109;
    const double x112 = 0.0171364731454*c6*x77 - 0.0171364731454*s6*x63 - x102*x111 + x104*x110
        + x105*x110;
    const double x113 = s6*x112;
    const double x114 = -0.43884*x60 - 0.43884*x61 - 0.43884*x62 + 0.093*x82 + x107 + x113 + x39*x93
        - x45*x94 + x96 - x98;
    const double x115 = 0.21942*x33 + 0.21942*x34;
    const double x116 = -x115;
    const double x117 = 0.21942*dq[4] + x115;
    const double x118 = 0.111172755531*x75 + 0.111172755531*x76 - 0.09465*x78 + c6*x112 - s6*x106
        + x117*x50 - x54*x97;
    const double x119 = -x101*x111 + x103*x110;
    const double x120 = -0.1283092286764*x52 - 0.1283092286764*x53 + 0.09465*x80 - x117*x47 - x119
        + x54*x95;
    const double x121 = -0.111172755531*x28 + 0.111172755531*x32 + 0.111172755531*x37 - 0.093*x72
        + c5*x118 - s5*x120 - x116*x39 + x36*x94;
    const double x122 = 0.004095*c3*c2*dq[0]*dq[1] - 0.004095*x29 - 0.004095*x30 + c4*x121 - s4*x114
        - x19*x92 + x22*x91;
    const double x123 = 0.004095*x4 + 0.004095*x6;
    const double x124 = 2.275*(-0.25*x26 - x4*x86 - x57 - x6*x86 - x7*x87);
    const double x125 = -1.219*x58 + c5*x79 + s5*x81;
    const double x126 = -0.25*x124 + 0.049443313556*c3*dq[0]*dq[1]*s2
        + 0.049443313556*c2*dq[0]*dq[1]*s3 + 0.049443313556*dq[2]*x7 - 0.39225*x125 - c4*x114
        - s4*x121 - x123*x22 + x7*x92;
    const double x127 = c5*x120 + s5*x118 + x116*x45 - x36*x93;
    const double x128 = 0.56875*x18 - 0.39225*x84 + x123*x19 + x127 - x7*x91;
    out[0] = -0.13585*(-c2*(8.393*(0.28*dq[1]*dq[1] + 0.28*x12) + x90) - s2*(2.3500400000000004*x2
        + x89)) - c2*(0.1197*x90 - 0.425*(x124 + x125) - 2.3500400000000004*(-0.56*dq[1]*x3 - x56)
        + 0.43867395182*dq[0]*dq[1]*s2 + c3*x126 - s3*x122) + s2*(-0.1197*x89 + 0.0151074*dq[1]*x5
        + c3*x122 + s3*x126);
    out[1] = 0.425*x89 + 0.86979447591*x2 + x128;
    out[2] = x128;
    out[3] = x127;
    out[4] = 0.21942*x60 + 0.21942*x61 + 0.21942*x62 - x107 - x113 - x96 + x98;
    out[5] = -0.0171364731454*x52 - 0.0171364731454*x53 - x119;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1291 (add 485, mul 796, div 0, calls 10)
 */
void ur5_fixed_coriolis_matrix(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                               const double p[UR5_FIXED_NP], double out[UR5_FIXED_NQ*UR5_FIXED_NQ])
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
    const double x1 = c2*c2;
    const double x2 = dq[0]*x1;
    const double x3 = c3*c2;
    const double x4 = dq[0]*x3;
    const double x5 = s3*s2;
    const double x6 = dq[0]*x5;
    const double x7 = 0.25*x4 - 0.25*x6;
    const double x8 = c3*s2;
    const double x9 = c2*s3;
    const double x10 = x8 + x9;
    const double x11 = ((1.0/2.0))*x10;
    const double x12 = dq[0]*x8;
    const double x13 = dq[0]*x9;
    const double x14 = x12 + x13;
    const double x15 = 0.125*x3 - 0.125*x5;
    const double x16 = 0.425*x2;
    const double x17 = 0.425*s2*x4 + s3*x16;
    const double x18 = x11*x7 + x14*x15 + x17;
    const double x19 = 0.425*c2*x6;
    const double x20 = s3*s2 - x3;
    const double x21 = dq[0]*s3*s2 - x4;
    const double x22 = 0.39225*x21;
    const double x23 = c3*x16 - x19 + x20*x22;
    const double x24 = ((1.0/2.0))*x20;
    const double x25 = -0.39225*x14*x24 - x11*x22 + x17;
    const double x26 = c4*x25 + s4*x23;
    const double x27 = ((1.0/2.0))*dq[1];
    const double x28 = ((1.0/2.0))*dq[2];
    const double x29 = 0.5*c3*c2*dq[1] - x20*x28 - x27*x5;
    const double x30 = c4*x29;
    const double x31 = x10*x28 + x27*x8 + x27*x9;
    const double x32 = s4*x31;
    const double x33 = s4*x10;
    const double x34 = c4*x20;
    const double x35 = x33 + x34;
    const double x36 = -x35;
    const double x37 = ((1.0/2.0))*dq[3];
    const double x38 = x30 - x32 + x36*x37;
    const double x39 = dq[1] + dq[2];
    const double x40 = dq[3] + x39;
    const double x41 = ((1.0/2.0))*x40;
    const double x42 = 0.093*x41;
    const double x43 = 0.093*x38 + x26 - x36*x42;
    const double x44 = c5*x40;
    const double x45 = c4*x14;
    const double x46 = s4*x21;
    const double x47 = x45 - x46;
    const double x48 = s5*x47;
    const double x49 = x44 - x48;
    const double x50 = 0.09465*x49;
    const double x51 = c4*x10;
    const double x52 = s4*x20;
    const double x53 = x51 - x52;
    const double x54 = s5*x53;
    const double x55 = c5*x53;
    const double x56 = s5*x40;
    const double x57 = c5*x47;
    const double x58 = x56 + x57;
    const double x59 = 0.09465*x58;
    const double x60 = x43 + x50*x54 - x55*x59;
    const double x61 = dq[4]*x55;
    const double x62 = s5*x38;
    const double x63 = ((1.0/2.0))*x35;
    const double x64 = ((1.0/2.0))*x55;
    const double x65 = s4*x14;
    const double x66 = c4*x21;
    const double x67 = x65 + x66;
    const double x68 = dq[4] + x67;
    const double x69 = 0.09465*x68;
    const double x70 = 0.093*x47;
    const double x71 = -x67;
    const double x72 = 0.093*x71;
    const double x73 = 0.39225*x39;
    const double x74 = 0.13585*dq[0];
    const double x75 = 0.425*dq[1];
    const double x76 = -0.1197*dq[0];
    const double x77 = ((1.0/2.0))*s2;
    const double x78 = 0.5*s2*s2*x76 + x1*x76 + x74 + x75*x77 + x77*(s2*x76 + x75);
    const double x79 = 0.39225*x31 + x11*x73 + x78;
    const double x80 = -x36*x72 - x53*x70 - x79;
    const double x81 = c4*x31;
    const double x82 = s4*x29;
    const double x83 = x37*x53 + x81 + x82;
    const double x84 = c4*x23 - s4*x25;
    const double x85 = -0.093*x83 + x42*x53 + x84;
    const double x86 = c5*x85 + s5*x80;
    const double x87 = 0.09465*(-0.5*x61 - x62) + x59*x63 + x64*x69 + x86;
    const double x88 = c6*x87 - s6*x60;
    const double x89 = 0.1879*s6;
    const double x90 = -c6*x60 - s6*x87;
    const double x91 = 0.1879*c6;
    const double x92 = -1.219*x43 + x88*x89 + x90*x91;
    const double x93 = -1.219*x26 + x92;
    const double x94 = s5*x85;
    const double x95 = ((1.0/2.0))*x53;
    const double x96 = s5*x95;
    const double x97 = dq[4]*s5;
    const double x98 = c5*x38 - x95*x97;
    const double x99 = 0.1879*(0.047325*x35*x49 - 0.09465*x98 + c5*x80 - x69*x96 - x94);
    const double x100 = 1.219*(c5*x80 - x94) + x99;
    const double x101 = x88*x91 - x89*x90;
    const double x102 = 1.219*x86 + x101;
    const double x103 = c5*x102 - s5*x100;
    const double x104 = 1.219*x84 + x103;
    const double x105 = c4*x93 + s4*x104;
    const double x106 = 2.275*x18 - x105;
    const double x107 = 2.275*(0.425*c3*dq[0]*x1 - x15*x21 - x19 - x24*x7) + c4*x104 - s4*x93;
    const double x108 = c3*x107 + s3*x106;
    const double x109 = dq[0]*s2;
    const double x110 = c2*x109;
    const double x111 = c3*x106 - s3*x107;
    const double x112 = ((75537.0/10000000.0))*c2;
    const double x113 = 0.049443313556*s3*s2 - 0.049443313556*x3;
    const double x114 = 0.049443313556*dq[1] + 0.049443313556*dq[2];
    const double x115 = dq[3]*x53;
    const double x116 = 0.111172755531*x51 - 0.111172755531*x52;
    const double x117 = 0.0555863777655*dq[1] + 0.0555863777655*dq[2] + 0.0555863777655*dq[3];
    const double x118 = ((111172755531.0/2000000000000.0))*s5;
    const double x119 = x118*x53*x58;
    const double x120 = ((111172755531.0/2000000000000.0))*x49*x55;
    const double x121 = 0.111172755531*x44 - 0.111172755531*x48;
    const double x122 = x121*x64;
    const double x123 = 0.111172755531*x56 + 0.111172755531*x57;
    const double x124 = x123*x96;
    const double x125 = s6*x35;
    const double x126 = c6*x55 - x125;
    const double x127 = ((16911.0/1000000.0))*dq[5];
    const double x128 = ((16911.0/500000.0))*c6;
    const double x129 = dq[5] + x49;
    const double x130 = ((85682365727.0/5000000000000.0))*c6;
    const double x131 = -0.0171364731454*x125 + x130*x55;
    const double x132 = 0.0085682365727*dq[5] + 0.0085682365727*x44 - 0.0085682365727*x48;
    const double x133 = s6*x68;
    const double x134 = c6*x58;
    const double x135 = -x133 + x134;
    const double x136 = -0.0171364731454*x133 + 0.0171364731454*x134;
    const double x137 = ((1.0/2.0))*x136;
    const double x138 = ((16911.0/500000.0))*s6;
    const double x139 = 0.0085682365727*s5*x135*x53 + 0.5*x129*x131 - x126*x127 - x126*x132
        - x128*x83 - x137*x54 - x138*x98;
    const double x140 = c6*x139;
    const double x141 = c6*x35;
    const double x142 = s6*x55;
    const double x143 = -x141 - x142;
    const double x144 = ((85682365727.0/10000000000000.0))*dq[5];
    const double x145 = ((85682365727.0/5000000000000.0))*s6;
    const double x146 = -0.033822*x141 - 0.033822*x142;
    const double x147 = c6*x68;
    const double x148 = s6*x58;
    const double x149 = -x147 - x148;
    const double x150 = -0.033822*x147 - 0.033822*x148;
    const double x151 = ((1.0/2.0))*x150;
    const double x152 = -0.0085682365727*x149*x54 - 0.5*x129*x146 + x130*x98 + x132*x143 + x143*x144
        - x145*x83 + x151*x54;
    const double x153 = s6*x152;
    const double x154 = -0.43884*x81 - 0.43884*x82 - 0.21942*x115 + 0.093*x103 + x116*x41 - x117*x53
        + x119 + x120 - x122 - x124 + x140 + x153;
    const double x155 = 0.21942*x33 + 0.21942*x34;
    const double x156 = -x155;
    const double x157 = 0.21942*x65 + 0.21942*x66;
    const double x158 = 0.21942*dq[4] + x157;
    const double x159 = 0.111172755531*c5*x38 + 0.0555863777655*s5*x53*x68 - 0.0555863777655*x53*x97
        + 0.5*x155*x49 - 0.09465*x99 + c6*x152 - s6*x139 - x121*x63 - x158*x96;
    const double x160 = -0.5*x126*x150 + 0.5*x131*x149 - 0.5*x135*x146 + x137*x143;
    const double x161 = 0.0555863777655*c5*x53*x68 - 0.1283092286764*x62 - 0.0641546143382*x61
        + 0.5*x123*x35 - 0.5*x155*x58 + 0.09465*x101 - x158*x64 - x160;
    const double x162 = 0.111172755531*x30 - 0.111172755531*x32 + 0.0555863777655*dq[3]*x36
        - 0.093*x92 + c5*x159 - s5*x161 + x117*x36 - x156*x41;
    const double x163 = 0.0020475*c3*c2*dq[1] - 0.0020475*dq[1]*x5 - 0.0020475*dq[2]*x20
        + 0.5*x113*x39 - 0.5*x114*x20 + c4*x162 - s4*x154;
    const double x164 = 0.004095*x8 + 0.004095*x9;
    const double x165 = 0.25*dq[1] + 0.25*dq[2];
    const double x166 = ((1.0/8.0))*dq[1];
    const double x167 = 2.275*(-0.125*dq[2]*x10 - x11*x165 - x166*x8 - x166*x9 - x78);
    const double x168 = -1.219*x79 + c5*x100 + s5*x102;
    const double x169 = -0.25*x167 + 0.024721656778*c3*dq[1]*s2 + 0.024721656778*c2*dq[1]*s3
        + 0.024721656778*dq[2]*x10 - 0.39225*x168 + 0.5*x10*x114 - 0.5*x164*x39 - c4*x154 - s4*x162;
    const double x171 = ((1.0/2.0))*x14;
    const double x172 = -0.5*x116*x71 + 0.5*x156*x47 - 0.5*x36*(0.111172755531*x45
        - 0.111172755531*x46) + c5*x161 + s5*x159 - x157*x95;
    const double x173 = 0.56875*x18 - 0.39225*x105 + 0.5*x164*x21 - x11*(0.049443313556*dq[0]*s3*s2
        - 0.049443313556*x4) - x113*x171 + x172 + x24*(0.004095*x12 + 0.004095*x13);
    const double x174 = s3*x75;
    const double x175 = c4*x174;
    const double x176 = c3*x75;
    const double x177 = x176 + x73;
    const double x178 = s4*x177;
    const double x179 = x175 + x178;
    const double x180 = 0.5*x4 - 0.5*x6;
    const double x181 = c4*x180;
    const double x182 = 0.5*x12 + 0.5*x13;
    const double x183 = s4*x182;
    const double x184 = x181 - x183;
    const double x185 = ((1.0/2.0))*x72;
    const double x186 = 0.093*x184 - x185;
    const double x187 = c5*x50 + s5*x59;
    const double x188 = -0.093*x184 + x185 + x187;
    const double x189 = x175 + x178 - x188;
    const double x190 = 0.425*x109;
    const double x191 = 0.39225*x171 + 0.39225*x182;
    const double x192 = -x190 - x191;
    const double x193 = c4*x177 - s4*x174;
    const double x194 = ((1.0/2.0))*x70;
    const double x195 = c4*x182;
    const double x196 = s4*x180;
    const double x197 = x195 + x196;
    const double x198 = -0.093*x197 + x194;
    const double x199 = x193 + x198;
    const double x200 = c5*x199 + s5*x192;
    const double x201 = ((1.0/2.0))*s5;
    const double x202 = x201*x69;
    const double x203 = ((1.0/2.0))*x97;
    const double x204 = s5*x184;
    const double x205 = 0.09465*(-x203 - x204) + x202;
    const double x206 = x200 + x205;
    const double x207 = c6*x206 - s6*x189;
    const double x208 = -c6*x189 - s6*x206;
    const double x209 = -1.219*(x179 + x186) + x207*x89 + x208*x91;
    const double x210 = -1.219*x179 + x209;
    const double x211 = c5*x192 - s5*x199;
    const double x212 = ((1.0/2.0))*c5;
    const double x213 = dq[4]*x212;
    const double x214 = c5*x184;
    const double x215 = x213 + x214;
    const double x216 = -0.09465*x215 + x212*x69;
    const double x217 = 0.1879*(x211 + x216);
    const double x218 = 1.219*x211 + x217;
    const double x219 = x207*x91 - x208*x89;
    const double x220 = 1.219*x200 + x219;
    const double x221 = c5*x220 - s5*x218;
    const double x222 = 1.219*x193 + x221;
    const double x223 = c4*x210 + s4*x222;
    const double x224 = 0.9668749999999999*dq[1]*s3 - x223;
    const double x225 = 2.275*(x165 + x176) + c4*x222 - s4*x210;
    const double x226 = c3*x224 - s3*x225;
    const double x227 = c3*x225 + s3*x224;
    const double x228 = s6*x132;
    const double x229 = s6*s5;
    const double x230 = -0.0085682365727*c5*x149 - 0.016911*s6*s5*x129 + c5*x151 + s5*x228
        + x144*x229;
    const double x231 = 0.0171364731454*c6*x215 - x145*x197 - x230;
    const double x232 = c6*x132;
    const double x233 = c6*s5;
    const double x234 = -0.0085682365727*c6*s5*x129 + 0.0085682365727*c5*x135 - 0.5*c5*x136
        + s5*x232 + x127*x233;
    const double x235 = -x128*x197 - x138*x215 - x234;
    const double x236 = ((111172755531.0/2000000000000.0))*c5;
    const double x237 = dq[4]*x236 + x158*x212 - x236*x68;
    const double x238 = 0.111172755531*x214 + c6*x231 - s6*x235 + x237;
    const double x239 = -0.09465*x217 + x238;
    const double x240 = 0.0085682365727*x149*x233 + 0.016911*x135*x229 - 0.5*c6*s5*x150
        - 0.5*s6*s5*x136;
    const double x241 = -0.0555863777655*s5*x68 + 0.0641546143382*x97 + x158*x201 + x240;
    const double x242 = 0.1283092286764*x204 + x241;
    const double x243 = 0.09465*x219 - x242;
    const double x244 = 0.111172755531*x181 - 0.111172755531*x183 + 0.0541236222345*x65
        + 0.0541236222345*x66;
    const double x245 = -0.093*x209 + c5*x239 - s5*x243 + x244;
    const double x246 = x118*x49 - x121*x201 + x123*x212 - x236*x58;
    const double x247 = c6*x235 + s6*x231 + x246;
    const double x248 = -0.43884*x195 - 0.43884*x196 + x247;
    const double x249 = 0.093*x221 + x248;
    const double x250 = 0.0020475*x4 - 0.0020475*x6;
    const double x251 = c4*x245 - s4*x249 + x250;
    const double x252 = 1.219*x192 + c5*x218 + s5*x220;
    const double x253 = 0.25*x12 + 0.25*x13;
    const double x254 = 2.275*(-x190 - x253);
    const double x255 = -0.047395813556*c3*dq[0]*s2 - 0.047395813556*c2*dq[0]*s3;
    const double x256 = -0.25*x254 - 0.39225*x252 - c4*x249 - s4*x245 - x255;
    const double x257 = c5*x243 + s5*x239;
    const double x258 = 0.56875*x174 - 0.39225*x223 + x257;
    const double x259 = 0.21942*c4*x182 + 0.21942*s4*x180 - x247;
    const double x260 = 0.0085682365727*x97 + x240;
    const double x261 = -0.0171364731454*x204 - x260;
    const double x262 = s4*x73;
    const double x263 = 0.39225*s4*x39 - x188;
    const double x264 = -x191;
    const double x265 = c4*x73;
    const double x266 = x198 + x265;
    const double x267 = c5*x266 + s5*x264;
    const double x268 = x205 + x267;
    const double x269 = c6*x268 - s6*x263;
    const double x270 = -c6*x263 - s6*x268;
    const double x271 = -1.219*(x186 + x262) + x269*x89 + x270*x91;
    const double x272 = -1.219*x262 + x271;
    const double x273 = c5*x264 - s5*x266;
    const double x274 = 0.1879*(x216 + x273);
    const double x275 = 1.219*x273 + x274;
    const double x276 = x269*x91 - x270*x89;
    const double x277 = 1.219*x267 + x276;
    const double x278 = c5*x277 - s5*x275;
    const double x279 = 1.219*x265 + x278;
    const double x280 = -c4*x272 - s4*x279;
    const double x281 = 2.275*x165 + c4*x279 - s4*x272;
    const double x282 = c3*x281 + s3*x280;
    const double x283 = c3*x280 - s3*x281;
    const double x284 = -0.09465*x274 + x238;
    const double x285 = 0.09465*x276 - x242;
    const double x286 = -0.093*x271 + c5*x284 - s5*x285 + x244;
    const double x287 = 0.093*x278 + x248;
    const double x288 = c4*x286 - s4*x287 + x250;
    const double x289 = 1.219*x264 + c5*x275 + s5*x277;
    const double x290 = -2.275*x253;
    const double x291 = -0.25*x290 - 0.39225*x289 - c4*x287 - s4*x286 - x255;
    const double x292 = c5*x285 + s5*x284;
    const double x293 = 0.39225*x280 + x292;
    const double x294 = -0.5*x65 - 0.5*x66;
    const double x295 = -0.093*x294 + x185;
    const double x296 = s5*x294;
    const double x297 = 0.5*x45 - 0.5*x46;
    const double x298 = -0.093*x297 + x194;
    const double x299 = c5*x298;
    const double x300 = 0.09465*(-x203 - x296) + x202 + x299;
    const double x301 = -x187 - x295;
    const double x302 = c6*x300 - s6*x301;
    const double x303 = -c6*x301 - s6*x300;
    const double x304 = 1.219*x295 + x302*x89 + x303*x91;
    const double x305 = s5*x298;
    const double x306 = c5*x294;
    const double x307 = x213 + x306;
    const double x308 = 0.047325*c5*x68 - 0.09465*x307 - x305;
    const double x309 = -1.219*x305 + 0.1879*x308;
    const double x310 = x302*x91 - x303*x89;
    const double x311 = 1.219*x299 + x310;
    const double x312 = c5*x311 - s5*x309;
    const double x313 = c4*x312 - s4*x304;
    const double x314 = -c4*x304 - s4*x312;
    const double x315 = c3*x313 + s3*x314;
    const double x316 = c3*x314 - s3*x313;
    const double x317 = -x128*x297 - x138*x307 - x234;
    const double x318 = 0.0171364731454*c6*x307 - x145*x297 - x230;
    const double x319 = c6*x317 + s6*x318 + x246;
    const double x320 = -0.21942*x45 + 0.21942*x46 + 0.093*x312 + x319;
    const double x321 = 0.111172755531*x306 - 0.017784735*x308 + c6*x318 - s6*x317 + x237;
    const double x322 = -0.1283092286764*x296 + 0.09465*x310 - x241;
    const double x323 = -0.001462755531*x65 - 0.001462755531*x66 - 0.093*x304 + c5*x321 - s5*x322;
    const double x324 = c4*x323 - s4*x320;
    const double x325 = c5*x309 + s5*x311;
    const double x326 = -0.39225*x325 - c4*x320 - s4*x323;
    const double x327 = c5*x322 + s5*x321;
    const double x328 = 0.39225*x314 + x327;
    const double x329 = 0.5*x44 - 0.5*x48;
    const double x330 = 0.1879*(0.047325*x49 - 0.09465*x329);
    const double x331 = 0.1879*(0.5*x59 + 0.09465*(-0.5*x56 - 0.5*x57));
    const double x332 = c6*c6*x331 + s6*s6*x331;
    const double x333 = c5*x332 - s5*x330;
    const double x334 = c4*x333;
    const double x335 = s4*x333;
    const double x336 = c3*x334 - s3*x335;
    const double x337 = -c3*x335 - s3*x334;
    const double x338 = -0.0085682365727*s6*x129 + s6*x127 - x138*x329 + x228;
    const double x339 = 0.0171364731454*c6*x329 + 0.016911*c6*x129 - c6*x144 - x232;
    const double x340 = c6*x338 + s6*x339;
    const double x341 = 0.093*x333 + x340;
    const double x342 = 0.10971*c5*x40 - 0.10971*x48 - 0.09465*x330 + c6*x339 - s6*x338;
    const double x343 = -0.0085682365727*s6*x149 + 0.016911*c6*x135 - 0.5*c6*x136 + s6*x151;
    const double x344 = -0.1182782365727*x56 - 0.1182782365727*x57 + 0.09465*x332 - x343;
    const double x345 = c5*x342 - s5*x344;
    const double x346 = c4*x345 - s4*x341;
    const double x347 = c5*x330 + s5*x332;
    const double x348 = -0.39225*x347 - c4*x341 - s4*x345;
    const double x349 = c5*x344 + s5*x342;
    const double x350 = -0.39225*x335 + x349;
    const double x351 = 0.016911*s6*x68 - 0.016911*x134;
    const double x352 = -0.0002254731454*x147 - 0.0002254731454*x148;
    const double x353 = c6*x351 + s6*x352;
    const double x354 = c6*x352 - s6*x351;
    const double x355 = c5*x354;
    const double x356 = -c4*x353 - s4*x355;
    const double x357 = c4*x355 - s4*x353;
    const double x358 = s5*x354;
    out[0] = -0.13585*(-c2*(2.3500400000000004*x2 + x108) - s2*(2.3500400000000004*x110 + x111))
        - c2*(-0.425*(x167 + x168) - 2.3500400000000004*(-0.28*dq[1]*s2 - x74)
        + 0.21933697591*dq[1]*s2 + 0.1197*x108 + c3*x169 - s3*x163) + s2*(-0.1197*x111 + c3*x163
        + dq[1]*x112 + s3*x169);
    out[1] = 0.425*x111 + 0.86979447591*x110 + x173;
    out[2] = x173;
    out[3] = x172;
    out[4] = 0.21942*x81 + 0.21942*x82 + 0.10971*x115 - x119 - x120 + x122 + x124 - x140 - x153;
    out[5] = -0.0171364731454*x62 - 0.0085682365727*x61 - x160;
    out[6] = -0.13585*(-c2*(2.3500400000000004*dq[1] + x227) - s2*x226) - c2*(-0.425*(x252 + x254)
        + 0.87734817591*x109 + 0.1197*x227 + c3*x256 - s3*x251) + s2*(-0.1197*x226 + c3*x251
        + dq[0]*x112 + s3*x256);
    out[7] = 0.425*x226 + x258;
    out[8] = x258;
    out[9] = x257;
    out[10] = x259;
    out[11] = x261;
    out[12] = -0.13585*(-c2*x282 - s2*x283) - c2*(-0.425*(x289 + x290) + 0.1197*x282 + c3*x291
        - s3*x288) + s2*(-0.1197*x283 + c3*x288 + s3*x291);
    out[13] = 0.425*x283 + x293;
    out[14] = x293;
    out[15] = x292;
    out[16] = x259;
    out[17] = x261;
    out[18] = -0.13585*(-c2*x315 - s2*x316) - c2*(-0.425*x325 + 0.1197*x315 + c3*x326 - s3*x324)
        + s2*(-0.1197*x316 + c3*x324 + s3*x326);
    out[19] = 0.425*x316 + x328;
    out[20] = x328;
    out[21] = x327;
    out[22] = 0.10971*c4*x14 - 0.10971*x46 - x319;
    out[23] = -0.0171364731454*x296 - x260;
    out[24] = -0.13585*(-c2*x336 - s2*x337) - c2*(-0.425*x347 + 0.1197*x336 + c3*x348 - s3*x346)
        + s2*(-0.1197*x337 + c3*x346 + s3*x348);
    out[25] = 0.425*x337 + x350;
    out[26] = x350;
    out[27] = x349;
    out[28] = -x340;
    out[29] = -0.0085682365727*x56 - 0.0085682365727*x57 - x343;
    out[30] = -c2*(c3*x356 - s3*x357) + s2*(c3*x357 + s3*x356);
    out[31] = x358;
    out[32] = x358;
    out[33] = x358;
    out[34] = -x353;
    out[35] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 128 (add 41, mul 77, div 0, calls 10)
 */
void ur5_fixed_gravity(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                       double out[UR5_FIXED_NQ])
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
    const double x1 = ((981.0/100.0))*c3;
    const double x2 = 9.81*c2*s3 + s2*x1;
    const double x3 = 9.81*s3*s2 - c2*x1;
    const double x4 = c4*x3 + s4*x2;
    const double x5 = c4*x2 - s4*x3;
    const double x6 = c5*x5;
    const double x7 = c6*x6 - s6*x4;
    const double x8 = 0.1879*s6;
    const double x9 = -c6*x4 - s6*x6;
    const double x10 = 0.1879*c6;
    const double x11 = -1.219*x4 + x10*x9 + x7*x8;
    const double x12 = -1.219*x4 + x11;
    const double x13 = s5*x5;
    const double x14 = -1.4069*x13;
    const double x15 = x10*x7 - x8*x9;
    const double x16 = 1.219*x6 + x15;
    const double x17 = c5*x16 - s5*x14;
    const double x18 = 1.219*x5 + x17;
    const double x19 = 2.275*x2 + c4*x18 - s4*x12;
    const double x20 = c4*x12 + s4*x18;
    const double x21 = 2.275*x3 - x20;
    const double x22 = c3*x19 + s3*x21;
    const double x23 = s3*x19;
    const double x24 = 0.093*x17;
    const double x25 = 0.09465*x15;
    const double x26 = -0.093*x11 + 0.017784735*c5*s5*x5 - s5*x25;
    const double x27 = c4*x26 - s4*x24;
    const double x28 = c5*x14 + s5*x16;
    const double x29 = -0.39225*x28 - c4*x24 - s4*x26;
    const double x30 = c3*x21 - x23;
    const double x31 = 0.017784735*s5*s5*x5 + c5*x25;
    const double x32 = -0.39225*x20 + 0.56875*x3 + x31;
    out[0] = -0.13585*(-c2*(82.33533000000001*s2 + x22) - s2*(-82.33533000000001*c2 + c3*x21 - x23))
        - c2*(0.1197*x22 - 0.425*x28 + c3*x29 - s3*x27) + s2*(-0.1197*x30 + c3*x27 + s3*x29);
    out[1] = 0.425*x30 - 23.053892400000002*c2 + x32;
    out[2] = x32;
    out[3] = x31;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_fixed_friction(const double dq[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                        double out[UR5_FIXED_NQ])
{
    (void)dq;
    (void)p;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 314 (add 114, mul 190, div 0, calls 10)
 */
void ur5_fixed_bias(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                    const double p[UR5_FIXED_NP], double out[UR5_FIXED_NQ])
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
    const double x1 = c2*s2*x0;
    const double x2 = dq[0]*s2;
    const double x3 = c3*x2;
    const double x4 = c2*dq[0];
    const double x5 = s3*x4;
    const double x6 = x3 + x5;
    const double x7 = -c3*x4 + dq[0]*s3*s2;
    const double x8 = dq[1] + dq[2];
    const double x9 = dq[3] + x8;
    const double x10 = x9*x9;
    const double x11 = c4*x6 - s4*x7;
    const double x12 = 0.01778473500000002*x10 + 0.01778473500000002*x11*x11;
    const double x13 = c4*x7 + s4*x6;
    const double x14 = -x13;
    const double x15 = -0.01778473500000002*x14;
    const double x16 = c4*x12 + s4*x11*x15;
    const double x17 = -1.5987592750000013*x6*x7 - x16;
    const double x18 = x8*x8;
    const double x19 = x7*x7;
    const double x20 = -0.01778473500000002*c4*x11*x14 + 1.5987592750000013*x18
        + 1.5987592750000013*x19 - s4*x12;
    const double x21 = s3*x20;
    const double x22 = dq[1]*dq[1];
    const double x23 = c2*c2;
    const double x24 = x0*x23;
    const double x25 = -0.19371331274999942*x2 + 1.7701269384100005*dq[1];
    const double x26 = c3*x17 - x21;
    const double x27 = x7*x8;
    const double x28 = 0.051322656824999736*x6 + 0.5956519516747503*x8;
    const double x29 = 0.0016539803549999656*x14 + 0.22402883622975006*x9;
    const double x30 = x11*x9;
    const double x31 = c5*x9 - s5*x11;
    const double x32 = c5*x11 + s5*x9;
    const double x33 = 0.03382199999999996*x32;
    const double x34 = dq[1]*x3 + dq[1]*x5 + dq[2]*x6;
    const double x35 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x2 - dq[2]*x7;
    const double x36 = c4*x34 + dq[3]*x11 + s4*x35;
    const double x37 = dq[5] + x31;
    const double x38 = dq[4] + x13;
    const double x39 = c6*x32 - s6*x38;
    const double x40 = -0.01668552685460002*x39;
    const double x41 = 0.0171364731454*x37;
    const double x42 = x37*x40 - x39*x41;
    const double x43 = -c6*x38 - s6*x32;
    const double x44 = c4*x35 + dq[3]*x14 - s4*x34;
    const double x45 = c5*x44 + dq[4]*x31;
    const double x46 = -0.01668552685460002*(c6*x45 + dq[5]*x43 - s6*x36) + x41*x43;
    const double x47 = -0.25324199999999997*x36 + c6*x42 + s6*x46 + x31*x33;
    const double x48 = 0.00460883622974996*x30 - x11*x29 + x47;
    const double x49 = x6*x8;
    const double x50 = 0.13585*x0;
    const double x51 = 0.425*dq[1];
    const double x52 = -0.1197*x2;
    const double x53 = x51 + x52;
    const double x54 = -0.1197*x24 + x2*x51 + x2*x53 + x50;
    const double x55 = 0.25324199999999997*x38;
    const double x56 = -dq[4]*x32 - s5*x44;
    const double x57 = x40*x43;
    const double x58 = 0.0171364731454*x56 - x32*x55 + x33*x38 - x57;
    const double x59 = 0.03382199999999996*x45 + c6*x46 - s6*x42 + x31*x55;
    const double x60 = -0.01778473500000002*(-0.39225*x34 - 0.39225*x49 - x54)
        + 0.00460883622974996*x44 - 0.0016539803549999656*x10 + c5*x59 - s5*x58 + x14*x29;
    const double x61 = 0.5915569516747496*x27 + c4*x60 - s4*x48 - x28*x7;
    const double x62 = -0.01778473500000002*x44 + x15*x9;
    const double x63 = 1.5987592750000013*x54 - 0.39225*x62 + 0.5915569516747496*x34
        - 0.051322656824999736*x18 - c4*x48 - s4*x60 + x28*x6;
    const double x64 = -9.81*c2;
    const double x65 = 0.425*x1 + x64;
    const double x66 = 0.425*x0*x23 + 9.81*s2 - dq[1]*x52 + dq[1]*x53;
    const double x67 = c3*x65 + s3*x66;
    const double x68 = x6*x7;
    const double x69 = 0.01778473500000002*(c4*(0.39225*x18 + 0.39225*x19 + c3*x66 - s3*x65)
        - s4*(-0.39225*x68 + x67)) - 0.00460883622974996*x11*x14 + 0.0016539803549999656*x30
        - 0.0016539803549999656*x36 + c5*x58 + s5*x59;
    const double x70 = 1.5987592750000013*x67 - 0.39225*x16 - 0.5915569516747496*x68
        + 0.051322656824999736*x27 + 0.051322656824999736*x35 + x69;
    out[0] = -0.13585*(-c2*(4.432922500000001*x22 + 4.432922500000001*x24 + c3*x20 + s3*x17)
        - s2*(4.432922500000001*x1 + c3*x17 - x21)) - c2*(-0.425*(-1.5987592750000013*x34
        - 1.5987592750000013*x49 + x62) + 0.1197*(c3*x20 + s3*x17)
        + 1.7550195384100018*dq[0]*dq[1]*s2 + 0.19371331274999942*x22 + 4.432922500000001*x50
        + c3*x63 + dq[0]*s2*x25 - s3*x61) + s2*(-0.1197*x26 - 1.7550195384100018*dq[1]*x4 + c3*x61
        + s3*x63 + x25*x4);
    out[1] = 0.425*x26 + 1.7550195384100018*x1 + 4.432922500000001*x64 + x70;
    out[2] = x70;
    out[3] = x69;
    out[4] = -x47;
    out[5] = 0.0171364731454*x56 - x57;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm in base parameters
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 508 (add 193, mul 305, div 0, calls 10)
 */
void ur5_fixed_mass_matrix_bias(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                                const double p[UR5_FIXED_NP],
                                double out[UR5_FIXED_NQ*(UR5_FIXED_NQ+1)])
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
    const double x0 = -0.01668552685460002*c6*s6;
    const double x1 = c5*x0;
    const double x2 = c4*x1;
    const double x3 = -0.01668552685460002*s6*s6 + 0.25324199999999997;
    const double x4 = s4*x1;
    const double x5 = s5*s5;
    const double x6 = c5*c5;
    const double x7 = -0.01668552685460002*c6*c6 + 0.03382199999999996;
    const double x8 = 0.00460883622974996 + 0.0171364731454*x5 + x6*x7;
    const double x9 = c4*(c4*x8 - x4) - s4*(-s4*x3 + x2);
    const double x10 = -0.01778473500000002*c4;
    const double x11 = -c4*x3 - x4;
    const double x12 = -s4*x8 - x2;
    const double x13 = -0.39225*x10 + c4*x12 - s4*x11;
    const double x14 = s3*x13;
    const double x15 = c3*x13;
    const double x16 = -0.01778473500000002*s4;
    const double x17 = 0.39225*x16;
    const double x18 = 2.0*x17;
    const double x19 = 0.5915569516747496 - c4*x11 - s4*x12 + x18;
    const double x20 = c3*x10;
    const double x21 = -1.5987592750000013 - x16;
    const double x22 = -s3*x21 - x20;
    const double x23 = -s3*x9 + x15;
    const double x24 = c3*x19 - x14;
    const double x25 = 0.425*x22 + c3*x23 + s3*x24;
    const double x26 = s3*x10;
    const double x27 = c3*x21;
    const double x28 = -x26 + x27;
    const double x29 = -0.85*x28;
    const double x30 = s5*x0;
    const double x31 = 0.0016539803549999656 + x30;
    const double x32 = 0.0171364731454*c5;
    const double x33 = c5*s5*x7 - s5*x32;
    const double x34 = c4*x33 - s4*x31;
    const double x35 = 0.051322656824999736 + x34;
    const double x36 = -c4*x31 - s4*x33;
    const double x37 = -c3*x36;
    const double x38 = s3*x35 + x37;
    const double x39 = s3*x36;
    const double x40 = c3*x35 + x39;
    const double x41 = -0.13585*(-c2*x22 - s2*(4.432922500000001 + x26 - x27)) - c2*(0.1197*x22
        - x38) + s2*(-0.19371331274999942 + 0.1197*x28 + x40);
    const double x42 = -x21;
    const double x43 = c3*x42 + x26;
    const double x44 = s3*x42 - x20;
    const double x45 = -0.13585*(-c2*x44 - s2*x43) - c2*(0.1197*x44 - x38) + s2*(-0.1197*x43 + x40);
    const double x46 = c3*x16 + x26;
    const double x47 = -0.01778473500000002*s4*s3 - x20;
    const double x48 = -0.13585*(-c2*x47 - s2*x46) - c2*(0.1197*x47 - s3*x34 - x37)
        + s2*(-0.1197*x46 + c3*x34 + x39);
    const double x49 = -x3;
    const double x50 = -c4*x49 + x4;
    const double x51 = -s4*x49 - x2;
    const double x52 = -c2*(c3*x50 - s3*x51) + s2*(c3*x51 + s3*x50);
    const double x53 = 0.0171364731454*s5;
    const double x54 = c3*x53;
    const double x55 = -c2*(c4*s3*x53 + s4*x54) + s2*(0.0171364731454*s5*s4*s3 - c4*x54);
    const double x56 = 0.22402883622975006 + 0.0171364731454*x6 + x5*x7;
    const double x57 = 0.5956519516747503 + x18 + x56;
    const double x58 = 0.425*x43 + x57;
    const double x59 = x17 + x56;
    const double x60 = 0.425*x46 + x59;
    const double x61 = -x30;
    const double x62 = dq[0]*dq[0];
    const double x63 = c2*s2*x62;
    const double x64 = dq[0]*s2;
    const double x65 = c3*x64;
    const double x66 = c2*dq[0];
    const double x67 = s3*x66;
    const double x68 = x65 + x67;
    const double x69 = -c3*x66 + dq[0]*s3*s2;
    const double x70 = dq[1] + dq[2];
    const double x71 = dq[3] + x70;
    const double x72 = x71*x71;
    const double x73 = c4*x68 - s4*x69;
    const double x74 = 0.01778473500000002*x72 + 0.01778473500000002*x73*x73;
    const double x75 = c4*x69 + s4*x68;
    const double x76 = -x75;
    const double x77 = x73*x76;
    const double x78 = c4*x74 + x16*x77;
    const double x79 = -1.5987592750000013*x68*x69 - x78;
    const double x80 = x70*x70;
    const double x81 = x69*x69;
    const double x82 = -0.01778473500000002*c4*x73*x76 + 1.5987592750000013*x80
        + 1.5987592750000013*x81 - s4*x74;
    const double x83 = s3*x82;
    const double x84 = dq[1]*dq[1];
    const double x85 = c2*c2;
    const double x86 = x62*x85;
    const double x87 = -0.19371331274999942*x64 + 1.7701269384100005*dq[1];
    const double x88 = c3*x79 - x83;
    const double x89 = x69*x70;
    const double x90 = 0.051322656824999736*x68 + 0.5956519516747503*x70;
    const double x91 = 0.0016539803549999656*x76 + 0.22402883622975006*x71;
    const double x92 = x71*x73;
    const double x93 = c5*x71 - s5*x73;
    const double x94 = c5*x73 + s5*x71;
    const double x95 = 0.03382199999999996*x94;
    const double x96 = dq[1]*x65 + dq[1]*x67 + dq[2]*x68;
    const double x97 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x64 - dq[2]*x69;
    const double x98 = c4*x96 + dq[3]*x73 + s4*x97;
    const double x99 = dq[5] + x93;
    const double x100 = dq[4] + x75;
    const double x101 = c6*x94 - s6*x100;
    const double x102 = -0.01668552685460002*x101;
    const double x103 = 0.0171364731454*x99;
    const double x104 = -x101*x103 + x102*x99;
    const double x105 = -c6*x100 - s6*x94;
    const double x106 = c4*x97 + dq[3]*x76 - s4*x96;
    const double x107 = c5*x106 + dq[4]*x93;
    const double x108 = -0.01668552685460002*(c6*x107 + dq[5]*x105 - s6*x98) + x103*x105;
    const double x109 = -0.25324199999999997*x98 + c6*x104 + s6*x108 + x93*x95;
    const double x110 = 0.00460883622974996*x92 + x109 - x73*x91;
    const double x111 = x68*x70;
    const double x112 = 0.13585*x62;
    const double x113 = 0.425*dq[1];
    const double x114 = -0.1197*x64;
    const double x115 = x113 + x114;
    const double x116 = -0.1197*x86 + x112 + x113*x64 + x115*x64;
    const double x117 = 0.25324199999999997*x100;
    const double x118 = -dq[4]*x94 - s5*x106;
    const double x119 = x102*x105;
    const double x120 = 0.0171364731454*x118 + x100*x95 - x117*x94 - x119;
    const double x121 = 0.03382199999999996*x107 + c6*x108 - s6*x104 + x117*x93;
    const double x122 = -0.0016539803549999656*x72 + 0.00460883622974996*x106
        - 0.01778473500000002*(-0.39225*x111 - 0.39225*x96 - x116) + c5*x121 - s5*x120 + x76*x91;
    const double x123 = 0.5915569516747496*x89 + c4*x122 - s4*x110 - x69*x90;
    const double x124 = -0.01778473500000002*x106 - 0.01778473500000002*x71*x76;
    const double x125 = -0.051322656824999736*x80 - 0.39225*x124 + 0.5915569516747496*x96
        + 1.5987592750000013*x116 - c4*x110 - s4*x122 + x68*x90;
    const double x126 = -9.81*c2;
    const double x127 = 0.425*x63 + x126;
    const double x128 = 9.81*s2 + 0.425*x62*x85 - dq[1]*x114 + dq[1]*x115;
    const double x129 = c3*x127 + s3*x128;
    const double x130 = x68*x69;
    const double x131 = 0.0016539803549999656*x92 - 0.0016539803549999656*x98
        - 0.00460883622974996*x77 + 0.01778473500000002*(c4*(0.39225*x80 + 0.39225*x81 + c3*x128
        - s3*x127) - s4*(-0.39225*x130 + x129)) + c5*x120 + s5*x121;
    const double x132 = 0.051322656824999736*x89 + 0.051322656824999736*x97 - 0.39225*x78
        - 0.5915569516747496*x130 + 1.5987592750000013*x129 + x131;
    out[0] = 0.4178498124427509 - c2*(-c2*(1.7550195384100018 + c3*x24 - s3*x23 + x29) + s2*x25)
        + s2*(-c2*x25 + s2*(c3*(c3*x9 + x14) + s3*(s3*x19 + x15)));
    out[1] = x41;
    out[2] = x45;
    out[3] = x48;
    out[4] = x52;
    out[5] = x55;
    out[6] = x41;
    out[7] = 1.7701269384100005 + x29 + x57;
    out[8] = x58;
    out[9] = x60;
    out[10] = x61;
    out[11] = x32;
    out[12] = x45;
    out[13] = x58;
    out[14] = x57;
    out[15] = x59;
    out[16] = x61;
    out[17] = x32;
    out[18] = x48;
    out[19] = x60;
    out[20] = x59;
    out[21] = x56;
    out[22] = x61;
    out[23] = x32;
    out[24] = x52;
    out[25] = x61;
    out[26] = x61;
    out[27] = x61;
    out[28] = x3;
    out[29] = 0.0;
    out[30] = x55;
    out[31] = x32;
    out[32] = x32;
    out[33] = x32;
    out[34] = 0.0;
    out[35] = 0.0171364731454;
    out[36] = -0.13585*(-c2*(4.432922500000001*x84 + 4.432922500000001*x86 + c3*x82 + s3*x79)
        - s2*(4.432922500000001*x63 + c3*x79 - x83)) - c2*(0.19371331274999942*x84 + 0.1197*(c3*x82
        + s3*x79) + 4.432922500000001*x112 + 1.7550195384100018*dq[0]*dq[1]*s2
        - 0.425*(-1.5987592750000013*x111 - 1.5987592750000013*x96 + x124) + c3*x125 + dq[0]*s2*x87
        - s3*x123) + s2*(-0.1197*x88 - 1.7550195384100018*dq[1]*x66 + c3*x123 + s3*x125 + x66*x87);
    out[37] = 4.432922500000001*x126 + 1.7550195384100018*x63 + 0.425*x88 + x132;
    out[38] = x132;
    out[39] = x131;
    out[40] = -x109;
    out[41] = 0.0171364731454*x118 - x119;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 357 (add 140, mul 207, div 0, calls 10)
 */
void ur5_fixed_inverse_dynamics(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                                const double ddq[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                                double out[UR5_FIXED_NQ])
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
    const double x1 = c2*s2*x0;
    const double x2 = dq[1] + dq[2];
    const double x3 = x2*x2;
    const double x4 = c2*dq[0];
    const double x5 = -c3*x4 + dq[0]*s3*s2;
    const double x6 = x5*x5;
    const double x7 = dq[3] + x2;
    const double x8 = x7*x7;
    const double x9 = dq[0]*s2;
    const double x10 = c3*x9 + s3*x4;
    const double x11 = c4*x10 - s4*x5;
    const double x12 = 0.01778473500000002*x11*x11 + 0.01778473500000002*x8;
    const double x13 = ddq[1] + ddq[2];
    const double x14 = ddq[3] + x13;
    const double x15 = c4*x5 + s4*x10;
    const double x16 = -x15;
    const double x17 = -0.01778473500000002*x16;
    const double x18 = 0.01778473500000002*x14 + x11*x17;
    const double x19 = 1.5987592750000013*x3 + 1.5987592750000013*x6 + c4*x18 - s4*x12;
    const double x20 = s3*x19;
    const double x21 = c4*x12 + s4*x18;
    const double x22 = -1.5987592750000013*x10*x5 + 1.5987592750000013*x13 - x21;
    const double x23 = dq[1]*dq[1];
    const double x24 = c2*c2*x0;
    const double x25 = c2*dq[0]*dq[1];
    const double x26 = -0.19371331274999942*x9 + 1.7701269384100005*dq[1];
    const double x27 = c3*x22 - x20;
    const double x28 = x2*x5;
    const double x29 = 0.051322656824999736*x10 + 0.5956519516747503*x2;
    const double x30 = 0.0016539803549999656*x16 + 0.22402883622975006*x7;
    const double x31 = x11*x7;
    const double x32 = c5*x7 - s5*x11;
    const double x33 = c5*x11 + s5*x7;
    const double x34 = 0.03382199999999996*x33;
    const double x35 = ddq[0]*s2;
    const double x36 = x25 + x35;
    const double x37 = c2*ddq[0];
    const double x38 = dq[0]*dq[1]*s2 - x37;
    const double x39 = c3*x38 + dq[2]*x10 + s3*x36;
    const double x40 = c3*x36 - dq[2]*x5 - s3*x38;
    const double x41 = c4*x39 + dq[3]*x11 + s4*x40;
    const double x42 = ddq[4] + x41;
    const double x43 = dq[5] + x32;
    const double x44 = dq[4] + x15;
    const double x45 = c6*x33 - s6*x44;
    const double x46 = -0.01668552685460002*x45;
    const double x47 = 0.0171364731454*x43;
    const double x48 = x43*x46 - x45*x47;
    const double x49 = -c6*x44 - s6*x33;
    const double x50 = c4*x40 + dq[3]*x16 - s4*x39;
    const double x51 = c5*x50 + dq[4]*x32 + s5*x14;
    const double x52 = -0.01668552685460002*(c6*x51 + dq[5]*x49 - s6*x42) + x47*x49;
    const double x53 = -0.25324199999999997*x42 + c6*x48 + s6*x52 + x32*x34;
    const double x54 = 0.00460883622974996*x31 + 0.0016539803549999656*x14 - x11*x30 + x53;
    const double x55 = x10*x2;
    const double x56 = 0.13585*x0;
    const double x57 = -0.1197*x9 + 0.425*dq[1];
    const double x58 = -0.1197*x24 + 0.425*x38 + x56 + x57*x9;
    const double x59 = 0.25324199999999997*x44;
    const double x60 = x46*x49;
    const double x61 = c5*x14 + ddq[5] - dq[4]*x33 - s5*x50;
    const double x62 = 0.0171364731454*x61 - x33*x59 + x34*x44 - x60;
    const double x63 = 0.03382199999999996*x51 + c6*x52 - s6*x48 + x32*x59;
    const double x64 = -0.01778473500000002*(-0.39225*x39 - 0.39225*x55 - x58)
        + 0.00460883622974996*x50 - 0.0016539803549999656*x8 + c5*x63 - s5*x62 + x16*x30;
    const double x65 = 0.5915569516747496*x28 + 0.051322656824999736*x13 + c4*x64 - s4*x54 - x29*x5;
    const double x66 = -0.01778473500000002*x50 + x17*x7;
    const double x67 = 1.5987592750000013*x58 - 0.39225*x66 + 0.5915569516747496*x39
        - 0.051322656824999736*x3 - c4*x54 - s4*x64 + x10*x29;
    const double x68 = 0.13585*x35 - 9.81*c2;
    const double x69 = 0.1197*x25 - 0.1197*x36 + 0.425*ddq[1] + 0.425*x1 + x68;
    const double x70 = 0.13585*x37 + 0.1197*x38 + 0.425*x24 + 9.81*s2 + dq[1]*x57;
    const double x71 = c3*x69 + s3*x70;
    const double x72 = x10*x5;
    const double x73 = 0.01778473500000002*(c4*(0.39225*x3 + 0.39225*x6 + c3*x70 - s3*x69)
        - s4*(0.39225*x13 - 0.39225*x72 + x71)) - 0.00460883622974996*x11*x16
        + 0.0016539803549999656*x31 - 0.0016539803549999656*x41 + 0.22402883622975006*x14 + c5*x62
        + s5*x63;
    const double x74 = 1.5987592750000013*x71 - 0.39225*x21 - 0.5915569516747496*x72
        + 0.051322656824999736*x28 + 0.051322656824999736*x40 + 0.5956519516747503*x13 + x73;
    out[0] = -0.13585*(-c2*(4.432922500000001*x23 + 4.432922500000001*x24 + c3*x19 + s3*x22)
        - s2*(4.432922500000001*ddq[1] + 4.432922500000001*x1 + c3*x22 - x20))
        + 0.4178498124427509*ddq[0] - c2*(0.1197*(c3*x19 + s3*x22) - 0.425*(-1.5987592750000013*x39
        - 1.5987592750000013*x55 + x66) + 0.19371331274999942*x23 + 1.7550195384100018*x38
        + 4.432922500000001*x56 + c3*x67 + dq[0]*s2*x26 - s3*x65) + s2*(-0.1197*x27
        - 0.19371331274999942*ddq[1] - 1.7550195384100018*x25 + c3*x65 + s3*x67 + x26*x4);
    out[1] = 0.425*x27 + 0.19371331274999942*x25 - 0.19371331274999942*x36 + 1.7550195384100018*x1
        + 4.432922500000001*x68 + 1.7701269384100005*ddq[1] + x74;
    out[2] = x74;
    out[3] = x73;
    out[4] = -x53;
    out[5] = 0.0171364731454*x61 - x60;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1598 (add 653, mul 935, div 0, calls 10)
 */
void ur5_fixed_inverse_dynamics_derivatives(const double q[UR5_FIXED_NQ],
                                            const double dq[UR5_FIXED_NQ],
                                            const double ddq[UR5_FIXED_NQ],
                                            const double p[UR5_FIXED_NP],
                                            double out[UR5_FIXED_NQ*2*UR5_FIXED_NQ])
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
    const double x1 = c2*s2*x0;
    const double x2 = -4.432922500000001*x1;
    const double x3 = dq[1] + dq[2];
    const double x4 = x3*x3;
    const double x5 = c3*c2;
    const double x6 = dq[0]*x5;
    const double x7 = -dq[0]*s3*s2 + x6;
    const double x8 = -x7;
    const double x9 = x8*x8;
    const double x10 = dq[3] + x3;
    const double x11 = x10*x10;
    const double x12 = c3*s2;
    const double x13 = dq[0]*x12;
    const double x14 = c2*s3;
    const double x15 = dq[0]*x14;
    const double x16 = x13 + x15;
    const double x17 = c4*x16;
    const double x18 = s4*x8;
    const double x19 = x17 - x18;
    const double x20 = 0.01778473500000002*x11 + 0.01778473500000002*x19*x19;
    const double x21 = ddq[1] + ddq[2];
    const double x22 = ddq[3] + x21;
    const double x23 = s4*x16;
    const double x24 = c4*x8 + x23;
    const double x25 = -x24;
    const double x26 = -0.01778473500000002*x25;
    const double x27 = 0.01778473500000002*x22 + x19*x26;
    const double x28 = -c4*x27 + s4*x20;
    const double x29 = 1.5987592750000013*x4 + 1.5987592750000013*x9 - x28;
    const double x30 = s3*x29;
    const double x31 = c4*x20;
    const double x32 = s4*x27;
    const double x33 = -1.5987592750000013*x16*x8 + 1.5987592750000013*x21 - x31 - x32;
    const double x34 = dq[1]*dq[1];
    const double x35 = c2*c2;
    const double x36 = x0*x35;
    const double x37 = -4.432922500000001*x36;
    const double x38 = c3*x29;
    const double x39 = s3*x33;
    const double x40 = 2.0*dq[0]*s3*s2 - 2.0*x6;
    const double x41 = -1.5987592750000013*x16;
    const double x42 = 2.0*x17 - 2.0*x18;
    const double x43 = c4*x7 - x23;
    const double x44 = -0.01778473500000002*x43;
    const double x45 = x42*x44;
    const double x46 = s4*x7 + x17;
    const double x47 = -x46;
    const double x48 = -0.01778473500000002*x47;
    const double x49 = x19*x48 + x25*x44;
    const double x50 = c4*x49 + s4*x45 - x40*x41;
    const double x51 = x16*x16;
    const double x52 = -1.5987592750000013*x8;
    const double x53 = c4*x45 - s4*x49;
    const double x54 = -1.5987592750000013*x51 + x52*x7 + x53;
    const double x55 = c3*x50 + s3*x54;
    const double x56 = s2*s2;
    const double x57 = s3*x50;
    const double x58 = -c3*x54 + x57;
    const double x59 = c3*x33 - x30;
    const double x60 = dq[0]*s2;
    const double x61 = -0.19371331274999942*x60;
    const double x62 = 1.7701269384100005*dq[1] + x61;
    const double x63 = c2*x62;
    const double x64 = dq[0]*x63;
    const double x65 = dq[0]*dq[1];
    const double x66 = c2*x65;
    const double x67 = 0.051322656824999736*x16;
    const double x68 = 0.5956519516747503*x3 + x67;
    const double x69 = 0.5915569516747496*x8;
    const double x70 = c2*ddq[0];
    const double x71 = -dq[0]*dq[1]*s2 + x70;
    const double x72 = -x71;
    const double x73 = ddq[0]*s2;
    const double x74 = x66 + x73;
    const double x75 = dq[2]*x16 + s3*x74;
    const double x76 = c3*x72 + x75;
    const double x77 = 0.39225*x3;
    const double x78 = 0.13585*x0;
    const double x79 = 0.425*dq[1];
    const double x80 = -0.1197*x60 + x79;
    const double x81 = s2*x80;
    const double x82 = 0.425*x72 - 0.1197*x36 + dq[0]*x81 + x78;
    const double x83 = s3*x72;
    const double x84 = c3*x74 - dq[2]*x8 - x83;
    const double x85 = c4*x84 + dq[3]*x25 - s4*x76;
    const double x86 = 0.0016539803549999656*x25;
    const double x87 = 0.22402883622975006*x10 + x86;
    const double x88 = x25*x87;
    const double x89 = c5*x10 - s5*x19;
    const double x90 = c5*x85 + dq[4]*x89 + s5*x22;
    const double x91 = dq[4] + x24;
    const double x92 = 0.25324199999999997*x89;
    const double x93 = x91*x92;
    const double x94 = dq[5] + x89;
    const double x95 = c5*x19 + s5*x10;
    const double x96 = -c6*x91 - s6*x95;
    const double x97 = 0.0171364731454*x96;
    const double x98 = x94*x97;
    const double x99 = c4*x76 + s4*x84;
    const double x100 = ddq[4] + dq[3]*x19 + x99;
    const double x101 = -0.01668552685460002*(c6*x90 + dq[5]*x96 - s6*x100) + x98;
    const double x102 = c6*x95 - s6*x91;
    const double x103 = -0.01668552685460002*x102;
    const double x104 = 0.0171364731454*x102;
    const double x105 = x103*x94 - x104*x94;
    const double x106 = c6*x101 - s6*x105;
    const double x107 = 0.03382199999999996*x90 + x106 + x93;
    const double x108 = 0.03382199999999996*x95;
    const double x109 = 0.25324199999999997*x95;
    const double x110 = c5*x22 - s5*x85;
    const double x111 = 0.0171364731454*(ddq[5] - dq[4]*x95 + x110) - x103*x96 + x108*x91
        - x109*x91;
    const double x112 = c5*x107 - s5*x111;
    const double x113 = -0.01778473500000002*(-0.39225*x76 - x16*x77 - x82)
        - 0.0016539803549999656*x11 + 0.00460883622974996*x85 + x112 + x88;
    const double x114 = 0.00460883622974996*x19;
    const double x115 = 0.03382199999999996*x89;
    const double x116 = c6*x105 + s6*x101;
    const double x117 = 0.0016539803549999656*x22 - 0.25324199999999997*x100 + x10*x114 + x115*x95
        + x116 - x19*x87;
    const double x118 = c4*x113 - s4*x117;
    const double x119 = 0.051322656824999736*x21 + x118 + x3*x69 - x68*x8;
    const double x120 = -0.01778473500000002*x85 + x10*x26;
    const double x121 = x16*x68;
    const double x122 = c4*x117 + s4*x113;
    const double x123 = 1.5987592750000013*x82 - 0.051322656824999736*x4 + 0.5915569516747496*x76
        - 0.39225*x120 + x121 - x122;
    const double x124 = c3*x119 + s3*x123;
    const double x125 = -dq[0]*s2*x62;
    const double x126 = x38 + x39;
    const double x127 = s3*x119;
    const double x128 = s2*x65;
    const double x129 = c3*x54 - x57;
    const double x130 = c5*x43;
    const double x131 = -c6*x46 - s6*x130;
    const double x132 = dq[5]*x131;
    const double x133 = dq[3]*x43;
    const double x134 = c3*x74 + dq[2]*x7;
    const double x135 = s3*x71 + x134;
    const double x136 = c3*x71 - x75;
    const double x137 = c4*x135 + s4*x136 + x133;
    const double x138 = dq[4]*s5;
    const double x139 = -x138*x43;
    const double x140 = dq[3]*x47;
    const double x141 = c4*x136 - s4*x135 + x140;
    const double x142 = c5*x141 + x139;
    const double x143 = 0.0171364731454*x94;
    const double x144 = s5*x43;
    const double x145 = x131*x143 - x144*x97;
    const double x146 = -0.01668552685460002*(c6*x142 - s6*x137 + x132) + x145;
    const double x147 = s6*x46;
    const double x148 = c6*x130 - x147;
    const double x149 = 0.0171364731454*s5*x102*x43 - 0.01668552685460002*x148*x94 - x103*x144
        - x143*x148;
    const double x150 = c6*x149 - x108*x144 + x115*x130;
    const double x151 = -0.25324199999999997*x137 + s6*x146 + x150;
    const double x152 = 0.00460883622974996*x43;
    const double x153 = 0.0016539803549999656*x19;
    const double x154 = x10*x152 - x153*x47 - x43*x87;
    const double x155 = x151 + x154;
    const double x156 = x7*x77;
    const double x157 = c2*dq[0];
    const double x158 = 0.425*x74 + 0.1197*c2*s2*x0 + x157*x80;
    const double x159 = 0.25324199999999997*x46;
    const double x160 = 0.25324199999999997*x91;
    const double x161 = -s6*x149 - x144*x160 + x159*x89;
    const double x162 = 0.03382199999999996*x142 + c6*x146 + x161;
    const double x163 = c5*dq[4];
    const double x164 = x163*x43;
    const double x165 = -0.01668552685460002*x96;
    const double x166 = x103*x131 + x148*x165;
    const double x167 = -0.0171364731454*(-s5*x141 - x164) + x166;
    const double x168 = -0.03382199999999996*c5*x43*x91 - 0.03382199999999996*x46*x95 + x130*x160
        + x159*x95;
    const double x169 = -x167 - x168;
    const double x170 = x47*x86 + x47*x87;
    const double x171 = -0.01778473500000002*(-0.39225*x135 - x156 - x158)
        + 0.00460883622974996*x141 + c5*x162 - s5*x169 + x170;
    const double x172 = 0.051322656824999736*x7;
    const double x173 = -0.5915569516747496*x16*x3 + x121 + x172*x8;
    const double x174 = c4*x171 - s4*x155 - x173;
    const double x175 = x10*x48;
    const double x176 = -0.01778473500000002*x141 + x175;
    const double x177 = x67*x7 + x68*x7;
    const double x178 = 1.5987592750000013*x158 + 0.5915569516747496*x135 - 0.39225*x176 - c4*x155
        - s4*x171 + x177;
    const double x179 = -1.5987592750000013*x3;
    const double x180 = x179*x7;
    const double x181 = -9.81*s2;
    const double x182 = x0*x56;
    const double x183 = 0.425*x1;
    const double x184 = 0.13585*x73 + 0.1197*x66 - 0.1197*x74 - 9.81*c2;
    const double x185 = -2.0*x183 - x184;
    const double x186 = 0.13585*x70 + 0.425*x36 - x181;
    const double x187 = -0.425*x182 - 0.1197*x128 - 0.1197*x71 + x186;
    const double x188 = c3*x187 + s3*x185;
    const double x189 = 0.39225*x16;
    const double x190 = 0.39225*x51;
    const double x191 = 0.39225*x8;
    const double x192 = x191*x7;
    const double x193 = 0.0016539803549999656*x10;
    const double x194 = -x114*x47 - x152*x25 + x193*x43;
    const double x195 = 0.01778473500000002*(c4*(c3*x185 - s3*x187 + x189*x40) - s4*(x188 - x190
        - x192)) - 0.0016539803549999656*x137 + c5*x169 + s5*x162 + x194;
    const double x196 = -0.5915569516747496*x51 + 0.39225*x53 + x3*x67 - x69*x7;
    const double x197 = 1.5987592750000013*x188 + 0.051322656824999736*x136 + x195 + x196;
    const double x198 = x55 + x59;
    const double x199 = -x126 - x58;
    const double x200 = x134 - x83;
    const double x201 = -x76;
    const double x202 = c4*x200 + s4*x201 + x133;
    const double x203 = c4*x201 - s4*x200 + x140;
    const double x204 = c5*x203 + x139;
    const double x205 = -0.01668552685460002*(c6*x204 - s6*x202 + x132) + x145;
    const double x206 = -0.25324199999999997*x202 + s6*x205 + x150;
    const double x207 = x154 + x206;
    const double x208 = 0.03382199999999996*x204 + c6*x205 + x161;
    const double x209 = -0.0171364731454*(-s5*x203 - x164) + x166;
    const double x210 = -x168 - x209;
    const double x211 = -0.01778473500000002*(-0.39225*x200 - x156) + 0.00460883622974996*x203
        + c5*x208 - s5*x210 + x170;
    const double x212 = c4*x211 - s4*x207 - x173;
    const double x213 = -0.01778473500000002*x203 + x175;
    const double x214 = 0.5915569516747496*x200 - 0.39225*x213 - c4*x207 - s4*x211 + x177;
    const double x215 = 0.425*ddq[1] + x183 + x184;
    const double x216 = s3*x215;
    const double x217 = 0.1197*x72 + dq[1]*x80 + x186;
    const double x218 = c3*x217 - x216;
    const double x219 = c3*x215 + s3*x217;
    const double x220 = 0.01778473500000002*(c4*(0.39225*x16*x40 - x219) - s4*(c3*x217 - x190 - x192
        - x216)) - 0.0016539803549999656*x202 + c5*x210 + s5*x208 + x194;
    const double x221 = 1.5987592750000013*x218 + 0.051322656824999736*x201 + x196 + x220;
    const double x222 = x26*x42;
    const double x223 = x25*x25;
    const double x224 = -x19;
    const double x225 = -0.01778473500000002*x224;
    const double x226 = -0.01778473500000002*x223 + x19*x225;
    const double x227 = c4*x226 + s4*x222 - x31 - x32;
    const double x228 = c4*x222 - s4*x226 + x28;
    const double x229 = c3*x227 + s3*x228;
    const double x230 = c3*x228 - s3*x227;
    const double x231 = 0.00460883622974996*x25;
    const double x232 = c5*x25;
    const double x233 = s5*x25;
    const double x234 = s6*x19;
    const double x235 = c6*x232 - x234;
    const double x236 = 0.0171364731454*s5*x102*x25 - 0.01668552685460002*x235*x94 - x103*x233
        - x143*x235;
    const double x237 = -c6*x19 - s6*x232;
    const double x238 = dq[3]*x224 - x99;
    const double x239 = c5*x238 - x138*x25;
    const double x240 = -0.01668552685460002*(c6*x239 + dq[5]*x237 - s6*x85) + x143*x237 - x233*x97;
    const double x241 = -0.25324199999999997*x85 + c6*x236 + s6*x240 - x108*x233 + x115*x232;
    const double x242 = x10*x231 - x153*x224 + x241 - x88;
    const double x243 = 0.25324199999999997*x19;
    const double x244 = -0.0171364731454*(-s5*x238 - x163*x25) + x103*x237 + x165*x235;
    const double x245 = 0.03382199999999996*c5*x25*x91 + 0.03382199999999996*x19*x95 - x160*x232
        - x243*x95 - x244;
    const double x246 = 0.03382199999999996*x239 + c6*x240 - s6*x236 - x160*x233 + x243*x89;
    const double x247 = 0.00460883622974996*x238 + c5*x246 - s5*x245 + x224*x86 + x224*x87;
    const double x248 = c4*x247 - s4*x242 - x122;
    const double x249 = -0.01778473500000002*x238 + x10*x225;
    const double x250 = -0.39225*x249 - c4*x242 - s4*x247 - x118;
    const double x251 = 0.01778473500000002*(-c4*(0.39225*x21 - x189*x8 + x219) - s4*(0.39225*x4
        + 0.39225*x9 + x218)) - 0.0016539803549999656*x85 - 0.00460883622974996*x223 + c5*x245
        + s5*x246 + x10*x86 - x114*x224;
    const double x252 = 0.39225*x228 + x251;
    const double x253 = -x95;
    const double x254 = c6*x89;
    const double x255 = -0.01668552685460002*x94;
    const double x256 = 0.0171364731454*x253;
    const double x257 = -x102*x256 + x103*x253 - x143*x254 + x254*x255;
    const double x258 = s6*x143;
    const double x259 = dq[5]*s6;
    const double x260 = dq[4]*x253 + x110;
    const double x261 = -0.01668552685460002*(c6*x260 - x259*x89) + x256*x96 - x258*x89;
    const double x262 = 0.03382199999999996*x89*x89 + c6*x257 + s6*x261 + x108*x253;
    const double x263 = s6*x103;
    const double x264 = -0.0171364731454*x90 - x165*x254 + x263*x89;
    const double x265 = x115*x91 + x264 - x93;
    const double x266 = 0.03382199999999996*x260 + c6*x261 - s6*x257 + x160*x253;
    const double x267 = -c5*x111 + c5*x266 - s5*x107 - s5*x265;
    const double x268 = -c4*x262 - s4*x267;
    const double x269 = c4*x267 - s4*x262;
    const double x270 = c5*x265 + s5*x266 + x112;
    const double x271 = x165*x94 - x98;
    const double x272 = -x102;
    const double x273 = -0.01668552685460002*(-c6*x100 + dq[5]*x272 - s6*x90) + x143*x272;
    const double x274 = c6*x271 + s6*x273 + x106;
    const double x275 = 0.01668552685460002*x96*x96 - x103*x272;
    const double x276 = c6*x273 - s6*x271 - x116;
    const double x277 = c5*x276 - s5*x275;
    const double x278 = -c4*x274 - s4*x277;
    const double x279 = c4*x277 - s4*x274;
    const double x280 = c5*x275 + s5*x276;
    const double x281 = 2.0*dq[0];
    const double x282 = x281*x35;
    const double x283 = s3*s2 - x5;
    const double x284 = x283*x40;
    const double x285 = -0.01778473500000002*s4;
    const double x286 = x12 + x14;
    const double x287 = c4*x286 - s4*x283;
    const double x288 = x287*x42;
    const double x289 = c4*x283 + s4*x286;
    const double x290 = -x289;
    const double x291 = -0.01778473500000002*x290;
    const double x292 = x19*x291 + x26*x287;
    const double x293 = 1.5987592750000013*x284 + c4*x292 + x285*x288;
    const double x294 = -0.01778473500000002*c4;
    const double x295 = -s4*x292 + x288*x294;
    const double x296 = x283*x41 + x286*x52 + x295;
    const double x297 = c3*x293 + s3*x296;
    const double x298 = 2.0*c2;
    const double x299 = s3*x293;
    const double x300 = c3*x296 - x299;
    const double x301 = 0.051322656824999736*x8;
    const double x302 = c5*x287;
    const double x303 = s5*x287;
    const double x304 = dq[1]*x12 + dq[1]*x14 + dq[2]*x286;
    const double x305 = c3*c2*dq[1] - dq[1]*s3*s2 - dq[2]*x283;
    const double x306 = c4*x304 + dq[3]*x287 + s4*x305;
    const double x307 = c6*x302 - s6*x289;
    const double x308 = 0.0171364731454*s5*x102*x287 - 0.01668552685460002*x307*x94 - x103*x303
        - x143*x307;
    const double x309 = -c6*x289 - s6*x302;
    const double x310 = c4*x305 + dq[3]*x290 - s4*x304;
    const double x311 = c5*x310 - x138*x287;
    const double x312 = -0.01668552685460002*(c6*x311 + dq[5]*x309 - s6*x306) + x143*x309
        - x303*x97;
    const double x313 = -0.25324199999999997*x306 + c6*x308 + s6*x312 - x108*x303 + x115*x302;
    const double x314 = 0.00460883622974996*x10*x287 - x153*x290 - x287*x87 + x313;
    const double x315 = 0.13585*x281;
    const double x316 = -0.1197*dq[0]*x56 - 0.1197*x282 + s2*x79 + x315 + x81;
    const double x317 = -0.0171364731454*(-s5*x310 - x163*x287) + x103*x309 + x165*x307;
    const double x318 = 0.03382199999999996*c5*x287*x91 + 0.03382199999999996*x289*x95 - x109*x289
        - x160*x302 - x317;
    const double x319 = s5*x160;
    const double x320 = 0.03382199999999996*x311 + c6*x312 - s6*x308 - x287*x319 + x289*x92;
    const double x321 = -0.01778473500000002*(-0.39225*x304 - x286*x77 - x316)
        + 0.00460883622974996*x310 + c5*x320 - s5*x318 + x290*x86 + x290*x87;
    const double x322 = 0.5915569516747496*x283*x3 + c4*x321 - s4*x314 - x283*x68 - x286*x301;
    const double x323 = -0.01778473500000002*x310 + x10*x291;
    const double x324 = 1.5987592750000013*x316 + 0.5915569516747496*x304 - 0.39225*x323 - c4*x314
        - s4*x321 + x286*x67 + x286*x68;
    const double x326 = 0.425*x282;
    const double x327 = 0.85*c2*x13 + s3*x326;
    const double x328 = 0.01778473500000002*(c4*(-0.85*s2*x15 + 0.39225*x284 + c3*x326)
        - s4*(-x189*x283 - x191*x286 + x327)) - 0.0016539803549999656*x306 + c5*x318 + s5*x320
        - x114*x290 + x193*x287 - x231*x287;
    const double x329 = 1.5987592750000013*x327 + 0.051322656824999736*x283*x3
        + 0.051322656824999736*x305 - 0.5915569516747496*x16*x283 + 0.39225*x295 - x286*x69 + x328;
    const double x330 = 2.0*dq[1];
    const double x331 = 2.0*dq[2] + x330;
    const double x332 = 2.0*dq[3] + x331;
    const double x333 = x294*x332;
    const double x334 = c3*x333;
    const double x335 = -0.01778473500000002*s4*x332 + 1.5987592750000013*x331;
    const double x336 = -s3*x335 + x334;
    const double x337 = s2*x336;
    const double x338 = s3*x333;
    const double x339 = c3*x335 + x338;
    const double x340 = -0.1197*x336;
    const double x341 = 0.85*x60;
    const double x342 = 2.0*x189;
    const double x343 = x130 + x163;
    const double x344 = s5*x259;
    const double x345 = c5*x97 - s5*x258;
    const double x346 = -0.01668552685460002*(c6*x343 - x147 - x344) + x345;
    const double x347 = c6*s5;
    const double x348 = c6*x143;
    const double x349 = c5*x103 - c5*x104 - s5*x348 + x255*x347;
    const double x350 = c5*x160 - s6*x349;
    const double x351 = 0.03382199999999996*x343 + c6*x346 + x350;
    const double x352 = s5*x263 - x165*x347;
    const double x353 = 0.0171364731454*(-x138 - x144) + x352;
    const double x354 = 0.03382199999999996*s5*x91 - x319;
    const double x355 = x353 + x354;
    const double x356 = s5*x355;
    const double x357 = 0.0016539803549999656*x332;
    const double x358 = 0.22402883622975006*x25 - x357;
    const double x359 = -0.01778473500000002*(-x341 - x342) + c5*x351 + x152 - x356 + x358;
    const double x360 = c6*x349 + c5*x108 + s5*x115;
    const double x361 = s6*x346 - x159 + x360;
    const double x362 = -0.22402883622975006*x19 + x114;
    const double x363 = x361 + x362;
    const double x364 = -0.5956519516747503*x8 - s4*x363 + x69;
    const double x365 = c4*x359 + x364;
    const double x366 = x26 + x44;
    const double x367 = -1.1872089033495*x16 + 0.051322656824999736*x331 + 0.39225*x366 + c4*x363;
    const double x368 = 1.5987592750000013*x341 - s4*x359 - x367;
    const double x369 = 0.425*(2.0*x41 + x366) - 0.1197*x339;
    const double x370 = 0.425*x336;
    const double x371 = 2.0*x79;
    const double x372 = s3*x371;
    const double x373 = 0.39225*x331;
    const double x374 = 0.0016539803549999656*x47 + c5*x355 + s5*x351 + x153;
    const double x375 = 0.01778473500000002*(c4*(c3*x371 + x373) - s4*x372) + x374;
    const double x376 = 0.39225*x333;
    const double x377 = x172 + x301 + x376;
    const double x378 = 1.5987592750000013*x372 + x375 + x377;
    const double x379 = -x361;
    const double x380 = 0.01778473500000002*x342 + 0.22402883622975006*x25 + 0.00460883622974996*x43
        + c5*x351 - x356 - x357;
    const double x381 = c4*x380 + x364;
    const double x382 = -s4*x380 - x367;
    const double x383 = -x294*x373 + x374;
    const double x384 = x377 + x383;
    const double x385 = x285*x332;
    const double x386 = c3*x385 + x338;
    const double x387 = -s3*x385 + x334;
    const double x388 = x163 + x232;
    const double x389 = -0.01668552685460002*(c6*x388 - x234 - x344) + x345;
    const double x390 = s6*x389 - x243 + x360;
    const double x391 = x362 + x390;
    const double x392 = 0.03382199999999996*x388 + c6*x389 + x350;
    const double x393 = 0.0171364731454*(-x138 - x233) + x352;
    const double x394 = x354 + x393;
    const double x395 = c5*x392 - s5*x394 + x231 + x358;
    const double x396 = c4*x395 - s4*x391;
    const double x397 = -0.7845*x26 - c4*x391 - s4*x395;
    const double x398 = 0.0016539803549999656*x224 + c5*x394 + s5*x392 + x153;
    const double x399 = x376 + x398;
    const double x400 = 0.0171364731454*s6*x94 - s6*x255;
    const double x401 = -0.01668552685460002*(-c6*dq[5] + c6*x89) - x348;
    const double x402 = c6*x400 + s6*x401;
    const double x403 = c6*x401 - s6*x400 + x115 + x92;
    const double x404 = c6*x103 + s6*x165 + x256;
    const double x405 = x108 - x109 + x404;
    const double x406 = c5*x403 - s5*x405;
    const double x407 = -c4*x402 - s4*x406;
    const double x408 = c4*x406 - s4*x402;
    const double x409 = c5*x405 + s5*x403;
    const double x410 = x103 - x104;
    const double x411 = x165 + x97;
    const double x412 = c6*x410 + s6*x411;
    const double x413 = c6*x411 - s6*x410;
    const double x414 = c5*x413;
    const double x415 = -c4*x412 - s4*x414;
    const double x416 = c4*x414 - s4*x412;
    const double x417 = s5*x413;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -0.13585*(-c2*(2.0*x2 + x55) - c2*(4.432922500000001*ddq[1] + c3*x33 - x2 - x30)
        - s2*(-4.432922500000001*x0*x56 - x37 - x58) + s2*(4.432922500000001*x34 - x37 + x38 + x39))
        + c2*(-0.1197*x59 - 1.7550195384100018*x66 - 0.19371331274999942*ddq[1] + x124 + x64)
        - c2*(-0.425*(-1.5987592750000013*x135 + x176 + x180) + 0.1197*x55 + 1.7550195384100018*x74
        - 0.19371331274999942*x1 + c3*x178 - s3*x174 + x64) + s2*(-0.1197*x129
        + 1.7550195384100018*x128 - 0.19371331274999942*x36 + c3*x174 + s3*x178 + x125)
        + s2*(4.432922500000001*x78 - 0.425*(-1.5987592750000013*x76 + x120 + x3*x41) + 0.1197*x126
        + 1.7550195384100018*x72 + 0.19371331274999942*x34 + c3*x123 - x125 - x127);
    out[7] = 4.432922500000001*(0.13585*c2*ddq[0] - x181) + 0.425*x129 - 1.7550195384100018*x182
        + 1.7550195384100018*x36 - 0.19371331274999942*x128 - 0.19371331274999942*x71 + x197;
    out[8] = x197;
    out[9] = x195;
    out[10] = -x151;
    out[11] = -x167;
    out[12] = -0.13585*(-c2*x198 - s2*x199) - c2*(-0.425*(-1.5987592750000013*x200 + x180 + x213)
        + 0.1197*x198 + c3*x214 - s3*x212 - x124) + s2*(-0.1197*x199 + c3*x123 + c3*x212 + s3*x214
        - x127);
    out[13] = 0.425*x199 + x221;
    out[14] = x221;
    out[15] = x220;
    out[16] = -x206;
    out[17] = -x209;
    out[18] = -0.13585*(-c2*x229 - s2*x230) - c2*(-0.425*x249 + 0.1197*x229 + c3*x250 - s3*x248)
        + s2*(-0.1197*x230 + c3*x248 + s3*x250);
    out[19] = 0.425*x230 + x252;
    out[20] = x252;
    out[21] = x251;
    out[22] = -x241;
    out[23] = -x244;
    out[24] = -c2*(c3*x268 - s3*x269) + s2*(c3*x269 + s3*x268);
    out[25] = x270;
    out[26] = x270;
    out[27] = x270;
    out[28] = -x262;
    out[29] = x264;
    out[30] = -c2*(c3*x278 - s3*x279) + s2*(c3*x279 + s3*x278);
    out[31] = x280;
    out[32] = x280;
    out[33] = x280;
    out[34] = -x274;
    out[35] = x275;
    out[36] = -0.13585*(-c2*(4.432922500000001*x282 + x297) - s2*(4.432922500000001*x298*x60
        + c3*x296 - x299)) - c2*(4.432922500000001*x315 - 0.425*(-1.5987592750000013*x304
        + x179*x286 + x323) + 0.1197*x297 + 1.7550195384100018*dq[1]*s2
        - 0.19371331274999942*dq[0]*x56 + c3*x324 - s3*x322 + s2*x62) + s2*(-0.1197*x300
        - 1.7550195384100018*c2*dq[1] + c3*x322 + c2*x61 + s3*x324 + x63);
    out[37] = 0.425*x300 + 1.7550195384100018*x298*x60 + x329;
    out[38] = x329;
    out[39] = x328;
    out[40] = -x313;
    out[41] = -x317;
    out[42] = -0.13585*(-c2*(4.432922500000001*x330 + x339) - x337)
        - c2*(3.5251464768200025*dq[0]*s2 + 0.19371331274999942*x330 + c3*x368 - s3*x365 - x369)
        + s2*(0.01510739999999866*x157 + c3*x365 + s3*x368 + x340);
    out[43] = x370 + x378;
    out[44] = x378;
    out[45] = x375;
    out[46] = x379;
    out[47] = x353;
    out[48] = -0.13585*(-c2*x339 - x337) - c2*(c3*x382 - s3*x381 - x369) + s2*(c3*x381 + s3*x382
        + x340);
    out[49] = x370 + x384;
    out[50] = x384;
    out[51] = x383;
    out[52] = x379;
    out[53] = x353;
    out[54] = -0.13585*(-c2*x386 - s2*x387) - c2*(0.1197*x386 - 0.85*x26 + c3*x397 - s3*x396)
        + s2*(-0.1197*x387 + c3*x396 + s3*x397);
    out[55] = 0.425*x387 + x399;
    out[56] = x399;
    out[57] = x398;
    out[58] = -x390;
    out[59] = x393;
    out[60] = -c2*(c3*x407 - s3*x408) + s2*(c3*x408 + s3*x407);
    out[61] = x409;
    out[62] = x409;
    out[63] = x409;
    out[64] = -x402;
    out[65] = x404;
    out[66] = -c2*(c3*x415 - s3*x416) + s2*(c3*x416 + s3*x415);
    out[67] = x417;
    out[68] = x417;
    out[69] = x417;
    out[70] = -x412;
    out[71] = 0.0;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 220 (add 77, mul 133, div 0, calls 10)
 */
void ur5_fixed_kinetic_energy(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                              const double p[UR5_FIXED_NP], double out[1])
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
    const double x1 = c2*c2*x0;
    const double x2 = dq[1] + dq[2];
    const double x3 = dq[3] + x2;
    const double x4 = dq[0]*s2;
    const double x5 = c3*x4;
    const double x6 = c2*dq[0];
    const double x7 = s3*x6;
    const double x8 = x5 + x7;
    const double x9 = c3*x6;
    const double x10 = dq[0]*s3*s2 - x9;
    const double x11 = 0.13585*x4;
    const double x12 = c4*x8;
    const double x13 = s4*x10;
    const double x14 = x12 - x13;
    const double x15 = s4*x8;
    const double x16 = c4*x10;
    const double x17 = x15 + x16;
    const double x18 = -x17;
    const double x19 = 0.21942*x15 + 0.21942*x16;
    const double x20 = dq[4] + x17;
    const double x21 = s5*x3;
    const double x22 = c5*x14;
    const double x23 = x21 + x22;
    const double x24 = c5*x3;
    const double x25 = s5*x14;
    const double x26 = x24 - x25;
    const double x27 = 0.425*x6;
    const double x28 = 0.016149999999999998*x6;
    const double x29 = 0.425*dq[1] - 0.1197*x4 + x11;
    const double x30 = c3*x28 - s3*x29;
    const double x31 = c3*x29 + s3*x28;
    const double x32 = s6*x20;
    const double x33 = c6*x23;
    const double x34 = c6*x20;
    const double x35 = s6*x23;
    const double x36 = -0.39225*x10 + x27;
    const double x37 = 0.39225*x2 + x31;
    const double x38 = c4*x30 - s4*x37;
    const double x39 = c4*x37 + s4*x30;
    const double x40 = 0.093*x14 + x39;
    const double x41 = 0.093*x18 + x38;
    const double x42 = c5*x41 + s5*x36;
    const double x43 = s5*x41;
    const double x44 = 0.09465*x26 + x42;
    out[0] = 0.5*x10*(0.049443313556*dq[0]*s3*s2 - 0.049443313556*x9) + 0.5*x14*(0.111172755531*x12
        - 0.111172755531*x13) - 0.5*x18*x19 + 0.5*x2*(0.049443313556*dq[1] + 0.049443313556*dq[2])
        + 0.5*x20*(0.21942*dq[4] + x19) + 0.5*x23*(0.111172755531*x21 + 0.111172755531*x22)
        + 0.5*x26*(0.111172755531*x24 - 0.111172755531*x25) + 0.5*x3*(0.111172755531*dq[1]
        + 0.111172755531*dq[2] + 0.111172755531*dq[3]) + 0.5*x8*(0.004095*x5 + 0.004095*x7)
        + 0.5*(dq[5] + x26)*(0.0171364731454*dq[5] + 0.0171364731454*x24 - 0.0171364731454*x25)
        + 0.5*(-x32 + x33)*(-0.0171364731454*x32 + 0.0171364731454*x33) + 0.5*(-x34
        - x35)*(-0.033822*x34 - 0.033822*x35) + 1.1375*(x30*x30 + (0.25*dq[1] + 0.25*dq[2]
        + x31)*(0.25*dq[1] + 0.25*dq[2] + x31) + (-0.25*s3*x4 + 0.25*x9 + x27)*(-0.25*s3*x4
        + 0.25*x9 + x27)) + 4.1965*(0.0968552225*x1 + (0.28*dq[1] + x11)*(0.28*dq[1] + x11))
        + 0.6095*(x36*x36 + x38*x38 + x39*x39) + 0.6095*(x40*x40 + x42*x42 + (c5*x36 - x43)*(c5*x36
        - x43)) + 0.09395*((-c6*x40 - s6*x44)*(-c6*x40 - s6*x44) + (c6*x44 - s6*x40)*(c6*x44
        - s6*x40) + (-0.09465*x23 + c5*x36 - x43)*(-0.09465*x23 + c5*x36 - x43))
        + 0.0075537*s2*s2*x0 + 0.00333*x0 + 0.113445337955*dq[1]*dq[1] + 0.113445337955*x1;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 37 (add 14, mul 17, div 0, calls 6)
 */
void ur5_fixed_potential_energy(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                                double out[1])
{
    (void)p;
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x2 = c3*s2;
    const double x3 = c2*s3;
    const double x4 = -x2 - x3;
    const double x5 = 0.87464979 - 4.16925*s2 + 3.8479725*x4;
    const double x6 = -x5;
    out[0] = 3.236204223 - 2.438*x6 - 2.275*(-0.87464979 + 4.16925*s2 + 2.4525*x2 + 2.4525*x3)
        - 8.393*(-0.87464979 + 2.7468*s2) - 0.1879*(-0.9285165*(c4*(-c3*c2 + s3*s2) - s4*x4) - x5);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_fixed_drive_constants(const double p[UR5_FIXED_NP], double out[UR5_FIXED_NQ*6])
{
    (void)p;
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
}

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter UR5_FIXED_REG_* = j (the table above)
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x60, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1518 (add 587, mul 921, div 0, calls 10)
 */
void ur5_fixed_regressor(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                         const double ddq[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                         double out[UR5_FIXED_NQ*UR5_FIXED_NR])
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
    const double x1 = 9.81*s2 + 0.13585*x0;
    const double x2 = ((981.0/100.0))*c2;
    const double x3 = -0.13585*ddq[0]*s2 + x2;
    const double x4 = -s2*x3;
    const double x5 = dq[0]*dq[0];
    const double x6 = 0.13585*x5;
    const double x7 = c2*s2;
    const double x8 = x5*x7;
    const double x9 = c2*(ddq[1] - x8);
    const double x10 = dq[1]*dq[1];
    const double x11 = s2*s2;
    const double x12 = x11*x5;
    const double x13 = ddq[1] + x8;
    const double x14 = c2*c2;
    const double x15 = x14*x5;
    const double x16 = dq[0]*dq[1];
    const double x17 = x16*x7;
    const double x18 = dq[0]*dq[1]*s2 - x0;
    const double x19 = ddq[0]*s2;
    const double x20 = c2*x16;
    const double x21 = -x10;
    const double x22 = x19 + x20;
    const double x23 = 0.13585*x19 + 0.1197*x20 - 0.1197*x22 + 0.425*ddq[1] + 0.425*x8 - x2;
    const double x24 = dq[0]*s2;
    const double x25 = -0.1197*x24 + 0.425*dq[1];
    const double x26 = 0.1197*x18 + 0.425*x15 + dq[1]*x25 + x1;
    const double x27 = c3*x23 + s3*x26;
    const double x28 = c3*x27;
    const double x29 = c3*x26 - s3*x23;
    const double x30 = -s3*x29 + x28;
    const double x31 = -0.1197*x15 + 0.425*x18 + x24*x25 + x6;
    const double x32 = -x31;
    const double x33 = s3*x27;
    const double x34 = c3*x29 + x33;
    const double x35 = c2*dq[0];
    const double x36 = c3*x35 - dq[0]*s3*s2;
    const double x37 = -x36;
    const double x38 = c3*x24 + s3*x35;
    const double x39 = -x38;
    const double x40 = ddq[1] + ddq[2];
    const double x41 = -x37*x39 + x40;
    const double x42 = dq[1] + dq[2];
    const double x43 = x42*x42;
    const double x44 = x38*x39 - x43;
    const double x45 = c3*x44 - s3*x41;
    const double x46 = c3*x41 + s3*x44;
    const double x47 = x37*x42;
    const double x48 = c3*x22;
    const double x49 = s3*x18;
    const double x50 = dq[2]*x37;
    const double x51 = -x48 + x49 + x50;
    const double x52 = x47 + x51;
    const double x53 = x37*x38;
    const double x54 = -x53;
    const double x55 = x40 + x54;
    const double x56 = -x55;
    const double x57 = -x42;
    const double x58 = x37*x37;
    const double x59 = -x58;
    const double x60 = x42*x57 + x59;
    const double x61 = c3*x56 - s3*x60;
    const double x62 = c3*x60 + s3*x56;
    const double x63 = c3*x18 + dq[2]*x38 + s3*x22;
    const double x64 = -x38*x42 + x63;
    const double x65 = -x64;
    const double x66 = -x36*x42 - x51;
    const double x67 = c3*x65 + s3*x66;
    const double x68 = c3*x66 - s3*x65;
    const double x69 = -x29;
    const double x70 = -x38*x38;
    const double x71 = s3*x47;
    const double x72 = c3*x47;
    const double x73 = x38*x42;
    const double x74 = x63 + x73;
    const double x75 = -x52;
    const double x76 = x58 + x70;
    const double x77 = x43 + x59;
    const double x78 = x40 + x53;
    const double x79 = c3*x73;
    const double x80 = -x51;
    const double x81 = -s3*x73;
    const double x82 = -x43 - x70;
    const double x83 = x47 + x48 - x49 - x50;
    const double x84 = 0.39225*x63 + 0.39225*x73 + x31;
    const double x85 = -x84;
    const double x86 = 0.39225*x85;
    const double x87 = 0.39225*x43 + 0.39225*x58 + x29;
    const double x88 = c4*x87;
    const double x89 = 0.39225*x40 - 0.39225*x53 + x27;
    const double x90 = s4*x89;
    const double x91 = x88 - x90;
    const double x92 = s4*x91;
    const double x93 = c4*x89 + s4*x87;
    const double x94 = -x93;
    const double x95 = -c4*x94 - x92;
    const double x96 = c4*x91;
    const double x97 = -s4*x94 + x96;
    const double x98 = c3*x95 - s3*x97;
    const double x99 = c3*x97 + s3*x95;
    const double x100 = 0.39225*x95;
    const double x101 = c4*x37 + s4*x38;
    const double x102 = c4*x38 - s4*x37;
    const double x103 = ddq[3] + x40;
    const double x104 = -x101*x102 + x103;
    const double x105 = dq[3] + x42;
    const double x106 = -x105*x105;
    const double x107 = -x101;
    const double x108 = x101*x107 + x106;
    const double x109 = c4*x108 - s4*x104;
    const double x110 = -c4*x104 - s4*x108;
    const double x111 = c3*x109 + s3*x110;
    const double x112 = c3*x110 - s3*x109;
    const double x113 = s4*x84;
    const double x114 = x102*x105;
    const double x115 = c4*x63 + dq[3]*x102 + s4*x80;
    const double x116 = x114 + x115;
    const double x117 = -0.39225*x116 - c4*x84;
    const double x118 = -0.39225*x110 + x93;
    const double x119 = -x105;
    const double x120 = x102*x102;
    const double x121 = x105*x119 - x120;
    const double x122 = x102*x107;
    const double x123 = -x122;
    const double x124 = x103 + x123;
    const double x125 = -x124;
    const double x126 = c4*x125 - s4*x121;
    const double x127 = -c4*x121 - s4*x125;
    const double x128 = c3*x126 + s3*x127;
    const double x129 = c3*x127 - s3*x126;
    const double x130 = c4*x85;
    const double x131 = c4*x80 + dq[3]*x107 - s4*x63;
    const double x132 = -x107*x119 + x131;
    const double x133 = -0.39225*x132 - s4*x85;
    const double x134 = 0.39225*x127 - x88 + x90;
    const double x135 = -x102;
    const double x136 = -x105*x135 - x115;
    const double x137 = -x105*x107 + x131;
    const double x138 = -x137;
    const double x139 = c4*x136 - s4*x138;
    const double x140 = -c4*x138 - s4*x136;
    const double x141 = c3*x139 + s3*x140;
    const double x142 = c3*x140 - s3*x139;
    const double x143 = c4*x93 - x92;
    const double x144 = x107*x107;
    const double x145 = x102*x135 - x144;
    const double x146 = -0.39225*x145 - s4*x93 - x96;
    const double x147 = 0.39225*x140;
    const double x148 = c4*x114;
    const double x149 = -s4*x131 - x148;
    const double x150 = s4*x114;
    const double x151 = c4*x131 - x150;
    const double x152 = x105*x107;
    const double x153 = x131 + x152;
    const double x154 = -x116;
    const double x155 = -c4*x153 - s4*x154;
    const double x156 = c4*x154 - s4*x153;
    const double x157 = x120 - x144;
    const double x158 = -x106 - x120;
    const double x159 = x103 + x122;
    const double x160 = -c4*x158 - s4*x159;
    const double x161 = c4*x159 - s4*x158;
    const double x162 = -s4*x152;
    const double x163 = -x115;
    const double x164 = -c4*x163 - x162;
    const double x165 = c4*x152;
    const double x166 = -s4*x163 - x165;
    const double x167 = x106 + x144;
    const double x168 = -c4*x124 - s4*x167;
    const double x169 = c4*x167 - s4*x124;
    const double x170 = x114 - x115;
    const double x171 = x148 + x162;
    const double x172 = x150 + x165;
    const double x173 = 0.093*x131 - 0.093*x152 + x93;
    const double x174 = -x173;
    const double x175 = -0.093*x120 - 0.093*x144 - x84;
    const double x176 = 0.093*x114 + 0.093*x163 + x91;
    const double x177 = c5*x176 + s5*x175;
    const double x178 = c5*x177;
    const double x179 = c5*x175;
    const double x180 = s5*x176;
    const double x181 = x179 - x180;
    const double x182 = -s5*x181 + x178;
    const double x183 = c4*x182;
    const double x184 = -s4*x174 + x183;
    const double x185 = c4*x174;
    const double x186 = s4*x182;
    const double x187 = -x185 - x186;
    const double x188 = c3*x184 + s3*x187;
    const double x189 = c3*x187 - s3*x184;
    const double x190 = -0.093*x185 - 0.093*x186;
    const double x191 = s5*x177;
    const double x192 = c5*x181 + x191;
    const double x193 = -0.39225*x192 + 0.093*s4*x174 - 0.093*x183;
    const double x194 = 0.39225*x187;
    const double x195 = dq[4] + x101;
    const double x196 = c5*x102 + s5*x105;
    const double x197 = x195*x196;
    const double x198 = c5*x103;
    const double x199 = dq[4]*x196;
    const double x200 = s5*x131;
    const double x201 = -x198 + x199 + x200;
    const double x202 = -x197 - x201;
    const double x203 = -x195*x195;
    const double x204 = c5*x105 - s5*x102;
    const double x205 = -x204;
    const double x206 = x203 + x204*x205;
    const double x207 = ddq[4] + x115;
    const double x208 = -x196*x205 + x207;
    const double x209 = c5*x206 - s5*x208;
    const double x210 = c4*x209 - s4*x202;
    const double x211 = -c4*x202 - s4*x209;
    const double x212 = c3*x210 + s3*x211;
    const double x213 = c3*x211 - s3*x210;
    const double x214 = -0.093*x202 - s5*x174;
    const double x215 = 0.093*x209 - x179 + x180;
    const double x216 = c4*x214 - s4*x215;
    const double x217 = c5*x208 + s5*x206;
    const double x218 = -0.39225*x217 - c4*x215 - s4*x214;
    const double x219 = c5*x174;
    const double x220 = 0.39225*x211 + x219;
    const double x221 = -x195;
    const double x222 = c5*x131 + dq[4]*x204 + s5*x103;
    const double x223 = x204*x221 - x222;
    const double x224 = x196*x196;
    const double x225 = x195*x221 - x224;
    const double x226 = x196*x204;
    const double x227 = -x226;
    const double x228 = x207 + x227;
    const double x229 = -x228;
    const double x230 = c5*x229 - s5*x225;
    const double x231 = c4*x230 - s4*x223;
    const double x232 = -c4*x223 - s4*x230;
    const double x233 = c3*x231 + s3*x232;
    const double x234 = c3*x232 - s3*x231;
    const double x235 = -0.093*x223 + c5*x173;
    const double x236 = 0.093*x230 + x177;
    const double x237 = c4*x235 - s4*x236;
    const double x238 = c5*x225 + s5*x229;
    const double x239 = -0.39225*x238 - c4*x236 - s4*x235;
    const double x240 = s5*x173;
    const double x241 = 0.39225*x232 + x240;
    const double x242 = x204*x204;
    const double x243 = -x242;
    const double x244 = -x196;
    const double x245 = -x196*x244 - x243;
    const double x246 = -x195*x244 - x201;
    const double x247 = -x195*x204 + x222;
    const double x248 = -x247;
    const double x249 = c5*x246 - s5*x248;
    const double x250 = c4*x249;
    const double x251 = -s4*x245 + x250;
    const double x252 = s4*x249;
    const double x253 = -c4*x245 - x252;
    const double x254 = c3*x251 + s3*x253;
    const double x255 = c3*x253 - s3*x251;
    const double x256 = -x181;
    const double x257 = -0.093*x245 + c5*x256 - x191;
    const double x258 = -0.093*x252 + c4*x257;
    const double x259 = c5*x248 + s5*x246;
    const double x260 = -0.39225*x259 - 0.093*x250 - s4*x257;
    const double x261 = s5*x256 + x178;
    const double x262 = 0.39225*x253 + x261;
    const double x263 = c4*x226;
    const double x264 = s5*x197;
    const double x265 = c5*x222 - x264;
    const double x266 = -s4*x265 - x263;
    const double x267 = s4*x226;
    const double x268 = c4*x265 - x267;
    const double x269 = c5*x197;
    const double x270 = s5*x222 + x269;
    const double x271 = x224 + x243;
    const double x272 = -x271;
    const double x273 = x195*x204;
    const double x274 = x222 + x273;
    const double x275 = c5*x202 - s5*x274;
    const double x276 = -c4*x272 - s4*x275;
    const double x277 = c4*x275 - s4*x272;
    const double x278 = c5*x274 + s5*x202;
    const double x279 = -x203 - x224;
    const double x280 = x207 + x226;
    const double x281 = c5*x280 - s5*x279;
    const double x282 = -c4*x248 - s4*x281;
    const double x283 = c4*x281 - s4*x248;
    const double x284 = c5*x279 + s5*x280;
    const double x285 = c5*x273;
    const double x286 = -x201;
    const double x287 = -s5*x286 - x285;
    const double x288 = -s4*x287 + x263;
    const double x289 = c4*x287 + x267;
    const double x290 = -s5*x273;
    const double x291 = c5*x286 + x290;
    const double x292 = x198 - x199 - x200;
    const double x293 = x197 + x292;
    const double x294 = -x293;
    const double x295 = x203 + x242;
    const double x296 = c5*x295 - s5*x228;
    const double x297 = -c4*x294 - s4*x296;
    const double x298 = c4*x296 - s4*x294;
    const double x299 = c5*x228 + s5*x295;
    const double x300 = -x207;
    const double x301 = x264 + x285;
    const double x302 = -c4*x300 - s4*x301;
    const double x303 = c4*x301 - s4*x300;
    const double x304 = -x269 - x290;
    const double x305 = -0.09465*x224 - 0.09465*x242 + x173;
    const double x306 = s6*x305;
    const double x307 = 0.09465*x197 + 0.09465*x286 + x177;
    const double x308 = c6*x307;
    const double x309 = -x306 + x308;
    const double x310 = s6*x309;
    const double x311 = c6*x305 + s6*x307;
    const double x312 = -x311;
    const double x313 = c6*x312 + x310;
    const double x314 = -0.09465*x222 + 0.09465*x273 + x181;
    const double x315 = s5*x314;
    const double x316 = c6*x309;
    const double x317 = -s6*x312 + x316;
    const double x318 = c5*x317;
    const double x319 = -x315 + x318;
    const double x320 = c4*x319;
    const double x321 = -s4*x313 + x320;
    const double x322 = s4*x319;
    const double x323 = -c4*x313 - x322;
    const double x324 = c3*x321 + s3*x323;
    const double x325 = c3*x323 - s3*x321;
    const double x326 = c5*x314;
    const double x327 = s5*x317;
    const double x328 = -0.093*x313 - 0.09465*x326 - 0.09465*x327;
    const double x329 = -0.093*x322 + c4*x328;
    const double x330 = x326 + x327;
    const double x331 = -0.39225*x330 - 0.093*x320 - s4*x328;
    const double x332 = -0.09465*x315 + 0.09465*x318;
    const double x333 = 0.39225*x323 + x332;
    const double x334 = dq[5] + x204;
    const double x335 = -x334*x334;
    const double x336 = c6*x195 + s6*x196;
    const double x337 = -x336;
    const double x338 = x335 + x336*x337;
    const double x339 = c6*x196 - s6*x195;
    const double x340 = -ddq[5] + x201;
    const double x341 = -x336*x339 - x340;
    const double x342 = c6*x341 + s6*x338;
    const double x343 = x334*x339;
    const double x344 = c6*x207 + dq[5]*x339 + s6*x222;
    const double x345 = x343 + x344;
    const double x346 = c6*x338 - s6*x341;
    const double x347 = c5*x346 - s5*x345;
    const double x348 = c4*x347 - s4*x342;
    const double x349 = -c4*x342 - s4*x347;
    const double x350 = c3*x348 + s3*x349;
    const double x351 = c3*x349 - s3*x348;
    const double x352 = -x314;
    const double x353 = c6*x352;
    const double x354 = 0.093*x347 + x353;
    const double x355 = -0.09465*x345 - s6*x352;
    const double x356 = 0.09465*x346 - x311;
    const double x357 = -0.093*x342 + c5*x355 - s5*x356;
    const double x358 = c4*x357 - s4*x354;
    const double x359 = c5*x345 + s5*x346;
    const double x360 = -0.39225*x359 - c4*x354 - s4*x357;
    const double x361 = c5*x356 + s5*x355;
    const double x362 = 0.39225*x349 + x361;
    const double x363 = x339*x339;
    const double x364 = -x334;
    const double x365 = x334*x364 - x363;
    const double x366 = x337*x339;
    const double x367 = x340 + x366;
    const double x368 = c6*x365 + s6*x367;
    const double x369 = c6*x222 + dq[5]*x337 - s6*x207;
    const double x370 = -x337*x364 + x369;
    const double x371 = c6*x367 - s6*x365;
    const double x372 = c5*x371 - s5*x370;
    const double x373 = c4*x372 - s4*x368;
    const double x374 = -c4*x368 - s4*x372;
    const double x375 = c3*x373 + s3*x374;
    const double x376 = c3*x374 - s3*x373;
    const double x377 = s6*x314;
    const double x378 = 0.093*x372 + x377;
    const double x379 = -0.09465*x370 + c6*x314;
    const double x380 = 0.09465*x371 + x306 - x308;
    const double x381 = -0.093*x368 + c5*x379 - s5*x380;
    const double x382 = c4*x381 - s4*x378;
    const double x383 = c5*x370 + s5*x371;
    const double x384 = -0.39225*x383 - c4*x378 - s4*x381;
    const double x385 = c5*x380 + s5*x379;
    const double x386 = 0.39225*x374 + x385;
    const double x387 = -x334*x337 + x369;
    const double x388 = -x387;
    const double x389 = -x339;
    const double x390 = -x334*x389 - x344;
    const double x391 = c6*x388 + s6*x390;
    const double x392 = x337*x337;
    const double x393 = -x392;
    const double x394 = x339*x389 + x393;
    const double x395 = c6*x390 - s6*x388;
    const double x396 = c5*x395;
    const double x397 = -s5*x394 + x396;
    const double x398 = c4*x397 - s4*x391;
    const double x399 = -c4*x391 - s4*x397;
    const double x400 = c3*x398 + s3*x399;
    const double x401 = c3*x399 - s3*x398;
    const double x402 = s6*x311 + x316;
    const double x403 = 0.093*x397 + x402;
    const double x404 = s5*x395;
    const double x405 = -0.09465*x394 + c6*x311 - x310;
    const double x406 = -0.093*x391 - 0.09465*x404 + c5*x405;
    const double x407 = c4*x406 - s4*x403;
    const double x408 = c5*x394 + x404;
    const double x409 = -0.39225*x408 - c4*x403 - s4*x406;
    const double x410 = 0.09465*x396 + s5*x405;
    const double x411 = 0.39225*x399 + x410;
    const double x412 = c6*x343;
    const double x413 = s6*x369 + x412;
    const double x414 = s5*x366;
    const double x415 = s6*x343;
    const double x416 = c6*x369 - x415;
    const double x417 = c5*x416 + x414;
    const double x418 = -c4*x413 - s4*x417;
    const double x419 = c4*x417 - s4*x413;
    const double x420 = c5*x366;
    const double x421 = s5*x416 - x420;
    const double x422 = x334*x337;
    const double x423 = x369 + x422;
    const double x424 = -x345;
    const double x425 = c6*x423 + s6*x424;
    const double x426 = x363 + x393;
    const double x427 = c6*x424 - s6*x423;
    const double x428 = c5*x427 - s5*x426;
    const double x429 = -c4*x425 - s4*x428;
    const double x430 = c4*x428 - s4*x425;
    const double x431 = c5*x426 + s5*x427;
    const double x432 = -x335 - x363;
    const double x433 = ddq[5] + x292;
    const double x434 = x366 + x433;
    const double x435 = c6*x432 + s6*x434;
    const double x436 = c6*x434 - s6*x432;
    const double x437 = c5*x436 - s5*x387;
    const double x438 = -c4*x435 - s4*x437;
    const double x439 = c4*x437 - s4*x435;
    const double x440 = c5*x387 + s5*x436;
    const double x441 = -s6*x422;
    const double x442 = -x344;
    const double x443 = c6*x442 + x441;
    const double x444 = c6*x422;
    const double x445 = -s6*x442 - x444;
    const double x446 = c5*x445 - x414;
    const double x447 = -c4*x443 - s4*x446;
    const double x448 = c4*x446 - s4*x443;
    const double x449 = s5*x445 + x420;
    const double x450 = x335 + x392;
    const double x451 = -x367;
    const double x452 = c6*x451 + s6*x450;
    const double x453 = c6*x450 - s6*x451;
    const double x454 = x343 - x344;
    const double x455 = c5*x453 - s5*x454;
    const double x456 = -c4*x452 - s4*x455;
    const double x457 = c4*x455 - s4*x452;
    const double x458 = c5*x454 + s5*x453;
    const double x459 = x412 + x441;
    const double x460 = -x459;
    const double x461 = x415 + x444;
    const double x462 = c5*x461 - s5*x433;
    const double x463 = -c4*x460 - s4*x462;
    const double x464 = c4*x462 - s4*x460;
    const double x465 = c5*x433 + s5*x461;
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
    out[60] = -0.13585*(-c2*x1 - x4);
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = -0.13585*(-s2*(-x10 - x12) - x9) + s2*x6;
    out[67] = x1;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = -0.13585*(-c2*(-x10 - x15) + s2*x13) + c2*x6;
    out[73] = x3;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = -0.13585*(-ddq[0]*x11 - ddq[0]*x14) + c2*x1 + x4;
    out[79] = 0.0;
    out[80] = 0.0;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = -c2*x18 - x17;
    out[85] = x8;
    out[86] = 0.0;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = -c2*(2.0*x20 + x19) + s2*(2.0*dq[0]*dq[1]*s2 - x0);
    out[91] = -x12 + x15;
    out[92] = 0.0;
    out[93] = 0.0;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = s2*(-x15 - x21) - x9;
    out[97] = -x0;
    out[98] = 0.0;
    out[99] = 0.0;
    out[100] = 0.0;
    out[101] = 0.0;
    out[102] = s2*x22 + x17;
    out[103] = -x8;
    out[104] = 0.0;
    out[105] = 0.0;
    out[106] = 0.0;
    out[107] = 0.0;
    out[108] = -c2*(x12 + x21) + s2*x13;
    out[109] = x19;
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
    out[120] = -0.13585*(-c2*x34 - s2*x30) - 0.1197*s2*x30 - c2*(0.1197*x34 - 0.425*x32);
    out[121] = 0.425*x30;
    out[122] = 0.0;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -0.13585*(-c2*x46 - s2*x45) - c2*(0.1197*x46 - 0.425*x52 - s3*x31) + s2*(-0.1197*x45
        + c3*x31);
    out[127] = 0.425*x45 + x29;
    out[128] = x29;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -0.13585*(-c2*x62 - s2*x61) - c2*(0.1197*x62 - 0.425*(-x38*x57 + x63) + c3*x32)
        + s2*(-0.1197*x61 + s3*x32);
    out[133] = 0.425*x61 - x27;
    out[134] = -x27;
    out[135] = 0.0;
    out[136] = 0.0;
    out[137] = 0.0;
    out[138] = -0.13585*(-c2*x67 - s2*x68) - c2*(0.1197*x67 - 0.425*(x36*x37 + x70) + c3*x69 - x33)
        + s2*(-0.1197*x68 + s3*x69 + x28);
    out[139] = 0.425*x68;
    out[140] = 0.0;
    out[141] = 0.0;
    out[142] = 0.0;
    out[143] = 0.0;
    out[144] = -c2*(c3*x63 - x71) + s2*(s3*x63 + x72);
    out[145] = x54;
    out[146] = x54;
    out[147] = 0.0;
    out[148] = 0.0;
    out[149] = 0.0;
    out[150] = -c2*(c3*x75 - s3*x74) + s2*(c3*x74 + s3*x75);
    out[151] = x76;
    out[152] = x76;
    out[153] = 0.0;
    out[154] = 0.0;
    out[155] = 0.0;
    out[156] = -c2*(c3*x78 - s3*x77) + s2*(c3*x77 + s3*x78);
    out[157] = x64;
    out[158] = x64;
    out[159] = 0.0;
    out[160] = 0.0;
    out[161] = 0.0;
    out[162] = -c2*(-s3*x80 - x79) + s2*(c3*x80 + x81);
    out[163] = x53;
    out[164] = x53;
    out[165] = 0.0;
    out[166] = 0.0;
    out[167] = 0.0;
    out[168] = -c2*(c3*x82 - s3*x55) + s2*(c3*x55 + s3*x82);
    out[169] = x83;
    out[170] = x83;
    out[171] = 0.0;
    out[172] = 0.0;
    out[173] = 0.0;
    out[174] = -c2*(x71 + x79) + s2*(-x72 - x81);
    out[175] = x40;
    out[176] = x40;
    out[177] = 0.0;
    out[178] = 0.0;
    out[179] = 0.0;
    out[180] = -0.13585*(-c2*x99 - s2*x98) - c2*(0.1197*x99 - 0.425*x85 - c3*x86) + s2*(-0.1197*x98
        - s3*x86);
    out[181] = 0.425*x98 + x100;
    out[182] = x100;
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = -0.13585*(-c2*x111 - s2*x112) - c2*(0.1197*x111 - 0.425*x116 + c3*x117 + s3*x113)
        + s2*(-0.1197*x112 - c3*x113 + s3*x117);
    out[187] = 0.425*x112 - x118;
    out[188] = -x118;
    out[189] = x94;
    out[190] = 0.0;
    out[191] = 0.0;
    out[192] = -0.13585*(-c2*x128 - s2*x129) - c2*(0.1197*x128 - 0.425*x132 + c3*x133 - s3*x130)
        + s2*(-0.1197*x129 + c3*x130 + s3*x133);
    out[193] = 0.425*x129 + x134;
    out[194] = x134;
    out[195] = -x91;
    out[196] = 0.0;
    out[197] = 0.0;
    out[198] = -0.13585*(-c2*x141 - s2*x142) - c2*(0.1197*x141 - 0.425*x145 + c3*x146 - s3*x143)
        + s2*(-0.1197*x142 + c3*x143 + s3*x146);
    out[199] = 0.425*x142 + x147;
    out[200] = x147;
    out[201] = 0.0;
    out[202] = 0.0;
    out[203] = 0.0;
    out[204] = -c2*(c3*x149 - s3*x151) + s2*(c3*x151 + s3*x149);
    out[205] = x123;
    out[206] = x123;
    out[207] = x123;
    out[208] = 0.0;
    out[209] = 0.0;
    out[210] = -c2*(c3*x155 - s3*x156) + s2*(c3*x156 + s3*x155);
    out[211] = x157;
    out[212] = x157;
    out[213] = x157;
    out[214] = 0.0;
    out[215] = 0.0;
    out[216] = -c2*(c3*x160 - s3*x161) + s2*(c3*x161 + s3*x160);
    out[217] = x137;
    out[218] = x137;
    out[219] = x137;
    out[220] = 0.0;
    out[221] = 0.0;
    out[222] = -c2*(c3*x164 - s3*x166) + s2*(c3*x166 + s3*x164);
    out[223] = x122;
    out[224] = x122;
    out[225] = x122;
    out[226] = 0.0;
    out[227] = 0.0;
    out[228] = -c2*(c3*x168 - s3*x169) + s2*(c3*x169 + s3*x168);
    out[229] = x170;
    out[230] = x170;
    out[231] = x170;
    out[232] = 0.0;
    out[233] = 0.0;
    out[234] = -c2*(c3*x171 - s3*x172) + s2*(c3*x172 + s3*x171);
    out[235] = x103;
    out[236] = x103;
    out[237] = x103;
    out[238] = 0.0;
    out[239] = 0.0;
    out[240] = -0.13585*(-c2*x188 - s2*x189) - c2*(0.1197*x188 - 0.425*x192 + c3*x193 - s3*x190)
        + s2*(-0.1197*x189 + c3*x190 + s3*x193);
    out[241] = 0.425*x189 + x194;
    out[242] = x194;
    out[243] = 0.0;
    out[244] = 0.0;
    out[245] = 0.0;
    out[246] = -0.13585*(-c2*x212 - s2*x213) - c2*(0.1197*x212 - 0.425*x217 + c3*x218 - s3*x216)
        + s2*(-0.1197*x213 + c3*x216 + s3*x218);
    out[247] = 0.425*x213 + x220;
    out[248] = x220;
    out[249] = x219;
    out[250] = x181;
    out[251] = 0.0;
    out[252] = -0.13585*(-c2*x233 - s2*x234) - c2*(0.1197*x233 - 0.425*x238 + c3*x239 - s3*x237)
        + s2*(-0.1197*x234 + c3*x237 + s3*x239);
    out[253] = 0.425*x234 + x241;
    out[254] = x241;
    out[255] = x240;
    out[256] = -x177;
    out[257] = 0.0;
    out[258] = -0.13585*(-c2*x254 - s2*x255) - c2*(0.1197*x254 - 0.425*x259 + c3*x260 - s3*x258)
        + s2*(-0.1197*x255 + c3*x258 + s3*x260);
    out[259] = 0.425*x255 + x262;
    out[260] = x262;
    out[261] = x261;
    out[262] = 0.0;
    out[263] = 0.0;
    out[264] = -c2*(c3*x266 - s3*x268) + s2*(c3*x268 + s3*x266);
    out[265] = x270;
    out[266] = x270;
    out[267] = x270;
    out[268] = x227;
    out[269] = 0.0;
    out[270] = -c2*(c3*x276 - s3*x277) + s2*(c3*x277 + s3*x276);
    out[271] = x278;
    out[272] = x278;
    out[273] = x278;
    out[274] = x271;
    out[275] = 0.0;
    out[276] = -c2*(c3*x282 - s3*x283) + s2*(c3*x283 + s3*x282);
    out[277] = x284;
    out[278] = x284;
    out[279] = x284;
    out[280] = x247;
    out[281] = 0.0;
    out[282] = -c2*(c3*x288 - s3*x289) + s2*(c3*x289 + s3*x288);
    out[283] = x291;
    out[284] = x291;
    out[285] = x291;
    out[286] = x226;
    out[287] = 0.0;
    out[288] = -c2*(c3*x297 - s3*x298) + s2*(c3*x298 + s3*x297);
    out[289] = x299;
    out[290] = x299;
    out[291] = x299;
    out[292] = x293;
    out[293] = 0.0;
    out[294] = -c2*(c3*x302 - s3*x303) + s2*(c3*x303 + s3*x302);
    out[295] = x304;
    out[296] = x304;
    out[297] = x304;
    out[298] = x207;
    out[299] = 0.0;
    out[300] = -0.13585*(-c2*x324 - s2*x325) - c2*(0.1197*x324 - 0.425*x330 + c3*x331 - s3*x329)
        + s2*(-0.1197*x325 + c3*x329 + s3*x331);
    out[301] = 0.425*x325 + x333;
    out[302] = x333;
    out[303] = x332;
    out[304] = 0.0;
    out[305] = 0.0;
    out[306] = -0.13585*(-c2*x350 - s2*x351) - c2*(0.1197*x350 - 0.425*x359 + c3*x360 - s3*x358)
        + s2*(-0.1197*x351 + c3*x358 + s3*x360);
    out[307] = 0.425*x351 + x362;
    out[308] = x362;
    out[309] = x361;
    out[310] = -x353;
    out[311] = x312;
    out[312] = -0.13585*(-c2*x375 - s2*x376) - c2*(0.1197*x375 - 0.425*x383 + c3*x384 - s3*x382)
        + s2*(-0.1197*x376 + c3*x382 + s3*x384);
    out[313] = 0.425*x376 + x386;
    out[314] = x386;
    out[315] = x385;
    out[316] = -x377;
    out[317] = -x309;
    out[318] = -0.13585*(-c2*x400 - s2*x401) - c2*(0.1197*x400 - 0.425*x408 + c3*x409 - s3*x407)
        + s2*(-0.1197*x401 + c3*x407 + s3*x409);
    out[319] = 0.425*x401 + x411;
    out[320] = x411;
    out[321] = x410;
    out[322] = -x402;
    out[323] = 0.0;
    out[324] = -c2*(c3*x418 - s3*x419) + s2*(c3*x419 + s3*x418);
    out[325] = x421;
    out[326] = x421;
    out[327] = x421;
    out[328] = -x413;
    out[329] = -x366;
    out[330] = -c2*(c3*x429 - s3*x430) + s2*(c3*x430 + s3*x429);
    out[331] = x431;
    out[332] = x431;
    out[333] = x431;
    out[334] = -x425;
    out[335] = x426;
    out[336] = -c2*(c3*x438 - s3*x439) + s2*(c3*x439 + s3*x438);
    out[337] = x440;
    out[338] = x440;
    out[339] = x440;
    out[340] = -x435;
    out[341] = x387;
    out[342] = -c2*(c3*x447 - s3*x448) + s2*(c3*x448 + s3*x447);
    out[343] = x449;
    out[344] = x449;
    out[345] = x449;
    out[346] = -x443;
    out[347] = x366;
    out[348] = -c2*(c3*x456 - s3*x457) + s2*(c3*x457 + s3*x456);
    out[349] = x458;
    out[350] = x458;
    out[351] = x458;
    out[352] = -x452;
    out[353] = x454;
    out[354] = -c2*(c3*x463 - s3*x464) + s2*(c3*x464 + s3*x463);
    out[355] = x465;
    out[356] = x465;
    out[357] = x465;
    out[358] = x459;
    out[359] = x433;
}

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter UR5_FIXED_BASE_* = j (the table above)
 *   const double q[UR5_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1069 (add 415, mul 644, div 0, calls 10)
 */
void ur5_fixed_base_regressor(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                              const double ddq[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                              double out[UR5_FIXED_NQ*UR5_FIXED_NB])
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
    const double x1 = 0.13585*x0;
    const double x2 = c2*s2;
    const double x3 = x0*x2;
    const double x4 = c2*(ddq[1] - x3);
    const double x5 = dq[1]*dq[1];
    const double x6 = s2*s2*x0;
    const double x7 = c2*ddq[0];
    const double x8 = 0.13585*x7 + 9.81*s2;
    const double x9 = ddq[1] + x3;
    const double x10 = c2*c2*x0;
    const double x11 = ((981.0/100.0))*c2;
    const double x12 = ddq[0]*s2;
    const double x13 = 0.13585*x12;
    const double x14 = dq[0]*dq[1]*s2 - x7;
    const double x15 = c2*dq[0];
    const double x16 = dq[1]*x15;
    const double x17 = -x5;
    const double x18 = dq[0]*s2;
    const double x19 = -0.1197*x18 + 0.425*dq[1];
    const double x20 = -0.1197*x10 + 0.425*x14 + x1 + x18*x19;
    const double x21 = -c3*x15 + dq[0]*s3*s2;
    const double x22 = c3*x18 + s3*x15;
    const double x23 = -x22;
    const double x24 = ddq[1] + ddq[2];
    const double x25 = -x21*x23 + x24;
    const double x26 = dq[1] + dq[2];
    const double x27 = x26*x26;
    const double x28 = x22*x23 - x27;
    const double x29 = c3*x28 - s3*x25;
    const double x30 = c3*x25 + s3*x28;
    const double x31 = x21*x26;
    const double x32 = x12 + x16;
    const double x33 = c3*x32;
    const double x34 = s3*x14;
    const double x35 = dq[2]*x21;
    const double x36 = -x33 + x34 + x35;
    const double x37 = x31 + x36;
    const double x38 = 0.1197*x16 - 0.1197*x32 + 0.425*ddq[1] + 0.425*x3 - x11 + x13;
    const double x39 = 0.1197*x14 + 0.425*x10 + dq[1]*x19 + x8;
    const double x40 = c3*x39 - s3*x38;
    const double x41 = -x20;
    const double x42 = x21*x22;
    const double x43 = -x42;
    const double x44 = x24 + x43;
    const double x45 = -x44;
    const double x46 = -x26;
    const double x47 = x21*x21;
    const double x48 = -x47;
    const double x49 = x26*x46 + x48;
    const double x50 = c3*x45 - s3*x49;
    const double x51 = c3*x49 + s3*x45;
    const double x52 = c3*x14 + dq[2]*x22 + s3*x32;
    const double x53 = c3*x38 + s3*x39;
    const double x54 = s3*x31;
    const double x55 = c3*x31;
    const double x56 = x22*x26;
    const double x57 = x52 + x56;
    const double x58 = -x37;
    const double x59 = -x22*x22;
    const double x60 = x47 + x59;
    const double x61 = x27 + x48;
    const double x62 = x24 + x42;
    const double x63 = x52 - x56;
    const double x64 = -x27 - x59;
    const double x65 = x31 + x33 - x34 - x35;
    const double x66 = c4*x21 + s4*x22;
    const double x67 = c4*x22 - s4*x21;
    const double x68 = ddq[3] + x24;
    const double x69 = -x66*x67 + x68;
    const double x70 = dq[3] + x26;
    const double x71 = -x70*x70;
    const double x72 = -x66;
    const double x73 = x66*x72 + x71;
    const double x74 = c4*x73 - s4*x69;
    const double x75 = -c4*x69 - s4*x73;
    const double x76 = c3*x74 + s3*x75;
    const double x77 = c3*x75 - s3*x74;
    const double x78 = 0.39225*x52 + 0.39225*x56 + x20;
    const double x79 = s4*x78;
    const double x80 = x67*x70;
    const double x81 = -x36;
    const double x82 = c4*x52 + dq[3]*x67 + s4*x81;
    const double x83 = x80 + x82;
    const double x84 = -0.39225*x83 - c4*x78;
    const double x85 = 0.39225*x27 + 0.39225*x47 + x40;
    const double x86 = 0.39225*x24 - 0.39225*x42 + x53;
    const double x87 = c4*x86 + s4*x85;
    const double x88 = -0.39225*x75 + x87;
    const double x89 = -x70;
    const double x90 = x67*x67;
    const double x91 = x70*x89 - x90;
    const double x92 = x67*x72;
    const double x93 = -x92;
    const double x94 = x68 + x93;
    const double x95 = -x94;
    const double x96 = c4*x95 - s4*x91;
    const double x97 = -c4*x91 - s4*x95;
    const double x98 = c3*x96 + s3*x97;
    const double x99 = c3*x97 - s3*x96;
    const double x100 = -x78;
    const double x101 = c4*x100;
    const double x102 = c4*x81 + dq[3]*x72 - s4*x52;
    const double x103 = x102 - x72*x89;
    const double x104 = -0.39225*x103 - s4*x100;
    const double x105 = c4*x85;
    const double x106 = s4*x86;
    const double x107 = 0.39225*x97 - x105 + x106;
    const double x108 = x105 - x106;
    const double x109 = c4*x80;
    const double x110 = -s4*x102 - x109;
    const double x111 = s4*x80;
    const double x112 = c4*x102 - x111;
    const double x113 = x70*x72;
    const double x114 = x102 + x113;
    const double x115 = -x83;
    const double x116 = -c4*x114 - s4*x115;
    const double x117 = c4*x115 - s4*x114;
    const double x118 = x72*x72;
    const double x119 = -x118 + x90;
    const double x120 = -x71 - x90;
    const double x121 = x68 + x92;
    const double x122 = -c4*x120 - s4*x121;
    const double x123 = c4*x121 - s4*x120;
    const double x124 = x102 - x113;
    const double x125 = x118 + x71;
    const double x126 = -c4*x94 - s4*x125;
    const double x127 = c4*x125 - s4*x94;
    const double x128 = x80 - x82;
    const double x129 = -s4*x113 + x109;
    const double x130 = c4*x113 + x111;
    const double x131 = dq[4] + x66;
    const double x132 = c5*x67 + s5*x70;
    const double x133 = x131*x132;
    const double x134 = c5*x68;
    const double x135 = dq[4]*x132;
    const double x136 = s5*x102;
    const double x137 = -x134 + x135 + x136;
    const double x138 = -x133 - x137;
    const double x139 = -x131*x131;
    const double x140 = c5*x70 - s5*x67;
    const double x141 = -x140;
    const double x142 = x139 + x140*x141;
    const double x143 = ddq[4] + x82;
    const double x144 = -x132*x141 + x143;
    const double x145 = c5*x142 - s5*x144;
    const double x146 = c4*x145 - s4*x138;
    const double x147 = -c4*x138 - s4*x145;
    const double x148 = c3*x146 + s3*x147;
    const double x149 = c3*x147 - s3*x146;
    const double x150 = 0.093*x102 - 0.093*x113 + x87;
    const double x151 = -x150;
    const double x152 = -0.093*x138 - s5*x151;
    const double x153 = -0.093*x118 - 0.093*x90 - x78;
    const double x154 = c5*x153;
    const double x155 = 0.093*x80 - 0.093*x82 + x108;
    const double x156 = s5*x155;
    const double x157 = 0.093*x145 - x154 + x156;
    const double x158 = c4*x152 - s4*x157;
    const double x159 = c5*x144 + s5*x142;
    const double x160 = -0.39225*x159 - c4*x157 - s4*x152;
    const double x161 = c5*x151;
    const double x162 = 0.39225*x147 + x161;
    const double x163 = x154 - x156;
    const double x164 = -x131;
    const double x165 = c5*x102 + dq[4]*x140 + s5*x68;
    const double x166 = x140*x164 - x165;
    const double x167 = x132*x132;
    const double x168 = x131*x164 - x167;
    const double x169 = x132*x140;
    const double x170 = -x169;
    const double x171 = x143 + x170;
    const double x172 = -x171;
    const double x173 = c5*x172 - s5*x168;
    const double x174 = c4*x173 - s4*x166;
    const double x175 = -c4*x166 - s4*x173;
    const double x176 = c3*x174 + s3*x175;
    const double x177 = c3*x175 - s3*x174;
    const double x178 = -0.093*x166 + c5*x150;
    const double x179 = c5*x155 + s5*x153;
    const double x180 = 0.093*x173 + x179;
    const double x181 = c4*x178 - s4*x180;
    const double x182 = c5*x168 + s5*x172;
    const double x183 = -0.39225*x182 - c4*x180 - s4*x178;
    const double x184 = s5*x150;
    const double x185 = 0.39225*x175 + x184;
    const double x186 = s5*x133;
    const double x187 = c5*x165 - x186;
    const double x188 = -c4*x169 - s4*x187;
    const double x189 = c4*x187 - s4*x169;
    const double x190 = c5*x133;
    const double x191 = s5*x165 + x190;
    const double x192 = x140*x140;
    const double x193 = x167 - x192;
    const double x194 = -x193;
    const double x195 = x131*x140;
    const double x196 = x165 + x195;
    const double x197 = c5*x138 - s5*x196;
    const double x198 = -c4*x194 - s4*x197;
    const double x199 = c4*x197 - s4*x194;
    const double x200 = c5*x196 + s5*x138;
    const double x201 = -x131*x140 + x165;
    const double x202 = -x201;
    const double x203 = -x139 - x167;
    const double x204 = x143 + x169;
    const double x205 = c5*x204 - s5*x203;
    const double x206 = -c4*x202 - s4*x205;
    const double x207 = c4*x205 - s4*x202;
    const double x208 = c5*x203 + s5*x204;
    const double x209 = x134 - x135 - x136;
    const double x210 = x133 + x209;
    const double x211 = -x210;
    const double x212 = x139 + x192;
    const double x213 = c5*x212 - s5*x171;
    const double x214 = -c4*x211 - s4*x213;
    const double x215 = c4*x213 - s4*x211;
    const double x216 = c5*x171 + s5*x212;
    const double x217 = -x143;
    const double x218 = c5*x195 + x186;
    const double x219 = -c4*x217 - s4*x218;
    const double x220 = c4*x218 - s4*x217;
    const double x221 = s5*x131*x140 - x190;
    const double x222 = dq[5] + x140;
    const double x223 = -x222*x222;
    const double x224 = c6*x131 + s6*x132;
    const double x225 = -x224;
    const double x226 = x223 + x224*x225;
    const double x227 = c6*x132 - s6*x131;
    const double x228 = -ddq[5] + x137;
    const double x229 = -x224*x227 - x228;
    const double x230 = c6*x229 + s6*x226;
    const double x231 = x222*x227;
    const double x232 = c6*x143 + dq[5]*x227 + s6*x165;
    const double x233 = x231 + x232;
    const double x234 = c6*x226 - s6*x229;
    const double x235 = c5*x234 - s5*x233;
    const double x236 = c4*x235 - s4*x230;
    const double x237 = -c4*x230 - s4*x235;
    const double x238 = c3*x236 + s3*x237;
    const double x239 = c3*x237 - s3*x236;
    const double x240 = -0.09465*x165 + 0.09465*x195 + x163;
    const double x241 = -x240;
    const double x242 = c6*x241;
    const double x243 = 0.093*x235 + x242;
    const double x244 = -0.09465*x233 - s6*x241;
    const double x245 = -0.09465*x167 - 0.09465*x192 + x150;
    const double x246 = 0.09465*x133 - 0.09465*x137 + x179;
    const double x247 = c6*x245 + s6*x246;
    const double x248 = 0.09465*x234 - x247;
    const double x249 = -0.093*x230 + c5*x244 - s5*x248;
    const double x250 = c4*x249 - s4*x243;
    const double x251 = c5*x233 + s5*x234;
    const double x252 = -0.39225*x251 - c4*x243 - s4*x249;
    const double x253 = c5*x248 + s5*x244;
    const double x254 = 0.39225*x237 + x253;
    const double x255 = x227*x227;
    const double x256 = -x222;
    const double x257 = x222*x256 - x255;
    const double x258 = x225*x227;
    const double x259 = x228 + x258;
    const double x260 = c6*x257 + s6*x259;
    const double x261 = c6*x165 + dq[5]*x225 - s6*x143;
    const double x262 = -x225*x256 + x261;
    const double x263 = c6*x259 - s6*x257;
    const double x264 = c5*x263 - s5*x262;
    const double x265 = c4*x264 - s4*x260;
    const double x266 = -c4*x260 - s4*x264;
    const double x267 = c3*x265 + s3*x266;
    const double x268 = c3*x266 - s3*x265;
    const double x269 = s6*x240;
    const double x270 = 0.093*x264 + x269;
    const double x271 = -0.09465*x262 + c6*x240;
    const double x272 = c6*x246;
    const double x273 = 0.09465*x263 + s6*x245 - x272;
    const double x274 = -0.093*x260 + c5*x271 - s5*x273;
    const double x275 = c4*x274 - s4*x270;
    const double x276 = c5*x262 + s5*x263;
    const double x277 = -0.39225*x276 - c4*x270 - s4*x274;
    const double x278 = c5*x273 + s5*x271;
    const double x279 = 0.39225*x266 + x278;
    const double x280 = c6*x231;
    const double x281 = s6*x261 + x280;
    const double x282 = s6*x231;
    const double x283 = c6*x261 - x282;
    const double x284 = c5*x283 + s5*x258;
    const double x285 = -c4*x281 - s4*x284;
    const double x286 = c4*x284 - s4*x281;
    const double x287 = -c5*x258 + s5*x283;
    const double x288 = x222*x225;
    const double x289 = x261 + x288;
    const double x290 = -x233;
    const double x291 = c6*x289 + s6*x290;
    const double x292 = x225*x225;
    const double x293 = x255 - x292;
    const double x294 = c6*x290 - s6*x289;
    const double x295 = c5*x294 - s5*x293;
    const double x296 = -c4*x291 - s4*x295;
    const double x297 = c4*x295 - s4*x291;
    const double x298 = c5*x293 + s5*x294;
    const double x299 = -x223 - x255;
    const double x300 = ddq[5] + x209;
    const double x301 = x258 + x300;
    const double x302 = c6*x299 + s6*x301;
    const double x303 = c6*x301 - s6*x299;
    const double x304 = x261 - x288;
    const double x305 = c5*x303 - s5*x304;
    const double x306 = -c4*x302 - s4*x305;
    const double x307 = c4*x305 - s4*x302;
    const double x308 = c5*x304 + s5*x303;
    const double x309 = x223 + x292;
    const double x310 = -x259;
    const double x311 = c6*x310 + s6*x309;
    const double x312 = c6*x309 - s6*x310;
    const double x313 = x231 - x232;
    const double x314 = c5*x312 - s5*x313;
    const double x315 = -c4*x311 - s4*x314;
    const double x316 = c4*x314 - s4*x311;
    const double x317 = c5*x313 + s5*x312;
    const double x318 = -s6*x222*x225 + x280;
    const double x319 = -x318;
    const double x320 = c6*x288 + x282;
    const double x321 = c5*x320 - s5*x300;
    const double x322 = -c4*x319 - s4*x321;
    const double x323 = c4*x321 - s4*x319;
    const double x324 = c5*x300 + s5*x320;
    out[0] = ddq[0];
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = -0.13585*(-s2*(-x5 - x6) - x4) + s2*x1;
    out[7] = x8;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = -0.13585*(-c2*(-x10 - x5) + s2*x9) + c2*x1;
    out[13] = x11 - x13;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = -c2*x14 - dq[0]*dq[1]*x2;
    out[19] = x3;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
    out[24] = -c2*(2.0*x16 + x12) + s2*(2.0*dq[0]*dq[1]*s2 - x7);
    out[25] = x10 - x6;
    out[26] = 0.0;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = s2*(-x10 - x17) - x4;
    out[31] = -x7;
    out[32] = 0.0;
    out[33] = 0.0;
    out[34] = 0.0;
    out[35] = 0.0;
    out[36] = -c2*(x17 + x6) + s2*x9;
    out[37] = x12;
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
    out[48] = -0.13585*(-c2*x30 - s2*x29) - c2*(0.1197*x30 - 0.425*x37 - s3*x20) + s2*(-0.1197*x29
        + c3*x20);
    out[49] = 0.425*x29 + x40;
    out[50] = x40;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = -0.13585*(-c2*x51 - s2*x50) - c2*(0.1197*x51 - 0.425*(-x22*x46 + x52) + c3*x41)
        + s2*(-0.1197*x50 + s3*x41);
    out[55] = 0.425*x50 - x53;
    out[56] = -x53;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = -c2*(c3*x52 - x54) + s2*(s3*x52 + x55);
    out[61] = x43;
    out[62] = x43;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = -c2*(c3*x58 - s3*x57) + s2*(c3*x57 + s3*x58);
    out[67] = x60;
    out[68] = x60;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = -c2*(c3*x62 - s3*x61) + s2*(c3*x61 + s3*x62);
    out[73] = x63;
    out[74] = x63;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = -c2*(c3*x64 - s3*x44) + s2*(c3*x44 + s3*x64);
    out[79] = x65;
    out[80] = x65;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = -c2*(c3*x56 + x54) + s2*(s3*x22*x26 - x55);
    out[85] = x24;
    out[86] = x24;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = -0.13585*(-c2*x76 - s2*x77) - c2*(0.1197*x76 - 0.425*x83 + c3*x84 + s3*x79)
        + s2*(-0.1197*x77 - c3*x79 + s3*x84);
    out[91] = 0.425*x77 - x88;
    out[92] = -x88;
    out[93] = -x87;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = -0.13585*(-c2*x98 - s2*x99) - c2*(0.1197*x98 - 0.425*x103 + c3*x104 - s3*x101)
        + s2*(-0.1197*x99 + c3*x101 + s3*x104);
    out[97] = 0.425*x99 + x107;
    out[98] = x107;
    out[99] = -x108;
    out[100] = 0.0;
    out[101] = 0.0;
    out[102] = -c2*(c3*x110 - s3*x112) + s2*(c3*x112 + s3*x110);
    out[103] = x93;
    out[104] = x93;
    out[105] = x93;
    out[106] = 0.0;
    out[107] = 0.0;
    out[108] = -c2*(c3*x116 - s3*x117) + s2*(c3*x117 + s3*x116);
    out[109] = x119;
    out[110] = x119;
    out[111] = x119;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = -c2*(c3*x122 - s3*x123) + s2*(c3*x123 + s3*x122);
    out[115] = x124;
    out[116] = x124;
    out[117] = x124;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = -c2*(c3*x126 - s3*x127) + s2*(c3*x127 + s3*x126);
    out[121] = x128;
    out[122] = x128;
    out[123] = x128;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -c2*(c3*x129 - s3*x130) + s2*(c3*x130 + s3*x129);
    out[127] = x68;
    out[128] = x68;
    out[129] = x68;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -0.13585*(-c2*x148 - s2*x149) - c2*(0.1197*x148 - 0.425*x159 + c3*x160 - s3*x158)
        + s2*(-0.1197*x149 + c3*x158 + s3*x160);
    out[133] = 0.425*x149 + x162;
    out[134] = x162;
    out[135] = x161;
    out[136] = x163;
    out[137] = 0.0;
    out[138] = -0.13585*(-c2*x176 - s2*x177) - c2*(0.1197*x176 - 0.425*x182 + c3*x183 - s3*x181)
        + s2*(-0.1197*x177 + c3*x181 + s3*x183);
    out[139] = 0.425*x177 + x185;
    out[140] = x185;
    out[141] = x184;
    out[142] = -x179;
    out[143] = 0.0;
    out[144] = -c2*(c3*x188 - s3*x189) + s2*(c3*x189 + s3*x188);
    out[145] = x191;
    out[146] = x191;
    out[147] = x191;
    out[148] = x170;
    out[149] = 0.0;
    out[150] = -c2*(c3*x198 - s3*x199) + s2*(c3*x199 + s3*x198);
    out[151] = x200;
    out[152] = x200;
    out[153] = x200;
    out[154] = x193;
    out[155] = 0.0;
    out[156] = -c2*(c3*x206 - s3*x207) + s2*(c3*x207 + s3*x206);
    out[157] = x208;
    out[158] = x208;
    out[159] = x208;
    out[160] = x201;
    out[161] = 0.0;
    out[162] = -c2*(c3*x214 - s3*x215) + s2*(c3*x215 + s3*x214);
    out[163] = x216;
    out[164] = x216;
    out[165] = x216;
    out[166] = x210;
    out[167] = 0.0;
    out[168] = -c2*(c3*x219 - s3*x220) + s2*(c3*x220 + s3*x219);
    out[169] = x221;
    out[170] = x221;
    out[171] = x221;
    out[172] = x143;
    out[173] = 0.0;
    out[174] = -0.13585*(-c2*x238 - s2*x239) - c2*(0.1197*x238 - 0.425*x251 + c3*x252 - s3*x250)
        + s2*(-0.1197*x239 + c3*x250 + s3*x252);
    out[175] = 0.425*x239 + x254;
    out[176] = x254;
    out[177] = x253;
    out[178] = -x242;
    out[179] = -x247;
    out[180] = -0.13585*(-c2*x267 - s2*x268) - c2*(0.1197*x267 - 0.425*x276 + c3*x277 - s3*x275)
        + s2*(-0.1197*x268 + c3*x275 + s3*x277);
    out[181] = 0.425*x268 + x279;
    out[182] = x279;
    out[183] = x278;
    out[184] = -x269;
    out[185] = s6*x245 - x272;
    out[186] = -c2*(c3*x285 - s3*x286) + s2*(c3*x286 + s3*x285);
    out[187] = x287;
    out[188] = x287;
    out[189] = x287;
    out[190] = -x281;
    out[191] = -x258;
    out[192] = -c2*(c3*x296 - s3*x297) + s2*(c3*x297 + s3*x296);
    out[193] = x298;
    out[194] = x298;
    out[195] = x298;
    out[196] = -x291;
    out[197] = x293;
    out[198] = -c2*(c3*x306 - s3*x307) + s2*(c3*x307 + s3*x306);
    out[199] = x308;
    out[200] = x308;
    out[201] = x308;
    out[202] = -x302;
    out[203] = x304;
    out[204] = -c2*(c3*x315 - s3*x316) + s2*(c3*x316 + s3*x315);
    out[205] = x317;
    out[206] = x317;
    out[207] = x317;
    out[208] = -x311;
    out[209] = x313;
    out[210] = -c2*(c3*x322 - s3*x323) + s2*(c3*x323 + s3*x322);
    out[211] = x324;
    out[212] = x324;
    out[213] = x324;
    out[214] = x318;
    out[215] = x300;
}

void ur5_fixed_jacobian_det(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                            double out[1])
{
    static const int rows[UR5_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * UR5_FIXED_NQ];
    double a[UR5_FIXED_NTASK * UR5_FIXED_NTASK];
    int i, j;
    ur5_fixed_jacobian(q, p, jac);
    for (j = 0; j < UR5_FIXED_NTASK; ++j) {
        for (i = 0; i < UR5_FIXED_NTASK; ++i) {
            a[i + UR5_FIXED_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    out[0] = robogen_lu_det(UR5_FIXED_NTASK, a);
}

void ur5_fixed_manipulability(const double q[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                              double out[1])
{
    static const int rows[UR5_FIXED_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * UR5_FIXED_NQ];
    double gram[UR5_FIXED_NTASK * UR5_FIXED_NTASK];
    double w = 1.0;
    int i;
    ur5_fixed_jacobian(q, p, jac);
    robogen_row_gram(UR5_FIXED_NTASK, rows, UR5_FIXED_NQ, jac, 0.0, gram);
    if (robogen_cholesky(UR5_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < UR5_FIXED_NTASK; ++i) {
        w *= gram[i + UR5_FIXED_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, tip to base
 * (14 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void ur5_fixed_forward_dynamics_unchecked(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                                                 const double tau[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                                                 double out[UR5_FIXED_NQ], double pivots[UR5_FIXED_NQ])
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
    const double x0 = -0.01668552685460002*c6*s6;
    const double x1 = c5*x0;
    const double x2 = c4*x1;
    const double x3 = -0.01668552685460002*s6*s6 + 0.25324199999999997;
    const double x4 = s4*x1;
    const double x5 = s5*s5;
    const double x6 = c5*c5;
    const double x7 = -0.01668552685460002*c6*c6 + 0.03382199999999996;
    const double x8 = 0.00460883622974996 + 0.0171364731454*x5 + x6*x7;
    const double x9 = c4*(c4*x8 - x4) - s4*(-s4*x3 + x2);
    const double x10 = -0.01778473500000002*c4;
    const double x11 = -c4*x3 - x4;
    const double x12 = -s4*x8 - x2;
    const double x13 = -0.39225*x10 + c4*x12 - s4*x11;
    const double x14 = s3*x13;
    const double x15 = c3*x13;
    const double x16 = -0.01778473500000002*s4;
    const double x17 = 0.39225*x16;
    const double x18 = 2.0*x17;
    const double x19 = 0.5915569516747496 - c4*x11 - s4*x12 + x18;
    const double x20 = c3*x10;
    const double x21 = -1.5987592750000013 - x16;
    const double x22 = -s3*x21 - x20;
    const double x23 = -s3*x9 + x15;
    const double x24 = c3*x19 - x14;
    const double x25 = 0.425*x22 + c3*x23 + s3*x24;
    const double x26 = s3*x10;
    const double x27 = c3*x21;
    const double x28 = -x26 + x27;
    const double x29 = -0.85*x28;
    const double x30 = s5*x0;
    const double x31 = 0.0016539803549999656 + x30;
    const double x32 = 0.0171364731454*c5;
    const double x33 = c5*s5*x7 - s5*x32;
    const double x34 = c4*x33 - s4*x31;
    const double x35 = 0.051322656824999736 + x34;
    const double x36 = -c4*x31 - s4*x33;
    const double x37 = -c3*x36;
    const double x38 = s3*x35 + x37;
    const double x39 = s3*x36;
    const double x40 = c3*x35 + x39;
    const double x41 = -0.13585*(-c2*x22 - s2*(4.432922500000001 + x26 - x27)) - c2*(0.1197*x22
        - x38) + s2*(-0.19371331274999942 + 0.1197*x28 + x40);
    const double x42 = -x21;
    const double x43 = c3*x42 + x26;
    const double x44 = s3*x42 - x20;
    const double x45 = -0.13585*(-c2*x44 - s2*x43) - c2*(0.1197*x44 - x38) + s2*(-0.1197*x43 + x40);
    const double x46 = c3*x16 + x26;
    const double x47 = -0.01778473500000002*s4*s3 - x20;
    const double x48 = -0.13585*(-c2*x47 - s2*x46) - c2*(0.1197*x47 - s3*x34 - x37)
        + s2*(-0.1197*x46 + c3*x34 + x39);
    const double x49 = -x3;
    const double x50 = -c4*x49 + x4;
    const double x51 = -s4*x49 - x2;
    const double x52 = -c2*(c3*x50 - s3*x51) + s2*(c3*x51 + s3*x50);
    const double x53 = 0.0171364731454*s5;
    const double x54 = c3*x53;
    const double x55 = -c2*(c4*s3*x53 + s4*x54) + s2*(0.0171364731454*s5*s4*s3 - c4*x54);
    const double x56 = 0.22402883622975006 + 0.0171364731454*x6 + x5*x7;
    const double x57 = 0.5956519516747503 + x18 + x56;
    const double x58 = 0.425*x43 + x57;
    const double x59 = x17 + x56;
    const double x60 = 0.425*x46 + x59;
    const double x61 = -x30;
    const double x62 = dq[0]*dq[0];
    const double x63 = c2*s2*x62;
    const double x64 = dq[0]*s2;
    const double x65 = c3*x64;
    const double x66 = c2*dq[0];
    const double x67 = s3*x66;
    const double x68 = x65 + x67;
    const double x69 = -c3*x66 + dq[0]*s3*s2;
    const double x70 = dq[1] + dq[2];
    const double x71 = dq[3] + x70;
    const double x72 = x71*x71;
    const double x73 = c4*x68 - s4*x69;
    const double x74 = 0.01778473500000002*x72 + 0.01778473500000002*x73*x73;
    const double x75 = c4*x69 + s4*x68;
    const double x76 = -x75;
    const double x77 = x73*x76;
    const double x78 = c4*x74 + x16*x77;
    const double x79 = -1.5987592750000013*x68*x69 - x78;
    const double x80 = x70*x70;
    const double x81 = x69*x69;
    const double x82 = -0.01778473500000002*c4*x73*x76 + 1.5987592750000013*x80
        + 1.5987592750000013*x81 - s4*x74;
    const double x83 = s3*x82;
    const double x84 = dq[1]*dq[1];
    const double x85 = c2*c2;
    const double x86 = x62*x85;
    const double x87 = -0.19371331274999942*x64 + 1.7701269384100005*dq[1];
    const double x88 = c3*x79 - x83;
    const double x89 = x69*x70;
    const double x90 = 0.051322656824999736*x68 + 0.5956519516747503*x70;
    const double x91 = 0.0016539803549999656*x76 + 0.22402883622975006*x71;
    const double x92 = x71*x73;
    const double x93 = c5*x71 - s5*x73;
    const double x94 = c5*x73 + s5*x71;
    const double x95 = 0.03382199999999996*x94;
    const double x96 = dq[1]*x65 + dq[1]*x67 + dq[2]*x68;
    const double x97 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x64 - dq[2]*x69;
    const double x98 = c4*x96 + dq[3]*x73 + s4*x97;
    const double x99 = dq[5] + x93;
    const double x100 = dq[4] + x75;
    const double x101 = c6*x94 - s6*x100;
    const double x102 = -0.01668552685460002*x101;
    const double x103 = 0.0171364731454*x99;
    const double x104 = -x101*x103 + x102*x99;
    const double x105 = -c6*x100 - s6*x94;
    const double x106 = c4*x97 + dq[3]*x76 - s4*x96;
    const double x107 = c5*x106 + dq[4]*x93;
    const double x108 = -0.01668552685460002*(c6*x107 + dq[5]*x105 - s6*x98) + x103*x105;
    const double x109 = -0.25324199999999997*x98 + c6*x104 + s6*x108 + x93*x95;
    const double x110 = 0.00460883622974996*x92 + x109 - x73*x91;
    const double x111 = x68*x70;
    const double x112 = 0.13585*x62;
    const double x113 = 0.425*dq[1];
    const double x114 = -0.1197*x64;
    const double x115 = x113 + x114;
    const double x116 = -0.1197*x86 + x112 + x113*x64 + x115*x64;
    const double x117 = 0.25324199999999997*x100;
    const double x118 = -dq[4]*x94 - s5*x106;
    const double x119 = x102*x105;
    const double x120 = 0.0171364731454*x118 + x100*x95 - x117*x94 - x119;
    const double x121 = 0.03382199999999996*x107 + c6*x108 - s6*x104 + x117*x93;
    const double x122 = -0.0016539803549999656*x72 + 0.00460883622974996*x106
        - 0.01778473500000002*(-0.39225*x111 - 0.39225*x96 - x116) + c5*x121 - s5*x120 + x76*x91;
    const double x123 = 0.5915569516747496*x89 + c4*x122 - s4*x110 - x69*x90;
    const double x124 = -0.01778473500000002*x106 - 0.01778473500000002*x71*x76;
    const double x125 = -0.051322656824999736*x80 - 0.39225*x124 + 0.5915569516747496*x96
        + 1.5987592750000013*x116 - c4*x110 - s4*x122 + x68*x90;
    const double x126 = -9.81*c2;
    const double x127 = 0.425*x63 + x126;
    const double x128 = 9.81*s2 + 0.425*x62*x85 - dq[1]*x114 + dq[1]*x115;
    const double x129 = c3*x127 + s3*x128;
    const double x130 = x68*x69;
    const double x131 = 0.0016539803549999656*x92 - 0.0016539803549999656*x98
        - 0.00460883622974996*x77 + 0.01778473500000002*(c4*(0.39225*x80 + 0.39225*x81 + c3*x128
        - s3*x127) - s4*(-0.39225*x130 + x129)) + c5*x120 + s5*x121;
    const double x132 = 0.051322656824999736*x89 + 0.051322656824999736*x97 - 0.39225*x78
        - 0.5915569516747496*x130 + 1.5987592750000013*x129 + x131;
    const double fd_m0_0 = 0.4178498124427509 - c2*(-c2*(1.7550195384100018 + c3*x24 - s3*x23 + x29)
        + s2*x25) + s2*(-c2*x25 + s2*(c3*(c3*x9 + x14) + s3*(s3*x19 + x15)));
    const double fd_m1_0 = x41;
    const double fd_m2_0 = x45;
    const double fd_m3_0 = x48;
    const double fd_m4_0 = x52;
    const double fd_m5_0 = x55;
    const double fd_m1_1 = 1.7701269384100005 + x29 + x57;
    const double fd_m2_1 = x58;
    const double fd_m3_1 = x60;
    const double fd_m4_1 = x61;
    const double fd_m5_1 = x32;
    const double fd_m2_2 = x57;
    const double fd_m3_2 = x59;
    const double fd_m4_2 = x61;
    const double fd_m5_2 = x32;
    const double fd_m3_3 = x56;
    const double fd_m4_3 = x61;
    const double fd_m5_3 = x32;
    const double fd_m4_4 = x3;
    const double fd_m5_5 = 0.0171364731454;
    const double fd_h0 = -0.13585*(-c2*(4.432922500000001*x84 + 4.432922500000001*x86 + c3*x82
        + s3*x79) - s2*(4.432922500000001*x63 + c3*x79 - x83)) - c2*(0.19371331274999942*x84
        + 0.1197*(c3*x82 + s3*x79) + 4.432922500000001*x112 + 1.7550195384100018*dq[0]*dq[1]*s2
        - 0.425*(-1.5987592750000013*x111 - 1.5987592750000013*x96 + x124) + c3*x125 + dq[0]*s2*x87
        - s3*x123) + s2*(-0.1197*x88 - 1.7550195384100018*dq[1]*x66 + c3*x123 + s3*x125 + x66*x87);
    const double fd_h1 = 4.432922500000001*x126 + 1.7550195384100018*x63 + 0.425*x88 + x132;
    const double fd_h2 = x132;
    const double fd_h3 = x131;
    const double fd_h4 = -x109;
    const double fd_h5 = 0.0171364731454*x118 - x119;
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
    const double fd_t3_4 = fd_m4_3;
    const double fd_l3_4 = fd_t3_4*fd_r4;
    const double fd_t2_4 = fd_m4_2;
    const double fd_l2_4 = fd_t2_4*fd_r4;
    const double fd_t1_4 = fd_m4_1;
    const double fd_l1_4 = fd_t1_4*fd_r4;
    const double fd_t0_4 = fd_m4_0;
    const double fd_l0_4 = fd_t0_4*fd_r4;
    const double fd_d3 = fd_m3_3 - fd_t3_5*fd_l3_5 - fd_t3_4*fd_l3_4;
    const double fd_r3 = 1.0/fd_d3;
    const double fd_t2_3 = fd_m3_2 - fd_t2_5*fd_l3_5 - fd_t2_4*fd_l3_4;
    const double fd_l2_3 = fd_t2_3*fd_r3;
    const double fd_t1_3 = fd_m3_1 - fd_t1_5*fd_l3_5 - fd_t1_4*fd_l3_4;
    const double fd_l1_3 = fd_t1_3*fd_r3;
    const double fd_t0_3 = fd_m3_0 - fd_t0_5*fd_l3_5 - fd_t0_4*fd_l3_4;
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
    const double fd_y3 = tau[3] - fd_h3 - fd_l3_5*fd_y5 - fd_l3_4*fd_y4;
    const double fd_y2 = tau[2] - fd_h2 - fd_l2_5*fd_y5 - fd_l2_4*fd_y4 - fd_l2_3*fd_y3;
    const double fd_y1 = tau[1] - fd_h1 - fd_l1_5*fd_y5 - fd_l1_4*fd_y4 - fd_l1_3*fd_y3
        - fd_l1_2*fd_y2;
    const double fd_y0 = tau[0] - fd_h0 - fd_l0_5*fd_y5 - fd_l0_4*fd_y4 - fd_l0_3*fd_y3
        - fd_l0_2*fd_y2 - fd_l0_1*fd_y1;
    const double fd_ddq0 = fd_y0*fd_r0;
    const double fd_ddq1 = fd_y1*fd_r1 - fd_l0_1*fd_ddq0;
    const double fd_ddq2 = fd_y2*fd_r2 - fd_l1_2*fd_ddq1 - fd_l0_2*fd_ddq0;
    const double fd_ddq3 = fd_y3*fd_r3 - fd_l2_3*fd_ddq2 - fd_l1_3*fd_ddq1 - fd_l0_3*fd_ddq0;
    const double fd_ddq4 = fd_y4*fd_r4 - fd_l3_4*fd_ddq3 - fd_l2_4*fd_ddq2 - fd_l1_4*fd_ddq1
        - fd_l0_4*fd_ddq0;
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

int ur5_fixed_forward_dynamics(const double q[UR5_FIXED_NQ], const double dq[UR5_FIXED_NQ],
                               const double tau[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                               double out[UR5_FIXED_NQ])
{
    double pivots[UR5_FIXED_NQ];
    int i, status = UR5_FIXED_OK;
    if (!robogen_all_finite(UR5_FIXED_NQ, q) || !robogen_all_finite(UR5_FIXED_NQ, dq)
        || !robogen_all_finite(UR5_FIXED_NQ, tau)) {
        status = UR5_FIXED_BAD_INPUT;
    } else {
        ur5_fixed_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(UR5_FIXED_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = UR5_FIXED_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = UR5_FIXED_NOT_FINITE;
            break;
        }
    }
    if (status != UR5_FIXED_OK) {
        for (i = 0; i < UR5_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int ur5_fixed_forward_dynamics_derivatives(const double q[UR5_FIXED_NQ],
                                           const double dq[UR5_FIXED_NQ],
                                           const double tau[UR5_FIXED_NQ],
                                           const double p[UR5_FIXED_NP],
                                           double out[3*UR5_FIXED_NQ*UR5_FIXED_NQ])
{
    double mass_bias[UR5_FIXED_NQ * (UR5_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + UR5_FIXED_NQ * UR5_FIXED_NQ;
    double ddq[UR5_FIXED_NQ];
    int i, k, status = UR5_FIXED_OK;
    if (!robogen_all_finite(UR5_FIXED_NQ, q) || !robogen_all_finite(UR5_FIXED_NQ, dq)
        || !robogen_all_finite(UR5_FIXED_NQ, tau)) {
        status = UR5_FIXED_BAD_INPUT;
    } else {
        ur5_fixed_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(UR5_FIXED_NQ * (UR5_FIXED_NQ + 1), mass_bias)) {
            status = UR5_FIXED_NOT_FINITE;
        } else if (robogen_cholesky(UR5_FIXED_NQ, mass) != 0) {
            status = UR5_FIXED_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < UR5_FIXED_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(UR5_FIXED_NQ, mass, ddq);
            ur5_fixed_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * UR5_FIXED_NQ * UR5_FIXED_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * UR5_FIXED_NQ * UR5_FIXED_NQ; i < 3 * UR5_FIXED_NQ * UR5_FIXED_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < UR5_FIXED_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * UR5_FIXED_NQ * UR5_FIXED_NQ + k * (UR5_FIXED_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * UR5_FIXED_NQ; ++k) {
                robogen_cholesky_solve(UR5_FIXED_NQ, mass, out + UR5_FIXED_NQ * k);
            }
            if (!robogen_all_finite(3 * UR5_FIXED_NQ * UR5_FIXED_NQ, out)) {
                status = UR5_FIXED_NOT_FINITE;
            }
        }
    }
    if (status != UR5_FIXED_OK) {
        for (i = 0; i < 3 * UR5_FIXED_NQ * UR5_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double ur5_fixed_position_error(const double target[3], const double q[UR5_FIXED_NQ],
                                       const double p[UR5_FIXED_NP], double e[3])
{
    double r[3];
    ur5_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int ur5_fixed_ik_numeric(const double target[3], const double q0[UR5_FIXED_NQ],
                         const double p[UR5_FIXED_NP], int max_iterations, double tolerance,
                         double q[UR5_FIXED_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[UR5_FIXED_NQ];
    double jac[6 * UR5_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(UR5_FIXED_NQ, q0)
        || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return UR5_FIXED_BAD_INPUT;
    }
    for (i = 0; i < UR5_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], ur5_fixed_q_lower[i], ur5_fixed_q_upper[i]);
    }
    norm = ur5_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        ur5_fixed_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, UR5_FIXED_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < UR5_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, ur5_fixed_q_lower[k], ur5_fixed_q_upper[k]);
        }
        norm_new = ur5_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < UR5_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(UR5_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return UR5_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? UR5_FIXED_OK : UR5_FIXED_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double ur5_fixed_pose_error(const double target[16], double wp, double wo, const double q[UR5_FIXED_NQ],
                                 const double p[UR5_FIXED_NP], double e[6])
{
    double pose[16];
    int i;
    ur5_fixed_tool_pose(q, p, pose);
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
static int ur5_fixed_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int ur5_fixed_ik_pose(const double target[16], const double q0[UR5_FIXED_NQ], const double p[UR5_FIXED_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[UR5_FIXED_NQ], double *residual)
{
    double e[6], e_new[6], b[UR5_FIXED_NQ], a[UR5_FIXED_NQ * UR5_FIXED_NQ], cand[UR5_FIXED_NQ];
    double jac[6 * UR5_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!ur5_fixed_valid_pose(target) || !robogen_all_finite(UR5_FIXED_NQ, q0) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return UR5_FIXED_BAD_INPUT;
    }
    for (i = 0; i < UR5_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], ur5_fixed_q_lower[i], ur5_fixed_q_upper[i]);
    }
    norm = ur5_fixed_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        ur5_fixed_jacobian(q, p, jac);
        for (k = 0; k < UR5_FIXED_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < UR5_FIXED_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < UR5_FIXED_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + UR5_FIXED_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(UR5_FIXED_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < UR5_FIXED_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], ur5_fixed_q_lower[k], ur5_fixed_q_upper[k]);
        }
        norm_new = ur5_fixed_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < UR5_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(UR5_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return UR5_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? UR5_FIXED_OK : UR5_FIXED_NOT_CONVERGED;
}
