//! What several test files of the suite share: the undamped steel, the thin ring of
//! section_fe.md §5.4 and the coach wheel of §5 with chosen options (one definition each).

use wheelrail_fe::rail::Material;
use wheelrail_fe::wheel::{WheelFe, WheelOptions, WheelProfile};
use wheelrail_fe::{Block, Mesh};

/// Rail steel (E = 207 GPa, ν = 0.3, ρ = 7850 kg/m³) without loss: the closed forms are undamped.
pub fn steel() -> Material {
    Material {
        loss_factor: 0.0,
        ..Material::rail_steel()
    }
}

/// The thin ring's section (section_fe.md §5.4): mean radius R, radial depth t, axial width b (m).
pub const THIN_RING_M: (f64, f64, f64) = (0.5, 0.01, 0.03);

/// The thin ring's mesh: 2 × 4 elements over t × b, free.
pub fn thin_ring_mesh() -> Mesh {
    let (rr, t, b) = THIN_RING_M;
    Mesh::from_blocks(&[Block::straight(
        [
            [rr - t / 2.0, 0.0],
            [rr + t / 2.0, 0.0],
            [rr + t / 2.0, b],
            [rr - t / 2.0, b],
        ],
        2,
        4,
        0,
    )])
    .expect("the thin ring's mesh")
}

/// The 920 mm coach wheel of [`WheelProfile::coach_920`] in [`steel`] with `options`.
pub fn coach_wheel(options: WheelOptions) -> WheelFe {
    WheelFe::new(WheelProfile::coach_920(), steel(), options).expect("the coach wheel")
}
