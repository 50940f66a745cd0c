//! Motion generation: the pick-and-place path of one action as Cartesian waypoints (approach
//! above the pick, descend, grasp, lift, transfer, descend to the place, release, retreat, and
//! park out of the camera's view if the cell has a park position),
//! each straight segment timed with a trapezoidal velocity profile under the speed and
//! acceleration limits, sampled at the target stream's rate.
//!
//! The gripper is synchronised with the path: its close (open) command is issued at the sample
//! where the arm has come to rest at the grasp (release) pose, and the arm holds still for
//! [`Motion::gripper_dwell`] before moving on. (The thesis's robot closed its gripper while still
//! descending, because the gripper command and the motion were not tied together.)

use serde::{Deserialize, Serialize};

use crate::config::{Gripper, Motion};
use crate::error::Result;
use crate::geometry::Vec3;
use crate::safety::Envelope;

/// A gripper command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GripperCommand {
    /// Target width (m).
    pub width: f64,
    /// Force (N); 0 for opening.
    pub force: f64,
}

/// One sample of the target stream.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time from the start (s).
    pub t: f64,
    /// End-effector target (base frame, m); the orientation is always straight down.
    pub position: Vec3,
    /// A gripper command to issue at this sample.
    pub gripper: Option<GripperCommand>,
}

/// A named waypoint of the path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    /// What the arm does on reaching it.
    pub name: String,
    /// Where (base frame, m).
    pub position: Vec3,
    /// The gripper command issued on arrival, with a dwell.
    pub gripper: Option<GripperCommand>,
}

/// A timed, sampled path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// The waypoints, in order.
    pub waypoints: Vec<Waypoint>,
    /// The samples, at the configured rate.
    pub samples: Vec<Sample>,
}

impl Trajectory {
    /// Total duration (s).
    pub fn duration(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.t)
    }
}

/// Duration and position along a straight segment of length `len` at time `t` under a
/// trapezoidal (or, for short segments, triangular) velocity profile.
fn profile(len: f64, v: f64, a: f64) -> (f64, impl Fn(f64) -> f64) {
    let (t_acc, v_peak) = if len >= v * v / a {
        (v / a, v)
    } else {
        let t = (len / a).sqrt();
        (t, a * t)
    };
    let d_acc = 0.5 * a * t_acc * t_acc;
    let t_flat = (len - 2.0 * d_acc).max(0.0) / v_peak.max(1e-12);
    let total = 2.0 * t_acc + t_flat;
    let at = move |t: f64| {
        if t <= t_acc {
            0.5 * a * t * t
        } else if t <= t_acc + t_flat {
            d_acc + v_peak * (t - t_acc)
        } else {
            let r = (total - t).max(0.0);
            len - 0.5 * a * r * r
        }
    };
    (total, at)
}

/// Plans the path of one pick-and-place from the arm's current position `from`: grasp at
/// `pick`, carry at `lift` above the higher of pick and place, put down at `place`. Every
/// waypoint is checked against `envelope` first; an unsafe plan is an error and nothing of it
/// is returned.
pub fn pick_and_place(
    from: Vec3,
    pick: Vec3,
    place: Vec3,
    lift: f64,
    motion: &Motion,
    gripper: &Gripper,
    envelope: &Envelope,
) -> Result<Trajectory> {
    let above = |p: Vec3, h: f64| [p[0], p[1], p[2] + h];
    let carry = pick[2].max(place[2]) + lift;
    let close = GripperCommand {
        width: gripper.grasp_width,
        force: gripper.force,
    };
    let open = GripperCommand {
        width: gripper.open_width,
        force: 0.0,
    };
    let wp = |name: &str, position, gripper| Waypoint {
        name: name.into(),
        position,
        gripper,
    };
    let mut waypoints = vec![
        wp("start", from, Some(open)),
        wp("approach", above(pick, motion.approach_height), None),
        wp("grasp", pick, Some(close)),
        wp("lift", [pick[0], pick[1], carry], None),
        wp("transfer", [place[0], place[1], carry], None),
        wp("place", place, Some(open)),
        wp("retreat", above(place, motion.approach_height), None),
    ];
    if let Some(park) = motion.park {
        waypoints.push(wp("park", park, None));
    }
    let points: Vec<Vec3> = waypoints.iter().map(|w| w.position).collect();
    envelope.check_all(&points)?;
    let dt = 1.0 / motion.rate_hz;
    let mut samples = Vec::new();
    let mut t = 0.0;
    let mut push = |t: f64, position: Vec3, gripper: Option<GripperCommand>| {
        samples.push(Sample {
            t,
            position,
            gripper,
        })
    };
    for (k, w) in waypoints.iter().enumerate() {
        if k > 0 {
            let a = waypoints[k - 1].position;
            let b = w.position;
            let len =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            if len > 1e-9 {
                let (total, at) = profile(len, motion.max_speed, motion.max_accel);
                let n = (total / dt).ceil() as usize;
                for i in 1..=n {
                    let s = at((i as f64 * dt).min(total)) / len;
                    // the segment ends exactly on its waypoint
                    let p = if i == n {
                        b
                    } else {
                        [
                            a[0] + s * (b[0] - a[0]),
                            a[1] + s * (b[1] - a[1]),
                            a[2] + s * (b[2] - a[2]),
                        ]
                    };
                    push(t + (i as f64 * dt).min(total), p, None);
                }
                t += total;
            }
        }
        if let Some(cmd) = w.gripper {
            // at rest on the waypoint: command the gripper, then hold still for the dwell
            push(t, w.position, Some(cmd));
            let n = (motion.gripper_dwell / dt).ceil() as usize;
            for i in 1..=n {
                push(t + i as f64 * dt, w.position, None);
            }
            t += n as f64 * dt;
        }
    }
    Ok(Trajectory { waypoints, samples })
}
