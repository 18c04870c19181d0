//! Plain data for the figures of issue 14 §5 (the lead plots them): the rail's dispersion
//! curves (to overlay the HWF's, which live in the core crate), the section's in-plane mode
//! shapes at cut-on near the web-bending frequency, the wheel's mode shapes n = 0…4, and the
//! wheel receptance. Numbers only: node coordinates, 9-node connectivity (local order
//! `element::Q9_LOCAL`), displacements.

use num_complex::Complex64 as C64;

use crate::error::{positive, Result};
use crate::rail::RailWfe;
use crate::wheel::{ModeFamily, WheelFe, WheelReceptance};

/// The mesh as plain data (section_fe.md §2.2).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshData {
    /// Node coordinates (m): (y, z) for the rail, (r, a) for the wheel.
    pub nodes: Vec<[f64; 2]>,
    /// Elements, 9 node indices each in the local order `element::Q9_LOCAL`.
    pub elements: Vec<[usize; 9]>,
}

/// One frequency of the dispersion curves (section_fe.md §3.3).
#[derive(Debug, Clone, PartialEq)]
pub struct DispersionPoint {
    /// Frequency (Hz).
    pub freq_hz: f64,
    /// Wavenumbers (1/m), Im k ≤ 0, sorted by |k|.
    pub k_per_m: Vec<C64>,
}

/// One in-plane section mode at cut-on, k = 0 (section_fe.md §3.3).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionShape {
    /// Cut-on frequency (Hz).
    pub freq_hz: f64,
    /// (u_y, u_z) per node, unit modal mass (kg^{-1/2} per metre of rail).
    pub displacement: Vec<[f64; 2]>,
}

/// One wheel mode shape (section_fe.md §5.2).
#[derive(Debug, Clone, PartialEq)]
pub struct WheelShape {
    /// Circumferential order n.
    pub n: usize,
    /// Natural frequency (Hz).
    pub freq_hz: f64,
    /// Family.
    pub family: ModeFamily,
    /// Nodal circles.
    pub nodal_circles: usize,
    /// (U_r, U_θ, U_a) per node at θ = 0 (U_θ at θ = π/(2n)), unit modal mass (kg^{-1/2}).
    pub displacement: Vec<[f64; 3]>,
}

/// The rail mesh.
pub fn rail_mesh(w: &RailWfe) -> MeshData {
    MeshData {
        nodes: w.mesh().nodes.clone(),
        elements: w.mesh().elements.clone(),
    }
}

/// The wheel mesh (meridian plane).
pub fn wheel_mesh(w: &WheelFe) -> MeshData {
    MeshData {
        nodes: w.mesh().nodes.clone(),
        elements: w.mesh().elements.clone(),
    }
}

/// Dispersion curves of the rail on its foundation (damped, complex k) at `freqs_hz`.
pub fn rail_dispersion(w: &RailWfe, freqs_hz: &[f64]) -> Result<Vec<DispersionPoint>> {
    Ok(w.dispersion(freqs_hz)?
        .into_iter()
        .zip(freqs_hz)
        .map(|(k_per_m, &freq_hz)| DispersionPoint { freq_hz, k_per_m })
        .collect())
}

/// The in-plane section modes at k = 0 with cut-on in [f_lo, f_hi] Hz (pads on a rigid
/// sleeper), e.g. 1500–5000 Hz for the web-bending mode and the next one.
pub fn rail_cut_on_shapes(w: &RailWfe, f_lo_hz: f64, f_hi_hz: f64) -> Result<Vec<SectionShape>> {
    positive("f_hi_hz", f_hi_hz)?;
    let (freqs, vecs) = w.cut_on()?;
    let n = w.mesh().n_nodes();
    Ok(freqs
        .iter()
        .enumerate()
        .filter(|(_, &f)| f >= f_lo_hz && f <= f_hi_hz)
        .map(|(c, &freq_hz)| SectionShape {
            freq_hz,
            displacement: (0..n)
                .map(|i| [vecs[(2 * i, c)], vecs[(2 * i + 1, c)]])
                .collect(),
        })
        .collect())
}

/// The wheel's mode shapes for n ≤ `n_max` (issue 14 §5: n = 0…4).
pub fn wheel_shapes(w: &WheelFe, n_max: usize) -> Vec<WheelShape> {
    w.modes()
        .iter()
        .filter(|m| m.n <= n_max)
        .map(|m| WheelShape {
            n: m.n,
            freq_hz: m.freq_hz,
            family: m.family,
            nodal_circles: m.nodal_circles,
            displacement: m.shape.clone(),
        })
        .collect()
}

/// The wheel receptance in the contact frame at `freqs_hz` (section_fe.md §5.3).
pub fn wheel_receptance_curve(w: &WheelFe, freqs_hz: &[f64]) -> Result<Vec<WheelReceptance>> {
    freqs_hz.iter().map(|&f| w.receptance(f)).collect()
}
