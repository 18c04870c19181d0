//! Section properties against closed forms and the spec's independent FE (section_fe.md §2.6).

use wheelrail_fe::rail::RailProfile;
use wheelrail_fe::section::SectionProperties;
use wheelrail_fe::{Block, Mesh};

/// Polygon integrals by Green's theorem (independent of the FE): A, ∫z, ∫z², ∫y².
fn polygon_moments(p: &[[f64; 2]]) -> (f64, f64, f64, f64) {
    let (mut a, mut sz, mut szz, mut syy) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let ([y0, z0], [y1, z1]) = (p[i], p[(i + 1) % p.len()]);
        let c = y0 * z1 - y1 * z0;
        a += c / 2.0;
        sz += c * (z0 + z1) / 6.0;
        szz += c * (z0 * z0 + z0 * z1 + z1 * z1) / 12.0;
        syy += c * (y0 * y0 + y0 * y1 + y1 * y1) / 12.0;
    }
    (a, sz, szz, syy)
}

#[test]
fn rectangle_and_square_torsion() {
    // Square a × a: J = 0.140577 a⁴ (Saint-Venant series; Timoshenko & Goodier §109).
    let a = 0.02;
    let m = Mesh::from_blocks(&[Block::straight(
        [[0.0, 0.0], [a, 0.0], [a, a], [0.0, a]],
        8,
        8,
        0,
    )])
    .unwrap();
    let p = SectionProperties::from_mesh(&m).unwrap();
    assert!((p.area_m2 - a * a).abs() < 1e-15);
    assert!((p.i_yy_m4 / (a.powi(4) / 12.0) - 1.0).abs() < 1e-12);
    let j = p.torsion_j_m4 / a.powi(4);
    assert!((j / 0.140_577 - 1.0).abs() < 1e-3, "J/a^4 = {j}");
    // Rectangle 10:1: β = 0.3123 (same series), J = β b t³.
    let (b, t) = (0.1, 0.01);
    let m = Mesh::from_blocks(&[Block::straight(
        [[0.0, 0.0], [b, 0.0], [b, t], [0.0, t]],
        20,
        4,
        0,
    )])
    .unwrap();
    let p = SectionProperties::from_mesh(&m).unwrap();
    let beta = p.torsion_j_m4 / (b * t.powi(3));
    assert!((beta / 0.3123 - 1.0).abs() < 2e-3, "beta = {beta}");
}

#[test]
fn channel_shear_centre_lies_outside_the_web() {
    // Thin-walled channel: web on y = 0 (height h), flanges of width b towards +y, thickness t.
    // Shear centre at e = 3b²/(h + 6b) from the web centre line, on the side away from the
    // flanges (thin-walled theory, e.g. Timoshenko & Gere); tolerance 6 % for t/h = 1/20.
    let (h, b, t) = (0.2, 0.08, 0.01);
    let blocks = vec![
        Block::straight(
            [
                [-t / 2.0, -h / 2.0 + t / 2.0],
                [t / 2.0, -h / 2.0 + t / 2.0],
                [t / 2.0, h / 2.0 - t / 2.0],
                [-t / 2.0, h / 2.0 - t / 2.0],
            ],
            1,
            19,
            0,
        ),
        Block::straight(
            [
                [-t / 2.0, -h / 2.0 - t / 2.0],
                [t / 2.0, -h / 2.0 - t / 2.0],
                [t / 2.0, -h / 2.0 + t / 2.0],
                [-t / 2.0, -h / 2.0 + t / 2.0],
            ],
            1,
            1,
            0,
        ),
        Block::straight(
            [
                [-t / 2.0, h / 2.0 - t / 2.0],
                [t / 2.0, h / 2.0 - t / 2.0],
                [t / 2.0, h / 2.0 + t / 2.0],
                [-t / 2.0, h / 2.0 + t / 2.0],
            ],
            1,
            1,
            0,
        ),
        Block::straight(
            [
                [t / 2.0, -h / 2.0 - t / 2.0],
                [b, -h / 2.0 - t / 2.0],
                [b, -h / 2.0 + t / 2.0],
                [t / 2.0, -h / 2.0 + t / 2.0],
            ],
            8,
            1,
            0,
        ),
        Block::straight(
            [
                [t / 2.0, h / 2.0 - t / 2.0],
                [b, h / 2.0 - t / 2.0],
                [b, h / 2.0 + t / 2.0],
                [t / 2.0, h / 2.0 + t / 2.0],
            ],
            8,
            1,
            0,
        ),
    ];
    let m = Mesh::from_blocks(&blocks).unwrap();
    let p = SectionProperties::from_mesh(&m).unwrap();
    // The same channel turned by 30° (I_yz ≠ 0, review D9): the shear centre turns with it
    // (1e-9 relative to the section size), and J does not change.
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let turn = |q: [f64; 2]| [c * q[0] - s * q[1], s * q[0] + c * q[1]];
    let turned: Vec<Block> = blocks
        .iter()
        .map(|bl| Block::straight(bl.corners.map(turn), bl.nu, bl.nv, 0))
        .collect();
    let pt = SectionProperties::from_mesh(&Mesh::from_blocks(&turned).unwrap()).unwrap();
    assert!(pt.i_yz_m4.abs() > 0.1 * pt.i_zz_m4.min(pt.i_yy_m4));
    let want = turn([p.shear_centre_y_m, p.shear_centre_z_m]);
    assert!(
        (pt.shear_centre_y_m - want[0]).hypot(pt.shear_centre_z_m - want[1]) < 1e-9 * h,
        "turned shear centre ({}, {}) vs {want:?}",
        pt.shear_centre_y_m,
        pt.shear_centre_z_m
    );
    assert!((pt.torsion_j_m4 / p.torsion_j_m4 - 1.0).abs() < 1e-9);
    let e = 3.0 * b * b / (h + 6.0 * b);
    assert!(p.shear_centre_z_m.abs() < 1e-9, "symmetric about z = 0");
    assert!(
        p.shear_centre_y_m < 0.0,
        "outside the web, away from the flanges"
    );
    assert!(
        (-p.shear_centre_y_m / e - 1.0).abs() < 0.06,
        "e = {} vs {e}",
        -p.shear_centre_y_m
    );
}

#[test]
fn bs113a_properties_against_polygon_and_spec() {
    let prof = RailProfile::bs113a();
    let mesh = prof.mesh(0.006).unwrap();
    let p = SectionProperties::from_mesh(&mesh).unwrap();
    // Full polygon: mirror the half profile.
    let half = prof.half_polygon();
    let mut poly: Vec<[f64; 2]> = half.clone();
    for q in half.iter().rev().skip(1).take(half.len() - 2) {
        poly.push([-q[0], q[1]]);
    }
    let (a, sz, szz, syy) = polygon_moments(&poly);
    let zc = sz / a;
    assert!((p.area_m2 / a - 1.0).abs() < 1e-12);
    assert!((p.centroid_z_m - zc).abs() < 1e-12);
    assert!((p.i_yy_m4 / (szz - a * zc * zc) - 1.0).abs() < 1e-10);
    assert!((p.i_zz_m4 / syy - 1.0).abs() < 1e-10);
    // Exact polygon integrals of the default (head half-width 69.85/2 = 34.925 mm), by this
    // file's Green's-theorem code above and by python (section_fe.md §7): A = 71.69179 cm²,
    // z_c = 74.60059 mm, I_yy = 2376.0855 cm⁴, I_zz = 422.5735 cm⁴.
    assert!((p.area_m2 * 1e4 / 71.6917925 - 1.0).abs() < 1e-8);
    assert!((p.i_yy_m4 * 1e8 / 2376.08553 - 1.0).abs() < 1e-8);
    assert!((p.i_zz_m4 * 1e8 / 422.573494 - 1.0).abs() < 1e-8);
    // The reviewer's independent values (review of section_fe.md, §3.1) are for the polygon as
    // printed in §2.4 before this fix, head half-width 34.92 mm: A = 71.688212 cm², z_c =
    // 74.597285 mm, I_yy = 2375.9251 cm⁴, I_zz = 422.5331 cm⁴ (exact; 1e-7, the digits given).
    let printed = RailProfile {
        head_width_m: 0.06984,
        ..prof
    };
    let q = SectionProperties::from_mesh(&printed.mesh(0.006).unwrap()).unwrap();
    assert!((q.area_m2 * 1e4 / 71.688212 - 1.0).abs() < 1e-7);
    assert!((q.centroid_z_m * 1e3 / 74.597285 - 1.0).abs() < 1e-7);
    assert!((q.i_yy_m4 * 1e8 / 2375.9251 - 1.0).abs() < 1e-7);
    assert!((q.i_zz_m4 * 1e8 / 422.5331 - 1.0).abs() < 1e-7);
    // J = 190.763 / 190.466 / 190.353 cm⁴ at 8 / 4 / 2 mm (P2), extrapolated 190.28 cm⁴ (the
    // reviewer, printed polygon; the 5 µm of head width change J by ≈ 0.02 cm⁴): the
    // warping-function FE is an upper bound on J, 6 mm Q9 within 0.3 %; z_s → 43.409 mm.
    let j_cm4 = p.torsion_j_m4 * 1e8;
    assert!(
        j_cm4 > 190.28 && j_cm4 / 190.28 - 1.0 < 3e-3,
        "J = {j_cm4} cm4"
    );
    assert!(
        (p.shear_centre_z_m * 1e3 - 43.409).abs() < 0.02,
        "z_s = {} mm",
        p.shear_centre_z_m * 1e3
    );
    // Mass per metre 56.275 kg/m at 7850 kg/m³ (reviewer, printed polygon).
    assert!((q.area_m2 * 7850.0 - 56.275).abs() < 1e-3);
    assert!(p.shear_centre_y_m.abs() < 1e-9);
}

#[test]
fn torsion_constant_converges_under_refinement() {
    let prof = RailProfile::bs113a();
    let j: Vec<f64> = [0.016, 0.008, 0.004]
        .iter()
        .map(|&h| {
            SectionProperties::from_mesh(&prof.mesh(h).unwrap())
                .unwrap()
                .torsion_j_m4
        })
        .collect();
    let (d1, d2) = ((j[0] - j[1]).abs(), (j[1] - j[2]).abs());
    // Differences shrink by at least 2 per halving (re-entrant corners limit the rate to ~h^{4/3}).
    assert!(d2 < d1 / 2.0, "J = {j:?}");
    assert!(d2 / j[2] < 2e-3);
}
