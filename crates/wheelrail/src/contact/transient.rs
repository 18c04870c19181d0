//! Transient creep: brush-model factors R_A(κ), R_B(κ) and the first-order lag
//! (`docs/model/contact.md` §3.5; source `docs/model/reconstruction/contact.md` §3.5).
//!
//! Harmonic creepage at wavenumber k = ω/V on the ellipse, brush model (Kalker's
//! simplified theory), strip by strip with half-length ℓ(y) = a√(1 − y²/b²) and
//! z = 2ikℓ:
//!
//! - constant rigid slip: R0(z) = 2(z − 1 + e^{−z})/z²,
//! - linear slip ξs·x (spin → lateral): R1(z) = 6(1 + e^{−z})/z² − 12(1 − e^{−z})/z³,
//!
//! and their ellipse averages, independent of the brush flexibility (κ = ωa/V):
//!
//! - R_A(κ) = ¾ ∫₋₁¹ (1 − t²) R0(2iκ√(1 − t²)) dt,
//! - R_B(κ) = 8/(3π) ∫₋₁¹ (1 − t²)^{3/2} R1(2iκ√(1 − t²)) dt.
//!
//! Evaluated with t = cos θ, which removes the square-root endpoint behaviour:
//! R_A = (3/2)∫₀^{π/2} sin³θ R0(2iκ sin θ) dθ, R_B = 16/(3π) ∫₀^{π/2} sin⁴θ R1(2iκ sin θ) dθ,
//! by composite 20-point Gauss–Legendre with 2 + ⌈|κ|/2⌉ panels, converged to ≈ 1e-13
//! (tested against twice the panels up to κ = 30). R0, R1 use their Taylor series for
//! |z| < 0.2 (cancellation). Low-frequency slopes: R_A ≈ 1 − iκ·3π/16,
//! R_B ≈ 1 − iκ·128/(45π) (= 0.905).
//!
//! Closed forms (contact.md §3.5): R_A = −3πi/(8κ) + (3π/(8κ²))[𝐇₁(2κ) + iJ₁(2κ)],
//! R_B = [−2 − 4J₀(2κ) + 4i𝐇₀(2κ)]/κ² + 6[J₁(2κ) − i𝐇₁(2κ)]/κ³ (Bessel J, Struve 𝐇).
//! For |κ| ≥ 16 their large-argument expansions are used, so that the cost is bounded for
//! every κ (the quadrature's grows linearly with κ).

use crate::error::{Error, Result};
use crate::numerics::chebyshev::Chebyshev;
use crate::numerics::gauss::GaussLegendre;
use crate::params::Transient;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Gauss–Legendre points per panel.
const GL_POINTS: usize = 20;

/// Below this |z| the Taylor series of R0, R1 are used.
const SERIES_RADIUS: f64 = 0.2;

/// Terms of the Taylor series (error < 0.2¹⁶/16! ≈ 3e-25 relative).
const SERIES_TERMS: usize = 16;

/// Strip shape function for constant rigid slip, R0(z) = 2(z − 1 + e^{−z})/z² (–).
pub fn strip_r0(z: Complex64) -> Complex64 {
    if z.norm() < SERIES_RADIUS {
        // R0 = 2 Σ_{m≥0} (−z)^m/(m+2)!
        let mut sum = Complex64::new(0.0, 0.0);
        let mut term = Complex64::new(0.5, 0.0); // 1/2!
        for m in 0..SERIES_TERMS {
            sum += term;
            term *= -z / ((m + 3) as f64);
        }
        2.0 * sum
    } else {
        2.0 * (z - 1.0 + (-z).exp()) / (z * z)
    }
}

/// Strip shape function for linear slip ξs·x, R1(z) = 6(1 + e^{−z})/z² − 12(1 − e^{−z})/z³ (–).
pub fn strip_r1(z: Complex64) -> Complex64 {
    if z.norm() < SERIES_RADIUS {
        // R1 = Σ_{m≥0} (−1)^m 6(m+1)/(m+3)! z^m
        let mut sum = Complex64::new(0.0, 0.0);
        let mut pow = Complex64::new(1.0, 0.0); // (−z)^m
        let mut fact = 6.0; // (m+3)!
        for m in 0..SERIES_TERMS {
            sum += pow * (6.0 * (m + 1) as f64 / fact);
            pow *= -z;
            fact *= (m + 4) as f64;
        }
        sum
    } else {
        let e = (-z).exp();
        6.0 * (1.0 + e) / (z * z) - 12.0 * (1.0 - e) / (z * z * z)
    }
}

/// The 20-point Gauss–Legendre rule ([`crate::numerics::gauss::GaussLegendre`]), built once.
fn rule() -> &'static GaussLegendre {
    static RULE: OnceLock<GaussLegendre> = OnceLock::new();
    // n = 20 ≥ 1 cannot fail; the 1-point rule stands in for the impossible error.
    RULE.get_or_init(|| GaussLegendre::new(GL_POINTS).unwrap_or_else(|_| GaussLegendre::midpoint()))
}

/// ∫₀^{π/2} f(θ) dθ by composite Gauss–Legendre with `panels` panels.
fn integrate_quarter(panels: usize, f: impl Fn(f64) -> Complex64) -> Complex64 {
    let r = rule();
    let (x, w) = (r.nodes(), r.weights());
    let h = 0.5 * PI / panels as f64;
    let mut sum = Complex64::new(0.0, 0.0);
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for (xi, wi) in x.iter().zip(w) {
            sum += f(mid + 0.5 * h * xi) * (0.5 * h * wi);
        }
    }
    sum
}

fn panels_for(kappa: f64) -> usize {
    2 + (kappa.abs() / 2.0).ceil() as usize
}

fn brush_with_panels(kappa: f64, panels: usize) -> (Complex64, Complex64) {
    let ik2 = Complex64::new(0.0, 2.0 * kappa);
    let ra = integrate_quarter(panels, |th| {
        let s = th.sin();
        strip_r0(ik2 * s) * (s * s * s)
    }) * 1.5;
    let rb = integrate_quarter(panels, |th| {
        let s = th.sin();
        strip_r1(ik2 * s) * (s * s * s * s)
    }) * (16.0 / (3.0 * PI));
    (ra, rb)
}

/// Brush-model ellipse factors (R_A(κ), R_B(κ)) at reduced frequency κ = ωa/V (–)
/// (contact.md §3.5). R_A multiplies C11, C22; R_B multiplies the C23 spin term of Q_y.
///
/// Evaluation: κ = 0 exactly (1, 1); 0 < κ ≤ 8 a Chebyshev expansion (≈ 0.2 µs);
/// |κ| ≥ 16 the large-κ expansions (≈ 0.2 µs); otherwise the quadrature (≤ 45 µs). The cost
/// is bounded for every finite κ.
pub fn brush_factors(kappa: f64) -> Result<(Complex64, Complex64)> {
    if !kappa.is_finite() {
        return Err(Error::InvalidParameter {
            name: "reduced frequency κ",
            value: kappa,
            allowed: "finite".to_string(),
        });
    }
    if kappa == 0.0 {
        // the steady limit, exactly (R0(0) = R1(0) = 1)
        return Ok((Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0)));
    }
    if (0.0..=CHEB_KAPPA_MAX).contains(&kappa) {
        return Ok(chebyshev().eval(kappa));
    }
    if kappa.abs() >= ASYMPTOTIC_KAPPA_MIN {
        // contact.md §3.5 "Large-κ limit"; R(−κ) = conj R(κ)
        let (ra, rb) = asymptotic(kappa.abs());
        return Ok(if kappa > 0.0 {
            (ra, rb)
        } else {
            (ra.conj(), rb.conj())
        });
    }
    Ok(brush_with_panels(kappa, panels_for(kappa)))
}

/// Lower end of the asymptotic range: for |κ| ≥ 16 the brush factors come from their
/// large-κ expansions (contact.md §3.5 "Large-κ limit"), whose truncation error there is
/// below 2e-15 relative; for 8 < |κ| < 16 the quadrature (at most 10 panels) is used.
pub const ASYMPTOTIC_KAPPA_MIN: f64 = 16.0;

/// Terms of the Struve 𝐊₀, 𝐊₁ expansions (DLMF 11.6.1).
const STRUVE_K_TERMS: usize = 12;

/// Terms of the Hankel H₀⁽²⁾, H₁⁽²⁾ expansions (DLMF 10.17.6).
const HANKEL_TERMS: usize = 16;

/// Struve functions of the second kind 𝐊₀(x), 𝐊₁(x) for large x > 0 by their asymptotic
/// series (DLMF 11.6.1; contact.md §3.5): 𝐊₀ ~ (2/(πx)) Σ d_k x^{−2k}, d_0 = 1,
/// d_{k+1} = −(2k+1)² d_k; 𝐊₁ ~ (2/π) Σ e_k x^{−2k}, e_0 = 1, e_{k+1} = (2k+1)(1−2k) e_k.
fn struve_k01_large(x: f64) -> (f64, f64) {
    let inv2 = 1.0 / (x * x);
    let (mut k0, mut k1) = (0.0, 0.0);
    let (mut d, mut e, mut p) = (1.0, 1.0, 1.0);
    for k in 0..STRUVE_K_TERMS {
        k0 += d * p;
        k1 += e * p;
        let m = (2 * k + 1) as f64;
        d *= -m * m;
        e *= m * (1.0 - 2.0 * k as f64);
        p *= inv2;
    }
    (2.0 / (PI * x) * k0, 2.0 / PI * k1)
}

/// Hankel functions H₀⁽²⁾(x), H₁⁽²⁾(x) for large x > 0 by their asymptotic series
/// (DLMF 10.17.6; contact.md §3.5): (2/(πx))^{1/2} e^{−i(x − νπ/2 − π/4)} Σ (−i)^k a_k(ν)/x^k,
/// a_0 = 1, a_{k+1} = a_k (4ν² − (2k+1)²)/(8(k+1)).
fn hankel2_01_large(x: f64) -> (Complex64, Complex64) {
    let inv = 1.0 / x;
    let mi = Complex64::new(0.0, -1.0);
    let (mut s0, mut s1) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
    let (mut a0, mut a1) = (1.0, 1.0);
    let mut p = Complex64::new(1.0, 0.0); // (−i/x)^k
    for k in 0..HANKEL_TERMS {
        s0 += p * a0;
        s1 += p * a1;
        let m = (2 * k + 1) as f64;
        let den = 8.0 * (k + 1) as f64;
        a0 *= -m * m / den;
        a1 *= (4.0 - m * m) / den;
        p *= mi * inv;
    }
    // e^{−ix} e^{iπ/4} and e^{−ix} e^{i3π/4}, without rounding x − π/4 for large x
    let (sin_x, cos_x) = x.sin_cos();
    let e = Complex64::new(cos_x, -sin_x) * (2.0 / (PI * x)).sqrt();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    (
        e * Complex64::new(h, h) * s0,
        e * Complex64::new(-h, h) * s1,
    )
}

/// The large-κ expansions of (R_A, R_B) for κ > 0 (contact.md §3.5 "Large-κ limit"):
/// R_A = −3πi/(8κ) + (3π/(8κ²)) [𝐊₁(2κ) + i H₁⁽²⁾(2κ)],
/// R_B = [−2 + 4i𝐊₀(2κ) − 4H₀⁽²⁾(2κ)]/κ² + 6[H₁⁽²⁾(2κ) − i𝐊₁(2κ)]/κ³.
fn asymptotic(kappa: f64) -> (Complex64, Complex64) {
    let x = 2.0 * kappa;
    let (k0, k1) = struve_k01_large(x);
    // The oscillating (Hankel) part is O(κ^{−5/2}) against the O(κ^{−1}), O(κ^{−2}) leading
    // terms: beyond κ = 1e20 it is below 1e-30 of them and is dropped (it would need
    // sin(2κ) of an infinite 2κ near f64::MAX).
    let (h0, h1) = if kappa < 1e20 {
        hankel2_01_large(x)
    } else {
        (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0))
    };
    let i = Complex64::new(0.0, 1.0);
    let inv = 1.0 / kappa;
    let inv2 = inv * inv;
    let ra = -i * (3.0 * PI / 8.0 * inv) + (k1 + i * h1) * (3.0 * PI / 8.0 * inv2);
    let rb =
        (Complex64::new(-2.0, 4.0 * k0) - 4.0 * h0) * inv2 + (h1 - i * k1) * (6.0 * inv2 * inv);
    (ra, rb)
}

/// The brush factors (R_A, R_B) from their large-κ expansions (contact.md §3.5
/// "Large-κ limit"), as [`brush_factors`] uses them for |κ| ≥ [`ASYMPTOTIC_KAPPA_MIN`].
/// Defined for every finite κ > 0; its truncation error (against the closed forms in
/// Bessel and Struve functions) is ≤ 2e-15 relative for κ ≥ 16, 2e-12 at κ = 12 and
/// 6e-8 at κ = 8, so below the switch it is for tests only.
pub fn brush_factors_asymptotic(kappa: f64) -> Result<(Complex64, Complex64)> {
    if !(kappa.is_finite() && kappa > 0.0) {
        return Err(Error::InvalidParameter {
            name: "reduced frequency κ",
            value: kappa,
            allowed: "finite and > 0 (the large-κ expansion)".to_string(),
        });
    }
    Ok(asymptotic(kappa))
}

/// Upper end of the Chebyshev range of the brush factors (κ = 8 is 10 kHz at a = 3.5 mm,
/// V = 27.8 m/s); above it the quadrature is used up to [`ASYMPTOTIC_KAPPA_MIN`], the
/// large-κ expansions beyond.
pub const CHEB_KAPPA_MAX: f64 = 8.0;

/// Degree of the Chebyshev expansion (coefficients fall below 1e-16 of R(0) by n ≈ 34).
const CHEB_DEGREE: usize = 48;

/// Chebyshev expansions of R_A and R_B on κ ∈ [0, κ_max], built once by interpolation at
/// the Chebyshev–Gauss nodes from the quadrature itself. R_A, R_B are entire functions of κ,
/// so the expansion converges geometrically; its error against the quadrature is below
/// 1e-13 (tested), far below the quadrature's own accuracy. Cost: one Clenshaw recurrence
/// (≈ 0.1 µs) instead of 60–120 complex exponentials.
struct BrushSeries {
    ra: Chebyshev,
    rb: Chebyshev,
}

impl BrushSeries {
    fn build() -> Self {
        let kappas = Chebyshev::nodes(CHEB_DEGREE, CHEB_KAPPA_MAX);
        let (fa, fb): (Vec<Complex64>, Vec<Complex64>) = kappas
            .iter()
            .map(|&kappa| brush_with_panels(kappa, panels_for(kappa) + 2))
            .unzip();
        BrushSeries {
            ra: Chebyshev::fit(&fa, CHEB_KAPPA_MAX),
            rb: Chebyshev::fit(&fb, CHEB_KAPPA_MAX),
        }
    }

    fn eval(&self, kappa: f64) -> (Complex64, Complex64) {
        (self.ra.eval(kappa), self.rb.eval(kappa))
    }
}

fn chebyshev() -> &'static BrushSeries {
    static CHEB: OnceLock<BrushSeries> = OnceLock::new();
    CHEB.get_or_init(BrushSeries::build)
}

/// The brush factors by direct quadrature (no Chebyshev, no expansion), for tests; its
/// cost grows linearly with |κ| (2 + ⌈|κ|/2⌉ panels of 20 points).
pub fn brush_factors_quadrature(kappa: f64) -> (Complex64, Complex64) {
    brush_with_panels(kappa, panels_for(kappa) + 2)
}

/// First-order lag 1/(1 + iκ ℓ_r/a) (contact.md §3.5 "Alternative"), applied to both
/// R_A and R_B.
pub fn first_order_lag(kappa: f64, relaxation_length_over_a: f64) -> Complex64 {
    1.0 / Complex64::new(1.0, kappa * relaxation_length_over_a)
}

/// Reduced frequency κ = ωa/V = 2πf·a/V (–) for frequency f (Hz), semi-axis a along the
/// rolling direction (m) and speed V (m/s).
pub fn reduced_frequency(freq_hz: f64, a_m: f64, speed_m_s: f64) -> Result<f64> {
    if !(speed_m_s.is_finite() && speed_m_s > 0.0) {
        return Err(Error::InvalidParameter {
            name: "speed",
            value: speed_m_s,
            allowed: "finite and > 0".to_string(),
        });
    }
    if !(freq_hz.is_finite() && freq_hz >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "frequency",
            value: freq_hz,
            allowed: "finite and ≥ 0".to_string(),
        });
    }
    Ok(2.0 * PI * freq_hz * a_m / speed_m_s)
}

/// Transient factors (R_A, R_B) of the chosen model at reduced frequency κ (–):
/// brush model, first-order lag (same factor for both), or (1, 1) for [`Transient::Off`]
/// (`docs/model/contact.md` §3.5). [`Transient::Kalker`] has one factor per coefficient and
/// depends on the patch: use [`factor_matrix`] ([`Error::InvalidParameter`] here).
pub fn transient_factors(model: &Transient, kappa: f64) -> Result<(Complex64, Complex64)> {
    match *model {
        Transient::Brush => brush_factors(kappa),
        Transient::FirstOrderLag {
            relaxation_length_over_a,
        } => {
            if !(relaxation_length_over_a.is_finite() && relaxation_length_over_a >= 0.0) {
                return Err(Error::InvalidParameter {
                    name: "relaxation_length_over_a",
                    value: relaxation_length_over_a,
                    allowed: "finite and ≥ 0".to_string(),
                });
            }
            let r = first_order_lag(kappa, relaxation_length_over_a);
            Ok((r, r))
        }
        Transient::Off => Ok((Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0))),
        Transient::Kalker { cells_per_axis } => Err(Error::InvalidParameter {
            name: "transient (kalker)",
            value: cells_per_axis as f64,
            allowed: "a model with two factors (brush, lag, off); Kalker's non-steady factors \
                      depend on the patch (transient::factor_matrix)"
                .to_string(),
        }),
    }
}

/// The per-entry transient factors T (–) that multiply a quasi-static linearised law,
/// S_ij(ω) = T_ij S_ij(0), rows Q_x, Q_y, M_z, columns ξx, ξy, ξs, at reduced frequency κ on
/// a patch of ratio g = a/b and Poisson's ratio ν (`exact_law.md` §3.1):
///
/// - brush (`contact.md` §3.5): the creepage columns R_A(κ), the spin column R_B(κ);
/// - first-order lag: r(κ) everywhere; off: 1;
/// - Kalker (`exact_contact.md` §10): [`crate::contact::harmonic::factor_matrix`] of the
///   harmonic ratios C_ij(κ)/C_ij(0) of the patch (tabulated once per (g, ν)).
pub fn factor_matrix(
    model: &Transient,
    kappa: f64,
    g: f64,
    poisson_ratio: f64,
) -> Result<[[Complex64; 3]; 3]> {
    match *model {
        Transient::Kalker { cells_per_axis } => {
            let table = crate::contact::harmonic::table(g, poisson_ratio, cells_per_axis)?;
            Ok(crate::contact::harmonic::factor_matrix(
                &table.ratios(kappa)?,
            ))
        }
        _ => {
            let (ra, rb) = transient_factors(model, kappa)?;
            Ok([[ra, ra, rb]; 3])
        }
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn chebyshev_matches_quadrature_to_1e13() {
        let mut worst: f64 = 0.0;
        for i in 0..=4000 {
            let kappa = CHEB_KAPPA_MAX * i as f64 / 4000.0;
            let (a, b) = brush_factors(kappa).expect("finite");
            let (qa, qb) = brush_factors_quadrature(kappa);
            worst = worst.max((a - qa).norm()).max((b - qb).norm());
        }
        assert!(worst < 1e-13, "worst {worst}");
        // beyond the range the quadrature is used and stays continuous
        let (a, _) = brush_factors(CHEB_KAPPA_MAX * (1.0 + 1e-12)).expect("finite");
        let (c, _) = brush_factors(CHEB_KAPPA_MAX).expect("finite");
        assert!((a - c).norm() < 1e-12);
    }

    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        for arg in [0.0, 0.7, 1.57, 3.0] {
            let z = Complex64::from_polar(SERIES_RADIUS, arg);
            let e = (-z).exp();
            let r0 = 2.0 * (z - 1.0 + e) / (z * z);
            let r1 = 6.0 * (1.0 + e) / (z * z) - 12.0 * (1.0 - e) / (z * z * z);
            let z_in = z * (1.0 - 1e-12);
            assert!((strip_r0(z_in) - r0).norm() < 1e-10);
            assert!((strip_r1(z_in) - r1).norm() < 1e-9);
        }
        assert!((strip_r0(Complex64::new(0.0, 0.0)) - 1.0).norm() < 1e-16);
        assert!((strip_r1(Complex64::new(0.0, 0.0)) - 1.0).norm() < 1e-16);
    }

    fn rel(a: Complex64, b: Complex64) -> f64 {
        (a - b).norm() / b.norm()
    }

    /// contact.md §3.5 "Large-κ limit": on both sides of the switch κ = 16 the expansion
    /// equals the quadrature to ≤ 1e-10 relative (measured ≈ 1e-12, the quadrature's own
    /// error), and brush_factors is continuous across it.
    #[test]
    fn asymptotic_matches_quadrature_at_the_switch() {
        let mut worst: f64 = 0.0;
        for i in 0..=240 {
            // 14 ≤ κ ≤ 74: the quadrature side (14..16) and the asymptotic side
            let kappa = 14.0 + 0.25 * i as f64;
            let (a, b) = brush_factors_asymptotic(kappa).expect("κ > 0");
            let (qa, qb) = brush_factors_quadrature(kappa);
            worst = worst.max(rel(a, qa)).max(rel(b, qb));
        }
        assert!(worst <= 1e-10, "worst relative difference {worst:e}");
        let k = ASYMPTOTIC_KAPPA_MIN;
        for kappa in [k * (1.0 - 1e-12), k, k * (1.0 + 1e-12)] {
            let (a, b) = brush_factors_asymptotic(kappa).expect("κ > 0");
            let (qa, qb) = brush_factors_quadrature(kappa);
            assert!(rel(a, qa) <= 1e-10 && rel(b, qb) <= 1e-10, "κ = {kappa}");
        }
        let (a_lo, b_lo) = brush_factors(k * (1.0 - 1e-12)).expect("finite");
        let (a_hi, b_hi) = brush_factors(k * (1.0 + 1e-12)).expect("finite");
        assert!(rel(a_lo, a_hi) <= 1e-10 && rel(b_lo, b_hi) <= 1e-10);
        // the switch is taken: exactly the expansion at and above κ_asym
        assert_eq!(brush_factors(k).expect("finite"), asymptotic(k));
        assert_eq!(
            brush_factors(-2.0 * k).expect("finite").0,
            asymptotic(2.0 * k).0.conj()
        );
    }

    /// Every finite κ gives finite factors, and the extreme ones their leading terms
    /// R_A → −3πi/(8κ), R_B → −2/κ² (contact.md §3.5).
    #[test]
    fn extreme_kappa_is_finite_and_leading_order() {
        for kappa in [1e3, 1e8, 1e15, 1e30, 1e200, f64::MAX] {
            let (a, b) = brush_factors(kappa).expect("finite");
            assert!(a.is_finite() && b.is_finite(), "κ = {kappa:e}");
        }
        let kappa = 1e12;
        let (a, b) = brush_factors(kappa).expect("finite");
        assert!((a * kappa - Complex64::new(0.0, -3.0 * PI / 8.0)).norm() < 1e-11);
        // κ²R_B + 2 is the oscillation −4H₀⁽²⁾(2κ), of amplitude 4/√(πκ), plus O(1/κ)
        let osc = 4.0 / (PI * kappa).sqrt();
        let d = (b * kappa * kappa - Complex64::new(-2.0, 0.0)).norm();
        assert!(
            d <= 1.001 * osc && d >= 0.999 * osc - 1e-11,
            "{d:e} vs {osc:e}"
        );
        assert!(brush_factors_asymptotic(0.0).is_err());
        assert!(brush_factors_asymptotic(f64::NAN).is_err());
    }

    #[test]
    fn quadrature_converged() {
        for kappa in [0.05, 0.5, 2.0, 7.0, 30.0] {
            let (a1, b1) = brush_with_panels(kappa, panels_for(kappa));
            let (a2, b2) = brush_with_panels(kappa, 2 * panels_for(kappa));
            assert!((a1 - a2).norm() < 1e-13, "κ = {kappa}");
            assert!((b1 - b2).norm() < 1e-13, "κ = {kappa}");
        }
    }
}
