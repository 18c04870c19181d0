//! The material-path forms of FASTSIM against the sub-step reference (time_domain.md §3.5 f).

use super::super::{CreepInput, FastsimForm, Friction, Law, LawKind, LawState};
use wheelrail::contact::low_spin::LowSpinLaw;
use wheelrail::geometry::SteadyGeometry;
use wheelrail::Model;

/// Largest difference of two slices relative to the largest entry of `b`.
fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The double-buffered forms (`Buffered`; `Flat`, branch-free, and `Strips`, the same in
/// parallel, time_domain.md §3.5 g) equal the reference sub-step form over a sequence of
/// steps that exercises stick, partial and full slip, spin, a falling friction, a
/// growing patch (the grid extended), a loss of contact and its recovery
/// (time_domain.md §3.5 f). Tolerance 1e-12 relative (forces, slip power, Jacobian,
/// state; the sums are regrouped per strip); the slip fraction to one cell.
#[test]
fn material_paths_equal_the_substep_reference() {
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let (a0, b0) = (ls.hertz.a_m, ls.hertz.b_m);
    for (nx, ny, mu, falling, form) in [
        (50, 50, 0.3, false, FastsimForm::Flat),
        (50, 50, 0.3, false, FastsimForm::Strips),
        (50, 50, 0.3, false, FastsimForm::Buffered),
        (7, 9, 0.3, true, FastsimForm::Flat),
        (7, 9, 0.3, true, FastsimForm::Strips),
        (7, 9, 0.3, true, FastsimForm::Buffered),
        (2, 12, 1e3, false, FastsimForm::Flat),
        (120, 20, 0.15, true, FastsimForm::Flat),
        (120, 20, 0.15, true, FastsimForm::Strips),
        // `Merged` (§3.5 h) is the reference where nothing slips within a step: with one
        // sub-step (m = 1), and in stick (μ = 1e9; m = 3 on 50 × 50, 2 on 7 × 9)
        (2, 12, 1e3, false, FastsimForm::Merged),
        (50, 50, 1e9, false, FastsimForm::Merged),
        (7, 9, 1e9, false, FastsimForm::Merged),
    ] {
        let kind = LawKind::Fastsim { nx, ny };
        let friction = if falling {
            Friction::Falling {
                static_mu: mu,
                kinetic_mu: 0.6 * mu,
                decay_speed_m_s: 0.5,
            }
        } else {
            Friction::Constant(mu)
        };
        let mut law = Law::new(&m, kind, friction, ls.hertz.g).unwrap();
        law.fastsim_form = form;
        let h = 1e-5;
        let inp = |t: usize| {
            let s = t as f64;
            // load 5e4 ± 3.5e4 N (a ∝ P^(1/3)), contact lost for steps 40–42
            let p = if (40..43).contains(&t) {
                0.0
            } else {
                5e4 * (1.0 + 0.7 * (0.31 * s).sin())
            };
            let r = (p / 5e4).cbrt();
            CreepInput {
                xi: [
                    1.5e-3 * (0.17 * s).sin(),
                    -8e-4 + 1e-3 * (0.23 * s).cos(),
                    0.3 * (0.11 * s).sin(),
                ],
                load_n: p,
                semi_axes_m: [a0 * r, b0 * r],
            }
        };
        let (_, st) = law.steady(&inp(0), h).unwrap();
        let (mut sa, mut sb) = (st.clone(), st);
        for t in 1..80 {
            let jac = t % 3 != 0;
            let (oa, na) = law.evaluate(&sa, &inp(t), h, jac).unwrap();
            let (ob, nb) = match &sb {
                LawState::Fastsim(s) if inp(t).load_n > 0.0 => {
                    let (o, s) = law.fastsim_substeps(s, &inp(t), h, jac).unwrap();
                    (o, LawState::Fastsim(s))
                }
                _ => law.evaluate(&sb, &inp(t), h, jac).unwrap(),
            };
            let ctx = format!("{form:?} nx {nx} ny {ny} step {t}");
            let flat = |o: &super::super::CreepOutput| {
                let mut v = o.q.to_vec();
                v.push(o.slip_power_w);
                v
            };
            let jac_flat = |o: &super::super::CreepOutput| {
                let mut v: Vec<f64> = o.d_xi.iter().flatten().copied().collect();
                v.extend(o.d_load);
                v
            };
            assert!(
                rel_diff(&flat(&oa), &flat(&ob)) < 1e-12,
                "{ctx}: {oa:?} vs {ob:?}"
            );
            assert!(
                rel_diff(&jac_flat(&oa), &jac_flat(&ob)) < 1e-12,
                "{ctx}: Jacobian"
            );
            assert_eq!(oa.mu.to_bits(), ob.mu.to_bits(), "{ctx}");
            let cells = match &nb {
                LawState::Fastsim(s) => (s.cells * s.ny) as f64,
                _ => 1.0,
            };
            assert!(
                (oa.slip_fraction - ob.slip_fraction).abs() <= 1.5 / cells,
                "{ctx}"
            );
            match (&na, &nb) {
                (LawState::Fastsim(x), LawState::Fastsim(y)) => {
                    assert_eq!((x.cells, x.last), (y.cells, y.last), "{ctx}");
                    assert!(rel_diff(&x.tx, &y.tx) < 1e-12, "{ctx}: τx");
                    assert!(rel_diff(&x.ty, &y.ty) < 1e-12, "{ctx}: τy");
                }
                _ => panic!("{ctx}: not a FASTSIM state"),
            }
            (sa, sb) = (na, nb);
        }
    }
}
