//! `drape eval-model`: the metrics of a trained model on the held-out split of a dataset.

use std::path::Path;

use serde::Serialize;

use super::batch::{eval_batches, planes_read_by};
use super::checkpoint::TrainedModel;
use super::device::DeviceKind;
use super::error::TrainError;
use super::metrics::{Metrics, evaluate_with_steps};
use super::scale::LatentScale;
use crate::dataset::Dataset;

/// The result of [`eval_model`].
#[derive(Debug, Clone, Serialize)]
pub struct EvalReport {
    /// Held-out transitions evaluated.
    pub transitions: usize,
    /// Batch size of the retrieval (chance is 1 / batch).
    pub batch_size: usize,
    /// The metrics.
    pub metrics: Metrics,
    /// How far one action moves the latent on the same transitions.
    pub latent_scale: LatentScale,
}

/// Evaluates the model in `model_dir` on the test split of the dataset in `data`, over
/// `batches` batches of `batch_size` transitions from distinct trajectories.
pub fn eval_model(
    model_dir: &Path,
    data: &Path,
    batch_size: usize,
    batches: usize,
    device: DeviceKind,
) -> Result<EvalReport, TrainError> {
    let device = device.device()?;
    let model = TrainedModel::load(model_dir, &device)?;
    let c = model.model_config();
    let ds = Dataset::load_planes(data, planes_read_by(c.channels))?;
    if ds.image_size() != c.image_size {
        return Err(TrainError::Config(format!(
            "the model takes {0}×{0} images, the dataset in {1} has {2}×{2}; evaluate on a dataset collected at --image-size {0}",
            c.image_size,
            data.display(),
            ds.image_size()
        )));
    }
    let picks = eval_batches(
        &ds.manifest.split.test,
        ds.traj_len(),
        batch_size,
        batches.max(1),
        model.config.seed ^ 0xE7A1,
    );
    let (metrics, steps) =
        evaluate_with_steps(&model.cfm, model.trained_decoder(), &ds, &picks, c, &device);
    let latent_scale = LatentScale::from_distances(steps)?;
    Ok(EvalReport {
        transitions: picks.iter().map(Vec::len).sum(),
        batch_size: picks.first().map_or(0, Vec::len),
        metrics,
        latent_scale,
    })
}
