//! The fast FASTSIM step of issue 13 §5 (time_domain.md §3.5 i, §4.1): the `Fused` form
//! against the sub-step reference on the benchmark's broadband pass, and the single
//! evaluation with the state shift (`Fused` + `Linearised`) against the reference, the
//! small-amplitude loop (1 %, 1°) and the energy closure (1e-3).
use std::f64::consts::PI;
use std::ops::ControlFlow;

use num_complex::Complex64 as C;
use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::contact::low_spin::LowSpinLaw;
use wheelrail::coupling::single_point::Input;
use wheelrail::geometry::SteadyGeometry;
use wheelrail::params::{Damping, Linearisation, Transient};
use wheelrail::Model;
use wheelrail_time::creep::{CreepInput, FastsimForm, Friction, Law, LawKind, LawState};
use wheelrail_time::pass::{FastsimIteration, Pass, PassOptions};
use wheelrail_time::roughness::{Ripple, Roughness};

use crate::common::{causal, causal_fit, go, rail_dissipation_parseval, reference_fit as fit};

fn ripple(delta: f64, psi: f64, lambda: f64, periods: Option<f64>) -> Roughness {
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
fn broadband(
    form: FastsimForm,
    it: FastsimIteration,
    duration_s: f64,
) -> wheelrail_time::pass::PassOutput {
    let m = Model::reference();
    let bands: Vec<(i32, f64)> = (-17..=-8).map(|n| (n, 0.0)).collect();
    let rough = Roughness::from_spectrum(&bands, 4, 1, 66.0).unwrap();
    let pass = Pass::new(
        &m,
        fit(),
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
fn deviations(
    a: &wheelrail_time::pass::PassOutput,
    b: &wheelrail_time::pass::PassOutput,
) -> ([f64; 4], f64) {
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

#[test]
fn fused_form_equals_the_substep_reference_on_the_broadband_pass() {
    // The same scheme regrouped (time_domain.md §3.5 i), 10 ms of the benchmark's pass with
    // the chord iteration: P, Q_x, Q_y within 1e-6 P0 and M_z within 1e-6 P0 × 10 mm (the
    // tolerance of the other exact forms, §3.5 g), the slip fraction within one cell, the
    // same iterations.
    let reference = broadband(FastsimForm::Substeps, FastsimIteration::Chord, 0.01);
    let out = broadband(FastsimForm::Fused, FastsimIteration::Chord, 0.01);
    let (d, ds) = deviations(&out, &reference);
    eprintln!(
        "Fused, Chord: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}; slip fraction {ds:.2e}"
    );
    assert!(d.iter().all(|x| *x < 1e-6), "{d:?}");
    assert!(ds <= 1.0 / 2500.0, "{ds}");
    assert!(out.history.slip_fraction.iter().any(|s| *s > 0.0));
    assert!((out.summary.mean_iterations - reference.summary.mean_iterations).abs() < 0.01);
}

#[test]
fn single_evaluation_with_the_state_shift_follows_the_reference_on_the_broadband_pass() {
    // `Fused` + `Linearised` and `Flat` + `Linearised` (one law evaluation per step, the
    // state shifted to the solution, time_domain.md §3.5 i, §4.1) against `Substeps` with the chord iteration to 1e-7 P0,
    // 50 ms of the benchmark's pass: P, Q_x, M_z/10 mm within 2e-5 P0, Q_y within 1e-4 P0,
    // the slip fraction within 2e-3 (5 cells in 2500); ≤ 1.02 evaluations per step.
    let reference = broadband(FastsimForm::Substeps, FastsimIteration::Chord, 0.05);
    for form in [FastsimForm::Fused, FastsimForm::Flat] {
        let out = broadband(form, FastsimIteration::Linearised, 0.05);
        let (d, ds) = deviations(&out, &reference);
        eprintln!(
            "{form:?}, Linearised: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}; slip \
             fraction {ds:.2e}; evaluations per step {:.3} (reference {:.3})",
            out.summary.mean_iterations, reference.summary.mean_iterations
        );
        assert!(
            d[0] < 2e-5 && d[1] < 2e-5 && d[3] < 2e-5 && d[2] < 1e-4,
            "{form:?}: {d:?}"
        );
        assert!(ds <= 2e-3, "{form:?}: {ds}");
        assert!(out.summary.mean_iterations < 1.02);
    }
}

#[test]
fn single_evaluation_with_the_state_shift_closes_the_energy() {
    // The energy closure of §4.3 with FASTSIM 20 × 20, `Fused` + `Linearised`: 1e-3 of the
    // total, and the rail's work against Parseval to 1e-3.
    energy_balance(LawKind::Fastsim { nx: 20, ny: 20 });
}

struct Case {
    model: Model,
    law: LawKind,
    friction: Option<Friction>,
    reference: ContactModel,
}

#[test]
fn single_evaluation_with_the_state_shift_matches_the_brush_transient_low_spin_loop() {
    // The small-amplitude FASTSIM case of small_amplitude.rs (full stick, μ = 1000, no
    // steady creepage, 30 × 30) with `Fused` + `Linearised`: 1 %, 1° at 100, 400, 1000 Hz
    // (the former `Linearised`, with the predictor's state, failed Q′y at 400 Hz: 1.07 %).
    let mut m = Model::reference();
    m.operating.creepage_longitudinal = 0.0;
    m.operating.creepage_lateral = 0.0;
    m.operating.friction = 1000.0;
    m.contact.linearisation = Linearisation::Tangent;
    m.contact.transient = Transient::Brush;
    let c = Case {
        model: causal(m),
        law: LawKind::Fastsim { nx: 30, ny: 30 },
        friction: None,
        reference: ContactModel::LowSpin,
    };
    for f in [100.0, 400.0, 1000.0] {
        compare(&c, f, 0.01, 1.0);
    }
}

fn compare(c: &Case, freq_hz: f64, tol_amp: f64, tol_deg: f64) {
    let fit = causal_fit();
    let m = &c.model;
    let v = m.operating.speed_m_s;
    let (delta, psi) = (0.05e-6, 0.0033e-3); // 1 % of the reference ripple
    let rough = Roughness::Ripple(Ripple {
        displacement_m: delta,
        rotation_rad: psi,
        wavelength_m: v / freq_hz,
        ramp_periods: 5.0,
        periods: None,
    });
    let opts = PassOptions {
        law: c.law,
        friction: c.friction,
        step_s: 1e-5,
        duration_s: 0.3,
        record_every: 1000,
        fastsim_form: FastsimForm::Fused,
        fastsim_iteration: FastsimIteration::Linearised,
        ..Default::default()
    };
    let pass = Pass::new(m, fit, rough, opts).unwrap();
    let out = pass.run(&mut |_| ControlFlow::Continue(())).unwrap();
    let hm = out.harmonic.unwrap();
    // Frequency domain: the causal deck's own track receptance (what `response` uses).
    let case = SinglePointCase::new(m, c.reference).unwrap();
    let law = case.law(hm.freq_hz).unwrap();
    let h = wheelrail::track::receptance::Track::new(m)
        .unwrap()
        .at(hm.freq_hz)
        .unwrap()
        .reference_matrix();
    let r = case
        .system()
        .solve(
            hm.freq_hz,
            &h,
            &law,
            &[Input {
                displacement_m: C::new(delta, 0.0),
                rotation_rad: C::new(psi, 0.0),
            }],
        )
        .unwrap()[0];
    // The same loop with the hysteretic deck's receptance: the model difference
    // (time_domain.md §2.3).
    let mut mh = *m;
    mh.support.damping = Damping::Hysteretic;
    let hys = wheelrail::track::receptance::Track::new(&mh)
        .unwrap()
        .at(hm.freq_hz)
        .unwrap()
        .reference_matrix();
    let rh = case
        .system()
        .solve(
            hm.freq_hz,
            &hys,
            &law,
            &[Input {
                displacement_m: C::new(delta, 0.0),
                rotation_rad: C::new(psi, 0.0),
            }],
        )
        .unwrap()[0];
    for (name, t, f) in [
        ("p_n", hm.p_n, rh.p_n()),
        ("qy_n", hm.qy_n, rh.qy_n()),
        ("r_theta_m", hm.r_theta_m, rh.r_theta_m),
    ] {
        let rel = (t - f).norm() / f.norm();
        eprintln!(
            "{:?} {freq_hz} Hz {name} vs hysteretic: {:.2} %",
            c.law,
            100.0 * rel
        );
        // The causal track differs from the hysteretic one (damping.md; 0.1–7.7 % measured).
        assert!(rel < 0.15, "{name}: {rel}");
    }
    let pairs = [
        ("p_n", hm.p_n, r.p_n()),
        ("qx_n", hm.qx_n, r.qx_n()),
        ("qy_n", hm.qy_n, r.qy_n()),
        ("r_theta_m", hm.r_theta_m, r.r_theta_m),
        ("w_w", hm.w_w, r.w_w),
    ];
    for (name, t, f) in pairs {
        if name == "w_w" && matches!(c.law, LawKind::Fastsim { .. }) {
            continue; // the low-spin reference has no M_z (contact.md §3.1)
        }
        if name == "qy_n" && matches!(c.law, LawKind::Fastsim { .. }) && freq_hz > 500.0 {
            // The reference's load term −f23 ξs/P is quasi-static (contact.md §3.4); FASTSIM's
            // response to P′ is transient: 1.5° and 0.8 % at 1 kHz (time_domain.md §9).
            continue;
        }
        let amp = (t.norm() / f.norm() - 1.0).abs();
        let mut dph = (t.arg() - f.arg()).to_degrees();
        dph = (dph + 180.0).rem_euclid(360.0) - 180.0;
        eprintln!(
            "{:?} {freq_hz} Hz {name}: time {t:.4e} freq {f:.4e}: amp {amp:.2e}, phase {dph:.3}°",
            c.law
        );
        assert!(
            amp < tol_amp && dph.abs() < tol_deg,
            "{name} at {freq_hz} Hz: {t} vs {f}"
        );
    }
}

fn energy_balance(law: LawKind) {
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
            fastsim_form: FastsimForm::Fused,
            fastsim_iteration: FastsimIteration::Linearised,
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
fn fused_steady_stick_state_is_the_closed_form() {
    // Full stick (μ = 1e9), constant creepages with spin, the steady state of the fused form
    // (time_domain.md §3.5 c, i): every cell holds the simplified theory's stick traction
    // τ = −∫_x^{a_j} w dx' with w = (ξx/L1 − ξs y/L3, ξy/L2 + ξs x/L3), L1 = 8a/(3 C11 G),
    // L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G) (Kalker 1982), and zero outside the
    // patch: τx to 1e-9 of the largest traction, τy to the entry cell's one-point rule
    // (Δx² ξs/(2 L3)); the forces the cell sums of the closed form to 1 %.
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let (a, b) = (ls.hertz.a_m, ls.hertz.b_m);
    let mut law = Law::new(
        &m,
        LawKind::Fastsim { nx: 50, ny: 50 },
        Friction::Constant(1e9),
        ls.hertz.g,
    )
    .unwrap();
    law.fastsim_form = FastsimForm::Fused;
    let input = CreepInput {
        xi: [1e-3, -5e-4, 0.3],
        load_n: m.operating.load_n,
        semi_axes_m: [a, b],
    };
    let (out, st) = law.steady(&input, 1e-5).unwrap();
    let LawState::Fastsim(st) = st else {
        panic!("not a FASTSIM state")
    };
    let g = law.shear_modulus_pa;
    let [c11, c22, c23] = law.kalker;
    let l1 = 8.0 * a / (3.0 * c11 * g);
    let l2 = 8.0 * a / (3.0 * c22 * g);
    let l3 = PI * a * (a / b).sqrt() / (4.0 * c23 * g);
    let [xx, xy, xs] = input.xi;
    let (n, ny, dx) = (st.cells, st.ny, st.dx_m);
    let da = dx * 2.0 * b / ny as f64;
    let (mut worst, mut worst_y, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    let mut q = [0.0; 3];
    for j in 0..ny {
        let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
        let (y, aj) = (b * eta, a * (1.0 - eta * eta).sqrt());
        for i in 0..n {
            let x = (n as f64 / 2.0 - i as f64 - 0.5) * dx;
            let (tx, ty) = if x.abs() < aj {
                (
                    -(xx / l1 - xs * y / l3) * (aj - x),
                    -(xy / l2) * (aj - x) - xs / l3 * (aj * aj - x * x) / 2.0,
                )
            } else {
                (0.0, 0.0)
            };
            let k = j * n + i;
            worst = worst.max((st.tx[k] - tx).abs());
            worst_y = worst_y.max((st.ty[k] - ty).abs());
            scale = scale.max(tx.abs()).max(ty.abs());
            q[0] += tx * da;
            q[1] += ty * da;
            q[2] += (x * ty - y * tx) * da;
        }
    }
    eprintln!(
        "stick state against the closed form: τx {:.2e}, τy {:.2e} of the largest traction; \
         Q {:?} against {q:?}",
        worst / scale,
        worst_y / scale,
        out.q
    );
    assert!(worst < 1e-9 * scale, "{worst} of {scale}");
    // τy: the entry cell's one-point rule −(a_j − x) w(x) for the spin part (linear in x)
    // leaves (a_j − x)² ξs/(2 L3) ≤ Δx² ξs/(2 L3) on each strip
    let entry = dx * dx * xs / (2.0 * l3);
    assert!(worst_y < 1.01 * entry, "{worst_y} vs {entry}");
    let qs = q[0].abs().max(q[1].abs());
    for r in 0..3 {
        let s = if r == 2 { qs * a } else { qs };
        assert!(
            (out.q[r] - q[r]).abs() < 1e-2 * s,
            "Q[{r}] {} vs {}",
            out.q[r],
            q[r]
        );
    }
    assert!(out.slip_fraction == 0.0);
}
