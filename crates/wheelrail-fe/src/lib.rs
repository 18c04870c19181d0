//! Section finite elements for wheelrail: the BS113A rail as a waveguide (WFE/SAFE) and the
//! wheel as an axisymmetric body with circumferential harmonics.
//!
//! The model, with its equations, assumptions and sources, is `docs/model/section_fe.md`; every
//! formula here cites its section. Frames and signs: `docs/model/conventions.md` (the mapping of
//! the FE axes onto them: section_fe.md §1). SI units throughout.
//!
//! - [`mesh`]: parametric blocks meshed into 9-node quadrilaterals;
//! - [`section`]: section properties from a mesh (area, second moments, St-Venant J, shear centre);
//! - [`rail`]: the BS113A profile, WFE matrices, foundation, dispersion, railhead receptances;
//! - [`wheel`]: the 920 mm wheel profile, axisymmetric modes n = 0…N, modal constants, receptance.
//! - [`keyed`]: fingerprint-keyed plain data for the deck (rail receptance table, wheel modal data).
//! - [`figures`]: plain data for the figures (dispersion, section and wheel mode shapes, receptance).
//!
//! This crate does not depend on the `wheelrail` core crate.
#![deny(missing_docs)]

pub mod element;
pub mod error;
pub mod figures;
pub mod keyed;
pub mod linalg;
pub mod mesh;
pub mod rail;
pub mod section;
pub mod wheel;

pub use error::{FeError, Result};
pub use mesh::{Block, Mesh};
