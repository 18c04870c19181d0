//! `wheelrail contact`: conformal geometry, Hertz contact and Kalker coefficients.

use serde_json::json;
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::geometry::hertz::Hertz;
use wheelrail::geometry::ConformalGeometry;
use wheelrail::Model;

use crate::{CliError, DeckArgs};

/// Print the contact geometry, Hertz solution and Kalker coefficients of the deck.
#[derive(clap::Args, Debug)]
pub struct ContactCmd {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Geometry, Hertz and Kalker of the single contact, plus the two-point circles.
pub struct ContactSummary {
    /// Conformal geometry.
    pub geometry: ConformalGeometry,
    /// Hertz ellipse of the single contact.
    pub hertz: Hertz,
    /// Kalker coefficients at its g and ν.
    pub kalker: KalkerCoefficients,
    /// Hertz circle of each two-point contact (P0/2 each).
    pub circle: Hertz,
}

impl ContactSummary {
    /// Compute for a model.
    pub fn new(m: &Model) -> Result<Self, CliError> {
        let geometry = ConformalGeometry::new(&m.operating, &m.wheel, m.rail.profile_radius_m)?;
        let e_star = m.material.contact_modulus_pa();
        let kappa = m.operating.hertz_compliance_factor;
        let hertz = Hertz::solve(
            geometry.curvature_a_per_m,
            geometry.curvature_b_per_m,
            m.operating.load_n,
            e_star,
            kappa,
        )?;
        let kalker = KalkerCoefficients::new(hertz.g, m.material.poisson_ratio)?;
        let circle = Hertz::circle(
            geometry.curvature_a_per_m,
            0.5 * m.operating.load_n,
            e_star,
            kappa,
        )?;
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

impl ContactCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let m = deck.validate()?;
        let s = ContactSummary::new(&m)?;
        if self.json {
            println!("{}", crate::output::json_string(&s.to_json())?);
            return Ok(());
        }
        let (g, h, k) = (&s.geometry, &s.hertz, &s.kalker);
        println!(
            "Conformal contact (K = {:.4}, kappa_H = {})",
            g.conformity, m.operating.hertz_compliance_factor
        );
        let rows: Vec<(&str, String, &str)> = vec![
            (
                "wheel transverse radius R'",
                format!("{:.5}", g.wheel_transverse_radius_m),
                "m",
            ),
            (
                "contact angle gamma = lambda + alpha",
                format!("{:.4}", g.contact_angle_rad),
                "rad",
            ),
            (
                "relative curvatures A, B",
                format!("{:.5}, {:.5}", g.curvature_a_per_m, g.curvature_b_per_m),
                "1/m",
            ),
            (
                "semi-axes a (rolling), b (lateral)",
                format!("{:.4}, {:.4}", h.a_m * 1e3, h.b_m * 1e3),
                "mm",
            ),
            ("ellipse ratio g = a/b", format!("{:.4}", h.g), "-"),
            ("c = sqrt(ab)", format!("{:.4}", h.c_m * 1e3), "mm"),
            ("peak pressure p0", format!("{:.1}", h.p0_pa / 1e6), "MPa"),
            (
                "normal approach delta0",
                format!("{:.2}", h.delta0_m * 1e6),
                "um",
            ),
            (
                "Hertz stiffness k_H = 3P0/(2 delta0)",
                format!("{:.4e}", h.stiffness_n_per_m),
                "N/m",
            ),
            (
                "spin creepage xi_s = sin(gamma)/R1",
                format!("{:.5}", g.spin_per_m),
                "1/m",
            ),
            (
                "normalised spin c xi_s",
                format!("{:.4e}", g.spin_per_m * h.c_m),
                "-",
            ),
            (
                "Kalker C11, C22, C23",
                format!("{:.4}, {:.4}, {:.4}", k.c11, k.c22, k.c23),
                "-",
            ),
            (
                "Kalker C33",
                k.c33
                    .map(|c| format!("{c:.4}"))
                    .unwrap_or_else(|| "n/a (a > b)".into()),
                "-",
            ),
            (
                "two-point circles: a, k_H (P0/2 each)",
                format!(
                    "{:.4} mm, {:.4e} N/m",
                    s.circle.a_m * 1e3,
                    s.circle.stiffness_n_per_m
                ),
                "",
            ),
        ];
        for (name, val, unit) in rows {
            println!("  {name:<40} {val:>24} {unit}");
        }
        Ok(())
    }
}
