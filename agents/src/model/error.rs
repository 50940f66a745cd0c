//! Typed errors of the models.

use std::path::PathBuf;

/// Why a model could not be built, saved or loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// Settings out of range.
    #[error("invalid model settings: {0}")]
    Config(String),
    /// A weights file could not be written or read.
    #[error("{path}: {reason}")]
    Record {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
}
