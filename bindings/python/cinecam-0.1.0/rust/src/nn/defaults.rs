//! The models compiled into the library, so `*_new_default` needs no file.
//! Only trained weights are embedded (the training pipeline writes them to
//! models/ with `"trained": true`); a file without that mark is refused here,
//! so random weights can never become a default.

use crate::error::{Error, ErrorKind, Result};
use crate::nn::{Generator, Psi};

static PSI: &[u8] = include_bytes!("../../models/psi.safetensors");
static G: &[u8] = include_bytes!("../../models/g.safetensors");

fn untrained(which: &str) -> Error {
    Error::new(ErrorKind::NotAvailable, format!("the embedded {which} model is not marked trained; rebuild after `python -m cinecam_train all` (docs/TRAINING.md)"))
}

/// The shipped ψ.
pub fn default_psi() -> Result<Psi> {
    let psi = Psi::from_bytes(PSI)?;
    if psi.trained() { Ok(psi) } else { Err(untrained("ψ (adjustor)")) }
}

/// The shipped G.
pub fn default_generator() -> Result<Generator> {
    let g = Generator::from_bytes(G)?;
    if g.trained() { Ok(g) } else { Err(untrained("G (generator)")) }
}
