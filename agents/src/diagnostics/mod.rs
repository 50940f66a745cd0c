//! Can a model plan? Diagnostics that ask a latent model the question planning asks it —
//! which of these pulls from this state brings the object closest to the goal — and compare
//! its answer with what the simulator says.
//!
//! - [`PlanSet`]: states of a task with `M` candidate pulls each (drawn as the planners draw
//!   them), every pull simulated from the exact saved state, and the task's goal.
//! - [`planning_report`]: one model's [`PlanningReport`] on a plan set — the Spearman
//!   correlation between its predicted cost ‖f(z, u) − z_g‖² and the true outcome's cost (in the
//!   latent, ‖g(o′) − z_g‖², and as 1 − IoU), how often its best candidate is in the true top
//!   10 %, whether it beats predicting "no change", and its retrieval top-1 with the actions
//!   shuffled (does it use the action at all?).
//!
//! Simulating a plan set is the expensive part (cloth: about 2 pulls per second); one set
//! serves every model of a scene.

mod plan_set;
mod report;

pub use crate::rank::{Correlation, spearman};
pub use plan_set::{PlanSet, PlanSetConfig, PlanState};
pub use report::{PlanningReport, TaskReport, planning_report};
