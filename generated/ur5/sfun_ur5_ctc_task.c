/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     ur5: ur5 (imported from ur5_robot.urdf)
 * source:    robots/ur5.yaml (sha256 f3ce07cd4b3f9b6b24837ea74a2ae69ed417b4ee5ad4304fdc1af01bef7e8931)
 * template:  templates/sfunction/ctc_task.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_ur5_ctc_task: computed torque in task space (I-83..I-86), damped inverse near singular configurations.
 *
 * Dialog parameters (in this order):
 *   0 KP [UR5_NTP]: servo stiffness per task row (1/s^2)
 *   1 KD [UR5_NTP]: servo damping per task row (1/s)
 *   2 UMAX [UR5_NQ]: output limits (<= 0: none)
 *   3 P [UR5_NP]: the controller's model parameters
 *   4 W0 [1]: manipulability below which the inverse is damped
 *   5 LAMBDA_MAX [1]: largest damping factor
 *   6 KD_NULL [1]: null-space joint damping (redundant arms), 1/s
 *   7 TS [1]: sample time (s)
 * Input ports:
 *   0 rd [3]: desired tool position (m)
 *   1 drd [3]: desired tool velocity
 *   2 ddrd [3]: desired tool acceleration
 *   3 q [UR5_NQ]: measured joint positions
 *   4 dq [UR5_NQ]: measured joint velocities
 * Output ports:
 *   0 u [UR5_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated, 17 damped near a singular configuration
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in ur5_blocks.c / ur5_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_ur5_ctc_task.c ur5_blocks.c ur5_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_ur5_ctc_task
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "ur5_blocks.h"

#define NUM_PARAMS 8
#define PRM_KP 0
#define PRM_KD 1
#define PRM_UMAX 2
#define PRM_P 3
#define PRM_W0 4
#define PRM_LAMBDA_MAX 5
#define PRM_KD_NULL 6
#define PRM_TS 7

#define RWORK_SIZE 1

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: expected 8 parameters (KP, KD, UMAX, P, W0, LAMBDA_MAX, KD_NULL, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(UR5_NTP)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter KP must have UR5_NTP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(UR5_NTP)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter KD must have UR5_NTP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(UR5_NQ)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter UMAX must have UR5_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(UR5_NP)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter P must have UR5_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_W0)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter W0 must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_LAMBDA_MAX)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter LAMBDA_MAX must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD_NULL)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter KD_NULL must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_ur5_ctc_task: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 5)) {
        return;
    }
    ssSetInputPortWidth(S, 0, 3);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, 3);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, 3);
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
    ur5_ctc_task_params parameters;
    real_T rd[3], drd[3], ddrd[3], q[UR5_NQ], dq[UR5_NQ];
    int_T i;
    UNUSED_ARG(tid);
    for (i = 0; i < UR5_NTP; ++i) {
        parameters.kp[i] = prm(S, PRM_KP)[i];
        parameters.kd[i] = prm(S, PRM_KD)[i];
    }
    for (i = 0; i < UR5_NQ; ++i) {
        parameters.u_max[i] = prm(S, PRM_UMAX)[i];
    }
    for (i = 0; i < UR5_NP; ++i) {
        parameters.p[i] = prm(S, PRM_P)[i];
    }
    parameters.w0 = prm(S, PRM_W0)[0];
    parameters.lambda_max = prm(S, PRM_LAMBDA_MAX)[0];
    parameters.kd_null = prm(S, PRM_KD_NULL)[0];
    read_input(S, 0, 3, rd);
    read_input(S, 1, 3, drd);
    read_input(S, 2, 3, ddrd);
    read_input(S, 3, UR5_NQ, q);
    read_input(S, 4, UR5_NQ, dq);
    ssGetOutputPortRealSignal(S, 1)[0] =
        (real_T)ur5_ctc_task_step(&parameters, rd, drd, ddrd, q, dq,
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
