//! The FMI 3.0 variable table of a model: what the FMI 3.0 modelDescription declares and what
//! the FMI 3.0 exports read and write, built from the model's (FMI 2.0 style) scalar table.
//!
//! The FMI 2.0 table is flat: every array of the model is a run of indexed scalars
//! (`natural_frequency[1]`, ..., `stage[2].mesh.k_cos[5]`). FMI 3.0 has arrays, so the scalars
//! whose names differ only in their indices become one array variable:
//!
//! * `x[i]` (i = 1..n) becomes the array `x` of dimension `n`
//!   (`natural_frequency`, `mesh.k_cos`, `mesh.k_sin`, `te.amplitude`, `te.order`,
//!   `te.phase`, `backlash.amplitude`, ...).
//! * A row of a structure, `stage[k].field` (k = 1..n), becomes the array `stage.field`:
//!   element `k` of `stage.force` is the FMI 2.0 `stage[k].force`. FMI 3.0 has arrays of
//!   numbers, not of records, so the record index moves to the field, the way a Modelica tool
//!   flattens a record array `stage[n]` with field arrays into `stage.field[n]`. Every field
//!   of a row keeps its own variable, unit, range and causality, as the FMI 2.0 row did.
//! * Both at once, `stage[k].mesh.k_cos[j]`, becomes the two-dimensional `stage.mesh.k_cos`
//!   (`[k, j]`, row-major: the stage first, the harmonic second).
//!
//! A group becomes an array only when it is a full grid (indices `1..n` in every dimension,
//! each once) and its elements agree on everything FMI 3.0 writes once per variable: type,
//! causality, variability, unit, range, choices and description (up to a trailing element
//! number: "cosine coefficient of harmonic 3" is the element of "cosine coefficient of
//! harmonic 1..8"). Otherwise its elements stay scalars under their FMI 2.0 names. The Model
//! Exchange states and derivatives stay scalars (`state.<name>`, `der(state.<name>)`), as the
//! event indicators (`eventIndicator_1` .. `eventIndicator_<nind>`, numbered from 1 like the
//! model's other indexed names) and the independent variable `time`.
//!
//! Value references: a scalar keeps its FMI 2.0 value reference; an array takes the value
//! reference of its first element; states, derivatives, event indicators and `time` follow
//! the model's variables (`N + i`, `N + nx + i`, `N + 2nx + i`, `N + 2nx + nind`).
use crate::fmu::registry::{self, Visit};
use crate::models::{Kind, Model, Variable};
use std::collections::HashMap;

/// FMI 3.0 type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Boolean,
    String,
    /// An Integer with choices (read and written with `fmi3GetInt64`/`fmi3SetInt64`).
    Enumeration,
}

/// What an FMI 3.0 variable stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// Rows of the model's variable table.
    Model,
    /// A Model Exchange continuous state.
    State,
    /// The time derivative of a state.
    Derivative,
    /// A Model Exchange event indicator.
    Indicator,
    /// The independent variable.
    Time,
}

/// One FMI 3.0 variable: a scalar or an array.
#[derive(Clone, Debug)]
pub struct Var3 {
    /// FMI 3 name (an array: without the index, e.g. "natural_frequency").
    pub name: String,
    /// FMI 3 valueReference.
    pub vr: u32,
    pub ty: Type3,
    pub source: Source,
    /// Core value references of the elements, row-major (the FMI 2 vr space: model vr; states
    /// N+i; derivatives N+nx+i; indicators N+2nx+i; time N+2nx+nind); exactly one for a scalar.
    pub elements: Vec<u32>,
    /// Array dimensions (empty for a scalar); product == elements.len().
    pub dims: Vec<usize>,
}

impl Var3 {
    pub fn is_array(&self) -> bool {
        !self.dims.is_empty()
    }
}

/// The FMI 3.0 variables of a model, with lookup by FMI 3.0 and by core value reference.
pub struct Table {
    vars: Vec<Var3>,
    /// FMI 3 value reference -> index into `vars` (`NONE` where there is none).
    by_vr: Vec<u32>,
    /// Core value reference -> (index into `vars`, position among its elements).
    by_core: Vec<(u32, u32)>,
}

const NONE: u32 = u32::MAX;

impl Table {
    /// The variables in modelDescription order: `time`, the model's variables by value
    /// reference, the states, their derivatives, the event indicators.
    pub fn vars(&self) -> &[Var3] {
        &self.vars
    }

    /// The variable with FMI 3.0 value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Var3> {
        match self.by_vr.get(vr as usize) {
            Some(&i) if i != NONE => Some(&self.vars[i as usize]),
            _ => None,
        }
    }

    /// The FMI 3.0 variable holding the core value reference `core`, and the element's
    /// position in it (0 for a scalar).
    pub fn of_core(&self, core: u32) -> Option<(&Var3, usize)> {
        match self.by_core.get(core as usize) {
            Some(&(i, k)) if i != NONE => Some((&self.vars[i as usize], k as usize)),
            _ => None,
        }
    }

    /// The FMI 3.0 value reference of the variable holding core value reference `core`.
    pub fn fmi3_vr(&self, core: u32) -> Option<u32> {
        self.of_core(core).map(|(v, _)| v.vr)
    }

    /// The number of values the variables `vrs` hold together (the `nValues` an
    /// `fmi3Get*`/`fmi3Set*` call must pass for them), or `None` if one is no variable.
    pub fn n_values(&self, vrs: &[u32]) -> Option<usize> {
        vrs.iter()
            .map(|&vr| self.get(vr).map(|v| v.elements.len()))
            .sum()
    }

    fn new(vars: Vec<Var3>) -> Table {
        let top = vars.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let cores = vars
            .iter()
            .flat_map(|v| v.elements.iter())
            .map(|&c| c as usize + 1)
            .max()
            .unwrap_or(0);
        let mut by_vr = vec![NONE; top];
        let mut by_core = vec![(NONE, 0); cores];
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(by_vr[v.vr as usize], NONE, "value reference {} twice", v.vr);
            by_vr[v.vr as usize] = i as u32;
            for (k, &c) in v.elements.iter().enumerate() {
                assert_eq!(by_core[c as usize].0, NONE, "core element {c} twice");
                by_core[c as usize] = (i as u32, k as u32);
            }
        }
        Table {
            vars,
            by_vr,
            by_core,
        }
    }
}

/// The FMI 3.0 type of a model variable.
pub fn type_of(v: &Variable) -> Type3 {
    match v.kind {
        Kind::Real => Type3::Float64,
        Kind::Integer if !v.choices.is_empty() => Type3::Enumeration,
        Kind::Integer => Type3::Int32,
        Kind::Boolean => Type3::Boolean,
        Kind::String => Type3::String,
    }
}

/// A name with its bracketed indices taken out: `stage[2].mesh.k_cos[5]` gives
/// (`stage[].mesh.k_cos[]`, `[2, 5]`). Brackets holding anything but digits stay as they are.
fn split_indices(name: &str) -> (String, Vec<usize>) {
    let mut pattern = String::new();
    let mut idx = Vec::new();
    let mut rest = name;
    while let Some(open) = rest.find('[') {
        pattern.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after.find(']') {
            Some(close) if close > 0 && after[..close].bytes().all(|b| b.is_ascii_digit()) => {
                idx.push(after[..close].parse().unwrap_or(0));
                pattern.push_str("[]");
                rest = &after[close + 1..];
            }
            _ => {
                pattern.push('[');
                rest = after;
            }
        }
    }
    pattern.push_str(rest);
    (pattern, idx)
}

/// A description without its trailing element number `k` ("harmonic 3" -> "harmonic"), or
/// as it is when it does not end in ` k`.
fn stem(description: &str, k: usize) -> &str {
    let suffix = format!(" {k}");
    description
        .strip_suffix(suffix.as_str())
        .unwrap_or(description)
}

/// The description of an array: the common description of its elements, or their common stem
/// followed by the range of the element numbers ("cosine coefficient of harmonic 1..8").
pub fn array_description(vars: &[Variable], v: &Var3) -> String {
    let first = &vars[v.elements[0] as usize];
    let n = *v.dims.last().unwrap_or(&1);
    let base = if type_of(first) == Type3::Enumeration {
        first.description.to_string()
    } else {
        first.full_description()
    };
    let all_equal = v
        .elements
        .iter()
        .all(|&e| vars[e as usize].description == first.description);
    if all_equal {
        return base;
    }
    format!("{} 1..{n}", stem(&base, 1))
}

/// A row of the model's table and the indices in its name.
type Member = (usize, Vec<usize>);

/// Whether the model variables `members` (with their index tuples) form one FMI 3.0 array;
/// its dimensions and its elements in row-major order if so.
fn as_array(vars: &[Variable], members: &[Member]) -> Option<(Vec<usize>, Vec<u32>)> {
    let levels = members[0].1.len();
    if members.len() < 2 || levels == 0 || members.iter().any(|m| m.1.len() != levels) {
        return None;
    }
    let dims: Vec<usize> = (0..levels)
        .map(|l| members.iter().map(|m| m.1[l]).max().unwrap_or(0))
        .collect();
    if members.iter().any(|m| m.1.contains(&0)) || dims.iter().product::<usize>() != members.len() {
        return None;
    }
    let mut grid = vec![None; members.len()];
    for (row, idx) in members {
        let flat = idx
            .iter()
            .zip(&dims)
            .fold(0, |acc, (&i, &d)| acc * d + (i - 1));
        if grid[flat].replace(*row).is_some() {
            return None;
        }
    }
    let rows: Vec<usize> = grid.into_iter().map(|r| r.unwrap()).collect();
    let first = &vars[rows[0]];
    let last_level = levels - 1;
    let same = members.iter().all(|(row, _)| {
        let v = &vars[*row];
        v.kind == first.kind
            && v.causality == first.causality
            && v.variability == first.variability
            && v.unit == first.unit
            && v.range == first.range
            && v.choices == first.choices
    });
    // One description for all, or one numbered by the last index ("... harmonic 3").
    let same_text = members
        .iter()
        .all(|(row, _)| vars[*row].description == first.description);
    let numbered = members.iter().all(|(row, idx)| {
        let d = vars[*row].description;
        let s = stem(d, idx[last_level]);
        s != d && s == stem(first.description, 1)
    });
    let same = same && (same_text || numbered);
    same.then(|| (dims, rows.iter().map(|&r| vars[r].vr).collect()))
}

/// The FMI 3.0 variable table of model `M`.
pub fn table<M: Model>() -> Table {
    let vars = M::variables();
    let n = vars.len() as u32;
    let states = M::me_states();
    let nx = states.len() as u32;
    let nind = M::me_indicator_count() as u32;

    // Groups of rows whose names differ only in their indices, in the order of their first row.
    let mut groups: Vec<(String, Vec<Member>)> = Vec::new();
    let mut by_pattern: HashMap<String, usize> = HashMap::new();
    for (row, v) in vars.iter().enumerate() {
        let (pattern, idx) = split_indices(v.name);
        let g = *by_pattern.entry(pattern.clone()).or_insert_with(|| {
            groups.push((pattern, Vec::new()));
            groups.len() - 1
        });
        groups[g].1.push((row, idx));
    }
    let scalar_names: std::collections::HashSet<&str> = vars.iter().map(|v| v.name).collect();
    let mut model_vars: Vec<Var3> = Vec::new();
    for (pattern, members) in &groups {
        let name = pattern.replace("[]", "");
        let array = as_array(vars, members).filter(|_| !scalar_names.contains(name.as_str()));
        match array {
            Some((dims, elements)) => model_vars.push(Var3 {
                name,
                vr: elements[0],
                ty: type_of(&vars[elements[0] as usize]),
                source: Source::Model,
                elements,
                dims,
            }),
            None => model_vars.extend(members.iter().map(|(row, _)| Var3 {
                name: vars[*row].name.to_string(),
                vr: vars[*row].vr,
                ty: type_of(&vars[*row]),
                source: Source::Model,
                elements: vec![vars[*row].vr],
                dims: Vec::new(),
            })),
        }
    }
    model_vars.sort_by_key(|v| v.vr);

    let scalar = |name: String, vr: u32, source: Source| Var3 {
        name,
        vr,
        ty: Type3::Float64,
        source,
        elements: vec![vr],
        dims: Vec::new(),
    };
    let mut out = vec![scalar("time".into(), n + 2 * nx + nind, Source::Time)];
    out.extend(model_vars);
    for (i, st) in states.iter().enumerate() {
        out.push(scalar(
            format!("state.{}", st.name),
            n + i as u32,
            Source::State,
        ));
    }
    for (i, st) in states.iter().enumerate() {
        out.push(scalar(
            format!("der(state.{})", st.name),
            n + nx + i as u32,
            Source::Derivative,
        ));
    }
    for i in 0..nind {
        out.push(scalar(
            format!("eventIndicator_{}", i + 1),
            n + 2 * nx + i,
            Source::Indicator,
        ));
    }
    Table::new(out)
}

/// The table of the model with this GUID (built once per process).
pub fn table_for(guid: &str) -> Option<Table> {
    // Built per instance, not kept in a static: a static's heap memory would be lost at
    // every unload of the library (a master loading and unloading the FMU in a loop).
    struct Build<'a>(&'a str, Option<Table>);
    impl Visit for Build<'_> {
        fn model<M: Model>(&mut self) {
            if self.1.is_none() && M::GUID == self.0 {
                self.1 = Some(table::<M>());
            }
        }
    }
    let mut b = Build(guid, None);
    registry::visit(&mut b);
    b.1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_indices_takes_out_every_numeric_index() {
        assert_eq!(
            split_indices("stage[2].mesh.k_cos[15]"),
            ("stage[].mesh.k_cos[]".to_string(), vec![2, 15])
        );
        assert_eq!(split_indices("mesh.k"), ("mesh.k".to_string(), vec![]));
        assert_eq!(split_indices("a[x]"), ("a[x]".to_string(), vec![]));
    }

    /// Rows named `names` (Real parameters in `units`, described by `descriptions`) grouped as
    /// [`table`] does; the array's dimensions, if they form one.
    fn grouped(
        names: &[&'static str],
        units: &[&'static str],
        descriptions: &[&'static str],
    ) -> Option<Vec<usize>> {
        use crate::models::table::parameter;
        let vars: Vec<Variable> = names
            .iter()
            .zip(units)
            .zip(descriptions)
            .enumerate()
            .map(|(i, ((n, u), d))| {
                let mut v = parameter(n, Kind::Real, 0.0, u, d);
                v.vr = i as u32;
                v
            })
            .collect();
        let members: Vec<Member> = vars
            .iter()
            .enumerate()
            .map(|(row, v)| (row, split_indices(v.name).1))
            .collect();
        as_array(&vars, &members).map(|(dims, _)| dims)
    }

    #[test]
    fn only_uniform_full_grids_become_arrays() {
        let d = ["h 1", "h 2", "h 1", "h 2"];
        let m = ["m"; 4];
        assert_eq!(
            grouped(
                &["s[1].x[1]", "s[1].x[2]", "s[2].x[1]", "s[2].x[2]"],
                &m,
                &d
            ),
            Some(vec![2, 2])
        );
        // A hole in the grid, an index 0, a second unit, a description that is not the stem:
        // scalars.
        assert_eq!(grouped(&["x[1]", "x[3]"], &m, &["a", "a"]), None);
        assert_eq!(grouped(&["x[0]", "x[1]"], &m, &["a", "a"]), None);
        assert_eq!(grouped(&["x[1]", "x[2]"], &["m", "s"], &["a", "a"]), None);
        assert_eq!(grouped(&["x[1]", "x[2]"], &m, &["a", "b"]), None);
        assert_eq!(grouped(&["x[1]"], &m, &["a"]), None);
    }

    #[test]
    fn stem_drops_only_the_element_number() {
        assert_eq!(stem("harmonic 3", 3), "harmonic");
        assert_eq!(stem("harmonic 13", 3), "harmonic 13");
        assert_eq!(stem("pinion inertia", 1), "pinion inertia");
    }
}
