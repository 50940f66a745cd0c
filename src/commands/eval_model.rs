//! `drape eval-model`: held-out metrics of a trained model.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_agents::train::{DeviceKind, Metrics, eval_model};

/// Options of `drape eval-model`.
#[derive(Debug, Args)]
pub struct EvalModelArgs {
    /// Checkpoint folder made by `drape train`.
    #[arg(long)]
    pub model: PathBuf,
    /// Dataset folder made by `drape collect` (its test split is used).
    #[arg(long)]
    pub data: PathBuf,
    /// Transitions per retrieval batch (chance = 1 / batch).
    #[arg(long, default_value_t = 128)]
    pub batch: usize,
    /// Number of batches.
    #[arg(long, default_value_t = 8)]
    pub batches: usize,
    /// cpu or cuda.
    #[arg(long, default_value = "cpu")]
    pub device: DeviceKind,
    /// Also write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Also write the measured latent scale to MODEL/latent_scale.json, where the hybrid
    /// controller reads its default thresholds ε (`drape train` writes it at the end of a
    /// run; use this for checkpoints made before that, or to re-measure on other data).
    #[arg(long)]
    pub calibrate: bool,
}

/// Prints metrics as aligned lines.
pub fn print_metrics(m: &Metrics, batch: usize) {
    let opt = |v: Option<f64>| {
        v.map_or("n/a (no trained decoder in the folder)".into(), |v| {
            format!("{v:.5}")
        })
    };
    println!("held-out contrastive loss   {:.4}", m.contrastive_loss);
    println!(
        "held-out top-1 retrieval    {:.3} (chance {:.3}, batch {batch})",
        m.top1, m.chance
    );
    println!("held-out reconstruction MSE {}", opt(m.recon_mse));
    println!("held-out prediction MSE     {}", opt(m.pred_mse));
}

/// Evaluates and prints.
pub fn run(args: &EvalModelArgs) -> Result<()> {
    let report = eval_model(
        &args.model,
        &args.data,
        args.batch,
        args.batches,
        args.device,
    )?;
    println!("{} held-out transitions", report.transitions);
    print_metrics(&report.metrics, report.batch_size);
    let scale = &report.latent_scale;
    println!(
        "one action moves the latent ‖Δz‖² p10 {:.4}, median {:.4}, p90 {:.4}",
        scale.step_sq_p10, scale.step_sq_p50, scale.step_sq_p90
    );
    if args.calibrate {
        scale.save(&args.model)?;
        println!(
            "wrote {}",
            args.model.join(drape_agents::train::SCALE_FILE).display()
        );
    }
    if let Some(p) = &args.json {
        std::fs::write(p, serde_json::to_string_pretty(&report)?)?;
    }
    Ok(())
}
