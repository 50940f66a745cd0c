//! Latent models the planners search in: an encoder z = g(o) and a forward model
//! ẑ' = f(z, u), both batched. [`CfmLatent`] is a trained contrastive forward model; tests
//! and users may plug in any other [`LatentModel`] (e.g. synthetic dynamics with a known
//! optimum).

use std::path::Path;

use burn::tensor::{Device, Tensor, TensorData};
use drape_envs::Observation;

use super::error::{AgentError, Result};
use crate::model::{
    Cfm, Critic, Frame, ModelConfig, actions_to_tensor, frames_to_tensor, squared_distance,
};
use crate::train::{TrainedModel, load_critic};

/// An encoder and a forward model over latents of size k, evaluated in batches.
pub trait LatentModel: Send {
    /// Latent size k.
    fn latent_size(&self) -> usize;

    /// A short label for traces and tables, e.g. `cloth-k8-c4`.
    fn label(&self) -> String;

    /// Encodes a batch of observations: `B × k` values, row-major.
    fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>>;

    /// Predicts next latents for `B` latents (`z`: `B × k`, row-major) and `B` actions:
    /// `B × k` values.
    fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32>;

    /// The planning cost (lower is better) of `B` candidates towards the goal latent `goal`:
    /// `z` are the latents the candidates' last actions start from, `next` the predicted
    /// latents they end at (both `B × k`) and `actions` those last actions. The default is the
    /// planners' ‖ẑ′ − z_g‖²; a model with a goal critic returns 1 − its predicted IoU.
    fn cost(&self, z: &[f32], next: &[f32], actions: &[[f32; 6]], goal: &[f32]) -> Vec<f32> {
        let _ = (z, actions);
        latent_cost(next, goal, self.latent_size())
    }
}

/// A trained contrastive forward model on burn's CPU backend (or any burn device).
#[derive(Debug)]
pub struct CfmLatent {
    cfm: Cfm,
    critic: Option<Critic>,
    config: ModelConfig,
    device: Device,
    label: String,
}

impl CfmLatent {
    /// Loads the checkpoint folder `dir` (made by `drape train`) onto the CPU.
    pub fn load(dir: &Path) -> Result<Self> {
        Self::load_on(dir, Device::flex())
    }

    /// Loads the checkpoint folder `dir` onto `device`.
    pub fn load_on(dir: &Path, device: Device) -> Result<Self> {
        let model = TrainedModel::load(dir, &device)?;
        let label = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| format!("k{}", model.model_config().k));
        Ok(Self::new(model.cfm, model.config.model, device, label))
    }

    /// Loads the checkpoint folder `dir` with its goal critic (`critic.bpk`, made by `drape
    /// critic`) onto the CPU: planning then scores candidates by 1 − the critic's predicted
    /// IoU, and the label gets `+critic`.
    pub fn load_with_critic(dir: &Path) -> Result<Self> {
        Self::load_with_critic_on(dir, Device::flex())
    }

    /// [`load_with_critic`](Self::load_with_critic) onto `device`.
    pub fn load_with_critic_on(dir: &Path, device: Device) -> Result<Self> {
        let mut model = Self::load_on(dir, device.clone())?;
        model.critic = Some(load_critic(dir, &device)?);
        model.label.push_str("+critic");
        Ok(model)
    }

    /// Whether its planning cost ([`LatentModel::cost`]) comes from a goal critic.
    pub fn has_critic(&self) -> bool {
        self.critic.is_some()
    }

    /// A model from its parts (e.g. freshly initialised, for timing).
    pub fn new(cfm: Cfm, config: ModelConfig, device: Device, label: impl Into<String>) -> Self {
        Self {
            cfm,
            critic: None,
            config,
            device,
            label: label.into(),
        }
    }

    /// The model settings.
    pub fn model_config(&self) -> &ModelConfig {
        &self.config
    }
}

impl LatentModel for CfmLatent {
    fn latent_size(&self) -> usize {
        self.config.k
    }

    fn label(&self) -> String {
        self.label.clone()
    }

    fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>> {
        let size = self.config.image_size;
        let mut frames = Vec::with_capacity(obs.len());
        for o in obs {
            let (Some(rgb), Some(depth)) = (o.rgb.as_slice(), o.depth.as_slice()) else {
                return Err(self.misfit("images must be in standard (row-major) layout".into()));
            };
            if o.height() != size || o.width() != size {
                return Err(self.misfit(format!(
                    "the model sees {size}×{size} images, got {}×{}; make the env with image_size {size}",
                    o.width(),
                    o.height()
                )));
            }
            frames.push(Frame { rgb, depth });
        }
        let x = frames_to_tensor(&frames, &self.config, &self.device);
        Ok(to_vec(self.cfm.encoder.forward(x)))
    }

    fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
        let (b, k) = (actions.len(), self.latent_size());
        debug_assert_eq!(z.len(), b * k);
        let z = Tensor::from_data(TensorData::new(z.to_vec(), [b, k]), &self.device);
        let rows: Vec<&[f32]> = actions.iter().map(|a| a.as_slice()).collect();
        let u = actions_to_tensor(&rows, &self.device);
        to_vec(self.cfm.transition.forward(z, u))
    }

    fn cost(&self, z: &[f32], next: &[f32], actions: &[[f32; 6]], goal: &[f32]) -> Vec<f32> {
        let Some(critic) = &self.critic else {
            return latent_cost(next, goal, self.latent_size());
        };
        let (b, k) = (actions.len(), self.latent_size());
        let rows = |v: Vec<f32>| Tensor::from_data(TensorData::new(v, [b, k]), &self.device);
        let refs: Vec<&[f32]> = actions.iter().map(|a| a.as_slice()).collect();
        let iou = critic.forward(
            rows(z.to_vec()),
            rows(next.to_vec()),
            actions_to_tensor(&refs, &self.device),
            rows(goal.repeat(b)),
        );
        let iou: Vec<f32> = iou
            .into_data()
            .try_to_vec::<f32>()
            .expect("the models compute in f32");
        iou.into_iter().map(|i| 1.0 - i).collect()
    }
}

impl CfmLatent {
    fn misfit(&self, reason: String) -> AgentError {
        AgentError::Observation {
            agent: self.label(),
            reason,
        }
    }
}

/// ‖ẑ′ − z_g‖² of every row of `next` (rows of `k`).
fn latent_cost(next: &[f32], goal: &[f32], k: usize) -> Vec<f32> {
    next.chunks(k).map(|n| squared_distance(n, goal)).collect()
}

fn to_vec(t: Tensor<2>) -> Vec<f32> {
    t.into_data()
        .try_to_vec::<f32>()
        .expect("the models compute in f32")
}
