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
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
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
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s2 = sin(q[1]);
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
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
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

int scara_forward_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double tau[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    double mass_bias[SCARA_NQ * (SCARA_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + SCARA_NQ * SCARA_NQ;
    int i, status = SCARA_OK;
    if (!robogen_all_finite(SCARA_NQ, q) || !robogen_all_finite(SCARA_NQ, dq) || !robogen_all_finite(SCARA_NQ, tau) || !robogen_all_finite(SCARA_NP, p)) {
        status = SCARA_BAD_INPUT;
    } else {
        scara_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(SCARA_NQ * (SCARA_NQ + 1), mass_bias)) {
            status = SCARA_NOT_FINITE;  /* finite inputs, overflowed M or bias (e.g. a huge dq) */
        } else if (robogen_cholesky(SCARA_NQ, mass) != 0) {
            status = SCARA_NOT_POSITIVE;
        } else {
            for (i = 0; i < SCARA_NQ; ++i) {
                out[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(SCARA_NQ, mass, out);
            if (!robogen_all_finite(SCARA_NQ, out)) {
                status = SCARA_NOT_FINITE;  /* e.g. a denormal mass: ddq beyond the double range */
            }
        }
    }
    if (status != SCARA_OK) {
        for (i = 0; i < SCARA_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double scara_position_error(const double target[3], const double q[SCARA_NQ], const double p[SCARA_NP], double e[3])
{
    double r[3];
    scara_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int scara_ik_numeric(const double target[3], const double q0[SCARA_NQ], const double p[SCARA_NP], int max_iterations, double tolerance, double q[SCARA_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[SCARA_NQ];
    double jac[6 * SCARA_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(SCARA_NQ, q0) || !robogen_all_finite(SCARA_NP, p) || max_iterations < 0 || !(tolerance > 0.0)) {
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
        return SCARA_NOT_FINITE;  /* the kinematics overflowed, or the error is beyond the double range */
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
        return SCARA_NOT_FINITE;  /* the kinematics overflowed, or the error is beyond the double range */
    }
    return norm <= tolerance ? SCARA_OK : SCARA_NOT_CONVERGED;
}
