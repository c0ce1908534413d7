/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara_fixed: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "scara_fixed_model.h"
#include "robogen_numeric.h"

const double scara_fixed_default_params[SCARA_FIXED_NP] = {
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

const char *const scara_fixed_param_names[SCARA_FIXED_NP] = {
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

const double scara_fixed_q_lower[SCARA_FIXED_NQ] = { -2.5, -2.5, 0.0, -6.28 };
const double scara_fixed_q_upper[SCARA_FIXED_NQ] = { 2.5, 2.5, 0.3, 6.28 };

static double scara_fixed_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 31 (add 9, mul 16, div 0, calls 6)
 */
void scara_fixed_tool_pose(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                           double out[4*4])
{
    (void)p;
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
    out[12] = 0.325*c1 + 0.275*c12;
    out[13] = 0.325*s1 + 0.275*s12;
    out[14] = 0.35000000000000003 - q[2];
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 17 (add 5, mul 8, div 0, calls 4)
 */
void scara_fixed_position(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                          double out[3])
{
    (void)p;
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    out[0] = 0.325*c1 + 0.275*c12;
    out[1] = 0.325*s1 + 0.275*s12;
    out[2] = 0.35000000000000003 - q[2];
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_fixed_jacobian(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                          double out[6*SCARA_FIXED_NQ])
{
    (void)p;
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 0.275*s12;
    const double x1 = 0.275*c12;
    out[0] = -0.325*s1 - x0;
    out[1] = 0.325*c1 + x1;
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
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_fixed_analytic_jacobian(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                                   double out[3*SCARA_FIXED_NQ])
{
    (void)p;
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 0.275*s12;
    const double x1 = 0.275*c12;
    out[0] = -0.325*s1 - x0;
    out[1] = 0.325*c1 + x1;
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
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 31 (add 8, mul 19, div 0, calls 4)
 */
void scara_fixed_jacobian_dot_dq(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                                 const double p[SCARA_FIXED_NP], double out[6])
{
    (void)p;
    const double s1 = sin(q[0]);
    const double c1 = cos(q[0]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = dq[0]*dq[0];
    const double x1 = 0.325*x0;
    const double x2 = 0.275*c12;
    const double x3 = dq[1]*dq[1];
    const double x4 = 2.0*dq[0]*dq[1];
    const double x5 = 0.275*s12;
    out[0] = -c1*x1 - x0*x2 - x2*x3 - x2*x4;
    out[1] = -s1*x1 - x0*x5 - x3*x5 - x4*x5;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 2 (add 0, mul 1, div 0, calls 1)
 */
void scara_fixed_jacobian_det(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                              double out[1])
{
    (void)p;
    const double s2 = sin(q[1]);
    out[0] = 0.08937500000000001*s2;
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 5 (add 2, mul 2, div 0, calls 1)
 */
void scara_fixed_mass_matrix(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                             double out[SCARA_FIXED_NQ*SCARA_FIXED_NQ])
{
    (void)p;
    const double c2 = cos(q[1]);
    const double x2 = 0.31281250000000005*c2;
    const double x5 = 0.21467083333333337 + x2;
    out[0] = 1.0068583333333334 + 2.0*x2;
    out[1] = x5;
    out[2] = 0.0;
    out[3] = -0.0002;
    out[4] = x5;
    out[5] = 0.21467083333333337;
    out[6] = 0.0;
    out[7] = -0.0002;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 1.5;
    out[11] = 0.0;
    out[12] = -0.0002;
    out[13] = -0.0002;
    out[14] = 0.0;
    out[15] = 0.0002;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 46 (add 16, mul 26, div 0, calls 4)
 */
void scara_fixed_coriolis(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                          const double p[SCARA_FIXED_NP], double out[SCARA_FIXED_NQ])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x0 = dq[0]*dq[0];
    const double x1 = 0.325*x0;
    const double x2 = s2*x1;
    const double x3 = 4.0*x2;
    const double x4 = c2*x1;
    const double x5 = 0.275*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x6 = -x4 - x5;
    const double x7 = c4*x6 - s4*x2;
    const double x8 = 0.5*s4;
    const double x9 = x7*x8;
    const double x10 = -c4*x2 - s4*x6;
    const double x11 = 0.5*c4;
    const double x12 = x10*x11;
    const double x13 = 0.275*(0.325*s2*x0 - x12 - x9) + 0.1375*x3;
    out[0] = 0.325*(c2*(-x12 + x2 + x3 - x9) + s2*(4.0*(-0.5*x5 - x4) - x10*x8 + x11*x7 + x6))
        + x13;
    out[1] = x13;
    out[2] = 0.0;
    out[3] = 0.0;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 55 (add 19, mul 32, div 0, calls 4)
 */
void scara_fixed_coriolis_matrix(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                                 const double p[SCARA_FIXED_NP],
                                 double out[SCARA_FIXED_NQ*SCARA_FIXED_NQ])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x0 = 0.325*dq[0];
    const double x1 = s2*x0;
    const double x2 = 4.0*x1;
    const double x3 = c2*x0;
    const double x4 = 0.275*(dq[0] + dq[1]);
    const double x5 = -x3 - x4;
    const double x6 = c4*x5 - s4*x1;
    const double x7 = 0.5*s4;
    const double x8 = x6*x7;
    const double x9 = -c4*x1 - s4*x5;
    const double x10 = 0.5*c4;
    const double x11 = x10*x9;
    const double x12 = ((1.0/2.0))*x4;
    const double x13 = 0.275*(0.325*dq[0]*s2 - x11 - x8) + 0.1375*x2;
    const double x14 = 0.5*x4;
    out[0] = 0.325*(c2*(x1 - x11 + x2 - x8) + s2*(4.0*(-x12 - x3) + x10*x6 + x5 - x7*x9)) + x13;
    out[1] = x13;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.325*s2*(-4.0*x12 - c4*c4*x14 - s4*s4*x14 - x4);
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
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void scara_fixed_gravity(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                         double out[SCARA_FIXED_NQ])
{
    (void)q;
    (void)p;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = -14.715;
    out[3] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 19 (add 5, mul 10, div 0, calls 4)
 */
void scara_fixed_friction(const double dq[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                          double out[SCARA_FIXED_NQ])
{
    (void)p;
    const double x0 = scara_fixed_sign(dq[0]);
    out[0] = -0.05*x0*x0 + 0.3*dq[0] + 0.85*x0;
    out[1] = 0.5*scara_fixed_sign(dq[1]) + 0.2*dq[1];
    out[2] = 2.0*scara_fixed_sign(dq[2]) + 5.0*dq[2];
    out[3] = 0.05*scara_fixed_sign(dq[3]) + 0.01*dq[3];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 68 (add 24, mul 36, div 0, calls 8)
 */
void scara_fixed_bias(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                      const double p[SCARA_FIXED_NP], double out[SCARA_FIXED_NQ])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x0 = scara_fixed_sign(dq[0]);
    const double x1 = dq[0]*dq[0];
    const double x2 = 0.325*x1;
    const double x3 = s2*x2;
    const double x4 = 4.0*x3;
    const double x5 = c2*x2;
    const double x6 = 0.275*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x7 = -x5 - x6;
    const double x8 = c4*x7 - s4*x3;
    const double x9 = 0.5*s4;
    const double x10 = x8*x9;
    const double x11 = -c4*x3 - s4*x7;
    const double x12 = 0.5*c4;
    const double x13 = x11*x12;
    const double x14 = 0.275*(0.325*s2*x1 - x10 - x13) + 0.1375*x4;
    out[0] = 0.325*(c2*(-x10 - x13 + x3 + x4) + s2*(4.0*(-0.5*x6 - x5) - x11*x9 + x12*x8 + x7))
        - 0.05*x0*x0 + 0.3*dq[0] + 0.85*x0 + x14;
    out[1] = 0.5*scara_fixed_sign(dq[1]) + 0.2*dq[1] + x14;
    out[2] = 5.0*dq[2] - 14.715 + 2.0*scara_fixed_sign(dq[2]);
    out[3] = 0.01*dq[3] + 0.05*scara_fixed_sign(dq[3]);
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x5, column-major (element (i, j) at out[i + 4*j])
 *   operations: 72 (add 25, mul 39, div 0, calls 8)
 */
void scara_fixed_mass_matrix_bias(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                                  const double p[SCARA_FIXED_NP],
                                  double out[SCARA_FIXED_NQ*(SCARA_FIXED_NQ+1)])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x3 = 0.325*c2;
    const double x4 = 0.9625000000000001*x3;
    const double x7 = 0.21467083333333337 + x4;
    const double x9 = scara_fixed_sign(dq[0]);
    const double x10 = dq[0]*dq[0];
    const double x11 = 0.325*s2*x10;
    const double x12 = x10*x3;
    const double x13 = 0.275*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x14 = -x12 - x13;
    const double x15 = c4*x14 - s4*x11;
    const double x16 = 0.5*s4;
    const double x17 = x15*x16;
    const double x18 = -c4*x11 - s4*x14;
    const double x19 = 0.5*c4;
    const double x20 = x18*x19;
    const double x21 = 0.275*(0.325*s2*x10 - x17 - x20) + 0.55*x11;
    out[0] = 1.0068583333333334 + 2.0*x4;
    out[1] = x7;
    out[2] = 0.0;
    out[3] = -0.0002;
    out[4] = x7;
    out[5] = 0.21467083333333337;
    out[6] = 0.0;
    out[7] = -0.0002;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 1.5;
    out[11] = 0.0;
    out[12] = -0.0002;
    out[13] = -0.0002;
    out[14] = 0.0;
    out[15] = 0.0002;
    out[16] = 0.325*(c2*(5.0*x11 - x17 - x20) + s2*(4.0*(-0.5*x13 - x12) + x14 + x15*x19 - x16*x18))
        - 0.05*x9*x9 + 0.3*dq[0] + 0.85*x9 + x21;
    out[17] = 0.2*dq[1] + 0.5*scara_fixed_sign(dq[1]) + x21;
    out[18] = 5.0*dq[2] - 14.715 + 2.0*scara_fixed_sign(dq[2]);
    out[19] = 0.05*scara_fixed_sign(dq[3]) + 0.01*dq[3];
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 85 (add 33, mul 44, div 0, calls 8)
 */
void scara_fixed_inverse_dynamics(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                                  const double ddq[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                                  double out[SCARA_FIXED_NQ])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x0 = scara_fixed_sign(dq[0]);
    const double x1 = ddq[0] + ddq[1];
    const double x2 = 0.275*x1;
    const double x3 = 0.325*dq[0]*dq[0];
    const double x4 = 0.325*c2*ddq[0] + s2*x3;
    const double x5 = 0.5*x2 + x4;
    const double x6 = -x2 - x4;
    const double x7 = 0.275*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x8 = -0.325*ddq[0]*s2 + c2*x3;
    const double x9 = -x7 - x8;
    const double x10 = c4*x9 + s4*x6;
    const double x11 = 0.5*s4;
    const double x12 = c4*x6 - s4*x9;
    const double x13 = 0.5*c4;
    const double x14 = x10*x11 + x12*x13 + x6;
    const double x15 = 0.0002*(ddq[3] - x1);
    const double x16 = -0.275*x14 + 0.02540833333333334*x1 + 0.55*x5 - x15;
    const double x17 = -9.81 + ddq[2];
    out[0] = 0.325*(c2*(4.0*x5 - x14) + s2*(4.0*(-0.5*x7 - x8) + x10*x13 - x11*x12 + x9))
        + 0.21125000000000002*ddq[0] - 0.05*x0*x0 + 0.3*dq[0] + 0.85*x0 + x16;
    out[1] = 0.2*dq[1] + 0.5*scara_fixed_sign(dq[1]) + x16;
    out[2] = 2.0*scara_fixed_sign(dq[2]) + 5.0*dq[2] + 1.5*x17;
    out[3] = 0.01*dq[3] + 0.05*scara_fixed_sign(dq[3]) + x15;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 53 (add 19, mul 30, div 0, calls 4)
 */
void scara_fixed_kinetic_energy(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ],
                                const double p[SCARA_FIXED_NP], double out[1])
{
    (void)p;
    const double s4 = sin(q[3]);
    const double c4 = cos(q[3]);
    const double s2 = sin(q[1]);
    const double c2 = cos(q[1]);
    const double x0 = 0.10562500000000001*dq[0]*dq[0];
    const double x1 = dq[0] + dq[1];
    const double x2 = 0.0002*dq[0] + 0.0002*dq[1];
    const double x3 = s2*s2*x0;
    const double x4 = 0.325*dq[0];
    const double x5 = c2*x4;
    const double x6 = 0.275*x1;
    const double x7 = dq[2]*dq[2];
    const double x8 = -x5 - x6;
    const double x9 = s2*x4;
    out[0] = 0.5*x1*x2 + 0.5*(dq[3] - x1)*(0.0002*dq[3] - x2) + 0.5*(x3 + x7 + x8*x8) + 2.0*(x3
        + (0.5*x6 + x5)*(0.5*x6 + x5)) + 0.25*(x7 + (c4*x8 - s4*x9)*(c4*x8 - s4*x9) + (c4*x9
        + s4*x8)*(c4*x9 + s4*x8)) + 0.012604166666666668*x1*x1 + x0;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[SCARA_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 9 (add 6, mul 3, div 0, calls 0)
 */
void scara_fixed_potential_energy(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                                  double out[1])
{
    (void)p;
    out[0] = 39.24 + 0.9810000000000001 + 9.81*(0.4 - q[2]) - 0.5*(-9.81*(0.35000000000000003
        - q[2]) - 0.1962);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[SCARA_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x6, column-major (element (i, j) at out[i + 4*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void scara_fixed_drive_constants(const double p[SCARA_FIXED_NP], double out[SCARA_FIXED_NQ*6])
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

void scara_fixed_manipulability(const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP], double out[1])
{
    static const int rows[SCARA_FIXED_NTASK] = { 0, 1, 2, 5 };
    double jac[6 * SCARA_FIXED_NQ];
    double gram[SCARA_FIXED_NTASK * SCARA_FIXED_NTASK];
    double w = 1.0;
    int i;
    scara_fixed_jacobian(q, p, jac);
    robogen_row_gram(SCARA_FIXED_NTASK, rows, SCARA_FIXED_NQ, jac, 0.0, gram);
    if (robogen_cholesky(SCARA_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < SCARA_FIXED_NTASK; ++i) {
        w *= gram[i + SCARA_FIXED_NTASK * i];
    }
    out[0] = w;
}

int scara_fixed_forward_dynamics(const double q[SCARA_FIXED_NQ], const double dq[SCARA_FIXED_NQ], const double tau[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP], double out[SCARA_FIXED_NQ])
{
    double mass_bias[SCARA_FIXED_NQ * (SCARA_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + SCARA_FIXED_NQ * SCARA_FIXED_NQ;
    int i, status = SCARA_FIXED_OK;
    if (!robogen_all_finite(SCARA_FIXED_NQ, q) || !robogen_all_finite(SCARA_FIXED_NQ, dq) || !robogen_all_finite(SCARA_FIXED_NQ, tau)) {
        status = SCARA_FIXED_BAD_INPUT;
    } else {
        scara_fixed_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(SCARA_FIXED_NQ * (SCARA_FIXED_NQ + 1), mass_bias)) {
            status = SCARA_FIXED_NOT_FINITE;  /* finite inputs, overflowed M or bias (e.g. a huge dq) */
        } else if (robogen_cholesky(SCARA_FIXED_NQ, mass) != 0) {
            status = SCARA_FIXED_NOT_POSITIVE;
        } else {
            for (i = 0; i < SCARA_FIXED_NQ; ++i) {
                out[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(SCARA_FIXED_NQ, mass, out);
            if (!robogen_all_finite(SCARA_FIXED_NQ, out)) {
                status = SCARA_FIXED_NOT_FINITE;  /* e.g. a denormal mass: ddq beyond the double range */
            }
        }
    }
    if (status != SCARA_FIXED_OK) {
        for (i = 0; i < SCARA_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double scara_fixed_position_error(const double target[3], const double q[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP], double e[3])
{
    double r[3];
    scara_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int scara_fixed_ik_numeric(const double target[3], const double q0[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP], int max_iterations, double tolerance, double q[SCARA_FIXED_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[SCARA_FIXED_NQ];
    double jac[6 * SCARA_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(SCARA_FIXED_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return SCARA_FIXED_BAD_INPUT;
    }
    for (i = 0; i < SCARA_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], scara_fixed_q_lower[i], scara_fixed_q_upper[i]);
    }
    norm = scara_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        scara_fixed_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, SCARA_FIXED_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < SCARA_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, scara_fixed_q_lower[k], scara_fixed_q_upper[k]);
        }
        norm_new = scara_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < SCARA_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(SCARA_FIXED_NQ, q)) {
        return SCARA_FIXED_NOT_FINITE;  /* the kinematics overflowed, or the error is beyond the double range */
    }
    return norm <= tolerance ? SCARA_FIXED_OK : SCARA_FIXED_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double scara_fixed_pose_error(const double target[16], double wp, double wo, const double q[SCARA_FIXED_NQ],
                                 const double p[SCARA_FIXED_NP], double e[6])
{
    double pose[16];
    int i;
    scara_fixed_tool_pose(q, p, pose);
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
static int scara_fixed_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int scara_fixed_ik_pose(const double target[16], const double q0[SCARA_FIXED_NQ], const double p[SCARA_FIXED_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[SCARA_FIXED_NQ], double *residual)
{
    double e[6], e_new[6], b[SCARA_FIXED_NQ], a[SCARA_FIXED_NQ * SCARA_FIXED_NQ], cand[SCARA_FIXED_NQ];
    double jac[6 * SCARA_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!scara_fixed_valid_pose(target) || !robogen_all_finite(SCARA_FIXED_NQ, q0) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return SCARA_FIXED_BAD_INPUT;
    }
    for (i = 0; i < SCARA_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], scara_fixed_q_lower[i], scara_fixed_q_upper[i]);
    }
    norm = scara_fixed_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        scara_fixed_jacobian(q, p, jac);
        for (k = 0; k < SCARA_FIXED_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < SCARA_FIXED_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < SCARA_FIXED_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + SCARA_FIXED_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(SCARA_FIXED_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < SCARA_FIXED_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], scara_fixed_q_lower[k], scara_fixed_q_upper[k]);
        }
        norm_new = scara_fixed_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < SCARA_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(SCARA_FIXED_NQ, q)) {
        return SCARA_FIXED_NOT_FINITE;  /* the kinematics overflowed, or the error is beyond the double range */
    }
    return norm <= tolerance ? SCARA_FIXED_OK : SCARA_FIXED_NOT_CONVERGED;
}
