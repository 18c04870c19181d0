//! One sub-step of one strip (time_domain.md §3.5 c, g): the strip's constants at t_k, the
//! traction bound, the projection onto it (with a branch, or branch-free) and the cell updates
//! of a sub-step — the cells whose upstream neighbour was in the patch and the entry cells.

/// The constants of one strip in one sub-step k (inputs at t_{k−1} "old", t_k "new";
/// time_domain.md §3.5 c).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StripStep {
    /// Half-length a_j at t_k (m).
    pub(super) ajn: f64,
    /// The x increment ½Δx(w_x,old + w_x,new) of a cell that stays in the patch (Pa).
    pub(super) sx: f64,
    /// w_x at t_k (Pa/m) and the w_y coefficients at t_{k−1} and t_k (w_y = w_y0 + w_y1 x).
    pub(super) wxn: f64,
    pub(super) wy0o: f64,
    pub(super) wy1o: f64,
    pub(super) wy0n: f64,
    pub(super) wy1n: f64,
    /// Bound μ p_z = max(c0 − c2 x², 0) at t_k (Pa, Pa/m²).
    pub(super) c0: f64,
    pub(super) c2: f64,
    /// Cells in the patch at t_k: [lo, hi] (empty if lo > hi).
    pub(super) lo: isize,
    pub(super) hi: isize,
}

/// The traction bound μ p_z = max(c0 − c2 x², 0) at the cell centre x (Pa), c0 = μ p_z0 (1 − η²),
/// c2 = μ p_z0/a²: the simplified theory's parabolic pressure (time_domain.md §3.5 c, m). The one
/// place of this formula for every form but the reference `Substeps`, which keeps its own.
#[inline(always)]
pub(super) fn bound_at(c0: f64, c2: f64, x: f64) -> f64 {
    (c0 - c2 * (x * x)).max(0.0)
}

impl StripStep {
    /// The bound of [`bound_at`] at x at this sub-step's time t_k (Pa).
    #[inline(always)]
    pub(super) fn bound(&self, x: f64) -> f64 {
        bound_at(self.c0, self.c2, x)
    }

    /// The trial traction of a cell that enters the patch in this sub-step, centre x:
    /// τ = −(a_j − x) w_new (Pa; time_domain.md §3.5 c).
    #[inline(always)]
    pub(super) fn entry_trial(&self, x: f64) -> (f64, f64) {
        let len = self.ajn - x;
        (-len * self.wxn, -len * (self.wy0n + self.wy1n * x))
    }
}

/// The projection of §3.5 c: τ_trial if |τ_trial| ≤ bound, else bound τ_trial/|τ_trial|
/// (|τ_trial| > bound ≥ 0 there, so the division is safe).
#[inline(always)]
pub(super) fn project(ttx: f64, tty: f64, bound: f64) -> (f64, f64) {
    let t2 = ttx * ttx + tty * tty;
    if t2 > bound * bound {
        let g = bound / t2.sqrt();
        (ttx * g, tty * g)
    } else {
        (ttx, tty)
    }
}

/// Below any bound μ p_z of a loaded patch (Pa): keeps 0/0 out of [`project_flat`].
pub(super) const TINY_PA: f64 = 1e-300;

/// The projection of §3.5 c without a branch (time_domain.md §3.5 g): τ_trial·g with
/// g = bound / max(|τ_trial|, bound). In stick max(|τ_trial|, bound) = √(bound²) = bound
/// exactly (IEEE square root), so g = 1 and τ = τ_trial bit for bit; in slip g is the
/// factor of [`project`]. Selects, not branches, so the loop over the cells vectorises.
#[inline(always)]
pub(super) fn project_flat(ttx: f64, tty: f64, bound: f64) -> (f64, f64) {
    let t2 = ttx * ttx + tty * tty;
    let b2 = bound * bound;
    let s = if t2 > b2 { t2 } else { b2 }.sqrt();
    let s = if s > TINY_PA { s } else { TINY_PA };
    let g = bound / s;
    (ttx * g, tty * g)
}

/// The cells of one sub-step whose upstream neighbour was in the patch (time_domain.md
/// §3.5 c, f): τ = P(τ_up − (s_x, a_y + b_y x)); the trial tractions are written only when
/// `trial` is given (the last sub-step). `FLAT` selects [`project_flat`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn stay<const FLAT: bool>(
    xs: &[f64],
    ux: &[f64],
    uy: &[f64],
    fx: &mut [f64],
    fy: &mut [f64],
    trial: Option<(&mut [f64], &mut [f64])>,
    k: [f64; 5],
) {
    let [sx, ay, by, c0, c2] = k;
    let n = xs.len();
    let (ux, uy, fx, fy) = (&ux[..n], &uy[..n], &mut fx[..n], &mut fy[..n]);
    let cell = |x: f64, ux: f64, uy: f64| {
        let ttx = ux - sx;
        let tty = uy - (ay + by * x);
        let bound = bound_at(c0, c2, x);
        let (px, py) = if FLAT {
            project_flat(ttx, tty, bound)
        } else {
            project(ttx, tty, bound)
        };
        (ttx, tty, px, py)
    };
    match trial {
        Some((tx, ty)) => {
            let (tx, ty) = (&mut tx[..n], &mut ty[..n]);
            for c in 0..n {
                let (ttx, tty, px, py) = cell(xs[c], ux[c], uy[c]);
                fx[c] = px;
                fy[c] = py;
                tx[c] = ttx;
                ty[c] = tty;
            }
        }
        None => {
            for c in 0..n {
                let (_, _, px, py) = cell(xs[c], ux[c], uy[c]);
                fx[c] = px;
                fy[c] = py;
            }
        }
    }
}

/// An entry cell c of a sub-step (time_domain.md §3.5 c): the trial τ = −(a_j − x) w_new
/// projected by [`project`] into `dst`, the trial into `trial` in the last sub-step only (in
/// the others it is never read). A function, not a closure (§3.5 m, p).
#[inline(always)]
pub(super) fn sweep_entry(
    s: &StripStep,
    xs: &[f64],
    c: usize,
    dst: (&mut [f64], &mut [f64]),
    trial: (&mut [f64], &mut [f64]),
    last: bool,
) {
    let x = xs[c];
    let (ttx, tty) = s.entry_trial(x);
    let (fx, fy) = project(ttx, tty, s.bound(x));
    dst.0[c] = fx;
    dst.1[c] = fy;
    if last {
        trial.0[c] = ttx;
        trial.1[c] = tty;
    }
}

/// One sub-step of one strip from `src` (the tractions at t_{k−1}, patch `[olo, ohi]`) into
/// `dst`, and in the last sub-step the trial tractions into `trial`, for the cells of the
/// patch at t_k (time_domain.md §3.5 c): cells whose upstream neighbour was in the patch
/// take its traction plus the increment (one loop, [`stay`]), the others the entry value.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn sweep_strip<const FLAT: bool>(
    s: &StripStep,
    olo: isize,
    ohi: isize,
    xs: &[f64],
    dx: f64,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    trial: (&mut [f64], &mut [f64]),
    last: bool,
) {
    let (lo, hi) = (s.lo, s.hi);
    if lo > hi {
        return;
    }
    let u0 = lo.max(olo + 1).max(1);
    let u1 = hi.min(ohi + 1);
    let hdx = 0.5 * dx;
    // the entry cells [lo, u0) and (u1, hi], or the whole patch if no cell stays: two plain
    // loops of usize (a chain of ranges or an inclusive range costs a test per cell, §3.5 p)
    let (e0, e1) = if u0 > u1 { (hi + 1, hi) } else { (u0, u1) };
    let (dst, trial) = (dst, trial);
    for c in lo as usize..e0 as usize {
        sweep_entry(
            s,
            xs,
            c,
            (&mut *dst.0, &mut *dst.1),
            (&mut *trial.0, &mut *trial.1),
            last,
        );
    }
    for c in (e1 + 1) as usize..(hi + 1) as usize {
        sweep_entry(
            s,
            xs,
            c,
            (&mut *dst.0, &mut *dst.1),
            (&mut *trial.0, &mut *trial.1),
            last,
        );
    }
    if u0 > u1 {
        return;
    }
    let (a, b) = (u0 as usize, u1 as usize + 1);
    // ½Δx(w_y,old(x + Δx) + w_y,new(x)) = ay + by x.
    let ay = hdx * (s.wy0o + s.wy1o * dx + s.wy0n);
    let by = hdx * (s.wy1o + s.wy1n);
    let tr = if last {
        Some((&mut trial.0[a..b], &mut trial.1[a..b]))
    } else {
        None
    };
    stay::<FLAT>(
        &xs[a..b],
        &src.0[a - 1..b - 1],
        &src.1[a - 1..b - 1],
        &mut dst.0[a..b],
        &mut dst.1[a..b],
        tr,
        [s.sx, ay, by, s.c0, s.c2],
    );
}
