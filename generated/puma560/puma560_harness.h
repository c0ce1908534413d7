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
#define H_OK PUMA560_OK
#define h_default_params puma560_default_params
#define h_position puma560_position
#define h_kinetic_energy puma560_kinetic_energy
#define h_potential_energy puma560_potential_energy
#define h_drive_constants puma560_drive_constants
#define h_manipulability puma560_manipulability

extern const sl_methods sfun_puma560_plant_methods, sfun_puma560_pd_methods, sfun_puma560_pid_methods, sfun_puma560_ctc_methods, sfun_puma560_dpid_methods, sfun_puma560_ctc_task_methods, sfun_puma560_cascade_methods, sfun_puma560_traj_free_methods, sfun_puma560_traj_circle_methods, sfun_puma560_traj_via_methods, sfun_puma560_traj_line_methods;
#define h_plant_methods sfun_puma560_plant_methods
#define h_pd_methods sfun_puma560_pd_methods
#define h_pid_methods sfun_puma560_pid_methods
#define h_ctc_methods sfun_puma560_ctc_methods
#define h_dpid_methods sfun_puma560_dpid_methods
#define h_ctc_task_methods sfun_puma560_ctc_task_methods
#define h_cascade_methods sfun_puma560_cascade_methods
#define h_traj_free_methods sfun_puma560_traj_free_methods
#define h_traj_circle_methods sfun_puma560_traj_circle_methods
#define h_traj_via_methods sfun_puma560_traj_via_methods
#define h_traj_line_methods sfun_puma560_traj_line_methods

#endif
