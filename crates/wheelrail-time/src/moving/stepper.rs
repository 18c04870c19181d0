//! The moving rail's exact step (`docs/model/moving_green.md` §2.4–2.5): the state matrix of
//! the common poles, the input and output maps of the current positions.

use std::f64::consts::PI;

use num_complex::Complex64 as C;

use super::{phases, Column, MovingFit};
use crate::rail::{foh, RailState};

/// A pole of the moving realisation: p, E, α, β, output weight (time_domain.md §2.5).
#[derive(Debug, Clone, Copy, PartialEq)]
struct MPole {
    p: C,
    e: C,
    alpha: C,
    beta: C,
    weight: f64,
}

fn mpoles(poles: &[C], h: f64) -> Vec<MPole> {
    poles
        .iter()
        .map(|&p| {
            let (e, alpha, beta) = foh(p, h);
            MPole {
                p,
                e,
                alpha,
                beta,
                weight: if p.im > 0.0 { 2.0 } else { 1.0 },
            }
        })
        .collect()
}

/// The maps of one position: per pole and column, (c, b) (moving_green.md §2.4).
#[derive(Debug, Clone, PartialEq)]
pub struct PositionMaps {
    vertical: Vec<([C; 2], [C; 2])>,
    lateral: Vec<([C; 2], [C; 2])>,
}

/// The maps at both ends of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepMaps {
    start: PositionMaps,
    end: PositionMaps,
}

/// The discrete-time moving rail (moving_green.md §2.4–2.5): state driven by the total load
/// F0 + f through b(ξ), output c(ξ) z − u_ref. One complex state per column: the vertical
/// columns in [`RailState::vertical`], the lateral columns in pairs in
/// [`RailState::lateral`].
#[derive(Debug, Clone, PartialEq)]
pub struct MovingStepper {
    fit: MovingFit,
    /// Per vertical column, its pole.
    vcols: Vec<MPole>,
    /// Per lateral column, its pole.
    lcols: Vec<MPole>,
    f0: [f64; 3],
    u_ref: [f64; 3],
    speed_m_s: f64,
}

/// Free response of a step: u_free, u̇_free, G, G_v (eq. 2.7).
pub type StepFree = ([f64; 3], [f64; 3], [[f64; 3]; 3], [[f64; 3]; 3]);

/// b·F of a column under the (complex amplitude of the) load `load` (N, N, N m): vertical
/// b·N, lateral b·(T, M).
fn drive(b: [C; 2], vert: bool, load: [C; 3]) -> C {
    if vert {
        b[0] * load[1]
    } else {
        b[0] * load[0] + b[1] * load[2]
    }
}

/// The lateral rows/inputs in (T, N, M) / (w2, w3, φ).
const LROW: [usize; 2] = [0, 2];

impl MovingStepper {
    /// Realisation of `fit` for step `h_s` (s); static load zero until
    /// [`MovingStepper::set_static_load`].
    ///
    /// `fit` must pass [`MovingFit::check`] (one group of columns per pole, every column's
    /// series with `positions + 1` coefficients, as [`crate::moving::fit_discrete`] makes it);
    /// [`crate::pass::Pass::new`] checks it and refuses a fit that does not. Checked here in
    /// debug builds only.
    pub fn new(fit: &MovingFit, h_s: f64) -> Self {
        debug_assert!(
            fit.check().is_ok(),
            "malformed moving fit: {:?}",
            fit.check()
        );
        let expand = |poles: &[C], cols: &[Vec<Column>]| -> Vec<MPole> {
            mpoles(poles, h_s)
                .into_iter()
                .zip(cols.iter())
                .flat_map(|(p, c)| std::iter::repeat_n(p, c.len()))
                .collect()
        };
        MovingStepper {
            fit: fit.clone(),
            vcols: expand(&fit.vertical_poles, &fit.vertical),
            lcols: expand(&fit.lateral_poles, &fit.lateral),
            f0: [0.0; 3],
            u_ref: [0.0; 3],
            speed_m_s: 0.0,
        }
    }

    /// The zero state of the columns: one complex state per vertical column, the lateral
    /// columns in pairs (an odd last column alone in its pair, the second slot unused). The
    /// shape every state of this stepper has (moving_green.md §2.4).
    pub fn zero_state(&self) -> RailState {
        RailState {
            vertical: vec![C::new(0.0, 0.0); self.vcols.len()],
            lateral: vec![[C::new(0.0, 0.0); 2]; self.lcols.len().div_ceil(2)],
        }
    }

    /// Whether `st` has the shape of [`MovingStepper::zero_state`] (the zips over it would
    /// otherwise truncate silently).
    fn fits_state(&self, st: &RailState) -> bool {
        st.vertical.len() == self.vcols.len() && st.lateral.len() == self.lcols.len().div_ceil(2)
    }

    /// Whether `maps` hold one map per column of this stepper.
    fn fits_maps(&self, maps: &PositionMaps) -> bool {
        maps.vertical.len() == self.vcols.len() && maps.lateral.len() == self.lcols.len()
    }

    /// All columns with their pole and whether vertical.
    fn columns(&self) -> impl Iterator<Item = (&MPole, &Column, bool)> {
        let v = self
            .vcols
            .iter()
            .zip(self.fit.vertical.iter().flat_map(|c| c.iter()))
            .map(|(p, c)| (p, c, true));
        let l = self
            .lcols
            .iter()
            .zip(self.fit.lateral.iter().flat_map(|c| c.iter()))
            .map(|(p, c)| (p, c, false));
        v.chain(l)
    }

    /// Set the static load F0 (N, N, N m) moving at `speed_m_s` (m/s): u_ref of eq. (2.8).
    pub fn set_static_load(&mut self, f0: [f64; 3], speed_m_s: f64) {
        self.f0 = f0;
        self.speed_m_s = speed_m_s;
        let l = self.fit.spacing_m;
        let h = self.fit.harmonics() as i64;
        let mut u = [0.0; 3];
        for (p, col, vert) in self.columns() {
            // ε of each map (eq. 2.6): a unit map is periodic whatever the series (§2.5).
            // The time mean keeps the pairs k_m′(c) + k_m(b) = 0, m′ = −m − (ε_b + ε_c)/2;
            // a column whose two maps differ in ε has none (its output has period 2L, mean 0).
            let (eb, ec) = (col.input_eps(), col.output_eps());
            if (eb + ec) % 2 != 0 {
                continue;
            }
            let shift = (eb + ec) / 2;
            let bh = col.input_coefficients();
            let ch = col.output_coefficients();
            let mut acc = [C::new(0.0, 0.0); 2];
            for m in -h..=h {
                let mp = -m - shift;
                if mp < -h || mp > h {
                    continue;
                }
                let om = 2.0 * PI * (m as f64 + 0.5 * eb as f64) * speed_m_s / l;
                let drive = self.drive(bh[(m + h) as usize], vert) / (C::new(0.0, om) - p.p);
                let c = ch[(mp + h) as usize];
                acc[0] += c[0] * drive;
                acc[1] += c[1] * drive;
            }
            if vert {
                u[1] += p.weight * acc[0].re;
            } else {
                u[0] += p.weight * acc[0].re;
                u[2] += p.weight * acc[1].re;
            }
        }
        self.u_ref = u;
    }

    /// b·F0 of a column (vertical: N; lateral: T and M).
    fn drive(&self, b: [C; 2], vert: bool) -> C {
        drive(b, vert, self.f0.map(|x| C::new(x, 0.0)))
    }

    /// The displacement subtracted from the rail's output (eq. 2.8) (m, m, rad).
    pub fn reference_displacement(&self) -> [f64; 3] {
        self.u_ref
    }

    /// The periodic steady state of the rail under F0 moving at V, at position `x_m` (m)
    /// (eq. 2.8: eq. 2.10 with the n = 0 term F0 alone).
    pub fn rest_at(&self, x_m: f64) -> RailState {
        self.rest_periodic(x_m, &[(0, self.f0.map(|x| C::new(x, 0.0)))])
    }

    /// The steady state, at position `x_m` (m) and t = 0, of the rail under the load
    /// Σ_n F̂_n e^{inΩt} (N, N, N m; Ω = 2πV/L) moving at V from `x_m` (moving_green.md
    /// eq. 2.10): z_j = Σ_n Σ_m b̂_{j,m}F̂_n e^{ik_m x}/(i(Ω_m + nΩ) − p_j). The harmonics of a
    /// real load come in conjugate pairs (n, F̂) and (−n, F̂*), both listed.
    pub fn rest_periodic(&self, x_m: f64, harmonics: &[(i64, [C; 3])]) -> RailState {
        let l = self.fit.spacing_m;
        let h = self.fit.harmonics() as i64;
        let x = x_m.rem_euclid(2.0 * l);
        let big_omega = 2.0 * PI * self.speed_m_s / l;
        let states: Vec<C> = self
            .columns()
            .map(|(p, col, vert)| {
                // k_m of the input map b (eq. 2.10): ε_b, 0 for a unit map (§2.5).
                let eps = col.input_eps() as f64;
                let bh = col.input_coefficients();
                let mut z = C::new(0.0, 0.0);
                for m in -h..=h {
                    let k = 2.0 * PI * (m as f64 + 0.5 * eps) / l;
                    let om = k * self.speed_m_s;
                    let b = bh[(m + h) as usize];
                    let e = C::from_polar(1.0, k * x);
                    for &(n, load) in harmonics {
                        z += drive(b, vert, load) * e
                            / (C::new(0.0, om + n as f64 * big_omega) - p.p);
                    }
                }
                z
            })
            .collect();
        let nv = self.vcols.len();
        let st = RailState {
            vertical: states[..nv].to_vec(),
            lateral: states[nv..]
                .chunks(2)
                .map(|c| [c[0], c.get(1).copied().unwrap_or_default()])
                .collect(),
        };
        debug_assert!(self.fits_state(&st));
        st
    }

    /// The maps at a rail position `x_m` (m), per column.
    pub fn maps_at(&self, x_m: f64) -> PositionMaps {
        let ph = phases(x_m, self.fit.spacing_m, self.fit.harmonics());
        let eval = |cols: &Vec<Vec<Column>>| -> Vec<([C; 2], [C; 2])> {
            cols.iter()
                .flat_map(|cs| cs.iter())
                .map(|col| col.maps(&ph))
                .collect()
        };
        PositionMaps {
            vertical: eval(&self.fit.vertical),
            lateral: eval(&self.fit.lateral),
        }
    }

    /// Maps at both ends of a step from `x_n` to `x_n1` (m).
    pub fn step_maps(&self, x_n: f64, x_n1: f64) -> StepMaps {
        StepMaps {
            start: self.maps_at(x_n),
            end: self.maps_at(x_n1),
        }
    }

    /// Free response at t_{n+1} (f_{n+1} = 0) and the step's G, G_v (eq. 2.7).
    pub fn free(&self, st: &RailState, f_n: [f64; 3], maps: &StepMaps) -> StepFree {
        debug_assert!(self.fits_state(st), "state of another realisation");
        debug_assert!(self.fits_maps(&maps.start) && self.fits_maps(&maps.end));
        let ft = [0, 1, 2].map(|i| self.f0[i] + f_n[i]);
        let mut u = [0.0; 3];
        let mut v = [0.0; 3];
        let mut g = [[0.0; 3]; 3];
        let mut gv = [[0.0; 3]; 3];
        for (((sp, z), m0), m1) in self
            .vcols
            .iter()
            .zip(st.vertical.iter())
            .zip(maps.start.vertical.iter())
            .zip(maps.end.vertical.iter())
        {
            let zp = sp.e * z + sp.alpha * m0.1[0] * ft[1];
            let c1 = m1.0[0];
            let gb = c1 * sp.beta * m1.1[0];
            let gvb = c1 * (sp.p * sp.beta + 1.0) * m1.1[0];
            u[1] += sp.weight * (c1 * zp).re;
            v[1] += sp.weight * (c1 * sp.p * zp).re;
            g[1][1] += sp.weight * gb.re;
            gv[1][1] += sp.weight * gvb.re;
        }
        for (j, sp) in self.lcols.iter().enumerate() {
            let (m0, m1) = (&maps.start.lateral[j], &maps.end.lateral[j]);
            let s_n = m0.1[0] * ft[0] + m0.1[1] * ft[2];
            let zp = sp.e * st.lateral[j / 2][j % 2] + sp.alpha * s_n;
            for (i, &ri) in LROW.iter().enumerate() {
                let c1 = m1.0[i];
                u[ri] += sp.weight * (c1 * zp).re;
                v[ri] += sp.weight * (c1 * sp.p * zp).re;
                for (k, &rk) in LROW.iter().enumerate() {
                    g[ri][rk] += sp.weight * (c1 * sp.beta * m1.1[k]).re;
                    gv[ri][rk] += sp.weight * (c1 * (sp.p * sp.beta + 1.0) * m1.1[k]).re;
                }
            }
        }
        // The F0 part of the end load, and the reference (eq. 2.8).
        for (i, (ui, vi)) in u.iter_mut().zip(v.iter_mut()).enumerate() {
            for (k, f0k) in self.f0.iter().enumerate() {
                *ui += g[i][k] * f0k;
                *vi += gv[i][k] * f0k;
            }
            *ui -= self.u_ref[i];
        }
        (u, v, g, gv)
    }

    /// The slope ∂u/∂x of the rail's deflection at the contact (x_m, state `st`) (m/m,
    /// m/m, rad/m): the convective part of du/dt = u̇ + V ∂u/∂x, whose power −V F·∂u/∂x the
    /// prescribed wheel motion supplies (moving_green.md §2.5; the energy balance).
    pub fn slope(&self, st: &RailState, x_m: f64) -> [f64; 3] {
        debug_assert!(self.fits_state(st), "state of another realisation");
        let l = self.fit.spacing_m;
        let ph = phases(x_m, l, self.fit.harmonics());
        let mut d = [0.0; 3];
        for ((sp, z), col) in self
            .vcols
            .iter()
            .zip(st.vertical.iter())
            .zip(self.fit.vertical.iter().flat_map(|c| c.iter()))
        {
            d[1] += sp.weight * (col.slope_at(&ph, l)[0] * z).re;
        }
        for (j, (sp, col)) in self
            .lcols
            .iter()
            .zip(self.fit.lateral.iter().flat_map(|c| c.iter()))
            .enumerate()
        {
            let c = col.slope_at(&ph, l);
            let z = st.lateral[j / 2][j % 2];
            d[0] += sp.weight * (c[0] * z).re;
            d[2] += sp.weight * (c[1] * z).re;
        }
        d
    }

    /// Output of a state at `x_m` (m) under the load F0 + `f`: (u − u_ref, u̇ material)
    /// (eq. 2.7).
    pub fn output(&self, st: &RailState, f: [f64; 3], x_m: f64) -> ([f64; 3], [f64; 3]) {
        debug_assert!(self.fits_state(st), "state of another realisation");
        let maps = self.maps_at(x_m);
        let ft = [0, 1, 2].map(|i| self.f0[i] + f[i]);
        let mut u = [0.0; 3];
        let mut v = [0.0; 3];
        for ((sp, z), m) in self
            .vcols
            .iter()
            .zip(st.vertical.iter())
            .zip(maps.vertical.iter())
        {
            u[1] += sp.weight * (m.0[0] * z).re;
            v[1] += sp.weight * (m.0[0] * (sp.p * z + m.1[0] * ft[1])).re;
        }
        for (j, (sp, m)) in self.lcols.iter().zip(maps.lateral.iter()).enumerate() {
            let z = st.lateral[j / 2][j % 2];
            let zd = sp.p * z + m.1[0] * ft[0] + m.1[1] * ft[2];
            for (i, &ri) in LROW.iter().enumerate() {
                u[ri] += sp.weight * (m.0[i] * z).re;
                v[ri] += sp.weight * (m.0[i] * zd).re;
            }
        }
        for (ui, r) in u.iter_mut().zip(self.u_ref) {
            *ui -= r;
        }
        (u, v)
    }

    /// Advance the state with f_n, f_{n+1} (eq. 2.7).
    pub fn commit(&self, st: &mut RailState, f_n: [f64; 3], f_n1: [f64; 3], maps: &StepMaps) {
        debug_assert!(self.fits_state(st), "state of another realisation");
        debug_assert!(self.fits_maps(&maps.start) && self.fits_maps(&maps.end));
        let a = [0, 1, 2].map(|i| self.f0[i] + f_n[i]);
        let b = [0, 1, 2].map(|i| self.f0[i] + f_n1[i]);
        for (((sp, z), m0), m1) in self
            .vcols
            .iter()
            .zip(st.vertical.iter_mut())
            .zip(maps.start.vertical.iter())
            .zip(maps.end.vertical.iter())
        {
            *z = sp.e * *z + sp.alpha * m0.1[0] * a[1] + sp.beta * m1.1[0] * b[1];
        }
        for (j, sp) in self.lcols.iter().enumerate() {
            let (m0, m1) = (&maps.start.lateral[j], &maps.end.lateral[j]);
            let s_n = m0.1[0] * a[0] + m0.1[1] * a[2];
            let s_1 = m1.1[0] * b[0] + m1.1[1] * b[2];
            let z = &mut st.lateral[j / 2][j % 2];
            *z = sp.e * *z + sp.alpha * s_n + sp.beta * s_1;
        }
    }
}
