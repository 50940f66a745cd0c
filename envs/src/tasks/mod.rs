//! Tasks: how an episode starts, what its goal is, and how long it lasts.
//!
//! The short-horizon tasks of the thesis are all "reach a goal shape from a start shape" and
//! differ only in where start and goal come from, so one [`TaskSpec`] describes them all.

pub mod initial;
pub mod tracking;

use serde::{Deserialize, Serialize};

use crate::scenes::{Dynamics, SceneKind, SceneSpec};
pub use tracking::{Direction, Tracking, TrackingTask};

/// Where the start configuration comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Start {
    /// The flat object at rest (the rope straight along x, the cloth smooth and centred).
    Flat,
    /// A random perturbation of the flat object, drawn from the episode RNG.
    Random,
    /// The perturbation drawn from this fixed seed, the same every episode.
    Fixed(u64),
    /// The start state of a reference demonstration (tracking tasks): one of the references
    /// the environment was built with, chosen by the reset seed.
    Reference,
}

/// Where the goal configuration comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Goal {
    /// The flat object (the rope straight, the cloth smooth).
    Flat,
    /// A random perturbation of the flat object, drawn from the episode RNG.
    Random,
}

/// One short-horizon task.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TaskSpec {
    /// The object.
    pub scene: SceneKind,
    /// Start configuration.
    pub start: Start,
    /// Goal configuration.
    pub goal: Goal,
    /// Episode length in actions (rope 20, cloth 40; tracking tasks: stages × budget).
    pub horizon: usize,
    /// The tracking task, for multi-stage tasks with sub-goals.
    #[serde(default)]
    pub tracking: Option<TrackingTask>,
    /// The version of the scene's dynamics (the `-vN` of the env id; v0 in records made
    /// before versions existed).
    #[serde(default)]
    pub dynamics: Dynamics,
}

impl TaskSpec {
    /// A short-horizon task with the scene's horizon.
    pub fn short(scene: SceneKind, start: Start, goal: Goal) -> Self {
        Self {
            scene,
            start,
            goal,
            horizon: horizon(scene),
            tracking: None,
            dynamics: Dynamics::V0,
        }
    }

    /// A tracking task: starts from a reference, `stages × budget` actions long.
    pub fn tracking(task: TrackingTask) -> Self {
        Self {
            scene: task.scene(),
            start: Start::Reference,
            goal: Goal::Flat,
            horizon: task.stages() * task.budget(),
            tracking: Some(task),
            dynamics: Dynamics::V0,
        }
    }

    /// This task on the dynamics `dynamics`.
    pub fn with_dynamics(self, dynamics: Dynamics) -> Self {
        Self { dynamics, ..self }
    }

    /// The scene of the task at its dynamics version, with the task's obstacle if it has one.
    pub fn scene_spec(&self) -> SceneSpec {
        let spec = self.scene.spec();
        let spec = match self.tracking.and_then(TrackingTask::obstacle) {
            Some(o) => spec.with_obstacle(o),
            None => spec,
        };
        self.dynamics.apply(spec)
    }
}

/// Episode length of rope tasks (actions).
pub const ROPE_HORIZON: usize = 20;
/// Episode length of cloth tasks (actions).
pub const CLOTH_HORIZON: usize = 40;

/// The horizon of a scene's tasks.
pub fn horizon(scene: SceneKind) -> usize {
    match scene {
        SceneKind::Rope => ROPE_HORIZON,
        SceneKind::Cloth => CLOTH_HORIZON,
    }
}
