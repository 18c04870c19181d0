//! The FASTSIM deck keys (issue 13 §1, §5; time_domain.md §3.5 c, f–i, §4.1, §10.1): the
//! names of the deck's choices are those of `wheelrail-time` and map one to one onto its
//! variants; a deck file sets the four keys; the defaults are the pass's defaults; the law's
//! own error names the real keys.

use std::path::Path;

use wheelrail::Model;
use wheelrail_io::spec::{self, Kind};
use wheelrail_io::Deck;
use wheelrail_time::creep::{FastsimForm, Friction, Law, LawKind, FASTSIM_FORM_NAMES};
use wheelrail_time::pass::{FastsimIteration, PassOptions, FASTSIM_ITERATION_NAMES};

fn choices(key: &str) -> Vec<&'static str> {
    match spec::params().iter().find(|p| p.key == key).map(|p| p.kind) {
        Some(Kind::Choice(names)) => names.to_vec(),
        k => panic!("{key}: not a choice key: {k:?}"),
    }
}

#[test]
fn choice_names_map_one_to_one_onto_the_variants() {
    assert_eq!(choices("simulate.fastsim_form"), FASTSIM_FORM_NAMES);
    assert_eq!(
        choices("simulate.fastsim_iteration"),
        FASTSIM_ITERATION_NAMES
    );
    // every variant is named (written out here, independently of the name tables)
    let forms = [
        FastsimForm::Substeps,
        FastsimForm::Buffered,
        FastsimForm::Flat,
        FastsimForm::Strips,
        FastsimForm::Merged,
        FastsimForm::Fused,
    ];
    assert_eq!(forms.len(), FASTSIM_FORM_NAMES.len());
    for f in forms {
        assert!(FASTSIM_FORM_NAMES.contains(&f.name()), "{f:?}");
        assert_eq!(FastsimForm::from_name(f.name()).ok(), Some(f));
    }
    let its = [
        FastsimIteration::Chord,
        FastsimIteration::Linearised,
        FastsimIteration::Corrected,
    ];
    assert_eq!(its.len(), FASTSIM_ITERATION_NAMES.len());
    for i in its {
        assert!(FASTSIM_ITERATION_NAMES.contains(&i.name()), "{i:?}");
        assert_eq!(FastsimIteration::from_name(i.name()).ok(), Some(i));
    }
    assert!(FastsimForm::from_name("Flat").is_err());
    assert!(FastsimIteration::from_name("linearized").is_err());
}

#[test]
fn defaults_are_the_former_fixed_choices() {
    // `simulate --model fastsim` ran 50 × 50 (LawKind::from_name), the default form and
    // the chord iteration (PassOptions::default) before the keys existed.
    let t = Deck::new().time_deck();
    assert_eq!(
        LawKind::from_name("fastsim").ok(),
        Some(LawKind::Fastsim {
            nx: t.fastsim_nx,
            ny: t.fastsim_ny
        })
    );
    let p = PassOptions::default();
    assert_eq!(t.fastsim_form, p.fastsim_form);
    assert_eq!(t.fastsim_iteration, p.fastsim_iteration);
    assert_eq!(
        (t.fastsim_form, t.fastsim_iteration),
        (FastsimForm::Flat, FastsimIteration::Chord)
    );
}

#[test]
fn a_deck_file_sets_the_four_keys() {
    let mut d = Deck::new();
    d.apply_text(
        Path::new("deck.toml"),
        "[simulate]\nfastsim_nx = 30\nfastsim_ny = 12\nfastsim_form = \"fused\"\nfastsim_iteration = \"linearised\"\n",
    )
    .expect("deck");
    d.validate().expect("valid");
    let t = d.time_deck();
    assert_eq!((t.fastsim_nx, t.fastsim_ny), (30, 12));
    assert_eq!(t.fastsim_form, FastsimForm::Fused);
    assert_eq!(t.fastsim_iteration, FastsimIteration::Linearised);
    let j = d.to_json();
    assert_eq!(j["simulate"]["fastsim_form"], "fused");
    assert_eq!(j["simulate"]["fastsim_iteration"], "linearised");
    assert_eq!(j["simulate"]["fastsim_ny"], 12);
}

#[test]
fn the_law_names_the_real_keys() {
    // the law's own check (for callers that bypass the deck) names the deck key at fault
    let model = Model::default();
    let f = Friction::Constant(0.4);
    for (nx, ny, key) in [
        (1, 50, "simulate.fastsim_nx"),
        (50, 401, "simulate.fastsim_ny"),
    ] {
        let e = Law::new(&model, LawKind::Fastsim { nx, ny }, f, 1.0).expect_err("refused");
        let m = e.to_string();
        assert!(m.contains(key) && m.contains("2 … 400"), "{m}");
        assert!(!m.contains("nx/ny"), "{m}");
    }
    assert!(Law::new(&model, LawKind::Fastsim { nx: 2, ny: 400 }, f, 1.0).is_ok());
}
