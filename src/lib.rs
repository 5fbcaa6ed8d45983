//! gearfmu: gear-stage torsional dynamics as FMI 2.0 Co-Simulation FMUs.
//!
//! Layers, each knowing only the ones below it:
//! 1. [`physics`]: mesh stiffness, backlash, transmission error, mesh force (no FMI).
//! 2. [`integrator`]: adaptive Dormand–Prince 5(4) with dense output and event location.
//! 3. [`models`]: one file per FMU (states, derivatives, events, variable table).
//! 4. [`fmi2`]: the FMI 2.0 Co-Simulation layer, written once for all models.
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod integrator;
pub mod models;
pub mod physics;
