//! Waveguide system (full or reduced), its free waves at a given frequency (linear in k²),
//! the wave-superposition receptance and the direct k-integral (section_fe.md §3.3–3.5).

use faer::Mat;
use num_complex::Complex64 as C64;

use super::assembly::WaveguideMatrices;
use super::foundation::Foundation;
use crate::error::{FeError, Result};
use crate::linalg::{complex_eig, complex_eigvals, complex_solve, spd_solve, sym_gen_eig};

/// Relative |Im k| / Re k below which an undamped wave is taken as propagating and outgoing
/// (the rule of `track.md` §2.2).
pub const REAL_ROOT_TOLERANCE: f64 = 1e-11;

/// A waveguide system in the a/b split of section_fe.md §3.1, with the three railhead
/// load/observation vectors (columns t_T, t_N, g on b, §4.2–4.3). Either the full FE system or
/// its projection on a reduced basis (§3.4).
#[derive(Debug, Clone)]
pub struct WaveguideSystem {
    /// The matrices.
    pub m: WaveguideMatrices,
    /// Load/observation vectors on b (n_b × 3): lateral T, vertical N (down), couple M.
    pub loads: Mat<f64>,
}

/// One free wave at a given frequency (section_fe.md §3.3): wavenumber with Im k ≤ 0 and the
/// shape in the system's coordinates (a part already multiplied by k).
#[derive(Debug, Clone)]
pub struct Wave {
    /// Wavenumber k (1/m), Im k < 0 (or real and outgoing when undamped).
    pub k: C64,
    /// Axial part ũ_x (a DOFs).
    pub u_a: Vec<C64>,
    /// In-plane part (u_y, u_z) (b DOFs).
    pub u_b: Vec<C64>,
    /// The residue denominator u_nᵀ Z′(k_n) u_n (N) (section_fe.md §3.5).
    pub denominator: C64,
}

/// Decaying root of λ = k²: principal square root, sign chosen so that Im k < 0, with the
/// round-off rule of `track.md` §2.2 for undamped waves (section_fe.md §3.3).
pub fn decaying_root(lambda: C64) -> C64 {
    let k = lambda.sqrt();
    if k.im.abs() <= REAL_ROOT_TOLERANCE * k.re.abs() {
        C64::new(k.re.abs(), -k.im.abs())
    } else if k.im > 0.0 {
        -k
    } else {
        k
    }
}

fn matmul(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    a * b
}

/// Precomputed real matrices for the per-frequency λ-eigenproblem (section_fe.md §3.3):
/// E(ω) = P0 + (ω²/c) PM − (1/c)[α_y Py + α_z Pz − β (Gb q) qᵀ], c = 1 + iη_r.
#[derive(Debug, Clone)]
pub struct WaveSolver {
    n_a: usize,
    n_b: usize,
    p0: Mat<f64>,
    pm: Mat<f64>,
    py: Mat<f64>,
    pz: Mat<f64>,
    gq: Vec<f64>,
    q: Vec<f64>,
    c_ab: Mat<f64>,
    k2_aa: Mat<f64>,
    k2_bb: Mat<f64>,
    loads: Mat<f64>,
}

impl WaveguideSystem {
    /// Project on a reduced basis Φ_a (n_a × m_a), Φ_b (n_b × m_b) (section_fe.md §3.4).
    pub fn reduce(&self, phi_a: &Mat<f64>, phi_b: &Mat<f64>) -> Self {
        let pa = |x: &Mat<f64>| phi_a.transpose() * x * phi_a;
        let pb = |x: &Mat<f64>| phi_b.transpose() * x * phi_b;
        let q = Mat::<f64>::from_fn(self.m.n_b(), 1, |i, _| self.m.pad_q[i]);
        let qr = phi_b.transpose() * &q;
        Self {
            m: WaveguideMatrices {
                k0_aa: pa(&self.m.k0_aa),
                k0_bb: pb(&self.m.k0_bb),
                k2_aa: pa(&self.m.k2_aa),
                k2_bb: pb(&self.m.k2_bb),
                c_ab: phi_a.transpose() * &self.m.c_ab * phi_b,
                m_aa: pa(&self.m.m_aa),
                m_bb: pb(&self.m.m_bb),
                pad_y: pb(&self.m.pad_y),
                pad_z: pb(&self.m.pad_z),
                pad_q: (0..qr.nrows()).map(|i| qr[(i, 0)]).collect(),
            },
            loads: phi_b.transpose() * &self.loads,
        }
    }

    /// Real stiffness K̃(k) (a then b) with the dispersion support (pads on a rigid sleeper,
    /// section_fe.md §3.3) and the mass, both n × n.
    pub fn real_k_matrices(&self, k: f64, support: Option<&Foundation>) -> (Mat<f64>, Mat<f64>) {
        let (na, nb) = (self.m.n_a(), self.m.n_b());
        let n = na + nb;
        let (ay, az) = support.map_or((0.0, 0.0), |f| f.pad_per_area_static());
        let mm = &self.m;
        let kk = Mat::<f64>::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => mm.k0_aa[(i, j)] + k * k * mm.k2_aa[(i, j)],
            (true, false) => k * mm.c_ab[(i, j - na)],
            (false, true) => k * mm.c_ab[(j, i - na)],
            (false, false) => {
                let (p, r) = (i - na, j - na);
                mm.k0_bb[(p, r)]
                    + k * k * mm.k2_bb[(p, r)]
                    + ay * mm.pad_y[(p, r)]
                    + az * mm.pad_z[(p, r)]
            }
        });
        let m = Mat::<f64>::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => mm.m_aa[(i, j)],
            (false, false) => mm.m_bb[(i - na, j - na)],
            _ => 0.0,
        });
        (kk, m)
    }

    /// Undamped dispersion at real k: natural frequencies (Hz, ascending) and M-orthonormal
    /// shapes (columns, a then b) (section_fe.md §3.3).
    pub fn modes_at_k(&self, k: f64, support: Option<&Foundation>) -> Result<(Vec<f64>, Mat<f64>)> {
        let (kk, m) = self.real_k_matrices(k, support);
        let (vals, vecs) = sym_gen_eig(&kk, &m, "waveguide mass matrix")?;
        let f = vals
            .iter()
            .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        Ok((f, vecs))
    }

    /// Precompute the per-frequency solver (section_fe.md §3.3).
    pub fn solver(&self) -> Result<WaveSolver> {
        let (na, nb) = (self.m.n_a(), self.m.n_b());
        let n = na + nb;
        let mut ga = Mat::<f64>::identity(na, na);
        spd_solve(&self.m.k2_aa, &mut ga, "K2 (axial block)")?;
        let mut gb = Mat::<f64>::identity(nb, nb);
        spd_solve(&self.m.k2_bb, &mut gb, "K2 (in-plane block)")?;
        let h = matmul(&matmul(&gb, &self.m.c_ab.transpose().to_owned()), &ga);
        let ga_k0 = matmul(&ga, &self.m.k0_aa);
        let ga_c = matmul(&ga, &self.m.c_ab);
        let h_k0 = matmul(&h, &self.m.k0_aa);
        let h_c = matmul(&h, &self.m.c_ab);
        let gb_k0 = matmul(&gb, &self.m.k0_bb);
        let ga_m = matmul(&ga, &self.m.m_aa);
        let h_m = matmul(&h, &self.m.m_aa);
        let gb_m = matmul(&gb, &self.m.m_bb);
        let gb_py = matmul(&gb, &self.m.pad_y);
        let gb_pz = matmul(&gb, &self.m.pad_z);
        let p0 = Mat::<f64>::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => -ga_k0[(i, j)],
            (true, false) => -ga_c[(i, j - na)],
            (false, true) => h_k0[(i - na, j)],
            (false, false) => h_c[(i - na, j - na)] - gb_k0[(i - na, j - na)],
        });
        let pm = Mat::<f64>::from_fn(n, n, |i, j| match (i < na, j < na) {
            (true, true) => ga_m[(i, j)],
            (true, false) => 0.0,
            (false, true) => -h_m[(i - na, j)],
            (false, false) => gb_m[(i - na, j - na)],
        });
        let gq: Vec<f64> = (0..nb)
            .map(|i| (0..nb).map(|j| gb[(i, j)] * self.m.pad_q[j]).sum())
            .collect();
        Ok(WaveSolver {
            n_a: na,
            n_b: nb,
            p0,
            pm,
            py: gb_py,
            pz: gb_pz,
            gq,
            q: self.m.pad_q.clone(),
            c_ab: self.m.c_ab.clone(),
            k2_aa: self.m.k2_aa.clone(),
            k2_bb: self.m.k2_bb.clone(),
            loads: self.loads.clone(),
        })
    }

    /// The dynamic stiffness Z(k, ω) in the real-symmetric form (a then b), complex
    /// (section_fe.md §3.3), for the k-integral check.
    pub fn dynamic_stiffness(
        &self,
        k: f64,
        omega: f64,
        eta: f64,
        f: Option<&Foundation>,
    ) -> Result<Mat<C64>> {
        let (na, nb) = (self.m.n_a(), self.m.n_b());
        let c = C64::new(1.0, eta);
        let w2 = omega * omega;
        let kf = match f {
            Some(f) => Some(f.coefficients(omega)?),
            None => None,
        };
        let mm = &self.m;
        Ok(Mat::<C64>::from_fn(na + nb, na + nb, |i, j| {
            match (i < na, j < na) {
                (true, true) => {
                    c * (mm.k0_aa[(i, j)] + k * k * mm.k2_aa[(i, j)]) - w2 * mm.m_aa[(i, j)]
                }
                (true, false) => c * k * mm.c_ab[(i, j - na)],
                (false, true) => c * k * mm.c_ab[(j, i - na)],
                (false, false) => {
                    let (p, r) = (i - na, j - na);
                    let mut z =
                        c * (mm.k0_bb[(p, r)] + k * k * mm.k2_bb[(p, r)]) - w2 * mm.m_bb[(p, r)];
                    if let Some((ay, az, beta)) = kf {
                        z += ay * mm.pad_y[(p, r)] + az * mm.pad_z[(p, r)]
                            - beta * mm.pad_q[p] * mm.pad_q[r];
                    }
                    z
                }
            }
        }))
    }

    /// The railhead receptance by the direct k-integral (1/π)∫₀^∞ P(k) Lᵀ Z(k)⁻¹ L dk with the
    /// patch factor P(k) = sin(k a_x)/(k a_x) (section_fe.md §3.5, §4.2): composite Gauss–Legendre
    /// with 8 points per panel on the segments `(k_lo, k_hi, n_panels)` (1/m); the tail beyond the
    /// last segment is neglected. An independent check of the wave sum (no eigenvalues involved).
    pub fn receptance_k_integral(
        &self,
        freq_hz: f64,
        eta: f64,
        f: Option<&Foundation>,
        a_x_m: f64,
        segments: &[(f64, f64, usize)],
    ) -> Result<[[C64; 3]; 3]> {
        const GL8: [(f64, f64); 8] = [
            (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
            (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
            (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
            (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
            (0.183_434_642_495_649_8, 0.362_683_783_378_362),
            (0.525_532_409_916_329, 0.313_706_645_877_887_3),
            (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
            (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
        ];
        let omega = 2.0 * std::f64::consts::PI * freq_hz;
        let na = self.m.n_a();
        let n = na + self.m.n_b();
        let mut h = [[C64::new(0.0, 0.0); 3]; 3];
        for &(k_lo, k_hi, n_panels) in segments {
            let dk = (k_hi - k_lo) / n_panels as f64;
            for p in 0..n_panels {
                for &(x, w) in &GL8 {
                    let k = k_lo + dk * (p as f64 + 0.5 * (x + 1.0));
                    let z = self.dynamic_stiffness(k, omega, eta, f)?;
                    let mut rhs = Mat::<C64>::from_fn(n, 3, |i, j| {
                        if i < na {
                            C64::new(0.0, 0.0)
                        } else {
                            C64::new(self.loads[(i - na, j)], 0.0)
                        }
                    });
                    complex_solve(&z, &mut rhs);
                    let s = if a_x_m > 0.0 {
                        (k * a_x_m).sin() / (k * a_x_m)
                    } else {
                        1.0
                    };
                    let wt = w * 0.5 * dk * s / std::f64::consts::PI;
                    for i in 0..3 {
                        for j in 0..3 {
                            let v: C64 = (0..self.m.n_b())
                                .map(|r| self.loads[(r, i)] * rhs[(na + r, j)])
                                .sum();
                            h[i][j] += wt * v;
                        }
                    }
                }
            }
        }
        Ok(h)
    }
}

impl WaveSolver {
    /// Size of the λ-eigenproblem.
    pub fn size(&self) -> usize {
        self.n_a + self.n_b
    }

    /// The free waves at `freq_hz` (section_fe.md §3.3): the λ = k² eigenproblem, k = decaying
    /// root, and the residue denominators u_nᵀ Z′(k_n) u_n (§3.5). `eta` is the rail loss factor.
    pub fn waves(&self, freq_hz: f64, eta: f64, f: Option<&Foundation>) -> Result<Vec<Wave>> {
        let (na, nb) = (self.n_a, self.n_b);
        let n = na + nb;
        let c = C64::new(1.0, eta);
        let e = self.lambda_matrix(freq_hz, eta, f)?;
        let (lams, vecs) = complex_eig(&e, "waveguide eigenproblem (linear in k^2)")?;
        let mut out = Vec::with_capacity(n);
        for (col, &lam) in lams.iter().enumerate() {
            if !(lam.re.is_finite() && lam.im.is_finite()) {
                return Err(FeError::SolverFailed {
                    what: "waveguide eigenproblem",
                    detail: format!("non-finite eigenvalue {lam} at {freq_hz} Hz"),
                });
            }
            let k = decaying_root(lam);
            let v_a: Vec<C64> = (0..na).map(|i| vecs[(i, col)]).collect();
            let u_b: Vec<C64> = (0..nb).map(|i| vecs[(na + i, col)]).collect();
            // D = v_aᵀ C u_b + λ v_aᵀ K2aa v_a + u_bᵀ K2bb u_b (section_fe.md §3.5).
            let mut d = C64::new(0.0, 0.0);
            for i in 0..na {
                let mut s = C64::new(0.0, 0.0);
                for r in 0..nb {
                    s += self.c_ab[(i, r)] * u_b[r];
                }
                let mut t = C64::new(0.0, 0.0);
                for j in 0..na {
                    t += self.k2_aa[(i, j)] * v_a[j];
                }
                d += v_a[i] * (s + lam * t);
            }
            for p in 0..nb {
                let mut t = C64::new(0.0, 0.0);
                for r in 0..nb {
                    t += self.k2_bb[(p, r)] * u_b[r];
                }
                d += u_b[p] * t;
            }
            let denominator = 2.0 * k * c * d;
            out.push(Wave {
                k,
                u_a: v_a.iter().map(|&x| k * x).collect(),
                u_b,
                denominator,
            });
        }
        Ok(out)
    }

    /// The λ = k² matrix E(ω) of the standard eigenproblem E w = λ w (section_fe.md §3.3).
    fn lambda_matrix(&self, freq_hz: f64, eta: f64, f: Option<&Foundation>) -> Result<Mat<C64>> {
        let omega = 2.0 * std::f64::consts::PI * freq_hz;
        let (na, nb) = (self.n_a, self.n_b);
        let n = na + nb;
        let c = C64::new(1.0, eta);
        let s_m = C64::new(omega * omega, 0.0) / c;
        let (ay, az, beta) = match f {
            Some(f) => f.coefficients(omega)?,
            None => (C64::new(0.0, 0.0), C64::new(0.0, 0.0), C64::new(0.0, 0.0)),
        };
        let (ay, az, beta) = (ay / c, az / c, beta / c);
        Ok(Mat::<C64>::from_fn(n, n, |i, j| {
            let mut v = self.p0[(i, j)] + s_m * self.pm[(i, j)];
            if i >= na && j >= na {
                let (p, r) = (i - na, j - na);
                v -= ay * self.py[(p, r)] + az * self.pz[(p, r)] - beta * self.gq[p] * self.q[r];
            }
            v
        }))
    }

    /// The wavenumbers only at `freq_hz` (Im k < 0, section_fe.md §3.3): the eigenvalues of the
    /// λ-problem without eigenvectors, for the dispersion curves.
    pub fn wavenumbers(&self, freq_hz: f64, eta: f64, f: Option<&Foundation>) -> Result<Vec<C64>> {
        let e = self.lambda_matrix(freq_hz, eta, f)?;
        let lams = complex_eigvals(&e, "waveguide eigenproblem (linear in k^2)")?;
        lams.into_iter()
            .map(|lam| {
                if lam.re.is_finite() && lam.im.is_finite() {
                    Ok(decaying_root(lam))
                } else {
                    Err(FeError::SolverFailed {
                        what: "waveguide eigenproblem",
                        detail: format!("non-finite eigenvalue {lam} at {freq_hz} Hz"),
                    })
                }
            })
            .collect()
    }

    /// The 3 × 3 railhead receptance by wave superposition (section_fe.md §3.5, §4.2):
    /// H = −i Σ_n s(k_n) (Lᵀu_n)(Lᵀu_n)ᵀ / (u_nᵀZ′u_n), s(k) = (1 − e^{−ika_x})/(ika_x).
    pub fn receptance(&self, waves: &[Wave], a_x_m: f64) -> Result<[[C64; 3]; 3]> {
        let mut h = [[C64::new(0.0, 0.0); 3]; 3];
        let minus_i = C64::new(0.0, -1.0);
        for w in waves {
            if w.denominator.norm() == 0.0 || !w.denominator.is_finite() {
                return Err(FeError::SolverFailed {
                    what: "wave superposition",
                    detail: format!("zero or non-finite residue denominator at k = {}", w.k),
                });
            }
            let s = patch_factor(w.k, a_x_m);
            let mut p = [C64::new(0.0, 0.0); 3];
            for (j, pj) in p.iter_mut().enumerate() {
                for r in 0..self.n_b {
                    *pj += self.loads[(r, j)] * w.u_b[r];
                }
            }
            let f = minus_i * s / w.denominator;
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] += f * p[i] * p[j];
                }
            }
        }
        Ok(h)
    }
}

/// s(k) = (1 − e^{−ika})/(ika), the average over |x| ≤ a of e^{−ik|x|} (section_fe.md §4.2).
pub fn patch_factor(k: C64, a_x_m: f64) -> C64 {
    if a_x_m <= 0.0 {
        return C64::new(1.0, 0.0);
    }
    let z = C64::new(0.0, 1.0) * k * a_x_m;
    if z.norm() < 1e-6 {
        // Series 1 − z/2 + z²/6.
        return C64::new(1.0, 0.0) - z / 2.0 + z * z / 6.0;
    }
    (C64::new(1.0, 0.0) - (-z).exp()) / z
}

impl WaveSolver {
    /// Replace the load/observation vectors (reduced coordinates, n_b × 3).
    pub fn set_loads(&mut self, loads: Mat<f64>) {
        self.loads = loads;
    }
}
