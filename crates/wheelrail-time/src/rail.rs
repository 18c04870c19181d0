//! The rail in time: rational fit of the receptance matrix at R with common poles, its
//! passivity check, and the exact first-order-hold step (`docs/model/time_domain.md` §2).

use std::f64::consts::PI;

use num_complex::Complex64 as C;
use serde::{Deserialize, Serialize};
use wheelrail::numerics::laplace_s;
use wheelrail::track::receptance::Track;
use wheelrail::Model;

use crate::error::{positive, Error, Result};
use crate::moving::{fit_discrete, MovingFit, MovingFitOptions, MovingStepper, StepMaps};
use crate::vfit::{initial_poles, vector_fit, RationalFit};
use wheelrail::params::SupportLayout;

/// Options of the rail fit (time_domain.md §2.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RailFitOptions {
    /// Lowest fitted frequency (Hz).
    pub f_lo_hz: f64,
    /// Highest fitted frequency (Hz).
    pub f_hi_hz: f64,
    /// Number of log-spaced samples.
    pub points: usize,
    /// Pole pairs of the vertical fit (H33).
    pub vertical_pairs: usize,
    /// Pole pairs of the lateral/torsional fit (H22, H24, H44).
    pub lateral_pairs: usize,
    /// Pole relocation iterations.
    pub iterations: usize,
    /// Lower end of the band where the accuracy is measured (Hz).
    pub accuracy_lo_hz: f64,
    /// Upper end of the band where the accuracy is measured (Hz).
    pub accuracy_hi_hz: f64,
    /// Largest accepted max relative error over the accuracy band (–).
    pub tolerance: f64,
}

impl Default for RailFitOptions {
    fn default() -> Self {
        RailFitOptions {
            f_lo_hz: 5.0,
            f_hi_hz: 50_000.0,
            points: 500,
            vertical_pairs: 16,
            lateral_pairs: 28,
            iterations: 12,
            accuracy_lo_hz: 20.0,
            accuracy_hi_hz: 10_000.0,
            tolerance: 0.1,
        }
    }
}

/// The fitted rail receptance H_R(s) (time_domain.md §2.2): vertical H33 and the
/// lateral/torsional block [[H22, H24], [H24, H44]] with common poles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RailFit {
    /// H33 (m/N): one response.
    pub vertical: RationalFit,
    /// H22 (m/N), H24 (rad/N), H44 (rad/(N m)): three responses with common poles.
    pub lateral: RationalFit,
    /// Max relative error over the accuracy band (fit samples and midpoints) of H22, H33,
    /// H44, H24 against the hysteretic receptance (time_domain.md §2.3: mostly the
    /// non-causality of the loss factors).
    pub max_relative_error: [f64; 4],
    /// Passivity margin (time_domain.md §2.4): min over the check grid of the relative
    /// smallest eigenvalue of −Im H_fit (≥ 0 when passive).
    pub passivity_margin: f64,
    /// Frequency (Hz) where the margin is attained.
    pub passivity_margin_freq_hz: f64,
    /// Options used.
    pub options: RailFitOptions,
    /// The position-dependent fit of a discrete track (`support.layout = "discrete"`,
    /// moving_green.md §2.3); `None` for the continuous track. With it, `vertical` and
    /// `lateral` hold the bay averages of the residues.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moving: Option<Box<MovingFit>>,
}

/// `n` log-spaced values from `lo` to `hi` (the fit's frequency grid, time_domain.md §2.2).
pub(crate) fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| (lo.ln() + (hi.ln() - lo.ln()) * j as f64 / (n - 1) as f64).exp())
        .collect()
}

impl RailFit {
    /// Fit the receptances of the deck's track (time_domain.md §2.2–2.4).
    ///
    /// Errors: the core's track errors, [`Error::FitInaccurate`] if an entry's max relative
    /// error exceeds `options.tolerance`, [`Error::NotPassive`] if the fit is not passive.
    ///
    /// With `support.layout = "discrete"` the fit is that of the discrete track over the bay
    /// ([`crate::moving::fit_discrete`], moving_green.md §2.3).
    pub fn new(model: &Model, options: RailFitOptions) -> Result<Self> {
        Self::with_moving(model, options, MovingFitOptions::default())
    }

    /// [`RailFit::new`] with the options `moving` of a discrete track's fit (moving_green.md
    /// §2.3; unused on the continuous track). Errors: as [`RailFit::new`].
    pub fn with_moving(
        model: &Model,
        options: RailFitOptions,
        moving: MovingFitOptions,
    ) -> Result<Self> {
        Self::check_options(&options)?;
        if model.layout.support == SupportLayout::Discrete {
            return fit_discrete(model, options, moving);
        }
        Self::continuous(model, options)
    }

    fn check_options(o: &RailFitOptions) -> Result<()> {
        positive("fit.f_lo_hz", o.f_lo_hz)?;
        positive("fit.f_hi_hz", o.f_hi_hz)?;
        if o.f_hi_hz <= o.f_lo_hz || o.points < 20 || o.vertical_pairs == 0 || o.lateral_pairs == 0
        {
            return Err(Error::InvalidParameter {
                name: "fit.points",
                value: o.points as f64,
                allowed: "≥ 20, with f_hi_hz > f_lo_hz and ≥ 1 pole pair".into(),
            });
        }
        Ok(())
    }

    /// The fit of the continuous track of `model` whatever its layout (time_domain.md §2.2).
    ///
    /// Errors: as [`RailFit::new`].
    pub fn continuous(model: &Model, options: RailFitOptions) -> Result<Self> {
        let o = options;
        Self::check_options(&o)?;
        let track = Track::new(model)?;
        let f = log_grid(o.f_lo_hz, o.f_hi_hz, o.points);
        let rec = track.sweep(&f)?;
        let s: Vec<C> = f.iter().map(|&x| laplace_s(x)).collect();
        let h33: Vec<C> = rec.iter().map(|r| r.h33).collect();
        let h22: Vec<C> = rec.iter().map(|r| r.h22).collect();
        let h24: Vec<C> = rec.iter().map(|r| r.h24).collect();
        let h44: Vec<C> = rec.iter().map(|r| r.h44).collect();
        let w = |v: &[C]| v.iter().map(|x| 1.0 / x.norm()).collect::<Vec<f64>>();
        let (wlo, whi) = (2.0 * PI * o.f_lo_hz, 2.0 * PI * o.f_hi_hz);
        let fail = |entry| Error::FitInaccurate {
            entry,
            error: f64::INFINITY,
            tolerance: o.tolerance,
        };
        let vertical = vector_fit(
            &s,
            std::slice::from_ref(&h33),
            &[w(&h33)],
            initial_poles(wlo, whi, o.vertical_pairs),
            o.iterations,
        )
        .ok_or_else(|| fail("H33"))?;
        let lateral = vector_fit(
            &s,
            &[h22.clone(), h24.clone(), h44.clone()],
            &[w(&h22), w(&h24), w(&h44)],
            initial_poles(wlo, whi, o.lateral_pairs),
            o.iterations,
        )
        .ok_or_else(|| fail("H22"))?;
        // Errors on the samples and on the midpoints (a second sweep).
        let mid: Vec<f64> = f.windows(2).map(|p| (p[0] * p[1]).sqrt()).collect();
        let rec_mid = track.sweep(&mid)?;
        let mut err = [0.0_f64; 4];
        for r in rec
            .iter()
            .chain(rec_mid.iter())
            .filter(|r| r.freq_hz >= o.accuracy_lo_hz && r.freq_hz <= o.accuracy_hi_hz)
        {
            let sj = laplace_s(r.freq_hz);
            let e = |fit: &RationalFit, m: usize, v: C| (fit.eval(m, sj) - v).norm() / v.norm();
            err[0] = err[0].max(e(&lateral, 0, r.h22));
            err[1] = err[1].max(e(&vertical, 0, r.h33));
            err[2] = err[2].max(e(&lateral, 2, r.h44));
            err[3] = err[3].max(e(&lateral, 1, r.h24));
        }
        for (e, name) in err.iter().zip(["H22", "H33", "H44", "H24"]) {
            if e.is_nan() || *e > o.tolerance {
                return Err(Error::FitInaccurate {
                    entry: name,
                    error: *e,
                    tolerance: o.tolerance,
                });
            }
        }
        let mut fit = RailFit {
            vertical,
            lateral,
            max_relative_error: err,
            passivity_margin: f64::INFINITY,
            passivity_margin_freq_hz: 0.0,
            options: o,
            moving: None,
        };
        let (m, fm) = fit.passivity(o.f_lo_hz / 100.0, o.f_hi_hz, 4000);
        let m = if o.tolerance > 100.0 { m.max(0.0) } else { m };
        fit.passivity_margin = m;
        fit.passivity_margin_freq_hz = fm;
        if m < -1e-6 {
            return Err(Error::NotPassive {
                margin: m,
                freq_hz: fm,
            });
        }
        Ok(fit)
    }

    /// The fitted H_R at `freq_hz` (Hz): [[H22, 0, H24], [0, H33, 0], [H24, 0, H44]]
    /// (track.md §4 layout).
    pub fn receptance(&self, freq_hz: f64) -> [[C; 3]; 3] {
        let s = laplace_s(freq_hz);
        let z = C::new(0.0, 0.0);
        let (h22, h24, h44) = (
            self.lateral.eval(0, s),
            self.lateral.eval(1, s),
            self.lateral.eval(2, s),
        );
        [
            [h22, z, h24],
            [z, self.vertical.eval(0, s), z],
            [h24, z, h44],
        ]
    }

    /// Minimum relative passivity margin over a log grid (time_domain.md §2.4) and where.
    /// Vertical: −Im H33/|H33|; lateral: the 2×2 −Im H must be PSD, measured by
    /// min(a11/|H22|, a22/|H44|, det/(|H22||H44|)).
    pub fn passivity(&self, f_lo: f64, f_hi: f64, n: usize) -> (f64, f64) {
        let mut worst = (f64::INFINITY, 0.0);
        for f in log_grid(f_lo, f_hi, n) {
            let h = self.receptance(f);
            let a11 = -h[0][0].im;
            let a22 = -h[2][2].im;
            let a12 = -h[0][2].im;
            let n22 = h[0][0].norm();
            let n44 = h[2][2].norm();
            let m = (-h[1][1].im / h[1][1].norm())
                .min(a11 / n22)
                .min(a22 / n44)
                .min((a11 * a22 - a12 * a12) / (n22 * n44));
            if m < worst.0 {
                worst = (m, f);
            }
        }
        worst
    }

    /// Total number of real states of the realisation.
    pub fn order(&self) -> usize {
        self.vertical.order() + 2 * self.lateral.order()
    }
}

/// One pole of the discrete realisation: E = e^{ph}, first-order-hold weights α, β
/// (time_domain.md §2.5), and the output weight (2 for a conjugate pair, 1 for a real pole).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct StepPole {
    p: C,
    e: C,
    alpha: C,
    beta: C,
    weight: f64,
}

/// Exact FOH weights of ż = p z + f over h: β = (E − 1 − ph)/(p²h), α = (E − 1)/p − β
/// (time_domain.md §2.5), by series for |ph| < 0.1.
pub(crate) fn foh(p: C, h: f64) -> (C, C, C) {
    let x = p * h;
    let e = x.exp();
    if x.norm() < 0.1 {
        // (E − 1)/x = Σ x^k/(k+1)!, (E − 1 − x)/x² = Σ x^k/(k+2)!
        let mut t1 = C::new(1.0, 0.0);
        let mut t2 = C::new(0.5, 0.0);
        let (mut s1, mut s2) = (C::new(0.0, 0.0), C::new(0.0, 0.0));
        for k in 0..14 {
            s1 += t1;
            s2 += t2;
            t1 *= x / (k as f64 + 2.0);
            t2 *= x / (k as f64 + 3.0);
        }
        let beta = s2 * h;
        (e, s1 * h - beta, beta)
    } else {
        let beta = (e - 1.0 - x) / (p * p * h);
        (e, (e - 1.0) / p - beta, beta)
    }
}

fn step_poles(fit: &RationalFit, h: f64) -> Vec<StepPole> {
    fit.poles
        .iter()
        .map(|&p| {
            let (e, alpha, beta) = foh(p, h);
            StepPole {
                p,
                e,
                alpha,
                beta,
                weight: if p.im > 0.0 { 2.0 } else { 1.0 },
            }
        })
        .collect()
}

/// The state of the rail realisation: one complex state per pole and input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RailState {
    /// Vertical states (input N).
    pub vertical: Vec<C>,
    /// Lateral states, inputs (T, M).
    pub lateral: Vec<[C; 2]>,
}

/// The discrete-time rail for a fixed step h (time_domain.md §2.5): inputs
/// f = (T, N, M) − F0 (N, N, N m), outputs u = (w2, w3, φ) and u̇.
#[derive(Debug, Clone, PartialEq)]
pub struct RailStepper {
    vpoles: Vec<StepPole>,
    lpoles: Vec<StepPole>,
    vres: Vec<C>,
    lres: Vec<[C; 3]>,
    /// Instantaneous compliance G (u_{n+1} = u_free + G f_{n+1}).
    pub compliance: [[f64; 3]; 3],
    /// Instantaneous velocity admittance G_v (u̇_{n+1} = u̇_free + G_v f_{n+1}).
    pub admittance: [[f64; 3]; 3],
    /// The moving realisation of a discrete track (moving_green.md §2.4), if any.
    moving: Option<Box<MovingStepper>>,
}

/// Free response of a step: u, u̇ at t_{n+1} for f_{n+1} = 0, and the predicted states.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeResponse {
    /// u_free = (w2, w3, φ) (m, m, rad).
    pub u: [f64; 3],
    /// u̇_free (m/s, m/s, rad/s).
    pub v: [f64; 3],
    /// The step's instantaneous compliance G (u_{n+1} = u_free + G f_{n+1}).
    pub compliance: [[f64; 3]; 3],
    /// The step's instantaneous admittance G_v.
    pub admittance: [[f64; 3]; 3],
    /// The moving maps of the step (moving_green.md §2.4), if the rail moves.
    maps: Option<Box<StepMaps>>,
}

impl RailStepper {
    /// Realisation of `fit` for step `h_s` (s).
    pub fn new(fit: &RailFit, h_s: f64) -> Self {
        let vpoles = step_poles(&fit.vertical, h_s);
        let lpoles = step_poles(&fit.lateral, h_s);
        let vres = fit.vertical.residues[0].clone();
        let lres: Vec<[C; 3]> = (0..fit.lateral.poles.len())
            .map(|k| {
                [
                    fit.lateral.residues[0][k],
                    fit.lateral.residues[1][k],
                    fit.lateral.residues[2][k],
                ]
            })
            .collect();
        let mut g = [[0.0; 3]; 3];
        let mut gv = [[0.0; 3]; 3];
        for (sp, r) in vpoles.iter().zip(vres.iter()) {
            g[1][1] += sp.weight * (r * sp.beta).re;
            gv[1][1] += sp.weight * (r * (sp.p * sp.beta + 1.0)).re;
        }
        for (sp, r) in lpoles.iter().zip(lres.iter()) {
            let b = sp.beta;
            let bv = sp.p * sp.beta + 1.0;
            // [w2, φ] = [[r22, r24], [r24, r44]] [T, M]
            let idx = [(0usize, 0usize, 0usize), (0, 2, 1), (2, 0, 1), (2, 2, 2)];
            for (i, j, k) in idx {
                g[i][j] += sp.weight * (r[k] * b).re;
                gv[i][j] += sp.weight * (r[k] * bv).re;
            }
        }
        RailStepper {
            vpoles,
            lpoles,
            vres,
            lres,
            compliance: g,
            admittance: gv,
            moving: fit
                .moving
                .as_ref()
                .map(|m| Box::new(MovingStepper::new(m, h_s))),
        }
    }

    /// Whether the rail is the moving realisation of a discrete track (moving_green.md §2.4).
    pub fn is_moving(&self) -> bool {
        self.moving.is_some()
    }

    /// The moving realisation, if any.
    pub fn moving(&self) -> Option<&MovingStepper> {
        self.moving.as_deref()
    }

    /// Set the static rail load F0 (N, N, N m) and the wheel speed (m/s): the moving rail is
    /// driven by F0 + f (moving_green.md §2.5); no effect on the continuous rail, whose state
    /// is zero under F0.
    pub fn set_static_load(&mut self, f0: [f64; 3], speed_m_s: f64) {
        if let Some(m) = self.moving.as_mut() {
            m.set_static_load(f0, speed_m_s);
        }
    }

    /// The state at the start of a pass at rail position `x_m` (m): zero (static equilibrium)
    /// on the continuous rail, the periodic steady state under F0 on the moving rail
    /// (moving_green.md eq. 2.8).
    pub fn rest_at(&self, x_m: f64) -> RailState {
        match &self.moving {
            Some(m) => m.rest_at(x_m),
            None => self.fixed_zero(),
        }
    }

    /// The moving rail's steady state at `x_m` (m), t = 0, under the periodic load
    /// Σ_n F̂_n e^{inΩt} (moving_green.md eq. 2.10); `None` on the continuous rail.
    pub fn rest_periodic(&self, x_m: f64, harmonics: &[(i64, [C; 3])]) -> Option<RailState> {
        self.moving
            .as_ref()
            .map(|m| m.rest_periodic(x_m, harmonics))
    }

    /// Free response of the step from rail position `x_n` to `x_n1` (m), with the step's
    /// G and G_v (time_domain.md §2.5; moving_green.md eq. 2.7 on a discrete track).
    pub fn free_at(&self, st: &RailState, f_n: [f64; 3], x_n: f64, x_n1: f64) -> FreeResponse {
        match &self.moving {
            Some(m) => {
                let maps = m.step_maps(x_n, x_n1);
                let (u, v, g, gv) = m.free(st, f_n, &maps);
                FreeResponse {
                    u,
                    v,
                    compliance: g,
                    admittance: gv,
                    maps: Some(Box::new(maps)),
                }
            }
            None => self.free(st, f_n),
        }
    }

    /// The convective slope ∂u/∂x at `x_m` (m) of the moving rail (moving_green.md §2.5),
    /// `None` on the continuous rail (no variation along the rail).
    pub fn slope_at(&self, st: &RailState, x_m: f64) -> Option<[f64; 3]> {
        self.moving.as_ref().map(|m| m.slope(st, x_m))
    }

    /// Output (u − u_ref, u̇, ∂u/∂x) of the moving rail's state at `x_m` (m) under F0 + `f`
    /// (moving_green.md §2.4–2.5); `None` on the continuous rail.
    pub fn moving_output(
        &self,
        st: &RailState,
        f: [f64; 3],
        x_m: f64,
    ) -> Option<([f64; 3], [f64; 3], [f64; 3])> {
        self.moving.as_ref().map(|m| {
            let (u, v) = m.output(st, f, x_m);
            (u, v, m.slope(st, x_m))
        })
    }

    /// Advance the state over the step of `free` (from [`RailStepper::free_at`]).
    pub fn commit_at(
        &self,
        st: &mut RailState,
        f_n: [f64; 3],
        f_n1: [f64; 3],
        free: &FreeResponse,
    ) {
        match (&self.moving, &free.maps) {
            (Some(m), Some(maps)) => m.commit(st, f_n, f_n1, maps),
            _ => self.commit(st, f_n, f_n1),
        }
    }

    /// The zero state, in the shape of this realisation: on the continuous rail one state
    /// per pole (its static equilibrium under F0, time_domain.md §1 item 2); on a moving rail
    /// one per column of its maps ([`MovingStepper::zero_state`], moving_green.md §2.4),
    /// which is *not* its equilibrium under F0 — a pass starts there from
    /// [`RailStepper::rest_at`] or [`RailStepper::rest_periodic`] (§2.5–2.6).
    pub fn rest(&self) -> RailState {
        match &self.moving {
            Some(m) => m.zero_state(),
            None => self.fixed_zero(),
        }
    }

    /// The zero state of the poles of the fixed (bay-mean) realisation.
    fn fixed_zero(&self) -> RailState {
        RailState {
            vertical: vec![C::new(0.0, 0.0); self.vpoles.len()],
            lateral: vec![[C::new(0.0, 0.0); 2]; self.lpoles.len()],
        }
    }

    /// Whether `st` has the shape of the fixed realisation's state (its zips would otherwise
    /// truncate silently).
    fn fits_fixed(&self, st: &RailState) -> bool {
        st.vertical.len() == self.vpoles.len() && st.lateral.len() == self.lpoles.len()
    }

    /// Free response at t_{n+1} from state at t_n and input f_n (time_domain.md §2.5).
    /// The fixed rail's step, for a state of one state per pole; on a discrete track (a
    /// moving rail, whose states have one per column) use [`RailStepper::free_at`] — the
    /// bay-averaged step alone is the stepper of the fit with `moving: None`.
    pub fn free(&self, st: &RailState, f_n: [f64; 3]) -> FreeResponse {
        debug_assert!(
            self.fits_fixed(st),
            "state of the fixed realisation's shape"
        );
        let mut u = [0.0; 3];
        let mut v = [0.0; 3];
        for ((sp, r), z) in self
            .vpoles
            .iter()
            .zip(self.vres.iter())
            .zip(st.vertical.iter())
        {
            let zp = sp.e * z + sp.alpha * f_n[1];
            u[1] += sp.weight * (r * zp).re;
            v[1] += sp.weight * (r * sp.p * zp).re;
        }
        for ((sp, r), z) in self
            .lpoles
            .iter()
            .zip(self.lres.iter())
            .zip(st.lateral.iter())
        {
            let zt = sp.e * z[0] + sp.alpha * f_n[0];
            let zm = sp.e * z[1] + sp.alpha * f_n[2];
            let w2 = r[0] * zt + r[1] * zm;
            let ph = r[1] * zt + r[2] * zm;
            u[0] += sp.weight * w2.re;
            u[2] += sp.weight * ph.re;
            v[0] += sp.weight * (sp.p * w2).re;
            v[2] += sp.weight * (sp.p * ph).re;
        }
        FreeResponse {
            u,
            v,
            compliance: self.compliance,
            admittance: self.admittance,
            maps: None,
        }
    }

    /// Advance the state from t_n to t_{n+1} with inputs f_n, f_{n+1} (the fixed rail; on
    /// a discrete track use [`RailStepper::commit_at`]).
    pub fn commit(&self, st: &mut RailState, f_n: [f64; 3], f_n1: [f64; 3]) {
        debug_assert!(
            self.fits_fixed(st),
            "state of the fixed realisation's shape"
        );
        for (sp, z) in self.vpoles.iter().zip(st.vertical.iter_mut()) {
            *z = sp.e * *z + sp.alpha * f_n[1] + sp.beta * f_n1[1];
        }
        for (sp, z) in self.lpoles.iter().zip(st.lateral.iter_mut()) {
            z[0] = sp.e * z[0] + sp.alpha * f_n[0] + sp.beta * f_n1[0];
            z[1] = sp.e * z[1] + sp.alpha * f_n[2] + sp.beta * f_n1[2];
        }
    }

    /// Outputs (u, u̇) of a committed state with current input f (u̇ has the feedthrough
    /// Σ R f).
    pub fn output(&self, st: &RailState, f: [f64; 3]) -> ([f64; 3], [f64; 3]) {
        debug_assert!(
            self.fits_fixed(st),
            "state of the fixed realisation's shape"
        );
        let mut u = [0.0; 3];
        let mut v = [0.0; 3];
        for ((sp, r), z) in self
            .vpoles
            .iter()
            .zip(self.vres.iter())
            .zip(st.vertical.iter())
        {
            u[1] += sp.weight * (r * z).re;
            v[1] += sp.weight * (r * (sp.p * z + f[1])).re;
        }
        for ((sp, r), z) in self
            .lpoles
            .iter()
            .zip(self.lres.iter())
            .zip(st.lateral.iter())
        {
            let w2 = r[0] * z[0] + r[1] * z[1];
            let ph = r[1] * z[0] + r[2] * z[1];
            u[0] += sp.weight * w2.re;
            u[2] += sp.weight * ph.re;
            v[0] += sp.weight * (sp.p * w2 + r[0] * f[0] + r[1] * f[2]).re;
            v[2] += sp.weight * (sp.p * ph + r[1] * f[0] + r[2] * f[2]).re;
        }
        (u, v)
    }
}
