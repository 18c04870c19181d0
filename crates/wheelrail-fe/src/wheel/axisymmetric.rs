//! Axisymmetric solid elements with circumferential harmonic n (section_fe.md §5.1).

use faer::Mat;

use crate::element::quad_points;
use crate::error::{FeError, Result};
use crate::linalg::{normalise_signs, sym_gen_eig_below, sym_gen_eig_shifted, SubspaceOptions};
use crate::mesh::Mesh;
use crate::rail::Material;
use crate::wheel::WheelEigensolver;

/// Stiffness and mass of harmonic `n` for a mesh in the meridian plane (r, a) (first coordinate
/// r > 0), DOFs (U_r, U_θ, U_a) of node i at 3i, 3i + 1, 3i + 2 (section_fe.md §5.1). Both
/// include the circumferential weight π (n ≥ 1) or 2π (n = 0).
pub fn harmonic_matrices(mesh: &Mesh, mat: &Material, n: usize) -> (Mat<f64>, Mat<f64>) {
    let nn = mesh.n_nodes();
    let (lam, mu) = mat.lame();
    let rho = mat.density_kg_m3;
    let wn = if n == 0 {
        2.0 * std::f64::consts::PI
    } else {
        std::f64::consts::PI
    };
    let nf = n as f64;
    let mut k = Mat::<f64>::zeros(3 * nn, 3 * nn);
    let mut m = Mat::<f64>::zeros(3 * nn, 3 * nn);
    let d = [
        [lam + 2.0 * mu, lam, lam],
        [lam, lam + 2.0 * mu, lam],
        [lam, lam, lam + 2.0 * mu],
    ];
    for (e, conn) in mesh.elements.iter().enumerate() {
        for qp in quad_points(&mesh.element_coords(e)) {
            let r = qp.y;
            let w = qp.w * r * wn;
            // B: 6 strains × 27 DOFs (section_fe.md §5.1).
            let mut b = [[0.0f64; 27]; 6];
            for i in 0..9 {
                let (ni, nr, na) = (qp.n[i], qp.n_y[i], qp.n_z[i]);
                let (cr, ct, ca) = (3 * i, 3 * i + 1, 3 * i + 2);
                b[0][cr] = nr;
                b[1][cr] = ni / r;
                b[1][ct] = nf * ni / r;
                b[2][ca] = na;
                b[3][cr] = na;
                b[3][ca] = nr;
                b[4][ct] = nr - ni / r;
                b[4][cr] = -nf * ni / r;
                b[5][ct] = na;
                b[5][ca] = -nf * ni / r;
            }
            // DB
            let mut db = [[0.0f64; 27]; 6];
            for c in 0..27 {
                for s in 0..3 {
                    db[s][c] = d[s][0] * b[0][c] + d[s][1] * b[1][c] + d[s][2] * b[2][c];
                }
                for s in 3..6 {
                    db[s][c] = mu * b[s][c];
                }
            }
            for p in 0..27 {
                let gp = 3 * conn[p / 3] + p % 3;
                for q in 0..27 {
                    let mut s = 0.0;
                    for t in 0..6 {
                        s += b[t][p] * db[t][q];
                    }
                    if s != 0.0 {
                        let gq = 3 * conn[q / 3] + q % 3;
                        k[(gp, gq)] += w * s;
                    }
                }
            }
            for i in 0..9 {
                for j in 0..9 {
                    let v = w * rho * qp.n[i] * qp.n[j];
                    for c in 0..3 {
                        m[(3 * conn[i] + c, 3 * conn[j] + c)] += v;
                    }
                }
            }
        }
    }
    (k, m)
}

/// Natural frequencies (Hz, ascending, up to `f_max_hz`) and unit-modal-mass shapes on all
/// 3 × n_nodes DOFs (fixed DOFs zero) of harmonic `n`, with the DOFs in `fixed` removed
/// (section_fe.md §5.2). Requires the first coordinate r > 0 at every Gauss point.
pub fn harmonic_modes(
    mesh: &Mesh,
    mat: &Material,
    n: usize,
    fixed: &[usize],
    f_max_hz: f64,
) -> Result<(Vec<f64>, Mat<f64>)> {
    let (f, s, _) = harmonic_modes_and_residual(mesh, mat, n, fixed, f_max_hz, None)?;
    Ok((f, s))
}

/// Frequencies (Hz), unit-modal-mass shapes and, if asked, the residual static flexibility.
pub type HarmonicModes = (Vec<f64>, Mat<f64>, Option<Mat<f64>>);

/// [`harmonic_modes`], and for load/observation vectors `loads` (columns on all 3 × n_nodes
/// DOFs) the residual static flexibility of the modes above `f_max_hz` (section_fe.md §5.3):
/// R = Pᵀ K_n⁻¹ P − Σ_{f_m ≤ f_max} (Pᵀψ_m)(Pᵀψ_m)ᵀ / ω_m² on the free DOFs (K_n must then be
/// positive definite: a clamped bore).
pub fn harmonic_modes_and_residual(
    mesh: &Mesh,
    mat: &Material,
    n: usize,
    fixed: &[usize],
    f_max_hz: f64,
    loads: Option<&Mat<f64>>,
) -> Result<HarmonicModes> {
    harmonic_modes_and_residual_with(
        mesh,
        mat,
        n,
        fixed,
        f_max_hz,
        loads,
        WheelEigensolver::default(),
    )
}

/// [`harmonic_modes_and_residual`] with the eigensolver chosen (section_fe.md §5.5): the
/// subspace iteration for the modes below f_max, or the dense reference. Both give the same
/// modes to round-off, signs fixed as §5.5 step 6.
pub fn harmonic_modes_and_residual_with(
    mesh: &Mesh,
    mat: &Material,
    n: usize,
    fixed: &[usize],
    f_max_hz: f64,
    loads: Option<&Mat<f64>>,
    solver: WheelEigensolver,
) -> Result<HarmonicModes> {
    if let Some(p) = mesh.nodes.iter().find(|p| p[0] < 0.0) {
        return Err(FeError::InvalidParameter {
            name: "wheel mesh radius",
            value: p[0],
            allowed: ">= 0 m (the meridian plane is r >= 0)".into(),
        });
    }
    let (k, m) = harmonic_matrices(mesh, mat, n);
    let ndof = k.nrows();
    let mut is_fixed = vec![false; ndof];
    for &f in fixed {
        is_fixed[f] = true;
    }
    let free: Vec<usize> = (0..ndof).filter(|&i| !is_fixed[i]).collect();
    let nf = free.len();
    let kf = Mat::<f64>::from_fn(nf, nf, |i, j| k[(free[i], free[j])]);
    let mf = Mat::<f64>::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
    let sigma = (2.0 * std::f64::consts::PI * 10.0f64).powi(2);
    let (vals, mut vecs) = match solver {
        WheelEigensolver::Dense => sym_gen_eig_shifted(&kf, &mf, sigma, "wheel mass matrix")?,
        WheelEigensolver::Subspace => {
            // section_fe.md §5.5: the modes with λ < λ_max = (2π f_max)². For n = 0 the U_θ
            // DOFs decouple exactly from (U_r, U_a) (§5.1: no strain couples them, M is
            // diagonal in the components), so the two families are solved apart (step 9).
            let lambda_max = (2.0 * std::f64::consts::PI * f_max_hz).powi(2);
            let groups: Vec<Vec<usize>> = if n == 0 {
                let (theta, ra): (Vec<usize>, Vec<usize>) =
                    (0..nf).partition(|&i| free[i] % 3 == 1);
                [ra, theta].into_iter().filter(|g| !g.is_empty()).collect()
            } else {
                vec![(0..nf).collect()]
            };
            let mut pairs: Vec<(f64, Vec<f64>)> = Vec::new();
            for g in &groups {
                let ng = g.len();
                let kg = Mat::<f64>::from_fn(ng, ng, |i, j| kf[(g[i], g[j])]);
                let mg = Mat::<f64>::from_fn(ng, ng, |i, j| mf[(g[i], g[j])]);
                let low = sym_gen_eig_below(
                    &kg,
                    &mg,
                    sigma,
                    lambda_max,
                    &SubspaceOptions::default(),
                    None,
                    "wheel modes (subspace iteration)",
                )?;
                for (c, &v) in low.values.iter().enumerate() {
                    let mut x = vec![0.0; nf];
                    for (i, &gi) in g.iter().enumerate() {
                        x[gi] = low.vectors[(i, c)];
                    }
                    pairs.push((v, x));
                }
            }
            pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
            let vecs = Mat::<f64>::from_fn(nf, pairs.len(), |i, c| pairs[c].1[i]);
            (pairs.iter().map(|p| p.0).collect(), vecs)
        }
    };
    let mut freqs = Vec::new();
    for &l in &vals {
        let f = l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
        if f > f_max_hz {
            break;
        }
        freqs.push(f);
    }
    // §5.5 step 6: the sign of each kept shape (the dense path's vectors too).
    if matches!(solver, WheelEigensolver::Dense) {
        vecs = Mat::<f64>::from_fn(nf, freqs.len(), |i, c| vecs[(i, c)]);
    }
    normalise_signs(&mut vecs);
    let shapes = Mat::<f64>::from_fn(ndof, freqs.len(), |i, c| {
        free.binary_search(&i).map_or(0.0, |p| vecs[(p, c)])
    });
    let residual = match loads {
        None => None,
        Some(p) => {
            let nl = p.ncols();
            let pf = Mat::<f64>::from_fn(nf, nl, |i, j| p[(free[i], j)]);
            let mut x = pf.clone();
            crate::linalg::spd_solve(&kf, &mut x, "wheel stiffness (clamped bore)")?;
            let mut r = pf.transpose() * &x;
            let q = shapes.transpose() * p;
            for (c, &f) in freqs.iter().enumerate() {
                let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
                for i in 0..nl {
                    for j in 0..nl {
                        r[(i, j)] -= q[(c, i)] * q[(c, j)] / w2;
                    }
                }
            }
            Some(r)
        }
    };
    Ok((freqs, shapes, residual))
}
