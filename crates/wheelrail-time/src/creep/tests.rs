//! Law-level tests of time_domain.md §3.5 (no rail).

use super::*;
use num_complex::Complex64 as C;
use wheelrail::contact::low_spin::LowSpinLaw;
use wheelrail::contact::transient::brush_factors;
use wheelrail::geometry::SteadyGeometry;

fn reference_law(kind: LawKind, mu: f64) -> (Law, LowSpinLaw) {
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let law = Law::new(&m, kind, Friction::Constant(mu), ls.hertz.g).unwrap();
    (law, ls)
}

#[test]
fn fastsim_linear_limit_is_kalker() {
    // Small creepage, steady: FASTSIM's L1, L2, L3 give f11, f22, f23 exactly in the
    // continuous limit (time_domain.md §3.5 c); ≈ 100 cells on the centre strip, 100 strips,
    // 1 % tolerance (cell-centre rule at the ellipse edge).
    let (law, ls) = reference_law(LawKind::Fastsim { nx: 100, ny: 100 }, 1e3);
    let f = ls.coefficients;
    let inp = CreepInput {
        xi: [1e-5, -2e-5, 1e-3],
        load_n: 5e4,
        semi_axes_m: [ls.hertz.a_m, ls.hertz.b_m],
    };
    let (o, _) = law.steady(&inp, 2e-6).unwrap();
    let qx = -f.f11_n * 1e-5;
    let qy = -f.f22_n * -2e-5 - f.f23_nm * 1e-3;
    assert!((o.q[0] / qx - 1.0).abs() < 1e-2, "{} vs {qx}", o.q[0]);
    assert!((o.q[1] / qy - 1.0).abs() < 1e-2, "{} vs {qy}", o.q[1]);
    // With spin the simplified theory slips at the trailing edge (τx ∝ ξs y (a − x)
    // exceeds μ p_z ∝ a² − x² there): a slip zone of ≈ 7 % of the area at μ = 5, none in
    // the SHE surrogate; a property of the laws (time_domain.md §3.5 c).
    let (l5, _) = reference_law(LawKind::Fastsim { nx: 40, ny: 40 }, 5.0);
    let i5 = CreepInput {
        xi: [0.0, 0.0, 0.154],
        ..inp
    };
    let (o5, _) = l5.steady(&i5, 1e-5).unwrap();
    assert!(
        o5.slip_fraction > 0.05 && o5.slip_fraction < 0.1,
        "{}",
        o5.slip_fraction
    );
}

/// Harmonic ξx (and ξy when ξx0 = 0) = ξ′ cos ωt about (ξx0, 0, 0) at fixed P, on `law`;
/// returns Q′/(−f ξ′) over the last 8 of 12 periods.
fn harmonic_response(law: &Law, ls: &LowSpinLaw, freq: f64, h: f64, xi0: f64) -> [C; 2] {
    let perturb_y = xi0 == 0.0;
    let (a, b) = (ls.hertz.a_m, ls.hertz.b_m);
    let per = (1.0 / (freq * h)).round() as usize;
    let fr = 1.0 / (per as f64 * h);
    let w = 2.0 * std::f64::consts::PI * fr;
    let amp = 1e-6 * xi0.max(1e-3) / 1e-3;
    let inp = |t: f64| CreepInput {
        xi: [
            xi0 + amp * (w * t).cos(),
            if perturb_y { amp * (w * t).cos() } else { 0.0 },
            0.0,
        ],
        load_n: 5e4,
        semi_axes_m: [a, b],
    };
    let (o0, mut st) = law.steady(&inp(0.0), h).unwrap();
    let _ = o0;
    let mut acc = [C::new(0.0, 0.0); 2];
    let n = per * 12;
    let mut mean = [0.0; 2];
    for k in 1..=n {
        let t = k as f64 * h;
        let (o, s) = law.evaluate(&st, &inp(t), h, false).unwrap();
        st = s;
        if k > n - 8 * per {
            let e = C::from_polar(1.0, -w * t);
            acc[0] += o.q[0] * e;
            acc[1] += o.q[1] * e;
            mean[0] += o.q[0];
        }
    }
    let norm = 2.0 / (8 * per) as f64;
    let f = ls.coefficients;
    [
        acc[0] * norm / (-f.f11_n * amp),
        acc[1] * norm / (-f.f22_n * amp),
    ]
}

#[test]
fn transient_fastsim_is_the_brush_model() {
    // Full stick (μ = 1000): Q′ = −f R_A(κ) ξ′ (contact.md §3.5), κ = 0.065 … 1.97.
    // Tolerance 2 % (grid of ≈ 40 cells per strip, 40 strips).
    let (law, ls) = reference_law(LawKind::Fastsim { nx: 40, ny: 40 }, 1e3);
    for freq in [100.0f64, 1000.0, 3000.0] {
        let r = harmonic_response(&law, &ls, freq, 1e-5, 0.0);
        let kappa = 2.0 * std::f64::consts::PI * freq * ls.hertz.a_m / 27.8;
        let (ra, _) = brush_factors(kappa).unwrap();
        for (i, z) in r.iter().enumerate() {
            assert!(
                (z - ra).norm() < 0.02 * ra.norm(),
                "{freq} Hz [{i}]: {z} vs {ra}"
            );
        }
    }
}

#[test]
fn transient_fastsim_with_the_grid_tied_to_the_step_converges_to_the_brush_model() {
    // review D4: with one sub-step per rail step (Δx = Vh: nx = 2 gives Δx_max = a ≥ Vh, so
    // m = 1) the transient response at κ = 1 is R_A(1) within 0.1 % of |R_A| at every
    // h = 4, 2, 1, 0.5 µs (measured 2e-4 … 5e-4 of |R_A|). The differences between
    // successive h do not fall like h² (5.4e-4, 7.6e-4, 3.6e-4): the cell-centre rule at
    // the moving ellipse edge and the 40 fixed strips leave an irregular 1e-4-level error
    // (time_domain.md §3.5 c), so no order is claimed.
    let (law, ls) = reference_law(LawKind::Fastsim { nx: 2, ny: 40 }, 1e3);
    let a = ls.hertz.a_m;
    let freq = 27.8 / (2.0 * std::f64::consts::PI * a); // κ = 1
    let (ra, _) = brush_factors(1.0).unwrap();
    for h in [4e-6, 2e-6, 1e-6, 0.5e-6] {
        let r = harmonic_response(&law, &ls, freq, h, 0.0)[0];
        assert!((r - ra).norm() < 1e-3 * ra.norm(), "h = {h}: {r} vs {ra}");
    }
}

#[test]
fn saturation_scaled_lag_matches_transient_fastsim_in_partial_slip() {
    // review D2: at |F|/μP = 0.892 (ξx0 = 1.7336e-3, pure ξx) the effective relaxation
    // length of transient FASTSIM is ≈ 0.30 a; the lag ℓ = (3π/16) a (1 − u/3) gives 0.28 a,
    // the unsaturated 0.589 a twice too much. Compared: the phase of Q′x/ξ′x at κ = 0.2
    // (small-κ slope ≈ −κ ℓ/a). Tolerance: the scaled lag within 15 % of FASTSIM's phase;
    // the unscaled off by more than 60 %.
    let (fast, ls) = reference_law(LawKind::Fastsim { nx: 100, ny: 60 }, 0.4);
    let a = ls.hertz.a_m;
    let freq = 0.2 * 27.8 / (2.0 * std::f64::consts::PI * a);
    let xi0 = 1.7336e-3;
    let rf = harmonic_response(&fast, &ls, freq, 2e-6, xi0)[0];
    let lag = |scaled| {
        let (l, _) = reference_law(
            LawKind::KalkerLag {
                relaxation_length_over_a: BRUSH_LAG_LENGTH_OVER_A,
                saturation_scaled: scaled,
            },
            0.4,
        );
        harmonic_response(&l, &ls, freq, 2e-6, xi0)[0]
    };
    let (rs, ru) = (lag(true), lag(false));
    eprintln!("FASTSIM {rf}, scaled lag {rs}, unscaled {ru}");
    let (pf, ps, pu) = (rf.arg(), rs.arg(), ru.arg());
    assert!((ps / pf - 1.0).abs() < 0.15, "scaled {ps} vs {pf}");
    assert!((pu / pf - 1.0).abs() > 0.6, "unscaled {pu} vs {pf}");
}

#[test]
fn she_slip_fraction_is_the_johnson_vermeulen_area() {
    // review D11: 1 − (1 − u/3)² at u = 1.572 (the reference point, contact.md §3.3).
    let (law, ls) = reference_law(LawKind::from_name("kalker-lag").unwrap(), 0.4);
    let g = SteadyGeometry::of(&Model::reference()).unwrap();
    let inp = CreepInput {
        xi: [1.45e-3, -1.45e-3, g.conformal.spin_per_m],
        load_n: 5e4,
        semi_axes_m: [ls.hertz.a_m, ls.hertz.b_m],
    };
    let (o, _) = law.steady(&inp, 1e-5).unwrap();
    let u: f64 = 1.572;
    let want = 1.0 - (1.0 - u / 3.0).powi(2);
    assert!(
        (o.slip_fraction - want).abs() < 2e-3,
        "{} vs {want}",
        o.slip_fraction
    );
}

#[test]
fn full_slip_table_matches_the_exact_law() {
    // time_domain.md §3.5 a: the table (4-point Lagrange in 1/|P| and arg P, 97 × 512)
    // against the exact ray quadrature at 2000 random poles with 1.05 ≤ |P| ≤ 67, both spin
    // signs, random load. Measured: forces 1.7e-5 μP (M_z in μPb), tangent 8.1e-3 of its
    // scale, load term 1.6e-5 μ, slip power 1.6e-5 relative. Tolerances 3 × those.
    let (tab, ls) = reference_law(LawKind::FullSlip { tabulated: true }, 0.4);
    let (exact, _) = reference_law(LawKind::FullSlip { tabulated: false }, 0.4);
    let mut rng = crate::roughness::SplitMix64(11);
    let (a0, b0) = (ls.hertz.a_m, ls.hertz.b_m);
    let mut worst = [0.0f64; 4];
    for _ in 0..2000 {
        let r = 1.05 * (8.0f64).powf(rng.next_f64() * 2.0);
        let th = 2.0 * std::f64::consts::PI * rng.next_f64();
        let p = 2e4 + 8e4 * rng.next_f64();
        let s = (p / 5e4).cbrt();
        let (a, b) = (a0 * s, b0 * s);
        let xs = if rng.next_f64() < 0.5 { 0.15 } else { -0.15 };
        let xi = [th.sin() * r * xs * b, -th.cos() * r * xs * a, xs];
        let inp = CreepInput {
            xi,
            load_n: p,
            semi_axes_m: [a, b],
        };
        let ot = tab.full_slip(&inp).unwrap();
        let oe = exact.full_slip(&inp).unwrap();
        let mp = 0.4 * p;
        for k in 0..3 {
            let sc = if k == 2 { mp * b } else { mp };
            worst[0] = worst[0].max((ot.q[k] - oe.q[k]).abs() / sc);
            let hs = oe.d_xi[k]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()))
                .max(1e-30);
            for j in 0..3 {
                worst[1] = worst[1].max((ot.d_xi[k][j] - oe.d_xi[k][j]).abs() / hs);
            }
            let ls_ = if k == 2 { 0.4 * b } else { 0.4 };
            worst[2] = worst[2].max((ot.d_load[k] - oe.d_load[k]).abs() / ls_);
        }
        worst[3] = worst[3].max((ot.slip_power_w - oe.slip_power_w).abs() / oe.slip_power_w);
    }
    eprintln!(
        "table errors: forces {:.2e}, tangent {:.2e}, load {:.2e}, power {:.2e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst[0] < 5e-5, "{worst:?}");
    assert!(worst[1] < 2.5e-2, "{worst:?}");
    assert!(worst[2] < 5e-5, "{worst:?}");
    assert!(worst[3] < 5e-5, "{worst:?}");
}
