//! Demonstrations (thesis Algorithm 3): run the task's state machine in the simulator, record
//! the observation after each stage, and turn the recording into the sub-goals and start state
//! of a tracking episode.
//!
//! Reverse tasks start from the target configuration and undo it; the sub-goals are the
//! recorded observations reversed (the last is the target) and the episode starts where the
//! oracle ended. Forward tasks start from the episode's start and the recording, in order, is
//! the sub-goal sequence.
//!
//! A demonstration's seed draws the target configuration's placement (a shift of up to
//! ±[`MAX_SHIFT`] m and a turn of up to ±[`MAX_TURN_DEG`]°) and, with domain randomisation, the
//! episode's domain.

use drape_envs::camera::Vec3;
use drape_envs::scenes::Dynamics;
use drape_envs::tasks::{Direction, Goal, Start, TaskSpec, Tracking, TrackingTask};
use drape_envs::{Env, EnvConfig, EnvState, ManipulationEnv, Observation};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{OracleError, Result};
use crate::keypoints::{Keypoint, cloth_corners, rope_endpoints};
use crate::machine::{Decision, OracleAction, StateMachine};
use drape_envs::StatefulEnv;

/// Largest shift of the target configuration (metres per axis).
pub const MAX_SHIFT: f64 = 0.02;
/// Largest turn of the target configuration (degrees).
pub const MAX_TURN_DEG: f64 = 15.0;
/// Version of the demonstration format and generator.
pub const FORMAT_VERSION: u32 = 1;

/// Where a demonstration came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DemoMeta {
    /// Demonstration format version ([`FORMAT_VERSION`]).
    pub format_version: u32,
    /// The tracking task.
    pub task: TrackingTask,
    /// The env id the demonstration is for.
    pub env_id: String,
    /// The seed it was made with.
    pub seed: u64,
    /// The environment configuration.
    pub config: EnvConfig,
    /// Reverse (Algorithm 3) or forward recording.
    pub direction: Direction,
    /// Number of sub-goals.
    pub stages: usize,
    /// Actions per sub-goal.
    pub budget: usize,
    /// Placement of the target (reverse) or start (forward) configuration: shift (m).
    pub shift: [f64; 2],
    /// ... and turn (radians).
    pub turn: f64,
    /// Version of drape that made it.
    pub drape_version: String,
    /// MuJoCo version it was simulated with.
    pub mujoco_version: String,
}

/// A demonstration: the start state of a tracking episode (sub-goals inside), the observations
/// in the order the oracle recorded them, its actions and the keypoints it saw.
#[derive(Debug, Clone, PartialEq)]
pub struct Demonstration {
    /// Provenance.
    pub meta: DemoMeta,
    /// The state a tracking episode starts from; its `tracking` holds the sub-goals.
    pub start: EnvState,
    /// The observation the episode starts from.
    pub start_obs: Observation,
    /// Observations in recording order: before the first stage and after each stage (M + 1).
    pub recorded: Vec<Observation>,
    /// Ground-truth vertex positions of each recorded observation (for checks only).
    pub recorded_vertices: Vec<Vec<Vec3>>,
    /// The oracle's actions, in order.
    pub actions: Vec<OracleAction>,
    /// Keypoints detected on each recorded observation (cloth: 4 corners, rope: 2 ends).
    pub keypoints: Vec<Vec<Keypoint>>,
}

impl Demonstration {
    /// The sub-goals, in the order a controller must reach them.
    pub fn subgoals(&self) -> &[Observation] {
        &self
            .start
            .tracking
            .as_ref()
            .expect("a demonstration's start carries its sub-goals")
            .subgoals
    }
}

/// The keypoints the oracle uses for `task`, detected on `obs`.
pub fn detect(task: TrackingTask, obs: &Observation) -> Vec<Keypoint> {
    match task.scene() {
        drape_envs::scenes::SceneKind::Rope => rope_endpoints(obs).map(Vec::from),
        drape_envs::scenes::SceneKind::Cloth => cloth_corners(obs).map(Vec::from),
    }
    .unwrap_or_default()
}

/// The environment demonstrations of `task` are simulated in (the task's scene on `dynamics`,
/// plain resets).
pub fn demo_env(
    task: TrackingTask,
    dynamics: Dynamics,
    config: &EnvConfig,
) -> Result<ManipulationEnv> {
    let spec = TaskSpec {
        start: Start::Flat,
        goal: Goal::Flat,
        ..TaskSpec::tracking(task).with_dynamics(dynamics)
    };
    Ok(ManipulationEnv::new(spec, config.clone())?)
}

/// Makes the demonstration of `task` on `dynamics` for `seed`.
pub fn generate(
    task: TrackingTask,
    dynamics: Dynamics,
    seed: u64,
    config: &EnvConfig,
) -> Result<Demonstration> {
    let mut env = demo_env(task, dynamics, config)?;
    generate_in(&mut env, task, seed, config)
}

/// [`generate`] in an environment made by [`demo_env`] (reused across demonstrations).
pub fn generate_in(
    env: &mut ManipulationEnv,
    task: TrackingTask,
    seed: u64,
    config: &EnvConfig,
) -> Result<Demonstration> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let shift = [
        rng.random_range(-MAX_SHIFT..=MAX_SHIFT),
        rng.random_range(-MAX_SHIFT..=MAX_SHIFT),
    ];
    let turn = rng.random_range(-MAX_TURN_DEG..=MAX_TURN_DEG).to_radians();
    let mut obs = env.reset_placed(seed, shift, turn)?;
    let first_state = env.get_state()?;
    let size = config.image_size;
    let mut machine = StateMachine::new(task, env.scene(), size);
    let mut recorded = vec![obs.clone()];
    let mut recorded_vertices = vec![env.vertices()];
    let mut actions = Vec::new();
    loop {
        match machine.next(&obs)? {
            Decision::Act(a) => {
                let step = env.step(&a.action)?;
                if step.info.get("diverged").is_some_and(|d| d == true) {
                    return Err(OracleError::Diverged {
                        task: task.name().into(),
                        seed,
                        reason: step.info["divergence"].as_str().unwrap_or("").into(),
                    });
                }
                obs = step.obs;
                actions.push(a);
            }
            Decision::StageDone(_) => {
                recorded.push(obs.clone());
                recorded_vertices.push(env.vertices());
            }
            Decision::Finished => break,
        }
    }
    let keypoints = recorded.iter().map(|o| detect(task, o)).collect();
    let budget = task.budget();
    let (mut start, start_obs, subgoals, subgoal_vertices) = match task.direction() {
        Direction::Reverse => {
            let mut s = recorded[..recorded.len() - 1].to_vec();
            let mut v = recorded_vertices[..recorded.len() - 1].to_vec();
            s.reverse();
            v.reverse();
            (env.get_state()?, obs.clone(), s, v)
        }
        Direction::Forward => (
            first_state,
            recorded[0].clone(),
            recorded[1..].to_vec(),
            recorded_vertices[1..].to_vec(),
        ),
    };
    start.goal = subgoals.last().expect("a plan has stages").clone();
    start.goal_vertices = subgoal_vertices.last().expect("a plan has stages").clone();
    start.elapsed_steps = 0;
    start.tracking = Some(Tracking {
        subgoals,
        subgoal_vertices,
        budget,
    });
    Ok(Demonstration {
        meta: DemoMeta {
            format_version: FORMAT_VERSION,
            task,
            env_id: task.id_at(env.task().dynamics),
            seed,
            config: config.clone(),
            direction: task.direction(),
            stages: task.stages(),
            budget,
            shift,
            turn,
            drape_version: env!("CARGO_PKG_VERSION").into(),
            mujoco_version: drape_envs::physics::MUJOCO_VERSION.into(),
        },
        start,
        start_obs,
        recorded,
        recorded_vertices,
        actions,
        keypoints,
    })
}
