//! Two drawing backends behind one small trait: an SVG writer (true
//! `stroke-dasharray`, `<text>` elements, coordinates to 0.01 px) and an
//! anti-aliased RGB raster encoded as PNG. The layout code draws once and
//! does not know which backend it talks to.

use std::fmt::Write as _;

use crate::font::{self, Script};
use crate::geom::{dash, Pt, Rect};
use crate::{Color, Error, Result};

/// Horizontal text alignment relative to the anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

/// How a line is stroked. Caps and joins are always round.
#[derive(Clone, Debug)]
pub(crate) struct Stroke {
    pub color: Color,
    pub width: f64,
    /// Alternating on/off lengths in px (empty: solid).
    pub dash: Vec<f64>,
}

/// What the layout code draws on.
pub(crate) trait Canvas {
    /// Each run as its own polyline (data series, contours); `class` tags it
    /// in SVG.
    fn polylines(&mut self, runs: &[Vec<Pt>], stroke: &Stroke, class: &str);
    /// Many straight segments with one style (grid, ticks) as one path.
    fn segments(&mut self, segs: &[(Pt, Pt)], stroke: &Stroke, class: &str);
    /// A filled rectangle, optionally outlined.
    fn rect(&mut self, r: Rect, fill: Option<(Color, f64)>, outline: Option<&Stroke>);
    /// Abutting filled cells (heat map, colour bar) with no seams between.
    fn cells(&mut self, cells: &[(Rect, Color)], class: &str);
    /// Text with its baseline through (`x`, `y`); `rotated` turns it 90°
    /// anticlockwise (reading upwards), the anchor then runs along y.
    #[allow(clippy::too_many_arguments)]
    fn text(
        &mut self,
        s: &str,
        x: f64,
        y: f64,
        em: f64,
        anchor: Anchor,
        rotated: bool,
        color: Color,
    ) -> Result<()>;
}

// ---------------------------------------------------------------- SVG

/// Number to at most 2 decimals, no trailing zeros, no `-0`.
pub(crate) fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\t' | '\n' | '\r' => o.push(' '),
            c if (c as u32) < 0x20 => {}
            c => o.push(c),
        }
    }
    o
}

/// Builds an SVG document as a string.
pub(crate) struct Svg {
    out: String,
}

impl Svg {
    pub fn new(width: u32, height: u32, title: &str) -> Self {
        let mut out = String::with_capacity(64 * 1024);
        let _ = write!(
            out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" xml:space=\"preserve\" \
             width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" \
             font-family=\"'DejaVu Sans', Verdana, 'Bitstream Vera Sans', sans-serif\">\n"
        );
        if !title.is_empty() {
            let _ = writeln!(out, "<title>{}</title>", escape(title));
        }
        let _ = writeln!(
            out,
            "<rect x=\"0\" y=\"0\" width=\"{width}\" height=\"{height}\" fill=\"#ffffff\"/>"
        );
        Svg { out }
    }

    pub fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }

    fn stroke_attrs(&mut self, s: &Stroke, round: bool) {
        let _ = write!(
            self.out,
            " fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"",
            s.color.hex(),
            num(s.width)
        );
        if round {
            self.out
                .push_str(" stroke-linecap=\"round\" stroke-linejoin=\"round\"");
        }
        if !s.dash.is_empty() {
            // zero-length dashes (dots) need a tiny length in some renderers
            let d: Vec<String> = s.dash.iter().map(|&v| num(v.max(0.01))).collect();
            let _ = write!(self.out, " stroke-dasharray=\"{}\"", d.join(" "));
        }
    }
}

impl Canvas for Svg {
    fn polylines(&mut self, runs: &[Vec<Pt>], stroke: &Stroke, class: &str) {
        for run in runs.iter().filter(|r| r.len() >= 2) {
            let _ = write!(self.out, "<polyline class=\"{class}\" points=\"");
            for (k, p) in run.iter().enumerate() {
                if k > 0 {
                    self.out.push(' ');
                }
                let _ = write!(self.out, "{},{}", num(p.0), num(p.1));
            }
            self.out.push('"');
            self.stroke_attrs(stroke, true);
            self.out.push_str("/>\n");
        }
    }

    fn segments(&mut self, segs: &[(Pt, Pt)], stroke: &Stroke, class: &str) {
        if segs.is_empty() {
            return;
        }
        let _ = write!(self.out, "<path class=\"{class}\" d=\"");
        for (k, (a, b)) in segs.iter().enumerate() {
            if k > 0 {
                self.out.push(' ');
            }
            let _ = write!(
                self.out,
                "M{} {}L{} {}",
                num(a.0),
                num(a.1),
                num(b.0),
                num(b.1)
            );
        }
        self.out.push('"');
        // grid and ticks: butt ends so they meet the frame exactly
        self.stroke_attrs(stroke, false);
        self.out.push_str("/>\n");
    }

    fn rect(&mut self, r: Rect, fill: Option<(Color, f64)>, outline: Option<&Stroke>) {
        let _ = write!(
            self.out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"",
            num(r.x0),
            num(r.y0),
            num(r.w()),
            num(r.h())
        );
        match fill {
            Some((c, a)) => {
                let _ = write!(self.out, " fill=\"{}\"", c.hex());
                if a < 1.0 {
                    let _ = write!(self.out, " fill-opacity=\"{}\"", num(a));
                }
            }
            None => self.out.push_str(" fill=\"none\""),
        }
        if let Some(s) = outline {
            let _ = write!(
                self.out,
                " stroke=\"{}\" stroke-width=\"{}\"",
                s.color.hex(),
                num(s.width)
            );
        }
        self.out.push_str("/>\n");
    }

    fn cells(&mut self, cells: &[(Rect, Color)], class: &str) {
        let _ = writeln!(
            self.out,
            "<g class=\"{class}\" shape-rendering=\"crispEdges\">"
        );
        // cells overlap their right and lower neighbours by 0.3 px so that
        // renderers anti-aliasing every edge (PDF viewers) show no seams
        let (x_end, y_end) = cells.iter().fold((f64::MIN, f64::MIN), |(x, y), (r, _)| {
            (x.max(r.x1), y.max(r.y1))
        });
        for (r, c) in cells {
            let w = r.w() + if r.x1 < x_end - 0.01 { 0.3 } else { 0.0 };
            let h = r.h() + if r.y1 < y_end - 0.01 { 0.3 } else { 0.0 };
            let _ = writeln!(
                self.out,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                num(r.x0),
                num(r.y0),
                num(w),
                num(h),
                c.hex()
            );
        }
        self.out.push_str("</g>\n");
    }

    fn text(
        &mut self,
        s: &str,
        x: f64,
        y: f64,
        em: f64,
        anchor: Anchor,
        rotated: bool,
        color: Color,
    ) -> Result<()> {
        let a = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        if rotated {
            let _ = write!(
                self.out,
                "<text transform=\"translate({},{}) rotate(-90)\" x=\"0\" y=\"0\"",
                num(x),
                num(y)
            );
        } else {
            let _ = write!(self.out, "<text x=\"{}\" y=\"{}\"", num(x), num(y));
        }
        let _ = write!(self.out, " font-size=\"{}\" text-anchor=\"{a}\"", num(em));
        if color != Color::BLACK {
            let _ = write!(self.out, " fill=\"{}\"", color.hex());
        }
        self.out.push('>');
        let mut shift = 0.0;
        for (script, t) in font::runs(s) {
            let target = script.shift() * em;
            let dy = target - shift;
            shift = target;
            if script == Script::Normal && dy == 0.0 {
                self.out.push_str(&escape(&t));
                continue;
            }
            self.out.push_str("<tspan");
            if script != Script::Normal {
                let _ = write!(self.out, " font-size=\"{}\"", num(em * script.scale()));
            }
            if dy != 0.0 {
                let _ = write!(self.out, " dy=\"{}\"", num(dy));
            }
            let _ = write!(self.out, ">{}</tspan>", escape(&t));
        }
        self.out.push_str("</text>\n");
        Ok(())
    }
}

// ---------------------------------------------------------------- raster

/// An RGB8 image with anti-aliased strokes and text.
pub(crate) struct Raster {
    pub w: usize,
    pub h: usize,
    pub buf: Vec<u8>,
    mask: Vec<f32>,
}

impl Raster {
    pub fn new(w: u32, h: u32) -> Self {
        let (w, h) = (w as usize, h as usize);
        Raster {
            w,
            h,
            buf: vec![255; w * h * 3],
            mask: Vec::new(),
        }
    }

    #[inline]
    fn blend(&mut self, x: i64, y: i64, c: Color, a: f32) {
        if x < 0 || y < 0 || x as usize >= self.w || y as usize >= self.h || a <= 0.0 {
            return;
        }
        let a = a.min(1.0);
        let k = (y as usize * self.w + x as usize) * 3;
        for (i, v) in [c.r, c.g, c.b].into_iter().enumerate() {
            let d = f32::from(self.buf[k + i]);
            self.buf[k + i] = (d + (f32::from(v) - d) * a + 0.5) as u8;
        }
    }

    /// Round-capped, round-joined stroke of several pieces with coverage
    /// accumulated as a maximum, so overlaps and joints do not darken.
    fn stroke_pieces(&mut self, pieces: &[Vec<Pt>], s: &Stroke) {
        let w = s.width.max(0.0);
        if w == 0.0 || pieces.is_empty() {
            return;
        }
        let r = w.max(1.0) / 2.0;
        let gain = (w / w.max(1.0)) as f32;
        // bounding box of everything, clamped to the image
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for p in pieces.iter().flatten() {
            x0 = x0.min(p.0);
            y0 = y0.min(p.1);
            x1 = x1.max(p.0);
            y1 = y1.max(p.1);
        }
        let bx0 = ((x0 - r - 1.0).floor().max(0.0)) as usize;
        let by0 = ((y0 - r - 1.0).floor().max(0.0)) as usize;
        let bx1 = ((x1 + r + 1.0).ceil().min(self.w as f64)) as usize;
        let by1 = ((y1 + r + 1.0).ceil().min(self.h as f64)) as usize;
        if bx1 <= bx0 || by1 <= by0 {
            return;
        }
        let (mw, mh) = (bx1 - bx0, by1 - by0);
        self.mask.clear();
        self.mask.resize(mw * mh, 0.0);
        let snap = |v: f64| {
            if (w.round().max(1.0) as i64) % 2 == 1 {
                v.floor() + 0.5
            } else {
                v.round()
            }
        };
        let seg = |a: Pt, b: Pt, mask: &mut [f32]| {
            // crisp axis-aligned lines: centre them on pixel centres / edges
            let (a, b) = if (a.0 - b.0).abs() < 1e-9 {
                ((snap(a.0), a.1), (snap(b.0), b.1))
            } else if (a.1 - b.1).abs() < 1e-9 {
                ((a.0, snap(a.1)), (b.0, snap(b.1)))
            } else {
                (a, b)
            };
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let l2 = dx * dx + dy * dy;
            let sx0 = ((a.0.min(b.0) - r - 1.0).floor().max(bx0 as f64)) as usize;
            let sy0 = ((a.1.min(b.1) - r - 1.0).floor().max(by0 as f64)) as usize;
            let sx1 = ((a.0.max(b.0) + r + 1.0).ceil().min(bx1 as f64)) as usize;
            let sy1 = ((a.1.max(b.1) + r + 1.0).ceil().min(by1 as f64)) as usize;
            for py in sy0..sy1 {
                let cy = py as f64 + 0.5;
                let row = (py - by0) * mw;
                for px in sx0..sx1 {
                    let cx = px as f64 + 0.5;
                    let t = if l2 > 0.0 {
                        (((cx - a.0) * dx + (cy - a.1) * dy) / l2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    let (qx, qy) = (a.0 + t * dx - cx, a.1 + t * dy - cy);
                    let d = (qx * qx + qy * qy).sqrt();
                    let cov = ((r + 0.5 - d).clamp(0.0, 1.0)) as f32;
                    let m = &mut mask[row + px - bx0];
                    if cov > *m {
                        *m = cov;
                    }
                }
            }
        };
        let mut mask = std::mem::take(&mut self.mask);
        for piece in pieces {
            match piece.len() {
                0 => {}
                1 => seg(piece[0], piece[0], &mut mask),
                _ => {
                    for pair in piece.windows(2) {
                        // split long segments so each box stays small
                        let (a, b) = (pair[0], pair[1]);
                        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
                        let n = (len / 24.0).ceil().max(1.0) as usize;
                        for k in 0..n {
                            let t0 = k as f64 / n as f64;
                            let t1 = (k + 1) as f64 / n as f64;
                            let p = (a.0 + t0 * (b.0 - a.0), a.1 + t0 * (b.1 - a.1));
                            let q = (a.0 + t1 * (b.0 - a.0), a.1 + t1 * (b.1 - a.1));
                            seg(p, q, &mut mask);
                        }
                    }
                }
            }
        }
        for my in 0..mh {
            for mx in 0..mw {
                let a = mask[my * mw + mx] * gain;
                if a > 0.0 {
                    self.blend((bx0 + mx) as i64, (by0 + my) as i64, s.color, a);
                }
            }
        }
        self.mask = mask;
    }

    fn fill_snapped(&mut self, r: Rect, c: Color, a: f32) {
        let x0 = (r.x0.round().max(0.0) as usize).min(self.w);
        let x1 = (r.x1.round().max(0.0) as usize).min(self.w);
        let y0 = (r.y0.round().max(0.0) as usize).min(self.h);
        let y1 = (r.y1.round().max(0.0) as usize).min(self.h);
        for y in y0..y1 {
            for x in x0..x1 {
                if a >= 1.0 {
                    let k = (y * self.w + x) * 3;
                    self.buf[k] = c.r;
                    self.buf[k + 1] = c.g;
                    self.buf[k + 2] = c.b;
                } else {
                    self.blend(x as i64, y as i64, c, a);
                }
            }
        }
    }

    /// PNG bytes (RGB8, no metadata, so identical input gives identical bytes).
    pub fn encode_png(&self) -> Result<Vec<u8>> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, self.w as u32, self.h as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            enc.set_compression(png::Compression::Fast);
            let mut wr = enc.write_header().map_err(|e| Error::Png(e.to_string()))?;
            wr.write_image_data(&self.buf)
                .map_err(|e| Error::Png(e.to_string()))?;
            wr.finish().map_err(|e| Error::Png(e.to_string()))?;
        }
        Ok(out)
    }
}

impl Canvas for Raster {
    fn polylines(&mut self, runs: &[Vec<Pt>], stroke: &Stroke, _class: &str) {
        for run in runs {
            if stroke.dash.is_empty() {
                self.stroke_pieces(std::slice::from_ref(run), stroke);
            } else {
                let pieces = dash(run, &stroke.dash);
                self.stroke_pieces(&pieces, stroke);
            }
        }
    }

    fn segments(&mut self, segs: &[(Pt, Pt)], stroke: &Stroke, _class: &str) {
        let pieces: Vec<Vec<Pt>> = segs.iter().map(|&(a, b)| vec![a, b]).collect();
        // butt ends: the round caps of thin axis-aligned lines are invisible
        // after snapping, so the same stroker serves
        self.stroke_pieces(&pieces, stroke);
    }

    fn rect(&mut self, r: Rect, fill: Option<(Color, f64)>, outline: Option<&Stroke>) {
        if let Some((c, a)) = fill {
            self.fill_snapped(r, c, a as f32);
        }
        if let Some(s) = outline {
            let ring = vec![
                (r.x0, r.y0),
                (r.x1, r.y0),
                (r.x1, r.y1),
                (r.x0, r.y1),
                (r.x0, r.y0),
            ];
            self.stroke_pieces(&[ring], s);
        }
    }

    fn cells(&mut self, cells: &[(Rect, Color)], _class: &str) {
        for (r, c) in cells {
            self.fill_snapped(*r, *c, 1.0);
        }
    }

    fn text(
        &mut self,
        s: &str,
        x: f64,
        y: f64,
        em: f64,
        anchor: Anchor,
        rotated: bool,
        color: Color,
    ) -> Result<()> {
        let w = font::text_width(s, em)?;
        let shift = match anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => w / 2.0,
            Anchor::End => w,
        };
        let mut px = Vec::new();
        let mut pen = -shift;
        for (script, t) in font::runs(s) {
            let size = em * script.scale();
            let base = script.shift() * em;
            if rotated {
                font::rasterize(&t, size, pen, base, |u, v, c| px.push((u, v, c)))?;
            } else {
                font::rasterize(&t, size, x + pen, y + base, |u, v, c| px.push((u, v, c)))?;
            }
            pen += font::plain_width(&t, size)?;
        }
        if rotated {
            // text frame (u along the baseline, v down) → screen, turned 90° anticlockwise
            let (ox, oy) = (x.round() as i64, y.round() as i64);
            for (u, v, c) in px {
                self.blend(ox + v, oy - u - 1, color, c);
            }
        } else {
            for (u, v, c) in px {
                self.blend(u, v, color, c);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_stable() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(12.345678), "12.35");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(-3.5), "-3.5");
    }

    #[test]
    fn escaping() {
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }

    #[test]
    fn raster_line_is_antialiased_and_crisp_when_axis_aligned() {
        let mut r = Raster::new(20, 20);
        let s = Stroke {
            color: Color::BLACK,
            width: 1.0,
            dash: vec![],
        };
        r.segments(&[((2.0, 10.0), (18.0, 10.0))], &s, "t");
        // one full-dark row, neighbours untouched
        let px = |x: usize, y: usize| r.buf[(y * 20 + x) * 3];
        assert_eq!(px(10, 10), 0);
        assert_eq!(px(10, 9), 255);
        assert_eq!(px(10, 11), 255);
        let mut r = Raster::new(20, 20);
        r.polylines(&[vec![(2.0, 2.0), (18.0, 15.0)]], &s, "t");
        let grey = r.buf.iter().filter(|&&v| v > 0 && v < 255).count();
        assert!(grey > 10, "edges should be anti-aliased");
    }
}
