//! Unit tests of the deck (`deck.rs`): keys, overrides and the values the commands read.

use super::*;

/// The time-domain and FE values the commands read are the ones the keys set.
#[test]
fn time_and_fe_decks_follow_their_keys() {
    let mut d = Deck::new();
    assert_eq!(d.time_deck(), spec::TimeDeck::reference());
    assert_eq!(d.fe_deck(), crate::fe::FeDeck::reference());
    for s in [
        "simulate.record_every=7",
        "ripple.wavelength_m=0.07",
        "corrugate.wear_law=\"archard\"",
        "rail.wfe_element_size_m=0.02",
        "wheel.fe_max_order=6",
        "roughness.periodic=true",
    ] {
        d.apply_set(s).expect("valid --set");
    }
    let (t, f) = (d.time_deck(), d.fe_deck());
    assert_eq!((t.record_every, t.ripple_wavelength_m), (7, 0.07));
    assert_eq!(t.wear_law, "archard");
    assert!(t.roughness_periodic);
    assert_eq!((f.rail_h_m, f.wheel_n_max), (0.02, 6));
}

#[test]
fn reference_round_trips_through_toml() {
    let d = Deck::new();
    let text = d.to_toml();
    let mut e = Deck::new();
    e.apply_text(Path::new("x.toml"), &text)
        .expect("resolved deck reads back");
    assert_eq!(d.validate(), e.validate());
}

/// Issue 10: `wheel.conicity` gained its unit (`wheel.conicity_rad`); the old name
/// stays an alias in `--set`, in deck files and in the JSON output.
#[test]
fn renamed_key_keeps_its_former_name() {
    let mut a = Deck::new();
    a.apply_set("wheel.conicity=0.07").expect("alias in --set");
    let mut b = Deck::new();
    b.apply_set("wheel.conicity_rad=0.07").expect("new key");
    let mut c = Deck::new();
    c.apply_text(Path::new("x.toml"), "[wheel]\nconicity = 0.07\n")
        .expect("alias in a file");
    let m = b.validate().expect("valid");
    assert_eq!(a.validate().expect("valid"), m);
    assert_eq!(c.validate().expect("valid"), m);
    assert!((m.wheel.conicity_rad - 0.07).abs() < 1e-15);
    let j = b.to_json();
    assert_eq!(j["wheel"]["conicity_rad"], j["wheel"]["conicity"]);
    assert!(b.to_toml().contains("conicity_rad = 0.07"));
    let err = Deck::new()
        .apply_set("wheel.conicty=0.1")
        .expect_err("typo");
    assert!(err.to_string().contains("conicity_rad"), "{err}");
}

#[test]
fn every_key_round_trips_its_default() {
    for p in spec::params() {
        let d = Deck::new();
        let v = (p.get)(&d.state);
        let mut e = Deck::new();
        e.apply_set(&format!("{}={}", p.key, v))
            .expect("default re-applies");
        assert_eq!(e.value(p.key), Some(v), "{}", p.key);
    }
}

#[test]
fn file_errors_point_at_the_line() {
    let mut d = Deck::new();
    let err = d
        .apply_text(
            Path::new("deck.toml"),
            "[contact]\nconformity = 51\nload_n = -5\n",
        )
        .unwrap_err();
    match err.origin {
        Origin::File { line, column, .. } => {
            assert_eq!((line, column), (3, 10));
        }
        o => panic!("wrong origin {o:?}"),
    }
    assert!(err.message.contains("contact.load_n"));
    assert!(err.message.contains("≥ 1 N"), "{}", err.message);
}

#[test]
fn paper_preset_sets_compliance_two() {
    let mut d = Deck::new();
    d.apply_preset("paper-1997").expect("preset exists");
    let m = d.validate().expect("valid");
    assert!((m.operating.hertz_compliance_factor - 2.0).abs() < 1e-15);
    assert_eq!(m.contact.load_term, wheelrail::params::LoadTerm::SizeOnly);
}

#[test]
fn pad_choice_selects_stiffness() {
    let mut d = Deck::new();
    d.apply_set("support.pad=hard").expect("bare word accepted");
    let m = d.validate().expect("valid");
    assert!((m.support.pad_vertical_stiffness_n_per_m2 - 200e6).abs() < 1.0);
}
