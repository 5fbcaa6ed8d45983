//! Runs a scenario on a packaged FMI 3.0 FMU through the `fmi` crate's FMI 3.0 import (a Rust
//! Co-Simulation master) and writes the outputs at every communication point as CSV, like
//! examples/fmi_crate_run.rs does for FMI 2.0.
//!
//! cargo run --release --example fmi3_crate_run -- FMU SCENARIO OUT.csv NAME...
//!
//! The scenario and the output names are the FMI 2.0 names of the model: an indexed name
//! (`te.amplitude[1]`, `stage[2].mesh.k_cos[3]`) is the element of the FMI 3.0 array variable
//! of the name without its indices (`te.amplitude`, `stage.mesh.k_cos`), row-major over its
//! `<Dimension>`s. An array is set whole: the elements the scenario leaves out keep their start
//! values. Integer choices are Enumerations (fmi3SetInt64), other Integers Int32.
//!
//! The sequence is the FMI 2.0 master's: inputs set in the Instantiated state, parameters in
//! Initialization Mode (stop time given, no tolerance), then fmi3DoStep from t = (i-1)*step by
//! step without event mode; the row at t = 0 is read after fmi3ExitInitializationMode.
//!
//! The `fmi` crate's schema (fmi-schema 0.8) reads a strict subset of the FMI 3.0 model
//! description: its Float64 element has no `unit` and no `nominal` attribute (a model
//! description with either fails to load: `UnknownField { name: "FmiFloat64", field: "unit" }`),
//! its BaseUnit spells the ampere and kelvin exponents `a` and `k` where the standard has `A`
//! and `K` (`UnknownField { name: "BaseUnit", field: "A" }`), and it has no `<Enumeration>`
//! variable element (those are dropped). So the FMU is extracted here, the crate's import
//! (`Fmi3Import::new`, which loads the binary, instantiates and calls) is given the model
//! description with those attributes adapted (`for_fmi_schema`; the FMU's files stay as they
//! are, and the import uses none of them), and the variables are read from the FMU's own
//! modelDescription.xml with quick-xml.
#[path = "../tests/common/master.rs"]
#[allow(dead_code)]
mod master;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use quick_xml::events::Event;
use std::collections::HashMap;
use std::io::Write;

/// One FMI 3.0 variable: type element, value reference, causality, element count, start values.
#[derive(Debug, Clone)]
struct Var {
    kind: String,
    vr: u32,
    causality: String,
    dims: Vec<usize>,
    start: Vec<String>,
}

impl Var {
    fn size(&self) -> usize {
        self.dims.iter().product()
    }
}

/// The model variables of modelDescription.xml by name (fixed dimensions only, which is what
/// the gearfmu FMUs have).
fn variables(xml: &str) -> HashMap<String, Var> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = HashMap::new();
    let mut in_vars = false;
    let mut current: Option<(String, Var)> = None;
    loop {
        let ev = reader.read_event().expect("modelDescription.xml");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if tag == "ModelVariables" {
                    in_vars = false;
                } else if let Some((name, var)) = current.take() {
                    if tag == var.kind {
                        out.insert(name, var);
                    } else {
                        current = Some((name, var));
                    }
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let attr = |k: &str| {
            e.attributes()
                .flatten()
                .find(|a| a.key.as_ref() == k.as_bytes())
                .map(|a| a.unescape_value().unwrap().into_owned())
        };
        if tag == "ModelVariables" {
            in_vars = !empty;
        } else if in_vars && tag == "Dimension" {
            let (_, var) = current.as_mut().expect("<Dimension> outside a variable");
            let n = attr("start").expect("only fixed dimensions");
            var.dims.push(n.parse().unwrap());
        } else if in_vars && current.is_none() {
            let var = Var {
                kind: tag.clone(),
                vr: attr("valueReference").unwrap().parse().unwrap(),
                causality: attr("causality").unwrap_or_else(|| "local".into()),
                dims: Vec::new(),
                start: attr("start")
                    .map(|s| s.split_whitespace().map(str::to_string).collect())
                    .unwrap_or_default(),
            };
            let name = attr("name").unwrap();
            if empty {
                out.insert(name, var);
            } else {
                current = Some((name, var));
            }
        }
    }
    out
}

/// (FMI 3.0 variable name, flat row-major element index) of an FMI 2.0 name.
fn element(vars: &HashMap<String, Var>, name2: &str) -> (String, usize) {
    if vars.contains_key(name2) {
        return (name2.to_string(), 0);
    }
    let mut base = String::new();
    let mut idx = Vec::new();
    let mut rest = name2;
    while let Some(open) = rest.find('[') {
        let close = open + rest[open..].find(']').unwrap();
        base.push_str(&rest[..open]);
        idx.push(rest[open + 1..close].parse::<usize>().unwrap() - 1);
        rest = &rest[close + 1..];
    }
    base.push_str(rest);
    let var = vars
        .get(&base)
        .unwrap_or_else(|| panic!("{name2}: no FMI 3.0 variable {base}"));
    assert_eq!(idx.len(), var.dims.len(), "{name2}: indices of {base}");
    let flat = idx.iter().zip(&var.dims).fold(0, |acc, (i, n)| {
        assert!(i < n, "{name2}: index outside {base}");
        acc * n + i
    });
    (base, flat)
}

/// Sets FMI 2.0-named values: every array they touch whole, the other elements at their start.
fn set_values<I: GetSet>(inst: &mut I, vars: &HashMap<String, Var>, values: &[(String, f64)]) {
    let mut arrays: Vec<(String, Vec<f64>)> = Vec::new();
    for (name2, value) in values {
        let (name, i) = element(vars, name2);
        let pos = arrays
            .iter()
            .position(|(n, _)| *n == name)
            .unwrap_or_else(|| {
                let var = &vars[&name];
                let start: Vec<f64> = if var.start.len() == var.size() {
                    var.start
                        .iter()
                        .map(|s| match s.as_str() {
                            "true" => 1.0,
                            "false" => 0.0,
                            s => s.parse().unwrap(),
                        })
                        .collect()
                } else {
                    assert_eq!(var.size(), 1, "{name}: array without start values");
                    vec![0.0]
                };
                arrays.push((name.clone(), start));
                arrays.len() - 1
            });
        arrays[pos].1[i] = *value;
    }
    for (name, vals) in arrays {
        let var = &vars[&name];
        let vr = [var.vr];
        match var.kind.as_str() {
            "Float64" => inst.set_float64(&vr, &vals),
            "Boolean" => {
                let b: Vec<bool> = vals.iter().map(|v| *v != 0.0).collect();
                inst.set_boolean(&vr, &b)
            }
            "Enumeration" => {
                let v: Vec<i64> = vals.iter().map(|v| *v as i64).collect();
                inst.set_int64(&vr, &v)
            }
            "Int32" => {
                let v: Vec<i32> = vals.iter().map(|v| *v as i32).collect();
                inst.set_int32(&vr, &v)
            }
            k => panic!("{name}: {k} not set by the scenarios"),
        }
        .unwrap_or_else(|e| panic!("setting {name}: {e:?}"));
    }
}

/// The model description as fmi-schema 0.8 reads it: Float64 without `unit` and `nominal`,
/// BaseUnit's `A` and `K` as `a` and `k` (descriptive attributes the import does not use).
fn for_fmi_schema(xml: &str) -> String {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut writer = quick_xml::Writer::new(Vec::new());
    loop {
        match reader.read_event().expect("modelDescription.xml") {
            Event::Eof => break,
            Event::Empty(e) => writer.write_event(Event::Empty(adapt(&e))).unwrap(),
            Event::Start(e) => writer.write_event(Event::Start(adapt(&e))).unwrap(),
            ev => writer.write_event(ev).unwrap(),
        }
    }
    String::from_utf8(writer.into_inner()).unwrap()
}

fn adapt(e: &quick_xml::events::BytesStart) -> quick_xml::events::BytesStart<'static> {
    let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let mut out = quick_xml::events::BytesStart::new(tag.clone());
    for a in e.attributes().flatten() {
        let key = a.key.as_ref();
        match (tag.as_str(), key) {
            ("Float64", b"unit" | b"nominal") => {}
            ("BaseUnit", b"A" | b"K") => {
                let lower = key.to_ascii_lowercase();
                out.push_attribute((lower.as_slice(), a.value.as_ref()));
            }
            _ => out.push_attribute(a),
        }
    }
    out.into_owned()
}

/// The FMU extracted into a temporary directory and imported by the `fmi` crate.
fn import(fmu: &str) -> (Fmi3Import, String) {
    let dir = tempfile::Builder::new()
        .prefix("fmi3-crate")
        .tempdir()
        .unwrap();
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{fmu}: {e}"));
    zip::ZipArchive::new(file)
        .expect("FMU archive")
        .extract(dir.path())
        .expect("extract FMU");
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .expect("modelDescription.xml");
    let import = Fmi3Import::new(dir, &for_fmi_schema(&xml)).expect("load FMU");
    (import, xml)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (fmu, scen, out, names) = (&args[1], &args[2], &args[3], &args[4..]);
    let (stop, step, values) = master::scenario(scen);
    let (import, xml) = import(fmu);
    let vars = variables(&xml);
    let (inputs, params): (Vec<_>, Vec<_>) = values
        .into_iter()
        .partition(|(k, _)| vars[&element(&vars, k).0].causality == "input");

    let mut inst = import
        .instantiate_cs("fmi3-crate", false, false, false, false, &[])
        .expect("instantiate");
    set_values(&mut inst, &vars, &inputs);
    inst.enter_initialization_mode(None, 0.0, Some(stop))
        .unwrap();
    set_values(&mut inst, &vars, &params);
    inst.exit_initialization_mode().unwrap();

    // One fmi3GetFloat64 over the arrays and scalars the outputs are elements of.
    let elems: Vec<(String, usize)> = names.iter().map(|n| element(&vars, n)).collect();
    let mut read: Vec<String> = Vec::new();
    for (n, _) in &elems {
        assert_eq!(vars[n].kind, "Float64", "{n}: not Float64");
        if !read.contains(n) {
            read.push(n.clone());
        }
    }
    let vrs: Vec<u32> = read.iter().map(|n| vars[n].vr).collect();
    let mut offset = HashMap::new();
    let mut total = 0;
    for n in &read {
        offset.insert(n.clone(), total);
        total += vars[n].size();
    }
    let pick: Vec<usize> = elems.iter().map(|(n, i)| offset[n] + i).collect();
    let mut vals = vec![0.0; total];

    let mut f = std::io::BufWriter::new(std::fs::File::create(out).unwrap());
    let n = (stop / step).round() as usize;
    for i in 0..=n {
        if i > 0 {
            let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
            inst.do_step(
                (i - 1) as f64 * step,
                step,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .unwrap();
            assert!(
                !(event || terminate || early),
                "fmi3DoStep at step {i}: flags without event mode"
            );
        }
        inst.get_float64(&vrs, &mut vals).unwrap();
        let row: Vec<String> = pick.iter().map(|&k| format!("{:e}", vals[k])).collect();
        writeln!(f, "{},{}", i as f64 * step, row.join(",")).unwrap();
    }
    inst.terminate().unwrap();
}
