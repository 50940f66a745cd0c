//! The `drape` subcommands, one file each.

pub mod bench;
pub mod collect;
pub mod envs;
pub mod eval_model;
pub mod leaderboard;
pub mod oracle;
pub mod perf;
pub mod perf_dynamics;
pub mod perf_model;
pub mod perf_model_profile;
pub mod perf_planner;
pub mod perf_profile;
pub mod perf_stability;
pub mod perf_vector;
pub mod progress_bar;
#[cfg(feature = "robot")]
pub mod robot;
pub mod rollout;
#[cfg(feature = "robot")]
pub mod sim_robot;
pub mod train;
