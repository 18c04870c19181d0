//! High-spin law: full slip with spin over the Hertz ellipse, exact tangent (`docs/model/contact.md` §4).
