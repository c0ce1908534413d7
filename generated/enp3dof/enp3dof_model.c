/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "enp3dof_model.h"
#include "robogen_numeric.h"

const double enp3dof_default_params[ENP3DOF_NP] = {
    0.168,  /* l0 */
    0.498,  /* l1 */
    0.295,  /* l2 */
    0.28,  /* l3 */
    0.1,  /* d2 */
    0.03,  /* h */
    2.0,  /* m1 */
    1.37,  /* m2 */
    0.425,  /* m3 */
    0.249,  /* lg1 */
    0.1475,  /* lg2 */
    0.14,  /* lg3 */
    0.041334,  /* I1 */
    0.009935354166666667,  /* I2 */
    0.002776666666666667,  /* I3 */
    9.81,  /* g0 */
    7.1e-06,  /* Jm */
    3.5e-06,  /* Bm */
    0.0458,  /* Kt */
    2.49,  /* Ra */
    0.00263,  /* La */
    65.5  /* Gr */
};

const char *const enp3dof_param_names[ENP3DOF_NP] = {
    "l0",
    "l1",
    "l2",
    "l3",
    "d2",
    "h",
    "m1",
    "m2",
    "m3",
    "lg1",
    "lg2",
    "lg3",
    "I1",
    "I2",
    "I3",
    "g0",
    "Jm",
    "Bm",
    "Kt",
    "Ra",
    "La",
    "Gr"
};

const char *const enp3dof_regressor_names[ENP3DOF_NR] = {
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
    "ia1",
    "fv1",
    "ia2",
    "fv2",
    "ia3",
    "fv3"
};

const char *const enp3dof_base_regressor_names[ENP3DOF_NB] = {
    "zz1R",
    "mx2R",
    "my2",
    "xx2R",
    "xy2",
    "xz2R",
    "yz2",
    "zz2R",
    "mx3",
    "my3",
    "xx3R",
    "xy3",
    "xz3",
    "yz3",
    "zz3",
    "fv1",
    "fv2",
    "ia3",
    "fv3"
};

const double enp3dof_q_lower[ENP3DOF_NQ] = { -3.141592653589793, -3.141592653589793,
                                             -3.141592653589793 };
const double enp3dof_q_upper[ENP3DOF_NQ] = { 3.141592653589793, 3.141592653589793,
                                             3.141592653589793 };

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 32 (add 9, mul 17, div 0, calls 6)
 */
void enp3dof_tool_pose(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[4*4])
{
    const double l0 = p[ENP3DOF_P_L0];
    const double l1 = p[ENP3DOF_P_L1];
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c1*c23;
    const double x1 = c23*s1;
    const double x2 = c2*l2;
    out[0] = x0;
    out[1] = x1;
    out[2] = -s23;
    out[3] = 0.0;
    out[4] = -c1*s23;
    out[5] = -s1*s23;
    out[6] = -c23;
    out[7] = 0.0;
    out[8] = -s1;
    out[9] = c1;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = c1*x2 - d2*s1 + l3*x0;
    out[13] = c1*d2 + l3*x1 + s1*x2;
    out[14] = l0 + l1 - l2*s2 - l3*s23;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 29 (add 9, mul 14, div 0, calls 6)
 */
void enp3dof_position(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[3])
{
    const double l0 = p[ENP3DOF_P_L0];
    const double l1 = p[ENP3DOF_P_L1];
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c2*l2;
    const double x1 = c23*l3;
    out[0] = c1*x0 + c1*x1 - d2*s1;
    out[1] = c1*d2 + s1*x0 + s1*x1;
    out[2] = l0 + l1 - l2*s2 - l3*s23;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 6x3, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_jacobian(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                      double out[6*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c2*l2;
    const double x1 = c23*l3;
    const double x2 = l2*s2;
    const double x3 = l3*s23;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    const double x6 = -s1;
    out[0] = -c1*d2 - s1*x0 - s1*x1;
    out[1] = c1*x0 + c1*x1 - d2*s1;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = -c1*x2 - x4;
    out[7] = -s1*x2 - x5;
    out[8] = -x0 - x1;
    out[9] = x6;
    out[10] = c1;
    out[11] = 0.0;
    out[12] = -x4;
    out[13] = -x5;
    out[14] = -x1;
    out[15] = x6;
    out[16] = c1;
    out[17] = 0.0;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_analytic_jacobian(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                               double out[3*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c2*l2;
    const double x1 = c23*l3;
    const double x2 = l2*s2;
    const double x3 = l3*s23;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    out[0] = -c1*d2 - s1*x0 - s1*x1;
    out[1] = c1*x0 + c1*x1 - d2*s1;
    out[2] = 0.0;
    out[3] = -c1*x2 - x4;
    out[4] = -s1*x2 - x5;
    out[5] = -x0 - x1;
    out[6] = -x4;
    out[7] = -x5;
    out[8] = -x1;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 95 (add 25, mul 64, div 0, calls 6)
 */
void enp3dof_jacobian_dot_dq(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                             const double p[ENP3DOF_NP], double out[6])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = dq[0]*dq[0];
    const double x1 = c2*c1;
    const double x2 = l2*x0;
    const double x3 = dq[1]*dq[1];
    const double x4 = l2*x3;
    const double x5 = c23*l3;
    const double x6 = c1*x5;
    const double x7 = dq[2]*dq[2];
    const double x8 = dq[1]*dq[2];
    const double x9 = 2.0*x8;
    const double x10 = c2*s1;
    const double x11 = s1*x5;
    const double x12 = c1*dq[0];
    const double x13 = dq[1]*x12;
    const double x14 = l3*s23;
    const double x15 = 2.0*x14;
    const double x16 = dq[2]*x12;
    const double x17 = dq[0]*s1;
    out[0] = d2*s1*x0 + 2.0*dq[0]*dq[1]*l2*s2*s1 + 2.0*dq[0]*dq[1]*l3*s1*s23
        + 2.0*dq[0]*dq[2]*l3*s1*s23 - x0*x6 - x1*x2 - x1*x4 - x3*x6 - x6*x7 - x6*x9;
    out[1] = -c1*d2*x0 - 2.0*l2*s2*x13 - x0*x11 - x10*x2 - x10*x4 - x11*x3 - x11*x7 - x11*x9
        - x13*x15 - x15*x16;
    out[2] = s2*x4 + x14*x3 + x14*x7 + x15*x8;
    out[3] = -x13 - x16;
    out[4] = -dq[1]*x17 - dq[2]*x17;
    out[5] = 0.0;
}

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 6x9, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_jacobian_derivatives(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                                  double out[6*ENP3DOF_NQ*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double d2 = p[ENP3DOF_P_D2];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c2*l2;
    const double x1 = c23*l3;
    const double x2 = c1*x1;
    const double x3 = c1*x0 + x2;
    const double x4 = s1*x1;
    const double x5 = s1*x0 + x4;
    const double x6 = l2*s2;
    const double x7 = l3*s23;
    const double x8 = s1*x7;
    const double x9 = s1*x6 + x8;
    const double x10 = c1*x7;
    const double x11 = -c1*x6 - x10;
    const double x12 = -c1;
    const double x13 = -s1;
    const double x14 = -x10;
    const double x15 = -x2;
    const double x16 = -x4;
    out[0] = d2*s1 - x3;
    out[1] = -c1*d2 - x5;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = x9;
    out[7] = x11;
    out[8] = 0.0;
    out[9] = x12;
    out[10] = x13;
    out[11] = 0.0;
    out[12] = x8;
    out[13] = x14;
    out[14] = 0.0;
    out[15] = x12;
    out[16] = x13;
    out[17] = 0.0;
    out[18] = x9;
    out[19] = x11;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
    out[24] = -x3;
    out[25] = -x5;
    out[26] = x6 + x7;
    out[27] = 0.0;
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = x15;
    out[31] = x16;
    out[32] = x7;
    out[33] = 0.0;
    out[34] = 0.0;
    out[35] = 0.0;
    out[36] = x8;
    out[37] = x14;
    out[38] = 0.0;
    out[39] = 0.0;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = x15;
    out[43] = x16;
    out[44] = x7;
    out[45] = 0.0;
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = x15;
    out[49] = x16;
    out[50] = x7;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 13 (add 2, mul 7, div 0, calls 4)
 */
void enp3dof_jacobian_det(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[1])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double c23 = c3*c2 - s3*s2;
    out[0] = l2*l3*s3*(c2*l2 + c23*l3);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 74 (add 25, mul 45, div 0, calls 4)
 */
void enp3dof_mass_matrix(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                         double out[ENP3DOF_NQ*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I1 = p[ENP3DOF_P_I1];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double Jm = p[ENP3DOF_P_JM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = Gr*Gr*Jm;
    const double x1 = h*h;
    const double x2 = I3 + lg3*lg3*m3;
    const double x3 = l2*m3;
    const double x4 = lg3*x3;
    const double x5 = -c3*s3*x2 - s3*x4;
    const double x6 = lg2*lg2;
    const double x7 = c3*x4;
    const double x8 = I2 + l2*l2*m3 + 2.0*x7;
    const double x9 = lg3*m3;
    const double x10 = c2*s3*x9;
    const double x11 = c3*x9;
    const double x12 = -d2*(-s2*(lg2*m2 + x11 + x3) - x10) + h*lg2*m2*s2;
    const double x13 = -d2*(-s2*x11 - x10);
    const double x14 = x0 + x2;
    const double x15 = x2 + x7;
    out[0] = I1 - c2*(-c2*(c3*c3*x2 - m2*(-x1 - x6) + x8) - s2*x5) + d2*d2*(m2 + m3) + 2.0*d2*h*m2
        - s2*(-c2*x5 - s2*(m2*x1 + s3*s3*x2)) + x0;
    out[1] = x12;
    out[2] = x13;
    out[3] = x12;
    out[4] = m2*x6 + x14 + x8;
    out[5] = x15;
    out[6] = x13;
    out[7] = x15;
    out[8] = x14;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 135 (add 32, mul 99, div 0, calls 4)
 */
void enp3dof_coriolis(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                      const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s23 = c3*s2 + c2*s3;
    const double c23 = c3*c2 - s3*s2;
    const double s22 = 2.0*c2*s2;
    const double s223 = c2*s23 + c23*s2;
    const double s33 = 2.0*c3*s3;
    const double c33 = c3*c3 - s3*s3;
    const double s233 = c2*s33 + c33*s2;
    const double c233 = c2*c33 - s2*s33;
    const double s2233 = c2*s233 + c233*s2;
    const double x0 = dq[0]*dq[1];
    const double x1 = I2*s22;
    const double x2 = I3*s2233;
    const double x3 = dq[0]*dq[2];
    const double x4 = s22*x0;
    const double x5 = l2*l2*m3;
    const double x6 = lg2*lg2*m2;
    const double x7 = m3*x0;
    const double x8 = lg3*lg3*s2233;
    const double x9 = m3*x8;
    const double x10 = dq[1]*dq[1];
    const double x11 = dq[2]*dq[2];
    const double x12 = dq[0]*dq[0];
    const double x13 = ((1.0/2.0))*x12;
    const double x14 = s22*x13;
    const double x15 = l2*m3;
    const double x16 = lg3*x15;
    const double x17 = x12*x16;
    const double x18 = s3*x15;
    const double x19 = x13*x2 + x13*x9;
    out[0] = c2*d2*l2*m3*x10 + c2*d2*lg2*m2*x10 + c2*h*lg2*m2*x10 + 2.0*c23*d2*dq[1]*dq[2]*lg3*m3
        + c23*d2*lg3*m3*x10 + c23*d2*lg3*m3*x11 + dq[0]*dq[2]*l2*lg3*m3*(-s3 - s223)
        - 2.0*l2*lg3*s223*x7 - x0*x1 - x0*x2 - x2*x3 - x3*x9 - x4*x5 - x4*x6 - x7*x8;
    out[1] = -2.0*dq[1]*dq[2]*s3*x16 - lg3*x11*x18 + s223*x17 + x1*x13 + x14*x5 + x14*x6 + x19;
    out[2] = lg3*x10*x18 + x17*(((1.0/2.0))*s3 + ((1.0/2.0))*s223) + x19;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 124 (add 32, mul 88, div 0, calls 4)
 */
void enp3dof_coriolis_matrix(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                             const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s23 = c3*s2 + c2*s3;
    const double c23 = c3*c2 - s3*s2;
    const double s22 = 2.0*c2*s2;
    const double s223 = c2*s23 + c23*s2;
    const double s33 = 2.0*c3*s3;
    const double c33 = c3*c3 - s3*s3;
    const double s233 = c2*s33 + c33*s2;
    const double c233 = c2*c33 - s2*s33;
    const double s2233 = c2*s233 + c233*s2;
    const double x0 = ((1.0/2.0))*dq[1];
    const double x1 = I2*s22;
    const double x2 = I3*s2233;
    const double x3 = ((1.0/2.0))*x2;
    const double x4 = l2*lg3*m3;
    const double x5 = s223*x4;
    const double x6 = s22*x0;
    const double x7 = l2*l2*m3;
    const double x8 = lg2*lg2*m2;
    const double x9 = lg3*lg3*m3*s2233;
    const double x10 = ((1.0/2.0))*s3 + ((1.0/2.0))*s223;
    const double x11 = -x10;
    const double x12 = ((1.0/2.0))*dq[0];
    const double x13 = s22*x12;
    const double x14 = dq[0]*x3;
    const double x15 = x12*x9;
    const double x16 = x14 + x15;
    const double x17 = dq[0]*x5 + x1*x12 + x13*x7 + x13*x8 + x16;
    const double x18 = dq[0]*x4;
    const double x19 = dq[2]*s3*x4;
    const double x20 = dq[1]*s3*x4;
    const double x21 = c23*d2*lg3*m3;
    out[0] = -dq[1]*x5 + dq[2]*l2*lg3*m3*x11 - dq[2]*x3 - (1.0/2.0)*dq[2]*x9 - x0*x1 - x0*x2 - x0*x9
        - x6*x7 - x6*x8;
    out[1] = x17;
    out[2] = x10*x18 + x16;
    out[3] = c2*d2*dq[1]*l2*m3 + c2*d2*dq[1]*lg2*m2 + c2*dq[1]*h*lg2*m2 + c23*d2*dq[1]*lg3*m3
        + c23*d2*dq[2]*lg3*m3 - x17;
    out[4] = -x19;
    out[5] = x20;
    out[6] = dq[1]*x21 + dq[2]*x21 + x11*x18 - x14 - x15;
    out[7] = -x19 - x20;
    out[8] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 17 (add 3, mul 10, div 0, calls 4)
 */
void enp3dof_gravity(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                     double out[ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double g0 = p[ENP3DOF_P_G0];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double c23 = c2*c3 - s2*s3;
    const double x0 = c2*g0;
    const double x1 = c23*g0*lg3*m3;
    out[0] = 0.0;
    out[1] = -l2*m3*x0 - lg2*m2*x0 - x1;
    out[2] = -x1;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 5 (add 0, mul 5, div 0, calls 0)
 */
void enp3dof_friction(const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                      double out[ENP3DOF_NQ])
{
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    const double x0 = Bm*Gr*Gr;
    out[0] = dq[0]*x0;
    out[1] = dq[1]*x0;
    out[2] = dq[2]*x0;
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 136 (add 45, mul 87, div 0, calls 4)
 */
void enp3dof_bias(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                  const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double g0 = p[ENP3DOF_P_G0];
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = Gr*Gr;
    const double x1 = -c2*g0;
    const double x2 = dq[0]*dq[0];
    const double x3 = c2*s2*x2;
    const double x4 = m2*(lg2*x3 + x1);
    const double x5 = dq[0]*s2;
    const double x6 = c3*x5;
    const double x7 = c2*dq[0];
    const double x8 = s3*x7;
    const double x9 = -x6 - x8;
    const double x10 = dq[1] + dq[2];
    const double x11 = dq[1]*x6 + dq[1]*x8 - dq[2]*x9;
    const double x12 = d2*x2;
    const double x13 = 2.0*dq[1]*x5;
    const double x14 = m3*(-l2*x13 + lg3*x10*x9 - lg3*x11 - x12);
    const double x15 = -I3*x10*x9 + I3*x11 - lg3*x14;
    const double x16 = g0*s2;
    const double x17 = c2*c2*x2;
    const double x18 = dq[1]*lg2;
    const double x19 = h*x5 + x18;
    const double x20 = m2*(dq[0]*dq[1]*h*s2 - dq[1]*x19 - lg2*x17 - x16);
    const double x21 = l2*x3 + x1;
    const double x22 = -c3*x7 + dq[0]*s3*s2;
    const double x23 = -dq[1]*dq[1]*l2 - l2*x17 - x16;
    const double x24 = c3*x23 - lg3*x10*x10 - lg3*x22*x22 + s3*x21;
    const double x25 = m3*s3;
    const double x26 = x22*x9;
    const double x27 = c3*x21 + lg3*x26 - s3*x23;
    const double x28 = c3*m3;
    const double x29 = x24*x25 + x27*x28;
    const double x30 = Bm*x0;
    const double x31 = I3*x26 + lg3*m3*x27;
    out[0] = Bm*dq[0]*x0 - c2*(I2*x13 + c3*x15 + h*x20 - l2*x14 - lg2*m2*(-h*x17 - x12 - x18*x5
        - x19*x5)) - d2*(c2*(x20 + x24*x28 - x25*x27) - s2*(x29 + x4)) - s2*(-h*x4 - s3*x15);
    out[1] = I2*x3 + dq[1]*x30 + l2*x29 + lg2*x4 + x31;
    out[2] = dq[2]*x30 + x31;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 202 (add 70, mul 128, div 0, calls 4)
 */
void enp3dof_mass_matrix_bias(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                              const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*(ENP3DOF_NQ+1)])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I1 = p[ENP3DOF_P_I1];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double g0 = p[ENP3DOF_P_G0];
    const double Jm = p[ENP3DOF_P_JM];
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = Gr*Gr;
    const double x1 = Jm*x0;
    const double x2 = h*h;
    const double x3 = I3 + lg3*lg3*m3;
    const double x4 = l2*m3;
    const double x5 = lg3*x4;
    const double x6 = -c3*s3*x3 - s3*x5;
    const double x7 = lg2*lg2;
    const double x8 = c3*x5;
    const double x9 = I2 + l2*l2*m3 + 2.0*x8;
    const double x10 = lg3*m3;
    const double x11 = c2*s3*x10;
    const double x12 = lg2*m2;
    const double x13 = c3*x10;
    const double x14 = -d2*(-s2*(x12 + x13 + x4) - x11) + h*lg2*m2*s2;
    const double x15 = -d2*(-s2*x13 - x11);
    const double x16 = x1 + x3;
    const double x17 = x3 + x8;
    const double x18 = -c2*g0;
    const double x19 = dq[0]*dq[0];
    const double x20 = c2*s2*x19;
    const double x21 = lg2*x20 + x18;
    const double x22 = m2*x21;
    const double x23 = dq[0]*s2;
    const double x24 = c3*x23;
    const double x25 = c2*dq[0];
    const double x26 = s3*x25;
    const double x27 = -x24 - x26;
    const double x28 = dq[1] + dq[2];
    const double x29 = dq[1]*x24 + dq[1]*x26 - dq[2]*x27;
    const double x30 = d2*x19;
    const double x31 = 2.0*dq[1]*x23;
    const double x32 = -l2*x31 + lg3*x27*x28 - lg3*x29 - x30;
    const double x33 = -I3*x27*x28 + I3*x29 - x10*x32;
    const double x34 = g0*s2;
    const double x35 = c2*c2*x19;
    const double x36 = dq[1]*lg2;
    const double x37 = h*x23 + x36;
    const double x38 = m2*(dq[0]*dq[1]*h*s2 - dq[1]*x37 - lg2*x35 - x34);
    const double x39 = l2*x20 + x18;
    const double x40 = -c3*x25 + dq[0]*s3*s2;
    const double x41 = -dq[1]*dq[1]*l2 - l2*x35 - x34;
    const double x42 = c3*x41 - lg3*x28*x28 - lg3*x40*x40 + s3*x39;
    const double x43 = m3*s3;
    const double x44 = x27*x40;
    const double x45 = c3*x39 + lg3*x44 - s3*x41;
    const double x46 = c3*m3;
    const double x47 = x42*x43 + x45*x46;
    const double x48 = Bm*x0;
    const double x49 = I3*x44 + x10*x45;
    out[0] = I1 - c2*(-c2*(c3*c3*x3 - m2*(-x2 - x7) + x9) - s2*x6) + d2*d2*(m2 + m3) + 2.0*d2*h*m2
        - s2*(-c2*x6 - s2*(m2*x2 + s3*s3*x3)) + x1;
    out[1] = x14;
    out[2] = x15;
    out[3] = x14;
    out[4] = m2*x7 + x16 + x9;
    out[5] = x17;
    out[6] = x15;
    out[7] = x17;
    out[8] = x16;
    out[9] = Bm*dq[0]*x0 - c2*(I2*x31 + c3*x33 + h*x38 - x12*(-h*x35 - x23*x36 - x23*x37 - x30)
        - x32*x4) - d2*(c2*(x38 + x42*x46 - x43*x45) - s2*(x22 + x47)) - s2*(-h*x22 - s3*x33);
    out[10] = I2*x20 + dq[1]*x48 + l2*x47 + x12*x21 + x49;
    out[11] = dq[2]*x48 + x49;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 172 (add 63, mul 105, div 0, calls 4)
 */
void enp3dof_inverse_dynamics(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                              const double ddq[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                              double out[ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I1 = p[ENP3DOF_P_I1];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double g0 = p[ENP3DOF_P_G0];
    const double Jm = p[ENP3DOF_P_JM];
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = Gr*Gr;
    const double x1 = Bm*x0;
    const double x2 = Jm*x0;
    const double x3 = ddq[0]*s2;
    const double x4 = dq[0]*dq[1];
    const double x5 = c2*x4;
    const double x6 = -x3 - x5;
    const double x7 = dq[0]*dq[0];
    const double x8 = c2*s2*x7;
    const double x9 = -c2*g0 + d2*x3;
    const double x10 = m2*(ddq[1]*lg2 - h*x5 - h*x6 + lg2*x8 + x9);
    const double x11 = dq[0]*s2;
    const double x12 = c2*dq[0];
    const double x13 = -c3*x11 - s3*x12;
    const double x14 = dq[1] + dq[2];
    const double x15 = c2*ddq[0];
    const double x16 = dq[0]*dq[1]*s2 - x15;
    const double x17 = c3*x16 - dq[2]*x13 - s3*x6;
    const double x18 = d2*x7;
    const double x19 = s2*x4;
    const double x20 = m3*(-l2*x16 - l2*x19 + lg3*x13*x14 - lg3*x17 - x18);
    const double x21 = -I3*x13*x14 + I3*x17 - lg3*x20;
    const double x22 = dq[1]*lg2 + h*x11;
    const double x23 = c2*c2*x7;
    const double x24 = d2*x15 + g0*s2;
    const double x25 = m2*(-dq[1]*x22 + h*x16 - lg2*x23 - x24);
    const double x26 = -c3*x12 + dq[0]*s3*s2;
    const double x27 = ddq[1]*l2 + l2*x8 + x9;
    const double x28 = -dq[1]*dq[1]*l2 - l2*x23 - x24;
    const double x29 = c3*x28 - lg3*x14*x14 - lg3*x26*x26 + s3*x27;
    const double x30 = m3*s3;
    const double x31 = ddq[1] + ddq[2];
    const double x32 = x13*x26;
    const double x33 = c3*x27 + lg3*x31 + lg3*x32 - s3*x28;
    const double x34 = c3*m3;
    const double x35 = x29*x30 + x33*x34;
    const double x36 = I3*x31 + I3*x32 + lg3*m3*x33;
    out[0] = I1*ddq[0] - c2*(I2*x16 + I2*x19 + c3*x21 + h*x25 - l2*x20 - lg2*m2*(-h*x23 - lg2*x16
        - x11*x22 - x18)) - d2*(c2*(x25 + x29*x34 - x30*x33) - s2*(x10 + x35)) + ddq[0]*x2
        + dq[0]*x1 - s2*(-h*x10 - s3*x21);
    out[1] = I2*ddq[1] + I2*x8 + ddq[1]*x2 + dq[1]*x1 + l2*x35 + lg2*x10 + x36;
    out[2] = ddq[2]*x2 + dq[2]*x1 + x36;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 475 (add 170, mul 301, div 0, calls 4)
 */
void enp3dof_inverse_dynamics_derivatives(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                                          const double ddq[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                                          double out[ENP3DOF_NQ*2*ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double g0 = p[ENP3DOF_P_G0];
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = s2*s2;
    const double x2 = x0*x1;
    const double x3 = dq[0]*dq[1];
    const double x4 = s2*x3;
    const double x5 = c2*ddq[0];
    const double x6 = dq[0]*dq[1]*s2 - x5;
    const double x7 = c2*c2;
    const double x8 = x0*x7;
    const double x9 = d2*x5 + g0*s2;
    const double x10 = -h*x6 + lg2*x8 + x9;
    const double x11 = m2*(h*x4 - lg2*x2 + x10);
    const double x12 = c3*c2;
    const double x13 = dq[0]*x12;
    const double x14 = dq[0]*s3*s2 - x13;
    const double x15 = dq[1] + dq[2];
    const double x16 = x14*x15;
    const double x17 = I3*x16;
    const double x18 = ddq[0]*s2;
    const double x19 = c2*x3;
    const double x20 = x18 + x19;
    const double x21 = dq[2]*x14 + s3*x6;
    const double x22 = c3*x20 - x21;
    const double x23 = m3*(-l2*x19 - l2*x20 + lg3*x14*x15 - lg3*x22);
    const double x24 = I3*x22 - lg3*x23 - x17;
    const double x25 = -x20;
    const double x26 = c2*s2*x0;
    const double x27 = lg2*x26;
    const double x28 = -c2*g0 + d2*x18;
    const double x29 = -h*x19 + x28;
    const double x30 = m2*(ddq[1]*lg2 - h*x25 + x27 + x29);
    const double x31 = c3*s2;
    const double x32 = dq[0]*x31;
    const double x33 = c2*s3;
    const double x34 = dq[0]*x33 + x32;
    const double x35 = -x34;
    const double x36 = I3*x35;
    const double x37 = c3*x6 - dq[2]*x35 - s3*x25;
    const double x38 = d2*x0;
    const double x39 = m3*(-l2*x4 - l2*x6 + lg3*x15*x35 - lg3*x37 - x38);
    const double x40 = I3*x37 - lg3*x39 - x15*x36;
    const double x41 = s3*x40;
    const double x42 = dq[1]*lg2;
    const double x43 = dq[0]*h;
    const double x44 = s2*x43;
    const double x45 = x42 + x44;
    const double x46 = c2*dq[0];
    const double x47 = lg2*m2;
    const double x48 = m2*(h*x20 + 2.0*x27 + x29);
    const double x49 = m2*(-dq[1]*x45 - x10);
    const double x50 = s2*x45;
    const double x51 = c3*x40;
    const double x52 = l2*x26;
    const double x53 = ddq[1]*l2 + x28 + x52;
    const double x54 = lg3*x35;
    const double x55 = l2*x8 + x9;
    const double x56 = -dq[1]*dq[1]*l2 - x55;
    const double x57 = s3*x56;
    const double x58 = c3*x53 + lg3*(ddq[1] + ddq[2]) + x14*x54 - x57;
    const double x59 = c3*m3;
    const double x60 = x14*x14;
    const double x61 = lg3*x60;
    const double x62 = c3*x56 + s3*x53 - x61;
    const double x63 = -lg3*x15*x15 + x62;
    const double x64 = m3*s3;
    const double x65 = x58*x59 + x63*x64;
    const double x66 = x28 + 2.0*x52;
    const double x67 = 2.0*dq[0]*s3*s2 - 2.0*x13;
    const double x68 = lg3*x34;
    const double x69 = x67*x68;
    const double x70 = -l2*x2 + x55;
    const double x71 = c3*x66 + s3*x70 - x69;
    const double x72 = c3*x70 - s3*x66 + x34*x54 + x61;
    const double x73 = -x58*x64 + x59*x63;
    const double x74 = x59*x72 + x64*x71;
    const double x75 = lg3*m3;
    const double x76 = I3*x34*x35 + I3*x60;
    const double x77 = x72*x75 + x76;
    const double x78 = -c3*x25 - x21;
    const double x79 = lg3*x16 - lg3*x78;
    const double x80 = I3*x78 - x17 - x75*x79;
    const double x81 = l2*m3;
    const double x82 = lg3*x34*x35 - x62;
    const double x83 = c3*x53 - x57 - x69;
    const double x84 = x59*x82 + x64*x83 + x73;
    const double x85 = x75*x82 + x76;
    const double x86 = Gr*Gr;
    const double x87 = 2.0*c2;
    const double x88 = -x31 - x33;
    const double x89 = dq[1]*x31 + dq[1]*x33 - dq[2]*x88;
    const double x90 = 2.0*dq[0];
    const double x91 = d2*x90;
    const double x92 = 2.0*dq[1];
    const double x93 = -l2*s2*x92 + lg3*x15*x88 - lg3*x89 - x91;
    const double x94 = -I3*x15*x88 + I3*x89 - x75*x93;
    const double x95 = 2.0*x43*x7;
    const double x96 = 2.0*s2*x46;
    const double x97 = c3*l2;
    const double x98 = x7*x90;
    const double x99 = s3*s2 - x12;
    const double x100 = 2.0*c2*dq[0]*l2*s3*s2 - lg3*x67*x99 - x97*x98;
    const double x101 = l2*s3;
    const double x102 = x14*x88;
    const double x103 = l2*x32*x87 + lg3*x102 + x101*x98 + x54*x99;
    const double x104 = x100*x64 + x103*x59;
    const double x105 = lg2*lg2;
    const double x106 = 2.0*m2;
    const double x107 = I3*x102 + x103*x75 + x36*x99;
    const double x108 = s2*x90;
    const double x109 = -l2*x108 + lg3*x35 - x68;
    const double x110 = -I3*x34 + x36;
    const double x111 = -x109*x75 - x110;
    const double x112 = 2.0*dq[2] + x92;
    const double x113 = lg3*x112;
    const double x114 = -x113 - x92*x97;
    const double x115 = x101*x59*x92 + x114*x64;
    const double x116 = x106*x42;
    const double x117 = Bm*x86;
    const double x118 = l2*x64;
    const double x119 = lg3*x118*x92;
    const double x120 = x54 - x68;
    const double x121 = -x110 - x120*x75;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = -c2*(-h*x30 - x41) - c2*(I2*x19 + I2*x20 + c3*x24 + h*x48 - l2*x23 - x47*(c2*h*s2*x0
        - lg2*x20 - x45*x46)) - d2*(-c2*(x30 + x65) + c2*(x48 + x59*x71 - x64*x72) - s2*(x11 + x74)
        - s2*(x49 + x73)) - s2*(-h*x11 - s3*x24) + s2*(I2*x4 + I2*x6 + h*x49 - l2*x39
        - x47*(-dq[0]*x50 - h*x8 - lg2*x6 - x38) + x51);
    out[4] = -I2*x2 + I2*x8 + l2*x74 + lg2*x11 + x77;
    out[5] = x77;
    out[6] = -c2*(c3*x80 - x41 - x79*x81) - d2*(c2*(c3*m3*x83 - x64*x82 - x65) - s2*x84)
        - s2*(-s3*x80 - x51);
    out[7] = l2*x84 + x85;
    out[8] = x85;
    out[9] = Bm*x86 - c2*(2.0*I2*dq[1]*s2 + c3*x94 - x47*x95 - x47*(-s2*x42 - x1*x43 - x50 - x91
        - x95) - x81*x93) - d2*(c2*(c3*m3*x100 - x103*x64 - x47*x98) - s2*(x104 + x47*x96))
        - s2*(-s3*x94 - x44*x47*x87);
    out[10] = I2*x96 + l2*x104 + s2*x105*x106*x46 + x107;
    out[11] = x107;
    out[12] = -c2*(I2*x108 + c3*x111 - h*x116 + m2*x105*x108 - x109*x81) - d2*(c2*(c3*m3*x114
        - s3*s3*x81*x92 - x116) - s2*x115) + s3*s2*x111;
    out[13] = l2*x115 + x117 + x119;
    out[14] = x119;
    out[15] = -c2*(c3*x121 - x120*x81) - d2*(lg3*m3*s3*s2*x112 - m3*x113*x12) + s3*s2*x121;
    out[16] = -x113*x118;
    out[17] = x117;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 133 (add 40, mul 89, div 0, calls 4)
 */
void enp3dof_kinetic_energy(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                            const double p[ENP3DOF_NP], double out[1])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I1 = p[ENP3DOF_P_I1];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double Jm = p[ENP3DOF_P_JM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s23 = c3*s2 + c2*s3;
    const double c23 = c3*c2 - s3*s2;
    const double c22 = c2*c2 - s2*s2;
    const double c223 = c2*c23 - s2*s23;
    const double s33 = 2.0*c3*s3;
    const double c33 = c3*c3 - s3*s3;
    const double s233 = c2*s33 + c33*s2;
    const double c233 = c2*c33 - s2*s33;
    const double c2233 = c2*c233 - s2*s233;
    const double x0 = dq[1]*dq[2];
    const double x1 = dq[0]*dq[0];
    const double x2 = ((1.0/2.0))*x1;
    const double x3 = dq[1]*dq[1];
    const double x4 = ((1.0/2.0))*x3;
    const double x5 = ((1.0/2.0))*dq[2]*dq[2];
    const double x6 = d2*m2;
    const double x7 = lg3*lg3;
    const double x8 = m3*x7;
    const double x9 = l2*m3;
    const double x10 = lg3*x9;
    const double x11 = c3*x10;
    const double x12 = d2*dq[0];
    const double x13 = dq[1]*s2;
    const double x14 = dq[0]*lg2*x13;
    const double x15 = lg3*m3*s23*x12;
    const double x16 = Gr*Gr*Jm;
    const double x17 = d2*d2;
    const double x18 = m2*x2;
    const double x19 = l2*l2;
    const double x20 = m3*x4;
    const double x21 = lg2*lg2*m2;
    const double x22 = x1*(((1.0/4.0))*c22 + (1.0/4.0));
    const double x23 = x1*(((1.0/4.0))*c2233 + (1.0/4.0));
    out[0] = I1*x2 + I2*x22 + I2*x4 + I3*x0 + I3*x23 + I3*x4 + I3*x5 + dq[1]*x15 + dq[2]*x15
        + h*h*x18 + h*m2*x14 + h*x1*x6 + m3*x17*x2 + m3*x19*x22 + x0*x11 + x0*x8
        + x1*x10*(((1.0/2.0))*c3 + ((1.0/2.0))*c223) + x11*x3 + x12*x13*x9 + x14*x6 + x16*x2
        + x16*x4 + x16*x5 + x17*x18 + x19*x20 + x20*x7 + x21*x22 + x21*x4 + x23*x8 + x5*x8;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 34 (add 10, mul 20, div 0, calls 4)
 */
void enp3dof_potential_energy(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                              double out[1])
{
    const double l0 = p[ENP3DOF_P_L0];
    const double l1 = p[ENP3DOF_P_L1];
    const double l2 = p[ENP3DOF_P_L2];
    const double m1 = p[ENP3DOF_P_M1];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg1 = p[ENP3DOF_P_LG1];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double g0 = p[ENP3DOF_P_G0];
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double x0 = g0*l0;
    const double x1 = g0*l1;
    const double x2 = g0*s2;
    out[0] = -g0*lg1*m1 - g0*lg3*m3*s23 - l2*m3*x2 - lg2*m2*x2 + m1*x0 + m1*x1 + m2*x0 + m2*x1
        + m3*x0 + m3*x1;
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void enp3dof_drive_constants(const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*6])
{
    const double Kt = p[ENP3DOF_P_KT];
    const double Ra = p[ENP3DOF_P_RA];
    const double La = p[ENP3DOF_P_LA];
    const double Gr = p[ENP3DOF_P_GR];
    out[0] = Gr;
    out[1] = Gr;
    out[2] = Gr;
    out[3] = Kt;
    out[4] = Kt;
    out[5] = Kt;
    out[6] = Kt;
    out[7] = Kt;
    out[8] = Kt;
    out[9] = Ra;
    out[10] = Ra;
    out[11] = Ra;
    out[12] = La;
    out[13] = La;
    out[14] = La;
    out[15] = (3.0/2.0);
    out[16] = (3.0/2.0);
    out[17] = (3.0/2.0);
}

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter ENP3DOF_REG_* = j (the table above)
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x36, column-major (element (i, j) at out[i + 3*j])
 *   operations: 273 (add 104, mul 165, div 0, calls 4)
 */
void enp3dof_regressor(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                       const double ddq[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                       double out[ENP3DOF_NQ*ENP3DOF_NR])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double g0 = p[ENP3DOF_P_G0];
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
    const double x24 = l2*s2*x17 + l2*x23 + x7;
    const double x25 = -x24;
    const double x26 = d2*x19 + ddq[1]*l2 + l2*x9 - x3;
    const double x27 = -l2*x11 - l2*x13 - x1;
    const double x28 = c3*x27 + s3*x26;
    const double x29 = c3*x28;
    const double x30 = c3*x26 - s3*x27;
    const double x31 = s3*x28;
    const double x32 = c3*x30 + x31;
    const double x33 = dq[1] + dq[2];
    const double x34 = c3*dq[0];
    const double x35 = dq[0]*s3;
    const double x36 = c2*x35 + s2*x34;
    const double x37 = -x36;
    const double x38 = x33*x37;
    const double x39 = c3*x23;
    const double x40 = s3*x21;
    const double x41 = dq[2]*x37;
    const double x42 = -x39 + x40 + x41;
    const double x43 = x38 + x42;
    const double x44 = c2*x34 - s2*x35;
    const double x45 = ddq[1] + ddq[2];
    const double x46 = -x37*x44 + x45;
    const double x47 = x33*x33;
    const double x48 = -x44;
    const double x49 = x44*x48 - x47;
    const double x50 = c3*x46 + s3*x49;
    const double x51 = -x33;
    const double x52 = c3*x21 + dq[2]*x48 + s3*x23;
    const double x53 = -x37*x37;
    const double x54 = x33*x51 + x53;
    const double x55 = x37*x48;
    const double x56 = -x55;
    const double x57 = x45 + x56;
    const double x58 = -x57;
    const double x59 = c3*x54 + s3*x58;
    const double x60 = -x30;
    const double x61 = x48*x48;
    const double x62 = -x33*x36 - x42;
    const double x63 = -x33*x48 + x52;
    const double x64 = -x63;
    const double x65 = c3*x64 + s3*x62;
    const double x66 = c3*x38;
    const double x67 = s3*x38;
    const double x68 = x33*x48;
    const double x69 = x52 + x68;
    const double x70 = -x43;
    const double x71 = -x53 - x61;
    const double x72 = x47 + x53;
    const double x73 = x45 + x55;
    const double x74 = -s3*x68;
    const double x75 = -x42;
    const double x76 = c3*x68;
    const double x77 = -x47 + x61;
    const double x78 = x38 + x39 - x40 - x41;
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
    out[27] = ddq[0];
    out[28] = 0.0;
    out[29] = 0.0;
    out[30] = -d2*(-s2*x5 + x2);
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = -c2*x7 - d2*(c2*(-x11 - x13) - x10);
    out[34] = x5;
    out[35] = 0.0;
    out[36] = -d2*(c2*x14 - s2*(-x11 - x16)) + s2*x7;
    out[37] = x1;
    out[38] = 0.0;
    out[39] = -d2*(-ddq[0]*x12 - ddq[0]*x15) - s2*x4 - x2;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = -s2*x21 + x18;
    out[43] = -x9;
    out[44] = 0.0;
    out[45] = -c2*(-x19 - 2.0*x20) - s2*(2.0*dq[0]*dq[1]*s2 - x0);
    out[46] = -x13 + x16;
    out[47] = 0.0;
    out[48] = -c2*(-x16 - x22) - x10;
    out[49] = -x19;
    out[50] = 0.0;
    out[51] = -c2*x23 - x18;
    out[52] = x9;
    out[53] = 0.0;
    out[54] = c2*x14 - s2*(x13 + x22);
    out[55] = -x0;
    out[56] = 0.0;
    out[57] = 0.0;
    out[58] = ddq[1];
    out[59] = 0.0;
    out[60] = c2*l2*x25 - d2*(c2*(-s3*x30 + x29) - s2*x32);
    out[61] = l2*x32;
    out[62] = 0.0;
    out[63] = -c2*(c3*x24 - l2*x43) - d2*(c2*(c3*x49 - s3*x46) - s2*x50) + s3*s2*x24;
    out[64] = l2*x50 + x30;
    out[65] = x30;
    out[66] = -c3*s2*x25 - c2*(-l2*(-x48*x51 + x52) + s3*x25) - d2*(c2*(c3*x58 - s3*x54) - s2*x59);
    out[67] = l2*x59 - x28;
    out[68] = -x28;
    out[69] = -c2*(-l2*(x36*x37 - x61) + s3*x60 + x29) - d2*(c2*(c3*x62 - s3*x64) - s2*x65)
        - s2*(c3*x60 - x31);
    out[70] = l2*x65;
    out[71] = 0.0;
    out[72] = -c2*(s3*x52 + x66) - s2*(c3*x52 - x67);
    out[73] = x56;
    out[74] = x56;
    out[75] = -c2*(c3*x69 + s3*x70) - s2*(c3*x70 - s3*x69);
    out[76] = x71;
    out[77] = x71;
    out[78] = -c2*(c3*x72 + s3*x73) - s2*(c3*x73 - s3*x72);
    out[79] = x63;
    out[80] = x63;
    out[81] = -c2*(c3*x75 + x74) - s2*(-s3*x75 - x76);
    out[82] = x55;
    out[83] = x55;
    out[84] = -c2*(c3*x57 + s3*x77) - s2*(c3*x77 - s3*x57);
    out[85] = x78;
    out[86] = x78;
    out[87] = -c2*(-x66 - x74) - s2*(x67 + x76);
    out[88] = x45;
    out[89] = x45;
    out[90] = ddq[0];
    out[91] = 0.0;
    out[92] = 0.0;
    out[93] = dq[0];
    out[94] = 0.0;
    out[95] = 0.0;
    out[96] = 0.0;
    out[97] = ddq[1];
    out[98] = 0.0;
    out[99] = 0.0;
    out[100] = dq[1];
    out[101] = 0.0;
    out[102] = 0.0;
    out[103] = 0.0;
    out[104] = ddq[2];
    out[105] = 0.0;
    out[106] = 0.0;
    out[107] = dq[2];
}

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter ENP3DOF_BASE_* = j (the table above)
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x19, column-major (element (i, j) at out[i + 3*j])
 *   operations: 214 (add 82, mul 128, div 0, calls 4)
 */
void enp3dof_base_regressor(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                            const double ddq[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                            double out[ENP3DOF_NQ*ENP3DOF_NB])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double g0 = p[ENP3DOF_P_G0];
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
    const double x18 = l2*s2*x12 + l2*x17 + x1;
    const double x19 = c3*x17;
    const double x20 = s3*x15;
    const double x21 = c3*dq[0];
    const double x22 = dq[0]*s3;
    const double x23 = -c2*x22 - s2*x21;
    const double x24 = dq[2]*x23;
    const double x25 = dq[1] + dq[2];
    const double x26 = x23*x25;
    const double x27 = -x19 + x20 + x24 + x26;
    const double x28 = c2*x21 - s2*x22;
    const double x29 = ddq[1] + ddq[2];
    const double x30 = -x23*x28 + x29;
    const double x31 = x25*x25;
    const double x32 = -x28;
    const double x33 = x28*x32 - x31;
    const double x34 = c3*x30 + s3*x33;
    const double x35 = d2*x13 + ddq[1]*l2 + l2*x3 - x7;
    const double x36 = -l2*x5 - l2*x6 - x11;
    const double x37 = c3*x35 - s3*x36;
    const double x38 = -x18;
    const double x39 = -x25;
    const double x40 = c3*x15 + dq[2]*x32 + s3*x17;
    const double x41 = -x23*x23;
    const double x42 = x25*x39 + x41;
    const double x43 = x23*x32;
    const double x44 = -x43;
    const double x45 = x29 + x44;
    const double x46 = -x45;
    const double x47 = c3*x42 + s3*x46;
    const double x48 = c3*x36 + s3*x35;
    const double x49 = c3*x26;
    const double x50 = s3*x26;
    const double x51 = x25*x32;
    const double x52 = x40 + x51;
    const double x53 = -x27;
    const double x54 = x32*x32;
    const double x55 = -x41 - x54;
    const double x56 = x31 + x41;
    const double x57 = x29 + x43;
    const double x58 = x40 - x51;
    const double x59 = -x31 + x54;
    const double x60 = x19 - x20 - x24 + x26;
    out[0] = ddq[0];
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = -c2*x1 - d2*(c2*(-x5 - x6) - x4);
    out[4] = d2*ddq[0]*s2 - x7;
    out[5] = 0.0;
    out[6] = -d2*(c2*x8 - s2*(-x5 - x9)) + s2*x1;
    out[7] = x11;
    out[8] = 0.0;
    out[9] = -s2*x15 + x12*x2;
    out[10] = -x3;
    out[11] = 0.0;
    out[12] = -c2*(-x13 - 2.0*x14) - s2*(2.0*dq[0]*dq[1]*s2 - x10);
    out[13] = -x6 + x9;
    out[14] = 0.0;
    out[15] = -c2*(-x16 - x9) - x4;
    out[16] = -x13;
    out[17] = 0.0;
    out[18] = c2*x8 - s2*(x16 + x6);
    out[19] = -x10;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = ddq[1];
    out[23] = 0.0;
    out[24] = -c2*(c3*x18 - l2*x27) - d2*(c2*(c3*x33 - s3*x30) - s2*x34) + s3*s2*x18;
    out[25] = l2*x34 + x37;
    out[26] = x37;
    out[27] = -c3*s2*x38 - c2*(-l2*(-x32*x39 + x40) + s3*x38) - d2*(c2*(c3*x46 - s3*x42) - s2*x47);
    out[28] = l2*x47 - x48;
    out[29] = -x48;
    out[30] = -c2*(s3*x40 + x49) - s2*(c3*x40 - x50);
    out[31] = x44;
    out[32] = x44;
    out[33] = -c2*(c3*x52 + s3*x53) - s2*(c3*x53 - s3*x52);
    out[34] = x55;
    out[35] = x55;
    out[36] = -c2*(c3*x56 + s3*x57) - s2*(c3*x57 - s3*x56);
    out[37] = x58;
    out[38] = x58;
    out[39] = -c2*(c3*x45 + s3*x59) - s2*(c3*x59 - s3*x45);
    out[40] = x60;
    out[41] = x60;
    out[42] = -c2*(s3*x25*x32 - x49) - s2*(c3*x51 + x50);
    out[43] = x29;
    out[44] = x29;
    out[45] = dq[0];
    out[46] = 0.0;
    out[47] = 0.0;
    out[48] = 0.0;
    out[49] = dq[1];
    out[50] = 0.0;
    out[51] = 0.0;
    out[52] = 0.0;
    out[53] = ddq[2];
    out[54] = 0.0;
    out[55] = 0.0;
    out[56] = dq[2];
}

void enp3dof_manipulability(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[1])
{
    static const int rows[ENP3DOF_NTASK] = { 0, 1, 2 };
    double jac[6 * ENP3DOF_NQ];
    double gram[ENP3DOF_NTASK * ENP3DOF_NTASK];
    double w = 1.0;
    int i;
    enp3dof_jacobian(q, p, jac);
    robogen_row_gram(ENP3DOF_NTASK, rows, ENP3DOF_NQ, jac, 0.0, gram);
    if (robogen_cholesky(ENP3DOF_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < ENP3DOF_NTASK; ++i) {
        w *= gram[i + ENP3DOF_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, base to tip
 * (3 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void enp3dof_forward_dynamics_unchecked(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                                               const double tau[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                                               double out[ENP3DOF_NQ], double pivots[ENP3DOF_NQ])
{
    const double l2 = p[ENP3DOF_P_L2];
    const double d2 = p[ENP3DOF_P_D2];
    const double h = p[ENP3DOF_P_H];
    const double m2 = p[ENP3DOF_P_M2];
    const double m3 = p[ENP3DOF_P_M3];
    const double lg2 = p[ENP3DOF_P_LG2];
    const double lg3 = p[ENP3DOF_P_LG3];
    const double I1 = p[ENP3DOF_P_I1];
    const double I2 = p[ENP3DOF_P_I2];
    const double I3 = p[ENP3DOF_P_I3];
    const double g0 = p[ENP3DOF_P_G0];
    const double Jm = p[ENP3DOF_P_JM];
    const double Bm = p[ENP3DOF_P_BM];
    const double Gr = p[ENP3DOF_P_GR];
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = Gr*Gr;
    const double x1 = Jm*x0;
    const double x2 = h*h;
    const double x3 = I3 + lg3*lg3*m3;
    const double x4 = l2*m3;
    const double x5 = lg3*x4;
    const double x6 = -c3*s3*x3 - s3*x5;
    const double x7 = lg2*lg2;
    const double x8 = c3*x5;
    const double x9 = I2 + l2*l2*m3 + 2.0*x8;
    const double x10 = lg3*m3;
    const double x11 = c2*s3*x10;
    const double x12 = lg2*m2;
    const double x13 = c3*x10;
    const double x14 = -d2*(-s2*(x12 + x13 + x4) - x11) + h*lg2*m2*s2;
    const double x15 = -d2*(-s2*x13 - x11);
    const double x16 = x1 + x3;
    const double x17 = x3 + x8;
    const double x18 = -c2*g0;
    const double x19 = dq[0]*dq[0];
    const double x20 = c2*s2*x19;
    const double x21 = lg2*x20 + x18;
    const double x22 = m2*x21;
    const double x23 = dq[0]*s2;
    const double x24 = c3*x23;
    const double x25 = c2*dq[0];
    const double x26 = s3*x25;
    const double x27 = -x24 - x26;
    const double x28 = dq[1] + dq[2];
    const double x29 = dq[1]*x24 + dq[1]*x26 - dq[2]*x27;
    const double x30 = d2*x19;
    const double x31 = 2.0*dq[1]*x23;
    const double x32 = -l2*x31 + lg3*x27*x28 - lg3*x29 - x30;
    const double x33 = -I3*x27*x28 + I3*x29 - x10*x32;
    const double x34 = g0*s2;
    const double x35 = c2*c2*x19;
    const double x36 = dq[1]*lg2;
    const double x37 = h*x23 + x36;
    const double x38 = m2*(dq[0]*dq[1]*h*s2 - dq[1]*x37 - lg2*x35 - x34);
    const double x39 = l2*x20 + x18;
    const double x40 = -c3*x25 + dq[0]*s3*s2;
    const double x41 = -dq[1]*dq[1]*l2 - l2*x35 - x34;
    const double x42 = c3*x41 - lg3*x28*x28 - lg3*x40*x40 + s3*x39;
    const double x43 = m3*s3;
    const double x44 = x27*x40;
    const double x45 = c3*x39 + lg3*x44 - s3*x41;
    const double x46 = c3*m3;
    const double x47 = x42*x43 + x45*x46;
    const double x48 = Bm*x0;
    const double x49 = I3*x44 + x10*x45;
    const double fd_m0_0 = I1 - c2*(-c2*(c3*c3*x3 - m2*(-x2 - x7) + x9) - s2*x6) + d2*d2*(m2 + m3)
        + 2.0*d2*h*m2 - s2*(-c2*x6 - s2*(m2*x2 + s3*s3*x3)) + x1;
    const double fd_m1_0 = x14;
    const double fd_m2_0 = x15;
    const double fd_m1_1 = m2*x7 + x16 + x9;
    const double fd_m2_1 = x17;
    const double fd_m2_2 = x16;
    const double fd_h0 = Bm*dq[0]*x0 - c2*(I2*x31 + c3*x33 + h*x38 - x12*(-h*x35 - x23*x36 - x23*x37
        - x30) - x32*x4) - d2*(c2*(x38 + x42*x46 - x43*x45) - s2*(x22 + x47)) - s2*(-h*x22
        - s3*x33);
    const double fd_h1 = I2*x20 + dq[1]*x48 + l2*x47 + x12*x21 + x49;
    const double fd_h2 = dq[2]*x48 + x49;
    const double fd_d0 = fd_m0_0;
    const double fd_r0 = 1.0/fd_d0;
    const double fd_t1_0 = fd_m1_0;
    const double fd_l1_0 = fd_t1_0*fd_r0;
    const double fd_t2_0 = fd_m2_0;
    const double fd_l2_0 = fd_t2_0*fd_r0;
    const double fd_d1 = fd_m1_1 - fd_t1_0*fd_l1_0;
    const double fd_r1 = 1.0/fd_d1;
    const double fd_t2_1 = fd_m2_1 - fd_t2_0*fd_l1_0;
    const double fd_l2_1 = fd_t2_1*fd_r1;
    const double fd_d2 = fd_m2_2 - fd_t2_0*fd_l2_0 - fd_t2_1*fd_l2_1;
    const double fd_r2 = 1.0/fd_d2;
    const double fd_y0 = tau[0] - fd_h0;
    const double fd_y1 = tau[1] - fd_h1 - fd_l1_0*fd_y0;
    const double fd_y2 = tau[2] - fd_h2 - fd_l2_0*fd_y0 - fd_l2_1*fd_y1;
    const double fd_ddq2 = fd_y2*fd_r2;
    const double fd_ddq1 = fd_y1*fd_r1 - fd_l2_1*fd_ddq2;
    const double fd_ddq0 = fd_y0*fd_r0 - fd_l1_0*fd_ddq1 - fd_l2_0*fd_ddq2;
    out[0] = fd_ddq0;
    out[1] = fd_ddq1;
    out[2] = fd_ddq2;
    pivots[0] = fd_d0;
    pivots[1] = fd_d1;
    pivots[2] = fd_d2;
}

int enp3dof_forward_dynamics(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                             const double tau[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                             double out[ENP3DOF_NQ])
{
    double pivots[ENP3DOF_NQ];
    int i, status = ENP3DOF_OK;
    if (!robogen_all_finite(ENP3DOF_NQ, q) || !robogen_all_finite(ENP3DOF_NQ, dq)
        || !robogen_all_finite(ENP3DOF_NQ, tau) || !robogen_all_finite(ENP3DOF_NP, p)) {
        status = ENP3DOF_BAD_INPUT;
    } else {
        enp3dof_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(ENP3DOF_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = ENP3DOF_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = ENP3DOF_NOT_FINITE;
            break;
        }
    }
    if (status != ENP3DOF_OK) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int enp3dof_forward_dynamics_derivatives(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ],
                                         const double tau[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                                         double out[3*ENP3DOF_NQ*ENP3DOF_NQ])
{
    double mass_bias[ENP3DOF_NQ * (ENP3DOF_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + ENP3DOF_NQ * ENP3DOF_NQ;
    double ddq[ENP3DOF_NQ];
    int i, k, status = ENP3DOF_OK;
    if (!robogen_all_finite(ENP3DOF_NQ, q) || !robogen_all_finite(ENP3DOF_NQ, dq)
        || !robogen_all_finite(ENP3DOF_NQ, tau) || !robogen_all_finite(ENP3DOF_NP, p)) {
        status = ENP3DOF_BAD_INPUT;
    } else {
        enp3dof_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(ENP3DOF_NQ * (ENP3DOF_NQ + 1), mass_bias)) {
            status = ENP3DOF_NOT_FINITE;
        } else if (robogen_cholesky(ENP3DOF_NQ, mass) != 0) {
            status = ENP3DOF_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < ENP3DOF_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(ENP3DOF_NQ, mass, ddq);
            enp3dof_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * ENP3DOF_NQ * ENP3DOF_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * ENP3DOF_NQ * ENP3DOF_NQ; i < 3 * ENP3DOF_NQ * ENP3DOF_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < ENP3DOF_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * ENP3DOF_NQ * ENP3DOF_NQ + k * (ENP3DOF_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * ENP3DOF_NQ; ++k) {
                robogen_cholesky_solve(ENP3DOF_NQ, mass, out + ENP3DOF_NQ * k);
            }
            if (!robogen_all_finite(3 * ENP3DOF_NQ * ENP3DOF_NQ, out)) {
                status = ENP3DOF_NOT_FINITE;
            }
        }
    }
    if (status != ENP3DOF_OK) {
        for (i = 0; i < 3 * ENP3DOF_NQ * ENP3DOF_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double enp3dof_position_error(const double target[3], const double q[ENP3DOF_NQ],
                                     const double p[ENP3DOF_NP], double e[3])
{
    double r[3];
    enp3dof_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int enp3dof_ik_numeric(const double target[3], const double q0[ENP3DOF_NQ],
                       const double p[ENP3DOF_NP], int max_iterations, double tolerance,
                       double q[ENP3DOF_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[ENP3DOF_NQ];
    double jac[6 * ENP3DOF_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(ENP3DOF_NQ, q0)
        || !robogen_all_finite(ENP3DOF_NP, p) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return ENP3DOF_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], enp3dof_q_lower[i], enp3dof_q_upper[i]);
    }
    norm = enp3dof_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        enp3dof_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, ENP3DOF_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, enp3dof_q_lower[k], enp3dof_q_upper[k]);
        }
        norm_new = enp3dof_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < ENP3DOF_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(ENP3DOF_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return ENP3DOF_NOT_FINITE;
    }
    return norm <= tolerance ? ENP3DOF_OK : ENP3DOF_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double enp3dof_pose_error(const double target[16], double wp, double wo, const double q[ENP3DOF_NQ],
                                 const double p[ENP3DOF_NP], double e[6])
{
    double pose[16];
    int i;
    enp3dof_tool_pose(q, p, pose);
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
static int enp3dof_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int enp3dof_ik_pose(const double target[16], const double q0[ENP3DOF_NQ], const double p[ENP3DOF_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[ENP3DOF_NQ], double *residual)
{
    double e[6], e_new[6], b[ENP3DOF_NQ], a[ENP3DOF_NQ * ENP3DOF_NQ], cand[ENP3DOF_NQ];
    double jac[6 * ENP3DOF_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!enp3dof_valid_pose(target) || !robogen_all_finite(ENP3DOF_NQ, q0) || !robogen_all_finite(ENP3DOF_NP, p) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return ENP3DOF_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], enp3dof_q_lower[i], enp3dof_q_upper[i]);
    }
    norm = enp3dof_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        enp3dof_jacobian(q, p, jac);
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < ENP3DOF_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < ENP3DOF_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + ENP3DOF_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(ENP3DOF_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], enp3dof_q_lower[k], enp3dof_q_upper[k]);
        }
        norm_new = enp3dof_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < ENP3DOF_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(ENP3DOF_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return ENP3DOF_NOT_FINITE;
    }
    return norm <= tolerance ? ENP3DOF_OK : ENP3DOF_NOT_CONVERGED;
}

int enp3dof_ik_closed_form(const double target[3], int branch, const double p[ENP3DOF_NP],
                           double q[3])
{
    const double l01 = p[ENP3DOF_P_L0] + p[ENP3DOF_P_L1];
    const double d2 = p[ENP3DOF_P_D2];
    const double l2 = p[ENP3DOF_P_L2];
    const double l3 = p[ENP3DOF_P_L3];
    const double sign1 = (branch == 0 || branch == 1) ? 1.0 : -1.0;
    const double sign3 = (branch == 0 || branch == 2) ? 1.0 : -1.0;
    double rx, ry, rz, rho2, scale, s_sq, w, r2, l2l3_twice, c3_num, k_sq, s, k, reach, tol;
    double q1, q2, q3, u, a, b, sol[3], r[3];
    int singular, i;
    if (branch < 0 || branch > 3 || !robogen_all_finite(3, target)
        || !robogen_all_finite(ENP3DOF_NP, p)) {
        return ENP3DOF_BAD_INPUT;
    }
    rx = target[0];
    ry = target[1];
    rz = target[2];
    w = rz - l01;
    /* reach first, without squaring: the tool point lies within
     * sqrt(d2^2 + (|l2| + |l3|)^2) <= reach of the shoulder (0, 0, l01) */
    reach = fabs(d2) + fabs(l2) + fabs(l3);
    if (!(fabs(rx) <= reach && fabs(ry) <= reach && fabs(w) <= reach)) {
        return ENP3DOF_UNREACHABLE;
    }
    rho2 = rx * rx + ry * ry;
    scale = rho2 > 1.0 ? rho2 : 1.0;
    scale = rz * rz > scale ? rz * rz : scale;
    s_sq = rho2 - d2 * d2;
    r2 = s_sq + w * w;                            /* III-8 */
    l2l3_twice = 2.0 * l2 * l3;
    c3_num = r2 - l2 * l2 - l3 * l3;              /* = 2 l2 l3 C3 */
    k_sq = (l2l3_twice - c3_num) * (l2l3_twice + c3_num); /* III-10, factored */
    if (s_sq < -1e-12 * scale || k_sq < -1e-12 * scale * scale || l2l3_twice == 0.0) {
        return ENP3DOF_UNREACHABLE;
    }
    s = sqrt(s_sq > 0.0 ? s_sq : 0.0);
    k = sqrt(k_sq > 0.0 ? k_sq : 0.0);
    singular = s_sq <= 1e-12 * scale || k_sq <= 1e-12 * (l2l3_twice * l2l3_twice > 1.0 ? l2l3_twice * l2l3_twice : 1.0) * scale;
    q1 = atan2(-rx, ry) + sign1 * atan2(s, d2);  /* III-7 */
    q3 = sign3 * atan2(k, c3_num);                /* III-9 */
    u = cos(q1) * rx + sin(q1) * ry;
    a = l3 * cos(q3) + l2;
    b = l3 * sin(q3);
    if (a * a + b * b <= 1e-18 * (l2 * l2 > 1.0 ? l2 * l2 : 1.0)) {
        q2 = 0.0;
        singular = 1;
    } else {
        q2 = atan2(-w * a - u * b, u * a - w * b); /* III-11 */
    }
    sol[0] = robogen_wrap_to_pi(q1);
    sol[1] = robogen_wrap_to_pi(q2);
    sol[2] = robogen_wrap_to_pi(q3);
    if (!robogen_all_finite(3, sol)) {
        return ENP3DOF_NOT_FINITE;
    }
    /* verify by forward kinematics: each coordinate within 5e-10 of the arm's size */
    enp3dof_position(sol, p, r);
    if (!robogen_all_finite(3, r)) {
        return ENP3DOF_NOT_FINITE;
    }
    tol = 5e-10 * (fabs(l01) + reach);
    if (!(fabs(r[0] - rx) <= tol && fabs(r[1] - ry) <= tol && fabs(r[2] - rz) <= tol)) {
        return ENP3DOF_UNREACHABLE;
    }
    for (i = 0; i < 3; ++i) {
        q[i] = sol[i];
    }
    return singular ? ENP3DOF_SINGULAR : ENP3DOF_OK;
}
