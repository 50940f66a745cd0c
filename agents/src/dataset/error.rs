//! Typed errors of dataset collection and loading.
//!
//! Every variant names the file at fault and says how to fix it.

use std::path::{Path, PathBuf};

/// Why a dataset could not be collected, resumed or read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DatasetError {
    /// An operating-system error on a file.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A file is not the `.npy` or manifest it should be.
    #[error(
        "{path}: {reason}; delete it and run `drape collect` with the same flags to rebuild it"
    )]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// A finished shard's file does not have the checksum the manifest recorded.
    #[error(
        "{path}: checksum mismatch (manifest has sha256 {expected}, file has {actual}): the file is corrupt or was changed; delete it and run `drape collect` with the same flags to collect that shard again"
    )]
    Checksum {
        /// The file.
        path: PathBuf,
        /// The recorded sha256.
        expected: String,
        /// The sha256 of the file on disk.
        actual: String,
    },
    /// A shard array has another shape or dtype than the manifest says.
    #[error(
        "{path}: {what} is {actual}, the manifest says {expected}; delete the file and run `drape collect` with the same flags to collect that shard again"
    )]
    Shape {
        /// The file.
        path: PathBuf,
        /// Which property (shape or dtype).
        what: &'static str,
        /// What the manifest expects.
        expected: String,
        /// What the file holds.
        actual: String,
    },
    /// `drape collect` was pointed at a folder that holds a dataset of another configuration.
    #[error(
        "{path} belongs to a dataset collected with other settings ({difference}); use a new --out folder, or repeat the original flags to resume it"
    )]
    ConfigMismatch {
        /// The manifest.
        path: PathBuf,
        /// The first setting that differs, as `name: old vs new`.
        difference: String,
    },
    /// The manifest was written by an incompatible version of the format.
    #[error(
        "{path}: dataset format version {found}, this build reads version {supported}; collect the dataset again"
    )]
    Version {
        /// The manifest.
        path: PathBuf,
        /// Version in the file.
        found: u32,
        /// Version this build reads.
        supported: u32,
    },
    /// The dataset has no finished shard, or lacks some shards.
    #[error("{path}: {reason}")]
    Incomplete {
        /// The dataset folder.
        path: PathBuf,
        /// What is missing and what to run.
        reason: String,
    },
    /// The arguments of a collection are out of range.
    #[error("invalid collection settings: {0}")]
    InvalidConfig(String),
    /// The environment failed.
    #[error("environment error while collecting shard {shard}: {source}")]
    Env {
        /// The shard being collected.
        shard: usize,
        /// The error of the environment.
        source: drape_envs::EnvError,
    },
}

impl DatasetError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        DatasetError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
