//! The tangential problem (`exact_contact.md` §3, §5.2): steady rolling with creepages and
//! spin, or a static shift, with Coulomb friction; semi-smooth Newton with preconditioned
//! GMRES.

use crate::error::{finite, Error, Result};
use crate::fft::Workspace;
use crate::gmres::gmres;
use crate::grid::Mode;
use crate::normal::NormalSolution;
use crate::solver::Solver;

/// Creepages of the wheel relative to the rail (`conventions.md` §3): rigid slip
/// w = (ξx − φ y, ξy + φ x) (`exact_contact.md` (1.1)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Creepage {
    /// Longitudinal creepage ξx (–), > 0 braking.
    pub xi_x: f64,
    /// Lateral creepage ξy (–).
    pub xi_y: f64,
    /// Spin creepage φ = ξs (1/m), about +z.
    pub spin_per_m: f64,
}

/// Which tangential problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tangential {
    /// Steady rolling (`exact_contact.md` (3.2), (4.3)); slip is dimensionless (velocity / V).
    Rolling(Creepage),
    /// Static shift of the wheel relative to the rail from the unloaded state
    /// (`exact_contact.md` (3.3)), (m); slip is a displacement (m).
    Shift {
        /// Rigid shift along x (m).
        shift_x_m: f64,
        /// Rigid shift along y (m).
        shift_y_m: f64,
    },
}

/// Options of the tangential solver (`exact_contact.md` §5.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialOptions {
    /// Tolerance on the relative residual r_t (default 1e-8).
    pub tolerance: f64,
    /// Maximum number of Newton steps (default 60).
    pub max_newton: usize,
    /// GMRES restart length (default 60).
    pub gmres_restart: usize,
    /// Maximum GMRES iterations per Newton step (default 400).
    pub max_gmres: usize,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-8,
            max_newton: 60,
            gmres_restart: 60,
            max_gmres: 400,
        }
    }
}

/// State of a cell in the solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellState {
    /// Outside the contact area (p_n = 0).
    Exterior,
    /// In contact, sticking (s = 0, |p_t| ≤ μ p_n).
    Stick,
    /// In contact, slipping (|p_t| = μ p_n, p_t opposite to s).
    Slip,
}

/// Total tangential forces and spin moment on the wheel (`exact_contact.md` (1.2)), about
/// the origin of the grid's coordinates (the patch centre for a Hertz gap).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    /// F_x (N; N/m for a line contact).
    pub fx_n: f64,
    /// F_y (N; N/m for a line contact).
    pub fy_n: f64,
    /// M_z about +z through the origin (N m; 0 for a line contact).
    pub mz_nm: f64,
}

/// Solution of the tangential problem.
#[derive(Debug, Clone, PartialEq)]
pub struct TangentialSolution {
    /// Traction p_x on the wheel at every cell (Pa), index `i * ny + j`.
    pub traction_x_pa: Vec<f64>,
    /// Traction p_y on the wheel (Pa).
    pub traction_y_pa: Vec<f64>,
    /// Slip s_x at every cell (dimensionless for rolling, m for shift; 0 outside contact).
    pub slip_x: Vec<f64>,
    /// Slip s_y.
    pub slip_y: Vec<f64>,
    /// Stick / slip / exterior flag of every cell.
    pub state: Vec<CellState>,
    /// F_x, F_y, M_z on the wheel.
    pub forces: Forces,
    /// −∬ p_t·s dA on the grid (`exact_contact.md` (3.5)): N for rolling (power / V), J
    /// for shift. **A convergence diagnostic only**: it is biased low by O(Δx) and is zero
    /// in the linear theory (μ = ∞). The frictional power is W = −V(F_x ξx + F_y ξy + M_z φ)
    /// (`conventions.md` §3, `exact_contact.md` §3.4), which the core computes from
    /// [`TangentialSolution::forces`] with `wheelrail::wear::power::mean_power_w`.
    pub dissipation: f64,
    /// Relative residual r_t at the solution (`exact_contact.md` §5.2).
    pub residual: f64,
    /// Newton steps done.
    pub newton_iterations: usize,
    /// GMRES iterations (operator products) over all Newton steps.
    pub gmres_iterations: usize,
}

impl TangentialSolution {
    /// Number of cells in slip.
    pub fn slip_cells(&self) -> usize {
        self.state.iter().filter(|s| **s == CellState::Slip).count()
    }

    /// Number of cells in stick.
    pub fn stick_cells(&self) -> usize {
        self.state
            .iter()
            .filter(|s| **s == CellState::Stick)
            .count()
    }
}

/// The discretised problem on the contact cells: s = w − M p (`exact_contact.md` §4.3).
struct Discrete<'a> {
    solver: &'a Solver,
    rolling: bool,
    /// Flat grid index of each contact cell, sorted by decreasing i (leading edge first).
    cells: Vec<usize>,
    /// For each contact cell, the contact cells processed before it in the preconditioner's
    /// sweep within the stencil of `exact_contact.md` §5.2, with their blocks M_rs.
    stencil: Vec<Vec<(usize, [[f64; 2]; 2])>>,
    /// Rigid slip w at each contact cell (x, y interleaved).
    w: Vec<f64>,
    /// Traction bound g = μ p_n (∞ for the linear theory).
    bound: Vec<f64>,
    /// Self coefficients M_ii (x, y), negative.
    m_self: [f64; 2],
    /// ρ (`exact_contact.md` §5.2).
    rho: f64,
    ws: Workspace,
    full_px: Vec<f64>,
    full_py: Vec<f64>,
    ux: Vec<f64>,
    uy: Vec<f64>,
    products: usize,
}

impl Discrete<'_> {
    /// out = M v on the contact cells (`exact_contact.md` (4.3)).
    fn apply_m(&mut self, v: &[f64], out: &mut [f64]) {
        let grid = self.solver.grid();
        let ny = grid.ny();
        self.full_px.iter_mut().for_each(|x| *x = 0.0);
        self.full_py.iter_mut().for_each(|x| *x = 0.0);
        for (k, &c) in self.cells.iter().enumerate() {
            self.full_px[c] = v[2 * k];
            self.full_py[c] = v[2 * k + 1];
        }
        self.solver.influence().tangential(
            &self.full_px,
            &self.full_py,
            &mut self.ux,
            &mut self.uy,
            &mut self.ws,
        );
        self.products += 1;
        let inv_dx = 1.0 / grid.dx_m();
        for (k, &c) in self.cells.iter().enumerate() {
            if self.rolling {
                out[2 * k] = (self.ux[c + ny] - self.ux[c]) * inv_dx;
                out[2 * k + 1] = (self.uy[c + ny] - self.uy[c]) * inv_dx;
            } else {
                out[2 * k] = -self.ux[c];
                out[2 * k + 1] = -self.uy[c];
            }
        }
    }

    /// Slip s = w − M p.
    fn slip(&mut self, p: &[f64], s: &mut [f64]) {
        self.apply_m(p, s);
        for (si, wi) in s.iter_mut().zip(&self.w) {
            *si = wi - *si;
        }
    }
}

/// Linearisation data of one cell at the current iterate (`exact_contact.md` (5.3)).
#[derive(Clone, Copy)]
enum Local {
    Stick,
    /// ẑ and g/|z|.
    Slip {
        zhat: [f64; 2],
        ratio: f64,
    },
}

/// Residual F (5.2) and the local states at p with slip s.
fn residual(d: &Discrete, p: &[f64], s: &[f64], f: &mut [f64], local: &mut [Local]) -> f64 {
    let mut sum = 0.0;
    for k in 0..d.cells.len() {
        let (px, py) = (p[2 * k], p[2 * k + 1]);
        let (sx, sy) = (s[2 * k], s[2 * k + 1]);
        let zx = px - d.rho * sx;
        let zy = py - d.rho * sy;
        let zn = (zx * zx + zy * zy).sqrt();
        let g = d.bound[k];
        if zn <= g {
            f[2 * k] = d.rho * sx;
            f[2 * k + 1] = d.rho * sy;
            local[k] = Local::Stick;
        } else {
            let zhat = [zx / zn, zy / zn];
            f[2 * k] = px - g * zhat[0];
            f[2 * k + 1] = py - g * zhat[1];
            local[k] = Local::Slip {
                zhat,
                ratio: g / zn,
            };
        }
        sum += f[2 * k] * f[2 * k] + f[2 * k + 1] * f[2 * k + 1];
    }
    sum.sqrt()
}

impl Solver {
    /// Solves the tangential problem (`exact_contact.md` §3, §5.2) on the contact area of
    /// `normal` with friction coefficient `friction` (μ > 0; `f64::INFINITY` gives Kalker's
    /// linear theory, no slip). `warm_start` is an optional previous traction field
    /// (p_x, p_y), one value per cell each.
    ///
    /// Errors: non-finite or ill-posed creepages (|ξ| ≥ 1, |φ|·extent ≥ 1), spin or shift in
    /// a line contact where undefined, invalid μ, non-convergence (with the residual).
    pub fn tangential(
        &self,
        normal: &NormalSolution,
        problem: Tangential,
        friction: f64,
        options: &TangentialOptions,
        warm_start: Option<(&[f64], &[f64])>,
    ) -> Result<TangentialSolution> {
        self.tangential_impl(normal, problem, friction, options, warm_start, false)
            .map(|(s, _)| s)
    }

    /// As [`Solver::tangential`], and, when `sensitivities` is set and the problem is
    /// rolling, the exact derivatives of (F_x, F_y, M_z) with respect to (ξx, ξy, φ) of the
    /// discrete problem at the solution, by three linear solves with the converged Newton
    /// Jacobian (implicit function theorem, `exact_contact.md` §5.3).
    pub(crate) fn tangential_impl(
        &self,
        normal: &NormalSolution,
        problem: Tangential,
        friction: f64,
        options: &TangentialOptions,
        warm_start: Option<(&[f64], &[f64])>,
        sensitivities: bool,
    ) -> Result<(TangentialSolution, Option<[Forces; 3]>)> {
        let grid = self.grid();
        self.check_len("pressure_pa", normal.pressure_pa.len())?;
        if friction.is_nan() || friction <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "friction",
                value: friction,
                allowed: "> 0 (f64::INFINITY for the linear theory)",
            });
        }
        crate::error::positive("tolerance", options.tolerance)?;
        let extent = (grid.nx() as f64 * grid.dx_m()).max(match grid.mode() {
            Mode::HalfSpace => grid.ny() as f64 * grid.dy_m(),
            Mode::LineContact => 0.0,
        });
        let rolling = matches!(problem, Tangential::Rolling(_));
        let rigid = |x: f64, y: f64| -> [f64; 2] {
            match problem {
                Tangential::Rolling(c) => [c.xi_x - c.spin_per_m * y, c.xi_y + c.spin_per_m * x],
                Tangential::Shift {
                    shift_x_m,
                    shift_y_m,
                } => [shift_x_m, shift_y_m],
            }
        };
        match problem {
            Tangential::Rolling(c) => {
                for (name, v) in [("xi_x", c.xi_x), ("xi_y", c.xi_y)] {
                    finite(name, v)?;
                    if v.abs() >= 1.0 {
                        return Err(Error::InvalidParameter {
                            name,
                            value: v,
                            allowed: "|creepage| < 1 (the slip would exceed the rolling speed)",
                        });
                    }
                }
                finite("spin_per_m", c.spin_per_m)?;
                if c.spin_per_m.abs() * extent >= 1.0 {
                    return Err(Error::InvalidParameter {
                        name: "spin_per_m",
                        value: c.spin_per_m,
                        allowed: "|spin| × grid extent < 1 (spin slip below the rolling speed)",
                    });
                }
                if grid.mode() == Mode::LineContact && c.spin_per_m != 0.0 {
                    return Err(Error::WrongMode {
                        what: "spin",
                        mode: "line-contact",
                    });
                }
            }
            Tangential::Shift {
                shift_x_m,
                shift_y_m,
            } => {
                finite("shift_x_m", shift_x_m)?;
                finite("shift_y_m", shift_y_m)?;
                if grid.mode() == Mode::LineContact {
                    // The log kernel's arbitrary constant enters S = w + u as C·F: ill-posed
                    // (`exact_contact.md` §4.2, review D4).
                    return Err(Error::WrongMode {
                        what: "a prescribed shift (the log kernel's constant enters the slip)",
                        mode: "line-contact",
                    });
                }
            }
        }
        let infl = self.influence();
        let m_self = if rolling {
            let dx = grid.dx_m();
            [
                (infl.next_tangential[0] - infl.self_tangential[0]) / dx,
                (infl.next_tangential[1] - infl.self_tangential[1]) / dx,
            ]
        } else {
            [-infl.self_tangential[0], -infl.self_tangential[1]]
        };
        let rho = 2.0 / (m_self[0].abs() + m_self[1].abs());
        // Contact cells, leading edge first.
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
        let stencil = build_stencil(self, &cells, &pos, rolling);
        let mut w = vec![0.0; 2 * nc];
        let mut bound = vec![0.0; nc];
        for (k, &c) in cells.iter().enumerate() {
            let r = rigid(grid.x_m(c / ny), grid.y_m(c % ny));
            w[2 * k] = r[0];
            w[2 * k + 1] = r[1];
            bound[k] = friction * normal.pressure_pa[c];
        }
        let scale = {
            let mut s = 0.0;
            for k in 0..nc {
                let wn = (w[2 * k].powi(2) + w[2 * k + 1].powi(2)).sqrt();
                s += (rho * wn).min(bound[k]).powi(2);
            }
            s.sqrt()
        };
        let mut d = Discrete {
            solver: self,
            rolling,
            cells,
            stencil,
            w,
            bound,
            m_self,
            rho,
            ws: Workspace::default(),
            full_px: vec![0.0; grid.len()],
            full_py: vec![0.0; grid.len()],
            ux: vec![0.0; infl.out_len()],
            uy: vec![0.0; infl.out_len()],
            products: 0,
        };
        let mut p = vec![0.0; 2 * nc];
        if let Some((wx, wy)) = warm_start {
            self.check_len("warm_start.0", wx.len())?;
            self.check_len("warm_start.1", wy.len())?;
            for (k, &c) in d.cells.iter().enumerate() {
                p[2 * k] = wx[c];
                p[2 * k + 1] = wy[c];
            }
        }
        let mut s = vec![0.0; 2 * nc];
        let mut f = vec![0.0; 2 * nc];
        let mut local = vec![Local::Stick; nc];
        let mut newton = 0;
        let mut gmres_total = 0;
        let mut changed = usize::MAX;
        let mut rel;
        if scale == 0.0 {
            // No rigid slip: the traction vanishes identically.
            rel = 0.0;
            d.slip(&p.iter().map(|_| 0.0).collect::<Vec<_>>(), &mut s);
            p.iter_mut().for_each(|v| *v = 0.0);
            changed = 0;
        } else {
            d.slip(&p, &mut s);
            let mut fnorm = residual(&d, &p, &s, &mut f, &mut local);
            rel = fnorm / scale;
            let mut states: Vec<bool> = local.iter().map(|l| matches!(l, Local::Stick)).collect();
            let mut mv = vec![0.0; 2 * nc];
            let mut delta = vec![0.0; 2 * nc];
            let mut rhs = vec![0.0; 2 * nc];
            let mut p_new = vec![0.0; 2 * nc];
            let mut s_new = vec![0.0; 2 * nc];
            let mut f_new = vec![0.0; 2 * nc];
            let mut local_new = local.clone();
            while !(rel <= options.tolerance && changed == 0) && newton < options.max_newton {
                newton += 1;
                for (r, fi) in rhs.iter_mut().zip(&f) {
                    *r = -fi;
                }
                // Inexact Newton, forcing term η = min(0.1, r_t) (quadratic convergence).
                let atol = (fnorm * rel.min(0.1)).max(0.1 * options.tolerance * scale);
                let local_j = local.clone();
                let dd = std::cell::RefCell::new(&mut d);
                let out = gmres(
                    &rhs,
                    &mut delta,
                    |v, out| {
                        let mut dm = dd.borrow_mut();
                        dm.apply_m(v, &mut mv);
                        jacobian_apply(&dm, &local_j, v, &mv, out);
                    },
                    |r, out| {
                        let dm = dd.borrow();
                        precondition(&dm, &local_j, r, out);
                    },
                    atol,
                    options.gmres_restart,
                    options.max_gmres,
                );
                gmres_total += out.iterations;
                // Damped update.
                let mut lambda = 1.0;
                let mut accepted = false;
                for _ in 0..12 {
                    for i in 0..2 * nc {
                        p_new[i] = p[i] + lambda * delta[i];
                    }
                    d.slip(&p_new, &mut s_new);
                    let fn_new = residual(&d, &p_new, &s_new, &mut f_new, &mut local_new);
                    if fn_new < (1.0 - 1e-4 * lambda) * fnorm
                        || fn_new <= 0.1 * options.tolerance * scale
                    {
                        fnorm = fn_new;
                        accepted = true;
                        break;
                    }
                    lambda *= 0.5;
                }
                if !accepted {
                    // Take the smallest step anyway: the active set may need to move.
                    fnorm = residual(&d, &p_new, &s_new, &mut f_new, &mut local_new);
                }
                std::mem::swap(&mut p, &mut p_new);
                std::mem::swap(&mut s, &mut s_new);
                std::mem::swap(&mut f, &mut f_new);
                std::mem::swap(&mut local, &mut local_new);
                let new_states: Vec<bool> =
                    local.iter().map(|l| matches!(l, Local::Stick)).collect();
                changed = states
                    .iter()
                    .zip(&new_states)
                    .filter(|(a, b)| a != b)
                    .count();
                states = new_states;
                rel = fnorm / scale;
            }
        }
        if !(rel <= options.tolerance && changed == 0) {
            return Err(Error::NotConverged {
                solver: "tangential (semi-smooth Newton)",
                iterations: newton,
                residual: rel,
                tolerance: options.tolerance,
                hint: if changed > 0 {
                    "; the stick/slip set was still changing: raise max_newton"
                } else {
                    "; raise max_newton or max_gmres, or loosen the tolerance"
                },
            });
        }
        // Outputs on the full grid.
        let n = grid.len();
        let mut out = TangentialSolution {
            traction_x_pa: vec![0.0; n],
            traction_y_pa: vec![0.0; n],
            slip_x: vec![0.0; n],
            slip_y: vec![0.0; n],
            state: vec![CellState::Exterior; n],
            forces: Forces::default(),
            dissipation: 0.0,
            residual: rel,
            newton_iterations: newton,
            gmres_iterations: gmres_total + d.products,
        };
        let area = grid.cell_area_m2();
        for (k, &c) in d.cells.iter().enumerate() {
            let (px, py) = (p[2 * k], p[2 * k + 1]);
            let (x, y) = (grid.x_m(c / ny), grid.y_m(c % ny));
            let stick = matches!(local[k], Local::Stick);
            // In stick the slip is zero to the residual; report it as computed.
            let (sx, sy) = (s[2 * k], s[2 * k + 1]);
            out.traction_x_pa[c] = px;
            out.traction_y_pa[c] = py;
            out.slip_x[c] = sx;
            out.slip_y[c] = sy;
            out.state[c] = if stick {
                CellState::Stick
            } else {
                CellState::Slip
            };
            out.forces.fx_n += px * area;
            out.forces.fy_n += py * area;
            if grid.mode() == Mode::HalfSpace {
                out.forces.mz_nm += (x * py - y * px) * area;
            }
            out.dissipation -= (px * sx + py * sy) * area;
        }
        // At zero rigid slip every cell sticks (`local` is all Stick): the linear theory.
        let sens = if sensitivities && rolling {
            Some(self.sensitivities(&mut d, &local, options, &mut out.gmres_iterations)?)
        } else {
            None
        };
        Ok((out, sens))
    }

    /// d(F_x, F_y, M_z)/d(ξx, ξy, φ) at the converged state (`exact_contact.md` §5.3):
    /// J dp = −∂F/∂θ with ∂s/∂θ = ∂w/∂θ = (1, 0), (0, 1), (−y, x).
    fn sensitivities(
        &self,
        d: &mut Discrete,
        local: &[Local],
        options: &TangentialOptions,
        products: &mut usize,
    ) -> Result<[Forces; 3]> {
        let grid = self.grid();
        let ny = grid.ny();
        let nc = d.cells.len();
        let area = grid.cell_area_m2();
        let mut result = [Forces::default(); 3];
        let mut mv = vec![0.0; 2 * nc];
        let mut dp = vec![0.0; 2 * nc];
        // Relative tolerance of the tangent solves: 100 × the Newton tolerance, at most 1e-6
        // (`exact_contact.md` §5.3).
        let rtol = (100.0 * options.tolerance).min(1e-6);
        for (col, res) in result.iter_mut().enumerate() {
            let mut rhs = vec![0.0; 2 * nc];
            for (k, &c) in d.cells.iter().enumerate() {
                let (x, y) = (grid.x_m(c / ny), grid.y_m(c % ny));
                let dw = match col {
                    0 => [1.0, 0.0],
                    1 => [0.0, 1.0],
                    _ => [-y, x],
                };
                let (a, b) = (2 * k, 2 * k + 1);
                match local[k] {
                    Local::Stick => {
                        rhs[a] = -d.rho * dw[0];
                        rhs[b] = -d.rho * dw[1];
                    }
                    Local::Slip { zhat, ratio } => {
                        let along = zhat[0] * dw[0] + zhat[1] * dw[1];
                        rhs[a] = -ratio * d.rho * (dw[0] - along * zhat[0]);
                        rhs[b] = -ratio * d.rho * (dw[1] - along * zhat[1]);
                    }
                }
            }
            let bnorm = rhs.iter().map(|v| v * v).sum::<f64>().sqrt();
            if bnorm == 0.0 {
                continue;
            }
            let dd = std::cell::RefCell::new(&mut *d);
            let out = gmres(
                &rhs,
                &mut dp,
                |v, out| {
                    let mut dm = dd.borrow_mut();
                    dm.apply_m(v, &mut mv);
                    jacobian_apply(&dm, local, v, &mv, out);
                },
                |r, out| {
                    let dm = dd.borrow();
                    precondition(&dm, local, r, out);
                },
                rtol * bnorm,
                options.gmres_restart,
                10 * options.max_gmres,
            );
            *products += out.iterations;
            if out.residual > 10.0 * rtol * bnorm {
                return Err(Error::NotConverged {
                    solver: "tangent (GMRES) solve of the Jacobian",
                    iterations: out.iterations,
                    residual: out.residual / bnorm,
                    tolerance: rtol,
                    hint: "; raise max_gmres",
                });
            }
            for (k, &c) in d.cells.iter().enumerate() {
                let (x, y) = (grid.x_m(c / ny), grid.y_m(c % ny));
                let (px, py) = (dp[2 * k], dp[2 * k + 1]);
                res.fx_n += px * area;
                res.fy_n += py * area;
                if grid.mode() == Mode::HalfSpace {
                    res.mz_nm += (x * py - y * px) * area;
                }
            }
        }
        Ok(result)
    }
}

/// out = J v (`exact_contact.md` (5.3)) given mv = M v.
fn jacobian_apply(d: &Discrete, local: &[Local], v: &[f64], mv: &[f64], out: &mut [f64]) {
    for k in 0..d.cells.len() {
        let (a, b) = (2 * k, 2 * k + 1);
        match local[k] {
            Local::Stick => {
                out[a] = -d.rho * mv[a];
                out[b] = -d.rho * mv[b];
            }
            Local::Slip { zhat, ratio } => {
                let dzx = v[a] + d.rho * mv[a];
                let dzy = v[b] + d.rho * mv[b];
                let along = zhat[0] * dzx + zhat[1] * dzy;
                out[a] = v[a] - ratio * (dzx - along * zhat[0]);
                out[b] = v[b] - ratio * (dzy - along * zhat[1]);
            }
        }
    }
}

/// Upstream reach (cells in x) and lateral half-width (cells in y) of the preconditioner's
/// stencil (`exact_contact.md` §5.2). Wider one-sided stencils were measured to be worse
/// (170 products per reference solve with (1, 0); 198 with (1, 1), 380–446 with reach 2):
/// the far couplings up- and downstream nearly cancel, and keeping only one side breaks that.
const STENCIL_UP: i64 = 1;
const STENCIL_LATERAL: i64 = 0;

/// For each contact cell r, the already-swept contact cells s (upstream columns, and the
/// same column at smaller j) within the stencil, with the blocks M_rs of (4.3):
/// rolling M_rs = (A(1 − k, −l) − A(−k, −l))/Δx, shift M_rs = −A(−k, −l), (k, l) = s − r.
fn build_stencil(
    solver: &Solver,
    cells: &[usize],
    pos: &[usize],
    rolling: bool,
) -> Vec<Vec<(usize, [[f64; 2]; 2])>> {
    let grid = solver.grid();
    let infl = solver.influence();
    let (nx, ny) = (grid.nx() as i64, grid.ny() as i64);
    let lat = if ny == 1 { 0 } else { STENCIL_LATERAL };
    let mut offsets = Vec::new();
    for k in 0..=STENCIL_UP {
        for l in -lat..=lat {
            if k > 0 || l < 0 {
                offsets.push((k, l));
            }
        }
    }
    let inv_dx = 1.0 / grid.dx_m();
    let blocks: Vec<[[f64; 2]; 2]> = offsets
        .iter()
        .map(|&(k, l)| {
            let a1 = infl.tangential_at(-k, -l);
            if rolling {
                let a0 = infl.tangential_at(1 - k, -l);
                let mut m = [[0.0; 2]; 2];
                for r in 0..2 {
                    for c in 0..2 {
                        m[r][c] = (a0[r][c] - a1[r][c]) * inv_dx;
                    }
                }
                m
            } else {
                [[-a1[0][0], -a1[0][1]], [-a1[1][0], -a1[1][1]]]
            }
        })
        .collect();
    cells
        .iter()
        .map(|&c| {
            let (i, j) = ((c / ny as usize) as i64, (c % ny as usize) as i64);
            offsets
                .iter()
                .zip(&blocks)
                .filter_map(|(&(k, l), blk)| {
                    let (si, sj) = (i + k, j + l);
                    if si < 0 || si >= nx || sj < 0 || sj >= ny {
                        return None;
                    }
                    let sc = (si * ny + sj) as usize;
                    (pos[sc] != usize::MAX).then_some((pos[sc], *blk))
                })
                .collect()
        })
        .collect()
}

/// Marching preconditioner (`exact_contact.md` §5.2): solves J_loc y = r with J_loc the
/// Jacobian of the self- and upstream-neighbour coefficients, leading edge first.
fn precondition(d: &Discrete, local: &[Local], r: &[f64], y: &mut [f64]) {
    let (mdx, mdy) = (d.m_self[0], d.m_self[1]);
    for k in 0..d.cells.len() {
        let (a, b) = (2 * k, 2 * k + 1);
        // u = Σ M_rs y_s over the already-swept stencil cells.
        let (mut ux, mut uy) = (0.0, 0.0);
        for (sidx, m) in &d.stencil[k] {
            let (yx, yy) = (y[2 * sidx], y[2 * sidx + 1]);
            ux += m[0][0] * yx + m[0][1] * yy;
            uy += m[1][0] * yx + m[1][1] * yy;
        }
        match local[k] {
            Local::Stick => {
                // −ρ (D y + u) = r.
                y[a] = (-r[a] / d.rho - ux) / mdx;
                y[b] = (-r[b] / d.rho - uy) / mdy;
            }
            Local::Slip { zhat, ratio } => {
                // [I − q P (I + ρD)] y = r + q P ρ u.
                let proj = [
                    [1.0 - zhat[0] * zhat[0], -zhat[0] * zhat[1]],
                    [-zhat[0] * zhat[1], 1.0 - zhat[1] * zhat[1]],
                ];
                let dg = [1.0 + d.rho * mdx, 1.0 + d.rho * mdy];
                let m11 = 1.0 - ratio * proj[0][0] * dg[0];
                let m12 = -ratio * proj[0][1] * dg[1];
                let m21 = -ratio * proj[1][0] * dg[0];
                let m22 = 1.0 - ratio * proj[1][1] * dg[1];
                let (ux, uy) = (d.rho * ux, d.rho * uy);
                let rx = r[a] + ratio * (proj[0][0] * ux + proj[0][1] * uy);
                let ry = r[b] + ratio * (proj[1][0] * ux + proj[1][1] * uy);
                let det = m11 * m22 - m12 * m21;
                y[a] = (m22 * rx - m12 * ry) / det;
                y[b] = (m11 * ry - m21 * rx) / det;
            }
        }
    }
}
