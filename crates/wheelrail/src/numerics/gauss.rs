//! Gauss–Legendre nodes and weights.
