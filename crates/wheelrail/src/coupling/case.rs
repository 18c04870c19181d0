//! A case: everything of one deck and one contact model that does not depend on
//! frequency (geometry, Hertz, the steady operating point, the loop's constants), and the
//! per-frequency solve. The rail receptance is passed in, because it does not depend on the
//! contact: a sweep over K computes it once per frequency (`docs/model/coupling.md`).

use num_complex::Complex64;

use crate::contact::full_slip::{FullSlip, FullSlipInput};
use crate::contact::low_spin::LowSpinLaw;
use crate::contact::two_point::TwoPointContact;
use crate::contact::{LinearisedLaw, SteadyForces};
use crate::coupling::single_point::{self, Input, SinglePoint};
use crate::coupling::two_point::{self, Point, TwoPointLoop};
use crate::geometry::hertz::Hertz;
use crate::geometry::ConformalGeometry;
use crate::params::Model;
use crate::track::receptance::RailReceptance;
use crate::wear::{wear_modes, WearModes};
use crate::{Error, Result};

/// The three contact models of Part 2 §3.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactModel {
    /// Single point, low spin: Kalker linear + transient creep + saturation (contact.md §3).
    LowSpin,
    /// Single point, high spin: full slip with spin (full_slip.md).
    HighSpin,
    /// Two points, each with the low-spin law (contact.md §5).
    TwoPoint,
}

impl ContactModel {
    /// The command-line name (`low-spin`, `high-spin`, `two-point`).
    pub fn name(&self) -> &'static str {
        match self {
            ContactModel::LowSpin => "low-spin",
            ContactModel::HighSpin => "high-spin",
            ContactModel::TwoPoint => "two-point",
        }
    }

    /// Parse a command-line name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "low-spin" => Some(ContactModel::LowSpin),
            "high-spin" => Some(ContactModel::HighSpin),
            "two-point" => Some(ContactModel::TwoPoint),
            _ => None,
        }
    }
}

/// The steady contact of a single-point case.
#[derive(Debug, Clone)]
pub enum SteadyContact {
    /// Low-spin law (frequency-dependent through transient creep).
    LowSpin(Box<LowSpinLaw>),
    /// Full slip: the steady solution and its (frequency-independent) linearisation.
    HighSpin {
        /// The full-slip solution at the steady point.
        solution: Box<FullSlip>,
        /// Its linearisation with the deck's load term.
        law: LinearisedLaw,
    },
}

/// A single-point case (low or high spin).
#[derive(Debug, Clone)]
pub struct SinglePointCase {
    /// The model it was built from.
    pub model: Model,
    /// Conformal geometry.
    pub geometry: ConformalGeometry,
    /// Hertz ellipse at P0 (with κ_H).
    pub hertz: Hertz,
    /// Steady contact and its law.
    pub contact: SteadyContact,
    /// Steady forces on the wheel and W0.
    pub steady: SteadyForces,
    /// The loop's frequency-independent constants.
    pub system: SinglePoint,
    /// The loop's frequency-independent maps (from `system`).
    pub maps: single_point::Maps,
}

impl SinglePointCase {
    /// Build for `model` with the low-spin or high-spin law.
    pub fn new(model: &Model, which: ContactModel) -> Result<Self> {
        let geometry =
            ConformalGeometry::new(&model.operating, &model.wheel, model.rail.profile_radius_m)?;
        let hertz = Hertz::solve(
            geometry.curvature_a_per_m,
            geometry.curvature_b_per_m,
            model.operating.load_n,
            model.material.contact_modulus_pa(),
            model.operating.hertz_compliance_factor,
        )?;
        let op = &model.operating;
        let (contact, steady) = match which {
            ContactModel::LowSpin => {
                let law = LowSpinLaw::single_point(model)?;
                let st = law.steady;
                (SteadyContact::LowSpin(Box::new(law)), st)
            }
            ContactModel::HighSpin => {
                let fs = FullSlip::new(FullSlipInput {
                    semi_axis_x_m: hertz.a_m,
                    semi_axis_y_m: hertz.b_m,
                    load_n: op.load_n,
                    friction: op.friction,
                    creepage_x: op.creepage_longitudinal,
                    creepage_y: op.creepage_lateral,
                    spin_per_m: geometry.spin_per_m,
                })?;
                let st = fs.steady_forces(op.speed_m_s)?;
                let law = fs.linearise(model.contact.load_term);
                (
                    SteadyContact::HighSpin {
                        solution: Box::new(fs),
                        law,
                    },
                    st,
                )
            }
            ContactModel::TwoPoint => {
                return Err(Error::InvalidParameter {
                    name: "contact model",
                    value: f64::NAN,
                    allowed: "low-spin or high-spin for a single-point case".into(),
                })
            }
        };
        let system = SinglePoint {
            conformity: op.conformity,
            profile_radius_m: model.rail.profile_radius_m,
            location_rad: op.location_rad,
            contact_angle_rad: geometry.contact_angle_rad,
            wheel_radius_m: model.wheel.radius_m,
            speed_m_s: op.speed_m_s,
            load_n: op.load_n,
            hertz_stiffness_n_per_m: hertz.stiffness_n_per_m,
            steady,
            creepage: [
                op.creepage_longitudinal,
                op.creepage_lateral,
                geometry.spin_per_m,
            ],
            options: model.coupling,
            fixed_contact: false,
        };
        Ok(SinglePointCase {
            model: *model,
            geometry,
            hertz,
            contact,
            steady,
            maps: system.maps(),
            system,
        })
    }

    /// The linearised contact law at `freq_hz`.
    pub fn law(&self, freq_hz: f64) -> Result<LinearisedLaw> {
        match &self.contact {
            SteadyContact::LowSpin(l) => l.linearise(
                freq_hz,
                self.model.contact.linearisation,
                &self.model.contact.transient,
            ),
            SteadyContact::HighSpin { law, .. } => Ok(*law),
        }
    }

    /// Responses at `freq_hz` to the inputs, given the rail receptance at that frequency.
    pub fn solve(
        &self,
        rail: &RailReceptance,
        inputs: &[Input],
    ) -> Result<Vec<single_point::Response>> {
        let law = self.law(rail.freq_hz)?;
        self.system
            .solve(rail.freq_hz, &rail.reference_matrix(), &law, inputs)
    }

    /// Responses to a fixed number of inputs at the receptance's frequency, without
    /// allocation (the fast path; equal to [`SinglePointCase::solve`]).
    pub fn solve_n<const M: usize>(
        &self,
        rail: &RailReceptance,
        inputs: &[Input; M],
    ) -> Result<[single_point::Response; M]> {
        let law = self.law(rail.freq_hz)?;
        self.system.solve_n(
            &self.maps,
            rail.freq_hz,
            &rail.reference_matrix(),
            &law,
            inputs,
        )
    }

    /// The deck's Δ and ψ as separate inputs: [(Δ, 0), (0, ψ)].
    pub fn deck_inputs(&self) -> [Input; 2] {
        let r = &self.model.ripple;
        [
            Input {
                displacement_m: Complex64::new(r.displacement_m, 0.0),
                rotation_rad: Complex64::new(0.0, 0.0),
            },
            Input {
                displacement_m: Complex64::new(0.0, 0.0),
                rotation_rad: Complex64::new(r.rotation_rad, 0.0),
            },
        ]
    }
}

/// A two-point case.
#[derive(Debug, Clone)]
pub struct TwoPointCase {
    /// The model it was built from.
    pub model: Model,
    /// The two contacts (geometry, Hertz circles, laws, steady forces).
    pub contact: TwoPointContact,
    /// The loop's frequency-independent constants.
    pub system: TwoPointLoop,
}

impl TwoPointCase {
    /// Build for `model`.
    pub fn new(model: &Model) -> Result<Self> {
        let contact = TwoPointContact::new(model)?;
        let points = [0, 1].map(|i| {
            let p = &contact.points[i];
            Point {
                y_m: p.y_m,
                alpha_rad: p.location_rad,
                load_n: p.law.hertz.load_n,
                hertz_stiffness_n_per_m: p.law.hertz.stiffness_n_per_m,
                steady: p.law.steady,
                creepage: [p.law.creepages.longitudinal, p.law.creepages.lateral],
            }
        });
        Ok(TwoPointCase {
            model: *model,
            system: TwoPointLoop {
                points,
                profile_radius_m: model.rail.profile_radius_m,
                speed_m_s: model.operating.speed_m_s,
            },
            contact,
        })
    }

    /// The linearised laws of A and B at `freq_hz`.
    pub fn laws(&self, freq_hz: f64) -> Result<[LinearisedLaw; 2]> {
        self.contact.linearise(
            freq_hz,
            self.model.contact.linearisation,
            &self.model.contact.transient,
        )
    }

    /// Ripple heights (Δ_A, Δ_B) from a single-point-style input (Δ at the AB midpoint, ψ):
    /// Δ_i = Δ + ψ (y_i − y_mid) (conventions.md §4; Part 2 §2.2.1).
    pub fn point_inputs(&self, delta_m: Complex64, psi_rad: Complex64) -> [Complex64; 2] {
        let ymid = 0.5 * (self.system.points[0].y_m + self.system.points[1].y_m);
        [0, 1].map(|i| delta_m + psi_rad * (self.system.points[i].y_m - ymid))
    }

    /// Responses at the receptance's frequency to each (Δ_A, Δ_B).
    pub fn solve(
        &self,
        rail: &RailReceptance,
        inputs: &[[Complex64; 2]],
    ) -> Result<Vec<two_point::Response>> {
        let laws = self.laws(rail.freq_hz)?;
        self.system
            .solve(rail.freq_hz, &rail.reference_matrix(), &laws, inputs)
    }

    /// The wear matrix P_ij = W′_i for unit Δ_j (W/m) and its modes (Part 2 eqs 3–5).
    pub fn wear(&self, rail: &RailReceptance) -> Result<([[Complex64; 2]; 2], WearModes)> {
        let one = Complex64::new(1.0, 0.0);
        let zero = Complex64::new(0.0, 0.0);
        let laws = self.laws(rail.freq_hz)?;
        let r = self.system.solve_n(
            rail.freq_hz,
            &rail.reference_matrix(),
            &laws,
            &[[one, zero], [zero, one]],
        )?;
        let p = [[r[0].w_w[0], r[1].w_w[0]], [r[0].w_w[1], r[1].w_w[1]]];
        Ok((p, wear_modes(p)))
    }
}
