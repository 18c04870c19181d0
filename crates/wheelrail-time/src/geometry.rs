//! Exact circle–circle contact kinematics, normal Hertz law, creepage kinematics and the
//! loads on the rail (`docs/model/time_domain.md` §3.1–3.4).

use serde::{Deserialize, Serialize};
use wheelrail::geometry::hertz::Hertz;
use wheelrail::geometry::ConformalGeometry;
use wheelrail::Model;

use crate::creep::CreepInput;
use crate::error::Result;

/// Which centre distance sets the contact direction (time_domain.md §3.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum CentreDistance {
    /// Undeformed circles touching at C (distance d): linearisation = coupling.md §2.1.
    Undeformed,
    /// Overlapping circles (distance d + δ0): dθ larger by δ0/d.
    Overlap,
}

/// Steady, frequency-independent data of the contact (time_domain.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Conformity K (–).
    pub conformity: f64,
    /// Rail profile radius ρ (m).
    pub rho_m: f64,
    /// Wheel profile radius R′ = Kρ/(K − 1) (m).
    pub wheel_profile_radius_m: f64,
    /// d = R′ − ρ (m).
    pub centre_distance_m: f64,
    /// Steady contact location α (rad).
    pub alpha_rad: f64,
    /// Contact angle γ = λ + α (rad).
    pub gamma_rad: f64,
    /// Rolling radius R1 (m).
    pub wheel_radius_m: f64,
    /// Speed V (m/s).
    pub speed_m_s: f64,
    /// Steady load P0 (N).
    pub load_n: f64,
    /// Static approach δ0 (m).
    pub delta0_m: f64,
    /// Hertz constant C_H = P0/δ0^{3/2} (N/m^{3/2}).
    pub hertz_constant: f64,
    /// Hertz solution at P0 (semi-axes scale with P^{1/3}).
    pub hertz: Hertz,
    /// Steady creepages ξx0, ξy0 (–).
    pub creepage0: [f64; 2],
    /// Direction reference.
    pub centre_distance: CentreDistance,
}

/// Kinematic state of the contact for given rail displacement and ripple (§3.2–3.3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Contact angle a = α + θ_n on the rail profile (rad).
    pub a_rad: f64,
    /// θ (rad); ρθ is the migration across the wheel tread (m).
    pub theta_rad: f64,
    /// Normal approach δ (m).
    pub delta_m: f64,
    /// ∂δ/∂(w2, w3, φ).
    pub d_delta: [f64; 3],
    /// ∂a/∂(w2, w3, φ).
    pub d_a: [f64; 3],
    /// Contact point on the rail surface relative to the displaced R, spatial (y, z_up) (m).
    pub point_m: [f64; 2],
    /// ∂(point)/∂φ at fixed a (m/rad).
    pub d_point_dphi: [f64; 2],
}

impl Contact {
    /// From the deck (geometry and Hertz of the core).
    pub fn new(model: &Model, centre_distance: CentreDistance) -> Result<Self> {
        let op = &model.operating;
        let g = ConformalGeometry::new(op, &model.wheel, model.rail.profile_radius_m)?;
        let hertz = Hertz::solve(
            g.curvature_a_per_m,
            g.curvature_b_per_m,
            op.load_n,
            model.material.contact_modulus_pa(),
            op.hertz_compliance_factor,
        )?;
        let rho = model.rail.profile_radius_m;
        Ok(Contact {
            conformity: op.conformity,
            rho_m: rho,
            wheel_profile_radius_m: g.wheel_transverse_radius_m,
            centre_distance_m: g.wheel_transverse_radius_m - rho,
            alpha_rad: op.location_rad,
            gamma_rad: g.contact_angle_rad,
            wheel_radius_m: model.wheel.radius_m,
            speed_m_s: op.speed_m_s,
            load_n: op.load_n,
            delta0_m: hertz.delta0_m,
            hertz_constant: op.load_n / hertz.delta0_m.powf(1.5),
            hertz,
            creepage0: [op.creepage_longitudinal, op.creepage_lateral],
            centre_distance,
        })
    }

    /// P = C_H δ^{3/2} (δ > 0), 0 otherwise, and dP/dδ (§3.1).
    pub fn normal_force(&self, delta_m: f64) -> (f64, f64) {
        if delta_m > 0.0 {
            let s = delta_m.sqrt();
            (
                self.hertz_constant * delta_m * s,
                1.5 * self.hertz_constant * s,
            )
        } else {
            (0.0, 0.0)
        }
    }

    /// Hertz energy U = (2/5) C_H δ^{5/2} (J) (§4.3).
    pub fn hertz_energy_j(&self, delta_m: f64) -> f64 {
        if delta_m > 0.0 {
            0.4 * self.hertz_constant * delta_m.powf(2.5)
        } else {
            0.0
        }
    }

    /// Exact kinematics for rail displacement u = (w2, w3, φ) and ripple (Δ, ψ) (§3.2).
    /// The ripple moves the profile-circle centre by s = Δ n̂(α) + ρ[sin ψ t̂(α) +
    /// (1 − cos ψ) n̂(α)] in the rail's frame (a rigid rotation ψ about C, review D3), which
    /// the rail carries (translation and rotation φ).
    pub fn kinematics(&self, u: [f64; 3], delta_ripple_m: f64, psi_rad: f64) -> Kinematics {
        let (sa, ca) = self.alpha_rad.sin_cos();
        let rho = self.rho_m;
        let d = self.centre_distance_m;
        let (sp, cp) = psi_rad.sin_cos();
        // n̂(α) = (sin α, cos α), t̂(α) = (cos α, −sin α) in (y, z_up)
        let sy = delta_ripple_m * sa + rho * (sp * ca + (1.0 - cp) * sa);
        let sz = delta_ripple_m * ca + rho * (-sp * sa + (1.0 - cp) * ca);
        // ∂(rail-carried centre)/∂φ in (y, z_up): (−ρ + s_z, −s_y).
        let dphi = [-rho + sz, -sy];
        let dvy = u[0] + u[2] * dphi[0] + sy;
        let dvz = -u[1] + u[2] * dphi[1] + sz;
        let dref = match self.centre_distance {
            CentreDistance::Undeformed => d,
            CentreDistance::Overlap => d + self.delta0_m,
        };
        let vy = dref * sa + dvy;
        let vz = dref * ca + dvz;
        let norm = vy.hypot(vz);
        let a = vy.atan2(vz);
        let (s, c) = a.sin_cos();
        let delta = match self.centre_distance {
            CentreDistance::Undeformed => self.delta0_m + norm - d,
            CentreDistance::Overlap => norm - d,
        };
        // ∂Δv/∂u: columns w2 (1, 0), w3 (0, −1), φ (dphi).
        let d_delta = [s, -c, s * dphi[0] + c * dphi[1]];
        let d_a = [c / norm, s / norm, (c * dphi[0] - s * dphi[1]) / norm];
        let theta_n = a - self.alpha_rad;
        let k = self.conformity;
        // Contact point on the rail surface relative to the displaced R (spatial):
        // rotated centre + ρ n̂(a).
        let arm = [
            sy + u[2] * dphi[0] + rho * s,
            -rho + sz + u[2] * dphi[1] + rho * c,
        ];
        Kinematics {
            a_rad: a,
            theta_rad: theta_n * k / (k - 1.0),
            delta_m: delta,
            d_delta,
            d_a,
            point_m: arm,
            d_point_dphi: dphi,
        }
    }

    /// ∂δ/∂(Δ, ψ) at the kinematics `kin` and rail roll φ (for the ripple's power, §4.3):
    /// n̂(a)·(I + φJ) ∂s/∂(Δ, ψ), J(s_y, s_z) = (s_z, −s_y) the rail-carried rotation,
    /// ∂s/∂Δ = n̂(α), ∂s/∂ψ = ρ[cos ψ t̂(α) + sin ψ n̂(α)].
    pub fn d_delta_d_ripple(&self, kin: &Kinematics, phi_rad: f64, psi_rad: f64) -> [f64; 2] {
        let (sa, ca) = self.alpha_rad.sin_cos();
        let (sp, cp) = psi_rad.sin_cos();
        let (s, c) = kin.a_rad.sin_cos();
        let n_alpha = [sa, ca];
        let t_alpha = [ca, -sa];
        let ds_dpsi = [
            self.rho_m * (cp * t_alpha[0] + sp * n_alpha[0]),
            self.rho_m * (cp * t_alpha[1] + sp * n_alpha[1]),
        ];
        let carried = |d: [f64; 2]| [d[0] + phi_rad * d[1], d[1] - phi_rad * d[0]];
        let (a, b) = (carried(n_alpha), carried(ds_dpsi));
        [s * a[0] + c * a[1], s * b[0] + c * b[1]]
    }

    /// Lateral position of the contact on the rail head *material*, from the steady contact
    /// (m): ρ(a − α − φ + ψ), the arc on the profile between the steady point and the
    /// material point now in contact (time_domain.md §8.1, review D17): the profile turns
    /// with the rail's roll φ and with the ripple's rotation ψ about C.
    pub fn material_offset_m(&self, kin: &Kinematics, phi_rad: f64, psi_rad: f64) -> f64 {
        self.rho_m * (kin.a_rad - self.alpha_rad - phi_rad + psi_rad)
    }

    /// Creepages (ξx, ξy, ξs) and their derivatives ∂/∂θ_n (ξx, ξs) and ∂ξy/∂u̇ (§3.3),
    /// with the rail material velocity at the contact point along t̂(a).
    pub fn creepages(&self, kin: &Kinematics, rail_velocity: [f64; 3]) -> Creep {
        let g = self.gamma_rad;
        let tn = kin.a_rad - self.alpha_rad;
        let r1 = self.wheel_radius_m;
        let rp = self.wheel_profile_radius_m;
        let (sg, cg) = (g + tn).sin_cos();
        let xi_x = self.creepage0[0] - rp * (g.cos() - cg) / r1;
        let xi_s = sg / r1;
        let (s, c) = kin.a_rad.sin_cos();
        let [ay, az] = kin.point_m;
        let v = rail_velocity;
        let vt = (v[0] + v[2] * az) * c + (v[1] + v[2] * ay) * s;
        let vv = self.speed_m_s;
        Creep {
            xi: [xi_x, self.creepage0[1] - vt / vv, xi_s],
            d_theta_n: [-rp * sg / r1, 0.0, cg / r1],
            d_velocity: [-c / vv, -s / vv, -(az * c + ay * s) / vv],
            tangential_velocity_m_s: vt,
        }
    }

    /// Loads on the rail (T, N, M) at R from P, Q_y and the kinematics (§3.4).
    pub fn rail_loads(&self, p_n: f64, qy_n: f64, kin: &Kinematics) -> [f64; 3] {
        let (s, c) = kin.a_rad.sin_cos();
        let t = -p_n * s - qy_n * c;
        let n = p_n * c - qy_n * s;
        [t, n, t * kin.point_m[1] + n * kin.point_m[0]]
    }

    /// The geometric term of the power identity (time_domain.md §4.3, review D7): with the
    /// loads of §3.4 and the creepages of §3.3 the Q_y parts cancel exactly (the rail's
    /// power from Q_y is −Q_y v_t), and the small-angle carriage of the centre leaves
    /// P_drive − (W + P_rail + dU_H/dt) = −P φ φ̇ (cos a ∂c_y/∂φ − sin a ∂c_z/∂φ)
    /// = P φ φ̇ (ρ cos a − n̂(a)·s) (W), s the ripple's centre shift, for rail roll φ = `u[2]`
    /// and roll rate φ̇ = `u̇[2]`.
    pub fn geometric_power(
        &self,
        kin: &Kinematics,
        p_n: f64,
        u: [f64; 3],
        rail_velocity: [f64; 3],
    ) -> f64 {
        let (s, c) = kin.a_rad.sin_cos();
        let [dy, dz] = kin.d_point_dphi;
        -p_n * u[2] * rail_velocity[2] * (c * dy - s * dz)
    }

    /// Semi-axes (a, b) at load P (N) by Hertz scaling (§3.1).
    pub fn semi_axes(&self, p_n: f64) -> (f64, f64) {
        let s = (p_n / self.load_n).cbrt();
        (self.hertz.a_m * s, self.hertz.b_m * s)
    }

    /// The creep law's input at normal force P (N) and creepages ξ: the semi-axes by Hertz
    /// scaling (§3.1), (0, 0) out of contact (P ≤ 0) (time_domain.md §3.3, §3.5).
    pub fn creep_input(&self, p_n: f64, xi: [f64; 3]) -> CreepInput {
        let (a, b) = if p_n > 0.0 {
            self.semi_axes(p_n)
        } else {
            (0.0, 0.0)
        };
        CreepInput {
            xi,
            load_n: p_n,
            semi_axes_m: [a, b],
        }
    }
}

/// Creepages and their kinematic derivatives (time_domain.md §3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Creep {
    /// (ξx, ξy, ξs) (–, –, 1/m).
    pub xi: [f64; 3],
    /// ∂(ξx, ξy, ξs)/∂θ_n.
    pub d_theta_n: [f64; 3],
    /// ∂ξy/∂(ẇ2, ẇ3, φ̇) (s/m, s/m, s).
    pub d_velocity: [f64; 3],
    /// Rail material velocity at the contact along t̂(a) (m/s).
    pub tangential_velocity_m_s: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ripple_rotation_moves_the_centre_towards_the_contact() {
        // review D3: exact δ − δ0 from ψ alone, the reviewer's independent values (K = 51,
        // undeformed reference), to 1e-6 relative.
        let c = Contact::new(&Model::reference(), CentreDistance::Undeformed).unwrap();
        for (psi, want) in [
            (1e-3, 5.861265e-6),
            (3.27e-4, 6.270958e-7),
            (1e-2, 5.532276e-4),
        ] {
            let k = c.kinematics([0.0; 3], 0.0, psi);
            let got = k.delta_m - c.delta0_m;
            assert!(
                (got / want - 1.0).abs() < 1e-6,
                "ψ = {psi}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn power_identity_holds_with_the_geometric_terms() {
        // time_domain.md §4.3 (review D7): at random states, −Q_y v_t + P ṙ_rough − F·u̇ −
        // P δ̇ (δ̇ by central differences of the exact kinematics along the motion) equals
        // the geometric power, to 1e-7 of P|δ̇| + |F·u̇|.
        let c = Contact::new(&Model::reference(), CentreDistance::Undeformed).unwrap();
        let mut rng = crate::roughness::SplitMix64(3);
        let mut r = |s: f64| s * (2.0 * rng.next_f64() - 1.0);
        for _ in 0..200 {
            let u = [r(2e-4), r(2e-4), r(2e-3)];
            let ud = [r(0.05), r(0.05), r(0.5)];
            let (d, psi) = (r(2e-5), r(3e-3));
            let (dd, dpsi) = (r(0.5), r(50.0));
            let qy = r(2e4);
            let kin = c.kinematics(u, d, psi);
            let (p, _) = c.normal_force(kin.delta_m);
            let vt = c.creepages(&kin, ud).tangential_velocity_m_s;
            let f = c.rail_loads(p, qy, &kin);
            let fu = f[0] * ud[0] + f[1] * ud[1] + f[2] * ud[2];
            let g = c.d_delta_d_ripple(&kin, u[2], psi);
            let rdot = g[0] * dd + g[1] * dpsi;
            // five-point central differences (error O(ε⁴)): δ turns fast with ψ (ρ ≫ d), so
            // the three-point rule's ε² f‴ is 1e-3 at ε = 1e-5; roundoff ≈ 1e-16 d/ε.
            let eps = 1e-6;
            let d5 = |f: &dyn Fn(f64) -> f64| {
                (8.0 * (f(eps) - f(-eps)) - (f(2.0 * eps) - f(-2.0 * eps))) / (12.0 * eps)
            };
            let ddelta = d5(&|e: f64| {
                let uu = [0, 1, 2].map(|i| u[i] + e * ud[i]);
                c.kinematics(uu, d + e * dd, psi + e * dpsi).delta_m
            });
            // the ripple rate alone, also by differences: checks d_delta_d_ripple
            let rd = d5(&|e: f64| c.kinematics(u, d + e * dd, psi + e * dpsi).delta_m);
            assert!(
                (rd - rdot).abs() <= 1e-7 * rd.abs().max(1e-9),
                "{rd} vs {rdot}"
            );
            let res = -qy * vt + p * rdot - fu - p * ddelta;
            let geo = c.geometric_power(&kin, p, u, ud);
            let scale = (p * ddelta).abs() + fu.abs();
            assert!(
                (res - geo).abs() <= 1e-7 * scale,
                "{res} vs {geo} (scale {scale})"
            );
        }
    }

    #[test]
    fn linearisation_is_coupling_md_rows_3_and_4() {
        // θ − K[(w2/ρ − φ)cos α + (w3/ρ) sin α] = Kψ, δ′ = (w2 − ρφ) sin α − w3 cos α + Δ
        // (coupling.md §2.1), by central differences of the exact kinematics.
        let c = Contact::new(&Model::reference(), CentreDistance::Undeformed).unwrap();
        let (sa, ca) = c.alpha_rad.sin_cos();
        let (k, rho) = (c.conformity, c.rho_m);
        let h = 1e-9;
        let base = c.kinematics([0.0; 3], 0.0, 0.0);
        assert!((base.delta_m - c.delta0_m).abs() < 1e-18);
        assert!((base.a_rad - c.alpha_rad).abs() < 1e-15);
        let expect_theta = [k * ca / rho, k * sa / rho, -k * ca];
        let expect_delta = [sa, -ca, -rho * sa];
        for j in 0..3 {
            let mut up = [0.0; 3];
            up[j] = h;
            let mut um = [0.0; 3];
            um[j] = -h;
            let (kp, km) = (c.kinematics(up, 0.0, 0.0), c.kinematics(um, 0.0, 0.0));
            let dth = (kp.theta_rad - km.theta_rad) / (2.0 * h);
            let dde = (kp.delta_m - km.delta_m) / (2.0 * h);
            assert!((dth - expect_theta[j]).abs() < 1e-6 * expect_theta[j].abs().max(1.0));
            assert!((dde - expect_delta[j]).abs() < 1e-6);
        }
        let kp = c.kinematics([0.0; 3], 0.0, 1e-9);
        assert!(((kp.theta_rad / 1e-9) - k).abs() < 1e-5 * k);
        let kp = c.kinematics([0.0; 3], 1e-9, 0.0);
        assert!(((kp.delta_m - c.delta0_m) / 1e-9 - 1.0).abs() < 1e-6);
    }
}
