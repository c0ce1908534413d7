/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     puma560: Unimation PUMA 560 (Armstrong, Khatib, Burdick 1986)
 * source:    robots/puma560.yaml (sha256 c3b70399de20b6d07792fbf305f6ffe044e166212c0327a54698d473154ab7a0)
 * template:  templates/sfunction/traj_via.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_puma560_traj_via: joint-space trajectory through via points: quintic segments, continuous up to acceleration.
 *
 * Dialog parameters (in this order):
 *   0 COUNT [1]: number of via points (2..16)
 *   1 TIMES [16]: times of the via points (s, increasing; the first COUNT are used)
 *   2 POINTS [16*PUMA560_NQ]: joint positions of the via points, point after point
 *   3 P [PUMA560_NP]: model parameters (for the task-space outputs)
 *   4 TS [1]: sample time (s)
 * Input ports:
 *   0 trigger [1]: a rising edge (crossing 0.5) restarts the motion from the current point
 *   1 duration [1]: duration of the restarted motion (s); <= 0: the TF parameter
 * Output ports:
 *   0 qd [PUMA560_NQ]: desired joint positions
 *   1 dqd [PUMA560_NQ]: desired joint velocities
 *   2 ddqd [PUMA560_NQ]: desired joint accelerations
 *   3 rd [3]: desired tool position (m)
 *   4 status [1]: 0 ok, 2 unreachable, 17 damped near a singularity, 18 bad timing
 *   5 drd [3]: desired tool velocity (m/s)
 *   6 ddrd [3]: desired tool acceleration (m/s^2)
 * Sample time: discrete, parameter(s) TS.
 *
 * The algorithm lives in puma560_blocks.c / puma560_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_puma560_traj_via.c puma560_blocks.c puma560_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_puma560_traj_via
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "puma560_blocks.h"

#define NUM_PARAMS 5
#define PRM_COUNT 0
#define PRM_TIMES 1
#define PRM_POINTS 2
#define PRM_P 3
#define PRM_TS 4

typedef struct {
    puma560_via_traj traj;
    real_T trigger_previous;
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
        ssSetErrorStatus(S, "sfun_puma560_traj_via: expected 5 parameters (COUNT, TIMES, POINTS, P, TS)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_COUNT)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: parameter COUNT must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TIMES)) != (size_t)(16)) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: parameter TIMES must have 16 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_POINTS)) != (size_t)(16*PUMA560_NQ)) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: parameter POINTS must have 16*PUMA560_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(PUMA560_NP)) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: parameter P must have PUMA560_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_TS)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: parameter TS must have 1 elements");
        return;
    }
    ssSetNumContStates(S, 0);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 2)) {
        return;
    }
    ssSetInputPortWidth(S, 0, 1);
    ssSetInputPortDirectFeedThrough(S, 0, 1);
    ssSetInputPortWidth(S, 1, 1);
    ssSetInputPortDirectFeedThrough(S, 1, 1);
    if (!ssSetNumOutputPorts(S, 7)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, PUMA560_NQ);
    ssSetOutputPortWidth(S, 1, PUMA560_NQ);
    ssSetOutputPortWidth(S, 2, PUMA560_NQ);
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

/* COUNT as a whole number of points, or 0 when it is not one in 2..MAX_VIA
 * (checked before the cast, which would be undefined out of int's range) */
static int via_count(SimStruct *S)
{
    const real_T count = prm(S, PRM_COUNT)[0];
    const int whole = (count >= 2.0 && count <= (real_T)PUMA560_MAX_VIA) ? (int)count : 0;
    return (real_T)whole == count ? whole : 0;
}

static void start_motion(SimStruct *S, block_state *st, real_T t0)
{
    st->status = (real_T)puma560_via_traj_start(&st->traj, t0, via_count(S), prm(S, PRM_TIMES),
                                                prm(S, PRM_POINTS));
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    block_state *st = state_of(S, 0);
    if (via_count(S) == 0) {
        ssSetErrorStatus(S, "sfun_puma560_traj_via: COUNT must be a whole number of via points from 2 to PUMA560_MAX_VIA");
        return;
    }
    st->trigger_previous = 0.0;
    start_motion(S, st, ssGetT(S));
    *state_of(S, 1) = *st;
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    block_state *st = state_of(S, 1);
    real_T trigger, duration;
    real_T *qd = ssGetOutputPortRealSignal(S, 0), *dqd = ssGetOutputPortRealSignal(S, 1);
    real_T *ddqd = ssGetOutputPortRealSignal(S, 2);
    int_T i;
    UNUSED_ARG(tid);
    *st = *state_of(S, 0);
    read_input(S, 0, 1, &trigger);
    read_input(S, 1, 1, &duration);
    if (trigger > 0.5 && st->trigger_previous <= 0.5) {
        start_motion(S, st, ssGetT(S));  /* replay the via points from now */
    }
    st->trigger_previous = trigger;
    if (st->status != (real_T)PUMA560_OK) {
        for (i = 0; i < PUMA560_NQ; ++i) {
            qd[i] = prm(S, PRM_POINTS)[i];
            dqd[i] = ddqd[i] = 0.0;
        }
    } else {
        puma560_via_traj_eval(&st->traj, ssGetT(S), qd, dqd, ddqd);
    }
    {
        real_T jac[6 * PUMA560_NQ], jdot[6];
        real_T *rd = ssGetOutputPortRealSignal(S, 3);
        real_T *drd = ssGetOutputPortRealSignal(S, 5), *ddrd = ssGetOutputPortRealSignal(S, 6);
        int_T r, k;
        puma560_position(qd, prm(S, PRM_P), rd);
        puma560_jacobian(qd, prm(S, PRM_P), jac);
        puma560_jacobian_dot_dq(qd, dqd, prm(S, PRM_P), jdot);
        for (r = 0; r < 3; ++r) {
            drd[r] = 0.0;
            ddrd[r] = jdot[r];
            for (k = 0; k < PUMA560_NQ; ++k) {
                drd[r] += jac[r + 6 * k] * dqd[k];
                ddrd[r] += jac[r + 6 * k] * ddqd[k];
            }
        }
    }

    ssGetOutputPortRealSignal(S, 4)[0] = st->status;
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
