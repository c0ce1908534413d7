/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/sfunction/pd.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_enp3dof_pd: PD controller (I-76, IV.4) with optional derivative filter (IV.8).
 *
 * Dialog parameters (in this order):
 *   0 KP [ENP3DOF_NQ]: proportional gains
 *   1 KD [ENP3DOF_NQ]: derivative gains
 *   2 UMAX [ENP3DOF_NQ]: output limits (<= 0: none)
 *   3 PREDICTIVE [1]: 1: Kd (dqd - dq), 0: -Kd dq
 *   4 FILTER_A [1]: derivative low-pass a/(s+a), rad/s (0: none)
 *   5 TS [1]: sample time (s)
 * Input ports:
 *   0 qd [ENP3DOF_NQ]: desired joint positions (rad or m)
 *   1 dqd [ENP3DOF_NQ]: desired joint velocities
 *   2 q [ENP3DOF_NQ]: measured joint positions
 *   3 dq [ENP3DOF_NQ]: measured joint velocities
 * Output ports:
 *   0 u [ENP3DOF_NQ]: joint torque command (N m or N)
 *   1 status [1]: 0 ok, 16 saturated (see ROBOT_blocks.h)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in enp3dof_blocks.c / enp3dof_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_enp3dof_pd.c enp3dof_blocks.c enp3dof_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_enp3dof_pd
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "enp3dof_blocks.h"

#define NUM_PARAMS 6
#define PRM_KP 0
#define PRM_KD 1
#define PRM_UMAX 2
#define PRM_PREDICTIVE 3
#define PRM_FILTER_A 4
#define PRM_TS 5

#define STATE_DOUBLES ((int_T)((sizeof(enp3dof_pd_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: expected 6 parameters (KP, KD, UMAX, PREDICTIVE, FILTER_A, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KP)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter KP must have ENP3DOF_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_KD)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter KD must have ENP3DOF_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_UMAX)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter UMAX must have ENP3DOF_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_PREDICTIVE)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter PREDICTIVE must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_FILTER_A)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter FILTER_A must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_pd: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 4)) {
        return;
    }
    ssSetInputPortWidth(S, 0, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    ssSetInputPortWidth(S, 3, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 3, 1);
    if (!ssSetNumOutputPorts(S, 2)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, ENP3DOF_NQ);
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

static enp3dof_pd_state *state_of(SimStruct *S, int_T which)
{
    return (enp3dof_pd_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    enp3dof_pd_reset(state_of(S, 0));
    enp3dof_pd_reset(state_of(S, 1));
}

static void read_parameters(SimStruct *S, enp3dof_pd_params *out)
{
    int_T i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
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
    enp3dof_pd_params parameters;
    enp3dof_pd_state *pending = state_of(S, 1);
    real_T *u = ssGetOutputPortRealSignal(S, 0);
    real_T qd[ENP3DOF_NQ], dqd[ENP3DOF_NQ], q[ENP3DOF_NQ], dq[ENP3DOF_NQ];
    UNUSED_ARG(tid);
    read_parameters(S, &parameters);
    read_input(S, 0, ENP3DOF_NQ, qd);
    read_input(S, 1, ENP3DOF_NQ, dqd);
    read_input(S, 2, ENP3DOF_NQ, q);
    read_input(S, 3, ENP3DOF_NQ, dq);
    *pending = *state_of(S, 0);
    ssGetOutputPortRealSignal(S, 1)[0] = (real_T)enp3dof_pd_step(&parameters, pending, qd, dqd, q,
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
