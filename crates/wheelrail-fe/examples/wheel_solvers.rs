//! The wheel's two eigensolvers on the default mesh (section_fe.md §5.5): per harmonic the
//! subspace iteration's p, q, iterations and residuals, then the largest relative differences
//! of the frequencies, the modal constants at the contact and the static residual against the
//! dense reference, and the time of each. Argument: element size in m (default 0.030).
use std::time::Instant;
use wheelrail_fe::linalg::{sym_gen_eig_below, SubspaceOptions};
use wheelrail_fe::mesh::GEOMETRY_TOL_M;
use wheelrail_fe::rail::Material;
use wheelrail_fe::wheel::axisymmetric::harmonic_matrices;
use wheelrail_fe::wheel::{WheelEigensolver, WheelFe, WheelOptions, WheelProfile};

fn main() -> Result<(), wheelrail_fe::FeError> {
    let h_m: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.030);
    let material = Material::rail_steel();
    let profile = WheelProfile::coach_920();
    let defaults = WheelOptions {
        h_m,
        ..Default::default()
    };
    let mesh = profile.mesh(h_m)?;
    let sigma = (2.0 * std::f64::consts::PI * 10.0f64).powi(2);
    let lambda_max = (2.0 * std::f64::consts::PI * defaults.f_max_hz).powi(2);
    for n in 0..=defaults.n_max {
        let (k, m) = harmonic_matrices(&mesh, &material, n);
        let free: Vec<usize> = (0..k.nrows())
            .filter(|&d| (mesh.nodes[d / 3][0] - profile.bore_radius_m).abs() >= GEOMETRY_TOL_M)
            .collect();
        let nf = free.len();
        let kf = faer::Mat::from_fn(nf, nf, |i, j| k[(free[i], free[j])]);
        let mf = faer::Mat::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
        let t = Instant::now();
        let low = sym_gen_eig_below(
            &kf,
            &mf,
            sigma,
            lambda_max,
            &SubspaceOptions::default(),
            None,
            "wheel",
        )?;
        println!(
            "n = {n:2}: {nf} DOF, p = {:2}, q = {:2}, {:3} iterations, dense {}, shift-invert residual {:.1e}, plain {:.1e}, {:.2?}",
            low.sturm_count,
            low.subspace_size,
            low.iterations,
            low.dense,
            low.max_residual,
            low.max_plain_residual,
            t.elapsed()
        );
    }
    let build = |eigensolver| -> Result<(WheelFe, std::time::Duration), wheelrail_fe::FeError> {
        let t = Instant::now();
        let w = WheelFe::new(
            profile,
            material,
            WheelOptions {
                eigensolver,
                ..defaults
            },
        )?;
        Ok((w, t.elapsed()))
    };
    let (d, td) = build(WheelEigensolver::Dense)?;
    let (s, ts) = build(WheelEigensolver::Subspace)?;
    println!("dense {td:.2?}, subspace {ts:.2?}");
    assert_eq!(d.modes().len(), s.modes().len(), "mode count");
    let (mut df, mut dc) = (0.0f64, 0.0f64);
    let norm = |c: &[f64; 3]| c.iter().map(|v| v * v).sum::<f64>().sqrt();
    let psi_max = d
        .modes()
        .iter()
        .map(|m| norm(&m.contact))
        .fold(0.0, f64::max);
    for (a, b) in s.modes().iter().zip(d.modes()) {
        assert_eq!(a.n, b.n);
        df = df.max((a.freq_hz / b.freq_hz - 1.0).abs());
        // Relative to the mode's own |ψ|, at least 1e-6 of the largest (the n = 0 torsional
        // modes have ψ = 0 by symmetry), as tests/wheel_subspace.rs.
        let nb = norm(&b.contact).max(1e-6 * psi_max);
        {
            let e = (0..3)
                .map(|i| (a.contact[i] - b.contact[i]).powi(2))
                .sum::<f64>()
                .sqrt()
                .min(
                    (0..3)
                        .map(|i| (a.contact[i] + b.contact[i]).powi(2))
                        .sum::<f64>()
                        .sqrt(),
                );
            dc = dc.max(e / nb);
        }
    }
    let mut dr = 0.0f64;
    // R_n is a difference (section_fe.md §5.3): relative to its terms, |R_n| + Σ_m |ψ_i ψ_j|/ω_m²
    // of the dense modes of harmonic n, as tests/wheel_subspace.rs.
    for (n, (ra, rb)) in s
        .static_residual()
        .iter()
        .zip(d.static_residual())
        .enumerate()
    {
        for i in 0..3 {
            for j in 0..3 {
                let scale = d
                    .modes()
                    .iter()
                    .filter(|m| m.n == n)
                    .map(|m| {
                        (m.contact[i] * m.contact[j]).abs()
                            / (2.0 * std::f64::consts::PI * m.freq_hz).powi(2)
                    })
                    .sum::<f64>()
                    + rb[i][j].abs();
                if scale > 0.0 {
                    dr = dr.max((ra[i][j] - rb[i][j]).abs() / scale);
                }
            }
        }
    }
    let mut dh = 0.0f64;
    for f in [100.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0] {
        let (ha, hb) = (s.receptance(f)?.h, d.receptance(f)?.h);
        for i in 0..3 {
            for j in 0..3 {
                let scale = hb[i][i].norm().max(hb[j][j].norm());
                dh = dh.max((ha[i][j] - hb[i][j]).norm() / scale);
            }
        }
    }
    println!(
        "{} modes; max relative difference subspace vs dense: frequency {df:.2e}, contact constants {dc:.2e}, static residual {dr:.2e}, receptance {dh:.2e}",
        d.modes().len()
    );
    Ok(())
}
