//! The two-point closed loop (`docs/model/coupling.md` §3; track.md §5.7).
//!
//! Unknowns x = [w2, w3, φ, P′A, P′B, Q′xA, Q′yA, Q′xB, Q′yB]. The two contacts are fixed
//! relative to the wheel (they do not migrate), circular, each with its own low-spin law;
//! spin enters only through the steady longitudinal creepage offsets (README item 8).

use num_complex::Complex64;

use crate::contact::{LinearisedLaw, SteadyForces};
use crate::numerics::linalg::solve_identity_tail;
use crate::{Error, Result};

/// Number of unknowns of the two-point loop.
pub const N: usize = 9;

const Z: Complex64 = Complex64::new(0.0, 0.0);

fn re(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

/// One of the two contacts: frequency-independent data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Lateral position y_i from R (m).
    pub y_m: f64,
    /// Angular position on the rail profile α_i = asin(y_i/ρ) (rad).
    pub alpha_rad: f64,
    /// Steady normal load P0_i (N).
    pub load_n: f64,
    /// Linearised Hertz stiffness k_i (N/m).
    pub hertz_stiffness_n_per_m: f64,
    /// Steady creep forces on the wheel at this point.
    pub steady: SteadyForces,
    /// Steady creepages ξx_i0 (–), ξy0 (–) at this point.
    pub creepage: [f64; 2],
}

/// Frequency-independent data of the two-point loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoPointLoop {
    /// Points A and B.
    pub points: [Point; 2],
    /// Rail profile radius ρ (m).
    pub profile_radius_m: f64,
    /// Speed V (m/s).
    pub speed_m_s: f64,
}

/// Outputs of one two-point solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// The unknowns x.
    pub x: [Complex64; N],
    /// Lateral creepage fluctuation at A and B (–).
    pub xi_y: [Complex64; 2],
    /// Loads on the rail at R: T′ (N), N′ (N), M′ (N m).
    pub rail_load: [Complex64; 3],
    /// Fluctuating frictional power at A and B (W): −V(Q′x ξx0 + Q_y0 ξ′y + Q′y ξy0) per point.
    pub w_w: [Complex64; 2],
}

impl TwoPointLoop {
    fn load_rows(&self) -> [[Complex64; N]; 3] {
        let rho = self.profile_radius_m;
        let mut l = [[Z; N]; 3];
        for (i, p) in self.points.iter().enumerate() {
            let (sa, ca) = p.alpha_rad.sin_cos();
            let z = -rho * (1.0 - ca);
            let (cp, cqy) = (3 + i, 6 + 2 * i);
            // T′_i = −P′ sin α − Q′y cos α ; N′_i = P′ cos α − Q′y sin α
            l[0][cp] += re(-sa);
            l[0][cqy] += re(-ca);
            l[1][cp] += re(ca);
            l[1][cqy] += re(-sa);
            // M′_i = y N′_i + z T′_i
            l[2][cp] += re(p.y_m * ca - z * sa);
            l[2][cqy] += re(-p.y_m * sa - z * ca);
            // steady load moving relative to the rail material (coupling.md §3.2)
            l[2][0] += re(-p.load_n * ca);
            l[2][1] += re(-p.load_n * sa);
            l[2][2] += re(-p.load_n * rho * (1.0 - ca));
        }
        l
    }

    fn xi_y_rows(&self, s: Complex64) -> [[Complex64; N]; 2] {
        let rho = self.profile_radius_m;
        let mut m = [[Z; N]; 2];
        for (i, p) in self.points.iter().enumerate() {
            let (sa, ca) = p.alpha_rad.sin_cos();
            let z = -rho * (1.0 - ca);
            let f = -s / self.speed_m_s;
            m[i][0] = f * ca;
            m[i][1] = f * sa;
            m[i][2] = f * (z * ca + p.y_m * sa);
        }
        m
    }

    /// The system matrix A(s) (coupling.md §3.3).
    pub fn system(
        &self,
        s: Complex64,
        h_r: &[[Complex64; 3]; 3],
        laws: &[LinearisedLaw; 2],
    ) -> [[Complex64; N]; N] {
        let rho = self.profile_radius_m;
        let lf = self.load_rows();
        let xy = self.xi_y_rows(s);
        let mut a = [[Z; N]; N];
        for i in 0..3 {
            a[i][i] = re(1.0);
            for j in 0..N {
                let mut acc = Z;
                for (k, row) in lf.iter().enumerate() {
                    acc += h_r[i][k] * row[j];
                }
                a[i][j] -= acc;
            }
        }
        for (i, p) in self.points.iter().enumerate() {
            let (sa, ca) = p.alpha_rad.sin_cos();
            let k = p.hertz_stiffness_n_per_m;
            let r = 3 + i;
            // P′_i − k_i[(w2 − ρφ) sin α_i − w3 cos α_i] = k_i Δ_i
            a[r][r] = re(1.0);
            a[r][0] = re(-k * sa);
            a[r][1] = re(k * ca);
            a[r][2] = re(k * rho * sa);
            // Q′_i − S_i [0, ξ′y_i, 0] − p_i P′_i = 0 (ξ′x = ξ′s = 0: the points are fixed)
            for c in 0..2 {
                let row = 5 + 2 * i + c;
                a[row][row] = re(1.0);
                for j in 0..N {
                    a[row][j] -= laws[i].s_matrix[c][1] * xy[i][j];
                }
                a[row][r] -= laws[i].load_term[c];
            }
        }
        a
    }

    /// Right-hand side for ripple heights Δ_A, Δ_B at the two points (m).
    pub fn rhs(&self, delta: [Complex64; 2]) -> [Complex64; N] {
        let mut b = [Z; N];
        for i in 0..2 {
            b[3 + i] = delta[i] * self.points[i].hertz_stiffness_n_per_m;
        }
        b
    }

    /// Solve for each pair (Δ_A, Δ_B) at `freq_hz` (one factorisation).
    pub fn solve(
        &self,
        freq_hz: f64,
        h_r: &[[Complex64; 3]; 3],
        laws: &[LinearisedLaw; 2],
        inputs: &[[Complex64; 2]],
    ) -> Result<Vec<Response>> {
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let a = self.system(s, h_r, laws);
        // Rows 5–8 are the explicit laws (identity on Q′): solve the 5×5 Schur complement.
        let rhs: Vec<[Complex64; 5]> = inputs
            .iter()
            .map(|d| {
                let b = self.rhs(*d);
                [b[0], b[1], b[2], b[3], b[4]]
            })
            .collect();
        let xs = solve_identity_tail::<N, 5>(&a, &rhs).ok_or(Error::Singular {
            what: "two-point closed loop",
            freq_hz,
        })?;
        Ok(xs.into_iter().map(|x| self.response(s, x)).collect())
    }

    /// Solve for a fixed number of (Δ_A, Δ_B) pairs without allocation (same results as
    /// [`TwoPointLoop::solve`]).
    pub fn solve_n<const M: usize>(
        &self,
        freq_hz: f64,
        h_r: &[[Complex64; 3]; 3],
        laws: &[LinearisedLaw; 2],
        inputs: &[[Complex64; 2]; M],
    ) -> Result<[Response; M]> {
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let a = self.system(s, h_r, laws);
        let rhs = inputs.map(|d| {
            let b = self.rhs(d);
            [b[0], b[1], b[2], b[3], b[4]]
        });
        let xs = crate::numerics::linalg::solve_identity_tail_n::<N, 5, M>(&a, &rhs).ok_or(
            Error::Singular {
                what: "two-point closed loop",
                freq_hz,
            },
        )?;
        Ok(xs.map(|x| self.response(s, x)))
    }

    /// Derived outputs of a solution x.
    pub fn response(&self, s: Complex64, x: [Complex64; N]) -> Response {
        let lf = self.load_rows();
        let xy = self.xi_y_rows(s);
        let dot =
            |r: &[Complex64; N]| -> Complex64 { r.iter().zip(x.iter()).map(|(a, b)| a * b).sum() };
        let xi_y = [dot(&xy[0]), dot(&xy[1])];
        let rail_load = [dot(&lf[0]), dot(&lf[1]), dot(&lf[2])];
        let v = self.speed_m_s;
        let w_w = [0, 1].map(|i| {
            let p = &self.points[i];
            let qx = x[5 + 2 * i];
            let qy = x[6 + 2 * i];
            -(qx * p.creepage[0] + xi_y[i] * p.steady.qy0_n + qy * p.creepage[1]) * v
        });
        Response {
            x,
            xi_y,
            rail_load,
            w_w,
        }
    }
}
