//! `wheelrail reproduce` on small grids: every figure as SVG, PNG and CSV, for the
//! reference deck and the paper-1997 preset, and a report that links them all.

use std::process::Command;

#[test]
fn reproduce_writes_every_figure_and_the_report() {
    let dir = std::env::temp_dir().join(format!("wheelrail-repro-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args([
            "reproduce",
            "--points",
            "40",
            "--surface-points",
            "24",
            "--conformity-points",
            "5",
            "--no-checks",
            "--out",
        ])
        .arg(&dir)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let names = [
        "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7a", "fig7b", "fig7c", "fig8", "fig9",
        "fig10", "signs",
    ];
    let html = std::fs::read_to_string(dir.join("index.html")).expect("report");
    for sub in ["", "paper-1997/"] {
        for n in names {
            for ext in ["svg", "png", "csv"] {
                let p = dir.join(format!("{sub}{n}.{ext}"));
                let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
                assert!(len > 100, "{} missing or empty", p.display());
            }
            assert!(
                html.contains(&format!("src=\"{sub}{n}.svg\"")),
                "report links {sub}{n}"
            );
        }
    }
    let png = std::fs::read(dir.join("fig2.png")).expect("png");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let csv = std::fs::read_to_string(dir.join("fig7a.csv")).expect("csv");
    assert!(csv.starts_with("frequency_hz,conformity,re_w_w\n"));
    assert_eq!(csv.lines().count(), 1 + 24 * 5);
    let _ = std::fs::remove_dir_all(&dir);
}
