//! `TimeLimit`: truncates episodes after a number of steps; the only source of truncation.

use crate::env::{Env, Info, StatefulEnv, Step};
use crate::error::{EnvError, Result};

/// Sets `truncated` once `max_steps` actions have been taken; a further `step` is an error.
#[derive(Debug)]
pub struct TimeLimit<E> {
    env: E,
    max_steps: usize,
    over: bool,
}

impl<E: Env> TimeLimit<E> {
    /// Wraps `env` with a limit of `max_steps` actions per episode.
    pub fn new(env: E, max_steps: usize) -> Self {
        Self {
            env,
            max_steps,
            over: false,
        }
    }

    /// The limit.
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }
}

impl<E: Env> Env for TimeLimit<E> {
    super::wrapper_types!(E);

    fn reset(&mut self, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        self.over = false;
        self.env.reset(seed)
    }

    fn step(&mut self, action: &E::Act) -> Result<Step<E::Obs>> {
        if self.over {
            return Err(EnvError::NeedsReset(
                "step() after the episode was truncated by its time limit",
            ));
        }
        let mut step = self.env.step(action)?;
        if self.env.elapsed_steps() >= self.max_steps {
            step.truncated = true;
            self.over = true;
        }
        if step.terminated {
            self.over = true;
        }
        Ok(step)
    }

    super::forward_env!();
}

super::forward_goal_env!(TimeLimit);

impl<E: StatefulEnv> StatefulEnv for TimeLimit<E> {
    type State = E::State;

    fn get_state(&self) -> Result<E::State> {
        self.env.get_state()
    }

    fn set_state(&mut self, state: &E::State) -> Result<()> {
        self.env.set_state(state)?;
        self.over = self.env.elapsed_steps() >= self.max_steps;
        Ok(())
    }

    fn reset_from(&mut self, seed: Option<u64>, state: &E::State) -> Result<(E::Obs, Info)> {
        let start = self.env.reset_from(seed, state)?;
        self.over = self.env.elapsed_steps() >= self.max_steps;
        Ok(start)
    }
}
