//! The integration tests of `wheelrail-cli` in one test binary: each `tests/<name>.rs` is a module
//! here (run one file's tests with `cargo test -p wheelrail-cli --test suite <name>::`). One binary
//! links once instead of once per file, which is most of the test build's time in CI.
//! A test file that is not declared here (or as its own `[[test]]` in Cargo.toml) is not
//! compiled: `wheelrail`'s `tests/architecture.rs` checks that none is left out.

mod common;

mod args_cli;
mod bounds_cli;
mod commands_cli;
mod contact_cli;
mod corrugate_cli;
mod deck_errors;
mod exact_cli;
mod fastsim_keys_cli;
mod fe_cli;
mod files_cli;
mod issue11_cli;
mod reference_unchanged;
mod reproduce_cli;
mod simulate_cli;
mod simulate_discrete_cli;
mod stdout_cli;
mod sweep_cli;
mod sweep_edges_cli;
mod sweep_freq_list_cli;
