/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#ifndef SCARA_MODEL_H
#define SCARA_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define SCARA_NQ 4      /* joints */
#define SCARA_NP 9     /* entries of the parameter vector p[] */
#define SCARA_NTASK 4   /* task-space rows (x, y, z, rz) for det J and manipulability */
#define SCARA_NR 49     /* columns of the regressor: the standard dynamic parameters pi */
#define SCARA_NB 17     /* columns of the base regressor: the base parameters pi_base */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[SCARA_IDX(i, j, R)]. */
#define SCARA_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in scara_default_params). */
#define SCARA_P_D1 0  /* d1 [m]: height of joint 2's plane */
#define SCARA_P_A1 1  /* a1 [m] */
#define SCARA_P_A2 2  /* a2 [m] */
#define SCARA_P_D4 3  /* d4 [m]: flange offset below the quill */
#define SCARA_P_M1 4  /* m1 [kg] */
#define SCARA_P_M2 5  /* m2 [kg] */
#define SCARA_P_M3 6  /* m3 [kg] */
#define SCARA_P_M4 7  /* m4 [kg] */
#define SCARA_P_G0 8  /* g0 [m/s^2] */

/* Default parameter values (the robot file's), and their names. */
extern const double scara_default_params[SCARA_NP];
extern const char *const scara_param_names[SCARA_NP];

/* Joint position limits [rad or m]. */
extern const double scara_q_lower[SCARA_NQ];
extern const double scara_q_upper[SCARA_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define SCARA_OK 0            /* success */
#define SCARA_SINGULAR 1      /* solution at a singular configuration */
#define SCARA_UNREACHABLE 2   /* target outside the workspace */
#define SCARA_LIMITS 3        /* solution violates the joint limits */
#define SCARA_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define SCARA_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define SCARA_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define SCARA_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/* Columns of scara_regressor (tau = Y pi): the standard dynamic parameters pi.
 * Per link i, in its joint frame J_i (z the joint axis, the origin on it): the mass m, the
 * first moment m c (mx, my, mz; c the centre of mass in J_i) and the inertia tensor about
 * the origin of J_i, not about the centre of mass (xx, xy, xz, yy, yz, zz); then per joint
 * the drive and friction terms the robot file gives it: ia (column ddq_j), fv (dq_j),
 * fc (sign(dq_j)), fo (sign(dq_j)^2). Column j is out[SCARA_NQ*j .. SCARA_NQ*j + SCARA_NQ - 1]. */
#define SCARA_REG_M1 0  /* mass, link 1 [kg] */
#define SCARA_REG_MX1 1  /* first moment m c_x, link 1 [kg m] */
#define SCARA_REG_MY1 2  /* first moment m c_y, link 1 [kg m] */
#define SCARA_REG_MZ1 3  /* first moment m c_z, link 1 [kg m] */
#define SCARA_REG_XX1 4  /* inertia I_xx about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_XY1 5  /* inertia I_xy about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_XZ1 6  /* inertia I_xz about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_YY1 7  /* inertia I_yy about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_YZ1 8  /* inertia I_yz about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_ZZ1 9  /* inertia I_zz about the frame origin, link 1 [kg m^2] */
#define SCARA_REG_M2 10  /* mass, link 2 [kg] */
#define SCARA_REG_MX2 11  /* first moment m c_x, link 2 [kg m] */
#define SCARA_REG_MY2 12  /* first moment m c_y, link 2 [kg m] */
#define SCARA_REG_MZ2 13  /* first moment m c_z, link 2 [kg m] */
#define SCARA_REG_XX2 14  /* inertia I_xx about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_XY2 15  /* inertia I_xy about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_XZ2 16  /* inertia I_xz about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_YY2 17  /* inertia I_yy about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_YZ2 18  /* inertia I_yz about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_ZZ2 19  /* inertia I_zz about the frame origin, link 2 [kg m^2] */
#define SCARA_REG_M3 20  /* mass, link 3 [kg] */
#define SCARA_REG_MX3 21  /* first moment m c_x, link 3 [kg m] */
#define SCARA_REG_MY3 22  /* first moment m c_y, link 3 [kg m] */
#define SCARA_REG_MZ3 23  /* first moment m c_z, link 3 [kg m] */
#define SCARA_REG_XX3 24  /* inertia I_xx about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_XY3 25  /* inertia I_xy about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_XZ3 26  /* inertia I_xz about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_YY3 27  /* inertia I_yy about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_YZ3 28  /* inertia I_yz about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_ZZ3 29  /* inertia I_zz about the frame origin, link 3 [kg m^2] */
#define SCARA_REG_M4 30  /* mass, link 4 [kg] */
#define SCARA_REG_MX4 31  /* first moment m c_x, link 4 [kg m] */
#define SCARA_REG_MY4 32  /* first moment m c_y, link 4 [kg m] */
#define SCARA_REG_MZ4 33  /* first moment m c_z, link 4 [kg m] */
#define SCARA_REG_XX4 34  /* inertia I_xx about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_XY4 35  /* inertia I_xy about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_XZ4 36  /* inertia I_xz about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_YY4 37  /* inertia I_yy about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_YZ4 38  /* inertia I_yz about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_ZZ4 39  /* inertia I_zz about the frame origin, link 4 [kg m^2] */
#define SCARA_REG_FV1 40  /* viscous friction V + Gr^2 Va, joint 1 [N m s/rad] */
#define SCARA_REG_FC1 41  /* Coulomb friction (c+ + c-)/2, joint 1 [N m] */
#define SCARA_REG_FO1 42  /* Coulomb asymmetry (c+ - c-)/2, joint 1 [N m] */
#define SCARA_REG_FV2 43  /* viscous friction V + Gr^2 Va, joint 2 [N m s/rad] */
#define SCARA_REG_FC2 44  /* Coulomb friction (c+ + c-)/2, joint 2 [N m] */
#define SCARA_REG_FV3 45  /* viscous friction V + Gr^2 Va, joint 3 [N s/m] */
#define SCARA_REG_FC3 46  /* Coulomb friction (c+ + c-)/2, joint 3 [N] */
#define SCARA_REG_FV4 47  /* viscous friction V + Gr^2 Va, joint 4 [N m s/rad] */
#define SCARA_REG_FC4 48  /* Coulomb friction (c+ + c-)/2, joint 4 [N m] */

/* Columns of scara_base_regressor (tau = Y_base pi_base): the base parameters,
 * the regressor's columns that are independent at the robot file's parameters (Gautier's QR,
 * in column order); each absorbs the dependent ones (exact groupings):
 *   zz1R = a1**2*m2 + zz1
 *   mx2R = mx2 + mx3
 *   my2R = my2 - my3
 *   zz2R = 2*a2*mx3 + zz2 + zz3
 *   m3R = m3 + m4
 * (`python -m generator base-parameters ROBOT.yaml` prints them with their values.) */
#define SCARA_BASE_ZZ1R 0  /* column SCARA_REG_ZZ1 of the regressor */
#define SCARA_BASE_MX2R 1  /* column SCARA_REG_MX2 of the regressor */
#define SCARA_BASE_MY2R 2  /* column SCARA_REG_MY2 of the regressor */
#define SCARA_BASE_ZZ2R 3  /* column SCARA_REG_ZZ2 of the regressor */
#define SCARA_BASE_M3R 4  /* column SCARA_REG_M3 of the regressor */
#define SCARA_BASE_MX4 5  /* column SCARA_REG_MX4 of the regressor */
#define SCARA_BASE_MY4 6  /* column SCARA_REG_MY4 of the regressor */
#define SCARA_BASE_ZZ4 7  /* column SCARA_REG_ZZ4 of the regressor */
#define SCARA_BASE_FV1 8  /* column SCARA_REG_FV1 of the regressor */
#define SCARA_BASE_FC1 9  /* column SCARA_REG_FC1 of the regressor */
#define SCARA_BASE_FO1 10  /* column SCARA_REG_FO1 of the regressor */
#define SCARA_BASE_FV2 11  /* column SCARA_REG_FV2 of the regressor */
#define SCARA_BASE_FC2 12  /* column SCARA_REG_FC2 of the regressor */
#define SCARA_BASE_FV3 13  /* column SCARA_REG_FV3 of the regressor */
#define SCARA_BASE_FC3 14  /* column SCARA_REG_FC3 of the regressor */
#define SCARA_BASE_FV4 15  /* column SCARA_REG_FV4 of the regressor */
#define SCARA_BASE_FC4 16  /* column SCARA_REG_FC4 of the regressor */

/* The column names, in column order ("m1", ..., "zz1R", ...). */
extern const char *const scara_regressor_names[SCARA_NR];
extern const char *const scara_base_regressor_names[SCARA_NB];

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 32 (add 10, mul 16, div 0, calls 6)
 */
void scara_tool_pose(const double q[SCARA_NQ], const double p[SCARA_NP], double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 18 (add 6, mul 8, div 0, calls 4)
 */
void scara_position(const double q[SCARA_NQ], const double p[SCARA_NP], double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP], double out[6*SCARA_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 16 (add 4, mul 8, div 0, calls 4)
 */
void scara_analytic_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP],
                             double out[3*SCARA_NQ]);

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 31 (add 8, mul 19, div 0, calls 4)
 */
void scara_jacobian_dot_dq(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double p[SCARA_NP], double out[6]);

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
                                double out[6*SCARA_NQ*SCARA_NQ]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 3 (add 0, mul 2, div 0, calls 1)
 */
void scara_jacobian_det(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 24 (add 9, mul 14, div 0, calls 1)
 */
void scara_mass_matrix(const double q[SCARA_NQ], const double p[SCARA_NP],
                       double out[SCARA_NQ*SCARA_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 50 (add 16, mul 30, div 0, calls 4)
 */
void scara_coriolis(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP],
                    double out[SCARA_NQ]);

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 60 (add 19, mul 37, div 0, calls 4)
 */
void scara_coriolis_matrix(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double p[SCARA_NP], double out[SCARA_NQ*SCARA_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 3 (add 1, mul 2, div 0, calls 0)
 */
void scara_gravity(const double q[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 19 (add 5, mul 10, div 0, calls 4)
 */
void scara_friction(const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 75 (add 25, mul 42, div 0, calls 8)
 */
void scara_bias(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP],
                double out[SCARA_NQ]);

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
                            const double p[SCARA_NP], double out[SCARA_NQ*(SCARA_NQ+1)]);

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
                            double out[SCARA_NQ]);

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
                                        double out[SCARA_NQ*2*SCARA_NQ]);

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 62 (add 19, mul 39, div 0, calls 4)
 */
void scara_kinetic_energy(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                          const double p[SCARA_NP], double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 17 (add 8, mul 9, div 0, calls 0)
 */
void scara_potential_energy(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x6, column-major (element (i, j) at out[i + 4*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void scara_drive_constants(const double p[SCARA_NP], double out[SCARA_NQ*6]);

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
                     double out[SCARA_NQ*SCARA_NR]);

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
                          double out[SCARA_NQ*SCARA_NB]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y, z, rz), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void scara_manipulability(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq): M and bias from one pass, then L D L^T,
 * unrolled (base to tip; no square root, one division per joint, no inverse).
 *   operations: 132 (add 48, mul 72, div 4, calls 8), of which the
 *   solve 35; and the checks of the inputs, the pivots and ddq
 *   tau[SCARA_NQ]: joint torques/forces (N m or N)
 *   out[SCARA_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns SCARA_OK, SCARA_NOT_POSITIVE, SCARA_BAD_INPUT (an entry of q, dq, tau or p
 *   not finite) or SCARA_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int scara_forward_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                           const double tau[SCARA_NQ], const double p[SCARA_NP],
                           double out[SCARA_NQ]);

/**
 * forward_dynamics_derivatives: [d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics:
 * ddq solved as there, then -M^-1 d tau / d q and -M^-1 d tau / d dq from
 * scara_inverse_dynamics_derivatives at (q, dq, ddq) (friction included, Coulomb
 * contributing 0) and M^-1, M + Gr^2 Ma factored once (Cholesky).
 *   tau[SCARA_NQ]: joint torques/forces (N m or N)
 *   out[3*SCARA_NQ*SCARA_NQ]: SCARA_NQ x 3*SCARA_NQ, column-major: columns 0..NQ-1 d ddq / d q (1/s^2),
 *     NQ..2NQ-1 d ddq / d dq (1/s), 2NQ..3NQ-1 d ddq / d tau = M^-1 (1/(kg m^2) or 1/kg)
 *   returns as forward_dynamics (SCARA_OK, SCARA_NOT_POSITIVE, SCARA_BAD_INPUT, SCARA_NOT_FINITE); out is
 *   then zero.
 */
int scara_forward_dynamics_derivatives(const double q[SCARA_NQ], const double dq[SCARA_NQ],
                                       const double tau[SCARA_NQ], const double p[SCARA_NP],
                                       double out[3*SCARA_NQ*SCARA_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[SCARA_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[SCARA_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns SCARA_OK, SCARA_NOT_CONVERGED, SCARA_BAD_INPUT (an entry of target, q0 or p
 *   not finite; residual = inf) or SCARA_NOT_FINITE (the kinematics or |error| overflowed).
 */
int scara_ik_numeric(const double target[3], const double q0[SCARA_NQ], const double p[SCARA_NP],
                     int max_iterations, double tolerance, double q[SCARA_NQ], double *residual);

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
 *   q0[SCARA_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[SCARA_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns SCARA_OK, SCARA_NOT_CONVERGED, SCARA_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 or p not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or SCARA_NOT_FINITE (the kinematics or |e| overflowed).
 */
int scara_ik_pose(const double target[16], const double q0[SCARA_NQ], const double p[SCARA_NP],
                  double w_position, double w_orientation, int max_iterations, double tolerance,
                  double q[SCARA_NQ], double *residual);

#ifdef __cplusplus
}
#endif

#endif /* SCARA_MODEL_H */
