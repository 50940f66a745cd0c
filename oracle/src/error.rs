//! Errors of the oracle and of demonstration files.

use std::path::PathBuf;

/// What can go wrong.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OracleError {
    /// The environment failed.
    #[error(transparent)]
    Env(#[from] drape_envs::EnvError),
    /// A keypoint the plan needs was not found.
    #[error("oracle for {task}, stage {stage}: {reason}")]
    Detection {
        /// Task name.
        task: String,
        /// Stage (0-based).
        stage: usize,
        /// What was missing.
        reason: String,
    },
    /// The simulation blew up during a demonstration (it is not physics and is not kept).
    #[error(
        "oracle for {task}, seed {seed}: the simulation diverged ({reason}); try another seed, and report it with the task and seed"
    )]
    Diverged {
        /// Task name.
        task: String,
        /// The demonstration's seed.
        seed: u64,
        /// What MuJoCo reported.
        reason: String,
    },
    /// The id names no tracking task.
    #[error("'{0}' is not a tracking task; use one of {known}", known = known_tasks())]
    UnknownTask(String),
    /// Demonstrations were made for another env id than the one being built.
    #[error(
        "{}: these demonstrations were made for {found}, not {id}; make them for {id} with `drape oracle generate --task {id} --out DIR`",
        .dir.display()
    )]
    WrongDemonstrations {
        /// The id being built.
        id: String,
        /// The demonstration folder.
        dir: PathBuf,
        /// The id one of its demonstrations was made for.
        found: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A demonstration file is malformed, corrupt or does not fit the rest of the demonstration.
    #[error("{path}: {reason}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong and how to fix it.
        reason: String,
    },
}

fn known_tasks() -> String {
    drape_envs::tasks::TrackingTask::ALL
        .iter()
        .map(|t| t.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Result of the oracle.
pub type Result<T> = std::result::Result<T, OracleError>;
