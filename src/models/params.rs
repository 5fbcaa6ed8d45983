//! Parameter validation shared by the models: each check reads `values[vr]` and names the
//! variable (from the model's table) in the error.
use super::{ModelError, Variable};

/// `values[v]`.
pub fn param(values: &[f64], v: u32) -> f64 {
    values[v as usize]
}

/// `values[v]`, finite and > 0.
pub fn positive(table: &[Variable], values: &[f64], v: u32) -> Result<f64, ModelError> {
    let x = param(values, v);
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(ModelError::var(
            table[v as usize].name,
            format!("must be finite and > 0, got {x}"),
        ))
    }
}

/// `values[v]`, finite and >= 0.
pub fn non_negative(table: &[Variable], values: &[f64], v: u32) -> Result<f64, ModelError> {
    let x = param(values, v);
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(ModelError::var(
            table[v as usize].name,
            format!("must be finite and >= 0, got {x}"),
        ))
    }
}

/// `values[v]`, finite.
pub fn finite(table: &[Variable], values: &[f64], v: u32) -> Result<f64, ModelError> {
    let x = param(values, v);
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ModelError::var(
            table[v as usize].name,
            format!("must be finite, got {x}"),
        ))
    }
}

/// `values[v]` in `[lo, hi]`.
pub fn in_range(
    table: &[Variable],
    values: &[f64],
    v: u32,
    lo: f64,
    hi: f64,
) -> Result<f64, ModelError> {
    let x = finite(table, values, v)?;
    if (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(ModelError::var(
            table[v as usize].name,
            format!("must be in [{lo}, {hi}], got {x}"),
        ))
    }
}

/// Every input value finite (the inputs are the first rows of the table, in order).
pub fn finite_inputs(table: &[Variable], inputs: &[super::InputSignal]) -> Result<(), ModelError> {
    let names = table
        .iter()
        .filter(|v| v.causality == super::Causality::Input);
    for (u, v) in inputs.iter().zip(names) {
        if !u.value.is_finite() {
            return Err(ModelError::var(
                v.name,
                format!("input must be finite, got {}", u.value),
            ));
        }
    }
    Ok(())
}
