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
use crate::scenes::{Obstacle, SceneKind};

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

impl TrackingTask {
    /// Every tracking task, in a stable order.
    pub const ALL: [TrackingTask; 5] = [
        TrackingTask::RopeUnloop,
        TrackingTask::ClothUnfoldI,
        TrackingTask::ClothUnfoldII,
        TrackingTask::ClothFold,
        TrackingTask::ClothCover,
    ];

    /// The task's name as in its env id (`drape/<name>-v0`).
    pub fn name(self) -> &'static str {
        match self {
            TrackingTask::RopeUnloop => "RopeUnloop",
            TrackingTask::ClothUnfoldI => "ClothUnfoldI",
            TrackingTask::ClothUnfoldII => "ClothUnfoldII",
            TrackingTask::ClothFold => "ClothFold",
            TrackingTask::ClothCover => "ClothCover",
        }
    }

    /// Parses a task name (`RopeUnloop`) or env id (`drape/RopeUnloop-v0`).
    pub fn parse(text: &str) -> Option<Self> {
        let name = text
            .strip_prefix("drape/")
            .unwrap_or(text)
            .split("-v")
            .next()
            .unwrap_or(text);
        Self::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The env id of the task.
    pub fn id(self) -> String {
        format!("drape/{}-v0", self.name())
    }

    /// The object.
    pub fn scene(self) -> SceneKind {
        match self {
            TrackingTask::RopeUnloop => SceneKind::Rope,
            _ => SceneKind::Cloth,
        }
    }

    /// Number of sub-goals `M`.
    pub fn stages(self) -> usize {
        match self {
            TrackingTask::RopeUnloop | TrackingTask::ClothUnfoldII => 4,
            TrackingTask::ClothUnfoldI => 3,
            TrackingTask::ClothFold | TrackingTask::ClothCover => 2,
        }
    }

    /// Actions per sub-goal (rope 20, cloth 40).
    pub fn budget(self) -> usize {
        super::horizon(self.scene())
    }

    /// How the oracle's stages become sub-goals.
    pub fn direction(self) -> Direction {
        match self {
            TrackingTask::ClothFold => Direction::Forward,
            _ => Direction::Reverse,
        }
    }

    /// The rigid object the task adds to the scene, if any.
    pub fn obstacle(self) -> Option<Obstacle> {
        match self {
            // a 5 × 5 × 2 cm box under the cloth's lower-right quadrant
            TrackingTask::ClothCover => Some(Obstacle {
                center: [0.06, -0.06, 0.01],
                half: [0.025, 0.025, 0.01],
            }),
            _ => None,
        }
    }

    /// One line saying what the task is.
    pub fn description(self) -> &'static str {
        match self {
            TrackingTask::RopeUnloop => {
                "undo a loop in the rope through 4 oracle sub-goals (4×20 actions)"
            }
            TrackingTask::ClothUnfoldI => {
                "unfold a cloth folded three times, through 3 oracle sub-goals (3×40 actions)"
            }
            TrackingTask::ClothUnfoldII => {
                "unfold a cloth with its corners folded to the centre, 4 sub-goals (4×40 actions)"
            }
            TrackingTask::ClothFold => {
                "fold a flat cloth corner to corner, 2 sub-goals (2×40 actions)"
            }
            TrackingTask::ClothCover => {
                "spread a folded-back cloth over a box on the table, 2 sub-goals (2×40 actions)"
            }
        }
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
        (elapsed / self.budget.max(1)).min(self.subgoals.len().saturating_sub(1))
    }
}
