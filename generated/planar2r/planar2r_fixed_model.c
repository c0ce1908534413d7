/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r_fixed: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "planar2r_fixed_model.h"
#include "robogen_numeric.h"

const double planar2r_fixed_default_params[PLANAR2R_FIXED_NP] = {
    1.0,  /* l1 */
    0.8,  /* l2 */
    0.5,  /* lc1 */
    0.4,  /* lc2 */
    1.5,  /* m1 */
    1.0,  /* m2 */
    0.125,  /* I1 */
    0.05333333333333334,  /* I2 */
    9.81  /* g0 */
};

const char *const planar2r_fixed_param_names[PLANAR2R_FIXED_NP] = {
    "l1",
    "l2",
    "lc1",
    "lc2",
    "m1",
    "m2",
    "I1",
    "I2",
    "g0"
};

const char *const planar2r_fixed_regressor_names[PLANAR2R_FIXED_NR] = {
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
    "fv1",
    "fc1",
    "fv2",
    "fc2"
};

const char *const planar2r_fixed_base_regressor_names[PLANAR2R_FIXED_NB] = {
    "mx1R",
    "my1",
    "zz1R",
    "mx2",
    "my2",
    "zz2",
    "fv1",
    "fc1",
    "fv2",
    "fc2"
};

const double planar2r_fixed_q_lower[PLANAR2R_FIXED_NQ] = { -3.141592653589793, -3.141592653589793 };
const double planar2r_fixed_q_upper[PLANAR2R_FIXED_NQ] = { 3.141592653589793, 3.141592653589793 };

static double planar2r_fixed_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 14 (add 4, mul 6, div 0, calls 4)
 */
void planar2r_fixed_tool_pose(const double q[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                              double out[4*4])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    out[0] = c12;
    out[1] = s12;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = -s12;
    out[5] = c12;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 1.0;
    out[11] = 0.0;
    out[12] = 0.8*c12 + c1;
    out[13] = 0.8*s12 + s1;
    out[14] = 0.0;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 14 (add 4, mul 6, div 0, calls 4)
 */
void planar2r_fixed_position(const double q[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                             double out[3])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    out[0] = 0.8*c12 + c1;
    out[1] = 0.8*s12 + s1;
    out[2] = 0.0;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x2, column-major (element (i, j) at out[i + 6*j])
 *   operations: 14 (add 4, mul 6, div 0, calls 4)
 */
void planar2r_fixed_jacobian(const double q[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                             double out[6*PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 0.8*s12;
    const double x1 = 0.8*c12;
    out[0] = -s1 - x0;
    out[1] = c1 + x1;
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
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x2, column-major (element (i, j) at out[i + 3*j])
 *   operations: 14 (add 4, mul 6, div 0, calls 4)
 */
void planar2r_fixed_analytic_jacobian(const double q[PLANAR2R_FIXED_NQ],
                                      const double p[PLANAR2R_FIXED_NP],
                                      double out[3*PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 0.8*s12;
    const double x1 = 0.8*c12;
    out[0] = -s1 - x0;
    out[1] = c1 + x1;
    out[2] = 0.0;
    out[3] = -x0;
    out[4] = x1;
    out[5] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 30 (add 8, mul 18, div 0, calls 4)
 */
void planar2r_fixed_jacobian_dot_dq(const double q[PLANAR2R_FIXED_NQ],
                                    const double dq[PLANAR2R_FIXED_NQ],
                                    const double p[PLANAR2R_FIXED_NP], double out[6])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = dq[0]*dq[0];
    const double x1 = x0;
    const double x2 = 0.8*c12;
    const double x3 = dq[1]*dq[1];
    const double x4 = 2.0*dq[0]*dq[1];
    const double x5 = 0.8*s12;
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
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 14 (add 4, mul 6, div 0, calls 4)
 */
void planar2r_fixed_jacobian_derivatives(const double q[PLANAR2R_FIXED_NQ],
                                         const double p[PLANAR2R_FIXED_NP],
                                         double out[6*PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 0.8*c12;
    const double x1 = 0.8*s12;
    const double x2 = -x0;
    const double x3 = -x1;
    out[0] = -c1 - x0;
    out[1] = -s1 - x1;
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
    out[12] = x2;
    out[13] = x3;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = x2;
    out[19] = x3;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 2 (add 0, mul 1, div 0, calls 1)
 */
void planar2r_fixed_jacobian_det(const double q[PLANAR2R_FIXED_NQ],
                                 const double p[PLANAR2R_FIXED_NP], double out[1])
{
    (void)p;
    const double s2 = robogen_sin(q[1]);
    out[0] = 0.8*s2;
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the derived
 *   model
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x2, column-major (element (i, j) at out[i + 2*j])
 *   operations: 5 (add 2, mul 2, div 0, calls 1)
 */
void planar2r_fixed_mass_matrix(const double q[PLANAR2R_FIXED_NQ],
                                const double p[PLANAR2R_FIXED_NP],
                                double out[PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NQ])
{
    (void)p;
    const double c2 = robogen_cos(q[1]);
    const double x0 = 0.4*c2;
    const double x2 = 0.21333333333333335 + x0;
    out[0] = 1.7133333333333334 + 2.0*x0;
    out[1] = x2;
    out[2] = x2;
    out[3] = 0.21333333333333335;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 10 (add 1, mul 8, div 0, calls 1)
 */
void planar2r_fixed_coriolis(const double q[PLANAR2R_FIXED_NQ], const double dq[PLANAR2R_FIXED_NQ],
                             const double p[PLANAR2R_FIXED_NP], double out[PLANAR2R_FIXED_NQ])
{
    (void)p;
    const double s2 = robogen_sin(q[1]);
    const double x0 = 0.4*s2;
    out[0] = -2.0*dq[0]*dq[1]*x0 - dq[1]*dq[1]*x0;
    out[1] = dq[0]*dq[0]*x0;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x2, column-major (element (i, j) at out[i + 2*j])
 *   operations: 5 (add 1, mul 3, div 0, calls 1)
 */
void planar2r_fixed_coriolis_matrix(const double q[PLANAR2R_FIXED_NQ],
                                    const double dq[PLANAR2R_FIXED_NQ],
                                    const double p[PLANAR2R_FIXED_NP],
                                    double out[PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NQ])
{
    (void)p;
    const double s2 = robogen_sin(q[1]);
    const double x0 = 0.4*s2;
    const double x1 = dq[1]*x0;
    const double x2 = dq[0]*x0;
    out[0] = -x1;
    out[1] = x2;
    out[2] = -x1 - x2;
    out[3] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 11 (add 2, mul 5, div 0, calls 4)
 */
void planar2r_fixed_gravity(const double q[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                            double out[PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double c12 = c1*c2 - s1*s2;
    const double x0 = 9.81*c1;
    const double x1 = 3.9240000000000004*c12;
    out[0] = 1.75*x0 + x1;
    out[1] = x1;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 8 (add 2, mul 4, div 0, calls 2)
 */
void planar2r_fixed_friction(const double dq[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                             double out[PLANAR2R_FIXED_NQ])
{
    (void)p;
    out[0] = 0.1*planar2r_fixed_sign(dq[0]) + 0.05*dq[0];
    out[1] = 0.1*planar2r_fixed_sign(dq[1]) + 0.05*dq[1];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 29 (add 9, mul 14, div 0, calls 6)
 */
void planar2r_fixed_bias(const double q[PLANAR2R_FIXED_NQ], const double dq[PLANAR2R_FIXED_NQ],
                         const double p[PLANAR2R_FIXED_NP], double out[PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 9.81*c1;
    const double x1 = 0.4*(c2*x0 - s2*(9.81*s1 - dq[0]*dq[0]));
    out[0] = -0.4*s2*(dq[0] + dq[1])*(dq[0] + dq[1]) + 0.1*planar2r_fixed_sign(dq[0]) + 0.05*dq[0]
        + 1.7500000000000004*x0 + x1;
    out[1] = 0.1*planar2r_fixed_sign(dq[1]) + 0.05*dq[1] + x1;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the derived model
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x3, column-major (element (i, j) at out[i + 2*j])
 *   operations: 33 (add 11, mul 16, div 0, calls 6)
 */
void planar2r_fixed_mass_matrix_bias(const double q[PLANAR2R_FIXED_NQ],
                                     const double dq[PLANAR2R_FIXED_NQ],
                                     const double p[PLANAR2R_FIXED_NP],
                                     double out[PLANAR2R_FIXED_NQ*(PLANAR2R_FIXED_NQ+1)])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 0.4*c2;
    const double x2 = 0.21333333333333335 + x0;
    const double x3 = 9.81*c1;
    const double x4 = 0.4*(c2*x3 - s2*(9.81*s1 - dq[0]*dq[0]));
    out[0] = 1.7133333333333334 + 2.0*x0;
    out[1] = x2;
    out[2] = x2;
    out[3] = 0.21333333333333335;
    out[4] = -0.4*s2*(dq[0] + dq[1])*(dq[0] + dq[1]) + 0.1*planar2r_fixed_sign(dq[0]) + 0.05*dq[0]
        + 1.7500000000000004*x3 + x4;
    out[5] = 0.1*planar2r_fixed_sign(dq[1]) + 0.05*dq[1] + x4;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 38 (add 14, mul 18, div 0, calls 6)
 */
void planar2r_fixed_inverse_dynamics(const double q[PLANAR2R_FIXED_NQ],
                                     const double dq[PLANAR2R_FIXED_NQ],
                                     const double ddq[PLANAR2R_FIXED_NQ],
                                     const double p[PLANAR2R_FIXED_NP],
                                     double out[PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = ddq[0] + ddq[1];
    const double x1 = 9.81*c1;
    const double x2 = 0.4*(c2*(ddq[0] + x1) - s2*(9.81*s1 - dq[0]*dq[0])) + 0.21333333333333337*x0;
    out[0] = 0.4*c2*x0 - 0.4*s2*(dq[0] + dq[1])*(dq[0] + dq[1]) + 0.1*planar2r_fixed_sign(dq[0])
        + 0.05*dq[0] + 1.7500000000000004*x1 + 1.4999999999999987*ddq[0] + x2;
    out[1] = 0.1*planar2r_fixed_sign(dq[1]) + 0.05*dq[1] + x2;
}

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x4, column-major (element (i, j) at out[i + 2*j])
 *   operations: 37 (add 12, mul 21, div 0, calls 4)
 */
void planar2r_fixed_inverse_dynamics_derivatives(const double q[PLANAR2R_FIXED_NQ],
                                                 const double dq[PLANAR2R_FIXED_NQ],
                                                 const double ddq[PLANAR2R_FIXED_NQ],
                                                 const double p[PLANAR2R_FIXED_NP],
                                                 double out[PLANAR2R_FIXED_NQ*2*PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 9.81*s1;
    const double x1 = 9.81*c1;
    const double x2 = -c2*x0 - s2*x1;
    const double x3 = 0.4*s2;
    const double x4 = 0.4*(-c2*(9.81*s1 - dq[0]*dq[0]) - s2*(ddq[0] + x1));
    const double x5 = 2.0*dq[0];
    const double x6 = x3;
    const double x7 = x5*x6;
    const double x8 = -x6*(2.0*dq[1] + x5);
    out[0] = 0.4*x2 - 1.7500000000000004*x0;
    out[1] = 0.4*x2;
    out[2] = -0.4*c2*(dq[0] + dq[1])*(dq[0] + dq[1]) - x3*(ddq[0] + ddq[1]) + x4;
    out[3] = x4;
    out[4] = 0.05 + x7 + x8;
    out[5] = x7;
    out[6] = x8;
    out[7] = (1.0/20.0);
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 18 (add 5, mul 12, div 0, calls 1)
 */
void planar2r_fixed_kinetic_energy(const double q[PLANAR2R_FIXED_NQ],
                                   const double dq[PLANAR2R_FIXED_NQ],
                                   const double p[PLANAR2R_FIXED_NP], double out[1])
{
    (void)p;
    const double c2 = robogen_cos(q[1]);
    const double x0 = dq[0]*dq[1];
    const double x1 = dq[0]*dq[0];
    const double x2 = ((1.0/2.0))*x1;
    const double x3 = ((1.0/2.0))*dq[1]*dq[1];
    const double x6 = 0.4*c2;
    const double x7 = x2;
    out[0] = 0.21333333333333335*x0 + 0.21333333333333335*x3 + 0.5533333333333333*x2 + 1.16*x7
        + x0*x6 + x1*x6;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 11 (add 2, mul 5, div 0, calls 4)
 */
void planar2r_fixed_potential_energy(const double q[PLANAR2R_FIXED_NQ],
                                     const double p[PLANAR2R_FIXED_NP], double out[1])
{
    (void)p;
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    const double s12 = c1*s2 + c2*s1;
    const double x0 = 9.81*s1;
    out[0] = 1.75*x0 + 3.9240000000000004*s12;
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x6, column-major (element (i, j) at out[i + 2*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void planar2r_fixed_drive_constants(const double p[PLANAR2R_FIXED_NP],
                                    double out[PLANAR2R_FIXED_NQ*6])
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
}

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter PLANAR2R_FIXED_REG_* = j (the table above)
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x24, column-major (element (i, j) at out[i + 2*j])
 *   operations: 32 (add 11, mul 15, div 0, calls 6)
 */
void planar2r_fixed_regressor(const double q[PLANAR2R_FIXED_NQ], const double dq[PLANAR2R_FIXED_NQ],
                              const double ddq[PLANAR2R_FIXED_NQ],
                              const double p[PLANAR2R_FIXED_NP],
                              double out[PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NR])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 9.81*c1;
    const double x1 = -9.81*s1;
    const double x2 = ddq[0] + x0;
    const double x3 = -dq[0]*dq[0] - x1;
    const double x4 = c2*x3 + s2*x2;
    const double x5 = c2*x2 - s2*x3;
    const double x6 = ddq[0] + ddq[1];
    const double x7 = dq[0] + dq[1];
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = x0;
    out[3] = 0.0;
    out[4] = x1;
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
    out[18] = ddq[0];
    out[19] = 0.0;
    out[20] = c2*x5 + s2*x4;
    out[21] = 0.0;
    out[22] = c2*x6 - s2*x7*x7 + x5;
    out[23] = x5;
    out[24] = -c2*x7*x7 - s2*x6 - x4;
    out[25] = -x4;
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
    out[38] = x6;
    out[39] = x6;
    out[40] = dq[0];
    out[41] = 0.0;
    out[42] = planar2r_fixed_sign(dq[0]);
    out[43] = 0.0;
    out[44] = 0.0;
    out[45] = dq[1];
    out[46] = 0.0;
    out[47] = planar2r_fixed_sign(dq[1]);
}

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter PLANAR2R_FIXED_BASE_* = j (the table above)
 *   const double q[PLANAR2R_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 2x10, column-major (element (i, j) at out[i + 2*j])
 *   operations: 29 (add 10, mul 13, div 0, calls 6)
 */
void planar2r_fixed_base_regressor(const double q[PLANAR2R_FIXED_NQ],
                                   const double dq[PLANAR2R_FIXED_NQ],
                                   const double ddq[PLANAR2R_FIXED_NQ],
                                   const double p[PLANAR2R_FIXED_NP],
                                   double out[PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NB])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 9.81*c1;
    const double x1 = -9.81*s1;
    const double x2 = ddq[0] + ddq[1];
    const double x3 = dq[0] + dq[1];
    const double x4 = ddq[0] + x0;
    const double x5 = -dq[0]*dq[0] - x1;
    const double x6 = c2*x4 - s2*x5;
    const double x7 = c2*x5 + s2*x4;
    out[0] = x0;
    out[1] = 0.0;
    out[2] = x1;
    out[3] = 0.0;
    out[4] = ddq[0];
    out[5] = 0.0;
    out[6] = c2*x2 - s2*x3*x3 + x6;
    out[7] = x6;
    out[8] = -c2*x3*x3 - s2*x2 - x7;
    out[9] = -x7;
    out[10] = x2;
    out[11] = x2;
    out[12] = dq[0];
    out[13] = 0.0;
    out[14] = planar2r_fixed_sign(dq[0]);
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = dq[1];
    out[18] = 0.0;
    out[19] = planar2r_fixed_sign(dq[1]);
}

void planar2r_fixed_manipulability(const double q[PLANAR2R_FIXED_NQ],
                                   const double p[PLANAR2R_FIXED_NP], double out[1])
{
    static const int rows[PLANAR2R_FIXED_NTASK] = { 0, 1 };
    double jac[6 * PLANAR2R_FIXED_NQ];
    double gram[PLANAR2R_FIXED_NTASK * PLANAR2R_FIXED_NTASK];
    double w = 1.0;
    int i;
    planar2r_fixed_jacobian(q, p, jac);
    robogen_row_gram(PLANAR2R_FIXED_NTASK, rows, PLANAR2R_FIXED_NQ, jac, 0.0, gram);
    if (robogen_cholesky(PLANAR2R_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < PLANAR2R_FIXED_NTASK; ++i) {
        w *= gram[i + PLANAR2R_FIXED_NTASK * i];
    }
    out[0] = w;
}

/* Forward dynamics without the input checks: M + Gr^2 Ma and bias from one
 * pass, then (M + Gr^2 Ma) ddq = tau - bias by L D L^T, unrolled, base to tip
 * (1 entries of L below the diagonal; no square root, one division per joint).
 * pivots[]: D in elimination order, for robogen_ldlt_status. */
static void planar2r_fixed_forward_dynamics_unchecked(const double q[PLANAR2R_FIXED_NQ], const double dq[PLANAR2R_FIXED_NQ],
                                                      const double tau[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                                                      double out[PLANAR2R_FIXED_NQ], double pivots[PLANAR2R_FIXED_NQ])
{
    (void)p;
    double s2, c2;
    robogen_sincos(q[1], &s2, &c2);
    double s1, c1;
    robogen_sincos(q[0], &s1, &c1);
    const double x0 = 0.4*c2;
    const double x2 = 0.21333333333333335 + x0;
    const double x3 = 9.81*c1;
    const double x4 = 0.4*(c2*x3 - s2*(9.81*s1 - dq[0]*dq[0]));
    const double fd_m0_0 = 1.7133333333333334 + 2.0*x0;
    const double fd_m1_0 = x2;
    const double fd_m1_1 = 0.21333333333333335;
    const double fd_h0 = -0.4*s2*(dq[0] + dq[1])*(dq[0] + dq[1]) + 0.1*planar2r_fixed_sign(dq[0])
        + 0.05*dq[0] + 1.7500000000000004*x3 + x4;
    const double fd_h1 = 0.1*planar2r_fixed_sign(dq[1]) + 0.05*dq[1] + x4;
    const double fd_d0 = fd_m0_0;
    const double fd_r0 = 1.0/fd_d0;
    const double fd_t1_0 = fd_m1_0;
    const double fd_l1_0 = fd_t1_0*fd_r0;
    const double fd_d1 = fd_m1_1 - fd_t1_0*fd_l1_0;
    const double fd_r1 = 1.0/fd_d1;
    const double fd_y0 = tau[0] - fd_h0;
    const double fd_y1 = tau[1] - fd_h1 - fd_l1_0*fd_y0;
    const double fd_ddq1 = fd_y1*fd_r1;
    const double fd_ddq0 = fd_y0*fd_r0 - fd_l1_0*fd_ddq1;
    out[0] = fd_ddq0;
    out[1] = fd_ddq1;
    pivots[0] = fd_d0;
    pivots[1] = fd_d1;
}

int planar2r_fixed_forward_dynamics(const double q[PLANAR2R_FIXED_NQ],
                                    const double dq[PLANAR2R_FIXED_NQ],
                                    const double tau[PLANAR2R_FIXED_NQ],
                                    const double p[PLANAR2R_FIXED_NP],
                                    double out[PLANAR2R_FIXED_NQ])
{
    double pivots[PLANAR2R_FIXED_NQ];
    int i, status = PLANAR2R_FIXED_OK;
    if (!robogen_all_finite(PLANAR2R_FIXED_NQ, q) || !robogen_all_finite(PLANAR2R_FIXED_NQ, dq)
        || !robogen_all_finite(PLANAR2R_FIXED_NQ, tau)) {
        status = PLANAR2R_FIXED_BAD_INPUT;
    } else {
        planar2r_fixed_forward_dynamics_unchecked(q, dq, tau, p, out, pivots);
        switch (robogen_ldlt_status(PLANAR2R_FIXED_NQ, pivots, out)) {
        case 0:
            break;
        case 2:
            status = PLANAR2R_FIXED_NOT_POSITIVE;
            break;
        default:
            /* M, bias or ddq overflowed (a huge dq, a denormal mass) */
            status = PLANAR2R_FIXED_NOT_FINITE;
            break;
        }
    }
    if (status != PLANAR2R_FIXED_OK) {
        for (i = 0; i < PLANAR2R_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

int planar2r_fixed_forward_dynamics_derivatives(const double q[PLANAR2R_FIXED_NQ],
                                                const double dq[PLANAR2R_FIXED_NQ],
                                                const double tau[PLANAR2R_FIXED_NQ],
                                                const double p[PLANAR2R_FIXED_NP],
                                                double out[3*PLANAR2R_FIXED_NQ*PLANAR2R_FIXED_NQ])
{
    double mass_bias[PLANAR2R_FIXED_NQ * (PLANAR2R_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ;
    double ddq[PLANAR2R_FIXED_NQ];
    int i, k, status = PLANAR2R_FIXED_OK;
    if (!robogen_all_finite(PLANAR2R_FIXED_NQ, q) || !robogen_all_finite(PLANAR2R_FIXED_NQ, dq)
        || !robogen_all_finite(PLANAR2R_FIXED_NQ, tau)) {
        status = PLANAR2R_FIXED_BAD_INPUT;
    } else {
        planar2r_fixed_mass_matrix_bias(q, dq, p, mass_bias);
        if (!robogen_all_finite(PLANAR2R_FIXED_NQ * (PLANAR2R_FIXED_NQ + 1), mass_bias)) {
            status = PLANAR2R_FIXED_NOT_FINITE;
        } else if (robogen_cholesky(PLANAR2R_FIXED_NQ, mass) != 0) {
            status = PLANAR2R_FIXED_NOT_POSITIVE;
        } else {
            /* ddq = M^-1 (tau - bias), then the columns d tau / d q, d tau / d dq at (q, dq, ddq) */
            for (i = 0; i < PLANAR2R_FIXED_NQ; ++i) {
                ddq[i] = tau[i] - bias[i];
            }
            robogen_cholesky_solve(PLANAR2R_FIXED_NQ, mass, ddq);
            planar2r_fixed_inverse_dynamics_derivatives(q, dq, ddq, p, out);
            for (i = 0; i < 2 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ; ++i) {
                out[i] = -out[i];
            }
            for (i = 2 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ; i < 3 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ; ++i) {
                out[i] = 0.0;
            }
            for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
                /* the identity: M^-1 */
                out[2 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ + k * (PLANAR2R_FIXED_NQ + 1)] = 1.0;
            }
            /* one solve with the factor per column: -M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1 */
            for (k = 0; k < 3 * PLANAR2R_FIXED_NQ; ++k) {
                robogen_cholesky_solve(PLANAR2R_FIXED_NQ, mass, out + PLANAR2R_FIXED_NQ * k);
            }
            if (!robogen_all_finite(3 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ, out)) {
                status = PLANAR2R_FIXED_NOT_FINITE;
            }
        }
    }
    if (status != PLANAR2R_FIXED_OK) {
        for (i = 0; i < 3 * PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
    }
    return status;
}

static double planar2r_fixed_position_error(const double target[3],
                                            const double q[PLANAR2R_FIXED_NQ],
                                            const double p[PLANAR2R_FIXED_NP], double e[3])
{
    double r[3];
    planar2r_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return robogen_norm(3, e);
}

int planar2r_fixed_ik_numeric(const double target[3], const double q0[PLANAR2R_FIXED_NQ],
                              const double p[PLANAR2R_FIXED_NP], int max_iterations,
                              double tolerance, double q[PLANAR2R_FIXED_NQ], double *residual)
{
    static const int position_rows[3] = { 0, 1, 2 };
    double e[3], e_new[3], y[3], a[9], cand[PLANAR2R_FIXED_NQ];
    double jac[6 * PLANAR2R_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, k, iteration;
    if (!robogen_all_finite(3, target) || !robogen_all_finite(PLANAR2R_FIXED_NQ, q0)
        || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return PLANAR2R_FIXED_BAD_INPUT;
    }
    for (i = 0; i < PLANAR2R_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], planar2r_fixed_q_lower[i], planar2r_fixed_q_upper[i]);
    }
    norm = planar2r_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        planar2r_fixed_jacobian(q, p, jac);
        robogen_row_gram(3, position_rows, PLANAR2R_FIXED_NQ, jac, lambda * lambda, a);
        y[0] = e[0];
        y[1] = e[1];
        y[2] = e[2];
        if (robogen_spd_solve(3, a, y) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = robogen_clamp(q[k] + step, planar2r_fixed_q_lower[k],
                                    planar2r_fixed_q_upper[k]);
        }
        norm_new = planar2r_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(PLANAR2R_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PLANAR2R_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? PLANAR2R_FIXED_OK : PLANAR2R_FIXED_NOT_CONVERGED;
}
/* The weighted pose error e = [wp (r_d - r); wo rotation_error(R_d, R)] (6) at q, and its
 * norm (robogen_norm: a far target does not overflow the squares). */
static double planar2r_fixed_pose_error(const double target[16], double wp, double wo, const double q[PLANAR2R_FIXED_NQ],
                                 const double p[PLANAR2R_FIXED_NP], double e[6])
{
    double pose[16];
    int i;
    planar2r_fixed_tool_pose(q, p, pose);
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
static int planar2r_fixed_valid_pose(const double target[16])
{
    double det;
    if (!robogen_all_finite(16, target) || target[3] != 0.0 || target[7] != 0.0 || target[11] != 0.0
        || target[15] != 1.0) {
        return 0;
    }
    return robogen_orthonormality_defect(target, 4, &det) <= 1e-9 && det > 0.0;
}

int planar2r_fixed_ik_pose(const double target[16], const double q0[PLANAR2R_FIXED_NQ], const double p[PLANAR2R_FIXED_NP],
                   double w_position, double w_orientation, int max_iterations, double tolerance,
                   double q[PLANAR2R_FIXED_NQ], double *residual)
{
    double e[6], e_new[6], b[PLANAR2R_FIXED_NQ], a[PLANAR2R_FIXED_NQ * PLANAR2R_FIXED_NQ],
           cand[PLANAR2R_FIXED_NQ];
    double jac[6 * PLANAR2R_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!planar2r_fixed_valid_pose(target) || !robogen_all_finite(PLANAR2R_FIXED_NQ, q0) || max_iterations < 0
        || !(tolerance > 0.0) || !(w_position >= 0.0) || !(w_orientation >= 0.0) || isinf(w_position)
        || isinf(w_orientation) || (w_position == 0.0 && w_orientation == 0.0)) {
        *residual = INFINITY;
        return PLANAR2R_FIXED_BAD_INPUT;
    }
    for (i = 0; i < PLANAR2R_FIXED_NQ; ++i) {
        q[i] = robogen_clamp(q0[i], planar2r_fixed_q_lower[i], planar2r_fixed_q_upper[i]);
    }
    norm = planar2r_fixed_pose_error(target, w_position, w_orientation, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        /* the weighted Jacobian W J, then the step dq = (J^T W^2 J + lambda^2 I)^-1 J^T W e, the
         * damped least-squares step J^T W (W J J^T W + lambda^2 I)^-1 e in its NQ x NQ form */
        planar2r_fixed_jacobian(q, p, jac);
        for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
            for (i = 0; i < 6; ++i) {
                jac[i + 6 * k] *= i < 3 ? w_position : w_orientation;
            }
        }
        for (j = 0; j < PLANAR2R_FIXED_NQ; ++j) {
            double s = 0.0;
            for (i = 0; i < 6; ++i) {
                s += jac[i + 6 * j] * e[i];
            }
            b[j] = s;
            for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
                s = j == k ? lambda * lambda : 0.0;
                for (i = 0; i < 6; ++i) {
                    s += jac[i + 6 * j] * jac[i + 6 * k];
                }
                a[j + PLANAR2R_FIXED_NQ * k] = s;
            }
        }
        if (robogen_spd_solve(PLANAR2R_FIXED_NQ, a, b) != 0) {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 + 1e-6 : 1e3;
            continue;
        }
        for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
            cand[k] = robogen_clamp(q[k] + b[k], planar2r_fixed_q_lower[k],
                                    planar2r_fixed_q_upper[k]);
        }
        norm_new = planar2r_fixed_pose_error(target, w_position, w_orientation, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < PLANAR2R_FIXED_NQ; ++k) {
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
    if (!isfinite(norm) || !robogen_all_finite(PLANAR2R_FIXED_NQ, q)) {
        /* the kinematics overflowed, or the error is beyond the double range */
        return PLANAR2R_FIXED_NOT_FINITE;
    }
    return norm <= tolerance ? PLANAR2R_FIXED_OK : PLANAR2R_FIXED_NOT_CONVERGED;
}
