//! Small dense complex linear algebra: LU factorisation with partial pivoting for fixed
//! sizes, solved in place on the stack — the determinant of the full 8×8 and 9×9
//! closed-loop systems in the stability count (`stability.md` §1), the Schur complement
//! of the wheel loops (`wheel.md` §5) and the 6×6 loaded bay of the discrete supports
//! (`discrete_support.md` §9.1); the fixed-wheel loops themselves are condensed
//! to 3×3 and solved by `numerics::cramer3` (`coupling.md` §2.7, §2.8).
//!
//! $$P A = L U,\qquad A x = b \iff L U x = P b$$
//!
//! Cost: N³/3 complex multiply–adds for the factorisation and N² per right-hand side.

use num_complex::Complex64;

/// LU factors of an N×N complex matrix (row pivoting), stored in place, with the
/// reciprocal of each pivot kept beside it so that a solve multiplies instead of dividing.
///
/// The one LU of the crate: the stability count's determinants (`stability.md` §1), the
/// Schur complement of the wheel loops (`wheel.md` §5) and the loaded bay of the discrete
/// supports, which refactors one matrix per frequency in place ([`Lu::matrix_mut`],
/// [`Lu::refactor`]) and solves several right-hand sides per factorisation
/// (`discrete_support.md` §9.1, (9.1)).
#[derive(Debug, Clone, Copy)]
pub struct Lu<const N: usize> {
    lu: [[Complex64; N]; N],
    /// 1/u_kk, the value the elimination's multipliers use.
    inv_pivot: [Complex64; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Relative pivot below which [`Lu::new`] refuses a matrix as numerically singular.
    pub const PIVOT_TOLERANCE: f64 = 1e-14;

    /// Factorise `a` with partial pivoting. Returns `None` when the matrix is singular or
    /// numerically so: a zero row or column, a non-finite entry, or a pivot below
    /// [`Lu::PIVOT_TOLERANCE`] on the scale of the equilibrated matrix
    /// Ã = D_r⁻¹ A D_c⁻¹ (row scales r_i = max_j |a_ij|, then column scales
    /// c_j = max_i |a_ij|/r_i, so every entry of Ã is ≤ 1 and every column has a 1).
    ///
    /// With the pivoting order of A, the pivots of Ã are exactly u_kk/(r_{p(k)} c_k)
    /// (D_r⁻¹ P A D_c⁻¹ = (D_r⁻¹ L D_r)(D_r⁻¹ U D_c⁻¹)), so the test is invariant under any
    /// scaling of rows (equations in different units) and columns (unknowns in different
    /// units), while the arithmetic of the factorisation is that of A itself.
    pub fn new(a: [[Complex64; N]; N]) -> Option<Self> {
        let mut lu = Self::identity();
        lu.lu = a;
        lu.refactor().then_some(lu)
    }

    /// The factors of the identity (a placeholder to be refilled through
    /// [`Lu::matrix_mut`] and [`Lu::refactor`]).
    pub fn identity() -> Self {
        let zero = Complex64::new(0.0, 0.0);
        let one = Complex64::new(1.0, 0.0);
        Lu {
            lu: core::array::from_fn(|i| core::array::from_fn(|j| if i == j { one } else { zero })),
            inv_pivot: [one; N],
            perm: core::array::from_fn(|i| i),
        }
    }

    /// The storage of the factors, to be overwritten with the next matrix to factorise by
    /// [`Lu::refactor`] (no copy of an N×N matrix per factorisation). Until then the
    /// factors are not valid.
    pub fn matrix_mut(&mut self) -> &mut [[Complex64; N]; N] {
        &mut self.lu
    }

    /// Factorise in place the matrix held in the storage ([`Lu::matrix_mut`]), with the
    /// test of [`Lu::new`]; `false` where [`Lu::new`] gives `None` (the factors are then
    /// not valid).
    pub fn refactor(&mut self) -> bool {
        let a = &mut self.lu;
        // Squared scales, for the singularity test only (|a_ij|² computed once; a NaN or
        // an infinity anywhere makes the total non-finite).
        let mut mag = [[0.0f64; N]; N];
        let mut row2 = [0.0f64; N];
        let mut total = 0.0f64;
        for ((mrow, arow), r) in mag.iter_mut().zip(a.iter()).zip(row2.iter_mut()) {
            for (m, v) in mrow.iter_mut().zip(arow.iter()) {
                *m = v.norm_sqr();
                total += *m;
                if *m > *r {
                    *r = *m;
                }
            }
        }
        if !total.is_finite() || row2.contains(&0.0) {
            return false;
        }
        // Column scales c_j² = max_i |a_ij|²/r_i² ≤ 1, needed only when a pivot fails the
        // cheaper sufficient test |u_kk|² ≥ tol²·r_p² (which implies the exact one).
        let col_scales = || {
            let mut col2 = [0.0f64; N];
            for (mrow, r) in mag.iter().zip(row2.iter()) {
                let inv = 1.0 / r;
                for (c, m) in col2.iter_mut().zip(mrow.iter()) {
                    let v = m * inv;
                    if v > *c {
                        *c = v;
                    }
                }
            }
            col2
        };
        let mut col2: Option<[f64; N]> = None;
        let tol2 = Self::PIVOT_TOLERANCE * Self::PIVOT_TOLERANCE;
        let perm = &mut self.perm;
        *perm = core::array::from_fn(|i| i);
        for k in 0..N {
            let mut piv = k;
            let mut best = a[k][k].norm_sqr();
            for (i, row) in a.iter().enumerate().skip(k + 1) {
                let v = row[k].norm_sqr();
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return false;
            }
            let r2 = row2[perm[piv]];
            if best < tol2 * r2 && best < tol2 * r2 * col2.get_or_insert_with(col_scales)[k] {
                return false;
            }
            if piv != k {
                a.swap(piv, k);
                perm.swap(piv, k);
            }
            let inv = a[k][k].inv();
            self.inv_pivot[k] = inv;
            let (top, rest) = a.split_at_mut(k + 1);
            let rk = &top[k];
            for row in rest.iter_mut() {
                let f = row[k] * inv;
                row[k] = f;
                if f != Complex64::new(0.0, 0.0) {
                    for (x, &y) in row[k + 1..].iter_mut().zip(&rk[k + 1..]) {
                        *x -= f * y;
                    }
                }
            }
        }
        true
    }

    /// Solve A x = b (the back substitution multiplies by the stored reciprocal pivots).
    pub fn solve(&self, b: &[Complex64; N]) -> [Complex64; N] {
        let mut x: [Complex64; N] = core::array::from_fn(|i| b[self.perm[i]]);
        // (Slices in place of index ranges: the same operations in the same order.)
        for i in 0..N {
            let mut s = x[i];
            for (l, xj) in self.lu[i][..i].iter().zip(&x[..i]) {
                s -= l * xj;
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for (u, xj) in self.lu[i][i + 1..].iter().zip(&x[i + 1..]) {
                s -= u * xj;
            }
            x[i] = s * self.inv_pivot[i];
        }
        x
    }

    /// The determinant det A (product of the pivots times the permutation sign).
    pub fn determinant(&self) -> Complex64 {
        let mut d = Complex64::new(1.0, 0.0);
        for i in 0..N {
            d *= self.lu[i][i];
        }
        // parity of the permutation
        let mut seen = [false; N];
        let mut sign = 1.0;
        for i in 0..N {
            if seen[i] {
                continue;
            }
            let mut j = i;
            let mut len = 0;
            while !seen[j] {
                seen[j] = true;
                j = self.perm[j];
                len += 1;
            }
            if len % 2 == 0 {
                sign = -sign;
            }
        }
        d * sign
    }
}

/// y = A x for an N×N complex matrix.
pub fn mat_vec<const N: usize>(a: &[[Complex64; N]; N], x: &[Complex64; N]) -> [Complex64; N] {
    let mut y = [Complex64::new(0.0, 0.0); N];
    for (yi, row) in y.iter_mut().zip(a.iter()) {
        *yi = row.iter().zip(x.iter()).map(|(aij, xj)| aij * xj).sum();
    }
    y
}

/// Schur complement of a matrix whose trailing (N−K)×(N−K) block is the identity:
/// for A = [[A11, A12], [A21, I]], returns A11 − A12·A21 (K×K). Then A x = [b1, 0] is
/// solved by (A11 − A12 A21) x1 = b1, x2 = −A21 x1, and det A = det(A11 − A12 A21).
/// The closed loops have this form: their last rows are the explicit contact law Q′ = …
/// (`docs/model/coupling.md` §2.4).
pub fn schur_identity_tail<const N: usize, const K: usize>(
    a: &[[Complex64; N]; N],
) -> [[Complex64; K]; K] {
    debug_assert!(K < N);
    let zero = Complex64::new(0.0, 0.0);
    let mut r = [[zero; K]; K];
    for i in 0..K {
        r[i].copy_from_slice(&a[i][..K]);
    }
    // Tail columns that are zero in the leading rows contribute nothing (in the closed
    // loops only Q′y loads the rail); skip them.
    for m in K..N {
        if (0..K).all(|i| a[i][m] == zero) {
            continue;
        }
        for i in 0..K {
            let f = a[i][m];
            if f == zero {
                continue;
            }
            for j in 0..K {
                r[i][j] -= f * a[m][j];
            }
        }
    }
    r
}

/// Solve A x = b for A of the [`schur_identity_tail`] form and each of M right-hand sides b
/// with zero tail, by one factorisation of the K×K Schur complement, on the stack.
/// Returns `None` if that complement is singular ([`Lu::new`]).
pub fn solve_identity_tail<const N: usize, const K: usize, const M: usize>(
    a: &[[Complex64; N]; N],
    rhs: &[[Complex64; K]; M],
) -> Option<[[Complex64; N]; M]> {
    let lu = Lu::new(schur_identity_tail::<N, K>(a))?;
    let mut out = [[Complex64::new(0.0, 0.0); N]; M];
    for (x, b) in out.iter_mut().zip(rhs.iter()) {
        let x1 = lu.solve(b);
        x[..K].copy_from_slice(&x1);
        for m in K..N {
            let mut v = Complex64::new(0.0, 0.0);
            for j in 0..K {
                v -= a[m][j] * x1[j];
            }
            x[m] = v;
        }
    }
    Some(out)
}

/// The N×N matrix `a` embedded in a B×B zero matrix with a gap of B − N rows and columns
/// inserted before index `at`: entry (i, j) goes to (g(i), g(j)), g(k) = k for k < `at`,
/// k + B − N otherwise. (The closed loops with a wheel insert its three unknowns before the
/// contact law's.)
pub fn embed_with_gap<const N: usize, const B: usize>(
    a: &[[Complex64; N]; N],
    at: usize,
) -> [[Complex64; B]; B] {
    debug_assert!(B >= N && at <= N);
    let g = |k: usize| if k < at { k } else { k + B - N };
    let mut out = [[Complex64::new(0.0, 0.0); B]; B];
    for (i, row) in a.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[g(i)][g(j)] = *v;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn solves_and_reconstructs() {
        // A deterministic, non-symmetric, complex 5x5 matrix needing pivoting.
        let mut a = [[c(0.0, 0.0); 5]; 5];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let t = (i * 7 + j * 3) as f64;
                *v = c((t * 0.37).sin(), (t * 0.11).cos() - 0.5);
            }
        }
        a[0][0] = c(0.0, 0.0);
        let x0 = [
            c(1.0, 2.0),
            c(-0.5, 0.0),
            c(0.0, 3.0),
            c(4.0, -1.0),
            c(0.25, 0.25),
        ];
        let b = mat_vec(&a, &x0);
        let lu = Lu::new(a).expect("regular");
        let x = lu.solve(&b);
        for (u, v) in x.iter().zip(x0.iter()) {
            assert!((u - v).norm() < 1e-12, "{u} vs {v}");
        }
    }

    #[test]
    fn determinant_of_permuted_diagonal() {
        let a = [
            [c(0.0, 0.0), c(2.0, 0.0), c(0.0, 0.0)],
            [c(3.0, 0.0), c(0.0, 0.0), c(0.0, 0.0)],
            [c(0.0, 0.0), c(0.0, 0.0), c(0.0, 5.0)],
        ];
        let d = Lu::new(a).expect("regular").determinant();
        assert!((d - c(0.0, -30.0)).norm() < 1e-12, "{d}");
    }

    #[test]
    fn identity_tail_solve_matches_full_lu() {
        let mut a = [[c(0.0, 0.0); 6]; 6];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let t = (i * 5 + j * 2) as f64;
                *v = c(
                    (t * 0.41).sin() + if i == j { 2.0 } else { 0.0 },
                    (t * 0.13).cos(),
                );
            }
        }
        for i in 4..6 {
            for j in 4..6 {
                a[i][j] = c(if i == j { 1.0 } else { 0.0 }, 0.0);
            }
        }
        let b = [c(1.0, -1.0), c(0.5, 2.0), c(-3.0, 0.0), c(0.0, 1.0)];
        let mut bf = [c(0.0, 0.0); 6];
        bf[..4].copy_from_slice(&b);
        let full = Lu::new(a).expect("regular").solve(&bf);
        let red = solve_identity_tail::<6, 4, 1>(&a, &[b]).expect("regular");
        for k in 0..6 {
            assert!((full[k] - red[0][k]).norm() < 1e-12);
        }
        let d_full = Lu::new(a).expect("regular").determinant();
        let d_red = Lu::new(schur_identity_tail::<6, 4>(&a))
            .expect("regular")
            .determinant();
        assert!((d_full - d_red).norm() < 1e-12 * d_full.norm());
    }

    /// The in-place refactorisation of a reused `Lu` equals a fresh one bit for bit, and its
    /// reciprocal-pivot solve reproduces a known solution (the discrete bay's use).
    #[test]
    fn refactor_in_place_equals_new() {
        let mk = |s: f64| {
            let mut a = [[c(0.0, 0.0); 6]; 6];
            for (i, row) in a.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    let t = (i * i * 5 + j * 3 + i * j) as f64 + s;
                    *v = c((t * 0.29).sin(), (t * 0.17).cos() - 0.3);
                    if i == j {
                        *v += c(0.5, 0.0);
                    }
                }
            }
            a
        };
        let x0 = [
            c(1.0, -2.0),
            c(0.5, 0.0),
            c(0.0, 3.0),
            c(-4.0, 1.0),
            c(0.25, 0.5),
            c(2.0, 2.0),
        ];
        let mut reused = Lu::new(mk(0.0)).expect("regular");
        for s in [1.0, 2.5] {
            let a = mk(s);
            *reused.matrix_mut() = a;
            assert!(reused.refactor());
            let fresh = Lu::new(a).expect("regular");
            let b = mat_vec(&a, &x0);
            let (xr, xf) = (reused.solve(&b), fresh.solve(&b));
            for ((u, v), w) in xr.iter().zip(xf.iter()).zip(x0.iter()) {
                assert_eq!(
                    (u.re.to_bits(), u.im.to_bits()),
                    (v.re.to_bits(), v.im.to_bits())
                );
                assert!((u - w).norm() < 1e-12, "{u} vs {w}");
            }
            let (dr, df) = (reused.determinant(), fresh.determinant());
            assert_eq!(
                (dr.re.to_bits(), dr.im.to_bits()),
                (df.re.to_bits(), df.im.to_bits())
            );
        }
        // A singular matrix written into the storage is refused.
        *reused.matrix_mut() = [[c(1.0, 0.0); 6]; 6];
        assert!(!reused.refactor());
    }

    #[test]
    fn singular_is_refused() {
        let a = [[c(1.0, 0.0), c(2.0, 0.0)], [c(2.0, 0.0), c(4.0, 0.0)]];
        assert!(Lu::new(a).is_none());
    }

    /// Issue 10: the relative pivot test must fire for a nearly singular matrix (the old
    /// test compared the pivot with itself and never fired), whatever the units.
    #[test]
    fn nearly_singular_is_refused_at_any_scale() {
        for (sr, sc) in [(1.0, 1.0), (1e-9, 1e9), (1e12, 1e-3)] {
            let near = [
                [c(sr * sc, 0.0), c(sr * 2.0, 0.0)],
                [c(2.0 * sc, 0.0), c(4.0 * (1.0 + 1e-15), 0.0)],
            ];
            assert!(Lu::new(near).is_none(), "scales ({sr}, {sc})");
            // 1e-10 away from singular: condition ≈ 1e11, accepted and solved.
            let ok = [
                [c(sr * sc, 0.0), c(sr * 2.0, 0.0)],
                [c(2.0 * sc, 0.0), c(4.0 * (1.0 + 1e-10), 0.0)],
            ];
            assert!(Lu::new(ok).is_some(), "scales ({sr}, {sc})");
        }
    }

    /// A badly scaled but perfectly conditioned system (rows in N and in m, say) is solved.
    #[test]
    fn badly_scaled_regular_system_is_accepted() {
        let a = [
            [c(1e-20, 0.0), c(0.0, 0.0), c(3e-21, 0.0)],
            [c(0.0, 0.0), c(1e18, 1e17), c(0.0, 0.0)],
            [c(2e-3, 0.0), c(0.0, 0.0), c(1e-3, 0.0)],
        ];
        let x0 = [c(1.0, 0.5), c(-2.0, 0.0), c(0.25, -1.0)];
        let b = mat_vec(&a, &x0);
        let x = Lu::new(a).expect("regular").solve(&b);
        for (u, v) in x.iter().zip(x0.iter()) {
            assert!((u - v).norm() < 1e-12, "{u} vs {v}");
        }
    }

    #[test]
    fn zero_row_and_non_finite_are_refused() {
        let z = [[c(1.0, 0.0), c(2.0, 0.0)], [c(0.0, 0.0), c(0.0, 0.0)]];
        assert!(Lu::new(z).is_none());
        let n = [[c(f64::NAN, 0.0), c(2.0, 0.0)], [c(1.0, 0.0), c(1.0, 0.0)]];
        assert!(Lu::new(n).is_none());
    }
}
