//! The `Env` trait: Gymnasium 1.x semantics in Rust.
//!
//! - `reset(seed, options)` starts an episode; a `Some(seed)` reseeds the environment's RNG, a
//!   `None` continues its stream (the first reset of an env never seeded draws its seed from the
//!   operating system, as Gymnasium does).
//! - `step(action)` returns a [`Step`]: observation, reward, `terminated` (the task reached a
//!   terminal state: success, failure, divergence) and `truncated` (a time limit: only the
//!   [`TimeLimit`](crate::wrappers::TimeLimit) wrapper sets it).
//! - `info` is a JSON object, so wrappers and tools can add fields and save it as is.

use serde::{Deserialize, Serialize};

use crate::error::{EnvError, Result};
use crate::registry::EnvSpec;
use crate::space::Space;

/// Per-reset and per-step diagnostic values.
pub type Info = serde_json::Map<String, serde_json::Value>;

/// The result of one `step`.
#[derive(Debug, Clone, PartialEq)]
pub struct Step<O> {
    /// Observation after the action.
    pub obs: O,
    /// Reward for the transition.
    pub reward: f64,
    /// Whether the episode reached a terminal state of the task.
    pub terminated: bool,
    /// Whether the episode was cut by a time limit.
    pub truncated: bool,
    /// Diagnostics.
    pub info: Info,
}

impl<O> Step<O> {
    /// Whether the episode is over (terminated or truncated).
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// Options of a reset (Gymnasium's `options` dict, typed).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResetOptions {
    /// Start the episode from this saved state instead of drawing a new one.
    #[serde(default)]
    pub state: Option<crate::manipulation::EnvState>,
}

/// A reinforcement-learning environment.
///
/// ```no_run
/// use drape_envs::{make, EnvConfig, Env, Space};
/// use rand::SeedableRng;
/// let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default())?;
/// let (obs, _info) = env.reset(Some(0), None)?;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
/// loop {
///     let action = env.action_space().sample(&mut rng);
///     let step = env.step(&action)?;
///     if step.done() { break; }
/// }
/// # Ok::<(), drape_envs::EnvError>(())
/// ```
pub trait Env: Send {
    /// What an observation is.
    type Obs: Clone + Send;
    /// What an action is.
    type Act: Clone + Send;
    /// The space of observations.
    type ObsSpace: Space<Self::Obs>;
    /// The space of actions.
    type ActSpace: Space<Self::Act>;

    /// Starts a new episode.
    fn reset(
        &mut self,
        seed: Option<u64>,
        options: Option<&ResetOptions>,
    ) -> Result<(Self::Obs, Info)>;
    /// Applies one action.
    fn step(&mut self, action: &Self::Act) -> Result<Step<Self::Obs>>;
    /// The observation space.
    fn observation_space(&self) -> Self::ObsSpace;
    /// The action space.
    fn action_space(&self) -> Self::ActSpace;
    /// Renders the current state as an RGB-D frame of `size`×`size` pixels (for pictures; the
    /// observation itself is rendered at the configured size).
    fn render(&mut self, size: usize) -> Result<Self::Obs>;
    /// The goal of the current episode, if the task has one.
    fn goal(&self) -> Option<&Self::Obs> {
        None
    }
    /// The sub-goal sequence of a tracking episode, in order (the last is the task's target);
    /// empty for short-horizon tasks. [`Env::goal`] is the active one.
    fn subgoals(&self) -> &[Self::Obs] {
        &[]
    }
    /// Actions per sub-goal of a tracking episode.
    fn stage_budget(&self) -> Option<usize> {
        None
    }
    /// The registry entry this env was made from, if any.
    fn spec(&self) -> Option<&EnvSpec> {
        None
    }
    /// Saves the complete state of the current episode.
    fn get_state(&self) -> Result<crate::manipulation::EnvState> {
        Err(EnvError::StateMismatch(
            "this environment cannot save its state".into(),
        ))
    }
    /// Restores a state saved by [`Env::get_state`].
    fn set_state(&mut self, _state: &crate::manipulation::EnvState) -> Result<()> {
        Err(EnvError::StateMismatch(
            "this environment cannot restore a state".into(),
        ))
    }
    /// Steps taken in the current episode.
    fn elapsed_steps(&self) -> usize;
}
