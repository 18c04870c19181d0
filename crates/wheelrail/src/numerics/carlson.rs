//! Carlson symmetric elliptic integrals R_F and R_D (Carlson 1995, Numer. Algorithms 10).
//!
//! Both are computed by Carlson's duplication algorithm (B. C. Carlson, "Numerical
//! computation of real or complex elliptic integrals", Numer. Algorithms 10 (1995)
//! 13–26, algorithms 1 and 4; also DLMF §19.36(i)):
//!
//! - R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z)),
//! - R_D(x, y, z) = (3/2) ∫₀^∞ dt / (√((t+x)(t+y)) (t+z)^{3/2}).
//!
//! The duplication step replaces (x, y, z) by ((x+λ)/4, …) with
//! λ = √x√y + √x√z + √y√z until the arguments agree to the tolerance below, then the
//! truncated Taylor series of the symmetric function is used. The relative error of the
//! truncated series is below 10⁻¹⁶ for the tolerance used here (Carlson 1995, eqs 2.2
//! and 2.23: the error bound is ≈ r with Q chosen as below).
//!
//! Complete elliptic integrals (parameter m = k²): K(m) = R_F(0, 1−m, 1),
//! E(m) = R_F(0, 1−m, 1) − (m/3) R_D(0, 1−m, 1) (DLMF 19.25.1).
//! Used by the Hertz solution (`docs/model/contact.md` §2.6).

use crate::error::{Error, Result};

/// Relative error target r of Carlson's stopping rule.
const TOLERANCE: f64 = 1.0e-16;

/// Hard cap on duplication steps (each step reduces the spread of the arguments by 4;
/// 60 steps cover any spread representable in f64).
const MAX_STEPS: usize = 200;

fn check_nonnegative(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and ≥ 0".to_string(),
        })
    }
}

/// Carlson's symmetric elliptic integral of the first kind,
/// R_F(x, y, z) = ½ ∫₀^∞ [(t+x)(t+y)(t+z)]^{-1/2} dt (dimension: argument^{-1/2}).
///
/// Requires x, y, z ≥ 0 with at most one of them zero. Carlson (1995) algorithm 1.
pub fn rf(x: f64, y: f64, z: f64) -> Result<f64> {
    check_nonnegative("R_F argument x", x)?;
    check_nonnegative("R_F argument y", y)?;
    check_nonnegative("R_F argument z", z)?;
    let zeros = [x, y, z].iter().filter(|v| **v == 0.0).count();
    if zeros > 1 {
        return Err(Error::InvalidParameter {
            name: "R_F arguments",
            value: 0.0,
            allowed: "at most one argument zero".to_string(),
        });
    }
    let a0 = (x + y + z) / 3.0;
    let q =
        (3.0 * TOLERANCE).powf(-1.0 / 6.0) * (a0 - x).abs().max((a0 - y).abs()).max((a0 - z).abs());
    let (mut xm, mut ym, mut zm, mut am) = (x, y, z, a0);
    let mut pow4 = 1.0; // 4^{-m}
    let mut steps = 0;
    while pow4 * q >= am.abs() {
        if steps >= MAX_STEPS {
            return Err(Error::NoConvergence {
                what: "Carlson R_F",
                detail: format!("x = {x}, y = {y}, z = {z}"),
            });
        }
        let (sx, sy, sz) = (xm.sqrt(), ym.sqrt(), zm.sqrt());
        let lambda = sx * sy + sx * sz + sy * sz;
        xm = 0.25 * (xm + lambda);
        ym = 0.25 * (ym + lambda);
        zm = 0.25 * (zm + lambda);
        am = 0.25 * (am + lambda);
        pow4 *= 0.25;
        steps += 1;
    }
    let xx = pow4 * (a0 - x) / am;
    let yy = pow4 * (a0 - y) / am;
    let zz = -xx - yy;
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    Ok((1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / am.sqrt())
}

/// Carlson's symmetric elliptic integral of the second kind,
/// R_D(x, y, z) = (3/2) ∫₀^∞ [(t+x)(t+y)]^{-1/2} (t+z)^{-3/2} dt
/// (dimension: argument^{-3/2}).
///
/// Requires x, y ≥ 0 with at most one of them zero, and z > 0. Carlson (1995) algorithm 4.
pub fn rd(x: f64, y: f64, z: f64) -> Result<f64> {
    check_nonnegative("R_D argument x", x)?;
    check_nonnegative("R_D argument y", y)?;
    check_nonnegative("R_D argument z", z)?;
    if z == 0.0 {
        return Err(Error::InvalidParameter {
            name: "R_D argument z",
            value: z,
            allowed: "> 0".to_string(),
        });
    }
    if x == 0.0 && y == 0.0 {
        return Err(Error::InvalidParameter {
            name: "R_D arguments x, y",
            value: 0.0,
            allowed: "at most one of x, y zero".to_string(),
        });
    }
    let a0 = (x + y + 3.0 * z) / 5.0;
    let q = (0.25 * TOLERANCE).powf(-1.0 / 6.0)
        * (a0 - x).abs().max((a0 - y).abs()).max((a0 - z).abs());
    let (mut xm, mut ym, mut zm, mut am) = (x, y, z, a0);
    let mut pow4 = 1.0;
    let mut sum = 0.0;
    let mut steps = 0;
    while pow4 * q >= am.abs() {
        if steps >= MAX_STEPS {
            return Err(Error::NoConvergence {
                what: "Carlson R_D",
                detail: format!("x = {x}, y = {y}, z = {z}"),
            });
        }
        let (sx, sy, sz) = (xm.sqrt(), ym.sqrt(), zm.sqrt());
        let lambda = sx * sy + sx * sz + sy * sz;
        sum += pow4 / (sz * (zm + lambda));
        xm = 0.25 * (xm + lambda);
        ym = 0.25 * (ym + lambda);
        zm = 0.25 * (zm + lambda);
        am = 0.25 * (am + lambda);
        pow4 *= 0.25;
        steps += 1;
    }
    let xx = pow4 * (a0 - x) / am;
    let yy = pow4 * (a0 - y) / am;
    let zz = -(xx + yy) / 3.0;
    let xy = xx * yy;
    let z2 = zz * zz;
    let e2 = xy - 6.0 * z2;
    let e3 = (3.0 * xy - 8.0 * z2) * zz;
    let e4 = 3.0 * (xy - z2) * z2;
    let e5 = xy * z2 * zz;
    let series = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0
        - 3.0 * e4 / 22.0
        - 9.0 * e2 * e3 / 52.0
        + 3.0 * e5 / 26.0;
    Ok(pow4 * series / (am * am.sqrt()) + 3.0 * sum)
}

/// Complete elliptic integral of the first kind K(m) = R_F(0, 1−m, 1), parameter m = k² < 1
/// (DLMF 19.25.1).
pub fn ellip_k(m: f64) -> Result<f64> {
    if m.is_nan() || m >= 1.0 {
        return Err(Error::InvalidParameter {
            name: "elliptic parameter m",
            value: m,
            allowed: "< 1".to_string(),
        });
    }
    rf(0.0, 1.0 - m, 1.0)
}

/// Complete elliptic integral of the second kind E(m) = R_F(0, 1−m, 1) − (m/3) R_D(0, 1−m, 1),
/// parameter m = k² ≤ 1 (DLMF 19.25.1).
pub fn ellip_e(m: f64) -> Result<f64> {
    if m.is_nan() || m > 1.0 {
        return Err(Error::InvalidParameter {
            name: "elliptic parameter m",
            value: m,
            allowed: "≤ 1".to_string(),
        });
    }
    if m >= 1.0 {
        return Ok(1.0);
    }
    Ok(rf(0.0, 1.0 - m, 1.0)? - m / 3.0 * rd(0.0, 1.0 - m, 1.0)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn closed_forms() {
        assert!(close(rf(0.0, 1.0, 1.0).unwrap(), PI / 2.0, 1e-15));
        assert!(close(rd(0.0, 1.0, 1.0).unwrap(), 3.0 * PI / 4.0, 1e-15));
        for x in [1e-6, 0.3, 1.0, 7.5, 1e5] {
            assert!(close(rf(x, x, x).unwrap(), x.powf(-0.5), 1e-15));
            assert!(close(rd(x, x, x).unwrap(), x.powf(-1.5), 1e-15));
        }
        // R_F(0, y, y) = π/(2√y); R_D(0, y, y) = 3π/(4 y^{3/2}).
        assert!(close(rf(0.0, 4.0, 4.0).unwrap(), PI / 4.0, 1e-15));
        assert!(close(rd(0.0, 4.0, 4.0).unwrap(), 3.0 * PI / 32.0, 1e-15));
    }

    #[test]
    fn homogeneity_and_symmetry() {
        let (x, y, z) = (0.2, 1.7, 3.1);
        let l: f64 = 5.3;
        let f = rf(x, y, z).unwrap();
        assert!(close(rf(l * x, l * y, l * z).unwrap(), f / l.sqrt(), 1e-14));
        assert!(close(rf(z, x, y).unwrap(), f, 1e-15));
        let d = rd(x, y, z).unwrap();
        assert!(close(
            rd(l * x, l * y, l * z).unwrap(),
            d / l.powf(1.5),
            1e-14
        ));
        assert!(close(rd(y, x, z).unwrap(), d, 1e-15));
        // DLMF 19.21.7: R_D(x,y,z) + R_D(y,z,x) + R_D(z,x,y) = 3/√(xyz).
        let s = rd(x, y, z).unwrap() + rd(y, z, x).unwrap() + rd(z, x, y).unwrap();
        assert!(close(s, 3.0 / (x * y * z).sqrt(), 1e-14));
    }

    #[test]
    fn complete_elliptic_integrals() {
        assert!(close(ellip_k(0.5).unwrap(), 1.854_074_677_301_371_9, 1e-15));
        assert!(close(ellip_e(0.5).unwrap(), 1.350_643_881_047_675_5, 1e-15));
        assert!(close(ellip_k(0.0).unwrap(), PI / 2.0, 1e-15));
        assert!(close(ellip_e(0.0).unwrap(), PI / 2.0, 1e-15));
        // Legendre relation at m = 1/2: 2EK − K² = π/2.
        let (k, e) = (ellip_k(0.5).unwrap(), ellip_e(0.5).unwrap());
        assert!(close(2.0 * e * k - k * k, PI / 2.0, 1e-14));
    }

    #[test]
    fn invalid_arguments() {
        assert!(rf(0.0, 0.0, 1.0).is_err());
        assert!(rf(-1.0, 1.0, 1.0).is_err());
        assert!(rd(1.0, 1.0, 0.0).is_err());
        assert!(rd(0.0, 0.0, 1.0).is_err());
        assert!(rd(f64::NAN, 1.0, 1.0).is_err());
        assert!(ellip_k(1.0).is_err());
    }
}
