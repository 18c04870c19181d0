//! Small dense LU factorisation of the bay's system M of (9.1)
//! (`docs/model/discrete_support.md` §9.1).

use super::{recip, C};

/// LU factors (row pivoting) of an N × N complex matrix with the pivots stored inverted, so
/// that a solve has no division (`numerics::linalg::Lu` keeps the pivots; the bay solves
/// several right-hand sides per factorisation, `docs/model/discrete_support.md` §9.1).
#[derive(Debug, Clone, Copy)]
pub(super) struct Lu<const N: usize> {
    pub(super) lu: [[C; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// `None` when a pivot is zero, not finite, or below 1e-14 of its column's largest entry.
    pub(super) fn new(a: [[C; N]; N]) -> Option<Self> {
        let mut lu = Lu {
            lu: a,
            perm: core::array::from_fn(|i| i),
        };
        lu.factor().then_some(lu)
    }

    /// Factor the matrix held in `self.lu` in place (no copy of the factors; the bay
    /// rebuilds its factorisation at every frequency); `false` as [`Lu::new`]'s `None`.
    pub(super) fn factor(&mut self) -> bool {
        let a = &mut self.lu;
        let perm = &mut self.perm;
        *perm = core::array::from_fn(|i| i);
        for k in 0..N {
            let mut piv = k;
            let mut best = a[k][k].norm_sqr();
            let mut colmax = best;
            for (i, row) in a.iter().enumerate().skip(k + 1) {
                let v = row[k].norm_sqr();
                colmax = colmax.max(v);
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() || best < 1e-28 * colmax {
                return false;
            }
            if piv != k {
                a.swap(piv, k);
                perm.swap(piv, k);
            }
            let inv = recip(a[k][k]);
            a[k][k] = inv;
            let (top, rest) = a.split_at_mut(k + 1);
            let rk = &top[k];
            for row in rest.iter_mut() {
                let f = row[k] * inv;
                row[k] = f;
                for j in (k + 1)..N {
                    row[j] -= f * rk[j];
                }
            }
        }
        true
    }

    /// x = A⁻¹b from the factors.
    pub(super) fn solve(&self, b: &[C; N]) -> [C; N] {
        let mut x: [C; N] = core::array::from_fn(|i| b[self.perm[i]]);
        for i in 0..N {
            let mut s = x[i];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in (i + 1)..N {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s * self.lu[i][i];
        }
        x
    }
}
