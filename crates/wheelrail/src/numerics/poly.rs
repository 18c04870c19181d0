//! Complex polynomial arithmetic and roots.
