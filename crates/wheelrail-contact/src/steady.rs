//! A steady rolling state (normal + tangential) and its Jacobian
//! ∂(F_x, F_y, M_z)/∂(ξx, ξy, φ, P) (`exact_contact.md` §5.3).

use crate::error::{Error, Result};
use crate::grid::Mode;
use crate::normal::{Gap, NormalLoad, NormalOptions, NormalSolution};
use crate::solver::Solver;
use crate::tangential::{Creepage, Forces, Tangential, TangentialOptions, TangentialSolution};

/// Inputs of a steady rolling problem (SI): gap, load, creepages, friction.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyProblem {
    /// Undeformed gap.
    pub gap: Gap,
    /// Normal load P (N; N/m for a line contact).
    pub load_n: f64,
    /// Creepages ξx, ξy and spin φ.
    pub creepage: Creepage,
    /// Friction coefficient μ (> 0, `f64::INFINITY` for the linear theory).
    pub friction: f64,
}

/// A solved steady state.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// The problem solved.
    pub problem: SteadyProblem,
    /// Normal solution.
    pub normal: NormalSolution,
    /// Tangential solution (forces, fields, residual).
    pub tangential: TangentialSolution,
}

/// Jacobian of the steady forces at a steady state (`exact_contact.md` §5.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobian {
    /// Forces at the state.
    pub forces: Forces,
    /// Rows F_x (N), F_y (N), M_z (N m); columns ξx (–), ξy (–), φ (1/m), P (N):
    /// `matrix[r][c] = ∂row/∂column` at fixed μ, gap curvatures and material (units N, N,
    /// N m per unit of the column). The load column is the derivative along the family of
    /// Hertz-scaled discrete problems (grid scaled with the patch, `exact_contact.md` §5.3);
    /// for a line contact (forces per metre) the load is per metre too.
    pub matrix: [[f64; 4]; 3],
    /// Nonlinear (Newton) solves used: 1 (the state itself, or its warm-started re-solve
    /// that rebuilds the Newton Jacobian).
    pub nonlinear_solves: usize,
    /// Linear (GMRES) tangent solves used: 3, one per creepage column.
    pub linear_solves: usize,
    /// Relative residual r_t of the nonlinear solve (`exact_contact.md` §5.2).
    pub residual: f64,
}

/// The load column from the Hertz-scaling identities (`exact_contact.md` §5.3, (5.5)):
/// half-space ∂F/∂P = [3F − ξx ∂F/∂ξx − ξy ∂F/∂ξy]/(3P) (F = F_x, F_y) and
/// ∂M_z/∂P = [4M_z − ξx ∂M_z/∂ξx − ξy ∂M_z/∂ξy]/(3P); line contact
/// ∂F/∂P = [2F − ξx ∂F/∂ξx − ξy ∂F/∂ξy]/(2P).
fn load_column(mode: Mode, forces: &Forces, creep: &Creepage, load_n: f64, m: &mut [[f64; 4]; 3]) {
    let (size, moment, den) = match mode {
        Mode::HalfSpace => (3.0, 4.0, 3.0 * load_n),
        Mode::LineContact => (2.0, 0.0, 2.0 * load_n),
    };
    let f = [forces.fx_n, forces.fy_n, forces.mz_nm];
    for r in 0..3 {
        let k = if r == 2 { moment } else { size };
        m[r][3] = (k * f[r] - creep.xi_x * m[r][0] - creep.xi_y * m[r][1]) / den;
    }
}

impl Solver {
    /// Solves the normal and then the steady rolling problem (`exact_contact.md` §2, §3).
    pub fn steady_rolling(
        &self,
        problem: &SteadyProblem,
        normal_options: &NormalOptions,
        options: &TangentialOptions,
    ) -> Result<SteadyState> {
        let normal = self.normal(
            &problem.gap,
            NormalLoad::Load(problem.load_n),
            normal_options,
        )?;
        let tangential = self.tangential(
            &normal,
            Tangential::Rolling(problem.creepage),
            problem.friction,
            options,
            None,
        )?;
        Ok(SteadyState {
            problem: problem.clone(),
            normal,
            tangential,
        })
    }

    /// The steady state and its Jacobian in one pass (`exact_contact.md` §5.3): the normal
    /// solve, one Newton solve of the tangential problem and three linear tangent solves
    /// with its converged Newton Jacobian — 1 nonlinear + 3 linear solves in all.
    ///
    /// The load column needs a Hertzian gap ([`Gap::Quadratic`]): it comes from the exact
    /// Hertz-scaling identities of `exact_contact.md` (5.5), no further solve. For a
    /// sampled gap the identities do not hold and [`Error::InvalidParameter`] is returned
    /// (use [`Solver::creepage_jacobian`] for the creepage columns).
    pub fn steady_with_jacobian(
        &self,
        problem: &SteadyProblem,
        normal_options: &NormalOptions,
        options: &TangentialOptions,
    ) -> Result<(SteadyState, Jacobian)> {
        check_hertzian(&problem.gap)?;
        let normal = self.normal(
            &problem.gap,
            NormalLoad::Load(problem.load_n),
            normal_options,
        )?;
        let (tangential, sens) = self.tangential_impl(
            &normal,
            Tangential::Rolling(problem.creepage),
            problem.friction,
            options,
            None,
            true,
        )?;
        let jac = self.assemble(problem, &tangential, sens);
        Ok((
            SteadyState {
                problem: problem.clone(),
                normal,
                tangential,
            },
            jac,
        ))
    }

    /// The Jacobian ∂(F_x, F_y, M_z)/∂(ξx, ξy, φ, P) at a solved `state`
    /// (`exact_contact.md` §5.3): the base state is re-solved warm-started (one or two Newton
    /// steps) to rebuild its Newton Jacobian; the creepage columns then follow exactly from
    /// three linear solves (implicit function theorem), and the load column from the
    /// Hertz-scaling identities (5.5). Needs a [`Gap::Quadratic`] gap, else
    /// [`Error::NeedsHertzGap`].
    pub fn jacobian(&self, state: &SteadyState, options: &TangentialOptions) -> Result<Jacobian> {
        check_hertzian(&state.problem.gap)?;
        let (base, sens) = self.warm_sensitivities(state, options)?;
        Ok(self.assemble(&state.problem, &base, Some(sens)))
    }

    /// The creepage columns ∂(F_x, F_y, M_z)/∂(ξx, ξy, φ) at `state`, rows F_x, F_y, M_z,
    /// for any gap (`exact_contact.md` §5.3; one warm Newton and three linear solves).
    pub fn creepage_jacobian(
        &self,
        state: &SteadyState,
        options: &TangentialOptions,
    ) -> Result<[[f64; 3]; 3]> {
        let (_, sens) = self.warm_sensitivities(state, options)?;
        let mut m = [[0.0; 3]; 3];
        for (c, s) in sens.iter().enumerate() {
            m[0][c] = s.fx_n;
            m[1][c] = s.fy_n;
            m[2][c] = s.mz_nm;
        }
        Ok(m)
    }

    fn warm_sensitivities(
        &self,
        state: &SteadyState,
        options: &TangentialOptions,
    ) -> Result<(TangentialSolution, [Forces; 3])> {
        let pr = &state.problem;
        let warm = (
            state.tangential.traction_x_pa.as_slice(),
            state.tangential.traction_y_pa.as_slice(),
        );
        let (base, sens) = self.tangential_impl(
            &state.normal,
            Tangential::Rolling(pr.creepage),
            pr.friction,
            options,
            Some(warm),
            true,
        )?;
        Ok((base, sens.unwrap_or_default()))
    }

    fn assemble(
        &self,
        problem: &SteadyProblem,
        base: &TangentialSolution,
        sens: Option<[Forces; 3]>,
    ) -> Jacobian {
        let sens = sens.unwrap_or_default();
        let mut m = [[0.0; 4]; 3];
        for (c, s) in sens.iter().enumerate() {
            m[0][c] = s.fx_n;
            m[1][c] = s.fy_n;
            m[2][c] = s.mz_nm;
        }
        load_column(
            self.grid().mode(),
            &base.forces,
            &problem.creepage,
            problem.load_n,
            &mut m,
        );
        Jacobian {
            forces: base.forces,
            matrix: m,
            nonlinear_solves: 1,
            linear_solves: 3,
            residual: base.residual,
        }
    }
}

/// The load column's identities hold for a Hertzian (quadratic) gap only (`exact_contact.md`
/// §5.3).
fn check_hertzian(gap: &Gap) -> Result<()> {
    match gap {
        Gap::Quadratic { .. } => Ok(()),
        Gap::Sampled(_) => Err(Error::NeedsHertzGap {
            what: "the load column ∂/∂P of the Jacobian",
            why: "its Hertz-scaling identities hold for a quadratic gap only; use \
                  creepage_jacobian for the creepage columns of a sampled gap",
        }),
    }
}
