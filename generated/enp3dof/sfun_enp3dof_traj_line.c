/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/sfunction/traj_line.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_enp3dof_traj_line: imposed straight-line trajectory (IV.4 b): IK at every sample, dq = J^-1 dr, ddq = J^-1 (ddr - dJ dq).
 *
 * Dialog parameters (in this order):
 *   0 START [3]: initial tool position (m)
 *   1 GOAL [3]: first goal (m)
 *   2 TF [1]: motion duration (s)
 *   3 DELTA [1]: blend half-period (s), 4 DELTA <= TF (I.4.1)
 *   4 Q_START [ENP3DOF_NQ]: configuration at START (selects the branch)
 *   5 P [ENP3DOF_NP]: model parameters for the IK
 *   6 TS [1]: sample time (s)
 * Input ports:
 *   0 trigger [1]: a rising edge (crossing 0.5) starts a new motion from the current desired point
 *   1 goal [3]: goal of the next motion (m)
 *   2 duration [1]: duration of the next motion (s); <= 0: the TF parameter
 * Output ports:
 *   0 qd [ENP3DOF_NQ]: desired joint positions
 *   1 dqd [ENP3DOF_NQ]: desired joint velocities
 *   2 ddqd [ENP3DOF_NQ]: desired joint accelerations
 *   3 rd [3]: desired tool position (m)
 *   4 status [1]: 0 ok, 2 unreachable, 17 damped near a singularity, 18 bad timing
 *   5 drd [3]: desired tool velocity (m/s)
 *   6 ddrd [3]: desired tool acceleration (m/s^2)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in enp3dof_blocks.c / enp3dof_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_enp3dof_traj_line.c enp3dof_blocks.c enp3dof_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_enp3dof_traj_line
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "enp3dof_blocks.h"

#define NUM_PARAMS 7
#define PRM_START 0
#define PRM_GOAL 1
#define PRM_TF 2
#define PRM_DELTA 3
#define PRM_Q_START 4
#define PRM_P 5
#define PRM_TS 6

typedef struct {
    enp3dof_task_traj traj;
    real_T trigger_previous;
    real_T current_goal[3];
    real_T rd[3];
    real_T status;
} block_state;
#define STATE_DOUBLES ((int_T)((sizeof(block_state) + sizeof(real_T) - 1) / sizeof(real_T)))
#define RWORK_SIZE (2 * STATE_DOUBLES)

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: expected 7 parameters (START, GOAL, TF, DELTA, Q_START, P, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_START)) != (size_t)(3)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter START must have 3 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_GOAL)) != (size_t)(3)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter GOAL must have 3 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TF)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter TF must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_DELTA)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter DELTA must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_Q_START)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter Q_START must have ENP3DOF_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(ENP3DOF_NP)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter P must have ENP3DOF_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_traj_line: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 3)) {
        return;
    }
    ssSetInputPortWidth(S, 0, 1);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, 3);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    ssSetInputPortWidth(S, 2, 1);
    ssSetInputPortDirectFeedThrough(S, 2, 1);
    if (!ssSetNumOutputPorts(S, 7)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, ENP3DOF_NQ);
    ssSetOutputPortWidth(S, 1, ENP3DOF_NQ);
    ssSetOutputPortWidth(S, 2, ENP3DOF_NQ);
    ssSetOutputPortWidth(S, 3, 3);
    ssSetOutputPortWidth(S, 4, 1);
    ssSetOutputPortWidth(S, 5, 3);
    ssSetOutputPortWidth(S, 6, 3);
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

/* which 0: the committed state, 1: the one mdlOutputs computes for mdlUpdate */
static block_state *state_of(SimStruct *S, int_T which)
{
    return (block_state *)(void *)(ssGetRWork(S) + which * STATE_DOUBLES);
}

static int_T start_motion(SimStruct *S, block_state *st, real_T t, const real_T *from,
                          const real_T *to, real_T tf, int_T first)
{
    real_T q_start[ENP3DOF_NQ];
    int_T i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        q_start[i] = first ? prm(S, PRM_Q_START)[i] : st->traj.q_prev[i];
    }
    return enp3dof_line_traj_start(&st->traj, t, from, to, tf, prm(S, PRM_DELTA)[0], q_start,
                                   prm(S, PRM_P));
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    block_state *st = state_of(S, 0);
    int_T i;
    st->trigger_previous = 0.0;
    for (i = 0; i < 3; ++i) {
        st->current_goal[i] = prm(S, PRM_GOAL)[i];
        st->rd[i] = prm(S, PRM_START)[i];
    }
    st->status = (real_T)start_motion(S, st, ssGetT(S), prm(S, PRM_START), prm(S, PRM_GOAL),
                                      prm(S, PRM_TF)[0], 1);
    *state_of(S, 1) = *st;
}

static void evaluate(SimStruct *S, block_state *st, real_T t)
{
    real_T *drd = ssGetOutputPortRealSignal(S, 5), *ddrd = ssGetOutputPortRealSignal(S, 6);
    real_T *rd = ssGetOutputPortRealSignal(S, 3);
    int_T i, status;
    status = enp3dof_task_traj_step(&st->traj, t, ssGetOutputPortRealSignal(S, 0), ssGetOutputPortRealSignal(S, 1),
                                   ssGetOutputPortRealSignal(S, 2), rd, drd, ddrd);
    for (i = 0; i < 3; ++i) {
        st->rd[i] = rd[i];
    }
    st->status = (real_T)status;
    ssGetOutputPortRealSignal(S, 4)[0] = st->status;
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    block_state *st = state_of(S, 1);
    real_T trigger, duration, goal[3];
    UNUSED_ARG(tid);
    *st = *state_of(S, 0);
    read_input(S, 0, 1, &trigger);
    read_input(S, 1, 3, goal);
    read_input(S, 2, 1, &duration);
    if (trigger > 0.5 && st->trigger_previous <= 0.5) {
        real_T from[3];
        int_T i;
        for (i = 0; i < 3; ++i) {
            from[i] = st->rd[i];
            st->current_goal[i] = goal[i];
        }
        st->status = (real_T)start_motion(S, st, ssGetT(S), from, goal,
                                          duration > 0.0 ? duration : prm(S, PRM_TF)[0], 0);
    }
    st->trigger_previous = trigger;
    evaluate(S, st, ssGetT(S));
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
