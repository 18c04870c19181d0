//! The arrays of replaced states and of dropped sensitivities, kept per thread for the next
//! evaluation of the same grid (time_domain.md §3.5 n).

use std::cell::RefCell;

#[cfg(doc)]
use super::super::in_patch;
use super::super::FastsimState;
use super::SubStep;
use crate::creep::CreepInput;

/// A replaced state's arrays and, per strip, the cells [a, b) that may be non-zero.
struct State {
    tx: Vec<f64>,
    ty: Vec<f64>,
    n: usize,
    dirty: Vec<[usize; 2]>,
}

thread_local! {
    static STATE: RefCell<Option<State>> = const { RefCell::new(None) };
    static FACTORS: RefCell<Option<(Vec<f64>, Vec<f64>)>> = const { RefCell::new(None) };
    /// √(1 − η_j²) of the strips of the last grid (its `ny`), for [`keep_state`].
    static ROOTS: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    /// The vector of a used state's non-zero ranges, for the next [`keep_state`].
    static DIRTY: RefCell<Vec<[usize; 2]>> = const { RefCell::new(Vec::new()) };
    static VECTORS: RefCell<Vectors> = const { RefCell::new(Vectors::new()) };
}

/// The small vectors of one evaluation (time_domain.md §3.5 r): the inputs and per-sub-step
/// constants at t_0 … t_m, the cell centres and the sensitivity's offsets, ranges, patches
/// and a(t_k). Kept per thread with their capacity and handed to the next evaluation empty
/// ([`vectors`]): every element is pushed again, none is read from before.
pub(super) struct Vectors {
    pub(super) ins: Vec<CreepInput>,
    pub(super) subs: Vec<SubStep>,
    pub(super) xs: Vec<f64>,
    pub(super) offs: Vec<usize>,
    pub(super) ranges: Vec<[isize; 4]>,
    pub(super) patches: Vec<[isize; 2]>,
    pub(super) a_sub: Vec<f64>,
}

impl Vectors {
    const fn new() -> Self {
        Vectors {
            ins: Vec::new(),
            subs: Vec::new(),
            xs: Vec::new(),
            offs: Vec::new(),
            ranges: Vec::new(),
            patches: Vec::new(),
            a_sub: Vec::new(),
        }
    }

    /// Each vector of `v` that holds more room than the kept one replaces it.
    fn keep(&mut self, v: Vectors) {
        fn put<T>(slot: &mut Vec<T>, v: Vec<T>) {
            if v.capacity() > slot.capacity() {
                *slot = v;
            }
        }
        put(&mut self.ins, v.ins);
        put(&mut self.subs, v.subs);
        put(&mut self.xs, v.xs);
        put(&mut self.offs, v.offs);
        put(&mut self.ranges, v.ranges);
        put(&mut self.patches, v.patches);
        put(&mut self.a_sub, v.a_sub);
    }
}

/// This thread's kept small vectors, each empty (length 0, its capacity kept); new empty
/// ones the first time.
pub(super) fn vectors() -> Vectors {
    let mut v = VECTORS.with(|c| std::mem::replace(&mut *c.borrow_mut(), Vectors::new()));
    v.ins.clear();
    v.subs.clear();
    v.xs.clear();
    v.offs.clear();
    v.ranges.clear();
    v.patches.clear();
    v.a_sub.clear();
    v
}

/// Keep a dropped sensitivity's small vectors (its cell centres, offsets, ranges, patches
/// and a(t_k)) for [`vectors`].
pub(in crate::creep) fn keep_shift_vectors(
    xs: Vec<f64>,
    offs: Vec<usize>,
    ranges: Vec<[isize; 4]>,
    patches: Vec<[isize; 2]>,
    a_sub: Vec<f64>,
) {
    keep_vectors(Vectors {
        ins: Vec::new(),
        subs: Vec::new(),
        xs,
        offs,
        ranges,
        patches,
        a_sub,
    });
}

/// Keep the small vectors of an evaluation for [`vectors`].
pub(super) fn keep_vectors(v: Vectors) {
    // `try_with`: nothing is kept while the thread's locals are being destroyed
    let _ = VECTORS.try_with(|c| c.borrow_mut().keep(v));
}

/// Keep the vector of a used state's non-zero ranges for the next [`keep_state`].
pub(super) fn keep_dirty(d: Vec<[usize; 2]>) {
    DIRTY.with(|c| *c.borrow_mut() = d);
}

/// Keep the arrays of `st`, a state this law made (zero outside its patch at `st.last`:
/// the invariant of time_domain.md §3.5 f), for [`state`]. Per strip the cells that may
/// be non-zero are the patch at `st.last` — [⌊c − r⌋ + 1, ⌈c + r⌉ − 1], c = cells/2 − ½,
/// r = a_j/Δx ([`in_patch`]) — and one cell either side (the law's final patch is that of
/// its last interpolated input, equal to `st.last` to an ulp, and r here is a_j/Δx to an
/// ulp: either moves a bound by at most one cell), taken wider still with truncation
/// for ⌊⌋, ⌈⌉ (checked in debug builds).
pub(in crate::creep) fn keep_state(st: FastsimState) {
    let (n, ny) = (st.cells, st.ny);
    if st.tx.len() != n * ny || st.ty.len() != n * ny || n == 0 {
        return;
    }
    let (c, ia) = (n as f64 / 2.0 - 0.5, st.last.semi_axes_m[0] / st.dx_m);
    let mut dirty = DIRTY.with(|c| std::mem::take(&mut *c.borrow_mut()));
    dirty.clear();
    ROOTS.with(|roots| {
        let mut roots = roots.borrow_mut();
        if roots.len() != ny {
            *roots = (0..ny)
                .map(|j| {
                    let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
                    (1.0 - eta * eta).sqrt()
                })
                .collect();
        }
        dirty.extend(roots.iter().map(|root| {
            let r = ia * root;
            // trunc(v) ∈ [⌊v⌋, ⌊v⌋ + 1] and ⌈v⌉ ≤ trunc(v) + 1 for v > 0: d0 ≤ lo − 1,
            // d1 ≥ hi + 2 (a NaN gives 0: the debug check below)
            let d0 = ((c - r) as isize - 1).max(0) as usize;
            let d1 = ((c + r) as isize + 2).clamp(0, n as isize) as usize;
            [d0.min(d1), d1]
        }));
    });
    #[cfg(debug_assertions)]
    for (j, d) in dirty.iter().enumerate() {
        let row = j * n..(j + 1) * n;
        for (i, (x, y)) in st.tx[row.clone()].iter().zip(&st.ty[row]).enumerate() {
            debug_assert!(
                (d[0]..d[1]).contains(&i) || (*x == 0.0 && *y == 0.0),
                "FASTSIM state non-zero outside its patch: strip {j}, cell {i}"
            );
        }
    }
    let kept = State {
        tx: st.tx,
        ty: st.ty,
        n,
        dirty,
    };
    STATE.with(|c| *c.borrow_mut() = Some(kept));
}

/// Arrays for a state of `ny` strips of `n` cells: a kept state's (with its possibly
/// non-zero ranges per strip) if one of that grid is kept, else zeros (no ranges).
pub(super) fn state(n: usize, ny: usize) -> (Vec<f64>, Vec<f64>, Option<Vec<[usize; 2]>>) {
    match STATE.with(|c| c.borrow_mut().take()) {
        Some(s) if s.n == n && s.dirty.len() == ny => (s.tx, s.ty, Some(s.dirty)),
        _ => (vec![0.0; n * ny], vec![0.0; n * ny], None),
    }
}

/// Zero the cells [d0, d1) of a row outside the patch [lo, hi] (which is written).
#[inline]
pub(super) fn clear_outside(tx: &mut [f64], ty: &mut [f64], d: [usize; 2], lo: isize, hi: isize) {
    let [d0, d1] = d;
    let (lo, hi1) = if lo > hi {
        (d1, d1)
    } else {
        (lo as usize, hi as usize + 1)
    };
    // One or two cells each side: plain stores, not four calls of `memset` per strip
    // (§3.5 r). The zero is passed through `black_box` (it is +0.0) so that the compiler
    // does not turn the loop back into calls of `memset`.
    let zero = std::hint::black_box(0.0);
    for r in [d0..lo.min(d1).max(d0), hi1.max(d0).min(d1)..d1] {
        let (xs, ys) = (&mut tx[r.clone()], &mut ty[r]);
        // (an index loop: fewer instructions than a zip of the two slices, §3.5 s)
        for i in 0..xs.len().min(ys.len()) {
            xs[i] = zero;
            ys[i] = zero;
        }
    }
}

/// Keep a dropped sensitivity's arrays g, r for [`factors`].
pub(in crate::creep) fn keep_factors(g: Vec<f64>, r: Vec<f64>) {
    // `try_with`: nothing is kept while the thread's locals are being destroyed
    let _ = FACTORS.try_with(|c| *c.borrow_mut() = Some((g, r)));
}

/// Tests: drop what is kept (the next evaluation starts from zeroed arrays).
#[cfg(test)]
pub(in crate::creep) fn forget() {
    STATE.with(|c| *c.borrow_mut() = None);
    FACTORS.with(|c| *c.borrow_mut() = None);
    DIRTY.with(|c| *c.borrow_mut() = Vec::new());
    VECTORS.with(|c| *c.borrow_mut() = Vectors::new());
}

/// Tests: append garbage to the kept small vectors and to the kept non-zero ranges (a
/// vector used without being emptied first shows).
#[cfg(test)]
pub(in crate::creep) fn poison_vectors() {
    VECTORS.with(|c| {
        let mut v = c.borrow_mut();
        let x = v.xs.first().copied().unwrap_or(f64::NAN);
        v.xs.extend([f64::NAN, x]);
        v.offs.extend([usize::MAX, 1]);
        v.ranges.extend([[-7, 9, -7, 9]; 2]);
        v.patches.extend([[-3, 5]; 2]);
        v.a_sub.extend([f64::NAN; 2]);
        if let Some(&i) = v.ins.first() {
            v.ins.extend([i; 2]);
        }
        if let Some(&s) = v.subs.first() {
            v.subs.extend([s; 2]);
        }
    });
    DIRTY.with(|c| c.borrow_mut().extend([[0, 0]; 3]));
}

/// Tests: fill the kept arrays g, r with NaN (a cell read before it is written shows).
#[cfg(test)]
pub(in crate::creep) fn poison_factors() {
    FACTORS.with(|c| {
        if let Some((g, r)) = c.borrow_mut().as_mut() {
            g.fill(f64::NAN);
            r.fill(f64::NAN);
        }
    });
}

/// Arrays g, r of `len` cells (a dropped sensitivity's if of that length, else zeros):
/// their values are never read before they are written.
pub(super) fn factors(len: usize) -> (Vec<f64>, Vec<f64>) {
    match FACTORS.with(|c| c.borrow_mut().take()) {
        Some((g, r)) if g.len() == len && r.len() == len => (g, r),
        _ => (vec![0.0; len], vec![0.0; len]),
    }
}
