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

const double enp3dof_q_lower[ENP3DOF_NQ] = { -3.141592653589793, -3.141592653589793, -3.141592653589793 };
const double enp3dof_q_upper[ENP3DOF_NQ] = { 3.141592653589793, 3.141592653589793, 3.141592653589793 };

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 32 (add 9, mul 17, div 0, calls 6)
 */
void enp3dof_tool_pose(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[4*4])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[2]);
    const double c2 = cos(q[2]);
    const double s3 = c0*s2 + c2*s0;
    const double c3 = c0*c2 - s0*s2;
    const double x0 = c1*c3;
    const double x1 = c3*s1;
    const double x2 = c0*p[2];
    out[0] = x0;
    out[1] = x1;
    out[2] = -s3;
    out[3] = 0.0;
    out[4] = -c1*s3;
    out[5] = -s1*s3;
    out[6] = -c3;
    out[7] = 0.0;
    out[8] = -s1;
    out[9] = c1;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = c1*x2 - p[4]*s1 + p[3]*x0;
    out[13] = c1*p[4] + p[3]*x1 + s1*x2;
    out[14] = p[0] + p[1] - p[2]*s0 - p[3]*s3;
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
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[2]);
    const double c2 = cos(q[2]);
    const double s3 = c0*s2 + c2*s0;
    const double c3 = c0*c2 - s0*s2;
    const double x0 = c0*p[2];
    const double x1 = c3*p[3];
    out[0] = c1*x0 + c1*x1 - p[4]*s1;
    out[1] = c1*p[4] + s1*x0 + s1*x1;
    out[2] = p[0] + p[1] - p[2]*s0 - p[3]*s3;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 6x3, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_jacobian(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[6*ENP3DOF_NQ])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[2]);
    const double c2 = cos(q[2]);
    const double s3 = c0*s2 + c2*s0;
    const double c3 = c0*c2 - s0*s2;
    const double x0 = c0*p[2];
    const double x1 = c3*p[3];
    const double x2 = p[2]*s0;
    const double x3 = p[3]*s3;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    const double x6 = -s1;
    out[0] = -c1*p[4] - s1*x0 - s1*x1;
    out[1] = c1*x0 + c1*x1 - p[4]*s1;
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
void enp3dof_analytic_jacobian(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[3*ENP3DOF_NQ])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[2]);
    const double c2 = cos(q[2]);
    const double s3 = c0*s2 + c2*s0;
    const double c3 = c0*c2 - s0*s2;
    const double x0 = c0*p[2];
    const double x1 = c3*p[3];
    const double x2 = p[2]*s0;
    const double x3 = p[3]*s3;
    const double x4 = c1*x3;
    const double x5 = s1*x3;
    out[0] = -c1*p[4] - s1*x0 - s1*x1;
    out[1] = c1*x0 + c1*x1 - p[4]*s1;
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
void enp3dof_jacobian_dot_dq(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[6])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[2]);
    const double c2 = cos(q[2]);
    const double s3 = c0*s2 + c2*s0;
    const double c3 = c0*c2 - s0*s2;
    const double x0 = dq[0]*dq[0];
    const double x1 = c0*c1;
    const double x2 = p[2]*x0;
    const double x3 = dq[1]*dq[1];
    const double x4 = p[2]*x3;
    const double x5 = c3*p[3];
    const double x6 = c1*x5;
    const double x7 = dq[2]*dq[2];
    const double x8 = dq[1]*dq[2];
    const double x9 = 2.0*x8;
    const double x10 = c0*s1;
    const double x11 = s1*x5;
    const double x12 = c1*dq[0];
    const double x13 = dq[1]*x12;
    const double x14 = p[3]*s3;
    const double x15 = 2.0*x14;
    const double x16 = dq[2]*x12;
    const double x17 = dq[0]*s1;
    out[0] = p[4]*s1*x0 + 2.0*dq[0]*dq[1]*p[2]*s0*s1 + 2.0*dq[0]*dq[1]*p[3]*s1*s3 + 2.0*dq[0]*dq[2]*p[3]*s1*s3 - x0*x6 - x1*x2 - x1*x4 - x3*x6 - x6*x7 - x6*x9;
    out[1] = -c1*p[4]*x0 - 2.0*p[2]*s0*x13 - x0*x11 - x10*x2 - x10*x4 - x11*x3 - x11*x7 - x11*x9 - x13*x15 - x15*x16;
    out[2] = s0*x4 + x14*x3 + x14*x7 + x15*x8;
    out[3] = -x13 - x16;
    out[4] = -dq[1]*x17 - dq[2]*x17;
    out[5] = 0.0;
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
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double c2 = c0*c1 - s0*s1;
    out[0] = p[2]*p[3]*s0*(c1*p[2] + c2*p[3]);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the composite rigid body algorithm
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 74 (add 25, mul 45, div 0, calls 4)
 */
void enp3dof_mass_matrix(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*ENP3DOF_NQ])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double x0 = p[21]*p[21]*p[16];
    const double x1 = p[5]*p[5];
    const double x2 = p[14] + p[11]*p[11]*p[8];
    const double x3 = p[2]*p[8];
    const double x4 = p[11]*x3;
    const double x5 = -c0*s0*x2 - s0*x4;
    const double x6 = p[10]*p[10];
    const double x7 = c0*x4;
    const double x8 = p[13] + p[2]*p[2]*p[8] + 2.0*x7;
    const double x9 = p[11]*p[8];
    const double x10 = c1*s0*x9;
    const double x11 = c0*x9;
    const double x12 = -p[4]*(-s1*(p[10]*p[7] + x11 + x3) - x10) + p[5]*p[10]*p[7]*s1;
    const double x13 = -p[4]*(-s1*x11 - x10);
    const double x14 = x0 + x2;
    const double x15 = x2 + x7;
    out[0] = p[12] - c1*(-c1*(c0*c0*x2 - p[7]*(-x1 - x6) + x8) - s1*x5) + p[4]*p[4]*(p[7] + p[8]) + 2.0*p[4]*p[5]*p[7] - s1*(-c1*x5 - s1*(p[7]*x1 + s0*s0*x2)) + x0;
    out[1] = x12;
    out[2] = x13;
    out[3] = x12;
    out[4] = p[7]*x6 + x14 + x8;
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
void enp3dof_coriolis(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double s2 = c0*s1 + c1*s0;
    const double c2 = c0*c1 - s0*s1;
    const double s3 = 2.0*c1*s1;
    const double s4 = c1*s2 + c2*s1;
    const double s5 = 2.0*c0*s0;
    const double c5 = c0*c0 - s0*s0;
    const double s6 = c1*s5 + c5*s1;
    const double c6 = c1*c5 - s1*s5;
    const double s7 = c1*s6 + c6*s1;
    const double x0 = dq[0]*dq[1];
    const double x1 = p[13]*s3;
    const double x2 = p[14]*s7;
    const double x3 = dq[0]*dq[2];
    const double x4 = s3*x0;
    const double x5 = p[2]*p[2]*p[8];
    const double x6 = p[10]*p[10]*p[7];
    const double x7 = p[8]*x0;
    const double x8 = p[11]*p[11]*s7;
    const double x9 = p[8]*x8;
    const double x10 = dq[1]*dq[1];
    const double x11 = dq[2]*dq[2];
    const double x12 = dq[0]*dq[0];
    const double x13 = ((1.0/2.0))*x12;
    const double x14 = s3*x13;
    const double x15 = p[2]*p[8];
    const double x16 = p[11]*x15;
    const double x17 = x12*x16;
    const double x18 = s0*x15;
    const double x19 = x13*x2 + x13*x9;
    out[0] = c1*p[4]*p[2]*p[8]*x10 + c1*p[4]*p[10]*p[7]*x10 + c1*p[5]*p[10]*p[7]*x10 + 2.0*c2*p[4]*dq[1]*dq[2]*p[11]*p[8] + c2*p[4]*p[11]*p[8]*x10 + c2*p[4]*p[11]*p[8]*x11 + dq[0]*dq[2]*p[2]*p[11]*p[8]*(-s0 - s4) - 2.0*p[2]*p[11]*s4*x7 - x0*x1 - x0*x2 - x2*x3 - x3*x9 - x4*x5 - x4*x6 - x7*x8;
    out[1] = -2.0*dq[1]*dq[2]*s0*x16 - p[11]*x11*x18 + s4*x17 + x1*x13 + x14*x5 + x14*x6 + x19;
    out[2] = p[11]*x10*x18 + x17*(((1.0/2.0))*s0 + ((1.0/2.0))*s4) + x19;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 124 (add 32, mul 88, div 0, calls 4)
 */
void enp3dof_coriolis_matrix(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*ENP3DOF_NQ])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double s2 = c0*s1 + c1*s0;
    const double c2 = c0*c1 - s0*s1;
    const double s3 = 2.0*c1*s1;
    const double s4 = c1*s2 + c2*s1;
    const double s5 = 2.0*c0*s0;
    const double c5 = c0*c0 - s0*s0;
    const double s6 = c1*s5 + c5*s1;
    const double c6 = c1*c5 - s1*s5;
    const double s7 = c1*s6 + c6*s1;
    const double x0 = ((1.0/2.0))*dq[1];
    const double x1 = p[13]*s3;
    const double x2 = p[14]*s7;
    const double x3 = ((1.0/2.0))*x2;
    const double x4 = p[2]*p[11]*p[8];
    const double x5 = s4*x4;
    const double x6 = s3*x0;
    const double x7 = p[2]*p[2]*p[8];
    const double x8 = p[10]*p[10]*p[7];
    const double x9 = p[11]*p[11]*p[8]*s7;
    const double x10 = ((1.0/2.0))*s0 + ((1.0/2.0))*s4;
    const double x11 = -x10;
    const double x12 = ((1.0/2.0))*dq[0];
    const double x13 = s3*x12;
    const double x14 = dq[0]*x3;
    const double x15 = x12*x9;
    const double x16 = x14 + x15;
    const double x17 = dq[0]*x5 + x1*x12 + x13*x7 + x13*x8 + x16;
    const double x18 = dq[0]*x4;
    const double x19 = dq[2]*s0*x4;
    const double x20 = dq[1]*s0*x4;
    const double x21 = c2*p[4]*p[11]*p[8];
    out[0] = -dq[1]*x5 + dq[2]*p[2]*p[11]*p[8]*x11 - dq[2]*x3 - (1.0/2.0)*dq[2]*x9 - x0*x1 - x0*x2 - x0*x9 - x6*x7 - x6*x8;
    out[1] = x17;
    out[2] = x10*x18 + x16;
    out[3] = c1*p[4]*dq[1]*p[2]*p[8] + c1*p[4]*dq[1]*p[10]*p[7] + c1*dq[1]*p[5]*p[10]*p[7] + c2*p[4]*dq[1]*p[11]*p[8] + c2*p[4]*dq[2]*p[11]*p[8] - x17;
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
void enp3dof_gravity(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[2]);
    const double c1 = cos(q[2]);
    const double c2 = c0*c1 - s0*s1;
    const double x0 = c0*p[15];
    const double x1 = c2*p[15]*p[11]*p[8];
    out[0] = 0.0;
    out[1] = -p[2]*p[8]*x0 - p[10]*p[7]*x0 - x1;
    out[2] = -x1;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 5 (add 0, mul 5, div 0, calls 0)
 */
void enp3dof_friction(const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double x0 = p[17]*p[21]*p[21];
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
void enp3dof_bias(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double x0 = p[21]*p[21];
    const double x1 = -c1*p[15];
    const double x2 = dq[0]*dq[0];
    const double x3 = c1*s1*x2;
    const double x4 = p[7]*(p[10]*x3 + x1);
    const double x5 = dq[0]*s1;
    const double x6 = c0*x5;
    const double x7 = c1*dq[0];
    const double x8 = s0*x7;
    const double x9 = -x6 - x8;
    const double x10 = dq[1] + dq[2];
    const double x11 = dq[1]*x6 + dq[1]*x8 - dq[2]*x9;
    const double x12 = p[4]*x2;
    const double x13 = 2.0*dq[1]*x5;
    const double x14 = p[8]*(-p[2]*x13 + p[11]*x10*x9 - p[11]*x11 - x12);
    const double x15 = -p[14]*x10*x9 + p[14]*x11 - p[11]*x14;
    const double x16 = p[15]*s1;
    const double x17 = c1*c1*x2;
    const double x18 = dq[1]*p[10];
    const double x19 = p[5]*x5 + x18;
    const double x20 = p[7]*(dq[0]*dq[1]*p[5]*s1 - dq[1]*x19 - p[10]*x17 - x16);
    const double x21 = p[2]*x3 + x1;
    const double x22 = -c0*x7 + dq[0]*s0*s1;
    const double x23 = -dq[1]*dq[1]*p[2] - p[2]*x17 - x16;
    const double x24 = c0*x23 - p[11]*x10*x10 - p[11]*x22*x22 + s0*x21;
    const double x25 = p[8]*s0;
    const double x26 = x22*x9;
    const double x27 = c0*x21 + p[11]*x26 - s0*x23;
    const double x28 = c0*p[8];
    const double x29 = x24*x25 + x27*x28;
    const double x30 = p[17]*x0;
    const double x31 = p[14]*x26 + p[11]*p[8]*x27;
    out[0] = p[17]*dq[0]*x0 - c1*(p[13]*x13 + c0*x15 + p[5]*x20 - p[2]*x14 - p[10]*p[7]*(-p[5]*x17 - x12 - x18*x5 - x19*x5)) - p[4]*(c1*(x20 + x24*x28 - x25*x27) - s1*(x29 + x4)) - s1*(-p[5]*x4 - s0*x15);
    out[1] = p[13]*x3 + dq[1]*x30 + p[2]*x29 + p[10]*x4 + x31;
    out[2] = dq[2]*x30 + x31;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body algorithm
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 202 (add 70, mul 128, div 0, calls 4)
 */
void enp3dof_mass_matrix_bias(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*(ENP3DOF_NQ+1)])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double x0 = p[21]*p[21];
    const double x1 = p[16]*x0;
    const double x2 = p[5]*p[5];
    const double x3 = p[14] + p[11]*p[11]*p[8];
    const double x4 = p[2]*p[8];
    const double x5 = p[11]*x4;
    const double x6 = -c0*s0*x3 - s0*x5;
    const double x7 = p[10]*p[10];
    const double x8 = c0*x5;
    const double x9 = p[13] + p[2]*p[2]*p[8] + 2.0*x8;
    const double x10 = p[11]*p[8];
    const double x11 = c1*s0*x10;
    const double x12 = p[10]*p[7];
    const double x13 = c0*x10;
    const double x14 = -p[4]*(-s1*(x12 + x13 + x4) - x11) + p[5]*p[10]*p[7]*s1;
    const double x15 = -p[4]*(-s1*x13 - x11);
    const double x16 = x1 + x3;
    const double x17 = x3 + x8;
    const double x18 = -c1*p[15];
    const double x19 = dq[0]*dq[0];
    const double x20 = c1*s1*x19;
    const double x21 = p[10]*x20 + x18;
    const double x22 = p[7]*x21;
    const double x23 = dq[0]*s1;
    const double x24 = c0*x23;
    const double x25 = c1*dq[0];
    const double x26 = s0*x25;
    const double x27 = -x24 - x26;
    const double x28 = dq[1] + dq[2];
    const double x29 = dq[1]*x24 + dq[1]*x26 - dq[2]*x27;
    const double x30 = p[4]*x19;
    const double x31 = 2.0*dq[1]*x23;
    const double x32 = -p[2]*x31 + p[11]*x27*x28 - p[11]*x29 - x30;
    const double x33 = -p[14]*x27*x28 + p[14]*x29 - x10*x32;
    const double x34 = p[15]*s1;
    const double x35 = c1*c1*x19;
    const double x36 = dq[1]*p[10];
    const double x37 = p[5]*x23 + x36;
    const double x38 = p[7]*(dq[0]*dq[1]*p[5]*s1 - dq[1]*x37 - p[10]*x35 - x34);
    const double x39 = p[2]*x20 + x18;
    const double x40 = -c0*x25 + dq[0]*s0*s1;
    const double x41 = -dq[1]*dq[1]*p[2] - p[2]*x35 - x34;
    const double x42 = c0*x41 - p[11]*x28*x28 - p[11]*x40*x40 + s0*x39;
    const double x43 = p[8]*s0;
    const double x44 = x27*x40;
    const double x45 = c0*x39 + p[11]*x44 - s0*x41;
    const double x46 = c0*p[8];
    const double x47 = x42*x43 + x45*x46;
    const double x48 = p[17]*x0;
    const double x49 = p[14]*x44 + x10*x45;
    out[0] = p[12] - c1*(-c1*(c0*c0*x3 - p[7]*(-x2 - x7) + x9) - s1*x6) + p[4]*p[4]*(p[7] + p[8]) + 2.0*p[4]*p[5]*p[7] - s1*(-c1*x6 - s1*(p[7]*x2 + s0*s0*x3)) + x1;
    out[1] = x14;
    out[2] = x15;
    out[3] = x14;
    out[4] = p[7]*x7 + x16 + x9;
    out[5] = x17;
    out[6] = x15;
    out[7] = x17;
    out[8] = x16;
    out[9] = p[17]*dq[0]*x0 - c1*(p[13]*x31 + c0*x33 + p[5]*x38 - x12*(-p[5]*x35 - x23*x36 - x23*x37 - x30) - x32*x4) - p[4]*(c1*(x38 + x42*x46 - x43*x45) - s1*(x22 + x47)) - s1*(-p[5]*x22 - s0*x33);
    out[10] = p[13]*x20 + dq[1]*x48 + p[2]*x47 + x12*x21 + x49;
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
void enp3dof_inverse_dynamics(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double ddq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double x0 = p[21]*p[21];
    const double x1 = p[17]*x0;
    const double x2 = p[16]*x0;
    const double x3 = ddq[0]*s1;
    const double x4 = dq[0]*dq[1];
    const double x5 = c1*x4;
    const double x6 = -x3 - x5;
    const double x7 = dq[0]*dq[0];
    const double x8 = c1*s1*x7;
    const double x9 = -c1*p[15] + p[4]*x3;
    const double x10 = p[7]*(ddq[1]*p[10] - p[5]*x5 - p[5]*x6 + p[10]*x8 + x9);
    const double x11 = dq[0]*s1;
    const double x12 = c1*dq[0];
    const double x13 = -c0*x11 - s0*x12;
    const double x14 = dq[1] + dq[2];
    const double x15 = c1*ddq[0];
    const double x16 = dq[0]*dq[1]*s1 - x15;
    const double x17 = c0*x16 - dq[2]*x13 - s0*x6;
    const double x18 = p[4]*x7;
    const double x19 = s1*x4;
    const double x20 = p[8]*(-p[2]*x16 - p[2]*x19 + p[11]*x13*x14 - p[11]*x17 - x18);
    const double x21 = -p[14]*x13*x14 + p[14]*x17 - p[11]*x20;
    const double x22 = dq[1]*p[10] + p[5]*x11;
    const double x23 = c1*c1*x7;
    const double x24 = p[4]*x15 + p[15]*s1;
    const double x25 = p[7]*(-dq[1]*x22 + p[5]*x16 - p[10]*x23 - x24);
    const double x26 = -c0*x12 + dq[0]*s0*s1;
    const double x27 = ddq[1]*p[2] + p[2]*x8 + x9;
    const double x28 = -dq[1]*dq[1]*p[2] - p[2]*x23 - x24;
    const double x29 = c0*x28 - p[11]*x14*x14 - p[11]*x26*x26 + s0*x27;
    const double x30 = p[8]*s0;
    const double x31 = ddq[1] + ddq[2];
    const double x32 = x13*x26;
    const double x33 = c0*x27 + p[11]*x31 + p[11]*x32 - s0*x28;
    const double x34 = c0*p[8];
    const double x35 = x29*x30 + x33*x34;
    const double x36 = p[14]*x31 + p[14]*x32 + p[11]*p[8]*x33;
    out[0] = p[12]*ddq[0] - c1*(p[13]*x16 + p[13]*x19 + c0*x21 + p[5]*x25 - p[2]*x20 - p[10]*p[7]*(-p[5]*x23 - p[10]*x16 - x11*x22 - x18)) - p[4]*(c1*(x25 + x29*x34 - x30*x33) - s1*(x10 + x35)) + ddq[0]*x2 + dq[0]*x1 - s1*(-p[5]*x10 - s0*x21);
    out[1] = p[13]*ddq[1] + p[13]*x8 + ddq[1]*x2 + dq[1]*x1 + p[2]*x35 + p[10]*x10 + x36;
    out[2] = ddq[2]*x2 + dq[2]*x1 + x36;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 133 (add 40, mul 89, div 0, calls 4)
 */
void enp3dof_kinetic_energy(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[1])
{
    const double s0 = sin(q[2]);
    const double c0 = cos(q[2]);
    const double s1 = sin(q[1]);
    const double c1 = cos(q[1]);
    const double s2 = c0*s1 + c1*s0;
    const double c2 = c0*c1 - s0*s1;
    const double c3 = c1*c1 - s1*s1;
    const double c4 = c1*c2 - s1*s2;
    const double s5 = 2.0*c0*s0;
    const double c5 = c0*c0 - s0*s0;
    const double s6 = c1*s5 + c5*s1;
    const double c6 = c1*c5 - s1*s5;
    const double c7 = c1*c6 - s1*s6;
    const double x0 = dq[1]*dq[2];
    const double x1 = dq[0]*dq[0];
    const double x2 = ((1.0/2.0))*x1;
    const double x3 = dq[1]*dq[1];
    const double x4 = ((1.0/2.0))*x3;
    const double x5 = ((1.0/2.0))*dq[2]*dq[2];
    const double x6 = p[4]*p[7];
    const double x7 = p[11]*p[11];
    const double x8 = p[8]*x7;
    const double x9 = p[2]*p[8];
    const double x10 = p[11]*x9;
    const double x11 = c0*x10;
    const double x12 = p[4]*dq[0];
    const double x13 = dq[1]*s1;
    const double x14 = dq[0]*p[10]*x13;
    const double x15 = p[11]*p[8]*s2*x12;
    const double x16 = p[21]*p[21]*p[16];
    const double x17 = p[4]*p[4];
    const double x18 = p[7]*x2;
    const double x19 = p[2]*p[2];
    const double x20 = p[8]*x4;
    const double x21 = p[10]*p[10]*p[7];
    const double x22 = x1*(((1.0/4.0))*c3 + (1.0/4.0));
    const double x23 = x1*(((1.0/4.0))*c7 + (1.0/4.0));
    out[0] = p[12]*x2 + p[13]*x22 + p[13]*x4 + p[14]*x0 + p[14]*x23 + p[14]*x4 + p[14]*x5 + dq[1]*x15 + dq[2]*x15 + p[5]*p[5]*x18 + p[5]*p[7]*x14 + p[5]*x1*x6 + p[8]*x17*x2 + p[8]*x19*x22 + x0*x11 + x0*x8 + x1*x10*(((1.0/2.0))*c0 + ((1.0/2.0))*c4) + x11*x3 + x12*x13*x9 + x14*x6 + x16*x2 + x16*x4 + x16*x5 + x17*x18 + x19*x20 + x20*x7 + x21*x22 + x21*x4 + x23*x8 + x5*x8;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[ENP3DOF_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 34 (add 10, mul 20, div 0, calls 4)
 */
void enp3dof_potential_energy(const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[1])
{
    const double s0 = sin(q[1]);
    const double c0 = cos(q[1]);
    const double s1 = sin(q[2]);
    const double c1 = cos(q[2]);
    const double s2 = c0*s1 + c1*s0;
    const double x0 = p[15]*p[0];
    const double x1 = p[15]*p[1];
    const double x2 = p[15]*s0;
    out[0] = -p[15]*p[9]*p[6] - p[15]*p[11]*p[8]*s2 - p[2]*p[8]*x2 - p[10]*p[7]*x2 + p[6]*x0 + p[6]*x1 + p[7]*x0 + p[7]*x1 + p[8]*x0 + p[8]*x1;
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1, N m/A, V s/rad, ohm, H, A]
 *   const double p[ENP3DOF_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void enp3dof_drive_constants(const double p[ENP3DOF_NP], double out[ENP3DOF_NQ*6])
{
    out[0] = p[21];
    out[1] = p[21];
    out[2] = p[21];
    out[3] = p[18];
    out[4] = p[18];
    out[5] = p[18];
    out[6] = p[18];
    out[7] = p[18];
    out[8] = p[18];
    out[9] = p[19];
    out[10] = p[19];
    out[11] = p[19];
    out[12] = p[20];
    out[13] = p[20];
    out[14] = p[20];
    out[15] = (3.0/2.0);
    out[16] = (3.0/2.0);
    out[17] = (3.0/2.0);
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

int enp3dof_forward_dynamics(const double q[ENP3DOF_NQ], const double dq[ENP3DOF_NQ], const double tau[ENP3DOF_NQ], const double p[ENP3DOF_NP], double out[ENP3DOF_NQ])
{
    double mass_bias[ENP3DOF_NQ * (ENP3DOF_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + ENP3DOF_NQ * ENP3DOF_NQ;
    int i;
    if (!robogen_all_finite(ENP3DOF_NQ, q) || !robogen_all_finite(ENP3DOF_NQ, dq) || !robogen_all_finite(ENP3DOF_NQ, tau)) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            out[i] = 0.0;
        }
        return ENP3DOF_BAD_INPUT;
    }
    enp3dof_mass_matrix_bias(q, dq, p, mass_bias);
    if (robogen_cholesky(ENP3DOF_NQ, mass) != 0) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            out[i] = 0.0;
        }
        return ENP3DOF_NOT_POSITIVE;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        out[i] = tau[i] - bias[i];
    }
    robogen_cholesky_solve(ENP3DOF_NQ, mass, out);
    return ENP3DOF_OK;
}

static double enp3dof_position_error(const double target[3], const double q[ENP3DOF_NQ], const double p[ENP3DOF_NP], double e[3])
{
    double r[3];
    enp3dof_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

int enp3dof_ik_numeric(const double target[3], const double q0[ENP3DOF_NQ], const double p[ENP3DOF_NP], int max_iterations, double tolerance, double q[ENP3DOF_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[ENP3DOF_NQ];
    double jac[6 * ENP3DOF_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(ENP3DOF_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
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
    return norm <= tolerance ? ENP3DOF_OK : ENP3DOF_NOT_CONVERGED;
}

int enp3dof_ik_closed_form(const double target[3], int branch, const double p[ENP3DOF_NP], double q[3])
{
    const double l01 = p[0] + p[1];
    const double d2 = p[4];
    const double l2 = p[2];
    const double l3 = p[3];
    const double sign1 = (branch == 0 || branch == 1) ? 1.0 : -1.0;
    const double sign3 = (branch == 0 || branch == 2) ? 1.0 : -1.0;
    double rx, ry, rz, rho2, scale, s_sq, w, r2, two_l2l3, c3_num, k_sq, s, k;
    double q1, q2, q3, u, a, b;
    int singular;
    if (branch < 0 || branch > 3 || !robogen_all_finite(3, target)) {
        return ENP3DOF_BAD_INPUT;
    }
    rx = target[0];
    ry = target[1];
    rz = target[2];
    rho2 = rx * rx + ry * ry;
    scale = rho2 > 1.0 ? rho2 : 1.0;
    scale = rz * rz > scale ? rz * rz : scale;
    s_sq = rho2 - d2 * d2;
    w = rz - l01;
    r2 = s_sq + w * w;                            /* III-8 */
    two_l2l3 = 2.0 * l2 * l3;
    c3_num = r2 - l2 * l2 - l3 * l3;              /* = 2 l2 l3 C3 */
    k_sq = (two_l2l3 - c3_num) * (two_l2l3 + c3_num); /* III-10, factored */
    if (s_sq < -1e-12 * scale || k_sq < -1e-12 * scale * scale || two_l2l3 == 0.0) {
        return ENP3DOF_UNREACHABLE;
    }
    s = sqrt(s_sq > 0.0 ? s_sq : 0.0);
    k = sqrt(k_sq > 0.0 ? k_sq : 0.0);
    singular = s_sq <= 1e-12 * scale || k_sq <= 1e-12 * (two_l2l3 * two_l2l3 > 1.0 ? two_l2l3 * two_l2l3 : 1.0) * scale;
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
    q[0] = robogen_wrap_to_pi(q1);
    q[1] = robogen_wrap_to_pi(q2);
    q[2] = robogen_wrap_to_pi(q3);
    return singular ? ENP3DOF_SINGULAR : ENP3DOF_OK;
}
