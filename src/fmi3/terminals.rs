//! Writes `terminalsAndIcons/terminalsAndIcons.xml`: one terminal per rotational flange of a
//! model, in the manner of a Modelica `Modelica.Mechanics.Rotational.Interfaces.Flange_a`
//! / `Flange_b` connector, so that an importer can connect flanges as one plug.
//!
//! A flange is a name prefix `P` with the variables `P.phi` and `P.tau` (`flange_a`, `flange`,
//! the Drivetrain's `motor` and `load`). Its members: the angle `phi`, speed `w` and
//! acceleration `a` (potential quantities: `signal`), and the torque `tau`, the flow quantity
//! of the Modelica flange. By the sign conventions of these FMUs (`SIGN_CONVENTIONS.md`) an
//! input `tau` is the torque the outside applies to the component, positive into the FMU
//! (`inflow`), an output `tau` the torque the component applies to the outside, positive out
//! of it (`outflow`): connecting an `outflow` to an `inflow` needs no sign change. Flanges
//! with a transmission-line coupling have a nested terminal `tlm` with the wave `c`, its slope
//! `c_rate` and the impedance `Zc` (signals).
//!
//! The terminals use the `bus` matching rule: members match by name and a member may be
//! missing on one side (a compliant-type FMU such as the Shaft has no `a` at its flanges).
//! The terminal kind names the Modelica flange by the flange's letter: `_b` flanges are
//! `Flange_b`, the others `Flange_a` (the Drivetrain's load flange, its second one, `Flange_b`).
use crate::models::{Causality, Model, Variable};
use quick_xml::escape::escape;
use std::fmt::Write;

/// A flange: its name prefix and its Modelica connector kind.
pub struct Flange {
    pub name: String,
    pub kind: &'static str,
}

/// The flanges of a model, in table order.
pub fn flanges(vars: &[Variable]) -> Vec<Flange> {
    let has = |n: &str| vars.iter().any(|v| v.name == n);
    let mut out: Vec<Flange> = Vec::new();
    for v in vars {
        let Some(prefix) = v.name.strip_suffix(".tau") else {
            continue;
        };
        if !has(&format!("{prefix}.phi")) || out.iter().any(|f| f.name == prefix) {
            continue;
        }
        let b = prefix.ends_with("_b") || (!prefix.ends_with("_a") && !out.is_empty());
        out.push(Flange {
            name: prefix.to_string(),
            kind: if b {
                "Modelica.Mechanics.Rotational.Interfaces.Flange_b"
            } else {
                "Modelica.Mechanics.Rotational.Interfaces.Flange_a"
            },
        });
    }
    out
}

fn member(s: &mut String, indent: &str, v: &Variable, member: &str, kind: &str) {
    let _ = writeln!(
        s,
        "{indent}<TerminalMemberVariable variableName=\"{}\" memberName=\"{member}\" variableKind=\"{kind}\"/>",
        escape(v.name)
    );
}

/// The terminalsAndIcons of model `M`.
pub fn terminals_and_icons<M: Model>() -> String {
    let vars = M::variables();
    let find = |n: String| vars.iter().find(|v| v.name == n);
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str("<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n");
    for f in flanges(vars) {
        let _ = writeln!(
            s,
            "    <Terminal name=\"{}\" matchingRule=\"bus\" terminalKind=\"{}\" description=\"rotational flange {}: angle, speed, acceleration and torque\">",
            escape(&f.name),
            f.kind,
            escape(&f.name)
        );
        for m in ["phi", "w", "a"] {
            if let Some(v) = find(format!("{}.{m}", f.name)) {
                member(&mut s, "      ", v, m, "signal");
            }
        }
        if let Some(v) = find(format!("{}.tau", f.name)) {
            let kind = if v.causality == Causality::Input {
                "inflow"
            } else {
                "outflow"
            };
            member(&mut s, "      ", v, "tau", kind);
        }
        let tlm: Vec<(&Variable, &str)> = ["c", "c_rate", "Zc"]
            .into_iter()
            .filter_map(|m| find(format!("{}.{m}", f.name)).map(|v| (v, m)))
            .collect();
        if !tlm.is_empty() {
            let _ = writeln!(
                s,
                "      <Terminal name=\"tlm\" matchingRule=\"bus\" description=\"transmission-line coupling of {}: arriving wave, its slope, impedance\">",
                escape(&f.name)
            );
            for (v, m) in tlm {
                member(&mut s, "        ", v, m, "signal");
            }
            s.push_str("      </Terminal>\n");
        }
        s.push_str("    </Terminal>\n");
    }
    s.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    s
}

/// The terminalsAndIcons of every model, by name.
pub fn all() -> Vec<(&'static str, String)> {
    struct All(Vec<(&'static str, String)>);
    impl crate::fmu::registry::Visit for All {
        fn model<M: Model>(&mut self) {
            self.0.push((M::NAME, terminals_and_icons::<M>()));
        }
    }
    let mut a = All(Vec::new());
    crate::fmu::registry::visit(&mut a);
    a.0
}
