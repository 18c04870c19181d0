//! The wheel's subspace iteration against the dense reference (section_fe.md §5.5): equal modes
//! for every n = 0…10, the Sturm count against the dense eigenvalues, and a missing mode caught.
use faer::Mat;
use std::f64::consts::PI;
use wheelrail_fe::linalg::{
    count_eigenvalues_below, sym_gen_eig_below, sym_gen_eig_shifted, sym_gen_eigvals,
    SubspaceOptions,
};
use wheelrail_fe::mesh::GEOMETRY_TOL_M;
use wheelrail_fe::wheel::axisymmetric::harmonic_matrices;
use wheelrail_fe::wheel::{WheelEigensolver, WheelFe, WheelOptions, WheelProfile};
use wheelrail_fe::FeError;

use crate::common::{coach_wheel, steel, thin_ring_mesh};

/// Coarse mesh of the tests (m).
const H_COARSE_M: f64 = 0.06;
const SIGMA: f64 = 3947.841760435743; // (2π · 10 Hz)², the shift of both paths

fn wheel(solver: WheelEigensolver) -> WheelFe {
    coach_wheel(WheelOptions {
        h_m: H_COARSE_M,
        eigensolver: solver,
        ..Default::default()
    })
}

/// The clamped-bore free-DOF K, M of harmonic n on the coarse mesh.
fn free_matrices(n: usize) -> (Mat<f64>, Mat<f64>) {
    let profile = WheelProfile::coach_920();
    let mesh = profile.mesh(H_COARSE_M).unwrap();
    let (k, m) = harmonic_matrices(&mesh, &steel(), n);
    let free: Vec<usize> = (0..k.nrows())
        .filter(|&d| (mesh.nodes[d / 3][0] - profile.bore_radius_m).abs() >= GEOMETRY_TOL_M)
        .collect();
    let nf = free.len();
    (
        Mat::from_fn(nf, nf, |i, j| k[(free[i], free[j])]),
        Mat::from_fn(nf, nf, |i, j| m[(free[i], free[j])]),
    )
}

fn norm(v: impl Iterator<Item = f64>) -> f64 {
    v.map(|x| x * x).sum::<f64>().sqrt()
}

/// Relative difference of two vectors up to sign.
fn rel_diff_up_to_sign(a: &[f64], b: &[f64]) -> f64 {
    let nb = norm(b.iter().copied());
    let plus = norm(a.iter().zip(b).map(|(x, y)| x - y));
    let minus = norm(a.iter().zip(b).map(|(x, y)| x + y));
    plus.min(minus) / nb
}

#[test]
fn subspace_modes_equal_the_dense_reference_for_every_order() {
    // Truth: the dense path (all eigenvectors, section_fe.md §5.2). Tolerance 1e-8 relative on
    // frequencies, modal constants at the contact (up to sign), full shapes and the residual.
    let d = wheel(WheelEigensolver::Dense);
    let s = wheel(WheelEigensolver::Subspace);
    assert_eq!(d.modes().len(), s.modes().len());
    for n in 0..=10 {
        assert!(d.modes().iter().any(|m| m.n == n), "no mode of order {n}");
    }
    let psi_max = d
        .modes()
        .iter()
        .map(|m| norm(m.contact.iter().copied()))
        .fold(0.0, f64::max);
    for (a, b) in s.modes().iter().zip(d.modes()) {
        assert_eq!(a.n, b.n);
        assert!(
            (a.freq_hz / b.freq_hz - 1.0).abs() <= 1e-8,
            "n = {}: {} vs {} Hz",
            a.n,
            a.freq_hz,
            b.freq_hz
        );
        // Relative to the mode's own |ψ|; the n = 0 torsional modes (U_θ alone, section_fe.md
        // §5.1) have ψ = 0 by symmetry, so their round-off is measured against 1e-6 of the
        // largest |ψ| of all modes.
        let own = norm(b.contact.iter().copied()).max(1e-6 * psi_max);
        let e = rel_diff_up_to_sign(&a.contact, &b.contact) * norm(b.contact.iter().copied()) / own;
        assert!(
            e <= 1e-8,
            "n = {}, {} Hz: contact {:?} vs {:?} ({e:e})",
            a.n,
            b.freq_hz,
            a.contact,
            b.contact
        );
        let sa: Vec<f64> = a.shape.iter().flatten().copied().collect();
        let sb: Vec<f64> = b.shape.iter().flatten().copied().collect();
        let e = rel_diff_up_to_sign(&sa, &sb);
        assert!(
            e <= 1e-8,
            "n = {}, {} Hz: shape differs by {e:e}",
            a.n,
            b.freq_hz
        );
        assert_eq!((a.family, a.nodal_circles), (b.family, b.nodal_circles));
    }
    // R_n = s_n²[PᵀK⁻¹P − Σ_m ψψᵀ/ω_m²] (section_fe.md §5.3) is a difference: its round-off is
    // relative to the size of the terms, |R_n| + Σ_m |ψ_i ψ_j|/ω_m² of the dense modes.
    for (n, (ra, rb)) in s
        .static_residual()
        .iter()
        .zip(d.static_residual())
        .enumerate()
    {
        for i in 0..3 {
            for j in 0..3 {
                let terms: f64 = d
                    .modes()
                    .iter()
                    .filter(|m| m.n == n)
                    .map(|m| (m.contact[i] * m.contact[j]).abs() / (2.0 * PI * m.freq_hz).powi(2))
                    .sum::<f64>()
                    + rb[i][j].abs();
                let (x, y) = (ra[i][j], rb[i][j]);
                assert!(
                    (x - y).abs() <= 1e-8 * terms,
                    "n = {n} R[{i}][{j}] {x:e} vs {y:e}, terms {terms:e}"
                );
            }
        }
    }
}

#[test]
fn sturm_count_equals_the_dense_eigenvalue_count() {
    // Truth: the dense eigenvalues of the same (K, M); counts below (2π f)² for four f.
    for n in [0, 1, 2, 5, 10] {
        let (k, m) = free_matrices(n);
        let vals = sym_gen_eigvals(&k, &m, "test").unwrap();
        for f_hz in [500.0, 2000.0, 4000.0, 8000.0] {
            let lam = (2.0 * std::f64::consts::PI * f_hz).powi(2);
            let dense = vals.iter().filter(|&&v| v < lam).count();
            assert_eq!(
                count_eigenvalues_below(&k, &m, lam),
                dense,
                "n = {n}, {f_hz} Hz"
            );
        }
    }
}

/// K = diag((i + 1)² m_i), M = diag(m_i): eigenvalues (i + 1)², eigenvectors the unit vectors.
fn diagonal_problem(nd: usize) -> (Mat<f64>, Mat<f64>) {
    let mi = |i: usize| 1.0 + 0.1 * i as f64;
    (
        Mat::from_fn(nd, nd, |i, j| {
            if i == j {
                ((i + 1) as f64).powi(2) * mi(i)
            } else {
                0.0
            }
        }),
        Mat::from_fn(nd, nd, |i, j| if i == j { mi(i) } else { 0.0 }),
    )
}

#[test]
fn a_start_block_missing_a_mode_enlarges_itself_or_fails() {
    // Five eigenvalues 1, 4, 9, 16, 25 lie below 30. The start block has no component on the
    // first unit vector; with diagonal K, M the iteration keeps that component exactly zero, so
    // the first attempt converges to λ = 4 … and misses λ = 1 (section_fe.md §5.5 step 5).
    // 100 DOF: the enlarged block (20 vectors) stays below the dense switch (n/4, §5.5 step 8).
    let (k, m) = diagonal_problem(100);
    let start = Mat::<f64>::from_fn(100, 10, |i, j| {
        if i == 0 {
            0.0
        } else {
            ((i * 7 + j * 13) % 17) as f64 / 17.0 - 0.4
        }
    });
    let low = sym_gen_eig_below(
        &k,
        &m,
        0.5,
        30.0,
        &SubspaceOptions::default(),
        Some(&start),
        "t",
    )
    .unwrap();
    assert_eq!(low.sturm_count, 5);
    assert!(!low.dense);
    assert!(
        low.enlargements >= 1,
        "the missing mode must have been detected"
    );
    for (i, v) in low.values.iter().enumerate() {
        let exact = ((i + 1) as f64).powi(2);
        assert!((v / exact - 1.0).abs() < 1e-12, "{v} vs {exact}");
        // unit modal mass on the unit vector e_i: x_i = 1/√m_i
        let x = low.vectors[(i, i)];
        assert!((x * x * (1.0 + 0.1 * i as f64) - 1.0).abs() < 1e-10);
    }
    // No enlargement allowed: an error naming the count, never four modes as if converged.
    let opts = SubspaceOptions {
        max_enlargements: 0,
        ..Default::default()
    };
    match sym_gen_eig_below(&k, &m, 0.5, 30.0, &opts, Some(&start), "t") {
        Err(FeError::SolverFailed { detail, .. }) => {
            assert!(
                detail.contains("count check") && detail.contains("gives 5"),
                "{detail}"
            )
        }
        other => panic!("expected the count check to fail, got {other:?}"),
    }
}

#[test]
fn a_wheel_start_block_orthogonal_to_the_lowest_mode_still_finds_it() {
    // n = 2, coarse mesh: the start block is made M-orthogonal to the dense lowest mode; the
    // result must still hold every dense eigenvalue below 4 kHz (1e-10 relative).
    let (k, m) = free_matrices(2);
    let (vals, vecs) = sym_gen_eig_shifted(&k, &m, SIGMA, "dense").unwrap();
    let lam_max = (2.0 * std::f64::consts::PI * 4000.0f64).powi(2);
    let p = vals.iter().filter(|&&v| v < lam_max).count();
    assert!(p >= 3);
    let nd = k.nrows();
    let phi = Mat::<f64>::from_fn(nd, 1, |i, _| vecs[(i, 0)]);
    let raw = Mat::<f64>::from_fn(nd, 2 * p, |i, j| {
        (((i * 31 + j * 17) % 23) as f64 - 11.0) / 11.0
    });
    let coef = phi.transpose() * (&m * &raw);
    let start = &raw - &phi * &coef;
    let low = sym_gen_eig_below(
        &k,
        &m,
        SIGMA,
        lam_max,
        &SubspaceOptions::default(),
        Some(&start),
        "t",
    )
    .unwrap();
    assert_eq!(low.values.len(), p);
    for (a, b) in low.values.iter().zip(&vals) {
        assert!((a / b - 1.0).abs() < 1e-10, "{a} vs {b}");
    }
}

#[test]
fn a_too_small_subspace_is_enlarged_and_too_few_iterations_are_an_error() {
    let (k, m) = free_matrices(3);
    let vals = sym_gen_eigvals(&k, &m, "dense").unwrap();
    let lam_max = (2.0 * std::f64::consts::PI * 8000.0f64).powi(2);
    let p = vals.iter().filter(|&&v| v < lam_max).count();
    let opts = SubspaceOptions {
        min_subspace_size: 1,
        ..Default::default()
    };
    let low = sym_gen_eig_below(&k, &m, SIGMA, lam_max, &opts, None, "t").unwrap();
    assert_eq!(low.values.len(), p);
    assert!(low.subspace_size > p);
    for (a, b) in low.values.iter().zip(&vals) {
        assert!((a / b - 1.0).abs() < 1e-10, "{a} vs {b}");
    }
    // The convergence measure, and the plain residual above its round-off floor (§5.5 step 4).
    assert!(low.max_residual <= 1e-10);
    assert!(
        low.max_plain_residual <= 1e-8,
        "{:e}",
        low.max_plain_residual
    );
    // One iteration cannot converge: an error with the residual, not an answer.
    let opts = SubspaceOptions {
        max_iterations: 1,
        ..Default::default()
    };
    match sym_gen_eig_below(&k, &m, SIGMA, lam_max, &opts, None, "t") {
        Err(FeError::SolverFailed { detail, .. }) => {
            assert!(detail.contains("not converged"), "{detail}")
        }
        other => panic!("expected non-convergence, got {other:?}"),
    }
}

/// The thin ring of section_fe.md §5.4 (R = 0.5 m, t = 10 mm, b = 30 mm, 2 × 4 elements, free).
fn thin_ring_matrices(n: usize) -> (Mat<f64>, Mat<f64>) {
    harmonic_matrices(&thin_ring_mesh(), &steel(), n)
}

#[test]
fn the_thin_ring_converges_to_the_dense_eigenvalues_within_the_round_off_floor() {
    // The graded case of section_fe.md §5.5 "Status" (before the M-orthonormal basis: not
    // converged in 300 iterations for n = 2, the projection's Cholesky failed for n = 0 with its
    // rigid-body modes). Up to 100 kHz, (λ_p + σ)/(λ_1 + σ) ≈ 1e8 for n = 0. Truth: the dense
    // eigenvalues of the same shift-invert form (sym_gen_eig_shifted). Both paths compute μ = 1/(λ + σ) to an absolute ≈ ε μ_1 (§5.5 step 4), so
    // they must agree to |μ_s − μ_d| ≤ 100 ε μ_1; the vectors' residuals as step 4 requires.
    let lam_max = (2.0 * PI * 1e5f64).powi(2);
    for n in 0..=4 {
        let (k, m) = thin_ring_matrices(n);
        let (vals, _) = sym_gen_eig_shifted(&k, &m, SIGMA, "dense").unwrap();
        let opts = SubspaceOptions::default();
        let low = sym_gen_eig_below(&k, &m, SIGMA, lam_max, &opts, None, "t").unwrap();
        assert!(!low.dense, "n = {n}: q = {}", low.subspace_size);
        let p = vals.iter().filter(|&&v| v < lam_max).count();
        assert_eq!(low.values.len(), p, "n = {n}");
        let mu1 = 1.0 / (vals[0] + SIGMA);
        for (a, b) in low.values.iter().zip(&vals) {
            let dmu = (1.0 / (a + SIGMA) - 1.0 / (b + SIGMA)).abs();
            assert!(
                dmu <= 100.0 * f64::EPSILON * mu1,
                "n = {n}: {a} vs {b} ({:e} of mu_1)",
                dmu / mu1
            );
        }
        // Step 4's criterion, recomputed from the returned pairs: ρ_i/θ_i ≤ max(τ_r, τ_f θ_1/θ_i).
        let floor = opts.floor_tol * (low.values[p - 1] + SIGMA) / (low.values[0] + SIGMA);
        assert!(
            low.max_residual <= 10.0 * opts.residual_tol.max(floor),
            "n = {n}: {:e}",
            low.max_residual
        );
    }
}

#[test]
fn every_mode_kept_switches_to_the_dense_problem() {
    // f_max = 1e9 Hz: p = every free DOF, so q > n/4 (section_fe.md §5.5 step 8); the result
    // is the dense problem's (before: "not positive definite").
    let (k, m) = free_matrices(2);
    let low = sym_gen_eig_below(
        &k,
        &m,
        SIGMA,
        (2.0 * PI * 1e9f64).powi(2),
        &SubspaceOptions::default(),
        None,
        "t",
    )
    .unwrap();
    assert!(low.dense);
    assert_eq!(low.values.len(), k.nrows());
    let (vals, _) = sym_gen_eig_shifted(&k, &m, SIGMA, "dense").unwrap();
    let mu1 = 1.0 / (vals[0] + SIGMA);
    for (a, b) in low.values.iter().zip(&vals) {
        assert!((1.0 / (a + SIGMA) - 1.0 / (b + SIGMA)).abs() <= 100.0 * f64::EPSILON * mu1);
    }
}
