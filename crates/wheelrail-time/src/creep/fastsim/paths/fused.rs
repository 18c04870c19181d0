//! The fused form of a FASTSIM step (`FastsimForm::Fused`, time_domain.md §3.5 i): the
//! sub-steps of `Flat` (§3.5 g), with the last one fused with the sums and the Jacobian (one
//! pass over the final patch, no trial tractions stored, the Jacobian as moments of three
//! per-cell factors), the final patch written once into the new state (zeros outside it by
//! construction) and, on request, the per-cell projection factor kept for the state shift of
//! the single evaluation (§4.1).

use super::{strip_steps, sweep_strip, Scratch, Shared, StripStep, StripSums};

/// Accumulators of the fused last sub-step (per cell; time_domain.md §3.5 i): Σ τx, Σ τy,
/// Σ x τy, slip work, slip cells, the Jacobian moments Σ A, Σ B, Σ C, Σ B x, Σ C x, Σ C x²
/// and the slipping cells' Σ τx, Σ τy, Σ x τy.
const NACC: usize = 14;

/// The projection factor recorded for a cell in stick (a slipping cell records g ∈ [0, 1]).
pub(in crate::creep) const STICK: f64 = -1.0;

/// One cell of the last sub-step (time_domain.md §3.5 c, i): trial (ttx, tty) at x with the
/// bound and the Jacobian weight F (Δx m/2 in the bulk, the entry length at the edge); the
/// branch-free projection of §3.5 g; returns τ, the recorded factor and the accumulands.
#[inline(always)]
fn cell<const JAC: bool>(
    ttx: f64,
    tty: f64,
    x: f64,
    bound: f64,
    f: f64,
    l12: (f64, f64),
) -> (f64, f64, f64, [f64; NACC]) {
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
    let (px, py) = (ttx * g, tty * g);
    let w = px * l12.0 * (ttx - px) + py * l12.1 * (tty - py);
    let mut v = [0.0; NACC];
    v[0] = px;
    v[1] = py;
    v[2] = x * py;
    v[3] = w;
    v[4] = if sl { 1.0 } else { 0.0 };
    if JAC {
        // dτ/dξ = Pm dinc, Pm = g (I − e eᵀ) in slip, I in stick: A, B, C the entries of
        // F·Pm (time_domain.md §3.5 i).
        let is = 1.0 / s;
        let (e0, e1) = (ttx * is, tty * is);
        let fg = f * g;
        let a = if sl { fg * (1.0 - e0 * e0) } else { f };
        let b = if sl { -fg * e0 * e1 } else { 0.0 };
        let c = if sl { fg * (1.0 - e1 * e1) } else { f };
        v[5] = a;
        v[6] = b;
        v[7] = c;
        v[8] = b * x;
        v[9] = c * x;
        v[10] = c * (x * x);
        v[11] = if sl { px } else { 0.0 };
        v[12] = if sl { py } else { 0.0 };
        v[13] = if sl { x * py } else { 0.0 };
    }
    (px, py, if sl { g } else { STICK }, v)
}

/// The bulk of the last sub-step, cells whose upstream neighbour was in the patch:
/// τ = P(τ_up − (s_x, a_y + b_y x)) written into (fx, fy) (and the factor into `gs`),
/// accumulated into `acc` with four partial sums per quantity (it vectorises).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn bulk<const JAC: bool>(
    xs: &[f64],
    ux: &[f64],
    uy: &[f64],
    fx: &mut [f64],
    fy: &mut [f64],
    gs: &mut [f64],
    k: [f64; 6],
    l12: (f64, f64),
    acc: &mut [[f64; 4]; NACC],
) {
    let [sx, ay, by, c0, c2, fup] = k;
    let n = xs.len();
    let (ux, uy, fx, fy, gs) = (&ux[..n], &uy[..n], &mut fx[..n], &mut fy[..n], &mut gs[..n]);
    let whole = n / 4 * 4;
    for c4 in (0..whole).step_by(4) {
        for l in 0..4 {
            let c = c4 + l;
            let x = xs[c];
            let ttx = ux[c] - sx;
            let tty = uy[c] - (ay + by * x);
            let bound = (c0 - c2 * (x * x)).max(0.0);
            let (px, py, g, v) = cell::<JAC>(ttx, tty, x, bound, fup, l12);
            fx[c] = px;
            fy[c] = py;
            gs[c] = g;
            for q in 0..NACC {
                acc[q][l] += v[q];
            }
        }
    }
    for c in whole..n {
        let x = xs[c];
        let ttx = ux[c] - sx;
        let tty = uy[c] - (ay + by * x);
        let bound = (c0 - c2 * (x * x)).max(0.0);
        let (px, py, g, v) = cell::<JAC>(ttx, tty, x, bound, fup, l12);
        fx[c] = px;
        fy[c] = py;
        gs[c] = g;
        for q in 0..NACC {
            acc[q][0] += v[q];
        }
    }
}

/// The last sub-step of one strip fused with its sums (time_domain.md §3.5 i): from `src`
/// (the tractions at t_{m−1}, patch `[olo, ohi]`) the final patch `[lo, hi]` into (fx, fy)
/// and the projection factors into `gs`; the sums (before ΔxΔy) returned.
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
    let l12 = (l1n, l2n);
    let yn = sh.bn * eta;
    let (fx, fy) = dst;
    let mut acc = [[0.0f64; 4]; NACC];
    // entry cells: the trial τ = −(a_j − x) w_new, weight F = a_j − x
    let mut entry = |c: isize, fx: &mut [f64], fy: &mut [f64], gs: &mut [f64]| {
        let cu = c as usize;
        let x = xs[cu];
        let len = s.ajn - x;
        let (ttx, tty) = (-len * s.wxn, -len * (s.wy0n + s.wy1n * x));
        let bound = (s.c0 - s.c2 * (x * x)).max(0.0);
        let (px, py, g, v) = cell::<JAC>(ttx, tty, x, bound, len, l12);
        fx[cu] = px;
        fy[cu] = py;
        gs[cu] = g;
        for (q, vq) in v.iter().enumerate() {
            acc[q][0] += vq;
        }
    };
    let u0 = lo.max(olo + 1).max(1);
    let u1 = hi.min(ohi + 1);
    if u0 > u1 {
        for c in lo..=hi {
            entry(c, fx, fy, gs);
        }
    } else {
        for c in (lo..u0).chain(u1 + 1..=hi) {
            entry(c, fx, fy, gs);
        }
        let (a, b) = (u0 as usize, u1 as usize + 1);
        let hdx = 0.5 * dx;
        let ay = hdx * (s.wy0o + s.wy1o * dx + s.wy0n);
        let by = hdx * (s.wy1o + s.wy1n);
        let fup = 0.5 * dx * m as f64;
        bulk::<JAC>(
            &xs[a..b],
            &src.0[a - 1..b - 1],
            &src.1[a - 1..b - 1],
            &mut fx[a..b],
            &mut fy[a..b],
            &mut gs[a..b],
            [s.sx, ay, by, s.c0, s.c2, fup],
            l12,
            &mut acc,
        );
    }
    let tot = |q: usize| (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]);
    let (sfx, sxfy) = (tot(0), tot(2));
    sums.q = [sfx, tot(1), sxfy - yn * sfx];
    sums.slip_work = tot(3);
    sums.slip_cells = tot(4) as usize;
    sums.patch_cells = (hi + 1 - lo) as usize;
    if JAC {
        let (sa, sb, sc, sbx, scx, scx2) = (tot(5), tot(6), tot(7), tot(8), tot(9), tot(10));
        let (il1, il2, il3) = (1.0 / l1n, 1.0 / l2n, 1.0 / l3n);
        let d = &mut sums.d_xi;
        d[0] = [-sa * il1, -sb * il2, (yn * sa - sbx) * il3];
        d[1] = [-sb * il1, -sc * il2, (yn * sb - scx) * il3];
        d[2] = [
            (yn * sa - sbx) * il1,
            (yn * sb - scx) * il2,
            (2.0 * yn * sbx - scx2 - yn * yn * sa) * il3,
        ];
        let (stx, sty, sxty) = (tot(11), tot(12), tot(13));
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
