//! `drape bench`: run a suite's agents × tasks × trials and write one JSON record per trial
//! (plus rollout GIFs of the first trials); `drape leaderboard` ranks them.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use drape_bench::runner::TrialResult;
use drape_bench::spec::AgentContext;
use drape_bench::{AgentSpec, RunOptions, Shard, Suite};
use drape_envs::EnvConfig;
use drape_envs::scenes::Dynamics;
use image::Rgb;

use drape_agents::Progress;

use crate::pictures;

/// Options of `drape bench`.
#[derive(Debug, Args)]
#[command(after_help = after_help())]
pub struct BenchArgs {
    /// Suite: quick, short, tracking or thesis.
    #[arg(long, default_value = "quick")]
    pub suite: String,
    /// Agents (comma-separated specs; see below), replacing the suite's defaults. A comma
    /// inside a hybrid's latent sizes is part of that spec: hybrid-prox:8,32.
    #[arg(long)]
    pub agents: Option<String>,
    /// Only these tasks of the suite (comma-separated short names, e.g. FlattenRope,SmoothCloth).
    #[arg(long, value_delimiter = ',')]
    pub tasks: Option<Vec<String>>,
    /// Run the suite's cloth tasks on this version of the cloth dynamics: v4 (current), v0
    /// (the thesis's reference) or the deprecated v1, v2 and v3 (to rerun their records; the
    /// shipped cloth models were trained on v1 data); the rope tasks have only v0. v5 (the
    /// preview on MuJoCo 4.2) moves the rope tasks too, and needs a binary that links MuJoCo
    /// 4.2 (`bash scripts/build-mujoco4.sh`).
    #[arg(long, default_value_t = drape_envs::protocol::SUITE_DYNAMICS)]
    pub dynamics: Dynamics,
    /// Trials per task and agent; trial t starts from env seed SEED + t for every agent.
    #[arg(long, default_value_t = 3)]
    pub trials: usize,
    /// Which starts: dev (env seeds from 0; every choice of settings is made here) or test
    /// (env seeds from 1000000000; the board of record, run once with the settings chosen on
    /// dev). Records say which.
    #[arg(long, default_value = "dev")]
    pub split: drape_envs::protocol::Split,
    /// Base seed (default: the split's first seed); the trials' env seeds must lie in the
    /// split.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads running trials in parallel.
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(1, |n| n.get()))]
    pub workers: usize,
    /// Run only the i-th of n parts of the trials (0-based), e.g. 0/4.
    #[arg(long, default_value = "0/1")]
    pub shard: Shard,
    /// Cut every episode after this many actions (quick looks; records say so by their length).
    #[arg(long)]
    pub max_actions: Option<usize>,
    /// Write rollout GIFs of the first N trials of each task and agent.
    #[arg(long, default_value_t = 1)]
    pub gifs: usize,
    /// Folder of the model checkpoints.
    #[arg(long, default_value = "models")]
    pub models: PathBuf,
    /// Output folder (results.jsonl, rollouts/).
    #[arg(long)]
    pub out: PathBuf,
}

/// Examples, then the agents (from the benchmark's table of agents).
fn after_help() -> String {
    format!(
        "Examples:
  drape bench --suite quick --trials 3 --out out/bench
  drape bench --suite short --split test --trials 30 --workers 2 --out out/short-test
  drape bench --suite short --agents random,mpc:8,hybrid-prox:8,32 --trials 20 --workers 2 --out out/short
  drape bench --suite tracking --trials 50 --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --out shared/tracking

{}
An interrupted run continues where it stopped when started again with the same --out.",
        drape_bench::spec::agents_help()
    )
}

/// Splits `random,mpc:8,hybrid-prox:8,32/zero=model` into specs (a piece that starts with a
/// digit continues a hybrid's list).
pub fn parse_agents(text: &str) -> Result<Vec<AgentSpec>> {
    let mut parts: Vec<String> = Vec::new();
    for piece in text.split(',') {
        let piece = piece.trim();
        match parts.last_mut() {
            Some(last) if piece.starts_with(|c: char| c.is_ascii_digit()) => {
                last.push(',');
                last.push_str(piece);
            }
            _ => parts.push(piece.to_string()),
        }
    }
    Ok(parts
        .iter()
        .map(|p| p.parse())
        .collect::<Result<Vec<AgentSpec>, _>>()?)
}

/// Runs the benchmark.
pub fn run(args: &BenchArgs) -> Result<()> {
    let agents = args.agents.as_deref().map(parse_agents).transpose()?;
    let mut suite = Suite::named(&args.suite, agents.as_deref())?.on_dynamics(args.dynamics)?;
    if let Some(tasks) = &args.tasks {
        let ids: Vec<String> = tasks
            .iter()
            .map(|t| {
                let v0 = drape_envs::ids::env_id(t.trim(), Dynamics::V0);
                drape_envs::registry::on_dynamics(&v0, args.dynamics).unwrap_or(v0)
            })
            .collect();
        // each task once, in the suite's order (the entries pair every task with every agent)
        let mut known: Vec<&str> = Vec::new();
        for (task, _) in &suite.entries {
            if !known.contains(&task.as_str()) {
                known.push(task);
            }
        }
        if let Some(bad) = ids.iter().find(|id| !known.contains(&id.as_str())) {
            anyhow::bail!(
                "{bad} is not a task of the {} suite; its tasks are {} (give their names, as in \
                 `--tasks FlattenRope`)",
                suite.name,
                known.join(", ")
            );
        }
        suite.entries.retain(|(t, _)| ids.contains(t));
    }
    let seed = drape_envs::protocol::run_base_seed(args.split, args.seed, args.trials as u64)
        .map_err(anyhow::Error::msg)?;
    let options = RunOptions {
        suite,
        trials: args.trials,
        seed,
        workers: args.workers,
        shard: args.shard,
        out: args.out.clone(),
        agents: AgentContext {
            models: args.models.clone(),
            env_config: EnvConfig::default(),
        },
        max_actions: args.max_actions,
        frames_for_trials: args.gifs,
    };
    for note in drape_bench::model_dynamics::dynamics_mismatches(&options.suite, &options.agents) {
        eprintln!("note: {note}");
    }
    let bar = super::progress_bar::Bar::new();
    let summary = drape_bench::run(&options, |r, done, total| {
        if done == 1 {
            bar.start(total as u64, "trials");
        }
        bar.advance(1);
        let rec = &r.record;
        bar.println(format!(
            "{:<24} {:<22} trial {:>3}: IoU {:.3} → {:.3} ({:.0} s)",
            rec.task, rec.agent, rec.trial, rec.start_iou, rec.final_iou, rec.timing.trial_s
        ));
        if !r.frames.is_empty()
            && let Err(e) = save_rollout(
                &args.out,
                &drape_bench::leaderboard::slug(&rec.task, None),
                r,
            )
        {
            bar.println(format!("could not write the rollout GIF: {e:#}"));
        }
    })?;
    bar.finish();
    println!(
        "{} trials in this shard: {} ran now, {} were already in {}",
        summary.planned,
        summary.ran,
        summary.skipped,
        options.shard.results_file(&args.out).display()
    );
    if !summary.not_applicable.is_empty() {
        println!(
            "not run: {}",
            drape_bench::runner::describe_not_applicable(&summary.not_applicable)
        );
    }
    println!(
        "rank them with: drape leaderboard {} --out {}/leaderboard",
        args.out.display(),
        args.out.display()
    );
    Ok(())
}

/// `rollouts/<board>/<agent>-<trial>.gif` (`board`: the leaderboard's
/// [`slug`](drape_bench::leaderboard::slug) of the task and cell): each frame the observation
/// (left, with the action's arrow) next to the active sub-goal (right).
pub fn save_rollout(out: &Path, board: &str, r: &TrialResult) -> Result<()> {
    let rec = &r.record;
    let dir = out.join("rollouts").join(board);
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let spec = drape_envs::registry::spec(&rec.task)?;
    let scene = spec.task.scene_spec();
    let scale = 4;
    let mut frames = Vec::with_capacity(r.frames.len());
    for (i, obs) in r.frames.iter().enumerate() {
        let mut left = pictures::scaled_rgb(obs, scale);
        if let Some(step) = rec.steps.get(i) {
            let action = drape_envs::PickPull(step.action);
            let camera = scene.camera(obs.height());
            let (pick, place, _) =
                drape_envs::primitive::targets(&action, obs, &camera, &scene.pull);
            if let (Some(a), Some(b)) = (camera.project(pick), camera.project(place)) {
                let s = f64::from(scale);
                let color = if step.stay {
                    Rgb([128, 128, 128])
                } else {
                    Rgb([255, 40, 40])
                };
                pictures::draw_arrow(
                    &mut left,
                    (a.0 * s, a.1 * s),
                    (b.0 * s, b.1 * s),
                    8.0,
                    color,
                );
            }
        }
        let stage = rec
            .steps
            .get(i)
            .map_or_else(|| rec.steps.last().map_or(0, |s| s.stage), |s| s.stage);
        let goal = r.subgoals.get(stage).or(r.subgoals.last());
        frames.push(match goal {
            Some(g) => pictures::strip(&[left, pictures::scaled_rgb(g, scale)], 2),
            None => left,
        });
    }
    let agent = drape_bench::spec::file_stem(&rec.agent);
    pictures::save_gif(&frames, 50, &dir.join(format!("{agent}-{}.gif", rec.trial)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agent_lists_split_at_commas_outside_a_hybrids_sizes() {
        let specs =
            parse_agents("random,mpc:8/zero=model,hybrid-prox:8,32/zero=relative,cem:16").unwrap();
        let names: Vec<String> = specs.iter().map(ToString::to_string).collect();
        assert_eq!(
            names,
            [
                "random",
                "mpc:8/zero=model",
                "hybrid-prox:8,32/zero=relative",
                "cem:16"
            ]
        );
        let err = parse_agents("mpc:8,latent-cem").unwrap_err().to_string();
        assert!(
            err.contains("latent-cem") && err.contains("latent-cem:K"),
            "{err}"
        );
    }
}
