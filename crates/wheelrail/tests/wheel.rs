//! The wheel at the contact (`docs/model/wheel.md`): fixed, rigid wheelset, modal wheel —
//! against limits, an independent rigid-body and lumped-system computation, reciprocity,
//! passivity and the validation rules.

use num_complex::Complex64 as C;
use std::f64::consts::PI;
use wheelrail::wheel::{to_rail_axes, ModalWheel, RigidWheelset, Rolling, WheelMode, WheelModel};
use wheelrail::Error;

fn rel(a: C, b: C) -> f64 {
    (a - b).norm() / b.norm()
}

fn log_grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// −Im H positive semidefinite (all principal minors ≥ −1e-12 × scale) and H = Hᵀ (1e-15).
fn assert_passive_reciprocal(h: &[[C; 3]; 3], what: &str) {
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (h[i][j] - h[j][i]).norm() <= 1e-15 * h[i][j].norm().max(1e-300),
                "{what}: H not symmetric"
            );
        }
    }
    let a: [[f64; 3]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| -h[i][j].im));
    let s = a[0][0].abs().max(a[1][1].abs()).max(a[2][2].abs());
    for i in 0..3 {
        assert!(
            a[i][i] >= -1e-12 * s,
            "{what}: −Im H[{i}][{i}] = {}",
            a[i][i]
        );
        for j in (i + 1)..3 {
            let m = a[i][i] * a[j][j] - a[i][j] * a[j][i];
            assert!(
                m >= -1e-12 * (a[i][i] * a[j][j]).abs().max(1e-300),
                "{what}: minor ({i},{j}) = {m}"
            );
        }
    }
}

#[test]
fn fixed_wheel_has_zero_receptance() {
    let h = WheelModel::Fixed.receptance(500.0).unwrap();
    assert!(h.iter().flatten().all(|z| z.norm() == 0.0));
    assert!(WheelModel::Fixed.is_fixed() && WheelModel::default().is_fixed());
    assert!(matches!(
        WheelModel::Fixed.receptance(-1.0),
        Err(Error::InvalidParameter { .. })
    ));
}

/// Rigid mass limit (`wheel.md` §3): without suspension H_W equals an independent rigid-body
/// computation J(−ω²M)⁻¹Jᵀ, DOFs (Y, Z, Φ) at the axle centre, M = diag(M_y, 2m_u, I_x),
/// J = [[1, 0, −r₀], [0, 1, −b₀], [0, 0, 1]] (1e-14), and the review's one-wheel numbers
/// (H22 −1.8757e-9, H23 −7.8026e-10, H24 1.0404e-9, H33 −2.6693e-9, H34 1.6962e-9,
/// H44 −2.2616e-9 m/N… at 100 Hz, ×1e-2 at 1 kHz; 5 digits: 1e-4); with the default
/// suspension H33 within 1 % of the rigid limit above 100 Hz (there 2k_p/(Mω²) < 0.34 % and
/// 2c_p/(Mω) < 0.71 %), and the other entries unchanged (1e-15). Passive and reciprocal.
#[test]
fn rigid_wheelset_is_a_mass_at_the_contact() {
    let r = RigidWheelset::coach_920mm();
    let free = RigidWheelset {
        primary_stiffness_n_per_m: 0.0,
        primary_damping_n_s_per_m: 0.0,
        ..r
    };
    let (my, mz, ix) = (
        r.lateral_mass_kg,
        2.0 * r.unsprung_mass_kg,
        r.roll_inertia_kg_m2,
    );
    let (r0, b0) = (r.rolling_radius_m, r.contact_offset_m);
    let j = [[1.0, 0.0, -r0], [0.0, 1.0, -b0], [0.0, 0.0, 1.0]];
    let minv = [1.0 / my, 1.0 / mz, 1.0 / ix];
    for &f in &log_grid(20.0, 3000.0, 40) {
        let w = 2.0 * PI * f;
        let h = free.receptance(f).unwrap();
        for a in 0..3 {
            for b in 0..3 {
                let g: f64 = (0..3).map(|k| j[a][k] * minv[k] * j[b][k]).sum::<f64>() / (-w * w);
                assert!(
                    (h[a][b].re - g).abs() <= 1e-14 * g.abs().max(1e-300) && h[a][b].im == 0.0,
                    "{f} Hz ({a},{b}): {} vs {g}",
                    h[a][b]
                );
            }
        }
        let hs = r.receptance(f).unwrap();
        if f > 100.0 {
            assert!(
                rel(hs[1][1], h[1][1]) < 1e-2,
                "{f} Hz: {}",
                rel(hs[1][1], h[1][1])
            );
        }
        for (a, b) in [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2)] {
            assert!(rel(hs[a][b], h[a][b]) < 1e-15, "{f} Hz ({a},{b})");
        }
        assert_passive_reciprocal(&hs, "rigid");
    }
    // The review's numbers (one-wheel free wheelset, b₀ = 0.75 m).
    for (f, scale) in [(100.0, 1.0), (1000.0, 1e-2)] {
        let h = free.receptance(f).unwrap();
        for (a, b, v) in [
            (0, 0, -1.8757e-9),
            (0, 1, -7.8026e-10),
            (0, 2, 1.0404e-9),
            (1, 1, -2.6693e-9),
            (1, 2, 1.6962e-9),
            (2, 2, -2.2616e-9),
        ] {
            let v = v * scale;
            assert!(
                (h[a][b].re - v).abs() < 1e-4 * v.abs(),
                "{f} Hz ({a},{b}): {} vs {v}",
                h[a][b].re
            );
        }
    }
}

/// The axes (`wheel.md` (1.1)): H in rail axes is R H Rᵀ, R the rotation by the cant λ. A
/// rank-one mode ψψᵀ/m becomes (Rψ)(Rψ)ᵀ/m: for the illustrative mode 0 (ψ = (1, 0.05, 4),
/// m = 120 kg) and λ = 0.05 rad, Rψ = (cos λ + 0.05 sin λ, −sin λ + 0.05 cos λ, 4) — the
/// radial constant a_rr = 2.083e-5 becomes 1.45e-11 1/kg and a_ar = 4.167e-4 becomes
/// −3.48e-7 1/kg (the review's D3 gives 1.4e-11 and −3.5e-7 for this sense of the cant)
/// — to 1e-12 of a_aa; the roll entry is unchanged (1e-15), and the map keeps symmetry,
/// passivity and the trace of the translational block, and is undone by −λ.
#[test]
fn wheel_receptance_is_turned_into_rail_axes() {
    let m0 = ModalWheel::illustrative().modes[0];
    let a = m0.residue_matrix();
    let c = |x: f64| C::new(x, 0.0);
    let h: [[C; 3]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| c(a[i][j])));
    let r = to_rail_axes(&h, 0.05);
    let (sl, cl) = 0.05f64.sin_cos();
    let rp = [cl + 0.05 * sl, -sl + 0.05 * cl];
    let tol = 1e-12 * a[0][0];
    assert!(
        (r[1][1].re - rp[1] * rp[1] / 120.0).abs() < tol,
        "{}",
        r[1][1]
    );
    assert!(
        (r[0][1].re - rp[0] * rp[1] / 120.0).abs() < tol,
        "{}",
        r[0][1]
    );
    assert!((r[1][1].re - 1.45e-11).abs() < 0.01e-11 && (r[0][1].re + 3.48e-7).abs() < 0.01e-7);
    assert!((r[2][2] - h[2][2]).norm() <= 1e-15 * h[2][2].norm());
    let tr = |m: &[[C; 3]; 3]| m[0][0] + m[1][1];
    assert!((tr(&r) - tr(&h)).norm() < 1e-15 * tr(&h).norm());
    let wheel = WheelModel::Rigid(RigidWheelset::coach_920mm());
    let rolling = Rolling {
        angular_speed_rad_s: 60.0,
        cant_rad: 0.05,
    };
    for &f in &log_grid(20.0, 3000.0, 20) {
        let hr = wheel.receptance_at_contact(f, &rolling).unwrap();
        assert_passive_reciprocal(&hr, "rigid in rail axes");
        let hw = wheel.receptance(f).unwrap();
        let back = to_rail_axes(&hr, -0.05);
        for i in 0..3 {
            for k in 0..3 {
                assert!((back[i][k] - hw[i][k]).norm() <= 1e-14 * hw[0][0].norm());
            }
        }
    }
}

/// The rolling wheel (`wheel.md` (4.2)): at Ω = 0 the split sum is the non-rotating one (bit
/// for bit); a single (0, 2) mode at 360 Hz (ζ = 0.001) rolling at Ω = V/R1 = 27.8/0.46 rad/s
/// shows two axial peaks at 360 ± 2Ω/2π = 340.77 and 379.23 Hz (located on a 0.05 Hz grid to
/// 0.1 Hz), each of about half the non-rotating peak's height (within 10 %: the other wave's
/// tail and the rigid line add a little), and an n = 0 row does not split. The illustrative
/// table rolling at 100 km/h is reciprocal, and passive above max nΩ/2π = 48.1 Hz.
#[test]
fn rolling_splits_the_nodal_diameter_modes() {
    let spin = 27.8 / 0.46;
    let ill = ModalWheel::illustrative();
    for &f in &[100.0, 361.3, 1000.0] {
        assert_eq!(
            ill.receptance_rotating(f, 0.0).unwrap(),
            ill.receptance(f).unwrap()
        );
    }
    let one = |n: u32| {
        ModalWheel::new(
            RigidWheelset::coach_920mm(),
            &[WheelMode::from_shape(360.0, 1e-3, 120.0, [1.0, 0.05, 4.0]).with_nodal_diameters(n)],
        )
        .unwrap()
    };
    let still_peak = one(2).receptance(360.0).unwrap()[0][0].norm();
    let split = 2.0 * spin / (2.0 * PI);
    let w = one(2);
    for centre in [360.0 - split, 360.0 + split] {
        let (mut best_f, mut best) = (0.0, 0.0);
        let mut f = centre - 3.0;
        while f < centre + 3.0 {
            let v = w.receptance_rotating(f, spin).unwrap()[0][0].norm();
            if v > best {
                best = v;
                best_f = f;
            }
            f += 0.05;
        }
        assert!(
            (best_f - centre).abs() < 0.1,
            "peak at {best_f} vs {centre}"
        );
        assert!(
            (best / (0.5 * still_peak) - 1.0).abs() < 0.1,
            "peak {best:e} vs half of {still_peak:e}"
        );
    }
    // n = 0: no split.
    assert_eq!(
        one(0).receptance_rotating(360.0, spin).unwrap(),
        one(0).receptance(360.0).unwrap()
    );
    let model = WheelModel::Modal(ill);
    assert_eq!(model.max_nodal_diameters(), 5);
    for &f in &log_grid(50.0, 5000.0, 300) {
        assert_passive_reciprocal(
            &model.receptance_rotating(f, spin).unwrap(),
            "illustrative, rolling",
        );
    }
}

/// Cyclic Jacobi eigen-decomposition of a real symmetric 3 × 3 matrix (test-only).
fn jacobi3(mut a: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..60 {
        for p in 0..2 {
            for q in (p + 1)..3 {
                if a[p][q].abs() < 1e-300 {
                    continue;
                }
                let th = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = th.signum() / (th.abs() + (th * th + 1.0).sqrt());
                let t = if th == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..3 {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..3 {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for k in 0..3 {
                    let (vkp, vkq) = (v[k][p], v[k][q]);
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

/// The modal sum is exact for a lumped system with proportional damping: a 3-DOF spring–mass
/// system at the contact (diagonal M, full SPD K, C = αK + βM) has
/// (K + iωC − ω²M)⁻¹ = Σ ψψᵀ/(ω_n² − ω² + 2iζ_nω_nω), ζ_n = (αω_n² + β)/(2ω_n). The modal
/// wheel built from its modes (minus its rigid part) equals the direct inverse to 1e-9,
/// 50–5000 Hz; and it is reciprocal and passive.
#[test]
fn modal_sum_equals_a_lumped_system_with_proportional_damping() {
    let m: [f64; 3] = [120.0, 300.0, 4.0]; // kg, kg, kg m²
    let k = [
        [4.0e8, 5.0e7, 2.0e7],
        [5.0e7, 9.0e9, 1.0e7],
        [2.0e7, 1.0e7, 6.0e6],
    ];
    let (alpha, beta) = (2e-7, 3.0);
    // Modes: eigen of M^{-1/2} K M^{-1/2}.
    let s: [f64; 3] = core::array::from_fn(|i| 1.0 / m[i].sqrt());
    let a: [[f64; 3]; 3] =
        core::array::from_fn(|i| core::array::from_fn(|j| s[i] * k[i][j] * s[j]));
    let (lam, v) = jacobi3(a);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&x, &y| lam[x].total_cmp(&lam[y]));
    let modes: Vec<WheelMode> = order
        .iter()
        .map(|&n| {
            let wn = lam[n].sqrt();
            let psi = [s[0] * v[0][n], s[1] * v[1][n], s[2] * v[2][n]];
            WheelMode::from_shape(
                wn / (2.0 * PI),
                (alpha * wn * wn + beta) / (2.0 * wn),
                1.0,
                psi,
            )
        })
        .collect();
    let rigid = RigidWheelset::coach_920mm();
    let wheel = WheelModel::Modal(ModalWheel::new(rigid, &modes).unwrap());
    wheel.validate().unwrap();
    for &f in &log_grid(50.0, 5000.0, 60) {
        let w = 2.0 * PI * f;
        let h = wheel.receptance(f).unwrap();
        let hr = rigid.receptance(f).unwrap();
        // Direct: (K + iωC − ω²M)⁻¹ by Cramer's rule on the 3 × 3.
        let z: [[C; 3]; 3] = core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                let mij = if i == j { m[i] } else { 0.0 };
                C::new(k[i][j] - w * w * mij, w * (alpha * k[i][j] + beta * mij))
            })
        });
        let cof = |i: usize, j: usize| -> C {
            let r: Vec<usize> = (0..3).filter(|&x| x != i).collect();
            let c: Vec<usize> = (0..3).filter(|&x| x != j).collect();
            let d = z[r[0]][c[0]] * z[r[1]][c[1]] - z[r[0]][c[1]] * z[r[1]][c[0]];
            if (i + j) % 2 == 0 {
                d
            } else {
                -d
            }
        };
        let det = z[0][0] * cof(0, 0) + z[0][1] * cof(0, 1) + z[0][2] * cof(0, 2);
        for i in 0..3 {
            for j in 0..3 {
                let direct = cof(j, i) / det;
                let modal = h[i][j] - hr[i][j];
                assert!(
                    (modal - direct).norm()
                        <= 1e-9 * direct.norm().max(1e-3 * cof(i, i).norm() / det.norm()),
                    "{f} Hz ({i},{j}): {modal} vs {direct}"
                );
            }
        }
        assert_passive_reciprocal(&h, "modal lumped");
    }
}

/// The illustrative table (`wheel.md` §4, `examples/decks/wheel-modes.toml`) validates, is
/// reciprocal and passive over 20–5000 Hz, and carries the numbers printed in the doc.
#[test]
fn illustrative_modal_wheel_is_valid_reciprocal_and_passive() {
    let w = ModalWheel::illustrative();
    w.validate().unwrap();
    assert_eq!(w.modes.len(), 5);
    let m0 = w.modes[0];
    assert!((m0.axial_per_kg - 8.333e-3).abs() < 1e-6 && (m0.roll_per_kg_m2 - 0.1333).abs() < 1e-4);
    assert!(
        (m0.axial_roll_per_kg_m - 3.333e-2).abs() < 1e-5
            && (m0.radial_per_kg - 2.083e-5).abs() < 1e-8
    );
    let model = WheelModel::Modal(w);
    for &f in &log_grid(20.0, 5000.0, 400) {
        assert_passive_reciprocal(&model.receptance(f).unwrap(), "illustrative");
    }
}

fn key_of(r: wheelrail::Result<()>) -> &'static str {
    match r {
        Err(Error::InvalidParameter { name, .. }) => name,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

/// Bad tables name the key with the row (0-based), as the deck will.
#[test]
fn invalid_mode_tables_name_the_row() {
    let good = ModalWheel::illustrative();
    let with = |n: usize, f: &dyn Fn(&mut WheelMode)| {
        let mut w = good;
        f(&mut w.modes[n]);
        WheelModel::Modal(w).validate()
    };
    assert_eq!(
        key_of(with(0, &|m| m.frequency_hz = 0.0)),
        "wheel.mode[0].frequency_hz"
    );
    assert_eq!(
        key_of(with(2, &|m| m.frequency_hz = 900.0)),
        "wheel.mode[2].frequency_hz"
    );
    assert_eq!(
        key_of(with(1, &|m| m.frequency_hz = f64::NAN)),
        "wheel.mode[1].frequency_hz"
    );
    assert_eq!(
        key_of(with(3, &|m| m.damping_ratio = 1.0)),
        "wheel.mode[3].damping_ratio"
    );
    assert_eq!(
        key_of(with(3, &|m| m.damping_ratio = -0.01)),
        "wheel.mode[3].damping_ratio"
    );
    assert_eq!(
        key_of(with(0, &|m| m.axial_per_kg = -1e-3)),
        "wheel.mode[0].axial_per_kg"
    );
    assert_eq!(
        key_of(with(4, &|m| m.roll_per_kg_m2 = f64::INFINITY)),
        "wheel.mode[4].roll_per_kg_m2"
    );
    // |a_aθ| > √(a_aa a_θθ): a 2 × 2 principal minor < 0.
    assert_eq!(
        key_of(with(1, &|m| m.axial_roll_per_kg_m *= 1.5)),
        "wheel.mode[1].axial_roll_per_kg_m"
    );
    // Every 2 × 2 minor ≥ 0 but det < 0: A = [[1, .9, .9], [.9, 1, 0], [.9, 0, 1]]/100.
    let bad = WheelMode {
        frequency_hz: 3000.0,
        damping_ratio: 0.01,
        nodal_diameters: 0,
        axial_per_kg: 0.01,
        radial_per_kg: 0.01,
        roll_per_kg_m2: 0.01,
        axial_radial_per_kg: 0.009,
        axial_roll_per_kg_m: 0.009,
        radial_roll_per_kg_m: 0.0,
    };
    let mut w = good;
    assert!(w.modes.push(bad));
    assert_eq!(key_of(WheelModel::Modal(w).validate()), "wheel.mode[5]");
    assert_eq!(
        key_of(with(2, &|m| m.nodal_diameters = 21)),
        "wheel.mode[2].nodal_diameters"
    );
    let last = *good.modes.last().unwrap();
    let many: Vec<WheelMode> = (0..40)
        .map(|i| WheelMode {
            frequency_hz: 3000.0 + i as f64,
            ..last
        })
        .collect();
    assert_eq!(
        key_of(ModalWheel::new(good.rigid, &many).map(|_| ())),
        "wheel.mode"
    );
    assert!(ModalWheel::new(good.rigid, &many[..32]).is_ok());
    let mut w = good;
    w.rigid.unsprung_mass_kg = -1.0;
    assert_eq!(
        key_of(WheelModel::Modal(w).validate()),
        "wheel.unsprung_mass_kg"
    );
    let r = RigidWheelset {
        primary_damping_n_s_per_m: -1.0,
        ..RigidWheelset::coach_920mm()
    };
    assert_eq!(
        key_of(WheelModel::Rigid(r).validate()),
        "wheel.primary_damping_n_s_per_m"
    );
    let r = RigidWheelset {
        roll_inertia_kg_m2: 0.0,
        ..RigidWheelset::coach_920mm()
    };
    assert_eq!(key_of(r.validate()), "wheel.roll_inertia_kg_m2");
    let r = RigidWheelset {
        contact_offset_m: f64::NAN,
        ..RigidWheelset::coach_920mm()
    };
    assert_eq!(key_of(r.validate()), "wheel.contact_offset_m");
    // A semidefinite (rank-one) residue at the tolerance passes.
    assert!(WheelModel::Modal(good).validate().is_ok());
}
