//! Writes the FMI 3.0 `modelDescription.xml` of a model from its FMI 3.0 variable table
//! ([`super::variables`]). The committed files `modelDescription/fmi3/<Model>.xml` are
//! written by `cargo run --bin write-model-descriptions`; `tests/model_description3.rs` parses
//! them with quick-xml and checks them against the tables, and
//! `tests/python/test_fmi3_description.py` validates them against the FMI 3.0 schema.
//!
//! Enumerations: an Integer with choices becomes an `Enumeration` of an `<EnumerationType>`,
//! one per distinct choice list of the model, named after the variable's last name component
//! in UpperCamelCase (`mesh.stiffnessModel` -> `StiffnessModel`, `flange_a.coupling` ->
//! `Coupling`). An item is named by the first word of its choice text as an identifier
//! (`"angle-driven (phase follows phi_a)"` -> `angle_driven`) and described by the whole text.
use super::variables::{array_description, table, Source, Table, Type3, Var3};
use crate::fmi2::model_description::{causality, derivative_unit, real, variability, UNITS};
use crate::fmu::logger::CATEGORIES;
use crate::models::{Causality, Kind, Model, Variable};
use quick_xml::escape::escape;
use std::fmt::Write;

/// An `<EnumerationType>`: its name and the choice list it declares.
pub struct EnumerationType {
    pub name: String,
    pub choices: &'static [(i32, &'static str)],
}

impl EnumerationType {
    /// The items `(name, value, description)`.
    pub fn items(&self) -> Vec<(String, i32, &'static str)> {
        let mut out: Vec<(String, i32, &'static str)> = Vec::new();
        for &(value, text) in self.choices {
            let mut name = item_name(text);
            if out.iter().any(|(n, _, _)| *n == name) {
                name = format!("{name}_{value}");
            }
            out.push((name, value, text));
        }
        out
    }
}

/// An identifier from the first word of a choice text: up to the first space, colon,
/// parenthesis or comma, other characters than letters, digits and `_` as `_`.
fn item_name(text: &str) -> String {
    let word = text
        .split([' ', ':', '(', ','])
        .find(|w| !w.is_empty())
        .unwrap_or("item");
    let mut s: String = word
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

fn upper_camel(leaf: &str) -> String {
    let mut c = leaf.chars();
    match c.next() {
        Some(f) => f.to_ascii_uppercase().to_string() + c.as_str(),
        None => String::new(),
    }
}

/// The enumeration types of a model, in the order of their first variable.
pub fn enumeration_types(vars: &[Variable], t: &Table) -> Vec<EnumerationType> {
    let mut out: Vec<EnumerationType> = Vec::new();
    for v in t.vars().iter().filter(|v| v.ty == Type3::Enumeration) {
        let choices = vars[v.elements[0] as usize].choices;
        if out.iter().any(|e| e.choices == choices) {
            continue;
        }
        let leaf = v.name.rsplit('.').next().unwrap_or(&v.name);
        let mut name = upper_camel(leaf);
        let mut k = 2;
        while out.iter().any(|e| e.name == name) {
            name = format!("{}{k}", upper_camel(leaf));
            k += 1;
        }
        out.push(EnumerationType { name, choices });
    }
    out
}

/// The `declaredType` of a variable with these choices.
fn declared_type<'a>(types: &'a [EnumerationType], choices: &[(i32, &str)]) -> &'a str {
    &types
        .iter()
        .find(|e| e.choices == choices)
        .expect("every choice list has its type")
        .name
}

fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", escape(value));
}

/// The FMI 3.0 element name of a type.
pub fn element(ty: Type3) -> &'static str {
    match ty {
        Type3::Float64 => "Float64",
        Type3::Int32 => "Int32",
        Type3::Boolean => "Boolean",
        Type3::String => "String",
        Type3::Enumeration => "Enumeration",
    }
}

/// The start value of a model variable as FMI 3.0 writes it (not for Strings).
fn start_text(v: &Variable) -> Option<String> {
    let x = v.start?;
    Some(match v.kind {
        Kind::Real => real(x),
        Kind::Integer => format!("{}", x as i64),
        Kind::Boolean => (if x != 0.0 { "true" } else { "false" }).to_string(),
        Kind::String => return None,
    })
}

/// The core value references an FMI 3.0 variable's dependencies name, as FMI 3.0 value
/// references: ascending, without repeats, without the variable itself.
fn deps3(t: &Table, core: impl IntoIterator<Item = u32>, own: u32) -> Vec<u32> {
    let mut d: Vec<u32> = core
        .into_iter()
        .map(|c| t.fmi3_vr(c).expect("a dependency is a variable"))
        .filter(|&vr| vr != own)
        .collect();
    d.sort_unstable();
    d.dedup();
    d
}

fn write_unknown(s: &mut String, tag: &str, vr: u32, deps: Option<&[u32]>, kinds: bool) {
    let _ = write!(s, "    <{tag} valueReference=\"{vr}\"");
    if let Some(deps) = deps {
        let list: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
        let _ = write!(s, " dependencies=\"{}\"", list.join(" "));
        if kinds && !deps.is_empty() {
            let k = vec!["dependent"; deps.len()];
            let _ = write!(s, " dependenciesKind=\"{}\"", k.join(" "));
        }
    }
    s.push_str("/>\n");
}

fn write_variable<M: Model>(s: &mut String, v: &Var3, types: &[EnumerationType]) {
    let vars = M::variables();
    let states = M::me_states();
    let n = vars.len();
    let nx = states.len();
    let tag = element(v.ty);
    let _ = write!(s, "    <{tag}");
    attr(s, "name", &v.name);
    attr(s, "valueReference", &v.vr.to_string());
    let mut string_starts: Vec<&str> = Vec::new();
    match v.source {
        Source::Time => {
            attr(s, "description", "simulation time");
            attr(s, "causality", "independent");
            attr(s, "variability", "continuous");
            attr(s, "unit", "s");
        }
        Source::State => {
            let st = &states[v.elements[0] as usize - n];
            attr(s, "description", st.description);
            attr(s, "causality", "local");
            attr(s, "variability", "continuous");
            attr(s, "initial", "calculated");
            if !st.unit.is_empty() {
                attr(s, "unit", st.unit);
            }
            attr(s, "nominal", &real(st.nominal));
        }
        Source::Derivative => {
            let i = v.elements[0] as usize - n - nx;
            let st = &states[i];
            attr(
                s,
                "description",
                &format!("time derivative of state.{}", st.name),
            );
            attr(s, "causality", "local");
            attr(s, "variability", "continuous");
            attr(s, "initial", "calculated");
            if let Some(u) = derivative_unit(st.unit) {
                attr(s, "unit", u);
            }
            attr(s, "derivative", &(n + i).to_string());
        }
        Source::Indicator => {
            attr(
                s,
                "description",
                "Model Exchange event indicator: an event where it changes sign",
            );
            attr(s, "causality", "local");
            attr(s, "variability", "continuous");
            attr(s, "initial", "calculated");
        }
        Source::Model => {
            let first = &vars[v.elements[0] as usize];
            attr(s, "description", &array_description(vars, v));
            attr(s, "causality", causality(first.causality));
            attr(s, "variability", variability(first.variability));
            if first.causality == Causality::Parameter {
                attr(s, "initial", "exact");
            }
            // Outputs can be read in Intermediate Update Mode, at the solver's internal steps
            // (what `requiredIntermediateVariables` may ask for).
            if first.causality == Causality::Output {
                attr(s, "intermediateUpdate", "true");
            }
            match v.ty {
                Type3::Float64 => {
                    if !first.unit.is_empty() {
                        attr(s, "unit", first.unit);
                    }
                    if let Some((lo, hi)) = first.bounds() {
                        attr(s, "min", &real(lo));
                        attr(s, "max", &real(hi));
                    }
                }
                Type3::Int32 => {
                    if let Some((lo, hi)) = first.bounds() {
                        attr(s, "min", &(lo as i64).to_string());
                        attr(s, "max", &(hi as i64).to_string());
                    }
                }
                Type3::Enumeration => attr(s, "declaredType", declared_type(types, first.choices)),
                Type3::Boolean | Type3::String => {}
            }
            if v.ty == Type3::String {
                string_starts = v
                    .elements
                    .iter()
                    .map(|&e| vars[e as usize].start_text)
                    .collect();
            } else {
                let starts: Option<Vec<String>> = v
                    .elements
                    .iter()
                    .map(|&e| start_text(&vars[e as usize]))
                    .collect();
                if let Some(starts) = starts {
                    attr(s, "start", &starts.join(" "));
                }
            }
        }
    }
    if v.dims.is_empty() && string_starts.is_empty() {
        s.push_str("/>\n");
        return;
    }
    s.push_str(">\n");
    for d in &v.dims {
        let _ = writeln!(s, "      <Dimension start=\"{d}\"/>");
    }
    for st in string_starts {
        let _ = writeln!(s, "      <Start value=\"{}\"/>", escape(st));
    }
    let _ = writeln!(s, "    </{tag}>");
}

/// The FMI 3.0 modelDescription of model `M`.
pub fn model_description<M: Model>() -> String {
    let vars = M::variables();
    let t = table::<M>();
    let states = M::me_states();
    let n = vars.len() as u32;
    let nx = states.len() as u32;
    let me = !states.is_empty();
    let types = enumeration_types(vars, &t);
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut s, "fmiVersion", "3.0");
    attr(&mut s, "modelName", M::NAME);
    attr(&mut s, "instantiationToken", M::GUID);
    attr(&mut s, "description", M::DESCRIPTION);
    attr(
        &mut s,
        "generationTool",
        concat!("gearfmu ", env!("CARGO_PKG_VERSION")),
    );
    attr(&mut s, "variableNamingConvention", "structured");
    s.push('>');
    if me {
        s.push_str("\n  <ModelExchange");
        for (k, v) in [
            ("modelIdentifier", M::NAME),
            ("needsCompletedIntegratorStep", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "true"),
            ("providesAdjointDerivatives", "true"),
        ] {
            attr(&mut s, k, v);
        }
        s.push_str("/>");
    }
    s.push_str("\n  <CoSimulation");
    for (k, v) in [
        ("modelIdentifier", M::NAME),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        // The Jacobians are those of Model Exchange (derivatives and outputs over states and
        // inputs at the master's states); Co-Simulation instances refuse them, as in FMI 2.0.
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("maxOutputDerivativeOrder", "1"),
        ("providesIntermediateUpdate", "true"),
        ("mightReturnEarlyFromDoStep", "true"),
        ("canReturnEarlyAfterIntermediateUpdate", "true"),
        ("hasEventMode", "true"),
        ("providesEvaluateDiscreteStates", "false"),
    ] {
        attr(&mut s, k, v);
    }
    s.push_str("/>\n  <UnitDefinitions>\n");
    for (name, [kg, m, sec, amp, rad]) in UNITS.iter().filter(|(u, _)| {
        *u == "s"
            || vars.iter().any(|v| v.unit == *u)
            || states
                .iter()
                .any(|st| st.unit == *u || derivative_unit(st.unit) == Some(*u))
    }) {
        let _ = write!(s, "    <Unit name=\"{}\"><BaseUnit", escape(*name));
        for (k, e) in [("kg", kg), ("m", m), ("s", sec), ("A", amp), ("rad", rad)] {
            if *e != 0 {
                let _ = write!(s, " {k}=\"{e}\"");
            }
        }
        s.push_str("/></Unit>\n");
    }
    s.push_str("  </UnitDefinitions>\n");
    if !types.is_empty() {
        s.push_str("  <TypeDefinitions>\n");
        for e in &types {
            let _ = writeln!(s, "    <EnumerationType name=\"{}\">", escape(&e.name));
            for (name, value, text) in e.items() {
                let _ = writeln!(
                    s,
                    "      <Item name=\"{}\" value=\"{value}\" description=\"{}\"/>",
                    escape(&name),
                    escape(text)
                );
            }
            s.push_str("    </EnumerationType>\n");
        }
        s.push_str("  </TypeDefinitions>\n");
    }
    s.push_str("  <LogCategories>\n");
    for (name, d) in CATEGORIES {
        let _ = writeln!(
            s,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(d.replace("fmi2", "fmi3"))
        );
    }
    s.push_str("  </LogCategories>\n");
    s.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"0.1\" stepSize=\"0.0001\"/>\n");
    s.push_str("  <ModelVariables>\n");
    for v in t.vars() {
        write_variable::<M>(&mut s, v, &types);
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs: Vec<&Var3> = t
        .vars()
        .iter()
        .filter(|v| {
            v.source == Source::Model && vars[v.elements[0] as usize].causality == Causality::Output
        })
        .collect();
    for v in &outputs {
        // The knowns of an output: its inputs (both interfaces) and, in Model Exchange, the
        // continuous states (a Co-Simulation importer has no states among its knowns).
        let core = v.elements.iter().flat_map(|&e| {
            let inputs = vars[e as usize].depends_on.iter().copied();
            let states = M::me_output_state_dependencies(e)
                .into_iter()
                .map(|j| n + j as u32);
            inputs.chain(states).collect::<Vec<u32>>()
        });
        let deps = deps3(&t, core, v.vr);
        write_unknown(&mut s, "Output", v.vr, Some(&deps), true);
    }
    for i in 0..nx {
        let (xs, us) = M::me_derivative_dependencies(i as usize);
        let core = xs.into_iter().map(|j| n + j as u32).chain(us);
        let vr = n + nx + i;
        let deps = deps3(&t, core, vr);
        write_unknown(&mut s, "ContinuousStateDerivative", vr, Some(&deps), false);
    }
    // Initial unknowns (in initialization mode the knowns are the inputs and the parameters):
    // the outputs, then the continuous states and their derivatives.
    for v in &outputs {
        let core = v.elements.iter().flat_map(|&e| M::initial_dependencies(e));
        let deps = deps3(&t, core, v.vr);
        write_unknown(&mut s, "InitialUnknown", v.vr, Some(&deps), false);
    }
    for i in 0..2 * nx {
        let vr = n + i;
        let deps = deps3(&t, M::me_initial_dependencies(i as usize), vr);
        write_unknown(&mut s, "InitialUnknown", vr, Some(&deps), false);
    }
    // The event indicators' dependencies are not declared (they may depend on every known).
    for i in 0..M::me_indicator_count() as u32 {
        write_unknown(&mut s, "EventIndicator", n + 2 * nx + i, None, false);
    }
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    s
}

/// The FMI 3.0 modelDescription of every model, by name.
pub fn all() -> Vec<(&'static str, String)> {
    struct All(Vec<(&'static str, String)>);
    impl crate::fmu::registry::Visit for All {
        fn model<M: Model>(&mut self) {
            self.0.push((M::NAME, model_description::<M>()));
        }
    }
    let mut a = All(Vec::new());
    crate::fmu::registry::visit(&mut a);
    a.0
}

#[cfg(test)]
mod tests {
    use super::item_name;

    #[test]
    fn item_names_are_identifiers_from_the_first_word() {
        assert_eq!(
            item_name("angle-driven (phase follows phi_a)"),
            "angle_driven"
        );
        assert_eq!(item_name("DOPRI5: Dormand-Prince 5(4)"), "DOPRI5");
        assert_eq!(item_name("fan/pump -c_fan*w*|w|"), "fan_pump");
        assert_eq!(item_name("3 pairs"), "_3");
    }
}
