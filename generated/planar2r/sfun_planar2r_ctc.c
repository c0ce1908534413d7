/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     planar2r: Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4)
 * source:    robots/planar2r.yaml (sha256 9cd56f915696410b4e58114bc941f4321e0a357ee13b8e145c46e66892e1c6ea)
 * template:  templates/sfunction/ctc.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_planar2r_ctc: computed torque in joint space (I-80, I-81).
 *
 * Dialog parameters (in this order):
 *   0 KP [PLANAR2R_NQ]: servo stiffness (1/s^2)
 *   1 KD [PLANAR2R_NQ]: servo damping (1/s)
 *   2 UMAX [PLANAR2R_NQ]: output limits (<= 0: none)
 *   3 P [PLANAR2R_NP]: the controller's model parameters
 *   4 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [PLANAR2R_NQ]: desired joint positions (rad or m)
 *   1 dqd [PLANAR2R_NQ]: desired joint velocities
 *   2 q [PLANAR2R_NQ]: measured joint positions
 *   3 dq [PLANAR2R_NQ]: measured joint velocities
 *   4 ddqd [PLANAR2R_NQ]: desired joint accelerations
 * Output ports:
 *   0 u [PLANAR2R_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in planar2r_blocks.c / planar2r_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_planar2r_ctc.c planar2r_blocks.c planar2r_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_planar2r_ctc
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "planar2r_blocks.h"

#define NUM_PARAMS 5
#define PRM_KP 0
#define PRM_KD 1
#define PRM_UMAX 2
#define PRM_P 3
#define PRM_TS 4

#define RWORK_SIZE 1

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: expected 5 parameters (KP, KD, UMAX, P, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: parameter KP must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: parameter KD must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(PLANAR2R_NQ)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: parameter UMAX must have PLANAR2R_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(PLANAR2R_NP)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: parameter P must have PLANAR2R_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_planar2r_ctc: parameter TS must have 1 elements");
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

static void mdlOutputs(SimStruct *S, int_T tid)
{
    planar2r_ctc_params parameters;
    real_T qd[PLANAR2R_NQ], dqd[PLANAR2R_NQ], q[PLANAR2R_NQ], dq[PLANAR2R_NQ], ddqd[PLANAR2R_NQ];
    int_T i;
    UNUSED_ARG(tid);
    for (i = 0; i < PLANAR2R_NQ; ++i) {
        parameters.kp[i] = prm(S, PRM_KP)[i];
        parameters.kd[i] = prm(S, PRM_KD)[i];
        parameters.u_max[i] = prm(S, PRM_UMAX)[i];
    }
    for (i = 0; i < PLANAR2R_NP; ++i) {
        parameters.p[i] = prm(S, PRM_P)[i];
    }
    read_input(S, 0, PLANAR2R_NQ, qd);
    read_input(S, 1, PLANAR2R_NQ, dqd);
    read_input(S, 2, PLANAR2R_NQ, q);
    read_input(S, 3, PLANAR2R_NQ, dq);
    read_input(S, 4, PLANAR2R_NQ, ddqd);
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)planar2r_ctc_joint_step(&parameters, qd, dqd, ddqd, q, dq,
                                        ssGetOutputPortRealSignal(S, 0));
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
