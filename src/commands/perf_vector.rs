//! `drape perf vector`: vector-env scaling — pick-pulls per second of `VectorEnv` with 1 and
//! with N sub-environments on threads, the same random actions, and the speed-up ratio.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;
use clap::Args;
use drape_envs::{AutoReset, EnvConfig, PickPullSpace, VectorEnv, make};
use rand::SeedableRng;
use serde_json::json;

/// Options of `drape perf vector`.
#[derive(Debug, Args)]
pub struct PerfVectorArgs {
    /// Environment id.
    #[arg(long, default_value = "drape/FlattenRope-v0")]
    pub env: String,
    /// Sub-environments of the parallel run (the baseline has 1).
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(2, |n| n.get()))]
    pub threads: usize,
    /// Vector steps timed per run.
    #[arg(long, default_value_t = 40)]
    pub steps: usize,
    /// Write the numbers as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

fn pulls_per_s(id: &str, n: usize, steps: usize) -> Result<f64> {
    let mut venv = VectorEnv::new(n, AutoReset::NextStep, |_| make(id, &EnvConfig::default()))?;
    let (mut obs, _) = venv.reset(Some(0))?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let started = Instant::now();
    for _ in 0..steps {
        let actions: Vec<_> = obs
            .iter()
            .map(|o| PickPullSpace.sample_on_mask(o, &mut rng))
            .collect();
        obs = venv.step(&actions)?.obs;
    }
    Ok((steps * n) as f64 / started.elapsed().as_secs_f64())
}

/// Runs both measurements and prints the ratio.
pub fn run(args: &PerfVectorArgs) -> Result<()> {
    // an unknown id fails here, with the list of ids, before any thread starts
    make(&args.env, &EnvConfig::default())?;
    let one = pulls_per_s(&args.env, 1, args.steps)?;
    let many = pulls_per_s(&args.env, args.threads, args.steps)?;
    println!(
        "{}: 1 env {one:.1} pick-pulls/s, {} envs on threads {many:.1} pick-pulls/s: scaling {:.2}× (ideal {})",
        args.env,
        args.threads,
        many / one,
        args.threads
    );
    if let Some(p) = &args.json {
        let j = json!({"env": args.env, "threads": args.threads, "one_per_s": one, "many_per_s": many, "scaling": many / one});
        std::fs::write(p, serde_json::to_string_pretty(&j)?)?;
    }
    Ok(())
}
