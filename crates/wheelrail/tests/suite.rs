//! The integration tests of `wheelrail` in one test binary: each `tests/<name>.rs` is a module
//! here (run one file's tests with `cargo test -p wheelrail --test suite <name>::`). One binary
//! links once instead of once per file, which is most of the test build's time in CI.
//! A test file that is not declared here (or as its own `[[test]]` in Cargo.toml) is not
//! compiled: `wheelrail`'s `tests/architecture.rs` checks that none is left out.

mod architecture;
mod bay_average;
mod contact_full_slip;
mod contact_full_slip_independent;
mod contact_geometry;
mod contact_kalker;
mod contact_low_spin;
mod coupling;
mod coupling_condensed;
mod exact_law;
mod growth_kernel;
mod stability;
mod track_damping;
mod track_discrete;
mod track_discrete_causal;
mod track_discrete_floquet_floor;
mod track_lateral;
mod track_moving_load;
mod track_sweep;
mod track_vertical;
mod wheel;
mod wheel_loop;
