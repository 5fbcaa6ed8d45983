/* A hostile FMI 2.0 Co-Simulation master for gearfmu (issue 6).
 *
 *   hostile_master LIB GUID lifecycle      every API function in an ordinary lifecycle
 *   hostile_master LIB GUID abuse          NULLs, wrong states, bad values, huge nvr,
 *                                          corrupted and forged serialized states
 *   hostile_master LIB GUID cycles N       N x (dlopen, instantiate, step, free, dlclose);
 *                                          prints the resident set size after 10% and at the end
 *   hostile_master LIB GUID me             Model Exchange: every ME function in a lifecycle
 *                                          (event iteration, Euler steps, directional
 *                                          derivatives, FMU states) and abused (NULLs, huge
 *                                          and wrong nx/ni, wrong states, NaN states and times,
 *                                          CS functions on it, ME functions on a CS instance,
 *                                          an ME state restored into a CS instance); needs
 *                                          --nx N --nz N (the modelDescription's counts)
 *   options (after the mode): --in VR=VALUE (repeatable) the inputs set in the lifecycle,
 *   --out VR a Real output (defaults: inputs 0 = 1 and 1 = -1, output 2, as GearStage),
 *   --real VR=VALUE, --int VR=VALUE, --bool VR=0|1 (repeatable) parameters set in
 *   initialization mode of the lifecycle (a model option the run goes through)
 *
 * Run under valgrind memcheck by scripts/memcheck (and a short version by the test suite).
 * Exit status 0 when every call returned a valid status and the checks held. */
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef int fmi2Status;
enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };

typedef struct {
    void (*logger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static int failures = 0;
static int quiet_log = 1;
#define CHECK(cond, ...)                                                        \
    do {                                                                        \
        if (!(cond)) {                                                          \
            failures++;                                                         \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                \
            fprintf(stderr, __VA_ARGS__);                                       \
            fprintf(stderr, "\n");                                              \
        }                                                                       \
    } while (0)

static void logger(void *env, fmi2String name, fmi2Status st, fmi2String cat, fmi2String msg, ...) {
    (void)env;
    if (!quiet_log) printf("[%s %d %s] %s\n", name ? name : "?", st, cat ? cat : "?", msg ? msg : "?");
}

/* The FMI functions, looked up by name. */
#define FMI_FUNCS(X)                                                                            \
    X(const char *, fmi2GetTypesPlatform, (void))                                               \
    X(const char *, fmi2GetVersion, (void))                                                     \
    X(fmi2Component, fmi2Instantiate, (fmi2String, int, fmi2String, fmi2String,                 \
                                       const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean)) \
    X(void, fmi2FreeInstance, (fmi2Component))                                                  \
    X(fmi2Status, fmi2SetDebugLogging, (fmi2Component, fmi2Boolean, size_t, const fmi2String *)) \
    X(fmi2Status, fmi2SetupExperiment, (fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,         \
                                        fmi2Boolean, fmi2Real))                                 \
    X(fmi2Status, fmi2EnterInitializationMode, (fmi2Component))                                 \
    X(fmi2Status, fmi2ExitInitializationMode, (fmi2Component))                                  \
    X(fmi2Status, fmi2Terminate, (fmi2Component))                                               \
    X(fmi2Status, fmi2Reset, (fmi2Component))                                                   \
    X(fmi2Status, fmi2GetReal, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *)) \
    X(fmi2Status, fmi2GetInteger, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *)) \
    X(fmi2Status, fmi2GetBoolean, (fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *)) \
    X(fmi2Status, fmi2GetString, (fmi2Component, const fmi2ValueReference *, size_t, fmi2String *)) \
    X(fmi2Status, fmi2SetReal, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *)) \
    X(fmi2Status, fmi2SetInteger, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *)) \
    X(fmi2Status, fmi2SetBoolean, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *)) \
    X(fmi2Status, fmi2SetString, (fmi2Component, const fmi2ValueReference *, size_t, const fmi2String *)) \
    X(fmi2Status, fmi2GetFMUstate, (fmi2Component, fmi2FMUstate *))                             \
    X(fmi2Status, fmi2SetFMUstate, (fmi2Component, fmi2FMUstate))                               \
    X(fmi2Status, fmi2FreeFMUstate, (fmi2Component, fmi2FMUstate *))                            \
    X(fmi2Status, fmi2SerializedFMUstateSize, (fmi2Component, fmi2FMUstate, size_t *))          \
    X(fmi2Status, fmi2SerializeFMUstate, (fmi2Component, fmi2FMUstate, fmi2Byte *, size_t))     \
    X(fmi2Status, fmi2DeSerializeFMUstate, (fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *)) \
    X(fmi2Status, fmi2GetDirectionalDerivative, (fmi2Component, const fmi2ValueReference *, size_t, \
                                                 const fmi2ValueReference *, size_t,            \
                                                 const fmi2Real *, fmi2Real *))                 \
    X(fmi2Status, fmi2SetRealInputDerivatives, (fmi2Component, const fmi2ValueReference *, size_t, \
                                                const fmi2Integer *, const fmi2Real *))         \
    X(fmi2Status, fmi2GetRealOutputDerivatives, (fmi2Component, const fmi2ValueReference *, size_t, \
                                                 const fmi2Integer *, fmi2Real *))              \
    X(fmi2Status, fmi2DoStep, (fmi2Component, fmi2Real, fmi2Real, fmi2Boolean))                 \
    X(fmi2Status, fmi2CancelStep, (fmi2Component))                                              \
    X(fmi2Status, fmi2GetStatus, (fmi2Component, int, fmi2Status *))                            \
    X(fmi2Status, fmi2GetRealStatus, (fmi2Component, int, fmi2Real *))                          \
    X(fmi2Status, fmi2GetIntegerStatus, (fmi2Component, int, fmi2Integer *))                    \
    X(fmi2Status, fmi2GetBooleanStatus, (fmi2Component, int, fmi2Boolean *))                    \
    X(fmi2Status, fmi2GetStringStatus, (fmi2Component, int, fmi2String *))

#define DECLARE(ret, name, args) static ret(*name) args;
FMI_FUNCS(DECLARE)

static void *load(const char *lib) {
    void *h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        exit(2);
    }
#define LOOKUP(ret, name, args)                                                    \
    *(void **)(&name) = dlsym(h, #name);                                           \
    if (!name) {                                                                   \
        fprintf(stderr, "missing %s\n", #name);                                    \
        exit(2);                                                                   \
    }
    FMI_FUNCS(LOOKUP)
    return h;
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
static const char *guid;
static fmi2ValueReference in_vr[16] = {0, 1};
static fmi2Real in_value[16] = {1.0, -1.0};
static size_t n_in = 2;
/* Parameters of the lifecycle run: (kind 'r', 'i' or 'b', value reference, value). */
static char par_kind[32];
static fmi2ValueReference par_vr[32];
static double par_value[32];
static size_t n_par = 0;
static fmi2ValueReference out_vr = 2;
/* Model Exchange: nx, numberOfEventIndicators, and a derivative and a state value reference. */
static size_t me_nx = 0, me_nz = 0;
static fmi2ValueReference me_der_vr = 0, me_state_vr = 0;

static int valid(fmi2Status s) { return s >= fmi2OK && s <= fmi2Fatal; }

static fmi2Component start(const char *name, double t0) {
    fmi2Component c = fmi2Instantiate(name, 1, guid, "file:///tmp", &callbacks, 0, 0);
    CHECK(c != NULL, "instantiate");
    CHECK(fmi2SetupExperiment(c, 0, 0.0, t0, 0, 0.0) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter init");
    return c;
}

/* Value reference 0 is an input of every model; the others come from --in / --out. */
static void lifecycle(void) {
    printf("platform %s version %s\n", fmi2GetTypesPlatform(), fmi2GetVersion());
    fmi2Component c = start("life", 0.0);
    const char *cats[] = {"logEvents", "logStatusError"};
    CHECK(fmi2SetDebugLogging(c, 1, 2, cats) == fmi2OK, "debug logging");
    fmi2ValueReference *vr = in_vr;
    fmi2Real y[2];
    CHECK(fmi2SetReal(c, in_vr, n_in, in_value) == fmi2OK, "set inputs");
    for (size_t p = 0; p < n_par; p++) {
        fmi2Integer iv = (fmi2Integer)par_value[p];
        fmi2Boolean bv = par_value[p] != 0.0;
        fmi2Status ps = par_kind[p] == 'r'   ? fmi2SetReal(c, &par_vr[p], 1, &par_value[p])
                        : par_kind[p] == 'i' ? fmi2SetInteger(c, &par_vr[p], 1, &iv)
                                             : fmi2SetBoolean(c, &par_vr[p], 1, &bv);
        CHECK(ps == fmi2OK, "set parameter %u", par_vr[p]);
    }
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit init");
    double t = 0.0, h = 1e-4;
    for (int i = 0; i < 20; i++, t += h) {
        CHECK(fmi2DoStep(c, t, h, 1) == fmi2OK, "doStep %d", i);
        CHECK(fmi2GetReal(c, &out_vr, 1, y) == fmi2OK, "get output");
    }
    fmi2Integer ord[1] = {1};
    fmi2Real der[1] = {10.0};
    CHECK(fmi2SetRealInputDerivatives(c, vr, 1, ord, der) == fmi2OK, "input derivative");
    fmi2ValueReference o2 = out_vr;
    fmi2FMUstate s = NULL;
    CHECK(fmi2GetFMUstate(c, &s) == fmi2OK, "get state");
    CHECK(fmi2GetFMUstate(c, &s) == fmi2OK, "get state again, reusing");
    size_t n = 0;
    CHECK(fmi2SerializedFMUstateSize(c, s, &n) == fmi2OK && n > 0, "state size");
    char *buf = malloc(n);
    CHECK(fmi2SerializeFMUstate(c, s, buf, n) == fmi2OK, "serialize");
    fmi2FMUstate s2 = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, buf, n, &s2) == fmi2OK, "deserialize");
    CHECK(fmi2SetFMUstate(c, s2) == fmi2OK, "set state");
    CHECK(fmi2DoStep(c, t, h, 0) == fmi2OK, "doStep after restore");
    t += h;
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK && s == NULL, "free state");
    CHECK(fmi2FreeFMUstate(c, &s2) == fmi2OK, "free state 2");
    free(buf);
    fmi2Status st;
    fmi2Real r;
    fmi2Integer ii;
    fmi2Boolean bb;
    fmi2String ss;
    CHECK(valid(fmi2GetStatus(c, 0, &st)), "status");
    CHECK(fmi2GetRealStatus(c, 2, &r) == fmi2OK && fabs(r - t) < 1e-12, "last successful time");
    CHECK(valid(fmi2GetIntegerStatus(c, 0, &ii)), "integer status");
    CHECK(fmi2GetBooleanStatus(c, 3, &bb) == fmi2OK, "terminated status");
    CHECK(valid(fmi2GetStringStatus(c, 1, &ss)), "string status");
    CHECK(valid(fmi2GetString(c, vr, 0, &ss)), "get string none");
    CHECK(valid(fmi2SetString(c, vr, 0, &ss)), "set string none");
    fmi2Integer iv;
    fmi2Boolean bv;
    CHECK(valid(fmi2GetInteger(c, vr, 0, &iv)), "get integer none");
    CHECK(valid(fmi2GetBoolean(c, vr, 0, &bv)), "get boolean none");
    CHECK(valid(fmi2SetInteger(c, vr, 0, &iv)), "set integer none");
    CHECK(valid(fmi2SetBoolean(c, vr, 0, &bv)), "set boolean none");
    CHECK(fmi2Terminate(c) == fmi2OK, "terminate");
    /* Last, as a model may not provide it (fmi2Error puts the instance in the error state). */
    CHECK(valid(fmi2GetRealOutputDerivatives(c, &o2, 1, ord, y)), "output derivative");
    CHECK(fmi2Reset(c) == fmi2OK, "reset");
    /* Not provided (capability flags false): refused with fmi2Error. */
    CHECK(fmi2CancelStep(c) == fmi2Error, "cancel");
    fmi2Real dv = 1.0, dz;
    CHECK(fmi2GetDirectionalDerivative(c, &o2, 1, vr, 1, &dv, &dz) == fmi2Error, "directional");
    fmi2FreeInstance(c);
}

static void abuse(void) {
    /* Instantiate with bad arguments. */
    CHECK(fmi2Instantiate(NULL, 1, guid, NULL, &callbacks, 0, 0) == NULL, "NULL name");
    /* Model Exchange is supported (the me mode): instantiating for it gives an instance. */
    fmi2Component me = fmi2Instantiate("x", 0, guid, NULL, &callbacks, 0, 0);
    CHECK(me != NULL, "model exchange");
    fmi2FreeInstance(me);
    CHECK(fmi2Instantiate("x", 7, guid, NULL, &callbacks, 0, 0) == NULL, "fmuType 7");
    CHECK(fmi2Instantiate("x", 1, "{nope}", NULL, &callbacks, 0, 0) == NULL, "bad guid");
    CHECK(fmi2Instantiate("x", 1, guid, NULL, NULL, 0, 0) == NULL, "NULL callbacks");
    fmi2FreeInstance(NULL);
    CHECK(fmi2DoStep(NULL, 0, 1, 0) == fmi2Error, "NULL instance");

    fmi2Component c = start("abuse", 0.0);
    fmi2ValueReference vr[4] = {0, 1, 0xFFFFFFu, 2};
    fmi2Real rv[4] = {0};
    fmi2Integer iv[4] = {0};
    fmi2Boolean bv[4] = {0};
    /* Wrong state. */
    CHECK(fmi2DoStep(c, 0, 1e-3, 0) == fmi2Error, "doStep in init mode");
    fmi2Reset(c);
    fmi2SetupExperiment(c, 0, 0, 0, 0, 0);
    fmi2EnterInitializationMode(c);
    /* NULL arrays with n > 0, huge nvr with a bad reference early in the array. */
    CHECK(fmi2GetReal(c, NULL, 1, rv) == fmi2Error, "NULL vr");
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    CHECK(fmi2GetReal(c, vr, 1, NULL) == fmi2Error, "NULL values");
    size_t huge = (size_t)1 << 40;
    fmi2Status (*getters[])(fmi2Component, const fmi2ValueReference *, size_t, void *) = {
        (void *)fmi2GetReal, (void *)fmi2GetInteger, (void *)fmi2GetBoolean};
    fmi2Status (*setters[])(fmi2Component, const fmi2ValueReference *, size_t, const void *) = {
        (void *)fmi2SetReal, (void *)fmi2SetInteger, (void *)fmi2SetBoolean};
    void *bufs[] = {rv, iv, bv};
    for (int k = 0; k < 3; k++) {
        fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
        CHECK(getters[k](c, vr + 1, huge, bufs[k]) == fmi2Error, "huge nvr getter %d", k);
        fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
        CHECK(setters[k](c, vr + 1, huge, bufs[k]) == fmi2Error, "huge nvr setter %d", k);
    }
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    const char *cats[1] = {"logEvents"};
    CHECK(fmi2SetDebugLogging(c, 1, huge, NULL) == fmi2Error, "NULL categories");
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    CHECK(valid(fmi2SetDebugLogging(c, 1, 1, cats)), "categories");
    /* NaN and infinite values. */
    fmi2Real nan = NAN, inf = INFINITY;
    CHECK(fmi2SetReal(c, vr, 1, &nan) == fmi2Error, "NaN input");
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    CHECK(fmi2SetReal(c, vr, 1, &inf) == fmi2Error, "inf input");
    fmi2Reset(c);
    CHECK(fmi2SetupExperiment(c, 0, 0, nan, 0, 0) == fmi2Error, "NaN start");
    fmi2Reset(c);
    fmi2SetupExperiment(c, 0, 0, 0, 0, 0);
    fmi2EnterInitializationMode(c);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit init");
    /* Steps: negative, NaN, mismatching, enormous. */
    CHECK(fmi2DoStep(c, 0, -1, 0) == fmi2Error, "negative step");
    fmi2FMUstate good = NULL;
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    fmi2ExitInitializationMode(c);
    CHECK(valid(fmi2DoStep(c, 0, 1e300, 0)), "1e300 s step returns");
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    fmi2ExitInitializationMode(c);
    CHECK(fmi2DoStep(c, 5, 1e-3, 0) == fmi2Error, "wrong communication point");
    fmi2Reset(c); fmi2SetupExperiment(c, 0, 0, 0, 0, 0); fmi2EnterInitializationMode(c);
    fmi2ExitInitializationMode(c);
    double t = 0;
    for (int i = 0; i < 5; i++, t += 1e-4) CHECK(fmi2DoStep(c, t, 1e-4, 0) == fmi2OK, "step");
    /* States: NULL, garbage pointer on deserialize entry, bit flips, trailing garbage. */
    CHECK(fmi2GetFMUstate(c, &good) == fmi2OK, "get state");
    size_t n = 0;
    fmi2SerializedFMUstateSize(c, good, &n);
    char *blob = malloc(n + 8);
    CHECK(fmi2SerializeFMUstate(c, good, blob, n) == fmi2OK, "serialize");
    CHECK(fmi2SerializeFMUstate(c, good, blob, n - 1) == fmi2Error, "small buffer");
    CHECK(fmi2GetFMUstate(c, NULL) == fmi2Error, "NULL state slot");
    fmi2Reset(c);
    int refused = 0;
    for (size_t bit = 0; bit < n * 8; bit += 7) {
        blob[bit / 8] ^= (char)(1 << (bit % 8));
        fmi2FMUstate junk = (fmi2FMUstate)(uintptr_t)0x1; /* not a state: must not be read */
        fmi2Status s = fmi2DeSerializeFMUstate(c, blob, n, &junk);
        refused += (s == fmi2Error);
        if (s == fmi2OK) fmi2FreeFMUstate(c, &junk);
        fmi2Reset(c);
        blob[bit / 8] ^= (char)(1 << (bit % 8));
    }
    CHECK(refused == (int)((n * 8 + 6) / 7), "every bit flip refused (%d)", refused);
    blob[n] = 'x';
    fmi2FMUstate junk = (fmi2FMUstate)(uintptr_t)0x1;
    CHECK(fmi2DeSerializeFMUstate(c, blob, n + 1, &junk) == fmi2Error, "trailing garbage");
    fmi2Reset(c);
    junk = (fmi2FMUstate)(uintptr_t)0x1;
    CHECK(fmi2DeSerializeFMUstate(c, blob, n, &junk) == fmi2OK && junk != (fmi2FMUstate)1,
          "deserialize ignores the old slot value");
    CHECK(fmi2SetFMUstate(c, junk) == fmi2OK, "restore into a reset instance");
    CHECK(fmi2DoStep(c, t, 1e-4, 0) == fmi2OK, "continue after restore");
    fmi2FreeFMUstate(c, &junk);
    fmi2FreeFMUstate(c, &good);
    free(blob);
    fmi2FreeInstance(c);
}


/* ---- Model Exchange (the me mode) ---- */
typedef struct {
    fmi2Boolean newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

#define ME_FUNCS(X)                                                                             \
    X(fmi2Status, fmi2EnterEventMode, (fmi2Component))                                          \
    X(fmi2Status, fmi2NewDiscreteStates, (fmi2Component, fmi2EventInfo *))                      \
    X(fmi2Status, fmi2EnterContinuousTimeMode, (fmi2Component))                                 \
    X(fmi2Status, fmi2CompletedIntegratorStep, (fmi2Component, fmi2Boolean, fmi2Boolean *,      \
                                                fmi2Boolean *))                                 \
    X(fmi2Status, fmi2SetTime, (fmi2Component, fmi2Real))                                       \
    X(fmi2Status, fmi2SetContinuousStates, (fmi2Component, const fmi2Real *, size_t))           \
    X(fmi2Status, fmi2GetDerivatives, (fmi2Component, fmi2Real *, size_t))                      \
    X(fmi2Status, fmi2GetEventIndicators, (fmi2Component, fmi2Real *, size_t))                  \
    X(fmi2Status, fmi2GetContinuousStates, (fmi2Component, fmi2Real *, size_t))                 \
    X(fmi2Status, fmi2GetNominalsOfContinuousStates, (fmi2Component, fmi2Real *, size_t))
ME_FUNCS(DECLARE)

static void load_me(void *h) {
#define LOOKUP_ME(ret, name, args)                                                 \
    *(void **)(&name) = dlsym(h, #name);                                           \
    if (!name) {                                                                   \
        fprintf(stderr, "missing %s\n", #name);                                    \
        exit(2);                                                                   \
    }
    ME_FUNCS(LOOKUP_ME)
}

static void event_iteration(fmi2Component c) {
    fmi2EventInfo e;
    int rounds = 0;
    do {
        memset(&e, 0, sizeof e);
        CHECK(fmi2NewDiscreteStates(c, &e) == fmi2OK, "new discrete states");
    } while (e.newDiscreteStatesNeeded && ++rounds < 100);
    CHECK(!e.newDiscreteStatesNeeded, "the event iteration ends");
}

/* Instantiated for Model Exchange, initialized, in continuous-time mode. */
static fmi2Component me_start(const char *name) {
    fmi2Component c = fmi2Instantiate(name, 0, guid, "file:///tmp", &callbacks, 0, !quiet_log);
    CHECK(c != NULL, "instantiate for Model Exchange");
    CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter init");
    for (size_t p = 0; p < n_par; p++) {
        fmi2Integer iv = (fmi2Integer)par_value[p];
        fmi2Boolean bv = par_value[p] != 0.0;
        fmi2Status ps = par_kind[p] == 'r'   ? fmi2SetReal(c, &par_vr[p], 1, &par_value[p])
                        : par_kind[p] == 'i' ? fmi2SetInteger(c, &par_vr[p], 1, &iv)
                                             : fmi2SetBoolean(c, &par_vr[p], 1, &bv);
        CHECK(ps == fmi2OK, "set parameter %u", par_vr[p]);
    }
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit init (Model Exchange)");
    event_iteration(c);
    CHECK(fmi2EnterContinuousTimeMode(c) == fmi2OK, "enter continuous-time mode");
    return c;
}

static void me_euler(fmi2Component c, double *t, int n, fmi2Real *x, fmi2Real *dx, fmi2Real *z) {
    for (int i = 0; i < n; i++) {
        fmi2Boolean enter = 0, term = 0;
        CHECK(fmi2GetContinuousStates(c, x, me_nx) == fmi2OK, "states");
        CHECK(fmi2GetDerivatives(c, dx, me_nx) == fmi2OK, "derivatives");
        for (size_t k = 0; k < me_nx; k++) {
            CHECK(isfinite(dx[k]), "finite derivative %zu", k);
            x[k] += 1e-6 * dx[k];
        }
        *t += 1e-6;
        CHECK(fmi2SetTime(c, *t) == fmi2OK, "set time");
        CHECK(fmi2SetContinuousStates(c, x, me_nx) == fmi2OK, "set states");
        CHECK(fmi2GetEventIndicators(c, z, me_nz) == fmi2OK, "indicators");
        CHECK(fmi2CompletedIntegratorStep(c, 1, &enter, &term) == fmi2OK && !term, "completed step");
    }
}

static void me_mode(void) {
    size_t n = me_nx > me_nz ? me_nx : me_nz;
    fmi2Real *x = calloc(n + 1, sizeof *x), *dx = calloc(n + 1, sizeof *dx), *z = calloc(n + 1, sizeof *z);
    fmi2Real *nom = calloc(n + 1, sizeof *nom);
    /* The lifecycle. */
    fmi2Component c = me_start("me");
    double t = 0;
    CHECK(fmi2GetNominalsOfContinuousStates(c, nom, me_nx) == fmi2OK, "nominals");
    me_euler(c, &t, 10, x, dx, z);
    CHECK(fmi2EnterEventMode(c) == fmi2OK, "enter event mode");
    event_iteration(c);
    CHECK(fmi2SetTime(c, t) == fmi2OK, "set time in event mode");
    CHECK(fmi2EnterContinuousTimeMode(c) == fmi2OK, "continuous-time mode again");
    fmi2Real seed = 1.0, dd = 0;
    CHECK(fmi2GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &seed, &dd) == fmi2OK && isfinite(dd),
          "directional derivative");
    fmi2Real y;
    CHECK(fmi2GetReal(c, &out_vr, 1, &y) == fmi2OK && isfinite(y), "an output");
    CHECK(fmi2GetReal(c, &me_der_vr, 1, &y) == fmi2OK && isfinite(y), "a derivative variable");
    fmi2FMUstate s = NULL, s2 = NULL;
    CHECK(fmi2GetFMUstate(c, &s) == fmi2OK, "get state");
    fmi2Real *x_saved = calloc(n + 1, sizeof *x_saved);
    CHECK(fmi2GetContinuousStates(c, x_saved, me_nx) == fmi2OK, "states at the saved state");
    size_t sz = 0;
    CHECK(fmi2SerializedFMUstateSize(c, s, &sz) == fmi2OK && sz > 0, "state size");
    char *blob = malloc(sz);
    CHECK(fmi2SerializeFMUstate(c, s, blob, sz) == fmi2OK, "serialize");
    CHECK(fmi2DeSerializeFMUstate(c, blob, sz, &s2) == fmi2OK, "deserialize");
    me_euler(c, &t, 5, x, dx, z);
    CHECK(fmi2SetFMUstate(c, s2) == fmi2OK, "restore");
    CHECK(fmi2GetContinuousStates(c, x, me_nx) == fmi2OK && memcmp(x, x_saved, me_nx * sizeof *x) == 0,
          "the restored states are the saved ones");
    free(x_saved);
    me_euler(c, &t, 2, x, dx, z);
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK && fmi2FreeFMUstate(c, &s2) == fmi2OK, "free states");
    /* Abuse, all refused with fmi2Error (each error is followed by fmi2Reset and a new run). */
    size_t huge = (size_t)1 << 40;
    fmi2Real nan = NAN, inf = INFINITY;
    CHECK(fmi2SetContinuousStates(c, x, huge) == fmi2Error, "huge nx");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetDerivatives(c, NULL, me_nx) == fmi2Error || me_nx == 0, "NULL derivatives");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetDerivatives(c, dx, SIZE_MAX) == fmi2Error, "SIZE_MAX nx");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetEventIndicators(c, z, me_nz + 1) == fmi2Error, "ni + 1");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetContinuousStates(c, x, me_nx + 1) == fmi2Error, "nx + 1");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetNominalsOfContinuousStates(c, nom, huge) == fmi2Error, "huge nominals");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2CompletedIntegratorStep(c, 1, NULL, NULL) == fmi2Error, "NULL completed-step flags");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2NewDiscreteStates(c, NULL) == fmi2Error, "NULL eventInfo");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2SetTime(c, nan) == fmi2Error, "NaN time");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetContinuousStates(c, x, me_nx) == fmi2OK, "states");
    if (me_nx) x[0] = inf;
    CHECK(me_nx == 0 || fmi2SetContinuousStates(c, x, me_nx) == fmi2Error, "an infinite state");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetDirectionalDerivative(c, &me_der_vr, huge, &me_state_vr, 1, &seed, &dd) == fmi2Error,
          "huge nUnknown");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &nan, &dd) == fmi2Error, "NaN seed");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2DoStep(c, 0, 1e-4, 1) == fmi2Error, "fmi2DoStep on a Model Exchange instance");
    CHECK(fmi2Reset(c) == fmi2OK, "reset after an error");
    CHECK(fmi2EnterEventMode(c) == fmi2Error, "event mode from instantiated");
    fmi2FreeInstance(c);
    c = me_start("me-abuse");
    CHECK(fmi2NewDiscreteStates(c, NULL) == fmi2Error, "new discrete states in continuous-time mode");
    fmi2FreeInstance(c);
    /* Model Exchange functions on a Co-Simulation instance; an ME state into it. */
    fmi2Component cs = start("cs", 0.0);
    CHECK(fmi2ExitInitializationMode(cs) == fmi2OK, "exit init (Co-Simulation)");
    CHECK(fmi2GetDerivatives(cs, dx, me_nx) == fmi2Error, "fmi2GetDerivatives on a Co-Simulation instance");
    CHECK(fmi2Reset(cs) == fmi2OK && fmi2SetupExperiment(cs, 0, 0, 0, 0, 0) == fmi2OK &&
              fmi2EnterInitializationMode(cs) == fmi2OK && fmi2ExitInitializationMode(cs) == fmi2OK,
          "Co-Simulation again");
    fmi2FMUstate s3 = NULL;
    fmi2Status ds = fmi2DeSerializeFMUstate(cs, blob, sz, &s3);
    CHECK(ds == fmi2Error || fmi2SetFMUstate(cs, s3) == fmi2Error,
          "a running Model Exchange state refused by a Co-Simulation instance");
    if (ds == fmi2OK) fmi2FreeFMUstate(cs, &s3);
    CHECK(fmi2Reset(cs) == fmi2OK, "reset after the refusal");
    fmi2FreeInstance(cs);
    free(blob);
    c = me_start("me-free");
    fmi2FreeInstance(c);
    free(x), free(dx), free(z), free(nom);
}

static long rss_kb(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, res = 0;
    if (f) {
        if (fscanf(f, "%ld %ld", &pages, &res) != 2) res = 0;
        fclose(f);
    }
    return res * 4;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s LIB GUID lifecycle|abuse|cycles N\n", argv[0]);
        return 2;
    }
    guid = argv[2];
    int custom_in = 0;
    for (int a = 4; a < argc; a++) {
        if (strcmp(argv[a], "--in") == 0 && a + 1 < argc) {
            if (!custom_in) n_in = 0; /* the first --in replaces the defaults */
            custom_in = 1;
            if (n_in < 16 && sscanf(argv[a + 1], "%u=%lf", &in_vr[n_in], &in_value[n_in]) == 2) n_in++;
            a++;
        } else if ((strcmp(argv[a], "--real") == 0 || strcmp(argv[a], "--int") == 0 ||
                    strcmp(argv[a], "--bool") == 0) && a + 1 < argc) {
            if (n_par < 32 && sscanf(argv[a + 1], "%u=%lf", &par_vr[n_par], &par_value[n_par]) == 2)
                par_kind[n_par++] = argv[a][2];
            a++;
        } else if (strcmp(argv[a], "--out") == 0 && a + 1 < argc) {
            out_vr = (fmi2ValueReference)strtoul(argv[a + 1], NULL, 10);
            a++;
        } else if (strcmp(argv[a], "--nx") == 0 && a + 1 < argc) {
            me_nx = strtoul(argv[++a], NULL, 10);
        } else if (strcmp(argv[a], "--nz") == 0 && a + 1 < argc) {
            me_nz = strtoul(argv[++a], NULL, 10);
        } else if (strcmp(argv[a], "--der") == 0 && a + 1 < argc) {
            me_der_vr = (fmi2ValueReference)strtoul(argv[++a], NULL, 10);
        } else if (strcmp(argv[a], "--state") == 0 && a + 1 < argc) {
            me_state_vr = (fmi2ValueReference)strtoul(argv[++a], NULL, 10);
        }
    }
    quiet_log = getenv("HOSTILE_VERBOSE") == NULL;
    if (strcmp(argv[3], "cycles") == 0) {
        int n = argc > 4 ? atoi(argv[4]) : 1000;
        long at10 = 0;
        for (int i = 0; i < n; i++) {
            void *h = load(argv[1]);
            fmi2Component c = start("cycle", 0.0);
            fmi2ExitInitializationMode(c);
            fmi2DoStep(c, 0, 1e-4, 0);
            fmi2FreeInstance(c);
            dlclose(h);
            if (i + 1 == n / 10) at10 = rss_kb();
        }
        long end = rss_kb();
        printf("rss_kb_after_10pct %ld\nrss_kb_end %ld\n", at10, end);
        return failures ? 1 : 0;
    }
    void *h = load(argv[1]);
    if (strcmp(argv[3], "lifecycle") == 0)
        lifecycle();
    else if (strcmp(argv[3], "abuse") == 0)
        abuse();
    else if (strcmp(argv[3], "me") == 0) {
        load_me(h);
        me_mode();
    }
    else {
        fprintf(stderr, "unknown mode %s\n", argv[3]);
        return 2;
    }
    dlclose(h);
    printf("%s: %d failures\n", argv[3], failures);
    return failures ? 1 : 0;
}
