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
