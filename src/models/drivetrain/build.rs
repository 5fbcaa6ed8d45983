//! Building the drive from its parameters: the bodies, their degrees of freedom and the
//! connections between them in chain order, and the solver's tolerances.
use super::*;

/// The solver settings of the drive.
pub(super) struct Settings {
    /// Motor start speed \[rad/s\].
    pub w0: f64,
    pub rtol: f64,
    pub max_step: f64,
    /// `startInEquilibrium`.
    pub start_eq: bool,
}

/// The drive of the parameters (`values`, `strings`) at `t0`, validating each and naming the
/// first invalid one, and its solver settings.
pub(super) fn train_from_params(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    inputs: &[InputSignal],
    t0: f64,
) -> Result<(Train, Settings), ModelError> {
    let n_stages = params::in_range(&TABLE, values, vr::N_STAGES, 1.0, MAX_STAGES as f64)?;
    if n_stages.fract() != 0.0 {
        return Err(ModelError::var(
            "n",
            format!("must be an integer, got {n_stages}"),
        ));
    }
    let n_stages = n_stages as usize;
    check_inputs(inputs, t0)?;
    let motor = match params::param(values, vr::MOTOR_MODEL) as i32 {
        1 => Some(Electrics::from_params(&TABLE, values, vr::MOTOR)?.0),
        2 => None,
        m => {
            return Err(ModelError::var(
                "motorModel",
                format!("must be 1 (dq machine) or 2 (none), got {m}"),
            ))
        }
    };
    // The rotor inertia counts with either motor model.
    let j_motor = params::positive(&TABLE, values, vr::MOTOR + 8)?;
    let law = build_law(&TABLE, values, strings, vr::LOAD, true, resources)?;
    let j_load = params::positive(&TABLE, values, vr::LOAD + 5)?;
    let w0 = params::finite(&TABLE, values, vr::W_START)?;
    let rtol = params::in_range(&TABLE, values, vr::RTOL, 1e-14, 0.1)?;
    let max_step = params::positive(&TABLE, values, vr::MAX_STEP)?;
    if max_step < crate::models::mesh::MIN_TIME_SCALE {
        return Err(ModelError::var(
            "maxStep",
            format!(
                "{max_step:e} s is below {:e} s, the time resolution of the model",
                crate::models::mesh::MIN_TIME_SCALE
            ),
        ));
    }
    // Bodies: motor, (pinion, wheel) per stage, load.
    let mut j_body = vec![j_motor];
    let mut meshes = Vec::new();
    let mut radii = Vec::new();
    for i in 1..=n_stages {
        let b = stage_base(i);
        let pos = |v| params::positive(&TABLE, values, v);
        j_body.push(pos(b)?);
        j_body.push(pos(b + 1)?);
        radii.push((pos(b + 2)?, pos(b + 3)?));
        meshes.push(MeshCoupling::from_params(&MeshParams {
            values,
            strings,
            resources,
            table: &TABLE,
            map: mesh_map(i),
        })?);
    }
    j_body.push(j_load);
    let mut shafts = Vec::new();
    for j in 1..=n_stages + 1 {
        shafts.push(ShaftSpec::from_params(
            &TABLE,
            values,
            shaft_base(j),
            true,
            1.0,
        )?);
    }
    let ports = [
        Port::from_params(&TABLE, values, vr::MOTOR_COUPLING, 0, 4)?,
        Port::from_params(&TABLE, values, vr::LOAD_COUPLING, 1, 7)?,
    ];
    let mut held = [InputSignal::default(); N_INPUTS];
    held.copy_from_slice(&inputs[..N_INPUTS]);
    let chain = Chain::connect(&shafts, &j_body, &radii, w0, t0);
    let inv_j = chain.j_dof.iter().map(|j| 1.0 / j).collect();
    let kinks = law.breakpoints().into_iter().filter(|&k| k > t0).collect();
    // A time-varying backlash starts at the start angle 0 and speed of each pinion.
    for (i, m) in meshes.iter_mut().enumerate() {
        m.start(t0, 0.0, chain.w_body[1 + 2 * i]);
        m.prepare_step(t0, t0, &|r| mesh_name(i, r))?;
    }
    let sys = Train {
        n_stages,
        conns: chain.conns,
        j_dof: chain.j_dof,
        inv_j,
        dof_of: chain.dof_of,
        j_body,
        shafts,
        meshes,
        pinion_dof: chain.pinion_dof,
        motor,
        law,
        kinks,
        lines: RefCell::new(chain.lines),
        ports,
        inputs: held,
    };
    let start_eq = params::param(values, vr::START_EQ) != 0.0;
    Ok((
        sys,
        Settings {
            w0,
            rtol,
            max_step,
            start_eq,
        },
    ))
}

/// Degrees of freedom and connections in chain order, with the bodies' start speeds.
struct Chain {
    /// Each body's DOF (bodies: motor, pinion 1, wheel 1, ..., load).
    dof_of: Vec<usize>,
    /// Inertia of each DOF.
    j_dof: Vec<f64>,
    conns: Vec<Conn>,
    /// DOF of each stage's pinion.
    pinion_dof: Vec<usize>,
    /// Start speed of each body: the motor's, carried through the ratios.
    w_body: Vec<f64>,
    /// Wave histories of the wave shafts.
    lines: Vec<WaveHistory>,
}

impl Chain {
    /// Rigid shafts join their end bodies into one DOF; massless and wave shafts and meshes
    /// each add a DOF and a connection.
    fn connect(
        shafts: &[ShaftSpec],
        j_body: &[f64],
        radii: &[(f64, f64)],
        w0: f64,
        t0: f64,
    ) -> Chain {
        let n_stages = radii.len();
        // DOFs and connections in chain order; speeds of the start state.
        let mut dof_of = vec![0usize];
        let mut j_dof = vec![j_body[0]];
        let mut conns = Vec::new();
        let mut pinion_dof = Vec::new();
        let mut w_body = vec![w0];
        let mut lines = Vec::new();
        for b in 0..2 * n_stages + 1 {
            let d = *dof_of.last().expect("motor");
            let w_left = w_body[b];
            let right_j = j_body[b + 1];
            if b % 2 == 0 {
                let s = b / 2;
                let spec = shafts[s];
                w_body.push(w_left);
                match spec.kind {
                    ShaftKind::Rigid => {
                        dof_of.push(d);
                        j_dof[d] += right_j;
                        if b + 1 < 2 * n_stages + 1 {
                            pinion_dof.push(d);
                        }
                        continue;
                    }
                    ShaftKind::Massless { c } => conns.push(Conn::Massless {
                        shaft: s,
                        c,
                        d: spec.d,
                    }),
                    ShaftKind::Wave { td, z, .. } => {
                        let cells = spec.cells.unwrap_or(DEFAULT_WAVE_CELLS).max(8);
                        conns.push(Conn::Wave {
                            shaft: s,
                            line: lines.len(),
                            d: spec.d,
                        });
                        lines.push(WaveHistory::new(z, td, cells, t0, w_left, w_left));
                    }
                }
                if b + 1 < 2 * n_stages + 1 {
                    pinion_dof.push(d + 1);
                }
            } else {
                let stage = b / 2;
                let (rb_a, rb_b) = radii[stage];
                w_body.push(rb_a * w_left / rb_b);
                conns.push(Conn::Mesh { stage, rb_a, rb_b });
            }
            dof_of.push(d + 1);
            j_dof.push(right_j);
        }
        Chain {
            dof_of,
            j_dof,
            conns,
            pinion_dof,
            w_body,
            lines,
        }
    }
}

/// Per-state relative tolerances and nominal magnitudes of the drive `sys` (absolute
/// floors are `rtol*nominal`; unused states are off).
pub(super) fn tolerances(sys: &Train, rtol: f64, w0: f64) -> (State, State) {
    let nd = sys.n_dof();
    let mut rel = State::zeros();
    let mut nominal = State::repeat(1.0);
    let w_nom = sys
        .motor
        .as_ref()
        .map_or(w0.abs().max(1.0), |el| el.w_sync(1.0));
    rel[0] = rtol;
    rel[1] = rtol;
    nominal[1] = w_nom;
    for (k, c) in sys.conns.iter().enumerate() {
        rel[2 + 2 * k] = rtol;
        rel[3 + 2 * k] = rtol;
        let (lq, wq) = match *c {
            Conn::Mesh { stage, rb_a, rb_b } => {
                let m = &sys.meshes[stage];
                let l = m.length_scale(0.0);
                let m_red =
                    crate::physics::reduced_mass(sys.j_dof[k], rb_a, sys.j_dof[k + 1], rb_b);
                (l, l * (m.k_ref() / m_red).sqrt())
            }
            _ => (1e-6, 1e-6 * w_nom),
        };
        nominal[2 + 2 * k] = lq;
        nominal[3 + 2 * k] = wq;
    }
    for i in 2 + 2 * (nd - 1)..PSI {
        nominal[i] = 1.0;
    }
    if let Some(el) = &sys.motor {
        for i in 0..4 {
            rel[PSI + i] = rtol;
            nominal[PSI + i] = el.flux_scale();
        }
    }
    (rel, nominal)
}
