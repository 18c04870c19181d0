//! The integration tests of `wheelrail-io` in one test binary: each `tests/<name>.rs` is a
//! module here (run one file's tests with `cargo test -p wheelrail-io --test suite <name>::`).
//! One binary links once instead of once per file. A test file that is not declared here (or
//! as its own `[[test]]` in Cargo.toml) is not compiled: `wheelrail`'s `tests/architecture.rs`
//! checks that none is left out.

mod deck_issue11;
mod fastsim_deck;
mod fe_deck;
mod fit_cache;
mod sweep;
mod sweep_freq_list;
mod sweep_manifest;
mod util;
