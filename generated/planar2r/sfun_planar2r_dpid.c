/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/sfunction/dpid.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_planar2r_dpid: digital PID: difference equation (IV.11) or Tustin form (IV.17).
 *
 * Dialog parameters (in this order):
 *   0 KP [PLANAR2R_NQ]: proportional gains
 *   1 KI [PLANAR2R_NQ]: integral gains
 *   2 KD [PLANAR2R_NQ]: derivative gains
 *   3 UMAX [PLANAR2R_NQ]: output limits (<= 0: none)
 *   4 FORM [1]: 0: difference equation IV.11, 1: Tustin IV.17
 *   5 FILTER_A [1]: derivative low-pass a/(s+a) = N of kd s/(1+s/N), rad/s (0: none)
 *   6 TS [1]: the controller's own sample time (s)
 * Input ports:
 *   0 qd [PLANAR2R_NQ]: desired joint positions
 *   1 q [PLANAR2R_NQ]: measured joint positions
 * Output ports:
 *   0 u [PLANAR2R_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in planar2r_blocks.c / planar2r_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_planar2r_dpid.c planar2r_blocks.c planar2r_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_planar2r_dpid
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "planar2r_blocks.h"

#define NUM_PARAMS 7
#define PRM_KP 0
#define PRM_KI 1
#define PRM_KD 2
#define PRM_UMAX 3
#define PRM_FORM 4
#define PRM_FILTER_A 5
#define PRM_TS 6

#define STATE_DOUBLES ((int_T)((sizeof(planar2r_dpid_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: expected 7 parameters (KP, KI, KD, UMAX, FORM, FILTER_A, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter KP must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KI)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter KI must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter KD must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter UMAX must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FORM)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter FORM must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_dpid: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 2)) {
        return;
    }
    ssSetInputPortWidth(S, 0, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, PLANAR2R_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, PLANAR2R_NQ);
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

static planar2r_dpid_state *state_of(SimStruct *S, int_T which)
{
    return (planar2r_dpid_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    planar2r_dpid_reset(state_of(S, 0));
    planar2r_dpid_reset(state_of(S, 1));
}

static void read_parameters(SimStruct *S, planar2r_dpid_params *out)
{
    int_T i;
    for (i = 0; i < PLANAR2R_NQ; ++i) {
        out->kp[i] = prm(S, PRM_KP)[i];
        out->ki[i] = prm(S, PRM_KI)[i];
        out->kd[i] = prm(S, PRM_KD)[i];
        out->u_max[i] = prm(S, PRM_UMAX)[i];
    }
    out->form = prm(S, PRM_FORM)[0] != 0.0 ? PLANAR2R_DPID_TUSTIN : PLANAR2R_DPID_DIFFERENCE;
    out->filter_a = prm(S, PRM_FILTER_A)[0];
    out->ts = prm(S, PRM_TS)[0];
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    planar2r_dpid_params parameters;
    planar2r_dpid_state *pending = state_of(S, 1);
    real_T *u = ssGetOutputPortRealSignal(S, 0);
    real_T qd[PLANAR2R_NQ], q[PLANAR2R_NQ], e[PLANAR2R_NQ];
    int_T i;
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, PLANAR2R_NQ, qd);
    read_input(S, 1, PLANAR2R_NQ, q);
    for (i = 0; i < PLANAR2R_NQ; ++i) {
        e[i] = qd[i] - q[i];
    }
    *pending = *state_of(S, 0);
    ssGetOutputPortRealSignal(S, 1)[0] = (real_T)planar2r_dpid_step(&parameters, pending, e, u);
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
