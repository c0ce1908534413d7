/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/harness/ROBOT_harness.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Binds the generic harness (sfunctions/harness.c) to enp3dof's generated blocks. */
#ifndef ENP3DOF_HARNESS_H
#define ENP3DOF_HARNESS_H

#include "simstruc_lite.h"
#include "enp3dof_blocks.h"

#define H_ROBOT "enp3dof"
#define H_NQ ENP3DOF_NQ
#define H_NP ENP3DOF_NP
#define H_NTP ENP3DOF_NTP
#define H_OK ENP3DOF_OK
#define h_default_params enp3dof_default_params
#define h_position enp3dof_position
#define h_kinetic_energy enp3dof_kinetic_energy
#define h_potential_energy enp3dof_potential_energy
#define h_drive_constants enp3dof_drive_constants
#define h_manipulability enp3dof_manipulability

extern const sl_methods sfun_enp3dof_plant_methods, sfun_enp3dof_pd_methods, sfun_enp3dof_pid_methods, sfun_enp3dof_ctc_methods, sfun_enp3dof_dpid_methods, sfun_enp3dof_ctc_task_methods, sfun_enp3dof_cascade_methods, sfun_enp3dof_traj_free_methods, sfun_enp3dof_traj_circle_methods, sfun_enp3dof_traj_via_methods, sfun_enp3dof_traj_line_methods;
#define h_plant_methods sfun_enp3dof_plant_methods
#define h_pd_methods sfun_enp3dof_pd_methods
#define h_pid_methods sfun_enp3dof_pid_methods
#define h_ctc_methods sfun_enp3dof_ctc_methods
#define h_dpid_methods sfun_enp3dof_dpid_methods
#define h_ctc_task_methods sfun_enp3dof_ctc_task_methods
#define h_cascade_methods sfun_enp3dof_cascade_methods
#define h_traj_free_methods sfun_enp3dof_traj_free_methods
#define h_traj_circle_methods sfun_enp3dof_traj_circle_methods
#define h_traj_via_methods sfun_enp3dof_traj_via_methods
#define h_traj_line_methods sfun_enp3dof_traj_line_methods

#endif
