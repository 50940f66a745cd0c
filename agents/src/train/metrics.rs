//! Evaluation metrics: contrastive loss, top-1 next-state retrieval accuracy, and (with a
//! decoder) reconstruction and prediction MSE in normalised pixel space.

use burn::module::Module;
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use super::batch::{Batch, Pick};
use crate::dataset::Dataset;
use crate::model::loss::{info_nce, top1_accuracy};
use crate::model::{Cfm, Decoder, ModelConfig};

/// Metrics averaged over evaluation batches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// InfoNCE loss.
    pub contrastive_loss: f64,
    /// Top-1 accuracy of retrieving g(o_{t+1}) among the batch's next states from f(g(o_t), u_t).
    pub top1: f64,
    /// Chance level of `top1` (1 / batch size).
    pub chance: f64,
    /// MSE of decoder(g(o_t)) against o_t (pixels in `[-1, 1]`), once a decoder is trained.
    pub recon_mse: Option<f64>,
    /// MSE of decoder(f(g(o_t), u_t)) against o_{t+1}, once a decoder is trained.
    pub pred_mse: Option<f64>,
}

fn mse(a: Tensor<4>, b: Tensor<4>) -> f64 {
    (a - b).powi_scalar(2).mean().into_scalar::<f32>() as f64
}

/// Evaluates the model on fixed `batches` (without gradients).
pub fn evaluate(
    cfm: &Cfm,
    decoder: Option<&Decoder>,
    ds: &Dataset,
    batches: &[Vec<Pick>],
    config: &ModelConfig,
    device: &Device,
) -> Metrics {
    evaluate_with_steps(cfm, decoder, ds, batches, config, device).0
}

/// [`evaluate`], also returning the squared latent step ‖g(o_t) − g(o_{t+1})‖² of every
/// transition (what [`LatentScale`](super::scale::LatentScale) is made of), from the same
/// encodings.
pub fn evaluate_with_steps(
    cfm: &Cfm,
    decoder: Option<&Decoder>,
    ds: &Dataset,
    batches: &[Vec<Pick>],
    config: &ModelConfig,
    device: &Device,
) -> (Metrics, Vec<f64>) {
    let cfm = cfm.valid();
    let mut steps = Vec::new();
    let decoder = decoder.map(|d| d.valid());
    let (mut loss, mut top1, mut chance, mut recon, mut pred) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for picks in batches {
        let b = Batch::new(ds, picks, config, device);
        let z = cfm.encoder.forward(b.obs.clone());
        let z_next = cfm.encoder.forward(b.next.clone());
        let step = (z.clone() - z_next.clone()).powi_scalar(2).sum_dim(1);
        steps.extend(
            step.into_data()
                .try_to_vec::<f32>()
                .expect("the models compute in f32")
                .into_iter()
                .map(f64::from),
        );
        let p = cfm.transition.forward(z.clone(), b.actions);
        loss += info_nce(
            p.clone(),
            z.clone(),
            z_next.clone(),
            b.mask,
            config.similarity,
        )
        .into_scalar::<f32>() as f64;
        top1 += top1_accuracy(p.clone(), z_next, config.similarity);
        chance += 1.0 / picks.len() as f64;
        if let Some(dec) = &decoder {
            recon += mse(dec.forward(z), b.obs);
            pred += mse(dec.forward(p), b.next);
        }
    }
    let n = batches.len().max(1) as f64;
    let metrics = Metrics {
        contrastive_loss: loss / n,
        top1: top1 / n,
        chance: chance / n,
        recon_mse: decoder.is_some().then_some(recon / n),
        pred_mse: decoder.is_some().then_some(pred / n),
    };
    (metrics, steps)
}

/// One row of `metrics.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricsRow {
    /// Step after which the metrics were taken.
    pub step: usize,
    /// `train` or `test`.
    pub split: String,
    /// Mean training-step loss since the previous row (contrastive or decoder loss).
    pub train_step_loss: f64,
    /// The metrics.
    pub metrics: Metrics,
}

/// Header of `metrics.csv`.
pub const CSV_HEADER: &str =
    "step,split,train_step_loss,contrastive_loss,top1,chance,recon_mse,pred_mse";

impl MetricsRow {
    /// The row as CSV (empty fields where a metric is not available yet).
    pub fn to_csv(&self) -> String {
        let opt = |v: Option<f64>| v.map(|v| format!("{v:.6}")).unwrap_or_default();
        let m = &self.metrics;
        format!(
            "{},{},{:.6},{:.6},{:.6},{:.6},{},{}",
            self.step,
            self.split,
            self.train_step_loss,
            m.contrastive_loss,
            m.top1,
            m.chance,
            opt(m.recon_mse),
            opt(m.pred_mse)
        )
    }

    /// Parses a row written by [`to_csv`](Self::to_csv).
    pub fn from_csv(line: &str) -> Option<Self> {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 8 {
            return None;
        }
        let opt = |s: &str| -> Option<Option<f64>> {
            if s.is_empty() {
                Some(None)
            } else {
                s.parse().ok().map(Some)
            }
        };
        Some(Self {
            step: f[0].parse().ok()?,
            split: f[1].to_string(),
            train_step_loss: f[2].parse().ok()?,
            metrics: Metrics {
                contrastive_loss: f[3].parse().ok()?,
                top1: f[4].parse().ok()?,
                chance: f[5].parse().ok()?,
                recon_mse: opt(f[6])?,
                pred_mse: opt(f[7])?,
            },
        })
    }
}
