//! Training settings and the two presets: `paper` (the thesis's schedule, for a GPU) and
//! `cpu` (a narrower model and shorter schedule that trains in about half an hour on two
//! cores).

use serde::{Deserialize, Serialize};

use super::error::TrainError;
use crate::model::ModelConfig;

/// Named training schedules.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// Thesis schedule: full-width encoder, batch 128, 30k contrastive steps, Adam 1e-3,
    /// weight decay 1e-6, gradient clipping 20 (collect 200k samples for it).
    Paper,
    /// Two-core schedule: encoder width 0.5, batch 32, 600 contrastive steps and 200 decoder
    /// steps (about half an hour on two busy cores; 400 + 100 steps gave held-out top-1 0.85 on
    /// a 200-trajectory rope set).
    Cpu,
}

impl std::str::FromStr for Preset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "paper" => Ok(Preset::Paper),
            "cpu" => Ok(Preset::Cpu),
            _ => Err(format!("unknown preset '{s}'; use paper or cpu")),
        }
    }
}

/// Everything that determines a training run. Saved as `config.json` in the checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    /// The model.
    pub model: ModelConfig,
    /// Contrastive steps (encoder and forward model).
    pub steps: usize,
    /// Decoder steps on the frozen encoder, after the contrastive steps.
    pub decoder_steps: usize,
    /// Transitions per batch (from distinct trajectories where the data allows).
    pub batch_size: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// Adam weight decay (L2 penalty).
    pub weight_decay: f32,
    /// Gradient clipping: largest L2 norm of each parameter's gradient.
    pub grad_clip: f32,
    /// Evaluate on held-out data every this many steps.
    pub eval_every: usize,
    /// Held-out batches per evaluation.
    pub eval_batches: usize,
    /// Save a checkpoint every this many steps.
    pub checkpoint_every: usize,
    /// Seed of the initial weights and of the batch draws (step `s` draws from a stream
    /// derived from this seed and `s`, so a resumed run draws the same batches).
    pub seed: u64,
    /// Score the dataset's hard negatives in the InfoNCE loss when it has them (on by
    /// default; off trains as if the dataset had none, for comparisons).
    #[serde(default = "yes")]
    pub use_hard_negatives: bool,
    /// Train on the hard negatives as transitions too: each one's own pull predicts its own
    /// outcome against the recorded outcome and the other negatives' from the same state
    /// ([`info_nce_every_pull`](crate::model::loss::info_nce_every_pull)); off by default
    /// (the loss of the runs before it, which load unchanged).
    #[serde(default)]
    pub every_pull: bool,
}

fn yes() -> bool {
    true
}

impl TrainConfig {
    /// The settings of `preset` for `model` (whose width the preset may change).
    pub fn preset(preset: Preset, mut model: ModelConfig) -> Self {
        match preset {
            Preset::Paper => Self {
                model,
                steps: 30_000,
                decoder_steps: 10_000,
                batch_size: 128,
                lr: 1e-3,
                weight_decay: 1e-6,
                grad_clip: 20.0,
                eval_every: 500,
                eval_batches: 8,
                checkpoint_every: 1_000,
                seed: 0,
                use_hard_negatives: true,
                every_pull: false,
            },
            Preset::Cpu => {
                model.width = 0.5;
                Self {
                    model,
                    steps: 600,
                    decoder_steps: 200,
                    batch_size: 32,
                    lr: 1e-3,
                    weight_decay: 1e-6,
                    grad_clip: 20.0,
                    eval_every: 50,
                    eval_batches: 4,
                    checkpoint_every: 100,
                    seed: 0,
                    use_hard_negatives: true,
                    every_pull: false,
                }
            }
        }
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<(), TrainError> {
        self.model.validate()?;
        let bad = |m: &str| Err(TrainError::Config(m.to_string()));
        if self.batch_size < 2 {
            return bad("batch size must be at least 2 (the loss needs negatives)");
        }
        if self.steps == 0 {
            return bad("--steps must be at least 1");
        }
        if self.eval_every == 0 || self.checkpoint_every == 0 || self.eval_batches == 0 {
            return bad("eval and checkpoint intervals and eval batches must be at least 1");
        }
        if !self.lr.is_finite() || self.lr <= 0.0 {
            return bad("learning rate must be positive");
        }
        Ok(())
    }

    /// All steps of the run.
    pub fn total_steps(&self) -> usize {
        self.steps + self.decoder_steps
    }
}
