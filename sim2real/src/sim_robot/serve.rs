//! The cell's ROS 2 loop: one state value, one handler per kind of message.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use ros2_client::{Publisher, Subscription};

use crate::config::Topics;
use crate::contract;
use crate::error::Result;
use crate::msgs::{
    CameraInfo, GripperCommand, Header, Image, MotionEnd, PoseStamped, RobotStatus, SceneReset,
    Time,
};
use crate::ros::{RosLink, drain, now, publish};
use crate::sim_camera::{camera_info, color_image, depth_image};

use super::play::CellMotion;
use super::{ServeReport, SimRobot};

/// How long the cell waits for a motion's missing messages once its end mark has come before
/// it plays what it has (the agent then sees fewer targets executed than it sent).
const STRAGGLER_WAIT: Duration = Duration::from_secs(2);

/// The camera frame's TF frame id.
const CAMERA_FRAME: &str = "camera_color_optical_frame";

/// The cell's publishers.
struct Outputs {
    topics: Topics,
    color: Publisher<Image>,
    depth: Publisher<Image>,
    info: Publisher<CameraInfo>,
    status: Publisher<RobotStatus>,
    ready: Option<Publisher<SceneReset>>,
}

/// The cell's subscriptions.
struct Inputs {
    targets: Subscription<PoseStamped>,
    grippers: Subscription<GripperCommand>,
    ends: Subscription<MotionEnd>,
    resets: Option<Subscription<SceneReset>>,
}

/// A motion's messages as they arrive.
#[derive(Debug, Default)]
struct Incoming {
    targets: Vec<PoseStamped>,
    /// Gripper commands, each with how many targets had been received before it.
    grippers: Vec<(usize, GripperCommand)>,
    /// The end mark and when it arrived.
    end: Option<(MotionEnd, Instant)>,
}

impl Incoming {
    fn is_empty(&self) -> bool {
        self.targets.is_empty() && self.grippers.is_empty() && self.end.is_none()
    }

    /// Whether the motion can be played: every message its end mark counts has come, or the
    /// stragglers have been given up.
    fn ready(&self) -> bool {
        self.end.as_ref().is_some_and(|(end, at)| {
            let complete = self.targets.len() >= end.targets as usize
                && self.grippers.len() >= end.grippers.len();
            complete || at.elapsed() > STRAGGLER_WAIT
        })
    }
}

/// Everything the serve loop keeps between messages.
struct Cell {
    robot: SimRobot,
    out: Outputs,
    report: ServeReport,
    incoming: Incoming,
    /// The last motion finished and how many of its targets ran (the idle status repeats them).
    last_motion: u32,
    last_targets: u32,
    /// The stamp of the last scene reset's request, and of its answer.
    last_reset: Option<Time>,
    last_reset_done: Time,
    next_frame: Instant,
}

impl Outputs {
    /// Publishes the camera info and a colour and depth frame of the scene now; returns their
    /// stamp.
    fn frame(&self, robot: &mut SimRobot, report: &mut ServeReport) -> Result<Time> {
        let t = &self.topics;
        let frame = robot.frame();
        let stamp = now();
        publish(
            &self.info,
            &t.camera_info,
            camera_info(&robot.camera, stamp, CAMERA_FRAME),
        )?;
        publish(
            &self.color,
            &t.color,
            color_image(&frame, stamp, CAMERA_FRAME),
        )?;
        let depth = depth_image(&frame, robot.config.depth_scale, stamp, CAMERA_FRAME);
        publish(&self.depth, &t.depth, depth)?;
        report.frames += 1;
        Ok(stamp)
    }

    fn status(&self, status: RobotStatus) -> Result<()> {
        publish(&self.status, &self.topics.status, status)
    }

    /// Answers a scene reset of `seed` with `stamp` (if the cell has the topic).
    fn ready(&self, seed: u64, stamp: Time) -> Result<()> {
        if let (Some(p), Some(topic)) = (&self.ready, &self.topics.scene_ready) {
            let header = Header {
                stamp,
                frame_id: String::new(),
            };
            publish(p, topic, SceneReset { header, seed })?;
        }
        Ok(())
    }
}

impl Cell {
    fn frame_due(&self) -> bool {
        Instant::now() >= self.next_frame
    }

    fn frame_later(&mut self) {
        self.next_frame = Instant::now() + self.robot.options.frame_period;
    }

    /// A scene reset drops whatever motion was under way and starts the episode afresh; a
    /// request sent again (same stamp) is answered again but laid out once.
    fn on_reset(&mut self, request: SceneReset) -> Result<()> {
        if self.last_reset == Some(request.header.stamp) {
            return self.out.ready(request.seed, self.last_reset_done);
        }
        self.last_reset = Some(request.header.stamp);
        self.robot.reset_scene(request.seed)?;
        self.report.resets += 1;
        self.incoming = Incoming::default();
        let stamp = self.out.frame(&mut self.robot, &mut self.report)?;
        self.last_reset_done = stamp;
        let status = self
            .robot
            .status(stamp, self.last_motion, self.last_targets, true, false);
        self.out.status(status)?;
        self.out.ready(request.seed, stamp)?;
        self.frame_later();
        Ok(())
    }

    /// Plays a complete motion on the simulated clock (streaming frames while the arm moves),
    /// lets go if it ends holding, and reports it done.
    fn on_motion(&mut self) -> Result<()> {
        let incoming = std::mem::take(&mut self.incoming);
        let (end, _) = incoming.end.expect("a ready motion has its end mark");
        let motion = CellMotion::of_messages(&incoming.targets, &incoming.grippers, &end);
        let (out, report) = (&self.out, &mut self.report);
        let period = self.robot.options.frame_period;
        let next_frame = &mut self.next_frame;
        let played = self.robot.play_motion(&motion, |robot, _| {
            if Instant::now() >= *next_frame {
                // the camera streams while the arm moves (in view, over the object)
                out.frame(robot, report)?;
                *next_frame = Instant::now() + period;
            }
            Ok::<(), crate::error::RealError>(())
        })?;
        if self.robot.held.is_some() {
            // a motion that ends holding lets go, so the scene can settle
            let open = self.robot.config.gripper.open_width;
            self.robot.execute_gripper(&GripperCommand {
                position: open,
                max_effort: 0.0,
            });
        }
        self.report.targets += u64::from(played.targets);
        self.report.grasps += u32::from(played.grasped);
        self.report.motions += 1;
        let stamp = self.out.frame(&mut self.robot, &mut self.report)?;
        (self.last_motion, self.last_targets) = (end.motion, played.targets);
        let status = self
            .robot
            .status(stamp, end.motion, played.targets, true, played.grasped);
        self.out.status(status)?;
        self.frame_later();
        Ok(())
    }

    /// Nothing to play: a frame and the status every frame period (not done while a motion's
    /// messages are still arriving).
    fn on_idle(&mut self) -> Result<()> {
        if !self.frame_due() {
            return Ok(());
        }
        let stamp = self.out.frame(&mut self.robot, &mut self.report)?;
        let idle = self.incoming.is_empty();
        let status = self
            .robot
            .status(stamp, self.last_motion, self.last_targets, idle, false);
        self.out.status(status)?;
        self.frame_later();
        Ok(())
    }
}

impl SimRobot {
    /// Serves the topic contract until `options.run_for` has passed or `stop` is set.
    pub fn serve(self, stop: &AtomicBool) -> Result<ServeReport> {
        let t = self.config.topics.clone();
        let mut link = RosLink::new(&self.options.link)?;
        let out = Outputs {
            color: link.publisher::<Image>(&t.color, contract::COLOR.qos)?,
            depth: link.publisher::<Image>(&t.depth, contract::DEPTH.qos)?,
            info: link.publisher::<CameraInfo>(&t.camera_info, contract::CAMERA_INFO.qos)?,
            status: link.publisher::<RobotStatus>(&t.status, contract::STATUS.qos)?,
            ready: t
                .scene_ready
                .as_ref()
                .map(|topic| link.publisher::<SceneReset>(topic, contract::SCENE_READY.qos))
                .transpose()?,
            topics: t.clone(),
        };
        let inputs = Inputs {
            targets: link.subscription(&t.ee_target, contract::EE_TARGET.qos)?,
            grippers: link.subscription(&t.gripper, contract::GRIPPER.qos)?,
            ends: link.subscription(&t.motion, contract::MOTION.qos)?,
            resets: t
                .scene_reset
                .as_ref()
                .map(|topic| link.subscription(topic, contract::SCENE_RESET.qos))
                .transpose()?,
        };
        let (run_for, start) = (self.options.run_for, Instant::now());
        let mut cell = Cell {
            robot: self,
            out,
            report: ServeReport::default(),
            incoming: Incoming::default(),
            last_motion: 0,
            last_targets: 0,
            last_reset: None,
            last_reset_done: Time::default(),
            next_frame: Instant::now(),
        };
        while start.elapsed() < run_for && !stop.load(Ordering::Relaxed) {
            let incoming = &mut cell.incoming;
            incoming
                .targets
                .extend(drain(&inputs.targets, &t.ee_target)?);
            for command in drain(&inputs.grippers, &t.gripper)? {
                incoming.grippers.push((incoming.targets.len(), command));
            }
            if let Some(end) = drain(&inputs.ends, &t.motion)?.pop() {
                incoming.end = Some((end, Instant::now()));
            }
            let reset = match (&inputs.resets, &t.scene_reset) {
                (Some(sub), Some(topic)) => drain(sub, topic)?.pop(),
                _ => None,
            };
            if let Some(request) = reset {
                cell.on_reset(request)?;
            } else if cell.incoming.ready() {
                cell.on_motion()?;
            } else {
                cell.on_idle()?;
                std::thread::sleep(Duration::from_millis(1));
            }
        }
        cell.report.endpoints = link.endpoints().to_vec();
        Ok(cell.report)
    }
}
