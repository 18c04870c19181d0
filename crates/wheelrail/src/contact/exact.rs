//! The exact single-point law (`exact_law.md` §§1–2): the steady forces of Kalker's exact
//! three-dimensional rolling theory on the Hertz patch, by the boundary-element solver of
//! `wheelrail-contact` (`exact_contact.md`), with the deck's physical spin, and their exact
//! Jacobian, including the load column ∂/∂P, as the linearised law.
//!
//! - Patch: the core's Hertz ellipse at P0 (with κ_H), obtained by the solver's own normal
//!   solve on the gap (A x² + B y²)/κ_H with the true material (Hertz depends on A E*, B E*
//!   and P only, so the two are the same ellipse; `exact_law.md` §1).
//! - Tangential problem with the true G, ν, μ and (ξx0, ξy0, ξs = sin γ/R1).
//! - Steady forces (Q_x0, Q_y0, M_z0) about the patch centre; W0 from
//!   [`crate::wear::power::mean_power_w`] (`conventions.md` §3).
//! - Linearisation S_ij(ω) = T_ij(κ) J_ij, J = ∂(Q_x, Q_y, M_z)/∂(ξx, ξy, ξs) of the discrete
//!   problem (implicit function theorem), T the transient factors of the deck
//!   ([`crate::contact::transient::factor_matrix`]: today's brush factors by default, or
//!   Kalker's non-steady theory); load term p = ∂(Q_x, Q_y, M_z)/∂P, quasi-static, from the
//!   Hertz-scaling identities (`exact_contact.md` (5.5)).

use std::sync::Arc;

use wheelrail_contact as wc;

/// The solver's types that the exact law exposes (grid, fields, cell states).
pub use wheelrail_contact::{CellState, Grid, SteadyState};

use crate::contact::low_spin::Creepages;
use crate::contact::transient::{factor_matrix, reduced_frequency};
use crate::contact::{LinearisedLaw, SteadyForces};
use crate::error::{compact, Error, Result};
use crate::error::{require_finite as finite, require_positive as positive};
use crate::geometry::hertz::Hertz;
use crate::geometry::SteadyGeometry;
use crate::params::{Model, Transient};
use num_complex::Complex64;

/// Margin of the solver's grid around the Hertz patch, as a fraction of each semi-axis
/// (rounded up to whole cells, at least one; `exact_contact.md` §4.1).
pub const GRID_MARGIN: f64 = 0.1;

/// The grid and the solved steady state (fields: pressure, traction, slip, stick/slip).
#[derive(Debug, Clone)]
pub struct ExactSolution {
    /// The solver's grid.
    pub grid: wc::Grid,
    /// The normal and tangential solutions.
    pub state: wc::SteadyState,
}

/// Solver diagnostics of the steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactDiagnostics {
    /// Cells across each axis of the Hertz patch.
    pub cells_per_axis: usize,
    /// Relative residual of the tangential (Newton) solve (`exact_contact.md` §5.2).
    pub residual: f64,
    /// Complementarity residual of the normal solve (`exact_contact.md` (5.1)).
    pub normal_residual: f64,
    /// Newton steps of the tangential solve.
    pub newton_iterations: usize,
    /// Operator (FFT) products of the tangential solve and its three tangent solves.
    pub operator_products: usize,
    /// Cells in contact, in stick and in slip.
    pub contact_cells: usize,
    /// Cells in stick.
    pub stick_cells: usize,
    /// Cells in slip.
    pub slip_cells: usize,
    /// The grid-integral dissipation V ∬ −p·s dA (W), a convergence diagnostic only: it
    /// tends to W0 from below as the grid is refined (`exact_contact.md` §3.4).
    pub grid_dissipation_w: f64,
}

/// The exact law at one contact, linearised about its steady point.
#[derive(Debug, Clone)]
pub struct ExactLaw {
    /// Hertz contact (with κ_H) at the steady load P0.
    pub hertz: Hertz,
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Poisson's ratio ν (–).
    pub poisson_ratio: f64,
    /// Coefficient of friction μ (–).
    pub friction: f64,
    /// Rolling speed V (m/s).
    pub speed_m_s: f64,
    /// Steady creepages (ξx0, ξy0, physical spin ξs).
    pub creepages: Creepages,
    /// Steady forces (Q_x0, Q_y0, M_z0 on the wheel, about the patch centre) and W0.
    pub steady: SteadyForces,
    /// ∂(Q_x, Q_y, M_z)/∂(ξx, ξy, ξs, P): rows N, N, N m; columns per unit ξx (–), ξy (–),
    /// ξs (1/m), P (N) (`exact_contact.md` §5.3).
    pub jacobian: [[f64; 4]; 3],
    /// Solver diagnostics.
    pub diagnostics: ExactDiagnostics,
    solution: Arc<ExactSolution>,
}

impl ExactLaw {
    /// The exact law of a model at its steady geometry (`exact_law.md` §1), on
    /// `model.contact.exact.cells_per_axis` cells across each axis of the Hertz patch.
    ///
    /// # Errors
    /// [`Error::Contact`] naming the case (K, a/b, grid) when the solver fails (grid too
    /// coarse or too elongated for a/b, ill-posed creepages, non-convergence with its
    /// residual); [`Error::InvalidParameter`] for a bad speed, friction or creepage.
    pub fn single_point(model: &Model, geometry: &SteadyGeometry) -> Result<Self> {
        let op = &model.operating;
        let (geo, hertz) = (&geometry.conformal, geometry.hertz);
        let mu = positive("friction", op.friction)?;
        let v = positive("speed", op.speed_m_s)?;
        let creepages = Creepages {
            longitudinal: finite("creepage_longitudinal", op.creepage_longitudinal)?,
            lateral: finite("creepage_lateral", op.creepage_lateral)?,
            spin_per_m: finite("spin creepage", geo.spin_per_m)?,
        };
        let n = model.contact.exact.cells_per_axis;
        let context = format!(
            "exact law at K = {}, a/b = {:.4} on {n} × {n} cells across the patch",
            compact(geo.conformity),
            hertz.g
        );
        let err = |e: wc::Error| Error::contact(context.clone(), e);
        let nu = model.material.poisson_ratio;
        let material =
            wc::Material::from_young(model.material.youngs_modulus_pa, nu).map_err(err)?;
        let grid = wc::Grid::covering(hertz.a_m, hertz.b_m, n, n, GRID_MARGIN).map_err(err)?;
        let solver = wc::Solver::new(grid.clone(), material);
        // (A, B)/κ_H with the true E* gives the core's Hertz ellipse (exact_law.md §1)
        let kh = op.hertz_compliance_factor;
        let problem = wc::SteadyProblem {
            gap: wc::Gap::Quadratic {
                coeff_x_per_m: geo.curvature_a_per_m / kh,
                coeff_y_per_m: geo.curvature_b_per_m / kh,
            },
            load_n: op.load_n,
            creepage: wc::Creepage {
                xi_x: creepages.longitudinal,
                xi_y: creepages.lateral,
                spin_per_m: creepages.spin_per_m,
            },
            friction: mu,
        };
        let options = wc::TangentialOptions {
            tolerance: positive("contact.exact.tolerance", model.contact.exact.tolerance)?,
            ..wc::TangentialOptions::default()
        };
        let (state, jac) = solver
            .steady_with_jacobian(&problem, &wc::NormalOptions::default(), &options)
            .map_err(err)?;
        let f = jac.forces;
        let steady = SteadyForces::new(
            v,
            [f.fx_n, f.fy_n, f.mz_nm],
            [
                creepages.longitudinal,
                creepages.lateral,
                creepages.spin_per_m,
            ],
        );
        let t = &state.tangential;
        let diagnostics = ExactDiagnostics {
            cells_per_axis: n,
            residual: jac.residual,
            normal_residual: state.normal.residual,
            newton_iterations: t.newton_iterations,
            operator_products: t.gmres_iterations,
            contact_cells: state.normal.contact_cells,
            stick_cells: t.stick_cells(),
            slip_cells: t.slip_cells(),
            grid_dissipation_w: v * t.dissipation,
        };
        Ok(ExactLaw {
            hertz,
            shear_modulus_pa: model.material.shear_modulus_pa(),
            poisson_ratio: nu,
            friction: mu,
            speed_m_s: v,
            creepages,
            steady,
            jacobian: jac.matrix,
            diagnostics,
            solution: Arc::new(ExactSolution { grid, state }),
        })
    }

    /// The grid and the solved fields.
    pub fn solution(&self) -> &ExactSolution {
        &self.solution
    }

    /// The linearised law at `freq_hz` (Hz): S_ij = T_ij(κ) ∂Q_i/∂ξ_j with the transient
    /// factors T of `transient` at κ = 2πf a/V, and the quasi-static load term ∂Q/∂P
    /// (`exact_law.md` §2).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a negative or non-finite frequency;
    /// [`Error::Contact`] if Kalker's factors cannot be built.
    pub fn linearise(&self, freq_hz: f64, transient: &Transient) -> Result<LinearisedLaw> {
        let kappa = reduced_frequency(freq_hz, self.hertz.a_m, self.speed_m_s)?;
        let t = factor_matrix(transient, kappa, self.hertz.g, self.poisson_ratio)?;
        let mut law = LinearisedLaw::zero();
        for r in 0..3 {
            for c in 0..3 {
                law.s_matrix[r][c] = t[r][c] * self.jacobian[r][c];
            }
            law.load_term[r] = Complex64::new(self.jacobian[r][3], 0.0);
        }
        Ok(law)
    }
}
