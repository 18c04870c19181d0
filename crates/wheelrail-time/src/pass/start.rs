//! The start of a pass on the discrete track: the coupled periodic steady state at the start
//! position (`docs/model/moving_green.md` §2.6).
//!
//! The rail's periodic steady state under F0 alone (eq. 2.8) is offset from its bay mean
//! u_ref at the start, and the contact, placed on u_ref, is then not in equilibrium with it.
//! The start solves the linearised coupled periodic problem harmonic by harmonic (eq. 2.12):
//! the contact load f(t) = Σ_n f̂_n e^{inΩt} that the periodic offset drives through the
//! linearised contact (A, B) and the bay-mean rail H̄, and starts the rail in its steady state
//! under F0 + f(t) (eq. 2.10), the law in its steady state, the load history at f(t ≤ 0).

use num_complex::Complex64 as C;
use wheelrail::numerics::cramer3::Cramer3;

use crate::creep::{CreepOutput, LawState};
use crate::error::{Error, Result};
use crate::geometry::Kinematics;
use crate::rail::{RailFit, RailState};

use super::Pass;

/// The coupled start of a discrete-track pass (moving_green.md §2.6).
#[derive(Debug, Clone)]
pub(super) struct CoupledStart {
    /// f(t) at t = −2h, −h, 0 (N, N, N m), eq. (2.9).
    pub f_hist: [[f64; 3]; 3],
    /// The rail's steady state under F0 + f(t) at x_start, t = 0 (eq. 2.10).
    pub rail: RailState,
    /// The contact at t = 0.
    pub kin: Kinematics,
    /// P at t = 0 (N).
    pub p: f64,
    /// Creepages at t = 0.
    pub xi: [f64; 3],
    /// The steady law's output at t = 0.
    pub out: CreepOutput,
    /// The law's state.
    pub state: LawState,
    /// Rail displacement u − u_ref at t = 0.
    pub u: [f64; 3],
    /// Rail material velocity at t = 0.
    pub v: [f64; 3],
    /// ∂u/∂x at t = 0.
    pub d: [f64; 3],
}

/// Samples per bay of the harmonic balance (eq. 2.12).
const SAMPLES: usize = 32;
/// Harmonics n = 1 … N of the load solved for (up to 12 V/L: 556 Hz at 27.8 m/s and
/// L = 0.6 m; the sleeper-passing lines fall off fast, §4).
const HARMONICS: i64 = 12;
/// Harmonic-balance iterations.
const MAX_ITERATIONS: usize = 8;

impl Pass {
    /// The contact at rail displacement `u` (u − u_ref) and material velocity `v`: kinematics,
    /// P, creepages and the steady law (time_domain.md §3).
    fn contact_at(
        &self,
        u: [f64; 3],
        v: [f64; 3],
    ) -> Result<(Kinematics, f64, [f64; 3], CreepOutput, LawState)> {
        let kin = self.contact.kinematics(u, 0.0, 0.0);
        let (p, _) = self.contact.normal_force(kin.delta_m);
        let creep = self.contact.creepages(&kin, v);
        let input = self.contact.creep_input(p, creep.xi);
        let (out, state) = self.law.steady(&input, self.step_s)?;
        Ok((kin, p, creep.xi, out, state))
    }

    /// The rail loads (T, N, M) of the contact at (`u`, `v`) (time_domain.md §3.4).
    fn loads_at(&self, u: [f64; 3], v: [f64; 3]) -> Result<[f64; 3]> {
        let (kin, p, _, out, _) = self.contact_at(u, v)?;
        Ok(self.contact.rail_loads(p, out.q[1], &kin))
    }

    /// The coupled start (moving_green.md §2.6, eqs 2.9–2.12): `None` on the continuous
    /// track (its start is the static equilibrium, exactly).
    ///
    /// Errors: the law's errors; [`Error::NoConvergence`] (t = 0) if the linearised coupled
    /// system of a harmonic is singular.
    pub(super) fn coupled_start(&self, fit: &RailFit) -> Result<Option<CoupledStart>> {
        let Some(moving) = fit.moving.as_ref() else {
            return Ok(None);
        };
        let x0 = self.options.start_x_m;
        let v_m_s = self.contact.speed_m_s;
        let l = moving.spacing_m;
        let omega = 2.0 * std::f64::consts::PI * v_m_s / l;
        let dft = |samples: &[[f64; 3]], n: i64| -> [C; 3] {
            let mut a = [C::new(0.0, 0.0); 3];
            for (k, y) in samples.iter().enumerate() {
                let e = C::from_polar(
                    1.0 / SAMPLES as f64,
                    -2.0 * std::f64::consts::PI * (n * k as i64) as f64 / SAMPLES as f64,
                );
                for i in 0..3 {
                    a[i] += e * y[i];
                }
            }
            a
        };
        // The linearised contact L ≈ F0 + A u + B u̇ at the steady contact (central
        // differences), for the Newton matrices of eq. (2.12).
        let mut a_mat = [[0.0; 3]; 3];
        let mut b_mat = [[0.0; 3]; 3];
        for k in 0..3 {
            let hu = if k == 2 { 1e-8 } else { 1e-9 };
            let hv = 1e-6;
            let mut du = [0.0; 3];
            du[k] = hu;
            let mut dv = [0.0; 3];
            dv[k] = hv;
            let (lp, lm) = (
                self.loads_at(du, [0.0; 3])?,
                self.loads_at(du.map(|x| -x), [0.0; 3])?,
            );
            let (vp, vm) = (
                self.loads_at([0.0; 3], dv)?,
                self.loads_at([0.0; 3], dv.map(|x| -x))?,
            );
            for i in 0..3 {
                a_mat[i][k] = (lp[i] - lm[i]) / (2.0 * hu);
                b_mat[i][k] = (vp[i] - vm[i]) / (2.0 * hv);
            }
        }
        // M_n = I − (A + inΩB) H̄(inΩ), H̄ the bay-mean fit (eq. 2.12).
        let mut solvers = Vec::with_capacity(HARMONICS as usize + 1);
        for n in 0..=HARMONICS {
            let h = fit.receptance(n as f64 * v_m_s / l);
            let s = C::new(0.0, n as f64 * omega);
            let mut m = [[C::new(0.0, 0.0); 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    let kh: C = (0..3)
                        .map(|q| (a_mat[i][q] + s * b_mat[i][q]) * h[q][j])
                        .sum();
                    m[i][j] = if i == j { C::new(1.0, 0.0) - kh } else { -kh };
                }
            }
            solvers.push(Cramer3::new(&m).ok_or(Error::NoConvergence {
                time_s: 0.0,
                iterations: 0,
                residual_n: f64::INFINITY,
            })?);
        }
        // Harmonic balance (eq. 2.12): f̂ ← f̂ + M_n⁻¹ r̂_n, r the contact's residual
        // L(u, u̇) − F0 − f sampled over one bay of the periodic state under F0 + f(t)
        // (eq. 2.10, the moving rail itself), from f = 0.
        let mut fh = vec![[C::new(0.0, 0.0); 3]; HARMONICS as usize + 1];
        let expand = |fh: &[[C; 3]]| -> Vec<(i64, [C; 3])> {
            let mut all = vec![(0, [0, 1, 2].map(|i| C::new(self.f0[i] + fh[0][i].re, 0.0)))];
            for (n, x) in fh.iter().enumerate().skip(1) {
                all.push((n as i64, *x));
                all.push((-(n as i64), x.map(|c| c.conj())));
            }
            all
        };
        let mut converged = false;
        let mut rn = f64::INFINITY;
        for _ in 0..MAX_ITERATIONS {
            let all = expand(&fh);
            let mut res = Vec::with_capacity(SAMPLES);
            for k in 0..SAMPLES {
                let t = l / v_m_s * k as f64 / SAMPLES as f64;
                let x = x0 + v_m_s * t;
                let shifted: Vec<(i64, [C; 3])> = all
                    .iter()
                    .map(|&(n, f)| {
                        let e = C::from_polar(1.0, n as f64 * omega * t);
                        (n, f.map(|c| c * e))
                    })
                    .collect();
                let fk: [f64; 3] = std::array::from_fn(|i| {
                    shifted.iter().map(|(_, f)| f[i].re).sum::<f64>() - self.f0[i]
                });
                let Some(st) = self.stepper.rest_periodic(x, &shifted) else {
                    return Ok(None);
                };
                let Some((u, v, _)) = self.stepper.moving_output(&st, fk, x) else {
                    return Ok(None);
                };
                let lk = self.loads_at(u, v)?;
                res.push([0, 1, 2].map(|i| lk[i] - self.f0[i] - fk[i]));
            }
            rn = res
                .iter()
                .flat_map(|r| [r[0].abs(), r[1].abs(), r[2].abs() / self.contact.rho_m])
                .fold(0.0, f64::max);
            // converged when the update is below 1e-6 P0 (the residual keeps the harmonics
            // above N, which the balance does not hold)
            let mut step = 0.0_f64;
            for (n, (x, solver)) in fh.iter_mut().zip(&solvers).enumerate() {
                let d = solver.solve(&dft(&res, n as i64));
                for i in 0..3 {
                    x[i] += d[i];
                    let sc = if i == 2 {
                        1.0 / self.contact.rho_m
                    } else {
                        1.0
                    };
                    step = step.max(d[i].norm() * sc);
                }
            }
            if step <= 1e-6 * self.contact.load_n {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(Error::NoConvergence {
                time_s: 0.0,
                iterations: MAX_ITERATIONS,
                residual_n: rn,
            });
        }
        let harmonics = expand(&fh);
        let f_at = |t: f64| -> [f64; 3] {
            let mut f = [0, 1, 2].map(|i| -self.f0[i]);
            for &(n, fh) in &harmonics {
                let e = C::from_polar(1.0, n as f64 * omega * t);
                for i in 0..3 {
                    f[i] += (fh[i] * e).re;
                }
            }
            f
        };
        let h = self.step_s;
        let f_hist = [f_at(-2.0 * h), f_at(-h), f_at(0.0)];
        // The rail under F0 + f(t) (eq. 2.10) and the contact at its output.
        let Some(rail) = self.stepper.rest_periodic(x0, &harmonics) else {
            return Ok(None);
        };
        let Some((u, v, d)) = self.stepper.moving_output(&rail, f_hist[2], x0) else {
            return Ok(None);
        };
        let (kin, p, xi, out, state) = self.contact_at(u, v)?;
        Ok(Some(CoupledStart {
            f_hist,
            rail,
            kin,
            p,
            xi,
            out,
            state,
            u,
            v,
            d,
        }))
    }

    /// The state at t = 0 from the coupled start `s` (moving_green.md §2.6): the rail in its
    /// steady state under F0 + f(t), the law in its steady state at the start's creepages,
    /// the load history f(t ≤ 0), and the powers and Hertz energy of that state (the energy
    /// bookkeeping of time_domain.md §4.3 starts there).
    pub(super) fn coupled_state(&self, s: &CoupledStart) -> super::PassState {
        let v = self.contact.speed_m_s;
        let q = s.out.q;
        let f = s.f_hist[2];
        let ftot = [0, 1, 2].map(|i| self.f0[i] + f[i]);
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let p_conv0 = -v * dot(ftot, s.d);
        let xi0y = self.contact.creepage0[1];
        let drive0 = -v * (q[0] * s.xi[0] + q[1] * xi0y + q[2] * s.xi[2]) + p_conv0;
        let hs = self.contact.hertz_energy_j(s.kin.delta_m);
        super::PassState {
            step: 0,
            rail: s.rail.clone(),
            law: s.state.clone(),
            f_hist: s.f_hist,
            powers: [
                drive0,
                self.interface_power(&q, &s.xi),
                dot(ftot, s.v),
                0.0,
                dot(f, s.v),
                self.contact.geometric_power(&s.kin, s.p, s.u, s.v),
                s.out.slip_power_w,
            ],
            energy: super::Energy::default(),
            hertz_start_j: hs,
            hertz_last_j: hs,
            history: super::History::default(),
            acc: [C::new(0.0, 0.0); 11],
            stats: [0.0, 0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY],
            loads: if self.keep_loads { Some(vec![f]) } else { None },
        }
    }
}
