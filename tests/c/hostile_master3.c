/* A hostile FMI 3.0 master for gearfmu: the FMI 3.0 counterpart of hostile_master.c, driving
 * every exported fmi3* function of an FMU's x86_64-linux library through lifecycles and abuse.
 * The types and signatures come from the standard's headers (fmi3FunctionTypes.h; compile with
 * -I <fmpy's c-code directory>).
 *
 *   hostile_master3 LIB TOKEN lifecycle   Co-Simulation: every common and CS function in an
 *                                         ordinary run; with eventModeUsed and
 *                                         earlyReturnAllowed (early returns at events handled in
 *                                         event mode); with an intermediate-update callback that
 *                                         reads outputs and asks to return early; FMU states;
 *                                         the functions for what the FMU lacks refuse
 *   hostile_master3 LIB TOKEN abuse       NULL and foreign instance pointers (a zeroed buffer, an
 *                                         FMI 2.0 instance of the same library) on every function,
 *                                         bad instantiation, calls in the wrong state, event-mode
 *                                         misuse, NaN/inf/out-of-range values (fmi3Error and a
 *                                         logger message naming the variable), wrong nValues with
 *                                         arrays, unknown value references, huge counts with
 *                                         small arrays, NULL out-pointers, hostile steps, Model
 *                                         Exchange functions on a CS instance, corrupted and
 *                                         forged serialized states
 *   hostile_master3 LIB TOKEN me          Model Exchange: every ME function in a lifecycle (event
 *                                         iteration, Euler steps, directional and adjoint
 *                                         derivatives, indicators and time as variables, FMU
 *                                         states) and abused (counts, NULLs, NaN, wrong states,
 *                                         CS functions on an ME instance, a running ME state in a
 *                                         CS instance)
 *   hostile_master3 LIB TOKEN cycles N    N x (dlopen, instantiate, step, free, dlclose); prints
 *                                         the resident set size after 10% and at the end
 *
 * Options (after the mode), all value references FMI 3.0 ones:
 *   --in VR=VALUE=NAME     a scalar Float64 input, set to VALUE in the runs (repeatable)
 *   --out VR               a scalar Float64 output
 *   --range VR=MIN=MAX=NAME  a scalar Float64 parameter with its declared range
 *   --array VR=N=NAME      a Float64 parameter array of N elements
 *   --enum VR=NAME         an Enumeration parameter (fmi3GetInt64/SetInt64)
 *   --int32 VR --bool VR --string VR   a variable of that type (read in the lifecycle)
 *   --nx N --nz N --der VR --state VR  Model Exchange: the counts, a derivative and its state
 *   --indicator VR --time VR           the first event-indicator variable, the independent time
 *   --no-unload            no dlclose at the end (what the library keeps for the process is
 *                          then still reachable, not lost: the cycles mode measures that)
 *   --real VR=VALUE --int VR=VALUE --bool-par VR=0|1  parameters set in initialization mode
 *   --enum-set VR=N=VALUE  an Enumeration (array) parameter's N (<= 64) elements set to VALUE
 *
 * Exit status 0 when every call returned and every check held; "MODE: 0 failures" on stdout,
 * and "MODE: N naming failures": the refusals whose logger message does not name the FMI 3.0
 * variable (counted apart from the failures, not in the exit status). */
#include <dlfcn.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"

static int failures = 0;
static int verbose = 0;
#define CHECK(cond, ...)                                                        \
    do {                                                                        \
        if (!(cond)) {                                                          \
            failures++;                                                         \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                \
            fprintf(stderr, __VA_ARGS__);                                       \
            fprintf(stderr, "\n");                                              \
        }                                                                       \
    } while (0)

/* A logger message that does not name the FMI 3.0 variable: counted apart (the test reports
 * them as their own finding), the call's status is checked by CHECK. */
static int naming_failures = 0;
#define NAMED(cond, ...)                                                        \
    do {                                                                        \
        if (!(cond)) {                                                          \
            naming_failures++;                                                  \
            fprintf(stderr, "NAMING FAIL %s:%d: ", __FILE__, __LINE__);         \
            fprintf(stderr, __VA_ARGS__);                                       \
            fprintf(stderr, "\n");                                              \
        }                                                                       \
    } while (0)

static int valid(fmi3Status s) { return s >= fmi3OK && s <= fmi3Fatal && s != fmi3Fatal; }

/* The logger keeps the messages since the last log_mark(), to find a variable's name in them. */
static char log_text[1 << 16];
static size_t log_len = 0;
static int log_count = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status st, fmi3String cat, fmi3String msg) {
    (void)env;
    log_count++;
    if (verbose) printf("[%d %s] %s\n", (int)st, cat ? cat : "?", msg ? msg : "?");
    if (!msg) return;
    size_t n = strlen(msg);
    if (log_len + n + 2 < sizeof log_text) {
        memcpy(log_text + log_len, msg, n);
        log_len += n;
        log_text[log_len++] = '\n';
        log_text[log_len] = 0;
    }
}
static void log_mark(void) { log_len = 0, log_text[0] = 0; }
static int logged(const char *needle) { return strstr(log_text, needle) != NULL; }

/* Every fmi3 function, looked up by name. */
#define FMI3_FUNCS(X)                                                                            \
    X(fmi3GetVersion) X(fmi3SetDebugLogging) X(fmi3InstantiateModelExchange)                     \
    X(fmi3InstantiateCoSimulation) X(fmi3InstantiateScheduledExecution) X(fmi3FreeInstance)      \
    X(fmi3EnterInitializationMode) X(fmi3ExitInitializationMode) X(fmi3EnterEventMode)           \
    X(fmi3Terminate) X(fmi3Reset) X(fmi3GetFloat32) X(fmi3GetFloat64) X(fmi3GetInt8)             \
    X(fmi3GetUInt8) X(fmi3GetInt16) X(fmi3GetUInt16) X(fmi3GetInt32) X(fmi3GetUInt32)            \
    X(fmi3GetInt64) X(fmi3GetUInt64) X(fmi3GetBoolean) X(fmi3GetString) X(fmi3GetBinary)         \
    X(fmi3GetClock) X(fmi3SetFloat32) X(fmi3SetFloat64) X(fmi3SetInt8) X(fmi3SetUInt8)           \
    X(fmi3SetInt16) X(fmi3SetUInt16) X(fmi3SetInt32) X(fmi3SetUInt32) X(fmi3SetInt64)            \
    X(fmi3SetUInt64) X(fmi3SetBoolean) X(fmi3SetString) X(fmi3SetBinary) X(fmi3SetClock)         \
    X(fmi3GetNumberOfVariableDependencies) X(fmi3GetVariableDependencies) X(fmi3GetFMUState)     \
    X(fmi3SetFMUState) X(fmi3FreeFMUState) X(fmi3SerializedFMUStateSize)                        \
    X(fmi3SerializeFMUState) X(fmi3DeserializeFMUState) X(fmi3GetDirectionalDerivative)          \
    X(fmi3GetAdjointDerivative) X(fmi3EnterConfigurationMode) X(fmi3ExitConfigurationMode)       \
    X(fmi3GetIntervalDecimal) X(fmi3GetIntervalFraction) X(fmi3GetShiftDecimal)                  \
    X(fmi3GetShiftFraction) X(fmi3SetIntervalDecimal) X(fmi3SetIntervalFraction)                 \
    X(fmi3SetShiftDecimal) X(fmi3SetShiftFraction) X(fmi3EvaluateDiscreteStates)                 \
    X(fmi3UpdateDiscreteStates) X(fmi3EnterContinuousTimeMode) X(fmi3CompletedIntegratorStep)    \
    X(fmi3SetTime) X(fmi3SetContinuousStates) X(fmi3GetContinuousStateDerivatives)              \
    X(fmi3GetEventIndicators) X(fmi3GetContinuousStates) X(fmi3GetNominalsOfContinuousStates)    \
    X(fmi3GetNumberOfEventIndicators) X(fmi3GetNumberOfContinuousStates) X(fmi3EnterStepMode)    \
    X(fmi3GetOutputDerivatives) X(fmi3DoStep) X(fmi3ActivateModelPartition)

#define DECLARE(name) static name##TYPE *name;
FMI3_FUNCS(DECLARE)

/* The FMI 2.0 functions used to make a foreign instance (the same library exports both). */
typedef void *(*fmi2InstantiateF)(const char *, int, const char *, const char *, const void *, int, int);
typedef int (*fmi2DoStepF)(void *, double, double, int);
typedef int (*fmi2GetRealF)(void *, const unsigned *, size_t, double *);
typedef void (*fmi2FreeInstanceF)(void *);
static fmi2InstantiateF fmi2Instantiate;
static fmi2DoStepF fmi2DoStep;
static fmi2GetRealF fmi2GetReal;
static fmi2FreeInstanceF fmi2FreeInstance;

static void *load(const char *lib) {
    void *h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        exit(2);
    }
#define LOOKUP(name)                                   \
    *(void **)(&name) = dlsym(h, #name);               \
    if (!name) {                                       \
        fprintf(stderr, "missing %s\n", #name);        \
        exit(2);                                       \
    }
    FMI3_FUNCS(LOOKUP)
    *(void **)(&fmi2Instantiate) = dlsym(h, "fmi2Instantiate");
    *(void **)(&fmi2DoStep) = dlsym(h, "fmi2DoStep");
    *(void **)(&fmi2GetReal) = dlsym(h, "fmi2GetReal");
    *(void **)(&fmi2FreeInstance) = dlsym(h, "fmi2FreeInstance");
    return h;
}

/* ---- the model, from the options ---- */
static const char *token;
static fmi3ValueReference in_vr[16];
static fmi3Float64 in_value[16];
static char in_name[16][128];
static size_t n_in = 0;
static fmi3ValueReference out_vr = 2;
static int have_range = 0, have_array = 0, have_enum = 0, have_int32 = 0, have_bool = 0, have_string = 0;
static fmi3ValueReference range_vr, array_vr, enum_vr, int32_vr, bool_vr, string_vr;
static double range_min, range_max;
static char range_name[128], array_name[128], enum_name[128];
static size_t array_n = 0;
static size_t me_nx = 0, me_nz = 0;
static fmi3ValueReference me_der_vr = 0, me_state_vr = 0, indicator_vr = 0, time_vr = 0;
static int have_indicator = 0, have_time = 0;
static fmi3ValueReference par_vr[32];
static double par_value[32];
static char par_kind[32];
static size_t par_n[32];
static size_t n_par = 0;

/* ---- helpers ---- */
static fmi3Instance cs_new(const char *name, int event_mode, int early,
                           fmi3IntermediateUpdateCallback cb, void *env) {
    fmi3Instance c = fmi3InstantiateCoSimulation(name, token, "/tmp/", fmi3False, verbose != 0,
                                                 event_mode != 0, early != 0, NULL, 0,
                                                 env, logger, cb);
    CHECK(c != NULL, "fmi3InstantiateCoSimulation %s", name);
    return c;
}

static void set_parameters(fmi3Instance c) {
    for (size_t p = 0; p < n_par; p++) {
        fmi3Status ps;
        if (par_kind[p] == 'r') {
            ps = fmi3SetFloat64(c, &par_vr[p], 1, &par_value[p], 1);
        } else if (par_kind[p] == 'i') {
            fmi3Int32 iv = (fmi3Int32)par_value[p];
            ps = fmi3SetInt32(c, &par_vr[p], 1, &iv, 1);
        } else if (par_kind[p] == 'e') {
            /* An Enumeration (array) variable: its par_n elements to the value. */
            fmi3Int64 ev[64];
            for (size_t k = 0; k < 64; k++) ev[k] = (fmi3Int64)par_value[p];
            ps = fmi3SetInt64(c, &par_vr[p], 1, ev, par_n[p]);
        } else {
            fmi3Boolean bv = par_value[p] != 0.0;
            ps = fmi3SetBoolean(c, &par_vr[p], 1, &bv, 1);
        }
        CHECK(ps == fmi3OK, "set parameter %u", par_vr[p]);
    }
}

/* Initialization mode entered, inputs and parameters set. */
static void enter_init(fmi3Instance c) {
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK, "enter init");
    set_parameters(c);
    for (size_t i = 0; i < n_in; i++)
        CHECK(fmi3SetFloat64(c, &in_vr[i], 1, &in_value[i], 1) == fmi3OK, "set input %s", in_name[i]);
}

/* Initialized, in step mode (or event mode with eventModeUsed). */
static void init(fmi3Instance c) {
    enter_init(c);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK, "exit init");
}

/* After an error: reset and initialize again (step mode, no event mode). */
static void again(fmi3Instance c) {
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
}

static fmi3Status step(fmi3Instance c, double t, double h, fmi3Boolean *early, fmi3Float64 *last) {
    fmi3Boolean ev = 0, term = 0, er = 0;
    fmi3Float64 lt = -1;
    fmi3Status s = fmi3DoStep(c, t, h, fmi3False, &ev, &term, &er, &lt);
    if (early) *early = er;
    if (last) *last = lt;
    return s;
}

/* ---- lifecycle ---- */
static int callback_calls = 0, callback_get_ok = 0, callback_set_refused = 0;
static fmi3Instance callback_instance = NULL;
static int callback_request_early = 0, callback_try_set = 0;

static void intermediate(fmi3InstanceEnvironment env, fmi3Float64 t, fmi3Boolean setRequested,
                         fmi3Boolean getAllowed, fmi3Boolean stepFinished, fmi3Boolean canReturnEarly,
                         fmi3Boolean *earlyReturnRequested, fmi3Float64 *earlyReturnTime) {
    (void)env, (void)setRequested, (void)stepFinished, (void)earlyReturnTime;
    callback_calls++;
    CHECK(isfinite(t), "intermediate update at a finite time");
    if (getAllowed) {
        fmi3Float64 y = NAN;
        fmi3Status s = fmi3GetFloat64(callback_instance, &out_vr, 1, &y, 1);
        callback_get_ok += (s == fmi3OK && isfinite(y));
    }
    if (callback_try_set && n_in > 0) {
        callback_set_refused += fmi3SetFloat64(callback_instance, &in_vr[0], 1, &in_value[0], 1) == fmi3Error;
    }
    if (callback_request_early && canReturnEarly && callback_calls == 2) *earlyReturnRequested = fmi3True;
}

static void refusals(fmi3Instance c) {
    /* What the FMU lacks refuses with fmi3Error; an empty get/set of another type is fine. */
    fmi3ValueReference vr = out_vr;
    fmi3Float32 f32 = 0;
    fmi3Int8 i8 = 0;
    fmi3UInt64 u64 = 0;
    fmi3Clock clk = 0;
    fmi3Float64 d = 0;
    fmi3IntervalQualifier q;
    size_t n = 0, sz = 0;
    fmi3Binary bin = NULL;
    CHECK(fmi3GetFloat32(c, &vr, 0, &f32, 0) == fmi3OK, "empty fmi3GetFloat32");
    CHECK(fmi3SetUInt64(c, &vr, 0, &u64, 0) == fmi3OK, "empty fmi3SetUInt64");
#define REFUSED(call, what)                                                             \
    log_mark();                                                                         \
    CHECK((call) == fmi3Error && log_len > 0, "%s refused with a message", what);       \
    again(c);
    REFUSED(fmi3GetFloat32(c, &vr, 1, &f32, 1), "fmi3GetFloat32 of a Float64");
    REFUSED(fmi3SetInt8(c, &vr, 1, &i8, 1), "fmi3SetInt8");
    REFUSED(fmi3GetBinary(c, &vr, 1, &sz, &bin, 1), "fmi3GetBinary");
    REFUSED(fmi3SetBinary(c, &vr, 1, &sz, &bin, 1), "fmi3SetBinary");
    REFUSED(fmi3GetClock(c, &vr, 1, &clk), "fmi3GetClock");
    REFUSED(fmi3SetClock(c, &vr, 1, &clk), "fmi3SetClock");
    REFUSED(fmi3GetIntervalDecimal(c, &vr, 1, &d, &q), "fmi3GetIntervalDecimal");
    REFUSED(fmi3GetIntervalFraction(c, &vr, 1, &u64, &u64, &q), "fmi3GetIntervalFraction");
    REFUSED(fmi3GetShiftDecimal(c, &vr, 1, &d), "fmi3GetShiftDecimal");
    REFUSED(fmi3GetShiftFraction(c, &vr, 1, &u64, &u64), "fmi3GetShiftFraction");
    REFUSED(fmi3SetIntervalDecimal(c, &vr, 1, &d), "fmi3SetIntervalDecimal");
    REFUSED(fmi3SetIntervalFraction(c, &vr, 1, &u64, &u64), "fmi3SetIntervalFraction");
    REFUSED(fmi3SetShiftDecimal(c, &vr, 1, &d), "fmi3SetShiftDecimal");
    REFUSED(fmi3SetShiftFraction(c, &vr, 1, &u64, &u64), "fmi3SetShiftFraction");
    REFUSED(fmi3ActivateModelPartition(c, vr, 0.0), "fmi3ActivateModelPartition");
    REFUSED(fmi3EnterConfigurationMode(c), "fmi3EnterConfigurationMode");
    REFUSED(fmi3ExitConfigurationMode(c), "fmi3ExitConfigurationMode");
    REFUSED(fmi3EvaluateDiscreteStates(c), "fmi3EvaluateDiscreteStates");
    REFUSED(fmi3GetNumberOfVariableDependencies(c, vr, &n), "fmi3GetNumberOfVariableDependencies");
    size_t e1 = 0, e2 = 0;
    fmi3ValueReference iv = 0;
    fmi3DependencyKind k;
    REFUSED(fmi3GetVariableDependencies(c, vr, &e1, &iv, &e2, &k, 1), "fmi3GetVariableDependencies");
    CHECK(fmi3InstantiateScheduledExecution("se", token, NULL, 0, 0, NULL, logger, NULL, NULL, NULL) == NULL,
          "no Scheduled Execution");
}

static void lifecycle(void) {
    CHECK(strcmp(fmi3GetVersion(), "3.0") == 0, "fmi3GetVersion");
    /* Plain Co-Simulation. */
    fmi3Instance c = cs_new("life", 0, 0, NULL, NULL);
    const fmi3String cats[2] = {"logEvents", "logStatusWarning"};
    CHECK(valid(fmi3SetDebugLogging(c, fmi3True, 2, cats)), "categories");
    CHECK(fmi3SetDebugLogging(c, fmi3False, 0, NULL) == fmi3OK, "logging off");
    enter_init(c);
    double *arr = calloc(array_n + 2, sizeof *arr);
    if (have_array) {
        CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, array_n) == fmi3OK, "get the array %s", array_name);
        CHECK(fmi3SetFloat64(c, &array_vr, 1, arr, array_n) == fmi3OK, "set the array %s to its values", array_name);
        /* A scalar and the array in one call: nValues = 1 + N. */
        if (n_in > 0) {
            fmi3ValueReference two[2] = {in_vr[0], array_vr};
            double *both = calloc(array_n + 1, sizeof *both);
            both[0] = in_value[0];
            memcpy(both + 1, arr, array_n * sizeof *arr);
            CHECK(fmi3SetFloat64(c, two, 2, both, array_n + 1) == fmi3OK, "a scalar and an array together");
            free(both);
        }
    }
    if (have_range) {
        double mid = 0.5 * (range_min + range_max);
        if (isfinite(mid)) {
            double old = 0;
            CHECK(fmi3GetFloat64(c, &range_vr, 1, &old, 1) == fmi3OK, "get %s", range_name);
            CHECK(fmi3SetFloat64(c, &range_vr, 1, &range_max, 1) == fmi3OK, "%s at its max", range_name);
            CHECK(fmi3SetFloat64(c, &range_vr, 1, &old, 1) == fmi3OK, "%s back", range_name);
        }
    }
    fmi3Int64 ev = 0;
    if (have_enum) {
        CHECK(fmi3GetInt64(c, &enum_vr, 1, &ev, 1) == fmi3OK, "get the enumeration %s", enum_name);
        CHECK(fmi3SetInt64(c, &enum_vr, 1, &ev, 1) == fmi3OK, "set the enumeration %s", enum_name);
    }
    fmi3Int32 i32 = 0;
    fmi3Boolean bv = 0;
    fmi3String sv = NULL;
    if (have_int32) CHECK(fmi3GetInt32(c, &int32_vr, 1, &i32, 1) == fmi3OK, "get Int32");
    if (have_bool) CHECK(fmi3GetBoolean(c, &bool_vr, 1, &bv, 1) == fmi3OK, "get Boolean");
    if (have_string) {
        CHECK(fmi3GetString(c, &string_vr, 1, &sv, 1) == fmi3OK && sv != NULL, "get String");
    }
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK, "exit init");
    double t = 0.0, h = 1e-4, y = 0;
    for (int i = 0; i < 20; i++, t += h) {
        fmi3Boolean early = 1;
        fmi3Float64 last = -1;
        CHECK(step(c, t, h, &early, &last) == fmi3OK, "fmi3DoStep %d", i);
        CHECK(!early && last == t + h, "a whole step without early return (%d, %g)", early, last);
        CHECK(fmi3GetFloat64(c, &out_vr, 1, &y, 1) == fmi3OK && isfinite(y), "an output");
    }
    if (have_time) {
        double tv = -1;
        CHECK(fmi3GetFloat64(c, &time_vr, 1, &tv, 1) == fmi3OK && fabs(tv - t) < 1e-12, "time = %g (%g)", t, tv);
    }
    if (have_array) CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, array_n) == fmi3OK, "the array in step mode");
    fmi3FMUState s = NULL, s2 = NULL;
    CHECK(fmi3GetFMUState(c, &s) == fmi3OK && s != NULL, "get state");
    CHECK(fmi3GetFMUState(c, &s) == fmi3OK, "get state again, reusing");
    size_t n = 0;
    CHECK(fmi3SerializedFMUStateSize(c, s, &n) == fmi3OK && n > 0, "state size");
    fmi3Byte *buf = malloc(n);
    CHECK(fmi3SerializeFMUState(c, s, buf, n) == fmi3OK, "serialize");
    CHECK(fmi3DeserializeFMUState(c, buf, n, &s2) == fmi3OK && s2 != NULL, "deserialize");
    double y_saved = 0, y_again = 0, y_restored = 0;
    CHECK(step(c, t, h, NULL, NULL) == fmi3OK, "step before restore");
    fmi3GetFloat64(c, &out_vr, 1, &y_saved, 1);
    CHECK(step(c, t + h, h, NULL, NULL) == fmi3OK, "one more step");
    CHECK(fmi3SetFMUState(c, s2) == fmi3OK, "set state");
    CHECK(step(c, t, h, NULL, NULL) == fmi3OK, "step after restore");
    fmi3GetFloat64(c, &out_vr, 1, &y_again, 1);
    CHECK(y_again == y_saved, "the step from the restored state repeats (%.17g, %.17g)", y_again, y_saved);
    CHECK(fmi3SetFMUState(c, s) == fmi3OK, "set the first state");
    CHECK(step(c, t, h, NULL, NULL) == fmi3OK, "step after restore 2");
    fmi3GetFloat64(c, &out_vr, 1, &y_restored, 1);
    CHECK(y_restored == y_saved, "the same from the other state");
    t += h;
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && s == NULL, "free state");
    CHECK(fmi3FreeFMUState(c, &s2) == fmi3OK && s2 == NULL, "free state 2");
    fmi3FMUState none = NULL;
    CHECK(fmi3FreeFMUState(c, &none) == fmi3OK, "free a NULL state: nothing to do");
    free(buf);
    fmi3Int32 order = 1;
    fmi3Float64 dy = NAN;
    fmi3Status ds = fmi3GetOutputDerivatives(c, &out_vr, 1, &order, &dy, 1);
    CHECK(valid(ds) && (ds != fmi3OK || isfinite(dy)), "output derivative (%d, %g)", ds, dy);
    if (ds != fmi3OK) again(c), t = 0;
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate");
    CHECK(fmi3GetFloat64(c, &out_vr, 1, &y, 1) == fmi3OK, "get after terminate");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
    refusals(c);
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate after the refusals");
    fmi3FreeInstance(c);

    /* Event mode with early return: the master handles every event in event mode. */
    c = cs_new("life-events", 1, 1, NULL, NULL);
    init(c);
    fmi3Boolean need = 1, term = 1, nom = 1, val = 1, ted = 1;
    fmi3Float64 next = 0;
    CHECK(fmi3UpdateDiscreteStates(c, &need, &term, &nom, &val, &ted, &next) == fmi3OK && !need && !term,
          "update discrete states after initialization");
    CHECK(fmi3EnterStepMode(c) == fmi3OK, "enter step mode");
    int events = 0;
    t = 0;
    double stop = 0.02;
    h = 1e-3;
    for (int i = 0; i < 2000 && t < stop - 1e-12; i++) {
        fmi3Boolean evn = 0, trm = 0, early = 0;
        fmi3Float64 last = -1;
        fmi3Status st = fmi3DoStep(c, t, h, fmi3False, &evn, &trm, &early, &last);
        CHECK(st == fmi3OK, "step with event mode at %g (%d)", t, st);
        if (st != fmi3OK) break;
        CHECK(last > t - 1e-15 && last <= t + h + 1e-15, "lastSuccessfulTime %g in [%g, %g]", last, t, t + h);
        if (early) {
            events++;
            CHECK(evn, "an early return at an event needs event handling");
            CHECK(fmi3EnterEventMode(c) == fmi3OK, "enter event mode at %g", last);
            CHECK(fmi3UpdateDiscreteStates(c, &need, &term, &nom, &val, &ted, &next) == fmi3OK && !need,
                  "update at the event");
            CHECK(fmi3EnterStepMode(c) == fmi3OK, "back to step mode");
            t = last;
        } else {
            CHECK(last == t + h, "a whole step");
            t += h;
        }
    }
    printf("events: %d early returns\n", events);
    CHECK(fmi3EnterEventMode(c) == fmi3OK, "event mode on the master's own account");
    CHECK(fmi3UpdateDiscreteStates(c, NULL, NULL, NULL, NULL, NULL, NULL) == fmi3OK, "update with NULL flags");
    CHECK(fmi3EnterStepMode(c) == fmi3OK, "step mode again");
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate (event mode)");
    fmi3FreeInstance(c);

    /* The intermediate-update callback: outputs read inside it, an early return requested. */
    callback_calls = callback_get_ok = 0;
    callback_request_early = 1;
    c = cs_new("life-intermediate", 0, 1, intermediate, NULL);
    callback_instance = c;
    init(c);
    fmi3Boolean early = 0;
    fmi3Float64 last = -1;
    CHECK(step(c, 0.0, 1e-2, &early, &last) == fmi3OK, "a step with the callback");
    printf("intermediate updates: %d\n", callback_calls);
    /* (A model may finish a step without internal steps, so without a call.) */
    CHECK(callback_get_ok == callback_calls, "callback calls %d, reads %d", callback_calls,
          callback_get_ok);
    if (callback_calls >= 2) {
        CHECK(early && last > 0 && last < 1e-2, "returned early on request (%d, %g)", early, last);
        CHECK(step(c, last, 1e-2 - last, &early, &last) == fmi3OK, "continue from lastSuccessfulTime");
    }
    callback_request_early = 0;
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate (intermediate)");
    fmi3FreeInstance(c);
    callback_instance = NULL;
    free(arr);
}

/* ---- abuse ---- */

/* Every function with instance pointer `c` (NULL or foreign): each returns fmi3Error. */
static void every_function_refuses(fmi3Instance c, const char *what) {
    fmi3ValueReference vr = out_vr;
    fmi3Float64 d = 0;
    fmi3Float32 f = 0;
    fmi3Int8 i8 = 0;
    fmi3UInt8 u8 = 0;
    fmi3Int16 i16 = 0;
    fmi3UInt16 u16 = 0;
    fmi3Int32 i32 = 0;
    fmi3UInt32 u32 = 0;
    fmi3Int64 i64 = 0;
    fmi3UInt64 u64 = 0;
    fmi3Boolean b = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0;
    fmi3String s = NULL;
    fmi3Binary bin = NULL;
    fmi3Clock clk = 0;
    fmi3IntervalQualifier q;
    fmi3DependencyKind k;
    size_t n = 0, e1 = 0, e2 = 0;
    fmi3FMUState st = NULL;
    fmi3Byte bytes[8] = {0};
    int bad = 0;
#define E(call)                                                       \
    if ((call) != fmi3Error) {                                        \
        bad++;                                                        \
        fprintf(stderr, "FAIL: %s on %s instance\n", #call, what);    \
    }
    E(fmi3SetDebugLogging(c, fmi3True, 0, NULL));
    E(fmi3EnterInitializationMode(c, fmi3False, 0, 0, fmi3False, 0));
    E(fmi3ExitInitializationMode(c));
    E(fmi3EnterEventMode(c));
    E(fmi3Terminate(c));
    E(fmi3Reset(c));
    E(fmi3GetFloat32(c, &vr, 1, &f, 1));
    E(fmi3GetFloat64(c, &vr, 1, &d, 1));
    E(fmi3GetInt8(c, &vr, 1, &i8, 1));
    E(fmi3GetUInt8(c, &vr, 1, &u8, 1));
    E(fmi3GetInt16(c, &vr, 1, &i16, 1));
    E(fmi3GetUInt16(c, &vr, 1, &u16, 1));
    E(fmi3GetInt32(c, &vr, 1, &i32, 1));
    E(fmi3GetUInt32(c, &vr, 1, &u32, 1));
    E(fmi3GetInt64(c, &vr, 1, &i64, 1));
    E(fmi3GetUInt64(c, &vr, 1, &u64, 1));
    E(fmi3GetBoolean(c, &vr, 1, &b, 1));
    E(fmi3GetString(c, &vr, 1, &s, 1));
    E(fmi3GetBinary(c, &vr, 1, &n, &bin, 1));
    E(fmi3GetClock(c, &vr, 1, &clk));
    E(fmi3SetFloat32(c, &vr, 1, &f, 1));
    E(fmi3SetFloat64(c, &vr, 1, &d, 1));
    E(fmi3SetInt8(c, &vr, 1, &i8, 1));
    E(fmi3SetUInt8(c, &vr, 1, &u8, 1));
    E(fmi3SetInt16(c, &vr, 1, &i16, 1));
    E(fmi3SetUInt16(c, &vr, 1, &u16, 1));
    E(fmi3SetInt32(c, &vr, 1, &i32, 1));
    E(fmi3SetUInt32(c, &vr, 1, &u32, 1));
    E(fmi3SetInt64(c, &vr, 1, &i64, 1));
    E(fmi3SetUInt64(c, &vr, 1, &u64, 1));
    E(fmi3SetBoolean(c, &vr, 1, &b, 1));
    E(fmi3SetString(c, &vr, 1, &s, 1));
    E(fmi3SetBinary(c, &vr, 1, &n, &bin, 1));
    E(fmi3SetClock(c, &vr, 1, &clk));
    E(fmi3GetNumberOfVariableDependencies(c, vr, &n));
    E(fmi3GetVariableDependencies(c, vr, &e1, &vr, &e2, &k, 0));
    E(fmi3GetFMUState(c, &st));
    E(fmi3SetFMUState(c, st));
    E(fmi3FreeFMUState(c, &st));
    E(fmi3SerializedFMUStateSize(c, st, &n));
    E(fmi3SerializeFMUState(c, st, bytes, sizeof bytes));
    E(fmi3DeserializeFMUState(c, bytes, sizeof bytes, &st));
    E(fmi3GetDirectionalDerivative(c, &vr, 1, &vr, 1, &d, 1, &d, 1));
    E(fmi3GetAdjointDerivative(c, &vr, 1, &vr, 1, &d, 1, &d, 1));
    E(fmi3EnterConfigurationMode(c));
    E(fmi3ExitConfigurationMode(c));
    E(fmi3GetIntervalDecimal(c, &vr, 1, &d, &q));
    E(fmi3GetIntervalFraction(c, &vr, 1, &u64, &u64, &q));
    E(fmi3GetShiftDecimal(c, &vr, 1, &d));
    E(fmi3GetShiftFraction(c, &vr, 1, &u64, &u64));
    E(fmi3SetIntervalDecimal(c, &vr, 1, &d));
    E(fmi3SetIntervalFraction(c, &vr, 1, &u64, &u64));
    E(fmi3SetShiftDecimal(c, &vr, 1, &d));
    E(fmi3SetShiftFraction(c, &vr, 1, &u64, &u64));
    E(fmi3EvaluateDiscreteStates(c));
    E(fmi3UpdateDiscreteStates(c, &b, &b2, &b3, &b4, &b5, &d));
    E(fmi3EnterContinuousTimeMode(c));
    E(fmi3CompletedIntegratorStep(c, fmi3True, &b, &b2));
    E(fmi3SetTime(c, 0.0));
    E(fmi3SetContinuousStates(c, &d, 1));
    E(fmi3GetContinuousStateDerivatives(c, &d, 1));
    E(fmi3GetEventIndicators(c, &d, 1));
    E(fmi3GetContinuousStates(c, &d, 1));
    E(fmi3GetNominalsOfContinuousStates(c, &d, 1));
    E(fmi3GetNumberOfEventIndicators(c, &n));
    E(fmi3GetNumberOfContinuousStates(c, &n));
    E(fmi3EnterStepMode(c));
    E(fmi3GetOutputDerivatives(c, &vr, 1, &i32, &d, 1));
    E(fmi3DoStep(c, 0, 1e-3, fmi3False, &b, &b2, &b3, &d));
    E(fmi3ActivateModelPartition(c, vr, 0.0));
    fmi3FreeInstance(c); /* NULL or foreign: ignored */
    CHECK(bad == 0, "%d functions did not refuse %s instance", bad, what);
}

static void abuse(void) {
    /* Instantiation with bad arguments. */
    log_mark();
    CHECK(fmi3InstantiateCoSimulation("x", "{nope}", NULL, 0, 0, 0, 0, NULL, 0, NULL, logger, NULL) == NULL,
          "bad instantiationToken");
    CHECK(logged("{nope}"), "the message names the token: %s", log_text);
    CHECK(fmi3InstantiateCoSimulation("x", NULL, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger, NULL) == NULL,
          "NULL instantiationToken");
    CHECK(fmi3InstantiateModelExchange("x", "{nope}", NULL, 0, 0, NULL, logger) == NULL, "bad token (ME)");
    fmi3Instance c = fmi3InstantiateCoSimulation(NULL, token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger, NULL);
    CHECK(c == NULL, "NULL instanceName");
    if (c) fmi3FreeInstance(c);
    /* No logger at all: errors still return, silently. */
    c = fmi3InstantiateCoSimulation("nolog", token, NULL, 0, 1, 0, 0, NULL, 0, NULL, NULL, NULL);
    CHECK(c != NULL, "instantiate without a logger");
    if (c) {
        init(c);
        fmi3Float64 nan = NAN;
        CHECK(n_in == 0 || fmi3SetFloat64(c, &in_vr[0], 1, &nan, 1) == fmi3Error, "NaN without a logger");
        fmi3FreeInstance(c);
    }
    fmi3FreeInstance(NULL);

    /* NULL and foreign instance pointers on every function. */
    every_function_refuses(NULL, "a NULL");
    uint64_t *zeros = calloc(512, sizeof *zeros);
    every_function_refuses(zeros, "a zeroed (foreign)");
    free(zeros);
    if (fmi2Instantiate) {
        /* fmi2CallbackFunctions: logger, allocateMemory, freeMemory, stepFinished, env. */
        void *cb[5] = {0};
        void *c2 = fmi2Instantiate("fmi2", 1, token, NULL, cb, 0, 0);
        CHECK(c2 != NULL, "an FMI 2.0 instance of the same library");
        if (c2) {
            every_function_refuses(c2, "an FMI 2.0");
            fmi3Instance c3 = cs_new("for-fmi2", 0, 0, NULL, NULL);
            init(c3);
            double y = 0;
            CHECK(fmi2DoStep(c3, 0, 1e-4, 0) == 3, "fmi2DoStep refuses an FMI 3.0 instance");
            CHECK(fmi2GetReal(c3, &out_vr, 1, &y) == 3, "fmi2GetReal refuses an FMI 3.0 instance");
            fmi2FreeInstance(c3); /* foreign to the FMI 2.0 layer: ignored */
            CHECK(step(c3, 0, 1e-4, NULL, NULL) == fmi3OK, "the FMI 3.0 instance lives on");
            fmi3FreeInstance(c3);
            fmi2FreeInstance(c2);
        }
    }

    c = cs_new("abuse", 0, 0, NULL, NULL);
    fmi3Boolean b1, b2, b3;
    fmi3Float64 d;
    /* Wrong states. */
    CHECK(step(c, 0, 1e-3, NULL, NULL) == fmi3Error, "fmi3DoStep when instantiated");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3ExitInitializationMode(c) == fmi3Error, "exit init when instantiated");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    enter_init(c);
    CHECK(step(c, 0, 1e-3, NULL, NULL) == fmi3Error, "fmi3DoStep in initialization mode");
    again(c);
    CHECK(fmi3EnterInitializationMode(c, 0, 0, 0, 0, 0) == fmi3Error, "enter init in step mode");
    again(c);
    log_mark();
    CHECK(fmi3EnterEventMode(c) == fmi3Error && logged("eventModeUsed"),
          "fmi3EnterEventMode without eventModeUsed: %s", log_text);
    again(c);
    CHECK(fmi3EnterStepMode(c) == fmi3Error, "fmi3EnterStepMode without event mode");
    again(c);
    CHECK(fmi3UpdateDiscreteStates(c, &b1, &b2, &b3, &b1, &b2, &d) == fmi3Error,
          "fmi3UpdateDiscreteStates in step mode");
    again(c);
    CHECK(fmi3Terminate(c) == fmi3OK && step(c, 0, 1e-3, NULL, NULL) == fmi3Error, "fmi3DoStep after terminate");
    again(c);
    /* Model Exchange functions on a Co-Simulation instance. */
    fmi3Float64 xs[64] = {0};
    size_t cnt = 0;
#define CS_REFUSES(call, what)                         \
    CHECK((call) == fmi3Error, "%s on a CS instance", what); \
    again(c);
    CS_REFUSES(fmi3SetTime(c, 1e-3), "fmi3SetTime");
    CS_REFUSES(fmi3SetContinuousStates(c, xs, me_nx), "fmi3SetContinuousStates");
    CS_REFUSES(fmi3GetContinuousStateDerivatives(c, xs, me_nx), "fmi3GetContinuousStateDerivatives");
    CS_REFUSES(fmi3GetEventIndicators(c, xs, me_nz), "fmi3GetEventIndicators");
    CS_REFUSES(fmi3EnterContinuousTimeMode(c), "fmi3EnterContinuousTimeMode");
    CS_REFUSES(fmi3CompletedIntegratorStep(c, fmi3True, &b1, &b2), "fmi3CompletedIntegratorStep");
    CHECK(valid(fmi3GetNumberOfContinuousStates(c, &cnt)), "fmi3GetNumberOfContinuousStates returns");
    if (have_indicator) {
        log_mark();
        CHECK(fmi3GetFloat64(c, &indicator_vr, 1, xs, 1) == fmi3Error, "an event indicator read in CS");
        again(c);
    }

    /* NaN, inf and out-of-range values: fmi3Error and a message naming the variable. */
    fmi3Float64 nan = NAN, inf = INFINITY, minf = -INFINITY;
    for (size_t i = 0; i < n_in; i++) {
        fmi3Float64 bad[3] = {nan, inf, minf};
        for (int k = 0; k < 3; k++) {
            log_mark();
            CHECK(fmi3SetFloat64(c, &in_vr[i], 1, &bad[k], 1) == fmi3Error, "input %s = %g", in_name[i], bad[k]);
            NAMED(logged(in_name[i]), "the message names %s: %s", in_name[i], log_text);
            again(c);
        }
    }
    if (have_range) {
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        enter_init(c);
        double beyond[4] = {nextafter(range_max, INFINITY), nextafter(range_min, -INFINITY), nan, inf};
        for (int k = 0; k < 4; k++) {
            if (!isfinite(range_max) && k == 0) continue;
            if (!isfinite(range_min) && k == 1) continue;
            log_mark();
            CHECK(fmi3SetFloat64(c, &range_vr, 1, &beyond[k], 1) == fmi3Error, "%s = %.17g", range_name, beyond[k]);
            NAMED(logged(range_name), "the message names %s: %s", range_name, log_text);
            CHECK(fmi3Reset(c) == fmi3OK, "reset");
            enter_init(c);
        }
        again(c);
    }
    if (have_enum) {
        fmi3Int64 bad[3] = {(fmi3Int64)1 << 40, 9999, INT64_MIN};
        for (int k = 0; k < 3; k++) {
            CHECK(fmi3Reset(c) == fmi3OK, "reset");
            enter_init(c);
            log_mark();
            CHECK(fmi3SetInt64(c, &enum_vr, 1, &bad[k], 1) == fmi3Error, "%s = %lld", enum_name, (long long)bad[k]);
            NAMED(logged(enum_name), "the message names %s: %s", enum_name, log_text);
        }
        again(c);
        fmi3Int32 i32 = 1;
        CHECK(fmi3SetInt32(c, &enum_vr, 1, &i32, 1) == fmi3Error, "an Enumeration through fmi3SetInt32");
        again(c);
    }
    /* Arrays: an element NaN or out of range, wrong nValues. */
    if (have_array) {
        double *arr = calloc(array_n + 4, sizeof *arr);
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        enter_init(c);
        CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, array_n) == fmi3OK, "the array");
        double keep = arr[array_n - 1];
        arr[array_n - 1] = nan;
        log_mark();
        CHECK(fmi3SetFloat64(c, &array_vr, 1, arr, array_n) == fmi3Error, "an array element NaN");
        NAMED(logged(array_name), "the message names %s: %s", array_name, log_text);
        arr[array_n - 1] = keep;
        size_t wrong[4] = {array_n - 1, array_n + 1, 1, 0};
        for (int k = 0; k < 4; k++) {
            if (wrong[k] == array_n) continue;
            CHECK(fmi3Reset(c) == fmi3OK, "reset");
            enter_init(c);
            log_mark();
            CHECK(fmi3SetFloat64(c, &array_vr, 1, arr, wrong[k]) == fmi3Error, "set the array with nValues %zu",
                  wrong[k]);
            CHECK(logged("nValues"), "the message names nValues: %s", log_text);
            CHECK(fmi3Reset(c) == fmi3OK, "reset");
            enter_init(c);
            CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, wrong[k]) == fmi3Error, "get the array with nValues %zu",
                  wrong[k]);
        }
        /* A huge nValues with the array's own elements: refused after at most N are touched. */
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        enter_init(c);
        CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, (size_t)1 << 40) == fmi3Error, "huge nValues (get)");
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        enter_init(c);
        CHECK(fmi3GetFloat64(c, &array_vr, 1, arr, array_n) == fmi3OK, "the array");
        CHECK(fmi3SetFloat64(c, &array_vr, 1, arr, SIZE_MAX) == fmi3Error, "SIZE_MAX nValues (set)");
        again(c);
        free(arr);
    }
    /* A scalar with nValues 2, 0. */
    double two[2] = {0, 0};
    CHECK(fmi3GetFloat64(c, &out_vr, 1, two, 2) == fmi3Error, "a scalar with nValues 2");
    again(c);
    CHECK(fmi3GetFloat64(c, &out_vr, 1, two, 0) == fmi3Error, "a scalar with nValues 0");
    again(c);
    /* Unknown value references, wrong types. */
    fmi3ValueReference bad_vr[3] = {out_vr, 0xFFFFFFu, out_vr};
    log_mark();
    CHECK(fmi3GetFloat64(c, bad_vr, 3, xs, 3) == fmi3Error, "an unknown value reference");
    CHECK(logged("16777215"), "the message names the value reference: %s", log_text);
    again(c);
    CHECK(fmi3SetFloat64(c, bad_vr + 1, 1, xs, 1) == fmi3Error, "set an unknown value reference");
    again(c);
    fmi3Int32 iv[4];
    fmi3Boolean bv[4];
    fmi3String sv[4];
    fmi3Int64 lv[4];
    log_mark();
    CHECK(fmi3GetInt32(c, &out_vr, 1, iv, 1) == fmi3Error, "fmi3GetInt32 of a Float64");
    CHECK(log_len > 0, "with a message");
    again(c);
    CHECK(fmi3GetBoolean(c, &out_vr, 1, bv, 1) == fmi3Error, "fmi3GetBoolean of a Float64");
    again(c);
    CHECK(fmi3GetString(c, &out_vr, 1, sv, 1) == fmi3Error, "fmi3GetString of a Float64");
    again(c);
    CHECK(fmi3GetInt64(c, &out_vr, 1, lv, 1) == fmi3Error, "fmi3GetInt64 of a Float64");
    again(c);
    if (have_string) {
        fmi3String nul = NULL;
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        enter_init(c);
        CHECK(fmi3SetString(c, &string_vr, 1, &nul, 1) == fmi3Error, "a NULL string");
        again(c);
    }
    /* Huge counts with small arrays, a bad reference early; NULL arrays. */
    size_t huge = (size_t)1 << 40;
    CHECK(fmi3GetFloat64(c, bad_vr, huge, xs, 1) == fmi3Error, "huge nValueReferences (get)");
    again(c);
    CHECK(fmi3SetFloat64(c, bad_vr, huge, xs, 1) == fmi3Error, "huge nValueReferences (set)");
    again(c);
    CHECK(fmi3GetInt32(c, bad_vr + 1, huge, iv, huge) == fmi3Error, "huge counts (Int32)");
    again(c);
    CHECK(fmi3SetBoolean(c, bad_vr + 1, huge, bv, huge) == fmi3Error, "huge counts (Boolean)");
    again(c);
    CHECK(fmi3GetFloat64(c, NULL, 1, xs, 1) == fmi3Error, "NULL valueReferences");
    again(c);
    CHECK(fmi3GetFloat64(c, &out_vr, 1, NULL, 1) == fmi3Error, "NULL values");
    again(c);
    CHECK(fmi3SetFloat64(c, &out_vr, 1, NULL, 1) == fmi3Error, "NULL values (set)");
    again(c);
    CHECK(fmi3GetFloat64(c, NULL, 0, NULL, 0) == fmi3OK, "nothing to get");
    CHECK(fmi3SetDebugLogging(c, fmi3True, huge, NULL) == fmi3Error, "NULL categories");
    again(c);
    fmi3Int32 ord = 1;
    CHECK(fmi3GetOutputDerivatives(c, bad_vr, huge, &ord, xs, 1) == fmi3Error, "huge output derivative count");
    again(c);
    CHECK(fmi3GetOutputDerivatives(c, &out_vr, 1, NULL, xs, 1) == fmi3Error, "NULL orders");
    again(c);
    /* Steps: NULL out-pointers, NaN, negative, a wrong communication point, enormous. */
    CHECK(fmi3DoStep(c, 0, 1e-4, fmi3False, NULL, &b1, &b2, &d) == fmi3Error, "NULL eventHandlingNeeded");
    again(c);
    CHECK(fmi3DoStep(c, 0, 1e-4, fmi3False, &b1, &b2, &b3, NULL) == fmi3Error, "NULL lastSuccessfulTime");
    again(c);
    CHECK(step(c, 0, nan, NULL, NULL) == fmi3Error, "NaN step size");
    again(c);
    CHECK(step(c, nan, 1e-4, NULL, NULL) == fmi3Error, "NaN communication point");
    again(c);
    CHECK(step(c, 0, -1, NULL, NULL) == fmi3Error, "negative step");
    again(c);
    CHECK(step(c, 5, 1e-3, NULL, NULL) == fmi3Error, "wrong communication point");
    again(c);
    CHECK(valid(step(c, 0, 1e300, NULL, NULL)), "a 1e300 s step returns");
    again(c);
    CHECK(valid(step(c, 0, inf, NULL, NULL)), "an infinite step returns");
    again(c);
    CHECK(step(c, 0, 1e-4, NULL, NULL) == fmi3OK, "a step after all that");
    fmi3FreeInstance(c);

    /* Event-mode misuse with eventModeUsed. */
    c = cs_new("abuse-events", 1, 1, NULL, NULL);
    init(c);
    CHECK(step(c, 0, 1e-4, NULL, NULL) == fmi3Error, "fmi3DoStep in event mode (after initialization)");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
    CHECK(fmi3EnterEventMode(c) == fmi3Error, "fmi3EnterEventMode in event mode");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
    CHECK(fmi3EnterStepMode(c) == fmi3OK, "step mode");
    CHECK(fmi3EnterStepMode(c) == fmi3Error, "fmi3EnterStepMode in step mode");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
    CHECK(fmi3EnterStepMode(c) == fmi3OK, "step mode");
    CHECK(fmi3UpdateDiscreteStates(c, &b1, &b2, &b3, &b1, &b2, &d) == fmi3Error,
          "fmi3UpdateDiscreteStates in step mode");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3EnterStepMode(c) == fmi3Error, "fmi3EnterStepMode when instantiated");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    enter_init(c);
    CHECK(fmi3EnterStepMode(c) == fmi3Error, "fmi3EnterStepMode in initialization mode");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    init(c);
    CHECK(fmi3EnterStepMode(c) == fmi3OK && step(c, 0, 1e-4, NULL, NULL) == fmi3OK, "a step after all that");
    fmi3FreeInstance(c);

    /* Setting inside the intermediate-update callback is refused. */
    callback_calls = callback_get_ok = callback_set_refused = 0;
    callback_try_set = 1;
    c = cs_new("abuse-callback", 0, 0, intermediate, NULL);
    callback_instance = c;
    init(c);
    CHECK(valid(step(c, 0, 1e-3, NULL, NULL)), "a step whose callback sets");
    CHECK(n_in == 0 || callback_calls == 0 || callback_set_refused == callback_calls,
          "fmi3SetFloat64 refused inside the callback (%d of %d)", callback_set_refused, callback_calls);
    callback_try_set = 0;
    fmi3FreeInstance(c);
    callback_instance = NULL;

    /* FMU states: NULLs, foreign pointers, bit flips, truncation, trailing garbage. */
    c = cs_new("abuse-states", 0, 0, NULL, NULL);
    init(c);
    double t = 0;
    for (int i = 0; i < 5; i++, t += 1e-4) CHECK(step(c, t, 1e-4, NULL, NULL) == fmi3OK, "step");
    fmi3FMUState good = NULL;
    CHECK(fmi3GetFMUState(c, &good) == fmi3OK, "get state");
    CHECK(fmi3GetFMUState(c, NULL) == fmi3Error, "NULL state slot");
    again(c);
    CHECK(fmi3SetFMUState(c, NULL) == fmi3Error, "set a NULL state");
    again(c);
    uint64_t *fake = calloc(64, sizeof *fake);
    CHECK(fmi3SetFMUState(c, fake) == fmi3Error, "set a foreign state");
    again(c);
    size_t n = 0;
    CHECK(fmi3SerializedFMUStateSize(c, fake, &n) == fmi3Error, "size of a foreign state");
    again(c);
    CHECK(fmi3SerializedFMUStateSize(c, good, NULL) == fmi3Error, "NULL size");
    again(c);
    fmi3FMUState fake_slot = fake;
    CHECK(fmi3FreeFMUState(c, &fake_slot) == fmi3Error, "free a foreign state");
    free(fake);
    again(c);
    CHECK(fmi3SerializedFMUStateSize(c, good, &n) == fmi3OK && n > 8, "size");
    fmi3Byte *blob = malloc(n + 8);
    CHECK(fmi3SerializeFMUState(c, good, blob, n) == fmi3OK, "serialize");
    CHECK(fmi3SerializeFMUState(c, good, blob, n - 1) == fmi3Error, "small buffer");
    again(c);
    CHECK(fmi3SerializeFMUState(c, good, NULL, n) == fmi3Error, "NULL buffer");
    again(c);
    int refused = 0, tried = 0;
    for (size_t bit = 0; bit < n * 8; bit += 7) {
        blob[bit / 8] ^= (fmi3Byte)(1 << (bit % 8));
        fmi3FMUState junk = (fmi3FMUState)(uintptr_t)0x1; /* not a state: must not be read */
        fmi3Status s = fmi3DeserializeFMUState(c, blob, n, &junk);
        refused += (s == fmi3Error);
        tried++;
        if (s == fmi3OK) fmi3FreeFMUState(c, &junk);
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        blob[bit / 8] ^= (fmi3Byte)(1 << (bit % 8));
    }
    CHECK(refused == tried, "every bit flip refused (%d of %d)", refused, tried);
    for (size_t cut = 0; cut < n; cut += 1 + n / 16) {
        fmi3FMUState junk = NULL;
        CHECK(fmi3DeserializeFMUState(c, blob, cut, &junk) == fmi3Error, "truncated to %zu bytes", cut);
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
    }
    blob[n] = 'x';
    fmi3FMUState junk = (fmi3FMUState)(uintptr_t)0x1;
    CHECK(fmi3DeserializeFMUState(c, blob, n + 1, &junk) == fmi3Error, "trailing garbage");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3DeserializeFMUState(c, NULL, n, &junk) == fmi3Error, "NULL serialized state");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3DeserializeFMUState(c, blob, n, NULL) == fmi3Error, "NULL slot");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    junk = (fmi3FMUState)(uintptr_t)0x1;
    CHECK(fmi3DeserializeFMUState(c, blob, n, &junk) == fmi3OK && junk != (fmi3FMUState)1,
          "deserialize ignores the old slot value");
    CHECK(fmi3SetFMUState(c, junk) == fmi3OK, "restore into a reset instance");
    CHECK(step(c, t, 1e-4, NULL, NULL) == fmi3OK, "continue after restore");
    fmi3FreeFMUState(c, &junk);
    fmi3FreeFMUState(c, &good);
    fmi3FreeInstance(c);
    /* A CS state into a Model Exchange instance. */
    fmi3Instance me = fmi3InstantiateModelExchange("me", token, NULL, 0, 0, NULL, logger);
    if (me) {
        fmi3FMUState s3 = NULL;
        fmi3Status ds = fmi3DeserializeFMUState(me, blob, n, &s3);
        CHECK(ds == fmi3Error || fmi3SetFMUState(me, s3) == fmi3Error,
              "a running Co-Simulation state refused by a Model Exchange instance");
        if (ds == fmi3OK) {
            fmi3Reset(me);
            fmi3FreeFMUState(me, &s3);
        }
        fmi3FreeInstance(me);
    }
    free(blob);
}

/* ---- Model Exchange ---- */
static void event_iteration(fmi3Instance c) {
    fmi3Boolean need = 1, term = 0, nom = 0, val = 0, ted = 0;
    fmi3Float64 next = 0;
    int rounds = 0;
    do {
        CHECK(fmi3UpdateDiscreteStates(c, &need, &term, &nom, &val, &ted, &next) == fmi3OK, "update");
        CHECK(!ted || isfinite(next), "a finite next event time");
    } while (need && ++rounds < 100);
    CHECK(!need && !term, "the event iteration ends");
}

static fmi3Instance me_start(const char *name) {
    fmi3Instance c = fmi3InstantiateModelExchange(name, token, "/tmp/", 0, verbose != 0, NULL, logger);
    CHECK(c != NULL, "instantiate for Model Exchange");
    init(c);
    event_iteration(c);
    CHECK(fmi3EnterContinuousTimeMode(c) == fmi3OK, "enter continuous-time mode");
    return c;
}

static void me_euler(fmi3Instance c, double *t, int n, fmi3Float64 *x, fmi3Float64 *dx, fmi3Float64 *z) {
    for (int i = 0; i < n; i++) {
        fmi3Boolean enter = 1, term = 1;
        CHECK(fmi3GetContinuousStates(c, x, me_nx) == fmi3OK, "states");
        CHECK(fmi3GetContinuousStateDerivatives(c, dx, me_nx) == fmi3OK, "derivatives");
        for (size_t k = 0; k < me_nx; k++) {
            CHECK(isfinite(dx[k]), "finite derivative %zu", k);
            x[k] += 1e-6 * dx[k];
        }
        *t += 1e-6;
        CHECK(fmi3SetTime(c, *t) == fmi3OK, "set time");
        CHECK(fmi3SetContinuousStates(c, x, me_nx) == fmi3OK, "set states");
        CHECK(fmi3GetEventIndicators(c, z, me_nz) == fmi3OK, "indicators");
        CHECK(fmi3CompletedIntegratorStep(c, fmi3True, &enter, &term) == fmi3OK && !term, "completed step");
    }
}

static void me_mode(void) {
    size_t n = (me_nx > me_nz ? me_nx : me_nz) + 2;
    fmi3Float64 *x = calloc(n, sizeof *x), *dx = calloc(n, sizeof *dx), *z = calloc(n, sizeof *z);
    fmi3Float64 *nom = calloc(n, sizeof *nom), *x_saved = calloc(n, sizeof *x_saved);
    fmi3Instance c = me_start("me");
    size_t cnt = 99;
    CHECK(fmi3GetNumberOfContinuousStates(c, &cnt) == fmi3OK && cnt == me_nx, "nx %zu (%zu)", me_nx, cnt);
    CHECK(fmi3GetNumberOfEventIndicators(c, &cnt) == fmi3OK && cnt == me_nz, "nz %zu (%zu)", me_nz, cnt);
    CHECK(fmi3GetNominalsOfContinuousStates(c, nom, me_nx) == fmi3OK, "nominals");
    double t = 0;
    me_euler(c, &t, 10, x, dx, z);
    if (have_time) {
        double tv = -1;
        CHECK(fmi3GetFloat64(c, &time_vr, 1, &tv, 1) == fmi3OK && tv == t, "time variable %g (%g)", t, tv);
    }
    if (have_indicator && me_nz > 0) {
        double zi = NAN;
        CHECK(fmi3GetFloat64(c, &indicator_vr, 1, &zi, 1) == fmi3OK && zi == z[0], "indicator variable %g (%g)",
              z[0], zi);
    }
    CHECK(fmi3EnterEventMode(c) == fmi3OK, "enter event mode");
    event_iteration(c);
    CHECK(fmi3EnterContinuousTimeMode(c) == fmi3OK, "continuous-time mode again");
    fmi3Float64 seed = 1.0, dd = NAN, ad = NAN;
    CHECK(fmi3GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &seed, 1, &dd, 1) == fmi3OK &&
              isfinite(dd), "directional derivative");
    CHECK(fmi3GetAdjointDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &seed, 1, &ad, 1) == fmi3OK && ad == dd,
          "adjoint derivative %g = %g", ad, dd);
    fmi3Float64 y;
    CHECK(fmi3GetFloat64(c, &out_vr, 1, &y, 1) == fmi3OK && isfinite(y), "an output");
    CHECK(fmi3GetFloat64(c, &me_der_vr, 1, &y, 1) == fmi3OK && isfinite(y), "a derivative variable");
    fmi3FMUState s = NULL, s2 = NULL;
    CHECK(fmi3GetFMUState(c, &s) == fmi3OK, "get state");
    CHECK(fmi3GetContinuousStates(c, x_saved, me_nx) == fmi3OK, "states at the saved state");
    size_t sz = 0;
    CHECK(fmi3SerializedFMUStateSize(c, s, &sz) == fmi3OK && sz > 0, "state size");
    fmi3Byte *blob = malloc(sz);
    CHECK(fmi3SerializeFMUState(c, s, blob, sz) == fmi3OK, "serialize");
    CHECK(fmi3DeserializeFMUState(c, blob, sz, &s2) == fmi3OK, "deserialize");
    me_euler(c, &t, 5, x, dx, z);
    CHECK(fmi3SetFMUState(c, s2) == fmi3OK, "restore");
    CHECK(fmi3GetContinuousStates(c, x, me_nx) == fmi3OK && memcmp(x, x_saved, me_nx * sizeof *x) == 0,
          "the restored states are the saved ones");
    me_euler(c, &t, 2, x, dx, z);
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && fmi3FreeFMUState(c, &s2) == fmi3OK, "free states");
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate");
    fmi3FreeInstance(c);

    /* Abuse, each refused with fmi3Error, each on its own instance. */
    size_t huge = (size_t)1 << 40;
    fmi3Float64 nan = NAN, inf = INFINITY;
    fmi3Boolean b1, b2;
#define ME_REFUSES(call, ...)                      \
    c = me_start("me-abuse");                      \
    CHECK((call) == fmi3Error, __VA_ARGS__);       \
    fmi3FreeInstance(c);
    ME_REFUSES(fmi3SetContinuousStates(c, x, huge), "huge nx");
    if (me_nx) { ME_REFUSES(fmi3GetContinuousStateDerivatives(c, NULL, me_nx), "NULL derivatives"); }
    ME_REFUSES(fmi3GetContinuousStateDerivatives(c, dx, SIZE_MAX), "SIZE_MAX nx");
    ME_REFUSES(fmi3GetContinuousStateDerivatives(c, dx, me_nx + 1), "nx + 1 derivatives");
    ME_REFUSES(fmi3GetEventIndicators(c, z, me_nz + 1), "nz + 1");
    ME_REFUSES(fmi3GetContinuousStates(c, x, me_nx + 1), "nx + 1");
    if (me_nx) { ME_REFUSES(fmi3GetContinuousStates(c, x, me_nx - 1), "nx - 1"); }
    ME_REFUSES(fmi3GetNominalsOfContinuousStates(c, nom, huge), "huge nominals");
    ME_REFUSES(fmi3CompletedIntegratorStep(c, fmi3True, NULL, NULL), "NULL completed-step flags");
    ME_REFUSES(fmi3GetNumberOfContinuousStates(c, NULL), "NULL count");
    ME_REFUSES(fmi3SetTime(c, nan), "NaN time");
    ME_REFUSES(fmi3SetTime(c, inf), "infinite time");
    c = me_start("me-abuse");
    CHECK(fmi3GetContinuousStates(c, x, me_nx) == fmi3OK, "states");
    if (me_nx) {
        x[0] = inf;
        CHECK(fmi3SetContinuousStates(c, x, me_nx) == fmi3Error, "an infinite state");
        x[0] = nan;
        CHECK(fmi3Reset(c) == fmi3OK, "reset");
        fmi3FreeInstance(c);
        c = me_start("me-abuse");
        CHECK(fmi3SetContinuousStates(c, x, me_nx) == fmi3Error, "a NaN state");
    }
    fmi3FreeInstance(c);
    ME_REFUSES(fmi3GetDirectionalDerivative(c, &me_der_vr, huge, &me_state_vr, 1, &seed, 1, &dd, 1),
               "huge nUnknowns");
    ME_REFUSES(fmi3GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &nan, 1, &dd, 1), "NaN seed");
    ME_REFUSES(fmi3GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &seed, 2, &dd, 1), "nSeed 2");
    ME_REFUSES(fmi3GetDirectionalDerivative(c, &me_der_vr, 1, &me_state_vr, 1, &seed, 1, &dd, huge),
               "huge nSensitivity");
    ME_REFUSES(fmi3GetAdjointDerivative(c, &me_der_vr, 1, &me_state_vr, huge, &seed, 1, &dd, 1), "huge nKnowns");
    fmi3ValueReference unknown = 0xFFFFFFu;
    ME_REFUSES(fmi3GetDirectionalDerivative(c, &unknown, 1, &me_state_vr, 1, &seed, 1, &dd, 1),
               "an unknown unknown");
    if (have_time) {
        ME_REFUSES(fmi3GetDirectionalDerivative(c, &me_der_vr, 1, &time_vr, 1, &seed, 1, &dd, 1),
                   "the time as a known");
        c = me_start("me-abuse");
        log_mark();
        CHECK(fmi3SetFloat64(c, &time_vr, 1, &seed, 1) == fmi3Error, "set the time variable");
        fmi3FreeInstance(c);
    }
    if (have_indicator) {
        c = me_start("me-abuse");
        log_mark();
        CHECK(fmi3SetFloat64(c, &indicator_vr, 1, &seed, 1) == fmi3Error, "set an event indicator");
        CHECK(logged("event indicator"), "the message says so: %s", log_text);
        fmi3FreeInstance(c);
    }
    ME_REFUSES(step(c, 0, 1e-4, NULL, NULL), "fmi3DoStep on a Model Exchange instance");
    ME_REFUSES(fmi3EnterStepMode(c), "fmi3EnterStepMode on a Model Exchange instance");
    fmi3Float64 dy;
    fmi3Int32 ord = 1;
    c = me_start("me-abuse");
    CHECK(valid(fmi3GetOutputDerivatives(c, &out_vr, 1, &ord, &dy, 1)), "fmi3GetOutputDerivatives on ME returns");
    fmi3FreeInstance(c);
    ME_REFUSES(fmi3UpdateDiscreteStates(c, &b1, &b2, &b1, &b2, &b1, &dy), "update in continuous-time mode");
    ME_REFUSES(fmi3EnterContinuousTimeMode(c), "continuous-time mode twice");
    c = me_start("me-abuse");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3EnterEventMode(c) == fmi3Error, "event mode when instantiated");
    CHECK(fmi3Reset(c) == fmi3OK, "reset after an error");
    CHECK(fmi3SetTime(c, 0.0) == fmi3Error, "fmi3SetTime when instantiated");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    enter_init(c);
    CHECK(fmi3EnterContinuousTimeMode(c) == fmi3Error, "continuous-time mode from initialization");
    fmi3FreeInstance(c);
    /* A running Model Exchange state refused by a Co-Simulation instance. */
    fmi3Instance cs = cs_new("cs", 0, 0, NULL, NULL);
    init(cs);
    fmi3FMUState s3 = NULL;
    fmi3Status ds = fmi3DeserializeFMUState(cs, blob, sz, &s3);
    CHECK(ds == fmi3Error || fmi3SetFMUState(cs, s3) == fmi3Error,
          "a running Model Exchange state refused by a Co-Simulation instance");
    if (ds == fmi3OK) fmi3FreeFMUState(cs, &s3);
    CHECK(fmi3Reset(cs) == fmi3OK, "reset after the refusal");
    fmi3FreeInstance(cs);
    free(blob);
    free(x), free(dx), free(z), free(nom), free(x_saved);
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

/* "A=B=C=D" split at '=' into up to 4 fields; returns their count. */
static int fields(char *s, char **out, int max) {
    int n = 0;
    while (n < max) {
        out[n++] = s;
        char *e = strchr(s, '=');
        if (!e) break;
        *e = 0;
        s = e + 1;
    }
    return n;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s LIB TOKEN lifecycle|abuse|me|cycles N [options]\n", argv[0]);
        return 2;
    }
    token = argv[2];
    for (int a = 4; a + 1 < argc; a++) {
        const char *o = argv[a];
        char *v = argv[a + 1];
        char *f[4];
        if (o[0] != '-') continue;
        a++;
        if (strcmp(o, "--in") == 0 && n_in < 16 && fields(v, f, 3) == 3) {
            in_vr[n_in] = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            in_value[n_in] = strtod(f[1], NULL);
            snprintf(in_name[n_in], sizeof in_name[n_in], "%s", f[2]);
            n_in++;
        } else if (strcmp(o, "--out") == 0) {
            out_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--range") == 0 && fields(v, f, 4) == 4) {
            have_range = 1;
            range_vr = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            range_min = strtod(f[1], NULL);
            range_max = strtod(f[2], NULL);
            snprintf(range_name, sizeof range_name, "%s", f[3]);
        } else if (strcmp(o, "--array") == 0 && fields(v, f, 3) == 3) {
            have_array = 1;
            array_vr = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            array_n = strtoul(f[1], NULL, 10);
            snprintf(array_name, sizeof array_name, "%s", f[2]);
        } else if (strcmp(o, "--enum") == 0 && fields(v, f, 2) == 2) {
            have_enum = 1;
            enum_vr = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            snprintf(enum_name, sizeof enum_name, "%s", f[1]);
        } else if (strcmp(o, "--int32") == 0) {
            have_int32 = 1, int32_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--bool") == 0) {
            have_bool = 1, bool_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--string") == 0) {
            have_string = 1, string_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--nx") == 0) {
            me_nx = strtoul(v, NULL, 10);
        } else if (strcmp(o, "--nz") == 0) {
            me_nz = strtoul(v, NULL, 10);
        } else if (strcmp(o, "--der") == 0) {
            me_der_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--state") == 0) {
            me_state_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--indicator") == 0) {
            have_indicator = 1, indicator_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--time") == 0) {
            have_time = 1, time_vr = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--enum-set") == 0 && n_par < 32 && fields(v, f, 3) == 3) {
            par_vr[n_par] = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            par_n[n_par] = strtoul(f[1], NULL, 10);
            if (par_n[n_par] > 64) par_n[n_par] = 64;
            par_value[n_par] = strtod(f[2], NULL);
            par_kind[n_par++] = 'e';
        } else if ((strcmp(o, "--real") == 0 || strcmp(o, "--int") == 0 || strcmp(o, "--bool-par") == 0) &&
                   n_par < 32 && fields(v, f, 2) == 2) {
            par_vr[n_par] = (fmi3ValueReference)strtoul(f[0], NULL, 10);
            par_value[n_par] = strtod(f[1], NULL);
            par_kind[n_par++] = o[2] == 'r' ? 'r' : o[2] == 'i' ? 'i' : 'b';
        } else {
            a--; /* an option without a value */
        }
    }
    verbose = getenv("HOSTILE_VERBOSE") != NULL;
    int unload = 1;
    for (int a = 4; a < argc; a++) unload &= strcmp(argv[a], "--no-unload") != 0;
    if (strcmp(argv[3], "cycles") == 0) {
        int n = argc > 4 ? atoi(argv[4]) : 1000;
        long at10 = 0;
        for (int i = 0; i < n; i++) {
            void *h = load(argv[1]);
            fmi3Instance c = cs_new("cycle", 0, 0, NULL, NULL);
            init(c);
            step(c, 0, 1e-4, NULL, NULL);
            fmi3FreeInstance(c);
            dlclose(h);
            if (i + 1 == n / 10) at10 = rss_kb();
        }
        printf("rss_kb_after_10pct %ld\nrss_kb_end %ld\n", at10, rss_kb());
        return failures ? 1 : 0;
    }
    void *h = load(argv[1]);
    if (strcmp(argv[3], "lifecycle") == 0)
        lifecycle();
    else if (strcmp(argv[3], "abuse") == 0)
        abuse();
    else if (strcmp(argv[3], "me") == 0)
        me_mode();
    else {
        fprintf(stderr, "unknown mode %s\n", argv[3]);
        return 2;
    }
    if (unload) dlclose(h);
    printf("%s: %d failures\n", argv[3], failures);
    printf("%s: %d naming failures\n", argv[3], naming_failures);
    return failures ? 1 : 0;
}
