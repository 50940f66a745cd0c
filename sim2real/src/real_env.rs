//! `RealEnv`: the real cell behind drape's [`Env`] trait, with the simulator's observation
//! (64×64 `rgb`, `depth`, `mask`) and [`PickPull`] action.
//!
//! - `reset`: waits for the robot's status (where the arm is) and a camera frame, detects the
//!   AprilTag (the calibration of the episode), and observes. On a real cell the seed is
//!   ignored: the real world draws its own start (the operator lays it out). A simulated cell
//!   (one with `topics.scene_reset`) is asked to lay out the simulator's start of the seed
//!   first, so its episodes start where the simulator's do. A real cell has no saved states,
//!   so `RealEnv` is no [`StatefulEnv`](drape_envs::StatefulEnv).
//! - `step`: maps the action to pick and place points in the robot base frame exactly as the
//!   simulator does ([`actions`](crate::actions)); a pick pixel off the object mask grasps
//!   nothing in the simulator, so nothing moves here either. Otherwise it plans the pick and
//!   place ([`motion`](crate::motion)), checks every waypoint against the safety envelope and,
//!   for a cell with an arm model, every target against the arm's reach
//!   ([`panda`](crate::panda)) (an unsafe plan is a [`RealError::Unsafe`] and nothing is
//!   published), streams the targets at
//!   the configured rate with the gripper commands, sends the motion's end mark, waits for the
//!   robot's done status, and observes the frames stamped at or after it.
//! - Reward and info as the simulator: the mask IoU to the goal, when one is given.
//!
//! Every wait is bounded by the configured timeouts. Each episode is recorded to a ROS 2 bag
//! (every message received or published, and the `/drape/episode` events) under
//! [`RealEnvOptions::bag_dir`]. Errors reach `Env` callers as
//! [`EnvError::Backend`] holding the [`RealError`].

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use drape_envs::metrics::iou;
use drape_envs::scenes::{PullParams, SceneKind};
use drape_envs::{
    Camera, Env, EnvError, GoalEnv, Info, Observation, ObservationSpace, PickPull, PickPullSpace,
    Step,
};
use opencv::core::Rect;
use ros2_client::{Publisher, Subscription};
use serde_json::json;

use crate::actions::{PickPlace, pick_place, task_camera};
use crate::calibration::detect_tag;
use crate::camera_msgs;
use crate::config::{ArmModel, CameraInfoSource, RealConfig};
use crate::contract;
use crate::error::{RealError, Result};
use crate::frames::{FramePair, FrameSource};
use crate::geometry::{Calibration, Vec3};
use crate::motion::{Trajectory, pick_and_place};
use crate::msgs::{
    EpisodeEvent, GripperCommand, Header, MotionEnd, Point, Pose, PoseStamped, Quaternion,
    RobotStatus, SceneReset, Time,
};
use crate::panda::{Panda, Q_READY};
use crate::perception::{Frame, Segmentation, observe};
use crate::recorder::{Channel, Recorder};
use crate::ros::{Endpoint, LinkOptions, RosLink, drain, now, publish};
use crate::safety::Envelope;

/// Frame id of the targets (the robot base frame).
pub const BASE_FRAME: &str = "base";

/// How the env joins the cell.
#[derive(Debug, Clone)]
pub struct RealEnvOptions {
    /// The ROS 2 link.
    pub link: LinkOptions,
    /// The simulator scene whose pull parameters (γ, reach, lift range, workspace half) the
    /// actions use, so a policy trained in simulation means the same motion here.
    pub scene: SceneKind,
    /// Episode bags go to `bag_dir/episode_NNN`.
    pub bag_dir: PathBuf,
    /// The goal observation rewards are scored against (mask IoU), if any.
    pub goal: Option<Observation>,
    /// Perception thresholds.
    pub segmentation: Segmentation,
    /// When set (a Ctrl-C handler sets it), `step` starts no further action: it closes the
    /// episode's bag and returns [`RealError::Interrupted`]. An action under way always runs to
    /// its end, so the arm stops at rest.
    pub stop: Option<Arc<AtomicBool>>,
    /// What an action the safety envelope refuses does: `false`, `step` returns
    /// [`RealError::Unsafe`] (the episode cannot go on); `true`, nothing moves and the step
    /// returns the unchanged scene with `info["refused"]` saying why (a benchmark on a cell
    /// counts the refusal against the agent and goes on). Nothing is published either way.
    pub refuse_unsafe: bool,
}

/// What the env knows after observing.
#[derive(Debug, Clone)]
struct Seen {
    obs: Observation,
    frame: Frame,
    intrinsics: crate::geometry::Intrinsics,
    distortion: Vec<f64>,
    stamp: Time,
}

/// The real cell as an [`Env`] and a [`GoalEnv`]. It cannot be put into a saved state, so it is
/// no [`StatefulEnv`](drape_envs::StatefulEnv): code that needs one does not compile with it.
///
/// ```compile_fail
/// fn needs_saved_states<E: drape_envs::StatefulEnv>() {}
/// needs_saved_states::<drape_sim2real::real_env::RealEnv>();
/// ```
///
/// It runs every unprivileged agent:
///
/// ```
/// fn runs_agents<E: drape_envs::PickPullEnv>() {}
/// runs_agents::<drape_sim2real::real_env::RealEnv>();
/// ```
pub struct RealEnv {
    config: RealConfig,
    options: RealEnvOptions,
    pull: PullParams,
    envelope: Envelope,
    link: RosLink,
    frames: FrameSource,
    target_pub: Publisher<PoseStamped>,
    gripper_pub: Publisher<GripperCommand>,
    motion_pub: Publisher<MotionEnd>,
    reset_pub: Option<Publisher<SceneReset>>,
    ready_sub: Option<Subscription<SceneReset>>,
    status_sub: Subscription<RobotStatus>,
    recorder: Option<Recorder>,
    last_bag: Option<PathBuf>,
    calibration: Option<Calibration>,
    camera: Option<Camera>,
    seen: Option<Seen>,
    arm: Option<Vec3>,
    motions: u32,
    elapsed: usize,
    needs_reset: bool,
}

impl std::fmt::Debug for RealEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RealEnv")
            .field("options", &self.options)
            .field("elapsed", &self.elapsed)
            .finish_non_exhaustive()
    }
}

/// The end effector pointing straight down: 180° about x, `(x, y, z, w) = (1, 0, 0, 0)`.
pub const DOWN: Quaternion = Quaternion {
    x: 1.0,
    y: 0.0,
    z: 0.0,
    w: 0.0,
};

/// An end-effector target of the stream: `position` in the base frame, fingertips pointing
/// down, due at `stamp`.
pub fn ee_target(stamp: Time, position: Vec3) -> PoseStamped {
    PoseStamped {
        header: Header {
            stamp,
            frame_id: BASE_FRAME.into(),
        },
        pose: Pose {
            position: Point {
                x: position[0],
                y: position[1],
                z: position[2],
            },
            orientation: DOWN,
        },
    }
}

fn secs(t: Time) -> f64 {
    t.as_secs_f64()
}

impl RealEnv {
    /// Joins the ROS 2 graph and creates the publishers and subscriptions of the topic contract.
    /// Nothing is sent until a step.
    pub fn new(config: RealConfig, options: RealEnvOptions) -> Result<Self> {
        config.validate()?;
        let mut link = RosLink::new(&options.link)?;
        let t = config.topics.clone();
        let frames = FrameSource::new(&mut link, &t)?;
        let target_pub = link.publisher(&t.ee_target, contract::EE_TARGET.qos)?;
        let gripper_pub = link.publisher(&t.gripper, contract::GRIPPER.qos)?;
        let motion_pub = link.publisher(&t.motion, contract::MOTION.qos)?;
        let status_sub = link.subscription(&t.status, contract::STATUS.qos)?;
        let reset_pub = t
            .scene_reset
            .as_ref()
            .map(|topic| link.publisher(topic, contract::SCENE_RESET.qos))
            .transpose()?;
        let ready_sub = t
            .scene_ready
            .as_ref()
            .map(|topic| link.subscription(topic, contract::SCENE_READY.qos))
            .transpose()?;
        Ok(Self {
            pull: options.scene.spec().pull,
            envelope: Envelope::new(config.workspace),
            config,
            options,
            link,
            frames,
            target_pub,
            gripper_pub,
            motion_pub,
            reset_pub,
            ready_sub,
            status_sub,
            recorder: None,
            last_bag: None,
            calibration: None,
            camera: None,
            seen: None,
            arm: None,
            motions: 0,
            elapsed: 0,
            needs_reset: true,
        })
    }

    /// Replaces the goal rewards are scored against (a task whose goal changes with the
    /// episode, or a goal captured from the cell); it holds from the next observation on.
    pub fn set_goal(&mut self, goal: Option<Observation>) {
        self.options.goal = goal;
    }

    /// The publishers and subscriptions the env created (the contract test checks them).
    pub fn endpoints(&self) -> &[Endpoint] {
        self.link.endpoints()
    }

    /// Whether the cell lays out a seed's start on reset (a simulated cell, with
    /// `topics.scene_reset`); a real cell's operator resets the scene instead.
    pub fn resets_scene(&self) -> bool {
        self.reset_pub.is_some()
    }

    /// The calibration of the current episode (from the tag seen at reset).
    pub fn calibration(&self) -> Option<&Calibration> {
        self.calibration.as_ref()
    }

    /// The bag folder of the current episode, once it is finished ([`RealEnv::finish_episode`]
    /// or the next reset), or of the last finished one.
    pub fn last_bag(&self) -> Option<&PathBuf> {
        self.last_bag.as_ref()
    }

    /// Finishes the current episode's bag; returns its folder (`None` with no episode open).
    pub fn finish_episode(&mut self) -> Result<Option<PathBuf>> {
        match self.recorder.take() {
            Some(r) => {
                let dir = r.finish()?;
                self.last_bag = Some(dir.clone());
                Ok(Some(dir))
            }
            None => Ok(None),
        }
    }

    fn record<M: crate::msgs::RosMessage>(&mut self, channel: Channel, m: &M) -> Result<()> {
        match self.recorder.as_mut() {
            Some(r) => r.record(channel, m),
            None => Ok(()),
        }
    }

    /// Waits at most `timeout` for a status matching `want`, recording every status taken.
    fn wait_status(
        &mut self,
        timeout: Duration,
        what: &str,
        want: impl Fn(&RobotStatus) -> bool,
    ) -> Result<RobotStatus> {
        let start = Instant::now();
        let topic = self.config.topics.status.clone();
        loop {
            for m in drain(&self.status_sub, &topic)? {
                self.record(Channel::Status, &m)?;
                if want(&m) {
                    return Ok(m);
                }
            }
            if start.elapsed() >= timeout {
                return Err(RealError::Timeout {
                    what: what.into(),
                    topic,
                    waited_s: start.elapsed().as_secs_f64(),
                    hint: "is the robot node running on the same ROS_DOMAIN_ID and does it publish its status? raise timeouts.motion_slack for a slow robot".into(),
                });
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    /// Sends the scene reset `request` and waits at most `timeout` for the simulated cell's
    /// answer; returns its stamp. The request is sent again each second until answered (a
    /// request lost before the cell's subscription matched is not lost for good); the cell
    /// lays out one start per request stamp.
    fn wait_ready(&self, request: &SceneReset, timeout: Duration) -> Result<Time> {
        let (Some(reset_pub), Some(reset_topic)) =
            (&self.reset_pub, &self.config.topics.scene_reset)
        else {
            return Ok(request.header.stamp);
        };
        let (seed, requested) = (request.seed, request.header.stamp);
        let (Some(sub), Some(topic)) = (&self.ready_sub, &self.config.topics.scene_ready) else {
            publish(reset_pub, reset_topic, request.clone())?;
            return Ok(requested);
        };
        let start = Instant::now();
        let mut sent: Option<Instant> = None;
        loop {
            if sent.is_none_or(|t| t.elapsed() >= Duration::from_secs(1)) {
                publish(reset_pub, reset_topic, request.clone())?;
                sent = Some(Instant::now());
            }
            for m in drain(sub, topic)? {
                if m.seed == seed && m.header.stamp >= requested {
                    return Ok(m.header.stamp);
                }
            }
            if start.elapsed() >= timeout {
                return Err(RealError::Timeout {
                    what: format!("answer to the scene reset of seed {seed}"),
                    topic: topic.clone(),
                    waited_s: start.elapsed().as_secs_f64(),
                    hint: "is the simulated cell running on the same ROS_DOMAIN_ID, with the same topics.scene_reset and topics.scene_ready?".into(),
                });
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    /// Waits for frames stamped at or after `since` and runs perception on them.
    fn observe_since(&mut self, since: Time) -> Result<Seen> {
        let need_info = matches!(self.config.camera, CameraInfoSource::Topic);
        let timeout = Duration::from_secs_f64(self.config.timeouts.image);
        let FramePair { color, depth, info } =
            self.frames
                .wait_pair(since, timeout, need_info, &mut self.recorder)?;
        let (intrinsics, distortion) = match &self.config.camera {
            CameraInfoSource::Inline { intrinsics } => (*intrinsics, Vec::new()),
            CameraInfoSource::Topic => camera_msgs::intrinsics(info.as_ref().expect("waited for"))?,
        };
        let frame = camera_msgs::frame(&color, &depth, self.config.depth_scale)?;
        let c = &self.config.crop;
        let crop = Rect::new(c.x as i32, c.y as i32, c.size as i32, c.size as i32);
        let (obs, _) = observe(
            &frame,
            &intrinsics,
            &distortion,
            crop,
            self.config.image_size as usize,
            &self.options.segmentation,
        )?;
        Ok(Seen {
            obs,
            frame,
            intrinsics,
            distortion,
            stamp: color.header.stamp,
        })
    }

    /// Detects the tag in the frame just seen: the episode's calibration and task camera.
    fn calibrate(&mut self, seen: &Seen) -> Result<()> {
        let f = &seen.frame;
        let camera_t_tag = detect_tag(
            &f.rgb,
            f.width,
            f.height,
            &seen.intrinsics,
            &seen.distortion,
            &self.config.tag,
        )?;
        let cal = Calibration {
            intrinsics: seen.intrinsics,
            camera_t_tag,
            base_t_tag: self.config.base_t_tag.pose()?,
        };
        let c = &self.config.crop;
        let map = crate::geometry::ImageMap {
            crop_x: c.x,
            crop_y: c.y,
            scale: f64::from(c.size) / f64::from(self.config.image_size),
        };
        self.camera = Some(task_camera(
            &cal,
            &map,
            self.config.image_size as usize,
            &self.config.workspace,
        ));
        self.calibration = Some(cal);
        Ok(())
    }

    fn event(&mut self, event: &str, action: [f32; 6], stamp: Time) -> Result<()> {
        let e = EpisodeEvent {
            header: Header {
                stamp,
                frame_id: String::new(),
            },
            event: event.into(),
            step: self.elapsed as u32,
            action,
        };
        self.record(Channel::Episode, &e)
    }

    fn score(&self, obs: &Observation, info: &mut Info) -> f64 {
        info.insert("mask_area".into(), json!(obs.mask_area()));
        match &self.options.goal {
            Some(goal) => {
                let s = iou(&obs.mask, &goal.mask);
                info.insert("iou".into(), json!(s));
                s
            }
            None => 0.0,
        }
    }

    /// [`Env::reset`] with the real-robot error type: on a simulated cell `seed` picks the
    /// start it lays out; on a real cell it is ignored.
    pub fn try_reset(&mut self, seed: Option<u64>) -> Result<(Observation, Info)> {
        self.finish_episode()?;
        self.recorder = Some(Recorder::start(&self.options.bag_dir, &self.config.topics)?);
        let wait =
            Duration::from_secs_f64(self.config.timeouts.image + self.config.timeouts.motion_slack);
        // statuses from before a scene reset describe the old scene: wait for the cell's answer
        // to this request, then for a status no older than it
        let mut after = Time::default();
        if let (Some(seed), true) = (seed, self.reset_pub.is_some()) {
            after = now();
            let request = SceneReset {
                header: Header {
                    stamp: after,
                    frame_id: String::new(),
                },
                seed,
            };
            after = self.wait_ready(&request, wait)?;
        }
        let status = self.wait_status(wait, "an idle status (done = true)", |s| {
            s.done && s.header.stamp >= after
        })?;
        let p = status.position;
        self.arm = Some([p.x, p.y, p.z]);
        let seen = self.observe_since(status.header.stamp)?;
        self.calibrate(&seen)?;
        self.elapsed = 0;
        self.event("reset", [0.0; 6], seen.stamp)?;
        let mut info = Info::new();
        self.score(&seen.obs, &mut info);
        if let Some(cal) = &self.calibration {
            info.insert("camera_t_tag".into(), json!(cal.camera_t_tag));
        }
        info.insert("stamp".into(), json!(secs(seen.stamp)));
        let obs = seen.obs.clone();
        self.seen = Some(seen);
        self.needs_reset = false;
        Ok((obs, info))
    }

    /// The pick and place of `action` on the current observation, in the base frame.
    pub fn plan(&self, action: &PickPull) -> Result<(PickPlace, Trajectory)> {
        let (Some(seen), Some(camera), Some(arm)) = (&self.seen, &self.camera, self.arm) else {
            return Err(RealError::Config(
                "plan() before reset(): call reset() first".into(),
            ));
        };
        let pp = pick_place(
            action,
            &seen.obs,
            camera,
            &self.pull,
            &self.config.workspace,
        );
        let traj = pick_and_place(
            arm,
            pp.pick,
            pp.place,
            pp.lift,
            &self.config.motion,
            &self.config.gripper,
            &self.envelope,
        )?;
        if self.config.arm == Some(ArmModel::FrankaPanda) {
            let points: Vec<Vec3> = traj.samples.iter().map(|s| s.position).collect();
            Panda::check_path(&points, &Q_READY).map_err(|(k, point)| RealError::Unsafe {
                point,
                reason: format!(
                    "the Franka Panda cannot reach it with the fingertips pointing down within its joint limits (target {} of {} of the motion)",
                    k + 1,
                    points.len()
                ),
            })?;
        }
        Ok((pp, traj))
    }

    /// Streams a trajectory in real time, then its end mark; returns the motion number.
    /// Each target is stamped with the time it is due (the motion's start plus the sample's
    /// time, to the nanosecond), not when a busy machine got round to sending it, so a cell
    /// that plays the stamps plays the planned motion.
    fn stream(&mut self, traj: &Trajectory) -> Result<u32> {
        self.motions += 1;
        let t = self.config.topics.clone();
        let start = Instant::now();
        let start_stamp = now();
        let mut grippers = Vec::new();
        for (k, s) in traj.samples.iter().enumerate() {
            let at = start + Duration::from_secs_f64(s.t);
            if let Some(wait) = at.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
            let target = ee_target(start_stamp.after_secs(s.t), s.position);
            publish(&self.target_pub, &t.ee_target, target.clone())?;
            self.record(Channel::Target, &target)?;
            if let Some(g) = s.gripper {
                let cmd = GripperCommand {
                    position: g.width,
                    max_effort: g.force,
                };
                publish(&self.gripper_pub, &t.gripper, cmd)?;
                self.record(Channel::Gripper, &cmd)?;
                grippers.push(k as u32 + 1);
            }
        }
        let end = MotionEnd {
            header: Header {
                stamp: now(),
                frame_id: BASE_FRAME.into(),
            },
            motion: self.motions,
            targets: traj.samples.len() as u32,
            grippers,
        };
        publish(&self.motion_pub, &t.motion, end.clone())?;
        self.record(Channel::Motion, &end)?;
        Ok(self.motions)
    }

    /// [`Env::step`] with the real-robot error type.
    pub fn try_step(&mut self, action: &PickPull) -> Result<Step<Observation>> {
        if self.needs_reset {
            return Err(RealError::Config(
                "step() before reset() or after the episode ended: call reset() first".into(),
            ));
        }
        action
            .validate()
            .map_err(|e| RealError::Config(e.to_string()))?;
        if self
            .options
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
        {
            self.finish_episode()?;
            self.needs_reset = true;
            return Err(RealError::Interrupted { step: self.elapsed });
        }
        let mut info = Info::new();
        let planned = match self.plan(action) {
            Ok(planned) => Some(planned),
            Err(e @ RealError::Unsafe { .. }) if self.options.refuse_unsafe => {
                info.insert("refused".into(), json!(e.to_string()));
                None
            }
            Err(e) => return Err(e),
        };
        if let Some((pp, _)) = &planned {
            info.insert("pick".into(), json!(pp.pick));
            info.insert("place".into(), json!(pp.place));
            info.insert("lift".into(), json!(pp.lift));
        }
        let seen = self.seen.as_ref().expect("reset before");
        let on_object = planned
            .as_ref()
            .is_some_and(|(pp, _)| seen.obs.mask[[pp.pixel.1, pp.pixel.0]] != 0);
        let since = if let Some((_, traj)) = planned.as_ref().filter(|_| on_object) {
            let started = Instant::now();
            let motion = self.stream(traj)?;
            let slack = Duration::from_secs_f64(self.config.timeouts.motion_slack);
            let status =
                self.wait_status(slack, &format!("the done status of motion {motion}"), |s| {
                    s.done && s.motion == motion
                })?;
            if status.targets as usize != traj.samples.len() {
                return Err(RealError::Ros(format!(
                    "the robot executed {} of the {} targets of motion {motion}; check the target topic's QoS (reliable) and the network",
                    status.targets,
                    traj.samples.len()
                )));
            }
            let p = status.position;
            self.arm = Some([p.x, p.y, p.z]);
            info.insert("grasped".into(), json!(status.grasped));
            info.insert("targets".into(), json!(traj.samples.len()));
            info.insert("motion_s".into(), json!(traj.duration()));
            info.insert("wall_s".into(), json!(started.elapsed().as_secs_f64()));
            status.header.stamp
        } else {
            info.insert("grasped".into(), json!(false));
            if let Some((pp, _)) = &planned {
                info.insert(
                    "miss_reason".into(),
                    json!(format!(
                        "pick pixel (col {}, row {}) is not on the object",
                        pp.pixel.0, pp.pixel.1
                    )),
                );
            }
            now()
        };
        let seen = self.observe_since(since)?;
        self.elapsed += 1;
        self.event("step", action.0, seen.stamp)?;
        let reward = self.score(&seen.obs, &mut info);
        info.insert("stamp".into(), json!(secs(seen.stamp)));
        let terminated = seen.obs.mask_area() == 0;
        self.needs_reset = terminated;
        let obs = seen.obs.clone();
        self.seen = Some(seen);
        Ok(Step {
            obs,
            reward,
            terminated,
            truncated: false,
            info,
        })
    }
}

impl Drop for RealEnv {
    fn drop(&mut self) {
        if let Err(e) = self.finish_episode() {
            eprintln!("RealEnv: the episode's bag could not be finished: {e}");
        }
    }
}

impl Env for RealEnv {
    type Obs = Observation;
    type Act = PickPull;
    type ObsSpace = ObservationSpace;
    type ActSpace = PickPullSpace;

    type Frame = Observation;

    /// On a real cell the seed is ignored (the real world draws its own start); a simulated
    /// cell lays out the simulator's start of the seed.
    fn reset(&mut self, seed: Option<u64>) -> drape_envs::Result<(Observation, Info)> {
        Ok(self.try_reset(seed)?)
    }

    fn step(&mut self, action: &PickPull) -> drape_envs::Result<Step<Observation>> {
        action.validate()?;
        Ok(self.try_step(action)?)
    }

    fn observation_space(&self) -> ObservationSpace {
        let n = self.config.image_size as usize;
        ObservationSpace {
            height: n,
            width: n,
            max_depth: 10.0,
        }
    }

    fn action_space(&self) -> PickPullSpace {
        PickPullSpace
    }

    /// Perception of the last frame at `size`×`size` (at most the crop's side).
    fn render(&mut self, size: usize) -> drape_envs::Result<Observation> {
        let seen = self
            .seen
            .as_ref()
            .ok_or(EnvError::NeedsReset("render() before the first reset()"))?;
        let c = &self.config.crop;
        if size < 16 || size > c.size as usize {
            return Err(EnvError::Config(format!(
                "render size {size} is not allowed; use 16 to the crop's side ({})",
                c.size
            )));
        }
        let crop = Rect::new(c.x as i32, c.y as i32, c.size as i32, c.size as i32);
        let (obs, _) = observe(
            &seen.frame,
            &seen.intrinsics,
            &seen.distortion,
            crop,
            size,
            &self.options.segmentation,
        )
        .map_err(EnvError::from)?;
        Ok(obs)
    }

    fn elapsed_steps(&self) -> usize {
        self.elapsed
    }
}

/// The goal given in [`RealEnvOptions::goal`]. A real cell cannot be set to a saved state: it
/// is not a [`StatefulEnv`](drape_envs::StatefulEnv).
impl GoalEnv for RealEnv {
    fn goal(&self) -> Option<&Observation> {
        self.options.goal.as_ref()
    }
}
