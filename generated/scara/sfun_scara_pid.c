/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/sfunction/pid.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_scara_pid: PID controller (IV.5..IV.7) with anti-windup.
 *
 * Dialog parameters (in this order):
 *   0 KP [SCARA_NQ]: proportional gains
 *   1 KI [SCARA_NQ]: integral gains
 *   2 KD [SCARA_NQ]: derivative gains
 *   3 UMAX [SCARA_NQ]: output limits (<= 0: none)
 *   4 PREDICTIVE [1]: 1: Kd (dqd - dq), 0: -Kd dq
 *   5 FILTER_A [1]: derivative low-pass a/(s+a), rad/s (0: none)
 *   6 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [SCARA_NQ]: desired joint positions (rad or m)
 *   1 dqd [SCARA_NQ]: desired joint velocities
 *   2 q [SCARA_NQ]: measured joint positions
 *   3 dq [SCARA_NQ]: measured joint velocities
 * Output ports:
 *   0 u [SCARA_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in scara_blocks.c / scara_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_scara_pid.c scara_blocks.c scara_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_scara_pid
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "scara_blocks.h"

#define NUM_PARAMS 7
#define PRM_KP 0
#define PRM_KI 1
#define PRM_KD 2
#define PRM_UMAX 3
#define PRM_PREDICTIVE 4
#define PRM_FILTER_A 5
#define PRM_TS 6

#define STATE_DOUBLES ((int_T)((sizeof(scara_pid_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_scara_pid: expected 7 parameters (KP, KI, KD, UMAX, PREDICTIVE, FILTER_A, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter KP must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KI)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter KI must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter KD must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter UMAX must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_PREDICTIVE)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter PREDICTIVE must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_pid: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 4)) {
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
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, SCARA_NQ);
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

static scara_pid_state *state_of(SimStruct *S, int_T which)
{
    return (scara_pid_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    scara_pid_reset(state_of(S, 0));
    scara_pid_reset(state_of(S, 1));
}

static void read_parameters(SimStruct *S, scara_pid_params *out)
{
    int_T i;
    for (i = 0; i < SCARA_NQ; ++i) {
        out->kp[i] = prm(S, PRM_KP)[i];
        out->ki[i] = prm(S, PRM_KI)[i];
        out->kd[i] = prm(S, PRM_KD)[i];
        out->u_max[i] = prm(S, PRM_UMAX)[i];
    }
    out->predictive = prm(S, PRM_PREDICTIVE)[0] != 0.0;
    out->filter_a = prm(S, PRM_FILTER_A)[0];
    out->ts = prm(S, PRM_TS)[0];
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    scara_pid_params parameters;
    scara_pid_state *pending = state_of(S, 1);
    real_T *u = ssGetOutputPortRealSignal(S, 0);
    real_T qd[SCARA_NQ], dqd[SCARA_NQ], q[SCARA_NQ], dq[SCARA_NQ];
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, SCARA_NQ, qd);
    read_input(S, 1, SCARA_NQ, dqd);
    read_input(S, 2, SCARA_NQ, q);
    read_input(S, 3, SCARA_NQ, dq);
    *pending = *state_of(S, 0);
    ssGetOutputPortRealSignal(S, 1)[0] = (real_T)scara_pid_step(&parameters, pending, qd, dqd, q,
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
