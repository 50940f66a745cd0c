//! The `drape` subcommands, one file each (`perf/` one per `drape perf` subcommand).

pub mod bench;
pub mod collect;
pub mod critic;
pub mod envs;
pub mod eval_model;
pub mod leaderboard;
pub mod oracle;
pub mod perf;
pub mod progress_bar;
#[cfg(feature = "robot")]
pub mod robot;
pub mod rollout;
#[cfg(feature = "robot")]
pub mod sim_robot;
pub mod train;

/// The `--device` help of the training, evaluation and benchmark commands: one text for all.
pub const DEVICE_HELP: &str = "Where the model runs: cpu (burn's flex backend, always built), \
libtorch (PyTorch's CPU kernels through burn: trains at PyTorch's own speed, cpu at about 0.9x of \
it on an AVX-512 CPU; build with --features libtorch after `bash scripts/setup.sh --torch`), ndarray \
(OpenBLAS; --features ndarray after `bash scripts/setup.sh --openblas`) or cuda (--features cuda). Checkpoints load on every \
device; docs/performance.md compares their speed";
