//! `BagReplayEnv`: a recorded real episode replayed offline through the same perception.
//!
//! The bag's `/drape/episode` events say which colour and depth frames (by stamp) each
//! observation of the episode was made from, and which action each step took. `reset` returns
//! the reset observation, recomputed from the recorded frames with the configuration's crop and
//! the given segmentation (so perception changes can be evaluated on real data); `step` returns
//! the next recorded observation and checks that the action given is the recorded one (each
//! component within [`ACTION_TOLERANCE`]; another action is a [`RealError::Replay`], since the
//! recording cannot show what a different action would have done). After the last recorded step
//! the episode is truncated. Rewards are the mask IoU to the goal, when one is given.

use std::path::Path;

use drape_envs::metrics::iou;
use drape_envs::{
    Env, EnvError, GoalEnv, Info, Observation, ObservationSpace, PickPull, PickPullSpace, Step,
};
use opencv::core::Rect;
use serde_json::json;

use crate::bag::read_topic;
use crate::camera_msgs;
use crate::config::{CameraInfoSource, RealConfig};
use crate::error::{RealError, Result};
use crate::msgs::{CameraInfo, EpisodeEvent, Image};
use crate::perception::{Segmentation, observe};
use crate::recorder::EPISODE_TOPIC;

/// Largest difference per action component between a replayed and the recorded action.
pub const ACTION_TOLERANCE: f32 = 1e-6;

/// A recorded episode as an [`Env`] and a [`GoalEnv`] (no
/// [`StatefulEnv`](drape_envs::StatefulEnv): a recording has no saved states).
///
/// ```compile_fail
/// fn needs_saved_states<E: drape_envs::StatefulEnv>() {}
/// needs_saved_states::<drape_sim2real::bag_replay::BagReplayEnv>();
/// ```
#[derive(Debug, Clone)]
pub struct BagReplayEnv {
    observations: Vec<Observation>,
    actions: Vec<PickPull>,
    goal: Option<Observation>,
    size: usize,
    elapsed: usize,
    started: bool,
}

impl BagReplayEnv {
    /// Reads the episode in `bag` (a folder written by `RealEnv`) and recomputes its
    /// observations with `config` and `segmentation`.
    pub fn open(
        bag: &Path,
        config: &RealConfig,
        segmentation: &Segmentation,
        goal: Option<Observation>,
    ) -> Result<Self> {
        let t = &config.topics;
        let events = read_topic::<EpisodeEvent>(bag, EPISODE_TOPIC)?;
        if events.first().is_none_or(|(_, e)| e.event != "reset") {
            return Err(RealError::Replay(format!(
                "{}: no reset event on {EPISODE_TOPIC}; replay a bag that RealEnv recorded",
                bag.display()
            )));
        }
        let colors = read_topic::<Image>(bag, &t.color)?;
        let depths = read_topic::<Image>(bag, &t.depth)?;
        let infos = read_topic::<CameraInfo>(bag, &t.camera_info)?;
        let c = &config.crop;
        let crop = Rect::new(c.x as i32, c.y as i32, c.size as i32, c.size as i32);
        let mut observations = Vec::new();
        let mut actions = Vec::new();
        for (k, (time, e)) in events.iter().enumerate() {
            let find = |images: &[(u64, Image)], topic: &str| {
                images
                    .iter()
                    .find(|(_, m)| m.header.stamp == e.header.stamp)
                    .map(|(_, m)| m.clone())
                    .ok_or_else(|| {
                        RealError::Replay(format!(
                            "{}: event {k} uses the frame stamped {:.3} s, which is not on {topic}",
                            bag.display(),
                            e.header.stamp.as_secs_f64()
                        ))
                    })
            };
            let color = find(&colors, &t.color)?;
            let depth = find(&depths, &t.depth)?;
            let (intrinsics, distortion) = match &config.camera {
                CameraInfoSource::Inline { intrinsics } => (*intrinsics, Vec::new()),
                CameraInfoSource::Topic => {
                    let info = infos
                        .iter()
                        .rev()
                        .find(|(ti, _)| ti <= time)
                        .map(|(_, m)| m)
                        .ok_or_else(|| {
                            RealError::Replay(format!(
                                "{}: no camera info on {} before event {k}; replay with camera.source = \"inline\"",
                                bag.display(),
                                t.camera_info
                            ))
                        })?;
                    camera_msgs::intrinsics(info)?
                }
            };
            let frame = camera_msgs::frame(&color, &depth, config.depth_scale)?;
            let (obs, _) = observe(
                &frame,
                &intrinsics,
                &distortion,
                crop,
                config.image_size as usize,
                segmentation,
            )?;
            observations.push(obs);
            if k > 0 {
                actions.push(PickPull(e.action));
            }
        }
        Ok(Self {
            observations,
            actions,
            goal,
            size: config.image_size as usize,
            elapsed: 0,
            started: false,
        })
    }

    /// The recorded actions, in order.
    pub fn recorded_actions(&self) -> &[PickPull] {
        &self.actions
    }

    /// The recorded observations (reset, then one per step), as perception makes them now.
    pub fn observations(&self) -> &[Observation] {
        &self.observations
    }

    fn info(&self, obs: &Observation) -> (f64, Info) {
        let mut info = Info::new();
        info.insert("mask_area".into(), json!(obs.mask_area()));
        let reward = self.goal.as_ref().map_or(0.0, |g| iou(&obs.mask, &g.mask));
        if self.goal.is_some() {
            info.insert("iou".into(), json!(reward));
        }
        (reward, info)
    }
}

impl Env for BagReplayEnv {
    type Obs = Observation;
    type Act = PickPull;
    type ObsSpace = ObservationSpace;
    type ActSpace = PickPullSpace;

    type Frame = Observation;

    /// Back to the recorded reset; the seed is ignored (the recording is the episode).
    fn reset(&mut self, _seed: Option<u64>) -> drape_envs::Result<(Observation, Info)> {
        self.elapsed = 0;
        self.started = true;
        let obs = self.observations[0].clone();
        let (_, info) = self.info(&obs);
        Ok((obs, info))
    }

    fn step(&mut self, action: &PickPull) -> drape_envs::Result<Step<Observation>> {
        if !self.started || self.elapsed >= self.actions.len() {
            return Err(EnvError::NeedsReset(if self.started {
                "step() after the recording's last step"
            } else {
                "step() before the first reset()"
            }));
        }
        action.validate()?;
        let want = self.actions[self.elapsed];
        if want
            .0
            .iter()
            .zip(&action.0)
            .any(|(a, b)| (a - b).abs() > ACTION_TOLERANCE)
        {
            return Err(RealError::Replay(format!(
                "step {} was recorded with action {:?}, not {:?}; a replay can only take the recorded actions (see recorded_actions())",
                self.elapsed, want.0, action.0
            ))
            .into());
        }
        self.elapsed += 1;
        let obs = self.observations[self.elapsed].clone();
        let (reward, mut info) = self.info(&obs);
        info.insert("recorded_step".into(), json!(self.elapsed));
        Ok(Step {
            terminated: obs.mask_area() == 0,
            truncated: self.elapsed == self.actions.len(),
            obs,
            reward,
            info,
        })
    }

    fn observation_space(&self) -> ObservationSpace {
        ObservationSpace {
            height: self.size,
            width: self.size,
            max_depth: 10.0,
        }
    }

    fn action_space(&self) -> PickPullSpace {
        PickPullSpace
    }

    /// The current recorded observation (replays keep only the configured size).
    fn render(&mut self, size: usize) -> drape_envs::Result<Observation> {
        if size != self.size {
            return Err(EnvError::Config(format!(
                "a replay renders only at the observation size {}, not {size}",
                self.size
            )));
        }
        Ok(self.observations[self.elapsed].clone())
    }

    fn elapsed_steps(&self) -> usize {
        self.elapsed
    }
}

/// The recorded goal. A replay has no saved states: it is not a
/// [`StatefulEnv`](drape_envs::StatefulEnv).
impl GoalEnv for BagReplayEnv {
    fn goal(&self) -> Option<&Observation> {
        self.goal.as_ref()
    }
}
