//! The material-path forms of a FASTSIM step (time_domain.md §3.5 f, g): the scheme of
//! §3.5 c with double-buffered sub-steps per strip, the new state built from zeros and the
//! sums per strip; the strips one after the other with the projection as a branch
//! (`FastsimForm::Buffered`) or branch-free (`FastsimForm::Flat`, the default), or in
//! parallel with the branch-free projection (`FastsimForm::Strips`).

use rayon::prelude::*;

use super::super::{CreepInput, CreepOutput, FastsimForm, Law};
use super::{flexibilities, in_patch, FastsimState, Sensitivity};
use crate::error::Result;

mod cells;
mod fused;
mod merged;
pub(super) mod spare;

use cells::{bound_at, project, stay, sweep_strip, StripStep, TINY_PA};

/// Per time t_k, k = 0 … m, what every strip shares (time_domain.md §3.5 c, m): the
/// flexibilities, the creepages' w terms ξx/L1, ξy/L2, ξs/L3 (w_x = ξx/L1 − ξs y/L3,
/// w_y = ξy/L2 + (ξs/L3) x), ξs, b, and the bound's μ p_z0 and μ p_z0/a². The same
/// expressions as the strips computed before (the same bits): the "old" values of sub-step k
/// are those of t_{k−1}, the flexibilities being a function of (a, b) at t_{k−1}.
#[derive(Debug, Clone, Copy)]
struct SubStep {
    l: (f64, f64, f64),
    wx0: f64,
    wy0: f64,
    wy1: f64,
    xis: f64,
    b: f64,
    mp: f64,
    c2: f64,
}

/// What every strip of one evaluation shares (time_domain.md §3.5 c, f).
struct Shared<'a> {
    ins: &'a [CreepInput],
    subs: &'a [SubStep],
    xs: &'a [f64],
    n: usize,
    ny: usize,
    m: usize,
    dx: f64,
    /// The final input's ξ, |(ξx, ξy)|, μ, dμ/dv, the flexibilities, b, P.
    xn: [f64; 3],
    nxy: f64,
    mu: f64,
    dmu: f64,
    l: (f64, f64, f64),
    bn: f64,
    p: f64,
    v: f64,
    jacobian: bool,
}

/// Sums over one strip, before the factor ΔxΔy (time_domain.md §3.5 f): forces, slip work,
/// the stick cells' Σ F, Σ F x, Σ F x², the slipping cells' Jacobian and load terms.
#[derive(Debug, Clone, Copy, Default)]
struct StripSums {
    q: [f64; 3],
    slip_work: f64,
    f: [f64; 3],
    d_xi: [[f64; 3]; 3],
    d_load: [f64; 3],
    slip_cells: usize,
    patch_cells: usize,
}

/// The strips' sums times ΔxΔy added in strip order (time_domain.md §3.5 f), and the
/// slipping and patch cells counted.
#[derive(Default)]
struct Totals {
    out: CreepOutput,
    slip_cells: usize,
    patch_cells: usize,
}

impl Totals {
    /// Add strip sums `s` with the cell area `da` over the sub-step `hs`.
    #[inline]
    fn add(&mut self, s: &StripSums, da: f64, hs: f64) {
        let out = &mut self.out;
        for c in 0..3 {
            out.q[c] += s.q[c] * da;
            out.d_load[c] += s.d_load[c] * da;
            for r in 0..3 {
                out.d_xi[r][c] += s.d_xi[r][c] * da;
            }
        }
        out.slip_power_w += s.slip_work * da / hs;
        self.slip_cells += s.slip_cells;
        self.patch_cells += s.patch_cells;
    }
}

/// Every strip's constants of one evaluation (`Fused`, [`plan_strips`]): strip j's m + 1
/// [`StripStep`]s at j (m + 1), η_j, √(1 − η_j²), and w_x of t_k on strip j at k ny + j.
#[derive(Default)]
struct Plan {
    steps: Vec<StripStep>,
    etas: Vec<f64>,
    roots: Vec<f64>,
    wx: Vec<f64>,
}

/// The work buffers of one strip (reused from strip to strip).
struct Scratch {
    steps: Vec<StripStep>,
    /// `Fused`: every strip's constants ([`plan_strips`]).
    plan: Plan,
    bufs: [Vec<f64>; 4],
    trial: [Vec<f64>; 2],
}

impl Scratch {
    fn new(n: usize, m: usize) -> Self {
        Scratch {
            steps: vec![StripStep::default(); m + 1],
            plan: Plan::default(),
            bufs: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            trial: [vec![0.0; n], vec![0.0; n]],
        }
    }

    /// Whether the buffers fit a grid of `n` cells and `m` sub-steps.
    fn fits(&self, n: usize, m: usize) -> bool {
        self.steps.len() == m + 1 && self.bufs[0].len() == n
    }
}

thread_local! {
    /// The work buffers of the last evaluation on this thread, reused by the next one of the
    /// same grid (time_domain.md §3.5 i, sixth round): every cell a strip reads in them it
    /// has written before in the same strip (as from strip to strip), so what an earlier
    /// step left there is never read.
    static SCRATCH: std::cell::RefCell<Option<Scratch>> = const { std::cell::RefCell::new(None) };
}

/// `f` with this thread's work buffers for `n` cells and `m` sub-steps (allocated only when
/// the grid changes or on the first call), used where they are kept (not moved out and back:
/// §3.5 r); fresh buffers if they are in use (a nested call).
fn with_scratch<R>(n: usize, m: usize, f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|c| match c.try_borrow_mut() {
        Ok(mut slot) => {
            if slot.as_ref().is_some_and(|s| !s.fits(n, m)) {
                *slot = None;
            }
            f(slot.get_or_insert_with(|| Scratch::new(n, m)))
        }
        Err(_) => f(&mut Scratch::new(n, m)),
    })
}

/// One strip j over the m sub-steps from the state at t_n (`src`) into the state at
/// t_{n+1} (`dst`, zero on entry; only the final patch is written), with its sums
/// (time_domain.md §3.5 c, f). Not inlined: a unit of parallel work, and a name for the
/// profiler.
///
/// With `FLAT`, compiled twice like `fused::strip_fused` (time_domain.md §3.5 j): with AVX2
/// where the processor has it, for the baseline target otherwise; the same bits.
#[inline(never)]
fn strip<const FLAT: bool>(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    scr: &mut Scratch,
    gs: Option<(&mut [f64], &mut [f64])>,
) -> StripSums {
    #[cfg(target_arch = "x86_64")]
    if FLAT && super::simd::avx2() {
        // SAFETY: the processor has AVX2 (checked at run time just above).
        return unsafe { strip_flat_avx2(sh, j, src, dst, scr, gs) };
    }
    strip_body::<FLAT>(sh, j, src, dst, scr, gs)
}

/// [`strip_body`] of the branch-free form compiled with AVX2 (time_domain.md §3.5 j).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn strip_flat_avx2(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    scr: &mut Scratch,
    gs: Option<(&mut [f64], &mut [f64])>,
) -> StripSums {
    strip_body::<true>(sh, j, src, dst, scr, gs)
}

/// The body of [`strip`], inlined into each of its compilations.
#[inline(always)]
fn strip_body<const FLAT: bool>(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    scr: &mut Scratch,
    gs: Option<(&mut [f64], &mut [f64])>,
) -> StripSums {
    let (m, dx) = (sh.m, sh.dx);
    let eta = strip_steps(sh, j, &mut scr.steps);
    let steps = &scr.steps;
    let xs = sh.xs;
    let [trx, try_] = &mut scr.trial;
    // Sub-steps: 1 reads the state, k writes bufs[2(k % 2)..], reads the other pair.
    for k in 1..=m {
        let (olo, ohi) = (steps[k - 1].lo, steps[k - 1].hi);
        let [b0, b1, b2, b3] = &mut scr.bufs;
        let (srck, dstk) = if k % 2 == 1 {
            ((&b2[..], &b3[..]), (&mut b0[..], &mut b1[..]))
        } else {
            ((&b0[..], &b1[..]), (&mut b2[..], &mut b3[..]))
        };
        let srck = if k == 1 { src } else { srck };
        sweep_strip::<FLAT>(
            &steps[k],
            olo,
            ohi,
            xs,
            dx,
            srck,
            dstk,
            (&mut trx[..], &mut try_[..]),
            k == m,
        );
    }
    let (fbx, fby) = if m % 2 == 1 {
        (&scr.bufs[0], &scr.bufs[1])
    } else {
        (&scr.bufs[2], &scr.bufs[3])
    };
    strip_sums(sh, steps, eta, (fbx, fby), (trx, try_), dst, gs)
}

/// η_j of strip j of `ny` (time_domain.md §3.5 c).
#[inline(always)]
fn strip_eta(ny: usize, j: usize) -> f64 {
    -1.0 + (2.0 * j as f64 + 1.0) / ny as f64
}

/// The spin term's w_x of sub-step k's time t_k on the strip at η (time_domain.md §3.5 c, m).
#[inline(always)]
fn strip_wx(p: &SubStep, eta: f64) -> f64 {
    p.wx0 - p.xis * (p.b * eta) / p.l.2
}

/// The constants of strip j at the sub-steps k = 1 … m into `steps` (`steps[0]`: the patch
/// at t_0 only) (time_domain.md §3.5 c); returns η_j. Inlined into the strip functions
/// (as before the split).
#[inline(always)]
fn strip_steps(sh: &Shared, j: usize, steps: &mut [StripStep]) -> f64 {
    let eta = strip_eta(sh.ny, j);
    let root = (1.0 - eta * eta).sqrt();
    fill_steps(sh, eta, root, |k| strip_wx(&sh.subs[k], eta), steps);
    eta
}

/// [`strip_steps`] from η, √(1 − η²) and w_x at t_k (`wx(k)`, k = 0 … m).
#[inline(always)]
fn fill_steps(
    sh: &Shared,
    eta: f64,
    root: f64,
    wx: impl Fn(usize) -> f64,
    steps: &mut [StripStep],
) {
    let (n, m, dx, ins) = (sh.n, sh.m, sh.dx, sh.ins);
    // Patch at t_0 (the reference's "old" range of sub-step 1), then per sub-step.
    let (lo0, hi0) = in_patch(n, dx, ins[0].semi_axes_m[0] * root);
    steps[0].lo = lo0;
    steps[0].hi = hi0;
    // w_x at t_0 … t_m: the spin term ξs y/L3 is the strip's; t_{k−1}'s value is sub-step
    // k's "old" one (the same expression and operands as before, so the same bits).
    let mut wxo = wx(0);
    for k in 1..=m {
        let (po, pn) = (&sh.subs[k - 1], &sh.subs[k]);
        let an = ins[k].semi_axes_m[0];
        let ajn = an * root;
        let wxn = wx(k);
        let (lo, hi) = in_patch(n, dx, ajn);
        steps[k] = StripStep {
            ajn,
            sx: 0.5 * dx * (wxo + wxn),
            wxn,
            wy0o: po.wy0,
            wy1o: po.wy1,
            wy0n: pn.wy0,
            wy1n: pn.wy1,
            c0: pn.mp * (1.0 - eta * eta),
            c2: pn.c2,
            lo,
            hi,
        };
        wxo = wxn;
    }
}

/// Every strip's constants of [`strip_steps`] into `plan.steps` (strip j's at j (m + 1)) and
/// η_j into `plan.etas` (`Fused`, by its strip 0, so that this is compiled with AVX2 as the
/// strips are; time_domain.md §3.5 c, p): the same expressions of the same operands (the same
/// bits), with η_j, √(1 − η_j²) and the w_x of every strip and t_k in loops over the strips
/// (four strips per division and square root) instead of one strip's at a time.
#[inline(always)]
fn plan_strips(sh: &Shared, plan: &mut Plan) {
    let (ny, m1) = (sh.ny, sh.m + 1);
    plan.steps.resize(ny * m1, StripStep::default());
    plan.etas.resize(ny, 0.0);
    plan.roots.resize(ny, 0.0);
    plan.wx.resize(ny * m1, 0.0);
    for (j, e) in plan.etas.iter_mut().enumerate() {
        *e = strip_eta(ny, j);
    }
    for (r, &e) in plan.roots.iter_mut().zip(&plan.etas) {
        *r = (1.0 - e * e).sqrt();
    }
    for (p, w) in sh.subs.iter().zip(plan.wx.chunks_exact_mut(ny)) {
        for (w, &e) in w.iter_mut().zip(&plan.etas) {
            *w = strip_wx(p, e);
        }
    }
    let wx = &plan.wx;
    for (j, st) in plan.steps.chunks_exact_mut(m1).enumerate() {
        let (eta, root) = (plan.etas[j], plan.roots[j]);
        fill_steps(sh, eta, root, |k| wx[k * ny + j], st);
    }
}

/// The sums of one strip over its final patch (time_domain.md §3.5 c, f) from the final
/// tractions `fb` and trial tractions `tr`, and the final patch copied into `dst`. Inlined
/// into the strip functions (as before the split).
#[inline(always)]
fn strip_sums(
    sh: &Shared,
    steps: &[StripStep],
    eta: f64,
    fb: (&[f64], &[f64]),
    tr: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    mut gs: Option<(&mut [f64], &mut [f64])>,
) -> StripSums {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    let yn = sh.bn * eta;
    let (fbx, fby) = fb;
    let (trx, try_) = tr;
    let s = &steps[m];
    let (olo, ohi) = (steps[m - 1].lo, steps[m - 1].hi);
    let mut sums = StripSums::default();
    if s.lo > s.hi {
        return sums;
    }
    // Sums over the strip (× ΔxΔy by the caller): Σ τx, Σ τy, Σ (x τy − y τx), the slip
    // work Σ τ·L(τ_trial − τ), and for the Jacobian the stick cells' Σ F, Σ F x, Σ F x²
    // and the slipping cells' terms.
    let (l1n, l2n, l3n) = sh.l;
    let (lo, hi) = (s.lo as usize, s.hi as usize);
    let (tx, ty) = dst;
    tx[lo..=hi].copy_from_slice(&fbx[lo..=hi]);
    ty[lo..=hi].copy_from_slice(&fby[lo..=hi]);
    sums.patch_cells = hi + 1 - lo;
    // Forces, slip work and slipping cells in one branch-free pass with four partial sums
    // (it vectorises): in stick τ = τ_trial exactly (project_flat, project), so the slip
    // work term τ·L(τ_trial − τ) is zero there without a test.
    let mut acc = [[0.0f64; 4]; 4];
    let mut nslip = [0usize; 4];
    let (fxs, fys) = (&fbx[lo..=hi], &fby[lo..=hi]);
    let (txs, tys, xcs) = (&trx[lo..=hi], &try_[lo..=hi], &xs[lo..=hi]);
    let (c0, c2) = (s.c0, s.c2);
    let cell = |fx: f64, fy: f64, ttx: f64, tty: f64, x: f64| {
        let bound = bound_at(c0, c2, x);
        let slip = ttx * ttx + tty * tty > bound * bound;
        let w = fx * l1n * (ttx - fx) + fy * l2n * (tty - fy);
        ([fx, fy, x * fy, w], slip as usize)
    };
    let chunks = fxs
        .chunks_exact(4)
        .zip(fys.chunks_exact(4))
        .zip(txs.chunks_exact(4))
        .zip(tys.chunks_exact(4))
        .zip(xcs.chunks_exact(4));
    for ((((cfx, cfy), ctx), cty), cx) in chunks {
        for l in 0..4 {
            let (v4, sl) = cell(cfx[l], cfy[l], ctx[l], cty[l], cx[l]);
            for (q, v) in v4.iter().enumerate() {
                acc[q][l] += v;
            }
            nslip[l] += sl;
        }
    }
    for c in fxs.len() / 4 * 4..fxs.len() {
        let (v4, sl) = cell(fxs[c], fys[c], txs[c], tys[c], xcs[c]);
        for (q, v) in v4.iter().enumerate() {
            acc[q][0] += v;
        }
        nslip[0] += sl;
    }
    let tot = |q: usize| (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]);
    let (sfx, sxfy) = (tot(0), tot(2));
    sums.q = [sfx, tot(1), sxfy - yn * sfx];
    sums.slip_work = tot(3);
    sums.slip_cells = nslip.iter().sum();
    let fup = 0.5 * dx * m as f64;
    // The Jacobian (time_domain.md §3.5 c): stick cells by their sums, slipping cells one
    // by one.
    let jac_cells = if sh.jacobian { 0..fxs.len() } else { 0..0 };
    let (il1, il2, il3, ip) = (1.0 / l1n, 1.0 / l2n, 1.0 / l3n, 1.0 / sh.p);
    for c in jac_cells {
        let (fx, fy, ttx, tty, x) = (fxs[c], fys[c], txs[c], tys[c], xcs[c]);
        let bound = bound_at(c0, c2, x);
        let t2 = ttx * ttx + tty * tty;
        let slip = t2 > bound * bound;
        // ∂τ_trial/∂ξ_{n+1}: −F ∂w/∂ξ, F = Δx m/2 (stick through the step) or the
        // entry length (time_domain.md §3.5 c)
        let i = (lo + c) as isize;
        let up_in = i >= 1 && i > olo && i <= ohi + 1;
        let f = if up_in { fup } else { s.ajn - x };
        if !slip {
            sums.f[0] += f;
            sums.f[1] += f * x;
            sums.f[2] += f * (x * x);
            if let Some((g, r)) = gs.as_mut() {
                g[lo + c] = fused::STICK;
                r[lo + c] = 0.0;
            }
            continue;
        }
        let dinc = [[-f * il1, 0.0, f * yn * il3], [0.0, -f * il2, -f * x * il3]];
        let int = 1.0 / t2.sqrt().max(1e-300);
        let e = [ttx * int, tty * int];
        let rr = bound * int;
        if let Some((g, r)) = gs.as_mut() {
            // the projection factors for the state shift (time_domain.md §3.5 i, j)
            g[lo + c] = rr;
            r[lo + c] = rr
                / if bound * bound > 1e-300 {
                    bound * bound
                } else {
                    1e-300
                };
        }
        let pm = [
            [rr * (1.0 - e[0] * e[0]), -rr * e[0] * e[1]],
            [-rr * e[1] * e[0], rr * (1.0 - e[1] * e[1])],
        ];
        let mut dt = [[0.0; 3]; 2];
        for (row, pr) in dt.iter_mut().zip(&pm) {
            for (cc, d) in row.iter_mut().enumerate() {
                *d = pr[0] * dinc[0][cc] + pr[1] * dinc[1][cc];
            }
        }
        if sh.dmu != 0.0 && sh.nxy > 0.0 {
            let pz = bound / sh.mu;
            for cc in 0..2 {
                let dm = pz * sh.dmu * sh.v * sh.xn[cc] / sh.nxy;
                dt[0][cc] += dm * e[0];
                dt[1][cc] += dm * e[1];
            }
        }
        let (lx, ly) = (fx * ip, fy * ip);
        sums.d_load[0] += lx;
        sums.d_load[1] += ly;
        sums.d_load[2] += x * ly - yn * lx;
        for cc in 0..3 {
            sums.d_xi[0][cc] += dt[0][cc];
            sums.d_xi[1][cc] += dt[1][cc];
            sums.d_xi[2][cc] += x * dt[1][cc] - yn * dt[0][cc];
        }
    }
    if sh.jacobian {
        // Stick cells: dτ/dξ = [[−F/L1, 0, F y/L3], [0, −F/L2, −F x/L3]], summed.
        let [f0, f1, f2] = sums.f;
        sums.d_xi[0][0] -= f0 / l1n;
        sums.d_xi[0][2] += yn * f0 / l3n;
        sums.d_xi[1][1] -= f0 / l2n;
        sums.d_xi[1][2] -= f1 / l3n;
        sums.d_xi[2][0] += yn * f0 / l1n;
        sums.d_xi[2][1] -= f1 / l2n;
        sums.d_xi[2][2] -= (f2 + yn * yn * f0) / l3n;
    }
    sums
}

/// The patches [lo, hi] of one strip at t_0 … t_m appended to `patches`, and the strip's
/// entry of [`Sensitivity`]'s ranges: [lo, hi, b0, b1], the final patch and the range of the
/// cells whose material path stayed in the patch at every t_k (c_k = i − (m − k) ∈ patch_k:
/// b0 = max(lo, lo_k + m − k), b1 = min(hi, hi_k + m − k); time_domain.md §3.5 i, n), for the
/// state shift. (In the shift this reduction was vectorised with emulated 64-bit compares;
/// here it runs beside the appends, scalar.)
fn record_patches(steps: &[StripStep], patches: &mut Vec<[isize; 2]>) -> [isize; 4] {
    let m = steps.len() - 1;
    let (lo, hi) = (steps[m].lo, steps[m].hi);
    let (mut b0, mut b1) = (lo, hi);
    for (k, s) in steps.iter().enumerate() {
        patches.push([s.lo, s.hi]);
        let q = (m - k) as isize;
        b0 = b0.max(s.lo + q);
        b1 = b1.min(s.hi + q);
    }
    [lo, hi, b0, b1]
}

/// The least strips per parallel task of [`FastsimForm::Strips`] (rayon's `with_min_len`; a
/// task of ≥ 5 strips is ≳ 10 µs of work, well above rayon's cost of a task).
const STRIPS_PER_TASK: usize = 5;

impl Law {
    /// Transient FASTSIM over one rail step (time_domain.md §3.5 c, computed as in §3.5 f,
    /// g): the scheme of [`Law::fastsim_substeps`], but each sub-step of a strip reads the
    /// previous sub-step's buffer and writes another (no in-place order; one loop over the
    /// cells that stay in the patch, the entering cells apart), the new state is built from
    /// zeros (no copy), and the forces, slip work and stick Jacobian are summed per strip;
    /// `form` chooses the strips one after the other with the projection as a branch
    /// (`Buffered`) or branch-free (`Flat`), or in parallel, branch-free (`Strips`). Equal to the reference to 1e-12 relative (tested);
    /// the reference is used when the interpolated load is not positive at an inner
    /// sub-step (a guard: the Hertz load is never negative, so a step after a loss of
    /// contact still takes this path).
    pub(in crate::creep) fn fastsim(
        &self,
        st0: &FastsimState,
        input: &CreepInput,
        h: f64,
        jacobian: bool,
        form: FastsimForm,
        sensitivity: bool,
    ) -> Result<(CreepOutput, FastsimState, Option<Sensitivity>)> {
        let last = st0.last;
        let m = st0.substeps;
        let lerp = |a: f64, b: f64, f: f64| a + (b - a) * f;
        let at = |f: f64| CreepInput {
            xi: [0, 1, 2].map(|i| lerp(last.xi[i], input.xi[i], f)),
            load_n: lerp(last.load_n, input.load_n, f),
            semi_axes_m: [0, 1].map(|i| lerp(last.semi_axes_m[i], input.semi_axes_m[i], f)),
        };
        // Inputs at t_k = t_n + k h/m, k = 0 … m (the same expressions as the reference).
        // (the small vectors kept per thread with their capacity, handed over empty: §3.5 r)
        let mut vs = spare::vectors();
        let mut ins = std::mem::take(&mut vs.ins);
        ins.extend((0..=m).map(|k| at(k as f64 / m as f64)));
        if form == FastsimForm::Substeps
            || input.load_n <= 0.0
            || ins[1..]
                .iter()
                .any(|i| i.load_n.is_nan() || i.load_n <= 0.0)
        {
            let (o, s) = self.fastsim_substeps(st0, input, h, jacobian)?;
            return Ok((o, s, None));
        }
        // The state at t_n on a grid covering the patch (a copy only if the grid grows), and
        // the state at t_{n+1}: zero outside the final patch (the invariant of §3.5 f: every
        // state this law makes is zero outside its patch), so it is built from zeros and
        // only the final patch is written — no copy of the arrays.
        let a_cover = last.semi_axes_m[0].max(input.semi_axes_m[0]);
        let grown;
        let src_state = if st0.covers(a_cover) {
            st0
        } else {
            let mut g = st0.clone();
            g.cover(a_cover);
            grown = g;
            &grown
        };
        let (n, ny, dx) = (src_state.cells, src_state.ny, src_state.dx_m);
        // `Fused` builds its new state below; the others fill these zeros.
        let zeros = if form == FastsimForm::Fused {
            0
        } else {
            n * ny
        };
        let mut st = FastsimState {
            ny,
            cells: n,
            dx_m: dx,
            substeps: m,
            tx: vec![0.0; zeros],
            ty: vec![0.0; zeros],
            last: *input,
        };
        let v = self.speed_m_s;
        let hs = h / m as f64;
        // Per t_k what the strips share (time_domain.md §3.5 c, m): computed once per
        // evaluation, not per strip and sub-step.
        let mut subs = std::mem::take(&mut vs.subs);
        subs.extend(ins.iter().map(|new| {
            let nxy = new.xi[0].hypot(new.xi[1]);
            let (an, bn) = (new.semi_axes_m[0], new.semi_axes_m[1]);
            let l = flexibilities(self, an, bn);
            let muk = self.friction.mu(v * nxy).0;
            let pz0 = 2.0 * new.load_n / (std::f64::consts::PI * an * bn);
            SubStep {
                l,
                wx0: new.xi[0] / l.0,
                wy0: new.xi[1] / l.1,
                wy1: new.xi[2] / l.2,
                xis: new.xi[2],
                b: bn,
                mp: muk * pz0,
                c2: muk * pz0 / (an * an),
            }
        }));
        let fin = &ins[m];
        let xn = fin.xi;
        let nxy = xn[0].hypot(xn[1]);
        let (mu, dmu) = self.friction.mu(v * nxy);
        let mut xs = std::mem::take(&mut vs.xs);
        xs.extend((0..n).map(|i| (n as f64 / 2.0 - i as f64 - 0.5) * dx));
        let sh = Shared {
            ins: &ins,
            subs: &subs,
            xs: &xs,
            n,
            ny,
            m,
            dx,
            xn,
            nxy,
            mu,
            dmu,
            l: subs[m].l,
            bn: fin.semi_axes_m[1],
            p: fin.load_n,
            v,
            jacobian,
        };
        let src = |j: usize| {
            (
                &src_state.tx[j * n..(j + 1) * n],
                &src_state.ty[j * n..(j + 1) * n],
            )
        };
        // What the state shift needs (time_domain.md §3.5 i): the strips' projection factors,
        // bulk ranges and patches (the evaluation's cell centres are moved in at the end).
        let mut a_sub = std::mem::take(&mut vs.a_sub);
        let mut shift_data = |g: Vec<f64>,
                              r: Vec<f64>,
                              offs: Vec<usize>,
                              ranges: Vec<[isize; 4]>,
                              patches: Vec<[isize; 2]>| {
            a_sub.extend(ins.iter().map(|i| i.semi_axes_m[0]));
            Sensitivity {
                g,
                r,
                offs,
                ranges,
                patches,
                a_sub: std::mem::take(&mut a_sub),
                xs: Vec::new(),
                input: *fin,
                cells: n,
                l: sh.l,
                fup: 0.5 * dx * m as f64,
                mu,
                dmu,
                nxy,
                v,
            }
        };
        let da = dx * 2.0 * sh.bn / ny as f64;
        let mut tot = Totals::default();
        let mut sens: Option<Sensitivity> = None;
        let sums: Vec<StripSums> = if form == FastsimForm::Fused {
            // Each strip's last sub-step writes its final patch straight into the new
            // state's row and g, r into the sensitivity's (time_domain.md §3.5 i, n: no copy);
            // the arrays are those of a state the driver has replaced (zero outside that
            // state's patches, which are cleared here where this one does not write) or
            // zeroed; the sensitivity's need no clearing (only the final patches are read).
            let (mut tx, mut ty, dirty) = spare::state(n, ny);
            let (mut gv, mut rv) = if sensitivity {
                spare::factors(n * ny)
            } else {
                (Vec::new(), Vec::new())
            };
            let mut offs = std::mem::take(&mut vs.offs);
            let mut ranges = std::mem::take(&mut vs.ranges);
            let mut patches = std::mem::take(&mut vs.patches);
            with_scratch(n, m, |scr| {
                let strips = fused::Strips {
                    sh: &sh,
                    src: (&src_state.tx, &src_state.ty),
                    tx: &mut tx,
                    ty: &mut ty,
                    gv: &mut gv,
                    rv: &mut rv,
                    dirty: dirty.as_deref(),
                    sensitivity,
                    offs: &mut offs,
                    ranges: &mut ranges,
                    patches: &mut patches,
                    tot: &mut tot,
                    da,
                    hs,
                };
                fused::strips(strips, scr);
            });
            st.tx = tx;
            st.ty = ty;
            if let Some(d) = dirty {
                spare::keep_dirty(d);
            }
            if sensitivity {
                sens = Some(shift_data(gv, rv, offs, ranges, patches));
            }
            Vec::new()
        } else if form == FastsimForm::Flat && sensitivity && jacobian {
            // As below, with the projection factors and the patches kept for the state shift
            // (time_domain.md §3.5 i).
            // g, r strip-major over the whole grid (offset of strip j: j n + lo_j; only the
            // final patches are written and read).
            let (mut gv, mut rv) = spare::factors(n * ny);
            let mut offs = std::mem::take(&mut vs.offs);
            let mut ranges = std::mem::take(&mut vs.ranges);
            let mut patches = std::mem::take(&mut vs.patches);
            let mut sums = Vec::with_capacity(ny);
            with_scratch(n, m, |scr| {
                for (j, (((tx, ty), g), r)) in st
                    .tx
                    .chunks_mut(n)
                    .zip(st.ty.chunks_mut(n))
                    .zip(gv.chunks_mut(n))
                    .zip(rv.chunks_mut(n))
                    .enumerate()
                {
                    let gr = Some((g, r));
                    sums.push(strip::<true>(&sh, j, src(j), (tx, ty), scr, gr));
                    let sm = &scr.steps[m];
                    offs.push(j * n + sm.lo.max(0) as usize);
                    ranges.push(record_patches(&scr.steps, &mut patches));
                }
            });
            sens = Some(shift_data(gv, rv, offs, ranges, patches));
            sums
        } else if form == FastsimForm::Flat {
            with_scratch(n, m, |scr| {
                st.tx
                    .chunks_mut(n)
                    .zip(st.ty.chunks_mut(n))
                    .enumerate()
                    .map(|(j, (tx, ty))| strip::<true>(&sh, j, src(j), (tx, ty), scr, None))
                    .collect()
            })
        } else if form == FastsimForm::Merged {
            let mut scr = Scratch::new(n, m);
            st.tx
                .chunks_mut(n)
                .zip(st.ty.chunks_mut(n))
                .enumerate()
                .map(|(j, (tx, ty))| merged::strip_merged(&sh, j, src(j), (tx, ty), &mut scr))
                .collect()
        } else if form == FastsimForm::Strips {
            st.tx
                .par_chunks_mut(n)
                .zip(st.ty.par_chunks_mut(n))
                .enumerate()
                .with_min_len(STRIPS_PER_TASK)
                .map_init(
                    || Scratch::new(n, m),
                    |scr, (j, (tx, ty))| strip::<true>(&sh, j, src(j), (tx, ty), scr, None),
                )
                .collect()
        } else {
            let mut scr = Scratch::new(n, m);
            st.tx
                .chunks_mut(n)
                .zip(st.ty.chunks_mut(n))
                .enumerate()
                .map(|(j, (tx, ty))| strip::<false>(&sh, j, src(j), (tx, ty), &mut scr, None))
                .collect()
        };
        for s in &sums {
            tot.add(s, da, hs);
        }
        let Totals {
            mut out,
            slip_cells,
            patch_cells,
        } = tot;
        out.mu = mu;
        out.slip_fraction = if patch_cells > 0 {
            slip_cells as f64 / patch_cells as f64
        } else {
            0.0
        };
        vs.ins = ins;
        vs.subs = subs;
        match sens.as_mut() {
            Some(sn) => sn.xs = xs,
            None => vs.xs = xs,
        }
        spare::keep_vectors(vs);
        Ok((out, st, sens))
    }
}
