//! The moving-map step (2.7) of the discrete track in time against the closed form of
//! `docs/model/moving_green.md` §4.1 (review R5 test 1): hand-made poles and maps (short Fourier
//! series over the bay), not a fit; and the stepper's state shapes.
use std::f64::consts::PI;

use num_complex::Complex64 as C;
use wheelrail_time::moving::{Column, MovingFit, MovingFitOptions, Role};
use wheelrail_time::rail::RailState;
use wheelrail_time::rail::{RailFit, RailFitOptions, RailStepper};
use wheelrail_time::vfit::RationalFit;

/// Bay of the closed-form tests (m).
pub(crate) const BAY_M: f64 = 0.6;

/// A column of the closed-form test: its pole, whether vertical, and the column as the crate
/// stores it (coefficients m = −2 ..= 2 of eq. 2.6).
struct TestColumn {
    pole: C,
    vertical: bool,
    column: Column,
}

/// The map of a column as Fourier terms (k_m in rad/m, coefficient), from its coefficients
/// and role (moving_green.md §2.3: Symmetric c = b = series; Output c = series, b = e_k;
/// Input c = e_k, b = series). Returns (c terms, b terms).
type Terms = Vec<(f64, [C; 2])>;
fn column_terms(col: &Column) -> (Terms, Terms) {
    let h = (col.coefficients.len() / 2) as f64;
    let eps = if col.antiperiodic { 0.5 } else { 0.0 };
    let series: Terms = col
        .coefficients
        .iter()
        .enumerate()
        .map(|(i, c)| (2.0 * PI * (i as f64 - h + eps) / BAY_M, *c))
        .collect();
    let unit = |k: usize| {
        let mut e = [C::new(0.0, 0.0); 2];
        e[k] = C::new(1.0, 0.0);
        vec![(0.0, e)]
    };
    match col.role {
        Role::Symmetric => (series.clone(), series),
        Role::Output(k) => (series, unit(k)),
        Role::Input(k) => (unit(k), series),
    }
}

/// Σ terms e^{ikx} (a map at rail position x).
fn map_at(terms: &Terms, x: f64) -> [C; 2] {
    let mut a = [C::new(0.0, 0.0); 2];
    for (k, c) in terms {
        let e = C::from_polar(1.0, k * x);
        a[0] += c[0] * e;
        a[1] += c[1] * e;
    }
    a
}

/// b·F of a column: vertical b₀N, lateral b₀T + b₁M (loads (T, N, M)).
fn b_dot(b: [C; 2], vertical: bool, f: [C; 3]) -> C {
    if vertical {
        b[0] * f[1]
    } else {
        b[0] * f[0] + b[1] * f[2]
    }
}

/// The hand-made realisation: a complex and a real vertical pole, a complex lateral pole;
/// the vertical complex pole with the two columns of the `Mean` split (output and input
/// series), the real one with an anti-periodic symmetric column, the lateral pole with a
/// symmetric and an input column (every role and both ε of eq. 2.6).
fn closed_form_columns() -> Vec<TestColumn> {
    let two_pi = 2.0 * PI;
    let pv = C::new(-15.0, 280.0) * two_pi;
    let pr = C::new(-150.0, 0.0) * two_pi;
    let pl = C::new(-40.0, 520.0) * two_pi;
    // Smooth, unequal coefficients, m = −2 ..= 2, scale s.
    let series = |s: f64, seed: f64, two: bool| -> Vec<[C; 2]> {
        (-2..=2)
            .map(|m| {
                let m = m as f64;
                let a = C::new((1.3 * m + seed).cos(), 0.6 * (0.7 * m - seed).sin()) * s
                    / (1.0 + m * m);
                let b = if two {
                    C::new(0.4 * (m + 2.0 * seed).sin(), (0.9 * m + seed).cos()) * 0.01 * s
                        / (1.0 + m * m)
                } else {
                    C::new(0.0, 0.0)
                };
                [a, b]
            })
            .collect()
    };
    // A real pole's map is real along the rail: ĉ_{−m} = ĉ_m* (anti-periodic: ĉ_{−m−1} =
    // ĉ_m*, m = −2 ..= 1; the m = 2 coefficient zero).
    let real_anti: Vec<[C; 2]> = {
        let a = [C::new(0.8, 0.3), C::new(1.0, -0.2)]; // m = −1, −2 → m = 0, 1 conj
        let z = C::new(0.0, 0.0);
        let s = 1e-4;
        vec![
            [a[1] * s, z],
            [a[0] * s, z],
            [a[0].conj() * s, z],
            [a[1].conj() * s, z],
            [z, z],
        ]
    };
    let col = |antiperiodic, coefficients, role| Column {
        antiperiodic,
        coefficients,
        role,
    };
    vec![
        TestColumn {
            pole: pv,
            vertical: true,
            column: col(false, series(1e-3, 0.3, false), Role::Output(0)),
        },
        TestColumn {
            pole: pv,
            vertical: true,
            column: col(false, series(0.5, 1.1, false), Role::Input(0)),
        },
        TestColumn {
            pole: pr,
            vertical: true,
            column: col(true, real_anti, Role::Symmetric),
        },
        TestColumn {
            pole: pl,
            vertical: false,
            column: col(false, series(2e-4, 0.7, true), Role::Symmetric),
        },
        TestColumn {
            pole: pl,
            vertical: false,
            column: col(false, series(1e-2, 2.3, true), Role::Input(1)),
        },
    ]
}

/// The columns as a [`RailFit`] whose moving part is that realisation (the bay-mean part is
/// unused by the moving stepper and left empty).
fn closed_form_fit(cols: &[TestColumn]) -> RailFit {
    let group = |vertical: bool| -> (Vec<C>, Vec<Vec<Column>>) {
        let mut poles: Vec<C> = Vec::new();
        let mut groups: Vec<Vec<Column>> = Vec::new();
        for c in cols.iter().filter(|c| c.vertical == vertical) {
            if poles.last() != Some(&c.pole) {
                poles.push(c.pole);
                groups.push(Vec::new());
            }
            if let Some(g) = groups.last_mut() {
                g.push(c.column.clone());
            }
        }
        (poles, groups)
    };
    let (vertical_poles, vertical) = group(true);
    let (lateral_poles, lateral) = group(false);
    RailFit {
        vertical: RationalFit {
            poles: vec![],
            residues: vec![vec![]],
        },
        lateral: RationalFit {
            poles: vec![],
            residues: vec![vec![]; 3],
        },
        max_relative_error: [0.0; 4],
        passivity_margin: 0.0,
        passivity_margin_freq_hz: 0.0,
        options: RailFitOptions::default(),
        moving: Some(Box::new(MovingFit {
            spacing_m: BAY_M,
            options: MovingFitOptions {
                positions: 4,
                factorisation: wheelrail_time::moving::Factorisation::Mean,
            },
            vertical_poles,
            lateral_poles,
            vertical,
            lateral,
            sample_error: [0.0; 4],
            midpoint_error: [0.0; 4],
        })),
    }
}

/// The exact output (u − u_ref, u̇) at time t of moving_green.md eqs (4.1)–(4.4): every
/// column driven from t = 0 by the load Σ_q A_q e^{iω_q t} (the constant part F0 = A at
/// ω = 0, from its periodic steady state (2.8) at x0; the rest from zero) moving at V from
/// x0, output u = Σ w Re(c z), u̇ = Σ w Re(c (p z + b·F)), w = 2 for a complex pole.
struct ClosedForm {
    cols: Vec<(C, bool, f64, Terms, Terms)>,
    loads: Vec<(f64, [C; 3])>,
    speed_m_s: f64,
    x0_m: f64,
    u_ref: [f64; 3],
}

impl ClosedForm {
    fn new(cols: &[TestColumn], loads: Vec<(f64, [C; 3])>, speed_m_s: f64, x0_m: f64) -> Self {
        let cols: Vec<(C, bool, f64, Terms, Terms)> = cols
            .iter()
            .map(|c| {
                let (ct, bt) = column_terms(&c.column);
                let w = if c.pole.im > 0.0 { 2.0 } else { 1.0 };
                (c.pole, c.vertical, w, ct, bt)
            })
            .collect();
        // u_ref (4.4): the mean over time of c(x0 + Vt) z_p(t) under the constant part, the
        // pairs k + k′ = 0 (at V = 0 the same pairs give the bay mean of c b F0/(−p)).
        let f0 = loads
            .iter()
            .filter(|(w, _)| *w == 0.0)
            .fold([C::new(0.0, 0.0); 3], |a, (_, f)| {
                [a[0] + f[0], a[1] + f[1], a[2] + f[2]]
            });
        let mut u_ref = [0.0; 3];
        for (p, vert, w, ct, bt) in &cols {
            for (kb, b) in bt {
                let zb = b_dot(*b, *vert, f0) / (C::new(0.0, kb * speed_m_s) - p);
                for (kc, c) in ct {
                    if (kb + kc).abs() < 1e-9 {
                        add_output(&mut u_ref, *vert, *w, *c, zb);
                    }
                }
            }
        }
        ClosedForm {
            cols,
            loads,
            speed_m_s,
            x0_m,
            u_ref,
        }
    }

    /// The load (T, N, M) at t (N, N, N m).
    fn load(&self, t: f64) -> [C; 3] {
        self.loads.iter().fold([C::new(0.0, 0.0); 3], |a, (w, f)| {
            let e = C::from_polar(1.0, w * t);
            [a[0] + f[0] * e, a[1] + f[1] * e, a[2] + f[2] * e]
        })
    }

    /// (u − u_ref, u̇) at t.
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let (v, x0) = (self.speed_m_s, self.x0_m);
        let x = x0 + v * t;
        let ft = self.load(t);
        let mut u = [0.0; 3];
        let mut ud = [0.0; 3];
        for (p, vert, w, ct, bt) in &self.cols {
            // z(t) = z_p(t) + e^{pt}(z(0) − z_p(0)), z(0) = z_p of the constant part (4.2).
            let mut z = C::new(0.0, 0.0);
            for (kb, b) in bt {
                let e0 = C::from_polar(1.0, kb * x0);
                for (wq, a) in &self.loads {
                    let nu = kb * v + wq;
                    let amp = b_dot(*b, *vert, *a) * e0 / (C::new(0.0, nu) - p);
                    z += amp * C::from_polar(1.0, nu * t);
                    if *wq != 0.0 {
                        z -= amp * (p * t).exp();
                    }
                }
            }
            let c = map_at(ct, x);
            let b = map_at(bt, x);
            let zd = p * z + b_dot(b, *vert, ft);
            add_output(&mut u, *vert, *w, c, z);
            add_output(&mut ud, *vert, *w, c, zd);
        }
        for (ui, r) in u.iter_mut().zip(self.u_ref) {
            *ui -= r;
        }
        (u, ud)
    }
}

/// u += w Re(c z) into (w2, w3, φ): vertical row w3; lateral rows w2, φ.
fn add_output(u: &mut [f64; 3], vertical: bool, w: f64, c: [C; 2], z: C) {
    if vertical {
        u[1] += w * (c[0] * z).re;
    } else {
        u[0] += w * (c[0] * z).re;
        u[2] += w * (c[1] * z).re;
    }
}

/// Drive the crate's stepper (the pass's path: `set_static_load`, `rest_at`, `free_at`,
/// the step's G and G_v, `commit_at`) with the load `cf.loads` (its constant part as F0, the
/// rest as f) for `n` steps of `h` s, and return the largest error of u − u_ref and of u̇
/// against the closed form, each relative to its largest value per dof (worst dof).
fn closed_form_error(cf: &ClosedForm, fit: &RailFit, h: f64, n: usize) -> (f64, f64) {
    let mut st = RailStepper::new(fit, h);
    let f0 = cf
        .loads
        .iter()
        .filter(|(w, _)| *w == 0.0)
        .fold([0.0; 3], |a, (_, f)| {
            [a[0] + f[0].re, a[1] + f[1].re, a[2] + f[2].re]
        });
    st.set_static_load(f0, cf.speed_m_s);
    let mut s: RailState = st.rest_at(cf.x0_m);
    let f = |k: usize| {
        let t = cf.load(k as f64 * h);
        [0, 1, 2].map(|i| t[i].re - f0[i])
    };
    let x = |k: usize| cf.x0_m + cf.speed_m_s * k as f64 * h;
    let (mut eu, mut ev, mut mu, mut mv) = ([0.0_f64; 3], [0.0_f64; 3], [0.0_f64; 3], [0.0_f64; 3]);
    for k in 0..n {
        let fr = st.free_at(&s, f(k), x(k), x(k + 1));
        let f1 = f(k + 1);
        let (ue, ve) = cf.at((k + 1) as f64 * h);
        for i in 0..3 {
            let u = fr.u[i] + (0..3).map(|j| fr.compliance[i][j] * f1[j]).sum::<f64>();
            let v = fr.v[i] + (0..3).map(|j| fr.admittance[i][j] * f1[j]).sum::<f64>();
            eu[i] = eu[i].max((u - ue[i]).abs());
            ev[i] = ev[i].max((v - ve[i]).abs());
            mu[i] = mu[i].max(ue[i].abs());
            mv[i] = mv[i].max(ve[i].abs());
        }
        st.commit_at(&mut s, f(k), f1, &fr);
    }
    let worst = |e: [f64; 3], m: [f64; 3]| (0..3).map(|i| e[i] / m[i]).fold(0.0, f64::max);
    (worst(eu, mu), worst(ev, mv))
}

/// The load of the closed-form tests: a constant (T0, N0, M0) and a harmonic at 120 Hz with a
/// phase per dof, as exponentials (ω, amplitude).
fn closed_form_loads(harmonic: bool) -> Vec<(f64, [C; 3])> {
    let mut l = vec![(0.0, [3000.0, 50_000.0, 200.0].map(|x| C::new(x, 0.0)))];
    if harmonic {
        let w = 2.0 * PI * 120.0;
        let a = [
            C::from_polar(800.0, 0.4),
            C::from_polar(1500.0, 0.0),
            C::from_polar(40.0, -0.7),
        ];
        l.push((w, a.map(|x| 0.5 * x)));
        l.push((-w, a.map(|x| 0.5 * x.conj())));
    }
    l
}

#[test]
fn moving_step_against_the_closed_form() {
    // moving_green.md §4.1 (review R5 test 1): the moving-map step (2.7) of the crate's
    // stepper, with a hand-made realisation (two vertical poles, one lateral; maps as
    // Fourier series over a 0.6 m bay, periodic and anti-periodic, every role), under a
    // constant load plus a 120 Hz harmonic moving at 27.8 m/s from x0 = 0.17 m, over 10 bays,
    // against the closed form (4.1)–(4.4): the error of u − u_ref and u̇ is O(h²) (FOH of
    // the product b F, §2.4): observed order from h, h/2, h/4 within 2 ± 0.3, and the error
    // at the finest step below 5e-5 (u) and 3e-4 (u̇) of the response.
    let cols = closed_form_columns();
    let fit = closed_form_fit(&cols);
    let v = 27.8;
    let cf = ClosedForm::new(&cols, closed_form_loads(true), v, 0.17);
    let duration = 10.0 * BAY_M / v;
    let mut errs = Vec::new();
    for q in 0..3 {
        let h = 1e-4 / f64::from(1 << q);
        let n = (duration / h).round() as usize;
        let e = closed_form_error(&cf, &fit, h, n);
        eprintln!(
            "closed form, h = {h:.3e} s: error u {:.3e}, u̇ {:.3e}",
            e.0, e.1
        );
        errs.push(e);
    }
    for w in errs.windows(2) {
        let (ou, ov) = ((w[0].0 / w[1].0).log2(), (w[0].1 / w[1].1).log2());
        eprintln!("observed order: u {ou:.3}, u̇ {ov:.3}");
        assert!((ou - 2.0).abs() < 0.3, "order of u {ou}");
        assert!((ov - 2.0).abs() < 0.3, "order of u̇ {ov}");
    }
    // Measured at h/4 = 25 µs: 1.45e-5 (u), 9.3e-5 (u̇).
    assert!(errs[2].0 < 5e-5 && errs[2].1 < 3e-4, "{:?}", errs[2]);
}

#[test]
fn frozen_moving_step_is_exact_under_a_constant_load() {
    // moving_green.md §4.1, V = 0: the maps stay at x0, the input b(x0)F is constant and the
    // FOH step is exact (time_domain.md §2.5): the stepper, started in the steady state
    // under F0 and loaded by a step f (the constant part doubled) at t = 0, equals the closed
    // form z(t) = z(0) + b(x0) f (e^{pt} − 1)/p to rounding (1e-10 of the response).
    let cols = closed_form_columns();
    let fit = closed_form_fit(&cols);
    let loads = closed_form_loads(false);
    let f0 = loads[0].1;
    let u_ref_f0 = ClosedForm::new(&cols, loads, 0.0, 0.23).u_ref;
    let h = 1e-4;
    let n = 500;
    let mut st = RailStepper::new(&fit, h);
    let f0r = f0.map(|x| x.re);
    st.set_static_load(f0r, 0.0);
    let mut s = st.rest_at(0.23);
    let (mut err, mut max) = (0.0_f64, 0.0_f64);
    for (i, r) in st
        .moving()
        .unwrap()
        .reference_displacement()
        .iter()
        .enumerate()
    {
        assert!(
            (r - u_ref_f0[i]).abs() <= 1e-12 * u_ref_f0[i].abs().max(1e-30),
            "u_ref {r} vs {}",
            u_ref_f0[i]
        );
    }
    for k in 0..n {
        let fr = st.free_at(&s, f0r, 0.23, 0.23);
        let t = (k + 1) as f64 * h;
        // Closed form: the steady state under F0 plus the response to the step F0 from zero.
        let mut u = [0.0; 3];
        for c in &cols {
            let (ct, bt) = column_terms(&c.column);
            let w = if c.pole.im > 0.0 { 2.0 } else { 1.0 };
            let b = map_at(&bt, 0.23);
            let cx = map_at(&ct, 0.23);
            let bf = b_dot(b, c.vertical, f0);
            let z = bf / (-c.pole) + bf * ((c.pole * t).exp() - 1.0) / c.pole;
            add_output(&mut u, c.vertical, w, cx, z);
        }
        for i in 0..3 {
            let got = fr.u[i] + (0..3).map(|j| fr.compliance[i][j] * f0r[j]).sum::<f64>();
            let expect = u[i] - u_ref_f0[i];
            err = err.max((got - expect).abs() / u[i].abs());
            max = max.max(expect.abs() / u[i].abs());
        }
        st.commit_at(&mut s, f0r, f0r, &fr);
    }
    eprintln!(
        "frozen, constant load: largest error {err:.3e} of |u| (u − u_ref up to {max:.3e} of |u|)"
    );
    assert!(err < 1e-10, "{err}");
}

/// A realisation whose `Output` and `Input` columns are anti-periodic (ε = 1 on the series,
/// the unit map periodic: ε_c ≠ ε_b, moving_green.md §2.5), with a periodic output column so
/// that u_ref ≠ 0, and an odd number of lateral columns (the last alone in its state pair).
fn mixed_eps_columns() -> Vec<TestColumn> {
    let two_pi = 2.0 * PI;
    let pv = C::new(-20.0, 190.0) * two_pi;
    let pl = C::new(-35.0, 430.0) * two_pi;
    let series = |s: f64, seed: f64| -> Vec<[C; 2]> {
        (-2..=2)
            .map(|m| {
                let m = m as f64;
                let d = s / (1.0 + m * m);
                [
                    C::new((1.1 * m + seed).cos(), 0.5 * (0.8 * m - seed).sin()) * d,
                    C::new(0.3 * (m + seed).sin(), 0.7 * (0.6 * m + 2.0 * seed).cos()) * d,
                ]
            })
            .collect()
    };
    let col = |antiperiodic, coefficients, role| Column {
        antiperiodic,
        coefficients,
        role,
    };
    let tc = |pole, vertical, column| TestColumn {
        pole,
        vertical,
        column,
    };
    vec![
        tc(pv, true, col(false, series(4e-4, 0.2), Role::Output(0))),
        tc(pv, true, col(true, series(1e-3, 0.9), Role::Output(0))),
        tc(pv, true, col(true, series(1e-3, 1.7), Role::Input(0))),
        tc(pl, false, col(true, series(3e-4, 0.4), Role::Output(1))),
        tc(pl, false, col(true, series(3e-4, 2.6), Role::Input(0))),
        tc(pl, false, col(false, series(2e-2, 1.3), Role::Symmetric)),
    ]
}

#[test]
fn antiperiodic_output_and_input_columns_against_the_closed_form() {
    // moving_green.md §2.5 (2.8), (2.10), §4.1: in an anti-periodic `Output` or `Input`
    // column only the series carries ε = 1; its unit map is periodic, so the column's input
    // has the wavenumbers 2πm/L (Output) and it has no pair k_c + k_b = 0 in u_ref. The
    // closed form (4.1)–(4.4) takes each map's own wavenumbers; the stepper (u_ref of
    // `set_static_load`, the start state of `rest_at`, the step 2.7) must equal it: u_ref to
    // 1e-12, the pass at the closed-form test's order 2 and error bounds. (With ε applied to
    // both maps, u_ref had a spurious term and the start state a wrong input phase.)
    let cols = mixed_eps_columns();
    let fit = closed_form_fit(&cols);
    let v = 27.8;
    let cf = ClosedForm::new(&cols, closed_form_loads(true), v, 0.17);
    let f0 = closed_form_loads(false)[0].1.map(|x| x.re);
    let mut st = RailStepper::new(&fit, 1e-4);
    st.set_static_load(f0, v);
    let u_ref = st.moving().unwrap().reference_displacement();
    eprintln!("u_ref stepper {u_ref:?}, closed form {:?}", cf.u_ref);
    for i in 0..3 {
        assert!(
            (u_ref[i] - cf.u_ref[i]).abs() <= 1e-12 * cf.u_ref[i].abs().max(1e-30),
            "u_ref[{i}] {} vs {}",
            u_ref[i],
            cf.u_ref[i]
        );
    }
    let duration = 10.0 * BAY_M / v;
    let mut errs = Vec::new();
    for q in 1..3 {
        let h = 1e-4 / f64::from(1 << q);
        let e = closed_form_error(&cf, &fit, h, (duration / h).round() as usize);
        eprintln!("mixed ε, h = {h:.3e} s: error u {:.3e}, u̇ {:.3e}", e.0, e.1);
        errs.push(e);
    }
    let (ou, ov) = (
        (errs[0].0 / errs[1].0).log2(),
        (errs[0].1 / errs[1].1).log2(),
    );
    eprintln!("observed order: u {ou:.3}, u̇ {ov:.3}");
    assert!(
        (ou - 2.0).abs() < 0.3 && (ov - 2.0).abs() < 0.3,
        "{ou} {ov}"
    );
    assert!(errs[1].0 < 5e-5 && errs[1].1 < 3e-4, "{:?}", errs[1]);
}

#[test]
fn rest_has_the_shape_of_the_moving_columns() {
    // moving_green.md §2.4: a moving rail has one state per column (3 vertical columns on 2
    // poles, 3 lateral columns in 2 pairs here), not one per bay-mean pole (none in this
    // hand-made fit). `rest()` is the zero state of that shape, and it is the periodic state
    // (2.8) under a zero static load at any position (an independent construction: the
    // closed form's state is zero under a zero load).
    let mut cols = closed_form_columns();
    cols.extend(
        mixed_eps_columns()
            .into_iter()
            .filter(|c| !c.vertical)
            .take(1),
    );
    let fit = closed_form_fit(&cols);
    let st = RailStepper::new(&fit, 1e-4);
    let zero = st.rest();
    assert_eq!(zero.vertical.len(), 3);
    assert_eq!(zero.lateral.len(), 2);
    assert!(zero.vertical.iter().all(|z| z.norm() == 0.0));
    assert!(zero.lateral.iter().flatten().all(|z| z.norm() == 0.0));
    for x in [0.0, 0.17, 0.95] {
        assert_eq!(st.rest_at(x), zero, "x = {x}");
    }
    let mut loaded = st.clone();
    loaded.set_static_load([3000.0, 50_000.0, 200.0], 27.8);
    let r = loaded.rest_at(0.17);
    assert_eq!(r.vertical.len(), zero.vertical.len());
    assert_eq!(r.lateral.len(), zero.lateral.len());
    // The unused second slot of the last lateral pair stays zero.
    assert_eq!(r.lateral[1][1], C::new(0.0, 0.0));
}

#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "state of another realisation")]
fn a_state_of_another_shape_is_refused() {
    // moving_green.md §2.4: the step zips the columns with the state; a state of another
    // shape (here the fixed realisation's, one per pole of a continuous-like fit) would be
    // truncated silently — debug builds refuse it.
    let fit = closed_form_fit(&closed_form_columns());
    let st = RailStepper::new(&fit, 1e-4);
    let wrong = RailState {
        vertical: vec![C::new(0.0, 0.0); 2],
        lateral: vec![[C::new(0.0, 0.0); 2]; 1],
    };
    let _ = st.free_at(&wrong, [0.0; 3], 0.0, 1e-3);
}

#[test]
fn a_malformed_moving_fit_is_refused_by_check_and_by_the_pass() {
    // moving_green.md §2.3–2.4: the realisation zips the poles with their column groups and
    // reads 2·(positions/2) + 1 coefficients per column; a fit of another shape would lose
    // columns silently in a release build. `MovingFit::check` names the broken count, and
    // `Pass::new` refuses such a fit with that error.
    let good = closed_form_fit(&closed_form_columns());
    let m = good.moving.as_deref().expect("a moving fit");
    assert!(m.check().is_ok(), "{:?}", m.check());
    let want = 2 * (m.options.positions / 2) + 1;
    assert_eq!(m.vertical[0][0].coefficients.len(), want);

    // one group fewer than poles
    let mut groups = m.clone();
    groups.vertical.pop();
    refused(
        groups.check(),
        "vertical column groups",
        m.vertical.len() - 1,
        m.vertical_poles.len(),
    );
    // a column's series one coefficient short
    let mut series = m.clone();
    series.vertical[0][0].coefficients.pop();
    refused(series.check(), "coefficients", want - 1, want);

    // the pass refuses the broken fit before it realises it
    let mut fit = good.clone();
    fit.moving = Some(Box::new(series));
    let model = wheelrail::Model::reference();
    let pass = wheelrail_time::pass::Pass::new(
        &model,
        &fit,
        wheelrail_time::roughness::Roughness::Smooth,
        wheelrail_time::pass::PassOptions {
            duration_s: 1e-3,
            ..Default::default()
        },
    );
    assert!(
        matches!(
            pass,
            Err(wheelrail_time::Error::InvalidParameter { name, .. }) if name.contains("coefficients")
        ),
        "malformed moving fit accepted by Pass::new"
    );
}

/// `r` is the `InvalidParameter` of [`MovingFit::check`] naming `what`, with the count `value`
/// and the allowed count `allowed` first in its text.
fn refused(r: wheelrail_time::Result<()>, what: &str, value: usize, allowed: usize) {
    match r {
        Err(wheelrail_time::Error::InvalidParameter {
            name,
            value: v,
            allowed: a,
        }) => {
            assert!(name.contains(what), "{name}");
            assert_eq!(v as usize, value, "{name}");
            assert!(a.starts_with(&allowed.to_string()), "{a}");
        }
        other => panic!("{what}: not refused: {other:?}"),
    }
}
