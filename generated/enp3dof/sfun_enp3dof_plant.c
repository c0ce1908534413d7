/* GENERATED FILE, DO NOT EDIT. Regenerate with `make regenerate`.
 * robot:     enp3dof: ENP 3-DOF PUMA-type arm (Oubbati thesis, Table 3.1, Tables 4.1-4.2)
 * source:    robots/enp3dof.yaml (sha256 e1eeddf26a971fcc42f56f39d86363fae114e2e6b1ebbd598564313a1451994f)
 * template:  templates/sfunction/plant.c.jinja
 * generator: generator 0.1.0 (sympy 1.14.0, jinja2 3.1.6)
 */
/*
 * S-function sfun_enp3dof_plant: the robot with its DC drives: continuous states q, dq and motor currents (I-75, III-35).
 *
 * Dialog parameters (in this order):
 *   0 P [ENP3DOF_NP]: plant parameters (may differ from the controller's model)
 *   1 MODE [1]: drive: 0 joint torque in, 1 current amplifier (current in, clipped at the limit), 2 voltage in (L di/dt = v - R i - Kb Gr dq)
 *   2 Q0 [ENP3DOF_NQ]: initial joint positions
 *   3 DQ0 [ENP3DOF_NQ]: initial joint velocities
 * Input ports:
 *   0 command [ENP3DOF_NQ]: torque (N m), current (A) or voltage (V) per MODE
 *   1 disturbance [ENP3DOF_NQ]: external joint torque (N m), added to the drive torque
 * Output ports:
 *   0 q [ENP3DOF_NQ]: joint positions
 *   1 dq [ENP3DOF_NQ]: joint velocities
 *   2 current [ENP3DOF_NQ]: motor currents (A): the state in MODE 2, the clipped command in MODE 1, torque / (Gr Kt) in MODE 0
 * Sample time: continuous (the solver's step).
 *
 * The algorithm lives in enp3dof_blocks.c / enp3dof_model.c; this file only
 * adapts it to the S-function interface. Build as a C-MEX S-function:
 *   mex sfun_enp3dof_plant.c enp3dof_blocks.c enp3dof_model.c
 * or for the robogen harness: cc -DSL_LITE -I../../sfunctions ...
 */
#define S_FUNCTION_NAME sfun_enp3dof_plant
#define S_FUNCTION_LEVEL 2

#ifdef SL_LITE
#include "simstruc_lite.h"
#else
#include "simstruc.h"
#endif
#include "enp3dof_blocks.h"

#define NUM_PARAMS 4
#define PRM_P 0
#define PRM_MODE 1
#define PRM_Q0 2
#define PRM_DQ0 3

#define RWORK_SIZE 1

static const real_T *prm(SimStruct *S, int_T index)
{
    return mxGetPr(ssGetSFcnParam(S, index));
}

static void mdlInitializeSizes(SimStruct *S)
{
    ssSetNumSFcnParams(S, NUM_PARAMS);
    if (ssGetNumSFcnParams(S) != ssGetSFcnParamsCount(S)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: expected 4 parameters (P, MODE, Q0, DQ0)");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_P)) != (size_t)(ENP3DOF_NP)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: parameter P must have ENP3DOF_NP elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_MODE)) != (size_t)(1)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: parameter MODE must have 1 elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_Q0)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: parameter Q0 must have ENP3DOF_NQ elements");
        return;
    }
    if (mxGetNumberOfElements(ssGetSFcnParam(S, PRM_DQ0)) != (size_t)(ENP3DOF_NQ)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: parameter DQ0 must have ENP3DOF_NQ elements");
        return;
    }
    ssSetNumContStates(S, 3*ENP3DOF_NQ);
    ssSetNumDiscStates(S, 0);
    if (!ssSetNumInputPorts(S, 2)) {
        return;
    }
    ssSetInputPortWidth(S, 0, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 0, 0);
    ssSetInputPortWidth(S, 1, ENP3DOF_NQ);
    ssSetInputPortDirectFeedThrough(S, 1, 0);
    if (!ssSetNumOutputPorts(S, 3)) {
        return;
    }
    ssSetOutputPortWidth(S, 0, ENP3DOF_NQ);
    ssSetOutputPortWidth(S, 1, ENP3DOF_NQ);
    ssSetOutputPortWidth(S, 2, ENP3DOF_NQ);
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
    ssSetSampleTime(S, 0, CONTINUOUS_SAMPLE_TIME);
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

/* columns of enp3dof_drive_constants (element [column * ENP3DOF_NQ + joint]) */
#define DRIVE_GR 0
#define DRIVE_KT 1
#define DRIVE_KB 2
#define DRIVE_R 3
#define DRIVE_L 4
#define DRIVE_I_MAX 5
#define DRIVE_COLUMNS 6

#define MDL_INITIALIZE_CONDITIONS
static void mdlInitializeConditions(SimStruct *S)
{
    real_T *x = ssGetContStates(S);
    const real_T *q0 = prm(S, PRM_Q0), *dq0 = prm(S, PRM_DQ0);
    int_T i;
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        x[i] = q0[i];
        x[ENP3DOF_NQ + i] = dq0[i];
        x[2 * ENP3DOF_NQ + i] = 0.0;
    }
}

#define MDL_START
static void mdlStart(SimStruct *S)
{
    const real_T mode = prm(S, PRM_MODE)[0];
    if (!(mode == 0.0 || mode == 1.0 || mode == 2.0)) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: MODE must be 0 (torque), 1 (current) or 2 (voltage)");
        return;
    }
    mdlInitializeConditions(S);
}

/* joint torque of the drives and, in voltage mode, the current derivatives */
static void drive_torque(SimStruct *S, const real_T *x, const real_T *command, real_T *tau,
                         real_T *current, real_T *di)
{
    real_T constants[ENP3DOF_NQ * DRIVE_COLUMNS];
    const int_T mode = (int_T)prm(S, PRM_MODE)[0];
    int_T i;
    enp3dof_drive_constants(prm(S, PRM_P), constants);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        const real_T gr = constants[DRIVE_GR * ENP3DOF_NQ + i], kt = constants[DRIVE_KT * ENP3DOF_NQ + i];
        const real_T kb = constants[DRIVE_KB * ENP3DOF_NQ + i], r = constants[DRIVE_R * ENP3DOF_NQ + i];
        const real_T l = constants[DRIVE_L * ENP3DOF_NQ + i], i_max = constants[DRIVE_I_MAX * ENP3DOF_NQ + i];
        di[i] = 0.0;
        if (mode == 0) {
            tau[i] = command[i];
            /* the equivalent motor current */
            current[i] = gr * kt > 0.0 ? command[i] / (gr * kt) : 0.0;
        } else if (mode == 1) {
            real_T amps = command[i];
            if (i_max > 0.0 && amps > i_max) {
                amps = i_max;
            } else if (i_max > 0.0 && amps < -i_max) {
                amps = -i_max;
            }
            current[i] = amps;
            tau[i] = gr * kt * amps;
        } else {
            current[i] = x[2 * ENP3DOF_NQ + i];
            tau[i] = gr * kt * current[i];
            di[i] = l > 0.0 ? (command[i] - r * current[i] - kb * gr * x[ENP3DOF_NQ + i]) / l : 0.0;
        }
    }
}

static void mdlOutputs(SimStruct *S, int_T tid)
{
    const real_T *x = ssGetContStates(S);
    real_T *q = ssGetOutputPortRealSignal(S, 0), *dq = ssGetOutputPortRealSignal(S, 1);
    real_T *current = ssGetOutputPortRealSignal(S, 2);
    real_T command[ENP3DOF_NQ], tau[ENP3DOF_NQ], di[ENP3DOF_NQ];
    int_T i;
    UNUSED_ARG(tid);
    read_input(S, 0, ENP3DOF_NQ, command);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        q[i] = x[i];
        dq[i] = x[ENP3DOF_NQ + i];
    }
    drive_torque(S, x, command, tau, current, di);
}

#define MDL_DERIVATIVES
static void mdlDerivatives(SimStruct *S)
{
    const real_T *x = ssGetContStates(S);
    real_T *dx = ssGetdX(S);
    real_T command[ENP3DOF_NQ], disturbance[ENP3DOF_NQ], tau[ENP3DOF_NQ], current[ENP3DOF_NQ],
           di[ENP3DOF_NQ], ddq[ENP3DOF_NQ];
    int_T i, status;
    read_input(S, 0, ENP3DOF_NQ, command);
    read_input(S, 1, ENP3DOF_NQ, disturbance);
    drive_torque(S, x, command, tau, current, di);
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        tau[i] += disturbance[i];
    }
    status = enp3dof_forward_dynamics(x, x + ENP3DOF_NQ, tau, prm(S, PRM_P), ddq);
    if (status == ENP3DOF_BAD_INPUT) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: the state or the torque is not finite (the simulation diverged)");
        return;
    }
    if (status == ENP3DOF_NOT_FINITE) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: the accelerations overflowed (the simulation diverged)");
        return;
    }
    if (status != ENP3DOF_OK) {
        ssSetErrorStatus(S, "sfun_enp3dof_plant: the mass matrix is not positive definite");
        return;
    }
    for (i = 0; i < ENP3DOF_NQ; ++i) {
        dx[i] = x[ENP3DOF_NQ + i];
        dx[ENP3DOF_NQ + i] = ddq[i];
        dx[2 * ENP3DOF_NQ + i] = di[i];
    }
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
