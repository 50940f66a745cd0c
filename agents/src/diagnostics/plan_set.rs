//! A plan set: states of a task, each with candidate pulls simulated from the exact state.

use drape_envs::metrics::iou;
use drape_envs::{Env, EnvConfig, GoalEnv, Observation, StatefulEnv};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::Progress;
use crate::control::{AgentError, MaskPicks, Result};

/// What a plan set is made of.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanSetConfig {
    /// A short-horizon task id, e.g. `drape/SmoothCloth-v0` (its goal: the flat cloth) or
    /// `drape/RandomCloth-v0` (its goal: another random configuration).
    pub task: String,
    /// States to plan from.
    pub states: usize,
    /// Candidate pulls per state, drawn as the planners draw them (a pick on the object mask,
    /// a uniform pull).
    pub candidates: usize,
    /// Seed of the states (state i is the reset of seed `seed + i` followed by `i % 3` random
    /// pulls, so the set holds starts and a little later states) and of the candidates.
    pub seed: u64,
}

/// One state with its candidates and their simulated outcomes.
#[derive(Debug, Clone)]
pub struct PlanState {
    /// The observation planning starts from.
    pub obs: Observation,
    /// The task's goal for this episode.
    pub goal: Observation,
    /// IoU of `obs` to the goal.
    pub start_iou: f64,
    /// The candidate actions.
    pub actions: Vec<[f32; 6]>,
    /// What each candidate did, simulated from the exact saved state.
    pub outcomes: Vec<Observation>,
    /// IoU of each outcome to the goal.
    pub outcome_iou: Vec<f64>,
}

/// States of one task with simulated candidates (see the module docs).
#[derive(Debug, Clone)]
pub struct PlanSet {
    /// How it was made.
    pub config: PlanSetConfig,
    /// The states.
    pub states: Vec<PlanState>,
}

impl PlanSet {
    /// Simulates a plan set with envs made with `env_config` (its image size must be the
    /// models'). Reports one unit of `progress` per simulated pull.
    pub fn simulate(
        config: &PlanSetConfig,
        env_config: &EnvConfig,
        progress: &dyn Progress,
    ) -> Result<Self> {
        let spec = drape_envs::registry::spec(&config.task)?;
        if spec.task.tracking.is_some() {
            let short: Vec<String> = drape_envs::registry()
                .into_iter()
                .filter(|s| s.task.tracking.is_none())
                .map(|s| s.id)
                .collect();
            return Err(AgentError::Config(format!(
                "planning diagnostics plan towards one goal; {} is a tracking task. Use a short task: {}",
                config.task,
                short.join(", ")
            )));
        }
        if config.states == 0 || config.candidates < 2 {
            return Err(AgentError::Config(format!(
                "a plan set needs at least 1 state and 2 candidates per state (got {} and {}); the diagnostics rank candidates, M ≥ 32 is the usual",
                config.states, config.candidates
            )));
        }
        let mut env = drape_envs::make(&config.task, env_config)?;
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed ^ 0x9_1A55);
        progress.start((config.states * config.candidates) as u64, "pulls");
        let mut states = Vec::with_capacity(config.states);
        let mut seed = config.seed;
        let mut attempts = 0;
        while states.len() < config.states {
            attempts += 1;
            if attempts > 4 * config.states + 8 {
                return Err(AgentError::Config(format!(
                    "{}: too many starts left the view before planning; try another --plan-seed",
                    config.task
                )));
            }
            let walk = states.len() % 3;
            seed += 1;
            let Some(state) = simulate_state(
                &mut env,
                seed - 1,
                walk,
                config.candidates,
                &mut rng,
                progress,
            )?
            else {
                continue;
            };
            states.push(state);
        }
        progress.finish();
        Ok(Self {
            config: config.clone(),
            states,
        })
    }
}

/// One plan state from the reset of `seed` and `walk` random pulls; `None` if the object left
/// the view on the way.
fn simulate_state(
    env: &mut drape_envs::SimEnv,
    seed: u64,
    walk: usize,
    candidates: usize,
    rng: &mut ChaCha8Rng,
    progress: &dyn Progress,
) -> Result<Option<PlanState>> {
    let (mut obs, _) = env.reset(Some(seed))?;
    for _ in 0..walk {
        let step = env.step(&MaskPicks::new(&obs).sample_action(rng))?;
        if step.done() {
            return Ok(None);
        }
        obs = step.obs;
    }
    let goal = env
        .goal()
        .cloned()
        .expect("a short task's env has a goal after reset");
    let state = env.get_state()?;
    let picks = MaskPicks::new(&obs);
    let mut actions = Vec::with_capacity(candidates);
    let mut outcomes = Vec::with_capacity(candidates);
    let mut outcome_iou = Vec::with_capacity(candidates);
    let mut diverged = 0;
    while actions.len() < candidates {
        let action = picks.sample_action(rng);
        env.set_state(&state)?;
        let step = env.step(&action)?;
        if step.info.get("diverged").is_some_and(|d| d == true) {
            // not physics: draw another candidate (bounded)
            diverged += 1;
            if diverged > candidates {
                return Ok(None);
            }
            continue;
        }
        outcome_iou.push(iou(&step.obs.mask, &goal.mask));
        actions.push(action.0);
        outcomes.push(step.obs);
        progress.advance(1);
    }
    Ok(Some(PlanState {
        start_iou: iou(&obs.mask, &goal.mask),
        obs,
        goal,
        actions,
        outcomes,
        outcome_iou,
    }))
}
