//! A commanded motion played on the cell's own simulated clock.
//!
//! The cell never looks at a wall clock while it moves: each target carries the time it is due
//! (its stamp, to the nanosecond, from the motion's first target), the simulated clock counts
//! whole physics steps, and target `k` runs from the step nearest its due time. A gripper
//! command runs after the number of targets its motion's end mark names. So the same start and
//! the same motion give the same cloth bit for bit, however late or bunched the messages arrive
//! and however busy the machine is.

use crate::geometry::Vec3;
use crate::motion::Trajectory;
use crate::msgs::{GripperCommand, MotionEnd, PoseStamped};

use super::SimRobot;

/// The longest simulated time one target may cover (s): a target due much later than its
/// predecessor is a gap in the stream, not a plan to hold the cloth still in the air for long.
const MAX_TARGET_GAP: f64 = 0.1;

/// One motion as the cell plays it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CellMotion {
    /// Targets in order: when each is due (ns after the first) and where (base frame, m).
    pub targets: Vec<(i64, Vec3)>,
    /// Gripper commands in order, each with how many targets run before it.
    pub grippers: Vec<(usize, GripperCommand)>,
}

impl CellMotion {
    /// The motion a trajectory streams: due times from the samples' times, each gripper
    /// command after the target of its sample (as [`RealEnv`](crate::real_env::RealEnv)
    /// streams it).
    pub fn of_trajectory(traj: &Trajectory) -> Self {
        let t0 = traj.samples.first().map_or(0.0, |s| s.t);
        let mut motion = Self::default();
        for (k, s) in traj.samples.iter().enumerate() {
            motion
                .targets
                .push((((s.t - t0) * 1e9).round() as i64, s.position));
            if let Some(g) = s.gripper {
                motion.grippers.push((
                    k + 1,
                    GripperCommand {
                        position: g.width,
                        max_effort: g.force,
                    },
                ));
            }
        }
        motion
    }

    /// The motion of received messages: the targets in the order received (one reliable topic
    /// keeps its order), due at their stamps; the gripper commands placed by the end mark.
    /// A gripper command the end mark does not place (more commands came than it names) runs
    /// after the targets received before it.
    pub fn of_messages(
        targets: &[PoseStamped],
        grippers: &[(usize, GripperCommand)],
        end: &MotionEnd,
    ) -> Self {
        let t0 = targets.first().map_or(0, |t| t.header.stamp.as_nanos());
        let targets = targets
            .iter()
            .map(|t| {
                let p = t.pose.position;
                (t.header.stamp.as_nanos() - t0, [p.x, p.y, p.z])
            })
            .collect();
        let places = &end.grippers;
        let grippers = grippers
            .iter()
            .enumerate()
            .map(|(i, &(received_before, command))| {
                let after = places.get(i).map_or(received_before, |&n| n as usize);
                (after, command)
            })
            .collect();
        Self { targets, grippers }
    }
}

/// What playing a motion did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Played {
    /// Targets executed.
    pub targets: u32,
    /// Whether a gripper command took hold of the object.
    pub grasped: bool,
}

impl SimRobot {
    /// Plays `motion` on the simulated clock. `after_target` runs after each target (the
    /// serve loop streams camera frames from it; rendering does not change the physics).
    pub fn play_motion<E>(
        &mut self,
        motion: &CellMotion,
        mut after_target: impl FnMut(&mut Self, usize) -> Result<(), E>,
    ) -> Result<Played, E> {
        let timestep = self.physics.spec().timestep;
        let max_steps = (MAX_TARGET_GAP / timestep).round() as i64;
        let step_of = |due: i64| (due as f64 * 1e-9 / timestep).round() as i64;
        let mut played = Played::default();
        let mut grippers = motion.grippers.iter().peekable();
        let mut last_step = 0i64;
        let mut run_grippers = |robot: &mut Self, done: usize, played: &mut Played| {
            while let Some((_, command)) = grippers.next_if(|(after, _)| *after <= done) {
                played.grasped |= robot.execute_gripper(command);
            }
        };
        run_grippers(self, 0, &mut played);
        for (k, &(due, position)) in motion.targets.iter().enumerate() {
            let step = step_of(due).max(last_step);
            let steps = if k == 0 {
                0
            } else {
                (step - last_step).min(max_steps)
            };
            last_step = step;
            self.execute_target(position, steps as usize);
            played.targets += 1;
            run_grippers(self, k + 1, &mut played);
            after_target(self, k)?;
        }
        // commands placed past the last target received (stragglers given up) run at the end
        run_grippers(self, usize::MAX, &mut played);
        Ok(played)
    }
}
