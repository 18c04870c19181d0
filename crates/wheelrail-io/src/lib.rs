//! Input decks and writers for wheelrail.
#![deny(missing_docs)]
