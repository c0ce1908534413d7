/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/sfunction/adaptive.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_planar2r_adaptive: adaptive computed torque (Slotine and Li 1987): the last link's parameters adapted online, by default the mass of a payload at the tool.
 *
 * Dialog parameters (in this order):
 *   0 LAMBDA [PLANAR2R_NQ]: sliding-surface gains Lambda (1/s): s = (dqd - dq) + Lambda (qd - q)
 *   1 KD [PLANAR2R_NQ]: K_D (N m s/rad or N s/m)
 *   2 UMAX [PLANAR2R_NQ]: output limits (<= 0: none)
 *   3 P [PLANAR2R_NP]: the controller's nominal model parameters
 *   4 COUNT [1]: adapted parameters k (1..MAX_ADAPT)
 *   5 BASIS [10*PLANAR2R_MAX_ADAPT]: column j at [10 j]: the last link's standard parameters per unit of theta_j
 *   6 GAMMA [PLANAR2R_MAX_ADAPT]: adaptation gains
 *   7 THETA0 [PLANAR2R_MAX_ADAPT]: initial estimates
 *   8 THETA_MIN [PLANAR2R_MAX_ADAPT]: lower bounds of the estimates (projection)
 *   9 THETA_MAX [PLANAR2R_MAX_ADAPT]: upper bounds of the estimates (projection)
 *   10 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [PLANAR2R_NQ]: desired joint positions (rad or m)
 *   1 dqd [PLANAR2R_NQ]: desired joint velocities
 *   2 q [PLANAR2R_NQ]: measured joint positions
 *   3 dq [PLANAR2R_NQ]: measured joint velocities
 *   4 ddqd [PLANAR2R_NQ]: desired joint accelerations
 * Output ports:
 *   0 u [PLANAR2R_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 6 bad input (u = 0), 16 saturated, 18 bad timing, 19 an estimate at its bound
 *   2 theta [PLANAR2R_MAX_ADAPT]: the estimates used for this output (the first COUNT)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in planar2r_blocks.c / planar2r_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_planar2r_adaptive.c planar2r_blocks.c planar2r_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_planar2r_adaptive
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "planar2r_blocks.h"

#define NUM_PARAMS 11
#define PRM_LAMBDA 0
#define PRM_KD 1
#define PRM_UMAX 2
#define PRM_P 3
#define PRM_COUNT 4
#define PRM_BASIS 5
#define PRM_GAMMA 6
#define PRM_THETA0 7
#define PRM_THETA_MIN 8
#define PRM_THETA_MAX 9
#define PRM_TS 10

#define STATE_DOUBLES ((int_T)((sizeof(planar2r_adaptive_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: expected 11 parameters (LAMBDA, KD, UMAX, P, COUNT, BASIS, GAMMA, THETA0, THETA_MIN, THETA_MAX, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_LAMBDA)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter LAMBDA must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter KD must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter UMAX must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(PLANAR2R_NP)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter P must have PLANAR2R_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_COUNT)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter COUNT must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_BASIS)) != (size_t)(10*PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter BASIS must have 10*PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_GAMMA)) != (size_t)(PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter GAMMA must have PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA0)) != (size_t)(PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter THETA0 must have PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA_MIN)) != (size_t)(PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter THETA_MIN must have PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA_MAX)) != (size_t)(PLANAR2R_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter THETA_MAX must have PLANAR2R_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 5)) {
        return;
    }
    ssSetInputPortWidth(S, 0, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    ssSetInputPortWidth(S, 3, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 3, 1);
    ssSetInputPortWidth(S, 4, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 4, 1);
    if (!ssSetNumOutputPorts(S, 3)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, PLANAR2R_NQ);
    ssSetOutputPortWidth(S, 1, 1);
    ssSetOutputPortWidth(S, 2, PLANAR2R_MAX_ADAPT);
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

/* which 0: the committed estimates, 1: the ones mdlOutputs computes for mdlUpdate */
static planar2r_adaptive_state *state_of(SimStruct *S, int_T which)
{
    return (planar2r_adaptive_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

/* COUNT as a whole number, or 0 when it is not one in 1..MAX_ADAPT (checked before the cast) */
static int adapted_count(SimStruct *S)
{
    const real_T count = prm(S, PRM_COUNT)[0];
    const int whole = (count >= 1.0 && count <= (real_T)PLANAR2R_MAX_ADAPT) ? (int)count : 0;
    return (real_T)whole == count ? whole : 0;
}

static void read_parameters(SimStruct *S, planar2r_adaptive_params *parameters)
{
    int_T i;
    for (i = 0; i < PLANAR2R_NQ; ++i) {
        parameters->lambda[i] = prm(S, PRM_LAMBDA)[i];
        parameters->kd[i] = prm(S, PRM_KD)[i];
        parameters->u_max[i] = prm(S, PRM_UMAX)[i];
    }
    for (i = 0; i < PLANAR2R_NP; ++i) {
        parameters->p[i] = prm(S, PRM_P)[i];
    }
    parameters->count = adapted_count(S);
    for (i = 0; i < 10 * PLANAR2R_MAX_ADAPT; ++i) {
        parameters->basis[i] = prm(S, PRM_BASIS)[i];
    }
    for (i = 0; i < PLANAR2R_MAX_ADAPT; ++i) {
        parameters->gamma[i] = prm(S, PRM_GAMMA)[i];
        parameters->theta_min[i] = prm(S, PRM_THETA_MIN)[i];
        parameters->theta_max[i] = prm(S, PRM_THETA_MAX)[i];
    }
    parameters->ts = prm(S, PRM_TS)[0];
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    planar2r_adaptive_params parameters;
    if (adapted_count(S) == 0) {
        ssSetErrorStatus(S, "sfun_planar2r_adaptive: COUNT must be a whole number from 1 to PLANAR2R_MAX_ADAPT");
        return;
    }
    read_parameters(S, &parameters);
    planar2r_adaptive_reset(&parameters, state_of(S, 0), prm(S, PRM_THETA0));
    *state_of(S, 1) = *state_of(S, 0);
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    planar2r_adaptive_params parameters;
    planar2r_adaptive_state *pending = state_of(S, 1);
    real_T qd[PLANAR2R_NQ], dqd[PLANAR2R_NQ], q[PLANAR2R_NQ], dq[PLANAR2R_NQ], ddqd[PLANAR2R_NQ];
    real_T *theta = ssGetOutputPortRealSignal(S, 2);
    int_T j;
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, PLANAR2R_NQ, qd);
    read_input(S, 1, PLANAR2R_NQ, dqd);
    read_input(S, 2, PLANAR2R_NQ, q);
    read_input(S, 3, PLANAR2R_NQ, dq);
    read_input(S, 4, PLANAR2R_NQ, ddqd);
    *pending = *state_of(S, 0);
    for (j = 0; j < PLANAR2R_MAX_ADAPT; ++j) {
        theta[j] = pending->theta[j];  /* the estimates this output uses */
    }
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)planar2r_adaptive_step(&parameters, pending, qd, dqd, ddqd, q, dq,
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
