//! The `drape` subcommands, one file each.

pub mod envs;
pub mod oracle;
pub mod perf;
pub mod rollout;
