//! The topic contract between drape (`RealEnv`) and a cell (its camera and its robot), as data:
//! every topic's configuration key, message type, publishing and subscribing side, and QoS.
//! `RealEnv` and the simulated cell create their endpoints from it, the contract test checks
//! what they created against it, and `docs/sim2real.md`'s table is checked against it too.

use crate::config::Topics;
use crate::msgs::{
    CameraInfo, GripperCommand, Image, MotionEnd, PoseStamped, RobotStatus, RosMessage, SceneReset,
};
use crate::ros::Qos;

/// Who is at one end of a topic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The RGB-D camera's driver.
    Camera,
    /// drape's `RealEnv`.
    Env,
    /// The robot (its bridge node).
    Robot,
}

impl Side {
    /// Lower-case name, as the table writes it.
    pub fn name(self) -> &'static str {
        match self {
            Side::Camera => "camera",
            Side::Env => "env",
            Side::Robot => "robot",
        }
    }
}

/// One topic of the contract.
#[derive(Debug, Clone, Copy)]
pub struct TopicContract {
    /// Its key in the configuration's `[topics]`.
    pub key: &'static str,
    /// Message type, `pkg/msg/Type`.
    pub type_name: fn() -> String,
    /// Who publishes.
    pub publisher: Side,
    /// Who subscribes.
    pub subscriber: Side,
    /// QoS on both ends.
    pub qos: Qos,
    /// Whether every cell must have it (the scene reset is a simulated cell's only).
    pub required: bool,
}

/// Colour frames.
pub const COLOR: TopicContract = TopicContract {
    key: "color",
    type_name: Image::full_name,
    publisher: Side::Camera,
    subscriber: Side::Env,
    qos: Qos::Stream { depth: 2 },
    required: true,
};

/// Depth frames, registered to colour, stamped like their colour frame.
pub const DEPTH: TopicContract = TopicContract {
    key: "depth",
    type_name: Image::full_name,
    ..COLOR
};

/// The colour camera's calibration.
pub const CAMERA_INFO: TopicContract = TopicContract {
    key: "camera_info",
    type_name: CameraInfo::full_name,
    ..COLOR
};

/// End-effector targets.
pub const EE_TARGET: TopicContract = TopicContract {
    key: "ee_target",
    type_name: PoseStamped::full_name,
    publisher: Side::Env,
    subscriber: Side::Robot,
    qos: Qos::Command { depth: 4096 },
    required: true,
};

/// Gripper commands.
pub const GRIPPER: TopicContract = TopicContract {
    key: "gripper",
    type_name: GripperCommand::full_name,
    qos: Qos::Command { depth: 64 },
    ..EE_TARGET
};

/// A motion's end mark.
pub const MOTION: TopicContract = TopicContract {
    key: "motion",
    type_name: MotionEnd::full_name,
    ..GRIPPER
};

/// The robot's status.
pub const STATUS: TopicContract = TopicContract {
    key: "status",
    type_name: RobotStatus::full_name,
    publisher: Side::Robot,
    subscriber: Side::Env,
    qos: Qos::Stream { depth: 10 },
    required: true,
};

/// Scene reset requests (simulated cells only): only the latest one matters.
pub const SCENE_RESET: TopicContract = TopicContract {
    key: "scene_reset",
    type_name: SceneReset::full_name,
    publisher: Side::Env,
    subscriber: Side::Robot,
    qos: Qos::Command { depth: 1 },
    required: false,
};

/// A simulated cell's answer to a scene reset: the request's seed, stamped when laid out.
pub const SCENE_READY: TopicContract = TopicContract {
    key: "scene_ready",
    publisher: Side::Robot,
    subscriber: Side::Env,
    ..SCENE_RESET
};

/// Every topic of the contract, in the table's order.
pub const CONTRACT: [TopicContract; 9] = [
    COLOR,
    DEPTH,
    CAMERA_INFO,
    EE_TARGET,
    GRIPPER,
    MOTION,
    STATUS,
    SCENE_RESET,
    SCENE_READY,
];

impl TopicContract {
    /// The topic name a configuration gives it (`None`: an optional topic left out).
    pub fn topic<'a>(&self, topics: &'a Topics) -> Option<&'a str> {
        Some(match self.key {
            "color" => &topics.color,
            "depth" => &topics.depth,
            "camera_info" => &topics.camera_info,
            "ee_target" => &topics.ee_target,
            "gripper" => &topics.gripper,
            "motion" => &topics.motion,
            "status" => &topics.status,
            "scene_reset" => return topics.scene_reset.as_deref(),
            "scene_ready" => return topics.scene_ready.as_deref(),
            other => unreachable!("no topic key {other}"),
        })
    }

    /// The type, `pkg/msg/Type`.
    pub fn type_name(&self) -> String {
        (self.type_name)()
    }
}
