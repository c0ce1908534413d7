/* harness.c: robogen's fixed-step simulation harness.
 *
 * Runs a robot's generated S-functions (trajectory -> controller -> plant)
 * through the SimStruct shim, like Simulink's fixed-step, single-tasking
 * mode of the thesis (Table 2.1): a base step dt, every discrete block at
 * an integer multiple of it with zero-order hold in between, and the plant
 * integrated by ode1 (explicit Euler), ode2 (Heun) or ode4 (classical RK4).
 *
 * Between controller and plant sits the drive chain: saturation, the
 * torque-to-current-to-voltage conversion of the amplifier, and an optional
 * PWM stage (triangular carrier compared with the duty, H-bridge sign).
 * A voltage event changes the H-bridge's supply: the bridge switches the
 * perturbed supply with the command's sign, so it scales the applied
 * voltage and never reverses it (see drive_chain()).
 * Measurements pass through an optional encoder quantiser; velocities are
 * then differences at the controller's rate. An optional current sensor
 * (the `sensor` line) samples the motor currents with the encoder, at the
 * controller's rate and before its new command (as a board's ADC at the start
 * of the control interrupt), adds seeded Gaussian noise and quantises them;
 * the log then carries the measured positions qm and currents im. Unmodelled
 * plant friction (`plant_friction`) acts as a joint torque on the plant only.
 * An optional RLS estimator (the `rls` line) runs beside the controller at
 * its rate on the measured q and dq and the torque held over the last sample
 * (the command, or the sensed current times Kt Gr); the log then carries its
 * estimates rls1..rlsk.
 *
 * Every block's dialog parameters are passed at the positions the binding
 * <robot>_harness.h defines (H_<BLOCK>_P_<PARAM>, H_<BLOCK>_NPARAMS), and
 * the drive constants are read at its column offsets (H_DRIVE_*); both
 * are generated from their single sources, never written here.
 *
 * Usage: harness CONFIG LOG  (run by `python -m generator sim`)
 * The config is one "key values..." per line; see read_config(). LOG is the
 * path of the CSV log, taken whole from the command line (never parsed, so
 * spaces, quotes and non-ASCII characters are kept). The loop keeps the
 * log's rows as doubles (csv_log.h) and their text is written when the
 * buffer is full and when the run ends, on every exit path (atexit), with
 * the bytes fprintf would have written. Exit status:
 * 0 done, 2 bad configuration, 3 the simulation diverged (log kept up to
 * that point), 4 a block reported an error, 5 a joint's tracking error
 * |qd - q| exceeded max_tracking_error (log kept up to that step), 6 a
 * joint left its position limits and the configuration asked to stop there
 * (stop_at_limits 1; log kept up to that point). The summary on stdout
 * (exit 0 and 6) names the first joint that left its limits, if any.
 *
 * Build: cc -std=c99 -DSL_LITE -DH_BINDING='"<robot>_harness.h"' -Isfunctions
 *        -Igenerated/<robot> sfunctions/harness.c generated/<robot>/[s]*.c -lm
 */
#ifndef _POSIX_C_SOURCE /* an includer (rt_runner.c) may ask for more */
#define _POSIX_C_SOURCE 199309L /* clock_gettime(CLOCK_MONOTONIC): the loop's wall time */
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>
#include <time.h>

#include H_BINDING
#include "robogen_numeric.h" /* beside the binding, in every robot folder */

/* The log (open_log(), log_row()) is the harness' own, and a library's that
 * defines HARNESS_LIBRARY_LOG too (sfunctions/rt_runner.c records its runs). */
#if !defined(HARNESS_LIBRARY) || defined(HARNESS_LIBRARY_LOG)
#define HARNESS_LOG 1
#include "csv_log.h"        /* the buffered log, beside this file */
#endif

/* Built with -DHARNESS_LIBRARY the file is the simulation core of another
 * translation unit (sfunctions/fmu_fmi2.c includes it): no main, no log, and
 * an error ends the call through harness_exit(), which the includer defines
 * (it returns to the caller instead of ending the process). */
#ifdef HARNESS_LIBRARY
static void harness_exit(int code);
#else
#define harness_exit exit
#endif

#define MAX_EVENTS 32
#define MAX_LINE 4096
/* default bound of the number of base steps (the config's max_steps) */
#define DEFAULT_MAX_STEPS 1e8
/* largest value a whole-number setting may have: far inside int and long */
#define MAX_WHOLE 1e9
#define EXIT_JOINT_LIMIT 6
/* most carrier periods one event-stepped step spans (the scenario's MAX_PWM_PERIODS) */
#define PWM_MAX_PERIODS 64
/* most sub-intervals of one event-stepped step: two switching instants per
 * joint and period, one more period for the step's phase, and the step's end */
#define PWM_MAX_SUBS (2 * H_NQ * (PWM_MAX_PERIODS + 2) + 1)

typedef struct {
    double t_on, t_off; /* the event acts for t_on <= t < t_off */
    int joint;          /* -1: every joint */
    double value;
    int voltage;        /* 0: joint torque (N m), 1: H-bridge supply change (V) */
} torque_event;

typedef struct {
    double t;
    int index;
    double value;
} param_event;

typedef struct {
    double dt, t_end;
    int solver; /* 1, 2, 4 */
    int log_every;
    char controller[32];
    double ctrl_ts;
    double kp[H_NQ], ki[H_NQ], kd[H_NQ], umax[H_NQ];
    int predictive;
    double filter_a;
    double ctrl_p[H_NP];
    char trajectory[32];
    double traj_ts, tf, delta;
    double start[3], goal[3];
    double center[3], axis[3], sweep;
    double via_count, via_times[16], via_points[16 * H_NQ];
    double fourier_period, fourier_harmonics; /* the excitation trajectory */
    double fourier_q0[H_NQ], fourier_a[H_MAX_HARMONICS * H_NQ], fourier_b[H_MAX_HARMONICS * H_NQ];
    int branch;
    double q_start[H_NQ];
    double plant_p[H_NP];
    int drive; /* 0 ideal torque, 1 current amplifier, 2 voltage (+ PWM) */
    double q0[H_NQ], dq0[H_NQ];
    double pwm_frequency, pwm_voltage;
    int pwm_events; /* 1: each step split at the carrier's switching instants (pwm_schedule()) */
    double encoder_counts, encoder_gear;
    int has_sensor;                         /* the current sensor and the measured columns of the log */
    double current_noise, current_quantum;  /* A: standard deviation, quantum (0: none) */
    double sensor_seed;
    double friction_viscous[H_NQ], friction_coulomb[H_NQ]; /* plant only: N m s/rad (N s/m), N m (N) */
    double max_abs_q, max_abs_dq;
    double max_tracking_error; /* rad; > 0: stop (exit 5) when any |qd - q| exceeds it */
    double dpid_form;
    double ctc_w0, ctc_lambda, ctc_kd_null;
    double orientation[9]; /* ctc_pose: the desired tool rotation, 3 x 3 column-major */
    int has_orientation;
    double cascade_gain, cascade_kp_i, cascade_ki_i, cascade_ts_in;
    int adapt_k;        /* the adaptive controller: estimates, their basis, gains and bounds */
    double adapt_count;
    double adapt_basis[10 * H_MAX_ADAPT], adapt_gamma[H_MAX_ADAPT];
    double adapt_theta0[H_MAX_ADAPT], adapt_min[H_MAX_ADAPT], adapt_max[H_MAX_ADAPT];
    int rls_k;          /* the RLS estimator beside the controller: estimates (0: none), settings */
    double rls_count, rls_lambda, rls_p0, rls_trace_max, rls_filter_a;
    int rls_current;    /* 1: its torque is Kt Gr times the sensed current, 0: the held command */
    double rls_basis[10 * H_MAX_ADAPT], rls_theta0[H_MAX_ADAPT];
    double i_max_override; /* > 0: replaces the drives' current limit */
    double max_steps;      /* most base steps: t_end / dt may not exceed it */
    double q_lower[H_NQ], q_upper[H_NQ]; /* joint position limits, watched each step */
    int has_limits, stop_at_limits;
    torque_event torque[MAX_EVENTS];
    int n_torque;
    param_event params[MAX_EVENTS];
    int n_params;
} config;

typedef struct {
    const sl_methods *m;
    SimStruct S;
    mxArray arrays[SL_MAX_PARAMS];
    int ratio[SL_MAX_SAMPLE_TIMES]; /* sample periods in base steps (0: continuous) */
    int phase[SL_MAX_SAMPLE_TIMES]; /* the step's place in each period: step % ratio (hits()) */
} block;

static void fail(int code, const char *message)
{
    fprintf(stderr, "harness: %s\n", message);
    harness_exit(code);
}

static int read_vector(char *rest, double *out, int n)
{
    int i;
    char *token = strtok(rest, " \t\r\n");
    for (i = 0; i < n; ++i) {
        char *end;
        if (token == NULL) {
            return 0;
        }
        out[i] = strtod(token, &end);
        if (*end != '\0' || !isfinite(out[i])) {
            return 0;
        }
        token = strtok(NULL, " \t\r\n");
    }
    return token == NULL;
}

/* one whole number in [low, high] (|bounds| <= MAX_WHOLE, so the cast is defined) */
static int read_whole(char *rest, int *out, double low, double high)
{
    double value;
    if (!read_vector(rest, &value, 1) || value != floor(value) || value < low || value > high) {
        return 0;
    }
    *out = (int)value;
    return 1;
}

/* an event's four numbers; its joint (-1: every joint) must be a joint */
static int read_event(char *rest, torque_event *e, int voltage)
{
    double tmp[4];
    if (!read_vector(rest, tmp, 4) || tmp[2] != floor(tmp[2]) || tmp[2] < -1.0 || tmp[2] >= H_NQ) {
        return 0;
    }
    e->t_on = tmp[0];
    e->t_off = tmp[1];
    e->joint = (int)tmp[2];
    e->value = tmp[3];
    e->voltage = voltage;
    return 1;
}

static void read_config(const char *path, config *c)
{
    char line[MAX_LINE];
    FILE *f = fopen(path, "r");
    int i, number = 0;
    if (f == NULL) {
        fail(2, "cannot open the configuration file");
    }
    memset(c, 0, sizeof(*c));
    c->solver = 1;
    c->log_every = 1;
    c->branch = -1;
    c->max_abs_q = 1e3;
    c->max_abs_dq = 1e4;
    c->max_steps = DEFAULT_MAX_STEPS;
    strcpy(c->controller, "pid");
    strcpy(c->trajectory, "free");
    for (i = 0; i < H_NP; ++i) {
        c->ctrl_p[i] = c->plant_p[i] = h_default_params[i];
    }
    while (fgets(line, sizeof line, f) != NULL) {
        char key[64], *rest;
        int ok = 1;
        double tmp[4];
        ++number;
        if (line[0] == '#' || line[0] == '\n') {
            continue;
        }
        if (sscanf(line, "%63s", key) != 1) {
            continue;
        }
        rest = line + strlen(key);
        while (*rest == ' ' || *rest == '\t') {
            ++rest;
        }
        if (!strcmp(key, "dt")) ok = read_vector(rest, &c->dt, 1);
        else if (!strcmp(key, "t_end")) ok = read_vector(rest, &c->t_end, 1);
        else if (!strcmp(key, "solver")) ok = read_whole(rest, &c->solver, 1, 4);
        else if (!strcmp(key, "log_every")) ok = read_whole(rest, &c->log_every, 1, MAX_WHOLE);
        else if (!strcmp(key, "max_steps")) ok = read_vector(rest, &c->max_steps, 1) && c->max_steps >= 1.0;
        else if (!strcmp(key, "controller")) { ok = sscanf(rest, "%31s", c->controller) == 1; }
        else if (!strcmp(key, "ctrl_ts")) ok = read_vector(rest, &c->ctrl_ts, 1);
        else if (!strcmp(key, "kp")) ok = read_vector(rest, c->kp, H_NQ);
        else if (!strcmp(key, "ki")) ok = read_vector(rest, c->ki, H_NQ);
        else if (!strcmp(key, "kd")) ok = read_vector(rest, c->kd, H_NQ);
        else if (!strcmp(key, "umax")) ok = read_vector(rest, c->umax, H_NQ);
        else if (!strcmp(key, "predictive")) { ok = read_vector(rest, tmp, 1); c->predictive = tmp[0] != 0.0; }
        else if (!strcmp(key, "filter_a")) ok = read_vector(rest, &c->filter_a, 1);
        else if (!strcmp(key, "ctrl_p")) ok = read_vector(rest, c->ctrl_p, H_NP);
        else if (!strcmp(key, "trajectory")) { ok = sscanf(rest, "%31s", c->trajectory) == 1; }
        else if (!strcmp(key, "traj_ts")) ok = read_vector(rest, &c->traj_ts, 1);
        else if (!strcmp(key, "tf")) ok = read_vector(rest, &c->tf, 1);
        else if (!strcmp(key, "delta")) ok = read_vector(rest, &c->delta, 1);
        else if (!strcmp(key, "start")) ok = read_vector(rest, c->start, 3);
        else if (!strcmp(key, "goal")) ok = read_vector(rest, c->goal, 3);
        else if (!strcmp(key, "center")) ok = read_vector(rest, c->center, 3);
        else if (!strcmp(key, "axis")) ok = read_vector(rest, c->axis, 3);
        else if (!strcmp(key, "sweep")) ok = read_vector(rest, &c->sweep, 1);
        else if (!strcmp(key, "via_count")) ok = read_vector(rest, &c->via_count, 1); /* the via block checks it */
        else if (!strcmp(key, "via_times")) ok = read_vector(rest, c->via_times, 16);
        else if (!strcmp(key, "via_points")) ok = read_vector(rest, c->via_points, 16 * H_NQ);
        else if (!strcmp(key, "fourier")) {  /* the block checks the period and the harmonics */
            ok = read_vector(rest, tmp, 2);
            c->fourier_period = tmp[0];
            c->fourier_harmonics = tmp[1];
        }
        else if (!strcmp(key, "fourier_q0")) ok = read_vector(rest, c->fourier_q0, H_NQ);
        else if (!strcmp(key, "fourier_a")) ok = read_vector(rest, c->fourier_a, H_MAX_HARMONICS * H_NQ);
        else if (!strcmp(key, "fourier_b")) ok = read_vector(rest, c->fourier_b, H_MAX_HARMONICS * H_NQ);
        else if (!strcmp(key, "sensor")) {
            ok = read_vector(rest, tmp, 3) && tmp[0] >= 0.0 && tmp[1] >= 0.0 && tmp[2] >= 0.0 &&
                 tmp[2] == floor(tmp[2]) && tmp[2] <= MAX_WHOLE;
            c->current_noise = tmp[0];
            c->current_quantum = tmp[1];
            c->sensor_seed = tmp[2];
            c->has_sensor = ok;
        }
        else if (!strcmp(key, "plant_friction")) {
            double f[2 * H_NQ];
            ok = read_vector(rest, f, 2 * H_NQ);
            for (i = 0; ok && i < H_NQ; ++i) {
                c->friction_viscous[i] = f[i];
                c->friction_coulomb[i] = f[H_NQ + i];
            }
        }
        else if (!strcmp(key, "branch")) ok = read_whole(rest, &c->branch, -1, 1000);
        else if (!strcmp(key, "q_start")) ok = read_vector(rest, c->q_start, H_NQ);
        else if (!strcmp(key, "plant_p")) ok = read_vector(rest, c->plant_p, H_NP);
        else if (!strcmp(key, "drive")) ok = read_whole(rest, &c->drive, 0, 2);
        else if (!strcmp(key, "q0")) ok = read_vector(rest, c->q0, H_NQ);
        else if (!strcmp(key, "dq0")) ok = read_vector(rest, c->dq0, H_NQ);
        else if (!strcmp(key, "pwm")) { ok = read_vector(rest, tmp, 2); c->pwm_frequency = tmp[0]; c->pwm_voltage = tmp[1]; }
        else if (!strcmp(key, "pwm_events")) ok = read_whole(rest, &c->pwm_events, 0, 1);
        else if (!strcmp(key, "encoder")) { ok = read_vector(rest, tmp, 2); c->encoder_counts = tmp[0]; c->encoder_gear = tmp[1]; }
        else if (!strcmp(key, "dpid_form")) ok = read_vector(rest, &c->dpid_form, 1);
        else if (!strcmp(key, "ctc_task")) { ok = read_vector(rest, tmp, 3); c->ctc_w0 = tmp[0]; c->ctc_lambda = tmp[1]; c->ctc_kd_null = tmp[2]; }
        else if (!strcmp(key, "orientation")) { ok = read_vector(rest, c->orientation, 9); c->has_orientation = 1; }
        else if (!strcmp(key, "cascade")) { ok = read_vector(rest, tmp, 4); c->cascade_gain = tmp[0]; c->cascade_kp_i = tmp[1]; c->cascade_ki_i = tmp[2]; c->cascade_ts_in = tmp[3]; }
        else if (!strcmp(key, "current_limit")) ok = read_vector(rest, &c->i_max_override, 1);
        else if (!strcmp(key, "adaptive")) {
            ok = read_whole(rest, &c->adapt_k, 1, H_MAX_ADAPT);
            c->adapt_count = c->adapt_k; /* the block's COUNT parameter */
        }
        else if (!strcmp(key, "adaptive_basis")) ok = read_vector(rest, c->adapt_basis, 10 * H_MAX_ADAPT);
        else if (!strcmp(key, "adaptive_gamma")) ok = read_vector(rest, c->adapt_gamma, H_MAX_ADAPT);
        else if (!strcmp(key, "adaptive_theta0")) ok = read_vector(rest, c->adapt_theta0, H_MAX_ADAPT);
        else if (!strcmp(key, "adaptive_min")) ok = read_vector(rest, c->adapt_min, H_MAX_ADAPT);
        else if (!strcmp(key, "adaptive_max")) ok = read_vector(rest, c->adapt_max, H_MAX_ADAPT);
        else if (!strcmp(key, "rls")) {  /* k lambda p0 trace_max filter_a torque (0 command, 1 current) */
            double r[6];
            ok = read_vector(rest, r, 6) && r[0] >= 1.0 && r[0] <= H_MAX_ADAPT && r[0] == floor(r[0]) &&
                 (r[5] == 0.0 || r[5] == 1.0); /* the block checks the others */
            c->rls_k = ok ? (int)r[0] : 0;
            c->rls_count = r[0];
            c->rls_lambda = r[1];
            c->rls_p0 = r[2];
            c->rls_trace_max = r[3];
            c->rls_filter_a = r[4];
            c->rls_current = r[5] == 1.0;
        }
        else if (!strcmp(key, "rls_basis")) ok = read_vector(rest, c->rls_basis, 10 * H_MAX_ADAPT);
        else if (!strcmp(key, "rls_theta0")) ok = read_vector(rest, c->rls_theta0, H_MAX_ADAPT);
        else if (!strcmp(key, "bounds")) { ok = read_vector(rest, tmp, 2); c->max_abs_q = tmp[0]; c->max_abs_dq = tmp[1]; }
        else if (!strcmp(key, "max_tracking_error")) ok = read_vector(rest, &c->max_tracking_error, 1) && c->max_tracking_error >= 0.0;
        else if (!strcmp(key, "q_lower")) { ok = read_vector(rest, c->q_lower, H_NQ); c->has_limits = 1; }
        else if (!strcmp(key, "q_upper")) { ok = read_vector(rest, c->q_upper, H_NQ); c->has_limits = 1; }
        else if (!strcmp(key, "stop_at_limits")) ok = read_whole(rest, &c->stop_at_limits, 0, 1);
        else if (!strcmp(key, "torque_event") || !strcmp(key, "voltage_event")) {
            ok = c->n_torque < MAX_EVENTS && read_event(rest, &c->torque[c->n_torque], key[0] == 'v');
            c->n_torque += ok;
        } else if (!strcmp(key, "param_event")) {
            ok = c->n_params < MAX_EVENTS && read_vector(rest, tmp, 3) && tmp[1] == floor(tmp[1]) && tmp[1] >= 0.0 &&
                 tmp[1] < H_NP;
            if (ok) {
                param_event *e = &c->params[c->n_params++];
                e->t = tmp[0];
                e->index = (int)tmp[1];
                e->value = tmp[2];
            }
        } else {
            ok = 0;
        }
        if (!ok) {
            fprintf(stderr, "harness: %s line %d: bad value for '%s'\n", path, number, key);
            fclose(f);
            harness_exit(2);
        }
    }
    fclose(f);
    if (!(c->dt > 0.0) || !(c->t_end > 0.0) || (c->solver != 1 && c->solver != 2 && c->solver != 4)) {
        fail(2, "dt and t_end must be positive and solver 1, 2 or 4");
    }
    if (!(c->t_end / c->dt <= c->max_steps) || !(c->t_end / c->dt <= 1e15)) {
        fprintf(stderr, "harness: t_end / dt = %g steps exceeds max_steps %g\n", c->t_end / c->dt, c->max_steps);
        harness_exit(2);
    }
    if (c->pwm_events && !(c->drive == 2 && c->pwm_voltage > 0.0 && c->pwm_frequency > 0.0)) {
        fail(2, "pwm_events needs drive 2 and a switching pwm (frequency > 0)");
    }
    if (c->pwm_events && !(c->dt * c->pwm_frequency <= PWM_MAX_PERIODS)) {
        fail(2, "an event-stepped PWM step may span at most 64 carrier periods");
    }
    for (i = 0; i < c->n_torque; ++i) {
        if (c->torque[i].voltage && !(c->drive == 2 && c->pwm_voltage > 0.0)) {
            fail(2, "a voltage event changes the H-bridge supply: it needs drive 2 and pwm");
        }
    }
}

static void set_param(block *b, int index, const double *values, size_t n)
{
    b->arrays[index].pr = values;
    b->arrays[index].n = n;
    b->S.params[index] = &b->arrays[index];
}

static int period_ratio(double period, double dt, const char *what)
{
    double r = period / dt;
    int k = r >= 0.5 && r <= MAX_WHOLE ? (int)floor(r + 0.5) : 0; /* never an out-of-range cast */
    if (k < 1 || fabs(r - k) > 1e-9 * r) {
        fprintf(stderr, "harness: the %s sample time %g is not a multiple of dt %g\n", what, period, dt);
        harness_exit(2);
    }
    return k;
}

/* nparams: the block's H_<BLOCK>_NPARAMS; every one must have been set */
static void init_block(block *b, const sl_methods *m, int nparams, double dt)
{
    int k;
    for (k = 0; k < nparams; ++k) {
        if (b->S.params[k] == NULL) {
            fprintf(stderr, "harness: %s: dialog parameter %d was not set\n", m->name, k);
            harness_exit(4);
        }
    }
    b->m = m;
    b->S.name = m->name;
    b->S.num_params = nparams;
    m->initialize_sizes(&b->S);
    if (b->S.error == NULL) {
        m->initialize_sample_times(&b->S);
    }
    if (b->S.error != NULL) {
        fprintf(stderr, "harness: %s: %s\n", m->name, b->S.error);
        harness_exit(4);
    }
    for (k = 0; k < b->S.num_sample_times; ++k) {
        b->ratio[k] = b->S.period[k] > 0.0 ? period_ratio(b->S.period[k], dt, m->name) : 0;
    }
}

/* Mark the sample hits of a block at the next base step (called once a
 * step, from step 0 on: the phases count the steps, step % ratio without
 * the division); returns whether any. */
static int hits(block *b)
{
    int k, any = 0;
    for (k = 0; k < b->S.num_sample_times; ++k) {
        b->S.hit[k] = b->ratio[k] == 0 || b->phase[k] == 0;
        any |= b->S.hit[k];
        if (++b->phase[k] >= b->ratio[k]) {
            b->phase[k] = 0;
        }
    }
    return any;
}

static void connect(block *b, int port, const double *source)
{
    int i;
    for (i = 0; i < b->S.in_width[port]; ++i) {
        b->S.in_ptrs[port][i] = source + i;
    }
}

static void check(const block *b)
{
    if (b->S.error != NULL) {
        fprintf(stderr, "harness: %s at t = %.6f s: %s\n", b->m->name, b->S.t, b->S.error);
        harness_exit(b->S.error && strstr(b->S.error, "diverged") ? 3 : 4);
    }
}

static void start(block *b)
{
    if (b->m->start != NULL) {
        b->m->start(&b->S);
    }
    check(b);
}

static void outputs(block *b, double t)
{
    b->S.t = t;
    b->m->outputs(&b->S, 0);
    check(b);
}

static void update(block *b, double t)
{
    b->S.t = t;
    if (b->m->update != NULL) {
        b->m->update(&b->S, 0);
    }
    check(b);
}

/* plant derivative at state x (the inputs are held) */
static void derivative(block *plant, const double *x, double *dx, int n)
{
    memcpy(plant->S.x, x, (size_t)n * sizeof(double));
    plant->m->derivatives(&plant->S);
    check(plant);
    memcpy(dx, plant->S.dx, (size_t)n * sizeof(double));
}

static void integrate(block *plant, int solver, double dt)
{
    const int n = plant->S.num_cont;
    double x0[SL_MAX_STATES], k1[SL_MAX_STATES], k2[SL_MAX_STATES], k3[SL_MAX_STATES], k4[SL_MAX_STATES];
    double tmp[SL_MAX_STATES];
    int i;
    if (solver == 1) { /* the derivative at the state itself: no copies */
        plant->m->derivatives(&plant->S);
        check(plant);
        for (i = 0; i < n; ++i) {
            plant->S.x[i] += dt * plant->S.dx[i];
        }
        return;
    }
    memcpy(x0, plant->S.x, (size_t)n * sizeof(double));
    derivative(plant, x0, k1, n);
    if (solver == 2) {
        for (i = 0; i < n; ++i) {
            tmp[i] = x0[i] + dt * k1[i];
        }
        derivative(plant, tmp, k2, n);
        for (i = 0; i < n; ++i) {
            plant->S.x[i] = x0[i] + 0.5 * dt * (k1[i] + k2[i]);
        }
        return;
    }
    for (i = 0; i < n; ++i) {
        tmp[i] = x0[i] + 0.5 * dt * k1[i];
    }
    derivative(plant, tmp, k2, n);
    for (i = 0; i < n; ++i) {
        tmp[i] = x0[i] + 0.5 * dt * k2[i];
    }
    derivative(plant, tmp, k3, n);
    for (i = 0; i < n; ++i) {
        tmp[i] = x0[i] + dt * k3[i];
    }
    derivative(plant, tmp, k4, n);
    for (i = 0; i < n; ++i) {
        plant->S.x[i] = x0[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

static double quantise(double value, double quantum)
{
    return quantum > 0.0 ? quantum * floor(value / quantum + 0.5) : value;
}

/* triangular carrier in [0, 1] with the PWM frequency */
static double carrier(double t, double frequency)
{
    double phase = t * frequency - floor(t * frequency);
    return phase < 0.5 ? 2.0 * phase : 2.0 - 2.0 * phase;
}

/* ------------------------------------------------------------------ the run */

/* Everything one run owns. It lives in static storage: the blocks' dialog
 * parameters and input ports point into it for the whole run. */
typedef struct {
    config c;
    block plant, traj, ctrl;
    block est;    /* the RLS estimator (rls line), at the controller's rate */
    int has_rls;
    double rls_tau[H_NQ]; /* its torque input: the one held over the last sample */
    int has_ctrl; /* 0: controller none, the plant runs open loop */
    int cascade;  /* the cascade controller: voltage out, its own status port */
    /* dialog parameters the configuration holds as integers or as defaults */
    double mode_value, branch_value, traj_ts, ctrl_ts, predictive_value;
    double constants[H_DRIVE_COLUMNS * H_NQ]; /* the plant's drive constants */
    double cascade_imax[H_NQ], cascade_vmax[H_NQ], cascade_tpa[H_NQ];
    double quantum; /* encoder angle quantum (rad); 0: no encoder */
    int pose;       /* the ctc_pose controller: its orientation error is logged */
    int adaptive;   /* the adaptive controller: its estimates are logged */
    int task;       /* ctc_task or ctc_pose: tracking is the tool's, |rd - r| (and the orientation) */
    double zero3[3]; /* the pose controller's desired angular velocity and acceleration */
    /* signals between the blocks */
    double trigger, goal[3], duration;
    double q_meas[H_NQ], dq_meas[H_NQ], q_prev_meas[H_NQ];
    double i_meas[H_NQ];  /* the current sensor's last samples (A) */
    uint64_t noise_state; /* the sensor noise generator (splitmix64) */
    double command[H_NQ], disturbance[H_NQ], v_disturbance[H_NQ], torque_cmd[H_NQ], voltage[H_NQ];
    double v_sum[H_NQ]; /* the bridge's output summed over the steps since the last log row */
    /* the event-stepped bridge (pwm_events): each joint's duty and on-level (V)
     * of the step, and the step's sub-intervals (s) with their applied voltages */
    double duty[H_NQ], level[H_NQ];
    double sub_h[PWM_MAX_SUBS], sub_v[PWM_MAX_SUBS * H_NQ];
    int n_sub;
    long v_count;
#ifdef HARNESS_LOG
    csv_log log; /* its rows as doubles until the buffer is full or the run ends */
#endif
    /* the first time a joint left its position limits: 1 + its index (0: never) */
    int limit_joint;
    double limit_t, limit_value;
    double state_bound[SL_MAX_STATES]; /* |x_i| beyond it (or a NaN): the run diverged */
    int has_disturbance; /* plant friction or torque or voltage events: apply_events() works each step */
    double per_amp[H_NQ], kb_gr[H_NQ]; /* the drive's Gr Kt (N m/A) and Kb Gr (V s/rad) per joint */
    int log_phase; /* step % log_every, counted */
    int ctrl_hit, traj_hit, est_hit; /* the sample hits of the present step (step_outputs()) */
} simulation;

/* drive constant `column` (H_DRIVE_*) of joint i */
static double drive_constant(const simulation *s, int column, int i)
{
    return s->constants[column * H_NQ + i];
}

/* the drive constants of the plant's parameters, and the signals at rest */
static void setup_drive(simulation *s)
{
    int i;
    h_drive_constants(s->c.plant_p, s->constants);
    if (s->c.i_max_override > 0.0) {
        for (i = 0; i < H_NQ; ++i) {
            s->constants[H_DRIVE_I_MAX * H_NQ + i] = s->c.i_max_override;
        }
    }
    for (i = 0; i < 3; ++i) {
        s->goal[i] = s->c.goal[i];
    }
    for (i = 0; i < H_NQ; ++i) {
        s->command[i] = s->disturbance[i] = s->torque_cmd[i] = 0.0;
    }
    s->has_disturbance = s->c.n_torque > 0;
    for (i = 0; i < H_NQ; ++i) {
        s->v_disturbance[i] = 0.0;
        s->has_disturbance |= s->c.friction_viscous[i] != 0.0 || s->c.friction_coulomb[i] != 0.0;
        s->per_amp[i] = drive_constant(s, H_DRIVE_GR, i) * drive_constant(s, H_DRIVE_KT, i);
        s->kb_gr[i] = drive_constant(s, H_DRIVE_KB, i) * drive_constant(s, H_DRIVE_GR, i);
    }
    s->noise_state = (uint64_t)s->c.sensor_seed;
    if (s->c.encoder_counts > 0.0) {
        s->quantum = 2.0 * ROBOGEN_PI / (s->c.encoder_counts * s->c.encoder_gear);
    }
}

static void setup_plant(simulation *s)
{
    block *b = &s->plant;
    s->mode_value = (double)s->c.drive;
    set_param(b, H_PLANT_P_P, s->c.plant_p, H_NP);
    set_param(b, H_PLANT_P_MODE, &s->mode_value, 1);
    set_param(b, H_PLANT_P_Q0, s->c.q0, H_NQ);
    set_param(b, H_PLANT_P_DQ0, s->c.dq0, H_NQ);
    init_block(b, &h_plant_methods, H_PLANT_NPARAMS, s->c.dt);
    connect(b, 0, s->command);
    connect(b, 1, s->disturbance);
}

static void setup_trajectory(simulation *s)
{
    config *c = &s->c;
    block *b = &s->traj;
    s->branch_value = (double)c->branch;
    s->traj_ts = c->traj_ts > 0.0 ? c->traj_ts : c->dt;
    if (!strcmp(c->trajectory, "free")) {
        set_param(b, H_TRAJ_FREE_P_START, c->start, 3);
        set_param(b, H_TRAJ_FREE_P_GOAL, c->goal, 3);
        set_param(b, H_TRAJ_FREE_P_TF, &c->tf, 1);
        set_param(b, H_TRAJ_FREE_P_DELTA, &c->delta, 1);
        set_param(b, H_TRAJ_FREE_P_BRANCH, &s->branch_value, 1);
        set_param(b, H_TRAJ_FREE_P_P, c->ctrl_p, H_NP);
        set_param(b, H_TRAJ_FREE_P_TS, &s->traj_ts, 1);
        init_block(b, &h_traj_free_methods, H_TRAJ_FREE_NPARAMS, c->dt);
    } else if (!strcmp(c->trajectory, "line")) {
        set_param(b, H_TRAJ_LINE_P_START, c->start, 3);
        set_param(b, H_TRAJ_LINE_P_GOAL, c->goal, 3);
        set_param(b, H_TRAJ_LINE_P_TF, &c->tf, 1);
        set_param(b, H_TRAJ_LINE_P_DELTA, &c->delta, 1);
        set_param(b, H_TRAJ_LINE_P_Q_START, c->q_start, H_NQ);
        set_param(b, H_TRAJ_LINE_P_P, c->ctrl_p, H_NP);
        set_param(b, H_TRAJ_LINE_P_TS, &s->traj_ts, 1);
        init_block(b, &h_traj_line_methods, H_TRAJ_LINE_NPARAMS, c->dt);
    } else if (!strcmp(c->trajectory, "circle")) {
        set_param(b, H_TRAJ_CIRCLE_P_CENTER, c->center, 3);
        set_param(b, H_TRAJ_CIRCLE_P_AXIS, c->axis, 3);
        set_param(b, H_TRAJ_CIRCLE_P_START, c->start, 3);
        set_param(b, H_TRAJ_CIRCLE_P_SWEEP, &c->sweep, 1);
        set_param(b, H_TRAJ_CIRCLE_P_TF, &c->tf, 1);
        set_param(b, H_TRAJ_CIRCLE_P_DELTA, &c->delta, 1);
        set_param(b, H_TRAJ_CIRCLE_P_Q_START, c->q_start, H_NQ);
        set_param(b, H_TRAJ_CIRCLE_P_P, c->ctrl_p, H_NP);
        set_param(b, H_TRAJ_CIRCLE_P_TS, &s->traj_ts, 1);
        init_block(b, &h_traj_circle_methods, H_TRAJ_CIRCLE_NPARAMS, c->dt);
    } else if (!strcmp(c->trajectory, "via")) {
        set_param(b, H_TRAJ_VIA_P_COUNT, &c->via_count, 1);
        set_param(b, H_TRAJ_VIA_P_TIMES, c->via_times, 16);
        set_param(b, H_TRAJ_VIA_P_POINTS, c->via_points, 16 * H_NQ);
        set_param(b, H_TRAJ_VIA_P_P, c->ctrl_p, H_NP);
        set_param(b, H_TRAJ_VIA_P_TS, &s->traj_ts, 1);
        init_block(b, &h_traj_via_methods, H_TRAJ_VIA_NPARAMS, c->dt);
    } else if (!strcmp(c->trajectory, "excitation")) {
        set_param(b, H_TRAJ_EXCITATION_P_PERIOD, &c->fourier_period, 1);
        set_param(b, H_TRAJ_EXCITATION_P_HARMONICS, &c->fourier_harmonics, 1);
        set_param(b, H_TRAJ_EXCITATION_P_Q0, c->fourier_q0, H_NQ);
        set_param(b, H_TRAJ_EXCITATION_P_A, c->fourier_a, H_MAX_HARMONICS * H_NQ);
        set_param(b, H_TRAJ_EXCITATION_P_B, c->fourier_b, H_MAX_HARMONICS * H_NQ);
        set_param(b, H_TRAJ_EXCITATION_P_P, c->ctrl_p, H_NP);
        set_param(b, H_TRAJ_EXCITATION_P_TS, &s->traj_ts, 1);
        init_block(b, &h_traj_excitation_methods, H_TRAJ_EXCITATION_NPARAMS, c->dt);
    } else {
        fail(2, "trajectory must be free, line, circle, via or excitation");
    }
    connect(b, 0, &s->trigger);
    if (!strcmp(c->trajectory, "excitation")) {
        return; /* the trigger is its only input */
    }
    if (!strcmp(c->trajectory, "circle") || !strcmp(c->trajectory, "via")) {
        connect(b, 1, &s->duration);
    } else {
        connect(b, 1, s->goal);
        connect(b, 2, &s->duration);
    }
}

static void setup_controller(simulation *s)
{
    config *c = &s->c;
    block *b = &s->ctrl;
    int i;
    s->ctrl_ts = c->ctrl_ts > 0.0 ? c->ctrl_ts : c->dt;
    s->predictive_value = (double)c->predictive;
    s->has_ctrl = 1;
    if (!strcmp(c->controller, "pd")) {
        set_param(b, H_PD_P_KP, c->kp, H_NQ);
        set_param(b, H_PD_P_KD, c->kd, H_NQ);
        set_param(b, H_PD_P_UMAX, c->umax, H_NQ);
        set_param(b, H_PD_P_PREDICTIVE, &s->predictive_value, 1);
        set_param(b, H_PD_P_FILTER_A, &c->filter_a, 1);
        set_param(b, H_PD_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_pd_methods, H_PD_NPARAMS, c->dt);
    } else if (!strcmp(c->controller, "pid")) {
        set_param(b, H_PID_P_KP, c->kp, H_NQ);
        set_param(b, H_PID_P_KI, c->ki, H_NQ);
        set_param(b, H_PID_P_KD, c->kd, H_NQ);
        set_param(b, H_PID_P_UMAX, c->umax, H_NQ);
        set_param(b, H_PID_P_PREDICTIVE, &s->predictive_value, 1);
        set_param(b, H_PID_P_FILTER_A, &c->filter_a, 1);
        set_param(b, H_PID_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_pid_methods, H_PID_NPARAMS, c->dt);
    } else if (!strcmp(c->controller, "ctc")) {
        set_param(b, H_CTC_P_KP, c->kp, H_NQ);
        set_param(b, H_CTC_P_KD, c->kd, H_NQ);
        set_param(b, H_CTC_P_UMAX, c->umax, H_NQ);
        set_param(b, H_CTC_P_P, c->ctrl_p, H_NP);
        set_param(b, H_CTC_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_ctc_methods, H_CTC_NPARAMS, c->dt);
    } else if (!strcmp(c->controller, "adaptive")) {
        set_param(b, H_ADAPTIVE_P_LAMBDA, c->kp, H_NQ);
        set_param(b, H_ADAPTIVE_P_KD, c->kd, H_NQ);
        set_param(b, H_ADAPTIVE_P_UMAX, c->umax, H_NQ);
        set_param(b, H_ADAPTIVE_P_P, c->ctrl_p, H_NP);
        set_param(b, H_ADAPTIVE_P_COUNT, &c->adapt_count, 1);
        set_param(b, H_ADAPTIVE_P_BASIS, c->adapt_basis, 10 * H_MAX_ADAPT);
        set_param(b, H_ADAPTIVE_P_GAMMA, c->adapt_gamma, H_MAX_ADAPT);
        set_param(b, H_ADAPTIVE_P_THETA0, c->adapt_theta0, H_MAX_ADAPT);
        set_param(b, H_ADAPTIVE_P_THETA_MIN, c->adapt_min, H_MAX_ADAPT);
        set_param(b, H_ADAPTIVE_P_THETA_MAX, c->adapt_max, H_MAX_ADAPT);
        set_param(b, H_ADAPTIVE_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_adaptive_methods, H_ADAPTIVE_NPARAMS, c->dt);
        s->adaptive = 1;
    } else if (!strcmp(c->controller, "dpid")) {
        set_param(b, H_DPID_P_KP, c->kp, H_NQ);
        set_param(b, H_DPID_P_KI, c->ki, H_NQ);
        set_param(b, H_DPID_P_KD, c->kd, H_NQ);
        set_param(b, H_DPID_P_UMAX, c->umax, H_NQ);
        set_param(b, H_DPID_P_FORM, &c->dpid_form, 1);
        set_param(b, H_DPID_P_FILTER_A, &c->filter_a, 1);
        set_param(b, H_DPID_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_dpid_methods, H_DPID_NPARAMS, c->dt);
    } else if (!strcmp(c->controller, "ctc_task")) {
        set_param(b, H_CTC_TASK_P_KP, c->kp, H_NTP);
        set_param(b, H_CTC_TASK_P_KD, c->kd, H_NTP);
        set_param(b, H_CTC_TASK_P_UMAX, c->umax, H_NQ);
        set_param(b, H_CTC_TASK_P_P, c->ctrl_p, H_NP);
        set_param(b, H_CTC_TASK_P_W0, &c->ctc_w0, 1);
        set_param(b, H_CTC_TASK_P_LAMBDA_MAX, &c->ctc_lambda, 1);
        set_param(b, H_CTC_TASK_P_KD_NULL, &c->ctc_kd_null, 1);
        set_param(b, H_CTC_TASK_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_ctc_task_methods, H_CTC_TASK_NPARAMS, c->dt);
        s->task = 1;
#ifdef H_NPOSE
#if H_NPOSE > H_NQ
#error "the pose controller's gains come from the per-joint kp and kd lines: NPOSE <= NQ"
#endif
    } else if (!strcmp(c->controller, "ctc_pose")) {
        if (!c->has_orientation) {
            fail(2, "the ctc_pose controller needs an orientation line");
        }
        set_param(b, H_CTC_POSE_P_KP, c->kp, H_NPOSE);
        set_param(b, H_CTC_POSE_P_KD, c->kd, H_NPOSE);
        set_param(b, H_CTC_POSE_P_UMAX, c->umax, H_NQ);
        set_param(b, H_CTC_POSE_P_P, c->ctrl_p, H_NP);
        set_param(b, H_CTC_POSE_P_W0, &c->ctc_w0, 1);
        set_param(b, H_CTC_POSE_P_LAMBDA_MAX, &c->ctc_lambda, 1);
        set_param(b, H_CTC_POSE_P_KD_NULL, &c->ctc_kd_null, 1);
        set_param(b, H_CTC_POSE_P_TS, &s->ctrl_ts, 1);
        init_block(b, &h_ctc_pose_methods, H_CTC_POSE_NPARAMS, c->dt);
        s->pose = s->task = 1;
#endif
    } else if (!strcmp(c->controller, "cascade")) {
        for (i = 0; i < H_NQ; ++i) {
            s->cascade_imax[i] = drive_constant(s, H_DRIVE_I_MAX, i);
            s->cascade_vmax[i] = c->pwm_voltage > 0.0 ? c->pwm_voltage : 1e9;
            s->cascade_tpa[i] = drive_constant(s, H_DRIVE_GR, i) * drive_constant(s, H_DRIVE_KT, i);
        }
        set_param(b, H_CASCADE_P_KP, c->kp, H_NQ);
        set_param(b, H_CASCADE_P_KI, c->ki, H_NQ);
        set_param(b, H_CASCADE_P_KD, c->kd, H_NQ);
        set_param(b, H_CASCADE_P_GAIN, &c->cascade_gain, 1);
        set_param(b, H_CASCADE_P_KP_I, &c->cascade_kp_i, 1);
        set_param(b, H_CASCADE_P_KI_I, &c->cascade_ki_i, 1);
        set_param(b, H_CASCADE_P_I_MAX, s->cascade_imax, H_NQ);
        set_param(b, H_CASCADE_P_V_MAX, s->cascade_vmax, H_NQ);
        set_param(b, H_CASCADE_P_TORQUE_PER_AMP, s->cascade_tpa, H_NQ);
        set_param(b, H_CASCADE_P_FORM, &c->dpid_form, 1);
        set_param(b, H_CASCADE_P_FILTER_A, &c->filter_a, 1);
        set_param(b, H_CASCADE_P_TS_OUT, &s->ctrl_ts, 1);
        set_param(b, H_CASCADE_P_TS_IN, &c->cascade_ts_in, 1);
        init_block(b, &h_cascade_methods, H_CASCADE_NPARAMS, c->dt);
        if (c->drive != 2) {
            fail(2, "the cascade controller drives the motor voltage: use drive 2");
        }
        s->cascade = 1;
    } else if (!strcmp(c->controller, "none")) {
        s->has_ctrl = 0;
        return;
    } else {
        fail(2, "controller must be pd, pid, dpid, ctc, ctc_task, ctc_pose (robots with orientation task rows), "
                "cascade, adaptive or none");
    }
    if (!strcmp(c->controller, "dpid")) {
        connect(b, 0, s->traj.S.out[0]);
        connect(b, 1, s->q_meas);
    } else if (s->cascade) {
        connect(b, 0, s->traj.S.out[0]);
        connect(b, 1, s->q_meas);
        connect(b, 2, s->plant.S.out[2]);
    } else if (s->pose) {
        connect(b, 0, s->traj.S.out[3]);
        connect(b, 1, s->traj.S.out[5]);
        connect(b, 2, s->traj.S.out[6]);
        connect(b, 3, c->orientation);
        connect(b, 4, s->zero3);
        connect(b, 5, s->zero3);
        connect(b, 6, s->q_meas);
        connect(b, 7, s->dq_meas);
    } else if (!strcmp(c->controller, "ctc_task")) {
        connect(b, 0, s->traj.S.out[3]);
        connect(b, 1, s->traj.S.out[5]);
        connect(b, 2, s->traj.S.out[6]);
        connect(b, 3, s->q_meas);
        connect(b, 4, s->dq_meas);
    } else {
        connect(b, 0, s->traj.S.out[0]);
        connect(b, 1, s->traj.S.out[1]);
        connect(b, 2, s->q_meas);
        connect(b, 3, s->dq_meas);
        if (!strcmp(c->controller, "ctc") || s->adaptive) {
            connect(b, 4, s->traj.S.out[2]);
        }
    }
}

/* The estimator beside the controller: the measured q and dq, and the joint
 * torque held over the last sample (see estimator_torque()). */
static void setup_estimator(simulation *s)
{
    config *c = &s->c;
    block *b = &s->est;
    if (c->rls_k == 0) {
        return;
    }
    if (!s->has_ctrl) {
        fail(2, "the rls estimator runs at the controller's rate: it needs a controller");
    }
    if (c->rls_current && !c->has_sensor) {
        fail(2, "the rls estimator's torque from the current needs a sensor line");
    }
    set_param(b, H_RLS_P_LAMBDA, &c->rls_lambda, 1);
    set_param(b, H_RLS_P_P0, &c->rls_p0, 1);
    set_param(b, H_RLS_P_TRACE_MAX, &c->rls_trace_max, 1);
    set_param(b, H_RLS_P_COUNT, &c->rls_count, 1);
    set_param(b, H_RLS_P_BASIS, c->rls_basis, 10 * H_MAX_ADAPT);
    set_param(b, H_RLS_P_THETA0, c->rls_theta0, H_MAX_ADAPT);
    set_param(b, H_RLS_P_FILTER_A, &c->rls_filter_a, 1);
    set_param(b, H_RLS_P_P, c->ctrl_p, H_NP);
    set_param(b, H_RLS_P_TS, &s->ctrl_ts, 1);
    init_block(b, &h_rls_methods, H_RLS_NPARAMS, c->dt);
    connect(b, 0, s->q_meas);
    connect(b, 1, s->dq_meas);
    connect(b, 2, s->rls_tau);
    s->has_rls = 1;
}

/* The estimator's torque at a sample, before the controller's new command:
 * the command held over the last sample, or the sensed currents times Kt Gr
 * (sampled with q, so also the last sample's in torque and current drives). */
static void estimator_torque(simulation *s)
{
    int i;
    for (i = 0; i < H_NQ; ++i) {
        const double per_amp = drive_constant(s, H_DRIVE_KT, i) * drive_constant(s, H_DRIVE_GR, i);
        s->rls_tau[i] = s->c.rls_current ? s->i_meas[i] * per_amp : s->torque_cmd[i];
    }
}

/* the amplifier's current of joint i for the held torque command (A): tau / (Gr Kt), within the limit */
static double drive_current(const simulation *s, int i)
{
    const double i_max = drive_constant(s, H_DRIVE_I_MAX, i);
    double amps = s->per_amp[i] > 0.0 ? s->torque_cmd[i] / s->per_amp[i] : 0.0;
    if (i_max > 0.0 && amps > i_max) amps = i_max;
    if (i_max > 0.0 && amps < -i_max) amps = -i_max;
    return amps;
}

/* the terminal voltage for a current (V): R i + Kb Gr dq, or the cascade controller's own */
static double drive_voltage(const simulation *s, int i, double amps)
{
    return s->cascade ? s->ctrl.S.out[0][i] : drive_constant(s, H_DRIVE_R, i) * amps + s->kb_gr[i] * s->plant.S.out[1][i];
}

/* ---------------------------------------------------------------- logging */
#ifdef HARNESS_LOG

/* The log's one open log: written out by whatever ends the run (exit() included). */
static csv_log *open_csv;

static void close_log(void)
{
    if (open_csv != NULL) {
        csv_log_close(open_csv);
    }
}

/* one column of the header: its name (prefix, then 1 + index when index >= 0) and its format */
static void add_column(FILE *f, unsigned char *digits, int *n, const char *prefix, int index, int format)
{
    if (*n >= CSV_MAX_COLUMNS) {
        fail(2, "the log has too many columns");
    }
    if (index >= 0) {
        fprintf(f, "%s%s%d", *n ? "," : "", prefix, index + 1);
    } else {
        fprintf(f, "%s%s", *n ? "," : "", prefix);
    }
    digits[(*n)++] = (unsigned char)format;
}

/* The header and the format of every column; log_row() fills them in this order. */
static void open_log(simulation *s, const char *path, int binary)
{
    static const char *const joint_columns[7] = {"qd", "q", "dqd", "dq", "u", "i", "v"};
    static const int joint_digits[7] = {CSV_G12, CSV_G12, CSV_G12, CSV_G12, CSV_G12, CSV_G9, CSV_G12};
    static const char *const task_columns[8] = {"rdx", "rdy", "rdz", "rx", "ry", "rz", "w", "energy"};
    unsigned char digits[CSV_MAX_COLUMNS];
    int i, k, n = 0;
    FILE *f = fopen(path, binary ? "wb" : "w");
    if (f == NULL) {
        fail(2, "cannot write the log file");
    }
    add_column(f, digits, &n, "t", -1, CSV_G9);
    for (k = 0; k < 7; ++k) {
        for (i = 0; i < H_NQ; ++i) add_column(f, digits, &n, joint_columns[k], i, joint_digits[k]);
    }
    for (k = 0; k < 8; ++k) add_column(f, digits, &n, task_columns[k], -1, k == 7 ? CSV_G12 : CSV_G9);
    add_column(f, digits, &n, "traj_status", -1, CSV_INT);
    add_column(f, digits, &n, "ctrl_status", -1, CSV_INT);
    if (s->pose) add_column(f, digits, &n, "rot_err", -1, CSV_G9);
    if (s->adaptive) {
        for (i = 0; i < s->c.adapt_k; ++i) add_column(f, digits, &n, "theta", i, CSV_G12);
    }
    if (s->has_rls) {
        for (i = 0; i < s->c.rls_k; ++i) add_column(f, digits, &n, "rls", i, CSV_G12);
    }
    if (s->c.has_sensor) {
        for (i = 0; i < H_NQ; ++i) add_column(f, digits, &n, "qm", i, CSV_G12);
        for (i = 0; i < H_NQ; ++i) add_column(f, digits, &n, "im", i, CSV_G9);
    }
    fputc('\n', f);
    csv_log_open(&s->log, f, digits, n, binary);
    open_csv = &s->log;
    atexit(close_log); /* a block's error or divergence exits: its rows so far are kept */
}

/* The voltage column: the terminal voltage of the step; behind a switching
 * PWM bridge its mean over the steps since the previous row. A point sample
 * of the switched voltage aliases with the carrier (a log period of whole
 * carrier periods always catches the same phase, e.g. the on-state), while
 * the current follows the mean (L/R = 1 ms against a 0.1 ms period). With
 * log_every 1 both are the step's own voltage. */
static double logged_voltage(const simulation *s, int i)
{
    if (s->c.drive != 2) {
        return drive_voltage(s, i, drive_current(s, i)); /* the step's: log_row() follows drive_chain() */
    }
    return s->c.pwm_frequency > 0.0 && s->v_count > 0 ? s->v_sum[i] / (double)s->v_count : s->voltage[i];
}

#endif /* HARNESS_LOG */

/* The pose controller's orientation error: the angle of Rd R^T (rad), 0 for any other controller. */
static double orientation_error(const simulation *s)
{
#ifdef H_NPOSE
    if (s->pose) {
        double pose[16], e[3];
        h_tool_pose(s->plant.S.out[0], s->c.plant_p, pose);
        return robogen_rotation_error(s->c.orientation, 3, pose, 4, e);
    }
#endif
    (void)s;
    return 0.0;
}

#ifdef HARNESS_LOG
/* One row of the log, in open_log()'s column order; the kinematics and
 * energies of the log are computed here only, at the logged steps. */
static void log_row(simulation *s, double t)
{
    const block *plant = &s->plant, *traj = &s->traj;
    double kin, pot, *row = csv_log_row(&s->log);
    int i, n = 0;
    row[n++] = t;
    for (i = 0; i < H_NQ; ++i) row[n++] = traj->S.out[0][i];
    for (i = 0; i < H_NQ; ++i) row[n++] = plant->S.out[0][i];
    for (i = 0; i < H_NQ; ++i) row[n++] = traj->S.out[1][i];
    for (i = 0; i < H_NQ; ++i) row[n++] = plant->S.out[1][i];
    for (i = 0; i < H_NQ; ++i) row[n++] = s->torque_cmd[i];
    for (i = 0; i < H_NQ; ++i) row[n++] = plant->S.out[2][i];
    for (i = 0; i < H_NQ; ++i) row[n++] = logged_voltage(s, i);
    for (i = 0; i < 3; ++i) row[n++] = traj->S.out[3][i];
    h_position(plant->S.out[0], s->c.plant_p, row + n);
    n += 3;
    h_manipulability(plant->S.out[0], s->c.plant_p, row + n++);
    h_kinetic_energy(plant->S.out[0], plant->S.out[1], s->c.plant_p, &kin);
    h_potential_energy(plant->S.out[0], s->c.plant_p, &pot);
    row[n++] = kin + pot;
    row[n++] = (double)(int)traj->S.out[4][0];
    row[n++] = s->has_ctrl ? (double)(int)s->ctrl.S.out[s->cascade ? 2 : 1][0] : 0.0;
    if (s->pose) {
        row[n++] = orientation_error(s);
    }
    if (s->adaptive) {
        for (i = 0; i < s->c.adapt_k; ++i) row[n++] = s->ctrl.S.out[2][i];
    }
    if (s->has_rls) {
        for (i = 0; i < s->c.rls_k; ++i) row[n++] = s->est.S.out[0][i];
    }
    if (s->c.has_sensor) {
        for (i = 0; i < H_NQ; ++i) row[n++] = s->q_meas[i];
        for (i = 0; i < H_NQ; ++i) row[n++] = s->i_meas[i];
    }
    for (i = 0; i < H_NQ; ++i) s->v_sum[i] = 0.0;
    s->v_count = 0;
}
#endif /* HARNESS_LOG */

/* -------------------------------------------------------------- the loop */

/* parameter changes and the torque and voltage perturbations acting at t */
static void apply_events(simulation *s, double t)
{
    config *c = &s->c;
    int i, k;
    for (k = 0; k < c->n_params; ++k) {
        if (fabs(t - c->params[k].t) < 0.5 * c->dt) {
            c->plant_p[c->params[k].index] = c->params[k].value;
        }
    }
    if (!s->has_disturbance) {
        return; /* both stay 0 */
    }
    for (i = 0; i < H_NQ; ++i) {
        const double dq = s->plant.S.x[H_NQ + i];
        const double sign = dq > 0.0 ? 1.0 : (dq < 0.0 ? -1.0 : 0.0);
        /* unmodelled plant friction, held over the step like every input */
        s->disturbance[i] = -c->friction_viscous[i] * dq - c->friction_coulomb[i] * sign;
        s->v_disturbance[i] = 0.0;
        for (k = 0; k < c->n_torque; ++k) {
            const torque_event *e = &c->torque[k];
            if (t >= e->t_on && t < e->t_off && (e->joint < 0 || e->joint == i)) {
                if (e->voltage) {
                    s->v_disturbance[i] += e->value;
                } else {
                    s->disturbance[i] += e->value;
                }
            }
        }
    }
}

/* the next number of splitmix64 (Steele, Lea, Flood 2014): a fixed, portable sequence per seed */
static uint64_t next_random(uint64_t *state)
{
    uint64_t z = (*state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* a standard normal sample by Box-Muller on two uniforms in (0, 1) (53 bits each) */
static double normal_sample(uint64_t *state)
{
    const double u1 = ((double)(next_random(state) >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = ((double)(next_random(state) >> 11) + 0.5) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * ROBOGEN_PI * u2);
}

/* the current sensor: the plant's present currents, plus noise, quantised */
static void sense_currents(simulation *s)
{
    int i;
    for (i = 0; i < H_NQ; ++i) {
        const double noise = s->c.current_noise > 0.0 ? s->c.current_noise * normal_sample(&s->noise_state) : 0.0;
        s->i_meas[i] = quantise(s->plant.S.out[2][i] + noise, s->c.current_quantum);
    }
}

/* the controller's measurements: the encoder quantises the angles, whose
 * differences at the controller's rate then are the velocities */
static void measure(simulation *s, long step)
{
    const double ts = !s->has_ctrl ? s->c.dt : (s->cascade ? s->c.cascade_ts_in : s->ctrl_ts);
    int i;
    for (i = 0; i < H_NQ; ++i) {
        double qm = quantise(s->plant.S.out[0][i], s->quantum);
        if (s->quantum > 0.0) {
            s->dq_meas[i] = step == 0 ? 0.0 : (qm - s->q_prev_meas[i]) / ts;
        } else {
            s->dq_meas[i] = s->plant.S.out[1][i];
        }
        s->q_prev_meas[i] = qm;
        s->q_meas[i] = qm;
    }
    if (s->c.has_sensor) {
        sense_currents(s);
    }
}

/* The event-stepped bridge over the step [t, t + dt): the duty is held over
 * the step, so the instants where the triangular carrier crosses it are
 * known exactly, (k + d/2)/f (off) and (k + 1 - d/2)/f (on) in period k.
 * Every joint's instants inside the step, sorted, split it into
 * sub-intervals on which every applied voltage is constant (on while the
 * duty exceeds the carrier, judged at the sub-interval's midpoint, which is
 * no switching instant; a full duty is on throughout, even where a midpoint
 * meets a carrier peak); integrate_step() integrates each one. The
 * voltage of the step is its exact mean, sum h_k v_k / dt. */
static void pwm_schedule(simulation *s, double t)
{
    const double f = s->c.pwm_frequency, dt = s->c.dt, t1 = t + dt;
    double edge[PWM_MAX_SUBS + 1], mean[H_NQ];
    int i, j, k, n = 0;
    edge[n++] = t;
    for (i = 0; i < H_NQ; ++i) {
        const double d = s->duty[i];
        const double first = floor(t * f), last = floor(t1 * f);
        double period;
        mean[i] = 0.0;
        if (!(d > 0.0 && d < 1.0)) {
            continue; /* off or on for the whole step: no switching */
        }
        for (period = first; period <= last; period += 1.0) {
            const double crossing[2] = {(period + 0.5 * d) / f, (period + 1.0 - 0.5 * d) / f};
            for (k = 0; k < 2; ++k) {
                if (crossing[k] > t && crossing[k] < t1) edge[n++] = crossing[k];
            }
        }
    }
    edge[n++] = t1;
    for (k = 2; k < n - 1; ++k) { /* insertion sort of the inner instants (few) */
        const double e = edge[k];
        for (j = k; j > 1 && edge[j - 1] > e; --j) edge[j] = edge[j - 1];
        edge[j] = e;
    }
    s->n_sub = 0;
    for (k = 0; k + 1 < n; ++k) {
        const double h = edge[k + 1] - edge[k], middle = carrier(0.5 * (edge[k] + edge[k + 1]), f);
        double *v = s->sub_v + s->n_sub * H_NQ;
        if (!(h > 0.0)) {
            continue; /* two joints switching at the same instant */
        }
        for (i = 0; i < H_NQ; ++i) {
            v[i] = s->duty[i] >= 1.0 || s->duty[i] > middle ? s->level[i] : 0.0; /* full: on at the peaks too */
            mean[i] += h * v[i];
        }
        s->sub_h[s->n_sub++] = h;
    }
    for (i = 0; i < H_NQ; ++i) {
        s->command[i] = s->sub_v[i]; /* the plant's input at t */
        s->voltage[i] = mean[i] / dt;
    }
}

/* The plant over one step: at once, or sub-interval by sub-interval of the
 * event-stepped bridge, each with its applied voltages and the scenario's method. */
static void integrate_step(simulation *s)
{
    int k, i;
    if (!s->c.pwm_events) {
        integrate(&s->plant, s->c.solver, s->c.dt);
        return;
    }
    for (k = 0; k < s->n_sub; ++k) {
        for (i = 0; i < H_NQ; ++i) s->command[i] = s->sub_v[k * H_NQ + i];
        integrate(&s->plant, s->c.solver, s->sub_h[k]);
    }
}

/* The drive chain: joint torque -> current -> voltage -> PWM -> plant command.
 * The torque and current drives' voltage is the log's only (logged_voltage()). */
static void drive_chain(simulation *s, double t)
{
    const config *c = &s->c;
    int i;
    if (c->drive == 0) {
        for (i = 0; i < H_NQ; ++i) s->command[i] = s->torque_cmd[i];
        return;
    }
    if (c->drive == 1) {
        for (i = 0; i < H_NQ; ++i) s->command[i] = drive_current(s, i);
        return;
    }
    for (i = 0; i < H_NQ; ++i) {
        double v = drive_voltage(s, i, drive_current(s, i));
        if (c->pwm_voltage > 0.0) {
            /* The H-bridge: the drive sets the duty from the rated supply,
             * which it does not measure; the bridge then connects the motor
             * to the actual supply (rated + the supply perturbation) with the
             * command's polarity during the on-time and shorts it (0 V) for
             * the rest of the carrier period. A supply change thus scales the
             * applied voltage by supply / rated, inside the current loop, and
             * can never reverse its sign; a supply cannot go below 0 V. */
            const double sign = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
            double supply = c->pwm_voltage + s->v_disturbance[i];
            double duty = fabs(v) / c->pwm_voltage;
            if (duty > 1.0) duty = 1.0;
            if (supply < 0.0) supply = 0.0;
            if (c->pwm_events) {
                s->duty[i] = duty;
                s->level[i] = sign * supply;
                continue; /* pwm_schedule() below sets the command and the voltage */
            } else if (c->pwm_frequency > 0.0) {
                v = duty > carrier(t, c->pwm_frequency) ? sign * supply : 0.0;
            } else {
                v = sign * duty * supply;
            }
        }
        s->command[i] = v;
        s->voltage[i] = v;
        s->v_sum[i] += v;
    }
    if (c->pwm_events) {
        pwm_schedule(s, t);
        for (i = 0; i < H_NQ; ++i) s->v_sum[i] += s->voltage[i];
    }
    ++s->v_count;
}

/* 0, or 1 + the first joint whose tracking error exceeds the bound */
/* The task-space controllers' own errors: |rd - r| (m) and, for the pose
 * controller, the angle of Rd R^T (rad). */
static double task_error(const simulation *s, double *angle)
{
    double r[3], d = 0.0;
    int i;
    h_position(s->plant.S.out[0], s->c.plant_p, r);
    for (i = 0; i < 3; ++i) {
        d += (s->traj.S.out[3][i] - r[i]) * (s->traj.S.out[3][i] - r[i]);
    }
    *angle = s->pose ? orientation_error(s) : 0.0;
    return sqrt(d);
}

/* 0, 1 + the index of the first joint whose |qd - q| exceeds
 * max_tracking_error, or, for the task-space controllers (whose reference
 * is the tool's, not the joints'), -1 when |rd - r| (m) or -2 when the
 * orientation error (rad) exceeds it */
static int tracking_lost(const simulation *s)
{
    int i;
    if (!(s->c.max_tracking_error > 0.0)) {
        return 0;
    }
    if (s->task) {
        double angle;
        const double d = task_error(s, &angle);
        return !(d <= s->c.max_tracking_error) ? -1 : (!(angle <= s->c.max_tracking_error) ? -2 : 0);
    }
    for (i = 0; i < H_NQ; ++i) {
        if (!(fabs(s->traj.S.out[0][i] - s->plant.S.out[0][i]) <= s->c.max_tracking_error)) {
            return i + 1;
        }
    }
    return 0;
}

/* each state's bound: max_abs_q for the angles, max_abs_dq for the rates, 1e6 for the rest */
static void setup_bounds(simulation *s)
{
    int i;
    for (i = 0; i < s->plant.S.num_cont; ++i) {
        s->state_bound[i] = i < H_NQ ? s->c.max_abs_q : (i < 2 * H_NQ ? s->c.max_abs_dq : 1e6);
    }
}

/* 0, or 1 + the index of the first state outside its bound or not finite (the run diverged) */
static int state_out_of_bounds(const simulation *s)
{
    int i;
    for (i = 0; i < s->plant.S.num_cont; ++i) {
        if (!(fabs(s->plant.S.x[i]) <= s->state_bound[i])) { /* a NaN fails it too */
            return i + 1;
        }
    }
    return 0;
}

/* Record the first time a joint is outside its position limits at time t;
 * returns EXIT_JOINT_LIMIT when the configuration asks to stop there, else 0. */
static int watch_limits(simulation *s, double t)
{
    int i;
    if (!s->c.has_limits || s->limit_joint != 0) {
        return 0;
    }
    for (i = 0; i < H_NQ; ++i) {
        const double q = s->plant.S.x[i];
        if (q < s->c.q_lower[i] || q > s->c.q_upper[i]) {
            s->limit_joint = i + 1;
            s->limit_t = t;
            s->limit_value = q;
            if (s->c.stop_at_limits) {
                fprintf(stderr, "harness: joint %d left its position limits [%g, %g] at t = %.6f s (q = %.9g)\n",
                        i + 1, s->c.q_lower[i], s->c.q_upper[i], t, q);
                return EXIT_JOINT_LIMIT;
            }
            return 0;
        }
    }
    return 0;
}

/* The plant's half of step_advance(): its update, its integration to the next
 * step and the checks of its state; 0, 3 (diverged) or EXIT_JOINT_LIMIT. */
static int plant_advance(simulation *s, long step)
{
    const double t = step * s->c.dt;
    int bad;
    update(&s->plant, t);
    integrate_step(s);
    bad = state_out_of_bounds(s);
    if (bad) {
        fprintf(stderr, "harness: the simulation diverged at t = %.6f s (state %d = %g)\n", t + s->c.dt, bad - 1,
                s->plant.S.x[bad - 1]);
        return 3;
    }
    return watch_limits(s, t + s->c.dt);
}

/* The plant block's outputs and advance: here, or, with HARNESS_PLANT_HOOKS,
 * the includer's (rt_runner.c's plant process over shared memory). */
#ifdef HARNESS_PLANT_HOOKS
static void plant_outputs_hook(simulation *s, double t);
static int plant_advance_hook(simulation *s, long step);
#define PLANT_OUTPUTS(s, t) plant_outputs_hook(s, t)
#define PLANT_ADVANCE(s, step) plant_advance_hook(s, step)
#else
#define PLANT_OUTPUTS(s, t) outputs(&(s)->plant, t)
#define PLANT_ADVANCE(s, step) plant_advance(s, step)
#endif

/* One major step, as Simulink's fixed-step single-tasking loop, in two
 * halves. step_outputs(): the outputs of every block in order (plant,
 * trajectory, controller; discrete blocks at their sample hits), the drive
 * chain and the log row of the step. step_advance(): the updates of every
 * block in the same order and the integration of the plant to the next
 * step. The harness runs both halves of every step but the last (outputs
 * only, major_step()); the FMU (fmu_fmi2.c) advances and then takes the
 * outputs of the next step, so both step the same code. Each returns 0 or
 * the exit status 3 (diverged) or 5 (a joint's tracking error beyond
 * max_tracking_error) or EXIT_JOINT_LIMIT (a joint left its limits and the
 * run stops there). */
static int step_outputs(simulation *s, long step)
{
    const double t = step * s->c.dt;
    int i, lost;
    s->ctrl_hit = s->has_ctrl ? hits(&s->ctrl) : 1;
    s->traj_hit = hits(&s->traj);
    s->est_hit = s->has_rls ? hits(&s->est) : 0;
    if (step == 0 && watch_limits(s, t)) {
        return EXIT_JOINT_LIMIT;
    }
    apply_events(s, t);
    PLANT_OUTPUTS(s, t);
    if (s->ctrl_hit) {
        measure(s, step);
    }
    if (s->traj_hit) {
        outputs(&s->traj, t);
    }
    if (s->est_hit) {
        estimator_torque(s);
    }
    if (s->has_ctrl && s->ctrl_hit) {
        outputs(&s->ctrl, t);
        for (i = 0; i < H_NQ; ++i) {
            s->torque_cmd[i] = s->cascade ? s->ctrl.S.out[1][i] * s->cascade_tpa[i] : s->ctrl.S.out[0][i];
        }
    }
    if (s->est_hit) {
        outputs(&s->est, t);
    }
    drive_chain(s, t);
    lost = tracking_lost(s);
#ifdef HARNESS_LOG
    if (s->log_phase == 0 || lost) {
        log_row(s, t); /* the step that loses tracking is logged too */
    }
#endif
    if (++s->log_phase >= s->c.log_every) {
        s->log_phase = 0; /* step % log_every */
    }
    if (lost > 0) {
        fprintf(stderr, "harness: joint %d lost tracking at t = %.6f s: |qd - q| = %.6g rad exceeds "
                "max_tracking_error %.6g rad\n", lost, t,
                fabs(s->traj.S.out[0][lost - 1] - s->plant.S.out[0][lost - 1]), s->c.max_tracking_error);
        return 5;
    }
    if (lost < 0) {
        double angle;
        const double d = task_error(s, &angle);
        if (lost == -1) {
            fprintf(stderr, "harness: the tool lost tracking at t = %.6f s: |rd - r| = %.6g m exceeds "
                    "max_tracking_error %.6g m\n", t, d, s->c.max_tracking_error);
        } else {
            fprintf(stderr, "harness: the tool lost its orientation at t = %.6f s: error %.6g rad exceeds "
                    "max_tracking_error %.6g rad\n", t, angle, s->c.max_tracking_error);
        }
        return 5;
    }
    return 0;
}

static int step_advance(simulation *s, long step)
{
    const double t = step * s->c.dt;
    if (s->traj_hit) {
        update(&s->traj, t);
    }
    if (s->has_ctrl && s->ctrl_hit) {
        update(&s->ctrl, t);
    }
    if (s->est_hit) {
        update(&s->est, t);
    }
    return PLANT_ADVANCE(s, step); /* the plant's update last: it reads none of the others' states */
}

#ifndef HARNESS_LIBRARY
/* step's both halves; the last step (steps) its outputs only */
static int major_step(simulation *s, long step, long steps)
{
    const int status = step_outputs(s, step);
    if (status != 0 || step == steps) {
        return status;
    }
    return step_advance(s, step);
}
#endif

static void start_blocks(simulation *s)
{
    start(&s->plant);
    start(&s->traj);
    if (s->has_ctrl) {
        start(&s->ctrl);
    }
    if (s->has_rls) {
        start(&s->est);
    }
}

#ifndef HARNESS_LIBRARY
static int run(simulation *s, long steps)
{
    long step;
    for (step = 0; step <= steps; ++step) {
        const int status = major_step(s, step, steps);
        if (status != 0) {
            return status;
        }
    }
    return 0;
}

/* ---------------------------------------------------------------- summary */

/* seconds on the monotonic clock (the loop's wall time; clock() is CPU time) */
static double monotonic_s(void)
{
    struct timespec now;
    return clock_gettime(CLOCK_MONOTONIC, &now) == 0 ? (double)now.tv_sec + 1e-9 * (double)now.tv_nsec : 0.0;
}

static void print_summary(const simulation *s, long steps, double wall_s, double cpu_s)
{
    printf("{\"robot\": \"%s\", \"steps\": %ld, \"simulated_s\": %.9g, \"wall_s\": %.6f, \"cpu_s\": %.6f, "
           "\"joint_limit\": ", H_ROBOT, steps, steps * s->c.dt, wall_s, cpu_s);
    if (s->limit_joint == 0) {
        printf("null}\n");
    } else {
        printf("{\"t\": %.9g, \"joint\": %d, \"value\": %.17g}}\n", s->limit_t, s->limit_joint, s->limit_value);
    }
}

int main(int argc, char **argv)
{
    static simulation s;
    long steps;
    int status;
    clock_t cpu_start;
    double wall_start, loop_wall, loop_cpu;
    int binary = argc == 4 && strcmp(argv[3], "--binary") == 0;
    if (argc != 3 && !binary) {
        fail(2, "usage: harness CONFIG LOG [--binary]");
    }
    read_config(argv[1], &s.c);
    setup_drive(&s);
    setup_plant(&s);
    setup_trajectory(&s);
    setup_controller(&s);
    setup_estimator(&s);
    setup_bounds(&s);
    open_log(&s, argv[2], binary);
    start_blocks(&s);
    steps = (long)floor(s.c.t_end / s.c.dt + 0.5);
    cpu_start = clock();
    wall_start = monotonic_s();
    status = run(&s, steps);
    close_log(); /* the log's text is part of the run's time */
    loop_wall = monotonic_s() - wall_start;
    loop_cpu = (double)(clock() - cpu_start) / CLOCKS_PER_SEC;
    if (status == EXIT_JOINT_LIMIT) {
        steps = (long)floor(s.limit_t / s.c.dt + 0.5);
    } else if (status != 0) {
        return status;
    }
    print_summary(&s, steps, loop_wall, loop_cpu);
    return status;
}
#endif /* HARNESS_LIBRARY */
