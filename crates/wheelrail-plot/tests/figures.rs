//! End-to-end checks of SVG and PNG output.

use wheelrail_plot::{
    diverging, write_atomic, Axis, Color, Error, Figure, Legend, LineStyle, Panel, Series, Surface,
};

fn freq(n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| 20.0 * (2500.0f64 / 20.0).powf(k as f64 / (n - 1) as f64))
        .collect()
}

fn small_figure() -> Figure {
    let f = freq(60);
    let p: Vec<f64> = f.iter().map(|f| 1e3 + 3.0 * f).collect();
    let q: Vec<f64> = f.iter().map(|f| 4e3 / (1.0 + f / 500.0)).collect();
    let ph: Vec<f64> = f.iter().map(|f| -90.0 * (f / 2500.0)).collect();
    let amp = Panel::new(
        "(a) contact forces",
        Axis::log("frequency (Hz)"),
        Axis::log("|P′| (N)"),
    )
    .with_series(Series::new("P′", f.clone(), p))
    .with_series(Series::new("Q′x", f.clone(), q).with_style(LineStyle::Dashed));
    let phase = Panel::phase("", Axis::log("frequency (Hz)"), "phase (°)")
        .with_series(Series::new("P′ phase", f, ph).with_style(LineStyle::DashDot));
    Figure::new("test figure", (900, 700))
        .with_grid(2, 1)
        .with_plot(amp)
        .with_plot(phase)
}

/// Minimal well-formedness check: every element is closed in order.
fn assert_xmlish(svg: &str) {
    assert!(svg.starts_with("<?xml"), "no XML declaration");
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find('<') {
        let j = rest[i..].find('>').expect("unterminated tag") + i;
        let tag = &rest[i + 1..j];
        assert!(!tag.contains('<'), "'<' inside a tag: {tag}");
        if tag.starts_with('?') || tag.ends_with('/') {
            // declaration or self-closing
        } else if let Some(name) = tag.strip_prefix('/') {
            let open = stack.pop().unwrap_or_else(|| panic!("stray </{name}>"));
            assert_eq!(open, name, "mismatched tags");
        } else {
            let name = tag.split_whitespace().next().unwrap_or("").to_string();
            stack.push(name);
        }
        // text between tags must not contain raw '&' other than entities
        let text_end = rest[j..].find('<').map_or(rest.len(), |k| k + j);
        let text = &rest[j + 1..text_end];
        for (k, _) in text.match_indices('&') {
            let ent = &text[k..];
            assert!(
                ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;"]
                    .iter()
                    .any(|e| ent.starts_with(e)),
                "raw & in text"
            );
        }
        rest = &rest[j + 1..];
    }
    assert!(stack.is_empty(), "unclosed: {stack:?}");
}

fn count(hay: &str, needle: &str) -> usize {
    hay.matches(needle).count()
}

fn polylines<'a>(svg: &'a str, class: &str) -> Vec<&'a str> {
    let open = format!("<polyline class=\"{class}\"");
    svg.lines().filter(|l| l.starts_with(&open)).collect()
}

fn points(line: &str) -> Vec<(f64, f64)> {
    let s = line.split("points=\"").nth(1).unwrap();
    let s = &s[..s.find('"').unwrap()];
    s.split(' ')
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

#[test]
fn svg_has_labels_series_dashes_and_log_ticks() {
    let svg = small_figure().to_svg().unwrap();
    assert_xmlish(&svg);
    assert!(svg.contains("width=\"900\" height=\"700\""));
    for label in [
        "frequency (Hz)",
        "|P′| (N)",
        "phase (°)",
        "(a) contact forces",
        "test figure",
    ] {
        assert!(
            svg.contains(&format!(">{label}</text>")),
            "missing label {label}"
        );
    }
    for legend in ["P′", "Q′x", "P′ phase"] {
        assert!(
            svg.contains(&format!(">{legend}</text>")),
            "missing legend {legend}"
        );
    }
    // three series without gaps: three polylines; three legend samples
    let series = polylines(&svg, "series");
    assert_eq!(series.len(), 3);
    assert_eq!(count(&svg, "class=\"legend-sample\""), 3);
    // solid has no dash array, dashed and dash-dot do (dash-dot has 4 entries)
    assert!(!series[0].contains("stroke-dasharray"));
    assert!(series[1].contains("stroke-dasharray"));
    let dd = series[2].split("stroke-dasharray=\"").nth(1).unwrap();
    assert_eq!(dd[..dd.find('"').unwrap()].split(' ').count(), 4);
    // 20–2500 Hz log axis: 1-2-5 labels in engineering form
    for t in ["20", "50", "100", "200", "500", "1k", "2k"] {
        assert!(svg.contains(&format!(">{t}</text>")), "missing tick {t}");
    }
    assert!(!svg.contains(">1000</text>"));
    // phase ticks every 90°, typographic minus
    for t in ["−180", "−90", "0", "90", "180"] {
        assert!(
            svg.contains(&format!(">{t}</text>")),
            "missing phase tick {t}"
        );
    }
    // minor gridlines on the log axes
    assert!(svg.contains("class=\"grid-minor\""));
}

#[test]
fn output_is_deterministic() {
    let f = small_figure();
    assert_eq!(f.to_svg().unwrap(), f.to_svg().unwrap());
    assert_eq!(f.to_png_bytes().unwrap(), f.to_png_bytes().unwrap());
    let s = surface();
    let fig = Figure::new("", (500, 400)).with_plot(s);
    assert_eq!(fig.to_svg().unwrap(), fig.to_svg().unwrap());
    assert_eq!(fig.to_png_bytes().unwrap(), fig.to_png_bytes().unwrap());
}

#[test]
fn png_signature_and_dimensions() {
    let png = small_figure().to_png_bytes().unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&png[12..16], b"IHDR");
    let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!((w, h), (900, 700));
    assert_eq!((png[24], png[25]), (8, 2), "8-bit RGB");
    // not blank: a blank RGB image compresses to almost nothing
    assert!(png.len() > 10_000, "{} bytes", png.len());
}

#[test]
fn nan_breaks_a_line_and_empty_series_is_an_error() {
    let x: Vec<f64> = (1..=20).map(f64::from).collect();
    let mut y: Vec<f64> = x.iter().map(|v| v * v).collect();
    y[7] = f64::NAN;
    y[12] = f64::INFINITY;
    let p = Panel::new("", Axis::linear("x (m)"), Axis::linear("y (m)")).with_series(Series::new(
        "a",
        x.clone(),
        y,
    ));
    let svg = Figure::new("", (400, 300)).with_plot(p).to_svg().unwrap();
    assert_eq!(polylines(&svg, "series").len(), 3);

    // negative values on a log axis are skipped the same way
    let mut y = x.clone();
    y[9] = -1.0;
    let p = Panel::new("", Axis::linear("x"), Axis::log("y")).with_series(Series::new(
        "a",
        x.clone(),
        y,
    ));
    let svg = Figure::new("", (400, 300)).with_plot(p).to_svg().unwrap();
    assert_eq!(polylines(&svg, "series").len(), 2);

    let p = Panel::new("", Axis::linear("x"), Axis::linear("y"))
        .with_series(Series::new("ok", x.clone(), x.clone()))
        .with_series(Series::new("bad", x.clone(), vec![f64::NAN; x.len()]));
    let err = Figure::new("", (400, 300))
        .with_plot(p)
        .to_png_bytes()
        .unwrap_err();
    assert!(
        matches!(&err, Error::EmptySeries { plot: 0, label } if label == "bad"),
        "{err}"
    );

    let p = Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new(
        "short",
        x.clone(),
        vec![1.0],
    ));
    let err = Figure::new("", (400, 300))
        .with_plot(p)
        .to_svg()
        .unwrap_err();
    assert!(
        matches!(err, Error::LengthMismatch { x: 20, y: 1, .. }),
        "{err}"
    );
}

#[test]
fn phase_wraps_are_not_joined() {
    let x: Vec<f64> = (0..50).map(|k| 20.0 + 10.0 * f64::from(k)).collect();
    let y: Vec<f64> = x
        .iter()
        .map(|f| ((f * 3.0 + 180.0) % 360.0) - 180.0)
        .collect();
    let wraps = y.windows(2).filter(|w| (w[1] - w[0]).abs() > 180.0).count();
    assert!(wraps >= 2);
    let p = Panel::phase("", Axis::log("f (Hz)"), "phase (°)").with_series(Series::new("", x, y));
    let svg = Figure::new("", (400, 300)).with_plot(p).to_svg().unwrap();
    assert_eq!(polylines(&svg, "series").len(), wraps + 1);
    // unlabeled series: no legend
    assert_eq!(count(&svg, "legend-sample"), 0);
}

#[test]
fn explicit_range_clips_to_the_plot_area() {
    let x: Vec<f64> = (0..100).map(f64::from).collect();
    let y: Vec<f64> = x.iter().map(|v| (v / 5.0).sin() * 10.0).collect();
    let p = Panel::new(
        "",
        Axis::linear("x"),
        Axis::linear("y").with_range(-5.0, 5.0),
    )
    .with_series(Series::new("s", x, y))
    .with_legend(Legend::Hidden);
    let svg = Figure::new("", (600, 400)).with_plot(p).to_svg().unwrap();
    // the frame is the first unfilled rect with a stroke
    let frame = svg
        .lines()
        .find(|l| l.starts_with("<rect") && l.contains("fill=\"none\""))
        .unwrap();
    let attr = |name: &str| -> f64 {
        let s = frame.split(&format!(" {name}=\"")).nth(1).unwrap();
        s[..s.find('"').unwrap()].parse().unwrap()
    };
    let (x0, y0, w, h) = (attr("x"), attr("y"), attr("width"), attr("height"));
    let runs = polylines(&svg, "series");
    assert!(runs.len() > 2, "clipping should split the curve");
    for line in runs {
        for (x, y) in points(line) {
            assert!(x >= x0 - 0.01 && x <= x0 + w + 0.01 && y >= y0 - 0.01 && y <= y0 + h + 0.01);
        }
    }
    assert_eq!(count(&svg, "legend-sample"), 0);
}

#[test]
fn small_linear_values_put_the_exponent_in_the_unit() {
    let x: Vec<f64> = (0..10).map(f64::from).collect();
    let y: Vec<f64> = x.iter().map(|v| v * 4e-4).collect();
    let p = Panel::new("", Axis::linear("frequency (Hz)"), Axis::linear("rθ (m)"))
        .with_series(Series::new("", x, y));
    let svg = Figure::new("", (500, 400)).with_plot(p).to_svg().unwrap();
    assert!(svg.contains(">rθ (10⁻³ m)</text>"), "{svg}");
}

#[test]
fn markup_subscripts_become_tspans() {
    let x = vec![1.0, 2.0];
    let p = Panel::new("", Axis::linear("ξ_{x0}"), Axis::linear("Q′_x (N)"))
        .with_series(Series::new("w_2 vertical", x.clone(), x));
    let svg = Figure::new("", (500, 400)).with_plot(p).to_svg().unwrap();
    assert_xmlish(&svg);
    assert!(svg.contains("Q′<tspan"), "{svg}");
    assert!(svg.contains(">x0</tspan>"));
    assert!(svg.contains("> vertical</tspan>"));
    assert!(svg.contains("xml:space=\"preserve\""));
}

fn surface() -> Surface {
    let f: Vec<f64> = (0..30).map(|k| 100.0 * 1.1f64.powi(k)).collect();
    let k: Vec<f64> = (0..11).map(|j| 20.0 + 8.0 * f64::from(j)).collect();
    // negative at low K, high f; exactly zero at one node
    let z: Vec<Vec<f64>> = k
        .iter()
        .map(|&k| {
            f.iter()
                .map(|&f| (k - 40.0) / 40.0 + 0.3 * (f / 1000.0).ln())
                .collect()
        })
        .collect();
    Surface::new(
        "(a)",
        Axis::log("frequency (Hz)"),
        Axis::linear("K"),
        f,
        k,
        z,
        "Re W′ (W)",
    )
    .with_end_labels("growth", "decay")
}

#[test]
fn surface_svg_has_cells_contour_and_colour_bar() {
    let s = surface();
    let (nx, ny) = (s.x.len(), s.y.len());
    let svg = Figure::new("", (700, 500)).with_plot(s).to_svg().unwrap();
    assert_xmlish(&svg);
    let heat = svg.split("<g class=\"heatmap\"").nth(1).unwrap();
    let heat = &heat[..heat.find("</g>").unwrap()];
    assert_eq!(count(heat, "<rect"), nx * ny);
    let rgb: Vec<(u16, u16, u16)> = heat
        .split("fill=\"#")
        .skip(1)
        .map(|f| {
            let c = |k: usize| u8::from_str_radix(&f[k..k + 2], 16).unwrap();
            (u16::from(c(0)), u16::from(c(2)), u16::from(c(4)))
        })
        .collect();
    assert!(rgb.iter().any(|c| c.2 > c.0 + 40), "blue (negative) cells");
    assert!(rgb.iter().any(|c| c.0 > c.2 + 40), "red (positive) cells");
    assert_eq!(polylines(&svg, "contour").len(), 1);
    assert!(svg.contains("class=\"colorbar\""));
    assert!(svg.contains("class=\"colorbar-zero\""));
    for t in ["Re W′ (W)", "growth", "decay", "K", "1k", "0.0", "−1.5"] {
        assert!(svg.contains(&format!(">{t}</text>")), "missing {t}");
    }
    let png = Figure::new("", (700, 500))
        .with_plot(surface())
        .to_png_bytes()
        .unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn surface_zero_is_white_and_limits_are_symmetric() {
    // z = x − 2 on a 5 × 2 grid: columns −2 … 2; with limit 2 the ends saturate
    let x = vec![1.0, 2.0, 3.0, 4.0, 5.0];
    let y = vec![0.0, 1.0];
    let row: Vec<f64> = x.iter().map(|v| v - 3.0).collect();
    let s = Surface::new(
        "",
        Axis::linear("x"),
        Axis::linear("y"),
        x,
        y,
        vec![row.clone(), row],
        "z",
    );
    let svg = Figure::new("", (500, 400)).with_plot(s).to_svg().unwrap();
    let heat = svg.split("<g class=\"heatmap\"").nth(1).unwrap();
    let fills: Vec<&str> = heat[..heat.find("</g>").unwrap()]
        .lines()
        .filter_map(|l| l.split("fill=\"").nth(1).map(|f| &f[..7]))
        .collect();
    assert_eq!(fills.len(), 10);
    assert_eq!(fills[2], Color::WHITE.hex());
    assert_eq!(fills[0], diverging(-1.0).hex());
    assert_eq!(fills[4], diverging(1.0).hex());
    assert_eq!(fills[1], diverging(-0.5).hex());
    assert_eq!(fills[3], diverging(0.5).hex());
}

#[test]
fn surface_errors() {
    let fig = |s: Surface| Figure::new("", (400, 300)).with_plot(s).to_svg();
    let base = surface();
    let mut s = base.clone();
    s.z.pop();
    assert!(matches!(fig(s), Err(Error::InvalidSurface { .. })));
    let mut s = base.clone();
    s.x.swap(0, 1);
    assert!(matches!(fig(s), Err(Error::InvalidSurface { .. })));
    let mut s = base.clone();
    s.z.iter_mut().flatten().for_each(|v| *v = f64::NAN);
    assert!(matches!(fig(s), Err(Error::InvalidSurface { .. })));
    // NaN cells are allowed and shown grey
    let mut s = base;
    s.z[3][4] = f64::NAN;
    assert!(fig(s)
        .unwrap()
        .contains(&wheelrail_plot::colormap::MISSING.hex()));
}

#[test]
fn figure_errors() {
    let p = || {
        Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new(
            "",
            vec![0.0, 1.0],
            vec![0.0, 1.0],
        ))
    };
    let f = Figure::new("", (400, 300))
        .with_grid(1, 1)
        .with_plot(p())
        .with_plot(p());
    assert!(matches!(f.to_svg(), Err(Error::InvalidFigure(_))));
    assert!(matches!(
        Figure::new("", (400, 300)).to_svg(),
        Err(Error::InvalidFigure(_))
    ));
    assert!(matches!(
        Figure::new("", (4, 300)).with_plot(p()).to_png_bytes(),
        Err(Error::InvalidFigure(_))
    ));
    let bad = Panel::new("", Axis::log("x").with_range(0.0, 10.0), Axis::linear("y"))
        .with_series(Series::new("", vec![1.0, 2.0], vec![1.0, 2.0]));
    assert!(matches!(
        Figure::new("", (400, 300)).with_plot(bad).to_svg(),
        Err(Error::InvalidAxis { .. })
    ));
}

#[test]
fn files_are_written_atomically() {
    let dir = std::env::temp_dir().join(format!("wheelrail-plot-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = small_figure();
    let png = dir.join("fig.png");
    let svg = dir.join("fig.svg");
    f.write_png(&png).unwrap();
    f.write_svg(&svg).unwrap();
    assert_eq!(std::fs::read(&png).unwrap(), f.to_png_bytes().unwrap());
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), f.to_svg().unwrap());
    // overwrite, and no temporary files left behind
    write_atomic(&png, b"x").unwrap();
    assert_eq!(std::fs::read(&png).unwrap(), b"x");
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    // a missing directory is an error, not a panic
    let err = write_atomic(&dir.join("no/such/dir/f.png"), b"x").unwrap_err();
    assert!(matches!(err, Error::Io { .. }));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `(x, y, w, h)` of the first `<rect>` line containing `marker`.
fn rect_with(svg: &str, marker: &str) -> (f64, f64, f64, f64) {
    let line = svg
        .lines()
        .find(|l| l.starts_with("<rect") && l.contains(marker))
        .unwrap_or_else(|| panic!("no rect with {marker}"));
    let attr = |name: &str| -> f64 {
        let s = line.split(&format!(" {name}=\"")).nth(1).unwrap();
        s[..s.find('"').unwrap()].parse().unwrap()
    };
    (attr("x"), attr("y"), attr("width"), attr("height"))
}

#[test]
fn legend_avoids_the_data_or_goes_outside() {
    let x: Vec<f64> = (0..50).map(f64::from).collect();
    // data hugging the top edge: the legend must go to the bottom
    let top: Vec<f64> = x.iter().map(|v| 10.0 + 0.01 * v).collect();
    let low: Vec<f64> = x.iter().map(|_| 0.0).collect();
    let p = Panel::new("", Axis::linear("x"), Axis::linear("y"))
        .with_series(Series::new("top", x.clone(), top.clone()))
        .with_series(Series::new("", x.clone(), low.clone()).with_style(LineStyle::Dotted));
    let svg = Figure::new("", (600, 400))
        .with_plot(p.clone())
        .to_svg()
        .unwrap();
    let (fx, fy, fw, fh) = rect_with(&svg, "fill=\"none\" stroke=\"#000000\"");
    let (lx, ly, lw, lh) = rect_with(&svg, "fill-opacity");
    assert!(
        ly > fy + fh / 4.0 && ly + lh < fy + fh,
        "legend not in the lower part"
    );
    assert!(lx > fx && lx + lw < fx + fw);
    // only the labelled series is in the legend
    assert_eq!(count(&svg, "legend-sample"), 1);

    let svg = Figure::new("", (600, 400))
        .with_plot(p.with_legend(Legend::Outside))
        .to_svg()
        .unwrap();
    let (fx, _, fw, _) = rect_with(&svg, "fill=\"none\" stroke=\"#000000\"");
    let (lx, _, lw, _) = rect_with(&svg, "fill-opacity");
    assert!(lx > fx + fw, "outside legend must be right of the plot");
    assert!(lx + lw <= 600.0, "outside legend clipped");
}

#[test]
fn isolated_points_are_drawn_as_dots() {
    let x = vec![1.0, 2.0, 3.0, 4.0, 5.0];
    let y = vec![1.0, f64::NAN, 3.0, f64::NAN, 5.0];
    let p = Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new("", x, y));
    let svg = Figure::new("", (400, 300)).with_plot(p).to_svg().unwrap();
    let dots = polylines(&svg, "series");
    assert_eq!(dots.len(), 3);
    for d in dots {
        let p = points(d);
        assert_eq!(p.len(), 2);
        assert_eq!(p[0], p[1]);
        assert!(d.contains("stroke-linecap=\"round\""));
    }
}

#[test]
fn tiny_and_odd_figures_do_not_panic() {
    for size in [(16, 16), (40, 300), (300, 40), (120, 90)] {
        let f = small_figure();
        let f = Figure { size, ..f };
        let png = f.to_png_bytes().unwrap();
        assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), size.0);
        f.to_svg().unwrap();
        let s = Figure::new("t", size).with_plot(surface());
        s.to_png_bytes().unwrap();
    }
    // an empty panel, a constant series, a single point, huge and tiny values
    let p = Panel::new("", Axis::log("x"), Axis::linear("y"));
    Figure::new("", (300, 200))
        .with_plot(p)
        .to_png_bytes()
        .unwrap();
    let p = Panel::new("", Axis::linear("x"), Axis::log("y"))
        .with_series(Series::new("c", vec![1.0, 1.0], vec![3.0, 3.0]))
        .with_series(Series::new("big", vec![1.0, 1.0], vec![1e300, 1e-300]));
    Figure::new("", (300, 200))
        .with_plot(p)
        .to_png_bytes()
        .unwrap();
    let f = Figure::new("", (300, 200)).with_font_size(60.0).with_plot(
        Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new(
            "p",
            vec![0.0],
            vec![0.0],
        )),
    );
    f.to_png_bytes().unwrap();
    f.to_svg().unwrap();
}

#[test]
fn extreme_linear_range_is_an_error_not_a_hang() {
    let p = Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new(
        "s",
        vec![0.0, 1.0],
        vec![-1e308, 1e308],
    ));
    let err = Figure::new("", (300, 200))
        .with_plot(p)
        .to_svg()
        .unwrap_err();
    assert!(matches!(err, Error::InvalidAxis { .. }), "{err}");
    // large but drawable
    let p = Panel::new("", Axis::linear("x"), Axis::linear("y")).with_series(Series::new(
        "s",
        vec![0.0, 1.0],
        vec![-1e306, 1e306],
    ));
    Figure::new("", (300, 200))
        .with_plot(p)
        .to_png_bytes()
        .unwrap();
}

/// Random hostile data (NaN, ±∞, zeros, negatives, huge and tiny values,
/// empty and mismatched series) never panics: every case is `Ok` or `Err`.
#[test]
fn random_hostile_data_never_panics() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        state >> 11
    };
    let specials = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        1e-300,
        1e300,
        -1e300,
        f64::MIN_POSITIVE,
        f64::MAX,
    ];
    let value = |next: &mut dyn FnMut() -> u64| -> f64 {
        match next() % 10 {
            0 => specials[(next() % specials.len() as u64) as usize],
            1..=3 => (next() % 1000) as f64 - 500.0,
            _ => 10f64.powf((next() % 2000) as f64 / 100.0 - 10.0),
        }
    };
    let (mut ok, mut err) = (0, 0);
    for case in 0..150 {
        let n = (next() % 40) as usize;
        let mut s = Vec::new();
        for k in 0..(next() % 3 + 1) {
            let x: Vec<f64> = (0..n).map(|_| value(&mut next)).collect();
            let mut y: Vec<f64> = (0..n).map(|_| value(&mut next)).collect();
            if next() % 10 == 0 {
                y.pop();
            }
            s.push(Series::new(format!("s_{k}"), x, y).with_style(match k {
                0 => LineStyle::Dashed,
                1 => LineStyle::Dotted,
                _ => LineStyle::DashDot,
            }));
        }
        let xa = if next() % 2 == 0 {
            Axis::log("f (Hz)")
        } else {
            Axis::linear("f (Hz)")
        };
        let ya = if next() % 2 == 0 {
            Axis::log("y")
        } else {
            Axis::linear("y")
        };
        let mut p = Panel::new("t", xa, ya);
        p.series = s;
        if next() % 4 == 0 {
            p.break_jumps = Some(value(&mut next));
        }
        let fig = Figure::new(
            "",
            (160 + (next() % 200) as u32, 120 + (next() % 200) as u32),
        )
        .with_plot(p);
        let r = if case % 3 == 0 {
            fig.to_png_bytes().map(|_| ())
        } else {
            fig.to_svg().map(|_| ())
        };
        match r {
            Ok(()) => ok += 1,
            Err(_) => err += 1,
        }
        // surfaces with random grids and values
        let nx = (next() % 6) as usize;
        let ny = (next() % 6) as usize;
        let x: Vec<f64> = (0..nx).map(|i| i as f64 + 1.0).collect();
        let y: Vec<f64> = (0..ny).map(|j| j as f64 * 10.0).collect();
        let z: Vec<Vec<f64>> = (0..ny)
            .map(|_| (0..nx).map(|_| value(&mut next)).collect())
            .collect();
        let sf = Surface::new("", Axis::log("f"), Axis::linear("K"), x, y, z, "z");
        let _ = Figure::new("", (200, 150)).with_plot(sf).to_png_bytes();
    }
    assert!(
        ok > 10 && err > 10,
        "ok {ok}, err {err}: the generator should hit both"
    );
}
