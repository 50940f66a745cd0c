//! `drape perf`: the measurements behind docs/performance.md, one file per subcommand (and one
//! for each subcommand's `--profile` or `--resets` part).

pub mod dynamics;
pub mod dynamics_reference;
pub mod dynamics_resets;
pub mod env;
pub mod env_profile;
pub mod model;
pub mod model_profile;
pub mod planner;
pub mod stability;
pub mod vector;
