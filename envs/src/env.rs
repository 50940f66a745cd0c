//! The `Env` trait (Gymnasium 1.x semantics in Rust) and the two capabilities some envs add:
//! [`StatefulEnv`] (saved states) and [`GoalEnv`] (goals and sub-goals).
//!
//! - `reset(seed)` starts an episode; a `Some(seed)` reseeds the environment's RNG, a
//!   `None` continues its stream (the first reset of an env never seeded draws its seed from the
//!   operating system, as Gymnasium does).
//! - `step(action)` returns a [`Step`]: observation, reward, `terminated` (the task reached a
//!   terminal state: success, failure, divergence) and `truncated` (a time limit: only the
//!   [`TimeLimit`](crate::wrappers::TimeLimit) wrapper sets it).
//! - `info` is a JSON object, so wrappers and tools can add fields and save it as is.
//! - Gymnasium's `reset(options={"state": …})` is [`StatefulEnv::reset_from`].

use crate::env_spec::EnvSpec;
use crate::error::Result;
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

/// A reinforcement-learning environment: episodes of observations, actions and rewards.
///
/// What some environments can do beyond this lives in traits of its own, so that an env that
/// cannot do it does not implement it (a compile-time fact, not a run-time refusal):
/// [`StatefulEnv`] (exact save and restore) and [`GoalEnv`] (goal images and sub-goals).
///
/// ```no_run
/// use drape_envs::{make, EnvConfig, Env, Space};
/// use rand::SeedableRng;
/// let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default())?;
/// let (obs, _info) = env.reset(Some(0))?;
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
    /// What [`Env::render`] returns: a picture of the scene.
    type Frame: Clone + Send;

    /// Starts a new episode.
    fn reset(&mut self, seed: Option<u64>) -> Result<(Self::Obs, Info)>;
    /// Applies one action.
    fn step(&mut self, action: &Self::Act) -> Result<Step<Self::Obs>>;
    /// The observation space.
    fn observation_space(&self) -> Self::ObsSpace;
    /// The action space.
    fn action_space(&self) -> Self::ActSpace;
    /// Renders the current scene as a picture about `size` pixels wide (for people; the
    /// observation itself is rendered at the configured size).
    fn render(&mut self, size: usize) -> Result<Self::Frame>;
    /// The registry entry this env was made from, if any.
    fn spec(&self) -> Option<&EnvSpec> {
        None
    }
    /// Steps taken in the current episode.
    fn elapsed_steps(&self) -> usize;
}

/// An environment whose complete state can be saved and restored bit-exactly: the same
/// actions from a restored state give the same observations.
pub trait StatefulEnv: Env {
    /// A saved state (everything the episode's continuation depends on).
    type State: Clone + Send;

    /// Saves the complete state of the current episode.
    fn get_state(&self) -> Result<Self::State>;
    /// Restores a state saved by [`StatefulEnv::get_state`], in the middle of an episode.
    fn set_state(&mut self, state: &Self::State) -> Result<()>;
    /// Starts an episode from a saved state (Gymnasium's `reset(seed, options={"state": …})`):
    /// like [`Env::reset`] with `seed`, except that the scene, goal and step count come from
    /// `state`.
    fn reset_from(&mut self, seed: Option<u64>, state: &Self::State) -> Result<(Self::Obs, Info)>;
}

/// A goal-conditioned environment: each episode has a goal observation, and a tracking episode
/// has a sequence of sub-goals.
pub trait GoalEnv: Env {
    /// The goal of the current episode (the active sub-goal of a tracking episode), if the
    /// episode has one.
    fn goal(&self) -> Option<&Self::Obs>;
    /// The sub-goal sequence of a tracking episode, in order (the last is the task's target);
    /// empty for short-horizon tasks.
    fn subgoals(&self) -> &[Self::Obs] {
        &[]
    }
    /// Actions per sub-goal of a tracking episode.
    fn stage_budget(&self) -> Option<usize> {
        None
    }
}
