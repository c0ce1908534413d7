/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     scara: SCARA RRPR arm (Spong, Hutchinson, Vidyasagar 2006, Ex. 3.3.2)
 * source:    robots/scara.yaml (sha256 ff4c192050439101e035f607c6fbe8170be36c6ae3adf7a169c78c72ff83dab9)
 * template:  templates/sfunction/cascade.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_scara_cascade: cascade regulation (IV.8.6, IV.8.7): outer digital PID on position, inner PI on motor current.
 *
 * Dialog parameters (in this order):
 *   0 KP [SCARA_NQ]: outer proportional gains (N m/rad)
 *   1 KI [SCARA_NQ]: outer integral gains
 *   2 KD [SCARA_NQ]: outer derivative gains
 *   3 GAIN [1]: extra outer loop gain k (IV.8.7.1)
 *   4 KP_I [1]: inner proportional gain (V/A); thesis 1
 *   5 KI_I [1]: inner integral gain (V/(A s)); thesis 1000
 *   6 I_MAX [SCARA_NQ]: current limits (A)
 *   7 V_MAX [SCARA_NQ]: voltage limits (V)
 *   8 TORQUE_PER_AMP [SCARA_NQ]: Gr Kt per joint (N m/A)
 *   9 FORM [1]: outer PID form: 0 difference equation IV.11, 1 Tustin IV.17
 *   10 FILTER_A [1]: outer derivative low-pass a/(s+a), rad/s (0: none)
 *   11 TS_OUT [1]: outer sample time (s); thesis 1e-3
 *   12 TS_IN [1]: inner sample time (s); thesis 1e-4
 * Input ports:
 *   0 qd [SCARA_NQ]: desired joint positions
 *   1 q [SCARA_NQ]: measured joint positions
 *   2 current [SCARA_NQ]: measured motor currents (A)
 * Output ports:
 *   0 voltage [SCARA_NQ]: motor voltage command (V)
 *   1 i_ref [SCARA_NQ]: current references (A)
 *   2 status [1]: 0 ok, 16 a limit engaged
 * Sample time: discrete, parameter(s) TS_IN,TS_OUT.
 *
 * The algorithm lives in scara_blocks.c / scara_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_scara_cascade.c scara_blocks.c scara_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_scara_cascade
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "scara_blocks.h"

#define NUM_PARAMS 13
#define PRM_KP 0
#define PRM_KI 1
#define PRM_KD 2
#define PRM_GAIN 3
#define PRM_KP_I 4
#define PRM_KI_I 5
#define PRM_I_MAX 6
#define PRM_V_MAX 7
#define PRM_TORQUE_PER_AMP 8
#define PRM_FORM 9
#define PRM_FILTER_A 10
#define PRM_TS_OUT 11
#define PRM_TS_IN 12

#define STATE_DOUBLES ((int_T)((sizeof(scara_cascade_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: expected 13 parameters (KP, KI, KD, GAIN, KP_I, KI_I, I_MAX, V_MAX, TORQUE_PER_AMP, FORM, FILTER_A, TS_OUT, TS_IN)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter KP must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KI)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter KI must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter KD must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_GAIN)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter GAIN must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP_I)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter KP_I must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KI_I)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter KI_I must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_I_MAX)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter I_MAX must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_V_MAX)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter V_MAX must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TORQUE_PER_AMP)) != (size_t)(SCARA_NQ)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter TORQUE_PER_AMP must have SCARA_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FORM)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter FORM must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS_OUT)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter TS_OUT must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS_IN)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_scara_cascade: parameter TS_IN must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 3)) {
        return;
    }
    ssSetInputPortWidth(S, 0, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, SCARA_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    if (!ssSetNumOutputPorts(S, 3)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, SCARA_NQ);
    ssSetOutputPortWidth(S, 1, SCARA_NQ);
    ssSetOutputPortWidth(S, 2, 1);
    ssSetNumSampleTimes(S, 2);
    ssSetNumRWork(S, RWORK_SIZE);
    ssSetNumIWork(S, 0);
    ssSetNumPWork(S, 0);
    ssSetNumModes(S, 0);
    ssSetNumNonsampledZCs(S, 0);
    ssSetOptions(S, SS_OPTION_EXCEPTION_FREE_CODE);
}

static void mdlInitializeSampleTimes(SimStruct *S)
{
    ssSetSampleTime(S, 0, prm(S, PRM_TS_IN)[0]);
    ssSetOffsetTime(S, 0, 0.0);
    ssSetSampleTime(S, 1, prm(S, PRM_TS_OUT)[0]);
    ssSetOffsetTime(S, 1, 0.0);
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

static scara_cascade_state *state_of(SimStruct *S, int_T which)
{
    return (scara_cascade_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

static void read_parameters(SimStruct *S, scara_cascade_params *out)
{
    int_T i;
    for (i = 0; i < SCARA_NQ; ++i) {
        out->outer.kp[i] = prm(S, PRM_KP)[i];
        out->outer.ki[i] = prm(S, PRM_KI)[i];
        out->outer.kd[i] = prm(S, PRM_KD)[i];
        out->i_max[i] = prm(S, PRM_I_MAX)[i];
        out->v_max[i] = prm(S, PRM_V_MAX)[i];
        out->torque_per_amp[i] = prm(S, PRM_TORQUE_PER_AMP)[i];
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        /* clip the outer PID at the torque the current limit allows, so that
           its anti-windup engages while the current reference saturates */
        const double per_amp = out->torque_per_amp[i];
        out->outer.u_max[i] = (per_amp > 0.0 && out->i_max[i] > 0.0 && prm(S, PRM_GAIN)[0] > 0.0)
                                  ? out->i_max[i] * per_amp / prm(S, PRM_GAIN)[0] : 0.0;
    }
    out->outer.ts = prm(S, PRM_TS_OUT)[0];
    out->outer.form = prm(S, PRM_FORM)[0] != 0.0 ? SCARA_DPID_TUSTIN : SCARA_DPID_DIFFERENCE;
    out->outer.filter_a = prm(S, PRM_FILTER_A)[0];
    out->gain = prm(S, PRM_GAIN)[0];
    out->kp_i = prm(S, PRM_KP_I)[0];
    out->ki_i = prm(S, PRM_KI_I)[0];
    out->ts_inner = prm(S, PRM_TS_IN)[0];
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    scara_cascade_reset(state_of(S, 0));
    scara_cascade_reset(state_of(S, 1));
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    scara_cascade_params parameters;
    scara_cascade_state *pending = state_of(S, 1);
    real_T qd[SCARA_NQ], q[SCARA_NQ], e[SCARA_NQ], current[SCARA_NQ];
    real_T *i_ref = ssGetOutputPortRealSignal(S, 1);
    int_T i, status = SCARA_OK;
    read_parameters(S, &parameters);
    *pending = *state_of(S, 0);
    if (ssIsSampleHit(S, 1, tid)) {
        read_input(S, 0, SCARA_NQ, qd);
        read_input(S, 1, SCARA_NQ, q);
        for (i = 0; i < SCARA_NQ; ++i) {
            e[i] = qd[i] - q[i];
        }
        status = scara_cascade_outer_step(&parameters, pending, e);
    }
    if (ssIsSampleHit(S, 0, tid)) {
        read_input(S, 2, SCARA_NQ, current);
        if (scara_cascade_inner_step(&parameters, pending, current, ssGetOutputPortRealSignal(S, 0)) != SCARA_OK) {
            status = SCARA_SATURATED;
        }
    }
    for (i = 0; i < SCARA_NQ; ++i) {
        i_ref[i] = pending->i_ref[i];
    }
    ssGetOutputPortRealSignal(S, 2)[0] = (real_T)status;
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
