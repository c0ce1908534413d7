/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof_fixed: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#ifndef ENP3DOF_FIXED_MODEL_H
#define ENP3DOF_FIXED_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define ENP3DOF_FIXED_NQ 3      /* joints */
#define ENP3DOF_FIXED_NP 22     /* entries of the parameter vector p[] */
#define ENP3DOF_FIXED_NTASK 3   /* task-space rows (x, y, z) for det J and manipulability */
#define ENP3DOF_FIXED_NR 36     /* columns of the regressor: the standard dynamic parameters pi */
#define ENP3DOF_FIXED_NB 19     /* columns of the base regressor: the base parameters pi_base */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[ENP3DOF_FIXED_IDX(i, j, R)]. */
#define ENP3DOF_FIXED_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in enp3dof_fixed_default_params). */
#define ENP3DOF_FIXED_P_L0 0  /* l0 [m]: height of the base (Table 4.1) */
#define ENP3DOF_FIXED_P_L1 1  /* l1 [m]: length of link 1 (Table 4.1) */
#define ENP3DOF_FIXED_P_L2 2  /* l2 [m]: length of link 2 (Table 4.1) */
#define ENP3DOF_FIXED_P_L3 3  /* l3 [m]: length of link 3 (Table 4.1) */
#define ENP3DOF_FIXED_P_D2 4  /* d2 [m]: shoulder offset (Table 4.1) */
#define ENP3DOF_FIXED_P_H 5  /* h [m]: COM offset of link 2 along z2 (Table 4.1, III-26b) */
#define ENP3DOF_FIXED_P_M1 6  /* m1 [kg]: mass of link 1 (Table 4.1) */
#define ENP3DOF_FIXED_P_M2 7  /* m2 [kg]: mass of link 2 (Table 4.1) */
#define ENP3DOF_FIXED_P_M3 8  /* m3 [kg]: mass of link 3 (Table 4.1) */
#define ENP3DOF_FIXED_P_LG1 9  /* lg1 [m]: joint 1 to COM of link 1 (uniform rod: l1/2) */
#define ENP3DOF_FIXED_P_LG2 10  /* lg2 [m]: joint 2 to COM of link 2 (uniform rod: l2/2) */
#define ENP3DOF_FIXED_P_LG3 11  /* lg3 [m]: joint 3 to COM of link 3 (uniform rod: l3/2) */
#define ENP3DOF_FIXED_P_I1 12  /* I1 [kg m^2]: link 1 inertia about its COM z axis (m1 l1^2/12) */
#define ENP3DOF_FIXED_P_I2 13  /* I2 [kg m^2]: link 2 inertia about its COM z axis (m2 l2^2/12) */
#define ENP3DOF_FIXED_P_I3 14  /* I3 [kg m^2]: link 3 inertia about its COM z axis (m3 l3^2/12) */
#define ENP3DOF_FIXED_P_G0 15  /* g0 [m/s^2]: gravitational acceleration (III-24) */
#define ENP3DOF_FIXED_P_JM 16  /* Jm [kg m^2]: rotor inertia (Table 4.2) */
#define ENP3DOF_FIXED_P_BM 17  /* Bm [N m s/rad]: rotor viscous damping (Table 4.2) */
#define ENP3DOF_FIXED_P_KT 18  /* Kt [N m/A]: torque constant = back-emf constant (Table 4.2) */
#define ENP3DOF_FIXED_P_RA 19  /* Ra [ohm]: armature resistance (Table 4.2) */
#define ENP3DOF_FIXED_P_LA 20  /* La [H]: armature inductance (Table 4.2) */
#define ENP3DOF_FIXED_P_GR 21  /* Gr [1]: gear reduction ratio (Table 4.2) */

/* Default parameter values (the robot file's), and their names. */
extern const double enp3dof_fixed_default_params[ENP3DOF_FIXED_NP];
extern const char *const enp3dof_fixed_param_names[ENP3DOF_FIXED_NP];

/* Joint position limits [rad or m]. */
extern const double enp3dof_fixed_q_lower[ENP3DOF_FIXED_NQ];
extern const double enp3dof_fixed_q_upper[ENP3DOF_FIXED_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define ENP3DOF_FIXED_OK 0            /* success */
#define ENP3DOF_FIXED_SINGULAR 1      /* solution at a singular configuration */
#define ENP3DOF_FIXED_UNREACHABLE 2   /* target outside the workspace */
#define ENP3DOF_FIXED_LIMITS 3        /* solution violates the joint limits */
#define ENP3DOF_FIXED_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define ENP3DOF_FIXED_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define ENP3DOF_FIXED_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define ENP3DOF_FIXED_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/* Columns of enp3dof_fixed_regressor (tau = Y pi): the standard dynamic parameters pi.
 * Per link i, in its joint frame J_i (z the joint axis, the origin on it): the mass m, the
 * first moment m c (mx, my, mz; c the centre of mass in J_i) and the inertia tensor about
 * the origin of J_i, not about the centre of mass (xx, xy, xz, yy, yz, zz); then per joint
 * the drive and friction terms the robot file gives it: ia (column ddq_j), fv (dq_j),
 * fc (sign(dq_j)), fo (sign(dq_j)^2). Column j is out[ENP3DOF_FIXED_NQ*j .. ENP3DOF_FIXED_NQ*j + ENP3DOF_FIXED_NQ - 1]. */
#define ENP3DOF_FIXED_REG_M1 0  /* mass, link 1 [kg] */
#define ENP3DOF_FIXED_REG_MX1 1  /* first moment m c_x, link 1 [kg m] */
#define ENP3DOF_FIXED_REG_MY1 2  /* first moment m c_y, link 1 [kg m] */
#define ENP3DOF_FIXED_REG_MZ1 3  /* first moment m c_z, link 1 [kg m] */
#define ENP3DOF_FIXED_REG_XX1 4  /* inertia I_xx about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_XY1 5  /* inertia I_xy about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_XZ1 6  /* inertia I_xz about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_YY1 7  /* inertia I_yy about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_YZ1 8  /* inertia I_yz about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_ZZ1 9  /* inertia I_zz about the frame origin, link 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_M2 10  /* mass, link 2 [kg] */
#define ENP3DOF_FIXED_REG_MX2 11  /* first moment m c_x, link 2 [kg m] */
#define ENP3DOF_FIXED_REG_MY2 12  /* first moment m c_y, link 2 [kg m] */
#define ENP3DOF_FIXED_REG_MZ2 13  /* first moment m c_z, link 2 [kg m] */
#define ENP3DOF_FIXED_REG_XX2 14  /* inertia I_xx about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_XY2 15  /* inertia I_xy about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_XZ2 16  /* inertia I_xz about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_YY2 17  /* inertia I_yy about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_YZ2 18  /* inertia I_yz about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_ZZ2 19  /* inertia I_zz about the frame origin, link 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_M3 20  /* mass, link 3 [kg] */
#define ENP3DOF_FIXED_REG_MX3 21  /* first moment m c_x, link 3 [kg m] */
#define ENP3DOF_FIXED_REG_MY3 22  /* first moment m c_y, link 3 [kg m] */
#define ENP3DOF_FIXED_REG_MZ3 23  /* first moment m c_z, link 3 [kg m] */
#define ENP3DOF_FIXED_REG_XX3 24  /* inertia I_xx about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_XY3 25  /* inertia I_xy about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_XZ3 26  /* inertia I_xz about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_YY3 27  /* inertia I_yy about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_YZ3 28  /* inertia I_yz about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_ZZ3 29  /* inertia I_zz about the frame origin, link 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_IA1 30  /* reflected rotor inertia Gr^2 Ma, joint 1 [kg m^2] */
#define ENP3DOF_FIXED_REG_FV1 31  /* viscous friction V + Gr^2 Va, joint 1 [N m s/rad] */
#define ENP3DOF_FIXED_REG_IA2 32  /* reflected rotor inertia Gr^2 Ma, joint 2 [kg m^2] */
#define ENP3DOF_FIXED_REG_FV2 33  /* viscous friction V + Gr^2 Va, joint 2 [N m s/rad] */
#define ENP3DOF_FIXED_REG_IA3 34  /* reflected rotor inertia Gr^2 Ma, joint 3 [kg m^2] */
#define ENP3DOF_FIXED_REG_FV3 35  /* viscous friction V + Gr^2 Va, joint 3 [N m s/rad] */

/* Columns of enp3dof_fixed_base_regressor (tau = Y_base pi_base): the base parameters,
 * the regressor's columns that are independent at the robot file's parameters (Gautier's QR,
 * in column order); each absorbs the dependent ones (exact groupings):
 *   zz1R = d2**2*m2 + 2*d2*mz2 + 2*d2*mz3 + ia1 + m3*(d2**2 + l2**2) + yy2 + yy3 + zz1
 *   mx2R = l2*m3 + mx2
 *   xx2R = -l2**2*m3 + xx2 - yy2
 *   xz2R = -l2*mz3 + xz2
 *   zz2R = ia2 + l2**2*m3 + zz2
 *   xx3R = xx3 - yy3
 * (`python -m generator base-parameters ROBOT.yaml` prints them with their values.) */
#define ENP3DOF_FIXED_BASE_ZZ1R 0  /* column ENP3DOF_FIXED_REG_ZZ1 of the regressor */
#define ENP3DOF_FIXED_BASE_MX2R 1  /* column ENP3DOF_FIXED_REG_MX2 of the regressor */
#define ENP3DOF_FIXED_BASE_MY2 2  /* column ENP3DOF_FIXED_REG_MY2 of the regressor */
#define ENP3DOF_FIXED_BASE_XX2R 3  /* column ENP3DOF_FIXED_REG_XX2 of the regressor */
#define ENP3DOF_FIXED_BASE_XY2 4  /* column ENP3DOF_FIXED_REG_XY2 of the regressor */
#define ENP3DOF_FIXED_BASE_XZ2R 5  /* column ENP3DOF_FIXED_REG_XZ2 of the regressor */
#define ENP3DOF_FIXED_BASE_YZ2 6  /* column ENP3DOF_FIXED_REG_YZ2 of the regressor */
#define ENP3DOF_FIXED_BASE_ZZ2R 7  /* column ENP3DOF_FIXED_REG_ZZ2 of the regressor */
#define ENP3DOF_FIXED_BASE_MX3 8  /* column ENP3DOF_FIXED_REG_MX3 of the regressor */
#define ENP3DOF_FIXED_BASE_MY3 9  /* column ENP3DOF_FIXED_REG_MY3 of the regressor */
#define ENP3DOF_FIXED_BASE_XX3R 10  /* column ENP3DOF_FIXED_REG_XX3 of the regressor */
#define ENP3DOF_FIXED_BASE_XY3 11  /* column ENP3DOF_FIXED_REG_XY3 of the regressor */
#define ENP3DOF_FIXED_BASE_XZ3 12  /* column ENP3DOF_FIXED_REG_XZ3 of the regressor */
#define ENP3DOF_FIXED_BASE_YZ3 13  /* column ENP3DOF_FIXED_REG_YZ3 of the regressor */
#define ENP3DOF_FIXED_BASE_ZZ3 14  /* column ENP3DOF_FIXED_REG_ZZ3 of the regressor */
#define ENP3DOF_FIXED_BASE_FV1 15  /* column ENP3DOF_FIXED_REG_FV1 of the regressor */
#define ENP3DOF_FIXED_BASE_FV2 16  /* column ENP3DOF_FIXED_REG_FV2 of the regressor */
#define ENP3DOF_FIXED_BASE_IA3 17  /* column ENP3DOF_FIXED_REG_IA3 of the regressor */
#define ENP3DOF_FIXED_BASE_FV3 18  /* column ENP3DOF_FIXED_REG_FV3 of the regressor */

/* The column names, in column order ("m1", ..., "zz1R", ...). */
extern const char *const enp3dof_fixed_regressor_names[ENP3DOF_FIXED_NR];
extern const char *const enp3dof_fixed_base_regressor_names[ENP3DOF_FIXED_NB];

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 31 (add 8, mul 17, div 0, calls 6)
 */
void enp3dof_fixed_tool_pose(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                             double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 28 (add 8, mul 14, div 0, calls 6)
 */
void enp3dof_fixed_position(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x3, column-major (element (i, j) at out[i + 6*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_fixed_jacobian(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[6*ENP3DOF_FIXED_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 33 (add 9, mul 18, div 0, calls 6)
 */
void enp3dof_fixed_analytic_jacobian(const double q[ENP3DOF_FIXED_NQ],
                                     const double p[ENP3DOF_FIXED_NP],
                                     double out[3*ENP3DOF_FIXED_NQ]);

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
                                   const double p[ENP3DOF_FIXED_NP], double out[6]);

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
                                        double out[6*ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 12 (add 2, mul 6, div 0, calls 4)
 */
void enp3dof_fixed_jacobian_det(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                                double out[1]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm in base parameters
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 40 (add 13, mul 23, div 0, calls 4)
 */
void enp3dof_fixed_mass_matrix(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                               double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 100 (add 28, mul 68, div 0, calls 4)
 */
void enp3dof_fixed_coriolis(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                            const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ]);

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
                                   double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 11 (add 2, mul 5, div 0, calls 4)
 */
void enp3dof_fixed_gravity(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                           double out[ENP3DOF_FIXED_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 3 (add 0, mul 3, div 0, calls 0)
 */
void enp3dof_fixed_friction(const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP],
                            double out[ENP3DOF_FIXED_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 130 (add 43, mul 83, div 0, calls 4)
 */
void enp3dof_fixed_bias(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ],
                        const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ]);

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
                                    double out[ENP3DOF_FIXED_NQ*(ENP3DOF_FIXED_NQ+1)]);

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
                                    const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ]);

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
                                                double out[ENP3DOF_FIXED_NQ*2*ENP3DOF_FIXED_NQ]);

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
                                  const double p[ENP3DOF_FIXED_NP], double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 12 (add 3, mul 5, div 0, calls 4)
 */
void enp3dof_fixed_potential_energy(const double q[ENP3DOF_FIXED_NQ],
                                    const double p[ENP3DOF_FIXED_NP], double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void enp3dof_fixed_drive_constants(const double p[ENP3DOF_FIXED_NP],
                                   double out[ENP3DOF_FIXED_NQ*6]);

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
                             double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NR]);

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
                                  double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NB]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y, z), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void enp3dof_fixed_manipulability(const double q[ENP3DOF_FIXED_NQ],
                                  const double p[ENP3DOF_FIXED_NP], double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq): M and bias from one pass, then L D L^T,
 * unrolled (base to tip; no square root, one division per joint, no inverse).
 *   operations: 197 (add 69, mul 121, div 3, calls 4), of which the
 *   solve 32; and the checks of the inputs, the pivots and ddq
 *   tau[ENP3DOF_FIXED_NQ]: joint torques/forces (N m or N)
 *   out[ENP3DOF_FIXED_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns ENP3DOF_FIXED_OK, ENP3DOF_FIXED_NOT_POSITIVE, ENP3DOF_FIXED_BAD_INPUT (an entry of q, dq, tau
 *   not finite) or ENP3DOF_FIXED_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int enp3dof_fixed_forward_dynamics(const double q[ENP3DOF_FIXED_NQ],
                                   const double dq[ENP3DOF_FIXED_NQ],
                                   const double tau[ENP3DOF_FIXED_NQ],
                                   const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ]);

/**
 * forward_dynamics_derivatives: [d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics:
 * ddq solved as there, then -M^-1 d tau / d q and -M^-1 d tau / d dq from
 * enp3dof_fixed_inverse_dynamics_derivatives at (q, dq, ddq) (friction included, Coulomb
 * contributing 0) and M^-1, M + Gr^2 Ma factored once (Cholesky).
 *   tau[ENP3DOF_FIXED_NQ]: joint torques/forces (N m or N)
 *   out[3*ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ]: ENP3DOF_FIXED_NQ x 3*ENP3DOF_FIXED_NQ, column-major: columns 0..NQ-1 d ddq / d q (1/s^2),
 *     NQ..2NQ-1 d ddq / d dq (1/s), 2NQ..3NQ-1 d ddq / d tau = M^-1 (1/(kg m^2) or 1/kg)
 *   returns as forward_dynamics (ENP3DOF_FIXED_OK, ENP3DOF_FIXED_NOT_POSITIVE, ENP3DOF_FIXED_BAD_INPUT, ENP3DOF_FIXED_NOT_FINITE); out is
 *   then zero.
 */
int enp3dof_fixed_forward_dynamics_derivatives(const double q[ENP3DOF_FIXED_NQ],
                                               const double dq[ENP3DOF_FIXED_NQ],
                                               const double tau[ENP3DOF_FIXED_NQ],
                                               const double p[ENP3DOF_FIXED_NP],
                                               double out[3*ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[ENP3DOF_FIXED_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[ENP3DOF_FIXED_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns ENP3DOF_FIXED_OK, ENP3DOF_FIXED_NOT_CONVERGED, ENP3DOF_FIXED_BAD_INPUT (an entry of target, q0
 *   not finite; residual = inf) or ENP3DOF_FIXED_NOT_FINITE (the kinematics or |error| overflowed).
 */
int enp3dof_fixed_ik_numeric(const double target[3], const double q0[ENP3DOF_FIXED_NQ],
                             const double p[ENP3DOF_FIXED_NP], int max_iterations, double tolerance,
                             double q[ENP3DOF_FIXED_NQ], double *residual);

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
 *   q0[ENP3DOF_FIXED_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[ENP3DOF_FIXED_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns ENP3DOF_FIXED_OK, ENP3DOF_FIXED_NOT_CONVERGED, ENP3DOF_FIXED_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or ENP3DOF_FIXED_NOT_FINITE (the kinematics or |e| overflowed).
 */
int enp3dof_fixed_ik_pose(const double target[16], const double q0[ENP3DOF_FIXED_NQ],
                          const double p[ENP3DOF_FIXED_NP], double w_position, double w_orientation,
                          int max_iterations, double tolerance, double q[ENP3DOF_FIXED_NQ],
                          double *residual);

/**
 * ik_closed_form: the thesis' closed-form IK (III-7, III-9, III-10, III-11).
 *   target[3]: tool position (m) in Sigma_0
 *   branch: 0..3 = (shoulder +, elbow +), (+, -), (-, +), (-, -): the signs of III-7 and III-9
 *   q[3]: solution in (-pi, pi]
 *   returns ENP3DOF_FIXED_OK or ENP3DOF_FIXED_SINGULAR only for a finite q whose forward
 *   kinematics (position) reaches the target, each coordinate within 5e-10 of the arm's size
 *   |l0 + l1| + |d2| + |l2| + |l3|; else ENP3DOF_FIXED_UNREACHABLE (beyond that reach, or the
 *   solution misses the target), ENP3DOF_FIXED_BAD_INPUT (a bad branch, a non-finite target)
 *   or ENP3DOF_FIXED_NOT_FINITE (overflow); q is then untouched.
 */
int enp3dof_fixed_ik_closed_form(const double target[3], int branch,
                                 const double p[ENP3DOF_FIXED_NP], double q[3]);

#ifdef __cplusplus
}
#endif

#endif /* ENP3DOF_FIXED_MODEL_H */
