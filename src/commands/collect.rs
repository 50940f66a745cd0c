//! `drape collect`: a random-policy dataset of rope or cloth trajectories.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_agents::dataset::balance::{balanced_shard_size, busy_share, shard_lens};
use drape_agents::dataset::{CollectConfig, Part, Scene, collect_part, merge};
use drape_envs::scenes::Dynamics;

use super::progress_bar::Bar;

/// Options of `drape collect`.
#[derive(Debug, Args)]
pub struct CollectArgs {
    /// Which object: rope (drape/FlattenRope-v0 starts) or cloth (drape/SmoothCloth starts).
    #[arg(long)]
    pub scene: Scene,
    /// The version of the scene's dynamics: v0 (the reference) or, for the cloth, v1 (the
    /// faster cloth, about 2× the pulls per second of v0) , v2 (v1 settling in 8 ms steps,
    /// about 1.4× v1), v3 (v2 moving in 5 ms steps, about 1.1× v2) or v4 (v3 with at most 25
    /// CG iterations, about 1.03× v3); v5 (both scenes: v4's cloth and v0's rope on MuJoCo 4.2)
    /// only with a binary that links MuJoCo 4.2 (`bash scripts/build-mujoco4.sh`).
    #[arg(long, default_value = "v0")]
    pub dynamics: Dynamics,
    /// Observations to collect (trajectories = ceil(samples / (traj-len + 1))).
    #[arg(long)]
    pub samples: usize,
    /// Random pick-pulls per trajectory.
    #[arg(long, default_value_t = 10)]
    pub traj_len: usize,
    /// Per-episode domain randomisation (lighting, colours, mass, friction, damping).
    #[arg(long)]
    pub dr: bool,
    /// Draw pick pixels anywhere in the image instead of on the object mask.
    #[arg(long)]
    pub picks_anywhere: bool,
    /// Share of trajectories that start from the flat object at rest instead of a random start
    /// (SmoothCloth's goal, which random starts never show), e.g. 0.2.
    #[arg(long, default_value_t = 0.0)]
    pub flat_starts: f64,
    /// Share of trajectories that start where an oracle demonstration of the scene's tracking
    /// tasks starts (a cloth folded as in ClothUnfoldI/II, a looped rope as in RopeUnloop),
    /// e.g. 0.2; the oracle makes each one from the episode's seed.
    #[arg(long, default_value_t = 0.0)]
    pub demo_starts: f64,
    /// Share of actions whose pull is shrunk to a tenth (at most 2.4 cm for the cloth), so
    /// fine corrections are in the data, e.g. 0.3.
    #[arg(long, default_value_t = 0.0)]
    pub small_pulls: f64,
    /// Hard negatives per action (0 to 3): from the state before each recorded action, this
    /// many other random actions are simulated and their outcomes stored, so training learns
    /// to tell pulls from one state apart. Each costs one more simulated pull per action.
    #[arg(long, default_value_t = 0)]
    pub hard_negatives: usize,
    /// Collect only part i of n of the dataset (0-based, e.g. 0/4): the shards i, i+n, …, with
    /// the seeds a one-machine run gives them. Run the n parts on n machines (a Slurm array,
    /// a Kubernetes indexed job) and join them with `drape collect-merge`.
    #[arg(long, default_value = "0/1")]
    pub part: Part,
    /// Worker threads (each runs its own environment).
    #[arg(long, default_value_t = 2)]
    pub workers: usize,
    /// Base seed: the same seed and settings give the same files.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Observation size in pixels.
    #[arg(long, default_value_t = 64)]
    pub image_size: usize,
    /// Trajectories per shard file. Each shard has its own seed, so the size is part of the
    /// dataset. The workers take whole shards: with few trajectories pick a size that splits
    /// them evenly (50 trajectories on 2 workers: 25), or one worker finishes alone; collect
    /// says so when it happens.
    #[arg(long, default_value_t = 32)]
    pub shard_size: usize,
    /// Output folder; an unfinished collection there with the same settings is resumed.
    #[arg(long)]
    pub out: PathBuf,
}

/// Collects (or resumes) the dataset and prints a summary.
pub fn run(args: &CollectArgs) -> Result<()> {
    let config = CollectConfig {
        traj_len: args.traj_len,
        domain_randomization: args.dr,
        picks_on_mask: !args.picks_anywhere,
        image_size: args.image_size,
        trajectories_per_shard: args.shard_size,
        dynamics: args.dynamics,
        flat_start_share: args.flat_starts,
        small_pull_share: args.small_pulls,
        demo_start_share: args.demo_starts,
        hard_negatives: args.hard_negatives,
        ..CollectConfig::new(args.scene, args.samples, args.seed)
    };
    if args.part.is_whole() {
        warn_of_idle_workers(config.trajectories(), args.shard_size, args.workers);
    }
    let start = std::time::Instant::now();
    let report = collect_part(&config, &args.out, args.part, args.workers, &Bar::new())?;
    let m = &report.manifest;
    let discarded: usize = m.shards.iter().map(|s| s.discarded_episodes).sum();
    println!(
        "{}: {} trajectories × {} observations in {} shards ({} resumed, {} collected) in {:.1} s; {} train / {} test trajectories; {} early-terminated episodes replaced",
        args.out.display(),
        m.trajectories,
        config.traj_len + 1,
        m.shards.len(),
        report.resumed_shards,
        report.collected_shards,
        start.elapsed().as_secs_f64(),
        m.split.train.len(),
        m.split.test.len(),
        discarded
    );
    if !args.part.is_whole() {
        println!(
            "part {} of the dataset: {} of its {} shards; join the parts with `drape collect-merge --out DIR PART_DIR...`",
            args.part,
            m.shards.len(),
            m.shards_total
        );
    }
    Ok(())
}

/// Says on stderr when the shards leave a worker waiting (a timing of such a run understates
/// the collector) and which `--shard-size` would balance them.
fn warn_of_idle_workers(trajectories: usize, shard_size: usize, workers: usize) {
    if let Some(size) = balanced_shard_size(trajectories, shard_size, workers) {
        let busy = busy_share(&shard_lens(trajectories, shard_size), workers);
        eprintln!(
            "note: {trajectories} trajectories in shards of {shard_size} keep the {workers} workers busy only {:.0} % of the time (the last shard runs alone); `--shard-size {size}` would balance them, but gives other trajectories for the same seed",
            100.0 * busy
        );
    }
}

/// Options of `drape collect-merge`.
#[derive(Debug, Args)]
#[command(after_help = "Example (four machines, then one merge):
  drape collect --scene cloth --dynamics v1 --samples 200000 --part 0/4 --out parts/0   # … 3/4
  drape collect-merge --out data/cloth-v1 parts/0 parts/1 parts/2 parts/3")]
pub struct MergeArgs {
    /// The merged dataset's folder (created if missing; a folder with some of the same
    /// dataset's shards is added to).
    #[arg(long)]
    pub out: PathBuf,
    /// Part folders written by `drape collect --part i/n` with the same settings.
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
}

/// Merges the parts and says what is still missing.
pub fn merge_parts(args: &MergeArgs) -> Result<()> {
    let report = merge(&args.parts, &args.out)?;
    let m = &report.manifest;
    println!(
        "{}: {} of {} shards ({} copied, {} already there); every shard verified (sha256)",
        args.out.display(),
        m.shards.len(),
        m.shards_total,
        report.copied,
        report.already_there
    );
    if !report.missing.is_empty() {
        let shown: Vec<String> = report
            .missing
            .iter()
            .take(12)
            .map(|i| i.to_string())
            .collect();
        println!(
            "still missing shards {}{}: merge the other parts when they finish",
            shown.join(", "),
            if report.missing.len() > 12 {
                ", …"
            } else {
                ""
            }
        );
    }
    Ok(())
}
