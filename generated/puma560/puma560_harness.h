/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/harness/ROBOT_harness.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Binds the generic harness (sfunctions/harness.c) to puma560's generated blocks. */
#ifndef PUMA560_HARNESS_H
#define PUMA560_HARNESS_H

#include "simstruc_lite.h"
#include "puma560_blocks.h"

#define H_ROBOT "puma560"
#define H_NQ PUMA560_NQ
#define H_NP PUMA560_NP
#define H_NTP PUMA560_NTP
#define H_MAX_HARMONICS PUMA560_MAX_HARMONICS
#define H_MAX_ADAPT PUMA560_MAX_ADAPT
#define H_OK PUMA560_OK
#define h_default_params puma560_default_params
#define h_position puma560_position
#define h_kinetic_energy puma560_kinetic_energy
#define h_potential_energy puma560_potential_energy
#define h_drive_constants puma560_drive_constants
#define h_manipulability puma560_manipulability

/* The pose controller (robots whose task rows include orientation rows). */
#define H_NPOSE PUMA560_NPOSE
#define h_tool_pose puma560_tool_pose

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
#define H_PLANT_P_P 0 /* P [PUMA560_NP] */
#define H_PLANT_P_MODE 1 /* MODE [1] */
#define H_PLANT_P_Q0 2 /* Q0 [PUMA560_NQ] */
#define H_PLANT_P_DQ0 3 /* DQ0 [PUMA560_NQ] */
#define H_PD_NPARAMS 6
#define H_PD_P_KP 0 /* KP [PUMA560_NQ] */
#define H_PD_P_KD 1 /* KD [PUMA560_NQ] */
#define H_PD_P_UMAX 2 /* UMAX [PUMA560_NQ] */
#define H_PD_P_PREDICTIVE 3 /* PREDICTIVE [1] */
#define H_PD_P_FILTER_A 4 /* FILTER_A [1] */
#define H_PD_P_TS 5 /* TS [1] */
#define H_PID_NPARAMS 7
#define H_PID_P_KP 0 /* KP [PUMA560_NQ] */
#define H_PID_P_KI 1 /* KI [PUMA560_NQ] */
#define H_PID_P_KD 2 /* KD [PUMA560_NQ] */
#define H_PID_P_UMAX 3 /* UMAX [PUMA560_NQ] */
#define H_PID_P_PREDICTIVE 4 /* PREDICTIVE [1] */
#define H_PID_P_FILTER_A 5 /* FILTER_A [1] */
#define H_PID_P_TS 6 /* TS [1] */
#define H_CTC_NPARAMS 5
#define H_CTC_P_KP 0 /* KP [PUMA560_NQ] */
#define H_CTC_P_KD 1 /* KD [PUMA560_NQ] */
#define H_CTC_P_UMAX 2 /* UMAX [PUMA560_NQ] */
#define H_CTC_P_P 3 /* P [PUMA560_NP] */
#define H_CTC_P_TS 4 /* TS [1] */
#define H_ADAPTIVE_NPARAMS 11
#define H_ADAPTIVE_P_LAMBDA 0 /* LAMBDA [PUMA560_NQ] */
#define H_ADAPTIVE_P_KD 1 /* KD [PUMA560_NQ] */
#define H_ADAPTIVE_P_UMAX 2 /* UMAX [PUMA560_NQ] */
#define H_ADAPTIVE_P_P 3 /* P [PUMA560_NP] */
#define H_ADAPTIVE_P_COUNT 4 /* COUNT [1] */
#define H_ADAPTIVE_P_BASIS 5 /* BASIS [10*PUMA560_MAX_ADAPT] */
#define H_ADAPTIVE_P_GAMMA 6 /* GAMMA [PUMA560_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA0 7 /* THETA0 [PUMA560_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA_MIN 8 /* THETA_MIN [PUMA560_MAX_ADAPT] */
#define H_ADAPTIVE_P_THETA_MAX 9 /* THETA_MAX [PUMA560_MAX_ADAPT] */
#define H_ADAPTIVE_P_TS 10 /* TS [1] */
#define H_RLS_NPARAMS 9
#define H_RLS_P_LAMBDA 0 /* LAMBDA [1] */
#define H_RLS_P_P0 1 /* P0 [1] */
#define H_RLS_P_TRACE_MAX 2 /* TRACE_MAX [1] */
#define H_RLS_P_COUNT 3 /* COUNT [1] */
#define H_RLS_P_BASIS 4 /* BASIS [10*PUMA560_MAX_ADAPT] */
#define H_RLS_P_THETA0 5 /* THETA0 [PUMA560_MAX_ADAPT] */
#define H_RLS_P_FILTER_A 6 /* FILTER_A [1] */
#define H_RLS_P_P 7 /* P [PUMA560_NP] */
#define H_RLS_P_TS 8 /* TS [1] */
#define H_DPID_NPARAMS 7
#define H_DPID_P_KP 0 /* KP [PUMA560_NQ] */
#define H_DPID_P_KI 1 /* KI [PUMA560_NQ] */
#define H_DPID_P_KD 2 /* KD [PUMA560_NQ] */
#define H_DPID_P_UMAX 3 /* UMAX [PUMA560_NQ] */
#define H_DPID_P_FORM 4 /* FORM [1] */
#define H_DPID_P_FILTER_A 5 /* FILTER_A [1] */
#define H_DPID_P_TS 6 /* TS [1] */
#define H_CTC_TASK_NPARAMS 8
#define H_CTC_TASK_P_KP 0 /* KP [PUMA560_NTP] */
#define H_CTC_TASK_P_KD 1 /* KD [PUMA560_NTP] */
#define H_CTC_TASK_P_UMAX 2 /* UMAX [PUMA560_NQ] */
#define H_CTC_TASK_P_P 3 /* P [PUMA560_NP] */
#define H_CTC_TASK_P_W0 4 /* W0 [1] */
#define H_CTC_TASK_P_LAMBDA_MAX 5 /* LAMBDA_MAX [1] */
#define H_CTC_TASK_P_KD_NULL 6 /* KD_NULL [1] */
#define H_CTC_TASK_P_TS 7 /* TS [1] */
#define H_CTC_POSE_NPARAMS 8
#define H_CTC_POSE_P_KP 0 /* KP [PUMA560_NPOSE] */
#define H_CTC_POSE_P_KD 1 /* KD [PUMA560_NPOSE] */
#define H_CTC_POSE_P_UMAX 2 /* UMAX [PUMA560_NQ] */
#define H_CTC_POSE_P_P 3 /* P [PUMA560_NP] */
#define H_CTC_POSE_P_W0 4 /* W0 [1] */
#define H_CTC_POSE_P_LAMBDA_MAX 5 /* LAMBDA_MAX [1] */
#define H_CTC_POSE_P_KD_NULL 6 /* KD_NULL [1] */
#define H_CTC_POSE_P_TS 7 /* TS [1] */
#define H_CASCADE_NPARAMS 13
#define H_CASCADE_P_KP 0 /* KP [PUMA560_NQ] */
#define H_CASCADE_P_KI 1 /* KI [PUMA560_NQ] */
#define H_CASCADE_P_KD 2 /* KD [PUMA560_NQ] */
#define H_CASCADE_P_GAIN 3 /* GAIN [1] */
#define H_CASCADE_P_KP_I 4 /* KP_I [1] */
#define H_CASCADE_P_KI_I 5 /* KI_I [1] */
#define H_CASCADE_P_I_MAX 6 /* I_MAX [PUMA560_NQ] */
#define H_CASCADE_P_V_MAX 7 /* V_MAX [PUMA560_NQ] */
#define H_CASCADE_P_TORQUE_PER_AMP 8 /* TORQUE_PER_AMP [PUMA560_NQ] */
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
#define H_TRAJ_FREE_P_P 5 /* P [PUMA560_NP] */
#define H_TRAJ_FREE_P_TS 6 /* TS [1] */
#define H_TRAJ_CIRCLE_NPARAMS 9
#define H_TRAJ_CIRCLE_P_CENTER 0 /* CENTER [3] */
#define H_TRAJ_CIRCLE_P_AXIS 1 /* AXIS [3] */
#define H_TRAJ_CIRCLE_P_START 2 /* START [3] */
#define H_TRAJ_CIRCLE_P_SWEEP 3 /* SWEEP [1] */
#define H_TRAJ_CIRCLE_P_TF 4 /* TF [1] */
#define H_TRAJ_CIRCLE_P_DELTA 5 /* DELTA [1] */
#define H_TRAJ_CIRCLE_P_Q_START 6 /* Q_START [PUMA560_NQ] */
#define H_TRAJ_CIRCLE_P_P 7 /* P [PUMA560_NP] */
#define H_TRAJ_CIRCLE_P_TS 8 /* TS [1] */
#define H_TRAJ_VIA_NPARAMS 5
#define H_TRAJ_VIA_P_COUNT 0 /* COUNT [1] */
#define H_TRAJ_VIA_P_TIMES 1 /* TIMES [16] */
#define H_TRAJ_VIA_P_POINTS 2 /* POINTS [16*PUMA560_NQ] */
#define H_TRAJ_VIA_P_P 3 /* P [PUMA560_NP] */
#define H_TRAJ_VIA_P_TS 4 /* TS [1] */
#define H_TRAJ_EXCITATION_NPARAMS 7
#define H_TRAJ_EXCITATION_P_PERIOD 0 /* PERIOD [1] */
#define H_TRAJ_EXCITATION_P_HARMONICS 1 /* HARMONICS [1] */
#define H_TRAJ_EXCITATION_P_Q0 2 /* Q0 [PUMA560_NQ] */
#define H_TRAJ_EXCITATION_P_A 3 /* A [PUMA560_MAX_HARMONICS*PUMA560_NQ] */
#define H_TRAJ_EXCITATION_P_B 4 /* B [PUMA560_MAX_HARMONICS*PUMA560_NQ] */
#define H_TRAJ_EXCITATION_P_P 5 /* P [PUMA560_NP] */
#define H_TRAJ_EXCITATION_P_TS 6 /* TS [1] */
#define H_TRAJ_LINE_NPARAMS 7
#define H_TRAJ_LINE_P_START 0 /* START [3] */
#define H_TRAJ_LINE_P_GOAL 1 /* GOAL [3] */
#define H_TRAJ_LINE_P_TF 2 /* TF [1] */
#define H_TRAJ_LINE_P_DELTA 3 /* DELTA [1] */
#define H_TRAJ_LINE_P_Q_START 4 /* Q_START [PUMA560_NQ] */
#define H_TRAJ_LINE_P_P 5 /* P [PUMA560_NP] */
#define H_TRAJ_LINE_P_TS 6 /* TS [1] */

extern const sl_methods sfun_puma560_plant_methods, sfun_puma560_pd_methods,
                        sfun_puma560_pid_methods, sfun_puma560_ctc_methods,
                        sfun_puma560_adaptive_methods, sfun_puma560_rls_methods,
                        sfun_puma560_dpid_methods, sfun_puma560_ctc_task_methods,
                        sfun_puma560_ctc_pose_methods, sfun_puma560_cascade_methods,
                        sfun_puma560_traj_free_methods, sfun_puma560_traj_circle_methods,
                        sfun_puma560_traj_via_methods, sfun_puma560_traj_excitation_methods,
                        sfun_puma560_traj_line_methods;
#define h_plant_methods sfun_puma560_plant_methods
#define h_pd_methods sfun_puma560_pd_methods
#define h_pid_methods sfun_puma560_pid_methods
#define h_ctc_methods sfun_puma560_ctc_methods
#define h_adaptive_methods sfun_puma560_adaptive_methods
#define h_rls_methods sfun_puma560_rls_methods
#define h_dpid_methods sfun_puma560_dpid_methods
#define h_ctc_task_methods sfun_puma560_ctc_task_methods
#define h_ctc_pose_methods sfun_puma560_ctc_pose_methods
#define h_cascade_methods sfun_puma560_cascade_methods
#define h_traj_free_methods sfun_puma560_traj_free_methods
#define h_traj_circle_methods sfun_puma560_traj_circle_methods
#define h_traj_via_methods sfun_puma560_traj_via_methods
#define h_traj_excitation_methods sfun_puma560_traj_excitation_methods
#define h_traj_line_methods sfun_puma560_traj_line_methods

#endif
