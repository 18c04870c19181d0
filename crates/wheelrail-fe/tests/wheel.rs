//! Wheel FE: thin ring, clamped plate, convergence, receptance passivity (section_fe.md §5).

use wheelrail_fe::wheel::axisymmetric::harmonic_modes;
use wheelrail_fe::wheel::{ModeFamily, WheelFe, WheelOptions, WheelProfile};
use wheelrail_fe::{Block, Mesh};

use crate::common::{coach_wheel, steel, thin_ring_mesh, THIN_RING_M};

#[test]
fn thin_ring_in_plane_modes() {
    // Ring R = 0.5 m, radial depth t = 10 mm, axial width b = 30 mm (in-plane modes lowest).
    // ω_n² = EI/(ρAR⁴) n²(n² − 1)²/(n² + 1), I = b t³/12 (Blevins Table 9-1); n = 0 breathing
    // ω = √(E/ρ)/R. Tolerance 1 % (t/R = 0.02: thin-ring theory error ≈ (t/R)²).
    let (rr, t, b) = THIN_RING_M;
    let mesh = thin_ring_mesh();
    let m = steel();
    let (e, rho) = (m.youngs_modulus_pa, m.density_kg_m3);
    let tau = 2.0 * std::f64::consts::PI;
    for n in 2..=4usize {
        let nf = n as f64;
        let closed = ((e * b * t.powi(3) / 12.0) / (rho * b * t * rr.powi(4))
            * nf
            * nf
            * (nf * nf - 1.0).powi(2)
            / (nf * nf + 1.0))
            .sqrt()
            / tau;
        let (f, _) = harmonic_modes(&mesh, &m, n, &[], 1e5).unwrap();
        let lowest = f.iter().cloned().find(|&x| x > 1.0).unwrap();
        assert!(
            (lowest / closed - 1.0).abs() < 0.01,
            "n = {n}: {lowest} vs {closed}"
        );
    }
    let (f, _) = harmonic_modes(&mesh, &m, 0, &[], 1e5).unwrap();
    let breathing = (e / rho).sqrt() / rr / tau;
    let nearest = f
        .iter()
        .map(|&x| (x / breathing - 1.0).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(nearest < 5e-3, "breathing {breathing} vs {f:?}");
}

#[test]
fn clamped_circular_plate() {
    // Web as a plate: disc a = 0.5 m, h = 10 mm, clamped at r = a, regular on the axis.
    // λ² = ω a² √(ρh/D): 10.2158 (n = 0), 39.771 (n = 0, one nodal circle), 34.877 (n = 2)
    // (Leissa 1969 Table 2.1). Tolerance 1.5 % (h/a = 0.02: shear and rotary inertia ≈ 0.3 %).
    let (a, h) = (0.5, 0.01);
    let mesh = Mesh::from_blocks(&[Block::straight(
        [[0.0, 0.0], [a, 0.0], [a, h], [0.0, h]],
        30,
        1,
        0,
    )])
    .unwrap();
    let m = steel();
    let d = m.youngs_modulus_pa * h.powi(3) / (12.0 * (1.0 - 0.09));
    let scale = (d / (m.density_kg_m3 * h)).sqrt() / (a * a) / (2.0 * std::f64::consts::PI);
    let on = |r: f64| -> Vec<usize> {
        mesh.nodes
            .iter()
            .enumerate()
            .filter(|(_, p)| (p[0] - r).abs() < 1e-12)
            .map(|(i, _)| i)
            .collect()
    };
    let (edge, axis) = (on(a), on(0.0));
    let mut fixed0: Vec<usize> = edge
        .iter()
        .flat_map(|&i| [3 * i, 3 * i + 1, 3 * i + 2])
        .collect();
    fixed0.extend(axis.iter().flat_map(|&i| [3 * i, 3 * i + 1]));
    let (f0, _) = harmonic_modes(&mesh, &m, 0, &fixed0, 1e4).unwrap();
    let mut fixed2: Vec<usize> = edge
        .iter()
        .flat_map(|&i| [3 * i, 3 * i + 1, 3 * i + 2])
        .collect();
    fixed2.extend(axis.iter().flat_map(|&i| [3 * i, 3 * i + 1, 3 * i + 2]));
    let (f2, _) = harmonic_modes(&mesh, &m, 2, &fixed2, 1e4).unwrap();
    for (got, lam2) in [(f0[0], 10.2158), (f0[1], 39.771), (f2[0], 34.877)] {
        assert!(
            (got / (lam2 * scale) - 1.0).abs() < 0.015,
            "{got} vs {}",
            lam2 * scale
        );
    }
}

fn coach(n_max: usize, f_max_hz: f64, static_residual: bool, loss_factor: f64) -> WheelFe {
    coach_wheel(WheelOptions {
        n_max,
        f_max_hz,
        static_residual,
        loss_factor,
        ..Default::default()
    })
}

#[test]
fn coach_wheel_families_against_the_reviewers_fine_mesh() {
    // Independent truth: the reviewer's axisymmetric Q9 of the same geometry at h = 7.5 mm
    // (review of section_fe.md, D4), clamped bore. The default mesh (30 mm, two elements through
    // the web) is an upper bound within 1.5 %; each family is labelled as the reviewer's shapes
    // say: axial with 0 nodal circles, the (n,1) axial family with one nodal circle (the rim
    // rotating about its circumferential axis), the radial family (rim U_r uniform).
    let w = coach(5, 8000.0, false, 1e-3);
    let axial0 = [
        (0, 153.4),
        (1, 103.5),
        (2, 312.2),
        (3, 884.9),
        (4, 1624.4),
        (5, 2454.1),
    ];
    let axial1 = [(2, 1484.3), (3, 1834.0), (4, 2332.5), (5, 2956.0)];
    let radial = [(2, 1854.8), (3, 2475.3), (4, 3091.4), (5, 3709.8)];
    for (list, family, circles) in [
        (&axial0[..], ModeFamily::Axial, 0),
        (&axial1[..], ModeFamily::Axial, 1),
        (&radial[..], ModeFamily::Radial, usize::MAX),
    ] {
        for &(n, f_ref) in list {
            let m = w
                .modes()
                .iter()
                .filter(|m| m.n == n)
                .min_by(|a, b| {
                    (a.freq_hz / f_ref - 1.0)
                        .abs()
                        .total_cmp(&(b.freq_hz / f_ref - 1.0).abs())
                })
                .unwrap();
            assert!(
                m.freq_hz >= f_ref && m.freq_hz / f_ref - 1.0 < 0.015,
                "n = {n}: {} vs {f_ref} Hz",
                m.freq_hz
            );
            assert_eq!(m.family, family, "n = {n}, {} Hz", m.freq_hz);
            if circles != usize::MAX {
                assert_eq!(m.nodal_circles, circles, "n = {n}, {} Hz", m.freq_hz);
            }
        }
    }
}

#[test]
fn static_residual_makes_the_tread_receptance_converge_in_f_max() {
    // Review D2: without the residual, H_zz at the tread grows with f_max (5–9 % per doubling in
    // the review). With the residual static flexibility of the truncated modes (section_fe.md
    // §5.3) the receptance at 100 Hz is independent of f_max to 1e-4 (the modes between 3 and
    // 6 kHz respond at 100 Hz quasi-statically, to (f/f_m)² ≈ 1e-3 of their share), and with
    // every mode kept the residual vanishes (Σ ψψᵀ/ω² = Pᵀ K⁻¹ P, 1e-8).
    let h = |f_max: f64, res: bool| coach(3, f_max, res, 1e-3).receptance(100.0).unwrap().h;
    let (a, b) = (h(3000.0, true), h(6000.0, true));
    let (c, d) = (h(3000.0, false), h(6000.0, false));
    for i in 0..3 {
        let d = (a[i][i] - b[i][i]).norm() / b[i][i].norm();
        assert!(d < 1e-4, "H{i}{i}: {d:e}");
    }
    assert!(
        (c[1][1] - d[1][1]).norm() > 0.01 * d[1][1].norm(),
        "without the residual"
    );
    let all = coach(3, 1e9, true, 1e-3);
    let hz = all.receptance(100.0).unwrap().h;
    for r in all.static_residual() {
        for i in 0..3 {
            assert!(r[i][i].abs() < 1e-8 * hz[i][i].norm(), "residual {r:?}");
        }
    }
    assert!((hz[1][1] - b[1][1]).norm() < 1e-4 * b[1][1].norm());
}

#[test]
fn coach_wheel_receptance_is_passive_and_symmetric() {
    let damped = coach(5, 8000.0, true, 0.01);
    for f in [100.0, 500.0, 1000.0, 2000.0, 4000.0] {
        let r = damped.receptance(f).unwrap();
        for i in 0..3 {
            assert!(r.h[i][i].im <= 0.0);
            for j in 0..3 {
                assert!(
                    (r.h[i][j] - r.h[j][i]).norm()
                        <= 1e-14 * r.h[i][i].norm().max(r.h[j][j].norm())
                );
            }
        }
        let a = |i: usize, j: usize| -r.h[i][j].im;
        let m2 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
        assert!(m2 >= -1e-9 * a(0, 0) * a(1, 1), "at {f} Hz");
    }
}

#[test]
fn keyed_modal_data_reproduces_the_receptance() {
    // The plain modal data (section_fe.md §5.3) evaluate to the same receptance, bit for bit
    // (one formula), under the fingerprint computable from the inputs alone.
    let w = coach(3, 6000.0, true, 1e-3);
    let d = w.modal_data();
    let key = wheelrail_fe::keyed::wheel_fingerprint(
        &WheelProfile::coach_920(),
        &steel(),
        &WheelOptions {
            n_max: 3,
            f_max_hz: 6000.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(d.fingerprint, key);
    assert_eq!(key, w.fingerprint());
    assert_ne!(key, coach(3, 6000.0, false, 1e-3).fingerprint());
    for f in [100.0, 1000.0] {
        assert_eq!(d.receptance(f).unwrap().h, w.receptance(f).unwrap().h);
    }
}
