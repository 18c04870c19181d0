//! Chebyshev interpolation of a smooth complex function on [0, x_max]: the fit at the
//! Chebyshev points of the first kind and the evaluation by Clenshaw's recurrence (Trefethen,
//! *Approximation Theory and Approximation Practice*, SIAM 2013, ch. 3–4). Used for the brush
//! factors (`contact.md` §3.5) and the harmonic Kalker factors (`exact_law.md` §3).

use num_complex::Complex64;
use std::f64::consts::PI;

/// A Chebyshev series Σ c_j T_j(t), t = 2x/x_max − 1, on [0, x_max].
#[derive(Debug, Clone, PartialEq)]
pub struct Chebyshev {
    coeffs: Vec<Complex64>,
    x_max: f64,
}

impl Chebyshev {
    /// The n interpolation points x_k = ½ x_max (cos(π(k + ½)/n) + 1), k = 0 … n − 1 (the
    /// Chebyshev points of the first kind mapped to [0, x_max]).
    pub fn nodes(n: usize, x_max: f64) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = (PI * (k as f64 + 0.5) / n as f64).cos();
                0.5 * x_max * (t + 1.0)
            })
            .collect()
    }

    /// The interpolant of the values f(x_k) at [`Chebyshev::nodes`]`(values.len(), x_max)`:
    /// c_j = (2 − δ_j0)/n Σ_k f_k cos(πj(k + ½)/n).
    pub fn fit(values: &[Complex64], x_max: f64) -> Self {
        let n = values.len();
        let mut coeffs = vec![Complex64::new(0.0, 0.0); n];
        for (j, cj) in coeffs.iter_mut().enumerate() {
            let mut s = Complex64::new(0.0, 0.0);
            for (k, fk) in values.iter().enumerate() {
                let c = (PI * j as f64 * (k as f64 + 0.5) / n as f64).cos();
                s += fk * c;
            }
            let scale = if j == 0 { 1.0 } else { 2.0 } / n as f64;
            *cj = s * scale;
        }
        Chebyshev { coeffs, x_max }
    }

    /// The upper end x_max of the interval.
    pub fn x_max(&self) -> f64 {
        self.x_max
    }

    /// The coefficients c_j.
    pub fn coefficients(&self) -> &[Complex64] {
        &self.coeffs
    }

    /// The series at x (Clenshaw's recurrence); meaningful for x in [0, x_max].
    pub fn eval(&self, x: f64) -> Complex64 {
        let t = 2.0 * x / self.x_max - 1.0;
        let z = Complex64::new(0.0, 0.0);
        let (mut b1, mut b2) = (z, z);
        let t2 = 2.0 * t;
        for j in (1..self.coeffs.len()).rev() {
            let b0 = self.coeffs[j] + b1 * t2 - b2;
            b2 = b1;
            b1 = b0;
        }
        match self.coeffs.first() {
            Some(c0) => c0 + b1 * t - b2,
            None => z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_an_analytic_function_spectrally() {
        // f(x) = e^{−ix}/(1 + x) on [0, 6]: analytic inside the Bernstein ellipse through
        // the pole x = −1 (t = −4/3, ρ = 4/3 + √(7/9) ≈ 2.22), so n points give ≈ ρ^{−n}:
        // 48 points ≈ 3e-17, below the 1e-12 asserted (30 would give only ≈ 4e-11).
        let f = |x: f64| Complex64::new(0.0, -x).exp() / (1.0 + x);
        let xs = Chebyshev::nodes(48, 6.0);
        let c = Chebyshev::fit(&xs.iter().map(|&x| f(x)).collect::<Vec<_>>(), 6.0);
        for i in 0..=200 {
            let x = 6.0 * i as f64 / 200.0;
            assert!((c.eval(x) - f(x)).norm() < 1e-12, "x = {x}");
        }
        for (k, x) in xs.iter().enumerate() {
            let exact = f(*x);
            assert!((c.eval(*x) - exact).norm() < 1e-13, "node {k}");
        }
    }
}
