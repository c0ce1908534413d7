/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/harness/ROBOT_harness.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Binds the generic harness (sfunctions/harness.c) to scara's generated blocks. */
#ifndef SCARA_HARNESS_H
#define SCARA_HARNESS_H

#include "simstruc_lite.h"
#include "scara_blocks.h"

#define H_ROBOT "scara"
#define H_NQ SCARA_NQ
#define H_NP SCARA_NP
#define H_NTP SCARA_NTP
#define H_OK SCARA_OK
#define h_default_params scara_default_params
#define h_position scara_position
#define h_kinetic_energy scara_kinetic_energy
#define h_potential_energy scara_potential_energy
#define h_drive_constants scara_drive_constants
#define h_manipulability scara_manipulability

extern const sl_methods sfun_scara_plant_methods, sfun_scara_pd_methods, sfun_scara_pid_methods, sfun_scara_ctc_methods, sfun_scara_dpid_methods, sfun_scara_ctc_task_methods, sfun_scara_cascade_methods, sfun_scara_traj_free_methods, sfun_scara_traj_circle_methods, sfun_scara_traj_via_methods, sfun_scara_traj_line_methods;
#define h_plant_methods sfun_scara_plant_methods
#define h_pd_methods sfun_scara_pd_methods
#define h_pid_methods sfun_scara_pid_methods
#define h_ctc_methods sfun_scara_ctc_methods
#define h_dpid_methods sfun_scara_dpid_methods
#define h_ctc_task_methods sfun_scara_ctc_task_methods
#define h_cascade_methods sfun_scara_cascade_methods
#define h_traj_free_methods sfun_scara_traj_free_methods
#define h_traj_circle_methods sfun_scara_traj_circle_methods
#define h_traj_via_methods sfun_scara_traj_via_methods
#define h_traj_line_methods sfun_scara_traj_line_methods

#endif
