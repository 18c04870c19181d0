//! The bay average of `discrete_support.md` §10 against closed forms, and
//! `Case::bay_average_re_w_w` against the per-position loop it averages.

use wheelrail::case::{Case, ContactModel};
use wheelrail::params::SupportLayout;
use wheelrail::track::layout::{bay_average, RailTrack};
use wheelrail::Model;

#[test]
fn periodic_trapezoid_is_exact_for_low_harmonics() {
    let l = 0.6;
    let xs: Vec<f64> = (0..13).map(|i| l * i as f64 / 12.0).collect();
    // 3 + cos(2πx/L) + sin(4πx/L): the mean is 3 (the 13-point periodic rule is exact below
    // the 12th harmonic); tolerance 1e-14
    let v: Vec<f64> = xs
        .iter()
        .map(|x| {
            let t = 2.0 * std::f64::consts::PI * x / l;
            3.0 + t.cos() + (2.0 * t).sin()
        })
        .collect();
    let got = bay_average(&xs, &v).expect("average");
    assert!((got - 3.0).abs() < 1e-14, "{got}");
    // a linear function on an uneven grid: the trapezoid rule is exact (1e-14)
    let xs = [0.0, 0.1, 0.25, 0.6];
    let v: Vec<f64> = xs.iter().map(|x| 2.0 * x + 1.0).collect();
    let got = bay_average(&xs, &v).expect("average");
    assert!((got - 1.6).abs() < 1e-14, "{got}");
    assert_eq!(bay_average(&[0.3], &[7.0]).ok(), Some(7.0));
    assert!(bay_average(&[], &[]).is_err());
    assert!(bay_average(&[0.0, 0.0], &[1.0, 2.0]).is_err());
    assert!(bay_average(&[0.0, 0.1], &[1.0]).is_err());
}

#[test]
fn case_bay_average_is_the_average_of_the_positions() {
    let mut m = Model::reference();
    m.layout.support = SupportLayout::Discrete;
    let freqs = [300.0, 1000.0, 1700.0];
    let xs = [0.0, 0.15, 0.3, 0.45, 0.6];
    let case = Case::new(&m, ContactModel::HighSpin).expect("case");
    let rail = RailTrack::new(&m).expect("rail");
    let avg = case
        .bay_average_re_w_w(&rail, &freqs, &xs)
        .expect("bay average");
    // independently: one RailTrack per position, the loop at each, the trapezoid by hand
    let mut re = [[0.0; 5]; 3];
    for (i, x) in xs.iter().enumerate() {
        let mut mi = m;
        mi.layout.position_m = *x;
        let ri = RailTrack::new(&mi).expect("rail");
        for (n, r) in case
            .sweep_rail(&ri, &freqs)
            .expect("sweep")
            .iter()
            .enumerate()
        {
            re[n][i] = (r[0].w_w() + r[1].w_w()).re;
        }
    }
    for n in 0..3 {
        let w = &re[n];
        let want = (0.5 * w[0] + w[1] + w[2] + w[3] + 0.5 * w[4]) / 4.0;
        // 1e-9: the position sweep shares each frequency's Floquet solution
        assert!(
            (avg[n] - want).abs() <= 1e-9 * want.abs(),
            "{} Hz: {} vs {want}",
            freqs[n],
            avg[n]
        );
    }
}
