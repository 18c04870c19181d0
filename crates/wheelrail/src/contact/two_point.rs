//! Two-point contact: per-point low-spin law with spin as longitudinal creepage offsets
//! (`docs/model/contact.md` §5; source `docs/model/reconstruction/contact.md` §5 and README item 8).
//!
//! - Points A, B at y_i = y0 + AC, y0 + BC from the crown (y0 = ρ sin α; AC = −10 mm,
//!   BC = +20 mm), normals on the rail profile circle α_i = asin(y_i/ρ) (for the coupling).
//! - Each carries P0/2 on a circular Hertz contact, A = B = 1/(2R1), with κ_H; Kalker at g = 1.
//! - Steady creepages: ξ_{y,i0} = ξy0 at both; ξ_{x,i0} = ξx0 − ξs (y_i − y_ref) with
//!   ξs = sin(λ + α)/R1 the spin at C and y_ref the AB midpoint ([`SpinReference::Midpoint`],
//!   default: equal and opposite offsets ±ξs·AB/2, Part 2 §3(c)) or C
//!   ([`SpinReference::ContactCentre`], reconstruction/contact.md §5.2).
//! - The local spin of each small circle is ξs (the spin at C, reconstruction/contact.md §5.1 "same contact
//!   angle at both points"); it enters only through the C23 term of Q_y. No M_z.
//! - Per point, the low-spin law of [`crate::contact::low_spin`] (one place per formula).

use crate::contact::kalker::KalkerCoefficients;
use crate::contact::low_spin::{Creepages, LowSpinLaw};
use crate::contact::LinearisedLaw;
use crate::error::{Error, Result};
use crate::geometry::hertz::Hertz;
use crate::geometry::{ConformalGeometry, SteadyGeometry};
use crate::params::{Linearisation, Model, SpinReference, Transient};

/// Largest |y_i|/ρ of a contact point on the rail profile circle (contact.md §5): both
/// points must satisfy |ρ sin α + offset| < 0.9ρ, away from the 90° edge of the circle.
pub const PROFILE_LIMIT_FRACTION: f64 = 0.9;

/// One of the two contact points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoPointPoint {
    /// Lateral offset from the single-point contact C, AC or BC (m).
    pub offset_from_c_m: f64,
    /// Lateral position from the crown, y_i = y0 + offset (m, + towards gauge).
    pub y_m: f64,
    /// Location on the rail profile circle α_i = asin(y_i/ρ) (rad).
    pub location_rad: f64,
    /// Spin-induced longitudinal creepage offset ξ_{x,i0} − ξx0 (–).
    pub spin_offset: f64,
    /// The low-spin law at this point: Hertz (circle, P0/2), Kalker (g = 1), steady
    /// creepages, steady forces.
    pub law: LowSpinLaw,
}

impl TwoPointPoint {
    /// Hertz solution of this point (circle, P0/2).
    pub fn hertz(&self) -> &Hertz {
        &self.law.hertz
    }

    /// Kalker coefficients of this point (g = 1).
    pub fn kalker(&self) -> &KalkerCoefficients {
        &self.law.kalker
    }
}

/// The two-point contact of a model (`docs/model/contact.md` §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoPointContact {
    /// Geometry of the nominal single-point contact C (y0, γ, ξs).
    pub geometry: ConformalGeometry,
    /// Points A and B.
    pub points: [TwoPointPoint; 2],
    /// Lateral position of the AB midpoint from the crown (m).
    pub midpoint_y_m: f64,
    /// Spin creepage ξs = sin(λ + α)/R1 used for the offsets and the C23 terms (1/m).
    pub spin_per_m: f64,
    /// Where ξx0 is referred.
    pub spin_reference: SpinReference,
}

impl TwoPointContact {
    /// Builds both points from a model (material, wheel, rail ρ, operating point, κ_H,
    /// two-point geometry) (`docs/model/contact.md` §5).
    pub fn new(model: &Model) -> Result<Self> {
        let op = &model.operating;
        let rho = model.rail.profile_radius_m;
        let geo = ConformalGeometry::new(op, &model.wheel, rho)?;
        let tp = &model.two_point;
        let xs = geo.spin_per_m;
        let y0 = geo.offset_y_m;
        let offsets = [tp.offset_a_m, tp.offset_b_m];
        let names = ["offset_a", "offset_b"];
        let mut ys = [0.0; 2];
        for i in 0..2 {
            let y = y0 + offsets[i];
            if !(offsets[i].is_finite() && y.abs() < PROFILE_LIMIT_FRACTION * rho) {
                return Err(Error::InvalidParameter {
                    name: names[i],
                    value: offsets[i],
                    allowed: format!(
                        "finite with |ρ sin α + offset| < 0.9ρ = {} m (y0 = ρ sin α = {} m)",
                        crate::error::compact(PROFILE_LIMIT_FRACTION * rho),
                        crate::error::compact(y0)
                    ),
                });
            }
            ys[i] = y;
        }
        let y_mid = 0.5 * (ys[0] + ys[1]);
        let y_ref = match tp.spin_reference {
            SpinReference::Midpoint => y_mid,
            SpinReference::ContactCentre => y0,
        };
        let hertz = SteadyGeometry::two_point_circle(model)?;
        let kalker =
            KalkerCoefficients::for_options(hertz.g, model.material.poisson_ratio, &model.contact)?;
        let g_mod = model.material.shear_modulus_pa();
        let make = |i: usize| -> Result<TwoPointPoint> {
            let spin_offset = -xs * (ys[i] - y_ref);
            let law = LowSpinLaw::new(
                hertz,
                kalker,
                g_mod,
                op.friction,
                op.speed_m_s,
                Creepages {
                    longitudinal: op.creepage_longitudinal + spin_offset,
                    lateral: op.creepage_lateral,
                    spin_per_m: xs,
                },
            )?;
            Ok(TwoPointPoint {
                offset_from_c_m: offsets[i],
                y_m: ys[i],
                location_rad: (ys[i] / rho).asin(),
                spin_offset,
                law,
            })
        };
        Ok(TwoPointContact {
            geometry: geo,
            points: [make(0)?, make(1)?],
            midpoint_y_m: y_mid,
            spin_per_m: xs,
            spin_reference: tp.spin_reference,
        })
    }

    /// Linearised laws of A and B at frequency `freq_hz` (Hz), each with its own
    /// κ_i = 2πf a_i/V (`docs/model/contact.md` §5; [`LowSpinLaw::linearise`]).
    pub fn linearise(
        &self,
        freq_hz: f64,
        linearisation: Linearisation,
        transient: &Transient,
    ) -> Result<[LinearisedLaw; 2]> {
        Ok([
            self.points[0]
                .law
                .linearise(freq_hz, linearisation, transient)?,
            self.points[1]
                .law
                .linearise(freq_hz, linearisation, transient)?,
        ])
    }
}
