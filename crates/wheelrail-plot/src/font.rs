//! The embedded font (DejaVu Sans) and text measurement.
//!
//! The TTF is compiled into the crate, so no system font, fontconfig or
//! freetype is ever needed: PNG rendering works on a clean CI machine. SVG
//! output names the font (`DejaVu Sans`, with sans-serif fallbacks) and leaves
//! the glyphs to the viewer, so text stays editable and searchable.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};

use crate::{Error, Result};

static TTF: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// Cap height of DejaVu Sans as a fraction of the em size (1493 / 2048).
pub(crate) const CAP: f64 = 0.729;
/// Descender depth of DejaVu Sans as a fraction of the em size (483 / 2048).
pub(crate) const DESCENT: f64 = 0.236;

fn font() -> Result<&'static FontRef<'static>> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(TTF).ok())
        .as_ref()
        .ok_or(Error::Font)
}

/// ab_glyph scales by ascent − descent, SVG by the em: convert em px to that.
fn px_scale(f: &FontRef<'static>, em: f64) -> PxScale {
    let upem = f.units_per_em().unwrap_or(2048.0);
    PxScale::from((em as f32) * f.height_unscaled() / upem)
}

/// Vertical placement of a piece of text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Script {
    Normal,
    Sub,
    Sup,
}

impl Script {
    /// Size relative to the surrounding text.
    pub fn scale(self) -> f64 {
        match self {
            Script::Normal => 1.0,
            _ => 0.7,
        }
    }
    /// Baseline shift in em of the surrounding text, positive downwards.
    pub fn shift(self) -> f64 {
        match self {
            Script::Normal => 0.0,
            Script::Sub => 0.22,
            Script::Sup => -0.38,
        }
    }
}

/// Splits label markup into runs: `_x0` / `_{x 0}` subscript, `^2` / `^{-1}`
/// superscript (without braces the script is the run of ASCII letters and
/// digits that follows: `H_33`, `ξ_x0`), `\_` `\^` `\\` literal. A `_` or `^`
/// followed by anything else is literal; an unclosed brace runs to the end.
pub(crate) fn runs(s: &str) -> Vec<(Script, String)> {
    let mut out: Vec<(Script, String)> = Vec::new();
    let push = |script: Script, c: char, out: &mut Vec<(Script, String)>| match out.last_mut() {
        Some((sc, t)) if *sc == script => t.push(c),
        _ => out.push((script, c.to_string())),
    };
    let mut it = s.chars().peekable();
    while let Some(c) = it.next() {
        match c {
            '\\' => {
                if let Some(n) = it.next() {
                    push(Script::Normal, n, &mut out);
                }
            }
            '_' | '^' => {
                let script = if c == '_' { Script::Sub } else { Script::Sup };
                match it.peek().copied() {
                    Some('{') => {
                        it.next();
                        for n in it.by_ref() {
                            if n == '}' {
                                break;
                            }
                            push(script, n, &mut out);
                        }
                    }
                    Some(n) if n.is_ascii_alphanumeric() => {
                        while let Some(&n) = it.peek() {
                            if !n.is_ascii_alphanumeric() {
                                break;
                            }
                            push(script, n, &mut out);
                            it.next();
                        }
                    }
                    _ => push(Script::Normal, c, &mut out),
                }
            }
            c => push(Script::Normal, c, &mut out),
        }
    }
    out
}

/// Width in px of label markup `text` (see [`runs`]) at an em size of `em`.
pub(crate) fn text_width(text: &str, em: f64) -> Result<f64> {
    runs(text)
        .iter()
        .try_fold(0.0, |w, (sc, t)| Ok(w + plain_width(t, em * sc.scale())?))
}

/// Width in px of plain `text` set in DejaVu Sans at an em size of `em` px.
pub(crate) fn plain_width(text: &str, em: f64) -> Result<f64> {
    let f = font()?;
    let sf = f.as_scaled(px_scale(f, em));
    let mut w = 0.0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = sf.glyph_id(c);
        if let Some(p) = prev {
            w += sf.kern(p, id);
        }
        w += sf.h_advance(id);
        prev = Some(id);
    }
    Ok(f64::from(w))
}

/// Rasterise `text` with its baseline starting at (`x`, `y`) (px, y down),
/// calling `put(px, py, coverage)` for every touched pixel.
pub(crate) fn rasterize(
    text: &str,
    em: f64,
    x: f64,
    y: f64,
    mut put: impl FnMut(i64, i64, f32),
) -> Result<()> {
    let f = font()?;
    let scale = px_scale(f, em);
    let sf = f.as_scaled(scale);
    let mut pen = x as f32;
    let mut prev = None;
    for c in text.chars() {
        let id = sf.glyph_id(c);
        if let Some(p) = prev {
            pen += sf.kern(p, id);
        }
        let glyph = id.with_scale_and_position(scale, ab_glyph::point(pen, y as f32));
        if let Some(outlined) = f.outline_glyph(glyph) {
            let b = outlined.px_bounds();
            let (bx, by) = (b.min.x as i64, b.min.y as i64);
            outlined.draw(|gx, gy, cov| put(bx + i64::from(gx), by + i64::from(gy), cov));
        }
        pen += sf.h_advance(id);
        prev = Some(id);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_runs() {
        use Script::*;
        let r = |s: &str| runs(s);
        assert_eq!(
            r("Q′_x (N)"),
            vec![
                (Normal, "Q′".into()),
                (Sub, "x".into()),
                (Normal, " (N)".into())
            ]
        );
        assert_eq!(
            r("ξ_{x 0}"),
            vec![(Normal, "ξ".into()), (Sub, "x 0".into())]
        );
        assert_eq!(
            r("H_33/H_22"),
            vec![
                (Normal, "H".into()),
                (Sub, "33".into()),
                (Normal, "/H".into()),
                (Sub, "22".into())
            ]
        );
        assert_eq!(
            r("m^2 s^{-1}"),
            vec![
                (Normal, "m".into()),
                (Sup, "2".into()),
                (Normal, " s".into()),
                (Sup, "-1".into())
            ]
        );
        assert_eq!(r("a\\_b_ c_"), vec![(Normal, "a_b_ c_".into())]);
        assert!(text_width("Q_x", 20.0).unwrap() < plain_width("Qx", 20.0).unwrap());
    }

    #[test]
    fn embedded_font_parses_and_measures() {
        let w1 = text_width("1k", 20.0).unwrap();
        let w2 = text_width("1k", 40.0).unwrap();
        assert!(w1 > 10.0 && w1 < 40.0, "{w1}");
        assert!((w2 - 2.0 * w1).abs() < 1e-3);
        // the glyphs the tick formatter uses exist (not the .notdef box)
        let f = font().unwrap();
        for c in [
            '−', '×', '⁻', '⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹', '′', 'θ', 'ϕ', 'ψ',
        ] {
            assert_ne!(f.glyph_id(c).0, 0, "missing glyph {c}");
        }
    }

    #[test]
    fn cap_height_matches_font() {
        let f = font().unwrap();
        let sf = f.as_scaled(px_scale(f, 100.0));
        let g = sf.scaled_glyph('H');
        let h = f64::from(f.outline_glyph(g).unwrap().px_bounds().height());
        assert!((h - 100.0 * CAP).abs() < 1.5, "{h}");
    }
}
