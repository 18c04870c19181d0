//! `wheelrail contact`: geometry, Hertz and Kalker of the deck.

use serde_json::json;
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::geometry::hertz::Hertz;
use wheelrail::geometry::{ConformalGeometry, SteadyGeometry};
use wheelrail::Model;

/// Geometry, Hertz and Kalker of the single contact, plus the two-point circles.
pub struct ContactSummary {
    /// Conformal geometry.
    pub geometry: ConformalGeometry,
    /// Hertz ellipse of the single contact.
    pub hertz: Hertz,
    /// Kalker coefficients at its g and ν (from the deck's `contact.kalker` source).
    pub kalker: KalkerCoefficients,
    /// Hertz circle of each two-point contact (P0/2 each).
    pub circle: Hertz,
}

impl ContactSummary {
    /// Compute for a model.
    pub fn new(m: &Model) -> wheelrail::Result<Self> {
        let SteadyGeometry {
            conformal: geometry,
            hertz,
        } = SteadyGeometry::of(m)?;
        // the table by default; the solver's linear limit with contact.kalker = solver
        let kalker =
            KalkerCoefficients::for_options(hertz.g, m.material.poisson_ratio, &m.contact)?;
        let circle = SteadyGeometry::two_point_circle(m)?;
        Ok(ContactSummary {
            geometry,
            hertz,
            kalker,
            circle,
        })
    }

    /// The JSON object of `wheelrail contact --json`.
    pub fn to_json(&self) -> serde_json::Value {
        let (g, h, k) = (&self.geometry, &self.hertz, &self.kalker);
        let mut v = json!({
            "conformity": g.conformity,
            "wheel_transverse_radius_m": g.wheel_transverse_radius_m,
            "contact_angle_rad": g.contact_angle_rad,
            "curvature_a_per_m": g.curvature_a_per_m,
            "curvature_b_per_m": g.curvature_b_per_m,
            "offset_y_m": g.offset_y_m,
            "offset_z_m": g.offset_z_m,
            "rolling_radius_gradient_per_m": g.rolling_radius_gradient_per_m,
            "a_m": h.a_m,
            "b_m": h.b_m,
            "g": h.g,
            "c_m": h.c_m,
            "p0_pa": h.p0_pa,
            "delta0_m": h.delta0_m,
            "hertz_stiffness_n_per_m": h.stiffness_n_per_m,
            "spin_per_m": g.spin_per_m,
            "spin_normalised": g.spin_per_m * h.c_m,
            "c11": k.c11,
            "c22": k.c22,
            "c23": k.c23,
            "two_point_circle": {
                "load_n": self.circle.load_n,
                "a_m": self.circle.a_m,
                "p0_pa": self.circle.p0_pa,
                "delta0_m": self.circle.delta0_m,
                "hertz_stiffness_n_per_m": self.circle.stiffness_n_per_m,
            },
        });
        if let (Some(c33), Some(obj)) = (k.c33, v.as_object_mut()) {
            obj.insert("c33".into(), json!(c33));
        }
        v
    }
}
