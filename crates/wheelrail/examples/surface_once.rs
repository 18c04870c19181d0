//! One Fig. 7 surface (81 K × 1000 f, high spin), as the `surface` bench computes it, run
//! once on one thread: the workload for instruction counts
//! (`valgrind --tool=callgrind target/release/examples/surface_once`; coupling.md §7).

use wheelrail::case::ContactModel;
use wheelrail::params::{FrequencyGrid, Spacing};
use wheelrail::study::growth_map;
use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail::{Model, Result};

type AnyResult<T> = std::result::Result<T, Box<dyn std::error::Error>>;

fn main() -> AnyResult<()> {
    let model = Model::reference();
    let freqs = FrequencyGrid {
        start_hz: 20.0,
        stop_hz: 2500.0,
        points: 1000,
        spacing: Spacing::Log,
    }
    .frequencies_hz();
    let ks: Vec<f64> = (0..81).map(|i| 20.0 + i as f64).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let sum = pool.install(|| -> Result<f64> {
        let track = Track::new(&model)?;
        let rail: Vec<RailReceptance> = track.sweep(&freqs)?;
        let z = growth_map(&model, ContactModel::HighSpin, &ks, &rail)?;
        Ok(z.iter().flatten().sum())
    })?;
    println!("sum of Re W' over the surface: {sum:.17e} W");
    Ok(())
}
