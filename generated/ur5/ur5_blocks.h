/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/blocks/ROBOT_blocks.h.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/* Controller and trajectory blocks of ur5 (thesis Chapters I.4, I.5, IV).
 * Plain C: no SimStruct here; the S-functions sfun_ur5_*.c wrap these.
 * Every block keeps its state in a caller-owned struct (no allocation). All
 * vectors are joint-ordered arrays of UR5_NQ doubles unless stated.
 * Saturation: u_max[i] <= 0 means "no limit" for joint i. */
#ifndef UR5_BLOCKS_H
#define UR5_BLOCKS_H

#include "ur5_model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define UR5_NTP 3          /* task-space position rows of the task-space blocks */
#define UR5_NPOSE 6        /* all task rows of the pose block (x, y, z, rx, ry, rz) */
#define UR5_MAX_VIA 16      /* via points of a via-point trajectory */
#define UR5_MAX_HARMONICS 16 /* harmonics of an excitation trajectory */

/* Block status codes (besides the model's UR5_OK ... UR5_NOT_FINITE). */
#define UR5_SATURATED 16    /* a controller output was clipped */
#define UR5_DAMPED 17       /* task-space inverse damped near a singular configuration */
#define UR5_BAD_TIMING 18   /* trajectory: duration, blend or sample time not usable */
#define UR5_PROJECTED 19    /* adaptive: an estimate is held at its bound */
#define UR5_NOT_EXCITED 20  /* rls: the covariance is held at its trace bound (the data do not excite) */

/* Model-based default gains (IV.4 and Table 4.4 with omega = 50 rad/s; computed torque I-82 with zeta = 1). */
extern const double ur5_default_pd_kp[UR5_NQ], ur5_default_pd_kd[UR5_NQ];
extern const double ur5_default_pid_kp[UR5_NQ], ur5_default_pid_ki[UR5_NQ],
                    ur5_default_pid_kd[UR5_NQ];
extern const double ur5_default_ctc_kp, ur5_default_ctc_kd;
/* Default output limit per joint (N m or N): current limit x torque constant x gear ratio, 0 if unknown. */
extern const double ur5_default_u_max[UR5_NQ];
/* Adaptive computed torque (ur5_adaptive_params): Lambda (1/s) and K_D per joint placing the
 * poles at -omega, the payload estimate's gain (settling at omega / 10) and its upper bound (kg). */
extern const double ur5_default_adaptive_lambda[UR5_NQ], ur5_default_adaptive_kd[UR5_NQ];
extern const double ur5_default_adaptive_gamma, ur5_default_adaptive_theta_max;

/* ---------------------------------------------------------------- PD (I-76, IV.4, IV.8) */
typedef struct {
    double kp[UR5_NQ], kd[UR5_NQ];  /* N m/rad, N m s/rad */
    double u_max[UR5_NQ];
    int predictive;      /* 1: u = Kp e + Kd (dqd - dq); 0: u = Kp e - Kd dq (IV.5.3) */
    double filter_a;     /* low-pass a/(s+a) on the derivative term, rad/s; 0: none (IV.8) */
    double ts;           /* sample time of the block, s */
} ur5_pd_params;
typedef struct { double d[UR5_NQ]; int started; } ur5_pd_state;
void ur5_pd_defaults(ur5_pd_params *prm, double ts);
void ur5_pd_reset(ur5_pd_state *st);
/* returns UR5_OK or UR5_SATURATED; UR5_BAD_TIMING (u = 0, state unchanged)
 * when the filter is on and ts is not positive and finite */
int ur5_pd_step(const ur5_pd_params *prm, ur5_pd_state *st, const double qd[], const double dqd[],
                const double q[], const double dq[], double u[]);

/* ---------------------------------------------------------------- PID (IV.5..IV.7, Table 4.4) */
typedef struct {
    double kp[UR5_NQ], ki[UR5_NQ], kd[UR5_NQ];
    double u_max[UR5_NQ];
    int predictive;      /* as for the PD */
    double filter_a;     /* as for the PD */
    double ts;           /* sample time, s: the integral advances by e * ts */
} ur5_pid_params;
typedef struct { double integral[UR5_NQ]; double d[UR5_NQ]; int started; } ur5_pid_state;
void ur5_pid_defaults(ur5_pid_params *prm, double ts);
void ur5_pid_reset(ur5_pid_state *st);
/* Anti-windup by conditional integration: while the output is clipped the
 * integral does not grow in the direction that deepens the saturation.
 * returns UR5_OK, UR5_SATURATED, or UR5_BAD_TIMING (u = 0, state unchanged)
 * when ts is not positive and finite. */
int ur5_pid_step(const ur5_pid_params *prm, ur5_pid_state *st, const double qd[],
                 const double dqd[], const double q[], const double dq[], double u[]);

/* ------------------------------------------- digital PID (IV.11, Tustin IV.14..IV.17) */
/* Both forms discretise C(s) = kp + ki/s + kd s a/(s + a), the derivative
 * low-pass a (the N of kd s/(1 + s/N)) being optional:
 *   DIFFERENCE, s -> (1 - 1/z)/Ts (backward difference):
 *     a = 0: u(k) = kp e(k) + ki Ts sum e(i) + kd/Ts (e(k) - e(k-1))  (IV.11)
 *     a > 0: the derivative term d(k) = (d(k-1) + kd a (e(k) - e(k-1))) / (1 + a Ts)
 *   TUSTIN, s -> (2/Ts)(z - 1)/(z + 1) (bilinear):
 *     a = 0: (b0 z^2 + b1 z + b2) / (z^2 - 1) of IV.17: a pole at z = -1, so
 *            the gain grows without bound towards the Nyquist frequency;
 *     a > 0: integral i(k) = i(k-1) + ki Ts/2 (e(k) + e(k-1)),
 *            d(k) = ((2 - a Ts) d(k-1) + 2 kd a (e(k) - e(k-1))) / (2 + a Ts),
 *            pole z = (2 - a Ts)/(2 + a Ts), gain kp + kd a at the Nyquist frequency. */
#define UR5_DPID_DIFFERENCE 0
#define UR5_DPID_TUSTIN 1
typedef struct {
    double kp[UR5_NQ], ki[UR5_NQ], kd[UR5_NQ];  /* continuous-time gains */
    double u_max[UR5_NQ];
    double ts;           /* the controller's own sample time, s */
    int form;
    double filter_a;     /* derivative low-pass a/(s+a) = N, rad/s; 0 (or not > 0, or inf): none */
} ur5_dpid_params;
typedef struct {
    double e1[UR5_NQ], e2[UR5_NQ], u1[UR5_NQ], u2[UR5_NQ], sum[UR5_NQ];
    double integral[UR5_NQ], d[UR5_NQ];  /* the filtered forms' integral and derivative terms */
} ur5_dpid_state;
void ur5_dpid_reset(ur5_dpid_state *st);
/* Tustin coefficients of IV.17 for one joint: b[0] z^2 + b[1] z + b[2] over z^2 - 1. */
void ur5_tustin_pid_coefficients(double kp, double ki, double kd, double ts, double b[3]);
/* e[] = qd - q; stores the clipped output in its history (anti-windup).
 * returns UR5_OK, UR5_SATURATED, or UR5_BAD_TIMING (u = 0, state unchanged)
 * when ts is not positive and finite. */
int ur5_dpid_step(const ur5_dpid_params *prm, ur5_dpid_state *st, const double e[], double u[]);

/* ------------------------------------------------- computed torque, joint space (I-80, I-81) */
typedef struct {
    double kp[UR5_NQ], kd[UR5_NQ];  /* 1/s^2, 1/s (I-82) */
    double u_max[UR5_NQ];
    double p[UR5_NP];         /* the controller's model parameters (may differ from the plant's) */
} ur5_ctc_params;
void ur5_ctc_defaults(ur5_ctc_params *prm);
/* tau = M(q) u_q + h + g + friction, u_q = ddqd + Kd (dqd - dq) + Kp (qd - q) */
int ur5_ctc_joint_step(const ur5_ctc_params *prm, const double qd[], const double dqd[],
                       const double ddqd[], const double q[], const double dq[], double tau[]);

/* ------------------------------- adaptive computed torque (Slotine and Li 1987) */
/* The last link's ten standard parameters (pi_n, UR5_REG order: m, mx, my, mz, xx, xy, xz,
 * yy, yz, zz in its joint frame) are the nominal ones plus basis * theta, theta adapted online:
 *   e = qd - q, v = dqd + Lambda e, a = ddqd + Lambda (dqd - dq), s = v - dq,
 *   tau = M a + C(q, dq) v + g + friction(dq)       (the nominal model, Christoffel C)
 *       + Y_n(q, dq, v, a) basis theta + Kd s,
 *   theta <- clip(theta + ts Gamma basis^T Y_n^T s, theta_min, theta_max),
 * with Y_n the last link's columns of the Slotine-Li regressor, M a + C v + g = Y(q, dq, v, a) pi,
 * from the dynamic regressor by polarisation: Y(q, 0, a) + (Y(q, dq + v, 0) - Y(q, dq - v, 0)) / 4.
 * Default basis: one column, a point mass at the tool origin (theta = the payload, kg). */
#define UR5_MAX_ADAPT 10  /* adapted parameters: at most the last link's ten */
typedef struct {
    double lambda[UR5_NQ];   /* 1/s */
    double kd[UR5_NQ];       /* N m s/rad (N s/m) */
    double u_max[UR5_NQ];
    double p[UR5_NP];         /* the controller's nominal model parameters */
    int count;                  /* adapted parameters, 1..MAX_ADAPT */
    /* column j (10 entries, pi_n per unit of theta_j) at [10 * j] */
    double basis[10 * UR5_MAX_ADAPT];
    double gamma[UR5_MAX_ADAPT];       /* adaptation gains */
    double theta_min[UR5_MAX_ADAPT], theta_max[UR5_MAX_ADAPT];
    double ts;                  /* s, the sample time of the update */
} ur5_adaptive_params;
typedef struct {
    double theta[UR5_MAX_ADAPT];
} ur5_adaptive_state;
void ur5_adaptive_defaults(ur5_adaptive_params *prm);
/* theta = theta0 clipped to the bounds (the entries past count are 0) */
void ur5_adaptive_reset(const ur5_adaptive_params *prm, ur5_adaptive_state *st,
                        const double theta0[]);
/* returns UR5_OK, UR5_SATURATED (tau clipped), UR5_PROJECTED (an estimate at its bound; SATURATED
 * has priority), UR5_BAD_INPUT (tau = 0, state unchanged: an input, p or a setting not finite, count
 * outside 1..MAX_ADAPT, theta_min above theta_max) or UR5_BAD_TIMING (ts not positive). */
int ur5_adaptive_step(const ur5_adaptive_params *prm, ur5_adaptive_state *st, const double qd[],
                          const double dqd[], const double ddqd[], const double q[], const double dq[], double tau[]);

/* --------------------------- online identification: recursive least squares with forgetting */
/* The same parameters as the adaptive controller (the last link's pi_n = nominal + basis theta),
 * estimated from the measured motion and torque instead of the tracking error. Per sample k:
 *   conditioning: q, dq and tau through the same low-pass a/(s + a) (exact discretisation, so they
 *     share its lag), q_f, dq_f, tau_f; the regression pairs the motion over the last sample [k-1, k]
 *     with the torque held over it: at the midpoint q_m = (q_f(k) + q_f(k-1)) / 2, dq_m likewise,
 *     ddq_m = (dq_f(k) - dq_f(k-1)) / ts, the sample's mean acceleration, which matches the torque
 *     held over the sample to O(ts^2) (a point value at the midpoint: error ts^2 / 24 d3q/dt3);
 *   phi = Y_n(q_m, dq_m, ddq_m) basis (NQ x count), y = tau_f - tau_nominal(q_m, dq_m, ddq_m);
 *   K = P phi^T (lambda I + phi P phi^T)^-1 (Cholesky), theta += K (y - phi theta),
 *   P = (P - K phi P) / lambda_k, symmetrised, with lambda_k = max(lambda, trace(P - K phi P) / trace_max):
 *     forgetting stops where trace(P) would pass trace_max (bounded-trace RLS against wind-up when
 *     the data do not excite; the step then returns NOT_EXCITED).
 * tau is the joint torque applied over the last sample: the controller's previous command, or
 * Kt Gr times a motor current sampled with q. The low-pass is the nonlinear model's only
 * approximation (the model of filtered signals against the filtered torque): small while the
 * motion is slow against the corner a. The first step only starts the filters of q and dq (its
 * tau, held before that sample, is not used), the second the torque's; updates begin there. */
typedef struct {
    double lambda;              /* forgetting factor, (0, 1]; memory ts / (1 - lambda) */
    double p0;                  /* initial covariance P = p0 I (theta's units squared) */
    double trace_max;           /* bound of trace(P) */
    int count;                  /* estimated parameters, 1..MAX_ADAPT */
    double basis[10 * UR5_MAX_ADAPT];  /* as the adaptive controller's: column j at [10 * j] */
    double filter_a;            /* low-pass corner, rad/s; 0: none */
    double ts;                  /* s, the sample time */
    double p[UR5_NP];         /* the nominal model parameters */
} ur5_rls_params;
typedef struct {
    double theta[UR5_MAX_ADAPT];
    /* count x count, column-major, leading dimension count */
    double P[UR5_MAX_ADAPT * UR5_MAX_ADAPT];
    double qf[UR5_NQ], dqf[UR5_NQ], tauf[UR5_NQ];  /* the filters' outputs at the last sample */
    int samples;                /* samples seen since the reset, counted up to 2 */
} ur5_rls_state;
/* lambda 0.995, p0 = the square of the adaptive controller's bound, trace_max = count p0, the
 * default basis (a payload's mass at the tool), filter_a 50 rad/s, ts 1e-3, the default p */
void ur5_rls_defaults(ur5_rls_params *prm);
/* theta = theta0 (entries past count 0), P = p0 I, the filters restart */
void ur5_rls_reset(const ur5_rls_params *prm, ur5_rls_state *st, const double theta0[]);
/* One sample: theta_out (MAX_ADAPT entries, past count 0) = the estimates after it.
 * returns UR5_OK, UR5_NOT_EXCITED (the trace bound held P), UR5_BAD_INPUT (an input or a setting
 * not finite, lambda outside (0, 1], p0 or trace_max not positive, count outside 1..MAX_ADAPT, filter_a
 * negative), UR5_BAD_TIMING (ts not positive), UR5_NOT_POSITIVE (lambda I + phi P phi^T not positive
 * definite: P lost its positivity) or UR5_NOT_FINITE (the update overflowed); but for OK and
 * NOT_EXCITED the state is unchanged and theta_out holds its estimates. */
int ur5_rls_step(const ur5_rls_params *prm, ur5_rls_state *st, const double q[], const double dq[],
                     const double tau[], double theta_out[]);

/* ----------------------------------------- computed torque, task space (I-83..I-86) */
typedef struct {
    double kp[UR5_NTP], kd[UR5_NTP];
    double u_max[UR5_NQ];
    double p[UR5_NP];
    double w0;           /* manipulability below which the inverse is damped */
    double lambda_max;   /* largest damping factor (at w = 0) */
    double kd_null;      /* joint damping in the null space (redundant arms), 1/s */
} ur5_ctc_task_params;
void ur5_ctc_task_defaults(ur5_ctc_task_params *prm);
/* rd, drd, ddrd: desired tool position, velocity, acceleration, 3 entries each
 * (x, y, z; the rows x, y, z are controlled).
 * ddq = J^T (J J^T + lambda^2 I)^-1 (u_r - dJ dq) (+ null-space damping), tau = ID(q, dq, ddq).
 * returns UR5_OK, UR5_DAMPED or UR5_SATURATED (DAMPED has priority). */
int ur5_ctc_task_step(const ur5_ctc_task_params *prm, const double rd[], const double drd[],
                      const double ddrd[], const double q[], const double dq[], double tau[]);

/* ---------------------------------- computed torque, task pose (I-83..I-86 with orientation rows) */
typedef struct {
    /* per task row, in the order x, y, z, rx, ry, rz: 1/s^2 and 1/s on every row
     * (position rows act on m, orientation rows on rad; defaults: the ctc gains of I-82) */
    double kp[UR5_NPOSE], kd[UR5_NPOSE];
    double u_max[UR5_NQ];
    double p[UR5_NP];
    double w0;           /* threshold on w = sqrt(det(J_t J_t^T)) of all task rows (mixed m and rad:
                          * default 5 % of the largest w of this robot, separate from ctc_task's w0) */
    double lambda_max;   /* largest damping factor (at w = 0), one value for m and rad rows */
    double kd_null;      /* joint damping in the null space (redundant arms), 1/s */
} ur5_ctc_pose_params;
void ur5_ctc_pose_defaults(ur5_ctc_pose_params *prm);
/* Computed torque on the whole task (x, y, z, rx, ry, rz): position and orientation.
 *   rd, drd, ddrd: desired tool position, velocity, acceleration (x, y, z; m, m/s, m/s^2), 3 each;
 *     only the position task rows are used.
 *   Rd: desired tool rotation, 3 x 3 column-major (Rd[i + 3 j] = element (i, j)), 9 entries;
 *     must be a rotation (|Rd^T Rd - I|, |det Rd - 1| < 1e-6).
 *   wd, dwd: desired angular velocity and acceleration of the tool in the base frame
 *     (rad/s, rad/s^2), 3 each; only the orientation task rows are used.
 *   q, dq: joint positions and velocities; tau: NQ joint torques (forces) out.
 * Position rows i: u_i = ddrd + Kd (drd - J_p dq) + Kp (rd - r) - (dJ dq)_i   (I-84, I-86);
 * orientation rows i: u_i = dwd + Kd (wd - w) + Kp e_o - (dJ dq)_i, w = J_o dq, e_o the rotation
 * vector of Rd R^T (angle in [0, pi], well defined near pi; at exactly pi the axis sign is fixed).
 * ddq = J_t^T (J_t J_t^T + lambda^2 I)^-1 u (+ null-space damping), tau = ID(q, dq, ddq).
 * returns UR5_OK, UR5_DAMPED or UR5_SATURATED (DAMPED has priority), or
 * UR5_BAD_INPUT (tau = 0) when an input or p[] is not finite or Rd is not a rotation. */
int ur5_ctc_pose_step(const ur5_ctc_pose_params *prm, const double rd[], const double drd[],
        const double ddrd[], const double Rd[], const double wd[], const double dwd[], const double q[],
        const double dq[], double tau[]);

/* ----------------------------------------------- cascade: outer PID, inner current PI (IV.8.6) */
typedef struct {
    ur5_dpid_params outer;     /* position loop, output joint torque, e.g. ts = 1e-3 */
    double gain;                /* extra loop gain k of IV.8.7.1 (1: none) */
    double kp_i, ki_i;          /* current PI (thesis: 1 and 1000), V/A, V/(A s) */
    double ts_inner;            /* inner sample time, e.g. 1e-4 */
    double i_max[UR5_NQ];   /* current limit, A */
    double v_max[UR5_NQ];   /* voltage limit, V */
    double torque_per_amp[UR5_NQ]; /* Gr Kt, N m/A (joint torque per motor current) */
} ur5_cascade_params;
typedef struct { ur5_dpid_state outer; double i_ref[UR5_NQ]; double integral[UR5_NQ]; } ur5_cascade_state;
void ur5_cascade_defaults(ur5_cascade_params *prm);
void ur5_cascade_reset(ur5_cascade_state *st);
/* at the outer rate: current references from the position error
 * (OK, SATURATED, or BAD_TIMING with i_ref = 0 when outer.ts is unusable) */
int ur5_cascade_outer_step(const ur5_cascade_params *prm, ur5_cascade_state *st, const double e[]);
/* at the inner rate: voltages from the measured currents
 * (OK, SATURATED, or BAD_TIMING with voltage = 0 when ts_inner is unusable) */
int ur5_cascade_inner_step(const ur5_cascade_params *prm, ur5_cascade_state *st,
                           const double current[], double voltage[]);

/* -------------------------------------------------------------- trajectories (I.4) */
/* Quintic with six boundary conditions (I-68, I-69): c[0] + c[1] t + ... + c[5] t^5. */
void ur5_quintic_coefficients(double x0, double v0, double a0, double xf, double vf, double af,
                              double tf, double c[6]);
void ur5_polynomial_eval(const double c[6], double t, double *x, double *v, double *a);

/* Fourth-order blends and a straight line (I.4.1, Fig. 1.12): from rest at x0
 * to rest at xf in tf, blend half-period delta (needs 0 < 4 delta <= tf).
 * blend_init returns OK, BAD_INPUT (x0 or xf not finite) or BAD_TIMING. */
typedef struct { double x0, xf, tf, delta, velocity; double start[6], end[6]; } ur5_blend;
int ur5_blend_init(ur5_blend *b, double x0, double xf, double tf, double delta);
void ur5_blend_eval(const ur5_blend *b, double t, double *x, double *v, double *a);

/* Joint-space trajectory: one blend per joint, started at time t0 (holds before and after).
 * joint_traj_start returns OK, BAD_INPUT (a position not finite) or BAD_TIMING; it
 * changes the motion only when it returns OK (all joints or none), else only status.
 * joint_traj_eval reads the last motion started with OK: do not call it before one. */
typedef struct { ur5_blend joint[UR5_NQ]; double t0; int status; } ur5_joint_traj;
int ur5_joint_traj_start(ur5_joint_traj *tr, double t0, const double q_start[],
                         const double q_goal[], double tf, double delta);
void ur5_joint_traj_eval(const ur5_joint_traj *tr, double t, double qd[], double dqd[],
                         double ddqd[]);

/* Free trajectory (IV.4 a): joint-space motion between the IK solutions of two tool
 * positions (branch as in ur5_ik_closed_form or -1 for the nearest, or numeric IK
 * from q_hint). Returns OK, UNREACHABLE, BAD_INPUT (a bad branch, a non-finite
 * position, hint or p), NOT_FINITE or BAD_TIMING. */
int ur5_free_traj_start(ur5_joint_traj *tr, double t0, const double r_start[3],
                        const double r_goal[3], double tf, double delta, int branch,
                        const double q_hint[], const double p[]);

/* Via points: quintic segments through n points (q[k*NQ + i] at times t[k]), velocities
 * at inner points by the average-slope rule (0 where the slope changes sign), zero
 * acceleration at every point: position, velocity and acceleration are continuous. */
typedef struct { int count; double t[UR5_MAX_VIA]; double c[UR5_MAX_VIA][UR5_NQ][6]; double t0; } ur5_via_traj;
/* returns OK; BAD_INPUT (count outside 2..MAX_VIA, a non-finite position) or
 * BAD_TIMING (times not finite and strictly increasing). */
int ur5_via_traj_start(ur5_via_traj *tr, double t0, int count, const double t[], const double q[]);
void ur5_via_traj_eval(const ur5_via_traj *tr, double t, double qd[], double dqd[], double ddqd[]);

/* Excitation trajectory (identification; Swevers et al. 1997): per joint a finite Fourier
 * series of period T, w = 2 pi / T, harmonics l = 1..L,
 *   qd_i(t) = q0_i + sum_l a_il / (w l) sin(w l t) - b_il / (w l) cos(w l t),
 * with t counted from the start (t0) and taken modulo T. a and b hold
 * a_il at [i * MAX_HARMONICS + l - 1] (rad/s or m/s); the entries past L are not read.
 * Returns OK, BAD_INPUT (L outside 1..MAX_HARMONICS, a non-finite q0, a or b) or
 * BAD_TIMING (T not positive and finite); after a failed start it holds nothing: do not
 * call fourier_traj_eval. */
typedef struct {
    double t0, period;
    int harmonics;
    double q0[UR5_NQ], a[UR5_NQ * UR5_MAX_HARMONICS], b[UR5_NQ * UR5_MAX_HARMONICS];
} ur5_fourier_traj;
int ur5_fourier_traj_start(ur5_fourier_traj *tr, double t0, double period, int harmonics,
                               const double q0[], const double a[], const double b[]);
void ur5_fourier_traj_eval(const ur5_fourier_traj *tr, double t, double qd[], double dqd[],
                           double ddqd[]);

/* Imposed trajectory (IV.4 b): the tool follows a straight line or a circular arc with
 * the blend profile on its path parameter; IK at every sample, nearest to the previous
 * solution, dq = J^-1 dr, ddq = J^-1 (ddr - dJ dq). */
#define UR5_PATH_LINE 0
#define UR5_PATH_CIRCLE 1
typedef struct {
    int kind;
    double r0[3], rf[3];                 /* line end points */
    double center[3], u[3], v[3];        /* circle: r = center + radius (cos a u + sin a v) */
    double radius, angle0, sweep;
    ur5_blend s;                      /* path parameter 0 -> 1 */
    double t0;
    double q_prev[UR5_NQ];
    double p[UR5_NP];
    int status;
} ur5_task_traj;
int ur5_line_traj_start(ur5_task_traj *tr, double t0, const double r0[3], const double rf[3],
                        double tf, double delta, const double q_start[], const double p[]);
int ur5_circle_traj_start(ur5_task_traj *tr, double t0, const double center[3],
                          const double axis[3], const double r_start[3], double sweep, double tf,
                          double delta, const double q_start[], const double p[]);
/* The starts return OK, BAD_INPUT (a non-finite point, q_start or p; a zero axis or a
 * start on it) or BAD_TIMING. task_traj_step advances the IK state; returns UR5_OK,
 * UR5_DAMPED (near-singular inverse) or an IK status (qd holds the last solution, at
 * rest). After a failed start it returns that status and holds the start: qd = q_start,
 * rd = the start point, velocities and accelerations 0. */
int ur5_task_traj_step(ur5_task_traj *tr, double t, double qd[], double dqd[], double ddqd[],
                       double rd[3], double drd[3], double ddrd[3]);

#ifdef __cplusplus
}
#endif

#endif /* UR5_BLOCKS_H */
