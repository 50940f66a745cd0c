//! Typed errors of the agents.

use crate::train::TrainError;

/// Why an agent could not be built, reset or asked for an action.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AgentError {
    /// A model checkpoint could not be loaded.
    #[error(transparent)]
    Model(#[from] TrainError),
    /// The environment refused something (a privileged agent's simulator, or an episode run).
    #[error(transparent)]
    Env(#[from] drape_envs::EnvError),
    /// The oracle lost track of the object.
    #[error(transparent)]
    Oracle(#[from] drape_oracle::OracleError),
    /// The agent's settings are invalid.
    #[error("invalid agent settings: {0}")]
    Config(String),
    /// `act` was called before `reset`, or after the episode's last stage.
    #[error("{agent}: {reason}")]
    Episode {
        /// The agent's name.
        agent: String,
        /// What went wrong and what to call first.
        reason: String,
    },
    /// An observation does not fit the model (size or missing goal).
    #[error("{agent}: observation does not fit: {reason}")]
    Observation {
        /// The agent's name.
        agent: String,
        /// What was expected and what came.
        reason: String,
    },
}

/// Results of the agents.
pub type Result<T, E = AgentError> = std::result::Result<T, E>;
