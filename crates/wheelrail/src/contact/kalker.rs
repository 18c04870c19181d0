//! Kalker's linear creep coefficients C11, C22, C23, C33 (`docs/model/contact.md` §§3.1–3.2).
//!
//! Kalker's linear theory for a Hertzian ellipse with semi-axes a (rolling) and b
//! (lateral), c = √(ab), forces on the wheel (contact.md §3.1):
//! Q_x = −G c² C11 ξx, Q_y = −G c² C22 ξy − G c³ C23 ξs, M_z = G c³ C23 ξy − G c⁴ C33 ξs.
//!
//! Sources and rules (`docs/model/contact.md` §3.2 gives the full account):
//!
//! - Table for a ≤ b (g = a/b = 0.1 … 1.0) and for a ≥ b (b/a = 0.1 … 1.0), columns
//!   ν = 0, 0.25, 0.5: C11, C22, C23 from Kalker's Table E.3 as coded in
//!   `eve70a/CONTACT`, `src/m_hertz.f90` (commit 0ecc556), subroutine `linrol`. That
//!   version has C23(g = 0.8, ν = 0.25) = 1.25; the copy in `src/usetab_table.f90`
//!   (commit 424e4e6) has the typo 1.15 (contact.md §3.2).
//! - C33 for a ≤ b: the column of `docs/model/reconstruction/contact.md` §3.2 (Kalker's published
//!   values, confirmed to ±1.5 % by a half-space solver there). C33 for a > b is not in
//!   `linrol` and not available to us: [`KalkerCoefficients::c33`] is `None` there.
//! - In ν: CONTACT's parabola through ν = 0, 0.25, 0.5 in 1/C (exact at the nodes).
//! - In g: linear in g for C11, C22, C23 and linear in g·C33 for C33 (contact.md §3.2;
//!   for a > b linear in b/a, as `linrol`). Interpolation in g is done at each ν node
//!   first, then in ν (the order of `linrol`).
//! - Below g = 0.1 (and below b/a = 0.1): the asymptotes of `linrol` (g → 0:
//!   C11 → π²/(4(1−ν)), C22 → π²/4, C23 → π√g/(3(1−ν))·[1 + ν(ln(16/g) − 5)],
//!   C33 → π²/(16(1−ν)g)), each multiplied by table(0.1, ν)/asymptote(0.1, ν) so that the
//!   coefficients are continuous (contact.md §3.2 "Recommended"). Accuracy: ≈ 1.5 % for
//!   C11, C22, C33; C23 is ≈ 5 % above the half-space solution at g = 0.02–0.05
//!   (README correction 2).

use crate::error::{Error, Result};
use crate::params::{ContactOptions, KalkerSource};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

/// The process-wide cache of the solver's coefficients by (g bits, ν bits, cells).
type SolverCache = OnceLock<Mutex<HashMap<(u64, u64, usize), Arc<OnceLock<KalkerCoefficients>>>>>;

/// Poisson-ratio nodes of the table.
const NU_NODES: [f64; 3] = [0.0, 0.25, 0.5];

/// Kalker Table E.3, a ≤ b, rows g = a/b = 0.1, 0.2, …, 1.0; each row [C11, C22, C23] at
/// ν = 0, 0.25, 0.5 (`eve70a/CONTACT` `src/m_hertz.f90` @0ecc556, `linrol`).
#[allow(clippy::approx_constant)] // 3.14 is Kalker's C22(g = 0.5, ν = 0.5), not π
const TABLE_A_LE_B: [[[f64; 3]; 3]; 10] = [
    [
        [2.51, 3.31, 4.85],
        [2.51, 2.52, 2.53],
        [0.334, 0.473, 0.731],
    ],
    [
        [2.59, 3.37, 4.81],
        [2.59, 2.63, 2.66],
        [0.483, 0.603, 0.809],
    ],
    [
        [2.68, 3.44, 4.80],
        [2.68, 2.75, 2.81],
        [0.607, 0.715, 0.889],
    ],
    [
        [2.78, 3.53, 4.82],
        [2.78, 2.88, 2.98],
        [0.720, 0.823, 0.977],
    ],
    [[2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07]],
    [[2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18]],
    [[3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29]],
    [[3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40]],
    [[3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51]],
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],
];

/// C33 for a ≤ b, rows g = 0.1 … 1.0, at ν = 0, 0.25, 0.5 (`docs/model/reconstruction/contact.md` §3.2).
const C33_A_LE_B: [[f64; 3]; 10] = [
    [6.42, 8.28, 11.7],
    [3.46, 4.27, 5.66],
    [2.49, 2.96, 3.72],
    [2.02, 2.32, 2.77],
    [1.74, 1.93, 2.22],
    [1.56, 1.68, 1.86],
    [1.43, 1.50, 1.60],
    [1.34, 1.37, 1.42],
    [1.27, 1.27, 1.27],
    [1.21, 1.19, 1.16],
];

/// Kalker Table E.3, a ≥ b, rows b/a = 0.1, 0.2, …, 1.0; each row [C11, C22, C23] at
/// ν = 0, 0.25, 0.5 (`eve70a/CONTACT` `src/m_hertz.f90` @0ecc556, `linrol`, second case).
const TABLE_A_GE_B: [[[f64; 3]; 3]; 10] = [
    [[10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0]],
    [[6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89]],
    [[5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01]],
    [[4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70]],
    [[4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96]],
    [[4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50]],
    [[3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18]],
    [[3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94]],
    [[3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77]],
    [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63]],
];

/// Smallest table ratio; below it the continuity-corrected asymptotes are used.
const G_TABLE_MIN: f64 = 0.1;

/// Kalker's dimensionless linear creep coefficients at one (g, ν).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerCoefficients {
    /// Ellipse ratio g = a/b (–) they are for.
    pub g: f64,
    /// Poisson's ratio ν (–) they are for.
    pub poisson_ratio: f64,
    /// C11 (–), longitudinal creepage → Q_x.
    pub c11: f64,
    /// C22 (–), lateral creepage → Q_y.
    pub c22: f64,
    /// C23 (–), spin → Q_y and lateral creepage → M_z.
    pub c23: f64,
    /// C33 (–), spin → M_z; `None` for g > 1 (a > b), where no citable table is available.
    pub c33: Option<f64>,
}

/// CONTACT's parabola in 1/C through the ν nodes 0, 0.25, 0.5 (`linrol`).
fn nu_parabola(nu: f64, c: [f64; 3]) -> f64 {
    let inv = (nu - 0.25) * (nu - 0.5) * 8.0 / c[0] - (nu - 0.5) * nu * 16.0 / c[1]
        + nu * (nu - 0.25) * 8.0 / c[2];
    1.0 / inv
}

/// Row index and weight for a table ratio r ∈ [0.1, 1] (rows at 0.1, 0.2, …, 1.0).
fn row_weight(r: f64) -> (usize, f64) {
    let x = 10.0 * r - 1.0;
    let i = (x.floor().max(0.0) as usize).min(8);
    (i, x - i as f64)
}

/// Table value of coefficient `k` (0 = C11, 1 = C22, 2 = C23) at ratio r ∈ [0.1, 1], ν.
fn table_value(table: &[[[f64; 3]; 3]; 10], k: usize, r: f64, nu: f64) -> f64 {
    let (i, t) = row_weight(r);
    let mut c = [0.0; 3];
    for (j, cj) in c.iter_mut().enumerate() {
        *cj = (1.0 - t) * table[i][k][j] + t * table[i + 1][k][j];
    }
    nu_parabola(nu, c)
}

/// C33 at g ∈ [0.1, 1], ν: linear in g·C33 at each ν node, then the ν-parabola.
fn table_c33(g: f64, nu: f64) -> f64 {
    let (i, t) = row_weight(g);
    let (g0, g1) = ((i + 1) as f64 / 10.0, (i + 2) as f64 / 10.0);
    let mut c = [0.0; 3];
    for (j, cj) in c.iter_mut().enumerate() {
        let gc = (1.0 - t) * g0 * C33_A_LE_B[i][j] + t * g1 * C33_A_LE_B[i + 1][j];
        *cj = gc / g;
    }
    nu_parabola(nu, c)
}

/// Raw g → 0 asymptotes for a < b, g = a/b (`linrol`, first case; C33: Kalker).
fn asymptote_a_lt_b(g: f64, nu: f64) -> [f64; 4] {
    [
        PI * PI / (4.0 * (1.0 - nu)),
        PI * PI / 4.0,
        PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
        PI * PI / (16.0 * (1.0 - nu) * g),
    ]
}

/// Raw asymptotes for a > b as b/a = h → 0 (`linrol`, second case).
fn asymptote_a_gt_b(h: f64, nu: f64) -> [f64; 3] {
    let al = (16.0 / (h * h)).ln();
    let l4 = 4.0_f64.ln();
    let d = (1.0 - nu) * al + 2.0 * nu;
    [
        2.0 * PI / (al - 2.0 * nu) / h * (1.0 + (3.0 - l4) / (al - 2.0 * nu)),
        2.0 * PI / h * (1.0 + (1.0 - nu) * (3.0 - l4) / d) / d,
        2.0 * PI / 3.0 / h.powf(1.5) / ((1.0 - nu) * al - 2.0 + 4.0 * nu),
    ]
}

impl KalkerCoefficients {
    /// Coefficients at ellipse ratio g = a/b > 0 and Poisson's ratio 0 ≤ ν ≤ 0.5 by the
    /// rules of the module documentation (`docs/model/contact.md` §§3.1–3.2).
    pub fn new(g: f64, poisson_ratio: f64) -> Result<Self> {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "ellipse ratio a/b",
                value: g,
                allowed: "finite and > 0".to_string(),
            });
        }
        let nu = poisson_ratio;
        if !(0.0..=0.5).contains(&nu) {
            return Err(Error::InvalidParameter {
                name: "poisson_ratio",
                value: nu,
                allowed: "[0, 0.5] (range of Kalker's table)".to_string(),
            });
        }
        let (c11, c22, c23, c33) = if g <= 1.0 {
            if g >= G_TABLE_MIN {
                (
                    table_value(&TABLE_A_LE_B, 0, g, nu),
                    table_value(&TABLE_A_LE_B, 1, g, nu),
                    table_value(&TABLE_A_LE_B, 2, g, nu),
                    Some(table_c33(g, nu)),
                )
            } else {
                let at = asymptote_a_lt_b(g, nu);
                let a0 = asymptote_a_lt_b(G_TABLE_MIN, nu);
                let t0 = [
                    table_value(&TABLE_A_LE_B, 0, G_TABLE_MIN, nu),
                    table_value(&TABLE_A_LE_B, 1, G_TABLE_MIN, nu),
                    table_value(&TABLE_A_LE_B, 2, G_TABLE_MIN, nu),
                    table_c33(G_TABLE_MIN, nu),
                ];
                (
                    at[0] * t0[0] / a0[0],
                    at[1] * t0[1] / a0[1],
                    at[2] * t0[2] / a0[2],
                    Some(at[3] * t0[3] / a0[3]),
                )
            }
        } else {
            let h = 1.0 / g;
            if h >= G_TABLE_MIN {
                (
                    table_value(&TABLE_A_GE_B, 0, h, nu),
                    table_value(&TABLE_A_GE_B, 1, h, nu),
                    table_value(&TABLE_A_GE_B, 2, h, nu),
                    None,
                )
            } else {
                let at = asymptote_a_gt_b(h, nu);
                let a0 = asymptote_a_gt_b(G_TABLE_MIN, nu);
                let t0 = [
                    table_value(&TABLE_A_GE_B, 0, G_TABLE_MIN, nu),
                    table_value(&TABLE_A_GE_B, 1, G_TABLE_MIN, nu),
                    table_value(&TABLE_A_GE_B, 2, G_TABLE_MIN, nu),
                ];
                (
                    at[0] * t0[0] / a0[0],
                    at[1] * t0[1] / a0[1],
                    at[2] * t0[2] / a0[2],
                    None,
                )
            }
        };
        Ok(KalkerCoefficients {
            g,
            poisson_ratio: nu,
            c11,
            c22,
            c23,
            c33,
        })
    }

    /// C33, or `Error::InvalidParameter` for g > 1 (a > b), where Kalker's C33 is not
    /// available to this program (`docs/model/contact.md` §§3.1–3.2).
    pub fn c33_checked(&self) -> Result<f64> {
        self.c33.ok_or_else(|| Error::InvalidParameter {
            name: "ellipse ratio a/b (for C33)",
            value: self.g,
            allowed: "≤ 1: C33 for a > b is not tabulated in CONTACT's linrol".to_string(),
        })
    }

    /// Coefficients at (g, ν) from the linear limit of the exact solver
    /// (`exact_law.md` §5; `exact_contact.md` §6): offset-averaged on `cells` and 2 × `cells`
    /// cells per axis of the ellipse and Richardson-extrapolated (order 1). C23 is the one
    /// from the lateral force due to spin. Depends on g and ν only; computed once per
    /// (g, ν, cells) within a process (a shared cache). C33 is given for every g.
    ///
    /// Cost: 24 linear solves (4 offsets × 3 creepages × 2 grids), ≈ 1 s at 20/40 cells.
    ///
    /// # Errors
    /// [`Error::Contact`] from the solver (grid too coarse for g, non-convergence), or
    /// [`Error::InvalidParameter`] for g ≤ 0 or ν outside [0, 0.5).
    pub fn from_solver(g: f64, poisson_ratio: f64, cells: usize) -> Result<Self> {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "ellipse ratio a/b",
                value: g,
                allowed: "finite and > 0".to_string(),
            });
        }
        let key = (g.to_bits(), poisson_ratio.to_bits(), cells);
        static CACHE: SolverCache = OnceLock::new();
        let slot = {
            let mut map = CACHE
                .get_or_init(|| Mutex::new(HashMap::new()))
                .lock()
                .unwrap_or_else(|e| e.into_inner());
            Arc::clone(map.entry(key).or_default())
        };
        if let Some(k) = slot.get() {
            return Ok(*k);
        }
        // solved outside the map's lock: other (g, ν) proceed in parallel
        let material = wheelrail_contact::Material::from_shear(1.0, poisson_ratio)
            .map_err(|e| Error::contact("Kalker coefficients from the solver", e))?;
        let (ex, _, _) = wheelrail_contact::kalker_extrapolated(&material, g, 1.0, cells)
            .map_err(|e| Error::contact("Kalker coefficients from the solver", e))?;
        let k = KalkerCoefficients {
            g,
            poisson_ratio,
            c11: ex.c11,
            c22: ex.c22,
            c23: ex.c23,
            c33: Some(ex.c33),
        };
        Ok(*slot.get_or_init(|| k))
    }

    /// The coefficients the contact options ask for at (g, ν): the table ([`Self::new`]) or
    /// the exact solver ([`Self::from_solver`] on `options.exact.kalker_cells`).
    pub fn for_options(g: f64, poisson_ratio: f64, options: &ContactOptions) -> Result<Self> {
        match options.kalker {
            KalkerSource::Table => Self::new(g, poisson_ratio),
            KalkerSource::Solver => Self::from_solver(g, poisson_ratio, options.exact.kalker_cells),
        }
    }

    /// Dimensional coefficients f11 = G c² C11 (N), f22 = G c² C22 (N), f23 = G c³ C23 (N m),
    /// f33 = G c⁴ C33 (N m²) for shear modulus G (Pa, the true one) and contact radius
    /// c = √(ab) (m) (contact.md §3.1).
    pub fn forces(&self, shear_modulus_pa: f64, c_m: f64) -> KalkerForces {
        let gc2 = shear_modulus_pa * c_m * c_m;
        KalkerForces {
            f11_n: gc2 * self.c11,
            f22_n: gc2 * self.c22,
            f23_nm: gc2 * c_m * self.c23,
            f33_nm2: self.c33.map(|c33| gc2 * c_m * c_m * c33),
        }
    }
}

/// Kalker's dimensional linear coefficients (`docs/model/contact.md` §3.1; contact.md §3.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerForces {
    /// f11 = G c² C11 (N).
    pub f11_n: f64,
    /// f22 = G c² C22 (N).
    pub f22_n: f64,
    /// f23 = G c³ C23 (N m).
    pub f23_nm: f64,
    /// f33 = G c⁴ C33 (N m²); `None` where C33 is unavailable (g > 1).
    pub f33_nm2: Option<f64>,
}

/// The tabulated node value (C11, C22, C23, C33) at row `row` (g = a/b = (row+1)/10) and
/// ν node `nu_index` (ν = 0, 0.25, 0.5), a ≤ b. For tests and documentation.
pub fn table_node(row: usize, nu_index: usize) -> Option<[f64; 4]> {
    let r = TABLE_A_LE_B.get(row)?;
    let c33 = C33_A_LE_B.get(row)?;
    let _ = NU_NODES.get(nu_index)?;
    Some([
        r[0][nu_index],
        r[1][nu_index],
        r[2][nu_index],
        c33[nu_index],
    ])
}

/// The tabulated node value (C11, C22, C23) for a ≥ b at row `row` (b/a = (row+1)/10)
/// and ν node `nu_index`. For tests and documentation.
pub fn table_node_a_ge_b(row: usize, nu_index: usize) -> Option<[f64; 3]> {
    let r = TABLE_A_GE_B.get(row)?;
    let _ = NU_NODES.get(nu_index)?;
    Some([r[0][nu_index], r[1][nu_index], r[2][nu_index]])
}

/// The ν values of the table columns (–).
pub fn table_poisson_nodes() -> [f64; 3] {
    NU_NODES
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nu_parabola_is_exact_at_nodes() {
        let c = [2.0, 3.0, 5.0];
        assert!((nu_parabola(0.0, c) - 2.0).abs() < 1e-15);
        assert!((nu_parabola(0.25, c) - 3.0).abs() < 1e-15);
        assert!((nu_parabola(0.5, c) - 5.0).abs() < 1e-15);
    }

    #[test]
    fn g_equal_one_from_both_tables() {
        for nu in [0.0, 0.1, 0.3, 0.5] {
            let below = KalkerCoefficients::new(1.0, nu).unwrap();
            let above = KalkerCoefficients::new(1.0 + 1e-12, nu).unwrap();
            assert!((below.c11 - above.c11).abs() < 1e-9);
            assert!((below.c22 - above.c22).abs() < 1e-9);
            assert!((below.c23 - above.c23).abs() < 1e-9);
        }
    }
}
