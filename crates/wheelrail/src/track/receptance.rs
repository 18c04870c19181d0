//! The receptance matrix at the railhead reference point and at a contact offset y_C (`docs/model/track.md` §4).
