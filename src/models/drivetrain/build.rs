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
    // Bodies: motor, (pinion, wheel) per stage (a planetary stage's input and output
    // members), load.
    let mut j_body = vec![j_motor];
    let mut meshes = Vec::new();
    let mut radii = Vec::new();
    let mut planetary = Vec::new();
    let mut extra = Vec::new();
    let mut kinds = Vec::new();
    for i in 1..=n_stages {
        let b = stage_base(i);
        let pos = |v| params::positive(&TABLE, values, v);
        let mut mesh = MeshCoupling::from_params(&MeshParams {
            values,
            strings,
            resources,
            table: &TABLE,
            map: mesh_map(i),
        })?;
        match params::param(values, planetary_base(i)) {
            1.0 => {
                j_body.push(pos(b)?);
                j_body.push(pos(b + 1)?);
                let (rb_a, rb_b) = (pos(b + 2)?, pos(b + 3)?);
                // The sliding friction's arms and base pitch.
                mesh.bind_radii(rb_a, rb_b);
                radii.push((rb_a, rb_b));
                meshes.push(mesh);
                kinds.push(None);
            }
            2.0 => {
                let planets: usize = planetary.iter().map(|p: &PlanetStage| p.n).sum();
                let (ps, j_in, j_out, mut laws) =
                    super::planetary::from_params(values, strings, resources, i, planets)?;
                j_body.push(j_in);
                j_body.push(j_out);
                radii.push(ps.chain_radii());
                meshes.push(laws.remove(0));
                extra.push(laws);
                kinds.push(Some(planetary.len()));
                planetary.push(ps);
            }
            x => {
                return Err(ModelError::var(
                    TABLE[planetary_base(i) as usize].name,
                    format!("must be 1 (spur stage) or 2 (planetary stage), got {x}"),
                ))
            }
        }
    }
    // The planets' other meshes after the stages' own: planet 1's sun mesh is the stage's,
    // then the sun meshes of planets 2..N and the ring meshes of planets 1..N.
    let mut blocks: Vec<(usize, bool)> = (0..n_stages).map(|i| (i, false)).collect();
    for (ps, laws) in planetary.iter_mut().zip(extra) {
        ps.sun = vec![ps.stage];
        for (j, law) in laws.into_iter().enumerate() {
            let ring = j + 1 >= ps.n;
            if ring {
                ps.ring.push(meshes.len());
            } else {
                ps.sun.push(meshes.len());
            }
            blocks.push((ps.stage, ring));
            meshes.push(law);
        }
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
    let chain = Chain::connect(&shafts, &j_body, &radii, &kinds, w0, t0);
    let inv_j = chain.j_dof.iter().map(|j| 1.0 / j).collect();
    let kinks = law.breakpoints().into_iter().filter(|&k| k > t0).collect();
    // A time-varying backlash starts at the start angle 0 and speed of each pinion (of a
    // planetary stage's meshes: their excitation speeds).
    let mut w_exc: Vec<f64> = (0..meshes.len())
        .map(|i| chain.w_body.get(1 + 2 * i).copied().unwrap_or(0.0))
        .collect();
    for ps in &planetary {
        let (wi, wo) = (
            chain.w_body[1 + 2 * ps.stage],
            chain.w_body[2 + 2 * ps.stage],
        );
        let (ws, wc) = if ps.sun_input { (wi, wo) } else { (wo, wi) };
        let exc = ps.excitations((0.0, ws), (0.0, wc));
        for n in 0..ps.n {
            w_exc[ps.sun[n]] = exc[0].1;
            w_exc[ps.ring[n]] = exc[1].1;
        }
    }
    for (i, m) in meshes.iter_mut().enumerate() {
        m.start(t0, 0.0, w_exc[i]);
        m.prepare_step(t0, t0, &|r| super::planetary::block_name(&blocks, i, r))?;
    }
    let mut sys = Train {
        n_stages,
        conns: chain.conns,
        j_dof: chain.j_dof,
        inv_j,
        dof_of: chain.dof_of,
        j_body,
        shafts,
        meshes,
        blocks,
        planetary,
        pinion_dof: chain.pinion_dof,
        motor,
        law,
        kinks,
        lines: RefCell::new(chain.lines),
        ports,
        inputs: held,
        loss_state: NO_LOSS_STATE,
    };
    sys.loss_state = sys.choose_loss_state();
    check_loss_room(&sys)?;
    check_indicator_budget(&sys)?;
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
        kinds: &[Option<usize>],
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
                conns.push(match kinds[stage] {
                    None => Conn::Mesh { stage, rb_a, rb_b },
                    Some(p) => Conn::Planetary {
                        stage,
                        rb_a,
                        rb_b,
                        p,
                    },
                });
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
pub(super) fn tolerances<const S: usize>(
    sys: &Train,
    rtol: f64,
    w0: f64,
) -> (SVector<f64, S>, SVector<f64, S>) {
    let nd = sys.n_dof();
    let mut rel = SVector::<f64, S>::zeros();
    let mut nominal = SVector::<f64, S>::repeat(1.0);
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
            Conn::Planetary { p, .. } => {
                // sigma = delta_sn + delta_rn: both meshes' scales; each planet's delta_sn
                // the sun mesh's.
                let ps = &sys.planetary[p];
                let (ks, kc) = ps.members(k);
                let (m_s, m_r) = ps.effective_masses(sys.j_dof[ks], sys.j_dof[kc]);
                let (sun, ring) = (&sys.meshes[ps.sun[0]], &sys.meshes[ps.ring[0]]);
                let (ls, lr) = (sun.length_scale(0.0), ring.length_scale(0.0));
                let (ws, wr) = (
                    ls * (sun.k_ref() / m_s).sqrt(),
                    lr * (ring.k_ref() / m_r).sqrt(),
                );
                for n in 0..ps.n {
                    let i = ps.state0 + 2 * n;
                    rel[i] = rtol;
                    rel[i + 1] = rtol;
                    nominal[i] = ls;
                    nominal[i + 1] = ws;
                }
                (ls + lr, ws + wr)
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
    if sys.loss_state < S {
        // loss.energy: relative to the kinetic energy of the drive at its nominal speed,
        // `E = sum_d J_d (r_d w_nom)^2 / 2` (`r_d` the ratio of DOF `d` to the motor).
        let (mut r, mut e) = (1.0, 0.5 * sys.j_dof[0] * w_nom * w_nom);
        for (k, c) in sys.conns.iter().enumerate() {
            if let Conn::Mesh { rb_a, rb_b, .. } | Conn::Planetary { rb_a, rb_b, .. } = *c {
                r *= rb_a / rb_b;
            }
            e += 0.5 * sys.j_dof[k + 1] * (r * w_nom).powi(2);
        }
        rel[sys.loss_state] = rtol;
        nominal[sys.loss_state] = e;
    }
    (rel, nominal)
}

/// Refuses a drive with planetary stages whose states leave no room for `loss.energy`: all
/// 8 stages on flexible shafts, the built-in motor and 8 planets ([`Train::choose_loss_state`]).
fn check_loss_room(sys: &Train) -> Result<(), ModelError> {
    if sys.loss_state != NO_LOSS_STATE && sys.loss_state >= NW {
        let i = sys.meshes.iter().position(|m| m.has_losses()).unwrap_or(0);
        return Err(ModelError::var(
            super::planetary::block_name(&sys.blocks, i, mv::FRICTION_MODEL),
            "mesh losses need a state for loss.energy, and this drive uses all of them (8 stages on flexible shafts, the built-in motor and 8 planets): make a shaft rigid, use fewer planets, or 0",
        ));
    }
    Ok(())
}

/// Refuses a drive whose meshes' event indicators ([`MeshCoupling::indicator_count`]) and
/// the load law's kink do not fit the solver's [`crate::integrator::MAX_INDICATORS`] (the
/// sliding friction's segment events on many planetary meshes), naming the first mesh with
/// sliding friction.
fn check_indicator_budget(sys: &Train) -> Result<(), ModelError> {
    let count: usize = 1 + sys
        .meshes
        .iter()
        .map(|m| m.indicator_count())
        .sum::<usize>();
    if count > crate::integrator::MAX_INDICATORS {
        let i = sys
            .meshes
            .iter()
            .position(|m| m.sliding().is_some())
            .unwrap_or(0);
        return Err(ModelError::var(
            super::planetary::block_name(&sys.blocks, i, mv::FRICTION_MODEL),
            format!("the sliding friction's segment events on {} meshes make {count} event indicators, more than the solver has ({}): use it on fewer meshes, or friction model 1", sys.meshes.len(), crate::integrator::MAX_INDICATORS),
        ));
    }
    Ok(())
}
