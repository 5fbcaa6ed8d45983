/* SUNDIALS peer for scripts/bench (benchmark code, not part of the FMU).
 *
 * The GearStage equations (src/models/gear_stage.rs, seed 003 eq. 1) written again in C,
 * independently of the Rust code, and integrated by SUNDIALS:
 *   cvode-adams  CVODE, Adams-Moulton 1..12, fixed-point iteration (non-stiff),
 *   cvode-bdf    CVODE, BDF 1..5, Newton with a dense difference-quotient Jacobian,
 *   arkode-dp5   ARKODE ERKStep, Dormand-Prince 5(4) (the same pair as gearfmu's default),
 *   arkode-f78   ARKODE ERKStep, Fehlberg 8(7), 13 stages.
 * States [phi_a, w_a, delta, delta'] (no energy states). Mesh: Fourier stiffness
 * k = k_mean + sum_j k_cos[j] cos(j p) + k_sin[j] sin(j p), p = z_a phi_a + phase0;
 * transmission error e = sum_j A_j sin(o_j phi_a + p_j) (angle-driven); x = delta - e;
 * dead zone g; force k g + d x' in contact (noPulling: Modelica ElastoBacklash branches),
 * d_gap x' in the gap. The contact and noPulling switching functions are SUNDIALS root
 * functions (direction: becoming negative); at each root the mode is switched and the
 * integrator is restarted (ReInit) from the root.
 *
 * Usage:
 *   gear_peer rhs PARAMS            stdin "phi w delta ddelta contact" ->
 *                                   "F a_a a_b k e contact regime" (regime 0 full, 1 limited,
 *                                   2 clamped)
 *   gear_peer run PARAMS METHOD RTOL STOP STEP W_SYNC REPEATS TRAJ
 *     W_SYNC > 0: coupled run, pinion torque tau_a = T_r (W_SYNC - w_a)/(W_SYNC - w_r)
 *     recomputed at every communication step (T_r = flange_a.tau, w_r = w_a_start), with a
 *     restart at every step. Prints key=value lines (best wall time of REPEATS runs, counts);
 *     TRAJ ("-" for none) gets "t force w_a delta stored contact" at every communication point.
 */
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <time.h>

#define NH 8
#define NROOT 3

typedef struct {
  double ja, jb, rba, rbb, za, b, d, dgap, phase0;
  int nopull;
  double kmean, kc[NH], ks[NH];
  int nh; /* harmonics needed */
  double tea[NH], teo[NH], tep[NH];
  int te_m[NH]; /* mesh harmonic of a TE term (0: not at a mesh order) */
  double tau_a, tau_b;
  /* tolerances */
  double rel[4], atol[4];
} Par;

enum { GAP = 0, DRIVE = 1, BACK = -1 };
enum { FULL = 0, LIMITED = 1, CLAMPED = 2 };
typedef struct {
  int contact, regime;
} Mode;

typedef struct {
  Par p;
  Mode m;
  long nrhs;
} Sys;

static void die(const char *msg) {
  fprintf(stderr, "gear_peer: %s\n", msg);
  exit(2);
}

/* ---------- parameters: "name value" lines, the FMU's variable names ---------- */
static int get(FILE *f, const char *name, double *out) {
  char key[256];
  double v;
  rewind(f);
  while (fscanf(f, "%255s %lf", key, &v) == 2)
    if (strcmp(key, name) == 0) {
      *out = v;
      return 1;
    }
  return 0;
}
static double need(FILE *f, const char *name) {
  double v;
  if (!get(f, name, &v)) {
    fprintf(stderr, "gear_peer: parameter %s missing\n", name);
    exit(2);
  }
  return v;
}

typedef struct {
  double phi0, w0, delta0, ddelta0;
} Start;

static void kin(const Par *p, double phi, double w, double *k, double *e, double *edot) {
  double ph = p->za * phi + p->phase0;
  double s1 = sin(ph), c1 = cos(ph);
  double s[NH], c[NH];
  double sj = s1, cj = c1;
  for (int j = 0; j < p->nh; j++) {
    s[j] = sj;
    c[j] = cj;
    double cn = cj * c1 - sj * s1;
    sj = sj * c1 + cj * s1;
    cj = cn;
  }
  double kk = p->kmean;
  for (int j = 0; j < p->nh; j++) kk += p->kc[j] * c[j] + p->ks[j] * s[j];
  double ee = 0, de = 0;
  for (int j = 0; j < NH; j++) {
    if (p->tea[j] == 0.0) continue;
    int m = p->te_m[j];
    double sv, cv;
    if (m > 0) { /* sin(m ph + q), q = p_j - m phase0 */
      double q = p->tep[j] - m * p->phase0;
      sv = s[m - 1] * cos(q) + c[m - 1] * sin(q);
      cv = c[m - 1] * cos(q) - s[m - 1] * sin(q);
    } else {
      sv = sin(p->teo[j] * phi + p->tep[j]);
      cv = cos(p->teo[j] * phi + p->tep[j]);
    }
    ee += p->tea[j] * sv;
    de += p->tea[j] * p->teo[j] * cv;
  }
  *k = kk;
  *e = ee;
  *edot = de * w;
}

static double gdz(int contact, double x, double b) {
  return contact == DRIVE ? x - b : contact == BACK ? x + b : 0.0;
}

/* Mesh force [N] in mode m. */
static double force(const Par *p, Mode m, double k, double x, double xd) {
  if (m.contact == GAP) return p->dgap * xd;
  double kg = k * gdz(m.contact, x, p->b);
  if (!p->nopull || m.regime == FULL) return kg + p->d * xd;
  return m.regime == LIMITED ? 2.0 * kg : 0.0;
}

/* noPulling switching functions [fc - fd, fc + fd]. */
static void regime_fn(const Par *p, int contact, double k, double x, double xd, double r[2]) {
  double s = contact == BACK ? -1.0 : 1.0;
  double fc = s * k * gdz(contact, x, p->b), fd = s * p->d * xd;
  r[0] = fc - fd;
  r[1] = fc + fd;
}

static int classify_regime(const double r[2]) {
  return r[0] < 0 ? LIMITED : r[1] < 0 ? CLAMPED : FULL;
}

static Mode classify(const Par *p, double phi, double w, double delta, double ddelta) {
  double k, e, ed;
  kin(p, phi, w, &k, &e, &ed);
  double x = delta - e, xd = ddelta - ed;
  Mode m = {x > p->b ? DRIVE : x < -p->b ? BACK : GAP, FULL};
  if (m.contact != GAP && p->nopull) {
    double r[2];
    regime_fn(p, m.contact, k, x, xd, r);
    m.regime = classify_regime(r);
  }
  return m;
}

static void rhs_raw(const Sys *s, const double *y, double *yd, double *F) {
  const Par *p = &s->p;
  double k, e, ed;
  kin(p, y[0], y[1], &k, &e, &ed);
  double f = force(p, s->m, k, y[2] - e, y[3] - ed);
  double aa = (p->tau_a - p->rba * f) / p->ja;
  double ab = (p->tau_b + p->rbb * f) / p->jb;
  yd[0] = y[1];
  yd[1] = aa;
  yd[2] = y[3];
  yd[3] = p->rba * aa - p->rbb * ab;
  if (F) *F = f;
}

static int rhs(realtype t, N_Vector y, N_Vector yd, void *ud) {
  (void)t;
  Sys *s = ud;
  s->nrhs++;
  rhs_raw(s, N_VGetArrayPointer(y), N_VGetArrayPointer(yd), NULL);
  return 0;
}

/* Root functions of the current mode, oriented: >= 0 while the mode holds. */
static void roots_raw(const Sys *s, const double *y, double *g) {
  const Par *p = &s->p;
  double k, e, ed;
  kin(p, y[0], y[1], &k, &e, &ed);
  double x = y[2] - e, xd = y[3] - ed;
  g[0] = g[1] = g[2] = 1.0;
  switch (s->m.contact) {
  case GAP:
    g[0] = p->b - x;
    g[1] = x + p->b;
    return;
  case DRIVE: g[0] = x - p->b; break;
  case BACK: g[0] = -(x + p->b); break;
  }
  if (!p->nopull) return;
  double r[2];
  regime_fn(p, s->m.contact, k, x, xd, r);
  if (s->m.regime == FULL) {
    g[1] = r[0];
    g[2] = r[1];
  } else if (s->m.regime == LIMITED) {
    g[1] = -r[0];
  } else {
    g[1] = -r[1];
  }
}

static int roots(realtype t, N_Vector y, realtype *g, void *ud) {
  (void)t;
  roots_raw(ud, N_VGetArrayPointer(y), g);
  return 0;
}

/* The mode after root(s) `fired` at y: the firing switch is taken, the rest kept. */
static Mode next_mode(const Sys *s, const double *y, const int *fired) {
  const Par *p = &s->p;
  Mode m = s->m;
  double k, e, ed;
  kin(p, y[0], y[1], &k, &e, &ed);
  double x = y[2] - e, xd = y[3] - ed, r[2];
  if (m.contact == GAP) {
    m.contact = fired[0] ? DRIVE : fired[1] ? BACK : GAP;
    if (m.contact != GAP && p->nopull) {
      regime_fn(p, m.contact, k, x, xd, r);
      m.regime = classify_regime(r);
    }
    return m;
  }
  if (fired[0]) {
    m.contact = GAP;
    m.regime = FULL;
    return m;
  }
  regime_fn(p, m.contact, k, x, xd, r);
  if (m.regime == FULL)
    m.regime = fired[1] ? LIMITED : CLAMPED;
  else if (m.regime == LIMITED)
    m.regime = r[1] < 0 ? CLAMPED : FULL;
  else
    m.regime = r[0] < 0 ? LIMITED : FULL;
  return m;
}

static int ewt(N_Vector y, N_Vector w, void *ud) {
  const Par *p = &((Sys *)ud)->p;
  double *yy = N_VGetArrayPointer(y), *ww = N_VGetArrayPointer(w);
  for (int i = 0; i < 4; i++) ww[i] = 1.0 / (p->atol[i] + p->rel[i] * fabs(yy[i]));
  return 0;
}

static void load(const char *path, Par *p, Start *st, double rtol, double *max_step) {
  FILE *f = fopen(path, "r");
  if (!f) die("cannot open parameter file");
  memset(p, 0, sizeof *p);
  p->ja = need(f, "J_a");
  p->jb = need(f, "J_b");
  p->rba = need(f, "rb_a");
  p->rbb = need(f, "rb_b");
  p->za = need(f, "z_a");
  p->b = 0.5 * need(f, "backlash");
  p->d = need(f, "mesh.d");
  p->dgap = need(f, "mesh.d_gap");
  p->nopull = need(f, "mesh.noPulling") != 0.0;
  p->phase0 = need(f, "mesh.phase0");
  p->tau_a = need(f, "flange_a.tau");
  p->tau_b = need(f, "flange_b.tau");
  if (need(f, "excitation") != 1.0) die("only the angle-driven excitation is implemented");
  if (p->b <= 0) die("backlash must be > 0");
  int model = (int)need(f, "mesh.stiffnessModel");
  if (model != 1 && model != 2) die("only constant and Fourier stiffness are implemented");
  p->kmean = need(f, "mesh.k_mean");
  char name[64];
  for (int j = 0; j < NH; j++) {
    if (model == 2) {
      snprintf(name, sizeof name, "mesh.k_cos[%d]", j + 1);
      p->kc[j] = need(f, name);
      snprintf(name, sizeof name, "mesh.k_sin[%d]", j + 1);
      p->ks[j] = need(f, name);
      if (p->kc[j] != 0 || p->ks[j] != 0) p->nh = j + 1;
    }
    snprintf(name, sizeof name, "te.amplitude[%d]", j + 1);
    p->tea[j] = need(f, name);
    snprintf(name, sizeof name, "te.order[%d]", j + 1);
    p->teo[j] = need(f, name);
    snprintf(name, sizeof name, "te.phase[%d]", j + 1);
    p->tep[j] = need(f, name);
  }
  double te_max = 0, te_sum = 0;
  for (int j = 0; j < NH; j++) {
    if (p->tea[j] == 0) continue;
    double m = round(p->teo[j] / p->za);
    if (m >= 1 && m <= NH && m * p->za == p->teo[j]) {
      p->te_m[j] = (int)m;
      if ((int)m > p->nh) p->nh = (int)m;
    }
    te_sum += fabs(p->tea[j]);
    if (fabs(p->teo[j]) > te_max) te_max = fabs(p->teo[j]);
  }
  st->phi0 = need(f, "phi_a_start");
  st->w0 = need(f, "w_a_start");
  st->delta0 = need(f, "delta_start");
  st->ddelta0 = 0;
  double minv = p->rba * p->rba / p->ja + p->rbb * p->rbb / p->jb; /* 1/m_red */
  double fs = (p->rba * p->tau_a / p->ja - p->rbb * p->tau_b / p->jb) / minv;
  if (need(f, "startInEquilibrium") != 0.0) {
    double k, e, ed;
    kin(p, st->phi0, st->w0, &k, &e, &ed);
    double xeq = fs / k + (fs > 0 ? p->b : fs < 0 ? -p->b : 0.0);
    st->delta0 = xeq + e;
    st->ddelta0 = ed;
  }
  /* Tolerances as gearfmu: angle and speed relative with floors rtol*1, rtol*max(|w0|,1);
   * delta and delta' absolute, rtol*L and rtol*L*w_n. */
  double kref = p->kmean;
  for (int j = 0; j < NH; j++) kref += fabs(p->kc[j]) + fabs(p->ks[j]);
  double l = fmax(fmax(te_sum, fabs(fs) / kref), 1e-6);
  double wn = sqrt(kref * minv);
  double nominal[4] = {1.0, fmax(fabs(st->w0), 1.0), l, l * wn};
  for (int i = 0; i < 4; i++) {
    p->rel[i] = i < 2 ? rtol : 0.0;
    p->atol[i] = nominal[i] * rtol;
  }
  /* gearfmu's step bound: 32 samples per period of the fastest TE term. */
  *max_step = need(f, "maxStep");
  if (te_max > 0 && st->w0 != 0)
    *max_step = fmin(*max_step, 2 * M_PI / (32 * te_max * fabs(st->w0)));
  fclose(f);
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

enum { CV_ADAMS_M, CV_BDF_M, ERK_DP5, ERK_F78 };

typedef struct {
  long steps, rhs, roots, restarts, impacts;
} Counts;

typedef struct {
  int method;
  void *mem;
  SUNContext ctx;
  N_Vector y;
  SUNMatrix A;
  SUNLinearSolver LS;
  SUNNonlinearSolver NLS;
  Sys sys;
  Counts c;
} Solver;

static void check(int flag, const char *what) {
  if (flag < 0) {
    fprintf(stderr, "gear_peer: %s failed with %d\n", what, flag);
    exit(3);
  }
}

/* Adds the steps since the last (re)start: ReInit resets SUNDIALS' counters. */
static void collect(Solver *s) {
  long n = 0;
  if (s->method <= CV_BDF_M)
    CVodeGetNumSteps(s->mem, &n);
  else
    ERKStepGetNumSteps(s->mem, &n);
  s->c.steps += n;
}

static void setup(Solver *s, double t0, double max_step) {
  int rootdir[NROOT] = {-1, -1, -1};
  if (s->method <= CV_BDF_M) {
    s->mem = CVodeCreate(s->method == CV_ADAMS_M ? CV_ADAMS : CV_BDF, s->ctx);
    check(CVodeInit(s->mem, rhs, t0, s->y), "CVodeInit");
    check(CVodeSetUserData(s->mem, &s->sys), "user data");
    check(CVodeWFtolerances(s->mem, ewt), "tolerances");
    check(CVodeSetMaxStep(s->mem, max_step), "max step");
    check(CVodeSetMaxNumSteps(s->mem, 100000000L), "max steps");
    check(CVodeRootInit(s->mem, NROOT, roots), "roots");
    check(CVodeSetRootDirection(s->mem, rootdir), "root direction");
    CVodeSetNoInactiveRootWarn(s->mem);
    if (s->method == CV_ADAMS_M) {
      s->NLS = SUNNonlinSol_FixedPoint(s->y, 0, s->ctx);
      check(CVodeSetNonlinearSolver(s->mem, s->NLS), "fixed point");
    } else {
      s->A = SUNDenseMatrix(4, 4, s->ctx);
      s->LS = SUNLinSol_Dense(s->y, s->A, s->ctx);
      check(CVodeSetLinearSolver(s->mem, s->LS, s->A), "dense solver");
    }
  } else {
    s->mem = ERKStepCreate(rhs, t0, s->y, s->ctx);
    check(ERKStepSetTableNum(s->mem, s->method == ERK_DP5 ? ARKODE_DORMAND_PRINCE_7_4_5
                                                         : ARKODE_FEHLBERG_13_7_8),
          "table");
    check(ERKStepSetUserData(s->mem, &s->sys), "user data");
    check(ERKStepWFtolerances(s->mem, ewt), "tolerances");
    check(ERKStepSetMaxStep(s->mem, max_step), "max step");
    check(ERKStepSetMaxNumSteps(s->mem, 100000000L), "max steps");
    check(ERKStepRootInit(s->mem, NROOT, roots), "roots");
    check(ERKStepSetRootDirection(s->mem, rootdir), "root direction");
    ERKStepSetNoInactiveRootWarn(s->mem);
  }
}

static void reinit(Solver *s, double t) {
  collect(s);
  s->c.restarts++;
  if (s->method <= CV_BDF_M)
    check(CVodeReInit(s->mem, t, s->y), "CVodeReInit");
  else
    check(ERKStepReInit(s->mem, rhs, t, s->y), "ERKStepReInit");
}

static void teardown(Solver *s) {
  if (s->method <= CV_BDF_M) {
    CVodeFree(&s->mem);
    if (s->NLS) SUNNonlinSolFree(s->NLS);
    if (s->LS) SUNLinSolFree(s->LS);
    if (s->A) SUNMatDestroy(s->A);
  } else {
    ERKStepFree(&s->mem);
  }
  s->NLS = NULL;
  s->LS = NULL;
  s->A = NULL;
}

/* Integrates to tout (interpolated unless stop), switching modes at roots. */
static void advance(Solver *s, double *t, double tout, int stop) {
  while (*t < tout) {
    int flag;
    if (s->method <= CV_BDF_M) {
      if (stop) CVodeSetStopTime(s->mem, tout);
      flag = CVode(s->mem, tout, s->y, t, CV_NORMAL);
      check(flag, "CVode");
    } else {
      if (stop) ERKStepSetStopTime(s->mem, tout);
      flag = ERKStepEvolve(s->mem, tout, s->y, t, ARK_NORMAL);
      check(flag, "ERKStepEvolve");
    }
    if (flag == CV_ROOT_RETURN /* == ARK_ROOT_RETURN */) {
      int fired[NROOT];
      if (s->method <= CV_BDF_M)
        CVodeGetRootInfo(s->mem, fired);
      else
        ERKStepGetRootInfo(s->mem, fired);
      Mode old = s->sys.m;
      s->sys.m = next_mode(&s->sys, N_VGetArrayPointer(s->y), fired);
      if (old.contact == GAP && s->sys.m.contact != GAP) s->c.impacts++;
      s->c.roots++;
      reinit(s, *t);
    } else if (flag != 0 && flag != CV_TSTOP_RETURN) {
      fprintf(stderr, "gear_peer: unexpected flag %d\n", flag);
      exit(3);
    }
  }
}

typedef struct {
  double t, F, w, delta, stored;
  int contact;
} Sample;

static Sample sample(const Solver *s, double t) {
  const double *y = N_VGetArrayPointer(s->y);
  const Par *p = &s->sys.p;
  double yd[4], F, k, e, ed;
  rhs_raw(&s->sys, y, yd, &F);
  kin(p, y[0], y[1], &k, &e, &ed);
  double g = gdz(s->sys.m.contact, y[2] - e, p->b);
  double wb = (p->rba * y[1] - y[3]) / p->rbb;
  double stored = 0.5 * (p->ja * y[1] * y[1] + p->jb * wb * wb + k * g * g);
  return (Sample){t, F, y[1], y[2], stored, s->sys.m.contact};
}

/* One whole simulation (the part instruction counts are collected for). */
__attribute__((noinline)) void run_case(Solver *s, const Par *p, const Start *st, double stop,
                                        double step, double w_sync, double max_step,
                                        Sample *traj) {
  double *y = N_VGetArrayPointer(s->y);
  y[0] = st->phi0;
  y[1] = st->w0;
  y[2] = st->delta0;
  y[3] = st->ddelta0;
  s->sys.p = *p;
  s->sys.nrhs = 0;
  memset(&s->c, 0, sizeof s->c);
  double w_r = st->w0, t_r = p->tau_a;
  if (w_sync > 0) s->sys.p.tau_a = t_r * (w_sync - y[1]) / (w_sync - w_r);
  s->sys.m = classify(&s->sys.p, y[0], y[1], y[2], y[3]);
  setup(s, 0.0, max_step);
  long n = lround(stop / step);
  double t = 0;
  traj[0] = sample(s, 0.0);
  for (long i = 0; i < n; i++) {
    double tout = (i + 1) * step;
    advance(s, &t, tout, w_sync > 0);
    traj[i + 1] = sample(s, tout);
    if (w_sync > 0 && i + 1 < n) {
      s->sys.p.tau_a = t_r * (w_sync - y[1]) / (w_sync - w_r);
      reinit(s, t);
    }
  }
  collect(s);
  s->c.rhs = s->sys.nrhs;
  teardown(s);
}

static int method_of(const char *m) {
  if (!strcmp(m, "cvode-adams")) return CV_ADAMS_M;
  if (!strcmp(m, "cvode-bdf")) return CV_BDF_M;
  if (!strcmp(m, "arkode-dp5")) return ERK_DP5;
  if (!strcmp(m, "arkode-f78")) return ERK_F78;
  die("method must be cvode-adams, cvode-bdf, arkode-dp5 or arkode-f78");
  return -1;
}

int main(int argc, char **argv) {
  if (argc >= 3 && !strcmp(argv[1], "rhs")) {
    Par p;
    Start st;
    double ms;
    load(argv[2], &p, &st, 1e-8, &ms);
    Sys s = {p, {0, 0}, 0};
    double y[4], yd[4], F, k, e, ed;
    int contact;
    while (scanf("%lf %lf %lf %lf %d", &y[0], &y[1], &y[2], &y[3], &contact) == 5) {
      s.m = classify(&p, y[0], y[1], y[2], y[3]);
      if (contact != s.m.contact) { /* a tie at a flank: keep the FMU's contact state */
        kin(&p, y[0], y[1], &k, &e, &ed);
        s.m.contact = contact;
        double r[2];
        regime_fn(&p, contact, k, y[2] - e, y[3] - ed, r);
        s.m.regime = contact == GAP || !p.nopull ? FULL : classify_regime(r);
      }
      rhs_raw(&s, y, yd, &F);
      kin(&p, y[0], y[1], &k, &e, &ed);
      double ab = (p.tau_b + p.rbb * F) / p.jb;
      printf("%.17g %.17g %.17g %.17g %.17g %d %d\n", F, yd[1], ab, k, e, s.m.contact,
             s.m.regime);
    }
    return 0;
  }
  if (argc != 10 || strcmp(argv[1], "run")) {
    fprintf(stderr, "usage: gear_peer rhs PARAMS | gear_peer run PARAMS METHOD RTOL STOP STEP "
                    "W_SYNC REPEATS TRAJ\n");
    return 2;
  }
  Solver s;
  memset(&s, 0, sizeof s);
  s.method = method_of(argv[3]);
  double rtol = atof(argv[4]), stop = atof(argv[5]), step = atof(argv[6]);
  double w_sync = atof(argv[7]);
  int repeats = atoi(argv[8]);
  Par p;
  Start st;
  double max_step;
  load(argv[2], &p, &st, rtol, &max_step);
  check(SUNContext_Create(NULL, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(4, s.ctx);
  long n = lround(stop / step);
  Sample *traj = malloc((n + 1) * sizeof *traj);
  double best = INFINITY;
  for (int r = 0; r < repeats; r++) {
    double t0 = now();
    run_case(&s, &p, &st, stop, step, w_sync, max_step, traj);
    double dt = now() - t0;
    if (dt < best) best = dt;
  }
  printf("wall=%.9g\nsteps=%ld\nrhs=%ld\nroots=%ld\nrestarts=%ld\nimpacts=%ld\n", best,
         s.c.steps, s.c.rhs, s.c.roots, s.c.restarts, s.c.impacts);
  if (strcmp(argv[9], "-")) {
    FILE *f = fopen(argv[9], "w");
    if (!f) die("cannot write trajectory");
    for (long i = 0; i <= n; i++)
      fprintf(f, "%.17g %.17g %.17g %.17g %.17g %d\n", traj[i].t, traj[i].F, traj[i].w,
              traj[i].delta, traj[i].stored, traj[i].contact);
    fclose(f);
  }
  free(traj);
  N_VDestroy(s.y);
  SUNContext_Free(&s.ctx);
  return 0;
}
