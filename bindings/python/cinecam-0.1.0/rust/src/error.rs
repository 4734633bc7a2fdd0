//! Errors as values: every fallible core function returns [`Error`], which the
//! C layer turns into a status code plus a message that names the place.

use std::fmt;

/// What went wrong, coarse enough to map one-to-one onto a C status code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// A value is out of its documented range (E <= 0, focal length 0, ...).
    InvalidArgument,
    /// A buffer or array has the wrong number of elements.
    InvalidLength,
    /// NaN or infinity where a finite number is required.
    NonFinite,
    /// Malformed JSON or a value of the wrong type in a scene or mapping file.
    Parse,
    /// No joint of the actor projects into the frame, so there is nothing to compose.
    NoJointOnFrame,
    /// The operation exists but is not available in this build (for example no trained model).
    NotAvailable,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Error {
    pub kind: ErrorKind,
    pub message: String,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error { kind, message: message.into() }
    }
    pub fn invalid(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::InvalidArgument, message)
    }
    pub fn length(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::InvalidLength, message)
    }
    pub fn parse(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Parse, message)
    }
    /// Prefixes the message with the place it happened, e.g. `scene.json: `.
    pub fn context(mut self, place: impl fmt::Display) -> Self {
        self.message = format!("{place}: {}", self.message);
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// Fails with [`ErrorKind::NonFinite`] naming `place` if `value` is NaN or infinite.
pub fn require_finite(value: f32, place: impl FnOnce() -> String) -> Result<f32> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::new(
            ErrorKind::NonFinite,
            format!("{} is {value}; expected a finite number", place()),
        ))
    }
}
