//! The oracle's state machine: one state per stage of the task's plan; in each it detects
//! keypoints in the current observation and emits pick-and-pull actions until the grasped
//! element is at the stage's target (or the stage's action limit is reached), then moves on.

use drape_envs::Observation;
use drape_envs::scenes::SceneSpec;
use drape_envs::tasks::TrackingTask;
use serde::{Deserialize, Serialize};

use crate::error::{OracleError, Result};
use crate::keypoints::{Keypoint, cloth_corners, rope_endpoints};
use crate::plans::{Grab, Stage, Target, stages};
use crate::view::{PlannedPull, View};

/// Most actions the oracle spends on one stage.
pub const MAX_ACTIONS_PER_STAGE: usize = 3;
/// A stage is done once the grasped element was put down this close to its target (metres).
pub const TARGET_TOLERANCE: f64 = 0.01;

/// What the oracle wants next.
#[derive(Debug, Clone, PartialEq)]
pub enum Decision {
    /// Carry out this action.
    Act(OracleAction),
    /// Stage `n` (0-based) is complete: record the observation.
    StageDone(usize),
    /// Every stage is complete.
    Finished,
}

/// An action of the oracle with where it came from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OracleAction {
    /// The stage it belongs to (0-based).
    pub stage: usize,
    /// The action.
    pub action: drape_envs::PickPull,
    /// The pick pixel.
    pub pick: Keypoint,
    /// The intended place point (world x, y).
    pub place: [f64; 2],
}

/// The rope's frame as first seen: the grasped endpoint, the unit axis towards it from the
/// other end, and the axis turned 90° counter-clockwise.
#[derive(Debug, Clone, Copy)]
struct RopeFrame {
    origin: [f64; 2],
    along: [f64; 2],
    across: [f64; 2],
}

/// The oracle for one task and scene.
#[derive(Debug, Clone)]
pub struct StateMachine {
    task: TrackingTask,
    view: View,
    plan: Vec<Stage>,
    stage: usize,
    actions_in_stage: usize,
    held: Option<[f64; 2]>,
    centre: Option<[f64; 2]>,
    rope: Option<RopeFrame>,
}

impl StateMachine {
    /// The oracle of `task` in `scene` seen at `size`×`size` pixels.
    pub fn new(task: TrackingTask, scene: &SceneSpec, size: usize) -> Self {
        Self {
            task,
            view: View::new(scene, size),
            plan: stages(task),
            stage: 0,
            actions_in_stage: 0,
            held: None,
            centre: None,
            rope: None,
        }
    }

    /// The task.
    pub fn task(&self) -> TrackingTask {
        self.task
    }

    /// The pixel/world mapping it uses.
    pub fn view(&self) -> &View {
        &self.view
    }

    /// The stage now running (0-based; equal to the number of stages when finished).
    pub fn stage(&self) -> usize {
        self.stage
    }

    /// Decides what to do on `obs`.
    pub fn next(&mut self, obs: &Observation) -> Result<Decision> {
        if self.stage >= self.plan.len() {
            return Ok(Decision::Finished);
        }
        if self.centre.is_none() {
            self.centre = Some(self.mask_centre(obs)?);
        }
        let stage = self.plan[self.stage];
        let target = self.target(obs, stage.target)?;
        let arrived = self
            .held
            .is_some_and(|h| dist(h, target) <= TARGET_TOLERANCE);
        if self.actions_in_stage > 0 && (arrived || self.actions_in_stage >= MAX_ACTIONS_PER_STAGE)
        {
            let done = self.stage;
            self.stage += 1;
            self.actions_in_stage = 0;
            return Ok(Decision::StageDone(done));
        }
        // within a stage, later actions continue with the element already held
        let grab = if self.actions_in_stage > 0 {
            Grab::Held
        } else {
            stage.grab
        };
        let pick = self.grasp_point(obs, grab)?;
        let PlannedPull {
            action,
            pick,
            place,
        } = self.view.pull(pick, target, stage.layer, stage.lift);
        self.held = Some(place);
        self.actions_in_stage += 1;
        Ok(Decision::Act(OracleAction {
            stage: self.stage,
            action,
            pick,
            place,
        }))
    }

    fn mask_centre(&self, obs: &Observation) -> Result<[f64; 2]> {
        let (mut su, mut sv, mut n) = (0.0, 0.0, 0usize);
        for ((r, c), m) in obs.mask.indexed_iter() {
            if *m != 0 {
                su += c as f64 + 0.5;
                sv += r as f64 + 0.5;
                n += 1;
            }
        }
        if n == 0 {
            return Err(self.lost("the object is not in view"));
        }
        Ok(self.view.table_xy(su / n as f64, sv / n as f64))
    }

    fn lost(&self, what: &str) -> OracleError {
        OracleError::Detection {
            task: self.task.name().into(),
            stage: self.stage,
            reason: what.into(),
        }
    }

    fn corner(&self, obs: &Observation, c: crate::keypoints::FrameCorner) -> Result<Keypoint> {
        cloth_corners(obs)
            .map(|k| k[c.index()])
            .ok_or_else(|| self.lost("no cloth pixels to find corners on"))
    }

    fn grasp_point(&mut self, obs: &Observation, grab: Grab) -> Result<Keypoint> {
        match grab {
            Grab::Corner(c) => self.corner(obs, c),
            Grab::RopeEnd => {
                let [a, b] =
                    rope_endpoints(obs).ok_or_else(|| self.lost("no rope pixels in view"))?;
                let (end, other) = if a.col >= b.col { (a, b) } else { (b, a) };
                let (e, o) = (self.view.point(&end), self.view.point(&other));
                let len = ((e[0] - o[0]).powi(2) + (e[1] - o[1]).powi(2))
                    .sqrt()
                    .max(1e-9);
                let along = [(e[0] - o[0]) / len, (e[1] - o[1]) / len];
                self.rope = Some(RopeFrame {
                    origin: [e[0], e[1]],
                    along,
                    across: [-along[1], along[0]],
                });
                Ok(end)
            }
            Grab::Held => {
                let held = self
                    .held
                    .ok_or_else(|| self.lost("a stage holds on before anything was grasped"))?;
                self.view
                    .snap(obs, self.view.pixel_of(held))
                    .ok_or_else(|| self.lost("the object is not in view"))
            }
        }
    }

    fn target(&mut self, obs: &Observation, target: Target) -> Result<[f64; 2]> {
        match target {
            Target::Corner(c) => {
                let k = self.corner(obs, c)?;
                let p = self.view.point(&k);
                Ok([p[0], p[1]])
            }
            Target::Centre => Ok(self.centre.expect("set on the first observation")),
            Target::Rope { along, across } => {
                if self.rope.is_none() {
                    // the frame is fixed when the endpoint is first grasped
                    self.grasp_point(obs, Grab::RopeEnd)?;
                }
                let f = self.rope.expect("set above");
                Ok([
                    f.origin[0] + along * f.along[0] + across * f.across[0],
                    f.origin[1] + along * f.along[1] + across * f.across[1],
                ])
            }
        }
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}
