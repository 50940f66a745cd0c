//! [`Judge`]: an independent estimate that decides whether a latent planner's chosen pull is
//! made or the object is left alone.
//!
//! A planner that takes the best of many noisy predicted costs and compares it with the hold's
//! suffers the winner's curse: the minimum of a thousand noisy estimates lies below the truth
//! almost always, so the best pull seems to beat holding even where every pull makes things
//! worse, and the planner pulls away from sub-goals it has reached. The double estimator
//! removes that bias: one estimator chooses the pull, a second one, whose errors are not the
//! ones the choice selected for, values that single pull against holding. Here the second
//! estimator is another shipped model (its own encoder, forward model and, with
//! `/cost=critic`, its own goal critic), trained apart from the planner's.

use drape_envs::Observation;

use super::error::{AgentError, Result};
use super::latent::LatentModel;
use crate::model::ZERO_ACTION;

/// A second model that values the planner's chosen pull against holding still.
pub struct Judge {
    model: Box<dyn LatentModel>,
    margin: f32,
}

/// What the judge estimated at one step: its costs of holding and of the chosen pull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// The judge's cost of leaving the object alone (its exact latent, no prediction).
    pub hold: f32,
    /// The judge's cost of the planner's chosen pull, predicted through its forward model.
    pub pull: f32,
    /// Whether the pull is made: its cost beats the hold's by more than the judge's margin.
    pub pulls: bool,
}

impl Judge {
    /// A judge that values pulls by `model`'s planning cost ([`LatentModel::cost`]: the latent
    /// distance, or 1 − its critic's IoU) and lets one through only when its cost beats the
    /// hold's by more than `margin` (in the model's cost units).
    pub fn new(model: Box<dyn LatentModel>, margin: f32) -> Result<Self> {
        if !(margin.is_finite() && margin >= 0.0) {
            return Err(AgentError::Config(format!(
                "the judge's margin {margin} is not a finite number ≥ 0"
            )));
        }
        Ok(Self { model, margin })
    }

    /// Its model.
    pub fn model(&self) -> &dyn LatentModel {
        self.model.as_ref()
    }

    /// Its margin.
    pub fn margin(&self) -> f32 {
        self.margin
    }

    /// The episode's sub-goals in the judge's latent space.
    pub fn encode_goals(&self, subgoals: &[Observation]) -> Result<Vec<Vec<f32>>> {
        let refs: Vec<&Observation> = subgoals.iter().collect();
        let flat = self.model.encode(&refs)?;
        Ok(flat
            .chunks(self.model.latent_size())
            .map(<[f32]>::to_vec)
            .collect())
    }

    /// Values `pull` from `obs` against holding, towards `goal` (a latent of
    /// [`encode_goals`](Self::encode_goals)).
    pub fn weigh(&self, obs: &Observation, pull: [f32; 6], goal: &[f32]) -> Result<Verdict> {
        let z = self.model.encode(&[obs])?;
        let next = self.model.predict(&z, &[pull]);
        let from = [z.as_slice(), z.as_slice()].concat();
        let to = [z.as_slice(), next.as_slice()].concat();
        let costs = self.model.cost(&from, &to, &[ZERO_ACTION, pull], goal);
        let (hold, pull) = (costs[0], costs[1]);
        Ok(Verdict {
            hold,
            pull,
            pulls: pull + self.margin < hold,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use drape_envs::Observation;

    /// A latent of one number, the first pixel's depth; a pull adds its `u` coordinate.
    struct Depth;

    impl LatentModel for Depth {
        fn latent_size(&self) -> usize {
            1
        }
        fn label(&self) -> String {
            "depth".into()
        }
        fn encode(&self, obs: &[&Observation]) -> Result<Vec<f32>> {
            Ok(obs.iter().map(|o| o.depth[[0, 0]]).collect())
        }
        fn predict(&self, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
            z.iter().zip(actions).map(|(z, a)| z + a[0]).collect()
        }
    }

    #[test]
    fn a_pull_is_made_only_when_the_judge_sees_it_beat_holding_by_its_margin() {
        let mut obs = Observation::blank(4, 4);
        obs.depth[[0, 0]] = 1.0;
        let goal = [0.0f32];
        // the pull brings the latent from 1.0 to 0.5: cost 0.25 against the hold's 1.0
        let pull = [-0.5, 0.0, 0.0, 0.0, 0.0, 0.0];
        let v = Judge::new(Box::new(Depth), 0.0)
            .unwrap()
            .weigh(&obs, pull, &goal)
            .unwrap();
        assert_eq!((v.hold, v.pull, v.pulls), (1.0, 0.25, true));
        // a margin above the gain of 0.75 holds
        let strict = Judge::new(Box::new(Depth), 0.8).unwrap();
        assert!(!strict.weigh(&obs, pull, &goal).unwrap().pulls);
        // a pull away from the goal is never made
        let away = [0.5, 0.0, 0.0, 0.0, 0.0, 0.0];
        let judge = Judge::new(Box::new(Depth), 0.0).unwrap();
        assert!(!judge.weigh(&obs, away, &goal).unwrap().pulls);
        assert!(Judge::new(Box::new(Depth), -1.0).is_err());
        assert!(Judge::new(Box::new(Depth), f32::NAN).is_err());
    }
}
