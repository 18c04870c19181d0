//! Section properties from the mesh: area, centroid, second moments, St-Venant torsion constant
//! by the warping function, shear centre (section_fe.md §2.6).

use faer::Mat;

use crate::element::quad_points;
use crate::error::Result;
use crate::linalg::spd_solve;
use crate::mesh::Mesh;

/// Section properties of a 2-D section (section_fe.md §2.6). Coordinates (y, z) in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionProperties {
    /// Area A (m²).
    pub area_m2: f64,
    /// Centroid y_c (m).
    pub centroid_y_m: f64,
    /// Centroid z_c (m).
    pub centroid_z_m: f64,
    /// I_yy = ∫(z − z_c)² dA, vertical bending (m⁴).
    pub i_yy_m4: f64,
    /// I_zz = ∫(y − y_c)² dA, lateral bending (m⁴).
    pub i_zz_m4: f64,
    /// Product ∫(y − y_c)(z − z_c) dA (m⁴).
    pub i_yz_m4: f64,
    /// Polar second moment about the centroid I_yy + I_zz (m⁴).
    pub i_p_m4: f64,
    /// St-Venant torsion constant J (m⁴).
    pub torsion_j_m4: f64,
    /// Shear centre y_s (m).
    pub shear_centre_y_m: f64,
    /// Shear centre z_s (m).
    pub shear_centre_z_m: f64,
}

impl SectionProperties {
    /// Compute every property from the mesh with the elements' own quadrature; J from the FE
    /// warping function on the same (quadratic) mesh (section_fe.md §2.6).
    pub fn from_mesh(mesh: &Mesh) -> Result<Self> {
        let (mut a, mut sy, mut sz) = (0.0, 0.0, 0.0);
        let qps: Vec<_> = (0..mesh.elements.len())
            .map(|e| quad_points(&mesh.element_coords(e)))
            .collect();
        for qp in qps.iter().flatten() {
            a += qp.w;
            sy += qp.w * qp.y;
            sz += qp.w * qp.z;
        }
        let (yc, zc) = (sy / a, sz / a);
        let (mut iyy, mut izz, mut iyz) = (0.0, 0.0, 0.0);
        for qp in qps.iter().flatten() {
            let (y, z) = (qp.y - yc, qp.z - zc);
            iyy += qp.w * z * z;
            izz += qp.w * y * y;
            iyz += qp.w * y * z;
        }
        // Warping function: ∫∇ω·∇v = ∫(z v_y − y v_z), coordinates about the centroid.
        let n = mesh.n_nodes();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut f = Mat::<f64>::zeros(n, 1);
        for (e, conn) in mesh.elements.iter().enumerate() {
            for qp in &qps[e] {
                let (y, z) = (qp.y - yc, qp.z - zc);
                for i in 0..9 {
                    f[(conn[i], 0)] += qp.w * (z * qp.n_y[i] - y * qp.n_z[i]);
                    for j in 0..9 {
                        k[(conn[i], conn[j])] +=
                            qp.w * (qp.n_y[i] * qp.n_y[j] + qp.n_z[i] * qp.n_z[j]);
                    }
                }
            }
        }
        // Fix the free constant: ω = 0 at node 0 (remove its row and column), then zero mean.
        let kr = Mat::<f64>::from_fn(n - 1, n - 1, |i, j| k[(i + 1, j + 1)]);
        let mut fr = Mat::<f64>::from_fn(n - 1, 1, |i, _| f[(i + 1, 0)]);
        spd_solve(&kr, &mut fr, "warping-function stiffness")?;
        let mut w = vec![0.0; n];
        for i in 1..n {
            w[i] = fr[(i - 1, 0)];
        }
        let mut mean = 0.0;
        for (e, conn) in mesh.elements.iter().enumerate() {
            for qp in &qps[e] {
                mean += qp.w * (0..9).map(|i| qp.n[i] * w[conn[i]]).sum::<f64>();
            }
        }
        mean /= a;
        for x in &mut w {
            *x -= mean;
        }
        let (mut jt, mut swy, mut swz) = (0.0, 0.0, 0.0);
        for (e, conn) in mesh.elements.iter().enumerate() {
            for qp in &qps[e] {
                let (y, z) = (qp.y - yc, qp.z - zc);
                let (mut om, mut om_y, mut om_z) = (0.0, 0.0, 0.0);
                for i in 0..9 {
                    om += qp.n[i] * w[conn[i]];
                    om_y += qp.n_y[i] * w[conn[i]];
                    om_z += qp.n_z[i] * w[conn[i]];
                }
                jt += qp.w * (y * y + z * z + y * om_z - z * om_y);
                swy += qp.w * om * y;
                swz += qp.w * om * z;
            }
        }
        // Shear centre from the change of pole of ω (section_fe.md §2.6), general axes:
        // ω_P = ω_C − z_P y + y_P z with ∫ω_P y = ∫ω_P z = 0 at the shear centre P:
        // I_zz z_P − I_yz y_P = ∫ωy,  I_yz z_P − I_yy y_P = ∫ωz  (P relative to the centroid).
        let det = izz * iyy - iyz * iyz;
        let dz = (iyy * swy - iyz * swz) / det;
        let dy = (iyz * swy - izz * swz) / det;
        Ok(Self {
            area_m2: a,
            centroid_y_m: yc,
            centroid_z_m: zc,
            i_yy_m4: iyy,
            i_zz_m4: izz,
            i_yz_m4: iyz,
            i_p_m4: iyy + izz,
            torsion_j_m4: jt,
            shear_centre_y_m: yc + dy,
            shear_centre_z_m: zc + dz,
        })
    }
}
