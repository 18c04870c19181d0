//! The parametric 920 mm wheel in its meridian plane (r, a) (section_fe.md §2.5).

use crate::error::{positive, FeError, Result};
use crate::mesh::{Block, Fnv, Mesh};

/// Region tag of rim (and flange) elements.
pub const REGION_RIM: u8 = 10;
/// Region tag of web elements.
pub const REGION_WEB: u8 = 11;
/// Region tag of hub elements.
pub const REGION_HUB: u8 = 12;

/// A straight-web solid wheel (section_fe.md §2.5). Lengths in m; r radial, a axial (+ towards
/// the flange), a = 0 at the rim's field face. Every dimension of `coach_920` except the tread
/// radius is **assumed** (no drawing available).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelProfile {
    /// Tread (rolling) radius R_w (m). 0.46 m (Part 2 Table 1).
    pub tread_radius_m: f64,
    /// Radial depth of the rim below the tread (m).
    pub rim_depth_m: f64,
    /// Axial width of the rim (m).
    pub rim_width_m: f64,
    /// Flange height above the tread (m).
    pub flange_height_m: f64,
    /// Flange axial thickness at the gauge face (m).
    pub flange_thickness_m: f64,
    /// Web thickness (m).
    pub web_thickness_m: f64,
    /// Axial position of the web centre plane (m).
    pub web_centre_a_m: f64,
    /// Bore radius (m).
    pub bore_radius_m: f64,
    /// Hub outer radius (m).
    pub hub_radius_m: f64,
    /// Hub axial length, centred on the web (m).
    pub hub_length_m: f64,
    /// Axial position of the tread contact point (m).
    pub contact_a_m: f64,
}

impl WheelProfile {
    /// A 920 mm straight-web coach wheel (assumed dimensions, section_fe.md §2.5).
    pub fn coach_920() -> Self {
        Self {
            tread_radius_m: 0.46,
            rim_depth_m: 0.055,
            rim_width_m: 0.135,
            flange_height_m: 0.028,
            flange_thickness_m: 0.030,
            web_thickness_m: 0.025,
            web_centre_a_m: 0.075,
            bore_radius_m: 0.0925,
            hub_radius_m: 0.130,
            hub_length_m: 0.180,
            contact_a_m: 0.065,
        }
    }

    fn validate(&self) -> Result<()> {
        let p = self;
        for (n, v) in [
            ("wheel.tread_radius_m", p.tread_radius_m),
            ("wheel.rim_depth_m", p.rim_depth_m),
            ("wheel.rim_width_m", p.rim_width_m),
            ("wheel.flange_height_m", p.flange_height_m),
            ("wheel.flange_thickness_m", p.flange_thickness_m),
            ("wheel.web_thickness_m", p.web_thickness_m),
            ("wheel.bore_radius_m", p.bore_radius_m),
            ("wheel.hub_length_m", p.hub_length_m),
        ] {
            positive(n, v)?;
        }
        let w0 = p.web_centre_a_m - p.web_thickness_m / 2.0;
        let w1 = p.web_centre_a_m + p.web_thickness_m / 2.0;
        let checks = [
            ("wheel.hub_radius_m", p.bore_radius_m, p.hub_radius_m),
            (
                "wheel.tread_radius_m",
                p.hub_radius_m + p.rim_depth_m,
                p.tread_radius_m,
            ),
            (
                "wheel.web_centre_a_m",
                p.web_thickness_m / 2.0,
                p.web_centre_a_m,
            ),
            (
                "wheel.rim_width_m",
                w1 + p.flange_thickness_m,
                p.rim_width_m,
            ),
            ("wheel.hub_length_m", p.web_thickness_m, p.hub_length_m),
            ("wheel.contact_a_m", 0.0, p.contact_a_m),
            (
                "wheel.rim_width_m",
                p.contact_a_m,
                p.rim_width_m - p.flange_thickness_m,
            ),
        ];
        for (name, lo, v) in checks {
            if v.is_nan() || v <= lo {
                return Err(FeError::InvalidParameter {
                    name,
                    value: v,
                    allowed: format!("> {lo} m"),
                });
            }
        }
        let _ = w0;
        Ok(())
    }

    /// The blocks for element size `h_m` (section_fe.md §2.5): rim in four axial columns
    /// (field side, under the web, gauge side, under the flange), flange, web, hub in three
    /// columns. Coordinates (r, a).
    pub fn blocks(&self, h_m: f64) -> Result<Vec<Block>> {
        self.validate()?;
        positive("wheel.h_m", h_m)?;
        let p = self;
        let div = |len: f64| ((len / h_m).ceil() as usize).max(1);
        let rr = p.tread_radius_m;
        let r_rim = rr - p.rim_depth_m;
        let (w0, w1) = (
            p.web_centre_a_m - p.web_thickness_m / 2.0,
            p.web_centre_a_m + p.web_thickness_m / 2.0,
        );
        let f0 = p.rim_width_m - p.flange_thickness_m;
        let (h0, h1) = (
            p.web_centre_a_m - p.hub_length_m / 2.0,
            p.web_centre_a_m + p.hub_length_m / 2.0,
        );
        let n_rim = div(p.rim_depth_m).max(2);
        // At least two elements through the web (review D4: one Q9 is too stiff in the umbrella
        // and rocking modes).
        let n_web_t = div(p.web_thickness_m).max(2);
        let n_web_r = div(r_rim - p.hub_radius_m).max(2);
        let n_hub = div(p.hub_radius_m - p.bore_radius_m);
        // Block with corners (r0, a0), (r1, a0), (r1, a1), (r0, a1): counter-clockwise in (r, a).
        let rect = |r0: f64, r1: f64, a0: f64, a1: f64, nr: usize, na: usize, reg: u8| {
            Block::straight([[r0, a0], [r1, a0], [r1, a1], [r0, a1]], nr, na, reg)
        };
        Ok(vec![
            rect(r_rim, rr, 0.0, w0, n_rim, div(w0), REGION_RIM),
            rect(r_rim, rr, w0, w1, n_rim, n_web_t, REGION_RIM),
            rect(r_rim, rr, w1, f0, n_rim, div(f0 - w1), REGION_RIM),
            rect(
                r_rim,
                rr,
                f0,
                p.rim_width_m,
                n_rim,
                div(p.flange_thickness_m),
                REGION_RIM,
            ),
            rect(
                rr,
                rr + p.flange_height_m,
                f0,
                p.rim_width_m,
                div(p.flange_height_m),
                div(p.flange_thickness_m),
                REGION_RIM,
            ),
            rect(p.hub_radius_m, r_rim, w0, w1, n_web_r, n_web_t, REGION_WEB),
            rect(
                p.bore_radius_m,
                p.hub_radius_m,
                h0,
                w0,
                n_hub,
                div(w0 - h0),
                REGION_HUB,
            ),
            rect(
                p.bore_radius_m,
                p.hub_radius_m,
                w0,
                w1,
                n_hub,
                n_web_t,
                REGION_HUB,
            ),
            rect(
                p.bore_radius_m,
                p.hub_radius_m,
                w1,
                h1,
                n_hub,
                div(h1 - w1),
                REGION_HUB,
            ),
        ])
    }

    /// Mesh at element size `h_m`.
    pub fn mesh(&self, h_m: f64) -> Result<Mesh> {
        Mesh::from_blocks(&self.blocks(h_m)?)
    }

    /// A stable fingerprint of the profile.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv::new();
        for v in [
            self.tread_radius_m,
            self.rim_depth_m,
            self.rim_width_m,
            self.flange_height_m,
            self.flange_thickness_m,
            self.web_thickness_m,
            self.web_centre_a_m,
            self.bore_radius_m,
            self.hub_radius_m,
            self.hub_length_m,
            self.contact_a_m,
        ] {
            h.f64(v);
        }
        h.0
    }
}
