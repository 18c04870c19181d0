//! Rail on discrete supports: exact receptances of the infinite periodically supported rail
//! (`docs/model/discrete_support.md`).
//!
//! The rail models are those of the continuous track (vertical Timoshenko or
//! Euler–Bernoulli beam, `docs/model/track.md` §2; head–web–foot model with the same web
//! factor c_w, §3); the support is a row of identical supports at spacing L, each the
//! continuous support's per-metre values × L. The solution superposes the free rail's
//! Green's function and the support reactions over the *infinite* row of supports, solved
//! exactly by the Floquet waves of one bay (`docs/model/discrete_support.md` §§4–7): no
//! truncation, no finite track.
//!
//! [`DiscreteTrack::at`] returns the same [`RailReceptance`] (3 × 3 at the railhead
//! reference point R) as [`crate::track::receptance::Track::at`], for a load at
//! position x₀ ∈ [0, L) in the bay; [`DiscreteTrack::transfer`] gives load-to-response
//! transfer receptances; [`DiscreteTrack::solve`] does the frequency's work once for many
//! positions; [`DiscreteTrack::sweep_positions_par`] runs a frequency × position grid in
//! parallel.

mod floquet;
mod free;
mod pinned;

pub use pinned::{pinned_pinned, vertical_pinned_pinned_hz, PinnedPinned};

use crate::error::{Error, Result};
use crate::params::{Model, Support};
use crate::track::discrete::floquet::Bay;
use crate::track::lateral_torsional::{resolve_web_factor, HwfSection, LateralTrack};
use crate::track::receptance::RailReceptance;
use crate::track::vertical::{angular_frequency, VerticalProperties};
use num_complex::Complex64;

/// Where the load stands on a discretely supported rail (`docs/model/discrete_support.md`
/// §1): the support spacing and the position in the bay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteSupport {
    /// Support (sleeper) spacing L (m), 0 < L ≤ [`DiscreteSupport::MAX_SPACING_M`]; deck key
    /// `support.spacing_m`.
    pub spacing_m: f64,
    /// Position of the load in the bay from a support x₀ (m), 0 ≤ x₀ ≤ L (L, the next
    /// support, is the same as 0); deck key `support.position_m` (0 = above a support,
    /// L/2 = mid-span).
    pub position_m: f64,
}

impl DiscreteSupport {
    /// Largest spacing accepted (m) (`docs/model/discrete_support.md` §1, §9.4).
    pub const MAX_SPACING_M: f64 = 2.0;

    /// The default layout: spacing 0.6 m, load above a support.
    pub fn reference() -> Self {
        DiscreteSupport {
            spacing_m: 0.6,
            position_m: 0.0,
        }
    }

    /// Check the ranges of §1.
    ///
    /// Errors: [`Error::InvalidParameter`] naming `support.spacing_m` (finite, in
    /// (0, 2] m) or `support.position_m` (finite, in [0, spacing]).
    pub fn validate(&self) -> Result<()> {
        check_spacing(self.spacing_m)?;
        check_position(self.position_m, self.spacing_m)?;
        Ok(())
    }
}

fn check_spacing(spacing_m: f64) -> Result<f64> {
    if spacing_m.is_finite() && spacing_m > 0.0 && spacing_m <= DiscreteSupport::MAX_SPACING_M {
        Ok(spacing_m)
    } else {
        Err(Error::InvalidParameter {
            name: "support.spacing_m",
            value: spacing_m,
            allowed: format!("(0, {}] m", DiscreteSupport::MAX_SPACING_M),
        })
    }
}

fn check_position(position_m: f64, spacing_m: f64) -> Result<f64> {
    if position_m.is_finite() && position_m >= 0.0 && position_m <= spacing_m {
        Ok(position_m)
    } else {
        Err(Error::InvalidParameter {
            name: "support.position_m",
            value: position_m,
            allowed: format!(
                "[0, {spacing_m}] m (the bay, from a support; {spacing_m} is the next support, the same as 0)"
            ),
        })
    }
}

/// Transfer receptances between a load at `load_m` and a response at `response_m` along the
/// rail, at the railhead reference point R (SI; conventions of `docs/model/conventions.md`).
/// Reciprocity: `h33`, `h22`, `h44` are symmetric in (load, response), and
/// `h24(x₁, x₂) = h42(x₂, x₁)` (`docs/model/discrete_support.md` §7.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailTransfer {
    /// Frequency (Hz).
    pub freq_hz: f64,
    /// Load position (m).
    pub load_m: f64,
    /// Response position (m).
    pub response_m: f64,
    /// w3(response)/N(load) (m/N).
    pub h33: Complex64,
    /// w2(response)/T(load) (m/N).
    pub h22: Complex64,
    /// w2(response)/M(load) (rad/N).
    pub h24: Complex64,
    /// φ(response)/T(load) (rad/N).
    pub h42: Complex64,
    /// φ(response)/M(load) (rad/(N m)).
    pub h44: Complex64,
}

/// The rail on discrete supports with everything frequency-independent done
/// (`docs/model/discrete_support.md`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteTrack {
    spacing_m: f64,
    vertical: VerticalProperties,
    vertical_free: VerticalProperties,
    lateral_free: LateralTrack,
    support: Support,
}

/// One frequency of a [`DiscreteTrack`], solved for every load and response position
/// (`docs/model/discrete_support.md` §9.1): the Floquet roots, reflection matrices and bay
/// factorisations of both rail models.
#[derive(Debug, Clone, Copy)]
pub struct BaySolution {
    freq_hz: f64,
    spacing_m: f64,
    vertical: Bay<2, 1, 1>,
    lateral: Bay<6, 2, 2>,
}

impl DiscreteTrack {
    /// Build from the model and the spacing `spacing_m` (m): the vertical beam and the HWF
    /// section of `model`, the support of `model` lumped per bay (§1, §3), and the web factor
    /// c_w resolved exactly as for the continuous track (`track.md` §3.7).
    ///
    /// Errors: [`Error::InvalidParameter`] for a spacing outside (0, 2] m, a rail loss factor
    /// ≤ 0 (`rail.loss_factor`, required by §9.3), or the continuous track's parameter
    /// errors; [`Error::NoConvergence`] if the calibration fails.
    pub fn new(model: &Model, spacing_m: f64) -> Result<Self> {
        let spacing_m = check_spacing(spacing_m)?;
        let eta = model.rail.loss_factor;
        if !(eta.is_finite() && eta > 0.0) {
            return Err(Error::InvalidParameter {
                name: "rail.loss_factor",
                value: eta,
                allowed: "> 0 with discrete supports (docs/model/discrete_support.md §9.3)".into(),
            });
        }
        let vertical =
            VerticalProperties::from_params(&model.rail, &model.material, &model.support)?;
        let section = HwfSection::from_params(&model.rail, &model.material)?;
        let cw = resolve_web_factor(&section, &model.support, model.rail.web_calibration)?;
        // The continuous track's own checks of the support data.
        LateralTrack::with_web_factor(section, &model.support, cw)?;
        let lateral_free = LateralTrack::free_rail(section, cw)?;
        Ok(DiscreteTrack {
            spacing_m,
            vertical,
            vertical_free: free::free_vertical(&vertical),
            lateral_free,
            support: model.support,
        })
    }

    /// The support spacing L (m).
    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// The web factor c_w in use (–), the continuous track's (`track.md` §3.7).
    pub fn web_factor(&self) -> f64 {
        self.lateral_free.web_factor()
    }

    /// Solve one frequency `freq_hz` (Hz, > 0) for all positions (§9.1).
    ///
    /// Errors: [`Error::InvalidParameter`] for a bad frequency; [`Error::Singular`] /
    /// [`Error::NoConvergence`] from the Floquet solution (§9.2) or the free-rail roots.
    pub fn solve(&self, freq_hz: f64) -> Result<BaySolution> {
        self.solve_tracked(freq_hz, &mut DiscreteTracker::new())
    }

    /// [`DiscreteTrack::solve`] with the lateral free-rail roots and the lateral Floquet
    /// roots warm-started from the previous frequency recorded in `tracker` (a sweep;
    /// `docs/model/discrete_support.md` §9.1). A frequency more than a factor
    /// [`DiscreteTracker::MAX_WARM_RATIO`] from the previous one, and the first, are
    /// cold-started, and then the result is bit for bit that of [`DiscreteTrack::solve`];
    /// otherwise it equals it to the rounding level of the roots (≤ 1e-10 relative, tested).
    ///
    /// Errors: as [`DiscreteTrack::solve`].
    pub fn solve_tracked(
        &self,
        freq_hz: f64,
        tracker: &mut DiscreteTracker,
    ) -> Result<BaySolution> {
        let omega = angular_frequency(freq_hz)?;
        let l = self.spacing_m;
        let vw = free::vertical_waves(&self.vertical_free, freq_hz)?;
        let vkd = free::vertical_support(&self.vertical, omega, l);
        let vertical = Bay::new(&vw, &vkd, l, freq_hz)?;
        let mut start = tracker.start(freq_hz);
        let mut lw = free::zero_lateral_waves();
        let (lkd, warm_free) = self.lateral_input(freq_hz, &mut start, &mut lw)?;
        let (free_roots, mut floquet_roots, warm) = start;
        let (lateral, warm_floquet) =
            Bay::new_from(&lw, &lkd, l, freq_hz, &mut floquet_roots, warm)?;
        tracker.record(
            freq_hz,
            free_roots,
            floquet_roots,
            warm_free && warm_floquet,
        );
        Ok(BaySolution {
            freq_hz,
            spacing_m: l,
            vertical,
            lateral,
        })
    }

    /// [`DiscreteTrack::solve_tracked`] into an existing solution `out` (its previous
    /// contents are overwritten, nothing is copied; a sweep reuses one). On an error `out`
    /// must not be used.
    ///
    /// Errors: as [`DiscreteTrack::solve`].
    pub fn solve_tracked_into(
        &self,
        freq_hz: f64,
        tracker: &mut DiscreteTracker,
        out: &mut BaySolution,
    ) -> Result<()> {
        let omega = angular_frequency(freq_hz)?;
        let l = self.spacing_m;
        let vw = free::vertical_waves(&self.vertical_free, freq_hz)?;
        let vkd = free::vertical_support(&self.vertical, omega, l);
        let mut w2 = [Complex64::new(0.0, 0.0); 2];
        out.vertical.fill(&vw, &vkd, l, freq_hz, &mut w2, false)?;
        let mut start = tracker.start(freq_hz);
        let mut lw = free::zero_lateral_waves();
        let (lkd, warm_free) = self.lateral_input(freq_hz, &mut start, &mut lw)?;
        let (free_roots, mut floquet_roots, warm) = start;
        let warm_floquet = out
            .lateral
            .fill(&lw, &lkd, l, freq_hz, &mut floquet_roots, warm)?;
        tracker.record(
            freq_hz,
            free_roots,
            floquet_roots,
            warm_free && warm_floquet,
        );
        out.freq_hz = freq_hz;
        out.spacing_m = l;
        Ok(())
    }

    /// The lateral free waves (from the start's free-rail roots, which are updated) into
    /// `waves` (zero on entry) and the supports; the flag says whether the roots were
    /// iterated from the start.
    fn lateral_input(
        &self,
        freq_hz: f64,
        start: &mut ([Complex64; 6], [Complex64; 6], bool),
        waves: &mut floquet::FreeWaves<6, 2, 2>,
    ) -> Result<([[Complex64; 2]; 2], bool)> {
        let warm = start.2;
        let warm_free =
            free::lateral_waves_into(&self.lateral_free, freq_hz, &mut start.0, warm, waves)?;
        Ok((
            free::lateral_support(&self.support, self.spacing_m),
            warm_free,
        ))
    }

    /// Visit the solution at each frequency of `freqs_hz` in order (warm-started, one
    /// reused [`BaySolution`]).
    fn for_each_solution(
        &self,
        freqs_hz: &[f64],
        mut visit: impl FnMut(&BaySolution),
    ) -> Result<()> {
        let Some((&f0, rest)) = freqs_hz.split_first() else {
            return Ok(());
        };
        let mut tracker = DiscreteTracker::new();
        let mut sol = self.solve_tracked(f0, &mut tracker)?;
        visit(&sol);
        for &f in rest {
            self.solve_tracked_into(f, &mut tracker, &mut sol)?;
            visit(&sol);
        }
        Ok(())
    }

    /// Driving-point receptances at R for a load at `position_m` ∈ [0, L] in the bay
    /// (`docs/model/discrete_support.md` §7.3); the same [`RailReceptance`] as the
    /// continuous [`crate::track::receptance::Track::at`].
    ///
    /// Errors: as [`DiscreteTrack::solve`], and [`Error::InvalidParameter`] for a position
    /// outside the bay.
    pub fn at(&self, freq_hz: f64, position_m: f64) -> Result<RailReceptance> {
        check_position(position_m, self.spacing_m)?;
        Ok(self.solve(freq_hz)?.at(position_m))
    }

    /// Transfer receptances for a load at `load_m` and a response at `response_m` (m, any
    /// finite positions along the rail; supports at multiples of L) (§7.2).
    ///
    /// Errors: as [`DiscreteTrack::solve`], and [`Error::InvalidParameter`] for non-finite
    /// positions.
    pub fn transfer(&self, freq_hz: f64, load_m: f64, response_m: f64) -> Result<RailTransfer> {
        crate::error::require_finite("load position (m)", load_m)?;
        crate::error::require_finite("response position (m)", response_m)?;
        Ok(self.solve(freq_hz)?.transfer(load_m, response_m))
    }

    /// Driving-point receptances at `position_m` at each of `freqs_hz`, in order.
    ///
    /// Errors: the first error of [`DiscreteTrack::at`] on the grid.
    pub fn sweep(&self, freqs_hz: &[f64], position_m: f64) -> Result<Vec<RailReceptance>> {
        check_position(position_m, self.spacing_m)?;
        let mut out = Vec::with_capacity(freqs_hz.len());
        self.for_each_solution(freqs_hz, |s| out.push(s.at(position_m)))?;
        Ok(out)
    }

    /// Driving-point receptances on a grid: `out[i][n]` is position `positions_m[i]` at
    /// frequency `freqs_hz[n]`. Each frequency is solved once for all positions (§9.1).
    ///
    /// Errors: a position outside the bay, or the first error of [`DiscreteTrack::solve`].
    pub fn sweep_positions(
        &self,
        freqs_hz: &[f64],
        positions_m: &[f64],
    ) -> Result<Vec<Vec<RailReceptance>>> {
        for &x in positions_m {
            check_position(x, self.spacing_m)?;
        }
        let mut out: Vec<Vec<RailReceptance>> = positions_m
            .iter()
            .map(|_| Vec::with_capacity(freqs_hz.len()))
            .collect();
        self.for_each_solution(freqs_hz, |s| {
            for (o, &x) in out.iter_mut().zip(positions_m) {
                o.push(s.at(x));
            }
        })?;
        Ok(out)
    }

    /// [`DiscreteTrack::sweep_positions`] in parallel (rayon, the current pool) over fixed
    /// chunks of [`DiscreteTrack::PAR_CHUNK`] consecutive frequencies, each swept with its
    /// own [`DiscreteTracker`]. The chunking does not depend on the number of threads, so
    /// the result is the same for any thread count (deterministic); it equals the
    /// sequential sweep bit for bit when the grid is one chunk, and to ≤ 1e-10 otherwise
    /// (a chunk's first frequency is cold-started).
    ///
    /// Errors: as [`DiscreteTrack::sweep_positions`] (the error of the first failing chunk).
    pub fn sweep_positions_par(
        &self,
        freqs_hz: &[f64],
        positions_m: &[f64],
    ) -> Result<Vec<Vec<RailReceptance>>> {
        use rayon::prelude::*;
        for &x in positions_m {
            check_position(x, self.spacing_m)?;
        }
        let parts: Vec<Vec<Vec<RailReceptance>>> = freqs_hz
            .par_chunks(Self::PAR_CHUNK)
            .map(|c| self.sweep_positions(c, positions_m))
            .collect::<Result<_>>()?;
        let mut out: Vec<Vec<RailReceptance>> = positions_m
            .iter()
            .map(|_| Vec::with_capacity(freqs_hz.len()))
            .collect();
        for part in parts {
            for (o, p) in out.iter_mut().zip(part) {
                o.extend(p);
            }
        }
        Ok(out)
    }

    /// Chunk length of [`DiscreteTrack::sweep_positions_par`].
    pub const PAR_CHUNK: usize = 128;

    /// Pinned–pinned frequencies of a bay (Hz) (`docs/model/discrete_support.md` §8).
    ///
    /// Errors: [`Error::NoConvergence`] if the 4 × 4 eigen-solver fails.
    pub fn pinned_pinned_hz(&self) -> Result<PinnedPinned> {
        pinned_pinned(
            &self.vertical,
            self.lateral_free.section(),
            self.lateral_free.web_factor(),
            self.spacing_m,
        )
    }
}

/// Memory of the last four frequencies' roots in a sweep of a [`DiscreteTrack`] (the
/// lateral free-rail dispersion roots λ = k² and the lateral Floquet roots w_p), for warm
/// starts ([`DiscreteTrack::solve_tracked`]): the next start is their polynomial
/// extrapolation in frequency (`docs/model/discrete_support.md` §9.1 step 2) — cubic
/// (Lagrange through the last four) when the steps are comparable, otherwise quadratic
/// through the last three when those are, otherwise linear, otherwise the last roots —
/// as `track.md` §7 does (quadratically) for the continuous track. Start a fresh one for
/// each sweep.
#[derive(Debug, Clone, Copy)]
pub struct DiscreteTracker {
    hist: [(f64, [Complex64; 6], [Complex64; 6]); DiscreteTracker::DEPTH],
    len: usize,
}

impl Default for DiscreteTracker {
    fn default() -> Self {
        Self::new()
    }
}

impl DiscreteTracker {
    /// Largest frequency ratio (–) across which the previous roots are used as a start.
    pub const MAX_WARM_RATIO: f64 = 1.25;
    /// Frequencies remembered (cubic extrapolation).
    const DEPTH: usize = 4;

    /// A tracker with no history (the next frequency is cold-started).
    pub fn new() -> Self {
        let z = [Complex64::new(0.0, 0.0); 6];
        DiscreteTracker {
            hist: [(f64::NAN, z, z); Self::DEPTH],
            len: 0,
        }
    }

    /// Starting roots (free rail, Floquet) for `freq_hz` and whether to use them (false: a
    /// cold start).
    #[allow(clippy::type_complexity)]
    fn start(&self, freq_hz: f64) -> ([Complex64; 6], [Complex64; 6], bool) {
        let z = [Complex64::new(0.0, 0.0); 6];
        if self.len == 0 {
            return (z, z, false);
        }
        let (f2, a2, b2) = self.hist[self.len - 1];
        let r = freq_hz / f2;
        if !(r.is_finite() && (1.0 / Self::MAX_WARM_RATIO..=Self::MAX_WARM_RATIO).contains(&r)) {
            return (z, z, false);
        }
        if self.len == 1 {
            return (a2, b2, true);
        }
        let (f1, a1, b1) = self.hist[self.len - 2];
        let h = f2 - f1;
        let t = (freq_hz - f2) / h;
        if !(t.is_finite() && t.abs() <= 2.0) {
            return (a2, b2, true);
        }
        // The most recent points whose steps are all comparable to the last one (ratio in
        // (1/3, 3)), at most DEPTH: Lagrange extrapolation through them.
        let mut m = 2;
        while m < self.len {
            let (fa, fb) = (self.hist[self.len - m - 1].0, self.hist[self.len - m].0);
            let g = (fb - fa) / h;
            if !(g > 1.0 / 3.0 && g < 3.0) {
                break;
            }
            m += 1;
        }
        if m > 2 {
            let pts = &self.hist[self.len - m..self.len];
            let mut wts = [0.0; Self::DEPTH];
            for (i, wt) in wts.iter_mut().enumerate().take(m) {
                let mut v = 1.0;
                for (k, pk) in pts.iter().enumerate() {
                    if k != i {
                        v *= (freq_hz - pk.0) / (pts[i].0 - pk.0);
                    }
                }
                *wt = v;
            }
            if wts.iter().all(|w| w.is_finite()) {
                let zero = Complex64::new(0.0, 0.0);
                let mut a = [zero; 6];
                let mut b = [zero; 6];
                for (pk, &wt) in pts.iter().zip(&wts) {
                    for n in 0..6 {
                        a[n] += pk.1[n] * wt;
                        b[n] += pk.2[n] * wt;
                    }
                }
                return (a, b, true);
            }
        }
        let a = core::array::from_fn(|n| a2[n] + (a2[n] - a1[n]) * t);
        let b = core::array::from_fn(|n| b2[n] + (b2[n] - b1[n]) * t);
        (a, b, true)
    }

    /// Record the roots found at `freq_hz`; `continued` if both sets were iterated from this
    /// tracker's start (same order as the recorded ones).
    fn record(
        &mut self,
        freq_hz: f64,
        free: [Complex64; 6],
        floquet: [Complex64; 6],
        continued: bool,
    ) {
        let entry = (freq_hz, free, floquet);
        if !continued || self.len == 0 {
            self.hist[0] = entry;
            self.len = 1;
        } else if self.hist[self.len - 1].0.to_bits() == freq_hz.to_bits() {
            self.hist[self.len - 1] = entry;
        } else if self.len < Self::DEPTH {
            self.hist[self.len] = entry;
            self.len += 1;
        } else {
            self.hist.rotate_left(1);
            self.hist[Self::DEPTH - 1] = entry;
        }
    }
}

impl BaySolution {
    /// The frequency (Hz).
    pub fn freq_hz(&self) -> f64 {
        self.freq_hz
    }

    /// Driving-point receptances at R for a load at `position_m` in the bay (§7.3). A
    /// position outside [0, L) is reduced to the bay by periodicity.
    pub fn at(&self, position_m: f64) -> RailReceptance {
        let l = self.spacing_m;
        let mut x0 = position_m - (position_m / l).floor() * l;
        if x0.is_nan() || x0 >= l {
            x0 = 0.0;
        }
        let x0 = x0.max(0.0);
        let v = self.vertical.driving_point(x0);
        let lat = self.lateral.driving_point(x0);
        RailReceptance {
            freq_hz: self.freq_hz,
            h22: lat[0][0],
            h33: v[0][0],
            h44: lat[1][1],
            // Symmetrise the round-off (reciprocity at one point, tested).
            h24: 0.5 * (lat[1][0] + lat[0][1]),
        }
    }

    /// Transfer receptances for a load at `load_m` and a response at `response_m` (m)
    /// (§7.2; both shifted by whole bays so that the load lies in [0, L)).
    pub fn transfer(&self, load_m: f64, response_m: f64) -> RailTransfer {
        let l = self.spacing_m;
        let shift = (load_m / l).floor() * l;
        let mut x0 = load_m - shift;
        if x0.is_nan() || x0 >= l {
            x0 = 0.0; // load_m a multiple of L up to round-off
        }
        let x0 = x0.max(0.0);
        let x = response_m - shift;
        let v = self.vertical.response(x0, x, 0);
        let t = self.lateral.response(x0, x, 0);
        let m = self.lateral.response(x0, x, 1);
        RailTransfer {
            freq_hz: self.freq_hz,
            load_m,
            response_m,
            h33: v[0],
            h22: t[0],
            h42: t[1],
            h24: m[0],
            h44: m[1],
        }
    }

    /// The Floquet multipliers μ_p (|μ_p| < 1) per bay of the vertical (2) and lateral (6)
    /// models (`docs/model/discrete_support.md` §5): a wave decays by |μ_p| per bay.
    pub fn floquet_multipliers(&self) -> ([Complex64; 2], [Complex64; 6]) {
        (self.vertical.multipliers(), self.lateral.multipliers())
    }
}
