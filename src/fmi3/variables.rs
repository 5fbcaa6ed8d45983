//! The FMI 3.0 variable table of a model (placeholder: every variable a scalar; replaced by
//! the table with arrays).
use crate::fmu::registry::{visit, Visit};
use crate::models::{Kind, Model};
use std::collections::HashMap;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Boolean,
    String,
    Enumeration,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Model,
    State,
    Derivative,
    Indicator,
    Time,
}

#[derive(Clone, Debug)]
pub struct Var3 {
    pub name: String,
    pub vr: u32,
    pub ty: Type3,
    pub source: Source,
    pub elements: Vec<u32>,
    pub dims: Vec<usize>,
}

pub struct Table {
    vars: Vec<Var3>,
    by_vr: HashMap<u32, usize>,
}

impl Table {
    pub fn vars(&self) -> &[Var3] {
        &self.vars
    }
    pub fn get(&self, vr: u32) -> Option<&Var3> {
        self.by_vr.get(&vr).map(|&i| &self.vars[i])
    }
}

pub fn table<M: Model>() -> Table {
    let (n, nx, ni) = (
        M::variables().len() as u32,
        M::me_states().len() as u32,
        M::me_indicator_count() as u32,
    );
    let scalar = |name: String, vr: u32, ty, source| Var3 {
        name,
        vr,
        ty,
        source,
        elements: vec![vr],
        dims: vec![],
    };
    let mut vars: Vec<Var3> = M::variables()
        .iter()
        .map(|v| {
            let ty = match v.kind {
                Kind::Real => Type3::Float64,
                Kind::Integer if !v.choices.is_empty() => Type3::Enumeration,
                Kind::Integer => Type3::Int32,
                Kind::Boolean => Type3::Boolean,
                Kind::String => Type3::String,
            };
            scalar(v.name.to_string(), v.vr, ty, Source::Model)
        })
        .collect();
    for (i, s) in M::me_states().iter().enumerate() {
        let i = i as u32;
        vars.push(scalar(
            format!("state.{}", s.name),
            n + i,
            Type3::Float64,
            Source::State,
        ));
        let d = format!("der(state.{})", s.name);
        vars.push(scalar(d, n + nx + i, Type3::Float64, Source::Derivative));
    }
    for i in 0..ni {
        let name = format!("indicator[{}]", i + 1);
        vars.push(scalar(
            name,
            n + 2 * nx + i,
            Type3::Float64,
            Source::Indicator,
        ));
    }
    vars.push(scalar(
        "time".into(),
        n + 2 * nx + ni,
        Type3::Float64,
        Source::Time,
    ));
    let by_vr = vars.iter().enumerate().map(|(i, v)| (v.vr, i)).collect();
    Table { vars, by_vr }
}

pub fn table_for(guid: &str) -> Option<&'static Table> {
    struct All(Vec<(&'static str, Table)>);
    impl Visit for All {
        fn model<M: Model>(&mut self) {
            self.0.push((M::GUID, table::<M>()));
        }
    }
    static TABLES: std::sync::OnceLock<Vec<(&'static str, Table)>> = std::sync::OnceLock::new();
    let all = TABLES.get_or_init(|| {
        let mut a = All(Vec::new());
        visit(&mut a);
        a.0
    });
    all.iter().find(|(g, _)| *g == guid).map(|(_, t)| t)
}
