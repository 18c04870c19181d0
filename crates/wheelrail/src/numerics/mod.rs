//! Numerical building blocks: Carlson symmetric elliptic integrals, polynomial roots,
//! Gauss quadrature, small dense complex linear algebra.

pub mod carlson;
pub mod gauss;
pub mod linalg;
pub mod poly;
