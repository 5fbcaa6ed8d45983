"""GearStage against an independent scipy integration of the same equations (DOP853 at
rtol 1e-12): the seed 003 gear at rated load, angle-driven Fourier stiffness and TE."""
import numpy as np
from conftest import GEARSTAGE, read_scenario, rel_max_err, simulate
from reference import fmu_defaults, seed003_rated


def test_seed003_rated_matches_scipy(gearstage):
    stop, step, sv = read_scenario("seed003_rated")
    stop = 0.03
    sv = dict(sv, rtol=1e-10)
    r = simulate(gearstage, stop, step, sv, ["flange_a.phi", "flange_a.w", "mesh.delta", "mesh.force"])
    ode = seed003_rated(sv, fmu_defaults(GEARSTAGE))
    ref = ode.solve(ode.equilibrium_start(sv["w_a_start"]), r["time"])
    assert ref.success
    F_ref = np.array([ode.force(*ref.y[:, i]) for i in range(ref.y.shape[1])])
    errs = {
        "phi": rel_max_err(r["flange_a.phi"], ref.y[0]),
        "w": rel_max_err(r["flange_a.w"], ref.y[1]),
        "delta - b": rel_max_err(r["mesh.delta"] - 1e-4, ref.y[2] - 1e-4),
        "force": rel_max_err(r["mesh.force"], F_ref),
    }
    print(errs)
    assert max(errs.values()) < 1e-7
    assert np.ptp(F_ref) > 50  # the TE and stiffness variation really excite the mesh
