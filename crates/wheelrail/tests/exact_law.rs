//! Tests of the exact single-point law, the solver's Kalker coefficients and Kalker's
//! harmonic transient factors (`docs/model/exact_law.md` §7), against truths that do not
//! come from the law's own code: Hertz theory (the core's elliptic-integral ellipse), the
//! crate's Kalker extrapolation and Kalker's table, the high-spin (full-slip) law, central
//! differences on rebuilt grids, the brush factors, reciprocity and passivity.
// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]
// the cached and the direct coefficients are the same numbers, bit for bit
#![allow(clippy::float_cmp)]

use num_complex::Complex64;
use wheelrail::case::{ContactModel, SinglePointCase, SteadyContact};
use wheelrail::contact::exact::ExactLaw;
use wheelrail::contact::harmonic;
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::contact::transient::{factor_matrix, reduced_frequency, transient_factors};
use wheelrail::params::{KalkerSource, Transient};
use wheelrail::wear::power::mean_power_w;
use wheelrail::{Error, Model};

fn exact(model: &Model) -> (SinglePointCase, ExactLaw) {
    let case = SinglePointCase::new(model, ContactModel::Exact).unwrap();
    let law = match case.contact() {
        SteadyContact::Exact(l) => (**l).clone(),
        _ => panic!("not the exact law"),
    };
    (case, law)
}

#[test]
fn patch_is_the_core_hertz_ellipse_and_power_is_the_convention() {
    // exact_law.md §1: the solver's normal solve on κ_H(A x² + B y²) with the true E* gives
    // the core's Hertz ellipse (elliptic integrals, contact.md §2.6), κ_H = 1 and 2:
    // moment semi-axes within 0.5 %, load within 1e-6. W0 = −V(Q·ξ + M_z ξs) exactly
    // (mean_power_w, 1e-12) and above the grid integral, which is within 5 % of it (O(h)).
    for kh in [1.0, 2.0] {
        let mut m = Model::reference();
        m.operating.hertz_compliance_factor = kh;
        let (_, law) = exact(&m);
        let sol = law.solution();
        let (a, b) = sol.state.normal.moment_semi_axes_m(&sol.grid);
        assert!(
            (a / law.hertz.a_m - 1.0).abs() < 5e-3,
            "κ_H {kh}: a {a} vs {}",
            law.hertz.a_m
        );
        assert!(
            (b / law.hertz.b_m - 1.0).abs() < 5e-3,
            "κ_H {kh}: b {b} vs {}",
            law.hertz.b_m
        );
        assert!((sol.state.normal.load_n / m.operating.load_n - 1.0).abs() < 1e-6);
        let s = &law.steady;
        let c = &law.creepages;
        let w = mean_power_w(
            law.speed_m_s,
            [s.qx0_n, s.qy0_n, s.mz0_nm],
            [c.longitudinal, c.lateral, c.spin_per_m],
        );
        assert!((s.w0_w - w).abs() <= 1e-12 * w.abs());
        let d = law.diagnostics.grid_dissipation_w;
        assert!(d < s.w0_w && d > 0.95 * s.w0_w, "grid {d} vs W0 {}", s.w0_w);
        assert!(law.diagnostics.residual <= m.contact.exact.tolerance);
    }
}

#[test]
fn linearised_law_is_the_jacobian_times_the_transient_factors() {
    // exact_law.md §2–3.1: S(0) = J (1e-12); with the brush factors S(ω)_ij / J_ij =
    // (R_A, R_A, R_B) per column (1e-12); with Kalker's factors the per-entry rule of §3.1;
    // the load term is J's fourth column, real, at every frequency.
    let m = Model::reference();
    let (case, law) = exact(&m);
    let s0 = case.law(0.0).unwrap();
    for r in 0..3 {
        for c in 0..3 {
            let j = law.jacobian[r][c];
            assert!((s0.s_matrix[r][c] - j).norm() <= 1e-12 * j.abs());
        }
    }
    let f = 800.0;
    let kappa = reduced_frequency(f, law.hertz.a_m, law.speed_m_s).unwrap();
    let (ra, rb) = transient_factors(&Transient::Brush, kappa).unwrap();
    let s = case.law(f).unwrap();
    for r in 0..3 {
        for (c, t) in [ra, ra, rb].iter().enumerate() {
            let j = law.jacobian[r][c];
            assert!((s.s_matrix[r][c] - t * j).norm() <= 1e-12 * j.abs());
        }
        assert_eq!(s.load_term[r], Complex64::new(law.jacobian[r][3], 0.0));
    }
    let tk = Transient::Kalker { cells_per_axis: 16 };
    let t = factor_matrix(&tk, kappa, law.hertz.g, m.material.poisson_ratio).unwrap();
    let sk = law.linearise(f, &tk).unwrap();
    for r in 0..3 {
        for c in 0..3 {
            let j = law.jacobian[r][c];
            assert!((sk.s_matrix[r][c] - t[r][c] * j).norm() <= 1e-12 * j.abs());
        }
    }
}

#[test]
fn load_term_matches_a_central_difference_on_rebuilt_grids() {
    // exact_law.md §2: p = ∂Q/∂P at fixed creepages from the Hertz-scaling identities,
    // against (Q(P + h) − Q(P − h))/2h with every grid rebuilt around its own patch,
    // h = 1e-3 P, Newton to 1e-11: relative 1e-4 of each entry (truncation ≈ 1e-7,
    // solver noise ≈ 1e-11 F/h ≈ 1e-8 relative).
    let mut m = Model::reference();
    m.contact.exact.tolerance = 1e-11;
    let (_, law) = exact(&m);
    let p0 = m.operating.load_n;
    let h = 1e-3 * p0;
    let at = |p: f64| {
        let mut mm = m;
        mm.operating.load_n = p;
        let (_, l) = exact(&mm);
        [l.steady.qx0_n, l.steady.qy0_n, l.steady.mz0_nm]
    };
    let (up, dn) = (at(p0 + h), at(p0 - h));
    for r in 0..3 {
        let fd = (up[r] - dn[r]) / (2.0 * h);
        let p = law.jacobian[r][3];
        assert!(
            (fd - p).abs() <= 1e-4 * p.abs(),
            "row {r}: identity {p:e} vs difference {fd:e}"
        );
    }
}

#[test]
fn large_creepage_gives_the_full_slip_law() {
    // exact_law.md §7: at creepages × 30 the whole patch slips, and the exact law's forces
    // equal the high-spin (full-slip, Hertz pressure) law's within 1 % of μP.
    let mut m = Model::reference();
    m.operating.creepage_longitudinal *= 30.0;
    m.operating.creepage_lateral *= 30.0;
    let (_, law) = exact(&m);
    let hi = SinglePointCase::new(&m, ContactModel::HighSpin).unwrap();
    let h = hi.steady();
    let mup = m.operating.friction * m.operating.load_n;
    let e = &law.steady;
    assert!(
        (e.qx0_n - h.qx0_n).abs() < 0.01 * mup,
        "Qx {} vs {}",
        e.qx0_n,
        h.qx0_n
    );
    assert!(
        (e.qy0_n - h.qy0_n).abs() < 0.01 * mup,
        "Qy {} vs {}",
        e.qy0_n,
        h.qy0_n
    );
    assert!(law.diagnostics.stick_cells * 50 < law.diagnostics.contact_cells);
}

#[test]
fn small_creepage_gives_kalkers_linear_theory() {
    // exact_law.md §7: without spin and at creepages 1e-6 (|F| ≈ 1e-3 μP) the Jacobian is
    // Kalker's linear theory, −J_xx = G c² C11, −J_yy = G c² C22. The law's grid has the
    // discrete contact area of its normal solve (no staircase correction, exact_contact.md
    // §6), so it converges at O(h): on 20 and 40 cells the errors against the solver's
    // extrapolated coefficients (contact.kalker = solver) are below 5 % and 2.5 %, fall by a
    // factor 1.5–3 from 20 to 40, and the Richardson value 2 C(40) − C(20) is within 0.5 %.
    let mut m = Model::reference();
    m.wheel.conicity_rad = 0.0;
    m.operating.location_rad = 0.0;
    m.operating.creepage_longitudinal = 1e-6;
    m.operating.creepage_lateral = 1e-6;
    let coeffs = |n: usize| {
        let mut mm = m;
        mm.contact.exact.cells_per_axis = n;
        let (_, law) = exact(&mm);
        assert!(law.creepages.spin_per_m.abs() < 1e-12);
        let gc2 = mm.material.shear_modulus_pa() * law.hertz.c_m.powi(2);
        (
            law.hertz.g,
            [-law.jacobian[0][0] / gc2, -law.jacobian[1][1] / gc2],
        )
    };
    let (g, c20) = coeffs(20);
    let (_, c40) = coeffs(40);
    let k = KalkerCoefficients::from_solver(g, m.material.poisson_ratio, 20).unwrap();
    for (i, truth) in [k.c11, k.c22].into_iter().enumerate() {
        let (e20, e40) = (c20[i] / truth - 1.0, c40[i] / truth - 1.0);
        let rich = (2.0 * c40[i] - c20[i]) / truth - 1.0;
        assert!(
            e20.abs() < 0.05 && e40.abs() < 0.025,
            "C{i}: {e20:e}, {e40:e}"
        );
        let ratio = e20 / e40;
        assert!((1.5..3.0).contains(&ratio), "C{i}: order ratio {ratio}");
        assert!(
            rich.abs() < 5e-3,
            "C{i}: Richardson {rich:e} ({c20:?}, {c40:?}, {truth})"
        );
    }
}

#[test]
fn solver_coefficients_match_the_crate_and_the_table() {
    // exact_law.md §5: contact.kalker = solver gives the crate's offset-averaged, extrapolated
    // coefficients (1e-12) at the reference g, and Kalker's table within 0.6 %; the low-spin
    // law uses them (its linear S_xx = −G c² C11 R_A at the reference's saturation is
    // proportional to C11 below saturation: checked through `for_options`).
    let m = Model::reference();
    let (_, law) = exact(&m);
    let (g, nu) = (law.hertz.g, m.material.poisson_ratio);
    let k = KalkerCoefficients::from_solver(g, nu, 20).unwrap();
    let mat = wheelrail_contact::Material::from_shear(1.0, nu).unwrap();
    let (ex, _, _) = wheelrail_contact::kalker_extrapolated(&mat, g, 1.0, 20).unwrap();
    for (a, b) in [(k.c11, ex.c11), (k.c22, ex.c22), (k.c23, ex.c23)] {
        assert!((a - b).abs() <= 1e-12 * b.abs());
    }
    let t = KalkerCoefficients::new(g, nu).unwrap();
    for (a, b) in [(k.c11, t.c11), (k.c22, t.c22), (k.c23, t.c23)] {
        assert!((a / b - 1.0).abs() < 6e-3, "solver {a} vs table {b}");
    }
    let mut ms = m;
    ms.contact.kalker = KalkerSource::Solver;
    let o = KalkerCoefficients::for_options(g, nu, &ms.contact).unwrap();
    assert_eq!(o.c11, k.c11);
    assert_eq!(
        KalkerCoefficients::for_options(g, nu, &m.contact)
            .unwrap()
            .c11,
        t.c11
    );
}

#[test]
fn harmonic_factors_limit_reciprocity_interpolation_passivity() {
    // exact_law.md §3.4 on the reference ellipse, 16 cells (κ_max = 2.4):
    // κ → 0: every ratio within 1e-3 of 1 at κ = 1e-4; reciprocity C23′/C23′(0) =
    // C23/C23(0) within 2 % at every node; the interpolant against a direct solve between
    // the nodes (κ = 0.5) within 1e-4; passivity Re C > 0 for C11, C22, C33 on [0, κ_max];
    // the tail continuous at κ_max (1e-9) and ∝ κ^-1 (C11) and κ^-2 (C23) beyond it.
    let m = Model::reference();
    let (_, law) = exact(&m);
    let (g, nu) = (law.hertz.g, m.material.poisson_ratio);
    let t = harmonic::table(g, nu, 16).unwrap();
    let one = Complex64::new(1.0, 0.0);
    let r = t.ratios(1e-4).unwrap();
    for z in [r.c11, r.c22, r.c23, r.c23_reciprocal, r.c33] {
        assert!((z - one).norm() < 1e-3, "{z}");
    }
    for i in 0..=60 {
        let kappa = t.kappa_max * i as f64 / 60.0;
        let r = t.ratios(kappa).unwrap();
        assert!((r.c23_reciprocal - r.c23).norm() < 2e-2, "κ {kappa}: {r:?}");
        for z in [r.c11, r.c22, r.c33] {
            assert!(z.re > 0.0, "κ {kappa}: Re {z} ≤ 0");
        }
    }
    let mat = wheelrail_contact::Material::from_shear(1.0, nu).unwrap();
    let d = wheelrail_contact::kalker_harmonic_many(
        &mat,
        g,
        1.0,
        16,
        &[0.0, 0.5],
        &[[0.0, 0.0]],
        1e-10,
    )
    .unwrap();
    let r = t.ratios(0.5).unwrap();
    assert!(
        (r.c11 - d[1].c11 / d[0].c11.re).norm() < 1e-4,
        "{} vs {}",
        r.c11,
        d[1].c11 / d[0].c11.re
    );
    assert!((r.c33 - d[1].c33 / d[0].c33.re).norm() < 1e-4);
    let (lo, hi) = (
        t.ratios(t.kappa_max * (1.0 - 1e-12)).unwrap(),
        t.ratios(t.kappa_max * (1.0 + 1e-12)).unwrap(),
    );
    assert!((lo.c11 - hi.c11).norm() < 1e-9 && (lo.c23 - hi.c23).norm() < 1e-9);
    let (r1, r2) = (
        t.ratios(2.0 * t.kappa_max).unwrap(),
        t.ratios(4.0 * t.kappa_max).unwrap(),
    );
    assert!((r1.c11 / r2.c11 - 2.0).norm() < 1e-12);
    assert!((r1.c23 / r2.c23 - 4.0).norm() < 1e-12);
    // C(−κ) = conj C(κ)
    assert_eq!(
        t.ratios(-0.7).unwrap().c22,
        t.ratios(0.7).unwrap().c22.conj()
    );
}

#[test]
fn kalker_transient_on_the_low_spin_law_reduces_to_steady_at_zero_frequency() {
    // exact_law.md §3.1: at f = 0 every transient model gives the quasi-static law
    // (brush and Kalker equal, 1e-12); at 500 Hz Kalker's factors lag more than the brush
    // factors (|Im S_xx| larger: the slope −2.8κ against −0.589κ, exact_contact.md §10).
    let mut m = Model::reference();
    let b = SinglePointCase::new(&m, ContactModel::LowSpin).unwrap();
    m.contact.transient = Transient::Kalker { cells_per_axis: 16 };
    let k = SinglePointCase::new(&m, ContactModel::LowSpin).unwrap();
    let (b0, k0) = (b.law(0.0).unwrap(), k.law(0.0).unwrap());
    for r in 0..3 {
        for c in 0..3 {
            assert!(
                (b0.s_matrix[r][c] - k0.s_matrix[r][c]).norm() <= 1e-12 * b0.s_matrix[r][c].norm()
            );
        }
    }
    let (b5, k5) = (b.law(500.0).unwrap(), k.law(500.0).unwrap());
    let phase = |z: Complex64, z0: Complex64| (z / z0).arg().abs();
    assert!(
        phase(k5.s_matrix[0][0], k0.s_matrix[0][0]) > phase(b5.s_matrix[0][0], b0.s_matrix[0][0])
    );
}

#[test]
fn solver_failure_is_the_typed_contact_error_with_advice() {
    // exact_law.md §6: a grid too coarse for the solver reaches the user as
    // Error::Contact carrying the crate's error, naming the case and the deck key.
    let mut m = Model::reference();
    m.contact.exact.cells_per_axis = 4;
    let e = SinglePointCase::new(&m, ContactModel::Exact).unwrap_err();
    let text = e.to_string();
    match &e {
        Error::Contact { source, .. } => {
            assert!(
                matches!(source, wheelrail_contact::Error::GridTooCoarse { .. }),
                "{source:?}"
            )
        }
        other => panic!("not a contact error: {other:?}"),
    }
    assert!(
        text.contains("K = 51") && text.contains("contact.exact.cells_per_axis"),
        "{text}"
    );
}

/// F̂/F0 of one brush strip of half-length `l_m` in full stick, marched in time: the bristle
/// deflection u(s, t) (s from the leading edge) is transported at V with the source V ξ(t),
/// u(0, t) = 0 (the brush model's kinematics, contact.md §3.5), by exact transport along
/// the characteristics (Courant number 1) with the source integrated by the midpoint rule,
/// N cells; the force ∫u ds by the trapezoidal rule; ξ(t) = cos ωt. After one transit the
/// force is a pure sinusoid; its complex amplitude is fitted by least squares over the next
/// transits and at least three periods, and divided by the steady force 2ξℓ².
fn marched_strip(l_m: f64, speed_m_s: f64, omega: f64, n: usize) -> Complex64 {
    let ds = 2.0 * l_m / n as f64;
    let dt = ds / speed_m_s;
    let mut u = vec![0.0; n + 1];
    let transit = n;
    let period_steps = (2.0 * std::f64::consts::PI / omega / dt).ceil() as usize;
    let fit_steps = (3 * period_steps).max(2 * transit);
    let (mut scc, mut sss, mut scs, mut sfc, mut sfs) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for step in 0..(transit + 1 + fit_steps) {
        let t_mid = (step as f64 + 0.5) * dt;
        let src = speed_m_s * dt * (omega * t_mid).cos();
        for j in (1..=n).rev() {
            u[j] = u[j - 1] + src;
        }
        u[0] = 0.0;
        if step > transit {
            let t = (step as f64 + 1.0) * dt;
            let f = ds * (u.iter().sum::<f64>() - 0.5 * (u[0] + u[n]));
            let (c, s) = ((omega * t).cos(), (omega * t).sin());
            scc += c * c;
            sss += s * s;
            scs += c * s;
            sfc += f * c;
            sfs += f * s;
        }
    }
    // F(t) = A cos ωt + B sin ωt = Re((A − iB) e^{iωt})
    let det = scc * sss - scs * scs;
    let a = (sfc * sss - sfs * scs) / det;
    let b = (sfs * scc - sfc * scs) / det;
    Complex64::new(a, -b) / (2.0 * l_m * l_m)
}

#[test]
fn brush_factors_are_the_full_stick_limit_of_a_marched_brush() {
    // exact_law.md §3.4: the brush factors are the full-stick harmonic response of the
    // brush (Kalker's simplified) model. One strip marched in time reproduces the strip
    // function R0(z) = 2(z − 1 + e^{−z})/z², z = 2ikℓ (contact.md §3.5), within 1e-3 at
    // kℓ = 0.3, 1, 2.5 (200 cells: O(1/N²) ≈ 1e-4); the ellipse average of marched strips,
    // ℓ = a sin θ weighted by sin θ dθ and by the steady strip force ∝ ℓ² (48-point midpoint
    // rule in θ), reproduces the core's R_A(κ) at κ = 0.5 and 1.5 within 1e-3.
    let v = 27.8;
    let r0 = |z: Complex64| 2.0 * (z - 1.0 + (-z).exp()) / (z * z);
    for kl in [0.3, 1.0, 2.5] {
        let l = 3e-3;
        let omega = kl * v / l;
        let m = marched_strip(l, v, omega, 200);
        let want = r0(Complex64::new(0.0, 2.0 * kl));
        assert!(
            (m - want).norm() < 1e-3,
            "kℓ = {kl}: marched {m} vs R0 {want}"
        );
    }
    let a = 3e-3;
    for kappa in [0.5, 1.5] {
        let omega = kappa * v / a;
        let nth = 48;
        let (mut num, mut den) = (Complex64::new(0.0, 0.0), 0.0);
        for i in 0..nth {
            let th = (i as f64 + 0.5) * std::f64::consts::FRAC_PI_2 / nth as f64;
            let s = th.sin();
            let w = s * s * s;
            num += w * marched_strip(a * s, v, omega, 120);
            den += w;
        }
        let ra = num / den;
        let (want, _) = transient_factors(&Transient::Brush, kappa).unwrap();
        assert!(
            (ra - want).norm() < 1e-3,
            "κ = {kappa}: marched {ra} vs R_A {want}"
        );
    }
}
