//! Mesh friction and gear losses on the Drivetrain's planetary stages: the efficiency of the
//! stage at steady load against Willis' closed form (sun in and carrier in), the losses of a
//! rattling stage against PlanetaryStage's (an independent model of the same set, whose
//! energy account closes with every friction model), and the refusals.
use super::friction_tests::{out, steady_powers, torques};
use super::tests::{bare_drive, set};
use super::*;
use crate::models::planetary_stage::PlanetaryStage;

/// PlanetaryStage's start values, and its rows by name.
fn ps_defaults() -> Vec<f64> {
    PlanetaryStage::variables()
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect()
}
fn ps_row(name: &str) -> usize {
    PlanetaryStage::variables()
        .iter()
        .position(|r| r.name == name)
        .unwrap_or_else(|| panic!("no PlanetaryStage variable {name}"))
}
fn ps_set(v: &mut [f64], name: &str, x: f64) {
    v[ps_row(name)] = x;
}

/// A Drivetrain with one planetary stage (3 planets, ring held, PlanetaryStage's default
/// geometry and inertias) between the motor rotor and the driven machine on rigid shafts,
/// `input` 1 sun or 2 carrier on the motor side, and the PlanetaryStage of the same set
/// (the motor rotor's inertia added to the motor-side member's, the driven machine's to the
/// other): every row of its sun and ring mesh blocks (groups A to E) copied into the
/// stage's `stage[1].` and `stage[1].ringMesh.` rows, so that both models have the same mesh
/// laws. `mesh` sets PlanetaryStage's mesh rows (prefixes `sunMesh.`, `ringMesh.`) first.
fn twin(input: f64, rtol: f64, mesh: &dyn Fn(&mut [f64], &str)) -> (Vec<f64>, Vec<f64>) {
    let (j_motor, j_load) = (2e-3, 0.4);
    let mut p = ps_defaults();
    ps_set(&mut p, "N", 3.0);
    for prefix in ["sunMesh.", "ringMesh."] {
        mesh(&mut p, prefix);
    }
    let mut v = bare_drive(1, 0.0);
    set(&mut v, "stage[1].type", 2.0);
    set(&mut v, "stage[1].input", input);
    for (dt, ps) in [
        ("stage[1].N", "N"),
        ("stage[1].z_a", "z_s"),
        ("stage[1].z_b", "z_p"),
        ("stage[1].z_r", "z_r"),
        ("stage[1].geometry.module", "module"),
        ("stage[1].geometry.pressureAngle", "pressureAngle"),
        ("stage[1].geometry.helixAngle", "helixAngle"),
        ("stage[1].J_s", "J_s"),
        ("stage[1].J_c", "J_c"),
        ("stage[1].J_p", "J_p"),
        ("stage[1].m_p", "m_p"),
    ] {
        set(&mut v, dt, p[ps_row(ps)]);
    }
    set(&mut v, "motor.J", j_motor);
    set(&mut v, "load.J", j_load);
    let (motor_side, load_side) = if input == 1.0 {
        ("J_s", "J_c")
    } else {
        ("J_c", "J_s")
    };
    p[ps_row(motor_side)] += j_motor;
    p[ps_row(load_side)] += j_load;
    ps_set(
        &mut p,
        "w_startMember",
        if input == 1.0 { 1.0 } else { 2.0 },
    );
    let mut copied = 0;
    for (block, stage) in [
        ("sunMesh.", "stage[1]."),
        ("ringMesh.", "stage[1].ringMesh."),
    ] {
        for (i, r) in PlanetaryStage::variables().iter().enumerate() {
            let Some(rest) = r.name.strip_prefix(block) else {
                continue;
            };
            if r.causality != crate::models::Causality::Parameter {
                continue;
            }
            let name = format!("{stage}{rest}");
            if let Some(k) = TABLE.iter().position(|t| t.name == name) {
                v[k] = p[i];
                copied += 1;
            }
        }
    }
    assert!(copied > 100, "{copied} mesh rows copied");
    for (name, x) in [("w_start", 40.0), ("rtol", rtol)] {
        set(&mut v, name, x);
        ps_set(&mut p, name, x);
    }
    (v, p)
}

/// Constant stiffness `k`, no transmission error, no backlash, damping `d`, the force pulling
/// as well: a set with an exact steady state under balanced torques.
fn smooth_mesh(v: &mut [f64], prefix: &str, k: f64, d: f64) {
    ps_set(v, &format!("{prefix}mesh.stiffnessModel"), 2.0);
    ps_set(v, &format!("{prefix}mesh.k_mean"), k);
    for j in 1..=8 {
        ps_set(v, &format!("{prefix}mesh.k_cos[{j}]"), 0.0);
        ps_set(v, &format!("{prefix}mesh.k_sin[{j}]"), 0.0);
        ps_set(v, &format!("{prefix}te.amplitude[{j}]"), 0.0);
    }
    ps_set(v, &format!("{prefix}backlash"), 0.0);
    ps_set(v, &format!("{prefix}mesh.d"), d);
    ps_set(v, &format!("{prefix}mesh.noPulling"), 0.0);
}

/// Constant efficiency on the sun meshes (`eta_s` forwards, `eta_s'` backwards) and on the
/// ring meshes (`eta_r`, `eta_r'`), ring held, at steady load. In the carrier frame the
/// planets pass the power of the driving member to the other with `eta_0 = eta_s eta_r`
/// (sun in: the sun drives, the sun mesh's pinion and the ring mesh's pinion, the planet,
/// drive) or `eta_0 = eta_s' eta_r'` (carrier in: the ring drives in the carrier frame, both
/// meshes' wheels drive). Willis: the relative power is `z_r/(z_s + z_r)` of the sun's, so
/// sun in `P_out = P_in (1 - (1 - eta_0) z_r/(z_s + z_r))`, carrier in
/// `P_in = P_out (1 + (1/eta_0 - 1) z_r/(z_s + z_r))`. Loaded with the torque that balances
/// that efficiency, the drive turns steadily after the start transient: the stage's loss
/// power equals `P_in - P_out` and the closed form to 1e-6, `loss.power` is the stage's, and
/// the stage's friction force is its sun meshes' `(1 - eta) F` (sun in).
#[test]
fn planetary_efficiency_follows_willis_at_steady_load() {
    let (eta_s, eta_s_rev, eta_r, eta_r_rev) = (0.97, 0.96, 0.985, 0.975);
    for input in [1.0, 2.0] {
        let (mut v, p) = twin(input, 1e-10, &|p, prefix| {
            smooth_mesh(p, prefix, 5e8, 2000.0)
        });
        let (z_s, z_r) = (p[ps_row("z_s")], p[ps_row("z_r")]);
        for (prefix, e, er) in [
            ("stage[1].", eta_s, eta_s_rev),
            ("stage[1].ringMesh.", eta_r, eta_r_rev),
        ] {
            set(&mut v, &format!("{prefix}mesh.frictionModel"), 1.0);
            set(&mut v, &format!("{prefix}friction.eta"), e);
            set(&mut v, &format!("{prefix}friction.etaReverse"), er);
        }
        set(&mut v, "startInEquilibrium", 1.0);
        let rel = z_r / (z_s + z_r);
        let ratio = 1.0 + z_r / z_s;
        let tau_in = 60.0;
        let (eff, tau_load) = if input == 1.0 {
            let eff = 1.0 - (1.0 - eta_s * eta_r) * rel;
            (eff, -eff * ratio * tau_in)
        } else {
            let eff = 1.0 / (1.0 + (1.0 / (eta_s_rev * eta_r_rev) - 1.0) * rel);
            (eff, -eff * tau_in / ratio)
        };
        let u = torques(tau_in, tau_load);
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        assert!(matches!(d.integ, Integ::Wide(_)));
        // 2 DOFs on rigid shafts: loss.energy in the first unused chain state.
        assert_eq!(d.sys.loss_state, 4);
        let (p_in, p_out) = steady_powers(&mut d, &u, 1000);
        let loss = out(&d, "stage[1].loss.power", &u);
        eprintln!(
            "input {input}: P_in {p_in:.6} W, P_out/P_in {:.9} (Willis {eff:.9}), loss {loss:.6} W, (P_in - P_out)/loss - 1 = {:e}, loss/((1 - eff) P_in) - 1 = {:e}",
            p_out / p_in,
            (p_in - p_out) / loss - 1.0,
            loss / ((1.0 - eff) * p_in) - 1.0
        );
        assert!(((p_in - p_out) / loss - 1.0).abs() < 1e-6, "{loss}");
        assert!((loss / ((1.0 - eff) * p_in) - 1.0).abs() < 1e-6, "{loss}");
        assert_eq!(out(&d, "loss.power", &u), loss);
        assert!(out(&d, "loss.energy", &u) > 0.5 * loss);
        if input == 1.0 {
            let (f, fr) = (
                out(&d, "stage[1].force", &u),
                out(&d, "stage[1].mesh.friction", &u),
            );
            assert!((fr / ((1.0 - eta_s) * f) - 1.0).abs() < 1e-9, "{fr} {f}");
        }
    }
}

/// A rattling stage (phased Fourier stiffness on both mesh kinds, transmission error,
/// backlash, the `noPulling` damping) with sliding friction (constant `mu` on the sun
/// meshes, Benedict–Kelley on the ring meshes, an internal pair) and drag on every member,
/// against the PlanetaryStage of the same set, sun in and carrier in, both at rtol 1e-12
/// over 0.05 s: the speeds and `loss.energy` agree to 1e-9 of their scale, the sum of the
/// sun-mesh forces and `loss.power` (sampled across the friction's jumps and the impacts) to
/// 1e-6. The differences shrink with rtol (at 1e-10 the forces agree to 5e-7): they are the
/// two integrations', not the models'.
#[test]
fn planetary_losses_match_planetary_stage() {
    let mesh = |p: &mut [f64], prefix: &str| {
        ps_set(p, &format!("{prefix}mesh.stiffnessModel"), 2.0);
        ps_set(p, &format!("{prefix}mesh.k_mean"), 4e8);
        ps_set(p, &format!("{prefix}mesh.k_cos[1]"), 5e7);
        ps_set(p, &format!("{prefix}te.amplitude[1]"), 3e-6);
        ps_set(p, &format!("{prefix}backlash"), 4e-5);
        ps_set(p, &format!("{prefix}mesh.frictionModel"), 2.0);
        let bk = prefix == "ringMesh.";
        ps_set(
            p,
            &format!("{prefix}friction.muModel"),
            if bk { 2.0 } else { 1.0 },
        );
        ps_set(p, &format!("{prefix}friction.mu"), 0.06);
        ps_set(p, &format!("{prefix}drag.c_a"), 1e-3);
        ps_set(p, &format!("{prefix}drag.T_a"), 0.05);
        ps_set(p, &format!("{prefix}drag.c_ch_a"), 1e-6);
        ps_set(p, &format!("{prefix}drag.c_b"), 2e-3);
        ps_set(p, &format!("{prefix}drag.T_b"), 0.02);
        ps_set(p, &format!("{prefix}drag.c_ch_b"), 2e-6);
    };
    let limits = [1e-9, 1e-9, 1e-6, 1e-6, 1e-9];
    for input in [1.0, 2.0] {
        let (v, p) = twin(input, 1e-12, &mesh);
        // Loaded near the lossless balance, the transmission error making the teeth rattle.
        let (z_s, z_r) = (p[ps_row("z_s")], p[ps_row("z_r")]);
        let ratio = 1.0 + z_r / z_s;
        let tau_in = 15.0;
        let tau_load = if input == 1.0 {
            -0.98 * ratio * tau_in
        } else {
            -0.98 * tau_in / ratio
        };
        let u = torques(tau_in, tau_load);
        let mut pu = vec![InputSignal::default(); crate::models::planetary_stage::N_INPUTS];
        let (motor_slot, load_slot) = if input == 1.0 { (0, 1) } else { (1, 0) };
        pu[motor_slot].value = tau_in;
        pu[load_slot].value = tau_load;
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        let mut m = PlanetaryStage::initialize(&p, &pu, 0.0, None).unwrap();
        let ps_out = |m: &PlanetaryStage, name: &str| m.output(ps_row(name) as u32, &pu);
        let (motor_w, load_w) = if input == 1.0 {
            ("sun.w", "carrier.w")
        } else {
            ("carrier.w", "sun.w")
        };
        let h = 1e-4;
        let (mut diff, mut f_max, mut impacts) = ([0.0f64; 5], 0.0f64, 0.0);
        for k in 0..500 {
            d.do_step(&u, k as f64 * h, h).unwrap();
            m.do_step(&pu, k as f64 * h, h).unwrap();
            let sun_force: f64 = (1..=3)
                .map(|n| ps_out(&m, &format!("sunMesh.force[{n}]")))
                .sum();
            f_max = f_max.max(sun_force.abs());
            let pairs = [
                (out(&d, "motor.w", &u), ps_out(&m, motor_w)),
                (out(&d, "load.w", &u), ps_out(&m, load_w)),
                (out(&d, "stage[1].force", &u), sun_force),
                (out(&d, "loss.power", &u), ps_out(&m, "loss.power")),
                (out(&d, "loss.energy", &u), ps_out(&m, "loss.energy")),
            ];
            for (w, (a, b)) in diff.iter_mut().zip(pairs) {
                *w = w.max((a - b).abs());
            }
            impacts = ps_out(&m, "sunMesh.impacts[1]");
        }
        let e_loss = out(&d, "loss.energy", &u);
        let w0 = 40.0;
        let scales = [w0, w0, f_max, e_loss / (500.0 * h), e_loss];
        let rel: Vec<f64> = diff.iter().zip(scales).map(|(d, s)| d / s).collect();
        eprintln!(
            "input {input}: loss.energy {e_loss:.6e} J, sun-mesh impacts {impacts}; largest differences / scale (motor w, load w, sun force / its largest, loss.power / its mean, loss.energy / its end value) {rel:?}"
        );
        assert!(impacts > 0.0, "the stage should rattle");
        assert!(e_loss > 0.1);
        for (r, limit) in rel.iter().zip(limits) {
            assert!(*r < limit, "{rel:?}");
        }
    }
}

/// Refusals: Palmgren's contact on a planetary stage (its statics are linear), more event
/// indicators than the solver has (sliding friction on 16 planetary meshes and 7 spur
/// stages), and no state left for `loss.energy`.
#[test]
fn planetary_loss_refusals_name_the_variable() {
    let (mut v, _) = twin(1.0, 1e-10, &|_, _| {});
    set(&mut v, "stage[1].ringMesh.mesh.stiffnessModel", 7.0);
    set(&mut v, "stage[1].ringMesh.mesh.frictionModel", 1.0);
    let e = Drivetrain::initialize(&v, &torques(0.0, 0.0), 0.0, None).unwrap_err();
    assert_eq!(
        e.variable.as_deref(),
        Some("stage[1].ringMesh.mesh.stiffnessModel"),
        "{e}"
    );
    // 8 planets and 7 spur stages, sliding friction everywhere.
    let mut v = bare_drive(8, 1.0);
    let (_, p) = twin(1.0, 1e-10, &|_, _| {});
    set(&mut v, "stage[1].type", 2.0);
    set(&mut v, "stage[1].N", 8.0);
    // 36 + 60 teeth: (z_s + z_r)/8 = 12; small planets, clear of each other.
    set(&mut v, "stage[1].z_a", 36.0);
    set(&mut v, "stage[1].z_b", 12.0);
    set(&mut v, "stage[1].z_r", 60.0);
    set(&mut v, "stage[1].geometry.module", 2e-3);
    for row in ["J_s", "J_c", "J_p", "m_p"] {
        set(&mut v, &format!("stage[1].{row}"), p[ps_row(row)]);
    }
    for i in 1..=8 {
        set(&mut v, &format!("stage[{i}].mesh.frictionModel"), 2.0);
    }
    set(&mut v, "stage[1].ringMesh.mesh.frictionModel", 2.0);
    let e = Drivetrain::initialize(&v, &torques(0.0, 0.0), 0.0, None).unwrap_err();
    assert_eq!(
        e.variable.as_deref(),
        Some("stage[1].mesh.frictionModel"),
        "{e}"
    );
    assert!(e.to_string().contains("event indicators"), "{e}");
    // Efficiency only: it fits the indicators, but the full chain (8 stages on massless
    // shafts), the built-in motor and 8 planets leave no state for loss.energy.
    for i in 1..=8 {
        set(&mut v, &format!("stage[{i}].mesh.frictionModel"), 1.0);
    }
    set(&mut v, "stage[1].ringMesh.mesh.frictionModel", 0.0);
    set(&mut v, "motorModel", 1.0);
    let e = Drivetrain::initialize(&v, &torques(0.0, 0.0), 0.0, None).unwrap_err();
    assert_eq!(
        e.variable.as_deref(),
        Some("stage[1].mesh.frictionModel"),
        "{e}"
    );
    assert!(e.to_string().contains("loss.energy"), "{e}");
    // The same drive with shaft 9 rigid runs, loss.energy in the freed chain state.
    set(&mut v, "shaft[9].shaftModel", 0.0);
    let d = Drivetrain::initialize(&v, &torques(0.0, 0.0), 0.0, None).unwrap();
    assert!(matches!(d.integ, Integ::Wide(_)));
    assert_eq!(d.sys.loss_state, 2 * d.sys.n_dof());
}

/// The seed 000 start-up from rest with stage 1 planetary and sliding friction on its ring
/// meshes and on the spur stage 2: every mesh phase starts at 0, on a friction segment
/// boundary, and rounding moves it back and forth there; the segments' hysteresis
/// (`FRICTION_SEGMENT_BAND`) keeps that from chattering (it stopped the first step with
/// "more than 1000 events at one instant" before).
#[test]
fn start_from_rest_on_a_friction_segment_boundary_does_not_chatter() {
    let mut v = super::tests::defaults();
    for (n, x) in [
        ("stage[1].type", 2.0),
        ("stage[1].N", 2.0),
        ("stage[1].z_r", 179.0),
        ("stage[1].J_s", 0.009367565692915924),
        ("stage[1].J_c", 1.876108424534512),
        ("stage[1].J_p", 0.1876108424534512),
        ("stage[1].m_p", 11.0),
        ("stage[1].ringMesh.mesh.frictionModel", 2.0),
        ("stage[2].mesh.frictionModel", 2.0),
    ] {
        set(&mut v, n, x);
    }
    let u = super::tests::inputs();
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    for k in 0..20 {
        assert_eq!(
            d.do_step(&u, k as f64 * 1e-3, 1e-3).unwrap(),
            StepEnd::Complete
        );
    }
    assert!(out(&d, "loss.energy", &u) > 0.0);
}
