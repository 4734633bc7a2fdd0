//! The models compiled into the library, so `*_new_default` needs no file.
//! Only trained weights are ever embedded (never random ones): until the
//! training pipeline has shipped a model, the default is absent and the C
//! ABI says so with `CINECAM_STATUS_NOT_AVAILABLE`.

use crate::error::{Error, ErrorKind, Result};
use crate::nn::{Generator, Psi};

fn not_embedded(which: &str) -> Error {
    Error::new(
        ErrorKind::NotAvailable,
        format!("no trained {which} model is embedded in this build yet; load one from a file (see docs/TRAINING.md)"),
    )
}

pub fn default_psi() -> Result<Psi> {
    Err(not_embedded("ψ (adjustor)"))
}

pub fn default_generator() -> Result<Generator> {
    Err(not_embedded("G (generator)"))
}
