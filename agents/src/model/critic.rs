//! The goal critic: a learned planning cost. From a latent z, a candidate's predicted next
//! latent ẑ′ = f(z, u), the action u and the goal's latent z_g it predicts the IoU of the
//! outcome's object mask with the goal's — the quantity the tasks score — instead of trusting
//! ‖ẑ′ − z_g‖² to order the candidates. It is trained on the frozen encoder and forward model
//! (`drape critic`), on the outcomes of every pull recorded from a state (the recorded one, the
//! hard negatives and holding still), so it learns what a prediction of this forward model
//! means for the mask, errors included.

use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::{relu, sigmoid};
use burn::tensor::{Device, Tensor};
use serde::{Deserialize, Serialize};

use super::error::ModelError;
use super::transition::ACTION_DIM;

/// The critic's architecture (saved in `critic.json`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriticConfig {
    /// Latent size k of the model it scores for.
    pub k: usize,
    /// Hidden width of its two hidden layers.
    pub hidden: usize,
}

impl CriticConfig {
    /// Input width: `[z, ẑ′, u, z_g, (ẑ′ − z_g)², (z − z_g)²]`.
    pub fn inputs(&self) -> usize {
        5 * self.k + ACTION_DIM
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.k == 0 || self.hidden == 0 {
            return Err(ModelError::Config(format!(
                "a critic needs k ≥ 1 and a hidden width ≥ 1 (got k = {}, hidden = {})",
                self.k, self.hidden
            )));
        }
        Ok(())
    }
}

/// The critic network: a 3-layer MLP, ReLU, sigmoid output (a predicted IoU in (0, 1)).
#[derive(Module, Debug)]
pub struct Critic {
    /// `[5k + 6 → hidden]`.
    pub fc1: Linear,
    /// `[hidden → hidden]`.
    pub fc2: Linear,
    /// `[hidden → 1]`.
    pub fc3: Linear,
}

impl Critic {
    /// A freshly initialised critic.
    pub fn new(config: &CriticConfig, device: &Device) -> Self {
        let h = config.hidden;
        Self {
            fc1: LinearConfig::new(config.inputs(), h).init(device),
            fc2: LinearConfig::new(h, h).init(device),
            fc3: LinearConfig::new(h, 1).init(device),
        }
    }

    /// `z`, `next` (ẑ′), `goal`: `[B, k]`; `u`: `[B, 6]` → predicted IoU `[B]`.
    pub fn forward(
        &self,
        z: Tensor<2>,
        next: Tensor<2>,
        u: Tensor<2>,
        goal: Tensor<2>,
    ) -> Tensor<1> {
        let gap_next = (next.clone() - goal.clone()).powi_scalar(2);
        let gap_now = (z.clone() - goal.clone()).powi_scalar(2);
        let x = Tensor::cat(vec![z, next, u, goal, gap_next, gap_now], 1);
        let x = relu(self.fc1.forward(x));
        let x = relu(self.fc2.forward(x));
        let b = x.dims()[0];
        sigmoid(self.fc3.forward(x)).reshape([b])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;

    #[test]
    fn it_scores_one_iou_per_row_between_0_and_1() {
        let device = Device::flex();
        device.seed(1);
        let config = CriticConfig { k: 8, hidden: 16 };
        let critic = Critic::new(&config, &device);
        let r = |cols| Tensor::<2>::random([5, cols], Distribution::Normal(0.0, 1.0), &device);
        let iou = critic.forward(r(8), r(8), r(6), r(8));
        let v = iou.into_data().try_to_vec::<f32>().unwrap();
        assert_eq!(v.len(), 5);
        assert!(v.iter().all(|x| *x > 0.0 && *x < 1.0), "{v:?}");
        assert!(CriticConfig { k: 8, hidden: 0 }.validate().is_err());
    }
}
