//! What several test files of the suite share: the rail fits of the reference and causal
//! reference tracks (made once per test run), the pass's progress callback, and the choice
//! of FASTSIM's scheme.

use std::ops::ControlFlow;
use std::sync::OnceLock;

use wheelrail::params::Damping;
use wheelrail::Model;
use wheelrail_time::creep::FastsimForm;
use wheelrail_time::pass::FastsimIteration;
use wheelrail_time::rail::{RailFit, RailFitOptions};

/// The rail fit of the reference track (the contact settings do not enter it).
pub fn reference_fit() -> &'static RailFit {
    static F: OnceLock<RailFit> = OnceLock::new();
    F.get_or_init(|| RailFit::new(&Model::reference(), RailFitOptions::default()).unwrap())
}

/// The deck `m` with `support.damping = "causal"` (damping.md).
pub fn causal(mut m: Model) -> Model {
    m.support.damping = Damping::Causal;
    m
}

/// The rail fit of the causal reference track.
pub fn causal_fit() -> &'static RailFit {
    static F: OnceLock<RailFit> = OnceLock::new();
    F.get_or_init(|| RailFit::new(&causal(Model::reference()), RailFitOptions::default()).unwrap())
}

/// A progress callback that never stops the pass.
pub fn go() -> impl FnMut(f64) -> ControlFlow<()> {
    |_| ControlFlow::Continue(())
}

/// FASTSIM's scheme: the fast one (`Merged` with the `Corrected` iteration, time_domain.md
/// §3.5 h, §4.1) or the default one (`Flat` with the chord iteration, §3.5 g).
pub fn fastsim_scheme(fast: bool) -> (FastsimForm, FastsimIteration) {
    if fast {
        (FastsimForm::Merged, FastsimIteration::Corrected)
    } else {
        (FastsimForm::default(), FastsimIteration::Chord)
    }
}
