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
    /// z' = z + MLP(z, u), starting from "nothing moves" (last layer at zero).
    Residual,
}

/// Similarities on the command line.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum SimilarityArg {
    /// μ = exp(−‖z − z'‖²).
    L2,
    /// μ = exp(z·z').
    Dot,
}

/// The forward model's hidden width on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hidden {
    /// This many units.
    Width(usize),
    /// [`auto_hidden`] of the latent size.
    Auto,
}

impl std::str::FromStr for Hidden {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if s == "auto" {
            return Ok(Hidden::Auto);
        }
        match s.parse::<usize>() {
            Ok(h) if h > 0 => Ok(Hidden::Width(h)),
            _ => Err(format!(
                "--hidden '{s}': give a width of at least 1, or auto (max(64, 4·k))"
            )),
        }
    }
}

/// The hidden width `--hidden auto` gives latent size `k`: max(64, 4·k).
pub fn auto_hidden(k: usize) -> usize {
    (4 * k).max(64)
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
    /// Contrastive steps. Repeating a run's flags with a larger --steps extends it (while it has
    /// not begun its decoder steps): the result is the longer run, to the bit.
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
    /// Hidden width of the forward model: a number, or `auto` for max(64, 4·k), a width that
    /// grows with the latent (k = 64 gets 256). The shipped models use 64.
    #[arg(long, default_value = "64")]
    pub hidden: Hidden,
    /// InfoNCE similarity.
    #[arg(long, value_enum, default_value_t = SimilarityArg::L2)]
    pub similarity: SimilarityArg,
    /// Evaluate every this many steps.
    #[arg(long)]
    pub eval_every: Option<usize>,
    /// Train as if the dataset had no hard negatives (they are scored by default when
    /// `drape collect --hard-negatives` made them), e.g. to measure what they add.
    #[arg(long)]
    pub ignore_hard_negatives: bool,
    /// Train on the hard negatives as transitions too: every pull made from a state (the
    /// recorded one and its hard negatives) must predict its own outcome against the others'
    /// from that state; needs a dataset with hard negatives. Off by default.
    #[arg(long, conflicts_with = "ignore_hard_negatives")]
    pub every_pull: bool,
    /// Seed of weights and batches.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[arg(long, default_value = "cpu", help = super::DEVICE_HELP)]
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
        TransitionArg::Residual => TransitionKind::Residual,
    };
    model.hidden = match args.hidden {
        Hidden::Width(h) => h,
        Hidden::Auto => auto_hidden(args.k),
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
    c.use_hard_negatives = !args.ignore_hard_negatives;
    c.every_pull = args.every_pull;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hidden_takes_a_width_or_auto_which_grows_with_k() {
        assert_eq!("128".parse::<Hidden>(), Ok(Hidden::Width(128)));
        assert_eq!("auto".parse::<Hidden>(), Ok(Hidden::Auto));
        assert_eq!(
            (auto_hidden(8), auto_hidden(32), auto_hidden(64)),
            (64, 128, 256)
        );
        let e = "0".parse::<Hidden>().unwrap_err();
        assert!(e.contains("'0'") && e.contains("auto"), "{e}");
    }
}
