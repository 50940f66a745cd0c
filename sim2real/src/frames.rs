//! Camera frames from ROS 2: the colour and depth images with the same stamp, taken at or after
//! a given time, and the latest `CameraInfo`; every wait bounded. Every message taken is handed
//! to the episode's [`Recorder`].

use std::collections::VecDeque;
use std::time::{Duration, Instant};

use ros2_client::Subscription;

use crate::config::Topics;
use crate::contract;
use crate::error::{RealError, Result};
use crate::msgs::{CameraInfo, Image, Time};
use crate::recorder::{Channel, Recorder};
use crate::ros::{RosLink, drain};

/// How many recent images of each kind are kept to pair colour with depth.
const KEEP: usize = 4;

/// The camera subscriptions.
pub struct FrameSource {
    topics: Topics,
    color: Subscription<Image>,
    depth: Subscription<Image>,
    info: Subscription<CameraInfo>,
    colors: VecDeque<Image>,
    depths: VecDeque<Image>,
    latest_info: Option<CameraInfo>,
}

impl std::fmt::Debug for FrameSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FrameSource")
            .field("topics", &self.topics)
            .finish_non_exhaustive()
    }
}

/// A colour image, the depth image with its stamp, and the camera info last received.
#[derive(Debug, Clone)]
pub struct FramePair {
    /// Colour.
    pub color: Image,
    /// Depth registered to the colour image.
    pub depth: Image,
    /// The latest camera info, if any arrived.
    pub info: Option<CameraInfo>,
}

fn keep(q: &mut VecDeque<Image>, m: Image) {
    q.push_back(m);
    while q.len() > KEEP {
        q.pop_front();
    }
}

impl FrameSource {
    /// Subscribes to the camera topics.
    pub fn new(link: &mut RosLink, topics: &Topics) -> Result<Self> {
        Ok(Self {
            topics: topics.clone(),
            color: link.subscription(&topics.color, contract::COLOR.qos)?,
            depth: link.subscription(&topics.depth, contract::DEPTH.qos)?,
            info: link.subscription(&topics.camera_info, contract::CAMERA_INFO.qos)?,
            colors: VecDeque::new(),
            depths: VecDeque::new(),
            latest_info: None,
        })
    }

    /// Takes what has arrived, recording it.
    fn poll(&mut self, recorder: &mut Option<Recorder>) -> Result<()> {
        for m in drain(&self.color, &self.topics.color)? {
            if let Some(r) = recorder.as_mut() {
                r.record(Channel::Color, &m)?;
            }
            keep(&mut self.colors, m);
        }
        for m in drain(&self.depth, &self.topics.depth)? {
            if let Some(r) = recorder.as_mut() {
                r.record(Channel::Depth, &m)?;
            }
            keep(&mut self.depths, m);
        }
        for m in drain(&self.info, &self.topics.camera_info)? {
            if let Some(r) = recorder.as_mut() {
                r.record(Channel::CameraInfo, &m)?;
            }
            self.latest_info = Some(m);
        }
        Ok(())
    }

    /// Waits at most `timeout` for the newest colour image stamped at or after `since` whose
    /// depth image (same stamp) has arrived too; with `need_info`, also for a camera info.
    pub fn wait_pair(
        &mut self,
        since: Time,
        timeout: Duration,
        need_info: bool,
        recorder: &mut Option<Recorder>,
    ) -> Result<FramePair> {
        let start = Instant::now();
        loop {
            self.poll(recorder)?;
            let pair = self.colors.iter().rev().find_map(|c| {
                (c.header.stamp >= since)
                    .then(|| {
                        self.depths
                            .iter()
                            .find(|d| d.header.stamp == c.header.stamp)
                    })
                    .flatten()
                    .map(|d| (c.clone(), d.clone()))
            });
            let info_ok = !need_info || self.latest_info.is_some();
            if let (Some((color, depth)), true) = (pair.clone(), info_ok) {
                return Ok(FramePair {
                    color,
                    depth,
                    info: self.latest_info.clone(),
                });
            }
            if start.elapsed() >= timeout {
                let (what, topic) = if !self.colors.iter().any(|c| c.header.stamp >= since) {
                    (
                        format!(
                            "colour image stamped at or after {:.3} s",
                            since.as_secs_f64()
                        ),
                        &self.topics.color,
                    )
                } else if pair.is_none() {
                    (
                        "depth image with the colour image's stamp".to_string(),
                        &self.topics.depth,
                    )
                } else {
                    ("camera info".to_string(), &self.topics.camera_info)
                };
                return Err(RealError::Timeout {
                    what,
                    topic: topic.clone(),
                    waited_s: start.elapsed().as_secs_f64(),
                    hint: "is the camera node running on the same ROS_DOMAIN_ID, publishing depth aligned to colour with equal stamps? raise timeouts.image if frames are slow".into(),
                });
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }
}
