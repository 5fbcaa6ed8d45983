//! The SUNDIALS peer of scripts/bench (scripts/peer/gear_peer.c, the GearStage equations
//! written again in C) against the FMU model: the same physics, checked before anything is
//! timed. (1) At states along FMU trajectories through every contact state and `noPulling`
//! branch, the peer's force and accelerations equal the FMU's to 1e-10 of their largest
//! value. (2) Whole trajectories of the peer's integrators (with their own rootfinding and
//! restarts) and of the FMU, both at tight tolerance, agree.
mod common;
use common::peer::{self, Case};
use gearfmu::models::gear_stage::{vr, GearStage};
use gearfmu::models::Model;
use std::io::Write;
use std::process::{Command, Stdio};

fn scenario(name: &str) -> String {
    format!("{}/tests/scenarios/{name}.txt", env!("CARGO_MANIFEST_DIR"))
}

/// FMU outputs at every communication point: phi_a, w_a, delta, delta', contact, F, a_a, a_b.
fn fmu_states(c: &Case, rtol: f64, method: f64) -> Vec<[f64; 8]> {
    let mut values = c.values.clone();
    values[vr::RTOL as usize] = rtol;
    values[vr::SOLVER_METHOD as usize] = method;
    let mut m = GearStage::initialize(&values, &c.inputs, 0.0, None).unwrap();
    let (rb_a, rb_b) = (values[vr::RB_A as usize], values[vr::RB_B as usize]);
    let n = (c.stop / c.step).round() as usize;
    let u = &c.inputs;
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..=n {
        if i > 0 {
            m.do_step(u, (i - 1) as f64 * c.step, c.step).unwrap();
        }
        let o = |v| m.output(v, u);
        out.push([
            o(vr::PHI_A),
            o(vr::W_A),
            o(vr::DELTA),
            rb_a * o(vr::W_A) - rb_b * o(vr::W_B),
            o(vr::CONTACT),
            o(vr::FORCE),
            o(vr::A_A),
            o(vr::A_B),
        ]);
    }
    out
}

fn write_params(c: &Case, tag: &str) -> tempfile::TempPath {
    let mut f = tempfile::Builder::new()
        .prefix(tag)
        .suffix(".params")
        .tempfile()
        .unwrap();
    f.write_all(peer::peer_params(c).as_bytes()).unwrap();
    f.into_temp_path()
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |a, x| a.max(x.abs()))
}

/// Peer right-hand side at the FMU's states; returns the (contact, regime) pairs it saw.
fn check_rhs(c: &Case, tag: &str) -> Vec<(i32, i32)> {
    let bin = peer::build_peer();
    let params = write_params(c, tag);
    let states = fmu_states(c, 1e-10, 1.0);
    let mut child = Command::new(&bin)
        .arg("rhs")
        .arg(&params)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = String::new();
    for s in &states {
        input += &format!(
            "{:e} {:e} {:e} {:e} {}\n",
            s[0], s[1], s[2], s[3], s[4] as i32
        );
    }
    // Written from a thread: the peer answers line by line and would block on a full pipe.
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()).unwrap());
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), states.len());
    let f_max = max_abs(states.iter().map(|s| s[5]));
    let aa_max = max_abs(states.iter().map(|s| s[6]));
    let ab_max = max_abs(states.iter().map(|s| s[7]));
    for (i, (s, r)) in states.iter().zip(&rows).enumerate() {
        let t = i as f64 * c.step;
        assert!(
            (r[0] - s[5]).abs() <= 1e-10 * f_max,
            "{tag} t = {t}: force peer {} vs FMU {} (max {f_max})",
            r[0],
            s[5]
        );
        assert!((r[1] - s[6]).abs() <= 1e-10 * aa_max, "{tag} t = {t}: a_a");
        assert!((r[2] - s[7]).abs() <= 1e-10 * ab_max, "{tag} t = {t}: a_b");
    }
    rows.iter().map(|r| (r[5] as i32, r[6] as i32)).collect()
}

#[test]
fn peer_force_and_accelerations_match_the_fmu_to_1e10() {
    let modes_rated = check_rhs(&peer::case(&scenario("seed003_rated")), "rated");
    assert!(
        modes_rated.iter().all(|m| *m == (1, 0)),
        "rated: drive flank, full"
    );
    // Rattle sampled every 10 us: gap, both flanks and the noPulling branches.
    let mut c = peer::case(&scenario("light_rattle"));
    (c.stop, c.step) = (0.05, 1e-5);
    let mut modes = check_rhs(&c, "rattle");
    modes.sort();
    modes.dedup();
    for want in [(0, 0), (1, 0), (-1, 0)] {
        assert!(modes.contains(&want), "rattle visits {want:?}: {modes:?}");
    }
    assert!(
        modes.iter().any(|m| m.1 != 0),
        "rattle visits a limited or clamped noPulling branch: {modes:?}"
    );
}

/// Force at every communication point of a peer run.
fn peer_forces(c: &Case, method: &str, rtol: f64, tag: &str) -> Vec<f64> {
    let bin = peer::build_peer();
    let params = write_params(c, tag);
    let traj = tempfile::NamedTempFile::new().unwrap().into_temp_path();
    let out = Command::new(&bin)
        .args(["run", params.to_str().unwrap(), method])
        .arg(format!("{rtol:e}"))
        .arg(format!("{:e}", c.stop))
        .arg(format!("{:e}", c.step))
        .args(["0", "1"])
        .arg(&traj)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(&traj)
        .unwrap()
        .lines()
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect()
}

#[test]
fn peer_trajectories_match_the_fmu_at_tight_tolerance() {
    for (name, stop, tol) in [("seed003_rated", 0.1, 1e-8), ("light_rattle", 0.05, 1e-6)] {
        let mut c = peer::case(&scenario(name));
        c.stop = stop;
        let fmu: Vec<f64> = fmu_states(&c, 1e-12, 2.0).iter().map(|s| s[5]).collect();
        let f_max = max_abs(fmu.iter().copied());
        for method in ["cvode-adams", "arkode-f78"] {
            let p = peer_forces(&c, method, 1e-12, name);
            assert_eq!(p.len(), fmu.len());
            let err = max_abs(p.iter().zip(&fmu).map(|(a, b)| a - b)) / f_max;
            eprintln!("{name} {method}: max force difference {err:e} of the largest force");
            assert!(
                err < tol,
                "{name} {method}: max force difference {err:e} of the largest force"
            );
        }
    }
}
