//! The closed loop rail ↔ contact, A(ω)x = b(ω) (`docs/model/coupling.md`).
pub mod case;
pub mod single_point;
pub mod two_point;
