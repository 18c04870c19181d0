//! Transient FASTSIM with spin (time_domain.md §3.5 c): Kalker's simplified theory on a grid
//! fixed in space, sub-cycled so that the material crosses one cell per sub-step (exact
//! transport, review D4), with the slip dissipation of the projection (§3.5 e).

use serde::{Deserialize, Serialize};

use super::{CreepInput, CreepOutput, Law};
use crate::error::{Error, Result};

/// The FASTSIM state: tractions on the wheel (Pa) on `ny` strips × `cells` cells of length
/// `dx_m`, cell i of every strip centred at x_i = (cells/2 − i − ½)·dx (time_domain.md §3.5 c).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FastsimState {
    /// Strips across y.
    pub ny: usize,
    /// Cells per strip (even).
    pub cells: usize,
    /// Cell length Δx = Vh/m (m).
    pub dx_m: f64,
    /// Sub-steps m per rail step.
    pub substeps: usize,
    /// τx per cell, strip-major (Pa).
    pub tx: Vec<f64>,
    /// τy per cell, strip-major (Pa).
    pub ty: Vec<f64>,
    /// Input at t_n.
    pub last: CreepInput,
}

/// Cells needed to cover ±1.25 a (even, with a margin cell at each end).
fn cells_for(a_m: f64, dx_m: f64) -> usize {
    2 * ((1.25 * a_m / dx_m).ceil() as usize + 1)
}

/// Index range [lo, hi] of the cells whose centres lie in (−a_j, a_j); empty if lo > hi.
pub(super) fn in_patch(cells: usize, dx: f64, aj: f64) -> (isize, isize) {
    let c = cells as f64 / 2.0 - 0.5;
    let r = aj / dx;
    let lo = ((c - r).floor() as isize + 1).max(0);
    let hi = ((c + r).ceil() as isize - 1).min(cells as isize - 1);
    (lo, hi)
}

/// [`in_patch`] with ⌊⌋, ⌈⌉ through the integer conversion (the state shift's form,
/// time_domain.md §3.5 q): the same pair for every input. For v not NaN, t = v as isize is
/// v truncated (saturated beyond ±2⁶³), and t as f64 is exact wherever t is not saturated
/// (|t| < 2⁵³, or v an integer), so ⌊v⌋ = t − [t > v] and ⌈v⌉ = t + [t < v] (saturating: the
/// saturated ⌊⌋, ⌈⌉ of `as`); NaN gives 0 as `floor() as isize` does.
fn in_patch_exact(cells: usize, dx: f64, aj: f64) -> (isize, isize) {
    let c = cells as f64 / 2.0 - 0.5;
    let r = aj / dx;
    let (vl, vh) = (c - r, c + r);
    let (tl, th) = (vl as isize, vh as isize);
    let fl = tl.saturating_sub(isize::from(tl as f64 > vl));
    let ch = th.saturating_add(isize::from((th as f64) < vh));
    ((fl + 1).max(0), (ch - 1).min(cells as isize - 1))
}

/// The state shift's work arrays (time_domain.md §3.5 q): the path weights per sub-step,
/// the radial factors of a strip's final patch, the edge cells' (F, X).
#[derive(Default)]
struct ShiftBufs {
    wk: Vec<[f64; 3]>,
    rad: Vec<f64>,
    fw: Vec<[f64; 2]>,
}

thread_local! {
    /// The buffers of the last state shift on this thread, reused by the next.
    static SHIFT_BUFS: std::cell::Cell<Option<ShiftBufs>> = const { std::cell::Cell::new(None) };
}

impl FastsimState {
    /// A released state (zero tractions) for the law at `input` and rail step `step_s`:
    /// Δx_max = 2a0/nx, m = ⌈Vh/Δx_max⌉, Δx = Vh/m (time_domain.md §3.5 c).
    pub fn new(law: &Law, input: &CreepInput, nx: usize, ny: usize, step_s: f64) -> Result<Self> {
        let a0 = input.semi_axes_m[0];
        if !(a0.is_finite() && a0 > 0.0) {
            return Err(Error::InvalidParameter {
                name: "contact semi-axis a",
                value: a0,
                allowed: "finite and > 0 (the steady contact must carry load)".into(),
            });
        }
        let vh = law.speed_m_s * step_s;
        let dx_max = 2.0 * a0 / nx as f64;
        let m = (vh / dx_max * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let dx = vh / m as f64;
        let cells = cells_for(a0, dx);
        if cells * ny > 50_000_000 {
            return Err(Error::InvalidParameter {
                name: "step_s",
                value: step_s,
                allowed: "a step whose FASTSIM cells (Δx = V·step) number at most 5e7".into(),
            });
        }
        Ok(FastsimState {
            ny,
            cells,
            dx_m: dx,
            substeps: m,
            tx: vec![0.0; cells * ny],
            ty: vec![0.0; cells * ny],
            last: *input,
        })
    }

    /// Sub-steps for material to cross the patch at `input` (+2).
    pub fn crossing_substeps(&self, input: &CreepInput) -> usize {
        (2.0 * input.semi_axes_m[0] / self.dx_m).ceil() as usize + 2
    }

    /// The state with all tractions released (loss of contact), last input `input`.
    pub fn released(&self, input: &CreepInput) -> Self {
        let mut s = self.clone();
        s.tx.iter_mut().for_each(|v| *v = 0.0);
        s.ty.iter_mut().for_each(|v| *v = 0.0);
        s.last = *input;
        s
    }

    /// Whether the grid covers a half-length `a_m` (with its margin cell).
    pub(super) fn covers(&self, a_m: f64) -> bool {
        a_m <= (self.cells as f64 / 2.0 - 1.0) * self.dx_m
    }

    /// Grow the grid (zero cells added symmetrically) to cover a half-length `a_m`.
    pub(super) fn cover(&mut self, a_m: f64) {
        if self.covers(a_m) {
            return;
        }
        let n2 = cells_for(a_m, self.dx_m);
        let shift = (n2 - self.cells) / 2;
        let mut tx = vec![0.0; n2 * self.ny];
        let mut ty = vec![0.0; n2 * self.ny];
        for j in 0..self.ny {
            for i in 0..self.cells {
                tx[j * n2 + i + shift] = self.tx[j * self.cells + i];
                ty[j * n2 + i + shift] = self.ty[j * self.cells + i];
            }
        }
        self.tx = tx;
        self.ty = ty;
        self.cells = n2;
    }
}

/// Flexibilities (L1, L2, L3) of the simplified theory at semi-axes (a, b) (Kalker 1982;
/// time_domain.md §3.5 c).
pub(super) fn flexibilities(law: &Law, a: f64, b: f64) -> (f64, f64, f64) {
    let g = law.shear_modulus_pa;
    let [c11, c22, c23] = law.kalker;
    (
        8.0 * a / (3.0 * c11 * g),
        8.0 * a / (3.0 * c22 * g),
        std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * c23 * g),
    )
}

impl Law {
    /// Transient FASTSIM over one rail step (time_domain.md §3.5 c): m sub-steps with the
    /// input interpolated linearly in time from `st.last` to `input`, the reference form
    /// (every cell of every strip updated in place at every sub-step). [`Law::fastsim`]
    /// gives the same result along the material paths (time_domain.md §3.5 f) and falls
    /// back on this one when a sub-step has no load.
    pub(super) fn fastsim_substeps(
        &self,
        st0: &FastsimState,
        input: &CreepInput,
        h: f64,
        jacobian: bool,
    ) -> Result<(CreepOutput, FastsimState)> {
        let mut st = st0.clone();
        let last = st.last;
        let a_cover = last.semi_axes_m[0].max(input.semi_axes_m[0]);
        st.cover(a_cover);
        let (n, ny, m, dx) = (st.cells, st.ny, st.substeps, st.dx_m);
        let v = self.speed_m_s;
        let hs = h / m as f64;
        let lerp = |a: f64, b: f64, f: f64| a + (b - a) * f;
        let at = |f: f64| CreepInput {
            xi: [0, 1, 2].map(|i| lerp(last.xi[i], input.xi[i], f)),
            load_n: lerp(last.load_n, input.load_n, f),
            semi_axes_m: [0, 1].map(|i| lerp(last.semi_axes_m[i], input.semi_axes_m[i], f)),
        };
        let mut out = CreepOutput::default();
        let (mut slip_cells, mut patch_cells) = (0usize, 0usize);
        for k in 1..=m {
            let old = at((k - 1) as f64 / m as f64);
            let new = at(k as f64 / m as f64);
            let final_step = k == m;
            let (l1o, l2o, l3o) = flexibilities(self, old.semi_axes_m[0], old.semi_axes_m[1]);
            let (l1n, l2n, l3n) = flexibilities(self, new.semi_axes_m[0], new.semi_axes_m[1]);
            let (xo, xn) = (old.xi, new.xi);
            let nxy = xn[0].hypot(xn[1]);
            let (mu, dmu) = self.friction.mu(v * nxy);
            let [an, bn] = new.semi_axes_m;
            let p = new.load_n;
            let pz0 = if p > 0.0 {
                2.0 * p / (std::f64::consts::PI * an * bn)
            } else {
                0.0
            };
            let dy = 2.0 * bn / ny as f64;
            let da = dx * dy;
            for j in 0..ny {
                let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
                let root = (1.0 - eta * eta).sqrt();
                let (yo, yn) = (old.semi_axes_m[1] * eta, bn * eta);
                let ajo = old.semi_axes_m[0] * root;
                let ajn = an * root;
                // rigid-slip rate per length: wx constant on a strip, wy linear in x
                let wxo = xo[0] / l1o - xo[2] * yo / l3o;
                let wxn = xn[0] / l1n - xn[2] * yn / l3n;
                let (wy0o, wy1o) = (xo[1] / l2o, xo[2] / l3o);
                let (wy0n, wy1n) = (xn[1] / l2n, xn[2] / l3n);
                let (c0, c2) = (mu * pz0 * (1.0 - eta * eta), mu * pz0 / (an * an));
                let (olo, ohi) = in_patch(n, dx, ajo);
                let (lo, hi) = if p > 0.0 {
                    in_patch(n, dx, ajn)
                } else {
                    (1, 0)
                };
                let tx = &mut st.tx[j * n..(j + 1) * n];
                let ty = &mut st.ty[j * n..(j + 1) * n];
                // cells that left the patch at the trailing side are never read: clear now
                for i in (hi + 1).max(0)..=ohi {
                    tx[i as usize] = 0.0;
                    ty[i as usize] = 0.0;
                }
                let mut i = hi;
                while i >= lo {
                    let iu = i as usize;
                    let x = (n as f64 / 2.0 - i as f64 - 0.5) * dx;
                    let up_in = i >= 1 && i > olo && i <= ohi + 1;
                    let (ttx, tty, len) = if up_in {
                        let xu = x + dx;
                        (
                            tx[iu - 1] - 0.5 * dx * (wxo + wxn),
                            ty[iu - 1] - 0.5 * dx * (wy0o + wy1o * xu + wy0n + wy1n * x),
                            0.0,
                        )
                    } else {
                        let len = ajn - x;
                        (-len * wxn, -len * (wy0n + wy1n * x), len)
                    };
                    let bound = (c0 - c2 * x * x).max(0.0);
                    let t2 = ttx * ttx + tty * tty;
                    let slip = t2 > bound * bound;
                    let (fx, fy) = if slip {
                        let nt = t2.sqrt();
                        if nt > 0.0 {
                            (bound * ttx / nt, bound * tty / nt)
                        } else {
                            (0.0, 0.0)
                        }
                    } else {
                        (ttx, tty)
                    };
                    tx[iu] = fx;
                    ty[iu] = fy;
                    if final_step {
                        patch_cells += 1;
                        out.q[0] += fx * da;
                        out.q[1] += fy * da;
                        out.q[2] += (x * fy - yn * fx) * da;
                        if slip {
                            slip_cells += 1;
                            // traction × slip displacement removed by the projection (§3.5 e)
                            out.slip_power_w +=
                                (fx * l1n * (ttx - fx) + fy * l2n * (tty - fy)) * da / hs;
                        }
                        if jacobian {
                            // ∂τ_trial/∂ξ_{n+1}: −F ∂w/∂ξ, F = Δx m/2 (stick through the
                            // step) or the entry length (time_domain.md §3.5 c)
                            let f = if up_in { 0.5 * dx * m as f64 } else { len };
                            let dinc =
                                [[-f / l1n, 0.0, f * yn / l3n], [0.0, -f / l2n, -f * x / l3n]];
                            let dt = if slip {
                                let nt = t2.sqrt().max(1e-300);
                                let e = [ttx / nt, tty / nt];
                                let r = bound / nt;
                                let pm = [
                                    [r * (1.0 - e[0] * e[0]), -r * e[0] * e[1]],
                                    [-r * e[1] * e[0], r * (1.0 - e[1] * e[1])],
                                ];
                                let mut dt = [[0.0; 3]; 2];
                                for rr in 0..2 {
                                    for c in 0..3 {
                                        dt[rr][c] = pm[rr][0] * dinc[0][c] + pm[rr][1] * dinc[1][c];
                                    }
                                }
                                if dmu != 0.0 && nxy > 0.0 {
                                    let pz = bound / mu;
                                    for c in 0..2 {
                                        let dm = pz * dmu * v * xn[c] / nxy;
                                        dt[0][c] += dm * e[0];
                                        dt[1][c] += dm * e[1];
                                    }
                                }
                                out.d_load[0] += fx * da / p;
                                out.d_load[1] += fy * da / p;
                                out.d_load[2] += (x * fy - yn * fx) * da / p;
                                dt
                            } else {
                                dinc
                            };
                            for c in 0..3 {
                                out.d_xi[0][c] += dt[0][c] * da;
                                out.d_xi[1][c] += dt[1][c] * da;
                                out.d_xi[2][c] += (x * dt[1][c] - yn * dt[0][c]) * da;
                            }
                        }
                    }
                    i -= 1;
                }
                // cells ahead of the patch (read above as upstream): clear
                for i in olo.max(0)..lo.min(ohi + 1) {
                    tx[i as usize] = 0.0;
                    ty[i as usize] = 0.0;
                }
            }
            if final_step {
                out.mu = mu;
            }
        }
        out.slip_fraction = if patch_cells > 0 {
            slip_cells as f64 / patch_cells as f64
        } else {
            0.0
        };
        st.last = *input;
        Ok((out, st))
    }
}

/// What the state shift of the single evaluation needs from one FASTSIM evaluation
/// (time_domain.md §3.5 i, §4.1): per cell of the final patch the projection factor g
/// (slip) or a stick mark, per strip the final patch and its bulk range, and the
/// evaluation's constants.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// Per cell of the final patches g, strip j's cell i ∈ [lo_j, hi_j] at `offs[j] + i − lo_j`
    /// (strip-major over the grid, `offs[j]` = j n + lo_j; the other cells are not read and
    /// hold any value: time_domain.md §3.5 n).
    g: Vec<f64>,
    /// Per cell r = g/(μp_z)² in slip, 0 in stick (time_domain.md §3.5 j), as `g`.
    r: Vec<f64>,
    /// Per strip, the index in `g`, `r` of the final patch's first cell.
    offs: Vec<usize>,
    /// Per strip [lo, hi, b0, b1]: the final patch and the range of the cells whose material
    /// path stayed in the patch at every t_k (before clamping to the patch; time_domain.md
    /// §3.5 i, n).
    ranges: Vec<[isize; 4]>,
    /// Per strip, the patch [lo, hi] at t_k, k = 0 … m (strip-major), and a at t_k.
    patches: Vec<[isize; 2]>,
    a_sub: Vec<f64>,
    /// The cell centres x_i of the grid (time_domain.md §3.5 c), the evaluation's.
    xs: Vec<f64>,
    input: CreepInput,
    cells: usize,
    l: (f64, f64, f64),
    fup: f64,
    mu: f64,
    dmu: f64,
    nxy: f64,
    v: f64,
}

/// The shift of one cell (time_domain.md §3.5 i): δτ = u in stick (g < 0), else
/// g(I − e eᵀ)u + τ·rad, e = τ/|τ|, with the radial factor `rad` of [`LoadTerm`];
/// g e eᵀ = r τ τᵀ with r = g/(μp_z)² (|τ| = μp_z in slip; §3.5 j); selects, no branches.
#[inline(always)]
fn shift_cell(tx: f64, ty: f64, g: f64, r: f64, ux: f64, uy: f64, rad: f64) -> (f64, f64) {
    let eu = (tx * ux + ty * uy) * r;
    let sx = g * ux - tx * eu + tx * rad;
    let sy = g * uy - ty * eu + ty * rad;
    let stick = g < 0.0;
    (if stick { ux } else { sx }, if stick { uy } else { sy })
}

/// The radial factor of a slipping cell's shift (time_domain.md §3.5 i): rad = κ·δξ +
/// δP/P (1/3 + (2/3) q/(1 − η² − q)), q = x²/a², the load's term through the bound μp_z.
/// A function of the strip's η² and the cell's x only, so computed once per strip over its
/// final patch and shared by the strips j and ny − 1 − j (the same η², checked bit for bit):
/// the shift's one division per cell becomes one per two cells, out of the bulk loop.
struct LoadTerm {
    rim0: f64,
    ia2: f64,
    radial: f64,
    dlnp: f64,
}

impl LoadTerm {
    /// `rad[c]` for the cell centres `xs[c]` (branch-free, it vectorises), in its AVX2
    /// compilation where the processor has it (time_domain.md §3.5 j; the same bits);
    /// inlined into the strip loop of the shift (§3.5 s).
    #[inline(always)]
    fn run(&self, xs: &[f64], rad: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if simd::avx2() {
            // SAFETY: the processor has AVX2 (checked at run time just above).
            return unsafe { self.run_avx2(xs, rad) };
        }
        self.body(xs, rad);
    }

    /// [`LoadTerm::body`] compiled with AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2(&self, xs: &[f64], rad: &mut [f64]) {
        self.body(xs, rad);
    }

    #[inline(always)]
    fn body(&self, xs: &[f64], rad: &mut [f64]) {
        let n = xs.len();
        let rad = &mut rad[..n];
        for c in 0..n {
            let x = xs[c];
            let q = x * x * self.ia2;
            let rim = self.rim0 - q;
            let rim = if rim > 1e-3 { rim } else { 1e-3 };
            rad[c] = self.radial + self.dlnp * (1.0 / 3.0 + 2.0 / 3.0 * q / rim);
        }
    }
}

/// The constants of the bulk of one strip's state shift (time_domain.md §3.5 i): cell c at
/// the grid's x_c, u = (ux, ay + by x).
struct BulkShift {
    ux: f64,
    ay: f64,
    by: f64,
}

impl BulkShift {
    /// The shift of the cells (tx, ty) at `xs` with factors `gs`, `rs` and radial factors
    /// `rad` (branch-free, it vectorises), in its AVX2 compilation where the processor has
    /// it (time_domain.md §3.5 j; the same bits); inlined into the strip loop (§3.5 s).
    #[inline(always)]
    fn run(&self, xs: &[f64], rad: &[f64], tx: &mut [f64], ty: &mut [f64], gr: (&[f64], &[f64])) {
        #[cfg(target_arch = "x86_64")]
        if simd::avx2() {
            // SAFETY: the processor has AVX2 (checked at run time just above).
            return unsafe { self.run_avx2(xs, rad, tx, ty, gr) };
        }
        self.body(xs, rad, tx, ty, gr);
    }

    /// [`BulkShift::body`] compiled with AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2(
        &self,
        xs: &[f64],
        rad: &[f64],
        tx: &mut [f64],
        ty: &mut [f64],
        gr: (&[f64], &[f64]),
    ) {
        self.body(xs, rad, tx, ty, gr);
    }

    #[inline(always)]
    fn body(
        &self,
        xs: &[f64],
        rad: &[f64],
        tx: &mut [f64],
        ty: &mut [f64],
        (gs, rs): (&[f64], &[f64]),
    ) {
        let n = gs.len();
        let (xs, rad, tx, ty, rs) = (&xs[..n], &rad[..n], &mut tx[..n], &mut ty[..n], &rs[..n]);
        for c in 0..n {
            let uy = self.ay + self.by * xs[c];
            let (dtx, dty) = shift_cell(tx[c], ty[c], gs[c], rs[c], self.ux, uy, rad[c]);
            tx[c] += dtx;
            ty[c] += dty;
        }
    }
}

impl Drop for Sensitivity {
    /// The arrays g, r and the small vectors are kept per thread for the next evaluation's
    /// sensitivity (time_domain.md §3.5 n, r).
    fn drop(&mut self) {
        use std::mem::take;
        paths::spare::keep_factors(take(&mut self.g), take(&mut self.r));
        // and its small vectors (§3.5 r)
        paths::spare::keep_shift_vectors(
            take(&mut self.xs),
            take(&mut self.offs),
            take(&mut self.ranges),
            take(&mut self.patches),
            take(&mut self.a_sub),
        );
    }
}

/// Keep the arrays of `st`, a state this law returned and the caller has replaced by a
/// later one, for the next evaluation on the same grid (time_domain.md §3.5 n).
pub(super) fn recycle(st: FastsimState) {
    paths::spare::keep_state(st);
}

impl Sensitivity {
    /// g of cell k of the state (strip-major; 0 outside the final patch).
    #[cfg(test)]
    pub(super) fn g_at(&self, k: usize) -> f64 {
        let (j, i) = ((k / self.cells), (k % self.cells) as isize);
        let [lo, hi, ..] = self.ranges[j];
        if i >= lo && i <= hi {
            self.g[self.offs[j] + (i - lo) as usize]
        } else {
            0.0
        }
    }
}

impl Law {
    /// The state `st` computed at input `sens.input` moved to the input `to` along the law
    /// linearised there (time_domain.md §3.5 i, §4.1): each cell of the final patch by
    /// dτ = (∂τ/∂ξ) δξ + (∂τ/∂P) δP with the per-cell derivatives whose sums are the
    /// evaluation's Jacobian (stick: −F ∂w/∂ξ; slip: projected, with the falling-friction and
    /// load terms), so that the forces of the shifted state are the linearised forces; the
    /// state's last input becomes `to`.
    pub(in crate::creep) fn fastsim_shift(
        &self,
        mut out: FastsimState,
        sens: &Sensitivity,
        to: &CreepInput,
    ) -> FastsimState {
        out.last = *to;
        let n = sens.cells;
        if n != out.cells
            || sens.ranges.len() != out.ny
            || sens.xs.len() != n
            || sens.input.load_n.is_nan()
            || sens.input.load_n <= 0.0
        {
            return out;
        }
        let from = &sens.input;
        let d = [0, 1, 2].map(|i| to.xi[i] - from.xi[i]);
        let (l1, l2, l3) = sens.l;
        let (il1, il2, il3) = (1.0 / l1, 1.0 / l2, 1.0 / l3);
        // the slipping cells' scalar factors, dτ ∥ τ: the load through the bound μ p_z with
        // a, b ∝ P^{1/3} (below, per cell), and the falling friction
        let dlnp = (to.load_n - from.load_n) / from.load_n;
        let mut radial = 0.0;
        if sens.dmu != 0.0 && sens.nxy > 0.0 {
            for c in 0..2 {
                radial += sens.dmu * sens.v * from.xi[c] / (sens.nxy * sens.mu) * d[c];
            }
        }
        let [an, bn] = from.semi_axes_m;
        let dx = out.dx_m;
        let ny = out.ny;
        let xs = &sens.xs[..];
        // the entry value at `to` of cell i on strip j (time_domain.md §3.5 c)
        let (t1, t2, t3) = flexibilities(self, to.semi_axes_m[0], to.semi_axes_m[1]);
        let mu_to = self
            .friction
            .mu(self.speed_m_s * to.xi[0].hypot(to.xi[1]))
            .0;
        let [at, bt] = to.semi_axes_m;
        let pz_to = 2.0 * to.load_n / (std::f64::consts::PI * at * bt);
        let entry = |j: usize, i: isize| {
            let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
            let x = xs[i as usize];
            let len = at * (1.0 - eta * eta).sqrt() - x;
            let wx = to.xi[0] / t1 - to.xi[2] * bt * eta / t3;
            let wy = to.xi[1] / t2 + to.xi[2] * x / t3;
            let bound = (mu_to * pz_to * (1.0 - eta * eta - x * x / (at * at))).max(0.0);
            let (ttx, tty) = (-len * wx, -len * wy);
            let nt = ttx.hypot(tty);
            if nt > bound {
                (ttx * bound / nt, tty * bound / nt)
            } else {
                (ttx, tty)
            }
        };
        let m = sens.a_sub.len() - 1;
        let hdx = 0.5 * dx;
        // This thread's buffers of the last shift (time_domain.md §3.5 q): every element read
        // below is written before in the same shift.
        let mut bufs = SHIFT_BUFS.with(|c| c.take()).unwrap_or_default();
        let ShiftBufs { wk, rad, fw } = &mut bufs;
        // Per sub-step k the path weights k/m, ½Δx k/m, ½Δx (k − 1)/m (the same expressions
        // as per cell before), and the bulk's X − F x (the same for every strip).
        wk.clear();
        wk.extend((0..=m).map(|k| {
            let kf = k as f64 / m as f64;
            let w_old = if k > 0 {
                hdx * (k - 1) as f64 / m as f64
            } else {
                0.0
            };
            [kf, hdx * kf, w_old]
        }));
        let wk = &wk[..=m];
        let gx: f64 = (1..=m)
            .map(|k| {
                let (kf, q) = (k as f64 / m as f64, (m - k) as f64);
                hdx * ((kf - 1.0 / m as f64) * (q + 1.0) * dx + kf * q * dx)
            })
            .sum();
        let ia2 = 1.0 / (an * an);
        // the radial factors of the strip's final patch, kept for its mirror strip
        if rad.len() < n {
            rad.resize(n, 0.0);
        }
        let rad = &mut rad[..n];
        let mut rad_key: Option<(u64, isize, isize)> = None;
        // the edge cells' path weights (F, X) of the last strip walked, kept for its mirror
        // strip when its patches are the same (time_domain.md §3.5 q)
        let mut walk_key: Option<(u64, [isize; 4], usize)> = None;
        // the strips in the order 0, ny − 1, 1, ny − 2, … (each writes only its own row)
        // (position q of the order: strip q/2 for q even, ny − 1 − q/2 for q odd; §3.5 s)
        for q in 0..ny {
            let j = if q % 2 == 0 { q / 2 } else { ny - 1 - q / 2 };
            let r = &sens.ranges[j];
            let entry_at = |i: isize| entry(j, i);
            let [lo, hi, b0, b1] = *r;
            if lo > hi {
                continue;
            }
            let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
            let yn = bn * eta;
            let row = j * n;
            let root = (1.0 - eta * eta).sqrt();
            let patch = &sens.patches[j * (m + 1)..(j + 1) * (m + 1)];
            // Paths in the patch at every t_k (c_k = i − (m − k) ∈ patch_k, [b0, b1] from the
            // evaluation): F = Δx m/2, X = F x + G (the increments at the upstream positions
            // x + (m − k)Δx).
            let (p0, p1) = (b0.max(lo), b1.min(hi));
            let rim0 = 1.0 - eta * eta;
            let (lu, hu) = (lo as usize, hi as usize);
            let key = (rim0.to_bits(), lo, hi);
            if rad_key != Some(key) {
                let lt = LoadTerm {
                    rim0,
                    ia2,
                    radial,
                    dlnp,
                };
                lt.run(&xs[lu..=hu], &mut rad[lu..=hu]);
                rad_key = Some(key);
            }
            let off = sens.offs[j];
            // the index in g, r of cell i of this strip's final patch
            let gi = |i: usize| off + (i - lu);
            if p0 <= p1 {
                // bulk paths, branch-free (it vectorises): u = F(ux0, a_y + b_y x)
                let bulk = BulkShift {
                    ux: sens.fup * -(d[0] * il1 - d[2] * yn * il3),
                    ay: -(sens.fup * d[1] * il2 + gx * d[2] * il3),
                    by: -(sens.fup * d[2] * il3),
                };
                let (a, b) = (p0 as usize, p1 as usize + 1);
                bulk.run(
                    &xs[a..b],
                    &rad[a..b],
                    &mut out.tx[row + a..row + b],
                    &mut out.ty[row + a..row + b],
                    (&sens.g[gi(a)..gi(b)], &sens.r[gi(a)..gi(b)]),
                );
            }
            // The edge cells: [lo, p0) and (p1, hi], in that order.
            let edges = [(lo, p0.min(hi + 1)), ((p1 + 1).max(lo), hi + 1)];
            // ∂τ_trial/∂ξ_{n+1} along the material path of cell i (stick): the entry term at
            // t_ke (weight k_e/m) and the trapezoid increments after it (weights (k−1)/m, k/m
            // at the path's positions): −(F ∂w/∂ξ at the F-weighted mean x). F and X depend
            // only on the strip's patches, a(t_k)·√(1 − η²) and the cells, so the mirror strip
            // ny − 1 − j (walked next) reuses them where those are the same bit for bit.
            let same_walk = walk_key.is_some_and(|(rk, rr, jp)| {
                rk == rim0.to_bits()
                    && rr == *r
                    && sens.patches[jp * (m + 1)..(jp + 1) * (m + 1)] == *patch
            });
            if !same_walk {
                fw.clear();
                for &(a, b) in &edges {
                    for i in a..b {
                        let (mut f, mut fx) = (0.0, 0.0);
                        let mut c = i;
                        for k in (1..=m).rev() {
                            let x = xs[c as usize];
                            let [kf, w_new, w_old] = wk[k];
                            let [plo, phi] = patch[k - 1];
                            if c >= 1 && c > plo && c - 1 <= phi {
                                f += w_new + w_old;
                                fx += w_new * x + w_old * (x + dx);
                                c -= 1;
                            } else {
                                let len = sens.a_sub[k] * root - x;
                                f += len * kf;
                                fx += len * kf * x;
                                break;
                            }
                        }
                        fw.push([f, fx]);
                    }
                }
                walk_key = Some((rim0.to_bits(), *r, j));
            }
            let mut w = 0;
            for &(a, b) in &edges {
                if a >= b {
                    continue;
                }
                let (a, b) = (a as usize, b as usize);
                let len = b - a;
                let fws = &fw[w..w + len];
                w += len;
                let txs = &mut out.tx[row + a..row + b];
                let tys = &mut out.ty[row + a..row + b];
                let (gs, rs) = (&sens.g[gi(a)..gi(b)], &sens.r[gi(a)..gi(b)]);
                let rads = &rad[a..b];
                for c in 0..len {
                    let [f, fx] = fws[c];
                    let (ux, uy) = (
                        -(f * d[0] * il1 - f * d[2] * yn * il3),
                        -(f * d[1] * il2 + fx * d[2] * il3),
                    );
                    let (dtx, dty) = shift_cell(txs[c], tys[c], gs[c], rs[c], ux, uy, rads[c]);
                    txs[c] += dtx;
                    tys[c] += dty;
                }
            }
            // The patch at `to`: cells that leave it are released, cells that enter take the
            // entry value of §3.5 c at `to` (projected).
            let (lo2, hi2) = in_patch_exact(n, dx, to.semi_axes_m[0] * root);
            for i in (lo.min(lo2)..lo.max(lo2)).chain(hi.min(hi2) + 1..=hi.max(hi2)) {
                let iu = i as usize;
                if i < 0 || iu >= n {
                    continue;
                }
                let (tx, ty) = if i >= lo2 && i <= hi2 {
                    entry_at(i)
                } else {
                    (0.0, 0.0)
                };
                out.tx[row + iu] = tx;
                out.ty[row + iu] = ty;
            }
        }
        SHIFT_BUFS.with(|c| c.set(Some(bufs)));
        out
    }
}

mod paths;

#[cfg(test)]
use paths::spare;

/// Run-time choice of the AVX2 compilations of the hot loops (time_domain.md §3.5 j).
pub(super) mod simd {
    #[cfg(test)]
    thread_local! {
        /// Tests: force the baseline compilation on this thread.
        pub(crate) static BASELINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    }

    /// Whether the AVX2 compilations run: the processor has AVX2 (detected once by the
    /// standard library and cached) and, in tests, the baseline is not forced.
    #[cfg(target_arch = "x86_64")]
    #[inline]
    pub(crate) fn avx2() -> bool {
        #[cfg(test)]
        if BASELINE.with(|b| b.get()) {
            return false;
        }
        std::arch::is_x86_feature_detected!("avx2")
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod in_patch_tests {
    use super::{in_patch, in_patch_exact};

    /// The state shift's integer ⌊⌋, ⌈⌉ give the pair of `f64::floor`, `ceil` (time_domain.md
    /// §3.5 q) on grids of the tests and the benchmark, for half-lengths that put c ± r on
    /// and next to integers, zero, negative, tiny, huge, infinite and NaN.
    #[test]
    fn the_exact_patch_is_the_floor_ceiling_patch() {
        let mut checked = 0;
        for cells in [2usize, 8, 12, 20, 50, 64, 120, 1000] {
            for dx in [1.0, 0.3, 9.27e-5, 1.139e-4, 1e-9] {
                let mut ajs = vec![
                    0.0,
                    -0.0,
                    f64::MIN_POSITIVE,
                    5e-324,
                    1e300,
                    f64::INFINITY,
                    f64::NAN,
                ];
                for k in -20..=2 * cells as i64 + 20 {
                    let aj = k as f64 * 0.5 * dx;
                    // aj and its two neighbouring doubles (by their bits; aj ≠ 0)
                    let b = aj.to_bits();
                    ajs.push(aj * (1.0 + 1e-15));
                    if aj != 0.0 {
                        ajs.extend([aj, f64::from_bits(b + 1), f64::from_bits(b - 1)]);
                    }
                }
                for k in 0..500 {
                    ajs.push(dx * cells as f64 * 0.0173 * k as f64);
                }
                for aj in ajs {
                    assert_eq!(
                        in_patch_exact(cells, dx, aj),
                        in_patch(cells, dx, aj),
                        "cells {cells}, dx {dx:e}, a_j {aj:e}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 10_000);
    }
}
