"""Time-varying backlash through the FMU (issue 8, item 4): reproducible by seed, different
for another seed, the FMU state restores the generator, statistics of the random part, wear
per mesh cycle."""
import math

import numpy as np
import pytest
from conftest import RB_A, RB_B, W_RATED, Harness, simulate

B1, B2 = 100.0, 1e5
SIGMA = 2e-5  # standard deviation of e_r
NOISE = {
    "backlash.b1": B1,
    "backlash.b2": B2,
    "backlash.intensity": 2 * B1 * B2 * SIGMA**2,
    "te.amplitude[1]": 5e-5,
    "w_a_start": W_RATED,
    "flange_a.tau": 4.0,
    "flange_b.tau": -4.0 * RB_B / RB_A,
}
OUT = ["mesh.delta", "mesh.force", "backlash.current", "backlash.random", "mesh.impacts"]


def run(fmu, seed, stop=0.03, step=1e-4):
    return simulate(fmu, stop, step, dict(NOISE, **{"backlash.seed": seed}), OUT)


def test_same_seed_same_result_other_seed_other_result(gearstage):
    a, b, c = run(gearstage, 11), run(gearstage, 11), run(gearstage, 12)
    for name in OUT:
        assert np.array_equal(a[name], b[name]), name
    assert np.all(a["backlash.random"][1:] != c["backlash.random"][1:])
    assert not np.array_equal(a["mesh.delta"], c["mesh.delta"])
    assert np.allclose(a["backlash.current"], 2e-4 + a["backlash.random"], rtol=0, atol=1e-18)
    print(f"e_r std over 30 ms: {np.std(a['backlash.random']):.2e} m (sigma {SIGMA:.0e}), impacts {a['mesh.impacts'][-1]}")


def test_fmu_state_restores_the_generator(gearstage):
    hx = Harness(gearstage)
    OUT = ["mesh.delta", "mesh.force", "backlash.current", "backlash.random"]
    params = dict(NOISE, **{"backlash.seed": 5})
    s = hx.start(params)
    hx.run(s, 0.0, 100, 1e-4, OUT)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    first, _ = hx.run(s, 0.01, 200, 1e-4, OUT)
    s.setFMUstate(state)
    again, _ = hx.run(s, 0.01, 200, 1e-4, OUT)
    assert np.array_equal(first, again)
    # a serialized state into a fresh instance continues the same path
    s2 = hx.start(params, name="other")
    s2.setFMUstate(s2.deSerializeFMUstate(blob))
    third, _ = hx.run(s2, 0.01, 200, 1e-4, OUT)
    assert np.array_equal(first, third)
    # and differs from a fresh run of another seed at the same time
    s3 = hx.start(dict(params, **{"backlash.seed": 6}), name="seed6")
    other, _ = hx.run(s3, 0.0, 300, 1e-4, OUT)
    assert not np.array_equal(first[:, 3], other[100:, 3])
    for x in (s, s2, s3):
        x.terminate()
        x.freeInstance()


def test_random_part_variance_matches_theory(gearstage):
    # Teeth kept apart (no load, no TE): e_r alone, sampled every 1 ms over 60 s
    # (~6000 correlation times of 10 ms): batch means give the standard error.
    sv = {"backlash.b1": B1, "backlash.b2": B2, "backlash.intensity": 2 * B1 * B2 * SIGMA**2,
          "backlash.seed": 3, "te.amplitude[1]": 0.0, "mesh.stiffnessModel": 1, "maxStep": 1e-3}
    r = simulate(gearstage, 60.0, 1e-3, sv, ["backlash.random"])
    e = r["backlash.random"][1:]
    batches = e[: len(e) // 100 * 100].reshape(100, -1)
    v = np.mean(batches**2, axis=1)
    se = np.std(v, ddof=1) / math.sqrt(len(v))
    print(f"variance {np.mean(v):.4e} m2, theory {SIGMA**2:.4e} m2, standard error {se:.1e}")
    assert se < 0.05 * SIGMA**2
    assert abs(np.mean(v) - SIGMA**2) < 4 * se


def test_wear_opens_the_gap_per_mesh_cycle(gearstage):
    rate, w_ref = 1e-9, 100.0
    r = simulate(gearstage, 0.05, 1e-3, {"backlash.wearRate": rate, "excitation": 2, "w_ref": w_ref}, ["backlash.current"])
    cycles = 14 * w_ref * r["time"] / (2 * math.pi)
    assert np.allclose(r["backlash.current"], 2e-4 + rate * cycles, rtol=0, atol=1e-17)
