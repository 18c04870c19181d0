//! Writes demo figures (SVG and PNG) built from synthetic frequency responses
//! shaped like the paper's: a 4-panel amplitude/phase figure (cf. Figs 1–2)
//! and a Re W′ surface over frequency × conformity K (cf. Fig. 7).
//!
//! ```text
//! cargo run -p wheelrail-plot --release --example demo [OUT_DIR]
//! ```
//! OUT_DIR defaults to `<temp dir>/wheelrail-plot-demo`.

use std::path::PathBuf;
use std::time::Instant;

use wheelrail_plot::{Axis, Figure, LineStyle, Panel, Series, Surface};

/// Complex numbers as (re, im), enough for a modal sum.
type C = (f64, f64);

fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn div(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

/// Sum of damped modes `a / (1 − (f/f_k)² + 2iζ f/f_k)` times `gain`.
fn response(f: f64, gain: C, modes: &[(f64, f64, f64)]) -> C {
    let mut h = (0.0, 0.0);
    for &(a, fk, zeta) in modes {
        let r = f / fk;
        let m = div((a, 0.0), (1.0 - r * r, 2.0 * zeta * r));
        h = (h.0 + m.0, h.1 + m.1);
    }
    mul(h, gain)
}

fn amp(c: C) -> f64 {
    (c.0 * c.0 + c.1 * c.1).sqrt()
}
fn phase_deg(c: C) -> f64 {
    c.1.atan2(c.0).to_degrees()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out: PathBuf = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("wheelrail-plot-demo"));
    std::fs::create_dir_all(&out)?;

    // 20 … 2500 Hz, log-spaced
    let n = 400;
    let freq: Vec<f64> = (0..n)
        .map(|k| 20.0 * (2500.0f64 / 20.0).powf(k as f64 / (n - 1) as f64))
        .collect();

    // contact forces: P′ grows with frequency, Q′ flatter; peaks at 100, 180, 1650 Hz
    let p: Vec<C> = freq
        .iter()
        .map(|&f| {
            let base = response(f, (1.0, 0.0), &[(1.0, 100.0, 0.3), (0.6, 180.0, 0.15)]);
            (base.0 * 2e3 + 4.0 * f, base.1 * 2e3 - 0.5 * f)
        })
        .collect();
    let qx: Vec<C> = freq
        .iter()
        .map(|&f| response(f, (3.5e3, 800.0), &[(0.3, 100.0, 0.3), (1.0, 5000.0, 0.9)]))
        .collect();
    let qy: Vec<C> = freq
        .iter()
        .map(|&f| {
            response(
                f,
                (1.2e3, -400.0),
                &[(1.0, 6000.0, 0.9), (0.25, 1650.0, 0.03)],
            )
        })
        .collect();
    // rail displacements (m): falling receptance
    let w2: Vec<C> = freq
        .iter()
        .map(|&f| response(f, (3e-7, 0.0), &[(1.0, 90.0, 0.35), (0.05, 1650.0, 0.02)]))
        .collect();
    let mut w3: Vec<C> = freq
        .iter()
        .map(|&f| response(f, (-1.5e-6, 1e-7), &[(1.0, 100.0, 0.4), (0.2, 180.0, 0.1)]))
        .collect();
    // a gap of missing values, to show that NaN breaks the line
    for v in w3.iter_mut().skip(300).take(12) {
        *v = (f64::NAN, f64::NAN);
    }

    let fx = || Axis::log("frequency (Hz)");
    let a_forces = Panel::new("(a) contact forces", fx(), Axis::log("amplitude (N)"))
        .with_series(Series::new(
            "P′",
            freq.clone(),
            p.iter().map(|&c| amp(c)).collect(),
        ))
        .with_series(
            Series::new("Q′_x", freq.clone(), qx.iter().map(|&c| amp(c)).collect())
                .with_style(LineStyle::Dashed),
        )
        .with_series(
            Series::new("Q′_y", freq.clone(), qy.iter().map(|&c| amp(c)).collect())
                .with_style(LineStyle::DashDot),
        );
    let a_phase = Panel::phase("", fx(), "phase (°)")
        .with_series(Series::new(
            "P′",
            freq.clone(),
            p.iter().map(|&c| phase_deg(c)).collect(),
        ))
        .with_series(
            Series::new(
                "Q′_x",
                freq.clone(),
                qx.iter().map(|&c| phase_deg(c)).collect(),
            )
            .with_style(LineStyle::Dashed),
        )
        .with_series(
            Series::new(
                "Q′_y",
                freq.clone(),
                qy.iter().map(|&c| phase_deg(c)).collect(),
            )
            .with_style(LineStyle::DashDot),
        );
    let b_disp = Panel::new("(b) rail displacements", fx(), Axis::log("amplitude (m)"))
        .with_series(Series::new(
            "w_2 vertical",
            freq.clone(),
            w2.iter().map(|&c| amp(c)).collect(),
        ))
        .with_series(
            Series::new(
                "w_3 horizontal",
                freq.clone(),
                w3.iter().map(|&c| amp(c)).collect(),
            )
            .with_style(LineStyle::Dashed),
        );
    // contact displacement rθ on a linear axis (small values → common exponent)
    let rtheta: Vec<f64> = freq
        .iter()
        .map(|&f| {
            3.5e-3
                * amp(response(
                    f,
                    (1.0, 0.0),
                    &[(0.9, 4000.0, 0.5), (0.1, 150.0, 0.05)],
                ))
        })
        .collect();
    let rtheta_dotted: Vec<f64> = rtheta.iter().map(|v| 0.4 * v).collect();
    let c_disp = Panel::new("(c) contact displacement", fx(), Axis::linear("rθ (m)"))
        .with_series(Series::new("K = 51", freq.clone(), rtheta))
        .with_series(
            Series::new("K = 21", freq.clone(), rtheta_dotted).with_style(LineStyle::Dotted),
        );

    let fig = Figure::new("Demo: forced response (synthetic data)", (1600, 1200))
        .with_grid(2, 2)
        .with_plot(a_forces)
        .with_plot(b_disp)
        .with_plot(a_phase)
        .with_plot(c_disp);

    // Re W′ over frequency × K: decay (> 0) grows with K, growth (< 0) at low K, high f
    let ks: Vec<f64> = (0..=40).map(|j| 10.0 + 2.5 * j as f64).collect();
    let fs: Vec<f64> = (0..120)
        .map(|k| 100.0 * (25.0f64).powf(k as f64 / 119.0))
        .collect();
    let z: Vec<Vec<f64>> = ks
        .iter()
        .map(|&k| {
            fs.iter()
                .map(|&f| {
                    let lf = (f / 1500.0).log10();
                    0.04 * (k - 15.0) * (1.0 + 0.3 * (f / 300.0).log10())
                        - 2.5 * (-(lf / 0.18).powi(2)).exp() * (40.0 / k)
                        + 0.3 * (f / 120.0).log10().sin()
                })
                .collect()
        })
        .collect();
    let surface = Surface::new(
        "(a) Re W′, conditions as in Fig. 2 (synthetic)",
        Axis::log("frequency (Hz)"),
        Axis::linear("conformity factor K"),
        fs,
        ks,
        z,
        "Re W′ (W)",
    )
    .with_end_labels("growth", "decay");
    let fig7 = Figure::new("", (1200, 800)).with_plot(surface);

    for (name, f) in [("response", &fig), ("surface", &fig7)] {
        let t = Instant::now();
        let png = f.to_png_bytes()?;
        let t_png = t.elapsed();
        let t = Instant::now();
        let svg = f.to_svg()?;
        let t_svg = t.elapsed();
        wheelrail_plot::write_atomic(&out.join(format!("{name}.png")), &png)?;
        wheelrail_plot::write_atomic(&out.join(format!("{name}.svg")), svg.as_bytes())?;
        println!(
            "{name}: {}×{} px, PNG {:.1} ms ({} kB), SVG {:.1} ms ({} kB)",
            f.size.0,
            f.size.1,
            t_png.as_secs_f64() * 1e3,
            png.len() / 1024,
            t_svg.as_secs_f64() * 1e3,
            svg.len() / 1024
        );
    }
    println!("wrote {}", out.display());
    Ok(())
}
