//! [`RandomAgent`]: the random policy of the datasets — the floor every agent must beat.

use drape_envs::Observation;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

use super::agent::{Agent, Decision, EpisodeContext};
use super::error::Result;
use super::picks::MaskPicks;

/// Picks a uniformly random object pixel and pulls it by a uniformly random pull.
#[derive(Debug, Clone)]
pub struct RandomAgent {
    rng: ChaCha8Rng,
    step: usize,
    context: Option<EpisodeContext>,
}

impl Default for RandomAgent {
    fn default() -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(0),
            step: 0,
            context: None,
        }
    }
}

impl RandomAgent {
    /// A random agent (seeded by each episode's context).
    pub fn new() -> Self {
        Self::default()
    }
}

impl Agent for RandomAgent {
    fn name(&self) -> String {
        "random".into()
    }

    fn config(&self) -> Value {
        json!({"picks": "on the object mask"})
    }

    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
        self.rng = ChaCha8Rng::seed_from_u64(episode.seed);
        self.step = 0;
        self.context = Some(episode.clone());
        Ok(())
    }

    fn act(&mut self, obs: &Observation) -> Result<Decision> {
        let action = MaskPicks::new(obs).sample_action(&mut self.rng);
        let stage = self.context.as_ref().map_or(0, |c| c.stage(self.step));
        let decision = Decision::plain(action, self.step, stage);
        self.step += 1;
        Ok(decision)
    }
}
