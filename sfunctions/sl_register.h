/* sl_register.h: included at the end of an S-function compiled for the
 * robogen harness (-DSL_LITE), in place of Simulink's simulink.c. It exports
 * the block's static mdl* methods as `<S_FUNCTION_NAME>_methods`. */
#ifndef S_FUNCTION_NAME
#error "define S_FUNCTION_NAME before including sl_register.h"
#endif

#define SL_PASTE2(a, b) a##b
#define SL_PASTE(a, b) SL_PASTE2(a, b)
#define SL_TEXT2(a) #a
#define SL_TEXT(a) SL_TEXT2(a)

#ifdef MDL_START
#define SL_FN_START mdlStart
#else
#define SL_FN_START 0
#endif
#ifdef MDL_UPDATE
#define SL_FN_UPDATE mdlUpdate
#else
#define SL_FN_UPDATE 0
#endif
#ifdef MDL_DERIVATIVES
#define SL_FN_DERIVATIVES mdlDerivatives
#else
#define SL_FN_DERIVATIVES 0
#endif

extern const sl_methods SL_PASTE(S_FUNCTION_NAME, _methods);
const sl_methods SL_PASTE(S_FUNCTION_NAME, _methods) = {
    SL_TEXT(S_FUNCTION_NAME),
    mdlInitializeSizes,
    mdlInitializeSampleTimes,
    SL_FN_START,
    mdlOutputs,
    SL_FN_UPDATE,
    SL_FN_DERIVATIVES,
    mdlTerminate,
};
