//! The recording of one real episode: a ROS 2 bag ([`bag`](crate::bag)) with every message the
//! env received or published on the topic contract, and its own `/drape/episode` events.

use std::path::{Path, PathBuf};

use crate::bag::{BagTopic, BagWriter};
use crate::config::Topics;
use crate::error::{RealError, Result};
use crate::msgs::{
    CameraInfo, EpisodeEvent, GripperCommand, Image, MotionEnd, PoseStamped, RobotStatus,
    RosMessage,
};
use crate::ros::{nanos, now};

/// The bag-only topic of [`EpisodeEvent`]s.
pub const EPISODE_TOPIC: &str = "/drape/episode";

/// A topic of the recording.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// Colour images.
    Color,
    /// Depth images.
    Depth,
    /// Camera info.
    CameraInfo,
    /// End-effector targets.
    Target,
    /// Gripper commands.
    Gripper,
    /// Motion ends.
    Motion,
    /// Robot status.
    Status,
    /// Episode events.
    Episode,
}

/// An episode's bag being written.
#[derive(Debug)]
pub struct Recorder {
    writer: BagWriter,
    topics: [BagTopic; 8],
}

impl Recorder {
    /// Starts the bag in the first free folder `dir/episode_NNN`.
    pub fn start(dir: &Path, topics: &Topics) -> Result<Self> {
        std::fs::create_dir_all(dir).map_err(|e| {
            RealError::Bag(format!(
                "{}: {e}; give a bag folder that can be created",
                dir.display()
            ))
        })?;
        let path = (0..100_000)
            .map(|k| dir.join(format!("episode_{k:03}")))
            .find(|p| !p.exists())
            .ok_or_else(|| RealError::Bag(format!("{}: no free episode folder", dir.display())))?;
        let mut writer = BagWriter::create(&path)?;
        let topics = [
            writer.topic::<Image>(&topics.color)?,
            writer.topic::<Image>(&topics.depth)?,
            writer.topic::<CameraInfo>(&topics.camera_info)?,
            writer.topic::<PoseStamped>(&topics.ee_target)?,
            writer.topic::<GripperCommand>(&topics.gripper)?,
            writer.topic::<MotionEnd>(&topics.motion)?,
            writer.topic::<RobotStatus>(&topics.status)?,
            writer.topic::<EpisodeEvent>(EPISODE_TOPIC)?,
        ];
        Ok(Self { writer, topics })
    }

    /// Records `message` on `channel` now.
    pub fn record<M: RosMessage>(&mut self, channel: Channel, message: &M) -> Result<()> {
        self.writer
            .write(self.topics[channel as usize], message, nanos(now()))
    }

    /// Finishes the bag; returns its folder.
    pub fn finish(self) -> Result<PathBuf> {
        self.writer.finish()
    }
}
