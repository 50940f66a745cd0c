//! `drape perf vector`: vector-env scaling — the same N trajectories (env seed i, random picks
//! on the mask from stream 7 + i) played one after another in one env and together in a
//! `VectorEnv` of N sub-environments on threads; pick-pulls per second of both, the speed-up,
//! and the most a synchronous vector step allows given the measured step times.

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
    /// Sub-environments of the parallel run (the baseline plays the same trajectories one after
    /// another in one env).
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(2, |n| n.get()))]
    pub threads: usize,
    /// Vector steps timed per run.
    #[arg(long, default_value_t = 40)]
    pub steps: usize,
    /// Write the numbers as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// Pick-pull durations (s) of sub-environment `i`'s own trajectory, stepped alone: env seed
/// `i`, random picks on the mask from the stream `7 + i` (what sub-environment `i` of the
/// vector run plays too).
fn alone(id: &str, i: usize, steps: usize) -> Result<Vec<f64>> {
    let mut venv = VectorEnv::new(1, AutoReset::NextStep, |_| make(id, &EnvConfig::default()))?;
    let (mut obs, _) = venv.reset(Some(i as u64))?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7 + i as u64);
    let mut durations = Vec::with_capacity(steps);
    for _ in 0..steps {
        let action = PickPullSpace.sample_on_mask(&obs[0], &mut rng);
        let t = Instant::now();
        obs = venv.step(&[action])?.obs;
        durations.push(t.elapsed().as_secs_f64());
    }
    Ok(durations)
}

/// Wall time (s) of the same `n` trajectories stepped together on `n` threads.
fn together(id: &str, n: usize, steps: usize) -> Result<f64> {
    let mut venv = VectorEnv::new(n, AutoReset::NextStep, |_| make(id, &EnvConfig::default()))?;
    let (mut obs, _) = venv.reset(Some(0))?;
    let mut rngs: Vec<_> = (0..n)
        .map(|i| rand_chacha::ChaCha8Rng::seed_from_u64(7 + i as u64))
        .collect();
    let started = Instant::now();
    for _ in 0..steps {
        let actions: Vec<_> = obs
            .iter()
            .zip(&mut rngs)
            .map(|(o, rng)| PickPullSpace.sample_on_mask(o, rng))
            .collect();
        obs = venv.step(&actions)?.obs;
    }
    Ok(started.elapsed().as_secs_f64())
}

pub fn run(args: &PerfVectorArgs) -> Result<()> {
    // an unknown id fails here, with the list of ids, before any thread starts
    make(&args.env, &EnvConfig::default())?;
    let n = args.threads;
    let durations: Vec<Vec<f64>> = (0..n)
        .map(|i| alone(&args.env, i, args.steps))
        .collect::<Result<_>>()?;
    let serial: f64 = durations.iter().flatten().sum();
    // A vector step waits for its slowest sub-environment: even with free cores the speed-up
    // cannot exceed the summed step times over the summed per-step maxima.
    let slowest: f64 = (0..args.steps)
        .map(|t| durations.iter().map(|d| d[t]).fold(0.0, f64::max))
        .sum();
    let wall = together(&args.env, n, args.steps)?;
    let pulls = (args.steps * n) as f64;
    let (one, many) = (pulls / serial, pulls / wall);
    let bound = serial / slowest;
    println!(
        "{}: the same {n} trajectories of {} pick-pulls, one after another {one:.1} pick-pulls/s, on {n} threads {many:.1} pick-pulls/s: scaling {:.2}× (ideal {n}; {bound:.2}× is the most a synchronous step allows with these step times)",
        args.env,
        args.steps,
        many / one,
    );
    if let Some(p) = &args.json {
        let j = json!({"env": args.env, "threads": n, "one_per_s": one, "many_per_s": many, "scaling": many / one, "sync_bound": bound});
        std::fs::write(p, serde_json::to_string_pretty(&j)?)?;
    }
    Ok(())
}
