//! The arrays of replaced states and of dropped sensitivities, kept per thread for the next
//! evaluation of the same grid (time_domain.md §3.5 n).

use std::cell::RefCell;

#[cfg(doc)]
use super::super::in_patch;
use super::super::FastsimState;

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
    let dirty: Vec<[usize; 2]> = ROOTS.with(|roots| {
        let mut roots = roots.borrow_mut();
        if roots.len() != ny {
            *roots = (0..ny)
                .map(|j| {
                    let eta = -1.0 + (2.0 * j as f64 + 1.0) / ny as f64;
                    (1.0 - eta * eta).sqrt()
                })
                .collect();
        }
        roots
            .iter()
            .map(|root| {
                let r = ia * root;
                // trunc(v) ∈ [⌊v⌋, ⌊v⌋ + 1] and ⌈v⌉ ≤ trunc(v) + 1 for v > 0: d0 ≤ lo − 1,
                // d1 ≥ hi + 2 (a NaN gives 0: the debug check below)
                let d0 = ((c - r) as isize - 1).max(0) as usize;
                let d1 = ((c + r) as isize + 2).clamp(0, n as isize) as usize;
                [d0.min(d1), d1]
            })
            .collect()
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
    for r in [d0..lo.min(d1).max(d0), hi1.max(d0).min(d1)..d1] {
        tx[r.clone()].fill(0.0);
        ty[r].fill(0.0);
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
