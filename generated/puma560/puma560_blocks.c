/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/blocks/ROBOT_blocks.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "puma560_blocks.h"
#include "robogen_numeric.h"

const double puma560_default_pd_kp[PUMA560_NQ] = { 13361.22322, 18914.152138, 2946.67608758,
                                                   510.489635934, 454.235718787, 514.66497715 };
const double puma560_default_pd_kd[PUMA560_NQ] = { 528.647107031, 747.069216876, 113.886617513,
                                                   20.0079402077, 17.7421457306, 20.3707758327 };
const double puma560_default_pid_kp[PUMA560_NQ] = { 40083.6696599, 56742.4564139, 8840.02826275,
                                                    1531.4689078, 1362.70715636, 1543.99493145 };
const double puma560_default_pid_ki[PUMA560_NQ] = { 668061.160999, 945707.606898, 147333.804379,
                                                    25524.4817967, 22711.7859394, 25733.2488575 };
const double puma560_default_pid_kd[PUMA560_NQ] = { 795.87157143, 1125.35225964, 172.820139265,
                                                    30.2177329263, 26.8268601063, 30.6640753757 };
const double puma560_default_ctc_kp = 2500.0;
const double puma560_default_ctc_kd = 100.0;
const double puma560_default_u_max[PUMA560_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
const double puma560_default_adaptive_lambda[PUMA560_NQ] = { 50.0, 50.0, 50.0, 50.0, 50.0, 50.0 };
const double puma560_default_adaptive_kd[PUMA560_NQ] = { 267.224464399, 378.283042759,
                                                         58.9335217516, 10.2097927187,
                                                         9.08471437575, 10.293299543 };
const double puma560_default_adaptive_gamma = 21.8811342012;
const double puma560_default_adaptive_theta_max = 0.9;

static const int puma560_task_rows[PUMA560_NTP] = { 0, 1, 2 };

/* Drive data at the default parameters (0 where the robot file gives none). */
static const double puma560_drive_i_max[PUMA560_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
static const double puma560_drive_v_max[PUMA560_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
static const double puma560_drive_torque_per_amp[PUMA560_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };

/* A sample time the discrete blocks can use: positive and finite. */
static int puma560_ts_ok(double ts)
{
    return ts > 0.0 && isfinite(ts);
}

/* Unusable sample time: zero output, state untouched. */
static int puma560_bad_timing(double u[])
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        u[i] = 0.0;
    }
    return PUMA560_BAD_TIMING;
}

/* All task rows of the pose blocks: position rows, then orientation rows (3..5 = rx, ry, rz). */
static const int puma560_pose_rows[PUMA560_NPOSE] = { 0, 1, 2, 3, 4, 5 };

/* Damped inverse of the m rows J_t = J(rows, :) (m <= 6) of the geometric Jacobian:
 * out = J_t^T (J_t J_t^T + lambda^2 I)^-1 rhs, lambda^2 = lambda_max^2 (1 - (w/w0)^2)
 * for w < w0 (0 above), w = sqrt(det(J_t J_t^T)). *damped is set when lambda > 0.
 * jac: the 6 x NQ geometric Jacobian at q; rhs: m entries. Returns w. */
static double puma560_task_inverse(int m, const int rows[], const double jac[], const double rhs[], double w0,
                                   double lambda_max, double out[], int *damped)
{
    double gram[36], chol[36], y[6];
    double w = 1.0, lambda2 = 0.0;
    int i, k;
    robogen_row_gram(m, rows, PUMA560_NQ, jac, 0.0, gram);
    for (i = 0; i < m * m; ++i) {
        chol[i] = gram[i];
    }
    for (i = 0; i < m; ++i) {
        y[i] = rhs[i];
    }
    if (robogen_cholesky(m, chol) != 0) {
        w = 0.0;
    } else {
        for (i = 0; i < m; ++i) {
            w *= chol[i + m * i];
        }
    }
    if (w < w0) {
        double ratio = w / w0;
        lambda2 = lambda_max * lambda_max * (1.0 - ratio * ratio);
    }
    if (lambda2 < 1e-12 && w == 0.0) {
        lambda2 = 1e-12;
    }
    *damped = lambda2 > 0.0;
    for (i = 0; i < m; ++i) {
        gram[i + m * i] += lambda2;
    }
    if (robogen_spd_solve(m, gram, y) != 0) {
        for (k = 0; k < PUMA560_NQ; ++k) {
            out[k] = 0.0;
        }
        *damped = 1;
        return w;
    }
    for (k = 0; k < PUMA560_NQ; ++k) {
        double s = 0.0;
        for (i = 0; i < m; ++i) {
            s += jac[rows[i] + 6 * k] * y[i];
        }
        out[k] = s;
    }
    return w;
}

/* ---------------------------------------------------------------- PD */

void puma560_pd_defaults(puma560_pd_params *prm, double ts)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->kp[i] = puma560_default_pd_kp[i];
        prm->kd[i] = puma560_default_pd_kd[i];
        prm->u_max[i] = puma560_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void puma560_pd_reset(puma560_pd_state *st)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->d[i] = 0.0;
    }
    st->started = 0;
}

/* derivative term with the optional low-pass a/(s+a), discretised exactly */
static double puma560_derivative(double raw, double *state, int started, double a, double ts)
{
    if (a > 0.0 && started) {
        *state += (1.0 - exp(-a * ts)) * (raw - *state);
    } else {
        *state = raw;
    }
    return *state;
}

int puma560_pd_step(const puma560_pd_params *prm, puma560_pd_state *st, const double qd[],
                    const double dqd[], const double q[], const double dq[], double u[])
{
    int i, clipped = 0;
    if (prm->filter_a > 0.0 && !puma560_ts_ok(prm->ts)) {
        return puma560_bad_timing(u);
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = puma560_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
                                      prm->ts);
        u[i] = robogen_saturate(prm->kp[i] * (qd[i] - q[i]) + d, prm->u_max[i], &clipped);
    }
    st->started = 1;
    return clipped ? PUMA560_SATURATED : PUMA560_OK;
}

/* ---------------------------------------------------------------- PID */

void puma560_pid_defaults(puma560_pid_params *prm, double ts)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->kp[i] = puma560_default_pid_kp[i];
        prm->ki[i] = puma560_default_pid_ki[i];
        prm->kd[i] = puma560_default_pid_kd[i];
        prm->u_max[i] = puma560_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void puma560_pid_reset(puma560_pid_state *st)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->integral[i] = 0.0;
        st->d[i] = 0.0;
    }
    st->started = 0;
}

int puma560_pid_step(const puma560_pid_params *prm, puma560_pid_state *st, const double qd[],
                     const double dqd[], const double q[], const double dq[], double u[])
{
    int i, any = 0;
    if (!puma560_ts_ok(prm->ts)) {
        return puma560_bad_timing(u);
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        int clipped = 0;
        double e = qd[i] - q[i];
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = puma560_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
                                      prm->ts);
        double trial = st->integral[i] + e * prm->ts;
        double raw = prm->kp[i] * e + prm->ki[i] * trial + d;
        u[i] = robogen_saturate(raw, prm->u_max[i], &clipped);
        if (!clipped || e * raw < 0.0) {
            st->integral[i] = trial;  /* integrate unless it deepens the saturation */
        }
        any |= clipped;
    }
    st->started = 1;
    return any ? PUMA560_SATURATED : PUMA560_OK;
}

/* ------------------------------------------------------- digital PID */

void puma560_dpid_reset(puma560_dpid_state *st)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->e1[i] = st->e2[i] = st->u1[i] = st->u2[i] = st->sum[i] = 0.0;
        st->integral[i] = st->d[i] = 0.0;
    }
}

void puma560_tustin_pid_coefficients(double kp, double ki, double kd, double ts, double b[3])
{
    b[0] = kp + ki * ts / 2.0 + 2.0 * kd / ts;   /* IV.17 */
    b[1] = ki * ts - 4.0 * kd / ts;
    b[2] = -kp + ki * ts / 2.0 + 2.0 * kd / ts;
}

int puma560_dpid_step(const puma560_dpid_params *prm, puma560_dpid_state *st, const double e[],
                      double u[])
{
    const double a = prm->filter_a;
    const int filtered = a > 0.0 && isfinite(a);
    int i, any = 0;
    if (!puma560_ts_ok(prm->ts)) {
        return puma560_bad_timing(u);
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        int clipped = 0;
        double raw, integral = 0.0, d = 0.0;
        if (filtered) {
            const double de = e[i] - st->e1[i];
            if (prm->form == PUMA560_DPID_TUSTIN) {
                integral = st->integral[i] + prm->ki[i] * prm->ts / 2.0 * (e[i] + st->e1[i]);
                d = ((2.0 - a * prm->ts) * st->d[i] + 2.0 * prm->kd[i] * a * de) / (2.0 + a * prm->ts);
            } else {
                integral = prm->ki[i] * prm->ts * (st->sum[i] + e[i]);
                d = (st->d[i] + prm->kd[i] * a * de) / (1.0 + a * prm->ts);
            }
            raw = prm->kp[i] * e[i] + integral + d;
        } else if (prm->form == PUMA560_DPID_TUSTIN) {
            double b[3];
            puma560_tustin_pid_coefficients(prm->kp[i], prm->ki[i], prm->kd[i], prm->ts, b);
            raw = st->u2[i] + b[0] * e[i] + b[1] * st->e1[i] + b[2] * st->e2[i];
        } else {
            double sum = st->sum[i] + e[i];
            raw = prm->kp[i] * e[i] + prm->ki[i] * prm->ts * sum + prm->kd[i] / prm->ts * (e[i] - st->e1[i]);
        }
        u[i] = robogen_saturate(raw, prm->u_max[i], &clipped);
        /* conditional integration, except for the unfiltered Tustin form, whose
         * clipped output history does the same */
        if (filtered || prm->form != PUMA560_DPID_TUSTIN) {
            if (!clipped || e[i] * raw < 0.0) {
                st->sum[i] += e[i];
                st->integral[i] = integral;
            }
        }
        st->d[i] = d;
        st->e2[i] = st->e1[i];
        st->e1[i] = e[i];
        st->u2[i] = st->u1[i];
        st->u1[i] = u[i];
        any |= clipped;
    }
    return any ? PUMA560_SATURATED : PUMA560_OK;
}

/* ------------------------------------------------- computed torque */

void puma560_ctc_defaults(puma560_ctc_params *prm)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->kp[i] = puma560_default_ctc_kp;
        prm->kd[i] = puma560_default_ctc_kd;
        prm->u_max[i] = puma560_default_u_max[i];
    }
    for (i = 0; i < PUMA560_NP; ++i) {
        prm->p[i] = puma560_default_params[i];
    }
}

static int puma560_clip_all(const double u_max[], double tau[])
{
    int i, clipped = 0;
    for (i = 0; i < PUMA560_NQ; ++i) {
        tau[i] = robogen_saturate(tau[i], u_max[i], &clipped);
    }
    return clipped;
}

int puma560_ctc_joint_step(const puma560_ctc_params *prm, const double qd[], const double dqd[],
                           const double ddqd[], const double q[], const double dq[], double tau[])
{
    double uq[PUMA560_NQ];
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        uq[i] = ddqd[i] + prm->kd[i] * (dqd[i] - dq[i]) + prm->kp[i] * (qd[i] - q[i]);  /* I-81 */
    }
    puma560_inverse_dynamics(q, dq, uq, prm->p, tau);                               /* I-80 */
    return puma560_clip_all(prm->u_max, tau) ? PUMA560_SATURATED : PUMA560_OK;
}

/* ------------------------------------------------------------ adaptive computed torque */
static const double puma560_adaptive_default_basis[10] = { 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                                                           0.0, 0.0 };

void puma560_adaptive_defaults(puma560_adaptive_params *prm)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->lambda[i] = puma560_default_adaptive_lambda[i];
        prm->kd[i] = puma560_default_adaptive_kd[i];
        prm->u_max[i] = puma560_default_u_max[i];
    }
    for (i = 0; i < PUMA560_NP; ++i) {
        prm->p[i] = puma560_default_params[i];
    }
    prm->count = 1;
    for (i = 0; i < 10 * PUMA560_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? puma560_adaptive_default_basis[i] : 0.0;
    }
    for (i = 0; i < PUMA560_MAX_ADAPT; ++i) {
        prm->gamma[i] = puma560_default_adaptive_gamma;
        prm->theta_min[i] = 0.0;
        prm->theta_max[i] = puma560_default_adaptive_theta_max;
    }
    prm->ts = 1e-3;
}

void puma560_adaptive_reset(const puma560_adaptive_params *prm, puma560_adaptive_state *st,
                            const double theta0[])
{
    int j;
    for (j = 0; j < PUMA560_MAX_ADAPT; ++j) {
        double t = j < prm->count ? theta0[j] : 0.0;
        if (j < prm->count && t < prm->theta_min[j]) t = prm->theta_min[j];
        if (j < prm->count && t > prm->theta_max[j]) t = prm->theta_max[j];
        st->theta[j] = t;
    }
}

/* phi = Y_n basis (NQ x count, column-major) from the last link's ten regressor columns
 * y_n (NQ x 10, column-major): the estimates' regressor in the adaptive and RLS blocks */
static void puma560_basis_regressor(const double y_n[], const double basis[], int count,
                                    double phi[])
{
    int i, j, k;
    for (j = 0; j < count; ++j) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            double sum = 0.0;
            for (k = 0; k < 10; ++k) {
                sum += y_n[i + PUMA560_NQ * k] * basis[10 * j + k];
            }
            phi[i + PUMA560_NQ * j] = sum;
        }
    }
}

static int puma560_adaptive_settings_ok(const puma560_adaptive_params *prm)
{
    int j;
    if (prm->count < 1 || prm->count > PUMA560_MAX_ADAPT || !robogen_all_finite(PUMA560_NQ, prm->lambda)
        || !robogen_all_finite(PUMA560_NQ, prm->kd) || !robogen_all_finite(PUMA560_NP, prm->p)
        || !robogen_all_finite(10 * prm->count, prm->basis)) {
        return 0;
    }
    for (j = 0; j < prm->count; ++j) {
        if (!isfinite(prm->gamma[j]) || !isfinite(prm->theta_min[j]) || !isfinite(prm->theta_max[j])
            || prm->theta_min[j] > prm->theta_max[j]) {
            return 0;
        }
    }
    return 1;
}

int puma560_adaptive_step(const puma560_adaptive_params *prm, puma560_adaptive_state *st, const double qd[],
                          const double dqd[], const double ddqd[], const double q[], const double dq[], double tau[])
{
    /* column-major n x NR regressors; the last link's columns start at 10 (n - 1) */
    static const int first = 10 * (PUMA560_NQ - 1);
    double ya[PUMA560_NQ * PUMA560_NR], yp[PUMA560_NQ * PUMA560_NR], ym[PUMA560_NQ * PUMA560_NR];
    double mass[PUMA560_NQ * PUMA560_NQ], cor[PUMA560_NQ * PUMA560_NQ], grav[PUMA560_NQ], fric[PUMA560_NQ];
    double v[PUMA560_NQ], a[PUMA560_NQ], s[PUMA560_NQ], plus[PUMA560_NQ], minus[PUMA560_NQ],
           zero[PUMA560_NQ];
    double yn[PUMA560_NQ * 10], phi[PUMA560_NQ * PUMA560_MAX_ADAPT];
    int i, j, k, projected = 0;
    for (i = 0; i < PUMA560_NQ; ++i) {
        tau[i] = 0.0;
    }
    if (!(robogen_all_finite(PUMA560_NQ, qd) && robogen_all_finite(PUMA560_NQ, dqd)
          && robogen_all_finite(PUMA560_NQ, ddqd) && robogen_all_finite(PUMA560_NQ, q)
          && robogen_all_finite(PUMA560_NQ, dq) && puma560_adaptive_settings_ok(prm))) {
        return PUMA560_BAD_INPUT;
    }
    if (!(prm->ts > 0.0) || !isfinite(prm->ts)) {
        return PUMA560_BAD_TIMING;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        const double e = qd[i] - q[i];
        v[i] = dqd[i] + prm->lambda[i] * e;
        a[i] = ddqd[i] + prm->lambda[i] * (dqd[i] - dq[i]);
        s[i] = v[i] - dq[i];
        plus[i] = dq[i] + v[i];
        minus[i] = dq[i] - v[i];
        zero[i] = 0.0;
    }
    /* the nominal model: M a + C(q, dq) v + g + friction(dq) */
    puma560_mass_matrix(q, prm->p, mass);
    puma560_coriolis_matrix(q, dq, prm->p, cor);
    puma560_gravity(q, prm->p, grav);
    puma560_friction(dq, prm->p, fric);
    for (i = 0; i < PUMA560_NQ; ++i) {
        tau[i] = grav[i] + fric[i] + prm->kd[i] * s[i];
        for (k = 0; k < PUMA560_NQ; ++k) {
            tau[i] += mass[i + PUMA560_NQ * k] * a[k] + cor[i + PUMA560_NQ * k] * v[k];
        }
    }
    /* the last link's Slotine-Li columns, then phi = Y_n basis (n x count) */
    puma560_regressor(q, zero, a, prm->p, ya);
    puma560_regressor(q, plus, zero, prm->p, yp);
    puma560_regressor(q, minus, zero, prm->p, ym);
    for (k = 0; k < 10; ++k) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            const int at = i + PUMA560_NQ * (first + k);
            yn[i + PUMA560_NQ * k] = ya[at] + 0.25 * (yp[at] - ym[at]);
        }
    }
    puma560_basis_regressor(yn, prm->basis, prm->count, phi);
    for (j = 0; j < prm->count; ++j) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            tau[i] += phi[i + PUMA560_NQ * j] * st->theta[j];
        }
    }
    /* the gradient update, projected on the bounds */
    for (j = 0; j < prm->count; ++j) {
        double rate = 0.0, t;
        for (i = 0; i < PUMA560_NQ; ++i) {
            rate += phi[i + PUMA560_NQ * j] * s[i];
        }
        t = st->theta[j] + prm->ts * prm->gamma[j] * rate;
        if (t < prm->theta_min[j]) {
            t = prm->theta_min[j];
            projected = 1;
        }
        if (t > prm->theta_max[j]) {
            t = prm->theta_max[j];
            projected = 1;
        }
        st->theta[j] = t;
    }
    if (puma560_clip_all(prm->u_max, tau)) {
        return PUMA560_SATURATED;
    }
    return projected ? PUMA560_PROJECTED : PUMA560_OK;
}

/* ----------------------------------------- recursive least squares with forgetting */
void puma560_rls_defaults(puma560_rls_params *prm)
{
    int i;
    prm->lambda = 0.995;
    prm->p0 = puma560_default_adaptive_theta_max * puma560_default_adaptive_theta_max;
    prm->count = 1;
    prm->trace_max = prm->p0;
    for (i = 0; i < 10 * PUMA560_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? puma560_adaptive_default_basis[i] : 0.0;
    }
    prm->filter_a = 50.0;
    prm->ts = 1e-3;
    for (i = 0; i < PUMA560_NP; ++i) {
        prm->p[i] = puma560_default_params[i];
    }
}

void puma560_rls_reset(const puma560_rls_params *prm, puma560_rls_state *st, const double theta0[])
{
    const int n = prm->count >= 1 && prm->count <= PUMA560_MAX_ADAPT ? prm->count : 0;
    int i, j;
    for (j = 0; j < PUMA560_MAX_ADAPT; ++j) {
        st->theta[j] = j < n ? theta0[j] : 0.0;
    }
    for (i = 0; i < PUMA560_MAX_ADAPT * PUMA560_MAX_ADAPT; ++i) {
        st->P[i] = 0.0;
    }
    for (j = 0; j < n; ++j) {
        st->P[j + n * j] = prm->p0;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->qf[i] = st->dqf[i] = st->tauf[i] = 0.0;
    }
    st->samples = 0;
}

static int puma560_rls_settings_ok(const puma560_rls_params *prm)
{
    return prm->count >= 1 && prm->count <= PUMA560_MAX_ADAPT && prm->lambda > 0.0 && prm->lambda <= 1.0
           && prm->p0 > 0.0 && isfinite(prm->p0) && prm->trace_max > 0.0 && isfinite(prm->trace_max)
           && prm->filter_a >= 0.0 && isfinite(prm->filter_a) && robogen_all_finite(PUMA560_NP, prm->p)
           && robogen_all_finite(10 * prm->count, prm->basis);
}

int puma560_rls_step(const puma560_rls_params *prm, puma560_rls_state *st, const double q[], const double dq[],
                     const double tau[], double theta_out[])
{
    /* column-major NQ x NR regressor; the last link's columns start at 10 (NQ - 1) */
    static const int first = 10 * (PUMA560_NQ - 1);
    double reg[PUMA560_NQ * PUMA560_NR], nominal[PUMA560_NQ];
    double qf[PUMA560_NQ], dqf[PUMA560_NQ], tauf[PUMA560_NQ], qm[PUMA560_NQ], dqm[PUMA560_NQ],
           ddqm[PUMA560_NQ];
    double phi[PUMA560_NQ * PUMA560_MAX_ADAPT], pphi[PUMA560_MAX_ADAPT * PUMA560_NQ], gain[PUMA560_MAX_ADAPT * PUMA560_NQ];
    double inno[PUMA560_NQ * PUMA560_NQ], e[PUMA560_NQ], w[PUMA560_NQ];
    double theta[PUMA560_MAX_ADAPT], pn[PUMA560_MAX_ADAPT * PUMA560_MAX_ADAPT];
    double alpha, trace = 0.0, forget;
    int i, j, l, n = prm->count, status = PUMA560_OK;
    for (j = 0; j < PUMA560_MAX_ADAPT; ++j) {
        theta_out[j] = st->theta[j];
    }
    if (!(robogen_all_finite(PUMA560_NQ, q) && robogen_all_finite(PUMA560_NQ, dq) && robogen_all_finite(PUMA560_NQ, tau)
          && puma560_rls_settings_ok(prm))) {
        return PUMA560_BAD_INPUT;
    }
    if (!puma560_ts_ok(prm->ts)) {
        return PUMA560_BAD_TIMING;
    }
    /* the low-pass a/(s + a), discretised exactly (a step response reaches 1 - exp(-a t)) */
    alpha = prm->filter_a > 0.0 ? 1.0 - exp(-prm->filter_a * prm->ts) : 1.0;
    if (st->samples == 0) {  /* the filters of q and dq start at the first sample */
        for (i = 0; i < PUMA560_NQ; ++i) {
            st->qf[i] = q[i];
            st->dqf[i] = dq[i];
        }
        st->samples = 1;
        return PUMA560_OK;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        qf[i] = st->qf[i] + alpha * (q[i] - st->qf[i]);
        dqf[i] = st->dqf[i] + alpha * (dq[i] - st->dqf[i]);
        tauf[i] = st->samples == 1 ? tau[i] : st->tauf[i] + alpha * (tau[i] - st->tauf[i]);
        qm[i] = 0.5 * (qf[i] + st->qf[i]);     /* the last sample's midpoint */
        dqm[i] = 0.5 * (dqf[i] + st->dqf[i]);
        ddqm[i] = (dqf[i] - st->dqf[i]) / prm->ts;  /* its mean acceleration */
    }
    puma560_regressor(qm, dqm, ddqm, prm->p, reg);
    puma560_inverse_dynamics(qm, dqm, ddqm, prm->p, nominal);
    puma560_basis_regressor(reg + PUMA560_NQ * first, prm->basis, n, phi);
    for (i = 0; i < PUMA560_NQ; ++i) {
        e[i] = tauf[i] - nominal[i];
        for (j = 0; j < n; ++j) {
            /* the prediction error y - phi theta */
            e[i] -= phi[i + PUMA560_NQ * j] * st->theta[j];
        }
    }
    /* P phi^T (n x NQ), then the innovation matrix lambda I + phi P phi^T (NQ x NQ) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            double sum = 0.0;
            for (l = 0; l < n; ++l) {
                sum += st->P[j + n * l] * phi[i + PUMA560_NQ * l];
            }
            pphi[j + n * i] = sum;
        }
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        for (l = 0; l < PUMA560_NQ; ++l) {
            double sum = i == l ? prm->lambda : 0.0;
            for (j = 0; j < n; ++j) {
                sum += phi[i + PUMA560_NQ * j] * pphi[j + n * l];
            }
            inno[i + PUMA560_NQ * l] = sum;
        }
    }
    if (robogen_cholesky(PUMA560_NQ, inno) != 0) {
        return PUMA560_NOT_POSITIVE;
    }
    /* K = P phi^T S^-1: row j of K solves S x = row j of P phi^T (S symmetric) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            w[i] = pphi[j + n * i];
        }
        robogen_cholesky_solve(PUMA560_NQ, inno, w);
        theta[j] = st->theta[j];
        for (i = 0; i < PUMA560_NQ; ++i) {
            gain[j + n * i] = w[i];
            theta[j] += w[i] * e[i];
        }
    }
    /* P - K phi P = P - K (P phi^T)^T, symmetrised */
    for (j = 0; j < n; ++j) {
        for (l = 0; l < n; ++l) {
            double sum = st->P[j + n * l];
            for (i = 0; i < PUMA560_NQ; ++i) {
                sum -= gain[j + n * i] * pphi[l + n * i];
            }
            pn[j + n * l] = sum;
        }
    }
    for (j = 0; j < n; ++j) {
        for (l = 0; l < j; ++l) {
            const double mean = 0.5 * (pn[j + n * l] + pn[l + n * j]);
            pn[j + n * l] = pn[l + n * j] = mean;
        }
        trace += pn[j + n * j];
    }
    /* bounded-trace forgetting: divide by lambda, unless trace(P) would pass trace_max */
    forget = prm->lambda;
    if (trace > prm->lambda * prm->trace_max) {
        forget = trace / prm->trace_max;
        status = PUMA560_NOT_EXCITED;
    }
    if (!(robogen_all_finite(n, theta) && robogen_all_finite(n * n, pn) && forget > 0.0)) {
        return PUMA560_NOT_FINITE;
    }
    for (j = 0; j < n * n; ++j) {
        st->P[j] = pn[j] / forget;
    }
    for (j = 0; j < n; ++j) {
        st->theta[j] = theta_out[j] = theta[j];
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->qf[i] = qf[i];
        st->dqf[i] = dqf[i];
        st->tauf[i] = tauf[i];
    }
    st->samples = 2;
    return status;
}

/* Null-space damping of a redundant arm under the m task rows: ddq += -kd_null (dq - J_t^+ J_t dq),
 * the joint motion those rows do not see, damped (I - J_t^+ J_t)(-kd_null dq). */
static void puma560_null_space_damping(int m, const int rows[], const double jac[], const double dq[], double w0,
                                        double lambda_max, double kd_null, double ddq[])
{
    double jdq[6], back[PUMA560_NQ];
    int i, k, flag = 0;
    for (i = 0; i < m; ++i) {
        jdq[i] = 0.0;
        for (k = 0; k < PUMA560_NQ; ++k) {
            jdq[i] += jac[rows[i] + 6 * k] * dq[k];
        }
    }
    puma560_task_inverse(m, rows, jac, jdq, w0, lambda_max, back, &flag);
    for (k = 0; k < PUMA560_NQ; ++k) {
        ddq[k] += -kd_null * (dq[k] - back[k]);
    }
}

/* The task-space computed torques' status: tau clipped to u_max; DAMPED has priority over SATURATED. */
static int puma560_task_status(const double u_max[], int damped, double tau[])
{
    if (puma560_clip_all(u_max, tau) && !damped) {
        return PUMA560_SATURATED;
    }
    return damped ? PUMA560_DAMPED : PUMA560_OK;
}

void puma560_ctc_task_defaults(puma560_ctc_task_params *prm)
{
    int i;
    for (i = 0; i < PUMA560_NTP; ++i) {
        prm->kp[i] = puma560_default_ctc_kp;
        prm->kd[i] = puma560_default_ctc_kd;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->u_max[i] = puma560_default_u_max[i];
    }
    for (i = 0; i < PUMA560_NP; ++i) {
        prm->p[i] = puma560_default_params[i];
    }
    prm->w0 = 0.00616472;
    prm->lambda_max = 0.05;
    prm->kd_null = puma560_default_ctc_kd;
}

int puma560_ctc_task_step(const puma560_ctc_task_params *prm, const double rd[], const double drd[],
                          const double ddrd[], const double q[], const double dq[], double tau[])
{
    double jac[6 * PUMA560_NQ], r[3], jdot[6], rhs[PUMA560_NTP], ddq[PUMA560_NQ];
    int i, k, damped = 0;
    puma560_position(q, prm->p, r);
    puma560_jacobian(q, prm->p, jac);
    puma560_jacobian_dot_dq(q, dq, prm->p, jdot);
    for (i = 0; i < PUMA560_NTP; ++i) {
        int row = puma560_task_rows[i];
        double rate = 0.0;
        for (k = 0; k < PUMA560_NQ; ++k) {
            rate += jac[row + 6 * k] * dq[k];
        }
        /* I-86 servo, then I-84: u_r - dJ dq */
        rhs[i] = ddrd[row] + prm->kd[i] * (drd[row] - rate) + prm->kp[i] * (rd[row] - r[row]) - jdot[row];
    }
    puma560_task_inverse(PUMA560_NTP, puma560_task_rows, jac, rhs, prm->w0, prm->lambda_max, ddq,
                         &damped);
    puma560_null_space_damping(PUMA560_NTP, puma560_task_rows, jac, dq, prm->w0, prm->lambda_max,
                               prm->kd_null, ddq);
    puma560_inverse_dynamics(q, dq, ddq, prm->p, tau);  /* I-85 */
    return puma560_task_status(prm->u_max, damped, tau);
}

/* ------------------------------------------- computed torque, task pose */

void puma560_ctc_pose_defaults(puma560_ctc_pose_params *prm)
{
    int i;
    for (i = 0; i < PUMA560_NPOSE; ++i) {
        prm->kp[i] = puma560_default_ctc_kp;
        prm->kd[i] = puma560_default_ctc_kd;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->u_max[i] = puma560_default_u_max[i];
    }
    for (i = 0; i < PUMA560_NP; ++i) {
        prm->p[i] = puma560_default_params[i];
    }
    prm->w0 = 0.00608616;
    prm->lambda_max = 0.05;
    prm->kd_null = puma560_default_ctc_kd;
}

int puma560_ctc_pose_step(const puma560_ctc_pose_params *prm, const double rd[], const double drd[],
        const double ddrd[], const double Rd[], const double wd[], const double dwd[], const double q[],
        const double dq[], double tau[])
{
    double pose[16], jac[6 * PUMA560_NQ], jdot[6], eo[3], rhs[PUMA560_NPOSE], ddq[PUMA560_NQ], det;
    int i, k, damped = 0;
    /* Rd a rotation: |Rd^T Rd - I| and |det Rd - 1| below 1e-6 */
    if (!(robogen_all_finite(3, rd) && robogen_all_finite(3, drd) && robogen_all_finite(3, ddrd)
          && robogen_all_finite(9, Rd) && robogen_all_finite(3, wd) && robogen_all_finite(3, dwd)
          && robogen_all_finite(PUMA560_NQ, q) && robogen_all_finite(PUMA560_NQ, dq)
          && robogen_all_finite(PUMA560_NP, prm->p))
        || !(robogen_orthonormality_defect(Rd, 3, &det) < 1e-6 && fabs(det - 1.0) < 1e-6)) {
        for (k = 0; k < PUMA560_NQ; ++k) {
            tau[k] = 0.0;
        }
        return PUMA560_BAD_INPUT;
    }
    puma560_tool_pose(q, prm->p, pose);
    puma560_jacobian(q, prm->p, jac);
    puma560_jacobian_dot_dq(q, dq, prm->p, jdot);
    robogen_rotation_error(Rd, 3, pose, 4, eo);  /* rotation vector of Rd R^T, base frame */
    for (i = 0; i < PUMA560_NPOSE; ++i) {
        int row = puma560_pose_rows[i];
        double rate = 0.0;
        for (k = 0; k < PUMA560_NQ; ++k) {
            rate += jac[row + 6 * k] * dq[k];
        }
        if (row < 3) {  /* I-86, I-84 as in ctc_task: the tool position is column 3 of the pose */
            rhs[i] = ddrd[row] + prm->kd[i] * (drd[row] - rate) + prm->kp[i] * (rd[row] - pose[row + 12])
                     - jdot[row];
        } else {        /* the same servo on the angular rows, with e_o for the position error */
            rhs[i] = dwd[row - 3] + prm->kd[i] * (wd[row - 3] - rate) + prm->kp[i] * eo[row - 3] - jdot[row];
        }
    }
    puma560_task_inverse(PUMA560_NPOSE, puma560_pose_rows, jac, rhs, prm->w0, prm->lambda_max, ddq,
                         &damped);
    puma560_inverse_dynamics(q, dq, ddq, prm->p, tau);
    return puma560_task_status(prm->u_max, damped, tau);
}

/* ------------------------------------------------------------ cascade */

void puma560_cascade_defaults(puma560_cascade_params *prm)
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        prm->outer.kp[i] = puma560_default_pid_kp[i];
        prm->outer.ki[i] = puma560_default_pid_ki[i];
        prm->outer.kd[i] = puma560_default_pid_kd[i];
        /* gain 1: the torque the current limit allows */
        prm->outer.u_max[i] = puma560_drive_i_max[i] * puma560_drive_torque_per_amp[i];
        prm->i_max[i] = puma560_drive_i_max[i];
        prm->v_max[i] = puma560_drive_v_max[i];
        prm->torque_per_amp[i] = puma560_drive_torque_per_amp[i];
    }
    prm->outer.ts = 1e-3;
    prm->outer.form = PUMA560_DPID_TUSTIN;
    prm->outer.filter_a = 0.0;
    prm->gain = 1.0;
    prm->kp_i = 1.0;
    prm->ki_i = 1000.0;
    prm->ts_inner = 1e-4;
}

void puma560_cascade_reset(puma560_cascade_state *st)
{
    int i;
    puma560_dpid_reset(&st->outer);
    for (i = 0; i < PUMA560_NQ; ++i) {
        st->i_ref[i] = 0.0;
        st->integral[i] = 0.0;
    }
}

int puma560_cascade_outer_step(const puma560_cascade_params *prm, puma560_cascade_state *st,
                               const double e[])
{
    double torque[PUMA560_NQ];
    int i, clipped = 0;
    const int outer = puma560_dpid_step(&prm->outer, &st->outer, e, torque);
    if (outer == PUMA560_BAD_TIMING) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            st->i_ref[i] = 0.0;
        }
        return PUMA560_BAD_TIMING;
    }
    /* the outer PID met its torque limit: anti-windup engaged */
    clipped = outer == PUMA560_SATURATED;
    for (i = 0; i < PUMA560_NQ; ++i) {
        double amps = prm->torque_per_amp[i] > 0.0 ? prm->gain * torque[i] / prm->torque_per_amp[i] : 0.0;
        st->i_ref[i] = robogen_saturate(amps, prm->i_max[i], &clipped);
    }
    return clipped ? PUMA560_SATURATED : PUMA560_OK;
}

int puma560_cascade_inner_step(const puma560_cascade_params *prm, puma560_cascade_state *st,
                               const double current[], double voltage[])
{
    int i, any = 0;
    if (!puma560_ts_ok(prm->ts_inner)) {
        return puma560_bad_timing(voltage);
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        int clipped = 0;
        double e = st->i_ref[i] - current[i];
        double trial = st->integral[i] + e * prm->ts_inner;
        double raw = prm->kp_i * e + prm->ki_i * trial;
        voltage[i] = robogen_saturate(raw, prm->v_max[i], &clipped);
        if (!clipped || e * raw < 0.0) {
            st->integral[i] = trial;
        }
        any |= clipped;
    }
    return any ? PUMA560_SATURATED : PUMA560_OK;
}

/* ------------------------------------------------------- trajectories */

void puma560_quintic_coefficients(double x0, double v0, double a0, double xf, double vf, double af,
                                  double tf, double c[6])
{
    double t2 = tf * tf, t3 = t2 * tf, t4 = t3 * tf, t5 = t4 * tf;
    c[0] = x0;                                                                         /* I-69a */
    c[1] = v0;                                                                         /* I-69b */
    c[2] = a0 / 2.0;                                                                   /* I-69c */
    /* I-69d */
    c[3] = (20.0 * xf - 20.0 * x0 - (8.0 * vf + 12.0 * v0) * tf - (3.0 * a0 - af) * t2) / (2.0 * t3);
    /* I-69e */
    c[4] = (30.0 * x0 - 30.0 * xf + (14.0 * vf + 16.0 * v0) * tf + (3.0 * a0 - 2.0 * af) * t2) / (2.0 * t4);
    /* I-69f */
    c[5] = (12.0 * xf - 12.0 * x0 - (6.0 * vf + 6.0 * v0) * tf - (a0 - af) * t2) / (2.0 * t5);
}

void puma560_polynomial_eval(const double c[6], double t, double *x, double *v, double *a)
{
    *x = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    *v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
    *a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
}

int puma560_blend_init(puma560_blend *b, double x0, double xf, double tf, double delta)
{
    double x02, xf1;
    if (!isfinite(x0) || !isfinite(xf)) {
        return PUMA560_BAD_INPUT;
    }
    if (!(tf > 0.0) || !(delta > 0.0) || !isfinite(tf) || 4.0 * delta > tf) {
        return PUMA560_BAD_TIMING;
    }
    b->x0 = x0;
    b->xf = xf;
    b->tf = tf;
    b->delta = delta;
    /* line through (delta, x0) and (tf - delta, xf) */
    b->velocity = (xf - x0) / (tf - 2.0 * delta);
    x02 = x0 + b->velocity * delta;                 /* on the line at t = 2 delta */
    xf1 = xf - b->velocity * delta;                 /* on the line at t = tf - 2 delta */
    /* fourth-order blends: zero acceleration at both ends; I-70 holds, so a5 = 0 */
    puma560_quintic_coefficients(x0, 0.0, 0.0, x02, b->velocity, 0.0, 2.0 * delta, b->start);
    puma560_quintic_coefficients(xf1, b->velocity, 0.0, xf, 0.0, 0.0, 2.0 * delta, b->end);
    return PUMA560_OK;
}

void puma560_blend_eval(const puma560_blend *b, double t, double *x, double *v, double *a)
{
    if (t <= 0.0) {
        *x = b->x0;
        *v = *a = 0.0;
    } else if (t < 2.0 * b->delta) {
        puma560_polynomial_eval(b->start, t, x, v, a);
    } else if (t <= b->tf - 2.0 * b->delta) {
        *x = b->x0 + b->velocity * (t - b->delta);
        *v = b->velocity;
        *a = 0.0;
    } else if (t < b->tf) {
        puma560_polynomial_eval(b->end, t - (b->tf - 2.0 * b->delta), x, v, a);
    } else {
        *x = b->xf;
        *v = *a = 0.0;
    }
}

int puma560_joint_traj_start(puma560_joint_traj *tr, double t0, const double q_start[],
                             const double q_goal[], double tf, double delta)
{
    puma560_blend staged[PUMA560_NQ];
    int i, s;
    for (i = 0; i < PUMA560_NQ; ++i) {
        s = puma560_blend_init(&staged[i], q_start[i], q_goal[i], tf, delta);
        if (s != PUMA560_OK) {
            /* BAD_INPUT (a non-finite position) or BAD_TIMING; the motion is kept */
            tr->status = s;
            return tr->status;
        }
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        tr->joint[i] = staged[i];
    }
    tr->t0 = t0;
    tr->status = PUMA560_OK;
    return tr->status;
}

void puma560_joint_traj_eval(const puma560_joint_traj *tr, double t, double qd[], double dqd[],
                             double ddqd[])
{
    int i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        puma560_blend_eval(&tr->joint[i], t - tr->t0, &qd[i], &dqd[i], &ddqd[i]);
    }
}

static const int puma560_revolute[PUMA560_NQ] = { 1, 1, 1, 1, 1, 1 };

/* Joint i's angle shifted by the multiple of 2 pi that brings it nearest
 * reference while inside the joint's limits (the angle itself for a
 * prismatic joint, or when no shift fits). */
static double puma560_wrap_within(int i, double angle, double reference)
{
    const double turn = 2.0 * ROBOGEN_PI, slack = 1e-9;
    double best = angle, best_distance = INFINITY, near;
    int k;
    if (!puma560_revolute[i]) {
        return angle;
    }
    near = robogen_unwrap_near(angle, reference);
    for (k = -1; k <= 1; ++k) {
        const double c = near + turn * k;
        if (c >= puma560_q_lower[i] - slack && c <= puma560_q_upper[i] + slack
            && fabs(c - reference) < best_distance) {
            best = c;
            best_distance = fabs(c - reference);
        }
    }
    return best;
}

/* IK of one tool position nearest q_ref: the closed form's branches where the
 * robot has one (branch 0..3, or -1: the nearest of all), else damped least
 * squares from q_ref (branch ignored); revolute angles are then shifted by
 * 2 pi k to lie nearest q_ref inside the joint limits. BAD_INPUT for a bad
 * branch or a non-finite r, q_ref or p; UNREACHABLE when no branch reaches r. */
static int puma560_ik_near(const double r[3], const double q_ref[], const double p[], int branch,
                           double q[])
{
    double residual;
    int i, s;
    (void)branch;
    s = puma560_ik_numeric(r, q_ref, p, 100, 1e-12, q, &residual);
    if (s != PUMA560_OK) {
        return (s == PUMA560_BAD_INPUT || s == PUMA560_NOT_FINITE) ? s : PUMA560_UNREACHABLE;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        q[i] = puma560_wrap_within(i, q[i], q_ref[i]);
    }
    return PUMA560_OK;
}

int puma560_free_traj_start(puma560_joint_traj *tr, double t0, const double r_start[3],
                            const double r_goal[3], double tf, double delta, int branch,
                            const double q_hint[], const double p[])
{
    double qa[PUMA560_NQ], qb[PUMA560_NQ];
    int s;
    s = puma560_ik_near(r_start, q_hint, p, branch, qa);
    if (s == PUMA560_OK || s == PUMA560_SINGULAR) {
        s = puma560_ik_near(r_goal, qa, p, branch, qb);
    }
    if (s != PUMA560_OK && s != PUMA560_SINGULAR) {
        tr->status = s;  /* UNREACHABLE, BAD_INPUT or NOT_FINITE */
        return tr->status;
    }
    return puma560_joint_traj_start(tr, t0, qa, qb, tf, delta);
}

int puma560_via_traj_start(puma560_via_traj *tr, double t0, int count, const double t[],
                           const double q[])
{
    double vel[PUMA560_MAX_VIA][PUMA560_NQ];
    int k, i;
    if (count < 2 || count > PUMA560_MAX_VIA) {
        return PUMA560_BAD_INPUT;
    }
    for (k = 0; k < count; ++k) {
        if (!isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1]))) {
            return PUMA560_BAD_TIMING;
        }
    }
    for (k = 0; k < count * PUMA560_NQ; ++k) {
        if (!isfinite(q[k])) {
            return PUMA560_BAD_INPUT;
        }
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        vel[0][i] = vel[count - 1][i] = 0.0;
        for (k = 1; k < count - 1; ++k) {
            double before = (q[k * PUMA560_NQ + i] - q[(k - 1) * PUMA560_NQ + i]) / (t[k] - t[k - 1]);
            double after = (q[(k + 1) * PUMA560_NQ + i] - q[k * PUMA560_NQ + i]) / (t[k + 1] - t[k]);
            vel[k][i] = (before * after > 0.0) ? 0.5 * (before + after) : 0.0;
        }
    }
    tr->count = count;
    tr->t0 = t0;
    for (k = 0; k < count; ++k) {
        tr->t[k] = t[k];
    }
    for (k = 0; k + 1 < count; ++k) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            puma560_quintic_coefficients(q[k * PUMA560_NQ + i], vel[k][i], 0.0, q[(k + 1) * PUMA560_NQ + i], vel[k + 1][i], 0.0,
                                       t[k + 1] - t[k], tr->c[k][i]);
        }
    }
    return PUMA560_OK;
}

void puma560_via_traj_eval(const puma560_via_traj *tr, double t, double qd[], double dqd[],
                           double ddqd[])
{
    double local = t - tr->t0;
    int k = 0, i;
    if (local <= tr->t[0]) {
        local = tr->t[0];
    }
    if (local >= tr->t[tr->count - 1]) {
        local = tr->t[tr->count - 1];
    }
    while (k < tr->count - 2 && local > tr->t[k + 1]) {
        ++k;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        puma560_polynomial_eval(tr->c[k][i], local - tr->t[k], &qd[i], &dqd[i], &ddqd[i]);
    }
}

int puma560_fourier_traj_start(puma560_fourier_traj *tr, double t0, double period, int harmonics,
                               const double q0[], const double a[], const double b[])
{
    int i, l;
    if (!isfinite(t0) || !isfinite(period) || !(period > 0.0)) {
        return PUMA560_BAD_TIMING;
    }
    if (harmonics < 1 || harmonics > PUMA560_MAX_HARMONICS) {
        return PUMA560_BAD_INPUT;
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        if (!isfinite(q0[i])) {
            return PUMA560_BAD_INPUT;
        }
        for (l = 0; l < harmonics; ++l) {
            const int k = i * PUMA560_MAX_HARMONICS + l;
            if (!isfinite(a[k]) || !isfinite(b[k])) {
                return PUMA560_BAD_INPUT;
            }
        }
    }
    tr->t0 = t0;
    tr->period = period;
    tr->harmonics = harmonics;
    for (i = 0; i < PUMA560_NQ; ++i) {
        tr->q0[i] = q0[i];
    }
    for (i = 0; i < PUMA560_NQ * PUMA560_MAX_HARMONICS; ++i) {
        tr->a[i] = a[i];
        tr->b[i] = b[i];
    }
    return PUMA560_OK;
}

/* sin and cos of w l t for l = 1..L by the angle-addition recurrence from those of w t
 * (one sin and one cos per sample; the recurrence loses about L ulps) */
void puma560_fourier_traj_eval(const puma560_fourier_traj *tr, double t, double qd[], double dqd[],
                               double ddqd[])
{
    const double w = 2.0 * ROBOGEN_PI / tr->period;
    const double phase = w * fmod(t - tr->t0, tr->period);
    const double s1 = sin(phase), c1 = cos(phase);
    int i, l;
    for (i = 0; i < PUMA560_NQ; ++i) {
        double s = s1, c = c1;
        qd[i] = tr->q0[i];
        dqd[i] = ddqd[i] = 0.0;
        for (l = 0; l < tr->harmonics; ++l) {
            const double wl = w * (l + 1), a = tr->a[i * PUMA560_MAX_HARMONICS + l];
            const double b = tr->b[i * PUMA560_MAX_HARMONICS + l], next = s * c1 + c * s1;
            qd[i] += (a * s - b * c) / wl;
            dqd[i] += a * c + b * s;
            ddqd[i] += wl * (b * c - a * s);
            c = c * c1 - s * s1;
            s = next;
        }
    }
}

static void puma560_path_point(const puma560_task_traj *tr, double s, double ds, double dds,
                               double r[3], double dr[3], double ddr[3])
{
    int i;
    if (tr->kind == PUMA560_PATH_LINE) {
        for (i = 0; i < 3; ++i) {
            double d = tr->rf[i] - tr->r0[i];
            r[i] = tr->r0[i] + s * d;
            dr[i] = ds * d;
            ddr[i] = dds * d;
        }
    } else {
        double a = tr->angle0 + s * tr->sweep;
        double da = ds * tr->sweep, dda = dds * tr->sweep;
        double c = cos(a), sn = sin(a);
        for (i = 0; i < 3; ++i) {
            double pos = c * tr->u[i] + sn * tr->v[i];
            double tan_ = -sn * tr->u[i] + c * tr->v[i];
            r[i] = tr->center[i] + tr->radius * pos;
            dr[i] = tr->radius * tan_ * da;
            ddr[i] = tr->radius * (tan_ * dda - pos * da * da);
        }
    }
}

/* The state a task trajectory holds from its start, also when the start
 * fails: the joints q_start, the start point r_start (in r0), p. */
static void puma560_task_traj_hold(puma560_task_traj *tr, const double r_start[3],
                                   const double q_start[], const double p[])
{
    int i;
    for (i = 0; i < 3; ++i) {
        tr->r0[i] = r_start[i];
    }
    for (i = 0; i < PUMA560_NQ; ++i) {
        tr->q_prev[i] = q_start[i];
    }
    for (i = 0; i < PUMA560_NP; ++i) {
        tr->p[i] = p[i];
    }
}

static int puma560_task_traj_common(puma560_task_traj *tr, double t0, double tf, double delta)
{
    if (!robogen_all_finite(PUMA560_NQ, tr->q_prev) || !robogen_all_finite(PUMA560_NP, tr->p)) {
        tr->status = PUMA560_BAD_INPUT;
        return tr->status;
    }
    if (puma560_blend_init(&tr->s, 0.0, 1.0, tf, delta) != PUMA560_OK) {
        tr->status = PUMA560_BAD_TIMING;
        return tr->status;
    }
    tr->t0 = t0;
    tr->status = PUMA560_OK;
    return tr->status;
}

int puma560_line_traj_start(puma560_task_traj *tr, double t0, const double r0[3],
                            const double rf[3], double tf, double delta, const double q_start[],
                            const double p[])
{
    int i;
    tr->kind = PUMA560_PATH_LINE;
    puma560_task_traj_hold(tr, r0, q_start, p);
    for (i = 0; i < 3; ++i) {
        tr->rf[i] = rf[i];
    }
    if (!robogen_all_finite(3, r0) || !robogen_all_finite(3, rf)) {
        tr->status = PUMA560_BAD_INPUT;
        return tr->status;
    }
    return puma560_task_traj_common(tr, t0, tf, delta);
}

int puma560_circle_traj_start(puma560_task_traj *tr, double t0, const double center[3],
                              const double axis[3], const double r_start[3], double sweep,
                              double tf, double delta, const double q_start[], const double p[])
{
    double n[3], d[3], norm_n, dot = 0.0, radius = 0.0;
    int i;
    puma560_task_traj_hold(tr, r_start, q_start, p);
    norm_n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (!(norm_n > 0.0) || !isfinite(norm_n) || !robogen_all_finite(3, center) || !robogen_all_finite(3, r_start)
        || !isfinite(sweep)) {
        tr->status = PUMA560_BAD_INPUT;
        return tr->status;
    }
    for (i = 0; i < 3; ++i) {
        n[i] = axis[i] / norm_n;
        d[i] = r_start[i] - center[i];
        dot += d[i] * n[i];
    }
    for (i = 0; i < 3; ++i) {
        d[i] -= dot * n[i];  /* the start point projected on the circle's plane */
        radius += d[i] * d[i];
    }
    radius = sqrt(radius);
    if (!(radius > 0.0)) {
        tr->status = PUMA560_BAD_INPUT;
        return tr->status;
    }
    tr->kind = PUMA560_PATH_CIRCLE;
    tr->radius = radius;
    tr->angle0 = 0.0;
    tr->sweep = sweep;
    for (i = 0; i < 3; ++i) {
        tr->center[i] = center[i] + dot * n[i];
        tr->u[i] = d[i] / radius;
    }
    tr->v[0] = n[1] * tr->u[2] - n[2] * tr->u[1];
    tr->v[1] = n[2] * tr->u[0] - n[0] * tr->u[2];
    tr->v[2] = n[0] * tr->u[1] - n[1] * tr->u[0];
    return puma560_task_traj_common(tr, t0, tf, delta);
}

int puma560_task_traj_step(puma560_task_traj *tr, double t, double qd[], double dqd[],
                           double ddqd[], double rd[3], double drd[3], double ddrd[3])
{
    double s, ds, dds, jac[6 * PUMA560_NQ], jdot[6], rhs[PUMA560_NTP], q[PUMA560_NQ];
    int i, status, damped = 0, flag = 0;
    if (tr->status == PUMA560_BAD_TIMING || tr->status == PUMA560_BAD_INPUT) {
        /* a failed start: hold the start (joints q_start, point r_start), at rest */
        for (i = 0; i < PUMA560_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        for (i = 0; i < 3; ++i) {
            rd[i] = tr->r0[i];
            drd[i] = ddrd[i] = 0.0;
        }
        return tr->status;
    }
    puma560_blend_eval(&tr->s, t - tr->t0, &s, &ds, &dds);
    puma560_path_point(tr, s, ds, dds, rd, drd, ddrd);
    status = puma560_ik_near(rd, tr->q_prev, tr->p, -1, q);
    if (status != PUMA560_OK && status != PUMA560_SINGULAR) {
        tr->status = status;
        for (i = 0; i < PUMA560_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        return status;
    }
    puma560_jacobian(q, tr->p, jac);
    for (i = 0; i < PUMA560_NTP; ++i) {
        rhs[i] = drd[puma560_task_rows[i]];
    }
    /* dq = J^-1 dr */
    puma560_task_inverse(PUMA560_NTP, puma560_task_rows, jac, rhs, 0.00616472, 0.05, dqd, &damped);
    puma560_jacobian_dot_dq(q, dqd, tr->p, jdot);
    for (i = 0; i < PUMA560_NTP; ++i) {
        rhs[i] = ddrd[puma560_task_rows[i]] - jdot[puma560_task_rows[i]];
    }
    /* ddq = J^-1 (ddr - dJ dq) */
    puma560_task_inverse(PUMA560_NTP, puma560_task_rows, jac, rhs, 0.00616472, 0.05, ddqd, &flag);
    for (i = 0; i < PUMA560_NQ; ++i) {
        qd[i] = q[i];
        tr->q_prev[i] = q[i];
    }
    tr->status = (damped || flag) ? PUMA560_DAMPED : PUMA560_OK;
    return tr->status;
}
