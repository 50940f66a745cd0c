//! Typed errors of training and evaluation.

use std::path::PathBuf;

use crate::dataset::DatasetError;
use crate::model::ModelError;

/// Why training or evaluation failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrainError {
    /// The dataset could not be read.
    #[error(transparent)]
    Dataset(#[from] DatasetError),
    /// The model settings are invalid or its weights could not be saved or loaded.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An operating-system error on a file of the checkpoint folder.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A checkpoint file is missing or unreadable.
    #[error("{path}: {reason}")]
    Checkpoint {
        /// The file.
        path: PathBuf,
        /// What is wrong and how to fix it.
        reason: String,
    },
    /// `drape train --out DIR` found a checkpoint of other settings or another dataset.
    #[error(
        "{path} holds a run with other settings ({difference}); use a new --out folder, or repeat the original flags to resume"
    )]
    ConfigMismatch {
        /// The checkpoint's config file.
        path: PathBuf,
        /// What differs.
        difference: String,
    },
    /// Settings out of range (batch size, steps, device).
    #[error("invalid training settings: {0}")]
    Config(String),
    /// The curves could not be plotted.
    #[error("plotting {path}: {reason}")]
    Plot {
        /// The picture.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
}

impl TrainError {
    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        TrainError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
