/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/harness/ROBOT_harness.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Binds the generic harness (sfunctions/harness.c) to ur5's generated blocks. */
#ifndef UR5_HARNESS_H
#define UR5_HARNESS_H

#include "simstruc_lite.h"
#include "ur5_blocks.h"

#define H_ROBOT "ur5"
#define H_NQ UR5_NQ
#define H_NP UR5_NP
#define H_NTP UR5_NTP
#define H_MAX_HARMONICS UR5_MAX_HARMONICS
#define H_MAX_ADAPT UR5_MAX_ADAPT
#define H_OK UR5_OK
#define h_default_params ur5_default_params
#define h_position ur5_position
#define h_kinetic_energy ur5_kinetic_energy
#define h_potential_energy ur5_potential_energy
#define h_drive_constants ur5_drive_constants
#define h_manipulability ur5_manipulability

/* The pose controller (robots whose task rows include orientation rows). */
#define H_NPOSE UR5_NPOSE
#define h_tool_pose ur5_tool_pose

/* Columns of h_drive_constants (per joint; element [column * H_NQ + joint])
 * and their count, from generator/derive/model.py DRIVE_COLUMNS. */
#define H_DRIVE_GR 0 /* gear_ratio */
#define H_DRIVE_KT 1 /* torque_constant */
#define H_DRIVE_KB 2 /* back_emf_constant */
#define H_DRIVE_R 3 /* resistance */
#define H_DRIVE_L 4 /* inductance */
#define H_DRIVE_I_MAX 5 /* current_limit */
#define H_DRIVE_COLUMNS 6

/* Dialog-parameter counts and positions of every block, from the block
 * registry generator/emit/sfunctions.py: the harness passes parameters
 * through these only. */
#define H_PLANT_NPARAMS 4
#define H_PLANT_P_P 0 /* P [UR5_NP] */
#define H_PLANT_P_MODE 1 /* MODE [1] */
#define H_PLANT_P_Q0 2 /* Q0 [UR5_NQ] */
#define H_PLANT_P_DQ0 3 /* DQ0 [UR5_NQ] */
#define H_PD_NPARAMS 6
#define H_PD_P_KP 0 /* KP [UR5_NQ] */
#define H_PD_P_KD 1 /* KD [UR5_NQ] */
#define H_PD_P_UMAX 2 /* UMAX [UR5_NQ] */
#define H_PD_P_PREDICTIVE 3 /* PREDICTIVE [1] */
#define H_PD_P_FILTER_A 4 /* FILTER_A [1] */
#define H_PD_P_TS 5 /* TS [1] */
#define H_PID_NPARAMS 7
#define H_PID_P_KP 0 /* KP [UR5_NQ] */
#define H_PID_P_KI 1 /* KI [UR5_NQ] */
#define H_PID_P_KD 2 /* KD [UR5_NQ] */
#define H_PID_P_UMAX 3 /* UMAX [UR5_NQ] */
#define H_PID_P_PREDICTIVE 4 /* PREDICTIVE [1] */
#define H_PID_P_FILTER_A 5 /* FILTER_A [1] */
#define H_PID_P_TS 6 /* TS [1] */
#define H_CTC_NPARAMS 5
#define H_CTC_P_KP 0 /* KP [UR5_NQ] */
#define H_CTC_P_KD 1 /* KD [UR5_NQ] */
#define H_CTC_P_UMAX 2 /* UMAX [UR5_NQ] */
#define H_CTC_P_P 3 /* P [UR5_NP] */
#define H_CTC_P_TS 4 /* TS [1] */
#define H_ADAPTIVE_NPARAMS 11
#define H_ADAPTIVE_P_LAMBDA 0 /* LAMBDA [UR5_NQ] */
#define H_ADAPTIVE_P_KD 1 /* KD [UR5_NQ] */
#define H_ADAPTIVE_P_UMAX 2 /* UMAX [UR5_NQ] */
#define H_ADAPTIVE_P_P 3 /* P [UR5_NP] */
#define H_ADAPTIVE_P_COUNT 4 /* COUNT [1] */
#define H_ADAPTIVE_P_BASIS 5 /* BASIS [10*UR5_MAX_ADAPT] */
#define H_ADAPTIVE_P_GAMMA 6 /* GAMMA [UR5_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA0 7 /* THETA0 [UR5_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA_MIN 8 /* THETA_MIN [UR5_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA_MAX 9 /* THETA_MAX [UR5_MAX_ADAPT] */
#define H_ADAPTIVE_P_TS 10 /* TS [1] */
#define H_RLS_NPARAMS 9
#define H_RLS_P_LAMBDA 0 /* LAMBDA [1] */
#define H_RLS_P_P0 1 /* P0 [1] */
#define H_RLS_P_TRACE_MAX 2 /* TRACE_MAX [1] */
#define H_RLS_P_COUNT 3 /* COUNT [1] */
#define H_RLS_P_BASIS 4 /* BASIS [10*UR5_MAX_ADAPT] */
#define H_RLS_P_THETA0 5 /* THETA0 [UR5_MAX_ADAPT] */
#define H_RLS_P_FILTER_A 6 /* FILTER_A [1] */
#define H_RLS_P_P 7 /* P [UR5_NP] */
#define H_RLS_P_TS 8 /* TS [1] */
#define H_DPID_NPARAMS 7
#define H_DPID_P_KP 0 /* KP [UR5_NQ] */
#define H_DPID_P_KI 1 /* KI [UR5_NQ] */
#define H_DPID_P_KD 2 /* KD [UR5_NQ] */
#define H_DPID_P_UMAX 3 /* UMAX [UR5_NQ] */
#define H_DPID_P_FORM 4 /* FORM [1] */
#define H_DPID_P_FILTER_A 5 /* FILTER_A [1] */
#define H_DPID_P_TS 6 /* TS [1] */
#define H_CTC_TASK_NPARAMS 8
#define H_CTC_TASK_P_KP 0 /* KP [UR5_NTP] */
#define H_CTC_TASK_P_KD 1 /* KD [UR5_NTP] */
#define H_CTC_TASK_P_UMAX 2 /* UMAX [UR5_NQ] */
#define H_CTC_TASK_P_P 3 /* P [UR5_NP] */
#define H_CTC_TASK_P_W0 4 /* W0 [1] */
#define H_CTC_TASK_P_LAMBDA_MAX 5 /* LAMBDA_MAX [1] */
#define H_CTC_TASK_P_KD_NULL 6 /* KD_NULL [1] */
#define H_CTC_TASK_P_TS 7 /* TS [1] */
#define H_CTC_POSE_NPARAMS 8
#define H_CTC_POSE_P_KP 0 /* KP [UR5_NPOSE] */
#define H_CTC_POSE_P_KD 1 /* KD [UR5_NPOSE] */
#define H_CTC_POSE_P_UMAX 2 /* UMAX [UR5_NQ] */
#define H_CTC_POSE_P_P 3 /* P [UR5_NP] */
#define H_CTC_POSE_P_W0 4 /* W0 [1] */
#define H_CTC_POSE_P_LAMBDA_MAX 5 /* LAMBDA_MAX [1] */
#define H_CTC_POSE_P_KD_NULL 6 /* KD_NULL [1] */
#define H_CTC_POSE_P_TS 7 /* TS [1] */
#define H_CASCADE_NPARAMS 13
#define H_CASCADE_P_KP 0 /* KP [UR5_NQ] */
#define H_CASCADE_P_KI 1 /* KI [UR5_NQ] */
#define H_CASCADE_P_KD 2 /* KD [UR5_NQ] */
#define H_CASCADE_P_GAIN 3 /* GAIN [1] */
#define H_CASCADE_P_KP_I 4 /* KP_I [1] */
#define H_CASCADE_P_KI_I 5 /* KI_I [1] */
#define H_CASCADE_P_I_MAX 6 /* I_MAX [UR5_NQ] */
#define H_CASCADE_P_V_MAX 7 /* V_MAX [UR5_NQ] */
#define H_CASCADE_P_TORQUE_PER_AMP 8 /* TORQUE_PER_AMP [UR5_NQ] */
#define H_CASCADE_P_FORM 9 /* FORM [1] */
#define H_CASCADE_P_FILTER_A 10 /* FILTER_A [1] */
#define H_CASCADE_P_TS_OUT 11 /* TS_OUT [1] */
#define H_CASCADE_P_TS_IN 12 /* TS_IN [1] */
#define H_TRAJ_FREE_NPARAMS 7
#define H_TRAJ_FREE_P_START 0 /* START [3] */
#define H_TRAJ_FREE_P_GOAL 1 /* GOAL [3] */
#define H_TRAJ_FREE_P_TF 2 /* TF [1] */
#define H_TRAJ_FREE_P_DELTA 3 /* DELTA [1] */
#define H_TRAJ_FREE_P_BRANCH 4 /* BRANCH [1] */
#define H_TRAJ_FREE_P_P 5 /* P [UR5_NP] */
#define H_TRAJ_FREE_P_TS 6 /* TS [1] */
#define H_TRAJ_CIRCLE_NPARAMS 9
#define H_TRAJ_CIRCLE_P_CENTER 0 /* CENTER [3] */
#define H_TRAJ_CIRCLE_P_AXIS 1 /* AXIS [3] */
#define H_TRAJ_CIRCLE_P_START 2 /* START [3] */
#define H_TRAJ_CIRCLE_P_SWEEP 3 /* SWEEP [1] */
#define H_TRAJ_CIRCLE_P_TF 4 /* TF [1] */
#define H_TRAJ_CIRCLE_P_DELTA 5 /* DELTA [1] */
#define H_TRAJ_CIRCLE_P_Q_START 6 /* Q_START [UR5_NQ] */
#define H_TRAJ_CIRCLE_P_P 7 /* P [UR5_NP] */
#define H_TRAJ_CIRCLE_P_TS 8 /* TS [1] */
#define H_TRAJ_VIA_NPARAMS 5
#define H_TRAJ_VIA_P_COUNT 0 /* COUNT [1] */
#define H_TRAJ_VIA_P_TIMES 1 /* TIMES [16] */
#define H_TRAJ_VIA_P_POINTS 2 /* POINTS [16*UR5_NQ] */
#define H_TRAJ_VIA_P_P 3 /* P [UR5_NP] */
#define H_TRAJ_VIA_P_TS 4 /* TS [1] */
#define H_TRAJ_EXCITATION_NPARAMS 7
#define H_TRAJ_EXCITATION_P_PERIOD 0 /* PERIOD [1] */
#define H_TRAJ_EXCITATION_P_HARMONICS 1 /* HARMONICS [1] */
#define H_TRAJ_EXCITATION_P_Q0 2 /* Q0 [UR5_NQ] */
#define H_TRAJ_EXCITATION_P_A 3 /* A [UR5_MAX_HARMONICS*UR5_NQ] */
#define H_TRAJ_EXCITATION_P_B 4 /* B [UR5_MAX_HARMONICS*UR5_NQ] */
#define H_TRAJ_EXCITATION_P_P 5 /* P [UR5_NP] */
#define H_TRAJ_EXCITATION_P_TS 6 /* TS [1] */
#define H_TRAJ_LINE_NPARAMS 7
#define H_TRAJ_LINE_P_START 0 /* START [3] */
#define H_TRAJ_LINE_P_GOAL 1 /* GOAL [3] */
#define H_TRAJ_LINE_P_TF 2 /* TF [1] */
#define H_TRAJ_LINE_P_DELTA 3 /* DELTA [1] */
#define H_TRAJ_LINE_P_Q_START 4 /* Q_START [UR5_NQ] */
#define H_TRAJ_LINE_P_P 5 /* P [UR5_NP] */
#define H_TRAJ_LINE_P_TS 6 /* TS [1] */

extern const sl_methods sfun_ur5_plant_methods, sfun_ur5_pd_methods, sfun_ur5_pid_methods,
                        sfun_ur5_ctc_methods, sfun_ur5_adaptive_methods, sfun_ur5_rls_methods,
                        sfun_ur5_dpid_methods, sfun_ur5_ctc_task_methods, sfun_ur5_ctc_pose_methods,
                        sfun_ur5_cascade_methods, sfun_ur5_traj_free_methods,
                        sfun_ur5_traj_circle_methods, sfun_ur5_traj_via_methods,
                        sfun_ur5_traj_excitation_methods, sfun_ur5_traj_line_methods;
#define h_plant_methods sfun_ur5_plant_methods
#define h_pd_methods sfun_ur5_pd_methods
#define h_pid_methods sfun_ur5_pid_methods
#define h_ctc_methods sfun_ur5_ctc_methods
#define h_adaptive_methods sfun_ur5_adaptive_methods
#define h_rls_methods sfun_ur5_rls_methods
#define h_dpid_methods sfun_ur5_dpid_methods
#define h_ctc_task_methods sfun_ur5_ctc_task_methods
#define h_ctc_pose_methods sfun_ur5_ctc_pose_methods
#define h_cascade_methods sfun_ur5_cascade_methods
#define h_traj_free_methods sfun_ur5_traj_free_methods
#define h_traj_circle_methods sfun_ur5_traj_circle_methods
#define h_traj_via_methods sfun_ur5_traj_via_methods
#define h_traj_excitation_methods sfun_ur5_traj_excitation_methods
#define h_traj_line_methods sfun_ur5_traj_line_methods

#endif
