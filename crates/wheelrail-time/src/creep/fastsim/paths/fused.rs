//! The fused form of a FASTSIM step (`FastsimForm::Fused`, time_domain.md §3.5 i): the
//! sub-steps of `Flat` (§3.5 g), with the last one fused with the sums and the Jacobian (one
//! pass over the final patch, no trial tractions stored, the Jacobian as moments of three
//! per-cell factors), the final patch written once into the new state (zeros outside it by
//! construction) and, on request, the per-cell projection factor kept for the state shift of
//! the single evaluation (§4.1).

use super::{strip_steps, sweep_strip, Scratch, Shared, StripStep, StripSums};

/// The projection factor recorded for a cell in stick (a slipping cell records g ∈ [0, 1]).
pub(in crate::creep) const STICK: f64 = -1.0;

/// One cell of the last sub-step (time_domain.md §3.5 c, g, i): the branch-free projection
/// of the trial (ttx, tty) on the bound; returns τ and the recorded factor (g in slip,
/// [`STICK`] in stick).
#[inline(always)]
fn project_g(ttx: f64, tty: f64, bound: f64) -> (f64, f64, f64) {
    let t2 = ttx * ttx + tty * tty;
    let b2 = bound * bound;
    let sl = t2 > b2;
    let s = if sl { t2 } else { b2 }.sqrt();
    let s = if s > super::TINY_PA {
        s
    } else {
        super::TINY_PA
    };
    let g = bound / s;
    (ttx * g, tty * g, if sl { g } else { STICK })
}

/// The bulk of the last sub-step, cells whose upstream neighbour was in the patch:
/// τ = P(τ_up − (s_x, a_y + b_y x)) into (fx, fy), the factors into `gs` (it vectorises).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn bulk(
    xs: &[f64],
    ux: &[f64],
    uy: &[f64],
    fx: &mut [f64],
    fy: &mut [f64],
    gs: &mut [f64],
    k: [f64; 5],
) {
    let [sx, ay, by, c0, c2] = k;
    let n = xs.len();
    let (ux, uy, fx, fy, gs) = (&ux[..n], &uy[..n], &mut fx[..n], &mut fy[..n], &mut gs[..n]);
    for c in 0..n {
        let x = xs[c];
        let bound = (c0 - c2 * (x * x)).max(0.0);
        let (px, py, g) = project_g(ux[c] - sx, uy[c] - (ay + by * x), bound);
        fx[c] = px;
        fy[c] = py;
        gs[c] = g;
    }
}

/// Σ τx, Σ τy, Σ x τy, the slip work Σ τ·L(τ_trial − τ) = Σ (1/g − 1)(L1 τx² + L2 τy²)
/// over the slipping cells, and the slip count, over a range of the final patch (two
/// lanes, branch-free; time_domain.md §3.5 i).
#[inline(always)]
fn force_sums(xs: &[f64], fx: &[f64], fy: &[f64], gs: &[f64], l12: (f64, f64)) -> [f64; 5] {
    let n = xs.len();
    let (fx, fy, gs) = (&fx[..n], &fy[..n], &gs[..n]);
    let mut acc = [[0.0f64; 2]; 5];
    let one = |c: usize| {
        let (px, py, g, x) = (fx[c], fy[c], gs[c], xs[c]);
        let sl = g >= 0.0;
        let gg = if g > super::TINY_PA {
            g
        } else {
            super::TINY_PA
        };
        let w = (1.0 / gg - 1.0) * (l12.0 * px * px + l12.1 * py * py);
        [
            px,
            py,
            x * py,
            if sl { w } else { 0.0 },
            if sl { 1.0 } else { 0.0 },
        ]
    };
    let whole = n / 2 * 2;
    for c in (0..whole).step_by(2) {
        for l in 0..2 {
            let v = one(c + l);
            for q in 0..5 {
                acc[q][l] += v[q];
            }
        }
    }
    for c in whole..n {
        let v = one(c);
        for q in 0..5 {
            acc[q][0] += v[q];
        }
    }
    [0, 1, 2, 3, 4].map(|q| acc[q][0] + acc[q][1])
}

/// The Jacobian moments over a range of the final patch with weight F = fa + fb x
/// (time_domain.md §3.5 i): Σ A, Σ B, Σ C, Σ B x, Σ C x, Σ C x² of F·P_m (A = C = F, B = 0 in
/// stick; A = F g(1 − e_x²), B = −F g e_x e_y, C = F g(1 − e_y²) in slip, e = τ/μp_z), and the
/// slipping cells' Σ τx, Σ τy, Σ x τy (two lanes, branch-free).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn jacobian_moments(
    xs: &[f64],
    fx: &[f64],
    fy: &[f64],
    gs: &[f64],
    c0: f64,
    c2: f64,
    fa: f64,
    fb: f64,
) -> [f64; 9] {
    let n = xs.len();
    let (fx, fy, gs) = (&fx[..n], &fy[..n], &gs[..n]);
    let mut acc = [[0.0f64; 2]; 9];
    let one = |c: usize| {
        let (px, py, g, x) = (fx[c], fy[c], gs[c], xs[c]);
        let f = fa + fb * x;
        let sl = g >= 0.0;
        let bound = (c0 - c2 * (x * x)).max(0.0);
        let b2 = bound * bound;
        let ib2 = 1.0 / if b2 > 1e-300 { b2 } else { 1e-300 };
        let fg = f * g;
        let a = if sl { fg * (1.0 - px * px * ib2) } else { f };
        let b = if sl { -fg * px * py * ib2 } else { 0.0 };
        let cc = if sl { fg * (1.0 - py * py * ib2) } else { f };
        let (sx, sy) = if sl { (px, py) } else { (0.0, 0.0) };
        [a, b, cc, b * x, cc * x, cc * (x * x), sx, sy, x * sy]
    };
    let whole = n / 2 * 2;
    for c in (0..whole).step_by(2) {
        for l in 0..2 {
            let v = one(c + l);
            for q in 0..9 {
                acc[q][l] += v[q];
            }
        }
    }
    for c in whole..n {
        let v = one(c);
        for q in 0..9 {
            acc[q][0] += v[q];
        }
    }
    [0, 1, 2, 3, 4, 5, 6, 7, 8].map(|q| acc[q][0] + acc[q][1])
}

/// The last sub-step of one strip with its sums (time_domain.md §3.5 i): from `src` (the
/// tractions at t_{m−1}, patch `[olo, ohi]`) the final patch `[lo, hi]` into (fx, fy) and the
/// projection factors into `gs` (one vectorised pass), then the sums from τ and g alone (no
/// trial tractions stored); returned before ΔxΔy.
#[allow(clippy::too_many_arguments)]
fn last_substep<const JAC: bool>(
    sh: &Shared,
    s: &StripStep,
    olo: isize,
    ohi: isize,
    eta: f64,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gs: &mut [f64],
) -> StripSums {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    let (lo, hi) = (s.lo, s.hi);
    let mut sums = StripSums::default();
    if lo > hi {
        return sums;
    }
    let (l1n, l2n, l3n) = sh.l;
    let yn = sh.bn * eta;
    let (fx, fy) = dst;
    // entry cells: the trial τ = −(a_j − x) w_new (weight F = a_j − x below)
    let entry = |c: isize, fx: &mut [f64], fy: &mut [f64], gs: &mut [f64]| {
        let cu = c as usize;
        let x = xs[cu];
        let len = s.ajn - x;
        let bound = (s.c0 - s.c2 * (x * x)).max(0.0);
        let (px, py, g) = project_g(-len * s.wxn, -len * (s.wy0n + s.wy1n * x), bound);
        fx[cu] = px;
        fy[cu] = py;
        gs[cu] = g;
    };
    let u0 = lo.max(olo + 1).max(1);
    let u1 = hi.min(ohi + 1);
    // [u0, u1] (possibly empty): the bulk, weight Δx m/2
    let (u0, u1) = if u0 > u1 { (hi + 1, hi) } else { (u0, u1) };
    for c in (lo..u0).chain(u1 + 1..=hi) {
        entry(c, fx, fy, gs);
    }
    let (a, b) = (u0 as usize, (u1 + 1) as usize);
    if a < b {
        let hdx = 0.5 * dx;
        let ay = hdx * (s.wy0o + s.wy1o * dx + s.wy0n);
        let by = hdx * (s.wy1o + s.wy1n);
        bulk(
            &xs[a..b],
            &src.0[a - 1..b - 1],
            &src.1[a - 1..b - 1],
            &mut fx[a..b],
            &mut fy[a..b],
            &mut gs[a..b],
            [s.sx, ay, by, s.c0, s.c2],
        );
    }
    let (lo, hi) = (lo as usize, hi as usize);
    let f = force_sums(
        &xs[lo..=hi],
        &fx[lo..=hi],
        &fy[lo..=hi],
        &gs[lo..=hi],
        (l1n, l2n),
    );
    sums.q = [f[0], f[1], f[2] - yn * f[0]];
    sums.slip_work = f[3];
    sums.slip_cells = f[4] as usize;
    sums.patch_cells = hi + 1 - lo;
    if JAC {
        // three ranges: leading entry cells, the bulk, trailing entry cells
        let fup = 0.5 * dx * m as f64;
        let mut mo = [0.0; 9];
        for (r0, r1, fa, fb) in [
            (lo, a.max(lo), s.ajn, -1.0),
            (a.max(lo), b.max(a.max(lo)), fup, 0.0),
            (b.max(a.max(lo)), hi + 1, s.ajn, -1.0),
        ] {
            if r0 < r1 {
                let v = jacobian_moments(
                    &xs[r0..r1],
                    &fx[r0..r1],
                    &fy[r0..r1],
                    &gs[r0..r1],
                    s.c0,
                    s.c2,
                    fa,
                    fb,
                );
                for q in 0..9 {
                    mo[q] += v[q];
                }
            }
        }
        let [sa, sb, sc, sbx, scx, scx2, stx, sty, sxty] = mo;
        let (il1, il2, il3) = (1.0 / l1n, 1.0 / l2n, 1.0 / l3n);
        let d = &mut sums.d_xi;
        d[0] = [-sa * il1, -sb * il2, (yn * sa - sbx) * il3];
        d[1] = [-sb * il1, -sc * il2, (yn * sb - scx) * il3];
        d[2] = [
            (yn * sa - sbx) * il1,
            (yn * sb - scx) * il2,
            (2.0 * yn * sbx - scx2 - yn * yn * sa) * il3,
        ];
        let mz = sxty - yn * stx;
        if sh.dmu != 0.0 && sh.nxy > 0.0 {
            // falling friction: dτ = (μp_z/μ) dμ/dv V ξ_c/|ξ| e per slipping cell
            for c in 0..2 {
                let kc = sh.dmu * sh.v * sh.xn[c] / (sh.nxy * sh.mu);
                d[0][c] += kc * stx;
                d[1][c] += kc * sty;
                d[2][c] += kc * mz;
            }
        }
        let ip = 1.0 / sh.p;
        sums.d_load = [stx * ip, sty * ip, mz * ip];
    }
    sums
}

/// One strip j of the fused form from the state at t_n (`src`) (time_domain.md §3.5 c, g,
/// i): sub-steps 1 … m − 1 as `Flat`, the last fused with the sums; the final patch is left
/// in `scr.bufs[0..2]` (m odd) or `scr.bufs[2..4]` (m even) and the projection factors in
/// `scr.trial[0]`, over the final patch `[steps[m].lo, steps[m].hi]`; returns the sums and
/// [lo, hi, u0, u1], [u0, u1] the cells whose upstream neighbour was in the patch.
#[inline(never)]
pub(super) fn strip_fused(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    scr: &mut Scratch,
) -> (StripSums, [isize; 4]) {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    let eta = strip_steps(sh, j, &mut scr.steps);
    let steps = &scr.steps;
    let [b0, b1, b2, b3] = &mut scr.bufs;
    let [gs, tr] = &mut scr.trial;
    // Sub-steps 1 … m − 1 ping-pong between (b2, b3) and (b0, b1) starting from `src` …
    for k in 1..m {
        let (olo, ohi) = (steps[k - 1].lo, steps[k - 1].hi);
        let (srck, dstk) = if k % 2 == 1 {
            ((&b2[..], &b3[..]), (&mut b0[..], &mut b1[..]))
        } else {
            ((&b0[..], &b1[..]), (&mut b2[..], &mut b3[..]))
        };
        let srck = if k == 1 { src } else { srck };
        sweep_strip::<true>(
            &steps[k],
            olo,
            ohi,
            xs,
            dx,
            srck,
            dstk,
            (&mut gs[..], &mut tr[..]),
            false,
        );
    }
    // … and the last one reads the pair of sub-step m − 1 (the state if m = 1) and writes
    // the other: (b0, b1) if m is odd, (b2, b3) if even.
    let (olo, ohi) = (steps[m - 1].lo, steps[m - 1].hi);
    let s = &steps[m];
    let (srcl, dstl) = if m % 2 == 1 {
        let srcl = if m == 1 { src } else { (&b2[..], &b3[..]) };
        (srcl, (&mut b0[..], &mut b1[..]))
    } else {
        ((&b0[..], &b1[..]), (&mut b2[..], &mut b3[..]))
    };
    let sums = if sh.jacobian {
        last_substep::<true>(sh, s, olo, ohi, eta, srcl, dstl, gs)
    } else {
        last_substep::<false>(sh, s, olo, ohi, eta, srcl, dstl, gs)
    };
    // the bulk range [u0, u1] of the last sub-step (Jacobian weight Δx m/2), as last_substep
    let u0 = s.lo.max(olo + 1).max(1);
    let u1 = s.hi.min(ohi + 1);
    (sums, [s.lo, s.hi, u0, u1])
}
