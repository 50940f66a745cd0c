//! `drape perf model`: training samples/s and single-image encode latency of the contrastive
//! forward model on random inputs (the Rust half of `benchmarks/cfm_vs_pytorch.sh`).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;
use clap::Args;
use drape_agents::burn::module::Module;
use drape_agents::burn::tensor::{Distribution, Tensor};
use drape_agents::model::loss::negatives_mask;
use drape_agents::model::{Cfm, Channels, ModelConfig};
use drape_agents::train::batch::Batch;
use drape_agents::train::trainer::{adam, contrastive_step_on};
use drape_agents::train::{DeviceKind, Preset, TrainConfig};
use serde_json::json;

/// Options of `drape perf model`.
#[derive(Debug, Args)]
pub struct PerfModelArgs {
    /// Input channels (1, 3, 4).
    #[arg(long, default_value_t = 4)]
    pub channels: usize,
    /// Transitions per training step.
    #[arg(long, default_value_t = 64)]
    pub batch: usize,
    /// Latent size.
    #[arg(long, default_value_t = 8)]
    pub k: usize,
    /// Width multiplier.
    #[arg(long, default_value_t = 1.0)]
    pub width: f64,
    /// Timed training steps (after one warm-up step).
    #[arg(long, default_value_t = 5)]
    pub steps: usize,
    /// Timed single-image encodes (after warm-up).
    #[arg(long, default_value_t = 50)]
    pub encodes: usize,
    #[arg(long, default_value = "cpu", help = crate::commands::DEVICE_HELP)]
    pub device: DeviceKind,
    /// Also time the phases of a step (forward, backward, optimizer) and each encoder layer's
    /// forward and forward + backward with its GFLOP/s: where the time goes.
    #[arg(long)]
    pub profile: bool,
    /// Write the numbers as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// Runs the measurement and prints it.
pub fn run(args: &PerfModelArgs) -> Result<()> {
    let mut model = ModelConfig::new(args.k, Channels::from_count(args.channels)?);
    model.width = args.width;
    let mut config = TrainConfig::preset(Preset::Paper, model);
    config.batch_size = args.batch;
    let device = args.device.device()?;
    let ad = device.clone().autodiff();
    ad.seed(0);
    let (b, c, s) = (args.batch, args.channels, config.model.image_size);
    let batch = || Batch {
        obs: Tensor::random([b, c, s, s], Distribution::Uniform(-1.0, 1.0), &ad),
        next: Tensor::random([b, c, s, s], Distribution::Uniform(-1.0, 1.0), &ad),
        actions: Tensor::random([b, 6], Distribution::Uniform(-1.0, 1.0), &ad),
        mask: negatives_mask(&(0..b).collect::<Vec<_>>(), &ad),
        hard: None,
        hard_actions: None,
    };
    let mut cfm = Cfm::new(&config.model, &ad);
    let mut optim = adam(&config);
    let mut times = Vec::with_capacity(args.steps);
    for i in 0..=args.steps {
        let input = batch();
        let t0 = Instant::now();
        let (_, next) = contrastive_step_on(cfm, &mut optim, input, &config);
        cfm = next;
        if i > 0 {
            times.push(t0.elapsed().as_secs_f64());
        }
    }
    let step_s = median(&mut times);
    let enc = cfm.valid().encoder;
    let x = Tensor::<4>::random([1, c, s, s], Distribution::Uniform(-1.0, 1.0), &device);
    let mut lat = Vec::with_capacity(args.encodes);
    for i in 0..args.encodes + 5 {
        let t0 = Instant::now();
        let z: Vec<f32> = enc
            .forward(x.clone())
            .into_data()
            .try_to_vec::<f32>()
            .unwrap_or_default();
        std::hint::black_box(z);
        if i >= 5 {
            lat.push(t0.elapsed().as_secs_f64());
        }
    }
    let enc_ms = median(&mut lat) * 1e3;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let framework = format!("burn-{}", backend_name(args.device));
    let peak_mb = peak_rss_mb();
    println!(
        "{framework}: train step {:.3} s at batch {b} ({:.1} samples/s), single-image encode {:.2} ms, {threads} threads, peak memory {}",
        step_s,
        b as f64 / step_s,
        enc_ms,
        peak_mb.map_or("unknown".into(), |m| format!("{m:.0} MB")),
    );
    let profile = args
        .profile
        .then(|| super::model_profile::profile(&config, &batch, &device, &ad, args.steps));
    if let Some(p) = &args.json {
        let j = json!({"framework": framework, "device": args.device.name(), "batch": b, "channels": c,
            "width": args.width, "step_s": step_s, "samples_per_s": b as f64 / step_s, "encode_ms": enc_ms,
            "threads": threads, "peak_rss_mb": peak_mb, "profile": profile});
        std::fs::write(p, serde_json::to_string_pretty(&j)?)?;
    }
    Ok(())
}

/// burn's name of the backend behind a device (`flex` for `cpu`).
fn backend_name(device: DeviceKind) -> &'static str {
    match device {
        DeviceKind::Cpu => "flex",
        DeviceKind::Libtorch => "tch",
        other => other.name(),
    }
}

/// The process's peak resident memory so far (VmHWM of /proc/self/status), in MB.
fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}
