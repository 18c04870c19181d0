//! Frictional power W′ and its six terms, Frederick–Valdivia verdict, two-point wear modes
//! (`docs/model/coupling.md`).
