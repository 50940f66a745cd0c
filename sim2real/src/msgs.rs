//! ROS 2 messages used by the real cell, as serde structs whose fields follow the `.msg`
//! definitions in order (that order is the CDR wire layout).

use serde::{Deserialize, Serialize};

/// `builtin_interfaces/Time`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Time {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds within the second.
    pub nanosec: u32,
}

impl Time {
    /// The time `seconds` after zero.
    pub fn from_secs_f64(seconds: f64) -> Self {
        let sec = seconds.floor();
        Self {
            sec: sec as i32,
            nanosec: ((seconds - sec) * 1e9).round().min(999_999_999.0) as u32,
        }
    }

    /// Seconds as a float.
    pub fn as_secs_f64(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }

    /// Nanoseconds since zero, exactly (a float of seconds since the epoch keeps only about
    /// a quarter of a microsecond).
    pub fn as_nanos(&self) -> i64 {
        i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec)
    }

    /// The time `nanos` nanoseconds after zero (negative times clamp to zero).
    pub fn from_nanos(nanos: i64) -> Self {
        let nanos = nanos.max(0);
        Self {
            sec: (nanos / 1_000_000_000) as i32,
            nanosec: (nanos % 1_000_000_000) as u32,
        }
    }

    /// This time plus `seconds`, rounded to the nanosecond.
    pub fn after_secs(&self, seconds: f64) -> Self {
        Self::from_nanos(self.as_nanos() + (seconds * 1e9).round() as i64)
    }
}

/// `std_msgs/Header`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Time stamp.
    pub stamp: Time,
    /// Coordinate frame.
    pub frame_id: String,
}

/// `sensor_msgs/Image`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Image {
    /// Stamp and camera frame.
    pub header: Header,
    /// Rows.
    pub height: u32,
    /// Columns.
    pub width: u32,
    /// Pixel encoding (`rgb8`, `bgr8`, `16UC1`, `32FC1`).
    pub encoding: String,
    /// 1 if multi-byte values are big-endian.
    pub is_bigendian: u8,
    /// Bytes per row.
    pub step: u32,
    /// Pixel data, row-major.
    pub data: Vec<u8>,
}

/// `sensor_msgs/RegionOfInterest`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RegionOfInterest {
    /// Left column.
    pub x_offset: u32,
    /// Top row.
    pub y_offset: u32,
    /// Rows.
    pub height: u32,
    /// Columns.
    pub width: u32,
    /// Whether a rectified image is wanted.
    pub do_rectify: bool,
}

/// `sensor_msgs/CameraInfo`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CameraInfo {
    /// Stamp and camera frame.
    pub header: Header,
    /// Image rows.
    pub height: u32,
    /// Image columns.
    pub width: u32,
    /// Distortion model (`plumb_bob`, `rational_polynomial`).
    pub distortion_model: String,
    /// Distortion coefficients.
    pub d: Vec<f64>,
    /// Intrinsic matrix, row-major.
    pub k: [f64; 9],
    /// Rectification matrix.
    pub r: [f64; 9],
    /// Projection matrix.
    pub p: [f64; 12],
    /// Horizontal binning.
    pub binning_x: u32,
    /// Vertical binning.
    pub binning_y: u32,
    /// Region of interest.
    pub roi: RegionOfInterest,
}

/// `geometry_msgs/Point`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// z (m).
    pub z: f64,
}

/// `geometry_msgs/Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

/// `geometry_msgs/Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position.
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `geometry_msgs/PoseStamped`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PoseStamped {
    /// Stamp and frame (the robot base frame).
    pub header: Header,
    /// The pose.
    pub pose: Pose,
}

/// `control_msgs/GripperCommand`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GripperCommand {
    /// Finger opening (m).
    pub position: f64,
    /// Largest force (N).
    pub max_effort: f64,
}

/// `drape_msgs/MotionEnd`: the agent's mark after the last target of a motion, so the robot
/// knows how many targets and gripper commands the motion had, and where each gripper command
/// belongs among the targets (messages on different topics may arrive in any order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotionEnd {
    /// Stamp (when the last target was published) and the robot base frame.
    pub header: Header,
    /// Motion number, from 1, counted over the agent's lifetime.
    pub motion: u32,
    /// Targets published for this motion on the target topic.
    pub targets: u32,
    /// For each gripper command of this motion, in the order published: how many of the
    /// motion's targets were published before it (it applies once they have run).
    pub grippers: Vec<u32>,
}

/// `drape_msgs/RobotStatus`: what the robot reports, idle (a few times a second) and once when
/// it has finished a motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotStatus {
    /// Stamp: camera frames stamped at or after it show the scene after the motion.
    pub header: Header,
    /// The last motion finished (0 before the first).
    pub motion: u32,
    /// Targets of that motion the robot received and executed.
    pub targets: u32,
    /// Whether the robot is idle, the motion finished.
    pub done: bool,
    /// Whether the gripper closed on the object during that motion.
    pub grasped: bool,
    /// End-effector position (robot base frame, m).
    pub position: Point,
}

/// `drape_msgs/SceneReset`: a request to a simulated cell to lay out the start of an episode
/// drawn with `seed` (as the simulator's `reset(seed)`), so runs on the simulated cell start
/// where the simulator's do. A real cell has no such topic: its operator resets the scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneReset {
    /// When the request was sent; the cell's next done status is stamped after it.
    pub header: Header,
    /// Seed of the start state.
    pub seed: u64,
}

/// `drape_msgs/EpisodeEvent`: written to the episode's bag only (never published), one per
/// observation the env returned, so a replay can find the frames and actions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeEvent {
    /// Stamp of the colour and depth frames the observation was made from.
    pub header: Header,
    /// `reset` or `step`.
    pub event: String,
    /// Actions taken in the episode so far (0 at reset).
    pub step: u32,
    /// The action of this step (zeros at reset).
    pub action: [f32; 6],
}

/// The ROS 2 type of each message: its name, for topics, and its `.msg` definition with those
/// of the types it uses, for bag files (the `ros2msg` schema encoding).
pub trait RosMessage: ros2_client::Message + std::fmt::Debug + 'static {
    /// Package (`sensor_msgs`).
    const PACKAGE: &'static str;
    /// Type (`Image`).
    const TYPE: &'static str;
    /// The definition, then each dependency as `MSG: pkg/Type` after a line of 80 `=`.
    fn definition() -> String;
    /// `pkg/msg/Type`, as bags name types.
    fn full_name() -> String {
        format!("{}/msg/{}", Self::PACKAGE, Self::TYPE)
    }
}

const TIME: (&str, &str) = ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
const HEADER: (&str, &str) = (
    "std_msgs/Header",
    "builtin_interfaces/Time stamp\nstring frame_id\n",
);
const ROI: (&str, &str) = (
    "sensor_msgs/RegionOfInterest",
    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
);
const POSE: (&str, &str) = (
    "geometry_msgs/Pose",
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
);
const POINT: (&str, &str) = ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n");
const QUATERNION: (&str, &str) = (
    "geometry_msgs/Quaternion",
    "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n",
);

fn with_dependencies(main: &str, deps: &[(&str, &str)]) -> String {
    let mut s = main.to_string();
    for (name, def) in deps {
        s.push_str(&format!("{}\nMSG: {name}\n{def}", "=".repeat(80)));
    }
    s
}

macro_rules! ros_message {
    ($t:ty, $pkg:literal, $name:literal, $def:expr, [$($dep:expr),*]) => {
        impl RosMessage for $t {
            const PACKAGE: &'static str = $pkg;
            const TYPE: &'static str = $name;
            fn definition() -> String {
                with_dependencies($def, &[$($dep),*])
            }
        }
        impl ros2_client::Message for $t {}
    };
}

ros_message!(
    Image,
    "sensor_msgs",
    "Image",
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n",
    [HEADER, TIME]
);
ros_message!(
    CameraInfo,
    "sensor_msgs",
    "CameraInfo",
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nsensor_msgs/RegionOfInterest roi\n",
    [HEADER, TIME, ROI]
);
ros_message!(
    PoseStamped,
    "geometry_msgs",
    "PoseStamped",
    "std_msgs/Header header\ngeometry_msgs/Pose pose\n",
    [HEADER, TIME, POSE, POINT, QUATERNION]
);
ros_message!(
    GripperCommand,
    "control_msgs",
    "GripperCommand",
    "float64 position\nfloat64 max_effort\n",
    []
);
ros_message!(
    MotionEnd,
    "drape_msgs",
    "MotionEnd",
    "std_msgs/Header header\nuint32 motion\nuint32 targets\nuint32[] grippers\n",
    [HEADER, TIME]
);
ros_message!(
    RobotStatus,
    "drape_msgs",
    "RobotStatus",
    "std_msgs/Header header\nuint32 motion\nuint32 targets\nbool done\nbool grasped\ngeometry_msgs/Point position\n",
    [HEADER, TIME, POINT]
);
ros_message!(
    SceneReset,
    "drape_msgs",
    "SceneReset",
    "std_msgs/Header header\nuint64 seed\n",
    [HEADER, TIME]
);
ros_message!(
    EpisodeEvent,
    "drape_msgs",
    "EpisodeEvent",
    "std_msgs/Header header\nstring event\nuint32 step\nfloat32[6] action\n",
    [HEADER, TIME]
);
