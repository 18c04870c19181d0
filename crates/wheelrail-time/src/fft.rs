//! The forward discrete Fourier transform, X_k = Σ_j x_j e^{−2πi jk/N}, unnormalised
//! (rustfft's convention), behind one non-generic function. rustfft is generic over the
//! float type: at the optimisation level of this crate's profile every crate that calls it
//! instantiates its whole planner; calling this function instead instantiates it once, here.

use num_complex::Complex64 as C;

/// Transform `buf` in place (any length; rustfft chooses the algorithm).
pub fn forward(buf: &mut [C]) {
    rustfft::FftPlanner::<f64>::new()
        .plan_fft_forward(buf.len())
        .process(buf);
}
