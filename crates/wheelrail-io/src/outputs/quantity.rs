//! The table of response quantities: for each, its JSON/CSV name, its unit and how to get
//! it from a response. The one place from which the command line's JSON and CSV, the
//! `units` object and the Python result objects (built from the JSON) are generated; no
//! unit is inferred from a name, no index into a solution vector is used outside the loop
//! that owns it (`docs/model/coupling.md` §§2.5, 3.2, 4).

use wheelrail::coupling::{single_point, two_point};
use wheelrail::Complex64;

/// One output quantity of a response of type `R`.
pub struct Quantity<R> {
    /// Name in the JSON and CSV outputs, e.g. `p_n`.
    pub name: &'static str,
    /// SI unit ("-" for dimensionless).
    pub unit: &'static str,
    /// One line: what it is.
    pub meaning: &'static str,
    /// Its complex amplitude in a response.
    pub get: fn(&R) -> Complex64,
}

const fn q<R>(
    name: &'static str,
    unit: &'static str,
    meaning: &'static str,
    get: fn(&R) -> Complex64,
) -> Quantity<R> {
    Quantity {
        name,
        unit,
        meaning,
        get,
    }
}

type S = single_point::Response;
type T = two_point::Response;

/// The quantities of a single-point response (low and high spin).
pub const SINGLE_POINT: &[Quantity<S>] = &[
    q("w2_m", "m", "lateral rail displacement at R", |r: &S| {
        r.w2_m()
    }),
    q(
        "w3_m",
        "m",
        "vertical rail displacement at R, + down",
        |r: &S| r.w3_m(),
    ),
    q("phi_rad", "rad", "rail rotation about +x", |r: &S| {
        r.phi_rad()
    }),
    q(
        "theta_rad",
        "rad",
        "change of the contact angle on the rail profile",
        |r: &S| r.theta_rad(),
    ),
    q("p_n", "N", "normal force P'", |r: &S| r.p_n()),
    q(
        "qx_n",
        "N",
        "longitudinal creep force Q'x on the wheel",
        |r: &S| r.qx_n(),
    ),
    q(
        "qy_n",
        "N",
        "lateral creep force Q'y on the wheel",
        |r: &S| r.qy_n(),
    ),
    q("mz_nm", "N m", "spin moment M'z on the wheel", |r: &S| {
        r.mz_nm()
    }),
    q(
        "r_theta_m",
        "m",
        "lateral migration r*theta of the contact",
        |r: &S| r.r_theta_m,
    ),
    q("xi_x", "-", "longitudinal creepage xi'x", |r: &S| {
        r.creepage[0]
    }),
    q("xi_y", "-", "lateral creepage xi'y", |r: &S| r.creepage[1]),
    q("xi_s", "1/m", "spin creepage xi's", |r: &S| r.creepage[2]),
    q("t_n", "N", "lateral load T' on the rail at R", |r: &S| {
        r.rail_load[0]
    }),
    q(
        "n_n",
        "N",
        "vertical load N' on the rail at R, + down",
        |r: &S| r.rail_load[1],
    ),
    q(
        "m_nm",
        "N m",
        "moment M' on the rail at R about +x",
        |r: &S| r.rail_load[2],
    ),
    q("w_term_qx0_xix", "W", "W' term -V Qx0 xi'x", |r: &S| {
        r.w_terms[0]
    }),
    q("w_term_qx_xix0", "W", "W' term -V Q'x xix0", |r: &S| {
        r.w_terms[1]
    }),
    q("w_term_qy0_xiy", "W", "W' term -V Qy0 xi'y", |r: &S| {
        r.w_terms[2]
    }),
    q("w_term_qy_xiy0", "W", "W' term -V Q'y xiy0", |r: &S| {
        r.w_terms[3]
    }),
    q("w_term_mz0_xis", "W", "W' term -V Mz0 xi's", |r: &S| {
        r.w_terms[4]
    }),
    q("w_term_mz_xis0", "W", "W' term -V M'z xis0", |r: &S| {
        r.w_terms[5]
    }),
    q("w_w", "W", "fluctuating frictional power W'", |r: &S| r.w_w),
];

/// The quantities of a two-point response.
pub const TWO_POINT: &[Quantity<T>] = &[
    q("w2_m", "m", "lateral rail displacement at R", |r: &T| {
        r.w2_m()
    }),
    q(
        "w3_m",
        "m",
        "vertical rail displacement at R, + down",
        |r: &T| r.w3_m(),
    ),
    q("phi_rad", "rad", "rail rotation about +x", |r: &T| {
        r.phi_rad()
    }),
    q("pa_n", "N", "normal force P'A at point A", |r: &T| r.p_n(0)),
    q("pb_n", "N", "normal force P'B at point B", |r: &T| r.p_n(1)),
    q(
        "qxa_n",
        "N",
        "longitudinal creep force Q'xA on the wheel",
        |r: &T| r.qx_n(0),
    ),
    q(
        "qya_n",
        "N",
        "lateral creep force Q'yA on the wheel",
        |r: &T| r.qy_n(0),
    ),
    q(
        "qxb_n",
        "N",
        "longitudinal creep force Q'xB on the wheel",
        |r: &T| r.qx_n(1),
    ),
    q(
        "qyb_n",
        "N",
        "lateral creep force Q'yB on the wheel",
        |r: &T| r.qy_n(1),
    ),
    q("xi_ya", "-", "lateral creepage xi'y at A", |r: &T| {
        r.xi_y[0]
    }),
    q("xi_yb", "-", "lateral creepage xi'y at B", |r: &T| {
        r.xi_y[1]
    }),
    q("t_n", "N", "lateral load T' on the rail at R", |r: &T| {
        r.rail_load[0]
    }),
    q(
        "n_n",
        "N",
        "vertical load N' on the rail at R, + down",
        |r: &T| r.rail_load[1],
    ),
    q(
        "m_nm",
        "N m",
        "moment M' on the rail at R about +x",
        |r: &T| r.rail_load[2],
    ),
    q(
        "wa_w",
        "W",
        "fluctuating frictional power W'A at A",
        |r: &T| r.w_w[0],
    ),
    q(
        "wb_w",
        "W",
        "fluctuating frictional power W'B at B",
        |r: &T| r.w_w[1],
    ),
    q(
        "w_w",
        "W",
        "fluctuating frictional power W' = W'A + W'B",
        |r: &T| r.w_total_w(),
    ),
];

/// The wheel's motion at the contact, reported when the deck's wheel is not fixed
/// (`docs/model/wheel.md` §1: rail axes), for both contact models.
pub const WHEEL: &[Quantity<wheelrail::case::Response>] = &[
    q(
        "wheel_v2_m",
        "m",
        "lateral displacement of the wheel at the contact (rail axes)",
        |r: &wheelrail::case::Response| r.wheel_motion()[0],
    ),
    q(
        "wheel_v3_m",
        "m",
        "vertical displacement of the wheel at the contact, + down (rail axes)",
        |r: &wheelrail::case::Response| r.wheel_motion()[1],
    ),
    q(
        "wheel_beta_rad",
        "rad",
        "roll of the wheel about +x through the contact",
        |r: &wheelrail::case::Response| r.wheel_motion()[2],
    ),
];

/// Names and units of the quantities of `which` and, when `wheel` (a rigid or modal
/// wheel), of [`WHEEL`].
pub fn units_with_wheel(
    which: wheelrail::case::ContactModel,
    wheel: bool,
) -> Vec<(&'static str, &'static str)> {
    let mut u = units(which);
    if wheel {
        u.extend(WHEEL.iter().map(|q| (q.name, q.unit)));
    }
    u
}

/// [`values`] and, when `wheel`, the [`WHEEL`] quantities.
pub fn values_with_wheel(
    r: &wheelrail::case::Response,
    wheel: bool,
) -> Vec<(&'static str, Complex64)> {
    let mut v = values(r);
    if wheel {
        v.extend(WHEEL.iter().map(|q| (q.name, (q.get)(r))));
    }
    v
}

/// Names and units of the quantities of `which` (the `units` object of `response --json`).
pub fn units(which: wheelrail::case::ContactModel) -> Vec<(&'static str, &'static str)> {
    if which.is_single_point() {
        SINGLE_POINT.iter().map(|q| (q.name, q.unit)).collect()
    } else {
        TWO_POINT.iter().map(|q| (q.name, q.unit)).collect()
    }
}

/// The unit of the quantity `name` of either table, if it is one.
pub fn unit_of(name: &str) -> Option<&'static str> {
    SINGLE_POINT
        .iter()
        .map(|q| (q.name, q.unit))
        .chain(TWO_POINT.iter().map(|q| (q.name, q.unit)))
        .chain(WHEEL.iter().map(|q| (q.name, q.unit)))
        .find(|(n, _)| *n == name)
        .map(|(_, u)| u)
}

/// `(name, value)` of every quantity of a response, in table order.
pub fn values(r: &wheelrail::case::Response) -> Vec<(&'static str, Complex64)> {
    match r {
        wheelrail::case::Response::Single(s) => {
            SINGLE_POINT.iter().map(|q| (q.name, (q.get)(s))).collect()
        }
        wheelrail::case::Response::Two(t) => {
            TWO_POINT.iter().map(|q| (q.name, (q.get)(t))).collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_per_table() {
        for names in [
            SINGLE_POINT.iter().map(|q| q.name).collect::<Vec<_>>(),
            TWO_POINT.iter().map(|q| q.name).collect(),
        ] {
            let mut s = names.clone();
            s.sort_unstable();
            s.dedup();
            assert_eq!(s.len(), names.len());
        }
    }

    #[test]
    fn shared_names_have_the_same_unit_in_both_tables() {
        for a in SINGLE_POINT {
            if let Some(b) = TWO_POINT.iter().find(|b| b.name == a.name) {
                assert_eq!(a.unit, b.unit, "{}", a.name);
            }
        }
    }
}
