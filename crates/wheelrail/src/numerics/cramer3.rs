//! An explicit solve of a 3 × 3 complex system by its adjugate (Cramer's rule), with a
//! relative singularity test on the equilibrated matrix (`docs/model/coupling.md` §2.8).
//!
//! $$C u = b \iff u = \operatorname{adj}(C)\, b / \det C$$
//!
//! Cost: 18 complex products for the cofactors, 3 for det C, 9 per right-hand side.

use num_complex::Complex64;

/// The adjugate of a 3 × 3 complex matrix C and 1/det C, ready to solve C u = b for any
/// number of right-hand sides (`docs/model/coupling.md` §2.8).
#[derive(Debug, Clone, Copy)]
pub struct Cramer3 {
    /// adj(C) = the transposed cofactor matrix.
    adj: [[Complex64; 3]; 3],
    /// det C.
    det: Complex64,
    /// 1/det C.
    inv_det: Complex64,
}

impl Cramer3 {
    /// Equilibrated determinant below which [`Cramer3::new`] refuses a matrix as
    /// numerically singular (τ of `coupling.md` §2.8).
    pub const TOLERANCE: f64 = 1e-14;

    /// The adjugate and determinant of `c`. Returns `None` when the matrix is singular or
    /// numerically so: an entry or det C not finite, a zero row or column (det C = 0), or
    /// |det C̃| < [`Cramer3::TOLERANCE`] for the equilibrated C̃ = D_r⁻¹ C D_c⁻¹ (row scales
    /// r_i = max_j |c_ij|, column scales c_j = max_i |c_ij|/r_i; det C̃ =
    /// det C/(Π r_i Π c_j)), a test invariant under any scaling of rows and columns
    /// (`coupling.md` §2.8).
    pub fn new(c: &[[Complex64; 3]; 3]) -> Option<Self> {
        let (adj, det) = adjugate(c);
        regular(c, det).then(|| Cramer3 {
            adj,
            det,
            inv_det: det.inv(),
        })
    }

    /// w·u for the solution u of C u = b, or `None` when C is refused as by
    /// [`Cramer3::new`]: w·(adj(C) b)·(1/det C), the adjugate neither stored nor u formed
    /// (the growth kernel, once per point of the map; `coupling.md` §2.9).
    #[inline]
    pub fn solve_dot(
        c: &[[Complex64; 3]; 3],
        w: &[Complex64; 3],
        b: &[Complex64; 3],
    ) -> Option<Complex64> {
        let (a, det) = adjugate(c);
        if !regular(c, det) {
            return None;
        }
        let t0 = a[0][0] * b[0] + a[0][1] * b[1] + a[0][2] * b[2];
        let t1 = a[1][0] * b[0] + a[1][1] * b[1] + a[1][2] * b[2];
        let t2 = a[2][0] * b[0] + a[2][1] * b[1] + a[2][2] * b[2];
        Some((w[0] * t0 + w[1] * t1 + w[2] * t2) * det.inv())
    }

    /// Solve C u = b: u = adj(C) b / det C.
    pub fn solve(&self, b: &[Complex64; 3]) -> [Complex64; 3] {
        self.adj
            .map(|r| (r[0] * b[0] + r[1] * b[1] + r[2] * b[2]) * self.inv_det)
    }

    /// det C.
    pub fn determinant(&self) -> Complex64 {
        self.det
    }
}

/// adj(C) (the transposed cofactor matrix, C̃_ij = (−1)^{i+j} M_ij written out) and det C.
#[inline(always)]
fn adjugate(c: &[[Complex64; 3]; 3]) -> ([[Complex64; 3]; 3], Complex64) {
    let k00 = c[1][1] * c[2][2] - c[1][2] * c[2][1];
    let k01 = c[1][2] * c[2][0] - c[1][0] * c[2][2];
    let k02 = c[1][0] * c[2][1] - c[1][1] * c[2][0];
    let k10 = c[0][2] * c[2][1] - c[0][1] * c[2][2];
    let k11 = c[0][0] * c[2][2] - c[0][2] * c[2][0];
    let k12 = c[0][1] * c[2][0] - c[0][0] * c[2][1];
    let k20 = c[0][1] * c[1][2] - c[0][2] * c[1][1];
    let k21 = c[0][2] * c[1][0] - c[0][0] * c[1][2];
    let k22 = c[0][0] * c[1][1] - c[0][1] * c[1][0];
    let det = c[0][0] * k00 + c[0][1] * k01 + c[0][2] * k02;
    ([[k00, k10, k20], [k01, k11, k21], [k02, k12, k22]], det)
}

/// The singularity test of [`Cramer3::new`] for C and its determinant (`coupling.md` §2.8).
#[inline(always)]
fn regular(c: &[[Complex64; 3]; 3], det: Complex64) -> bool {
    let d2 = det.norm_sqr();
    // d2 is NaN or infinite for a non-finite entry (or an overflow)
    if d2 == 0.0 || !d2.is_finite() {
        return false;
    }
    // |c_ij|² and the row maxima, written out (`array::map` closures are not always
    // inlined; this runs once per point of the growth map)
    let mut mag = [[0.0; 3]; 3];
    let mut row2 = [0.0; 3];
    for i in 0..3 {
        for j in 0..3 {
            mag[i][j] = c[i][j].norm_sqr();
        }
        row2[i] = mag[i][0].max(mag[i][1]).max(mag[i][2]);
    }
    let rows = row2[0] * row2[1] * row2[2];
    if !rows.is_finite() {
        return false;
    }
    let tol2 = Cramer3::TOLERANCE * Cramer3::TOLERANCE;
    // sufficient test first (every column scale is ≤ 1), the column scales only if needed
    if d2 < tol2 * rows {
        let col2 = [0, 1, 2].map(|j| {
            (mag[0][j] / row2[0])
                .max(mag[1][j] / row2[1])
                .max(mag[2][j] / row2[2])
        });
        if d2 < tol2 * rows * (col2[0] * col2[1] * col2[2]) {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::linalg::{mat_vec, Lu};

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    fn sample() -> [[Complex64; 3]; 3] {
        let mut a = [[c(0.0, 0.0); 3]; 3];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let t = (i * 7 + j * 3) as f64;
                *v = c((t * 0.37).sin(), (t * 0.11).cos() - 0.5);
            }
        }
        a[0][0] = c(0.0, 0.0);
        a
    }

    /// Against the pivoted LU (an independent implementation): u and det to 1e-13.
    #[test]
    fn solves_as_the_lu_does() {
        let a = sample();
        let x0 = [c(1.0, 2.0), c(-0.5, 0.0), c(0.0, 3.0)];
        let b = mat_vec(&a, &x0);
        let cr = Cramer3::new(&a).expect("regular");
        let lu = Lu::new(a).expect("regular");
        let (x, y) = (cr.solve(&b), lu.solve(&b));
        for k in 0..3 {
            assert!((x[k] - x0[k]).norm() < 1e-13, "{} vs {}", x[k], x0[k]);
            assert!((x[k] - y[k]).norm() < 1e-13);
        }
        // w·u without u, against the dot of the LU's solution
        let w = [c(0.3, -1.0), c(2.0, 0.5), c(-1.5, 0.25)];
        let dot: Complex64 = (0..3).map(|k| w[k] * y[k]).sum();
        let d = Cramer3::solve_dot(&a, &w, &b).expect("regular");
        assert!((d - dot).norm() < 1e-13 * dot.norm(), "{d} vs {dot}");
        let (d1, d2) = (cr.determinant(), lu.determinant());
        assert!((d1 - d2).norm() < 1e-13 * d2.norm(), "{d1} vs {d2}");
    }

    /// The test is invariant under scaling rows and columns by wildly different factors
    /// (equations and unknowns in different units); the solution scales accordingly.
    #[test]
    fn scaling_invariant() {
        let a = sample();
        let (dr, dc) = ([1e-9, 1.0, 1e7], [1e5, 1e-6, 3.0]);
        let mut s = a;
        for i in 0..3 {
            for j in 0..3 {
                s[i][j] = a[i][j] * (dr[i] * dc[j]);
            }
        }
        let b = [c(1.0, 0.0), c(0.0, 1.0), c(2.0, -1.0)];
        let bs = [0, 1, 2].map(|i| b[i] * dr[i]);
        let u = Cramer3::new(&a).expect("regular").solve(&b);
        let us = Cramer3::new(&s).expect("scaled, regular").solve(&bs);
        for j in 0..3 {
            assert!((us[j] * dc[j] - u[j]).norm() < 1e-13 * u[j].norm());
        }
    }

    /// Singular and nearly singular matrices are refused, at any scale; a matrix just
    /// above the tolerance is accepted.
    #[test]
    fn refuses_singular() {
        let a = sample();
        // third row = row 0 + 2 row 1 (+ a relative perturbation ε)
        for (eps, ok) in [(0.0, false), (1e-17, false), (1e-15, false), (1e-10, true)] {
            let mut m = a;
            for j in 0..3 {
                m[2][j] = a[0][j] + a[1][j] * 2.0 + c(eps, 0.0) * (j as f64 + 1.0);
            }
            for scale in [1e-30, 1.0, 1e30] {
                let ms = m.map(|r| r.map(|v| v * scale));
                assert_eq!(Cramer3::new(&ms).is_some(), ok, "ε = {eps}, scale {scale}");
                let (w, b) = ([c(1.0, 0.0); 3], [c(0.0, 1.0); 3]);
                assert_eq!(Cramer3::solve_dot(&ms, &w, &b).is_some(), ok, "solve_dot");
            }
        }
        let mut z = a;
        z[1] = [c(0.0, 0.0); 3];
        assert!(Cramer3::new(&z).is_none(), "zero row");
        let mut n = a;
        n[2][1] = c(f64::NAN, 0.0);
        assert!(Cramer3::new(&n).is_none(), "NaN");
        let mut col = a;
        for row in col.iter_mut() {
            row[2] = c(0.0, 0.0);
        }
        assert!(Cramer3::new(&col).is_none(), "zero column");
    }
}
