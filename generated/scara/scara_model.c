/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "scara_model.h"
#include "robogen_numeric.h"

const double scara_default_params[SCARA_NP] = {
    0.4,  /* d1 */
    0.325,  /* a1 */
    0.275,  /* a2 */
    0.05,  /* d4 */
    6.0,  /* m1 */
    4.0,  /* m2 */
    1.0,  /* m3 */
    0.5,  /* m4 */
    9.81  /* g0 */
};

const char *const scara_param_names[SCARA_NP] = {
    "d1",
    "a1",
    "a2",
    "d4",
    "m1",
    "m2",
    "m3",
    "m4",
    "g0"
};

const char *const scara_regressor_names[SCARA_NR] = {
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
    "fv1",
    "fc1",
    "fo1",
    "fv2",
    "fc2",
    "fv3",
    "fc3",
    "fv4",
    "fc4"
};

const char *const scara_base_regressor_names[SCARA_NB] = {
    "zz1R",
    "mx2R",
    "my2R",
    "zz2R",
    "m3R",
    "mx4",
    "my4",
    "zz4",
    "fv1",
    "fc1",
    "fo1",
    "fv2",
    "fc2",
    "fv3",
    "fc3",
    "fv4",
    "fc4"
};

const double scara_q_lower[SCARA_NQ] = { -2.5, -2.5, 0.0, -6.28 };
const double scara_q_upper[SCARA_NQ] = { 2.5, 2.5, 0.3, 6.28 };

static double scara_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 32 (add 10, mul 16, div 0, calls 6)
 */
void scara_tool_pose(const double q[SCARA_NQ], const double p[SCARA_NP], double out[4*4])
{
    const double d1 = p[SCARA_P_D1];
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double d4 = p[SCARA_P_D4];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    const double s2m4 = -c2*s4 + c4*s2;
    const double c2m4 = c2*c4 + s2*s4;
    const double s12m4 = c1*s2m4 + c2m4*s1;
    const double c12m4 = c1*c2m4 - s1*s2m4;
    out[0] = c12m4;
    out[1] = s12m4;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = s12m4;
    out[5] = -c12m4;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = -1.0;
    out[11] = 0.0;
    out[12] = a1*c1 + a2*c12;
    out[13] = a1*s1 + a2*s12;
    out[14] = d1 - d4 - q[2];
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 18 (add 6, mul 8, div 0, calls 4)
 */
void scara_position(const double q[SCARA_NQ], const double p[SCARA_NP], double out[3])
{
    const double d1 = p[SCARA_P_D1];
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double d4 = p[SCARA_P_D4];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    out[0] = a1*c1 + a2*c12;
    out[1] = a1*s1 + a2*s12;
    out[2] = d1 - d4 - q[2];
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP], double out[6*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = a2*s12;
    const double x1 = a2*c12;
    out[0] = -a1*s1 - x0;
    out[1] = a1*c1 + x1;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = -x0;
    out[7] = x1;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 1.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = -1.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = -1.0;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_analytic_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP],
                             double out[3*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = a2*s12;
    const double x1 = a2*c12;
    out[0] = -a1*s1 - x0;
    out[1] = a1*c1 + x1;
    out[2] = 0.0;
    out[3] = -x0;
    out[4] = x1;
    out[5] = 0.0;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = -1.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 31 (add 8, mul 19, div 0, calls 4)
 */
void scara_jacobian_dot_dq(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double p[SCARA_NP], double out[6])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = dq[0]*dq[0];
    const double x1 = a1*x0;
    const double x2 = a2*c12;
    const double x3 = dq[1]*dq[1];
    const double x4 = 2.0*dq[0]*dq[1];
    const double x5 = a2*s12;
    out[0] = -c1*x1 - x0*x2 - x2*x3 - x2*x4;
    out[1] = -s1*x1 - x0*x5 - x3*x5 - x4*x5;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x16, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_jacobian_derivatives(const double q[SCARA_NQ], const double p[SCARA_NP],
                                double out[6*SCARA_NQ*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = a2*c12;
    const double x1 = a2*s12;
    const double x2 = -x0;
    const double x3 = -x1;
    out[0] = -a1*c1 - x0;
    out[1] = -a1*s1 - x1;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = x2;
    out[7] = x3;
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
    out[24] = x2;
    out[25] = x3;
    out[26] = 0.0;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = x2;
    out[31] = x3;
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
    out[54] = 0.0;
    out[55] = 0.0;
    out[56] = 0.0;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = 0.0;
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = 0.0;
    out[67] = 0.0;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = 0.0;
    out[73] = 0.0;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = 0.0;
    out[77] = 0.0;
    out[78] = 0.0;
    out[79] = 0.0;
    out[80] = 0.0;
    out[81] = 0.0;
    out[82] = 0.0;
    out[83] = 0.0;
    out[84] = 0.0;
    out[85] = 0.0;
    out[86] = 0.0;
    out[87] = 0.0;
    out[88] = 0.0;
    out[89] = 0.0;
    out[90] = 0.0;
    out[91] = 0.0;
    out[92] = 0.0;
    out[93] = 0.0;
    out[94] = 0.0;
    out[95] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 3 (add 0, mul 2, div 0, calls 1)
 */
void scara_jacobian_det(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double s2 = robogen_sin(q[1]);
    out[0] = a1*a2*s2;
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 24 (add 9, mul 14, div 0, calls 1)
 */
void scara_mass_matrix(const double q[SCARA_NQ], const double p[SCARA_NP],
                       double out[SCARA_NQ*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double c2 = robogen_cos(q[1]);
    const double x0 = a1*a1;
    const double x1 = m3 + m4;
    const double x2 = a1*c2*(0.5*a2*m2 + a2*x1);
    const double x3 = a2*a2;
    const double x4 = 0.0004 + 0.3333333333333333*m2*x3 + x1*x3;
    const double x5 = x2 + x4;
    out[0] = 0.3333333333333333*m1*x0 + 2.0*x2 + x0*(m2 + x1) + x4;
    out[1] = x5;
    out[2] = 0.0;
    out[3] = -0.0002;
    out[4] = x5;
    out[5] = x4;
    out[6] = 0.0;
    out[7] = -0.0002;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = x1;
    out[11] = 0.0;
    out[12] = -0.0002;
    out[13] = -0.0002;
    out[14] = 0.0;
    out[15] = 0.0002;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 50 (add 16, mul 30, div 0, calls 4)
 */
void scara_coriolis(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP],
                    double out[SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = a1*x0;
    const double x2 = s2*x1;
    const double x3 = m2*x2;
    const double x4 = c2*x1;
    const double x5 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x6 = -x4 - x5;
    const double x7 = c4*x6 - s4*x2;
    const double x8 = m4*s4;
    const double x9 = x7*x8;
    const double x10 = -c4*x2 - s4*x6;
    const double x11 = c4*m4;
    const double x12 = x10*x11;
    const double x13 = 0.5*a2*x3 + a2*(a1*m3*s2*x0 - x12 - x9);
    out[0] = a1*(c2*(m3*x2 - x12 + x3 - x9) + s2*(m2*(-0.5*x5 - x4) + m3*x6 - x10*x8 + x11*x7))
        + x13;
    out[1] = x13;
    out[2] = 0.0;
    out[3] = 0.0;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 60 (add 19, mul 37, div 0, calls 4)
 */
void scara_coriolis_matrix(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double p[SCARA_NP], double out[SCARA_NQ*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*dq[0];
    const double x1 = s2*x0;
    const double x2 = m2*x1;
    const double x3 = c2*x0;
    const double x4 = a2*(dq[0] + dq[1]);
    const double x5 = -x3 - x4;
    const double x6 = c4*x5 - s4*x1;
    const double x7 = m4*s4;
    const double x8 = x6*x7;
    const double x9 = -c4*x1 - s4*x5;
    const double x10 = c4*m4;
    const double x11 = x10*x9;
    const double x12 = ((1.0/2.0))*x4;
    const double x13 = 0.5*a2*x2 + a2*(a1*dq[0]*m3*s2 - x11 - x8);
    const double x14 = m4*x4;
    out[0] = a1*(c2*(m3*x1 - x11 + x2 - x8) + s2*(m2*(-x12 - x3) + m3*x5 + x10*x6 - x7*x9)) + x13;
    out[1] = x13;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = a1*s2*(-c4*c4*x14 - m2*x12 - m3*x4 - s4*s4*x14);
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
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 3 (add 1, mul 2, div 0, calls 0)
 */
void scara_gravity(const double q[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    (void)q;
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = -g0*m3 - g0*m4;
    out[3] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 19 (add 5, mul 10, div 0, calls 4)
 */
void scara_friction(const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    (void)p;
    const double x0 = scara_sign(dq[0]);
    out[0] = -0.05*x0*x0 + 0.3*dq[0] + 0.85*x0;
    out[1] = 0.5*scara_sign(dq[1]) + 0.2*dq[1];
    out[2] = 2.0*scara_sign(dq[2]) + 5.0*dq[2];
    out[3] = 0.05*scara_sign(dq[3]) + 0.01*dq[3];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 75 (add 25, mul 42, div 0, calls 8)
 */
void scara_bias(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP],
                double out[SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = scara_sign(dq[0]);
    const double x1 = dq[0]*dq[0];
    const double x2 = a1*x1;
    const double x3 = s2*x2;
    const double x4 = m2*x3;
    const double x5 = c2*x2;
    const double x6 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x7 = -x5 - x6;
    const double x8 = c4*x7 - s4*x3;
    const double x9 = m4*s4;
    const double x10 = x8*x9;
    const double x11 = -c4*x3 - s4*x7;
    const double x12 = c4*m4;
    const double x13 = x11*x12;
    const double x14 = 0.5*a2*x4 + a2*(a1*m3*s2*x1 - x10 - x13);
    out[0] = -0.05*x0*x0 + 0.3*dq[0] + 0.85*x0 + a1*(c2*(m3*x3 - x10 - x13 + x4) + s2*(m2*(-0.5*x6
        - x5) + m3*x7 - x11*x9 + x12*x8)) + x14;
    out[1] = 0.5*scara_sign(dq[1]) + 0.2*dq[1] + x14;
    out[2] = 2.0*scara_sign(dq[2]) + 5.0*dq[2] - g0*m3 - g0*m4;
    out[3] = 0.05*scara_sign(dq[3]) + 0.01*dq[3];
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x5, column-major (element (i, j) at out[i + 4*j])
 *   operations: 97 (add 34, mul 55, div 0, calls 8)
 */
void scara_mass_matrix_bias(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                            const double p[SCARA_NP], double out[SCARA_NQ*(SCARA_NQ+1)])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*a1;
    const double x1 = m3 + m4;
    const double x2 = ((1.0/2.0))*a2*m2;
    const double x3 = a1*c2;
    const double x4 = x3*(a2*x1 + x2);
    const double x5 = a2*a2;
    const double x6 = 0.0004 + 0.3333333333333333*m2*x5 + x1*x5;
    const double x7 = x4 + x6;
    const double x9 = scara_sign(dq[0]);
    const double x10 = dq[0]*dq[0];
    const double x11 = a1*s2*x10;
    const double x12 = x10*x3;
    const double x13 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x14 = -x12 - x13;
    const double x15 = c4*x14 - s4*x11;
    const double x16 = m4*s4;
    const double x17 = x15*x16;
    const double x18 = -c4*x11 - s4*x14;
    const double x19 = c4*m4;
    const double x20 = x18*x19;
    const double x21 = a2*(a1*m3*s2*x10 - x17 - x20) + x11*x2;
    out[0] = 0.3333333333333333*m1*x0 + 2.0*x4 + x0*(m2 + x1) + x6;
    out[1] = x7;
    out[2] = 0.0;
    out[3] = -0.0002;
    out[4] = x7;
    out[5] = x6;
    out[6] = 0.0;
    out[7] = -0.0002;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = x1;
    out[11] = 0.0;
    out[12] = -0.0002;
    out[13] = -0.0002;
    out[14] = 0.0;
    out[15] = 0.0002;
    out[16] = -0.05*x9*x9 + 0.3*dq[0] + 0.85*x9 + a1*(c2*(m2*x11 + m3*x11 - x17 - x20)
        + s2*(m2*(-0.5*x13 - x12) + m3*x14 + x15*x19 - x16*x18)) + x21;
    out[17] = 0.5*scara_sign(dq[1]) + 0.2*dq[1] + x21;
    out[18] = 2.0*scara_sign(dq[2]) + 5.0*dq[2] - g0*m3 - g0*m4;
    out[19] = 0.01*dq[3] + 0.05*scara_sign(dq[3]);
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 99 (add 35, mul 56, div 0, calls 8)
 */
void scara_inverse_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                            const double ddq[SCARA_NQ], const double p[SCARA_NP],
                            double out[SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = scara_sign(dq[0]);
    const double x1 = ddq[0] + ddq[1];
    const double x2 = a2*x1;
    const double x3 = a1*dq[0]*dq[0];
    const double x4 = a1*c2*ddq[0] + s2*x3;
    const double x5 = 0.5*x2 + x4;
    const double x6 = -x2 - x4;
    const double x7 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x8 = -a1*ddq[0]*s2 + c2*x3;
    const double x9 = -x7 - x8;
    const double x10 = c4*x9 + s4*x6;
    const double x11 = m4*s4;
    const double x12 = c4*x6 - s4*x9;
    const double x13 = c4*m4;
    const double x14 = m3*x6 + x10*x11 + x12*x13;
    const double x15 = 0.0002*(ddq[3] - x1);
    const double x16 = 0.5*a2*m2*x5 + 0.0002*x1 + 0.08333333333333333*a2*a2*m2*x1 - a2*x14 - x15;
    const double x17 = ddq[2] - g0;
    out[0] = -0.05*x0*x0 + 0.3*dq[0] + 0.85*x0 + 0.3333333333333333*a1*a1*ddq[0]*m1 + a1*(c2*(m2*x5
        - x14) + s2*(m2*(-0.5*x7 - x8) + m3*x9 + x10*x13 - x11*x12)) + x16;
    out[1] = 0.5*scara_sign(dq[1]) + 0.2*dq[1] + x16;
    out[2] = 2.0*scara_sign(dq[2]) + 5.0*dq[2] + m3*x17 + m4*x17;
    out[3] = 0.01*dq[3] + 0.05*scara_sign(dq[3]) + x15;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x8, column-major (element (i, j) at out[i + 4*j])
 *   operations: 147 (add 53, mul 90, div 0, calls 4)
 */
void scara_inverse_dynamics_derivatives(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                                        const double ddq[SCARA_NQ], const double p[SCARA_NP],
                                        double out[SCARA_NQ*2*SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*c2;
    const double x1 = dq[0]*dq[0];
    const double x2 = a1*s2;
    const double x3 = ddq[0]*x0 + x1*x2;
    const double x4 = -ddq[0]*x2 + x0*x1;
    const double x5 = -x4;
    const double x6 = c4*x3 + s4*x5;
    const double x7 = c4*m4;
    const double x8 = c4*x5 - s4*x3;
    const double x9 = m4*s4;
    const double x10 = m3*x5 + x6*x9 + x7*x8;
    const double x11 = a2*(ddq[0] + ddq[1]);
    const double x12 = -x11 - x3;
    const double x13 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x14 = -x13 - x4;
    const double x15 = c4*x14 + s4*x12;
    const double x16 = x15*x9;
    const double x17 = c4*x12 - s4*x14;
    const double x18 = x15*x7;
    const double x19 = 0.5*a2*m2*x4 - a2*x10;
    const double x20 = -x15;
    const double x21 = -x18 - x20*x7;
    const double x22 = a2*x21;
    const double x23 = 2.0*dq[0];
    const double x24 = x2*x23;
    const double x25 = x0*x23;
    const double x26 = a2*(2.0*dq[1] + x23);
    const double x27 = -x25 - x26;
    const double x28 = c4*x27 - s4*x24;
    const double x29 = x28*x9;
    const double x30 = -c4*x24 - s4*x27;
    const double x31 = x30*x7;
    const double x32 = ((1.0/2.0))*x26;
    const double x33 = a2*dq[0]*m2*x2 + a2*(2.0*a1*dq[0]*m3*s2 - x29 - x31);
    const double x34 = m4*x26;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = a1*(c2*(m2*x4 - x10) + c2*(m2*(-0.5*x13 - x4) + m3*x14 - x17*x9 + x18) + s2*(m2*x3
        + m3*x3 + x6*x7 - x8*x9) - s2*(m2*(0.5*x11 + x3) - m3*x12 - x16 - x17*x7)) + x19;
    out[5] = x19;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = a1*(c2*x21 + s2*(-x16 - x20*x9)) + x22;
    out[13] = x22;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.3 + a1*(c2*(m2*x24 + m3*x24 - x29 - x31) + s2*(m2*(-x25 - x32) + m3*x27 + x28*x7
        - x30*x9)) + x33;
    out[17] = x33;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = x2*(-c4*c4*x34 - m2*x32 - m3*x26 - s4*s4*x34);
    out[21] = (1.0/5.0);
    out[22] = 0.0;
    out[23] = 0.0;
    out[24] = 0.0;
    out[25] = 0.0;
    out[26] = 5.0;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = 0.0;
    out[31] = (1.0/100.0);
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 62 (add 19, mul 39, div 0, calls 4)
 */
void scara_kinetic_energy(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                          const double p[SCARA_NP], double out[1])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*a1*dq[0]*dq[0];
    const double x1 = dq[0] + dq[1];
    const double x2 = 0.0002*dq[0] + 0.0002*dq[1];
    const double x3 = s2*s2*x0;
    const double x4 = a1*dq[0];
    const double x5 = c2*x4;
    const double x6 = a2*x1;
    const double x7 = dq[2]*dq[2];
    const double x8 = -x5 - x6;
    const double x9 = s2*x4;
    out[0] = 0.5*m2*(x3 + (0.5*x6 + x5)*(0.5*x6 + x5)) + 0.5*m3*(x3 + x7 + x8*x8) + 0.5*m4*(x7
        + (c4*x8 - s4*x9)*(c4*x8 - s4*x9) + (c4*x9 + s4*x8)*(c4*x9 + s4*x8)) + 0.5*x1*x2
        + 0.5*(dq[3] - x1)*(0.0002*dq[3] - x2) + 0.16666666666666666*m1*x0
        + 0.041666666666666664*a2*a2*m2*x1*x1;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 17 (add 8, mul 9, div 0, calls 0)
 */
void scara_potential_energy(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    const double d1 = p[SCARA_P_D1];
    const double d4 = p[SCARA_P_D4];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    const double x0 = d1*g0;
    out[0] = m1*x0 + m2*x0 - m3*(-0.1*g0 - g0*(d1 - q[2])) - m4*(-0.02*g0 - g0*(d1 - d4 - q[2]));
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x6, column-major (element (i, j) at out[i + 4*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void scara_drive_constants(const double p[SCARA_NP], double out[SCARA_NQ*6])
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
}

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter SCARA_REG_* = j (the table above)
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x49, column-major (element (i, j) at out[i + 4*j])
 *   operations: 109 (add 39, mul 62, div 0, calls 8)
 */
void scara_regressor(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                     const double ddq[SCARA_NQ], const double p[SCARA_NP],
                     double out[SCARA_NQ*SCARA_NR])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*ddq[0];
    const double x1 = a1*dq[0]*dq[0];
    const double x2 = c2*x0 + s2*x1;
    const double x3 = c2*x1 - s2*x0;
    const double x4 = ddq[0] + ddq[1];
    const double x5 = c2*x4;
    const double x6 = dq[0] + dq[1];
    const double x7 = x6*x6;
    const double x8 = -x6;
    const double x9 = x6*x8;
    const double x10 = c2*x9;
    const double x11 = a2*x4;
    const double x12 = x11 + x2;
    const double x13 = a2*x12;
    const double x14 = a2*x7 + x3;
    const double x15 = -x14;
    const double x16 = ddq[2] - g0;
    const double x17 = 2.0*x11 + x2;
    const double x18 = a2*x9 + x14;
    const double x19 = -x12;
    const double x20 = c4*x15 + s4*x19;
    const double x21 = c4*x19;
    const double x22 = s4*x15;
    const double x23 = x21 - x22;
    const double x24 = -c4*x23 - s4*x20;
    const double x25 = a2*x24;
    const double x26 = -ddq[3] + x4;
    const double x27 = -x26;
    const double x28 = -dq[3] + x6;
    const double x29 = -x28;
    const double x30 = x29*x29;
    const double x31 = -c4*x27 + s4*x30;
    const double x32 = a2*x31 - x21 + x22;
    const double x33 = x28*x29;
    const double x34 = -c4*x33 - s4*x26;
    const double x35 = a2*x34 + x20;
    const double x36 = scara_sign(dq[0]);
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
    out[36] = ddq[0];
    out[37] = 0.0;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = a1*(c2*x2 - s2*x3);
    out[41] = 0.0;
    out[42] = 0.0;
    out[43] = 0.0;
    out[44] = a1*(-s2*x7 + x5) + x2;
    out[45] = x2;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = a1*(-s2*x4 + x10) + x3;
    out[49] = x3;
    out[50] = 0.0;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = 0.0;
    out[55] = 0.0;
    out[56] = 0.0;
    out[57] = 0.0;
    out[58] = 0.0;
    out[59] = 0.0;
    out[60] = 0.0;
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = 0.0;
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = 0.0;
    out[67] = 0.0;
    out[68] = 0.0;
    out[69] = 0.0;
    out[70] = 0.0;
    out[71] = 0.0;
    out[72] = 0.0;
    out[73] = 0.0;
    out[74] = 0.0;
    out[75] = 0.0;
    out[76] = x4;
    out[77] = x4;
    out[78] = 0.0;
    out[79] = 0.0;
    out[80] = a1*(c2*x12 + s2*x15) + x13;
    out[81] = x13;
    out[82] = x16;
    out[83] = 0.0;
    out[84] = a1*(-s2*x8*x8 + x5) + x17;
    out[85] = x17;
    out[86] = 0.0;
    out[87] = 0.0;
    out[88] = a1*(s2*x4 - x10) - x18;
    out[89] = -x18;
    out[90] = 0.0;
    out[91] = 0.0;
    out[92] = 0.0;
    out[93] = 0.0;
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = 0.0;
    out[97] = 0.0;
    out[98] = 0.0;
    out[99] = 0.0;
    out[100] = 0.0;
    out[101] = 0.0;
    out[102] = 0.0;
    out[103] = 0.0;
    out[104] = 0.0;
    out[105] = 0.0;
    out[106] = 0.0;
    out[107] = 0.0;
    out[108] = 0.0;
    out[109] = 0.0;
    out[110] = 0.0;
    out[111] = 0.0;
    out[112] = 0.0;
    out[113] = 0.0;
    out[114] = 0.0;
    out[115] = 0.0;
    out[116] = x4;
    out[117] = x4;
    out[118] = 0.0;
    out[119] = 0.0;
    out[120] = a1*(c2*x24 + s2*(c4*x20 - s4*x23)) + x25;
    out[121] = x25;
    out[122] = x16;
    out[123] = 0.0;
    out[124] = a1*(c2*x31 + s2*(-c4*x30 - s4*x27)) + x32;
    out[125] = x32;
    out[126] = 0.0;
    out[127] = x23;
    out[128] = a1*(c2*x34 + s2*(c4*x26 - s4*x33)) + x35;
    out[129] = x35;
    out[130] = 0.0;
    out[131] = -x20;
    out[132] = 0.0;
    out[133] = 0.0;
    out[134] = 0.0;
    out[135] = 0.0;
    out[136] = 0.0;
    out[137] = 0.0;
    out[138] = 0.0;
    out[139] = 0.0;
    out[140] = 0.0;
    out[141] = 0.0;
    out[142] = 0.0;
    out[143] = 0.0;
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
    out[156] = x26;
    out[157] = x26;
    out[158] = 0.0;
    out[159] = x27;
    out[160] = dq[0];
    out[161] = 0.0;
    out[162] = 0.0;
    out[163] = 0.0;
    out[164] = x36;
    out[165] = 0.0;
    out[166] = 0.0;
    out[167] = 0.0;
    out[168] = x36*x36;
    out[169] = 0.0;
    out[170] = 0.0;
    out[171] = 0.0;
    out[172] = 0.0;
    out[173] = dq[1];
    out[174] = 0.0;
    out[175] = 0.0;
    out[176] = 0.0;
    out[177] = scara_sign(dq[1]);
    out[178] = 0.0;
    out[179] = 0.0;
    out[180] = 0.0;
    out[181] = 0.0;
    out[182] = dq[2];
    out[183] = 0.0;
    out[184] = 0.0;
    out[185] = 0.0;
    out[186] = scara_sign(dq[2]);
    out[187] = 0.0;
    out[188] = 0.0;
    out[189] = 0.0;
    out[190] = 0.0;
    out[191] = dq[3];
    out[192] = 0.0;
    out[193] = 0.0;
    out[194] = 0.0;
    out[195] = scara_sign(dq[3]);
}

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter SCARA_BASE_* = j (the table above)
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x17, column-major (element (i, j) at out[i + 4*j])
 *   operations: 80 (add 28, mul 44, div 0, calls 8)
 */
void scara_base_regressor(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                          const double ddq[SCARA_NQ], const double p[SCARA_NP],
                          double out[SCARA_NQ*SCARA_NB])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = ddq[0] + ddq[1];
    const double x1 = dq[0] + dq[1];
    const double x2 = x1*x1;
    const double x3 = a1*c2;
    const double x4 = dq[0]*dq[0];
    const double x5 = a1*s2;
    const double x6 = ddq[0]*x3 + x4*x5;
    const double x7 = -ddq[0]*x5 + x3*x4;
    const double x8 = a2*x0 + x6;
    const double x9 = a2*x8;
    const double x10 = -a2*x2 - x7;
    const double x11 = -ddq[3] + x0;
    const double x12 = -x11;
    const double x13 = -dq[3] + x1;
    const double x14 = -x13;
    const double x15 = x14*x14;
    const double x16 = -c4*x12 + s4*x15;
    const double x17 = -x8;
    const double x18 = c4*x17;
    const double x19 = s4*x10;
    const double x20 = a2*x16 - x18 + x19;
    const double x21 = x13*x14;
    const double x22 = -c4*x21 - s4*x11;
    const double x23 = c4*x10 + s4*x17;
    const double x24 = a2*x22 + x23;
    const double x25 = scara_sign(dq[0]);
    out[0] = ddq[0];
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = a1*(c2*x0 - s2*x2) + x6;
    out[5] = x6;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = a1*(-c2*x1*x1 - s2*x0) + x7;
    out[9] = x7;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = x0;
    out[13] = x0;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = a1*(c2*x8 + s2*x10) + x9;
    out[17] = x9;
    out[18] = ddq[2] - g0;
    out[19] = 0.0;
    out[20] = a1*(c2*x16 + s2*(-c4*x15 - s4*x12)) + x20;
    out[21] = x20;
    out[22] = 0.0;
    out[23] = x18 - x19;
    out[24] = a1*(c2*x22 + s2*(c4*x11 - s4*x21)) + x24;
    out[25] = x24;
    out[26] = 0.0;
    out[27] = -x23;
    out[28] = x11;
    out[29] = x11;
    out[30] = 0.0;
    out[31] = x12;
    out[32] = dq[0];
    out[33] = 0.0;
    out[34] = 0.0;
    out[35] = 0.0;
    out[36] = x25;
    out[37] = 0.0;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = x25*x25;
    out[41] = 0.0;
    out[42] = 0.0;
    out[43] = 0.0;
    out[44] = 0.0;
    out[45] = dq[1];
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = 0.0;
    out[49] = scara_sign(dq[1]);
    out[50] = 0.0;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
    out[54] = dq[2];
    out[55] = 0.0;
    out[56] = 0.0;
    out[57] = 0.0;
    out[58] = scara_sign(dq[2]);
    out[59] = 0.0;
    out[60] = 0.0;
    out[61] = 0.0;
    out[62] = 0.0;
    out[63] = dq[3];
    out[64] = 0.0;
    out[65] = 0.0;
    out[66] = 0.0;
    out[67] = scara_sign(dq[3]);
}

void scara_manipulability(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    static const int rows[SCARA_NTASK] = { 0, 1, 2, 5 };
    double jac[6 * SCARA_NQ];
    double gram[SCARA_NTASK * SCARA_NTASK];
    double w = 1.0;
    int i;
    scara_jacobian(q, p, jac);
    robogen_row_gram(SCARA_NTASK, rows, SCARA_NQ, jac, 0.0, gram);
    if (robogen_cholesky(SCARA_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < SCARA_NTASK; ++i) {
        w *= gram[i + SCARA_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, base to tip
 * (3 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void scara_forward_dynamics_unchecked(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                                             const double tau[SCARA_NQ], const double p[SCARA_NP],
                                             double out[SCARA_NQ], double pivots[SCARA_NQ])
{
    const double a1 = p[SCARA_P_A1];
    const double a2 = p[SCARA_P_A2];
    const double m1 = p[SCARA_P_M1];
    const double m2 = p[SCARA_P_M2];
    const double m3 = p[SCARA_P_M3];
    const double m4 = p[SCARA_P_M4];
    const double g0 = p[SCARA_P_G0];
    double s4, c4;
    robogen_sincos(q[3], &s4, &c4);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = a1*a1;
    const double x1 = m3 + m4;
    const double x2 = ((1.0/2.0))*a2*m2;
    const double x3 = a1*c2;
    const double x4 = x3*(a2*x1 + x2);
    const double x5 = a2*a2;
    const double x6 = 0.0004 + 0.3333333333333333*m2*x5 + x1*x5;
    const double x7 = x4 + x6;
    const double x9 = scara_sign(dq[0]);
    const double x10 = dq[0]*dq[0];
    const double x11 = a1*s2*x10;
    const double x12 = x10*x3;
    const double x13 = a2*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x14 = -x12 - x13;
    const double x15 = c4*x14 - s4*x11;
    const double x16 = m4*s4;
    const double x17 = x15*x16;
    const double x18 = -c4*x11 - s4*x14;
    const double x19 = c4*m4;
    const double x20 = x18*x19;
    const double x21 = a2*(a1*m3*s2*x10 - x17 - x20) + x11*x2;
    const double fd_m0_0 = 0.3333333333333333*m1*x0 + 2.0*x4 + x0*(m2 + x1) + x6;
    const double fd_m1_0 = x7;
    const double fd_m3_0 = -0.0002;
    const double fd_m1_1 = x6;
    const double fd_m3_1 = -0.0002;
    const double fd_m2_2 = x1;
    const double fd_m3_3 = 0.0002;
    const double fd_h0 = -0.05*x9*x9 + 0.3*dq[0] + 0.85*x9 + a1*(c2*(m2*x11 + m3*x11 - x17 - x20)
        + s2*(m2*(-0.5*x13 - x12) + m3*x14 + x15*x19 - x16*x18)) + x21;
    const double fd_h1 = 0.5*scara_sign(dq[1]) + 0.2*dq[1] + x21;
    const double fd_h2 = 2.0*scara_sign(dq[2]) + 5.0*dq[2] - g0*m3 - g0*m4;
    const double fd_h3 = 0.01*dq[3] + 0.05*scara_sign(dq[3]);
    const double fd_d0 = fd_m0_0;
    const double fd_r0 = 1.0/fd_d0;
    const double fd_t1_0 = fd_m1_0;
    const double fd_l1_0 = fd_t1_0*fd_r0;
    const double fd_t3_0 = fd_m3_0;
    const double fd_l3_0 = fd_t3_0*fd_r0;
    const double fd_d1 = fd_m1_1 - fd_t1_0*fd_l1_0;
    const double fd_r1 = 1.0/fd_d1;
    const double fd_t3_1 = fd_m3_1 - fd_t3_0*fd_l1_0;
    const double fd_l3_1 = fd_t3_1*fd_r1;
    const double fd_d2 = fd_m2_2;
    const double fd_r2 = 1.0/fd_d2;
    const double fd_d3 = fd_m3_3 - fd_t3_0*fd_l3_0 - fd_t3_1*fd_l3_1;
    const double fd_r3 = 1.0/fd_d3;
    const double fd_y0 = tau[0] - fd_h0;
    const double fd_y1 = tau[1] - fd_h1 - fd_l1_0*fd_y0;
    const double fd_y2 = tau[2] - fd_h2;
    const double fd_y3 = tau[3] - fd_h3 - fd_l3_0*fd_y0 - fd_l3_1*fd_y1;
    const double fd_ddq3 = fd_y3*fd_r3;
    const double fd_ddq2 = fd_y2*fd_r2;
    const double fd_ddq1 = fd_y1*fd_r1 - fd_l3_1*fd_ddq3;
    const double fd_ddq0 = fd_y0*fd_r0 - fd_l1_0*fd_ddq1 - fd_l3_0*fd_ddq3;
    out[0] = fd_ddq0;
    out[1] = fd_ddq1;
    out[2] = fd_ddq2;
    out[3] = fd_ddq3;
    pivots[0] = fd_d0;
    pivots[1] = fd_d1;
    pivots[2] = fd_d2;
    pivots[3] = fd_d3;
}

int scara_forward_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double tau[SCARA_NQ], const double p[SCARA_NP],
                           double out[SCARA_NQ])
{
    double pivots[SCARA_NQ];
    int i, status = SCARA_OK;
    if (!robogen_all_finite(SCARA_NQ, q) || !robogen_all_finite(SCARA_NQ, dq)
        || !robogen_all_finite(SCARA_NQ, tau) || !robogen_all_finite(SCARA_NP, p)) {
        status = SCARA_BAD_INPUT;
    } else {
        scara_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(SCARA_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = SCARA_NOT_POSITIVE;
            break;
        default:
            status = SCARA_NOT_FINITE;  /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            break;
        }
    }
    if (status != SCARA_OK) {
        for (i = 0; i < SCARA_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int scara_forward_dynamics_derivatives(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                                       const double tau[SCARA_NQ], const double p[SCARA_NP],
                                       double out[3*SCARA_NQ*SCARA_NQ])
{
    double mass_bias[SCARA_NQ * (SCARA_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + SCARA_NQ * SCARA_NQ;
    double ddq[SCARA_NQ];
    int i, k, status = SCARA_OK;
    if (!robogen_all_finite(SCARA_NQ, q) || !robogen_all_finite(SCARA_NQ, dq)
        || !robogen_all_finite(SCARA_NQ, tau) || !robogen_all_finite(SCARA_NP, p)) {
        status = SCARA_BAD_INPUT;
    } else {
        scara_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(SCARA_NQ * (SCARA_NQ + 1), mass_bias)) {
            status = SCARA_NOT_FINITE;
        } else if (robogen_cholesky(SCARA_NQ, mass) != 0) {
            status = SCARA_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < SCARA_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(SCARA_NQ, mass, ddq);
            scara_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * SCARA_NQ * SCARA_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * SCARA_NQ * SCARA_NQ; i < 3 * SCARA_NQ * SCARA_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < SCARA_NQ; ++k) {
                out[2 * SCARA_NQ * SCARA_NQ + k * (SCARA_NQ + 1)] = 1.0;  /* the identity: M^-1 */
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * SCARA_NQ; ++k) {
                robogen_cholesky_solve(SCARA_NQ, mass, out + SCARA_NQ * k);
            }
            if (!robogen_all_finite(3 * SCARA_NQ * SCARA_NQ, out)) {
                status = SCARA_NOT_FINITE;
            }
        }
    }
    if (status != SCARA_OK) {
        for (i = 0; i < 3 * SCARA_NQ * SCARA_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double scara_position_error(const double target[3], const double q[SCARA_NQ],
                                   const double p[SCARA_NP], double e[3])
{
    double r[3];
    scara_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int scara_ik_numeric(const double target[3], const double q0[SCARA_NQ], const double p[SCARA_NP],
                     int max_iterations, double tolerance, double q[SCARA_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[SCARA_NQ];
    double jac[6 * SCARA_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(SCARA_NQ, q0)
        || !robogen_all_finite(SCARA_NP, p) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return SCARA_BAD_INPUT;
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], scara_q_lower[i], scara_q_upper[i]);
    }
    norm = scara_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        scara_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, SCARA_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < SCARA_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, scara_q_lower[k], scara_q_upper[k]);
        }
        norm_new = scara_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < SCARA_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(SCARA_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return SCARA_NOT_FINITE;
    }
    return norm <= tolerance ? SCARA_OK : SCARA_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double scara_pose_error(const double target[16], double wp, double wo, const double q[SCARA_NQ],
                                 const double p[SCARA_NP], double e[6])
{
    double pose[16];
    int i;
    scara_tool_pose(q, p, pose);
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
static int scara_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int scara_ik_pose(const double target[16], const double q0[SCARA_NQ], const double p[SCARA_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[SCARA_NQ], double *residual)
{
    double e[6], e_new[6], b[SCARA_NQ], a[SCARA_NQ * SCARA_NQ], cand[SCARA_NQ];
    double jac[6 * SCARA_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!scara_valid_pose(target) || !robogen_all_finite(SCARA_NQ, q0) || !robogen_all_finite(SCARA_NP, p) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return SCARA_BAD_INPUT;
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], scara_q_lower[i], scara_q_upper[i]);
    }
    norm = scara_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        scara_jacobian(q, p, jac);
        for (k = 0; k < SCARA_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < SCARA_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < SCARA_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + SCARA_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(SCARA_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < SCARA_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], scara_q_lower[k], scara_q_upper[k]);
        }
        norm_new = scara_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < SCARA_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(SCARA_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return SCARA_NOT_FINITE;
    }
    return norm <= tolerance ? SCARA_OK : SCARA_NOT_CONVERGED;
}
