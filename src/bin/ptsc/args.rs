//! Parsing the library's named choices (`ptsc::names::Named`: formulation,
//! solver, terrain, behavior, ...) as command-line values: the possible values
//! are the library's names, so the CLI has no enums of its own to keep in step.

use clap::builder::{PossibleValuesParser, TypedValueParser};
use ptsc::names::Named;

/// A value parser for `T`: `--help` lists `T::NAMES`, anything else is refused by clap.
pub fn named<T: Named + Clone + Send + Sync>() -> impl TypedValueParser<Value = T> {
    // The name was checked against T::NAMES by the PossibleValuesParser.
    PossibleValuesParser::new(T::NAMES.iter().copied()).map(|s| T::from_name(&s).expect("one of T::NAMES"))
}
