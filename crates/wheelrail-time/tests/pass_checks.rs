//! Convergence with the step, loss of contact against an independent integration, energy
//! balance, bad input (time_domain.md §4, §5).
use std::f64::consts::PI;

use num_complex::Complex64 as C;
use wheelrail::Model;
use wheelrail_time::creep::{FastsimForm, LawKind};
use wheelrail_time::pass::{FastsimIteration, Pass, PassOptions};
use wheelrail_time::rail::RailFit;
use wheelrail_time::roughness::Profile;
use wheelrail_time::vfit::RationalFit;
use wheelrail_time::Error;

use crate::common::reference_fit as fit;

use crate::common::{
    broadband, deviations, fastsim_scheme, go, rail_dissipation_parseval, ripple, Scheme,
};

#[test]
fn second_order_in_the_step() {
    // Reference ripple (nonlinear regime), 1 kHz: the harmonic P′ and Q′y at h, h/2, h/4.
    // Successive differences fall by ≈ 4 (order 2): ratio in [3, 5].
    let m = Model::reference();
    let v = m.operating.speed_m_s;
    let mut res = Vec::new();
    for h in [1e-5, 5e-6, 2.5e-6] {
        let p = Pass::new(
            &m,
            fit(),
            ripple(5e-6, 0.33e-3, v / 1000.0, None),
            PassOptions {
                step_s: h,
                duration_s: 0.12,
                record_every: 100_000,
                ..Default::default()
            },
        )
        .unwrap();
        let hm = p.run(&mut go()).unwrap().harmonic.unwrap();
        res.push([hm.p_n, hm.qy_n]);
    }
    for q in 0..2 {
        let d1 = (res[0][q] - res[1][q]).norm();
        let d2 = (res[1][q] - res[2][q]).norm();
        eprintln!(
            "quantity {q}: differences {d1:.3e}, {d2:.3e}, ratio {:.2}",
            d1 / d2
        );
        assert!(d1 / d2 > 3.0 && d1 / d2 < 5.0, "ratio {}", d1 / d2);
        assert!(d1 < 0.01 * res[2][q].norm());
    }
}

/// A rail that is a single mass–spring–damper vertically (m, k, c) and nearly rigid
/// laterally: H33 = 1/(m s² + c s + k).
fn oscillator_rail(m: f64, k: f64, c: f64) -> RailFit {
    let w0 = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    let p = C::new(-z * w0, w0 * (1.0 - z * z).sqrt());
    let r = 1.0 / (m * (p - p.conj()));
    let mut f = fit().clone();
    f.vertical = RationalFit {
        poles: vec![p],
        residues: vec![vec![r]],
    };
    // Lateral: 1e-12 m/N and 1e-10 rad/(N m) statically, 5 kHz, 10 % damping.
    let pl = C::new(-0.1 * 2.0 * PI * 5000.0, 2.0 * PI * 5000.0 * 0.995);
    let s0 = |h0: f64| {
        // static value of r/(−p) + conj = h0 → r = h0 |p|²/(−2 Re p)… solve 2 Re(r/(−p)) = h0 with r imaginary.
        let rr = C::new(0.0, 1.0);
        let v = 2.0 * (rr / (-pl)).re;
        rr * (h0 / v)
    };
    f.lateral = RationalFit {
        poles: vec![pl],
        residues: vec![vec![s0(1e-12)], vec![C::new(0.0, 0.0)], vec![s0(1e-10)]],
    };
    f
}

#[test]
fn loss_of_contact_matches_an_independent_oscillator() {
    // A 100 kg rail mass on k = 1e8 N/m (ζ = 0.05) under the fixed wheel, crown contact
    // (α = 0, ψ = 0), ripple 100 µm at 500 Hz: the wheel loses contact every period.
    // Independent: m ẅ + c ẇ + k w = P − P0, P = C_H max(δ0 + Δ(Vt) − w, 0)^{3/2}, RK4 at
    // h/20. Tolerances: max P within 1 %, loss-of-contact fraction within 0.01.
    let mut model = Model::reference();
    model.operating.location_rad = 0.0;
    model.wheel.conicity_rad = 0.05;
    let (mr, kr): (f64, f64) = (100.0, 1e8);
    let cr = 2.0 * 0.05 * (kr * mr).sqrt();
    let rail = oscillator_rail(mr, kr, cr);
    let v = model.operating.speed_m_s;
    let lambda = v / 500.0;
    let delta = 100e-6;
    let rough = ripple(delta, 0.0, lambda, None);
    let h = 1e-5;
    let dur = 0.1;
    let pass = Pass::new(
        &model,
        &rail,
        rough.clone(),
        PassOptions {
            step_s: h,
            duration_s: dur,
            record_every: 1,
            ..Default::default()
        },
    )
    .unwrap();
    let out = pass.run(&mut go()).unwrap();
    let c = pass.contact();
    let (ch, d0, p0) = (c.hertz_constant, c.delta0_m, c.load_n);
    // Independent RK4.
    let hs = pass.step().0 / 20.0;
    let n = (dur / hs).round() as usize;
    let force = |t: f64, w: f64| {
        let d = d0 + rough.at(v * t).displacement_m - w;
        if d > 0.0 {
            ch * d.powf(1.5)
        } else {
            0.0
        }
    };
    let acc = |t: f64, w: f64, wd: f64| (force(t, w) - p0 - cr * wd - kr * w) / mr;
    let (mut w, mut wd) = (0.0, 0.0);
    let (mut pmax, mut lost) = (0.0_f64, 0usize);
    let tail = n / 2;
    for i in 0..n {
        let t = i as f64 * hs;
        let k1 = (wd, acc(t, w, wd));
        let k2 = (
            wd + 0.5 * hs * k1.1,
            acc(t + 0.5 * hs, w + 0.5 * hs * k1.0, wd + 0.5 * hs * k1.1),
        );
        let k3 = (
            wd + 0.5 * hs * k2.1,
            acc(t + 0.5 * hs, w + 0.5 * hs * k2.0, wd + 0.5 * hs * k2.1),
        );
        let k4 = (wd + hs * k3.1, acc(t + hs, w + hs * k3.0, wd + hs * k3.1));
        w += hs / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        wd += hs / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        if i >= tail {
            let p = force(t + hs, w);
            pmax = pmax.max(p);
            if p <= 0.0 {
                lost += 1;
            }
        }
    }
    let lost_frac = lost as f64 / (n - tail) as f64;
    let hp = &out.history.p_n;
    let half = hp.len() / 2;
    let tmax = hp[half..].iter().cloned().fold(0.0, f64::max);
    let tlost = hp[half..].iter().filter(|&&p| p <= 0.0).count() as f64 / (hp.len() - half) as f64;
    eprintln!("max P {tmax:.1} vs {pmax:.1}; loss of contact {tlost:.4} vs {lost_frac:.4}");
    assert!(lost_frac > 0.05, "the case must lose contact");
    assert!((tmax / pmax - 1.0).abs() < 0.01);
    assert!((tlost - lost_frac).abs() < 0.01);
}

#[test]
fn energy_balance_over_a_pass() {
    energy_balance(LawKind::FullSlip { tabulated: true }, fastsim_scheme(false));
}

#[test]
fn energy_balance_over_a_pass_with_fastsim() {
    // The same closure with transient FASTSIM (20 × 20, the default form of time_domain.md
    // §3.5 g): the identity of §4.3 holds for any law.
    energy_balance(LawKind::Fastsim { nx: 20, ny: 20 }, fastsim_scheme(false));
}

#[test]
fn energy_balance_over_a_pass_with_the_fast_fastsim_scheme() {
    // The same with FASTSIM's fast scheme (`Merged`, one evaluation per step,
    // time_domain.md §3.5 h): the forces used by the dynamics are those of the linearised
    // law, so the closure holds as for any law.
    energy_balance(LawKind::Fastsim { nx: 20, ny: 20 }, fastsim_scheme(true));
}

/// The energy closure of time_domain.md §4.3 over a pass with `law` and FASTSIM `scheme`.
pub(crate) fn energy_balance(law: LawKind, scheme: Scheme) {
    // 20 periods of the reference ripple at 600 Hz between fades, from rest to rest (the
    // run continues 0.25 s after the ripple; the fitted rail's slow poles still hold a
    // static deflection then, so F0·u(T) ≠ 0 and only f = F − F0 is compared with Parseval). drive + kick = friction + rail + ΔU_H to 1e-3
    // of the total, and the rail's work equals its dissipation from the spectrum of the
    // loads, (1/π)∫ω fᴴ(−Im H_fit)f dω (Parseval), to 1e-3 of it.
    let m = Model::reference();
    let v = m.operating.speed_m_s;
    let lambda = v / 600.0;
    let pass = Pass::new(
        &m,
        fit(),
        ripple(5e-6, 0.33e-3, lambda, Some(20.0)),
        PassOptions {
            law,
            step_s: 1e-5,
            duration_s: 0.35,
            record_every: 1000,
            fastsim_form: scheme.0,
            fastsim_iteration: scheme.1,
            ..Default::default()
        },
    )
    .unwrap()
    .keep_rail_loads(true);
    let out = pass.run(&mut go()).unwrap();
    let e = out.energy;
    let total = e.drive_j.abs();
    eprintln!(
        "{e:?}, imbalance {:.3e} of total, {:.3e} of rail",
        e.imbalance_j() / total,
        e.imbalance_j() / e.rail_j
    );
    assert!(e.imbalance_j().abs() < 1e-3 * total);
    // Parseval with the FOH spectrum f̂(ω) = h·DFT·sinc²(ωh/2).
    let loads = out.rail_load_history.unwrap();
    let h = pass.step().0;
    let diss = rail_dissipation_parseval(&loads, h, fit());
    eprintln!(
        "rail work {:.6} J (fluctuation {:.6} J), Parseval {:.6} J",
        e.rail_j, e.rail_fluctuation_j, diss
    );
    assert!(((e.rail_fluctuation_j - diss) / diss).abs() < 1e-3);
}

#[test]
fn bad_input_is_a_typed_error() {
    let m = Model::reference();
    let v = m.operating.speed_m_s;
    let r = ripple(5e-6, 0.0, 0.1, None);
    let e = Pass::new(
        &m,
        fit(),
        r.clone(),
        PassOptions {
            step_s: 2e-5,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(e, Error::StepTooLarge { f_max_hz, .. } if (f_max_hz - 5000.0).abs() < 1e-9),
        "{e}"
    );
    let e = Pass::new(
        &m,
        fit(),
        ripple(5e-6, 0.0, 0.01, None),
        PassOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, Error::WavelengthTooShort { .. }), "{e}");
    // A ripple at V/λ above 5 kHz tightens the step rule before the contact limit bites.
    let _ = v;
    assert!(matches!(
        LawKind::from_name("fastsim2"),
        Err(Error::UnknownName { .. })
    ));
    assert!(matches!(
        Profile::new(vec![0.0, 1.0, 0.5], vec![0.0; 3], vec![0.0; 3], false),
        Err(Error::BadProfile { index: 2, .. })
    ));
    assert!(matches!(
        Profile::new(vec![0.0, 1.0], vec![0.0, f64::NAN], vec![0.0; 2], false),
        Err(Error::BadProfile { index: 1, .. })
    ));
    let msg = Pass::new(
        &m,
        fit(),
        r,
        PassOptions {
            step_s: 2e-5,
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("step_s") && msg.contains("at most"), "{msg}");
}

#[test]
fn a_resumed_pass_is_bit_identical() {
    // 3000 steps, JSON round trip of the state, 3000 more = 6000 straight (serde state).
    let m = Model::reference();
    let v = m.operating.speed_m_s;
    let p = Pass::new(
        &m,
        fit(),
        ripple(5e-6, 0.33e-3, v / 700.0, None),
        PassOptions {
            duration_s: 0.06,
            record_every: 50,
            ..Default::default()
        },
    )
    .unwrap();
    let straight = p.run(&mut go()).unwrap();
    let mut st = p.start();
    p.advance(&mut st, 3000, &mut go()).unwrap();
    let json = serde_json::to_string(&st).unwrap();
    let mut st2: wheelrail_time::pass::PassState = serde_json::from_str(&json).unwrap();
    p.advance(&mut st2, usize::MAX / 2, &mut go()).unwrap();
    let resumed = p.finish(st2);
    assert_eq!(straight, resumed);
}

#[test]
fn fastsim_forms_agree_on_the_broadband_pass() {
    // The benchmark's pass (broadband roughness 20–160 mm, continuous track, 10 µs step,
    // FASTSIM 50 × 50; benches/pass.rs), 3 ms: the forms of time_domain.md §3.5 f, g
    // (`Flat`, the default; `Strips`, parallel; `Buffered`, the former) against the
    // reference sub-step form (the same scheme, so the tolerances are far below the
    // brief's 1e-3 P0): P, Q_x, Q_y within 1e-6 of P0, M_z within 1e-6 of P0 × 10 mm (≥ the
    // contact half-width b), the slip fraction within one cell, the same mean iterations.
    let run = |form: FastsimForm| broadband(form, FastsimIteration::Chord, 0.003);
    let reference = run(FastsimForm::Substeps);
    for form in [
        FastsimForm::Flat,
        FastsimForm::Strips,
        FastsimForm::Buffered,
    ] {
        let out = run(form);
        let (d, ds) = deviations(&out, &reference);
        eprintln!("{form:?}: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}");
        assert!(d.iter().all(|x| *x < 1e-6), "{form:?}: {d:?}");
        // one cell of 50 strips × ≥ 50 cells
        assert!(ds <= 1.0 / 2500.0, "{form:?}");
        assert!(out.history.slip_fraction.iter().any(|s| *s > 0.0));
        assert!((out.summary.mean_iterations - reference.summary.mean_iterations).abs() < 0.01);
    }
}

#[test]
fn fast_fastsim_scheme_matches_the_reference_on_the_broadband_pass() {
    // The benchmark's pass (broadband roughness 20–160 mm, continuous track, 10 µs step,
    // FASTSIM 50 × 50; benches/pass.rs), 50 ms: the approximations of time_domain.md §3.5 h
    // (`Merged`: one projection per rail step; the single evaluation per step of §4.1;
    // both) against the reference (`Substeps`, the chord iteration to 1e-7 P0): P, Q_x,
    // Q_y within 1e-3 P0, M_z within 1e-3 P0 × 10 mm, the slip fraction within one cell
    // per strip (ny / the 50 × 50 grid's ≥ 2500 patch cells = 0.02).
    let reference = broadband(FastsimForm::Substeps, FastsimIteration::Chord, 0.05);
    let mut bad = false;
    for (form, single) in [
        (FastsimForm::Merged, FastsimIteration::Chord),
        (FastsimForm::Flat, FastsimIteration::Linearised),
        (FastsimForm::Flat, FastsimIteration::Corrected),
        (FastsimForm::Merged, FastsimIteration::Corrected),
    ] {
        let out = broadband(form, single, 0.05);
        let (d, ds) = deviations(&out, &reference);
        eprintln!(
            "{form:?}, {single:?}: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}; \
             slip fraction {ds:.2e}; evaluations per step {:.3} (reference {:.3})",
            out.summary.mean_iterations, reference.summary.mean_iterations
        );
        bad |= !(d.iter().all(|x| *x < 1e-3) && ds <= 50.0 / 2500.0);
        if form == FastsimForm::Merged && single == FastsimIteration::Chord {
            // the same numbers here: no path slips at an inner sub-step and not at the end
            bad |= !d.iter().all(|x| *x < 1e-10);
        }
    }
    assert!(!bad);
}
