/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/mex/ROBOT_mex.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * MEX gateway to the model kernels of planar2r: a MATLAB/Octave function
 *
 *   out = planar2r_mex(quantity, inputs..., [p])
 *
 * with the inputs of each quantity in this order (vectors, any orientation),
 * the parameter vector p last and optional (default: the robot file's):
 *   tool_pose            (q, p) -> 4x4
 *   position             (q, p) -> 3x1
 *   jacobian             (q, p) -> 6x2
 *   analytic_jacobian    (q, p) -> 3x2
 *   jacobian_dot_dq      (q, dq, p) -> 6x1
 *   jacobian_derivatives (q, p) -> 6x4
 *   jacobian_det         (q, p) -> 1x1
 *   mass_matrix          (q, p) -> 2x2
 *   coriolis             (q, dq, p) -> 2x1
 *   coriolis_matrix      (q, dq, p) -> 2x2
 *   gravity              (q, p) -> 2x1
 *   friction             (dq, p) -> 2x1
 *   bias                 (q, dq, p) -> 2x1
 *   mass_matrix_bias     (q, dq, p) -> 2x3
 *   inverse_dynamics     (q, dq, ddq, p) -> 2x1
 *   inverse_dynamics_derivatives (q, dq, ddq, p) -> 2x4
 *   kinetic_energy       (q, dq, p) -> 1x1
 *   potential_energy     (q, p) -> 1x1
 *   drive_constants      (p) -> 2x6
 *   regressor            (q, dq, ddq, p) -> 2x24
 *   base_regressor       (q, dq, ddq, p) -> 2x10
 *   manipulability       (q, p) -> 1x1
 *   forward_dynamics     (q, dq, tau, p) -> NQx1 (an error unless the status is OK)
 *   forward_dynamics_derivatives (q, dq, tau, p) -> NQx(3 NQ) (an error unless the status is OK)
 *   ik_numeric           (target, q0, p) -> [q, status, residual]
 *   ik_pose              (target 4x4, q0, w_position, w_orientation, p) -> [q, status, residual]
 * status: the codes of planar2r_model.h: 0 OK, 1 SINGULAR, 2 UNREACHABLE, 3 LIMITS,
 * 4 NOT_CONVERGED, 5 NOT_POSITIVE, 6 BAD_INPUT (NaN or inf in an input or p),
 * 7 NOT_FINITE (finite inputs, the result overflowed).
 * Matrices come back column-major, as MATLAB stores them.
 * Build: mex planar2r_mex.c planar2r_model.c   (Octave: mkoctfile --mex ...)
 */
#include <string.h>

#include "mex.h"
#include "planar2r_model.h"

static const double *vector_arg(const mxArray *a, size_t n, const char *what)
{
    if (!mxIsDouble(a) || mxIsComplex(a) || mxGetNumberOfElements(a) != n) {
        mexErrMsgIdAndTxt("planar2r:input", "%s must be a real vector of %d elements", what, (int)n);
    }
    return mxGetPr(a);
}

/* p: the optional last argument */
static const double *params_arg(int nrhs, const mxArray *prhs[], int index)
{
    if (nrhs > index) {
        return vector_arg(prhs[index], PLANAR2R_NP, "p");
    }
    return planar2r_default_params;
}

static void expect_args(int nrhs, int needed, const char *quantity)
{
    if (nrhs < needed || nrhs > needed + 1) {
        mexErrMsgIdAndTxt("planar2r:nargin", "%s takes %d inputs (and p, optional)", quantity, needed - 1);
    }
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char quantity[64];
    (void)nlhs;
    if (nrhs < 1 || !mxIsChar(prhs[0]) || mxGetString(prhs[0], quantity, sizeof quantity) != 0) {
        mexErrMsgIdAndTxt("planar2r:quantity", "the first argument is the quantity name");
    }
    if (!strcmp(quantity, "tool_pose")) {
        double *out;
        expect_args(nrhs, 2, "tool_pose");
        plhs[0] = mxCreateDoubleMatrix(4, 4, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_tool_pose(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "position")) {
        double *out;
        expect_args(nrhs, 2, "position");
        plhs[0] = mxCreateDoubleMatrix(3, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_position(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "jacobian")) {
        double *out;
        expect_args(nrhs, 2, "jacobian");
        plhs[0] = mxCreateDoubleMatrix(6, 2, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_jacobian(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "analytic_jacobian")) {
        double *out;
        expect_args(nrhs, 2, "analytic_jacobian");
        plhs[0] = mxCreateDoubleMatrix(3, 2, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_analytic_jacobian(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "jacobian_dot_dq")) {
        double *out;
        expect_args(nrhs, 3, "jacobian_dot_dq");
        plhs[0] = mxCreateDoubleMatrix(6, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_jacobian_dot_dq(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "jacobian_derivatives")) {
        double *out;
        expect_args(nrhs, 2, "jacobian_derivatives");
        plhs[0] = mxCreateDoubleMatrix(6, 4, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_jacobian_derivatives(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "jacobian_det")) {
        double *out;
        expect_args(nrhs, 2, "jacobian_det");
        plhs[0] = mxCreateDoubleMatrix(1, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_jacobian_det(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "mass_matrix")) {
        double *out;
        expect_args(nrhs, 2, "mass_matrix");
        plhs[0] = mxCreateDoubleMatrix(2, 2, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_mass_matrix(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "coriolis")) {
        double *out;
        expect_args(nrhs, 3, "coriolis");
        plhs[0] = mxCreateDoubleMatrix(2, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_coriolis(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "coriolis_matrix")) {
        double *out;
        expect_args(nrhs, 3, "coriolis_matrix");
        plhs[0] = mxCreateDoubleMatrix(2, 2, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_coriolis_matrix(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "gravity")) {
        double *out;
        expect_args(nrhs, 2, "gravity");
        plhs[0] = mxCreateDoubleMatrix(2, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_gravity(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "friction")) {
        double *out;
        expect_args(nrhs, 2, "friction");
        plhs[0] = mxCreateDoubleMatrix(2, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_friction(vector_arg(prhs[1], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "bias")) {
        double *out;
        expect_args(nrhs, 3, "bias");
        plhs[0] = mxCreateDoubleMatrix(2, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_bias(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "mass_matrix_bias")) {
        double *out;
        expect_args(nrhs, 3, "mass_matrix_bias");
        plhs[0] = mxCreateDoubleMatrix(2, 3, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_mass_matrix_bias(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "inverse_dynamics")) {
        double *out;
        expect_args(nrhs, 4, "inverse_dynamics");
        plhs[0] = mxCreateDoubleMatrix(2, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_inverse_dynamics(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), vector_arg(prhs[3], PLANAR2R_NQ, "ddq"), params_arg(nrhs, prhs, 4), out);
        return;
    }
    if (!strcmp(quantity, "inverse_dynamics_derivatives")) {
        double *out;
        expect_args(nrhs, 4, "inverse_dynamics_derivatives");
        plhs[0] = mxCreateDoubleMatrix(2, 4, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_inverse_dynamics_derivatives(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), vector_arg(prhs[3], PLANAR2R_NQ, "ddq"), params_arg(nrhs, prhs, 4), out);
        return;
    }
    if (!strcmp(quantity, "kinetic_energy")) {
        double *out;
        expect_args(nrhs, 3, "kinetic_energy");
        plhs[0] = mxCreateDoubleMatrix(1, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_kinetic_energy(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), params_arg(nrhs, prhs, 3), out);
        return;
    }
    if (!strcmp(quantity, "potential_energy")) {
        double *out;
        expect_args(nrhs, 2, "potential_energy");
        plhs[0] = mxCreateDoubleMatrix(1, 1, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_potential_energy(vector_arg(prhs[1], PLANAR2R_NQ, "q"), params_arg(nrhs, prhs, 2), out);
        return;
    }
    if (!strcmp(quantity, "drive_constants")) {
        double *out;
        expect_args(nrhs, 1, "drive_constants");
        plhs[0] = mxCreateDoubleMatrix(2, 6, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_drive_constants(params_arg(nrhs, prhs, 1), out);
        return;
    }
    if (!strcmp(quantity, "regressor")) {
        double *out;
        expect_args(nrhs, 4, "regressor");
        plhs[0] = mxCreateDoubleMatrix(2, 24, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_regressor(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), vector_arg(prhs[3], PLANAR2R_NQ, "ddq"), params_arg(nrhs, prhs, 4), out);
        return;
    }
    if (!strcmp(quantity, "base_regressor")) {
        double *out;
        expect_args(nrhs, 4, "base_regressor");
        plhs[0] = mxCreateDoubleMatrix(2, 10, mxREAL);
        out = mxGetPr(plhs[0]);
        planar2r_base_regressor(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"), vector_arg(prhs[3], PLANAR2R_NQ, "ddq"), params_arg(nrhs, prhs, 4), out);
        return;
    }
    if (!strcmp(quantity, "manipulability")) {
        const double *q;
        expect_args(nrhs, 2, quantity);
        q = vector_arg(prhs[1], PLANAR2R_NQ, "q");
        plhs[0] = mxCreateDoubleMatrix(1, 1, mxREAL);
        planar2r_manipulability(q, params_arg(nrhs, prhs, 2), mxGetPr(plhs[0]));
        return;
    }
    if (!strcmp(quantity, "forward_dynamics")) {
        int status;
        expect_args(nrhs, 4, quantity);
        plhs[0] = mxCreateDoubleMatrix(PLANAR2R_NQ, 1, mxREAL);
        status = planar2r_forward_dynamics(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"),
                                           vector_arg(prhs[3], PLANAR2R_NQ, "tau"), params_arg(nrhs, prhs, 4),
                                           mxGetPr(plhs[0]));
        if (status == PLANAR2R_BAD_INPUT) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics failed: q, dq, tau or p is not finite");
        } else if (status == PLANAR2R_NOT_FINITE) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics failed: the result overflowed (not finite)");
        } else if (status != PLANAR2R_OK) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics failed: M is not positive definite");
        }
        return;
    }
    if (!strcmp(quantity, "forward_dynamics_derivatives")) {
        int status;
        expect_args(nrhs, 4, quantity);
        plhs[0] = mxCreateDoubleMatrix(PLANAR2R_NQ, 3 * PLANAR2R_NQ, mxREAL);
        status = planar2r_forward_dynamics_derivatives(vector_arg(prhs[1], PLANAR2R_NQ, "q"), vector_arg(prhs[2], PLANAR2R_NQ, "dq"),
                                                       vector_arg(prhs[3], PLANAR2R_NQ, "tau"), params_arg(nrhs, prhs, 4),
                                                       mxGetPr(plhs[0]));
        if (status == PLANAR2R_BAD_INPUT) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics derivatives failed: q, dq, tau or p is not finite");
        } else if (status == PLANAR2R_NOT_FINITE) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics derivatives failed: the result overflowed (not finite)");
        } else if (status != PLANAR2R_OK) {
            mexErrMsgIdAndTxt("planar2r:dynamics", "forward dynamics derivatives failed: M is not positive definite");
        }
        return;
    }
    if (!strcmp(quantity, "ik_numeric")) {
        double residual;
        int status;
        expect_args(nrhs, 3, quantity);
        plhs[0] = mxCreateDoubleMatrix(PLANAR2R_NQ, 1, mxREAL);
        status = planar2r_ik_numeric(vector_arg(prhs[1], 3, "target"), vector_arg(prhs[2], PLANAR2R_NQ, "q0"),
                                   params_arg(nrhs, prhs, 3), 200, 1e-10, mxGetPr(plhs[0]), &residual);
        plhs[1] = mxCreateDoubleScalar((double)status);
        plhs[2] = mxCreateDoubleScalar(residual);
        return;
    }
    if (!strcmp(quantity, "ik_pose")) {
        const double *target, *q0, *p;
        double w_position, w_orientation, residual;
        int status;
        expect_args(nrhs, 5, quantity);
        target = vector_arg(prhs[1], 16, "target (4x4)");  /* checked in order: the first bad one is named */
        q0 = vector_arg(prhs[2], PLANAR2R_NQ, "q0");
        w_position = vector_arg(prhs[3], 1, "w_position")[0];
        w_orientation = vector_arg(prhs[4], 1, "w_orientation")[0];
        p = params_arg(nrhs, prhs, 5);
        plhs[0] = mxCreateDoubleMatrix(PLANAR2R_NQ, 1, mxREAL);
        status = planar2r_ik_pose(target, q0, p, w_position, w_orientation, 200, 1e-10,
                                  mxGetPr(plhs[0]), &residual);
        plhs[1] = mxCreateDoubleScalar((double)status);
        plhs[2] = mxCreateDoubleScalar(residual);
        return;
    }
    mexErrMsgIdAndTxt("planar2r:quantity", "unknown quantity '%s'", quantity);
}
