//! The single-point closed loop A(s)·x = b (`docs/model/coupling.md` §2).
//!
//! Unknowns x = [w2, w3, φ, θ, P′, Q′x, Q′y, M′z] (m, m, rad, rad, N, N, N, N m).
//! Rows 0–2: rail, [w2, w3, φ] = H_R·[T′, N′, M′]; row 3: contact-point kinematics; row 4:
//! Hertz normal approach; rows 5–7: the linearised contact law. The default assembly is
//! the corrected one of `shared/model/README.md` ("Corrections" item 1), invariant under a
//! rigid roll of the rail about the profile centre; [`CouplingForm::TrackLiteral`] is
//! track.md §5.5 verbatim.

use num_complex::Complex64;

use crate::contact::{LinearisedLaw, SteadyForces};
use crate::numerics::linalg::{mat_vec, solve_identity_tail};
use crate::params::{CouplingForm, CouplingOptions};
use crate::{Error, Result};

/// Number of unknowns of the single-point loop.
pub const N: usize = 8;

/// Index of each unknown in x.
pub mod idx {
    /// Lateral rail displacement w2 (m).
    pub const W2: usize = 0;
    /// Vertical rail displacement w3 (m, + down).
    pub const W3: usize = 1;
    /// Rail rotation φ (rad).
    pub const PHI: usize = 2;
    /// Contact-angle change θ (rad); rθ is the lateral contact migration.
    pub const THETA: usize = 3;
    /// Normal-force fluctuation P′ (N).
    pub const P: usize = 4;
    /// Longitudinal creep-force fluctuation Q′x (N, on the wheel).
    pub const QX: usize = 5;
    /// Lateral creep-force fluctuation Q′y (N, on the wheel).
    pub const QY: usize = 6;
    /// Spin-moment fluctuation M′z (N m, on the wheel).
    pub const MZ: usize = 7;
}

const Z: Complex64 = Complex64::new(0.0, 0.0);

fn re(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

/// Frequency-independent data of the single-point loop: geometry, steady state, Hertz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinglePoint {
    /// Conformity factor K (–).
    pub conformity: f64,
    /// Rail profile radius ρ (m).
    pub profile_radius_m: f64,
    /// Contact location α (rad).
    pub location_rad: f64,
    /// Contact angle γ = λ + α (rad).
    pub contact_angle_rad: f64,
    /// Wheel rolling radius R1 (m).
    pub wheel_radius_m: f64,
    /// Speed V (m/s).
    pub speed_m_s: f64,
    /// Steady normal load P0 (N).
    pub load_n: f64,
    /// Linearised Hertz stiffness k_H (N/m).
    pub hertz_stiffness_n_per_m: f64,
    /// Steady creep forces on the wheel.
    pub steady: SteadyForces,
    /// Steady creepages ξx0 (–), ξy0 (–), ξs0 (1/m).
    pub creepage: [f64; 3],
    /// Assembly options.
    pub options: CouplingOptions,
    /// Lock the contact point on the wheel (θ ≡ 0: row 3 becomes θ = 0). Not a physical
    /// option of the conformal model; it is the limit in which the single point and the
    /// two-point model with coincident points must agree (coupling.md §3.4).
    pub fixed_contact: bool,
}

/// The frequency-independent parts of the loop's linear maps: the rail-load map L_f and
/// the creepage map Ξ(s) = Ξ0 + s·Ξ1 (coupling.md §2.2–2.3). Computed once per case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Maps {
    /// L_f (3×8): [T′, N′, M′] = L_f·x.
    pub load: [[Complex64; N]; 3],
    /// Ξ0 (3×8), the part of Ξ independent of s.
    pub creep0: [[Complex64; N]; 3],
    /// Ξ1 (3×8), the coefficient of s.
    pub creep1: [[Complex64; N]; 3],
}

/// Columns of x on which the rail loads can depend (L_f is zero for Q′x and M′z: the
/// point receptance at R ignores longitudinal force and spin moment, coupling.md §1).
const LOAD_COLS: [usize; 6] = [idx::W2, idx::W3, idx::PHI, idx::THETA, idx::P, idx::QY];
/// Columns of x on which the creepages depend (rail motion and θ only, coupling.md §2.2).
const CREEP_COLS: [usize; 4] = [idx::W2, idx::W3, idx::PHI, idx::THETA];

impl Maps {
    fn creep(&self, s: Complex64) -> [[Complex64; N]; 3] {
        let mut m = self.creep0;
        for (row, r1) in m.iter_mut().zip(self.creep1.iter()) {
            for j in CREEP_COLS {
                row[j] += s * r1[j];
            }
        }
        m
    }

    /// The sparsity the fast loops rely on: no load on Q′x, M′z; no creepage from P′, Q′.
    fn has_structure(&self) -> bool {
        let z = |v: &Complex64| *v == Z;
        self.load
            .iter()
            .all(|r| (0..N).filter(|j| !LOAD_COLS.contains(j)).all(|j| z(&r[j])))
            && [&self.creep0, &self.creep1].iter().all(|m| {
                m.iter()
                    .all(|r| (0..N).filter(|j| !CREEP_COLS.contains(j)).all(|j| z(&r[j])))
            })
    }
}

/// A ripple input (complex amplitudes; phases relative to the input).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Input {
    /// Normal ripple Δ at C (m).
    pub displacement_m: Complex64,
    /// Transverse ripple rotation ψ (rad).
    pub rotation_rad: Complex64,
}

/// All outputs of one solve, complex amplitudes (conventions.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// The unknowns x (see [`idx`]).
    pub x: [Complex64; N],
    /// Lateral contact migration rθ (m).
    pub r_theta_m: Complex64,
    /// Creepage fluctuations ξ′x (–), ξ′y (–), ξ′s (1/m).
    pub creepage: [Complex64; 3],
    /// Loads on the rail at R: T′ (N), N′ (N), M′ (N m).
    pub rail_load: [Complex64; 3],
    /// The six terms of W′ (W), conventions.md §3 and coupling.md §4, in the order
    /// −V Q_x0 ξ′x, −V Q′x ξx0, −V Q_y0 ξ′y, −V Q′y ξy0, −V M_z0 ξ′s, −V M′z ξs0.
    pub w_terms: [Complex64; 6],
    /// W′ = sum of the six terms (W).
    pub w_w: Complex64,
}

impl SinglePoint {
    fn theta_n_over_theta(&self) -> f64 {
        (self.conformity - 1.0) / self.conformity
    }

    /// The rail-load map L_f (3×8): [T′, N′, M′] = L_f·x (coupling.md §2.3).
    pub fn load_map(&self) -> [[Complex64; N]; 3] {
        let (sa, ca) = self.location_rad.sin_cos();
        let rho = self.profile_radius_m;
        let p0 = self.load_n;
        let qy0 = self.steady.qy0_n;
        let tau = self.options.force_tilt;
        let mut l = [[Z; N]; 3];
        match self.options.form {
            CouplingForm::Corrected => {
                let tn = self.theta_n_over_theta();
                let y0 = rho * sa;
                let z0 = -rho * (1.0 - ca);
                // T′ and N′
                l[0][idx::P] = re(-sa);
                l[0][idx::QY] = re(-ca);
                l[0][idx::THETA] = re(tau * (-p0 * ca + qy0 * sa) * tn);
                l[1][idx::P] = re(ca);
                l[1][idx::QY] = re(-sa);
                l[1][idx::THETA] = re(tau * (-p0 * sa - qy0 * ca) * tn);
                // M′ = y0 N′ + z0 T′ + P0 [ρθ − w2 cos α − w3 sin α − ρ(1 − cos α) φ]
                for j in 0..N {
                    l[2][j] = l[1][j] * y0 + l[0][j] * z0;
                }
                l[2][idx::THETA] += re(p0 * rho);
                l[2][idx::W2] += re(-p0 * ca);
                l[2][idx::W3] += re(-p0 * sa);
                l[2][idx::PHI] += re(-p0 * rho * (1.0 - ca));
            }
            CouplingForm::TrackLiteral => {
                // track.md §5.4 verbatim (θ in place of θ_n; no −P0 w2 terms).
                let y0 = rho * sa;
                let n0 = p0 * ca - qy0 * sa;
                let t0 = -p0 * sa - qy0 * ca;
                l[0][idx::P] = re(-sa);
                l[0][idx::QY] = re(-ca);
                l[0][idx::THETA] = re(tau * (-p0 * ca + qy0 * sa));
                l[1][idx::P] = re(ca);
                l[1][idx::QY] = re(-sa);
                l[1][idx::THETA] = re(tau * (-p0 * sa - qy0 * ca));
                for j in 0..N {
                    l[2][j] = l[1][j] * y0;
                }
                l[2][idx::THETA] += re(n0 * rho * ca + tau * t0 * rho * sa);
            }
        }
        l
    }

    /// The creepage map Ξ (3×8): [ξ′x, ξ′y, ξ′s] = Ξ(s)·x, with s the Laplace variable
    /// (s = iω on the frequency axis; coupling.md §2.2).
    pub fn creepage_map(&self, s: Complex64) -> [[Complex64; N]; 3] {
        let (sa, ca) = self.location_rad.sin_cos();
        let (sg, cg) = self.contact_angle_rad.sin_cos();
        let rho = self.profile_radius_m;
        let r1 = self.wheel_radius_m;
        let v = self.speed_m_s;
        let y0 = rho * sa;
        let mut m = [[Z; N]; 3];
        match self.options.form {
            CouplingForm::Corrected => {
                let z0 = -rho * (1.0 - ca);
                m[0][idx::THETA] = re(-rho * sg / r1);
                let f = -s / v;
                m[1][idx::W2] = f * ca;
                m[1][idx::W3] = f * sa;
                m[1][idx::PHI] = f * (z0 * ca + y0 * sa);
                m[2][idx::THETA] = re(cg / r1 * self.theta_n_over_theta());
            }
            CouplingForm::TrackLiteral => {
                let rp = self.conformity * rho / (self.conformity - 1.0);
                m[0][idx::THETA] = re(-rp / r1 * sg);
                let f = -s / v;
                m[1][idx::W2] = f * ca;
                m[1][idx::W3] = f * sa;
                m[1][idx::PHI] = f * (y0 * sa);
                m[2][idx::THETA] = re(cg / r1);
            }
        }
        m
    }

    /// The frequency-independent maps of this loop (compute once, reuse per frequency).
    pub fn maps(&self) -> Maps {
        let zero = Complex64::new(0.0, 0.0);
        let one = Complex64::new(1.0, 0.0);
        let c0 = self.creepage_map(zero);
        let c1 = self.creepage_map(one);
        let mut creep1 = c1;
        for (r1, r0) in creep1.iter_mut().zip(c0.iter()) {
            for (v1, v0) in r1.iter_mut().zip(r0.iter()) {
                *v1 -= v0;
            }
        }
        Maps {
            load: self.load_map(),
            creep0: c0,
            creep1,
        }
    }

    /// The system matrix A(s) for rail receptance `h_r` (3×3, w2 w3 φ ← T N M, at R) and
    /// contact law `law`, both evaluated at the same s (coupling.md §2.4).
    pub fn system(
        &self,
        s: Complex64,
        h_r: &[[Complex64; 3]; 3],
        law: &LinearisedLaw,
    ) -> [[Complex64; N]; N] {
        self.system_with(&self.maps(), s, h_r, law)
    }

    /// [`SinglePoint::system`] with precomputed [`Maps`].
    pub fn system_with(
        &self,
        maps: &Maps,
        s: Complex64,
        h_r: &[[Complex64; 3]; 3],
        law: &LinearisedLaw,
    ) -> [[Complex64; N]; N] {
        let (sa, ca) = self.location_rad.sin_cos();
        let rho = self.profile_radius_m;
        let k = self.conformity;
        let kh = self.hertz_stiffness_n_per_m;
        let lf = &maps.load;
        let xi = maps.creep(s);
        debug_assert!(maps.has_structure());
        let mut a = [[Z; N]; N];
        // rows 0–2: u − H_R L_f x = 0 (L_f is zero in the Q′x and M′z columns)
        for i in 0..3 {
            a[i][i] = re(1.0);
            for j in LOAD_COLS {
                let mut acc = Z;
                for (kk, lrow) in lf.iter().enumerate() {
                    acc += h_r[i][kk] * lrow[j];
                }
                a[i][j] -= acc;
            }
        }
        // row 3: θ − K[(w2/ρ − φ) cos α + (w3/ρ) sin α] = K ψ
        a[3][idx::THETA] = re(1.0);
        if !self.fixed_contact {
            a[3][idx::W2] = re(-k * ca / rho);
            a[3][idx::W3] = re(-k * sa / rho);
            a[3][idx::PHI] = re(k * ca);
        }
        // row 4: P′ − k_H[(w2 − ρφ) sin α − w3 cos α] = k_H Δ
        a[4][idx::P] = re(1.0);
        a[4][idx::W2] = re(-kh * sa);
        a[4][idx::PHI] = re(kh * rho * sa);
        a[4][idx::W3] = re(kh * ca);
        // rows 5–7: Q′ − S Ξ x − p P′ = 0 (Ξ acts on w2, w3, φ, θ only)
        for i in 0..3 {
            a[5 + i][5 + i] = re(1.0);
            for j in CREEP_COLS {
                let mut acc = Z;
                for (c, xrow) in xi.iter().enumerate() {
                    acc += law.s_matrix[i][c] * xrow[j];
                }
                a[5 + i][j] -= acc;
            }
            a[5 + i][idx::P] -= law.load_term[i];
        }
        a
    }

    /// The right-hand side b = [0, 0, 0, Kψ, k_H Δ, 0, 0, 0].
    pub fn rhs(&self, input: &Input) -> [Complex64; N] {
        let mut b = [Z; N];
        if !self.fixed_contact {
            b[3] = input.rotation_rad * self.conformity;
        }
        b[4] = input.displacement_m * self.hertz_stiffness_n_per_m;
        b
    }

    /// Solve at frequency `freq_hz` for each input (one factorisation, many right-hand sides).
    pub fn solve(
        &self,
        freq_hz: f64,
        h_r: &[[Complex64; 3]; 3],
        law: &LinearisedLaw,
        inputs: &[Input],
    ) -> Result<Vec<Response>> {
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let maps = self.maps();
        let a = self.system_with(&maps, s, h_r, law);
        // Rows 5–7 are the explicit law (identity on Q′): solve the 5×5 Schur complement.
        let rhs: Vec<[Complex64; 5]> = inputs
            .iter()
            .map(|inp| {
                let b = self.rhs(inp);
                [b[0], b[1], b[2], b[3], b[4]]
            })
            .collect();
        let xs = solve_identity_tail::<N, 5>(&a, &rhs).ok_or(Error::Singular {
            what: "single-point closed loop",
            freq_hz,
        })?;
        Ok(xs
            .into_iter()
            .map(|x| self.response_with(&maps, s, x))
            .collect())
    }

    /// Solve at `freq_hz` for a fixed number of inputs, without allocation, with
    /// precomputed [`Maps`] (the fast path of sweeps; same results as [`SinglePoint::solve`]).
    pub fn solve_n<const M: usize>(
        &self,
        maps: &Maps,
        freq_hz: f64,
        h_r: &[[Complex64; 3]; 3],
        law: &LinearisedLaw,
        inputs: &[Input; M],
    ) -> Result<[Response; M]> {
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let a = self.system_with(maps, s, h_r, law);
        let rhs = inputs.map(|inp| {
            let b = self.rhs(&inp);
            [b[0], b[1], b[2], b[3], b[4]]
        });
        let xs = crate::numerics::linalg::solve_identity_tail_n::<N, 5, M>(&a, &rhs).ok_or(
            Error::Singular {
                what: "single-point closed loop",
                freq_hz,
            },
        )?;
        Ok(xs.map(|x| self.response_with(maps, s, x)))
    }

    /// Derived outputs of a solution x at s (coupling.md §2.5, §4).
    pub fn response(&self, s: Complex64, x: [Complex64; N]) -> Response {
        self.response_with(&self.maps(), s, x)
    }

    /// [`SinglePoint::response`] with precomputed [`Maps`].
    pub fn response_with(&self, maps: &Maps, s: Complex64, x: [Complex64; N]) -> Response {
        let xi = maps.creep(s);
        let lf = &maps.load;
        let creepage = [0, 1, 2].map(|i| CREEP_COLS.iter().map(|&j| xi[i][j] * x[j]).sum());
        let rail_load = [0, 1, 2].map(|i| LOAD_COLS.iter().map(|&j| lf[i][j] * x[j]).sum());
        let v = self.speed_m_s;
        let [xx0, xy0, xs0] = self.creepage;
        let st = &self.steady;
        let w_terms = [
            creepage[0] * (-v * st.qx0_n),
            x[idx::QX] * (-v * xx0),
            creepage[1] * (-v * st.qy0_n),
            x[idx::QY] * (-v * xy0),
            creepage[2] * (-v * st.mz0_nm),
            x[idx::MZ] * (-v * xs0),
        ];
        Response {
            x,
            r_theta_m: x[idx::THETA] * self.profile_radius_m,
            creepage,
            rail_load,
            w_terms,
            w_w: w_terms.iter().sum(),
        }
    }

    /// Residual ‖A x − b‖∞ of a response (a diagnostic for tests).
    pub fn residual(
        &self,
        freq_hz: f64,
        h_r: &[[Complex64; 3]; 3],
        law: &LinearisedLaw,
        input: &Input,
        r: &Response,
    ) -> f64 {
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let a = self.system(s, h_r, law);
        let ax = mat_vec(&a, &r.x);
        let b = self.rhs(input);
        ax.iter()
            .zip(b.iter())
            .map(|(u, v)| (u - v).norm())
            .fold(0.0, f64::max)
    }
}
