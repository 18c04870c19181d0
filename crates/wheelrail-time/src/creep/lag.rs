//! Kalker + Shen–Hedrick–Elkins saturation with a first-order creepage lag whose relaxation
//! length follows the stick zone (time_domain.md §3.5 b, review D2, D11, D13).

use wheelrail::contact::low_spin::{she_jacobian, she_phi, she_saturation};

use super::{CreepInput, CreepOutput, Law, LawState};

impl Law {
    /// Relaxation length ℓ (m) at one instant: c·a·(1 − u/3) for u < 3, 0 beyond, with
    /// u = |F_lin(ξ)|/(μP) (time_domain.md §3.5 b); c·a if not `scaled`.
    pub fn lag_length_m(&self, input: &CreepInput, c: f64, scaled: bool) -> f64 {
        let [a, b] = input.semi_axes_m;
        if !scaled {
            return c * a;
        }
        if input.load_n <= 0.0 {
            return 0.0;
        }
        let (fl, _) = self.kalker_linear(input.xi, a, b);
        let vbar = self.speed_m_s * input.xi[0].hypot(input.xi[1]);
        let mu = self.friction.mu(vbar).0;
        let u = fl[0].hypot(fl[1]) / (mu * input.load_n);
        c * a * (1.0 - u / 3.0).max(0.0)
    }

    /// Kalker + SHE with the creepage lag (§3.5 b): the relaxed ξ̃ integrated exactly for ξ
    /// linear over the step, ℓ frozen at the mean of its step-end values.
    pub(super) fn kalker_lag(
        &self,
        input: &CreepInput,
        relaxed: &[f64; 3],
        last: &CreepInput,
        c: f64,
        scaled: bool,
        h: f64,
    ) -> (CreepOutput, LawState) {
        let [a, b] = input.semi_axes_m;
        let ell = 0.5 * (self.lag_length_m(last, c, scaled) + self.lag_length_m(input, c, scaled));
        let tau = ell / self.speed_m_s;
        // Exact update for ξ linear over the step: ξ̃_{n+1} = e ξ̃_n + (1 − e) ξ_n + c1 (ξ_{n+1} − ξ_n)
        let (e, c1) = if tau > 0.0 {
            let x = h / tau;
            let e = (-x).exp();
            // 1 − (1 − e)/x, by series for small x (cancellation)
            let c1 = if x < 1e-4 {
                x / 2.0 - x * x / 6.0
            } else {
                1.0 - (1.0 - e) / x
            };
            (e, c1)
        } else {
            (0.0, 1.0)
        };
        let mut xt = [0.0; 3];
        for i in 0..3 {
            xt[i] = if tau > 0.0 {
                e * relaxed[i] + (1.0 - e) * last.xi[i] + (input.xi[i] - last.xi[i]) * c1
            } else {
                input.xi[i]
            };
        }
        let v = self.speed_m_s;
        let vbar = v * input.xi[0].hypot(input.xi[1]);
        let (mu, dmu) = self.friction.mu(vbar);
        let (fl, df) = self.kalker_linear(xt, a, b);
        let p = input.load_n;
        let mu_p = mu * p;
        let sat = she_saturation(fl, mu_p);
        let jac = she_jacobian(fl, mu_p);
        let mut d_xi = [[0.0; 3]; 3];
        for i in 0..2 {
            for j in 0..3 {
                d_xi[i][j] = (jac[i][0] * df[0][j] + jac[i][1] * df[1][j]) * c1;
            }
        }
        // ∂Q/∂P at fixed ξ̃: f ∝ P^{2/3} (f23 ∝ P), μP ∝ P (contact.md §3.4).
        let dfl = [
            (2.0 / 3.0) * fl[0] / p,
            (2.0 / 3.0) * (fl[1] - df[1][2] * xt[2]) / p + df[1][2] * xt[2] / p,
        ];
        let norm = fl[0].hypot(fl[1]);
        let d_load = if norm > 0.0 {
            let du = (fl[0] * dfl[0] + fl[1] * dfl[1]) / (norm * mu_p) - sat.u / p;
            let (_, dphi) = she_phi(sat.u);
            [
                sat.epsilon * dfl[0] + dphi * du * fl[0],
                sat.epsilon * dfl[1] + dphi * du * fl[1],
                0.0,
            ]
        } else {
            [0.0; 3]
        };
        if dmu != 0.0 {
            // Q depends on μ only through the saturation: ∂Q/∂μ = ∂Q/∂(μP)·P.
            let nxy = input.xi[0].hypot(input.xi[1]).max(1e-300);
            let dq_dmup = if norm > 0.0 {
                let (_, dphi) = she_phi(sat.u);
                // u = |F|/(μP): ∂u/∂(μP) = −u/(μP)
                [-dphi * sat.u / mu_p * fl[0], -dphi * sat.u / mu_p * fl[1]]
            } else {
                [0.0; 2]
            };
            for i in 0..2 {
                let dq_dmu = dq_dmup[i] * p;
                for j in 0..2 {
                    d_xi[i][j] += dq_dmu * dmu * v * input.xi[j] / nxy;
                }
            }
        }
        let u = sat.u;
        let q = [sat.force_n[0], sat.force_n[1], 0.0];
        let out = CreepOutput {
            q,
            d_xi,
            d_load,
            // Johnson–Vermeulen similar-ellipse stick zone: slip area fraction (review D11)
            slip_fraction: if u < 3.0 {
                1.0 - (1.0 - u / 3.0).powi(2)
            } else {
                1.0
            },
            mu,
            // slip dissipation: the power on the relaxed creepages (review D13)
            slip_power_w: -v * (q[0] * xt[0] + q[1] * xt[1]),
        };
        (
            out,
            LawState::Lag {
                relaxed: xt,
                last: *input,
            },
        )
    }
}
