/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/sfunction/adaptive.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_scara_adaptive: adaptive computed torque (Slotine and Li 1987): the last link's parameters adapted online, by default the mass of a payload at the tool.
 *
 * Dialog parameters (in this order):
 *   0 LAMBDA [SCARA_NQ]: sliding-surface gains Lambda (1/s): s = (dqd - dq) + Lambda (qd - q)
 *   1 KD [SCARA_NQ]: K_D (N m s/rad or N s/m)
 *   2 UMAX [SCARA_NQ]: output limits (<= 0: none)
 *   3 P [SCARA_NP]: the controller's nominal model parameters
 *   4 COUNT [1]: adapted parameters k (1..MAX_ADAPT)
 *   5 BASIS [10*SCARA_MAX_ADAPT]: column j at [10 j]: the last link's standard parameters per unit of theta_j
 *   6 GAMMA [SCARA_MAX_ADAPT]: adaptation gains
 *   7 THETA0 [SCARA_MAX_ADAPT]: initial estimates
 *   8 THETA_MIN [SCARA_MAX_ADAPT]: lower bounds of the estimates (projection)
 *   9 THETA_MAX [SCARA_MAX_ADAPT]: upper bounds of the estimates (projection)
 *   10 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [SCARA_NQ]: desired joint positions (rad or m)
 *   1 dqd [SCARA_NQ]: desired joint velocities
 *   2 q [SCARA_NQ]: measured joint positions
 *   3 dq [SCARA_NQ]: measured joint velocities
 *   4 ddqd [SCARA_NQ]: desired joint accelerations
 * Output ports:
 *   0 u [SCARA_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 6 bad input (u = 0), 16 saturated, 18 bad timing, 19 an estimate at its bound
 *   2 theta [SCARA_MAX_ADAPT]: the estimates used for this output (the first COUNT)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in scara_blocks.c / scara_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_scara_adaptive.c scara_blocks.c scara_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_scara_adaptive
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "scara_blocks.h"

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

#define STATE_DOUBLES ((int_T)((sizeof(scara_adaptive_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: expected 11 parameters (LAMBDA, KD, UMAX, P, COUNT, BASIS, GAMMA, THETA0, THETA_MIN, THETA_MAX, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_LAMBDA)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter LAMBDA must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter KD must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter UMAX must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(SCARA_NP)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter P must have SCARA_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_COUNT)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter COUNT must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_BASIS)) != (size_t)(10*SCARA_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter BASIS must have 10*SCARA_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_GAMMA)) != (size_t)(SCARA_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter GAMMA must have SCARA_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA0)) != (size_t)(SCARA_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter THETA0 must have SCARA_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA_MIN)) != (size_t)(SCARA_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter THETA_MIN must have SCARA_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_THETA_MAX)) != (size_t)(SCARA_MAX_ADAPT)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter THETA_MAX must have SCARA_MAX_ADAPT elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 5)) {
        return;
    }
    ssSetInputPortWidth(S, 0, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    ssSetInputPortWidth(S, 3, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 3, 1);
    ssSetInputPortWidth(S, 4, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 4, 1);
    if (!ssSetNumOutputPorts(S, 3)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, SCARA_NQ);
    ssSetOutputPortWidth(S, 1, 1);
    ssSetOutputPortWidth(S, 2, SCARA_MAX_ADAPT);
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
static scara_adaptive_state *state_of(SimStruct *S, int_T which)
{
    return (scara_adaptive_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

/* COUNT as a whole number, or 0 when it is not one in 1..MAX_ADAPT (checked before the cast) */
static int adapted_count(SimStruct *S)
{
    const real_T count = prm(S, PRM_COUNT)[0];
    const int whole = (count >= 1.0 && count <= (real_T)SCARA_MAX_ADAPT) ? (int)count : 0;
    return (real_T)whole == count ? whole : 0;
}

static void read_parameters(SimStruct *S, scara_adaptive_params *parameters)
{
    int_T i;
    for (i = 0; i < SCARA_NQ; ++i) {
        parameters->lambda[i] = prm(S, PRM_LAMBDA)[i];
        parameters->kd[i] = prm(S, PRM_KD)[i];
        parameters->u_max[i] = prm(S, PRM_UMAX)[i];
    }
    for (i = 0; i < SCARA_NP; ++i) {
        parameters->p[i] = prm(S, PRM_P)[i];
    }
    parameters->count = adapted_count(S);
    for (i = 0; i < 10 * SCARA_MAX_ADAPT; ++i) {
        parameters->basis[i] = prm(S, PRM_BASIS)[i];
    }
    for (i = 0; i < SCARA_MAX_ADAPT; ++i) {
        parameters->gamma[i] = prm(S, PRM_GAMMA)[i];
        parameters->theta_min[i] = prm(S, PRM_THETA_MIN)[i];
        parameters->theta_max[i] = prm(S, PRM_THETA_MAX)[i];
    }
    parameters->ts = prm(S, PRM_TS)[0];
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    scara_adaptive_params parameters;
    if (adapted_count(S) == 0) {
        ssSetErrorStatus(S, "sfun_scara_adaptive: COUNT must be a whole number from 1 to SCARA_MAX_ADAPT");
        return;
    }
    read_parameters(S, &parameters);
    scara_adaptive_reset(&parameters, state_of(S, 0), prm(S, PRM_THETA0));
    *state_of(S, 1) = *state_of(S, 0);
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    scara_adaptive_params parameters;
    scara_adaptive_state *pending = state_of(S, 1);
    real_T qd[SCARA_NQ], dqd[SCARA_NQ], q[SCARA_NQ], dq[SCARA_NQ], ddqd[SCARA_NQ];
    real_T *theta = ssGetOutputPortRealSignal(S, 2);
    int_T j;
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, SCARA_NQ, qd);
    read_input(S, 1, SCARA_NQ, dqd);
    read_input(S, 2, SCARA_NQ, q);
    read_input(S, 3, SCARA_NQ, dq);
    read_input(S, 4, SCARA_NQ, ddqd);
    *pending = *state_of(S, 0);
    for (j = 0; j < SCARA_MAX_ADAPT; ++j) {
        theta[j] = pending->theta[j];  /* the estimates this output uses */
    }
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)scara_adaptive_step(&parameters, pending, qd, dqd, ddqd, q, dq,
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
