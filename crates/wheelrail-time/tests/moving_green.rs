//! The discrete track in time (`docs/model/moving_green.md` §4): frozen positions against the
//! core's Floquet receptance, the fit error over the band and the bay, sleeper passing and the
//! energy balance of a pass, and the moving stepper against its closed form.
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

fn discrete_causal(spacing_m: f64) -> Model {
    let mut m = Model::reference();
    m.support.damping = Damping::Causal;
    m.layout.support = SupportLayout::Discrete;
    m.layout.spacing_m = spacing_m;
    m
}

fn fit() -> &'static RailFit {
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

// ---------------------------------------------------------------------------------------
// The moving-map step (2.7) against the closed form of moving_green.md §4.1 (review R5
// test 1): hand-made poles and maps (short Fourier series over the bay), not a fit.

use wheelrail_time::moving::{Column, MovingFit, MovingFitOptions, Role};
use wheelrail_time::rail::RailState;
use wheelrail_time::vfit::RationalFit;

/// Bay of the closed-form tests (m).
const BAY_M: f64 = 0.6;

/// A column of the closed-form test: its pole, whether vertical, and the column as the crate
/// stores it (coefficients m = −2 ..= 2 of eq. 2.6).
struct TestColumn {
    pole: C,
    vertical: bool,
    column: Column,
}

/// The map of a column as Fourier terms (k_m in rad/m, coefficient), from its coefficients
/// and role (moving_green.md §2.3: Symmetric c = b = series; Output c = series, b = e_k;
/// Input c = e_k, b = series). Returns (c terms, b terms).
type Terms = Vec<(f64, [C; 2])>;
fn column_terms(col: &Column) -> (Terms, Terms) {
    let h = (col.coefficients.len() / 2) as f64;
    let eps = if col.antiperiodic { 0.5 } else { 0.0 };
    let series: Terms = col
        .coefficients
        .iter()
        .enumerate()
        .map(|(i, c)| (2.0 * PI * (i as f64 - h + eps) / BAY_M, *c))
        .collect();
    let unit = |k: usize| {
        let mut e = [C::new(0.0, 0.0); 2];
        e[k] = C::new(1.0, 0.0);
        vec![(0.0, e)]
    };
    match col.role {
        Role::Symmetric => (series.clone(), series),
        Role::Output(k) => (series, unit(k)),
        Role::Input(k) => (unit(k), series),
    }
}

/// Σ terms e^{ikx} (a map at rail position x).
fn map_at(terms: &Terms, x: f64) -> [C; 2] {
    let mut a = [C::new(0.0, 0.0); 2];
    for (k, c) in terms {
        let e = C::from_polar(1.0, k * x);
        a[0] += c[0] * e;
        a[1] += c[1] * e;
    }
    a
}

/// b·F of a column: vertical b₀N, lateral b₀T + b₁M (loads (T, N, M)).
fn b_dot(b: [C; 2], vertical: bool, f: [C; 3]) -> C {
    if vertical {
        b[0] * f[1]
    } else {
        b[0] * f[0] + b[1] * f[2]
    }
}

/// The hand-made realisation: a complex and a real vertical pole, a complex lateral pole;
/// the vertical complex pole with the two columns of the `Mean` split (output and input
/// series), the real one with an anti-periodic symmetric column, the lateral pole with a
/// symmetric and an input column (every role and both ε of eq. 2.6).
fn closed_form_columns() -> Vec<TestColumn> {
    let two_pi = 2.0 * PI;
    let pv = C::new(-15.0, 280.0) * two_pi;
    let pr = C::new(-150.0, 0.0) * two_pi;
    let pl = C::new(-40.0, 520.0) * two_pi;
    // Smooth, unequal coefficients, m = −2 ..= 2, scale s.
    let series = |s: f64, seed: f64, two: bool| -> Vec<[C; 2]> {
        (-2..=2)
            .map(|m| {
                let m = m as f64;
                let a = C::new((1.3 * m + seed).cos(), 0.6 * (0.7 * m - seed).sin()) * s
                    / (1.0 + m * m);
                let b = if two {
                    C::new(0.4 * (m + 2.0 * seed).sin(), (0.9 * m + seed).cos()) * 0.01 * s
                        / (1.0 + m * m)
                } else {
                    C::new(0.0, 0.0)
                };
                [a, b]
            })
            .collect()
    };
    // A real pole's map is real along the rail: ĉ_{−m} = ĉ_m* (anti-periodic: ĉ_{−m−1} =
    // ĉ_m*, m = −2 ..= 1; the m = 2 coefficient zero).
    let real_anti: Vec<[C; 2]> = {
        let a = [C::new(0.8, 0.3), C::new(1.0, -0.2)]; // m = −1, −2 → m = 0, 1 conj
        let z = C::new(0.0, 0.0);
        let s = 1e-4;
        vec![
            [a[1] * s, z],
            [a[0] * s, z],
            [a[0].conj() * s, z],
            [a[1].conj() * s, z],
            [z, z],
        ]
    };
    let col = |antiperiodic, coefficients, role| Column {
        antiperiodic,
        coefficients,
        role,
    };
    vec![
        TestColumn {
            pole: pv,
            vertical: true,
            column: col(false, series(1e-3, 0.3, false), Role::Output(0)),
        },
        TestColumn {
            pole: pv,
            vertical: true,
            column: col(false, series(0.5, 1.1, false), Role::Input(0)),
        },
        TestColumn {
            pole: pr,
            vertical: true,
            column: col(true, real_anti, Role::Symmetric),
        },
        TestColumn {
            pole: pl,
            vertical: false,
            column: col(false, series(2e-4, 0.7, true), Role::Symmetric),
        },
        TestColumn {
            pole: pl,
            vertical: false,
            column: col(false, series(1e-2, 2.3, true), Role::Input(1)),
        },
    ]
}

/// The columns as a [`RailFit`] whose moving part is that realisation (the bay-mean part is
/// unused by the moving stepper and left empty).
fn closed_form_fit(cols: &[TestColumn]) -> RailFit {
    let group = |vertical: bool| -> (Vec<C>, Vec<Vec<Column>>) {
        let mut poles: Vec<C> = Vec::new();
        let mut groups: Vec<Vec<Column>> = Vec::new();
        for c in cols.iter().filter(|c| c.vertical == vertical) {
            if poles.last() != Some(&c.pole) {
                poles.push(c.pole);
                groups.push(Vec::new());
            }
            if let Some(g) = groups.last_mut() {
                g.push(c.column.clone());
            }
        }
        (poles, groups)
    };
    let (vertical_poles, vertical) = group(true);
    let (lateral_poles, lateral) = group(false);
    RailFit {
        vertical: RationalFit {
            poles: vec![],
            residues: vec![vec![]],
        },
        lateral: RationalFit {
            poles: vec![],
            residues: vec![vec![]; 3],
        },
        max_relative_error: [0.0; 4],
        passivity_margin: 0.0,
        passivity_margin_freq_hz: 0.0,
        options: RailFitOptions::default(),
        moving: Some(Box::new(MovingFit {
            spacing_m: BAY_M,
            options: MovingFitOptions {
                positions: 4,
                factorisation: wheelrail_time::moving::Factorisation::Mean,
            },
            vertical_poles,
            lateral_poles,
            vertical,
            lateral,
            sample_error: [0.0; 4],
            midpoint_error: [0.0; 4],
        })),
    }
}

/// The exact output (u − u_ref, u̇) at time t of moving_green.md eqs (4.1)–(4.4): every
/// column driven from t = 0 by the load Σ_q A_q e^{iω_q t} (the constant part F0 = A at
/// ω = 0, from its periodic steady state (2.8) at x0; the rest from zero) moving at V from
/// x0, output u = Σ w Re(c z), u̇ = Σ w Re(c (p z + b·F)), w = 2 for a complex pole.
struct ClosedForm {
    cols: Vec<(C, bool, f64, Terms, Terms)>,
    loads: Vec<(f64, [C; 3])>,
    speed_m_s: f64,
    x0_m: f64,
    u_ref: [f64; 3],
}

impl ClosedForm {
    fn new(cols: &[TestColumn], loads: Vec<(f64, [C; 3])>, speed_m_s: f64, x0_m: f64) -> Self {
        let cols: Vec<(C, bool, f64, Terms, Terms)> = cols
            .iter()
            .map(|c| {
                let (ct, bt) = column_terms(&c.column);
                let w = if c.pole.im > 0.0 { 2.0 } else { 1.0 };
                (c.pole, c.vertical, w, ct, bt)
            })
            .collect();
        // u_ref (4.4): the mean over time of c(x0 + Vt) z_p(t) under the constant part, the
        // pairs k + k′ = 0 (at V = 0 the same pairs give the bay mean of c b F0/(−p)).
        let f0 = loads
            .iter()
            .filter(|(w, _)| *w == 0.0)
            .fold([C::new(0.0, 0.0); 3], |a, (_, f)| {
                [a[0] + f[0], a[1] + f[1], a[2] + f[2]]
            });
        let mut u_ref = [0.0; 3];
        for (p, vert, w, ct, bt) in &cols {
            for (kb, b) in bt {
                let zb = b_dot(*b, *vert, f0) / (C::new(0.0, kb * speed_m_s) - p);
                for (kc, c) in ct {
                    if (kb + kc).abs() < 1e-9 {
                        add_output(&mut u_ref, *vert, *w, *c, zb);
                    }
                }
            }
        }
        ClosedForm {
            cols,
            loads,
            speed_m_s,
            x0_m,
            u_ref,
        }
    }

    /// The load (T, N, M) at t (N, N, N m).
    fn load(&self, t: f64) -> [C; 3] {
        self.loads.iter().fold([C::new(0.0, 0.0); 3], |a, (w, f)| {
            let e = C::from_polar(1.0, w * t);
            [a[0] + f[0] * e, a[1] + f[1] * e, a[2] + f[2] * e]
        })
    }

    /// (u − u_ref, u̇) at t.
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let (v, x0) = (self.speed_m_s, self.x0_m);
        let x = x0 + v * t;
        let ft = self.load(t);
        let mut u = [0.0; 3];
        let mut ud = [0.0; 3];
        for (p, vert, w, ct, bt) in &self.cols {
            // z(t) = z_p(t) + e^{pt}(z(0) − z_p(0)), z(0) = z_p of the constant part (4.2).
            let mut z = C::new(0.0, 0.0);
            for (kb, b) in bt {
                let e0 = C::from_polar(1.0, kb * x0);
                for (wq, a) in &self.loads {
                    let nu = kb * v + wq;
                    let amp = b_dot(*b, *vert, *a) * e0 / (C::new(0.0, nu) - p);
                    z += amp * C::from_polar(1.0, nu * t);
                    if *wq != 0.0 {
                        z -= amp * (p * t).exp();
                    }
                }
            }
            let c = map_at(ct, x);
            let b = map_at(bt, x);
            let zd = p * z + b_dot(b, *vert, ft);
            add_output(&mut u, *vert, *w, c, z);
            add_output(&mut ud, *vert, *w, c, zd);
        }
        for (ui, r) in u.iter_mut().zip(self.u_ref) {
            *ui -= r;
        }
        (u, ud)
    }
}

/// u += w Re(c z) into (w2, w3, φ): vertical row w3; lateral rows w2, φ.
fn add_output(u: &mut [f64; 3], vertical: bool, w: f64, c: [C; 2], z: C) {
    if vertical {
        u[1] += w * (c[0] * z).re;
    } else {
        u[0] += w * (c[0] * z).re;
        u[2] += w * (c[1] * z).re;
    }
}

/// Drive the crate's stepper (the pass's path: `set_static_load`, `rest_at`, `free_at`,
/// the step's G and G_v, `commit_at`) with the load `cf.loads` (its constant part as F0, the
/// rest as f) for `n` steps of `h` s, and return the largest error of u − u_ref and of u̇
/// against the closed form, each relative to its largest value per dof (worst dof).
fn closed_form_error(cf: &ClosedForm, fit: &RailFit, h: f64, n: usize) -> (f64, f64) {
    let mut st = RailStepper::new(fit, h);
    let f0 = cf
        .loads
        .iter()
        .filter(|(w, _)| *w == 0.0)
        .fold([0.0; 3], |a, (_, f)| {
            [a[0] + f[0].re, a[1] + f[1].re, a[2] + f[2].re]
        });
    st.set_static_load(f0, cf.speed_m_s);
    let mut s: RailState = st.rest_at(cf.x0_m);
    let f = |k: usize| {
        let t = cf.load(k as f64 * h);
        [0, 1, 2].map(|i| t[i].re - f0[i])
    };
    let x = |k: usize| cf.x0_m + cf.speed_m_s * k as f64 * h;
    let (mut eu, mut ev, mut mu, mut mv) = ([0.0_f64; 3], [0.0_f64; 3], [0.0_f64; 3], [0.0_f64; 3]);
    for k in 0..n {
        let fr = st.free_at(&s, f(k), x(k), x(k + 1));
        let f1 = f(k + 1);
        let (ue, ve) = cf.at((k + 1) as f64 * h);
        for i in 0..3 {
            let u = fr.u[i] + (0..3).map(|j| fr.compliance[i][j] * f1[j]).sum::<f64>();
            let v = fr.v[i] + (0..3).map(|j| fr.admittance[i][j] * f1[j]).sum::<f64>();
            eu[i] = eu[i].max((u - ue[i]).abs());
            ev[i] = ev[i].max((v - ve[i]).abs());
            mu[i] = mu[i].max(ue[i].abs());
            mv[i] = mv[i].max(ve[i].abs());
        }
        st.commit_at(&mut s, f(k), f1, &fr);
    }
    let worst = |e: [f64; 3], m: [f64; 3]| (0..3).map(|i| e[i] / m[i]).fold(0.0, f64::max);
    (worst(eu, mu), worst(ev, mv))
}

/// The load of the closed-form tests: a constant (T0, N0, M0) and a harmonic at 120 Hz with a
/// phase per dof, as exponentials (ω, amplitude).
fn closed_form_loads(harmonic: bool) -> Vec<(f64, [C; 3])> {
    let mut l = vec![(0.0, [3000.0, 50_000.0, 200.0].map(|x| C::new(x, 0.0)))];
    if harmonic {
        let w = 2.0 * PI * 120.0;
        let a = [
            C::from_polar(800.0, 0.4),
            C::from_polar(1500.0, 0.0),
            C::from_polar(40.0, -0.7),
        ];
        l.push((w, a.map(|x| 0.5 * x)));
        l.push((-w, a.map(|x| 0.5 * x.conj())));
    }
    l
}

#[test]
fn moving_step_against_the_closed_form() {
    // moving_green.md §4.1 (review R5 test 1): the moving-map step (2.7) of the crate's
    // stepper, with a hand-made realisation (two vertical poles, one lateral; maps as
    // Fourier series over a 0.6 m bay, periodic and anti-periodic, every role), under a
    // constant load plus a 120 Hz harmonic moving at 27.8 m/s from x0 = 0.17 m, over 10 bays,
    // against the closed form (4.1)–(4.4): the error of u − u_ref and u̇ is O(h²) (FOH of
    // the product b F, §2.4): observed order from h, h/2, h/4 within 2 ± 0.3, and the error
    // at the finest step below 5e-5 (u) and 3e-4 (u̇) of the response.
    let cols = closed_form_columns();
    let fit = closed_form_fit(&cols);
    let v = 27.8;
    let cf = ClosedForm::new(&cols, closed_form_loads(true), v, 0.17);
    let duration = 10.0 * BAY_M / v;
    let mut errs = Vec::new();
    for q in 0..3 {
        let h = 1e-4 / f64::from(1 << q);
        let n = (duration / h).round() as usize;
        let e = closed_form_error(&cf, &fit, h, n);
        eprintln!(
            "closed form, h = {h:.3e} s: error u {:.3e}, u̇ {:.3e}",
            e.0, e.1
        );
        errs.push(e);
    }
    for w in errs.windows(2) {
        let (ou, ov) = ((w[0].0 / w[1].0).log2(), (w[0].1 / w[1].1).log2());
        eprintln!("observed order: u {ou:.3}, u̇ {ov:.3}");
        assert!((ou - 2.0).abs() < 0.3, "order of u {ou}");
        assert!((ov - 2.0).abs() < 0.3, "order of u̇ {ov}");
    }
    // Measured at h/4 = 25 µs: 1.45e-5 (u), 9.3e-5 (u̇).
    assert!(errs[2].0 < 5e-5 && errs[2].1 < 3e-4, "{:?}", errs[2]);
}

#[test]
fn frozen_moving_step_is_exact_under_a_constant_load() {
    // moving_green.md §4.1, V = 0: the maps stay at x0, the input b(x0)F is constant and the
    // FOH step is exact (time_domain.md §2.5): the stepper, started in the steady state
    // under F0 and loaded by a step f (the constant part doubled) at t = 0, equals the closed
    // form z(t) = z(0) + b(x0) f (e^{pt} − 1)/p to rounding (1e-10 of the response).
    let cols = closed_form_columns();
    let fit = closed_form_fit(&cols);
    let loads = closed_form_loads(false);
    let f0 = loads[0].1;
    let u_ref_f0 = ClosedForm::new(&cols, loads, 0.0, 0.23).u_ref;
    let h = 1e-4;
    let n = 500;
    let mut st = RailStepper::new(&fit, h);
    let f0r = f0.map(|x| x.re);
    st.set_static_load(f0r, 0.0);
    let mut s = st.rest_at(0.23);
    let (mut err, mut max) = (0.0_f64, 0.0_f64);
    for (i, r) in st
        .moving()
        .unwrap()
        .reference_displacement()
        .iter()
        .enumerate()
    {
        assert!(
            (r - u_ref_f0[i]).abs() <= 1e-12 * u_ref_f0[i].abs().max(1e-30),
            "u_ref {r} vs {}",
            u_ref_f0[i]
        );
    }
    for k in 0..n {
        let fr = st.free_at(&s, f0r, 0.23, 0.23);
        let t = (k + 1) as f64 * h;
        // Closed form: the steady state under F0 plus the response to the step F0 from zero.
        let mut u = [0.0; 3];
        for c in &cols {
            let (ct, bt) = column_terms(&c.column);
            let w = if c.pole.im > 0.0 { 2.0 } else { 1.0 };
            let b = map_at(&bt, 0.23);
            let cx = map_at(&ct, 0.23);
            let bf = b_dot(b, c.vertical, f0);
            let z = bf / (-c.pole) + bf * ((c.pole * t).exp() - 1.0) / c.pole;
            add_output(&mut u, c.vertical, w, cx, z);
        }
        for i in 0..3 {
            let got = fr.u[i] + (0..3).map(|j| fr.compliance[i][j] * f0r[j]).sum::<f64>();
            let expect = u[i] - u_ref_f0[i];
            err = err.max((got - expect).abs() / u[i].abs());
            max = max.max(expect.abs() / u[i].abs());
        }
        st.commit_at(&mut s, f0r, f0r, &fr);
    }
    eprintln!(
        "frozen, constant load: largest error {err:.3e} of |u| (u − u_ref up to {max:.3e} of |u|)"
    );
    assert!(err < 1e-10, "{err}");
}

/// A realisation whose `Output` and `Input` columns are anti-periodic (ε = 1 on the series,
/// the unit map periodic: ε_c ≠ ε_b, moving_green.md §2.5), with a periodic output column so
/// that u_ref ≠ 0, and an odd number of lateral columns (the last alone in its state pair).
fn mixed_eps_columns() -> Vec<TestColumn> {
    let two_pi = 2.0 * PI;
    let pv = C::new(-20.0, 190.0) * two_pi;
    let pl = C::new(-35.0, 430.0) * two_pi;
    let series = |s: f64, seed: f64| -> Vec<[C; 2]> {
        (-2..=2)
            .map(|m| {
                let m = m as f64;
                let d = s / (1.0 + m * m);
                [
                    C::new((1.1 * m + seed).cos(), 0.5 * (0.8 * m - seed).sin()) * d,
                    C::new(0.3 * (m + seed).sin(), 0.7 * (0.6 * m + 2.0 * seed).cos()) * d,
                ]
            })
            .collect()
    };
    let col = |antiperiodic, coefficients, role| Column {
        antiperiodic,
        coefficients,
        role,
    };
    let tc = |pole, vertical, column| TestColumn {
        pole,
        vertical,
        column,
    };
    vec![
        tc(pv, true, col(false, series(4e-4, 0.2), Role::Output(0))),
        tc(pv, true, col(true, series(1e-3, 0.9), Role::Output(0))),
        tc(pv, true, col(true, series(1e-3, 1.7), Role::Input(0))),
        tc(pl, false, col(true, series(3e-4, 0.4), Role::Output(1))),
        tc(pl, false, col(true, series(3e-4, 2.6), Role::Input(0))),
        tc(pl, false, col(false, series(2e-2, 1.3), Role::Symmetric)),
    ]
}

#[test]
fn antiperiodic_output_and_input_columns_against_the_closed_form() {
    // moving_green.md §2.5 (2.8), (2.10), §4.1: in an anti-periodic `Output` or `Input`
    // column only the series carries ε = 1; its unit map is periodic, so the column's input
    // has the wavenumbers 2πm/L (Output) and it has no pair k_c + k_b = 0 in u_ref. The
    // closed form (4.1)–(4.4) takes each map's own wavenumbers; the stepper (u_ref of
    // `set_static_load`, the start state of `rest_at`, the step 2.7) must equal it: u_ref to
    // 1e-12, the pass at the closed-form test's order 2 and error bounds. (With ε applied to
    // both maps, u_ref had a spurious term and the start state a wrong input phase.)
    let cols = mixed_eps_columns();
    let fit = closed_form_fit(&cols);
    let v = 27.8;
    let cf = ClosedForm::new(&cols, closed_form_loads(true), v, 0.17);
    let f0 = closed_form_loads(false)[0].1.map(|x| x.re);
    let mut st = RailStepper::new(&fit, 1e-4);
    st.set_static_load(f0, v);
    let u_ref = st.moving().unwrap().reference_displacement();
    eprintln!("u_ref stepper {u_ref:?}, closed form {:?}", cf.u_ref);
    for i in 0..3 {
        assert!(
            (u_ref[i] - cf.u_ref[i]).abs() <= 1e-12 * cf.u_ref[i].abs().max(1e-30),
            "u_ref[{i}] {} vs {}",
            u_ref[i],
            cf.u_ref[i]
        );
    }
    let duration = 10.0 * BAY_M / v;
    let mut errs = Vec::new();
    for q in 1..3 {
        let h = 1e-4 / f64::from(1 << q);
        let e = closed_form_error(&cf, &fit, h, (duration / h).round() as usize);
        eprintln!("mixed ε, h = {h:.3e} s: error u {:.3e}, u̇ {:.3e}", e.0, e.1);
        errs.push(e);
    }
    let (ou, ov) = (
        (errs[0].0 / errs[1].0).log2(),
        (errs[0].1 / errs[1].1).log2(),
    );
    eprintln!("observed order: u {ou:.3}, u̇ {ov:.3}");
    assert!(
        (ou - 2.0).abs() < 0.3 && (ov - 2.0).abs() < 0.3,
        "{ou} {ov}"
    );
    assert!(errs[1].0 < 5e-5 && errs[1].1 < 3e-4, "{:?}", errs[1]);
}

#[test]
fn rest_has_the_shape_of_the_moving_columns() {
    // moving_green.md §2.4: a moving rail has one state per column (3 vertical columns on 2
    // poles, 3 lateral columns in 2 pairs here), not one per bay-mean pole (none in this
    // hand-made fit). `rest()` is the zero state of that shape, and it is the periodic state
    // (2.8) under a zero static load at any position (an independent construction: the
    // closed form's state is zero under a zero load).
    let mut cols = closed_form_columns();
    cols.extend(
        mixed_eps_columns()
            .into_iter()
            .filter(|c| !c.vertical)
            .take(1),
    );
    let fit = closed_form_fit(&cols);
    let st = RailStepper::new(&fit, 1e-4);
    let zero = st.rest();
    assert_eq!(zero.vertical.len(), 3);
    assert_eq!(zero.lateral.len(), 2);
    assert!(zero.vertical.iter().all(|z| z.norm() == 0.0));
    assert!(zero.lateral.iter().flatten().all(|z| z.norm() == 0.0));
    for x in [0.0, 0.17, 0.95] {
        assert_eq!(st.rest_at(x), zero, "x = {x}");
    }
    let mut loaded = st.clone();
    loaded.set_static_load([3000.0, 50_000.0, 200.0], 27.8);
    let r = loaded.rest_at(0.17);
    assert_eq!(r.vertical.len(), zero.vertical.len());
    assert_eq!(r.lateral.len(), zero.lateral.len());
    // The unused second slot of the last lateral pair stays zero.
    assert_eq!(r.lateral[1][1], C::new(0.0, 0.0));
}

#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "state of another realisation")]
fn a_state_of_another_shape_is_refused() {
    // moving_green.md §2.4: the step zips the columns with the state; a state of another
    // shape (here the fixed realisation's, one per pole of a continuous-like fit) would be
    // truncated silently — debug builds refuse it.
    let fit = closed_form_fit(&closed_form_columns());
    let st = RailStepper::new(&fit, 1e-4);
    let wrong = RailState {
        vertical: vec![C::new(0.0, 0.0); 2],
        lateral: vec![[C::new(0.0, 0.0); 2]; 1],
    };
    let _ = st.free_at(&wrong, [0.0; 3], 0.0, 1e-3);
}

/// The bay mean over 32 positions of the core's causal Floquet receptance at `freq_hz`, as
/// the 3 × 3 matrix of [`RailFit::receptance`] ((T, N, M) → (w2, w3, φ)).
fn floquet_bay_mean(model: &Model, freq_hz: f64) -> [[C; 3]; 3] {
    let n = 32;
    let xs: Vec<f64> = (0..n).map(|k| BAY_M * k as f64 / n as f64).collect();
    let rec = discrete_receptances(model, &[freq_hz], &xs).unwrap();
    let z = C::new(0.0, 0.0);
    let mut m = [[z; 3]; 3];
    for r in rec.iter().map(|r| r[0]) {
        let a = [[r.h22, z, r.h24], [z, r.h33, z], [r.h24, z, r.h44]];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += a[i][j] / n as f64;
            }
        }
    }
    m
}

/// −2 Σ_n nΩ Re(i F̂ᴴ H F̂)/… : the mean power of the load harmonics `fh[n]` (n ≥ 1, at nΩ)
/// into a time-invariant receptance `h(n)`: Σ_{n≥1} 2 Re(F̂_nᴴ i nΩ H(nΩ) F̂_n) (W).
fn invariant_power(fh: &[[C; 3]], om: f64, h: impl Fn(usize) -> [[C; 3]; 3]) -> f64 {
    let mut p = 0.0;
    for (n, f) in fh.iter().enumerate().skip(1) {
        let hm = h(n);
        let w = C::new(0.0, n as f64 * om);
        for i in 0..3 {
            for j in 0..3 {
                p += 2.0 * (f[i].conj() * w * hm[i][j] * f[j]).re;
            }
        }
    }
    p
}

/// The rolling-drag budget of the smooth pass's periodic state on the discrete track
/// (moving_green.md §4.2), all in W: the pass's mean rail power over its last 5 bays and its
/// split F0·⟨u̇⟩ / ⟨f·u̇⟩; the same from the closed form (2.10) of the realisation's periodic
/// state under the pass's load harmonics (total and per dof T, N, M); under F0 alone; the
/// time-invariant part (bay-mean receptance) with the fit and with the core's Floquet bay
/// mean (harmonics n ≤ 12).
#[derive(Debug)]
struct DragBudget {
    pass_w: f64,
    pass_static_w: f64,
    pass_fluctuation_w: f64,
    closed_w: f64,
    closed_dof_w: [f64; 3],
    static_only_w: f64,
    invariant_fit_w: f64,
    invariant_floquet_w: f64,
}

fn drag_budget(model: &Model, fit: &RailFit) -> DragBudget {
    let v = model.operating.speed_m_s;
    let per_bay = 2160;
    let h = BAY_M / v / per_bay as f64;
    let bays = 12;
    let last = 5;
    let pass = Pass::new(
        model,
        fit,
        Roughness::Smooth,
        PassOptions {
            step_s: h,
            duration_s: bays as f64 * per_bay as f64 * h,
            record_every: 100,
            ..Default::default()
        },
    )
    .unwrap()
    .keep_rail_loads(true);
    let (h, steps) = pass.step();
    assert_eq!(steps, bays * per_bay);
    let n1 = steps - last * per_bay;
    let mut st = pass.start();
    pass.advance(&mut st, n1, &mut go()).unwrap();
    let (w1, wf1) = (st.energy.rail_j, st.energy.rail_fluctuation_j);
    pass.advance(&mut st, steps - n1, &mut go()).unwrap();
    let span = (steps - n1) as f64 * h;
    let pass_w = (st.energy.rail_j - w1) / span;
    let pass_fluctuation_w = (st.energy.rail_fluctuation_j - wf1) / span;
    let loads = st.loads.clone().unwrap();
    // F0 as the pass computes it (the static contact's rail loads).
    let c = pass.contact();
    let f0 = c.rail_loads(
        c.load_n,
        pass.steady().q[1],
        &c.kinematics([0.0; 3], 0.0, 0.0),
    );
    // Load harmonics f̂_n of the last bays (loads[k] is f at t_{k+1}), n = 0 … 24.
    let om = 2.0 * PI * v / BAY_M;
    let tail = &loads[n1..];
    let fh: Vec<[C; 3]> = (0..=24)
        .map(|n| {
            let mut a = [C::new(0.0, 0.0); 3];
            for (k, f) in tail.iter().enumerate() {
                let t = (n1 + k + 1) as f64 * h;
                let e = C::from_polar(1.0 / tail.len() as f64, -(n as f64) * om * t);
                for i in 0..3 {
                    a[i] += f[i] * e;
                }
            }
            a
        })
        .collect();
    // The realisation's periodic state (2.10) under F0 + Σ f̂_n e^{inΩt}: ⟨F·u̇⟩ over a bay.
    let mut rs = RailStepper::new(fit, h);
    rs.set_static_load(f0, v);
    let mut harm: Vec<(i64, [C; 3])> = Vec::new();
    for (n, f) in fh.iter().enumerate() {
        let fn_ = if n == 0 {
            [0, 1, 2].map(|i| f[i] + f0[i])
        } else {
            *f
        };
        harm.push((n as i64, fn_));
        if n > 0 {
            harm.push((-(n as i64), fn_.map(|x| x.conj())));
        }
    }
    let s = 256;
    let mean_power = |harm: &[(i64, [C; 3])]| -> [f64; 3] {
        let mut p = [0.0; 3];
        for k in 0..s {
            let t = k as f64 * BAY_M / v / s as f64;
            let hk: Vec<(i64, [C; 3])> = harm
                .iter()
                .map(|(n, f)| (*n, f.map(|x| x * C::from_polar(1.0, *n as f64 * om * t))))
                .collect();
            let x = v * t;
            let state = rs.rest_periodic(x, &hk).unwrap();
            let ft: [f64; 3] = [0, 1, 2].map(|i| hk.iter().map(|(_, f)| f[i]).sum::<C>().re);
            let (_, ud, _) = rs
                .moving_output(&state, [0, 1, 2].map(|i| ft[i] - f0[i]), x)
                .unwrap();
            for i in 0..3 {
                p[i] += ft[i] * ud[i] / s as f64;
            }
        }
        p
    };
    let closed_dof_w = mean_power(&harm);
    let freq = |n: usize| n as f64 * om / (2.0 * PI);
    for n in 1..=6 {
        let one = |h: [[C; 3]; 3]| invariant_power(&[fh[0], fh[n]], om * n as f64, |_| h);
        eprintln!(
            "  n = {n} ({:.1} Hz): f̂ {:.2} {:.2} {:.2} N; invariant power fit {:.4e} W, Floquet {:.4e} W",
            freq(n),
            fh[n][0],
            fh[n][1],
            fh[n][2],
            one(fit.receptance(freq(n))),
            one(floquet_bay_mean(model, freq(n)))
        );
    }
    DragBudget {
        pass_w,
        pass_static_w: pass_w - pass_fluctuation_w,
        pass_fluctuation_w,
        closed_w: closed_dof_w.iter().sum(),
        closed_dof_w,
        static_only_w: mean_power(&[(0, f0.map(|x| C::new(x, 0.0)))]).iter().sum(),
        invariant_fit_w: invariant_power(&fh[..=12], om, |n| fit.receptance(freq(n))),
        invariant_floquet_w: invariant_power(&fh[..=12], om, |n| floquet_bay_mean(model, freq(n))),
    }
}

#[test]
fn rolling_drag_of_the_realisation_in_closed_form() {
    // moving_green.md §4.2 (review R1.5): the mean rail power of the smooth pass's periodic
    // state (L = 0.6 m, 27.8 m/s, causal deck, `Mean` split) is negative, and this test pins
    // where that comes from (measured: pass −0.2424 W, closed form −0.2422 W; F0 alone
    // 4e-13 W; time-invariant part fit 0.1129 W, Floquet 0.1127 W):
    // (1) the pass's mean power equals the closed form (2.10) of its realisation's periodic
    //     state under the pass's own load harmonics, to 1 % of |P| (not a step or start error);
    // (2) under the constant load F0 alone the `Mean` realisation's mean power is zero
    //     (1e-9 W: the frozen kernel has no drag of its own, §4.2);
    // (3) the time-invariant part (bay-mean receptance) is positive and the fit's equals the
    //     core's Floquet one to 1 % (the fit is passive and accurate at the lines nΩ);
    // (4) so the negative total is the parametric part of the time-varying maps (< 0).
    let model = discrete_causal(BAY_M);
    let b = drag_budget(&model, fit());
    eprintln!(
        "pass {:.5} W (F0·⟨u̇⟩ {:.5}, ⟨f·u̇⟩ {:.5}); closed form {:.5} W (T, N, M: {:.5?}); F0 alone {:.2e} W; time-invariant part fit {:.5} / Floquet {:.5} W",
        b.pass_w,
        b.pass_static_w,
        b.pass_fluctuation_w,
        b.closed_w,
        b.closed_dof_w,
        b.static_only_w,
        b.invariant_fit_w,
        b.invariant_floquet_w
    );
    assert!(
        (b.pass_w - b.closed_w).abs() < 0.01 * b.closed_w.abs(),
        "pass {} W vs closed form {} W",
        b.pass_w,
        b.closed_w
    );
    assert!(b.static_only_w.abs() < 1e-9, "{}", b.static_only_w);
    assert!(b.invariant_floquet_w > 0.0);
    assert!(
        (b.invariant_fit_w - b.invariant_floquet_w).abs() < 0.01 * b.invariant_floquet_w,
        "invariant part: fit {} W vs Floquet {} W",
        b.invariant_fit_w,
        b.invariant_floquet_w
    );
    // If this fails the rolling drag's sign has changed: update moving_green.md §4.2.
    assert!(
        b.closed_w - b.invariant_fit_w < 0.0,
        "parametric part {} W",
        b.closed_w - b.invariant_fit_w
    );
}

#[test]
#[ignore = "exploration (moving_green.md §4.2): the drag budget of the Output and Symmetric splits"]
fn rolling_drag_of_the_other_splits() {
    let model = discrete_causal(BAY_M);
    for f in [
        wheelrail_time::moving::Factorisation::Output,
        wheelrail_time::moving::Factorisation::Symmetric,
    ] {
        let fit = wheelrail_time::moving::fit_discrete(
            &model,
            RailFitOptions {
                tolerance: 1e3,
                ..Default::default()
            },
            MovingFitOptions {
                factorisation: f,
                ..Default::default()
            },
        )
        .unwrap();
        let b = drag_budget(&model, &fit);
        eprintln!("{f:?}: {b:?}");
    }
}
