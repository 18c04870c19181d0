//! Zero contour of a gridded field by marching squares, joined into
//! polylines.

use std::collections::BTreeMap;

use crate::geom::Pt;

/// A grid edge: horizontal from node (i, j) to (i+1, j) or vertical from
/// (i, j) to (i, j+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Edge {
    H(usize, usize),
    V(usize, usize),
}

/// Polylines of the level `z = 0` of `z[j][i]` given at node positions
/// (`xs[i]`, `ys[j]`) (pixels). Squares with a non-finite corner are skipped.
/// Values `z ≥ 0` count as the positive side. Saddles are resolved by the
/// mean of the four corners. Deterministic: the output order depends only on
/// the data.
pub(crate) fn zero_contour(xs: &[f64], ys: &[f64], z: &[Vec<f64>]) -> Vec<Vec<Pt>> {
    let (nx, ny) = (xs.len(), ys.len());
    if nx < 2 || ny < 2 || z.len() != ny || z.iter().any(|r| r.len() != nx) {
        return Vec::new();
    }
    let point = |e: Edge| -> Pt {
        let (a, b, pa, pb) = match e {
            Edge::H(i, j) => (z[j][i], z[j][i + 1], (xs[i], ys[j]), (xs[i + 1], ys[j])),
            Edge::V(i, j) => (z[j][i], z[j + 1][i], (xs[i], ys[j]), (xs[i], ys[j + 1])),
        };
        // only crossed edges get here: one end ≥ 0 > the other, so a ≠ b
        let t = (a / (a - b)).clamp(0.0, 1.0);
        (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))
    };

    // segments as pairs of edges
    let mut segs: Vec<(Edge, Edge)> = Vec::new();
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let c = [z[j][i], z[j][i + 1], z[j + 1][i + 1], z[j + 1][i]];
            if c.iter().any(|v| !v.is_finite()) {
                continue;
            }
            let p = c.map(|v| v >= 0.0);
            // edges: 0 bottom (c0–c1), 1 right (c1–c2), 2 top (c3–c2), 3 left (c0–c3)
            let edges = [
                Edge::H(i, j),
                Edge::V(i + 1, j),
                Edge::H(i, j + 1),
                Edge::V(i, j),
            ];
            let crossed: Vec<usize> = [(0, 1), (1, 2), (3, 2), (0, 3)]
                .iter()
                .enumerate()
                .filter(|(_, &(a, b))| p[a] != p[b])
                .map(|(k, _)| k)
                .collect();
            match crossed.len() {
                2 => segs.push((edges[crossed[0]], edges[crossed[1]])),
                4 => {
                    let centre = c.iter().sum::<f64>() / 4.0 >= 0.0;
                    // cut off each corner whose sign differs from the centre
                    for (corner, (e1, e2)) in [(0, 3), (0, 1), (1, 2), (2, 3)].iter().enumerate() {
                        if p[corner] != centre {
                            segs.push((edges[*e1], edges[*e2]));
                        }
                    }
                }
                _ => {}
            }
        }
    }

    // join segments sharing an edge into chains
    let mut at: BTreeMap<Edge, Vec<usize>> = BTreeMap::new();
    for (k, &(a, b)) in segs.iter().enumerate() {
        at.entry(a).or_default().push(k);
        at.entry(b).or_default().push(k);
    }
    let mut used = vec![false; segs.len()];
    let mut out = Vec::new();
    for start in 0..segs.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let (a, b) = segs[start];
        let mut chain = std::collections::VecDeque::from([a, b]);
        // extend at the back, then at the front
        for back in [true, false] {
            loop {
                let end = if back { chain.back() } else { chain.front() };
                let Some(&end) = end else { break };
                let next = at
                    .get(&end)
                    .and_then(|ks| ks.iter().copied().find(|&k| !used[k]));
                let Some(k) = next else { break };
                used[k] = true;
                let (p, q) = segs[k];
                let other = if p == end { q } else { p };
                if back {
                    chain.push_back(other);
                } else {
                    chain.push_front(other);
                }
            }
        }
        out.push(chain.into_iter().map(point).collect());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_zero_line_is_one_polyline() {
        // z = x − 1.5 on x = 0..3: zero at x = 1.5 for every y
        let xs = [0.0, 1.0, 2.0, 3.0];
        let ys = [0.0, 10.0, 20.0];
        let z: Vec<Vec<f64>> = ys
            .iter()
            .map(|_| xs.iter().map(|x| x - 1.5).collect())
            .collect();
        let c = zero_contour(&xs, &ys, &z);
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].len(), 3);
        for p in &c[0] {
            assert!((p.0 - 1.5).abs() < 1e-12);
        }
    }

    #[test]
    fn circle_closes_and_nan_cells_are_skipped() {
        let n = 21;
        let xs: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let z: Vec<Vec<f64>> = (0..n)
            .map(|j| {
                (0..n)
                    .map(|i| ((i as f64 - 10.0).powi(2) + (j as f64 - 10.0).powi(2)).sqrt() - 6.0)
                    .collect()
            })
            .collect();
        let c = zero_contour(&xs, &xs, &z);
        assert_eq!(c.len(), 1);
        let ring = &c[0];
        assert_eq!(ring.first(), ring.last(), "closed ring");
        for p in ring {
            let r = ((p.0 - 10.0).powi(2) + (p.1 - 10.0).powi(2)).sqrt();
            assert!((r - 6.0).abs() < 0.3, "{r}");
        }
        let mut z2 = z.clone();
        z2[10][4] = f64::NAN;
        let c2 = zero_contour(&xs, &xs, &z2);
        assert_eq!(c2.len(), 1);
        assert_ne!(
            c2[0].first(),
            c2[0].last(),
            "ring opened by the missing value"
        );
    }
}
