//! Wrappers: generic structs that change one aspect of an environment.

mod action_checker;
mod recorder;
mod time_limit;

pub use action_checker::{ActionChecker, CheckAction};
pub use recorder::{EpisodeRecord, Recorder, StepRecord};
pub use time_limit::TimeLimit;

use crate::env::Env;
use crate::error::Result;
use crate::manipulation::EnvState;
use crate::registry::EnvSpec;

/// The associated types of a wrapper around `E`: the same as `E`'s.
macro_rules! wrapper_types {
    ($e:ident) => {
        type Obs = $e::Obs;
        type Act = $e::Act;
        type ObsSpace = $e::ObsSpace;
        type ActSpace = $e::ActSpace;
    };
}
pub(crate) use wrapper_types;

/// Forwards every `Env` method except those a wrapper overrides.
macro_rules! forward_env {
    () => {
        fn observation_space(&self) -> Self::ObsSpace {
            self.env.observation_space()
        }
        fn action_space(&self) -> Self::ActSpace {
            self.env.action_space()
        }
        fn render(&mut self, size: usize) -> $crate::error::Result<Self::Obs> {
            self.env.render(size)
        }
        fn goal(&self) -> Option<&Self::Obs> {
            self.env.goal()
        }
        fn subgoals(&self) -> &[Self::Obs] {
            self.env.subgoals()
        }
        fn stage_budget(&self) -> Option<usize> {
            self.env.stage_budget()
        }
        fn spec(&self) -> Option<&$crate::registry::EnvSpec> {
            self.env.spec()
        }
        fn get_state(&self) -> $crate::error::Result<$crate::manipulation::EnvState> {
            self.env.get_state()
        }
        fn elapsed_steps(&self) -> usize {
            self.env.elapsed_steps()
        }
    };
}
pub(crate) use forward_env;

impl<E: Env + ?Sized> Env for Box<E> {
    type Obs = E::Obs;
    type Act = E::Act;
    type ObsSpace = E::ObsSpace;
    type ActSpace = E::ActSpace;

    fn reset(
        &mut self,
        seed: Option<u64>,
        options: Option<&crate::env::ResetOptions>,
    ) -> Result<(Self::Obs, crate::env::Info)> {
        (**self).reset(seed, options)
    }
    fn step(&mut self, action: &Self::Act) -> Result<crate::env::Step<Self::Obs>> {
        (**self).step(action)
    }
    fn observation_space(&self) -> Self::ObsSpace {
        (**self).observation_space()
    }
    fn action_space(&self) -> Self::ActSpace {
        (**self).action_space()
    }
    fn render(&mut self, size: usize) -> Result<Self::Obs> {
        (**self).render(size)
    }
    fn goal(&self) -> Option<&Self::Obs> {
        (**self).goal()
    }
    fn subgoals(&self) -> &[Self::Obs] {
        (**self).subgoals()
    }
    fn stage_budget(&self) -> Option<usize> {
        (**self).stage_budget()
    }
    fn spec(&self) -> Option<&EnvSpec> {
        (**self).spec()
    }
    fn get_state(&self) -> Result<EnvState> {
        (**self).get_state()
    }
    fn set_state(&mut self, state: &EnvState) -> Result<()> {
        (**self).set_state(state)
    }
    fn elapsed_steps(&self) -> usize {
        (**self).elapsed_steps()
    }
}
