//! Scratch kept by the shared model handles, so their calls allocate nothing once warm.
//!
//! A ψ or G handle may be used by several threads at once, so it keeps a small pool rather
//! than one workspace: a call takes one (making one only when every one is in use by another
//! thread), runs, and gives it back. After each concurrent thread's first call of a given size
//! the pool holds enough, and a call allocates nothing.

use std::sync::{Mutex, PoisonError};

use crate::nn::generator::GeneratorWorkspace;
use crate::nn::psi::PsiWorkspace;
use crate::placement::Placement;
use crate::pose::Pose;

#[derive(Debug, Default)]
pub(super) struct Pool<T>(Mutex<Vec<T>>);

impl<T: Default> Pool<T> {
    /// Runs `f` with a workspace of the pool. A panic in `f` drops that workspace (the next
    /// call makes a new one) and leaves the pool usable.
    pub(super) fn with<R>(&self, f: impl FnOnce(&mut T) -> R) -> R {
        let mut scratch = self.0.lock().unwrap_or_else(PoisonError::into_inner).pop().unwrap_or_default();
        let result = f(&mut scratch);
        self.0.lock().unwrap_or_else(PoisonError::into_inner).push(scratch);
        result
    }
}

/// One G call's buffers: the poses read from the caller's floats, the start cameras and the
/// output cameras, besides the network's own workspace.
#[derive(Debug, Default)]
pub(super) struct GenerateScratch {
    pub(super) network: GeneratorWorkspace,
    pub(super) poses: Vec<Pose>,
    pub(super) starts: Vec<Placement>,
    pub(super) cameras: Vec<Placement>,
    /// A per-frame emotion curve's storage, lent to `Emotion::PerFrame` for the call.
    pub(super) curve: Vec<f32>,
}

/// One ψ call's buffers.
#[derive(Debug, Default)]
pub(super) struct AdjustScratch {
    pub(super) network: PsiWorkspace,
    pub(super) poses: Vec<Pose>,
    pub(super) cameras: Vec<Placement>,
    pub(super) adjusted: Vec<Placement>,
}
