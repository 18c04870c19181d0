//! `wheelrail simulate` on `support.layout = "discrete"` (issue 13 §1, `docs/model/moving_green.md`),
//! run as the real binary: the discrete track is used (not silently the continuous one), and
//! bad input exits 2.

use crate::common::{json, run};

#[test]
fn simulate_uses_the_discrete_track() {
    // A smooth-rail-like small ripple on the causal deck: on the discrete track the static
    // load passing the sleepers widens the range of P by far more than the ripple does on
    // the continuous track (sleeper passing ±600 N after 1 ms, and the start-up spike of the
    // first steps, moving_green.md §5: the range is 29 kN against 5 N), and the fit
    // reported is the discrete one (H22 ≈ 2 %, not the continuous causal 1e-5).
    let common = [
        "simulate",
        "--json",
        "--duration-s",
        "0.06",
        "--set",
        "support.damping=causal",
        "--set",
        "ripple.displacement_m=5e-9",
        "--set",
        "ripple.rotation_rad=3.3e-7",
    ];
    let cont = json(&common);
    let mut d = common.to_vec();
    d.extend(["--set", "support.layout=discrete"]);
    let disc = json(&d);
    let range = |v: &serde_json::Value| {
        v["summary"]["p_max_n"].as_f64().unwrap() - v["summary"]["p_min_n"].as_f64().unwrap()
    };
    let e22 = |v: &serde_json::Value| v["rail_fit"]["max_relative_error"]["H22"].as_f64().unwrap();
    eprintln!(
        "P range: continuous {} N, discrete {} N; H22 fit error {} / {}",
        range(&cont),
        range(&disc),
        e22(&cont),
        e22(&disc)
    );
    assert!(range(&disc) > 10.0 * range(&cont));
    assert!(e22(&cont) < 1e-3 && e22(&disc) > 1e-3);
}

#[test]
fn bad_discrete_input_exits_2() {
    for set in [
        "support.spacing_m=3",
        "support.moving_load=true",
        "rail.loss_factor=0",
    ] {
        let out = run(&[
            "simulate",
            "--json",
            "--duration-s",
            "0.01",
            "--set",
            "support.layout=discrete",
            "--set",
            set,
        ]);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{set}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.stdout.is_empty());
    }
}
