//! The merged form of a FASTSIM step (`FastsimForm::Merged`, time_domain.md §3.5 h): the m
//! sub-steps of a rail step taken as one exact shift by m cells with the summed path
//! increment and one projection at t_{n+1}; the cells whose material path leaves the patch
//! within the step (the leading edge; the trailing side when the patch grows) follow the
//! sub-steps of §3.5 c one by one.

use super::{project, stay, strip_steps, strip_sums, Scratch, Shared, StripSums};

/// A bulk cell whose merged trial traction exceeds this fraction of the bound at t_{n+1}
/// is recomputed along its path (time_domain.md §3.5 h).
const NEAR_BOUND: f64 = 0.9;

/// Strip j of a merged step from the state at t_n (`src`) into the state at t_{n+1}
/// (`dst`, zero on entry) with its sums (time_domain.md §3.5 h). Not inlined: a name for the
/// profiler.
#[inline(never)]
pub(super) fn strip_merged(
    sh: &Shared,
    j: usize,
    src: (&[f64], &[f64]),
    dst: (&mut [f64], &mut [f64]),
    scr: &mut Scratch,
) -> StripSums {
    let (m, dx, xs) = (sh.m, sh.dx, sh.xs);
    let eta = strip_steps(sh, j, &mut scr.steps);
    let steps = &scr.steps;
    let (lo, hi) = (steps[m].lo, steps[m].hi);
    if lo > hi {
        return StripSums::default();
    }
    // Bulk: the final cells i whose path c_k = i − (m − k) is in the patch at every
    // t_k, k = 0 … m: i ∈ ∩_k [lo_k + m − k, hi_k + m − k].
    let mi = m as isize;
    let (mut b0, mut b1) = (lo, hi);
    for (k, s) in steps.iter().enumerate() {
        let q = mi - k as isize;
        b0 = b0.max(s.lo + q);
        b1 = b1.min(s.hi + q);
    }
    let [fx, fy, ..] = &mut scr.bufs;
    let [trx, try_] = &mut scr.trial;
    let hdx = 0.5 * dx;
    // The summed increment along a bulk path, Σ_k ½Δx[w_{k−1}(x_{c_k − 1}) + w_k(x_{c_k})]
    // with x_{c_k} = x_i + (m − k)Δx: (S_x, A_y + B_y x_i).
    let (mut sx, mut ay, mut by) = (0.0, 0.0, 0.0);
    for (k, s) in steps.iter().enumerate().skip(1) {
        let q = (m - k) as f64;
        sx += s.sx;
        ay += hdx * (s.wy0o + s.wy1o * ((q + 1.0) * dx) + s.wy0n + s.wy1n * (q * dx));
        by += hdx * (s.wy1o + s.wy1n);
    }
    let (l1n, l2n, _) = sh.l;
    let mut w_edge = 0.0;
    let mut w_exact = 0.0;
    // The other cells of the final patch: the sub-steps of §3.5 c along their path from
    // the last t_k at which it was outside the patch.
    let mut edge = |i: isize, fx: &mut [f64], fy: &mut [f64], trx: &mut [f64], try_: &mut [f64]| {
        let inside = |k: usize| {
            let c = i - (mi - k as isize);
            c >= steps[k].lo && c <= steps[k].hi
        };
        let k0 = (0..m).rev().find(|&k| !inside(k)).unwrap_or(0);
        // entry at t_{k0+1}
        let s = &steps[k0 + 1];
        let c = (i - (mi - (k0 + 1) as isize)) as usize;
        let x = xs[c];
        let (mut ttx, mut tty) = s.entry_trial(x);
        let (mut tx, mut ty) = project(ttx, tty, s.bound(x));
        for k in k0 + 2..=m {
            let s = &steps[k];
            let c = (i - (mi - k as isize)) as usize;
            let x = xs[c];
            ttx = tx - s.sx;
            tty = ty - hdx * (s.wy0o + s.wy1o * (x + dx) + s.wy0n + s.wy1n * x);
            (tx, ty) = project(ttx, tty, s.bound(x));
        }
        let iu = i as usize;
        fx[iu] = tx;
        fy[iu] = ty;
        trx[iu] = ttx;
        try_[iu] = tty;
        w_edge += tx * l1n * (ttx - tx) + ty * l2n * (tty - ty);
    };
    if b0 > b1 {
        for i in lo..=hi {
            edge(i, &mut fx[..], &mut fy[..], &mut trx[..], &mut try_[..]);
        }
    } else {
        for i in (lo..b0).chain(b1 + 1..=hi) {
            edge(i, &mut fx[..], &mut fy[..], &mut trx[..], &mut try_[..]);
        }
        let (a, b) = (b0 as usize, b1 as usize + 1);
        let s = &steps[m];
        stay::<true>(
            &xs[a..b],
            &src.0[a - m..b - m],
            &src.1[a - m..b - m],
            &mut fx[a..b],
            &mut fy[a..b],
            Some((&mut trx[a..b], &mut try_[a..b])),
            [sx, ay, by, s.c0, s.c2],
        );
        // Bulk cells at or near the bound at t_{n+1} (|τ_trial| > θ μp_z): the sub-steps of
        // §3.5 c along the path from τ_n(x_{i−m}), so that their projections are the
        // reference's; the others are in stick through the step (time_domain.md §3.5 h).
        for i in a..b {
            let x = xs[i];
            let bd = s.bound(x) * NEAR_BOUND;
            if trx[i] * trx[i] + try_[i] * try_[i] <= bd * bd {
                continue;
            }
            let (mut tx, mut ty) = (src.0[i - m], src.1[i - m]);
            let (mut ttx, mut tty) = (tx, ty);
            for (k, sk) in steps.iter().enumerate().skip(1) {
                let xc = xs[i - (m - k)];
                ttx = tx - sk.sx;
                tty = ty - hdx * (sk.wy0o + sk.wy1o * (xc + dx) + sk.wy0n + sk.wy1n * xc);
                (tx, ty) = project(ttx, tty, (sk.c0 - sk.c2 * (xc * xc)).max(0.0));
            }
            fx[i] = tx;
            fy[i] = ty;
            trx[i] = ttx;
            try_[i] = tty;
            w_exact += tx * l1n * (ttx - tx) + ty * l2n * (tty - ty);
        }
    }
    let mut sums = strip_sums(
        sh,
        steps,
        eta,
        (&fx[..], &fy[..]),
        (&trx[..], &try_[..]),
        dst,
        None,
    );
    // The slip work of a bulk cell is the removal over the whole step (m sub-steps), of an
    // edge cell over its last sub-step; the caller divides by h/m.
    let w_sub = w_edge + w_exact;
    sums.slip_work = (sums.slip_work + (m as f64 - 1.0) * w_sub) / m as f64;
    sums
}
