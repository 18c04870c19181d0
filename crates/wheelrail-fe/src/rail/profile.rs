//! The parametric BS113A flat-bottom rail section and its block decomposition
//! (section_fe.md §2.4).

use crate::error::{positive, FeError, Result};
use crate::mesh::{Block, Fnv, Mesh};

/// Region tag of foot elements.
pub const REGION_FOOT: u8 = 0;
/// Region tag of web elements.
pub const REGION_WEB: u8 = 1;
/// Region tag of head elements (the head for φ is z ≥ `web_top_z_m`, section_fe.md §4.3).
pub const REGION_HEAD: u8 = 2;

/// A symmetric flat-bottom rail profile (section_fe.md §2.4). Lengths in m; y from the
/// centreline, z from the foot base. Nominal BS113A: height, head width, foot width, web
/// thickness; everything else is an **assumed** dimension of the spec's synthetic section
/// (`docs/model/reconstruction/track.md` §1.2), kept as a parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailProfile {
    /// Rail height H (m). BS113A nominal 158.75 mm.
    pub height_m: f64,
    /// Head width (m). BS113A nominal 69.85 mm.
    pub head_width_m: f64,
    /// Foot width b_f (m). BS113A nominal 139.7 mm.
    pub foot_width_m: f64,
    /// Web thickness t_w (m). BS113A nominal 20.0 mm.
    pub web_thickness_m: f64,
    /// Foot-tip thickness (m). Assumed 9.45 mm.
    pub foot_tip_thickness_m: f64,
    /// End of the foot top slope, lateral position (m). Assumed 18 mm.
    pub foot_slope_end_y_m: f64,
    /// End of the foot top slope, height (m). Assumed 22.95 mm (the foot top from (69.85, 9.45)
    /// to (18, 22.95) mm rises 1:3.84, 14.6°).
    pub foot_slope_end_z_m: f64,
    /// Web bottom (top of the foot fillet chamfer) at the web face (m). Assumed 29.35 mm.
    pub web_bottom_z_m: f64,
    /// Web top (bottom of the head fillet chamfer) at the web face (m). Assumed 110.56 mm.
    pub web_top_z_m: f64,
    /// Head fillet chamfer end, lateral position (m). Assumed 18 mm.
    pub head_fillet_y_m: f64,
    /// Head fillet chamfer end, height (m). Assumed 116.96 mm.
    pub head_fillet_z_m: f64,
    /// Bottom of the vertical head side (m). Assumed 128.93 mm (the head underside from (18,
    /// 116.96) to (34.92, 128.93) mm rises 1:1.41, 35.3°).
    pub head_side_bottom_z_m: f64,
    /// Top of the vertical head side (m). Assumed 152.75 mm.
    pub head_side_top_z_m: f64,
    /// Horizontal extent of the top corner chamfer (m). Assumed 6 mm.
    pub top_chamfer_m: f64,
}

impl RailProfile {
    /// The BS113A-like default (nominal height, widths and web; the rest assumed, §2.4).
    pub fn bs113a() -> Self {
        Self {
            height_m: 0.15875,
            head_width_m: 0.06985,
            foot_width_m: 0.1397,
            web_thickness_m: 0.020,
            foot_tip_thickness_m: 0.00945,
            foot_slope_end_y_m: 0.018,
            foot_slope_end_z_m: 0.02295,
            web_bottom_z_m: 0.02935,
            web_top_z_m: 0.11056,
            head_fillet_y_m: 0.018,
            head_fillet_z_m: 0.11696,
            head_side_bottom_z_m: 0.12893,
            head_side_top_z_m: 0.15275,
            top_chamfer_m: 0.006,
        }
    }

    /// The half-profile polygon (y ≥ 0) from the foot-base centre counter-clockwise to the
    /// crown centre (m).
    pub fn half_polygon(&self) -> Vec<[f64; 2]> {
        let p = self;
        let (hw, fw, tw) = (
            p.head_width_m / 2.0,
            p.foot_width_m / 2.0,
            p.web_thickness_m / 2.0,
        );
        vec![
            [0.0, 0.0],
            [fw, 0.0],
            [fw, p.foot_tip_thickness_m],
            [p.foot_slope_end_y_m, p.foot_slope_end_z_m],
            [tw, p.web_bottom_z_m],
            [tw, p.web_top_z_m],
            [p.head_fillet_y_m, p.head_fillet_z_m],
            [hw, p.head_side_bottom_z_m],
            [hw, p.head_side_top_z_m],
            [hw - p.top_chamfer_m, p.height_m],
            [0.0, p.height_m],
        ]
    }

    fn validate(&self) -> Result<()> {
        let p = self;
        for (n, v) in [
            ("rail.height_m", p.height_m),
            ("rail.head_width_m", p.head_width_m),
            ("rail.foot_width_m", p.foot_width_m),
            ("rail.web_thickness_m", p.web_thickness_m),
            ("rail.foot_tip_thickness_m", p.foot_tip_thickness_m),
            ("rail.top_chamfer_m", p.top_chamfer_m),
        ] {
            positive(n, v)?;
        }
        // The profile must go up monotonically along the web face and out along the flanges.
        let tw = p.web_thickness_m / 2.0;
        let order = [
            (
                "rail.foot_slope_end_z_m",
                p.foot_tip_thickness_m,
                p.foot_slope_end_z_m,
            ),
            (
                "rail.web_bottom_z_m",
                p.foot_slope_end_z_m,
                p.web_bottom_z_m,
            ),
            ("rail.web_top_z_m", p.web_bottom_z_m, p.web_top_z_m),
            ("rail.head_fillet_z_m", p.web_top_z_m, p.head_fillet_z_m),
            (
                "rail.head_side_bottom_z_m",
                p.head_fillet_z_m,
                p.head_side_bottom_z_m,
            ),
            (
                "rail.head_side_top_z_m",
                p.head_side_bottom_z_m,
                p.head_side_top_z_m,
            ),
            ("rail.height_m", p.head_side_top_z_m, p.height_m),
            ("rail.foot_slope_end_y_m", tw, p.foot_slope_end_y_m),
            (
                "rail.foot_width_m",
                2.0 * p.foot_slope_end_y_m,
                p.foot_width_m,
            ),
            ("rail.head_fillet_y_m", tw, p.head_fillet_y_m),
            ("rail.head_width_m", 2.0 * p.head_fillet_y_m, p.head_width_m),
        ];
        for (name, lo, v) in order {
            if v <= lo {
                return Err(FeError::InvalidParameter {
                    name,
                    value: v,
                    allowed: format!("> {lo} m (the profile must be a simple polygon)"),
                });
            }
        }
        if p.head_width_m / 2.0 - p.top_chamfer_m <= tw {
            return Err(FeError::InvalidParameter {
                name: "rail.top_chamfer_m",
                value: p.top_chamfer_m,
                allowed: format!("< {} m", p.head_width_m / 2.0 - tw),
            });
        }
        Ok(())
    }

    /// The eleven blocks of the section for element size `h_m` (section_fe.md §2.4): a central
    /// column (foot, web, head) of the web's width and, on each side, two foot and two head blocks.
    /// Division counts are chosen per logical dimension so that shared edges conform.
    pub fn blocks(&self, h_m: f64) -> Result<Vec<Block>> {
        self.validate()?;
        positive("mesh.h_m", h_m)?;
        let p = self;
        if h_m > p.web_thickness_m {
            return Err(FeError::InvalidParameter {
                name: "mesh.h_m",
                value: h_m,
                allowed: format!("<= the web thickness {} m", p.web_thickness_m),
            });
        }
        let div = |len: f64, min: usize| ((len / h_m).ceil() as usize).max(min);
        let (hw, fw, tw) = (
            p.head_width_m / 2.0,
            p.foot_width_m / 2.0,
            p.web_thickness_m / 2.0,
        );
        let n_c = div(2.0 * tw, 2);
        let n_fz = div(p.foot_slope_end_z_m, 2);
        let n_f1 = div(p.foot_slope_end_y_m - tw, 1);
        let n_f2 = div(fw - p.foot_slope_end_y_m, 2);
        let n_wz = div(p.web_top_z_m - p.web_bottom_z_m, 2);
        let n_hz = div(p.height_m - p.web_top_z_m, 2);
        let n_h1 = div(hw - p.top_chamfer_m - tw, 1);
        let n_h2 = div(hw - p.head_fillet_y_m, 1);
        let (zb, zt, hh) = (p.web_bottom_z_m, p.web_top_z_m, p.height_m);
        let mut right = vec![
            // Foot, fillet part: under the web face to the end of the slope.
            Block::straight(
                [
                    [tw, 0.0],
                    [p.foot_slope_end_y_m, 0.0],
                    [p.foot_slope_end_y_m, p.foot_slope_end_z_m],
                    [tw, zb],
                ],
                n_f1,
                n_fz,
                REGION_FOOT,
            ),
            // Foot flange.
            Block::straight(
                [
                    [p.foot_slope_end_y_m, 0.0],
                    [fw, 0.0],
                    [fw, p.foot_tip_thickness_m],
                    [p.foot_slope_end_y_m, p.foot_slope_end_z_m],
                ],
                n_f2,
                n_fz,
                REGION_FOOT,
            ),
            // Head, inner part (fillet to the crown).
            Block::straight(
                [
                    [tw, zt],
                    [p.head_fillet_y_m, p.head_fillet_z_m],
                    [hw - p.top_chamfer_m, hh],
                    [tw, hh],
                ],
                n_h1,
                n_hz,
                REGION_HEAD,
            ),
            // Head, outer part (underside, side, chamfer).
            Block::straight(
                [
                    [p.head_fillet_y_m, p.head_fillet_z_m],
                    [hw, p.head_side_bottom_z_m],
                    [hw, p.head_side_top_z_m],
                    [hw - p.top_chamfer_m, hh],
                ],
                n_h2,
                n_hz,
                REGION_HEAD,
            ),
        ];
        let left: Vec<Block> = right.iter().map(Block::mirrored).collect();
        let centre = vec![
            Block::straight(
                [[-tw, 0.0], [tw, 0.0], [tw, zb], [-tw, zb]],
                n_c,
                n_fz,
                REGION_FOOT,
            ),
            Block::straight(
                [[-tw, zb], [tw, zb], [tw, zt], [-tw, zt]],
                n_c,
                n_wz,
                REGION_WEB,
            ),
            Block::straight(
                [[-tw, zt], [tw, zt], [tw, hh], [-tw, hh]],
                n_c,
                n_hz,
                REGION_HEAD,
            ),
        ];
        let mut all = centre;
        all.append(&mut right);
        all.extend(left);
        Ok(all)
    }

    /// Mesh the section at element size `h_m` (section_fe.md §2.2, §2.4).
    pub fn mesh(&self, h_m: f64) -> Result<Mesh> {
        Mesh::from_blocks(&self.blocks(h_m)?)
    }

    /// Thickness of the thinnest plate-like part (m), for the mesh-size rule (section_fe.md §2.3).
    pub fn min_thickness_m(&self) -> f64 {
        self.foot_tip_thickness_m.min(self.web_thickness_m)
    }

    /// A stable fingerprint of the profile (FNV-1a of its parameters), for caches.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv::new();
        for v in [
            self.height_m,
            self.head_width_m,
            self.foot_width_m,
            self.web_thickness_m,
            self.foot_tip_thickness_m,
            self.foot_slope_end_y_m,
            self.foot_slope_end_z_m,
            self.web_bottom_z_m,
            self.web_top_z_m,
            self.head_fillet_y_m,
            self.head_fillet_z_m,
            self.head_side_bottom_z_m,
            self.head_side_top_z_m,
            self.top_chamfer_m,
        ] {
            h.f64(v);
        }
        h.0
    }
}

impl Default for RailProfile {
    fn default() -> Self {
        Self::bs113a()
    }
}
