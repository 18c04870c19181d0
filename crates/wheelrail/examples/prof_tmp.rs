use std::time::Instant;
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::track::receptance::Track;
use wheelrail::Model;
fn main() {
    let m = Model::reference();
    let t = Track::new(&m).unwrap();
    let n = 20000;
    let fr: Vec<f64> = (0..n)
        .map(|i| 20.0 * (125f64).powf(i as f64 / n as f64))
        .collect();
    let t0 = Instant::now();
    let mut s = 0.0;
    for f in &fr {
        s += t.at(*f).unwrap().h22.re;
    }
    println!(
        "track.at {:.3} us {s}",
        t0.elapsed().as_secs_f64() * 1e6 / n as f64
    );
    let rail = t.at(1000.0).unwrap();
    for w in [ContactModel::LowSpin, ContactModel::HighSpin] {
        let c = SinglePointCase::new(&m, w).unwrap();
        let t0 = Instant::now();
        for f in &fr {
            s += c.law(*f).unwrap().s_matrix[0][0].re;
        }
        println!(
            "{w:?} law {:.3} us",
            t0.elapsed().as_secs_f64() * 1e6 / n as f64
        );
        let inp = c.deck_inputs();
        let t0 = Instant::now();
        for _ in &fr {
            s += c.solve(&rail, &inp).unwrap()[0].w_w.re;
        }
        println!(
            "{w:?} solve {:.3} us",
            t0.elapsed().as_secs_f64() * 1e6 / n as f64
        );
        let law = c.law(1000.0).unwrap();
        let h = rail.reference_matrix();
        let t0 = Instant::now();
        for _ in &fr {
            s += c.system.solve(1000.0, &h, &law, &inp).unwrap()[0].w_w.re;
        }
        println!(
            "{w:?} system.solve only {:.3} us",
            t0.elapsed().as_secs_f64() * 1e6 / n as f64
        );
    }
    let c = TwoPointCase::new(&m).unwrap();
    let t0 = Instant::now();
    for f in &fr {
        s += c.laws(*f).unwrap()[0].s_matrix[0][0].re;
    }
    println!(
        "2p laws {:.3} us",
        t0.elapsed().as_secs_f64() * 1e6 / n as f64
    );
    let t0 = Instant::now();
    for _ in &fr {
        s += c.wear(&rail).unwrap().0[0][0].re;
    }
    println!(
        "2p wear {:.3} us {s}",
        t0.elapsed().as_secs_f64() * 1e6 / n as f64
    );
}
#[allow(dead_code)]
fn lu_bench() {}
