//! The reference state's numbers are unchanged by the large-κ brush factors
//! (`docs/model/contact.md` §3.5): the JSON of `response` (three models), `creep` (low-spin,
//! two-point at 1 and 12 kHz), `wear-modes` and `stability` equals the fixtures written by
//! the binary before that change (`tests/fixtures/before_asymptotics/`, commit 6f34e9c), to
//! 1e-12 relative on every number. Over 20–2500 Hz the reference is in the Chebyshev range
//! (bit for bit); 12 kHz is in the quadrature range (unchanged path); only the two-point
//! stability contour reaches κ ≥ 16 (up to 20 kHz), where the expansion and the quadrature
//! differ by ~1e-14.
//!
//! Issue 10 moved the frictional power into `wear::power`: the high-spin W0 is now
//! −V(Q·ξ + M_z ξs) rather than V·D0 (equal to rounding), and the two-point W′ is the sum of
//! the six-term formula. Those outputs are compared relative to the scale of each output
//! array (largest magnitude in it), to 1e-12; the low-spin ones stay bit for bit. The deck
//! object gained `wheel.conicity_rad` beside its former name (an alias), which is dropped
//! before comparing (and issue 11's layout and wheel keys and the `layout` object, whose
//! defaults are Part 2's continuous support and fixed wheel). Issue 10 also made the brush factors use the one Gauss–Legendre rule
//! of `numerics::gauss` (the transient module had a second implementation): the low-spin
//! and two-point outputs move by ≤ 7e-13 of each output array's scale. So every output is
//! now compared relative to that scale, to 1e-12; the exact bit-for-bit comparison of the
//! asymptotics change itself is in the commit that introduced it.

use std::path::Path;
use std::process::Command;

fn run(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(args)
        .output()
        .expect("run wheelrail");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn fixture(name: &str) -> serde_json::Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/before_asymptotics")
        .join(name);
    let text = std::fs::read_to_string(&p).expect("fixture");
    serde_json::from_str(&text).expect("fixture JSON")
}

/// Largest |number| in a value (the scale of an output array).
fn scale(v: &serde_json::Value) -> f64 {
    use serde_json::Value as V;
    match v {
        V::Number(x) => x.as_f64().unwrap_or(f64::NAN).abs(),
        V::Array(a) => a.iter().map(scale).fold(0.0, f64::max),
        _ => 0.0,
    }
}

/// Largest difference over every number, relative to the number (`scaled = false`) or to
/// the scale of the array holding it (`scaled = true`); panics on a structural difference.
#[allow(clippy::float_cmp)] // equal numbers, bit for bit, are the point
fn worst(a: &serde_json::Value, b: &serde_json::Value, path: &str) -> f64 {
    worst_in(a, b, path, None)
}

fn worst_scaled(a: &serde_json::Value, b: &serde_json::Value, path: &str) -> f64 {
    worst_in(a, b, path, Some(0.0))
}

#[allow(clippy::float_cmp)]
fn worst_in(a: &serde_json::Value, b: &serde_json::Value, path: &str, sc: Option<f64>) -> f64 {
    use serde_json::Value as V;
    match (a, b) {
        (V::Array(x), V::Array(y)) if sc.is_some() => {
            assert_eq!(x.len(), y.len(), "length at {path}");
            let s = Some(sc.unwrap_or(0.0).max(scale(a)));
            x.iter()
                .zip(y)
                .enumerate()
                .map(|(i, (p, q))| worst_in(p, q, &format!("{path}[{i}]"), s))
                .fold(0.0, f64::max)
        }
        (V::Number(x), V::Number(y)) if sc.is_some_and(|s| s > 0.0) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            (x - y).abs() / sc.unwrap_or(1.0)
        }
        (V::Number(x), V::Number(y)) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            if x == y {
                0.0
            } else {
                (x - y).abs() / x.abs().max(y.abs())
            }
        }
        (V::Array(x), V::Array(y)) => {
            assert_eq!(x.len(), y.len(), "length at {path}");
            x.iter()
                .zip(y)
                .enumerate()
                .map(|(i, (p, q))| worst_in(p, q, &format!("{path}[{i}]"), sc))
                .fold(0.0, f64::max)
        }
        (V::Object(x), V::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "keys at {path}"
            );
            x.iter()
                .map(|(k, v)| worst_in(v, &y[k], &format!("{path}.{k}"), sc))
                .fold(0.0, f64::max)
        }
        _ => {
            assert_eq!(a, b, "at {path}");
            0.0
        }
    }
}

#[test]
#[allow(clippy::float_cmp)] // bit for bit is the point
fn reference_outputs_unchanged_by_the_asymptotics() {
    let mut cases: Vec<(Vec<String>, String)> = Vec::new();
    for m in ["low-spin", "high-spin", "two-point"] {
        cases.push((
            ["response", "--model", m, "--json", "--freq", "20:2500:9"]
                .map(String::from)
                .to_vec(),
            format!("response_{m}.json"),
        ));
    }
    for m in ["low-spin", "two-point"] {
        for f in ["1000", "12000"] {
            cases.push((
                ["creep", "--model", m, "--json", "--freq-hz", f]
                    .map(String::from)
                    .to_vec(),
                format!("creep_{m}_{f}.json"),
            ));
        }
    }
    cases.push((
        ["wear-modes", "--json", "--freq", "20:2500:9"]
            .map(String::from)
            .to_vec(),
        "wear_modes.json".into(),
    ));
    cases.push((
        ["stability", "--json"].map(String::from).to_vec(),
        "stability.json".into(),
    ));
    for (args, name) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let mut now = run(&args);
        if let Some(w) = now
            .pointer_mut("/deck/wheel")
            .and_then(|w| w.as_object_mut())
        {
            w.remove("conicity_rad");
            // issue 11: the wheel's keys (defaults: the fixed wheel of Part 2)
            for k in [
                "model",
                "unsprung_mass_kg",
                "primary_stiffness_n_per_m",
                "primary_damping_n_s_per_m",
                "lateral_mass_kg",
                "roll_inertia_kg_m2",
                "contact_offset_m",
                "mode",
            ] {
                w.remove(k);
            }
        }
        // issue 11: the layout keys (defaults: the continuous support of Part 2) and the
        // `layout` object of `response --json`
        if let Some(s) = now
            .pointer_mut("/deck/support")
            .and_then(|s| s.as_object_mut())
        {
            for k in ["layout", "spacing_m", "position_m", "moving_load"] {
                s.remove(k);
            }
        }
        if let Some(o) = now.as_object_mut() {
            o.remove("layout");
        }
        // issue 12 added the deck keys contact.kalker and [contact.exact] (defaults: the
        // table and unused grids); every number of the fixtures is compared as before
        if let Some(c) = now
            .pointer_mut("/deck/contact")
            .and_then(|c| c.as_object_mut())
        {
            c.remove("kalker");
            c.remove("exact");
        }
        let w = if name.starts_with("stability") {
            worst(&now, &fixture(&name), &name)
        } else {
            worst_scaled(&now, &fixture(&name), &name)
        };
        assert!(w <= 1e-12, "{name}: relative difference {w:e}");
    }
}
