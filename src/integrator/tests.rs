use super::*;
use nalgebra::Vector2;

/// Undamped oscillator `x'' = -w^2 x`, no events.
struct Osc(f64);
impl System<2> for Osc {
    type Mode = ();
    fn rhs(&self, _: &(), _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(y[1], -self.0 * self.0 * y[0])
    }
    fn indicators(&self, _: &(), _: f64, _: &Vector2<f64>, _: &mut [f64; MAX_INDICATORS]) -> usize {
        0
    }
    fn on_event(&self, _: &(), _: usize, _: f64, _: &mut Vector2<f64>) {}
}

/// Ball under gravity bouncing elastically on the floor `y = 0`: the velocity flips at impact.
struct Ball;
impl System<2> for Ball {
    type Mode = u32;
    fn rhs(&self, _: &u32, _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(y[1], -9.81)
    }
    fn indicators(
        &self,
        _: &u32,
        _: f64,
        y: &Vector2<f64>,
        out: &mut [f64; MAX_INDICATORS],
    ) -> usize {
        out[0] = y[0];
        1
    }
    fn on_event(&self, m: &u32, _: usize, _: f64, y: &mut Vector2<f64>) -> u32 {
        y[1] = y[1].abs();
        y[0] = y[0].abs(); // the event point is just below the floor
        m + 1
    }
}

fn atol2(a: f64) -> Vector2<f64> {
    Vector2::new(a, a)
}

#[test]
fn oscillator_matches_closed_form() {
    let w = 2.0 * std::f64::consts::PI * 50.0;
    let sys = Osc(w);
    let mut it = Integrator::new(
        &sys,
        0.0,
        Vector2::new(1.0, 0.0),
        (),
        atol2(1e-10),
        atol2(1e-12),
        1.0,
    );
    let mut worst: f64 = 0.0;
    for i in 1..=200 {
        let t = i as f64 * 1e-3;
        it.advance(&sys, t, false, HARD_STEP_CAP).unwrap();
        let (y, _) = it.state_at(t);
        worst = worst.max((y[0] - (w * t).cos()).abs());
    }
    assert!(worst < 1e-8, "worst {worst}");
}

#[test]
fn free_running_output_does_not_change_internal_steps() {
    let sys = Osc(300.0);
    let run = |dt: f64| {
        let mut it = Integrator::new(
            &sys,
            0.0,
            Vector2::new(1.0, 0.0),
            (),
            atol2(1e-8),
            atol2(1e-10),
            1.0,
        );
        let n = (0.1 / dt).round() as usize;
        for i in 1..=n {
            it.advance(&sys, i as f64 * dt, false, HARD_STEP_CAP)
                .unwrap();
        }
        (it.state_at(0.1).0, it.stats.steps)
    };
    let (a, sa) = run(1e-5);
    let (b, sb) = run(1e-2);
    // The same internal steps; only the interpolation point differs.
    assert_eq!(sa, sb);
    assert!((a - b).norm() < 1e-12, "{a} vs {b}");
}

#[test]
fn bounce_times_are_located_to_1e12() {
    // From y0 = 1 at rest: first impact at sqrt(2/g), then period 2*sqrt(2/g).
    let sys = Ball;
    let g = 9.81f64;
    let t1 = (2.0 / g).sqrt();
    let mut it = Integrator::new(
        &sys,
        0.0,
        Vector2::new(1.0, 0.0),
        0u32,
        atol2(1e-10),
        atol2(1e-12),
        0.05,
    );
    it.advance(&sys, 10.0, true, HARD_STEP_CAP).unwrap();
    let n = it.mode;
    let expect = ((10.0 - t1) / (2.0 * t1)).floor() as u32 + 1;
    assert_eq!(n, expect);
    // Height at the end is exact for a parabola between exact impacts.
    let tl = t1 + (n - 1) as f64 * 2.0 * t1;
    let dt = 10.0 - tl;
    let v0 = (2.0 * g).sqrt();
    let want = v0 * dt - 0.5 * g * dt * dt;
    assert!((it.y[0] - want).abs() < 1e-9, "{} vs {want}", it.y[0]);
    assert!(it.stats.events as u32 == n);
}

#[test]
fn rollback_restores_mode_and_state_inside_last_step() {
    let sys = Ball;
    let mut it = Integrator::new(
        &sys,
        0.0,
        Vector2::new(1.0, 0.0),
        0u32,
        atol2(1e-10),
        atol2(1e-12),
        0.05,
    );
    it.advance(&sys, 0.3, false, HARD_STEP_CAP).unwrap();
    let t_mid = 0.3;
    let (y, m) = it.state_at(t_mid);
    it.rollback(&sys, t_mid);
    assert_eq!(it.t, t_mid);
    assert_eq!(it.y, y);
    assert_eq!(it.mode, m);
    assert!((y[0] - (1.0 - 0.5 * 9.81 * 0.09)).abs() < 1e-9);
}

#[test]
fn a_budget_stops_at_the_last_accepted_point_and_the_run_can_go_on() {
    let sys = Osc(2.0 * std::f64::consts::PI * 50.0);
    let new = || {
        Integrator::new(
            &sys,
            0.0,
            Vector2::new(1.0, 0.0),
            (),
            atol2(1e-10),
            atol2(1e-12),
            1e-5,
        )
    };
    let mut it = new();
    match it.advance(&sys, 0.01, true, 100) {
        Err(IntegrationError::BudgetExhausted { t, steps }) => {
            assert_eq!(steps, 100);
            assert_eq!(t, it.t);
            assert!(t > 0.0 && t < 0.01);
        }
        other => panic!("expected the budget to run out, got {other:?}"),
    }
    // Continuing from there gives the same end state as one unlimited call.
    it.advance(&sys, 0.01, true, HARD_STEP_CAP).unwrap();
    let mut once = new();
    once.advance(&sys, 0.01, true, HARD_STEP_CAP).unwrap();
    assert!((it.y - once.y).norm() < 1e-9, "{} vs {}", it.y, once.y);
}

#[test]
fn a_step_below_the_time_resolution_is_an_error_not_a_hang() {
    let sys = Osc(1.0);
    // At t = 1e6 s an ulp is 1.2e-10 s: a max_step of 1e-12 s cannot advance time.
    let mut it = Integrator::new(
        &sys,
        1e6,
        Vector2::new(1.0, 0.0),
        (),
        atol2(1e-10),
        atol2(1e-12),
        1e-12,
    );
    let r = it.advance(&sys, 1e6 + 1.0, true, HARD_STEP_CAP);
    assert_eq!(
        r,
        Err(IntegrationError::BelowResolution {
            t: 1e6,
            h: 1e-12,
            limit: StepLimit::MaxStep
        })
    );
    assert!(r.unwrap_err().to_string().contains("maxStep"));
}

#[test]
fn the_step_budget_grows_with_the_work_and_is_capped() {
    assert_eq!(step_budget(1e-3, 1e-4, f64::INFINITY), 10_040);
    assert_eq!(step_budget(1e-3, 1e-4, 1e-4), 14_040);
    assert_eq!(step_budget(1e300, 1e-4, 1e-4), HARD_STEP_CAP);
    assert_eq!(step_budget(1.0, 0.0, f64::INFINITY), HARD_STEP_CAP);
    assert!(!resolvable(1e16, 1.0) && resolvable(1.7e9, 1e-5) && !resolvable(0.5, 1e-308));
}

/// DOP853: the oscillator against its closed form, at the step ends and on the dense output
/// between them, with fewer steps than DOPRI5 at the same tight tolerance.
#[test]
fn dop853_matches_closed_form_with_fewer_steps() {
    let w = 2.0 * std::f64::consts::PI * 50.0;
    let sys = Osc(w);
    let run = |method: Method| {
        let mut it = Integrator::new(
            &sys,
            0.0,
            Vector2::new(1.0, 0.0),
            (),
            atol2(1e-12),
            atol2(1e-14),
            1.0,
        );
        it.method = method;
        let mut worst: f64 = 0.0;
        for i in 1..=300 {
            // Output times off the step grid: answered from the dense output.
            let t = i as f64 * 0.7e-3;
            it.advance(&sys, t, false, HARD_STEP_CAP).unwrap();
            let (y, _) = it.state_at(t);
            worst = worst.max((y[0] - (w * t).cos()).abs());
            worst = worst.max((y[1] + w * (w * t).sin()).abs() / w);
        }
        (worst, it.stats.steps)
    };
    let (err8, steps8) = run(Method::Dop853);
    let (err5, steps5) = run(Method::Dopri5);
    assert!(err8 < 2e-10, "DOP853 error {err8:e}");
    assert!(err5 < 2e-10, "DOPRI5 error {err5:e}");
    assert!(
        3 * steps8 < steps5,
        "DOP853 {steps8} steps, DOPRI5 {steps5}"
    );
}

/// DOP853 with events: the bouncing ball's impact times match the closed form.
#[test]
fn dop853_locates_impacts() {
    let sys = Ball;
    let mut it = Integrator::new(
        &sys,
        0.0,
        Vector2::new(1.0, 0.0),
        0u32,
        atol2(1e-10),
        atol2(1e-12),
        1.0,
    );
    it.method = Method::Dop853;
    it.advance(&sys, 2.0, true, HARD_STEP_CAP).unwrap();
    // Elastic bounces from 1 m: first impact at sqrt(2/g), then every 2 sqrt(2/g).
    let t1 = (2.0 / 9.81f64).sqrt();
    let n = ((2.0 - t1) / (2.0 * t1)).floor() as u32 + 1;
    assert_eq!(it.mode, n);
    let tau = (2.0 - t1) - (n - 1) as f64 * 2.0 * t1; // time since the last impact
    let h = 9.81 * t1 * tau - 0.5 * 9.81 * tau * tau;
    assert!((it.y[0] - h).abs() < 1e-8, "{} vs {h}", it.y[0]);
}
