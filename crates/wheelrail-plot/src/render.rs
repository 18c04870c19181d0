//! Layout and drawing of a [`Figure`] on a [`Canvas`].
//!
//! Order of work: validate data and fix value ranges (no pixels needed), then
//! margins that depend only on the font (top, bottom), then y ticks (they
//! depend on the plot height) and with them the left margins, then x ticks.
//! Margins are aligned across each grid row and column, so stacked amplitude
//! and phase panels share their plot edges.

use crate::canvas::{Anchor, Canvas, Stroke};
use crate::font::{self, CAP, DESCENT};
use crate::geom::{clip_polyline, Pt, Rect};
use crate::{colormap, contour, ticks};
use crate::{Axis, Color, Error, Figure, Legend, LineStyle, Panel, Plot, Result, Surface};

const GRID_MAJOR: Color = Color::rgb(0xd2, 0xd2, 0xd2);
const GRID_MINOR: Color = Color::rgb(0xec, 0xec, 0xec);
const LEGEND_EDGE: Color = Color::rgb(0xa8, 0xa8, 0xa8);
const TEXT: Color = Color::BLACK;

pub(crate) fn check_size((w, h): (u32, u32)) -> Result<(u32, u32)> {
    if !(16..=16384).contains(&w) || !(16..=16384).contains(&h) {
        return Err(Error::InvalidFigure(format!(
            "size {w}×{h} px is outside 16…16384"
        )));
    }
    Ok((w, h))
}

/// Font sizes and line widths, all derived from one base size `em`.
struct Metrics {
    em: f64,
    tick_em: f64,
    title_em: f64,
    fig_title_em: f64,
    legend_em: f64,
    pad: f64,
    tick_len: f64,
    line_w: f64,
    grid_w: f64,
    frame_w: f64,
}

impl Metrics {
    fn new(em: f64) -> Self {
        Metrics {
            em,
            tick_em: 0.86 * em,
            title_em: em,
            fig_title_em: 1.2 * em,
            legend_em: 0.86 * em,
            pad: 0.5 * em,
            tick_len: 0.35 * em,
            line_w: (0.09 * em).max(1.0),
            grid_w: 1.0,
            frame_w: (em / 22.0).round().max(1.0),
        }
    }
}

/// A validated axis: final value range, lo < hi.
#[derive(Clone, Debug)]
struct Ax {
    lo: f64,
    hi: f64,
    log: bool,
    label: String,
    ticks: Option<Vec<f64>>,
}

impl Ax {
    fn t(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }
    /// Pixel position of `v` on a screen interval from `p0` (at lo) to `p1`.
    fn px(&self, v: f64, p0: f64, p1: f64) -> f64 {
        let (a, b) = (self.t(self.lo), self.t(self.hi));
        p0 + (self.t(v) - a) / (b - a) * (p1 - p0)
    }
    fn px_t(&self, t: f64, p0: f64, p1: f64) -> f64 {
        let (a, b) = (self.t(self.lo), self.t(self.hi));
        p0 + (t - a) / (b - a) * (p1 - p0)
    }
}

struct Ticks {
    major: Vec<f64>,
    labels: Vec<String>,
    minor: Vec<f64>,
    exponent: i32,
}

/// One series, split into drawable runs in data space.
struct Line {
    label: String,
    runs: Vec<Vec<Pt>>,
    stroke: Stroke,
}

enum Body<'a> {
    Lines { lines: Vec<Line>, legend: Legend },
    Map { s: &'a Surface, limit: f64 },
}

struct Prep<'a> {
    title: &'a str,
    x: Ax,
    y: Ax,
    body: Body<'a>,
}

fn axis_error(plot: usize, what: String) -> Error {
    Error::InvalidAxis { plot, what }
}

/// Checks an explicit range/ticks and returns the range to use, or `None`.
fn explicit_range(plot: usize, name: &str, a: &Axis) -> Result<Option<(f64, f64)>> {
    if let Some(t) = &a.ticks {
        if t.iter().any(|v| !v.is_finite() || (a.log && *v <= 0.0)) {
            return Err(axis_error(
                plot,
                format!("{name} axis: ticks must be finite (and > 0 on a log axis)"),
            ));
        }
    }
    match a.range {
        None => Ok(None),
        Some((lo, hi)) => {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) || (a.log && lo <= 0.0) {
                Err(axis_error(
                    plot,
                    format!(
                        "{name} axis: range ({lo}, {hi}) must be finite and increasing{}",
                        if a.log {
                            ", with min > 0 on a log axis"
                        } else {
                            ""
                        }
                    ),
                ))
            } else {
                Ok(Some((lo, hi)))
            }
        }
    }
}

/// Widens a degenerate data range.
fn widen(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    if hi > lo {
        return (lo, hi);
    }
    if log {
        (lo / 10f64.sqrt(), hi * 10f64.sqrt())
    } else {
        let d = if lo != 0.0 { lo.abs() * 0.1 } else { 1.0 };
        (lo - d, hi + d)
    }
}

/// Pads a data range by `f` of its span on each side (in log space on log
/// axes).
fn pad_range(lo: f64, hi: f64, log: bool, f: f64) -> (f64, f64) {
    if log {
        let (a, b) = (lo.log10(), hi.log10());
        let d = (b - a) * f;
        // stay within the normal doubles
        (
            10f64.powf((a - d).max(-307.0)),
            10f64.powf((b + d).min(308.0)),
        )
    } else {
        let d = (hi - lo) * f;
        ((lo - d).max(f64::MIN), (hi + d).min(f64::MAX))
    }
}

fn make_ax(a: &Axis, lo: f64, hi: f64) -> Ax {
    Ax {
        lo,
        hi,
        log: a.log,
        label: a.label.clone(),
        ticks: a.ticks.clone(),
    }
}

/// An axis over `[lo, hi]`, refused if that span cannot be drawn (values
/// near ±f64::MAX on a linear axis make it infinite).
fn checked_ax(plot: usize, name: &str, a: &Axis, lo: f64, hi: f64) -> Result<Ax> {
    let ax = make_ax(a, lo, hi);
    let span = ax.t(hi) - ax.t(lo);
    if !(span.is_finite() && span > 0.0) {
        return Err(axis_error(
            plot,
            format!("{name} axis: data range ({lo:e}, {hi:e}) is too wide to draw"),
        ));
    }
    Ok(ax)
}

fn series_stroke(style: LineStyle, color: Color, m: &Metrics) -> Stroke {
    Stroke {
        color,
        width: m.line_w,
        dash: style.dash_pattern().iter().map(|v| v * m.line_w).collect(),
    }
}

fn prep_lines<'a>(plot: usize, p: &'a Panel, m: &Metrics) -> Result<Prep<'a>> {
    let xr = explicit_range(plot, "x", &p.x_axis)?;
    let yr = explicit_range(plot, "y", &p.y_axis)?;
    let (xl, yl) = (p.x_axis.log, p.y_axis.log);
    let ok =
        |x: f64, y: f64| x.is_finite() && y.is_finite() && (!xl || x > 0.0) && (!yl || y > 0.0);
    let jump = p.break_jumps.filter(|j| j.is_finite() && *j > 0.0);

    let mut lines = Vec::with_capacity(p.series.len());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (k, s) in p.series.iter().enumerate() {
        if s.x.len() != s.y.len() {
            return Err(Error::LengthMismatch {
                plot,
                label: s.label.clone(),
                x: s.x.len(),
                y: s.y.len(),
            });
        }
        let mut runs: Vec<Vec<Pt>> = Vec::new();
        let mut cur: Vec<Pt> = Vec::new();
        let mut any = false;
        for (&x, &y) in s.x.iter().zip(&s.y) {
            if !ok(x, y) {
                if !cur.is_empty() {
                    runs.push(std::mem::take(&mut cur));
                }
                continue;
            }
            any = true;
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
            if let (Some(j), Some(last)) = (jump, cur.last()) {
                if (y - last.1).abs() > j {
                    runs.push(std::mem::take(&mut cur));
                }
            }
            cur.push((x, y));
        }
        if !cur.is_empty() {
            runs.push(cur);
        }
        // an isolated point is drawn as a dot (a zero-length round-capped line)
        for r in runs.iter_mut().filter(|r| r.len() == 1) {
            r.push(r[0]);
        }
        if !any {
            return Err(Error::EmptySeries {
                plot,
                label: s.label.clone(),
            });
        }
        let color = s
            .color
            .unwrap_or(colormap::PALETTE[k % colormap::PALETTE.len()]);
        lines.push(Line {
            label: s.label.clone(),
            runs,
            stroke: series_stroke(s.style, color, m),
        });
    }
    if lines.is_empty() {
        // an empty panel still gets axes
        (x0, x1) = if xl { (1.0, 10.0) } else { (0.0, 1.0) };
        (y0, y1) = if yl { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    let (xlo, xhi) = xr.unwrap_or_else(|| widen(x0, x1, xl));
    let (ylo, yhi) = yr.unwrap_or_else(|| {
        let (a, b) = widen(y0, y1, yl);
        pad_range(a, b, yl, 0.05)
    });
    Ok(Prep {
        title: &p.title,
        x: checked_ax(plot, "x", &p.x_axis, xlo, xhi)?,
        y: checked_ax(plot, "y", &p.y_axis, ylo, yhi)?,
        body: Body::Lines {
            lines,
            legend: p.legend,
        },
    })
}

fn prep_map(plot: usize, s: &Surface) -> Result<Prep<'_>> {
    let bad = |what: String| Error::InvalidSurface { plot, what };
    let xr = explicit_range(plot, "x", &s.x_axis)?;
    let yr = explicit_range(plot, "y", &s.y_axis)?;
    for (name, v, log) in [("x", &s.x, s.x_axis.log), ("y", &s.y, s.y_axis.log)] {
        if v.len() < 2 {
            return Err(bad(format!(
                "{name} grid needs at least 2 values, has {}",
                v.len()
            )));
        }
        if v.iter().any(|a| !a.is_finite() || (log && *a <= 0.0)) {
            return Err(bad(format!(
                "{name} grid values must be finite{}",
                if log { " and > 0 (log axis)" } else { "" }
            )));
        }
        if v.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad(format!("{name} grid must be strictly increasing")));
        }
    }
    if s.z.len() != s.y.len() {
        return Err(bad(format!(
            "z has {} rows but y has {} values",
            s.z.len(),
            s.y.len()
        )));
    }
    if let Some((j, r)) = s.z.iter().enumerate().find(|(_, r)| r.len() != s.x.len()) {
        return Err(bad(format!(
            "z row {j} has {} values but x has {}",
            r.len(),
            s.x.len()
        )));
    }
    let zmax =
        s.z.iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold(None, |m: Option<f64>, v| {
                Some(m.map_or(v.abs(), |m| m.max(v.abs())))
            });
    let Some(zmax) = zmax else {
        return Err(bad("z has no finite value".into()));
    };
    let limit = match s.limit {
        Some(l) if l.is_finite() && l > 0.0 => l,
        Some(l) => return Err(bad(format!("colour limit {l} must be finite and > 0"))),
        None if zmax > 0.0 => zmax,
        None => 1.0,
    };
    let (xlo, xhi) = xr.unwrap_or((s.x[0], s.x[s.x.len() - 1]));
    let (ylo, yhi) = yr.unwrap_or((s.y[0], s.y[s.y.len() - 1]));
    Ok(Prep {
        title: &s.title,
        x: checked_ax(plot, "x", &s.x_axis, xlo, xhi)?,
        y: checked_ax(plot, "y", &s.y_axis, ylo, yhi)?,
        body: Body::Map { s, limit },
    })
}

/// `"rθ (m)"` with exponent −3 → `"rθ (10⁻³ m)"`.
fn with_exponent(label: &str, e: i32) -> String {
    if e == 0 {
        return label.to_string();
    }
    let f = format!("10{}", ticks::superscript(e));
    match label.rfind('(') {
        Some(i) if label.ends_with(')') => {
            format!("{}{f} {}", &label[..=i], &label[i + 1..])
        }
        _ if label.is_empty() => format!("×{f}"),
        _ => format!("{label} (×{f})"),
    }
}

fn max_width(labels: &[String], em: f64) -> Result<f64> {
    labels
        .iter()
        .try_fold(0.0f64, |m, s| Ok(m.max(font::text_width(s, em)?)))
}

/// Chooses ticks for `ax` over a screen length `len` px.
fn axis_ticks(ax: &Ax, len: f64, horizontal: bool, m: &Metrics) -> Result<Ticks> {
    let within = |v: &f64| {
        let (a, b, t) = (ax.t(ax.lo), ax.t(ax.hi), ax.t(*v));
        t >= a - 1e-9 * (b - a) && t <= b + 1e-9 * (b - a)
    };
    let fmt = |t: &[f64]| -> (Vec<String>, i32) {
        if ax.log {
            (ticks::format_log(t), 0)
        } else {
            ticks::format_linear(t)
        }
    };
    let fits = |t: &[f64], labels: &[String]| -> Result<bool> {
        let pos: Vec<f64> = t.iter().map(|&v| ax.px(v, 0.0, len)).collect();
        for k in 1..t.len() {
            let gap = (pos[k] - pos[k - 1]).abs();
            let need = if horizontal {
                (font::text_width(&labels[k], m.tick_em)?
                    + font::text_width(&labels[k - 1], m.tick_em)?)
                    / 2.0
                    + 0.8 * m.em
            } else {
                1.6 * m.tick_em
            };
            if gap < need {
                return Ok(false);
            }
        }
        Ok(true)
    };
    let minor_of = |major: &[f64]| {
        if ax.log {
            ticks::log_minor_ticks(ax.lo, ax.hi, major)
        } else {
            Vec::new()
        }
    };
    if let Some(explicit) = &ax.ticks {
        let major: Vec<f64> = explicit.iter().copied().filter(within).collect();
        let (labels, exponent) = fmt(&major);
        let minor = minor_of(&major);
        return Ok(Ticks {
            major,
            labels,
            minor,
            exponent,
        });
    }
    let candidates: Vec<Vec<f64>> = if ax.log {
        let mut c = ticks::log_tick_candidates(ax.lo, ax.hi);
        // 2×10⁻⁹, 5×10⁻⁹ … are busy: with power labels prefer plain decades
        // when there are at least three of them
        let decades = ticks::log_ticks(ax.lo, ax.hi, &[1], 1);
        if c.len() > 1
            && decades.len() >= 3
            && c[1] == decades
            && ticks::format_log(&c[0])[0].contains('×')
        {
            c.remove(0);
        }
        c
    } else {
        let per = if horizontal { 3.5 } else { 2.0 } * m.em;
        let n_max = ((len / per).floor() as usize).clamp(1, 12);
        let mut c: Vec<Vec<f64>> = Vec::new();
        for n in (1..=n_max).rev() {
            let t = ticks::linear_ticks(ax.lo, ax.hi, n);
            if c.last() != Some(&t) && !t.is_empty() {
                c.push(t);
            }
        }
        c
    };
    let mut chosen: Option<(Vec<f64>, Vec<String>, i32)> = None;
    for t in &candidates {
        let (labels, e) = fmt(t);
        if fits(t, &labels)? {
            chosen = Some((t.clone(), labels, e));
            break;
        }
    }
    let (major, labels, exponent) = match chosen {
        Some(c) => c,
        None => {
            let t = candidates.last().cloned().unwrap_or_default();
            let (l, e) = fmt(&t);
            (t, l, e)
        }
    };
    let minor = minor_of(&major);
    Ok(Ticks {
        major,
        labels,
        minor,
        exponent,
    })
}

/// Colour-bar geometry relative to the plot's right edge.
struct BarLayout {
    gap: f64,
    width: f64,
}

fn bar_layout(m: &Metrics) -> BarLayout {
    BarLayout {
        gap: 1.3 * m.em,
        width: 0.9 * m.em,
    }
}

fn top_bottom(p: &Prep, m: &Metrics) -> (f64, f64) {
    let title_block = if p.title.is_empty() {
        0.6 * m.em
    } else {
        m.title_em * (CAP + 0.1 + DESCENT) + 0.45 * m.em
    };
    let end_block = match &p.body {
        Body::Map { s, .. } if s.end_labels.is_some() => m.legend_em * (CAP + DESCENT) + 0.5 * m.em,
        _ => 0.0,
    };
    let top = m.pad + title_block.max(end_block);
    let xlabel = if p.x.label.is_empty() {
        0.0
    } else {
        0.3 * m.em + 1.1 * m.em
    };
    let bottom = m.tick_len + 0.3 * m.em + 1.1 * m.tick_em + xlabel + m.pad;
    (top, bottom)
}

pub(crate) fn render(fig: &Figure, c: &mut dyn Canvas) -> Result<()> {
    let (w, h) = check_size(fig.size)?;
    let (w, h) = (f64::from(w), f64::from(h));
    let n = fig.plots.len();
    if n == 0 {
        return Err(Error::InvalidFigure("no plots".into()));
    }
    let (rows, cols) = fig.grid.unwrap_or((n, 1));
    if rows == 0 || cols == 0 || rows * cols < n {
        return Err(Error::InvalidFigure(format!(
            "grid {rows}×{cols} has room for {} plots but {n} were given",
            rows * cols
        )));
    }
    let em = match fig.font_size {
        Some(f) if f.is_finite() && f > 0.0 => f,
        Some(f) => return Err(Error::InvalidFigure(format!("font size {f} must be > 0"))),
        None => ((w / cols as f64 * h / rows as f64).sqrt() / 32.0).clamp(9.0, 28.0),
    };
    let m = Metrics::new(em);

    let preps: Vec<Prep> = fig
        .plots
        .iter()
        .enumerate()
        .map(|(k, p)| match p {
            Plot::Lines(p) => prep_lines(k, p, &m),
            Plot::Map(s) => prep_map(k, s),
        })
        .collect::<Result<_>>()?;

    let header = if fig.title.is_empty() {
        0.0
    } else {
        m.pad + m.fig_title_em * (CAP + 0.1 + DESCENT) + 0.2 * m.em
    };
    let cw = w / cols as f64;
    let ch = (h - header) / rows as f64;
    let cell = |k: usize| (k / cols, k % cols);

    // rows: top and bottom margins
    let mut top_r = vec![0.0f64; rows];
    let mut bot_r = vec![0.0f64; rows];
    for (k, p) in preps.iter().enumerate() {
        let (r, _) = cell(k);
        let (t, b) = top_bottom(p, &m);
        top_r[r] = top_r[r].max(t);
        bot_r[r] = bot_r[r].max(b);
    }
    let plot_h = |r: usize| (ch - top_r[r] - bot_r[r]).max(10.0);

    // y ticks, colour-bar ticks; left and right margins
    let mut yticks = Vec::with_capacity(n);
    let mut bar_ticks: Vec<Option<Ticks>> = Vec::with_capacity(n);
    let mut left_c = vec![0.0f64; cols];
    let mut right_c = vec![0.0f64; cols];
    let bl = bar_layout(&m);
    for (k, p) in preps.iter().enumerate() {
        let (r, col) = cell(k);
        let yt = axis_ticks(&p.y, plot_h(r), false, &m)?;
        let ylabel = if p.y.label.is_empty() {
            0.0
        } else {
            1.1 * m.em + 0.35 * m.em
        };
        let left = m.pad + ylabel + max_width(&yt.labels, m.tick_em)? + 0.3 * m.em + m.tick_len;
        let (right, bt) = match &p.body {
            Body::Lines { lines, legend } => {
                let outside = match legend {
                    Legend::Outside => legend_size(lines, *legend, &m)?
                        .map_or(0.0, |(w, _)| w + LEGEND_OUTSIDE_GAP * m.em),
                    _ => 0.0,
                };
                (m.pad + (0.9 * m.em).max(outside), None)
            }
            Body::Map { s, limit } => {
                let bar_ax = Ax {
                    lo: -limit,
                    hi: *limit,
                    log: false,
                    label: s.colorbar_label.clone(),
                    ticks: None,
                };
                let bt = axis_ticks(&bar_ax, plot_h(r), false, &m)?;
                let label = if s.colorbar_label.is_empty() {
                    0.0
                } else {
                    0.35 * m.em + 1.1 * m.em
                };
                let block = bl.gap
                    + bl.width
                    + m.tick_len
                    + 0.3 * m.em
                    + max_width(&bt.labels, m.tick_em)?
                    + label
                    + m.pad;
                let ends = match &s.end_labels {
                    Some((a, b)) => {
                        let wa = font::text_width(a, m.legend_em)?;
                        let wb = font::text_width(b, m.legend_em)?;
                        bl.gap + wa.max(wb) + m.pad
                    }
                    None => 0.0,
                };
                (block.max(ends), Some(bt))
            }
        };
        bar_ticks.push(bt);
        left_c[col] = left_c[col].max(left);
        right_c[col] = right_c[col].max(right);
        yticks.push(yt);
    }
    let plot_w = |col: usize| (cw - left_c[col] - right_c[col]).max(10.0);

    // background, figure title
    if !fig.title.is_empty() {
        c.text(
            &fig.title,
            w / 2.0,
            m.pad + CAP * m.fig_title_em + 0.1 * m.em,
            m.fig_title_em,
            Anchor::Middle,
            false,
            TEXT,
        )?;
    }

    for (k, p) in preps.iter().enumerate() {
        let (r, col) = cell(k);
        let cx = col as f64 * cw;
        let cy = header + r as f64 * ch;
        let plot = Rect::new(
            cx + left_c[col],
            cy + top_r[r],
            cx + left_c[col] + plot_w(col),
            cy + top_r[r] + plot_h(r),
        );
        let xt = axis_ticks(&p.x, plot.w(), true, &m)?;
        let frame = Frame {
            cell: Rect::new(cx, cy, cx + cw, cy + ch),
            plot,
            xt: &xt,
            yt: &yticks[k],
        };
        draw_plot(c, p, &frame, bar_ticks[k].as_ref(), &m)?;
    }
    Ok(())
}

struct Frame<'t> {
    cell: Rect,
    plot: Rect,
    xt: &'t Ticks,
    yt: &'t Ticks,
}

fn draw_plot(
    c: &mut dyn Canvas,
    p: &Prep,
    f: &Frame,
    bt: Option<&Ticks>,
    m: &Metrics,
) -> Result<()> {
    let pr = f.plot;
    let xp = |v: f64| p.x.px(v, pr.x0, pr.x1);
    let yp = |v: f64| p.y.px(v, pr.y1, pr.y0);
    let near_edge = |a: f64, e0: f64, e1: f64| (a - e0).abs() < 0.5 || (a - e1).abs() < 0.5;
    let thin = |color| Stroke {
        color,
        width: m.grid_w,
        dash: Vec::new(),
    };

    match &p.body {
        Body::Lines { lines, legend } => {
            // grid: minor, then major
            for (ticks_x, ticks_y, color) in [
                (&f.xt.minor, &f.yt.minor, GRID_MINOR),
                (&f.xt.major, &f.yt.major, GRID_MAJOR),
            ] {
                let mut segs = Vec::new();
                for &v in ticks_x {
                    let x = xp(v);
                    if !near_edge(x, pr.x0, pr.x1) {
                        segs.push(((x, pr.y0), (x, pr.y1)));
                    }
                }
                for &v in ticks_y {
                    let y = yp(v);
                    if !near_edge(y, pr.y0, pr.y1) {
                        segs.push(((pr.x0, y), (pr.x1, y)));
                    }
                }
                let class = if color == GRID_MINOR {
                    "grid-minor"
                } else {
                    "grid-major"
                };
                c.segments(&segs, &thin(color), class);
            }
            // data
            let mut drawn: Vec<Vec<Vec<Pt>>> = Vec::with_capacity(lines.len());
            for line in lines {
                let mut runs = Vec::new();
                for run in &line.runs {
                    let px: Vec<Pt> = run.iter().map(|&(x, y)| (xp(x), yp(y))).collect();
                    runs.extend(clip_polyline(&px, &pr));
                }
                c.polylines(&runs, &line.stroke, "series");
                drawn.push(runs);
            }
            draw_axes(c, p, f, m)?;
            draw_legend(c, lines, &drawn, *legend, &pr, m)?;
        }
        Body::Map { s, limit } => {
            draw_map(c, p, s, *limit, &pr, m);
            draw_axes(c, p, f, m)?;
            if let Some(bt) = bt {
                draw_colorbar(c, s, *limit, bt, f, m)?;
            }
        }
    }
    Ok(())
}

fn draw_axes(c: &mut dyn Canvas, p: &Prep, f: &Frame, m: &Metrics) -> Result<()> {
    let pr = f.plot;
    let xp = |v: f64| p.x.px(v, pr.x0, pr.x1);
    let yp = |v: f64| p.y.px(v, pr.y1, pr.y0);
    let ink = Stroke {
        color: Color::BLACK,
        width: m.frame_w,
        dash: Vec::new(),
    };
    c.rect(pr, None, Some(&ink));
    let mut major = Vec::new();
    let mut minor = Vec::new();
    for &v in &f.xt.major {
        let x = xp(v);
        major.push(((x, pr.y1), (x, pr.y1 + m.tick_len)));
    }
    for &v in &f.xt.minor {
        let x = xp(v);
        minor.push(((x, pr.y1), (x, pr.y1 + 0.55 * m.tick_len)));
    }
    for &v in &f.yt.major {
        let y = yp(v);
        major.push(((pr.x0 - m.tick_len, y), (pr.x0, y)));
    }
    for &v in &f.yt.minor {
        let y = yp(v);
        minor.push(((pr.x0 - 0.55 * m.tick_len, y), (pr.x0, y)));
    }
    c.segments(&major, &ink, "ticks");
    c.segments(&minor, &ink, "ticks-minor");

    let xbase = pr.y1 + m.tick_len + 0.3 * m.em + CAP * m.tick_em;
    for (v, s) in f.xt.major.iter().zip(&f.xt.labels) {
        c.text(s, xp(*v), xbase, m.tick_em, Anchor::Middle, false, TEXT)?;
    }
    for (v, s) in f.yt.major.iter().zip(&f.yt.labels) {
        let y = yp(*v) + CAP * m.tick_em / 2.0;
        c.text(
            s,
            pr.x0 - m.tick_len - 0.3 * m.em,
            y,
            m.tick_em,
            Anchor::End,
            false,
            TEXT,
        )?;
    }
    let xlabel = with_exponent(&p.x.label, f.xt.exponent);
    if !xlabel.is_empty() {
        let base = pr.y1 + m.tick_len + 0.3 * m.em + 1.1 * m.tick_em + 0.3 * m.em + 0.8 * m.em;
        c.text(
            &xlabel,
            (pr.x0 + pr.x1) / 2.0,
            base,
            m.em,
            Anchor::Middle,
            false,
            TEXT,
        )?;
    }
    let ylabel = with_exponent(&p.y.label, f.yt.exponent);
    if !ylabel.is_empty() {
        // next to this panel's own tick labels (rotated: descenders point right)
        let w = max_width(&f.yt.labels, m.tick_em)?;
        let x = pr.x0 - m.tick_len - 0.3 * m.em - w - 0.35 * m.em - DESCENT * m.em;
        c.text(
            &ylabel,
            x,
            (pr.y0 + pr.y1) / 2.0,
            m.em,
            Anchor::Middle,
            true,
            TEXT,
        )?;
    }
    if !p.title.is_empty() {
        let base = pr.y0 - 0.45 * m.em - DESCENT * m.title_em;
        c.text(p.title, pr.x0, base, m.title_em, Anchor::Start, false, TEXT)?;
    }
    Ok(())
}

/// Legend box size `(w, h)` for the labelled lines, or `None` if there is
/// nothing to show.
fn legend_size(lines: &[Line], legend: Legend, m: &Metrics) -> Result<Option<(f64, f64)>> {
    let n = lines.iter().filter(|l| !l.label.is_empty()).count();
    if n == 0 || legend == Legend::Hidden {
        return Ok(None);
    }
    let label_w = lines.iter().try_fold(0.0f64, |a, l| {
        Ok::<_, Error>(a.max(font::text_width(&l.label, m.legend_em)?))
    })?;
    let w = 2.0 * LEGEND_INNER * m.em + LEGEND_SAMPLE * m.em + 0.4 * m.em + label_w;
    let h = 2.0 * 0.3 * m.em + n as f64 * 1.3 * m.legend_em;
    Ok(Some((w, h)))
}

const LEGEND_INNER: f64 = 0.45;
const LEGEND_SAMPLE: f64 = 2.4;
/// Gap between the plot area and an outside legend, in em.
const LEGEND_OUTSIDE_GAP: f64 = 0.6;

fn draw_legend(
    c: &mut dyn Canvas,
    lines: &[Line],
    drawn: &[Vec<Vec<Pt>>],
    legend: Legend,
    pr: &Rect,
    m: &Metrics,
) -> Result<()> {
    let Some((bw, bh)) = legend_size(lines, legend, m)? else {
        return Ok(());
    };
    let inset = 0.4 * m.em;
    // positions: (horizontal, vertical) with 0 = left/top, 1 = centre, 2 = right/bottom
    let place = |(hx, vy): (u8, u8)| -> Rect {
        let x = match hx {
            0 => pr.x0 + inset,
            1 => (pr.x0 + pr.x1 - bw) / 2.0,
            _ => pr.x1 - inset - bw,
        };
        let y = match vy {
            0 => pr.y0 + inset,
            1 => (pr.y0 + pr.y1 - bh) / 2.0,
            _ => pr.y1 - inset - bh,
        };
        Rect::new(x, y, x + bw, y + bh)
    };
    let b = match legend {
        Legend::TopLeft => place((0, 0)),
        Legend::TopRight => place((2, 0)),
        Legend::BottomLeft => place((0, 2)),
        Legend::BottomRight => place((2, 2)),
        Legend::Outside => {
            let x = pr.x1 + LEGEND_OUTSIDE_GAP * m.em;
            Rect::new(x, pr.y0, x + bw, pr.y0 + bh)
        }
        Legend::Auto | Legend::Hidden => {
            // count data samples (every ≤ 4 px along the lines) under each box
            let mut pts: Vec<Pt> = Vec::new();
            for run in drawn.iter().flatten() {
                for w in run.windows(2) {
                    let (a, b) = (w[0], w[1]);
                    let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
                    let n = (len / 4.0).ceil().max(1.0) as usize;
                    for k in 0..n {
                        let t = k as f64 / n as f64;
                        pts.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
                    }
                }
                if let Some(&p) = run.last() {
                    pts.push(p);
                }
            }
            let order = [
                (2, 0),
                (0, 0),
                (2, 2),
                (0, 2),
                (1, 0),
                (1, 2),
                (2, 1),
                (0, 1),
            ];
            let mut best = (usize::MAX, place(order[0]));
            for pos in order {
                let r = place(pos);
                let count = pts.iter().filter(|&&p| r.contains(p, 0.3 * m.em)).count();
                if count < best.0 {
                    best = (count, r);
                }
            }
            best.1
        }
    };
    c.rect(
        b,
        Some((Color::WHITE, 0.88)),
        Some(&Stroke {
            color: LEGEND_EDGE,
            width: m.grid_w,
            dash: Vec::new(),
        }),
    );
    let row = 1.3 * m.legend_em;
    for (i, line) in lines.iter().filter(|l| !l.label.is_empty()).enumerate() {
        let yc = b.y0 + 0.3 * m.em + (i as f64 + 0.5) * row;
        let x0 = b.x0 + LEGEND_INNER * m.em;
        let x1 = x0 + LEGEND_SAMPLE * m.em;
        c.polylines(&[vec![(x0, yc), (x1, yc)]], &line.stroke, "legend-sample");
        c.text(
            &line.label,
            x1 + 0.4 * m.em,
            yc + CAP * m.legend_em / 2.0,
            m.legend_em,
            Anchor::Start,
            false,
            TEXT,
        )?;
    }
    Ok(())
}

/// Cell edges in transformed coordinates: midpoints between grid nodes, the
/// outer cells ending at the first and last node.
fn cell_edges(ax: &Ax, v: &[f64]) -> Vec<f64> {
    let t: Vec<f64> = v.iter().map(|&a| ax.t(a)).collect();
    let mut e = Vec::with_capacity(t.len() + 1);
    e.push(t[0]);
    for w in t.windows(2) {
        e.push((w[0] + w[1]) / 2.0);
    }
    e.push(t[t.len() - 1]);
    e
}

fn draw_map(c: &mut dyn Canvas, p: &Prep, s: &Surface, limit: f64, pr: &Rect, m: &Metrics) {
    let ex = cell_edges(&p.x, &s.x);
    let ey = cell_edges(&p.y, &s.y);
    let mut cells = Vec::with_capacity(s.x.len() * s.y.len());
    for (j, row) in s.z.iter().enumerate() {
        let ya = p.y.px_t(ey[j], pr.y1, pr.y0);
        let yb = p.y.px_t(ey[j + 1], pr.y1, pr.y0);
        for (i, &z) in row.iter().enumerate() {
            let xa = p.x.px_t(ex[i], pr.x0, pr.x1);
            let xb = p.x.px_t(ex[i + 1], pr.x0, pr.x1);
            let r = Rect::new(xa, ya, xb, yb);
            if !r.intersects(pr) {
                continue;
            }
            let r = Rect::new(
                r.x0.max(pr.x0),
                r.y0.max(pr.y0),
                r.x1.min(pr.x1),
                r.y1.min(pr.y1),
            );
            let color = if z.is_finite() {
                colormap::diverging(z / limit)
            } else {
                colormap::MISSING
            };
            cells.push((r, color));
        }
    }
    c.cells(&cells, "heatmap");
    if s.zero_contour {
        let xs: Vec<f64> = s.x.iter().map(|&v| p.x.px(v, pr.x0, pr.x1)).collect();
        let ys: Vec<f64> = s.y.iter().map(|&v| p.y.px(v, pr.y1, pr.y0)).collect();
        let mut runs = Vec::new();
        for line in contour::zero_contour(&xs, &ys, &s.z) {
            runs.extend(clip_polyline(&line, pr));
        }
        c.polylines(&runs, &contour_stroke(m), "contour");
    }
}

fn contour_stroke(m: &Metrics) -> Stroke {
    Stroke {
        color: Color::BLACK,
        width: 1.3 * m.line_w,
        dash: Vec::new(),
    }
}

fn draw_colorbar(
    c: &mut dyn Canvas,
    s: &Surface,
    limit: f64,
    bt: &Ticks,
    f: &Frame,
    m: &Metrics,
) -> Result<()> {
    let pr = f.plot;
    let bl = bar_layout(m);
    let bar = Rect::new(pr.x1 + bl.gap, pr.y0, pr.x1 + bl.gap + bl.width, pr.y1);
    let n = (bar.h().ceil() as usize).clamp(2, 256);
    let cells: Vec<(Rect, Color)> = (0..n)
        .map(|k| {
            let y0 = bar.y1 - bar.h() * k as f64 / n as f64;
            let y1 = bar.y1 - bar.h() * (k + 1) as f64 / n as f64;
            let t = -1.0 + 2.0 * (k as f64 + 0.5) / n as f64;
            (Rect::new(bar.x0, y1, bar.x1, y0), colormap::diverging(t))
        })
        .collect();
    c.cells(&cells, "colorbar");
    let yp = |v: f64| bar.y1 - (v + limit) / (2.0 * limit) * bar.h();
    if s.zero_contour {
        let y0 = yp(0.0);
        c.segments(
            &[((bar.x0, y0), (bar.x1, y0))],
            &contour_stroke(m),
            "colorbar-zero",
        );
    }
    let ink = Stroke {
        color: Color::BLACK,
        width: m.frame_w,
        dash: Vec::new(),
    };
    c.rect(bar, None, Some(&ink));
    let segs: Vec<(Pt, Pt)> = bt
        .major
        .iter()
        .map(|&v| ((bar.x1, yp(v)), (bar.x1 + m.tick_len, yp(v))))
        .collect();
    c.segments(&segs, &ink, "ticks");
    for (v, l) in bt.major.iter().zip(&bt.labels) {
        c.text(
            l,
            bar.x1 + m.tick_len + 0.3 * m.em,
            yp(*v) + CAP * m.tick_em / 2.0,
            m.tick_em,
            Anchor::Start,
            false,
            TEXT,
        )?;
    }
    let label = with_exponent(&s.colorbar_label, bt.exponent);
    if !label.is_empty() {
        let x = f.cell.x1 - m.pad - DESCENT * m.em;
        c.text(
            &label,
            x,
            (bar.y0 + bar.y1) / 2.0,
            m.em,
            Anchor::Middle,
            true,
            TEXT,
        )?;
    }
    if let Some((neg, pos)) = &s.end_labels {
        c.text(
            pos,
            bar.x0,
            bar.y0 - 0.35 * m.em,
            m.legend_em,
            Anchor::Start,
            false,
            TEXT,
        )?;
        c.text(
            neg,
            bar.x0,
            bar.y1 + 0.35 * m.em + CAP * m.legend_em,
            m.legend_em,
            Anchor::Start,
            false,
            TEXT,
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponent_goes_into_the_unit() {
        assert_eq!(with_exponent("rθ (m)", -3), "rθ (10⁻³ m)");
        assert_eq!(with_exponent("ratio", -6), "ratio (×10⁻⁶)");
        assert_eq!(with_exponent("", -3), "×10⁻³");
        assert_eq!(with_exponent("f (Hz)", 0), "f (Hz)");
    }
}
