//! Roughness input: sinusoidal ripple, measured profile, third-octave spectrum with random
//! phases (`docs/model/time_domain.md` §5).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{finite, positive, Error, Result};

/// A sinusoidal ripple Δ cos(2πx/λ), ψ cos(2πx/λ) (time_domain.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ripple {
    /// Normal amplitude Δ (m).
    pub displacement_m: f64,
    /// Rotation amplitude ψ (rad).
    pub rotation_rad: f64,
    /// Wavelength λ (m).
    pub wavelength_m: f64,
    /// Periods of raised-cosine fade-in (–).
    pub ramp_periods: f64,
    /// Whole periods after the fade-in before a fade-out of `ramp_periods`; `None`: no end.
    pub periods: Option<f64>,
}

/// A measured profile: x (m, strictly increasing), Δ (m), ψ (rad); zero outside, linear
/// between samples; optionally periodic with period x_last − x_first + spacing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    x_m: Vec<f64>,
    displacement_m: Vec<f64>,
    rotation_rad: Vec<f64>,
    periodic: bool,
}

/// One sinusoidal component of a synthetic roughness.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Component {
    /// Wavenumber k = 2π/λ (rad/m).
    pub wavenumber_per_m: f64,
    /// Amplitude of Δ (m).
    pub amplitude_m: f64,
    /// Phase (rad).
    pub phase_rad: f64,
}

/// Roughness along the rail (time_domain.md §5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Roughness {
    /// Smooth rail.
    Smooth,
    /// Sinusoidal ripple.
    Ripple(Ripple),
    /// Measured or evolving profile.
    Profile(Profile),
    /// Sum of sinusoids (from a spectrum), ψ = ratio × Δ.
    Sum {
        /// Components.
        components: Vec<Component>,
        /// ψ/Δ (rad/m).
        rotation_per_displacement_per_m: f64,
    },
}

/// Roughness at one position: Δ, ψ and their x-derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Δ (m).
    pub displacement_m: f64,
    /// ψ (rad).
    pub rotation_rad: f64,
    /// dΔ/dx (–).
    pub d_displacement: f64,
    /// dψ/dx (rad/m).
    pub d_rotation_per_m: f64,
}

impl Profile {
    /// From samples; errors name the first bad sample (time_domain.md §5).
    pub fn new(
        x_m: Vec<f64>,
        displacement_m: Vec<f64>,
        rotation_rad: Vec<f64>,
        periodic: bool,
    ) -> Result<Self> {
        if x_m.len() < 2 || displacement_m.len() != x_m.len() || rotation_rad.len() != x_m.len() {
            return Err(Error::BadProfile {
                what: "fewer than 2 samples or columns of different length",
                index: x_m.len().min(displacement_m.len()).min(rotation_rad.len()),
                x_m: f64::NAN,
            });
        }
        for i in 0..x_m.len() {
            if !(x_m[i].is_finite() && displacement_m[i].is_finite() && rotation_rad[i].is_finite())
            {
                return Err(Error::BadProfile {
                    what: "NaN or infinite value",
                    index: i,
                    x_m: x_m[i],
                });
            }
            if i > 0 && x_m[i] <= x_m[i - 1] {
                return Err(Error::BadProfile {
                    what: "x not strictly increasing",
                    index: i,
                    x_m: x_m[i],
                });
            }
        }
        Ok(Profile {
            x_m,
            displacement_m,
            rotation_rad,
            periodic,
        })
    }

    /// Period of a periodic profile: span + one spacing (m).
    pub fn period_m(&self) -> f64 {
        let n = self.x_m.len();
        self.x_m[n - 1] - self.x_m[0] + (self.x_m[1] - self.x_m[0])
    }

    /// Samples (x, Δ, ψ).
    pub fn samples(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.x_m, &self.displacement_m, &self.rotation_rad)
    }

    fn at(&self, x: f64) -> Sample {
        let n = self.x_m.len();
        let x0 = self.x_m[0];
        let mut x = x;
        if self.periodic {
            let p = self.period_m();
            x = x0 + (x - x0).rem_euclid(p);
        }
        if x < x0 || (!self.periodic && x > self.x_m[n - 1]) {
            return Sample::default();
        }
        // Uniform grids (the wear loop) are found directly; others by bisection.
        let dx = self.x_m[1] - self.x_m[0];
        let guess = ((x - x0) / dx) as usize;
        let i = if guess + 1 < n && self.x_m[guess] <= x && x < self.x_m[guess + 1] {
            guess
        } else {
            self.x_m.partition_point(|&v| v <= x).saturating_sub(1)
        };
        let (xa, da, pa, xb, db, pb) = if i + 1 < n {
            (
                self.x_m[i],
                self.displacement_m[i],
                self.rotation_rad[i],
                self.x_m[i + 1],
                self.displacement_m[i + 1],
                self.rotation_rad[i + 1],
            )
        } else {
            // periodic wrap: last sample to the first one period later
            (
                self.x_m[n - 1],
                self.displacement_m[n - 1],
                self.rotation_rad[n - 1],
                x0 + self.period_m(),
                self.displacement_m[0],
                self.rotation_rad[0],
            )
        };
        let t = (x - xa) / (xb - xa);
        Sample {
            displacement_m: da + t * (db - da),
            rotation_rad: pa + t * (pb - pa),
            d_displacement: (db - da) / (xb - xa),
            d_rotation_per_m: (pb - pa) / (xb - xa),
        }
    }
}

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): deterministic uniform numbers in [0, 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// Next uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Third-octave band centre wavelengths 10^{n/10} m and edges ×10^{∓1/20} (time_domain.md §5).
pub fn third_octave_centre_m(n: i32) -> f64 {
    10f64.powf(n as f64 / 10.0)
}

impl Roughness {
    /// A roughness from third-octave levels: `bands` of (band index n, centre 10^{n/10} m;
    /// level dB re 1 µm), `per_band` sinusoids per band with random phases from `seed`
    /// (time_domain.md §5).
    pub fn from_spectrum(
        bands: &[(i32, f64)],
        per_band: usize,
        seed: u64,
        rotation_per_displacement_per_m: f64,
    ) -> Result<Self> {
        if per_band == 0 {
            return Err(Error::InvalidParameter {
                name: "roughness.per_band",
                value: 0.0,
                allowed: "≥ 1".into(),
            });
        }
        finite(
            "roughness.rotation_per_displacement_per_m",
            rotation_per_displacement_per_m,
        )?;
        let mut rng = SplitMix64(seed);
        let mut components = Vec::new();
        for &(n, level_db) in bands {
            finite("roughness.level_db", level_db)?;
            let rms = 1e-6 * 10f64.powf(level_db / 20.0);
            let amp = rms * (2.0 / per_band as f64).sqrt();
            let lc = third_octave_centre_m(n);
            for j in 0..per_band {
                // log-spaced inside the band [lc 10^{-1/20}, lc 10^{1/20}]
                let t = (j as f64 + 0.5) / per_band as f64 - 0.5;
                let lam = lc * 10f64.powf(t / 10.0);
                components.push(Component {
                    wavenumber_per_m: 2.0 * PI / lam,
                    amplitude_m: amp,
                    phase_rad: 2.0 * PI * rng.next_f64(),
                });
            }
        }
        Ok(Roughness::Sum {
            components,
            rotation_per_displacement_per_m,
        })
    }

    /// The roughness made periodic on a section of length `period_m` (m) (time_domain.md
    /// §5.1, `roughness.periodic`): each sinusoid of a spectrum (`Sum`) has its wavenumber
    /// snapped to the nearest 2πm/L, m ≥ 1, so the section's wrap adds no jump. Sinusoids that
    /// land on the same m are merged into one of their summed power (amplitude √ΣA², the
    /// phase of their sum), so each bin keeps the power sent to it rather than a random-phase
    /// sum of it. Every other kind is returned unchanged.
    ///
    /// Errors: `period_m` not finite and > 0.
    pub fn periodic_on(&self, period_m: f64) -> Result<Roughness> {
        positive("corrugate.section_length_m", period_m)?;
        let Roughness::Sum {
            components,
            rotation_per_displacement_per_m,
        } = self
        else {
            return Ok(self.clone());
        };
        let k1 = 2.0 * PI / period_m;
        // (m, Σ A², Σ A e^{iφ}) in the order of first appearance.
        let mut bins: Vec<(u64, f64, (f64, f64))> = Vec::new();
        for c in components {
            let m = (c.wavenumber_per_m / k1).round().max(1.0) as u64;
            let (s, co) = c.phase_rad.sin_cos();
            let (a2, z) = (
                c.amplitude_m * c.amplitude_m,
                (c.amplitude_m * co, c.amplitude_m * s),
            );
            match bins.iter_mut().find(|b| b.0 == m) {
                Some(b) => {
                    b.1 += a2;
                    b.2 = (b.2 .0 + z.0, b.2 .1 + z.1);
                }
                None => bins.push((m, a2, z)),
            }
        }
        Ok(Roughness::Sum {
            components: bins
                .into_iter()
                .map(|(m, a2, z)| Component {
                    wavenumber_per_m: k1 * m as f64,
                    amplitude_m: a2.sqrt(),
                    phase_rad: z.1.atan2(z.0),
                })
                .collect(),
            rotation_per_displacement_per_m: *rotation_per_displacement_per_m,
        })
    }

    /// Roughness at rail position x (m).
    pub fn at(&self, x_m: f64) -> Sample {
        match self {
            Roughness::Smooth => Sample::default(),
            Roughness::Ripple(r) => {
                let k = 2.0 * PI / r.wavelength_m;
                let (env, denv) = ripple_envelope(r, x_m);
                let (s, c) = (k * x_m).sin_cos();
                Sample {
                    displacement_m: r.displacement_m * env * c,
                    rotation_rad: r.rotation_rad * env * c,
                    d_displacement: r.displacement_m * (denv * c - env * k * s),
                    d_rotation_per_m: r.rotation_rad * (denv * c - env * k * s),
                }
            }
            Roughness::Profile(p) => p.at(x_m),
            Roughness::Sum {
                components,
                rotation_per_displacement_per_m: ratio,
            } => {
                let (mut d, mut dd) = (0.0, 0.0);
                for c in components {
                    let (s, co) = (c.wavenumber_per_m * x_m + c.phase_rad).sin_cos();
                    d += c.amplitude_m * co;
                    dd -= c.amplitude_m * c.wavenumber_per_m * s;
                }
                Sample {
                    displacement_m: d,
                    rotation_rad: ratio * d,
                    d_displacement: dd,
                    d_rotation_per_m: ratio * dd,
                }
            }
        }
    }

    /// Shortest wavelength present (m), for the contact-length and step checks.
    pub fn shortest_wavelength_m(&self) -> Option<f64> {
        match self {
            Roughness::Smooth => None,
            Roughness::Ripple(r) => Some(r.wavelength_m),
            Roughness::Profile(p) => {
                // Nyquist wavelength of the sampling: two spacings.
                let dx = p
                    .x_m
                    .windows(2)
                    .map(|w| w[1] - w[0])
                    .fold(f64::INFINITY, f64::min);
                Some(2.0 * dx)
            }
            Roughness::Sum { components, .. } => components
                .iter()
                .map(|c| 2.0 * PI / c.wavenumber_per_m)
                .reduce(f64::min),
        }
    }

    /// Validate against the contact half-length a (m): λ ≥ 2πa (time_domain.md §5).
    /// Profiles are checked on their content by the caller (sampling may be finer).
    pub fn check_wavelength(&self, a_m: f64) -> Result<()> {
        if let Roughness::Ripple(r) = self {
            positive("ripple.wavelength_m", r.wavelength_m)?;
            finite("ripple.displacement_m", r.displacement_m)?;
            finite("ripple.rotation_rad", r.rotation_rad)?;
            if !(r.ramp_periods.is_finite() && r.ramp_periods >= 0.0) {
                return Err(Error::InvalidParameter {
                    name: "ripple.ramp_periods",
                    value: r.ramp_periods,
                    allowed: "finite and ≥ 0".into(),
                });
            }
        }
        let limit = 2.0 * PI * a_m;
        match self {
            Roughness::Ripple(_) | Roughness::Sum { .. } => {
                if let Some(l) = self.shortest_wavelength_m() {
                    if l < limit {
                        return Err(Error::WavelengthTooShort {
                            wavelength_m: l,
                            limit_m: limit,
                        });
                    }
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }
}

/// Raised-cosine fade-in (and fade-out after `periods`) of a ripple, and its x-derivative.
fn ripple_envelope(r: &Ripple, x: f64) -> (f64, f64) {
    let lr = r.ramp_periods * r.wavelength_m;
    if x < 0.0 {
        return (0.0, 0.0);
    }
    let ramp = |s: f64| -> (f64, f64) {
        if lr <= 0.0 || s >= lr {
            (1.0, 0.0)
        } else {
            let u = PI * s / lr;
            (0.5 * (1.0 - u.cos()), 0.5 * PI / lr * u.sin())
        }
    };
    let (e1, d1) = ramp(x);
    match r.periods {
        None => (e1, d1),
        Some(n) => {
            let end = lr + n * r.wavelength_m;
            if x <= end {
                (e1, d1)
            } else if x >= end + lr {
                (0.0, 0.0)
            } else {
                let (e2, d2) = ramp(x - end);
                (1.0 - e2, -d2)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_profiles_are_rejected_with_the_sample() {
        let e = Profile::new(vec![0.0, 1.0, 1.0], vec![0.0; 3], vec![0.0; 3], false).unwrap_err();
        assert!(matches!(e, Error::BadProfile { index: 2, .. }));
        let e = Profile::new(
            vec![0.0, 1.0, 2.0],
            vec![0.0, f64::NAN, 0.0],
            vec![0.0; 3],
            false,
        )
        .unwrap_err();
        assert!(matches!(e, Error::BadProfile { index: 1, .. }));
    }

    #[test]
    fn spectrum_band_rms_is_the_level() {
        // 0 dB re 1 µm in one band: rms over a long window = 1 µm (to 2 %).
        let r = Roughness::from_spectrum(&[(-10, 0.0)], 4, 7, 0.0).unwrap();
        let n = 200_000;
        let ms: f64 = (0..n)
            .map(|i| r.at(i as f64 * 1e-4).displacement_m.powi(2))
            .sum::<f64>()
            / n as f64;
        assert!((ms.sqrt() / 1e-6 - 1.0).abs() < 0.02, "{}", ms.sqrt());
        let r2 = Roughness::from_spectrum(&[(-10, 0.0)], 4, 7, 0.0).unwrap();
        assert_eq!(r, r2);
    }

    /// Third-octave levels (dB re 1 µm) of Δ sampled at `n` points over the periodic section
    /// `l` (m): a direct DFT, the power of each bin summed into the bands of centre 10^{b/10} m,
    /// edges ×10^{∓1/20} (time_domain.md §5.1, §8.4), for the bands from 2Δx to l/2.
    fn section_levels(r: &Roughness, l: f64, n: usize) -> Vec<(i32, f64)> {
        let d: Vec<f64> = (0..n)
            .map(|j| r.at(j as f64 * l / n as f64).displacement_m)
            .collect();
        let power: Vec<f64> = (1..n / 2)
            .map(|k| {
                let (mut re, mut im) = (0.0, 0.0);
                for (j, x) in d.iter().enumerate() {
                    let a = -2.0 * PI * (k * j) as f64 / n as f64;
                    re += x * a.cos();
                    im += x * a.sin();
                }
                // one-sided: a cos of amplitude A has mean square A²/2 = 2|X_k|²/n²
                2.0 * (re * re + im * im) / (n * n) as f64
            })
            .collect();
        let lo = (10.0 * (2.0 * l / n as f64).log10()).ceil() as i32;
        let hi = (10.0 * (l / 2.0).log10()).floor() as i32;
        (lo..=hi)
            .map(|b| {
                let lc = third_octave_centre_m(b);
                let (a, z) = (lc * 10f64.powf(-0.05), lc * 10f64.powf(0.05));
                let p: f64 = power
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| {
                        let lam = l / (*k + 1) as f64;
                        lam >= a && lam < z
                    })
                    .map(|(_, p)| p)
                    .sum();
                (b, 10.0 * (p.max(1e-40) / 1e-12).log10())
            })
            .collect()
    }

    #[test]
    fn periodic_spectrum_has_no_wrap_leakage() {
        // time_domain.md §5.1, `roughness.periodic`: bands 25–100 mm (n = −16 … −10) at 0 dB
        // re 1 µm, 4 sinusoids per band, on corrugate's default section (0.5 m, 1 mm grid).
        // As generated, the sinusoids are not periodic on the section and the wrap's jump
        // leaks into the bands outside them (measured: up to −14.9 dB re 1 µm); snapped to
        // 2πm/L (sinusoids on one bin merged with their summed power) the leakage is rounding
        // only: below −150 dB (measured −264 dB) in every band outside. Inside, the levels
        // move only where a sinusoid near a band edge lands on a bin of the neighbouring band
        // (0.5 m has one bin in the 63 mm band): measured 0.00, 0.00, 0.00, +0.97, −3.01,
        // +0.97, 0.00 dB (as generated −2.24 … +1.77 dB); asserted within 4 dB.
        let bands: Vec<(i32, f64)> = (-16..=-10).map(|b| (b, 0.0)).collect();
        let r = Roughness::from_spectrum(&bands, 4, 3, 65.4).unwrap();
        let (l, n) = (0.5, 500);
        let outside = |lv: &[(i32, f64)]| {
            lv.iter()
                .filter(|(b, _)| !(-16..=-10).contains(b))
                .map(|x| x.1)
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let raw = section_levels(&r, l, n);
        let raw_inside: Vec<f64> = raw
            .iter()
            .filter(|(b, _)| (-16..=-10).contains(b))
            .map(|x| x.1)
            .collect();
        let snapped_r = r.periodic_on(l).unwrap();
        let snapped = section_levels(&snapped_r, l, n);
        let inside: Vec<f64> = snapped
            .iter()
            .filter(|(b, _)| (-16..=-10).contains(b))
            .map(|x| x.1)
            .collect();
        eprintln!(
            "largest level outside the bands: as generated {:.1} dB, periodic {:.1} dB re 1 µm; \
             in-band levels as generated {raw_inside:.2?}, periodic {inside:.2?}",
            outside(&raw),
            outside(&snapped)
        );
        assert!(outside(&raw) > -60.0, "the test must see the leakage");
        assert!(outside(&snapped) < -150.0, "{}", outside(&snapped));
        assert!(inside.iter().all(|x| x.abs() < 4.0), "{inside:?}");
        // Other kinds are unchanged, and the default (not periodic) is the generated profile.
        assert_eq!(Roughness::Smooth.periodic_on(l).unwrap(), Roughness::Smooth);
        assert!(r.periodic_on(0.0).is_err());
    }
}
