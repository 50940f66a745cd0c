//! The [`Agent`] trait: what every controller — learned, scripted, random or privileged —
//! implements so the runner, the benchmark and the real robot can drive it the same way.

use drape_envs::{EnvState, Observation, PickPull};
use serde_json::Value;

use super::error::Result;
use super::trace::{PlanTiming, StepTrace};

/// What an agent is told at the start of an episode.
#[derive(Debug, Clone)]
pub struct EpisodeContext {
    /// The sub-goal sequence: one goal for short-horizon tasks, M sub-goals for tracking tasks.
    pub subgoals: Vec<Observation>,
    /// Actions per sub-goal: the horizon of a short-horizon task, the stage budget of a
    /// tracking task.
    pub stage_budget: usize,
    /// Seed of the agent's own random draws (candidate sampling), so episodes replay exactly.
    pub seed: u64,
}

impl EpisodeContext {
    /// A short-horizon episode: one goal, `horizon` actions.
    pub fn single(goal: Observation, horizon: usize, seed: u64) -> Self {
        Self {
            subgoals: vec![goal],
            stage_budget: horizon,
            seed,
        }
    }

    /// The sub-goal active after `step` actions (the last one once the budget runs out).
    pub fn stage(&self, step: usize) -> usize {
        drape_envs::tasks::tracking::stage_of(step, self.stage_budget, self.subgoals.len())
    }
}

/// A decision: the action and the reasoning behind it.
#[derive(Debug, Clone)]
pub struct Decision {
    /// The action to carry out.
    pub action: PickPull,
    /// What the agent saw and predicted.
    pub trace: StepTrace,
    /// How long encoding and planning took.
    pub timing: PlanTiming,
}

impl Decision {
    /// A decision with a trace that records only the action (for agents without a model).
    pub fn plain(action: PickPull, step: usize, stage: usize) -> Self {
        Self {
            action,
            trace: StepTrace {
                step,
                stage,
                action: action.0,
                ..Default::default()
            },
            timing: PlanTiming::default(),
        }
    }
}

/// A controller for the manipulation environments (observation: RGB-D + mask; action:
/// [`PickPull`]). Agents see only observations and goals — never the simulator — unless they
/// say they are [`privileged`](Agent::privileged), in which case the runner hands them the
/// true simulator state before every action (only possible in simulation).
///
/// A minimal agent:
///
/// ```
/// use drape_agents::control::{Agent, Decision, EpisodeContext, Result};
/// use drape_envs::{Observation, PickPull};
///
/// /// Always pulls the object's top-left pixel a little to the right.
/// struct NudgeRight;
///
/// impl Agent for NudgeRight {
///     fn name(&self) -> String { "nudge-right".into() }
///     fn config(&self) -> serde_json::Value { serde_json::json!({}) }
///     fn reset(&mut self, _episode: &EpisodeContext) -> Result<()> { Ok(()) }
///     fn act(&mut self, obs: &Observation) -> Result<Decision> {
///         let (row, col) = obs.mask.indexed_iter().find(|(_, m)| **m != 0).map(|(ix, _)| ix).unwrap_or((0, 0));
///         let (u, v) = PickPull::normalised_pixel(col, row, obs.width(), obs.height());
///         let action = PickPull::new(u, v, -1.0, 0.0, 0.5, 0.0);
///         Ok(Decision::plain(action, 0, 0))
///     }
/// }
/// ```
pub trait Agent: Send {
    /// A short name for tables, e.g. `mpc-k8`.
    fn name(&self) -> String;

    /// Every setting that changes the agent's behaviour, for result records.
    fn config(&self) -> Value;

    /// Starts an episode.
    fn reset(&mut self, episode: &EpisodeContext) -> Result<()>;

    /// Chooses the next action on `obs`.
    fn act(&mut self, obs: &Observation) -> Result<Decision>;

    /// Sees the outcome of the last action (`next` is the observation after it, the one the
    /// next [`Agent::act`] gets) and may complete that step's trace, e.g. with the actual
    /// next latent.
    fn observe(&mut self, _next: &Observation, _trace: &mut StepTrace) -> Result<()> {
        Ok(())
    }

    /// Whether the agent needs the simulator's true state ([`Agent::sync_state`]); such agents
    /// cannot run on a real robot and are named as privileged in results.
    fn privileged(&self) -> bool {
        false
    }

    /// Receives the simulator's state before [`Agent::act`] (privileged agents only).
    fn sync_state(&mut self, _state: &EnvState) -> Result<()> {
        Ok(())
    }
}

impl Agent for Box<dyn Agent> {
    fn name(&self) -> String {
        (**self).name()
    }
    fn config(&self) -> Value {
        (**self).config()
    }
    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
        (**self).reset(episode)
    }
    fn act(&mut self, obs: &Observation) -> Result<Decision> {
        (**self).act(obs)
    }
    fn observe(&mut self, next: &Observation, trace: &mut StepTrace) -> Result<()> {
        (**self).observe(next, trace)
    }
    fn privileged(&self) -> bool {
        (**self).privileged()
    }
    fn sync_state(&mut self, state: &EnvState) -> Result<()> {
        (**self).sync_state(state)
    }
}
