//! One build of the coach wheel's modes n = 0…10 with the default options (section_fe.md §5,
//! §8), by the eigensolver named in the first argument (`subspace`, the default, or `dense`):
//! a fixed workload for `valgrind --tool=callgrind` instruction counts, which, unlike wall
//! time, do not depend on the load of the machine. Run with `RAYON_NUM_THREADS=1`.
use wheelrail_fe::rail::Material;
use wheelrail_fe::wheel::{WheelEigensolver, WheelFe, WheelOptions, WheelProfile};

fn main() -> Result<(), wheelrail_fe::FeError> {
    let eigensolver = match std::env::args().nth(1).as_deref() {
        Some("dense") => WheelEigensolver::Dense,
        _ => WheelEigensolver::Subspace,
    };
    let w = WheelFe::new(
        WheelProfile::coach_920(),
        Material::rail_steel(),
        WheelOptions {
            eigensolver,
            ..WheelOptions::default()
        },
    )?;
    println!("{eigensolver:?}: {} modes", w.modes().len());
    Ok(())
}
