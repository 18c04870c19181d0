//! The fused form of a FASTSIM step (`FastsimForm::Fused`, time_domain.md §3.5 i): the
//! sub-steps of `Flat` (§3.5 g), with the last one fused with the sums and the Jacobian (one
//! pass over the final patch, no trial tractions stored, the Jacobian as moments of three
//! per-cell factors), the final patch written once into the new state (zeros outside it by
//! construction) and, on request, the per-cell projection factor kept for the state shift of
//! the single evaluation (§4.1).

use super::{
    bound_at, plan_strips, record_patches, spare, sweep_strip, Scratch, Shared, StripStep,
    StripSums, Totals,
};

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

/// An entry cell c of the last sub-step (time_domain.md §3.5 c, i): the trial
/// τ = −(a_j − x) w_new projected, τ into (fx, fy), the factors g, r into (gs, rs) (weight
/// F = a_j − x in the Jacobian). A function, not a closure: the closure was not inlined, and
/// out of line it was compiled without AVX2 (time_domain.md §3.5 m).
#[inline(always)]
fn entry(
    s: &StripStep,
    xs: &[f64],
    c: usize,
    (fx, fy): (&mut [f64], &mut [f64]),
    (gs, rs): (&mut [f64], &mut [f64]),
) {
    let x = xs[c];
    let (ttx, tty) = s.entry_trial(x);
    let (px, py, g, r) = project_g(ttx, tty, s.bound(x));
    fx[c] = px;
    fy[c] = py;
    gs[c] = g;
    rs[c] = r;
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
        let bound = bound_at(c0, c2, x);
        let (px, py, g, r) = project_g(ux[c] - sx, uy[c] - (ay + by * x), bound);
        fx[c] = px;
        fy[c] = py;
        gs[c] = g;
        rs[c] = r;
    }
}

/// Σ over the cells of a range of `one(k, τx, τy, g, r, x)` in four lanes (cell c in lane
/// c mod 4, the lanes added pairwise at the end by [`lanes_total`]), the form the compiler
/// vectorises four cells wide with AVX2 (time_domain.md §3.5 i, j, m) provided `one` has no
/// selects (min, max, abs and arithmetic: §3.5 m).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn lanes4<const Q: usize, K: Copy>(
    xs: &[f64],
    fx: &[f64],
    fy: &[f64],
    gs: &[f64],
    rs: &[f64],
    k: K,
    one: impl Fn(K, f64, f64, f64, f64, f64) -> [f64; Q],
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
            let v = one(k, px4[l], py4[l], g4[l], r4[l], x4[l]);
            for q in 0..Q {
                acc[q][l] += v[q];
            }
        }
    }
    for c in n / 4 * 4..n {
        let v = one(k, fx[c], fy[c], gs[c], rs[c], xs[c]);
        for q in 0..Q {
            acc[q][0] += v[q];
        }
    }
    lanes_total(&acc)
}

/// The lanes of each sum added pairwise, (l0 + l1) + (l2 + l3). Not inlined, on purpose: inlined,
/// the compiler packed the Q sums' totals into registers across the sums and then the
/// accumulators too (one register holding lane l of four sums: shuffles, half-width and
/// scalar code); behind a call each sum's four lanes are stored together, and the loops of
/// [`lanes4`] keep one register per sum (time_domain.md §3.5 m).
#[inline(never)]
fn lanes_total<const Q: usize>(acc: &[[f64; 4]; Q]) -> [f64; Q] {
    std::array::from_fn(|q| (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]))
}

/// The slip mark of a cell from its recorded factor g (g ∈ [0, 1] in slip, [`STICK`] = −1 in
/// stick): min(g + 1, 1) is 1 in slip and 0 in stick, exactly, with no select; likewise |g|
/// is g in slip and 1 in stick (time_domain.md §3.5 m).
#[inline(always)]
fn slip_mark(g: f64) -> f64 {
    (g + 1.0).min(1.0)
}

/// The terms of the forces, the slip work and the slip count of one cell of the final patch
/// (time_domain.md §3.5 i, j, m): τx, τy, x τy, (1/g − 1)(L1 τx² + L2 τy²) (zero in stick, where
/// |g| = 1 makes the factor 0), the slip mark. The same values as the selects of before.
#[inline(always)]
fn force_terms(l12: (f64, f64), px: f64, py: f64, g: f64, _r: f64, x: f64) -> [f64; 5] {
    let gg = g.abs().max(super::TINY_PA);
    let w = (1.0 / gg - 1.0) * (l12.0 * px * px + l12.1 * py * py);
    [px, py, x * py, w, slip_mark(g)]
}

/// The slipping cells' τx, τy, x τy (the slip mark times τ; for the Jacobian's load and
/// falling-friction terms, §3.5 i).
#[inline(always)]
fn slip_terms(_k: (), px: f64, py: f64, g: f64, _r: f64, x: f64) -> [f64; 3] {
    let sl = slip_mark(g);
    let (sx, sy) = (sl * px, sl * py);
    [sx, sy, x * sy]
}

/// The bulk's Jacobian terms of one cell (time_domain.md §3.5 i, j, m), the weight Δx m/2 taken
/// out: A′ = g − r τx², B′ = −r τx τy, C′ = g − r τy² (1, 0, 1 in stick: |g| = 1, r = 0).
#[inline(always)]
fn bulk_terms(_k: (), px: f64, py: f64, g: f64, r: f64, _x: f64) -> [f64; 3] {
    let ge = g.abs();
    let a = ge - r * (px * px);
    let b = -(r * (px * py));
    let c = ge - r * (py * py);
    [a, b, c]
}

/// The bulk's Jacobian terms of one cell times x (time_domain.md §3.5 i, j, m, p): B′x, C′x,
/// C′x² (as (C′x)x), B′ and C′ computed by the same operations as in [`bulk_terms`] (the
/// same values). A loop of its own: the six sums in one loop compiled half width with the
/// accumulators spilled (§3.5 p).
#[inline(always)]
fn bulk_terms_x(_k: (), px: f64, py: f64, g: f64, r: f64, x: f64) -> [f64; 3] {
    let ge = g.abs();
    let b = -(r * (px * py));
    let c = ge - r * (py * py);
    [b * x, c * x, c * x * x]
}

/// The Jacobian moment terms of one entry cell with weight F = fa + fb x (time_domain.md
/// §3.5 i, m): A, B, C, B x, C x, C x² of F·P_m (A = C = F, B = 0 in stick; A = F g(1 − e_x²),
/// B = −F g e_x e_y, C = F g(1 − e_y²) in slip, e = τ/μp_z, i.e. A = F(g − r τx²),
/// B = −F r τx τy, C = F(g − r τy²) with r = g/(μp_z)²: no division; §3.5 j); |g| for the
/// select of before (the same value).
#[inline(always)]
fn entry_terms((fa, fb): (f64, f64), px: f64, py: f64, g: f64, r: f64, x: f64) -> [f64; 6] {
    let f = fa + fb * x;
    // stick: |g| = 1 and r = 0, so A = C = F, B = 0
    let ge = g.abs();
    let fr = f * r;
    let a = f * ge - fr * (px * px);
    let b = -fr * (px * py);
    let cc = f * ge - fr * (py * py);
    [a, b, cc, b * x, cc * x, cc * (x * x)]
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
    let u0 = lo.max(olo + 1).max(1);
    let u1 = hi.min(ohi + 1);
    // [u0, u1] (possibly empty): the bulk, weight Δx m/2
    let (u0, u1) = if u0 > u1 { (hi + 1, hi) } else { (u0, u1) };
    // the entry cells: two plain loops (a chain of ranges was ≈ 6 % of a pass's
    // instructions, §3.5 p)
    for c in lo as usize..u0 as usize {
        entry(s, xs, c, (fx, fy), (gs, rs));
    }
    for c in (u1 + 1) as usize..(hi + 1) as usize {
        entry(s, xs, c, (fx, fy), (gs, rs));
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
    // the sums from τ, g, r with the terms inline (time_domain.md §3.5 m, p): one pass over
    // the final patch (forces, slip work, slip count), and for the Jacobian two over the bulk
    // (three moments each), one over the few entry cells, and one over the patch for the
    // slipping cells' τ (each sum four lanes, as the dot products of §3.5 j: the same bits but
    // for the last three sums)
    let np = hi + 1 - lo;
    let (xp, fxp, fyp) = (&xs[lo..=hi], &fx[lo..=hi], &fy[lo..=hi]);
    let (gp, rp) = (&gs[lo..=hi], &rs[lo..=hi]);
    let l12 = (l1n, l2n);
    let [sfx, sfy, sxfy, work, nslip] = lanes4(xp, fxp, fyp, gp, rp, l12, force_terms);
    sums.q = [sfx, sfy, sxfy - yn * sfx];
    sums.slip_work = work;
    sums.slip_cells = nslip as usize;
    sums.patch_cells = np;
    if JAC {
        // three ranges: leading entry cells (F = a_j − x), the bulk (F = Δx m/2), trailing
        // entry cells
        let fup = 0.5 * dx * m as f64;
        let mut mo = [0.0; 6];
        let (ba, bb) = (a.max(lo), b.max(a.max(lo)));
        for (r0, r1) in [(lo, ba), (bb, hi + 1)] {
            if r1 - r0 >= 4 {
                let v = lanes4(
                    &xs[r0..r1],
                    &fx[r0..r1],
                    &fy[r0..r1],
                    &gs[r0..r1],
                    &rs[r0..r1],
                    (s.ajn, -1.0),
                    entry_terms,
                );
                for q in 0..6 {
                    mo[q] += v[q];
                }
            } else if r0 < r1 {
                // fewer than four cells (the usual one): lane 0 of lanes4 without the lanes'
                // totals, which would add only zeros (a −0 total would become +0, which mo,
                // +0 or a non-zero sum, does not see: the same bits; §3.5 p)
                let mut v = [0.0; 6];
                for c in r0..r1 {
                    let t = entry_terms((s.ajn, -1.0), fx[c], fy[c], gs[c], rs[c], xs[c]);
                    for q in 0..6 {
                        v[q] += t[q];
                    }
                }
                for q in 0..6 {
                    mo[q] += v[q];
                }
            }
        }
        if ba < bb {
            let (xb, fxb, fyb) = (&xs[ba..bb], &fx[ba..bb], &fy[ba..bb]);
            let (gb, rb) = (&gs[ba..bb], &rs[ba..bb]);
            let [va, vb, vc] = lanes4(xb, fxb, fyb, gb, rb, (), bulk_terms);
            let [vbx, vcx, vcx2] = lanes4(xb, fxb, fyb, gb, rb, (), bulk_terms_x);
            for (q, v) in [va, vb, vc, vbx, vcx, vcx2].into_iter().enumerate() {
                mo[q] += fup * v;
            }
        }
        let [sa, sb, sc, sbx, scx, scx2] = mo;
        let [stx, sty, sxty] = lanes4(xp, fxp, fyp, gp, rp, (), slip_terms);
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
/// into `scr.trial[0]`, `scr.trial[1]`; no other cell of `dst`, `gr` is written. Writes the
/// sums into `sums` (a slot the caller reuses: no move of the sums per strip, §3.5 r) and
/// returns [lo, hi, u0, u1], [u0, u1] the cells whose upstream neighbour was in the patch.
/// The strip's constants are read from `scr.plan`, which strip 0 fills for all strips
/// (`paths::plan_strips`): the strips are called in order, 0 first.
///
/// The baseline compilation; the AVX2 one is [`strip_fused_avx2`] (time_domain.md §3.5 j):
/// the same source compiled twice, with AVX2 (four cells per instruction) where the processor
/// has it and for the baseline target otherwise, chosen once per evaluation ([`strips`]); no
/// fused multiply–add is written and Rust does not contract, so both give the same bits
/// (tested).
#[inline(never)]
fn strip_fused(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gr: Option<(&mut [f64], &mut [f64])>,
    scr: &mut Scratch,
    sums: &mut StripSums,
) -> [isize; 4] {
    strip_fused_body(sh, j, src, dst, gr, scr, sums)
}

/// [`strip_fused_body`] compiled with AVX2 (time_domain.md §3.5 j), called by
/// [`strips_avx2`] (not inlined: a name for the profiler, as [`strip_fused`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
fn strip_fused_avx2(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    gr: Option<(&mut [f64], &mut [f64])>,
    scr: &mut Scratch,
    sums: &mut StripSums,
) -> [isize; 4] {
    strip_fused_body(sh, j, src, dst, gr, scr, sums)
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
    sums: &mut StripSums,
) -> [isize; 4] {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    // the strip's constants, computed for all strips by strip 0 (paths::plan_strips, §3.5 p)
    if j == 0 {
        plan_strips(sh, &mut scr.plan);
    }
    let steps = &scr.plan.steps[j * (m + 1)..(j + 1) * (m + 1)];
    let eta = scr.plan.etas[j];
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
    *sums = if sh.jacobian {
        last_substep::<true>(sh, s, olo, ohi, eta, srcl, dst, gs, rs)
    } else {
        last_substep::<false>(sh, s, olo, ohi, eta, srcl, dst, gs, rs)
    };
    // the bulk range [u0, u1] of the last sub-step (Jacobian weight Δx m/2), as last_substep
    let u0 = s.lo.max(olo + 1).max(1);
    let u1 = s.hi.min(ohi + 1);
    [s.lo, s.hi, u0, u1]
}

/// What the strip loop of one `Fused` evaluation reads and writes (time_domain.md §3.5 i, n,
/// r): the state at t_n (all strips), the new state's rows and g, r (the sensitivity's, or
/// empty), the kept state's possibly non-zero ranges, the sensitivity's offsets, ranges and
/// patches, and the totals with the cell area and the sub-step.
pub(super) struct Strips<'a, 'b> {
    pub(super) sh: &'a Shared<'b>,
    pub(super) src: (&'a [f64], &'a [f64]),
    pub(super) tx: &'a mut [f64],
    pub(super) ty: &'a mut [f64],
    pub(super) gv: &'a mut [f64],
    pub(super) rv: &'a mut [f64],
    pub(super) dirty: Option<&'a [[usize; 2]]>,
    pub(super) sensitivity: bool,
    pub(super) offs: &'a mut Vec<usize>,
    pub(super) ranges: &'a mut Vec<[isize; 4]>,
    pub(super) patches: &'a mut Vec<[isize; 2]>,
    pub(super) tot: &'a mut Totals,
    pub(super) da: f64,
    pub(super) hs: f64,
}

/// The strip loop with `$strip` the strip function of one compilation: each strip's last
/// sub-step writes its final patch into the new state's row (the kept state's cells outside it
/// cleared), its g, r into the sensitivity's row; its sums go to one slot and are added to the
/// totals in strip order as it ends (§3.5 r).
macro_rules! strip_loop {
    ($a:ident, $scr:ident, $strip:ident) => {{
        let Strips {
            sh,
            src,
            tx,
            ty,
            gv,
            rv,
            dirty,
            sensitivity,
            offs,
            ranges,
            patches,
            tot,
            da,
            hs,
        } = $a;
        let (n, m) = (sh.n, sh.m);
        let mut su = StripSums::default();
        let rows = tx.chunks_mut(n).zip(ty.chunks_mut(n)).enumerate();
        let mut grs = gv.chunks_mut(n).zip(rv.chunks_mut(n));
        for (j, (txr, tyr)) in rows {
            let gr = grs.next();
            let srcj = (&src.0[j * n..(j + 1) * n], &src.1[j * n..(j + 1) * n]);
            let r = $strip(sh, j, srcj, (&mut *txr, &mut *tyr), gr, $scr, &mut su);
            let [lo, hi, ..] = r;
            if let Some(d) = dirty {
                spare::clear_outside(txr, tyr, d[j], lo, hi);
            }
            if sensitivity {
                offs.push(j * n + lo.max(0) as usize);
                let plan = &$scr.plan.steps[j * (m + 1)..(j + 1) * (m + 1)];
                ranges.push(record_patches(plan, patches));
            }
            tot.add(&su, da, hs);
        }
    }};
}

/// The strips of one `Fused` evaluation, the compilation of [`strip_fused_body`] chosen once
/// per evaluation, not per strip (time_domain.md §3.5 j, r).
pub(super) fn strips(a: Strips, scr: &mut Scratch) {
    #[cfg(target_arch = "x86_64")]
    if super::super::simd::avx2() {
        // SAFETY: the processor has AVX2 (checked at run time just above).
        return unsafe { strips_avx2(a, scr) };
    }
    strip_loop!(a, scr, strip_fused)
}

/// The strip loop compiled with AVX2, calling [`strip_fused_avx2`].
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn strips_avx2(a: Strips, scr: &mut Scratch) {
    strip_loop!(a, scr, strip_fused_avx2)
}
