//! The mode selector of the hybrid controller (thesis Algorithm 1): from the coarsest
//! model's latents it decides which model of the set K plans the next action — coarse far
//! from the sub-goal, fine near it.

use serde::{Deserialize, Serialize};

use super::error::{AgentError, Result};
use crate::model::squared_distance;

/// When the selector moves to a finer model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Criterion {
    /// G_ε-prox: the observation is near the sub-goal, ‖z − z_g‖² ≤ ε.
    Prox,
    /// G_ε-conv: the coarse controller has converged, ‖z_t − z_{t+1}‖² ≤ ε between two
    /// consecutive observations.
    Conv,
}

impl std::str::FromStr for Criterion {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "prox" => Ok(Self::Prox),
            "conv" => Ok(Self::Conv),
            _ => Err(format!(
                "unknown switching criterion '{s}'; use prox or conv"
            )),
        }
    }
}

/// Switching rule and its state within one stage.
///
/// Every step the criterion is evaluated on the coarsest model's latents: when it holds the
/// selector moves one model finer, otherwise one model coarser (so a controller that drifts
/// away from the sub-goal, or stops converging, hands back to the coarse model). Each new
/// stage starts on the coarsest model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeSelector {
    criterion: Criterion,
    epsilon: f32,
    models: usize,
    level: usize,
    previous: Option<Vec<f32>>,
}

impl ModeSelector {
    /// A selector over `models` models (coarse → fine) with threshold `epsilon`.
    pub fn new(criterion: Criterion, epsilon: f32, models: usize) -> Result<Self> {
        if !(epsilon.is_finite() && epsilon >= 0.0) {
            return Err(AgentError::Config(format!(
                "epsilon must be a non-negative number, got {epsilon}"
            )));
        }
        if models == 0 {
            return Err(AgentError::Config("the model set K is empty".into()));
        }
        Ok(Self {
            criterion,
            epsilon,
            models,
            level: 0,
            previous: None,
        })
    }

    /// The criterion.
    pub fn criterion(&self) -> Criterion {
        self.criterion
    }

    /// The threshold ε.
    pub fn epsilon(&self) -> f32 {
        self.epsilon
    }

    /// Starts a stage on the coarsest model.
    pub fn reset(&mut self) {
        self.level = 0;
        self.previous = None;
    }

    /// The model now active (0 = coarsest).
    pub fn level(&self) -> usize {
        self.level
    }

    /// Chooses the model for the next action from the coarse latent `z` of the observation
    /// and `goal` of the sub-goal. Returns the model index and the value compared with ε
    /// (`None` on the first step of a stage under G-conv, which then stays coarse).
    pub fn select(&mut self, z: &[f32], goal: &[f32]) -> (usize, Option<f32>) {
        let value = match self.criterion {
            Criterion::Prox => Some(squared_distance(z, goal)),
            Criterion::Conv => self.previous.as_deref().map(|p| squared_distance(z, p)),
        };
        self.previous = Some(z.to_vec());
        let holds = value.is_some_and(|v| v <= self.epsilon);
        self.level = if holds {
            (self.level + 1).min(self.models - 1)
        } else {
            self.level.saturating_sub(1)
        };
        (self.level, value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prox_goes_fine_near_the_goal_and_back_when_far() {
        let mut s = ModeSelector::new(Criterion::Prox, 8.0, 2).unwrap();
        let goal = [0.0, 0.0];
        // distances² 25, 9, 4 (≤ 8: fine), 1, then 16 (far again: coarse)
        let picks: Vec<_> = [[5.0, 0.0], [3.0, 0.0], [2.0, 0.0], [1.0, 0.0], [4.0, 0.0]]
            .iter()
            .map(|z| s.select(z, &goal))
            .collect();
        let levels: Vec<usize> = picks.iter().map(|p| p.0).collect();
        assert_eq!(levels, [0, 0, 1, 1, 0]);
        assert_eq!(picks[2].1, Some(4.0));
    }

    #[test]
    fn conv_goes_fine_once_the_coarse_latent_stops_moving_and_back_when_it_moves() {
        let mut s = ModeSelector::new(Criterion::Conv, 1.0, 2).unwrap();
        let goal = [100.0];
        // steps of 3, 2, 0.5 (converged: fine), 0.5, then a jump of 4 (coarse again)
        let zs = [[0.0], [3.0], [5.0], [5.5], [6.0], [10.0]];
        let levels: Vec<usize> = zs.iter().map(|z| s.select(z, &goal).0).collect();
        assert_eq!(levels, [0, 0, 0, 1, 1, 0]);
    }

    #[test]
    fn a_new_stage_starts_coarse_and_three_models_step_one_at_a_time() {
        let mut s = ModeSelector::new(Criterion::Prox, 1.0, 3).unwrap();
        let near = [0.1];
        let levels: Vec<usize> = (0..4).map(|_| s.select(&near, &[0.0]).0).collect();
        assert_eq!(levels, [1, 2, 2, 2]);
        s.reset();
        assert_eq!(s.level(), 0);
        assert_eq!(s.select(&[5.0], &[0.0]).0, 0);
    }

    #[test]
    fn bad_settings_are_refused() {
        assert!(ModeSelector::new(Criterion::Prox, f32::NAN, 2).is_err());
        assert!(ModeSelector::new(Criterion::Conv, -1.0, 2).is_err());
        assert!(ModeSelector::new(Criterion::Conv, 1.0, 0).is_err());
        assert!(
            "near"
                .parse::<Criterion>()
                .unwrap_err()
                .contains("prox or conv")
        );
    }
}
