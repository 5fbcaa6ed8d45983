"""The analysis package on PlanetaryStage.fmu: the double-planet branch of the combined-damping
case (`--case seed004-planetary`, `gearfmu.planetary`).

The reference is written here from first principles: the four rotations of the held-carrier
branch (sun, planet 1, planet 2, ring) on their lines of action, masses J/r_b^2 with the base
radii from tooth numbers and module, the three mesh springs and dampers of the start values.
"""
import math
import os
import pathlib

import numpy as np
import pytest

from conftest import ROOT

#: dist/PlanetaryStage.fmu, or the FMU named by $GEARFMU_PLANETARY_FMU.
PLANETARY = pathlib.Path(os.environ.get("GEARFMU_PLANETARY_FMU", "") or ROOT / "dist" / "PlanetaryStage.fmu")


@pytest.fixture(scope="module")
def fmu():
    if not PLANETARY.exists():
        pytest.skip("dist/PlanetaryStage.fmu not built (scripts/build-fmus)")
    return str(PLANETARY)


def _chain(p):
    """(M, B, K, C) of the branch from FMU start values `p`: coordinates s_j = r_bj q_j,
    mesh deflections B s = (sun, planet-planet, ring)."""
    rb = {k: p["module"] * p[z] * math.cos(p["pressureAngle"]) / 2 for k, z in
          (("s", "z_s"), ("1", "z_p"), ("2", "z_p2"), ("r", "z_r"))}
    M = np.diag([p["J_s"] / rb["s"] ** 2, p["J_p"] / rb["1"] ** 2, p["J_p2"] / rb["2"] ** 2, p["J_r"] / rb["r"] ** 2])
    B = np.array([[1.0, 1.0, 0.0, 0.0], [0.0, -1.0, -1.0, 0.0], [0.0, 0.0, 1.0, -1.0]])
    K = np.diag([p[f"{m}.mesh.k_mean"] for m in ("sunMesh", "planetMesh", "ringMesh")])
    C = np.diag([p[f"{m}.mesh.d"] + p.get(f"{m}.mesh.k1", 0.0)
                 for m in ("sunMesh", "planetMesh", "ringMesh")])
    return M, B, K, C


def test_branch_linear_resonance_is_the_chain_s_forced_response(fmu):
    """The branch made linear (constant sun-mesh stiffness C_s, linear damping D = 0.062, load
    f_sr = 3 so the teeth never separate) and excited by a sun-mesh TE e = f_e b cos(nu Omega_s t):
    the amplitude and phase of the sun-mesh x = delta - e over nu in 0.8..1.2 equal the forced
    response of the 4-mass chain to 1e-7 of the amplitude, and the FMU's lowest elastic natural
    frequency equals the chain's sun-mesh mode (at 0.9996 Omega_s: the 1000x stiffer planet and
    ring meshes) to 1e-9."""
    from gearfmu import nondim
    from gearfmu.fmu import Slave
    from gearfmu.planetary import PlanetaryTarget
    from gearfmu.sweep import Case, Settings, sample

    tg = PlanetaryTarget(damping="linear")
    f_e = 0.1
    base = Case(nondim.Dimensionless(h=0.062, alpha=0.0, f_sr=3.0, f_e=0.0, omega=1.0), rtol=1e-11, target=tg)
    b, om = base.b, base.omega0
    te = {"sunMesh.mesh.stiffnessModel": 1, "sunMesh.te.amplitude[1]": f_e * b,
          "sunMesh.te.order[1]": float(tg.z_s), "sunMesh.te.phase[1]": 0.5 * math.pi}
    base = base.with_overrides(te)
    p = base.start_values()
    M, B, K, C = _chain(p)
    # The chain's modes: one rigid motion (carrier held, sun and ring free), then the sun-mesh mode.
    lam = np.sort(np.linalg.eigvals(np.linalg.solve(M, B.T @ K @ B)).real)
    w_mesh = math.sqrt(lam[1])
    assert abs(lam[0]) < 1e-6 * lam[1]
    assert w_mesh / om == pytest.approx(0.99959, abs=2e-5)

    s = Slave(fmu)
    try:
        s.start(p)
        nf = s.get(s.vr(["natural_frequency[1]", "natural_frequency[2]"]))
        assert abs(nf[0]) < 1e-6
        assert 2 * math.pi * nf[1] == pytest.approx(w_mesh, rel=1e-9)
        worst = 0.0
        for nu in (0.8, 0.95, 0.9996, 1.05, 1.2):
            case = base.with_param("omega", nu)
            w = nu * om
            # The chain's steady state: (-w^2 M + i w B'CB + B'KB) S = B'(K + i w C) E, E = (A, 0, 0).
            E = np.array([f_e * b, 0.0, 0.0])
            S = np.linalg.solve(-w * w * M + 1j * w * B.T @ C @ B + B.T @ K @ B, B.T @ (K + 1j * w * C) @ E)
            X = (B @ S)[0] - E[0]  # complex amplitude of x = delta - e, e = Re(E e^{i w t})
            transient = int(math.ceil(330.0 * nu / (2 * math.pi)))  # exp(-0.062 tau) < 2e-9
            s.start(case.start_values())
            m = 16
            pt, (u, _) = sample(s, case, Settings(transient=transient, samples=1, per_period=m))
            assert u.min() > 1.0  # never separates: linear
            tau = 2 * math.pi * np.arange(1, m + 1) / m
            c = 2.0 / m * np.sum(u * np.exp(-1j * tau))  # first harmonic of u = x/b
            err = abs(c - X / b) / abs(X / b)
            worst = max(worst, err)
            print(f"nu={nu}: |x|/b FMU {abs(c):.8f}, chain {abs(X) / b:.8f}, rel. difference {err:.1e}")
        assert worst < 1e-7, worst
    finally:
        s.close()
