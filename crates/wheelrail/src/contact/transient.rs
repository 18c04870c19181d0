//! Transient creep: brush-model factors R_A(κ), R_B(κ) and the first-order lag (`docs/model/contact.md` §3.5).
