//! [`MpcAgent`]: the thesis's Algorithm 2 — latent model-predictive control by random
//! shooting with one fixed model.

use serde::{Deserialize, Serialize};

use super::error::Result;
use super::latent::LatentModel;
use super::latent_agent::{LatentAgent, delegate_latent_agent};
use super::search::SearchConfig;

/// Settings of [`MpcAgent`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MpcConfig {
    /// Candidate action sequences per step, each scored by ‖f(z, u) − z_g‖²; the zero action
    /// (leave the object alone, predicted ẑ' = z) is always a candidate too.
    pub candidates: usize,
    /// Look-ahead n: actions per candidate sequence (the thesis baseline: 1).
    pub horizon: usize,
}

impl Default for MpcConfig {
    /// The thesis baseline: 1000 candidates, n = 1.
    fn default() -> Self {
        Self {
            candidates: 1000,
            horizon: 1,
        }
    }
}

/// Random-shooting MPC in the latent space of one model: every step it samples
/// `candidates` sequences (picks on the object mask, uniform pulls), predicts each through the
/// forward model in one batch, and carries out the first action of the sequence whose
/// predicted latent is nearest the active sub-goal's. Re-plans every step.
pub struct MpcAgent(LatentAgent);

impl MpcAgent {
    /// An MPC agent planning with `model`.
    pub fn new(model: Box<dyn LatentModel>, config: MpcConfig) -> Result<Self> {
        let name = format!("mpc-k{}", model.latent_size());
        let search = SearchConfig::shooting(config.candidates, config.horizon);
        Ok(Self(LatentAgent::new(name, vec![model], None, search)?))
    }
}

delegate_latent_agent!(MpcAgent);
