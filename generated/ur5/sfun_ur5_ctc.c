/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/sfunction/ctc.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_ur5_ctc: computed torque in joint space (I-80, I-81).
 *
 * Dialog parameters (in this order):
 *   0 KP [UR5_NQ]: servo stiffness (1/s^2)
 *   1 KD [UR5_NQ]: servo damping (1/s)
 *   2 UMAX [UR5_NQ]: output limits (<= 0: none)
 *   3 P [UR5_NP]: the controller's model parameters
 *   4 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [UR5_NQ]: desired joint positions (rad or m)
 *   1 dqd [UR5_NQ]: desired joint velocities
 *   2 q [UR5_NQ]: measured joint positions
 *   3 dq [UR5_NQ]: measured joint velocities
 *   4 ddqd [UR5_NQ]: desired joint accelerations
 * Output ports:
 *   0 u [UR5_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in ur5_blocks.c / ur5_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_ur5_ctc.c ur5_blocks.c ur5_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_ur5_ctc
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "ur5_blocks.h"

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
        ssSetErrorStatus(S, "sfun_ur5_ctc: expected 5 parameters (KP, KD, UMAX, P, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(UR5_NQ)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc: parameter KP must have UR5_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(UR5_NQ)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc: parameter KD must have UR5_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(UR5_NQ)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc: parameter UMAX must have UR5_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(UR5_NP)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc: parameter P must have UR5_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 5)) {
        return;
    }
    ssSetInputPortWidth(S, 0, UR5_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, UR5_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, UR5_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    ssSetInputPortWidth(S, 3, UR5_NQ);
    ssSetInputPortDirectFeedThrough(S, 3, 1);
    ssSetInputPortWidth(S, 4, UR5_NQ);
    ssSetInputPortDirectFeedThrough(S, 4, 1);
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, UR5_NQ);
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
    ur5_ctc_params parameters;
    real_T qd[UR5_NQ], dqd[UR5_NQ], q[UR5_NQ], dq[UR5_NQ], ddqd[UR5_NQ];
    int_T i;
    UNUSED_ARG(tid);
    for (i = 0; i < UR5_NQ; ++i) {
        parameters.kp[i] = prm(S, PRM_KP)[i];
        parameters.kd[i] = prm(S, PRM_KD)[i];
        parameters.u_max[i] = prm(S, PRM_UMAX)[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        parameters.p[i] = prm(S, PRM_P)[i];
    }
    read_input(S, 0, UR5_NQ, qd);
    read_input(S, 1, UR5_NQ, dqd);
    read_input(S, 2, UR5_NQ, q);
    read_input(S, 3, UR5_NQ, dq);
    read_input(S, 4, UR5_NQ, ddqd);
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)ur5_ctc_joint_step(&parameters, qd, dqd, ddqd, q, dq,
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
