//! Wear over many passes: frictional-work and Archard laws, wear distributed across the head
//! (Δ and ψ evolve) and along the rail, grouped passes, traffic mix, third-octave spectra,
//! resumable state (`docs/model/time_domain.md` §8).

use std::ops::ControlFlow;

use num_complex::Complex64 as C;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use wheelrail::Model;

use crate::error::{positive, Error, Result};
use crate::pass::{Pass, PassOptions};
use crate::rail::RailFit;
use crate::roughness::{third_octave_centre_m, Profile, Roughness};

/// Wear law (time_domain.md §8.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum WearLaw {
    /// Depth = k_W × frictional energy per area; k_W in m³/J.
    FrictionalWork {
        /// k_W (m³/J).
        coefficient_m3_per_j: f64,
    },
    /// Depth = (k_A/H) × P × sliding distance per area = (k_A/H)·W/μ per area; k_A/H in m²/N.
    Archard {
        /// k_A/H (m²/N).
        coefficient_m2_per_n: f64,
    },
}

impl WearLaw {
    /// By name with coefficient: `frictional-work` (m³/J) or `archard` (m²/N).
    pub fn from_name(name: &str, coefficient: f64) -> Result<Self> {
        positive("corrugate.wear_coefficient", coefficient)?;
        match name {
            "frictional-work" => Ok(WearLaw::FrictionalWork {
                coefficient_m3_per_j: coefficient,
            }),
            "archard" => Ok(WearLaw::Archard {
                coefficient_m2_per_n: coefficient,
            }),
            _ => Err(Error::UnknownName {
                what: "wear law",
                name: name.into(),
                allowed: "frictional-work, archard",
            }),
        }
    }

    /// Depth per unit of frictional energy per area (m³/J) at friction μ.
    pub fn per_energy(&self, mu: f64) -> f64 {
        match *self {
            WearLaw::FrictionalWork {
                coefficient_m3_per_j,
            } => coefficient_m3_per_j,
            WearLaw::Archard {
                coefficient_m2_per_n,
            } => coefficient_m2_per_n / mu,
        }
    }
}

/// One class of the traffic mix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrafficClass {
    /// Speed V (m/s).
    pub speed_m_s: f64,
    /// Wheel load P0 (N).
    pub load_n: f64,
    /// Share of the passes (–); shares are normalised to sum 1.
    pub share: f64,
}

/// Options of a corrugation run (time_domain.md §8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CorrugationOptions {
    /// Total passes N.
    pub passes: u64,
    /// Passes per update M (wear × M).
    pub update_every: u64,
    /// Wear law.
    pub law: WearLaw,
    /// Traffic mix.
    pub traffic: Vec<TrafficClass>,
    /// Length L of the periodic test section (m).
    pub section_length_m: f64,
    /// Grid spacing of the roughness state (m).
    pub grid_spacing_m: f64,
    /// Run-in before the section (m), over the same periodic roughness, faded in over its
    /// first half.
    pub run_in_m: f64,
    /// Record a spectrum every this many updates.
    pub spectrum_every: usize,
    /// Options of each pass (law, step, …; duration and start are set per pass).
    pub pass: PassOptions,
    /// Largest allowed M·max|dΔ| / rms(Δ) of one update (–).
    pub max_relative_update: f64,
}

/// A third-octave spectrum of Δ(x) (dB re 1 µm) at a pass count.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectrumRecord {
    /// Passes done.
    pub pass: u64,
    /// Band centre wavelengths (m).
    pub band_centre_m: Vec<f64>,
    /// Levels (dB re 1 µm).
    pub level_db: Vec<f64>,
}

/// The resumable state of a corrugation run (serde; time_domain.md §8.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CorrugationState {
    /// Passes done.
    pub passes_done: u64,
    /// Updates done.
    pub updates_done: usize,
    /// Δ on the grid x_j = j·dx (m).
    pub displacement_m: Vec<f64>,
    /// ψ on the grid (rad).
    pub rotation_rad: Vec<f64>,
    /// Spectra recorded so far.
    pub spectra: Vec<SpectrumRecord>,
}

/// A prepared corrugation run.
#[derive(Debug, Clone)]
pub struct Corrugation {
    model: Model,
    fit: RailFit,
    options: CorrugationOptions,
    n: usize,
    dx: f64,
}

/// 16-point Gauss–Legendre on [−1, 1] (nodes, weights) for the across-head projections.
fn gauss16() -> ([f64; 16], [f64; 16]) {
    let g = wheelrail::numerics::gauss::GaussLegendre::new(16).map(|r| {
        let mut x = [0.0; 16];
        let mut w = [0.0; 16];
        x.copy_from_slice(&r.nodes()[..16]);
        w.copy_from_slice(&r.weights()[..16]);
        (x, w)
    });
    g.unwrap_or(([0.0; 16], [0.0; 16]))
}

/// Projections of the wear profile q_b(y − y_c) on the nominal weight q0(y − y0)
/// (time_domain.md §8.2): (∫q0 q_b, ∫q0 (y − y0) q_b / (b0²/5)), y measured from y0.
pub fn projections(b0: f64, b: f64, shift: f64, gl: &([f64; 16], [f64; 16])) -> [f64; 2] {
    // Integrate over the overlap of [−b0, b0] and [shift − b, shift + b].
    let lo = (-b0).max(shift - b);
    let hi = b0.min(shift + b);
    if hi <= lo {
        return [0.0, 0.0];
    }
    let (c, hw) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let (mut i0, mut i1) = (0.0, 0.0);
    for k in 0..16 {
        let y = c + hw * gl.0[k];
        let q0 = 0.75 / b0 * (1.0 - (y / b0).powi(2));
        let q = 0.75 / b * (1.0 - ((y - shift) / b).powi(2));
        i0 += gl.1[k] * hw * q0 * q;
        i1 += gl.1[k] * hw * q0 * y * q;
    }
    [i0, i1 / (b0 * b0 / 5.0)]
}

impl Corrugation {
    /// Prepare (time_domain.md §8).
    pub fn new(model: &Model, fit: RailFit, options: CorrugationOptions) -> Result<Self> {
        let o = &options;
        positive("corrugate.section_length_m", o.section_length_m)?;
        positive("corrugate.grid_spacing_m", o.grid_spacing_m)?;
        positive("corrugate.max_relative_update", o.max_relative_update)?;
        if !(o.run_in_m.is_finite() && o.run_in_m >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "corrugate.run_in_m",
                value: o.run_in_m,
                allowed: "finite and ≥ 0".into(),
            });
        }
        if o.update_every == 0 || o.passes == 0 || o.spectrum_every == 0 {
            return Err(Error::InvalidParameter {
                name: "corrugate.update_every",
                value: o.update_every as f64,
                allowed: "≥ 1 (and passes ≥ 1, spectrum_every ≥ 1)".into(),
            });
        }
        if o.traffic.is_empty() {
            return Err(Error::InvalidParameter {
                name: "corrugate.traffic",
                value: 0.0,
                allowed: "at least one class (speed, load, share)".into(),
            });
        }
        for c in &o.traffic {
            positive("corrugate.traffic.speed_m_s", c.speed_m_s)?;
            positive("corrugate.traffic.load_n", c.load_n)?;
            positive("corrugate.traffic.share", c.share)?;
        }
        let n = (o.section_length_m / o.grid_spacing_m).round() as usize;
        if n < 8 {
            return Err(Error::InvalidParameter {
                name: "corrugate.grid_spacing_m",
                value: o.grid_spacing_m,
                allowed: "at most section_length_m / 8".into(),
            });
        }
        let dx = o.section_length_m / n as f64;
        Ok(Corrugation {
            model: *model,
            fit,
            options,
            n,
            dx,
        })
    }

    /// Initial state from a roughness sampled on the grid (mean removed).
    pub fn initial_state(&self, roughness: &Roughness) -> CorrugationState {
        let mut d: Vec<f64> = (0..self.n)
            .map(|j| roughness.at(j as f64 * self.dx).displacement_m)
            .collect();
        let mut r: Vec<f64> = (0..self.n)
            .map(|j| roughness.at(j as f64 * self.dx).rotation_rad)
            .collect();
        remove_mean(&mut d);
        remove_mean(&mut r);
        let mut st = CorrugationState {
            passes_done: 0,
            updates_done: 0,
            displacement_m: d,
            rotation_rad: r,
            spectra: Vec::new(),
        };
        let s = self.spectrum(&st);
        st.spectra.push(s);
        st
    }

    /// Grid positions (m).
    pub fn grid_m(&self) -> Vec<f64> {
        (0..self.n).map(|j| j as f64 * self.dx).collect()
    }

    /// Wear of one pass of class `c` over the current state: (dΔ_j, dψ_j) per pass
    /// (time_domain.md §8.1–8.2), before grouping and mean removal.
    pub fn pass_wear(
        &self,
        st: &CorrugationState,
        c: &TrafficClass,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let mut m = self.model;
        m.operating.speed_m_s = c.speed_m_s;
        m.operating.load_n = c.load_n;
        let x: Vec<f64> = self.grid_m();
        let profile = Profile::new(x, st.displacement_m.clone(), st.rotation_rad.clone(), true)?;
        let o = &self.options;
        let l = o.section_length_m;
        let v = c.speed_m_s;
        let mut po = o.pass;
        po.start_x_m = -o.run_in_m;
        po.duration_s = (o.run_in_m + l) / v + 3.0 * po.step_s;
        po.record_every = 1;
        po.fade_in_m = 0.5 * o.run_in_m;
        let pass = Pass::new(&m, &self.fit, Roughness::Profile(profile), po)?;
        let out = pass.run(&mut |_| ControlFlow::Continue(()))?;
        let ct = pass.contact();
        let (b0, p0) = (ct.hertz.b_m, ct.load_n);
        let kk = (ct.conformity - 1.0) / ct.conformity;
        let gl = gauss16();
        let h = out.summary.step_s;
        debug_assert_eq!(po.record_every, 1);
        let mu = match po.friction {
            Some(f) => f.mu(0.0).0,
            None => m.operating.friction,
        };
        let k = o.law.per_energy(mu);
        let hs = &out.history;
        let (dd, dp) = self.deposit(
            &hs.x_m,
            &hs.w_w,
            &hs.p_n,
            &hs.r_theta_m,
            Deposit {
                b0,
                p0,
                k,
                kk,
                v,
                h,
                gl: &gl,
            },
        );
        Ok((dd, dp))
    }

    /// One update: one pass per class (in parallel), wear × M × share, means removed
    /// (uniform wear lowers the head and does not enter the fixed-wheel dynamics; §8.4).
    pub fn update(&self, st: &mut CorrugationState) -> Result<()> {
        let o = &self.options;
        let total: f64 = o.traffic.iter().map(|c| c.share).sum();
        let wear: Vec<Result<(Vec<f64>, Vec<f64>)>> = o
            .traffic
            .par_iter()
            .map(|c| self.pass_wear(st, c))
            .collect();
        let left = o.passes - st.passes_done;
        let m = o.update_every.min(left) as f64;
        let mut dd = vec![0.0; self.n];
        let mut dp = vec![0.0; self.n];
        for (c, w) in o.traffic.iter().zip(wear) {
            let (a, b) = w?;
            let f = m * c.share / total;
            for j in 0..self.n {
                dd[j] += f * a[j];
                dp[j] += f * b[j];
            }
        }
        remove_mean(&mut dd);
        remove_mean(&mut dp);
        let rms = (st.displacement_m.iter().map(|x| x * x).sum::<f64>() / self.n as f64).sqrt();
        let max = dd.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let ratio = max / rms.max(1e-9);
        if ratio > o.max_relative_update {
            return Err(Error::WearStepTooLarge {
                ratio,
                limit: o.max_relative_update,
            });
        }
        for j in 0..self.n {
            st.displacement_m[j] += dd[j];
            st.rotation_rad[j] += dp[j];
        }
        st.passes_done += m as u64;
        st.updates_done += 1;
        if st.updates_done % o.spectrum_every == 0 || st.passes_done == o.passes {
            let s = self.spectrum(st);
            st.spectra.push(s);
        }
        Ok(())
    }

    /// Run to `passes`, calling `progress` with the state after every update (to save it;
    /// Break stops cleanly with the state kept).
    pub fn run(
        &self,
        st: &mut CorrugationState,
        progress: &mut dyn FnMut(&CorrugationState) -> ControlFlow<()>,
    ) -> Result<()> {
        while st.passes_done < self.options.passes {
            self.update(st)?;
            if let ControlFlow::Break(()) = progress(st) {
                return Err(Error::Interrupted {
                    done: st.passes_done as usize,
                    total: self.options.passes as usize,
                });
            }
        }
        Ok(())
    }

    /// Third-octave spectrum of Δ(x) (time_domain.md §8.4).
    pub fn spectrum(&self, st: &CorrugationState) -> SpectrumRecord {
        let amps = fourier(&st.displacement_m);
        let l = self.options.section_length_m;
        let lam_min = 2.0 * self.dx;
        let lam_max = l / 2.0;
        let n_lo = (10.0 * lam_min.log10()).ceil() as i32;
        let n_hi = (10.0 * lam_max.log10()).floor() as i32;
        let mut centres = Vec::new();
        let mut levels = Vec::new();
        for nb in n_lo..=n_hi {
            let lc = third_octave_centre_m(nb);
            let (lo, hi) = (lc * 10f64.powf(-0.05), lc * 10f64.powf(0.05));
            let mut p = 0.0;
            let mut any = false;
            for (k, a) in amps.iter().enumerate().skip(1) {
                let lam = l / k as f64;
                if lam >= lo && lam < hi {
                    p += 0.5 * a.norm_sqr();
                    any = true;
                }
            }
            if any {
                centres.push(lc);
                levels.push(10.0 * (p.max(1e-40) / 1e-12).log10());
            }
        }
        SpectrumRecord {
            pass: st.passes_done,
            band_centre_m: centres,
            level_db: levels,
        }
    }

    /// Growth rate per band (dB per pass), least squares over the recorded spectra.
    pub fn growth_db_per_pass(st: &CorrugationState) -> Vec<(f64, f64)> {
        let s = &st.spectra;
        if s.len() < 2 {
            return Vec::new();
        }
        let nb = s[0].band_centre_m.len();
        (0..nb)
            .map(|b| {
                let xs: Vec<f64> = s.iter().map(|r| r.pass as f64).collect();
                let ys: Vec<f64> = s.iter().map(|r| r.level_db[b]).collect();
                let n = xs.len() as f64;
                let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
                let sxy: f64 = xs
                    .iter()
                    .zip(ys.iter())
                    .map(|(x, y)| (x - mx) * (y - my))
                    .sum();
                let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
                (
                    s[0].band_centre_m[b],
                    if sxx > 0.0 { sxy / sxx } else { 0.0 },
                )
            })
            .collect()
    }
}

/// Constants of the deposit (time_domain.md §8.1–8.2).
struct Deposit<'a> {
    b0: f64,
    p0: f64,
    k: f64,
    kk: f64,
    v: f64,
    h: f64,
    gl: &'a ([f64; 16], [f64; 16]),
}

impl Corrugation {
    /// Wear (dΔ_j, dψ_j) of one pass from its sampled history (time_domain.md §8.1–8.2).
    fn deposit(
        &self,
        x: &[f64],
        w: &[f64],
        p_n: &[f64],
        r_theta: &[f64],
        c: Deposit<'_>,
    ) -> (Vec<f64>, Vec<f64>) {
        let Deposit {
            b0,
            p0,
            k,
            kk,
            v,
            h,
            gl,
        } = c;
        let mut dd = vec![0.0; self.n];
        let mut dp = vec![0.0; self.n];
        // Wear density per unit length of rail at each sample: −k (W/V) × projections.
        let dens: Vec<[f64; 2]> = (0..x.len())
            .map(|i| {
                let (w, p) = (w[i], p_n[i]);
                if p <= 0.0 || w <= 0.0 {
                    return [0.0, 0.0];
                }
                let b = b0 * (p / p0).cbrt();
                // migration across the rail head: ρθ_n = ρθ (K − 1)/K (time_domain.md §8.1)
                let pr = projections(b0, b, r_theta[i] * kk, gl);
                let e = -k * w / v;
                [e * pr[0], e * pr[1]]
            })
            .collect();
        // Each step's path [x_i − Vh, x_i] deposits the mean of its end densities uniformly
        // into the grid cells [x_j − dx/2, x_j + dx/2) it covers: a uniform W gives a
        // uniform depth exactly (no aliasing of W0 by the sampling).
        let vh = v * h;
        for i in 1..x.len() {
            let l = self.options.section_length_m;
            let xa = x[i] - vh;
            let xb = x[i].min(l);
            if xb <= 0.0 || xa >= l {
                continue;
            }
            let xa = xa.max(0.0);
            let d = [
                0.5 * (dens[i][0] + dens[i - 1][0]),
                0.5 * (dens[i][1] + dens[i - 1][1]),
            ];
            let mut lo = xa;
            while lo < xb {
                let cell = ((lo / self.dx) + 0.5).floor();
                let cell_hi = (cell + 0.5) * self.dx;
                let hi = xb.min(cell_hi);
                let len = hi - lo;
                let j = (cell as i64).rem_euclid(self.n as i64) as usize;
                dd[j] += d[0] * len / self.dx;
                dp[j] += d[1] * len / self.dx;
                if hi <= lo {
                    break;
                }
                lo = hi;
            }
        }
        (dd, dp)
    }
}

fn remove_mean(v: &mut [f64]) {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    v.iter_mut().for_each(|x| *x -= m);
}

/// Complex amplitudes A_k of a periodic sampled signal, x_j = Re Σ A_k e^{2πi jk/N}
/// (k = 0 … N/2; A_k = 2 X_k/N for 0 < k < N/2).
pub fn fourier(x: &[f64]) -> Vec<C> {
    let n = x.len();
    let mut b: Vec<C> = x.iter().map(|&v| C::new(v, 0.0)).collect();
    crate::fft::forward(&mut b);
    (0..=n / 2)
        .map(|k| {
            let f = if k == 0 || 2 * k == n { 1.0 } else { 2.0 };
            b[k] * (f / n as f64)
        })
        .collect()
}

/// The linear prediction of the per-pass change of a single-wavelength ripple (time_domain.md
/// §8.3): dΔ̂ = −(k/V)[(3/(5b)) W′ − (0.1/b)(W0/P0) P′], dψ̂ = −(k/V)(3/(2b³)) W0 s′,
/// s′ = (ρθ)′(K − 1)/K the migration across the head, for W′, P′, (ρθ)′ the linear
/// responses to the ripple (complex, same phase reference).
#[allow(clippy::too_many_arguments)]
pub fn linear_wear_prediction(
    k_per_energy: f64,
    speed_m_s: f64,
    b0_m: f64,
    conformity: f64,
    w0_w: f64,
    p0_n: f64,
    w_w: C,
    p_n: C,
    r_theta_m: C,
) -> [C; 2] {
    let f = -k_per_energy / speed_m_s;
    let s = r_theta_m * ((conformity - 1.0) / conformity);
    [
        f * (w_w * (3.0 / (5.0 * b0_m)) - p_n * (0.1 / b0_m * w0_w / p0_n)),
        f * s * (1.5 / b0_m.powi(3) * w0_w),
    ]
}

#[cfg(test)]
mod tests {
    #[test]
    fn overlap_integrals() {
        // ∫q0 q_b = (3/(4b))(1 − (b0/b)²/5) for b ≥ b0; shifted: slope term −3/(10 b0) s/(b0²/5).
        let gl = super::gauss16();
        let (b0, b) = (0.02, 0.021);
        let p = super::projections(b0, b, 0.0, &gl);
        assert!((p[0] - 0.75 / b * (1.0 - 0.2 * (b0 / b).powi(2))).abs() < 1e-10 * p[0]);
        let s = 1e-5;
        let p = super::projections(b0, b0, s, &gl);
        assert!(
            (p[1] / s - 1.5 / b0.powi(3)).abs() < 1e-3 * 1.5 / b0.powi(3),
            "{}",
            p[1] / s
        );
    }
}

#[cfg(test)]
mod deposit_tests {
    use super::*;

    #[test]
    fn deposit_of_a_harmonic_power_is_the_formula() {
        let fit_dummy = crate::rail::RailFit {
            vertical: crate::vfit::RationalFit {
                poles: vec![],
                residues: vec![vec![]],
            },
            lateral: crate::vfit::RationalFit {
                poles: vec![],
                residues: vec![vec![], vec![], vec![]],
            },
            max_relative_error: [0.0; 4],
            passivity_margin: 0.0,
            passivity_margin_freq_hz: 0.0,
            options: crate::rail::RailFitOptions::default(),
            moving: None,
        };
        let opts = CorrugationOptions {
            passes: 1,
            update_every: 1,
            law: WearLaw::FrictionalWork {
                coefficient_m3_per_j: 1.0,
            },
            traffic: vec![TrafficClass {
                speed_m_s: 27.8,
                load_n: 5e4,
                share: 1.0,
            }],
            section_length_m: 0.5,
            grid_spacing_m: 1e-3,
            run_in_m: 0.0,
            spectrum_every: 1,
            pass: PassOptions::default(),
            max_relative_update: 1.0,
        };
        let c = Corrugation::new(&Model::reference(), fit_dummy, opts).unwrap();
        let (v, h, l) = (27.8, 1e-5, 0.5);
        let n = (l / (v * h)) as usize + 2;
        let kw = 2.0 * std::f64::consts::PI / 0.05;
        let x: Vec<f64> = (0..n).map(|i| i as f64 * v * h).collect();
        let (w0, w1, p1) = (1349.0, C::new(-0.2, 0.3), C::new(-10.0, 30.0));
        let w: Vec<f64> = x
            .iter()
            .map(|&x| w0 + (w1 * C::from_polar(1.0, kw * x)).re)
            .collect();
        let p: Vec<f64> = x
            .iter()
            .map(|&x| 5e4 + (p1 * C::from_polar(1.0, kw * x)).re)
            .collect();
        let gl = gauss16();
        let b0 = 0.0231;
        let (dd, _) = c.deposit(
            &x,
            &w,
            &p,
            &vec![0.0; n],
            Deposit {
                b0,
                p0: 5e4,
                k: 1.0,
                kk: 1.0,
                v,
                h,
                gl: &gl,
            },
        );
        let got = fourier(&dd)[10];
        let pred = linear_wear_prediction(1.0, v, b0, 51.0, w0, 5e4, w1, p1, C::new(0.0, 0.0))[0];
        assert!((got - pred).norm() < 1e-2 * pred.norm(), "{got} vs {pred}");
    }
}
