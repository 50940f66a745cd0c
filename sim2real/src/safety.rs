//! The safety envelope: every target the robot is sent lies inside the workspace box and not
//! below the table. A trajectory is checked as a whole before anything of it is published.

use serde::{Deserialize, Serialize};

use crate::error::{RealError, Result};
use crate::geometry::Vec3;

/// The box the end effector must stay inside (robot base frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Workspace {
    /// Lower corner (metres).
    pub min: [f64; 3],
    /// Upper corner (metres).
    pub max: [f64; 3],
    /// Height of the table surface (metres); no target may go below it.
    pub table_z: f64,
}

/// The region targets must stay in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    workspace: Workspace,
}

const AXES: [&str; 3] = ["x", "y", "z"];

impl Envelope {
    /// The envelope of a configured workspace.
    pub fn new(workspace: Workspace) -> Self {
        Self { workspace }
    }

    /// Checks one target point.
    pub fn check(&self, p: Vec3) -> Result<()> {
        let w = &self.workspace;
        if p.iter().any(|x| !x.is_finite()) {
            return Err(RealError::Unsafe {
                point: p,
                reason: "a coordinate is not a finite number".into(),
            });
        }
        if p[2] < w.table_z {
            return Err(RealError::Unsafe {
                point: p,
                reason: format!("z = {:.3} is below the table (z = {:.3})", p[2], w.table_z),
            });
        }
        for k in 0..3 {
            if p[k] < w.min[k] || p[k] > w.max[k] {
                return Err(RealError::Unsafe {
                    point: p,
                    reason: format!(
                        "{} = {:.3} is outside the workspace box [{:.3}, {:.3}]",
                        AXES[k], p[k], w.min[k], w.max[k]
                    ),
                });
            }
        }
        Ok(())
    }

    /// Checks every point; the box is convex, so checking the corners of a path of straight
    /// segments checks the whole path.
    pub fn check_all(&self, points: &[Vec3]) -> Result<()> {
        points.iter().try_for_each(|&p| self.check(p))
    }
}
