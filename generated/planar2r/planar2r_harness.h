/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/harness/ROBOT_harness.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Binds the generic harness (sfunctions/harness.c) to planar2r's generated blocks. */
#ifndef PLANAR2R_HARNESS_H
#define PLANAR2R_HARNESS_H

#include "simstruc_lite.h"
#include "planar2r_blocks.h"

#define H_ROBOT "planar2r"
#define H_NQ PLANAR2R_NQ
#define H_NP PLANAR2R_NP
#define H_NTP PLANAR2R_NTP
#define H_OK PLANAR2R_OK
#define h_default_params planar2r_default_params
#define h_position planar2r_position
#define h_kinetic_energy planar2r_kinetic_energy
#define h_potential_energy planar2r_potential_energy
#define h_drive_constants planar2r_drive_constants
#define h_manipulability planar2r_manipulability

extern const sl_methods sfun_planar2r_plant_methods, sfun_planar2r_pd_methods, sfun_planar2r_pid_methods, sfun_planar2r_ctc_methods, sfun_planar2r_dpid_methods, sfun_planar2r_ctc_task_methods, sfun_planar2r_cascade_methods, sfun_planar2r_traj_free_methods, sfun_planar2r_traj_circle_methods, sfun_planar2r_traj_via_methods, sfun_planar2r_traj_line_methods;
#define h_plant_methods sfun_planar2r_plant_methods
#define h_pd_methods sfun_planar2r_pd_methods
#define h_pid_methods sfun_planar2r_pid_methods
#define h_ctc_methods sfun_planar2r_ctc_methods
#define h_dpid_methods sfun_planar2r_dpid_methods
#define h_ctc_task_methods sfun_planar2r_ctc_task_methods
#define h_cascade_methods sfun_planar2r_cascade_methods
#define h_traj_free_methods sfun_planar2r_traj_free_methods
#define h_traj_circle_methods sfun_planar2r_traj_circle_methods
#define h_traj_via_methods sfun_planar2r_traj_via_methods
#define h_traj_line_methods sfun_planar2r_traj_line_methods

#endif
