/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/blocks/ROBOT_blocks.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "ur5_blocks.h"
#include "robogen_numeric.h"

const double ur5_default_pd_kp[UR5_NQ] = { 10943.9928153, 10029.1106486, 2168.63728128,
                                           644.627090574, 633.105, 42.8411828635 };
const double ur5_default_pd_kd[UR5_NQ] = { 437.759712614, 401.164425942, 86.7454912512,
                                           25.785083623, 25.3242, 1.71364731454 };
const double ur5_default_pid_kp[UR5_NQ] = { 32831.978446, 30087.3319457, 6505.91184384,
                                            1933.88127172, 1899.315, 128.523548591 };
const double ur5_default_pid_ki[UR5_NQ] = { 547199.640767, 501455.532428, 108431.864064,
                                            32231.3545287, 31655.25, 2142.05914317 };
const double ur5_default_pid_kd[UR5_NQ] = { 656.639568921, 601.746638913, 130.118236877,
                                            38.6776254345, 37.9863, 2.57047097181 };
const double ur5_default_ctc_kp = 2500.0;
const double ur5_default_ctc_kd = 100.0;
const double ur5_default_u_max[UR5_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
const double ur5_default_adaptive_lambda[UR5_NQ] = { 50.0, 50.0, 50.0, 50.0, 50.0, 50.0 };
const double ur5_default_adaptive_kd[UR5_NQ] = { 218.879856307, 200.582212971, 43.3727456256,
                                                 12.8925418115, 12.6621, 0.85682365727 };
const double ur5_default_adaptive_gamma = 15.8615739878;
const double ur5_default_adaptive_theta_max = 1.879;

static const int ur5_task_rows[UR5_NTP] = { 0, 1, 2 };

/* Drive data at the default parameters (0 where the robot file gives none). */
static const double ur5_drive_i_max[UR5_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
static const double ur5_drive_v_max[UR5_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
static const double ur5_drive_torque_per_amp[UR5_NQ] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };

/* A sample time the discrete blocks can use: positive and finite. */
static int ur5_ts_ok(double ts)
{
    return ts > 0.0 && isfinite(ts);
}

/* Unusable sample time: zero output, state untouched. */
static int ur5_bad_timing(double u[])
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        u[i] = 0.0;
    }
    return UR5_BAD_TIMING;
}

/* All task rows of the pose blocks: position rows, then orientation rows (3..5 = rx, ry, rz). */
static const int ur5_pose_rows[UR5_NPOSE] = { 0, 1, 2, 3, 4, 5 };

/* Damped inverse of the m rows J_t = J(rows, :) (m <= 6) of the geometric Jacobian:
 * out = J_t^T (J_t J_t^T + lambda^2 I)^-1 rhs, lambda^2 = lambda_max^2 (1 - (w/w0)^2)
 * for w < w0 (0 above), w = sqrt(det(J_t J_t^T)). *damped is set when lambda > 0.
 * jac: the 6 x NQ geometric Jacobian at q; rhs: m entries. Returns w. */
static double ur5_task_inverse(int m, const int rows[], const double jac[], const double rhs[], double w0,
                                   double lambda_max, double out[], int *damped)
{
    double gram[36], chol[36], y[6];
    double w = 1.0, lambda2 = 0.0;
    int i, k;
    robogen_row_gram(m, rows, UR5_NQ, jac, 0.0, gram);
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
        for (k = 0; k < UR5_NQ; ++k) {
            out[k] = 0.0;
        }
        *damped = 1;
        return w;
    }
    for (k = 0; k < UR5_NQ; ++k) {
        double s = 0.0;
        for (i = 0; i < m; ++i) {
            s += jac[rows[i] + 6 * k] * y[i];
        }
        out[k] = s;
    }
    return w;
}

/* ---------------------------------------------------------------- PD */

void ur5_pd_defaults(ur5_pd_params *prm, double ts)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        prm->kp[i] = ur5_default_pd_kp[i];
        prm->kd[i] = ur5_default_pd_kd[i];
        prm->u_max[i] = ur5_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void ur5_pd_reset(ur5_pd_state *st)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        st->d[i] = 0.0;
    }
    st->started = 0;
}

/* derivative term with the optional low-pass a/(s+a), discretised exactly */
static double ur5_derivative(double raw, double *state, int started, double a, double ts)
{
    if (a > 0.0 && started) {
        *state += (1.0 - exp(-a * ts)) * (raw - *state);
    } else {
        *state = raw;
    }
    return *state;
}

int ur5_pd_step(const ur5_pd_params *prm, ur5_pd_state *st, const double qd[], const double dqd[],
                const double q[], const double dq[], double u[])
{
    int i, clipped = 0;
    if (prm->filter_a > 0.0 && !ur5_ts_ok(prm->ts)) {
        return ur5_bad_timing(u);
    }
    for (i = 0; i < UR5_NQ; ++i) {
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = ur5_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
                                  prm->ts);
        u[i] = robogen_saturate(prm->kp[i] * (qd[i] - q[i]) + d, prm->u_max[i], &clipped);
    }
    st->started = 1;
    return clipped ? UR5_SATURATED : UR5_OK;
}

/* ---------------------------------------------------------------- PID */

void ur5_pid_defaults(ur5_pid_params *prm, double ts)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        prm->kp[i] = ur5_default_pid_kp[i];
        prm->ki[i] = ur5_default_pid_ki[i];
        prm->kd[i] = ur5_default_pid_kd[i];
        prm->u_max[i] = ur5_default_u_max[i];
    }
    prm->predictive = 1;
    prm->filter_a = 0.0;
    prm->ts = ts;
}

void ur5_pid_reset(ur5_pid_state *st)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        st->integral[i] = 0.0;
        st->d[i] = 0.0;
    }
    st->started = 0;
}

int ur5_pid_step(const ur5_pid_params *prm, ur5_pid_state *st, const double qd[],
                 const double dqd[], const double q[], const double dq[], double u[])
{
    int i, any = 0;
    if (!ur5_ts_ok(prm->ts)) {
        return ur5_bad_timing(u);
    }
    for (i = 0; i < UR5_NQ; ++i) {
        int clipped = 0;
        double e = qd[i] - q[i];
        double rate = prm->predictive ? dqd[i] - dq[i] : -dq[i];
        double d = ur5_derivative(prm->kd[i] * rate, &st->d[i], st->started, prm->filter_a,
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
    return any ? UR5_SATURATED : UR5_OK;
}

/* ------------------------------------------------------- digital PID */

void ur5_dpid_reset(ur5_dpid_state *st)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        st->e1[i] = st->e2[i] = st->u1[i] = st->u2[i] = st->sum[i] = 0.0;
        st->integral[i] = st->d[i] = 0.0;
    }
}

void ur5_tustin_pid_coefficients(double kp, double ki, double kd, double ts, double b[3])
{
    b[0] = kp + ki * ts / 2.0 + 2.0 * kd / ts;   /* IV.17 */
    b[1] = ki * ts - 4.0 * kd / ts;
    b[2] = -kp + ki * ts / 2.0 + 2.0 * kd / ts;
}

int ur5_dpid_step(const ur5_dpid_params *prm, ur5_dpid_state *st, const double e[], double u[])
{
    const double a = prm->filter_a;
    const int filtered = a > 0.0 && isfinite(a);
    int i, any = 0;
    if (!ur5_ts_ok(prm->ts)) {
        return ur5_bad_timing(u);
    }
    for (i = 0; i < UR5_NQ; ++i) {
        int clipped = 0;
        double raw, integral = 0.0, d = 0.0;
        if (filtered) {
            const double de = e[i] - st->e1[i];
            if (prm->form == UR5_DPID_TUSTIN) {
                integral = st->integral[i] + prm->ki[i] * prm->ts / 2.0 * (e[i] + st->e1[i]);
                d = ((2.0 - a * prm->ts) * st->d[i] + 2.0 * prm->kd[i] * a * de) / (2.0 + a * prm->ts);
            } else {
                integral = prm->ki[i] * prm->ts * (st->sum[i] + e[i]);
                d = (st->d[i] + prm->kd[i] * a * de) / (1.0 + a * prm->ts);
            }
            raw = prm->kp[i] * e[i] + integral + d;
        } else if (prm->form == UR5_DPID_TUSTIN) {
            double b[3];
            ur5_tustin_pid_coefficients(prm->kp[i], prm->ki[i], prm->kd[i], prm->ts, b);
            raw = st->u2[i] + b[0] * e[i] + b[1] * st->e1[i] + b[2] * st->e2[i];
        } else {
            double sum = st->sum[i] + e[i];
            raw = prm->kp[i] * e[i] + prm->ki[i] * prm->ts * sum + prm->kd[i] / prm->ts * (e[i] - st->e1[i]);
        }
        u[i] = robogen_saturate(raw, prm->u_max[i], &clipped);
        /* conditional integration, except for the unfiltered Tustin form, whose
         * clipped output history does the same */
        if (filtered || prm->form != UR5_DPID_TUSTIN) {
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
    return any ? UR5_SATURATED : UR5_OK;
}

/* ------------------------------------------------- computed torque */

void ur5_ctc_defaults(ur5_ctc_params *prm)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        prm->kp[i] = ur5_default_ctc_kp;
        prm->kd[i] = ur5_default_ctc_kd;
        prm->u_max[i] = ur5_default_u_max[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        prm->p[i] = ur5_default_params[i];
    }
}

static int ur5_clip_all(const double u_max[], double tau[])
{
    int i, clipped = 0;
    for (i = 0; i < UR5_NQ; ++i) {
        tau[i] = robogen_saturate(tau[i], u_max[i], &clipped);
    }
    return clipped;
}

int ur5_ctc_joint_step(const ur5_ctc_params *prm, const double qd[], const double dqd[],
                       const double ddqd[], const double q[], const double dq[], double tau[])
{
    double uq[UR5_NQ];
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        uq[i] = ddqd[i] + prm->kd[i] * (dqd[i] - dq[i]) + prm->kp[i] * (qd[i] - q[i]);  /* I-81 */
    }
    ur5_inverse_dynamics(q, dq, uq, prm->p, tau);                               /* I-80 */
    return ur5_clip_all(prm->u_max, tau) ? UR5_SATURATED : UR5_OK;
}

/* ------------------------------------------------------------ adaptive computed torque */
static const double ur5_adaptive_default_basis[10] = { 1.0, 0.0, 0.0, 0.0823, 0.00677329, 0.0, 0.0,
                                                       0.00677329, 0.0, 0.0 };

void ur5_adaptive_defaults(ur5_adaptive_params *prm)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        prm->lambda[i] = ur5_default_adaptive_lambda[i];
        prm->kd[i] = ur5_default_adaptive_kd[i];
        prm->u_max[i] = ur5_default_u_max[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        prm->p[i] = ur5_default_params[i];
    }
    prm->count = 1;
    for (i = 0; i < 10 * UR5_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? ur5_adaptive_default_basis[i] : 0.0;
    }
    for (i = 0; i < UR5_MAX_ADAPT; ++i) {
        prm->gamma[i] = ur5_default_adaptive_gamma;
        prm->theta_min[i] = 0.0;
        prm->theta_max[i] = ur5_default_adaptive_theta_max;
    }
    prm->ts = 1e-3;
}

void ur5_adaptive_reset(const ur5_adaptive_params *prm, ur5_adaptive_state *st,
                        const double theta0[])
{
    int j;
    for (j = 0; j < UR5_MAX_ADAPT; ++j) {
        double t = j < prm->count ? theta0[j] : 0.0;
        if (j < prm->count && t < prm->theta_min[j]) t = prm->theta_min[j];
        if (j < prm->count && t > prm->theta_max[j]) t = prm->theta_max[j];
        st->theta[j] = t;
    }
}

/* phi = Y_n basis (NQ x count, column-major) from the last link's ten regressor columns
 * y_n (NQ x 10, column-major): the estimates' regressor in the adaptive and RLS blocks */
static void ur5_basis_regressor(const double y_n[], const double basis[], int count, double phi[])
{
    int i, j, k;
    for (j = 0; j < count; ++j) {
        for (i = 0; i < UR5_NQ; ++i) {
            double sum = 0.0;
            for (k = 0; k < 10; ++k) {
                sum += y_n[i + UR5_NQ * k] * basis[10 * j + k];
            }
            phi[i + UR5_NQ * j] = sum;
        }
    }
}

static int ur5_adaptive_settings_ok(const ur5_adaptive_params *prm)
{
    int j;
    if (prm->count < 1 || prm->count > UR5_MAX_ADAPT || !robogen_all_finite(UR5_NQ, prm->lambda)
        || !robogen_all_finite(UR5_NQ, prm->kd) || !robogen_all_finite(UR5_NP, prm->p)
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

int ur5_adaptive_step(const ur5_adaptive_params *prm, ur5_adaptive_state *st, const double qd[],
                          const double dqd[], const double ddqd[], const double q[], const double dq[], double tau[])
{
    /* column-major n x NR regressors; the last link's columns start at 10 (n - 1) */
    static const int first = 10 * (UR5_NQ - 1);
    double ya[UR5_NQ * UR5_NR], yp[UR5_NQ * UR5_NR], ym[UR5_NQ * UR5_NR];
    double mass[UR5_NQ * UR5_NQ], cor[UR5_NQ * UR5_NQ], grav[UR5_NQ], fric[UR5_NQ];
    double v[UR5_NQ], a[UR5_NQ], s[UR5_NQ], plus[UR5_NQ], minus[UR5_NQ], zero[UR5_NQ];
    double yn[UR5_NQ * 10], phi[UR5_NQ * UR5_MAX_ADAPT];
    int i, j, k, projected = 0;
    for (i = 0; i < UR5_NQ; ++i) {
        tau[i] = 0.0;
    }
    if (!(robogen_all_finite(UR5_NQ, qd) && robogen_all_finite(UR5_NQ, dqd)
          && robogen_all_finite(UR5_NQ, ddqd) && robogen_all_finite(UR5_NQ, q)
          && robogen_all_finite(UR5_NQ, dq) && ur5_adaptive_settings_ok(prm))) {
        return UR5_BAD_INPUT;
    }
    if (!(prm->ts > 0.0) || !isfinite(prm->ts)) {
        return UR5_BAD_TIMING;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        const double e = qd[i] - q[i];
        v[i] = dqd[i] + prm->lambda[i] * e;
        a[i] = ddqd[i] + prm->lambda[i] * (dqd[i] - dq[i]);
        s[i] = v[i] - dq[i];
        plus[i] = dq[i] + v[i];
        minus[i] = dq[i] - v[i];
        zero[i] = 0.0;
    }
    /* the nominal model: M a + C(q, dq) v + g + friction(dq) */
    ur5_mass_matrix(q, prm->p, mass);
    ur5_coriolis_matrix(q, dq, prm->p, cor);
    ur5_gravity(q, prm->p, grav);
    ur5_friction(dq, prm->p, fric);
    for (i = 0; i < UR5_NQ; ++i) {
        tau[i] = grav[i] + fric[i] + prm->kd[i] * s[i];
        for (k = 0; k < UR5_NQ; ++k) {
            tau[i] += mass[i + UR5_NQ * k] * a[k] + cor[i + UR5_NQ * k] * v[k];
        }
    }
    /* the last link's Slotine-Li columns, then phi = Y_n basis (n x count) */
    ur5_regressor(q, zero, a, prm->p, ya);
    ur5_regressor(q, plus, zero, prm->p, yp);
    ur5_regressor(q, minus, zero, prm->p, ym);
    for (k = 0; k < 10; ++k) {
        for (i = 0; i < UR5_NQ; ++i) {
            const int at = i + UR5_NQ * (first + k);
            yn[i + UR5_NQ * k] = ya[at] + 0.25 * (yp[at] - ym[at]);
        }
    }
    ur5_basis_regressor(yn, prm->basis, prm->count, phi);
    for (j = 0; j < prm->count; ++j) {
        for (i = 0; i < UR5_NQ; ++i) {
            tau[i] += phi[i + UR5_NQ * j] * st->theta[j];
        }
    }
    /* the gradient update, projected on the bounds */
    for (j = 0; j < prm->count; ++j) {
        double rate = 0.0, t;
        for (i = 0; i < UR5_NQ; ++i) {
            rate += phi[i + UR5_NQ * j] * s[i];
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
    if (ur5_clip_all(prm->u_max, tau)) {
        return UR5_SATURATED;
    }
    return projected ? UR5_PROJECTED : UR5_OK;
}

/* ----------------------------------------- recursive least squares with forgetting */
void ur5_rls_defaults(ur5_rls_params *prm)
{
    int i;
    prm->lambda = 0.995;
    prm->p0 = ur5_default_adaptive_theta_max * ur5_default_adaptive_theta_max;
    prm->count = 1;
    prm->trace_max = prm->p0;
    for (i = 0; i < 10 * UR5_MAX_ADAPT; ++i) {
        prm->basis[i] = i < 10 ? ur5_adaptive_default_basis[i] : 0.0;
    }
    prm->filter_a = 50.0;
    prm->ts = 1e-3;
    for (i = 0; i < UR5_NP; ++i) {
        prm->p[i] = ur5_default_params[i];
    }
}

void ur5_rls_reset(const ur5_rls_params *prm, ur5_rls_state *st, const double theta0[])
{
    const int n = prm->count >= 1 && prm->count <= UR5_MAX_ADAPT ? prm->count : 0;
    int i, j;
    for (j = 0; j < UR5_MAX_ADAPT; ++j) {
        st->theta[j] = j < n ? theta0[j] : 0.0;
    }
    for (i = 0; i < UR5_MAX_ADAPT * UR5_MAX_ADAPT; ++i) {
        st->P[i] = 0.0;
    }
    for (j = 0; j < n; ++j) {
        st->P[j + n * j] = prm->p0;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        st->qf[i] = st->dqf[i] = st->tauf[i] = 0.0;
    }
    st->samples = 0;
}

static int ur5_rls_settings_ok(const ur5_rls_params *prm)
{
    return prm->count >= 1 && prm->count <= UR5_MAX_ADAPT && prm->lambda > 0.0 && prm->lambda <= 1.0
           && prm->p0 > 0.0 && isfinite(prm->p0) && prm->trace_max > 0.0 && isfinite(prm->trace_max)
           && prm->filter_a >= 0.0 && isfinite(prm->filter_a) && robogen_all_finite(UR5_NP, prm->p)
           && robogen_all_finite(10 * prm->count, prm->basis);
}

int ur5_rls_step(const ur5_rls_params *prm, ur5_rls_state *st, const double q[], const double dq[],
                     const double tau[], double theta_out[])
{
    /* column-major NQ x NR regressor; the last link's columns start at 10 (NQ - 1) */
    static const int first = 10 * (UR5_NQ - 1);
    double reg[UR5_NQ * UR5_NR], nominal[UR5_NQ];
    double qf[UR5_NQ], dqf[UR5_NQ], tauf[UR5_NQ], qm[UR5_NQ], dqm[UR5_NQ], ddqm[UR5_NQ];
    double phi[UR5_NQ * UR5_MAX_ADAPT], pphi[UR5_MAX_ADAPT * UR5_NQ], gain[UR5_MAX_ADAPT * UR5_NQ];
    double inno[UR5_NQ * UR5_NQ], e[UR5_NQ], w[UR5_NQ];
    double theta[UR5_MAX_ADAPT], pn[UR5_MAX_ADAPT * UR5_MAX_ADAPT];
    double alpha, trace = 0.0, forget;
    int i, j, l, n = prm->count, status = UR5_OK;
    for (j = 0; j < UR5_MAX_ADAPT; ++j) {
        theta_out[j] = st->theta[j];
    }
    if (!(robogen_all_finite(UR5_NQ, q) && robogen_all_finite(UR5_NQ, dq) && robogen_all_finite(UR5_NQ, tau)
          && ur5_rls_settings_ok(prm))) {
        return UR5_BAD_INPUT;
    }
    if (!ur5_ts_ok(prm->ts)) {
        return UR5_BAD_TIMING;
    }
    /* the low-pass a/(s + a), discretised exactly (a step response reaches 1 - exp(-a t)) */
    alpha = prm->filter_a > 0.0 ? 1.0 - exp(-prm->filter_a * prm->ts) : 1.0;
    if (st->samples == 0) {  /* the filters of q and dq start at the first sample */
        for (i = 0; i < UR5_NQ; ++i) {
            st->qf[i] = q[i];
            st->dqf[i] = dq[i];
        }
        st->samples = 1;
        return UR5_OK;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        qf[i] = st->qf[i] + alpha * (q[i] - st->qf[i]);
        dqf[i] = st->dqf[i] + alpha * (dq[i] - st->dqf[i]);
        tauf[i] = st->samples == 1 ? tau[i] : st->tauf[i] + alpha * (tau[i] - st->tauf[i]);
        qm[i] = 0.5 * (qf[i] + st->qf[i]);     /* the last sample's midpoint */
        dqm[i] = 0.5 * (dqf[i] + st->dqf[i]);
        ddqm[i] = (dqf[i] - st->dqf[i]) / prm->ts;  /* its mean acceleration */
    }
    ur5_regressor(qm, dqm, ddqm, prm->p, reg);
    ur5_inverse_dynamics(qm, dqm, ddqm, prm->p, nominal);
    ur5_basis_regressor(reg + UR5_NQ * first, prm->basis, n, phi);
    for (i = 0; i < UR5_NQ; ++i) {
        e[i] = tauf[i] - nominal[i];
        for (j = 0; j < n; ++j) {
            e[i] -= phi[i + UR5_NQ * j] * st->theta[j];  /* the prediction error y - phi theta */
        }
    }
    /* P phi^T (n x NQ), then the innovation matrix lambda I + phi P phi^T (NQ x NQ) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < UR5_NQ; ++i) {
            double sum = 0.0;
            for (l = 0; l < n; ++l) {
                sum += st->P[j + n * l] * phi[i + UR5_NQ * l];
            }
            pphi[j + n * i] = sum;
        }
    }
    for (i = 0; i < UR5_NQ; ++i) {
        for (l = 0; l < UR5_NQ; ++l) {
            double sum = i == l ? prm->lambda : 0.0;
            for (j = 0; j < n; ++j) {
                sum += phi[i + UR5_NQ * j] * pphi[j + n * l];
            }
            inno[i + UR5_NQ * l] = sum;
        }
    }
    if (robogen_cholesky(UR5_NQ, inno) != 0) {
        return UR5_NOT_POSITIVE;
    }
    /* K = P phi^T S^-1: row j of K solves S x = row j of P phi^T (S symmetric) */
    for (j = 0; j < n; ++j) {
        for (i = 0; i < UR5_NQ; ++i) {
            w[i] = pphi[j + n * i];
        }
        robogen_cholesky_solve(UR5_NQ, inno, w);
        theta[j] = st->theta[j];
        for (i = 0; i < UR5_NQ; ++i) {
            gain[j + n * i] = w[i];
            theta[j] += w[i] * e[i];
        }
    }
    /* P - K phi P = P - K (P phi^T)^T, symmetrised */
    for (j = 0; j < n; ++j) {
        for (l = 0; l < n; ++l) {
            double sum = st->P[j + n * l];
            for (i = 0; i < UR5_NQ; ++i) {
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
        status = UR5_NOT_EXCITED;
    }
    if (!(robogen_all_finite(n, theta) && robogen_all_finite(n * n, pn) && forget > 0.0)) {
        return UR5_NOT_FINITE;
    }
    for (j = 0; j < n * n; ++j) {
        st->P[j] = pn[j] / forget;
    }
    for (j = 0; j < n; ++j) {
        st->theta[j] = theta_out[j] = theta[j];
    }
    for (i = 0; i < UR5_NQ; ++i) {
        st->qf[i] = qf[i];
        st->dqf[i] = dqf[i];
        st->tauf[i] = tauf[i];
    }
    st->samples = 2;
    return status;
}

/* Null-space damping of a redundant arm under the m task rows: ddq += -kd_null (dq - J_t^+ J_t dq),
 * the joint motion those rows do not see, damped (I - J_t^+ J_t)(-kd_null dq). */
static void ur5_null_space_damping(int m, const int rows[], const double jac[], const double dq[], double w0,
                                        double lambda_max, double kd_null, double ddq[])
{
    double jdq[6], back[UR5_NQ];
    int i, k, flag = 0;
    for (i = 0; i < m; ++i) {
        jdq[i] = 0.0;
        for (k = 0; k < UR5_NQ; ++k) {
            jdq[i] += jac[rows[i] + 6 * k] * dq[k];
        }
    }
    ur5_task_inverse(m, rows, jac, jdq, w0, lambda_max, back, &flag);
    for (k = 0; k < UR5_NQ; ++k) {
        ddq[k] += -kd_null * (dq[k] - back[k]);
    }
}

/* The task-space computed torques' status: tau clipped to u_max; DAMPED has priority over SATURATED. */
static int ur5_task_status(const double u_max[], int damped, double tau[])
{
    if (ur5_clip_all(u_max, tau) && !damped) {
        return UR5_SATURATED;
    }
    return damped ? UR5_DAMPED : UR5_OK;
}

void ur5_ctc_task_defaults(ur5_ctc_task_params *prm)
{
    int i;
    for (i = 0; i < UR5_NTP; ++i) {
        prm->kp[i] = ur5_default_ctc_kp;
        prm->kd[i] = ur5_default_ctc_kd;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        prm->u_max[i] = ur5_default_u_max[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        prm->p[i] = ur5_default_params[i];
    }
    prm->w0 = 0.00755446;
    prm->lambda_max = 0.05;
    prm->kd_null = ur5_default_ctc_kd;
}

int ur5_ctc_task_step(const ur5_ctc_task_params *prm, const double rd[], const double drd[],
                      const double ddrd[], const double q[], const double dq[], double tau[])
{
    double jac[6 * UR5_NQ], r[3], jdot[6], rhs[UR5_NTP], ddq[UR5_NQ];
    int i, k, damped = 0;
    ur5_position(q, prm->p, r);
    ur5_jacobian(q, prm->p, jac);
    ur5_jacobian_dot_dq(q, dq, prm->p, jdot);
    for (i = 0; i < UR5_NTP; ++i) {
        int row = ur5_task_rows[i];
        double rate = 0.0;
        for (k = 0; k < UR5_NQ; ++k) {
            rate += jac[row + 6 * k] * dq[k];
        }
        /* I-86 servo, then I-84: u_r - dJ dq */
        rhs[i] = ddrd[row] + prm->kd[i] * (drd[row] - rate) + prm->kp[i] * (rd[row] - r[row]) - jdot[row];
    }
    ur5_task_inverse(UR5_NTP, ur5_task_rows, jac, rhs, prm->w0, prm->lambda_max, ddq, &damped);
    ur5_null_space_damping(UR5_NTP, ur5_task_rows, jac, dq, prm->w0, prm->lambda_max, prm->kd_null,
                           ddq);
    ur5_inverse_dynamics(q, dq, ddq, prm->p, tau);  /* I-85 */
    return ur5_task_status(prm->u_max, damped, tau);
}

/* ------------------------------------------- computed torque, task pose */

void ur5_ctc_pose_defaults(ur5_ctc_pose_params *prm)
{
    int i;
    for (i = 0; i < UR5_NPOSE; ++i) {
        prm->kp[i] = ur5_default_ctc_kp;
        prm->kd[i] = ur5_default_ctc_kd;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        prm->u_max[i] = ur5_default_u_max[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        prm->p[i] = ur5_default_params[i];
    }
    prm->w0 = 0.00528279;
    prm->lambda_max = 0.05;
    prm->kd_null = ur5_default_ctc_kd;
}

int ur5_ctc_pose_step(const ur5_ctc_pose_params *prm, const double rd[], const double drd[],
        const double ddrd[], const double Rd[], const double wd[], const double dwd[], const double q[],
        const double dq[], double tau[])
{
    double pose[16], jac[6 * UR5_NQ], jdot[6], eo[3], rhs[UR5_NPOSE], ddq[UR5_NQ], det;
    int i, k, damped = 0;
    /* Rd a rotation: |Rd^T Rd - I| and |det Rd - 1| below 1e-6 */
    if (!(robogen_all_finite(3, rd) && robogen_all_finite(3, drd) && robogen_all_finite(3, ddrd)
          && robogen_all_finite(9, Rd) && robogen_all_finite(3, wd) && robogen_all_finite(3, dwd)
          && robogen_all_finite(UR5_NQ, q) && robogen_all_finite(UR5_NQ, dq)
          && robogen_all_finite(UR5_NP, prm->p))
        || !(robogen_orthonormality_defect(Rd, 3, &det) < 1e-6 && fabs(det - 1.0) < 1e-6)) {
        for (k = 0; k < UR5_NQ; ++k) {
            tau[k] = 0.0;
        }
        return UR5_BAD_INPUT;
    }
    ur5_tool_pose(q, prm->p, pose);
    ur5_jacobian(q, prm->p, jac);
    ur5_jacobian_dot_dq(q, dq, prm->p, jdot);
    robogen_rotation_error(Rd, 3, pose, 4, eo);  /* rotation vector of Rd R^T, base frame */
    for (i = 0; i < UR5_NPOSE; ++i) {
        int row = ur5_pose_rows[i];
        double rate = 0.0;
        for (k = 0; k < UR5_NQ; ++k) {
            rate += jac[row + 6 * k] * dq[k];
        }
        if (row < 3) {  /* I-86, I-84 as in ctc_task: the tool position is column 3 of the pose */
            rhs[i] = ddrd[row] + prm->kd[i] * (drd[row] - rate) + prm->kp[i] * (rd[row] - pose[row + 12])
                     - jdot[row];
        } else {        /* the same servo on the angular rows, with e_o for the position error */
            rhs[i] = dwd[row - 3] + prm->kd[i] * (wd[row - 3] - rate) + prm->kp[i] * eo[row - 3] - jdot[row];
        }
    }
    ur5_task_inverse(UR5_NPOSE, ur5_pose_rows, jac, rhs, prm->w0, prm->lambda_max, ddq, &damped);
    ur5_inverse_dynamics(q, dq, ddq, prm->p, tau);
    return ur5_task_status(prm->u_max, damped, tau);
}

/* ------------------------------------------------------------ cascade */

void ur5_cascade_defaults(ur5_cascade_params *prm)
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        prm->outer.kp[i] = ur5_default_pid_kp[i];
        prm->outer.ki[i] = ur5_default_pid_ki[i];
        prm->outer.kd[i] = ur5_default_pid_kd[i];
        /* gain 1: the torque the current limit allows */
        prm->outer.u_max[i] = ur5_drive_i_max[i] * ur5_drive_torque_per_amp[i];
        prm->i_max[i] = ur5_drive_i_max[i];
        prm->v_max[i] = ur5_drive_v_max[i];
        prm->torque_per_amp[i] = ur5_drive_torque_per_amp[i];
    }
    prm->outer.ts = 1e-3;
    prm->outer.form = UR5_DPID_TUSTIN;
    prm->outer.filter_a = 0.0;
    prm->gain = 1.0;
    prm->kp_i = 1.0;
    prm->ki_i = 1000.0;
    prm->ts_inner = 1e-4;
}

void ur5_cascade_reset(ur5_cascade_state *st)
{
    int i;
    ur5_dpid_reset(&st->outer);
    for (i = 0; i < UR5_NQ; ++i) {
        st->i_ref[i] = 0.0;
        st->integral[i] = 0.0;
    }
}

int ur5_cascade_outer_step(const ur5_cascade_params *prm, ur5_cascade_state *st, const double e[])
{
    double torque[UR5_NQ];
    int i, clipped = 0;
    const int outer = ur5_dpid_step(&prm->outer, &st->outer, e, torque);
    if (outer == UR5_BAD_TIMING) {
        for (i = 0; i < UR5_NQ; ++i) {
            st->i_ref[i] = 0.0;
        }
        return UR5_BAD_TIMING;
    }
    clipped = outer == UR5_SATURATED;  /* the outer PID met its torque limit: anti-windup engaged */
    for (i = 0; i < UR5_NQ; ++i) {
        double amps = prm->torque_per_amp[i] > 0.0 ? prm->gain * torque[i] / prm->torque_per_amp[i] : 0.0;
        st->i_ref[i] = robogen_saturate(amps, prm->i_max[i], &clipped);
    }
    return clipped ? UR5_SATURATED : UR5_OK;
}

int ur5_cascade_inner_step(const ur5_cascade_params *prm, ur5_cascade_state *st,
                           const double current[], double voltage[])
{
    int i, any = 0;
    if (!ur5_ts_ok(prm->ts_inner)) {
        return ur5_bad_timing(voltage);
    }
    for (i = 0; i < UR5_NQ; ++i) {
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
    return any ? UR5_SATURATED : UR5_OK;
}

/* ------------------------------------------------------- trajectories */

void ur5_quintic_coefficients(double x0, double v0, double a0, double xf, double vf, double af,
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

void ur5_polynomial_eval(const double c[6], double t, double *x, double *v, double *a)
{
    *x = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    *v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
    *a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
}

int ur5_blend_init(ur5_blend *b, double x0, double xf, double tf, double delta)
{
    double x02, xf1;
    if (!isfinite(x0) || !isfinite(xf)) {
        return UR5_BAD_INPUT;
    }
    if (!(tf > 0.0) || !(delta > 0.0) || !isfinite(tf) || 4.0 * delta > tf) {
        return UR5_BAD_TIMING;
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
    ur5_quintic_coefficients(x0, 0.0, 0.0, x02, b->velocity, 0.0, 2.0 * delta, b->start);
    ur5_quintic_coefficients(xf1, b->velocity, 0.0, xf, 0.0, 0.0, 2.0 * delta, b->end);
    return UR5_OK;
}

void ur5_blend_eval(const ur5_blend *b, double t, double *x, double *v, double *a)
{
    if (t <= 0.0) {
        *x = b->x0;
        *v = *a = 0.0;
    } else if (t < 2.0 * b->delta) {
        ur5_polynomial_eval(b->start, t, x, v, a);
    } else if (t <= b->tf - 2.0 * b->delta) {
        *x = b->x0 + b->velocity * (t - b->delta);
        *v = b->velocity;
        *a = 0.0;
    } else if (t < b->tf) {
        ur5_polynomial_eval(b->end, t - (b->tf - 2.0 * b->delta), x, v, a);
    } else {
        *x = b->xf;
        *v = *a = 0.0;
    }
}

int ur5_joint_traj_start(ur5_joint_traj *tr, double t0, const double q_start[],
                         const double q_goal[], double tf, double delta)
{
    ur5_blend staged[UR5_NQ];
    int i, s;
    for (i = 0; i < UR5_NQ; ++i) {
        s = ur5_blend_init(&staged[i], q_start[i], q_goal[i], tf, delta);
        if (s != UR5_OK) {
            /* BAD_INPUT (a non-finite position) or BAD_TIMING; the motion is kept */
            tr->status = s;
            return tr->status;
        }
    }
    for (i = 0; i < UR5_NQ; ++i) {
        tr->joint[i] = staged[i];
    }
    tr->t0 = t0;
    tr->status = UR5_OK;
    return tr->status;
}

void ur5_joint_traj_eval(const ur5_joint_traj *tr, double t, double qd[], double dqd[],
                         double ddqd[])
{
    int i;
    for (i = 0; i < UR5_NQ; ++i) {
        ur5_blend_eval(&tr->joint[i], t - tr->t0, &qd[i], &dqd[i], &ddqd[i]);
    }
}

static const int ur5_revolute[UR5_NQ] = { 1, 1, 1, 1, 1, 1 };

/* Joint i's angle shifted by the multiple of 2 pi that brings it nearest
 * reference while inside the joint's limits (the angle itself for a
 * prismatic joint, or when no shift fits). */
static double ur5_wrap_within(int i, double angle, double reference)
{
    const double turn = 2.0 * ROBOGEN_PI, slack = 1e-9;
    double best = angle, best_distance = INFINITY, near;
    int k;
    if (!ur5_revolute[i]) {
        return angle;
    }
    near = robogen_unwrap_near(angle, reference);
    for (k = -1; k <= 1; ++k) {
        const double c = near + turn * k;
        if (c >= ur5_q_lower[i] - slack && c <= ur5_q_upper[i] + slack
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
static int ur5_ik_near(const double r[3], const double q_ref[], const double p[], int branch,
                       double q[])
{
    double residual;
    int i, s;
    (void)branch;
    s = ur5_ik_numeric(r, q_ref, p, 100, 1e-12, q, &residual);
    if (s != UR5_OK) {
        return (s == UR5_BAD_INPUT || s == UR5_NOT_FINITE) ? s : UR5_UNREACHABLE;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        q[i] = ur5_wrap_within(i, q[i], q_ref[i]);
    }
    return UR5_OK;
}

int ur5_free_traj_start(ur5_joint_traj *tr, double t0, const double r_start[3],
                        const double r_goal[3], double tf, double delta, int branch,
                        const double q_hint[], const double p[])
{
    double qa[UR5_NQ], qb[UR5_NQ];
    int s;
    s = ur5_ik_near(r_start, q_hint, p, branch, qa);
    if (s == UR5_OK || s == UR5_SINGULAR) {
        s = ur5_ik_near(r_goal, qa, p, branch, qb);
    }
    if (s != UR5_OK && s != UR5_SINGULAR) {
        tr->status = s;  /* UNREACHABLE, BAD_INPUT or NOT_FINITE */
        return tr->status;
    }
    return ur5_joint_traj_start(tr, t0, qa, qb, tf, delta);
}

int ur5_via_traj_start(ur5_via_traj *tr, double t0, int count, const double t[], const double q[])
{
    double vel[UR5_MAX_VIA][UR5_NQ];
    int k, i;
    if (count < 2 || count > UR5_MAX_VIA) {
        return UR5_BAD_INPUT;
    }
    for (k = 0; k < count; ++k) {
        if (!isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1]))) {
            return UR5_BAD_TIMING;
        }
    }
    for (k = 0; k < count * UR5_NQ; ++k) {
        if (!isfinite(q[k])) {
            return UR5_BAD_INPUT;
        }
    }
    for (i = 0; i < UR5_NQ; ++i) {
        vel[0][i] = vel[count - 1][i] = 0.0;
        for (k = 1; k < count - 1; ++k) {
            double before = (q[k * UR5_NQ + i] - q[(k - 1) * UR5_NQ + i]) / (t[k] - t[k - 1]);
            double after = (q[(k + 1) * UR5_NQ + i] - q[k * UR5_NQ + i]) / (t[k + 1] - t[k]);
            vel[k][i] = (before * after > 0.0) ? 0.5 * (before + after) : 0.0;
        }
    }
    tr->count = count;
    tr->t0 = t0;
    for (k = 0; k < count; ++k) {
        tr->t[k] = t[k];
    }
    for (k = 0; k + 1 < count; ++k) {
        for (i = 0; i < UR5_NQ; ++i) {
            ur5_quintic_coefficients(q[k * UR5_NQ + i], vel[k][i], 0.0, q[(k + 1) * UR5_NQ + i], vel[k + 1][i], 0.0,
                                       t[k + 1] - t[k], tr->c[k][i]);
        }
    }
    return UR5_OK;
}

void ur5_via_traj_eval(const ur5_via_traj *tr, double t, double qd[], double dqd[], double ddqd[])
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
    for (i = 0; i < UR5_NQ; ++i) {
        ur5_polynomial_eval(tr->c[k][i], local - tr->t[k], &qd[i], &dqd[i], &ddqd[i]);
    }
}

int ur5_fourier_traj_start(ur5_fourier_traj *tr, double t0, double period, int harmonics,
                               const double q0[], const double a[], const double b[])
{
    int i, l;
    if (!isfinite(t0) || !isfinite(period) || !(period > 0.0)) {
        return UR5_BAD_TIMING;
    }
    if (harmonics < 1 || harmonics > UR5_MAX_HARMONICS) {
        return UR5_BAD_INPUT;
    }
    for (i = 0; i < UR5_NQ; ++i) {
        if (!isfinite(q0[i])) {
            return UR5_BAD_INPUT;
        }
        for (l = 0; l < harmonics; ++l) {
            const int k = i * UR5_MAX_HARMONICS + l;
            if (!isfinite(a[k]) || !isfinite(b[k])) {
                return UR5_BAD_INPUT;
            }
        }
    }
    tr->t0 = t0;
    tr->period = period;
    tr->harmonics = harmonics;
    for (i = 0; i < UR5_NQ; ++i) {
        tr->q0[i] = q0[i];
    }
    for (i = 0; i < UR5_NQ * UR5_MAX_HARMONICS; ++i) {
        tr->a[i] = a[i];
        tr->b[i] = b[i];
    }
    return UR5_OK;
}

/* sin and cos of w l t for l = 1..L by the angle-addition recurrence from those of w t
 * (one sin and one cos per sample; the recurrence loses about L ulps) */
void ur5_fourier_traj_eval(const ur5_fourier_traj *tr, double t, double qd[], double dqd[],
                           double ddqd[])
{
    const double w = 2.0 * ROBOGEN_PI / tr->period;
    const double phase = w * fmod(t - tr->t0, tr->period);
    const double s1 = sin(phase), c1 = cos(phase);
    int i, l;
    for (i = 0; i < UR5_NQ; ++i) {
        double s = s1, c = c1;
        qd[i] = tr->q0[i];
        dqd[i] = ddqd[i] = 0.0;
        for (l = 0; l < tr->harmonics; ++l) {
            const double wl = w * (l + 1), a = tr->a[i * UR5_MAX_HARMONICS + l];
            const double b = tr->b[i * UR5_MAX_HARMONICS + l], next = s * c1 + c * s1;
            qd[i] += (a * s - b * c) / wl;
            dqd[i] += a * c + b * s;
            ddqd[i] += wl * (b * c - a * s);
            c = c * c1 - s * s1;
            s = next;
        }
    }
}

static void ur5_path_point(const ur5_task_traj *tr, double s, double ds, double dds, double r[3],
                           double dr[3], double ddr[3])
{
    int i;
    if (tr->kind == UR5_PATH_LINE) {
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
static void ur5_task_traj_hold(ur5_task_traj *tr, const double r_start[3], const double q_start[],
                               const double p[])
{
    int i;
    for (i = 0; i < 3; ++i) {
        tr->r0[i] = r_start[i];
    }
    for (i = 0; i < UR5_NQ; ++i) {
        tr->q_prev[i] = q_start[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        tr->p[i] = p[i];
    }
}

static int ur5_task_traj_common(ur5_task_traj *tr, double t0, double tf, double delta)
{
    if (!robogen_all_finite(UR5_NQ, tr->q_prev) || !robogen_all_finite(UR5_NP, tr->p)) {
        tr->status = UR5_BAD_INPUT;
        return tr->status;
    }
    if (ur5_blend_init(&tr->s, 0.0, 1.0, tf, delta) != UR5_OK) {
        tr->status = UR5_BAD_TIMING;
        return tr->status;
    }
    tr->t0 = t0;
    tr->status = UR5_OK;
    return tr->status;
}

int ur5_line_traj_start(ur5_task_traj *tr, double t0, const double r0[3], const double rf[3],
                        double tf, double delta, const double q_start[], const double p[])
{
    int i;
    tr->kind = UR5_PATH_LINE;
    ur5_task_traj_hold(tr, r0, q_start, p);
    for (i = 0; i < 3; ++i) {
        tr->rf[i] = rf[i];
    }
    if (!robogen_all_finite(3, r0) || !robogen_all_finite(3, rf)) {
        tr->status = UR5_BAD_INPUT;
        return tr->status;
    }
    return ur5_task_traj_common(tr, t0, tf, delta);
}

int ur5_circle_traj_start(ur5_task_traj *tr, double t0, const double center[3],
                          const double axis[3], const double r_start[3], double sweep, double tf,
                          double delta, const double q_start[], const double p[])
{
    double n[3], d[3], norm_n, dot = 0.0, radius = 0.0;
    int i;
    ur5_task_traj_hold(tr, r_start, q_start, p);
    norm_n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (!(norm_n > 0.0) || !isfinite(norm_n) || !robogen_all_finite(3, center) || !robogen_all_finite(3, r_start)
        || !isfinite(sweep)) {
        tr->status = UR5_BAD_INPUT;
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
        tr->status = UR5_BAD_INPUT;
        return tr->status;
    }
    tr->kind = UR5_PATH_CIRCLE;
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
    return ur5_task_traj_common(tr, t0, tf, delta);
}

int ur5_task_traj_step(ur5_task_traj *tr, double t, double qd[], double dqd[], double ddqd[],
                       double rd[3], double drd[3], double ddrd[3])
{
    double s, ds, dds, jac[6 * UR5_NQ], jdot[6], rhs[UR5_NTP], q[UR5_NQ];
    int i, status, damped = 0, flag = 0;
    if (tr->status == UR5_BAD_TIMING || tr->status == UR5_BAD_INPUT) {
        /* a failed start: hold the start (joints q_start, point r_start), at rest */
        for (i = 0; i < UR5_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        for (i = 0; i < 3; ++i) {
            rd[i] = tr->r0[i];
            drd[i] = ddrd[i] = 0.0;
        }
        return tr->status;
    }
    ur5_blend_eval(&tr->s, t - tr->t0, &s, &ds, &dds);
    ur5_path_point(tr, s, ds, dds, rd, drd, ddrd);
    status = ur5_ik_near(rd, tr->q_prev, tr->p, -1, q);
    if (status != UR5_OK && status != UR5_SINGULAR) {
        tr->status = status;
        for (i = 0; i < UR5_NQ; ++i) {
            qd[i] = tr->q_prev[i];
            dqd[i] = ddqd[i] = 0.0;
        }
        return status;
    }
    ur5_jacobian(q, tr->p, jac);
    for (i = 0; i < UR5_NTP; ++i) {
        rhs[i] = drd[ur5_task_rows[i]];
    }
    /* dq = J^-1 dr */
    ur5_task_inverse(UR5_NTP, ur5_task_rows, jac, rhs, 0.00755446, 0.05, dqd, &damped);
    ur5_jacobian_dot_dq(q, dqd, tr->p, jdot);
    for (i = 0; i < UR5_NTP; ++i) {
        rhs[i] = ddrd[ur5_task_rows[i]] - jdot[ur5_task_rows[i]];
    }
    /* ddq = J^-1 (ddr - dJ dq) */
    ur5_task_inverse(UR5_NTP, ur5_task_rows, jac, rhs, 0.00755446, 0.05, ddqd, &flag);
    for (i = 0; i < UR5_NQ; ++i) {
        qd[i] = q[i];
        tr->q_prev[i] = q[i];
    }
    tr->status = (damped || flag) ? UR5_DAMPED : UR5_OK;
    return tr->status;
}
