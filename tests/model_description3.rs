//! Parses the FMI 3.0 modelDescription and terminalsAndIcons of every model with quick-xml and
//! checks them against the model's variable table and against its FMI 2.0 modelDescription:
//! every model variable is exactly one scalar or one array element, value references are
//! unique, array dimensions match their elements, enumeration items are the choices, the
//! derivatives point at their states, and the ModelStructure is the FMI 2.0 one in FMI 3.0
//! value references. The committed files must equal the generator's output.
use gearfmu::fmi2::model_description::model_description as model_description2;
use gearfmu::fmi3::model_description::model_description;
use gearfmu::fmi3::terminals::terminals_and_icons;
use gearfmu::fmi3::variables::{table_for, Source};
use gearfmu::fmu::registry::{self, Visit};
use gearfmu::models::{Causality, Kind, Model};
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeSet, HashMap, HashSet};

type Attrs = HashMap<String, String>;
/// A ModelStructure element: its value reference and dependencies, if it declares them.
type Unknown = (u32, Option<Vec<u32>>);

#[derive(Debug, Default)]
struct XmlVar {
    tag: String,
    attrs: Attrs,
    dims: Vec<usize>,
    string_starts: Vec<String>,
}

#[derive(Debug, Default)]
struct Parsed {
    root: Attrs,
    cosim: Attrs,
    me: Option<Attrs>,
    types: HashMap<String, Vec<Attrs>>,
    vars: Vec<XmlVar>,
    /// ModelStructure elements in document order: (tag, attributes).
    structure: Vec<(String, Attrs)>,
    categories: Vec<String>,
    units: Vec<String>,
}

fn attrs(e: &quick_xml::events::BytesStart) -> Attrs {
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
    let mut enum_type = String::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let a = attrs(&e);
                match name.as_str() {
                    "fmiModelDescription" => p.root = a,
                    "CoSimulation" => p.cosim = a,
                    "ModelExchange" => p.me = Some(a),
                    "ModelVariables" | "ModelStructure" | "TypeDefinitions" => section = name,
                    "Unit" => p.units.push(a["name"].clone()),
                    "Category" => p.categories.push(a["name"].clone()),
                    "EnumerationType" => {
                        enum_type = a["name"].clone();
                        assert!(
                            p.types.insert(enum_type.clone(), Vec::new()).is_none(),
                            "type {enum_type} twice"
                        );
                    }
                    "Item" => p.types.get_mut(&enum_type).unwrap().push(a),
                    "Dimension" => p
                        .vars
                        .last_mut()
                        .unwrap()
                        .dims
                        .push(a["start"].parse().unwrap()),
                    "Start" => p
                        .vars
                        .last_mut()
                        .unwrap()
                        .string_starts
                        .push(a["value"].clone()),
                    _ if section == "ModelVariables" => p.vars.push(XmlVar {
                        tag: name,
                        attrs: a,
                        ..Default::default()
                    }),
                    _ if section == "ModelStructure" => p.structure.push((name, a)),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    p
}

fn vr_list(s: &str) -> Vec<u32> {
    s.split_whitespace().map(|x| x.parse().unwrap()).collect()
}

/// A name with its numeric indices taken out (`stage[2].mesh.k_cos[5]` -> (`stage.mesh.k_cos`,
/// `[2, 5]`)), written independently of the library's grouping.
fn unindexed(name: &str) -> (String, Vec<usize>) {
    let mut base = String::new();
    let mut idx = Vec::new();
    let mut chars = name.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '[' {
            let mut num = String::new();
            for d in chars.by_ref() {
                if d == ']' {
                    break;
                }
                num.push(d);
            }
            idx.push(num.parse().unwrap());
        } else {
            base.push(c);
        }
    }
    (base, idx)
}

/// The FMI 2.0 ModelStructure of a model by value reference: section -> unknown -> its
/// dependencies.
fn fmi2_structure<M: Model>() -> HashMap<&'static str, Vec<(u32, Vec<u32>)>> {
    let xml = model_description2::<M>();
    let mut r = Reader::from_str(&xml);
    let mut section = "";
    let mut out: HashMap<&'static str, Vec<(u32, Vec<u32>)>> = HashMap::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let a = attrs(&e);
                match e.name().as_ref() {
                    b"Outputs" => section = "Outputs",
                    b"Derivatives" => section = "Derivatives",
                    b"InitialUnknowns" => section = "InitialUnknowns",
                    // FMI 2.0 indices are value reference + 1 in these files.
                    b"Unknown" => out.entry(section).or_default().push((
                        a["index"].parse::<u32>().unwrap() - 1,
                        vr_list(&a["dependencies"]).iter().map(|i| i - 1).collect(),
                    )),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    out
}

fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(f) if f == '_' || f.is_ascii_alphabetic())
        && c.all(|x| x == '_' || x.is_ascii_alphanumeric())
}

fn check_model<M: Model>() {
    let xml = model_description::<M>();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/fmi3");
    let committed = std::fs::read_to_string(format!("{dir}/{}.xml", M::NAME)).unwrap();
    assert!(
        committed == xml,
        "modelDescription/fmi3/{}.xml is stale: run cargo run --bin write-model-descriptions",
        M::NAME
    );
    let terminals = terminals_and_icons::<M>();
    let committed =
        std::fs::read_to_string(format!("{dir}/{}.terminalsAndIcons.xml", M::NAME)).unwrap();
    assert!(
        committed == terminals,
        "{}.terminalsAndIcons.xml is stale",
        M::NAME
    );

    let p = parse(&xml);
    let vars = M::variables();
    let states = M::me_states();
    let (n, nx, nind) = (
        vars.len() as u32,
        states.len() as u32,
        M::me_indicator_count() as u32,
    );
    assert_eq!(p.root["fmiVersion"], "3.0");
    assert_eq!(p.root["instantiationToken"], M::GUID);
    assert_eq!(p.root["variableNamingConvention"], "structured");
    assert_eq!(p.cosim["modelIdentifier"], M::NAME);
    assert_eq!(p.cosim["hasEventMode"], "true");
    assert_eq!(p.cosim["providesDirectionalDerivatives"], "false");
    assert_eq!(p.cosim["providesAdjointDerivatives"], "false");
    assert_eq!(p.me.is_some(), nx > 0, "ModelExchange iff ME states");
    if let Some(me) = &p.me {
        assert_eq!(me["modelIdentifier"], M::NAME);
        assert_eq!(me["providesDirectionalDerivatives"], "true");
    }
    assert_eq!(
        p.categories,
        ["logEvents", "logStatusWarning", "logStatusError", "logAll"]
    );

    // Value references and names are unique; the lookup table agrees with the XML.
    let by_vr: HashMap<u32, &XmlVar> = p
        .vars
        .iter()
        .map(|v| (v.attrs["valueReference"].parse().unwrap(), v))
        .collect();
    assert_eq!(
        by_vr.len(),
        p.vars.len(),
        "{}: value references unique",
        M::NAME
    );
    let names: HashSet<&str> = p.vars.iter().map(|v| v.attrs["name"].as_str()).collect();
    assert_eq!(names.len(), p.vars.len(), "{}: names unique", M::NAME);
    let by_name: HashMap<&str, u32> = by_vr
        .iter()
        .map(|(vr, v)| (v.attrs["name"].as_str(), *vr))
        .collect();
    let t = table_for(M::GUID).expect("table by GUID");
    assert_eq!(t.vars().len(), p.vars.len());
    for v in t.vars() {
        let x = by_vr[&v.vr];
        assert_eq!(x.attrs["name"], v.name);
        assert_eq!(x.dims, v.dims, "{}", v.name);
        assert_eq!(
            v.dims.iter().product::<usize>(),
            v.elements.len(),
            "{}",
            v.name
        );
        assert_eq!(t.get(v.vr).unwrap().name, v.name);
        for (k, &e) in v.elements.iter().enumerate() {
            let (held, pos) = t.of_core(e).unwrap();
            assert_eq!((held.vr, pos), (v.vr, k));
        }
    }

    // Every model variable is exactly one element of one FMI 3.0 variable, in row-major order
    // under its FMI 2.0 name with the indices taken out.
    let mut seen = vec![0; vars.len()];
    for v in t.vars().iter().filter(|v| v.source == Source::Model) {
        let x = by_vr[&v.vr];
        let first = &vars[v.elements[0] as usize];
        for (k, &e) in v.elements.iter().enumerate() {
            seen[e as usize] += 1;
            let var = &vars[e as usize];
            if v.dims.is_empty() {
                assert_eq!(v.name, var.name);
                continue;
            }
            let (base, idx) = unindexed(var.name);
            assert_eq!(base, v.name, "{} in {}", var.name, v.name);
            let mut rest = k;
            let mut expect = vec![0; v.dims.len()];
            for (l, d) in v.dims.iter().enumerate().rev() {
                expect[l] = rest % d + 1;
                rest /= d;
            }
            assert_eq!(idx, expect, "{} at position {k} of {}", var.name, v.name);
            assert_eq!(
                (
                    var.kind,
                    var.causality,
                    var.variability,
                    var.unit,
                    var.range
                ),
                (
                    first.kind,
                    first.causality,
                    first.variability,
                    first.unit,
                    first.range
                ),
                "{} differs from the first element of {}",
                var.name,
                v.name
            );
        }
        // Type, causality and start values of the XML element.
        let tag = match first.kind {
            Kind::Real => "Float64",
            Kind::Integer if !first.choices.is_empty() => "Enumeration",
            Kind::Integer => "Int32",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        };
        assert_eq!(x.tag, tag, "{}", v.name);
        let causality = match first.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        assert_eq!(x.attrs["causality"], causality, "{}", v.name);
        assert_eq!(
            x.attrs.get("intermediateUpdate").map(String::as_str),
            (first.causality == Causality::Output).then_some("true"),
            "{}: outputs can be read in Intermediate Update Mode",
            v.name
        );
        if first.kind == Kind::String {
            let starts: Vec<&str> = v
                .elements
                .iter()
                .map(|&e| vars[e as usize].start_text)
                .collect();
            assert_eq!(x.string_starts, starts, "{}", v.name);
        } else if first.start.is_some() {
            let xs: Vec<f64> = x.attrs["start"]
                .split_whitespace()
                .map(|s| match s {
                    "true" => 1.0,
                    "false" => 0.0,
                    s => s.parse().unwrap(),
                })
                .collect();
            let want: Vec<f64> = v
                .elements
                .iter()
                .map(|&e| vars[e as usize].start.unwrap())
                .collect();
            assert_eq!(xs, want, "{}", v.name);
        } else {
            assert!(!x.attrs.contains_key("start"), "{}", v.name);
        }
        // Enumerations: the declared type's items are the choices.
        if !first.choices.is_empty() {
            let items = &p.types[&x.attrs["declaredType"]];
            let got: Vec<(i32, &str)> = items
                .iter()
                .map(|i| (i["value"].parse().unwrap(), i["description"].as_str()))
                .collect();
            assert_eq!(got, first.choices, "{}", v.name);
            let item_names: HashSet<&str> = items.iter().map(|i| i["name"].as_str()).collect();
            assert_eq!(item_names.len(), items.len());
            assert!(items.iter().all(|i| is_identifier(&i["name"])), "{items:?}");
        }
    }
    assert!(
        seen.iter().all(|&c| c == 1),
        "{}: every model variable exactly once",
        M::NAME
    );

    // time, states, derivatives, event indicators.
    let independent: Vec<&XmlVar> = p
        .vars
        .iter()
        .filter(|v| v.attrs["causality"] == "independent")
        .collect();
    assert_eq!(independent.len(), 1);
    assert_eq!(independent[0].attrs["name"], "time");
    assert_eq!(
        independent[0].attrs["valueReference"],
        (n + 2 * nx + nind).to_string()
    );
    for (i, st) in states.iter().enumerate() {
        let state_vr = by_name[format!("state.{}", st.name).as_str()];
        assert_eq!(state_vr, n + i as u32);
        let der = by_vr[&by_name[format!("der(state.{})", st.name).as_str()]];
        assert_eq!(der.attrs["valueReference"], (n + nx + i as u32).to_string());
        assert_eq!(der.attrs["derivative"], state_vr.to_string());
    }
    let indicators: Vec<u32> = p
        .vars
        .iter()
        .filter(|v| v.attrs["name"].starts_with("eventIndicator_"))
        .map(|v| v.attrs["valueReference"].parse().unwrap())
        .collect();
    assert_eq!(
        indicators,
        (n + 2 * nx..n + 2 * nx + nind).collect::<Vec<_>>()
    );

    // ModelStructure: the FMI 3.0 order, references to existing variables, and the FMI 2.0
    // dependencies mapped to FMI 3.0 value references (an array: the union over its elements).
    let order = [
        "Output",
        "ContinuousStateDerivative",
        "InitialUnknown",
        "EventIndicator",
    ];
    let ranks: Vec<usize> = p
        .structure
        .iter()
        .map(|(tag, _)| order.iter().position(|o| o == tag).unwrap())
        .collect();
    assert!(ranks.windows(2).all(|w| w[0] <= w[1]), "FMI 3.0 order");
    let mut sections: HashMap<&str, Vec<Unknown>> = HashMap::new();
    for (tag, a) in &p.structure {
        let vr: u32 = a["valueReference"].parse().unwrap();
        assert!(by_vr.contains_key(&vr), "{tag} {vr} is no variable");
        let deps = a.get("dependencies").map(|d| vr_list(d));
        if let Some(d) = &deps {
            assert!(d.iter().all(|x| by_vr.contains_key(x)), "{tag} {vr}: {d:?}");
            assert!(d.windows(2).all(|w| w[0] < w[1]), "{tag} {vr}: ascending");
            assert!(!d.contains(&vr), "{tag} {vr} lists itself");
            if let Some(k) = a.get("dependenciesKind") {
                assert_eq!(k.split_whitespace().count(), d.len());
            }
        }
        sections.entry(tag.as_str()).or_default().push((vr, deps));
    }
    let map =
        |core: &[u32]| -> BTreeSet<u32> { core.iter().map(|&c| t.fmi3_vr(c).unwrap()).collect() };
    let fmi2 = fmi2_structure::<M>();
    for (sec2, sec3) in [
        ("Outputs", "Output"),
        ("Derivatives", "ContinuousStateDerivative"),
        ("InitialUnknowns", "InitialUnknown"),
    ] {
        let mut want: HashMap<u32, BTreeSet<u32>> = HashMap::new();
        for (vr, deps) in fmi2.get(sec2).into_iter().flatten() {
            let own = t.fmi3_vr(*vr).unwrap();
            want.entry(own).or_default().extend(map(deps));
        }
        let got: HashMap<u32, BTreeSet<u32>> = sections
            .get(sec3)
            .into_iter()
            .flatten()
            .map(|(vr, d)| (*vr, d.clone().unwrap().into_iter().collect()))
            .collect();
        assert_eq!(got, want, "{}: {sec3}", M::NAME);
    }
    let outputs: BTreeSet<u32> = t
        .vars()
        .iter()
        .filter(|v| {
            v.source == Source::Model && vars[v.elements[0] as usize].causality == Causality::Output
        })
        .map(|v| v.vr)
        .collect();
    let listed: BTreeSet<u32> = sections["Output"].iter().map(|(vr, _)| *vr).collect();
    assert_eq!(listed, outputs);
    let initial: BTreeSet<u32> = sections["InitialUnknown"]
        .iter()
        .map(|(vr, _)| *vr)
        .collect();
    let mut want = outputs.clone();
    want.extend(n..n + 2 * nx);
    assert_eq!(
        initial, want,
        "InitialUnknowns: outputs, states, derivatives"
    );
    let events: Vec<u32> = sections
        .get("EventIndicator")
        .into_iter()
        .flatten()
        .map(|(vr, _)| *vr)
        .collect();
    assert_eq!(events, indicators);
    for (vr, _) in sections
        .get("ContinuousStateDerivative")
        .into_iter()
        .flatten()
    {
        assert!(by_vr[vr].attrs.contains_key("derivative"));
    }

    // Units: every unit used is defined.
    for v in &p.vars {
        if let Some(u) = v.attrs.get("unit") {
            assert!(p.units.contains(u), "{}: unit {u} not defined", M::NAME);
        }
    }

    // Terminals: every member is a variable; torques flow in when they are inputs.
    let mut r = Reader::from_str(&terminals);
    let mut members = 0;
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) if e.name().as_ref() == b"TerminalMemberVariable" => {
                let a = attrs(&e);
                let name = a["variableName"].as_str();
                let x = by_vr[by_name
                    .get(name)
                    .unwrap_or_else(|| panic!("{name} unknown"))];
                assert!(name.ends_with(&format!(".{}", a["memberName"])));
                let kind = match (a["memberName"].as_str(), x.attrs["causality"].as_str()) {
                    ("tau", "input") => "inflow",
                    ("tau", _) => "outflow",
                    _ => "signal",
                };
                assert_eq!(a["variableKind"], kind, "{name}");
                members += 1;
            }
            _ => {}
        }
    }
    assert!(members >= 4, "{}: a flange terminal", M::NAME);
}

struct Check(Vec<&'static str>);
impl Visit for Check {
    fn model<M: Model>(&mut self) {
        check_model::<M>();
        self.0.push(M::NAME);
    }
}

#[test]
fn every_fmi3_model_description_matches_its_tables() {
    let mut c = Check(Vec::new());
    registry::visit(&mut c);
    assert_eq!(c.0.len(), registry::MODELS.len());
}

/// The arrays the FMI 3.0 descriptions promise: the harmonics, the natural frequencies and
/// the Drivetrain's stage rows (element `[k, j]` of `stage.mesh.k_cos` is the FMI 2.0
/// `stage[k].mesh.k_cos[j]`).
#[test]
fn the_indexed_scalars_are_arrays() {
    use gearfmu::models::drivetrain::Drivetrain;
    use gearfmu::models::gear_stage::GearStage;
    let dims = |guid: &str, name: &str| -> Vec<usize> {
        let t = table_for(guid).unwrap();
        let v = t.vars().iter().find(|v| v.name == name);
        v.unwrap_or_else(|| panic!("no {name}")).dims.clone()
    };
    for name in [
        "mesh.k_cos",
        "mesh.k_sin",
        "te.amplitude",
        "te.order",
        "te.phase",
    ] {
        assert_eq!(dims(GearStage::GUID, name), [8], "{name}");
    }
    assert_eq!(dims(GearStage::GUID, "backlash.phase"), [4]);
    assert_eq!(dims(Drivetrain::GUID, "natural_frequency"), [16]);
    {
        use gearfmu::models::planetary_stage::PlanetaryStage;
        let g = PlanetaryStage::GUID;
        for name in [
            "sunMesh.force",
            "ringMesh.contact",
            "planetMesh.impacts",
            "planet.loadSharing",
            "planet.angle",
            "planet.meshError",
            "sunMesh.te.amplitude",
            "ringMesh.mesh.k_cos",
        ] {
            assert_eq!(dims(g, name), [8], "{name}");
        }
        assert_eq!(dims(g, "natural_frequency"), [19]);
    }
    assert_eq!(dims(Drivetrain::GUID, "stage.force"), [8]);
    assert_eq!(dims(Drivetrain::GUID, "stage.mesh.k_cos"), [8, 8]);
    assert_eq!(dims(Drivetrain::GUID, "shaft.tau_a"), [9]);
    let t = table_for(Drivetrain::GUID).unwrap();
    let k_cos = t
        .vars()
        .iter()
        .find(|v| v.name == "stage.mesh.k_cos")
        .unwrap();
    let vars = Drivetrain::variables();
    assert_eq!(
        vars[k_cos.elements[8 + 2] as usize].name,
        "stage[2].mesh.k_cos[3]"
    );
    assert!(
        t.get(k_cos.elements[1]).is_none(),
        "an element has no vr of its own"
    );
    assert!(table_for("no such GUID").is_none());
}
