//! Saving and loading a module's weights as a burnpack file, with the errors that name the
//! file: the one implementation behind [`crate::model::LatentModel`]'s and
//! [`crate::vae::VaeWorldModel`]'s `save` and `load`.

use std::path::Path;

use burn::prelude::*;

use crate::error::TransitionError;

/// Writes `module`'s weights to `path`.
pub(crate) fn save<M: Module>(module: &M, path: &Path) -> Result<(), TransitionError> {
    module
        .clone()
        .save_file(path)
        .map_err(|source| TransitionError::Record {
            operation: "saving",
            path: path.display().to_string(),
            source,
        })
}

/// The module `build` makes, with the weights of the file at `path`
/// ([`TransitionError::MissingFile`] when there is none, checked before building;
/// [`TransitionError::Record`] when it holds other weights).
pub(crate) fn load_into<M: Module>(
    build: impl FnOnce() -> Result<M, TransitionError>,
    path: &Path,
) -> Result<M, TransitionError> {
    if !path.exists() {
        return Err(TransitionError::MissingFile(path.display().to_string()));
    }
    build()?
        .try_load_file(path)
        .map_err(|source| TransitionError::Record {
            operation: "loading",
            path: path.display().to_string(),
            source,
        })
}
