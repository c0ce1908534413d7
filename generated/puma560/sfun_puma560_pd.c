/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/sfunction/pd.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_puma560_pd: PD controller (I-76, IV.4) with optional derivative filter (IV.8).
 *
 * Dialog parameters (in this order):
 *   0 KP [PUMA560_NQ]: proportional gains
 *   1 KD [PUMA560_NQ]: derivative gains
 *   2 UMAX [PUMA560_NQ]: output limits (<= 0: none)
 *   3 PREDICTIVE [1]: 1: Kd (dqd - dq), 0: -Kd dq
 *   4 FILTER_A [1]: derivative low-pass a/(s+a), rad/s (0: none)
 *   5 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [PUMA560_NQ]: desired joint positions (rad or m)
 *   1 dqd [PUMA560_NQ]: desired joint velocities
 *   2 q [PUMA560_NQ]: measured joint positions
 *   3 dq [PUMA560_NQ]: measured joint velocities
 * Output ports:
 *   0 u [PUMA560_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in puma560_blocks.c / puma560_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_puma560_pd.c puma560_blocks.c puma560_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_puma560_pd
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "puma560_blocks.h"

#define NUM_PARAMS 6
#define PRM_KP 0
#define PRM_KD 1
#define PRM_UMAX 2
#define PRM_PREDICTIVE 3
#define PRM_FILTER_A 4
#define PRM_TS 5

#define STATE_DOUBLES ((int_T)((sizeof(puma560_pd_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: expected 6 parameters (KP, KD, UMAX, PREDICTIVE, FILTER_A, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(PUMA560_NQ)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter KP must have PUMA560_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(PUMA560_NQ)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter KD must have PUMA560_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(PUMA560_NQ)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter UMAX must have PUMA560_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_PREDICTIVE)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter PREDICTIVE must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_puma560_pd: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 4)) {
        return;
    }
    ssSetInputPortWidth(S, 0, PUMA560_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, PUMA560_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, PUMA560_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    ssSetInputPortWidth(S, 3, PUMA560_NQ);
    ssSetInputPortDirectFeedThrough(S, 3, 1);
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, PUMA560_NQ);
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

static puma560_pd_state *state_of(SimStruct *S, int_T which)
{
    return (puma560_pd_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    puma560_pd_reset(state_of(S, 0));
    puma560_pd_reset(state_of(S, 1));
}

static void read_parameters(SimStruct *S, puma560_pd_params *out)
{
    int_T i;
    for (i = 0; i < PUMA560_NQ; ++i) {
        out->kp[i] = prm(S, PRM_KP)[i];
        out->kd[i] = prm(S, PRM_KD)[i];
        out->u_max[i] = prm(S, PRM_UMAX)[i];
    }
    out->predictive = prm(S, PRM_PREDICTIVE)[0] != 0.0;
    out->filter_a = prm(S, PRM_FILTER_A)[0];
    out->ts = prm(S, PRM_TS)[0];
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    puma560_pd_params parameters;
    puma560_pd_state *pending = state_of(S, 1);
    real_T *u = ssGetOutputPortRealSignal(S, 0);
    real_T qd[PUMA560_NQ], dqd[PUMA560_NQ], q[PUMA560_NQ], dq[PUMA560_NQ];
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, PUMA560_NQ, qd);
    read_input(S, 1, PUMA560_NQ, dqd);
    read_input(S, 2, PUMA560_NQ, q);
    read_input(S, 3, PUMA560_NQ, dq);
    *pending = *state_of(S, 0);
    ssGetOutputPortRealSignal(S, 1)[0] = (real_T)puma560_pd_step(&parameters, pending, qd, dqd, q,
                                                                 dq, u);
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
