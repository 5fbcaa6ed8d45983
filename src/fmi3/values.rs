//! FMI 3.0 get and set over the FMI 3.0 variable table: each value reference names a scalar
//! or an array, whose elements are the instance's (FMI 2.0-numbered) variables, so the
//! values array holds `nValues` = the sum of the element counts. The elements of one variable
//! are handed to the shared instance logic together; the independent `time` and the event
//! indicators, which FMI 2.0 has no variables for, are read here.
use super::variables::{Source, Table, Type3, Var3};
use crate::fmu::carray::{In, Out};
use crate::fmu::instance::{CallResult, FmuInstance, Interface};

/// The variables `vrs` one by one, each with the offset of its first element in the values
/// array, after checking its type; then that the values array has exactly their elements.
fn each_var(
    table: &Table,
    vrs: In<u32>,
    n_values: usize,
    types: &[Type3],
    api: &str,
    mut f: impl FnMut(&Var3, usize) -> CallResult,
) -> CallResult {
    let mut offset = 0usize;
    for i in 0..vrs.len() {
        let r = vrs.get(i);
        let v = table
            .get(r)
            .ok_or_else(|| format!("{api}: unknown value reference {r}"))?;
        if !types.contains(&v.ty) {
            return Err(format!(
                "{api}: variable '{}' (vr {r}) is of type {:?}",
                v.name, v.ty
            ));
        }
        let n = v.elements.len();
        if offset + n > n_values {
            return Err(format!("{api}: nValues = {n_values} is less than the elements of the value references given (at '{}')", v.name));
        }
        f(v, offset)?;
        offset += n;
    }
    if offset != n_values {
        return Err(format!(
            "{api}: nValues = {n_values}, but the value references given have {offset} elements"
        ));
    }
    Ok(())
}

/// Reads Float64 variables.
pub fn get_float64(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    mut out: Out<f64>,
    api: &str,
) -> CallResult {
    let n_values = out.len();
    each_var(table, vrs, n_values, &[Type3::Float64], api, |v, at| {
        let mut buf = vec![0.0; v.elements.len()];
        match v.source {
            Source::Time => buf[0] = inst.time(),
            Source::Indicator => buf[0] = indicator(inst, table, v, api)?,
            _ => inst.get_real(In::from_slice(&v.elements), Out::from_slice(&mut buf))?,
        }
        for (k, x) in buf.into_iter().enumerate() {
            out.set(at + k, x);
        }
        Ok(())
    })
}

/// The value of event indicator variable `v` (Model Exchange instances only: in
/// Co-Simulation the master has no use for them and the model keeps none).
fn indicator(
    inst: &mut dyn FmuInstance,
    table: &Table,
    v: &Var3,
    api: &str,
) -> Result<f64, String> {
    if inst.interface() != Interface::ModelExchange {
        return Err(format!(
            "{api}: '{}' is an event indicator: it is read in Model Exchange",
            v.name
        ));
    }
    let first = table
        .vars()
        .iter()
        .find(|w| w.source == Source::Indicator)
        .map(|w| w.elements[0])
        .unwrap_or(v.elements[0]);
    let n = table
        .vars()
        .iter()
        .filter(|w| w.source == Source::Indicator)
        .count();
    let mut z = vec![0.0; n];
    if let Some(msg) = inst.get_event_indicators(Out::from_slice(&mut z))? {
        return Err(format!("{api}: '{}': {msg}", v.name));
    }
    Ok(z[(v.elements[0] - first) as usize])
}

/// Reads Int32 variables, or Enumerations as Int64 (`wide`).
pub fn get_integers<T: Copy + From<i32>>(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    mut out: Out<T>,
    ty: Type3,
    api: &str,
) -> CallResult {
    let n_values = out.len();
    each_var(table, vrs, n_values, &[ty], api, |v, at| {
        let mut buf = vec![0i32; v.elements.len()];
        inst.get_integer(In::from_slice(&v.elements), Out::from_slice(&mut buf))?;
        for (k, x) in buf.into_iter().enumerate() {
            out.set(at + k, T::from(x));
        }
        Ok(())
    })
}

/// Reads Boolean variables.
pub fn get_boolean(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    mut out: Out<bool>,
    api: &str,
) -> CallResult {
    let n_values = out.len();
    each_var(table, vrs, n_values, &[Type3::Boolean], api, |v, at| {
        let mut buf = vec![0i32; v.elements.len()];
        inst.get_boolean(In::from_slice(&v.elements), Out::from_slice(&mut buf))?;
        for (k, x) in buf.into_iter().enumerate() {
            out.set(at + k, x != 0);
        }
        Ok(())
    })
}

/// Reads String variables (each valid until the next set of it, reset or state restore).
pub fn get_string(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    mut out: Out<*const std::os::raw::c_char>,
    api: &str,
) -> CallResult {
    let n_values = out.len();
    each_var(table, vrs, n_values, &[Type3::String], api, |v, at| {
        let mut buf = vec![std::ptr::null(); v.elements.len()];
        inst.get_string(In::from_slice(&v.elements), Out::from_slice(&mut buf))?;
        for (k, x) in buf.into_iter().enumerate() {
            out.set(at + k, x);
        }
        Ok(())
    })
}

/// Refuses to set what FMI 3.0 has but FMI 2.0 had no variable for.
fn settable(v: &Var3, api: &str) -> CallResult {
    match v.source {
        Source::Time => Err(format!(
            "{api}: '{}' is the independent variable: the time is set by the master's calls (fmi3DoStep, fmi3SetTime)",
            v.name
        )),
        Source::Indicator => Err(format!(
            "{api}: '{}' is an event indicator (causality local) and cannot be set",
            v.name
        )),
        _ => Ok(()),
    }
}

/// The FMI 3.0 index of element `k` (row-major) of array `v`: `[2]`, `[2,3]` (1-based).
fn index(v: &Var3, k: usize) -> String {
    let mut rest = k;
    let mut idx = vec![0; v.dims.len()];
    for (d, n) in v.dims.iter().enumerate().rev() {
        idx[d] = rest % n + 1;
        rest /= n;
    }
    let parts: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!("[{}]", parts.join(","))
}

/// Sets the elements of `v` one by one with `set(core vr, element)`, so that a refusal of
/// an array element names it the FMI 3.0 way too (the shared logic names the FMI 2.0
/// scalar, `stage[2].J_a`; FMI 3.0 reads element `[2]` of `stage.J_a`).
fn set_elements(v: &Var3, mut set: impl FnMut(u32, usize) -> CallResult) -> CallResult {
    for (k, &r) in v.elements.iter().enumerate() {
        set(r, k).map_err(|e| {
            if v.dims.is_empty() {
                e
            } else {
                format!(
                    "{e} (element {} of the FMI 3.0 array '{}')",
                    index(v, k),
                    v.name
                )
            }
        })?;
    }
    Ok(())
}

/// Sets Float64 variables.
pub fn set_float64(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    values: In<f64>,
    api: &str,
) -> CallResult {
    each_var(table, vrs, values.len(), &[Type3::Float64], api, |v, at| {
        settable(v, api)?;
        set_elements(v, |r, k| {
            inst.set_real(In::from_slice(&[r]), In::from_slice(&[values.get(at + k)]))
        })
    })
}

/// Sets Int32 variables, or Enumerations from Int64 values.
pub fn set_integers<T: Copy + TryInto<i32> + std::fmt::Display>(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    values: In<T>,
    ty: Type3,
    api: &str,
) -> CallResult {
    each_var(table, vrs, values.len(), &[ty], api, |v, at| {
        let buf = (0..v.elements.len())
            .map(|k| {
                let x = values.get(at + k);
                x.try_into()
                    .map_err(|_| format!("{api}: '{}' = {x} is not one of its values", v.name))
            })
            .collect::<Result<Vec<i32>, String>>()?;
        inst.set_integer(In::from_slice(&v.elements), In::from_slice(&buf))
    })
}

/// Sets Boolean variables.
pub fn set_boolean(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    values: In<bool>,
    api: &str,
) -> CallResult {
    each_var(table, vrs, values.len(), &[Type3::Boolean], api, |v, at| {
        set_elements(v, |r, k| {
            let x = values.get(at + k) as i32;
            inst.set_boolean(In::from_slice(&[r]), In::from_slice(&[x]))
        })
    })
}

/// Sets String variables to `value(i)` (`None`: a NULL string, refused).
pub fn set_string(
    inst: &mut dyn FmuInstance,
    table: &Table,
    vrs: In<u32>,
    n_values: usize,
    value: &dyn Fn(usize) -> Option<String>,
    api: &str,
) -> CallResult {
    each_var(table, vrs, n_values, &[Type3::String], api, |v, at| {
        set_elements(v, |r, k| {
            inst.set_string(In::from_slice(&[r]), &|_| value(at + k))
        })
    })
}

/// The core value references of the FMI 3.0 variables `vrs`, all elements in order.
pub fn elements(table: &Table, vrs: In<u32>, api: &str) -> Result<Vec<u32>, String> {
    let mut out = Vec::new();
    for i in 0..vrs.len() {
        let r = vrs.get(i);
        let v = table
            .get(r)
            .ok_or_else(|| format!("{api}: unknown value reference {r}"))?;
        if v.ty != Type3::Float64 || matches!(v.source, Source::Time | Source::Indicator) {
            return Err(format!(
                "{api}: '{}' is not a Float64 variable of the model (states, derivatives, inputs, outputs)",
                v.name
            ));
        }
        out.extend_from_slice(&v.elements);
    }
    Ok(out)
}

/// A get or set of a type the FMU has no variables of (Float32, the other integer widths,
/// Binary, Clock): an empty call is fine, any value reference is refused by name.
pub fn none_of_type(table: &Table, vrs: In<u32>, n_values: usize, api: &str) -> CallResult {
    each_var(table, vrs, n_values, &[], api, |_, _| Ok(()))
}
