//! # wheelrail-time — the wheel–rail model in the time domain
//!
//! A nonlinear time-domain simulation of a wheel rolling over a rough rail with closely
//! conformal contact, the roll–slip question and corrugation growth over many passes
//! (issue 13), built on the frequency-domain core `wheelrail`. The model, with its sources,
//! is `docs/model/time_domain.md`; every equation in the code cites its section there.
//!
//! | module | content | doc |
//! |---|---|---|
//! | [`vfit`] | vector fitting with common poles | §2.2 |
//! | [`rail`] | fitted rail receptance, passivity, exact FOH step | §2 |
//! | [`fft`] | the forward DFT behind one non-generic function (spectra, wear) | §5.1, §8 |
//! | [`roughness`], [`roughness_file`] | ripple, profile, spectrum; the `[roughness]` files | §5 |
//! | [`moving`] | the discrete track: moving modal Green's function | moving_green.md |
#![deny(missing_docs)]

pub mod error;
pub mod fft;
mod lstsq;
pub mod rail;
pub mod vfit;

pub use error::{Error, Result};
pub mod creep;
pub mod geometry;
pub mod moving;
pub mod pass;
pub mod rollslip;
pub mod roughness;
pub mod roughness_file;
pub mod wear;
