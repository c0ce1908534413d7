/* simstruc_lite.h: the subset of Simulink's SimStruct API that robogen's
 * generated S-functions use, so that the very same sfun_*.c files build in
 * our fixed-step harness (compile with -DSL_LITE) and, unchanged, as C-MEX
 * S-functions in Simulink (compile with mex: MATLAB_MEX_FILE is defined and
 * the real simstruc.h is used).
 *
 * Hand-written, C99, no allocation: a SimStruct owns fixed-size buffers.
 * Storage of every signal is a contiguous real_T vector per port.
 */
#ifndef SIMSTRUC_LITE_H
#define SIMSTRUC_LITE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef double real_T;
typedef int int_T;
typedef unsigned int uint_T;
typedef unsigned char boolean_T;
typedef const real_T *const *InputRealPtrsType;

#define SL_MAX_PORTS 8
#define SL_MAX_WIDTH 32
#define SL_MAX_PARAMS 16
#define SL_MAX_STATES 64
#define SL_MAX_RWORK 4096
#define SL_MAX_IWORK 64
#define SL_MAX_SAMPLE_TIMES 2

/* Dialog parameters: a real vector (the only kind our blocks take). */
typedef struct mxArray_tag {
    const real_T *pr;
    size_t n;
} mxArray;
#define mxGetPr(a) ((real_T *)(a)->pr)
#define mxGetNumberOfElements(a) ((a)->n)
#define mxIsDouble(a) ((void)(a), 1)

typedef struct SimStruct_tag {
    const char *name;
    const char *error;
    int_T expected_params;
    int_T num_params;
    const mxArray *params[SL_MAX_PARAMS];
    int_T num_cont;
    int_T num_disc;
    real_T x[SL_MAX_STATES];
    real_T dx[SL_MAX_STATES];
    int_T num_in;
    int_T in_width[SL_MAX_PORTS];
    int_T in_feedthrough[SL_MAX_PORTS];
    const real_T *in_ptrs[SL_MAX_PORTS][SL_MAX_WIDTH];
    int_T num_out;
    int_T out_width[SL_MAX_PORTS];
    real_T out[SL_MAX_PORTS][SL_MAX_WIDTH];
    int_T num_sample_times;
    real_T period[SL_MAX_SAMPLE_TIMES];
    real_T offset[SL_MAX_SAMPLE_TIMES];
    int_T hit[SL_MAX_SAMPLE_TIMES];
    int_T num_rwork;
    int_T num_iwork;
    real_T rwork[SL_MAX_RWORK];
    int_T iwork[SL_MAX_IWORK];
    real_T t;
} SimStruct;

static inline int_T sl_set_count(int_T *field, int_T value, int_T limit)
{
    if (value < 0 || value > limit) {
        return 0;
    }
    *field = value;
    return 1;
}

#define CONTINUOUS_SAMPLE_TIME 0.0
#define INHERITED_SAMPLE_TIME (-1.0)
#define SS_OPTION_EXCEPTION_FREE_CODE 0
#define SS_OPTION_WORKS_WITH_CODE_REUSE 0
#define UNUSED_ARG(x) ((void)(x))

#define ssSetNumSFcnParams(S, n) ((S)->expected_params = (n))
#define ssGetNumSFcnParams(S) ((S)->expected_params)
#define ssGetSFcnParamsCount(S) ((S)->num_params)
#define ssGetSFcnParam(S, i) ((S)->params[(i)])
#define ssSetNumContStates(S, n) sl_set_count(&(S)->num_cont, (n), SL_MAX_STATES)
#define ssSetNumDiscStates(S, n) sl_set_count(&(S)->num_disc, (n), 0)
#define ssGetNumContStates(S) ((S)->num_cont)
#define ssSetNumInputPorts(S, n) sl_set_count(&(S)->num_in, (n), SL_MAX_PORTS)
#define ssSetNumOutputPorts(S, n) sl_set_count(&(S)->num_out, (n), SL_MAX_PORTS)
#define ssSetInputPortWidth(S, i, w) sl_set_count(&(S)->in_width[(i)], (w), SL_MAX_WIDTH)
#define ssSetOutputPortWidth(S, i, w) sl_set_count(&(S)->out_width[(i)], (w), SL_MAX_WIDTH)
#define ssGetInputPortWidth(S, i) ((S)->in_width[(i)])
#define ssGetOutputPortWidth(S, i) ((S)->out_width[(i)])
#define ssSetInputPortDirectFeedThrough(S, i, f) ((S)->in_feedthrough[(i)] = (f))
#define ssSetInputPortRequiredContiguous(S, i, f) ((void)(S), (void)(i), (void)(f))
#define ssSetNumSampleTimes(S, n) sl_set_count(&(S)->num_sample_times, (n), SL_MAX_SAMPLE_TIMES)
#define ssSetSampleTime(S, i, v) ((S)->period[(i)] = (v))
#define ssSetOffsetTime(S, i, v) ((S)->offset[(i)] = (v))
#define ssGetSampleTime(S, i) ((S)->period[(i)])
#define ssSetNumRWork(S, n) sl_set_count(&(S)->num_rwork, (n), SL_MAX_RWORK)
#define ssSetNumIWork(S, n) sl_set_count(&(S)->num_iwork, (n), SL_MAX_IWORK)
#define ssSetNumPWork(S, n) ((void)(S), (void)(n))
#define ssSetNumModes(S, n) ((void)(S), (void)(n))
#define ssSetNumNonsampledZCs(S, n) ((void)(S), (void)(n))
#define ssSetOptions(S, o) ((void)(S), (void)(o))
#define ssGetInputPortRealSignalPtrs(S, i) ((InputRealPtrsType)(S)->in_ptrs[(i)])
#define ssGetOutputPortRealSignal(S, i) ((S)->out[(i)])
#define ssGetContStates(S) ((S)->x)
#define ssGetdX(S) ((S)->dx)
#define ssGetRWork(S) ((S)->rwork)
#define ssGetIWork(S) ((S)->iwork)
#define ssGetT(S) ((S)->t)
#define ssSetErrorStatus(S, msg) ((S)->error = (msg))
#define ssGetErrorStatus(S) ((S)->error)
#define ssIsSampleHit(S, i, tid) ((void)(tid), (S)->hit[(i)])
#define ssGetPath(S) ((S)->name)

/* The methods of one S-function, collected by sl_register.h. */
typedef struct sl_methods_tag {
    const char *name;
    void (*initialize_sizes)(SimStruct *S);
    void (*initialize_sample_times)(SimStruct *S);
    void (*start)(SimStruct *S);
    void (*outputs)(SimStruct *S, int_T tid);
    void (*update)(SimStruct *S, int_T tid);
    void (*derivatives)(SimStruct *S);
    void (*terminate)(SimStruct *S);
} sl_methods;

#ifdef __cplusplus
}
#endif

#endif /* SIMSTRUC_LITE_H */
