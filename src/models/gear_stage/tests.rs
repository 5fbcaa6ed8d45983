use super::*;

fn defaults() -> Vec<f64> {
    GearStage::variables()
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect()
}

fn inputs(tau_a: f64, tau_b: f64) -> Vec<InputSignal> {
    vec![
        InputSignal {
            value: tau_a,
            ..Default::default()
        },
        InputSignal {
            value: tau_b,
            ..Default::default()
        },
    ]
}

#[test]
fn table_value_references_are_row_indices_and_names_unique() {
    let t = GearStage::variables();
    assert_eq!(t.len() as u32, vr::COUNT);
    let mut names = std::collections::HashSet::new();
    for (i, v) in t.iter().enumerate() {
        assert_eq!(v.vr as usize, i);
        assert!(names.insert(v.name), "duplicate {}", v.name);
    }
    assert_eq!(t[vr::K_COS as usize].name, "mesh.k_cos[1]");
    assert_eq!(t[vr::TE_PHASE as usize + 7].name, "te.phase[8]");
    assert_eq!(t[vr::MAX_STEP as usize].name, "maxStep");
    assert_eq!(t[vr::RHS_EVALS as usize].name, "solver.rhsEvaluations");
}

#[test]
fn bad_parameters_are_rejected_by_name() {
    let mut v = defaults();
    v[vr::J_A as usize] = -1.0;
    let e = GearStage::initialize(&v, &inputs(0.0, 0.0), 0.0, None).unwrap_err();
    assert_eq!(e.variable.as_deref(), Some("J_a"));
    let mut v = defaults();
    v[vr::CONTACT_RATIO as usize] = 2.0;
    v[vr::STIFFNESS_MODEL as usize] = 3.0;
    let e = GearStage::initialize(&v, &inputs(0.0, 0.0), 0.0, None).unwrap_err();
    assert_eq!(e.variable.as_deref(), Some("mesh.contactRatio"));
    let mut v = defaults();
    v[vr::D as usize] = f64::NAN;
    assert!(GearStage::initialize(&v, &inputs(0.0, 0.0), 0.0, None).is_err());
}

#[test]
fn equilibrium_start_has_no_transient() {
    let mut v = defaults();
    v[vr::START_EQ as usize] = 1.0;
    v[vr::TE_AMPLITUDE as usize] = 0.0;
    v[vr::STIFFNESS_MODEL as usize] = 1.0;
    let tau_a = 79.0;
    let tau_b = -tau_a * defaults::RB_B / defaults::RB_A;
    let u = inputs(tau_a, tau_b);
    let mut m = GearStage::initialize(&v, &u, 0.0, None).unwrap();
    let f0 = tau_a / defaults::RB_A;
    assert!((m.output(vr::FORCE, &u) - f0).abs() < 1e-9 * f0);
    m.do_step(&u, 0.0, 0.05).unwrap();
    assert!(
        (m.output(vr::FORCE, &u) - f0).abs() < 1e-6 * f0,
        "{}",
        m.output(vr::FORCE, &u)
    );
    assert_eq!(m.output(vr::CONTACT, &u), 1.0);
    assert_eq!(m.output(vr::IMPACTS, &u), 0.0);
}
