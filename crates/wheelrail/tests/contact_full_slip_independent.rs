//! Independent checks of the high-spin (full slip with spin) law (`docs/model/contact.md` §4,
//! `docs/model/full_slip.md`): the tangent against central differences, the forces against a
//! brute-force quadrature over the patch and a semi-independent ray quadrature, and the
//! convergence with the number of rays. The reference data and helpers are those of
//! `contact_full_slip.rs`. Run with `--nocapture` to see the convergence tables.
// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;

use wheelrail::contact::full_slip::{
    automatic_ray_count, FullSlip, FullSlipInput, PoleLocation, RayRule,
};
use wheelrail::numerics::gauss::GaussLegendre;

use crate::contact_full_slip::*;
// ---------------------------------------------------------------------------------------
// Independent checks: finite differences, brute force.

fn central_difference_tangent(inp: FullSlipInput) -> [[f64; 3]; 3] {
    let b = inp.semi_axis_y_m;
    let steps = [1e-7, 1e-7, 1e-7 / b];
    let mut h = [[0.0; 3]; 3];
    for j in 0..3 {
        let mut plus = inp;
        let mut minus = inp;
        match j {
            0 => {
                plus.creepage_x += steps[0];
                minus.creepage_x -= steps[0];
            }
            1 => {
                plus.creepage_y += steps[1];
                minus.creepage_y -= steps[1];
            }
            _ => {
                plus.spin_per_m += steps[2];
                minus.spin_per_m -= steps[2];
            }
        }
        let fp = law(plus);
        let fm = law(minus);
        let d = 2.0 * steps[j];
        h[0][j] = (fp.force_x_n() - fm.force_x_n()) / d;
        h[1][j] = (fp.force_y_n() - fm.force_y_n()) / d;
        h[2][j] = (fp.moment_z_nm() - fm.moment_z_nm()) / d;
    }
    h
}

#[test]
fn tangent_against_central_differences() {
    let (a, b) = axes(1);
    let cases = [
        reference_input(1, 1.0, -1.0),
        reference_input(2, -1.0, -1.0),
        input(a, b, P0, MU, XI, -0.29e-3, spin()), // pole inside
        input(a, b, P0, MU, 0.3e-3, 0.2e-3, spin()), // pole inside, off-axis
        input(a, b, P0, MU, 2e-3, 0.0, 0.05),      // pole outside along y
    ];
    for inp in cases {
        let fs = law(inp);
        let fd = central_difference_tangent(inp);
        let e = tangent_diff(&fd, &fs.tangent(), inp.semi_axis_y_m);
        println!("FD vs analytic tangent ({:?}): {e:.1e}", fs.pole_location());
        assert!(e < 1e-6, "{inp:?}: {e}");
    }
}

/// Brute force over the scaled unit disc in polar coordinates about its centre,
/// X = r cos t, Y = r sin t, r = sin u: the Hertz weight √(1 − r²) r dr = sin u cos²u du is
/// smooth. Gauss–Legendre in u, trapezoid in t. Returns (Q_x, Q_y, M_z, D, H).
fn brute_force(inp: FullSlipInput, nu: usize, nt: usize) -> (f64, f64, f64, f64, [[f64; 3]; 3]) {
    let (a, b) = (inp.semi_axis_x_m, inp.semi_axis_y_m);
    let p0 = 3.0 * inp.load_n / (2.0 * PI * a * b);
    let mu = inp.friction;
    let gl = GaussLegendre::new(nu).unwrap();
    let (mut qx, mut qy, mut mz, mut d) = (0.0, 0.0, 0.0, 0.0);
    let mut h = [[0.0; 3]; 3];
    for (tu, wu) in gl.nodes().iter().zip(gl.weights()) {
        let u = 0.25 * PI * (tu + 1.0);
        let wu = wu * 0.25 * PI;
        let (su, cu) = u.sin_cos();
        let r = su;
        let radial = wu * su * cu * cu; // √(1 − r²) r dr
        for k in 0..nt {
            let t = 2.0 * PI * (k as f64 + 0.5) / nt as f64;
            let w = radial * 2.0 * PI / nt as f64 * p0 * a * b; // p dA
            let x = a * r * t.cos();
            let y = b * r * t.sin();
            let sx = inp.creepage_x - inp.spin_per_m * y;
            let sy = inp.creepage_y + inp.spin_per_m * x;
            let s = sx.hypot(sy);
            qx -= mu * w * sx / s;
            qy -= mu * w * sy / s;
            mz -= mu * w * (x * sy - y * sx) / s;
            d += mu * w * s;
            // H_ij = −μ∬ p/|s| (n·g_i)(n·g_j), n ⊥ s.
            let (nx, ny) = (-sy / s, sx / s);
            let g = [nx, ny, -nx * y + ny * x];
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] -= mu * w / s * g[i] * g[j];
                }
            }
        }
    }
    (qx, qy, mz, d, h)
}

#[test]
fn brute_force_pole_well_outside() {
    for kappa in [1u8, 2] {
        let inp = reference_input(kappa, 1.0, -1.0);
        let fs = law(inp);
        let (qx, qy, mz, d, h) = brute_force(inp, 200, 800);
        let eq = rel(qx, fs.force_x_n())
            .max(rel(qy, fs.force_y_n()))
            .max(rel(mz, fs.moment_z_nm()))
            .max(rel(d, fs.dissipation_n()));
        let eh = tangent_diff(&h, &fs.tangent(), inp.semi_axis_y_m);
        println!("brute force (200×800) vs ray quadrature, κH={kappa}: forces {eq:.1e}, tangent {eh:.1e}");
        assert!(eq < 1e-6 && eh < 1e-6, "{eq} {eh}");
    }
}

#[test]
fn brute_force_pure_spin_pole_at_centre() {
    // ξ = 0: |s| = |ξs| |r| is smooth in polar coordinates about the centre, so the brute
    // force is spectrally accurate here too.
    let (a, b) = axes(1);
    let inp = input(a, b, P0, MU, 0.0, 0.0, -spin());
    let fs = law(inp);
    assert_eq!(fs.pole_location(), PoleLocation::Inside);
    assert!(fs.force_x_n().abs() < 1e-9 * MU * P0);
    assert!(fs.force_y_n().abs() < 1e-9 * MU * P0);
    let (_, _, mz, d, h) = brute_force(inp, 100, 800);
    assert!(
        rel(mz, fs.moment_z_nm()) < 1e-8,
        "{mz} {}",
        fs.moment_z_nm()
    );
    assert!(rel(d, fs.dissipation_n()) < 1e-8);
    // Only the spin-spin entry is smooth for the brute force (the others have 1/|r|). It is
    // zero: M_z = −sgn(ξs) μ∬p|r| dA does not depend on |ξs| (Euler: H·(0, 0, ξs) = 0).
    let scale = MU * P0 * b / spin();
    assert!(h[2][2].abs() < 1e-12 * scale && fs.tangent()[2][2].abs() < 1e-12 * scale);
    // ξs < 0 gives M_z > 0.
    assert!(fs.moment_z_nm() > 0.0);
}

/// Semi-independent check for a pole inside: rays from the pole at uniform physical-plane
/// scaled angle Φ (no ψ map), radial integrals by Gauss–Legendre in t (R = m + h sin t)
/// instead of the closed forms.
fn ray_numeric(inp: FullSlipInput, nphi: usize, nt: usize) -> (f64, f64, f64) {
    let (a, b) = (inp.semi_axis_x_m, inp.semi_axis_y_m);
    let (xs, mu) = (inp.spin_per_m, inp.friction);
    let p0 = 3.0 * inp.load_n / (2.0 * PI * a * b);
    let (px, py) = (-inp.creepage_y / xs / a, inp.creepage_x / xs / b);
    let gl = GaussLegendre::new(nt).unwrap();
    let (mut qx, mut qy, mut mz) = (0.0, 0.0, 0.0);
    for k in 0..nphi {
        let phi = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
        let (s, c) = phi.sin_cos();
        let m = -(px * c + py * s);
        let h = (m * m + 1.0 - px * px - py * py).sqrt();
        let t0 = (-m / h).asin();
        let l = (a * a * c * c + b * b * s * s).sqrt();
        let (dirx, diry) = (xs.signum() * -b * s / l, xs.signum() * a * c / l);
        for (tt, wt) in gl.nodes().iter().zip(gl.weights()) {
            let t = t0 + (0.5 * PI - t0) * 0.5 * (tt + 1.0);
            let w = wt * 0.5 * (0.5 * PI - t0);
            let rr = m + h * t.sin();
            let pw = p0 * h * t.cos() * h * t.cos() * a * b * rr * w * 2.0 * PI / nphi as f64;
            let x = a * (px + rr * c);
            let y = b * (py + rr * s);
            qx -= mu * pw * dirx;
            qy -= mu * pw * diry;
            mz -= mu * pw * (x * diry - y * dirx);
        }
    }
    (qx, qy, mz)
}

#[test]
fn semi_independent_check_pole_inside() {
    let (a, b) = axes(1);
    for inp in [
        input(a, b, P0, MU, XI, -0.29e-3, spin()),
        input(a, b, P0, MU, -0.5e-3, 0.3e-3, -spin()),
        input(a, b, P0, MU, 3.0e-3, -0.1e-3, spin()),
    ] {
        let fs = law(inp);
        assert_eq!(fs.pole_location(), PoleLocation::Inside);
        let (qx, qy, mz) = ray_numeric(inp, 4000, 40);
        let mu_p = MU * P0;
        let e = ((qx - fs.force_x_n()).abs())
            .max((qy - fs.force_y_n()).abs())
            .max((mz - fs.moment_z_nm()).abs() / b)
            / mu_p;
        println!("pole inside: numeric-radial rays vs closed form {e:.1e}");
        assert!(e < 1e-9, "{e}");
    }
}

// ---------------------------------------------------------------------------------------
// Convergence with the number of rays.

fn convergence_table(name: &str, inp: FullSlipInput) -> Vec<(usize, f64, f64)> {
    let reference = FullSlip::with_rule(inp, RayRule::Fixed(2048)).unwrap();
    let auto = law(inp);
    let mut rows = Vec::new();
    print!(
        "{name} ({:?}, automatic {} rays):",
        reference.pole_location(),
        auto.rays_used()
    );
    for n in [8, 16, 24, 32, 48, 64, 96, 128, 192] {
        let f = FullSlip::with_rule(inp, RayRule::Fixed(n)).unwrap();
        let ef = force_diff(&f, &reference);
        let eh = tangent_diff(&f.tangent(), &reference.tangent(), inp.semi_axis_y_m);
        print!(" {n}:{ef:.0e}/{eh:.0e}");
        rows.push((n, ef, eh));
    }
    println!();
    let ef = force_diff(&auto, &reference);
    let eh = tangent_diff(&auto.tangent(), &reference.tangent(), inp.semi_axis_y_m);
    assert!(
        ef < 1e-13 && eh < 1e-12,
        "{name}: automatic rule {ef:.1e} {eh:.1e}"
    );
    rows
}

#[test]
fn convergence_with_number_of_rays() {
    let (a, b) = axes(1);
    let xs = spin();
    let cases = [
        ("pole outside, reference", reference_input(1, 1.0, -1.0)),
        (
            "pole inside, ξy0 = −0.29e-3",
            input(a, b, P0, MU, XI, -0.29e-3, xs),
        ),
        (
            "pole inside, |P| = 0.999",
            input(a, b, P0, MU, 0.0, -0.999 * a * xs, xs),
        ),
        ("pole inside, |P| = 0.999 at 45°", {
            let c = 0.999 / 2f64.sqrt();
            input(a, b, P0, MU, c * b * xs, -c * a * xs, xs)
        }),
        (
            "pole outside, |P| = 1.001",
            input(a, b, P0, MU, 0.0, -1.001 * a * xs, xs),
        ),
        (
            "pole outside, |P| = 1.001 along y",
            input(a, b, P0, MU, 1.001 * b * xs, 0.0, xs),
        ),
        (
            "pole far outside, |P| = 1e4",
            input(a, b, P0, MU, 1e4 * b * xs, 1e4 * a * xs, xs),
        ),
    ];
    for (name, inp) in cases {
        let rows = convergence_table(name, inp);
        // Errors fall by orders of magnitude from 8 to 96 rays and reach roundoff.
        let (_, e8, h8) = rows[0];
        let (_, e96, h96) = rows[6];
        assert!(e96 < 1e-11 && h96 < 1e-11, "{name}: {e96:.1e} {h96:.1e}");
        assert!(e96 < 1e-6 * e8.max(1e-9) || e8 < 1e-9, "{name}");
        assert!(h96 < 1e-6 * h8.max(1e-9) || h8 < 1e-9, "{name}");
    }
    // A flatter ellipse (a/b = 0.02) needs more rays; the automatic rule follows.
    let (a2, b2) = (0.6e-3, 30e-3);
    let n_in = automatic_ray_count(a2, b2, 0.5, 0.0);
    let n_ref = automatic_ray_count(a, b, 0.5, 0.0);
    assert!(n_in > n_ref);
    convergence_table(
        "a/b = 0.02, pole inside",
        input(a2, b2, P0, MU, XI, -0.3 * a2 * xs, xs),
    );
    convergence_table(
        "a/b = 0.02, pole outside",
        input(a2, b2, P0, MU, XI, -XI, xs),
    );
}

#[test]
fn continuity_across_the_patch_edge() {
    // The two quadratures meet at |P| = 1: results are continuous to roundoff.
    let (a, b) = axes(1);
    let xs = spin();
    for th in [0.0f64, 0.4, 1.0, PI / 2.0] {
        let at = |r: f64| {
            let (px, py) = (r * th.cos(), r * th.sin());
            law(input(a, b, P0, MU, py * b * xs, -px * a * xs, xs))
        };
        let inside = at(1.0 - 1e-12);
        let outside = at(1.0 + 1e-12);
        assert_eq!(inside.pole_location(), PoleLocation::Inside);
        assert_eq!(outside.pole_location(), PoleLocation::Outside);
        let e = force_diff(&inside, &outside);
        let eh = tangent_diff(&inside.tangent(), &outside.tangent(), b);
        assert!(e < 1e-12 && eh < 1e-10, "θ = {th}: {e:.1e} {eh:.1e}");
    }
}
