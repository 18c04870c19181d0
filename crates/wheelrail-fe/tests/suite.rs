//! The integration tests of `wheelrail-fe` in one test binary: each `tests/<name>.rs` is a module
//! here (run one file's tests with `cargo test -p wheelrail-fe --test suite <name>::`). One binary
//! links once instead of once per file, which is most of the test build's time in CI.
//! A test file that is not declared here (or as its own `[[test]]` in Cargo.toml) is not
//! compiled: `wheelrail`'s `tests/architecture.rs` checks that none is left out.

mod common;
mod local;
mod mesh_and_errors;
mod rail;
mod section;
mod wheel;
mod wheel_subspace;
