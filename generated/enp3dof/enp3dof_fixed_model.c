/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof_fixed: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/model/ROBOT_model.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 * variant:   specialised: the default parameters are folded in as constants;
 *            the p[] argument is accepted for a uniform interface and ignored.
 */
#include <math.h>

#include "enp3dof_fixed_model.h"

const double enp3dof_fixed_default_params[ENP3DOF_FIXED_NP] = {
    0.168,  /* l0 */
    0.498,  /* l1 */
    0.295,  /* l2 */
    0.28,  /* l3 */
    0.1,  /* d2 */
    0.03,  /* h */
    2.0,  /* m1 */
    1.37,  /* m2 */
    0.425,  /* m3 */
    0.249,  /* lg1 */
    0.1475,  /* lg2 */
    0.14,  /* lg3 */
    0.041334,  /* I1 */
    0.009935354166666667,  /* I2 */
    0.002776666666666667,  /* I3 */
    9.81,  /* g0 */
    7.1e-06,  /* Jm */
    3.5e-06,  /* Bm */
    0.0458,  /* Kt */
    2.49,  /* Ra */
    0.00263,  /* La */
    65.5  /* Gr */
};

const char *const enp3dof_fixed_param_names[ENP3DOF_FIXED_NP] = {
    "l0",
    "l1",
    "l2",
    "l3",
    "d2",
    "h",
    "m1",
    "m2",
    "m3",
    "lg1",
    "lg2",
    "lg3",
    "I1",
    "I2",
    "I3",
    "g0",
    "Jm",
    "Bm",
    "Kt",
    "Ra",
    "La",
    "Gr"
};

const double enp3dof_fixed_q_lower[ENP3DOF_FIXED_NQ] = { -3.141592653589793, -3.141592653589793, -3.141592653589793 };
const double enp3dof_fixed_q_upper[ENP3DOF_FIXED_NQ] = { 3.141592653589793, 3.141592653589793, 3.141592653589793 };

/* In-place Cholesky factorisation of the symmetric n x n column-major
 * matrix a (lower triangle used and overwritten by L). Returns 0, or -1
 * if a is not positive definite. */
static int enp3dof_fixed_cholesky(int n, double *a)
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

/* Solve L L^T x = b in place (b becomes x), L from enp3dof_fixed_cholesky. */
static void enp3dof_fixed_cholesky_solve(int n, const double *l, double *b)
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

static int enp3dof_fixed_all_finite(int n, const double *v)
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
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 4x4, column-major (element (i, j) at out[i + 4*j])
 *   operations: 26 (add 7, mul 13, div 0, calls 6)
 */
void enp3dof_fixed_tool_pose(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[4*4])
{
    (void)p;
    const double x0 = cos(q[0]);
    const double x1 = q[1] + q[2];
    const double x2 = cos(x1);
    const double x3 = x0*x2;
    const double x4 = sin(q[0]);
    const double x5 = x2*x4;
    const double x6 = sin(x1);
    const double x7 = 0.295*cos(q[1]);
    out[0] = x3;
    out[1] = x5;
    out[2] = -x6;
    out[3] = 0.0;
    out[4] = -x0*x6;
    out[5] = -x4*x6;
    out[6] = -x2;
    out[7] = 0.0;
    out[8] = -x4;
    out[9] = x0;
    out[10] = 0.0;
    out[11] = 0.0;
    out[12] = 0.28*x3 - 0.1*x4 + x0*x7;
    out[13] = 0.28*x5 + 0.1*x0 + x4*x7;
    out[14] = -0.295*sin(q[1]) - 0.28*x6 + 0.666;
    out[15] = 1.0;
}

/**
 * position: tool position r = f_r(q) (I-8) [m]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 23 (add 7, mul 10, div 0, calls 6)
 */
void enp3dof_fixed_position(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[3])
{
    (void)p;
    const double x0 = sin(q[0]);
    const double x1 = cos(q[0]);
    const double x2 = 0.295*cos(q[1]);
    const double x3 = q[1] + q[2];
    const double x4 = 0.28*cos(x3);
    out[0] = -0.1*x0 + x1*x2 + x1*x4;
    out[1] = 0.1*x1 + x0*x2 + x0*x4;
    out[2] = -0.295*sin(q[1]) - 0.28*sin(x3) + 0.666;
}

/**
 * jacobian: geometric Jacobian [J_v; J_w] by cross products (I-31..I-35) [m/rad or 1]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x3, column-major (element (i, j) at out[i + 6*j])
 *   operations: 28 (add 8, mul 14, div 0, calls 6)
 */
void enp3dof_fixed_jacobian(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[6*ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = 0.295*cos(q[1]);
    const double x3 = q[1] + q[2];
    const double x4 = 0.28*cos(x3);
    const double x5 = 0.295*sin(q[1]);
    const double x6 = 0.28*sin(x3);
    const double x7 = x0*x6;
    const double x8 = x1*x6;
    const double x9 = -x1;
    out[0] = -0.1*x0 - x1*x2 - x1*x4;
    out[1] = -0.1*x1 + x0*x2 + x0*x4;
    out[2] = 0.0;
    out[3] = 0.0;
    out[4] = 0.0;
    out[5] = 1.0;
    out[6] = -x0*x5 - x7;
    out[7] = -x1*x5 - x8;
    out[8] = -x2 - x4;
    out[9] = x9;
    out[10] = x0;
    out[11] = 0.0;
    out[12] = -x7;
    out[13] = -x8;
    out[14] = -x4;
    out[15] = x9;
    out[16] = x0;
    out[17] = 0.0;
}

/**
 * analytic_jacobian: analytic Jacobian J_r = d r / d q^T of the position (I-17) [m/rad or 1]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 28 (add 8, mul 14, div 0, calls 6)
 */
void enp3dof_fixed_analytic_jacobian(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[3*ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x0 = cos(q[0]);
    const double x1 = sin(q[0]);
    const double x2 = 0.295*cos(q[1]);
    const double x3 = q[1] + q[2];
    const double x4 = 0.28*cos(x3);
    const double x5 = 0.295*sin(q[1]);
    const double x6 = 0.28*sin(x3);
    const double x7 = x0*x6;
    const double x8 = x1*x6;
    out[0] = -0.1*x0 - x1*x2 - x1*x4;
    out[1] = -0.1*x1 + x0*x2 + x0*x4;
    out[2] = 0.0;
    out[3] = -x0*x5 - x7;
    out[4] = -x1*x5 - x8;
    out[5] = -x2 - x4;
    out[6] = -x7;
    out[7] = -x8;
    out[8] = -x4;
}

/**
 * jacobian_dot_dq: d/dt(J) * dq, the velocity-product acceleration term of I-83 [m/s^2, rad/s^2]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 6x1
 *   operations: 86 (add 24, mul 56, div 0, calls 6)
 */
void enp3dof_fixed_jacobian_dot_dq(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[6])
{
    (void)p;
    const double x0 = sin(q[0]);
    const double x1 = dq[0]*dq[0];
    const double x2 = cos(q[0]);
    const double x3 = cos(q[1]);
    const double x4 = x2*x3;
    const double x5 = 0.295*x1;
    const double x6 = dq[1]*dq[1];
    const double x7 = 0.295*x6;
    const double x8 = sin(q[1]);
    const double x9 = q[1] + q[2];
    const double x10 = 0.28*cos(x9);
    const double x11 = x10*x2;
    const double x12 = dq[2]*dq[2];
    const double x13 = sin(x9);
    const double x14 = dq[1]*dq[2];
    const double x15 = 2.0*x14;
    const double x16 = x0*x3;
    const double x17 = dq[0]*x2;
    const double x18 = dq[1]*x17;
    const double x19 = x0*x10;
    const double x20 = 0.28*x13;
    const double x21 = 2.0*x20;
    const double x22 = dq[2]*x17;
    const double x23 = dq[0]*x0;
    out[0] = 0.1*x0*x1 + 0.56*dq[0]*dq[1]*x0*x13 + 0.56*dq[0]*dq[2]*x0*x13 + 0.59*dq[0]*dq[1]*x0*x8 - x1*x11 - x11*x12 - x11*x15 - x11*x6 - x4*x5 - x4*x7;
    out[1] = -0.1*x1*x2 - 0.59*x18*x8 - x1*x19 - x12*x19 - x15*x19 - x16*x5 - x16*x7 - x18*x21 - x19*x6 - x21*x22;
    out[2] = x12*x20 + x14*x21 + x20*x6 + x7*x8;
    out[3] = -x18 - x22;
    out[4] = -dq[1]*x23 - dq[2]*x23;
    out[5] = 0.0;
}

/**
 * jacobian_det: determinant of the square task Jacobian (I-38) [depends on the task space]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 9 (add 2, mul 4, div 0, calls 3)
 */
void enp3dof_fixed_jacobian_det(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[1])
{
    (void)p;
    out[0] = 0.0826*(0.295*cos(q[1]) + 0.28*cos(q[1] + q[2]))*sin(q[2]);
}

/**
 * mass_matrix: joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75) [kg m^2, kg]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 32 (add 13, mul 13, div 0, calls 6)
 */
void enp3dof_fixed_mass_matrix(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x3 = 2.0*q[1];
    const double x4 = 0.5*cos(x3) + 0.5;
    const double x7 = cos(q[2]);
    const double x10 = 0.5*cos(2.0*q[2] + x3) + 0.5;
    const double x12 = sin(q[1]);
    const double x13 = 0.1475*x12;
    const double x14 = 0.00595*sin(q[1] + q[2]);
    const double x15 = 0.1781*x13 + 0.0125375*x12 + x14;
    const double x16 = 0.0175525*x7;
    const double x19 = 0.011106666666666667 + x16;
    out[0] = 0.011106666666666667*x10 + 0.099197775 + 0.07672704166666666*x4 + 0.0175525*(x7 + cos(q[2] + x3));
    out[1] = x15;
    out[2] = x14;
    out[3] = x15;
    out[4] = 2.0*x16 + 0.11829448333333333;
    out[5] = x19;
    out[6] = x14;
    out[7] = x19;
    out[8] = 0.04156744166666667;
}

/**
 * coriolis: Coriolis and centrifugal vector h(q, dq) (I-53) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 82 (add 24, mul 52, div 0, calls 6)
 */
void enp3dof_fixed_coriolis(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x0 = dq[0]*dq[1];
    const double x1 = 2.0*q[1];
    const double x2 = sin(x1);
    const double x3 = 0.009935354166666667*x2;
    const double x4 = cos(q[1]);
    const double x5 = dq[1]*dq[1];
    const double x6 = x0*x2;
    const double x9 = cos(q[1] + q[2]);
    const double x10 = sin(2.0*q[2] + x1);
    const double x11 = 0.002776666666666667*x10;
    const double x12 = dq[0]*dq[2];
    const double x13 = dq[2]*dq[2];
    const double x14 = sin(q[2] + x1);
    const double x15 = 0.425*x0;
    const double x16 = 0.019600000000000003*x10;
    const double x17 = 0.425*x16;
    const double x18 = sin(q[2]);
    const double x19 = dq[0]*dq[0];
    const double x20 = ((1.0/2.0))*x19;
    const double x21 = x2*x20;
    const double x24 = 0.0175525*x19;
    const double x25 = 0.125375*x18;
    const double x26 = x11*x20 + x17*x20;
    out[0] = 0.03880725*x4*x5 + 0.0119*dq[1]*dq[2]*x9 + 0.0175525*dq[0]*dq[2]*(-x14 - x18) - 0.06679168749999999*x6 - 0.0826*x14*x15 + 0.00595*x13*x9 + 0.00595*x5*x9 - x0*x11 - x0*x3 - x11*x12 - x12*x17 - x15*x16;
    out[1] = -0.14*x13*x25 - 0.035105*dq[1]*dq[2]*x18 + 0.06679168749999999*x21 + x14*x24 + x20*x3 + x26;
    out[2] = 0.14*x25*x5 + x24*(0.5*x14 + 0.5*x18) + x26;
}

/**
 * coriolis_matrix: Christoffel Coriolis matrix C(q, dq), C dq = h [N m s, N s]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x3, column-major (element (i, j) at out[i + 3*j])
 *   operations: 76 (add 24, mul 46, div 0, calls 6)
 */
void enp3dof_fixed_coriolis_matrix(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ*ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x0 = ((1.0/2.0))*dq[1];
    const double x1 = 2.0*q[1];
    const double x2 = sin(x1);
    const double x3 = 0.009935354166666667*x2;
    const double x4 = x0*x2;
    const double x7 = sin(q[2] + x1);
    const double x9 = 0.0175525*x7;
    const double x10 = sin(2.0*q[2] + x1);
    const double x11 = 0.002776666666666667*x10;
    const double x12 = ((1.0/2.0))*x11;
    const double x13 = 0.00833*x10;
    const double x14 = sin(q[2]);
    const double x15 = 0.5*x14 + 0.5*x7;
    const double x16 = -x15;
    const double x17 = ((1.0/2.0))*dq[0];
    const double x18 = x17*x2;
    const double x19 = dq[0]*x12;
    const double x20 = x13*x17;
    const double x21 = x19 + x20;
    const double x22 = 0.06679168749999999*x18 + dq[0]*x9 + x17*x3 + x21;
    const double x23 = 0.0175525*dq[0];
    const double x24 = cos(q[1]);
    const double x25 = cos(q[1] + q[2]);
    const double x26 = 0.0175525*dq[2]*x14;
    const double x27 = 0.0175525*dq[1]*x14;
    const double x28 = 0.059500000000000004*x25;
    out[0] = 0.0175525*dq[2]*x16 - 0.5*dq[2]*x13 - 0.06679168749999999*x4 - dq[1]*x9 - dq[2]*x12 - x0*x11 - x0*x13 - x0*x3;
    out[1] = x22;
    out[2] = x15*x23 + x21;
    out[3] = 0.03880725*dq[1]*x24 + 0.00595*dq[1]*x25 + 0.00595*dq[2]*x25 - x22;
    out[4] = -x26;
    out[5] = x27;
    out[6] = 0.1*dq[1]*x28 + 0.1*dq[2]*x28 + x16*x23 - x19 - x20;
    out[7] = -x26 - x27;
    out[8] = 0.0;
}

/**
 * gravity: gravity vector g(q) (I-54) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 7 (add 2, mul 3, div 0, calls 2)
 */
void enp3dof_fixed_gravity(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x0 = 9.81*cos(q[1]);
    const double x1 = 0.5836950000000001*cos(q[1] + q[2]);
    out[0] = 0.0;
    out[1] = -0.32745*x0 - x1;
    out[2] = -x1;
}

/**
 * friction: joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75) [N m, N]
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 3 (add 0, mul 3, div 0, calls 0)
 */
void enp3dof_fixed_friction(const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    out[0] = 0.015015875*dq[0];
    out[1] = 0.015015875*dq[1];
    out[2] = 0.015015875*dq[2];
}

/**
 * bias: non-linear effects h + g + friction: tau at ddq = 0 [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 130 (add 45, mul 81, div 0, calls 4)
 */
void enp3dof_fixed_bias(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x1 = sin(q[1]);
    const double x2 = cos(q[1]);
    const double x3 = -9.81*x2;
    const double x4 = dq[0]*dq[0];
    const double x5 = x1*x2*x4;
    const double x6 = 1.37*(0.1475*x5 + x3);
    const double x7 = sin(q[2]);
    const double x8 = dq[1] + dq[2];
    const double x9 = cos(q[2]);
    const double x10 = dq[0]*x1;
    const double x11 = x10*x9;
    const double x12 = dq[0]*x2;
    const double x13 = x12*x7;
    const double x14 = -x11 - x13;
    const double x15 = 0.002776666666666667*x14;
    const double x16 = dq[1]*x11 + dq[1]*x13 - dq[2]*x14;
    const double x17 = 0.1*x4;
    const double x18 = 2.0*dq[1]*x10;
    const double x19 = 0.425*(0.14*x14*x8 - 0.14*x16 - 0.295*x18 - x17);
    const double x20 = 0.002776666666666667*x16 - 0.14*x19 - x15*x8;
    const double x21 = 9.81*x1;
    const double x22 = x2*x2*x4;
    const double x23 = 0.1475*dq[1];
    const double x24 = 0.03*x10 + x23;
    const double x25 = 1.37*(-0.1475*x22 + 0.03*dq[0]*dq[1]*x1 - dq[1]*x24 - x21);
    const double x26 = x10*x7 - x12*x9;
    const double x27 = 0.295*x5 + x3;
    const double x28 = -0.295*dq[1]*dq[1] - 0.295*x22 - x21;
    const double x29 = -0.14*x26*x26 - 0.14*x8*x8 + x27*x7 + x28*x9;
    const double x30 = 0.425*x7;
    const double x31 = 0.14*x14*x26 + x27*x9 - x28*x7;
    const double x32 = 0.425*x9;
    const double x33 = x29*x30 + x31*x32;
    const double x35 = 0.059500000000000004*x31 + x15*x26;
    out[0] = 0.015015875*dq[0] - 0.1*(-x1*(x33 + x6) + x2*(x25 + x29*x32 - x30*x31)) - x1*(-0.03*x6 - x20*x7) - x2*(0.009935354166666667*x18 - 0.202075*(-0.03*x22 - x10*x23 - x10*x24 - x17) - 0.295*x19 + 0.03*x25 + x20*x9);
    out[1] = 0.009935354166666667*x5 + 0.015015875*dq[1] + 0.1475*x6 + 0.295*x33 + x35;
    out[2] = 0.015015875*dq[2] + x35;
}

/**
 * mass_matrix_bias: [M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need [kg m^2 (columns 1..n), N m (column n+1)]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x4, column-major (element (i, j) at out[i + 3*j])
 *   operations: 160 (add 58, mul 94, div 0, calls 8)
 */
void enp3dof_fixed_mass_matrix_bias(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ*(ENP3DOF_FIXED_NQ+1)])
{
    (void)p;
    const double x3 = 2.0*q[1];
    const double x4 = 0.5*cos(x3) + 0.5;
    const double x7 = cos(q[2]);
    const double x9 = 0.5*cos(2.0*q[2] + x3) + 0.5;
    const double x11 = sin(q[1]);
    const double x12 = 0.1*x11;
    const double x14 = 0.00595*sin(q[1] + q[2]);
    const double x15 = 0.32745*x12 + 0.00606225*x11 + x14;
    const double x16 = 0.425*x7;
    const double x17 = 0.0413*x16;
    const double x20 = 0.011106666666666667 + x17;
    const double x21 = cos(q[1]);
    const double x22 = -9.81*x21;
    const double x23 = dq[0]*dq[0];
    const double x24 = x11*x21*x23;
    const double x25 = 1.37*(0.1475*x24 + x22);
    const double x26 = sin(q[2]);
    const double x27 = dq[1] + dq[2];
    const double x28 = dq[0]*x11;
    const double x29 = x28*x7;
    const double x30 = dq[0]*x21;
    const double x31 = x26*x30;
    const double x32 = -x29 - x31;
    const double x33 = 0.002776666666666667*x32;
    const double x34 = dq[1]*x29 + dq[1]*x31 - dq[2]*x32;
    const double x35 = 0.1*x23;
    const double x36 = 2.0*dq[1]*x28;
    const double x37 = 0.425*(-0.295*x36 + 0.14*x27*x32 - 0.14*x34 - x35);
    const double x38 = 0.002776666666666667*x34 - 0.14*x37 - x27*x33;
    const double x39 = 9.81*x11;
    const double x40 = x21*x21*x23;
    const double x41 = 0.1475*dq[1];
    const double x42 = 0.03*x28 + x41;
    const double x43 = 1.37*(-0.1475*x40 + 0.03*dq[0]*dq[1]*x11 - dq[1]*x42 - x39);
    const double x44 = x26*x28 - x30*x7;
    const double x45 = 0.295*x24 + x22;
    const double x46 = -0.295*dq[1]*dq[1] - 0.295*x40 - x39;
    const double x47 = -0.14*x27*x27 - 0.14*x44*x44 + x26*x45 + x46*x7;
    const double x48 = 0.425*x26;
    const double x49 = 0.14*x32*x44 - x26*x46 + x45*x7;
    const double x50 = x16*x49 + x47*x48;
    const double x52 = 0.059500000000000004*x49 + x33*x44;
    out[0] = 0.011106666666666667*x9 + 0.099197775 + 0.07672704166666666*x4 + 0.0175525*(x7 + cos(q[2] + x3));
    out[1] = x15;
    out[2] = x14;
    out[3] = x15;
    out[4] = 2.0*x17 + 0.11829448333333333;
    out[5] = x20;
    out[6] = x14;
    out[7] = x20;
    out[8] = 0.04156744166666667;
    out[9] = -0.1*(-x11*(x25 + x50) + x21*(x16*x47 + x43 - x48*x49)) + 0.015015875*dq[0] - x11*(-0.03*x25 - x26*x38) - x21*(0.03*x43 + 0.009935354166666667*x36 - 0.202075*(-0.03*x40 - x28*x41 - x28*x42 - x35) - 0.295*x37 + x38*x7);
    out[10] = 0.1475*x25 + 0.009935354166666667*x24 + 0.015015875*dq[1] + 0.295*x50 + x52;
    out[11] = 0.015015875*dq[2] + x52;
}

/**
 * inverse_dynamics: joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75) [N m, N]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double ddq[ENP3DOF_FIXED_NQ]: joint accelerations (rad/s^2 or m/s^2), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x1
 *   operations: 161 (add 61, mul 96, div 0, calls 4)
 */
void enp3dof_fixed_inverse_dynamics(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double ddq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    (void)p;
    const double x3 = sin(q[1]);
    const double x4 = ddq[0]*x3;
    const double x5 = cos(q[1]);
    const double x6 = dq[0]*x5;
    const double x7 = dq[1]*x6;
    const double x8 = -x4 - x7;
    const double x9 = dq[0]*dq[0];
    const double x10 = x3*x5*x9;
    const double x11 = 0.1*x4 - 9.81*x5;
    const double x12 = 1.37*(0.1475*ddq[1] + 0.1475*x10 - 0.03*x7 - 0.03*x8 + x11);
    const double x13 = sin(q[2]);
    const double x14 = dq[1] + dq[2];
    const double x15 = cos(q[2]);
    const double x16 = dq[0]*x3;
    const double x17 = -x13*x6 - x15*x16;
    const double x18 = 0.002776666666666667*x17;
    const double x19 = ddq[0]*x5;
    const double x20 = dq[0]*dq[1]*x3 - x19;
    const double x21 = -dq[2]*x17 - x13*x8 + x15*x20;
    const double x22 = 0.1*x9;
    const double x23 = dq[1]*x16;
    const double x24 = 0.425*(-0.295*x20 - 0.295*x23 + 0.14*x14*x17 - 0.14*x21 - x22);
    const double x25 = 0.002776666666666667*x21 - 0.14*x24 - x14*x18;
    const double x26 = x5*x5*x9;
    const double x27 = 0.1475*dq[1] + 0.03*x16;
    const double x28 = 0.1*x19 + 9.81*x3;
    const double x29 = 1.37*(-0.1475*x26 + 0.03*x20 - dq[1]*x27 - x28);
    const double x30 = x13*x16 - x15*x6;
    const double x31 = 0.295*ddq[1] + 0.295*x10 + x11;
    const double x32 = -0.295*dq[1]*dq[1] - 0.295*x26 - x28;
    const double x33 = -0.14*x14*x14 - 0.14*x30*x30 + x13*x31 + x15*x32;
    const double x34 = 0.425*x13;
    const double x35 = ddq[1] + ddq[2];
    const double x36 = 0.14*x17*x30 + 0.14*x35 - x13*x32 + x15*x31;
    const double x37 = 0.425*x15;
    const double x38 = x33*x34 + x36*x37;
    const double x39 = 0.002776666666666667*x35 + 0.059500000000000004*x36 + x18*x30;
    out[0] = -0.1*(-x3*(x12 + x38) + x5*(x29 + x33*x37 - x34*x36)) + 0.015015875*dq[0] + 0.071794775*ddq[0] - x3*(-0.03*x12 - x13*x25) - x5*(0.009935354166666667*x20 + 0.009935354166666667*x23 - 0.202075*(-0.1475*x20 - 0.03*x26 - x16*x27 - x22) + 0.03*x29 - 0.295*x24 + x15*x25);
    out[1] = 0.015015875*dq[1] + 0.009935354166666667*x10 + 0.04039612916666667*ddq[1] + 0.1475*x12 + 0.295*x38 + x39;
    out[2] = 0.015015875*dq[2] + 0.030460775*ddq[2] + x39;
}

/**
 * kinetic_energy: kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2 [J]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double dq[ENP3DOF_FIXED_NQ]: joint velocities (rad/s or m/s), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 69 (add 21, mul 42, div 0, calls 6)
 */
void enp3dof_fixed_kinetic_energy(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[1])
{
    (void)p;
    const double x0 = dq[1]*dq[2];
    const double x1 = dq[0]*dq[0];
    const double x2 = ((1.0/2.0))*x1;
    const double x3 = dq[1]*dq[1];
    const double x4 = ((1.0/2.0))*x3;
    const double x5 = ((1.0/2.0))*dq[2]*dq[2];
    const double x10 = 0.1*dq[0];
    const double x11 = dq[1]*sin(q[1]);
    const double x12 = 0.1475*dq[0]*x11;
    const double x13 = cos(q[2]);
    const double x15 = 0.0175525*x13;
    const double x18 = 1.37*x2;
    const double x20 = 0.425*x4;
    const double x22 = 0.059500000000000004*x10*sin(q[1] + q[2]);
    const double x23 = 2.0*q[1];
    const double x24 = x1*(0.25*cos(x23) + 0.25);
    const double x25 = x1*(0.25*cos(2.0*q[2] + x23) + 0.25);
    out[0] = 0.1781*x12 + 0.07604477500000001*x2 + 0.07297885833333333*x4 + 0.04156744166666667*x5 + 0.010900000000000002*x18 + 0.106625*x20 + 0.07672704166666666*x24 + 0.004110000000000001*x1 + 0.125375*x10*x11 + 0.0175525*x1*(0.5*x13 + 0.5*cos(q[2] + x23)) + 0.011106666666666667*x0 + 0.011106666666666667*x25 + dq[1]*x22 + dq[2]*x22 + x0*x15 + x15*x3;
}

/**
 * potential_energy: gravitational potential energy [J]
 *   const double q[ENP3DOF_FIXED_NQ]: joint positions (rad or m), length n
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 1x1
 *   operations: 8 (add 3, mul 3, div 0, calls 2)
 */
void enp3dof_fixed_potential_energy(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[1])
{
    (void)p;
    const double x2 = 9.81*sin(q[1]);
    out[0] = 19.909100700000003 - 0.32745*x2 - 0.5836950000000001*sin(q[1] + q[2]);
}

/**
 * drive_constants: per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given) [1, N m/A, V s/rad, ohm, H, A]
 *   const double p[ENP3DOF_FIXED_NP]: robot parameters in declaration order, length np
 *   out: 3x6, column-major (element (i, j) at out[i + 3*j])
 *   operations: 0 (add 0, mul 0, div 0, calls 0)
 */
void enp3dof_fixed_drive_constants(const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ*6])
{
    (void)p;
    out[0] = 65.5;
    out[1] = 65.5;
    out[2] = 65.5;
    out[3] = 0.0458;
    out[4] = 0.0458;
    out[5] = 0.0458;
    out[6] = 0.0458;
    out[7] = 0.0458;
    out[8] = 0.0458;
    out[9] = 2.49;
    out[10] = 2.49;
    out[11] = 2.49;
    out[12] = 0.00263;
    out[13] = 0.00263;
    out[14] = 0.00263;
    out[15] = (3.0/2.0);
    out[16] = (3.0/2.0);
    out[17] = (3.0/2.0);
}

void enp3dof_fixed_manipulability(const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[1])
{
    static const int rows[ENP3DOF_FIXED_NTASK] = { 0, 1, 2 };
    double jac[6 * ENP3DOF_FIXED_NQ];
    double gram[ENP3DOF_FIXED_NTASK * ENP3DOF_FIXED_NTASK];
    double w = 1.0;
    int i, j, k;
    enp3dof_fixed_jacobian(q, p, jac);
    for (i = 0; i < ENP3DOF_FIXED_NTASK; ++i) {
        for (j = 0; j < ENP3DOF_FIXED_NTASK; ++j) {
            double s = 0.0;
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
                s += jac[rows[i] + 6 * k] * jac[rows[j] + 6 * k];
            }
            gram[i + ENP3DOF_FIXED_NTASK * j] = s;
        }
    }
    if (enp3dof_fixed_cholesky(ENP3DOF_FIXED_NTASK, gram) != 0) {
        out[0] = 0.0;
        return;
    }
    for (i = 0; i < ENP3DOF_FIXED_NTASK; ++i) {
        w *= gram[i + ENP3DOF_FIXED_NTASK * i];
    }
    out[0] = w;
}

int enp3dof_fixed_forward_dynamics(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], const double tau[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])
{
    double mass_bias[ENP3DOF_FIXED_NQ * (ENP3DOF_FIXED_NQ + 1)];
    double *mass = mass_bias;
    const double *bias = mass_bias + ENP3DOF_FIXED_NQ * ENP3DOF_FIXED_NQ;
    int i;
    if (!enp3dof_fixed_all_finite(ENP3DOF_FIXED_NQ, q) || !enp3dof_fixed_all_finite(ENP3DOF_FIXED_NQ, dq) || !enp3dof_fixed_all_finite(ENP3DOF_FIXED_NQ, tau)) {
        for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    enp3dof_fixed_mass_matrix_bias(q, dq, p, mass_bias);
    if (enp3dof_fixed_cholesky(ENP3DOF_FIXED_NQ, mass) != 0) {
        for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
            out[i] = 0.0;
        }
        return ENP3DOF_FIXED_NOT_POSITIVE;
    }
    for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
        out[i] = tau[i] - bias[i];
    }
    enp3dof_fixed_cholesky_solve(ENP3DOF_FIXED_NQ, mass, out);
    return ENP3DOF_FIXED_OK;
}

static double enp3dof_fixed_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static double enp3dof_fixed_position_error(const double target[3], const double q[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double e[3])
{
    double r[3];
    enp3dof_fixed_position(q, p, r);
    e[0] = target[0] - r[0];
    e[1] = target[1] - r[1];
    e[2] = target[2] - r[2];
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
}

int enp3dof_fixed_ik_numeric(const double target[3], const double q0[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], int max_iterations, double tolerance, double q[ENP3DOF_FIXED_NQ], double *residual)
{
    double e[3], e_new[3], y[3], a[9], cand[ENP3DOF_FIXED_NQ];
    double jac[6 * ENP3DOF_FIXED_NQ];
    double lambda = 1e-3;
    double norm, norm_new;
    int i, j, k, iteration;
    if (!enp3dof_fixed_all_finite(3, target) || !enp3dof_fixed_all_finite(ENP3DOF_FIXED_NQ, q0) || max_iterations < 0 || !(tolerance > 0.0)) {
        *residual = INFINITY;
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    for (i = 0; i < ENP3DOF_FIXED_NQ; ++i) {
        q[i] = enp3dof_fixed_clamp(q0[i], enp3dof_fixed_q_lower[i], enp3dof_fixed_q_upper[i]);
    }
    norm = enp3dof_fixed_position_error(target, q, p, e);
    for (iteration = 0; iteration < max_iterations && norm > tolerance; ++iteration) {
        enp3dof_fixed_jacobian(q, p, jac);
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < 3; ++j) {
                double s = (i == j) ? lambda * lambda : 0.0;
                for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
                    s += jac[i + 6 * k] * jac[j + 6 * k];
                }
                a[i + 3 * j] = s;
            }
            y[i] = e[i];
        }
        if (enp3dof_fixed_cholesky(3, a) != 0) {
            lambda = lambda * 4.0 + 1e-6;
            continue;
        }
        enp3dof_fixed_cholesky_solve(3, a, y);
        for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
            double step = jac[0 + 6 * k] * y[0] + jac[1 + 6 * k] * y[1] + jac[2 + 6 * k] * y[2];
            cand[k] = enp3dof_fixed_clamp(q[k] + step, enp3dof_fixed_q_lower[k], enp3dof_fixed_q_upper[k]);
        }
        norm_new = enp3dof_fixed_position_error(target, cand, p, e_new);
        if (norm_new < norm) {
            for (k = 0; k < ENP3DOF_FIXED_NQ; ++k) {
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
    return norm <= tolerance ? ENP3DOF_FIXED_OK : ENP3DOF_FIXED_NOT_CONVERGED;
}

static double enp3dof_fixed_wrap(double angle)
{
    double w = remainder(angle, 2.0 * 3.14159265358979323846);
    return w == -3.14159265358979323846 ? 3.14159265358979323846 : w;
}

int enp3dof_fixed_ik_closed_form(const double target[3], int branch, const double p[ENP3DOF_FIXED_NP], double q[3])
{
    const double l01 = 0.666;
    const double d2 = 0.1;
    const double l2 = 0.295;
    const double l3 = 0.28;
    const double sign1 = (branch == 0 || branch == 1) ? 1.0 : -1.0;
    const double sign3 = (branch == 0 || branch == 2) ? 1.0 : -1.0;
    double rx, ry, rz, rho2, scale, s_sq, w, r2, two_l2l3, c3_num, k_sq, s, k;
    double q1, q2, q3, u, a, b;
    int singular;
    (void)p;
    if (branch < 0 || branch > 3 || !enp3dof_fixed_all_finite(3, target)) {
        return ENP3DOF_FIXED_BAD_INPUT;
    }
    rx = target[0];
    ry = target[1];
    rz = target[2];
    rho2 = rx * rx + ry * ry;
    scale = rho2 > 1.0 ? rho2 : 1.0;
    scale = rz * rz > scale ? rz * rz : scale;
    s_sq = rho2 - d2 * d2;
    w = rz - l01;
    r2 = s_sq + w * w;                            /* III-8 */
    two_l2l3 = 2.0 * l2 * l3;
    c3_num = r2 - l2 * l2 - l3 * l3;              /* = 2 l2 l3 C3 */
    k_sq = (two_l2l3 - c3_num) * (two_l2l3 + c3_num); /* III-10, factored */
    if (s_sq < -1e-12 * scale || k_sq < -1e-12 * scale * scale || two_l2l3 == 0.0) {
        return ENP3DOF_FIXED_UNREACHABLE;
    }
    s = sqrt(s_sq > 0.0 ? s_sq : 0.0);
    k = sqrt(k_sq > 0.0 ? k_sq : 0.0);
    singular = s_sq <= 1e-12 * scale || k_sq <= 1e-12 * (two_l2l3 * two_l2l3 > 1.0 ? two_l2l3 * two_l2l3 : 1.0) * scale;
    q1 = atan2(-rx, ry) + sign1 * atan2(s, d2);  /* III-7 */
    q3 = sign3 * atan2(k, c3_num);                /* III-9 */
    u = cos(q1) * rx + sin(q1) * ry;
    a = l3 * cos(q3) + l2;
    b = l3 * sin(q3);
    if (a * a + b * b <= 1e-18 * (l2 * l2 > 1.0 ? l2 * l2 : 1.0)) {
        q2 = 0.0;
        singular = 1;
    } else {
        q2 = atan2(-w * a - u * b, u * a - w * b); /* III-11 */
    }
    q[0] = enp3dof_fixed_wrap(q1);
    q[1] = enp3dof_fixed_wrap(q2);
    q[2] = enp3dof_fixed_wrap(q3);
    return singular ? ENP3DOF_FIXED_SINGULAR : ENP3DOF_FIXED_OK;
}
