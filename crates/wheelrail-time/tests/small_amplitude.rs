//! Small amplitude (issue 13, review D1): with the causal track deck
//! (`support.damping = "causal"`, damping.md) the time-domain steady state under a
//! sinusoidal ripple equals the frequency-domain loop of `wheelrail response --set
//! support.damping=causal` — the core's `SinglePoint` with the core's `Track` receptance,
//! not the fit — within 1 % and 1° for each law at 100, 400 and 1000 Hz. The same
//! harmonics against the *hysteretic* deck's loop are the model difference (time_domain.md
//! §2.3), reported and bounded separately.
use std::ops::ControlFlow;

use num_complex::Complex64 as C;
use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::coupling::single_point::Input;
use wheelrail::params::{Damping, Linearisation, Transient};
use wheelrail::Model;
use wheelrail_time::creep::{Friction, LawKind};
use wheelrail_time::pass::{Pass, PassOptions};
use wheelrail_time::roughness::{Ripple, Roughness};

use crate::common::{causal, causal_fit as fit, fastsim_scheme, Scheme};

/// One small-amplitude case: the deck, the law of the pass, its friction, the frequency-domain
/// model it is compared with, and FASTSIM's scheme (time_domain.md §3.5, §4.1).
pub(crate) struct Case {
    pub model: Model,
    pub law: LawKind,
    pub friction: Option<Friction>,
    pub reference: ContactModel,
    pub scheme: Scheme,
}

fn compare(c: &Case, freq_hz: f64, tol_amp: f64, tol_deg: f64) {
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
        fastsim_form: c.scheme.0,
        fastsim_iteration: c.scheme.1,
        ..Default::default()
    };
    let pass = Pass::new(m, fit(), rough, opts).unwrap();
    let out = pass.run(&mut |_| ControlFlow::Continue(())).unwrap();
    let hm = out.harmonic.unwrap();
    // Frequency domain: the causal deck's own track receptance (what `response` uses).
    let case = SinglePointCase::new(m, c.reference).unwrap();
    let law = case.law(hm.freq_hz).unwrap();
    let loop_with = |track: &Model| {
        let h = wheelrail::track::receptance::Track::new(track)
            .unwrap()
            .at(hm.freq_hz)
            .unwrap()
            .reference_matrix();
        case.system()
            .solve(
                hm.freq_hz,
                &h,
                &law,
                &[Input {
                    displacement_m: C::new(delta, 0.0),
                    rotation_rad: C::new(psi, 0.0),
                }],
            )
            .unwrap()[0]
    };
    let r = loop_with(m);
    // The same loop with the hysteretic deck's receptance: the model difference
    // (time_domain.md §2.3).
    let mut mh = *m;
    mh.support.damping = Damping::Hysteretic;
    let rh = loop_with(&mh);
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

/// Every law at 100, 400 and 1000 Hz: 1 % in amplitude, 1° in phase (issue 13 §1).
pub(crate) fn check(c: &Case) {
    for f in [100.0, 400.0, 1000.0] {
        compare(c, f, 0.01, 1.0);
    }
}

/// FASTSIM in the full-stick limit on the tangent, brush-transient low-spin reference.
/// With spin the simplified theory always slips at the trailing edge (time_domain.md §9), so
/// the comparison is made with no steady creepage and μ = 1000 (slip zone ∝ 1/μ, 0.04 % of
/// the patch); transient FASTSIM in full stick is the brush model (contact.md §3.5).
/// `scheme`: FASTSIM's form and iteration (time_domain.md §3.5, §4.1).
pub(crate) fn fastsim_in_stick(scheme: Scheme) -> Case {
    let mut m = Model::reference();
    m.operating.creepage_longitudinal = 0.0;
    m.operating.creepage_lateral = 0.0;
    m.operating.friction = 1000.0;
    m.contact.linearisation = Linearisation::Tangent;
    m.contact.transient = Transient::Brush;
    Case {
        model: causal(m),
        law: LawKind::Fastsim { nx: 30, ny: 30 },
        friction: None,
        reference: ContactModel::LowSpin,
        scheme,
    }
}

#[test]
fn full_slip_matches_the_linear_loop() {
    check(&Case {
        model: causal(Model::reference()),
        law: LawKind::FullSlip { tabulated: true },
        friction: None,
        reference: ContactModel::HighSpin,
        scheme: fastsim_scheme(false),
    });
}

#[test]
fn kalker_lag_matches_the_tangent_low_spin_loop_with_lag() {
    let mut m = Model::reference();
    let l = 3.0 * std::f64::consts::PI / 16.0;
    m.contact.linearisation = Linearisation::Tangent;
    m.contact.transient = Transient::FirstOrderLag {
        relaxation_length_over_a: l,
    };
    check(&Case {
        model: causal(m),
        law: LawKind::KalkerLag {
            relaxation_length_over_a: l,
            saturation_scaled: false,
        },
        friction: None,
        reference: ContactModel::LowSpin,
        scheme: fastsim_scheme(false),
    });
}

#[test]
fn fastsim_fast_scheme_matches_the_brush_transient_low_spin_loop() {
    check(&fastsim_in_stick(fastsim_scheme(true)));
}

#[test]
fn fastsim_matches_the_brush_transient_low_spin_loop() {
    check(&fastsim_in_stick(fastsim_scheme(false)));
}
