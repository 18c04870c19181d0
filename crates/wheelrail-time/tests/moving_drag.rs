//! The rolling drag of the discrete track in time (`docs/model/moving_green.md` §4.2): the mean
//! power into the rail of the smooth periodic state, the pass against the realisation's closed
//! form, and its budget against the core's Floquet receptance.
use std::f64::consts::PI;

use num_complex::Complex64 as C;
use wheelrail::Model;
use wheelrail_time::moving::{discrete_receptances, MovingFitOptions};
use wheelrail_time::pass::{Pass, PassOptions};
use wheelrail_time::rail::{RailFit, RailFitOptions, RailStepper};
use wheelrail_time::roughness::Roughness;

use crate::common::go;

use crate::moving_closed_form::BAY_M;
use crate::moving_green::{discrete_causal, fit};

/// The bay mean over 32 positions of the core's causal Floquet receptance at `freq_hz`, as
/// the 3 × 3 matrix of [`RailFit::receptance`] ((T, N, M) → (w2, w3, φ)).
fn floquet_bay_mean(model: &Model, freq_hz: f64) -> [[C; 3]; 3] {
    let n = 32;
    let xs: Vec<f64> = (0..n).map(|k| BAY_M * k as f64 / n as f64).collect();
    let rec = discrete_receptances(model, &[freq_hz], &xs).unwrap();
    let z = C::new(0.0, 0.0);
    let mut m = [[z; 3]; 3];
    for r in rec.iter().map(|r| r[0]) {
        let a = [[r.h22, z, r.h24], [z, r.h33, z], [r.h24, z, r.h44]];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += a[i][j] / n as f64;
            }
        }
    }
    m
}

/// −2 Σ_n nΩ Re(i F̂ᴴ H F̂)/… : the mean power of the load harmonics `fh[n]` (n ≥ 1, at nΩ)
/// into a time-invariant receptance `h(n)`: Σ_{n≥1} 2 Re(F̂_nᴴ i nΩ H(nΩ) F̂_n) (W).
fn invariant_power(fh: &[[C; 3]], om: f64, h: impl Fn(usize) -> [[C; 3]; 3]) -> f64 {
    let mut p = 0.0;
    for (n, f) in fh.iter().enumerate().skip(1) {
        let hm = h(n);
        let w = C::new(0.0, n as f64 * om);
        for i in 0..3 {
            for j in 0..3 {
                p += 2.0 * (f[i].conj() * w * hm[i][j] * f[j]).re;
            }
        }
    }
    p
}

/// The rolling-drag budget of the smooth pass's periodic state on the discrete track
/// (moving_green.md §4.2), all in W: the pass's mean rail power over its last 5 bays and its
/// split F0·⟨u̇⟩ / ⟨f·u̇⟩; the same from the closed form (2.10) of the realisation's periodic
/// state under the pass's load harmonics (total and per dof T, N, M); under F0 alone; the
/// time-invariant part (bay-mean receptance) with the fit and with the core's Floquet bay
/// mean (harmonics n ≤ 12).
#[derive(Debug)]
struct DragBudget {
    pass_w: f64,
    pass_static_w: f64,
    pass_fluctuation_w: f64,
    closed_w: f64,
    closed_dof_w: [f64; 3],
    static_only_w: f64,
    invariant_fit_w: f64,
    invariant_floquet_w: f64,
}

fn drag_budget(model: &Model, fit: &RailFit) -> DragBudget {
    let v = model.operating.speed_m_s;
    let per_bay = 2160;
    let h = BAY_M / v / per_bay as f64;
    let bays = 12;
    let last = 5;
    let pass = Pass::new(
        model,
        fit,
        Roughness::Smooth,
        PassOptions {
            step_s: h,
            duration_s: bays as f64 * per_bay as f64 * h,
            record_every: 100,
            ..Default::default()
        },
    )
    .unwrap()
    .keep_rail_loads(true);
    let (h, steps) = pass.step();
    assert_eq!(steps, bays * per_bay);
    let n1 = steps - last * per_bay;
    let mut st = pass.start();
    pass.advance(&mut st, n1, &mut go()).unwrap();
    let (w1, wf1) = (st.energy.rail_j, st.energy.rail_fluctuation_j);
    pass.advance(&mut st, steps - n1, &mut go()).unwrap();
    let span = (steps - n1) as f64 * h;
    let pass_w = (st.energy.rail_j - w1) / span;
    let pass_fluctuation_w = (st.energy.rail_fluctuation_j - wf1) / span;
    let loads = st.loads.clone().unwrap();
    // F0 as the pass computes it (the static contact's rail loads).
    let c = pass.contact();
    let f0 = c.rail_loads(
        c.load_n,
        pass.steady().q[1],
        &c.kinematics([0.0; 3], 0.0, 0.0),
    );
    // Load harmonics f̂_n of the last bays (loads[k] is f at t_{k+1}), n = 0 … 24.
    let om = 2.0 * PI * v / BAY_M;
    let tail = &loads[n1..];
    let fh: Vec<[C; 3]> = (0..=24)
        .map(|n| {
            let mut a = [C::new(0.0, 0.0); 3];
            for (k, f) in tail.iter().enumerate() {
                let t = (n1 + k + 1) as f64 * h;
                let e = C::from_polar(1.0 / tail.len() as f64, -(n as f64) * om * t);
                for i in 0..3 {
                    a[i] += f[i] * e;
                }
            }
            a
        })
        .collect();
    // The realisation's periodic state (2.10) under F0 + Σ f̂_n e^{inΩt}: ⟨F·u̇⟩ over a bay.
    let mut rs = RailStepper::new(fit, h);
    rs.set_static_load(f0, v);
    let mut harm: Vec<(i64, [C; 3])> = Vec::new();
    for (n, f) in fh.iter().enumerate() {
        let fn_ = if n == 0 {
            [0, 1, 2].map(|i| f[i] + f0[i])
        } else {
            *f
        };
        harm.push((n as i64, fn_));
        if n > 0 {
            harm.push((-(n as i64), fn_.map(|x| x.conj())));
        }
    }
    let s = 256;
    let mean_power = |harm: &[(i64, [C; 3])]| -> [f64; 3] {
        let mut p = [0.0; 3];
        for k in 0..s {
            let t = k as f64 * BAY_M / v / s as f64;
            let hk: Vec<(i64, [C; 3])> = harm
                .iter()
                .map(|(n, f)| (*n, f.map(|x| x * C::from_polar(1.0, *n as f64 * om * t))))
                .collect();
            let x = v * t;
            let state = rs.rest_periodic(x, &hk).unwrap();
            let ft: [f64; 3] = [0, 1, 2].map(|i| hk.iter().map(|(_, f)| f[i]).sum::<C>().re);
            let (_, ud, _) = rs
                .moving_output(&state, [0, 1, 2].map(|i| ft[i] - f0[i]), x)
                .unwrap();
            for i in 0..3 {
                p[i] += ft[i] * ud[i] / s as f64;
            }
        }
        p
    };
    let closed_dof_w = mean_power(&harm);
    let freq = |n: usize| n as f64 * om / (2.0 * PI);
    for n in 1..=6 {
        let one = |h: [[C; 3]; 3]| invariant_power(&[fh[0], fh[n]], om * n as f64, |_| h);
        eprintln!(
            "  n = {n} ({:.1} Hz): f̂ {:.2} {:.2} {:.2} N; invariant power fit {:.4e} W, Floquet {:.4e} W",
            freq(n),
            fh[n][0],
            fh[n][1],
            fh[n][2],
            one(fit.receptance(freq(n))),
            one(floquet_bay_mean(model, freq(n)))
        );
    }
    DragBudget {
        pass_w,
        pass_static_w: pass_w - pass_fluctuation_w,
        pass_fluctuation_w,
        closed_w: closed_dof_w.iter().sum(),
        closed_dof_w,
        static_only_w: mean_power(&[(0, f0.map(|x| C::new(x, 0.0)))]).iter().sum(),
        invariant_fit_w: invariant_power(&fh[..=12], om, |n| fit.receptance(freq(n))),
        invariant_floquet_w: invariant_power(&fh[..=12], om, |n| floquet_bay_mean(model, freq(n))),
    }
}

#[test]
fn rolling_drag_of_the_realisation_in_closed_form() {
    // moving_green.md §4.2 (review R1.5): the mean rail power of the smooth pass's periodic
    // state (L = 0.6 m, 27.8 m/s, causal deck, `Mean` split) is negative, and this test pins
    // where that comes from (measured: pass −0.2424 W, closed form −0.2422 W; F0 alone
    // 4e-13 W; time-invariant part fit 0.1129 W, Floquet 0.1127 W):
    // (1) the pass's mean power equals the closed form (2.10) of its realisation's periodic
    //     state under the pass's own load harmonics, to 1 % of |P| (not a step or start error);
    // (2) under the constant load F0 alone the `Mean` realisation's mean power is zero
    //     (1e-9 W: the frozen kernel has no drag of its own, §4.2);
    // (3) the time-invariant part (bay-mean receptance) is positive and the fit's equals the
    //     core's Floquet one to 1 % (the fit is passive and accurate at the lines nΩ);
    // (4) so the negative total is the parametric part of the time-varying maps (< 0).
    let model = discrete_causal(BAY_M);
    let b = drag_budget(&model, fit());
    eprintln!(
        "pass {:.5} W (F0·⟨u̇⟩ {:.5}, ⟨f·u̇⟩ {:.5}); closed form {:.5} W (T, N, M: {:.5?}); F0 alone {:.2e} W; time-invariant part fit {:.5} / Floquet {:.5} W",
        b.pass_w,
        b.pass_static_w,
        b.pass_fluctuation_w,
        b.closed_w,
        b.closed_dof_w,
        b.static_only_w,
        b.invariant_fit_w,
        b.invariant_floquet_w
    );
    assert!(
        (b.pass_w - b.closed_w).abs() < 0.01 * b.closed_w.abs(),
        "pass {} W vs closed form {} W",
        b.pass_w,
        b.closed_w
    );
    assert!(b.static_only_w.abs() < 1e-9, "{}", b.static_only_w);
    assert!(b.invariant_floquet_w > 0.0);
    assert!(
        (b.invariant_fit_w - b.invariant_floquet_w).abs() < 0.01 * b.invariant_floquet_w,
        "invariant part: fit {} W vs Floquet {} W",
        b.invariant_fit_w,
        b.invariant_floquet_w
    );
    // If this fails the rolling drag's sign has changed: update moving_green.md §4.2.
    assert!(
        b.closed_w - b.invariant_fit_w < 0.0,
        "parametric part {} W",
        b.closed_w - b.invariant_fit_w
    );
}

#[test]
#[ignore = "exploration (moving_green.md §4.2): the drag budget of the Output and Symmetric splits"]
fn rolling_drag_of_the_other_splits() {
    let model = discrete_causal(BAY_M);
    for f in [
        wheelrail_time::moving::Factorisation::Output,
        wheelrail_time::moving::Factorisation::Symmetric,
    ] {
        let fit = wheelrail_time::moving::fit_discrete(
            &model,
            RailFitOptions {
                tolerance: 1e3,
                ..Default::default()
            },
            MovingFitOptions {
                factorisation: f,
                ..Default::default()
            },
        )
        .unwrap();
        let b = drag_budget(&model, &fit);
        eprintln!("{f:?}: {b:?}");
    }
}
