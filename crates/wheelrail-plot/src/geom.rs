//! Pixel-space geometry: clipping polylines to a rectangle and cutting them
//! into dashes.

/// A point in pixel coordinates (x right, y down).
pub(crate) type Pt = (f64, f64);

/// An axis-aligned rectangle, `x0 ≤ x1`, `y0 ≤ y1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Self {
        Rect {
            x0: x0.min(x1),
            y0: y0.min(y1),
            x1: x0.max(x1),
            y1: y0.max(y1),
        }
    }
    pub fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    pub fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    pub fn contains(&self, p: Pt, margin: f64) -> bool {
        p.0 >= self.x0 - margin
            && p.0 <= self.x1 + margin
            && p.1 >= self.y0 - margin
            && p.1 <= self.y1 + margin
    }
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

/// Liang–Barsky: the part of segment `a`–`b` inside `r` as parameters
/// `(t0, t1)` along it, or `None`.
fn clip_params(a: Pt, b: Pt, r: &Rect) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// Clips a polyline to `r`, splitting it where it leaves the rectangle.
/// Runs of fewer than two points are dropped.
pub(crate) fn clip_polyline(pts: &[Pt], r: &Rect) -> Vec<Vec<Pt>> {
    let mut runs: Vec<Vec<Pt>> = Vec::new();
    let mut cur: Vec<Pt> = Vec::new();
    let finite = |p: Pt| p.0.is_finite() && p.1.is_finite();
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let clipped = if finite(a) && finite(b) {
            clip_params(a, b, r)
        } else {
            None
        };
        match clipped {
            Some((t0, t1)) => {
                let p = (a.0 + t0 * (b.0 - a.0), a.1 + t0 * (b.1 - a.1));
                let q = (a.0 + t1 * (b.0 - a.0), a.1 + t1 * (b.1 - a.1));
                if t0 > 0.0 || cur.is_empty() {
                    if cur.len() >= 2 {
                        runs.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(p);
                }
                cur.push(q);
                if t1 < 1.0 {
                    runs.push(std::mem::take(&mut cur));
                }
            }
            None => {
                if cur.len() >= 2 {
                    runs.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() >= 2 {
        runs.push(cur);
    }
    runs.retain(|r| r.len() >= 2);
    runs
}

/// Cuts a polyline into the "on" pieces of a dash `pattern` (alternating on
/// and off lengths in px, starting with on). The pattern continues across
/// vertices. A zero-length "on" piece is returned as a single point (drawn as
/// a round dot by a round-capped stroke).
pub(crate) fn dash(run: &[Pt], pattern: &[f64]) -> Vec<Vec<Pt>> {
    let total: f64 = pattern.iter().sum();
    if pattern.is_empty() || total <= 0.0 || run.len() < 2 {
        return vec![run.to_vec()];
    }
    let mut out = Vec::new();
    let mut k = 0usize; // index into pattern
    let mut left = pattern[0]; // length left in the current pattern element
    let mut cur: Vec<Pt> = vec![run[0]];
    for w in run.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut pos = 0.0;
        while len - pos >= left {
            pos += left;
            let t = if len > 0.0 { pos / len } else { 0.0 };
            let p = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
            if k % 2 == 0 {
                // end of an "on" piece
                cur.push(p);
                if cur.len() == 2 && cur[0] == cur[1] {
                    cur.pop();
                }
                out.push(std::mem::take(&mut cur));
            } else {
                cur = vec![p];
            }
            k = (k + 1) % pattern.len();
            left = pattern[k];
        }
        left -= len - pos;
        if k % 2 == 0 {
            cur.push(b);
        }
    }
    if k % 2 == 0 && !cur.is_empty() {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_and_trims() {
        let r = Rect::new(0.0, 0.0, 10.0, 10.0);
        let pts = [
            (-5.0, 5.0),
            (5.0, 5.0),
            (5.0, 15.0),
            (8.0, 15.0),
            (8.0, 5.0),
            (9.0, 5.0),
        ];
        let runs = clip_polyline(&pts, &r);
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(0.0, 5.0), (5.0, 5.0), (5.0, 10.0)]);
        assert_eq!(runs[1], vec![(8.0, 10.0), (8.0, 5.0), (9.0, 5.0)]);
        assert!(clip_polyline(&[(20.0, 20.0), (30.0, 30.0)], &r).is_empty());
    }

    #[test]
    fn dashes_follow_the_pattern_across_vertices() {
        let run = [(0.0, 0.0), (5.0, 0.0), (10.0, 0.0)];
        let d = dash(&run, &[4.0, 2.0]);
        assert_eq!(d.len(), 2);
        assert_eq!(d[0], vec![(0.0, 0.0), (4.0, 0.0)]);
        assert_eq!(d[1], vec![(6.0, 0.0), (10.0, 0.0)]);
        // dots: zero-length dashes become single points
        let d = dash(&[(0.0, 0.0), (10.0, 0.0)], &[0.0, 5.0]);
        assert_eq!(
            d,
            vec![vec![(0.0, 0.0)], vec![(5.0, 0.0)], vec![(10.0, 0.0)]]
        );
        // dash-dot
        let d = dash(&[(0.0, 0.0), (20.0, 0.0)], &[6.0, 3.0, 0.0, 3.0]);
        assert_eq!(d[0], vec![(0.0, 0.0), (6.0, 0.0)]);
        assert_eq!(d[1], vec![(9.0, 0.0)]);
        assert_eq!(d[2], vec![(12.0, 0.0), (18.0, 0.0)]);
    }
}
