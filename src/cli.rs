//! The command line's parser ([`Cli`], what `drape --help` prints) and its dispatch ([`run`]).

use anyhow::Result;
use clap::{Parser, Subcommand};

use crate::commands;

/// drape: benchmark and deploy robot manipulation of deformable objects (rope, cloth).
///
/// Examples:
///   drape envs
///   drape rollout --env drape/SmoothCloth-v0 --agent random --seed 0 --out out/cloth
///   drape oracle generate --task ClothUnfoldII --n 20 --seed 0 --out out/demos
///   drape bench --suite quick --trials 3 --out out/bench
///   drape perf env --actions 100
///   drape sim-robot --scene cloth --config cell.toml --seconds 60
///   drape robot run --cell sim2real/config/sim.toml --agents mpc:8 --trials 3 --actions 5 --out out/robot
#[derive(Debug, Parser)]
#[command(name = "drape", version, verbatim_doc_comment)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the environment ids with their horizons and one-line descriptions: each task's
    /// current id, and the thesis's -v0 reference where the task has a newer version.
    Envs(commands::envs::EnvsArgs),
    /// Run one episode with a simple agent and save episode.gif, frames.png and summary.json
    /// (per-step IoU and shape distance, final IoU).
    Rollout(commands::rollout::RolloutArgs),
    /// The scripted keypoint oracle: demonstrations (sub-goal sequences) of the tracking tasks.
    #[command(subcommand)]
    Oracle(commands::oracle::OracleCommand),
    /// Performance benchmarks.
    #[command(subcommand)]
    Perf(PerfCommand),
    /// Collect a random-policy dataset (sharded .npy files with a manifest; resumable).
    Collect(commands::collect::CollectArgs),
    /// Join the parts of a dataset collected on several machines (`drape collect --part i/n`)
    /// into one folder with one manifest; every shard is verified.
    CollectMerge(commands::collect::MergeArgs),
    /// Train a contrastive forward model on a collected dataset (checkpointed; resumable).
    Train(commands::train::TrainArgs),
    /// Train a goal critic for a trained model: a learned planning cost that predicts the IoU
    /// of a pull's outcome with the goal (planners use it with /cost=critic).
    Critic(commands::critic::CriticArgs),
    /// Print trained models' held-out metrics on a dataset, and their planning diagnostics
    /// (do they rank simulated candidate pulls like the simulator?).
    EvalModel(commands::eval_model::EvalModelArgs),
    /// Run a benchmark suite: agents × tasks × trials on worker threads, one JSON record per
    /// trial in OUT/results.jsonl (resumable, shardable), rollout GIFs in OUT/rollouts/.
    Bench(commands::bench::BenchArgs),
    /// Merge `drape bench` results (runs and shards), rank the agents per task and write
    /// Markdown, CSV and an HTML page with plots and rollout GIFs.
    Leaderboard(commands::leaderboard::LeaderboardArgs),
    #[cfg(feature = "robot")]
    /// A simulated robot cell (cloth or rope, RGB-D camera with an AprilTag, pick-and-place
    /// arm) on the real robot's ROS 2 topics over 127.0.0.1, for RealEnv without hardware.
    SimRobot(commands::sim_robot::SimRobotArgs),
    #[cfg(feature = "robot")]
    /// Agents on a robot cell (real, or `drape sim-robot`) through RealEnv: the benchmark's
    /// agents, seeds and records, with a bag per episode; and goals captured from the cell.
    #[command(subcommand)]
    Robot(commands::robot::RobotCommand),
}

/// The `drape perf` subcommands.
#[derive(Debug, Subcommand)]
pub enum PerfCommand {
    /// Pick-pulls/s, physics steps/s, env overhead over raw mj_step and 64x64 render time, for
    /// the rope and for every version of the cloth's dynamics (v0 to v4) side by side, on one core.
    Env(commands::perf::env::PerfEnvArgs),
    /// Training samples/s and single-image encode latency of the contrastive forward model on
    /// random inputs.
    Model(commands::perf::model::PerfModelArgs),
    /// Latency of one latent-MPC planning step (1000 candidates as one batch) and of encoding
    /// the observation, for latent sizes 8 to 64.
    Planner(commands::perf::planner::PerfPlannerArgs),
    /// Vector-env scaling: pick-pulls/s with 1 env and with one env per core on threads.
    Vector(commands::perf::vector::PerfVectorArgs),
    /// Candidate changes to the cloth's (or rope's) dynamics against the unchanged scene, side
    /// by side from the same saved states with the same pulls: pulls/s, physics steps per pull,
    /// and how far the outcomes land from the unchanged scene's (vertex distance, mask IoU,
    /// drift after the pull). `--save-reference FILE` keeps the unchanged scene's starts,
    /// pulls and outcomes, and `--base v5 --reference FILE` in a build linking MuJoCo 4.2
    /// measures another line's version against them.
    Dynamics(commands::perf::dynamics::PerfDynamicsArgs),
    /// The long fidelity run of a scene's dynamics: random episodes of a short task, checking
    /// after every pick-pull for divergence and for cloth layers passing through each other;
    /// resumes from its episodes file.
    Stability(commands::perf::stability::PerfStabilityArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Envs(a) => commands::envs::run(&a)?,
        Command::Rollout(a) => commands::rollout::run(&a)?,
        Command::Oracle(c) => commands::oracle::run(&c)?,
        Command::Perf(PerfCommand::Env(a)) => commands::perf::env::run(&a)?,
        Command::Perf(PerfCommand::Model(a)) => commands::perf::model::run(&a)?,
        Command::Perf(PerfCommand::Planner(a)) => commands::perf::planner::run(&a)?,
        Command::Perf(PerfCommand::Vector(a)) => commands::perf::vector::run(&a)?,
        Command::Perf(PerfCommand::Dynamics(a)) => commands::perf::dynamics::run(&a)?,
        Command::Perf(PerfCommand::Stability(a)) => commands::perf::stability::run(&a)?,
        Command::Collect(a) => commands::collect::run(&a)?,
        Command::CollectMerge(a) => commands::collect::merge_parts(&a)?,
        Command::Train(a) => commands::train::run(&a)?,
        Command::Critic(a) => commands::critic::run(&a)?,
        Command::EvalModel(a) => commands::eval_model::run(&a)?,
        Command::Bench(a) => commands::bench::run(&a)?,
        Command::Leaderboard(a) => commands::leaderboard::run(&a)?,
        #[cfg(feature = "robot")]
        Command::SimRobot(a) => commands::sim_robot::run(&a)?,
        #[cfg(feature = "robot")]
        Command::Robot(c) => commands::robot::run(&c)?,
    }
    Ok(())
}
