/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
#include <math.h>

#include "scara_model.h"

const double scara_default_params[SCARA_NP] = {
    0.4,  /* d1 */
    0.325,  /* a1 */
    0.275,  /* a2 */
    0.05,  /* d4 */
    6.0,  /* m1 */
    4.0,  /* m2 */
    1.0,  /* m3 */
    0.5,  /* m4 */
    9.81  /* g0 */
};

const char *const scara_param_names[SCARA_NP] = {
    "d1",
    "a1",
    "a2",
    "d4",
    "m1",
    "m2",
    "m3",
    "m4",
    "g0"
};

const double scara_q_lower[SCARA_NQ] = { -2.5, -2.5, 0.0, -6.28 };
const double scara_q_upper[SCARA_NQ] = { 2.5, 2.5, 0.3, 6.28 };

static double scara_sign(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/* In-place Cholesky factorisation of the symmetric n x n column-major
 * matrix a (lower triangle used and overwritten by L). Returns 0, or -1
 * if a is not positive definite. */
static int scara_cholesky(int n, double *a)
{
    int i, j, k;
    for (j = 0; j < n; ++j) {
        double d = a[j + n * j];
        for (k = 0; k < j; ++k) {
            d -= a[j + n * k] * a[j + n * k];
        }
        if (!(d > 0.0)) {
            return -1;
        }
        d = sqrt(d);
        a[j + n * j] = d;
        for (i = j + 1; i < n; ++i) {
            double s = a[i + n * j];
            for (k = 0; k < j; ++k) {
                s -= a[i + n * k] * a[j + n * k];
            }
            a[i + n * j] = s / d;
        }
    }
    return 0;
}

/* Solve L L^T x = b in place (b becomes x), L from scara_cholesky. */
static void scara_cholesky_solve(int n, const double *l, double *b)
{
    int i, k;
    for (i = 0; i < n; ++i) {
        double s = b[i];
        for (k = 0; k < i; ++k) {
            s -= l[i + n * k] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
    for (i = n - 1; i >= 0; --i) {
        double s = b[i];
        for (k = i + 1; k < n; ++k) {
            s -= l[k + n * i] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
}

static int scara_all_finite(int n, const double *v)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

/**
 * tool_pose: tool pose R T_E = base * 0T_n * tool (I-12) [m (translation), 1 (rotation)]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 16 (add 6, mul 4, div 0, calls 6)
 */
void scara_tool_pose(const double q[SCARA_NQ], const double p[SCARA_NP], double out[4*4])
{
    const double x0 = q[0] + q[1];
    const double x1 = -q[3] + x0;
    const double x2 = cos(x1);
    const double x3 = sin(x1);
    out[0] = x2;
    out[1] = x3;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = x3;
    out[5] = -x2;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = -1.0;
    out[11] = 0.0;
    out[12] = p[1]*cos(q[0]) + p[2]*cos(x0);
    out[13] = p[1]*sin(q[0]) + p[2]*sin(x0);
    out[14] = p[0] - p[3] - q[2];
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 13 (add 5, mul 4, div 0, calls 4)
 */
void scara_position(const double q[SCARA_NQ], const double p[SCARA_NP], double out[3])
{
    const double x0 = q[0] + q[1];
    out[0] = p[1]*cos(q[0]) + p[2]*cos(x0);
    out[1] = p[1]*sin(q[0]) + p[2]*sin(x0);
    out[2] = p[0] - p[3] - q[2];
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x4, column-major (element (i, j) at out[i + 6*j])
 *   operations: 11 (add 3, mul 4, div 0, calls 4)
 */
void scara_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP], double out[6*SCARA_NQ])
{
    const double x0 = q[0] + q[1];
    const double x1 = p[2]*sin(x0);
    const double x2 = p[2]*cos(x0);
    out[0] = -p[1]*sin(q[0]) - x1;
    out[1] = p[1]*cos(q[0]) + x2;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = -x1;
    out[7] = x2;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 1.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = -1.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = -1.0;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 11 (add 3, mul 4, div 0, calls 4)
 */
void scara_analytic_jacobian(const double q[SCARA_NQ], const double p[SCARA_NP], double out[3*SCARA_NQ])
{
    const double x0 = q[0] + q[1];
    const double x1 = p[2]*sin(x0);
    const double x2 = p[2]*cos(x0);
    out[0] = -p[1]*sin(q[0]) - x1;
    out[1] = p[1]*cos(q[0]) + x2;
    out[2] = 0.0;
    out[3] = -x1;
    out[4] = x2;
    out[5] = 0.0;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = -1.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 26 (add 7, mul 15, div 0, calls 4)
 */
void scara_jacobian_dot_dq(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[6])
{
    const double x0 = dq[0]*dq[0];
    const double x1 = p[1]*x0;
    const double x2 = q[0] + q[1];
    const double x3 = p[2]*cos(x2);
    const double x4 = dq[1]*dq[1];
    const double x5 = 2.0*dq[0]*dq[1];
    const double x6 = p[2]*sin(x2);
    out[0] = -x0*x3 - x1*cos(q[0]) - x3*x4 - x3*x5;
    out[1] = -x0*x6 - x1*sin(q[0]) - x4*x6 - x5*x6;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 3 (add 0, mul 2, div 0, calls 1)
 */
void scara_jacobian_det(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    out[0] = p[1]*p[2]*sin(q[1]);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 66 (add 23, mul 39, div 0, calls 4)
 */
void scara_mass_matrix(const double q[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ*SCARA_NQ])
{
    const double x0 = sin(q[1]);
    const double x1 = p[1]*x0;
    const double x2 = cos(q[3]);
    const double x3 = sin(q[3]);
    const double x4 = cos(q[1]);
    const double x5 = p[1]*x4;
    const double x6 = -p[2] - x5;
    const double x7 = x1*x2 + x3*x6;
    const double x8 = p[7]*x2;
    const double x9 = -x1*x3 + x2*x6;
    const double x10 = p[7]*x3;
    const double x11 = ((1.0/2.0))*p[2];
    const double x12 = x11 + x5;
    const double x13 = p[6]*x6 + x10*x7 + x8*x9;
    const double x14 = p[2]*p[2]*p[5];
    const double x15 = -p[2]*x13 + p[5]*x11*x12 + ((1.0/12.0))*x14 + (1.0/2500.0);
    const double x16 = p[2]*p[7];
    const double x17 = p[2]*p[6] + x16*x2*x2 + x16*x3*x3;
    const double x18 = p[2]*x17 + ((1.0/3.0))*x14 + (1.0/2500.0);
    out[0] = ((1.0/3.0))*p[1]*p[1]*p[4] + p[1]*(x0*(p[5]*x1 + p[6]*x1 - x10*x9 + x7*x8) + x4*(p[5]*x12 - x13)) + x15;
    out[1] = x15;
    out[2] = 0.0;
    out[3] = (-1.0/5000.0);
    out[4] = x18 + x5*(p[5]*x11 + x17);
    out[5] = x18;
    out[6] = 0.0;
    out[7] = (-1.0/5000.0);
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = p[6] + p[7];
    out[11] = 0.0;
    out[12] = (-1.0/5000.0);
    out[13] = (-1.0/5000.0);
    out[14] = 0.0;
    out[15] = (1.0/5000.0);
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 50 (add 16, mul 30, div 0, calls 4)
 */
void scara_coriolis(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    const double x0 = cos(q[1]);
    const double x1 = sin(q[1]);
    const double x2 = dq[0]*dq[0];
    const double x3 = p[1]*x2;
    const double x4 = x1*x3;
    const double x5 = p[5]*x4;
    const double x6 = sin(q[3]);
    const double x7 = cos(q[3]);
    const double x8 = p[2]*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x9 = x0*x3;
    const double x10 = -x8 - x9;
    const double x11 = p[7]*(x10*x7 - x4*x6);
    const double x12 = x11*x6;
    const double x13 = p[7]*(-x10*x6 - x4*x7);
    const double x14 = x13*x7;
    const double x15 = ((1.0/2.0))*p[2]*x5 + p[2]*(p[1]*p[6]*x1*x2 - x12 - x14);
    out[0] = p[1]*(x0*(p[6]*x4 - x12 - x14 + x5) + x1*(p[5]*(-(1.0/2.0)*x8 - x9) + p[6]*x10 + x11*x7 - x13*x6)) + x15;
    out[1] = x15;
    out[2] = 0.0;
    out[3] = 0.0;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 60 (add 19, mul 37, div 0, calls 4)
 */
void scara_coriolis_matrix(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ*SCARA_NQ])
{
    const double x0 = cos(q[1]);
    const double x1 = sin(q[1]);
    const double x2 = p[1]*dq[0];
    const double x3 = x1*x2;
    const double x4 = p[5]*x3;
    const double x5 = sin(q[3]);
    const double x6 = cos(q[3]);
    const double x7 = p[2]*(dq[0] + dq[1]);
    const double x8 = x0*x2;
    const double x9 = -x7 - x8;
    const double x10 = p[7]*(-x3*x5 + x6*x9);
    const double x11 = x10*x5;
    const double x12 = p[7]*(-x3*x6 - x5*x9);
    const double x13 = x12*x6;
    const double x14 = ((1.0/2.0))*x7;
    const double x15 = ((1.0/2.0))*p[2]*x4 + p[2]*(p[1]*dq[0]*p[6]*x1 - x11 - x13);
    const double x16 = p[7]*x7;
    out[0] = p[1]*(x0*(p[6]*x3 - x11 - x13 + x4) + x1*(p[5]*(-x14 - x8) + p[6]*x9 + x10*x6 - x12*x5)) + x15;
    out[1] = x15;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = p[1]*x1*(-p[5]*x14 - p[6]*x7 - x16*x5*x5 - x16*x6*x6);
    out[5] = 0.0;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = 0.0;
    out[15] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 3 (add 1, mul 2, div 0, calls 0)
 */
void scara_gravity(const double q[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    (void)q;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = -p[8]*p[6] - p[8]*p[7];
    out[3] = 0.0;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 19 (add 5, mul 10, div 0, calls 4)
 */
void scara_friction(const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    (void)p;
    const double x0 = scara_sign(dq[0]);
    out[0] = ((3.0/10.0))*dq[0] - (1.0/20.0)*x0*x0 + ((17.0/20.0))*x0;
    out[1] = ((1.0/5.0))*dq[1] + ((1.0/2.0))*scara_sign(dq[1]);
    out[2] = 5.0*dq[2] + 2.0*scara_sign(dq[2]);
    out[3] = ((1.0/100.0))*dq[3] + ((1.0/20.0))*scara_sign(dq[3]);
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 75 (add 25, mul 42, div 0, calls 8)
 */
void scara_bias(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    const double x0 = scara_sign(dq[0]);
    const double x1 = cos(q[1]);
    const double x2 = sin(q[1]);
    const double x3 = dq[0]*dq[0];
    const double x4 = p[1]*x3;
    const double x5 = x2*x4;
    const double x6 = p[5]*x5;
    const double x7 = sin(q[3]);
    const double x8 = cos(q[3]);
    const double x9 = p[2]*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x10 = x1*x4;
    const double x11 = -x10 - x9;
    const double x12 = p[7]*(x11*x8 - x5*x7);
    const double x13 = x12*x7;
    const double x14 = p[7]*(-x11*x7 - x5*x8);
    const double x15 = x14*x8;
    const double x16 = ((1.0/2.0))*p[2]*x6 + p[2]*(p[1]*p[6]*x2*x3 - x13 - x15);
    out[0] = p[1]*(x1*(p[6]*x5 - x13 - x15 + x6) + x2*(p[5]*(-x10 - (1.0/2.0)*x9) + p[6]*x11 + x12*x8 - x14*x7)) + ((3.0/10.0))*dq[0] - (1.0/20.0)*x0*x0 + ((17.0/20.0))*x0 + x16;
    out[1] = ((1.0/5.0))*dq[1] + x16 + ((1.0/2.0))*scara_sign(dq[1]);
    out[2] = 5.0*dq[2] - p[8]*p[6] - p[8]*p[7] + 2.0*scara_sign(dq[2]);
    out[3] = ((1.0/100.0))*dq[3] + ((1.0/20.0))*scara_sign(dq[3]);
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need [kg m^2 (columns 1..n), N m (column n+1)]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x5, column-major (element (i, j) at out[i + 4*j])
 *   operations: 132 (add 48, mul 76, div 0, calls 8)
 */
void scara_mass_matrix_bias(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ*(SCARA_NQ+1)])
{
    const double x0 = sin(q[1]);
    const double x1 = p[1]*x0;
    const double x2 = p[5]*x1;
    const double x3 = p[6]*x1;
    const double x4 = cos(q[3]);
    const double x5 = x1*x4;
    const double x6 = sin(q[3]);
    const double x7 = cos(q[1]);
    const double x8 = p[1]*x7;
    const double x9 = -p[2] - x8;
    const double x10 = x5 + x6*x9;
    const double x11 = p[7]*x4;
    const double x12 = x1*x6;
    const double x13 = -x12 + x4*x9;
    const double x14 = p[7]*x6;
    const double x15 = ((1.0/2.0))*p[2];
    const double x16 = x15 + x8;
    const double x17 = p[6]*x9 + x10*x14 + x11*x13;
    const double x18 = p[2]*p[2]*p[5];
    const double x19 = -p[2]*x17 + p[5]*x15*x16 + ((1.0/12.0))*x18 + (1.0/2500.0);
    const double x20 = p[2]*p[7];
    const double x21 = p[2]*p[6] + x20*x4*x4 + x20*x6*x6;
    const double x22 = p[2]*x21 + ((1.0/3.0))*x18 + (1.0/2500.0);
    const double x23 = scara_sign(dq[0]);
    const double x24 = dq[0]*dq[0];
    const double x25 = x2*x24;
    const double x26 = (dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x27 = x24*x8;
    const double x28 = -p[2]*x26 - x27;
    const double x29 = -x12*x24 + x28*x4;
    const double x30 = x14*x29;
    const double x31 = -x24*x5 - x28*x6;
    const double x32 = x11*x31;
    const double x33 = p[2]*(p[1]*p[6]*x0*x24 - x30 - x32) + x15*x25;
    out[0] = ((1.0/3.0))*p[1]*p[1]*p[4] + p[1]*(x0*(x10*x11 - x13*x14 + x2 + x3) + x7*(p[5]*x16 - x17)) + x19;
    out[1] = x19;
    out[2] = 0.0;
    out[3] = (-1.0/5000.0);
    out[4] = x22 + x8*(p[5]*x15 + x21);
    out[5] = x22;
    out[6] = 0.0;
    out[7] = (-1.0/5000.0);
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = p[6] + p[7];
    out[11] = 0.0;
    out[12] = (-1.0/5000.0);
    out[13] = (-1.0/5000.0);
    out[14] = 0.0;
    out[15] = (1.0/5000.0);
    out[16] = p[1]*(x0*(p[5]*(-x15*x26 - x27) + p[6]*x28 + x11*x29 - x14*x31) + x7*(x24*x3 + x25 - x30 - x32)) + ((3.0/10.0))*dq[0] - (1.0/20.0)*x23*x23 + ((17.0/20.0))*x23 + x33;
    out[17] = ((1.0/5.0))*dq[1] + x33 + ((1.0/2.0))*scara_sign(dq[1]);
    out[18] = 5.0*dq[2] - p[8]*p[6] - p[8]*p[7] + 2.0*scara_sign(dq[2]);
    out[19] = ((1.0/100.0))*dq[3] + ((1.0/20.0))*scara_sign(dq[3]);
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[SCARA_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x1
 *   operations: 104 (add 37, mul 59, div 0, calls 8)
 */
void scara_inverse_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double ddq[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    const double x0 = scara_sign(dq[0]);
    const double x1 = cos(q[1]);
    const double x2 = ddq[0] + ddq[1];
    const double x3 = p[2]*x2;
    const double x4 = sin(q[1]);
    const double x5 = p[1]*dq[0]*dq[0];
    const double x6 = p[1]*ddq[0]*x1 + x4*x5;
    const double x7 = ((1.0/2.0))*x3 + x6;
    const double x8 = -x3 - x6;
    const double x9 = sin(q[3]);
    const double x10 = cos(q[3]);
    const double x11 = p[2]*(dq[0] + dq[1])*(dq[0] + dq[1]);
    const double x12 = -p[1]*ddq[0]*x4 + x1*x5;
    const double x13 = -x11 - x12;
    const double x14 = p[7]*(x10*x13 + x8*x9);
    const double x15 = p[7]*(x10*x8 - x13*x9);
    const double x16 = p[6]*x8 + x10*x15 + x14*x9;
    const double x17 = ((1.0/5000.0))*ddq[3];
    const double x18 = ((1.0/12.0))*p[2]*p[2]*p[5]*x2 + ((1.0/2.0))*p[2]*p[5]*x7 - p[2]*x16 + ((1.0/2500.0))*ddq[0] + ((1.0/2500.0))*ddq[1] - x17;
    const double x19 = ddq[2] - p[8];
    out[0] = ((1.0/3.0))*p[1]*p[1]*ddq[0]*p[4] + p[1]*(x1*(p[5]*x7 - x16) + x4*(p[5]*(-(1.0/2.0)*x11 - x12) + p[6]*x13 + x10*x14 - x15*x9)) + ((3.0/10.0))*dq[0] - (1.0/20.0)*x0*x0 + ((17.0/20.0))*x0 + x18;
    out[1] = ((1.0/5.0))*dq[1] + x18 + ((1.0/2.0))*scara_sign(dq[1]);
    out[2] = 5.0*dq[2] + p[6]*x19 + p[7]*x19 + 2.0*scara_sign(dq[2]);
    out[3] = -(1.0/5000.0)*ddq[0] - (1.0/5000.0)*ddq[1] + ((1.0/100.0))*dq[3] + x17 + ((1.0/20.0))*scara_sign(dq[3]);
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double dq[SCARA_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 62 (add 19, mul 39, div 0, calls 4)
 */
void scara_kinetic_energy(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    const double x0 = p[1]*p[1]*dq[0]*dq[0];
    const double x1 = dq[0] + dq[1];
    const double x2 = ((1.0/5000.0))*dq[0] + ((1.0/5000.0))*dq[1];
    const double x3 = sin(q[1]);
    const double x4 = x0*x3*x3;
    const double x5 = p[1]*dq[0];
    const double x6 = x5*cos(q[1]);
    const double x7 = p[2]*x1;
    const double x8 = dq[2]*dq[2];
    const double x9 = -x6 - x7;
    const double x10 = cos(q[3]);
    const double x11 = x3*x5;
    const double x12 = sin(q[3]);
    out[0] = ((1.0/24.0))*p[2]*p[2]*p[5]*x1*x1 + ((1.0/6.0))*p[4]*x0 + ((1.0/2.0))*p[5]*(x4 + (x6 + ((1.0/2.0))*x7)*(x6 + ((1.0/2.0))*x7)) + ((1.0/2.0))*p[6]*(x4 + x8 + x9*x9) + ((1.0/2.0))*p[7]*(x8 + (x10*x11 + x12*x9)*(x10*x11 + x12*x9) + (x10*x9 - x11*x12)*(x10*x9 - x11*x12)) + ((1.0/2.0))*x1*x2 + ((1.0/2.0))*(((1.0/5000.0))*dq[3] - x2)*(dq[3] - x1);
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[SCARA_NQ]: joint positions (rad or m), length n
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 17 (add 8, mul 9, div 0, calls 0)
 */
void scara_potential_energy(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    const double x0 = p[0]*p[8];
    out[0] = p[4]*x0 + p[5]*x0 - p[6]*(-p[8]*(p[0] - q[2]) - (1.0/10.0)*p[8]) - p[7]*(-p[8]*(p[0] - p[3] - q[2]) - (1.0/50.0)*p[8]);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1, N m/A, V s/rad, ohm, H, A]
 *   const double p[SCARA_NP]: robot parameters in declaration order, length np
 *   out: 4x6, column-major (element (i, j) at out[i + 4*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void scara_drive_constants(const double p[SCARA_NP], double out[SCARA_NQ*6])
{
    (void)p;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 0.0;
    out[6] = 0.0;
    out[7] = 0.0;
    out[8] = 0.0;
    out[9] = 0.0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = 0.0;
    out[13] = 0.0;
    out[14] = 0.0;
    out[15] = 0.0;
    out[16] = 0.0;
    out[17] = 0.0;
    out[18] = 0.0;
    out[19] = 0.0;
    out[20] = 0.0;
    out[21] = 0.0;
    out[22] = 0.0;
    out[23] = 0.0;
}

void scara_manipulability(const double q[SCARA_NQ], const double p[SCARA_NP], double out[1])
{
    static const int rows[SCARA_NTASK] = { 0, 1, 2, 5 };
    double jac[6 * SCARA_NQ];
    double gram[SCARA_NTASK * SCARA_NTASK];
    double w = 1.0;
    int i, j, k;
    scara_jacobian(q, p, jac);
    for (i = 0; i < SCARA_NTASK; ++i) {
        for (j = 0; j < SCARA_NTASK; ++j) {
            double s = 0.0;
            for (k = 0; k < SCARA_NQ; ++k) {
                s += jac[rows[i] + 6 * k] * jac[rows[j] + 6 * k];
            }
            gram[i + SCARA_NTASK * j] = s;
        }
    }
    if (scara_cholesky(SCARA_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < SCARA_NTASK; ++i) {
        w *= gram[i + SCARA_NTASK * i];
    }
    out[0] = w;
}

int scara_forward_dynamics(const double q[SCARA_NQ], const double dq[SCARA_NQ], const double tau[SCARA_NQ], const double p[SCARA_NP], double out[SCARA_NQ])
{
    double mass_bias[SCARA_NQ * (SCARA_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + SCARA_NQ * SCARA_NQ;
    int i;
    if (!scara_all_finite(SCARA_NQ, q) || !scara_all_finite(SCARA_NQ, dq) || !scara_all_finite(SCARA_NQ, tau)) {
        for (i = 0; i < SCARA_NQ; ++i) {
            out[i] = 0.0;
        }
        return SCARA_BAD_INPUT;
    }
    scara_mass_matrix_bias(q, dq, p, mass_bias);
    if (scara_cholesky(SCARA_NQ, mass) != 0) {
        for (i = 0; i < SCARA_NQ; ++i) {
            out[i] = 0.0;
        }
        return SCARA_NOT_POSITIVE;
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        out[i] = tau[i] - bias[i];
    }
    scara_cholesky_solve(SCARA_NQ, mass, out);
    return SCARA_OK;
}

static double scara_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static double scara_position_error(const double target[3], const double q[SCARA_NQ], const double p[SCARA_NP], double e[3])
{
    double r[3];
    scara_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

int scara_ik_numeric(const double target[3], const double q0[SCARA_NQ], const double p[SCARA_NP], int max_iterations, double tolerance, double q[SCARA_NQ], double *residual)
{
    double e[3], e_new[3], y[3], a[9], cand[SCARA_NQ];
    double jac[6 * SCARA_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!scara_all_finite(3, target) || !scara_all_finite(SCARA_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return SCARA_BAD_INPUT;
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        q[i] = scara_clamp(q0[i], scara_q_lower[i], scara_q_upper[i]);
    }
    norm = scara_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        scara_jacobian(q, p, jac);
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < 3; ++j) {
                double s = (i == j) ? lambda * lambda : 0.0;
                for (k = 0; k < SCARA_NQ; ++k) {
                    s += jac[i + 6 * k] * jac[j + 6 * k];
                }
                a[i + 3 * j] = s;
            }
            y[i] = e[i];
        }
        if (scara_cholesky(3, a) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        scara_cholesky_solve(3, a, y);
        for (k = 0; k < SCARA_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = scara_clamp(q[k] + step, scara_q_lower[k], scara_q_upper[k]);
        }
        norm_new = scara_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < SCARA_NQ; ++k) {
                q[k] = cand[k];
            }
            e[0] = e_new[0];
            e[1] = e_new[1];
            e[2] = e_new[2];
            norm = norm_new;
            lambda = lambda * 0.3 > 1e-9 ? lambda * 0.3 : 1e-9;
        } else {
            lambda = lambda * 4.0 < 1e3 ? lambda * 4.0 : 1e3;
        }
    }
    *residual = norm;
    return norm <= tolerance ? SCARA_OK : SCARA_NOT_CONVERGED;
}
