//! `drape rollout`: run one episode and save `episode.gif`, `frames.png` and `summary.json`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use drape_envs::wrappers::Recorder;
use drape_envs::{Env, EnvConfig, GoalEnv, Space};
use drape_oracle::make;
use rand::SeedableRng;
use serde_json::json;

use crate::pictures;

/// The simple agents `drape rollout` can run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RolloutAgent {
    /// Uniform actions with the pick pixel drawn from the object mask (the thesis's data policy).
    Random,
    /// Uniform actions anywhere in the image (most picks miss the object).
    Uniform,
}

/// Options of `drape rollout`.
#[derive(Debug, Args)]
pub struct RolloutArgs {
    /// Environment id (see `drape envs`), e.g. drape/SmoothCloth-v0.
    #[arg(long)]
    pub env: String,
    /// Which agent plays the episode.
    #[arg(long, value_enum, default_value_t = RolloutAgent::Random)]
    pub agent: RolloutAgent,
    /// Episode seed: the same seed gives the same episode.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output folder (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Size of the saved pictures in pixels (the observations stay at the env's size).
    #[arg(long, default_value_t = 256)]
    pub picture_size: usize,
    /// Environment configuration file (TOML: domain_randomization, image_size, max_episode_steps).
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// Runs the episode and writes the files.
pub fn run(args: &RolloutArgs) -> Result<()> {
    let config = match &args.config {
        Some(p) => EnvConfig::from_toml(
            &std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?,
        )?,
        None => EnvConfig::default(),
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut env = Recorder::new(make(&args.env, &config)?, Some(args.picture_size));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(args.seed ^ 0x5eed);
    let (mut obs, _) = env.reset(Some(args.seed))?;
    let bar = indicatif::ProgressBar::new(env.spec().map(|s| s.task.horizon as u64).unwrap_or(0));
    loop {
        let a = if args.agent == RolloutAgent::Random {
            env.action_space().sample_on_mask(&obs, &mut rng)
        } else {
            env.action_space().sample(&mut rng)
        };
        let step = env.step(&a)?;
        bar.inc(1);
        obs = step.obs.clone();
        if step.done() {
            break;
        }
    }
    bar.finish_and_clear();
    let ep = env.episode();
    let goal = env.goal().cloned().context("the env has no goal")?;
    let frames: Vec<_> = ep.pictures.iter().map(pictures::rgb_image).collect();
    pictures::save_gif(&frames, 40, &args.out.join("episode.gif"))?;
    let mut strip_frames: Vec<_> = ep.frames.iter().map(pictures::rgb_image).collect();
    strip_frames.push(pictures::rgb_image(&goal));
    pictures::save_png(
        &pictures::strip(&strip_frames, 11),
        &args.out.join("frames.png"),
    )?;
    let ious: Vec<f64> = std::iter::once(&ep.reset_info)
        .chain(ep.steps.iter().map(|s| &s.info))
        .map(|i| i["iou"].as_f64().unwrap_or(f64::NAN))
        .collect();
    let shape: Vec<f64> = std::iter::once(&ep.reset_info)
        .chain(ep.steps.iter().map(|s| &s.info))
        .map(|i| i["shape_distance"].as_f64().unwrap_or(f64::NAN))
        .collect();
    let summary = json!({
        "env": args.env,
        "agent": args.agent,
        "seed": args.seed,
        "config": config,
        "steps": ep.steps.len(),
        "iou_per_step": ious,
        "shape_distance_per_step": shape,
        "final_iou": ious.last(),
        "final_shape_distance": shape.last(),
        "terminated": ep.steps.last().map(|s| s.terminated),
        "truncated": ep.steps.last().map(|s| s.truncated),
        "grasped_per_step": ep.steps.iter().map(|s| s.info["grasped"].clone()).collect::<Vec<_>>(),
        "actions": ep.steps.iter().map(|s| s.action.0).collect::<Vec<_>>(),
    });
    let path = args.out.join("summary.json");
    std::fs::write(&path, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("writing {}", path.display()))?;
    println!(
        "{}: {} steps, IoU {:.3} -> {:.3}; wrote episode.gif, frames.png (last frame = goal), summary.json to {}",
        args.env,
        ep.steps.len(),
        ious[0],
        ious.last().unwrap_or(&f64::NAN),
        args.out.display()
    );
    Ok(())
}
