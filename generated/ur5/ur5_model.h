/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#ifndef UR5_MODEL_H
#define UR5_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define UR5_NQ 6      /* joints */
#define UR5_NP 14     /* entries of the parameter vector p[] */
#define UR5_NTASK 6   /* task-space rows (x, y, z, rx, ry, rz) for det J and manipulability */
#define UR5_NR 60     /* columns of the regressor: the standard dynamic parameters pi */
#define UR5_NB 36     /* columns of the base regressor: the base parameters pi_base */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[UR5_IDX(i, j, R)]. */
#define UR5_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in ur5_default_params). */
#define UR5_P_SHOULDER_PAN_Z 0  /* shoulder_pan_z [m]: joint shoulder_pan_joint origin z */
#define UR5_P_SHOULDER_M 1  /* shoulder_m [kg]: mass of link shoulder_link */
#define UR5_P_SHOULDER_LIFT_Y 2  /* shoulder_lift_y [m]: joint shoulder_lift_joint origin y */
#define UR5_P_UPPER_ARM_M 3  /* upper_arm_m [kg]: mass of link upper_arm_link */
#define UR5_P_ELBOW_Y 4  /* elbow_y [m]: joint elbow_joint origin y */
#define UR5_P_ELBOW_Z 5  /* elbow_z [m]: joint elbow_joint origin z */
#define UR5_P_FOREARM_M 6  /* forearm_m [kg]: mass of link forearm_link */
#define UR5_P_WRIST_1_Z 7  /* wrist_1_z [m]: joint wrist_1_joint origin z */
#define UR5_P_WRIST_1_M 8  /* wrist_1_m [kg]: mass of link wrist_1_link */
#define UR5_P_WRIST_2_Y 9  /* wrist_2_y [m]: joint wrist_2_joint origin y */
#define UR5_P_WRIST_2_M 10  /* wrist_2_m [kg]: mass of link wrist_2_link */
#define UR5_P_WRIST_3_Z 11  /* wrist_3_z [m]: joint wrist_3_joint origin z */
#define UR5_P_WRIST_3_M 12  /* wrist_3_m [kg]: mass of link wrist_3_link */
#define UR5_P_TOOL_Y 13  /* tool_y [m]: tool origin y */

/* Default parameter values (the robot file's), and their names. */
extern const double ur5_default_params[UR5_NP];
extern const char *const ur5_param_names[UR5_NP];

/* Joint position limits [rad or m]. */
extern const double ur5_q_lower[UR5_NQ];
extern const double ur5_q_upper[UR5_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define UR5_OK 0            /* success */
#define UR5_SINGULAR 1      /* solution at a singular configuration */
#define UR5_UNREACHABLE 2   /* target outside the workspace */
#define UR5_LIMITS 3        /* solution violates the joint limits */
#define UR5_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define UR5_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define UR5_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define UR5_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/* Columns of ur5_regressor (tau = Y pi): the standard dynamic parameters pi.
 * Per link i, in its joint frame J_i (z the joint axis, the origin on it): the mass m, the
 * first moment m c (mx, my, mz; c the centre of mass in J_i) and the inertia tensor about
 * the origin of J_i, not about the centre of mass (xx, xy, xz, yy, yz, zz); then per joint
 * the drive and friction terms the robot file gives it: ia (column ddq_j), fv (dq_j),
 * fc (sign(dq_j)), fo (sign(dq_j)^2). Column j is out[UR5_NQ*j .. UR5_NQ*j + UR5_NQ - 1]. */
#define UR5_REG_M1 0  /* mass, link 1 [kg] */
#define UR5_REG_MX1 1  /* first moment m c_x, link 1 [kg m] */
#define UR5_REG_MY1 2  /* first moment m c_y, link 1 [kg m] */
#define UR5_REG_MZ1 3  /* first moment m c_z, link 1 [kg m] */
#define UR5_REG_XX1 4  /* inertia I_xx about the frame origin, link 1 [kg m^2] */
#define UR5_REG_XY1 5  /* inertia I_xy about the frame origin, link 1 [kg m^2] */
#define UR5_REG_XZ1 6  /* inertia I_xz about the frame origin, link 1 [kg m^2] */
#define UR5_REG_YY1 7  /* inertia I_yy about the frame origin, link 1 [kg m^2] */
#define UR5_REG_YZ1 8  /* inertia I_yz about the frame origin, link 1 [kg m^2] */
#define UR5_REG_ZZ1 9  /* inertia I_zz about the frame origin, link 1 [kg m^2] */
#define UR5_REG_M2 10  /* mass, link 2 [kg] */
#define UR5_REG_MX2 11  /* first moment m c_x, link 2 [kg m] */
#define UR5_REG_MY2 12  /* first moment m c_y, link 2 [kg m] */
#define UR5_REG_MZ2 13  /* first moment m c_z, link 2 [kg m] */
#define UR5_REG_XX2 14  /* inertia I_xx about the frame origin, link 2 [kg m^2] */
#define UR5_REG_XY2 15  /* inertia I_xy about the frame origin, link 2 [kg m^2] */
#define UR5_REG_XZ2 16  /* inertia I_xz about the frame origin, link 2 [kg m^2] */
#define UR5_REG_YY2 17  /* inertia I_yy about the frame origin, link 2 [kg m^2] */
#define UR5_REG_YZ2 18  /* inertia I_yz about the frame origin, link 2 [kg m^2] */
#define UR5_REG_ZZ2 19  /* inertia I_zz about the frame origin, link 2 [kg m^2] */
#define UR5_REG_M3 20  /* mass, link 3 [kg] */
#define UR5_REG_MX3 21  /* first moment m c_x, link 3 [kg m] */
#define UR5_REG_MY3 22  /* first moment m c_y, link 3 [kg m] */
#define UR5_REG_MZ3 23  /* first moment m c_z, link 3 [kg m] */
#define UR5_REG_XX3 24  /* inertia I_xx about the frame origin, link 3 [kg m^2] */
#define UR5_REG_XY3 25  /* inertia I_xy about the frame origin, link 3 [kg m^2] */
#define UR5_REG_XZ3 26  /* inertia I_xz about the frame origin, link 3 [kg m^2] */
#define UR5_REG_YY3 27  /* inertia I_yy about the frame origin, link 3 [kg m^2] */
#define UR5_REG_YZ3 28  /* inertia I_yz about the frame origin, link 3 [kg m^2] */
#define UR5_REG_ZZ3 29  /* inertia I_zz about the frame origin, link 3 [kg m^2] */
#define UR5_REG_M4 30  /* mass, link 4 [kg] */
#define UR5_REG_MX4 31  /* first moment m c_x, link 4 [kg m] */
#define UR5_REG_MY4 32  /* first moment m c_y, link 4 [kg m] */
#define UR5_REG_MZ4 33  /* first moment m c_z, link 4 [kg m] */
#define UR5_REG_XX4 34  /* inertia I_xx about the frame origin, link 4 [kg m^2] */
#define UR5_REG_XY4 35  /* inertia I_xy about the frame origin, link 4 [kg m^2] */
#define UR5_REG_XZ4 36  /* inertia I_xz about the frame origin, link 4 [kg m^2] */
#define UR5_REG_YY4 37  /* inertia I_yy about the frame origin, link 4 [kg m^2] */
#define UR5_REG_YZ4 38  /* inertia I_yz about the frame origin, link 4 [kg m^2] */
#define UR5_REG_ZZ4 39  /* inertia I_zz about the frame origin, link 4 [kg m^2] */
#define UR5_REG_M5 40  /* mass, link 5 [kg] */
#define UR5_REG_MX5 41  /* first moment m c_x, link 5 [kg m] */
#define UR5_REG_MY5 42  /* first moment m c_y, link 5 [kg m] */
#define UR5_REG_MZ5 43  /* first moment m c_z, link 5 [kg m] */
#define UR5_REG_XX5 44  /* inertia I_xx about the frame origin, link 5 [kg m^2] */
#define UR5_REG_XY5 45  /* inertia I_xy about the frame origin, link 5 [kg m^2] */
#define UR5_REG_XZ5 46  /* inertia I_xz about the frame origin, link 5 [kg m^2] */
#define UR5_REG_YY5 47  /* inertia I_yy about the frame origin, link 5 [kg m^2] */
#define UR5_REG_YZ5 48  /* inertia I_yz about the frame origin, link 5 [kg m^2] */
#define UR5_REG_ZZ5 49  /* inertia I_zz about the frame origin, link 5 [kg m^2] */
#define UR5_REG_M6 50  /* mass, link 6 [kg] */
#define UR5_REG_MX6 51  /* first moment m c_x, link 6 [kg m] */
#define UR5_REG_MY6 52  /* first moment m c_y, link 6 [kg m] */
#define UR5_REG_MZ6 53  /* first moment m c_z, link 6 [kg m] */
#define UR5_REG_XX6 54  /* inertia I_xx about the frame origin, link 6 [kg m^2] */
#define UR5_REG_XY6 55  /* inertia I_xy about the frame origin, link 6 [kg m^2] */
#define UR5_REG_XZ6 56  /* inertia I_xz about the frame origin, link 6 [kg m^2] */
#define UR5_REG_YY6 57  /* inertia I_yy about the frame origin, link 6 [kg m^2] */
#define UR5_REG_YZ6 58  /* inertia I_yz about the frame origin, link 6 [kg m^2] */
#define UR5_REG_ZZ6 59  /* inertia I_zz about the frame origin, link 6 [kg m^2] */

/* Columns of ur5_base_regressor (tau = Y_base pi_base): the base parameters,
 * the regressor's columns that are independent at the robot file's parameters (Gautier's QR,
 * in column order); each absorbs the dependent ones (numeric groupings, 12 digits, at the robot file's parameters):
 *   zz1R = 0.0184552225*m2 + 0.0002608225*m3 + 0.0002608225*m4 + 0.0119137225*m5 +
 *       0.0119137225*m6 + 0.2717*mz2 + 0.0323*mz3 + 0.0323*mz4 + 1.0*yy2 + 1.0*yy3 + 1.0*yy4
 *       + zz1
 *   my2R = -0.425*m3 - 0.425*m4 - 0.425*m5 - 0.425*m6 + my2
 *   xx2R = 0.180625*m3 + 0.180625*m4 + 0.180625*m5 + 0.180625*m6 + xx2 - 1.0*yy2
 *   yz2R = -0.0508725*m3 - 0.0508725*m4 - 0.0113475*m5 - 0.0113475*m6 + 0.425*mz3 +
 *       0.425*mz4 + yz2
 *   zz2R = 0.180625*m3 + 0.180625*m4 + 0.180625*m5 + 0.180625*m6 + zz2
 *   my3R = -0.39225*m4 - 0.39225*m5 - 0.39225*m6 + my3
 *   xx3R = 0.1538600625*m4 + 0.1538600625*m5 + 0.1538600625*m6 + xx3 - 1.0*yy3
 *   yz3R = 0.03647925*m5 + 0.03647925*m6 + 0.39225*mz4 + yz3
 *   zz3R = 0.1538600625*m4 + 0.1538600625*m5 + 0.1538600625*m6 + zz3
 *   my4R = -0.09465*m6 + my4 - 1.0*mz5
 *   xx4R = 0.0089586225*m6 + xx4 - 1.0*yy4 + 1.0*yy5
 *   yz4R = 0.00880245*m6 + 0.093*mz5 + yz4
 *   zz4R = 0.0089586225*m6 + 1.0*yy5 + zz4
 *   my5R = my5 + 1.0*mz6
 *   xx5R = xx5 - 1.0*yy5 + 1.0*yy6
 *   yz5R = -0.09465*mz6 + yz5
 *   zz5R = 1.0*yy6 + zz5
 *   xx6R = xx6 - 1.0*yy6
 * (`python -m generator base-parameters ROBOT.yaml` prints them with their values.) */
#define UR5_BASE_ZZ1R 0  /* column UR5_REG_ZZ1 of the regressor */
#define UR5_BASE_MX2 1  /* column UR5_REG_MX2 of the regressor */
#define UR5_BASE_MY2R 2  /* column UR5_REG_MY2 of the regressor */
#define UR5_BASE_XX2R 3  /* column UR5_REG_XX2 of the regressor */
#define UR5_BASE_XY2 4  /* column UR5_REG_XY2 of the regressor */
#define UR5_BASE_XZ2 5  /* column UR5_REG_XZ2 of the regressor */
#define UR5_BASE_YZ2R 6  /* column UR5_REG_YZ2 of the regressor */
#define UR5_BASE_ZZ2R 7  /* column UR5_REG_ZZ2 of the regressor */
#define UR5_BASE_MX3 8  /* column UR5_REG_MX3 of the regressor */
#define UR5_BASE_MY3R 9  /* column UR5_REG_MY3 of the regressor */
#define UR5_BASE_XX3R 10  /* column UR5_REG_XX3 of the regressor */
#define UR5_BASE_XY3 11  /* column UR5_REG_XY3 of the regressor */
#define UR5_BASE_XZ3 12  /* column UR5_REG_XZ3 of the regressor */
#define UR5_BASE_YZ3R 13  /* column UR5_REG_YZ3 of the regressor */
#define UR5_BASE_ZZ3R 14  /* column UR5_REG_ZZ3 of the regressor */
#define UR5_BASE_MX4 15  /* column UR5_REG_MX4 of the regressor */
#define UR5_BASE_MY4R 16  /* column UR5_REG_MY4 of the regressor */
#define UR5_BASE_XX4R 17  /* column UR5_REG_XX4 of the regressor */
#define UR5_BASE_XY4 18  /* column UR5_REG_XY4 of the regressor */
#define UR5_BASE_XZ4 19  /* column UR5_REG_XZ4 of the regressor */
#define UR5_BASE_YZ4R 20  /* column UR5_REG_YZ4 of the regressor */
#define UR5_BASE_ZZ4R 21  /* column UR5_REG_ZZ4 of the regressor */
#define UR5_BASE_MX5 22  /* column UR5_REG_MX5 of the regressor */
#define UR5_BASE_MY5R 23  /* column UR5_REG_MY5 of the regressor */
#define UR5_BASE_XX5R 24  /* column UR5_REG_XX5 of the regressor */
#define UR5_BASE_XY5 25  /* column UR5_REG_XY5 of the regressor */
#define UR5_BASE_XZ5 26  /* column UR5_REG_XZ5 of the regressor */
#define UR5_BASE_YZ5R 27  /* column UR5_REG_YZ5 of the regressor */
#define UR5_BASE_ZZ5R 28  /* column UR5_REG_ZZ5 of the regressor */
#define UR5_BASE_MX6 29  /* column UR5_REG_MX6 of the regressor */
#define UR5_BASE_MY6 30  /* column UR5_REG_MY6 of the regressor */
#define UR5_BASE_XX6R 31  /* column UR5_REG_XX6 of the regressor */
#define UR5_BASE_XY6 32  /* column UR5_REG_XY6 of the regressor */
#define UR5_BASE_XZ6 33  /* column UR5_REG_XZ6 of the regressor */
#define UR5_BASE_YZ6 34  /* column UR5_REG_YZ6 of the regressor */
#define UR5_BASE_ZZ6 35  /* column UR5_REG_ZZ6 of the regressor */

/* The column names, in column order ("m1", ..., "zz1R", ...). */
extern const char *const ur5_regressor_names[UR5_NR];
extern const char *const ur5_base_regressor_names[UR5_NB];

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 116 (add 38, mul 66, div 0, calls 12)
 */
void ur5_tool_pose(const double q[UR5_NQ], const double p[UR5_NP], double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 89 (add 30, mul 49, div 0, calls 10)
 */
void ur5_position(const double q[UR5_NQ], const double p[UR5_NP], double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 116 (add 37, mul 69, div 0, calls 10)
 */
void ur5_jacobian(const double q[UR5_NQ], const double p[UR5_NP], double out[6*UR5_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 150 (add 54, mul 86, div 0, calls 10)
 */
void ur5_analytic_jacobian(const double q[UR5_NQ], const double p[UR5_NP], double out[3*UR5_NQ]);

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 380 (add 145, mul 225, div 0, calls 10)
 */
void ur5_jacobian_dot_dq(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                         double out[6]);

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 280 (add 99, mul 171, div 0, calls 10)
 */
void ur5_jacobian_derivatives(const double q[UR5_NQ], const double p[UR5_NP],
                              double out[6*UR5_NQ*UR5_NQ]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 264 (add 104, mul 150, div 0, calls 10)
 */
void ur5_mass_matrix(const double q[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ*UR5_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 464 (add 176, mul 278, div 0, calls 10)
 */
void ur5_coriolis(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                  double out[UR5_NQ]);

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1304 (add 487, mul 807, div 0, calls 10)
 */
void ur5_coriolis_matrix(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                         double out[UR5_NQ*UR5_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 135 (add 42, mul 83, div 0, calls 10)
 */
void ur5_gravity(const double q[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_friction(const double dq[UR5_NQ], const double p[UR5_NP], double out[UR5_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 362 (add 133, mul 219, div 0, calls 10)
 */
void ur5_bias(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
              double out[UR5_NQ]);

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 615 (add 237, mul 368, div 0, calls 10)
 */
void ur5_mass_matrix_bias(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                          double out[UR5_NQ*(UR5_NQ+1)]);

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 403 (add 157, mul 236, div 0, calls 10)
 */
void ur5_inverse_dynamics(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                          const double p[UR5_NP], double out[UR5_NQ]);

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 2362 (add 952, mul 1400, div 0, calls 10)
 */
void ur5_inverse_dynamics_derivatives(const double q[UR5_NQ], const double dq[UR5_NQ],
                                      const double ddq[UR5_NQ], const double p[UR5_NP],
                                      double out[UR5_NQ*2*UR5_NQ]);

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 230 (add 79, mul 141, div 0, calls 10)
 */
void ur5_kinetic_energy(const double q[UR5_NQ], const double dq[UR5_NQ], const double p[UR5_NP],
                        double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 46 (add 15, mul 25, div 0, calls 6)
 */
void ur5_potential_energy(const double q[UR5_NQ], const double p[UR5_NP], double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void ur5_drive_constants(const double p[UR5_NP], double out[UR5_NQ*6]);

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter UR5_REG_* = j (the table above)
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x60, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1518 (add 587, mul 921, div 0, calls 10)
 */
void ur5_regressor(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                   const double p[UR5_NP], double out[UR5_NQ*UR5_NR]);

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter UR5_BASE_* = j (the table above)
 *   const double q[UR5_NQ]: joint positions (rad or m), length n
 *   const double dq[UR5_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[UR5_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[UR5_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1069 (add 415, mul 644, div 0, calls 10)
 */
void ur5_base_regressor(const double q[UR5_NQ], const double dq[UR5_NQ], const double ddq[UR5_NQ],
                        const double p[UR5_NP], double out[UR5_NQ*UR5_NB]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38), by LU with
 * partial pivoting of rows (x, y, z, rx, ry, rz) of the geometric Jacobian.
 *   out: 1x1
 */
void ur5_jacobian_det(const double q[UR5_NQ], const double p[UR5_NP], double out[1]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y, z, rx, ry, rz), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void ur5_manipulability(const double q[UR5_NQ], const double p[UR5_NP], double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq): M and bias from one pass, then L D L^T,
 * unrolled (tip to base; no square root, one division per joint, no inverse).
 *   operations: 763 (add 301, mul 446, div 6, calls 10), of which the
 *   solve 148; and the checks of the inputs, the pivots and ddq
 *   tau[UR5_NQ]: joint torques/forces (N m or N)
 *   out[UR5_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns UR5_OK, UR5_NOT_POSITIVE, UR5_BAD_INPUT (an entry of q, dq, tau or p
 *   not finite) or UR5_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int ur5_forward_dynamics(const double q[UR5_NQ], const double dq[UR5_NQ], const double tau[UR5_NQ],
                         const double p[UR5_NP], double out[UR5_NQ]);

/**
 * forward_dynamics_derivatives: [d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics:
 * ddq solved as there, then -M^-1 d tau / d q and -M^-1 d tau / d dq from
 * ur5_inverse_dynamics_derivatives at (q, dq, ddq) (friction included, Coulomb
 * contributing 0) and M^-1, M + Gr^2 Ma factored once (Cholesky).
 *   tau[UR5_NQ]: joint torques/forces (N m or N)
 *   out[3*UR5_NQ*UR5_NQ]: UR5_NQ x 3*UR5_NQ, column-major: columns 0..NQ-1 d ddq / d q (1/s^2),
 *     NQ..2NQ-1 d ddq / d dq (1/s), 2NQ..3NQ-1 d ddq / d tau = M^-1 (1/(kg m^2) or 1/kg)
 *   returns as forward_dynamics (UR5_OK, UR5_NOT_POSITIVE, UR5_BAD_INPUT, UR5_NOT_FINITE); out is
 *   then zero.
 */
int ur5_forward_dynamics_derivatives(const double q[UR5_NQ], const double dq[UR5_NQ],
                                     const double tau[UR5_NQ], const double p[UR5_NP],
                                     double out[3*UR5_NQ*UR5_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[UR5_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[UR5_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns UR5_OK, UR5_NOT_CONVERGED, UR5_BAD_INPUT (an entry of target, q0 or p
 *   not finite; residual = inf) or UR5_NOT_FINITE (the kinematics or |error| overflowed).
 */
int ur5_ik_numeric(const double target[3], const double q0[UR5_NQ], const double p[UR5_NP],
                   int max_iterations, double tolerance, double q[UR5_NQ], double *residual);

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
 *   q0[UR5_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[UR5_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns UR5_OK, UR5_NOT_CONVERGED, UR5_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 or p not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or UR5_NOT_FINITE (the kinematics or |e| overflowed).
 */
int ur5_ik_pose(const double target[16], const double q0[UR5_NQ], const double p[UR5_NP],
                double w_position, double w_orientation, int max_iterations, double tolerance,
                double q[UR5_NQ], double *residual);

#ifdef __cplusplus
}
#endif

#endif /* UR5_MODEL_H */
