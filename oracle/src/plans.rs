//! The stages of each tracking task: which keypoint the oracle grasps and where it pulls it.
//!
//! Corners are named by the frame corner they are nearest to, so a plan works for any placement
//! of the cloth that keeps its corners nearest to "their" frame corners (turns up to about 40°).

use drape_envs::tasks::TrackingTask;
use serde::{Deserialize, Serialize};

use crate::keypoints::FrameCorner::{self, BottomLeft, BottomRight, TopLeft, TopRight};

/// What a stage grasps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Grab {
    /// The cloth corner nearest to this frame corner (top layer).
    Corner(FrameCorner),
    /// The rope endpoint farther along +x in the image (the right one).
    RopeEnd,
    /// The element the previous action put down (found again at the object pixel nearest to
    /// where it was placed).
    Held,
}

/// Where a stage pulls to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Target {
    /// The cloth corner nearest to this frame corner, as detected when the stage starts.
    Corner(FrameCorner),
    /// The centre of the object's mask in the first observation.
    Centre,
    /// A point in the frame of the rope as first seen, relative to the grasped endpoint:
    /// `along` metres along the rope's axis (negative = back towards the other end) and
    /// `across` metres to its left (counter-clockwise).
    Rope {
        /// Offset along the axis from the other endpoint to the grasped one (metres).
        along: f64,
        /// Offset across the axis, counter-clockwise positive (metres).
        across: f64,
    },
}

/// One stage: grasp, pull to the target (in several actions if it is beyond one action's
/// range), then record the observation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stage {
    /// What to grasp.
    pub grab: Grab,
    /// Where to take it.
    pub target: Target,
    /// The action's `d`: how deep to reach (−1 = the top surface).
    pub layer: f32,
    /// The action's `Δd`: the lift height (−1 low … +1 high).
    pub lift: f32,
}

const fn stage(grab: Grab, target: Target, layer: f32, lift: f32) -> Stage {
    Stage {
        grab,
        target,
        layer,
        lift,
    }
}

/// The stages of `task`, in the order the oracle runs them (from the target for reverse tasks,
/// from the start for forward ones).
pub fn stages(task: TrackingTask) -> Vec<Stage> {
    use Grab::{Corner, Held, RopeEnd};
    let corner = Target::Corner;
    let rope = |along, across| Target::Rope { along, across };
    match task {
        // lay the right end in a loop: up, back, down to just short of the rope, then across it
        // (each stage within one action's reach, so the end is never put down on the rope)
        TrackingTask::RopeUnloop => vec![
            stage(RopeEnd, rope(-0.08, 0.09), 0.0, 1.0),
            stage(Held, rope(-0.18, 0.10), 0.0, 1.0),
            stage(Held, rope(-0.19, 0.03), 0.0, 1.0),
            stage(Held, rope(-0.19, -0.07), 0.0, 1.0),
        ],
        // corner to corner, then the triangle's sharp corners onto each other, twice
        TrackingTask::ClothUnfoldI => vec![
            stage(Corner(BottomLeft), corner(TopRight), -1.0, 1.0),
            stage(Corner(TopLeft), corner(BottomRight), -1.0, 1.0),
            stage(Corner(TopRight), corner(BottomRight), -1.0, 1.0),
        ],
        TrackingTask::ClothUnfoldII => [TopLeft, TopRight, BottomRight, BottomLeft]
            .into_iter()
            .map(|c| stage(Corner(c), Target::Centre, -1.0, 0.0))
            .collect(),
        // forward: the bottom-left corner half-way (to the centre), then on to the top right
        TrackingTask::ClothFold => vec![
            stage(Corner(BottomLeft), Target::Centre, -1.0, 0.0),
            stage(Held, corner(TopRight), -1.0, 0.0),
        ],
        // reverse: fold the quadrant over the box back, half-way and then fully
        TrackingTask::ClothCover => vec![
            stage(Corner(BottomRight), Target::Centre, -1.0, 0.0),
            stage(Held, corner(TopLeft), -1.0, 0.0),
        ],
    }
}
