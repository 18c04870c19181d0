//! Machinery: the root tracker of frequency sweeps (warm-started Aberth roots) and the residue sums over the waves (`docs/model/track.md` §3.4, §7).

#![allow(clippy::needless_range_loop)]

use crate::error::{Error, Result};
use crate::numerics::poly::{abs1, eval_with_derivative};
use crate::track::vertical::{decaying_root, REAL_ROOT_TOLERANCE};
use num_complex::Complex64;

use super::*;

/// Memory of the dispersion roots λ = k² at the last three frequencies of a sweep, for
/// warm-starting [`LateralTrack::railhead_receptance_tracked`] (`docs/model/track.md`
/// "Performance"). Start a fresh one (`RootTracker::default()`) for each sweep; it holds
/// no reference to the track, but its roots only make sense for the track they came from.
///
/// A warm-started root agrees with the cold-started one to the rounding level of the
/// polynomial (≈ 1e-15 relative), and the receptance then agrees to that level times its
/// sensitivity. Two situations make that sensitivity large, and there the cold
/// computation is redone, so that the result is bit for bit that of
/// [`LateralTrack::railhead_receptance`] (the warm roots are still kept for the next
/// start):
///
/// * a root whose matrix Newton step exceeds [`RootTracker::MAX_UNPOLISHED_STEP`]
///   (half the 1e-10 threshold at which the root is polished on the matrix determinant:
///   a polished root lands anywhere in the rounding-noise ball of det Z, so its residue
///   is only reproducible to ~1e-10 relative, and a step near the threshold could be
///   polished from one start and not from the other);
/// * a residue sum with cancellation: with κ = max over H22, H24, H44 of
///   Σ_n|R_n|₁/|Σ_n R_n|₁ and s the smallest relative distance between two roots
///   (a near-coalescence, where the residues grow like 1/s), κ > [`RootTracker::MAX_CANCELLATION`]
///   or κ > [`RootTracker::MAX_CANCELLATION_PER_SEPARATION2`]·s².
///
/// On the 1000-point log grid 20–2500 Hz this recomputes 5.5 % of the frequencies of the
/// reference (soft-pad) deck and 0.1 % of the hard-pad deck. Elsewhere the warm result
/// agrees with the cold one to ≤ 1e-12 relative at all but 5 of 370 196 frequencies (38
/// decks from undamped to η = 0.3, pads ×0.1…×10), to ≤ 8.8e-11 at all. The rule is a
/// measured one, not a bound: the
/// matrix Newton step at a root is a sample of the rounding noise of det Z, and where
/// that noise reaches 1e-10 the cold path's own polish decision is decided by round-off
/// (its result then moves by up to ~1e-9 under a one-ulp change of the frequency). The
/// one such flip seen that this rule misses (pads ×0.1, undamped, 23 Hz) differs by
/// 3e-10; none was seen on the reference, hard-pad or lightly damped decks.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RootTracker {
    /// (frequency (Hz), roots) of the last `len` distinct frequencies, oldest first, all
    /// in the same root order (each iterated from the previous one's start).
    pub(super) hist: [(f64, [Complex64; 6]); 3],
    pub(super) len: usize,
    pub(super) warm: usize,
    pub(super) cold: usize,
}

impl RootTracker {
    /// Largest frequency ratio max(f/f_prev, f_prev/f) (–) across which the previous roots
    /// are used as a warm start; beyond it the cold start is used.
    pub const MAX_WARM_RATIO: f64 = 1.25;
    /// Sweep limit of the warm-started Aberth iteration before falling back on the cold
    /// start (a warm start usually needs two; the cold start itself takes 5–12).
    pub const MAX_WARM_SWEEPS: usize = 6;
    /// Smallest relative distance |λ_i − λ_j|₁/max(|λ_i|₁, |λ_j|₁) (–) between two
    /// warm-started roots for them to be accepted as distinct.
    pub const MIN_SEPARATION: f64 = 1e-7;
    /// Largest relative matrix Newton step |Δλ|₁/|λ|₁ (–) of a warm-started root for the
    /// warm result to be used.
    pub const MAX_UNPOLISHED_STEP: f64 = 5e-11;
    /// Largest cancellation factor κ of the residue sums (–) for the warm result to be used.
    pub const MAX_CANCELLATION: f64 = 10.0;
    /// Largest κ/s² (–) for the warm result to be used (s: smallest relative root
    /// distance).
    pub const MAX_CANCELLATION_PER_SEPARATION2: f64 = 1e3;

    /// A tracker with no history (the first frequency is cold-started).
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of frequencies solved from a warm start so far.
    pub fn warm_starts(&self) -> usize {
        self.warm
    }

    /// Number of frequencies solved from the cold start so far (first frequency, large
    /// steps and fallbacks).
    pub fn cold_starts(&self) -> usize {
        self.cold
    }

    /// Starting points for `freq_hz` into `lam`; false if a cold start is to be used.
    /// Polynomial extrapolation in f through the recorded roots (up to quadratic), used
    /// only over a step comparable with the recorded ones; otherwise the last roots.
    pub(super) fn start(&self, freq_hz: f64, lam: &mut [C; 6]) -> bool {
        if self.len == 0 {
            return false;
        }
        let (f2, r2) = self.hist[self.len - 1];
        let ratio = if freq_hz > f2 {
            freq_hz / f2
        } else {
            f2 / freq_hz
        };
        if ratio.is_nan() || ratio > Self::MAX_WARM_RATIO {
            return false;
        }
        *lam = r2;
        if self.len == 1 {
            return true;
        }
        let (f1, r1) = self.hist[self.len - 2];
        let h = f2 - f1;
        let t = (freq_hz - f2) / h;
        if t.is_nan() || t.abs() > 2.0 {
            return true;
        }
        if self.len == 3 {
            let (f0, r0) = self.hist[0];
            let g = (f1 - f0) / h;
            if g > 1.0 / 3.0 && g < 3.0 {
                // Lagrange weights of (f0, f1, f2) at f.
                let x = freq_hz;
                let w0 = (x - f1) * (x - f2) / ((f0 - f1) * (f0 - f2));
                let w1 = (x - f0) * (x - f2) / ((f1 - f0) * (f1 - f2));
                let w2 = (x - f0) * (x - f1) / ((f2 - f0) * (f2 - f1));
                if w0.is_finite() && w1.is_finite() && w2.is_finite() {
                    for n in 0..6 {
                        lam[n] = r0[n] * w0 + r1[n] * w1 + r2[n] * w2;
                    }
                    return true;
                }
            }
        }
        for n in 0..6 {
            lam[n] = r2[n] + (r2[n] - r1[n]) * t;
        }
        true
    }

    /// Record the roots found at `freq_hz`; `continued` if they were iterated from this
    /// tracker's start (same root order as the recorded ones).
    pub(super) fn record(&mut self, freq_hz: f64, lam: &[C; 6], continued: bool) {
        if !continued || self.len == 0 {
            // After a cold start the root order is new: no extrapolation across it.
            self.hist[0] = (freq_hz, *lam);
            self.len = 1;
        } else if self.hist[self.len - 1].0.to_bits() == freq_hz.to_bits() {
            // A repeated frequency: replace, keeping the older neighbours.
            self.hist[self.len - 1].1 = *lam;
        } else if self.len < 3 {
            self.hist[self.len] = (freq_hz, *lam);
            self.len += 1;
        } else {
            self.hist = [self.hist[1], self.hist[2], (freq_hz, *lam)];
        }
    }
}

/// Smallest relative distance |λ_i − λ_j|₁/max(|λ_i|₁, |λ_j|₁) between two roots (0 for
/// a repeated root or a NaN). One division: the running minimum d/m is compared by
/// cross-multiplication.
pub(super) fn min_separation(lam: &[C; 6]) -> f64 {
    let a = lam.map(abs1);
    let (mut dn, mut mn) = (f64::INFINITY, 1.0);
    for i in 0..6 {
        for j in 0..i {
            let d = abs1(lam[i] - lam[j]);
            let m = a[i].max(a[j]);
            if d.is_nan() || m.is_nan() || m == 0.0 {
                return 0.0;
            }
            // d/m < dn/mn
            if d * mn < dn * m {
                (dn, mn) = (d, m);
            }
        }
    }
    dn / mn
}

/// `min_separation(lam) > min` decided by one branch-free pass of the sufficient condition
/// |λ_i − λ_j|₁ > min·(|λ_i|₁ + |λ_j|₁) for every pair (it implies the test, whose scale is
/// the larger of the two moduli), and by [`min_separation`] itself when that is not clear
/// (a NaN included): the same decision, cheaper in the common case of well-separated roots
/// (the discrete track's warm free-rail roots, `docs/model/discrete_support.md` §9.1 step 1).
pub(super) fn separated_more_than(lam: &[C; 6], min: f64) -> bool {
    let a = lam.map(abs1);
    let mut clear = true;
    for i in 0..6 {
        for j in 0..i {
            clear &= abs1(lam[i] - lam[j]) > min * (a[i] + a[j]);
        }
    }
    clear || min_separation(lam) > min
}

/// Sensitivity indicators of one residue sum (see [`RootTracker`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct SumCondition {
    /// Largest relative matrix Newton step at the given roots (∞ if one failed).
    pub(super) max_step: f64,
    /// Cancellation factor κ over H22, H24, H44.
    pub(super) cancellation: f64,
}

impl SumCondition {
    /// True if a different start would reproduce the sum to round-off.
    pub(super) fn reproducible(&self, separation: f64) -> bool {
        self.max_step <= RootTracker::MAX_UNPOLISHED_STEP
            && self.cancellation <= RootTracker::MAX_CANCELLATION
            && self.cancellation
                <= RootTracker::MAX_CANCELLATION_PER_SEPARATION2 * separation * separation
    }
}

/// The (u_h, φ_h) block of G from the six roots (all that is needed at R, §3.5), and the
/// sensitivity of the sum (head lever `a`, m).
pub(super) fn head_block(
    zp: &[[[C; 3]; 4]; 4],
    det: &[C; 9],
    lam: &[C; 6],
    freq_hz: f64,
    a: f64,
) -> Result<(Mat4, SumCondition)> {
    let mut g = [[ZERO; 4]; 4];
    // Σ_n |term_n|₁ of H22, H24, H44.
    let mut abs_sum = [0.0; 3];
    let max_step = visit_waves(zp, det, lam, freq_hz, |_, _, adj, f| {
        let r00 = adj.get(0, 0) * f;
        let r01 = adj.get(0, 1) * f;
        let r10 = adj.get(1, 0) * f;
        let r11 = adj.get(1, 1) * f;
        g[0][0] += r00;
        g[0][1] += r01;
        g[1][0] += r10;
        g[1][1] += r11;
        let r24 = 0.5 * (r01 + r10) + a * r11;
        abs_sum[0] += abs1(r00 + a * (r01 + r10) + a * a * r11);
        abs_sum[1] += abs1(r24);
        abs_sum[2] += abs1(r11);
    })?;
    let h = railhead_from_matrix(&g, a);
    let sums = [h.h22, 0.5 * (h.h24 + h.h42), h.h44];
    let mut cancellation: f64 = 1.0;
    for (s, t) in abs_sum.iter().zip(sums) {
        let r = s / abs1(t);
        // A NaN (0/0) counts as unbounded.
        cancellation = if r.is_nan() {
            f64::INFINITY
        } else {
            cancellation.max(r)
        };
    }
    Ok((
        g,
        SumCondition {
            max_step,
            cancellation,
        },
    ))
}

/// Matrix Newton check, adjugate and residue factor of each root, in order:
/// `visit(n, k_n, adj Z(k_n), −i/(d det Z/dk)(k_n))` (`docs/model/track.md` §3.4 steps 3–4).
/// Returns the largest first matrix Newton step |Δλ|₁/|λ|₁ (∞ if a step could not be
/// formed).
pub(super) fn visit_waves(
    zp: &[[[C; 3]; 4]; 4],
    det: &[C; 9],
    lam: &[C; 6],
    freq_hz: f64,
    mut visit: impl FnMut(usize, C, Adjugate<'_>, C),
) -> Result<f64> {
    // Z, adj Z, det Z and tr(adj·dZ/dλ) at the six roots at once, and the first Newton
    // step, wavenumber and residue factor of each as if it is not polished.
    let (z6, dz6) = eval_z_lanes(zp, Lanes::from_slice(lam));
    let (d6, adj6) = det_adjugate_gen(&z6);
    let dd6 = trace_product_gen(&adj6, &dz6, Lanes::splat(ZERO));
    let (step6, k6, f6) = lane_tail(lam, &d6, &dd6);
    let mut max_step: f64 = 0.0;
    for (n, &l0) in lam.iter().enumerate() {
        let mut l = l0;
        // Newton polishing on det Z(λ) evaluated from the matrix (Jacobi's formula:
        // d det/dλ = tr(adj Z · dZ/dλ)). The adjugate at the accepted λ gives the
        // residue; when the Newton correction is already below 1e-10 relative the
        // residue's error is of that order and the root is kept as is (the usual case:
        // one adjugate per root). A step that would move the root by more than 1e-6
        // relative is refused (it would be heading for a neighbouring root).
        let mut d = d6.lane(n);
        let mut dd = dd6.lane(n);
        let mut polished: Option<Mat4> = None;
        let first = if dd == ZERO || !dd.is_finite() {
            f64::INFINITY
        } else {
            abs1(step6[n]) / abs1(l)
        };
        max_step = if first.is_nan() {
            f64::INFINITY
        } else {
            max_step.max(first)
        };
        for _ in 0..3 {
            if dd == ZERO || !dd.is_finite() {
                break;
            }
            let step = d / dd;
            if !step.is_finite() || abs1(step) <= 1e-10 * abs1(l) {
                break;
            }
            let cand = l - step;
            if abs1(cand - l0) > 1e-6 * abs1(l0) {
                break;
            }
            l = cand;
            let (z, dz) = eval_z(zp, l);
            let (dn, adj) = det_adjugate(&z);
            d = dn;
            dd = trace_product(&adj, &dz);
            polished = Some(adj);
        }
        if dd == ZERO || !dd.is_finite() {
            // Fall back on the polynomial derivative.
            dd = eval_with_derivative(&det[..7], l).1;
        }
        if dd == ZERO || !dd.is_finite() {
            return Err(Error::Singular {
                what: "HWF dispersion (multiple root)",
                freq_hz,
            });
        }
        let (k, f, adj) = match &polished {
            // The lane values were formed from this root and its own d det/dλ.
            None if dd == dd6.lane(n) => (k6[n], f6[n], Adjugate::Lane(&adj6, n)),
            _ => {
                let k = decaying_root(l);
                // Residue of Z⁻¹ at k: adj/(d det/dk), d det/dk = 2k d det/dλ; times −i.
                let f = C::new(0.0, -1.0) / (2.0 * k * dd);
                let adj = match &polished {
                    Some(m) => Adjugate::Full(m),
                    None => Adjugate::Lane(&adj6, n),
                };
                (k, f, adj)
            }
        };
        visit(n, k, adj, f);
    }
    Ok(max_step)
}

/// The residues of the six roots as given, never polished on the matrix (the discretely
/// supported track's free rail, `docs/model/discrete_support.md` §9.1 step 1):
/// `visit(n, k_n, adj Z(λ_n), −i/(2k_n d det Z/dλ(λ_n)))`, everything evaluated at the
/// given λ_n by the lanes of [`visit_waves`]. Without [`visit_waves`]' threshold on the
/// matrix Newton step (a sample of the rounding noise of det Z where the polish matters)
/// the residues are a smooth function of the roots: a rounding-level change of a root
/// moves them by a rounding-level amount times their condition. The roots must then be
/// accurate themselves (the polynomial of [`OmegaDet`], §9.1 step 1).
///
/// Errors: [`Error::Singular`] if d det Z/dλ vanishes at a root (matrix and polynomial).
pub(super) fn visit_waves_unpolished(
    zp: &[[[C; 3]; 4]; 4],
    det: &[C; 9],
    lam: &[C; 6],
    freq_hz: f64,
    mut visit: impl FnMut(usize, C, Adjugate<'_>, C),
) -> Result<()> {
    // Z is symmetric (`docs/model/track.md` §3.2): its upper triangle, the ten cofactors of
    // the symmetric adjugate, and tr(adj·dZ/dλ) = Σ_i adj_ii dZ_ii + 2 Σ_{i<j} adj_ij dZ_ij.
    let l6 = Lanes::from_slice(lam);
    let z6 = eval_z_lanes_sym(zp, l6);
    let adj6 = sym_adjugate_gen(&z6);
    let mut diag = Lanes::splat(ZERO);
    let mut off = Lanes::splat(ZERO);
    for i in 0..4 {
        diag = diag + adj6[i][i] * dz_entry_lanes(&zp[i][i], l6);
        for j in i + 1..4 {
            off = off + adj6[i][j] * dz_entry_lanes(&zp[i][j], l6);
        }
    }
    let dd6 = diag + off.twice();
    let (_, k6, f6) = lane_tail(lam, &dd6, &dd6);
    for (n, &l) in lam.iter().enumerate() {
        let dd = dd6.lane(n);
        // One call of `visit` (so that the compiler can inline it into this loop).
        let (k, f) = if dd != ZERO && dd.is_finite() {
            (k6[n], f6[n])
        } else {
            // Fall back on the polynomial derivative (as `visit_waves`).
            let dd = eval_with_derivative(&det[..7], l).1;
            if dd == ZERO || !dd.is_finite() {
                return Err(Error::Singular {
                    what: "HWF dispersion (multiple root)",
                    freq_hz,
                });
            }
            let k = decaying_root(l);
            (k, C::new(0.0, -1.0) / (2.0 * k * dd))
        };
        visit(n, k, Adjugate::Lane(&adj6, n), f);
    }
    Ok(())
}

/// For each root n: the matrix Newton step d/dd, the wavenumber k = decaying_root(λ) and
/// the residue factor −i/(2k·dd), lane by lane with exactly the operations of the scalar
/// code (`Complex64` division, [`decaying_root`]) so that the bits agree; the lanes are
/// independent, which lets the divisions and square roots overlap. Lanes with a zero or
/// non-finite dd are not used by the caller.
#[inline(always)]
pub(super) fn lane_tail(lam: &[C; 6], d: &Lanes, dd: &Lanes) -> ([C; 6], [C; 6], [C; 6]) {
    let mut step = [ZERO; 6];
    let mut k = [ZERO; 6];
    let mut f = [ZERO; 6];
    for n in 0..6 {
        // d/dd as `Complex64::div`.
        let (br, bi) = (dd.re[n], dd.im[n]);
        let ns = br * br + bi * bi;
        step[n] = C::new(
            (d.re[n] * br + d.im[n] * bi) / ns,
            (d.im[n] * br - d.re[n] * bi) / ns,
        );
        // decaying_root(λ): one square root for both branches, since for x < 0
        // r − x ≡ r + |x| exactly.
        let (x, y) = (lam[n].re, lam[n].im);
        let m1 = x.abs() + y.abs();
        let kn = if m1 > 1e-150 && m1 < 1e150 {
            let r = (x * x + y * y).sqrt();
            let s = (0.5 * (r + x.abs())).sqrt();
            let kk = if r == 0.0 {
                ZERO
            } else if x >= 0.0 {
                C::new(s, y / (2.0 * s))
            } else {
                let b = s.copysign(y);
                C::new(y / (2.0 * b), b)
            };
            if kk.im.abs() <= REAL_ROOT_TOLERANCE * kk.re {
                C::new(kk.re, -kk.im.abs())
            } else if kk.im > 0.0 {
                -kk
            } else {
                kk
            }
        } else {
            decaying_root(lam[n])
        };
        k[n] = kn;
        // −i/(2k·dd) as `Complex64::div`.
        let b = 2.0 * kn * C::new(br, bi);
        let nb = b.re * b.re + b.im * b.im;
        f[n] = C::new(
            // (−1)·x ≡ −x exactly.
            (0.0 * b.re + -b.im) / nb,
            (-b.re - 0.0 * b.im) / nb,
        );
    }
    (step, k, f)
}
