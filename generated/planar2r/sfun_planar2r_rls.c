/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/sfunction/rls.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_planar2r_rls: online identification: recursive least squares with a forgetting factor on the dynamic regressor, the last link's parameters along a basis (by default a payload's mass at the tool).
 *
 * Dialog parameters (in this order):
 *   0 LAMBDA [1]: forgetting factor in (0, 1]: memory TS / (1 - LAMBDA)
 *   1 P0 [1]: initial covariance P = P0 I (units of theta squared)
 *   2 TRACE_MAX [1]: bound of trace(P): forgetting stops there (anti-windup)
 *   3 COUNT [1]: estimated parameters k (1..MAX_ADAPT)
 *   4 BASIS [10*PLANAR2R_MAX_ADAPT]: column j at [10 j]: the last link's standard parameters per unit of theta_j
 *   5 THETA0 [PLANAR2R_MAX_ADAPT]: initial estimates
 *   6 FILTER_A [1]: low-pass a/(s+a) on q, dq and tau, rad/s (0: none)
 *   7 P [PLANAR2R_NP]: the nominal model parameters
 *   8 TS [1]: sample time (s)
 * Input ports:
 *   0 q [PLANAR2R_NQ]: measured joint positions
 *   1 dq [PLANAR2R_NQ]: measured joint velocities
 *   2 tau [PLANAR2R_NQ]: joint torque held over the last sample (the previous command, or Kt Gr times a current sampled with q)
 * Output ports:
 *   0 theta [PLANAR2R_MAX_ADAPT]: the estimates after this sample (the first COUNT)
 *   1 status [1]: 0 ok, 5 P not positive, 6 bad input, 7 overflow, 18 bad timing, 20 not excited (P at its trace bound)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in planar2r_blocks.c / planar2r_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_planar2r_rls.c planar2r_blocks.c planar2r_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_planar2r_rls
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "planar2r_blocks.h"

#define NUM_PARAMS 9
#define PRM_LAMBDA 0
#define PRM_P0 1
#define PRM_TRACE_MAX 2
#define PRM_COUNT 3
#define PRM_BASIS 4
#define PRM_THETA0 5
#define PRM_FILTER_A 6
#define PRM_P 7
#define PRM_TS 8

#define STATE_DOUBLES ((int_T)((sizeof(planar2r_rls_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: expected 9 parameters (LAMBDA, P0, TRACE_MAX, COUNT, BASIS, THETA0, FILTER_A, P, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_LAMBDA)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter LAMBDA must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P0)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter P0 must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TRACE_MAX)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter TRACE_MAX must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_COUNT)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter COUNT must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_BASIS)) != (size_t)(10*PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter BASIS must have 10*PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA0)) != (size_t)(PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter THETA0 must have PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(PLANAR2R_NP)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter P must have PLANAR2R_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 3)) {
        return;
    }
    ssSetInputPortWidth(S, 0, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, PLANAR2R_MAX_ADAPT);
    ssSetOutputPortWidth(S, 1, 1);
    ssSetNumSampleTimes(S, 1);
    ssSetNumRWork(S, RWORK_SIZE);
    ssSetNumIWork(S, 0);
    ssSetNumPWork(S, 0);
    ssSetNumModes(S, 0);
    ssSetNumNonsampledZCs(S, 0);
    ssSetOptions(S, SS_OPTION_EXCEPTION_FREE_CODE);
}

static void mdlInitializeSampleTimes(SimStruct *S)
{
    ssSetSampleTime(S, 0, prm(S, PRM_TS)[0]);
    ssSetOffsetTime(S, 0, 0.0);
}

/* read input port `port` (width n) into a contiguous array */
static void read_input(SimStruct *S, int_T port, int_T n, real_T *out)
{
    InputRealPtrsType u = ssGetInputPortRealSignalPtrs(S, port);
    int_T i;
    for (i = 0; i < n; ++i) {
        out[i] = *u[i];
    }
}

/* which 0: the committed estimator state, 1: the one mdlOutputs computes for mdlUpdate */
static planar2r_rls_state *state_of(SimStruct *S, int_T which)
{
    return (planar2r_rls_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

/* COUNT as a whole number, or 0 when it is not one in 1..MAX_ADAPT (checked before the cast) */
static int estimated_count(SimStruct *S)
{
    const real_T count = prm(S, PRM_COUNT)[0];
    const int whole = (count >= 1.0 && count <= (real_T)PLANAR2R_MAX_ADAPT) ? (int)count : 0;
    return (real_T)whole == count ? whole : 0;
}

static void read_parameters(SimStruct *S, planar2r_rls_params *parameters)
{
    int_T i;
    parameters->lambda = prm(S, PRM_LAMBDA)[0];
    parameters->p0 = prm(S, PRM_P0)[0];
    parameters->trace_max = prm(S, PRM_TRACE_MAX)[0];
    parameters->count = estimated_count(S);
    for (i = 0; i < 10 * PLANAR2R_MAX_ADAPT; ++i) {
        parameters->basis[i] = prm(S, PRM_BASIS)[i];
    }
    parameters->filter_a = prm(S, PRM_FILTER_A)[0];
    parameters->ts = prm(S, PRM_TS)[0];
    for (i = 0; i < PLANAR2R_NP; ++i) {
        parameters->p[i] = prm(S, PRM_P)[i];
    }
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    planar2r_rls_params parameters;
    if (estimated_count(S) == 0) {
        ssSetErrorStatus(S, "sfun_planar2r_rls: COUNT must be a whole number from 1 to PLANAR2R_MAX_ADAPT");
        return;
    }
    read_parameters(S, &parameters);
    planar2r_rls_reset(&parameters, state_of(S, 0), prm(S, PRM_THETA0));
    *state_of(S, 1) = *state_of(S, 0);
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    planar2r_rls_params parameters;
    planar2r_rls_state *pending = state_of(S, 1);
    real_T q[PLANAR2R_NQ], dq[PLANAR2R_NQ], tau[PLANAR2R_NQ];
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, PLANAR2R_NQ, q);
    read_input(S, 1, PLANAR2R_NQ, dq);
    read_input(S, 2, PLANAR2R_NQ, tau);
    *pending = *state_of(S, 0);
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)planar2r_rls_step(&parameters, pending, q, dq, tau,
                                  ssGetOutputPortRealSignal(S, 0));
}

#define MDL_UPDATE
static void mdlUpdate(SimStruct *S, int_T tid)
{
    UNUSED_ARG(tid);
    *state_of(S, 0) = *state_of(S, 1);
}

static void mdlTerminate(SimStruct *S)
{
    UNUSED_ARG(S);
}

#ifdef MATLAB_MEX_FILE
#include "simulink.c"    /* MEX-file interface mechanism */
#elif defined(SL_LITE)
#include "sl_register.h" /* robogen's fixed-step harness */
#else
#include "cg_sfun.h"     /* Simulink Coder generated code */
#endif
