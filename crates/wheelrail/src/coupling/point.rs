//! One contact point on the rail profile, as both loops see it (`docs/model/coupling.md`
//! §2.1–2.3 and §3.2): the rail loads at R of its normal and lateral forces, the moment of
//! its steady load moving relative to the rail material, the normal approach and the
//! lateral creepage from the rail's motion. The single-point loop has one such point (C),
//! the two-point loop two (A, B); every row below is written once, here.

use num_complex::Complex64;

use crate::geometry::ProfilePoint;

/// A contact point at (α, y, z) on a rail profile of radius ρ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Position on the profile (α, y, z relative to R).
    pub point: ProfilePoint,
    /// Rail profile radius ρ (m).
    pub profile_radius_m: f64,
}

/// Coefficients of one rail load (T′, N′ or M′ at R) on the force fluctuations (P′, Q′y)
/// at a contact point.
pub type ForceCoefficients = [f64; 2];

impl ContactPoint {
    /// The point at (α, y, z) on a profile of radius ρ.
    pub fn new(point: ProfilePoint, profile_radius_m: f64) -> Self {
        ContactPoint {
            point,
            profile_radius_m,
        }
    }

    /// The rail loads at R of the fluctuating normal force P′ and lateral creep force Q′y
    /// acting on the wheel at this point (the rail receives −Q): rows T′, N′, M′, columns
    /// P′, Q′y (coupling.md §2.3 without the θ terms, §3.2):
    /// T′ = −P′ sin α − Q′y cos α, N′ = P′ cos α − Q′y sin α, M′ = y N′ + z T′.
    pub fn rail_load_rows(&self) -> [ForceCoefficients; 3] {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let (y, z) = (self.point.y_m, self.point.z_m);
        let t = [-sa, -ca];
        let n = [ca, -sa];
        [t, n, [n[0] * y + t[0] * z, n[1] * y + t[1] * z]]
    }

    /// The moment at R of the steady load P0 (N) at this point when the rail material moves
    /// under it: M′ = −P0 [w2 cos α + w3 sin α + ρ(1 − cos α) φ], coefficients of
    /// (w2, w3, φ) (coupling.md §2.3 bracket, §3.2).
    pub fn steady_load_moment_row(&self, load_n: f64) -> [f64; 3] {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        [
            -load_n * ca,
            -load_n * sa,
            -load_n * self.profile_radius_m * (1.0 - ca),
        ]
    }

    /// The normal-approach row of a contact of linearised Hertz stiffness k (N/m):
    /// P′ − k[(w2 − ρφ) sin α − w3 cos α] = k Δ; returns the coefficients of (w2, w3, φ) on
    /// the left (coupling.md §2.1, §3.2).
    pub fn normal_approach_row(&self, stiffness_n_per_m: f64) -> [f64; 3] {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let k = stiffness_n_per_m;
        [-k * sa, k * ca, k * self.profile_radius_m * sa]
    }

    /// The lateral creepage from the rail's motion, ξ′y = −(s/V)[(w2 + zφ) cos α +
    /// (w3 + yφ) sin α]: coefficients of (w2, w3, φ) at Laplace variable s, speed V (m/s)
    /// (coupling.md §2.2, §3.2).
    pub fn lateral_creepage_row(&self, s: Complex64, speed_m_s: f64) -> [Complex64; 3] {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let (y, z) = (self.point.y_m, self.point.z_m);
        let f = -s / speed_m_s;
        [f * ca, f * sa, f * (z * ca + y * sa)]
    }
}

/// Coefficients of one quantity on the wheel's motion (v2, v3, β) at its reference point C
/// (`docs/model/wheel.md` §1): m/m, m/m, m/rad.
pub type WheelCoefficients = [f64; 3];

impl ContactPoint {
    /// The displacement (y, z_down) of the wheel material at this point for a wheel motion
    /// (v2, v3, β) at the reference point `reference` (C) fixed on the wheel:
    /// u^w = (v2 + β(z − z_C), v3 + β(y − y_C)), rows y and z_down, columns (v2, v3, β)
    /// (`wheel.md` §5.2; z positive up, the rotation rule of `conventions.md` §2).
    pub fn wheel_motion(&self, reference: &ProfilePoint) -> [WheelCoefficients; 2] {
        let dy = self.point.y_m - reference.y_m;
        let dz = self.point.z_m - reference.z_m;
        [[1.0, 0.0, dz], [0.0, 1.0, dy]]
    }

    /// t·u^w: the wheel material's displacement along the contact tangent t = (cos α, sin α)
    /// at this point, per (v2, v3, β) at `reference` (`wheel.md` §5.1–5.2). It enters the
    /// lateral creepage (ξ′y += (s/V) t·u^w) and the steady load's moment bracket
    /// (M′ += P0 t·u^w).
    pub fn wheel_tangential_row(&self, reference: &ProfilePoint) -> WheelCoefficients {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let u = self.wheel_motion(reference);
        [0, 1, 2].map(|k| ca * u[0][k] + sa * u[1][k])
    }

    /// n·u^w with n = (sin α, −cos α): the wheel material's displacement along the normal
    /// (towards the wheel), per (v2, v3, β) at `reference`. The normal approach row gains
    /// +k n·u^w on the left: P′ − k[(w2 − ρφ) sin α − w3 cos α − n·u^w] = kΔ (`wheel.md` §5).
    pub fn wheel_normal_row(&self, reference: &ProfilePoint) -> WheelCoefficients {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let u = self.wheel_motion(reference);
        [0, 1, 2].map(|k| sa * u[0][k] - ca * u[1][k])
    }

    /// The tilt of the steady force of this point on the rail per unit rotation of its normal
    /// (rad): (T, N, M at R) = τ(g_T, g_N, y g_N + z g_T) with g_T = −P0 cos α + Q_y0 sin α,
    /// g_N = −P0 sin α − Q_y0 cos α — the rigid rotation, in the sense of φ, of the steady rail
    /// load (T0, N0) = (−P0 sin α − Q_y0 cos α, P0 cos α − Q_y0 sin α) (`coupling.md` §2.3,
    /// `wheel.md` §5.2).
    pub fn force_tilt_rows(&self, load_n: f64, qy0_n: f64, force_tilt: f64) -> [f64; 3] {
        let (sa, ca) = self.point.alpha_rad.sin_cos();
        let gt = force_tilt * (-load_n * ca + qy0_n * sa);
        let gn = force_tilt * (-load_n * sa - qy0_n * ca);
        [gt, gn, gn * self.point.y_m + gt * self.point.z_m]
    }

    /// The loads on the wheel (F2, F3, M4 about `reference`) of the rail loads T′, N′ of this
    /// point: F2 = −T′, F3 = −N′, M4 = −[(y − y_C)N′ + (z − z_C)T′] — rows F2, F3, M4,
    /// columns (T′, N′) of this point (`wheel.md` §5.1–5.2).
    pub fn wheel_load_rows(&self, reference: &ProfilePoint) -> [[f64; 2]; 3] {
        let dy = self.point.y_m - reference.y_m;
        let dz = self.point.z_m - reference.z_m;
        [[-1.0, 0.0], [0.0, -1.0], [-dz, -dy]]
    }
}
