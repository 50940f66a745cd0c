//! `ActionChecker`: rejects malformed actions before they reach the simulator, and checks that
//! observations stay inside the observation space.

use crate::env::{Env, Info, StatefulEnv, Step};
use crate::error::{EnvError, Result};
use crate::primitive::PickPull;
use crate::space::Space;

/// Actions that can say whether they are well-formed.
pub trait CheckAction {
    /// `Ok` when the action may be applied; otherwise an error naming the bad component.
    fn check(&self) -> Result<()>;
}

impl CheckAction for PickPull {
    fn check(&self) -> Result<()> {
        self.validate()
    }
}

/// Rejects NaN, infinite and out-of-range actions with an error that names the component and
/// the allowed range; the environment's state is untouched by a rejected action.
#[derive(Debug)]
pub struct ActionChecker<E> {
    env: E,
}

impl<E: Env> ActionChecker<E> {
    /// Wraps `env`.
    pub fn new(env: E) -> Self {
        Self { env }
    }

    fn check_obs(&self, obs: &E::Obs) -> Result<()> {
        if self.env.observation_space().contains(obs) {
            Ok(())
        } else {
            Err(EnvError::Check(
                "the environment returned an observation outside its observation space".into(),
            ))
        }
    }
}

impl<E: Env> Env for ActionChecker<E>
where
    E::Act: CheckAction,
{
    super::wrapper_types!(E);

    fn reset(&mut self, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        let (obs, info) = self.env.reset(seed)?;
        self.check_obs(&obs)?;
        Ok((obs, info))
    }

    fn step(&mut self, action: &E::Act) -> Result<Step<E::Obs>> {
        action.check()?;
        let step = self.env.step(action)?;
        self.check_obs(&step.obs)?;
        Ok(step)
    }

    super::forward_env!();
}

super::forward_goal_env!(ActionChecker);

impl<E: StatefulEnv> StatefulEnv for ActionChecker<E>
where
    E::Act: CheckAction,
{
    type State = E::State;

    super::forward_state!();

    fn reset_from(&mut self, seed: Option<u64>, state: &E::State) -> Result<(E::Obs, Info)> {
        let (obs, info) = self.env.reset_from(seed, state)?;
        self.check_obs(&obs)?;
        Ok((obs, info))
    }
}
