//! Deck keys of issue 11 (`docs/model/discrete_support.md` §1, `moving_load.md` §4,
//! `wheel.md` §3–4): the support layout, the moving load, the wheel model and the array of
//! tables `[[wheel.mode]]` — defaults, the shipped example, round trips, and errors that
//! name the key (with the row) and point at the line.

use std::path::Path;

use wheelrail::params::SupportLayout;
use wheelrail::wheel::{ModalWheel, WheelModel};
use wheelrail_io::deck::Origin;
use wheelrail_io::Deck;

fn example() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/decks/wheel-modes.toml");
    std::fs::read_to_string(p).expect("examples/decks/wheel-modes.toml")
}

fn deck_of(text: &str) -> Result<Deck, wheelrail_io::DeckError> {
    let mut d = Deck::new();
    d.apply_text(Path::new("deck.toml"), text)?;
    Ok(d)
}

fn err_of(text: &str) -> wheelrail_io::DeckError {
    match deck_of(text) {
        Err(e) => e,
        Ok(d) => d.validate().expect_err("refused"),
    }
}

fn line_of(e: &wheelrail_io::DeckError) -> usize {
    match &e.origin {
        Origin::File { line, .. } => *line,
        o => panic!("not a file origin: {o:?}"),
    }
}

/// The defaults are Part 2's model: continuous, stationary, fixed wheel, no modes.
#[test]
fn defaults_are_part_2() {
    let m = Deck::new().validate().expect("valid");
    assert_eq!(m.layout.support, SupportLayout::Continuous);
    assert!(!m.layout.moving_load);
    assert_eq!((m.layout.spacing_m, m.layout.position_m), (0.6, 0.0));
    assert_eq!(m.wheel_model, WheelModel::Fixed);
    assert_eq!(m, wheelrail::Model::reference());
}

/// The shipped example builds exactly `ModalWheel::illustrative()` (to 1e-15 relative per
/// modal constant: the file has 17 digits), with the deck's rolling radius; it round-trips
/// through `deck` (TOML) and appears in the JSON.
#[test]
fn the_example_deck_is_the_illustrative_wheel() {
    let d = deck_of(&example()).expect("reads");
    let m = d.validate().expect("valid");
    let WheelModel::Modal(w) = m.wheel_model else {
        panic!("modal expected, got {:?}", m.wheel_model)
    };
    let ill = ModalWheel::illustrative();
    assert_eq!(w.rigid, ill.rigid);
    assert_eq!(w.modes.len(), ill.modes.len());
    for (a, b) in w.modes.iter().zip(ill.modes.iter()) {
        assert_eq!(a.frequency_hz.to_bits(), b.frequency_hz.to_bits());
        assert_eq!(a.nodal_diameters, b.nodal_diameters);
        let (ra, rb) = (a.residue_matrix(), b.residue_matrix());
        for i in 0..3 {
            for j in 0..3 {
                assert!((ra[i][j] - rb[i][j]).abs() <= 1e-15 * rb[i][j].abs().max(1e-300));
            }
        }
    }
    let again = deck_of(&d.to_toml())
        .expect("round trip")
        .validate()
        .expect("valid");
    assert_eq!(again, m);
    let j = d.to_json();
    assert_eq!(j["wheel"]["model"], "modal");
    assert_eq!(j["wheel"]["mode"].as_array().map(|a| a.len()), Some(5));
    assert_eq!(j["wheel"]["mode"][1]["nodal_diameters"], 3);
    assert_eq!(
        Deck::new().to_json()["wheel"]["mode"],
        serde_json::json!([])
    );
}

/// Mode-table errors name the row (0-based) and the field, and point at the line.
#[test]
fn mode_table_errors_name_the_row() {
    let text = example();
    let lines: Vec<&str> = text.lines().collect();
    let nth_line = |needle: &str, k: usize| -> usize {
        lines
            .iter()
            .enumerate()
            .filter(|(_, l)| l.starts_with(needle))
            .nth(k)
            .map(|(i, _)| i + 1)
            .expect("line")
    };
    // damping ratio out of range in row 3 (a field check at read time)
    let bad = replace_nth(&text, "damping_ratio = 0.001", "damping_ratio = 1.0", 3);
    let e = err_of(&bad);
    assert!(e.message.contains("wheel.mode[3].damping_ratio"), "{e}");
    assert!(e.message.contains("< 1"), "{e}");
    assert_eq!(line_of(&e), nth_line("damping_ratio", 3));
    // frequencies not increasing (a relation between rows, at validation)
    let bad = replace_nth(&text, "frequency_hz = 1750.0", "frequency_hz = 900.0", 0);
    let e = err_of(&bad);
    assert!(e.message.contains("wheel.mode[2].frequency_hz"), "{e}");
    assert_eq!(line_of(&e), nth_line("frequency_hz", 2));
    // a 2 × 2 principal minor < 0 (not semidefinite): the coupling is named
    let bad = replace_nth(
        &text,
        "axial_roll_per_kg_m = 0.05625",
        "axial_roll_per_kg_m = 0.2",
        0,
    );
    let e = err_of(&bad);
    assert!(
        e.message.contains("wheel.mode[1].axial_roll_per_kg_m"),
        "{e}"
    );
    // nodal diameters: an integer 0..20
    let bad = replace_nth(&text, "nodal_diameters = 5", "nodal_diameters = 2.5", 0);
    assert!(err_of(&bad)
        .message
        .contains("wheel.mode[4].nodal_diameters"));
    // an unknown field, a missing frequency, a table instead of an array of tables
    let e = err_of("[[wheel.mode]]\nfrequency_hz = 300.0\ndamping_ratio = 0.01\nmass_kg = 3\n");
    assert!(
        e.message.contains("mass_kg") && e.message.contains("wheel.mode[0]"),
        "{e}"
    );
    assert!(e.help.as_deref().unwrap_or("").contains("damping_ratio"));
    let e = err_of("[[wheel.mode]]\ndamping_ratio = 0.01\n");
    assert!(
        e.message.contains("wheel.mode[0]") && e.message.contains("frequency_hz"),
        "{e}"
    );
    let e = err_of("[wheel.mode]\nfrequency_hz = 300.0\ndamping_ratio = 0.01\n");
    assert!(e.message.contains("array of tables"), "{e}");
    // more rows than the table holds
    let mut many = String::new();
    for i in 0..33 {
        many.push_str(&format!(
            "[[wheel.mode]]\nfrequency_hz = {}.0\ndamping_ratio = 0.01\n",
            100 + i
        ));
    }
    let e = err_of(&many);
    assert!(
        e.message.contains("wheel.mode") && e.message.contains("32"),
        "{e}"
    );
    assert_eq!(line_of(&e), 97);
}

/// `--set` reaches an existing row's field; a missing row is refused with the table size.
#[test]
fn set_reaches_a_mode_row() {
    let mut d = deck_of(&example()).expect("reads");
    d.apply_set("wheel.mode[1].damping_ratio=0.02")
        .expect("set");
    let m = d.validate().expect("valid");
    let WheelModel::Modal(w) = m.wheel_model else {
        panic!()
    };
    assert_eq!(w.modes[1].damping_ratio.to_bits(), 0.02f64.to_bits());
    let e = d
        .apply_set("wheel.mode[5].damping_ratio=0.02")
        .expect_err("no row 5");
    assert!(e.message.contains("5 rows"), "{e}");
    let e = d
        .apply_set("wheel.mode[0].damping_ratio=2")
        .expect_err("range");
    assert!(e.message.contains("wheel.mode[0].damping_ratio"), "{e}");
    assert!(matches!(e.origin, Origin::Set(_)));
}

/// Layout keys: ranges, the position within the bay, the moving load only on the continuous
/// layout, booleans as booleans.
#[test]
fn layout_keys_are_checked() {
    let mut d = Deck::new();
    d.apply_set("support.layout=discrete").expect("set");
    d.apply_set("support.position_m=0.6")
        .expect("the next support");
    let m = d.validate().expect("valid");
    assert_eq!(m.layout.support, SupportLayout::Discrete);
    assert_eq!(m.layout.position_m.to_bits(), 0.6f64.to_bits());
    for (set, key) in [
        ("support.spacing_m=0", "support.spacing_m"),
        ("support.spacing_m=-0.6", "support.spacing_m"),
        ("support.spacing_m=2.5", "support.spacing_m"),
        ("support.position_m=-0.1", "support.position_m"),
    ] {
        let e = Deck::new().apply_set(set).expect_err(set);
        assert!(e.message.contains(key), "{set}: {e}");
    }
    let mut d = Deck::new();
    d.apply_set("support.position_m=0.61")
        .expect("in range alone");
    let e = d.validate().expect_err("outside the bay");
    assert!(
        e.message.contains("support.position_m") && e.message.contains("0.6"),
        "{e}"
    );
    let mut d = Deck::new();
    d.apply_set("support.layout=discrete").expect("set");
    d.apply_set("support.moving_load=true").expect("set");
    let e = d.validate().expect_err("moving load on discrete supports");
    assert!(e.message.contains("support.moving_load"), "{e}");
    assert!(matches!(e.origin, Origin::Set(_)));
    let e = Deck::new()
        .apply_set("support.moving_load=1")
        .expect_err("not a boolean");
    assert!(e.message.contains("true or false"), "{e}");
    let mut d = Deck::new();
    d.apply_set("support.moving_load=true").expect("set");
    assert!(d.validate().expect("valid").layout.moving_load);
    let e = err_of("[support]\nlayout = \"discrete\"\n[rail]\nloss_factor = 0.0\n");
    assert!(e.message.contains("rail.loss_factor"), "{e}");
}

/// The wheel's keys reach the model; the rolling radius is the deck's wheel radius.
#[test]
fn wheel_keys_reach_the_model() {
    let mut d = Deck::new();
    d.apply_set("wheel.model=rigid").expect("set");
    d.apply_set("wheel.contact_offset_m=0.7").expect("set");
    d.apply_set("wheel.radius_m=0.45").expect("set");
    let m = d.validate().expect("valid");
    let WheelModel::Rigid(r) = m.wheel_model else {
        panic!()
    };
    assert_eq!((r.contact_offset_m, r.rolling_radius_m), (0.7, 0.45));
    let e = Deck::new()
        .apply_set("wheel.model=elastic")
        .expect_err("choice");
    assert!(e.message.contains("\"fixed\", \"rigid\", \"modal\""), "{e}");
}

fn replace_nth(text: &str, from: &str, to: &str, n: usize) -> String {
    let mut out = String::new();
    let mut rest = text;
    let mut k = 0;
    while let Some(i) = rest.find(from) {
        out.push_str(&rest[..i]);
        out.push_str(if k == n { to } else { from });
        rest = &rest[i + from.len()..];
        k += 1;
    }
    out.push_str(rest);
    assert!(k > n, "`{from}` occurs {k} times");
    out
}
