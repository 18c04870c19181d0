//! The material-path forms of FASTSIM against the sub-step reference (time_domain.md §3.5 f).

use super::super::{CreepInput, FastsimForm, Friction, Law, LawKind, LawState, Sensitivity};
use wheelrail::contact::low_spin::LowSpinLaw;
use wheelrail::geometry::SteadyGeometry;
use wheelrail::Model;

/// The friction of these tests: constant μ, or falling from μ to 0.6 μ with a 0.5 m/s decay.
fn test_friction(mu: f64, falling: bool) -> Friction {
    if falling {
        Friction::Falling {
            static_mu: mu,
            kinetic_mu: 0.6 * mu,
            decay_speed_m_s: 0.5,
        }
    } else {
        Friction::Constant(mu)
    }
}

/// Step t of the 60-step input history of the bit-for-bit tests below (stick, partial and
/// full slip, spin, a growing patch, a loss of contact at t = 40 … 42), moved by d (the
/// input a state is shifted to); (a0, b0) the semi-axes at 5e4 N.
fn bit_history_input(t: usize, d: f64, (a0, b0): (f64, f64)) -> CreepInput {
    let s = t as f64;
    let p = if (40..43).contains(&t) {
        0.0
    } else {
        5e4 * (1.0 + 0.7 * (0.31 * s).sin()) + 30.0 * d
    };
    let r = (p / 5e4).cbrt();
    CreepInput {
        xi: [
            1.5e-3 * (0.17 * s).sin() + 1e-5 * d,
            -8e-4 + 1e-3 * (0.23 * s).cos() - 2e-5 * d,
            0.3 * (0.11 * s).sin() + 0.01 * d,
        ],
        load_n: p,
        semi_axes_m: [a0 * r, b0 * r],
    }
}

/// Step t of the bit-for-bit tests: the evaluation with the sensitivity and Jacobian (the
/// single evaluation), every third step without either (the chord iteration's later
/// evaluations); its outputs' bits appended to `bits`; the new state and the sensitivity.
fn bit_step(
    law: &Law,
    st: &LawState,
    input: &CreepInput,
    t: usize,
    h: f64,
    bits: &mut Vec<u64>,
) -> (LawState, Option<Sensitivity>) {
    let (o, s, sens) = if t % 3 == 0 {
        let (o, s) = law.evaluate(st, input, h, false).unwrap();
        (o, s, None)
    } else {
        law.evaluate_with_sensitivity(st, input, h, true).unwrap()
    };
    bits.extend(
        o.q.iter()
            .chain(o.d_xi.iter().flatten())
            .map(|v| v.to_bits()),
    );
    bits.extend(o.d_load.iter().map(|v| v.to_bits()));
    bits.push(o.slip_power_w.to_bits());
    bits.push(o.slip_fraction.to_bits());
    (s, sens)
}

/// One case of the bit-for-bit tests: the law on the reference model with an `nx` × `ny` grid,
/// friction μ (falling or not) and `form`, and the input history of [`bit_history_input`] at
/// the Hertz half-axes of P0.
fn bit_case(
    nx: usize,
    ny: usize,
    mu: f64,
    falling: bool,
    form: FastsimForm,
) -> (Law, impl Fn(usize, f64) -> CreepInput) {
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let (a0, b0) = (ls.hertz.a_m, ls.hertz.b_m);
    let friction = test_friction(mu, falling);
    let mut law = Law::new(&m, LawKind::Fastsim { nx, ny }, friction, ls.hertz.g).unwrap();
    law.fastsim_form = form;
    (law, move |t: usize, d: f64| {
        bit_history_input(t, d, (a0, b0))
    })
}

/// Two bit records equal in length and in every bit (the first difference named).
fn assert_same_bits(a: &[u64], b: &[u64], case: &str) {
    assert_eq!(a.len(), b.len(), "{case}: lengths");
    let first = a.iter().zip(b).position(|(x, y)| x != y);
    assert!(first.is_none(), "{case}: first difference at {first:?}");
}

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
        // `Fused` (§3.5 i): the same scheme, regrouped
        (50, 50, 0.3, false, FastsimForm::Fused),
        (7, 9, 0.3, true, FastsimForm::Fused),
        (2, 12, 1e3, false, FastsimForm::Fused),
        (120, 20, 0.15, true, FastsimForm::Fused),
    ] {
        let kind = LawKind::Fastsim { nx, ny };
        let friction = test_friction(mu, falling);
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

/// The state shift of the single evaluation (time_domain.md §3.5 i, §4.1) against the state
/// evaluated directly at the new input (stick at μ = 1000, partial slip with spin, falling
/// friction; root-sum-square over the cells): for a change of the creepages the error is
/// below 1e-3 of the change of the state in stick (measured 2e-4) and 5e-2 in partial slip
/// (measured 3.7e-2, 2.0e-2 at half the change: cells that change between stick and slip;
/// with the falling friction 0.12, measured 9.0e-2, 7.2e-2),
/// for a change of the load (the contact size moves the bound and the patch's edges) below
/// 0.1 (measured 1.3e-2, 4.1e-2, 8.3e-2). (The force change of the shifted state and
/// the chord Jacobian's are printed: the Jacobian of §3.5 c weights a path by Δx m/2 at its
/// final position, the shift weights it exactly.)
#[test]
fn the_state_shift_is_the_linearised_law() {
    let m = Model::reference();
    let ls = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m).unwrap()).unwrap();
    let (a0, b0) = (ls.hertz.a_m, ls.hertz.b_m);
    for (mu, falling, form) in [
        (1e3, false, FastsimForm::Fused),
        (0.3, false, FastsimForm::Fused),
        (0.3, true, FastsimForm::Fused),
        (1e3, false, FastsimForm::Flat),
        (0.3, false, FastsimForm::Flat),
        (0.3, true, FastsimForm::Flat),
    ] {
        let friction = test_friction(mu, falling);
        let mut law = Law::new(
            &m,
            LawKind::Fastsim { nx: 50, ny: 50 },
            friction,
            ls.hertz.g,
        )
        .unwrap();
        law.fastsim_form = form;
        let h = 1e-5;
        let inp = |xi: [f64; 3], p: f64| {
            let r = (p / 5e4).cbrt();
            CreepInput {
                xi,
                load_n: p,
                semi_axes_m: [a0 * r, b0 * r],
            }
        };
        let base = inp([1e-3, -6e-4, 0.2], 5e4);
        let (_, st0) = law.steady(&base, h).unwrap();
        let x1 = inp([1.1e-3, -5.5e-4, 0.25], 5.05e4);
        let (o, st, sens) = law.evaluate_with_sensitivity(&st0, &x1, h, true).unwrap();
        let sens = sens.expect("the fused and flat forms give their sensitivity");
        let (mut errs, mut sizes) = (vec![], vec![]);
        for (scale, dp) in [(1.0, 0.0), (0.5, 0.0), (1.0, 40.0)] {
            let dxi = [2e-5 * scale, -3e-5 * scale, 0.01 * scale];
            let x2 = inp([0, 1, 2].map(|i| x1.xi[i] + dxi[i]), x1.load_n + dp);
            let shifted = law.shift_state(st.clone(), &sens, &x2);
            let (_, direct) = law.evaluate(&st0, &x2, h, false).unwrap();
            let (LawState::Fastsim(a), LawState::Fastsim(b), LawState::Fastsim(c)) =
                (&shifted, &direct, &st)
            else {
                panic!("not FASTSIM states");
            };
            assert_eq!(a.last, x2);
            // (1) the forces of the shifted state
            let da = a.dx_m * 2.0 * x1.semi_axes_m[1] / a.ny as f64;
            let mut q = [0.0; 3];
            for j in 0..a.ny {
                let eta = -1.0 + (2.0 * j as f64 + 1.0) / a.ny as f64;
                let y = x1.semi_axes_m[1] * eta;
                for i in 0..a.cells {
                    let x = (a.cells as f64 / 2.0 - i as f64 - 0.5) * a.dx_m;
                    let (tx, ty) = (a.tx[j * a.cells + i], a.ty[j * a.cells + i]);
                    q[0] += tx * da;
                    q[1] += ty * da;
                    q[2] += (x * ty - y * tx) * da;
                }
            }
            let lin: Vec<f64> = (0..3)
                .map(|r| (0..3).map(|c| o.d_xi[r][c] * dxi[c]).sum::<f64>() + o.d_load[r] * dp)
                .collect();
            eprintln!(
                "μ {mu} falling {falling} δP {dp}: force change of the shifted state {:?}, of \
                 the chord Jacobian {lin:?}",
                [0, 1, 2].map(|r| q[r] - o.q[r])
            );
            // (2) against the direct evaluation (root-sum-square over the cells)
            let rss = |u: &[f64], v: &[f64]| {
                u.iter()
                    .zip(v)
                    .map(|(p, q)| (p - q) * (p - q))
                    .sum::<f64>()
                    .sqrt()
            };
            let change = rss(&b.tx, &c.tx).hypot(rss(&b.ty, &c.ty));
            let err = rss(&a.tx, &b.tx).hypot(rss(&a.ty, &b.ty));
            errs.push(err);
            sizes.push(change);
            if std::env::var("SHIFT_DEBUG").is_ok() {
                let mut worst = (0.0, 0, 0.0, 0.0, 0.0);
                for k in 0..a.tx.len() {
                    let e = (a.tx[k] - b.tx[k]).hypot(a.ty[k] - b.ty[k]);
                    if e > worst.0 {
                        worst = (e, k, b.tx[k] - c.tx[k], b.ty[k] - c.ty[k], sens.g_at(k));
                    }
                }
                eprintln!("worst {worst:?} cells {} substeps {}", a.cells, a.substeps);
            }
        }
        eprintln!(
            "{form:?} μ {mu} falling {falling}: shift errors {errs:?} (state changes {sizes:?})"
        );
        let tol = if mu > 100.0 {
            1e-3
        } else if falling {
            0.12
        } else {
            5e-2
        };
        for k in 0..2 {
            assert!(errs[k] < tol * sizes[k], "μ {mu}: {errs:?} vs {sizes:?}");
        }
        assert!(errs[2] < 0.1 * sizes[2], "μ {mu}: {errs:?} vs {sizes:?}");
    }
}

/// The AVX2 compilations of the fused and the branch-free (default) steps and of the state
/// shift's bulk (time_domain.md §3.5 j) give the same bits as the baseline compilation of
/// the same source: 60 steps of stick, partial and full slip with spin, falling friction, a
/// growing patch and a loss of contact, evaluated with the Jacobian and sensitivity and the
/// state shifted to a nearby input (every third step without them), `Fused` on 50 × 50,
/// 7 × 9 and 2 × 12 (m = 1), `Flat` on 50 × 50 and 7 × 9. (`Strips` runs the `Flat` strips on
/// rayon's threads, which the thread-local switch to the baseline does not reach.) On a processor without AVX2 both runs
/// take the baseline (the test then checks nothing beyond determinism).
#[test]
fn avx2_and_baseline_compilations_give_the_same_bits() {
    #[cfg(target_arch = "x86_64")]
    eprintln!("AVX2: {}", std::arch::is_x86_feature_detected!("avx2"));
    for (nx, ny, mu, falling, form) in [
        (50, 50, 0.3, false, FastsimForm::Fused),
        (7, 9, 0.3, true, FastsimForm::Fused),
        (2, 12, 1e3, false, FastsimForm::Fused),
        (50, 50, 0.3, false, FastsimForm::Flat),
        (7, 9, 0.3, true, FastsimForm::Flat),
    ] {
        let (law, inp) = bit_case(nx, ny, mu, falling, form);
        let h = 1e-5;
        let run = |baseline: bool| {
            super::simd::BASELINE.with(|b| b.set(baseline));
            let (_, mut st) = law.steady(&inp(0, 0.0), h).unwrap();
            let mut bits: Vec<u64> = vec![];
            for t in 1..60 {
                let (s, sens) = bit_step(&law, &st, &inp(t, 0.0), t, h, &mut bits);
                st = match sens {
                    Some(sens) => law.shift_state(s, &sens, &inp(t, 1.0)),
                    None => s,
                };
                if let LawState::Fastsim(f) = &st {
                    bits.extend(f.tx.iter().chain(&f.ty).map(|v| v.to_bits()));
                }
            }
            super::simd::BASELINE.with(|b| b.set(false));
            bits
        };
        let (fast, base) = (run(false), run(true));
        assert_same_bits(&fast, &base, &format!("{form:?} nx {nx} ny {ny}"));
    }
}

/// The arrays kept per thread (time_domain.md §3.5 n) change no bit: the sequence of the
/// AVX2 test above (stick, partial and full slip, spin, falling friction, a growing patch, a
/// loss of contact; Jacobian, sensitivity and shifted state, every third step without
/// them) with every replaced state handed back (`Law::recycle`, its arrays reused by the next
/// evaluation), the kept g, r filled with NaN and garbage appended to the kept small vectors
/// (§3.5 r) before they are reused, against the same
/// sequence from zeroed arrays, bit for bit (`Fused` on 50 × 50, 7 × 9, 2 × 12 with m = 1,
/// `Flat` on 50 × 50, whose states are not kept: its g, r only). A cell of a reused state not
/// cleared, or a factor read before it is
/// written, shows as a difference.
#[test]
fn reused_arrays_give_the_same_bits() {
    for (nx, ny, mu, falling, form) in [
        (50, 50, 0.3, false, FastsimForm::Fused),
        (7, 9, 0.3, true, FastsimForm::Fused),
        (2, 12, 1e3, false, FastsimForm::Fused),
        (50, 50, 0.3, false, FastsimForm::Flat),
    ] {
        let (law, inp) = bit_case(nx, ny, mu, falling, form);
        let h = 1e-5;
        let run = |reuse: bool| {
            super::spare::forget();
            let (_, mut st) = law.steady(&inp(0, 0.0), h).unwrap();
            let mut bits: Vec<u64> = vec![];
            let mut kept = 0;
            for t in 1..60 {
                if !reuse {
                    super::spare::forget();
                }
                let (s, sens) = bit_step(&law, &st, &inp(t, 0.0), t, h, &mut bits);
                let new = match &sens {
                    Some(sens) => law.shift_state(s, sens, &inp(t, 1.0)),
                    None => s,
                };
                drop(sens);
                let old = std::mem::replace(&mut st, new);
                if reuse {
                    law.recycle(old);
                    super::spare::poison_factors();
                    super::spare::poison_vectors();
                    kept += 1;
                }
                if let LawState::Fastsim(f) = &st {
                    bits.extend(f.tx.iter().chain(&f.ty).map(|v| v.to_bits()));
                }
            }
            (bits, kept)
        };
        let ((fresh, _), (reused, kept)) = (run(false), run(true));
        assert_eq!(kept, 59);
        assert_same_bits(&fresh, &reused, &format!("{form:?} nx {nx} ny {ny}"));
    }
}
