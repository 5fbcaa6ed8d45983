//! Parses modelDescription/<Model>.xml with quick-xml and checks it against the model's
//! variable table: names, value references, causality, variability, start values, units,
//! declared types and ModelStructure. The XML and the table can never drift apart.
use gearfmu::fmi2::model_description::{causality, model_description, real, variability};
use gearfmu::fmu::registry;
use gearfmu::models::gear_stage::GearStage;
use gearfmu::models::{Causality, Kind, Model};
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::HashMap;

#[derive(Debug, Default)]
struct XmlVar {
    attrs: HashMap<String, String>,
    elem: String,
    elem_attrs: HashMap<String, String>,
}

#[derive(Debug, Default)]
struct Parsed {
    root: HashMap<String, String>,
    cosim: HashMap<String, String>,
    me: HashMap<String, String>,
    vars: Vec<XmlVar>,
    outputs: Vec<HashMap<String, String>>,
    derivatives: Vec<HashMap<String, String>>,
    initial_unknowns: Vec<HashMap<String, String>>,
    categories: Vec<String>,
}

fn attrs(e: &quick_xml::events::BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            (
                String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                a.unescape_value().unwrap().into_owned(),
            )
        })
        .collect()
}

fn parse(xml: &str) -> Parsed {
    let mut r = Reader::from_str(xml);
    let mut p = Parsed::default();
    let mut section = String::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let a = attrs(&e);
                match name.as_str() {
                    "fmiModelDescription" => p.root = a,
                    "CoSimulation" => p.cosim = a,
                    "ModelExchange" => p.me = a,
                    "ScalarVariable" => p.vars.push(XmlVar {
                        attrs: a,
                        ..Default::default()
                    }),
                    "Real" | "Integer" | "Boolean" | "String" if section == "ModelVariables" => {
                        let v = p.vars.last_mut().unwrap();
                        v.elem = name;
                        v.elem_attrs = a;
                    }
                    "Category" => p.categories.push(a["name"].clone()),
                    "Outputs" | "Derivatives" | "InitialUnknowns" | "ModelVariables" => {
                        section = name
                    }
                    "Unknown" if section == "Outputs" => p.outputs.push(a),
                    "Unknown" if section == "Derivatives" => p.derivatives.push(a),
                    "Unknown" if section == "InitialUnknowns" => p.initial_unknowns.push(a),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    p
}

fn check_model<M: Model>() {
    let path = format!(
        "{}/modelDescription/{}.xml",
        env!("CARGO_MANIFEST_DIR"),
        M::NAME
    );
    let xml = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("missing {path}"));
    let p = parse(&xml);
    let table = M::variables();
    assert_eq!(p.root["fmiVersion"], "2.0");
    assert_eq!(p.root["modelName"], M::NAME);
    assert_eq!(p.root["guid"], M::GUID);
    assert_eq!(p.cosim["modelIdentifier"], M::NAME);
    for (k, v) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canInterpolateInputs", "true"),
        ("maxOutputDerivativeOrder", "1"),
        ("providesDirectionalDerivative", "false"),
    ] {
        assert_eq!(p.cosim[k], v, "{k}");
    }
    assert_eq!(
        p.categories,
        ["logEvents", "logStatusWarning", "logStatusError", "logAll"]
    );
    let states = M::me_states();
    let nx = states.len();
    assert_eq!(p.vars.len(), table.len() + 2 * nx);
    if nx == 0 {
        // Co-Simulation only: no ModelExchange element, no event indicators.
        assert!(p.me.is_empty(), "{}: ModelExchange without states", M::NAME);
        assert_eq!(p.root["numberOfEventIndicators"], "0");
        assert!(p.derivatives.is_empty());
    } else {
        check_model_exchange::<M>(&p);
    }
    // Admissible ranges: min/max of every settable number as the table declares them.
    for (x, v) in p.vars.iter().zip(table) {
        let declared = x.elem_attrs.get("min").zip(x.elem_attrs.get("max"));
        match v.bounds() {
            Some((lo, hi)) => {
                let (a, b) = declared.unwrap_or_else(|| panic!("'{}' has no min/max", v.name));
                assert_eq!(
                    (a.parse::<f64>().unwrap(), b.parse::<f64>().unwrap()),
                    (lo, hi),
                    "{}",
                    v.name
                );
            }
            None => assert!(
                declared.is_none(),
                "'{}' declares a range it does not check",
                v.name
            ),
        }
    }
    let mut index_of = HashMap::new();
    for (i, (x, v)) in p.vars.iter().zip(table).enumerate() {
        index_of.insert(v.vr, i + 1);
        assert_eq!(x.attrs["name"], v.name);
        assert_eq!(
            x.attrs["valueReference"].parse::<u32>().unwrap(),
            v.vr,
            "{}",
            v.name
        );
        assert_eq!(x.attrs["causality"], causality(v.causality), "{}", v.name);
        assert_eq!(
            x.attrs["variability"],
            variability(v.variability),
            "{}",
            v.name
        );
        let (elem, start) = match v.kind {
            Kind::Real => ("Real", v.start.map(real)),
            Kind::Integer => ("Integer", v.start.map(|s| (s as i64).to_string())),
            Kind::Boolean => ("Boolean", v.start.map(|s| (s != 0.0).to_string())),
            Kind::String => ("String", Some(v.start_text.to_string())),
        };
        assert_eq!(x.elem, elem, "{}", v.name);
        assert_eq!(
            x.elem_attrs.get("start").cloned(),
            start,
            "start of {}",
            v.name
        );
        if let Some(s) = x.elem_attrs.get("start").filter(|_| v.kind == Kind::Real) {
            assert_eq!(
                s.parse::<f64>().unwrap(),
                v.start.unwrap(),
                "start of {} round-trips",
                v.name
            );
        }
        if v.kind == Kind::Real && !v.unit.is_empty() {
            assert_eq!(x.elem_attrs["unit"], v.unit, "{}", v.name);
        }
        if v.causality == Causality::Parameter {
            assert_eq!(x.attrs["initial"], "exact");
        }
        if !v.choices.is_empty() {
            let lo = v.choices.iter().map(|c| c.0).min().unwrap().to_string();
            let hi = v.choices.iter().map(|c| c.0).max().unwrap().to_string();
            assert_eq!(
                (&x.elem_attrs["min"], &x.elem_attrs["max"]),
                (&lo, &hi),
                "{}",
                v.name
            );
            let s = v.start.unwrap() as i32;
            assert!(
                v.choices.iter().any(|c| c.0 == s),
                "start of {} is a choice",
                v.name
            );
        }
    }
    // ModelStructure: every output, in order, with exactly its direct input dependencies.
    let outputs: Vec<_> = table
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    assert_eq!(p.outputs.len(), outputs.len());
    assert_eq!(p.initial_unknowns.len(), outputs.len() + 2 * nx);
    for ((u, iu), v) in p.outputs.iter().zip(&p.initial_unknowns).zip(&outputs) {
        assert_eq!(u["index"].parse::<usize>().unwrap(), index_of[&v.vr]);
        assert_eq!(iu["index"], u["index"]);
        let deps: Vec<usize> = u["dependencies"]
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        let mut want: Vec<usize> = v.depends_on.iter().map(|d| index_of[d]).collect();
        want.extend(
            M::me_output_state_dependencies(v.vr)
                .iter()
                .map(|j| table.len() + j + 1),
        );
        want.sort_unstable();
        assert_eq!(deps, want, "dependencies of {}", v.name);
        // Initialization mode: the model's declared knowns, each an input or a parameter
        // (initial="exact"), ascending, without dependenciesKind.
        let ideps: Vec<usize> = iu["dependencies"]
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        let iwant: Vec<usize> = M::initial_dependencies(v.vr)
            .iter()
            .map(|d| index_of[d])
            .collect();
        assert_eq!(ideps, iwant, "initial dependencies of {}", v.name);
        assert!(
            ideps.windows(2).all(|w| w[0] < w[1]),
            "{}: ascending",
            v.name
        );
        assert!(!iu.contains_key("dependenciesKind"));
        for d in v.depends_on {
            assert_eq!(table[*d as usize].causality, Causality::Input, "{}", v.name);
        }
        for d in M::initial_dependencies(v.vr) {
            let c = table[d as usize].causality;
            assert!(
                c == Causality::Input || c == Causality::Parameter,
                "{}: initial dependency {} is a known",
                v.name,
                table[d as usize].name
            );
        }
    }
    // And the file is exactly what the table generates.
    assert_eq!(
        xml,
        model_description::<M>(),
        "regenerate with cargo run --bin write-model-descriptions"
    );
}

/// The Model Exchange part: the interface's attributes, the state and derivative variables
/// after the table (`state.<name>`, `der(state.<name>)` with `derivative` pointing at its
/// state), `<Derivatives>` in state order with the model's declared dependencies, and the
/// states and derivatives as initial unknowns after the outputs.
fn check_model_exchange<M: Model>(p: &Parsed) {
    let (n, states) = (M::variables().len(), M::me_states());
    let nx = states.len();
    assert_eq!(p.me["modelIdentifier"], M::NAME);
    assert_eq!(p.me["providesDirectionalDerivative"], "true");
    assert_eq!(p.me["canGetAndSetFMUstate"], "true");
    assert_eq!(
        p.root["numberOfEventIndicators"],
        M::me_indicator_count().to_string()
    );
    for (i, st) in states.iter().enumerate() {
        let (x, d) = (&p.vars[n + i], &p.vars[n + nx + i]);
        assert_eq!(x.attrs["name"], format!("state.{}", st.name));
        assert_eq!(d.attrs["name"], format!("der(state.{})", st.name));
        assert_eq!(x.attrs["valueReference"], (n + i).to_string());
        assert_eq!(d.attrs["valueReference"], (n + nx + i).to_string());
        for v in [x, d] {
            assert_eq!(v.attrs["causality"], "local");
            assert_eq!(v.attrs["variability"], "continuous");
            assert_eq!(v.elem, "Real");
        }
        assert_eq!(d.elem_attrs["derivative"], (n + i + 1).to_string());
        assert_eq!(x.elem_attrs["nominal"].parse::<f64>().unwrap(), st.nominal);
    }
    assert_eq!(p.derivatives.len(), nx);
    let inputs: Vec<u32> = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    for (i, u) in p.derivatives.iter().enumerate() {
        assert_eq!(u["index"], (n + nx + i + 1).to_string());
        let (xs, us) = M::me_derivative_dependencies(i);
        let mut want: Vec<usize> = xs.iter().map(|&j| n + j + 1).collect();
        want.extend(us.iter().map(|&r| r as usize + 1));
        want.sort_unstable();
        let got: Vec<usize> = u["dependencies"]
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        assert_eq!(got, want, "dependencies of der(state.{})", states[i].name);
        assert!(us.iter().all(|r| inputs.contains(r)));
        assert!(xs.iter().all(|&j| j < nx));
    }
    let outputs = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    for (k, iu) in p.initial_unknowns[outputs..].iter().enumerate() {
        assert_eq!(iu["index"], (n + k + 1).to_string());
    }
}

#[test]
fn gear_stage_xml_matches_the_variable_table() {
    check_model::<GearStage>();
    let names: Vec<&str> = GearStage::variables().iter().map(|v| v.name).collect();
    for required in [
        "flange_a.tau",
        "flange_b.tau",
        "flange_a.phi",
        "flange_b.phi",
        "flange_a.w",
        "flange_b.w",
        "flange_a.a",
        "flange_b.a",
        "mesh.delta",
        "mesh.te",
        "mesh.force",
        "mesh.k",
        "mesh.contact",
        "mesh.impacts",
        "energy.stored",
        "energy.dissipated",
        "energy.input",
    ] {
        assert!(names.contains(&required), "{required}");
    }
}

#[test]
fn every_unit_of_a_variable_is_defined() {
    use gearfmu::fmi2::model_description::UNITS;
    for v in registry::MODELS.iter().flat_map(|m| (m.variables)()) {
        assert!(
            v.unit.is_empty() || UNITS.iter().any(|(u, _)| *u == v.unit),
            "unit {} of {} has no UnitDefinition",
            v.unit,
            v.name
        );
    }
}

fn has_all(names: &[&str], required: &[&str]) {
    for r in required {
        assert!(names.contains(r), "{r}");
    }
}

#[test]
fn shaft_xml_matches_the_variable_table() {
    use gearfmu::models::shaft::Shaft;
    check_model::<Shaft>();
    let names: Vec<&str> = Shaft::variables().iter().map(|v| v.name).collect();
    has_all(
        &names,
        &[
            "flange_a.phi",
            "flange_a.w",
            "flange_b.phi",
            "flange_b.w",
            "flange_a.tau",
            "flange_b.tau",
            "twist",
            "tau_mid",
            "energy.stored",
            "energy.dissipated",
            "shaftModel",
            "G",
            "rho",
            "length",
            "d_outer",
            "d_inner",
        ],
    );
}

#[test]
fn induction_motor_xml_matches_the_variable_table() {
    use gearfmu::models::induction_motor::InductionMotor;
    check_model::<InductionMotor>();
    let names: Vec<&str> = InductionMotor::variables().iter().map(|v| v.name).collect();
    has_all(
        &names,
        &[
            "flange.tau",
            "voltageScale",
            "frequencyScale",
            "flange.phi",
            "flange.w",
            "flange.a",
            "tau_el",
            "i_s",
            "slip",
            "Rs",
            "Rr",
            "Ls_sigma",
            "Lr_sigma",
            "Lm",
            "polePairs",
            "V_rated",
            "f_rated",
            "J",
        ],
    );
}

#[test]
fn load_xml_matches_the_variable_table() {
    use gearfmu::models::load::Load;
    check_model::<Load>();
    let names: Vec<&str> = Load::variables().iter().map(|v| v.name).collect();
    has_all(
        &names,
        &[
            "flange.tau",
            "tau_ext",
            "flange.phi",
            "flange.w",
            "flange.a",
            "tau_load",
            "law",
            "table.file",
        ],
    );
}

#[test]
fn drivetrain_xml_matches_the_variable_table() {
    use gearfmu::models::drivetrain::Drivetrain;
    check_model::<Drivetrain>();
    let names: Vec<&str> = Drivetrain::variables().iter().map(|v| v.name).collect();
    has_all(
        &names,
        &[
            "motor.tau",
            "load.tau",
            "motor.tau_el",
            "stage[1].force",
            "stage[8].tau",
            "shaft[9].tau_b",
            "natural_frequency[16]",
            "n",
            "motorModel",
            "stage[4].mesh.k_mean",
            "stage[8].te.phase[8]",
            "shaft[1].shaftModel",
            "load.table.file",
        ],
    );
}

#[test]
fn planetary_stage_xml_matches_the_variable_table() {
    use gearfmu::models::planetary_stage::PlanetaryStage;
    check_model::<PlanetaryStage>();
    let names: Vec<&str> = PlanetaryStage::variables().iter().map(|v| v.name).collect();
    let mut required = vec![
        "sun.tau",
        "carrier.tau",
        "ring.tau",
        "sun.tau_support",
        "ring.tau_line",
        "carrier.Zc",
        "energy.excitation",
        "natural_frequency[19]",
        "N",
        "planetType",
        "ringFixed",
        "z_r",
        "startInEquilibrium",
    ];
    let rows: Vec<String> = ["sunMesh", "ringMesh", "planetMesh"]
        .iter()
        .flat_map(|b| {
            ["force[8]", "delta[1]", "contact[8]", "impacts[1]"]
                .iter()
                .map(move |o| format!("{b}.{o}"))
                .chain(
                    [
                        "backlash",
                        "mesh.stiffnessModel",
                        "te.amplitude[8]",
                        "w_ref",
                    ]
                    .iter()
                    .map(move |r| format!("{b}.{r}")),
                )
        })
        .collect();
    required.extend(rows.iter().map(String::as_str));
    required.extend([
        "planet.loadSharing[8]",
        "planet.angle[8]",
        "planet.meshError[8]",
    ]);
    has_all(&names, &required);
    // The set's geometry is the set's: no mesh block has its own tooth numbers or module.
    for b in ["sunMesh", "ringMesh", "planetMesh"] {
        for own in ["z_a", "z_b", "module", "pressureAngle", "helixAngle"] {
            let n = format!("{b}.{own}");
            assert!(!names.contains(&n.as_str()), "{n}");
        }
    }
}

#[test]
fn the_ranges_table_is_written_from_the_ranges_module() {
    let path = format!("{}/modelDescription/RANGES.md", env!("CARGO_MANIFEST_DIR"));
    let committed = std::fs::read_to_string(&path).expect("modelDescription/RANGES.md");
    assert_eq!(
        committed,
        gearfmu::models::ranges::markdown(),
        "run cargo run --bin write-model-descriptions"
    );
}
