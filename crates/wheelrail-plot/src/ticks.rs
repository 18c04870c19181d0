//! Tick positions and engineering tick labels.
//!
//! Label conventions (chosen for readability at a glance on frequency-response
//! plots):
//!
//! * negative numbers use the typographic minus sign `−` (U+2212);
//! * values from 0.01 to below 1000 are plain decimals: `20`, `0.5`, `−90`;
//! * values from 1000 up use SI prefixes: `1k`, `2.5k`, `20k`, `1M` — never
//!   `m`/`µ`, which would read as units;
//! * smaller (or huge) values on log axes use powers of ten with superscripts:
//!   `10⁻⁹`, `2×10⁻⁹`;
//! * on linear axes whose ticks are all below 0.01 the labels are scaled by a
//!   common power of 1000 (`0.5`, `1`, `1.5` with exponent −3), which the
//!   renderer puts into the axis label's unit: `rθ (m)` becomes `rθ (10⁻³ m)`.

/// Relative tolerance used when deciding whether a tick lies inside a range.
const EPS: f64 = 1e-9;

/// The 1-2-5 step as (mantissa, decimal exponent).
fn nice_step_parts(span: f64, max_intervals: usize) -> (i64, i32) {
    let n = max_intervals.max(1) as f64;
    if !(span.is_finite() && span > 0.0) {
        return (1, 0);
    }
    let e = (span / n).log10().floor() as i32;
    for (m, de) in [(1, 0), (2, 0), (5, 0), (1, 1)] {
        let step = m as f64 * pow10(e + de);
        if span / step <= n * (1.0 + EPS) {
            return (m, e + de);
        }
    }
    (2, e + 1)
}

/// Smallest 1-2-5 step (1, 2 or 5 × 10ⁿ) that divides `span` into at most
/// `max_intervals` intervals. Returns 1 for a non-finite or non-positive span.
pub fn nice_step(span: f64, max_intervals: usize) -> f64 {
    let (m, e) = nice_step_parts(span, max_intervals);
    scaled(m, e)
}

/// `m × 10ᵉ`, correctly rounded (so 3 × 0.2 is exactly the double 0.6 and
/// 10³⁰⁷ the double nearest it): decimal parsing rounds once.
fn scaled(m: i64, e: i32) -> f64 {
    format!("{m}e{e}")
        .parse()
        .unwrap_or_else(|_| m as f64 * 10f64.powi(e))
}

/// Ticks at multiples of a 1-2-5 step inside `[lo, hi]`, at most about
/// `max_intervals + 1` of them. Zero is exactly `0.0` (never `−0`), and
/// every tick is the double nearest its decimal value.
pub fn linear_ticks(lo: f64, hi: f64, max_intervals: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi < lo {
        return Vec::new();
    }
    if !(hi - lo).is_finite() {
        return Vec::new();
    }
    let (m, e) = nice_step_parts(hi - lo, max_intervals);
    let step = scaled(m, e);
    let k0 = (lo / step - EPS).ceil() as i64;
    let k1 = (hi / step + EPS).floor() as i64;
    if k1.saturating_sub(k0) > 10 * max_intervals.max(1) as i64 + 10 {
        return Vec::new(); // cannot happen for a finite span; never loop for long
    }
    (k0..=k1)
        .map(|k| if k == 0 { 0.0 } else { scaled(k * m, e) })
        .collect()
}

/// `10ᵉ` as accurately as f64 allows (`1e-9` is the double nearest 10⁻⁹).
fn pow10(e: i32) -> f64 {
    scaled(1, e)
}

/// Ticks `m × 10ᵉ` inside `[lo, hi]` (both > 0) for each mantissa `m` and each
/// decade exponent `e` divisible by `stride`, in increasing order.
pub fn log_ticks(lo: f64, hi: f64, mantissas: &[u8], stride: i32) -> Vec<f64> {
    if !(lo > 0.0 && hi >= lo && hi.is_finite()) {
        return Vec::new();
    }
    let stride = stride.max(1);
    let e0 = lo.log10().floor() as i32 - 1;
    let e1 = hi.log10().ceil() as i32 + 1;
    let mut out = Vec::new();
    for e in e0..=e1 {
        if e.rem_euclid(stride) != 0 {
            continue;
        }
        for &m in mantissas {
            let m = i64::from(m);
            let v = scaled(m, e);
            if v >= lo * (1.0 - EPS) && v <= hi * (1.0 + EPS) {
                out.push(v);
            }
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

/// Candidate major-tick sets for a log axis over `[lo, hi]`, densest first:
/// 1-2-5 in every decade, every decade, every 2nd, 3rd, 5th, 10th … decade.
/// Sets with fewer than two ticks are left out; when none remains (a range
/// narrower than about half a decade) a linear 1-2-5 set is returned instead.
/// A renderer takes the first set whose labels do not collide.
pub fn log_tick_candidates(lo: f64, hi: f64) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    let push = |t: Vec<f64>, out: &mut Vec<Vec<f64>>| {
        if t.len() >= 2 && out.last() != Some(&t) {
            out.push(t);
        }
    };
    push(log_ticks(lo, hi, &[1, 2, 5], 1), &mut out);
    for stride in [1, 2, 3, 4, 5, 10, 20, 50, 100] {
        push(log_ticks(lo, hi, &[1], stride), &mut out);
    }
    if out.is_empty() {
        out.push(linear_ticks(lo, hi, 4));
    }
    out
}

/// Minor ticks of a log axis over `[lo, hi]`: 2…9 × 10ᵉ when the axis spans at
/// most eight decades, otherwise every decade; `major` ticks are left out.
pub fn log_minor_ticks(lo: f64, hi: f64, major: &[f64]) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo) {
        return Vec::new();
    }
    let decades = (hi / lo).log10();
    let all = if decades <= 8.0 {
        log_ticks(lo, hi, &[1, 2, 3, 4, 5, 6, 7, 8, 9], 1)
    } else {
        log_ticks(lo, hi, &[1], 1)
    };
    all.into_iter()
        .filter(|v| !major.iter().any(|m| (v / m - 1.0).abs() < 1e-6))
        .collect()
}

/// Smallest number of decimals (≤ 12) that represents every value exactly
/// (to 1e-6 of the last digit).
fn decimals_for(values: &[f64]) -> usize {
    (0..=12)
        .find(|&d| {
            let s = 10f64.powi(d as i32);
            values.iter().all(|v| {
                let x = v * s;
                (x - x.round()).abs() <= 1e-6 * x.abs().max(1.0)
            })
        })
        .unwrap_or(12)
}

/// Formats with `d` decimals, typographic minus, and no `−0`.
fn fixed(v: f64, d: usize) -> String {
    let s = format!("{:.*}", d, v);
    let is_zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if is_zero {
        return if d == 0 {
            "0".into()
        } else {
            format!("{:.*}", d, 0.0)
        };
    }
    match s.strip_prefix('-') {
        Some(rest) => format!("\u{2212}{rest}"),
        None => s,
    }
}

fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Superscript digits and minus for exponents: `-9` → `⁻⁹`.
pub fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

/// Decimal exponent of `a` (> 0), robust to `log10` rounding at powers of ten.
fn exponent(a: f64) -> i32 {
    let e = a.log10().floor() as i32;
    // log10(1000) may round to 2.9999…; correct by one either way
    if a >= pow10(e + 1) * (1.0 - 1e-12) {
        e + 1
    } else if a < pow10(e) * (1.0 - 1e-12) {
        e - 1
    } else {
        e
    }
}

/// Power-of-ten notation: `10⁻⁹`, `2×10⁻⁹`, `−5×10³`; mantissa to 3 significant
/// digits.
pub fn format_power(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v == 0.0 {
            "0".into()
        } else {
            "∞".into()
        };
    }
    let sign = if v < 0.0 { "\u{2212}" } else { "" };
    let a = v.abs();
    let mut e = exponent(a);
    let mut m = (a / pow10(e) * 100.0).round() / 100.0;
    if m >= 10.0 {
        m /= 10.0;
        e += 1;
    }
    if (m - 1.0).abs() < 1e-9 {
        format!("{sign}10{}", superscript(e))
    } else {
        let mant = trim_zeros(format!("{m:.2}"));
        format!("{sign}{mant}×10{}", superscript(e))
    }
}

/// Engineering label for a single value: plain decimal for 0.01 ≤ |v| < 1000,
/// SI prefix k, M, G, T, P for 1000 ≤ |v| < 10¹⁸ (`1k`, `2.5k`), powers of ten
/// otherwise (`10⁻⁹`). Up to 6 significant digits.
pub fn format_eng(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format_power(v);
    }
    let a = v.abs();
    if !(1e-2 * (1.0 - 1e-12)..1e18).contains(&a) {
        return format_power(v);
    }
    let p = if a >= 1e3 * (1.0 - 1e-12) {
        (exponent(a) / 3).min(5)
    } else {
        0
    };
    let prefix = ["", "k", "M", "G", "T", "P"][p as usize];
    let m = v / pow10(3 * p);
    // 6 significant digits at most
    let sig = 6 - (exponent(m.abs()) + 1);
    let m = {
        let s = pow10(sig.max(0));
        (m * s).round() / s
    };
    let d = decimals_for(&[m]).min(sig.max(0) as usize);
    format!("{}{prefix}", fixed(m, d))
}

/// Labels for log-axis ticks: [`format_eng`] when every tick lies in
/// 0.01 … 10¹⁸ (`20`, `500`, `1k`, `2k`), otherwise [`format_power`] for all of
/// them, so one axis never mixes `0.01` with `10⁻³`.
pub fn format_log(ticks: &[f64]) -> Vec<String> {
    let eng = ticks
        .iter()
        .all(|t| (1e-2 * (1.0 - 1e-12)..1e18).contains(&t.abs()));
    ticks
        .iter()
        .map(|&t| if eng { format_eng(t) } else { format_power(t) })
        .collect()
}

/// Labels for linear-axis ticks, plus a common power of ten `e` (a multiple
/// of 3, usually 0) by which the labels are scaled: the tick value is
/// `label × 10ᵉ`. Used when every tick is below 0.01 (or ≥ 10¹⁸) in magnitude.
/// Otherwise values ≥ 1000 take SI prefixes (`2k`, `1.5k`); all labels of an
/// axis share one number of decimals except prefixed ones, which drop
/// trailing zeros.
pub fn format_linear(ticks: &[f64]) -> (Vec<String>, i32) {
    let max = ticks
        .iter()
        .filter(|t| t.is_finite())
        .fold(0.0f64, |m, t| m.max(t.abs()));
    if max == 0.0 {
        return (ticks.iter().map(|_| "0".to_string()).collect(), 0);
    }
    if !(1e-2..1e18).contains(&max) {
        let e = 3 * exponent(max).div_euclid(3);
        let scaled: Vec<f64> = ticks.iter().map(|t| t / pow10(e)).collect();
        let d = decimals_for(&scaled);
        return (scaled.iter().map(|&v| fixed(v, d)).collect(), e);
    }
    let plain: Vec<f64> = ticks
        .iter()
        .copied()
        .filter(|t| t.abs() < 1e3 * (1.0 - 1e-12))
        .collect();
    let d_plain = decimals_for(&plain);
    let labels = ticks
        .iter()
        .map(|&t| {
            let a = t.abs();
            if a < 1e3 * (1.0 - 1e-12) {
                fixed(t, d_plain)
            } else {
                let p = (exponent(a) / 3).min(5);
                let m = t / pow10(3 * p);
                let prefix = ["", "k", "M", "G", "T", "P"][p as usize];
                let d = decimals_for(&[m]).min(6);
                format!("{}{prefix}", trim_zeros(fixed(m, d)))
            }
        })
        .collect();
    (labels, 0)
}

#[cfg(test)]
// exact comparisons are the point: ticks must be the doubles nearest their
// decimal values
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    fn strs(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn frequency_axis_20_to_2500_hz() {
        let c = log_tick_candidates(20.0, 2500.0);
        assert_eq!(c[0], vec![20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0]);
        assert_eq!(
            format_log(&c[0]),
            strs(&["20", "50", "100", "200", "500", "1k", "2k"])
        );
        assert_eq!(c[1], vec![100.0, 1000.0]);
        let minor = log_minor_ticks(20.0, 2500.0, &c[0]);
        assert!(minor.contains(&30.0) && minor.contains(&900.0));
        assert!(!minor.contains(&100.0) && !minor.contains(&20.0));
    }

    #[test]
    fn engineering_values() {
        assert_eq!(format_eng(0.0), "0");
        assert_eq!(format_eng(20.0), "20");
        assert_eq!(format_eng(0.05), "0.05");
        assert_eq!(format_eng(2.5), "2.5");
        assert_eq!(format_eng(-200.0), "−200");
        assert_eq!(format_eng(1000.0), "1k");
        assert_eq!(format_eng(1500.0), "1.5k");
        assert_eq!(format_eng(20_000.0), "20k");
        assert_eq!(format_eng(1e6), "1M");
        assert_eq!(format_eng(3.3e9), "3.3G");
        assert_eq!(format_eng(1e-9), "10⁻⁹");
        assert_eq!(format_eng(2.5e-9), "2.5×10⁻⁹");
        assert_eq!(format_eng(-5e-4), "−5×10⁻⁴");
        assert_eq!(format_eng(1.0 / 3.0), "0.333333");
    }

    #[test]
    fn power_notation() {
        assert_eq!(format_power(1e-9), "10⁻⁹");
        assert_eq!(format_power(1e-12), "10⁻¹²");
        assert_eq!(format_power(1.0), "10⁰");
        assert_eq!(format_power(1e3), "10³");
        assert_eq!(format_power(2e-9), "2×10⁻⁹");
        assert_eq!(format_power(9.999e-9), "10⁻⁸");
        assert_eq!(superscript(-10), "⁻¹⁰");
    }

    #[test]
    fn log_decades_of_small_quantities_use_powers() {
        let t = log_ticks(1e-11, 1e-7, &[1], 1);
        assert_eq!(t.len(), 5);
        assert_eq!(
            format_log(&t),
            strs(&["10⁻¹¹", "10⁻¹⁰", "10⁻⁹", "10⁻⁸", "10⁻⁷"])
        );
        // one axis never mixes plain and power labels
        let t = log_ticks(1e-3, 1.0, &[1], 1);
        assert_eq!(format_log(&t), strs(&["10⁻³", "10⁻²", "10⁻¹", "10⁰"]));
        let t = log_ticks(0.01, 10.0, &[1], 1);
        assert_eq!(format_log(&t), strs(&["0.01", "0.1", "1", "10"]));
    }

    #[test]
    fn log_decade_values_are_exact() {
        let t = log_ticks(1e-10, 1e-8, &[1], 1);
        assert_eq!(t, vec![1e-10, 1e-9, 1e-8]);
    }

    #[test]
    fn log_candidates_thin_out_wide_ranges() {
        let c = log_tick_candidates(1e-12, 1e-2);
        assert_eq!(c[0].len(), 31); // 1-2-5 over 10 decades
        assert_eq!(c[1].len(), 11); // decades
        assert_eq!(c[2], vec![1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2]);
        // a narrow range falls back to linear ticks
        let c = log_tick_candidates(120.0, 180.0);
        assert_eq!(c, vec![vec![120.0, 140.0, 160.0, 180.0]]);
    }

    #[test]
    fn linear_steps_and_labels() {
        assert_eq!(nice_step(8000.0, 5), 2000.0);
        assert_eq!(nice_step(1.0, 5), 0.2);
        assert_eq!(nice_step(360.0, 4), 100.0);
        let t = linear_ticks(0.0, 8000.0, 5);
        assert_eq!(t, vec![0.0, 2000.0, 4000.0, 6000.0, 8000.0]);
        assert_eq!(format_linear(&t), (strs(&["0", "2k", "4k", "6k", "8k"]), 0));
        assert!(linear_ticks(-1e308, 1e308, 5).is_empty(), "infinite span");
        assert_eq!(
            linear_ticks(-1e307, 1e307, 4),
            vec![-1e307, -5e306, 0.0, 5e306, 1e307]
        );
        let t = linear_ticks(0.0, 2500.0, 5);
        assert_eq!(
            format_linear(&t).0,
            strs(&["0", "500", "1k", "1.5k", "2k", "2.5k"])
        );
        let t = linear_ticks(-0.3, 0.7, 5);
        assert_eq!(t, vec![-0.2, 0.0, 0.2, 0.4, 0.6]);
        assert!(t[1].is_sign_positive());
        assert_eq!(
            format_linear(&t).0,
            strs(&["−0.2", "0.0", "0.2", "0.4", "0.6"])
        );
    }

    #[test]
    fn phase_labels() {
        let t = [-180.0, -90.0, 0.0, 90.0, 180.0];
        assert_eq!(
            format_linear(&t),
            (strs(&["−180", "−90", "0", "90", "180"]), 0)
        );
    }

    #[test]
    fn small_linear_values_share_an_exponent() {
        let t = linear_ticks(0.0, 3.6e-3, 5);
        assert_eq!(format_linear(&t), (strs(&["0", "1", "2", "3"]), -3));
        let (labels, e) = format_linear(&[0.0, 2e-6, 4e-6, 6e-6]);
        assert_eq!((labels, e), (strs(&["0", "2", "4", "6"]), -6));
        let (labels, e) = format_linear(&[-5e-4, 0.0, 5e-4]);
        // engineering exponents: mantissas 1 … 999
        assert_eq!((labels, e), (strs(&["−500", "0", "500"]), -6));
    }
}
