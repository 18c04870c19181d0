//! What a pass records and returns, and the state it carries from step to step (time_domain.md
//! §4, §4.3, §6): the time histories, the energy bookkeeping, the harmonic at the ripple
//! frequency, the summary, and the resumable per-step state.

use num_complex::Complex64 as C;
use serde::{Deserialize, Serialize};

use crate::creep::LawState;
use crate::rail::RailState;

/// Recorded time histories (every `record_every` steps), SI (time_domain.md §4).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    /// Time (s).
    pub time_s: Vec<f64>,
    /// Contact position along the rail (m).
    pub x_m: Vec<f64>,
    /// Normal force P (N).
    pub p_n: Vec<f64>,
    /// Q_x on the wheel (N).
    pub qx_n: Vec<f64>,
    /// Q_y on the wheel (N).
    pub qy_n: Vec<f64>,
    /// M_z on the wheel (N m).
    pub mz_nm: Vec<f64>,
    /// Creepages ξx (–).
    pub xi_x: Vec<f64>,
    /// ξy (–).
    pub xi_y: Vec<f64>,
    /// ξs (1/m).
    pub xi_s_per_m: Vec<f64>,
    /// Slip fraction (–).
    pub slip_fraction: Vec<f64>,
    /// Rail w2 at R (m).
    pub w2_m: Vec<f64>,
    /// Rail w3 at R (m, + down).
    pub w3_m: Vec<f64>,
    /// Rail φ (rad).
    pub phi_rad: Vec<f64>,
    /// Lateral migration ρθ across the wheel tread (m).
    pub r_theta_m: Vec<f64>,
    /// Lateral position of the contact on the rail-head material from the steady contact,
    /// ρ(a − α − φ + ψ) (m) (time_domain.md §8.1): where the wear goes.
    pub wear_offset_m: Vec<f64>,
    /// Interface power W = −V(Q·ξ + M_z ξs) (W) (time_domain.md §3.5 e).
    pub w_w: Vec<f64>,
    /// Slip dissipation W_slip (W), the power that drives wear (time_domain.md §3.5 e).
    pub w_slip_w: Vec<f64>,
}

/// Energy bookkeeping over the run (J), trapezoid in time (time_domain.md §4.3).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Energy {
    /// Work of the prescribed wheel motion: −V(Q_x ξx + Q_y ξy0 + M_z ξs) + P ṙ_rough.
    pub drive_j: f64,
    /// Interface frictional work ∫W dt.
    pub friction_j: f64,
    /// Work of the loads on the rail ∫F·u̇ dt (includes the kick).
    pub rail_j: f64,
    /// Work of the load fluctuation f = F − F0 on the rail ∫f·u̇ dt (equals the rail's
    /// dissipation for a record from rest that ends with f = 0: Parseval, §4.3).
    pub rail_fluctuation_j: f64,
    /// Work of the kick on the rail.
    pub kick_j: f64,
    /// Hertz energy change U_H(end) − U_H(start).
    pub hertz_change_j: f64,
    /// Work of the geometric terms of the power identity (time_domain.md §4.3, review D7):
    /// ∫P φ φ̇ (ρ cos a − n̂(a)·s) dt.
    pub geometric_j: f64,
    /// Slip dissipation ∫W_slip dt (J) (time_domain.md §3.5 e).
    pub slip_j: f64,
}

impl Energy {
    /// drive + kick − friction − rail − ΔU_H − geometric (J); zero up to the trapezoid
    /// error of the sums (time_domain.md §4.3).
    pub fn imbalance_j(&self) -> f64 {
        self.drive_j + self.kick_j
            - self.friction_j
            - self.rail_j
            - self.hertz_change_j
            - self.geometric_j
    }
}

/// Complex amplitudes at the ripple frequency V/λ over the last whole periods, phase
/// relative to Δ cos(ωt) (time_domain.md §6; same keys and units as `response`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Frequency V/λ (Hz).
    pub freq_hz: f64,
    /// Periods used.
    pub periods: usize,
    /// P′ (N).
    pub p_n: C,
    /// Q′x (N).
    pub qx_n: C,
    /// Q′y (N).
    pub qy_n: C,
    /// M′z (N m).
    pub mz_nm: C,
    /// (ρθ)′ (m).
    pub r_theta_m: C,
    /// W′ (W), the interface power (the `response` key).
    pub w_w: C,
    /// W′_slip (W), the slip dissipation (time_domain.md §3.5 e).
    pub w_slip_w: C,
    /// Material offset of the contact ρ(a − α − φ + ψ)′ (m) (time_domain.md §8.1).
    pub wear_offset_m: C,
    /// w′2, w′3 (m), φ′ (rad).
    pub rail: [C; 3],
}

/// Summary of a pass.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Steps taken.
    pub steps: usize,
    /// Step used (s).
    pub step_s: f64,
    /// Min and max of P (N).
    pub p_range_n: [f64; 2],
    /// Fraction of the time with P = 0 (loss of contact) (–).
    pub loss_of_contact_fraction: f64,
    /// Mean slip fraction (–).
    pub mean_slip_fraction: f64,
    /// Mean Newton iterations per step.
    pub mean_iterations: f64,
    /// Steady forces (Q_x0, Q_y0, M_z0) of the law (N, N, N m).
    pub steady_q: [f64; 3],
    /// Steady frictional power W0 (W).
    pub steady_w_w: f64,
}

/// Output of a pass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PassOutput {
    /// Time histories.
    pub history: History,
    /// Summary.
    pub summary: Summary,
    /// Energy bookkeeping.
    pub energy: Energy,
    /// Harmonic at V/λ for a ripple input.
    pub harmonic: Option<Harmonic>,
    /// The rail loads f = F − F0 at every step (for the Parseval check), if asked.
    pub rail_load_history: Option<Vec<[f64; 3]>>,
}

/// Per-step state of a pass (serde-serialisable: a pass can be resumed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PassState {
    /// Steps done.
    pub step: usize,
    /// Rail state.
    pub rail: RailState,
    /// Law state.
    pub law: LawState,
    /// Rail loads f at the last three steps (newest last).
    pub f_hist: [[f64; 3]; 3],
    /// Quantities at the last step for the trapezoid sums: powers (drive, W, rail, kick,
    /// rail fluctuation, geometric, slip).
    pub powers: [f64; 7],
    /// Energy so far.
    pub energy: Energy,
    /// Hertz energy at the start (J).
    pub hertz_start_j: f64,
    /// Hertz energy at the last step (J).
    pub hertz_last_j: f64,
    /// History so far.
    pub history: History,
    /// Harmonic accumulators (P, Qx, Qy, Mz, ρθ, W, w2, w3, φ, W_slip, wear offset).
    pub acc: [C; 11],
    /// Counters: loss-of-contact steps, slip-fraction sum, iteration sum, P min, P max.
    pub stats: [f64; 5],
    /// Rail loads at every step, if kept.
    pub loads: Option<Vec<[f64; 3]>>,
}
