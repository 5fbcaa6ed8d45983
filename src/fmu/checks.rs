//! Guards of the instance that hold for every model: outputs are finite, and an input stays
//! inside its admissible range over a step. When a model's outputs are not finite after
//! initialization, [`culprit`] finds which known caused it.
use super::instance::CallResult;
use crate::models::{Causality, InputSignal, Kind, Model};

/// The first Real output of `m` that is not finite, by name, with its value.
pub(super) fn non_finite_output<M: Model>(
    m: &M,
    inputs: &[InputSignal],
) -> Option<(&'static str, f64)> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|v| (v.name, m.output(v.vr, inputs)))
        .find(|(_, x)| !x.is_finite())
}

/// How many knowns [`culprit`] tries one at a time.
pub(super) const CULPRIT_TRIES: usize = 64;

/// Which known made a model's outputs non-finite: the first parameter or input set away from
/// its start value whose start value alone gives a model with finite outputs, as
/// `"parameter 'x' = v"`; otherwise the list of the knowns set away from their start values.
pub(super) fn culprit<M: Model>(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    inputs: &[InputSignal],
    tolerance: Option<f64>,
) -> String {
    let vars = M::variables();
    let input_vars: Vec<_> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let changed_params = vars.iter().filter(|v| {
        v.causality == Causality::Parameter
            && v.kind != Kind::String
            && v.start
                .is_some_and(|s| s.to_bits() != values[v.vr as usize].to_bits())
    });
    let changed_inputs = input_vars.iter().enumerate().filter(|(i, v)| {
        v.start
            .is_some_and(|s| s != inputs[*i].value || !inputs[*i].is_constant())
    });
    let mut names = Vec::new();
    for (n, v) in changed_params.enumerate() {
        names.push(v.name);
        if n >= CULPRIT_TRIES {
            continue;
        }
        let mut vals = values.to_vec();
        vals[v.vr as usize] = v.start.unwrap_or(0.0);
        let ok = M::initialize_with_strings(&vals, strings, resources, inputs, 0.0, tolerance)
            .is_ok_and(|m| non_finite_output(&m, inputs).is_none());
        if ok {
            return format!("parameter '{}' = {:e}", v.name, values[v.vr as usize]);
        }
    }
    for (i, v) in changed_inputs {
        names.push(v.name);
        let mut ins = inputs.to_vec();
        ins[i] = InputSignal {
            value: v.start.unwrap_or(0.0),
            ..Default::default()
        };
        let ok = M::initialize_with_strings(values, strings, resources, &ins, 0.0, tolerance)
            .is_ok_and(|m| non_finite_output(&m, &ins).is_none());
        if ok {
            return format!("input '{}' = {:e}", v.name, inputs[i].value);
        }
    }
    if names.is_empty() {
        "the default parameter set".into()
    } else {
        format!("the combination of {}", names.join(", "))
    }
}

/// Every input signal stays inside its admissible range over the step `[t0, t1]` (local
/// times): its value at both ends and, for a parabola, at its vertex.
pub(super) fn check_input_ranges<M: Model>(inputs: &[InputSignal], t0: f64, t1: f64) -> CallResult {
    let vars = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input);
    for (v, u) in vars.zip(inputs) {
        if u.is_constant() {
            continue; // checked where it was set
        }
        let mut ts = [t0, t1, t0];
        if u.der[1] != 0.0 {
            let vertex = u.t_ref - u.der[0] / u.der[1];
            if vertex > t0 && vertex < t1 {
                ts[2] = vertex;
            }
        }
        for t in ts {
            let x = u.at(t);
            if let Some(why) = (!x.is_finite())
                .then(|| format!("'{}' = {x} is not finite", v.name))
                .or_else(|| v.refusal(x))
            {
                return Err(format!(
                    "input {why} at t = {t} s, extrapolated by its derivatives (fmi2SetRealInputDerivatives)"
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! The guards on a probe model whose outputs overflow for admissible values: `y = 1e10 p
    //! + x` with `x' = 1e300 u`, and `z = 1e10 u` (direct feedthrough).
    use crate::fmi2::callbacks::{Fmi2Sink, NAMES};
    use crate::fmi2::types::fmi2CallbackFunctions;
    use crate::fmu::carray::{In, Out};
    use crate::fmu::instance::{FmuInstance, Instance};
    use crate::fmu::logger::Logger;
    use crate::models::ranges::Range;
    use crate::models::table::{input, join, output, parameter, within};
    use crate::models::{InputSignal, Kind, Model, ModelError, StepEnd, Variable};
    use serde::{Deserialize, Serialize};

    const WIDE: Range = Range::new(-1e300, 1e300, "probe value");
    static TABLE: [Variable; 5] = join(&[&[
        within(WIDE, input("u", "1", "input")),
        within(WIDE, parameter("p", Kind::Real, 1.0, "1", "parameter")),
        within(
            WIDE,
            parameter("q", Kind::Real, 0.0, "1", "a parameter that does no harm"),
        ),
        output("y", Kind::Real, "1", "1e10 p + x", &[]),
        output("z", Kind::Real, "1", "1e10 u", &[0]),
    ]]);

    #[derive(Clone, Serialize, Deserialize)]
    struct Probe {
        p: f64,
        x: f64,
    }

    impl Model for Probe {
        const NAME: &'static str = "Probe";
        const GUID: &'static str = "{probe}";
        const DESCRIPTION: &'static str = "probe";
        fn variables() -> &'static [Variable] {
            &TABLE
        }
        fn initialize_with_strings(
            values: &[f64],
            _strings: &[String],
            _resources: Option<&std::path::Path>,
            _inputs: &[InputSignal],
            _t0: f64,
            _tolerance: Option<f64>,
        ) -> Result<Self, ModelError> {
            Ok(Probe {
                p: values[1],
                x: 0.0,
            })
        }
        fn do_step(
            &mut self,
            inputs: &[InputSignal],
            _t: f64,
            h: f64,
        ) -> Result<StepEnd, ModelError> {
            self.x += 1e300 * inputs[0].value * h;
            Ok(StepEnd::Complete)
        }
        fn restored(self, _fresh: Self, _inputs: &[InputSignal]) -> Result<Self, ModelError> {
            Ok(self)
        }
        fn output(&self, vr: u32, inputs: &[InputSignal]) -> f64 {
            match vr {
                3 => 1e10 * self.p + self.x,
                _ => 1e10 * inputs[0].value,
            }
        }
        fn output_derivative(&self, _vr: u32, _order: i32, _inputs: &[InputSignal]) -> Option<f64> {
            None
        }
    }

    fn instance() -> Instance<Probe> {
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let mut i = Instance::<Probe>::new(
            Logger::new(Box::new(Fmi2Sink(cb)), "probe", false),
            None,
            crate::fmu::instance::Interface::CoSimulation,
            &NAMES,
        );
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i
    }

    fn set(i: &mut Instance<Probe>, vr: u32, x: f64) -> Result<(), String> {
        i.set_real(In::from_slice(&[vr]), In::from_slice(&[x]))
    }

    fn get(i: &mut Instance<Probe>, vr: u32) -> Result<f64, String> {
        let mut out = [0.0];
        i.get_real(In::from_slice(&[vr]), Out::from_slice(&mut out))?;
        Ok(out[0])
    }

    #[test]
    fn a_parameter_that_makes_an_output_overflow_is_named_at_initialization() {
        let mut i = instance();
        set(&mut i, 2, 5.0).unwrap(); // changed, harmless: not the culprit
        set(&mut i, 1, 1e300).unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        assert!(
            e.contains("parameter 'p' = 1e300 makes the output 'y' inf (not finite)"),
            "{e}"
        );
        // Read in initialization mode, the output is refused too: never inf with OK.
        let e = get(&mut i, 3).unwrap_err();
        assert!(e.contains("output 'y' is inf"), "{e}");
        // The default is fine.
        let mut i = instance();
        i.exit_initialization_mode().unwrap();
        assert_eq!(get(&mut i, 3).unwrap(), 1e10);
    }

    #[test]
    fn a_step_whose_outputs_overflow_is_an_error_and_a_feedthrough_is_refused_at_get() {
        let mut i = instance();
        i.exit_initialization_mode().unwrap();
        set(&mut i, 0, 1e300).unwrap();
        let e = get(&mut i, 4).unwrap_err();
        assert!(e.contains("output 'z' is inf"), "{e}");
        let mut i = instance();
        i.exit_initialization_mode().unwrap();
        set(&mut i, 0, 1e300).unwrap();
        let e = i
            .do_step(0.0, 1.0, crate::integrator::Stop::Never)
            .unwrap_err();
        assert!(e.contains("the output 'y' became inf"), "{e}");
    }

    #[test]
    fn an_input_extrapolated_out_of_its_range_is_refused_at_the_step() {
        let mut i = instance();
        i.exit_initialization_mode().unwrap();
        set(&mut i, 0, 1e299).unwrap();
        i.set_input_derivatives(
            In::from_slice(&[0]),
            In::from_slice(&[1]),
            In::from_slice(&[1e300]),
        )
        .unwrap();
        let e = i
            .do_step(0.0, 10.0, crate::integrator::Stop::Never)
            .unwrap_err();
        assert!(
            e.contains("input 'u' = 1.01") && e.contains("outside its admissible range"),
            "{e}"
        );
        // A parabola whose vertex inside the step leaves the range.
        let mut i = instance();
        i.exit_initialization_mode().unwrap();
        i.set_input_derivatives(
            In::from_slice(&[0, 0]),
            In::from_slice(&[1, 2]),
            In::from_slice(&[3e300, -2e300]),
        )
        .unwrap();
        let e = i
            .do_step(0.0, 3.0, crate::integrator::Stop::Never)
            .unwrap_err();
        assert!(
            e.contains("outside its admissible range") && e.contains("t = 1.5 s"),
            "{e}"
        );
        // u = 3e300 t - 1e300 t^2 is 0 at both ends: only the vertex check finds it.
    }
}
