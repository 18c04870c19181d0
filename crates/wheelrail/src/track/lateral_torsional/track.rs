//! The lateral track: waves, point and transfer receptances, the railhead receptances (`docs/model/track.md` §§3.4–3.5).

#![allow(clippy::needless_range_loop)]

use crate::error::require_positive as positive;
use crate::error::Result;
use crate::numerics::poly::{aberth_roots, aberth_roots_from, AberthOptions};
use crate::params::{Material, Rail, Support};
use crate::track::vertical::angular_frequency;
use num_complex::Complex64;
use std::f64::consts::PI;

use super::*;

/// Railhead lateral/torsional receptances at R (`docs/model/track.md` §3.5), order
/// (w2, φ) ← (T, M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralReceptance {
    /// H22 = c_Rᵀ G c_R: lateral displacement per lateral force (m/N).
    pub h22: Complex64,
    /// H24 = c_Rᵀ G e₂: lateral displacement per moment (m/(N m) = rad/N).
    pub h24: Complex64,
    /// H42 = e₂ᵀ G c_R: rotation per lateral force (rad/N); equals H24 by reciprocity.
    pub h42: Complex64,
    /// H44 = e₂ᵀ G e₂: rotation per moment (rad/(N m)).
    pub h44: Complex64,
}

/// The six admissible free waves of the HWF model at one frequency and their residue
/// matrices (`docs/model/track.md` §3.4): q(x) = Σ_n R_n e^{−ik_n|x|} Q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralWaves {
    /// Wavenumbers k_n (1/m), Im k_n < 0 (Re k_n > 0 if Im k_n = 0).
    pub wavenumbers_per_m: [Complex64; 6],
    /// R_n = −i adj Z(k_n)/(d det Z/dk)(k_n), per wave (units of G).
    pub residues: [Mat4; 6],
}

impl LateralWaves {
    /// G(x) = Σ_n R_n e^{−ik_n|x|} (4×4; `docs/model/track.md` §3.4), x in m.
    pub fn transfer_matrix(&self, x_m: f64) -> Mat4 {
        let ax = x_m.abs();
        let mut g = [[ZERO; 4]; 4];
        for (k, r) in self.wavenumbers_per_m.iter().zip(self.residues.iter()) {
            let ph = if ax == 0.0 {
                C::new(1.0, 0.0)
            } else {
                (C::new(0.0, -1.0) * k * ax).exp()
            };
            for i in 0..4 {
                for j in 0..4 {
                    g[i][j] += r[i][j] * ph;
                }
            }
        }
        g
    }
}

/// The residue matrix R_n = −i adj Z(k_n)/(d det Z/dk)(k_n) of one wave
/// (`docs/model/track.md` §3.4), entries formed on demand (see
/// [`LateralTrack::visit_waves_from`]).
#[derive(Clone, Copy)]
pub(crate) struct Residue<'a> {
    adj: Adjugate<'a>,
    factor: C,
}

impl Residue<'_> {
    /// Entry (i, j) of R_n (units of G), bit for bit [`LateralWaves::residues`]`[n][i][j]`.
    #[inline(always)]
    pub(crate) fn get(&self, i: usize, j: usize) -> C {
        self.adj.get(i, j) * self.factor
    }

    /// Entry (i, j) of adj Z(k_n) (R_n = adj · [`Residue::factor`]).
    #[inline(always)]
    pub(crate) fn adjugate(&self, i: usize, j: usize) -> C {
        self.adj.get(i, j)
    }

    /// The scalar factor −i/(d det Z/dk)(k_n) of R_n.
    #[inline(always)]
    pub(crate) fn factor(&self) -> C {
        self.factor
    }
}

/// The head–web–foot rail on its pad, with everything that does not depend on frequency
/// precomputed (`docs/model/track.md` §3.2–3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralTrack {
    pub(super) section: HwfSection,
    pub(super) web_factor: f64,
    pub(super) cut_ons_hz: [f64; 4],
    /// Z4 diagonal (complex, with η_r).
    pub(super) z4: [C; 4],
    /// Z2 frequency-independent part (complex).
    pub(super) z2k: Mat4,
    /// Z0 frequency-independent part (complex; web with c_w, support).
    pub(super) z0k: Mat4,
    /// Frequency-independent products of det Z(λ) (`None` for a section outside the HWF
    /// pattern, which then takes the general expansion).
    pub(super) det_k: Option<DetConstants>,
    /// det Z(λ, ω) with ω-polynomial coefficients, for the free rail only
    /// (`docs/model/discrete_support.md` §9.1 step 1; `None` on a supported track).
    pub(super) det_w: Option<OmegaDet>,
}

impl LateralTrack {
    /// Build from the deck: section from `rail`/`material`, c_w from
    /// `rail.web_calibration` (see [`resolve_web_factor`]), support from `support`.
    pub fn new(rail: &Rail, material: &Material, support: &Support) -> Result<Self> {
        let section = HwfSection::from_params(rail, material)?;
        let cw = resolve_web_factor(&section, support, rail.web_calibration)?;
        Self::with_web_factor(section, support, cw)
    }

    /// Build with an explicit web factor c_w (–).
    pub fn with_web_factor(
        section: HwfSection,
        support: &Support,
        web_factor: f64,
    ) -> Result<Self> {
        let cut_ons_hz = section.cut_on_frequencies_hz(support, web_factor)?;
        let loss = C::new(1.0, section.loss_factor);
        let ks = section.support_matrix(support, true);
        let mut z2k = [[ZERO; 4]; 4];
        let mut z0k = [[ZERO; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                z2k[i][j] = loss * section.web_twist[i][j];
                z0k[i][j] = loss * (web_factor * section.web_bending[i][j]) + ks[i][j];
            }
            z2k[i][i] += loss * section.torsion[i];
        }
        let z4 = section.bending.map(|b| loss * b);
        let mut track = LateralTrack {
            section,
            web_factor,
            cut_ons_hz,
            z4,
            z2k,
            z0k,
            det_k: None,
            det_w: None,
        };
        track.det_k = DetConstants::new(&track.z_poly(0.0), &section.rotary_inertia);
        Ok(track)
    }

    /// The free rail: the head–web–foot section with web factor c_w and **no support**
    /// (K_s = 0), for the discretely supported track (`docs/model/discrete_support.md` §2).
    /// Its cut-on frequencies are those of the free section (the first two are 0: rigid
    /// sway and roll).
    ///
    /// Errors: [`crate::Error::InvalidParameter`] for a non-positive c_w;
    /// [`crate::Error::NoConvergence`] if the 4×4 eigen-solver fails.
    pub fn free_rail(section: HwfSection, web_factor: f64) -> Result<Self> {
        positive("web factor c_w", web_factor)?;
        let mut k = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] = web_factor * section.web_bending[i][j];
            }
        }
        let cut_ons_hz = generalized_symmetric_eigenvalues(&k, &section.mass)?
            .map(|l| l.max(0.0).sqrt() / (2.0 * PI));
        let loss = C::new(1.0, section.loss_factor);
        let mut z2k = [[ZERO; 4]; 4];
        let mut z0k = [[ZERO; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                z2k[i][j] = loss * section.web_twist[i][j];
                z0k[i][j] = loss * (web_factor * section.web_bending[i][j]);
            }
            z2k[i][i] += loss * section.torsion[i];
        }
        let z4 = section.bending.map(|b| loss * b);
        let mut track = LateralTrack {
            section,
            web_factor,
            cut_ons_hz,
            z4,
            z2k,
            z0k,
            det_k: None,
            det_w: None,
        };
        track.det_k = DetConstants::new(&track.z_poly(0.0), &section.rotary_inertia);
        track.det_w = Some(OmegaDet::new(
            &track.z_poly(0.0),
            &section.mass,
            &section.rotary_inertia,
        ));
        Ok(track)
    }

    /// det Z(λ) as a polynomial in λ (ascending) from the entries `zp` at one frequency,
    /// with the precomputed frequency-independent products where the pattern allows
    /// (bit for bit the general expansion).
    pub(super) fn det_poly(&self, zp: &[[[C; 3]; 4]; 4]) -> [C; 9] {
        match &self.det_k {
            Some(k) => poly_det_hwf_with(zp, k),
            None => poly_det(zp),
        }
    }

    /// The web factor c_w in use (–) (`docs/model/track.md` §3.7).
    pub fn web_factor(&self) -> f64 {
        self.web_factor
    }

    /// The section matrices.
    pub fn section(&self) -> &HwfSection {
        &self.section
    }

    /// Undamped k = 0 cut-on frequencies (Hz), ascending, with this support and c_w
    /// (`docs/model/track.md` §3.4).
    pub fn cut_on_frequencies_hz(&self) -> [f64; 4] {
        self.cut_ons_hz
    }

    /// Z(λ) entries as quadratics in λ = k² at angular frequency ω (rad/s).
    pub(super) fn z_poly(&self, omega: f64) -> [[[C; 3]; 4]; 4] {
        let w2 = omega * omega;
        let s = &self.section;
        let mut p = [[[ZERO; 3]; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                p[i][j][0] = self.z0k[i][j] - w2 * s.mass[i][j];
                p[i][j][1] = self.z2k[i][j];
            }
            p[i][i][1] -= w2 * s.rotary_inertia[i];
            p[i][i][2] = self.z4[i];
        }
        p
    }

    /// Dynamic stiffness Z(k, ω) = Z0 + k²Z2 + k⁴Z4 (per metre; `docs/model/track.md` §3.2)
    /// at wavenumber k (1/m, complex) and frequency `freq_hz`.
    pub fn dynamic_stiffness(&self, freq_hz: f64, k: Complex64) -> Result<Mat4> {
        let omega = angular_frequency(freq_hz)?;
        Ok(eval_z(&self.z_poly(omega), k * k).0)
    }

    /// The six free waves with Im k < 0 and their residues (`docs/model/track.md` §3.4,
    /// route B).
    ///
    /// Errors: [`crate::Error::InvalidParameter`] for a bad frequency, [`crate::Error::NoConvergence`]
    /// if the roots are not found, [`crate::Error::Singular`] at a multiple root.
    pub fn waves(&self, freq_hz: f64) -> Result<LateralWaves> {
        let mut ks = [ZERO; 6];
        let mut res = [[[ZERO; 4]; 4]; 6];
        self.for_each_wave(freq_hz, |n, k, adj, f| {
            ks[n] = k;
            for i in 0..4 {
                for j in 0..4 {
                    res[n][i][j] = adj.get(i, j) * f;
                }
            }
        })?;
        Ok(LateralWaves {
            wavenumbers_per_m: ks,
            residues: res,
        })
    }

    /// [`Self::waves`] with the dispersion roots λ = k² iterated from `roots` when `warm`
    /// (a warm start: the previous frequency's roots of a sweep; used by the discretely
    /// supported track, `docs/model/discrete_support.md` §9.1). The cold start of
    /// [`Self::waves`] is used when `warm` is false, a start is not finite, or the warm
    /// iteration fails within [`RootTracker::MAX_WARM_SWEEPS`] sweeps or gives two roots
    /// within [`RootTracker::MIN_SEPARATION`]. On return `roots` holds the roots used (the
    /// next start), and the flag says whether they were iterated from the start (same order)
    /// or cold-started. Unlike [`Self::waves`], the residues are evaluated at the roots as
    /// found, never polished on the matrix determinant (a smooth function of the roots), and
    /// for the free rail ([`Self::free_rail`]) the roots come from the ω-form of det Z with
    /// its structural zeros exact (`docs/model/discrete_support.md` §9.1 step 1); elsewhere
    /// the waves equal those of [`Self::waves`] to the rounding level of the roots (up to
    /// ≈ 1e-9 relative where [`Self::waves`] polishes a root on rounding noise), possibly
    /// in another order.
    ///
    /// Errors: as [`Self::waves`].
    pub fn waves_from(
        &self,
        freq_hz: f64,
        roots: &mut [Complex64; 6],
        warm: bool,
    ) -> Result<(LateralWaves, bool)> {
        let mut ks = [ZERO; 6];
        let mut res = [[[ZERO; 4]; 4]; 6];
        let ok = self.visit_waves_from(freq_hz, roots, warm, |n, k, r| {
            ks[n] = k;
            for i in 0..4 {
                for j in 0..4 {
                    res[n][i][j] = r.get(i, j);
                }
            }
        })?;
        Ok((
            LateralWaves {
                wavenumbers_per_m: ks,
                residues: res,
            },
            ok,
        ))
    }

    /// [`Self::waves_from`] without forming the residue matrices: `visit(n, k_n, R_n)` for
    /// each wave, with R_n's entries computed on demand ([`Residue::get`], the same values
    /// as [`LateralWaves::residues`]), so that a caller needing a few entries (the rank-one
    /// factor of `docs/model/discrete_support.md` §2) computes only those. Returns the flag
    /// of [`Self::waves_from`]; `roots` as there.
    ///
    /// Errors: as [`Self::waves`].
    pub(crate) fn visit_waves_from(
        &self,
        freq_hz: f64,
        roots: &mut [Complex64; 6],
        warm: bool,
        mut visit: impl FnMut(usize, C, Residue<'_>),
    ) -> Result<bool> {
        let omega = angular_frequency(freq_hz)?;
        let zp = self.z_poly(omega);
        // The free rail's structural zeros exactly (§9.1 step 1 of discrete_support.md).
        let det = match &self.det_w {
            Some(w) => w.at(omega),
            None => self.det_poly(&zp),
        };
        let mut ok = false;
        if warm && roots.iter().all(|z| z.is_finite()) {
            let opts = AberthOptions {
                max_iterations: RootTracker::MAX_WARM_SWEEPS,
                ..AberthOptions::default()
            };
            let mut lam = *roots;
            if aberth_roots_from(&det[..7], &mut lam, opts).is_ok()
                && separated_more_than(&lam, RootTracker::MIN_SEPARATION)
            {
                *roots = lam;
                ok = true;
            }
        }
        if !ok {
            aberth_roots(&det[..7], roots, AberthOptions::default())?;
        }
        visit_waves_unpolished(&zp, &det, roots, freq_hz, |n, k, adj, f| {
            visit(n, k, Residue { adj, factor: f })
        })?;
        Ok(ok)
    }

    /// Visit the six admissible waves: `visit(n, k_n, adj Z(k_n), −i/(d det Z/dk)(k_n))`,
    /// so that the residue matrix is adj·factor (`docs/model/track.md` §3.4, route B).
    pub(super) fn for_each_wave(
        &self,
        freq_hz: f64,
        visit: impl FnMut(usize, C, Adjugate<'_>, C),
    ) -> Result<()> {
        let omega = angular_frequency(freq_hz)?;
        let zp = self.z_poly(omega);
        let det = self.det_poly(&zp);
        let mut lam = [ZERO; 6];
        aberth_roots(&det[..7], &mut lam, AberthOptions::default())?;
        visit_waves(&zp, &det, &lam, freq_hz, visit).map(|_| ())
    }

    /// Point receptance matrix G(ω) = q(0)/Q (4×4, DOFs [u_h, φ_h, u_f, φ_f];
    /// `docs/model/track.md` §3.4).
    pub fn point_receptance_matrix(&self, freq_hz: f64) -> Result<Mat4> {
        let mut g = [[ZERO; 4]; 4];
        self.for_each_wave(freq_hz, |_, _, adj, f| {
            for i in 0..4 {
                for j in 0..4 {
                    g[i][j] += adj.get(i, j) * f;
                }
            }
        })?;
        Ok(g)
    }

    /// Railhead receptances H22, H24, H42, H44 at R (`docs/model/track.md` §3.5):
    /// c_R = [1, a, 0, 0], e₂ = [0, 1, 0, 0].
    pub fn railhead_receptance(&self, freq_hz: f64) -> Result<LateralReceptance> {
        let omega = angular_frequency(freq_hz)?;
        let zp = self.z_poly(omega);
        let det = self.det_poly(&zp);
        let mut lam = [ZERO; 6];
        aberth_roots(&det[..7], &mut lam, AberthOptions::default())?;
        let (g, _) = head_block(&zp, &det, &lam, freq_hz, self.section.head_lever_m)?;
        Ok(railhead_from_matrix(&g, self.section.head_lever_m))
    }

    /// [`Self::railhead_receptance`] with the dispersion roots warm-started from the
    /// previous frequencies recorded in `tracker` (`docs/model/track.md` "Performance"):
    /// for a sequence of nearby frequencies this does the same computation from a better
    /// starting point and equals [`Self::railhead_receptance`] to ≤ 1e-10 relative
    /// (tested; the six roots may be visited in another order).
    ///
    /// The Aberth iteration ([`aberth_roots_from`]) starts from the previous frequencies'
    /// roots, extrapolated in frequency (linearly or quadratically). The cold
    /// computation of [`Self::railhead_receptance`] is done instead (and its result
    /// returned bit for bit) when there is no previous frequency within a factor
    /// [`RootTracker::MAX_WARM_RATIO`], when the warm iteration does not converge in
    /// [`RootTracker::MAX_WARM_SWEEPS`] sweeps or gives two roots within 1e-7 relative,
    /// when a later step fails, and when the result is not reproducible to round-off from
    /// a different start (see [`RootTracker`]): a root that needs (or nearly needs) the
    /// matrix Newton polish, or a residue sum with cancellation.
    ///
    /// Errors: as [`Self::railhead_receptance`].
    pub fn railhead_receptance_tracked(
        &self,
        freq_hz: f64,
        tracker: &mut RootTracker,
    ) -> Result<LateralReceptance> {
        let omega = angular_frequency(freq_hz)?;
        let zp = self.z_poly(omega);
        let det = self.det_poly(&zp);
        let a = self.section.head_lever_m;
        let mut lam = [ZERO; 6];
        if tracker.start(freq_hz, &mut lam) {
            let opts = AberthOptions {
                max_iterations: RootTracker::MAX_WARM_SWEEPS,
                ..AberthOptions::default()
            };
            let sep = match aberth_roots_from(&det[..7], &mut lam, opts) {
                Ok(_) => min_separation(&lam),
                Err(_) => 0.0,
            };
            if sep > RootTracker::MIN_SEPARATION {
                let warm = head_block(&zp, &det, &lam, freq_hz, a);
                tracker.record(freq_hz, &lam, true);
                match warm {
                    Ok((g, c)) if c.reproducible(sep) => {
                        tracker.warm += 1;
                        return Ok(railhead_from_matrix(&g, a));
                    }
                    _ => {
                        // Keep the warm roots (and their order) for the next start, but
                        // compute this frequency exactly as the cold path does.
                        let mut cold = [ZERO; 6];
                        aberth_roots(&det[..7], &mut cold, AberthOptions::default())?;
                        let (g, _) = head_block(&zp, &det, &cold, freq_hz, a)?;
                        tracker.cold += 1;
                        return Ok(railhead_from_matrix(&g, a));
                    }
                }
            }
        }
        aberth_roots(&det[..7], &mut lam, AberthOptions::default())?;
        let (g, _) = head_block(&zp, &det, &lam, freq_hz, a)?;
        tracker.record(freq_hz, &lam, false);
        tracker.cold += 1;
        Ok(railhead_from_matrix(&g, a))
    }
}

/// H22, H24, H42, H44 from the 4×4 point receptance G and the head lever a (m)
/// (`docs/model/track.md` §3.5).
pub fn railhead_from_matrix(g: &Mat4, a: f64) -> LateralReceptance {
    LateralReceptance {
        h22: g[0][0] + a * (g[0][1] + g[1][0]) + a * a * g[1][1],
        h24: g[0][1] + a * g[1][1],
        h42: g[1][0] + a * g[1][1],
        h44: g[1][1],
    }
}
