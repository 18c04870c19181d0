//! Conformal contact geometry: conformity factor, wheel transverse radius, contact
//! angle, spin creepage, rolling-radius term; Hertz contact (`docs/model/contact.md` §2).

pub mod hertz;
