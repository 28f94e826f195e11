//! Errors, one enum per concern, joined in [`enum@Error`].

use thiserror::Error;

/// A problem in a model description (MJCF text or programmatic construction).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    /// The XML itself could not be parsed.
    #[error("{file}: malformed XML: {message}")]
    Xml { file: String, message: String },
    /// An element, attribute or value outside what the loader supports or accepts.
    #[error("{file}:{line}: <{element}> {message}")]
    Mjcf { file: String, line: u32, element: String, message: String },
    /// A structural problem found while building the model (no file position).
    #[error("invalid model: {0}")]
    Invalid(String),
}

/// A problem with a state, command or option handed to an algorithm.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InputError {
    #[error("{what}: expected length {expected}, got {got}")]
    Dimension { what: String, expected: usize, got: usize },
    #[error("{what}: contains a non-finite value at index {index}")]
    NonFinite { what: String, index: usize },
    #[error("unknown {kind} '{name}'")]
    UnknownName { kind: &'static str, name: String },
    #[error("{0}")]
    Invalid(String),
}

/// A problem with the controller's configuration or with the state handed to it.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ControlError {
    /// A setting outside its documented range.
    #[error("controller setting '{setting}': {message}")]
    Setting { setting: &'static str, message: String },
    /// A task that cannot be built or evaluated as given.
    #[error("task '{task}': {message}")]
    Task { task: String, message: String },
    /// A contact foot that cannot be built as given.
    #[error("contact foot '{foot}': {message}")]
    Foot { foot: String, message: String },
    /// A priority stack that refers to unknown tasks, repeats one, or is empty.
    #[error("priority stack: {0}")]
    Stack(String),
    /// The state, support set or model handed to a step does not fit the controller.
    #[error("control step: {0}")]
    Step(String),
    /// A bad vector in the state (length, non-finite entry, quaternion norm).
    #[error(transparent)]
    Input(#[from] InputError),
    /// A level problem the assembly wrote inconsistently (a defect, not an input).
    #[error("level problem: {0}")]
    Problem(#[from] ProblemError),
}

/// A conic problem whose parts do not fit together: the solver layer's one check
/// of a [`crate::control::solver::Problem`], when it is made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProblemError {
    /// A sparse matrix whose arrays are inconsistent, of the wrong shape, or (P) not upper triangular.
    #[error("{matrix}: {message}")]
    Pattern { matrix: &'static str, message: String },
    /// Values of the wrong length for the pattern.
    #[error("{what}: expected {expected} values, got {got}")]
    Length { what: &'static str, expected: usize, got: usize },
    /// Cones that do not cover exactly the rows of A.
    #[error("the cones cover {covered} rows, A has {rows}")]
    Cones { covered: usize, rows: usize },
}

/// A problem a solver backend does not take (the dense method and equality rows);
/// the fallback chain leaves such a problem to Clarabel.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[error("{backend}: {reason}")]
pub struct UnsupportedProblem {
    pub backend: &'static str,
    pub reason: String,
}

/// A problem in the simulator: its settings or terrain, a command or state handed
/// to it, or a step that would have blown up.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// A setting outside its documented range, or contact points the model lacks.
    #[error("simulator settings: {0}")]
    Settings(String),
    /// A terrain with a non-finite number, an empty footprint or a bad height field.
    #[error("terrain: {0}")]
    Terrain(String),
    /// A bad command or state (length, non-finite entry, quaternion norm, unknown body).
    #[error(transparent)]
    Input(#[from] InputError),
    /// More simultaneous pushes than the fixed buffer holds.
    #[error("at most {max} pushes can act at once; wait for one to end or clear them")]
    TooManyPushes { max: usize },
    /// The step would have produced a non-finite or runaway state; the state was kept.
    #[error("the simulation blew up at t = {time} s: {reason} (entry {index} = {value}); reset or set a new state")]
    BlewUp { time: f64, reason: &'static str, index: usize, value: f64 },
}

/// Any error of this crate.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Control(#[from] ControlError),
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Problem(#[from] ProblemError),
    #[error(transparent)]
    Unsupported(#[from] UnsupportedProblem),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Checks a slice's length and that every entry is finite.
pub fn check_vector(what: &str, values: &[f64], expected: usize) -> Result<(), InputError> {
    if values.len() != expected {
        return Err(InputError::Dimension { what: what.to_string(), expected, got: values.len() });
    }
    if let Some(index) = values.iter().position(|x| !x.is_finite()) {
        return Err(InputError::NonFinite { what: what.to_string(), index });
    }
    Ok(())
}
