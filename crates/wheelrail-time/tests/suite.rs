//! The integration tests of `wheelrail-time` in one test binary: each `tests/<name>.rs` is a
//! module here (run one file's tests with `cargo test -p wheelrail-time --test suite <name>::`).
//! One binary links once instead of once per file, and the rail fits of [`common`] are made
//! once per run instead of once per file. A test file that is not declared here (or as its own
//! `[[test]]` in Cargo.toml) is not compiled: `wheelrail`'s `tests/architecture.rs` checks that
//! none is left out.

mod common;
mod fastsim_speed;
mod moving_closed_form;
mod moving_drag;
mod moving_green;
mod pass_checks;
mod rail_fit;
mod rollslip;
mod small_amplitude;
mod wear;
