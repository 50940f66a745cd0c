//! Wrappers: generic structs that change one aspect of an environment. Each forwards the
//! capabilities its inner env has ([`GoalEnv`], [`StatefulEnv`]) and nothing more.

mod action_checker;
mod recorder;
mod time_limit;
mod timed;

pub use action_checker::{ActionChecker, CheckAction};
pub use recorder::{EpisodeRecord, Recorder, StepRecord};
pub use time_limit::TimeLimit;
pub use timed::{CallClock, Timed};

use crate::env::{Env, GoalEnv, Info, StatefulEnv, Step};
use crate::env_spec::EnvSpec;
use crate::error::Result;

/// The associated types of a wrapper around `E`: the same as `E`'s.
macro_rules! wrapper_types {
    ($e:ident) => {
        type Obs = $e::Obs;
        type Act = $e::Act;
        type ObsSpace = $e::ObsSpace;
        type ActSpace = $e::ActSpace;
        type Frame = $e::Frame;
    };
}
pub(crate) use wrapper_types;

/// Forwards the `Env` methods a wrapper does not change.
macro_rules! forward_env {
    () => {
        fn observation_space(&self) -> Self::ObsSpace {
            self.env.observation_space()
        }
        fn action_space(&self) -> Self::ActSpace {
            self.env.action_space()
        }
        fn render(&mut self, size: usize) -> $crate::error::Result<Self::Frame> {
            self.env.render(size)
        }
        fn spec(&self) -> Option<&$crate::env_spec::EnvSpec> {
            self.env.spec()
        }
        fn elapsed_steps(&self) -> usize {
            self.env.elapsed_steps()
        }
    };
}
pub(crate) use forward_env;

/// Forwards `get_state` and `set_state` of a wrapper's `StatefulEnv` impl to the inner env `E`
/// (for wrappers whose own fields a restore does not touch).
macro_rules! forward_state {
    () => {
        fn get_state(&self) -> $crate::error::Result<E::State> {
            self.env.get_state()
        }
        fn set_state(&mut self, state: &E::State) -> $crate::error::Result<()> {
            self.env.set_state(state)
        }
    };
}
pub(crate) use forward_state;

/// `impl GoalEnv for Wrapper<E> where E: GoalEnv`, forwarding to the inner env.
macro_rules! forward_goal_env {
    ($w:ident) => {
        impl<E: $crate::env::GoalEnv> $crate::env::GoalEnv for $w<E>
        where
            $w<E>: $crate::env::Env<Obs = E::Obs>,
        {
            fn goal(&self) -> Option<&E::Obs> {
                self.env.goal()
            }
            fn subgoals(&self) -> &[E::Obs] {
                self.env.subgoals()
            }
            fn stage_budget(&self) -> Option<usize> {
                self.env.stage_budget()
            }
        }
    };
}
pub(crate) use forward_goal_env;

impl<E: Env + ?Sized> Env for Box<E> {
    type Obs = E::Obs;
    type Act = E::Act;
    type ObsSpace = E::ObsSpace;
    type ActSpace = E::ActSpace;
    type Frame = E::Frame;

    fn reset(&mut self, seed: Option<u64>) -> Result<(Self::Obs, Info)> {
        (**self).reset(seed)
    }
    fn step(&mut self, action: &Self::Act) -> Result<Step<Self::Obs>> {
        (**self).step(action)
    }
    fn observation_space(&self) -> Self::ObsSpace {
        (**self).observation_space()
    }
    fn action_space(&self) -> Self::ActSpace {
        (**self).action_space()
    }
    fn render(&mut self, size: usize) -> Result<Self::Frame> {
        (**self).render(size)
    }
    fn spec(&self) -> Option<&EnvSpec> {
        (**self).spec()
    }
    fn elapsed_steps(&self) -> usize {
        (**self).elapsed_steps()
    }
}

impl<E: GoalEnv + ?Sized> GoalEnv for Box<E> {
    fn goal(&self) -> Option<&Self::Obs> {
        (**self).goal()
    }
    fn subgoals(&self) -> &[Self::Obs] {
        (**self).subgoals()
    }
    fn stage_budget(&self) -> Option<usize> {
        (**self).stage_budget()
    }
}

impl<E: StatefulEnv + ?Sized> StatefulEnv for Box<E> {
    type State = E::State;

    fn get_state(&self) -> Result<Self::State> {
        (**self).get_state()
    }
    fn set_state(&mut self, state: &Self::State) -> Result<()> {
        (**self).set_state(state)
    }
    fn reset_from(&mut self, seed: Option<u64>, state: &Self::State) -> Result<(Self::Obs, Info)> {
        (**self).reset_from(seed, state)
    }
}
