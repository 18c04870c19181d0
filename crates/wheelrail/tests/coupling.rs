//! Closed-loop invariants (docs/model/coupling.md): superposition, energy balance, the
//! vertical Hertz–rail limit, the two-point ↔ single-point limit, reciprocity of the rail.

use wheelrail::contact::LinearisedLaw;
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::coupling::single_point::{idx, Input, SinglePoint};
use wheelrail::coupling::two_point::{Point, TwoPointLoop};
use wheelrail::params::Model;
use wheelrail::track::receptance::Track;
use wheelrail::Complex64;

fn c(re: f64) -> Complex64 {
    Complex64::new(re, 0.0)
}

const FREQS: [f64; 7] = [35.0, 100.0, 184.0, 500.0, 1000.0, 1650.0, 2400.0];

#[test]
fn superposition_of_delta_and_psi() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    for which in [ContactModel::LowSpin, ContactModel::HighSpin] {
        let case = SinglePointCase::new(&m, which).expect("case");
        let [d, p] = case.deck_inputs();
        let both = Input {
            displacement_m: d.displacement_m,
            rotation_rad: p.rotation_rad,
        };
        for f in FREQS {
            let r = case
                .solve(&track.at(f).expect("H"), &[d, p, both])
                .expect("solve");
            for i in 0..8 {
                let sum = r[0].x[i] + r[1].x[i];
                assert!(
                    (sum - r[2].x[i]).norm() <= 1e-9 * r[2].x[i].norm().max(1e-30),
                    "x{i} at {f} Hz"
                );
            }
            let w = r[0].w_w + r[1].w_w;
            assert!((w - r[2].w_w).norm() <= 1e-9 * r[2].w_w.norm());
        }
    }
    // two-point
    let case = TwoPointCase::new(&m).expect("two-point");
    for f in FREQS {
        let r = case
            .solve(
                &track.at(f).expect("H"),
                &[[c(1e-6), c(0.0)], [c(0.0), c(2e-6)], [c(1e-6), c(2e-6)]],
            )
            .expect("solve");
        for i in 0..9 {
            assert!(
                (r[0].x[i] + r[1].x[i] - r[2].x[i]).norm() <= 1e-9 * r[2].x[i].norm().max(1e-30)
            );
        }
    }
}

/// ½ Re{conj(F)·iω u} (power into the rail) equals −½ ω Fᴴ Im(H) F (rail damping), ≥ 0.
#[test]
fn power_into_rail_equals_rail_dissipation() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    for which in [ContactModel::LowSpin, ContactModel::HighSpin] {
        let case = SinglePointCase::new(&m, which).expect("case");
        let inputs = case.deck_inputs();
        for f in FREQS {
            let rail = track.at(f).expect("H");
            let h = rail.reference_matrix();
            let w = 2.0 * std::f64::consts::PI * f;
            for r in case.solve(&rail, &inputs).expect("solve") {
                let fl = r.rail_load;
                let u = [r.x[idx::W2], r.x[idx::W3], r.x[idx::PHI]];
                let p_in: f64 = (0..3)
                    .map(|i| 0.5 * (fl[i].conj() * Complex64::new(0.0, w) * u[i]).re)
                    .sum();
                let mut p_diss = 0.0;
                for i in 0..3 {
                    for j in 0..3 {
                        p_diss +=
                            -0.5 * w * (fl[i].conj() * Complex64::new(h[i][j].im, 0.0) * fl[j]).re;
                    }
                }
                assert!(p_diss >= 0.0, "passive rail at {f} Hz: {p_diss}");
                assert!(
                    (p_in - p_diss).abs() <= 1e-9 * p_diss.abs().max(1e-20),
                    "{f} Hz: {p_in} vs {p_diss}"
                );
            }
        }
    }
}

/// Creep off, α = 0 and K → 1: P′ = Δ/(H33 + 1/k_H) (issue 5; track.md §2.4 footnote).
#[test]
fn vertical_hertz_rail_limit() {
    let mut m = Model::reference();
    m.operating.location_rad = 0.0;
    m.operating.conformity = 1.0 + 1e-9;
    m.operating.creepage_longitudinal = 0.0;
    m.operating.creepage_lateral = 0.0;
    let track = Track::new(&m).expect("track");
    let case = SinglePointCase::new(&m, ContactModel::LowSpin).expect("case");
    let zero = LinearisedLaw::zero();
    let inp = Input {
        displacement_m: c(5e-6),
        rotation_rad: c(0.0),
    };
    for f in FREQS {
        let rail = track.at(f).expect("H");
        let r = case
            .system
            .solve(f, &rail.reference_matrix(), &zero, &[inp])
            .expect("solve");
        let want = c(5e-6) / (rail.h33 + 1.0 / case.hertz.stiffness_n_per_m);
        let got = r[0].x[idx::P];
        assert!(
            (got - want).norm() <= 1e-9 * want.norm(),
            "{f} Hz: {got} vs {want}"
        );
    }
}

/// The two-point loop with both points at C reduces to the single point with the contact
/// locked on the wheel, with the springs, laws and steady forces added.
#[test]
fn coincident_two_point_equals_locked_single_point() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    let sp = SinglePointCase::new(&m, ContactModel::LowSpin).expect("case");
    let (y0, alpha) = (sp.geometry.offset_y_m, m.operating.location_rad);
    let half = |x: f64| 0.5 * x;
    let st = sp.steady;
    let mut half_st = st;
    half_st.qx0_n = half(st.qx0_n);
    half_st.qy0_n = half(st.qy0_n);
    let pt = Point {
        y_m: y0,
        alpha_rad: alpha,
        load_n: half(m.operating.load_n),
        hertz_stiffness_n_per_m: half(sp.hertz.stiffness_n_per_m),
        steady: half_st,
        creepage: [
            m.operating.creepage_longitudinal,
            m.operating.creepage_lateral,
        ],
    };
    let two = TwoPointLoop {
        points: [pt, pt],
        profile_radius_m: m.rail.profile_radius_m,
        speed_m_s: m.operating.speed_m_s,
    };
    let mut single: SinglePoint = sp.system;
    single.fixed_contact = true;
    for f in FREQS {
        let rail = track.at(f).expect("H");
        let h = rail.reference_matrix();
        let law = sp.law(f).expect("law");
        let mut half_law = law;
        for row in half_law.s_matrix.iter_mut() {
            for v in row.iter_mut() {
                *v *= 0.5;
            }
        }
        let d = c(5e-6);
        let r1 = single
            .solve(
                f,
                &h,
                &law,
                &[Input {
                    displacement_m: d,
                    rotation_rad: c(0.0),
                }],
            )
            .expect("single")[0];
        let r2 = two
            .solve(f, &h, &[half_law, half_law], &[[d, d]])
            .expect("two")[0];
        let pairs = [
            (r1.x[idx::W2], r2.x[0]),
            (r1.x[idx::W3], r2.x[1]),
            (r1.x[idx::PHI], r2.x[2]),
            (r1.x[idx::P], r2.x[3] + r2.x[4]),
            (r1.x[idx::QX], r2.x[5] + r2.x[7]),
            (r1.x[idx::QY], r2.x[6] + r2.x[8]),
            (r1.w_w, r2.w_w[0] + r2.w_w[1]),
        ];
        for (k, (a, b)) in pairs.iter().enumerate() {
            assert!(
                (a - b).norm() <= 1e-9 * a.norm().max(1e-30),
                "{f} Hz, pair {k}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn residual_of_the_solve_is_at_rounding_level() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    for f in FREQS {
        let rail = track.at(f).expect("H");
        let law = case.law(f).expect("law");
        for inp in case.deck_inputs() {
            let r = case
                .system
                .solve(f, &rail.reference_matrix(), &law, &[inp])
                .expect("solve")[0];
            let scale = case.hertz.stiffness_n_per_m * 5e-6;
            assert!(
                case.system
                    .residual(f, &rail.reference_matrix(), &law, &inp, &r)
                    < 1e-9 * scale
            );
        }
    }
}

/// A rigid roll of the rail about the profile centre (w2 = ρφ, w3 = 0) changes neither the
/// contact angle θ nor the normal approach (README correction 1), in the corrected form.
#[test]
fn rigid_roll_about_profile_centre_leaves_contact_unchanged() {
    let m = Model::reference();
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * 500.0);
    let h = [[Complex64::new(0.0, 0.0); 3]; 3];
    let a = case.system.system(s, &h, &LinearisedLaw::zero());
    let phi = 1e-4;
    let mut x = [Complex64::new(0.0, 0.0); 8];
    x[idx::W2] = c(m.rail.profile_radius_m * phi);
    x[idx::PHI] = c(phi);
    for row in [3usize, 4] {
        let v: Complex64 = a[row].iter().zip(x.iter()).map(|(p, q)| p * q).sum();
        assert!(v.norm() < 1e-15, "row {row}: {v}");
    }
}

/// The allocation-free fast path (precomputed maps, fixed inputs) equals the general solve.
#[test]
fn fast_path_equals_general_solve() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    for which in [ContactModel::LowSpin, ContactModel::HighSpin] {
        let case = SinglePointCase::new(&m, which).expect("case");
        let inputs = case.deck_inputs();
        for f in FREQS {
            let rail = track.at(f).expect("H");
            let a = case.solve(&rail, &inputs).expect("general");
            let b = case.solve_n(&rail, &inputs).expect("fast");
            for k in 0..2 {
                for i in 0..8 {
                    assert!((a[k].x[i] - b[k].x[i]).norm() <= 1e-12 * a[k].x[i].norm().max(1e-300));
                }
                assert!((a[k].w_w - b[k].w_w).norm() <= 1e-12 * a[k].w_w.norm());
            }
        }
    }
}
