//! Computations behind the commands, as library functions returning structured results,
//! shared by the command line, sweeps and the Python bindings (one place per output).

use std::collections::BTreeMap;

use serde_json::json;
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::contact::{LinearisedLaw, SteadyForces};
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::coupling::single_point::idx;
use wheelrail::geometry::hertz::Hertz;
use wheelrail::geometry::ConformalGeometry;
use wheelrail::stability::{self, CausalReference, StabilityReport};
use wheelrail::track::receptance::Track;
use wheelrail::wear::Verdict;
use wheelrail::wear::{track_modes, WearModes};
use wheelrail::{Complex64, Model, Result};

use crate::{Deck, DeckError};

/// A complex number as a JSON `[re, im]` pair.
pub fn cpair(z: Complex64) -> serde_json::Value {
    json!([z.re, z.im])
}

/// A list of complex numbers as `[[re, im], ...]`.
pub fn clist(zs: &[Complex64]) -> serde_json::Value {
    serde_json::Value::Array(zs.iter().map(|z| cpair(*z)).collect())
}

/// An error of an output function: bad input (a deck value) or a failed computation.
#[derive(Debug)]
pub enum OutputError {
    /// A deck override was refused.
    Deck(DeckError),
    /// The computation failed.
    Model(wheelrail::Error),
}

impl From<DeckError> for OutputError {
    fn from(e: DeckError) -> Self {
        OutputError::Deck(e)
    }
}

impl From<wheelrail::Error> for OutputError {
    fn from(e: wheelrail::Error) -> Self {
        OutputError::Model(e)
    }
}

impl std::fmt::Display for OutputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OutputError::Deck(e) => write!(f, "{e}"),
            OutputError::Model(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for OutputError {}

/// Named complex series for one input.
pub type Series = BTreeMap<&'static str, Vec<Complex64>>;

/// The response of a model over a grid: the Δ-only and ψ-only responses and their sum.
pub struct ResponseSet {
    /// Frequencies (Hz).
    pub freqs: Vec<f64>,
    /// Response to (Δ, 0).
    pub displacement: Series,
    /// Response to (0, ψ).
    pub rotation: Series,
    /// Steady state (JSON object).
    pub steady: serde_json::Value,
}

impl ResponseSet {
    /// The superposed response to (Δ, ψ).
    pub fn combined(&self) -> Series {
        self.displacement
            .iter()
            .map(|(k, v)| {
                let r = &self.rotation[k];
                (*k, v.iter().zip(r.iter()).map(|(a, b)| a + b).collect())
            })
            .collect()
    }
}

fn push(s: &mut Series, k: &'static str, v: Complex64) {
    s.entry(k).or_default().push(v);
}

/// The forced response of `model` with contact model `which` on `freqs`.
pub fn compute(model: &Model, which: ContactModel, freqs: &[f64]) -> Result<ResponseSet> {
    let track = Track::new(model)?;
    let mut d = Series::new();
    let mut r = Series::new();
    let steady = match which {
        ContactModel::TwoPoint => {
            let case = TwoPointCase::new(model)?;
            let rp = &model.ripple;
            let zero = Complex64::new(0.0, 0.0);
            let ind = case.point_inputs(Complex64::new(rp.displacement_m, 0.0), zero);
            let inr = case.point_inputs(zero, Complex64::new(rp.rotation_rad, 0.0));
            for rail in track.sweep(freqs)? {
                let out = case.solve(&rail, &[ind, inr])?;
                for (s, o) in [(&mut d, &out[0]), (&mut r, &out[1])] {
                    let x = o.x;
                    for (k, i) in [
                        ("w2_m", 0),
                        ("w3_m", 1),
                        ("phi_rad", 2),
                        ("pa_n", 3),
                        ("pb_n", 4),
                        ("qxa_n", 5),
                        ("qya_n", 6),
                        ("qxb_n", 7),
                        ("qyb_n", 8),
                    ] {
                        push(s, k, x[i]);
                    }
                    push(s, "xi_ya", o.xi_y[0]);
                    push(s, "xi_yb", o.xi_y[1]);
                    push(s, "t_n", o.rail_load[0]);
                    push(s, "n_n", o.rail_load[1]);
                    push(s, "m_nm", o.rail_load[2]);
                    push(s, "wa_w", o.w_w[0]);
                    push(s, "wb_w", o.w_w[1]);
                    push(s, "w_w", o.w_w[0] + o.w_w[1]);
                }
            }
            let pts = &case.contact.points;
            json!({
                "a": {"y_m": pts[0].y_m, "xi_x0": pts[0].law.creepages.longitudinal,
                      "qx0_n": pts[0].law.steady.qx0_n, "qy0_n": pts[0].law.steady.qy0_n, "w0_w": pts[0].law.steady.w0_w,
                      "hertz_stiffness_n_per_m": pts[0].law.hertz.stiffness_n_per_m},
                "b": {"y_m": pts[1].y_m, "xi_x0": pts[1].law.creepages.longitudinal,
                      "qx0_n": pts[1].law.steady.qx0_n, "qy0_n": pts[1].law.steady.qy0_n, "w0_w": pts[1].law.steady.w0_w,
                      "hertz_stiffness_n_per_m": pts[1].law.hertz.stiffness_n_per_m},
                "w0_w": pts[0].law.steady.w0_w + pts[1].law.steady.w0_w,
                "delta_a_m": case.point_inputs(Complex64::new(rp.displacement_m, 0.0), Complex64::new(rp.rotation_rad, 0.0))[0].re,
                "delta_b_m": case.point_inputs(Complex64::new(rp.displacement_m, 0.0), Complex64::new(rp.rotation_rad, 0.0))[1].re,
            })
        }
        _ => {
            let case = SinglePointCase::new(model, which)?;
            let inputs = case.deck_inputs();
            for rail in track.sweep(freqs)? {
                let out = case.solve_n(&rail, &inputs)?;
                for (s, o) in [(&mut d, &out[0]), (&mut r, &out[1])] {
                    let x = o.x;
                    push(s, "w2_m", x[idx::W2]);
                    push(s, "w3_m", x[idx::W3]);
                    push(s, "phi_rad", x[idx::PHI]);
                    push(s, "theta_rad", x[idx::THETA]);
                    push(s, "p_n", x[idx::P]);
                    push(s, "qx_n", x[idx::QX]);
                    push(s, "qy_n", x[idx::QY]);
                    push(s, "mz_nm", x[idx::MZ]);
                    push(s, "r_theta_m", o.r_theta_m);
                    push(s, "xi_x", o.creepage[0]);
                    push(s, "xi_y", o.creepage[1]);
                    push(s, "xi_s", o.creepage[2]);
                    push(s, "t_n", o.rail_load[0]);
                    push(s, "n_n", o.rail_load[1]);
                    push(s, "m_nm", o.rail_load[2]);
                    for (k, w) in [
                        "w_term_qx0_xix",
                        "w_term_qx_xix0",
                        "w_term_qy0_xiy",
                        "w_term_qy_xiy0",
                        "w_term_mz0_xis",
                        "w_term_mz_xis0",
                    ]
                    .iter()
                    .zip(o.w_terms.iter())
                    {
                        push(s, k, *w);
                    }
                    push(s, "w_w", o.w_w);
                }
            }
            json!({
                "qx0_n": case.steady.qx0_n,
                "qy0_n": case.steady.qy0_n,
                "mz0_nm": case.steady.mz0_nm,
                "w0_w": case.steady.w0_w,
                "a_m": case.hertz.a_m,
                "b_m": case.hertz.b_m,
                "hertz_stiffness_n_per_m": case.hertz.stiffness_n_per_m,
                "spin_per_m": case.geometry.spin_per_m,
            })
        }
    };
    Ok(ResponseSet {
        freqs: freqs.to_vec(),
        displacement: d,
        rotation: r,
        steady,
    })
}

/// A 2×2 wear matrix P_ij (W/m).
pub type WearMatrix = [[Complex64; 2]; 2];

/// Wear matrices and tracked modes over `freqs`.
pub fn wear_modes(model: &Model, freqs: &[f64]) -> Result<(Vec<WearMatrix>, Vec<WearModes>)> {
    let track = Track::new(model)?;
    let case = TwoPointCase::new(model)?;
    let mut ps = Vec::with_capacity(freqs.len());
    let mut ms = Vec::with_capacity(freqs.len());
    for rail in track.sweep(freqs)? {
        let (p, m) = case.wear(&rail)?;
        ps.push(p);
        ms.push(m);
    }
    track_modes(&mut ms);
    Ok((ps, ms))
}

/// The rows of one sweep case: every combined-response quantity of `model` with contact
/// model `which` on `freqs`, in a deterministic order (quantity name, then frequency),
/// optionally restricted to `quantities`. This is the pure `solve_case` of a sweep.
pub fn sweep_rows(
    case_index: usize,
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    quantities: &[String],
) -> Result<Vec<crate::sweep::Row>> {
    let set = compute(model, which, freqs)?;
    let comb = set.combined();
    let mut rows = Vec::new();
    for (q, v) in &comb {
        if !quantities.is_empty() && !quantities.iter().any(|x| x == q) {
            continue;
        }
        for (f, z) in freqs.iter().zip(v.iter()) {
            rows.push(crate::sweep::Row::new(case_index, *f, *q, z.re, z.im));
        }
    }
    Ok(rows)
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
    pub fn new(m: &Model) -> Result<Self> {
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

/// `wheelrail receptance --json`: H22 (m/N), H33 (m/N), H44 (rad/(N m)), H24 (m/(N m)) as
/// `[re, im]` lists over `freqs`, with the calibration and cut-ons.
pub fn receptance_json(model: &Model, freqs: &[f64]) -> Result<serde_json::Value> {
    let track = Track::new(model)?;
    let rs = track.sweep(freqs)?;
    let pick =
        |f: fn(&wheelrail::track::receptance::RailReceptance) -> Complex64| -> Vec<Complex64> {
            rs.iter().map(f).collect()
        };
    Ok(json!({
        "frequency_hz": freqs,
        "H22": clist(&pick(|r| r.h22)),
        "H33": clist(&pick(|r| r.h33)),
        "H44": clist(&pick(|r| r.h44)),
        "H24": clist(&pick(|r| r.h24)),
        "units": {"H22": "m/N", "H33": "m/N", "H44": "rad/(N m)", "H24": "m/(N m)"},
        "web_stiffness_factor": track.web_factor(),
        "lateral_cut_on_hz": track.lateral_cut_on_frequencies_hz(),
        "vertical_cut_on_hz": track.vertical_cut_on_frequencies_hz(),
    }))
}

/// The JSON object of one contact: steady forces, S (rows Qx, Qy, Mz; columns ξx, ξy, ξs)
/// and the load term, complex numbers as [re, im].
pub fn law_json(steady: &SteadyForces, law: &LinearisedLaw) -> serde_json::Value {
    let s: Vec<serde_json::Value> = law
        .s_matrix
        .iter()
        .map(|row| serde_json::Value::Array(row.iter().map(|z| cpair(*z)).collect()))
        .collect();
    json!({
        "qx0_n": steady.qx0_n,
        "qy0_n": steady.qy0_n,
        "mz0_nm": steady.mz0_nm,
        "w0_w": steady.w0_w,
        "s_matrix": s,
        "s_matrix_units": [["N", "N", "N m"], ["N", "N", "N m"], ["N m", "N m", "N m^2"]],
        "load_term": law.load_term.iter().map(|z| cpair(*z)).collect::<Vec<_>>(),
        "load_term_units": ["-", "-", "m"],
    })
}

/// `wheelrail creep --json`: steady forces, W0 and the linearised law at `freq_hz` for a
/// single-point model, or per point (`a`, `b`) for the two-point model.
pub fn creep_json(model: &Model, which: ContactModel, freq_hz: f64) -> Result<serde_json::Value> {
    Ok(match which {
        ContactModel::TwoPoint => {
            let case = TwoPointCase::new(model)?;
            let laws = case.laws(freq_hz)?;
            let pts = &case.contact.points;
            let mut a = law_json(&pts[0].law.steady, &laws[0]);
            let mut b = law_json(&pts[1].law.steady, &laws[1]);
            for (v, p) in [(&mut a, &pts[0]), (&mut b, &pts[1])] {
                if let Some(o) = v.as_object_mut() {
                    o.insert("y_m".into(), json!(p.y_m));
                    o.insert("xi_x0".into(), json!(p.law.creepages.longitudinal));
                    o.insert("xi_y0".into(), json!(p.law.creepages.lateral));
                    o.insert(
                        "hertz_stiffness_n_per_m".into(),
                        json!(p.law.hertz.stiffness_n_per_m),
                    );
                }
            }
            let total_w0 = pts[0].law.steady.w0_w + pts[1].law.steady.w0_w;
            json!({"model": which.name(), "freq_hz": freq_hz, "a": a, "b": b, "w0_w": total_w0})
        }
        _ => {
            let case = SinglePointCase::new(model, which)?;
            let law = case.law(freq_hz)?;
            let mut v = law_json(&case.steady, &law);
            if let Some(o) = v.as_object_mut() {
                o.insert("model".into(), json!(which.name()));
                o.insert("freq_hz".into(), json!(freq_hz));
            }
            v
        }
    })
}

fn series_json(s: &Series) -> serde_json::Value {
    serde_json::Value::Object(s.iter().map(|(k, v)| (k.to_string(), clist(v))).collect())
}

fn verdicts(w: &[Complex64]) -> Vec<&'static str> {
    w.iter().map(|z| Verdict::of(*z).name()).collect()
}

/// The unit of each response quantity (SI; "-" for dimensionless). Names carry their
/// unit as a suffix (`_n`, `_m`, `_rad`, `_nm`, `_w`); the exceptions are the creepages
/// (`xi_x`, `xi_y`, `xi_ya`, `xi_yb` dimensionless, `xi_s` in 1/m) and the six W′ terms
/// `w_term_*` (W).
pub fn quantity_unit(name: &str) -> &'static str {
    match name {
        "xi_s" => "1/m",
        n if n.starts_with("xi_") => "-",
        n if n.starts_with("w_term_") => "W",
        n if n.ends_with("_nm") => "N m",
        n if n.ends_with("_n") => "N",
        n if n.ends_with("_rad") => "rad",
        n if n.ends_with("_m") => "m",
        n if n.ends_with("_w") => "W",
        _ => "-",
    }
}

fn units_of(s: &Series) -> serde_json::Value {
    serde_json::Value::Object(
        s.keys()
            .map(|k| (k.to_string(), json!(quantity_unit(k))))
            .collect(),
    )
}

/// `wheelrail response --json`: the resolved deck, the steady state, and the responses
/// to Δ alone, ψ alone and both (their sum), with the Frederick–Valdivia verdicts.
pub fn response_json(
    deck: &Deck,
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
) -> Result<serde_json::Value> {
    let set = compute(model, which, freqs)?;
    let comb = set.combined();
    Ok(json!({
        "model": which.name(),
        "deck": deck.to_json(),
        "steady": set.steady,
        "frequency_hz": set.freqs,
        "input": {"displacement_m": model.ripple.displacement_m, "rotation_rad": model.ripple.rotation_rad,
                  "phase_reference": "amplitudes are complex relative to the input: the displacement response to Delta, the rotation response to psi; Delta and psi are in phase, so the combined response is their sum"},
        "response": series_json(&comb),
        "response_displacement": series_json(&set.displacement),
        "response_rotation": series_json(&set.rotation),
        "units": units_of(&comb),
        "verdict": verdicts(&comb["w_w"]),
        "verdict_displacement": verdicts(&set.displacement["w_w"]),
        "verdict_rotation": verdicts(&set.rotation["w_w"]),
    }))
}

/// `wheelrail wear-modes --json`: eigenvalues (W/m) and eigenvector ratios of the
/// two-point wear matrix, tracked continuously, and the matrix itself.
pub fn wear_modes_json(model: &Model, freqs: &[f64]) -> Result<serde_json::Value> {
    let (ps, ms) = wear_modes(model, freqs)?;
    let col =
        |f: &dyn Fn(&WearModes) -> Complex64| -> Vec<Complex64> { ms.iter().map(f).collect() };
    let pij = |i: usize, j: usize| -> Vec<Complex64> { ps.iter().map(|p| p[i][j]).collect() };
    Ok(json!({
        "frequency_hz": freqs,
        "lambda1_w_per_m": clist(&col(&|m| m.eigenvalues[0])),
        "lambda2_w_per_m": clist(&col(&|m| m.eigenvalues[1])),
        "ratio1": clist(&col(&|m| m.ratios[0])),
        "ratio2": clist(&col(&|m| m.ratios[1])),
        "mode_names": ["displacement (ratio phase near 0 deg at the first frequency)", "rotation"],
        "p11_w_per_m": clist(&pij(0, 0)),
        "p12_w_per_m": clist(&pij(0, 1)),
        "p21_w_per_m": clist(&pij(1, 0)),
        "p22_w_per_m": clist(&pij(1, 1)),
    }))
}

/// Analyse one model.
pub fn analyse(model: &Model, which: ContactModel, f_max: f64) -> Result<StabilityReport> {
    let refs = CausalReference::default();
    Ok(match which {
        ContactModel::TwoPoint => stability::two_point(&TwoPointCase::new(model)?, &refs, f_max)?,
        _ => stability::single_point(&SinglePointCase::new(model, which)?, &refs, f_max)?,
    })
}

fn report_json(r: &StabilityReport) -> serde_json::Value {
    json!({
        "unstable_roots": r.unstable_roots,
        "rail_unstable_roots": r.rail_unstable_roots,
        "winding_turns": r.winding_turns,
        "margin": r.margin,
        "margin_freq_hz": r.margin_freq_hz,
        "max_freq_hz": r.max_freq_hz,
        "evaluations": r.evaluations,
        "stable": r.unstable_roots == 0,
    })
}

/// The built-in sweep: one-at-a-time variations about the deck (as --set overrides).
pub fn sweep_cases() -> Vec<Vec<String>> {
    let mut v: Vec<Vec<String>> = vec![vec![]];
    for k in [20.0, 21.0, 40.0, 51.0, 80.0, 100.0] {
        v.push(vec![format!("contact.conformity={k}")]);
    }
    for mag in [1.45e-3, 5e-3] {
        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            v.push(vec![
                format!("contact.creepage_longitudinal={}", sx * mag),
                format!("contact.creepage_lateral={}", sy * mag),
            ]);
        }
    }
    v.push(vec![
        "contact.creepage_longitudinal=0".into(),
        "contact.creepage_lateral=0".into(),
    ]);
    for speed in [13.9, 55.6] {
        v.push(vec![format!("contact.speed_m_s={speed}")]);
    }
    for mu in [0.2, 0.6] {
        v.push(vec![format!("contact.friction={mu}")]);
    }
    v
}

/// One stability case: the overrides applied to the deck, the model, its report.
pub type StabilityRow = (Vec<String>, ContactModel, StabilityReport);

/// Stability of the deck (and of the built-in sweep when `sweep`) for each model.
pub fn stability_rows(
    deck: &Deck,
    models: &[ContactModel],
    sweep: bool,
    f_max_hz: f64,
) -> std::result::Result<Vec<StabilityRow>, OutputError> {
    let cases: Vec<Vec<String>> = if sweep { sweep_cases() } else { vec![vec![]] };
    let mut rows = Vec::new();
    for sets in &cases {
        let mut d: Deck = deck.clone();
        for s in sets {
            d.apply_set(s)?;
        }
        let m = d.validate()?;
        for which in models {
            rows.push((sets.clone(), *which, analyse(&m, *which, f_max_hz)?));
        }
    }
    Ok(rows)
}

/// `wheelrail stability --json`.
pub fn stability_json(rows: &[StabilityRow]) -> serde_json::Value {
    let all_stable = rows.iter().all(|(_, _, r)| r.unstable_roots == 0);
    let v: Vec<serde_json::Value> = rows
        .iter()
        .map(|(sets, w, r)| {
            let mut o = report_json(r);
            if let Some(obj) = o.as_object_mut() {
                obj.insert("model".into(), json!(w.name()));
                obj.insert("overrides".into(), json!(sets));
            }
            o
        })
        .collect();
    json!({"all_stable": all_stable, "cases": v,
        "damping": "hysteretic loss factors replaced by Kelvin-Voigt dampers equal at 180 Hz (pads), 100 Hz (ballast), 1650 Hz (rail)"})
}
