//! Publication-quality figures for wheelrail, from plain data.
//!
//! A [`Figure`] is a grid of plots: line [`Panel`]s (frequency-response
//! amplitude and phase curves on linear or log axes) and [`Surface`] heat
//! maps (a field over frequency × conformity with a diverging colour map, its
//! zero contour and a colour bar). It renders to SVG (for papers: true
//! `stroke-dasharray`, editable `<text>`) with [`Figure::to_svg`] and to PNG
//! (for a quick look) with [`Figure::to_png_bytes`]; [`Figure::write_svg`]
//! and [`Figure::write_png`] write files atomically. Output is deterministic:
//! the same data gives byte-identical files.
//!
//! The crate knows nothing of the physics: series are `Vec<f64>` pairs.
//! Non-finite points (and non-positive ones on a log axis) are skipped and
//! break the line; only a series with nothing left to draw is an error.
//!
//! Text is set in DejaVu Sans, embedded in the crate (see
//! `fonts/LICENSE-DejaVu.txt`), so PNG rendering needs no system font.
//!
//! # Labels
//!
//! Titles, axis labels and legend entries accept a little markup for the
//! paper's symbols: `_` starts a subscript and `^` a superscript, taking
//! either the following run of ASCII letters and digits (`Q′_x`, `H_33`,
//! `ξ_x0`, `m^2`) or a braced group (`s^{-1}`, `W_{A+B}`); `\_`, `\^` and
//! `\\` are literal (`"\\_"` in a Rust string). Other Unicode passes
//! through (`ϕ`, `θ/K`, `°`).
//! Tick labels follow [`ticks`]: typographic minus `−`, `1k`/`2k`, `10⁻⁹`.
//!
//! # Layout
//!
//! Plot areas are aligned across each grid row and column (stacked amplitude
//! and phase panels share their edges). The base font size scales with the
//! grid cell unless set with [`Figure::with_font_size`]; line widths follow
//! it. Log axes get 1-2-5 ticks (20, 50, 100, 200, 500, 1k, 2k Hz) or decades
//! when space is short; minor ticks and gridlines mark 2…9.
//!
//! ```
//! use wheelrail_plot::{Axis, Figure, LineStyle, Panel, Series};
//!
//! # fn main() -> Result<(), wheelrail_plot::Error> {
//! let f: Vec<f64> = (0..200).map(|k| 20.0 * 1.025f64.powi(k)).collect();
//! let p: Vec<f64> = f.iter().map(|f| 1e3 + 2.0 * f).collect();
//! let q: Vec<f64> = f.iter().map(|f| 5e2 + 0.1 * f).collect();
//! let ph: Vec<f64> = f.iter().map(|f| -(f / 10.0) % 360.0 + 180.0).collect();
//! let amplitude = Panel::new("(a) contact forces", Axis::log("frequency (Hz)"), Axis::log("amplitude (N)"))
//!     .with_series(Series::new("P′", f.clone(), p))
//!     .with_series(Series::new("Q′_x", f.clone(), q).with_style(LineStyle::Dashed));
//! let phase = Panel::phase("", Axis::log("frequency (Hz)"), "phase (°)")
//!     .with_series(Series::new("P′", f.clone(), ph));
//! let fig = Figure::new("Fig. 1", (1200, 900)).with_grid(2, 1).with_plot(amplitude).with_plot(phase);
//! let svg = fig.to_svg()?;
//! assert!(svg.contains("stroke-dasharray") && svg.contains(">1k</text>"));
//! let png = fig.to_png_bytes()?;
//! assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod canvas;
pub mod colormap;
mod contour;
mod font;
mod geom;
mod render;
pub mod ticks;

use std::io::Write as _;
use std::path::{Path, PathBuf};

pub use colormap::{diverging, PALETTE};

/// Errors from building or writing a figure.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A series' `x` and `y` differ in length.
    #[error("plot {plot}, series {label:?}: x has {x} values but y has {y}")]
    LengthMismatch {
        /// Index of the plot in the figure.
        plot: usize,
        /// The series label.
        label: String,
        /// Length of `x`.
        x: usize,
        /// Length of `y`.
        y: usize,
    },
    /// A series has no point left to draw (all non-finite, or ≤ 0 on a log
    /// axis, or outside an explicit range does not count: that is clipping).
    #[error(
        "plot {plot}, series {label:?}: no finite point to draw (log axes also need values > 0)"
    )]
    EmptySeries {
        /// Index of the plot in the figure.
        plot: usize,
        /// The series label.
        label: String,
    },
    /// An explicit axis range or tick list is unusable.
    #[error("plot {plot}: {what}")]
    InvalidAxis {
        /// Index of the plot in the figure.
        plot: usize,
        /// What is wrong.
        what: String,
    },
    /// A surface's grid or values are malformed.
    #[error("plot {plot}: {what}")]
    InvalidSurface {
        /// Index of the plot in the figure.
        plot: usize,
        /// What is wrong.
        what: String,
    },
    /// The figure has no plots, more plots than grid cells, or an unusable
    /// size.
    #[error("figure: {0}")]
    InvalidFigure(String),
    /// The embedded font could not be parsed (a build problem, not a data
    /// problem).
    #[error("the embedded font could not be loaded")]
    Font,
    /// PNG encoding failed.
    #[error("PNG encoding failed: {0}")]
    Png(String),
    /// Writing a file failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file being written.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// An sRGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Color {
    /// Red, 0–255.
    pub r: u8,
    /// Green, 0–255.
    pub g: u8,
    /// Blue, 0–255.
    pub b: u8,
}

impl Color {
    /// Black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    /// White.
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    /// A colour from its components.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Color { r, g, b }
    }

    /// `#rrggbb`.
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

/// Line dash style, as named in the paper's captions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LineStyle {
    /// Continuous line.
    #[default]
    Solid,
    /// Dashes (6 line widths on, 3 off).
    Dashed,
    /// Dash, dot, dash, …
    DashDot,
    /// Round dots 2.5 line widths apart.
    Dotted,
}

impl LineStyle {
    /// Dash pattern (on, off, …) in units of the line width, for round caps
    /// (each "on" piece grows by one width): empty for solid.
    pub fn dash_pattern(self) -> &'static [f64] {
        match self {
            LineStyle::Solid => &[],
            LineStyle::Dashed => &[5.0, 4.0],
            LineStyle::DashDot => &[5.0, 3.5, 0.0, 3.5],
            LineStyle::Dotted => &[0.0, 2.5],
        }
    }
}

/// One curve: `y` against `x`.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text (see [Labels](crate#labels)); an empty label keeps the
    /// series out of the legend.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates, same length as `x`.
    pub y: Vec<f64>,
    /// Dash style.
    pub style: LineStyle,
    /// Colour; `None` takes the next colour of [`PALETTE`] by position in
    /// the panel.
    pub color: Option<Color>,
}

impl Series {
    /// A solid series in the default colour.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            style: LineStyle::Solid,
            color: None,
        }
    }

    /// Sets the dash style.
    pub fn with_style(mut self, style: LineStyle) -> Self {
        self.style = style;
        self
    }

    /// Sets an explicit colour.
    pub fn with_color(mut self, color: Color) -> Self {
        self.color = Some(color);
        self
    }
}

/// One axis of a plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Label with units, e.g. `"frequency (Hz)"`, `"|P′| (N)"` (markup: see
    /// [Labels](crate#labels)). If tick
    /// labels need a common factor 10ⁿ it is put into the parentheses:
    /// `"rθ (10⁻³ m)"`.
    pub label: String,
    /// Logarithmic scale (values ≤ 0 are not drawn).
    pub log: bool,
    /// Explicit `(min, max)`; `None` fits the data (x: exactly, y: with 5 %
    /// margins).
    pub range: Option<(f64, f64)>,
    /// Explicit major ticks; `None` chooses readable ones (1-2-5 steps; on
    /// log axes 20, 50, 100, 200, 500, 1k … or decades).
    pub ticks: Option<Vec<f64>>,
}

impl Axis {
    /// A linear axis.
    pub fn linear(label: impl Into<String>) -> Self {
        Axis {
            label: label.into(),
            log: false,
            range: None,
            ticks: None,
        }
    }

    /// A logarithmic axis.
    pub fn log(label: impl Into<String>) -> Self {
        Axis {
            log: true,
            ..Axis::linear(label)
        }
    }

    /// Sets an explicit range.
    pub fn with_range(mut self, min: f64, max: f64) -> Self {
        self.range = Some((min, max));
        self
    }

    /// Sets explicit major ticks.
    pub fn with_ticks(mut self, ticks: Vec<f64>) -> Self {
        self.ticks = Some(ticks);
        self
    }
}

/// Where a panel's legend goes (inside the plot area).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Legend {
    /// Inside the plot area where it covers the fewest data points: the four
    /// corners, then the middles of the four sides (ties go to the earlier
    /// of top right, top left, bottom right, bottom left, top, bottom,
    /// right, left).
    #[default]
    Auto,
    /// Top left corner.
    TopLeft,
    /// Top right corner.
    TopRight,
    /// Bottom left corner.
    BottomLeft,
    /// Bottom right corner.
    BottomRight,
    /// Outside, to the right of the plot area (the plot narrows to make
    /// room).
    Outside,
    /// No legend.
    Hidden,
}

/// A line plot: one or more series on shared axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Title above the plot, left-aligned, e.g. `"(a) contact forces"`;
    /// may be empty.
    pub title: String,
    /// Horizontal axis.
    pub x_axis: Axis,
    /// Vertical axis.
    pub y_axis: Axis,
    /// The curves, drawn in order.
    pub series: Vec<Series>,
    /// Legend placement.
    pub legend: Legend,
    /// Break a line between consecutive points whose `y` differs by more
    /// than this (phase wrap-around at ±180° would otherwise draw a vertical
    /// stroke across the panel).
    pub break_jumps: Option<f64>,
}

impl Panel {
    /// An empty panel.
    pub fn new(title: impl Into<String>, x_axis: Axis, y_axis: Axis) -> Self {
        Panel {
            title: title.into(),
            x_axis,
            y_axis,
            series: Vec::new(),
            legend: Legend::Auto,
            break_jumps: None,
        }
    }

    /// A phase panel: linear y from −180° to 180° with ticks every 90°, and
    /// lines broken at wrap-around jumps (> 180°).
    pub fn phase(title: impl Into<String>, x_axis: Axis, y_label: impl Into<String>) -> Self {
        let y = Axis::linear(y_label)
            .with_range(-180.0, 180.0)
            .with_ticks(vec![-180.0, -90.0, 0.0, 90.0, 180.0]);
        Panel {
            break_jumps: Some(180.0),
            ..Panel::new(title, x_axis, y)
        }
    }

    /// Adds a series.
    pub fn with_series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Sets the legend placement.
    pub fn with_legend(mut self, legend: Legend) -> Self {
        self.legend = legend;
        self
    }
}

/// A heat map of `z` over a grid, e.g. Re W′ over frequency × conformity K
/// (Fig. 7): diverging colour map with white at zero and symmetric limits
/// (negative blue, positive red), the zero contour drawn on top, and a
/// colour bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Title above the plot; may be empty.
    pub title: String,
    /// Horizontal axis (label, log scale; its range and ticks apply).
    pub x_axis: Axis,
    /// Vertical axis.
    pub y_axis: Axis,
    /// Grid abscissae, strictly increasing, at least 2.
    pub x: Vec<f64>,
    /// Grid ordinates, strictly increasing, at least 2.
    pub y: Vec<f64>,
    /// Values, `z[j][i]` at (`x[i]`, `y[j]`); non-finite values are shown
    /// grey ([`colormap::MISSING`]).
    pub z: Vec<Vec<f64>>,
    /// Colour-bar label with units.
    pub colorbar_label: String,
    /// Symmetric colour limit `L`: the map spans −L…L and saturates beyond;
    /// `None` uses the largest |z|.
    pub limit: Option<f64>,
    /// Draw the `z = 0` contour (default true).
    pub zero_contour: bool,
    /// Optional words at the negative and positive ends of the colour bar,
    /// e.g. `("growth", "decay")`.
    pub end_labels: Option<(String, String)>,
}

impl Surface {
    /// A surface with the zero contour on and automatic limits.
    pub fn new(
        title: impl Into<String>,
        x_axis: Axis,
        y_axis: Axis,
        x: Vec<f64>,
        y: Vec<f64>,
        z: Vec<Vec<f64>>,
        colorbar_label: impl Into<String>,
    ) -> Self {
        Surface {
            title: title.into(),
            x_axis,
            y_axis,
            x,
            y,
            z,
            colorbar_label: colorbar_label.into(),
            limit: None,
            zero_contour: true,
            end_labels: None,
        }
    }

    /// Sets the symmetric colour limit.
    pub fn with_limit(mut self, limit: f64) -> Self {
        self.limit = Some(limit);
        self
    }

    /// Sets words for the negative and positive ends of the colour bar.
    pub fn with_end_labels(
        mut self,
        negative: impl Into<String>,
        positive: impl Into<String>,
    ) -> Self {
        self.end_labels = Some((negative.into(), positive.into()));
        self
    }
}

/// One cell of a figure's grid.
#[derive(Clone, Debug, PartialEq)]
pub enum Plot {
    /// Line plot.
    Lines(Panel),
    /// Heat map.
    Map(Surface),
}

impl From<Panel> for Plot {
    fn from(p: Panel) -> Self {
        Plot::Lines(p)
    }
}

impl From<Surface> for Plot {
    fn from(s: Surface) -> Self {
        Plot::Map(s)
    }
}

/// A figure: plots laid out row by row on a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Title centred at the top; may be empty.
    pub title: String,
    /// The plots, filling the grid row by row.
    pub plots: Vec<Plot>,
    /// `(rows, cols)`; `None` stacks the plots in one column.
    pub grid: Option<(usize, usize)>,
    /// Size in px (SVG user units), each 16…16384.
    pub size: (u32, u32),
    /// Base font size in px; `None` scales it with the grid cell size.
    pub font_size: Option<f64>,
}

impl Figure {
    /// An empty figure of `size` px.
    pub fn new(title: impl Into<String>, size: (u32, u32)) -> Self {
        Figure {
            title: title.into(),
            plots: Vec::new(),
            grid: None,
            size,
            font_size: None,
        }
    }

    /// Sets the grid.
    pub fn with_grid(mut self, rows: usize, cols: usize) -> Self {
        self.grid = Some((rows, cols));
        self
    }

    /// Adds a plot (a [`Panel`] or a [`Surface`]).
    pub fn with_plot(mut self, plot: impl Into<Plot>) -> Self {
        self.plots.push(plot.into());
        self
    }

    /// Sets the base font size in px.
    pub fn with_font_size(mut self, px: f64) -> Self {
        self.font_size = Some(px);
        self
    }

    /// The figure as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        let (w, h) = render::check_size(self.size)?;
        let mut svg = canvas::Svg::new(w, h, &self.title);
        render::render(self, &mut svg)?;
        Ok(svg.finish())
    }

    /// The figure as PNG bytes (RGB, `size` px).
    pub fn to_png_bytes(&self) -> Result<Vec<u8>> {
        let (w, h) = render::check_size(self.size)?;
        let mut raster = canvas::Raster::new(w, h);
        render::render(self, &mut raster)?;
        raster.encode_png()
    }

    /// Writes [`Figure::to_svg`] to `path` atomically.
    pub fn write_svg(&self, path: impl AsRef<Path>) -> Result<()> {
        write_atomic(path.as_ref(), self.to_svg()?.as_bytes())
    }

    /// Writes [`Figure::to_png_bytes`] to `path` atomically.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<()> {
        write_atomic(path.as_ref(), &self.to_png_bytes()?)
    }
}

/// Writes `bytes` to `path` atomically: into a temporary file in the same
/// directory, flushed to disk, then renamed over `path`. On failure the
/// temporary file is removed and `path` is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let name = path.file_name().ok_or_else(|| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "no file name",
        ))
    })?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}-{n}", std::process::id()));
    let tmp = dir.join(tmp_name);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    Ok(())
}
