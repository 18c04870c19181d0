//! The wheel in the closed loops (`docs/model/wheel.md` §5): the fixed wheel is today's
//! loop; the rows against an independent exact-geometry Jacobian (the review's table);
//! rigid-motion invariances; the single point locked on the wheel equals the two-point loop
//! with both points at C with a moving wheel; energy balance of rail and wheel.

use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::contact::LinearisedLaw;
use wheelrail::coupling::point::ContactPoint;
use wheelrail::coupling::single_point::{Input, SinglePoint, N_WHEEL};
use wheelrail::coupling::two_point::{Point, TwoPointLoop};
use wheelrail::numerics::laplace_s;
use wheelrail::params::Model;
use wheelrail::track::receptance::Track;
use wheelrail::wheel::{ModalWheel, RigidWheelset, Rolling, WheelModel};
use wheelrail::Complex64;

type C = Complex64;

fn c(re: f64) -> C {
    C::new(re, 0.0)
}

const FREQS: [f64; 6] = [35.0, 100.0, 184.0, 500.0, 1000.0, 2400.0];

fn identity3() -> [[C; 3]; 3] {
    core::array::from_fn(|i| core::array::from_fn(|j| c(if i == j { 1.0 } else { 0.0 })))
}

fn rigid_wheel(m: &Model) -> WheelModel {
    WheelModel::Rigid(RigidWheelset::coach_920mm()).with_rolling_radius(m.wheel.radius_m)
}

/// The identity law: the law rows read Q′ − Ξx (creepages exposed), no load term.
fn identity_law() -> LinearisedLaw {
    LinearisedLaw {
        s_matrix: identity3(),
        load_term: [c(0.0); 3],
    }
}

/// The loop with a wheel contains today's loop exactly: its 8 × 8 part without the wheel's
/// rows and columns is `system` bit for bit (single point and two points), and with H_W = 0
/// its solution equals today's to 1e-12 relative (a different elimination order only).
#[test]
fn fixed_wheel_is_todays_loop() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    let zero = [[c(0.0); 3]; 3];
    let g = |j: usize| if j < 5 { j } else { j + 3 };
    for f in FREQS {
        let rail = track.at(f).expect("H");
        let h = rail.reference_matrix();
        let law = case.law(f).expect("law");
        let s = laplace_s(f);
        let a8 = case.system().system(s, &h, &law);
        let a11 = case
            .system()
            .system_with_wheel(s, &h, &zero, &law)
            .expect("A");
        for i in 0..8 {
            if (5..8).contains(&g(i)) {
                continue;
            }
            for j in 0..8 {
                assert_eq!(a8[i][j], a11[g(i)][g(j)], "({i},{j})");
            }
        }
        let inputs = case.deck_inputs();
        let r0 = case.system().solve(f, &h, &law, &inputs).expect("solve");
        let r1 = case
            .system()
            .solve_with_wheel(f, &h, &zero, &law, &inputs)
            .expect("solve");
        for (a, b) in r0.iter().zip(r1.iter()) {
            for (x, y) in a.unknowns().iter().zip(b.unknowns().iter()) {
                assert!((x - y).norm() <= 1e-12 * x.norm().max(1e-30), "{f} Hz");
            }
            assert!((a.w_w - b.w_w).norm() <= 1e-12 * a.w_w.norm());
            assert!(b.wheel_motion().iter().all(|v| v.norm() == 0.0));
        }
    }
}

/// The single-point rows with the wheel against the review's exact two-circle geometry
/// (finite-difference Jacobian of the rail and wheel circles, K = 51, ρ = 0.23 m,
/// R′ = 0.2346 m, α = 0.021; `wheel.md` §5.1): ∂/∂(w2, w3, φ, v2, v3, β) of θ, of the
/// normal approach, of the tangential displacement relative to the rail and to the wheel,
/// and of θ_n − β, read from the assembled matrix (H_R = H_W = I exposes the load maps, the
/// identity law the creepage map). Tolerance 2e-6 relative (the review prints 7 digits).
#[test]
fn single_point_rows_match_the_exact_geometry() {
    let m = Model::reference();
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    let sp = case.system();
    let s = laplace_s(500.0);
    let a = sp
        .system_with_wheel(s, &identity3(), &identity3(), &identity_law())
        .expect("A");
    let k_h = sp.hertz_stiffness_n_per_m();
    let p0 = m.operating.load_n;
    let rho = m.rail.profile_radius_m;
    let kk = m.operating.conformity;
    let rp = kk * rho / (kk - 1.0);
    // columns of (w2, w3, φ, v2, v3, β) in x = [w2, w3, φ, θ, P′, v2, v3, β, …]
    let cols = [0usize, 1, 2, 5, 6, 7];
    let dtheta: Vec<f64> = cols.iter().map(|&j| -a[3][j].re).collect();
    let approach: Vec<f64> = cols.iter().map(|&j| -a[4][j].re / k_h).collect();
    // rows 0–2 with H_R = I: u − L x, so the M′ row's explicit part is −a[2][j] (+1 at φ);
    // M′ = y0N′ + z0T′ + P0·bracket and N′, T′ do not depend on (w, v): bracket = L/P0 + ρθ
    let lm = |j: usize| -a[2][j].re + if j == 2 { 1.0 } else { 0.0 };
    let rel_rail: Vec<f64> = cols
        .iter()
        .zip(&dtheta)
        .map(|(&j, dt)| lm(j) / p0 + rho * dt)
        .collect();
    let rel_wheel: Vec<f64> = cols
        .iter()
        .zip(&dtheta)
        .map(|(&j, dt)| rho * dt - if j == 7 { rp } else { 0.0 })
        .collect();
    let tn_beta: Vec<f64> = cols
        .iter()
        .zip(&dtheta)
        .map(|(&j, dt)| (kk - 1.0) / kk * dt - if j == 7 { 1.0 } else { 0.0 })
        .collect();
    let want: [(&str, &[f64], [f64; 6]); 5] = [
        (
            "θ",
            &dtheta,
            [
                221.6902, 4.656179, -50.98875, -221.6902, -4.656179, 52.02000,
            ],
        ),
        (
            "approach",
            &approach,
            [
                0.02099846,
                -0.9997795,
                -0.004829645,
                -0.02099846,
                0.9997795,
                0.0,
            ],
        ),
        (
            "rel. rail",
            &rel_rail,
            [
                49.98898, 1.049923, -11.72746, -49.98898, -1.049923, 11.73000,
            ],
        ),
        (
            "rel. wheel",
            &rel_wheel,
            [
                50.98875, 1.070921, -11.72741, -50.98875, -1.070921, 11.73000,
            ],
        ),
        (
            "θn − β",
            &tn_beta,
            [
                217.3434, 4.564882, -49.98898, -217.3434, -4.564882, 50.00000,
            ],
        ),
    ];
    for (name, got, exp) in want {
        for k in 0..6 {
            let tol = 2e-6 * exp[k].abs().max(1e-3);
            assert!(
                (got[k] - exp[k]).abs() <= tol,
                "{name} column {k}: {} vs {}",
                got[k],
                exp[k]
            );
        }
    }
    // The wheel's moment row with H_W = I: M4 = −P0(ρθ − R′β) in the θ and β columns.
    assert!((-a[7][3].re - (-p0 * rho)).abs() < 1e-9 * p0 * rho);
    assert!((a[7][7].re - (1.0 - p0 * rp)).abs() < 1e-9 * p0 * rp);
}

/// Invariances (`wheel.md` §5.1): a common rigid translation of rail and wheel, and a common
/// rigid rotation of both about C (w2 = ρ(1 − cos α)φ, w3 = −ρ sin α φ, β = φ, θ = Kφ/(K − 1)),
/// leave the contact-point row, the normal approach, the three creepages, the moment bracket
/// and the wheel's moment at zero (1e-12 of the scale of each row).
#[test]
fn rigid_motions_of_rail_and_wheel_change_nothing() {
    let m = Model::reference();
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    let sp = case.system();
    let s = laplace_s(700.0);
    let a = sp
        .system_with_wheel(s, &identity3(), &identity3(), &identity_law())
        .expect("A");
    let rho = m.rail.profile_radius_m;
    let kk = m.operating.conformity;
    let g = case.geometry().point();
    let (sa, ca) = g.alpha_rad.sin_cos();
    let p0 = m.operating.load_n;
    let phi = 1e-4;
    let mut trans = [c(0.0); N_WHEEL];
    trans[0] = c(2e-6);
    trans[5] = c(2e-6);
    trans[1] = c(-3e-6);
    trans[6] = c(-3e-6);
    let mut rot = [c(0.0); N_WHEEL];
    rot[0] = c(rho * (1.0 - ca) * phi);
    rot[1] = c(-rho * sa * phi);
    rot[2] = c(phi);
    rot[3] = c(kk / (kk - 1.0) * phi);
    rot[7] = c(phi);
    let row =
        |r: usize, x: &[C; N_WHEEL]| -> C { a[r].iter().zip(x.iter()).map(|(p, q)| p * q).sum() };
    for (name, x) in [("translation", trans), ("rotation", rot)] {
        let scale = 1e-4;
        assert!(
            row(3, &x).norm() < 1e-12 * scale * kk / rho * 1e3,
            "{name}: θ row {}",
            row(3, &x)
        );
        assert!(
            row(4, &x).norm() < 1e-12 * sp.hertz_stiffness_n_per_m() * scale,
            "{name}: approach"
        );
        for i in 8..11 {
            assert!(
                row(i, &x).norm() < 1e-12,
                "{name}: creepage row {i} {}",
                row(i, &x)
            );
        }
        // rows 0–2 with H_R = I: T′, N′ from the tilt only (P′ = Q′ = 0); bracket =
        // (M′ − y0 N′ − z0 T′)/P0
        let l = |r: usize| x[r] - row(r, &x);
        let bracket = (l(2) - g.y_m * l(1) - g.z_m * l(0)) / p0;
        assert!(bracket.norm() < 1e-15, "{name}: bracket {bracket}");
        // the wheel's moment row with H_W = I: x_β − M4
        let m4 = x[7] - row(7, &x);
        assert!(m4.norm() < 1e-12 * p0 * phi, "{name}: M4 {m4}");
    }
}

/// The single point locked on the wheel material (θ_n = β) equals the two-point loop with
/// both points at C (half the load, springs and laws each), with a moving wheel: rigid, and
/// modal (the illustrative table), 35–2400 Hz, to 1e-9 relative — rail motion, P′, creep
/// forces, W′ and the wheel's motion (`wheel.md` §5.1–5.2, review D4–D5).
#[test]
fn coincident_two_point_equals_locked_single_point_with_a_moving_wheel() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    let sp = SinglePointCase::new(&m, ContactModel::LowSpin).expect("case");
    let half = |x: f64| 0.5 * x;
    let st = *sp.steady();
    let mut half_st = st;
    half_st.qx0_n = half(st.qx0_n);
    half_st.qy0_n = half(st.qy0_n);
    let rho = m.rail.profile_radius_m;
    let here = sp.geometry().point();
    let pt = Point {
        contact: ContactPoint::new(here, rho),
        load_n: half(m.operating.load_n),
        hertz_stiffness_n_per_m: half(sp.hertz().stiffness_n_per_m),
        steady: half_st,
        creepage: [
            m.operating.creepage_longitudinal,
            m.operating.creepage_lateral,
        ],
    };
    let two = TwoPointLoop::new([pt, pt], rho, m.operating.speed_m_s)
        .with_wheel_reference(here, m.coupling.force_tilt);
    let single: SinglePoint = sp.system().with_fixed_contact();
    let rolling = Rolling::of(&m);
    let modal = WheelModel::Modal(ModalWheel::illustrative()).with_rolling_radius(m.wheel.radius_m);
    for wheel in [rigid_wheel(&m), modal] {
        for f in FREQS {
            let rail = track.at(f).expect("H");
            let h = rail.reference_matrix();
            let hw = wheel.receptance_at_contact(f, &rolling).expect("H_W");
            let law = sp.law(f).expect("law");
            let mut half_law = law;
            for row in half_law.s_matrix.iter_mut() {
                for v in row.iter_mut() {
                    *v *= 0.5;
                }
            }
            let d = c(5e-6);
            let r1 = single
                .solve_with_wheel(
                    f,
                    &h,
                    &hw,
                    &law,
                    &[Input {
                        displacement_m: d,
                        rotation_rad: c(0.0),
                    }],
                )
                .expect("single")[0];
            let r2 = two
                .solve_with_wheel(f, &h, &hw, &[half_law, half_law], &[[d, d]])
                .expect("two")[0];
            let (v1, v2) = (r1.wheel_motion(), r2.wheel_motion());
            let pairs = [
                (r1.w2_m(), r2.w2_m()),
                (r1.w3_m(), r2.w3_m()),
                (r1.phi_rad(), r2.phi_rad()),
                (r1.p_n(), r2.p_n(0) + r2.p_n(1)),
                (r1.qx_n(), r2.qx_n(0) + r2.qx_n(1)),
                (r1.qy_n(), r2.qy_n(0) + r2.qy_n(1)),
                (r1.w_w, r2.w_total_w()),
                (v1[0], v2[0]),
                (v1[1], v2[1]),
                (v1[2], v2[2]),
            ];
            for (k, (a, b)) in pairs.iter().enumerate() {
                assert!(
                    (a - b).norm() <= 1e-9 * a.norm().max(1e-30),
                    "{} {f} Hz, pair {k}: {a} vs {b}",
                    wheel.name()
                );
            }
            assert!(v1[2].norm() > 0.0, "the wheel rolls");
        }
    }
}

/// Energy: with a rigid or modal wheel, ½Re{conj(F)·iωu} into the rail equals the rail's
/// dissipation −½ω FᴴIm(H_R)F, and into the wheel (its loads F_w = [−T′, −N′, M4] at C,
/// through iωv) the wheel's −½ω F_wᴴ Im(H_W) F_w, to 1e-9; the residual of the solve is at
/// rounding level (1e-9 of k_H Δ).
#[test]
fn power_into_rail_and_wheel_equals_their_dissipation() {
    let m = Model::reference();
    let track = Track::new(&m).expect("track");
    let rolling = Rolling {
        angular_speed_rad_s: 0.0,
        cant_rad: m.wheel.conicity_rad,
    };
    let modal = WheelModel::Modal(ModalWheel::illustrative()).with_rolling_radius(m.wheel.radius_m);
    for which in [ContactModel::LowSpin, ContactModel::HighSpin] {
        let case = SinglePointCase::new(&m, which).expect("case");
        let sp = case.system();
        for wheel in [rigid_wheel(&m), modal] {
            for f in FREQS {
                let rail = track.at(f).expect("H");
                let h = rail.reference_matrix();
                let hw = wheel.receptance_at_contact(f, &rolling).expect("H_W");
                let law = case.law(f).expect("law");
                let w = 2.0 * std::f64::consts::PI * f;
                let inputs = case.deck_inputs();
                let rs = sp
                    .solve_with_wheel(f, &h, &hw, &law, &inputs)
                    .expect("solve");
                for (r, inp) in rs.iter().zip(inputs.iter()) {
                    let res = sp
                        .residual_with_wheel(f, &h, &hw, &law, inp, r)
                        .expect("residual");
                    assert!(
                        res < 1e-9 * case.hertz().stiffness_n_per_m * 5e-6,
                        "residual {res}"
                    );
                    let balance = |load: [C; 3], u: [C; 3], hm: &[[C; 3]; 3]| {
                        let p_in: f64 = (0..3)
                            .map(|i| 0.5 * (load[i].conj() * C::new(0.0, w) * u[i]).re)
                            .sum();
                        let mut p_diss = 0.0;
                        for i in 0..3 {
                            for j in 0..3 {
                                p_diss += -0.5 * w * (load[i].conj() * c(hm[i][j].im) * load[j]).re;
                            }
                        }
                        (p_in, p_diss)
                    };
                    let (pi, pd) = balance(r.rail_load, [r.w2_m(), r.w3_m(), r.phi_rad()], &h);
                    assert!((pi - pd).abs() <= 1e-9 * pd.abs().max(1e-20), "rail {f} Hz");
                    // the wheel's loads from its motion: F_w = H_W⁻¹ v (H_W is invertible here)
                    let v = r.wheel_motion();
                    let fw = solve3(&hw, v);
                    let (pi, pd) = balance(fw, v, &hw);
                    assert!(
                        pd >= -1e-12 * pi.abs().max(1e-20),
                        "passive wheel {f} Hz: {pd}"
                    );
                    assert!(
                        (pi - pd).abs() <= 1e-9 * pd.abs().max(1e-25),
                        "wheel {f} Hz: {pi} vs {pd}"
                    );
                    // and F_w is the loads on the wheel: −T′, −N′
                    assert!(
                        (fw[0] + r.rail_load[0]).norm() <= 1e-7 * r.rail_load[0].norm().max(1e-9)
                    );
                    assert!((fw[1] + r.rail_load[1]).norm() <= 1e-7 * r.rail_load[1].norm());
                }
            }
        }
    }
}

/// Cramer's rule for a 3 × 3 complex system (test-only).
fn solve3(a: &[[C; 3]; 3], b: [C; 3]) -> [C; 3] {
    let det = |m: &[[C; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    core::array::from_fn(|k| {
        let mut m = *a;
        for i in 0..3 {
            m[i][k] = b[i];
        }
        det(&m) / d
    })
}
