/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/model/ROBOT_model.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#ifndef PUMA560_MODEL_H
#define PUMA560_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Sizes. */
#define PUMA560_NQ 6      /* joints */
#define PUMA560_NP 11     /* entries of the parameter vector p[] */
#define PUMA560_NTASK 6   /* task-space rows (x, y, z, rx, ry, rz) for det J and manipulability */
#define PUMA560_NR 84     /* columns of the regressor: the standard dynamic parameters pi */
#define PUMA560_NB 58     /* columns of the base regressor: the base parameters pi_base */

/* Storage order: every matrix is column-major (as MATLAB/Simulink):
 * element (i, j) of a matrix with R rows is stored at out[PUMA560_IDX(i, j, R)]. */
#define PUMA560_IDX(i, j, rows) ((i) + (rows) * (j))

/* Units: SI throughout; angles in rad, revolute joint rates in rad/s,
 * prismatic joints in m and m/s, torques in N m, forces in N. */

/* Indices of the robot parameters in p[] (defaults in puma560_default_params). */
#define PUMA560_P_D2 0  /* d2 [m] */
#define PUMA560_P_D3 1  /* d3 [m] */
#define PUMA560_P_A2 2  /* a2 [m] */
#define PUMA560_P_A3 3  /* a3 [m] */
#define PUMA560_P_D4 4  /* d4 [m] */
#define PUMA560_P_M2 5  /* m2 [kg] */
#define PUMA560_P_M3 6  /* m3 [kg] */
#define PUMA560_P_M4 7  /* m4 [kg] */
#define PUMA560_P_M5 8  /* m5 [kg] */
#define PUMA560_P_M6 9  /* m6 [kg] */
#define PUMA560_P_G0 10  /* g0 [m/s^2] */

/* Default parameter values (the robot file's), and their names. */
extern const double puma560_default_params[PUMA560_NP];
extern const char *const puma560_param_names[PUMA560_NP];

/* Joint position limits [rad or m]. */
extern const double puma560_q_lower[PUMA560_NQ];
extern const double puma560_q_upper[PUMA560_NQ];

/* Status codes of the inverse kinematics and forward dynamics. A kernel returns
 * OK (or SINGULAR) only with a finite result; for the IK, only with a q whose
 * forward kinematics reaches the target. */
#define PUMA560_OK 0            /* success */
#define PUMA560_SINGULAR 1      /* solution at a singular configuration */
#define PUMA560_UNREACHABLE 2   /* target outside the workspace */
#define PUMA560_LIMITS 3        /* solution violates the joint limits */
#define PUMA560_NOT_CONVERGED 4 /* numeric solver did not meet its tolerance */
#define PUMA560_NOT_POSITIVE 5  /* mass matrix not positive definite */
#define PUMA560_BAD_INPUT 6     /* an input (p[] too) is NaN or infinite, or a branch is out of range */
#define PUMA560_NOT_FINITE 7    /* finite inputs, but the result overflowed (not finite) */

/* Columns of puma560_regressor (tau = Y pi): the standard dynamic parameters pi.
 * Per link i, in its joint frame J_i (z the joint axis, the origin on it): the mass m, the
 * first moment m c (mx, my, mz; c the centre of mass in J_i) and the inertia tensor about
 * the origin of J_i, not about the centre of mass (xx, xy, xz, yy, yz, zz); then per joint
 * the drive and friction terms the robot file gives it: ia (column ddq_j), fv (dq_j),
 * fc (sign(dq_j)), fo (sign(dq_j)^2). Column j is out[PUMA560_NQ*j .. PUMA560_NQ*j + PUMA560_NQ - 1]. */
#define PUMA560_REG_M1 0  /* mass, link 1 [kg] */
#define PUMA560_REG_MX1 1  /* first moment m c_x, link 1 [kg m] */
#define PUMA560_REG_MY1 2  /* first moment m c_y, link 1 [kg m] */
#define PUMA560_REG_MZ1 3  /* first moment m c_z, link 1 [kg m] */
#define PUMA560_REG_XX1 4  /* inertia I_xx about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_XY1 5  /* inertia I_xy about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_XZ1 6  /* inertia I_xz about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_YY1 7  /* inertia I_yy about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_YZ1 8  /* inertia I_yz about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_ZZ1 9  /* inertia I_zz about the frame origin, link 1 [kg m^2] */
#define PUMA560_REG_M2 10  /* mass, link 2 [kg] */
#define PUMA560_REG_MX2 11  /* first moment m c_x, link 2 [kg m] */
#define PUMA560_REG_MY2 12  /* first moment m c_y, link 2 [kg m] */
#define PUMA560_REG_MZ2 13  /* first moment m c_z, link 2 [kg m] */
#define PUMA560_REG_XX2 14  /* inertia I_xx about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_XY2 15  /* inertia I_xy about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_XZ2 16  /* inertia I_xz about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_YY2 17  /* inertia I_yy about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_YZ2 18  /* inertia I_yz about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_ZZ2 19  /* inertia I_zz about the frame origin, link 2 [kg m^2] */
#define PUMA560_REG_M3 20  /* mass, link 3 [kg] */
#define PUMA560_REG_MX3 21  /* first moment m c_x, link 3 [kg m] */
#define PUMA560_REG_MY3 22  /* first moment m c_y, link 3 [kg m] */
#define PUMA560_REG_MZ3 23  /* first moment m c_z, link 3 [kg m] */
#define PUMA560_REG_XX3 24  /* inertia I_xx about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_XY3 25  /* inertia I_xy about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_XZ3 26  /* inertia I_xz about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_YY3 27  /* inertia I_yy about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_YZ3 28  /* inertia I_yz about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_ZZ3 29  /* inertia I_zz about the frame origin, link 3 [kg m^2] */
#define PUMA560_REG_M4 30  /* mass, link 4 [kg] */
#define PUMA560_REG_MX4 31  /* first moment m c_x, link 4 [kg m] */
#define PUMA560_REG_MY4 32  /* first moment m c_y, link 4 [kg m] */
#define PUMA560_REG_MZ4 33  /* first moment m c_z, link 4 [kg m] */
#define PUMA560_REG_XX4 34  /* inertia I_xx about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_XY4 35  /* inertia I_xy about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_XZ4 36  /* inertia I_xz about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_YY4 37  /* inertia I_yy about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_YZ4 38  /* inertia I_yz about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_ZZ4 39  /* inertia I_zz about the frame origin, link 4 [kg m^2] */
#define PUMA560_REG_M5 40  /* mass, link 5 [kg] */
#define PUMA560_REG_MX5 41  /* first moment m c_x, link 5 [kg m] */
#define PUMA560_REG_MY5 42  /* first moment m c_y, link 5 [kg m] */
#define PUMA560_REG_MZ5 43  /* first moment m c_z, link 5 [kg m] */
#define PUMA560_REG_XX5 44  /* inertia I_xx about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_XY5 45  /* inertia I_xy about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_XZ5 46  /* inertia I_xz about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_YY5 47  /* inertia I_yy about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_YZ5 48  /* inertia I_yz about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_ZZ5 49  /* inertia I_zz about the frame origin, link 5 [kg m^2] */
#define PUMA560_REG_M6 50  /* mass, link 6 [kg] */
#define PUMA560_REG_MX6 51  /* first moment m c_x, link 6 [kg m] */
#define PUMA560_REG_MY6 52  /* first moment m c_y, link 6 [kg m] */
#define PUMA560_REG_MZ6 53  /* first moment m c_z, link 6 [kg m] */
#define PUMA560_REG_XX6 54  /* inertia I_xx about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_XY6 55  /* inertia I_xy about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_XZ6 56  /* inertia I_xz about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_YY6 57  /* inertia I_yy about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_YZ6 58  /* inertia I_yz about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_ZZ6 59  /* inertia I_zz about the frame origin, link 6 [kg m^2] */
#define PUMA560_REG_IA1 60  /* reflected rotor inertia Gr^2 Ma, joint 1 [kg m^2] */
#define PUMA560_REG_FV1 61  /* viscous friction V + Gr^2 Va, joint 1 [N m s/rad] */
#define PUMA560_REG_FC1 62  /* Coulomb friction (c+ + c-)/2, joint 1 [N m] */
#define PUMA560_REG_FO1 63  /* Coulomb asymmetry (c+ - c-)/2, joint 1 [N m] */
#define PUMA560_REG_IA2 64  /* reflected rotor inertia Gr^2 Ma, joint 2 [kg m^2] */
#define PUMA560_REG_FV2 65  /* viscous friction V + Gr^2 Va, joint 2 [N m s/rad] */
#define PUMA560_REG_FC2 66  /* Coulomb friction (c+ + c-)/2, joint 2 [N m] */
#define PUMA560_REG_FO2 67  /* Coulomb asymmetry (c+ - c-)/2, joint 2 [N m] */
#define PUMA560_REG_IA3 68  /* reflected rotor inertia Gr^2 Ma, joint 3 [kg m^2] */
#define PUMA560_REG_FV3 69  /* viscous friction V + Gr^2 Va, joint 3 [N m s/rad] */
#define PUMA560_REG_FC3 70  /* Coulomb friction (c+ + c-)/2, joint 3 [N m] */
#define PUMA560_REG_FO3 71  /* Coulomb asymmetry (c+ - c-)/2, joint 3 [N m] */
#define PUMA560_REG_IA4 72  /* reflected rotor inertia Gr^2 Ma, joint 4 [kg m^2] */
#define PUMA560_REG_FV4 73  /* viscous friction V + Gr^2 Va, joint 4 [N m s/rad] */
#define PUMA560_REG_FC4 74  /* Coulomb friction (c+ + c-)/2, joint 4 [N m] */
#define PUMA560_REG_FO4 75  /* Coulomb asymmetry (c+ - c-)/2, joint 4 [N m] */
#define PUMA560_REG_IA5 76  /* reflected rotor inertia Gr^2 Ma, joint 5 [kg m^2] */
#define PUMA560_REG_FV5 77  /* viscous friction V + Gr^2 Va, joint 5 [N m s/rad] */
#define PUMA560_REG_FC5 78  /* Coulomb friction (c+ + c-)/2, joint 5 [N m] */
#define PUMA560_REG_FO5 79  /* Coulomb asymmetry (c+ - c-)/2, joint 5 [N m] */
#define PUMA560_REG_IA6 80  /* reflected rotor inertia Gr^2 Ma, joint 6 [kg m^2] */
#define PUMA560_REG_FV6 81  /* viscous friction V + Gr^2 Va, joint 6 [N m s/rad] */
#define PUMA560_REG_FC6 82  /* Coulomb friction (c+ + c-)/2, joint 6 [N m] */
#define PUMA560_REG_FO6 83  /* Coulomb asymmetry (c+ - c-)/2, joint 6 [N m] */

/* Columns of puma560_base_regressor (tau = Y_base pi_base): the base parameters,
 * the regressor's columns that are independent at the robot file's parameters (Gautier's QR,
 * in column order); each absorbs the dependent ones (numeric groupings, 12 digits, at the robot file's parameters):
 *   zz1R = 1.0*ia1 + 0.05929225*m2 + 0.20898125*m3 + 0.20939334*m4 + 0.20939334*m5 +
 *       0.20939334*m6 + 0.487*mz2 + 0.3002*mz3 + 1.0*yy2 + 1.0*yy3 + zz1
 *   mx2R = 0.4318*m3 + 0.4318*m4 + 0.4318*m5 + 0.4318*m6 + mx2
 *   xx2R = -0.18645124*m3 - 0.18645124*m4 - 0.18645124*m5 - 0.18645124*m6 + xx2 - 1.0*yy2
 *   xz2R = 0.04033012*m3 + 0.04033012*m4 + 0.04033012*m5 + 0.04033012*m6 - 0.4318*mz3 + xz2
 *   zz2R = 1.0*ia2 + 0.18645124*m3 + 0.18645124*m4 + 0.18645124*m5 + 0.18645124*m6 + zz2
 *   mx3R = -0.0203*m4 - 0.0203*m5 - 0.0203*m6 + mx3
 *   my3R = -0.4331*m4 - 0.4331*m5 - 0.4331*m6 + my3 - 1.0*mz4
 *   xx3R = 0.18716352*m4 + 0.18716352*m5 + 0.18716352*m6 + 0.8662*mz4 + xx3 - 1.0*yy3 +
 *       1.0*yy4
 *   xy3R = -0.00879193*m4 - 0.00879193*m5 - 0.00879193*m6 - 0.0203*mz4 + xy3
 *   zz3R = 0.1879877*m4 + 0.1879877*m5 + 0.1879877*m6 + 0.8662*mz4 + 1.0*yy4 + zz3
 *   my4R = my4 + 1.0*mz5
 *   xx4R = xx4 - 1.0*yy4 + 1.0*yy5
 *   zz4R = 1.0*yy5 + zz4
 *   my5R = my5 - 1.0*mz6
 *   xx5R = xx5 - 1.0*yy5 + 1.0*yy6
 *   zz5R = 1.0*yy6 + zz5
 *   xx6R = xx6 - 1.0*yy6
 * (`python -m generator base-parameters ROBOT.yaml` prints them with their values.) */
#define PUMA560_BASE_ZZ1R 0  /* column PUMA560_REG_ZZ1 of the regressor */
#define PUMA560_BASE_MX2R 1  /* column PUMA560_REG_MX2 of the regressor */
#define PUMA560_BASE_MY2 2  /* column PUMA560_REG_MY2 of the regressor */
#define PUMA560_BASE_XX2R 3  /* column PUMA560_REG_XX2 of the regressor */
#define PUMA560_BASE_XY2 4  /* column PUMA560_REG_XY2 of the regressor */
#define PUMA560_BASE_XZ2R 5  /* column PUMA560_REG_XZ2 of the regressor */
#define PUMA560_BASE_YZ2 6  /* column PUMA560_REG_YZ2 of the regressor */
#define PUMA560_BASE_ZZ2R 7  /* column PUMA560_REG_ZZ2 of the regressor */
#define PUMA560_BASE_MX3R 8  /* column PUMA560_REG_MX3 of the regressor */
#define PUMA560_BASE_MY3R 9  /* column PUMA560_REG_MY3 of the regressor */
#define PUMA560_BASE_XX3R 10  /* column PUMA560_REG_XX3 of the regressor */
#define PUMA560_BASE_XY3R 11  /* column PUMA560_REG_XY3 of the regressor */
#define PUMA560_BASE_XZ3 12  /* column PUMA560_REG_XZ3 of the regressor */
#define PUMA560_BASE_YZ3 13  /* column PUMA560_REG_YZ3 of the regressor */
#define PUMA560_BASE_ZZ3R 14  /* column PUMA560_REG_ZZ3 of the regressor */
#define PUMA560_BASE_MX4 15  /* column PUMA560_REG_MX4 of the regressor */
#define PUMA560_BASE_MY4R 16  /* column PUMA560_REG_MY4 of the regressor */
#define PUMA560_BASE_XX4R 17  /* column PUMA560_REG_XX4 of the regressor */
#define PUMA560_BASE_XY4 18  /* column PUMA560_REG_XY4 of the regressor */
#define PUMA560_BASE_XZ4 19  /* column PUMA560_REG_XZ4 of the regressor */
#define PUMA560_BASE_YZ4 20  /* column PUMA560_REG_YZ4 of the regressor */
#define PUMA560_BASE_ZZ4R 21  /* column PUMA560_REG_ZZ4 of the regressor */
#define PUMA560_BASE_MX5 22  /* column PUMA560_REG_MX5 of the regressor */
#define PUMA560_BASE_MY5R 23  /* column PUMA560_REG_MY5 of the regressor */
#define PUMA560_BASE_XX5R 24  /* column PUMA560_REG_XX5 of the regressor */
#define PUMA560_BASE_XY5 25  /* column PUMA560_REG_XY5 of the regressor */
#define PUMA560_BASE_XZ5 26  /* column PUMA560_REG_XZ5 of the regressor */
#define PUMA560_BASE_YZ5 27  /* column PUMA560_REG_YZ5 of the regressor */
#define PUMA560_BASE_ZZ5R 28  /* column PUMA560_REG_ZZ5 of the regressor */
#define PUMA560_BASE_MX6 29  /* column PUMA560_REG_MX6 of the regressor */
#define PUMA560_BASE_MY6 30  /* column PUMA560_REG_MY6 of the regressor */
#define PUMA560_BASE_XX6R 31  /* column PUMA560_REG_XX6 of the regressor */
#define PUMA560_BASE_XY6 32  /* column PUMA560_REG_XY6 of the regressor */
#define PUMA560_BASE_XZ6 33  /* column PUMA560_REG_XZ6 of the regressor */
#define PUMA560_BASE_YZ6 34  /* column PUMA560_REG_YZ6 of the regressor */
#define PUMA560_BASE_ZZ6 35  /* column PUMA560_REG_ZZ6 of the regressor */
#define PUMA560_BASE_FV1 36  /* column PUMA560_REG_FV1 of the regressor */
#define PUMA560_BASE_FC1 37  /* column PUMA560_REG_FC1 of the regressor */
#define PUMA560_BASE_FO1 38  /* column PUMA560_REG_FO1 of the regressor */
#define PUMA560_BASE_FV2 39  /* column PUMA560_REG_FV2 of the regressor */
#define PUMA560_BASE_FC2 40  /* column PUMA560_REG_FC2 of the regressor */
#define PUMA560_BASE_FO2 41  /* column PUMA560_REG_FO2 of the regressor */
#define PUMA560_BASE_IA3 42  /* column PUMA560_REG_IA3 of the regressor */
#define PUMA560_BASE_FV3 43  /* column PUMA560_REG_FV3 of the regressor */
#define PUMA560_BASE_FC3 44  /* column PUMA560_REG_FC3 of the regressor */
#define PUMA560_BASE_FO3 45  /* column PUMA560_REG_FO3 of the regressor */
#define PUMA560_BASE_IA4 46  /* column PUMA560_REG_IA4 of the regressor */
#define PUMA560_BASE_FV4 47  /* column PUMA560_REG_FV4 of the regressor */
#define PUMA560_BASE_FC4 48  /* column PUMA560_REG_FC4 of the regressor */
#define PUMA560_BASE_FO4 49  /* column PUMA560_REG_FO4 of the regressor */
#define PUMA560_BASE_IA5 50  /* column PUMA560_REG_IA5 of the regressor */
#define PUMA560_BASE_FV5 51  /* column PUMA560_REG_FV5 of the regressor */
#define PUMA560_BASE_FC5 52  /* column PUMA560_REG_FC5 of the regressor */
#define PUMA560_BASE_FO5 53  /* column PUMA560_REG_FO5 of the regressor */
#define PUMA560_BASE_IA6 54  /* column PUMA560_REG_IA6 of the regressor */
#define PUMA560_BASE_FV6 55  /* column PUMA560_REG_FV6 of the regressor */
#define PUMA560_BASE_FC6 56  /* column PUMA560_REG_FC6 of the regressor */
#define PUMA560_BASE_FO6 57  /* column PUMA560_REG_FO6 of the regressor */

/* The column names, in column order ("m1", ..., "zz1R", ...). */
extern const char *const puma560_regressor_names[PUMA560_NR];
extern const char *const puma560_base_regressor_names[PUMA560_NB];

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 105 (add 32, mul 61, div 0, calls 12)
 */
void puma560_tool_pose(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[4*4]);

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 50 (add 16, mul 28, div 0, calls 6)
 */
void puma560_position(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[3]);

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 94 (add 29, mul 55, div 0, calls 10)
 */
void puma560_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                      double out[6*PUMA560_NQ]);

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 67 (add 23, mul 38, div 0, calls 6)
 */
void puma560_analytic_jacobian(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                               double out[3*PUMA560_NQ]);

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 288 (add 106, mul 172, div 0, calls 10)
 */
void puma560_jacobian_dot_dq(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double p[PUMA560_NP], double out[6]);

/**
 * jacobian_derivatives: d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n ..
 *   k n + n - 1) = d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative
 *   d r / d q is analytic_jacobian [m/rad^2, 1/rad or 1]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x36, column-major (element (i, j) at out[i + 6*j])
 *   operations: 150 (add 47, mul 93, div 0, calls 10)
 */
void puma560_jacobian_derivatives(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                                  double out[6*PUMA560_NQ*PUMA560_NQ]);

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]; M by the
 *   composite rigid body algorithm
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 326 (add 129, mul 187, div 0, calls 10)
 */
void puma560_mass_matrix(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                         double out[PUMA560_NQ*PUMA560_NQ]);

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 565 (add 221, mul 334, div 0, calls 10)
 */
void puma560_coriolis(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                      const double p[PUMA560_NP], double out[PUMA560_NQ]);

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1719 (add 651, mul 1058, div 0, calls 10)
 */
void puma560_coriolis_matrix(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double p[PUMA560_NP], double out[PUMA560_NQ*PUMA560_NQ]);

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 148 (add 52, mul 86, div 0, calls 10)
 */
void puma560_gravity(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                     double out[PUMA560_NQ]);

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 42 (add 12, mul 24, div 0, calls 6)
 */
void puma560_friction(const double dq[PUMA560_NQ], const double p[PUMA560_NP],
                      double out[PUMA560_NQ]);

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 470 (add 181, mul 273, div 0, calls 16)
 */
void puma560_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                  const double p[PUMA560_NP], double out[PUMA560_NQ]);

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and
 *   computed torque need [kg m^2 (columns 1..n), N m (column n+1)]; M by the composite rigid body
 *   algorithm
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x7, column-major (element (i, j) at out[i + 6*j])
 *   operations: 785 (add 310, mul 459, div 0, calls 16)
 */
void puma560_mass_matrix_bias(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                              const double p[PUMA560_NP], double out[PUMA560_NQ*(PUMA560_NQ+1)]);

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 517 (add 209, mul 292, div 0, calls 16)
 */
void puma560_inverse_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                              const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                              double out[PUMA560_NQ]);

/**
 * inverse_dynamics_derivatives: [d tau / d q, d tau / d dq] of inverse_dynamics, friction
 *   included (viscous in d tau / d dq; Coulomb sign(dq) contributes 0, its derivative away from dq
 *   = 0); d tau / d ddq is mass_matrix [mixed: the output's unit per unit of the column's input]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x12, column-major (element (i, j) at out[i + 6*j])
 *   operations: 2784 (add 1152, mul 1622, div 0, calls 10)
 */
void puma560_inverse_dynamics_derivatives(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                                          const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                                          double out[PUMA560_NQ*2*PUMA560_NQ]);

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 272 (add 97, mul 165, div 0, calls 10)
 */
void puma560_kinetic_energy(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                            const double p[PUMA560_NP], double out[1]);

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 48 (add 13, mul 28, div 0, calls 7)
 */
void puma560_potential_energy(const double q[PUMA560_NQ], const double p[PUMA560_NP],
                              double out[1]);

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1,
 *   N m/A, V s/rad, ohm, H, A]
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x6, column-major (element (i, j) at out[i + 6*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void puma560_drive_constants(const double p[PUMA560_NP], double out[PUMA560_NQ*6]);

/**
 * regressor: dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz,
 *   xx, xy, xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin),
 *   then per joint ia, fv, fc, fo where the robot file has them [mixed: N m or N per unit of the
 *   column's parameter]; column j is the parameter PUMA560_REG_* = j (the table above)
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x84, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1498 (add 573, mul 909, div 0, calls 16)
 */
void puma560_regressor(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                       const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                       double out[PUMA560_NQ*PUMA560_NR]);

/**
 * base_regressor: base regressor Y_base, the regressor's independent columns (chosen at the robot
 *   file's parameters): tau = Y_base pi_base [mixed: N m or N per unit of the column's parameter];
 *   column j is the base parameter PUMA560_BASE_* = j (the table above)
 *   const double q[PUMA560_NQ]: joint positions (rad or m), length n
 *   const double dq[PUMA560_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[PUMA560_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[PUMA560_NP]: robot parameters in declaration order, length np
 *   out: 6x58, column-major (element (i, j) at out[i + 6*j])
 *   operations: 1072 (add 408, mul 648, div 0, calls 16)
 */
void puma560_base_regressor(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                            const double ddq[PUMA560_NQ], const double p[PUMA560_NP],
                            double out[PUMA560_NQ*PUMA560_NB]);

/**
 * jacobian_det: determinant of the square task Jacobian (I-38), by LU with
 * partial pivoting of rows (x, y, z, rx, ry, rz) of the geometric Jacobian.
 *   out: 1x1
 */
void puma560_jacobian_det(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1]);

/**
 * manipulability: w = sqrt(det(J J^T)) of the task Jacobian (I-47), rows
 * (x, y, z, rx, ry, rz), computed as the product of the diagonal of the Cholesky
 * factor of J J^T; 0 at a singular configuration.
 *   out: 1x1
 */
void puma560_manipulability(const double q[PUMA560_NQ], const double p[PUMA560_NP], double out[1]);

/**
 * forward_dynamics: joint accelerations solving
 * (M + Gr^2 Ma) ddq = tau - bias(q, dq): M and bias from one pass, then L D L^T,
 * unrolled (tip to base; no square root, one division per joint, no inverse).
 *   operations: 920 (add 368, mul 530, div 6, calls 16), of which the
 *   solve 135; and the checks of the inputs, the pivots and ddq
 *   tau[PUMA560_NQ]: joint torques/forces (N m or N)
 *   out[PUMA560_NQ]: ddq (rad/s^2 or m/s^2)
 *   returns PUMA560_OK, PUMA560_NOT_POSITIVE, PUMA560_BAD_INPUT (an entry of q, dq, tau or p
 *   not finite) or PUMA560_NOT_FINITE (M, bias or ddq overflowed); out is then zero.
 */
int puma560_forward_dynamics(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                             const double tau[PUMA560_NQ], const double p[PUMA560_NP],
                             double out[PUMA560_NQ]);

/**
 * forward_dynamics_derivatives: [d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics:
 * ddq solved as there, then -M^-1 d tau / d q and -M^-1 d tau / d dq from
 * puma560_inverse_dynamics_derivatives at (q, dq, ddq) (friction included, Coulomb
 * contributing 0) and M^-1, M + Gr^2 Ma factored once (Cholesky).
 *   tau[PUMA560_NQ]: joint torques/forces (N m or N)
 *   out[3*PUMA560_NQ*PUMA560_NQ]: PUMA560_NQ x 3*PUMA560_NQ, column-major: columns 0..NQ-1 d ddq / d q (1/s^2),
 *     NQ..2NQ-1 d ddq / d dq (1/s), 2NQ..3NQ-1 d ddq / d tau = M^-1 (1/(kg m^2) or 1/kg)
 *   returns as forward_dynamics (PUMA560_OK, PUMA560_NOT_POSITIVE, PUMA560_BAD_INPUT, PUMA560_NOT_FINITE); out is
 *   then zero.
 */
int puma560_forward_dynamics_derivatives(const double q[PUMA560_NQ], const double dq[PUMA560_NQ],
                                         const double tau[PUMA560_NQ], const double p[PUMA560_NP],
                                         double out[3*PUMA560_NQ*PUMA560_NQ]);

/**
 * ik_numeric: position inverse kinematics by damped least squares from q0,
 * kept inside the joint limits.
 *   target[3]: tool position (m) in the reference frame
 *   q0[PUMA560_NQ]: initial guess
 *   max_iterations, tolerance: iteration limit, tolerance on |error| (m)
 *   q[PUMA560_NQ]: solution (the best iterate if not converged)
 *   residual: final |error| (m)
 *   returns PUMA560_OK, PUMA560_NOT_CONVERGED, PUMA560_BAD_INPUT (an entry of target, q0 or p
 *   not finite; residual = inf) or PUMA560_NOT_FINITE (the kinematics or |error| overflowed).
 */
int puma560_ik_numeric(const double target[3], const double q0[PUMA560_NQ],
                       const double p[PUMA560_NP], int max_iterations, double tolerance,
                       double q[PUMA560_NQ], double *residual);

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
 *   q0[PUMA560_NQ]: initial guess
 *   w_position (1/m), w_orientation (1/rad): weights of the position and orientation rows,
 *     finite, >= 0, not both 0 (w_orientation = 0: position only)
 *   max_iterations, tolerance: iteration limit (each: one jacobian and one tool_pose),
 *     tolerance on |e| (weighted units)
 *   q[PUMA560_NQ]: solution (the best iterate if not converged)
 *   residual: final |e|
 *   returns PUMA560_OK, PUMA560_NOT_CONVERGED, PUMA560_BAD_INPUT (target not finite or not a pose, an
 *   entry of q0 or p not finite, a bad weight, max_iterations < 0 or tolerance <= 0; residual = inf,
 *   q untouched) or PUMA560_NOT_FINITE (the kinematics or |e| overflowed).
 */
int puma560_ik_pose(const double target[16], const double q0[PUMA560_NQ],
                    const double p[PUMA560_NP], double w_position, double w_orientation,
                    int max_iterations, double tolerance, double q[PUMA560_NQ], double *residual);

#ifdef __cplusplus
}
#endif

#endif /* PUMA560_MODEL_H */
