/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof_fixed: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "enp3dof_fixed_model.h"
#include "robogen_numeric.h"

const double enp3dof_fixed_default_params[ENP3DOF_FIXED_NP] = {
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

const char *const enp3dof_fixed_param_names[ENP3DOF_FIXED_NP] = {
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

const char *const enp3dof_fixed_regressor_names[ENP3DOF_FIXED_NR] = {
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

const char *const enp3dof_fixed_base_regressor_names[ENP3DOF_FIXED_NB] = {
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

const double enp3dof_fixed_q_lower[ENP3DOF_FIXED_NQ] = { -3.141592653589793, -3.141592653589793,
                                                         -3.141592653589793 };
const double enp3dof_fixed_q_upper[ENP3DOF_FIXED_NQ] = { 3.141592653589793, 3.141592653589793,
                                                         3.141592653589793 };

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 31 (add 8, mul 17, div 0, calls 6)
 */
void enp3dof_fixed_tool_pose(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                             double out[4*4])
{
    (void)p;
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
    const double x2 = 0.295*c2;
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
    out[12] = 0.28*x0 - 0.1*s1 + c1*x2;
    out[13] = 0.28*x1 + 0.1*c1 + s1*x2;
    out[14] = -0.295*s2 - 0.28*s23 + 0.666;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 28 (add 8, mul 14, div 0, calls 6)
 */
void enp3dof_fixed_position(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[3])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = 0.295*c2;
    const double x1 = 0.28*c23;
    out[0] = -0.1*s1 + c1*x0 + c1*x1;
    out[1] = 0.1*c1 + s1*x0 + s1*x1;
    out[2] = -0.295*s2 - 0.28*s23 + 0.666;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x3, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_fixed_jacobian(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[6*ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = 0.295*c2;
    const double x1 = 0.28*c23;
    const double x2 = 0.295*s2;
    const double x3 = 0.28*s23;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    const double x6 = -s1;
    out[0] = -0.1*c1 - s1*x0 - s1*x1;
    out[1] = -0.1*s1 + c1*x0 + c1*x1;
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
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_fixed_analytic_jacobian(const double q[ENP3DOF_FIXED_NQ],
                                     const double p[ENP3DOF_FIXED_NP],
                                     double out[3*ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = 0.295*c2;
    const double x1 = 0.28*c23;
    const double x2 = 0.295*s2;
    const double x3 = 0.28*s23;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    out[0] = -0.1*c1 - s1*x0 - s1*x1;
    out[1] = -0.1*s1 + c1*x0 + c1*x1;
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
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 91 (add 25, mul 60, div 0, calls 6)
 */
void enp3dof_fixed_jacobian_dot_dq(const double q[ENP3DOF_FIXED_NQ],
                                   const double dq[ENP3DOF_FIXED_NQ],
                                   const double p[ENP3DOF_FIXED_NP], double out[6])
{
    (void)p;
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
    const double x2 = 0.295*x0;
    const double x3 = dq[1]*dq[1];
    const double x4 = 0.295*x3;
    const double x5 = 0.28*c23;
    const double x6 = c1*x5;
    const double x7 = dq[2]*dq[2];
    const double x8 = dq[1]*dq[2];
    const double x9 = 2.0*x8;
    const double x10 = c2*s1;
    const double x11 = s1*x5;
    const double x12 = c1*dq[0];
    const double x13 = dq[1]*x12;
    const double x14 = 0.28*s23;
    const double x15 = 2.0*x14;
    const double x16 = dq[2]*x12;
    const double x17 = dq[0]*s1;
    out[0] = 0.1*s1*x0 + 0.59*dq[0]*dq[1]*s2*s1 + 0.56*dq[0]*dq[1]*s1*s23 + 0.56*dq[0]*dq[2]*s1*s23
        - x0*x6 - x1*x2 - x1*x4 - x3*x6 - x6*x7 - x6*x9;
    out[1] = -0.1*c1*x0 - 0.59*s2*x13 - x0*x11 - x10*x2 - x10*x4 - x11*x3 - x11*x7 - x11*x9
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
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x9, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_fixed_jacobian_derivatives(const double q[ENP3DOF_FIXED_NQ],
                                        const double p[ENP3DOF_FIXED_NP],
                                        double out[6*ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double c23 = c2*c3 - s2*s3;
    const double x0 = 0.295*c2;
    const double x1 = 0.28*c23;
    const double x2 = c1*x1;
    const double x3 = c1*x0 + x2;
    const double x4 = s1*x1;
    const double x5 = s1*x0 + x4;
    const double x6 = 0.295*s2;
    const double x7 = 0.28*s23;
    const double x8 = s1*x7;
    const double x9 = s1*x6 + x8;
    const double x10 = c1*x7;
    const double x11 = -c1*x6 - x10;
    const double x12 = -c1;
    const double x13 = -s1;
    const double x14 = -x10;
    const double x15 = -x2;
    const double x16 = -x4;
    out[0] = 0.1*s1 - x3;
    out[1] = -0.1*c1 - x5;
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
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 12 (add 2, mul 6, div 0, calls 4)
 */
void enp3dof_fixed_jacobian_det(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                                double out[1])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double c23 = c3*c2 - s3*s2;
    out[0] = 0.0826*s3*(0.295*c2 + 0.28*c23);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm in base parameters
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 40 (add 13, mul 23, div 0, calls 4)
 */
void enp3dof_fixed_mass_matrix(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                               double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x1 = 0.059500000000000004*s3;
    const double x2 = -0.295*x1 - 0.011106666666666678*c3*s3;
    const double x3 = 0.059500000000000004*c3;
    const double x4 = 0.295*x3;
    const double x5 = 2.0*x4;
    const double x6 = c2*x1;
    const double x7 = 0.006062249999999999*s2 - 0.1*(-s2*(0.3274499999999997 + x3) - x6);
    const double x8 = -0.1*(-s2*x3 - x6);
    const double x10 = 0.011106666666666667 + x4;
    out[0] = 0.18703148333333333 - c2*(-c2*(-0.011106666666666678*s3*s3 + x5) - s2*x2) - s2*(-c2*x2
        - s2*(-0.011106666666666678*c3*c3 - 0.07672704166666662));
    out[1] = x7;
    out[2] = x8;
    out[3] = x7;
    out[4] = 0.11829448333333346 + x5;
    out[5] = x10;
    out[6] = x8;
    out[7] = x10;
    out[8] = 0.04156744166666667;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 100 (add 28, mul 68, div 0, calls 4)
 */
void enp3dof_fixed_coriolis(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                            const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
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
    const double x1 = 0.009935354166666667*s22;
    const double x2 = 0.002776666666666667*s2233;
    const double x3 = dq[0]*dq[2];
    const double x4 = s22*x0;
    const double x7 = 0.425*x0;
    const double x8 = 0.019600000000000003*s2233;
    const double x9 = 0.425*x8;
    const double x10 = dq[1]*dq[1];
    const double x11 = dq[2]*dq[2];
    const double x12 = dq[0]*dq[0];
    const double x13 = ((1.0/2.0))*x12;
    const double x14 = s22*x13;
    const double x17 = 0.0175525*x12;
    const double x18 = 0.125375*s3;
    const double x19 = x13*x2 + x13*x9;
    out[0] = 0.0119*c23*dq[1]*dq[2] + 0.0175525*dq[0]*dq[2]*(-s3 - s223) - 0.06679168749999999*x4
        - 0.0826*s223*x7 + 0.03880725*c2*x10 + 0.00595*c23*x10 + 0.00595*c23*x11 - x0*x1 - x0*x2
        - x2*x3 - x3*x9 - x7*x8;
    out[1] = -0.14*x11*x18 - 0.035105*dq[1]*dq[2]*s3 + 0.06679168749999999*x14 + s223*x17 + x1*x13
        + x19;
    out[2] = 0.14*x10*x18 + x17*(0.5*s3 + 0.5*s223) + x19;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 92 (add 28, mul 60, div 0, calls 4)
 */
void enp3dof_fixed_coriolis_matrix(const double q[ENP3DOF_FIXED_NQ],
                                   const double dq[ENP3DOF_FIXED_NQ],
                                   const double p[ENP3DOF_FIXED_NP],
                                   double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    (void)p;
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
    const double x1 = 0.009935354166666667*s22;
    const double x2 = 0.002776666666666667*s2233;
    const double x3 = ((1.0/2.0))*x2;
    const double x5 = 0.0175525*s223;
    const double x6 = s22*x0;
    const double x9 = 0.00833*s2233;
    const double x10 = 0.5*s3 + 0.5*s223;
    const double x11 = -x10;
    const double x12 = ((1.0/2.0))*dq[0];
    const double x13 = s22*x12;
    const double x14 = dq[0]*x3;
    const double x15 = x12*x9;
    const double x16 = x14 + x15;
    const double x17 = 0.06679168749999999*x13 + dq[0]*x5 + x1*x12 + x16;
    const double x18 = 0.0175525*dq[0];
    const double x19 = 0.0175525*dq[2]*s3;
    const double x20 = 0.0175525*dq[1]*s3;
    const double x21 = 0.00595*c23;
    out[0] = 0.0175525*dq[2]*x11 - 0.5*dq[2]*x9 - 0.06679168749999999*x6 - dq[1]*x5 - dq[2]*x3
        - x0*x1 - x0*x2 - x0*x9;
    out[1] = x17;
    out[2] = x10*x18 + x16;
    out[3] = 0.00595*c23*dq[1] + 0.00595*c23*dq[2] + 0.03880725*c2*dq[1] - x17;
    out[4] = -x19;
    out[5] = x20;
    out[6] = dq[1]*x21 + dq[2]*x21 + x11*x18 - x14 - x15;
    out[7] = -x19 - x20;
    out[8] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 11 (add 2, mul 5, div 0, calls 4)
 */
void enp3dof_fixed_gravity(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                           double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double c23 = c2*c3 - s2*s3;
    const double x0 = 9.81*c2;
    const double x1 = 0.5836950000000001*c23;
    out[0] = 0.0;
    out[1] = -0.32745*x0 - x1;
    out[2] = -x1;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 3 (add 0, mul 3, div 0, calls 0)
 */
void enp3dof_fixed_friction(const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    out[0] = 0.015015875*dq[0];
    out[1] = 0.015015875*dq[1];
    out[2] = 0.015015875*dq[2];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 130 (add 43, mul 83, div 0, calls 4)
 */
void enp3dof_fixed_bias(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                        const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x1 = c2*dq[0];
    const double x2 = dq[0]*s2;
    const double x3 = 0.0767270416666668*dq[1] + 0.006062249999999999*x2;
    const double x4 = dq[1] + dq[2];
    const double x5 = c3*x1;
    const double x6 = dq[0]*s3*s2 - x5;
    const double x7 = -0.011106666666666678*(dq[1]*s3*x2 - dq[1]*x5 + dq[2]*x6)
        + 0.011106666666666667*x4*x6;
    const double x8 = dq[0]*dq[0];
    const double x9 = 0.1*x8;
    const double x10 = c3*x2;
    const double x11 = s3*x1;
    const double x12 = -x10 - x11;
    const double x13 = x12*x4;
    const double x14 = -0.011106666666666678*x12*x4 - 0.011106666666666667*x13
        - 0.059500000000000004*(-0.59*dq[1]*x2 - x9);
    const double x15 = c2*s2*x8;
    const double x16 = x12*x6;
    const double x17 = 0.059500000000000004*x16;
    const double x18 = -0.059500000000000004*x4*x4 - 0.059500000000000004*x6*x6;
    const double x19 = c3*x17 + s3*x18;
    const double x20 = dq[1]*dq[1];
    const double x21 = c2*c2*x8;
    const double x22 = -0.006062249999999999*dq[1] + 0.07672704166666662*x2;
    const double x24 = 9.81*c2;
    const double x25 = 0.011106666666666678*x16 + 0.059500000000000004*(c3*(0.295*x15 - x24)
        - s3*(-9.81*s2 - 0.295*x20 - 0.295*x21));
    out[0] = 0.015015875*dq[0] - 0.1*(c2*(-0.3274499999999997*x20 - 0.3274499999999997*x21 + c3*x18
        - s3*x17) - s2*(0.3274499999999997*x15 + x19)) - c2*(0.3274499999999997*x9
        - 0.295*(0.059500000000000004*x13 - 0.059500000000000004*(dq[1]*x10 + dq[1]*x11
        - dq[2]*x12)) + c3*x14 + dq[1]*x22 + s3*x7 + x2*x3) - s2*(0.07672704166666662*dq[1]*x1
        + c3*x7 - s3*x14 - x1*x3);
    out[1] = 0.006062249999999999*dq[1]*x1 - 0.3274499999999997*x24 + 0.015015875*dq[1] + 0.295*x19
        + x1*x22 + x25;
    out[2] = 0.015015875*dq[2] + x25;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm in base parameters
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 165 (add 56, mul 105, div 0, calls 4)
 */
void enp3dof_fixed_mass_matrix_bias(const double q[ENP3DOF_FIXED_NQ],
                                    const double dq[ENP3DOF_FIXED_NQ],
                                    const double p[ENP3DOF_FIXED_NP],
                                    double out[ENP3DOF_FIXED_NQ*(ENP3DOF_FIXED_NQ+1)])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x2 = 0.059500000000000004*s3;
    const double x3 = -0.295*x2 - 0.011106666666666678*c3*s3;
    const double x4 = 0.059500000000000004*c3;
    const double x5 = 0.295*x4;
    const double x6 = 2.0*x5;
    const double x7 = -0.006062249999999999*s2;
    const double x8 = c2*x2;
    const double x9 = -0.1*(-s2*(0.3274499999999997 + x4) - x8) - x7;
    const double x10 = -0.1*(-s2*x4 - x8);
    const double x12 = 0.011106666666666667 + x5;
    const double x13 = c2*dq[0];
    const double x14 = 0.0767270416666668*dq[1] - dq[0]*x7;
    const double x15 = dq[1] + dq[2];
    const double x16 = c3*x13;
    const double x17 = dq[0]*s3*s2 - x16;
    const double x18 = dq[0]*s2;
    const double x19 = -0.011106666666666678*(dq[1]*s3*x18 - dq[1]*x16 + dq[2]*x17)
        + 0.011106666666666667*x15*x17;
    const double x20 = dq[0]*dq[0];
    const double x21 = 0.1*x20;
    const double x22 = c3*x18;
    const double x23 = s3*x13;
    const double x24 = -x22 - x23;
    const double x25 = x15*x24;
    const double x26 = -0.059500000000000004*(-0.59*dq[1]*x18 - x21) - 0.011106666666666678*x15*x24
        - 0.011106666666666667*x25;
    const double x27 = c2*s2*x20;
    const double x28 = x17*x24;
    const double x29 = -0.059500000000000004*x15*x15 - 0.059500000000000004*x17*x17;
    const double x30 = s3*x29 + x28*x4;
    const double x31 = dq[1]*dq[1];
    const double x32 = c2*c2*x20;
    const double x33 = -0.006062249999999999*dq[1] + 0.07672704166666662*x18;
    const double x35 = 9.81*c2;
    const double x36 = 0.059500000000000004*(c3*(0.295*x27 - x35) - s3*(-0.295*x31 - 0.295*x32
        - 9.81*s2)) + 0.011106666666666678*x28;
    out[0] = 0.18703148333333333 - c2*(-c2*(-0.011106666666666678*s3*s3 + x6) - s2*x3) - s2*(-c2*x3
        - s2*(-0.011106666666666678*c3*c3 - 0.07672704166666662));
    out[1] = x9;
    out[2] = x10;
    out[3] = x9;
    out[4] = 0.11829448333333346 + x6;
    out[5] = x12;
    out[6] = x10;
    out[7] = x12;
    out[8] = 0.04156744166666667;
    out[9] = 0.015015875*dq[0] - 0.1*(c2*(-0.3274499999999997*x31 - 0.3274499999999997*x32 + c3*x29
        - x2*x28) - s2*(0.3274499999999997*x27 + x30)) - c2*(-0.295*(0.059500000000000004*x25
        - 0.059500000000000004*(dq[1]*x22 + dq[1]*x23 - dq[2]*x24)) + 0.3274499999999997*x21
        + c3*x26 + dq[1]*x33 + s3*x19 + x14*x18) - s2*(0.07672704166666662*dq[1]*x13 + c3*x19
        - s3*x26 - x13*x14);
    out[10] = 0.295*x30 + 0.015015875*dq[1] + 0.006062249999999999*dq[1]*x13
        - 0.3274499999999997*x35 + x13*x33 + x36;
    out[11] = 0.015015875*dq[2] + x36;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 160 (add 58, mul 98, div 0, calls 4)
 */
void enp3dof_fixed_inverse_dynamics(const double q[ENP3DOF_FIXED_NQ],
                                    const double dq[ENP3DOF_FIXED_NQ],
                                    const double ddq[ENP3DOF_FIXED_NQ],
                                    const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x3 = dq[0]*dq[0];
    const double x4 = c2*s2*x3;
    const double x5 = dq[1] + dq[2];
    const double x6 = c2*dq[0];
    const double x7 = -c3*x6 + dq[0]*s3*s2;
    const double x8 = -0.059500000000000004*x5*x5 - 0.059500000000000004*x7*x7;
    const double x9 = ddq[1] + ddq[2];
    const double x10 = dq[0]*s2;
    const double x11 = -c3*x10 - s3*x6;
    const double x12 = x11*x7;
    const double x13 = 0.059500000000000004*x12 + 0.059500000000000004*x9;
    const double x14 = c3*x13 + s3*x8;
    const double x15 = dq[1]*dq[1];
    const double x16 = c2*c2*x3;
    const double x17 = ddq[0]*s2;
    const double x18 = -dq[1]*x6 - x17;
    const double x19 = 0.0767270416666668*dq[1] + 0.006062249999999999*x10;
    const double x20 = c2*ddq[0];
    const double x21 = dq[0]*dq[1]*s2 - x20;
    const double x22 = -0.011106666666666678*(c3*x18 + dq[2]*x7 + s3*x21)
        + 0.011106666666666667*x5*x7;
    const double x23 = x11*x5;
    const double x24 = 0.1*x3;
    const double x25 = -0.059500000000000004*(-0.295*dq[1]*x10 - 0.295*x21 - x24)
        - 0.011106666666666678*x11*x5 - 0.011106666666666667*x23;
    const double x26 = -0.006062249999999999*dq[1] + 0.07672704166666662*x10;
    const double x27 = 9.81*c2;
    const double x28 = 0.059500000000000004*(c3*(0.1*x17 + 0.295*ddq[1] + 0.295*x4 - x27)
        - s3*(-0.1*x20 - 0.295*x15 - 0.295*x16 - 9.81*s2)) + 0.011106666666666678*x12
        + 0.011106666666666667*x9;
    out[0] = 0.015015875*dq[0] - 0.1*(c2*(-0.3274499999999997*x15 - 0.3274499999999997*x16 + c3*x8
        - s3*x13) - s2*(0.3274499999999997*ddq[1] + 0.3274499999999997*x4 + x14))
        + 0.18703148333333333*ddq[0] - c2*(0.3274499999999997*x24 - 0.295*(0.059500000000000004*x23
        - 0.059500000000000004*(c3*x21 - dq[2]*x11 - s3*x18)) + c3*x25 + dq[1]*x26 + s3*x22
        + x10*x19) - s2*(-0.006062249999999999*ddq[1] - 0.07672704166666662*x18 + c3*x22 - s3*x25
        - x19*x6);
    out[1] = 0.015015875*dq[1] + 0.3274499999999997*(0.1*ddq[0]*s2 - x27)
        + 0.1071878166666668*ddq[1] - 0.006062249999999999*x18 + 0.295*x14 + x26*x6 + x28;
    out[2] = 0.015015875*dq[2] + 0.030460775*ddq[2] + x28;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 433 (add 164, mul 265, div 0, calls 4)
 */
void enp3dof_fixed_inverse_dynamics_derivatives(const double q[ENP3DOF_FIXED_NQ],
                                                const double dq[ENP3DOF_FIXED_NQ],
                                                const double ddq[ENP3DOF_FIXED_NQ],
                                                const double p[ENP3DOF_FIXED_NP],
                                                double out[ENP3DOF_FIXED_NQ*2*ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = c2*c2;
    const double x2 = x0*x1;
    const double x3 = c2*ddq[0];
    const double x4 = dq[0]*dq[1]*s2 - x3;
    const double x5 = dq[0]*s2;
    const double x6 = 0.0767270416666668*dq[1] + 0.006062249999999999*x5;
    const double x7 = s2*x6;
    const double x8 = dq[0]*x7;
    const double x9 = c3*s2;
    const double x10 = dq[0]*x9;
    const double x11 = c2*s3;
    const double x12 = dq[0]*x11 + x10;
    const double x13 = dq[1] + dq[2];
    const double x14 = 0.011106666666666667*x13;
    const double x15 = x12*x14;
    const double x16 = ddq[0]*s2;
    const double x17 = dq[0]*dq[1];
    const double x18 = c2*x17;
    const double x19 = x16 + x18;
    const double x20 = c3*x4 + dq[2]*x12;
    const double x21 = -0.011106666666666678*(s3*x19 + x20) + x15;
    const double x22 = c3*c2;
    const double x23 = dq[0]*x22;
    const double x24 = dq[0]*s3*s2 - x23;
    const double x25 = 0.011106666666666667*x24;
    const double x26 = x13*x25;
    const double x27 = -0.011106666666666678*x13*x24 - 0.059500000000000004*(-0.295*x18 - 0.295*x19)
        - x26;
    const double x28 = -x19;
    const double x29 = c2*x6;
    const double x30 = -dq[0]*x29;
    const double x31 = dq[2]*x24 + s3*x4;
    const double x32 = c3*x28 + x31;
    const double x33 = -0.011106666666666678*x32 + x26;
    const double x34 = -x12;
    const double x35 = 0.011106666666666667*x34;
    const double x36 = 0.1*x0;
    const double x37 = -0.011106666666666678*x13*x34 - 0.059500000000000004*(-0.295*s2*x17
        - 0.295*x4 - x36) - x13*x35;
    const double x38 = c3*x33 - s3*x37;
    const double x39 = c2*s2*x0;
    const double x40 = 0.059500000000000004*x13;
    const double x41 = x24*x40;
    const double x42 = -0.07672704166666662*x5;
    const double x43 = -0.006062249999999999*dq[1] - x42;
    const double x44 = 0.059500000000000004*x34;
    const double x45 = s3*x28;
    const double x46 = c3*x37 + s3*x33;
    const double x47 = 0.059500000000000004*(ddq[1] + ddq[2]) + x24*x44;
    const double x48 = x24*x24;
    const double x49 = 0.059500000000000004*x48;
    const double x50 = -0.059500000000000004*x13*x13 - x49;
    const double x51 = c3*x47 + s3*x50;
    const double x52 = x12*x44 + x49;
    const double x53 = 2.0*dq[0]*s3*s2 - 2.0*x23;
    const double x54 = 0.059500000000000004*x12;
    const double x55 = x53*x54;
    const double x56 = c3*x55 + s3*x52;
    const double x57 = 0.3274499999999997*x2;
    const double x58 = dq[1]*dq[1];
    const double x59 = -c3*x50 + s3*x47;
    const double x60 = s2*s2;
    const double x61 = x0*x60;
    const double x62 = s3*x55;
    const double x63 = 9.81*s2 + 0.1*x3;
    const double x64 = 0.295*x39;
    const double x65 = -9.81*c2 + 0.1*x16;
    const double x66 = 0.295*x2 + x63;
    const double x67 = c3*(-0.295*x61 + x66) - s3*(2.0*x64 + x65);
    const double x68 = -c3*x52 + x62;
    const double x69 = -0.011106666666666678*x48;
    const double x70 = -0.011106666666666678*x34;
    const double x71 = x12*x70;
    const double x72 = -x69 - x71;
    const double x73 = x69 + x71;
    const double x74 = -0.011106666666666678*x24;
    const double x75 = x13*x74 - x26;
    const double x76 = -0.011106666666666678*(x20 - x45) + x15;
    const double x77 = -x59 - x68;
    const double x78 = -c3*(-0.295*x58 - x66) - s3*(0.295*ddq[1] + x64 + x65);
    const double x80 = -0.07672704166666662*dq[1];
    const double x81 = s3*s2 - x22;
    const double x82 = s3*s2;
    const double x83 = -0.011106666666666678*(-dq[1]*x22 + dq[1]*x82 + dq[2]*x81) + x14*x81;
    const double x84 = 2.0*dq[0];
    const double x85 = 0.1*x84;
    const double x86 = 2.0*dq[1];
    const double x87 = 0.295*x86;
    const double x88 = -x11 - x9;
    const double x89 = -0.011106666666666678*x13*x88 - 0.059500000000000004*(-s2*x87 - x85)
        - x14*x88;
    const double x90 = 2.0*x5;
    const double x91 = x53*x81;
    const double x92 = 0.059500000000000004*s3;
    const double x93 = x91*x92;
    const double x94 = 0.059500000000000004*x24*x88 + x44*x81;
    const double x95 = x1*x84;
    const double x96 = 0.059500000000000004*c3;
    const double x97 = -0.006062249999999999*dq[1];
    const double x98 = -0.059500000000000004*(0.59*c2*x10 + 0.295*s3*x95) + x70*x81 + x74*x88;
    const double x99 = 2.0*dq[2] + x86;
    const double x100 = 0.059500000000000004*x99;
    const double x101 = c2*dq[0];
    const double x102 = x25 + x74;
    const double x103 = -x35 + x70;
    const double x104 = 0.0175525*x90 + x103;
    const double x105 = -0.295*(x44 - x54) + s3*x102;
    const double x107 = x87*x92;
    const double x108 = -0.295*x92*x99;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = -0.1*(c2*(0.6548999999999994*c2*s2*x0 - x56) - c2*(0.3274499999999997*ddq[1]
        + 0.3274499999999997*x39 + x51) - s2*(-0.3274499999999997*x58 - x57 - x59)
        - s2*(-0.3274499999999997*x61 + c3*x52 + x57 - x62)) - c2*(-0.006062249999999999*ddq[1]
        - 0.07672704166666662*x28 + x30 + x38) - c2*(0.006062249999999999*x39
        - 0.295*(-0.059500000000000004*(c3*x19 - x31) + x41) + 0.07672704166666662*x18 + c3*x27
        + s3*x21 - x30) - s2*(-0.006062249999999999*x2 - 0.07672704166666662*x4 + c3*x21 - s3*x27
        + x8) + s2*(-0.295*(-0.059500000000000004*(c3*x4 - dq[2]*x34 - x45) + x13*x44)
        + 0.3274499999999997*x36 + dq[1]*x43 + x46 + x8);
    out[4] = -0.006062249999999999*x4 - 0.295*x68 + 0.059500000000000004*x67
        + 0.07672704166666662*x2 + 0.3274499999999997*x63 - x43*x5 + x72;
    out[5] = 0.059500000000000004*x67 - x73;
    out[6] = -0.1*(c2*(-x51 - x56) - s2*x77) - c2*(-0.295*(0.059500000000000004*x32 + x41) + c3*x75
        + s3*x76 + x38) - s2*(c3*x76 - s3*x75 - x46);
    out[7] = 0.295*x77 + 0.059500000000000004*x78 + x72;
    out[8] = 0.059500000000000004*x78 - x73;
    out[9] = 0.015015875 - 0.1*(c2*(-0.3274499999999997*x95 - s3*x94 - x91*x96)
        - s2*(0.3274499999999997*c2*x90 + c3*x94 - x93)) - c2*(0.006062249999999999*dq[0]*x60
        - 0.295*(-0.059500000000000004*(dq[1]*x11 + dq[1]*x9 - dq[2]*x88) + x40*x88)
        + 0.3274499999999997*x85 + c3*x89 + s3*x83 - s2*x80 + x7)
        - s2*(-0.006062249999999999*c2*dq[0]*s2 + c3*x83 - c2*x80 - s3*x89 - x29);
    out[10] = 0.295*(c3*x94 - x93) - c2*x42 + c2*x43 - c2*x97 - x98;
    out[11] = -x98;
    out[12] = -0.1*(c2*(-0.3274499999999997*x86 - x96*x99) + x100*x82) - c2*(0.0767270416666668*x5
        + 2.0*x97 + c3*x104 + x105 - x42) - s2*(-1.8041124150158794e-16*x101 + c3*x102 - s3*x104);
    out[13] = 0.015015875 + x107 + x108;
    out[14] = x107;
    out[15] = -0.1*(0.059500000000000004*s3*s2*x99 - x100*x22) - c2*(c3*x103 + x105) - s2*(c3*x102
        - s3*x103);
    out[16] = x108;
    out[17] = 0.015015875;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 88 (add 26, mul 58, div 0, calls 4)
 */
void enp3dof_fixed_kinetic_energy(const double q[ENP3DOF_FIXED_NQ],
                                  const double dq[ENP3DOF_FIXED_NQ],
                                  const double p[ENP3DOF_FIXED_NP], double out[1])
{
    (void)p;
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
    const double x11 = 0.0175525*c3;
    const double x12 = 0.1*dq[0];
    const double x13 = dq[1]*s2;
    const double x14 = 0.1475*dq[0]*x13;
    const double x15 = 0.059500000000000004*s23*x12;
    const double x18 = 1.37*x2;
    const double x20 = 0.425*x4;
    const double x22 = x1*(0.25*c22 + 0.25);
    const double x23 = x1*(0.25*c2233 + 0.25);
    out[0] = 0.0175525*x1*(0.5*c3 + 0.5*c223) + 0.07604477500000001*x2 + 0.07297885833333333*x4
        + 0.04156744166666667*x5 + 0.010900000000000002*x18 + 0.106625*x20 + 0.07672704166666666*x22
        + 0.004110000000000001*x1 + 0.125375*x12*x13 + 0.011106666666666667*x0
        + 0.011106666666666667*x23 + 0.1781*x14 + dq[1]*x15 + dq[2]*x15 + x0*x11 + x11*x3;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 12 (add 3, mul 5, div 0, calls 4)
 */
void enp3dof_fixed_potential_energy(const double q[ENP3DOF_FIXED_NQ],
                                    const double p[ENP3DOF_FIXED_NP], double out[1])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    const double s23 = c2*s3 + c3*s2;
    const double x2 = 9.81*s2;
    out[0] = 19.909100700000003 - 0.32745*x2 - 0.5836950000000001*s23;
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void enp3dof_fixed_drive_constants(const double p[ENP3DOF_FIXED_NP],
                                   double out[ENP3DOF_FIXED_NQ*6])
{
    (void)p;
    out[0] = 65.5;
    out[1] = 65.5;
    out[2] = 65.5;
    out[3] = 0.0458;
    out[4] = 0.0458;
    out[5] = 0.0458;
    out[6] = 0.0458;
    out[7] = 0.0458;
    out[8] = 0.0458;
    out[9] = 2.49;
    out[10] = 2.49;
    out[11] = 2.49;
    out[12] = 0.00263;
    out[13] = 0.00263;
    out[14] = 0.00263;
    out[15] = (3.0/2.0);
    out[16] = (3.0/2.0);
    out[17] = (3.0/2.0);
}

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter ENP3DOF_FIXED_REG_* = j (the table above)
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x36, column-major (element (i, j) at out[i + 3*j])
 *   operations: 273 (add 104, mul 165, div 0, calls 4)
 */
void enp3dof_fixed_regressor(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                             const double ddq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                             double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NR])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = c2*ddq[0];
    const double x1 = 9.81*s2 + 0.1*x0;
    const double x2 = -c2*x1;
    const double x3 = 9.81*c2;
    const double x4 = -0.1*ddq[0]*s2 + x3;
    const double x5 = -x4;
    const double x6 = dq[0]*dq[0];
    const double x7 = 0.1*x6;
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
    const double x24 = 0.295*s2*x17 + 0.295*x23 + x7;
    const double x25 = -x24;
    const double x26 = 0.1*x19 + 0.295*ddq[1] + 0.295*x9 - x3;
    const double x27 = -0.295*x11 - 0.295*x13 - x1;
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
    out[30] = -0.1*(-s2*x5 + x2);
    out[31] = 0.0;
    out[32] = 0.0;
    out[33] = -0.1*(c2*(-x11 - x13) - x10) - c2*x7;
    out[34] = x5;
    out[35] = 0.0;
    out[36] = -0.1*(c2*x14 - s2*(-x11 - x16)) + s2*x7;
    out[37] = x1;
    out[38] = 0.0;
    out[39] = -0.1*(-ddq[0]*x12 - ddq[0]*x15) - s2*x4 - x2;
    out[40] = 0.0;
    out[41] = 0.0;
    out[42] = -s2*x21 + x18;
    out[43] = -x9;
    out[44] = 0.0;
    out[45] = -c2*(-2.0*x20 - x19) - s2*(2.0*dq[0]*dq[1]*s2 - x0);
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
    out[60] = -0.1*(c2*(-s3*x30 + x29) - s2*x32) + 0.295*c2*x25;
    out[61] = 0.295*x32;
    out[62] = 0.0;
    out[63] = -0.1*(c2*(c3*x49 - s3*x46) - s2*x50) - c2*(-0.295*x43 + c3*x24) + s3*s2*x24;
    out[64] = 0.295*x50 + x30;
    out[65] = x30;
    out[66] = -0.1*(c2*(c3*x58 - s3*x54) - s2*x59) - c3*s2*x25 - c2*(-0.295*(-x48*x51 + x52)
        + s3*x25);
    out[67] = 0.295*x59 - x28;
    out[68] = -x28;
    out[69] = -0.1*(c2*(c3*x62 - s3*x64) - s2*x65) - c2*(-0.295*(x36*x37 - x61) + s3*x60 + x29)
        - s2*(c3*x60 - x31);
    out[70] = 0.295*x65;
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
 *   column j is the base parameter ENP3DOF_FIXED_BASE_* = j (the table above)
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x19, column-major (element (i, j) at out[i + 3*j])
 *   operations: 214 (add 82, mul 128, div 0, calls 4)
 */
void enp3dof_fixed_base_regressor(const double q[ENP3DOF_FIXED_NQ],
                                  const double dq[ENP3DOF_FIXED_NQ],
                                  const double ddq[ENP3DOF_FIXED_NQ],
                                  const double p[ENP3DOF_FIXED_NP],
                                  double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NB])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x0 = dq[0]*dq[0];
    const double x1 = 0.1*x0;
    const double x2 = c2*s2;
    const double x3 = x0*x2;
    const double x4 = s2*(ddq[1] + x3);
    const double x5 = dq[1]*dq[1];
    const double x6 = c2*c2*x0;
    const double x7 = 9.81*c2;
    const double x8 = -ddq[1] + x3;
    const double x9 = s2*s2*x0;
    const double x10 = c2*ddq[0];
    const double x11 = 0.1*x10 + 9.81*s2;
    const double x12 = dq[0]*dq[1];
    const double x13 = ddq[0]*s2;
    const double x14 = c2*x12;
    const double x15 = -x13 - x14;
    const double x16 = -x5;
    const double x17 = dq[0]*dq[1]*s2 - x10;
    const double x18 = 0.295*s2*x12 + 0.295*x17 + x1;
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
    const double x35 = 0.1*x13 + 0.295*ddq[1] + 0.295*x3 - x7;
    const double x36 = -0.295*x5 - 0.295*x6 - x11;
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
    out[3] = -0.1*(c2*(-x5 - x6) - x4) - c2*x1;
    out[4] = 0.1*ddq[0]*s2 - x7;
    out[5] = 0.0;
    out[6] = -0.1*(c2*x8 - s2*(-x5 - x9)) + s2*x1;
    out[7] = x11;
    out[8] = 0.0;
    out[9] = -s2*x15 + x12*x2;
    out[10] = -x3;
    out[11] = 0.0;
    out[12] = -c2*(-2.0*x14 - x13) - s2*(2.0*dq[0]*dq[1]*s2 - x10);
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
    out[24] = -0.1*(c2*(c3*x33 - s3*x30) - s2*x34) - c2*(-0.295*x27 + c3*x18) + s3*s2*x18;
    out[25] = 0.295*x34 + x37;
    out[26] = x37;
    out[27] = -0.1*(c2*(c3*x46 - s3*x42) - s2*x47) - c3*s2*x38 - c2*(-0.295*(-x32*x39 + x40)
        + s3*x38);
    out[28] = 0.295*x47 - x48;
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

void enp3dof_fixed_manipulability(const double q[ENP3DOF_FIXED_NQ],
                                  const double p[ENP3DOF_FIXED_NP], double out[1])
{
    static const int rows[ENP3DOF_FIXED_NTASK] = { 0, 1, 2 };
    double jac[6 * ENP3DOF_FIXED_NQ];
    double gram[ENP3DOF_FIXED_NTASK * ENP3DOF_FIXED_NTASK];
    double w = 1.0;
    int i;
    enp3dof_fixed_jacobian(q, p, jac);
    robogen_row_gram(ENP3DOF_FIXED_NTASK, rows, ENP3DOF_FIXED_NQ, jac, 0.0, gram);
    if (robogen_cholesky(ENP3DOF_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < ENP3DOF_FIXED_NTASK; ++i) {
        w *= gram[i + ENP3DOF_FIXED_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, base to tip
 * (3 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void enp3dof_fixed_forward_dynamics_unchecked(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                                                     const double tau[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                                                     double out[ENP3DOF_FIXED_NQ], double pivots[ENP3DOF_FIXED_NQ])
{
    (void)p;
    double s3, c3;
    robogen_sincos(q[2], &s3, &c3);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double x2 = 0.059500000000000004*s3;
    const double x3 = -0.295*x2 - 0.011106666666666678*c3*s3;
    const double x4 = 0.059500000000000004*c3;
    const double x5 = 0.295*x4;
    const double x6 = 2.0*x5;
    const double x7 = -0.006062249999999999*s2;
    const double x8 = c2*x2;
    const double x9 = -0.1*(-s2*(0.3274499999999997 + x4) - x8) - x7;
    const double x10 = -0.1*(-s2*x4 - x8);
    const double x12 = 0.011106666666666667 + x5;
    const double x13 = c2*dq[0];
    const double x14 = 0.0767270416666668*dq[1] - dq[0]*x7;
    const double x15 = dq[1] + dq[2];
    const double x16 = c3*x13;
    const double x17 = dq[0]*s3*s2 - x16;
    const double x18 = dq[0]*s2;
    const double x19 = -0.011106666666666678*(dq[1]*s3*x18 - dq[1]*x16 + dq[2]*x17)
        + 0.011106666666666667*x15*x17;
    const double x20 = dq[0]*dq[0];
    const double x21 = 0.1*x20;
    const double x22 = c3*x18;
    const double x23 = s3*x13;
    const double x24 = -x22 - x23;
    const double x25 = x15*x24;
    const double x26 = -0.059500000000000004*(-0.59*dq[1]*x18 - x21) - 0.011106666666666678*x15*x24
        - 0.011106666666666667*x25;
    const double x27 = c2*s2*x20;
    const double x28 = x17*x24;
    const double x29 = -0.059500000000000004*x15*x15 - 0.059500000000000004*x17*x17;
    const double x30 = s3*x29 + x28*x4;
    const double x31 = dq[1]*dq[1];
    const double x32 = c2*c2*x20;
    const double x33 = -0.006062249999999999*dq[1] + 0.07672704166666662*x18;
    const double x35 = 9.81*c2;
    const double x36 = 0.059500000000000004*(c3*(0.295*x27 - x35) - s3*(-0.295*x31 - 0.295*x32
        - 9.81*s2)) + 0.011106666666666678*x28;
    const double fd_m0_0 = 0.18703148333333333 - c2*(-c2*(-0.011106666666666678*s3*s3 + x6) - s2*x3)
        - s2*(-c2*x3 - s2*(-0.011106666666666678*c3*c3 - 0.07672704166666662));
    const double fd_m1_0 = x9;
    const double fd_m2_0 = x10;
    const double fd_m1_1 = 0.11829448333333346 + x6;
    const double fd_m2_1 = x12;
    const double fd_m2_2 = 0.04156744166666667;
    const double fd_h0 = 0.015015875*dq[0] - 0.1*(c2*(-0.3274499999999997*x31
        - 0.3274499999999997*x32 + c3*x29 - x2*x28) - s2*(0.3274499999999997*x27 + x30))
        - c2*(-0.295*(0.059500000000000004*x25 - 0.059500000000000004*(dq[1]*x22 + dq[1]*x23
        - dq[2]*x24)) + 0.3274499999999997*x21 + c3*x26 + dq[1]*x33 + s3*x19 + x14*x18)
        - s2*(0.07672704166666662*dq[1]*x13 + c3*x19 - s3*x26 - x13*x14);
    const double fd_h1 = 0.295*x30 + 0.015015875*dq[1] + 0.006062249999999999*dq[1]*x13
        - 0.3274499999999997*x35 + x13*x33 + x36;
    const double fd_h2 = 0.015015875*dq[2] + x36;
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

int enp3dof_fixed_forward_dynamics(const double q[ENP3DOF_FIXED_NQ],
                                   const double dq[ENP3DOF_FIXED_NQ],
                                   const double tau[ENP3DOF_FIXED_NQ],
                                   const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    double pivots[ENP3DOF_FIXED_NQ];
    int i, status = ENP3DOF_FIXED_OK;
    if (!robogen_all_finite(ENP3DOF_FIXED_NQ, q) || !robogen_all_finite(ENP3DOF_FIXED_NQ, dq)
        || !robogen_all_finite(ENP3DOF_FIXED_NQ, tau)) {
        status = ENP3DOF_FIXED_BAD_INPUT;
    } else {
        enp3dof_fixed_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(ENP3DOF_FIXED_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = ENP3DOF_FIXED_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = ENP3DOF_FIXED_NOT_FINITE;
            break;
        }
    }
    if (status != ENP3DOF_FIXED_OK) {
        for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int enp3dof_fixed_forward_dynamics_derivatives(const double q[ENP3DOF_FIXED_NQ],
                                               const double dq[ENP3DOF_FIXED_NQ],
                                               const double tau[ENP3DOF_FIXED_NQ],
                                               const double p[ENP3DOF_FIXED_NP],
                                               double out[3*ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    double mass_bias[ENP3DOF_FIXED_NQ * (ENP3DOF_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ;
    double ddq[ENP3DOF_FIXED_NQ];
    int i, k, status = ENP3DOF_FIXED_OK;
    if (!robogen_all_finite(ENP3DOF_FIXED_NQ, q) || !robogen_all_finite(ENP3DOF_FIXED_NQ, dq)
        || !robogen_all_finite(ENP3DOF_FIXED_NQ, tau)) {
        status = ENP3DOF_FIXED_BAD_INPUT;
    } else {
        enp3dof_fixed_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(ENP3DOF_FIXED_NQ * (ENP3DOF_FIXED_NQ + 1), mass_bias)) {
            status = ENP3DOF_FIXED_NOT_FINITE;
        } else if (robogen_cholesky(ENP3DOF_FIXED_NQ, mass) != 0) {
            status = ENP3DOF_FIXED_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(ENP3DOF_FIXED_NQ, mass, ddq);
            enp3dof_fixed_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ; i < 3 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ + k * (ENP3DOF_FIXED_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * ENP3DOF_FIXED_NQ; ++k) {
                robogen_cholesky_solve(ENP3DOF_FIXED_NQ, mass, out + ENP3DOF_FIXED_NQ * k);
            }
            if (!robogen_all_finite(3 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ, out)) {
                status = ENP3DOF_FIXED_NOT_FINITE;
            }
        }
    }
    if (status != ENP3DOF_FIXED_OK) {
        for (i = 0; i < 3 * ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double enp3dof_fixed_position_error(const double target[3], const double q[ENP3DOF_FIXED_NQ],
                                           const double p[ENP3DOF_FIXED_NP], double e[3])
{
    double r[3];
    enp3dof_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int enp3dof_fixed_ik_numeric(const double target[3], const double q0[ENP3DOF_FIXED_NQ],
                             const double p[ENP3DOF_FIXED_NP], int max_iterations, double tolerance,
                             double q[ENP3DOF_FIXED_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[ENP3DOF_FIXED_NQ];
    double jac[6 * ENP3DOF_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(ENP3DOF_FIXED_NQ, q0)
        || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], enp3dof_fixed_q_lower[i], enp3dof_fixed_q_upper[i]);
    }
    norm = enp3dof_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        enp3dof_fixed_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, ENP3DOF_FIXED_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, enp3dof_fixed_q_lower[k],
                                    enp3dof_fixed_q_upper[k]);
        }
        norm_new = enp3dof_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(ENP3DOF_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return ENP3DOF_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? ENP3DOF_FIXED_OK : ENP3DOF_FIXED_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double enp3dof_fixed_pose_error(const double target[16], double wp, double wo, const double q[ENP3DOF_FIXED_NQ],
                                 const double p[ENP3DOF_FIXED_NP], double e[6])
{
    double pose[16];
    int i;
    enp3dof_fixed_tool_pose(q, p, pose);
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
static int enp3dof_fixed_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int enp3dof_fixed_ik_pose(const double target[16], const double q0[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[ENP3DOF_FIXED_NQ], double *residual)
{
    double e[6], e_new[6], b[ENP3DOF_FIXED_NQ], a[ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ],
           cand[ENP3DOF_FIXED_NQ];
    double jac[6 * ENP3DOF_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!enp3dof_fixed_valid_pose(target) || !robogen_all_finite(ENP3DOF_FIXED_NQ, q0) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], enp3dof_fixed_q_lower[i], enp3dof_fixed_q_upper[i]);
    }
    norm = enp3dof_fixed_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        enp3dof_fixed_jacobian(q, p, jac);
        for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < ENP3DOF_FIXED_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + ENP3DOF_FIXED_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(ENP3DOF_FIXED_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], enp3dof_fixed_q_lower[k],
                                    enp3dof_fixed_q_upper[k]);
        }
        norm_new = enp3dof_fixed_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(ENP3DOF_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return ENP3DOF_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? ENP3DOF_FIXED_OK : ENP3DOF_FIXED_NOT_CONVERGED;
}

int enp3dof_fixed_ik_closed_form(const double target[3], int branch,
                                 const double p[ENP3DOF_FIXED_NP], double q[3])
{
    const double l01 = 0.666;
    const double d2 = 0.1;
    const double l2 = 0.295;
    const double l3 = 0.28;
    const double sign1 = (branch == 0 || branch == 1) ? 1.0 : -1.0;
    const double sign3 = (branch == 0 || branch == 2) ? 1.0 : -1.0;
    double rx, ry, rz, rho2, scale, s_sq, w, r2, l2l3_twice, c3_num, k_sq, s, k, reach, tol;
    double q1, q2, q3, u, a, b, sol[3], r[3];
    int singular, i;
    if (branch < 0 || branch > 3 || !robogen_all_finite(3, target)) {
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    rx = target[0];
    ry = target[1];
    rz = target[2];
    w = rz - l01;
    /* reach first, without squaring: the tool point lies within
     * sqrt(d2^2 + (|l2| + |l3|)^2) <= reach of the shoulder (0, 0, l01) */
    reach = fabs(d2) + fabs(l2) + fabs(l3);
    if (!(fabs(rx) <= reach && fabs(ry) <= reach && fabs(w) <= reach)) {
        return ENP3DOF_FIXED_UNREACHABLE;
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
        return ENP3DOF_FIXED_UNREACHABLE;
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
        return ENP3DOF_FIXED_NOT_FINITE;
    }
    /* verify by forward kinematics: each coordinate within 5e-10 of the arm's size */
    enp3dof_fixed_position(sol, p, r);
    if (!robogen_all_finite(3, r)) {
        return ENP3DOF_FIXED_NOT_FINITE;
    }
    tol = 5e-10 * (fabs(l01) + reach);
    if (!(fabs(r[0] - rx) <= tol && fabs(r[1] - ry) <= tol && fabs(r[2] - rz) <= tol)) {
        return ENP3DOF_FIXED_UNREACHABLE;
    }
    for (i = 0; i < 3; ++i) {
        q[i] = sol[i];
    }
    return singular ? ENP3DOF_FIXED_SINGULAR : ENP3DOF_FIXED_OK;
}
