"""gearfmu: nonlinear gear dynamics on the packaged GearStage FMU.

The package drives GearStage.fmu (built by the gearfmu Rust project) through fmpy and turns
it into a tool for the nonlinear dynamics of a spur gear pair with backlash: bifurcation
diagrams with the largest Lyapunov exponent, Poincaré sections, spectra, up/down resonance
curves with jumps, and maps of the three mesh regions.

Modules:

* `nondim`   the dimensionless gear-pair equation of Margielewicz, Gąska and Wojnar (2017)
             and its exact mapping to GearStage parameters;
* `fmu`      a thin fmpy FMU2Slave driver (instantiate once, fmi2Reset between runs) and
             `find_fmu`, which locates GearStage.fmu (`--fmu`, `$GEARFMU_FMU`, dist/);
* `target`   what a case sets and reads per model (GearStage; `planetary`: a branch of a
             double-planet set on PlanetaryStage.fmu, the combined-damping study's branch);
* `params`   `name=value` assignments of FMU variables, typed by the modelDescription;
* `sweep`    Poincaré samples, statistics and mesh-region fractions over a parameter grid,
             independent runs or up/down continuation carrying the FMU state;
* `lyapunov` the largest Lyapunov exponent by two nearby trajectories;
* `spectrum` amplitude spectra with mesh harmonics and the natural frequency;
* `executor` serial or Dask execution of sweeps;
* `plots`    matplotlib figures; `cli` the `gearfmu` command line.
"""
__version__ = "0.1.0"

from .nondim import Gear, Dimensionless, to_fmu, from_fmu, linear_response  # noqa: E402,F401
