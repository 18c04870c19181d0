//! Rail receptances on a continuous double-layer support (`docs/model/track.md`).

pub mod lateral_torsional;
pub mod receptance;
pub mod vertical;
