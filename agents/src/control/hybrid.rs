//! [`HybridAgent`]: the thesis's Algorithm 1 — the coarse-to-fine controller that switches
//! the latent size during a task.

use serde::{Deserialize, Serialize};

use super::error::Result;
use super::latent::LatentModel;
use super::latent_agent::{LatentAgent, delegate_latent_agent};
use super::search::SearchConfig;
use super::selector::{Criterion, ModeSelector};
use crate::train::LatentScale;

/// Settings of [`HybridAgent`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HybridConfig {
    /// G-prox or G-conv.
    pub criterion: Criterion,
    /// The threshold ε, in the coarsest model's squared latent distance (thesis: 8 for
    /// G-prox, 1 for G-conv on the short-horizon tasks; G4-prox on tracking tasks).
    pub epsilon: f32,
    /// Candidates per step of the n-step MPC.
    pub candidates: usize,
    /// Look-ahead n.
    pub horizon: usize,
}

impl HybridConfig {
    /// The thesis's settings for `criterion` on the short-horizon tasks.
    pub fn thesis(criterion: Criterion) -> Self {
        Self {
            criterion,
            epsilon: match criterion {
                Criterion::Prox => 8.0,
                Criterion::Conv => 1.0,
            },
            candidates: 1000,
            horizon: 1,
        }
    }

    /// The thesis's settings with ε set from the coarsest model's measured latent scale
    /// ([`LatentScale`]), so the thresholds mean the same for any trained model: G-prox
    /// goes finer once the sub-goal is within a typical action (the median squared latent
    /// step of one action), G-conv once the latent moves less than a small action (the 10th
    /// percentile).
    pub fn calibrated(criterion: Criterion, scale: &LatentScale) -> Self {
        Self {
            epsilon: match criterion {
                Criterion::Prox => scale.step_sq_p50,
                Criterion::Conv => scale.step_sq_p10,
            } as f32,
            ..Self::thesis(criterion)
        }
    }
}

/// Coarse-to-fine latent MPC: the coarsest model encodes observation and sub-goal, the mode
/// selector ([`ModeSelector`]) picks the active model from the set K, which then plans by
/// random shooting; sub-goals advance stage by stage with the episode's budget.
pub struct HybridAgent(LatentAgent);

impl HybridAgent {
    /// A hybrid agent over `models`, coarsest (smallest k) first.
    pub fn new(models: Vec<Box<dyn LatentModel>>, config: HybridConfig) -> Result<Self> {
        let ks: Vec<String> = models.iter().map(|m| m.latent_size().to_string()).collect();
        let name = format!(
            "hybrid-{}{}-k{}",
            match config.criterion {
                Criterion::Prox => "prox",
                Criterion::Conv => "conv",
            },
            config.epsilon,
            ks.join("-")
        );
        let selector = ModeSelector::new(config.criterion, config.epsilon, models.len())?;
        let search = SearchConfig::shooting(config.candidates, config.horizon);
        Ok(Self(LatentAgent::new(
            name,
            models,
            Some(selector),
            search,
        )?))
    }
}

delegate_latent_agent!(HybridAgent);
