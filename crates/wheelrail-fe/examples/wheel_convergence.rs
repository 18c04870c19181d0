//! Convergence of the wheel receptance at the tread in f_max and n_max, with and without the
//! static residual (section_fe.md §5.3, review D2). Argument: element size (m), default 0.03.
use wheelrail_fe::rail::Material;
use wheelrail_fe::wheel::{WheelFe, WheelOptions, WheelProfile};

fn main() -> Result<(), wheelrail_fe::FeError> {
    let h_m: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.03);
    for n_max in [10, 20] {
        for residual in [false, true] {
            for f_max_hz in [6000.0, 12000.0, 24000.0] {
                let w = WheelFe::new(
                    WheelProfile::coach_920(),
                    Material::rail_steel(),
                    WheelOptions {
                        h_m,
                        n_max,
                        f_max_hz,
                        static_residual: residual,
                        ..Default::default()
                    },
                )?;
                let a = w.receptance(100.0)?;
                let b = w.receptance(1000.0)?;
                println!(
                    "h {h_m} n_max {n_max:2} residual {residual:5} f_max {f_max_hz:6}: |Hzz| 100 Hz {:.4e}, 1 kHz {:.4e}; |Hyy| 100 Hz {:.4e}; |Hbb| 100 Hz {:.4e}",
                    a.h[1][1].norm(),
                    b.h[1][1].norm(),
                    a.h[0][0].norm(),
                    a.h[2][2].norm()
                );
            }
        }
    }
    Ok(())
}
