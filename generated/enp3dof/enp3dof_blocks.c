/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/blocks/ROBOT_blocks.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "enp3dof_blocks.h"
#include "robogen_numeric.h"

const double enp3dof_default_pd_kp[ENP3DOF_NQ] = { 555.341208333, 383.498708333, 103.918604167 };
const double enp3dof_default_pd_kd[ENP3DOF_NQ] = { 22.1986324583, 15.3249324583, 4.14172829167 };
const double enp3dof_default_pid_kp[ENP3DOF_NQ] = { 1666.023625, 1150.496125, 311.7558125 };
const double enp3dof_default_pid_ki[ENP3DOF_NQ] = { 27767.0604167, 19174.9354167, 5195.93020833 };
const double enp3dof_default_pid_kd[ENP3DOF_NQ] = { 33.305456625, 22.994906625, 6.220100375 };
const double enp3dof_default_ctc_kp = 2500.0;
const double enp3dof_default_ctc_kd = 100.0;
const double enp3dof_default_u_max[ENP3DOF_NQ] = { 4.49985, 4.49985, 4.49985 };
const double enp3dof_default_adaptive_lambda[ENP3DOF_NQ] = { 50.0, 50.0, 50.0 };
const double enp3dof_default_adaptive_kd[ENP3DOF_NQ] = { 11.1068241667, 7.66997416667,
                                                         2.07837208333 };
const double enp3dof_default_adaptive_gamma = 2.05604646199;
const double enp3dof_default_adaptive_theta_max = 4.25;

static const int enp3dof_task_rows[ENP3DOF_NTP] = { 0, 1, 2 };

/* Drive data at the default parameters (0 where the robot file gives none). */
static const double enp3dof_drive_i_max[ENP3DOF_NQ] = { 1.5, 1.5, 1.5 };
static const double enp3dof_drive_v_max[ENP3DOF_NQ] = { 18.0, 18.0, 18.0 };
static const double enp3dof_drive_torque_per_amp[ENP3DOF_NQ] = { 2.9999, 2.9999, 2.9999 };

/* A sample time the discrete blocks can use: positive and finite. */
static int enp3dof_ts_ok(double ts)
{
    return ts > 0.0 && isfinite(ts);
}

/* Unusable sample time: zero output, state untouched. */
static int enp3dof_bad_timing(double u[])
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        u[i] = 0.0;
    }
    return ENP3DOF_BAD_TIMING;
}

/* Damped inverse of the m rows J_t = J(rows, :) (m <= 6) of the geometric Jacobian:
 * out = J_t^T (J_t J_t^T + lambda^2 I)^-1 rhs, lambda^2 = lambda_max^2 (1 - (w/w0)^2)
 * for w < w0 (0 above), w = sqrt(det(J_t J_t^T)). *damped is set when lambda > 0.
 * jac: the 6 x NQ geometric Jacobian at q; rhs: m entries. Returns w. */
static double enp3dof_task_inverse(int m, const int rows[], const double jac[], const double rhs[], double w0,
                                   double lambda_max, double out[], int *damped)
{
    double gram[36], chol[36], y[6];
    double w = 1.0, lambda2 = 0.0;
    int i, k;
    robogen_row_gram(m, rows, ENP3DOF_NQ, jac, 0.0, gram);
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
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            out[k] = 0.0;
        }
        *damped = 1;
        return w;
    }
    for (k = 0; k < ENP3DOF_NQ; ++k) {
        double s = 0.0;
        for (i = 0; i < m; ++i) {
            s += jac[rows[i] + 6 * k] * y[i];
        }
        out[k] = s;
    }
    return w;
}

/* ---------------------------------------------------------------- PD */

void enp3dof_pd_defaults(enp3dof_pd_params *prm, double ts)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->kp[i] = enp3dof_default_pd_kp[i];
        prm->kd[i] = enp3dof_default_pd_kd[i];
        prm->u_max[i] = enp3dof_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void enp3dof_pd_reset(enp3dof_pd_state *st)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->d[i] = 0.0;
    }
    st->started = 0;
}

/* derivative term with the optional low-pass a/(s+a), discretised exactly */
static double enp3dof_derivative(double raw, double *state, int started, double a, double ts)
{
    if (a > 0.0 && started) {
        *state += (1.0 - exp(-a * ts)) * (raw - *state);
    } else {
        *state = raw;
    }
    return *state;
}

int enp3dof_pd_step(const enp3dof_pd_params *prm, enp3dof_pd_state *st, const double qd[],
                    const double dqd[], const double q[], const double dq[], double u[])
{
    int i, clipped = 0;
    if (prm->filter_a > 0.0 && !enp3dof_ts_ok(prm->ts)) {
        return enp3dof_bad_timing(u);
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = enp3dof_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
                                      prm->ts);
        u[i] = robogen_saturate(prm->kp[i] * (qd[i] - q[i]) + d, prm->u_max[i], &clipped);
    }
    st->started = 1;
    return clipped ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

/* ---------------------------------------------------------------- PID */

void enp3dof_pid_defaults(enp3dof_pid_params *prm, double ts)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->kp[i] = enp3dof_default_pid_kp[i];
        prm->ki[i] = enp3dof_default_pid_ki[i];
        prm->kd[i] = enp3dof_default_pid_kd[i];
        prm->u_max[i] = enp3dof_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void enp3dof_pid_reset(enp3dof_pid_state *st)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->integral[i] = 0.0;
        st->d[i] = 0.0;
    }
    st->started = 0;
}

int enp3dof_pid_step(const enp3dof_pid_params *prm, enp3dof_pid_state *st, const double qd[],
                     const double dqd[], const double q[], const double dq[], double u[])
{
    int i, any = 0;
    if (!enp3dof_ts_ok(prm->ts)) {
        return enp3dof_bad_timing(u);
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        int clipped = 0;
        double e = qd[i] - q[i];
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = enp3dof_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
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
    return any ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

/* ------------------------------------------------------- digital PID */

void enp3dof_dpid_reset(enp3dof_dpid_state *st)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->e1[i] = st->e2[i] = st->u1[i] = st->u2[i] = st->sum[i] = 0.0;
        st->integral[i] = st->d[i] = 0.0;
    }
}

void enp3dof_tustin_pid_coefficients(double kp, double ki, double kd, double ts, double b[3])
{
    b[0] = kp + ki * ts / 2.0 + 2.0 * kd / ts;   /* IV.17 */
    b[1] = ki * ts - 4.0 * kd / ts;
    b[2] = -kp + ki * ts / 2.0 + 2.0 * kd / ts;
}

int enp3dof_dpid_step(const enp3dof_dpid_params *prm, enp3dof_dpid_state *st, const double e[],
                      double u[])
{
    const double a = prm->filter_a;
    const int filtered = a > 0.0 && isfinite(a);
    int i, any = 0;
    if (!enp3dof_ts_ok(prm->ts)) {
        return enp3dof_bad_timing(u);
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        int clipped = 0;
        double raw, integral = 0.0, d = 0.0;
        if (filtered) {
            const double de = e[i] - st->e1[i];
            if (prm->form == ENP3DOF_DPID_TUSTIN) {
                integral = st->integral[i] + prm->ki[i] * prm->ts / 2.0 * (e[i] + st->e1[i]);
                d = ((2.0 - a * prm->ts) * st->d[i] + 2.0 * prm->kd[i] * a * de) / (2.0 + a * prm->ts);
            } else {
                integral = prm->ki[i] * prm->ts * (st->sum[i] + e[i]);
                d = (st->d[i] + prm->kd[i] * a * de) / (1.0 + a * prm->ts);
            }
            raw = prm->kp[i] * e[i] + integral + d;
        } else if (prm->form == ENP3DOF_DPID_TUSTIN) {
            double b[3];
            enp3dof_tustin_pid_coefficients(prm->kp[i], prm->ki[i], prm->kd[i], prm->ts, b);
            raw = st->u2[i] + b[0] * e[i] + b[1] * st->e1[i] + b[2] * st->e2[i];
        } else {
            double sum = st->sum[i] + e[i];
            raw = prm->kp[i] * e[i] + prm->ki[i] * prm->ts * sum + prm->kd[i] / prm->ts * (e[i] - st->e1[i]);
        }
        u[i] = robogen_saturate(raw, prm->u_max[i], &clipped);
        /* conditional integration, except for the unfiltered Tustin form, whose
         * clipped output history does the same */
        if (filtered || prm->form != ENP3DOF_DPID_TUSTIN) {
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
    return any ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

/* ------------------------------------------------- computed torque */

void enp3dof_ctc_defaults(enp3dof_ctc_params *prm)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->kp[i] = enp3dof_default_ctc_kp;
        prm->kd[i] = enp3dof_default_ctc_kd;
        prm->u_max[i] = enp3dof_default_u_max[i];
    }
    for (i = 0; i < ENP3DOF_NP; ++i) {
        prm->p[i] = enp3dof_default_params[i];
    }
}

static int enp3dof_clip_all(const double u_max[], double tau[])
{
    int i, clipped = 0;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tau[i] = robogen_saturate(tau[i], u_max[i], &clipped);
    }
    return clipped;
}

int enp3dof_ctc_joint_step(const enp3dof_ctc_params *prm, const double qd[], const double dqd[],
                           const double ddqd[], const double q[], const double dq[], double tau[])
{
    double uq[ENP3DOF_NQ];
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        uq[i] = ddqd[i] + prm->kd[i] * (dqd[i] - dq[i]) + prm->kp[i] * (qd[i] - q[i]);  /* I-81 */
    }
    enp3dof_inverse_dynamics(q, dq, uq, prm->p, tau);                               /* I-80 */
    return enp3dof_clip_all(prm->u_max, tau) ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

/* ------------------------------------------------------------ adaptive computed torque */
static const double enp3dof_adaptive_default_basis[10] = { 1.0, 0.28, 0.0, 0.0, 0.0, 0.0, 0.0,
                                                           0.0784, 0.0, 0.0784 };

void enp3dof_adaptive_defaults(enp3dof_adaptive_params *prm)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->lambda[i] = enp3dof_default_adaptive_lambda[i];
        prm->kd[i] = enp3dof_default_adaptive_kd[i];
        prm->u_max[i] = enp3dof_default_u_max[i];
    }
    for (i = 0; i < ENP3DOF_NP; ++i) {
        prm->p[i] = enp3dof_default_params[i];
    }
    prm->count = 1;
    for (i = 0; i < 10 * ENP3DOF_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? enp3dof_adaptive_default_basis[i] : 0.0;
    }
    for (i = 0; i < ENP3DOF_MAX_ADAPT; ++i) {
        prm->gamma[i] = enp3dof_default_adaptive_gamma;
        prm->theta_min[i] = 0.0;
        prm->theta_max[i] = enp3dof_default_adaptive_theta_max;
    }
    prm->ts = 1e-3;
}

void enp3dof_adaptive_reset(const enp3dof_adaptive_params *prm, enp3dof_adaptive_state *st,
                            const double theta0[])
{
    int j;
    for (j = 0; j < ENP3DOF_MAX_ADAPT; ++j) {
        double t = j < prm->count ? theta0[j] : 0.0;
        if (j < prm->count && t < prm->theta_min[j]) t = prm->theta_min[j];
        if (j < prm->count && t > prm->theta_max[j]) t = prm->theta_max[j];
        st->theta[j] = t;
    }
}

/* phi = Y_n basis (NQ x count, column-major) from the last link's ten regressor columns
 * y_n (NQ x 10, column-major): the estimates' regressor in the adaptive and RLS blocks */
static void enp3dof_basis_regressor(const double y_n[], const double basis[], int count,
                                    double phi[])
{
    int i, j, k;
    for (j = 0; j < count; ++j) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            double sum = 0.0;
            for (k = 0; k < 10; ++k) {
                sum += y_n[i + ENP3DOF_NQ * k] * basis[10 * j + k];
            }
            phi[i + ENP3DOF_NQ * j] = sum;
        }
    }
}

static int enp3dof_adaptive_settings_ok(const enp3dof_adaptive_params *prm)
{
    int j;
    if (prm->count < 1 || prm->count > ENP3DOF_MAX_ADAPT || !robogen_all_finite(ENP3DOF_NQ, prm->lambda)
        || !robogen_all_finite(ENP3DOF_NQ, prm->kd) || !robogen_all_finite(ENP3DOF_NP, prm->p)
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

int enp3dof_adaptive_step(const enp3dof_adaptive_params *prm, enp3dof_adaptive_state *st, const double qd[],
                          const double dqd[], const double ddqd[], const double q[], const double dq[], double tau[])
{
    /* column-major n x NR regressors; the last link's columns start at 10 (n - 1) */
    static const int first = 10 * (ENP3DOF_NQ - 1);
    double ya[ENP3DOF_NQ * ENP3DOF_NR], yp[ENP3DOF_NQ * ENP3DOF_NR], ym[ENP3DOF_NQ * ENP3DOF_NR];
    double mass[ENP3DOF_NQ * ENP3DOF_NQ], cor[ENP3DOF_NQ * ENP3DOF_NQ], grav[ENP3DOF_NQ], fric[ENP3DOF_NQ];
    double v[ENP3DOF_NQ], a[ENP3DOF_NQ], s[ENP3DOF_NQ], plus[ENP3DOF_NQ], minus[ENP3DOF_NQ],
           zero[ENP3DOF_NQ];
    double yn[ENP3DOF_NQ * 10], phi[ENP3DOF_NQ * ENP3DOF_MAX_ADAPT];
    int i, j, k, projected = 0;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tau[i] = 0.0;
    }
    if (!(robogen_all_finite(ENP3DOF_NQ, qd) && robogen_all_finite(ENP3DOF_NQ, dqd)
          && robogen_all_finite(ENP3DOF_NQ, ddqd) && robogen_all_finite(ENP3DOF_NQ, q)
          && robogen_all_finite(ENP3DOF_NQ, dq) && enp3dof_adaptive_settings_ok(prm))) {
        return ENP3DOF_BAD_INPUT;
    }
    if (!(prm->ts > 0.0) || !isfinite(prm->ts)) {
        return ENP3DOF_BAD_TIMING;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        const double e = qd[i] - q[i];
        v[i] = dqd[i] + prm->lambda[i] * e;
        a[i] = ddqd[i] + prm->lambda[i] * (dqd[i] - dq[i]);
        s[i] = v[i] - dq[i];
        plus[i] = dq[i] + v[i];
        minus[i] = dq[i] - v[i];
        zero[i] = 0.0;
    }
    /* the nominal model: M a + C(q, dq) v + g + friction(dq) */
    enp3dof_mass_matrix(q, prm->p, mass);
    enp3dof_coriolis_matrix(q, dq, prm->p, cor);
    enp3dof_gravity(q, prm->p, grav);
    enp3dof_friction(dq, prm->p, fric);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tau[i] = grav[i] + fric[i] + prm->kd[i] * s[i];
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            tau[i] += mass[i + ENP3DOF_NQ * k] * a[k] + cor[i + ENP3DOF_NQ * k] * v[k];
        }
    }
    /* the last link's Slotine-Li columns, then phi = Y_n basis (n x count) */
    enp3dof_regressor(q, zero, a, prm->p, ya);
    enp3dof_regressor(q, plus, zero, prm->p, yp);
    enp3dof_regressor(q, minus, zero, prm->p, ym);
    for (k = 0; k < 10; ++k) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            const int at = i + ENP3DOF_NQ * (first + k);
            yn[i + ENP3DOF_NQ * k] = ya[at] + 0.25 * (yp[at] - ym[at]);
        }
    }
    enp3dof_basis_regressor(yn, prm->basis, prm->count, phi);
    for (j = 0; j < prm->count; ++j) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            tau[i] += phi[i + ENP3DOF_NQ * j] * st->theta[j];
        }
    }
    /* the gradient update, projected on the bounds */
    for (j = 0; j < prm->count; ++j) {
        double rate = 0.0, t;
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            rate += phi[i + ENP3DOF_NQ * j] * s[i];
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
    if (enp3dof_clip_all(prm->u_max, tau)) {
        return ENP3DOF_SATURATED;
    }
    return projected ? ENP3DOF_PROJECTED : ENP3DOF_OK;
}

/* ----------------------------------------- recursive least squares with forgetting */
void enp3dof_rls_defaults(enp3dof_rls_params *prm)
{
    int i;
    prm->lambda = 0.995;
    prm->p0 = enp3dof_default_adaptive_theta_max * enp3dof_default_adaptive_theta_max;
    prm->count = 1;
    prm->trace_max = prm->p0;
    for (i = 0; i < 10 * ENP3DOF_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? enp3dof_adaptive_default_basis[i] : 0.0;
    }
    prm->filter_a = 50.0;
    prm->ts = 1e-3;
    for (i = 0; i < ENP3DOF_NP; ++i) {
        prm->p[i] = enp3dof_default_params[i];
    }
}

void enp3dof_rls_reset(const enp3dof_rls_params *prm, enp3dof_rls_state *st, const double theta0[])
{
    const int n = prm->count >= 1 && prm->count <= ENP3DOF_MAX_ADAPT ? prm->count : 0;
    int i, j;
    for (j = 0; j < ENP3DOF_MAX_ADAPT; ++j) {
        st->theta[j] = j < n ? theta0[j] : 0.0;
    }
    for (i = 0; i < ENP3DOF_MAX_ADAPT * ENP3DOF_MAX_ADAPT; ++i) {
        st->P[i] = 0.0;
    }
    for (j = 0; j < n; ++j) {
        st->P[j + n * j] = prm->p0;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->qf[i] = st->dqf[i] = st->tauf[i] = 0.0;
    }
    st->samples = 0;
}

static int enp3dof_rls_settings_ok(const enp3dof_rls_params *prm)
{
    return prm->count >= 1 && prm->count <= ENP3DOF_MAX_ADAPT && prm->lambda > 0.0 && prm->lambda <= 1.0
           && prm->p0 > 0.0 && isfinite(prm->p0) && prm->trace_max > 0.0 && isfinite(prm->trace_max)
           && prm->filter_a >= 0.0 && isfinite(prm->filter_a) && robogen_all_finite(ENP3DOF_NP, prm->p)
           && robogen_all_finite(10 * prm->count, prm->basis);
}

int enp3dof_rls_step(const enp3dof_rls_params *prm, enp3dof_rls_state *st, const double q[], const double dq[],
                     const double tau[], double theta_out[])
{
    /* column-major NQ x NR regressor; the last link's columns start at 10 (NQ - 1) */
    static const int first = 10 * (ENP3DOF_NQ - 1);
    double reg[ENP3DOF_NQ * ENP3DOF_NR], nominal[ENP3DOF_NQ];
    double qf[ENP3DOF_NQ], dqf[ENP3DOF_NQ], tauf[ENP3DOF_NQ], qm[ENP3DOF_NQ], dqm[ENP3DOF_NQ],
           ddqm[ENP3DOF_NQ];
    double phi[ENP3DOF_NQ * ENP3DOF_MAX_ADAPT], pphi[ENP3DOF_MAX_ADAPT * ENP3DOF_NQ], gain[ENP3DOF_MAX_ADAPT * ENP3DOF_NQ];
    double inno[ENP3DOF_NQ * ENP3DOF_NQ], e[ENP3DOF_NQ], w[ENP3DOF_NQ];
    double theta[ENP3DOF_MAX_ADAPT], pn[ENP3DOF_MAX_ADAPT * ENP3DOF_MAX_ADAPT];
    double alpha, trace = 0.0, forget;
    int i, j, l, n = prm->count, status = ENP3DOF_OK;
    for (j = 0; j < ENP3DOF_MAX_ADAPT; ++j) {
        theta_out[j] = st->theta[j];
    }
    if (!(robogen_all_finite(ENP3DOF_NQ, q) && robogen_all_finite(ENP3DOF_NQ, dq) && robogen_all_finite(ENP3DOF_NQ, tau)
          && enp3dof_rls_settings_ok(prm))) {
        return ENP3DOF_BAD_INPUT;
    }
    if (!enp3dof_ts_ok(prm->ts)) {
        return ENP3DOF_BAD_TIMING;
    }
    /* the low-pass a/(s + a), discretised exactly (a step response reaches 1 - exp(-a t)) */
    alpha = prm->filter_a > 0.0 ? 1.0 - exp(-prm->filter_a * prm->ts) : 1.0;
    if (st->samples == 0) {  /* the filters of q and dq start at the first sample */
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            st->qf[i] = q[i];
            st->dqf[i] = dq[i];
        }
        st->samples = 1;
        return ENP3DOF_OK;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        qf[i] = st->qf[i] + alpha * (q[i] - st->qf[i]);
        dqf[i] = st->dqf[i] + alpha * (dq[i] - st->dqf[i]);
        tauf[i] = st->samples == 1 ? tau[i] : st->tauf[i] + alpha * (tau[i] - st->tauf[i]);
        qm[i] = 0.5 * (qf[i] + st->qf[i]);     /* the last sample's midpoint */
        dqm[i] = 0.5 * (dqf[i] + st->dqf[i]);
        ddqm[i] = (dqf[i] - st->dqf[i]) / prm->ts;  /* its mean acceleration */
    }
    enp3dof_regressor(qm, dqm, ddqm, prm->p, reg);
    enp3dof_inverse_dynamics(qm, dqm, ddqm, prm->p, nominal);
    enp3dof_basis_regressor(reg + ENP3DOF_NQ * first, prm->basis, n, phi);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        e[i] = tauf[i] - nominal[i];
        for (j = 0; j < n; ++j) {
            /* the prediction error y - phi theta */
            e[i] -= phi[i + ENP3DOF_NQ * j] * st->theta[j];
        }
    }
    /* P phi^T (n x NQ), then the innovation matrix lambda I + phi P phi^T (NQ x NQ) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            double sum = 0.0;
            for (l = 0; l < n; ++l) {
                sum += st->P[j + n * l] * phi[i + ENP3DOF_NQ * l];
            }
            pphi[j + n * i] = sum;
        }
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        for (l = 0; l < ENP3DOF_NQ; ++l) {
            double sum = i == l ? prm->lambda : 0.0;
            for (j = 0; j < n; ++j) {
                sum += phi[i + ENP3DOF_NQ * j] * pphi[j + n * l];
            }
            inno[i + ENP3DOF_NQ * l] = sum;
        }
    }
    if (robogen_cholesky(ENP3DOF_NQ, inno) != 0) {
        return ENP3DOF_NOT_POSITIVE;
    }
    /* K = P phi^T S^-1: row j of K solves S x = row j of P phi^T (S symmetric) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            w[i] = pphi[j + n * i];
        }
        robogen_cholesky_solve(ENP3DOF_NQ, inno, w);
        theta[j] = st->theta[j];
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            gain[j + n * i] = w[i];
            theta[j] += w[i] * e[i];
        }
    }
    /* P - K phi P = P - K (P phi^T)^T, symmetrised */
    for (j = 0; j < n; ++j) {
        for (l = 0; l < n; ++l) {
            double sum = st->P[j + n * l];
            for (i = 0; i < ENP3DOF_NQ; ++i) {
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
        status = ENP3DOF_NOT_EXCITED;
    }
    if (!(robogen_all_finite(n, theta) && robogen_all_finite(n * n, pn) && forget > 0.0)) {
        return ENP3DOF_NOT_FINITE;
    }
    for (j = 0; j < n * n; ++j) {
        st->P[j] = pn[j] / forget;
    }
    for (j = 0; j < n; ++j) {
        st->theta[j] = theta_out[j] = theta[j];
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->qf[i] = qf[i];
        st->dqf[i] = dqf[i];
        st->tauf[i] = tauf[i];
    }
    st->samples = 2;
    return status;
}

/* The task-space computed torques' status: tau clipped to u_max; DAMPED has priority over SATURATED. */
static int enp3dof_task_status(const double u_max[], int damped, double tau[])
{
    if (enp3dof_clip_all(u_max, tau) && !damped) {
        return ENP3DOF_SATURATED;
    }
    return damped ? ENP3DOF_DAMPED : ENP3DOF_OK;
}

void enp3dof_ctc_task_defaults(enp3dof_ctc_task_params *prm)
{
    int i;
    for (i = 0; i < ENP3DOF_NTP; ++i) {
        prm->kp[i] = enp3dof_default_ctc_kp;
        prm->kd[i] = enp3dof_default_ctc_kd;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->u_max[i] = enp3dof_default_u_max[i];
    }
    for (i = 0; i < ENP3DOF_NP; ++i) {
        prm->p[i] = enp3dof_default_params[i];
    }
    prm->w0 = 0.00181484;
    prm->lambda_max = 0.05;
    prm->kd_null = enp3dof_default_ctc_kd;
}

int enp3dof_ctc_task_step(const enp3dof_ctc_task_params *prm, const double rd[], const double drd[],
                          const double ddrd[], const double q[], const double dq[], double tau[])
{
    double jac[6 * ENP3DOF_NQ], r[3], jdot[6], rhs[ENP3DOF_NTP], ddq[ENP3DOF_NQ];
    int i, k, damped = 0;
    enp3dof_position(q, prm->p, r);
    enp3dof_jacobian(q, prm->p, jac);
    enp3dof_jacobian_dot_dq(q, dq, prm->p, jdot);
    for (i = 0; i < ENP3DOF_NTP; ++i) {
        int row = enp3dof_task_rows[i];
        double rate = 0.0;
        for (k = 0; k < ENP3DOF_NQ; ++k) {
            rate += jac[row + 6 * k] * dq[k];
        }
        /* I-86 servo, then I-84: u_r - dJ dq */
        rhs[i] = ddrd[row] + prm->kd[i] * (drd[row] - rate) + prm->kp[i] * (rd[row] - r[row]) - jdot[row];
    }
    enp3dof_task_inverse(ENP3DOF_NTP, enp3dof_task_rows, jac, rhs, prm->w0, prm->lambda_max, ddq,
                         &damped);
    enp3dof_inverse_dynamics(q, dq, ddq, prm->p, tau);  /* I-85 */
    return enp3dof_task_status(prm->u_max, damped, tau);
}

/* ------------------------------------------------------------ cascade */

void enp3dof_cascade_defaults(enp3dof_cascade_params *prm)
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        prm->outer.kp[i] = enp3dof_default_pid_kp[i];
        prm->outer.ki[i] = enp3dof_default_pid_ki[i];
        prm->outer.kd[i] = enp3dof_default_pid_kd[i];
        /* gain 1: the torque the current limit allows */
        prm->outer.u_max[i] = enp3dof_drive_i_max[i] * enp3dof_drive_torque_per_amp[i];
        prm->i_max[i] = enp3dof_drive_i_max[i];
        prm->v_max[i] = enp3dof_drive_v_max[i];
        prm->torque_per_amp[i] = enp3dof_drive_torque_per_amp[i];
    }
    prm->outer.ts = 1e-3;
    prm->outer.form = ENP3DOF_DPID_TUSTIN;
    prm->outer.filter_a = 0.0;
    prm->gain = 1.0;
    prm->kp_i = 1.0;
    prm->ki_i = 1000.0;
    prm->ts_inner = 1e-4;
}

void enp3dof_cascade_reset(enp3dof_cascade_state *st)
{
    int i;
    enp3dof_dpid_reset(&st->outer);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        st->i_ref[i] = 0.0;
        st->integral[i] = 0.0;
    }
}

int enp3dof_cascade_outer_step(const enp3dof_cascade_params *prm, enp3dof_cascade_state *st,
                               const double e[])
{
    double torque[ENP3DOF_NQ];
    int i, clipped = 0;
    const int outer = enp3dof_dpid_step(&prm->outer, &st->outer, e, torque);
    if (outer == ENP3DOF_BAD_TIMING) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            st->i_ref[i] = 0.0;
        }
        return ENP3DOF_BAD_TIMING;
    }
    /* the outer PID met its torque limit: anti-windup engaged */
    clipped = outer == ENP3DOF_SATURATED;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        double amps = prm->torque_per_amp[i] > 0.0 ? prm->gain * torque[i] / prm->torque_per_amp[i] : 0.0;
        st->i_ref[i] = robogen_saturate(amps, prm->i_max[i], &clipped);
    }
    return clipped ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

int enp3dof_cascade_inner_step(const enp3dof_cascade_params *prm, enp3dof_cascade_state *st,
                               const double current[], double voltage[])
{
    int i, any = 0;
    if (!enp3dof_ts_ok(prm->ts_inner)) {
        return enp3dof_bad_timing(voltage);
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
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
    return any ? ENP3DOF_SATURATED : ENP3DOF_OK;
}

/* ------------------------------------------------------- trajectories */

void enp3dof_quintic_coefficients(double x0, double v0, double a0, double xf, double vf, double af,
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

void enp3dof_polynomial_eval(const double c[6], double t, double *x, double *v, double *a)
{
    *x = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    *v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
    *a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
}

int enp3dof_blend_init(enp3dof_blend *b, double x0, double xf, double tf, double delta)
{
    double x02, xf1;
    if (!isfinite(x0) || !isfinite(xf)) {
        return ENP3DOF_BAD_INPUT;
    }
    if (!(tf > 0.0) || !(delta > 0.0) || !isfinite(tf) || 4.0 * delta > tf) {
        return ENP3DOF_BAD_TIMING;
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
    enp3dof_quintic_coefficients(x0, 0.0, 0.0, x02, b->velocity, 0.0, 2.0 * delta, b->start);
    enp3dof_quintic_coefficients(xf1, b->velocity, 0.0, xf, 0.0, 0.0, 2.0 * delta, b->end);
    return ENP3DOF_OK;
}

void enp3dof_blend_eval(const enp3dof_blend *b, double t, double *x, double *v, double *a)
{
    if (t <= 0.0) {
        *x = b->x0;
        *v = *a = 0.0;
    } else if (t < 2.0 * b->delta) {
        enp3dof_polynomial_eval(b->start, t, x, v, a);
    } else if (t <= b->tf - 2.0 * b->delta) {
        *x = b->x0 + b->velocity * (t - b->delta);
        *v = b->velocity;
        *a = 0.0;
    } else if (t < b->tf) {
        enp3dof_polynomial_eval(b->end, t - (b->tf - 2.0 * b->delta), x, v, a);
    } else {
        *x = b->xf;
        *v = *a = 0.0;
    }
}

int enp3dof_joint_traj_start(enp3dof_joint_traj *tr, double t0, const double q_start[],
                             const double q_goal[], double tf, double delta)
{
    enp3dof_blend staged[ENP3DOF_NQ];
    int i, s;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        s = enp3dof_blend_init(&staged[i], q_start[i], q_goal[i], tf, delta);
        if (s != ENP3DOF_OK) {
            /* BAD_INPUT (a non-finite position) or BAD_TIMING; the motion is kept */
            tr->status = s;
            return tr->status;
        }
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tr->joint[i] = staged[i];
    }
    tr->t0 = t0;
    tr->status = ENP3DOF_OK;
    return tr->status;
}

void enp3dof_joint_traj_eval(const enp3dof_joint_traj *tr, double t, double qd[], double dqd[],
                             double ddqd[])
{
    int i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        enp3dof_blend_eval(&tr->joint[i], t - tr->t0, &qd[i], &dqd[i], &ddqd[i]);
    }
}

static const int enp3dof_revolute[ENP3DOF_NQ] = { 1, 1, 1 };

/* Joint i's angle shifted by the multiple of 2 pi that brings it nearest
 * reference while inside the joint's limits (the angle itself for a
 * prismatic joint, or when no shift fits). */
static double enp3dof_wrap_within(int i, double angle, double reference)
{
    const double turn = 2.0 * ROBOGEN_PI, slack = 1e-9;
    double best = angle, best_distance = INFINITY, near;
    int k;
    if (!enp3dof_revolute[i]) {
        return angle;
    }
    near = robogen_unwrap_near(angle, reference);
    for (k = -1; k <= 1; ++k) {
        const double c = near + turn * k;
        if (c >= enp3dof_q_lower[i] - slack && c <= enp3dof_q_upper[i] + slack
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
static int enp3dof_ik_near(const double r[3], const double q_ref[], const double p[], int branch,
                           double q[])
{
    double best = INFINITY;
    int b, i, status = ENP3DOF_UNREACHABLE;
    if (branch < -1 || branch > 3 || !robogen_all_finite(3, r)
        || !robogen_all_finite(ENP3DOF_NQ, q_ref)) {
        return ENP3DOF_BAD_INPUT;
    }
    for (b = 0; b < 4; ++b) {
        double cand[3], distance = 0.0;
        int s;
        if (branch >= 0 && b != branch) {
            continue;
        }
        s = enp3dof_ik_closed_form(r, b, p, cand);
        if (s == ENP3DOF_BAD_INPUT) {
            return s;  /* p[] not finite */
        }
        if (s != ENP3DOF_OK && s != ENP3DOF_SINGULAR) {
            status = (s == ENP3DOF_NOT_FINITE && best == INFINITY) ? s : status;
            continue;
        }
        for (i = 0; i < 3; ++i) {
            /* unwrap to the previous angle inside the limits: no 2 pi jumps */
            cand[i] = enp3dof_wrap_within(i, cand[i], q_ref[i]);
            distance += (cand[i] - q_ref[i]) * (cand[i] - q_ref[i]);
        }
        if (distance < best) {
            best = distance;
            status = s;
            for (i = 0; i < 3; ++i) {
                q[i] = cand[i];
            }
        }
    }
    return status;
}

int enp3dof_free_traj_start(enp3dof_joint_traj *tr, double t0, const double r_start[3],
                            const double r_goal[3], double tf, double delta, int branch,
                            const double q_hint[], const double p[])
{
    double qa[ENP3DOF_NQ], qb[ENP3DOF_NQ];
    int s;
    s = enp3dof_ik_near(r_start, q_hint, p, branch, qa);
    if (s == ENP3DOF_OK || s == ENP3DOF_SINGULAR) {
        s = enp3dof_ik_near(r_goal, qa, p, branch, qb);
    }
    if (s != ENP3DOF_OK && s != ENP3DOF_SINGULAR) {
        tr->status = s;  /* UNREACHABLE, BAD_INPUT or NOT_FINITE */
        return tr->status;
    }
    return enp3dof_joint_traj_start(tr, t0, qa, qb, tf, delta);
}

int enp3dof_via_traj_start(enp3dof_via_traj *tr, double t0, int count, const double t[],
                           const double q[])
{
    double vel[ENP3DOF_MAX_VIA][ENP3DOF_NQ];
    int k, i;
    if (count < 2 || count > ENP3DOF_MAX_VIA) {
        return ENP3DOF_BAD_INPUT;
    }
    for (k = 0; k < count; ++k) {
        if (!isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1]))) {
            return ENP3DOF_BAD_TIMING;
        }
    }
    for (k = 0; k < count * ENP3DOF_NQ; ++k) {
        if (!isfinite(q[k])) {
            return ENP3DOF_BAD_INPUT;
        }
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        vel[0][i] = vel[count - 1][i] = 0.0;
        for (k = 1; k < count - 1; ++k) {
            double before = (q[k * ENP3DOF_NQ + i] - q[(k - 1) * ENP3DOF_NQ + i]) / (t[k] - t[k - 1]);
            double after = (q[(k + 1) * ENP3DOF_NQ + i] - q[k * ENP3DOF_NQ + i]) / (t[k + 1] - t[k]);
            vel[k][i] = (before * after > 0.0) ? 0.5 * (before + after) : 0.0;
        }
    }
    tr->count = count;
    tr->t0 = t0;
    for (k = 0; k < count; ++k) {
        tr->t[k] = t[k];
    }
    for (k = 0; k + 1 < count; ++k) {
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            enp3dof_quintic_coefficients(q[k * ENP3DOF_NQ + i], vel[k][i], 0.0, q[(k + 1) * ENP3DOF_NQ + i], vel[k + 1][i], 0.0,
                                       t[k + 1] - t[k], tr->c[k][i]);
        }
    }
    return ENP3DOF_OK;
}

void enp3dof_via_traj_eval(const enp3dof_via_traj *tr, double t, double qd[], double dqd[],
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
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        enp3dof_polynomial_eval(tr->c[k][i], local - tr->t[k], &qd[i], &dqd[i], &ddqd[i]);
    }
}

int enp3dof_fourier_traj_start(enp3dof_fourier_traj *tr, double t0, double period, int harmonics,
                               const double q0[], const double a[], const double b[])
{
    int i, l;
    if (!isfinite(t0) || !isfinite(period) || !(period > 0.0)) {
        return ENP3DOF_BAD_TIMING;
    }
    if (harmonics < 1 || harmonics > ENP3DOF_MAX_HARMONICS) {
        return ENP3DOF_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        if (!isfinite(q0[i])) {
            return ENP3DOF_BAD_INPUT;
        }
        for (l = 0; l < harmonics; ++l) {
            const int k = i * ENP3DOF_MAX_HARMONICS + l;
            if (!isfinite(a[k]) || !isfinite(b[k])) {
                return ENP3DOF_BAD_INPUT;
            }
        }
    }
    tr->t0 = t0;
    tr->period = period;
    tr->harmonics = harmonics;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tr->q0[i] = q0[i];
    }
    for (i = 0; i < ENP3DOF_NQ * ENP3DOF_MAX_HARMONICS; ++i) {
        tr->a[i] = a[i];
        tr->b[i] = b[i];
    }
    return ENP3DOF_OK;
}

/* sin and cos of w l t for l = 1..L by the angle-addition recurrence from those of w t
 * (one sin and one cos per sample; the recurrence loses about L ulps) */
void enp3dof_fourier_traj_eval(const enp3dof_fourier_traj *tr, double t, double qd[], double dqd[],
                               double ddqd[])
{
    const double w = 2.0 * ROBOGEN_PI / tr->period;
    const double phase = w * fmod(t - tr->t0, tr->period);
    const double s1 = sin(phase), c1 = cos(phase);
    int i, l;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        double s = s1, c = c1;
        qd[i] = tr->q0[i];
        dqd[i] = ddqd[i] = 0.0;
        for (l = 0; l < tr->harmonics; ++l) {
            const double wl = w * (l + 1), a = tr->a[i * ENP3DOF_MAX_HARMONICS + l];
            const double b = tr->b[i * ENP3DOF_MAX_HARMONICS + l], next = s * c1 + c * s1;
            qd[i] += (a * s - b * c) / wl;
            dqd[i] += a * c + b * s;
            ddqd[i] += wl * (b * c - a * s);
            c = c * c1 - s * s1;
            s = next;
        }
    }
}

static void enp3dof_path_point(const enp3dof_task_traj *tr, double s, double ds, double dds,
                               double r[3], double dr[3], double ddr[3])
{
    int i;
    if (tr->kind == ENP3DOF_PATH_LINE) {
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
static void enp3dof_task_traj_hold(enp3dof_task_traj *tr, const double r_start[3],
                                   const double q_start[], const double p[])
{
    int i;
    for (i = 0; i < 3; ++i) {
        tr->r0[i] = r_start[i];
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tr->q_prev[i] = q_start[i];
    }
    for (i = 0; i < ENP3DOF_NP; ++i) {
        tr->p[i] = p[i];
    }
}

static int enp3dof_task_traj_common(enp3dof_task_traj *tr, double t0, double tf, double delta)
{
    if (!robogen_all_finite(ENP3DOF_NQ, tr->q_prev) || !robogen_all_finite(ENP3DOF_NP, tr->p)) {
        tr->status = ENP3DOF_BAD_INPUT;
        return tr->status;
    }
    if (enp3dof_blend_init(&tr->s, 0.0, 1.0, tf, delta) != ENP3DOF_OK) {
        tr->status = ENP3DOF_BAD_TIMING;
        return tr->status;
    }
    tr->t0 = t0;
    tr->status = ENP3DOF_OK;
    return tr->status;
}

int enp3dof_line_traj_start(enp3dof_task_traj *tr, double t0, const double r0[3],
                            const double rf[3], double tf, double delta, const double q_start[],
                            const double p[])
{
    int i;
    tr->kind = ENP3DOF_PATH_LINE;
    enp3dof_task_traj_hold(tr, r0, q_start, p);
    for (i = 0; i < 3; ++i) {
        tr->rf[i] = rf[i];
    }
    if (!robogen_all_finite(3, r0) || !robogen_all_finite(3, rf)) {
        tr->status = ENP3DOF_BAD_INPUT;
        return tr->status;
    }
    return enp3dof_task_traj_common(tr, t0, tf, delta);
}

int enp3dof_circle_traj_start(enp3dof_task_traj *tr, double t0, const double center[3],
                              const double axis[3], const double r_start[3], double sweep,
                              double tf, double delta, const double q_start[], const double p[])
{
    double n[3], d[3], norm_n, dot = 0.0, radius = 0.0;
    int i;
    enp3dof_task_traj_hold(tr, r_start, q_start, p);
    norm_n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (!(norm_n > 0.0) || !isfinite(norm_n) || !robogen_all_finite(3, center) || !robogen_all_finite(3, r_start)
        || !isfinite(sweep)) {
        tr->status = ENP3DOF_BAD_INPUT;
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
        tr->status = ENP3DOF_BAD_INPUT;
        return tr->status;
    }
    tr->kind = ENP3DOF_PATH_CIRCLE;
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
    return enp3dof_task_traj_common(tr, t0, tf, delta);
}

int enp3dof_task_traj_step(enp3dof_task_traj *tr, double t, double qd[], double dqd[],
                           double ddqd[], double rd[3], double drd[3], double ddrd[3])
{
    double s, ds, dds, jac[6 * ENP3DOF_NQ], jdot[6], rhs[ENP3DOF_NTP], q[ENP3DOF_NQ];
    int i, status, damped = 0, flag = 0;
    if (tr->status == ENP3DOF_BAD_TIMING || tr->status == ENP3DOF_BAD_INPUT) {
        /* a failed start: hold the start (joints q_start, point r_start), at rest */
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        for (i = 0; i < 3; ++i) {
            rd[i] = tr->r0[i];
            drd[i] = ddrd[i] = 0.0;
        }
        return tr->status;
    }
    enp3dof_blend_eval(&tr->s, t - tr->t0, &s, &ds, &dds);
    enp3dof_path_point(tr, s, ds, dds, rd, drd, ddrd);
    status = enp3dof_ik_near(rd, tr->q_prev, tr->p, -1, q);
    if (status != ENP3DOF_OK && status != ENP3DOF_SINGULAR) {
        tr->status = status;
        for (i = 0; i < ENP3DOF_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        return status;
    }
    enp3dof_jacobian(q, tr->p, jac);
    for (i = 0; i < ENP3DOF_NTP; ++i) {
        rhs[i] = drd[enp3dof_task_rows[i]];
    }
    /* dq = J^-1 dr */
    enp3dof_task_inverse(ENP3DOF_NTP, enp3dof_task_rows, jac, rhs, 0.00181484, 0.05, dqd, &damped);
    enp3dof_jacobian_dot_dq(q, dqd, tr->p, jdot);
    for (i = 0; i < ENP3DOF_NTP; ++i) {
        rhs[i] = ddrd[enp3dof_task_rows[i]] - jdot[enp3dof_task_rows[i]];
    }
    /* ddq = J^-1 (ddr - dJ dq) */
    enp3dof_task_inverse(ENP3DOF_NTP, enp3dof_task_rows, jac, rhs, 0.00181484, 0.05, ddqd, &flag);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        qd[i] = q[i];
        tr->q_prev[i] = q[i];
    }
    tr->status = (damped || flag) ? ENP3DOF_DAMPED : ENP3DOF_OK;
    return tr->status;
}
