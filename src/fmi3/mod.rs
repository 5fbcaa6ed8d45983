//! FMI 3.0 layer (Co-Simulation and Model Exchange) over the same models and instance logic
//! as the FMI 2.0 layer: the FMI 3.0 variable table (arrays, enumerations, the independent
//! time, event indicators), the modelDescription and terminalsAndIcons writers.
pub mod model_description;
pub mod terminals;
pub mod variables;
