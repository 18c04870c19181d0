//! The wheel as an axisymmetric body with circumferential harmonics (section_fe.md §5): modes
//! n = 0…N, classification, modal constants at the tread contact, receptance in the contact frame.

pub mod axisymmetric;
pub mod profile;

use num_complex::Complex64 as C64;
use rayon::prelude::*;

pub use profile::WheelProfile;

use crate::element::quad_points;
use crate::error::{non_negative, positive, FeError, Result};
use crate::mesh::{Fnv, Mesh, GEOMETRY_TOL_M};
use crate::rail::Material;

/// Boundary condition at the bore (section_fe.md §5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HubCondition {
    /// Every DOF on the bore r = r_bore fixed (rigid axle). Default.
    ClampedBore,
    /// Free wheel (rigid-body modes at 0 Hz for n = 0 and 1 are then dropped).
    Free,
}

/// Eigensolver of the wheel's harmonics (section_fe.md §5.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WheelEigensolver {
    /// Shift-invert block subspace iteration for the modes below f_max with a Sturm-sequence
    /// count check (§5.5). Default.
    #[default]
    Subspace,
    /// The dense symmetric generalised eigenproblem with all eigenvectors (§5.2): the reference.
    Dense,
}

/// Options of the wheel FE (section_fe.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelOptions {
    /// Element size (m). Default 30 mm (Q9; ≈ 200 nodes).
    pub h_m: f64,
    /// Highest circumferential order n. Default 10.
    pub n_max: usize,
    /// Highest natural frequency kept (Hz). Default 8 kHz.
    pub f_max_hz: f64,
    /// Bore condition.
    pub hub: HubCondition,
    /// Modal (hysteretic) loss factor η_w. Default 1e-3.
    pub loss_factor: f64,
    /// Half-width of the contact patch across the tread, axially (m) (section_fe.md §5.2).
    /// Default 8 mm, the rail's patch (§4.2).
    pub patch_half_width_m: f64,
    /// Half-length of the contact patch along the tread, circumferentially (m) (§5.2). Default
    /// 5 mm, the rail's a_x (§4.2).
    pub patch_half_length_m: f64,
    /// Add the residual static flexibility of the modes above f_max in each harmonic n ≤ n_max
    /// (section_fe.md §5.3). Default true; requires the clamped bore (ignored for a free wheel).
    pub static_residual: bool,
    /// Eigensolver (section_fe.md §5.5). Default [`WheelEigensolver::Subspace`]; both give the
    /// same modes to round-off (the subspace iteration returns an error, never other modes,
    /// where it does not converge), so it is not part of the fingerprint.
    pub eigensolver: WheelEigensolver,
}

impl Default for WheelOptions {
    fn default() -> Self {
        Self {
            h_m: 0.030,
            n_max: 10,
            f_max_hz: 8000.0,
            hub: HubCondition::ClampedBore,
            loss_factor: 1e-3,
            patch_half_width_m: 0.008,
            patch_half_length_m: 0.005,
            static_residual: true,
            eigensolver: WheelEigensolver::Subspace,
        }
    }
}

/// Mode family (section_fe.md §5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeFamily {
    /// Rim motion mainly axial (out of plane).
    Axial,
    /// Rim motion mainly radial (in plane).
    Radial,
    /// Circumferential (U_θ) motion dominant (n = 0 torsion, or circumferential for n ≥ 1).
    Circumferential,
}

/// One wheel mode (section_fe.md §5.2).
#[derive(Debug, Clone, PartialEq)]
pub struct WheelMode {
    /// Circumferential order n (number of nodal diameters).
    pub n: usize,
    /// Natural frequency (Hz).
    pub freq_hz: f64,
    /// Family by the rim motion.
    pub family: ModeFamily,
    /// Sign changes of the dominant rim-normal displacement along the web centre line
    /// (nodal circles on the web).
    pub nodal_circles: usize,
    /// Shape per mesh node (U_r, U_θ, U_a), unit modal mass (kg^{-1/2}).
    pub shape: Vec<[f64; 3]>,
    /// Modal constants at the contact in the contact frame (y = axial, z = radial, β roll)
    /// (kg^{-1/2}; m, m, rad).
    pub contact: [f64; 3],
}

/// Wheel receptance in the contact frame (section_fe.md §5.3): index 0 lateral y (axial, + to
/// the flange), 1 vertical z (radial outwards = into the rail), 2 roll β about x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelReceptance {
    /// Frequency (Hz).
    pub freq_hz: f64,
    /// The matrix (m/N, rad/N, rad/(N m)).
    pub h: [[C64; 3]; 3],
}

/// The axisymmetric wheel FE with its modes (section_fe.md §5).
#[derive(Debug, Clone)]
pub struct WheelFe {
    profile: WheelProfile,
    material: Material,
    options: WheelOptions,
    mesh: Mesh,
    modes: Vec<WheelMode>,
    /// Per harmonic n, the residual static flexibility of the truncated modes in the contact
    /// frame, including the patch factor s_n² (section_fe.md §5.3); zero if not computed.
    residual: Vec<[[f64; 3]; 3]>,
}

impl WheelFe {
    /// Mesh the profile and compute the modes n = 0…n_max up to f_max (section_fe.md §5.2),
    /// in parallel over n.
    pub fn new(profile: WheelProfile, material: Material, options: WheelOptions) -> Result<Self> {
        material.validate()?;
        positive("wheel.f_max_hz", options.f_max_hz)?;
        non_negative("wheel.loss_factor", options.loss_factor)?;
        let mesh = profile.mesh(options.h_m)?;
        let fixed: Vec<usize> = match options.hub {
            HubCondition::Free => Vec::new(),
            HubCondition::ClampedBore => mesh
                .nodes
                .iter()
                .enumerate()
                .filter(|(_, p)| (p[0] - profile.bore_radius_m).abs() < GEOMETRY_TOL_M)
                .flat_map(|(i, _)| [3 * i, 3 * i + 1, 3 * i + 2])
                .collect(),
        };
        positive("wheel.patch_half_width_m", options.patch_half_width_m)?;
        non_negative("wheel.patch_half_length_m", options.patch_half_length_m)?;
        let tread_end_m = profile.rim_width_m - profile.flange_thickness_m;
        let (c_lo, c_hi) = (
            profile.contact_a_m - options.patch_half_width_m,
            profile.contact_a_m + options.patch_half_width_m,
        );
        if c_lo < 0.0 || c_hi > tread_end_m {
            return Err(FeError::InvalidParameter {
                name: "wheel.patch_half_width_m",
                value: options.patch_half_width_m,
                allowed: format!(
                    "the patch a_C ± b within the tread [0, {tread_end_m}] m (a_C = {} m)",
                    profile.contact_a_m
                ),
            });
        }
        // Uniform unit traction over the tread patch |a − a_C| ≤ b (section_fe.md §5.2).
        let patch = crate::rail::assembly::patch_weights_on(
            &mesh,
            0,
            profile.tread_radius_m,
            profile.contact_a_m,
            options.patch_half_width_m,
        );
        // Rim section centroid and polar moment for the roll (section_fe.md §5.2).
        let (mut ar, mut sr, mut sa) = (0.0, 0.0, 0.0);
        for e in 0..mesh.elements.len() {
            if mesh.element_region[e] == profile::REGION_RIM {
                for qp in quad_points(&mesh.element_coords(e)) {
                    ar += qp.w;
                    sr += qp.w * qp.y;
                    sa += qp.w * qp.z;
                }
            }
        }
        let (r0, a0) = (sr / ar, sa / ar);
        let mut ip = 0.0;
        let mut roll_w = vec![[0.0f64; 2]; mesh.n_nodes()];
        let mut rim_nodes = vec![false; mesh.n_nodes()];
        for e in 0..mesh.elements.len() {
            if mesh.element_region[e] == profile::REGION_RIM {
                let conn = mesh.elements[e];
                for &c in &conn {
                    rim_nodes[c] = true;
                }
                for qp in quad_points(&mesh.element_coords(e)) {
                    ip += qp.w * ((qp.y - r0).powi(2) + (qp.z - a0).powi(2));
                    for i in 0..9 {
                        // β = ∫[(a − a0) U_r − (r − r0) U_a] dA / I_p.
                        roll_w[conn[i]][0] += qp.w * qp.n[i] * (qp.z - a0);
                        roll_w[conn[i]][1] -= qp.w * qp.n[i] * (qp.y - r0);
                    }
                }
            }
        }
        // Web mid-line continued through the rim to the tread, ordered by r (nodal circles,
        // section_fe.md §5.2).
        let mut web_line: Vec<usize> = (0..mesh.n_nodes())
            .filter(|&i| {
                let p = mesh.nodes[i];
                (p[1] - profile.web_centre_a_m).abs() < GEOMETRY_TOL_M
                    && p[0] > profile.hub_radius_m
                    && p[0] <= profile.tread_radius_m + GEOMETRY_TOL_M
            })
            .collect();
        // Lumped kinetic-energy weights of the web nodes, ∫ N_i r dA (§5.2).
        let mut web_w = vec![0.0f64; mesh.n_nodes()];
        for e in 0..mesh.elements.len() {
            if mesh.element_region[e] == profile::REGION_WEB {
                let conn = mesh.elements[e];
                for qp in quad_points(&mesh.element_coords(e)) {
                    for i in 0..9 {
                        web_w[conn[i]] += qp.w * qp.n[i] * qp.y;
                    }
                }
            }
        }
        web_line.sort_by(|&a, &b| mesh.nodes[a][0].total_cmp(&mesh.nodes[b][0]));
        // Load/observation vectors (y: U_a patch, z: U_r patch, β: rim roll), §5.2–5.3.
        let nd = 3 * mesh.n_nodes();
        let loads = faer::Mat::<f64>::from_fn(nd, 3, |d, j| {
            let (i, c) = (d / 3, d % 3);
            match (j, c) {
                (0, 2) | (1, 0) => patch[i],
                (2, 0) => roll_w[i][0] / ip,
                (2, 2) => roll_w[i][1] / ip,
                _ => 0.0,
            }
        });
        let with_residual =
            options.static_residual && matches!(options.hub, HubCondition::ClampedBore);
        type PerN = (Vec<WheelMode>, [[f64; 3]; 3]);
        let per_n: Vec<Result<PerN>> = (0..=options.n_max)
            .into_par_iter()
            .map(|n| {
                let (freqs, shapes, residual) = axisymmetric::harmonic_modes_and_residual_with(
                    &mesh,
                    &material,
                    n,
                    &fixed,
                    options.f_max_hz,
                    with_residual.then_some(&loads),
                    options.eigensolver,
                )?;
                // Circumferential patch factor s_n = sin(n a_x/R)/(n a_x/R) (load and
                // observation averaged over |Rθ| ≤ a_x, section_fe.md §5.3).
                let arg = n as f64 * options.patch_half_length_m / profile.tread_radius_m;
                let s_n = if arg == 0.0 { 1.0 } else { arg.sin() / arg };
                let mut res = [[0.0f64; 3]; 3];
                if let Some(r) = &residual {
                    for (i, row) in res.iter_mut().enumerate() {
                        for (j, v) in row.iter_mut().enumerate() {
                            *v = s_n * s_n * 0.5 * (r[(i, j)] + r[(j, i)]);
                        }
                    }
                }
                let mut out = Vec::new();
                for (c, &f) in freqs.iter().enumerate() {
                    if f < 1.0 {
                        continue; // rigid-body mode of a free wheel
                    }
                    let shape: Vec<[f64; 3]> = (0..mesh.n_nodes())
                        .map(|i| {
                            [
                                shapes[(3 * i, c)],
                                shapes[(3 * i + 1, c)],
                                shapes[(3 * i + 2, c)],
                            ]
                        })
                        .collect();
                    let (mut er, mut et, mut ea) = (0.0, 0.0, 0.0);
                    let (mut wr, mut wt, mut wa) = (0.0, 0.0, 0.0);
                    for (i, s) in shape.iter().enumerate() {
                        if rim_nodes[i] {
                            er += s[0] * s[0];
                            et += s[1] * s[1];
                            ea += s[2] * s[2];
                        }
                        wr += web_w[i] * s[0] * s[0];
                        wt += web_w[i] * s[1] * s[1];
                        wa += web_w[i] * s[2] * s[2];
                    }
                    let beta: f64 = shape
                        .iter()
                        .zip(&roll_w)
                        .map(|(s, w)| w[0] * s[0] + w[1] * s[2])
                        .sum::<f64>()
                        / ip;
                    // Family by the kinetic energy of the web: axial if its U_a part exceeds
                    // the (U_r, U_θ) part (review D4); circumferential if U_θ dominates the rim.
                    let family = if et > er + ea {
                        ModeFamily::Circumferential
                    } else if wa > wr + wt {
                        ModeFamily::Axial
                    } else {
                        ModeFamily::Radial
                    };
                    // The family's dominant component along the line (U_a axial, U_r radial,
                    // U_θ circumferential).
                    let comp = match family {
                        ModeFamily::Axial => 2,
                        ModeFamily::Radial => 0,
                        ModeFamily::Circumferential => 1,
                    };
                    let vals: Vec<f64> = web_line.iter().map(|&i| shape[i][comp]).collect();
                    let vmax = vals.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let sig: Vec<f64> =
                        vals.into_iter().filter(|v| v.abs() > 0.05 * vmax).collect();
                    let nodal_circles = sig.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
                    let uy: f64 =
                        s_n * (0..nd).map(|d| loads[(d, 0)] * shapes[(d, c)]).sum::<f64>();
                    let uz: f64 =
                        s_n * (0..nd).map(|d| loads[(d, 1)] * shapes[(d, c)]).sum::<f64>();
                    let beta = s_n * beta;
                    out.push(WheelMode {
                        n,
                        freq_hz: f,
                        family,
                        nodal_circles,
                        shape,
                        contact: [uy, uz, beta],
                    });
                }
                Ok((out, res))
            })
            .collect();
        let mut modes = Vec::new();
        let mut residual = Vec::new();
        for r in per_n {
            let (m, res) = r?;
            modes.extend(m);
            residual.push(res);
        }
        Ok(Self {
            profile,
            material,
            options,
            mesh,
            modes,
            residual,
        })
    }

    /// All modes, ordered by n then frequency.
    pub fn modes(&self) -> &[WheelMode] {
        &self.modes
    }

    /// The mesh (node coordinates (r, a) for the mode shapes).
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The profile.
    pub fn profile(&self) -> &WheelProfile {
        &self.profile
    }

    /// Per harmonic n = 0…n_max, the residual static flexibility of the modes above f_max in the
    /// contact frame (m/N, rad/N, rad/(N m)), patch factor included (section_fe.md §5.3).
    pub fn static_residual(&self) -> &[[[f64; 3]; 3]] {
        &self.residual
    }

    /// Receptance in the contact frame by the modal sum plus the static residual (section_fe.md
    /// §5.3).
    pub fn receptance(&self, freq_hz: f64) -> Result<WheelReceptance> {
        modal_receptance(
            self.modes.iter().map(|m| (m.freq_hz, &m.contact)),
            &self.residual,
            self.options.loss_factor,
            freq_hz,
        )
    }

    /// A stable fingerprint of the inputs (profile, material, options, mesh and
    /// [`crate::keyed::MODEL_VERSION`]), for caches; equal to [`crate::keyed::wheel_fingerprint`].
    pub fn fingerprint(&self) -> u64 {
        wheel_inputs_fingerprint(
            &self.profile,
            &self.material,
            &self.options,
            self.mesh.fingerprint(),
        )
    }

    /// The modal data at the contact as plain data keyed by the fingerprint (section_fe.md
    /// §5.2–5.3), for the deck's `wheel.modes = "fe"` and its cache.
    pub fn modal_data(&self) -> crate::keyed::WheelModalData {
        crate::keyed::WheelModalData {
            fingerprint: self.fingerprint(),
            loss_factor: self.options.loss_factor,
            modes: self
                .modes
                .iter()
                .map(|m| crate::keyed::ContactMode {
                    n: m.n,
                    freq_hz: m.freq_hz,
                    family: m.family,
                    nodal_circles: m.nodal_circles,
                    contact: m.contact,
                })
                .collect(),
            residual: self.residual.clone(),
        }
    }
}

/// The fingerprint of the wheel inputs (section_fe.md §5) with the mesh's own fingerprint.
pub(crate) fn wheel_inputs_fingerprint(
    profile: &WheelProfile,
    material: &Material,
    options: &WheelOptions,
    mesh_fingerprint: u64,
) -> u64 {
    let mut h = Fnv::new();
    h.u64(crate::keyed::MODEL_VERSION);
    h.u64(profile.fingerprint());
    h.u64(mesh_fingerprint);
    material.hash_into(&mut h);
    let o = options;
    for v in [
        o.h_m,
        o.f_max_hz,
        o.loss_factor,
        o.patch_half_width_m,
        o.patch_half_length_m,
    ] {
        h.f64(v);
    }
    h.u64(o.n_max as u64);
    h.u64(matches!(o.hub, HubCondition::Free) as u64);
    h.u64(o.static_residual as u64);
    h.0
}

/// The wheel receptance in the contact frame (section_fe.md §5.3): the modal sum of
/// (f_n, ψ) plus the static residual, hysteretic loss factor η_w. The one place of the formula.
pub(crate) fn modal_receptance<'a>(
    modes: impl Iterator<Item = (f64, &'a [f64; 3])>,
    residual: &[[[f64; 3]; 3]],
    loss_factor: f64,
    freq_hz: f64,
) -> Result<WheelReceptance> {
    positive("freq_hz", freq_hz)?;
    let w2 = (2.0 * std::f64::consts::PI * freq_hz).powi(2);
    let c = C64::new(1.0, loss_factor);
    let mut h = [[C64::new(0.0, 0.0); 3]; 3];
    for (f, psi) in modes {
        let d = c * (2.0 * std::f64::consts::PI * f).powi(2) - w2;
        for i in 0..3 {
            for j in 0..3 {
                h[i][j] += psi[i] * psi[j] / d;
            }
        }
    }
    for r in residual {
        for i in 0..3 {
            for j in 0..3 {
                h[i][j] += r[i][j] / c;
            }
        }
    }
    Ok(WheelReceptance { freq_hz, h })
}
