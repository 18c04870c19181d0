//! Kalker's non-steady linear theory for harmonic creepage, in the frequency domain
//! (`exact_contact.md` §10).

use crate::error::{positive, Error, Result};
use crate::fft::Workspace;
use crate::gmres::gmres;
use crate::grid::Mode;
use crate::kalker::{ellipse_setup, richardson};
use crate::material::Material;
use crate::normal::NormalSolution;
use crate::solver::Solver;
use num_complex::Complex64;

/// Complex amplitudes of harmonic creepages, X(t) = Re{X′ e^{iωt}} (`conventions.md` §5).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HarmonicCreepage {
    /// ξ′x (–).
    pub xi_x: Complex64,
    /// ξ′y (–).
    pub xi_y: Complex64,
    /// φ′ (1/m).
    pub spin_per_m: Complex64,
}

/// Harmonic response of the linear theory (no slip): complex force amplitudes on the wheel.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicSolution {
    /// F′x (N).
    pub fx_n: Complex64,
    /// F′y (N).
    pub fy_n: Complex64,
    /// M′z about the origin (N m).
    pub mz_nm: Complex64,
    /// Traction amplitude p′x at every cell (Pa).
    pub traction_x_pa: Vec<Complex64>,
    /// Traction amplitude p′y (Pa).
    pub traction_y_pa: Vec<Complex64>,
    /// Relative residual ‖M p − w‖/‖w‖ (after preconditioning the norms are those of the
    /// real and imaginary parts together).
    pub residual: f64,
    /// GMRES iterations.
    pub gmres_iterations: usize,
}

/// GMRES restart length of the harmonic solve: the marching preconditioner weakens as κ
/// grows (≈ 35 products at κ = 0, ≈ 250 at κ = 3 on 20 cells per axis with this restart,
/// ≈ 1500 with a restart of 60), so a long restart is kept (`exact_contact.md` §10).
const HARMONIC_RESTART: usize = 200;

/// Most GMRES iterations of one harmonic solve.
const HARMONIC_MAX_ITERATIONS: usize = 4000;

/// Largest k Δx (rad) accepted: at least ≈ 10 cells per wavelength 2π/k.
pub const MAX_PHASE_PER_CELL: f64 = 0.6;

impl Solver {
    /// Harmonic creepage of wavenumber k = ω/V (1/m) in Kalker's linear non-steady theory
    /// (μ = ∞) on the contact area of `normal` (`exact_contact.md` §10): solves
    /// s′ = w′ − (e^{−ikΔx} u′_{i+1} − u′_i)/Δx = 0 on every contact cell.
    /// k = 0 is the steady linear theory. Errors: k Δx > [`MAX_PHASE_PER_CELL`], non-finite
    /// input, non-convergence.
    pub fn harmonic_linear(
        &self,
        normal: &NormalSolution,
        wavenumber_per_m: f64,
        creepage: HarmonicCreepage,
        tolerance: f64,
    ) -> Result<HarmonicSolution> {
        let grid = self.grid();
        self.check_len("pressure_pa", normal.pressure_pa.len())?;
        positive("tolerance", tolerance)?;
        let theta = wavenumber_per_m * grid.dx_m();
        if !theta.is_finite() || theta.abs() > MAX_PHASE_PER_CELL {
            return Err(Error::InvalidParameter {
                name: "wavenumber_per_m",
                value: wavenumber_per_m,
                allowed: "|k| Δx ≤ 0.6 (≥ 10 cells per wavelength): refine the grid along x",
            });
        }
        for (name, v) in [
            ("xi_x", creepage.xi_x),
            ("xi_y", creepage.xi_y),
            ("spin_per_m", creepage.spin_per_m),
        ] {
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(Error::InvalidParameter {
                    name,
                    value: if v.re.is_finite() { v.im } else { v.re },
                    allowed: "finite",
                });
            }
        }
        if grid.mode() == Mode::LineContact && wavenumber_per_m != 0.0 {
            // In plane strain the displacement itself is defined only up to a constant (log
            // kernel), and the non-steady term ik u′ depends on it (`exact_contact.md` §10).
            return Err(Error::WrongMode {
                what: "non-steady rolling (k ≠ 0)",
                mode: "line-contact",
            });
        }
        if grid.mode() == Mode::LineContact && creepage.spin_per_m != Complex64::new(0.0, 0.0) {
            return Err(Error::WrongMode {
                what: "spin",
                mode: "line-contact",
            });
        }
        let ny = grid.ny();
        let mut cells: Vec<usize> = (0..grid.len())
            .filter(|&c| normal.pressure_pa[c] > 0.0)
            .collect();
        cells.sort_by(|a, b| (b / ny).cmp(&(a / ny)).then(a.cmp(b)));
        let nc = cells.len();
        if nc == 0 {
            return Err(Error::NoContact {
                reason: "the normal solution has no loaded cell",
            });
        }
        let mut pos = vec![usize::MAX; grid.len()];
        for (k, &c) in cells.iter().enumerate() {
            pos[c] = k;
        }
        let up: Vec<Option<usize>> = cells
            .iter()
            .map(|&c| (c / ny + 1 < grid.nx() && pos[c + ny] != usize::MAX).then(|| pos[c + ny]))
            .collect();
        // Rigid slip amplitude w′ (1.1); unknowns [Re p (x, y interleaved), Im p].
        let n2 = 2 * nc;
        let mut rhs = vec![0.0; 2 * n2];
        for (k, &c) in cells.iter().enumerate() {
            let (x, y) = (grid.x_m(c / ny), grid.y_m(c % ny));
            let wx = creepage.xi_x - creepage.spin_per_m * y;
            let wy = creepage.xi_y + creepage.spin_per_m * x;
            rhs[2 * k] = wx.re;
            rhs[2 * k + 1] = wy.re;
            rhs[n2 + 2 * k] = wx.im;
            rhs[n2 + 2 * k + 1] = wy.im;
        }
        let bnorm = rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
        let infl = self.influence();
        let phase = Complex64::new(theta.cos(), -theta.sin());
        let inv_dx = 1.0 / grid.dx_m();
        // Local coefficients: self m00 = (φ A(1,0) − A(0,0))/Δx, upstream m01 = (φ A(0,0) − A(−1,0))/Δx.
        let m00 =
            [0, 1].map(|c| (phase * infl.next_tangential[c] - infl.self_tangential[c]) * inv_dx);
        let m01 =
            [0, 1].map(|c| (phase * infl.self_tangential[c] - infl.next_tangential[c]) * inv_dx);
        let mut ws = Workspace::default();
        let mut fpx = vec![0.0; grid.len()];
        let mut fpy = vec![0.0; grid.len()];
        let (mut urx, mut ury) = (vec![0.0; infl.out_len()], vec![0.0; infl.out_len()]);
        let (mut uix, mut uiy) = (vec![0.0; infl.out_len()], vec![0.0; infl.out_len()]);
        let mut products = 0;
        let mut apply = |v: &[f64], out: &mut [f64]| {
            for (part, (ox, oy)) in [(0, (&mut urx, &mut ury)), (1, (&mut uix, &mut uiy))] {
                fpx.iter_mut().for_each(|x| *x = 0.0);
                fpy.iter_mut().for_each(|x| *x = 0.0);
                for (k, &c) in cells.iter().enumerate() {
                    fpx[c] = v[part * n2 + 2 * k];
                    fpy[c] = v[part * n2 + 2 * k + 1];
                }
                infl.tangential(&fpx, &fpy, ox, oy, &mut ws);
            }
            products += 1;
            for (k, &c) in cells.iter().enumerate() {
                for (comp, (ur, ui)) in [(0, (&urx, &uix)), (1, (&ury, &uiy))] {
                    let here = Complex64::new(ur[c], ui[c]);
                    let next = Complex64::new(ur[c + ny], ui[c + ny]);
                    let m = (phase * next - here) * inv_dx;
                    out[2 * k + comp] = m.re;
                    out[n2 + 2 * k + comp] = m.im;
                }
            }
        };
        let precond = |r: &[f64], y: &mut [f64]| {
            for k in 0..nc {
                for comp in 0..2 {
                    let yu = match up[k] {
                        Some(u) => Complex64::new(y[2 * u + comp], y[n2 + 2 * u + comp]),
                        None => Complex64::new(0.0, 0.0),
                    };
                    let rk = Complex64::new(r[2 * k + comp], r[n2 + 2 * k + comp]);
                    let yk = (rk - m01[comp] * yu) / m00[comp];
                    y[2 * k + comp] = yk.re;
                    y[n2 + 2 * k + comp] = yk.im;
                }
            }
        };
        let mut p = vec![0.0; 2 * n2];
        let out = if bnorm > 0.0 {
            gmres(
                &rhs,
                &mut p,
                &mut apply,
                precond,
                tolerance * bnorm,
                HARMONIC_RESTART,
                HARMONIC_MAX_ITERATIONS,
            )
        } else {
            crate::gmres::GmresOutcome {
                residual: 0.0,
                iterations: 0,
            }
        };
        let residual = if bnorm > 0.0 {
            out.residual / bnorm
        } else {
            0.0
        };
        if residual > 10.0 * tolerance {
            return Err(Error::NotConverged {
                solver: "harmonic linear theory (GMRES)",
                iterations: out.iterations,
                residual,
                tolerance,
                hint: "; loosen the tolerance or refine the grid",
            });
        }
        let area = grid.cell_area_m2();
        let zero = Complex64::new(0.0, 0.0);
        let mut sol = HarmonicSolution {
            fx_n: zero,
            fy_n: zero,
            mz_nm: zero,
            traction_x_pa: vec![zero; grid.len()],
            traction_y_pa: vec![zero; grid.len()],
            residual,
            gmres_iterations: out.iterations,
        };
        for (k, &c) in cells.iter().enumerate() {
            let px = Complex64::new(p[2 * k], p[n2 + 2 * k]);
            let py = Complex64::new(p[2 * k + 1], p[n2 + 2 * k + 1]);
            let (x, y) = (grid.x_m(c / ny), grid.y_m(c % ny));
            sol.traction_x_pa[c] = px;
            sol.traction_y_pa[c] = py;
            sol.fx_n += px * area;
            sol.fy_n += py * area;
            if grid.mode() == Mode::HalfSpace {
                sol.mz_nm += (px * (-y) + py * x) * area;
            }
        }
        Ok(sol)
    }
}

/// Frequency-dependent Kalker coefficients C(κ) (complex), κ = ωa/V, for harmonic creepage
/// (`exact_contact.md` §10): F′x = −G c² C11(κ) ξ′x, F′y = −G c² C22(κ) ξ′y − G c³ C23(κ) φ′,
/// M′z = +G c³ C23′(κ) ξ′y − G c⁴ C33(κ) φ′, with the staircase area correction of §6. C23 is
/// measured from F′y(φ′) and C23′ from M′z(ξ′y); they are equal by reciprocity (§10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicKalker {
    /// Reduced frequency κ = ωa/V (–).
    pub kappa: f64,
    /// C11(κ).
    pub c11: Complex64,
    /// C22(κ).
    pub c22: Complex64,
    /// C23(κ) (lateral force from spin).
    pub c23: Complex64,
    /// C33(κ).
    pub c33: Complex64,
    /// C23′(κ) = M′z/(G c³ ξ′y), the spin moment from lateral creepage (reciprocity check:
    /// equal to `c23`).
    pub c23_reciprocal: Complex64,
}

/// The four grid offsets (0, ½)² cells of the staircase averaging (`exact_contact.md` §6).
pub const OFFSETS: [[f64; 2]; 4] = [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5], [0.5, 0.5]];

/// [`HarmonicKalker`] on one grid of `cells_per_axis` cells per axis, averaged over the four
/// offsets (0, ½)² as [`crate::kalker_averaged`].
pub fn kalker_harmonic(
    material: &Material,
    a_m: f64,
    b_m: f64,
    cells_per_axis: usize,
    kappa: f64,
) -> Result<HarmonicKalker> {
    let mut v = kalker_harmonic_many(
        material,
        a_m,
        b_m,
        cells_per_axis,
        &[kappa],
        &OFFSETS,
        1e-10,
    )?;
    v.pop().ok_or(Error::InvalidParameter {
        name: "kappa",
        value: kappa,
        allowed: "one value",
    })
}

/// [`HarmonicKalker`] at every reduced frequency of `kappas` on one grid of `cells_per_axis`
/// cells per axis, averaged over `offsets` (each in [0, 1)², cells; [`OFFSETS`] for the
/// four-offset mean, `&[[0.0, 0.0]]` for one grid): the solver of each offset is built once
/// and reused for every κ (`exact_contact.md` §10). Each κ costs three harmonic solves per
/// offset (ξ′x, ξ′y, φ′; M′z(ξ′y) gives C23′ from the ξ′y solve), each to the relative
/// residual `tolerance` ([`Solver::harmonic_linear`]; 1e-10 in [`kalker_harmonic`]).
pub fn kalker_harmonic_many(
    material: &Material,
    a_m: f64,
    b_m: f64,
    cells_per_axis: usize,
    kappas: &[f64],
    offsets: &[[f64; 2]],
    tolerance: f64,
) -> Result<Vec<HarmonicKalker>> {
    for &kappa in kappas {
        crate::error::finite("kappa", kappa)?;
    }
    if offsets.is_empty() {
        return Err(Error::InvalidParameter {
            name: "offsets",
            value: 0.0,
            allowed: "at least one grid offset",
        });
    }
    let g = material.shear_modulus_pa();
    let c = (a_m * b_m).sqrt();
    let zero = Complex64::new(0.0, 0.0);
    let mut acc: Vec<HarmonicKalker> = kappas
        .iter()
        .map(|&kappa| HarmonicKalker {
            kappa,
            c11: zero,
            c22: zero,
            c23: zero,
            c33: zero,
            c23_reciprocal: zero,
        })
        .collect();
    let xi = 1e-4;
    let phi = xi / c;
    let weight = 1.0 / offsets.len() as f64;
    let one = Complex64::new(1.0, 0.0);
    for &off in offsets {
        let (solver, normal, ratio) = ellipse_setup(material, a_m, b_m, cells_per_axis, off)?;
        let corr = |m: f64| weight * ratio.powf(m / 2.0);
        for h in acc.iter_mut() {
            let k = h.kappa / a_m;
            let solve = |cr: HarmonicCreepage| solver.harmonic_linear(&normal, k, cr, tolerance);
            let sx = solve(HarmonicCreepage {
                xi_x: one * xi,
                ..HarmonicCreepage::default()
            })?;
            let sy = solve(HarmonicCreepage {
                xi_y: one * xi,
                ..HarmonicCreepage::default()
            })?;
            let ss = solve(HarmonicCreepage {
                spin_per_m: one * phi,
                ..HarmonicCreepage::default()
            })?;
            h.c11 += -sx.fx_n / (g * c * c * xi) * corr(2.0);
            h.c22 += -sy.fy_n / (g * c * c * xi) * corr(2.0);
            h.c23 += -ss.fy_n / (g * c.powi(3) * phi) * corr(3.0);
            h.c33 += -ss.mz_nm / (g * c.powi(4) * phi) * corr(4.0);
            h.c23_reciprocal += sy.mz_nm / (g * c.powi(3) * xi) * corr(3.0);
        }
    }
    Ok(acc)
}

/// [`kalker_harmonic`] on n and 2n cells per axis, extrapolated by [`richardson`] (order 1),
/// real and imaginary parts alike. Returns (extrapolated, coarse, fine).
pub fn kalker_harmonic_extrapolated(
    material: &Material,
    a_m: f64,
    b_m: f64,
    cells_per_axis: usize,
    kappa: f64,
) -> Result<(HarmonicKalker, HarmonicKalker, HarmonicKalker)> {
    let c1 = kalker_harmonic(material, a_m, b_m, cells_per_axis, kappa)?;
    let c2 = kalker_harmonic(material, a_m, b_m, 2 * cells_per_axis, kappa)?;
    let r = |a: Complex64, b: Complex64| {
        Complex64::new(richardson(a.re, b.re, 1.0), richardson(a.im, b.im, 1.0))
    };
    Ok((
        HarmonicKalker {
            kappa,
            c11: r(c1.c11, c2.c11),
            c22: r(c1.c22, c2.c22),
            c23: r(c1.c23, c2.c23),
            c33: r(c1.c33, c2.c33),
            c23_reciprocal: r(c1.c23_reciprocal, c2.c23_reciprocal),
        },
        c1,
        c2,
    ))
}
