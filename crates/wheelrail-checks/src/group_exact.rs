//! Issue 12: what the exact contact law and Kalker's non-steady factors do to Part 2's
//! verdicts (`docs/model/exact_law.md` §8). Not claims of Part 2: extension rows of the
//! claims table (ids X1, X2), evaluated after the 67 records and reported in their own
//! table; the 67 rows are unchanged.

use wheelrail::case::ContactModel;
use wheelrail::coupling::single_point::Response;
use wheelrail::params::Transient;
use wheelrail::wear::verdict::Verdict;
use wheelrail::Result;

use crate::claim::criterion::at_least;
use crate::claim::{Claim, Evaluated, Evaluation, How, PassText, SIGN_KEYS};
use crate::ctx::{reference, sign_label, signed, Ctx, SIGNS};
use crate::Numbers;

/// The extension records X1, X2, in order.
pub(crate) const CLAIMS: &[Claim] = &[X1, X2];

/// Share of the reference band's grid points with the same W′ verdict (chosen here: the
/// laws differ by 5–30 % in |W′|, so verdicts may flip only where Re W′ crosses the ±10°
/// band of [`Verdict::of`]).
const X1_AGREEMENT: f64 = 0.9;
/// As [`X1_AGREEMENT`] for the transient models (chosen here: Kalker's factors lag ≈ 5×
/// more at low κ, `exact_law.md` §3, so more phase change is expected).
const X2_AGREEMENT: f64 = 0.8;

const X1: Claim = Claim {
    id: "X1",
    claim: "Exact rolling contact (Kalker's 3-D theory, --model exact) in place of the high-spin law leaves the W′ verdict of the reference unchanged",
    paper: "(extension, issue 12) Part 2 uses the approximate high-spin law; no exact-law result",
    preset: "reference κH = 1, all four creepage signs, combined input, 20–2500 Hz (300 points); exact law on 40 cells, brush factors",
    how: How::Compute(Evaluation {
        evaluate: x1,
        method: "agree_high_spin = share of the grid points where Verdict::of(W′) (grows / decays / neutral within ±10°) of the exact law equals the high-spin law's; agree_low_spin likewise against the low-spin law (reported); tolerance chosen here",
        variants: &[],
        criteria: &[at_least("agree_high_spin_{e}", X1_AGREEMENT).each(SIGN_KEYS)],
        pass: PassText::Met("the exact law and the high-spin law agree on the verdict at ≥ 90 % of the band for every sign; the few changes are where Re W′ is near the neutral band"),
        fail: "the exact law changes the high-spin law's verdict over more than 10 % of the band for some creepage sign",
        deviation: None,
        behaviour: &[],
        reproduced_by: &[],
    }),
};

const X2: Claim = Claim {
    id: "X2",
    claim: "Kalker's exact non-steady factors (contact.transient = kalker) in place of the brush factors leave the W′ verdict of the exact law unchanged",
    paper: "(extension, issue 12) Part 2 uses the brush-model factors R_A, R_B",
    preset: "reference κH = 1, all four creepage signs, combined input, 20–2500 Hz (300 points); exact law on 40 cells; Kalker factors on 20 cells",
    how: How::Compute(Evaluation {
        evaluate: x2,
        method: "agree_kalker = share of the grid points where the exact law's verdict with Kalker's factors equals that with the brush factors; low_spin_agree_kalker likewise for the low-spin law (reported); max_w_ratio = largest |W′| with Kalker's factors over that with the brush factors (reported); tolerance chosen here",
        variants: &[],
        criteria: &[at_least("agree_kalker_{e}", X2_AGREEMENT).each(SIGN_KEYS)],
        pass: PassText::Met("the stronger lag of Kalker's factors changes |W′| (up to ≈ 2×) but the verdict at ≥ 80 % of the band for every sign"),
        fail: "Kalker's factors change the verdict over more than 20 % of the band for some creepage sign",
        deviation: None,
        behaviour: &[],
        reproduced_by: &[],
    }),
};

fn agreement(a: &[Response], b: &[Response]) -> f64 {
    let same = a
        .iter()
        .zip(b)
        .filter(|(x, y)| Verdict::of(x.w_w) == Verdict::of(y.w_w))
        .count();
    same as f64 / a.len().max(1) as f64
}

fn x1(ctx: &Ctx) -> Result<Evaluated> {
    let mut n = Numbers::default();
    let mut parts = Vec::new();
    for sg in SIGNS {
        let m = signed(&reference(), sg);
        let ex = ctx.sweep(&m, ContactModel::Exact)?;
        let hi = ctx.sweep(&m, ContactModel::HighSpin)?;
        let lo = ctx.sweep(&m, ContactModel::LowSpin)?;
        let l = sign_label(sg);
        let ah = n.put(format!("agree_high_spin_{l}"), agreement(&ex.c, &hi.c));
        let al = n.put(format!("agree_low_spin_{l}"), agreement(&ex.c, &lo.c));
        parts.push(format!(
            "{l}: same as high spin {:.0} %, as low spin {:.0} %",
            100.0 * ah,
            100.0 * al
        ));
    }
    Ok(n.done(parts.join("; ")))
}

fn x2(ctx: &Ctx) -> Result<Evaluated> {
    let mut n = Numbers::default();
    let mut parts = Vec::new();
    let kalker = Transient::Kalker { cells_per_axis: 20 };
    for sg in SIGNS {
        let m = signed(&reference(), sg);
        let mut mk = m;
        mk.contact.transient = kalker;
        let l = sign_label(sg);
        let ex = ctx.sweep(&m, ContactModel::Exact)?;
        let exk = ctx.sweep(&mk, ContactModel::Exact)?;
        let lo = ctx.sweep(&m, ContactModel::LowSpin)?;
        let lok = ctx.sweep(&mk, ContactModel::LowSpin)?;
        let a = n.put(format!("agree_kalker_{l}"), agreement(&ex.c, &exk.c));
        let al = n.put(
            format!("low_spin_agree_kalker_{l}"),
            agreement(&lo.c, &lok.c),
        );
        let max = |s: &[Response]| s.iter().map(|r| r.w_w.norm()).fold(0.0, f64::max);
        let ratio = n.put(format!("max_w_ratio_{l}"), max(&exk.c) / max(&ex.c));
        parts.push(format!(
            "{l}: exact {:.0} %, low spin {:.0} % same verdict; max |W′| × {ratio:.2}",
            100.0 * a,
            100.0 * al
        ));
    }
    Ok(n.done(parts.join("; ")))
}
