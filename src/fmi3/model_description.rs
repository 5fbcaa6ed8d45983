//! The FMI 3.0 variable table of a model (written by the FMI 3.0 description work).
