//! The growth map's W′-only kernel (`docs/model/coupling.md` §2.9) against the general
//! path: W′ of `SinglePointCase::solve` (the path of `Case::solve`; Δ and ψ together, as the
//! map takes them) over many (f, K), both assembly forms, the locked contact point and
//! another speed; and `growth_map` itself against the same, also where the kernel does not
//! apply.

use num_complex::Complex64;
use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::coupling::single_point::{Input, KernelFrequency, Response};
use wheelrail::numerics::laplace_s;
use wheelrail::numerics::linalg::Lu;
use wheelrail::params::{CouplingForm, FrequencyGrid, Model, RigidWheelset, Spacing, WheelModel};
use wheelrail::study::growth_map;
use wheelrail::track::receptance::{RailReceptance, Track};

/// Tolerance on |W′_kernel − W′_full| relative to Σ|terms| of the full W′ (its six terms,
/// coupling.md §4): the scale of W′'s rounding. W′ is a sum of terms that cancel (by 50×
/// with the contact point locked), and both paths carry the system's rounding on that
/// scale; Re W′ near the zero contour is compared on the same scale.
const TOL: f64 = 1e-12;

fn freqs(n: usize) -> Vec<f64> {
    FrequencyGrid {
        start_hz: 5.0,
        stop_hz: 5000.0,
        points: n,
        spacing: Spacing::Log,
    }
    .frequencies_hz()
}

/// The deck's Δ and ψ as one input (the map's).
fn both(case: &SinglePointCase) -> Input {
    let [d, p] = case.deck_inputs();
    Input {
        displacement_m: d.displacement_m,
        rotation_rad: p.rotation_rad,
    }
}

/// The general response to the deck's Δ and ψ together.
fn full(case: &SinglePointCase, rail: &RailReceptance) -> Response {
    case.solve(rail, &[both(case)]).expect("solve")[0]
}

/// Σ|terms| of a response's W′.
fn scale(r: &Response) -> f64 {
    r.w_terms.iter().map(|v| v.norm()).sum()
}

#[test]
fn kernel_equals_the_general_solve() {
    let fs = freqs(120);
    let mut worst = (0.0f64, CouplingForm::Corrected, 0.0, 0.0);
    let mut count = 0usize;
    for (form, speed, locked) in [
        (CouplingForm::Corrected, 27.8, false),
        (CouplingForm::TrackLiteral, 27.8, false),
        (CouplingForm::Corrected, 12.0, true),
    ] {
        let mut base = Model::reference();
        base.coupling.form = form;
        base.operating.speed_m_s = speed;
        let rails = Track::new(&base).expect("track").sweep(&fs).expect("sweep");
        for k in [5.0, 20.0, 21.0, 37.5, 60.0, 100.0] {
            let mut m = base;
            m.operating.conformity = k;
            let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
            let law = case.law(100.0).expect("law");
            let inp = both(&case);
            // the locked contact point through the loop itself (no deck key locks it)
            let sys = if locked {
                case.system().with_fixed_contact()
            } else {
                *case.system()
            };
            let kernel = if locked {
                sys.growth_kernel(&law, &inp)
            } else {
                case.growth_kernel(&inp).expect("high spin, fixed wheel")
            };
            for r in &rails {
                let x = if locked {
                    sys.solve(r.freq_hz, &r.reference_matrix(), &law, &[inp])
                        .expect("solve")[0]
                } else {
                    full(&case, r)
                };
                let y = kernel.w_w(&KernelFrequency::of(r)).expect("kernel");
                let e = (x.w_w - y).norm() / scale(&x);
                if e > worst.0 {
                    worst = (e, form, k, r.freq_hz);
                }
                count += 1;
            }
        }
    }
    assert_eq!(count, 3 * 6 * 120);
    assert!(worst.0 <= TOL, "worst relative difference {worst:?}");
}

#[test]
fn growth_map_equals_the_general_solve() {
    // the map as Fig. 7 computes it (the kernel) and, for low spin, the general path
    let m = Model::reference();
    let fs = freqs(40);
    let rails = Track::new(&m).expect("track").sweep(&fs).expect("sweep");
    let ks = [20.0, 33.0, 71.0];
    for which in [ContactModel::HighSpin, ContactModel::LowSpin] {
        let z = growth_map(&m, which, &ks, &rails).expect("map");
        for (j, k) in ks.iter().enumerate() {
            let mut mk = m;
            mk.operating.conformity = *k;
            let case = SinglePointCase::new(&mk, which).expect("case");
            for (i, r) in rails.iter().enumerate() {
                let x = full(&case, r);
                if which == ContactModel::LowSpin {
                    assert_eq!(
                        z[j][i].to_bits(),
                        x.w_w.re.to_bits(),
                        "low spin: the general path itself"
                    );
                }
                assert!(
                    (z[j][i] - x.w_w.re).abs() <= TOL * scale(&x),
                    "{which:?} K={k} {} Hz: {} vs {}",
                    r.freq_hz,
                    z[j][i],
                    x.w_w.re
                );
            }
        }
    }
}

#[test]
fn kernel_is_refused_where_it_does_not_apply() {
    let m = Model::reference();
    let low = SinglePointCase::new(&m, ContactModel::LowSpin).expect("case");
    assert!(
        low.growth_kernel(&both(&low)).is_none(),
        "low spin: the law depends on f"
    );
    let mut mr = m;
    mr.wheel_model = WheelModel::Rigid(RigidWheelset::coach_920mm());
    let high = SinglePointCase::new(&mr, ContactModel::HighSpin).expect("case");
    assert!(high.growth_kernel(&both(&high)).is_none(), "a moving wheel");
    // the map with the moving wheel takes the general path, bit for bit
    let rails = Track::new(&mr)
        .expect("track")
        .sweep(&freqs(8))
        .expect("sweep");
    let z = growth_map(
        &mr,
        ContactModel::HighSpin,
        &[mr.operating.conformity],
        &rails,
    )
    .expect("map");
    for (i, r) in rails.iter().enumerate() {
        assert_eq!(
            z[0][i].to_bits(),
            full(&high, r).w_w.re.to_bits(),
            "{} Hz",
            r.freq_hz
        );
    }
}

#[test]
fn two_point_map_is_the_response_w() {
    // the two-point map: Re(W′_A + W′_B) of the deck's ripple (Δ, ψ) at A and B; W′ is
    // linear in the ripple, so it is the sum of the deck's responses to Δ alone and ψ alone
    // (`Case::solve_deck`), to rounding on the scale of those two
    use wheelrail::case::{Case, TwoPointCase};
    let m = Model::reference();
    let rails = Track::new(&m)
        .expect("track")
        .sweep(&freqs(12))
        .expect("sweep");
    let ks = [21.0, 40.0];
    let z = growth_map(&m, ContactModel::TwoPoint, &ks, &rails).expect("map");
    for (j, k) in ks.iter().enumerate() {
        let mut mk = m;
        mk.operating.conformity = *k;
        let case = Case::Two(TwoPointCase::new(&mk).expect("case"));
        for (i, rail) in rails.iter().enumerate() {
            let [d, p] = case.solve_deck(rail).expect("solve");
            let (wd, wp) = (d.w_w(), p.w_w());
            let sc = wd.norm() + wp.norm();
            assert!(
                (z[j][i] - (wd + wp).re).abs() <= TOL * sc,
                "K={k} {} Hz: {} vs {}",
                rail.freq_hz,
                z[j][i],
                (wd + wp).re
            );
        }
    }
}

/// W′ of the uncondensed loop: the pivoted 8 × 8 LU of `SinglePoint::system` (coupling.md
/// §2.4), an implementation independent of the condensation (§2.7) and of the kernel (§2.9).
fn w_uncondensed(case: &SinglePointCase, rail: &RailReceptance, inp: &Input) -> (Complex64, f64) {
    let law = case.law(rail.freq_hz).expect("law");
    let sys = case.system();
    let s = laplace_s(rail.freq_hz);
    let a = sys.system(s, &rail.reference_matrix(), &law);
    let x = Lu::new(a).expect("regular").solve(&sys.rhs(inp));
    let r = sys.response(s, x);
    (r.w_w, scale(&r))
}

/// The kernel over the Fig. 7 grid (81 K × 200 f, 20–2500 Hz) against the uncondensed
/// 8 × 8 LU, to 1e-12 of Σ|terms|; on the reference track every frequency takes the
/// H_R⁻¹ form of §2.9 (the cancellation ratio of the lateral block is reported).
#[test]
fn kernel_equals_the_uncondensed_lu_on_the_fig7_grid() {
    let m = Model::reference();
    let fs = FrequencyGrid {
        start_hz: 20.0,
        stop_hz: 2500.0,
        points: 200,
        spacing: Spacing::Log,
    }
    .frequencies_hz();
    let rails = Track::new(&m).expect("track").sweep(&fs).expect("sweep");
    let at: Vec<KernelFrequency> = rails.iter().map(KernelFrequency::of).collect();
    assert!(at.iter().all(KernelFrequency::uses_inverse), "H_R⁻¹ form");
    let ratio = rails
        .iter()
        .map(|r| {
            (r.h22 * r.h44 - r.h24 * r.h24).norm()
                / (r.h22.norm() * r.h44.norm() + r.h24.norm_sqr())
        })
        .fold(f64::INFINITY, f64::min);
    let mut worst = (0.0f64, 0.0, 0.0);
    for j in 0..81 {
        let mut mk = m;
        mk.operating.conformity = 20.0 + j as f64;
        let case = SinglePointCase::new(&mk, ContactModel::HighSpin).expect("case");
        let inp = both(&case);
        let kernel = case.growth_kernel(&inp).expect("kernel");
        let re = kernel.re_w_w(&at).expect("kernel");
        for (i, r) in rails.iter().enumerate() {
            let (w, sc) = w_uncondensed(&case, r, &inp);
            let y = kernel.w_w(&at[i]).expect("kernel");
            assert_eq!(re[i].to_bits(), y.re.to_bits(), "re_w_w is w_w's real part");
            let e = (w - y).norm() / sc;
            if e > worst.0 {
                worst = (e, mk.operating.conformity, r.freq_hz);
            }
        }
    }
    println!("kernel vs 8×8 LU: worst {worst:?}; smallest block ratio {ratio:.3e}");
    assert!(worst.0 <= TOL, "worst relative difference {worst:?}");
}

/// Where the lateral–torsional block of H_R nearly cancels (a receptance made so, below
/// `KernelFrequency::MIN_BLOCK_RATIO`), the kernel keeps the I − H_R G form and still
/// equals the uncondensed LU; just above the ratio it takes the inverse form, also equal.
#[test]
fn kernel_keeps_the_direct_form_for_an_ill_conditioned_receptance() {
    let m = Model::reference();
    let rails = Track::new(&m)
        .expect("track")
        .sweep(&freqs(30))
        .expect("sweep");
    let case = SinglePointCase::new(&m, ContactModel::HighSpin).expect("case");
    let inp = both(&case);
    let kernel = case.growth_kernel(&inp).expect("kernel");
    for r in &rails {
        // H24² = H22 H44 (1 − ε): block ratio ≈ ε/2
        for (eps, inverse) in [(1e-6, false), (1e-2, true)] {
            let mut q = *r;
            q.h24 = (r.h22 * r.h44 * (1.0 - eps)).sqrt();
            let at = KernelFrequency::of(&q);
            assert_eq!(at.uses_inverse(), inverse, "ε = {eps}, {} Hz", r.freq_hz);
            let (w, sc) = w_uncondensed(&case, &q, &inp);
            let y = kernel.w_w(&at).expect("kernel");
            assert!(
                (w - y).norm() <= TOL * sc,
                "ε = {eps}, {} Hz: {y} vs {w}",
                r.freq_hz
            );
        }
    }
}
