//! Carlson symmetric elliptic integrals R_F and R_D (Carlson 1995, Numer. Algorithms 10).
