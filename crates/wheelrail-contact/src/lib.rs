//! Kalker's exact three-dimensional theory of steady rolling contact for elastically
//! identical (quasi-identical) half-spaces, by boundary elements with FFT products.
//!
//! The model, its sources and every sign convention: `docs/model/exact_contact.md`
//! (frames and signs tied to `docs/model/conventions.md`: x along travel, creepage =
//! (wheel − rail)/V, forces on the wheel).
//!
//! - [`Solver::normal`]: the normal problem (Hertz or any gap, load or approach
//!   prescribed; Polonsky–Keer CG), `exact_contact.md` §2, §5.1.
//! - [`Solver::tangential`]: steady rolling with ξx, ξy, φ or a static shift, Coulomb
//!   friction, stick/slip areas (semi-smooth Newton + GMRES), §3, §5.2.
//! - [`Solver::steady_rolling`], [`Solver::steady_with_jacobian`], [`Solver::jacobian`]: a
//!   steady state and its Jacobian ∂(F_x, F_y, M_z)/∂(ξx, ξy, φ, P) (creepage columns by
//!   the implicit function theorem, load column by the Hertz-scaling identities), §5.3.
//! - The frictional power is W = −V(F·ξ + M_z φ) (`conventions.md` §3), computed by the
//!   core from [`Forces`]; the grid integral [`TangentialSolution::dissipation`] is only a
//!   convergence diagnostic (§3.4).
//! - [`kalker_coefficients`], [`kalker_averaged`], [`kalker_extrapolated`]: Kalker's
//!   linear-theory coefficients C11, C22, C23, C33 for any a/b, §6.
//! - [`Solver::harmonic_linear`], [`kalker_harmonic`], [`kalker_harmonic_extrapolated`]:
//!   Kalker's non-steady linear theory for harmonic creepage, frequency-dependent
//!   coefficients C(κ), §10.
//!
//! The crate does not depend on the `wheelrail` core; everything is plain SI numbers.
//!
//! ```
//! use wheelrail_contact::*;
//! # fn main() -> Result<()> {
//! let material = Material::from_young(207e9, 0.3)?;
//! // Reference patch of `wheelrail contact --json`: a = 2.87 mm, b = 23.08 mm at 50 kN.
//! let grid = Grid::covering(2.870e-3, 23.08e-3, 20, 20, 0.1)?;
//! let solver = Solver::new(grid, material);
//! let gap = Gap::Quadratic { coeff_x_per_m: 1.08696, coeff_y_per_m: 0.0426257 };
//! let normal = solver.normal(&gap, NormalLoad::Load(50e3), &NormalOptions::default())?;
//! let creep = Creepage { xi_x: 1.45e-3, xi_y: -1.45e-3, spin_per_m: 0.1542 };
//! let t = solver.tangential(&normal, Tangential::Rolling(creep), 0.4,
//!                           &TangentialOptions::default(), None)?;
//! assert!(t.forces.fx_n < 0.0 && t.residual <= 1e-8);
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod error;
mod fft;
mod gmres;
mod grid;
pub mod influence;
mod kalker;
mod material;
mod nonsteady;
mod normal;
mod solver;
mod steady;
mod tangential;

pub use error::{Error, Result};
pub use grid::{Grid, Mode, MAX_CELL_ASPECT, MIN_CELLS_ACROSS_CONTACT, MIN_CELLS_PER_SEMI_AXIS};
pub use kalker::{
    kalker_averaged, kalker_coefficients, kalker_coefficients_offset, kalker_extrapolated,
    richardson, KalkerCoefficients,
};
pub use material::Material;
pub use nonsteady::{
    kalker_harmonic, kalker_harmonic_extrapolated, kalker_harmonic_many, HarmonicCreepage,
    HarmonicKalker, HarmonicSolution, MAX_PHASE_PER_CELL, OFFSETS,
};
pub use normal::{Gap, NormalLoad, NormalOptions, NormalSolution};
pub use solver::Solver;
pub use steady::{Jacobian, SteadyProblem, SteadyState};
pub use tangential::{
    CellState, Creepage, Forces, Tangential, TangentialOptions, TangentialSolution,
};
