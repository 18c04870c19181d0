//! Machinery: Z(λ) evaluation, and the six-lane arithmetic that computes the adjugates of all roots at once with the bits of the scalar path (`docs/model/track.md` §7).

#![allow(clippy::needless_range_loop)]

use std::ops::{Add, Mul, Neg, Sub};

use super::*;

/// Z(λ) and dZ/dλ from the quadratic entries. An exactly zero λ² coefficient (every
/// off-diagonal entry and the rotational diagonal) is skipped, which leaves the values
/// bit-for-bit unchanged.
#[inline]
pub(super) fn eval_z(p: &[[[C; 3]; 4]; 4], l: C) -> (Mat4, Mat4) {
    let mut z = [[ZERO; 4]; 4];
    let mut dz = [[ZERO; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            let q = &p[i][j];
            if q[2] == ZERO {
                z[i][j] = q[0] + l * q[1];
                dz[i][j] = q[1];
            } else {
                z[i][j] = q[0] + l * (q[1] + l * q[2]);
                dz[i][j] = q[1] + 2.0 * l * q[2];
            }
        }
    }
    (z, dz)
}

pub(super) fn trace_product(a: &Mat4, b: &Mat4) -> C {
    trace_product_gen(a, b, ZERO)
}

/// tr(a·b), summed in the order (0,0), (0,1), …, (3,3) from `zero` (see [`det_adjugate_gen`]).
#[inline(always)]
pub(super) fn trace_product_gen<T>(a: &[[T; 4]; 4], b: &[[T; 4]; 4], zero: T) -> T
where
    T: Copy + Add<Output = T> + Mul<Output = T>,
{
    let mut s = zero;
    for i in 0..4 {
        for j in 0..4 {
            s = s + a[i][j] * b[j][i];
        }
    }
    s
}

/// Six complex numbers in split form, one lane per dispersion root. The per-root matrix
/// work of `docs/model/track.md` §3.4 step 3 (Z(λ_n), its adjugate, det and
/// tr(adj·dZ/dλ)) is done for the six roots at once: every lane performs exactly the
/// IEEE operations of the scalar [`Complex64`] code, in the same order (so the same
/// bits), in a layout the compiler vectorises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Lanes {
    pub(super) re: [f64; 6],
    pub(super) im: [f64; 6],
}

impl Lanes {
    #[inline(always)]
    pub(super) fn splat(c: C) -> Self {
        Lanes {
            re: [c.re; 6],
            im: [c.im; 6],
        }
    }

    #[inline(always)]
    pub(super) fn from_slice(v: &[C; 6]) -> Self {
        Lanes {
            re: v.map(|c| c.re),
            im: v.map(|c| c.im),
        }
    }

    #[inline(always)]
    pub(super) fn lane(&self, n: usize) -> C {
        C::new(self.re[n], self.im[n])
    }

    /// 2·self (exact, as `2.0 * z` for a [`Complex64`]).
    #[inline(always)]
    pub(super) fn twice(self) -> Self {
        Lanes {
            re: self.re.map(|x| 2.0 * x),
            im: self.im.map(|x| 2.0 * x),
        }
    }
}

impl Add for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn add(self, o: Lanes) -> Lanes {
        let mut r = self;
        for k in 0..6 {
            r.re[k] = self.re[k] + o.re[k];
            r.im[k] = self.im[k] + o.im[k];
        }
        r
    }
}

impl Sub for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn sub(self, o: Lanes) -> Lanes {
        let mut r = self;
        for k in 0..6 {
            r.re[k] = self.re[k] - o.re[k];
            r.im[k] = self.im[k] - o.im[k];
        }
        r
    }
}

impl Mul for Lanes {
    type Output = Lanes;
    /// As `Complex64 * Complex64`: (a.re b.re − a.im b.im, a.re b.im + a.im b.re).
    #[inline(always)]
    fn mul(self, o: Lanes) -> Lanes {
        let mut r = self;
        for k in 0..6 {
            r.re[k] = self.re[k] * o.re[k] - self.im[k] * o.im[k];
            r.im[k] = self.re[k] * o.im[k] + self.im[k] * o.re[k];
        }
        r
    }
}

impl Neg for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn neg(self) -> Lanes {
        Lanes {
            re: self.re.map(|x| -x),
            im: self.im.map(|x| -x),
        }
    }
}

pub(super) type LMat4 = [[Lanes; 4]; 4];

/// [`eval_z`] at six λ at once (same operations per lane).
#[inline(always)]
pub(super) fn eval_z_lanes(p: &[[[C; 3]; 4]; 4], l: Lanes) -> (LMat4, LMat4) {
    let zero = Lanes::splat(ZERO);
    let mut z = [[zero; 4]; 4];
    let mut dz = [[zero; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            (z[i][j], dz[i][j]) = entry_lanes(&p[i][j], l);
        }
    }
    (z, dz)
}

/// One entry of [`eval_z_lanes`]: (Z_ij, dZ_ij/dλ) at six λ.
#[inline(always)]
fn entry_lanes(q: &[C; 3], l: Lanes) -> (Lanes, Lanes) {
    let (q0, q1) = (Lanes::splat(q[0]), Lanes::splat(q[1]));
    if q[2] == ZERO {
        (q0 + l * q1, q1)
    } else {
        let q2 = Lanes::splat(q[2]);
        (q0 + l * (q1 + l * q2), q1 + l.twice() * q2)
    }
}

/// Z of [`eval_z_lanes`] for a symmetric Z (the HWF's, `docs/model/track.md` §3.2): the
/// upper triangle, mirrored (inlined, the lower entries are not computed; the free rail of
/// `docs/model/discrete_support.md` §9.1 step 1). dZ/dλ is left to [`dz_entry_lanes`], which
/// the caller evaluates where it uses an entry (no second matrix to fill and copy).
#[inline(always)]
pub(super) fn eval_z_lanes_sym(p: &[[[C; 3]; 4]; 4], l: Lanes) -> LMat4 {
    // Written out (no zero-filled matrix overwritten entry by entry).
    let e = |i: usize, j: usize| z_entry_lanes(&p[i][j], l);
    let (z00, z01, z02, z03) = (e(0, 0), e(0, 1), e(0, 2), e(0, 3));
    let (z11, z12, z13) = (e(1, 1), e(1, 2), e(1, 3));
    let (z22, z23, z33) = (e(2, 2), e(2, 3), e(3, 3));
    [
        [z00, z01, z02, z03],
        [z01, z11, z12, z13],
        [z02, z12, z22, z23],
        [z03, z13, z23, z33],
    ]
}

/// Z_ij of [`entry_lanes`] alone (the same operations).
#[inline(always)]
fn z_entry_lanes(q: &[C; 3], l: Lanes) -> Lanes {
    let (q0, q1) = (Lanes::splat(q[0]), Lanes::splat(q[1]));
    if q[2] == ZERO {
        q0 + l * q1
    } else {
        q0 + l * (q1 + l * Lanes::splat(q[2]))
    }
}

/// dZ_ij/dλ of [`entry_lanes`] alone (the same operations).
#[inline(always)]
pub(super) fn dz_entry_lanes(q: &[C; 3], l: Lanes) -> Lanes {
    let q1 = Lanes::splat(q[1]);
    if q[2] == ZERO {
        q1
    } else {
        q1 + l.twice() * Lanes::splat(q[2])
    }
}

/// The adjugate of Z at one root, for the visitor of [`visit_waves`]: a lane of the
/// batched evaluation, or a matrix re-evaluated after a Newton polish.
#[derive(Clone, Copy)]
pub(super) enum Adjugate<'a> {
    Lane(&'a LMat4, usize),
    Full(&'a Mat4),
}

impl Adjugate<'_> {
    #[inline(always)]
    pub(super) fn get(&self, i: usize, j: usize) -> C {
        match self {
            Adjugate::Lane(m, n) => m[i][j].lane(*n),
            Adjugate::Full(m) => m[i][j],
        }
    }
}
