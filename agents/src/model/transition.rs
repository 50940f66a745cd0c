//! The forward model f(z, u): predicted next latent from a latent and a pick-pull action.

use burn::module::Module;
use burn::nn::{Initializer, Linear, LinearConfig};
use burn::tensor::activation::{relu, tanh};
use burn::tensor::{Device, Tensor};

use super::config::{ModelConfig, TransitionKind};

/// Dimension of a [`PickPull`](drape_envs::PickPull) action.
pub const ACTION_DIM: usize = 6;

/// The forward model: a 3-layer MLP on `[z, u]` whose output is z' itself
/// ([`TransitionKind::Mlp`]), the entries of a matrix W with z' = W·z
/// ([`TransitionKind::ReparamW`]), or the change z' − z ([`TransitionKind::Residual`]).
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
    /// Whether the output is added to z.
    pub residual: bool,
}

impl Transition {
    /// A freshly initialised forward model.
    pub fn new(config: &ModelConfig, device: &Device) -> Self {
        let (k, h) = (config.k, config.hidden);
        let reparam_w = config.transition == TransitionKind::ReparamW;
        let residual = config.transition == TransitionKind::Residual;
        let out = if reparam_w { k * k } else { k };
        let last = LinearConfig::new(h, out);
        let last = if residual {
            last.with_initializer(Initializer::Zeros)
        } else {
            last
        };
        Self {
            fc1: LinearConfig::new(k + ACTION_DIM, h).init(device),
            fc2: LinearConfig::new(h, h).init(device),
            fc3: last.init(device),
            k,
            reparam_w,
            residual,
        }
    }

    /// `z: [B, k]`, `u: [B, 6]` → predicted next latent `[B, k]`.
    pub fn forward(&self, z: Tensor<2>, u: Tensor<2>) -> Tensor<2> {
        let x = Tensor::cat(vec![z.clone(), u], 1);
        let x = relu(self.fc1.forward(x));
        let x = relu(self.fc2.forward(x));
        let out = self.fc3.forward(x);
        if self.residual {
            return z + out;
        }
        if !self.reparam_w {
            return out;
        }
        let b = z.dims()[0];
        let k = self.k;
        let w = tanh(out.reshape([b, k, k])).div_scalar((k as f32).sqrt());
        w.matmul(z.reshape([b, k, 1])).reshape([b, k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Channels;

    fn model(kind: TransitionKind) -> (Transition, Device) {
        let device = Device::flex();
        device.seed(3);
        let mut config = ModelConfig::new(8, Channels::Rgb);
        config.transition = kind;
        (Transition::new(&config, &device), device)
    }

    #[test]
    fn an_untrained_residual_model_predicts_exactly_no_change() {
        let (f, device) = model(TransitionKind::Residual);
        let z = Tensor::<2>::random(
            [5, 8],
            burn::tensor::Distribution::Normal(0.0, 1.0),
            &device,
        );
        let u = Tensor::<2>::random(
            [5, 6],
            burn::tensor::Distribution::Uniform(-1.0, 1.0),
            &device,
        );
        let next = f.forward(z.clone(), u.clone());
        assert_eq!(next.into_data(), z.clone().into_data());
        // the plain MLP does not start there
        let (mlp, _) = model(TransitionKind::Mlp);
        assert_ne!(mlp.forward(z.clone(), u).into_data(), z.into_data());
    }
}
