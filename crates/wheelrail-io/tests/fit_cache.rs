//! The on-disk cache of the moving-Green fit (`docs/model/moving_green.md` §8): counted fits,
//! not time. A coarse fit of the discrete deck (hysteretic, 5 Hz–12 kHz, 200 points, 4 positions, tolerance
//! off) keeps the test fast; the cache does not depend on the fit's quality.

use std::path::{Path, PathBuf};

use wheelrail::params::SupportLayout;
use wheelrail::Model;
use wheelrail_io::fit_cache::{fingerprint, rail_fit_in, split, FitSource, KIND, MOVING};
use wheelrail_time::moving::{MovingFitOptions, MODEL_VERSION};
use wheelrail_time::rail::{RailFit, RailFitOptions};

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-fit-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn discrete() -> Model {
    let mut m = Model::reference();
    m.layout.support = SupportLayout::Discrete;
    m
}

fn coarse() -> (RailFitOptions, MovingFitOptions) {
    (
        RailFitOptions {
            points: 200,
            f_hi_hz: 12_000.0,
            iterations: 3,
            tolerance: 1e9, // > 100: accuracy and passivity not enforced (a coarse fit)
            ..Default::default()
        },
        MovingFitOptions {
            positions: 4,
            ..Default::default()
        },
    )
}

/// Every f64 of the fit by its bits, and the rest of its structure.
fn bits(fit: &RailFit) -> (serde_json::Value, Vec<u64>) {
    let (shape, nums) = split(serde_json::to_value(fit).unwrap()).unwrap();
    (shape, nums.iter().map(|x| x.to_bits()).collect())
}

fn run(m: &Model, dir: &Path) -> (RailFit, FitSource) {
    let (o, mo) = coarse();
    rail_fit_in(m, o, mo, Some(dir)).unwrap()
}

fn the_file(dir: &Path, m: &Model) -> PathBuf {
    let (o, mo) = coarse();
    dir.join(format!("{KIND}-{:016x}.json", fingerprint(m, &o, &mo)))
}

#[test]
fn first_run_fits_second_loads_bad_files_refit() {
    let dir = temp_dir("cache");
    let m = discrete();
    let fitted = FitSource::Fitted { written: true };
    // 1. first run: a fit, written
    let (a, src) = run(&m, &dir);
    assert_eq!(src, fitted);
    let file = the_file(&dir, &m);
    assert!(file.exists(), "{} not written", file.display());
    // 2. second run: loaded, every number bit for bit
    let (b, src) = run(&m, &dir);
    assert_eq!(src, FitSource::Loaded);
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a, b);
    // the speed, the load and the wheel's position do not enter the fit: the same file
    let mut m2 = m;
    m2.operating.speed_m_s = 40.0;
    m2.operating.load_n = 50e3;
    m2.layout.position_m = 0.3;
    assert_eq!(run(&m2, &dir).1, FitSource::Loaded);
    // the spacing, the support and the fit options do (no fit needed to see it)
    let (o, mo) = coarse();
    let fp = fingerprint(&m, &o, &mo);
    let mut m3 = m;
    m3.layout.spacing_m = 0.7;
    assert_ne!(fingerprint(&m3, &o, &mo), fp);
    m3 = m;
    m3.support.pad_loss_factor *= 1.0 + 1e-15;
    assert_ne!(fingerprint(&m3, &o, &mo), fp);
    let mo2 = MovingFitOptions { positions: 8, ..mo };
    assert_ne!(fingerprint(&m, &o, &mo2), fp);
    let o2 = RailFitOptions { points: 201, ..o };
    assert_ne!(fingerprint(&m, &o2, &mo), fp);
    // 3. a corrupted number (checksum mismatch): refit, rewritten, then loaded again
    let text = std::fs::read_to_string(&file).unwrap();
    let k = text.find("\"numbers\":[\"").unwrap() + 12;
    let mut bad = text.clone().into_bytes();
    bad[k] = if bad[k] == b'3' { b'4' } else { b'3' };
    std::fs::write(&file, &bad).unwrap();
    let (c, src) = run(&m, &dir);
    assert_eq!(src, fitted, "corrupted file trusted");
    assert_eq!(bits(&c), bits(&a)); // the fit itself is deterministic
    assert_eq!(run(&m, &dir).1, FitSource::Loaded);
    // 4. a truncated file: refit
    std::fs::write(&file, &text.as_bytes()[..text.len() / 2]).unwrap();
    assert_eq!(run(&m, &dir).1, fitted, "truncated file trusted");
    // 5. a file of another model version (otherwise intact): refit
    let other = text.replacen(
        &format!("\"model_version\":{MODEL_VERSION}"),
        &format!("\"model_version\":{}", MODEL_VERSION + 1),
        1,
    );
    assert_ne!(other, text);
    std::fs::write(&file, other).unwrap();
    assert_eq!(run(&m, &dir).1, fitted, "other version trusted");
    assert_eq!(run(&m, &dir).1, FitSource::Loaded);
    // 6. a file of another fingerprint copied under this name: refit
    let mut m4 = m;
    m4.layout.spacing_m = 0.65;
    let foreign = text.replacen(
        &format!("{fp:016x}"),
        &format!("{:016x}", fingerprint(&m4, &o, &mo)),
        1,
    );
    std::fs::write(&file, foreign).unwrap();
    assert_eq!(run(&m, &dir).1, fitted, "foreign fingerprint trusted");
    // 7. a file of the right fingerprint and a valid checksum whose fit has another shape
    // (a column's series one coefficient short, moving_green.md eq. 2.6): refit, not trusted
    let mut short = a.clone();
    let mf = short.moving.as_deref_mut().unwrap();
    mf.vertical[0][0].coefficients.pop();
    assert!(mf.check().is_err());
    let (shape, numbers) = split(serde_json::to_value(&short).unwrap()).unwrap();
    MOVING.write(&file, KIND, fp, shape, &numbers).unwrap();
    let (d, src) = run(&m, &dir);
    assert_eq!(src, fitted, "malformed fit trusted");
    assert_eq!(bits(&d), bits(&a));
    assert_eq!(run(&m, &dir).1, FitSource::Loaded);
    // the continuous track is not cached (its fit is cheap)
    let (_, src) = rail_fit_in(&Model::reference(), o, mo, Some(&dir)).unwrap();
    assert_eq!(
        src,
        FitSource::Fitted { written: false },
        "continuous cached"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
