//! Kalker's exact non-steady linear theory as transient factors: the ratios
//! C_ij(κ)/C_ij(0) of the harmonic creep coefficients of the patch, from the boundary-element
//! solver of `wheelrail-contact`, tabulated once per (g, ν) and interpolated
//! (`exact_law.md` §3; the theory: `exact_contact.md` §10).
//!
//! - Solved at κ = 0 and at the [`NODES`] Chebyshev points of [0, κ_max] on one grid of
//!   `cells` × `cells` cells over the ellipse's box (one offset: the ratios share the
//!   staircase of their own κ = 0 value), κ_max = [`KAPPA_PER_CELL`] × `cells` so that
//!   k Δx ≤ 0.3 (≥ 20 cells per wavelength); the nodes in parallel (rayon).
//! - 0 < κ ≤ κ_max: the Chebyshev interpolant of the **inverse** ratio C(0)/C(κ) of each of
//!   C11, C22, C23, C23′, C33 ([`crate::numerics::chebyshev`]): it is nearly linear in κ
//!   (≈ 1 + 2.8iκ for C11, a relaxation), so 12 points give ≈ 2e-5, where the ratio itself
//!   needs ≈ 24 (`exact_law.md` §3.2).
//! - κ > κ_max: the high-frequency forms, continuous at κ_max: C ∝ 1/κ for C11, C22, C33
//!   (the traction follows the elastic displacement, u′ ≈ −w′/(ik): the quasi-static
//!   tangential stiffness of the patch divided by ik) and C ∝ 1/κ² for C23, C23′ (the net
//!   lateral force of the rotation field vanishes at order 1/κ by symmetry), as the brush
//!   factors R_A ∝ 1/κ, R_B ∝ 1/κ² (`exact_law.md` §3.3).
//! - C(−κ) = conj C(κ) (real time signals).

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use num_complex::Complex64;
use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::numerics::chebyshev::Chebyshev;

/// Largest k Δx of the table, κ_max = 0.15 × cells (k Δx = 2κ/cells ≤ 0.3).
pub const KAPPA_PER_CELL: f64 = 0.15;

/// Chebyshev points of the table (the inverse ratios are analytic and nearly linear in κ:
/// 12 points resolve them to ≈ 2e-5 on [0, κ_max], `exact_law.md` §3.2).
pub const NODES: usize = 12;

/// Relative residual of the harmonic solves of the table.
pub const TOLERANCE: f64 = 1e-8;

/// Exponents p of the high-frequency forms C(κ) ∝ κ^{−p} beyond κ_max, in the order
/// (C11, C22, C23, C23′, C33) (`exact_law.md` §3.3).
pub const TAIL_EXPONENTS: [i32; 5] = [1, 1, 2, 2, 1];

/// The harmonic coefficients relative to their steady values, C(κ)/C(0) (–), for
/// F′x = −Gc² C11(κ) ξ′x, F′y = −Gc² C22(κ) ξ′y − Gc³ C23(κ) φ′,
/// M′z = Gc³ C23′(κ) ξ′y − Gc⁴ C33(κ) φ′ (`exact_contact.md` §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicRatios {
    /// C11(κ)/C11(0).
    pub c11: Complex64,
    /// C22(κ)/C22(0).
    pub c22: Complex64,
    /// C23(κ)/C23(0) (lateral force from spin).
    pub c23: Complex64,
    /// C23′(κ)/C23′(0) (spin moment from lateral creepage; equal to `c23` by reciprocity).
    pub c23_reciprocal: Complex64,
    /// C33(κ)/C33(0).
    pub c33: Complex64,
}

impl HarmonicRatios {
    /// All ratios 1 (the steady limit).
    pub fn one() -> Self {
        let one = Complex64::new(1.0, 0.0);
        HarmonicRatios {
            c11: one,
            c22: one,
            c23: one,
            c23_reciprocal: one,
            c33: one,
        }
    }

    fn from_array(a: [Complex64; 5]) -> Self {
        HarmonicRatios {
            c11: a[0],
            c22: a[1],
            c23: a[2],
            c23_reciprocal: a[3],
            c33: a[4],
        }
    }
}

/// The tabulated ratios of one patch (g, ν).
#[derive(Debug, Clone)]
pub struct HarmonicTable {
    /// Ellipse ratio g = a/b (–).
    pub g: f64,
    /// Poisson's ratio ν (–).
    pub poisson_ratio: f64,
    /// Cells per axis of the grid it was solved on.
    pub cells: usize,
    /// Upper end of the tabulated range of κ = ωa/V (–).
    pub kappa_max: f64,
    /// The steady coefficients of that grid (C11, C22, C23, C23′, C33), the ratios'
    /// denominators (–).
    pub steady: [f64; 5],
    series: [Chebyshev; 5],
    end: [Complex64; 5],
}

impl HarmonicTable {
    /// Solves the harmonic linear theory of the ellipse (g, ν) at κ = 0 and at the
    /// [`NODES`] Chebyshev points of [0, κ_max] on `cells` × `cells` cells
    /// (`exact_law.md` §3.2), each to the relative residual [`TOLERANCE`].
    /// Cost: 3 (NODES + 1) harmonic solves, ≈ 2 s CPU at 20 cells (the GMRES count grows
    /// with κ: 35 products at κ = 0, ≈ 1000 at κ = 3).
    ///
    /// # Errors
    /// [`Error::Contact`] from the solver; [`Error::InvalidParameter`] for g ≤ 0.
    pub fn build(g: f64, poisson_ratio: f64, cells: usize) -> Result<Self> {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "ellipse ratio a/b",
                value: g,
                allowed: "finite and > 0".to_string(),
            });
        }
        let context = || {
            format!(
                "harmonic Kalker factors at a/b = {}, ν = {poisson_ratio} on {cells} × {cells} cells",
                crate::error::compact(g)
            )
        };
        let material = wheelrail_contact::Material::from_shear(1.0, poisson_ratio)
            .map_err(|e| Error::contact(context(), e))?;
        let kappa_max = KAPPA_PER_CELL * cells as f64;
        let mut kappas = vec![0.0];
        kappas.extend(Chebyshev::nodes(NODES, kappa_max));
        let solved = kappas
            .par_iter()
            .map(|&kappa| {
                wheelrail_contact::kalker_harmonic_many(
                    &material,
                    g,
                    1.0,
                    cells,
                    &[kappa],
                    &[[0.0, 0.0]],
                    TOLERANCE,
                )
                .map_err(|e| Error::contact(context(), e))?
                .pop()
                .ok_or_else(|| Error::NoConvergence {
                    what: "harmonic Kalker factors",
                    detail: format!("no solution at κ = {kappa}"),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let coeffs =
            |h: &wheelrail_contact::HarmonicKalker| [h.c11, h.c22, h.c23, h.c23_reciprocal, h.c33];
        let c0 = coeffs(&solved[0]);
        let steady = c0.map(|c| c.re);
        let mut inverse: [Vec<Complex64>; 5] = Default::default();
        for h in &solved[1..] {
            for (v, (c, s)) in inverse.iter_mut().zip(coeffs(h).iter().zip(&steady)) {
                v.push(s / c);
            }
        }
        let series = inverse.map(|v| Chebyshev::fit(&v, kappa_max));
        let end = [0, 1, 2, 3, 4].map(|i| 1.0 / series[i].eval(kappa_max));
        Ok(HarmonicTable {
            g,
            poisson_ratio,
            cells,
            kappa_max,
            steady,
            series,
            end,
        })
    }

    /// The ratios C(κ)/C(0) at reduced frequency κ = ωa/V (–), `exact_law.md` §3.2–3.3.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite κ.
    pub fn ratios(&self, kappa: f64) -> Result<HarmonicRatios> {
        if !kappa.is_finite() {
            return Err(Error::InvalidParameter {
                name: "reduced frequency κ",
                value: kappa,
                allowed: "finite".to_string(),
            });
        }
        if kappa == 0.0 {
            return Ok(HarmonicRatios::one());
        }
        let k = kappa.abs();
        let r: [Complex64; 5] = if k <= self.kappa_max {
            [0, 1, 2, 3, 4].map(|i| 1.0 / self.series[i].eval(k))
        } else {
            [0, 1, 2, 3, 4].map(|i| self.end[i] * (self.kappa_max / k).powi(TAIL_EXPONENTS[i]))
        };
        let r = if kappa < 0.0 { r.map(|z| z.conj()) } else { r };
        Ok(HarmonicRatios::from_array(r))
    }
}

type Slot = Arc<OnceLock<std::result::Result<Arc<HarmonicTable>, Error>>>;

/// The process-wide cache of tables by (g bits, ν bits, cells).
type Cache = OnceLock<Mutex<HashMap<(u64, u64, usize), Slot>>>;

/// The table of (g, ν) on `cells` cells, built on first use and shared within the process
/// (concurrent callers of the same key wait for one build; other keys build in parallel).
///
/// # Errors
/// As [`HarmonicTable::build`] (a failed build is remembered and returned again).
pub fn table(g: f64, poisson_ratio: f64, cells: usize) -> Result<Arc<HarmonicTable>> {
    static CACHE: Cache = OnceLock::new();
    let key = (g.to_bits(), poisson_ratio.to_bits(), cells);
    let slot = {
        let mut map = CACHE
            .get_or_init(|| Mutex::new(HashMap::new()))
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        Arc::clone(map.entry(key).or_default())
    };
    slot.get_or_init(|| HarmonicTable::build(g, poisson_ratio, cells).map(Arc::new))
        .clone()
}

/// The per-entry transient factors of a linearised law with rows (Q_x, Q_y, M_z) and
/// columns (ξx, ξy, ξs) from the harmonic ratios (`exact_law.md` §3.1): the ξx column
/// C11(κ)/C11(0); the ξy column C22(κ)/C22(0) in the force rows and C23′(κ)/C23′(0) in the
/// M_z row; the ξs column C23(κ)/C23(0) in the force rows and C33(κ)/C33(0) in the M_z row.
pub fn factor_matrix(r: &HarmonicRatios) -> [[Complex64; 3]; 3] {
    [
        [r.c11, r.c22, r.c23],
        [r.c11, r.c22, r.c23],
        [r.c11, r.c23_reciprocal, r.c33],
    ]
}
