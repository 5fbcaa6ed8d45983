"""gearfmu analysis package: nonlinear gear dynamics on the packaged FMUs of dist/.

Modules:
* `nondim`   the seed 003 dimensionless form and its exact mapping to GearStage parameters;
* `fmu`      a thin fmpy FMU2Slave driver (instantiate once, fmi2Reset between runs);
* `sweep`    Poincaré samples, statistics and mesh-region fractions over a parameter grid,
             independent runs or up/down continuation carrying the FMU state;
* `lyapunov` the largest Lyapunov exponent by two nearby trajectories;
* `spectrum` amplitude spectra with mesh harmonics and the natural frequency;
* `executor` serial or Dask execution of sweeps;
* `plots`    matplotlib figures; `cli` the `scripts/analyze` command line.
"""
from .nondim import Gear, Dimensionless, to_fmu, from_fmu, linear_response  # noqa: F401
