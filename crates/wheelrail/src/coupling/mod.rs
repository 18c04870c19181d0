//! The closed loop rail ↔ contact, A(ω)x = b(ω) (`docs/model/coupling.md`).
