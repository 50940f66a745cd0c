//! Running one episode of an agent on an environment: the loop every caller (tests, the
//! benchmark runner, examples, the real robot) shares, with per-step metrics and traces.

use std::time::Instant;

use drape_envs::{EnvState, Info, Observation, PickPullEnv, SimPickPullEnv};
use serde::{Deserialize, Serialize};

use super::agent::{Agent, EpisodeContext};
use super::error::{AgentError, Result};
use super::trace::{PlanTiming, StepTrace};

/// One step of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepOutcome {
    /// The environment's reward (IoU to the goal active when the action was chosen).
    pub reward: f64,
    /// IoU of the object mask with the task's final goal after the step.
    pub iou: f64,
    /// Ground-truth shape distance to the final goal (simulator only).
    pub shape_distance: Option<f64>,
    /// Whether the pick grasped the object.
    pub grasped: Option<bool>,
    /// Why a robot cell refused the action (it moved nothing): `info["refused"]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refused: Option<String>,
    /// Seconds the environment took.
    pub env_seconds: f64,
    /// Seconds the agent took to decide.
    pub agent_seconds: f64,
    /// The agent's own timing of encoding and planning.
    pub timing: PlanTiming,
    /// The agent's trace of the step.
    pub trace: StepTrace,
}

/// A finished episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeOutcome {
    /// IoU with the final goal at the start.
    pub start_iou: f64,
    /// Shape distance to the final goal at the start.
    pub start_shape_distance: Option<f64>,
    /// Every step.
    pub steps: Vec<StepOutcome>,
    /// IoU with the final goal at the end (the score of the leaderboard).
    pub final_iou: f64,
    /// Shape distance to the final goal at the end.
    pub final_shape_distance: Option<f64>,
    /// The observations, start first, when [`EpisodeOptions::keep_frames`] asked for them.
    #[serde(skip)]
    pub frames: Vec<Observation>,
}

/// How to run an episode.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EpisodeOptions {
    /// Stop after this many actions even if the episode goes on.
    pub max_actions: Option<usize>,
    /// Keep every observation (for rollout pictures).
    pub keep_frames: bool,
}

/// Episode settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct EpisodeSeeds {
    /// Seed of the environment's reset.
    pub env: u64,
    /// Seed of the agent's own draws.
    pub agent: u64,
}

/// Runs one episode on a simulated env: resets `env` with `seeds.env`, tells `agent` the goals,
/// then alternates `act` and `step` until the episode ends (or after `max_actions`, if given).
/// Privileged agents get the simulator's state before every action.
pub fn run_episode<E: SimPickPullEnv + ?Sized>(
    env: &mut E,
    agent: &mut dyn Agent,
    seeds: EpisodeSeeds,
    max_actions: Option<usize>,
) -> Result<EpisodeOutcome> {
    let options = EpisodeOptions {
        max_actions,
        keep_frames: false,
    };
    run_episode_with(env, agent, seeds, &options)
}

/// [`run_episode`] with all options.
pub fn run_episode_with<E: SimPickPullEnv + ?Sized>(
    env: &mut E,
    agent: &mut dyn Agent,
    seeds: EpisodeSeeds,
    options: &EpisodeOptions,
) -> Result<EpisodeOutcome> {
    run_loop(env, agent, seeds, options, |env| Ok(env.get_state()?))
}

/// [`run_episode_with`] for envs that cannot save a state (the real cell, a bag replay): the
/// same loop, but a privileged agent (one that reads the simulator's state) is refused.
pub fn run_stateless_episode_with<E: PickPullEnv + ?Sized>(
    env: &mut E,
    agent: &mut dyn Agent,
    seeds: EpisodeSeeds,
    options: &EpisodeOptions,
) -> Result<EpisodeOutcome> {
    if agent.privileged() {
        return Err(AgentError::Episode {
            agent: agent.name(),
            reason: "it is privileged (it reads the simulator's state) and this environment cannot save one; run it on a simulated env".into(),
        });
    }
    run_loop(env, agent, seeds, options, |_| {
        unreachable!("an unprivileged agent never asks for the state")
    })
}

/// The episode loop; `state_of` is asked for the env's state before each action of a
/// privileged agent.
fn run_loop<E: PickPullEnv + ?Sized>(
    env: &mut E,
    agent: &mut dyn Agent,
    seeds: EpisodeSeeds,
    options: &EpisodeOptions,
    state_of: impl Fn(&E) -> Result<EnvState>,
) -> Result<EpisodeOutcome> {
    let max_actions = options.max_actions;
    let (mut obs, info) = env.reset(Some(seeds.env))?;
    let mut frames = Vec::new();
    if options.keep_frames {
        frames.push(obs.clone());
    }
    let context = context_of(env, seeds.agent)?;
    agent.reset(&context)?;
    let (start_iou, start_shape_distance) = final_metrics(&info);
    let (mut final_iou, mut final_shape_distance) = (start_iou, start_shape_distance);
    let limit = max_actions.unwrap_or(usize::MAX);
    let mut steps = Vec::new();
    while steps.len() < limit {
        let t = Instant::now();
        if agent.privileged() {
            agent.sync_state(&state_of(env)?)?;
        }
        let mut decision = agent.act(&obs)?;
        let agent_seconds = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let step = env.step(&decision.action)?;
        let env_seconds = t.elapsed().as_secs_f64();
        agent.observe(&step.obs, &mut decision.trace)?;
        (final_iou, final_shape_distance) = final_metrics(&step.info);
        steps.push(StepOutcome {
            reward: step.reward,
            iou: final_iou,
            shape_distance: final_shape_distance,
            grasped: step.info.get("grasped").and_then(|v| v.as_bool()),
            refused: step
                .info
                .get("refused")
                .and_then(|v| v.as_str())
                .map(str::to_string),
            env_seconds,
            agent_seconds,
            timing: decision.timing,
            trace: decision.trace,
        });
        obs = step.obs;
        if options.keep_frames {
            frames.push(obs.clone());
        }
        if step.terminated || step.truncated {
            break;
        }
    }
    Ok(EpisodeOutcome {
        start_iou,
        start_shape_distance,
        steps,
        final_iou,
        final_shape_distance,
        frames,
    })
}

/// The context an agent gets for the episode `env` has just started.
pub fn context_of<E: PickPullEnv + ?Sized>(env: &E, seed: u64) -> Result<EpisodeContext> {
    let subgoals = env.subgoals();
    if !subgoals.is_empty() {
        return Ok(EpisodeContext {
            subgoals: subgoals.to_vec(),
            stage_budget: env.stage_budget().unwrap_or(1),
            seed,
        });
    }
    let goal = env.goal().ok_or_else(|| AgentError::Episode {
        agent: "runner".into(),
        reason: "the environment has no goal to plan towards".into(),
    })?;
    let horizon = env.spec().map_or(usize::MAX, |s| s.task.horizon);
    Ok(EpisodeContext::single(goal.clone(), horizon, seed))
}

/// IoU and shape distance with the final goal, from a step's info.
fn final_metrics(info: &Info) -> (f64, Option<f64>) {
    let num = |k: &str| info.get(k).and_then(|v| v.as_f64());
    let iou = num("final_iou").or_else(|| num("iou")).unwrap_or(0.0);
    let shape = num("final_shape_distance").or_else(|| num("shape_distance"));
    (iou, shape)
}
