//! Building the stage from its parameters: the ODE system with its ports, the start state
//! (with `startInEquilibrium` the static equilibrium under the start torques) and the
//! solver's tolerances.
use super::*;

/// The start values and solver settings read with the system.
pub(super) struct Start {
    pub phi0: f64,
    pub w0: f64,
    pub delta_start: f64,
    pub ddelta_start: f64,
    pub rtol: f64,
    pub max_step: f64,
}

/// The mesh system of the parameters, each validated (naming the first invalid one), and
/// the start values.
pub(super) fn mesh_system(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    inputs: &[InputSignal],
) -> Result<(Mesh, Start), ModelError> {
    let j_a = positive(values, vr::J_A)?;
    let j_b = positive(values, vr::J_B)?;
    let rb_a = positive(values, vr::RB_A)?;
    let rb_b = positive(values, vr::RB_B)?;
    let mut mesh = MeshCoupling::from_params(&MeshParams {
        values,
        strings,
        resources,
        table: &TABLE,
        map: MESH_MAP,
    })?;
    mesh.bind_radii(rb_a, rb_b);
    let bearings = build_bearings(values)?;
    let finite = |v| params::finite(&TABLE, values, v);
    let phi0 = finite(vr::PHI_A_START)?;
    let w0 = finite(vr::W_A_START)?;
    let delta_start = finite(vr::DELTA_START)?;
    let ddelta_start = finite(vr::DDELTA_START)?;
    let rtol = positive(values, vr::RTOL)?;
    if !(1e-14..=0.1).contains(&rtol) {
        return Err(ModelError::var(
            "rtol",
            format!("must be in [1e-14, 0.1], got {rtol}"),
        ));
    }
    let max_step = positive(values, vr::MAX_STEP)?;
    if max_step < MIN_TIME_SCALE {
        return Err(ModelError::var(
            "maxStep",
            format!("{max_step:e} s is below {MIN_TIME_SCALE:e} s, the time resolution of the model (every step must advance time measurably)"),
        ));
    }
    params::finite_inputs(&TABLE, inputs)?;
    let ports = [
        Port::from_params(&TABLE, values, vr::COUPLING_A, 0, 2)?,
        Port::from_params(&TABLE, values, vr::COUPLING_B, 1, 5)?,
    ];
    let mut held = [InputSignal::default(); N_INPUTS];
    held.copy_from_slice(&inputs[..N_INPUTS]);
    let sys = Mesh {
        j_a,
        j_b,
        rb_a,
        rb_b,
        mesh,
        inv_m: 1.0 / reduced_mass(j_a, rb_a, j_b, rb_b),
        inv_j_a: 1.0 / j_a,
        inv_j_b: 1.0 / j_b,
        inv_rb_b: 1.0 / rb_b,
        bearings,
        ports,
        inputs: held,
        g_sep: 0.0,
    };
    let start = Start {
        phi0,
        w0,
        delta_start,
        ddelta_start,
        rtol,
        max_step,
    };
    Ok((sys, start))
}

impl Mesh {
    /// The torques the outside applies to pinion and wheel at `t0` with the pinion at `w0`
    /// and the wheel at the kinematic `rb_a*w0/rb_b`: the torque inputs, or `c - Zc*w` of the
    /// TLM ports.
    pub(super) fn start_torques(&self, t0: f64, w0: f64) -> (f64, f64) {
        let w_b = self.rb_a * w0 * self.inv_rb_b;
        (
            self.ports[0].torque(&self.inputs, t0, w0),
            self.ports[1].torque(&self.inputs, t0, w_b),
        )
    }
}

/// The start state `[phi_a, w_a, delta, delta', 0, 0, 0]` and the bearing deflections
/// `[y1, y2]`: the start values, or with `startInEquilibrium` the static equilibrium in the
/// frame that the start torques accelerate as a whole (`delta'' = 0 <=> k(phase0)*g(x) =
/// F_s`), with `y1 = -F_s/c1`, `y2 = F_s/c2` on flexible bearings. The mesh's time-varying
/// backlash starts there too. Refused when the fastest time scale is below
/// [`MIN_TIME_SCALE`] or the state is not finite.
pub(super) fn start_state(
    sys: &mut Mesh,
    values: &[f64],
    start: &Start,
    t0: f64,
) -> Result<(State, [f64; 2]), ModelError> {
    let (phi0, w0) = (start.phi0, start.w0);
    let mut y = State::from([
        phi0,
        w0,
        start.delta_start,
        start.ddelta_start,
        0.0,
        0.0,
        0.0,
    ]);
    sys.mesh.start(t0, phi0, w0);
    sys.mesh.prepare_step(t0, t0, &|m| name(MESH_MAP.vr(m)))?;
    let mut y_bearings = [0.0; 2];
    if param(values, vr::START_EQ) != 0.0 {
        let m_red = 1.0 / sys.inv_m;
        let (tau_a, tau_b) = sys.start_torques(t0, w0);
        let f_s = static_mesh_force(m_red, sys.j_a, sys.rb_a, tau_a, sys.j_b, sys.rb_b, tau_b);
        let (delta, ddelta) = sys.mesh.equilibrium(f_s, t0, y[PHI], y[W]);
        y[DELTA] = delta;
        y[DDELTA] = ddelta;
        if let Some([ba, bb]) = &sys.bearings {
            y_bearings = [-f_s / ba.c, f_s / bb.c];
            // The mesh sees delta + y1 - y2.
            y[DELTA] = delta - (y_bearings[0] - y_bearings[1]);
        }
    }
    let (ts, var) = sys.time_scale(t0, &y);
    if ts < MIN_TIME_SCALE {
        return Err(ModelError::var(
            var,
            format!("makes the fastest time scale of the model {ts:e} s (mesh natural period, damping time constant m_red/d, mesh or TE period at the start speed, J/Zc of a TLM flange), below {MIN_TIME_SCALE:e} s: no solver can follow it"),
        ));
    }
    if !(y.iter().all(|v| v.is_finite()) && y_bearings.iter().all(|v| v.is_finite())) {
        return Err(ModelError::var(
            "delta_start",
            "the start state is not finite (start torques or equilibrium out of range)",
        ));
    }
    Ok((y, y_bearings))
}

/// The scales the tolerances are built from: the static force `F_s` under the start torques,
/// the mesh length scale `L = max(sum |te.amplitude|, F_s/k, 1 um)`, the reference stiffness
/// and the mesh natural frequency `w_n = sqrt(k/m_red)`.
pub(super) struct Scales {
    pub f_s0: f64,
    pub l: f64,
    pub k_ref: f64,
    pub w_n: f64,
}

/// Tolerances of the 7-state system: angles, speeds and energies relative (`rtol`) with an
/// absolute floor of `rtol*nominal`; the mesh deflection and its rate absolute only,
/// `rtol*L` and `rtol*L*w_n`, since `delta` carries the backlash offset and its relative
/// error would not bound the error of the spring deflection `g`. Returns `(nominal, rel,
/// scales)`.
pub(super) fn tolerances(sys: &Mesh, w0: f64, rtol: f64) -> (State, State, Scales) {
    let (tau_a, tau_b) = sys.start_torques(0.0, w0);
    let f_s0 = static_mesh_force(
        1.0 / sys.inv_m,
        sys.j_a,
        sys.rb_a,
        tau_a,
        sys.j_b,
        sys.rb_b,
        tau_b,
    );
    let l = sys.mesh.length_scale(f_s0);
    let k_ref = sys.k_ref();
    let w_n = (k_ref * sys.inv_m).sqrt();
    let (j_a, j_b, rb_a, rb_b) = (sys.j_a, sys.j_b, sys.rb_a, sys.rb_b);
    let e_ref = (0.5 * k_ref * l * l).max(0.5 * (j_a + j_b * (rb_a / rb_b).powi(2)) * w0 * w0);
    let nominal = State::from([1.0, w0.abs().max(1.0), l, l * w_n, e_ref, e_ref, e_ref]);
    let rel = State::from([rtol, rtol, 0.0, 0.0, rtol, rtol, rtol]);
    (
        nominal,
        rel,
        Scales {
            f_s0,
            l,
            k_ref,
            w_n,
        },
    )
}
