//! `drape perf planner`: latency of one latent-MPC planning step (all candidates through the
//! forward model as one batch), and of encoding the observation, per latent size.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_agents::burn::tensor::Device;
use drape_agents::control::{Agent, CfmLatent, EpisodeContext, MpcAgent, MpcConfig};
use drape_agents::model::{Cfm, Channels, ModelConfig};
use drape_agents::train::{Preset, TrainConfig};
use drape_envs::{EnvConfig, GoalEnv, make};
use serde_json::json;

/// Options of `drape perf planner`.
#[derive(Debug, Args)]
pub struct PerfPlannerArgs {
    /// Latent sizes to time, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "8,16,32,64")]
    pub k: Vec<usize>,
    /// Candidates per planning step.
    #[arg(long, default_value_t = 1000)]
    pub candidates: usize,
    /// Look-ahead n (actions per candidate sequence).
    #[arg(long, default_value_t = 1)]
    pub horizon: usize,
    /// Input channels of the model (1, 3, 4).
    #[arg(long, default_value_t = 4)]
    pub channels: usize,
    /// Timed planning steps per latent size (after two warm-up steps).
    #[arg(long, default_value_t = 50)]
    pub steps: usize,
    /// Write the numbers as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// Runs the measurement and prints one line per latent size.
pub fn run(args: &PerfPlannerArgs) -> Result<()> {
    let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default())?;
    let (obs, _) = env.reset(Some(0))?;
    let goal = env.goal().cloned().expect("SmoothCloth has a goal");
    let device = Device::flex();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut rows = Vec::new();
    println!(
        "latent MPC step, {} candidates × horizon {}, cpu-preset encoder ({} channels), {threads} threads:",
        args.candidates, args.horizon, args.channels
    );
    for &k in &args.k {
        let model = TrainConfig::preset(
            Preset::Cpu,
            ModelConfig::new(k, Channels::from_count(args.channels)?),
        )
        .model;
        let latent = CfmLatent::new(
            Cfm::new(&model, &device),
            model,
            device.clone(),
            format!("untrained-k{k}"),
        );
        let config = MpcConfig {
            candidates: args.candidates,
            horizon: args.horizon,
        };
        let mut agent = MpcAgent::new(Box::new(latent), config)?;
        agent.reset(&EpisodeContext::single(goal.clone(), 40, 0))?;
        let (mut plan, mut encode) = (Vec::new(), Vec::new());
        for i in 0..args.steps + 2 {
            let d = agent.act(&obs)?;
            if i >= 2 {
                plan.push(d.timing.plan_ms);
                encode.push(d.timing.encode_ms);
            }
        }
        let (p, e) = (median(&mut plan), median(&mut encode));
        println!(
            "  k = {k:>3}: planning {p:.2} ms (median of {}), encoding {e:.2} ms",
            args.steps
        );
        rows.push(json!({"k": k, "plan_ms": p, "encode_ms": e}));
    }
    if let Some(path) = &args.json {
        let j = json!({"candidates": args.candidates, "horizon": args.horizon, "channels": args.channels,
            "threads": threads, "rows": rows});
        std::fs::write(path, serde_json::to_string_pretty(&j)?)?;
    }
    Ok(())
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}
