//! The fused form of a FASTSIM step (`FastsimForm::Fused`, time_domain.md §3.5 i): the
//! sub-steps of `Flat` (§3.5 g), with the last one fused with the sums and the Jacobian (one
//! pass over the final patch, no trial tractions stored, the Jacobian as moments of three
//! per-cell factors), the final patch written once into the new state (zeros outside it by
//! construction) and, on request, the per-cell projection factor kept for the state shift of
//! the single evaluation (§4.1).

use super::{strip_steps, sweep_strip, Scratch, Shared, StripStep, StripSums};

/// The projection factor recorded for a cell in stick (a slipping cell records g ∈ [0, 1]).
pub(in crate::creep) const STICK: f64 = -1.0;

/// One cell of the last sub-step (time_domain.md §3.5 c, g, i, j): the branch-free
/// projection of the trial (ttx, tty) on the bound; returns τ, the recorded factor (g in
/// slip, [`STICK`] in stick) and r = g/(μp_z)² (slip; 0 in stick), so that the Jacobian's
/// g e eᵀ = r τ τᵀ and the shift's projection need no division per cell.
#[inline(always)]
fn project_g(ttx: f64, tty: f64, bound: f64) -> (f64, f64, f64, f64) {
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
    let r = g / if b2 > 1e-300 { b2 } else { 1e-300 };
    (
        ttx * g,
        tty * g,
        if sl { g } else { STICK },
        if sl { r } else { 0.0 },
    )
}

/// The bulk of the last sub-step, cells whose upstream neighbour was in the patch:
/// τ = P(τ_up − (s_x, a_y + b_y x)) into (fx, fy), the factors g, r into `gs`, `rs` (it
/// vectorises).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn bulk(
    xs: &[f64],
    ux: &[f64],
    uy: &[f64],
    fx: &mut [f64],
    fy: &mut [f64],
    gs: &mut [f64],
    rs: &mut [f64],
    k: [f64; 5],
) {
    let [sx, ay, by, c0, c2] = k;
    let n = xs.len();
    let (ux, uy, fx, fy) = (&ux[..n], &uy[..n], &mut fx[..n], &mut fy[..n]);
    let (gs, rs) = (&mut gs[..n], &mut rs[..n]);
    for c in 0..n {
        let x = xs[c];
        let bound = (c0 - c2 * (x * x)).max(0.0);
        let (px, py, g, r) = project_g(ux[c] - sx, uy[c] - (ay + by * x), bound);
        fx[c] = px;
        fy[c] = py;
        gs[c] = g;
        rs[c] = r;
    }
}

/// Σ over the cells of a range of `one(τx, τy, g, r, x)` in four lanes (cell c in lane c mod 4,
/// the lanes added pairwise at the end), the form the compiler vectorises four cells wide
/// with AVX2 (time_domain.md §3.5 i, j).
#[inline(always)]
fn lanes4<const Q: usize>(
    xs: &[f64],
    fx: &[f64],
    fy: &[f64],
    gs: &[f64],
    rs: &[f64],
    one: impl Fn(f64, f64, f64, f64, f64) -> [f64; Q],
) -> [f64; Q] {
    let n = xs.len();
    let (fx, fy, gs, rs) = (&fx[..n], &fy[..n], &gs[..n], &rs[..n]);
    let mut acc = [[0.0f64; 4]; Q];
    let chunks = xs
        .chunks_exact(4)
        .zip(fx.chunks_exact(4))
        .zip(fy.chunks_exact(4))
        .zip(gs.chunks_exact(4))
        .zip(rs.chunks_exact(4));
    for ((((x4, px4), py4), g4), r4) in chunks {
        for l in 0..4 {
            let v = one(px4[l], py4[l], g4[l], r4[l], x4[l]);
            for q in 0..Q {
                acc[q][l] += v[q];
            }
        }
    }
    for c in n / 4 * 4..n {
        let v = one(fx[c], fy[c], gs[c], rs[c], xs[c]);
        for q in 0..Q {
            acc[q][0] += v[q];
        }
    }
    std::array::from_fn(|q| (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]))
}

/// Σ u (four lanes, cell c in lane c mod 4, added pairwise at the end: one AVX2 register).
#[inline(always)]
fn sum4(u: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let chunks = u.chunks_exact(4);
    let rest = chunks.remainder();
    for u4 in chunks {
        for l in 0..4 {
            acc[l] += u4[l];
        }
    }
    for v in rest {
        acc[0] += v;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// Σ u v (four lanes, as [`sum4`]).
#[inline(always)]
fn dot4(u: &[f64], v: &[f64]) -> f64 {
    let n = u.len();
    let v = &v[..n];
    let mut acc = [0.0f64; 4];
    for (u4, v4) in u.chunks_exact(4).zip(v.chunks_exact(4)) {
        for l in 0..4 {
            acc[l] += u4[l] * v4[l];
        }
    }
    for c in n / 4 * 4..n {
        acc[0] += u[c] * v[c];
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// Per cell of the final patch (time_domain.md §3.5 i, j), from τ, g, r: the entries of the
/// projection P_m, A′ = g − r τx², B′ = −r τx τy, C′ = g − r τy² (1, 0, 1 in stick), the slipping
/// cells' τx, τy, the slip work (1/g − 1)(L1 τx² + L2 τy²) and the slip mark (0 in stick),
/// into `out` (an element-wise loop: it vectorises four cells wide).
#[inline(always)]
fn cell_terms(
    fx: &[f64],
    fy: &[f64],
    gs: &[f64],
    rs: &[f64],
    l12: (f64, f64),
    out: &mut [Vec<f64>; 7],
) {
    let n = fx.len();
    let (fy, gs, rs) = (&fy[..n], &gs[..n], &rs[..n]);
    let [oa, ob, oc, osx, osy, ow, on] = out;
    let (oa, ob, oc) = (&mut oa[..n], &mut ob[..n], &mut oc[..n]);
    let (osx, osy, ow, on) = (&mut osx[..n], &mut osy[..n], &mut ow[..n], &mut on[..n]);
    for c in 0..n {
        let (px, py, g, r) = (fx[c], fy[c], gs[c], rs[c]);
        let sl = g >= 0.0;
        let ge = if sl { g } else { 1.0 };
        oa[c] = ge - r * (px * px);
        ob[c] = -(r * (px * py));
        oc[c] = ge - r * (py * py);
        osx[c] = if sl { px } else { 0.0 };
        osy[c] = if sl { py } else { 0.0 };
        let gg = if g > super::TINY_PA {
            g
        } else {
            super::TINY_PA
        };
        let w = (1.0 / gg - 1.0) * (l12.0 * px * px + l12.1 * py * py);
        ow[c] = if sl { w } else { 0.0 };
        on[c] = if sl { 1.0 } else { 0.0 };
    }
}

/// The Jacobian moments over a range of the final patch with weight F = fa + fb x
/// (time_domain.md §3.5 i): Σ A, Σ B, Σ C, Σ B x, Σ C x, Σ C x² of F·P_m (A = C = F, B = 0 in
/// stick; A = F g(1 − e_x²), B = −F g e_x e_y, C = F g(1 − e_y²) in slip, e = τ/μp_z, i.e.
/// A = F(g − r τx²), B = −F r τx τy, C = F(g − r τy²) with r = g/(μp_z)²: no division; §3.5
/// j), and the slipping cells' Σ τx, Σ τy, Σ x τy (four lanes, branch-free).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn jacobian_moments(
    xs: &[f64],
    fx: &[f64],
    fy: &[f64],
    gs: &[f64],
    rs: &[f64],
    fa: f64,
    fb: f64,
) -> [f64; 9] {
    lanes4(xs, fx, fy, gs, rs, |px, py, g, r, x| {
        let f = fa + fb * x;
        let sl = g >= 0.0;
        // stick: g → 1 and r = 0, so A = C = F, B = 0
        let ge = if sl { g } else { 1.0 };
        let fr = f * r;
        let a = f * ge - fr * (px * px);
        let b = -fr * (px * py);
        let cc = f * ge - fr * (py * py);
        let (sx, sy) = if sl { (px, py) } else { (0.0, 0.0) };
        [a, b, cc, b * x, cc * x, cc * (x * x), sx, sy, x * sy]
    })
}

/// The last sub-step of one strip with its sums (time_domain.md §3.5 i): from `src` (the
/// tractions at t_{m−1}, patch `[olo, ohi]`) the final patch `[lo, hi]` into (fx, fy) and the
/// projection factors into `gs`, `rs` (one vectorised pass), then the sums from τ, g, r alone (no
/// trial tractions stored); returned before ΔxΔy.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn last_substep<const JAC: bool>(
    sh: &Shared,
    s: &StripStep,
    olo: isize,
    ohi: isize,
    eta: f64,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gs: &mut [f64],
    rs: &mut [f64],
    tmp: &mut [Vec<f64>; 7],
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
    let entry = |c: isize, fx: &mut [f64], fy: &mut [f64], gs: &mut [f64], rs: &mut [f64]| {
        let cu = c as usize;
        let x = xs[cu];
        let len = s.ajn - x;
        let bound = (s.c0 - s.c2 * (x * x)).max(0.0);
        let (px, py, g, r) = project_g(-len * s.wxn, -len * (s.wy0n + s.wy1n * x), bound);
        fx[cu] = px;
        fy[cu] = py;
        gs[cu] = g;
        rs[cu] = r;
    };
    let u0 = lo.max(olo + 1).max(1);
    let u1 = hi.min(ohi + 1);
    // [u0, u1] (possibly empty): the bulk, weight Δx m/2
    let (u0, u1) = if u0 > u1 { (hi + 1, hi) } else { (u0, u1) };
    for c in (lo..u0).chain(u1 + 1..=hi) {
        entry(c, fx, fy, gs, rs);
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
            &mut rs[a..b],
            [s.sx, ay, by, s.c0, s.c2],
        );
    }
    let (lo, hi) = (lo as usize, hi as usize);
    // per-cell terms over the final patch, then the sums as dot products (time_domain.md §3.5
    // j): each a single four-lane accumulator, which vectorises
    cell_terms(
        &fx[lo..=hi],
        &fy[lo..=hi],
        &gs[lo..=hi],
        &rs[lo..=hi],
        (l1n, l2n),
        tmp,
    );
    let np = hi + 1 - lo;
    let (xp, fyp) = (&xs[lo..=hi], &fy[lo..=hi]);
    let sfx = sum4(&fx[lo..=hi]);
    sums.q = [sfx, sum4(fyp), dot4(xp, fyp) - yn * sfx];
    sums.slip_work = sum4(&tmp[5][..np]);
    sums.slip_cells = sum4(&tmp[6][..np]) as usize;
    sums.patch_cells = np;
    if JAC {
        // three ranges: leading entry cells (F = a_j − x), the bulk (F = Δx m/2), trailing
        // entry cells
        let fup = 0.5 * dx * m as f64;
        let mut mo = [0.0; 9];
        let (ba, bb) = (a.max(lo), b.max(a.max(lo)));
        for (r0, r1) in [(lo, ba), (bb, hi + 1)] {
            if r0 < r1 {
                let v = jacobian_moments(
                    &xs[r0..r1],
                    &fx[r0..r1],
                    &fy[r0..r1],
                    &gs[r0..r1],
                    &rs[r0..r1],
                    s.ajn,
                    -1.0,
                );
                for q in 0..9 {
                    mo[q] += v[q];
                }
            }
        }
        if ba < bb {
            let (t0, t1) = (ba - lo, bb - lo);
            let xb = &xs[ba..bb];
            let [ta, tb, tc, tsx, tsy, ..] = &*tmp;
            let (ta, tb, tc) = (&ta[t0..t1], &tb[t0..t1], &tc[t0..t1]);
            let cx2 = {
                // Σ C′ x² as Σ (C′ x) x
                let mut acc = [0.0f64; 4];
                for (c4, x4) in tc.chunks_exact(4).zip(xb.chunks_exact(4)) {
                    for l in 0..4 {
                        acc[l] += c4[l] * x4[l] * x4[l];
                    }
                }
                for c in tc.len() / 4 * 4..tc.len() {
                    acc[0] += tc[c] * xb[c] * xb[c];
                }
                (acc[0] + acc[1]) + (acc[2] + acc[3])
            };
            let bulk = [
                fup * sum4(ta),
                fup * sum4(tb),
                fup * sum4(tc),
                fup * dot4(tb, xb),
                fup * dot4(tc, xb),
                fup * cx2,
                sum4(&tsx[t0..t1]),
                sum4(&tsy[t0..t1]),
                dot4(xb, &tsy[t0..t1]),
            ];
            for q in 0..9 {
                mo[q] += bulk[q];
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
/// i, n): sub-steps 1 … m − 1 as `Flat`, the last fused with the sums; the last sub-step
/// writes the final patch `[steps[m].lo, steps[m].hi]` straight into the new state's row
/// `dst` and the projection factors g, r into `gr` (the sensitivity's row) or, without it,
/// into `scr.trial[0]`, `scr.trial[1]`; no other cell of `dst`, `gr` is written. Returns the
/// sums and [lo, hi, u0, u1], [u0, u1] the cells whose upstream neighbour was in the patch.
///
/// Dispatch (time_domain.md §3.5 j): the same source compiled twice, with AVX2 (four cells
/// per instruction) where the processor has it and for the baseline target otherwise; no
/// fused multiply–add is written and Rust does not contract, so both give the same bits
/// (tested).
#[inline(never)]
pub(super) fn strip_fused(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gr: Option<(&mut [f64], &mut [f64])>,
    scr: &mut Scratch,
) -> (StripSums, [isize; 4]) {
    #[cfg(target_arch = "x86_64")]
    if super::super::simd::avx2() {
        // SAFETY: the processor has AVX2 (checked at run time just above).
        return unsafe { strip_fused_avx2(sh, j, src, dst, gr, scr) };
    }
    strip_fused_body(sh, j, src, dst, gr, scr)
}

/// [`strip_fused_body`] compiled with AVX2 (time_domain.md §3.5 j).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn strip_fused_avx2(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gr: Option<(&mut [f64], &mut [f64])>,
    scr: &mut Scratch,
) -> (StripSums, [isize; 4]) {
    strip_fused_body(sh, j, src, dst, gr, scr)
}

/// The body of [`strip_fused`], inlined into each of its two compilations.
#[inline(always)]
fn strip_fused_body(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gr: Option<(&mut [f64], &mut [f64])>,
    scr: &mut Scratch,
) -> (StripSums, [isize; 4]) {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    let eta = strip_steps(sh, j, &mut scr.steps);
    let steps = &scr.steps;
    let [b0, b1, b2, b3] = &mut scr.bufs;
    let [gs, tr] = &mut scr.trial;
    let tmp = &mut scr.cells;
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
    // the new state's row (time_domain.md §3.5 n: no copy).
    let (olo, ohi) = (steps[m - 1].lo, steps[m - 1].hi);
    let s = &steps[m];
    let srcl = if m == 1 {
        src
    } else if m % 2 == 0 {
        (&b0[..], &b1[..])
    } else {
        (&b2[..], &b3[..])
    };
    let (gs, rs) = match gr {
        Some((g, r)) => (g, r),
        None => (&mut gs[..], &mut tr[..]),
    };
    let sums = if sh.jacobian {
        last_substep::<true>(sh, s, olo, ohi, eta, srcl, dst, gs, rs, tmp)
    } else {
        last_substep::<false>(sh, s, olo, ohi, eta, srcl, dst, gs, rs, tmp)
    };
    // the bulk range [u0, u1] of the last sub-step (Jacobian weight Δx m/2), as last_substep
    let u0 = s.lo.max(olo + 1).max(1);
    let u1 = s.hi.min(ohi + 1);
    (sums, [s.lo, s.hi, u0, u1])
}
