//! `Timed`: adds up the wall time of an env's own resets and steps on a shared clock, on
//! whichever thread runs them (what a profile of a vector env needs: time spent in the
//! sub-environments' physics, apart from time spent waiting for them).

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use crate::env::{Env, Info, StatefulEnv, Step};
use crate::error::Result;

/// A total of call times that several [`Timed`] envs (on any threads) add to.
#[derive(Debug, Clone, Default)]
pub struct CallClock(Arc<AtomicU64>);

impl CallClock {
    /// A clock at zero.
    pub fn new() -> Self {
        Self::default()
    }

    /// The total so far, in seconds.
    pub fn seconds(&self) -> f64 {
        self.0.load(Ordering::Relaxed) as f64 * 1e-9
    }

    /// Sets the total back to zero.
    pub fn clear(&self) {
        self.0.store(0, Ordering::Relaxed);
    }

    fn add(&self, since: Instant) {
        let nanos = u64::try_from(since.elapsed().as_nanos()).unwrap_or(u64::MAX);
        self.0.fetch_add(nanos, Ordering::Relaxed);
    }
}

/// Passes every call to its inner env unchanged, adding the time of each `reset`, `step` and
/// `reset_from` to a [`CallClock`].
#[derive(Debug)]
pub struct Timed<E> {
    env: E,
    clock: CallClock,
}

impl<E: Env> Timed<E> {
    /// Wraps `env`, adding its calls' time to `clock`.
    pub fn new(env: E, clock: &CallClock) -> Self {
        Self {
            env,
            clock: clock.clone(),
        }
    }
}

impl<E: Env> Env for Timed<E> {
    super::wrapper_types!(E);

    fn reset(&mut self, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        let t = Instant::now();
        let out = self.env.reset(seed);
        self.clock.add(t);
        out
    }

    fn step(&mut self, action: &E::Act) -> Result<Step<E::Obs>> {
        let t = Instant::now();
        let out = self.env.step(action);
        self.clock.add(t);
        out
    }

    super::forward_env!();
}

super::forward_goal_env!(Timed);

impl<E: StatefulEnv> StatefulEnv for Timed<E> {
    type State = E::State;

    super::forward_state!();

    fn reset_from(&mut self, seed: Option<u64>, state: &E::State) -> Result<(E::Obs, Info)> {
        let t = Instant::now();
        let out = self.env.reset_from(seed, state);
        self.clock.add(t);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{EnvConfig, PickPull, make};

    #[test]
    fn the_clock_adds_up_the_calls_and_the_env_is_unchanged() {
        let clock = CallClock::new();
        let mut timed = Timed::new(
            make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap(),
            &clock,
        );
        let mut plain = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
        assert_eq!(
            timed.reset(Some(3)).unwrap().0,
            plain.reset(Some(3)).unwrap().0
        );
        let after_reset = clock.seconds();
        assert!(after_reset > 0.0);
        let a = PickPull([0.1, 0.0, 0.2, 0.1, 0.0, 0.0]);
        assert_eq!(timed.step(&a).unwrap().obs, plain.step(&a).unwrap().obs);
        assert!(clock.seconds() > after_reset, "a step adds its time");
        clock.clear();
        assert_eq!(clock.seconds(), 0.0);
    }
}
