//! Roughness input files of the `[roughness]` deck table (`docs/model/time_domain.md` §5.1):
//! a measured profile (`x_m,displacement_m,rotation_rad`) and a third-octave spectrum
//! (`wavelength_m,level_db_re_1um`). Every error names the file, the 1-based line and column
//! of the offending cell and the rule broken.

use std::f64::consts::PI;
use std::path::Path;

use crate::error::{Error, Result};
use crate::roughness::{Profile, Roughness};

/// Header of a profile file (time_domain.md §5.1 rule 1).
pub const PROFILE_HEADER: [&str; 3] = ["x_m", "displacement_m", "rotation_rad"];
/// Header of a spectrum file (time_domain.md §5.1).
pub const SPECTRUM_HEADER: [&str; 2] = ["wavelength_m", "level_db_re_1um"];
/// Fewest samples of a profile (rule 4).
pub const MIN_PROFILE_SAMPLES: usize = 4;
/// Samples per shortest admitted wavelength 2πa (rule 6: sinc²(1/8) = 0.95).
pub const SAMPLES_PER_MIN_WAVELENGTH: f64 = 8.0;
/// Largest relative distance of a nominal band centre from 10^{n/10} (time_domain.md §5.1).
pub const BAND_CENTRE_TOLERANCE: f64 = 0.03;

fn bad(path: &Path, line: usize, column: usize, rule: String) -> Error {
    Error::BadRoughnessFile {
        path: path.to_path_buf(),
        line,
        column,
        rule,
    }
}

/// One data row of a CSV: (1-based line, 1-based column of each cell, values).
type Row = (usize, Vec<usize>, Vec<f64>);

/// Data rows of a CSV with the given header.
fn rows(path: &Path, text: &str, header: &[&str]) -> Result<Vec<Row>> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let want = header.join(",");
    let Some((hl, h)) = lines.next() else {
        return Err(bad(
            path,
            1,
            1,
            format!("empty file; expected the header `{want}`"),
        ));
    };
    let names: Vec<&str> = h.split(',').map(str::trim).collect();
    if names != header {
        return Err(bad(
            path,
            hl,
            1,
            format!("header is `{}`; expected `{want}`", h.trim()),
        ));
    }
    let mut out = Vec::new();
    for (ln, l) in lines {
        let mut cols = Vec::new();
        let mut vals = Vec::new();
        let mut col = 1;
        for cell in l.split(',') {
            let t = cell.trim();
            let lead = cell.len() - cell.trim_start().len();
            let c = col + cell[..lead].chars().count();
            let v: f64 = t.parse().map_err(|_| {
                bad(
                    path,
                    ln,
                    c,
                    format!(
                        "`{t}` is not a number (column `{}`)",
                        header.get(vals.len()).unwrap_or(&"?")
                    ),
                )
            })?;
            if !v.is_finite() {
                return Err(bad(
                    path,
                    ln,
                    c,
                    format!(
                        "`{t}` is not finite (column `{}`); NaN and inf are not allowed",
                        header.get(vals.len()).unwrap_or(&"?")
                    ),
                ));
            }
            cols.push(c);
            vals.push(v);
            col += cell.chars().count() + 1;
        }
        if vals.len() != header.len() {
            return Err(bad(
                path,
                ln,
                1,
                format!(
                    "{} values; expected {} (`{want}`)",
                    vals.len(),
                    header.len()
                ),
            ));
        }
        out.push((ln, cols, vals));
    }
    Ok(out)
}

/// Read and check a profile file (time_domain.md §5.1 rules 1–6). `run_m` = (x_start,
/// x_end) the profile must cover (m); `a_m` the contact half-length (m) for rule 6.
pub fn read_profile(path: &Path, text: &str, run_m: (f64, f64), a_m: f64) -> Result<Profile> {
    let rows = rows(path, text, &PROFILE_HEADER)?;
    let last_line = rows.last().map_or(1, |r| r.0);
    if rows.len() < MIN_PROFILE_SAMPLES {
        return Err(bad(
            path,
            last_line,
            1,
            format!(
                "{} samples; at least {MIN_PROFILE_SAMPLES} are needed",
                rows.len()
            ),
        ));
    }
    let dx_max = 2.0 * PI * a_m / SAMPLES_PER_MIN_WAVELENGTH;
    for w in rows.windows(2) {
        let (x0, x1) = (w[0].2[0], w[1].2[0]);
        if x1 <= x0 {
            return Err(bad(
                path,
                w[1].0,
                w[1].1[0],
                format!(
                    "x_m = {x1} after {x0} (line {}): x must be strictly increasing",
                    w[0].0
                ),
            ));
        }
        if x1 - x0 > dx_max * (1.0 + 1e-12) {
            return Err(bad(
                path,
                w[1].0,
                w[1].1[0],
                format!(
                    "spacing {:e} m from line {} is coarser than the contact allows: at most 2πa/{SAMPLES_PER_MIN_WAVELENGTH} = {dx_max:e} m (a = {a_m:e} m, time_domain.md 5.1)",
                    x1 - x0,
                    w[0].0
                ),
            ));
        }
    }
    let (first, last) = (&rows[0], &rows[rows.len() - 1]);
    if first.2[0] > run_m.0 {
        return Err(bad(
            path,
            first.0,
            first.1[0],
            format!(
                "the profile starts at x_m = {} but the run starts at {} m: the x range must cover the run",
                first.2[0], run_m.0
            ),
        ));
    }
    if last.2[0] < run_m.1 {
        return Err(bad(
            path,
            last.0,
            last.1[0],
            format!(
                "the profile ends at x_m = {} but the run reaches {} m: the x range is shorter than the run",
                last.2[0], run_m.1
            ),
        ));
    }
    let (mut x, mut d, mut p) = (Vec::new(), Vec::new(), Vec::new());
    for r in &rows {
        x.push(r.2[0]);
        d.push(r.2[1]);
        p.push(r.2[2]);
    }
    Profile::new(x, d, p, false)
}

/// Read and check a spectrum file: (third-octave band index n, level dB re 1 µm) with the
/// centre 10^{n/10} m (time_domain.md §5.1).
pub fn read_spectrum(path: &Path, text: &str) -> Result<Vec<(i32, f64)>> {
    let rows = rows(path, text, &SPECTRUM_HEADER)?;
    if rows.is_empty() {
        return Err(bad(path, 1, 1, "no bands; at least one is needed".into()));
    }
    let mut out: Vec<(i32, f64)> = Vec::new();
    for (ln, cols, v) in &rows {
        let lam = v[0];
        if lam <= 0.0 {
            return Err(bad(
                path,
                *ln,
                cols[0],
                format!("wavelength_m = {lam} must be > 0"),
            ));
        }
        let n = (10.0 * lam.log10()).round();
        let centre = 10f64.powf(n / 10.0);
        if (lam / centre - 1.0).abs() > BAND_CENTRE_TOLERANCE {
            return Err(bad(
                path,
                *ln,
                cols[0],
                format!(
                    "wavelength_m = {lam} is not a third-octave band centre: the nearest is 10^({n}/10) = {centre:.6} m (within {} %)",
                    100.0 * BAND_CENTRE_TOLERANCE
                ),
            ));
        }
        let n = n as i32;
        if let Some(&(prev, _)) = out.last() {
            if n <= prev {
                return Err(bad(
                    path,
                    *ln,
                    cols[0],
                    format!("band {lam} m after {} m: band centres must be strictly increasing and distinct", 10f64.powf(prev as f64 / 10.0)),
                ));
            }
        }
        out.push((n, v[1]));
    }
    Ok(out)
}

/// Read a file for [`read_profile`] / [`read_spectrum`], naming it on failure.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| bad(path, 0, 0, format!("cannot read the file: {e}")))
}

/// The spectrum roughness of a file (time_domain.md §5.1): bands of [`read_spectrum`],
/// `per_band` sinusoids each, phases from `seed`, ψ = `ratio` Δ.
pub fn spectrum_roughness(
    path: &Path,
    text: &str,
    per_band: usize,
    seed: u64,
    ratio_rad_per_m: f64,
) -> Result<Roughness> {
    let bands = read_spectrum(path, text)?;
    Roughness::from_spectrum(&bands, per_band, seed, ratio_rad_per_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> &'static Path {
        Path::new("r.csv")
    }

    fn err(r: Result<Profile>) -> (usize, usize, String) {
        match r {
            Err(Error::BadRoughnessFile {
                line, column, rule, ..
            }) => (line, column, rule),
            other => panic!("expected a file error, got {other:?}"),
        }
    }

    fn profile(n: usize, dx: f64) -> String {
        let mut s = String::from("x_m,displacement_m,rotation_rad\n");
        for i in 0..n {
            s.push_str(&format!(
                "{},{:e},0\n",
                i as f64 * dx,
                1e-6 * (i as f64).sin()
            ));
        }
        s
    }

    #[test]
    fn each_rule_names_its_line_and_column() {
        let a = 2.9e-3;
        // a good one
        let ok = read_profile(p(), &profile(101, 1e-3), (0.0, 0.1), a).unwrap();
        assert_eq!(ok.samples().0.len(), 101);
        // header
        let (l, c, r) = err(read_profile(p(), "x,d,r\n0,0,0\n", (0.0, 0.0), a));
        assert_eq!((l, c), (1, 1));
        assert!(r.contains("header"), "{r}");
        // NaN on line 4, third column "0,0,NaN" -> col of NaN
        let t = "x_m,displacement_m,rotation_rad\n0,0,0\n0.001,0,0\n0.002, 0, NaN\n0.003,0,0\n";
        let (l, c, r) = err(read_profile(p(), t, (0.0, 0.003), a));
        assert_eq!((l, c), (4, 11), "{r}");
        assert!(r.contains("not finite"), "{r}");
        // non-monotonic x on line 4
        let t = "x_m,displacement_m,rotation_rad\n0,0,0\n0.001,0,0\n0.001,0,0\n0.003,0,0\n";
        let (l, c, r) = err(read_profile(p(), t, (0.0, 0.003), a));
        assert_eq!((l, c), (4, 1));
        assert!(r.contains("strictly increasing"), "{r}");
        // too few
        let (l, _, r) = err(read_profile(p(), &profile(3, 1e-3), (0.0, 0.002), a));
        assert_eq!(l, 4);
        assert!(r.contains("at least 4"), "{r}");
        // shorter than the run: last line is 102
        let (l, _, r) = err(read_profile(p(), &profile(101, 1e-3), (0.0, 0.2), a));
        assert_eq!(l, 102);
        assert!(r.contains("shorter than the run"), "{r}");
        // too coarse: 2πa/8 = 2.28 mm < 3 mm, fails at the first spacing (line 3)
        let (l, _, r) = err(read_profile(p(), &profile(50, 3e-3), (0.0, 0.1), a));
        assert_eq!(l, 3);
        assert!(r.contains("coarser than the contact allows"), "{r}");
        // a bad number
        let t = "x_m,displacement_m,rotation_rad\n0,abc,0\n";
        let (l, c, _) = err(read_profile(p(), t, (0.0, 0.0), a));
        assert_eq!((l, c), (2, 3));
    }

    #[test]
    fn spectrum_files_take_nominal_centres() {
        let t = "wavelength_m,level_db_re_1um\n0.0315,-5\n0.04,-3\n0.05,0\n0.063,1\n0.08,2\n0.1,3\n0.125,4\n";
        let b = read_spectrum(p(), t).unwrap();
        assert_eq!(
            b.iter().map(|x| x.0).collect::<Vec<_>>(),
            vec![-15, -14, -13, -12, -11, -10, -9]
        );
        let e = read_spectrum(p(), "wavelength_m,level_db_re_1um\n0.045,0\n").unwrap_err();
        assert!(
            matches!(
                e,
                Error::BadRoughnessFile {
                    line: 2,
                    column: 1,
                    ..
                }
            ),
            "{e}"
        );
        let e = read_spectrum(p(), "wavelength_m,level_db_re_1um\n0.05,0\n0.05,1\n").unwrap_err();
        assert!(matches!(e, Error::BadRoughnessFile { line: 3, .. }), "{e}");
    }

    /// The generated profile's third-octave spectrum (FFT of a long window, power summed in
    /// the band) returns the input levels within 0.1 dB (time_domain.md §5.1).
    #[test]
    fn spectrum_returns_its_levels() {
        use num_complex::Complex;
        let levels = [(-15, -5.0), (-13, 0.0), (-12, 3.0), (-10, -2.0)];
        let r = Roughness::from_spectrum(&levels, 4, 11, 0.0).unwrap();
        let (dx, n) = (1e-3, 1 << 17); // 131 m window
        let mut buf: Vec<Complex<f64>> = (0..n)
            .map(|i| Complex::new(r.at(i as f64 * dx).displacement_m, 0.0))
            .collect();
        // Hann window, power normalised by its mean square (3/8)
        for (i, z) in buf.iter_mut().enumerate() {
            let w = 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos();
            *z *= w;
        }
        crate::fft::forward(&mut buf);
        let len = n as f64 * dx;
        for &(b, level) in &levels {
            let lc = 10f64.powf(b as f64 / 10.0);
            let (klo, khi) = (
                1.0 / (lc * 10f64.powf(0.05)),
                1.0 / (lc * 10f64.powf(-0.05)),
            );
            let mut ms = 0.0;
            for (j, z) in buf.iter().enumerate().take(n / 2).skip(1) {
                let k = j as f64 / len;
                if k >= klo && k < khi {
                    ms += 2.0 * z.norm_sqr() / (n as f64).powi(2) / 0.375;
                }
            }
            let got = 10.0 * (ms / 1e-12).log10();
            assert!(
                (got - level).abs() < 0.1,
                "band {lc} m: {got} dB vs {level} dB"
            );
        }
    }
}
