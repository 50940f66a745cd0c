//! Typed errors of the environment crate.
//!
//! Every error says what was wrong and what is allowed, so a user can fix the call without
//! reading the source.

use std::path::PathBuf;

/// The error type of every fallible operation in `drape-envs`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EnvError {
    /// `make` was given an id that is not registered.
    #[error("unknown environment id '{id}'; registered ids are: {known}")]
    UnknownEnvId {
        /// The id that was asked for.
        id: String,
        /// Comma-separated list of the registered ids.
        known: String,
    },
    /// An action component is NaN, infinite or outside its bounds.
    #[error(
        "invalid action component {index} ('{name}') = {value}: {reason}; every component must be a finite number in [-1, 1]"
    )]
    InvalidAction {
        /// Position of the offending component in the action vector.
        index: usize,
        /// Name of the component (`u`, `v`, `d`, `dv`, `du`, `dd`).
        name: &'static str,
        /// The rejected value.
        value: f32,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// An action vector of the wrong length.
    #[error("action has {got} components, expected {expected} ([u, v, d, dv, du, dd])")]
    ActionLength {
        /// Number of components given.
        got: usize,
        /// Number of components expected.
        expected: usize,
    },
    /// `step` was called before the first `reset`, or after the episode ended.
    #[error("{0}; call reset() first")]
    NeedsReset(&'static str),
    /// MuJoCo rejected the model.
    #[error("MuJoCo could not load the {scene} scene: {message}")]
    Model {
        /// The scene being built.
        scene: String,
        /// MuJoCo's message.
        message: String,
    },
    /// The dynamics asked for are defined on another MuJoCo line than the one this build
    /// links, so they cannot run here (they would not be the version's dynamics).
    #[error("{what} is defined on {needs}, and this build links {linked}: {hint}")]
    OtherMujoco {
        /// What was asked for, e.g. `drape/SmoothCloth-v5` or `the cloth scene`.
        what: String,
        /// The line its dynamics are defined on.
        needs: crate::mujoco_line::MujocoLine,
        /// The line this build links.
        linked: crate::mujoco_line::MujocoLine,
        /// How to get a binary that runs it.
        hint: &'static str,
    },
    /// A saved state does not fit this environment.
    #[error("state does not fit this environment: {0}")]
    StateMismatch(String),
    /// A configuration value or key is not allowed.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file involved.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// A sub-environment of a vector environment was lost: its step or reset panicked, or the
    /// worker threads stopped.
    #[error(
        "vector env sub-environment {0} was lost (its step panicked or the worker threads stopped); make a new vector env"
    )]
    WorkerLost(usize),
    /// An environment backed by something outside this crate (a real robot, a recording)
    /// failed; the source is that backend's own typed error (downcast it, e.g. to
    /// `drape_sim2real::RealError`), and its message says what to fix.
    #[error("{0}")]
    Backend(#[source] Box<dyn std::error::Error + Send + Sync>),
    /// The environment checker found a violation of the `Env` contract.
    #[error("check_env: {0}")]
    Check(String),
    /// A Python environment driven through the `python` feature raised an exception (its text
    /// and traceback), or its spaces cannot be represented.
    #[cfg(feature = "python")]
    #[error("python: {0}")]
    Python(String),
}

/// Result alias for this crate.
pub type Result<T, E = EnvError> = std::result::Result<T, E>;

impl crate::mujoco_line::MujocoLine {
    /// `Ok` where this build links the line; otherwise [`EnvError::OtherMujoco`], which names
    /// `what` (an id, a scene, a flag) and the build that runs it. Written here, beside the
    /// error, so that `mujoco_line` stays a leaf the error can name.
    pub fn require_linked(self, what: impl Into<String>) -> Result<()> {
        if self.is_linked() {
            return Ok(());
        }
        Err(EnvError::OtherMujoco {
            what: what.into(),
            needs: self,
            linked: Self::linked(),
            hint: self.build_hint(),
        })
    }
}
