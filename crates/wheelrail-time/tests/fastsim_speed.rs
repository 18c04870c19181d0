//! The fast FASTSIM step of issue 13 §5 (time_domain.md §3.5 i, §4.1): the `Fused` form
//! against the sub-step reference on the benchmark's broadband pass, and the single
//! evaluation with the state shift (`Fused` + `Linearised`) against the reference, the
//! small-amplitude loop (1 %, 1°) and the energy closure (1e-3).
use std::f64::consts::PI;

use wheelrail::contact::low_spin::LowSpinLaw;
use wheelrail::geometry::SteadyGeometry;
use wheelrail::Model;
use wheelrail_time::creep::{CreepInput, FastsimForm, Friction, Law, LawKind, LawState};
use wheelrail_time::pass::FastsimIteration;

use crate::common::{broadband, deviations};
use crate::pass_checks::energy_balance;
use crate::small_amplitude::{check, fastsim_in_stick};

#[test]
fn fused_form_equals_the_substep_reference_on_the_broadband_pass() {
    // The same scheme regrouped (time_domain.md §3.5 i), 10 ms of the benchmark's pass with
    // the chord iteration: P, Q_x, Q_y within 1e-6 P0 and M_z within 1e-6 P0 × 10 mm (the
    // tolerance of the other exact forms, §3.5 g), the slip fraction within one cell, the
    // same iterations.
    let reference = broadband(FastsimForm::Substeps, FastsimIteration::Chord, 0.01);
    let out = broadband(FastsimForm::Fused, FastsimIteration::Chord, 0.01);
    let (d, ds) = deviations(&out, &reference);
    eprintln!(
        "Fused, Chord: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}; slip fraction {ds:.2e}"
    );
    assert!(d.iter().all(|x| *x < 1e-6), "{d:?}");
    assert!(ds <= 1.0 / 2500.0, "{ds}");
    assert!(out.history.slip_fraction.iter().any(|s| *s > 0.0));
    assert!((out.summary.mean_iterations - reference.summary.mean_iterations).abs() < 0.01);
}

#[test]
fn single_evaluation_with_the_state_shift_follows_the_reference_on_the_broadband_pass() {
    // `Fused` + `Linearised` and `Flat` + `Linearised` (one law evaluation per step, the
    // state shifted to the solution, time_domain.md §3.5 i, §4.1) against `Substeps` with the chord iteration to 1e-7 P0,
    // 50 ms of the benchmark's pass: P, Q_x, M_z/10 mm within 2e-5 P0, Q_y within 1e-4 P0,
    // the slip fraction within 2e-3 (5 cells in 2500); ≤ 1.02 evaluations per step.
    let reference = broadband(FastsimForm::Substeps, FastsimIteration::Chord, 0.05);
    for form in [FastsimForm::Fused, FastsimForm::Flat] {
        let out = broadband(form, FastsimIteration::Linearised, 0.05);
        let (d, ds) = deviations(&out, &reference);
        eprintln!(
            "{form:?}, Linearised: largest deviations / P0 (P, Qx, Qy, Mz/b0) {d:?}; slip \
             fraction {ds:.2e}; evaluations per step {:.3} (reference {:.3})",
            out.summary.mean_iterations, reference.summary.mean_iterations
        );
        assert!(
            d[0] < 2e-5 && d[1] < 2e-5 && d[3] < 2e-5 && d[2] < 1e-4,
            "{form:?}: {d:?}"
        );
        assert!(ds <= 2e-3, "{form:?}: {ds}");
        assert!(out.summary.mean_iterations < 1.02);
    }
}

#[test]
fn single_evaluation_with_the_state_shift_closes_the_energy() {
    // The energy closure of §4.3 with FASTSIM 20 × 20, `Fused` + `Linearised`: 1e-3 of the
    // total, and the rail's work against Parseval to 1e-3.
    energy_balance(
        LawKind::Fastsim { nx: 20, ny: 20 },
        (FastsimForm::Fused, FastsimIteration::Linearised),
    );
}

#[test]
fn single_evaluation_with_the_state_shift_matches_the_brush_transient_low_spin_loop() {
    // The small-amplitude FASTSIM case of small_amplitude.rs (full stick, μ = 1000, no
    // steady creepage, 30 × 30) with `Fused` + `Linearised`: 1 %, 1° at 100, 400, 1000 Hz
    // (the former `Linearised`, with the predictor's state, failed Q′y at 400 Hz: 1.07 %).
    check(&fastsim_in_stick((
        FastsimForm::Fused,
        FastsimIteration::Linearised,
    )));
}

#[test]
fn fused_steady_stick_state_is_the_closed_form() {
    // Full stick (μ = 1e9), constant creepages with spin, the steady state of the fused form
    // (time_domain.md §3.5 c, i): every cell holds the simplified theory's stick traction
    // τ = −∫_x^{a_j} w dx' with w = (ξx/L1 − ξs y/L3, ξy/L2 + ξs x/L3), L1 = 8a/(3 C11 G),
    // L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G) (Kalker 1982), and zero outside the
    // patch: τx to 1e-9 of the largest traction, τy to the entry cell's one-point rule
    // (Δx² ξs/(2 L3)); the forces the cell sums of the closed form to 1 %.
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let (a, b) = (ls.hertz.a_m, ls.hertz.b_m);
    let mut law = Law::new(
        &m,
        LawKind::Fastsim { nx: 50, ny: 50 },
        Friction::Constant(1e9),
        ls.hertz.g,
    )
    .unwrap();
    law.fastsim_form = FastsimForm::Fused;
    let input = CreepInput {
        xi: [1e-3, -5e-4, 0.3],
        load_n: m.operating.load_n,
        semi_axes_m: [a, b],
    };
    let (out, st) = law.steady(&input, 1e-5).unwrap();
    let LawState::Fastsim(st) = st else {
        panic!("not a FASTSIM state")
    };
    let g = law.shear_modulus_pa;
    let [c11, c22, c23] = law.kalker;
    let l1 = 8.0 * a / (3.0 * c11 * g);
    let l2 = 8.0 * a / (3.0 * c22 * g);
    let l3 = PI * a * (a / b).sqrt() / (4.0 * c23 * g);
    let [xx, xy, xs] = input.xi;
    let (n, ny, dx) = (st.cells, st.ny, st.dx_m);
    let da = dx * 2.0 * b / ny as f64;
    let (mut worst, mut worst_y, mut scale) = (0.0f64, 0.0f64, 0.0f64);
    let mut q = [0.0; 3];
    for j in 0..ny {
        let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
        let (y, aj) = (b * eta, a * (1.0 - eta * eta).sqrt());
        for i in 0..n {
            let x = (n as f64 / 2.0 - i as f64 - 0.5) * dx;
            let (tx, ty) = if x.abs() < aj {
                (
                    -(xx / l1 - xs * y / l3) * (aj - x),
                    -(xy / l2) * (aj - x) - xs / l3 * (aj * aj - x * x) / 2.0,
                )
            } else {
                (0.0, 0.0)
            };
            let k = j * n + i;
            worst = worst.max((st.tx[k] - tx).abs());
            worst_y = worst_y.max((st.ty[k] - ty).abs());
            scale = scale.max(tx.abs()).max(ty.abs());
            q[0] += tx * da;
            q[1] += ty * da;
            q[2] += (x * ty - y * tx) * da;
        }
    }
    eprintln!(
        "stick state against the closed form: τx {:.2e}, τy {:.2e} of the largest traction; \
         Q {:?} against {q:?}",
        worst / scale,
        worst_y / scale,
        out.q
    );
    assert!(worst < 1e-9 * scale, "{worst} of {scale}");
    // τy: the entry cell's one-point rule −(a_j − x) w(x) for the spin part (linear in x)
    // leaves (a_j − x)² ξs/(2 L3) ≤ Δx² ξs/(2 L3) on each strip
    let entry = dx * dx * xs / (2.0 * l3);
    assert!(worst_y < 1.01 * entry, "{worst_y} vs {entry}");
    let qs = q[0].abs().max(q[1].abs());
    for r in 0..3 {
        let s = if r == 2 { qs * a } else { qs };
        assert!(
            (out.q[r] - q[r]).abs() < 1e-2 * s,
            "Q[{r}] {} vs {}",
            out.q[r],
            q[r]
        );
    }
    assert!(out.slip_fraction == 0.0);
}
