"""The generic hostile FMI 2.0 master (tests/c/campaign.c) against every FMU of dist/: the test
cases come from each FMU's own modelDescription.xml (extreme values of every settable variable,
hostile step sizes, NULL pointers and huge array lengths, every function in every state, bit
flips of a serialized state, random call sequences), each in a forked child under a watchdog.

- test_campaign_finds_nothing[<Model>]: no hang, crash, fmi2Fatal, invalid status, non-finite
  output returned with fmi2OK or refused outputs after fmi2OK, and fmi2Error wherever the
  standard requires it (run with `pytest -s` to see the counts per category);
- test_campaign_lifecycle_is_memcheck_clean[<Model>]: the --lifecycle mode under valgrind;
- the Model Exchange categories (me-states, me-values, me-pointers, me-cross, me-random, me-euler)
  run in test_campaign_finds_nothing for every FMU that declares <ModelExchange> (nx from its
  <Derivatives>, ni from numberOfEventIndicators): every function in every ME state, hostile
  states and times, NULL and huge/wrong array lengths, each interface's functions and FMU
  states in the other's instance, random ME sequences, and an explicit-Euler master running
  through the contact events; test_campaign_me_lifecycle_is_memcheck_clean: --lifecycle-me
  under valgrind; test_campaign_detects_model_exchange_defects: the ME oracle on a fake FMU;
- test_campaign_detects_*: the oracle itself, on a fake FMU built here with planted defects
  (a hang, a non-finite output, a crash, an fmi2Fatal, a hang the watchdog cannot stop).
"""
import os
import pathlib
import re
import shutil
import subprocess
import time

import pytest
from conftest import extracted as cached_extraction
from conftest import model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = sorted((ROOT / "dist").glob("*.fmu"))
SOURCE = ROOT / "tests" / "c" / "campaign.c"

# The bound of the per-FMU run: every variable at its most dangerous values (1e300, DBL_MAX,
# 5e-324, NaN) and up to 4000 extreme cases in all (the Drivetrain's ~3500 mandatory ones plus a
# spread of the rest; every Real input's derivatives on top), 300 bit flips, 300 random
# sequences. Measured on 2 cores (--jobs 2): the four small FMUs take under 1 s each; the
# Drivetrain (~16 ms per initialization) 18 s, and 77 s with the 17 hangs of the 04:45 build
# of 2026-12-17 (each costs the watchdog). The watchdog is the 10 s of a hang. The whole file: 37 s.
CAMPAIGN_ARGS = ["--cases", "4000", "--flips", "300", "--sequences", "300", "--watchdog", "10",
                 "--timeout", "120"]
JOBS = str(max(1, min(os.cpu_count() or 1, 4)))

# Model Exchange, on top of that (the me-* categories): 200 random ME sequences, 18 explicit
# Euler runs of up to 10,000 steps. Measured on 2 busy cores (--jobs 2): about 2 s per FMU, the
# Drivetrain 3 s.
ME_ARGS = ["--me-sequences", "200", "--me-euler-steps", "10000"]
# The configuration the ME cases run from where the default is not an ODE with events: the
# Drivetrain's default shafts are wave shafts (refused in ME), so every shaft[k] is massless.
# Its default stages have no backlash (two-flank contact, no contact events): the Euler runs
# give every stage 0.2 mm, so the explicit Euler master runs through contact events.
ME_BASE = {"Drivetrain": [a for k in range(1, 10) for a in ("--me-base", f"shaft[{k}].shaftModel=1")]
           + [a for k in range(1, 9) for a in ("--me-euler-base", f"stage[{k}].backlash=2e-4")]}


def me_capable(fmu):
    return model_description(fmu).modelExchange is not None


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    exe = tmp_path_factory.mktemp("campaign") / "campaign"
    subprocess.run(
        ["gcc", "-O1", "-g", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(SOURCE),
         "-ldl", "-lm"],
        check=True,
    )
    return exe


@pytest.fixture(scope="module")
def extracted():
    """The directory of an extracted FMU, one per FMU (the harness's shared extraction, all of
    the archive, as a master would extract it)."""
    return lambda fmu: pathlib.Path(cached_extraction(fmu))


def total_line(out, model=r"\S+"):
    """The campaign's last line, `campaign <model>: N cases, N FMI calls, N failures (...)`."""
    m = re.search(rf"^campaign {model}: (\d+) cases, (\d+) FMI calls, (\d+) failures \((.*)\)",
                  out, re.M)
    assert m, out[-3000:]
    return int(m.group(1)), int(m.group(2)), int(m.group(3)), m.group(4)


def summary(out):
    return "\n".join(l for l in out.splitlines() if l.startswith("campaign "))


def failures_digest(out, limit=60):
    fails = [l for l in out.splitlines() if l.startswith("FAIL ")]
    head = "\n".join(f[:300] for f in fails[:limit])
    more = f"\n... and {len(fails) - limit} more" if len(fails) > limit else ""
    return f"{len(fails)} failures:\n{head}{more}"


def category_line(out, model, cat):
    """(cases, calls, failures, rest of the line) of one category's summary line, or None."""
    m = re.search(rf"^campaign {model} {cat}: (\d+) cases, (\d+) FMI calls, (\d+) failures \((.*)$",
                  out, re.M)
    return (int(m.group(1)), int(m.group(2)), int(m.group(3)), m.group(4)) if m else None


ME_CATEGORIES = ["me-states", "me-values", "me-pointers", "me-cross", "me-random", "me-euler"]


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_campaign_finds_nothing(campaign, extracted, fmu):
    d = extracted(fmu)
    me_args = ME_ARGS + ME_BASE.get(fmu.stem, []) if me_capable(fmu) else []
    t0 = time.monotonic()
    r = subprocess.run([str(campaign), str(d), *CAMPAIGN_ARGS, *me_args, "--jobs", JOBS],
                       capture_output=True, text=True, timeout=1800)
    wall = time.monotonic() - t0
    print(f"\n{summary(r.stdout)}\nwall time {wall:.1f} s")
    cases, calls, failures, kinds = total_line(r.stdout)
    assert cases > 100 and calls > cases
    assert failures == 0 and r.returncode == 0, (
        f"{failures_digest(r.stdout)}\n\n{summary(r.stdout)}\n(the full report: "
        f"{campaign} {d} {' '.join(CAMPAIGN_ARGS + me_args)})")
    if me_capable(fmu):
        md = model_description(fmu)
        nx = len(md.derivatives)
        for cat in ME_CATEGORIES:
            line = category_line(r.stdout, md.modelName, cat)
            assert line and line[0] > 0 and line[1] > line[0], f"no {cat} cases ran:\n{summary(r.stdout)}"
        # Every state slot at each of the 7 hostile values, 14 times in 2 states.
        assert category_line(r.stdout, md.modelName, "me-values")[0] == 7 * nx + 2 * 14
        if md.numberOfEventIndicators:
            # The explicit Euler master ran through events (contacts, stiffness segments).
            m = re.search(r"^campaign \S+ me-euler: .*; (\d+) events in (\d+) Euler runs", r.stdout, re.M)
            assert m and int(m.group(1)) > 0, summary(r.stdout)


def couplings(fmu):
    """The Integer parameters `coupling` / `<flange>.coupling` of an FMU (its TLM ports)."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    return [v.name for v in md.modelVariables
            if v.causality == "parameter" and v.type == "Integer"
            and (v.name == "coupling" or v.name.endswith(".coupling"))]


TLM_FMUS = [f for f in FMUS if couplings(f)]


@pytest.mark.parametrize("fmu", TLM_FMUS, ids=lambda p: p.stem)
def test_campaign_in_tlm_mode_finds_nothing(campaign, extracted, fmu):
    """The same campaign from the TLM configuration: every coupling parameter at 2 (TLM), so
    the waves, slopes and impedances are read, at their extremes too. A smaller bound."""
    d = extracted(fmu)
    base = [a for name in couplings(fmu) for a in ("--base", f"{name}=2")]
    if fmu.stem == "Shaft":
        base += ["--base", "shaftModel=2"]
    args = ["--cases", "1500", "--flips", "100", "--sequences", "150", "--watchdog", "10",
            "--timeout", "120", "--category", "extremes"]
    r = subprocess.run([str(campaign), str(d), *args, *base, "--jobs", JOBS],
                       capture_output=True, text=True, timeout=1800)
    print(f"\n{summary(r.stdout)} (from {' '.join(base[1::2])})")
    cases, calls, failures, kinds = total_line(r.stdout)
    assert cases > 50 and calls > cases
    assert failures == 0 and r.returncode == 0, failures_digest(r.stdout)
    r = subprocess.run([str(campaign), str(d), *args[:-2], "--category", "random", *base, "--jobs", JOBS],
                       capture_output=True, text=True, timeout=1800)
    print(summary(r.stdout))
    assert total_line(r.stdout)[2] == 0 and r.returncode == 0, failures_digest(r.stdout)


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_campaign_lifecycle_is_memcheck_clean(campaign, extracted, fmu):
    assert shutil.which("valgrind"), "valgrind is installed by scripts/setup"
    d = extracted(fmu)
    r = subprocess.run(
        ["valgrind", "--tool=memcheck", "--error-exitcode=99", "--leak-check=full",
         "--errors-for-leak-kinds=definite", str(campaign), str(d), "--lifecycle"],
        capture_output=True, text=True, timeout=900,
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert re.search(r"^lifecycle \S+: \d+ FMI calls, 0 failures$", r.stdout, re.M), r.stdout
    assert "ERROR SUMMARY: 0 errors" in r.stderr, r.stderr[-2000:]


@pytest.mark.parametrize("fmu", [f for f in FMUS if me_capable(f)], ids=lambda p: p.stem)
def test_campaign_me_lifecycle_is_memcheck_clean(campaign, extracted, fmu):
    """One ordinary Model Exchange lifecycle (--lifecycle-me: every parameter at its start
    value, the event iteration, 20 explicit Euler steps with event mode every 5, directional
    derivatives of every derivative along every state, FMU state get/serialize/deserialize/set,
    terminate, reset) under valgrind memcheck: no error, no definite leak."""
    assert shutil.which("valgrind"), "valgrind is installed by scripts/setup"
    d = extracted(fmu)
    base = [a for a in ME_BASE.get(fmu.stem, []) if a != "--me-euler-base" and "backlash" not in a]
    r = subprocess.run(
        ["valgrind", "--tool=memcheck", "--error-exitcode=99", "--leak-check=full",
         "--errors-for-leak-kinds=definite", str(campaign), str(d), "--lifecycle-me", *base],
        capture_output=True, text=True, timeout=900,
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert re.search(r"^lifecycle-me \S+: \d+ FMI calls, 0 failures$", r.stdout, re.M), r.stdout
    assert "ERROR SUMMARY: 0 errors" in r.stderr, r.stderr[-2000:]


# ----------------------------------------------------------------------------------------------
# The oracle, on a fake FMU with planted defects.

FAKE_C = r"""
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef int fmi2Status;
enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal };
#define EXPORT __attribute__((visibility("default")))
#define GUID "{fake-0000-campaign}"

/* vr 0 p.hang, 1 p.tiny, 2 y (output), 3 u (input), 4 the oddly named tunable parameter. */
typedef struct { double x[5]; double t; } Inst;

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT fmi2Component fmi2Instantiate(fmi2String name, int type, fmi2String guid, fmi2String res,
                                     const void *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log;
    if (!name || !*name || type != 1 || !guid || strcmp(guid, GUID) != 0 || !cb) return NULL;
    Inst *i = calloc(1, sizeof *i);
    i->x[0] = i->x[1] = 1.0;
    i->x[4] = 2.0;
    return i;
}
EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String *cats) {
    (void)on; (void)cats;
    return c && (n == 0 || cats) ? fmi2OK : fmi2Error;
}
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0,
                                      fmi2Boolean d, fmi2Real e) {
    (void)a; (void)b; (void)d; (void)e;
    if (!c) return fmi2Error;
    ((Inst *)c)->t = t0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Inst *i = c;
    if (!i) return fmi2Error;
    if (i->x[0] == 1e300) sleep(30);                       /* planted: a hang */
    if (i->x[0] == -1e300) {                               /* planted: a hang the watchdog */
        sigset_t s;                                        /* cannot stop */
        sigemptyset(&s);
        sigaddset(&s, SIGALRM);
        sigprocmask(SIG_BLOCK, &s, NULL);
        sleep(30);
    }
    if (i->x[1] == -1e300) return fmi2Fatal;               /* planted: fmi2Fatal */
    return fmi2OK;
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    Inst *i = c;
    if (!i || (n && (!vr || !v))) return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] > 4) return fmi2Error;
        v[k] = vr[k] == 2 ? (i->x[1] == 5e-324 ? INFINITY : 0.0)  /* planted: inf output */
                          : i->x[vr[k]];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Real *v) {
    Inst *i = c;
    if (!i || (n && (!vr || !v))) return fmi2Error;
    for (size_t k = 0; k < n; k++)
        if (vr[k] > 4 || vr[k] == 2 || !isfinite(v[k])) return fmi2Error;
    for (size_t k = 0; k < n; k++) i->x[vr[k]] = v[k];
    return fmi2OK;
}
#define NONE(name, ...) EXPORT fmi2Status name(fmi2Component c, __VA_ARGS__) { (void)c; return fmi2Error; }
#define NONE0(name) EXPORT fmi2Status name(fmi2Component c) { (void)c; return fmi2Error; }
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Integer *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Boolean *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2String *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Integer *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Boolean *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2String *v) {
    (void)vr; (void)v; return c && n == 0 ? fmi2OK : fmi2Error; }
NONE(fmi2GetFMUstate, fmi2FMUstate *s)
NONE(fmi2SetFMUstate, fmi2FMUstate s)
NONE(fmi2FreeFMUstate, fmi2FMUstate *s)
NONE(fmi2SerializedFMUstateSize, fmi2FMUstate s, size_t *n)
NONE(fmi2SerializeFMUstate, fmi2FMUstate s, fmi2Byte *b, size_t n)
NONE(fmi2DeSerializeFMUstate, const fmi2Byte *b, size_t n, fmi2FMUstate *s)
NONE(fmi2GetDirectionalDerivative, const fmi2ValueReference *a, size_t b, const fmi2ValueReference *d,
     size_t e, const fmi2Real *f, fmi2Real *g)
NONE(fmi2SetRealInputDerivatives, const fmi2ValueReference *a, size_t b, const fmi2Integer *d, const fmi2Real *e)
NONE(fmi2GetRealOutputDerivatives, const fmi2ValueReference *a, size_t b, const fmi2Integer *d, fmi2Real *e)
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no) {
    Inst *i = c;
    (void)no;
    if (!i || !(h >= 0) || !isfinite(h) || t != i->t) return fmi2Error;
    if (i->x[3] == -DBL_MAX) raise(SIGSEGV);               /* planted: a crash */
    i->t = t + h;
    return fmi2OK;
}
NONE0(fmi2CancelStep)
NONE(fmi2GetStatus, int k, fmi2Status *v)
NONE(fmi2GetRealStatus, int k, fmi2Real *v)
NONE(fmi2GetIntegerStatus, int k, fmi2Integer *v)
NONE(fmi2GetBooleanStatus, int k, fmi2Boolean *v)
NONE(fmi2GetStringStatus, int k, fmi2String *v)
"""

# Written by hand: attributes in unusual orders, single and double quotes, entities in a name,
# comments, a variable type element with min/max before start.
FAKE_XML = """<?xml version="1.0" encoding="UTF-8"?>
<!-- a fake FMU for the campaign's self-test; <ScalarVariable name="not a variable"> -->
<fmiModelDescription guid="{fake-0000-campaign}" fmiVersion="2.0" modelName="Fake">
  <CoSimulation canGetAndSetFMUstate="false" modelIdentifier='Fake' canSerializeFMUstate="false"/>
  <ModelVariables>
    <ScalarVariable valueReference="0" name="p.hang" variability="fixed" causality="parameter" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name='p.tiny' causality='parameter' variability='fixed' valueReference='1'>
      <Real start='1'/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable
        causality="input" name="u" valueReference="3">
      <!-- an input -->
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable causality="parameter" valueReference="4" variability="tunable"
        name="p.&quot;odd&quot; &amp; &lt;name&gt; &apos;x&apos; &#233;">
      <Real max="5" start="2" min='-1'/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3"/></Outputs></ModelStructure>
</fmiModelDescription>
"""


@pytest.fixture(scope="module")
def fake_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("fake_fmu")
    (d / "modelDescription.xml").write_text(FAKE_XML)
    (d / "resources").mkdir()
    lib = d / "binaries" / "linux64"
    lib.mkdir(parents=True)
    src = d / "fake.c"
    src.write_text(FAKE_C)
    subprocess.run(["gcc", "-O1", "-Wall", "-Werror", "-shared", "-fPIC", "-fvisibility=hidden",
                    "-o", str(lib / "Fake.so"), str(src)], check=True)
    return d


def test_campaign_reads_the_model_description(campaign, fake_fmu):
    r = subprocess.run([str(campaign), str(fake_fmu), "--list"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "model Fake, modelIdentifier Fake, guid {fake-0000-campaign}, 5 variables" in out, out
    assert re.search(r"^\s+0 Real\s+parameter\s+fixed\s+p\.hang\s+start=1$", out, re.M), out
    assert re.search(r"^\s+1 Real\s+parameter\s+fixed\s+p\.tiny\s+start=1$", out, re.M), out
    assert re.search(r"^\s+2 Real\s+output\s+continuous\s+y\s*$", out, re.M), out
    assert re.search(r"^\s+3 Real\s+input\s+continuous\s+u\s+start=0$", out, re.M), out
    odd = "p.\"odd\" & <name> 'x' \u00e9"
    assert re.search(rf"^\s+4 Real\s+parameter\s+tunable\s+{re.escape(odd)}\s+start=2 min=-1 max=5$",
                     out, re.M), out
    assert "not a variable" not in out


def fail_block(out, header):
    """The FAIL line starting with `header` and its call sequence and last message."""
    lines = out.splitlines()
    for i, l in enumerate(lines):
        if l.startswith(header):
            block = [l]
            for m in lines[i + 1:]:
                if not m.startswith("  "):
                    break
                block.append(m)
            return "\n".join(block)
    raise AssertionError(f"no '{header}' in:\n{out[-6000:]}")


def test_campaign_detects_a_hang_and_a_nonfinite_output(campaign, fake_fmu):
    t0 = time.monotonic()
    r = subprocess.run([str(campaign), str(fake_fmu), "--category", "extremes", "--watchdog", "2",
                        "--timeout", "4", "--jobs", "2"],
                       capture_output=True, text=True, timeout=300)
    wall = time.monotonic() - t0
    out = r.stdout
    print(f"\n{summary(out)}\nwall time {wall:.1f} s")
    assert r.returncode == 1, out[-3000:] + r.stderr[-2000:]

    hang = fail_block(out, "FAIL Fake extremes p.hang=1e+300: HANG: fmi2ExitInitializationMode(c) "
                           "did not return within 2 s")
    assert "  call sequence:" in hang
    seq = [l.strip() for l in hang.splitlines() if l.startswith("    ")]
    assert seq[0].startswith('fmi2Instantiate("campaign", fmi2CoSimulation(1), "{fake-0000-campaign}", '
                             '"file://') and seq[0].endswith("-> instance"), hang
    assert seq[1:] == [
        "fmi2SetupExperiment(c, 0, 0, 0, 0, 0) -> fmi2OK",
        "fmi2EnterInitializationMode(c) -> fmi2OK",
        "fmi2SetReal(c, [p.hang(0)], 1, [1.0000000000000001e+300]) -> fmi2OK",
        "fmi2ExitInitializationMode(c) -> (no return within 2 s: watchdog)",
    ], hang

    inf = fail_block(out, "FAIL Fake extremes p.tiny=5e-324: non-finite output y = inf returned with "
                          "fmi2OK (after fmi2ExitInitializationMode returned fmi2OK)")
    seq = [l.strip() for l in inf.splitlines() if l.startswith("    ")]
    assert seq[1:] == [
        "fmi2SetupExperiment(c, 0, 0, 0, 0, 0) -> fmi2OK",
        "fmi2EnterInitializationMode(c) -> fmi2OK",
        "fmi2SetReal(c, [p.tiny(1)], 1, [4.9406564584124654e-324]) -> fmi2OK",
        "fmi2ExitInitializationMode(c) -> fmi2OK",
        "fmi2GetReal(c, <all 5 Real variables>, 5, values) -> fmi2OK",
    ], inf

    # The other planted defects: a crash, fmi2Fatal, a hang only the outer timeout ends.
    crash = fail_block(out, "FAIL Fake extremes u=-1.7976931348623157e+308: CRASH: signal 11")
    assert "fmi2DoStep(c, 0, 0.0001, 1) -> (crashed: signal 11" in crash, crash
    fatal = fail_block(out, "FAIL Fake extremes p.tiny=-1e+300: fmi2ExitInitializationMode(c) returned "
                            "fmi2Fatal")
    assert "fmi2ExitInitializationMode(c) -> fmi2Fatal" in fatal
    killed = fail_block(out, "FAIL Fake extremes p.hang=-1e+300: HANG: the case did not finish within 4 s")
    assert "fmi2ExitInitializationMode(c) -> (no return: the case was killed)" in killed, killed

    fails = [l for l in out.splitlines() if l.startswith("FAIL ")]
    assert len(fails) == 5, "\n".join(fails)
    cases, calls, failures, kinds = total_line(out, "Fake")
    assert failures == 5 and "hang 2, crash 1, fatal 1, invalid-status 0, non-finite 1," in kinds, kinds
    # p.hang, p.tiny, u: 12 extreme values each; the odd parameter 12 + min, max and beyond each;
    # the derivatives of orders 1 and 2 of the input u at the 12 Real extremes.
    assert cases == 12 * 3 + 16 + 2 * 12, cases


def test_campaign_subsamples_deterministically_and_keeps_the_dangerous_values(campaign, fake_fmu):
    def run(*extra):
        r = subprocess.run([str(campaign), str(fake_fmu), "--category", "extremes", "--watchdog", "2",
                            "--timeout", "4", "--jobs", "2", "--trace", *extra],
                           capture_output=True, text=True, timeout=300)
        return re.findall(r"^(?:pass|FAIL) Fake extremes (.+?)(?::|$)", r.stdout, re.M), r.stdout

    a, out = run("--cases", "20", "--seed", "7")
    b, _ = run("--cases", "20", "--seed", "7")
    assert sorted(a) == sorted(b), out[-3000:]
    # The bound is on the variables' values; the input derivatives (24 cases) always run.
    values = [n for n in a if not n.startswith("der(")]
    assert len(values) == 20 and len(a) == 20 + 24, a
    for name in ["p.hang", "p.tiny", "u"]:
        for v in ["1e+300", "1.7976931348623157e+308", "5e-324", "NaN"]:
            assert f"{name}={v}" in a, (name, v, a)


# ----------------------------------------------------------------------------------------------
# The Model Exchange oracle, on a fake ME FMU (one state x' = -p x, one event indicator x - 0.5)
# with planted defects; otherwise it keeps the ME state machine and logs every refusal.

FAKE_ME_C = r"""
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Status;
enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal };
typedef struct {
    void (*logger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *a, *f, *s, *env;
} Callbacks;
typedef struct {
    fmi2Boolean needed, term, nominals, values, defined;
    fmi2Real next;
} EventInfo;
#define EXPORT __attribute__((visibility("default")))
enum { INST, INIT, EVENT, CT, TERM, ERR };
typedef struct { const Callbacks *cb; int st; double p, x, t; } I;

static fmi2Status err(I *i, const char *msg) {
    if (i->cb->logger) i->cb->logger(i->cb->env, "fake", fmi2Error, "logStatusError", "%s", msg);
    i->st = ERR;
    return fmi2Error;
}
/* The state is one of the mask's (bit per state), else fmi2Error with a message. */
#define REQ(mask, what) do { if (!i) return fmi2Error; if (!((mask) >> i->st & 1)) return err(i, what " in the wrong state"); } while (0)
#define ALL 63
#define RUN ((1 << EVENT) | (1 << CT))
#define READ (ALL & ~(1 << INST))

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT fmi2Component fmi2Instantiate(fmi2String name, int type, fmi2String guid, fmi2String res,
                                     const Callbacks *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log; (void)type;
    if (!name || !*name || !guid || strcmp(guid, "{fake-me-0001}") || !cb) return NULL;
    I *i = calloc(1, sizeof *i);
    i->cb = cb, i->p = 1, i->x = 1;
    return i;
}
EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String *k) {
    (void)on; (void)k; (void)n; return c ? fmi2OK : fmi2Error; }
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0, fmi2Boolean d, fmi2Real e) {
    I *i = c; (void)a; (void)b; (void)d; (void)e;
    REQ(1 << INST, "fmi2SetupExperiment");
    if (!isfinite(t0)) return err(i, "startTime not finite");
    i->t = t0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { I *i = c; REQ(1 << INST, "enter"); i->st = INIT; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { I *i = c; REQ(1 << INIT, "exit"); i->st = EVENT; return fmi2OK; }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { I *i = c; REQ(RUN, "fmi2Terminate"); i->st = TERM; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { I *i = c; if (!i) return fmi2Error; i->st = INST, i->p = 1, i->x = 1, i->t = 0; return fmi2OK; }
EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    I *i = c;
    REQ(READ, "fmi2GetReal");
    if (n && (!vr || !v)) return err(i, "NULL array");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] > 2) return err(i, "bad value reference");
        v[k] = vr[k] == 0 ? i->p : vr[k] == 1 ? i->x : -i->p * i->x;
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const fmi2Real *v) {
    I *i = c;
    REQ((1 << INST) | (1 << INIT), "fmi2SetReal");
    if (n && (!vr || !v)) return err(i, "NULL array");
    for (size_t k = 0; k < n; k++) {
        if (vr[k] > 1 || !isfinite(v[k])) return err(i, "bad value reference or value");
        if (vr[k] == 0) i->p = v[k]; else i->x = v[k];
    }
    return fmi2OK;
}
#define NOPE(name, ...) EXPORT fmi2Status name(fmi2Component c, __VA_ARGS__) { I *i = c; if (!i) return fmi2Error; return err(i, #name " is not supported"); }
#define NOPE0(name) EXPORT fmi2Status name(fmi2Component c) { I *i = c; if (!i) return fmi2Error; return err(i, #name " is not supported"); }
NOPE(fmi2GetInteger, const fmi2ValueReference *a, size_t b, int *d)
NOPE(fmi2GetBoolean, const fmi2ValueReference *a, size_t b, int *d)
NOPE(fmi2GetString, const fmi2ValueReference *a, size_t b, fmi2String *d)
NOPE(fmi2SetInteger, const fmi2ValueReference *a, size_t b, const int *d)
NOPE(fmi2SetBoolean, const fmi2ValueReference *a, size_t b, const int *d)
NOPE(fmi2SetString, const fmi2ValueReference *a, size_t b, const fmi2String *d)
NOPE(fmi2GetFMUstate, void **s)
NOPE(fmi2SetFMUstate, void *s)
NOPE(fmi2FreeFMUstate, void **s)
NOPE(fmi2SerializedFMUstateSize, void *s, size_t *n)
NOPE(fmi2SerializeFMUstate, void *s, char *b, size_t n)
NOPE(fmi2DeSerializeFMUstate, const char *b, size_t n, void **s)
NOPE(fmi2GetDirectionalDerivative, const fmi2ValueReference *a, size_t b, const fmi2ValueReference *d,
     size_t e, const fmi2Real *f, fmi2Real *g)
NOPE(fmi2SetRealInputDerivatives, const fmi2ValueReference *a, size_t b, const int *d, const fmi2Real *e)
NOPE(fmi2GetRealOutputDerivatives, const fmi2ValueReference *a, size_t b, const int *d, fmi2Real *e)
NOPE(fmi2DoStep, fmi2Real t, fmi2Real h, fmi2Boolean no)
NOPE0(fmi2CancelStep)
NOPE(fmi2GetStatus, int k, int *v)
NOPE(fmi2GetRealStatus, int k, fmi2Real *v)
NOPE(fmi2GetIntegerStatus, int k, int *v)
NOPE(fmi2GetBooleanStatus, int k, int *v)
NOPE(fmi2GetStringStatus, int k, fmi2String *v)

EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { I *i = c; REQ(RUN, "fmi2EnterEventMode"); i->st = EVENT; return fmi2OK; }
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, EventInfo *e) {
    I *i = c;
    REQ(1 << EVENT, "fmi2NewDiscreteStates");
    memset(e, 0, sizeof *e);                               /* planted: NULL eventInfo crashes */
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    I *i = c;
    REQ((1 << EVENT) | (1 << INST), "fmi2EnterContinuousTimeMode"); /* planted: from instantiated */
    i->st = CT;
    return fmi2OK;
}
EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no, fmi2Boolean *a, fmi2Boolean *b) {
    I *i = c; (void)no;
    REQ(1 << CT, "fmi2CompletedIntegratorStep");
    if (!a || !b) return err(i, "NULL flags");
    *a = *b = 0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
    I *i = c;
    REQ(RUN, "fmi2SetTime");
    if (isnan(t)) sleep(30);                               /* planted: a hang */
    if (!isfinite(t)) return err(i, "time not finite");
    i->t = t;
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real *x, size_t n) {
    I *i = c;
    REQ(1 << CT, "fmi2SetContinuousStates");
    if (n != 1 || !x) return err(i, "nx must be 1");
    if (!isfinite(x[0])) return err(i, "state not finite");
    i->x = x[0];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real *dx, size_t n) {
    I *i = c;
    REQ(READ, "fmi2GetDerivatives");
    if (n != 1 || !dx) return err(i, "nx must be 1");
    dx[0] = i->x == 1e300 ? NAN : -i->p * i->x;            /* planted: NaN with fmi2OK */
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real *z, size_t n) {
    I *i = c;
    REQ(READ, "fmi2GetEventIndicators");
    if (n == 2) { i->st = ERR; return fmi2Error; }          /* planted: refused without a message */
    if (n != 1 || !z) return err(i, "ni must be 1");
    z[0] = i->x - 0.5;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real *x, size_t n) {
    I *i = c;
    REQ(READ, "fmi2GetContinuousStates");
    if (n != 1 || !x) return err(i, "nx must be 1");
    x[0] = i->x;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real *x, size_t n) {
    I *i = c;
    REQ(ALL, "fmi2GetNominalsOfContinuousStates");
    if (n != 1 || !x) return err(i, "nx must be 1");
    x[0] = 1;
    return fmi2OK;
}
"""

FAKE_ME_XML = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FakeME" guid="{fake-me-0001}" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="FakeME" canGetAndSetFMUstate="false" canSerializeFMUstate="false"
                 providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FakeME"/>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="local" variability="continuous" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous">
      <Real derivative="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure><Derivatives><Unknown index="3"/></Derivatives></ModelStructure>
</fmiModelDescription>
"""


@pytest.fixture(scope="module")
def fake_me_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("fake_me_fmu")
    (d / "modelDescription.xml").write_text(FAKE_ME_XML)
    (d / "resources").mkdir()
    lib = d / "binaries" / "linux64"
    lib.mkdir(parents=True)
    src = d / "fake_me.c"
    src.write_text(FAKE_ME_C)
    subprocess.run(["gcc", "-O1", "-Wall", "-Werror", "-Wno-unused-parameter", "-shared", "-fPIC",
                    "-fvisibility=hidden", "-o", str(lib / "FakeME.so"), str(src)], check=True)
    return d


def test_campaign_detects_model_exchange_defects(campaign, fake_me_fmu):
    """The planted defects of the fake ME FMU, each found exactly once per state it shows in,
    and nothing else: a NaN derivative returned with fmi2OK at the state 1e300, a hang in
    fmi2SetTime(NaN), a crash in fmi2NewDiscreteStates(NULL), fmi2EnterContinuousTimeMode
    accepted in instantiated, and fmi2GetEventIndicators refusing ni = 2 without a message."""
    fails = []
    for cat in ["me-states", "me-values", "me-pointers"]:
        r = subprocess.run([str(campaign), str(fake_me_fmu), "--category", cat, "--watchdog", "2",
                            "--timeout", "4", "--jobs", "2"], capture_output=True, text=True, timeout=300)
        assert r.returncode == 1, r.stdout[-3000:] + r.stderr[-2000:]
        fails += [l for l in r.stdout.splitlines() if l.startswith("FAIL ")]
        if cat == "me-values":
            nan = fail_block(r.stdout, "FAIL FakeME me-values fmi2SetContinuousStates x=1e+300: fmi2GetDerivatives")
            assert "fmi2SetContinuousStates(c, [1.0000000000000001e+300], 1) -> fmi2OK" in nan, nan
    heads = sorted(f.split(":")[0] for f in fails)
    assert heads == sorted([
        "FAIL FakeME me-states fmi2EnterContinuousTimeMode in instantiated",
        "FAIL FakeME me-values fmi2SetContinuousStates x=1e+300",
        "FAIL FakeME me-values fmi2SetTime(NaN) in eventMode",
        "FAIL FakeME me-values fmi2SetTime(NaN) in continuousTimeMode",
        "FAIL FakeME me-pointers fmi2NewDiscreteStates with NULL eventInfo in eventMode",
        "FAIL FakeME me-pointers fmi2GetEventIndicators n one more than the model's, the array of the model's size in eventMode",
        "FAIL FakeME me-pointers fmi2GetEventIndicators n one more than the model's, the array of the model's size in continuousTimeMode",
    ]), "\n".join(fails)
    text = "\n".join(fails)
    assert "returned fmi2OK, expected fmi2Error" in text
    assert "returned fmi2OK with the derivative[0] (x) = nan" in text
    assert "HANG: fmi2SetTime(c, nan) did not return within 2 s" in text
    assert "CRASH: signal 11" in text
    assert "fmi2GetEventIndicators(c, z, 2) returned fmi2Error without a log message" in text
