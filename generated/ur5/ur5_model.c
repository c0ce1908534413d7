/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "ur5_model.h"
#include "robogen_numeric.h"

const double ur5_default_params[UR5_NP] = {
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

const char *const ur5_param_names[UR5_NP] = {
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

const char *const ur5_regressor_names[UR5_NR] = {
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

const char *const ur5_base_regressor_names[UR5_NB] = {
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

const double ur5_q_lower[UR5_NQ] = { -6.28318530718, -6.28318530718, -3.14159265359, -6.28318530718,
                                     -6.28318530718, -6.28318530718 };
const double ur5_q_upper[UR5_NQ] = { 6.28318530718, 6.28318530718, 3.14159265359, 6.28318530718,
                                     6.28318530718, 6.28318530718 };

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 116 (add 38, mul 66, div 0, calls 12)
 */
void ur5_tool_pose(const double q[UR5_NQ], const double p[UR5_NP], double out[4*4])
{
    const double shoulder_pan_z = p[UR5_P_SHOULDER_PAN_Z];
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x22 = c2*elbow_z;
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
    out[12] = c1*x22 - elbow_y*s1 - s1*shoulder_lift_y - s1*wrist_2_y + tool_y*x19 + wrist_1_z*x5
        + wrist_3_z*x6;
    out[13] = c1*elbow_y + c1*shoulder_lift_y + c1*wrist_2_y + s1*x22 + tool_y*x20 + wrist_1_z*x10
        + wrist_3_z*x11;
    out[14] = -elbow_z*s2 + shoulder_pan_z - tool_y*x21 + wrist_1_z*x15 + wrist_3_z*x16;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 89 (add 30, mul 49, div 0, calls 10)
 */
void ur5_position(const double q[UR5_NQ], const double p[UR5_NP], double out[3])
{
    const double shoulder_pan_z = p[UR5_P_SHOULDER_PAN_Z];
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x0 = c2*elbow_z;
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
    out[0] = c1*x0 - elbow_y*s1 - s1*shoulder_lift_y - s1*wrist_2_y + tool_y*(-c5*s1 - s5*(-c4*x3
        - s4*x6)) + wrist_1_z*x3 + wrist_3_z*(c4*x6 - s4*x3);
    out[1] = c1*elbow_y + c1*shoulder_lift_y + c1*wrist_2_y + s1*x0 + tool_y*(c5*c1 - s5*(-c4*x7
        - s4*x8)) + wrist_1_z*x7 + wrist_3_z*(c4*x8 - s4*x7);
    out[2] = -elbow_z*s2 - s5*tool_y*(-c4*x9 - s4*x10) + shoulder_pan_z + wrist_1_z*x9
        + wrist_3_z*(c4*x10 - s4*x9);
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 116 (add 37, mul 69, div 0, calls 10)
 */
void ur5_jacobian(const double q[UR5_NQ], const double p[UR5_NP], double out[6*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x0 = c2*elbow_z;
    const double x1 = c3*c2;
    const double x2 = s3*s2;
    const double x3 = s1*x1 - s1*x2;
    const double x4 = c3*s2;
    const double x5 = c2*s3;
    const double x6 = -s1*x4 - s1*x5;
    const double x7 = c4*x6 - s4*x3;
    const double x8 = c5*c1 - s5*(-c4*x3 - s4*x6);
    const double x9 = tool_y*x8 + wrist_3_z*x7;
    const double x10 = c1*wrist_2_y + x9;
    const double x11 = wrist_1_z*x3 + x10;
    const double x12 = c1*elbow_y + s1*x0 + x11;
    const double x13 = c1*x1 - c1*x2;
    const double x14 = -c1*x4 - c1*x5;
    const double x15 = c4*x14 - s4*x13;
    const double x16 = -c5*s1 - s5*(-c4*x13 - s4*x14);
    const double x17 = tool_y*x16 + wrist_3_z*x15;
    const double x18 = -s1*wrist_2_y + x17;
    const double x19 = wrist_1_z*x13 + x18;
    const double x20 = c1*x0 - elbow_y*s1 + x19;
    const double x21 = -x4 - x5;
    const double x22 = s3*s2 - x1;
    const double x23 = c4*x22 - s4*x21;
    const double x24 = s5*(-c4*x21 - s4*x22);
    const double x25 = tool_y*x24;
    const double x26 = -wrist_3_z*x23 + x25;
    const double x27 = -elbow_z*s2 + wrist_1_z*x21 - x26;
    const double x28 = -s1;
    const double x29 = wrist_1_z*x21 + wrist_3_z*x23 - x25;
    const double x30 = -x26;
    out[0] = -c1*shoulder_lift_y - x12;
    out[1] = -s1*shoulder_lift_y + x20;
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
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 150 (add 54, mul 86, div 0, calls 10)
 */
void ur5_analytic_jacobian(const double q[UR5_NQ], const double p[UR5_NP], double out[3*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x0 = c2*elbow_z;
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
    const double x15 = elbow_z*s2;
    const double x16 = -x9;
    const double x17 = c4*x16 - x13;
    const double x18 = s5*tool_y;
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
    out[0] = -c1*elbow_y - c1*shoulder_lift_y - c1*wrist_2_y - s1*x0 + tool_y*(-c5*c1 - s5*(-s4*x6
        - x8)) + wrist_1_z*x3 + wrist_3_z*(c4*x6 - x7);
    out[1] = c1*x0 - elbow_y*s1 - s1*shoulder_lift_y - s1*wrist_2_y + tool_y*(-c5*s1 - s5*x14)
        + wrist_1_z*x9 + wrist_3_z*x12;
    out[2] = 0.0;
    out[3] = -c1*x15 + wrist_1_z*x10 + wrist_3_z*x17 - x19;
    out[4] = -s1*x15 + wrist_1_z*x20 + wrist_3_z*x22 - x24;
    out[5] = wrist_1_z*x25 + wrist_3_z*x28 - x0 - x30;
    out[6] = wrist_1_z*x10 + wrist_3_z*x17 - x19;
    out[7] = wrist_1_z*x20 + wrist_3_z*x22 - x24;
    out[8] = wrist_1_z*x25 + wrist_3_z*x28 - x30;
    out[9] = wrist_3_z*x14 + x12*x18;
    out[10] = wrist_3_z*x31 - x18*(s4*x2 - x23);
    out[11] = wrist_3_z*x33 - x18*(s4*x32 - x29);
    out[12] = tool_y*(-c5*x14 + s5*s1);
    out[13] = tool_y*(-c5*x31 - c1*s5);
    out[14] = -c5*tool_y*x33;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 380 (add 145, mul 225, div 0, calls 10)
 */
void ur5_jacobian_dot_dq(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                         double out[6])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x10 = s5*tool_y;
    const double x11 = x10*x9;
    const double x12 = -wrist_3_z*x6 + x11;
    const double x13 = -x12;
    const double x14 = dq[0]*s1;
    const double x15 = dq[3]*x14;
    const double x16 = wrist_1_z*x5 + wrist_3_z*x6 - x11;
    const double x17 = dq[2]*x14;
    const double x18 = elbow_z*s2;
    const double x19 = wrist_1_z*x5 - x12 - x18;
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
    const double x33 = tool_y*x22 - wrist_3_z*x31 + x10*x32;
    const double x34 = -x33;
    const double x35 = dq[3]*x34;
    const double x36 = -wrist_1_z*x30 + x33;
    const double x37 = -dq[2]*x36;
    const double x38 = c2*elbow_z;
    const double x39 = dq[1]*(-dq[1]*x38 - x36);
    const double x40 = elbow_y*s1;
    const double x41 = c1*x38;
    const double x42 = dq[1]*x18;
    const double x43 = s1*x3;
    const double x44 = s1*x4;
    const double x45 = s3*s2;
    const double x46 = c1*x45;
    const double x47 = c3*c2*c1*dq[0] - dq[0]*x46 - dq[1]*x43 - dq[1]*x44 - dq[2]*x43 - dq[2]*x44;
    const double x48 = s1*wrist_2_y;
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
    const double x62 = tool_y*x61 + wrist_3_z*x57;
    const double x63 = -dq[0]*x48 + x62;
    const double x64 = wrist_1_z*x47 + x63;
    const double x65 = -dq[0]*x40 + dq[0]*x41 - s1*x42 + x64;
    const double x66 = -s4*x50 + x60;
    const double x67 = c5*c1;
    const double x68 = tool_y*(-s5*x59 + x67) + wrist_3_z*x66;
    const double x69 = c1*dq[0];
    const double x70 = dq[3]*x69;
    const double x71 = dq[2]*x69;
    const double x72 = dq[1]*x69;
    const double x73 = c1*elbow_y;
    const double x74 = c1*wrist_2_y;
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
    const double x86 = c1*x42 + dq[0]*x73 - tool_y*x85 - wrist_1_z*x76 - wrist_3_z*x82 + x14*x38
        + x75;
    const double x87 = -s4*x77 + x84;
    const double x88 = tool_y*(-s5*x83 - x58) + wrist_3_z*x87;
    const double x89 = tool_y*x85 + wrist_3_z*x82;
    const double x90 = x68 + x74;
    const double x91 = -x48 + x88;
    const double x92 = -x75 + x89;
    const double x93 = wrist_1_z*x50 + x90;
    const double x94 = wrist_1_z*x77 + x91;
    out[0] = c1*x35 + c1*x37 + c1*x39 + dq[0]*(dq[0]*s1*shoulder_lift_y - x65) + dq[4]*(x13*x57
        - x31*x68 + x34*x66 - x6*x62) - x13*x15 - x16*x17 - x19*x20;
    out[1] = dq[0]*(-c1*dq[0]*shoulder_lift_y - x86) + dq[4]*(-x13*x82 + x31*x88 - x34*x87 + x6*x89)
        + s1*x35 + s1*x37 + s1*x39 + x13*x70 + x16*x71 + x19*x72;
    out[2] = dq[1]*(c1*x86 + dq[0]*s1*(-x40 + x41 + x94) - s1*x65 - x69*(s1*x38 + x73 + x93))
        + dq[2]*(-c1*(wrist_1_z*x76 + x92) + dq[0]*s1*x94 - s1*x64 - x69*x93) + dq[3]*(-c1*x92
        + dq[0]*s1*x91 - s1*x63 - x69*x90) + dq[4]*(-x57*x88 + x62*x87 - x66*x89 + x68*x82);
    out[3] = dq[4]*x82 + dq[5]*x85 - x70 - x71 - x72;
    out[4] = dq[4]*x57 + dq[5]*x61 - x15 - x17 - x20;
    out[5] = dq[4]*x31 - dq[5]*s5*x32 - dq[5]*x22;
}

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 280 (add 99, mul 171, div 0, calls 10)
 */
void ur5_jacobian_derivatives(const double q[UR5_NQ], const double p[UR5_NP],
                              double out[6*UR5_NQ*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double tool_y = p[UR5_P_TOOL_Y];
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
    const double x2 = c2*elbow_z;
    const double x3 = c3*s2;
    const double x4 = c2*s3;
    const double x5 = -c1*x3 - c1*x4;
    const double x6 = c4*x5;
    const double x7 = -s4*x1 + x6;
    const double x8 = c5*s1;
    const double x9 = s4*x5;
    const double x10 = -c4*x1 - x9;
    const double x11 = -s5*x10 - x8;
    const double x12 = tool_y*x11 + wrist_3_z*x7;
    const double x13 = c1*wrist_2_y;
    const double x14 = c5*c1;
    const double x15 = s1*x3 + s1*x4;
    const double x16 = -s3*s2*s1 + s1*x0;
    const double x17 = -x16;
    const double x18 = c4*x17;
    const double x19 = -s5*(-s4*x15 - x18) - x14;
    const double x20 = s4*x17;
    const double x21 = c4*x15 - x20;
    const double x22 = c1*elbow_y + s1*x2;
    const double x23 = -tool_y*x19 - wrist_1_z*x17 - wrist_3_z*x21 + x13 + x22;
    const double x24 = elbow_z*s2;
    const double x25 = x3 + x4;
    const double x26 = -x25;
    const double x27 = s3*s2 - x0;
    const double x28 = c4*x27;
    const double x29 = -s4*x26 + x28;
    const double x30 = s4*x27;
    const double x31 = -c4*x26 - x30;
    const double x32 = tool_y*x31;
    const double x33 = s5*x32;
    const double x34 = -wrist_3_z*x29 + x33;
    const double x35 = wrist_1_z*x26 - x24 - x34;
    const double x36 = -x15;
    const double x37 = c4*x36;
    const double x38 = -s4*x16 + x37;
    const double x39 = s4*x36;
    const double x40 = -c4*x16 - x39;
    const double x41 = tool_y*(-s5*x40 + x14) + wrist_3_z*x38;
    const double x42 = x13 + x41;
    const double x43 = wrist_1_z*x16 + x42;
    const double x44 = -c1;
    const double x45 = -s1;
    const double x46 = wrist_1_z*x26 + wrist_3_z*x29 - x33;
    const double x47 = tool_y*x19 + wrist_3_z*x21;
    const double x48 = -x13 + x47;
    const double x49 = -x34;
    const double x50 = wrist_1_z*x36;
    const double x51 = x18 - x39;
    const double x52 = wrist_3_z*x51;
    const double x53 = s5*(-x20 - x37);
    const double x54 = tool_y*x53;
    const double x55 = -x52 + x54;
    const double x56 = s1*x24 - x50 + x55;
    const double x57 = -x1;
    const double x58 = c4*x57 - x9;
    const double x59 = s5*(-s4*x57 - x6);
    const double x60 = tool_y*x59;
    const double x61 = -wrist_3_z*x58 + x60;
    const double x62 = -c1*x24 + wrist_1_z*x5 - x61;
    const double x63 = c4*x25 - x30;
    const double x64 = s5*(-s4*x25 - x28);
    const double x65 = tool_y*x64;
    const double x66 = -wrist_3_z*x63 + x65;
    const double x67 = wrist_1_z*x27 - x2 - x66;
    const double x68 = wrist_1_z*x27 + wrist_3_z*x63 - x65;
    const double x69 = c1*x68;
    const double x70 = s1*x68;
    const double x71 = wrist_1_z*x5 + wrist_3_z*x58 - x60;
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
    const double x87 = tool_y*x86 - wrist_3_z*x40;
    const double x88 = -s5*x7;
    const double x89 = -tool_y*x88 + wrist_3_z*x10;
    const double x90 = -s5*x29;
    const double x91 = -tool_y*x90 + wrist_3_z*x31;
    const double x92 = c1*x91;
    const double x93 = s1*x91;
    const double x94 = -x87;
    const double x95 = -c1*x89 - s1*x94;
    const double x96 = -c5*x40 - c1*s5;
    const double x97 = tool_y*x96;
    const double x98 = -c5*x10 + s5*s1;
    const double x99 = tool_y*x98;
    const double x100 = -x14*x32;
    const double x101 = -x32*x8;
    const double x102 = -c1*x99 - s1*x97;
    const double x103 = c5*x31;
    const double x104 = tool_y*x103;
    out[0] = -c1*x2 + elbow_y*s1 + s1*shoulder_lift_y + s1*wrist_2_y - wrist_1_z*x1 - x12;
    out[1] = -c1*shoulder_lift_y - x23;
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
    out[14] = -c1*x43 - c1*(wrist_1_z*x17 + x48);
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
    out[170] = tool_y*x7*x96 - x38*x99;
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
 *   composite rigid body algorithm
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 264 (add 104, mul 150, div 0, calls 10)
 */
void ur5_mass_matrix(const double q[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = wrist_2_m + wrist_3_m;
    const double x1 = wrist_1_m + x0;
    const double x2 = forearm_m + x1;
    const double x3 = wrist_2_y*x0;
    const double x4 = elbow_y*x2;
    const double x5 = 2.0*elbow_y*x3;
    const double x6 = elbow_y*elbow_y;
    const double x7 = -0.016685526854599998*c6*s6;
    const double x8 = -x7;
    const double x9 = c5*x8;
    const double x10 = c4*x9;
    const double x11 = wrist_2_y*wrist_2_y*x0;
    const double x12 = s6*s6;
    const double x13 = c6*c6;
    const double x14 = 0.0171364731454*x12 + 0.033822*x13;
    const double x15 = 0.43884 + x11 + x14;
    const double x16 = s4*x9;
    const double x17 = s5*s5;
    const double x18 = 0.111172755531 + wrist_3_m*wrist_3_z*wrist_3_z;
    const double x19 = 0.0171364731454 + x18;
    const double x20 = c5*c5;
    const double x21 = 0.0171364731454*x13 + 0.033822*x12 + x18;
    const double x22 = 0.111172755531 + x11 + x17*x19 + x20*x21;
    const double x23 = 0.004095 + c4*(c4*x22 + x16) - s4*(-s4*x15 - x10);
    const double x24 = wrist_3_m*wrist_3_z;
    const double x25 = c4*x24;
    const double x26 = -c4*x15 + x16;
    const double x27 = -s4*x22 + x10;
    const double x28 = c4*x27 - s4*x26 + wrist_1_z*x25;
    const double x29 = s3*x28;
    const double x30 = c3*x28;
    const double x31 = s4*x24;
    const double x32 = wrist_1_z*x31;
    const double x33 = 0.049443313556 - 2.0*x32 + 0.0625*forearm_m + wrist_1_z*wrist_1_z*x1;
    const double x34 = -c4*x26 - s4*x27 + x33;
    const double x35 = c3*x25;
    const double x36 = -0.25*forearm_m - wrist_1_z*x1 + x31;
    const double x37 = -s3*x36 + x35;
    const double x38 = -s3*x23 + x30;
    const double x39 = c3*x34 - x29;
    const double x40 = c3*x38 + elbow_z*x37 + s3*x39;
    const double x41 = elbow_z*elbow_z;
    const double x42 = s3*x25;
    const double x43 = c3*x36 + x42;
    const double x44 = 0.22689067591 + 0.07840000000000001*upper_arm_m - 2.0*elbow_z*x43;
    const double x45 = s5*x7 + wrist_2_y*x24;
    const double x46 = -c5*s5*x19 + c5*s5*x21;
    const double x47 = c4*x46 - s4*x45;
    const double x48 = wrist_1_z*x3 + x47;
    const double x49 = -c4*x45 - s4*x46;
    const double x50 = -c3*x49;
    const double x51 = s3*x48 + x50;
    const double x52 = s3*x49;
    const double x53 = c3*x48 + x52;
    const double x54 = -c2*(-elbow_y*x37 - x51) + s2*(-elbow_y*x43 + elbow_z*x3 + elbow_z*x4 + x53)
        - shoulder_lift_y*(-c2*x37 - s2*(0.28*upper_arm_m + elbow_z*x2 - x43));
    const double x55 = -x36;
    const double x56 = s3*x55 + x35;
    const double x57 = c3*x55 - x42;
    const double x58 = -c2*(-elbow_y*x56 - x51) + s2*(elbow_y*x57 + x53) - shoulder_lift_y*(-c2*x56
        - s2*x57);
    const double x59 = -s3*x31 + x35;
    const double x60 = -c3*x31 - x42;
    const double x61 = -c2*(-elbow_y*x59 - s3*x47 - x50) + s2*(c3*x47 + elbow_y*x60 + x52)
        - shoulder_lift_y*(-c2*x59 - s2*x60);
    const double x62 = 0.21942 + x14;
    const double x63 = -x62;
    const double x64 = -c4*x63 - x16;
    const double x65 = -s4*x63 + x10;
    const double x66 = -c2*(c3*x64 - s3*x65) + s2*(c3*x65 + s3*x64);
    const double x67 = 0.0171364731454*s5;
    const double x68 = c3*x67;
    const double x69 = -c2*(c4*s3*x67 + s4*x68) + s2*(0.0171364731454*s5*s4*s3 - c4*x68);
    const double x70 = 0.111172755531 + x17*x21 + x19*x20;
    const double x71 = x33 + x70;
    const double x72 = elbow_z*x57 + x71;
    const double x73 = -x32 + x70;
    const double x74 = elbow_z*x60 + x73;
    const double x75 = s5*x8;
    const double x76 = 0.0171364731454*c5;
    out[0] = 0.00666 + 2.0*shoulder_lift_y*(x3 + x4) - c2*(-c2*(c3*x39 - s3*x38 - x2*(-x41 - x6)
        + x44 + x5) + s2*x40) + s2*(-c2*x40 + s2*(0.0151074 + c3*(c3*x23 + x29) + s3*(s3*x34 + x30)
        + x2*x6 + x5)) + shoulder_lift_y*shoulder_lift_y*(upper_arm_m + x2);
    out[1] = x54;
    out[2] = x58;
    out[3] = x61;
    out[4] = x66;
    out[5] = x69;
    out[6] = x54;
    out[7] = x2*x41 + x44 + x71;
    out[8] = x72;
    out[9] = x74;
    out[10] = x75;
    out[11] = x76;
    out[12] = x58;
    out[13] = x72;
    out[14] = x71;
    out[15] = x73;
    out[16] = x75;
    out[17] = x76;
    out[18] = x61;
    out[19] = x74;
    out[20] = x73;
    out[21] = x70;
    out[22] = x75;
    out[23] = x76;
    out[24] = x66;
    out[25] = x75;
    out[26] = x75;
    out[27] = x75;
    out[28] = x62;
    out[29] = 0.0;
    out[30] = x69;
    out[31] = x76;
    out[32] = x76;
    out[33] = x76;
    out[34] = 0.0;
    out[35] = 0.0171364731454;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 464 (add 176, mul 278, div 0, calls 10)
 */
void ur5_coriolis(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                  double out[UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = ((7.0/25.0))*upper_arm_m;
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
    const double x11 = elbow_y*x3;
    const double x12 = c2*c2*x1;
    const double x13 = dq[1]*elbow_z;
    const double x14 = x11 + x13;
    const double x15 = -dq[1]*x11 + dq[1]*x14 + elbow_z*x12;
    const double x16 = elbow_z*x2;
    const double x17 = c3*x16 + s3*x15;
    const double x18 = x10*x7 + x17;
    const double x19 = dq[0]*s3*s2 - x8;
    const double x20 = wrist_1_z*x7;
    const double x21 = x17 - x19*x20;
    const double x22 = dq[1] + dq[2];
    const double x23 = c3*x15 - s3*x16;
    const double x24 = wrist_1_z*x19*x19 + wrist_1_z*x22*x22 + x23;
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
    const double x40 = wrist_2_y*x39;
    const double x41 = wrist_2_y*x38 + x25 - x36*x40;
    const double x42 = s5*x39;
    const double x43 = c4*x7;
    const double x44 = s4*x19;
    const double x45 = x43 - x44;
    const double x46 = c5*x45;
    const double x47 = x42 + x46;
    const double x48 = c5*x39;
    const double x49 = s5*x45;
    const double x50 = x48 - x49;
    const double x51 = -wrist_3_z*x47*x47 - wrist_3_z*x50*x50 + x41;
    const double x52 = dq[4]*x47;
    const double x53 = s5*x38;
    const double x54 = dq[4] + x35;
    const double x55 = wrist_3_z*x54;
    const double x56 = shoulder_lift_y*x1;
    const double x57 = elbow_y*x12 + x13*x3 + x14*x3 + x56;
    const double x58 = wrist_1_z*x27 + x20*x22 + x57;
    const double x59 = -wrist_2_y*x36*x36 - wrist_2_y*x45*x45 - x58;
    const double x60 = c4*x27;
    const double x61 = dq[3]*x45;
    const double x62 = s4*x31;
    const double x63 = x60 + x61 + x62;
    const double x64 = c4*x24 - s4*x21;
    const double x65 = -wrist_2_y*x63 + x40*x45 + x64;
    const double x66 = c5*x65 + s5*x59;
    const double x67 = wrist_3_z*(-x52 - x53) + x47*x55 + x66;
    const double x68 = c6*x67 - s6*x51;
    const double x69 = s6*wrist_3_m;
    const double x70 = -c6*x51 - s6*x67;
    const double x71 = c6*wrist_3_m;
    const double x72 = -wrist_2_m*x41 + x68*x69 + x70*x71;
    const double x73 = -wrist_1_m*x25 + x72;
    const double x74 = c5*x59 - s5*x65;
    const double x75 = dq[4]*x50;
    const double x76 = c5*x38;
    const double x77 = x75 + x76;
    const double x78 = wrist_3_m*(-wrist_3_z*x77 + x50*x55 + x74);
    const double x79 = wrist_2_m*x74 + x78;
    const double x80 = x68*x71 - x69*x70;
    const double x81 = wrist_2_m*x66 + x80;
    const double x82 = c5*x81 - s5*x79;
    const double x83 = wrist_1_m*x64 + x82;
    const double x84 = c4*x73 + s4*x83;
    const double x85 = forearm_m*x18 - x84;
    const double x86 = ((1.0/4.0))*dq[1];
    const double x87 = 0.25*dq[2] + x86;
    const double x88 = c4*x83 + forearm_m*(-x10*x19 + x22*x87 + x23) - s4*x73;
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
    const double x114 = -0.43884*x60 - 0.43884*x61 - 0.43884*x62 + wrist_2_y*x82 + x107 + x113
        + x39*x93 - x45*x94 + x96 - x98;
    const double x115 = 0.21942*x33 + 0.21942*x34;
    const double x116 = -x115;
    const double x117 = 0.21942*dq[4] + x115;
    const double x118 = 0.111172755531*x75 + 0.111172755531*x76 + c6*x112 - s6*x106 - wrist_3_z*x78
        + x117*x50 - x54*x97;
    const double x119 = -x101*x111 + x103*x110;
    const double x120 = -0.1283092286764*x52 - 0.1283092286764*x53 + wrist_3_z*x80 - x117*x47 - x119
        + x54*x95;
    const double x121 = -0.111172755531*x28 + 0.111172755531*x32 + 0.111172755531*x37 + c5*x118
        - s5*x120 - wrist_2_y*x72 - x116*x39 + x36*x94;
    const double x122 = 0.004095*c3*c2*dq[0]*dq[1] - 0.004095*x29 - 0.004095*x30 + c4*x121 - s4*x114
        - x19*x92 + x22*x91;
    const double x123 = 0.004095*x4 + 0.004095*x6;
    const double x124 = forearm_m*(-0.25*x26 - x4*x86 - x57 - x6*x86 - x7*x87);
    const double x125 = c5*x79 + s5*x81 - wrist_1_m*x58;
    const double x126 = -0.25*x124 + 0.049443313556*c3*dq[0]*dq[1]*s2
        + 0.049443313556*c2*dq[0]*dq[1]*s3 + 0.049443313556*dq[2]*x7 - c4*x114 - s4*x121
        - wrist_1_z*x125 - x123*x22 + x7*x92;
    const double x127 = c5*x120 + s5*x118 + x116*x45 - x36*x93;
    const double x128 = 0.25*forearm_m*x18 - wrist_1_z*x84 + x123*x19 + x127 - x7*x91;
    out[0] = -c2*(0.43867395182*dq[0]*dq[1]*s2 + c3*x126 - elbow_y*x90 - elbow_z*(x124 + x125)
        - s3*x122 - x0*(-0.56*dq[1]*x3 - x56)) + s2*(0.0151074*dq[1]*x5 + c3*x122 + elbow_y*x89
        + s3*x126) - shoulder_lift_y*(-c2*(upper_arm_m*(0.28*dq[1]*dq[1] + 0.28*x12) + x90)
        - s2*(x0*x2 + x89));
    out[1] = 0.21178327591*x2 + 0.0784*upper_arm_m*x2 + elbow_z*x89 + x128;
    out[2] = x128;
    out[3] = x127;
    out[4] = 0.21942*x60 + 0.21942*x61 + 0.21942*x62 - x107 - x113 - x96 + x98;
    out[5] = -0.0171364731454*x52 - 0.0171364731454*x53 - x119;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1304 (add 487, mul 807, div 0, calls 10)
 */
void ur5_coriolis_matrix(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                         double out[UR5_NQ*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = ((7.0/25.0))*upper_arm_m;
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
    const double x16 = elbow_z*x2;
    const double x17 = elbow_z*s2*x4 + s3*x16;
    const double x18 = x11*x7 + x14*x15 + x17;
    const double x19 = c2*elbow_z*x6;
    const double x20 = s3*s2 - x3;
    const double x21 = dq[0]*s3*s2 - x4;
    const double x22 = wrist_1_z*x21;
    const double x23 = c3*x16 - x19 + x20*x22;
    const double x24 = ((1.0/2.0))*x20;
    const double x25 = -wrist_1_z*x14*x24 - x11*x22 + x17;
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
    const double x42 = wrist_2_y*x41;
    const double x43 = wrist_2_y*x38 + x26 - x36*x42;
    const double x44 = c5*x40;
    const double x45 = c4*x14;
    const double x46 = s4*x21;
    const double x47 = x45 - x46;
    const double x48 = s5*x47;
    const double x49 = x44 - x48;
    const double x50 = wrist_3_z*x49;
    const double x51 = c4*x10;
    const double x52 = s4*x20;
    const double x53 = x51 - x52;
    const double x54 = s5*x53;
    const double x55 = c5*x53;
    const double x56 = s5*x40;
    const double x57 = c5*x47;
    const double x58 = x56 + x57;
    const double x59 = wrist_3_z*x58;
    const double x60 = x43 + x50*x54 - x55*x59;
    const double x61 = dq[4]*x55;
    const double x62 = s5*x38;
    const double x63 = ((1.0/2.0))*x35;
    const double x64 = ((1.0/2.0))*x55;
    const double x65 = s4*x14;
    const double x66 = c4*x21;
    const double x67 = x65 + x66;
    const double x68 = dq[4] + x67;
    const double x69 = wrist_3_z*x68;
    const double x70 = wrist_2_y*x47;
    const double x71 = -x67;
    const double x72 = wrist_2_y*x71;
    const double x73 = wrist_1_z*x39;
    const double x74 = dq[0]*shoulder_lift_y;
    const double x75 = dq[1]*elbow_z;
    const double x76 = dq[0]*elbow_y;
    const double x77 = ((1.0/2.0))*s2;
    const double x78 = 0.5*s2*s2*x76 + x1*x76 + x74 + x75*x77 + x77*(s2*x76 + x75);
    const double x79 = wrist_1_z*x31 + x11*x73 + x78;
    const double x80 = -x36*x72 - x53*x70 - x79;
    const double x81 = c4*x31;
    const double x82 = s4*x29;
    const double x83 = x37*x53 + x81 + x82;
    const double x84 = c4*x23 - s4*x25;
    const double x85 = -wrist_2_y*x83 + x42*x53 + x84;
    const double x86 = c5*x85 + s5*x80;
    const double x87 = wrist_3_z*(-0.5*x61 - x62) + x59*x63 + x64*x69 + x86;
    const double x88 = c6*x87 - s6*x60;
    const double x89 = s6*wrist_3_m;
    const double x90 = -c6*x60 - s6*x87;
    const double x91 = c6*wrist_3_m;
    const double x92 = -wrist_2_m*x43 + x88*x89 + x90*x91;
    const double x93 = -wrist_1_m*x26 + x92;
    const double x94 = s5*x85;
    const double x95 = ((1.0/2.0))*x53;
    const double x96 = s5*x95;
    const double x97 = dq[4]*s5;
    const double x98 = c5*x38 - x95*x97;
    const double x99 = wrist_3_m*(0.5*wrist_3_z*x35*x49 + c5*x80 - wrist_3_z*x98 - x69*x96 - x94);
    const double x100 = wrist_2_m*(c5*x80 - x94) + x99;
    const double x101 = x88*x91 - x89*x90;
    const double x102 = wrist_2_m*x86 + x101;
    const double x103 = c5*x102 - s5*x100;
    const double x104 = wrist_1_m*x84 + x103;
    const double x105 = c4*x93 + s4*x104;
    const double x106 = forearm_m*x18 - x105;
    const double x107 = c4*x104 + forearm_m*(c3*dq[0]*elbow_z*x1 - x15*x21 - x19 - x24*x7) - s4*x93;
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
    const double x139 = 0.5*x129*x131 + 0.0085682365727*s5*x135*x53 - x126*x127 - x126*x132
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
    const double x152 = -0.5*x129*x146 - 0.0085682365727*x149*x54 + x130*x98 + x132*x143 + x143*x144
        - x145*x83 + x151*x54;
    const double x153 = s6*x152;
    const double x154 = -0.21942*x115 - 0.43884*x81 - 0.43884*x82 + wrist_2_y*x103 + x116*x41
        - x117*x53 + x119 + x120 - x122 - x124 + x140 + x153;
    const double x155 = 0.21942*x33 + 0.21942*x34;
    const double x156 = -x155;
    const double x157 = 0.21942*x65 + 0.21942*x66;
    const double x158 = 0.21942*dq[4] + x157;
    const double x159 = 0.5*x155*x49 + 0.111172755531*c5*x38 + 0.0555863777655*s5*x53*x68
        - 0.0555863777655*x53*x97 + c6*x152 - s6*x139 - wrist_3_z*x99 - x121*x63 - x158*x96;
    const double x160 = -0.5*x126*x150 + 0.5*x131*x149 - 0.5*x135*x146 + x137*x143;
    const double x161 = -0.1283092286764*x62 - 0.0641546143382*x61 + 0.5*x123*x35 - 0.5*x155*x58
        + 0.0555863777655*c5*x53*x68 + wrist_3_z*x101 - x158*x64 - x160;
    const double x162 = 0.111172755531*x30 - 0.111172755531*x32 + 0.0555863777655*dq[3]*x36
        + c5*x159 - s5*x161 - wrist_2_y*x92 + x117*x36 - x156*x41;
    const double x163 = 0.0020475*c3*c2*dq[1] - 0.0020475*dq[1]*x5 - 0.0020475*dq[2]*x20
        + 0.5*x113*x39 - 0.5*x114*x20 + c4*x162 - s4*x154;
    const double x164 = 0.004095*x8 + 0.004095*x9;
    const double x165 = 0.25*dq[1] + 0.25*dq[2];
    const double x166 = ((1.0/8.0))*dq[1];
    const double x167 = forearm_m*(-0.125*dq[2]*x10 - x11*x165 - x166*x8 - x166*x9 - x78);
    const double x168 = c5*x100 + s5*x102 - wrist_1_m*x79;
    const double x169 = -0.25*x167 + 0.024721656778*c3*dq[1]*s2 + 0.024721656778*c2*dq[1]*s3
        + 0.024721656778*dq[2]*x10 + 0.5*x10*x114 - 0.5*x164*x39 - c4*x154 - s4*x162
        - wrist_1_z*x168;
    const double x170 = ((49.0/625.0))*upper_arm_m;
    const double x171 = ((1.0/2.0))*x14;
    const double x172 = -0.5*x116*x71 + 0.5*x156*x47 - 0.5*x36*(0.111172755531*x45
        - 0.111172755531*x46) + c5*x161 + s5*x159 - x157*x95;
    const double x173 = 0.25*forearm_m*x18 + 0.5*x164*x21 - wrist_1_z*x105
        - x11*(0.049443313556*dq[0]*s3*s2 - 0.049443313556*x4) - x113*x171 + x172
        + x24*(0.004095*x12 + 0.004095*x13);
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
    const double x186 = wrist_2_y*x184 - x185;
    const double x187 = c5*x50 + s5*x59;
    const double x188 = -wrist_2_y*x184 + x185 + x187;
    const double x189 = x175 + x178 - x188;
    const double x190 = elbow_z*x109;
    const double x191 = wrist_1_z*x171 + wrist_1_z*x182;
    const double x192 = -x190 - x191;
    const double x193 = c4*x177 - s4*x174;
    const double x194 = ((1.0/2.0))*x70;
    const double x195 = c4*x182;
    const double x196 = s4*x180;
    const double x197 = x195 + x196;
    const double x198 = -wrist_2_y*x197 + x194;
    const double x199 = x193 + x198;
    const double x200 = c5*x199 + s5*x192;
    const double x201 = ((1.0/2.0))*s5;
    const double x202 = x201*x69;
    const double x203 = ((1.0/2.0))*x97;
    const double x204 = s5*x184;
    const double x205 = wrist_3_z*(-x203 - x204) + x202;
    const double x206 = x200 + x205;
    const double x207 = c6*x206 - s6*x189;
    const double x208 = -c6*x189 - s6*x206;
    const double x209 = -wrist_2_m*(x179 + x186) + x207*x89 + x208*x91;
    const double x210 = -wrist_1_m*x179 + x209;
    const double x211 = c5*x192 - s5*x199;
    const double x212 = ((1.0/2.0))*c5;
    const double x213 = dq[4]*x212;
    const double x214 = c5*x184;
    const double x215 = x213 + x214;
    const double x216 = -wrist_3_z*x215 + x212*x69;
    const double x217 = wrist_3_m*(x211 + x216);
    const double x218 = wrist_2_m*x211 + x217;
    const double x219 = x207*x91 - x208*x89;
    const double x220 = wrist_2_m*x200 + x219;
    const double x221 = c5*x220 - s5*x218;
    const double x222 = wrist_1_m*x193 + x221;
    const double x223 = c4*x210 + s4*x222;
    const double x224 = dq[1]*elbow_z*forearm_m*s3 - x223;
    const double x225 = c4*x222 + forearm_m*(x165 + x176) - s4*x210;
    const double x226 = c3*x224 - s3*x225;
    const double x227 = c3*x225 + s3*x224;
    const double x228 = s6*x132;
    const double x229 = s6*s5;
    const double x230 = -0.016911*s6*s5*x129 - 0.0085682365727*c5*x149 + c5*x151 + s5*x228
        + x144*x229;
    const double x231 = 0.0171364731454*c6*x215 - x145*x197 - x230;
    const double x232 = c6*x132;
    const double x233 = c6*s5;
    const double x234 = -0.5*c5*x136 - 0.0085682365727*c6*s5*x129 + 0.0085682365727*c5*x135
        + s5*x232 + x127*x233;
    const double x235 = -x128*x197 - x138*x215 - x234;
    const double x236 = ((111172755531.0/2000000000000.0))*c5;
    const double x237 = dq[4]*x236 + x158*x212 - x236*x68;
    const double x238 = 0.111172755531*x214 + c6*x231 - s6*x235 + x237;
    const double x239 = -wrist_3_z*x217 + x238;
    const double x240 = 0.016911*x135*x229 - 0.5*c6*s5*x150 - 0.5*s6*s5*x136
        + 0.0085682365727*x149*x233;
    const double x241 = 0.0641546143382*x97 - 0.0555863777655*s5*x68 + x158*x201 + x240;
    const double x242 = 0.1283092286764*x204 + x241;
    const double x243 = wrist_3_z*x219 - x242;
    const double x244 = 0.0541236222345*x65 + 0.0541236222345*x66 + 0.111172755531*x181
        - 0.111172755531*x183;
    const double x245 = c5*x239 - s5*x243 - wrist_2_y*x209 + x244;
    const double x246 = x118*x49 - x121*x201 + x123*x212 - x236*x58;
    const double x247 = c6*x235 + s6*x231 + x246;
    const double x248 = -0.43884*x195 - 0.43884*x196 + x247;
    const double x249 = wrist_2_y*x221 + x248;
    const double x250 = 0.0020475*x4 - 0.0020475*x6;
    const double x251 = c4*x245 - s4*x249 + x250;
    const double x252 = c5*x218 + s5*x220 + wrist_1_m*x192;
    const double x253 = 0.25*x12 + 0.25*x13;
    const double x254 = forearm_m*(-x190 - x253);
    const double x255 = -0.047395813556*c3*dq[0]*s2 - 0.047395813556*c2*dq[0]*s3;
    const double x256 = -0.25*x254 - c4*x249 - s4*x245 - wrist_1_z*x252 - x255;
    const double x257 = c5*x243 + s5*x239;
    const double x258 = 0.25*forearm_m*x174 - wrist_1_z*x223 + x257;
    const double x259 = 0.21942*c4*x182 + 0.21942*s4*x180 - x247;
    const double x260 = 0.0085682365727*x97 + x240;
    const double x261 = -0.0171364731454*x204 - x260;
    const double x262 = s4*x73;
    const double x263 = s4*wrist_1_z*x39 - x188;
    const double x264 = -x191;
    const double x265 = c4*x73;
    const double x266 = x198 + x265;
    const double x267 = c5*x266 + s5*x264;
    const double x268 = x205 + x267;
    const double x269 = c6*x268 - s6*x263;
    const double x270 = -c6*x263 - s6*x268;
    const double x271 = -wrist_2_m*(x186 + x262) + x269*x89 + x270*x91;
    const double x272 = -wrist_1_m*x262 + x271;
    const double x273 = c5*x264 - s5*x266;
    const double x274 = wrist_3_m*(x216 + x273);
    const double x275 = wrist_2_m*x273 + x274;
    const double x276 = x269*x91 - x270*x89;
    const double x277 = wrist_2_m*x267 + x276;
    const double x278 = c5*x277 - s5*x275;
    const double x279 = wrist_1_m*x265 + x278;
    const double x280 = -c4*x272 - s4*x279;
    const double x281 = c4*x279 + forearm_m*x165 - s4*x272;
    const double x282 = c3*x281 + s3*x280;
    const double x283 = c3*x280 - s3*x281;
    const double x284 = -wrist_3_z*x274 + x238;
    const double x285 = wrist_3_z*x276 - x242;
    const double x286 = c5*x284 - s5*x285 - wrist_2_y*x271 + x244;
    const double x287 = wrist_2_y*x278 + x248;
    const double x288 = c4*x286 - s4*x287 + x250;
    const double x289 = c5*x275 + s5*x277 + wrist_1_m*x264;
    const double x290 = -forearm_m*x253;
    const double x291 = -0.25*x290 - c4*x287 - s4*x286 - wrist_1_z*x289 - x255;
    const double x292 = c5*x285 + s5*x284;
    const double x293 = wrist_1_z*x280 + x292;
    const double x294 = -0.5*x65 - 0.5*x66;
    const double x295 = -wrist_2_y*x294 + x185;
    const double x296 = s5*x294;
    const double x297 = 0.5*x45 - 0.5*x46;
    const double x298 = -wrist_2_y*x297 + x194;
    const double x299 = c5*x298;
    const double x300 = wrist_3_z*(-x203 - x296) + x202 + x299;
    const double x301 = -x187 - x295;
    const double x302 = c6*x300 - s6*x301;
    const double x303 = -c6*x301 - s6*x300;
    const double x304 = wrist_2_m*x295 + x302*x89 + x303*x91;
    const double x305 = s5*x298;
    const double x306 = c5*x294;
    const double x307 = x213 + x306;
    const double x308 = 0.5*c5*wrist_3_z*x68 - wrist_3_z*x307 - x305;
    const double x309 = -wrist_2_m*x305 + wrist_3_m*x308;
    const double x310 = x302*x91 - x303*x89;
    const double x311 = wrist_2_m*x299 + x310;
    const double x312 = c5*x311 - s5*x309;
    const double x313 = c4*x312 - s4*x304;
    const double x314 = -c4*x304 - s4*x312;
    const double x315 = c3*x313 + s3*x314;
    const double x316 = c3*x314 - s3*x313;
    const double x317 = -x128*x297 - x138*x307 - x234;
    const double x318 = 0.0171364731454*c6*x307 - x145*x297 - x230;
    const double x319 = c6*x317 + s6*x318 + x246;
    const double x320 = -0.21942*x45 + 0.21942*x46 + wrist_2_y*x312 + x319;
    const double x321 = 0.111172755531*x306 + c6*x318 - s6*x317 - wrist_3_m*wrist_3_z*x308 + x237;
    const double x322 = -0.1283092286764*x296 + wrist_3_z*x310 - x241;
    const double x323 = -0.001462755531*x65 - 0.001462755531*x66 + c5*x321 - s5*x322
        - wrist_2_y*x304;
    const double x324 = c4*x323 - s4*x320;
    const double x325 = c5*x309 + s5*x311;
    const double x326 = -c4*x320 - s4*x323 - wrist_1_z*x325;
    const double x327 = c5*x322 + s5*x321;
    const double x328 = wrist_1_z*x314 + x327;
    const double x329 = 0.5*x44 - 0.5*x48;
    const double x330 = wrist_3_m*(0.5*wrist_3_z*x49 - wrist_3_z*x329);
    const double x331 = wrist_3_m*(0.5*x59 + wrist_3_z*(-0.5*x56 - 0.5*x57));
    const double x332 = c6*c6*x331 + s6*s6*x331;
    const double x333 = c5*x332 - s5*x330;
    const double x334 = c4*x333;
    const double x335 = s4*x333;
    const double x336 = c3*x334 - s3*x335;
    const double x337 = -c3*x335 - s3*x334;
    const double x338 = -0.0085682365727*s6*x129 + s6*x127 - x138*x329 + x228;
    const double x339 = 0.016911*c6*x129 + 0.0171364731454*c6*x329 - c6*x144 - x232;
    const double x340 = c6*x338 + s6*x339;
    const double x341 = wrist_2_y*x333 + x340;
    const double x342 = 0.10971*c5*x40 - 0.10971*x48 + c6*x339 - s6*x338 - wrist_3_z*x330;
    const double x343 = 0.016911*c6*x135 - 0.5*c6*x136 - 0.0085682365727*s6*x149 + s6*x151;
    const double x344 = -0.1182782365727*x56 - 0.1182782365727*x57 + wrist_3_z*x332 - x343;
    const double x345 = c5*x342 - s5*x344;
    const double x346 = c4*x345 - s4*x341;
    const double x347 = c5*x330 + s5*x332;
    const double x348 = -c4*x341 - s4*x345 - wrist_1_z*x347;
    const double x349 = c5*x344 + s5*x342;
    const double x350 = -wrist_1_z*x335 + x349;
    const double x351 = 0.016911*s6*x68 - 0.016911*x134;
    const double x352 = -0.0002254731454*x147 - 0.0002254731454*x148;
    const double x353 = c6*x351 + s6*x352;
    const double x354 = c6*x352 - s6*x351;
    const double x355 = c5*x354;
    const double x356 = -c4*x353 - s4*x355;
    const double x357 = c4*x355 - s4*x353;
    const double x358 = s5*x354;
    out[0] = -c2*(0.21933697591*dq[1]*s2 + c3*x169 - elbow_y*x108 - elbow_z*(x167 + x168) - s3*x163
        - x0*(-0.28*dq[1]*s2 - x74)) + s2*(c3*x163 + dq[1]*x112 + elbow_y*x111 + s3*x169)
        - shoulder_lift_y*(-c2*(x0*x2 + x108) - s2*(x0*x110 + x111));
    out[1] = 0.21178327591*x110 + elbow_z*x111 + x110*x170 + x173;
    out[2] = x173;
    out[3] = x172;
    out[4] = 0.21942*x81 + 0.21942*x82 + 0.10971*x115 - x119 - x120 + x122 + x124 - x140 - x153;
    out[5] = -0.0171364731454*x62 - 0.0085682365727*x61 - x160;
    out[6] = -c2*(0.21933697591*x109 + c3*x256 - elbow_y*x227 - elbow_z*(x252 + x254) - s3*x251
        + x109*x170) + s2*(c3*x251 + dq[0]*x112 + elbow_y*x226 + s3*x256)
        - shoulder_lift_y*(-c2*(dq[1]*x0 + x227) - s2*x226);
    out[7] = elbow_z*x226 + x258;
    out[8] = x258;
    out[9] = x257;
    out[10] = x259;
    out[11] = x261;
    out[12] = -c2*(c3*x291 - elbow_y*x282 - elbow_z*(x289 + x290) - s3*x288) + s2*(c3*x288
        + elbow_y*x283 + s3*x291) - shoulder_lift_y*(-c2*x282 - s2*x283);
    out[13] = elbow_z*x283 + x293;
    out[14] = x293;
    out[15] = x292;
    out[16] = x259;
    out[17] = x261;
    out[18] = -c2*(c3*x326 - elbow_y*x315 - elbow_z*x325 - s3*x324) + s2*(c3*x324 + elbow_y*x316
        + s3*x326) - shoulder_lift_y*(-c2*x315 - s2*x316);
    out[19] = elbow_z*x316 + x328;
    out[20] = x328;
    out[21] = x327;
    out[22] = 0.10971*c4*x14 - 0.10971*x46 - x319;
    out[23] = -0.0171364731454*x296 - x260;
    out[24] = -c2*(c3*x348 - elbow_y*x336 - elbow_z*x347 - s3*x346) + s2*(c3*x346 + elbow_y*x337
        + s3*x348) - shoulder_lift_y*(-c2*x336 - s2*x337);
    out[25] = elbow_z*x337 + x350;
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
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 135 (add 42, mul 83, div 0, calls 10)
 */
void ur5_gravity(const double q[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = ((981.0/100.0))*upper_arm_m;
    const double x1 = ((981.0/100.0))*c3;
    const double x2 = 9.81*c2*s3 + s2*x1;
    const double x3 = 9.81*s3*s2 - c2*x1;
    const double x4 = c4*x3 + s4*x2;
    const double x5 = c4*x2 - s4*x3;
    const double x6 = c5*x5;
    const double x7 = c6*x6 - s6*x4;
    const double x8 = s6*wrist_3_m;
    const double x9 = -c6*x4 - s6*x6;
    const double x10 = c6*wrist_3_m;
    const double x11 = -wrist_2_m*x4 + x10*x9 + x7*x8;
    const double x12 = -wrist_1_m*x4 + x11;
    const double x13 = s5*x5;
    const double x14 = -wrist_2_m*x13 - wrist_3_m*x13;
    const double x15 = x10*x7 - x8*x9;
    const double x16 = wrist_2_m*x6 + x15;
    const double x17 = c5*x16 - s5*x14;
    const double x18 = wrist_1_m*x5 + x17;
    const double x19 = c4*x18 + forearm_m*x2 - s4*x12;
    const double x20 = c4*x12 + s4*x18;
    const double x21 = forearm_m*x3 - x20;
    const double x22 = c3*x19 + s3*x21;
    const double x23 = s3*x19;
    const double x24 = wrist_2_y*x17;
    const double x25 = wrist_3_z*x15;
    const double x26 = c5*s5*wrist_3_m*wrist_3_z*x5 - s5*x25 - wrist_2_y*x11;
    const double x27 = c4*x26 - s4*x24;
    const double x28 = c5*x14 + s5*x16;
    const double x29 = -c4*x24 - s4*x26 - wrist_1_z*x28;
    const double x30 = c3*x21 - x23;
    const double x31 = c5*x25 + s5*s5*wrist_3_m*wrist_3_z*x5;
    const double x32 = 0.25*forearm_m*x3 - wrist_1_z*x20 + x31;
    out[0] = -c2*(c3*x29 - elbow_y*x22 - elbow_z*x28 - s3*x27) + s2*(c3*x27 + elbow_y*x30 + s3*x29)
        - shoulder_lift_y*(-c2*(s2*x0 + x22) - s2*(c3*x21 - c2*x0 - x23));
    out[1] = -2.7468*c2*upper_arm_m + elbow_z*x30 + x32;
    out[2] = x32;
    out[3] = x31;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_friction(const double dq[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ])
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
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 362 (add 133, mul 219, div 0, calls 10)
 */
void ur5_bias(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
              double out[UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = -9.81*c2;
    const double x1 = dq[0]*dq[0];
    const double x2 = c2*s2*x1;
    const double x3 = upper_arm_m*(0.28*x2 + x0);
    const double x4 = c2*dq[0];
    const double x5 = -c3*x4 + dq[0]*s3*s2;
    const double x6 = dq[0]*s2;
    const double x7 = c3*x6;
    const double x8 = s3*x4;
    const double x9 = x7 + x8;
    const double x10 = x5*x9;
    const double x11 = elbow_z*x2 + x0;
    const double x12 = -9.81*s2;
    const double x13 = elbow_y*x6;
    const double x14 = c2*c2;
    const double x15 = dq[1]*elbow_z;
    const double x16 = x13 + x15;
    const double x17 = -dq[1]*x13 + dq[1]*x16 + elbow_z*x1*x14 - x12;
    const double x18 = c3*x11 + s3*x17;
    const double x19 = -0.25*x10 + x18;
    const double x20 = wrist_1_z*x9;
    const double x21 = x18 - x20*x5;
    const double x22 = dq[1] + dq[2];
    const double x23 = x22*x22;
    const double x24 = s3*x11;
    const double x25 = x5*x5;
    const double x26 = c3*x17 + wrist_1_z*x23 + wrist_1_z*x25 - x24;
    const double x27 = c4*x21 + s4*x26;
    const double x28 = dq[1]*x7 + dq[1]*x8 + dq[2]*x9;
    const double x29 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x6 - dq[2]*x5;
    const double x30 = c4*x5 + s4*x9;
    const double x31 = -x30;
    const double x32 = c4*x29 + dq[3]*x31 - s4*x28;
    const double x33 = dq[3] + x22;
    const double x34 = wrist_2_y*x33;
    const double x35 = wrist_2_y*x32 + x27 - x31*x34;
    const double x36 = c4*x9 - s4*x5;
    const double x37 = c5*x36 + s5*x33;
    const double x38 = c5*x33 - s5*x36;
    const double x39 = -wrist_3_z*x37*x37 - wrist_3_z*x38*x38 + x35;
    const double x40 = -dq[4]*x37 - s5*x32;
    const double x41 = dq[4] + x30;
    const double x42 = x37*x41;
    const double x43 = shoulder_lift_y*x1;
    const double x44 = x1*x14;
    const double x45 = elbow_y*x44 + x15*x6 + x16*x6 + x43;
    const double x46 = wrist_1_z*x28 + x20*x22 + x45;
    const double x47 = -wrist_2_y*x31*x31 - wrist_2_y*x36*x36 - x46;
    const double x48 = c4*x28 + dq[3]*x36 + s4*x29;
    const double x49 = -x48;
    const double x50 = c4*x26 - s4*x21;
    const double x51 = wrist_2_y*x49 + x34*x36 + x50;
    const double x52 = c5*x51 + s5*x47;
    const double x53 = wrist_3_z*x40 + wrist_3_z*x42 + x52;
    const double x54 = c6*x53 - s6*x39;
    const double x55 = s6*wrist_3_m;
    const double x56 = -c6*x39 - s6*x53;
    const double x57 = c6*wrist_3_m;
    const double x58 = -wrist_2_m*x35 + x54*x55 + x56*x57;
    const double x59 = -wrist_1_m*x27 + x58;
    const double x60 = c5*x47 - s5*x51;
    const double x61 = c5*x32 + dq[4]*x38;
    const double x62 = x38*x41;
    const double x63 = wrist_3_m*(-wrist_3_z*x61 + wrist_3_z*x62 + x60);
    const double x64 = wrist_2_m*x60 + x63;
    const double x65 = x54*x57 - x55*x56;
    const double x66 = wrist_2_m*x52 + x65;
    const double x67 = c5*x66 - s5*x64;
    const double x68 = wrist_1_m*x50 + x67;
    const double x69 = c4*x59 + s4*x68;
    const double x70 = forearm_m*x19 - x69;
    const double x71 = c4*x68 + forearm_m*(0.25*x23 + 0.25*x25 + c3*x17 - x24) - s4*x59;
    const double x72 = c3*x70 - s3*x71;
    const double x73 = c3*x71 + s3*x70;
    const double x74 = 0.0151074*dq[1];
    const double x75 = c6*x37 - s6*x41;
    const double x76 = 0.033822*(-c6*x48 - dq[5]*x75 - s6*x61);
    const double x77 = -c6*x41 - s6*x37;
    const double x78 = x77*(dq[5] + x38);
    const double x79 = -0.016685526854599998*x78 + 0.0171364731454*(c6*x61 + dq[5]*x77 - s6*x48);
    const double x80 = -0.21942*x48 + c6*x76 + s6*x79;
    const double x81 = 0.21942*x49 + wrist_2_y*x67 + x80;
    const double x82 = x31*x33;
    const double x83 = 0.21942*x38*x41 + 0.111172755531*x61 - 0.111172755531*x62 + c6*x79 - s6*x76
        - wrist_3_z*x63;
    const double x84 = x75*x77;
    const double x85 = 0.016685526854599998*x84 + 0.0171364731454*x40;
    const double x86 = 0.111172755531*x40 - 0.108247244469*x42 + wrist_3_z*x65 + x85;
    const double x87 = 0.111172755531*x32 - 0.108247244469*x82 + c5*x83 - s5*x86 - wrist_2_y*x58;
    const double x88 = 0.004095*x29 + c4*x87 - s4*x81;
    const double x89 = -0.25*x22*x9 - 0.25*x28 - x45;
    const double x90 = c5*x64 + s5*x66 - wrist_1_m*x46;
    const double x91 = 0.049443313556*x28 + 0.045348313556*x22*x9 - 0.25*forearm_m*x89 - c4*x81
        - s4*x87 - wrist_1_z*x90;
    const double x92 = x31*x36;
    const double x93 = 0.108247244469*x92 + c5*x86 + s5*x83;
    const double x94 = -0.045348313556*x10 + 0.25*forearm_m*x19 - wrist_1_z*x69 + x93;
    out[0] = -c2*(-0.28*upper_arm_m*(-0.56*dq[1]*x6 - x43) + 0.45378135182*dq[0]*dq[1]*s2 + c3*x91
        - elbow_y*x73 - elbow_z*(forearm_m*x89 + x90) - s3*x88 - x6*x74) + s2*(c3*x88 + elbow_y*x72
        + s3*x91 + x4*x74) - shoulder_lift_y*(-c2*(upper_arm_m*(0.28*dq[1]*dq[1] + 0.28*x44 - x12)
        + x73) - s2*(x3 + x72));
    out[1] = 0.28*x3 + 0.21178327591*x2 + elbow_z*x72 + x94;
    out[2] = x94;
    out[3] = x93;
    out[4] = -x80;
    out[5] = x85;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 615 (add 237, mul 368, div 0, calls 10)
 */
void ur5_mass_matrix_bias(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                          double out[UR5_NQ*(UR5_NQ+1)])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = wrist_2_m + wrist_3_m;
    const double x1 = wrist_1_m + x0;
    const double x2 = forearm_m + x1;
    const double x3 = wrist_2_y*x0;
    const double x4 = elbow_y*x2;
    const double x5 = 2.0*elbow_y*x3;
    const double x6 = elbow_y*elbow_y;
    const double x7 = -0.016685526854599998*c6*s6;
    const double x8 = -x7;
    const double x9 = c5*x8;
    const double x10 = c4*x9;
    const double x11 = wrist_2_y*wrist_2_y*x0;
    const double x12 = s6*s6;
    const double x13 = c6*c6;
    const double x14 = 0.0171364731454*x12 + 0.033822*x13;
    const double x15 = 0.43884 + x11 + x14;
    const double x16 = s4*x9;
    const double x17 = s5*s5;
    const double x18 = 0.111172755531 + wrist_3_m*wrist_3_z*wrist_3_z;
    const double x19 = 0.0171364731454 + x18;
    const double x20 = c5*c5;
    const double x21 = 0.0171364731454*x13 + 0.033822*x12 + x18;
    const double x22 = 0.111172755531 + x11 + x17*x19 + x20*x21;
    const double x23 = 0.004095 + c4*(c4*x22 + x16) - s4*(-s4*x15 - x10);
    const double x24 = wrist_3_m*wrist_3_z;
    const double x25 = c4*x24;
    const double x26 = -c4*x15 + x16;
    const double x27 = -s4*x22 + x10;
    const double x28 = c4*x27 - s4*x26 + wrist_1_z*x25;
    const double x29 = s3*x28;
    const double x30 = c3*x28;
    const double x31 = s4*x24;
    const double x32 = wrist_1_z*x31;
    const double x33 = 0.049443313556 - 2.0*x32 + 0.0625*forearm_m + wrist_1_z*wrist_1_z*x1;
    const double x34 = -c4*x26 - s4*x27 + x33;
    const double x35 = c3*x25;
    const double x36 = -0.25*forearm_m;
    const double x37 = -wrist_1_z*x1 + x31 + x36;
    const double x38 = -s3*x37 + x35;
    const double x39 = -s3*x23 + x30;
    const double x40 = c3*x34 - x29;
    const double x41 = c3*x39 + elbow_z*x38 + s3*x40;
    const double x42 = elbow_z*elbow_z;
    const double x43 = s3*x25;
    const double x44 = c3*x37 + x43;
    const double x45 = 0.22689067591 + 0.07840000000000001*upper_arm_m - 2.0*elbow_z*x44;
    const double x46 = -0.28*upper_arm_m;
    const double x47 = s5*x7 + wrist_2_y*x24;
    const double x48 = -c5*s5*x19 + c5*s5*x21;
    const double x49 = c4*x48 - s4*x47;
    const double x50 = wrist_1_z*x3 + x49;
    const double x51 = -c4*x47 - s4*x48;
    const double x52 = -c3*x51;
    const double x53 = s3*x50 + x52;
    const double x54 = s3*x51;
    const double x55 = c3*x50 + x54;
    const double x56 = -c2*(-elbow_y*x38 - x53) + s2*(-elbow_y*x44 + elbow_z*x3 + elbow_z*x4 + x55)
        - shoulder_lift_y*(-c2*x38 - s2*(elbow_z*x2 - x44 - x46));
    const double x57 = -x37;
    const double x58 = s3*x57 + x35;
    const double x59 = c3*x57 - x43;
    const double x60 = -c2*(-elbow_y*x58 - x53) + s2*(elbow_y*x59 + x55) - shoulder_lift_y*(-c2*x58
        - s2*x59);
    const double x61 = -s3*x31 + x35;
    const double x62 = -c3*x31 - x43;
    const double x63 = -c2*(-elbow_y*x61 - s3*x49 - x52) + s2*(c3*x49 + elbow_y*x62 + x54)
        - shoulder_lift_y*(-c2*x61 - s2*x62);
    const double x64 = 0.21942 + x14;
    const double x65 = -x64;
    const double x66 = -c4*x65 - x16;
    const double x67 = -s4*x65 + x10;
    const double x68 = -c2*(c3*x66 - s3*x67) + s2*(c3*x67 + s3*x66);
    const double x69 = 0.0171364731454*s5;
    const double x70 = c3*x69;
    const double x71 = -c2*(c4*s3*x69 + s4*x70) + s2*(0.0171364731454*s5*s4*s3 - c4*x70);
    const double x72 = 0.111172755531 + x17*x21 + x19*x20;
    const double x73 = x33 + x72;
    const double x74 = elbow_z*x59 + x73;
    const double x75 = -x32 + x72;
    const double x76 = elbow_z*x62 + x75;
    const double x77 = s5*x8;
    const double x78 = 0.0171364731454*c5;
    const double x79 = -9.81*c2;
    const double x80 = dq[0]*dq[0];
    const double x81 = c2*s2*x80;
    const double x82 = 0.28*x81 + x79;
    const double x83 = c2*dq[0];
    const double x84 = -c3*x83 + dq[0]*s3*s2;
    const double x85 = dq[0]*s2;
    const double x86 = c3*x85;
    const double x87 = s3*x83;
    const double x88 = x86 + x87;
    const double x89 = x84*x88;
    const double x90 = elbow_z*x81 + x79;
    const double x91 = -9.81*s2;
    const double x92 = elbow_y*x85;
    const double x93 = c2*c2;
    const double x94 = dq[1]*elbow_z;
    const double x95 = x92 + x94;
    const double x96 = -dq[1]*x92 + dq[1]*x95 + elbow_z*x80*x93 - x91;
    const double x97 = c3*x90 + s3*x96;
    const double x98 = -0.25*x89 + x97;
    const double x99 = wrist_1_z*x88;
    const double x100 = -x84*x99 + x97;
    const double x101 = dq[1] + dq[2];
    const double x102 = x101*x101;
    const double x103 = s3*x90;
    const double x104 = x84*x84;
    const double x105 = c3*x96 + wrist_1_z*x102 + wrist_1_z*x104 - x103;
    const double x106 = c4*x100 + s4*x105;
    const double x107 = dq[1]*x86 + dq[1]*x87 + dq[2]*x88;
    const double x108 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x85 - dq[2]*x84;
    const double x109 = c4*x84 + s4*x88;
    const double x110 = -x109;
    const double x111 = c4*x108 + dq[3]*x110 - s4*x107;
    const double x112 = dq[3] + x101;
    const double x113 = wrist_2_y*x112;
    const double x114 = wrist_2_y*x111 + x106 - x110*x113;
    const double x115 = c4*x88 - s4*x84;
    const double x116 = c5*x115 + s5*x112;
    const double x117 = c5*x112 - s5*x115;
    const double x118 = -wrist_3_z*x116*x116 - wrist_3_z*x117*x117 + x114;
    const double x119 = -dq[4]*x116 - s5*x111;
    const double x120 = dq[4] + x109;
    const double x121 = x116*x120;
    const double x122 = shoulder_lift_y*x80;
    const double x123 = x80*x93;
    const double x124 = elbow_y*x123 + x122 + x85*x94 + x85*x95;
    const double x125 = wrist_1_z*x107 + x101*x99 + x124;
    const double x126 = -wrist_2_y*x110*x110 - wrist_2_y*x115*x115 - x125;
    const double x127 = c4*x107 + dq[3]*x115 + s4*x108;
    const double x128 = -x127;
    const double x129 = c4*x105 - s4*x100;
    const double x130 = wrist_2_y*x128 + x113*x115 + x129;
    const double x131 = c5*x130 + s5*x126;
    const double x132 = wrist_3_z*x119 + wrist_3_z*x121 + x131;
    const double x133 = c6*x132 - s6*x118;
    const double x134 = s6*wrist_3_m;
    const double x135 = -c6*x118 - s6*x132;
    const double x136 = c6*wrist_3_m;
    const double x137 = -wrist_2_m*x114 + x133*x134 + x135*x136;
    const double x138 = -wrist_1_m*x106 + x137;
    const double x139 = c5*x126 - s5*x130;
    const double x140 = c5*x111 + dq[4]*x117;
    const double x141 = x117*x120;
    const double x142 = wrist_3_m*(-wrist_3_z*x140 + wrist_3_z*x141 + x139);
    const double x143 = wrist_2_m*x139 + x142;
    const double x144 = x133*x136 - x134*x135;
    const double x145 = wrist_2_m*x131 + x144;
    const double x146 = c5*x145 - s5*x143;
    const double x147 = wrist_1_m*x129 + x146;
    const double x148 = c4*x138 + s4*x147;
    const double x149 = forearm_m*x98 - x148;
    const double x150 = c4*x147 + forearm_m*(0.25*x102 + 0.25*x104 + c3*x96 - x103) - s4*x138;
    const double x151 = c3*x149 - s3*x150;
    const double x152 = c3*x150 + s3*x149;
    const double x153 = 0.0151074*dq[1];
    const double x154 = c6*x116 - s6*x120;
    const double x155 = 0.033822*(-c6*x127 - dq[5]*x154 - s6*x140);
    const double x156 = -c6*x120 - s6*x116;
    const double x157 = x156*(dq[5] + x117);
    const double x158 = -0.016685526854599998*x157 + 0.0171364731454*(c6*x140 + dq[5]*x156
        - s6*x127);
    const double x159 = -0.21942*x127 + c6*x155 + s6*x158;
    const double x160 = 0.21942*x128 + wrist_2_y*x146 + x159;
    const double x161 = x110*x112;
    const double x162 = 0.21942*x117*x120 + 0.111172755531*x140 - 0.111172755531*x141 + c6*x158
        - s6*x155 - wrist_3_z*x142;
    const double x163 = x154*x156;
    const double x164 = 0.016685526854599998*x163 + 0.0171364731454*x119;
    const double x165 = -0.108247244469*x121 + 0.111172755531*x119 + wrist_3_z*x144 + x164;
    const double x166 = -0.108247244469*x161 + 0.111172755531*x111 + c5*x162 - s5*x165
        - wrist_2_y*x137;
    const double x167 = 0.004095*x108 + c4*x166 - s4*x160;
    const double x168 = -0.25*x101*x88 - 0.25*x107 - x124;
    const double x169 = c5*x143 + s5*x145 - wrist_1_m*x125;
    const double x170 = 0.045348313556*x101*x88 + 0.049443313556*x107 - 0.25*forearm_m*x168
        - c4*x160 - s4*x166 - wrist_1_z*x169;
    const double x171 = x110*x115;
    const double x172 = 0.108247244469*x171 + c5*x165 + s5*x162;
    const double x173 = -0.045348313556*x89 - wrist_1_z*x148 + x172 - x36*x98;
    out[0] = 0.00666 + 2.0*shoulder_lift_y*(x3 + x4) - c2*(-c2*(c3*x40 - s3*x39 - x2*(-x42 - x6)
        + x45 + x5) + s2*x41) + s2*(-c2*x41 + s2*(0.0151074 + c3*(c3*x23 + x29) + s3*(s3*x34 + x30)
        + x2*x6 + x5)) + shoulder_lift_y*shoulder_lift_y*(upper_arm_m + x2);
    out[1] = x56;
    out[2] = x60;
    out[3] = x63;
    out[4] = x68;
    out[5] = x71;
    out[6] = x56;
    out[7] = x2*x42 + x45 + x73;
    out[8] = x74;
    out[9] = x76;
    out[10] = x77;
    out[11] = x78;
    out[12] = x60;
    out[13] = x74;
    out[14] = x73;
    out[15] = x75;
    out[16] = x77;
    out[17] = x78;
    out[18] = x63;
    out[19] = x76;
    out[20] = x75;
    out[21] = x72;
    out[22] = x77;
    out[23] = x78;
    out[24] = x68;
    out[25] = x77;
    out[26] = x77;
    out[27] = x77;
    out[28] = x64;
    out[29] = 0.0;
    out[30] = x71;
    out[31] = x78;
    out[32] = x78;
    out[33] = x78;
    out[34] = 0.0;
    out[35] = 0.0171364731454;
    out[36] = -c2*(-0.28*upper_arm_m*(-0.56*dq[1]*x85 - x122) + 0.45378135182*dq[0]*dq[1]*s2
        + c3*x170 - elbow_y*x152 - elbow_z*(forearm_m*x168 + x169) - s3*x167 - x153*x85)
        + s2*(c3*x167 + elbow_y*x151 + s3*x170 + x153*x83)
        - shoulder_lift_y*(-c2*(upper_arm_m*(0.28*dq[1]*dq[1] + 0.28*x123 - x91) + x152)
        - s2*(upper_arm_m*x82 + x151));
    out[37] = 0.21178327591*x81 + elbow_z*x151 + x173 - x46*x82;
    out[38] = x173;
    out[39] = x172;
    out[40] = -x159;
    out[41] = x164;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 403 (add 157, mul 236, div 0, calls 10)
 */
void ur5_inverse_dynamics(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                          const double p[UR5_NP], double out[UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x2 = ddq[0]*s2;
    const double x3 = -9.81*c2 + shoulder_lift_y*x2;
    const double x4 = upper_arm_m*(0.28*ddq[1] + 0.28*x1 + x3);
    const double x5 = dq[1] + dq[2];
    const double x6 = x5*x5;
    const double x7 = c2*dq[0];
    const double x8 = -c3*x7 + dq[0]*s3*s2;
    const double x9 = x8*x8;
    const double x10 = dq[0]*dq[1];
    const double x11 = c2*x10;
    const double x12 = x11 + x2;
    const double x13 = ddq[1]*elbow_z - elbow_y*x11 + elbow_y*x12 + elbow_z*x1 + x3;
    const double x14 = s3*x13;
    const double x15 = -9.81*s2;
    const double x16 = c2*ddq[0];
    const double x17 = c2*c2*x0;
    const double x18 = dq[0]*s2;
    const double x19 = dq[1]*elbow_z + elbow_y*x18;
    const double x20 = dq[0]*dq[1]*s2 - x16;
    const double x21 = dq[1]*x19 - elbow_y*x20 + elbow_z*x17 + shoulder_lift_y*x16 - x15;
    const double x22 = c3*x21 + wrist_1_z*x6 + wrist_1_z*x9 - x14;
    const double x23 = ddq[1] + ddq[2];
    const double x24 = c3*x18 + s3*x7;
    const double x25 = wrist_1_z*x24;
    const double x26 = c3*x13 + s3*x21;
    const double x27 = wrist_1_z*x23 - x25*x8 + x26;
    const double x28 = c4*x27 + s4*x22;
    const double x29 = c4*x8 + s4*x24;
    const double x30 = -x29;
    const double x31 = c3*x20 + dq[2]*x24 + s3*x12;
    const double x32 = c3*x12 - dq[2]*x8 - s3*x20;
    const double x33 = c4*x32 + dq[3]*x30 - s4*x31;
    const double x34 = dq[3] + x5;
    const double x35 = wrist_2_y*x34;
    const double x36 = wrist_2_y*x33 + x28 - x30*x35;
    const double x37 = c4*x24 - s4*x8;
    const double x38 = c5*x37 + s5*x34;
    const double x39 = c5*x34 - s5*x37;
    const double x40 = -wrist_3_z*x38*x38 - wrist_3_z*x39*x39 + x36;
    const double x41 = ddq[3] + x23;
    const double x42 = dq[4]*x38;
    const double x43 = s5*x33;
    const double x44 = c5*x41 - x42 - x43;
    const double x45 = dq[4] + x29;
    const double x46 = x38*x45;
    const double x47 = shoulder_lift_y*x0;
    const double x48 = elbow_y*x17 + elbow_z*x20 + x18*x19 + x47;
    const double x49 = wrist_1_z*x31 + x25*x5 + x48;
    const double x50 = -wrist_2_y*x30*x30 - wrist_2_y*x37*x37 - x49;
    const double x51 = c4*x31 + dq[3]*x37 + s4*x32;
    const double x52 = -x51;
    const double x53 = c4*x22 - s4*x27;
    const double x54 = wrist_2_y*x52 + x35*x37 + x53;
    const double x55 = c5*x54 + s5*x50;
    const double x56 = wrist_3_z*x44 + wrist_3_z*x46 + x55;
    const double x57 = c6*x56 - s6*x40;
    const double x58 = s6*wrist_3_m;
    const double x59 = -c6*x40 - s6*x56;
    const double x60 = c6*wrist_3_m;
    const double x61 = -wrist_2_m*x36 + x57*x58 + x59*x60;
    const double x62 = -wrist_1_m*x28 + x61;
    const double x63 = c5*x50 - s5*x54;
    const double x64 = c5*x33 + dq[4]*x39 + s5*x41;
    const double x65 = x39*x45;
    const double x66 = wrist_3_m*(-wrist_3_z*x64 + wrist_3_z*x65 + x63);
    const double x67 = wrist_2_m*x63 + x66;
    const double x68 = x57*x60 - x58*x59;
    const double x69 = wrist_2_m*x55 + x68;
    const double x70 = c5*x69 - s5*x67;
    const double x71 = wrist_1_m*x53 + x70;
    const double x72 = c4*x71 + forearm_m*(0.25*x6 + 0.25*x9 + c3*x21 - x14) - s4*x62;
    const double x73 = x24*x8;
    const double x74 = 0.25*x23 - 0.25*x73 + x26;
    const double x75 = c4*x62 + s4*x71;
    const double x76 = forearm_m*x74 - x75;
    const double x77 = c3*x76 - s3*x72;
    const double x78 = c3*x72 + s3*x76;
    const double x79 = ddq[4] + x51;
    const double x80 = c6*x38 - s6*x45;
    const double x81 = 0.033822*(-c6*x79 - dq[5]*x80 - s6*x64);
    const double x82 = -c6*x45 - s6*x38;
    const double x83 = x82*(dq[5] + x39);
    const double x84 = -0.016685526854599998*x83 + 0.0171364731454*(c6*x64 + dq[5]*x82 - s6*x79);
    const double x85 = -0.21942*x79 + c6*x81 + s6*x84;
    const double x86 = 0.21942*x52 + wrist_2_y*x70 + x85;
    const double x87 = x30*x34;
    const double x88 = 0.21942*x39*x45 + 0.111172755531*x64 - 0.111172755531*x65 + c6*x84 - s6*x81
        - wrist_3_z*x66;
    const double x89 = x80*x82;
    const double x90 = 0.016685526854599998*x89 + 0.0171364731454*(c5*x41 + ddq[5] - x42 - x43);
    const double x91 = 0.111172755531*x44 - 0.108247244469*x46 + wrist_3_z*x68 + x90;
    const double x92 = 0.111172755531*x33 - 0.108247244469*x87 + c5*x88 - s5*x91 - wrist_2_y*x61;
    const double x93 = 0.004095*x32 + c4*x92 - s4*x86;
    const double x94 = -0.25*x24*x5 - 0.25*x31 - x48;
    const double x95 = c5*x67 + s5*x69 - wrist_1_m*x49;
    const double x96 = 0.049443313556*x31 + 0.045348313556*x24*x5 - 0.25*forearm_m*x94 - c4*x86
        - s4*x92 - wrist_1_z*x95;
    const double x97 = s2*x10;
    const double x98 = x30*x37;
    const double x99 = 0.111172755531*x41 + 0.108247244469*x98 + c5*x91 + s5*x88;
    const double x100 = 0.049443313556*x23 - 0.045348313556*x73 + 0.25*forearm_m*x74 - wrist_1_z*x75
        + x99;
    out[0] = 0.00666*ddq[0] - c2*(-0.28*upper_arm_m*(-0.28*x20 - 0.28*x97 - x47) + 0.22689067591*x20
        + 0.21178327591*x97 + c3*x96 - elbow_y*x78 - elbow_z*(forearm_m*x94 + x95) - s3*x93)
        + s2*(0.0151074*x12 + c3*x93 + elbow_y*x77 + s3*x96)
        - shoulder_lift_y*(-c2*(upper_arm_m*(0.28*dq[1]*dq[1] + 0.28*x17 + c2*ddq[0]*shoulder_lift_y
        - x15) + x78) - s2*(x4 + x77));
    out[1] = 0.28*x4 + 0.22689067591*ddq[1] + 0.21178327591*x1 + elbow_z*x77 + x100;
    out[2] = x100;
    out[3] = x99;
    out[4] = -x85;
    out[5] = x90;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 2362 (add 952, mul 1400, div 0, calls 10)
 */
void ur5_inverse_dynamics_derivatives(const double q[UR5_NQ], const double dq[UR5_NQ],
                                      const double ddq[UR5_NQ], const double p[UR5_NP],
                                      double out[UR5_NQ*2*UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x4 = dq[1] + dq[2];
    const double x5 = x4*x4;
    const double x6 = c3*c2;
    const double x7 = dq[0]*x6;
    const double x8 = -dq[0]*s3*s2 + x7;
    const double x9 = -x8;
    const double x10 = x9*x9;
    const double x11 = elbow_z*s2;
    const double x12 = dq[0]*dq[0];
    const double x13 = c2*x12;
    const double x14 = x11*x13;
    const double x15 = -9.81*c2 + shoulder_lift_y*x0;
    const double x16 = -elbow_y*x2 + elbow_y*x3 + x15;
    const double x17 = ddq[1]*elbow_z + x14 + x16;
    const double x18 = s3*x17;
    const double x19 = dq[1]*elbow_z;
    const double x20 = dq[0]*elbow_y;
    const double x21 = s2*x20 + x19;
    const double x22 = c2*ddq[0];
    const double x23 = -dq[0]*dq[1]*s2 + x22;
    const double x24 = -x23;
    const double x25 = -9.81*s2;
    const double x26 = c2*c2;
    const double x27 = x12*x26;
    const double x28 = elbow_z*x27 + shoulder_lift_y*x22 - x25;
    const double x29 = dq[1]*x21 - elbow_y*x24 + x28;
    const double x30 = -c3*x29 + x18;
    const double x31 = c3*x29 - x18;
    const double x32 = wrist_1_z*x10 + wrist_1_z*x5 + x31;
    const double x33 = c4*x32;
    const double x34 = ddq[1] + ddq[2];
    const double x35 = c3*s2;
    const double x36 = c2*s3;
    const double x37 = dq[0]*x35 + dq[0]*x36;
    const double x38 = wrist_1_z*x37;
    const double x39 = c3*x17 + s3*x29;
    const double x40 = wrist_1_z*x34 - x38*x9 + x39;
    const double x41 = s4*x40;
    const double x42 = x33 - x41;
    const double x43 = c4*x37;
    const double x44 = s4*x9;
    const double x45 = x43 - x44;
    const double x46 = s4*x37;
    const double x47 = c4*x9;
    const double x48 = x46 + x47;
    const double x49 = -x48;
    const double x50 = x49*x49;
    const double x51 = dq[2]*x37 + s3*x3;
    const double x52 = c3*x24 + x51;
    const double x53 = shoulder_lift_y*x12;
    const double x54 = s2*x21;
    const double x55 = dq[0]*x54 + elbow_y*x27 + elbow_z*x24 + x53;
    const double x56 = wrist_1_z*x52 + x38*x4 + x55;
    const double x57 = -wrist_2_y*x45*x45 - wrist_2_y*x50 - x56;
    const double x58 = s3*x24;
    const double x59 = c3*x3 - dq[2]*x9 - x58;
    const double x60 = c4*x52 + s4*x59;
    const double x61 = dq[3]*x45 + x60;
    const double x62 = -x61;
    const double x63 = dq[3] + x4;
    const double x64 = wrist_2_y*x45;
    const double x65 = wrist_2_y*x62 + x42 + x63*x64;
    const double x66 = c5*x57 - s5*x65;
    const double x67 = wrist_2_m*x66;
    const double x68 = ddq[3] + x34;
    const double x69 = c5*x63;
    const double x70 = s5*x45;
    const double x71 = x69 - x70;
    const double x72 = c4*x59 + dq[3]*x49 - s4*x52;
    const double x73 = c5*x72 + dq[4]*x71 + s5*x68;
    const double x74 = dq[4] + x48;
    const double x75 = x71*x74;
    const double x76 = wrist_3_z*x75 + x66;
    const double x77 = wrist_3_m*(-wrist_3_z*x73 + x76);
    const double x78 = x67 + x77;
    const double x79 = c5*x65 + s5*x57;
    const double x80 = s5*x63;
    const double x81 = c5*x45;
    const double x82 = x80 + x81;
    const double x83 = wrist_2_y*x49;
    const double x84 = c4*x40 + s4*x32;
    const double x85 = -x63*x83 + x84;
    const double x86 = wrist_2_y*x72 + x85;
    const double x87 = -wrist_3_z*x71*x71 - wrist_3_z*x82*x82 + x86;
    const double x88 = dq[4]*x82;
    const double x89 = s5*x72;
    const double x90 = c5*x68 - x88 - x89;
    const double x91 = wrist_3_z*x82;
    const double x92 = wrist_3_z*x90 + x74*x91 + x79;
    const double x93 = c6*x92 - s6*x87;
    const double x94 = c6*wrist_3_m;
    const double x95 = x93*x94;
    const double x96 = -c6*x87 - s6*x92;
    const double x97 = s6*wrist_3_m;
    const double x98 = x95 - x96*x97;
    const double x99 = wrist_2_m*x79 + x98;
    const double x100 = c5*x99 - s5*x78;
    const double x101 = wrist_1_m*x42 + x100;
    const double x102 = -wrist_1_m*x84;
    const double x103 = x93*x97;
    const double x104 = -wrist_2_m*x86 + x103 + x94*x96;
    const double x105 = x102 + x104;
    const double x106 = c4*x101 - s4*x105;
    const double x107 = forearm_m*(0.25*x10 + 0.25*x5 - x30) + x106;
    const double x108 = -0.25*x9;
    const double x109 = c4*x105 + s4*x101;
    const double x110 = forearm_m*(0.25*x34 + x108*x37 + x39) - x109;
    const double x111 = c3*x110 - s3*x107;
    const double x112 = 0.111172755531*x49;
    const double x113 = 0.21942*x49;
    const double x114 = dq[5] + x71;
    const double x115 = -c6*x74 - s6*x82;
    const double x116 = 0.0171364731454*x115;
    const double x117 = 0.033822*x115;
    const double x118 = ddq[4] + x61;
    const double x119 = c6*x73 + dq[5]*x115 - s6*x118;
    const double x120 = 0.0171364731454*x119 + x114*x116 - x114*x117;
    const double x121 = c6*x120;
    const double x122 = c6*x82 - s6*x74;
    const double x123 = c6*x118 + s6*x73;
    const double x124 = 0.033822*(-dq[5]*x122 - x123);
    const double x125 = s6*x124;
    const double x126 = 0.21942*x71;
    const double x127 = 0.111172755531*x75 - x126*x74;
    const double x128 = 0.111172755531*x73 - wrist_3_z*x77 + x121 - x125 - x127;
    const double x129 = 0.111172755531*x82;
    const double x130 = 0.21942*x82;
    const double x131 = c5*x68 - x89;
    const double x132 = 0.111172755531*x90 + 0.0171364731454*(ddq[5] + x131 - x88) + wrist_3_z*x98
        - x116*x122 + x117*x122 + x129*x74 - x130*x74;
    const double x133 = c5*x128 - s5*x132;
    const double x134 = 0.111172755531*x72 - wrist_2_y*x104 + x112*x63 - x113*x63 + x133;
    const double x135 = c6*x124 + s6*x120;
    const double x136 = -0.21942*x118 + 0.21942*x62 + wrist_2_y*x100 + x135;
    const double x137 = c4*x134 - s4*x136;
    const double x138 = 0.004095*x59 + x137;
    const double x139 = c5*x78 + s5*x99;
    const double x140 = -wrist_1_m*x56 + x139;
    const double x141 = 0.004095*x37;
    const double x142 = -0.25*x37*x4 - 0.25*x52 - x55;
    const double x143 = c4*x136 + s4*x134;
    const double x144 = -0.25*forearm_m*x142 + 0.049443313556*x37*x4 + 0.049443313556*x52
        - wrist_1_z*x140 - x141*x4 - x143;
    const double x145 = c3*x138 + s3*x144;
    const double x146 = c3*x107 + s3*x110;
    const double x147 = s2*x1;
    const double x148 = -0.28*upper_arm_m;
    const double x149 = c3*x144 - s3*x138;
    const double x150 = c3*x23 - x51;
    const double x151 = c4*x8 - x46;
    const double x152 = dq[3]*x151;
    const double x153 = c3*x3 + dq[2]*x8;
    const double x154 = s3*x23 + x153;
    const double x155 = c4*x154 + s4*x150 + x152;
    const double x156 = -x155;
    const double x157 = 2.0*x43 - 2.0*x44;
    const double x158 = wrist_2_y*x151;
    const double x159 = -2.0*x46 - 2.0*x47;
    const double x160 = s4*x8 + x43;
    const double x161 = -x160;
    const double x162 = wrist_2_y*x161;
    const double x163 = x157*x158 + x159*x162;
    const double x164 = elbow_z*x3;
    const double x165 = c2*dq[0];
    const double x166 = x165*x21;
    const double x167 = wrist_1_z*x8;
    const double x168 = x167*x4;
    const double x169 = -c2*elbow_y*s2*x12 + wrist_1_z*x154 + x164 + x166 + x168;
    const double x170 = -x163 - x169;
    const double x171 = x158*x63;
    const double x172 = 2.0*x7;
    const double x173 = 2.0*dq[0]*s3*s2 - x172;
    const double x174 = -2.0*x14 - x16;
    const double x175 = s2*s2;
    const double x176 = x12*x175;
    const double x177 = elbow_y*x147 + elbow_y*x23 - elbow_z*x176 + x28;
    const double x178 = s3*x177;
    const double x179 = c3*x174 + x173*x38 - x178;
    const double x180 = x37*x37;
    const double x181 = wrist_1_z*x180;
    const double x182 = x167*x9;
    const double x183 = c3*x177 + s3*x174;
    const double x184 = -x181 - x182 + x183;
    const double x185 = c4*x179 - s4*x184;
    const double x186 = wrist_2_y*x156 + x171 + x185;
    const double x187 = s5*x186;
    const double x188 = dq[4]*s5;
    const double x189 = -x151*x188;
    const double x190 = dq[3]*x161;
    const double x191 = c4*x150 - s4*x154 + x190;
    const double x192 = c5*x191 + x189;
    const double x193 = s5*x151;
    const double x194 = wrist_3_z*x74;
    const double x195 = -wrist_3_z*x160*x71 + x193*x194;
    const double x196 = wrist_3_m*(c5*x170 - wrist_3_z*x192 - x187 - x195);
    const double x197 = wrist_2_m*(c5*x170 - x187) + x196;
    const double x198 = c5*x186 + s5*x170;
    const double x199 = -x162*x63;
    const double x200 = c4*x184 + s4*x179;
    const double x201 = wrist_2_y*x191 + x199 + x200;
    const double x202 = 2.0*x69 - 2.0*x70;
    const double x203 = wrist_3_z*x202;
    const double x204 = c5*x151;
    const double x205 = 2.0*x80 + 2.0*x81;
    const double x206 = wrist_3_z*x205;
    const double x207 = x193*x203 - x204*x206;
    const double x208 = x201 + x207;
    const double x209 = c5*dq[4];
    const double x210 = x151*x209;
    const double x211 = -s5*x191 - x210;
    const double x212 = x160*x91 + x194*x204;
    const double x213 = wrist_3_z*x211 + x198 + x212;
    const double x214 = c6*x213 - s6*x208;
    const double x215 = -c6*x208 - s6*x213;
    const double x216 = x214*x94 - x215*x97;
    const double x217 = wrist_2_m*x198 + x216;
    const double x218 = c5*x217 - s5*x197;
    const double x219 = s6*x160;
    const double x220 = c6*x204 - x219;
    const double x221 = dq[5]*x220;
    const double x222 = 0.033822*(-c6*x155 - s6*x192 - x221);
    const double x223 = c6*x160;
    const double x224 = -s6*x204 - x223;
    const double x225 = dq[5]*x224;
    const double x226 = x114*x224;
    const double x227 = -0.016685526854599998*x226 - x116*x193 + x117*x193;
    const double x228 = 0.0171364731454*(c6*x192 - s6*x155 + x225) + x227;
    const double x229 = -0.21942*x155 + c6*x222 + s6*x228;
    const double x230 = 0.21942*x156 + wrist_2_y*x218 + x229;
    const double x231 = 0.21942*x74;
    const double x232 = -0.108247244469*x160*x71 - 0.111172755531*s5*x151*x74 + x193*x231;
    const double x233 = 0.111172755531*x192 + c6*x228 - s6*x222 - wrist_3_z*x196 - x232;
    const double x234 = x122*x224;
    const double x235 = 0.016685526854599998*x234 - x116*x220 + x117*x220;
    const double x236 = 0.0171364731454*x211 + x235;
    const double x237 = 0.21942*x160;
    const double x238 = 0.111172755531*x151;
    const double x239 = c5*x74;
    const double x240 = x129*x160 - x204*x231 - x237*x82 + x238*x239;
    const double x241 = 0.111172755531*x211 + wrist_3_z*x216 + x236 + x240;
    const double x242 = -wrist_2_m*x201 + x214*x97 + x215*x94;
    const double x243 = 0.111172755531*x161;
    const double x244 = 0.21942*x161;
    const double x245 = x243*x63 - x244*x63;
    const double x246 = 0.111172755531*x191 + c5*x233 - s5*x241 - wrist_2_y*x242 + x245;
    const double x247 = 0.004095*x150 + c4*x246 - s4*x230;
    const double x248 = -0.25*x37;
    const double x249 = x173*x248;
    const double x250 = -wrist_1_m*x200 + x242;
    const double x251 = wrist_1_m*x185 + x218;
    const double x252 = c4*x251 + forearm_m*(c3*x174 - x178 - x249) - s4*x250;
    const double x253 = -0.25*x180 + x108*x8;
    const double x254 = x183 + x253;
    const double x255 = c4*x250 + s4*x251;
    const double x256 = forearm_m*x254 - x255;
    const double x257 = c3*x256 - s3*x252;
    const double x258 = c5*x197 + s5*x217 - wrist_1_m*x169;
    const double x259 = s2*x13;
    const double x260 = -0.25*x4*x8;
    const double x261 = -0.25*x154 + elbow_y*x259 - x164 - x166 + x260;
    const double x262 = 0.004095*x8;
    const double x263 = -0.049443313556*x4*x8 + x262*x4;
    const double x264 = -0.25*forearm_m*x261 + 0.049443313556*x154 - c4*x230 - s4*x246
        - wrist_1_z*x258 - x263;
    const double x265 = c3*x252 + s3*x256;
    const double x266 = -0.28*x27 - c2*ddq[0]*shoulder_lift_y + x25;
    const double x267 = upper_arm_m*(-0.28*x12*x175 - x266);
    const double x268 = x113*x151 - x238*x49 - x243*x45 + x244*x45;
    const double x269 = c5*x241 + s5*x233 + x268;
    const double x270 = 0.049443313556*x9;
    const double x271 = -0.045348313556*x180 + x262*x9 - x270*x8;
    const double x272 = 0.25*forearm_m*x254 - wrist_1_z*x255 + x269 + x271;
    const double x273 = wrist_1_z*x173*x37 - x39;
    const double x274 = -x181 - x182 - x30;
    const double x275 = c4*x274 + s4*x273;
    const double x276 = -x52;
    const double x277 = x153 - x58;
    const double x278 = c4*x276 - s4*x277 + x190;
    const double x279 = wrist_2_y*x278 + x199 + x275;
    const double x280 = x207 + x279;
    const double x281 = -s5*x278 - x210;
    const double x282 = wrist_1_z*x277 + x168;
    const double x283 = -x163 - x282;
    const double x284 = c4*x277 + s4*x276 + x152;
    const double x285 = -x284;
    const double x286 = c4*x273 - s4*x274;
    const double x287 = wrist_2_y*x285 + x171 + x286;
    const double x288 = c5*x287 + s5*x283;
    const double x289 = wrist_3_z*x281 + x212 + x288;
    const double x290 = c6*x289 - s6*x280;
    const double x291 = -c6*x280 - s6*x289;
    const double x292 = -wrist_2_m*x279 + x290*x97 + x291*x94;
    const double x293 = -wrist_1_m*x275 + x292;
    const double x294 = s5*x287;
    const double x295 = c5*x278 + x189;
    const double x296 = wrist_3_m*(c5*x283 - wrist_3_z*x295 - x195 - x294);
    const double x297 = wrist_2_m*(c5*x283 - x294) + x296;
    const double x298 = x290*x94 - x291*x97;
    const double x299 = wrist_2_m*x288 + x298;
    const double x300 = c5*x299 - s5*x297;
    const double x301 = wrist_1_m*x286 + x300;
    const double x302 = c4*x301 + forearm_m*(-x249 - x39) - s4*x293;
    const double x303 = x253 + x31;
    const double x304 = c4*x293 + s4*x301;
    const double x305 = forearm_m*x303 - x304;
    const double x306 = c3*x302 + s3*x305 + x111;
    const double x307 = c3*x305 - s3*x302 - x146;
    const double x308 = 0.033822*(-c6*x284 - s6*x295 - x221);
    const double x309 = 0.0171364731454*(c6*x295 - s6*x284 + x225) + x227;
    const double x310 = -0.21942*x284 + c6*x308 + s6*x309;
    const double x311 = 0.21942*x285 + wrist_2_y*x300 + x310;
    const double x312 = 0.111172755531*x295 + c6*x309 - s6*x308 - wrist_3_z*x296 - x232;
    const double x313 = 0.0171364731454*x281 + x235;
    const double x314 = 0.111172755531*x281 + wrist_3_z*x298 + x240 + x313;
    const double x315 = 0.111172755531*x278 + c5*x312 - s5*x314 - wrist_2_y*x292 + x245;
    const double x316 = 0.004095*x276 + c4*x315 - s4*x311;
    const double x317 = c5*x297 + s5*x299 - wrist_1_m*x282;
    const double x318 = -0.25*x277 + x260;
    const double x319 = -0.25*forearm_m*x318 + 0.049443313556*x277 - c4*x311 - s4*x315
        - wrist_1_z*x317 - x263;
    const double x320 = c5*x314 + s5*x312 + x268;
    const double x321 = 0.25*forearm_m*x303 - wrist_1_z*x304 + x271 + x320;
    const double x322 = -x45;
    const double x323 = dq[3]*x322 - x60;
    const double x324 = wrist_2_y*x322;
    const double x325 = x324*x63;
    const double x326 = c5*x49;
    const double x327 = s5*wrist_3_z*x202*x49 + wrist_2_y*x323 - x206*x326 - x325 + x33 - x41;
    const double x328 = -s5*x323 - x209*x49;
    const double x329 = -x157*x83 - x159*x324;
    const double x330 = -x72;
    const double x331 = wrist_2_y*x330 - x85;
    const double x332 = c5*x331 + s5*x329;
    const double x333 = wrist_3_z*x328 + x194*x326 + x332 + x45*x91;
    const double x334 = c6*x333 - s6*x327;
    const double x335 = -c6*x327 - s6*x333;
    const double x336 = -wrist_2_m*(wrist_2_y*x323 - x325 + x42) + x334*x97 + x335*x94;
    const double x337 = -wrist_1_m*x42 + x336;
    const double x338 = s5*x331;
    const double x339 = s5*x49;
    const double x340 = c5*x323 - x188*x49;
    const double x341 = wrist_3_m*(c5*x329 - wrist_3_z*x340 + wrist_3_z*x45*x71 - x194*x339 - x338);
    const double x342 = wrist_2_m*(c5*x329 - x338) + x341;
    const double x343 = x334*x94 - x335*x97;
    const double x344 = wrist_2_m*x332 + x343;
    const double x345 = c5*x344 - s5*x342;
    const double x346 = x102 + x345;
    const double x347 = c4*x346 - s4*x337 - x109;
    const double x348 = -c4*x337 - s4*x346 - x106;
    const double x349 = c3*x347 + s3*x348;
    const double x350 = c3*x348 - s3*x347;
    const double x351 = s6*x45;
    const double x352 = c6*x326 - x351;
    const double x353 = 0.033822*(-c6*x72 - dq[5]*x352 - s6*x340);
    const double x354 = c6*x45;
    const double x355 = -s6*x326 - x354;
    const double x356 = x114*x355;
    const double x357 = -0.016685526854599998*x356 + 0.0171364731454*(c6*x340 + dq[5]*x355 - s6*x72)
        - x116*x339 + x117*x339;
    const double x358 = -0.21942*x72 + c6*x353 + s6*x357;
    const double x359 = 0.21942*x330 + wrist_2_y*x345 + x358;
    const double x360 = 0.111172755531*x322;
    const double x361 = 0.21942*x322;
    const double x362 = s5*x74;
    const double x363 = 0.108247244469*x45*x71 + 0.111172755531*s5*x49*x74 + 0.111172755531*x340
        + c6*x357 - s6*x353 - wrist_3_z*x341 - x113*x362;
    const double x364 = 0.21942*x45;
    const double x365 = x122*x355;
    const double x366 = 0.016685526854599998*x365 + 0.0171364731454*x328 - x116*x352 + x117*x352;
    const double x367 = 0.111172755531*x328 + wrist_3_z*x343 + x112*x239 - x113*x239 + x129*x45
        - x364*x82 + x366;
    const double x368 = 0.111172755531*x323 + c5*x363 - s5*x367 - wrist_2_y*x336 + x360*x63
        - x361*x63;
    const double x369 = c4*x368 - s4*x359 - x143;
    const double x370 = c5*x342 + s5*x344;
    const double x371 = -c4*x359 - s4*x368 - wrist_1_z*x370 - x137;
    const double x372 = 0.108247244469*x50 + c5*x367 + s5*x363 - x360*x45 + x361*x45;
    const double x373 = wrist_1_z*x348 + x372;
    const double x374 = -x82;
    const double x375 = wrist_3_z*x374;
    const double x376 = -wrist_3_z*x205*x71 - x202*x375;
    const double x377 = -x73;
    const double x378 = wrist_3_z*x377 + x76;
    const double x379 = c6*x378 - s6*x376;
    const double x380 = -c6*x376 - s6*x378;
    const double x381 = x379*x97 + x380*x94;
    const double x382 = dq[4]*x374 + x131;
    const double x383 = wrist_3_m*(wrist_3_z*x374*x74 - wrist_3_z*x382 - x79);
    const double x384 = -wrist_2_m*x79 + x383;
    const double x385 = x379*x94 - x380*x97;
    const double x386 = x385 + x67;
    const double x387 = c5*x386 - s5*x384 - x139;
    const double x388 = c4*x387 - s4*x381;
    const double x389 = -c4*x381 - s4*x387;
    const double x390 = c3*x388 + s3*x389;
    const double x391 = c3*x389 - s3*x388;
    const double x392 = c6*x71;
    const double x393 = 0.033822*(-dq[5]*x392 - s6*x382);
    const double x394 = s6*x71;
    const double x395 = x114*x394;
    const double x396 = 0.0171364731454*x374;
    const double x397 = dq[5]*s6;
    const double x398 = 0.016685526854599998*x395 + 0.0171364731454*(c6*x382 - x397*x71) + x115*x396
        - x117*x374;
    const double x399 = c6*x393 + s6*x398;
    const double x400 = wrist_2_y*x387 + x399;
    const double x401 = 0.111172755531*x374;
    const double x402 = 0.111172755531*x382 + 0.21942*x374*x74 + c6*x398 - s6*x393 - wrist_3_z*x383
        - x401*x74;
    const double x403 = x122*x394;
    const double x404 = -0.016685526854599998*x403 + 0.0171364731454*x377 - x116*x392 + x117*x392;
    const double x405 = 0.111172755531*x377 + wrist_3_z*x385 + x127 + x404;
    const double x406 = -c5*x132 + c5*x402 - s5*x128 - s5*x405 - wrist_2_y*x381;
    const double x407 = c4*x406 - s4*x400;
    const double x408 = c5*x384 + s5*x386 + x100;
    const double x409 = -c4*x400 - s4*x406 - wrist_1_z*x408;
    const double x410 = c5*x405 + s5*x402 + x133;
    const double x411 = wrist_1_z*x389 + x410;
    const double x412 = -x93;
    const double x413 = x412*x94 + x95;
    const double x414 = -x103 - x412*x97;
    const double x415 = c5*x414;
    const double x416 = c4*x415 - s4*x413;
    const double x417 = -c4*x413 - s4*x415;
    const double x418 = c3*x416 + s3*x417;
    const double x419 = c3*x417 - s3*x416;
    const double x420 = -0.033822*x119;
    const double x421 = -x122;
    const double x422 = x114*x421;
    const double x423 = -0.016685526854599998*x422 + 0.0171364731454*(dq[5]*x421 - x123);
    const double x424 = c6*x420 + s6*x423 + x121 - x125;
    const double x425 = wrist_2_y*x415 + x424;
    const double x426 = c6*x423 - s6*x420 - x135;
    const double x427 = x115*x115;
    const double x428 = 0.0171364731454*x427;
    const double x429 = x122*x421;
    const double x430 = 0.0171364731454*x429;
    const double x431 = 0.033822*x427 + 0.033822*x429 + wrist_3_z*x414 - x428 - x430;
    const double x432 = c5*x426 - s5*x431 - wrist_2_y*x413;
    const double x433 = c4*x432 - s4*x425;
    const double x434 = s5*x414;
    const double x435 = -c4*x425 - s4*x432 - wrist_1_z*x434;
    const double x436 = c5*x431 + s5*x426;
    const double x437 = wrist_1_z*x417 + x436;
    const double x438 = 2.0*dq[0];
    const double x439 = x26*x438;
    const double x440 = s3*s2;
    const double x441 = 2.0*c2*dq[0]*elbow_z*x440;
    const double x442 = s3*s2 - x6;
    const double x443 = x173*x442;
    const double x444 = elbow_z*x439;
    const double x445 = c3*x444 + wrist_1_z*x443 - x441;
    const double x446 = x35 + x36;
    const double x447 = wrist_1_z*x446;
    const double x448 = s3*x444 + x11*x172;
    const double x449 = -x38*x442 - x447*x9 + x448;
    const double x450 = c4*x449 + s4*x445;
    const double x451 = dq[1]*x35 + dq[1]*x36 + dq[2]*x446;
    const double x452 = c3*c2*dq[1] - dq[1]*x440 - dq[2]*x442;
    const double x453 = c4*x442 + s4*x446;
    const double x454 = -x453;
    const double x455 = c4*x452 + dq[3]*x454 - s4*x451;
    const double x456 = wrist_2_y*x454;
    const double x457 = wrist_2_y*x455 + x450 - x456*x63;
    const double x458 = c4*x446 - s4*x442;
    const double x459 = s5*wrist_3_z;
    const double x460 = c5*x458;
    const double x461 = x202*x458*x459 - x206*x460 + x457;
    const double x462 = -s5*x455 - x209*x458;
    const double x463 = wrist_2_y*x458;
    const double x464 = shoulder_lift_y*x438;
    const double x465 = 2.0*x20*x26 + s2*x19 + x175*x20 + x464 + x54;
    const double x466 = wrist_1_z*x451 + x4*x447 + x465;
    const double x467 = -x157*x463 - x159*x456 - x466;
    const double x468 = c4*x451 + dq[3]*x458 + s4*x452;
    const double x469 = -x468;
    const double x470 = c4*x445 - s4*x449;
    const double x471 = wrist_2_y*x469 + x463*x63 + x470;
    const double x472 = c5*x471 + s5*x467;
    const double x473 = wrist_3_z*x462 + x194*x460 + x453*x91 + x472;
    const double x474 = c6*x473 - s6*x461;
    const double x475 = -c6*x461 - s6*x473;
    const double x476 = -wrist_2_m*x457 + x474*x97 + x475*x94;
    const double x477 = -wrist_1_m*x450 + x476;
    const double x478 = s5*x471;
    const double x479 = x459*x74;
    const double x480 = c5*x455 - x188*x458;
    const double x481 = wrist_3_m*(c5*x467 + wrist_3_z*x453*x71 - wrist_3_z*x480 - x458*x479
        - x478);
    const double x482 = wrist_2_m*(c5*x467 - x478) + x481;
    const double x483 = x474*x94 - x475*x97;
    const double x484 = wrist_2_m*x472 + x483;
    const double x485 = c5*x484 - s5*x482;
    const double x486 = wrist_1_m*x470 + x485;
    const double x487 = c4*x486 + forearm_m*(0.25*x443 + 2.0*c3*dq[0]*elbow_z*x26 - x441) - s4*x477;
    const double x488 = x108*x446 + x248*x442 + x448;
    const double x489 = c4*x477 + s4*x486;
    const double x490 = forearm_m*x488 - x489;
    const double x491 = c3*x487 + s3*x490;
    const double x492 = 2.0*s2;
    const double x493 = x165*x492;
    const double x494 = s3*x487;
    const double x495 = 0.0151074*dq[1];
    const double x496 = c6*x460 - s6*x453;
    const double x497 = 0.033822*(-c6*x468 - dq[5]*x496 - s6*x480);
    const double x498 = -c6*x453 - s6*x460;
    const double x499 = x114*x498;
    const double x500 = s5*x458;
    const double x501 = -0.016685526854599998*x499 + 0.0171364731454*(c6*x480 + dq[5]*x498
        - s6*x468) - x116*x500 + x117*x500;
    const double x502 = -0.21942*x468 + c6*x497 + s6*x501;
    const double x503 = 0.21942*x469 + wrist_2_y*x485 + x502;
    const double x504 = x454*x63;
    const double x505 = s5*x231;
    const double x506 = 0.108247244469*x453*x71 + 0.111172755531*s5*x458*x74 + 0.111172755531*x480
        + c6*x501 - s6*x497 - wrist_3_z*x481 - x458*x505;
    const double x507 = x122*x498;
    const double x508 = 0.016685526854599998*x507 + 0.0171364731454*x462 - x116*x496 + x117*x496;
    const double x509 = 0.111172755531*x460*x74 + 0.111172755531*x462 + wrist_3_z*x483 + x129*x453
        - x130*x453 - x231*x460 + x508;
    const double x510 = -0.108247244469*x504 + 0.111172755531*x455 + c5*x506 - s5*x509
        - wrist_2_y*x476;
    const double x511 = 0.004095*x452 + c4*x510 - s4*x503;
    const double x512 = c3*x490 - x494;
    const double x513 = -0.25*x4*x446 - 0.25*x451 - x465;
    const double x514 = c5*x482 + s5*x484 - wrist_1_m*x466;
    const double x515 = -0.25*forearm_m*x513 + 0.045348313556*x4*x446 + 0.049443313556*x451
        - c4*x503 - s4*x510 - wrist_1_z*x514;
    const double x516 = 2.0*dq[1];
    const double x517 = 0.0151074*x165;
    const double x519 = -0.111172755531*x45*x454 + c5*x509 + s5*x506 - x112*x458 + x113*x458
        + x364*x454;
    const double x520 = 0.25*forearm_m*x488 + 0.004095*x446*x9 - 0.049443313556*x37*x442
        - wrist_1_z*x489 + x141*x442 - x270*x446 + x519;
    const double x521 = 2.0*x19;
    const double x522 = s3*x521;
    const double x523 = c4*x522;
    const double x524 = 2.0*dq[2] + x516;
    const double x525 = wrist_1_z*x524;
    const double x526 = c3*x521 + x525;
    const double x527 = s4*x526;
    const double x528 = x523 + x527;
    const double x529 = x158 - x83;
    const double x530 = c5*x203 + x205*x459;
    const double x531 = -wrist_2_y*x151 + x530 + x83;
    const double x532 = x523 + x527 - x531;
    const double x533 = x11*x438;
    const double x534 = 2.0*x38;
    const double x535 = -x533 - x534;
    const double x536 = c4*x526 - s4*x522;
    const double x537 = x162 + x64;
    const double x538 = x536 + x537;
    const double x539 = c5*x538 + s5*x535;
    const double x540 = -x188 - x193;
    const double x541 = wrist_3_z*x540 + x479;
    const double x542 = x539 + x541;
    const double x543 = c6*x542 - s6*x532;
    const double x544 = -c6*x532 - s6*x542;
    const double x545 = -wrist_2_m*(x528 + x529) + x543*x97 + x544*x94;
    const double x546 = -wrist_1_m*x528 + x545;
    const double x547 = c5*x535 - s5*x538;
    const double x548 = x204 + x209;
    const double x549 = wrist_3_z*x548;
    const double x550 = wrist_3_m*(wrist_3_z*x239 + x547 - x549);
    const double x551 = wrist_2_m*x547 + x550;
    const double x552 = x543*x94 - x544*x97;
    const double x553 = wrist_2_m*x539 + x552;
    const double x554 = c5*x553 - s5*x551;
    const double x555 = wrist_1_m*x536 + x554;
    const double x556 = c4*x546 + s4*x555;
    const double x557 = 2.0*dq[1]*elbow_z*forearm_m*s3 - x556;
    const double x558 = -0.25*x524;
    const double x559 = c4*x555 + forearm_m*(2.0*c3*dq[1]*elbow_z - x558) - s4*x546;
    const double x560 = c3*x557 - s3*x559;
    const double x561 = c3*x559 + s3*x557;
    const double x562 = c6*dq[5];
    const double x563 = s5*x562;
    const double x564 = 0.033822*(-s6*x548 - x223 - x563);
    const double x565 = s5*x397;
    const double x566 = s6*s5;
    const double x567 = x114*x566;
    const double x568 = 0.016685526854599998*x567 + c5*x116 - c5*x117;
    const double x569 = 0.0171364731454*(c6*x548 - x219 - x565) + x568;
    const double x570 = c6*x564 + s6*x569 - x237;
    const double x571 = x244 + x570;
    const double x572 = wrist_2_y*x554 + x571;
    const double x573 = 0.111172755531*x239 - 0.21942*c5*x74;
    const double x574 = -0.111172755531*x548 - c6*x569 + s6*x564 + x573;
    const double x575 = -wrist_3_z*x550 - x574;
    const double x576 = x122*x566;
    const double x577 = c6*s5;
    const double x578 = -0.016685526854599998*x576 - x116*x577 + x117*x577;
    const double x579 = 0.0171364731454*x540 + x578;
    const double x580 = 0.111172755531*x362 - x505;
    const double x581 = 0.111172755531*x540 + x579 + x580;
    const double x582 = wrist_3_z*x552 + x581;
    const double x583 = x112 - x113 + x238;
    const double x584 = c5*x575 - s5*x582 - wrist_2_y*x545 + x583;
    const double x585 = c4*x584 - s4*x572 + x262;
    const double x586 = c5*x551 + s5*x553 + wrist_1_m*x535;
    const double x587 = 2.0*x248;
    const double x588 = -x533 + x587;
    const double x589 = -0.098886627112*x37 + x141;
    const double x590 = -0.25*forearm_m*x588 - c4*x572 - s4*x584 - wrist_1_z*x586 - x589;
    const double x591 = c5*x582 + s5*x575;
    const double x592 = 0.25*forearm_m*x522 - wrist_1_z*x556 + x591;
    const double x593 = -x570;
    const double x594 = s4*x525;
    const double x595 = c4*x525;
    const double x596 = x537 + x595;
    const double x597 = c5*x596 - s5*x534;
    const double x598 = x541 + x597;
    const double x599 = s4*wrist_1_z*x524 - x531;
    const double x600 = c6*x598 - s6*x599;
    const double x601 = -c6*x599 - s6*x598;
    const double x602 = -wrist_2_m*(x529 + x594) + x600*x97 + x601*x94;
    const double x603 = -wrist_1_m*x594 + x602;
    const double x604 = c5*x534 + s5*x596;
    const double x605 = -c5*wrist_3_z*x74;
    const double x606 = wrist_3_m*(-x549 - x604 - x605);
    const double x607 = -wrist_2_m*x604 + x606;
    const double x608 = x600*x94 - x601*x97;
    const double x609 = wrist_2_m*x597 + x608;
    const double x610 = c5*x609 - s5*x607;
    const double x611 = wrist_1_m*x595 + x610;
    const double x612 = -c4*x603 - s4*x611;
    const double x613 = c4*x611 - forearm_m*x558 - s4*x603;
    const double x614 = c3*x613 + s3*x612;
    const double x615 = c3*x612 - s3*x613;
    const double x616 = wrist_2_y*x610 + x571;
    const double x617 = -wrist_3_z*x606 - x574;
    const double x618 = wrist_3_z*x608 + x581;
    const double x619 = c5*x617 - s5*x618 - wrist_2_y*x602 + x583;
    const double x620 = c4*x619 - s4*x616 + x262;
    const double x621 = c5*x607 + s5*x609 - wrist_1_m*x534;
    const double x622 = 0.125*forearm_m*x37 - c4*x616 - s4*x619 - wrist_1_z*x621 - x589;
    const double x623 = c5*x618 + s5*x617;
    const double x624 = wrist_1_z*x612 + x623;
    const double x625 = -x530;
    const double x626 = -x188 - x339;
    const double x627 = x324 + x64;
    const double x628 = c5*x627;
    const double x629 = wrist_3_z*x626 + x479 + x628;
    const double x630 = c6*x629 - s6*x625;
    const double x631 = -c6*x625 - s6*x629;
    const double x632 = x630*x97 + x631*x94;
    const double x633 = s5*x627;
    const double x634 = x209 + x326;
    const double x635 = -wrist_3_z*x634 - x605 - x633;
    const double x636 = -wrist_2_m*x633 + wrist_3_m*x635;
    const double x637 = x630*x94 - x631*x97;
    const double x638 = wrist_2_m*x628 + x637;
    const double x639 = c5*x638 - s5*x636;
    const double x640 = c4*x639 - s4*x632;
    const double x641 = -c4*x632 - s4*x639;
    const double x642 = c3*x640 + s3*x641;
    const double x643 = c3*x641 - s3*x640;
    const double x644 = 0.033822*(-s6*x634 - x354 - x563);
    const double x645 = 0.0171364731454*(c6*x634 - x351 - x565) + x568;
    const double x646 = c6*x644 + s6*x645 - x364;
    const double x647 = wrist_2_y*x639 + x361 + x646;
    const double x648 = 0.111172755531*x634 + c6*x645 - s6*x644 - wrist_3_m*wrist_3_z*x635 - x573;
    const double x649 = 0.0171364731454*x626 + x578;
    const double x650 = 0.111172755531*x626 + wrist_3_z*x637 + x580 + x649;
    const double x651 = 0.222345511062*x49 + c5*x648 - s5*x650 - wrist_2_y*x632 - x113;
    const double x652 = c4*x651 - s4*x647;
    const double x653 = c5*x636 + s5*x638;
    const double x654 = -c4*x647 - s4*x651 - wrist_1_z*x653;
    const double x655 = c5*x650 + s5*x648;
    const double x656 = wrist_1_z*x641 + x655;
    const double x657 = wrist_3_m*(x375 + x91);
    const double x658 = c6*c6*x657 + s6*s6*x657;
    const double x659 = c5*x658;
    const double x660 = c4*x659;
    const double x661 = s4*x659;
    const double x662 = c3*x660 - s3*x661;
    const double x663 = -c3*x661 - s3*x660;
    const double x664 = 0.033822*(-x394 + x397);
    const double x665 = c6*x114;
    const double x666 = 0.016685526854599998*x665 + 0.0171364731454*(c6*x71 - x562);
    const double x667 = c6*x664 + s6*x666;
    const double x668 = wrist_2_y*x659 + x667;
    const double x669 = c6*x666 - s6*x664 + x126;
    const double x670 = c6*x122;
    const double x671 = -0.016685526854599998*x670 + s6*x116 - s6*x117 + x396;
    const double x672 = wrist_3_z*x658 + x129 - x130 + x401 + x671;
    const double x673 = c5*x669 - s5*x672;
    const double x674 = c4*x673 - s4*x668;
    const double x675 = s5*x658;
    const double x676 = -c4*x668 - s4*x673 - wrist_1_z*x675;
    const double x677 = c5*x672 + s5*x669;
    const double x678 = -wrist_1_z*x661 + x677;
    const double x679 = 0.033822*x421;
    const double x680 = 2.0*x116 - x117;
    const double x681 = c6*x679 + s6*x680;
    const double x682 = c6*x680 - s6*x679;
    const double x683 = c5*x682;
    const double x684 = -c4*x681 - s4*x683;
    const double x685 = c4*x683 - s4*x681;
    const double x686 = s5*x682;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = c2*(0.0151074*x3 + elbow_y*x111 + x145) - c2*(0.21178327591*x2 + 0.22689067591*x3
        + c3*x264 - elbow_y*x265 - elbow_z*(forearm_m*x261 + x258) - s3*x247 + x148*(-0.28*x2
        - 0.28*x3)) + s2*(0.0151074*x23 + c3*x247 + elbow_y*x257 + s3*x264) + s2*(0.21178327591*x147
        + 0.22689067591*x24 - elbow_y*x146 - elbow_z*(forearm_m*x142 + x140) + x148*(-0.28*x147
        - 0.28*x24 - x53) + x149) - shoulder_lift_y*(-c2*(upper_arm_m*(-0.56*c2*s2*x12 - x15)
        + x265) - c2*(upper_arm_m*(0.28*ddq[1] + 0.28*x259 + x15) + x111) - s2*(x257 + x267)
        + s2*(upper_arm_m*(0.28*dq[1]*dq[1] - x266) + x146));
    out[7] = -0.21178327591*x176 + 0.21178327591*x27 + 0.28*x267 + elbow_z*x257 + x272;
    out[8] = x272;
    out[9] = x269;
    out[10] = -x229;
    out[11] = x236;
    out[12] = -c2*(c3*x319 - elbow_y*x306 - elbow_z*(forearm_m*x318 + x317) - s3*x316 - x145)
        + s2*(c3*x316 + elbow_y*x307 + s3*x319 + x149) - shoulder_lift_y*(-c2*x306 - s2*x307);
    out[13] = elbow_z*x307 + x321;
    out[14] = x321;
    out[15] = x320;
    out[16] = -x310;
    out[17] = x313;
    out[18] = -c2*(c3*x371 - elbow_y*x349 - elbow_z*x370 - s3*x369) + s2*(c3*x369 + elbow_y*x350
        + s3*x371) - shoulder_lift_y*(-c2*x349 - s2*x350);
    out[19] = elbow_z*x350 + x373;
    out[20] = x373;
    out[21] = x372;
    out[22] = -x358;
    out[23] = x366;
    out[24] = -c2*(c3*x409 - elbow_y*x390 - elbow_z*x408 - s3*x407) + s2*(c3*x407 + elbow_y*x391
        + s3*x409) - shoulder_lift_y*(-c2*x390 - s2*x391);
    out[25] = elbow_z*x391 + x411;
    out[26] = x411;
    out[27] = x410;
    out[28] = -x399;
    out[29] = x404;
    out[30] = -c2*(c3*x435 - elbow_y*x418 - elbow_z*x434 - s3*x433) + s2*(c3*x433 + elbow_y*x419
        + s3*x435) - shoulder_lift_y*(-c2*x418 - s2*x419);
    out[31] = elbow_z*x419 + x437;
    out[32] = x437;
    out[33] = x436;
    out[34] = -x424;
    out[35] = 0.033822*x122*x421 + 0.033822*x427 - x428 - x430;
    out[36] = -c2*(0.45378135182*dq[1]*s2 - 0.28*upper_arm_m*(-0.28*s2*x516 - x464) + c3*x515
        - elbow_y*x491 - elbow_z*(forearm_m*x513 + x514) - s3*x511 - s2*x495) + s2*(c3*x511
        + c2*x495 + elbow_y*x512 + s3*x515) - shoulder_lift_y*(-c2*(-x148*x439 + x491) - s2*(c3*x490
        - x148*x493 - x494));
    out[37] = 0.45378135182*s2*x165 + 0.07840000000000001*upper_arm_m*x493 + elbow_z*x512
        - x492*x517 + x520;
    out[38] = x520;
    out[39] = x519;
    out[40] = -x502;
    out[41] = x508;
    out[42] = -c2*(0.43867395182*dq[0]*s2 + 0.15680000000000002*dq[0]*s2*upper_arm_m + c3*x590
        - elbow_y*x561 - elbow_z*(forearm_m*x588 + x586) - s3*x585) + s2*(c3*x585 + elbow_y*x560
        + s3*x590 + x517) - shoulder_lift_y*(-c2*(-x148*x516 + x561) - s2*x560);
    out[43] = elbow_z*x560 + x592;
    out[44] = x592;
    out[45] = x591;
    out[46] = x593;
    out[47] = x579;
    out[48] = -c2*(c3*x622 - elbow_y*x614 - elbow_z*(forearm_m*x587 + x621) - s3*x620) + s2*(c3*x620
        + elbow_y*x615 + s3*x622) - shoulder_lift_y*(-c2*x614 - s2*x615);
    out[49] = elbow_z*x615 + x624;
    out[50] = x624;
    out[51] = x623;
    out[52] = x593;
    out[53] = x579;
    out[54] = -c2*(c3*x654 - elbow_y*x642 - elbow_z*x653 - s3*x652) + s2*(c3*x652 + elbow_y*x643
        + s3*x654) - shoulder_lift_y*(-c2*x642 - s2*x643);
    out[55] = elbow_z*x643 + x656;
    out[56] = x656;
    out[57] = x655;
    out[58] = -x646;
    out[59] = x649;
    out[60] = -c2*(c3*x676 - elbow_y*x662 - elbow_z*x675 - s3*x674) + s2*(c3*x674 + elbow_y*x663
        + s3*x676) - shoulder_lift_y*(-c2*x662 - s2*x663);
    out[61] = elbow_z*x663 + x678;
    out[62] = x678;
    out[63] = x677;
    out[64] = -x667;
    out[65] = x671;
    out[66] = -c2*(c3*x684 - s3*x685) + s2*(c3*x685 + s3*x684);
    out[67] = x686;
    out[68] = x686;
    out[69] = x686;
    out[70] = -x681;
    out[71] = 0.0;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 230 (add 79, mul 141, div 0, calls 10)
 */
void ur5_kinetic_energy(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                        double out[1])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x11 = shoulder_lift_y*x4;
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
    const double x27 = elbow_z*x6;
    const double x28 = elbow_y*x6 + shoulder_lift_y*x6;
    const double x29 = dq[1]*elbow_z + elbow_y*x4 + x11;
    const double x30 = c3*x28 - s3*x29;
    const double x31 = c3*x29 + s3*x28;
    const double x32 = s6*x20;
    const double x33 = c6*x23;
    const double x34 = c6*x20;
    const double x35 = s6*x23;
    const double x36 = -wrist_1_z*x10 + x27;
    const double x37 = wrist_1_z*x2 + x31;
    const double x38 = c4*x30 - s4*x37;
    const double x39 = c4*x37 + s4*x30;
    const double x40 = wrist_2_y*x14 + x39;
    const double x41 = wrist_2_y*x18 + x38;
    const double x42 = c5*x41 + s5*x36;
    const double x43 = s5*x41;
    const double x44 = wrist_3_z*x26 + x42;
    out[0] = 0.00333*x0 + 0.0075537*s2*s2*x0 + 0.113445337955*dq[1]*dq[1] + 0.113445337955*x1
        + 0.5*forearm_m*(x30*x30 + (0.25*dq[1] + 0.25*dq[2] + x31)*(0.25*dq[1] + 0.25*dq[2] + x31)
        + (-0.25*s3*x4 + 0.25*x9 + x27)*(-0.25*s3*x4 + 0.25*x9 + x27)) + 0.5*upper_arm_m*(0.0784*x1
        + shoulder_lift_y*shoulder_lift_y*x1 + (0.28*dq[1] + x11)*(0.28*dq[1] + x11))
        + 0.5*wrist_1_m*(x36*x36 + x38*x38 + x39*x39) + 0.5*wrist_2_m*(x40*x40 + x42*x42 + (c5*x36
        - x43)*(c5*x36 - x43)) + 0.5*wrist_3_m*((-c6*x40 - s6*x44)*(-c6*x40 - s6*x44) + (c6*x44
        - s6*x40)*(c6*x44 - s6*x40) + (c5*x36 - wrist_3_z*x23 - x43)*(c5*x36 - wrist_3_z*x23 - x43))
        + 0.5*x10*(0.049443313556*dq[0]*s3*s2 - 0.049443313556*x9) + 0.5*x14*(0.111172755531*x12
        - 0.111172755531*x13) - 0.5*x18*x19 + 0.5*x2*(0.049443313556*dq[1] + 0.049443313556*dq[2])
        + 0.5*x20*(0.21942*dq[4] + x19) + 0.5*x23*(0.111172755531*x21 + 0.111172755531*x22)
        + 0.5*x26*(0.111172755531*x24 - 0.111172755531*x25) + 0.5*x3*(0.111172755531*dq[1]
        + 0.111172755531*dq[2] + 0.111172755531*dq[3]) + 0.5*x8*(0.004095*x5 + 0.004095*x7)
        + 0.5*(dq[5] + x26)*(0.0171364731454*dq[5] + 0.0171364731454*x24 - 0.0171364731454*x25)
        + 0.5*(-x32 + x33)*(-0.0171364731454*x32 + 0.0171364731454*x33) + 0.5*(-x34
        - x35)*(-0.033822*x34 - 0.033822*x35);
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 46 (add 15, mul 25, div 0, calls 6)
 */
void ur5_potential_energy(const double q[UR5_NQ], const double p[UR5_NP], double out[1])
{
    const double shoulder_pan_z = p[UR5_P_SHOULDER_PAN_Z];
    const double shoulder_m = p[UR5_P_SHOULDER_M];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = ((981.0/100.0))*shoulder_pan_z;
    const double x1 = -x0;
    const double x2 = c3*s2;
    const double x3 = c2*s3;
    const double x4 = -x2 - x3;
    const double x5 = -9.81*elbow_z*s2 + 9.81*wrist_1_z*x4 + x0;
    const double x6 = -x5;
    out[0] = 9.81*shoulder_m*shoulder_pan_z - forearm_m*(9.81*elbow_z*s2 + 2.4525*x2 + 2.4525*x3
        + x1) - upper_arm_m*(2.7468*s2 + x1) - wrist_1_m*x6 - wrist_2_m*x6
        - wrist_3_m*(-9.81*wrist_3_z*(c4*(-c3*c2 + s3*s2) - s4*x4) - x5);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_drive_constants(const double p[UR5_NP], double out[UR5_NQ*6])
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
 *   column's parameter]; column j is the parameter UR5_REG_* = j (the table above)
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x60, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1518 (add 587, mul 921, div 0, calls 10)
 */
void ur5_regressor(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                   const double p[UR5_NP], double out[UR5_NQ*UR5_NR])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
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
    const double x1 = 9.81*s2 + shoulder_lift_y*x0;
    const double x2 = ((981.0/100.0))*c2;
    const double x3 = -ddq[0]*s2*shoulder_lift_y + x2;
    const double x4 = -s2*x3;
    const double x5 = dq[0]*dq[0];
    const double x6 = shoulder_lift_y*x5;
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
    const double x23 = ddq[1]*elbow_z - elbow_y*x20 + elbow_y*x22 + elbow_z*x8 + shoulder_lift_y*x19
        - x2;
    const double x24 = dq[0]*s2;
    const double x25 = dq[1]*elbow_z + elbow_y*x24;
    const double x26 = dq[1]*x25 - elbow_y*x18 + elbow_z*x15 + x1;
    const double x27 = c3*x23 + s3*x26;
    const double x28 = c3*x27;
    const double x29 = c3*x26 - s3*x23;
    const double x30 = -s3*x29 + x28;
    const double x31 = elbow_y*x15 + elbow_z*x18 + x24*x25 + x6;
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
    const double x84 = wrist_1_z*x63 + wrist_1_z*x73 + x31;
    const double x85 = -x84;
    const double x86 = wrist_1_z*x85;
    const double x87 = wrist_1_z*x43 + wrist_1_z*x58 + x29;
    const double x88 = c4*x87;
    const double x89 = wrist_1_z*x40 - wrist_1_z*x53 + x27;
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
    const double x100 = wrist_1_z*x95;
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
    const double x117 = -c4*x84 - wrist_1_z*x116;
    const double x118 = -wrist_1_z*x110 + x93;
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
    const double x133 = -s4*x85 - wrist_1_z*x132;
    const double x134 = wrist_1_z*x127 - x88 + x90;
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
    const double x146 = -s4*x93 - wrist_1_z*x145 - x96;
    const double x147 = wrist_1_z*x140;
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
    const double x173 = wrist_2_y*x131 - wrist_2_y*x152 + x93;
    const double x174 = -x173;
    const double x175 = -wrist_2_y*x120 - wrist_2_y*x144 - x84;
    const double x176 = wrist_2_y*x114 + wrist_2_y*x163 + x91;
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
    const double x190 = -wrist_2_y*x185 - wrist_2_y*x186;
    const double x191 = s5*x177;
    const double x192 = c5*x181 + x191;
    const double x193 = s4*wrist_2_y*x174 - wrist_1_z*x192 - wrist_2_y*x183;
    const double x194 = wrist_1_z*x187;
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
    const double x214 = -s5*x174 - wrist_2_y*x202;
    const double x215 = wrist_2_y*x209 - x179 + x180;
    const double x216 = c4*x214 - s4*x215;
    const double x217 = c5*x208 + s5*x206;
    const double x218 = -c4*x215 - s4*x214 - wrist_1_z*x217;
    const double x219 = c5*x174;
    const double x220 = wrist_1_z*x211 + x219;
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
    const double x235 = c5*x173 - wrist_2_y*x223;
    const double x236 = wrist_2_y*x230 + x177;
    const double x237 = c4*x235 - s4*x236;
    const double x238 = c5*x225 + s5*x229;
    const double x239 = -c4*x236 - s4*x235 - wrist_1_z*x238;
    const double x240 = s5*x173;
    const double x241 = wrist_1_z*x232 + x240;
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
    const double x257 = c5*x256 - wrist_2_y*x245 - x191;
    const double x258 = c4*x257 - wrist_2_y*x252;
    const double x259 = c5*x248 + s5*x246;
    const double x260 = -s4*x257 - wrist_1_z*x259 - wrist_2_y*x250;
    const double x261 = s5*x256 + x178;
    const double x262 = wrist_1_z*x253 + x261;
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
    const double x305 = -wrist_3_z*x224 - wrist_3_z*x242 + x173;
    const double x306 = s6*x305;
    const double x307 = wrist_3_z*x197 + wrist_3_z*x286 + x177;
    const double x308 = c6*x307;
    const double x309 = -x306 + x308;
    const double x310 = s6*x309;
    const double x311 = c6*x305 + s6*x307;
    const double x312 = -x311;
    const double x313 = c6*x312 + x310;
    const double x314 = -wrist_3_z*x222 + wrist_3_z*x273 + x181;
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
    const double x328 = -wrist_2_y*x313 - wrist_3_z*x326 - wrist_3_z*x327;
    const double x329 = c4*x328 - wrist_2_y*x322;
    const double x330 = x326 + x327;
    const double x331 = -s4*x328 - wrist_1_z*x330 - wrist_2_y*x320;
    const double x332 = -wrist_3_z*x315 + wrist_3_z*x318;
    const double x333 = wrist_1_z*x323 + x332;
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
    const double x354 = wrist_2_y*x347 + x353;
    const double x355 = -s6*x352 - wrist_3_z*x345;
    const double x356 = wrist_3_z*x346 - x311;
    const double x357 = c5*x355 - s5*x356 - wrist_2_y*x342;
    const double x358 = c4*x357 - s4*x354;
    const double x359 = c5*x345 + s5*x346;
    const double x360 = -c4*x354 - s4*x357 - wrist_1_z*x359;
    const double x361 = c5*x356 + s5*x355;
    const double x362 = wrist_1_z*x349 + x361;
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
    const double x378 = wrist_2_y*x372 + x377;
    const double x379 = c6*x314 - wrist_3_z*x370;
    const double x380 = wrist_3_z*x371 + x306 - x308;
    const double x381 = c5*x379 - s5*x380 - wrist_2_y*x368;
    const double x382 = c4*x381 - s4*x378;
    const double x383 = c5*x370 + s5*x371;
    const double x384 = -c4*x378 - s4*x381 - wrist_1_z*x383;
    const double x385 = c5*x380 + s5*x379;
    const double x386 = wrist_1_z*x374 + x385;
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
    const double x403 = wrist_2_y*x397 + x402;
    const double x404 = s5*x395;
    const double x405 = c6*x311 - wrist_3_z*x394 - x310;
    const double x406 = c5*x405 - wrist_2_y*x391 - wrist_3_z*x404;
    const double x407 = c4*x406 - s4*x403;
    const double x408 = c5*x394 + x404;
    const double x409 = -c4*x403 - s4*x406 - wrist_1_z*x408;
    const double x410 = s5*x405 + wrist_3_z*x396;
    const double x411 = wrist_1_z*x399 + x410;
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
    out[60] = -shoulder_lift_y*(-c2*x1 - x4);
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = s2*x6 - shoulder_lift_y*(-s2*(-x10 - x12) - x9);
    out[67] = x1;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = c2*x6 - shoulder_lift_y*(-c2*(-x10 - x15) + s2*x13);
    out[73] = x3;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = c2*x1 - shoulder_lift_y*(-ddq[0]*x11 - ddq[0]*x14) + x4;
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
    out[120] = -c2*(-elbow_y*x34 - elbow_z*x32) + elbow_y*s2*x30 - shoulder_lift_y*(-c2*x34
        - s2*x30);
    out[121] = elbow_z*x30;
    out[122] = 0.0;
    out[123] = 0.0;
    out[124] = 0.0;
    out[125] = 0.0;
    out[126] = -c2*(-elbow_y*x46 - elbow_z*x52 - s3*x31) + s2*(c3*x31 + elbow_y*x45)
        - shoulder_lift_y*(-c2*x46 - s2*x45);
    out[127] = elbow_z*x45 + x29;
    out[128] = x29;
    out[129] = 0.0;
    out[130] = 0.0;
    out[131] = 0.0;
    out[132] = -c2*(c3*x32 - elbow_y*x62 - elbow_z*(-x38*x57 + x63)) + s2*(elbow_y*x61 + s3*x32)
        - shoulder_lift_y*(-c2*x62 - s2*x61);
    out[133] = elbow_z*x61 - x27;
    out[134] = -x27;
    out[135] = 0.0;
    out[136] = 0.0;
    out[137] = 0.0;
    out[138] = -c2*(c3*x69 - elbow_y*x67 - elbow_z*(x36*x37 + x70) - x33) + s2*(elbow_y*x68 + s3*x69
        + x28) - shoulder_lift_y*(-c2*x67 - s2*x68);
    out[139] = elbow_z*x68;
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
    out[180] = -c2*(-c3*x86 - elbow_y*x99 - elbow_z*x85) + s2*(elbow_y*x98 - s3*x86)
        - shoulder_lift_y*(-c2*x99 - s2*x98);
    out[181] = elbow_z*x98 + x100;
    out[182] = x100;
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = -c2*(c3*x117 - elbow_y*x111 - elbow_z*x116 + s3*x113) + s2*(-c3*x113 + elbow_y*x112
        + s3*x117) - shoulder_lift_y*(-c2*x111 - s2*x112);
    out[187] = elbow_z*x112 - x118;
    out[188] = -x118;
    out[189] = x94;
    out[190] = 0.0;
    out[191] = 0.0;
    out[192] = -c2*(c3*x133 - elbow_y*x128 - elbow_z*x132 - s3*x130) + s2*(c3*x130 + elbow_y*x129
        + s3*x133) - shoulder_lift_y*(-c2*x128 - s2*x129);
    out[193] = elbow_z*x129 + x134;
    out[194] = x134;
    out[195] = -x91;
    out[196] = 0.0;
    out[197] = 0.0;
    out[198] = -c2*(c3*x146 - elbow_y*x141 - elbow_z*x145 - s3*x143) + s2*(c3*x143 + elbow_y*x142
        + s3*x146) - shoulder_lift_y*(-c2*x141 - s2*x142);
    out[199] = elbow_z*x142 + x147;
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
    out[240] = -c2*(c3*x193 - elbow_y*x188 - elbow_z*x192 - s3*x190) + s2*(c3*x190 + elbow_y*x189
        + s3*x193) - shoulder_lift_y*(-c2*x188 - s2*x189);
    out[241] = elbow_z*x189 + x194;
    out[242] = x194;
    out[243] = 0.0;
    out[244] = 0.0;
    out[245] = 0.0;
    out[246] = -c2*(c3*x218 - elbow_y*x212 - elbow_z*x217 - s3*x216) + s2*(c3*x216 + elbow_y*x213
        + s3*x218) - shoulder_lift_y*(-c2*x212 - s2*x213);
    out[247] = elbow_z*x213 + x220;
    out[248] = x220;
    out[249] = x219;
    out[250] = x181;
    out[251] = 0.0;
    out[252] = -c2*(c3*x239 - elbow_y*x233 - elbow_z*x238 - s3*x237) + s2*(c3*x237 + elbow_y*x234
        + s3*x239) - shoulder_lift_y*(-c2*x233 - s2*x234);
    out[253] = elbow_z*x234 + x241;
    out[254] = x241;
    out[255] = x240;
    out[256] = -x177;
    out[257] = 0.0;
    out[258] = -c2*(c3*x260 - elbow_y*x254 - elbow_z*x259 - s3*x258) + s2*(c3*x258 + elbow_y*x255
        + s3*x260) - shoulder_lift_y*(-c2*x254 - s2*x255);
    out[259] = elbow_z*x255 + x262;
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
    out[300] = -c2*(c3*x331 - elbow_y*x324 - elbow_z*x330 - s3*x329) + s2*(c3*x329 + elbow_y*x325
        + s3*x331) - shoulder_lift_y*(-c2*x324 - s2*x325);
    out[301] = elbow_z*x325 + x333;
    out[302] = x333;
    out[303] = x332;
    out[304] = 0.0;
    out[305] = 0.0;
    out[306] = -c2*(c3*x360 - elbow_y*x350 - elbow_z*x359 - s3*x358) + s2*(c3*x358 + elbow_y*x351
        + s3*x360) - shoulder_lift_y*(-c2*x350 - s2*x351);
    out[307] = elbow_z*x351 + x362;
    out[308] = x362;
    out[309] = x361;
    out[310] = -x353;
    out[311] = x312;
    out[312] = -c2*(c3*x384 - elbow_y*x375 - elbow_z*x383 - s3*x382) + s2*(c3*x382 + elbow_y*x376
        + s3*x384) - shoulder_lift_y*(-c2*x375 - s2*x376);
    out[313] = elbow_z*x376 + x386;
    out[314] = x386;
    out[315] = x385;
    out[316] = -x377;
    out[317] = -x309;
    out[318] = -c2*(c3*x409 - elbow_y*x400 - elbow_z*x408 - s3*x407) + s2*(c3*x407 + elbow_y*x401
        + s3*x409) - shoulder_lift_y*(-c2*x400 - s2*x401);
    out[319] = elbow_z*x401 + x411;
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
 *   column j is the base parameter UR5_BASE_* = j (the table above)
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1069 (add 415, mul 644, div 0, calls 10)
 */
void ur5_base_regressor(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                        const double p[UR5_NP], double out[UR5_NQ*UR5_NB])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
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
    const double x1 = shoulder_lift_y*x0;
    const double x2 = c2*s2;
    const double x3 = x0*x2;
    const double x4 = c2*(ddq[1] - x3);
    const double x5 = dq[1]*dq[1];
    const double x6 = s2*s2*x0;
    const double x7 = c2*ddq[0];
    const double x8 = 9.81*s2 + shoulder_lift_y*x7;
    const double x9 = ddq[1] + x3;
    const double x10 = c2*c2*x0;
    const double x11 = ((981.0/100.0))*c2;
    const double x12 = ddq[0]*s2;
    const double x13 = shoulder_lift_y*x12;
    const double x14 = dq[0]*dq[1]*s2 - x7;
    const double x15 = c2*dq[0];
    const double x16 = dq[1]*x15;
    const double x17 = -x5;
    const double x18 = dq[0]*s2;
    const double x19 = dq[1]*elbow_z + elbow_y*x18;
    const double x20 = elbow_y*x10 + elbow_z*x14 + x1 + x18*x19;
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
    const double x38 = ddq[1]*elbow_z - elbow_y*x16 + elbow_y*x32 + elbow_z*x3 - x11 + x13;
    const double x39 = dq[1]*x19 - elbow_y*x14 + elbow_z*x10 + x8;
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
    const double x78 = wrist_1_z*x52 + wrist_1_z*x56 + x20;
    const double x79 = s4*x78;
    const double x80 = x67*x70;
    const double x81 = -x36;
    const double x82 = c4*x52 + dq[3]*x67 + s4*x81;
    const double x83 = x80 + x82;
    const double x84 = -c4*x78 - wrist_1_z*x83;
    const double x85 = wrist_1_z*x27 + wrist_1_z*x47 + x40;
    const double x86 = wrist_1_z*x24 - wrist_1_z*x42 + x53;
    const double x87 = c4*x86 + s4*x85;
    const double x88 = -wrist_1_z*x75 + x87;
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
    const double x104 = -s4*x100 - wrist_1_z*x103;
    const double x105 = c4*x85;
    const double x106 = s4*x86;
    const double x107 = wrist_1_z*x97 - x105 + x106;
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
    const double x150 = wrist_2_y*x102 - wrist_2_y*x113 + x87;
    const double x151 = -x150;
    const double x152 = -s5*x151 - wrist_2_y*x138;
    const double x153 = -wrist_2_y*x118 - wrist_2_y*x90 - x78;
    const double x154 = c5*x153;
    const double x155 = wrist_2_y*x80 - wrist_2_y*x82 + x108;
    const double x156 = s5*x155;
    const double x157 = wrist_2_y*x145 - x154 + x156;
    const double x158 = c4*x152 - s4*x157;
    const double x159 = c5*x144 + s5*x142;
    const double x160 = -c4*x157 - s4*x152 - wrist_1_z*x159;
    const double x161 = c5*x151;
    const double x162 = wrist_1_z*x147 + x161;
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
    const double x178 = c5*x150 - wrist_2_y*x166;
    const double x179 = c5*x155 + s5*x153;
    const double x180 = wrist_2_y*x173 + x179;
    const double x181 = c4*x178 - s4*x180;
    const double x182 = c5*x168 + s5*x172;
    const double x183 = -c4*x180 - s4*x178 - wrist_1_z*x182;
    const double x184 = s5*x150;
    const double x185 = wrist_1_z*x175 + x184;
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
    const double x240 = -wrist_3_z*x165 + wrist_3_z*x195 + x163;
    const double x241 = -x240;
    const double x242 = c6*x241;
    const double x243 = wrist_2_y*x235 + x242;
    const double x244 = -s6*x241 - wrist_3_z*x233;
    const double x245 = -wrist_3_z*x167 - wrist_3_z*x192 + x150;
    const double x246 = wrist_3_z*x133 - wrist_3_z*x137 + x179;
    const double x247 = c6*x245 + s6*x246;
    const double x248 = wrist_3_z*x234 - x247;
    const double x249 = c5*x244 - s5*x248 - wrist_2_y*x230;
    const double x250 = c4*x249 - s4*x243;
    const double x251 = c5*x233 + s5*x234;
    const double x252 = -c4*x243 - s4*x249 - wrist_1_z*x251;
    const double x253 = c5*x248 + s5*x244;
    const double x254 = wrist_1_z*x237 + x253;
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
    const double x270 = wrist_2_y*x264 + x269;
    const double x271 = c6*x240 - wrist_3_z*x262;
    const double x272 = c6*x246;
    const double x273 = s6*x245 + wrist_3_z*x263 - x272;
    const double x274 = c5*x271 - s5*x273 - wrist_2_y*x260;
    const double x275 = c4*x274 - s4*x270;
    const double x276 = c5*x262 + s5*x263;
    const double x277 = -c4*x270 - s4*x274 - wrist_1_z*x276;
    const double x278 = c5*x273 + s5*x271;
    const double x279 = wrist_1_z*x266 + x278;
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
    out[6] = s2*x1 - shoulder_lift_y*(-s2*(-x5 - x6) - x4);
    out[7] = x8;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = c2*x1 - shoulder_lift_y*(-c2*(-x10 - x5) + s2*x9);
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
    out[48] = -c2*(-elbow_y*x30 - elbow_z*x37 - s3*x20) + s2*(c3*x20 + elbow_y*x29)
        - shoulder_lift_y*(-c2*x30 - s2*x29);
    out[49] = elbow_z*x29 + x40;
    out[50] = x40;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = -c2*(c3*x41 - elbow_y*x51 - elbow_z*(-x22*x46 + x52)) + s2*(elbow_y*x50 + s3*x41)
        - shoulder_lift_y*(-c2*x51 - s2*x50);
    out[55] = elbow_z*x50 - x53;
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
    out[90] = -c2*(c3*x84 - elbow_y*x76 - elbow_z*x83 + s3*x79) + s2*(-c3*x79 + elbow_y*x77
        + s3*x84) - shoulder_lift_y*(-c2*x76 - s2*x77);
    out[91] = elbow_z*x77 - x88;
    out[92] = -x88;
    out[93] = -x87;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = -c2*(c3*x104 - elbow_y*x98 - elbow_z*x103 - s3*x101) + s2*(c3*x101 + elbow_y*x99
        + s3*x104) - shoulder_lift_y*(-c2*x98 - s2*x99);
    out[97] = elbow_z*x99 + x107;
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
    out[132] = -c2*(c3*x160 - elbow_y*x148 - elbow_z*x159 - s3*x158) + s2*(c3*x158 + elbow_y*x149
        + s3*x160) - shoulder_lift_y*(-c2*x148 - s2*x149);
    out[133] = elbow_z*x149 + x162;
    out[134] = x162;
    out[135] = x161;
    out[136] = x163;
    out[137] = 0.0;
    out[138] = -c2*(c3*x183 - elbow_y*x176 - elbow_z*x182 - s3*x181) + s2*(c3*x181 + elbow_y*x177
        + s3*x183) - shoulder_lift_y*(-c2*x176 - s2*x177);
    out[139] = elbow_z*x177 + x185;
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
    out[174] = -c2*(c3*x252 - elbow_y*x238 - elbow_z*x251 - s3*x250) + s2*(c3*x250 + elbow_y*x239
        + s3*x252) - shoulder_lift_y*(-c2*x238 - s2*x239);
    out[175] = elbow_z*x239 + x254;
    out[176] = x254;
    out[177] = x253;
    out[178] = -x242;
    out[179] = -x247;
    out[180] = -c2*(c3*x277 - elbow_y*x267 - elbow_z*x276 - s3*x275) + s2*(c3*x275 + elbow_y*x268
        + s3*x277) - shoulder_lift_y*(-c2*x267 - s2*x268);
    out[181] = elbow_z*x268 + x279;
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

void ur5_jacobian_det(const double q[UR5_NQ], const double p[UR5_NP], double out[1])
{
    static const int rows[UR5_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * UR5_NQ];
    double a[UR5_NTASK * UR5_NTASK];
    int i, j;
    ur5_jacobian(q, p, jac);
    for (j = 0; j < UR5_NTASK; ++j) {
        for (i = 0; i < UR5_NTASK; ++i) {
            a[i + UR5_NTASK * j] = jac[rows[i] + 6 * j];
        }
    }
    out[0] = robogen_lu_det(UR5_NTASK, a);
}

void ur5_manipulability(const double q[UR5_NQ], const double p[UR5_NP], double out[1])
{
    static const int rows[UR5_NTASK] = { 0, 1, 2, 3, 4, 5 };
    double jac[6 * UR5_NQ];
    double gram[UR5_NTASK * UR5_NTASK];
    double w = 1.0;
    int i;
    ur5_jacobian(q, p, jac);
    robogen_row_gram(UR5_NTASK, rows, UR5_NQ, jac, 0.0, gram);
    if (robogen_cholesky(UR5_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < UR5_NTASK; ++i) {
        w *= gram[i + UR5_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, tip to base
 * (14 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void ur5_forward_dynamics_unchecked(const double q[UR5_NQ], const double dq[UR5_NQ],
                                           const double tau[UR5_NQ], const double p[UR5_NP],
                                           double out[UR5_NQ], double pivots[UR5_NQ])
{
    const double shoulder_lift_y = p[UR5_P_SHOULDER_LIFT_Y];
    const double upper_arm_m = p[UR5_P_UPPER_ARM_M];
    const double elbow_y = p[UR5_P_ELBOW_Y];
    const double elbow_z = p[UR5_P_ELBOW_Z];
    const double forearm_m = p[UR5_P_FOREARM_M];
    const double wrist_1_z = p[UR5_P_WRIST_1_Z];
    const double wrist_1_m = p[UR5_P_WRIST_1_M];
    const double wrist_2_y = p[UR5_P_WRIST_2_Y];
    const double wrist_2_m = p[UR5_P_WRIST_2_M];
    const double wrist_3_z = p[UR5_P_WRIST_3_Z];
    const double wrist_3_m = p[UR5_P_WRIST_3_M];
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
    const double x0 = wrist_2_m + wrist_3_m;
    const double x1 = wrist_1_m + x0;
    const double x2 = forearm_m + x1;
    const double x3 = wrist_2_y*x0;
    const double x4 = elbow_y*x2;
    const double x5 = 2.0*elbow_y*x3;
    const double x6 = elbow_y*elbow_y;
    const double x7 = -0.016685526854599998*c6*s6;
    const double x8 = -x7;
    const double x9 = c5*x8;
    const double x10 = c4*x9;
    const double x11 = wrist_2_y*wrist_2_y*x0;
    const double x12 = s6*s6;
    const double x13 = c6*c6;
    const double x14 = 0.0171364731454*x12 + 0.033822*x13;
    const double x15 = 0.43884 + x11 + x14;
    const double x16 = s4*x9;
    const double x17 = s5*s5;
    const double x18 = 0.111172755531 + wrist_3_m*wrist_3_z*wrist_3_z;
    const double x19 = 0.0171364731454 + x18;
    const double x20 = c5*c5;
    const double x21 = 0.0171364731454*x13 + 0.033822*x12 + x18;
    const double x22 = 0.111172755531 + x11 + x17*x19 + x20*x21;
    const double x23 = 0.004095 + c4*(c4*x22 + x16) - s4*(-s4*x15 - x10);
    const double x24 = wrist_3_m*wrist_3_z;
    const double x25 = c4*x24;
    const double x26 = -c4*x15 + x16;
    const double x27 = -s4*x22 + x10;
    const double x28 = c4*x27 - s4*x26 + wrist_1_z*x25;
    const double x29 = s3*x28;
    const double x30 = c3*x28;
    const double x31 = s4*x24;
    const double x32 = wrist_1_z*x31;
    const double x33 = 0.049443313556 - 2.0*x32 + 0.0625*forearm_m + wrist_1_z*wrist_1_z*x1;
    const double x34 = -c4*x26 - s4*x27 + x33;
    const double x35 = c3*x25;
    const double x36 = -0.25*forearm_m;
    const double x37 = -wrist_1_z*x1 + x31 + x36;
    const double x38 = -s3*x37 + x35;
    const double x39 = -s3*x23 + x30;
    const double x40 = c3*x34 - x29;
    const double x41 = c3*x39 + elbow_z*x38 + s3*x40;
    const double x42 = elbow_z*elbow_z;
    const double x43 = s3*x25;
    const double x44 = c3*x37 + x43;
    const double x45 = 0.22689067591 + 0.07840000000000001*upper_arm_m - 2.0*elbow_z*x44;
    const double x46 = -0.28*upper_arm_m;
    const double x47 = s5*x7 + wrist_2_y*x24;
    const double x48 = -c5*s5*x19 + c5*s5*x21;
    const double x49 = c4*x48 - s4*x47;
    const double x50 = wrist_1_z*x3 + x49;
    const double x51 = -c4*x47 - s4*x48;
    const double x52 = -c3*x51;
    const double x53 = s3*x50 + x52;
    const double x54 = s3*x51;
    const double x55 = c3*x50 + x54;
    const double x56 = -c2*(-elbow_y*x38 - x53) + s2*(-elbow_y*x44 + elbow_z*x3 + elbow_z*x4 + x55)
        - shoulder_lift_y*(-c2*x38 - s2*(elbow_z*x2 - x44 - x46));
    const double x57 = -x37;
    const double x58 = s3*x57 + x35;
    const double x59 = c3*x57 - x43;
    const double x60 = -c2*(-elbow_y*x58 - x53) + s2*(elbow_y*x59 + x55) - shoulder_lift_y*(-c2*x58
        - s2*x59);
    const double x61 = -s3*x31 + x35;
    const double x62 = -c3*x31 - x43;
    const double x63 = -c2*(-elbow_y*x61 - s3*x49 - x52) + s2*(c3*x49 + elbow_y*x62 + x54)
        - shoulder_lift_y*(-c2*x61 - s2*x62);
    const double x64 = 0.21942 + x14;
    const double x65 = -x64;
    const double x66 = -c4*x65 - x16;
    const double x67 = -s4*x65 + x10;
    const double x68 = -c2*(c3*x66 - s3*x67) + s2*(c3*x67 + s3*x66);
    const double x69 = 0.0171364731454*s5;
    const double x70 = c3*x69;
    const double x71 = -c2*(c4*s3*x69 + s4*x70) + s2*(0.0171364731454*s5*s4*s3 - c4*x70);
    const double x72 = 0.111172755531 + x17*x21 + x19*x20;
    const double x73 = x33 + x72;
    const double x74 = elbow_z*x59 + x73;
    const double x75 = -x32 + x72;
    const double x76 = elbow_z*x62 + x75;
    const double x77 = s5*x8;
    const double x78 = 0.0171364731454*c5;
    const double x79 = -9.81*c2;
    const double x80 = dq[0]*dq[0];
    const double x81 = c2*s2*x80;
    const double x82 = 0.28*x81 + x79;
    const double x83 = c2*dq[0];
    const double x84 = -c3*x83 + dq[0]*s3*s2;
    const double x85 = dq[0]*s2;
    const double x86 = c3*x85;
    const double x87 = s3*x83;
    const double x88 = x86 + x87;
    const double x89 = x84*x88;
    const double x90 = elbow_z*x81 + x79;
    const double x91 = -9.81*s2;
    const double x92 = elbow_y*x85;
    const double x93 = c2*c2;
    const double x94 = dq[1]*elbow_z;
    const double x95 = x92 + x94;
    const double x96 = -dq[1]*x92 + dq[1]*x95 + elbow_z*x80*x93 - x91;
    const double x97 = c3*x90 + s3*x96;
    const double x98 = -0.25*x89 + x97;
    const double x99 = wrist_1_z*x88;
    const double x100 = -x84*x99 + x97;
    const double x101 = dq[1] + dq[2];
    const double x102 = x101*x101;
    const double x103 = s3*x90;
    const double x104 = x84*x84;
    const double x105 = c3*x96 + wrist_1_z*x102 + wrist_1_z*x104 - x103;
    const double x106 = c4*x100 + s4*x105;
    const double x107 = dq[1]*x86 + dq[1]*x87 + dq[2]*x88;
    const double x108 = c3*c2*dq[0]*dq[1] - dq[1]*s3*x85 - dq[2]*x84;
    const double x109 = c4*x84 + s4*x88;
    const double x110 = -x109;
    const double x111 = c4*x108 + dq[3]*x110 - s4*x107;
    const double x112 = dq[3] + x101;
    const double x113 = wrist_2_y*x112;
    const double x114 = wrist_2_y*x111 + x106 - x110*x113;
    const double x115 = c4*x88 - s4*x84;
    const double x116 = c5*x115 + s5*x112;
    const double x117 = c5*x112 - s5*x115;
    const double x118 = -wrist_3_z*x116*x116 - wrist_3_z*x117*x117 + x114;
    const double x119 = -dq[4]*x116 - s5*x111;
    const double x120 = dq[4] + x109;
    const double x121 = x116*x120;
    const double x122 = shoulder_lift_y*x80;
    const double x123 = x80*x93;
    const double x124 = elbow_y*x123 + x122 + x85*x94 + x85*x95;
    const double x125 = wrist_1_z*x107 + x101*x99 + x124;
    const double x126 = -wrist_2_y*x110*x110 - wrist_2_y*x115*x115 - x125;
    const double x127 = c4*x107 + dq[3]*x115 + s4*x108;
    const double x128 = -x127;
    const double x129 = c4*x105 - s4*x100;
    const double x130 = wrist_2_y*x128 + x113*x115 + x129;
    const double x131 = c5*x130 + s5*x126;
    const double x132 = wrist_3_z*x119 + wrist_3_z*x121 + x131;
    const double x133 = c6*x132 - s6*x118;
    const double x134 = s6*wrist_3_m;
    const double x135 = -c6*x118 - s6*x132;
    const double x136 = c6*wrist_3_m;
    const double x137 = -wrist_2_m*x114 + x133*x134 + x135*x136;
    const double x138 = -wrist_1_m*x106 + x137;
    const double x139 = c5*x126 - s5*x130;
    const double x140 = c5*x111 + dq[4]*x117;
    const double x141 = x117*x120;
    const double x142 = wrist_3_m*(-wrist_3_z*x140 + wrist_3_z*x141 + x139);
    const double x143 = wrist_2_m*x139 + x142;
    const double x144 = x133*x136 - x134*x135;
    const double x145 = wrist_2_m*x131 + x144;
    const double x146 = c5*x145 - s5*x143;
    const double x147 = wrist_1_m*x129 + x146;
    const double x148 = c4*x138 + s4*x147;
    const double x149 = forearm_m*x98 - x148;
    const double x150 = c4*x147 + forearm_m*(0.25*x102 + 0.25*x104 + c3*x96 - x103) - s4*x138;
    const double x151 = c3*x149 - s3*x150;
    const double x152 = c3*x150 + s3*x149;
    const double x153 = 0.0151074*dq[1];
    const double x154 = c6*x116 - s6*x120;
    const double x155 = 0.033822*(-c6*x127 - dq[5]*x154 - s6*x140);
    const double x156 = -c6*x120 - s6*x116;
    const double x157 = x156*(dq[5] + x117);
    const double x158 = -0.016685526854599998*x157 + 0.0171364731454*(c6*x140 + dq[5]*x156
        - s6*x127);
    const double x159 = -0.21942*x127 + c6*x155 + s6*x158;
    const double x160 = 0.21942*x128 + wrist_2_y*x146 + x159;
    const double x161 = x110*x112;
    const double x162 = 0.21942*x117*x120 + 0.111172755531*x140 - 0.111172755531*x141 + c6*x158
        - s6*x155 - wrist_3_z*x142;
    const double x163 = x154*x156;
    const double x164 = 0.016685526854599998*x163 + 0.0171364731454*x119;
    const double x165 = -0.108247244469*x121 + 0.111172755531*x119 + wrist_3_z*x144 + x164;
    const double x166 = -0.108247244469*x161 + 0.111172755531*x111 + c5*x162 - s5*x165
        - wrist_2_y*x137;
    const double x167 = 0.004095*x108 + c4*x166 - s4*x160;
    const double x168 = -0.25*x101*x88 - 0.25*x107 - x124;
    const double x169 = c5*x143 + s5*x145 - wrist_1_m*x125;
    const double x170 = 0.045348313556*x101*x88 + 0.049443313556*x107 - 0.25*forearm_m*x168
        - c4*x160 - s4*x166 - wrist_1_z*x169;
    const double x171 = x110*x115;
    const double x172 = 0.108247244469*x171 + c5*x165 + s5*x162;
    const double x173 = -0.045348313556*x89 - wrist_1_z*x148 + x172 - x36*x98;
    const double fd_m0_0 = 0.00666 + 2.0*shoulder_lift_y*(x3 + x4) - c2*(-c2*(c3*x40 - s3*x39
        - x2*(-x42 - x6) + x45 + x5) + s2*x41) + s2*(-c2*x41 + s2*(0.0151074 + c3*(c3*x23 + x29)
        + s3*(s3*x34 + x30) + x2*x6 + x5)) + shoulder_lift_y*shoulder_lift_y*(upper_arm_m + x2);
    const double fd_m1_0 = x56;
    const double fd_m2_0 = x60;
    const double fd_m3_0 = x63;
    const double fd_m4_0 = x68;
    const double fd_m5_0 = x71;
    const double fd_m1_1 = x2*x42 + x45 + x73;
    const double fd_m2_1 = x74;
    const double fd_m3_1 = x76;
    const double fd_m4_1 = x77;
    const double fd_m5_1 = x78;
    const double fd_m2_2 = x73;
    const double fd_m3_2 = x75;
    const double fd_m4_2 = x77;
    const double fd_m5_2 = x78;
    const double fd_m3_3 = x72;
    const double fd_m4_3 = x77;
    const double fd_m5_3 = x78;
    const double fd_m4_4 = x64;
    const double fd_m5_5 = 0.0171364731454;
    const double fd_h0 = -c2*(-0.28*upper_arm_m*(-0.56*dq[1]*x85 - x122)
        + 0.45378135182*dq[0]*dq[1]*s2 + c3*x170 - elbow_y*x152 - elbow_z*(forearm_m*x168 + x169)
        - s3*x167 - x153*x85) + s2*(c3*x167 + elbow_y*x151 + s3*x170 + x153*x83)
        - shoulder_lift_y*(-c2*(upper_arm_m*(0.28*dq[1]*dq[1] + 0.28*x123 - x91) + x152)
        - s2*(upper_arm_m*x82 + x151));
    const double fd_h1 = 0.21178327591*x81 + elbow_z*x151 + x173 - x46*x82;
    const double fd_h2 = x173;
    const double fd_h3 = x172;
    const double fd_h4 = -x159;
    const double fd_h5 = x164;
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

int ur5_forward_dynamics(const double q[UR5_NQ], const double dq[UR5_NQ], const double tau[UR5_NQ],
                         const double p[UR5_NP], double out[UR5_NQ])
{
    double pivots[UR5_NQ];
    int i, status = UR5_OK;
    if (!robogen_all_finite(UR5_NQ, q) || !robogen_all_finite(UR5_NQ, dq)
        || !robogen_all_finite(UR5_NQ, tau) || !robogen_all_finite(UR5_NP, p)) {
        status = UR5_BAD_INPUT;
    } else {
        ur5_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(UR5_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = UR5_NOT_POSITIVE;
            break;
        default:
            status = UR5_NOT_FINITE;  /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            break;
        }
    }
    if (status != UR5_OK) {
        for (i = 0; i < UR5_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int ur5_forward_dynamics_derivatives(const double q[UR5_NQ], const double dq[UR5_NQ],
                                     const double tau[UR5_NQ], const double p[UR5_NP],
                                     double out[3*UR5_NQ*UR5_NQ])
{
    double mass_bias[UR5_NQ * (UR5_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + UR5_NQ * UR5_NQ;
    double ddq[UR5_NQ];
    int i, k, status = UR5_OK;
    if (!robogen_all_finite(UR5_NQ, q) || !robogen_all_finite(UR5_NQ, dq)
        || !robogen_all_finite(UR5_NQ, tau) || !robogen_all_finite(UR5_NP, p)) {
        status = UR5_BAD_INPUT;
    } else {
        ur5_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(UR5_NQ * (UR5_NQ + 1), mass_bias)) {
            status = UR5_NOT_FINITE;
        } else if (robogen_cholesky(UR5_NQ, mass) != 0) {
            status = UR5_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < UR5_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(UR5_NQ, mass, ddq);
            ur5_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * UR5_NQ * UR5_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * UR5_NQ * UR5_NQ; i < 3 * UR5_NQ * UR5_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < UR5_NQ; ++k) {
                out[2 * UR5_NQ * UR5_NQ + k * (UR5_NQ + 1)] = 1.0;  /* the identity: M^-1 */
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * UR5_NQ; ++k) {
                robogen_cholesky_solve(UR5_NQ, mass, out + UR5_NQ * k);
            }
            if (!robogen_all_finite(3 * UR5_NQ * UR5_NQ, out)) {
                status = UR5_NOT_FINITE;
            }
        }
    }
    if (status != UR5_OK) {
        for (i = 0; i < 3 * UR5_NQ * UR5_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double ur5_position_error(const double target[3], const double q[UR5_NQ],
                                 const double p[UR5_NP], double e[3])
{
    double r[3];
    ur5_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int ur5_ik_numeric(const double target[3], const double q0[UR5_NQ], const double p[UR5_NP],
                   int max_iterations, double tolerance, double q[UR5_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[UR5_NQ];
    double jac[6 * UR5_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(UR5_NQ, q0)
        || !robogen_all_finite(UR5_NP, p) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return UR5_BAD_INPUT;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], ur5_q_lower[i], ur5_q_upper[i]);
    }
    norm = ur5_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        ur5_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, UR5_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < UR5_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, ur5_q_lower[k], ur5_q_upper[k]);
        }
        norm_new = ur5_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < UR5_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(UR5_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return UR5_NOT_FINITE;
    }
    return norm <= tolerance ? UR5_OK : UR5_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double ur5_pose_error(const double target[16], double wp, double wo, const double q[UR5_NQ],
                                 const double p[UR5_NP], double e[6])
{
    double pose[16];
    int i;
    ur5_tool_pose(q, p, pose);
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
static int ur5_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int ur5_ik_pose(const double target[16], const double q0[UR5_NQ], const double p[UR5_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[UR5_NQ], double *residual)
{
    double e[6], e_new[6], b[UR5_NQ], a[UR5_NQ * UR5_NQ], cand[UR5_NQ];
    double jac[6 * UR5_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!ur5_valid_pose(target) || !robogen_all_finite(UR5_NQ, q0) || !robogen_all_finite(UR5_NP, p) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return UR5_BAD_INPUT;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], ur5_q_lower[i], ur5_q_upper[i]);
    }
    norm = ur5_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        ur5_jacobian(q, p, jac);
        for (k = 0; k < UR5_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < UR5_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < UR5_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + UR5_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(UR5_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < UR5_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], ur5_q_lower[k], ur5_q_upper[k]);
        }
        norm_new = ur5_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < UR5_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(UR5_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return UR5_NOT_FINITE;
    }
    return norm <= tolerance ? UR5_OK : UR5_NOT_CONVERGED;
}
