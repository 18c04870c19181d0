//! What several test files of the suite share: the rail fits of the reference and causal
//! reference tracks (made once per test run), the pass's progress callback, and the choice
//! of FASTSIM's scheme.

use std::f64::consts::PI;
use std::ops::ControlFlow;
use std::sync::OnceLock;

use num_complex::Complex64 as C;
use wheelrail::params::Damping;
use wheelrail::Model;
use wheelrail_time::creep::FastsimForm;
use wheelrail_time::creep::LawKind;
use wheelrail_time::pass::{FastsimIteration, Pass, PassOptions, PassOutput};
use wheelrail_time::rail::{RailFit, RailFitOptions};
use wheelrail_time::roughness::{Ripple, Roughness};

/// The rail fit of the reference track (the contact settings do not enter it).
pub fn reference_fit() -> &'static RailFit {
    static F: OnceLock<RailFit> = OnceLock::new();
    F.get_or_init(|| RailFit::new(&Model::reference(), RailFitOptions::default()).unwrap())
}

/// The deck `m` with `support.damping = "causal"` (damping.md).
pub fn causal(mut m: Model) -> Model {
    m.support.damping = Damping::Causal;
    m
}

/// The rail fit of the causal reference track.
pub fn causal_fit() -> &'static RailFit {
    static F: OnceLock<RailFit> = OnceLock::new();
    F.get_or_init(|| RailFit::new(&causal(Model::reference()), RailFitOptions::default()).unwrap())
}

/// A progress callback that never stops the pass.
pub fn go() -> impl FnMut(f64) -> ControlFlow<()> {
    |_| ControlFlow::Continue(())
}

/// A FASTSIM scheme: the form of the step and the iteration of the pass.
pub type Scheme = (FastsimForm, FastsimIteration);

/// FASTSIM's scheme: the fast one (`Merged` with the `Corrected` iteration, time_domain.md
/// §3.5 h, §4.1) or the default one (`Flat` with the chord iteration, §3.5 g).
pub fn fastsim_scheme(fast: bool) -> Scheme {
    if fast {
        (FastsimForm::Merged, FastsimIteration::Corrected)
    } else {
        (FastsimForm::default(), FastsimIteration::Chord)
    }
}

/// The rail's dissipation (J) under the load history `loads` (N, one row per step `h` s) from
/// the spectrum of the loads, (1/π)∫ω fᴴ(−Im H_fit)f dω (Parseval), with the first-order-hold
/// spectrum f̂(ω) = h·DFT·sinc²(ωh/2) of the zero-padded history (time_domain.md §4.3).
pub fn rail_dissipation_parseval(loads: &[[f64; 3]], h: f64, fit: &RailFit) -> f64 {
    let n = loads.len().next_power_of_two() * 2;
    let spec: Vec<Vec<C>> = (0..3)
        .map(|i| {
            let mut b: Vec<C> = loads.iter().map(|f| C::new(f[i], 0.0)).collect();
            b.resize(n, C::new(0.0, 0.0));
            wheelrail_time::fft::forward(&mut b);
            b
        })
        .collect();
    let dw = 2.0 * PI / (n as f64 * h);
    let mut diss = 0.0;
    for k in 1..n / 2 {
        let w = k as f64 * dw;
        let x = w * h / 2.0;
        let sinc2 = (x.sin() / x).powi(2);
        let fk: Vec<C> = (0..3).map(|i| spec[i][k] * h * sinc2).collect();
        let hm = fit.receptance(w / (2.0 * PI));
        let mut q = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                q += (fk[i].conj() * (-hm[i][j].im) * fk[j]).re;
            }
        }
        diss += w * q * dw / PI;
    }
    diss
}

/// A ripple of displacement `delta` (m) and rotation `psi` (rad) of wavelength `lambda` (m),
/// ramped in and out over 3 periods, `periods` long (None: to the end of the pass).
pub fn ripple(delta: f64, psi: f64, lambda: f64, periods: Option<f64>) -> Roughness {
    Roughness::Ripple(Ripple {
        displacement_m: delta,
        rotation_rad: psi,
        wavelength_m: lambda,
        ramp_periods: 3.0,
        periods,
    })
}

/// The benchmark's pass (broadband roughness 20–160 mm, continuous track, 10 µs step,
/// FASTSIM 50 × 50) over `duration_s` in a form and an iteration.
pub fn broadband(form: FastsimForm, it: FastsimIteration, duration_s: f64) -> PassOutput {
    let m = Model::reference();
    let bands: Vec<(i32, f64)> = (-17..=-8).map(|n| (n, 0.0)).collect();
    let rough = Roughness::from_spectrum(&bands, 4, 1, 66.0).unwrap();
    let pass = Pass::new(
        &m,
        reference_fit(),
        rough,
        PassOptions {
            law: LawKind::Fastsim { nx: 50, ny: 50 },
            step_s: 1e-5,
            duration_s,
            fastsim_form: form,
            fastsim_iteration: it,
            ..Default::default()
        },
    )
    .unwrap();
    pass.run(&mut go()).unwrap()
}

/// Largest deviations of (P, Q_x, Q_y)/P0, M_z/(P0 × 10 mm) and the slip fraction.
pub fn deviations(a: &PassOutput, b: &PassOutput) -> ([f64; 4], f64) {
    let p0 = Model::reference().operating.load_n;
    let (h, r) = (&a.history, &b.history);
    assert_eq!(h.p_n.len(), r.p_n.len());
    let dev = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    };
    (
        [
            dev(&h.p_n, &r.p_n) / p0,
            dev(&h.qx_n, &r.qx_n) / p0,
            dev(&h.qy_n, &r.qy_n) / p0,
            dev(&h.mz_nm, &r.mz_nm) / (p0 * 0.01),
        ],
        dev(&h.slip_fraction, &r.slip_fraction),
    )
}
