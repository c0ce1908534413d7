/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#ifndef PLANAR2R_MODEL_H
#define PLANAR2R_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define PLANAR2R_NQ 2      /* joints */
#define PLANAR2R_NP 9     /* entries of the parameter vector p[] */
#define PLANAR2R_NTASK 2   /* task-space rows (x, y) for det J and manipulability */
#define PLANAR2R_NR 24     /* columns of the regressor: the standard dynamic parameters pi */
#define PLANAR2R_NB 10     /* columns of the base regressor: the base parameters pi_base */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[PLANAR2R_IDX(i, j, R)]. */
#define PLANAR2R_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in planar2r_default_params). */
#define PLANAR2R_P_L1 0  /* l1 [m] */
#define PLANAR2R_P_L2 1  /* l2 [m] */
#define PLANAR2R_P_LC1 2  /* lc1 [m]: joint 1 to COM of link 1 */
#define PLANAR2R_P_LC2 3  /* lc2 [m]: joint 2 to COM of link 2 */
#define PLANAR2R_P_M1 4  /* m1 [kg] */
#define PLANAR2R_P_M2 5  /* m2 [kg] */
#define PLANAR2R_P_I1 6  /* I1 [kg m^2]: link 1 inertia about its COM (m1 l1^2/12) */
#define PLANAR2R_P_I2 7  /* I2 [kg m^2]: link 2 inertia about its COM (m2 l2^2/12) */
#define PLANAR2R_P_G0 8  /* g0 [m/s^2] */

/* Default parameter values (the robot file's), and their names. */
extern const double planar2r_default_params[PLANAR2R_NP];
extern const char *const planar2r_param_names[PLANAR2R_NP];

/* Joint position limits [rad or m]. */
extern const double planar2r_q_lower[PLANAR2R_NQ];
extern const double planar2r_q_upper[PLANAR2R_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define PLANAR2R_OK 0            /* success */
#define PLANAR2R_SINGULAR 1      /* solution at a singular configuration */
#define PLANAR2R_UNREACHABLE 2   /* target outside the workspace */
#define PLANAR2R_LIMITS 3        /* solution violates the joint limits */
#define PLANAR2R_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define PLANAR2R_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define PLANAR2R_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define PLANAR2R_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/* Columns of planar2r_regressor (tau = Y pi): the standard dynamic parameters pi.
 * Per link i, in its joint frame J_i (z the joint axis, the origin on it): the mass m, the
 * first moment m c (mx, my, mz; c the centre of mass in J_i) and the inertia tensor about
 * the origin of J_i, not about the centre of mass (xx, xy, xz, yy, yz, zz); then per joint
 * the drive and friction terms the robot file gives it: ia (column ddq_j), fv (dq_j),
 * fc (sign(dq_j)), fo (sign(dq_j)^2). Column j is out[PLANAR2R_NQ*j .. PLANAR2R_NQ*j + PLANAR2R_NQ - 1]. */
#define PLANAR2R_REG_M1 0  /* mass, link 1 [kg] */
#define PLANAR2R_REG_MX1 1  /* first moment m c_x, link 1 [kg m] */
#define PLANAR2R_REG_MY1 2  /* first moment m c_y, link 1 [kg m] */
#define PLANAR2R_REG_MZ1 3  /* first moment m c_z, link 1 [kg m] */
#define PLANAR2R_REG_XX1 4  /* inertia I_xx about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_XY1 5  /* inertia I_xy about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_XZ1 6  /* inertia I_xz about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_YY1 7  /* inertia I_yy about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_YZ1 8  /* inertia I_yz about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_ZZ1 9  /* inertia I_zz about the frame origin, link 1 [kg m^2] */
#define PLANAR2R_REG_M2 10  /* mass, link 2 [kg] */
#define PLANAR2R_REG_MX2 11  /* first moment m c_x, link 2 [kg m] */
#define PLANAR2R_REG_MY2 12  /* first moment m c_y, link 2 [kg m] */
#define PLANAR2R_REG_MZ2 13  /* first moment m c_z, link 2 [kg m] */
#define PLANAR2R_REG_XX2 14  /* inertia I_xx about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_XY2 15  /* inertia I_xy about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_XZ2 16  /* inertia I_xz about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_YY2 17  /* inertia I_yy about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_YZ2 18  /* inertia I_yz about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_ZZ2 19  /* inertia I_zz about the frame origin, link 2 [kg m^2] */
#define PLANAR2R_REG_FV1 20  /* viscous friction V + Gr^2 Va, joint 1 [N m s/rad] */
#define PLANAR2R_REG_FC1 21  /* Coulomb friction (c+ + c-)/2, joint 1 [N m] */
#define PLANAR2R_REG_FV2 22  /* viscous friction V + Gr^2 Va, joint 2 [N m s/rad] */
#define PLANAR2R_REG_FC2 23  /* Coulomb friction (c+ + c-)/2, joint 2 [N m] */

/* Columns of planar2r_base_regressor (tau = Y_base pi_base): the base parameters,
 * the regressor's columns that are independent at the robot file's parameters (Gautier's QR,
 * in column order); each absorbs the dependent ones (exact groupings):
 *   mx1R = l1*m2 + mx1
 *   zz1R = l1**2*m2 + zz1
 * (`python -m generator base-parameters ROBOT.yaml` prints them with their values.) */
#define PLANAR2R_BASE_MX1R 0  /* column PLANAR2R_REG_MX1 of the regressor */
#define PLANAR2R_BASE_MY1 1  /* column PLANAR2R_REG_MY1 of the regressor */
#define PLANAR2R_BASE_ZZ1R 2  /* column PLANAR2R_REG_ZZ1 of the regressor */
#define PLANAR2R_BASE_MX2 3  /* column PLANAR2R_REG_MX2 of the regressor */
#define PLANAR2R_BASE_MY2 4  /* column PLANAR2R_REG_MY2 of the regressor */
#define PLANAR2R_BASE_ZZ2 5  /* column PLANAR2R_REG_ZZ2 of the regressor */
#define PLANAR2R_BASE_FV1 6  /* column PLANAR2R_REG_FV1 of the regressor */
#define PLANAR2R_BASE_FC1 7  /* column PLANAR2R_REG_FC1 of the regressor */
#define PLANAR2R_BASE_FV2 8  /* column PLANAR2R_REG_FV2 of the regressor */
#define PLANAR2R_BASE_FC2 9  /* column PLANAR2R_REG_FC2 of the regressor */

/* The column names, in column order ("m1", ..., "zz1R", ...). */
extern const char *const planar2r_regressor_names[PLANAR2R_NR];
extern const char *const planar2r_base_regressor_names[PLANAR2R_NB];

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void planar2r_tool_pose(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP], double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void planar2r_position(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP], double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 6x2, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void planar2r_jacobian(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                       double out[6*PLANAR2R_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 3x2, column-major (element (i, j) at out[i + 3*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void planar2r_analytic_jacobian(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                                double out[3*PLANAR2R_NQ]);

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 31 (add 8, mul 19, div 0, calls 4)
 */
void planar2r_jacobian_dot_dq(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                              const double p[PLANAR2R_NP], double out[6]);

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void planar2r_jacobian_derivatives(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                                   double out[6*PLANAR2R_NQ*PLANAR2R_NQ]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 3 (add 0, mul 2, div 0, calls 1)
 */
void planar2r_jacobian_det(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP], double out[1]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the derived
 *   model
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x2, column-major (element (i, j) at out[i + 2*j])
 *   operations: 17 (add 6, mul 10, div 0, calls 1)
 */
void planar2r_mass_matrix(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                          double out[PLANAR2R_NQ*PLANAR2R_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 12 (add 1, mul 10, div 0, calls 1)
 */
void planar2r_coriolis(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                       const double p[PLANAR2R_NP], double out[PLANAR2R_NQ]);

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x2, column-major (element (i, j) at out[i + 2*j])
 *   operations: 7 (add 1, mul 5, div 0, calls 1)
 */
void planar2r_coriolis_matrix(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                              const double p[PLANAR2R_NP], double out[PLANAR2R_NQ*PLANAR2R_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 17 (add 3, mul 10, div 0, calls 4)
 */
void planar2r_gravity(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                      double out[PLANAR2R_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 8 (add 2, mul 4, div 0, calls 2)
 */
void planar2r_friction(const double dq[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                       double out[PLANAR2R_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 40 (add 12, mul 22, div 0, calls 6)
 */
void planar2r_bias(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                   const double p[PLANAR2R_NP], double out[PLANAR2R_NQ]);

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the derived model
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x3, column-major (element (i, j) at out[i + 2*j])
 *   operations: 56 (add 18, mul 32, div 0, calls 6)
 */
void planar2r_mass_matrix_bias(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                               const double p[PLANAR2R_NP],
                               double out[PLANAR2R_NQ*(PLANAR2R_NQ+1)]);

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x1
 *   operations: 51 (add 18, mul 27, div 0, calls 6)
 */
void planar2r_inverse_dynamics(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                               const double ddq[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                               double out[PLANAR2R_NQ]);

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x4, column-major (element (i, j) at out[i + 2*j])
 *   operations: 71 (add 22, mul 45, div 0, calls 4)
 */
void planar2r_inverse_dynamics_derivatives(const double q[PLANAR2R_NQ],
                                           const double dq[PLANAR2R_NQ],
                                           const double ddq[PLANAR2R_NQ],
                                           const double p[PLANAR2R_NP],
                                           double out[PLANAR2R_NQ*2*PLANAR2R_NQ]);

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 36 (add 10, mul 25, div 0, calls 1)
 */
void planar2r_kinetic_energy(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                             const double p[PLANAR2R_NP], double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 17 (add 3, mul 10, div 0, calls 4)
 */
void planar2r_potential_energy(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                               double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x6, column-major (element (i, j) at out[i + 2*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void planar2r_drive_constants(const double p[PLANAR2R_NP], double out[PLANAR2R_NQ*6]);

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter PLANAR2R_REG_* = j (the table above)
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x24, column-major (element (i, j) at out[i + 2*j])
 *   operations: 37 (add 11, mul 20, div 0, calls 6)
 */
void planar2r_regressor(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                        const double ddq[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                        double out[PLANAR2R_NQ*PLANAR2R_NR]);

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter PLANAR2R_BASE_* = j (the table above)
 *   const double q[PLANAR2R_NQ]: joint positions (rad or m), length n
 *   const double dq[PLANAR2R_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PLANAR2R_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PLANAR2R_NP]: robot parameters in declaration order, length np
 *   out: 2x10, column-major (element (i, j) at out[i + 2*j])
 *   operations: 33 (add 10, mul 17, div 0, calls 6)
 */
void planar2r_base_regressor(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                             const double ddq[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                             double out[PLANAR2R_NQ*PLANAR2R_NB]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void planar2r_manipulability(const double q[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                             double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq): M and bias from one pass, then L D L^T,
 * unrolled (base to tip; no square root, one division per joint, no inverse).
 *   operations: 69 (add 23, mul 38, div 2, calls 6), of which the
 *   solve 13; and the checks of the inputs, the pivots and ddq
 *   tau[PLANAR2R_NQ]: joint torques/forces (N m or N)
 *   out[PLANAR2R_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns PLANAR2R_OK, PLANAR2R_NOT_POSITIVE, PLANAR2R_BAD_INPUT (an entry of q, dq, tau or p
 *   not finite) or PLANAR2R_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int planar2r_forward_dynamics(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                              const double tau[PLANAR2R_NQ], const double p[PLANAR2R_NP],
                              double out[PLANAR2R_NQ]);

/**
 * forward_dynamics_derivatives: [d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics:
 * ddq solved as there, then -M^-1 d tau / d q and -M^-1 d tau / d dq from
 * planar2r_inverse_dynamics_derivatives at (q, dq, ddq) (friction included, Coulomb
 * contributing 0) and M^-1, M + Gr^2 Ma factored once (Cholesky).
 *   tau[PLANAR2R_NQ]: joint torques/forces (N m or N)
 *   out[3*PLANAR2R_NQ*PLANAR2R_NQ]: PLANAR2R_NQ x 3*PLANAR2R_NQ, column-major: columns 0..NQ-1 d ddq / d q (1/s^2),
 *     NQ..2NQ-1 d ddq / d dq (1/s), 2NQ..3NQ-1 d ddq / d tau = M^-1 (1/(kg m^2) or 1/kg)
 *   returns as forward_dynamics (PLANAR2R_OK, PLANAR2R_NOT_POSITIVE, PLANAR2R_BAD_INPUT, PLANAR2R_NOT_FINITE); out is
 *   then zero.
 */
int planar2r_forward_dynamics_derivatives(const double q[PLANAR2R_NQ], const double dq[PLANAR2R_NQ],
                                          const double tau[PLANAR2R_NQ],
                                          const double p[PLANAR2R_NP],
                                          double out[3*PLANAR2R_NQ*PLANAR2R_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[PLANAR2R_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[PLANAR2R_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns PLANAR2R_OK, PLANAR2R_NOT_CONVERGED, PLANAR2R_BAD_INPUT (an entry of target, q0 or p
 *   not finite; residual = inf) or PLANAR2R_NOT_FINITE (the kinematics or |error| overflowed).
 */
int planar2r_ik_numeric(const double target[3], const double q0[PLANAR2R_NQ],
                        const double p[PLANAR2R_NP], int max_iterations, double tolerance,
                        double q[PLANAR2R_NQ], double *residual);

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
 *   q0[PLANAR2R_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[PLANAR2R_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns PLANAR2R_OK, PLANAR2R_NOT_CONVERGED, PLANAR2R_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 or p not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or PLANAR2R_NOT_FINITE (the kinematics or |e| overflowed).
 */
int planar2r_ik_pose(const double target[16], const double q0[PLANAR2R_NQ],
                     const double p[PLANAR2R_NP], double w_position, double w_orientation,
                     int max_iterations, double tolerance, double q[PLANAR2R_NQ], double *residual);

#ifdef __cplusplus
}
#endif

#endif /* PLANAR2R_MODEL_H */
