//! Colours: the line palette and the diverging map used for heat maps.

use crate::Color;

/// Okabe–Ito colours (colour-blind safe), reordered for lines on white;
/// series without an explicit colour take them in turn. Yellow is left out
/// (too light on white).
pub const PALETTE: [Color; 7] = [
    Color::rgb(0x00, 0x72, 0xB2), // blue
    Color::rgb(0xD5, 0x5E, 0x00), // vermillion
    Color::rgb(0x00, 0x9E, 0x73), // bluish green
    Color::rgb(0xCC, 0x79, 0xA7), // reddish purple
    Color::rgb(0xE6, 0x9F, 0x00), // orange
    Color::rgb(0x56, 0xB4, 0xE9), // sky blue
    Color::rgb(0x00, 0x00, 0x00), // black
];

/// Colour of cells whose value is not finite (neither hue of the map, and
/// not white, which would read as zero).
pub const MISSING: Color = Color::rgb(0x9a, 0x9a, 0x9a);

/// ColorBrewer RdBu (11 classes, colour-blind safe), reversed so that blue is
/// negative, with the neutral centre made pure white.
const STOPS: [Color; 11] = [
    Color::rgb(0x05, 0x30, 0x61),
    Color::rgb(0x21, 0x66, 0xac),
    Color::rgb(0x43, 0x93, 0xc3),
    Color::rgb(0x92, 0xc5, 0xde),
    Color::rgb(0xd1, 0xe5, 0xf0),
    Color::rgb(0xff, 0xff, 0xff),
    Color::rgb(0xfd, 0xdb, 0xc7),
    Color::rgb(0xf4, 0xa5, 0x82),
    Color::rgb(0xd6, 0x60, 0x4d),
    Color::rgb(0xb2, 0x18, 0x2b),
    Color::rgb(0x67, 0x00, 0x1f),
];

/// Diverging blue–white–red map on `t ∈ [−1, 1]` (clamped): `−1` dark blue,
/// `0` white, `+1` dark red, piecewise linear between the RdBu stops. NaN maps
/// to [`MISSING`].
///
/// For a heat map of `z` with symmetric limit `L`, use `diverging(z / L)`: the
/// zero level is white whatever the data, negative values are blue and
/// positive values red.
pub fn diverging(t: f64) -> Color {
    if t.is_nan() {
        return MISSING;
    }
    let t = t.clamp(-1.0, 1.0);
    let s = (t + 1.0) * 5.0; // 0 ..= 10
    let k = (s.floor() as usize).min(9);
    let f = s - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * f).round() as u8;
    Color::rgb(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// WCAG relative luminance, 0 (black) … 1 (white).
    fn luminance(c: Color) -> f64 {
        let lin = |u: u8| {
            let v = f64::from(u) / 255.0;
            if v <= 0.04045 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b)
    }

    #[test]
    fn zero_is_white_and_hues_split_by_sign() {
        assert_eq!(diverging(0.0), Color::rgb(255, 255, 255));
        assert_eq!(diverging(-0.0), Color::rgb(255, 255, 255));
        for k in 1..=20 {
            let t = f64::from(k) / 20.0;
            let neg = diverging(-t);
            let pos = diverging(t);
            assert!(neg.b > neg.r, "t = −{t}: {neg:?} not blue");
            assert!(pos.r > pos.b, "t = {t}: {pos:?} not red");
            assert_ne!(neg, Color::rgb(255, 255, 255));
            // symmetric: equal distance from zero gives (nearly) equal lightness
            let (ln, lp) = (luminance(neg), luminance(pos));
            assert!((ln - lp).abs() < 0.09, "t = {t}: {ln} vs {lp}");
        }
    }

    #[test]
    fn monotone_darkening_away_from_zero_and_clamped() {
        let mut prev = (1.0, 1.0);
        for k in 1..=50 {
            let t = f64::from(k) / 50.0;
            let l = (luminance(diverging(-t)), luminance(diverging(t)));
            assert!(l.0 <= prev.0 + 1e-12 && l.1 <= prev.1 + 1e-12, "t = {t}");
            prev = l;
        }
        assert_eq!(diverging(-7.0), diverging(-1.0));
        assert_eq!(diverging(3.0), diverging(1.0));
        assert_eq!(diverging(f64::NAN), MISSING);
    }
}
