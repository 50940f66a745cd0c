//! The real cell's configuration (TOML): topics, camera, crop, tag, `base_T_tag`, workspace
//! box, motion limits and gripper. Unknown keys and missing fields are errors that name the key;
//! `sim2real/config/example.toml` documents every key.

use serde::{Deserialize, Serialize};

use crate::error::{RealError, Result};
use crate::geometry::{Intrinsics, Pose};
// the workspace box is defined with the safety check that enforces it
pub use crate::safety::Workspace;

/// ROS 2 topic names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Topics {
    /// Colour image (`sensor_msgs/Image`, `rgb8` or `bgr8`).
    pub color: String,
    /// Depth image registered to the colour image (`sensor_msgs/Image`, `16UC1` mm or `32FC1` m).
    pub depth: String,
    /// Camera calibration (`sensor_msgs/CameraInfo`) of the colour image.
    pub camera_info: String,
    /// End-effector target stream (`geometry_msgs/PoseStamped`, robot base frame).
    pub ee_target: String,
    /// Gripper command (`control_msgs/GripperCommand`: width in m, force in N).
    pub gripper: String,
    /// End of a motion (`drape_msgs/MotionEnd`, agent → robot): how many targets it had.
    pub motion: String,
    /// Robot status (`drape_msgs/RobotStatus`, robot → agent): idle, and done with a motion.
    pub status: String,
    /// Scene reset requests (`drape_msgs/SceneReset`, agent → simulated cell): only a simulated
    /// cell has one; with it, `reset(Some(seed))` lays out the simulator's start of that seed.
    /// Leave it out for a real cell, whose operator resets the scene between episodes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene_reset: Option<String>,
    /// The simulated cell's answer to a scene reset (`drape_msgs/SceneReset`, cell → agent: the
    /// request's seed, stamped when the new start is laid out); given with `scene_reset`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene_ready: Option<String>,
}

/// Where the camera intrinsics come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "lowercase", tag = "source")]
pub enum CameraInfoSource {
    /// The `camera_info` topic (the first message received).
    Topic,
    /// Given here.
    Inline {
        /// Intrinsics of the colour image.
        intrinsics: Intrinsics,
    },
}

/// The square crop of the native image that the observation is made from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Crop {
    /// Left column (native pixels).
    pub x: u32,
    /// Top row (native pixels).
    pub y: u32,
    /// Side (native pixels); downsized by a Gaussian pyramid to the observation size.
    pub size: u32,
}

/// The AprilTag whose pose calibrates the camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tag {
    /// Tag family (`36h11`, `25h9`, `16h5`).
    pub family: String,
    /// Tag id.
    pub id: u32,
    /// Side of the black square (metres).
    pub size: f64,
}

/// A pose given as translation and unit quaternion `(w, x, y, z)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseConfig {
    /// Translation (metres).
    pub translation: [f64; 3],
    /// Rotation as a unit quaternion `(w, x, y, z)`.
    pub quaternion: [f64; 4],
}

impl PoseConfig {
    /// The pose.
    pub fn pose(&self) -> Result<Pose> {
        Pose::from_quaternion(self.quaternion, self.translation)
    }
}

/// Motion generation limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motion {
    /// Largest Cartesian speed (m/s).
    pub max_speed: f64,
    /// Largest Cartesian acceleration (m/s²).
    pub max_accel: f64,
    /// Height above the pick and place points where the gripper approaches and retreats (m).
    pub approach_height: f64,
    /// Rate of the published target stream (Hz).
    pub rate_hz: f64,
    /// Time the arm holds still at the grasp and release poses while the gripper acts (s).
    pub gripper_dwell: f64,
    /// Where the arm waits after each motion (base frame, m), out of the camera's crop, so the
    /// observation after an action shows the object alone. Without it the arm stays above the
    /// place point and perception removes it by its height (occluding what lies below).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub park: Option<[f64; 3]>,
}

/// Gripper settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gripper {
    /// Opening width (m).
    pub open_width: f64,
    /// Width commanded to grasp (m; 0 closes fully).
    pub grasp_width: f64,
    /// Grasp force (N).
    pub force: f64,
}

/// An arm model whose kinematics the env checks every target against (and the simulated
/// cell draws and moves).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ArmModel {
    /// A Franka Emika Panda with the Franka Hand, its base at the base frame's origin
    /// ([`panda`](crate::panda)).
    FrankaPanda,
}

/// Time limits; a missing message or motion past its limit is an error, never a hang.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Timeouts {
    /// Longest wait for a camera frame (s).
    pub image: f64,
    /// Longest a motion may take beyond its planned duration (s).
    pub motion_slack: f64,
}

/// The complete configuration of a real cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RealConfig {
    /// Topic names.
    pub topics: Topics,
    /// Camera intrinsics source and depth scale.
    pub camera: CameraInfoSource,
    /// Depth units: metres per depth-image unit (0.001 for `16UC1` millimetres).
    pub depth_scale: f64,
    /// The square crop.
    pub crop: Crop,
    /// Observation size (pixels, square; 64 in the thesis).
    pub image_size: u32,
    /// The calibration tag.
    pub tag: Tag,
    /// The tag's pose in the robot base frame, measured once.
    pub base_t_tag: PoseConfig,
    /// The safety box.
    pub workspace: Workspace,
    /// Motion limits.
    pub motion: Motion,
    /// Gripper settings.
    pub gripper: Gripper,
    /// Time limits.
    pub timeouts: Timeouts,
    /// Pixels nearer the camera than the table by more than this (m) and outside the object
    /// are the robot and are removed from the mask.
    pub robot_depth_margin: f64,
    /// The arm (`"franka-panda"`), if its kinematics are to be checked: a target it cannot
    /// reach with the fingertips pointing down is refused before anything is published. Left
    /// out, only the workspace box bounds the targets.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm: Option<ArmModel>,
}

/// The tag families OpenCV's aruco module detects.
pub const TAG_FAMILIES: [&str; 3] = ["36h11", "25h9", "16h5"];

fn positive(name: &str, x: f64) -> Result<()> {
    if x > 0.0 && x.is_finite() {
        Ok(())
    } else {
        Err(RealError::Config(format!(
            "{name} = {x} is not allowed; it must be a positive number"
        )))
    }
}

impl RealConfig {
    /// Parses and checks a configuration, naming the bad key or value.
    pub fn from_toml(text: &str) -> Result<Self> {
        let c: Self = toml::from_str(text).map_err(|e| {
            RealError::Config(format!(
                "{e}(every key is described in sim2real/config/example.toml)"
            ))
        })?;
        c.validate()?;
        Ok(c)
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<()> {
        positive("depth_scale", self.depth_scale)?;
        positive("tag.size", self.tag.size)?;
        positive("motion.max_speed", self.motion.max_speed)?;
        positive("motion.max_accel", self.motion.max_accel)?;
        positive("motion.rate_hz", self.motion.rate_hz)?;
        positive("motion.approach_height", self.motion.approach_height)?;
        positive("timeouts.image", self.timeouts.image)?;
        positive("timeouts.motion_slack", self.timeouts.motion_slack)?;
        positive("gripper.open_width", self.gripper.open_width)?;
        if self.motion.gripper_dwell < 0.0 {
            return Err(RealError::Config(
                "motion.gripper_dwell must be ≥ 0 seconds".into(),
            ));
        }
        if !TAG_FAMILIES.contains(&self.tag.family.as_str()) {
            return Err(RealError::Config(format!(
                "tag.family = \"{}\" is not allowed; use one of {}",
                self.tag.family,
                TAG_FAMILIES.join(", ")
            )));
        }
        if !(16..=1024).contains(&self.image_size) {
            return Err(RealError::Config(format!(
                "image_size = {} is not allowed; use 16 to 1024 (64 is the thesis's size)",
                self.image_size
            )));
        }
        if self.crop.size < self.image_size {
            return Err(RealError::Config(format!(
                "crop.size = {} is smaller than image_size = {}; the crop is downsized, never enlarged",
                self.crop.size, self.image_size
            )));
        }
        let w = &self.workspace;
        for k in 0..3 {
            if w.min[k] >= w.max[k] || w.min[k].is_nan() || w.max[k].is_nan() {
                return Err(RealError::Config(format!(
                    "workspace.min[{k}] = {} must be below workspace.max[{k}] = {}",
                    w.min[k], w.max[k]
                )));
            }
        }
        if w.table_z < w.min[2] {
            return Err(RealError::Config(format!(
                "workspace.table_z = {} lies below the box (min z = {})",
                w.table_z, w.min[2]
            )));
        }
        if self.gripper.grasp_width < 0.0 || self.gripper.grasp_width >= self.gripper.open_width {
            return Err(RealError::Config(format!(
                "gripper.grasp_width = {} must be in [0, open_width = {})",
                self.gripper.grasp_width, self.gripper.open_width
            )));
        }
        self.base_t_tag
            .pose()
            .map_err(|e| RealError::Config(format!("base_t_tag: {e}")))?;
        if self.topics.scene_reset.is_some() != self.topics.scene_ready.is_some() {
            return Err(RealError::Config(
                "topics.scene_reset and topics.scene_ready go together (a simulated cell has both, a real cell neither)".into(),
            ));
        }
        if let Some(park) = self.motion.park {
            crate::safety::Envelope::new(self.workspace)
                .check(park)
                .map_err(|e| RealError::Config(format!("motion.park: {e}")))?;
            if self.arm == Some(ArmModel::FrankaPanda)
                && crate::panda::Panda::solve(park, &crate::panda::Q_READY).is_none()
            {
                return Err(RealError::Config(format!(
                    "motion.park = {park:?} is out of the Franka Panda's reach (fingertips down); park it nearer the base"
                )));
            }
        }
        Ok(())
    }
}
