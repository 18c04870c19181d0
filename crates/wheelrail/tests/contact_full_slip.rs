//! Tests of the high-spin (full slip with spin) law, `docs/model/contact.md` §4, §6.2 and
//! checks 18, 19, 21, 44 of §7; derivations in `docs/model/full_slip.md`.
//!
//! Run with `--nocapture` to see the convergence tables and the numbers of §4.3.
// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;

use wheelrail::contact::full_slip::{FullSlip, FullSlipInput, PoleLocation, RayRule};
use wheelrail::params::LoadTerm;
use wheelrail::{Complex64, Error};

// ---------------------------------------------------------------------------------------
// Reference data (reconstruction/contact.md §4.3): K = 51, P0 = 50 kN, μ = 0.4, ξs = sin(0.071)/0.46.

pub(crate) const P0: f64 = 50e3;
pub(crate) const MU: f64 = 0.4;
pub(crate) const XI: f64 = 1.45e-3;
pub(crate) const V: f64 = 27.8;

pub(crate) fn spin() -> f64 {
    (0.071f64).sin() / 0.46
}

/// Hertz semi-axes at K = 51 (contact.md §2.6 table): κ_H = 1 or 2.
pub(crate) fn axes(kappa_h: u8) -> (f64, f64) {
    match kappa_h {
        1 => (2.870e-3, 23.08e-3),
        _ => (3.616e-3, 29.08e-3),
    }
}

pub(crate) fn input(a: f64, b: f64, p: f64, mu: f64, xx: f64, xy: f64, xs: f64) -> FullSlipInput {
    FullSlipInput {
        semi_axis_x_m: a,
        semi_axis_y_m: b,
        load_n: p,
        friction: mu,
        creepage_x: xx,
        creepage_y: xy,
        spin_per_m: xs,
    }
}

pub(crate) fn reference_input(kappa_h: u8, s1: f64, s2: f64) -> FullSlipInput {
    let (a, b) = axes(kappa_h);
    input(a, b, P0, MU, s1 * XI, s2 * XI, spin())
}

/// A scalar output of the law.
type Getter<'a> = &'a dyn Fn(&FullSlip) -> f64;

pub(crate) fn law(inp: FullSlipInput) -> FullSlip {
    FullSlip::new(inp).expect("valid input")
}

pub(crate) fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Deterministic pseudo-random numbers (xorshift64*), uniform on [0, 1).
pub(crate) struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// Log-uniform magnitude with random sign.
    fn signed_log(&mut self, lo: f64, hi: f64) -> f64 {
        let m = (self.range(lo.ln(), hi.ln())).exp();
        if self.next() < 0.5 {
            -m
        } else {
            m
        }
    }
}

/// Random operating points: ellipse ratio 0.05–2, creepages 1e-5…1e-1, spin 1e-3…10 /m,
/// poles inside and outside.
pub(crate) fn random_inputs(n: usize, seed: u64) -> Vec<FullSlipInput> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let b = rng.range(4e-3, 30e-3);
            let a = b * rng.range(0.05, 2.0);
            let p = rng.range(5e3, 150e3);
            let mu = rng.range(0.1, 0.6);
            let xs = rng.signed_log(1e-3, 10.0);
            // Scale the creepages to the spin so the pole lands near the patch often.
            let scale = xs.abs() * b * rng.range(0.01, 5.0);
            let xx = rng.range(-1.0, 1.0) * scale;
            let xy = rng.range(-1.0, 1.0) * scale * a / b;
            input(a, b, p, mu, xx, xy, xs)
        })
        .collect()
}

/// Magnitude scales for rows/columns (ξx, ξy, ξs) → (1, 1, 1/b) so tangent entries compare.
/// Eigenvalues of a real symmetric 3×3 matrix, ascending, by the trigonometric solution of
/// the characteristic cubic (Smith 1961, CACM 4(4) 168) — independent of the code under test.
pub(crate) fn symmetric_eigenvalues_3(a: [[f64; 3]; 3]) -> [f64; 3] {
    let p1 = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
    let q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    let p2 = (a[0][0] - q).powi(2) + (a[1][1] - q).powi(2) + (a[2][2] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    if p == 0.0 {
        return [q; 3];
    }
    let mut b = a;
    for (i, row) in b.iter_mut().enumerate() {
        row[i] -= q;
        for v in row.iter_mut() {
            *v /= p;
        }
    }
    let det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
        - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
        + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    let r = (0.5 * det).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    let e1 = q + 2.0 * p * phi.cos();
    let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos();
    let e2 = 3.0 * q - e1 - e3;
    let mut e = [e1, e2, e3];
    e.sort_by(|x, y| x.total_cmp(y));
    e
}

pub(crate) fn tangent_scale(h: &[[f64; 3]; 3], b: f64) -> f64 {
    let s = [1.0, 1.0, 1.0 / b];
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((h[i][j] * s[i] * s[j]).abs());
        }
    }
    m
}

pub(crate) fn tangent_diff(h1: &[[f64; 3]; 3], h2: &[[f64; 3]; 3], b: f64) -> f64 {
    let s = [1.0, 1.0, 1.0 / b];
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max(((h1[i][j] - h2[i][j]) * s[i] * s[j]).abs());
        }
    }
    m / tangent_scale(h2, b)
}

/// Largest force/moment difference relative to μP (moment over μPb).
pub(crate) fn force_diff(f1: &FullSlip, f2: &FullSlip) -> f64 {
    let inp = f2.input();
    let mu_p = inp.friction * inp.load_n;
    let b = inp.semi_axis_y_m;
    ((f1.force_x_n() - f2.force_x_n()).abs())
        .max((f1.force_y_n() - f2.force_y_n()).abs())
        .max((f1.moment_z_nm() - f2.moment_z_nm()).abs() / b)
        / mu_p
}

// ---------------------------------------------------------------------------------------
// §4.3 reference values.

#[test]
fn reference_values_kappa_1() {
    let fs = law(reference_input(1, 1.0, -1.0));
    let h = fs.tangent();
    let b = axes(1).1;
    println!(
        "κH=1: Q0 = ({:.1}, {:.1}) N, |Q0|/μP0 = {:.4}, Mz0 = {:.2} N m ({:.4} μP0 b), W0 = {:.1} W",
        fs.force_x_n(),
        fs.force_y_n(),
        fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0),
        fs.moment_z_nm(),
        fs.moment_z_nm() / (MU * P0 * b),
        fs.steady_forces(V).unwrap().w0_w
    );
    println!("  H = {h:.1?}");
    assert_eq!(fs.pole_location(), PoleLocation::Outside);
    assert!(rel(fs.force_x_n(), -9.37e3) < 0.01);
    assert!(rel(fs.force_y_n(), 13.55e3) < 0.01);
    assert!(rel(fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0), 0.824) < 0.01);
    assert!(rel(fs.moment_z_nm(), -99.2) < 0.01);
    assert!(rel(fs.moment_z_nm() / (MU * P0 * b), -0.215) < 0.01);
    assert!(rel(h[0][0], -5.74e6) < 0.01);
    assert!(rel(h[0][1], -1.80e6) < 0.01);
    assert!(rel(h[1][0], -1.80e6) < 0.01);
    assert!(rel(h[1][1], -3.71e6) < 0.01);
    assert!(rel(h[0][2], 3.71e4) < 0.01);
    assert!(rel(h[1][2], -1.80e4) < 0.01);
    assert!(rel(h[2][2], -518.0) < 0.01);
    assert!(rel(fs.steady_forces(V).unwrap().w0_w, 1.35e3) < 0.01);
    // Check-26 lever arm |M_z0/Q_x0| = 10.6 mm (reconstruction/contact.md §6.2).
    assert!(rel((fs.moment_z_nm() / fs.force_x_n()).abs(), 10.6e-3) < 0.01);
}

#[test]
fn reference_values_kappa_2() {
    let fs = law(reference_input(2, 1.0, -1.0));
    let h = fs.tangent();
    let b = axes(2).1;
    println!(
        "κH=2: Q0 = ({:.1}, {:.1}) N, |Q0|/μP0 = {:.4}, Mz0 = {:.2} N m ({:.4} μP0 b), W0 = {:.1} W",
        fs.force_x_n(),
        fs.force_y_n(),
        fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0),
        fs.moment_z_nm(),
        fs.moment_z_nm() / (MU * P0 * b),
        fs.steady_forces(V).unwrap().w0_w
    );
    println!("  H = {h:.1?}");
    assert!(rel(fs.force_x_n(), -8.04e3) < 0.01);
    assert!(rel(fs.force_y_n(), 12.78e3) < 0.01);
    assert!(rel(fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0), 0.755) < 0.01);
    assert!(rel(fs.moment_z_nm(), -147.1) < 0.01);
    assert!(rel(fs.moment_z_nm() / (MU * P0 * b), -0.253) < 0.01);
    assert!(rel(h[0][0], -5.15e6) < 0.01);
    assert!(rel(h[0][1], -1.18e6) < 0.01);
    assert!(rel(h[1][1], -3.84e6) < 0.01);
    assert!(rel(h[0][2], 3.73e4) < 0.01);
    assert!(rel(h[1][2], -2.50e4) < 0.01);
    assert!(rel(h[2][2], -585.0) < 0.01);
    // Lever arm 18.3 mm (reconstruction/contact.md §6.2).
    assert!(rel((fs.moment_z_nm() / fs.force_x_n()).abs(), 18.3e-3) < 0.01);
}

#[test]
fn sign_symmetries_sigma1_sigma2() {
    // reconstruction/contact.md §4.3: Q_x0 = −9373 σ1, Q_y0 = −13549 σ2, S12 = +1.80e6 σ1σ2,
    // s_x = +3.71e4 σ1, s_y = +1.80e4 σ2; S11, S22, M_z0, m unchanged. Exact mirror symmetries.
    for kappa in [1u8, 2] {
        let base = law(reference_input(kappa, 1.0, 1.0));
        let hb = base.tangent();
        if kappa == 1 {
            assert!(rel(base.force_x_n(), -9373.0) < 1e-3);
            assert!(rel(base.force_y_n(), -13549.0) < 1e-3);
            assert!(rel(hb[0][1], 1.80e6) < 0.01);
            assert!(rel(hb[0][2], 3.71e4) < 0.01);
            assert!(rel(hb[1][2], 1.80e4) < 0.01);
        }
        for (s1, s2) in [(1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let fs = law(reference_input(kappa, s1, s2));
            let h = fs.tangent();
            let tol = 1e-12;
            assert!(rel(fs.force_x_n(), s1 * base.force_x_n()) < tol);
            assert!(rel(fs.force_y_n(), s2 * base.force_y_n()) < tol);
            assert!(rel(fs.moment_z_nm(), base.moment_z_nm()) < tol);
            assert!(rel(fs.dissipation_n(), base.dissipation_n()) < tol);
            assert!(rel(h[0][0], hb[0][0]) < tol);
            assert!(rel(h[1][1], hb[1][1]) < tol);
            assert!(rel(h[0][1], s1 * s2 * hb[0][1]) < tol);
            assert!(rel(h[0][2], s1 * hb[0][2]) < tol);
            assert!(rel(h[1][2], s2 * hb[1][2]) < tol);
            assert!(rel(h[2][2], hb[2][2]) < tol);
        }
    }
}

#[test]
fn saturation_table_along_45_degrees() {
    // reconstruction/contact.md §4.3 "Q0 → μP0 at creepages ≈ 0.002", K = 51; values printed to 2 digits.
    let mags = [0.5e-3, 1e-3, 2.05e-3, 3e-3, 4e-3, 6e-3];
    let tables = [
        (1u8, [0.37, 0.59, 0.82, 0.91, 0.95, 0.98]),
        (2u8, [0.30, 0.52, 0.76, 0.86, 0.92, 0.97]),
    ];
    for (kappa, expect) in tables {
        let (a, b) = axes(kappa);
        let mut prev = 0.0;
        print!("κH={kappa}: |Q0|/μP0 =");
        for (m, e) in mags.iter().zip(expect) {
            let c = m / 2f64.sqrt();
            let fs = law(input(a, b, P0, MU, c, -c, spin()));
            let r = fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0);
            print!(" {r:.4}");
            // Two-digit table; its 0.76 (κH = 2, reference) is the 0.755 of the Q0 row rounded up.
            assert!((r - e).abs() <= 0.006, "κH={kappa}, |ξ|={m}: {r} vs {e}");
            assert!(r > prev);
            prev = r;
        }
        println!();
    }
    // Check 21 acceptance: ≥ 0.7 at the reference point; ≥ 0.9 at 3e-3 for κH = 1.
    let r = |kappa: u8, m: f64| {
        let (a, b) = axes(kappa);
        let c = m / 2f64.sqrt();
        let fs = law(input(a, b, P0, MU, c, -c, spin()));
        fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0)
    };
    assert!(r(1, 2.05e-3) >= 0.7 && r(2, 2.05e-3) >= 0.7);
    assert!(r(1, 3e-3) >= 0.9);
}

// ---------------------------------------------------------------------------------------
// Properties (reconstruction/contact.md §4.1, check 44).

#[test]
fn force_bounded_by_mu_p() {
    for inp in random_inputs(400, 0x1234_5678) {
        let fs = law(inp);
        let mu_p = inp.friction * inp.load_n;
        let q = fs.force_x_n().hypot(fs.force_y_n());
        assert!(
            q <= mu_p * (1.0 + 1e-12),
            "{inp:?}: |Q| = {q} > μP = {mu_p}"
        );
        assert!(q < mu_p, "with spin the force is strictly below μP");
        assert!(fs.dissipation_n() > 0.0);
        // |M_z| ≤ μ∬p|r|dA ≤ μP max(a, b).
        assert!(fs.moment_z_nm().abs() <= mu_p * inp.semi_axis_x_m.max(inp.semi_axis_y_m));
    }
}

#[test]
fn force_saturates_as_creepage_grows() {
    let (a, b) = axes(1);
    let mut prev = 0.0;
    for m in [1e-4, 1e-3, 1e-2, 1e-1, 1.0] {
        let c = m / 2f64.sqrt();
        let fs = law(input(a, b, P0, MU, c, -c, spin()));
        let r = fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0);
        assert!(r > prev && r < 1.0);
        prev = r;
    }
    assert!(prev > 1.0 - 1e-4, "{prev}");
    // Pure creepage is exactly saturated.
    let fs = law(input(a, b, P0, MU, 1e-3, -2e-3, 0.0));
    let r = fs.force_x_n().hypot(fs.force_y_n()) / (MU * P0);
    assert!((r - 1.0).abs() < 1e-15);
}

#[test]
fn tangent_symmetric_and_euler() {
    let mut cases = random_inputs(300, 0xdead_beef);
    cases.push(reference_input(1, 1.0, -1.0));
    cases.push(reference_input(2, 1.0, -1.0));
    let (a, b) = axes(1);
    cases.push(input(a, b, P0, MU, XI, -0.29e-3, spin())); // pole inside
    cases.push(input(a, b, P0, MU, 0.0, 0.0, spin())); // pole at the centre
    cases.push(input(a, b, P0, MU, XI, -XI, 0.0)); // pure creepage
    let mut worst_sym = 0.0f64;
    let mut worst_euler = 0.0f64;
    for inp in cases {
        let fs = law(inp);
        let h = fs.tangent();
        let b = inp.semi_axis_y_m;
        let scale = tangent_scale(&h, b);
        let s = [1.0, 1.0, 1.0 / b];
        for i in 0..3 {
            for j in 0..3 {
                let d = (h[i][j] - h[j][i]).abs() * s[i] * s[j] / scale;
                worst_sym = worst_sym.max(d);
            }
        }
        // H·ξ0 = 0 (rows) — and ξ0ᵀH = 0, the §6.2 identity Q′·ξ0 + M′ξs0 = 0 at fixed load.
        let x = [inp.creepage_x, inp.creepage_y, inp.spin_per_m];
        let xs = [x[0], x[1], x[2] * b];
        let xnorm = xs.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for i in 0..3 {
            let row: f64 = (0..3).map(|j| h[i][j] * x[j]).sum();
            let col: f64 = (0..3).map(|j| h[j][i] * x[j]).sum();
            worst_euler = worst_euler.max(row.abs() * s[i] / (scale * xnorm));
            worst_euler = worst_euler.max(col.abs() * s[i] / (scale * xnorm));
        }
        // Negative semi-definite (H = −∇²D, D convex): every eigenvalue of the
        // dimensionless S H S (S = diag(1, 1, 1/b)) is ≤ 0 to rounding, one is ≈ 0 (H ξ0 = 0).
        let mut hs = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                hs[i][j] = 0.5 * (h[i][j] + h[j][i]) * s[i] * s[j] / scale;
            }
        }
        let ev = symmetric_eigenvalues_3(hs);
        assert!(ev[2].abs() <= 1e-12, "{inp:?}: eigenvalues {ev:?}");
        assert!(
            ev[1] < -1e-6,
            "{inp:?}: H has a second null direction {ev:?}"
        );
    }
    println!("tangent: worst asymmetry {worst_sym:.1e}, worst |H·ξ0| {worst_euler:.1e}");
    assert!(worst_sym < 1e-15, "{worst_sym}");
    assert!(worst_euler < 1e-13, "{worst_euler}");
}

#[test]
fn power_equals_v_times_dissipation() {
    let mut cases = random_inputs(200, 42);
    cases.push(reference_input(1, 1.0, -1.0));
    for inp in cases {
        let fs = law(inp);
        let w_forces = -V
            * (fs.force_x_n() * inp.creepage_x
                + fs.force_y_n() * inp.creepage_y
                + fs.moment_z_nm() * inp.spin_per_m);
        // W0 of the steady forces (wear::power) against V·D0, D0 the dissipation
        // integral μ∬p|s|dA computed independently by the same quadrature.
        let st = fs.steady_forces(V).unwrap();
        let w = st.w0_w;
        assert!(
            rel(w, V * fs.dissipation_n()) < 1e-12,
            "{inp:?}: {w} vs V D0"
        );
        assert!(rel(w_forces, w) < 1e-15, "{inp:?}: {w_forces} vs {w}");
        assert_eq!(st.qx0_n.to_bits(), fs.force_x_n().to_bits());
        assert_eq!(st.qy0_n.to_bits(), fs.force_y_n().to_bits());
        assert_eq!(st.mz0_nm.to_bits(), fs.moment_z_nm().to_bits());
    }
    // At the reference point the spin part of W0, −V M_z0 ξs0, is positive.
    let r = reference_input(1, 1.0, -1.0);
    assert!(-V * law(r).moment_z_nm() * r.spin_per_m > 0.0);
}

#[test]
fn dissipation_identity_with_full_load_term() {
    // reconstruction/contact.md §6.2: W′ (six terms, Full load term) =
    // −V(Q0·ξ′ + M_z0 ξ′s) + ((W0 + W_s0/3)/P0) P′.
    let mut rng = Rng(7);
    let mut cases = random_inputs(100, 99);
    cases.push(reference_input(1, 1.0, -1.0));
    cases.push(reference_input(2, -1.0, 1.0));
    for inp in cases {
        let fs = law(inp);
        let lin = fs.linearise(LoadTerm::Full);
        let xi0 = [inp.creepage_x, inp.creepage_y, inp.spin_per_m];
        let f0 = [fs.force_x_n(), fs.force_y_n(), fs.moment_z_nm()];
        let mut c = || Complex64::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let b = inp.semi_axis_y_m;
        let dxi = [1e-4 * c(), 1e-4 * c(), 1e-4 / b * c()];
        let dp = 1e3 * c();
        let mut df = [Complex64::new(0.0, 0.0); 3];
        for i in 0..3 {
            df[i] = lin.load_term[i] * dp;
            for j in 0..3 {
                df[i] += lin.s_matrix[i][j] * dxi[j];
            }
        }
        let mut six = Complex64::new(0.0, 0.0);
        for i in 0..3 {
            six += f0[i] * dxi[i] + df[i] * xi0[i];
        }
        six *= -V;
        let w0 = fs.steady_forces(V).unwrap().w0_w;
        let ws0 = -V * fs.moment_z_nm() * inp.spin_per_m;
        let mut steady = Complex64::new(0.0, 0.0);
        for i in 0..3 {
            steady += f0[i] * dxi[i];
        }
        let ident = -V * steady + (w0 + ws0 / 3.0) / inp.load_n * dp;
        // Scale: the largest single term.
        let mut scale = (V * steady)
            .norm()
            .max(((w0 + ws0 / 3.0) / inp.load_n * dp).norm());
        for i in 0..3 {
            scale = scale.max((V * df[i] * xi0[i]).norm());
        }
        assert!(
            (six - ident).norm() < 1e-12 * scale,
            "{inp:?}: {six} vs {ident}"
        );
    }
}

#[test]
fn load_term_full_and_size_only() {
    for kappa in [1u8, 2] {
        let inp = reference_input(kappa, 1.0, -1.0);
        let fs = law(inp);
        let full = fs.load_derivative(LoadTerm::Full);
        let size = fs.load_derivative(LoadTerm::SizeOnly);
        let h = fs.tangent();
        let xs = inp.spin_per_m;
        // Formulas of reconstruction/contact.md §4.2.
        assert!(rel(full[0], fs.force_x_n() / P0 + h[0][2] * xs / (3.0 * P0)) < 1e-14);
        assert!(rel(full[1], fs.force_y_n() / P0 + h[1][2] * xs / (3.0 * P0)) < 1e-14);
        assert!(
            rel(
                full[2],
                4.0 * fs.moment_z_nm() / (3.0 * P0) + h[2][2] * xs / (3.0 * P0)
            ) < 1e-14
        );
        // Full − SizeOnly is the μP-proportional part (Q0/P0, M_z0/P0).
        assert!(rel(full[0] - size[0], fs.force_x_n() / P0) < 1e-12);
        assert!(rel(full[1] - size[1], fs.force_y_n() / P0) < 1e-12);
        assert!(rel(full[2] - size[2], fs.moment_z_nm() / P0) < 1e-12);

        // Independent check by central differences in P with a, b ∝ P^{1/3}, creepages fixed.
        let (a, b) = (inp.semi_axis_x_m, inp.semi_axis_y_m);
        let dp = 1.0;
        let at = |p: f64, mu_p_load: f64| {
            let r = (p / P0).cbrt();
            law(input(
                a * r,
                b * r,
                mu_p_load,
                MU,
                inp.creepage_x,
                inp.creepage_y,
                xs,
            ))
        };
        let fd = |g: Getter, mu_p_follows: bool| {
            let (lp, lm) = if mu_p_follows {
                (P0 + dp, P0 - dp)
            } else {
                (P0, P0)
            };
            (g(&at(P0 + dp, lp)) - g(&at(P0 - dp, lm))) / (2.0 * dp)
        };
        let getters: [Getter; 3] = [
            &|f: &FullSlip| f.force_x_n(),
            &|f: &FullSlip| f.force_y_n(),
            &|f: &FullSlip| f.moment_z_nm(),
        ];
        for i in 0..3 {
            let fd_full = fd(getters[i], true);
            let fd_size = fd(getters[i], false);
            assert!(
                rel(full[i], fd_full) < 1e-6,
                "Full {i}: {} vs {fd_full}",
                full[i]
            );
            assert!(
                rel(size[i], fd_size) < 1e-6,
                "Size {i}: {} vs {fd_size}",
                size[i]
            );
        }
        println!(
            "κH={kappa}: load term Full = ({:.4e}, {:.4e}, {:.4e} m), SizeOnly = ({:.4e}, {:.4e}, {:.4e} m)",
            full[0], full[1], full[2], size[0], size[1], size[2]
        );
    }
}

#[test]
fn linearised_law_is_real_tangent_plus_load_term() {
    let fs = law(reference_input(1, 1.0, -1.0));
    for lt in [LoadTerm::Full, LoadTerm::SizeOnly] {
        let lin = fs.linearise(lt);
        let h = fs.tangent();
        let p = fs.load_derivative(lt);
        for i in 0..3 {
            assert_eq!(lin.load_term[i], Complex64::new(p[i], 0.0));
            for j in 0..3 {
                assert_eq!(lin.s_matrix[i][j], Complex64::new(h[i][j], 0.0));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Scaling (checks 18, 19; reconstruction/contact.md §4.1(iii), §4.2).

#[test]
fn scaling_with_load_and_friction() {
    // At fixed dimensionless creepage (ξ and ξs·b fixed), with a, b ∝ P^{1/3}:
    // Q, S ∝ μP; s, M_z ∝ μP^{4/3}; m ∝ μP^{5/3}; W0 ∝ μP. Exponents from 25/50/100 kN.
    let (a0, b0) = axes(1);
    let eval = |p: f64, mu: f64| {
        let r = (p / P0).cbrt();
        law(input(a0 * r, b0 * r, p, mu, XI, -XI, spin() / r))
    };
    let loads = [25e3, 50e3, 100e3];
    for mu in [0.2, 0.4] {
        let fs: Vec<FullSlip> = loads.iter().map(|&p| eval(p, mu)).collect();
        let expo = |g: Getter, i: usize, j: usize| {
            (g(&fs[j]) / g(&fs[i])).ln() / (loads[j] / loads[i]).ln()
        };
        let checks: [(&str, Getter, f64); 9] = [
            ("Qx", &|f| f.force_x_n(), 1.0),
            ("Mz", &|f| f.moment_z_nm(), 4.0 / 3.0),
            ("W0", &|f| f.steady_forces(V).unwrap().w0_w, 1.0),
            ("S11", &|f| f.tangent()[0][0], 1.0),
            ("S12", &|f| f.tangent()[0][1], 1.0),
            ("S22", &|f| f.tangent()[1][1], 1.0),
            ("s_x", &|f| f.tangent()[0][2], 4.0 / 3.0),
            ("s_y", &|f| f.tangent()[1][2], 4.0 / 3.0),
            ("m", &|f| f.tangent()[2][2], 5.0 / 3.0),
        ];
        for (name, g, want) in checks {
            for (i, j) in [(0, 1), (1, 2), (0, 2)] {
                let e = expo(g, i, j);
                assert!(
                    (e - want).abs() < 1e-10,
                    "μ={mu} {name}: exponent {e} vs {want}"
                );
            }
        }
        if mu > 0.3 {
            println!(
                "scaling exponents (25→100 kN): S11 {:.12}, s_x {:.12}, m {:.12}, W0 {:.12}",
                expo(&|f| f.tangent()[0][0], 0, 2),
                expo(&|f| f.tangent()[0][2], 0, 2),
                expo(&|f| f.tangent()[2][2], 0, 2),
                expo(&|f| f.steady_forces(V).unwrap().w0_w, 0, 2)
            );
        }
    }
    // Proportional to μ at fixed everything else.
    for p in loads {
        let f2 = eval(p, 0.2);
        let f4 = eval(p, 0.4);
        assert!(rel(f4.force_x_n(), 2.0 * f2.force_x_n()) < 1e-14);
        assert!(
            rel(
                f4.steady_forces(V).unwrap().w0_w,
                2.0 * f2.steady_forces(V).unwrap().w0_w
            ) < 1e-14
        );
        assert!(rel(f4.tangent()[0][2], 2.0 * f2.tangent()[0][2]) < 1e-14);
        assert!(rel(f4.tangent()[2][2], 2.0 * f2.tangent()[2][2]) < 1e-14);
    }
    // For information: at fixed *physical* ξs (a, b ∝ P^{1/3}) W0 is not exactly ∝ μP0.
    let phys: Vec<f64> = loads
        .iter()
        .map(|&p| {
            let r = (p / P0).cbrt();
            law(input(a0 * r, b0 * r, p, MU, XI, -XI, spin()))
                .steady_forces(V)
                .unwrap()
                .w0_w
                / p
        })
        .collect();
    println!(
        "W0/P0 at fixed physical ξs, P0 = 25/50/100 kN: {:.4} / {:.4} / {:.4} W/N",
        phys[0], phys[1], phys[2]
    );
}

// ---------------------------------------------------------------------------------------
// Degenerate creepages.

#[test]
fn pure_creepage_closed_form_and_limit() {
    let (a, b) = axes(1);
    let mu_p = MU * P0;
    let (xx, xy): (f64, f64) = (1.2e-3, -0.7e-3);
    let xi = xx.hypot(xy);
    let f0 = law(input(a, b, P0, MU, xx, xy, 0.0));
    assert_eq!(f0.pole_location(), PoleLocation::AtInfinity);
    assert!(f0.pole_m().is_none());
    assert!(rel(f0.force_x_n(), -mu_p * xx / xi) < 1e-15);
    assert!(rel(f0.force_y_n(), -mu_p * xy / xi) < 1e-15);
    assert!(f0.moment_z_nm().abs() < 1e-300);
    assert!(rel(f0.dissipation_n(), mu_p * xi) < 1e-15);
    // The ray quadrature approaches the closed form as ξs → 0.
    for ratio in [1e-3, 1e-6, 1e-9, 1e-12] {
        let xs = ratio * xi / b;
        let f = law(input(a, b, P0, MU, xx, xy, xs));
        assert_eq!(f.pole_location(), PoleLocation::Outside);
        let h0 = f0.tangent();
        let h = f.tangent();
        // Q − Q(0) = O(ratio²); M_z = m ξs + O(ratio³).
        let eq = (f.force_x_n() - f0.force_x_n())
            .abs()
            .max((f.force_y_n() - f0.force_y_n()).abs())
            / mu_p;
        assert!(eq < 10.0 * ratio * ratio + 1e-14, "ratio {ratio}: {eq:.1e}");
        let mz_lin = h0[2][2] * xs;
        let emz = (f.moment_z_nm() - mz_lin).abs();
        assert!(
            emz < 10.0 * ratio * ratio * mz_lin.abs() + 1e-15 * mu_p * b,
            "ratio {ratio}: {emz:.1e}"
        );
        let eh = tangent_diff(&h, &h0, b);
        assert!(eh < 10.0 * ratio + 1e-12, "ratio {ratio}: {eh:.1e}");
    }
    // Below the switch the closed form is used and gives M_z = m ξs.
    let xs = 1e-16 * xi / b;
    let f = law(input(a, b, P0, MU, xx, xy, xs));
    assert_eq!(f.pole_location(), PoleLocation::AtInfinity);
    assert!(rel(f.moment_z_nm(), f0.tangent()[2][2] * xs) < 1e-15);
}

#[test]
fn full_sign_flip_reverses_forces() {
    for inp in random_inputs(50, 5) {
        let f = law(inp);
        let mut neg = inp;
        neg.creepage_x = -inp.creepage_x;
        neg.creepage_y = -inp.creepage_y;
        neg.spin_per_m = -inp.spin_per_m;
        let g = law(neg);
        let mu_p = inp.friction * inp.load_n;
        let b = inp.semi_axis_y_m;
        assert!((f.force_x_n() + g.force_x_n()).abs() < 1e-13 * mu_p);
        assert!((f.force_y_n() + g.force_y_n()).abs() < 1e-13 * mu_p);
        assert!((f.moment_z_nm() + g.moment_z_nm()).abs() < 1e-13 * mu_p * b);
        assert!(rel(g.dissipation_n(), f.dissipation_n()) < 1e-13);
        assert!(tangent_diff(&g.tangent(), &f.tangent(), b) < 1e-13);
    }
}

#[test]
fn invalid_inputs_are_errors() {
    let good = reference_input(1, 1.0, -1.0);
    let bad_values = [0.0, -1.0, f64::NAN, f64::INFINITY];
    for v in bad_values {
        for k in 0..4 {
            let mut inp = good;
            match k {
                0 => inp.semi_axis_x_m = v,
                1 => inp.semi_axis_y_m = v,
                2 => inp.load_n = v,
                _ => inp.friction = v,
            }
            assert!(
                matches!(FullSlip::new(inp), Err(Error::InvalidParameter { .. })),
                "{inp:?}"
            );
        }
    }
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..3 {
            let mut inp = good;
            match k {
                0 => inp.creepage_x = v,
                1 => inp.creepage_y = v,
                _ => inp.spin_per_m = v,
            }
            assert!(FullSlip::new(inp).is_err(), "{inp:?}");
        }
    }
    let mut zero = good;
    zero.creepage_x = 0.0;
    zero.creepage_y = 0.0;
    zero.spin_per_m = 0.0;
    assert!(FullSlip::new(zero).is_err());
    assert!(FullSlip::with_rule(good, RayRule::Fixed(0)).is_err());
    let fs = law(good);
    assert!(fs.steady_forces(-1.0).is_err());
    assert!(fs.steady_forces(f64::NAN).is_err());
    assert!(fs.steady_forces(0.0).is_ok());
}

#[test]
fn pole_position_and_location() {
    let fs = law(reference_input(1, 1.0, -1.0));
    let (xp, yp) = fs.pole_m().unwrap();
    // reconstruction/contact.md §4.1(iv): x_p = ∓9.4 mm at the reference point.
    assert!(rel(xp, 9.40e-3) < 0.01 && rel(yp, 9.40e-3) < 0.01);
    let (a, b) = axes(1);
    let inside = law(input(a, b, P0, MU, XI, -0.29e-3, spin()));
    assert_eq!(inside.pole_location(), PoleLocation::Inside);
    let (xp, yp) = inside.pole_m().unwrap();
    assert!((xp / a).powi(2) + (yp / b).powi(2) < 1.0);
}

/// Calibration sweep of the automatic ray rule (`docs/model/full_slip.md` §5): five ellipse
/// ratios × 20 pole radii (0 … 1e6, including 1 ± 1e-8) × 10 directions, each against a
/// 4096-ray reference. Slow in debug builds; run with
/// `cargo test --release -p wheelrail --test suite contact_full_slip:: -- --ignored --nocapture`.
#[test]
#[ignore]
fn automatic_rule_sweep() {
    let xs = 0.1542;
    let mut worst = (0.0f64, 0.0f64);
    let mut count = 0;
    for (a, b) in [
        (2.870e-3, 23.08e-3),
        (5e-3, 5e-3),
        (20e-3, 4e-3),
        (0.6e-3, 30e-3),
        (2.513e-3, 30.33e-3),
    ] {
        for r in [
            0.0,
            0.3,
            0.6,
            0.9,
            0.99,
            0.9999,
            1.0 - 1e-8,
            1.0,
            1.0 + 1e-8,
            1.0001,
            1.01,
            1.1,
            1.3,
            1.5,
            2.0,
            3.0,
            5.0,
            10.0,
            100.0,
            1e6,
        ] {
            for th in [0.0f64, 0.1, 0.3, 0.785, 1.2, 1.5, PI / 2.0, 2.0, 3.0, 4.0] {
                if r == 0.0 && th > 0.0 {
                    continue;
                }
                let (px, py) = (r * th.cos(), r * th.sin());
                let inp = input(a, b, P0, MU, py * xs * b, -px * xs * a, xs);
                let reference = FullSlip::with_rule(inp, RayRule::Fixed(4096)).unwrap();
                let auto = law(inp);
                let ef = force_diff(&auto, &reference);
                let eh = tangent_diff(&auto.tangent(), &reference.tangent(), b);
                worst = (worst.0.max(ef), worst.1.max(eh));
                count += 1;
                assert!(
                    ef < 2e-13 && eh < 2e-13,
                    "a={a} b={b} |P|={r} θ={th}: {ef:.1e} {eh:.1e} ({} rays)",
                    auto.rays_used()
                );
            }
        }
    }
    println!(
        "automatic rule over {count} cases: worst force error {:.1e}, tangent {:.1e}",
        worst.0, worst.1
    );
}
