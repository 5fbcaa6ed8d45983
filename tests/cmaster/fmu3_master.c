/* A minimal FMI 3.0 Co-Simulation master in C, built three times by
 * tests/python/test_fmi3_platforms.py: natively (gcc, dlopen of binaries/x86_64-linux/<Model>.so),
 * for aarch64 Linux (aarch64-linux-gnu-gcc, run under qemu-aarch64 with the aarch64 library) and
 * for Windows (MinGW-w64, LoadLibrary of binaries/x86_64-windows/<Model>.dll, run under Wine).
 * All runs read the same plan and write the same CSV, so the binaries of one FMU are compared
 * on equal terms. The FMI 3 counterpart of fmu_master.c; the types and function signatures
 * come from the standard's headers (fmi3FunctionTypes.h, compile with -I <dir of the headers>).
 *
 * Usage: fmu3_master <plan file> <out.csv>
 * Plan, one item per line:
 *   lib <path of the shared library>   token <instantiationToken>   name <instance name>
 *   resources <path of the resources directory, with a trailing separator>
 *   stop <stop time>   step <communication step>   tolerance <relative tolerance> (optional)
 *   float64|int32|int64|bool <vr> <value> [<value> ...]
 *       (set after fmi3InstantiateCoSimulation, before initialization; an array variable
 *        takes all its values on one line; int64 is for Enumeration variables)
 *   out <vr>[:<n>] ...   (Float64 outputs read after every step; n values of an array)
 * Output: one row per communication point "t,y1,y2,..." with %.17g (bit-exact doubles).
 * The master instantiates without event mode and without early return, so every fmi3DoStep
 * must complete its whole step: lastSuccessfulTime == t + h and earlyReturn false.
 * Exit status 0 only if every FMI call returned fmi3OK and every step completed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"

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

static void log_message(fmi3InstanceEnvironment env, fmi3Status s, fmi3String cat, fmi3String msg) {
  (void)env;
  fprintf(stderr, "%s (status %d): %s\n", cat ? cat : "", (int)s, msg ? msg : "");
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
static void check(fmi3Status s, const char *what) {
  if (s != fmi3OK) {
    fprintf(stderr, "%s returned %d\n", what, (int)s);
    failed = 1;
  }
}

#define MAXV 4096
enum { K_F64, K_I32, K_I64, K_BOOL, NKIND };
static const char *KIND[NKIND] = {"float64", "int32", "int64", "bool"};
/* Per kind: the value references, and all values in order (arrays flattened). */
static fmi3ValueReference set_vr[NKIND][MAXV], out_vr[MAXV];
static double set_val[NKIND][MAXV];
static size_t n_vr[NKIND], n_val[NKIND], n_out, n_out_val;
static fmi3Float64 f64[MAXV], out_val[MAXV];
static fmi3Int32 i32[MAXV];
static fmi3Int64 i64[MAXV];
static fmi3Boolean b[MAXV];

/* The rest of `line` after its first word, without the line end. */
static int arg(const char *line, char *dst, size_t n) {
  const char *p = line + strcspn(line, " \t");
  p += strspn(p, " \t");
  size_t len = strcspn(p, "\r\n");
  if (len == 0 || len >= n) return 0;
  memcpy(dst, p, len);
  dst[len] = 0;
  return 1;
}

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
  static char line[65536], lib[4096], token[256], res[4096], name[256], num[64];
  double stop = 0, step = 0, tol = 0;
  int has_tol = 0;
  while (fgets(line, sizeof line, plan)) {
    char word[32];
    if (sscanf(line, "%31s", word) != 1) continue;
    int k = -1;
    for (int i = 0; i < NKIND; i++)
      if (!strcmp(word, KIND[i])) k = i;
    if (!strcmp(word, "lib")) {
      if (!arg(line, lib, sizeof lib)) return 2;
    } else if (!strcmp(word, "token")) {
      if (!arg(line, token, sizeof token)) return 2;
    } else if (!strcmp(word, "resources")) {
      if (!arg(line, res, sizeof res)) return 2;
    } else if (!strcmp(word, "name")) {
      if (!arg(line, name, sizeof name)) return 2;
    } else if (!strcmp(word, "stop") || !strcmp(word, "step") || !strcmp(word, "tolerance")) {
      if (!arg(line, num, sizeof num)) return 2;
      double x = strtod(num, NULL);
      if (!strcmp(word, "stop")) {
        stop = x;
      } else if (!strcmp(word, "step")) {
        step = x;
      } else {
        tol = x;
        has_tol = 1;
      }
    } else if (k >= 0) {
      char *p = line + strlen(word), *end;
      unsigned long vr = strtoul(p, &end, 10);
      if (end == p || n_vr[k] >= MAXV) return 2;
      set_vr[k][n_vr[k]++] = (fmi3ValueReference)vr;
      size_t before = n_val[k];
      for (p = end;; p = end) {
        double x = strtod(p, &end);
        if (end == p) break;
        if (n_val[k] >= MAXV) return 2;
        set_val[k][n_val[k]++] = x;
      }
      if (n_val[k] == before) {
        fprintf(stderr, "plan item %s %lu without a value\n", word, vr);
        return 2;
      }
    } else if (!strcmp(word, "out")) {
      char *p = line + 3, *end;
      for (;; p = end) {
        unsigned long vr = strtoul(p, &end, 10), n = 1;
        if (end == p) break;
        if (*end == ':') {
          p = end + 1;
          n = strtoul(p, &end, 10);
          if (end == p || n == 0) return 2;
        }
        if (n_out >= MAXV || n_out_val + n > MAXV) return 2;
        out_vr[n_out++] = (fmi3ValueReference)vr;
        n_out_val += n;
      }
    } else {
      fprintf(stderr, "unknown plan item %s\n", word);
      return 2;
    }
  }
  fclose(plan);
  if (step <= 0 || stop <= 0 || !lib[0] || !token[0] || !name[0]) {
    fprintf(stderr, "plan needs lib, token, name, stop and step\n");
    return 2;
  }

  lib_t l = lib_open(lib);
  if (!l) {
    fprintf(stderr, "cannot load %s\n", lib);
    return 3;
  }
  fmi3InstantiateCoSimulationTYPE *inst = (fmi3InstantiateCoSimulationTYPE *)sym(l, "fmi3InstantiateCoSimulation");
  fmi3EnterInitializationModeTYPE *enter = (fmi3EnterInitializationModeTYPE *)sym(l, "fmi3EnterInitializationMode");
  fmi3ExitInitializationModeTYPE *exit_init = (fmi3ExitInitializationModeTYPE *)sym(l, "fmi3ExitInitializationMode");
  fmi3TerminateTYPE *terminate = (fmi3TerminateTYPE *)sym(l, "fmi3Terminate");
  fmi3FreeInstanceTYPE *free_inst = (fmi3FreeInstanceTYPE *)sym(l, "fmi3FreeInstance");
  fmi3SetFloat64TYPE *set_f64 = (fmi3SetFloat64TYPE *)sym(l, "fmi3SetFloat64");
  fmi3SetInt32TYPE *set_i32 = (fmi3SetInt32TYPE *)sym(l, "fmi3SetInt32");
  fmi3SetInt64TYPE *set_i64 = (fmi3SetInt64TYPE *)sym(l, "fmi3SetInt64");
  fmi3SetBooleanTYPE *set_bool = (fmi3SetBooleanTYPE *)sym(l, "fmi3SetBoolean");
  fmi3GetFloat64TYPE *get_f64 = (fmi3GetFloat64TYPE *)sym(l, "fmi3GetFloat64");
  fmi3DoStepTYPE *do_step = (fmi3DoStepTYPE *)sym(l, "fmi3DoStep");

  fmi3Instance c = inst(name, token, res[0] ? res : NULL, fmi3False, fmi3False,
                        fmi3False /* eventModeUsed */, fmi3False /* earlyReturnAllowed */, NULL, 0,
                        NULL, log_message, NULL);
  if (!c) {
    fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n");
    return 4;
  }
  for (size_t i = 0; i < n_val[K_F64]; i++) f64[i] = set_val[K_F64][i];
  for (size_t i = 0; i < n_val[K_I32]; i++) i32[i] = (fmi3Int32)set_val[K_I32][i];
  for (size_t i = 0; i < n_val[K_I64]; i++) i64[i] = (fmi3Int64)set_val[K_I64][i];
  for (size_t i = 0; i < n_val[K_BOOL]; i++) b[i] = set_val[K_BOOL][i] != 0.0;
  if (n_vr[K_F64]) check(set_f64(c, set_vr[K_F64], n_vr[K_F64], f64, n_val[K_F64]), "fmi3SetFloat64");
  if (n_vr[K_I32]) check(set_i32(c, set_vr[K_I32], n_vr[K_I32], i32, n_val[K_I32]), "fmi3SetInt32");
  if (n_vr[K_I64]) check(set_i64(c, set_vr[K_I64], n_vr[K_I64], i64, n_val[K_I64]), "fmi3SetInt64");
  if (n_vr[K_BOOL]) check(set_bool(c, set_vr[K_BOOL], n_vr[K_BOOL], b, n_val[K_BOOL]), "fmi3SetBoolean");
  check(enter(c, has_tol, tol, 0.0, fmi3True, stop), "fmi3EnterInitializationMode");
  check(exit_init(c), "fmi3ExitInitializationMode");

  FILE *out = fopen(argv[2], "w");
  if (!out) {
    perror(argv[2]);
    return 2;
  }
  long n = (long)(stop / step + 0.5);
  for (long i = 0; i < n && !failed; i++) {
    double t = (double)i * step;
    fmi3Boolean event = fmi3False, terminate_sim = fmi3False, early = fmi3False;
    fmi3Float64 last = -1.0;
    check(do_step(c, t, step, fmi3True, &event, &terminate_sim, &early, &last), "fmi3DoStep");
    if (early || terminate_sim || last != t + step) {
      fprintf(stderr, "fmi3DoStep at t=%.17g: earlyReturn %d, terminateSimulation %d, lastSuccessfulTime %.17g\n",
              t, (int)early, (int)terminate_sim, last);
      failed = 1;
    }
    check(get_f64(c, out_vr, n_out, out_val, n_out_val), "fmi3GetFloat64");
    fprintf(out, "%.17g", (double)(i + 1) * step);
    for (size_t j = 0; j < n_out_val; j++) fprintf(out, ",%.17g", out_val[j]);
    fputc('\n', out);
  }
  fclose(out);
  check(terminate(c), "fmi3Terminate");
  free_inst(c);
  return failed ? 5 : 0;
}
