//! Full slip with spin (time_domain.md §3.5 a): Q = μP·G(X_p, Y_p), M_z = μPb·G_M(X_p, Y_p)
//! over the scaled spin pole (X_p, Y_p) = (−ξy/(ξs a), ξx/(ξs b)) at fixed a/b
//! (full_slip.md §4), tabulated for poles outside the patch; the exact ray quadrature
//! (automatic rule, full_slip.md §5) elsewhere.

use wheelrail::contact::full_slip::{FullSlip, FullSlipInput, RayRule};
use wheelrail::params::LoadTerm;

use super::{CreepInput, CreepOutput, Law};
use crate::error::Result;

/// Smallest |P| (scaled pole distance) read from the table; below, the exact law
/// (time_domain.md §3.5 a: G has a (1 − |P|²)^{3/2} part at the patch edge).
pub const TABLE_MIN_POLE: f64 = 1.05;
/// Nodes of the table in t = 1/|P| ∈ [0, 1/TABLE_MIN_POLE].
const NT: usize = 97;
/// Nodes of the table in θ = arg P (periodic).
const NTH: usize = 512;

/// G = (Q_x/(μP), Q_y/(μP), M_z/(μPb)) for ξs > 0 on the grid (t_i, θ_j) of the scaled
/// pole P = (x_p/a, y_p/b) = e^{iθ}/t (time_domain.md §3.5 a), built once for an ellipse
/// ratio a/b. (A far pole's G turns over an angle ≈ min(a/b, b/a) in θ near θ = 0, π:
/// 0.124 rad at K = 51, hence 512 nodes in θ; the interpolation error is measured in the
/// tests.)
#[derive(Debug, Clone, PartialEq)]
pub struct FullSlipTable {
    ratio_a_over_b: f64,
    dt: f64,
    dth: f64,
    /// values[i * NTH + j]
    values: Vec<[f64; 3]>,
}

/// The exact G at a scaled pole (X, Y), ξs > 0, a/b = g, by the core's law with a = g,
/// b = 1, P = 1 N, μ = 1, ξs = 1.
fn exact_g(g: f64, x: f64, y: f64) -> Result<([f64; 3], FullSlip)> {
    let fs = FullSlip::with_rule(
        FullSlipInput {
            semi_axis_x_m: g,
            semi_axis_y_m: 1.0,
            load_n: 1.0,
            friction: 1.0,
            creepage_x: y,
            creepage_y: -x * g,
            spin_per_m: 1.0,
        },
        RayRule::Automatic,
    )?;
    Ok(([fs.force_x_n(), fs.force_y_n(), fs.moment_z_nm()], fs))
}

/// 4-point Lagrange weights and their derivatives at fractional offset u ∈ [0, 1] from
/// node 1 of the stencil (nodes −1, 0, 1, 2 relative to node 1).
fn lagrange4(u: f64) -> ([f64; 4], [f64; 4]) {
    let (a, b, c, d) = (u + 1.0, u, u - 1.0, u - 2.0);
    let w = [
        -b * c * d / 6.0,
        a * c * d / 2.0,
        -a * b * d / 2.0,
        a * b * c / 6.0,
    ];
    let dw = [
        -(c * d + b * d + b * c) / 6.0,
        (c * d + a * d + a * c) / 2.0,
        -(b * d + a * d + a * b) / 2.0,
        (b * c + a * c + a * b) / 6.0,
    ];
    (w, dw)
}

impl FullSlipTable {
    /// Build for a/b = `g` (–): NT × NTH exact evaluations.
    pub fn new(g: f64) -> Result<Self> {
        let tmax = 1.0 / TABLE_MIN_POLE;
        let dt = tmax / (NT - 1) as f64;
        let dth = 2.0 * std::f64::consts::PI / NTH as f64;
        let mut values = Vec::with_capacity(NT * NTH);
        for i in 0..NT {
            // t = 0 is the pure-creepage limit; the core takes it for a pole at 1e16.
            let t = (i as f64 * dt).max(1e-16);
            for j in 0..NTH {
                let th = j as f64 * dth;
                values.push(exact_g(g, th.cos() / t, th.sin() / t)?.0);
            }
        }
        Ok(FullSlipTable {
            ratio_a_over_b: g,
            dt,
            dth,
            values,
        })
    }

    /// The table for a/b = `g`, built once per process and shared (a cache keyed by the
    /// bits of g: the passes of a wear run and of a roll–slip map reuse it).
    pub fn shared(g: f64) -> Result<std::sync::Arc<Self>> {
        use std::collections::HashMap;
        use std::sync::{Arc, Mutex, OnceLock};
        static CACHE: OnceLock<Mutex<HashMap<u64, Arc<FullSlipTable>>>> = OnceLock::new();
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        if let Some(t) = cache.lock().ok().and_then(|c| c.get(&g.to_bits()).cloned()) {
            return Ok(t);
        }
        let t = Arc::new(FullSlipTable::new(g)?);
        if let Ok(mut c) = cache.lock() {
            c.insert(g.to_bits(), t.clone());
        }
        Ok(t)
    }

    /// The ellipse ratio a/b it was built for.
    pub fn ratio_a_over_b(&self) -> f64 {
        self.ratio_a_over_b
    }

    /// Whether the scaled pole (X, Y) = (x_p/a, y_p/b) is in the table's range,
    /// |P| ≥ `TABLE_MIN_POLE` (1.05).
    pub fn covers(&self, x: f64, y: f64) -> bool {
        x.hypot(y) >= TABLE_MIN_POLE
    }

    /// G and ∂G/∂X, ∂G/∂Y at the scaled pole (X, Y) = (x_p/a, y_p/b), in range
    /// ([`FullSlipTable::covers`]).
    pub fn lookup(&self, x_scaled: f64, y_scaled: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let (x, y) = (x_scaled, y_scaled);
        let r2 = x * x + y * y;
        let r = r2.sqrt();
        let t = 1.0 / r;
        let th = y.atan2(x).rem_euclid(2.0 * std::f64::consts::PI);
        // t stencil: nodes i0 .. i0 + 3, clamped to the grid
        let ft = t / self.dt;
        let i1 = (ft.floor() as isize).clamp(1, NT as isize - 3);
        let ut = ft - i1 as f64;
        let (wt, dwt) = lagrange4(ut);
        let fth = th / self.dth;
        let j1 = fth.floor() as isize;
        let uth = fth - j1 as f64;
        let (wth, dwth) = lagrange4(uth);
        let mut g = [0.0; 3];
        let mut gt = [0.0; 3];
        let mut gth = [0.0; 3];
        for (a, (&wa, &dwa)) in wt.iter().zip(dwt.iter()).enumerate() {
            let i = (i1 - 1 + a as isize) as usize;
            let row = &self.values[i * NTH..(i + 1) * NTH];
            for (b, (&wb, &dwb)) in wth.iter().zip(dwth.iter()).enumerate() {
                let j = (j1 - 1 + b as isize).rem_euclid(NTH as isize) as usize;
                let v = row[j];
                for k in 0..3 {
                    g[k] += wa * wb * v[k];
                    gt[k] += dwa * wb * v[k];
                    gth[k] += wa * dwb * v[k];
                }
            }
        }
        // d/dt = (1/dt) d/du, d/dθ = (1/dθ) d/du; t = 1/r, θ = atan2(Y, X)
        let (dtdx, dtdy) = (-x * t * t * t, -y * t * t * t);
        let (dthdx, dthdy) = (-y / r2, x / r2);
        let mut gx = [0.0; 3];
        let mut gy = [0.0; 3];
        for k in 0..3 {
            let (a, b) = (gt[k] / self.dt, gth[k] / self.dth);
            gx[k] = a * dtdx + b * dthdx;
            gy[k] = a * dtdy + b * dthdy;
        }
        (g, gx, gy)
    }
}

impl Law {
    /// Full slip (§3.5 a): Q = μ(v̄) Q₁, v̄ = V D₁/P, D₁ the dissipation at μ = 1 (§3.5 d).
    pub(super) fn full_slip(&self, input: &CreepInput) -> Result<CreepOutput> {
        let p = input.load_n;
        let [a, b] = input.semi_axes_m;
        let xi = input.xi;
        // Q₁ (μ = 1), ∂Q₁/∂ξ, ∂Q₁/∂P
        let tab = self.table.as_ref().and_then(|t| {
            let s = xi[2];
            if s == 0.0 || !s.is_finite() {
                return None;
            }
            // ξs < 0: Q(ξ) = −Q(−ξ), same pole (full sign flip)
            let sg = s.signum();
            let (x, y) = (-xi[1] / (s * a), xi[0] / (s * b));
            t.covers(x, y).then(|| {
                let (g, gx, gy) = t.lookup(x, y);
                let s = s.abs();
                // ∂X/∂(ξx, ξy, ξs) and ∂Y/∂(…) at the flipped creepages (ξs > 0)
                let dx = [0.0, -1.0 / (s * a), -x / s];
                let dy = [1.0 / (s * b), 0.0, -y / s];
                let scale = [p, p, p * b];
                let mut q1 = [0.0; 3];
                let mut h = [[0.0; 3]; 3];
                let mut lp = [0.0; 3];
                for k in 0..3 {
                    q1[k] = sg * scale[k] * g[k];
                    for j in 0..3 {
                        // d/dξ_j of −Q⁺(−ξ) = +∂Q⁺/∂ξ_j(−ξ): the sign cancels
                        h[k][j] = scale[k] * (gx[k] * dx[j] + gy[k] * dy[j]);
                    }
                    // fixed ξ, a, b ∝ P^{1/3}: ∂(X, Y)/∂P = −(X, Y)/(3P)
                    let size = if k == 2 { 4.0 / 3.0 } else { 1.0 };
                    lp[k] = sg * scale[k] / p * (size * g[k] - (x * gx[k] + y * gy[k]) / 3.0);
                }
                (q1, h, lp)
            })
        });
        let (q1, h, lp) = match tab {
            Some(v) => v,
            None => {
                let fs = FullSlip::with_rule(
                    FullSlipInput {
                        semi_axis_x_m: a,
                        semi_axis_y_m: b,
                        load_n: p,
                        friction: 1.0,
                        creepage_x: xi[0],
                        creepage_y: xi[1],
                        spin_per_m: xi[2],
                    },
                    RayRule::Automatic,
                )?;
                (
                    [fs.force_x_n(), fs.force_y_n(), fs.moment_z_nm()],
                    fs.tangent(),
                    fs.load_derivative(LoadTerm::Full),
                )
            }
        };
        let v = self.speed_m_s;
        let d1 = -(q1[0] * xi[0] + q1[1] * xi[1] + q1[2] * xi[2]);
        let vbar = v * d1 / p;
        let (mu, dmu) = self.friction.mu(vbar);
        let mut d_xi = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                // ∂v̄/∂ξ_j = −V q1_j/P (Q = −∂D/∂ξ).
                d_xi[i][j] = mu * h[i][j] + q1[i] * dmu * (-v * q1[j] / p);
            }
        }
        let q = q1.map(|x| mu * x);
        Ok(CreepOutput {
            q,
            d_xi,
            d_load: lp.map(|x| mu * x),
            slip_fraction: 1.0,
            mu,
            slip_power_w: mu * v * d1,
        })
    }
}
