//! The discrete track in time (`docs/model/moving_green.md` §4): frozen positions against the
//! core's Floquet receptance, the fit error over the band and the bay, sleeper passing and the
//! energy balance of a pass, moving reciprocity. The moving stepper against its closed form is in
//! `moving_closed_form.rs`, the rolling-drag budget in `moving_drag.rs`.
use std::f64::consts::PI;
use std::sync::OnceLock;

use num_complex::Complex64 as C;
use wheelrail::params::{Damping, SupportLayout};
use wheelrail::track::discrete::DiscreteTrack;
use wheelrail::Model;
use wheelrail_time::moving::discrete_receptances;
use wheelrail_time::pass::{Pass, PassOptions};
use wheelrail_time::rail::{RailFit, RailFitOptions, RailStepper};
use wheelrail_time::roughness::{Ripple, Roughness};

/// The reference model on the discrete track with causal damping (§1 item 4), spacing in m.
pub(crate) fn discrete_causal(spacing_m: f64) -> Model {
    let mut m = Model::reference();
    m.support.damping = Damping::Causal;
    m.layout.support = SupportLayout::Discrete;
    m.layout.spacing_m = spacing_m;
    m
}

/// The fit of [`discrete_causal`] at 0.6 m, made once per test run.
pub(crate) fn fit() -> &'static RailFit {
    static F: OnceLock<RailFit> = OnceLock::new();
    F.get_or_init(|| RailFit::new(&discrete_causal(0.6), RailFitOptions::default()).unwrap())
}

use crate::common::go;

#[test]
fn fit_error_over_the_band_and_the_bay() {
    // moving_green.md §2.3: common poles over the bay, residues at 32 positions; the max
    // relative error over 20 Hz–10 kHz at the fit positions and at the mid positions (the
    // interpolation over the bay). Measured 2.2 % (H22), 0.6 % (H33), 1.4 % (H44, H24).
    let f = fit();
    let m = f.moving.as_ref().unwrap();
    eprintln!(
        "sample {:?} mid {:?} passivity {:.3e} at {} Hz; order {}",
        m.sample_error,
        m.midpoint_error,
        f.passivity_margin,
        f.passivity_margin_freq_hz,
        f.order()
    );
    for e in m.sample_error.iter().chain(m.midpoint_error.iter()) {
        assert!(*e < 0.03, "{e}");
    }
    assert!(f.passivity_margin >= 0.0);
}

#[test]
fn frozen_position_equals_the_floquet_receptance() {
    // moving_green.md §4 (frozen-position row): the stepper at a frozen position (V = 0), driven by sinusoidal
    // (T, N, M), against the core's causal Floquet receptance at that position (independent
    // of the fit), between fit positions (0.1 m = 5.33 samples), at the support and mid bay,
    // at 100, 400 Hz, the vertical pinned–pinned and 2 kHz. Tolerance 1 %, 1°.
    let model = discrete_causal(0.6);
    let pp = DiscreteTrack::new(&model, 0.6)
        .unwrap()
        .pinned_pinned_hz()
        .unwrap();
    let fit = fit();
    let mut worst = (0.0_f64, 0.0_f64);
    for &x0 in &[0.0, 0.1, 0.3] {
        for &f_req in &[100.0, 400.0, pp.vertical_hz, 2000.0] {
            let n_per = 60usize;
            let h = 1.0 / (f_req * n_per as f64);
            let st = RailStepper::new(fit, h);
            let mut s = st.rest_at(x0);
            let w = 2.0 * PI * f_req;
            let periods = (0.3 * f_req).ceil() as usize;
            let n = n_per * periods;
            let load = |k: usize| {
                let c = (w * k as f64 * h).cos();
                [1000.0 * c, 1000.0 * c, 10.0 * c]
            };
            let mut acc = [C::new(0.0, 0.0); 3];
            for k in 0..n {
                let fr = st.free_at(&s, load(k), x0, x0);
                let f1 = load(k + 1);
                if k + 1 > n - 10 * n_per {
                    let e = C::from_polar(1.0, -w * (k + 1) as f64 * h);
                    for i in 0..3 {
                        let u = fr.u[i] + (0..3).map(|j| fr.compliance[i][j] * f1[j]).sum::<f64>();
                        acc[i] += u * e;
                    }
                }
                st.commit_at(&mut s, load(k), f1, &fr);
            }
            let norm = 2.0 / (10 * n_per) as f64;
            let r = discrete_receptances(&model, &[f_req], &[x0]).unwrap()[0][0];
            let expect = [
                r.h22 * 1000.0 + r.h24 * 10.0,
                r.h33 * 1000.0,
                r.h24 * 1000.0 + r.h44 * 10.0,
            ];
            for i in 0..3 {
                let got = acc[i] * norm;
                let amp = (got.norm() / expect[i].norm() - 1.0).abs();
                let ph = (got / expect[i]).arg().to_degrees().abs();
                worst = (worst.0.max(amp), worst.1.max(ph));
                assert!(
                    amp < 0.01 && ph < 1.0,
                    "x0 {x0}, f {f_req}, dof {i}: {got} vs {}: {amp:.3e}, {ph:.3}°",
                    expect[i]
                );
            }
        }
    }
    eprintln!(
        "frozen: worst amplitude {:.3e}, phase {:.3}° (pp {:.1} Hz)",
        worst.0, worst.1, pp.vertical_hz
    );
}

/// The contact force of a pass on a smooth discrete track (moving_green.md §4, sleeper-passing row).
fn smooth_pass(model: &Model, fit: &RailFit, duration_s: f64) -> (Vec<f64>, f64, f64) {
    let pass = Pass::new(
        model,
        fit,
        Roughness::Smooth,
        PassOptions {
            step_s: 1e-5,
            duration_s,
            record_every: 10,
            ..Default::default()
        },
    )
    .unwrap();
    // The rolling drag (review R1.5): the mean power into the rail over whole bays of the
    // periodic state (the last 5 bays; the work over a window that is not whole bays holds an
    // oscillating part of either sign).
    let (h, steps) = pass.step();
    let bay_steps = (model.layout.spacing_m / model.operating.speed_m_s / h).round() as usize;
    let n1 = steps - 5 * bay_steps;
    let mut st = pass.start();
    pass.advance(&mut st, n1, &mut go()).unwrap();
    let w1 = st.energy.rail_j;
    pass.advance(&mut st, steps - n1, &mut go()).unwrap();
    let mean_power_w = (st.energy.rail_j - w1) / ((steps - n1) as f64 * h);
    let out = pass.finish(st);
    (out.history.p_n, 1e-4, mean_power_w)
}

#[test]
fn sleeper_passing_line_at_v_over_l() {
    // moving_green.md §4 (sleeper-passing row): smooth rail, the wheel at V = 27.8 m/s over L = 0.6 m: the
    // spectrum of P (last 0.2 s of 0.25 s, 5 Hz bins) has its largest line at V/L = 46.3 Hz
    // within one bin, and a second line at 2V/L.
    let model = discrete_causal(0.6);
    let v = model.operating.speed_m_s;
    let (p, dt, rail_w) = smooth_pass(&model, fit(), 0.25);
    // The rolling drag of track damping (review R1.5: ≥ 0 for the exact periodic track) is
    // printed here; it is −0.24 W, and its budget is asserted in
    // `rolling_drag_of_the_realisation_in_closed_form` (moving_green.md §4.2: the `Mean`
    // split's O(V²) limit, not a fit or step error).
    let tail = &p[p.len() - 2000..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let n = tail.len();
    let line = |k: usize| {
        let mut a = C::new(0.0, 0.0);
        for (j, x) in tail.iter().enumerate() {
            a += (x - mean) * C::from_polar(1.0, -2.0 * PI * (k * j) as f64 / n as f64);
        }
        2.0 * a.norm() / n as f64
    };
    let df = 1.0 / (n as f64 * dt);
    let spec: Vec<f64> = (1..200).map(line).collect();
    let (kmax, amax) = spec
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (i, &a)| if a > b.1 { (i + 1, a) } else { b });
    let f1 = v / 0.6;
    let k2 = (2.0 * f1 / df).round() as usize;
    eprintln!(
        "mean rail power {rail_w:.4} W (last 5 bays); P mean {mean:.1} N; peak {amax:.2} N at {:.2} Hz (V/L = {f1:.2} Hz); 2V/L line {:.2} N; bin {df} Hz",
        kmax as f64 * df,
        spec[k2 - 1]
    );
    assert!(
        (kmax as f64 * df - f1).abs() <= df,
        "peak at {} Hz",
        kmax as f64 * df
    );
    assert!(spec[k2 - 1] > 0.01 * amax, "no harmonic at 2V/L");
}

#[test]
fn the_pass_starts_without_a_transient() {
    // moving_green.md §2.6: on a smooth discrete track the pass starts from the coupled
    // steady state at x_start, so the first 5 ms of P stay within the sleeper-passing
    // oscillation: bound 1.2 kN = twice the ±600 N excursion of the steady sleeper-passing
    // state (§5; its V/L line is 268 N, §4). Before §2.6 the first step jumped to 47–76 kN
    // (P0 = 50 kN). The summary's P range holds no transient either: within the same bound,
    // and at most 2.5 × the excursion of the last 0.1 s of the pass (the periodic state).
    // At a support (x = 0) and mid bay (x = 0.3 m).
    const BOUND_N: f64 = 1200.0;
    let model = discrete_causal(0.6);
    let p0 = model.operating.load_n;
    for start_x_m in [0.0, 0.3] {
        let pass = Pass::new(
            &model,
            fit(),
            Roughness::Smooth,
            PassOptions {
                step_s: 1e-5,
                duration_s: 0.25,
                record_every: 1,
                start_x_m,
                ..Default::default()
            },
        )
        .unwrap();
        let out = pass.run(&mut go()).unwrap();
        let h = &out.history;
        let dev = |r: std::ops::Range<usize>| {
            h.p_n[r]
                .iter()
                .map(|p| (p - p0).abs())
                .fold(0.0_f64, f64::max)
        };
        let n5 = h.time_s.iter().take_while(|t| **t <= 5e-3 + 1e-12).count();
        let first = dev(0..n5);
        let n = h.p_n.len();
        let tail = dev(n - 10_000..n);
        let [lo, hi] = out.summary.p_range_n;
        let range = (hi - p0).max(p0 - lo);
        eprintln!(
            "start {start_x_m} m: first 5 ms max |P − P0| {first:.1} N; summary P range [{lo:.1}, {hi:.1}] N; last 0.1 s {tail:.1} N"
        );
        assert!(first <= BOUND_N, "first 5 ms: {first} N from P0");
        assert!(range <= BOUND_N, "summary P range [{lo}, {hi}] N");
        assert!(
            range <= 2.5 * tail,
            "P range {range} N vs the periodic state's {tail} N"
        );
    }
}

#[test]
fn energy_balance_closes_on_the_discrete_track() {
    // moving_green.md §2.5, time_domain.md §4.3: a ripple (600 Hz) on the moving discrete
    // track: drive (with the wheel's work −V F·∂u/∂x on the deflected rail) = friction +
    // rail + ΔU_H + geometric to 1e-3 of the total.
    let m = discrete_causal(0.6);
    let v = m.operating.speed_m_s;
    let pass = Pass::new(
        &m,
        fit(),
        Roughness::Ripple(Ripple {
            displacement_m: 5e-6,
            rotation_rad: 0.33e-3,
            wavelength_m: v / 600.0,
            ramp_periods: 3.0,
            periods: Some(20.0),
        }),
        PassOptions {
            step_s: 1e-5,
            duration_s: 0.15,
            record_every: 1000,
            ..Default::default()
        },
    )
    .unwrap();
    let out = pass.run(&mut go()).unwrap();
    let e = out.energy;
    let total = e.drive_j.abs().max(e.rail_j.abs());
    eprintln!("{e:?}, imbalance {:.3e} of total", e.imbalance_j() / total);
    assert!(e.imbalance_j().abs() < 1e-3 * total);
}

#[test]
fn bay_fourier_coefficients_of_the_fit() {
    // Review R1.5 / R5 test 3: the parametric excitation is carried by the bay variation of
    // the receptance (≈ 1 % of H), so the fit's first bay Fourier coefficients d1, d2 of
    // H33(ξ) and H22(ξ) (32 positions) are compared with the core's Floquet ones at 5 Hz (the
    // low end of the fit, standing for ω = 0), V/L = 46.3 Hz, 100 and 300 Hz. Measured
    // (moving_green.md §4): d1 of H33 0.6–2.5 %, of H22 0.2–0.6 %; d2 of H33 0.6–2.3 %; tolerance
    // 5 %. (d2 of H22 is 1e-5 of its mean, 8–24 % off: reported, not tested.)
    let model = discrete_causal(0.6);
    let m = fit().moving.as_ref().unwrap();
    let n = 32;
    let xs: Vec<f64> = (0..n).map(|k| 0.6 * k as f64 / n as f64).collect();
    let freqs = [5.0, 27.8 / 0.6, 100.0, 300.0];
    let rec = discrete_receptances(&model, &freqs, &xs).unwrap();
    let dft = |v: &[C], q: usize| -> C {
        v.iter()
            .enumerate()
            .map(|(k, x)| x * C::from_polar(1.0, -2.0 * PI * (q * k) as f64 / n as f64))
            .sum::<C>()
            / n as f64
    };
    let mut worst = [0.0_f64; 2];
    for (fi, &f) in freqs.iter().enumerate() {
        let s = C::new(0.0, 2.0 * PI * f);
        let mut t33 = Vec::new();
        let mut t22 = Vec::new();
        let mut h33 = Vec::new();
        let mut h22 = Vec::new();
        for (k, &x) in xs.iter().enumerate() {
            let (fv, fl) = m.frozen(x);
            h33.push(fv.eval(0, s));
            h22.push(fl.eval(0, s));
            t33.push(rec[k][fi].h33);
            t22.push(rec[k][fi].h22);
        }
        for q in 1..=2 {
            let e33 = (dft(&h33, q) - dft(&t33, q)).norm() / dft(&t33, q).norm();
            let e22 = (dft(&h22, q) - dft(&t22, q)).norm() / dft(&t22, q).norm();
            eprintln!(
                "f {f:.1} Hz, d{q}: H33 {:.3e} (|d|/|d0| {:.2e}), H22 {:.3e} (|d|/|d0| {:.2e})",
                e33,
                dft(&t33, q).norm() / dft(&t33, 0).norm(),
                e22,
                dft(&t22, q).norm() / dft(&t22, 0).norm()
            );
            worst[q - 1] = worst[q - 1].max(e33);
            if q == 1 {
                worst[0] = worst[0].max(e22);
            }
        }
    }
    assert!(worst[0] < 0.05, "d1 error {}", worst[0]);
    assert!(worst[1] < 0.05, "d2 error {}", worst[1]);
}

/// Lines (complex, per newton) at (q + n)Ω of w3 under N = cos(qΩt) moving at V from a
/// support, n = −1, 0, 1, for the stepper of `fit` (moving_green.md §2.4).
fn moving_lines(fit: &RailFit, speed_m_s: f64, q: usize) -> [C; 3] {
    let l = 0.6;
    let om = 2.0 * PI * speed_m_s / l;
    let w = q as f64 * om;
    let per_bay = 60 * (q + 1);
    let h = l / speed_m_s / per_bay as f64;
    let st = RailStepper::new(fit, h);
    let mut s = st.rest_at(0.0);
    let bays = 24;
    let n = per_bay * bays;
    let load = |k: usize| [0.0, (w * k as f64 * h).cos(), 0.0];
    let mut acc = [C::new(0.0, 0.0); 3];
    for k in 0..n {
        let (x0, x1) = (speed_m_s * k as f64 * h, speed_m_s * (k + 1) as f64 * h);
        let fr = st.free_at(&s, load(k), x0, x1);
        let f1 = load(k + 1);
        let u = fr.u[1] + fr.compliance[1][1] * f1[1];
        if k + 1 > n - 10 * per_bay {
            let t = (k + 1) as f64 * h;
            for (j, a) in acc.iter_mut().enumerate() {
                let f = (q as f64 + j as f64 - 1.0) * om;
                *a += u * C::from_polar(1.0, -f * t);
            }
        }
        st.commit_at(&mut s, load(k), f1, &fr);
    }
    acc.map(|a| a * 2.0 / (10 * per_bay) as f64)
}

#[test]
fn moving_reciprocity_of_the_mean_factorisation() {
    // Review R5 test 2: on a bay symmetric about the support, the exact moving track and any
    // reciprocal (b = c) realisation satisfy A_n(ω) = A_{−n}(ω + nΩ); the mean factorisation
    // is reciprocal (kernel ½[R(x) + R(x′)]), so A_{+1}(6Ω) = A_{−1}(7Ω) to the step error;
    // the frozen-output kernel R(x) violates it (it gives d1(6Ω) vs d1(7Ω)). V = 27.8 m/s,
    // 6Ω = 278 Hz (the review's Table D case). Tolerance 1 % of |A1|; the Output variant must
    // differ by more than 3 %.
    let a6 = moving_lines(fit(), 27.8, 6);
    let a7 = moving_lines(fit(), 27.8, 7);
    let rec = (a6[2] - a7[0]).norm() / a6[2].norm();
    let model = discrete_causal(0.6);
    let out = wheelrail_time::moving::fit_discrete(
        &model,
        RailFitOptions::default(),
        wheelrail_time::moving::MovingFitOptions {
            factorisation: wheelrail_time::moving::Factorisation::Output,
            ..Default::default()
        },
    )
    .unwrap();
    let b6 = moving_lines(&out, 27.8, 6);
    let b7 = moving_lines(&out, 27.8, 7);
    let rec_out = (b6[2] - b7[0]).norm() / b6[2].norm();
    eprintln!(
        "mean: A1(6Ω) {} A-1(7Ω) {} ({rec:.3e}); A0(6Ω) {}; output: {} vs {} ({rec_out:.3e})",
        a6[2], a7[0], a6[1], b6[2], b7[0]
    );
    assert!(rec < 0.01, "{rec}");
    assert!(rec_out > 0.03, "{rec_out}");
}
