/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560_fixed: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#ifndef PUMA560_FIXED_MODEL_H
#define PUMA560_FIXED_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define PUMA560_FIXED_NQ 6      /* joints */
#define PUMA560_FIXED_NP 11     /* entries of the parameter vector p[] */
#define PUMA560_FIXED_NTASK 6   /* task-space rows (x, y, z, rx, ry, rz) for det J and manipulability */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[PUMA560_FIXED_IDX(i, j, R)]. */
#define PUMA560_FIXED_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in puma560_fixed_default_params). */
#define PUMA560_FIXED_P_D2 0  /* d2 [m] */
#define PUMA560_FIXED_P_D3 1  /* d3 [m] */
#define PUMA560_FIXED_P_A2 2  /* a2 [m] */
#define PUMA560_FIXED_P_A3 3  /* a3 [m] */
#define PUMA560_FIXED_P_D4 4  /* d4 [m] */
#define PUMA560_FIXED_P_M2 5  /* m2 [kg] */
#define PUMA560_FIXED_P_M3 6  /* m3 [kg] */
#define PUMA560_FIXED_P_M4 7  /* m4 [kg] */
#define PUMA560_FIXED_P_M5 8  /* m5 [kg] */
#define PUMA560_FIXED_P_M6 9  /* m6 [kg] */
#define PUMA560_FIXED_P_G0 10  /* g0 [m/s^2] */

/* Default parameter values (the robot file's), and their names. */
extern const double puma560_fixed_default_params[PUMA560_FIXED_NP];
extern const char *const puma560_fixed_param_names[PUMA560_FIXED_NP];

/* Joint position limits [rad or m]. */
extern const double puma560_fixed_q_lower[PUMA560_FIXED_NQ];
extern const double puma560_fixed_q_upper[PUMA560_FIXED_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define PUMA560_FIXED_OK 0            /* success */
#define PUMA560_FIXED_SINGULAR 1      /* solution at a singular configuration */
#define PUMA560_FIXED_UNREACHABLE 2   /* target outside the workspace */
#define PUMA560_FIXED_LIMITS 3        /* solution violates the joint limits */
#define PUMA560_FIXED_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define PUMA560_FIXED_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define PUMA560_FIXED_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define PUMA560_FIXED_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 101 (add 30, mul 59, div 0, calls 12)
 */
void puma560_fixed_tool_pose(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                             double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 46 (add 14, mul 26, div 0, calls 6)
 */
void puma560_fixed_position(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 94 (add 29, mul 55, div 0, calls 10)
 */
void puma560_fixed_jacobian(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[6*PUMA560_FIXED_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 63 (add 21, mul 36, div 0, calls 6)
 */
void puma560_fixed_analytic_jacobian(const double q[PUMA560_FIXED_NQ],
                                     const double p[PUMA560_FIXED_NP],
                                     double out[3*PUMA560_FIXED_NQ]);

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 255 (add 95, mul 150, div 0, calls 10)
 */
void puma560_fixed_jacobian_dot_dq(const double q[PUMA560_FIXED_NQ],
                                   const double dq[PUMA560_FIXED_NQ],
                                   const double p[PUMA560_FIXED_NP], double out[6]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 261 (add 106, mul 145, div 0, calls 10)
 */
void puma560_fixed_mass_matrix(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                               double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 564 (add 221, mul 333, div 0, calls 10)
 */
void puma560_fixed_coriolis(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                            const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ]);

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
                                   double out[PUMA560_FIXED_NQ*PUMA560_FIXED_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 144 (add 51, mul 83, div 0, calls 10)
 */
void puma560_fixed_gravity(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                           double out[PUMA560_FIXED_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_fixed_friction(const double dq[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP],
                            double out[PUMA560_FIXED_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 467 (add 181, mul 270, div 0, calls 16)
 */
void puma560_fixed_bias(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ],
                        const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ]);

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 718 (add 287, mul 415, div 0, calls 16)
 */
void puma560_fixed_mass_matrix_bias(const double q[PUMA560_FIXED_NQ],
                                    const double dq[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP],
                                    double out[PUMA560_FIXED_NQ*(PUMA560_FIXED_NQ+1)]);

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 516 (add 209, mul 291, div 0, calls 16)
 */
void puma560_fixed_inverse_dynamics(const double q[PUMA560_FIXED_NQ],
                                    const double dq[PUMA560_FIXED_NQ],
                                    const double ddq[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ]);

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
                                  const double p[PUMA560_FIXED_NP], double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 42 (add 13, mul 22, div 0, calls 7)
 */
void puma560_fixed_potential_energy(const double q[PUMA560_FIXED_NQ],
                                    const double p[PUMA560_FIXED_NP], double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[PUMA560_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void puma560_fixed_drive_constants(const double p[PUMA560_FIXED_NP],
                                   double out[PUMA560_FIXED_NQ*6]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38), by LU with
 * partial pivoting of rows (x, y, z, rx, ry, rz) of the geometric Jacobian.
 *   out: 1x1
 */
void puma560_fixed_jacobian_det(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y, z, rx, ry, rz), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void puma560_fixed_manipulability(const double q[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq) by Cholesky (no inverse).
 *   tau[PUMA560_FIXED_NQ]: joint torques/forces (N m or N)
 *   out[PUMA560_FIXED_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns PUMA560_FIXED_OK, PUMA560_FIXED_NOT_POSITIVE, PUMA560_FIXED_BAD_INPUT (an entry of q, dq, tau
 *   not finite) or PUMA560_FIXED_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int puma560_fixed_forward_dynamics(const double q[PUMA560_FIXED_NQ], const double dq[PUMA560_FIXED_NQ], const double tau[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double out[PUMA560_FIXED_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[PUMA560_FIXED_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[PUMA560_FIXED_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns PUMA560_FIXED_OK, PUMA560_FIXED_NOT_CONVERGED, PUMA560_FIXED_BAD_INPUT (an entry of target, q0
 *   not finite; residual = inf) or PUMA560_FIXED_NOT_FINITE (the kinematics or |error| overflowed).
 */
int puma560_fixed_ik_numeric(const double target[3], const double q0[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], int max_iterations, double tolerance, double q[PUMA560_FIXED_NQ], double *residual);

/**
 * ik_pose: full pose inverse kinematics by damped least squares (Levenberg-Marquardt,
 * adaptive damping) from q0, kept inside the joint limits. The error is the 6-vector
 * e = [w_position (r_d - r); w_orientation rotation_error(R_d, R)] (the rotation vector of
 * R_d R^T, base frame, as the angular rows of the geometric Jacobian), the Jacobian rows are
 * weighted alike. With fewer than 6 joints only poses the robot can take are reached exactly
 * (others end NOT_CONVERGED at the weighted least-squares best).
 *   target[16]: tool pose R T_E (4x4 homogeneous, column-major as tool_pose's out: rotation
 *     in target[0..2, 4..6, 8..10], position (m) in target[12..14]); its rotation block must
 *     be a rotation (R^T R = I within 1e-9, det R > 0) and its last row exactly [0 0 0 1]
 *   q0[PUMA560_FIXED_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[PUMA560_FIXED_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns PUMA560_FIXED_OK, PUMA560_FIXED_NOT_CONVERGED, PUMA560_FIXED_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or PUMA560_FIXED_NOT_FINITE (the kinematics or |e| overflowed).
 */
int puma560_fixed_ik_pose(const double target[16], const double q0[PUMA560_FIXED_NQ], const double p[PUMA560_FIXED_NP], double w_position, double w_orientation, int max_iterations, double tolerance, double q[PUMA560_FIXED_NQ], double *residual);

#ifdef __cplusplus
}
#endif

#endif /* PUMA560_FIXED_MODEL_H */
