//! Multi-stage tracking tasks: the episode carries a sequence of visual sub-goals `s_g^M` and a
//! step budget per sub-goal (rope 20, cloth 40).
//!
//! The sub-goals and the start configuration come from a *reference*: a demonstration made by
//! the scripted keypoint oracle (crate `drape-oracle`), stored as the [`EnvState`] the episode
//! starts from, with the sub-goals inside it. An environment of a tracking task is reset either
//! from one of the references it was built with (chosen by the reset seed) or from a state
//! passed to [`StatefulEnv::reset_from`](crate::StatefulEnv::reset_from), e.g. one loaded from
//! a demonstration file.
//!
//! Stage `s` is active for actions `s·budget .. (s+1)·budget` (the last stage stays active to the
//! end); [`GoalEnv::goal`](crate::GoalEnv::goal) is the active sub-goal. The reward of an action is the
//! mask IoU to the sub-goal that was active when it was chosen; `info` reports that `stage`, the
//! `next_stage`, `stage_iou` (= the reward), `final_iou` and `final_shape_distance` (to the last
//! sub-goal, the task's target) and `stages` (M).
//!
//! [`EnvState`]: crate::EnvState

use serde::{Deserialize, Serialize};

use crate::camera::Vec3;
use crate::obs::Observation;
use crate::scenes::{Dynamics, Obstacle, SceneKind};

/// The tracking tasks of the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TrackingTask {
    /// Undo a loop the rope lies in, through 4 sub-goals.
    RopeUnloop,
    /// Unfold a cloth that was folded three times (corner to corner, then twice more).
    ClothUnfoldI,
    /// Unfold a cloth whose four corners were folded to its centre.
    ClothUnfoldII,
    /// Fold a flat cloth corner to corner, through a half-way sub-goal.
    ClothFold,
    /// Spread a folded-back cloth over a rigid box on the table.
    ClothCover,
}

/// How the oracle's recorded stages become sub-goals.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Direction {
    /// Thesis Algorithm 3: the oracle starts at the task's target and undoes it; the recorded
    /// observations, reversed, are the sub-goals and the oracle's end state is the episode start.
    Reverse,
    /// The oracle starts at the episode start and does the task; the recorded observations, in
    /// order, are the sub-goals (used where the target cannot be undone by pick-and-pull, e.g. a
    /// fold).
    Forward,
}

/// What defines a tracking task: its row of [`TrackingTask::DEFINITIONS`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingDefinition {
    /// The task.
    pub task: TrackingTask,
    /// Its name as in its env id (`drape/<name>-v0`).
    pub name: &'static str,
    /// The object.
    pub scene: SceneKind,
    /// Number of sub-goals `M`.
    pub stages: usize,
    /// How the oracle's recorded stages become sub-goals.
    pub direction: Direction,
    /// The rigid object the task adds to the scene, if any.
    pub obstacle: Option<Obstacle>,
    /// One line saying what the task is.
    pub description: &'static str,
}

impl TrackingTask {
    /// Every tracking task, in a stable order.
    pub const ALL: [TrackingTask; 5] = [
        TrackingTask::RopeUnloop,
        TrackingTask::ClothUnfoldI,
        TrackingTask::ClothUnfoldII,
        TrackingTask::ClothFold,
        TrackingTask::ClothCover,
    ];

    /// The definition of every tracking task, in the order of [`TrackingTask::ALL`]: the one
    /// place a task's facts are written (its oracle plan and success check live in
    /// `drape-oracle`). Budgets follow the scene (rope 20, cloth 40 actions per sub-goal).
    pub const DEFINITIONS: [TrackingDefinition; 5] = [
        TrackingDefinition {
            task: TrackingTask::RopeUnloop,
            name: "RopeUnloop",
            scene: SceneKind::Rope,
            stages: 4,
            direction: Direction::Reverse,
            obstacle: None,
            description: "undo a loop in the rope through 4 oracle sub-goals (4×20 actions)",
        },
        TrackingDefinition {
            task: TrackingTask::ClothUnfoldI,
            name: "ClothUnfoldI",
            scene: SceneKind::Cloth,
            stages: 3,
            direction: Direction::Reverse,
            obstacle: None,
            description: "unfold a cloth folded three times, through 3 oracle sub-goals (3×40 actions)",
        },
        TrackingDefinition {
            task: TrackingTask::ClothUnfoldII,
            name: "ClothUnfoldII",
            scene: SceneKind::Cloth,
            stages: 4,
            direction: Direction::Reverse,
            obstacle: None,
            description: "unfold a cloth with its corners folded to the centre, 4 sub-goals (4×40 actions)",
        },
        TrackingDefinition {
            task: TrackingTask::ClothFold,
            name: "ClothFold",
            scene: SceneKind::Cloth,
            stages: 2,
            // a fold cannot be undone into a flat cloth by the same moves in reverse
            direction: Direction::Forward,
            obstacle: None,
            description: "fold a flat cloth corner to corner, 2 sub-goals (2×40 actions)",
        },
        TrackingDefinition {
            task: TrackingTask::ClothCover,
            name: "ClothCover",
            scene: SceneKind::Cloth,
            stages: 2,
            direction: Direction::Reverse,
            // a 5 × 5 × 2 cm box under the cloth's lower-right quadrant
            obstacle: Some(Obstacle {
                center: [0.06, -0.06, 0.01],
                half: [0.025, 0.025, 0.01],
            }),
            description: "spread a folded-back cloth over a box on the table, 2 sub-goals (2×40 actions)",
        },
    ];

    /// The task's row of [`TrackingTask::DEFINITIONS`].
    pub fn definition(self) -> &'static TrackingDefinition {
        Self::DEFINITIONS
            .iter()
            .find(|d| d.task == self)
            .expect("every task has a definition (a test checks it)")
    }

    /// The task's name as in its env id (`drape/<name>-v0`).
    pub fn name(self) -> &'static str {
        self.definition().name
    }

    /// Parses a task name (`RopeUnloop`) or env id (`drape/RopeUnloop-v0`).
    pub fn parse(text: &str) -> Option<Self> {
        let name = crate::ids::task_name(text);
        Self::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The env id of the task on the v0 dynamics.
    pub fn id(self) -> String {
        self.id_at(Dynamics::V0)
    }

    /// The env id of the task on `dynamics` (registered where the scene has that version).
    pub fn id_at(self, dynamics: Dynamics) -> String {
        crate::ids::env_id(self.name(), dynamics)
    }

    /// The object.
    pub fn scene(self) -> SceneKind {
        self.definition().scene
    }

    /// Number of sub-goals `M`.
    pub fn stages(self) -> usize {
        self.definition().stages
    }

    /// Actions per sub-goal (rope 20, cloth 40).
    pub fn budget(self) -> usize {
        super::horizon(self.scene())
    }

    /// How the oracle's stages become sub-goals.
    pub fn direction(self) -> Direction {
        self.definition().direction
    }

    /// The rigid object the task adds to the scene, if any.
    pub fn obstacle(self) -> Option<Obstacle> {
        self.definition().obstacle
    }

    /// One line saying what the task is.
    pub fn description(self) -> &'static str {
        self.definition().description
    }
}

/// The sub-goal sequence of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tracking {
    /// Sub-goal observations, in the order they are to be reached; the last is the target.
    pub subgoals: Vec<Observation>,
    /// Ground-truth vertex positions of each sub-goal (for the shape metric).
    pub subgoal_vertices: Vec<Vec<Vec3>>,
    /// Actions per sub-goal.
    pub budget: usize,
}

impl Tracking {
    /// The sub-goal active after `elapsed` actions (the last one once the budget is spent).
    pub fn stage(&self, elapsed: usize) -> usize {
        stage_of(elapsed, self.budget, self.subgoals.len())
    }
}

/// The stage rule of every tracking episode: after `elapsed` actions with `budget` actions per
/// sub-goal, sub-goal `elapsed / budget` is active, and the last of `stages` stays active once
/// the budget is spent. The env scores by it and the agents plan by it.
pub fn stage_of(elapsed: usize, budget: usize, stages: usize) -> usize {
    (elapsed / budget.max(1)).min(stages.saturating_sub(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_task_has_one_definition_in_order() {
        let tasks: Vec<TrackingTask> = TrackingTask::DEFINITIONS.iter().map(|d| d.task).collect();
        assert_eq!(tasks, TrackingTask::ALL);
        for t in TrackingTask::ALL {
            assert_eq!(TrackingTask::parse(&t.id()), Some(t));
        }
    }
}
