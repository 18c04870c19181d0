//! Issue 11: Part 2's speed claim with the moving load, and Part 2 §4's argument on the
//! discrete supports, as evaluated records beside Part 2's (which are unchanged):
//!
//! - **M23**: C23's "P′ +15 % from 100 to 200 km/h" with the moving-load receptance
//!   (`docs/model/moving_load.md` §4; C23's own record stays the stationary load);
//! - **S1**: does the growth band move with the support spacing (0.5, 0.6, 0.7 m)? Part 2 §4:
//!   "a rail model with discrete supports … so that the 'pinned-pinned' anti-resonances are
//!   included … a predicted critical dependence on these anti-resonance frequencies would not
//!   help to explain the situation in Vancouver, where the corrugation wavelength was
//!   observed to be independent of support spacing";
//! - **S2**: does it move with speed (100 → 200 km/h)?
//!
//! The growth band is where the bay average of Re W′ (`discrete_support.md` §10, quasi-static
//! passage) is negative, on the discrete track with the rigid wheelset; its upper edge is the
//! highest frequency at which the bay average crosses zero from below (linear
//! interpolation between grid points).

use wheelrail::case::{Case, ContactModel};
use wheelrail::params::{Model, SupportLayout, WheelModel};
use wheelrail::track::layout::RailTrack;
use wheelrail::wheel::RigidWheelset;
use wheelrail::Result;

use crate::claim::criterion::{at_least, at_most, between, ratio};
use crate::claim::{Claim, Evaluated, Evaluation, How, PassText};
use crate::ctx::{log_grid, median, reference, Ctx};
use crate::fmt::pct;
use crate::Numbers;

/// Part 2's "+15 %": the band of C23's own record (contact.md check 23).
const P_RISE: (f64, f64) = (1.10, 1.20);

/// The moving-load C23 (`moving_load.md` §4–5).
pub(crate) const M23: Claim = Claim {
    id: "M23",
    claim: "V 100 → 200 km/h with the moving-load receptance (support.moving_load = true): P′ +15 % at all frequencies",
    paper: "P′ +15 % (§2.1.7)",
    preset: "reference κH=1 with support.moving_load = true, fixed and rigid wheel, low and high spin, combined input",
    how: How::Compute(Evaluation {
        evaluate: m23,
        method: "p_ratio_median_{law}_{wheel} = the median over 20–2500 Hz (300 log points) of |P′(200 km/h)| / |P′(100 km/h)|, the convected receptance at each speed (moving_load.md §1); _max_dev the largest |ratio − 1|; stat_ the same with the stationary receptance (C23)",
        variants: &[],
        criteria: &[between("p_ratio_median_{e}", P_RISE.0, P_RISE.1)
            .each(&["low_fixed", "high_fixed", "low_rigid", "high_rigid"])
            .given("contact.md check 23")],
        pass: PassText::Met("the convected receptance raises P′ as Part 2 found"),
        fail: crate::claim::UNDIAGNOSED,
        deviation: Some("the moving load does not give +15 %: the convected receptance changes |H33| by a few % only near the support resonance (≈ 90–230 Hz) and by < 0.3 % above 300 Hz (moving_load.md §5), so P′ moves by {p_text}; the speed dependence Part 2 reports is not from the rail's moving-load receptance"),
        behaviour: &[
            between("p_ratio_median_{e}", 0.98, 1.02).each(&[
                "low_fixed",
                "high_fixed",
                "low_rigid",
                "high_rigid",
            ]),
            at_most("p_ratio_max_dev_{e}", 0.15).each(&[
                "low_fixed",
                "high_fixed",
                "low_rigid",
                "high_rigid",
            ]),
        ],
        reproduced_by: &[],
    }),
};

/// The deck of the discrete-support checks: the reference, discrete supports at `spacing_m`,
/// the rigid 920 mm coach wheelset (`wheel.md` §3) at speed `speed_m_s`.
pub(crate) fn discrete_rigid(spacing_m: f64, speed_m_s: f64) -> Model {
    let mut m = reference();
    m.layout.support = SupportLayout::Discrete;
    m.layout.spacing_m = spacing_m;
    m.operating.speed_m_s = speed_m_s;
    let mut rigid = RigidWheelset::coach_920mm();
    rigid.rolling_radius_m = m.wheel.radius_m;
    m.wheel_model = WheelModel::Rigid(rigid);
    m
}

fn m23(ctx: &Ctx) -> Result<Evaluated> {
    let mut n = Numbers::default();
    let f = ctx.grid();
    let v1 = reference().operating.speed_m_s;
    let mut parts = Vec::new();
    let mut medians = Vec::new();
    for (wname, rigid) in [("fixed", false), ("rigid", true)] {
        for (lname, which) in [
            ("low", ContactModel::LowSpin),
            ("high", ContactModel::HighSpin),
        ] {
            for (moving, prefix) in [(true, ""), (false, "stat_")] {
                let p_at = |v: f64| -> Result<Vec<f64>> {
                    let mut m = if rigid {
                        let mut m = discrete_rigid(0.6, v);
                        m.layout.support = SupportLayout::Continuous;
                        m
                    } else {
                        let mut m = reference();
                        m.operating.speed_m_s = v;
                        m
                    };
                    m.layout.moving_load = moving;
                    let case = Case::new(&m, which)?;
                    let rail = RailTrack::new(&m)?;
                    Ok(case
                        .sweep_rail(&rail, f)?
                        .iter()
                        .map(|[d, p]| match (d, p) {
                            (
                                wheelrail::case::Response::Single(d),
                                wheelrail::case::Response::Single(p),
                            ) => (d.p_n() + p.p_n()).norm(),
                            _ => f64::NAN,
                        })
                        .collect())
                };
                let a = p_at(v1)?;
                let b = p_at(2.0 * v1)?;
                let r: Vec<f64> = a.iter().zip(&b).map(|(x, y)| y / x).collect();
                let med = n.put(
                    format!("{prefix}p_ratio_median_{lname}_{wname}"),
                    median(&r),
                );
                let dev = n.put(
                    format!("{prefix}p_ratio_max_dev_{lname}_{wname}"),
                    r.iter().map(|x| (x - 1.0).abs()).fold(0.0, f64::max),
                );
                if moving {
                    medians.push(med);
                    parts.push(format!(
                        "{lname} spin, {wname} wheel ×{med:.3} (max |Δ| {})",
                        pct(dev)
                    ));
                }
            }
        }
    }
    let lo = medians.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = medians.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Ok(n.done(format!(
        "P′ median ratio 200/100 km/h: {}",
        parts.join("; ")
    ))
    .word("p_text", format!("×{lo:.3}–×{hi:.3} (median)")))
}

/// The spacings of S1 (m).
pub(crate) const SPACINGS_M: [f64; 3] = [0.5, 0.6, 0.7];
/// The positions per bay of the bay average (0:L:N, the periodic trapezoid rule).
pub(crate) const BAY_POSITIONS: usize = 7;
/// The grid of the band checks: 100–2500 Hz, 240 log points (Hz).
const BAND_GRID: (f64, f64, usize) = (100.0, 2500.0, 240);

/// The bay average of Re W′ (W) of `m` with contact model `which` on `freqs` (Hz), over
/// [`BAY_POSITIONS`] positions 0:L:N.
pub(crate) fn bay_re_w(m: &Model, which: ContactModel, freqs: &[f64]) -> Result<Vec<f64>> {
    let l = m.layout.spacing_m;
    let xs: Vec<f64> = (0..BAY_POSITIONS)
        .map(|i| l * i as f64 / (BAY_POSITIONS - 1) as f64)
        .collect();
    Case::new(m, which)?.bay_average_re_w_w(&RailTrack::new(m)?, freqs, &xs)
}

/// The upper edge of the growth band (Hz): the highest frequency where `w` crosses zero
/// from negative (below) to positive (above), linearly interpolated; NaN if none.
pub(crate) fn upper_edge_hz(f: &[f64], w: &[f64]) -> f64 {
    let mut edge = f64::NAN;
    for i in 1..f.len() {
        if w[i - 1] < 0.0 && w[i] >= 0.0 {
            edge = f[i - 1] + (f[i] - f[i - 1]) * (-w[i - 1]) / (w[i] - w[i - 1]);
        }
    }
    edge
}

/// The fraction of `w` that is negative (grows).
fn growing(w: &[f64]) -> f64 {
    w.iter().filter(|x| **x < 0.0).count() as f64 / w.len() as f64
}

pub(crate) const S1: Claim = Claim {
    id: "S1",
    claim: "Discrete supports (Part 2 §4): the growth band depends critically on the pinned–pinned anti-resonance, i.e. it moves with the support spacing 0.5 / 0.6 / 0.7 m",
    paper: "a critical dependence on the pinned–pinned frequencies is expected (§4); Vancouver: wavelength independent of spacing",
    preset: "reference κH=1, discrete supports, rigid 920 mm wheelset, 100 km/h, high spin (low spin for the growth fractions), bay average over 0:L:7",
    how: How::Compute(Evaluation {
        evaluate: s1,
        method: "edge_hz_L{0p5,0p6,0p7} = the upper edge of the band where the bay average of Re W′ < 0 (100–2500 Hz, 240 log points, linear interpolation of the zero crossing; discrete_support.md §10); pp_hz_L… the vertical pinned–pinned frequency (§8); 'moves' = the edge at 0.5 m at least 1.2 × that at 0.7 m (the pinned–pinned frequency moves ×1.8)",
        variants: &[],
        criteria: &[ratio("edge_hz_L0p5", "edge_hz_L0p7", 1.2, 10.0)],
        pass: PassText::Met("the growth band follows the pinned–pinned frequency"),
        fail: crate::claim::UNDIAGNOSED,
        deviation: Some("the band does not move: its upper edge is {edges} at 0.5/0.6/0.7 m while the vertical pinned–pinned frequency is {pps}; the edge is the continuous track's ({cont}), set by the contact loop, not by the anti-resonance — as the Vancouver observation (wavelength independent of spacing) requires"),
        behaviour: &[
            ratio("edge_hz_L0p5", "edge_hz_L0p7", 0.95, 1.05),
            ratio("edge_hz_L0p6", "edge_hz_L0p7", 0.95, 1.05),
            ratio("pp_hz_L0p5", "pp_hz_L0p7", 1.5, 2.0),
            ratio("edge_hz_L0p6", "edge_hz_continuous", 0.97, 1.03),
        ],
        reproduced_by: &[],
    }),
};

fn key(l: f64) -> String {
    format!("L{}", format!("{l:.1}").replace('.', "p"))
}

fn s1(_ctx: &Ctx) -> Result<Evaluated> {
    let mut n = Numbers::default();
    let f = log_grid(BAND_GRID.0, BAND_GRID.1, BAND_GRID.2);
    let v = reference().operating.speed_m_s;
    let (mut edges, mut pps, mut fr) = (Vec::new(), Vec::new(), Vec::new());
    for l in SPACINGS_M {
        let m = discrete_rigid(l, v);
        let w = bay_re_w(&m, ContactModel::HighSpin, &f)?;
        let e = n.put(format!("edge_hz_{}", key(l)), upper_edge_hz(&f, &w));
        let pp = wheelrail::track::layout::pinned_pinned_hz(&m)?;
        let p = n.put(format!("pp_hz_{}", key(l)), pp.vertical_hz);
        let wl = bay_re_w(&m, ContactModel::LowSpin, &f)?;
        let g = n.put(format!("low_growing_fraction_{}", key(l)), growing(&wl));
        edges.push(format!("{e:.0}"));
        pps.push(format!("{p:.0}"));
        fr.push(format!("{:.0} %", 100.0 * g));
    }
    // the same edge on the continuous track with the same wheel (no bay average needed)
    let mut mc = discrete_rigid(0.6, v);
    mc.layout.support = SupportLayout::Continuous;
    let wc: Vec<f64> = Case::new(&mc, ContactModel::HighSpin)?
        .sweep_rail(&RailTrack::new(&mc)?, &f)?
        .iter()
        .map(|[d, p]| (d.w_w() + p.w_w()).re)
        .collect();
    let ec = n.put("edge_hz_continuous", upper_edge_hz(&f, &wc));
    Ok(n.done(format!(
        "high spin: growth-band upper edge {} Hz at L = 0.5/0.6/0.7 m (pinned–pinned {} Hz; continuous track {ec:.0} Hz); low spin grows on {} of 100–2500 Hz",
        edges.join("/"),
        pps.join("/"),
        fr.join("/")
    ))
    .word("edges", format!("{} Hz", edges.join("/")))
    .word("pps", format!("{} Hz", pps.join("/")))
    .word("cont", format!("{ec:.0} Hz")))
}

pub(crate) const S2: Claim = Claim {
    id: "S2",
    claim: "Discrete supports: the growth band stays at the same frequency when the speed doubles (100 → 200 km/h), i.e. its wavelength doubles",
    paper: "§4: a fixed-frequency (pinned–pinned) mechanism; Vancouver's fixed wavelength would need the band to move ×2",
    preset: "reference κH=1, discrete supports 0.6 m, rigid 920 mm wheelset, high spin, bay average over 0:L:7",
    how: How::Compute(Evaluation {
        evaluate: s2,
        method: "edge_hz_V{100,200} = the upper edge of the growth band (as S1) at 27.8 and 55.6 m/s (quasi-static passage: speed enters through the creepages and the transient factor); 'the same frequency' = within 5 %",
        variants: &[],
        criteria: &[ratio("edge_hz_V200", "edge_hz_V100", 0.95, 1.05)],
        pass: PassText::Met("a fixed-frequency band: the growth band of the discrete track does not follow the speed, so its wavelength grows with V"),
        fail: "the growth band moves with speed",
        deviation: None,
        behaviour: &[at_least("edge_hz_V100", 500.0), at_least("edge_hz_V200", 500.0)],
        reproduced_by: &[],
    }),
};

fn s2(_ctx: &Ctx) -> Result<Evaluated> {
    let mut n = Numbers::default();
    let f = log_grid(BAND_GRID.0, BAND_GRID.1, BAND_GRID.2);
    let v = reference().operating.speed_m_s;
    let mut txt = Vec::new();
    for (name, speed) in [("V100", v), ("V200", 2.0 * v)] {
        let m = discrete_rigid(0.6, speed);
        let w = bay_re_w(&m, ContactModel::HighSpin, &f)?;
        let e = n.put(format!("edge_hz_{name}"), upper_edge_hz(&f, &w));
        let wl = speed / e;
        n.put(format!("edge_wavelength_{name}_mm"), 1e3 * wl);
        txt.push(format!("{e:.0} Hz ({:.0} mm)", 1e3 * wl));
    }
    Ok(n.done(format!(
        "growth-band upper edge at 100/200 km/h: {}",
        txt.join(" / ")
    )))
}

/// The records of this group, in order.
pub(crate) const CLAIMS: &[Claim] = &[M23, S1, S2];
