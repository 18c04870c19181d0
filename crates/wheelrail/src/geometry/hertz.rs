//! Hertz elliptical contact with compliance factor κ_H (`docs/model/contact.md` §2.6).
