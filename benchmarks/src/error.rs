//! Typed errors of the benchmark.

use std::path::PathBuf;

/// Why a benchmark run or a leaderboard failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BenchError {
    /// An agent could not be built or failed during a trial.
    #[error(transparent)]
    Agent(#[from] drape_agents::control::AgentError),
    /// An environment could not be made.
    #[error(transparent)]
    Env(#[from] drape_envs::EnvError),
    /// The oracle's reference episode for a tracking task could not be made.
    #[error(transparent)]
    Oracle(#[from] drape_oracle::OracleError),
    /// A name on the command line is not known (agent spec, suite, shard).
    #[error("{0}")]
    Usage(String),
    /// A results file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A results file holds a line that is not a trial record of this format.
    #[error("{path} line {line}: {reason}")]
    Record {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

impl BenchError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }
}

/// Results of the benchmark.
pub type Result<T, E = BenchError> = std::result::Result<T, E>;
