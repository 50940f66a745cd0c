//! `drape train`: train a contrastive forward model on a collected dataset.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_agents::model::{Channels, ModelConfig, Similarity, TransitionKind};
use drape_agents::train::{DeviceKind, Preset, TrainConfig, train};

use super::progress_bar::Bar;

/// Forward-model kinds on the command line.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum TransitionArg {
    /// 3-layer MLP predicting z'.
    Mlp,
    /// z' = W(z, u)·z (the CFM code's default).
    ReparamW,
}

/// Similarities on the command line.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum SimilarityArg {
    /// μ = exp(−‖z − z'‖²).
    L2,
    /// μ = exp(z·z').
    Dot,
}

/// Options of `drape train`.
#[derive(Debug, Args)]
pub struct TrainArgs {
    /// Dataset folder made by `drape collect`.
    #[arg(long)]
    pub data: PathBuf,
    /// Latent size k.
    #[arg(long, default_value_t = 8)]
    pub k: usize,
    /// Input channels: 1 depth, 3 RGB, 4 RGB-D.
    #[arg(long, default_value_t = 3)]
    pub channels: usize,
    /// Schedule preset (steps, batch, width); the flags below override it.
    #[arg(long, default_value = "cpu")]
    pub preset: Preset,
    /// Contrastive steps.
    #[arg(long)]
    pub steps: Option<usize>,
    /// Decoder steps after the contrastive steps.
    #[arg(long)]
    pub decoder_steps: Option<usize>,
    /// Batch size.
    #[arg(long)]
    pub batch: Option<usize>,
    /// Encoder/decoder width multiplier.
    #[arg(long)]
    pub width: Option<f64>,
    /// Forward model.
    #[arg(long, value_enum, default_value_t = TransitionArg::Mlp)]
    pub transition: TransitionArg,
    /// InfoNCE similarity.
    #[arg(long, value_enum, default_value_t = SimilarityArg::L2)]
    pub similarity: SimilarityArg,
    /// Evaluate every this many steps.
    #[arg(long)]
    pub eval_every: Option<usize>,
    /// Seed of weights and batches.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// cpu (burn flex) or cuda (needs a build with --features drape-agents/cuda).
    #[arg(long, default_value = "cpu")]
    pub device: DeviceKind,
    /// Checkpoint folder; a run there with the same settings is resumed.
    #[arg(long)]
    pub out: PathBuf,
}

/// Builds the settings from the flags.
pub fn config(args: &TrainArgs) -> Result<TrainConfig> {
    let mut model = ModelConfig::new(args.k, Channels::from_count(args.channels)?);
    model.transition = match args.transition {
        TransitionArg::Mlp => TransitionKind::Mlp,
        TransitionArg::ReparamW => TransitionKind::ReparamW,
    };
    model.similarity = match args.similarity {
        SimilarityArg::L2 => Similarity::NegSquaredL2,
        SimilarityArg::Dot => Similarity::Dot,
    };
    let mut c = TrainConfig::preset(args.preset, model);
    if let Some(w) = args.width {
        c.model.width = w;
    }
    c.steps = args.steps.unwrap_or(c.steps);
    c.decoder_steps = args.decoder_steps.unwrap_or(c.decoder_steps);
    c.batch_size = args.batch.unwrap_or(c.batch_size);
    c.eval_every = args.eval_every.unwrap_or(c.eval_every);
    c.checkpoint_every = c.checkpoint_every.min(c.eval_every.max(1) * 5);
    c.seed = args.seed;
    Ok(c)
}

/// Trains (or resumes) and prints the held-out metrics.
pub fn run(args: &TrainArgs) -> Result<()> {
    let report = train(
        &args.data,
        &args.out,
        config(args)?,
        args.device,
        &Bar::new(),
    )?;
    if report.started_at > 0 {
        println!("resumed at step {}", report.started_at);
    }
    println!(
        "{}: {} steps, {:.1} contrastive samples/s",
        args.out.display(),
        report.step,
        report.samples_per_second
    );
    super::eval_model::print_metrics(&report.test, report.config.batch_size);
    Ok(())
}
