//! The forward model f(z, u): predicted next latent from a latent and a pick-pull action.

use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::{relu, tanh};
use burn::tensor::{Device, Tensor};

use super::config::{ModelConfig, TransitionKind};

/// Dimension of a [`PickPull`](drape_envs::PickPull) action.
pub const ACTION_DIM: usize = 6;

/// The forward model: a 3-layer MLP on `[z, u]` whose output is either z' itself
/// ([`TransitionKind::Mlp`]) or the entries of a matrix W with z' = W·z
/// ([`TransitionKind::ReparamW`]).
#[derive(Module, Debug)]
pub struct Transition {
    /// `[k + 6 → hidden]`.
    pub fc1: Linear,
    /// `[hidden → hidden]`.
    pub fc2: Linear,
    /// `[hidden → k]` (MLP) or `[hidden → k²]` (W·z).
    pub fc3: Linear,
    /// Latent size k.
    pub k: usize,
    /// Whether the output is a matrix W applied to z.
    pub reparam_w: bool,
}

impl Transition {
    /// A freshly initialised forward model.
    pub fn new(config: &ModelConfig, device: &Device) -> Self {
        let (k, h) = (config.k, config.hidden);
        let reparam_w = config.transition == TransitionKind::ReparamW;
        let out = if reparam_w { k * k } else { k };
        Self {
            fc1: LinearConfig::new(k + ACTION_DIM, h).init(device),
            fc2: LinearConfig::new(h, h).init(device),
            fc3: LinearConfig::new(h, out).init(device),
            k,
            reparam_w,
        }
    }

    /// `z: [B, k]`, `u: [B, 6]` → predicted next latent `[B, k]`.
    pub fn forward(&self, z: Tensor<2>, u: Tensor<2>) -> Tensor<2> {
        let x = Tensor::cat(vec![z.clone(), u], 1);
        let x = relu(self.fc1.forward(x));
        let x = relu(self.fc2.forward(x));
        let out = self.fc3.forward(x);
        if !self.reparam_w {
            return out;
        }
        let b = z.dims()[0];
        let k = self.k;
        let w = tanh(out.reshape([b, k, k])).div_scalar((k as f32).sqrt());
        w.matmul(z.reshape([b, k, 1])).reshape([b, k])
    }
}
