//! Kalker's linear creep coefficients C11, C22, C23, C33 (`docs/model/contact.md` §3.2).
