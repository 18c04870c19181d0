//! Wear loop: per-pass growth of a small single-wavelength ripple against the linear
//! prediction from W′ and the wear law (time_domain.md §8.3); resumption is bit-identical.
use std::ops::ControlFlow;

use num_complex::Complex64 as C;
use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::coupling::single_point::Input;
use wheelrail::Model;
use wheelrail_time::pass::PassOptions;
use wheelrail_time::roughness::{Ripple, Roughness};
use wheelrail_time::wear::{
    fourier, linear_wear_prediction, Corrugation, CorrugationOptions, TrafficClass, WearLaw,
};

use crate::common::reference_fit as fit;

fn options(passes: u64, m: u64) -> CorrugationOptions {
    CorrugationOptions {
        passes,
        update_every: m,
        law: WearLaw::FrictionalWork {
            coefficient_m3_per_j: 1e-12,
        },
        traffic: vec![TrafficClass {
            speed_m_s: 27.8,
            load_n: 50e3,
            share: 1.0,
        }],
        section_length_m: 0.5,
        grid_spacing_m: 1e-3,
        run_in_m: 3.0,
        spectrum_every: 1,
        pass: PassOptions {
            step_s: 1e-5,
            ..Default::default()
        },
        max_relative_update: 0.05,
    }
}

#[test]
fn single_wavelength_growth_matches_the_linear_prediction() {
    let model = Model::reference();
    for &(lambda, kidx) in &[(0.05, 10usize), (0.1, 5)] {
        let c = Corrugation::new(&model, fit().clone(), options(1, 1)).unwrap();
        let d0 = 0.05e-6;
        let rough = Roughness::Ripple(Ripple {
            displacement_m: d0,
            rotation_rad: 0.0,
            wavelength_m: lambda,
            ramp_periods: 0.0,
            periods: None,
        });
        let mut st = c.initial_state(&rough);
        let before = st.clone();
        c.update(&mut st).unwrap();
        let dd: Vec<f64> = st
            .displacement_m
            .iter()
            .zip(before.displacement_m.iter())
            .map(|(a, b)| a - b)
            .collect();
        let dp: Vec<f64> = st
            .rotation_rad
            .iter()
            .zip(before.rotation_rad.iter())
            .map(|(a, b)| a - b)
            .collect();
        let sim = [fourier(&dd)[kidx], fourier(&dp)[kidx]];
        // Linear prediction with the fitted rail and the full-slip law.
        let case = SinglePointCase::new(&model, ContactModel::HighSpin).unwrap();
        let f = 27.8 / lambda;
        let r = case
            .system()
            .solve(
                f,
                &fit().receptance(f),
                &case.law(f).unwrap(),
                &[Input {
                    displacement_m: C::new(d0, 0.0),
                    rotation_rad: C::new(0.0, 0.0),
                }],
            )
            .unwrap()[0];
        let pred = linear_wear_prediction(
            1e-12,
            27.8,
            case.hertz().b_m,
            model.operating.conformity,
            case.steady().w0_w,
            50e3,
            r.w_w,
            r.p_n(),
            r.r_theta_m,
        );
        eprintln!(
            "W′ {:.4e}, P′ {:.4e}, rθ′ {:.4e}, W0 {}, b {}",
            r.w_w,
            r.p_n(),
            r.r_theta_m,
            case.steady().w0_w,
            case.hertz().b_m
        );
        for q in 0..2 {
            eprintln!(
                "λ = {lambda}: {q}: simulated {:.4e}, predicted {:.4e}",
                sim[q], pred[q]
            );
        }
        // Δ: growth (real part) of the right sign and within 10 %; the complex change too.
        assert!(sim[0].re * pred[0].re > 0.0, "sign of the growth");
        assert!((sim[0].re / pred[0].re - 1.0).abs() < 0.1);
        assert!((sim[0] - pred[0]).norm() < 0.1 * pred[0].norm());
        // ψ from the migration, driven here only by the weak Δ → θ coupling: 15 % (measured
        // 1.3 % at λ = 50 mm, 10.6 % at 100 mm, where (ρθ)′ is 40 nm).
        assert!((sim[1] - pred[1]).norm() < 0.15 * pred[1].norm());
    }
}

#[test]
fn a_resumed_run_is_bit_identical() {
    // 4 updates straight, against 2 + JSON round trip of the state + 2 (time_domain.md §8.4).
    let model = Model::reference();
    let mut o = options(8, 2);
    o.max_relative_update = 10.0;
    o.section_length_m = 0.2;
    o.run_in_m = 0.3;
    let c = Corrugation::new(&model, fit().clone(), o).unwrap();
    let rough = Roughness::from_spectrum(&[(-13, 0.0), (-12, 0.0)], 2, 3, 66.0).unwrap();
    let mut a = c.initial_state(&rough);
    c.run(&mut a, &mut |_| ControlFlow::Continue(())).unwrap();
    let mut b = c.initial_state(&rough);
    let mut k = 0;
    let e = c.run(&mut b, &mut |_| {
        k += 1;
        if k == 2 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    assert!(e.is_err());
    let saved = serde_json::to_string(&b).unwrap();
    let mut b2: wheelrail_time::wear::CorrugationState = serde_json::from_str(&saved).unwrap();
    c.run(&mut b2, &mut |_| ControlFlow::Continue(())).unwrap();
    assert_eq!(a, b2);
    assert_eq!(a.passes_done, 8);
    assert_eq!(a.spectra.len(), 5);
}
