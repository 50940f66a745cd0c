//! A [`PickPull`] action on the real table, with the simulator's semantics.
//!
//! The simulator computes pick and place points in its world frame, whose origin is the table
//! centre (the place point is clamped to a square around it). The real cell's equivalent is the
//! *task frame*: origin at the centre (x, y) of the configured workspace box at table height,
//! axes those of the robot base. The observation camera is expressed in the task frame and
//! `drape_envs::primitive::targets` runs unchanged on it; the points then go to the base frame.

use drape_envs::primitive::{self, PickPull};
use drape_envs::scenes::PullParams;
use drape_envs::{Camera, Observation};
use serde::{Deserialize, Serialize};

use crate::config::Workspace;
use crate::geometry::{Calibration, ImageMap, Pose, Vec3};

/// The task frame in the base frame (maps task → base): the workspace box's centre at table
/// height, the base's axes.
pub fn base_t_task(workspace: &Workspace) -> Pose {
    Pose {
        translation: [
            0.5 * (workspace.min[0] + workspace.max[0]),
            0.5 * (workspace.min[1] + workspace.max[1]),
            workspace.table_z,
        ],
        ..Pose::IDENTITY
    }
}

/// The observation camera (crop `map`, `size`×`size` pixels) posed in the task frame.
pub fn task_camera(
    calibration: &Calibration,
    map: &ImageMap,
    size: usize,
    workspace: &Workspace,
) -> Camera {
    let in_tag = calibration.observation_camera(map, size);
    let task_t_tag = base_t_task(workspace)
        .inverse()
        .compose(&calibration.base_t_tag);
    let tag_t_camera = Pose {
        rotation: in_tag.rotation,
        translation: in_tag.position,
    };
    let task_t_camera = task_t_tag.compose(&tag_t_camera);
    Camera {
        rotation: task_t_camera.rotation,
        position: task_t_camera.translation,
        ..in_tag
    }
}

/// Where an action grasps and puts down, in the robot base frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PickPlace {
    /// Grasp point (base frame, m).
    pub pick: Vec3,
    /// Release point (base frame, m).
    pub place: Vec3,
    /// Lift of the carry above the higher of the two (m).
    pub lift: f64,
    /// The observation pixel `(col, row)` picked.
    pub pixel: (usize, usize),
}

/// The pick and place points of `action` chosen on `obs`, seen through `camera` (in the task
/// frame, from [`task_camera`]), with the scene's pull parameters.
pub fn pick_place(
    action: &PickPull,
    obs: &Observation,
    camera: &Camera,
    pull: &PullParams,
    workspace: &Workspace,
) -> PickPlace {
    let (pick, place, pixel) = primitive::targets(action, obs, camera, pull);
    let to_base = base_t_task(workspace);
    let lift =
        pull.lift_min + (pull.lift_max - pull.lift_min) * (f64::from(action.dd()) + 1.0) * 0.5;
    PickPlace {
        pick: to_base.apply(pick),
        place: to_base.apply(place),
        lift,
        pixel,
    }
}
