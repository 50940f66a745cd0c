//! The settings of the privileged searches through the true simulator
//! ([`TrueDynamicsCem`](super::TrueDynamicsCem)): how many candidates they simulate
//! ([`SearchBudget`]) and what a simulated outcome is scored by ([`OutcomeScore`]).
//!
//! A reference planner is only a ceiling once a bigger budget no longer moves its mean, so the
//! budget is a setting of the spec (`true-cem/budget=64x3`), not a constant. The score matters
//! on the rope: a thin rope's mask often does not overlap the goal's at all, every candidate
//! then has IoU 0 and an IoU-scored search has nothing to follow; the shape distance (the mean
//! vertex distance, which the records carry as `final_shape_distance`) never goes blind.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::cem::CemConfig;
use super::choice::named_choice;
use super::error::AgentError;

/// Candidates per round and rounds of a simulator search: `NxR` in a spec (`64x3`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct SearchBudget {
    /// Candidates simulated per round.
    pub candidates: usize,
    /// Rounds; each after the first samples around the previous round's best quarter.
    pub rounds: usize,
}

impl Default for SearchBudget {
    /// 16 candidates × 2 rounds: small enough for a test, far from a ceiling on the cloth.
    fn default() -> Self {
        Self {
            candidates: 16,
            rounds: 2,
        }
    }
}

impl SearchBudget {
    /// The most candidates per round a spec may ask for (a cloth candidate costs about a fifth
    /// of a second: 4,096 × 40 actions is already 9 hours a trial on one core).
    pub const MAX_CANDIDATES: usize = 4096;
    /// The most rounds a spec may ask for.
    pub const MAX_ROUNDS: usize = 16;

    /// Simulations per action.
    pub fn simulations(&self) -> usize {
        self.candidates * self.rounds
    }

    /// The search these settings make: one action per candidate, the best quarter of each
    /// round kept as elites.
    pub fn cem_config(&self) -> CemConfig {
        CemConfig {
            population: self.candidates,
            elites: (self.candidates / 4).max(1),
            iterations: self.rounds,
            horizon: 1,
        }
    }
}

impl fmt::Display for SearchBudget {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}x{}", self.candidates, self.rounds)
    }
}

impl FromStr for SearchBudget {
    type Err = AgentError;

    fn from_str(text: &str) -> Result<Self, AgentError> {
        let bad = || {
            AgentError::Config(format!(
                "budget '{text}' is not CANDIDATESxROUNDS; give e.g. 64x3 (4 to {} candidates, 1 to {} rounds)",
                Self::MAX_CANDIDATES,
                Self::MAX_ROUNDS
            ))
        };
        let (n, r) = text.split_once('x').ok_or_else(bad)?;
        let (candidates, rounds) = (
            n.parse::<usize>().map_err(|_| bad())?,
            r.parse::<usize>().map_err(|_| bad())?,
        );
        if !(4..=Self::MAX_CANDIDATES).contains(&candidates)
            || !(1..=Self::MAX_ROUNDS).contains(&rounds)
        {
            return Err(bad());
        }
        Ok(Self { candidates, rounds })
    }
}

/// What a simulated outcome is scored by (lower cost is better).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum OutcomeScore {
    /// −IoU of the outcome's mask with the active sub-goal's (the default; the task's reward).
    #[default]
    #[serde(rename = "iou")]
    Iou,
    /// The outcome's shape distance to the active sub-goal (metres, mean over vertices,
    /// minimised over the object's symmetries).
    #[serde(rename = "shape")]
    Shape,
    /// −IoU, ties broken by the shape distance: −IoU + [`SHAPE_TIE_BREAK`] · d / (1 + d), so
    /// where no candidate overlaps the goal the one nearest in shape wins.
    #[serde(rename = "iou+shape")]
    IouShape,
}

/// The weight of the shape distance in [`OutcomeScore::IouShape`]: its term stays below this,
/// so it orders only candidates whose IoUs are equal or within it.
pub const SHAPE_TIE_BREAK: f64 = 1e-4;

impl OutcomeScore {
    /// Every score, the default first.
    pub const ALL: [OutcomeScore; 3] = [
        OutcomeScore::Iou,
        OutcomeScore::Shape,
        OutcomeScore::IouShape,
    ];

    /// The name in specs and records.
    pub fn name(self) -> &'static str {
        match self {
            OutcomeScore::Iou => "iou",
            OutcomeScore::Shape => "shape",
            OutcomeScore::IouShape => "iou+shape",
        }
    }

    /// The cost of an outcome with mask IoU `iou` and shape distance `shape` (metres) to the
    /// active sub-goal.
    pub fn cost(self, iou: f64, shape: f64) -> f32 {
        match self {
            OutcomeScore::Iou => -iou as f32,
            OutcomeScore::Shape => shape as f32,
            OutcomeScore::IouShape => (-iou + SHAPE_TIE_BREAK * shape / (1.0 + shape)) as f32,
        }
    }
}

named_choice!(
    OutcomeScore,
    "outcome score",
    "iou (the mask IoU with the goal), shape (the mean vertex distance to it) or iou+shape (IoU, ties broken by the shape distance)"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn budgets_round_trip_and_bad_ones_say_the_form() {
        let b: SearchBudget = "64x3".parse().unwrap();
        assert_eq!((b.candidates, b.rounds, b.simulations()), (64, 3, 192));
        assert_eq!(b.to_string(), "64x3");
        let c = b.cem_config();
        assert_eq!(
            (c.population, c.elites, c.iterations, c.horizon),
            (64, 16, 3, 1)
        );
        // the default is the planner's historical small budget, so its records keep their config
        assert_eq!(
            SearchBudget::default().cem_config(),
            CemConfig {
                population: 16,
                elites: 4,
                iterations: 2,
                horizon: 1
            }
        );
        for bad in [
            "64", "64x", "x3", "64*3", "2x3", "64x0", "64x17", "5000x2", "-4x2",
        ] {
            let err = bad.parse::<SearchBudget>().unwrap_err().to_string();
            assert!(err.contains(bad) && err.contains("64x3"), "{err}");
        }
    }

    #[test]
    fn the_tie_break_orders_equal_ious_by_shape_and_never_overturns_an_iou_gap() {
        let s = OutcomeScore::IouShape;
        // no overlap for either: the nearer shape wins
        assert!(s.cost(0.0, 0.05) < s.cost(0.0, 0.20));
        // an IoU gap of 0.001 outweighs any shape difference
        assert!(s.cost(0.301, 10.0) < s.cost(0.300, 0.0));
        assert!(OutcomeScore::Iou.cost(0.0, 0.05) == OutcomeScore::Iou.cost(0.0, 0.20));
        // the shape score ignores the masks
        assert!(OutcomeScore::Shape.cost(0.1, 0.04) < OutcomeScore::Shape.cost(0.9, 0.05));
        for score in OutcomeScore::ALL {
            assert_eq!(score.name().parse::<OutcomeScore>().unwrap(), score);
        }
        let err = "chamfer".parse::<OutcomeScore>().unwrap_err().to_string();
        assert!(
            err.contains("'chamfer'") && err.contains("iou+shape"),
            "{err}"
        );
    }
}
