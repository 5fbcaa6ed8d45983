//! The exported FMI 2.0 status inquiries (`fmi2Get*Status`, Co-Simulation) and the
//! fmi2Discard helper the Model Exchange exports share, under [`guard`] like every export.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::exports::guard;
use super::types::*;
use crate::fmu::instance::{FmuInstance, Interface, Phase};
use crate::fmu::logger::Category;

fn status_query(inst: &mut dyn FmuInstance, api: &str) -> Result<(), String> {
    if inst.interface() == Interface::ModelExchange {
        return Err(format!(
            "{api} is a Co-Simulation function: this instance was instantiated for Model Exchange"
        ));
    }
    match inst.phase() {
        Phase::StepMode | Phase::Terminated | Phase::Error => Ok(()),
        p => Err(format!("{api} is not allowed in state {p:?}")),
    }
}

pub(super) fn discard(inst: &mut dyn FmuInstance, msg: &str) -> Result<fmi2Status, String> {
    inst.logger().log(fmi2Discard, Category::Warning, msg);
    Ok(fmi2Discard)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guard(c, "fmi2GetStatus", |inst| {
        status_query(inst, "fmi2GetStatus")?;
        discard(inst, &format!("fmi2GetStatus: status kind {s} is not available (fmi2DoStep never returns fmi2Pending)"))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealStatus", |inst| {
        status_query(inst, "fmi2GetRealStatus")?;
        if s != fmi2LastSuccessfulTime {
            return discard(
                inst,
                &format!("fmi2GetRealStatus: status kind {s} is not a Real status"),
            );
        }
        if value.is_null() {
            return Err("fmi2GetRealStatus: value is NULL".into());
        }
        // SAFETY: `value` is a non-NULL writable fmi2Real.
        unsafe { *value = inst.time() };
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetIntegerStatus", |inst| {
        status_query(inst, "fmi2GetIntegerStatus")?;
        discard(
            inst,
            &format!("fmi2GetIntegerStatus: status kind {s} is not an Integer status"),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBooleanStatus", |inst| {
        status_query(inst, "fmi2GetBooleanStatus")?;
        if s != fmi2Terminated {
            return discard(
                inst,
                &format!("fmi2GetBooleanStatus: status kind {s} is not a Boolean status"),
            );
        }
        if value.is_null() {
            return Err("fmi2GetBooleanStatus: value is NULL".into());
        }
        // SAFETY: `value` is a non-NULL writable fmi2Boolean.
        unsafe { *value = fmi2False };
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetStringStatus", |inst| {
        status_query(inst, "fmi2GetStringStatus")?;
        discard(
            inst,
            &format!(
                "fmi2GetStringStatus: status kind {s} is not available (no asynchronous step)"
            ),
        )
    })
}
