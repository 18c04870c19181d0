//! Number formatting for the `ours` and `reason` texts.

/// Three significant digits, plain or scientific as appropriate.
pub(crate) fn g3(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a == 0.0 {
        "0".to_string()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{x:.2e}")
    } else {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    }
}

/// A percentage with sign, e.g. "+12.3 %".
pub(crate) fn pct(x: f64) -> String {
    format!("{:+.1} %", 100.0 * x)
}

/// Join a list of labels, or "none".
pub(crate) fn list(v: &[&str]) -> String {
    if v.is_empty() {
        "none".to_string()
    } else {
        v.join(", ")
    }
}
