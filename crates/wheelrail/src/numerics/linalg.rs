//! Small dense complex linear algebra (LU with partial pivoting).
