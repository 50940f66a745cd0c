//! The `drape` subcommands, one file each.

pub mod collect;
pub mod envs;
pub mod eval_model;
pub mod oracle;
pub mod perf;
pub mod perf_model;
pub mod progress_bar;
pub mod rollout;
pub mod sim_robot;
pub mod train;
