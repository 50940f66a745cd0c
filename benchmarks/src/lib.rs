//! The drape benchmark: [`suite`]s of tasks with their default agents, [`spec`] (agents named
//! on the command line, e.g. `mpc:8` or `hybrid-prox:8,32`), the parallel, resumable,
//! shardable [`runner`] writing one [`record`] per trial, [`model_dynamics`] (which models
//! meet tasks on other dynamics than they were trained on), [`cell`] (the same trials and records
//! on a robot cell), and the [`leaderboard`] that merges and ranks them, sim and real side by
//! side.
#![deny(missing_docs)]

pub mod cell;
pub mod error;
pub mod leaderboard;
pub mod model_dynamics;
pub mod planner_options;
pub mod record;
pub mod runner;
pub mod spec;
pub mod suite;
pub mod weights;

pub use error::{BenchError, Result};
pub use record::{FORMAT_VERSION, TrialKey, TrialRecord};
pub use runner::{RunOptions, Shard, run};
pub use spec::AgentSpec;
pub use suite::Suite;
