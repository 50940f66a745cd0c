//! What an agent saw and decided at each step, saved with every episode so that switching
//! behaviour (which model was active, how far the sub-goal was) and predictions can be plotted.

use serde::{Deserialize, Serialize};

use crate::model::squared_distance;

/// One step of an agent's reasoning.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StepTrace {
    /// Actions taken before this one in the episode.
    pub step: usize,
    /// The sub-goal being tracked (0 for short-horizon tasks).
    pub stage: usize,
    /// Index of the active model in the agent's model set (`None` for model-free agents).
    pub model: Option<usize>,
    /// Latent size k of the active model.
    pub latent_size: Option<usize>,
    /// ‖z − z_g‖² in the active model's latent space, before acting.
    pub distance: Option<f32>,
    /// The value the mode selector compared with its ε (hybrid agents only).
    pub selector_value: Option<f32>,
    /// The action taken, `[u, v, d, Δv, Δu, Δd]`.
    pub action: [f32; 6],
    /// Whether the planner chose to leave the object alone (the zero action: a pick off the
    /// object, which the environment carries out as a no-op).
    pub stay: bool,
    /// Planning cost of the chosen candidate (predicted ‖ẑ' − z_g‖², or −reward for
    /// privileged planners).
    pub cost: Option<f32>,
    /// Planning cost of leaving the object alone, as the agent's zero-action scoring makes it
    /// (`None` where no hold was possible or the agent does not plan).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_cost: Option<f32>,
    /// Planning cost of the best candidate pull (whether or not it was chosen).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub best_cost: Option<f32>,
    /// The judge's costs of holding and of the chosen pull, `[hold, pull]` (planners with a
    /// [`Judge`](super::Judge) only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub judge: Option<[f32; 2]>,
    /// Predicted next latent ẑ' = f(z, u) of the active model.
    pub predicted: Option<Vec<f32>>,
    /// The next observation's latent in the same model, filled in once it is seen.
    pub actual: Option<Vec<f32>>,
}

/// How long a decision took (kept apart from [`StepTrace`], which is identical for identical
/// seeds while timings are not).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanTiming {
    /// Milliseconds spent encoding observations.
    pub encode_ms: f64,
    /// Milliseconds spent planning (encoding excluded).
    pub plan_ms: f64,
}

impl StepTrace {
    /// ‖ẑ' − z'‖²: how far the prediction was from what happened, when both are known.
    pub fn prediction_error(&self) -> Option<f32> {
        match (&self.predicted, &self.actual) {
            (Some(p), Some(a)) => Some(squared_distance(p, a)),
            _ => None,
        }
    }
}
