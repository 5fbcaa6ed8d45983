"""The FMU a sweep `Case` runs on: what to set and what to read, per model.

A target maps a case (its dimensionless parameters `Case.nd`, and the target's own data) to
the FMU's start values, and says which outputs are the observed mesh (deflection `x`, rate
`xdot`, contact state, contact onsets), which tunable parameters carry the excitation
frequency (tuned at a Poincaré section by continuation), the excitation period and the
scales of the dimensionless form (half gap `b`, natural frequency `omega0`):

    u = x/b,   u' = x'/(b omega0),   T = 2 pi/(omega omega0).

`GearStageTarget` is the spur gear pair of `nondim` (the mapping of Margielewicz et al. 2017,
unchanged); `planetary.PlanetaryTarget` a branch of a planetary set on PlanetaryStage.fmu.
Targets are frozen dataclasses: hashable and picklable, they travel with the case to Dask
workers.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Dict, Tuple

from . import nondim

if TYPE_CHECKING:
    from .sweep import Case


@dataclass(frozen=True)
class GearStageTarget:
    """GearStage.fmu in the dimensionless form of `nondim` (the case's `gear`, `stiffness`,
    `u0`, `udot0` and `rtol`)."""

    fmu_name: ClassVar[str] = "GearStage.fmu"
    model: ClassVar[str] = "GearStage"
    x: ClassVar[str] = "mesh.x"
    xdot: ClassVar[str] = "mesh.xdot"
    contact: ClassVar[str] = "mesh.contact"
    impacts: ClassVar[str] = "mesh.impacts"
    #: Variables every analysis reads or sets: a FMU without them is not this model.
    required: ClassVar[Tuple[str, ...]] = ("mesh.x", "mesh.xdot", "mesh.contact", "mesh.impacts", "w_ref",
                                           "delta_start")
    #: FMU variables the analysis sets per point and run (--set refuses them), with the reason.
    controlled: ClassVar[Dict[str, str]] = {
        "w_ref": "the excitation frequency: use --omega / --omega-at",
        "delta_start": "the initial condition of every run (the Lyapunov estimate restarts from it)",
        "ddelta_start": "the initial condition of every run (the Lyapunov estimate restarts from it)",
    }
    #: The state at a Poincaré section is (u, u'): the Lyapunov restart through delta_start is valid.
    lyapunov: ClassVar[bool] = True

    def start_values(self, case: "Case") -> Dict[str, Any]:
        """`nondim.to_fmu` of the case."""
        return nondim.to_fmu(case.nd, case.gear, case.u0, case.udot0, case.rtol, stiffness=case.stiffness)

    def period(self, case: "Case") -> float:
        """Mesh period [s]: 2 pi/(omega omega_0)."""
        return nondim.period(case.nd, case.gear)

    def b(self, case: "Case") -> float:
        """Half gap [m]."""
        return case.gear.b

    def omega0(self, case: "Case") -> float:
        """sqrt(k_mean/m_red) [rad/s]."""
        return case.gear.omega0

    def tune(self, case: "Case") -> Tuple[Tuple[str, float], ...]:
        """The tunable parameters and values that put a running instance on `case.nd.omega`."""
        return (("w_ref", nondim.w_ref(case.nd, case.gear)),)

    def describe(self, case: "Case") -> str:
        """Plot-title text of the target's own data (none: the gear is in `case.nd`)."""
        return ""
