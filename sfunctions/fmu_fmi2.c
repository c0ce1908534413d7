/* fmu_fmi2.c: robogen's FMI 2.0 co-simulation wrapper of the harness.
 *
 * The FMU steps the very code of the harness: it includes harness.c as its
 * simulation core (-DHARNESS_LIBRARY: no main, no log) and calls the same
 * read_config(), setup_*() and the two halves of a major step
 * (step_outputs(), step_advance()). The scenario's harness configuration
 * sits in the FMU's resources folder (resources/harness.cfg, written by
 * generator/simulate/config.py) and is read at instantiation; the FMI
 * parameters (gains, step, perturbation amplitudes) are the configuration's
 * own numbers, so setting one before the end of initialisation is setting
 * that number of the configuration. The payload parameter (kg) changes the
 * plant's parameters of the last link before the blocks are set up, as the
 * scenario's payload perturbation at t = 0 does.
 *
 * Time: the FMU's state after initialisation and after every doStep is the
 * outputs of a base step, the row the harness logs at that instant. A doStep
 * of h (a whole number of base steps dt) advances the blocks one base step
 * at a time. The joint-torque inputs are held over the communication step
 * and added to the plant's disturbance input (the scenario's own friction
 * and torque events stay), as a harness torque event on [t, t + h).
 *
 * The variable table (value references, which field each one is, whether it
 * may be set and when) is generated from generator/export/fmu.py's registry
 * into FMU_VARIABLES (fmu_variables.h), the same registry that writes the
 * modelDescription.xml. Memory comes from the tool's allocateMemory and goes
 * back by freeMemory. An error of the core (its messages go to stderr) ends
 * the call by longjmp and the call returns fmi2Error; only one instance may
 * be inside a call at a time (the jump buffer is static).
 *
 * Build (generator/export/fmu.py): cc -std=c99 ... -shared -fPIC -DSL_LITE
 *   -DH_BINDING='"<robot>_harness.h"' -DFMU_VARIABLES='"fmu_variables.h"'
 *   sfunctions/fmu_fmi2.c generated/<robot>/[s]*.c -lm
 */
#define HARNESS_LIBRARY
#include "harness.c"

#include <ctype.h>
#include <setjmp.h>

#include "fmi2_lite.h"

/* the states of an instance (FMI 2.0 section 4.2.4) */
enum { FMU_INSTANTIATED, FMU_INITIALISING, FMU_STEPPING, FMU_TERMINATED, FMU_FAILED };

#define FMU_MAX_PATH 4096

typedef struct {
    simulation s; /* the blocks' parameters and ports point into it: it never moves */
    double tau_in[H_NQ];    /* the torque inputs (N m), held over a communication step */
    double tau_plant[H_NQ]; /* the plant's disturbance input: the core's disturbance + tau_in */
    double payload;         /* kg at the tool from t = 0 (fmu_apply_payload()) */
    long step;              /* the base step whose outputs the instance holds */
    int state;
    fmi2CallbackFunctions functions;
    char name[128];
    char config[FMU_MAX_PATH];
} fmu_instance;

#include FMU_VARIABLES

static jmp_buf *harness_jump;

static void harness_exit(int code)
{
    longjmp(*harness_jump, code == 0 ? 1 : code);
}

static void fmu_log(const fmu_instance *w, fmi2Status status, const char *message)
{
    if (w->functions.logger != NULL) {
        w->functions.logger(w->functions.componentEnvironment, w->name, status,
                            status == fmi2OK ? "logAll" : "logStatusError", "%s", message);
    }
}

/* the path of a file: URI resource location (file:///dir or file:/dir, %XX decoded) + "/" + name */
static int resource_path(const char *uri, const char *name, char *out, size_t size)
{
    size_t n = 0;
    const char *p;
    if (uri == NULL || strncmp(uri, "file:", 5) != 0) {
        return 0;
    }
    p = uri + 5;
    if (!strncmp(p, "///", 3)) {
        p += 2;
    } else if (!strncmp(p, "//localhost/", 12)) {
        p += 11;
    }
    for (; *p != '\0'; ++p) {
        char c = *p;
        if (c == '%' && isxdigit((unsigned char)p[1]) && isxdigit((unsigned char)p[2])) {
            const char hex[3] = {p[1], p[2], '\0'};
            c = (char)strtol(hex, NULL, 16);
            p += 2;
        }
        if (n + 1 >= size) {
            return 0;
        }
        out[n++] = c;
    }
    while (n > 0 && out[n - 1] == '/') {
        --n;
    }
    if (n + strlen(name) + 2 > size) {
        return 0;
    }
    out[n++] = '/';
    strcpy(out + n, name);
    return 1;
}

const char *fmi2GetTypesPlatform(void)
{
    return "default";
}

const char *fmi2GetVersion(void)
{
    return "2.0";
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[])
{
    (void)c;
    (void)on;
    (void)n;
    (void)categories;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instance_name, fmi2Type kind, fmi2String guid,
                              fmi2String resource_location, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean logging_on)
{
    fmu_instance *w;
    jmp_buf jump;
    (void)visible;
    (void)logging_on;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL) {
        return NULL;
    }
    if (kind != fmi2CoSimulation || guid == NULL || strcmp(guid, FMU_GUID) != 0) {
        if (functions->logger != NULL) {
            functions->logger(functions->componentEnvironment, instance_name, fmi2Error, "logStatusError",
                              "%s", "robogen FMU: co-simulation only, and the GUID must be the FMU's");
        }
        return NULL;
    }
    w = (fmu_instance *)functions->allocateMemory(1, sizeof(fmu_instance));
    if (w == NULL) {
        return NULL;
    }
    memset(w, 0, sizeof(*w));
    w->functions = *functions;
    strncpy(w->name, instance_name != NULL ? instance_name : "robogen", sizeof(w->name) - 1);
    if (!resource_path(resource_location, "harness.cfg", w->config, sizeof(w->config))) {
        fmu_log(w, fmi2Error, "robogen FMU: the resource location is not a file: URI");
        functions->freeMemory(w);
        return NULL;
    }
    harness_jump = &jump;
    if (setjmp(jump) != 0) {
        fmu_log(w, fmi2Error, "robogen FMU: the harness configuration in resources/ is bad (see stderr)");
        functions->freeMemory(w);
        return NULL;
    }
    read_config(w->config, &w->s.c);
    w->state = FMU_INSTANTIATED;
    return w;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu_instance *w = (fmu_instance *)c;
    if (w != NULL) {
        w->functions.freeMemory(w);
    }
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                               fmi2Real start_time, fmi2Boolean stop_time_defined, fmi2Real stop_time)
{
    fmu_instance *w = (fmu_instance *)c;
    (void)tolerance_defined;
    (void)tolerance;
    (void)stop_time_defined;
    (void)stop_time;
    if (w == NULL || w->state != FMU_INSTANTIATED) {
        return fmi2Error;
    }
    if (start_time != 0.0) {
        fmu_log(w, fmi2Error, "robogen FMU: the scenario starts at t = 0");
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu_instance *w = (fmu_instance *)c;
    if (w == NULL || w->state != FMU_INSTANTIATED) {
        return fmi2Error;
    }
    w->state = FMU_INITIALISING;
    return fmi2OK;
}

/* the blocks of the configuration (with the parameters as set) and the outputs of step 0 */
fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu_instance *w = (fmu_instance *)c;
    jmp_buf jump;
    simulation *s;
    if (w == NULL || w->state != FMU_INITIALISING) {
        return fmi2Error;
    }
    s = &w->s;
    harness_jump = &jump;
    if (setjmp(jump) != 0) {
        w->state = FMU_FAILED;
        fmu_log(w, fmi2Error, "robogen FMU: the blocks could not be set up (see stderr)");
        return fmi2Error;
    }
    if (!(s->c.dt > 0.0) || !(w->payload >= 0.0)) {
        fail(2, "dt must be positive and the payload not negative");
    }
    if (w->payload > 0.0) {
        fmu_apply_payload(s->c.plant_p, w->payload); /* the plant's only: the controller does not know it */
    }
    setup_drive(s);
    setup_plant(s);
    connect(&s->plant, 1, w->tau_plant); /* the core's disturbance plus the inputs */
    setup_trajectory(s);
    setup_controller(s);
    setup_estimator(s);
    setup_bounds(s);
    start_blocks(s);

    w->step = 0;
    if (step_outputs(s, 0) != 0) {
        w->state = FMU_FAILED;
        fmu_log(w, fmi2Error, "robogen FMU: the run stopped at t = 0 (see stderr)");
        return fmi2Error;
    }
    w->state = FMU_STEPPING;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu_instance *w = (fmu_instance *)c;
    if (w == NULL) {
        return fmi2Error;
    }
    w->state = FMU_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu_instance *w = (fmu_instance *)c;
    jmp_buf jump;
    fmi2CallbackFunctions functions;
    char name[sizeof w->name], config[FMU_MAX_PATH];
    if (w == NULL) {
        return fmi2Error;
    }
    functions = w->functions;
    memcpy(name, w->name, sizeof name);
    memcpy(config, w->config, sizeof config);
    memset(w, 0, sizeof(*w));
    w->functions = functions;
    memcpy(w->name, name, sizeof name);
    memcpy(w->config, config, sizeof config);
    harness_jump = &jump;
    if (setjmp(jump) != 0) {
        w->state = FMU_FAILED;
        return fmi2Error;
    }
    read_config(w->config, &w->s.c);
    w->state = FMU_INSTANTIATED;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[])
{
    fmu_instance *w = (fmu_instance *)c;
    size_t k;
    if (w == NULL || (n > 0 && (vr == NULL || value == NULL))) {
        return fmi2Error;
    }
    for (k = 0; k < n; ++k) {
        int access;
        const double *slot = fmu_slot(w, vr[k], &access);
        if (slot == NULL) {
            fmu_log(w, fmi2Error, "robogen FMU: fmi2GetReal of an unknown value reference");
            return fmi2Error;
        }
        value[k] = *slot;
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[])
{
    fmu_instance *w = (fmu_instance *)c;
    size_t k;
    if (w == NULL || (n > 0 && (vr == NULL || value == NULL)) || w->state == FMU_FAILED) {
        return fmi2Error;
    }
    for (k = 0; k < n; ++k) {
        int access;
        double *slot = fmu_slot(w, vr[k], &access);
        const int settable = access == FMU_INPUT || access == FMU_TUNABLE ||
                             (access == FMU_FIXED && w->state <= FMU_INITIALISING);
        if (slot == NULL || !settable) {
            fmu_log(w, fmi2Error, "robogen FMU: fmi2SetReal of an unknown, output or fixed variable");
            return fmi2Error;
        }
        if (!isfinite(value[k])) {
            fmu_log(w, fmi2Error, "robogen FMU: fmi2SetReal of a value that is not finite");
            return fmi2Error;
        }
        *slot = value[k];
    }
    return fmi2OK;
}

/* the FMU has Real variables only */
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[])
{
    (void)c;
    (void)vr;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

/* no state saving (canGetAndSetFMUstate false), no derivatives */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)c;
    (void)state;
    return fmi2Error;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    (void)c;
    (void)state;
    return fmi2Error;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)c;
    (void)state;
    return fmi2Error;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)c;
    (void)state;
    (void)size;
    return fmi2Error;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    (void)c;
    (void)state;
    (void)bytes;
    (void)size;
    return fmi2Error;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    (void)c;
    (void)bytes;
    (void)size;
    (void)state;
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknowns[], size_t n_unknowns,
                                        const fmi2ValueReference knowns[], size_t n_knowns, const fmi2Real seed[],
                                        fmi2Real sensitivity[])
{
    (void)c;
    (void)unknowns;
    (void)n_unknowns;
    (void)knowns;
    (void)n_knowns;
    (void)seed;
    (void)sensitivity;
    return fmi2Error;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)c;
    (void)vr;
    (void)order;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)c;
    (void)vr;
    (void)order;
    (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

/* h: a whole number of base steps; current_time: the instance's own time */
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current_time, fmi2Real h, fmi2Boolean no_set_prior_state)
{
    fmu_instance *w = (fmu_instance *)c;
    simulation *s;
    jmp_buf jump;
    double ratio;
    long n, k;
    int i;
    (void)no_set_prior_state;
    if (w == NULL || w->state != FMU_STEPPING) {
        return fmi2Error;
    }
    s = &w->s;
    ratio = h / s->c.dt;
    n = ratio >= 0.5 && ratio <= MAX_WHOLE ? (long)floor(ratio + 0.5) : 0;
    if (n < 1 || fabs(ratio - (double)n) > 1e-6 * ratio ||
        fabs(current_time - (double)w->step * s->c.dt) > 1e-6 * s->c.dt) {
        fmu_log(w, fmi2Error, "robogen FMU: a step must be a whole number of base steps dt from the FMU's time");
        return fmi2Error;
    }
    harness_jump = &jump;
    if (setjmp(jump) != 0) {
        w->state = FMU_FAILED;
        fmu_log(w, fmi2Error, "robogen FMU: a block failed (see stderr)");
        return fmi2Error;
    }
    for (k = 0; k < n; ++k) {
        int status;
        for (i = 0; i < H_NQ; ++i) {
            w->tau_plant[i] = s->disturbance[i] + w->tau_in[i];
        }
        status = step_advance(s, w->step);
        if (status == 0) {
            ++w->step;
            status = step_outputs(s, w->step);
        }
        if (status != 0) {
            w->state = FMU_FAILED;
            fmu_log(w, fmi2Error, status == 3 ? "robogen FMU: the simulation diverged (see stderr)"
                                              : "robogen FMU: the run stopped (tracking lost or a joint limit)");
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    (void)c;
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Status *value)
{
    (void)c;
    (void)kind;
    (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real *value)
{
    fmu_instance *w = (fmu_instance *)c;
    if (w == NULL || kind != fmi2LastSuccessfulTime || value == NULL) {
        return fmi2Discard;
    }
    *value = (double)w->step * w->s.c.dt;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Integer *value)
{
    (void)c;
    (void)kind;
    (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean *value)
{
    (void)c;
    (void)kind;
    (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind kind, fmi2String *value)
{
    (void)c;
    (void)kind;
    (void)value;
    return fmi2Discard;
}
