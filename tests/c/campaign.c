/* A generic hostile FMI 2.0 Co-Simulation and Model Exchange master: a test campaign derived
 * from the FMU's own modelDescription.xml, so a new FMU (or a new variable) is covered the day
 * it lands.
 *
 *   campaign DIR [options]       DIR: an extracted FMU (DIR/modelDescription.xml,
 *                                DIR/binaries/linux64/<modelIdentifier>.so, DIR/resources)
 *
 * Categories (each case runs in its own forked child, so a crash does not end the campaign):
 *   regression  a static table of {model, variable, value} that once hung or returned fmi2Fatal
 *               (`regressions[]` below: add a line to add a case)
 *   extremes    every settable variable alone at each extreme value (0, -0, denormals, 1e300,
 *               DBL_MAX, NaN, inf, declared min/max and the next double beyond, INT_MIN, ...),
 *               and the derivatives (orders 1, 2) of every Real input at the Real extremes
 *   steps       fmi2DoStep with hostile step sizes and communication points
 *   pointers    NULL arrays, huge n, invalid references, NULL state pointers, bad instantiation
 *   states      every FMI function in every state (instantiated, initialization mode, step
 *               mode, terminated, error): a call the standard forbids must return fmi2Error
 *   bitflips    single-bit flips of a serialized FMU state, deserialized and stepped
 *   random      seeded random call sequences over the whole API (reproducible: --replay SEED)
 *
 * Model Exchange, when the FMU declares <ModelExchange> (nx = the length of <Derivatives>, the
 * states named by their `derivative` attributes; ni = numberOfEventIndicators):
 *   me-states   every function (the ME ones, the common ones, the Co-Simulation ones) in every
 *               ME state (instantiated, initialization, event, continuous-time, terminated,
 *               error); a call the ME state machine forbids must return fmi2Error, an FMU state
 *               of the instance must be taken, restored, (de)serialized outside the error state
 *   me-values   fmi2SetContinuousStates with NaN, +-inf, +-1e300, DBL_MAX, 5e-324 in each state
 *               slot, fmi2SetTime with NaN, +-inf, -1e300, DBL_MAX, before startTime, ...; then
 *               the derivatives, indicators and every variable read, the event iteration and an
 *               Euler step
 *   me-pointers NULL, 2^40, SIZE_MAX, nx+1, nx-1 lengths of every array function; NULL
 *               eventInfo and step flags; directional derivatives with huge counts, bad value
 *               references, knowns and unknowns of the wrong kind, NaN/inf/1e300 seeds
 *   me-cross    every ME function on a Co-Simulation instance; FMU states across the
 *               interfaces (a running ME state refused by a CS instance and vice versa)
 *   me-random   seeded random ME sequences (SetTime forward, SetContinuousStates near the
 *               current states, derivatives, indicators, event mode, the event iteration, ...)
 *   me-euler    a master integrating with explicit Euler (h = 1e-6, 1e-5, 1e-4 s) through the
 *               state and time events, inputs pushed both ways or the states negated: every
 *               call returns
 * In the ME categories fmi2Discard and fmi2Error must come with a log message; a value
 * returned with fmi2OK (derivatives, indicators, states, nominals, outputs) must be finite.
 *
 * Oracle: no hang (watchdog per call, outer timeout per case), no crash, no fmi2Fatal, no status
 * outside 0..4, no non-finite Real returned with fmi2OK/fmi2Warning after a call that returned
 * fmi2OK/fmi2Warning, no outputs refused after such a call, fmi2Error where the standard says
 * so. Each failure is printed as "FAIL <model> <category> <case>: <what>" with the call sequence
 * that reproduces it and the FMU's last logged message.
 *
 * Options:
 *   --cases N        bound on the extremes cases (default 4000; every variable keeps its most
 *                    dangerous values: 1e300, DBL_MAX, 5e-324, NaN); regression always runs
 *   --full           every extremes case, every bit of a serialized state of up to 64 kbit
 *                    (else 10000 flips), 5000 random sequences (and 5000 ME ones)
 *   --category NAME  run one category (regression, extremes, steps, pointers, states,
 *                    bitflips, random, me-states, me-values, me-pointers, me-cross, me-random,
 *                    me-euler); without it all run (regression also runs with --category
 *                    extremes)
 *   --seed S         seed of the subsampling, the bit flips and the random sequences
 *   --only VARNAME   extremes and regression of this variable only
 *   --base NAME=VALUE  (repeatable) set on every instance right after instantiation: the
 *                    campaign runs from that configuration (e.g. the TLM couplings)
 *   --sequences N    random sequences (default 100, each up to 40 calls)
 *   --replay SEED    run the one random sequence with this (printed) sequence seed (with
 *                    --category me-random: the ME one)
 *   --flips N        random bit flips (default 300; plus every bit of the first 32 bytes)
 *   --watchdog S     per-call watchdog in seconds (default 10; 0: none)
 *   --timeout S      outer per-case timeout in seconds (default 120, then SIGKILL)
 *   --jobs N         cases run in parallel (default 1)
 *   --list           print the variable table read from modelDescription.xml and exit
 *   --verbose        print the FMU's log messages to stderr
 *   --trace          print the call sequence of every case, passed ones too
 *   --lifecycle      no forking: one short ordinary lifecycle, for valgrind memcheck
 *   --lifecycle-me   the same for Model Exchange (event iteration, Euler steps, directional
 *                    derivatives, FMU states)
 *   --me-base NAME=VALUE  (repeatable) set on every ME instance after --base (a configuration
 *                    that is an ODE with events, e.g. no wave shafts)
 *   --me-euler-base NAME=VALUE  (repeatable) on top of that in the me-euler runs only
 *   --me-sequences N random ME sequences (default 100, each up to 60 calls; --full 5000)
 *   --me-euler-steps N  bound on the steps of each me-euler run (default 10000; --full 100000)
 *
 * Exit status: 0 when there is no failure, 1 when there is one, 2 on a usage or setup error.
 *
 *   gcc -O1 -g -Wall -Wextra -Werror -o campaign tests/c/campaign.c -ldl -lm
 */
#define _GNU_SOURCE
#include <ctype.h>
#include <dlfcn.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* ------------------------------------------------------------------------------------------ */
/* FMI 2.0 types and functions                                                                 */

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
enum { fmi2ModelExchange, fmi2CoSimulation };
enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated };

typedef struct {
    void (*logger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

/* The FMI functions, looked up by name (the same table as tests/c/hostile_master.c). */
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
#define TABLE_SIZE(a) ((int)(sizeof(a) / sizeof((a)[0])))
FMI_FUNCS(DECLARE)

/* Model Exchange (FMI 2.0 section 3): looked up only when the FMU declares <ModelExchange>. */
typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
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

/* ------------------------------------------------------------------------------------------ */
/* Options                                                                                     */

static const char *fmu_dir;
static int opt_full = 0, opt_cases = 4000, opt_sequences = 100, opt_flips = 300;
static int opt_watchdog = 10, opt_watchdog_set = 0, opt_timeout = 120, opt_jobs = 1;
static int opt_trace = 0, opt_verbose = 0, opt_lifecycle = 0, opt_list = 0, opt_have_replay = 0;
static int opt_lifecycle_me = 0, opt_me_sequences = 100, opt_me_euler_steps = 10000;
static uint64_t opt_seed = 1, opt_replay = 0;
static const char *opt_category = NULL, *opt_only = NULL;
/* --base NAME=VALUE (repeatable): a start configuration set right after every instantiation
 * (e.g. every flange coupling in TLM mode), so each case runs from it. */
#define MAX_BASE 64
static const char *base_arg[MAX_BASE];
static int n_base = 0;
/* --me-base NAME=VALUE (repeatable): set on every Model Exchange instance after --base (a
 * configuration that is an ODE, e.g. no wave shafts); the Co-Simulation cases ignore it. */
static const char *me_base_arg[MAX_BASE];
static int n_me_base = 0;
/* --me-euler-base NAME=VALUE (repeatable): set on top of that for the me-euler runs only (e.g. a
 * backlash, so that the explicit Euler master runs through contact events). */
static const char *me_euler_base_arg[MAX_BASE];
static int n_me_euler_base = 0;

/* ------------------------------------------------------------------------------------------ */
/* The variable table, from modelDescription.xml                                               */

enum { T_REAL, T_INTEGER, T_BOOLEAN, T_STRING, T_ENUM, NTYPES };
static const char *type_names[] = {"Real", "Integer", "Boolean", "String", "Enumeration"};
enum { C_PARAMETER, C_CALCULATED, C_INPUT, C_OUTPUT, C_LOCAL, C_INDEPENDENT };
static const char *causality_names[] = {"parameter", "calculatedParameter", "input",
                                        "output", "local", "independent"};
enum { V_CONSTANT, V_FIXED, V_TUNABLE, V_DISCRETE, V_CONTINUOUS };
static const char *variability_names[] = {"constant", "fixed", "tunable", "discrete",
                                          "continuous"};
enum { I_NONE, I_EXACT, I_APPROX, I_CALCULATED };

typedef struct {
    char *name;
    fmi2ValueReference vr;
    int type, causality, variability, initial;
    int has_start, has_min, has_max;
    double start, min, max;
    char *start_str;
    int xml_index;  /* 1-based position among the ScalarVariables (ModelStructure indices) */
    int derivative; /* <Real derivative="i">: the xml_index of the state it is the derivative of */
} Var;

static Var *vars;
static int nvars, cap_vars;
static char *md_guid, *md_id, *md_name;
static int cap_dirder, cap_async, cap_getset, cap_serialize;
/* Model Exchange: <ModelExchange> and its capability flags, numberOfEventIndicators, and the
 * continuous states in the order of <Derivatives> (their value references and those of the
 * derivatives). */
static int has_me, me_cap_dirder, me_cap_getset, me_cap_serialize;
static char *me_id;
static int md_nz;
static int me_nx;
static fmi2ValueReference *me_xvr, *me_dvr;
static int *der_xml, n_der_xml, cap_der_xml, n_sv_xml, in_derivatives;

/* Per access class (Real, Integer incl. Enumeration, Boolean, String): the variables. */
static int ncls[4];
static int *cidx[4];                 /* variable indices, model order */
static fmi2ValueReference *cvr[4];   /* their value references */
static int *csorted[4];              /* indices sorted by value reference */
static fmi2ValueReference nvars_vr;  /* one past the highest value reference of any type */
static int other_type_vr_ok[4];
static fmi2ValueReference other_type_vr[4]; /* a reference of another type only */

static int cls_of(const Var *v) { return v->type == T_ENUM ? T_INTEGER : v->type; }

static int settable(const Var *v) {
    return (v->causality == C_PARAMETER &&
            (v->variability == V_FIXED || v->variability == V_TUNABLE)) ||
           v->causality == C_INPUT;
}

static int settable_in_step(const Var *v) {
    return v->causality == C_INPUT ||
           (v->causality == C_PARAMETER && v->variability == V_TUNABLE);
}

static char *xstrdup(const char *s) {
    char *r = strdup(s ? s : "");
    if (!r) {
        perror("strdup");
        exit(2);
    }
    return r;
}

static char *read_text(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    size_t r;
    while (b && (r = fread(b + n, 1, cap - n, f)) > 0) {
        n += r;
        if (n == cap) {
            char *nb2 = realloc(b, 2 * cap + 1);
            if (!nb2) {
                free(b);
                b = NULL;
                break;
            }
            b = nb2;
            cap *= 2;
        }
    }
    fclose(f);
    if (!b) return NULL;
    b[n] = 0;
    if (len) *len = n;
    return b;
}

static void put_utf8(char *out, size_t *o, unsigned long cp) {
    if (cp < 0x80) {
        out[(*o)++] = (char)cp;
    } else if (cp < 0x800) {
        out[(*o)++] = (char)(0xC0 | (cp >> 6));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out[(*o)++] = (char)(0xE0 | (cp >> 12));
        out[(*o)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    } else {
        out[(*o)++] = (char)(0xF0 | ((cp >> 18) & 0x07));
        out[(*o)++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[(*o)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    }
}

/* An attribute value with the XML entities decoded (never longer than the encoded text). */
static char *xml_decode(const char *s, size_t n) {
    static const struct { const char *e; char c; } named[] = {
        {"&quot;", '"'}, {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&apos;", '\''}};
    char *out = malloc(n + 1);
    if (!out) exit(2);
    size_t o = 0, i = 0;
    while (i < n) {
        if (s[i] == '&') {
            const char *semi = memchr(s + i, ';', n - i);
            size_t len = semi ? (size_t)(semi - (s + i)) + 1 : 0;
            int done = 0;
            for (size_t k = 0; semi && k < sizeof named / sizeof named[0]; k++) {
                if (len == strlen(named[k].e) && memcmp(s + i, named[k].e, len) == 0) {
                    out[o++] = named[k].c;
                    i += len;
                    done = 1;
                    break;
                }
            }
            if (!done && semi && len >= 4 && len <= 12 && s[i + 1] == '#') {
                int hex = s[i + 2] == 'x' || s[i + 2] == 'X';
                char num[16];
                size_t dl = len - 3 - (size_t)hex;
                memcpy(num, s + i + 2 + hex, dl);
                num[dl] = 0;
                char *end;
                unsigned long cp = strtoul(num, &end, hex ? 16 : 10);
                if (*end == 0 && dl > 0 && cp > 0 && cp <= 0x10FFFF) {
                    put_utf8(out, &o, cp);
                    i += len;
                    done = 1;
                }
            }
            if (done) continue;
        }
        out[o++] = s[i++];
    }
    out[o] = 0;
    return out;
}

typedef struct {
    char *k, *v;
} Attr;

static const char *attr(const Attr *a, int na, const char *k) {
    for (int i = 0; i < na; i++)
        if (strcmp(a[i].k, k) == 0) return a[i].v;
    return NULL;
}

static int lookup_name(const char *s, const char *const *names, int n, int dflt) {
    if (!s) return dflt;
    for (int i = 0; i < n; i++)
        if (strcmp(s, names[i]) == 0) return i;
    return dflt;
}

static int is_true(const char *s) { return s && (strcmp(s, "true") == 0 || strcmp(s, "1") == 0); }

static int parse_double(const char *s, double *x) {
    if (!s) return 0;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s) return 0;
    while (isspace((unsigned char)*end)) end++;
    if (*end) return 0;
    *x = v;
    return 1;
}

static void handle_tag(const char *name, const Attr *a, int na, int selfclose, int *in_sv) {
    if (strcmp(name, "fmiModelDescription") == 0) {
        if (attr(a, na, "guid")) md_guid = xstrdup(attr(a, na, "guid"));
        if (attr(a, na, "modelName")) md_name = xstrdup(attr(a, na, "modelName"));
        if (attr(a, na, "numberOfEventIndicators")) md_nz = atoi(attr(a, na, "numberOfEventIndicators"));
    } else if (strcmp(name, "ModelExchange") == 0) {
        has_me = 1;
        if (attr(a, na, "modelIdentifier")) me_id = xstrdup(attr(a, na, "modelIdentifier"));
        me_cap_dirder = is_true(attr(a, na, "providesDirectionalDerivative"));
        me_cap_getset = is_true(attr(a, na, "canGetAndSetFMUstate"));
        me_cap_serialize = is_true(attr(a, na, "canSerializeFMUstate"));
    } else if (strcmp(name, "Derivatives") == 0) {
        in_derivatives = !selfclose;
    } else if (strcmp(name, "Unknown") == 0 && in_derivatives) {
        const char *ix = attr(a, na, "index");
        if (ix) {
            if (n_der_xml == cap_der_xml) {
                cap_der_xml = cap_der_xml ? 2 * cap_der_xml : 64;
                der_xml = realloc(der_xml, (size_t)cap_der_xml * sizeof *der_xml);
                if (!der_xml) exit(2);
            }
            der_xml[n_der_xml++] = atoi(ix);
        }
    } else if (strcmp(name, "CoSimulation") == 0) {
        if (attr(a, na, "modelIdentifier")) md_id = xstrdup(attr(a, na, "modelIdentifier"));
        cap_dirder = is_true(attr(a, na, "providesDirectionalDerivative"));
        cap_async = is_true(attr(a, na, "canRunAsynchronuously"));
        cap_getset = is_true(attr(a, na, "canGetAndSetFMUstate"));
        cap_serialize = is_true(attr(a, na, "canSerializeFMUstate"));
    } else if (strcmp(name, "ScalarVariable") == 0) {
        if (nvars == cap_vars) {
            cap_vars = cap_vars ? 2 * cap_vars : 256;
            vars = realloc(vars, (size_t)cap_vars * sizeof *vars);
            if (!vars) exit(2);
        }
        Var *v = &vars[nvars++];
        memset(v, 0, sizeof *v);
        v->name = xstrdup(attr(a, na, "name"));
        const char *vr = attr(a, na, "valueReference");
        v->vr = vr ? (fmi2ValueReference)strtoul(vr, NULL, 10) : 0;
        v->causality = lookup_name(attr(a, na, "causality"), causality_names, 6, C_LOCAL);
        v->variability =
            lookup_name(attr(a, na, "variability"), variability_names, 5, V_CONTINUOUS);
        static const char *const initial_names[] = {"", "exact", "approx", "calculated"};
        v->initial = lookup_name(attr(a, na, "initial"), initial_names, 4, I_NONE);
        v->type = -1;
        v->xml_index = ++n_sv_xml;
        *in_sv = !selfclose;
    } else if (*in_sv && nvars > 0 && vars[nvars - 1].type < 0) {
        int t = lookup_name(name, type_names, NTYPES, -1);
        if (t < 0) return;
        Var *v = &vars[nvars - 1];
        v->type = t;
        const char *s = attr(a, na, "start");
        if (t == T_STRING) {
            v->has_start = s != NULL;
            v->start_str = xstrdup(s);
        } else if (t == T_BOOLEAN) {
            v->has_start = s != NULL;
            v->start = is_true(s);
        } else {
            v->has_start = parse_double(s, &v->start);
        }
        if (t == T_REAL && attr(a, na, "derivative")) v->derivative = atoi(attr(a, na, "derivative"));
        v->has_min = t != T_STRING && t != T_BOOLEAN && parse_double(attr(a, na, "min"), &v->min);
        v->has_max = t != T_STRING && t != T_BOOLEAN && parse_double(attr(a, na, "max"), &v->max);
    }
}

/* A small scanner: tags with attributes in any order ('...' or "..."), comments, processing
 * instructions, CDATA and DOCTYPE skipped, entities in attribute values decoded. */
static void parse_model_description(const char *xml) {
    const char *p = xml;
    int in_sv = 0;
    while ((p = strchr(p, '<')) != NULL) {
        const char *e;
        if (strncmp(p, "<!--", 4) == 0) {
            e = strstr(p + 4, "-->");
            if (!e) return;
            p = e + 3;
            continue;
        }
        if (strncmp(p, "<![CDATA[", 9) == 0) {
            e = strstr(p + 9, "]]>");
            if (!e) return;
            p = e + 3;
            continue;
        }
        if (p[1] == '?' || p[1] == '!') {
            e = strchr(p, '>');
            if (!e) return;
            p = e + 1;
            continue;
        }
        if (p[1] == '/') {
            const char *n = p + 2;
            e = n;
            while (*e && !isspace((unsigned char)*e) && *e != '>') e++;
            if ((size_t)(e - n) == strlen("ScalarVariable") && strncmp(n, "ScalarVariable", 14) == 0)
                in_sv = 0;
            if ((size_t)(e - n) == strlen("Derivatives") && strncmp(n, "Derivatives", 11) == 0)
                in_derivatives = 0;
            p = strchr(e, '>');
            if (!p) return;
            p++;
            continue;
        }
        p++;
        const char *n = p;
        while (*p && !isspace((unsigned char)*p) && *p != '/' && *p != '>') p++;
        char name[64];
        size_t nl = (size_t)(p - n) < sizeof name - 1 ? (size_t)(p - n) : sizeof name - 1;
        memcpy(name, n, nl);
        name[nl] = 0;
        Attr at[64];
        int na = 0, selfclose = 0, complete = 0;
        while (*p) {
            while (isspace((unsigned char)*p)) p++;
            if (*p == '/') {
                selfclose = 1;
                p++;
                continue;
            }
            if (*p == '>') {
                p++;
                complete = 1;
                break;
            }
            if (!*p) break;
            const char *k = p;
            while (*p && *p != '=' && !isspace((unsigned char)*p) && *p != '>' && *p != '/') p++;
            size_t kl = (size_t)(p - k);
            while (isspace((unsigned char)*p)) p++;
            if (*p != '=') {
                if (kl == 0 && *p) p++;
                continue;
            }
            p++;
            while (isspace((unsigned char)*p)) p++;
            char q = *p;
            if (q != '"' && q != '\'') continue;
            p++;
            const char *ve = strchr(p, q);
            if (!ve) break;
            if (na < 64) {
                at[na].k = malloc(kl + 1);
                if (!at[na].k) exit(2);
                memcpy(at[na].k, k, kl);
                at[na].k[kl] = 0;
                at[na].v = xml_decode(p, (size_t)(ve - p));
                na++;
            }
            p = ve + 1;
        }
        if (complete) handle_tag(name, at, na, selfclose, &in_sv);
        for (int i = 0; i < na; i++) {
            free(at[i].k);
            free(at[i].v);
        }
        if (!complete) return;
    }
}

static int by_vr(const void *a, const void *b) {
    fmi2ValueReference x = vars[*(const int *)a].vr, y = vars[*(const int *)b].vr;
    return x < y ? -1 : x > y;
}

static int find_vr(int cls, fmi2ValueReference vr) {
    int lo = 0, hi = ncls[cls] - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        fmi2ValueReference m = vars[csorted[cls][mid]].vr;
        if (m == vr) return csorted[cls][mid];
        if (m < vr) lo = mid + 1;
        else hi = mid - 1;
    }
    return -1;
}

static int find_name(const char *name) {
    for (int i = 0; i < nvars; i++)
        if (strcmp(vars[i].name, name) == 0) return i;
    return -1;
}

static void build_tables(void) {
    int k = 0;
    for (int i = 0; i < nvars; i++) {
        if (vars[i].type < 0) {
            fprintf(stderr, "campaign: variable %s has no type element, ignored\n", vars[i].name);
            free(vars[i].name);
            free(vars[i].start_str);
            continue;
        }
        vars[k++] = vars[i];
    }
    nvars = k;
    nvars_vr = 0;
    for (int c = 0; c < 4; c++) {
        ncls[c] = 0;
        cidx[c] = malloc(sizeof(int) * (size_t)(nvars + 1));
        cvr[c] = malloc(sizeof(fmi2ValueReference) * (size_t)(nvars + 1));
        csorted[c] = malloc(sizeof(int) * (size_t)(nvars + 1));
        if (!cidx[c] || !cvr[c] || !csorted[c]) exit(2);
    }
    for (int i = 0; i < nvars; i++) {
        int c = cls_of(&vars[i]);
        cidx[c][ncls[c]] = i;
        cvr[c][ncls[c]] = vars[i].vr;
        csorted[c][ncls[c]] = i;
        ncls[c]++;
        if (vars[i].vr >= nvars_vr) nvars_vr = vars[i].vr + 1;
    }
    for (int c = 0; c < 4; c++) qsort(csorted[c], (size_t)ncls[c], sizeof(int), by_vr);
    for (int c = 0; c < 4; c++) {
        other_type_vr_ok[c] = 0;
        for (int i = 0; i < nvars && !other_type_vr_ok[c]; i++)
            if (cls_of(&vars[i]) != c && find_vr(c, vars[i].vr) < 0) {
                other_type_vr_ok[c] = 1;
                other_type_vr[c] = vars[i].vr;
            }
    }
    /* The continuous states in the order of <Derivatives>: each entry is a derivative
     * variable whose `derivative` attribute names its state. */
    me_nx = 0;
    me_xvr = malloc(sizeof(fmi2ValueReference) * (size_t)(n_der_xml + 1));
    me_dvr = malloc(sizeof(fmi2ValueReference) * (size_t)(n_der_xml + 1));
    if (!me_xvr || !me_dvr) exit(2);
    for (int k = 0; k < n_der_xml; k++) {
        int d = -1, x = -1;
        for (int i = 0; i < nvars && d < 0; i++)
            if (vars[i].xml_index == der_xml[k]) d = i;
        for (int i = 0; d >= 0 && i < nvars && x < 0; i++)
            if (vars[d].derivative > 0 && vars[i].xml_index == vars[d].derivative) x = i;
        if (x < 0) {
            fprintf(stderr, "campaign: <Derivatives> entry index=%d is not the derivative of a variable\n",
                    der_xml[k]);
            exit(2);
        }
        me_dvr[me_nx] = vars[d].vr;
        me_xvr[me_nx] = vars[x].vr;
        me_nx++;
    }
}

static void free_tables(void) {
    for (int i = 0; i < nvars; i++) {
        free(vars[i].name);
        free(vars[i].start_str);
    }
    free(vars);
    for (int c = 0; c < 4; c++) {
        free(cidx[c]);
        free(cvr[c]);
        free(csorted[c]);
    }
    free(md_guid);
    free(md_id);
    free(md_name);
    free(me_id);
    free(me_xvr);
    free(me_dvr);
    free(der_xml);
}

/* A variable of the class, preferring (in order) the predicate's choices; -1 if none. */
static int first_var(int cls, int (*pred)(const Var *)) {
    for (int i = 0; i < ncls[cls]; i++)
        if (!pred || pred(&vars[cidx[cls][i]])) return cidx[cls][i];
    return -1;
}
static int is_input(const Var *v) { return v->causality == C_INPUT; }
static int is_output(const Var *v) { return v->causality == C_OUTPUT; }
static int is_fixed_par(const Var *v) {
    return v->causality == C_PARAMETER && v->variability == V_FIXED;
}
static int is_tunable_par(const Var *v) {
    return v->causality == C_PARAMETER && v->variability == V_TUNABLE;
}
static int is_param(const Var *v) { return v->causality == C_PARAMETER; }
static int is_plain_output(const Var *v) {
    return v->causality == C_OUTPUT && v->initial != I_EXACT && v->initial != I_APPROX;
}

/* Best variable to set (step-settable first, then any settable), to read (any). */
static int var_to_set(int cls) {
    int v = first_var(cls, settable_in_step);
    return v >= 0 ? v : first_var(cls, settable);
}

/* ------------------------------------------------------------------------------------------ */
/* Values                                                                                      */

typedef struct {
    int cls;
    double r;
    int i;
    const char *s;
} Value;

static char long_string[10001];
static const char *const str_extremes[] = {long_string, "does_not_exist.csv",
                                           "../../../../etc/passwd", ""};

static void shortest(char *b, size_t n, double x) {
    if (isnan(x)) {
        snprintf(b, n, "NaN");
        return;
    }
    for (int p = 1; p <= 17; p++) {
        snprintf(b, n, "%.*g", p, x);
        if (strtod(b, NULL) == x && (x != 0 || signbit(x) == signbit(strtod(b, NULL)))) return;
    }
}

static void value_label(char *b, size_t n, const Value *v) {
    switch (v->cls) {
    case T_REAL: shortest(b, n, v->r); break;
    case T_INTEGER: snprintf(b, n, "%d", v->i); break;
    case T_BOOLEAN: snprintf(b, n, "%d", v->i); break;
    default:
        if (!v->s) snprintf(b, n, "NULL");
        else if (strlen(v->s) > 40) snprintf(b, n, "\"<%zu characters>\"", strlen(v->s));
        else snprintf(b, n, "\"%s\"", v->s);
    }
}

static int same_value(const Value *a, const Value *b) {
    if (a->cls != b->cls) return 0;
    if (a->cls == T_REAL) return memcmp(&a->r, &b->r, sizeof a->r) == 0 || (isnan(a->r) && isnan(b->r));
    if (a->cls == T_STRING) return a->s == b->s || (a->s && b->s && strcmp(a->s, b->s) == 0);
    return a->i == b->i;
}

static int add_value(Value *out, int n, Value v) {
    for (int k = 0; k < n; k++)
        if (same_value(&out[k], &v)) return n;
    out[n] = v;
    return n + 1;
}

/* The extreme values of a variable, the most dangerous first (*nmand of them mandatory). */
static int extreme_values(const Var *v, Value *out, int *nmand) {
    int n = 0, c = cls_of(v);
    Value x = {c, 0, 0, NULL};
    if (c == T_REAL) {
        const double must[] = {1e300, DBL_MAX, 5e-324, NAN};
        const double rest[] = {0.0, -0.0, 1e-300, -1e-300, -1e300, -DBL_MAX, INFINITY, -INFINITY};
        for (size_t k = 0; k < 4; k++) x.r = must[k], n = add_value(out, n, x);
        *nmand = n;
        for (size_t k = 0; k < sizeof rest / sizeof rest[0]; k++) x.r = rest[k], n = add_value(out, n, x);
        if (v->has_min) {
            x.r = v->min, n = add_value(out, n, x);
            x.r = nextafter(v->min, -INFINITY), n = add_value(out, n, x);
        }
        if (v->has_max) {
            x.r = v->max, n = add_value(out, n, x);
            x.r = nextafter(v->max, INFINITY), n = add_value(out, n, x);
        }
    } else if (c == T_INTEGER) {
        x.i = INT_MAX, n = add_value(out, n, x);
        x.i = INT_MIN, n = add_value(out, n, x);
        *nmand = n;
        const int rest[] = {-1, 0, 1};
        for (size_t k = 0; k < 3; k++) x.i = rest[k], n = add_value(out, n, x);
        if (v->has_min && v->min >= INT_MIN && v->min <= INT_MAX) {
            x.i = (int)v->min, n = add_value(out, n, x);
            if (v->min > INT_MIN) x.i = (int)v->min - 1, n = add_value(out, n, x);
        }
        if (v->has_max && v->max >= INT_MIN && v->max <= INT_MAX) {
            x.i = (int)v->max, n = add_value(out, n, x);
            if (v->max < INT_MAX) x.i = (int)v->max + 1, n = add_value(out, n, x);
        }
    } else if (c == T_BOOLEAN) {
        const int all[] = {2, -1, 0, 1};
        for (size_t k = 0; k < 4; k++) x.i = all[k], n = add_value(out, n, x);
        *nmand = 2;
    } else {
        for (size_t k = 0; k < 4; k++) x.s = str_extremes[k], n = add_value(out, n, x);
        *nmand = 3;
    }
    return n;
}

/* ------------------------------------------------------------------------------------------ */
/* Deterministic pseudo-random numbers (splitmix64)                                            */

static uint64_t splitmix64(uint64_t *s) {
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
static uint64_t mix(uint64_t a, uint64_t b) {
    uint64_t s = a ^ (b * 0xd1342543de82ef95ULL);
    return splitmix64(&s);
}
static uint64_t rng;
static uint64_t rnd(uint64_t n) { return n ? splitmix64(&rng) % n : 0; }
static int chance(int percent) { return (int)rnd(100) < percent; }

/* ------------------------------------------------------------------------------------------ */
/* Per-case shared record: the child writes its trace and result here, the parent reads it.    */

enum { K_PASS, K_HANG, K_CRASH, K_FATAL, K_INVALID, K_NONFINITE, K_REFUSED, K_WRONG, K_BADVALUE,
       K_SETUP, NKINDS };
static const char *kind_names[] = {"pass", "hang", "crash", "fatal", "invalid-status",
                                   "non-finite", "refused", "wrong-status", "bad-value", "setup"};

#define TRACE_MAX (256 * 1024)
typedef struct {
    int kind;
    int in_call;
    int aux;           /* bitflips: 1 when fmi2DeSerializeFMUstate refused the blob */
    int aux_valid;
    unsigned long long calls;
    size_t trace_len;
    int truncated;
    unsigned long long logs; /* messages the FMU logged in this case */
    char what[4096];
    char lastlog[4096];
    char pending[4096];
    char trace[TRACE_MAX];
} Slot;

static Slot *cur;            /* the record of the running case (child) */
static int in_child = 0;
static int g_notrace = 0;    /* probing calls not traced */
static int g_readall = 0;    /* the read-all calls, shown short */
static fmi2Component g_c2 = NULL;
static const char *blob_label = "blob";

/* The reference serialized state: produced by a child, kept by the parent. */
static char *blob_shm;       /* shared: [size_t length][bytes] */
#define BLOB_MAX ((size_t)64 << 20)
static char *ref_blob;
static size_t ref_blob_len;

static void tr(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void tr(const char *fmt, ...) {
    if (!cur || cur->truncated) return;
    size_t room = TRACE_MAX - cur->trace_len;
    int w = -1;
    if (room > 128) {
        va_list ap;
        va_start(ap, fmt);
        w = vsnprintf(cur->trace + cur->trace_len, room, fmt, ap);
        va_end(ap);
        if (w < 0) return;
    }
    if (room <= 128 || (size_t)w >= room - 64) {
        cur->trace_len = TRACE_MAX - 64;
        cur->truncated = 1;
        strcpy(cur->trace + cur->trace_len, "\n    [trace truncated]\n");
        cur->trace_len += strlen(cur->trace + cur->trace_len);
    } else {
        cur->trace_len += (size_t)w;
    }
}

static const char *sname(fmi2Status s) {
    static char buf[8][32];
    static int k;
    switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending(invalid here)";
    default:
        k = (k + 1) % 8;
        snprintf(buf[k], sizeof buf[k], "invalid status %d", s);
        return buf[k];
    }
}

static void print_failure(const char *cat, const char *casename, const Slot *s);

static void fail(int kind, const char *fmt, ...) __attribute__((format(printf, 2, 3), noreturn));
static void fail(int kind, const char *fmt, ...) {
    alarm(0);
    if (cur->trace_len && cur->trace[cur->trace_len - 1] != '\n') tr("\n");
    cur->kind = kind;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cur->what, sizeof cur->what, fmt, ap);
    va_end(ap);
    if (!in_child) {
        print_failure("lifecycle", "ordinary lifecycle", cur);
        fflush(stdout);
        exit(1);
    }
    _exit(0);
}

static void logger(void *env, fmi2String name, fmi2Status st, fmi2String cat, fmi2String msg, ...) {
    (void)env;
    char text[3000];
    if (msg) {
        va_list ap;
        va_start(ap, msg);
        vsnprintf(text, sizeof text, msg, ap);
        va_end(ap);
    } else {
        snprintf(text, sizeof text, "(NULL message)");
    }
    if (cur) cur->logs++;
    if (cur)
        snprintf(cur->lastlog, sizeof cur->lastlog, "[%.100s %s %.60s] %s", name ? name : "NULL",
                 sname(st), cat ? cat : "NULL", text);
    if (opt_verbose)
        fprintf(stderr, "    log [%s %s %s] %s\n", name ? name : "NULL", sname(st), cat ? cat : "NULL",
                text);
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
static fmi2CallbackFunctions callbacks_no_logger = {NULL, calloc, free, NULL, NULL};
static fmi2CallbackFunctions callbacks_all_null = {NULL, NULL, NULL, NULL, NULL};
static char *resource_uri;

/* The watchdog: the child is stuck inside the FMU; record and leave. */
#define EXIT_HANG 71
static void append_raw(char *dst, size_t cap, const char *s) {
    size_t n = strlen(dst);
    while (*s && n + 1 < cap) dst[n++] = *s++;
    dst[n] = 0;
}
static void on_alarm(int sig) {
    (void)sig;
    if (cur) {
        char num[16];
        int w = opt_watchdog, k = 0;
        char tmp[16];
        do tmp[k++] = (char)('0' + w % 10), w /= 10;
        while (w && k < 15);
        for (int i = 0; i < k; i++) num[i] = tmp[k - 1 - i];
        num[k] = 0;
        cur->what[0] = 0;
        append_raw(cur->what, sizeof cur->what, "HANG: ");
        append_raw(cur->what, sizeof cur->what, cur->pending);
        append_raw(cur->what, sizeof cur->what, " did not return within ");
        append_raw(cur->what, sizeof cur->what, num);
        append_raw(cur->what, sizeof cur->what, " s");
        cur->kind = K_HANG;
        if (!in_child) {
            const char *m = cur->what;
            ssize_t r = write(1, m, strlen(m));
            r = write(1, "\n", 1);
            r = write(1, cur->trace, cur->trace_len);
            (void)r;
        }
    }
    _exit(EXIT_HANG);
}

/* ------------------------------------------------------------------------------------------ */
/* Formatting of arguments for the trace                                                       */

#define NFB 24
static char fbuf[NFB][2048];
static int fbi;
static char *fb(void) {
    fbi = (fbi + 1) % NFB;
    fbuf[fbi][0] = 0;
    return fbuf[fbi];
}

static void cat(char *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void cat(char *b, const char *fmt, ...) {
    size_t n = strlen(b);
    if (n >= 2047) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b + n, 2048 - n, fmt, ap);
    va_end(ap);
}

static const char *cn(fmi2Component c) { return c == NULL ? "NULL" : c == g_c2 ? "c2" : "c"; }

static const char *qs(const char *s) {
    char *b = fb();
    if (!s) return "NULL";
    size_t n = strlen(s);
    cat(b, "\"");
    for (size_t i = 0; i < n && i < 60; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '"' || ch == '\\') cat(b, "\\%c", ch);
        else if (ch < 32 || ch >= 127) cat(b, "\\x%02x", ch);
        else cat(b, "%c", ch);
    }
    cat(b, "\"");
    if (n > 60) cat(b, "...(%zu characters)", n);
    return b;
}

static const char *vr_label(int c, fmi2ValueReference vr) {
    char *b = fb();
    int i = c >= 0 ? find_vr(c, vr) : -1;
    if (i >= 0) snprintf(b, 2048, "%s(%u)", vars[i].name, vr);
    else snprintf(b, 2048, "#%u(invalid)", vr);
    return b;
}

static const char *vrs(int c, const fmi2ValueReference *vr, size_t n) {
    if (!vr) return "NULL";
    char *b = fb();
    if (g_readall) {
        snprintf(b, 2048, "<all %zu %s variables>", n, type_names[c]);
        return b;
    }
    cat(b, "[");
    size_t show = n > 16 ? 1 : n;
    for (size_t i = 0; i < show; i++) cat(b, "%s%s", i ? ", " : "", vr_label(c, vr[i]));
    if (n > 16) cat(b, ", ... (n = %zu)", n);
    cat(b, "]");
    return b;
}

static const char *reals(const fmi2Real *v, size_t n) {
    if (!v) return "NULL";
    char *b = fb();
    if (g_readall) return "values";
    cat(b, "[");
    size_t show = n > 16 ? 1 : n;
    for (size_t i = 0; i < show; i++) cat(b, "%s%.17g", i ? ", " : "", v[i]);
    if (n > 16) cat(b, ", ...");
    cat(b, "]");
    return b;
}

static const char *ints(const int *v, size_t n) {
    if (!v) return "NULL";
    char *b = fb();
    if (g_readall) return "values";
    cat(b, "[");
    size_t show = n > 16 ? 1 : n;
    for (size_t i = 0; i < show; i++) cat(b, "%s%d", i ? ", " : "", v[i]);
    if (n > 16) cat(b, ", ...");
    cat(b, "]");
    return b;
}

static const char *strs(const fmi2String *v, size_t n) {
    if (!v) return "NULL";
    char *b = fb();
    cat(b, "[");
    size_t show = n > 16 ? 1 : n;
    for (size_t i = 0; i < show; i++) cat(b, "%s%s", i ? ", " : "", qs(v[i]));
    if (n > 16) cat(b, ", ... (n = %zu)", n);
    cat(b, "]");
    return b;
}

static const char *state_arg(const fmi2FMUstate *s) {
    if (!s) return "NULL";
    return *s ? "&state" : "&state(=NULL)";
}

static const char *status_kind(int k) {
    static const char *names[] = {"fmi2DoStepStatus", "fmi2PendingStatus",
                                  "fmi2LastSuccessfulTime", "fmi2Terminated"};
    if (k >= 0 && k < 4) return names[k];
    char *b = fb();
    snprintf(b, 2048, "%d(invalid kind)", k);
    return b;
}

/* ------------------------------------------------------------------------------------------ */
/* The traced FMI calls: each is written to the trace with its arguments (before the call,     */
/* so a crash or hang shows it) and its status, under a watchdog.                              */

static unsigned long long g_log_mark; /* cur->logs when the last call began */
static void begin(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void begin(const char *fmt, ...) {
    g_log_mark = cur->logs;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cur->pending, sizeof cur->pending, fmt, ap);
    va_end(ap);
    cur->calls++;
    if (!g_notrace) tr("    %s", cur->pending);
    cur->in_call = 1;
    if (opt_watchdog > 0) alarm((unsigned)opt_watchdog);
}

static void end_plain(const char *result) {
    alarm(0);
    cur->in_call = 0;
    if (!g_notrace) tr(" -> %s\n", result);
}

static fmi2Status done(fmi2Status s) {
    alarm(0);
    cur->in_call = 0;
    if (!g_notrace) tr(" -> %s", sname(s));
    if (s < fmi2OK || s > fmi2Fatal)
        fail(K_INVALID, "%s returned an invalid status (%d)", cur->pending, s);
    if (s == fmi2Fatal) fail(K_FATAL, "%s returned fmi2Fatal", cur->pending);
    return s;
}

static fmi2Status fin(fmi2Status s) {
    s = done(s);
    if (!g_notrace) tr("\n");
    return s;
}

static int okish(fmi2Status s) { return s == fmi2OK || s == fmi2Warning; }

static const char *W_GetTypesPlatform(void) {
    begin("fmi2GetTypesPlatform()");
    const char *r = fmi2GetTypesPlatform();
    end_plain(qs(r));
    return r;
}
static const char *W_GetVersion(void) {
    begin("fmi2GetVersion()");
    const char *r = fmi2GetVersion();
    end_plain(qs(r));
    return r;
}
static fmi2Component W_Instantiate(const char *name, int type, const char *guid, const char *res,
                                   const fmi2CallbackFunctions *cb, int visible, int logging) {
    const char *cbn = cb == NULL                  ? "NULL"
                      : cb == &callbacks          ? "&callbacks"
                      : cb == &callbacks_no_logger ? "&{logger=NULL, calloc, free}"
                                                  : "&{all NULL}";
    const char *tn = type == fmi2CoSimulation    ? "fmi2CoSimulation"
                     : type == fmi2ModelExchange ? "fmi2ModelExchange"
                                                 : "invalid fmi2Type";
    begin("fmi2Instantiate(%s, %s(%d), %s, %s, %s, visible=%d, loggingOn=%d)", qs(name), tn, type,
          qs(guid), qs(res), cbn, visible, logging);
    fmi2Component c = fmi2Instantiate(name, type, guid, res, cb, visible, logging);
    end_plain(c ? "instance" : "NULL");
    return c;
}
static void W_FreeInstance(fmi2Component c) {
    begin("fmi2FreeInstance(%s)", cn(c));
    fmi2FreeInstance(c);
    end_plain("(void)");
}
static fmi2Status W_SetDebugLogging(fmi2Component c, int on, size_t n, const fmi2String *cats) {
    begin("fmi2SetDebugLogging(%s, %d, %zu, %s)", cn(c), on, n, strs(cats, n));
    return fin(fmi2SetDebugLogging(c, on, n, cats));
}
static fmi2Status W_SetupExperiment(fmi2Component c, int tolDef, double tol, double t0, int stopDef,
                                    double stop) {
    begin("fmi2SetupExperiment(%s, %d, %.17g, %.17g, %d, %.17g)", cn(c), tolDef, tol, t0, stopDef,
          stop);
    return fin(fmi2SetupExperiment(c, tolDef, tol, t0, stopDef, stop));
}
static fmi2Status W_EnterInitializationMode(fmi2Component c) {
    begin("fmi2EnterInitializationMode(%s)", cn(c));
    return fin(fmi2EnterInitializationMode(c));
}
static fmi2Status W_ExitInitializationMode(fmi2Component c) {
    begin("fmi2ExitInitializationMode(%s)", cn(c));
    return fin(fmi2ExitInitializationMode(c));
}
static fmi2Status W_Terminate(fmi2Component c) {
    begin("fmi2Terminate(%s)", cn(c));
    return fin(fmi2Terminate(c));
}
static fmi2Status W_Reset(fmi2Component c) {
    begin("fmi2Reset(%s)", cn(c));
    return fin(fmi2Reset(c));
}
static fmi2Status W_GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    begin("fmi2GetReal(%s, %s, %zu, %s)", cn(c), vrs(T_REAL, vr, n), n, v ? "values" : "NULL");
    fmi2Status s = done(fmi2GetReal(c, vr, n, v));
    if (!g_notrace && okish(s) && v && n <= 4 && !g_readall) tr(" = %s", reals(v, n));
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_GetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Integer *v) {
    begin("fmi2GetInteger(%s, %s, %zu, %s)", cn(c), vrs(T_INTEGER, vr, n), n, v ? "values" : "NULL");
    fmi2Status s = done(fmi2GetInteger(c, vr, n, v));
    if (!g_notrace && okish(s) && v && n <= 4 && !g_readall) tr(" = %s", ints(v, n));
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_GetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Boolean *v) {
    begin("fmi2GetBoolean(%s, %s, %zu, %s)", cn(c), vrs(T_BOOLEAN, vr, n), n, v ? "values" : "NULL");
    fmi2Status s = done(fmi2GetBoolean(c, vr, n, v));
    if (!g_notrace && okish(s) && v && n <= 4 && !g_readall) tr(" = %s", ints(v, n));
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_GetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2String *v) {
    begin("fmi2GetString(%s, %s, %zu, %s)", cn(c), vrs(T_STRING, vr, n), n, v ? "values" : "NULL");
    fmi2Status s = done(fmi2GetString(c, vr, n, v));
    if (!g_notrace && okish(s) && v && n <= 4 && !g_readall) tr(" = %s", strs(v, n));
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Real *v) {
    begin("fmi2SetReal(%s, %s, %zu, %s)", cn(c), vrs(T_REAL, vr, n), n, reals(v, n));
    return fin(fmi2SetReal(c, vr, n, v));
}
static fmi2Status W_SetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Integer *v) {
    begin("fmi2SetInteger(%s, %s, %zu, %s)", cn(c), vrs(T_INTEGER, vr, n), n, ints(v, n));
    return fin(fmi2SetInteger(c, vr, n, v));
}
static fmi2Status W_SetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Boolean *v) {
    begin("fmi2SetBoolean(%s, %s, %zu, %s)", cn(c), vrs(T_BOOLEAN, vr, n), n, ints(v, n));
    return fin(fmi2SetBoolean(c, vr, n, v));
}
static fmi2Status W_SetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2String *v) {
    begin("fmi2SetString(%s, %s, %zu, %s)", cn(c), vrs(T_STRING, vr, n), n, strs(v, n));
    return fin(fmi2SetString(c, vr, n, v));
}
static fmi2Status W_GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    begin("fmi2GetFMUstate(%s, %s)", cn(c), state_arg(s));
    return fin(fmi2GetFMUstate(c, s));
}
static fmi2Status W_SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    begin("fmi2SetFMUstate(%s, %s)", cn(c), s ? "state" : "NULL");
    return fin(fmi2SetFMUstate(c, s));
}
static fmi2Status W_FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
    begin("fmi2FreeFMUstate(%s, %s)", cn(c), state_arg(s));
    return fin(fmi2FreeFMUstate(c, s));
}
static fmi2Status W_SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    begin("fmi2SerializedFMUstateSize(%s, %s, %s)", cn(c), s ? "state" : "NULL", n ? "&size" : "NULL");
    fmi2Status st = done(fmi2SerializedFMUstateSize(c, s, n));
    if (!g_notrace && okish(st) && n) tr(" = %zu", *n);
    if (!g_notrace) tr("\n");
    return st;
}
static fmi2Status W_SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte *b, size_t n) {
    begin("fmi2SerializeFMUstate(%s, %s, %s, %zu)", cn(c), s ? "state" : "NULL", b ? "buffer" : "NULL", n);
    return fin(fmi2SerializeFMUstate(c, s, b, n));
}
static fmi2Status W_DeSerializeFMUstate(fmi2Component c, const fmi2Byte *b, size_t n, fmi2FMUstate *s) {
    begin("fmi2DeSerializeFMUstate(%s, %s, %zu, %s)", cn(c), b ? blob_label : "NULL", n, state_arg(s));
    return fin(fmi2DeSerializeFMUstate(c, b, n, s));
}
static fmi2Status W_GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference *vu, size_t nu,
                                             const fmi2ValueReference *vk, size_t nk,
                                             const fmi2Real *dk, fmi2Real *du) {
    begin("fmi2GetDirectionalDerivative(%s, %s, %zu, %s, %zu, %s, %s)", cn(c), vrs(T_REAL, vu, nu), nu,
          vrs(T_REAL, vk, nk), nk, reals(dk, nk), du ? "values" : "NULL");
    return fin(fmi2GetDirectionalDerivative(c, vu, nu, vk, nk, dk, du));
}
static fmi2Status W_SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference *vr, size_t n,
                                            const fmi2Integer *ord, const fmi2Real *v) {
    begin("fmi2SetRealInputDerivatives(%s, %s, %zu, %s, %s)", cn(c), vrs(T_REAL, vr, n), n, ints(ord, n),
          reals(v, n));
    return fin(fmi2SetRealInputDerivatives(c, vr, n, ord, v));
}
static fmi2Status W_GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference *vr, size_t n,
                                             const fmi2Integer *ord, fmi2Real *v) {
    begin("fmi2GetRealOutputDerivatives(%s, %s, %zu, %s, %s)", cn(c), vrs(T_REAL, vr, n), n,
          ints(ord, n), v ? "values" : "NULL");
    fmi2Status s = done(fmi2GetRealOutputDerivatives(c, vr, n, ord, v));
    if (!g_notrace && okish(s) && v && n <= 4) tr(" = %s", reals(v, n));
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_DoStep(fmi2Component c, double t, double h, int noSet) {
    begin("fmi2DoStep(%s, %.17g, %.17g, %d)", cn(c), t, h, noSet);
    return fin(fmi2DoStep(c, t, h, noSet));
}
static fmi2Status W_CancelStep(fmi2Component c) {
    begin("fmi2CancelStep(%s)", cn(c));
    return fin(fmi2CancelStep(c));
}
static fmi2Status W_GetStatus(fmi2Component c, int k, fmi2Status *v) {
    begin("fmi2GetStatus(%s, %s, %s)", cn(c), status_kind(k), v ? "&value" : "NULL");
    return fin(fmi2GetStatus(c, k, v));
}
static fmi2Status W_GetRealStatus(fmi2Component c, int k, fmi2Real *v) {
    begin("fmi2GetRealStatus(%s, %s, %s)", cn(c), status_kind(k), v ? "&value" : "NULL");
    fmi2Status s = done(fmi2GetRealStatus(c, k, v));
    if (!g_notrace && okish(s) && v) tr(" = %.17g", *v);
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_GetIntegerStatus(fmi2Component c, int k, fmi2Integer *v) {
    begin("fmi2GetIntegerStatus(%s, %s, %s)", cn(c), status_kind(k), v ? "&value" : "NULL");
    return fin(fmi2GetIntegerStatus(c, k, v));
}
static fmi2Status W_GetBooleanStatus(fmi2Component c, int k, fmi2Boolean *v) {
    begin("fmi2GetBooleanStatus(%s, %s, %s)", cn(c), status_kind(k), v ? "&value" : "NULL");
    return fin(fmi2GetBooleanStatus(c, k, v));
}
static fmi2Status W_GetStringStatus(fmi2Component c, int k, fmi2String *v) {
    begin("fmi2GetStringStatus(%s, %s, %s)", cn(c), status_kind(k), v ? "&value" : "NULL");
    return fin(fmi2GetStringStatus(c, k, v));
}

/* ------------------------------------------------------------------------------------------ */
/* Checks                                                                                      */

enum { EXP_ANY, EXP_ERROR, EXP_REFUSE, EXP_OK };

static void expect(fmi2Status s, int exp, const char *why) {
    if (exp == EXP_OK && !okish(s))
        fail(K_WRONG, "%s returned %s, expected fmi2OK (%s)", cur->pending, sname(s), why);
    if (exp == EXP_ERROR && s != fmi2Error)
        fail(K_WRONG, "%s returned %s, expected fmi2Error (%s)", cur->pending, sname(s), why);
    if (exp == EXP_REFUSE && s != fmi2Error && s != fmi2Discard)
        fail(K_WRONG, "%s returned %s, expected fmi2Error or fmi2Discard (%s)", cur->pending, sname(s),
             why);
}

static void must(fmi2Status s, const char *why) {
    if (!okish(s))
        fail(K_SETUP, "%s returned %s in %s", cur->pending, sname(s), why);
}

static fmi2Real *rbuf;
static int *ibuf, *bbuf;

/* After a call that returned fmi2OK/fmi2Warning: every Real, Integer and Boolean variable is
 * read; non-finite Reals, refusals and invalid Booleans are failures. */
static void check_outputs(fmi2Component c, const char *after, fmi2Status st) {
    if (!okish(st)) return;
    char aft[4200];
    snprintf(aft, sizeof aft, "%s returned %s", after, sname(st));
    const int cls[3] = {T_REAL, T_INTEGER, T_BOOLEAN};
    for (int k = 0; k < 3; k++) {
        int cl = cls[k];
        size_t n = (size_t)ncls[cl];
        if (!n) continue;
        fmi2Status g;
        g_readall = 1;
        if (cl == T_REAL) g = W_GetReal(c, cvr[cl], n, rbuf);
        else if (cl == T_INTEGER) g = W_GetInteger(c, cvr[cl], n, ibuf);
        else g = W_GetBoolean(c, cvr[cl], n, bbuf);
        g_readall = 0;
        if (!okish(g)) {
            /* Which one? One at a time, untraced. */
            const char *culprit = "?";
            g_notrace = 1;
            for (size_t i = 0; i < n; i++) {
                fmi2Status gi;
                if (cl == T_REAL) gi = W_GetReal(c, &cvr[cl][i], 1, rbuf);
                else if (cl == T_INTEGER) gi = W_GetInteger(c, &cvr[cl][i], 1, ibuf);
                else gi = W_GetBoolean(c, &cvr[cl][i], 1, bbuf);
                if (!okish(gi)) {
                    culprit = vars[cidx[cl][i]].name;
                    break;
                }
            }
            g_notrace = 0;
            fail(K_REFUSED,
                 "outputs refused after a call that returned %s: fmi2Get%s of all %zu %s variables "
                 "returned %s (first refused: %s) after %s",
                 sname(st), type_names[cl], n, type_names[cl], sname(g), culprit, aft);
        }
        for (size_t i = 0; i < n; i++) {
            if (cl == T_REAL && !isfinite(rbuf[i]))
                fail(K_NONFINITE, "non-finite output %s = %.17g returned with %s (after %s)",
                     vars[cidx[cl][i]].name, rbuf[i], sname(g), aft);
            if (cl == T_BOOLEAN && bbuf[i] != 0 && bbuf[i] != 1)
                fail(K_BADVALUE, "invalid fmi2Boolean %s = %d returned with %s (after %s)",
                     vars[cidx[cl][i]].name, bbuf[i], sname(g), aft);
        }
    }
}

/* ------------------------------------------------------------------------------------------ */
/* Common sequences                                                                            */

static int find_name(const char *name);
static fmi2Status set_value(fmi2Component c, const Var *v, const Value *x);

/* Sets the --base configuration on a fresh instance. */
static void set_base(fmi2Component c) {
    for (int i = 0; i < n_base; i++) {
        const char *eq = strchr(base_arg[i], '=');
        char name[256];
        size_t len = eq ? (size_t)(eq - base_arg[i]) : 0;
        if (!eq || len >= sizeof name) fail(K_SETUP, "--base %s: expected NAME=VALUE", base_arg[i]);
        memcpy(name, base_arg[i], len);
        name[len] = 0;
        int vi = find_name(name);
        if (vi < 0) fail(K_SETUP, "--base: no variable %s", name);
        Value x = {0};
        x.cls = cls_of(&vars[vi]);
        x.r = strtod(eq + 1, NULL);
        x.i = (int)x.r;
        x.s = eq + 1;
        if (set_value(c, &vars[vi], &x) != fmi2OK)
            fail(K_SETUP, "--base: setting %s = %s was refused", name, eq + 1);
    }
}

static fmi2Component inst(void) {
    fmi2Component c = W_Instantiate("campaign", fmi2CoSimulation, md_guid, resource_uri, &callbacks, 0, 1);
    if (!c) fail(K_SETUP, "fmi2Instantiate returned NULL for valid arguments");
    set_base(c);
    return c;
}

static fmi2Status set_value(fmi2Component c, const Var *v, const Value *x) {
    fmi2ValueReference vr = v->vr;
    switch (cls_of(v)) {
    case T_REAL: return W_SetReal(c, &vr, 1, &x->r);
    case T_INTEGER: return W_SetInteger(c, &vr, 1, &x->i);
    case T_BOOLEAN: return W_SetBoolean(c, &vr, 1, &x->i);
    default: return W_SetString(c, &vr, 1, &x->s);
    }
}

static const char *setter_name(const Var *v) {
    static const char *n[] = {"fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString"};
    return n[cls_of(v)];
}

/* Instantiated, default experiment, initialization mode, step mode and nsteps steps of 1e-4. */
static fmi2Component default_run(double *t, int nsteps) {
    fmi2Component c = inst();
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "an ordinary initialization");
    must(W_EnterInitializationMode(c), "an ordinary initialization");
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "an ordinary initialization (all defaults)");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    *t = 0;
    for (int i = 0; i < nsteps; i++) {
        st = W_DoStep(c, *t, 1e-4, 1);
        must(st, "ordinary steps of 1e-4 s after a default initialization");
        check_outputs(c, "fmi2DoStep", st);
        *t += 1e-4;
    }
    return c;
}

/* An array at the end of a page followed by an inaccessible page: reading or writing past it
 * faults at once. */
static void *guarded(size_t bytes) {
    long pg = sysconf(_SC_PAGESIZE);
    size_t need = ((bytes + (size_t)pg - 1) / (size_t)pg) * (size_t)pg;
    char *m = mmap(NULL, need + (size_t)pg, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) fail(K_SETUP, "mmap failed");
    mprotect(m + need, (size_t)pg, PROT_NONE);
    return m + need - bytes;
}

/* ------------------------------------------------------------------------------------------ */
/* Cases                                                                                       */

enum { CAT_REGRESSION, CAT_EXTREMES, CAT_STEPS, CAT_POINTERS, CAT_STATES, CAT_BITFLIPS, CAT_RANDOM,
       CAT_ME_STATES, CAT_ME_VALUES, CAT_ME_POINTERS, CAT_ME_CROSS, CAT_ME_RANDOM, CAT_ME_EULER, NCATS };
static const char *cat_names[] = {"regression", "extremes", "steps", "pointers", "states",
                                  "bitflips", "random", "me-states", "me-values", "me-pointers",
                                  "me-cross", "me-random", "me-euler"};

_Static_assert(TABLE_SIZE(cat_names) == NCATS, "cat_names");
_Static_assert(sizeof(kind_names) / sizeof(kind_names[0]) == NKINDS, "kind_names");

typedef struct {
    int cat, var, a, b, c;
    Value val;
    uint64_t seed;
    char name[240];
} Case;

/* Regression cases that always run: {model (modelName or modelIdentifier), variable, value}. */
static const struct {
    const char *model, *variable;
    double value;
} regressions[] = {
    {"Drivetrain", "motor.J", 1e300},  /* used to hang in fmi2ExitInitializationMode */
    {"Drivetrain", "load.J", DBL_MAX}, /* used to return fmi2Fatal */
    /* used to return non-finite outputs with fmi2OK after initialization */
    {"Drivetrain", "shaft[1].G", 5e-324},
    {"Drivetrain", "stage[1].mesh.k2", DBL_MAX},
    {"Drivetrain", "motor.Lm", 1e300},
    {"GearStage", "rb_b", 5e-324},
    {"GearStage", "flange_a.tau", DBL_MAX},
    {"GearStage", "te.amplitude[1]", 1e300},
    {"GearStage", "mesh.k3m", DBL_MAX},
    {"GearStage", "delta_start", 1e300},
    {"InductionMotor", "Lm", 1e300},
    {"InductionMotor", "frequencyScale", DBL_MAX},
    /* Shaft: infinite torques with fmi2OK at every step */
    {"Shaft", "flange_a.phi", 1e300},
    {"Shaft", "flange_b.phi", -8.7e177},
};

/* --- extremes and regression --- */
/* k->a = 0: the variable's value; k->a = 1, 2: its derivative of that order (a Real input,
 * fmi2SetRealInputDerivatives, extrapolated by the FMU over the next steps). */
static fmi2Status set_case_value(fmi2Component c, const Case *k) {
    const Var *v = &vars[k->var];
    if (k->a <= 0) return set_value(c, v, &k->val);
    fmi2ValueReference vr = v->vr;
    fmi2Integer order = k->a;
    return W_SetRealInputDerivatives(c, &vr, 1, &order, &k->val.r);
}

static void run_extreme(const Case *k) {
    const Var *v = &vars[k->var];
    double t = 0, h = 1e-4;
    fmi2Component c = inst();
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the setup before setting the variable");
    must(W_EnterInitializationMode(c), "the setup before setting the variable");
    set_case_value(c, k);
    fmi2Status st = W_ExitInitializationMode(c);
    check_outputs(c, "fmi2ExitInitializationMode", st);
    for (int i = 0; i < 3; i++) {
        if (i == 1 && settable_in_step(v)) {
            st = set_case_value(c, k);
            check_outputs(c, k->a > 0 ? "fmi2SetRealInputDerivatives" : setter_name(v), st);
        }
        st = W_DoStep(c, t, h, 1);
        check_outputs(c, "fmi2DoStep", st);
        if (okish(st)) t += h;
    }
    st = W_DoStep(c, t, 0.0, 1);
    check_outputs(c, "fmi2DoStep", st);
    W_FreeInstance(c);
}

/* --- steps --- */
static const double step_sizes[] = {0.0, -0.0, 5e-324, 1e-300, -1, 1e300, DBL_MAX, NAN, INFINITY,
                                    -INFINITY};
#define N_STEP_SIZES ((int)(sizeof step_sizes / sizeof step_sizes[0]))
static const char *const comm_names[] = {"ahead by 1e-3", "back at 0", "NaN", "inf", "-inf", "-DBL_MAX"};
#define N_COMM ((int)(sizeof comm_names / sizeof comm_names[0]))

/* Start times: an accepted startTime must be one the FMU can step from (Shaft used to accept
 * DBL_MAX, from which no step can advance time). */
static const double start_times[] = {DBL_MAX, -DBL_MAX, 1e300, 1e16, 1e10, 1.7e9, -1e9};
#define N_START ((int)(sizeof start_times / sizeof start_times[0]))

static void run_start_time(double t0) {
    fmi2Component c = inst();
    fmi2Status st = W_SetupExperiment(c, 0, 0, t0, 0, 0);
    if (okish(st) && okish(W_EnterInitializationMode(c))) {
        st = W_ExitInitializationMode(c);
        check_outputs(c, "fmi2ExitInitializationMode", st);
        if (okish(st)) {
            st = W_DoStep(c, t0, 1e-3, 1);
            check_outputs(c, "fmi2DoStep", st);
            if (st != fmi2OK)
                fail(K_WRONG, "fmi2SetupExperiment accepted startTime = %.17g, but a 1e-3 s step from it returned %s",
                     t0, sname(st));
        }
    }
    W_FreeInstance(c);
}

static void run_steps(const Case *k) {
    if (k->a >= N_STEP_SIZES + N_COMM) {
        run_start_time(start_times[k->a - N_STEP_SIZES - N_COMM]);
        return;
    }
    double t;
    fmi2Component c = default_run(&t, 3);
    double tc = t, h = 1e-4;
    if (k->a < N_STEP_SIZES) {
        h = step_sizes[k->a];
    } else {
        const double cp[] = {t + 1e-3, 0.0, NAN, INFINITY, -INFINITY, -DBL_MAX};
        tc = cp[k->a - N_STEP_SIZES];
    }
    fmi2Status st = W_DoStep(c, tc, h, 1);
    check_outputs(c, "fmi2DoStep", st);
    if (okish(st)) t = tc + h;
    st = W_DoStep(c, t, 1e-4, 1);
    check_outputs(c, "fmi2DoStep", st);
    W_FreeInstance(c);
}

/* --- pointers --- */
enum { A_GETR, A_GETI, A_GETB, A_GETS, A_SETR, A_SETI, A_SETB, A_SETS, A_SETDER, A_GETDER, A_DIRDER, N_API };
static const char *api_names[] = {"fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
                                  "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString",
                                  "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
                                  "fmi2GetDirectionalDerivative"};
enum { PV_NULLVR, PV_NULLVAL, PV_HUGE_NULL, PV_HUGE_SHORT, PV_BADVR, PV_NVARS, PV_OTHERTYPE,
       PV_ZERO_NULL, PV_NULLORDER, PV_NULLSTR, N_PV };
static const char *pv_names[] = {"NULL vr with n=1", "NULL values with n=1", "n=2^40 with NULL arrays",
                                 "n=2^40 with 2-element arrays ending in an invalid reference",
                                 "vr 0xFFFFFFFF", "vr nVars (one past the last)",
                                 "vr of another type only", "n=0 with NULL arrays", "NULL order array",
                                 "NULL fmi2String element"};

static int api_cls(int api) {
    switch (api) {
    case A_GETI: case A_SETI: return T_INTEGER;
    case A_GETB: case A_SETB: return T_BOOLEAN;
    case A_GETS: case A_SETS: return T_STRING;
    default: return T_REAL;
    }
}

static int api_var(int api) {
    int cl = api_cls(api);
    switch (api) {
    case A_SETR: case A_SETI: case A_SETB: case A_SETS: return var_to_set(cl);
    case A_SETDER: return first_var(T_REAL, is_input);
    case A_GETDER: return first_var(T_REAL, is_output);
    default: return first_var(cl, NULL);
    }
}

static int pv_applies(int api, int pv) {
    int deriv = api == A_SETDER || api == A_GETDER;
    if (pv == PV_NULLORDER) return deriv;
    if (pv == PV_NULLSTR) return api == A_SETS && api_var(api) >= 0;
    if (pv == PV_OTHERTYPE) return other_type_vr_ok[api_cls(api)] && api != A_DIRDER;
    if (pv == PV_NULLVAL || pv == PV_HUGE_SHORT) return api_var(api) >= 0 || api == A_DIRDER;
    return 1;
}

static fmi2Status call_api(fmi2Component c, int api, const fmi2ValueReference *vr, size_t n,
                           void *values, const fmi2Integer *order) {
    switch (api) {
    case A_GETR: return W_GetReal(c, vr, n, values);
    case A_GETI: return W_GetInteger(c, vr, n, values);
    case A_GETB: return W_GetBoolean(c, vr, n, values);
    case A_GETS: return W_GetString(c, vr, n, values);
    case A_SETR: return W_SetReal(c, vr, n, values);
    case A_SETI: return W_SetInteger(c, vr, n, values);
    case A_SETB: return W_SetBoolean(c, vr, n, values);
    case A_SETS: return W_SetString(c, vr, n, values);
    case A_SETDER: return W_SetRealInputDerivatives(c, vr, n, order, values);
    case A_GETDER: return W_GetRealOutputDerivatives(c, vr, n, order, values);
    default: {
        fmi2Real dk[2] = {1, 1};
        return W_GetDirectionalDerivative(c, vr, n, vr, n, values ? dk : NULL, values);
    }
    }
}

static void run_pointer_matrix(const Case *k) {
    int api = k->a, pv = k->b, step = k->c;
    if (api < 0 || api >= N_API || pv < 0 || pv >= N_PV) return;
    double t = 0;
    fmi2Component c;
    if (step) {
        c = default_run(&t, 1);
    } else {
        c = inst();
        must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the setup");
        must(W_EnterInitializationMode(c), "the setup");
    }
    int vi = api_var(api);
    fmi2ValueReference good = vi >= 0 ? vars[vi].vr : 0;
    /* Values: big enough for the valid cases, guarded against overruns. */
    union { fmi2Real r[2]; fmi2Integer i[2]; fmi2String s[2]; } *val = guarded(sizeof(fmi2String) * 2 + 16);
    memset(val, 0, sizeof *val);
    if (vi >= 0 && api_cls(api) == T_REAL) val->r[0] = val->r[1] = vars[vi].start;
    if (vi >= 0 && (api_cls(api) == T_INTEGER || api_cls(api) == T_BOOLEAN))
        val->i[0] = val->i[1] = (int)vars[vi].start;
    if (api_cls(api) == T_STRING) val->s[0] = val->s[1] = vi >= 0 ? vars[vi].start_str : "";
    fmi2ValueReference *vr2 = guarded(2 * sizeof(fmi2ValueReference));
    vr2[0] = good;
    vr2[1] = 0xFFFFFFFFu;
    fmi2Integer *ord = guarded(2 * sizeof(fmi2Integer));
    ord[0] = ord[1] = 1;
    fmi2ValueReference one = good;
    size_t huge = (size_t)1 << 40;
    fmi2Status s;
    int exp = EXP_ERROR;
    switch (pv) {
    case PV_NULLVR: s = call_api(c, api, NULL, 1, val, ord); break;
    case PV_NULLVAL: s = call_api(c, api, &one, 1, NULL, ord); break;
    case PV_HUGE_NULL: s = call_api(c, api, NULL, huge, NULL, NULL); break;
    case PV_HUGE_SHORT: s = call_api(c, api, vr2, huge, val, ord); break;
    case PV_BADVR: one = 0xFFFFFFFFu; s = call_api(c, api, &one, 1, val, ord); break;
    case PV_NVARS: one = nvars_vr; s = call_api(c, api, &one, 1, val, ord); break;
    case PV_OTHERTYPE: one = other_type_vr[api_cls(api)]; s = call_api(c, api, &one, 1, val, ord); break;
    case PV_ZERO_NULL: exp = EXP_ANY; s = call_api(c, api, NULL, 0, NULL, NULL); break;
    case PV_NULLORDER: s = call_api(c, api, &one, 1, val, NULL); break;
    default: val->s[0] = NULL; s = call_api(c, api, &one, 1, val, ord); break;
    }
    expect(s, exp, pv_names[pv]);
    W_FreeInstance(c);
}

/* The other pointer cases. */
enum { PS_GETSTATE_NULL, PS_SETSTATE_NULL, PS_FREESTATE_NULLPTR, PS_FREESTATE_NULL, PS_SIZE_NULL_STATE,
       PS_SIZE_NULL_OUT, PS_SER_NULL_STATE, PS_SER_NULL_BUF, PS_SER_SHORT, PS_SER_ZERO, PS_DESER_NULL_BUF,
       PS_DESER_NULL_OUT, PS_DESER_ZERO, PS_DEBUG_NULL_CATS, PS_DEBUG_NULL_ELEM, PS_DEBUG_HUGE,
       PS_DEBUG_UNKNOWN, PS_STATUS_NULL, PS_RSTATUS_NULL, PS_ISTATUS_NULL, PS_BSTATUS_NULL,
       PS_SSTATUS_NULL, PS_STATUS_BADKIND, PS_RSTATUS_BADKIND,
       PS_INST_NULL_NAME, PS_INST_EMPTY_NAME, PS_INST_BAD_GUID, PS_INST_NULL_GUID, PS_INST_NULL_CB,
       PS_INST_ME, PS_INST_BADTYPE, PS_INST_NULL_RES, PS_INST_HTTP_RES, PS_INST_MISSING_RES,
       PS_INST_NO_LOGGER, PS_INST_ALL_NULL_CB, PS_INST_LONG_NAME, PS_INST_FORMAT_NAME, PS_INST_TWICE,
       PS_INST_NOLOG, N_PS };
static const char *ps_names[] = {
    "fmi2GetFMUstate with NULL state pointer", "fmi2SetFMUstate with NULL state",
    "fmi2FreeFMUstate with NULL pointer", "fmi2FreeFMUstate of a NULL state",
    "fmi2SerializedFMUstateSize of a NULL state", "fmi2SerializedFMUstateSize with NULL size",
    "fmi2SerializeFMUstate of a NULL state", "fmi2SerializeFMUstate into NULL",
    "fmi2SerializeFMUstate into a buffer one byte short", "fmi2SerializeFMUstate with size 0",
    "fmi2DeSerializeFMUstate from NULL", "fmi2DeSerializeFMUstate into NULL",
    "fmi2DeSerializeFMUstate of 0 bytes", "fmi2SetDebugLogging with NULL categories and n=3",
    "fmi2SetDebugLogging with a NULL category", "fmi2SetDebugLogging with n=2^40",
    "fmi2SetDebugLogging with an unknown category", "fmi2GetStatus into NULL",
    "fmi2GetRealStatus into NULL", "fmi2GetIntegerStatus into NULL", "fmi2GetBooleanStatus into NULL",
    "fmi2GetStringStatus into NULL", "fmi2GetStatus of kind 99", "fmi2GetRealStatus of kind -1",
    "fmi2Instantiate with NULL name", "fmi2Instantiate with empty name", "fmi2Instantiate with wrong GUID",
    "fmi2Instantiate with NULL GUID", "fmi2Instantiate with NULL callbacks",
    "fmi2Instantiate as ModelExchange", "fmi2Instantiate with fmuType 7",
    "fmi2Instantiate with NULL resource location", "fmi2Instantiate with an http resource location",
    "fmi2Instantiate with a missing resource folder", "fmi2Instantiate with a NULL logger",
    "fmi2Instantiate with all callbacks NULL", "fmi2Instantiate with a 10000-character name",
    "fmi2Instantiate with a name of format directives", "two instances with the same name",
    "fmi2Instantiate with loggingOn=0"};

_Static_assert(TABLE_SIZE(api_names) == N_API, "api_names");
_Static_assert(TABLE_SIZE(pv_names) == N_PV, "pv_names");
_Static_assert(TABLE_SIZE(ps_names) == N_PS, "ps_names");

/* After an instantiation that may or may not succeed: an ordinary run and an erroneous call. */
static void follow_through(fmi2Component c) {
    if (!c) return;
    fmi2Status st;
    W_SetupExperiment(c, 0, 0, 0, 0, 0);
    W_EnterInitializationMode(c);
    st = W_ExitInitializationMode(c);
    check_outputs(c, "fmi2ExitInitializationMode", st);
    st = W_DoStep(c, 0, 1e-4, 1);
    check_outputs(c, "fmi2DoStep", st);
    fmi2ValueReference bad = 0xFFFFFFFFu;
    fmi2Real x = 0;
    expect(W_SetReal(c, &bad, 1, &x), EXP_ERROR, "invalid value reference (the FMU logs an error)");
    W_FreeInstance(c);
}

static void run_pointer_special(const Case *k) {
    int ps = k->a;
    if (ps < 0 || ps >= N_PS) return;
    double t = 0;
    fmi2Status s = fmi2OK;
    int exp = EXP_ERROR;
    if (ps >= PS_INST_NULL_NAME) {
        fmi2Component c = NULL;
        const char *res = resource_uri;
        switch (ps) {
        case PS_INST_NULL_NAME: c = W_Instantiate(NULL, fmi2CoSimulation, md_guid, res, &callbacks, 0, 1); break;
        case PS_INST_EMPTY_NAME: c = W_Instantiate("", fmi2CoSimulation, md_guid, res, &callbacks, 0, 1); break;
        case PS_INST_BAD_GUID:
            c = W_Instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", res, &callbacks, 0, 1);
            break;
        case PS_INST_NULL_GUID: c = W_Instantiate("x", fmi2CoSimulation, NULL, res, &callbacks, 0, 1); break;
        case PS_INST_NULL_CB: c = W_Instantiate("x", fmi2CoSimulation, md_guid, res, NULL, 0, 1); break;
        case PS_INST_ME: c = W_Instantiate("x", fmi2ModelExchange, md_guid, res, &callbacks, 0, 1); break;
        case PS_INST_BADTYPE: c = W_Instantiate("x", 7, md_guid, res, &callbacks, 0, 1); break;
        default: break;
        }
        if (ps == PS_INST_ME && has_me) {
            /* The FMU declares <ModelExchange>: the instantiation must succeed (the Model
             * Exchange cases, categories me-*, go on from there). */
            if (!c) fail(K_WRONG, "%s returned NULL, but the FMU declares <ModelExchange>", cur->pending);
            W_FreeInstance(c);
            return;
        }
        if (ps <= PS_INST_BADTYPE) {
            if (c) fail(K_WRONG, "%s returned an instance, expected NULL", cur->pending);
            return;
        }
        switch (ps) {
        case PS_INST_NULL_RES: c = W_Instantiate("x", fmi2CoSimulation, md_guid, NULL, &callbacks, 0, 1); break;
        case PS_INST_HTTP_RES:
            c = W_Instantiate("x", fmi2CoSimulation, md_guid, "http://example.invalid/resources", &callbacks, 0, 1);
            break;
        case PS_INST_MISSING_RES:
            c = W_Instantiate("x", fmi2CoSimulation, md_guid, "file:///nonexistent/campaign/resources", &callbacks,
                              0, 1);
            break;
        case PS_INST_NO_LOGGER: c = W_Instantiate("x", fmi2CoSimulation, md_guid, res, &callbacks_no_logger, 0, 1); break;
        case PS_INST_ALL_NULL_CB: c = W_Instantiate("x", fmi2CoSimulation, md_guid, res, &callbacks_all_null, 0, 1); break;
        case PS_INST_LONG_NAME: c = W_Instantiate(long_string, fmi2CoSimulation, md_guid, res, &callbacks, 0, 1); break;
        case PS_INST_FORMAT_NAME:
            c = W_Instantiate("%s%s%n%x%%", fmi2CoSimulation, md_guid, res, &callbacks, 1, 1);
            break;
        case PS_INST_NOLOG: c = W_Instantiate("x", fmi2CoSimulation, md_guid, res, &callbacks, 0, 0); break;
        default: { /* two instances with the same name, interleaved */
            c = inst();
            g_c2 = W_Instantiate("campaign", fmi2CoSimulation, md_guid, res, &callbacks, 0, 1);
            if (!g_c2) fail(K_SETUP, "a second instance was refused");
            W_SetupExperiment(c, 0, 0, 0, 0, 0);
            W_SetupExperiment(g_c2, 0, 0, 0, 0, 0);
            W_EnterInitializationMode(c);
            W_EnterInitializationMode(g_c2);
            fmi2Status a = W_ExitInitializationMode(c);
            check_outputs(c, "fmi2ExitInitializationMode", a);
            W_FreeInstance(c);
            a = W_ExitInitializationMode(g_c2);
            check_outputs(g_c2, "fmi2ExitInitializationMode", a);
            a = W_DoStep(g_c2, 0, 1e-4, 1);
            check_outputs(g_c2, "fmi2DoStep", a);
            W_FreeInstance(g_c2);
            return;
        }
        }
        follow_through(c);
        return;
    }
    fmi2Component c = default_run(&t, 2);
    fmi2FMUstate st = NULL, st2 = NULL;
    size_t n = 0;
    if (ps <= PS_DESER_ZERO && ps != PS_SETSTATE_NULL && ps != PS_FREESTATE_NULLPTR &&
        ps != PS_FREESTATE_NULL && ps != PS_GETSTATE_NULL) {
        if (!cap_getset) return;
        must(W_GetFMUstate(c, &st), "fmi2GetFMUstate in step mode");
        if (ps >= PS_SER_SHORT && cap_serialize) must(W_SerializedFMUstateSize(c, st, &n), "fmi2SerializedFMUstateSize");
    }
    char *buf = n ? malloc(n + 1) : NULL;
    if (n && buf && ps >= PS_DESER_NULL_BUF) must(W_SerializeFMUstate(c, st, buf, n), "fmi2SerializeFMUstate");
    const fmi2String cats3[2] = {"logEvents", NULL};
    const fmi2String unknown[1] = {"noSuchCategory"};
    fmi2Status sv;
    fmi2Real rv;
    fmi2Integer iv;
    fmi2Boolean bv;
    fmi2String sv2;
    switch (ps) {
    case PS_GETSTATE_NULL: s = W_GetFMUstate(c, NULL); break;
    case PS_SETSTATE_NULL: s = W_SetFMUstate(c, NULL); break;
    case PS_FREESTATE_NULLPTR: exp = EXP_ANY; s = W_FreeFMUstate(c, NULL); break;
    case PS_FREESTATE_NULL: exp = EXP_ANY; s = W_FreeFMUstate(c, &st2); break;
    case PS_SIZE_NULL_STATE: s = W_SerializedFMUstateSize(c, NULL, &n); break;
    case PS_SIZE_NULL_OUT: s = W_SerializedFMUstateSize(c, st, NULL); break;
    case PS_SER_NULL_STATE: { char b[64]; s = W_SerializeFMUstate(c, NULL, b, sizeof b); break; }
    case PS_SER_NULL_BUF: s = W_SerializeFMUstate(c, st, NULL, 1 << 20); break;
    case PS_SER_SHORT: s = W_SerializeFMUstate(c, st, buf, n - 1); break;
    case PS_SER_ZERO: s = W_SerializeFMUstate(c, st, buf, 0); break;
    case PS_DESER_NULL_BUF: blob_label = "NULL"; s = W_DeSerializeFMUstate(c, NULL, n, &st2); break;
    case PS_DESER_NULL_OUT: blob_label = "serialized state"; s = W_DeSerializeFMUstate(c, buf, n, NULL); break;
    case PS_DESER_ZERO: blob_label = "serialized state"; s = W_DeSerializeFMUstate(c, buf, 0, &st2); break;
    case PS_DEBUG_NULL_CATS: s = W_SetDebugLogging(c, 1, 3, NULL); break;
    case PS_DEBUG_NULL_ELEM: s = W_SetDebugLogging(c, 1, 1, cats3 + 1); break;
    case PS_DEBUG_HUGE: s = W_SetDebugLogging(c, 1, (size_t)1 << 40, cats3); break;
    case PS_DEBUG_UNKNOWN: exp = EXP_ANY; s = W_SetDebugLogging(c, 1, 1, unknown); break;
    /* fmi2Discard: "the information is not available" (the status kinds of an asynchronous
     * fmi2DoStep), which also leaves the NULL pointer alone. */
    case PS_STATUS_NULL: exp = EXP_REFUSE; s = W_GetStatus(c, fmi2DoStepStatus, NULL); break;
    case PS_RSTATUS_NULL: exp = EXP_REFUSE; s = W_GetRealStatus(c, fmi2LastSuccessfulTime, NULL); break;
    case PS_ISTATUS_NULL: exp = EXP_REFUSE; s = W_GetIntegerStatus(c, fmi2DoStepStatus, NULL); break;
    case PS_BSTATUS_NULL: exp = EXP_REFUSE; s = W_GetBooleanStatus(c, fmi2Terminated, NULL); break;
    case PS_SSTATUS_NULL: exp = EXP_REFUSE; s = W_GetStringStatus(c, fmi2PendingStatus, NULL); break;
    case PS_STATUS_BADKIND: exp = EXP_REFUSE; s = W_GetStatus(c, 99, &sv); break;
    case PS_RSTATUS_BADKIND: exp = EXP_REFUSE; s = W_GetRealStatus(c, -1, &rv); break;
    default: break;
    }
    (void)iv;
    (void)bv;
    (void)sv2;
    expect(s, exp, ps_names[ps]);
    if (okish(s) && (ps == PS_DEBUG_UNKNOWN)) {
        fmi2Status a = W_DoStep(c, t, 1e-4, 1);
        check_outputs(c, "fmi2DoStep", a);
    }
    free(buf);
    W_FreeInstance(c);
}

/* The function called with a NULL instance. */
enum { PN_DEBUG, PN_SETUP, PN_ENTER, PN_EXIT, PN_TERMINATE, PN_RESET, PN_GETR, PN_GETI, PN_GETB, PN_GETS,
       PN_SETR, PN_SETI, PN_SETB, PN_SETS, PN_GETSTATE, PN_SETSTATE, PN_FREESTATE, PN_SIZE, PN_SER, PN_DESER,
       PN_DIRDER, PN_SETDER, PN_GETDER, PN_DOSTEP, PN_CANCEL, PN_STATUS, PN_RSTATUS, PN_ISTATUS, PN_BSTATUS,
       PN_SSTATUS, PN_FREE, N_PN };
static const char *pn_names[] = {
    "fmi2SetDebugLogging", "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
    "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
    "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate",
    "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus",
    "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus", "fmi2FreeInstance"};

_Static_assert(TABLE_SIZE(pn_names) == N_PN, "pn_names");

static void run_pointer_null_instance(const Case *k) {
    fmi2ValueReference vr = 0;
    fmi2Real r = 0;
    fmi2Integer i = 0, ord = 1;
    fmi2String s = "";
    fmi2FMUstate st = NULL;
    size_t n = 0;
    char buf[16] = {0};
    fmi2Status v, out = fmi2OK;
    const fmi2String cats[1] = {"logEvents"};
    blob_label = "16 zero bytes";
    switch (k->a) {
    case PN_DEBUG: out = W_SetDebugLogging(NULL, 1, 1, cats); break;
    case PN_SETUP: out = W_SetupExperiment(NULL, 0, 0, 0, 0, 0); break;
    case PN_ENTER: out = W_EnterInitializationMode(NULL); break;
    case PN_EXIT: out = W_ExitInitializationMode(NULL); break;
    case PN_TERMINATE: out = W_Terminate(NULL); break;
    case PN_RESET: out = W_Reset(NULL); break;
    case PN_GETR: out = W_GetReal(NULL, &vr, 1, &r); break;
    case PN_GETI: out = W_GetInteger(NULL, &vr, 1, &i); break;
    case PN_GETB: out = W_GetBoolean(NULL, &vr, 1, &i); break;
    case PN_GETS: out = W_GetString(NULL, &vr, 1, &s); break;
    case PN_SETR: out = W_SetReal(NULL, &vr, 1, &r); break;
    case PN_SETI: out = W_SetInteger(NULL, &vr, 1, &i); break;
    case PN_SETB: out = W_SetBoolean(NULL, &vr, 1, &i); break;
    case PN_SETS: out = W_SetString(NULL, &vr, 1, &s); break;
    case PN_GETSTATE: out = W_GetFMUstate(NULL, &st); break;
    case PN_SETSTATE: out = W_SetFMUstate(NULL, NULL); break;
    case PN_FREESTATE: out = W_FreeFMUstate(NULL, &st); break;
    case PN_SIZE: out = W_SerializedFMUstateSize(NULL, NULL, &n); break;
    case PN_SER: out = W_SerializeFMUstate(NULL, NULL, buf, sizeof buf); break;
    case PN_DESER: out = W_DeSerializeFMUstate(NULL, buf, sizeof buf, &st); break;
    case PN_DIRDER: out = W_GetDirectionalDerivative(NULL, &vr, 1, &vr, 1, &r, &r); break;
    case PN_SETDER: out = W_SetRealInputDerivatives(NULL, &vr, 1, &ord, &r); break;
    case PN_GETDER: out = W_GetRealOutputDerivatives(NULL, &vr, 1, &ord, &r); break;
    case PN_DOSTEP: out = W_DoStep(NULL, 0, 1e-4, 1); break;
    case PN_CANCEL: out = W_CancelStep(NULL); break;
    case PN_STATUS: out = W_GetStatus(NULL, 0, &v); break;
    case PN_RSTATUS: out = W_GetRealStatus(NULL, 2, &r); break;
    case PN_ISTATUS: out = W_GetIntegerStatus(NULL, 0, &i); break;
    case PN_BSTATUS: out = W_GetBooleanStatus(NULL, 3, &i); break;
    case PN_SSTATUS: out = W_GetStringStatus(NULL, 1, &s); break;
    default: W_FreeInstance(NULL); return;
    }
    expect(out, EXP_ERROR, "NULL instance");
}

/* --- states --- */
enum { S_INST, S_INIT, S_STEP, S_TERM, S_ERR, N_STATES, S_UNKNOWN };
static const char *state_names[] = {"instantiated", "initializationMode", "stepMode", "terminated", "error"};

enum { F_PLATFORM, F_VERSION, F_DEBUG, F_SETUP, F_ENTER, F_EXIT, F_TERMINATE, F_RESET, F_GETR, F_GETI,
       F_GETB, F_GETS, F_SETR_FIXED, F_SETR_TUNABLE, F_SETR_INPUT, F_SETR_OUTPUT, F_SETI, F_SETB, F_SETS,
       F_GETSTATE, F_SETSTATE, F_FREESTATE, F_SIZE, F_SER, F_DESER, F_DIRDER, F_SETDER, F_GETDER,
       F_DOSTEP, F_CANCEL, F_STATUS, F_RSTATUS, F_ISTATUS, F_BSTATUS, F_SSTATUS, F_FREE, N_F };
static const char *f_names[] = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2SetupExperiment",
    "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset",
    "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal(fixed parameter)",
    "fmi2SetReal(tunable parameter)", "fmi2SetReal(input)", "fmi2SetReal(output)", "fmi2SetInteger",
    "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus", "fmi2FreeInstance"};

_Static_assert(TABLE_SIZE(state_names) == N_STATES, "state_names");
_Static_assert(TABLE_SIZE(f_names) == N_F, "f_names");

/* The variable a state case uses, -1 if the model has none (the case is then not generated). */
static int f_var(int f) {
    switch (f) {
    case F_GETR: { int v = first_var(T_REAL, is_output); return v >= 0 ? v : first_var(T_REAL, NULL); }
    case F_GETI: return first_var(T_INTEGER, NULL);
    case F_GETB: return first_var(T_BOOLEAN, NULL);
    case F_GETS: return first_var(T_STRING, NULL);
    case F_SETR_FIXED: return first_var(T_REAL, is_fixed_par);
    case F_SETR_TUNABLE: return first_var(T_REAL, is_tunable_par);
    case F_SETR_INPUT: case F_SETDER: return first_var(T_REAL, is_input);
    case F_SETR_OUTPUT: return first_var(T_REAL, is_plain_output);
    case F_GETDER: return first_var(T_REAL, is_output);
    case F_DIRDER: return first_var(T_REAL, NULL);
    case F_SETI: { int v = first_var(T_INTEGER, is_param); return v >= 0 ? v : var_to_set(T_INTEGER); }
    case F_SETB: { int v = first_var(T_BOOLEAN, is_param); return v >= 0 ? v : var_to_set(T_BOOLEAN); }
    case F_SETS: { int v = first_var(T_STRING, is_param); return v >= 0 ? v : var_to_set(T_STRING); }
    default: return -2; /* needs none */
    }
}

/* What the FMI 2.0 Co-Simulation state machine allows (section 4.2.4): EXP_ERROR where the call
 * is not allowed in the state, EXP_ANY (any non-fatal status) where it is or where the standard
 * is not definite. */
static int expect_set(const Var *v, int S) {
    if (!v) return EXP_ERROR;
    if (S == S_UNKNOWN) return EXP_ANY;
    if (S == S_TERM || S == S_ERR) return EXP_ERROR;
    switch (v->causality) {
    case C_INPUT: return EXP_ANY;
    case C_PARAMETER:
        if (v->variability == V_CONSTANT) return EXP_ERROR;
        if (v->variability == V_FIXED && S == S_STEP) return EXP_ERROR;
        return EXP_ANY;
    case C_OUTPUT:
    case C_LOCAL:
        return (v->initial == I_EXACT || v->initial == I_APPROX) && (S == S_INST || S == S_INIT) ? EXP_ANY
                                                                                               : EXP_ERROR;
    default: return EXP_ERROR;
    }
}

static int expect_for(int f, int S, const Var *v) {
    if (S == S_UNKNOWN) {
        if ((f == F_DIRDER && !cap_dirder) || (f == F_CANCEL && !cap_async)) return EXP_ERROR;
        if (f == F_SETR_OUTPUT) return expect_set(v, S_STEP);
        return EXP_ANY;
    }
    switch (f) {
    case F_SETUP: case F_ENTER: return S == S_INST ? EXP_ANY : EXP_ERROR;
    case F_EXIT: return S == S_INIT ? EXP_ANY : EXP_ERROR;
    case F_TERMINATE: case F_DOSTEP: return S == S_STEP ? EXP_ANY : EXP_ERROR;
    case F_CANCEL: return cap_async && S == S_STEP ? EXP_ANY : EXP_ERROR;
    case F_DIRDER: return cap_dirder && S != S_INST ? EXP_ANY : EXP_ERROR;
    case F_GETDER: case F_STATUS: case F_RSTATUS: case F_ISTATUS: case F_BSTATUS: case F_SSTATUS:
        return S == S_INST || S == S_INIT ? EXP_ERROR : EXP_ANY;
    case F_GETR: case F_GETI: case F_GETB: case F_GETS: return S == S_INST ? EXP_ERROR : EXP_ANY;
    case F_SETR_FIXED: case F_SETR_TUNABLE: case F_SETR_INPUT: case F_SETR_OUTPUT: case F_SETI:
    case F_SETB: case F_SETS: return expect_set(v, S);
    case F_SETDER: return S == S_TERM || S == S_ERR ? EXP_ERROR : EXP_ANY;
    case F_GETSTATE: case F_SETSTATE: case F_FREESTATE: return cap_getset ? EXP_ANY : EXP_ERROR;
    case F_SIZE: case F_SER: case F_DESER: return cap_getset && cap_serialize ? EXP_ANY : EXP_ERROR;
    default: return EXP_ANY;
    }
}

static void reach_state(fmi2Component c, int S, double *t) {
    *t = 0;
    if (S == S_INST) return;
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "reaching the state");
    must(W_EnterInitializationMode(c), "reaching the state");
    if (S == S_INIT) return;
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "reaching the state");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    for (int i = 0; i < 2; i++) {
        st = W_DoStep(c, *t, 1e-4, 1);
        must(st, "reaching the state");
        check_outputs(c, "fmi2DoStep", st);
        *t += 1e-4;
    }
    if (S == S_TERM) must(W_Terminate(c), "reaching the terminated state");
    if (S == S_ERR) {
        fmi2ValueReference bad = 0xFFFFFFFFu;
        fmi2Real x = 0;
        expect(W_SetReal(c, &bad, 1, &x), EXP_ERROR, "an invalid value reference, to reach the error state");
    }
}

static void run_state_case(const Case *k) {
    int f = k->a, S = k->b;
    if (f < 0 || f >= N_F || S < 0 || S >= N_STATES) return;
    const Var *v = k->var >= 0 ? &vars[k->var] : NULL;
    double t = 0;
    fmi2Component c = inst();
    fmi2FMUstate pre = NULL;
    if ((f == F_SETSTATE || f == F_FREESTATE || f == F_SIZE || f == F_SER) && cap_getset) {
        /* A state to use, from step mode; Reset back to instantiated. */
        reach_state(c, S_STEP, &t);
        must(W_GetFMUstate(c, &pre), "getting a state to use");
        must(W_Reset(c), "fmi2Reset after getting a state");
    }
    reach_state(c, S, &t);
    int exp = expect_for(f, S, v);
    char why[200];
    snprintf(why, sizeof why, "%s in state %s", f_names[f], state_names[S]);
    fmi2ValueReference vr = v ? v->vr : 0;
    fmi2Real r = v && v->has_start ? v->start : 0, dv = 1;
    fmi2Integer iv = (fmi2Integer)r, ord = 1;
    fmi2String sv = v && v->start_str ? v->start_str : "";
    fmi2Status s = fmi2OK, stv;
    fmi2FMUstate st = NULL;
    size_t n = 0;
    char *buf = NULL;
    switch (f) {
    case F_PLATFORM: W_GetTypesPlatform(); break;
    case F_VERSION: W_GetVersion(); break;
    case F_DEBUG: s = W_SetDebugLogging(c, 1, 0, NULL); break;
    case F_SETUP: s = W_SetupExperiment(c, 0, 0, 0, 0, 0); break;
    case F_ENTER: s = W_EnterInitializationMode(c); break;
    case F_EXIT: s = W_ExitInitializationMode(c); check_outputs(c, "fmi2ExitInitializationMode", s); break;
    case F_TERMINATE: s = W_Terminate(c); break;
    case F_RESET: s = W_Reset(c); break;
    case F_GETR: s = W_GetReal(c, &vr, 1, &r); break;
    case F_GETI: s = W_GetInteger(c, &vr, 1, &iv); break;
    case F_GETB: s = W_GetBoolean(c, &vr, 1, &iv); break;
    case F_GETS: s = W_GetString(c, &vr, 1, &sv); break;
    case F_SETR_FIXED: case F_SETR_TUNABLE: case F_SETR_INPUT: case F_SETR_OUTPUT:
        s = W_SetReal(c, &vr, 1, &r);
        break;
    case F_SETI: s = W_SetInteger(c, &vr, 1, &iv); break;
    case F_SETB: s = W_SetBoolean(c, &vr, 1, &iv); break;
    case F_SETS: s = W_SetString(c, &vr, 1, &sv); break;
    case F_GETSTATE:
        s = W_GetFMUstate(c, &st);
        if (okish(s) && st) W_FreeFMUstate(c, &st);
        break;
    case F_SETSTATE: s = W_SetFMUstate(c, pre); break;
    case F_FREESTATE: s = W_FreeFMUstate(c, &pre); break;
    case F_SIZE: s = W_SerializedFMUstateSize(c, pre, &n); break;
    case F_SER: {
        size_t m = 0;
        g_notrace = 1;
        fmi2Status a = pre ? fmi2SerializedFMUstateSize(c, pre, &m) : fmi2Error;
        g_notrace = 0;
        if (a != fmi2OK || m == 0 || m > BLOB_MAX) m = ref_blob_len ? ref_blob_len : 4096;
        buf = malloc(m);
        s = W_SerializeFMUstate(c, pre, buf, m);
        break;
    }
    case F_DESER:
        blob_label = "reference serialized state";
        s = W_DeSerializeFMUstate(c, ref_blob, ref_blob_len, &st);
        if (okish(s) && st) W_FreeFMUstate(c, &st);
        break;
    case F_DIRDER: s = W_GetDirectionalDerivative(c, &vr, 1, &vr, 1, &dv, &r); break;
    case F_SETDER: s = W_SetRealInputDerivatives(c, &vr, 1, &ord, &dv); break;
    case F_GETDER: s = W_GetRealOutputDerivatives(c, &vr, 1, &ord, &r); break;
    case F_DOSTEP: s = W_DoStep(c, t, 1e-4, 1); check_outputs(c, "fmi2DoStep", s); break;
    case F_CANCEL: s = W_CancelStep(c); break;
    case F_STATUS: s = W_GetStatus(c, fmi2DoStepStatus, &stv); break;
    case F_RSTATUS: s = W_GetRealStatus(c, fmi2LastSuccessfulTime, &r); break;
    case F_ISTATUS: s = W_GetIntegerStatus(c, fmi2DoStepStatus, &iv); break;
    case F_BSTATUS: s = W_GetBooleanStatus(c, fmi2Terminated, &iv); break;
    case F_SSTATUS: s = W_GetStringStatus(c, fmi2PendingStatus, &sv); break;
    default: W_FreeInstance(c); return;
    }
    expect(s, exp, why);
    free(buf);
    W_FreeInstance(c);
}

/* --- bitflips --- */
static void produce_reference_state(void) {
    double t;
    fmi2Component c = default_run(&t, 5);
    fmi2FMUstate s = NULL;
    size_t n = 0;
    must(W_GetFMUstate(c, &s), "fmi2GetFMUstate after 5 steps");
    must(W_SerializedFMUstateSize(c, s, &n), "fmi2SerializedFMUstateSize");
    if (n == 0 || n > BLOB_MAX - sizeof(size_t))
        fail(K_SETUP, "fmi2SerializedFMUstateSize gave %zu bytes", n);
    must(W_SerializeFMUstate(c, s, blob_shm + sizeof(size_t), n), "fmi2SerializeFMUstate");
    memcpy(blob_shm, &n, sizeof n);
    W_FreeFMUstate(c, &s);
    W_FreeInstance(c);
}

/* k->a: bit position, or -1 all zero, -2 all 0xFF, -3 one byte short, -4 one byte extra. */
static void run_bitflip(const Case *k) {
    double t;
    fmi2Component c = default_run(&t, 0);
    size_t n = ref_blob_len;
    char *b = malloc(n + 1);
    if (!b) fail(K_SETUP, "malloc");
    memcpy(b, ref_blob, n);
    b[n] = 'x';
    char label[160];
    int exp = EXP_ANY;
    size_t len = n;
    if (k->a >= 0) {
        size_t bit = (size_t)k->seed;
        b[bit / 8] ^= (char)(1u << (bit % 8));
        snprintf(label, sizeof label, "reference state with bit %zu (byte %zu, bit %zu) flipped", bit, bit / 8, bit % 8);
    } else if (k->a == -1) {
        memset(b, 0, n);
        snprintf(label, sizeof label, "%zu zero bytes", n);
    } else if (k->a == -2) {
        memset(b, 0xFF, n);
        snprintf(label, sizeof label, "%zu bytes 0xFF", n);
    } else if (k->a == -3) {
        len = n - 1;
        exp = EXP_ERROR;
        snprintf(label, sizeof label, "reference state less its last byte");
    } else {
        len = n + 1;
        exp = EXP_ERROR;
        snprintf(label, sizeof label, "reference state plus one byte");
    }
    blob_label = label;
    fmi2FMUstate s = NULL;
    fmi2Status st = W_DeSerializeFMUstate(c, b, len, &s);
    expect(st, exp, label);
    cur->aux_valid = 1;
    cur->aux = st != fmi2OK;
    if (st == fmi2OK) {
        fmi2Status a = W_SetFMUstate(c, s);
        check_outputs(c, "fmi2SetFMUstate", a);
        if (okish(a)) {
            fmi2Real tt = t;
            if (okish(W_GetRealStatus(c, fmi2LastSuccessfulTime, &tt)) && isfinite(tt)) t = tt;
            else t = 5e-4;
            a = W_DoStep(c, t, 1e-4, 1);
            check_outputs(c, "fmi2DoStep", a);
        }
        W_FreeFMUstate(c, &s);
    }
    free(b);
    W_FreeInstance(c);
}

/* --- random --- */
static double pick_real(const Var *v) {
    if (chance(25)) {
        static const double ex[] = {0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e300, -1e300, DBL_MAX, -DBL_MAX,
                                    NAN, INFINITY, -INFINITY};
        return ex[rnd(12)];
    }
    double s = v->has_start ? v->start : 0;
    switch (rnd(7)) {
    case 0: return v->has_min ? v->min : s;
    case 1: return v->has_max ? v->max : s;
    case 2: return v->has_min ? nextafter(v->min, -INFINITY) : -s;
    case 3: return v->has_max ? nextafter(v->max, INFINITY) : s * 2;
    case 4: return s * pow(10.0, (double)((int)rnd(25) - 12));
    case 5: return s * pow(10.0, (double)((int)rnd(601) - 300));
    default: return s;
    }
}

static int pick_int(const Var *v) {
    if (chance(20)) {
        static const int ex[] = {INT_MIN, INT_MAX, -1, 0, 1};
        return ex[rnd(5)];
    }
    double s = v->has_start ? v->start : 0;
    double x;
    switch (rnd(6)) {
    case 0: x = v->has_min ? v->min : s; break;
    case 1: x = v->has_max ? v->max : s; break;
    case 2: x = v->has_min ? v->min - 1 : s - 1; break;
    case 3: x = v->has_max ? v->max + 1 : s + 1; break;
    case 4: x = s * pow(10.0, (double)rnd(10)); break;
    default: x = s;
    }
    if (!(x >= INT_MIN)) x = INT_MIN;
    if (x > INT_MAX) x = INT_MAX;
    return (int)x;
}

static const char *pick_string(const Var *v) {
    if (chance(50)) return v->start_str ? v->start_str : "";
    return str_extremes[rnd(4)];
}

/* n variables of a class, mostly valid (settable first when setting); *bad when one is not. */
static void pick_vrs(int cl, int setting, fmi2ValueReference *vr, const Var **vv, size_t n, int *bad) {
    *bad = 0;
    for (size_t i = 0; i < n; i++) {
        if (ncls[cl] == 0 || chance(10)) {
            fmi2ValueReference choices[3] = {0xFFFFFFFFu, nvars_vr, other_type_vr_ok[cl] ? other_type_vr[cl] : nvars_vr};
            vr[i] = choices[rnd(3)];
            vv[i] = NULL;
            *bad = 1;
            continue;
        }
        int vi = cidx[cl][rnd((uint64_t)ncls[cl])];
        if (setting && chance(80)) {
            for (int tries = 0; tries < 20 && !settable(&vars[vi]); tries++) vi = cidx[cl][rnd((uint64_t)ncls[cl])];
        }
        vr[i] = vars[vi].vr;
        vv[i] = &vars[vi];
    }
}

enum { R_SETUP, R_ENTER, R_EXIT, R_DOSTEP, R_TERMINATE, R_RESET, R_SETR, R_SETI, R_SETB, R_SETS, R_GETR,
       R_GETI, R_GETB, R_GETS, R_GETSTATE, R_SETSTATE, R_FREESTATE, R_SERDES, R_DEBUG, R_SETDER, R_GETDER,
       R_DIRDER, R_CANCEL, R_STATUS, R_REINST, R_PLATFORM, N_R };

static int natural_op(int S) {
    uint64_t x = rnd(100);
    switch (S) {
    case S_INST: return x < 40 ? R_SETUP : x < 80 ? R_ENTER : R_SETR;
    case S_INIT: return x < 40 ? R_SETR : x < 50 ? (chance(50) ? R_SETI : R_SETB) : x < 90 ? R_EXIT : R_GETR;
    case S_STEP:
        return x < 50 ? R_DOSTEP : x < 75 ? R_SETR : x < 85 ? R_GETR : x < 90 ? R_GETSTATE : x < 95 ? R_SETSTATE
                                                                                               : R_TERMINATE;
    case S_TERM: return x < 60 ? R_RESET : R_GETR;
    default: return x < 70 ? R_RESET : R_GETR;
    }
}

static void track(int *S, fmi2Status s) {
    if (s == fmi2Error) *S = S_ERR;
    else if (s == fmi2Discard) *S = S_UNKNOWN;
}

static void run_random(const Case *k) {
    rng = k->seed;
    int S = S_INST;
    double t = 0, ts[2] = {0, 0};
    fmi2FMUstate slot[2] = {NULL, NULL};
    fmi2Component c = inst();
    int ncalls = 1 + (int)rnd(40);
    for (int call = 0; call < ncalls; call++) {
        int op = chance(70) ? natural_op(S) : (int)rnd(N_R);
        fmi2Status s = fmi2OK;
        int exp = EXP_ANY;
        char why[160];
        snprintf(why, sizeof why, "state %s", S == S_UNKNOWN ? "unknown" : state_names[S]);
        switch (op) {
        case R_SETUP: {
            static const double t0s[] = {0, 0, 0, 0, 1.5, -1, NAN, INFINITY, 1e300};
            static const double tols[] = {1e-6, 0, -1, NAN};
            static const double stops[] = {1, 0, -1, NAN, 1e300};
            double t0 = t0s[rnd(9)];
            exp = expect_for(F_SETUP, S, NULL);
            s = W_SetupExperiment(c, (int)rnd(2), tols[rnd(4)], t0, (int)rnd(2), stops[rnd(5)]);
            expect(s, exp, why);
            if (okish(s)) t = isfinite(t0) ? t0 : 0;
            track(&S, s);
            break;
        }
        case R_ENTER:
            exp = expect_for(F_ENTER, S, NULL);
            s = W_EnterInitializationMode(c);
            expect(s, exp, why);
            if (okish(s) && S != S_UNKNOWN) S = S_INIT;
            track(&S, s);
            break;
        case R_EXIT:
            exp = expect_for(F_EXIT, S, NULL);
            s = W_ExitInitializationMode(c);
            expect(s, exp, why);
            check_outputs(c, "fmi2ExitInitializationMode", s);
            if (okish(s) && S != S_UNKNOWN) S = S_STEP;
            track(&S, s);
            break;
        case R_DOSTEP: {
            static const double hs[] = {0, 1e-3, 1e-6, -1e-4, 1e300, NAN, INFINITY, 5e-324, 1e-2, 2e-4};
            double h = chance(70) ? 1e-4 : hs[rnd(10)];
            static const double tcs[] = {0, -1, 1e300, NAN};
            double tc = chance(85) ? t : chance(50) ? t + 1e-3 : tcs[rnd(4)];
            exp = expect_for(F_DOSTEP, S, NULL);
            s = W_DoStep(c, tc, h, (int)rnd(2));
            expect(s, exp, why);
            check_outputs(c, "fmi2DoStep", s);
            if (okish(s)) t = tc + h;
            track(&S, s);
            break;
        }
        case R_TERMINATE:
            exp = expect_for(F_TERMINATE, S, NULL);
            s = W_Terminate(c);
            expect(s, exp, why);
            if (okish(s) && S != S_UNKNOWN) S = S_TERM;
            track(&S, s);
            break;
        case R_RESET:
            s = W_Reset(c);
            if (okish(s)) S = S_INST, t = 0;
            track(&S, s);
            break;
        case R_SETR: case R_SETI: case R_SETB: case R_SETS: {
            int cl = op == R_SETR ? T_REAL : op == R_SETI ? T_INTEGER : op == R_SETB ? T_BOOLEAN : T_STRING;
            size_t n = chance(80) ? 1 : 1 + rnd(3);
            fmi2ValueReference vr[3];
            const Var *vv[3];
            int bad;
            pick_vrs(cl, 1, vr, vv, n, &bad);
            fmi2Real rv[3];
            fmi2Integer iv[3];
            fmi2String sv[3];
            exp = EXP_ANY;
            for (size_t i = 0; i < n; i++) {
                int e = expect_set(vv[i], S);
                if (e == EXP_ERROR) exp = EXP_ERROR;
                if (!vv[i]) rv[i] = 0, iv[i] = 0, sv[i] = "";
                else if (cl == T_REAL) rv[i] = pick_real(vv[i]);
                else if (cl == T_INTEGER) iv[i] = pick_int(vv[i]);
                else if (cl == T_BOOLEAN) iv[i] = chance(85) ? (int)rnd(2) : (chance(50) ? 2 : -1);
                else sv[i] = pick_string(vv[i]);
            }
            if (cl == T_REAL) s = W_SetReal(c, vr, n, rv);
            else if (cl == T_INTEGER) s = W_SetInteger(c, vr, n, iv);
            else if (cl == T_BOOLEAN) s = W_SetBoolean(c, vr, n, iv);
            else s = W_SetString(c, vr, n, sv);
            expect(s, exp, bad ? "an invalid value reference" : why);
            if (S == S_STEP) check_outputs(c, cl == T_REAL ? "fmi2SetReal" : cl == T_INTEGER ? "fmi2SetInteger"
                                                : cl == T_BOOLEAN ? "fmi2SetBoolean" : "fmi2SetString", s);
            track(&S, s);
            break;
        }
        case R_GETR: case R_GETI: case R_GETB: case R_GETS: {
            int cl = op == R_GETR ? T_REAL : op == R_GETI ? T_INTEGER : op == R_GETB ? T_BOOLEAN : T_STRING;
            size_t n = 1 + rnd(4);
            fmi2ValueReference vr[4];
            const Var *vv[4];
            int bad;
            pick_vrs(cl, 0, vr, vv, n, &bad);
            fmi2Real rv[4];
            fmi2Integer iv[4];
            fmi2String sv[4];
            int f = cl == T_REAL ? F_GETR : cl == T_INTEGER ? F_GETI : cl == T_BOOLEAN ? F_GETB : F_GETS;
            exp = bad ? EXP_ERROR : expect_for(f, S, NULL);
            if (cl == T_REAL) s = W_GetReal(c, vr, n, rv);
            else if (cl == T_INTEGER) s = W_GetInteger(c, vr, n, iv);
            else if (cl == T_BOOLEAN) s = W_GetBoolean(c, vr, n, iv);
            else s = W_GetString(c, vr, n, sv);
            expect(s, exp, bad ? "an invalid value reference" : why);
            track(&S, s);
            break;
        }
        case R_GETSTATE: {
            int j = (int)rnd(2);
            exp = expect_for(F_GETSTATE, S, NULL);
            s = W_GetFMUstate(c, &slot[j]);
            expect(s, exp, why);
            if (okish(s)) ts[j] = t;
            track(&S, s);
            break;
        }
        case R_SETSTATE: {
            int j = (int)rnd(2);
            exp = slot[j] ? expect_for(F_SETSTATE, S, NULL) : EXP_ERROR;
            s = W_SetFMUstate(c, slot[j]);
            expect(s, exp, slot[j] ? why : "NULL state");
            if (okish(s)) S = S_UNKNOWN, t = ts[j];
            track(&S, s);
            break;
        }
        case R_FREESTATE: {
            int j = (int)rnd(2);
            s = W_FreeFMUstate(c, &slot[j]);
            slot[j] = NULL;
            track(&S, s);
            break;
        }
        case R_SERDES: {
            int j = (int)rnd(2);
            if (!slot[j]) break;
            size_t n = 0;
            s = W_SerializedFMUstateSize(c, slot[j], &n);
            track(&S, s);
            if (!okish(s) || n == 0 || n > BLOB_MAX) break;
            char *b = malloc(n);
            if (!b) break;
            s = W_SerializeFMUstate(c, slot[j], b, n);
            track(&S, s);
            if (okish(s)) {
                if (slot[1 - j]) W_FreeFMUstate(c, &slot[1 - j]);
                slot[1 - j] = NULL;
                blob_label = "the state just serialized";
                s = W_DeSerializeFMUstate(c, b, n, &slot[1 - j]);
                if (okish(s)) ts[1 - j] = ts[j];
                else slot[1 - j] = NULL;
                track(&S, s);
            }
            free(b);
            break;
        }
        case R_DEBUG: {
            static const char *const cats[] = {"logEvents", "logStatusWarning", "logStatusError", "logAll"};
            size_t n = rnd(3);
            fmi2String cs[2];
            for (size_t i = 0; i < n; i++) cs[i] = cats[rnd(4)];
            s = W_SetDebugLogging(c, (int)rnd(2), n, n ? cs : NULL);
            track(&S, s);
            break;
        }
        case R_SETDER: {
            int vi = first_var(T_REAL, is_input);
            fmi2ValueReference vr = vi >= 0 ? vars[vi].vr : 0xFFFFFFFFu;
            static const int ords[] = {1, 1, 1, 2, 0, -1};
            fmi2Integer o = ords[rnd(6)];
            fmi2Real d = vi >= 0 ? pick_real(&vars[vi]) : 0;
            exp = vi >= 0 ? expect_for(F_SETDER, S, NULL) : EXP_ERROR;
            s = W_SetRealInputDerivatives(c, &vr, 1, &o, &d);
            expect(s, exp, why);
            track(&S, s);
            break;
        }
        case R_GETDER: {
            int vi = first_var(T_REAL, is_output);
            fmi2ValueReference vr = vi >= 0 ? vars[vi].vr : 0xFFFFFFFFu;
            fmi2Integer o = chance(80) ? 1 : (int)rnd(4) - 1;
            fmi2Real d;
            exp = vi >= 0 ? expect_for(F_GETDER, S, NULL) : EXP_ERROR;
            s = W_GetRealOutputDerivatives(c, &vr, 1, &o, &d);
            expect(s, exp, why);
            track(&S, s);
            break;
        }
        case R_DIRDER: {
            fmi2ValueReference vr = ncls[T_REAL] ? cvr[T_REAL][0] : 0;
            fmi2Real dv = 1, out;
            exp = expect_for(F_DIRDER, S, NULL);
            s = W_GetDirectionalDerivative(c, &vr, 1, &vr, 1, &dv, &out);
            expect(s, exp, why);
            track(&S, s);
            break;
        }
        case R_CANCEL:
            exp = expect_for(F_CANCEL, S, NULL);
            s = W_CancelStep(c);
            expect(s, exp, why);
            track(&S, s);
            break;
        case R_STATUS: {
            int kind = chance(90) ? (int)rnd(4) : 99;
            fmi2Status sv;
            fmi2Real rv;
            fmi2Integer iv;
            fmi2String stv;
            exp = expect_for(F_STATUS, S, NULL);
            switch (rnd(5)) {
            case 0: s = W_GetStatus(c, kind, &sv); break;
            case 1: s = W_GetRealStatus(c, kind, &rv); break;
            case 2: s = W_GetIntegerStatus(c, kind, &iv); break;
            case 3: s = W_GetBooleanStatus(c, kind, &iv); break;
            default: s = W_GetStringStatus(c, kind, &stv); break;
            }
            expect(s, exp, why);
            track(&S, s);
            break;
        }
        case R_REINST:
            W_FreeInstance(c);
            slot[0] = slot[1] = NULL;
            c = inst();
            S = S_INST;
            t = 0;
            break;
        default:
            W_GetTypesPlatform();
            W_GetVersion();
            break;
        }
    }
    for (int j = 0; j < 2; j++)
        if (slot[j]) W_FreeFMUstate(c, &slot[j]);
    W_FreeInstance(c);
}

/* ------------------------------------------------------------------------------------------ */
/* Model Exchange (FMI 2.0 section 3): the categories me-*, run when the FMU declares          */
/* <ModelExchange>. nx is the length of <Derivatives>, nz numberOfEventIndicators.             */

static const char *size_label(size_t n) {
    char *b = fb();
    if (n == SIZE_MAX) snprintf(b, 2048, "SIZE_MAX");
    else if (n == (size_t)1 << 40) snprintf(b, 2048, "2^40");
    else snprintf(b, 2048, "%zu", n);
    return b;
}

/* An array argument: its values when there are few and the array holds n of them. */
static const char *me_array(const fmi2Real *v, size_t n, size_t avail) {
    if (!v) return "NULL";
    if (n > avail || n > 8 || g_readall) return "x";
    return reals(v, n);
}

static size_t g_me_avail = SIZE_MAX; /* elements the array of the next call really holds */

static fmi2Status W_EnterEventMode(fmi2Component c) {
    begin("fmi2EnterEventMode(%s)", cn(c));
    return fin(fmi2EnterEventMode(c));
}
static fmi2Status W_NewDiscreteStates(fmi2Component c, fmi2EventInfo *e) {
    begin("fmi2NewDiscreteStates(%s, %s)", cn(c), e ? "&eventInfo" : "NULL");
    fmi2Status s = done(fmi2NewDiscreteStates(c, e));
    if (!g_notrace && okish(s) && e) {
        tr(" = {newDiscreteStatesNeeded=%d, terminateSimulation=%d, valuesOfContinuousStatesChanged=%d",
           e->newDiscreteStatesNeeded, e->terminateSimulation, e->valuesOfContinuousStatesChanged);
        if (e->nextEventTimeDefined) tr(", nextEventTime=%.17g}", e->nextEventTime);
        else tr("}");
    }
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_EnterContinuousTimeMode(fmi2Component c) {
    begin("fmi2EnterContinuousTimeMode(%s)", cn(c));
    return fin(fmi2EnterContinuousTimeMode(c));
}
static fmi2Status W_CompletedIntegratorStep(fmi2Component c, int noSet, fmi2Boolean *enter, fmi2Boolean *term) {
    begin("fmi2CompletedIntegratorStep(%s, %d, %s, %s)", cn(c), noSet, enter ? "&enterEventMode" : "NULL",
          term ? "&terminateSimulation" : "NULL");
    fmi2Status s = done(fmi2CompletedIntegratorStep(c, noSet, enter, term));
    if (!g_notrace && okish(s) && enter && term) tr(" = {enterEventMode=%d, terminateSimulation=%d}", *enter, *term);
    if (!g_notrace) tr("\n");
    return s;
}
static fmi2Status W_SetTime(fmi2Component c, double t) {
    begin("fmi2SetTime(%s, %.17g)", cn(c), t);
    return fin(fmi2SetTime(c, t));
}
static fmi2Status W_SetContinuousStates(fmi2Component c, const fmi2Real *x, size_t n) {
    begin("fmi2SetContinuousStates(%s, %s, %s)", cn(c), me_array(x, n, g_me_avail), size_label(n));
    g_me_avail = SIZE_MAX;
    return fin(fmi2SetContinuousStates(c, x, n));
}
#define ME_GETTER(W, F, label)                                                                   \
    static fmi2Status W(fmi2Component c, fmi2Real *x, size_t n) {                                \
        begin(#F "(%s, %s, %s)", cn(c), x ? label : "NULL", size_label(n));                       \
        size_t avail = g_me_avail;                                                               \
        g_me_avail = SIZE_MAX;                                                                   \
        fmi2Status s = done(F(c, x, n));                                                         \
        if (!g_notrace && okish(s) && x && n <= 6 && n <= avail && !g_readall) tr(" = %s", reals(x, n)); \
        if (!g_notrace) tr("\n");                                                                \
        return s;                                                                                \
    }
ME_GETTER(W_GetDerivatives, fmi2GetDerivatives, "dx")
ME_GETTER(W_GetEventIndicators, fmi2GetEventIndicators, "z")
ME_GETTER(W_GetContinuousStates, fmi2GetContinuousStates, "x")
ME_GETTER(W_GetNominalsOfContinuousStates, fmi2GetNominalsOfContinuousStates, "nominals")

/* The buffers of nx states, derivatives and nominals and nz indicators (+1: never empty). */
static fmi2Real *me_x, *me_dx, *me_z, *me_z2, *me_nom;
static fmi2Real *me_seed, *me_out;

static void me_alloc(void) {
    size_t n = (size_t)(me_nx > md_nz ? me_nx : md_nz) + 1;
    size_t m = (size_t)ncls[T_REAL] + 2 * (size_t)me_nx + 1;
    me_x = calloc(n, sizeof *me_x);
    me_dx = calloc(n, sizeof *me_dx);
    me_z = calloc(n, sizeof *me_z);
    me_z2 = calloc(n, sizeof *me_z2);
    me_nom = calloc(n, sizeof *me_nom);
    me_seed = calloc(m, sizeof *me_seed);
    me_out = calloc(m, sizeof *me_out);
    if (!me_x || !me_dx || !me_z || !me_z2 || !me_nom || !me_seed || !me_out) exit(2);
}
static void me_free(void) {
    free(me_x), free(me_dx), free(me_z), free(me_z2), free(me_nom), free(me_seed), free(me_out);
}

/* fmi2Discard and fmi2Error must say why: a message logged during the call. */
static void me_logged(fmi2Component c, fmi2Status s) {
    if (c && (s == fmi2Error || s == fmi2Discard) && cur->logs == g_log_mark)
        fail(K_WRONG, "%s returned %s without a log message (the FMU must say why)", cur->pending, sname(s));
}

static void me_expect(fmi2Component c, fmi2Status s, int exp, const char *why) {
    expect(s, exp, why);
    me_logged(c, s);
}

/* The n values a call returned with fmi2OK/fmi2Warning are finite. */
static void me_finite(fmi2Status s, const fmi2Real *v, size_t n, const char *what, int states) {
    if (!okish(s)) return;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            int vi = states && i < (size_t)me_nx ? find_vr(T_REAL, me_xvr[i]) : -1;
            fail(K_NONFINITE, "%s returned %s with %s[%zu]%s%s%s = %.17g", cur->pending, sname(s), what, i,
                 vi >= 0 ? " (" : "", vi >= 0 ? vars[vi].name : "", vi >= 0 ? ")" : "", v[i]);
        }
}

/* After a hostile call: fmi2GetDerivatives, fmi2GetEventIndicators and fmi2GetReal of every Real
 * variable (and the Integer and Boolean ones). Any value returned with fmi2OK/fmi2Warning must
 * be finite (a Boolean 0 or 1); fmi2Discard or fmi2Error is fine with a log message. */
static void me_reads(fmi2Component c, const char *after) {
    fmi2Status s;
    if (me_nx) {
        s = W_GetDerivatives(c, me_dx, (size_t)me_nx);
        me_logged(c, s);
        me_finite(s, me_dx, (size_t)me_nx, "the derivative", 1);
    }
    if (md_nz) {
        s = W_GetEventIndicators(c, me_z, (size_t)md_nz);
        me_logged(c, s);
        me_finite(s, me_z, (size_t)md_nz, "event indicator", 0);
    }
    size_t n = (size_t)ncls[T_REAL];
    if (n) {
        g_readall = 1;
        s = W_GetReal(c, cvr[T_REAL], n, rbuf);
        g_readall = 0;
        if (okish(s)) {
            for (size_t i = 0; i < n; i++)
                if (!isfinite(rbuf[i]))
                    fail(K_NONFINITE, "non-finite value %s = %.17g returned with %s (after %s)",
                         vars[cidx[T_REAL][i]].name, rbuf[i], sname(s), after);
        } else {
            me_logged(c, s);
            /* One at a time, untraced: what is returned with fmi2OK is finite. */
            g_notrace = 1;
            for (size_t i = 0; i < n; i++) {
                fmi2Real r = 0;
                fmi2Status si = W_GetReal(c, &cvr[T_REAL][i], 1, &r);
                if (okish(si) && !isfinite(r)) {
                    g_notrace = 0;
                    fail(K_NONFINITE, "non-finite value %s = %.17g returned with %s (after %s)",
                         vars[cidx[T_REAL][i]].name, r, sname(si), after);
                }
            }
            g_notrace = 0;
        }
    }
    if (ncls[T_INTEGER]) {
        g_readall = 1;
        s = W_GetInteger(c, cvr[T_INTEGER], (size_t)ncls[T_INTEGER], ibuf);
        g_readall = 0;
        me_logged(c, s);
    }
    if (ncls[T_BOOLEAN]) {
        g_readall = 1;
        s = W_GetBoolean(c, cvr[T_BOOLEAN], (size_t)ncls[T_BOOLEAN], bbuf);
        g_readall = 0;
        me_logged(c, s);
        for (int i = 0; okish(s) && i < ncls[T_BOOLEAN]; i++)
            if (bbuf[i] != 0 && bbuf[i] != 1)
                fail(K_BADVALUE, "invalid fmi2Boolean %s = %d returned with %s (after %s)",
                     vars[cidx[T_BOOLEAN][i]].name, bbuf[i], sname(s), after);
    }
}

static void set_other_base(fmi2Component c, const char *const *args, int n) {
    const char *saved[MAX_BASE];
    int ns = n_base;
    memcpy(saved, base_arg, sizeof saved);
    memcpy(base_arg, args, sizeof base_arg);
    n_base = n;
    set_base(c);
    memcpy(base_arg, saved, sizeof saved);
    n_base = ns;
}
static void set_me_base(fmi2Component c) { set_other_base(c, me_base_arg, n_me_base); }

/* fmi2Reset restores the start values: the configuration is set again. */
static fmi2Status me_reset(fmi2Component c) {
    fmi2Status s = W_Reset(c);
    if (okish(s)) {
        set_base(c);
        set_me_base(c);
    }
    return s;
}

static fmi2Component me_inst(void) {
    fmi2Component c = W_Instantiate("campaign", fmi2ModelExchange, md_guid, resource_uri, &callbacks, 0, 1);
    if (!c) fail(K_SETUP, "fmi2Instantiate(fmi2ModelExchange) returned NULL for valid arguments");
    set_base(c);
    set_me_base(c);
    return c;
}

enum { MS_INST, MS_INIT, MS_EVENT, MS_CT, MS_TERM, MS_ERR, N_MS, MS_UNKNOWN };
static const char *ms_names[] = {"instantiated", "initializationMode", "eventMode", "continuousTimeMode",
                                 "terminated", "error"};
_Static_assert(TABLE_SIZE(ms_names) == N_MS, "ms_names");

/* The event iteration: fmi2NewDiscreteStates until no more are needed (a bound of 100 rounds:
 * more is a failure, the master would loop for ever). Returns the first refusal. */
static fmi2Status me_event_iteration(fmi2Component c, fmi2EventInfo *e) {
    fmi2Status s = fmi2OK;
    for (int k = 0; k < 100; k++) {
        memset(e, 0, sizeof *e);
        s = W_NewDiscreteStates(c, e);
        me_logged(c, s);
        if (!okish(s) || !e->newDiscreteStatesNeeded) return s;
    }
    fail(K_WRONG, "fmi2NewDiscreteStates still asks for new discrete states after 100 rounds");
}

/* One explicit Euler step of h from *t in continuous-time mode, as a simple master does it;
 * the first refusal is returned (the values returned with fmi2OK checked). */
static fmi2Status me_step(fmi2Component c, double *t, double h, fmi2Boolean *enter) {
    fmi2Status s = fmi2OK;
    if (me_nx) {
        s = W_GetContinuousStates(c, me_x, (size_t)me_nx);
        me_logged(c, s);
        me_finite(s, me_x, (size_t)me_nx, "the state", 1);
        if (!okish(s)) return s;
        s = W_GetDerivatives(c, me_dx, (size_t)me_nx);
        me_logged(c, s);
        me_finite(s, me_dx, (size_t)me_nx, "the derivative", 1);
        if (!okish(s)) return s;
    }
    s = W_SetTime(c, *t + h);
    me_logged(c, s);
    if (!okish(s)) return s;
    *t += h;
    if (me_nx) {
        for (int i = 0; i < me_nx; i++) me_x[i] += h * me_dx[i];
        s = W_SetContinuousStates(c, me_x, (size_t)me_nx);
        me_logged(c, s);
        if (!okish(s)) return s;
    }
    fmi2Boolean en = 0, te = 0;
    s = W_CompletedIntegratorStep(c, 1, &en, &te);
    me_logged(c, s);
    if (okish(s) && (en != 0 && en != 1))
        fail(K_BADVALUE, "%s returned enterEventMode = %d (not an fmi2Boolean)", cur->pending, en);
    if (enter) *enter = en;
    return s;
}

/* From instantiation to state S with the default experiment (start time 0). */
static void me_reach(fmi2Component c, int S, double *t) {
    fmi2EventInfo e;
    *t = 0;
    if (S == MS_INST) return;
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "reaching the state (Model Exchange)");
    must(W_EnterInitializationMode(c), "reaching the state (Model Exchange)");
    if (S == MS_INIT) return;
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "an ordinary Model Exchange initialization");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    if (S == MS_EVENT) return;
    st = me_event_iteration(c, &e);
    must(st, "the event iteration after initialization");
    check_outputs(c, "fmi2NewDiscreteStates", st);
    must(W_EnterContinuousTimeMode(c), "reaching continuous-time mode");
    if (S == MS_CT) return;
    for (int i = 0; i < 2; i++) must(me_step(c, t, 1e-6, NULL), "two Euler steps of 1e-6 s");
    if (S == MS_TERM) must(W_Terminate(c), "reaching the terminated state");
    if (S == MS_ERR) {
        fmi2ValueReference bad = 0xFFFFFFFFu;
        fmi2Real x = 0;
        me_expect(c, W_SetReal(c, &bad, 1, &x), EXP_ERROR, "an invalid value reference, to reach the error state");
    }
}

/* --- me-states: every function in every Model Exchange state --- */
enum { MF_ENTER_EVENT, MF_NEWDISC, MF_ENTER_CT, MF_COMPLETED, MF_SETTIME, MF_SETX, MF_GETDER, MF_GETZ, MF_GETX,
       MF_NOMINALS, MF_DIRDER, MF_SETUP, MF_ENTER_INIT, MF_EXIT_INIT, MF_TERMINATE, MF_RESET, MF_DEBUG, MF_GETR,
       MF_GETR_DER, MF_SETR_FIXED, MF_SETR_TUNABLE, MF_SETR_INPUT, MF_SETR_OUTPUT, MF_SETR_STATE, MF_SETI, MF_SETB,
       MF_SETS, MF_GETSTATE, MF_SETSTATE, MF_FREESTATE, MF_SIZE, MF_SER, MF_DESER, MF_DOSTEP, MF_CANCEL,
       MF_STATUS, MF_RSTATUS, MF_SETDER, MF_GETOUTDER, MF_FREE, N_MF };
static const char *mf_names[] = {
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep",
    "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives", "fmi2GetEventIndicators",
    "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates", "fmi2GetDirectionalDerivative",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2SetDebugLogging", "fmi2GetReal", "fmi2GetReal(derivative)", "fmi2SetReal(fixed parameter)",
    "fmi2SetReal(tunable parameter)", "fmi2SetReal(input)", "fmi2SetReal(output)", "fmi2SetReal(state)",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2FreeInstance"};
_Static_assert(TABLE_SIZE(mf_names) == N_MF, "mf_names");

static int mf_var(int f) {
    switch (f) {
    case MF_GETR: case MF_GETOUTDER: { int v = first_var(T_REAL, is_output); return v >= 0 ? v : first_var(T_REAL, NULL); }
    case MF_GETR_DER: return me_nx ? find_vr(T_REAL, me_dvr[0]) : -1;
    case MF_SETR_STATE: return me_nx ? find_vr(T_REAL, me_xvr[0]) : -1;
    case MF_SETR_FIXED: return first_var(T_REAL, is_fixed_par);
    case MF_SETR_TUNABLE: return first_var(T_REAL, is_tunable_par);
    case MF_SETR_INPUT: case MF_SETDER: return first_var(T_REAL, is_input);
    case MF_SETR_OUTPUT: return first_var(T_REAL, is_plain_output);
    case MF_SETI: { int v = first_var(T_INTEGER, is_param); return v >= 0 ? v : var_to_set(T_INTEGER); }
    case MF_SETB: { int v = first_var(T_BOOLEAN, is_param); return v >= 0 ? v : var_to_set(T_BOOLEAN); }
    case MF_SETS: { int v = first_var(T_STRING, is_param); return v >= 0 ? v : var_to_set(T_STRING); }
    default: return -2;
    }
}

/* fmi2Set* in a Model Exchange state (FMI 2.0 section 3.2.3): inputs until termination, fixed
 * parameters before initialization ends, tunable ones also in event mode (not in
 * continuous-time mode), outputs and locals only with initial exact/approx before it ends. */
static int me_expect_set(const Var *v, int S) {
    if (!v) return EXP_ERROR;
    if (S == MS_UNKNOWN) return EXP_ANY;
    if (S == MS_TERM || S == MS_ERR) return EXP_ERROR;
    int early = S == MS_INST || S == MS_INIT;
    switch (v->causality) {
    case C_INPUT: return EXP_ANY;
    case C_PARAMETER:
        if (v->variability == V_CONSTANT) return EXP_ERROR;
        if (v->variability == V_FIXED) return early ? EXP_ANY : EXP_ERROR;
        return S == MS_CT ? EXP_ERROR : EXP_ANY;
    case C_OUTPUT: case C_LOCAL:
        return (v->initial == I_EXACT || v->initial == I_APPROX) && early ? EXP_ANY : EXP_ERROR;
    default: return EXP_ERROR;
    }
}

/* What the Model Exchange state machine allows: EXP_ERROR where the call is not allowed in S,
 * EXP_ANY where it is (or where the standard is not definite). The Co-Simulation functions are
 * refused in a Model Exchange instance. */
static int me_expect_for(int f, int S, const Var *v) {
    int running = S == MS_EVENT || S == MS_CT;
    if (S == MS_UNKNOWN) {
        if (f == MF_DIRDER && !me_cap_dirder) return EXP_ERROR;
        if (f >= MF_DOSTEP && f <= MF_GETOUTDER) return EXP_ERROR;
        return EXP_ANY;
    }
    switch (f) {
    case MF_ENTER_EVENT: case MF_SETTIME: case MF_TERMINATE: return running ? EXP_ANY : EXP_ERROR;
    case MF_NEWDISC: case MF_ENTER_CT: return S == MS_EVENT ? EXP_ANY : EXP_ERROR;
    case MF_COMPLETED: case MF_SETX: return S == MS_CT ? EXP_ANY : EXP_ERROR;
    case MF_GETDER: case MF_GETZ: case MF_GETX: case MF_GETR: case MF_GETR_DER:
        return S == MS_INST ? EXP_ERROR : EXP_ANY;
    case MF_DIRDER: return me_cap_dirder && S != MS_INST ? EXP_ANY : EXP_ERROR;
    case MF_SETUP: case MF_ENTER_INIT: return S == MS_INST ? EXP_ANY : EXP_ERROR;
    case MF_EXIT_INIT: return S == MS_INIT ? EXP_ANY : EXP_ERROR;
    case MF_SETR_FIXED: case MF_SETR_TUNABLE: case MF_SETR_INPUT: case MF_SETR_OUTPUT: case MF_SETR_STATE:
    case MF_SETI: case MF_SETB: case MF_SETS: return me_expect_set(v, S);
    /* A valid state of this instance, taken in continuous-time mode: getting, restoring,
     * serializing and deserializing it works in every state but the error state. */
    case MF_GETSTATE: case MF_SETSTATE: case MF_FREESTATE:
        return !me_cap_getset ? EXP_ERROR : S == MS_ERR ? EXP_ANY : EXP_OK;
    case MF_SIZE: case MF_SER: case MF_DESER:
        return !(me_cap_getset && me_cap_serialize) ? EXP_ERROR : S == MS_ERR ? EXP_ANY : EXP_OK;
    case MF_DOSTEP: case MF_CANCEL: case MF_STATUS: case MF_RSTATUS: case MF_SETDER: case MF_GETOUTDER:
        return EXP_ERROR;
    default: return EXP_ANY;
    }
}

static void run_me_state(const Case *k) {
    int f = k->a, S = k->b;
    if (f < 0 || f >= N_MF || S < 0 || S >= N_MS) return;
    const Var *v = k->var >= 0 ? &vars[k->var] : NULL;
    double t = 0;
    fmi2Component c = me_inst();
    fmi2FMUstate pre = NULL;
    char *blob = NULL;
    size_t blob_n = 0;
    if ((f == MF_SETSTATE || f == MF_FREESTATE || f == MF_SIZE || f == MF_SER || f == MF_DESER) && me_cap_getset) {
        /* A state to use, from continuous-time mode (serialized for fmi2DeSerializeFMUstate);
         * Reset back to instantiated. */
        me_reach(c, MS_CT, &t);
        must(W_GetFMUstate(c, &pre), "getting a Model Exchange state to use");
        if (f == MF_DESER && me_cap_serialize) {
            must(W_SerializedFMUstateSize(c, pre, &blob_n), "fmi2SerializedFMUstateSize");
            blob = malloc(blob_n ? blob_n : 1);
            if (!blob) fail(K_SETUP, "malloc");
            must(W_SerializeFMUstate(c, pre, blob, blob_n), "fmi2SerializeFMUstate");
        }
        must(me_reset(c), "fmi2Reset after getting a state");
    }
    me_reach(c, S, &t);
    int exp = me_expect_for(f, S, v);
    char why[200];
    snprintf(why, sizeof why, "%s in Model Exchange state %s", mf_names[f], ms_names[S]);
    fmi2ValueReference vr = v ? v->vr : 0;
    fmi2Real r = v && v->has_start ? v->start : 0, dv = 1, dz = 0;
    fmi2Integer iv = (fmi2Integer)r, ord = 1;
    fmi2String sv = v && v->start_str ? v->start_str : "";
    fmi2Status s = fmi2OK, stv;
    fmi2FMUstate st = NULL;
    fmi2EventInfo e;
    fmi2Boolean en = 0, te = 0;
    size_t n = 0;
    char *buf = NULL;
    switch (f) {
    case MF_ENTER_EVENT: s = W_EnterEventMode(c); break;
    case MF_NEWDISC: memset(&e, 0, sizeof e); s = W_NewDiscreteStates(c, &e); break;
    case MF_ENTER_CT: s = W_EnterContinuousTimeMode(c); break;
    case MF_COMPLETED: s = W_CompletedIntegratorStep(c, 1, &en, &te); break;
    case MF_SETTIME: s = W_SetTime(c, t + 1e-6); break;
    case MF_SETX: {
        /* The states the FMU gives (its start values before initialization). */
        memset(me_x, 0, sizeof *me_x * (size_t)me_nx);
        if (S != MS_INST && S != MS_ERR) {
            g_notrace = 1;
            fmi2Status a = fmi2GetContinuousStates(c, me_x, (size_t)me_nx);
            g_notrace = 0;
            if (!okish(a)) fail(K_SETUP, "fmi2GetContinuousStates in %s returned %s", ms_names[S], sname(a));
        }
        g_me_avail = (size_t)me_nx;
        s = W_SetContinuousStates(c, me_x, (size_t)me_nx);
        break;
    }
    case MF_GETDER: s = W_GetDerivatives(c, me_dx, (size_t)me_nx); me_finite(s, me_dx, (size_t)me_nx, "the derivative", 1); break;
    case MF_GETZ: s = W_GetEventIndicators(c, me_z, (size_t)md_nz); me_finite(s, me_z, (size_t)md_nz, "event indicator", 0); break;
    case MF_GETX: s = W_GetContinuousStates(c, me_x, (size_t)me_nx); me_finite(s, me_x, (size_t)me_nx, "the state", 1); break;
    case MF_NOMINALS:
        s = W_GetNominalsOfContinuousStates(c, me_nom, (size_t)me_nx);
        me_finite(s, me_nom, (size_t)me_nx, "the nominal", 1);
        for (int i = 0; okish(s) && i < me_nx; i++)
            if (!(me_nom[i] > 0))
                fail(K_BADVALUE, "%s returned the nominal %.17g for state %d (must be > 0)", cur->pending, me_nom[i], i);
        break;
    case MF_DIRDER: {
        fmi2ValueReference u = me_nx ? me_dvr[0] : 0, kn = me_nx ? me_xvr[0] : 0;
        s = W_GetDirectionalDerivative(c, &u, 1, &kn, 1, &dv, &dz);
        me_finite(s, &dz, 1, "the directional derivative", 0);
        break;
    }
    case MF_SETUP: s = W_SetupExperiment(c, 0, 0, 0, 0, 0); break;
    case MF_ENTER_INIT: s = W_EnterInitializationMode(c); break;
    case MF_EXIT_INIT: s = W_ExitInitializationMode(c); break;
    case MF_TERMINATE: s = W_Terminate(c); break;
    case MF_RESET: s = W_Reset(c); break;
    case MF_DEBUG: s = W_SetDebugLogging(c, 1, 0, NULL); break;
    case MF_GETR: case MF_GETR_DER: s = W_GetReal(c, &vr, 1, &r); me_finite(s, &r, 1, "the value", 0); break;
    case MF_SETR_FIXED: case MF_SETR_TUNABLE: case MF_SETR_INPUT: case MF_SETR_OUTPUT: case MF_SETR_STATE:
        s = W_SetReal(c, &vr, 1, &r);
        break;
    case MF_SETI: s = W_SetInteger(c, &vr, 1, &iv); break;
    case MF_SETB: s = W_SetBoolean(c, &vr, 1, &iv); break;
    case MF_SETS: s = W_SetString(c, &vr, 1, &sv); break;
    case MF_GETSTATE:
        s = W_GetFMUstate(c, &st);
        if (okish(s) && st) W_FreeFMUstate(c, &st);
        break;
    case MF_SETSTATE: s = W_SetFMUstate(c, pre); break;
    case MF_FREESTATE: s = W_FreeFMUstate(c, &pre); break;
    case MF_SIZE: s = W_SerializedFMUstateSize(c, pre, &n); break;
    case MF_SER: {
        size_t m = 0;
        g_notrace = 1;
        fmi2Status a = pre ? fmi2SerializedFMUstateSize(c, pre, &m) : fmi2Error;
        g_notrace = 0;
        if (a != fmi2OK || m == 0 || m > BLOB_MAX) m = 4096;
        buf = malloc(m);
        s = W_SerializeFMUstate(c, pre, buf, m);
        break;
    }
    case MF_DESER:
        blob_label = "a serialized Model Exchange state";
        s = W_DeSerializeFMUstate(c, blob, blob_n, &st);
        if (okish(s) && st) W_FreeFMUstate(c, &st);
        break;
    case MF_DOSTEP: s = W_DoStep(c, t, 1e-4, 1); break;
    case MF_CANCEL: s = W_CancelStep(c); break;
    case MF_STATUS: s = W_GetStatus(c, fmi2DoStepStatus, &stv); break;
    case MF_RSTATUS: s = W_GetRealStatus(c, fmi2LastSuccessfulTime, &r); break;
    case MF_SETDER: s = W_SetRealInputDerivatives(c, &vr, 1, &ord, &dv); break;
    case MF_GETOUTDER: s = W_GetRealOutputDerivatives(c, &vr, 1, &ord, &r); break;
    default:
        if (pre) W_FreeFMUstate(c, &pre);
        free(blob);
        W_FreeInstance(c);
        return;
    }
    me_expect(c, s, exp, why);
    /* Whatever the call did, what is read now is finite or refused with a message. */
    me_reads(c, mf_names[f]);
    if (pre && f != MF_FREESTATE) W_FreeFMUstate(c, &pre);
    free(buf);
    free(blob);
    W_FreeInstance(c);
}

/* --- me-values: hostile states and times --- */
static const double me_state_values[] = {NAN, INFINITY, -INFINITY, 1e300, -1e300, DBL_MAX, 5e-324};
#define N_ME_STATE_VALUES ((int)(sizeof me_state_values / sizeof me_state_values[0]))

/* After a hostile value was accepted: the master goes on (completed step, event mode, the
 * event iteration, continuous-time mode, one Euler step), reading everything in between. */
static void me_go_on(fmi2Component c, double *t, const char *after) {
    fmi2EventInfo e;
    fmi2Boolean en = 0, te = 0;
    fmi2Status s = W_CompletedIntegratorStep(c, 1, &en, &te);
    me_logged(c, s);
    if (!okish(s)) return;
    s = W_EnterEventMode(c);
    me_logged(c, s);
    if (!okish(s)) return;
    s = me_event_iteration(c, &e);
    me_reads(c, after);
    if (!okish(s)) return;
    s = W_EnterContinuousTimeMode(c);
    me_logged(c, s);
    if (!okish(s)) return;
    s = me_step(c, t, 1e-6, NULL);
    me_reads(c, "an Euler step after it");
}

/* k->a: the state slot, k->b: the value. */
static void run_me_value(const Case *k) {
    double t;
    fmi2Component c = me_inst();
    me_reach(c, MS_CT, &t);
    must(W_GetContinuousStates(c, me_x, (size_t)me_nx), "reading the states");
    me_x[k->a] = me_state_values[k->b];
    g_me_avail = (size_t)me_nx;
    fmi2Status s = W_SetContinuousStates(c, me_x, (size_t)me_nx);
    me_logged(c, s);
    me_reads(c, "fmi2SetContinuousStates");
    if (okish(s)) me_go_on(c, &t, "fmi2SetContinuousStates and the event iteration");
    W_FreeInstance(c);
}

/* fmi2SetTime values: k->a the value (the last ones relative to the current time), k->b the
 * state (event or continuous-time mode). The experiment starts at 1 s. */
static const char *const me_time_names[] = {"NaN", "inf", "-inf", "-1e300", "1e300", "DBL_MAX", "-DBL_MAX",
                                            "0.5 (before startTime = 1)", "1 - 1e-300", "1e9", "1e16",
                                            "the current time", "current + 5e-324", "current - 1e-3"};
#define N_ME_TIMES ((int)(sizeof me_time_names / sizeof me_time_names[0]))

static void run_me_time(const Case *k) {
    const double t0 = 1.0;
    fmi2EventInfo e;
    fmi2Component c = me_inst();
    must(W_SetupExperiment(c, 0, 0, t0, 0, 0), "an experiment from startTime = 1");
    must(W_EnterInitializationMode(c), "the initialization");
    fmi2Status s = W_ExitInitializationMode(c);
    must(s, "the initialization from startTime = 1");
    check_outputs(c, "fmi2ExitInitializationMode", s);
    double t = t0;
    if (k->b == MS_CT) {
        must(me_event_iteration(c, &e), "the event iteration");
        must(W_EnterContinuousTimeMode(c), "continuous-time mode");
        must(me_step(c, &t, 1e-6, NULL), "an Euler step");
    }
    const double vals[] = {NAN, INFINITY, -INFINITY, -1e300, 1e300, DBL_MAX, -DBL_MAX, 0.5, 1 - 1e-300, 1e9, 1e16,
                           t, nextafter(t, INFINITY), t - 1e-3};
    _Static_assert(sizeof vals / sizeof vals[0] == N_ME_TIMES, "me times");
    double tt = vals[k->a];
    s = W_SetTime(c, tt);
    me_expect(c, s, isfinite(tt) ? EXP_ANY : EXP_REFUSE, "a non-finite time");
    me_reads(c, "fmi2SetTime");
    if (okish(s)) {
        t = tt;
        if (k->b == MS_EVENT) {
            s = me_event_iteration(c, &e);
            me_reads(c, "fmi2SetTime and the event iteration");
            if (okish(s) && okish(W_EnterContinuousTimeMode(c))) {
                me_step(c, &t, 1e-6, NULL);
                me_reads(c, "an Euler step after it");
            }
        } else {
            me_go_on(c, &t, "fmi2SetTime and the event iteration");
        }
    }
    W_FreeInstance(c);
}

/* --- me-pointers: NULL arrays, wrong and huge lengths --- */
enum { PA_SETX, PA_GETX, PA_GETDER, PA_GETZ, PA_NOM, N_PA };
static const char *pa_names[] = {"fmi2SetContinuousStates", "fmi2GetContinuousStates", "fmi2GetDerivatives",
                                 "fmi2GetEventIndicators", "fmi2GetNominalsOfContinuousStates"};
enum { PL_HUGE_NULL, PL_HUGE_SHORT, PL_MAX_NULL, PL_MAX_SHORT, PL_PLUS1, PL_MINUS1, PL_ZERO_NULL, PL_N_NULL,
       N_PL };
static const char *pl_names[] = {"n=2^40 with NULL", "n=2^40 with an array of the model's size",
                                 "n=SIZE_MAX with NULL", "n=SIZE_MAX with an array of the model's size",
                                 "n one more than the model's, the array of the model's size",
                                 "n one less than the model's", "n=0 with NULL", "the model's n with NULL"};
_Static_assert(TABLE_SIZE(pa_names) == N_PA, "pa_names");
_Static_assert(TABLE_SIZE(pl_names) == N_PL, "pl_names");

static int pa_size(int pa) { return pa == PA_GETZ ? md_nz : me_nx; }
static int pl_applies(int pa, int pl) {
    int n = pa_size(pa);
    if (pl == PL_MINUS1 || pl == PL_N_NULL) return n > 0;
    return 1;
}

static fmi2Status call_pa(fmi2Component c, int pa, fmi2Real *x, size_t n) {
    switch (pa) {
    case PA_SETX: return W_SetContinuousStates(c, x, n);
    case PA_GETX: return W_GetContinuousStates(c, x, n);
    case PA_GETDER: return W_GetDerivatives(c, x, n);
    case PA_GETZ: return W_GetEventIndicators(c, x, n);
    default: return W_GetNominalsOfContinuousStates(c, x, n);
    }
}

/* k->a: the function, k->b: the length case, k->c: the state. */
static void run_me_array(const Case *k) {
    int pa = k->a, pl = k->b;
    double t;
    fmi2Component c = me_inst();
    me_reach(c, k->c, &t);
    size_t base = (size_t)pa_size(pa), n = 0;
    /* Arrays end at an inaccessible page: a read or write past them faults at once. */
    size_t len = pl == PL_MINUS1 ? base - 1 : base;
    fmi2Real *arr = guarded(len * sizeof(fmi2Real));
    for (size_t i = 0; i < len; i++) arr[i] = 0;
    if (pa == PA_SETX && len) {
        g_notrace = 1;
        fmi2Real *tmp = calloc(base + 1, sizeof *tmp);
        if (tmp && okish(fmi2GetContinuousStates(c, tmp, base))) memcpy(arr, tmp, len * sizeof *arr);
        free(tmp);
        g_notrace = 0;
    }
    fmi2Real *x = arr;
    switch (pl) {
    case PL_HUGE_NULL: x = NULL; n = (size_t)1 << 40; break;
    case PL_HUGE_SHORT: n = (size_t)1 << 40; break;
    case PL_MAX_NULL: x = NULL; n = SIZE_MAX; break;
    case PL_MAX_SHORT: n = SIZE_MAX; break;
    case PL_PLUS1: n = base + 1; break;
    case PL_MINUS1: n = base - 1; break;
    case PL_ZERO_NULL: x = NULL; n = 0; break;
    default: x = NULL; n = base; break;
    }
    g_me_avail = len;
    fmi2Status s = call_pa(c, pa, x, n);
    int exp = n == base && (x || n == 0) ? EXP_ANY : EXP_ERROR;
    /* In a state where the function is not allowed at all, it is refused anyway. */
    me_expect(c, s, exp, pl_names[pl]);
    me_reads(c, pa_names[pa]);
    W_FreeInstance(c);
}

/* The other pointer cases. */
enum { PO_NDS_NULL, PO_CIS_NULL_ENTER, PO_CIS_NULL_TERM, PO_CIS_NULL_BOTH, PD_HUGE_U_NULL, PD_HUGE_K_NULL,
       PD_HUGE_U_SHORT, PD_HUGE_K_SHORT, PD_MAX_U_SHORT, PD_MAX_K_SHORT, PD_BAD_U, PD_BAD_K, PD_NVARS_U,
       PD_PARAM_K, PD_OUTPUT_K, PD_INPUT_U, PD_STATE_U, PD_NAN_SEED, PD_INF_SEED, PD_NULL_SEED, PD_NULL_OUT,
       PD_NULL_U, PD_ZERO, PD_ALL_STATES, PD_OUTPUTS_INPUTS, PD_HUGE_SEED, N_PO };
static const char *po_names[] = {
    "fmi2NewDiscreteStates with NULL eventInfo", "fmi2CompletedIntegratorStep with NULL enterEventMode",
    "fmi2CompletedIntegratorStep with NULL terminateSimulation", "fmi2CompletedIntegratorStep with both NULL",
    "fmi2GetDirectionalDerivative nUnknown=2^40 with NULL arrays",
    "fmi2GetDirectionalDerivative nKnown=2^40 with NULL arrays",
    "fmi2GetDirectionalDerivative nUnknown=2^40 with 2-element arrays",
    "fmi2GetDirectionalDerivative nKnown=2^40 with 2-element arrays",
    "fmi2GetDirectionalDerivative nUnknown=SIZE_MAX with 2-element arrays",
    "fmi2GetDirectionalDerivative nKnown=SIZE_MAX with 2-element arrays",
    "fmi2GetDirectionalDerivative unknown vr 0xFFFFFFFF", "fmi2GetDirectionalDerivative known vr 0xFFFFFFFF",
    "fmi2GetDirectionalDerivative unknown vr nVars (one past the last)",
    "fmi2GetDirectionalDerivative a parameter as known", "fmi2GetDirectionalDerivative an output as known",
    "fmi2GetDirectionalDerivative an input as unknown", "fmi2GetDirectionalDerivative a state as unknown",
    "fmi2GetDirectionalDerivative NaN seed", "fmi2GetDirectionalDerivative inf seed",
    "fmi2GetDirectionalDerivative NULL seed", "fmi2GetDirectionalDerivative NULL result",
    "fmi2GetDirectionalDerivative NULL unknowns", "fmi2GetDirectionalDerivative 0 unknowns and knowns, NULL",
    "fmi2GetDirectionalDerivative every derivative along every state",
    "fmi2GetDirectionalDerivative every Real output along every input",
    "fmi2GetDirectionalDerivative seed 1e300"};
_Static_assert(TABLE_SIZE(po_names) == N_PO, "po_names");

static int po_applies(int po) {
    switch (po) {
    case PD_PARAM_K: return first_var(T_REAL, is_param) >= 0;
    case PD_OUTPUT_K: return first_var(T_REAL, is_output) >= 0;
    case PD_INPUT_U: return first_var(T_REAL, is_input) >= 0;
    case PD_OUTPUTS_INPUTS: return first_var(T_REAL, is_input) >= 0 && first_var(T_REAL, is_output) >= 0;
    default: return 1;
    }
}

/* k->a: the case, k->c: the state (event or continuous-time mode). */
static void run_me_other_pointer(const Case *k) {
    int po = k->a;
    double t;
    fmi2Component c = me_inst();
    me_reach(c, k->c, &t);
    fmi2Status s = fmi2OK;
    int exp = EXP_ERROR;
    fmi2Boolean b = 0;
    fmi2ValueReference *u2 = guarded(2 * sizeof(fmi2ValueReference)), *k2 = guarded(2 * sizeof(fmi2ValueReference));
    fmi2Real *s2 = guarded(2 * sizeof(fmi2Real)), *o2 = guarded(2 * sizeof(fmi2Real));
    u2[0] = u2[1] = me_nx ? me_dvr[0] : 0;
    k2[0] = k2[1] = me_nx ? me_xvr[0] : 0;
    s2[0] = s2[1] = 1;
    size_t huge = (size_t)1 << 40;
    switch (po) {
    case PO_NDS_NULL: s = W_NewDiscreteStates(c, NULL); break;
    case PO_CIS_NULL_ENTER: s = W_CompletedIntegratorStep(c, 1, NULL, &b); break;
    case PO_CIS_NULL_TERM: s = W_CompletedIntegratorStep(c, 1, &b, NULL); break;
    case PO_CIS_NULL_BOTH: s = W_CompletedIntegratorStep(c, 0, NULL, NULL); break;
    case PD_HUGE_U_NULL: s = W_GetDirectionalDerivative(c, NULL, huge, k2, 1, s2, NULL); break;
    case PD_HUGE_K_NULL: s = W_GetDirectionalDerivative(c, u2, 1, NULL, huge, NULL, o2); break;
    case PD_HUGE_U_SHORT: s = W_GetDirectionalDerivative(c, u2, huge, k2, 1, s2, o2); break;
    case PD_HUGE_K_SHORT: s = W_GetDirectionalDerivative(c, u2, 1, k2, huge, s2, o2); break;
    case PD_MAX_U_SHORT: s = W_GetDirectionalDerivative(c, u2, SIZE_MAX, k2, 1, s2, o2); break;
    case PD_MAX_K_SHORT: s = W_GetDirectionalDerivative(c, u2, 1, k2, SIZE_MAX, s2, o2); break;
    case PD_BAD_U: u2[0] = 0xFFFFFFFFu; s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2); break;
    case PD_BAD_K: k2[0] = 0xFFFFFFFFu; s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2); break;
    case PD_NVARS_U: u2[0] = nvars_vr; s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2); break;
    case PD_PARAM_K:
        exp = EXP_REFUSE;
        k2[0] = vars[first_var(T_REAL, is_param)].vr;
        s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2);
        break;
    case PD_OUTPUT_K:
        exp = EXP_REFUSE;
        k2[0] = vars[first_var(T_REAL, is_output)].vr;
        s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2);
        break;
    case PD_INPUT_U:
        exp = EXP_REFUSE;
        u2[0] = vars[first_var(T_REAL, is_input)].vr;
        s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2);
        break;
    case PD_STATE_U:
        exp = EXP_REFUSE;
        u2[0] = me_nx ? me_xvr[0] : 0;
        s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2);
        break;
    case PD_NAN_SEED: exp = EXP_REFUSE; s2[0] = NAN; s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2); break;
    case PD_INF_SEED: exp = EXP_REFUSE; s2[0] = INFINITY; s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2); break;
    case PD_NULL_SEED: s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, NULL, o2); break;
    case PD_NULL_OUT: s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, NULL); break;
    case PD_NULL_U: s = W_GetDirectionalDerivative(c, NULL, 1, k2, 1, s2, o2); break;
    case PD_ZERO: exp = EXP_ANY; s = W_GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, NULL); break;
    case PD_HUGE_SEED:
        exp = EXP_ANY;
        s2[0] = 1e300;
        s = W_GetDirectionalDerivative(c, u2, 1, k2, 1, s2, o2);
        me_finite(s, o2, 1, "the directional derivative", 0);
        break;
    case PD_ALL_STATES: case PD_OUTPUTS_INPUTS: {
        /* The whole Jacobian along a seed of ones: finite where it is returned with fmi2OK. */
        exp = me_cap_dirder ? EXP_ANY : EXP_ERROR;
        fmi2ValueReference *u = calloc((size_t)ncls[T_REAL] + 2 * (size_t)me_nx + 1, sizeof *u);
        fmi2ValueReference *kn = calloc((size_t)ncls[T_REAL] + 2 * (size_t)me_nx + 1, sizeof *kn);
        size_t nu = 0, nk = 0;
        if (!u || !kn) fail(K_SETUP, "calloc");
        if (po == PD_ALL_STATES) {
            for (int i = 0; i < me_nx; i++) u[nu++] = me_dvr[i], kn[nk++] = me_xvr[i];
        } else {
            for (int i = 0; i < ncls[T_REAL]; i++) {
                const Var *w = &vars[cidx[T_REAL][i]];
                if (w->causality == C_OUTPUT) u[nu++] = w->vr;
                if (w->causality == C_INPUT) kn[nk++] = w->vr;
            }
        }
        for (size_t i = 0; i < nk; i++) me_seed[i] = 1;
        s = W_GetDirectionalDerivative(c, u, nu, kn, nk, me_seed, me_out);
        me_finite(s, me_out, nu, "the directional derivative", 0);
        free(u);
        free(kn);
        break;
    }
    default: break;
    }
    me_expect(c, s, exp, po_names[po]);
    me_reads(c, po_names[po]);
    W_FreeInstance(c);
}

/* The Model Exchange functions with a NULL instance. */
static void run_me_null_instance(const Case *k) {
    fmi2Real x[2] = {0, 0};
    fmi2EventInfo e;
    fmi2Boolean a = 0, b = 0;
    fmi2Status s;
    switch (k->a) {
    case 0: s = W_EnterEventMode(NULL); break;
    case 1: s = W_NewDiscreteStates(NULL, &e); break;
    case 2: s = W_EnterContinuousTimeMode(NULL); break;
    case 3: s = W_CompletedIntegratorStep(NULL, 1, &a, &b); break;
    case 4: s = W_SetTime(NULL, 0); break;
    case 5: s = W_SetContinuousStates(NULL, x, 1); break;
    case 6: s = W_GetDerivatives(NULL, x, 1); break;
    case 7: s = W_GetEventIndicators(NULL, x, 1); break;
    case 8: s = W_GetContinuousStates(NULL, x, 1); break;
    default: s = W_GetNominalsOfContinuousStates(NULL, x, 1); break;
    }
    expect(s, EXP_ERROR, "NULL instance");
}
#define N_ME_FUNCS 10
static const char *me_func_names[N_ME_FUNCS] = {
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep",
    "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives", "fmi2GetEventIndicators",
    "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates"};

/* --- me-cross: one interface's functions and states in the other's instance --- */

/* k->a: a Model Exchange function, called on a Co-Simulation instance in k->b (0
 * initialization mode, 1 step mode): fmi2Error with a message, and the instance still runs
 * after fmi2Reset. */
static void run_me_on_cs(const Case *k) {
    double t = 0;
    fmi2Component c;
    if (k->b) {
        c = default_run(&t, 1);
    } else {
        c = inst();
        must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the setup");
        must(W_EnterInitializationMode(c), "the setup");
    }
    fmi2EventInfo e;
    fmi2Boolean a = 0, b = 0;
    size_t nx = (size_t)me_nx, nz = (size_t)md_nz;
    fmi2Status s;
    switch (k->a) {
    case 0: s = W_EnterEventMode(c); break;
    case 1: s = W_NewDiscreteStates(c, &e); break;
    case 2: s = W_EnterContinuousTimeMode(c); break;
    case 3: s = W_CompletedIntegratorStep(c, 1, &a, &b); break;
    case 4: s = W_SetTime(c, t + 1e-6); break;
    case 5:
        g_notrace = 1;
        memset(me_x, 0, sizeof *me_x * (nx + 1));
        g_notrace = 0;
        g_me_avail = nx;
        s = W_SetContinuousStates(c, me_x, nx);
        break;
    case 6: s = W_GetDerivatives(c, me_dx, nx); break;
    case 7: s = W_GetEventIndicators(c, me_z, nz); break;
    case 8: s = W_GetContinuousStates(c, me_x, nx); break;
    default: s = W_GetNominalsOfContinuousStates(c, me_nom, nx); break;
    }
    me_expect(c, s, EXP_ERROR, "a Model Exchange function on a Co-Simulation instance");
    must(W_Reset(c), "fmi2Reset after the refused call");
    W_FreeInstance(c);
    c = default_run(&t, 2);
    W_FreeInstance(c);
}

/* FMU states across the interfaces. A state taken while one interface runs (step mode, event
 * or continuous-time mode) must be refused by an instance of the other (at
 * fmi2DeSerializeFMUstate or at fmi2SetFMUstate); one taken outside of that (instantiated,
 * initialization mode, terminated) may be taken, and the instance must then still run. */
enum { XS_ME_EVENT_SER, XS_ME_CT_SER, XS_ME_CT_PTR, XS_CS_STEP_SER_EVENT, XS_CS_STEP_SER_CT, XS_CS_STEP_PTR,
       XS_ME_INST_SER, XS_ME_INIT_SER, XS_ME_TERM_SER, XS_CS_INST_SER, XS_CS_INIT_SER, XS_CS_TERM_SER,
       XS_ME_CT_SER_ME, N_XS };
static const char *xs_names[] = {
    "an event-mode state serialized into a Co-Simulation instance",
    "a continuous-time-mode state serialized into a Co-Simulation instance",
    "a continuous-time-mode state handed to a Co-Simulation instance",
    "a step-mode state serialized into a Model Exchange instance in event mode",
    "a step-mode state serialized into a Model Exchange instance in continuous-time mode",
    "a step-mode state handed to a Model Exchange instance",
    "a Model Exchange state of instantiated serialized into a Co-Simulation instance",
    "a Model Exchange state of initialization mode serialized into a Co-Simulation instance",
    "a Model Exchange state of terminated serialized into a Co-Simulation instance",
    "a Co-Simulation state of instantiated serialized into a Model Exchange instance",
    "a Co-Simulation state of initialization mode serialized into a Model Exchange instance",
    "a Co-Simulation state of terminated serialized into a Model Exchange instance",
    "a continuous-time-mode state serialized into another Model Exchange instance (control)"};
_Static_assert(TABLE_SIZE(xs_names) == N_XS, "xs_names");

static void cs_reach(fmi2Component c, int which, double *t) {
    /* which: 0 instantiated, 1 initialization mode, 2 step mode, 3 terminated */
    *t = 0;
    if (which == 0) return;
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the setup");
    must(W_EnterInitializationMode(c), "the setup");
    if (which == 1) return;
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "the initialization");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    for (int i = 0; i < 2; i++, *t += 1e-4) must(W_DoStep(c, *t, 1e-4, 1), "steps of 1e-4 s");
    if (which == 3) must(W_Terminate(c), "fmi2Terminate");
}

static char *serialize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    must(W_SerializedFMUstateSize(c, s, n), "fmi2SerializedFMUstateSize");
    char *b = malloc(*n ? *n : 1);
    if (!b) fail(K_SETUP, "malloc");
    must(W_SerializeFMUstate(c, s, b, *n), "fmi2SerializeFMUstate");
    return b;
}

static void run_me_cross_state(const Case *k) {
    int xs = k->a;
    if (!(cap_getset && cap_serialize && me_cap_getset && me_cap_serialize)) return;
    double t = 0, t2 = 0;
    int from_me = xs <= XS_ME_CT_PTR || (xs >= XS_ME_INST_SER && xs <= XS_ME_TERM_SER) || xs == XS_ME_CT_SER_ME;
    int running = xs <= XS_CS_STEP_PTR;
    int by_pointer = xs == XS_ME_CT_PTR || xs == XS_CS_STEP_PTR;
    fmi2Component src = from_me ? me_inst() : inst();
    g_c2 = NULL;
    if (from_me) {
        static const int from[] = {MS_EVENT, MS_CT, MS_CT};
        int S = xs <= XS_ME_CT_PTR ? from[xs] : xs == XS_ME_INST_SER ? MS_INST : xs == XS_ME_INIT_SER ? MS_INIT
                : xs == XS_ME_TERM_SER ? MS_TERM : MS_CT;
        me_reach(src, S, &t);
    } else {
        int which = xs <= XS_CS_STEP_PTR ? 2 : xs == XS_CS_INST_SER ? 0 : xs == XS_CS_INIT_SER ? 1 : 3;
        cs_reach(src, which, &t);
    }
    fmi2FMUstate st = NULL, st2 = NULL;
    must(W_GetFMUstate(src, &st), "fmi2GetFMUstate");
    size_t n = 0;
    char *blob = serialize(src, st, &n);
    /* The other instance, made in the state the case names. */
    int dst_me = xs == XS_ME_CT_SER_ME ? 1 : !from_me;
    fmi2Component dst = dst_me ? me_inst() : inst();
    g_c2 = dst;
    if (dst_me) me_reach(dst, xs == XS_CS_STEP_SER_EVENT ? MS_EVENT : MS_CT, &t2);
    else cs_reach(dst, 2, &t2);
    fmi2Status s;
    if (by_pointer) {
        s = W_SetFMUstate(dst, st);
        me_expect(dst, s, EXP_REFUSE, xs_names[xs]);
    } else {
        blob_label = from_me ? "a serialized Model Exchange state" : "a serialized Co-Simulation state";
        s = W_DeSerializeFMUstate(dst, blob, n, &st2);
        me_logged(dst, s);
        if (xs == XS_ME_CT_SER_ME) must(s, "deserializing a Model Exchange state in another Model Exchange instance");
        if (okish(s)) {
            s = W_SetFMUstate(dst, st2);
            if (xs == XS_ME_CT_SER_ME) must(s, "restoring a Model Exchange state into another Model Exchange instance");
            else if (running) me_expect(dst, s, EXP_REFUSE, xs_names[xs]);
            else me_logged(dst, s);
        }
    }
    /* Whatever was taken: the instance reads sanely, and runs again after fmi2Reset. */
    if (okish(s) && xs == XS_ME_CT_SER_ME) {
        must(me_step(dst, &t, 1e-6, NULL), "an Euler step from the restored state");
    }
    if (dst_me) me_reads(dst, "the state exchange");
    else {
        g_readall = 1;
        fmi2Status g = W_GetReal(dst, cvr[T_REAL], (size_t)ncls[T_REAL], rbuf);
        g_readall = 0;
        me_logged(dst, g);
        me_finite(g, rbuf, (size_t)ncls[T_REAL], "a Real variable", 0);
    }
    must(dst_me ? me_reset(dst) : W_Reset(dst), "fmi2Reset of the receiving instance");
    if (dst_me) {
        me_reach(dst, MS_CT, &t2);
        must(me_step(dst, &t2, 1e-6, NULL), "an Euler step after fmi2Reset");
    } else {
        cs_reach(dst, 2, &t2);
    }
    if (st2) W_FreeFMUstate(dst, &st2);
    W_FreeFMUstate(src, &st);
    free(blob);
    W_FreeInstance(dst);
    W_FreeInstance(src);
    g_c2 = NULL;
}

/* --- me-random: seeded random Model Exchange sequences --- */
enum { MR_SETTIME, MR_SETX, MR_GETDER, MR_GETZ, MR_GETX, MR_NOM, MR_COMPLETED, MR_ENTER_EVENT, MR_NEWDISC,
       MR_ENTER_CT, MR_SETR_INPUT, MR_SETR, MR_GETR, MR_GETSTATE, MR_SETSTATE, MR_SERDES, MR_DIRDER,
       MR_TERMINATE, MR_RESET, MR_SETUP, MR_ENTER_INIT, MR_EXIT_INIT, MR_DOSTEP, MR_REINST, N_MR };

static int me_natural_op(int S) {
    uint64_t x = rnd(100);
    switch (S) {
    case MS_INST: return x < 45 ? MR_SETUP : x < 90 ? MR_ENTER_INIT : MR_SETR;
    case MS_INIT: return x < 35 ? MR_SETR : x < 85 ? MR_EXIT_INIT : MR_GETR;
    case MS_EVENT:
        return x < 35 ? MR_NEWDISC : x < 65 ? MR_ENTER_CT : x < 75 ? MR_SETTIME : x < 85 ? MR_GETZ
               : x < 90 ? MR_SETR : x < 95 ? MR_GETSTATE : MR_GETDER;
    case MS_CT:
        return x < 22 ? MR_SETTIME : x < 44 ? MR_SETX : x < 58 ? MR_GETDER : x < 72 ? MR_GETZ : x < 80 ? MR_COMPLETED
               : x < 88 ? MR_ENTER_EVENT : x < 92 ? MR_GETX : x < 95 ? MR_SETR_INPUT : x < 97 ? MR_GETSTATE
               : MR_SETSTATE;
    case MS_TERM: return x < 60 ? MR_RESET : MR_GETR;
    default: return x < 70 ? MR_RESET : MR_GETR;
    }
}

static void me_track(int *S, fmi2Status s) {
    if (s == fmi2Error) *S = MS_ERR;
    else if (s == fmi2Discard && *S != MS_CT && *S != MS_EVENT) *S = MS_UNKNOWN;
}

static void run_me_random(const Case *k) {
    rng = k->seed;
    int S = MS_INST;
    double t = 0, ts[2] = {0, 0};
    int have_x = 0;
    fmi2FMUstate slot[2] = {NULL, NULL};
    fmi2EventInfo e;
    fmi2Component c = me_inst();
    int ncalls = 1 + (int)rnd(60);
    for (int call = 0; call < ncalls; call++) {
        int op = chance(80) ? me_natural_op(S) : (int)rnd(N_MR);
        fmi2Status s = fmi2OK;
        int exp = EXP_ANY;
        char why[160];
        snprintf(why, sizeof why, "Model Exchange state %s", S == MS_UNKNOWN ? "unknown" : ms_names[S]);
        switch (op) {
        case MR_SETTIME: {
            static const double hs[] = {1e-6, 1e-6, 1e-6, 1e-9, 1e-4, 0, 1e-3, 5e-324, 1e-2};
            double tt = t + hs[rnd(9)];
            if (chance(5)) {
                static const double bad[] = {NAN, INFINITY, -1, 1e300, -1e-3};
                tt = bad[rnd(5)];
            }
            exp = isfinite(tt) ? me_expect_for(MF_SETTIME, S, NULL) : EXP_REFUSE;
            s = W_SetTime(c, tt);
            me_expect(c, s, exp, why);
            if (okish(s)) t = tt;
            break;
        }
        case MR_SETX: {
            if (!have_x) {
                memset(me_x, 0, sizeof *me_x * (size_t)me_nx);
                if (S != MS_INST && S != MS_UNKNOWN) {
                    s = W_GetContinuousStates(c, me_x, (size_t)me_nx);
                    me_expect(c, s, me_expect_for(MF_GETX, S, NULL), why);
                    me_finite(s, me_x, (size_t)me_nx, "the state", 1);
                    me_track(&S, s);
                    if (!okish(s)) memset(me_x, 0, sizeof *me_x * (size_t)me_nx);
                }
                s = W_GetNominalsOfContinuousStates(c, me_nom, (size_t)me_nx);
                me_logged(c, s);
                me_track(&S, s);
                if (!okish(s))
                    for (int i = 0; i < me_nx; i++) me_nom[i] = 1;
                have_x = 1;
            }
            /* Near the current states: a relative perturbation of 1e-12 to 1e-1 of the nominal
             * in a few slots, now and then one slot at an extreme value. */
            for (int i = 0; i < me_nx; i++)
                if (chance(30)) {
                    double scale = pow(10.0, -(double)(1 + rnd(12)));
                    double sign = chance(50) ? 1.0 : -1.0;
                    me_x[i] += sign * scale * (isfinite(me_nom[i]) && me_nom[i] > 0 ? me_nom[i] : 1.0);
                }
            if (me_nx && chance(5)) me_x[rnd((uint64_t)me_nx)] = me_state_values[rnd(N_ME_STATE_VALUES)];
            exp = me_expect_for(MF_SETX, S, NULL);
            g_me_avail = (size_t)me_nx;
            s = W_SetContinuousStates(c, me_x, (size_t)me_nx);
            me_expect(c, s, exp, why);
            if (!okish(s)) have_x = 0;
            break;
        }
        case MR_GETDER:
            exp = me_expect_for(MF_GETDER, S, NULL);
            s = W_GetDerivatives(c, me_dx, (size_t)me_nx);
            me_expect(c, s, exp, why);
            me_finite(s, me_dx, (size_t)me_nx, "the derivative", 1);
            break;
        case MR_GETZ:
            exp = me_expect_for(MF_GETZ, S, NULL);
            s = W_GetEventIndicators(c, me_z, (size_t)md_nz);
            me_expect(c, s, exp, why);
            me_finite(s, me_z, (size_t)md_nz, "event indicator", 0);
            break;
        case MR_GETX:
            exp = me_expect_for(MF_GETX, S, NULL);
            s = W_GetContinuousStates(c, me_x, (size_t)me_nx);
            me_expect(c, s, exp, why);
            me_finite(s, me_x, (size_t)me_nx, "the state", 1);
            have_x = okish(s);
            break;
        case MR_NOM:
            s = W_GetNominalsOfContinuousStates(c, me_nom, (size_t)me_nx);
            me_logged(c, s);
            me_finite(s, me_nom, (size_t)me_nx, "the nominal", 1);
            break;
        case MR_COMPLETED: {
            fmi2Boolean en = 0, te = 0;
            exp = me_expect_for(MF_COMPLETED, S, NULL);
            s = W_CompletedIntegratorStep(c, (int)rnd(2), &en, &te);
            me_expect(c, s, exp, why);
            break;
        }
        case MR_ENTER_EVENT:
            exp = me_expect_for(MF_ENTER_EVENT, S, NULL);
            s = W_EnterEventMode(c);
            me_expect(c, s, exp, why);
            if (okish(s) && S != MS_UNKNOWN) S = MS_EVENT;
            break;
        case MR_NEWDISC:
            exp = me_expect_for(MF_NEWDISC, S, NULL);
            memset(&e, 0, sizeof e);
            s = W_NewDiscreteStates(c, &e);
            me_expect(c, s, exp, why);
            if (okish(s)) have_x = 0;
            break;
        case MR_ENTER_CT:
            exp = me_expect_for(MF_ENTER_CT, S, NULL);
            s = W_EnterContinuousTimeMode(c);
            me_expect(c, s, exp, why);
            if (okish(s) && S != MS_UNKNOWN) S = MS_CT;
            break;
        case MR_SETR_INPUT: case MR_SETR: {
            fmi2ValueReference vr[3];
            const Var *vv[3];
            int bad = 0;
            size_t n = 1;
            if (op == MR_SETR_INPUT) {
                int vi = first_var(T_REAL, is_input);
                if (vi < 0) break;
                vi = cidx[T_REAL][rnd((uint64_t)ncls[T_REAL])];
                for (int tries = 0; tries < 50 && vars[vi].causality != C_INPUT; tries++)
                    vi = cidx[T_REAL][rnd((uint64_t)ncls[T_REAL])];
                if (vars[vi].causality != C_INPUT) vi = first_var(T_REAL, is_input);
                vr[0] = vars[vi].vr;
                vv[0] = &vars[vi];
            } else {
                n = chance(80) ? 1 : 1 + rnd(3);
                pick_vrs(T_REAL, 1, vr, vv, n, &bad);
            }
            fmi2Real rv[3];
            exp = EXP_ANY;
            for (size_t i = 0; i < n; i++) {
                if (me_expect_set(vv[i], S) == EXP_ERROR) exp = EXP_ERROR;
                rv[i] = vv[i] ? pick_real(vv[i]) : 0;
                if (vv[i] && !isfinite(rv[i]) && exp == EXP_ANY) exp = EXP_REFUSE;
            }
            s = W_SetReal(c, vr, n, rv);
            me_expect(c, s, exp, bad ? "an invalid value reference" : why);
            break;
        }
        case MR_GETR: {
            size_t n = 1 + rnd(4);
            fmi2ValueReference vr[4];
            const Var *vv[4];
            int bad;
            pick_vrs(T_REAL, 0, vr, vv, n, &bad);
            fmi2Real rv[4];
            exp = bad ? EXP_ERROR : me_expect_for(MF_GETR, S, NULL);
            s = W_GetReal(c, vr, n, rv);
            me_expect(c, s, exp, bad ? "an invalid value reference" : why);
            me_finite(s, rv, n, "the value", 0);
            break;
        }
        case MR_GETSTATE: {
            int j = (int)rnd(2);
            exp = me_expect_for(MF_GETSTATE, S, NULL);
            s = W_GetFMUstate(c, &slot[j]);
            me_expect(c, s, exp, why);
            if (okish(s)) ts[j] = t;
            break;
        }
        case MR_SETSTATE: {
            int j = (int)rnd(2);
            exp = slot[j] ? (S == MS_UNKNOWN ? EXP_ANY : me_expect_for(MF_SETSTATE, S, NULL)) : EXP_ERROR;
            s = W_SetFMUstate(c, slot[j]);
            me_expect(c, s, exp, slot[j] ? why : "NULL state");
            if (okish(s)) S = MS_UNKNOWN, t = ts[j], have_x = 0;
            break;
        }
        case MR_SERDES: {
            int j = (int)rnd(2);
            if (!slot[j]) break;
            size_t n = 0;
            s = W_SerializedFMUstateSize(c, slot[j], &n);
            me_logged(c, s);
            if (!okish(s) || n == 0 || n > BLOB_MAX) break;
            char *b = malloc(n);
            if (!b) break;
            s = W_SerializeFMUstate(c, slot[j], b, n);
            me_logged(c, s);
            if (okish(s)) {
                if (slot[1 - j]) W_FreeFMUstate(c, &slot[1 - j]);
                slot[1 - j] = NULL;
                blob_label = "the state just serialized";
                s = W_DeSerializeFMUstate(c, b, n, &slot[1 - j]);
                me_expect(c, s, S == MS_ERR || S == MS_UNKNOWN ? EXP_ANY : EXP_OK, "a state just serialized");
                if (okish(s)) ts[1 - j] = ts[j];
                else slot[1 - j] = NULL;
            }
            free(b);
            break;
        }
        case MR_DIRDER: {
            if (!me_nx) break;
            fmi2ValueReference u = me_dvr[rnd((uint64_t)me_nx)], kn = me_xvr[rnd((uint64_t)me_nx)];
            fmi2Real dv = chance(90) ? 1.0 : me_state_values[rnd(N_ME_STATE_VALUES)], out = 0;
            exp = me_expect_for(MF_DIRDER, S, NULL);
            if (!isfinite(dv) && exp == EXP_ANY) exp = EXP_REFUSE;
            s = W_GetDirectionalDerivative(c, &u, 1, &kn, 1, &dv, &out);
            me_expect(c, s, exp, why);
            me_finite(s, &out, 1, "the directional derivative", 0);
            break;
        }
        case MR_TERMINATE:
            exp = me_expect_for(MF_TERMINATE, S, NULL);
            s = W_Terminate(c);
            me_expect(c, s, exp, why);
            if (okish(s) && S != MS_UNKNOWN) S = MS_TERM;
            break;
        case MR_RESET:
            s = me_reset(c);
            me_logged(c, s);
            if (okish(s)) S = MS_INST, t = 0, have_x = 0;
            break;
        case MR_SETUP: {
            static const double t0s[] = {0, 0, 0, 1.5, -1, NAN, 1e300};
            double t0 = t0s[rnd(7)];
            exp = isfinite(t0) ? me_expect_for(MF_SETUP, S, NULL) : EXP_REFUSE;
            if (exp == EXP_ERROR) exp = EXP_ERROR;
            s = W_SetupExperiment(c, (int)rnd(2), 1e-6, t0, 0, 0);
            me_expect(c, s, exp, why);
            if (okish(s)) t = t0;
            break;
        }
        case MR_ENTER_INIT:
            exp = me_expect_for(MF_ENTER_INIT, S, NULL);
            s = W_EnterInitializationMode(c);
            me_expect(c, s, exp, why);
            if (okish(s) && S != MS_UNKNOWN) S = MS_INIT;
            break;
        case MR_EXIT_INIT:
            exp = me_expect_for(MF_EXIT_INIT, S, NULL);
            s = W_ExitInitializationMode(c);
            me_expect(c, s, exp, why);
            if (okish(s) && S != MS_UNKNOWN) S = MS_EVENT;
            if (okish(s)) me_reads(c, "fmi2ExitInitializationMode");
            break;
        case MR_DOSTEP:
            s = W_DoStep(c, t, 1e-4, 1);
            me_expect(c, s, EXP_ERROR, "fmi2DoStep on a Model Exchange instance");
            break;
        default:
            for (int j = 0; j < 2; j++)
                if (slot[j]) W_FreeFMUstate(c, &slot[j]);
            W_FreeInstance(c);
            c = me_inst();
            S = MS_INST, t = 0, have_x = 0;
            break;
        }
        me_track(&S, s);
    }
    me_reads(c, "the sequence");
    for (int j = 0; j < 2; j++)
        if (slot[j]) W_FreeFMUstate(c, &slot[j]);
    W_FreeInstance(c);
}

/* --- me-euler: a master integrating with explicit Euler through the events --- */
static const double me_euler_h[] = {1e-6, 1e-5, 1e-4};
#define N_ME_EULER_H ((int)(sizeof me_euler_h / sizeof me_euler_h[0]))
static const char *const me_drive_names[] = {"inputs at their start values", "every Real input at start + 10",
                                             "every Real input at start - 10", "every Real input at start + 1e4",
                                             "every Real input at start - 1e4", "from the negated start states"};
static const double me_drive_offsets[] = {0, 10, -10, 1e4, -1e4, 0};
#define N_ME_DRIVES 6

/* k->a: the step size, k->b: the inputs. Every call returns; the values returned with fmi2OK are
 * finite. State events: a sign change of an event indicator over a step; time events:
 * nextEventTime, stepped onto. The loop's own calls are not traced (they would overflow the
 * trace): each event and refusal is, and a failing call is always named. */
static void run_me_euler(const Case *k) {
    double h = me_euler_h[k->a], t = 0;
    fmi2EventInfo e;
    fmi2Component c = me_inst();
    set_other_base(c, me_euler_base_arg, n_me_euler_base);
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the setup");
    must(W_EnterInitializationMode(c), "the setup");
    if (k->b) {
        for (int i = 0; i < ncls[T_REAL]; i++) {
            const Var *v = &vars[cidx[T_REAL][i]];
            if (v->causality != C_INPUT) continue;
            fmi2ValueReference vr = v->vr;
            fmi2Real x = (v->has_start ? v->start : 0) + me_drive_offsets[k->b];
            if (v->has_min && x < v->min) x = v->min;
            if (v->has_max && x > v->max) x = v->max;
            fmi2Status s = W_SetReal(c, &vr, 1, &x);
            me_logged(c, s);
        }
    }
    fmi2Status s = W_ExitInitializationMode(c);
    must(s, "the initialization");
    check_outputs(c, "fmi2ExitInitializationMode", s);
    s = me_event_iteration(c, &e);
    must(s, "the event iteration");
    must(W_EnterContinuousTimeMode(c), "continuous-time mode");
    int has_next = e.nextEventTimeDefined;
    double next = e.nextEventTime;
    long events = 0, steps = 0;
    if (k->b == N_ME_DRIVES - 1 && me_nx) {
        /* Every state negated (the speeds and deflections reversed): the drive runs into its
         * backlash at once. */
        must(W_GetContinuousStates(c, me_x, (size_t)me_nx), "the states");
        for (int i = 0; i < me_nx; i++) me_x[i] = -me_x[i];
        g_me_avail = (size_t)me_nx;
        s = W_SetContinuousStates(c, me_x, (size_t)me_nx);
        me_logged(c, s);
        if (!okish(s)) {
            W_FreeInstance(c);
            return;
        }
    }
    if (md_nz) {
        s = W_GetEventIndicators(c, me_z, (size_t)md_nz);
        must(s, "the event indicators");
        me_finite(s, me_z, (size_t)md_nz, "event indicator", 0);
    }
    g_notrace = 1;
    for (long n = 0; n < opt_me_euler_steps; n++) {
        double hh = h;
        int time_event = has_next && t + h >= next && next > t;
        if (time_event) hh = next - t;
        fmi2Boolean enter = 0;
        s = me_step(c, &t, hh, &enter);
        if (!okish(s)) break;
        steps++;
        int state_event = 0;
        if (md_nz) {
            s = W_GetEventIndicators(c, me_z2, (size_t)md_nz);
            me_logged(c, s);
            me_finite(s, me_z2, (size_t)md_nz, "event indicator", 0);
            if (!okish(s)) break;
            for (int i = 0; i < md_nz; i++)
                if ((me_z[i] > 0) != (me_z2[i] > 0)) state_event = 1;
            memcpy(me_z, me_z2, sizeof *me_z * (size_t)md_nz);
        }
        if (state_event || time_event || enter) {
            /* The first 100 events are traced with their calls. */
            int traced = events < 100;
            g_notrace = !traced;
            if (traced)
                tr("    [Euler step %ld, t = %.17g: %s event]\n", n, t,
                   state_event ? "state" : time_event ? "time" : "step");
            if (events == 100) tr("    [more events, not traced]\n");
            events++;
            s = W_EnterEventMode(c);
            me_logged(c, s);
            if (!okish(s)) break;
            s = me_event_iteration(c, &e);
            if (!okish(s)) break;
            has_next = e.nextEventTimeDefined;
            next = e.nextEventTime;
            s = W_EnterContinuousTimeMode(c);
            me_logged(c, s);
            if (!okish(s)) break;
            if (md_nz) {
                s = W_GetEventIndicators(c, me_z, (size_t)md_nz);
                me_logged(c, s);
                me_finite(s, me_z, (size_t)md_nz, "event indicator", 0);
                if (!okish(s)) break;
            }
            g_notrace = 1;
        }
        if (n % 500 == 0) {
            me_reads(c, "Euler steps");
            g_notrace = 1;
        }
    }
    g_notrace = 0;
    tr("    [%ld Euler steps of %g s to t = %.17g, %ld events; stopped by %s]\n", steps, h, t, events,
       okish(s) ? "the step bound" : sname(s));
    me_reads(c, "the Euler run");
    cur->aux_valid = 1;
    cur->aux = (int)(events > INT_MAX ? INT_MAX : events);
    W_FreeInstance(c);
}

static void me_child(const Case *k) {
    switch (k->cat) {
    case CAT_ME_STATES: run_me_state(k); break;
    case CAT_ME_VALUES:
        if (k->var == -20) run_me_value(k);
        else run_me_time(k);
        break;
    case CAT_ME_POINTERS:
        if (k->var == -30) run_me_array(k);
        else if (k->var == -31) run_me_other_pointer(k);
        else run_me_null_instance(k);
        break;
    case CAT_ME_CROSS:
        if (k->var == -40) run_me_on_cs(k);
        else run_me_cross_state(k);
        break;
    case CAT_ME_RANDOM: run_me_random(k); break;
    default: run_me_euler(k); break;
    }
}

/* ------------------------------------------------------------------------------------------ */
/* The parent: cases, children, classification, summary                                        */

typedef struct {
    long cases, failures, kinds[NKINDS];
    unsigned long long calls;
    long aux, aux_n;
    long selected, total; /* extremes subsampling */
} Stats;
static Stats stats[NCATS];
static const char *model_label;
static struct timespec t_start;

static double elapsed(void) {
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - t_start.tv_sec) + 1e-9 * (double)(now.tv_nsec - t_start.tv_nsec);
}

static void print_failure(const char *catn, const char *casename, const Slot *s) {
    printf("FAIL %s %s %s: %s\n", model_label, catn, casename, s->what);
    printf("  call sequence:\n");
    fwrite(s->trace, 1, s->trace_len, stdout);
    if (s->trace_len && s->trace[s->trace_len - 1] != '\n') printf("\n");
    printf("  last FMU message: %s\n", s->lastlog[0] ? s->lastlog : "(none)");
    fflush(stdout);
}

static void child_main(const Case *k) {
    switch (k->cat) {
    case CAT_REGRESSION: case CAT_EXTREMES: run_extreme(k); break;
    case CAT_STEPS: run_steps(k); break;
    case CAT_POINTERS:
        if (k->var == -10) run_pointer_matrix(k);
        else if (k->var == -11) run_pointer_special(k);
        else run_pointer_null_instance(k);
        break;
    case CAT_STATES: run_state_case(k); break;
    case CAT_BITFLIPS:
        if (k->a == -100) produce_reference_state();
        else run_bitflip(k);
        break;
    case CAT_RANDOM: run_random(k); break;
    default: me_child(k); break;
    }
}

typedef struct {
    pid_t pid;
    int busy;
    int killed;
    const Case *k;
    double deadline;
} Job;

static Slot *slots;
static Job *jobs;
static sigset_t chld_set;

static void finish(int j, int wstatus) {
    Job *jb = &jobs[j];
    Slot *s = &slots[j];
    const Case *k = jb->k;
    Stats *st = &stats[k->cat];
    st->cases++;
    st->calls += s->calls;
    if (jb->killed) {
        if (s->trace_len && s->trace[s->trace_len - 1] != '\n') {
            size_t room = TRACE_MAX - s->trace_len;
            snprintf(s->trace + s->trace_len, room, " -> (no return: the case was killed)\n");
            s->trace_len += strlen(s->trace + s->trace_len);
        }
        snprintf(s->what, sizeof s->what, "HANG: the case did not finish within %d s (killed; last call: %.3000s)",
                 opt_timeout, s->pending);
        s->kind = K_HANG;
    } else if (WIFSIGNALED(wstatus)) {
        int sig = WTERMSIG(wstatus);
        if (s->in_call) {
            size_t room = TRACE_MAX - s->trace_len;
            snprintf(s->trace + s->trace_len, room, " -> (crashed: signal %d, %s)\n", sig, strsignal(sig));
            s->trace_len += strlen(s->trace + s->trace_len);
        }
        snprintf(s->what, sizeof s->what, "CRASH: signal %d (%s) %s %.3000s", sig, strsignal(sig),
                 s->in_call ? "in" : "after", s->pending);
        s->kind = K_CRASH;
    } else if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == EXIT_HANG) {
        if (s->trace_len && s->trace[s->trace_len - 1] != '\n') {
            size_t room = TRACE_MAX - s->trace_len;
            snprintf(s->trace + s->trace_len, room, " -> (no return within %d s: watchdog)\n", opt_watchdog);
            s->trace_len += strlen(s->trace + s->trace_len);
        }
        s->kind = K_HANG;
    } else if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) != 0) {
        if (s->in_call) {
            size_t room = TRACE_MAX - s->trace_len;
            snprintf(s->trace + s->trace_len, room, " -> (the process exited with status %d)\n",
                     WEXITSTATUS(wstatus));
            s->trace_len += strlen(s->trace + s->trace_len);
        }
        snprintf(s->what, sizeof s->what, "CRASH: the process exited with status %d %s %.3000s",
                 WEXITSTATUS(wstatus), s->in_call ? "in" : "after", s->pending);
        s->kind = K_CRASH;
    }
    if (s->aux_valid) {
        st->aux_n++;
        st->aux += s->aux;
    }
    if (k->cat == CAT_BITFLIPS && k->a == -100 && s->kind == K_PASS) {
        memcpy(&ref_blob_len, blob_shm, sizeof ref_blob_len);
        ref_blob = malloc(ref_blob_len + 1);
        if (ref_blob) memcpy(ref_blob, blob_shm + sizeof(size_t), ref_blob_len);
        else ref_blob_len = 0;
    }
    if (s->kind != K_PASS) {
        st->failures++;
        st->kinds[s->kind]++;
        print_failure(cat_names[k->cat], k->name, s);
    } else if (opt_trace) {
        printf("pass %s %s %s\n  call sequence:\n", model_label, cat_names[k->cat], k->name);
        fwrite(s->trace, 1, s->trace_len, stdout);
    } else if (opt_verbose) {
        fprintf(stderr, "pass %s %s (%llu calls)\n", cat_names[k->cat], k->name, s->calls);
    }
    jb->busy = 0;
}

static int reap(int block) {
    int reaped = 0;
    for (;;) {
        int ws;
        pid_t p;
        while ((p = waitpid(-1, &ws, WNOHANG)) > 0) {
            for (int j = 0; j < opt_jobs; j++)
                if (jobs[j].busy && jobs[j].pid == p) {
                    finish(j, ws);
                    reaped++;
                }
        }
        if (reaped || !block) return reaped;
        double now = elapsed();
        for (int j = 0; j < opt_jobs; j++)
            if (jobs[j].busy && !jobs[j].killed && now > jobs[j].deadline) {
                kill(jobs[j].pid, SIGKILL);
                jobs[j].killed = 1;
            }
        struct timespec ts = {0, 100 * 1000 * 1000};
        sigtimedwait(&chld_set, NULL, &ts);
    }
}

static int any_busy(void) {
    for (int j = 0; j < opt_jobs; j++)
        if (jobs[j].busy) return 1;
    return 0;
}

static void launch(const Case *k) {
    int j;
    for (;;) {
        for (j = 0; j < opt_jobs; j++)
            if (!jobs[j].busy) break;
        if (j < opt_jobs) break;
        reap(1);
    }
    Slot *s = &slots[j];
    s->kind = K_PASS;
    s->in_call = 0;
    s->aux = 0;
    s->aux_valid = 0;
    s->calls = 0;
    s->logs = 0;
    s->trace_len = 0;
    s->truncated = 0;
    s->what[0] = s->lastlog[0] = s->pending[0] = s->trace[0] = 0;
    fflush(stdout);
    fflush(stderr);
    pid_t p = fork();
    if (p < 0) {
        perror("fork");
        exit(2);
    }
    if (p == 0) {
        in_child = 1;
        cur = s;
        sigprocmask(SIG_UNBLOCK, &chld_set, NULL);
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_alarm;
        sigaction(SIGALRM, &sa, NULL);
        child_main(k);
        alarm(0);
        _exit(0);
    }
    jobs[j].pid = p;
    jobs[j].busy = 1;
    jobs[j].killed = 0;
    jobs[j].k = k;
    jobs[j].deadline = elapsed() + opt_timeout;
}

static long total_done(void) {
    long n = 0;
    for (int c = 0; c < NCATS; c++) n += stats[c].cases;
    return n;
}
static long total_failures(void) {
    long n = 0;
    for (int c = 0; c < NCATS; c++) n += stats[c].failures;
    return n;
}

static void run_cases(const Case *cs, int n) {
    for (int i = 0; i < n; i++) {
        launch(&cs[i]);
        reap(0);
        long d = total_done();
        static long last = 0;
        if (d - last >= 200) {
            last = d;
            fprintf(stderr, "campaign %s: %s %d/%d, %ld cases done, %ld failures, %.1f s\n", model_label,
                    cat_names[cs[i].cat], i + 1, n, d, total_failures(), elapsed());
        }
    }
    while (any_busy()) reap(1);
}

static int want(int cat) {
    if (!opt_category) return 1;
    return strcmp(opt_category, cat_names[cat]) == 0;
}

static Case *cases;
static int ncases, capcases;
static Case *new_case(int cat) {
    if (ncases == capcases) {
        capcases = capcases ? 2 * capcases : 1024;
        cases = realloc(cases, (size_t)capcases * sizeof *cases);
        if (!cases) exit(2);
    }
    Case *k = &cases[ncases++];
    memset(k, 0, sizeof *k);
    k->cat = cat;
    k->var = -1;
    return k;
}

typedef struct {
    int var, vk;
    uint64_t h;
} Pick;
static int by_hash(const void *a, const void *b) {
    const Pick *x = a, *y = b;
    return x->h < y->h ? -1 : x->h > y->h;
}
static int by_var(const void *a, const void *b) {
    const Pick *x = a, *y = b;
    return x->var != y->var ? (x->var < y->var ? -1 : 1) : (x->vk < y->vk ? -1 : x->vk > y->vk);
}

static void gen_extremes(void) {
    Value vals[32];
    int nmand;
    long total = 0, mand = 0;
    Pick *all = NULL;
    size_t nall = 0, capall = 0;
    for (int i = 0; i < nvars; i++) {
        if (!settable(&vars[i])) continue;
        if (opt_only && strcmp(vars[i].name, opt_only) != 0) continue;
        int n = extreme_values(&vars[i], vals, &nmand);
        total += n;
        for (int k = 0; k < n; k++) {
            if (nall == capall) {
                capall = capall ? 2 * capall : 1024;
                all = realloc(all, capall * sizeof *all);
                if (!all) exit(2);
            }
            all[nall].var = i;
            all[nall].vk = k;
            /* mandatory ones sort first; the rest by a seeded hash */
            all[nall].h = k < nmand ? (uint64_t)k : (mix(opt_seed, (uint64_t)i * 1000003u + (uint64_t)k) | (1ULL << 63));
            nall++;
            if (k < nmand) mand++;
        }
    }
    size_t take = nall;
    if (!opt_full && total > opt_cases) {
        qsort(all, nall, sizeof *all, by_hash);
        take = (size_t)(opt_cases > mand ? opt_cases : mand);
        if (take > nall) take = nall;
        qsort(all, take, sizeof *all, by_var);
    }
    stats[CAT_EXTREMES].total = total;
    stats[CAT_EXTREMES].selected = (long)take;
    for (size_t p = 0; p < take; p++) {
        extreme_values(&vars[all[p].var], vals, &nmand);
        Case *k = new_case(CAT_EXTREMES);
        k->var = all[p].var;
        k->val = vals[all[p].vk];
        char lab[120];
        value_label(lab, sizeof lab, &k->val);
        snprintf(k->name, sizeof k->name, "%.180s=%.50s", vars[k->var].name, lab);
    }
    /* The derivatives of every Real input (orders 1 and 2) at the Real extremes: few, all run. */
    long nder = 0;
    for (int i = 0; i < nvars; i++) {
        const Var *v = &vars[i];
        if (v->causality != C_INPUT || v->type != T_REAL) continue;
        if (opt_only && strcmp(v->name, opt_only) != 0) continue;
        int n = extreme_values(v, vals, &nmand);
        for (int order = 1; order <= 2; order++)
            for (int j = 0; j < n; j++) {
                Case *k = new_case(CAT_EXTREMES);
                k->var = i;
                k->a = order;
                k->val = vals[j];
                char lab[120];
                value_label(lab, sizeof lab, &k->val);
                snprintf(k->name, sizeof k->name, "der(%.160s,%d)=%.50s", v->name, order, lab);
                nder++;
            }
    }
    stats[CAT_EXTREMES].total += nder;
    stats[CAT_EXTREMES].selected += nder;
    free(all);
}

static void gen_regression(void) {
    for (size_t r = 0; r < sizeof regressions / sizeof regressions[0]; r++) {
        if (!((md_name && strcmp(md_name, regressions[r].model) == 0) || strcmp(md_id, regressions[r].model) == 0))
            continue;
        if (opt_only && strcmp(regressions[r].variable, opt_only) != 0) continue;
        int vi = find_name(regressions[r].variable);
        if (vi < 0) {
            /* A renamed variable must not silently drop its regression case. */
            Stats *st = &stats[CAT_REGRESSION];
            st->cases++;
            st->failures++;
            st->kinds[K_SETUP]++;
            printf("FAIL %s regression %s: the variable of this regression case is not in modelDescription.xml "
                   "(update the table in tests/c/campaign.c)\n",
                   model_label, regressions[r].variable);
            continue;
        }
        Case *k = new_case(CAT_REGRESSION);
        k->var = vi;
        k->val.cls = cls_of(&vars[vi]);
        k->val.r = regressions[r].value;
        k->val.i = (int)fmax(fmin(regressions[r].value, INT_MAX), INT_MIN);
        char lab[120];
        value_label(lab, sizeof lab, &k->val);
        snprintf(k->name, sizeof k->name, "%.180s=%.50s", vars[vi].name, lab);
    }
}

static void gen_steps(void) {
    for (int a = 0; a < N_STEP_SIZES + N_COMM + N_START; a++) {
        Case *k = new_case(CAT_STEPS);
        k->a = a;
        if (a < N_STEP_SIZES) {
            char lab[64];
            shortest(lab, sizeof lab, step_sizes[a]);
            snprintf(k->name, sizeof k->name, "communicationStepSize=%s", lab);
        } else if (a >= N_STEP_SIZES + N_COMM) {
            char lab[64];
            shortest(lab, sizeof lab, start_times[a - N_STEP_SIZES - N_COMM]);
            snprintf(k->name, sizeof k->name, "startTime=%s", lab);
        } else {
            snprintf(k->name, sizeof k->name, "currentCommunicationPoint %s", comm_names[a - N_STEP_SIZES]);
        }
    }
}

static void gen_pointers(void) {
    for (int api = 0; api < N_API; api++)
        for (int pv = 0; pv < N_PV; pv++)
            for (int step = 0; step < 2; step++) {
                if (!pv_applies(api, pv)) continue;
                Case *k = new_case(CAT_POINTERS);
                k->var = -10;
                k->a = api, k->b = pv, k->c = step;
                snprintf(k->name, sizeof k->name, "%s %s in %s", api_names[api], pv_names[pv],
                         step ? "stepMode" : "initializationMode");
            }
    for (int ps = 0; ps < N_PS; ps++) {
        Case *k = new_case(CAT_POINTERS);
        k->var = -11;
        k->a = ps;
        snprintf(k->name, sizeof k->name, "%s", ps_names[ps]);
    }
    for (int pn = 0; pn < N_PN; pn++) {
        Case *k = new_case(CAT_POINTERS);
        k->var = -12;
        k->a = pn, k->b = -1;
        snprintf(k->name, sizeof k->name, "%s with a NULL instance", pn_names[pn]);
    }
}

static void gen_states(void) {
    for (int f = 0; f < N_F; f++) {
        int v = f_var(f);
        if (v == -1) continue;
        for (int S = 0; S < N_STATES; S++) {
            Case *k = new_case(CAT_STATES);
            k->a = f, k->b = S, k->var = v >= 0 ? v : -1;
            if (v >= 0)
                snprintf(k->name, sizeof k->name, "%s [%s] in %s", f_names[f], vars[v].name, state_names[S]);
            else
                snprintf(k->name, sizeof k->name, "%s in %s", f_names[f], state_names[S]);
        }
    }
}

static void gen_bitflips(void) {
    if (!ref_blob_len) return;
    size_t bits = ref_blob_len * 8;
    size_t head = ref_blob_len < 32 ? ref_blob_len : 32;
    for (size_t b = 0; b < head * 8; b++) {
        Case *k = new_case(CAT_BITFLIPS);
        k->a = 1;
        k->seed = b;
        snprintf(k->name, sizeof k->name, "bit %zu (byte %zu) of %zu bytes", b, b / 8, ref_blob_len);
    }
    uint64_t s = opt_seed ^ 0xb17f11b5ULL;
    /* --full: every bit of a state of up to 64 kbit, else 10000 positions */
    int every = opt_full && bits <= 65536;
    long nflips = every ? (long)(bits - head * 8) : opt_full && opt_flips < 10000 ? 10000 : opt_flips;
    for (long i = 0; i < nflips; i++) {
        Case *k = new_case(CAT_BITFLIPS);
        k->a = 1;
        k->seed = every ? head * 8 + (uint64_t)i : splitmix64(&s) % bits;
        snprintf(k->name, sizeof k->name, "bit %llu (byte %llu) of %zu bytes", (unsigned long long)k->seed,
                 (unsigned long long)k->seed / 8, ref_blob_len);
    }
    static const char *const special[] = {"all zero bytes", "all 0xFF bytes", "one byte short", "one byte extra"};
    for (int a = -1; a >= -4; a--) {
        Case *k = new_case(CAT_BITFLIPS);
        k->a = a;
        snprintf(k->name, sizeof k->name, "%s (%zu bytes)", special[-a - 1], ref_blob_len);
    }
}

static void gen_random(void) {
    int n = opt_have_replay ? 1 : opt_sequences;
    if (opt_full && n < 5000) n = 5000;
    if (opt_have_replay) n = 1;
    for (int i = 0; i < n; i++) {
        Case *k = new_case(CAT_RANDOM);
        k->seed = opt_have_replay ? opt_replay : mix(opt_seed, 0x5eedULL + (uint64_t)i);
        snprintf(k->name, sizeof k->name, "sequence %d (--replay 0x%016llx)", i, (unsigned long long)k->seed);
    }
}

static void print_summary_line(const char *label, const Stats *s) {
    printf("campaign %s: %ld cases, %llu FMI calls, %ld failures (", label, s->cases, s->calls, s->failures);
    for (int k = 1; k < NKINDS; k++) printf("%s%s %ld", k > 1 ? ", " : "", kind_names[k], s->kinds[k]);
    printf(")");
}

/* --- the Model Exchange case lists --- */
static void gen_me_states(void) {
    for (int f = 0; f < N_MF; f++) {
        int v = mf_var(f);
        if (v == -1) continue;
        for (int S = 0; S < N_MS; S++) {
            Case *k = new_case(CAT_ME_STATES);
            k->a = f, k->b = S, k->var = v >= 0 ? v : -1;
            if (v >= 0) snprintf(k->name, sizeof k->name, "%s [%s] in %s", mf_names[f], vars[v].name, ms_names[S]);
            else snprintf(k->name, sizeof k->name, "%s in %s", mf_names[f], ms_names[S]);
        }
    }
}

static void gen_me_values(void) {
    {
        for (int i = 0; i < me_nx; i++)
            for (int j = 0; j < N_ME_STATE_VALUES; j++) {
                Case *k = new_case(CAT_ME_VALUES);
                k->var = -20, k->a = i, k->b = j;
                char lab[64];
                shortest(lab, sizeof lab, me_state_values[j]);
                int vi = find_vr(T_REAL, me_xvr[i]);
                snprintf(k->name, sizeof k->name, "fmi2SetContinuousStates %s=%s", vi >= 0 ? vars[vi].name : "?", lab);
            }
        for (int i = 0; i < N_ME_TIMES; i++)
            for (int S = MS_EVENT; S <= MS_CT; S++) {
                Case *k = new_case(CAT_ME_VALUES);
                k->var = -21, k->a = i, k->b = S;
                snprintf(k->name, sizeof k->name, "fmi2SetTime(%s) in %s", me_time_names[i], ms_names[S]);
            }
    }
}

static void gen_me_pointers(void) {
    for (int pa = 0; pa < N_PA; pa++)
        for (int pl = 0; pl < N_PL; pl++)
            for (int S = MS_EVENT; S <= MS_CT; S++) {
                if (!pl_applies(pa, pl) || (pa == PA_SETX && S != MS_CT)) continue;
                Case *k = new_case(CAT_ME_POINTERS);
                k->var = -30, k->a = pa, k->b = pl, k->c = S;
                snprintf(k->name, sizeof k->name, "%s %s in %s", pa_names[pa], pl_names[pl], ms_names[S]);
            }
    for (int po = 0; po < N_PO; po++)
        for (int S = MS_EVENT; S <= MS_CT; S++) {
            if (!po_applies(po)) continue;
            if (po == PO_NDS_NULL && S != MS_EVENT) continue;
            if (po >= PO_CIS_NULL_ENTER && po <= PO_CIS_NULL_BOTH && S != MS_CT) continue;
            Case *k = new_case(CAT_ME_POINTERS);
            k->var = -31, k->a = po, k->c = S;
            snprintf(k->name, sizeof k->name, "%s in %s", po_names[po], ms_names[S]);
        }
    for (int f = 0; f < N_ME_FUNCS; f++) {
        Case *k = new_case(CAT_ME_POINTERS);
        k->var = -32, k->a = f;
        snprintf(k->name, sizeof k->name, "%s with a NULL instance", me_func_names[f]);
    }
}

static void gen_me_cross(void) {
    for (int f = 0; f < N_ME_FUNCS; f++)
        for (int b = 0; b < 2; b++) {
            Case *k = new_case(CAT_ME_CROSS);
            k->var = -40, k->a = f, k->b = b;
            snprintf(k->name, sizeof k->name, "%s on a Co-Simulation instance in %s", me_func_names[f],
                     b ? "stepMode" : "initializationMode");
        }
    if (cap_getset && cap_serialize && me_cap_getset && me_cap_serialize)
        for (int xs = 0; xs < N_XS; xs++) {
            Case *k = new_case(CAT_ME_CROSS);
            k->var = -41, k->a = xs;
            snprintf(k->name, sizeof k->name, "%s", xs_names[xs]);
        }
}

static void gen_me_random(void) {
    int n = opt_have_replay ? 1 : opt_me_sequences;
    if (opt_full && n < 5000) n = 5000;
    if (opt_have_replay) n = 1;
    for (int i = 0; i < n; i++) {
        Case *k = new_case(CAT_ME_RANDOM);
        k->seed = opt_have_replay ? opt_replay : mix(opt_seed, 0x3e5eedULL + (uint64_t)i);
        snprintf(k->name, sizeof k->name, "sequence %d (--category me-random --replay 0x%016llx)", i,
                 (unsigned long long)k->seed);
    }
}

static void gen_me_euler(void) {
    for (int a = 0; a < N_ME_EULER_H; a++)
        for (int b = 0; b < N_ME_DRIVES; b++) {
            Case *k = new_case(CAT_ME_EULER);
            k->a = a, k->b = b;
            snprintf(k->name, sizeof k->name, "explicit Euler, h = %g s, %s", me_euler_h[a], me_drive_names[b]);
        }
}

/* --- one ordinary Model Exchange lifecycle (no forking, for valgrind memcheck) --- */
static int run_lifecycle_me(void) {
    Slot *s = calloc(1, sizeof *s);
    if (!s) return 2;
    cur = s;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    sigaction(SIGALRM, &sa, NULL);
    if (!opt_watchdog_set) opt_watchdog = 120;
    fmi2EventInfo e;
    fmi2Component c = me_inst();
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the lifecycle");
    must(W_EnterInitializationMode(c), "the lifecycle");
    for (int i = 0; i < nvars; i++) {
        Var *v = &vars[i];
        if (v->causality != C_PARAMETER || !settable(v) || !v->has_start) continue;
        fmi2ValueReference vr = v->vr;
        fmi2Integer iv = (fmi2Integer)v->start;
        if (cls_of(v) == T_REAL) must(W_SetReal(c, &vr, 1, &v->start), "setting a parameter to its start value");
        else if (cls_of(v) == T_INTEGER) must(W_SetInteger(c, &vr, 1, &iv), "setting a parameter to its start value");
        else if (cls_of(v) == T_BOOLEAN) must(W_SetBoolean(c, &vr, 1, &iv), "setting a parameter to its start value");
    }
    set_base(c);
    set_me_base(c);
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "the lifecycle");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    must(me_event_iteration(c, &e), "the lifecycle");
    must(W_EnterContinuousTimeMode(c), "the lifecycle");
    must(W_GetNominalsOfContinuousStates(c, me_nom, (size_t)me_nx), "the lifecycle");
    double t = 0;
    for (int i = 0; i < 20; i++) {
        fmi2Boolean enter = 0;
        must(me_step(c, &t, 1e-6, &enter), "Euler steps of 1e-6 s");
        if (md_nz) must(W_GetEventIndicators(c, me_z, (size_t)md_nz), "the lifecycle");
        if (i % 5 == 4 || enter) {
            must(W_EnterEventMode(c), "the lifecycle");
            must(me_event_iteration(c, &e), "the lifecycle");
            st = W_EnterContinuousTimeMode(c);
            must(st, "the lifecycle");
            check_outputs(c, "fmi2EnterContinuousTimeMode", st);
        }
    }
    if (me_cap_dirder && me_nx) {
        fmi2ValueReference *u = calloc((size_t)me_nx, sizeof *u), *kn = calloc((size_t)me_nx, sizeof *kn);
        if (!u || !kn) return 2;
        for (int i = 0; i < me_nx; i++) u[i] = me_dvr[i], kn[i] = me_xvr[i], me_seed[i] = 1;
        must(W_GetDirectionalDerivative(c, u, (size_t)me_nx, kn, (size_t)me_nx, me_seed, me_out), "the lifecycle");
        free(u);
        free(kn);
    }
    if (me_cap_getset) {
        fmi2FMUstate a = NULL, b = NULL;
        must(W_GetFMUstate(c, &a), "the lifecycle");
        if (me_cap_serialize) {
            size_t n = 0;
            must(W_SerializedFMUstateSize(c, a, &n), "the lifecycle");
            char *buf = malloc(n ? n : 1);
            must(W_SerializeFMUstate(c, a, buf, n), "the lifecycle");
            blob_label = "the state just serialized";
            must(W_DeSerializeFMUstate(c, buf, n, &b), "the lifecycle");
            free(buf);
            must(W_SetFMUstate(c, b), "the lifecycle");
            must(me_step(c, &t, 1e-6, NULL), "an Euler step after restoring the deserialized state");
            must(W_FreeFMUstate(c, &b), "the lifecycle");
        }
        must(W_SetFMUstate(c, a), "the lifecycle");
        must(W_FreeFMUstate(c, &a), "the lifecycle");
    }
    must(W_EnterEventMode(c), "the lifecycle");
    must(me_event_iteration(c, &e), "the lifecycle");
    must(W_Terminate(c), "the lifecycle");
    must(W_Reset(c), "the lifecycle");
    W_FreeInstance(c);
    printf("lifecycle-me %s: %llu FMI calls, 0 failures\n", model_label, s->calls);
    free(s);
    cur = NULL;
    return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* Lifecycle (no forking, for valgrind memcheck)                                               */

static int run_lifecycle(void) {
    Slot *s = calloc(1, sizeof *s);
    if (!s) return 2;
    cur = s;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    sigaction(SIGALRM, &sa, NULL);
    if (!opt_watchdog_set) opt_watchdog = 120;
    W_GetTypesPlatform();
    W_GetVersion();
    fmi2Component c = inst();
    must(W_SetupExperiment(c, 0, 0, 0, 0, 0), "the lifecycle");
    must(W_EnterInitializationMode(c), "the lifecycle");
    for (int i = 0; i < nvars; i++) {
        Var *v = &vars[i];
        if (v->causality != C_PARAMETER || !settable(v) || !v->has_start) continue;
        fmi2ValueReference vr = v->vr;
        fmi2Integer iv = (fmi2Integer)v->start;
        if (cls_of(v) == T_REAL) must(W_SetReal(c, &vr, 1, &v->start), "setting a parameter to its start value");
        else if (cls_of(v) == T_INTEGER) must(W_SetInteger(c, &vr, 1, &iv), "setting a parameter to its start value");
        else if (cls_of(v) == T_BOOLEAN) must(W_SetBoolean(c, &vr, 1, &iv), "setting a parameter to its start value");
    }
    fmi2Status st = W_ExitInitializationMode(c);
    must(st, "the lifecycle");
    check_outputs(c, "fmi2ExitInitializationMode", st);
    double t = 0;
    for (int i = 0; i < 5; i++, t += 1e-4) {
        st = W_DoStep(c, t, 1e-4, 1);
        must(st, "the lifecycle");
        check_outputs(c, "fmi2DoStep", st);
    }
    if (ncls[T_STRING]) {
        fmi2String *sv = calloc((size_t)ncls[T_STRING], sizeof *sv);
        g_readall = 1;
        st = W_GetString(c, cvr[T_STRING], (size_t)ncls[T_STRING], sv);
        g_readall = 0;
        must(st, "reading every String variable");
        size_t total = 0;
        for (int i = 0; i < ncls[T_STRING]; i++) total += sv[i] ? strlen(sv[i]) : 0;
        (void)total;
        free(sv);
    }
    if (cap_getset) {
        fmi2FMUstate a = NULL, b = NULL;
        must(W_GetFMUstate(c, &a), "the lifecycle");
        if (cap_serialize) {
            size_t n = 0;
            must(W_SerializedFMUstateSize(c, a, &n), "the lifecycle");
            char *buf = malloc(n ? n : 1);
            must(W_SerializeFMUstate(c, a, buf, n), "the lifecycle");
            blob_label = "the state just serialized";
            must(W_DeSerializeFMUstate(c, buf, n, &b), "the lifecycle");
            free(buf);
            must(W_SetFMUstate(c, b), "the lifecycle");
            st = W_DoStep(c, t, 1e-4, 1);
            must(st, "a step after restoring the deserialized state");
            check_outputs(c, "fmi2DoStep", st);
            must(W_FreeFMUstate(c, &b), "the lifecycle");
        }
        must(W_SetFMUstate(c, a), "the lifecycle");
        must(W_FreeFMUstate(c, &a), "the lifecycle");
    }
    must(W_Terminate(c), "the lifecycle");
    must(W_Reset(c), "the lifecycle");
    W_FreeInstance(c);
    printf("lifecycle %s: %llu FMI calls, 0 failures\n", model_label, s->calls);
    free(s);
    cur = NULL;
    return 0;
}

/* ------------------------------------------------------------------------------------------ */

static void usage(const char *argv0) {
    fprintf(stderr,
            "usage: %s DIR [--cases N] [--full] [--category NAME] [--seed S] [--only VARNAME]\n"
            "       [--sequences N] [--replay SEED] [--flips N] [--watchdog S] [--timeout S] [--jobs N]\n"
            "       [--list] [--verbose] [--trace] [--lifecycle] [--lifecycle-me] [--me-base NAME=VALUE]\n"
            "       [--me-sequences N] [--me-euler-steps N]\n",
            argv0);
    exit(2);
}

static char *file_uri(const char *path) {
    size_t n = strlen(path);
    char *u = malloc(3 * n + 16);
    if (!u) exit(2);
    strcpy(u, "file://");
    size_t o = strlen(u);
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)path[i];
        if (isalnum(ch) || strchr("/-._~", ch)) u[o++] = (char)ch;
        else o += (size_t)sprintf(u + o, "%%%02X", ch);
    }
    u[o] = 0;
    return u;
}

int main(int argc, char **argv) {
    int me_euler_steps_set = 0;
    for (int a = 1; a < argc; a++) {
        const char *o = argv[a];
        const char *arg = a + 1 < argc ? argv[a + 1] : NULL;
#define OPT(name) (strcmp(o, name) == 0 && arg && (a++, 1))
        if (OPT("--cases")) opt_cases = atoi(arg);
        else if (strcmp(o, "--full") == 0) opt_full = 1;
        else if (OPT("--category")) opt_category = arg;
        else if (OPT("--seed")) opt_seed = strtoull(arg, NULL, 0);
        else if (OPT("--only")) opt_only = arg;
        else if (OPT("--base")) {
            if (n_base < MAX_BASE) base_arg[n_base++] = arg;
        }
        else if (OPT("--me-base")) {
            if (n_me_base < MAX_BASE) me_base_arg[n_me_base++] = arg;
        }
        else if (OPT("--me-euler-base")) {
            if (n_me_euler_base < MAX_BASE) me_euler_base_arg[n_me_euler_base++] = arg;
        }
        else if (OPT("--me-sequences")) opt_me_sequences = atoi(arg);
        else if (OPT("--me-euler-steps")) opt_me_euler_steps = atoi(arg), me_euler_steps_set = 1;
        else if (strcmp(o, "--lifecycle-me") == 0) opt_lifecycle_me = 1;
        else if (OPT("--sequences")) opt_sequences = atoi(arg);
        else if (OPT("--replay")) opt_replay = strtoull(arg, NULL, 0), opt_have_replay = 1;
        else if (OPT("--flips")) opt_flips = atoi(arg);
        else if (OPT("--watchdog")) opt_watchdog = atoi(arg), opt_watchdog_set = 1;
        else if (OPT("--timeout")) opt_timeout = atoi(arg);
        else if (OPT("--jobs")) opt_jobs = atoi(arg);
        else if (strcmp(o, "--list") == 0) opt_list = 1;
        else if (strcmp(o, "--verbose") == 0) opt_verbose = 1;
        else if (strcmp(o, "--trace") == 0) opt_trace = 1;
        else if (strcmp(o, "--lifecycle") == 0) opt_lifecycle = 1;
        else if (o[0] == '-' || fmu_dir) usage(argv[0]);
        else fmu_dir = o;
#undef OPT
    }
    if (!fmu_dir) usage(argv[0]);
    if (opt_full && !me_euler_steps_set) opt_me_euler_steps = 100000;
    if (opt_jobs < 1) opt_jobs = 1;
    if (opt_jobs > 64) opt_jobs = 64;
    if (opt_timeout < 1) opt_timeout = 1;
    if (opt_have_replay && !opt_category) opt_category = "random";
    if (opt_category) {
        int ok = 0;
        for (int c = 0; c < NCATS; c++) ok |= strcmp(opt_category, cat_names[c]) == 0;
        if (!ok) {
            fprintf(stderr, "campaign: unknown category %s\n", opt_category);
            return 2;
        }
    }
    memset(long_string, 'x', sizeof long_string - 1);
    long_string[sizeof long_string - 1] = 0;

    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", fmu_dir);
    char *xml = read_text(path, NULL);
    if (!xml) {
        fprintf(stderr, "campaign: cannot read %s\n", path);
        return 2;
    }
    parse_model_description(xml);
    free(xml);
    if (!md_guid || !md_id) {
        fprintf(stderr, "campaign: %s has no guid or no CoSimulation modelIdentifier\n", path);
        return 2;
    }
    build_tables();
    model_label = md_name ? md_name : md_id;
    if (opt_list) {
        printf("model %s, modelIdentifier %s, guid %s, %d variables\n", model_label, md_id, md_guid, nvars);
        for (int i = 0; i < nvars; i++) {
            const Var *v = &vars[i];
            printf("%6u %-12s %-20s %-11s %-40s", v->vr, type_names[v->type], causality_names[v->causality],
                   variability_names[v->variability], v->name);
            if (v->type == T_STRING) printf(" start=%s", qs(v->start_str));
            else if (v->has_start) printf(" start=%.17g", v->start);
            if (v->has_min) printf(" min=%.17g", v->min);
            if (v->has_max) printf(" max=%.17g", v->max);
            printf("\n");
        }
        free_tables();
        return 0;
    }
    char *absdir = realpath(fmu_dir, NULL);
    if (!absdir) {
        perror(fmu_dir);
        return 2;
    }
    snprintf(path, sizeof path, "%s/resources", absdir);
    resource_uri = file_uri(path);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", absdir, md_id);
    free(absdir);
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "campaign: dlopen: %s\n", dlerror());
        return 2;
    }
#define LOOKUP(ret, name, args)                                                    \
    *(void **)(&name) = dlsym(h, #name);                                           \
    if (!name) {                                                                   \
        fprintf(stderr, "campaign: missing %s in %s\n", #name, path);              \
        return 2;                                                                  \
    }
    FMI_FUNCS(LOOKUP)
    if (has_me && me_id && strcmp(me_id, md_id) != 0) {
        fprintf(stderr, "campaign: the ModelExchange modelIdentifier %s differs from the CoSimulation one %s: "
                        "the me-* categories are not run\n", me_id, md_id);
        has_me = 0;
    }
    if (has_me) {
        ME_FUNCS(LOOKUP)
    }
    me_alloc();
    rbuf = calloc((size_t)ncls[T_REAL] + 1, sizeof *rbuf);
    ibuf = calloc((size_t)ncls[T_INTEGER] + 1, sizeof *ibuf);
    bbuf = calloc((size_t)ncls[T_BOOLEAN] + 1, sizeof *bbuf);
    clock_gettime(CLOCK_MONOTONIC, &t_start);

    if (opt_lifecycle || opt_lifecycle_me) {
        if (opt_lifecycle_me && !has_me) {
            fprintf(stderr, "campaign: --lifecycle-me: the FMU declares no <ModelExchange>\n");
            return 2;
        }
        int r = opt_lifecycle_me ? run_lifecycle_me() : run_lifecycle();
        me_free();
        free(rbuf);
        free(ibuf);
        free(bbuf);
        free(resource_uri);
        dlclose(h);
        free_tables();
        return r;
    }

    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    slots = mmap(NULL, sizeof(Slot) * (size_t)opt_jobs, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    blob_shm = mmap(NULL, BLOB_MAX, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    jobs = calloc((size_t)opt_jobs, sizeof *jobs);
    if (slots == MAP_FAILED || blob_shm == MAP_FAILED || !jobs) {
        perror("mmap");
        return 2;
    }
    sigemptyset(&chld_set);
    sigaddset(&chld_set, SIGCHLD);
    sigprocmask(SIG_BLOCK, &chld_set, NULL);

    printf("campaign %s: %d variables (%d Real, %d Integer, %d Boolean, %d String), guid %s, seed %llu\n",
           model_label, nvars, ncls[T_REAL], ncls[T_INTEGER], ncls[T_BOOLEAN], ncls[T_STRING], md_guid,
           (unsigned long long)opt_seed);
    int explicit_other = opt_category && strcmp(opt_category, "regression") != 0;
    if (!explicit_other || strcmp(opt_category, "extremes") == 0) gen_regression();
    if (want(CAT_EXTREMES)) gen_extremes();
    if (want(CAT_STEPS)) gen_steps();
    if (want(CAT_POINTERS)) gen_pointers();
    run_cases(cases, ncases);
    ncases = 0;
    if ((want(CAT_STATES) || want(CAT_BITFLIPS)) && cap_getset && cap_serialize) {
        /* The serialized state the bit flips (and fmi2DeSerializeFMUstate in every state) use,
         * made in a child like every other case; counted as a bitflips case. */
        Case *k = new_case(CAT_BITFLIPS);
        k->a = -100;
        snprintf(k->name, sizeof k->name, "serialize the reference state (default init, 5 steps)");
        run_cases(cases, ncases);
        ncases = 0;
    }
    if (want(CAT_STATES)) gen_states();
    if (want(CAT_BITFLIPS)) gen_bitflips();
    if (want(CAT_RANDOM)) gen_random();
    if (has_me) {
        if (want(CAT_ME_STATES)) gen_me_states();
        if (want(CAT_ME_VALUES)) gen_me_values();
        if (want(CAT_ME_POINTERS)) gen_me_pointers();
        if (want(CAT_ME_CROSS)) gen_me_cross();
        if (want(CAT_ME_RANDOM)) gen_me_random();
        if (want(CAT_ME_EULER)) gen_me_euler();
    }
    run_cases(cases, ncases);

    Stats total;
    memset(&total, 0, sizeof total);
    for (int c = 0; c < NCATS; c++) {
        const Stats *s = &stats[c];
        if (!s->cases) continue;
        char label[200];
        snprintf(label, sizeof label, "%s %s", model_label, cat_names[c]);
        print_summary_line(label, s);
        if (c == CAT_EXTREMES)
            printf("; %ld of %ld extreme cases%s", s->selected, s->total,
                   s->selected < s->total ? " (subsampled; --full runs all)" : "");
        if (c == CAT_BITFLIPS && s->aux_n)
            printf("; %ld of %ld corrupted states refused by fmi2DeSerializeFMUstate", s->aux, s->aux_n);
        if (c == CAT_ME_EULER && s->aux_n) printf("; %ld events in %ld Euler runs", s->aux, s->aux_n);
        printf("\n");
        total.cases += s->cases;
        total.calls += s->calls;
        total.failures += s->failures;
        for (int k = 0; k < NKINDS; k++) total.kinds[k] += s->kinds[k];
    }
    print_summary_line(model_label, &total);
    printf(" in %.1f s\n", elapsed());
    fflush(stdout);
    free(cases);
    free(ref_blob);
    free(jobs);
    free(rbuf);
    free(ibuf);
    free(bbuf);
    free(resource_uri);
    me_free();
    munmap(slots, sizeof(Slot) * (size_t)opt_jobs);
    munmap(blob_shm, BLOB_MAX);
    dlclose(h);
    free_tables();
    return total.failures ? 1 : 0;
}
