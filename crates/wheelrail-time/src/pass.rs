//! One wheel pass: the nonlinear contact coupled to the fitted rail, integrated in time
//! (`docs/model/time_domain.md` §4, §6).

use std::f64::consts::PI;
use std::ops::ControlFlow;

use num_complex::Complex64 as C;
use serde::{Deserialize, Serialize};
use wheelrail::Model;

use crate::creep::{
    CreepInput, CreepOutput, FastsimForm, Friction, Law, LawKind, LawState, Sensitivity,
};
use crate::error::{positive, Error, Result};
use crate::geometry::{CentreDistance, Contact, Kinematics};
use crate::rail::{RailFit, RailStepper};
use crate::roughness::Roughness;

mod output;
mod start;

pub use output::{Energy, Harmonic, History, PassOutput, PassState, Summary};

/// A lateral force pulse on the rail at R (roll–slip perturbation, time_domain.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Kick {
    /// Peak force (N), a half-sine in time.
    pub force_n: f64,
    /// Duration (s).
    pub duration_s: f64,
}

/// Options of a pass (time_domain.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassOptions {
    /// Creep law.
    pub law: LawKind,
    /// Friction; `None`: constant μ of the deck.
    pub friction: Option<Friction>,
    /// Largest time step (s); a ripple's period is divided into whole steps.
    pub step_s: f64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Rail position of the contact at t = 0 (m).
    pub start_x_m: f64,
    /// Highest frequency to resolve (Hz), for the step rule (§4.2).
    pub resolve_hz: f64,
    /// Record every n-th step in the history (≥ 1).
    pub record_every: usize,
    /// Reference distance of the contact kinematics.
    pub centre_distance: CentreDistance,
    /// Newton tolerance on the rail loads, relative to P0 (–).
    pub tolerance: f64,
    /// Most Newton iterations per step.
    pub max_iterations: usize,
    /// Optional perturbation.
    pub kick: Option<Kick>,
    /// Length over which the roughness is faded in from `start_x_m` (raised cosine) (m).
    pub fade_in_m: f64,
    /// How a FASTSIM step is computed (time_domain.md §3.5 f, g; the same scheme, so the
    /// same results to rounding; no effect on the other laws).
    #[serde(default)]
    pub fastsim_form: FastsimForm,
    /// FASTSIM: how a step's contact equations are iterated (time_domain.md §4.1 "Single
    /// evaluation"; no effect on the other laws).
    #[serde(default)]
    pub fastsim_iteration: FastsimIteration,
}

/// How a FASTSIM step is iterated (time_domain.md §4.1 "Single evaluation").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum FastsimIteration {
    /// The chord iteration to the tolerance (the default, ≈ 2.5 evaluations per step).
    #[default]
    Chord,
    /// One evaluation at the predictor; the contact equations solved on the law linearised
    /// there (an approximation, §4.1). With `FastsimForm::Fused` or `Flat` (the default) the
    /// predictor's state is shifted to the solution along the linearised law (§3.5 i; passes
    /// the small-amplitude test, Q′y at 400 Hz 0.15 %); with the other forms the state is the
    /// predictor's (it fails that test in Q′y at 400 Hz, 1.07 %: for large-amplitude runs
    /// only).
    Linearised,
    /// As `Linearised`, then one evaluation at the solution, accepted (2 per step; the
    /// state consistent with the step's input, §4.1).
    Corrected,
}

/// The names [`FastsimIteration::from_name`] accepts (deck key
/// `simulate.fastsim_iteration`), the default first.
pub const FASTSIM_ITERATION_NAMES: &[&str] = &["chord", "linearised", "corrected"];

impl FastsimIteration {
    /// By name ([`FASTSIM_ITERATION_NAMES`]): `chord` (the default), `linearised`,
    /// `corrected` (time_domain.md §4.1 "Single evaluation").
    pub fn from_name(name: &str) -> Result<Self> {
        // the names are those of [`FastsimIteration::name`]: one mapping
        [
            FastsimIteration::Chord,
            FastsimIteration::Linearised,
            FastsimIteration::Corrected,
        ]
        .into_iter()
        .find(|i| i.name() == name)
        .ok_or_else(|| Error::UnknownName {
            what: "FASTSIM iteration",
            name: name.to_string(),
            allowed: "chord, linearised, corrected",
        })
    }

    /// The canonical name (one of [`FASTSIM_ITERATION_NAMES`]).
    pub fn name(&self) -> &'static str {
        match self {
            FastsimIteration::Chord => "chord",
            FastsimIteration::Linearised => "linearised",
            FastsimIteration::Corrected => "corrected",
        }
    }
}

impl Default for PassOptions {
    fn default() -> Self {
        PassOptions {
            law: LawKind::FullSlip { tabulated: true },
            friction: None,
            step_s: 1e-5,
            duration_s: 1.0,
            start_x_m: 0.0,
            resolve_hz: 5000.0,
            record_every: 1,
            centre_distance: CentreDistance::Undeformed,
            tolerance: 1e-7,
            max_iterations: 30,
            kick: None,
            fade_in_m: 0.0,
            fastsim_form: FastsimForm::default(),
            fastsim_iteration: FastsimIteration::Chord,
        }
    }
}

/// A prepared pass: everything that does not change during the run.
#[derive(Debug, Clone)]
pub struct Pass {
    contact: Contact,
    law: Law,
    stepper: RailStepper,
    roughness: Roughness,
    options: PassOptions,
    step_s: f64,
    steps: usize,
    steady: CreepOutput,
    steady_state: LawState,
    f0: [f64; 3],
    steady_kin: Kinematics,
    harmonic: Option<(f64, usize, usize)>,
    keep_loads: bool,
    /// The coupled start on a discrete track (moving_green.md §2.6); `None` on the
    /// continuous track.
    coupled: Option<start::CoupledStart>,
}

fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut m = a;
        for i in 0..3 {
            m[i][k] = b[i];
        }
        *xk = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
            / det;
    }
    Some(x)
}

/// The largest correction of the rail loads from the predictor, relative to P0, that the
/// single evaluation of a FASTSIM step accepts (time_domain.md §4.1 "Single evaluation").
pub const SINGLE_EVALUATION_CORRECTION: f64 = 1e-3;

/// Everything evaluated at one trial load vector.
struct Eval {
    kin: Kinematics,
    p: f64,
    dp: f64,
    xi: [f64; 3],
    d_xi_theta: [f64; 3],
    d_xi_v: [f64; 3],
    out: CreepOutput,
    state: LawState,
    /// The law input and, for the single evaluation's state shift, the law's sensitivity
    /// (time_domain.md §4.1).
    input: CreepInput,
    sens: Option<Sensitivity>,
    loads: [f64; 3],
    u: [f64; 3],
    v: [f64; 3],
}

impl Pass {
    /// Prepare a pass of `model` over `roughness` with the rail `fit` (time_domain.md §4).
    ///
    /// Errors: step too large for `resolve_hz` and the roughness (§4.2), wavelength below 2πa
    /// (§5), invalid options, a hand-made moving fit that fails [`crate::moving::MovingFit::check`],
    /// core errors.
    pub fn new(
        model: &Model,
        fit: &RailFit,
        roughness: Roughness,
        options: PassOptions,
    ) -> Result<Self> {
        let o = options;
        positive("step_s", o.step_s)?;
        positive("duration_s", o.duration_s)?;
        positive("resolve_hz", o.resolve_hz)?;
        positive("tolerance", o.tolerance)?;
        if o.record_every == 0 || o.max_iterations == 0 {
            return Err(Error::InvalidParameter {
                name: "record_every",
                value: 0.0,
                allowed: "≥ 1 (and max_iterations ≥ 1)".into(),
            });
        }
        let contact = Contact::new(model, o.centre_distance)?;
        roughness.check_wavelength(contact.hertz.a_m)?;
        let v = contact.speed_m_s;
        // A profile's sampling may be finer than the contact resolves: its content below
        // 2πa is not a wavelength the point contact can follow (time_domain.md §4.2, §5).
        let lam_floor = match roughness {
            Roughness::Profile(_) => 2.0 * PI * contact.hertz.a_m,
            _ => 0.0,
        };
        let f_max = roughness
            .shortest_wavelength_m()
            .map(|l| v / l.max(lam_floor))
            .unwrap_or(0.0)
            .max(o.resolve_hz);
        let limit = 1.0 / (20.0 * f_max);
        if o.step_s > limit * (1.0 + 1e-12) {
            return Err(Error::StepTooLarge {
                step_s: o.step_s,
                limit_s: limit,
                f_max_hz: f_max,
            });
        }
        // A ripple's period is divided into whole steps (time_domain.md §6).
        let (step_s, harmonic) = match &roughness {
            Roughness::Ripple(r) if r.periods.is_none() => {
                let period = r.wavelength_m / v;
                let per = (period / o.step_s).ceil() as usize;
                let h = period / per as f64;
                let steps = (o.duration_s / h).round() as usize;
                let ramp_steps =
                    ((r.ramp_periods * period - o.start_x_m / v) / h).max(0.0) as usize;
                let avail = steps.saturating_sub(ramp_steps) / per;
                if steps / per == 0 {
                    // The harmonic at V/λ needs one whole period (time_domain.md §6).
                    return Err(Error::InvalidParameter {
                        name: "simulate.duration_s",
                        value: o.duration_s,
                        allowed: format!(
                            "at least one ripple period λ/V = {period:.6e} s (the harmonic at V/λ \
                             is taken over whole periods, time_domain.md §6)"
                        ),
                    });
                }
                let periods = (avail / 2).max(1).min(steps / per);
                (h, Some((1.0 / period, periods, per)))
            }
            _ => (o.step_s, None),
        };
        let steps = (o.duration_s / step_s).round() as usize;
        let friction = o
            .friction
            .unwrap_or(Friction::Constant(model.operating.friction));
        let mut law = Law::new(model, o.law, friction, contact.hertz.g)?;
        law.fastsim_form = o.fastsim_form;
        if let Some(m) = fit.moving.as_deref() {
            m.check()?;
        }
        let mut stepper = RailStepper::new(fit, step_s);
        let steady_kin = contact.kinematics([0.0; 3], 0.0, 0.0);
        let creep = contact.creepages(&steady_kin, [0.0; 3]);
        let input = CreepInput {
            xi: creep.xi,
            load_n: contact.load_n,
            semi_axes_m: [contact.hertz.a_m, contact.hertz.b_m],
        };
        let (steady, steady_state) = law.steady(&input, step_s)?;
        let f0 = contact.rail_loads(contact.load_n, steady.q[1], &steady_kin);
        // A discrete track is driven by the total load (moving_green.md §2.5).
        stepper.set_static_load(f0, v);
        let mut pass = Pass {
            contact,
            law,
            stepper,
            roughness,
            options: o,
            step_s,
            steps,
            steady,
            steady_state,
            f0,
            steady_kin,
            harmonic,
            keep_loads: false,
            coupled: None,
        };
        // A discrete track starts from the coupled steady state at x_start
        // (moving_green.md §2.6).
        pass.coupled = pass.coupled_start(fit)?;
        Ok(pass)
    }

    /// Keep the rail loads of every step in the output (for energy checks).
    pub fn keep_rail_loads(mut self, keep: bool) -> Self {
        self.keep_loads = keep;
        self
    }

    /// Step used (s) and number of steps.
    pub fn step(&self) -> (f64, usize) {
        (self.step_s, self.steps)
    }

    /// The contact data.
    pub fn contact(&self) -> &Contact {
        &self.contact
    }

    /// Steady law output (Q0 etc.).
    pub fn steady(&self) -> &CreepOutput {
        &self.steady
    }

    /// The state at t = 0: static equilibrium, steady creep; on a discrete track the coupled
    /// steady state at the start position (moving_green.md §2.6).
    pub fn start(&self) -> PassState {
        if let Some(s) = &self.coupled {
            return self.coupled_state(s);
        }
        let w0 = self.interface_power(
            &self.steady.q,
            &self.contact.creepages(&self.steady_kin, [0.0; 3]).xi,
        );
        let hs = self.contact.hertz_energy_j(self.contact.delta0_m);
        PassState {
            step: 0,
            rail: self.stepper.rest(),
            law: self.steady_state.clone(),
            f_hist: [[0.0; 3]; 3],
            powers: [w0, w0, 0.0, 0.0, 0.0, 0.0, self.steady.slip_power_w],
            energy: Energy::default(),
            hertz_start_j: hs,
            hertz_last_j: hs,
            history: History::default(),
            acc: [C::new(0.0, 0.0); 11],
            stats: [0.0, 0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY],
            loads: if self.keep_loads {
                Some(vec![[0.0; 3]])
            } else {
                None
            },
        }
    }

    fn interface_power(&self, q: &[f64; 3], xi: &[f64; 3]) -> f64 {
        -self.contact.speed_m_s * (q[0] * xi[0] + q[1] * xi[1] + q[2] * xi[2])
    }

    fn kick_at(&self, t: f64) -> f64 {
        match self.options.kick {
            Some(k) if t >= 0.0 && t <= k.duration_s => k.force_n * (PI * t / k.duration_s).sin(),
            _ => 0.0,
        }
    }

    /// Evaluate the contact at trial loads f (time_domain.md §4.1), with the law, or with
    /// the law linearised at the evaluation `lin` (the state then `LawState::None`: the
    /// state of `lin` is the step's).
    #[allow(clippy::too_many_arguments)]
    fn eval(
        &self,
        st: &PassState,
        free: &crate::rail::FreeResponse,
        f: [f64; 3],
        rough: (f64, f64),
        kick: f64,
        jacobian: bool,
        lin: Option<&Eval>,
        sensitivity: bool,
    ) -> Result<Eval> {
        let g = &free.compliance;
        let gv = &free.admittance;
        let mut u = free.u;
        let mut v = free.v;
        for i in 0..3 {
            for j in 0..3 {
                u[i] += g[i][j] * f[j];
                v[i] += gv[i][j] * f[j];
            }
        }
        let kin = self.contact.kinematics(u, rough.0, rough.1);
        let (p, dp) = self.contact.normal_force(kin.delta_m);
        let creep = self.contact.creepages(&kin, v);
        let input = self.contact.creep_input(p, creep.xi);
        let (out, state, sens) = match lin {
            None => self
                .law
                .evaluate_with(&st.law, &input, self.step_s, jacobian, sensitivity)?,
            Some(e0) => {
                // The law linearised at the predictor's evaluation e0 (§4.1 "Single
                // evaluation"): Q = Q0 + ∂Q/∂ξ (ξ − ξ0) + ∂Q/∂P (P − P0), its state.
                let mut out = e0.out;
                for r in 0..3 {
                    out.q[r] += (0..3)
                        .map(|c| e0.out.d_xi[r][c] * (creep.xi[c] - e0.xi[c]))
                        .sum::<f64>()
                        + e0.out.d_load[r] * (p - e0.p);
                }
                // the state is e0's, moved in by the caller when the step is accepted
                (out, LawState::None, None)
            }
        };
        let mut loads = self.contact.rail_loads(p, out.q[1], &kin);
        loads[0] += kick;
        Ok(Eval {
            kin,
            p,
            dp,
            xi: creep.xi,
            d_xi_theta: creep.d_theta_n,
            d_xi_v: creep.d_velocity,
            out,
            state,
            input,
            sens,
            loads,
            u,
            v,
        })
    }

    /// Jacobian of the residual r(f) = f − (loads(f) − F0) (time_domain.md §4.1).
    fn jacobian(&self, e: &Eval, free: &crate::rail::FreeResponse) -> [[f64; 3]; 3] {
        let kin = &e.kin;
        let (s, c) = kin.a_rad.sin_cos();
        let rp = self.contact.rho_m;
        // d/du of P, a, Q_y; d/dv of Q_y.
        let dp_du: [f64; 3] = kin.d_delta.map(|x| e.dp * x);
        let da_du = kin.d_a;
        let mut dq_du = [0.0; 3];
        for j in 0..3 {
            let mut acc = e.out.d_load[1] * dp_du[j];
            for i in 0..3 {
                acc += e.out.d_xi[1][i] * e.d_xi_theta[i] * da_du[j];
            }
            dq_du[j] = acc;
        }
        let dq_dv: [f64; 3] = e.d_xi_v.map(|x| e.out.d_xi[1][1] * x);
        let (p, qy) = (e.p, e.out.q[1]);
        let t = -p * s - qy * c;
        let n = p * c - qy * s;
        let [ay, az] = kin.point_m;
        let mut dl_du = [[0.0; 3]; 3];
        let mut dl_dv = [[0.0; 3]; 3];
        for j in 0..3 {
            let dt = -s * dp_du[j] - c * dq_du[j] + (-p * c + qy * s) * da_du[j];
            let dn = c * dp_du[j] - s * dq_du[j] + (-p * s - qy * c) * da_du[j];
            let mut day = rp * c * da_du[j];
            let mut daz = -rp * s * da_du[j];
            if j == 2 {
                day += kin.d_point_dphi[0];
                daz += kin.d_point_dphi[1];
            }
            dl_du[0][j] = dt;
            dl_du[1][j] = dn;
            dl_du[2][j] = az * dt + ay * dn + t * daz + n * day;
            let dtv = -c * dq_dv[j];
            let dnv = -s * dq_dv[j];
            dl_dv[0][j] = dtv;
            dl_dv[1][j] = dnv;
            dl_dv[2][j] = az * dtv + ay * dnv;
        }
        let g = &free.compliance;
        let gv = &free.admittance;
        let mut jr = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let mut acc = if i == j { 1.0 } else { 0.0 };
                for k in 0..3 {
                    acc -= dl_du[i][k] * g[k][j] + dl_dv[i][k] * gv[k][j];
                }
                jr[i][j] = acc;
            }
        }
        jr
    }

    /// The step solved with the law linearised at the predictor's evaluation `e0` at loads
    /// `f0` (time_domain.md §4.1 "Single evaluation"): Newton on the contact equations
    /// with the chord matrix of `e0`; `None` (the caller iterates with the law) if the
    /// contact is lost at either end, the correction of the loads exceeds
    /// [`SINGLE_EVALUATION_CORRECTION`] P0, or it does not converge in `max_iterations`.
    #[allow(clippy::too_many_arguments)]
    fn solve_linearised(
        &self,
        st: &PassState,
        free: &crate::rail::FreeResponse,
        e0: &Eval,
        f0: [f64; 3],
        rough: (f64, f64),
        kick: f64,
        tol: f64,
    ) -> Result<Option<([f64; 3], Eval)>> {
        if e0.p <= 0.0 {
            return Ok(None);
        }
        let scale = [1.0, 1.0, 1.0 / self.contact.rho_m];
        let jr = self.jacobian(e0, free);
        let limit = SINGLE_EVALUATION_CORRECTION * self.contact.load_n;
        let mut f = f0;
        let mut e = None;
        for _ in 0..self.options.max_iterations {
            let ek = match &e {
                None => e0,
                Some(ek) => ek,
            };
            let r = [0, 1, 2].map(|i| f[i] - (ek.loads[i] - self.f0[i]));
            let rn = (0..3).map(|i| (r[i] * scale[i]).abs()).fold(0.0, f64::max);
            if e.is_some() && rn <= tol {
                return Ok(e.map(|e| (f, e)));
            }
            let Some(d) = solve3(jr, r) else {
                return Ok(None);
            };
            for i in 0..3 {
                f[i] -= d[i];
            }
            let moved = (0..3)
                .map(|i| ((f[i] - f0[i]) * scale[i]).abs())
                .fold(0.0, f64::max);
            if moved.is_nan() || moved > limit {
                return Ok(None);
            }
            let el = self.eval(st, free, f, rough, kick, false, Some(e0), false)?;
            if el.p <= 0.0 {
                return Ok(None);
            }
            e = Some(el);
        }
        Ok(None)
    }

    /// Advance `st` by up to `n` steps (time_domain.md §4.1). The callback gets the fraction
    /// done after every 1000 steps and may stop the run ([`Error::Interrupted`]).
    pub fn advance(
        &self,
        st: &mut PassState,
        n: usize,
        progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
    ) -> Result<()> {
        let h = self.step_s;
        let v = self.contact.speed_m_s;
        let p0 = self.contact.load_n;
        let tol = self.options.tolerance * p0;
        let end = (st.step + n).min(self.steps);
        let first = st.step;
        // FASTSIM: chord iteration (the Jacobian of the first iteration of a step is reused,
        // time_domain.md §3.5 c); the other laws: Newton.
        let chord = matches!(self.options.law, LawKind::Fastsim { .. });
        while st.step < end {
            let k = st.step;
            let t1 = (k + 1) as f64 * h;
            let x1 = self.options.start_x_m + v * t1;
            let rs = self.roughness_at(x1);
            let kick = self.kick_at(t1);
            let f_n = st.f_hist[2];
            let x_n = self.options.start_x_m + v * k as f64 * h;
            let free = self.stepper.free_at(&st.rail, f_n, x_n, x1);
            let mut f = if k >= 2 {
                let [a, b, c] = st.f_hist;
                [0, 1, 2].map(|i| 3.0 * c[i] - 3.0 * b[i] + a[i])
            } else {
                f_n
            };
            let mut it = 0;
            let mut jr = [[0.0; 3]; 3];
            let scale = [1.0, 1.0, 1.0 / self.contact.rho_m];
            let rough = (rs.displacement_m, rs.rotation_rad);
            let iteration = self.options.fastsim_iteration;
            let single = chord && k >= 2 && iteration != FastsimIteration::Chord;
            let e = loop {
                let want_jac = !chord || it == 0;
                let want_sens = single && it == 0 && iteration == FastsimIteration::Linearised;
                let e = self.eval(st, &free, f, rough, kick, want_jac, None, want_sens)?;
                let r = [0, 1, 2].map(|i| f[i] - (e.loads[i] - self.f0[i]));
                let rn = (0..3).map(|i| (r[i] * scale[i]).abs()).fold(0.0, f64::max);
                it += 1;
                if rn <= tol {
                    break e;
                }
                if single && it == 1 {
                    if let Some((fl, mut el)) =
                        self.solve_linearised(st, &free, &e, f, rough, kick, tol)?
                    {
                        f = fl;
                        if iteration == FastsimIteration::Corrected {
                            it += 1;
                            break self.eval(st, &free, f, rough, kick, false, None, false)?;
                        }
                        // The predictor's state, moved to the solution along the linearised
                        // law where the form gives its sensitivity (§3.5 i, §4.1).
                        el.state = match &e.sens {
                            Some(sens) => self.law.shift_state(e.state, sens, &el.input),
                            None => e.state,
                        };
                        break el;
                    }
                }
                if it >= self.options.max_iterations || !rn.is_finite() {
                    return Err(Error::NoConvergence {
                        time_s: t1,
                        iterations: it,
                        residual_n: rn,
                    });
                }
                if want_jac {
                    jr = self.jacobian(&e, &free);
                }
                let d = solve3(jr, r).ok_or(Error::NoConvergence {
                    time_s: t1,
                    iterations: it,
                    residual_n: rn,
                })?;
                for i in 0..3 {
                    f[i] -= d[i];
                }
                // an iterate not committed: its state's arrays are reused by the next
                // evaluation (time_domain.md §3.5 n, r; this call made it)
                self.law.recycle(e.state);
            };
            let pgeo = self.contact.geometric_power(&e.kin, e.p, e.u, e.v);
            // Commit.
            self.stepper.commit_at(&mut st.rail, f_n, f, &free);
            // the replaced state's arrays are reused by the next step (time_domain.md §3.5
            // n) when this call made it (not a state handed in, which may have been changed)
            let old = std::mem::replace(&mut st.law, e.state);
            if k > first {
                self.law.recycle(old);
            }
            st.f_hist = [st.f_hist[1], st.f_hist[2], f];
            st.step += 1;
            // Energy (§4.3), trapezoid.
            let q = e.out.q;
            let xi0y = self.contact.creepage0[1];
            let phi = e.u[2];
            let dd = self.contact.d_delta_d_ripple(&e.kin, phi, rs.rotation_rad);
            let rdot = v * (dd[0] * rs.d_displacement + dd[1] * rs.d_rotation_per_m);
            let ftot = [0, 1, 2].map(|i| self.f0[i] + f[i]);
            // On a discrete track the wheel also rides the deflected rail: −V F·∂u/∂x
            // (moving_green.md §2.5); zero on the continuous track.
            let pconv = self
                .stepper
                .slope_at(&st.rail, x1)
                .map(|d| -v * (ftot[0] * d[0] + ftot[1] * d[1] + ftot[2] * d[2]))
                .unwrap_or(0.0);
            let drive = -v * (q[0] * e.xi[0] + q[1] * xi0y + q[2] * e.xi[2]) + e.p * rdot + pconv;
            let w = self.interface_power(&q, &e.xi);
            let prail = ftot[0] * e.v[0] + ftot[1] * e.v[1] + ftot[2] * e.v[2];
            let pkick = kick * e.v[0];
            let pfl = f[0] * e.v[0] + f[1] * e.v[1] + f[2] * e.v[2];
            let new = [drive, w, prail, pkick, pfl, pgeo, e.out.slip_power_w];
            let en = &mut st.energy;
            let old = st.powers;
            let trap = |a: f64, b: f64| 0.5 * h * (a + b);
            en.drive_j += trap(old[0], new[0]);
            en.friction_j += trap(old[1], new[1]);
            en.rail_j += trap(old[2], new[2]);
            en.kick_j += trap(old[3], new[3]);
            en.rail_fluctuation_j += trap(old[4], new[4]);
            en.geometric_j += trap(old[5], new[5]);
            en.slip_j += trap(old[6], new[6]);
            st.powers = new;
            let uh = self.contact.hertz_energy_j(e.kin.delta_m);
            st.hertz_last_j = uh;
            st.energy.hertz_change_j = uh - st.hertz_start_j;
            // Statistics.
            if e.p <= 0.0 {
                st.stats[0] += 1.0;
            }
            st.stats[1] += e.out.slip_fraction;
            st.stats[2] += it as f64;
            st.stats[3] = st.stats[3].min(e.p);
            st.stats[4] = st.stats[4].max(e.p);
            if let Some(l) = st.loads.as_mut() {
                l.push(f);
            }
            let r_theta = self.contact.rho_m * e.kin.theta_rad;
            let offset = self.contact.material_offset_m(&e.kin, phi, rs.rotation_rad);
            // Harmonic: the last `periods` whole periods (§6).
            if let Some((fr, periods, per)) = self.harmonic {
                let first = self.steps.saturating_sub(periods * per);
                if st.step > first {
                    let ph = C::from_polar(1.0, -2.0 * PI * fr * t1);
                    let s0 = &self.steady.q;
                    let vals = [
                        e.p - p0,
                        q[0] - s0[0],
                        q[1] - s0[1],
                        q[2] - s0[2],
                        r_theta,
                        w,
                        e.u[0],
                        e.u[1],
                        e.u[2],
                        e.out.slip_power_w,
                        offset,
                    ];
                    for (a, x) in st.acc.iter_mut().zip(vals) {
                        *a += ph * x;
                    }
                }
            }
            if st.step % self.options.record_every == 0 || st.step == self.steps {
                let hs = &mut st.history;
                hs.time_s.push(t1);
                hs.x_m.push(x1);
                hs.p_n.push(e.p);
                hs.qx_n.push(q[0]);
                hs.qy_n.push(q[1]);
                hs.mz_nm.push(q[2]);
                hs.xi_x.push(e.xi[0]);
                hs.xi_y.push(e.xi[1]);
                hs.xi_s_per_m.push(e.xi[2]);
                hs.slip_fraction.push(e.out.slip_fraction);
                hs.w2_m.push(e.u[0]);
                hs.w3_m.push(e.u[1]);
                hs.phi_rad.push(e.u[2]);
                hs.r_theta_m.push(r_theta);
                hs.wear_offset_m.push(offset);
                hs.w_w.push(w);
                hs.w_slip_w.push(e.out.slip_power_w);
            }
            if st.step % 1000 == 0 {
                if let ControlFlow::Break(()) = progress(st.step as f64 / self.steps as f64) {
                    return Err(Error::Interrupted {
                        done: st.step,
                        total: self.steps,
                    });
                }
            }
        }
        Ok(())
    }

    /// The roughness at rail position x (m), faded in over `fade_in_m` from `start_x_m`
    /// (raised cosine, time_domain.md §5).
    fn roughness_at(&self, x1: f64) -> crate::roughness::Sample {
        let mut rs = self.roughness.at(x1);
        let fade = self.options.fade_in_m;
        if fade > 0.0 {
            let s = x1 - self.options.start_x_m;
            if s < fade {
                let u = PI * s.max(0.0) / fade;
                let (e, de) = (0.5 * (1.0 - u.cos()), 0.5 * PI / fade * u.sin());
                rs.d_displacement = e * rs.d_displacement + de * rs.displacement_m;
                rs.d_rotation_per_m = e * rs.d_rotation_per_m + de * rs.rotation_rad;
                rs.displacement_m *= e;
                rs.rotation_rad *= e;
            }
        }
        rs
    }

    /// Outputs of a finished (or partial) state.
    pub fn finish(&self, st: PassState) -> PassOutput {
        let n = st.step.max(1) as f64;
        let harmonic = self.harmonic.map(|(fr, periods, per)| {
            // Trapezoid over whole periods = plain sum over one endpoint (periodic).
            let norm = 2.0 / (periods * per) as f64;
            let a = st.acc.map(|x| x * norm);
            Harmonic {
                freq_hz: fr,
                periods,
                p_n: a[0],
                qx_n: a[1],
                qy_n: a[2],
                mz_nm: a[3],
                r_theta_m: a[4],
                w_w: a[5],
                w_slip_w: a[9],
                wear_offset_m: a[10],
                rail: [a[6], a[7], a[8]],
            }
        });
        let w0 = self.interface_power(
            &self.steady.q,
            &self.contact.creepages(&self.steady_kin, [0.0; 3]).xi,
        );
        PassOutput {
            summary: Summary {
                steps: st.step,
                step_s: self.step_s,
                p_range_n: [st.stats[3], st.stats[4]],
                loss_of_contact_fraction: st.stats[0] / n,
                mean_slip_fraction: st.stats[1] / n,
                mean_iterations: st.stats[2] / n,
                steady_q: self.steady.q,
                steady_w_w: w0,
            },
            energy: st.energy,
            harmonic,
            rail_load_history: st.loads,
            history: st.history,
        }
    }

    /// Run the whole pass (time_domain.md §4).
    pub fn run(&self, progress: &mut dyn FnMut(f64) -> ControlFlow<()>) -> Result<PassOutput> {
        let mut st = self.start();
        self.advance(&mut st, self.steps, progress)?;
        Ok(self.finish(st))
    }
}
