//! The one place where faer's decompositions are called (STACK.md: wrap all decompositions).
//!
//! Every routine is sequential (faer is built without its `rayon` feature); callers parallelise
//! over frequencies or wavenumbers.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use num_complex::Complex64 as C64;

use crate::error::{FeError, Result};

/// Real symmetric generalised eigenproblem K x = λ M x with M symmetric positive definite and
/// K + σM positive definite (σ ≥ 0 a shift below the spectrum).
///
/// Shift-invert form: Cholesky K + σM = LLᵀ, the standard problem L⁻¹ M L⁻ᵀ y = μ y with
/// μ = 1/(λ + σ), x = L⁻ᵀ y. The low modes are the *largest* μ, so their absolute round-off
/// ε‖·‖ is small relative to them. (faer 0.24's `self_adjoint_eigen` with eigenvectors returned
/// wrong eigenvalues on the direct form L⁻¹KL⁻ᵀ of a rail section, whose spectrum spans 1e11;
/// its eigenvalues-only path was right. The shift-invert form avoids the wide range.)
/// Returns the eigenvalues λ in non-decreasing order and the M-orthonormal eigenvectors.
/// Cost O(n³).
pub fn sym_gen_eig_shifted(
    k: &Mat<f64>,
    m: &Mat<f64>,
    sigma: f64,
    what: &'static str,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = k.nrows();
    let ks = Mat::<f64>::from_fn(n, n, |i, j| k[(i, j)] + sigma * m[(i, j)]);
    let llt = ks
        .llt(Side::Lower)
        .map_err(|_| FeError::NotPositiveDefinite { what })?;
    let l = llt.L();
    let mut y = m.clone();
    l.solve_lower_triangular_in_place(y.as_mut());
    let mut c = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(c.as_mut());
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = s;
            c[(j, i)] = s;
        }
    }
    let evd = c
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| FeError::SolverFailed {
            what,
            detail: format!("{e:?}"),
        })?;
    // μ ascending ⇒ λ descending: reverse.
    let mut vals = Vec::with_capacity(n);
    let mut x = Mat::<f64>::zeros(n, n);
    for (out, src) in (0..n).rev().enumerate() {
        let mu = evd.S()[src];
        vals.push(if mu > 0.0 {
            1.0 / mu - sigma
        } else {
            f64::INFINITY
        });
        for i in 0..n {
            x[(i, out)] = evd.U()[(i, src)];
        }
    }
    l.transpose().solve_upper_triangular_in_place(x.as_mut());
    // x is (K + σM)-orthonormal, so xᵀMx = μ: rescale to unit modal mass.
    for (c, &lam) in vals.iter().enumerate() {
        let mu = 1.0 / (lam + sigma);
        let s = if mu > 0.0 && mu.is_finite() {
            1.0 / mu.sqrt()
        } else {
            0.0
        };
        for i in 0..n {
            x[(i, c)] *= s;
        }
    }
    Ok((vals, x))
}

/// [`sym_gen_eig_shifted`] with the shift σ = (2π · 10 Hz)² (1/s²): K may be singular (free
/// rigid-body modes), K + σM is then still positive definite.
pub fn sym_gen_eig(k: &Mat<f64>, m: &Mat<f64>, what: &'static str) -> Result<(Vec<f64>, Mat<f64>)> {
    let sigma = (2.0 * std::f64::consts::PI * 10.0f64).powi(2);
    sym_gen_eig_shifted(k, m, sigma, what)
}

/// Eigenvalues only of the symmetric generalised problem (cheaper: no eigenvectors).
pub fn sym_gen_eigvals(k: &Mat<f64>, m: &Mat<f64>, what: &'static str) -> Result<Vec<f64>> {
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| FeError::NotPositiveDefinite { what })?;
    let l = llt.L();
    let mut y = k.clone();
    l.solve_lower_triangular_in_place(y.as_mut());
    let mut c = y.transpose().to_owned();
    l.solve_lower_triangular_in_place(c.as_mut());
    let n = c.nrows();
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = s;
            c[(j, i)] = s;
        }
    }
    c.self_adjoint_eigenvalues(Side::Lower)
        .map_err(|e| FeError::SolverFailed {
            what,
            detail: format!("{e:?}"),
        })
}

/// Eigenvalues and right eigenvectors of a general complex matrix (columns of the second output).
pub fn complex_eig(a: &Mat<C64>, what: &'static str) -> Result<(Vec<C64>, Mat<C64>)> {
    if a.nrows() == 0 {
        return Ok((Vec::new(), Mat::zeros(0, 0)));
    }
    let evd = a.eigen().map_err(|e| FeError::SolverFailed {
        what,
        detail: format!("{e:?}"),
    })?;
    let n = a.nrows();
    let vals: Vec<C64> = (0..n).map(|i| evd.S()[i]).collect();
    Ok((vals, evd.U().to_owned()))
}

/// Eigenvalues only of a general complex matrix (no eigenvectors: the cheaper route for the
/// dispersion curves).
pub fn complex_eigvals(a: &Mat<C64>, what: &'static str) -> Result<Vec<C64>> {
    if a.nrows() == 0 {
        return Ok(Vec::new());
    }
    a.eigenvalues().map_err(|e| FeError::SolverFailed {
        what,
        detail: format!("{e:?}"),
    })
}

/// Solve the complex system A X = B (partial-pivoting LU); B is overwritten by X.
pub fn complex_solve(a: &Mat<C64>, b: &mut Mat<C64>) {
    let lu = a.partial_piv_lu();
    lu.solve_in_place(b.as_mut());
}

/// Solve the real symmetric positive definite system A X = B (Cholesky); B is overwritten by X.
pub fn spd_solve(a: &Mat<f64>, b: &mut Mat<f64>, what: &'static str) -> Result<()> {
    let llt = a
        .llt(Side::Lower)
        .map_err(|_| FeError::NotPositiveDefinite { what })?;
    llt.solve_in_place(b.as_mut());
    Ok(())
}

/// Solve the real symmetric (possibly indefinite) system A X = B by LU; B is overwritten by X.
pub fn real_solve(a: &Mat<f64>, b: &mut Mat<f64>) {
    let lu = a.partial_piv_lu();
    lu.solve_in_place(b.as_mut());
}

/// The `n_want` lowest eigenvalues of K x = λ M x (K, M symmetric, K + σM positive definite) by
/// block subspace iteration with Rayleigh–Ritz (Bathe & Wilson, *Numerical Methods in Finite
/// Element Analysis*, 1976, §10.3): one Cholesky of K + σM, then Y = (K + σM)⁻¹ M X and the
/// projected problem at every step. Converged when every wanted λ changes by less than
/// `1e-9` relative (the round-off floor of the projected problem is ≈ 1e-10); otherwise [`FeError::SolverFailed`] with the last relative change. Cost
/// O(n³/3) for the factor plus O(n² p) per step (p = n_want + 6), against O(n³ · 10) for the
/// dense eigenproblem: the route for fine meshes (section_fe.md §3.6).
pub fn sym_gen_lowest_eigvals(
    k: &Mat<f64>,
    m: &Mat<f64>,
    sigma: f64,
    n_want: usize,
    what: &'static str,
) -> Result<Vec<f64>> {
    let n = k.nrows();
    let p = (n_want + 6).min(n);
    let ks = Mat::<f64>::from_fn(n, n, |i, j| k[(i, j)] + sigma * m[(i, j)]);
    let llt = ks
        .llt(Side::Lower)
        .map_err(|_| FeError::NotPositiveDefinite { what })?;
    // Deterministic start: smooth, independent patterns of the DOF index.
    let mut x = Mat::<f64>::from_fn(n, p, |i, j| {
        let t = (i as f64 + 0.5) / n as f64;
        (std::f64::consts::PI * (j as f64 + 1.0) * t).sin()
            + if i % (j + 2) == 0 { 1.0 } else { 0.0 }
    });
    let mut last: Vec<f64> = vec![f64::INFINITY; p];
    let mut change = f64::INFINITY;
    for _ in 0..200 {
        let mut y = m * &x;
        llt.solve_in_place(y.as_mut());
        let kr = y.transpose() * (k * &y);
        let mr = y.transpose() * (m * &y);
        let sym = |a: &Mat<f64>| Mat::<f64>::from_fn(p, p, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let (vals, q) = sym_gen_eig_shifted(&sym(&kr), &sym(&mr), sigma, what)?;
        x = &y * &q;
        change = (0..n_want)
            .map(|i| ((vals[i] - last[i]) / vals[i].abs().max(1e-300)).abs())
            .fold(0.0, f64::max);
        last = vals;
        if change < 1e-9 {
            last.truncate(n_want);
            return Ok(last);
        }
    }
    Err(FeError::SolverFailed {
        what,
        detail: format!("subspace iteration not converged: last relative change {change:e}"),
    })
}

/// Number of eigenvalues λ < `lambda` of K x = λ M x (K symmetric, M symmetric positive
/// definite): the negative eigenvalues of K − λM, read off its Bunch–Kaufman factorisation
/// P L B Lᵀ Pᵀ by Sylvester's law of inertia (section_fe.md §5.5 step 1).
pub fn count_eigenvalues_below(k: &Mat<f64>, m: &Mat<f64>, lambda: f64) -> usize {
    let n = k.nrows();
    let a = Mat::<f64>::from_fn(n, n, |i, j| k[(i, j)] - lambda * m[(i, j)]);
    let f = a.lblt(Side::Lower);
    let (d, s) = (f.B_diag(), f.B_subdiag());
    let mut neg = 0;
    let mut i = 0;
    while i < n {
        if i + 1 < n && s[i] != 0.0 {
            // 2 × 2 block [[a, b], [b, c]] (§5.5 step 1).
            let (a, b, c) = (d[i], s[i], d[i + 1]);
            let det = a * c - b * b;
            neg += if det < 0.0 {
                1
            } else if a + c < 0.0 {
                2
            } else {
                0
            };
            i += 2;
        } else {
            neg += usize::from(d[i] < 0.0);
            i += 1;
        }
    }
    neg
}

/// Options of [`sym_gen_eig_below`] (section_fe.md §5.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubspaceOptions {
    /// Smallest subspace size q asked for; the rule q ≥ min(2p, p + 8) enlarges it (§5.5 step 2).
    pub min_subspace_size: usize,
    /// τ_r: the shift-invert residual ρ_i/θ_i = ‖(λ_i + σ)(K + σM)⁻¹M x_i − x_i‖_M of a
    /// unit-modal-mass Ritz vector x_i (§5.5 step 4). Default 1e-10.
    pub residual_tol: f64,
    /// τ_f: the same residual ρ_i relative to θ_1 = ‖(K + σM)⁻¹M‖_M instead of θ_i, the round-off
    /// floor of the iteration (§5.5 step 4): pair i is converged when ρ_i ≤ max(τ_r θ_i, τ_f θ_1).
    /// Default 1e-13.
    pub floor_tol: f64,
    /// Iterations per attempt before an error. Default 300.
    pub max_iterations: usize,
    /// Enlargements after a failed count check before an error (§5.5 step 5). Default 3.
    pub max_enlargements: usize,
    /// The dense problem is solved instead when the subspace would have more than this fraction
    /// of the DOF count (§5.5 step 8). Default 0.25.
    pub dense_fraction: f64,
}

impl Default for SubspaceOptions {
    fn default() -> Self {
        Self {
            min_subspace_size: 0,
            residual_tol: 1e-10,
            floor_tol: 1e-13,
            max_iterations: 300,
            max_enlargements: 3,
            dense_fraction: 0.25,
        }
    }
}

/// The result of [`sym_gen_eig_below`].
#[derive(Debug, Clone)]
pub struct LowModes {
    /// Eigenvalues λ < λ_max (1/s² for K, M of a structure), ascending.
    pub values: Vec<f64>,
    /// Their eigenvectors (columns), M-orthonormal (unit modal mass), sign as §5.5 step 6.
    pub vectors: Mat<f64>,
    /// The Sturm count p (§5.5 step 1) = `values.len()`.
    pub sturm_count: usize,
    /// Subspace size q of the last attempt (the DOF count if the dense problem was solved).
    pub subspace_size: usize,
    /// Iterations of all attempts.
    pub iterations: usize,
    /// Enlargements made (§5.5 step 5).
    pub enlargements: usize,
    /// True if the dense problem was solved instead (§5.5 step 8).
    pub dense: bool,
    /// Largest shift-invert residual ‖x − (λ + σ)(K + σM)⁻¹Mx‖_M of the returned pairs,
    /// recomputed from them (§5.5 step 4).
    pub max_residual: f64,
    /// Largest plain residual ‖Kx − λMx‖ / ‖(K + σM)x‖ of the returned pairs (§5.5 step 4).
    pub max_plain_residual: f64,
}

/// Deterministic pseudo-random block in [−1, 1] (xorshift64*), §5.5 step 2.
fn pseudo_random_block(n: usize, q: usize, seed: u64) -> Mat<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    Mat::<f64>::from_fn(n, q, |_, _| {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        let u = s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (u as f64 / (1u64 << 53) as f64) - 1.0
    })
}

/// Fix the sign of each column: the component of largest magnitude (lowest index on ties) is
/// positive (section_fe.md §5.5 step 6).
pub fn normalise_signs(x: &mut Mat<f64>) {
    for c in 0..x.ncols() {
        let mut best = 0.0f64;
        let mut sign = 1.0;
        for i in 0..x.nrows() {
            let v = x[(i, c)];
            if v.abs() > best {
                best = v.abs();
                sign = v.signum();
            }
        }
        if sign < 0.0 {
            for i in 0..x.nrows() {
                x[(i, c)] = -x[(i, c)];
            }
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn axpy(c: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi -= c * xi;
    }
}

/// A column keeping less than this fraction of its M-norm after orthogonalisation against the
/// earlier ones is numerically dependent (§5.5 step 3).
const DEPENDENT: f64 = 1e-10;

/// M-orthonormalise the columns of `x` in order, in place, by modified Gram–Schmidt in the M
/// inner product ⟨u, v⟩ = uᵀMv, two passes ("twice is enough"), with `mx` = M x carried along
/// by the same operations (section_fe.md §5.5 step 3). A numerically dependent column is
/// replaced by a fresh pseudo-random vector (seed `*seed`, then incremented) and
/// orthogonalised in turn.
fn m_orthonormalise(m: &Mat<f64>, x: &mut Mat<f64>, mx: &mut Mat<f64>, seed: &mut u64) {
    let (n, q) = (x.nrows(), x.ncols());
    for j in 0..q {
        for _attempt in 0..4 {
            let before = dot(x.col_as_slice(j), mx.col_as_slice(j)).max(0.0).sqrt();
            for _pass in 0..2 {
                for i in 0..j {
                    let c = dot(mx.col_as_slice(i), x.col_as_slice(j));
                    let xi = x.col_as_slice(i).to_vec();
                    axpy(c, &xi, x.col_as_slice_mut(j));
                    let mxi = mx.col_as_slice(i).to_vec();
                    axpy(c, &mxi, mx.col_as_slice_mut(j));
                }
            }
            let after = dot(x.col_as_slice(j), mx.col_as_slice(j)).max(0.0).sqrt();
            if after > DEPENDENT * before && after > 0.0 {
                let s = 1.0 / after;
                x.col_as_slice_mut(j).iter_mut().for_each(|v| *v *= s);
                mx.col_as_slice_mut(j).iter_mut().for_each(|v| *v *= s);
                break;
            }
            // Dependent: a fresh vector in its place (§5.5 step 3).
            let fresh = pseudo_random_block(n, 1, *seed);
            *seed += 1;
            let mf = m * &fresh;
            x.col_as_slice_mut(j).copy_from_slice(fresh.col_as_slice(0));
            mx.col_as_slice_mut(j).copy_from_slice(mf.col_as_slice(0));
        }
    }
}

/// The largest shift-invert residual ‖(λ_i + σ)(K + σM)⁻¹M x_i − x_i‖_M and the largest plain
/// residual ‖K x_i − λ_i M x_i‖ / ‖(K + σM) x_i‖ of unit-modal-mass pairs (§5.5 step 4).
fn final_residuals(
    k: &Mat<f64>,
    m: &Mat<f64>,
    sigma: f64,
    llt: &faer::linalg::solvers::Llt<f64>,
    vals: &[f64],
    x: &Mat<f64>,
) -> (f64, f64) {
    let mx = m * x;
    let mut y = mx.clone();
    llt.solve_in_place(y.as_mut());
    let kx = k * x;
    let nc = vals.len();
    // s_c = (λ_c + σ) y_c − x_c and its M-image.
    let s = Mat::<f64>::from_fn(x.nrows(), nc, |i, c| {
        (vals[c] + sigma) * y[(i, c)] - x[(i, c)]
    });
    let ms = m * &s;
    let (mut si, mut plain) = (0.0f64, 0.0f64);
    for (c, &lam) in vals.iter().enumerate() {
        si = si.max(dot(s.col_as_slice(c), ms.col_as_slice(c)).max(0.0).sqrt());
        let r = (0..x.nrows())
            .map(|i| (kx[(i, c)] - lam * mx[(i, c)]).powi(2))
            .sum::<f64>()
            .sqrt();
        let d = (0..x.nrows())
            .map(|i| (kx[(i, c)] + sigma * mx[(i, c)]).powi(2))
            .sum::<f64>()
            .sqrt();
        plain = plain.max(r / d);
    }
    (si, plain)
}

/// The eigenpairs of K x = λ M x with λ < `lambda_max` (K, M symmetric, M positive definite,
/// K + σM positive definite) by shift-invert block subspace iteration with an M-orthonormal
/// basis, Rayleigh–Ritz as a standard symmetric q × q problem, and a Sturm-sequence count check
/// (section_fe.md §5.5; Bathe, *Finite Element Procedures* 1996 §11.6; Bathe & Wilson 1976
/// §10.3). When the subspace would exceed `dense_fraction` of the DOF count the dense problem
/// ([`sym_gen_eig_shifted`]) is solved instead (§5.5 step 8). `start` (n × q) replaces the
/// pseudo-random start block of the first attempt (for tests).
///
/// Errors: [`FeError::NotPositiveDefinite`] if K + σM is not; [`FeError::SolverFailed`] if the
/// iteration does not converge (with the largest residual) or the count check still fails after
/// `max_enlargements` enlargements (with p, the number found and λ_max).
pub fn sym_gen_eig_below(
    k: &Mat<f64>,
    m: &Mat<f64>,
    sigma: f64,
    lambda_max: f64,
    opts: &SubspaceOptions,
    start: Option<&Mat<f64>>,
    what: &'static str,
) -> Result<LowModes> {
    let n = k.nrows();
    let p = count_eigenvalues_below(k, m, lambda_max);
    if p == 0 {
        return Ok(LowModes {
            values: Vec::new(),
            vectors: Mat::zeros(n, 0),
            sturm_count: 0,
            subspace_size: 0,
            iterations: 0,
            enlargements: 0,
            dense: false,
            max_residual: 0.0,
            max_plain_residual: 0.0,
        });
    }
    let ks = Mat::<f64>::from_fn(n, n, |i, j| k[(i, j)] + sigma * m[(i, j)]);
    let llt = ks
        .llt(Side::Lower)
        .map_err(|_| FeError::NotPositiveDefinite { what })?;
    let q0 = opts.min_subspace_size.max((2 * p).min(p + 8)).min(n);
    let too_big = |q: usize| q as f64 > opts.dense_fraction * n as f64;
    // §5.5 step 8: the dense problem, its p lowest pairs.
    let dense = |iterations: usize, enlargements: usize| -> Result<LowModes> {
        let (vals, vecs) = sym_gen_eig_shifted(k, m, sigma, what)?;
        let mut vectors = Mat::<f64>::from_fn(n, p, |i, c| vecs[(i, c)]);
        normalise_signs(&mut vectors);
        let values = vals[..p].to_vec();
        let (max_residual, max_plain_residual) =
            final_residuals(k, m, sigma, &llt, &values, &vectors);
        Ok(LowModes {
            values,
            vectors,
            sturm_count: p,
            subspace_size: n,
            iterations,
            enlargements,
            dense: true,
            max_residual,
            max_plain_residual,
        })
    };
    if start.is_none() && too_big(q0) {
        return dense(0, 0);
    }
    let mut x = match start {
        Some(s) => s.clone(),
        None => pseudo_random_block(n, q0, 1),
    };
    let mut seed = 1000u64;
    let mut mx = m * &x;
    m_orthonormalise(m, &mut x, &mut mx, &mut seed);
    let mut iterations = 0;
    let mut found_below = 0;
    for attempt in 0..=opts.max_enlargements {
        let q = x.ncols();
        if q < p {
            return Err(FeError::SolverFailed {
                what,
                detail: format!("subspace of {q} vectors for {p} modes"),
            });
        }
        let mut worst = f64::INFINITY;
        // The Ritz values θ (descending) and vectors of the converged basis.
        let mut converged: Option<(Vec<f64>, Mat<f64>)> = None;
        // The p lowest pairs converged in the last iteration (but not below λ_max), and the
        // number of Ritz values below λ_max then.
        let mut pairs_converged = false;
        for _ in 0..opts.max_iterations {
            iterations += 1;
            // §5.5 step 3: Y = (K + σM)⁻¹ M X, X M-orthonormal.
            let mut y = mx.clone();
            llt.solve_in_place(y.as_mut());
            // Rayleigh–Ritz on span X: T = Xᵀ M Y (symmetric q × q, standard problem).
            let t = mx.transpose() * &y;
            let t = Mat::<f64>::from_fn(q, q, |i, j| 0.5 * (t[(i, j)] + t[(j, i)]));
            let evd = t
                .self_adjoint_eigen(Side::Lower)
                .map_err(|e| FeError::SolverFailed {
                    what,
                    detail: format!("{e:?}"),
                })?;
            // θ descending (λ ascending).
            let theta: Vec<f64> = (0..q).rev().map(|c| evd.S()[c]).collect();
            let qm = Mat::<f64>::from_fn(q, q, |i, c| evd.U()[(i, q - 1 - c)]);
            let my = m * &y;
            let (xq, yq, mxq, myq) = (&x * &qm, &y * &qm, &mx * &qm, &my * &qm);
            // §5.5 step 4: ρ_i = ‖Y q_i − θ_i X q_i‖_M.
            let floor = opts.floor_tol * theta[0];
            let mut all = true;
            worst = 0.0;
            for i in 0..p {
                let r2: f64 = (0..n)
                    .map(|d| {
                        (yq[(d, i)] - theta[i] * xq[(d, i)])
                            * (myq[(d, i)] - theta[i] * mxq[(d, i)])
                    })
                    .sum();
                let rho = r2.max(0.0).sqrt();
                all &= rho <= (opts.residual_tol * theta[i]).max(floor);
                worst = worst.max(rho / theta[i]);
            }
            // After an enlargement the fresh vectors must bring the missed mode in: the p
            // lowest pairs converged *and* below λ_max (§5.5 step 5).
            if all && (attempt == 0 || 1.0 / theta[p - 1] - sigma < lambda_max) {
                converged = Some((theta, xq));
                break;
            }
            pairs_converged = all;
            if all {
                found_below = (0..p)
                    .filter(|&i| 1.0 / theta[i] - sigma < lambda_max)
                    .count();
            }
            x = yq;
            mx = myq;
            m_orthonormalise(m, &mut x, &mut mx, &mut seed);
        }
        // §5.5 step 5: the p lowest Ritz values must all lie below λ_max.
        let basis = match converged {
            Some((theta, xq)) => {
                let vals: Vec<f64> = theta
                    .iter()
                    .map(|&t| if t > 0.0 { 1.0 / t - sigma } else { f64::INFINITY })
                    .collect();
                if vals[p - 1] < lambda_max {
                    let mut vectors = Mat::<f64>::from_fn(n, p, |i, c| xq[(i, c)]);
                    normalise_signs(&mut vectors);
                    let values = vals[..p].to_vec();
                    let (max_residual, max_plain_residual) =
                        final_residuals(k, m, sigma, &llt, &values, &vectors);
                    return Ok(LowModes {
                        values,
                        vectors,
                        sturm_count: p,
                        subspace_size: q,
                        iterations,
                        enlargements: attempt,
                        dense: false,
                        max_residual,
                        max_plain_residual,
                    });
                }
                found_below = vals.iter().filter(|&&v| v < lambda_max).count().min(p);
                xq
            }
            // An enlarged block whose p lowest pairs converged without the missed mode.
            None if pairs_converged => x.clone(),
            None => {
                return Err(FeError::SolverFailed {
                    what,
                    detail: format!(
                        "subspace iteration ({q} vectors, {p} modes below lambda_max = {lambda_max:e}) not converged after {} iterations: largest relative residual {worst:e}",
                        opts.max_iterations
                    ),
                })
            }
        };
        if attempt == opts.max_enlargements {
            break;
        }
        // Enlarge: the converged block plus q0 fresh vectors of another seed (§5.5 step 5),
        // or the dense problem if that is too large (step 8).
        let q_new = (q + q0).min(n);
        if too_big(q_new) {
            return dense(iterations, attempt + 1);
        }
        let fresh = pseudo_random_block(n, q0, 2 + attempt as u64);
        x = Mat::<f64>::from_fn(n, q_new, |i, c| {
            if c < q {
                basis[(i, c)]
            } else {
                fresh[(i, c - q)]
            }
        });
        mx = m * &x;
        m_orthonormalise(m, &mut x, &mut mx, &mut seed);
    }
    Err(FeError::SolverFailed {
        what,
        detail: format!(
            "count check failed: the Sturm count gives {p} eigenvalues below lambda_max = {lambda_max:e}, the converged subspace has {found_below} after {} enlargements",
            opts.max_enlargements
        ),
    })
}
