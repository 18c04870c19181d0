//! Machinery: det Z(λ) as a polynomial in λ = k² from the quadratic entries, and the 4×4 determinant and adjugate (`docs/model/track.md` §3.4).

#![allow(clippy::needless_range_loop)]

use num_complex::Complex64;
use std::ops::{Add, Mul, Neg, Sub};

use super::*;

/// Determinant and adjugate of a 4×4 complex matrix via the 2×2 minors of rows (0, 1) and
/// (2, 3) (Laplace expansion); adj·m = det·I.
pub fn det_adjugate(m: &Mat4) -> (Complex64, Mat4) {
    det_adjugate_gen(m)
}

/// [`det_adjugate`] for any complex-like type: the scalar [`Complex64`] and the six-lane
/// [`Lanes`] run the same expression tree, hence give the same bits in every lane.
#[inline(always)]
pub(super) fn det_adjugate_gen<T>(m: &[[T; 4]; 4]) -> (T, [[T; 4]; 4])
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T> + Neg<Output = T>,
{
    let s0 = m[0][0] * m[1][1] - m[1][0] * m[0][1];
    let s1 = m[0][0] * m[1][2] - m[1][0] * m[0][2];
    let s2 = m[0][0] * m[1][3] - m[1][0] * m[0][3];
    let s3 = m[0][1] * m[1][2] - m[1][1] * m[0][2];
    let s4 = m[0][1] * m[1][3] - m[1][1] * m[0][3];
    let s5 = m[0][2] * m[1][3] - m[1][2] * m[0][3];
    let c5 = m[2][2] * m[3][3] - m[3][2] * m[2][3];
    let c4 = m[2][1] * m[3][3] - m[3][1] * m[2][3];
    let c3 = m[2][1] * m[3][2] - m[3][1] * m[2][2];
    let c2 = m[2][0] * m[3][3] - m[3][0] * m[2][3];
    let c1 = m[2][0] * m[3][2] - m[3][0] * m[2][2];
    let c0 = m[2][0] * m[3][1] - m[3][0] * m[2][1];
    let det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
    let adj = [
        [
            m[1][1] * c5 - m[1][2] * c4 + m[1][3] * c3,
            -m[0][1] * c5 + m[0][2] * c4 - m[0][3] * c3,
            m[3][1] * s5 - m[3][2] * s4 + m[3][3] * s3,
            -m[2][1] * s5 + m[2][2] * s4 - m[2][3] * s3,
        ],
        [
            -m[1][0] * c5 + m[1][2] * c2 - m[1][3] * c1,
            m[0][0] * c5 - m[0][2] * c2 + m[0][3] * c1,
            -m[3][0] * s5 + m[3][2] * s2 - m[3][3] * s1,
            m[2][0] * s5 - m[2][2] * s2 + m[2][3] * s1,
        ],
        [
            m[1][0] * c4 - m[1][1] * c2 + m[1][3] * c0,
            -m[0][0] * c4 + m[0][1] * c2 - m[0][3] * c0,
            m[3][0] * s4 - m[3][1] * s2 + m[3][3] * s0,
            -m[2][0] * s4 + m[2][1] * s2 - m[2][3] * s0,
        ],
        [
            -m[1][0] * c3 + m[1][1] * c1 - m[1][2] * c0,
            m[0][0] * c3 - m[0][1] * c1 + m[0][2] * c0,
            -m[3][0] * s3 + m[3][1] * s1 - m[3][2] * s0,
            m[2][0] * s3 - m[2][1] * s1 + m[2][2] * s0,
        ],
    ];
    (det, adj)
}

/// The adjugate of a symmetric Z (Z_ij = Z_ji) from the upper triangle of
/// [`det_adjugate_gen`]'s, mirrored (the adjugate of a symmetric matrix is symmetric;
/// [`det_adjugate_gen`] forms both cofactors, which then differ by rounding). Inlined, the
/// six lower cofactors and the determinant are not computed. For the discretely supported
/// track's free rail (`docs/model/discrete_support.md` §9.1 step 1).
#[inline(always)]
pub(super) fn sym_adjugate_gen<T>(m: &[[T; 4]; 4]) -> [[T; 4]; 4]
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T> + Neg<Output = T>,
{
    let (_, a) = det_adjugate_gen(m);
    [
        [a[0][0], a[0][1], a[0][2], a[0][3]],
        [a[0][1], a[1][1], a[1][2], a[1][3]],
        [a[0][2], a[1][2], a[2][2], a[2][3]],
        [a[0][3], a[1][3], a[2][3], a[3][3]],
    ]
}

// ---- polynomial matrix determinant (entries of degree ≤ 2 in λ) -------------------------

/// Product of two quadratics. Only the (0, 0) and (2, 2) entries of Z carry a λ² term
/// (k⁴ Z4 is diagonal with zeros at the rotations), so the λ² coefficients are mostly
/// exact zeros; their products are skipped. Dropping an exact-zero term leaves every sum
/// bit-for-bit unchanged (up to the sign of an all-zero result).
pub(super) fn pmul2(a: &[C; 3], b: &[C; 3]) -> [C; 5] {
    let mut r = [
        a[0] * b[0],
        a[0] * b[1] + a[1] * b[0],
        a[1] * b[1],
        ZERO,
        ZERO,
    ];
    match (a[2] == ZERO, b[2] == ZERO) {
        (true, true) => {}
        (true, false) => {
            r[2] = a[0] * b[2] + a[1] * b[1];
            r[3] = a[1] * b[2];
        }
        (false, true) => {
            r[2] = a[1] * b[1] + a[2] * b[0];
            r[3] = a[2] * b[1];
        }
        (false, false) => {
            r[2] = a[0] * b[2] + a[1] * b[1] + a[2] * b[0];
            r[3] = a[1] * b[2] + a[2] * b[1];
            r[4] = a[2] * b[2];
        }
    }
    r
}

pub(super) fn minor2(a: &[C; 3], d: &[C; 3], b: &[C; 3], c: &[C; 3]) -> [C; 5] {
    let x = pmul2(a, d);
    let y = pmul2(b, c);
    [
        x[0] - y[0],
        x[1] - y[1],
        x[2] - y[2],
        x[3] - y[3],
        x[4] - y[4],
    ]
}

pub(super) fn pmul4_acc(acc: &mut [C; 9], a: &[C; 5], b: &[C; 5], sign: f64) {
    // Exact-zero coefficients (the top ones, see `pmul2`) are skipped on both sides.
    let nb = b.iter().rposition(|&x| x != ZERO).map_or(0, |i| i + 1);
    for i in 0..5 {
        if a[i] == ZERO {
            continue;
        }
        let sa = sign * a[i];
        for j in 0..nb {
            if b[j] != ZERO {
                acc[i + j] += sa * b[j];
            }
        }
    }
}

/// det of a 4×4 matrix whose entries are quadratics in λ (ascending coefficients).
pub(super) fn poly_det(m: &[[[C; 3]; 4]; 4]) -> [C; 9] {
    // The HWF pattern: λ² only at (0, 0) and (2, 2) (k⁴ bending of head and foot).
    let hwf = (0..4).all(|i| (0..4).all(|j| (i == j && i % 2 == 0) || m[i][j][2] == ZERO));
    if hwf {
        poly_det_hwf(m)
    } else {
        poly_det_general(m)
    }
}

/// Quadratic × quadratic products with a known zero λ² coefficient (`l`: linear,
/// `q`: quadratic), as [`pmul2`] without its exact-zero terms (same bits).
#[inline(always)]
pub(super) fn p_ll(a: &[C; 3], b: &[C; 3]) -> [C; 3] {
    [a[0] * b[0], a[0] * b[1] + a[1] * b[0], a[1] * b[1]]
}

#[inline(always)]
pub(super) fn p_ql(a: &[C; 3], b: &[C; 3]) -> [C; 4] {
    [
        a[0] * b[0],
        a[0] * b[1] + a[1] * b[0],
        a[1] * b[1] + a[2] * b[0],
        a[2] * b[1],
    ]
}

#[inline(always)]
pub(super) fn p_lq(a: &[C; 3], b: &[C; 3]) -> [C; 4] {
    [
        a[0] * b[0],
        a[0] * b[1] + a[1] * b[0],
        a[0] * b[2] + a[1] * b[1],
        a[1] * b[2],
    ]
}

#[inline(always)]
pub(super) fn sub_43(x: [C; 4], y: [C; 3]) -> [C; 4] {
    [x[0] - y[0], x[1] - y[1], x[2] - y[2], x[3]]
}

#[inline(always)]
pub(super) fn sub_34(x: [C; 3], y: [C; 4]) -> [C; 4] {
    [x[0] - y[0], x[1] - y[1], x[2] - y[2], ZERO - y[3]]
}

#[inline(always)]
pub(super) fn sub_33(x: [C; 3], y: [C; 3]) -> [C; 3] {
    [x[0] - y[0], x[1] - y[1], x[2] - y[2]]
}

/// `acc += sign·a·b` in the order of [`pmul4_acc`] (rows of a, then b).
#[inline(always)]
pub(super) fn acc_prod<const A: usize, const B: usize>(
    acc: &mut [C; 9],
    a: &[C; A],
    b: &[C; B],
    sign: f64,
) {
    for i in 0..A {
        if a[i] == ZERO {
            continue;
        }
        let sa = sign * a[i];
        for j in 0..B {
            acc[i + j] += sa * b[j];
        }
    }
}

/// The frequency-independent products of [`poly_det_hwf`]: with λ² only at (0, 0) and
/// (2, 2) and the rotary inertia only at those two entries, the λ¹ coefficient of every
/// other entry is fixed (Z2 web twist and torsion), and so are the λ²·λ¹ products and the
/// λ¹·λ¹ products of two such entries. Computed once by [`DetConstants::new`] with the
/// operations of [`poly_det_hwf`] (same bits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct DetConstants {
    /// λ³ coefficients of the minors s0, s1, s2, c5, c3, c1.
    pub(super) top: [C; 6],
    /// λ² coefficients of the b·c products of s0, s1, s2, c5 and of a·d of c3, c1.
    pub(super) half: [C; 6],
    /// λ² coefficients of the minors s3, s4, s5, c4, c2, c0.
    pub(super) full: [C; 6],
}

impl DetConstants {
    /// From Z(λ) at any frequency (`m`), if its pattern allows (`None` otherwise).
    pub(super) fn new(m: &[[[C; 3]; 4]; 4], rotary_inertia: &[f64; 4]) -> Option<Self> {
        let hwf = (0..4).all(|i| (0..4).all(|j| (i == j && i % 2 == 0) || m[i][j][2] == ZERO));
        if !hwf || rotary_inertia[1] != 0.0 || rotary_inertia[3] != 0.0 {
            return None;
        }
        let ll2 = |a: &[C; 3], b: &[C; 3]| a[1] * b[1];
        Some(DetConstants {
            top: [
                m[0][0][2] * m[1][1][1],
                m[0][0][2] * m[1][2][1],
                m[0][0][2] * m[1][3][1],
                m[2][2][2] * m[3][3][1],
                ZERO - m[3][1][1] * m[2][2][2],
                ZERO - m[3][0][1] * m[2][2][2],
            ],
            half: [
                ll2(&m[1][0], &m[0][1]),
                ll2(&m[1][0], &m[0][2]),
                ll2(&m[1][0], &m[0][3]),
                ll2(&m[3][2], &m[2][3]),
                ll2(&m[2][1], &m[3][2]),
                ll2(&m[2][0], &m[3][2]),
            ],
            full: [
                ll2(&m[0][1], &m[1][2]) - ll2(&m[1][1], &m[0][2]),
                ll2(&m[0][1], &m[1][3]) - ll2(&m[1][1], &m[0][3]),
                ll2(&m[0][2], &m[1][3]) - ll2(&m[1][2], &m[0][3]),
                ll2(&m[2][1], &m[3][3]) - ll2(&m[3][1], &m[2][3]),
                ll2(&m[2][0], &m[3][3]) - ll2(&m[3][0], &m[2][3]),
                ll2(&m[2][0], &m[3][1]) - ll2(&m[3][0], &m[2][1]),
            ],
        })
    }
}

/// λ⁰ and λ¹ coefficients of a product of two entries without λ² (the λ² one is in
/// [`DetConstants`]).
#[inline(always)]
pub(super) fn p_ll01(a: &[C; 3], b: &[C; 3]) -> [C; 2] {
    [a[0] * b[0], a[0] * b[1] + a[1] * b[0]]
}

/// [`poly_det_hwf`] with the frequency-independent products taken from `k`.
pub(super) fn poly_det_hwf_with(m: &[[[C; 3]; 4]; 4], k: &DetConstants) -> [C; 9] {
    // s0 = m00 m11 − m10 m01 (m00 quadratic): λ⁰…λ² formed here, λ³ constant.
    let q = |a: &[C; 3], b: &[C; 3]| {
        [
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[1] * b[1] + a[2] * b[0],
        ]
    };
    let lq = |a: &[C; 3], b: &[C; 3]| {
        [
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[0] * b[2] + a[1] * b[1],
        ]
    };
    let ql_minus_ll =
        |x: [C; 3], y: [C; 2], y2: C, top: C| [x[0] - y[0], x[1] - y[1], x[2] - y2, top];
    let ll_minus_lq =
        |x: [C; 2], x2: C, y: [C; 3], top: C| [x[0] - y[0], x[1] - y[1], x2 - y[2], top];
    let ll_minus_ll = |x: [C; 2], y: [C; 2], full: C| [x[0] - y[0], x[1] - y[1], full];
    let s0 = ql_minus_ll(
        q(&m[0][0], &m[1][1]),
        p_ll01(&m[1][0], &m[0][1]),
        k.half[0],
        k.top[0],
    );
    let s1 = ql_minus_ll(
        q(&m[0][0], &m[1][2]),
        p_ll01(&m[1][0], &m[0][2]),
        k.half[1],
        k.top[1],
    );
    let s2 = ql_minus_ll(
        q(&m[0][0], &m[1][3]),
        p_ll01(&m[1][0], &m[0][3]),
        k.half[2],
        k.top[2],
    );
    let s3 = ll_minus_ll(
        p_ll01(&m[0][1], &m[1][2]),
        p_ll01(&m[1][1], &m[0][2]),
        k.full[0],
    );
    let s4 = ll_minus_ll(
        p_ll01(&m[0][1], &m[1][3]),
        p_ll01(&m[1][1], &m[0][3]),
        k.full[1],
    );
    let s5 = ll_minus_ll(
        p_ll01(&m[0][2], &m[1][3]),
        p_ll01(&m[1][2], &m[0][3]),
        k.full[2],
    );
    let c5 = ql_minus_ll(
        q(&m[2][2], &m[3][3]),
        p_ll01(&m[3][2], &m[2][3]),
        k.half[3],
        k.top[3],
    );
    let c4 = ll_minus_ll(
        p_ll01(&m[2][1], &m[3][3]),
        p_ll01(&m[3][1], &m[2][3]),
        k.full[3],
    );
    let c3 = ll_minus_lq(
        p_ll01(&m[2][1], &m[3][2]),
        k.half[4],
        lq(&m[3][1], &m[2][2]),
        k.top[4],
    );
    let c2 = ll_minus_ll(
        p_ll01(&m[2][0], &m[3][3]),
        p_ll01(&m[3][0], &m[2][3]),
        k.full[4],
    );
    let c1 = ll_minus_lq(
        p_ll01(&m[2][0], &m[3][2]),
        k.half[5],
        lq(&m[3][0], &m[2][2]),
        k.top[5],
    );
    let c0 = ll_minus_ll(
        p_ll01(&m[2][0], &m[3][1]),
        p_ll01(&m[3][0], &m[2][1]),
        k.full[5],
    );
    let mut det = [ZERO; 9];
    acc_prod(&mut det, &s0, &c5, 1.0);
    acc_prod(&mut det, &s1, &c4, -1.0);
    acc_prod(&mut det, &s2, &c3, 1.0);
    acc_prod(&mut det, &s3, &c2, 1.0);
    acc_prod(&mut det, &s4, &c1, -1.0);
    acc_prod(&mut det, &s5, &c0, 1.0);
    det
}

/// [`poly_det_general`] for the HWF pattern of λ² coefficients: the same expansion with
/// the exact-zero terms left out, straight-line (same bits).
pub(super) fn poly_det_hwf(m: &[[[C; 3]; 4]; 4]) -> [C; 9] {
    let s0 = sub_43(p_ql(&m[0][0], &m[1][1]), p_ll(&m[1][0], &m[0][1]));
    let s1 = sub_43(p_ql(&m[0][0], &m[1][2]), p_ll(&m[1][0], &m[0][2]));
    let s2 = sub_43(p_ql(&m[0][0], &m[1][3]), p_ll(&m[1][0], &m[0][3]));
    let s3 = sub_33(p_ll(&m[0][1], &m[1][2]), p_ll(&m[1][1], &m[0][2]));
    let s4 = sub_33(p_ll(&m[0][1], &m[1][3]), p_ll(&m[1][1], &m[0][3]));
    let s5 = sub_33(p_ll(&m[0][2], &m[1][3]), p_ll(&m[1][2], &m[0][3]));
    let c5 = sub_43(p_ql(&m[2][2], &m[3][3]), p_ll(&m[3][2], &m[2][3]));
    let c4 = sub_33(p_ll(&m[2][1], &m[3][3]), p_ll(&m[3][1], &m[2][3]));
    let c3 = sub_34(p_ll(&m[2][1], &m[3][2]), p_lq(&m[3][1], &m[2][2]));
    let c2 = sub_33(p_ll(&m[2][0], &m[3][3]), p_ll(&m[3][0], &m[2][3]));
    let c1 = sub_34(p_ll(&m[2][0], &m[3][2]), p_lq(&m[3][0], &m[2][2]));
    let c0 = sub_33(p_ll(&m[2][0], &m[3][1]), p_ll(&m[3][0], &m[2][1]));
    let mut det = [ZERO; 9];
    acc_prod(&mut det, &s0, &c5, 1.0);
    acc_prod(&mut det, &s1, &c4, -1.0);
    acc_prod(&mut det, &s2, &c3, 1.0);
    acc_prod(&mut det, &s3, &c2, 1.0);
    acc_prod(&mut det, &s4, &c1, -1.0);
    acc_prod(&mut det, &s5, &c0, 1.0);
    det
}

/// det of a 4×4 matrix of quadratics in λ by the Laplace expansion over the 2×2 minors
/// of rows (0, 1) and (2, 3), any pattern of λ² coefficients.
pub(super) fn poly_det_general(m: &[[[C; 3]; 4]; 4]) -> [C; 9] {
    let s0 = minor2(&m[0][0], &m[1][1], &m[1][0], &m[0][1]);
    let s1 = minor2(&m[0][0], &m[1][2], &m[1][0], &m[0][2]);
    let s2 = minor2(&m[0][0], &m[1][3], &m[1][0], &m[0][3]);
    let s3 = minor2(&m[0][1], &m[1][2], &m[1][1], &m[0][2]);
    let s4 = minor2(&m[0][1], &m[1][3], &m[1][1], &m[0][3]);
    let s5 = minor2(&m[0][2], &m[1][3], &m[1][2], &m[0][3]);
    let c5 = minor2(&m[2][2], &m[3][3], &m[3][2], &m[2][3]);
    let c4 = minor2(&m[2][1], &m[3][3], &m[3][1], &m[2][3]);
    let c3 = minor2(&m[2][1], &m[3][2], &m[3][1], &m[2][2]);
    let c2 = minor2(&m[2][0], &m[3][3], &m[3][0], &m[2][3]);
    let c1 = minor2(&m[2][0], &m[3][2], &m[3][0], &m[2][2]);
    let c0 = minor2(&m[2][0], &m[3][1], &m[3][0], &m[2][1]);
    let mut det = [ZERO; 9];
    pmul4_acc(&mut det, &s0, &c5, 1.0);
    pmul4_acc(&mut det, &s1, &c4, -1.0);
    pmul4_acc(&mut det, &s2, &c3, 1.0);
    pmul4_acc(&mut det, &s3, &c2, 1.0);
    pmul4_acc(&mut det, &s4, &c1, -1.0);
    pmul4_acc(&mut det, &s5, &c0, 1.0);
    det
}

// ---- det Z(λ, ω) with coefficients as polynomials in x = −ω² --------------------------

/// det Z(λ, ω) = Σ_a c_a(x) λᵃ with each coefficient a polynomial in x = −ω²,
/// c_a(x) = Σ_b d_ab xᵇ, precomputed once from Z = P(λ) + x M(λ) (P the frequency-independent
/// quadratics, M(λ) = mass + λ·diag(rotary inertia)) by the Leibniz expansion
/// (`docs/model/discrete_support.md` §9.1 step 1). Used for the free rail, whose Z0 = c_w K_w0
/// has rank 2 (rigid sway and roll): there the coefficients d_00, d_01 (det and adjugate of
/// K_w0) and d_10 (tr(adj K_w0 · Z2)) are exact zeros, which the frequency-by-frequency
/// expansion of [`poly_det`] obtains only as the rounding noise of a cancellation growing like
/// 1/ω⁴ (at 22 Hz: 7 digits, the smallest root then 8.6e-10 relative off). A coefficient
/// whose computed value is below [`OmegaDet::STRUCTURAL_ZERO`] times the sum of the moduli
/// of its terms is that structural zero and is set to 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct OmegaDet {
    /// d_ab, a = 0…6 (powers of λ), b = 0…4 (powers of x = −ω²).
    pub(super) d: [[C; 5]; 7],
}

impl OmegaDet {
    /// Relative size (–) below which a coefficient is rounding noise of an exact zero.
    pub(super) const STRUCTURAL_ZERO: f64 = 1e-12;

    /// From the frequency-independent entries `p` (quadratics in λ, ascending: Z at ω = 0)
    /// and the mass and rotary inertia.
    pub(super) fn new(p: &[[[C; 3]; 4]; 4], mass: &[[f64; 4]; 4], rotary: &[f64; 4]) -> Self {
        // Bivariate products, [λ power][x power], with the moduli of their terms.
        type B = [[C; 5]; 9];
        type A = [[f64; 5]; 9];
        let mut d: B = [[ZERO; 5]; 9];
        let mut mag: A = [[0.0; 5]; 9];
        let perms = permutations4();
        for (perm, sign) in perms {
            let mut prod: B = [[ZERO; 5]; 9];
            let mut pm: A = [[0.0; 5]; 9];
            prod[0][0] = C::new(sign, 0.0);
            pm[0][0] = 1.0;
            for (i, &j) in perm.iter().enumerate() {
                // Entry (i, j): p(λ) + x (mass + λ rot δ_ij).
                let mut e = [[ZERO; 2]; 3];
                for a in 0..3 {
                    e[a][0] = p[i][j][a];
                }
                e[0][1] = C::new(mass[i][j], 0.0);
                if i == j {
                    e[1][1] = C::new(rotary[i], 0.0);
                }
                let mut next: B = [[ZERO; 5]; 9];
                let mut nm: A = [[0.0; 5]; 9];
                for a in 0..9 {
                    for b in 0..5 {
                        if pm[a][b] == 0.0 {
                            continue;
                        }
                        for (ea, row) in e.iter().enumerate() {
                            for (eb, &c) in row.iter().enumerate() {
                                if c == ZERO || a + ea > 8 || b + eb > 4 {
                                    continue;
                                }
                                next[a + ea][b + eb] += prod[a][b] * c;
                                nm[a + ea][b + eb] += pm[a][b] * c.norm();
                            }
                        }
                    }
                }
                prod = next;
                pm = nm;
            }
            for a in 0..9 {
                for b in 0..5 {
                    d[a][b] += prod[a][b];
                    mag[a][b] += pm[a][b];
                }
            }
        }
        let mut out = [[ZERO; 5]; 7];
        for a in 0..7 {
            for b in 0..5 {
                out[a][b] = if d[a][b].norm() <= Self::STRUCTURAL_ZERO * mag[a][b] {
                    ZERO
                } else {
                    d[a][b]
                };
            }
        }
        OmegaDet { d: out }
    }

    /// The coefficients of det Z(λ) (ascending, the layout of [`poly_det`]: degree-7 and -8
    /// entries exactly zero) at angular frequency ω (rad/s).
    pub(super) fn at(&self, omega: f64) -> [C; 9] {
        let x = -(omega * omega);
        let mut c = [ZERO; 9];
        for (ca, row) in c.iter_mut().zip(&self.d) {
            let mut s = row[4];
            for b in (0..4).rev() {
                s = s * x + row[b];
            }
            *ca = s;
        }
        c
    }
}

/// The 24 permutations of 0…3 with their signs.
fn permutations4() -> Vec<([usize; 4], f64)> {
    let mut out = Vec::with_capacity(24);
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    let distinct = (0..4).all(|i| (0..i).all(|j| p[i] != p[j]));
                    if !distinct {
                        continue;
                    }
                    let mut inv = 0;
                    for i in 0..4 {
                        for j in 0..i {
                            if p[j] > p[i] {
                                inv += 1;
                            }
                        }
                    }
                    out.push((p, if inv % 2 == 0 { 1.0 } else { -1.0 }));
                }
            }
        }
    }
    out
}
