//! [`CemAgent`]: the cross-entropy method over action sequences in a latent space.

use serde::{Deserialize, Serialize};

use super::error::Result;
use super::latent::LatentModel;
use super::latent_agent::{LatentAgent, delegate_latent_agent};
use super::search::SearchConfig;

/// Settings of [`CemAgent`] (and of the privileged [`TrueDynamicsCem`](super::TrueDynamicsCem)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CemConfig {
    /// Candidate sequences per round.
    pub population: usize,
    /// Best candidates the sampling Gaussian is refitted to.
    pub elites: usize,
    /// Rounds per step.
    pub iterations: usize,
    /// Actions per sequence.
    pub horizon: usize,
}

impl Default for CemConfig {
    /// 300 candidates × 4 rounds (about the thesis planner's 1000 evaluations), 30 elites,
    /// two-action sequences.
    fn default() -> Self {
        Self {
            population: 300,
            elites: 30,
            iterations: 4,
            horizon: 2,
        }
    }
}

impl CemConfig {
    /// The search these settings describe.
    pub fn search(&self) -> SearchConfig {
        SearchConfig::cem(self.population, self.elites, self.iterations, self.horizon)
    }
}

/// Latent MPC whose search is the cross-entropy method: the first round samples like
/// [`MpcAgent`](super::MpcAgent); each later round samples a Gaussian fitted to the previous
/// round's elites (picks snapped back onto the object), keeping the best sequence seen.
pub struct CemAgent(LatentAgent);

impl CemAgent {
    /// A CEM agent planning with `model`.
    pub fn new(model: Box<dyn LatentModel>, config: CemConfig) -> Result<Self> {
        let name = format!("cem-k{}", model.latent_size());
        Ok(Self(LatentAgent::new(
            name,
            vec![model],
            None,
            config.search(),
        )?))
    }
}

delegate_latent_agent!(CemAgent);
