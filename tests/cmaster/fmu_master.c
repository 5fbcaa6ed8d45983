/* A minimal FMI 2.0 Co-Simulation master in C, built twice by tests/python/test_win64.py:
 * natively (gcc, dlopen of binaries/linux64/<Model>.so) and for Windows (MinGW-w64,
 * LoadLibrary of binaries/win64/<Model>.dll, run under Wine). Both runs read the same plan
 * and write the same CSV, so the two binaries of one FMU are compared on equal terms.
 *
 * Usage: fmu_master <plan file> <out.csv>
 * Plan, one item per line:
 *   lib <path of the shared library>      guid <guid>      resources <file: URI>
 *   stop <stop time>   step <communication step>   name <model identifier>
 *   real|int|bool <vr> <value>             (set after fmi2Instantiate, before init)
 *   out <vr> <vr> ...                      (Real outputs read after every step)
 * Output: one row per communication point "t,y1,y2,..." with %.17g (bit-exact doubles).
 * Exit status 0 only if every FMI call returned fmi2OK. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
#endif

/* The FMI 2.0 types this master needs (fmi2TypesPlatform.h, fmi2FunctionTypes.h). */
typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5 Pending */
typedef void (*fmi2CallbackLogger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
  fmi2CallbackLogger logger;
  void *(*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void *);
  void (*stepFinished)(void *, fmi2Status);
  void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                      fmi2Boolean, fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t,
                              const fmi2Real *);
typedef fmi2Status (*SetInt)(fmi2Component, const fmi2ValueReference *, size_t,
                             const fmi2Integer *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

static void logger(void *env, fmi2String name, fmi2Status s, fmi2String cat, fmi2String msg, ...) {
  (void)env;
  fprintf(stderr, "[%s] %s (status %d): %s\n", name, cat, s, msg);
}

static void *sym(lib_t l, const char *n) {
  void *p = lib_sym(l, n);
  if (!p) {
    fprintf(stderr, "missing symbol %s\n", n);
    exit(2);
  }
  return p;
}

static int failed = 0;
static void check(fmi2Status s, const char *what) {
  if (s != 0) {
    fprintf(stderr, "%s returned %d\n", what, s);
    failed = 1;
  }
}

#define MAXV 4096
int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s <plan> <out.csv>\n", argv[0]);
    return 2;
  }
  FILE *plan = fopen(argv[1], "r");
  if (!plan) {
    perror(argv[1]);
    return 2;
  }
  static char lib[4096], guid[256], res[4096], name[256], word[64];
  static fmi2ValueReference set_vr[3][MAXV], out_vr[MAXV];
  static double set_val[3][MAXV], out_val[MAXV];
  size_t n_set[3] = {0, 0, 0}, n_out = 0;
  double stop = 0, step = 0;
  while (fscanf(plan, "%63s", word) == 1) {
    if (!strcmp(word, "lib")) {
      if (fscanf(plan, " %4095[^\n]", lib) != 1) return 2;
    } else if (!strcmp(word, "guid")) {
      if (fscanf(plan, "%255s", guid) != 1) return 2;
    } else if (!strcmp(word, "resources")) {
      if (fscanf(plan, " %4095[^\n]", res) != 1) return 2;
    } else if (!strcmp(word, "name")) {
      if (fscanf(plan, "%255s", name) != 1) return 2;
    } else if (!strcmp(word, "stop")) {
      if (fscanf(plan, "%lf", &stop) != 1) return 2;
    } else if (!strcmp(word, "step")) {
      if (fscanf(plan, "%lf", &step) != 1) return 2;
    } else if (!strcmp(word, "real") || !strcmp(word, "int") || !strcmp(word, "bool")) {
      int k = word[0] == 'r' ? 0 : word[0] == 'i' ? 1 : 2;
      if (n_set[k] >= MAXV ||
          fscanf(plan, "%u %lf", &set_vr[k][n_set[k]], &set_val[k][n_set[k]]) != 2)
        return 2;
      n_set[k]++;
    } else if (!strcmp(word, "out")) {
      while (n_out < MAXV && fscanf(plan, "%u", &out_vr[n_out]) == 1) n_out++;
      clearerr(plan);
    } else {
      fprintf(stderr, "unknown plan item %s\n", word);
      return 2;
    }
  }
  fclose(plan);
  if (step <= 0 || stop <= 0) {
    fprintf(stderr, "plan needs stop and step\n");
    return 2;
  }

  lib_t l = lib_open(lib);
  if (!l) {
    fprintf(stderr, "cannot load %s\n", lib);
    return 3;
  }
  Instantiate inst = (Instantiate)sym(l, "fmi2Instantiate");
  SetupExperiment setup = (SetupExperiment)sym(l, "fmi2SetupExperiment");
  Simple enter = (Simple)sym(l, "fmi2EnterInitializationMode");
  Simple exit_init = (Simple)sym(l, "fmi2ExitInitializationMode");
  Simple terminate = (Simple)sym(l, "fmi2Terminate");
  FreeInstance free_inst = (FreeInstance)sym(l, "fmi2FreeInstance");
  SetReal set_real = (SetReal)sym(l, "fmi2SetReal");
  SetInt set_int = (SetInt)sym(l, "fmi2SetInteger");
  SetInt set_bool = (SetInt)sym(l, "fmi2SetBoolean");
  GetReal get_real = (GetReal)sym(l, "fmi2GetReal");
  DoStep do_step = (DoStep)sym(l, "fmi2DoStep");

  fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
  fmi2Component c = inst(name, 1 /* fmi2CoSimulation */, guid, res, &cb, 0, 0);
  if (!c) {
    fprintf(stderr, "fmi2Instantiate returned NULL\n");
    return 4;
  }
  check(setup(c, 0, 0.0, 0.0, 1, stop), "fmi2SetupExperiment");
  static int ibuf[MAXV];
  if (n_set[0]) check(set_real(c, set_vr[0], n_set[0], set_val[0]), "fmi2SetReal");
  for (size_t i = 0; i < n_set[1]; i++) ibuf[i] = (int)set_val[1][i];
  if (n_set[1]) check(set_int(c, set_vr[1], n_set[1], ibuf), "fmi2SetInteger");
  for (size_t i = 0; i < n_set[2]; i++) ibuf[i] = set_val[2][i] != 0.0;
  if (n_set[2]) check(set_bool(c, set_vr[2], n_set[2], ibuf), "fmi2SetBoolean");
  check(enter(c), "fmi2EnterInitializationMode");
  check(exit_init(c), "fmi2ExitInitializationMode");

  FILE *out = fopen(argv[2], "w");
  if (!out) {
    perror(argv[2]);
    return 2;
  }
  long n = (long)(stop / step + 0.5);
  for (long i = 0; i < n && !failed; i++) {
    double t = (double)i * step;
    check(do_step(c, t, step, 1), "fmi2DoStep");
    check(get_real(c, out_vr, n_out, out_val), "fmi2GetReal");
    fprintf(out, "%.17g", (double)(i + 1) * step);
    for (size_t j = 0; j < n_out; j++) fprintf(out, ",%.17g", out_val[j]);
    fputc('\n', out);
  }
  fclose(out);
  check(terminate(c), "fmi2Terminate");
  free_inst(c);
  return failed ? 5 : 0;
}
