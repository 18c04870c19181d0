//! The causal (Kelvin–Voigt) track damping of `docs/model/damping.md`: the substitution at
//! each frequency, passivity, the causal low-frequency limit, and the stability count
//! sharing the one formula (damping.md §4).

use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::params::{CausalReference, Damping, Model, WebCalibration};
use wheelrail::stability;
use wheelrail::track::receptance::{RailReceptance, Track};

fn causal(refs: CausalReference) -> Model {
    let mut m = Model::reference();
    m.support.damping = Damping::Causal;
    m.support.causal_reference = refs;
    m
}

fn rel(a: wheelrail::Complex64, b: wheelrail::Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

fn entries(r: &RailReceptance) -> [wheelrail::Complex64; 4] {
    [r.h22, r.h33, r.h44, r.h24]
}

/// damping.md eq. 1, written out here independently of `track::damping`: each loss factor
/// scaled by f/f_ref, c_w frozen, evaluated by the hysteretic track. Tolerance 1e-12.
#[test]
fn causal_track_is_the_scaled_hysteretic_track_at_each_frequency() {
    let refs = CausalReference::default();
    let m = causal(refs);
    let t = Track::new(&m).expect("causal track");
    assert!(t.is_causal());
    let cw = Track::new(&Model::reference()).expect("track").web_factor();
    for f in [3.0, 47.0, 180.0, 1000.0, 6000.0] {
        let mut h = Model::reference();
        h.support.pad_loss_factor *= f / refs.pad_hz;
        h.support.ballast_loss_factor *= f / refs.ballast_hz;
        h.rail.loss_factor *= f / refs.rail_hz;
        h.rail.web_calibration = WebCalibration::Factor(cw);
        let want = Track::new(&h).expect("track").at(f).expect("H");
        let got = t.at(f).expect("H");
        for (g, w) in entries(&got).iter().zip(entries(&want)) {
            assert!(rel(*g, w) < 1e-12, "{f} Hz: {g} vs {w}");
        }
        // the sweep (warm-started roots) gives the same
        let s = t.sweep(&[f]).expect("sweep")[0];
        for (g, w) in entries(&s).iter().zip(entries(&want)) {
            assert!(rel(*g, w) < 1e-10, "{f} Hz sweep: {g} vs {w}");
        }
    }
}

/// With all three references at f0, the causal track at f0 is the hysteretic deck (1e-12).
#[test]
fn causal_equals_hysteretic_at_a_common_reference_frequency() {
    let f0 = 400.0;
    let m = causal(CausalReference {
        pad_hz: f0,
        ballast_hz: f0,
        rail_hz: f0,
    });
    let got = Track::new(&m).expect("track").at(f0).expect("H");
    let want = Track::new(&Model::reference())
        .expect("track")
        .at(f0)
        .expect("H");
    for (g, w) in entries(&got).iter().zip(entries(&want)) {
        assert!(rel(*g, w) < 1e-12, "{g} vs {w}");
    }
    // and differs elsewhere (the test can fail)
    let a = Track::new(&m).expect("track").at(100.0).expect("H");
    let b = Track::new(&Model::reference())
        .expect("track")
        .at(100.0)
        .expect("H");
    assert!(rel(a.h33, b.h33) > 1e-2);
}

/// Passivity (conventions.md §5): −Im H ⪰ 0 for the vertical entry and the 2 × 2
/// lateral/torsional block, 1 Hz – 50 kHz (60 log points).
#[test]
fn causal_track_is_passive() {
    let t = Track::new(&causal(CausalReference::default())).expect("track");
    let fs: Vec<f64> = (0..60)
        .map(|i| 10f64.powf(i as f64 / 59.0 * 50_000f64.log10()))
        .collect();
    for r in t.sweep(&fs).expect("sweep") {
        let (a11, a22, a12) = (-r.h22.im, -r.h44.im, -r.h24.im);
        assert!(-r.h33.im >= 0.0, "{} Hz: H33 {}", r.freq_hz, r.h33);
        assert!(a11 >= 0.0 && a22 >= 0.0, "{} Hz", r.freq_hz);
        assert!(
            a11 * a22 - a12 * a12 >= -1e-12 * a11 * a22,
            "{} Hz: det",
            r.freq_hz
        );
    }
}

/// Causality at low frequency (Kramers–Kronig: a real static compliance): the loss angle
/// of H33 falls like f, |Im/Re| at 1 Hz ≈ 2 × at 0.5 Hz (5 %); the hysteretic model keeps
/// a constant angle there (ratio ≈ 1).
#[test]
fn causal_loss_angle_vanishes_linearly_at_low_frequency() {
    let ratio = |m: &Model| {
        let t = Track::new(m).expect("track");
        let a = t.at(0.5).expect("H").h33;
        let b = t.at(1.0).expect("H").h33;
        (b.im / b.re) / (a.im / a.re)
    };
    let rc = ratio(&causal(CausalReference::default()));
    assert!((rc - 2.0).abs() < 0.1, "causal {rc}");
    let rh = ratio(&Model::reference());
    assert!((rh - 1.0).abs() < 0.05, "hysteretic {rh}");
}

/// The stability count of a causal deck is the former route (hysteretic deck + the count's
/// own substitution), not a double substitution (damping.md §1).
#[test]
fn stability_of_a_causal_deck_equals_the_former_route() {
    let refs = CausalReference::default();
    let a = stability::single_point(
        &SinglePointCase::new(&Model::reference(), ContactModel::HighSpin).expect("case"),
        &refs,
        20_000.0,
    )
    .expect("count");
    let b = stability::single_point(
        &SinglePointCase::new(&causal(refs), ContactModel::HighSpin).expect("case"),
        &CausalReference {
            pad_hz: 1.0,
            ballast_hz: 1.0,
            rail_hz: 1.0,
        },
        20_000.0,
    )
    .expect("count");
    assert_eq!(a, b);
}

#[test]
fn bad_reference_frequency_is_an_error_naming_the_key() {
    let m = causal(CausalReference {
        pad_hz: 0.0,
        ..CausalReference::default()
    });
    let e = Track::new(&m).expect_err("zero reference");
    assert!(e.to_string().contains("causal_pad_ref_hz"), "{e}");
}
