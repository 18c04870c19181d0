//! Low-spin law: Kalker linear + Shen–Hedrick–Elkins saturation, secant/tangent linearisation (`docs/model/contact.md` §§3.3–3.4).
