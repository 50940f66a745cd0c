//! The two kinds of pick-and-pull environment the rest of drape works with, as object-safe
//! bundles of the env traits: [`PickPullEnv`] (RGB-D observations, pick-pull actions, goals:
//! the simulator and the real cell alike) and [`SimPickPullEnv`] (a [`PickPullEnv`] that also
//! saves and restores [`EnvState`]s: the simulator). [`SimEnv`] is what `make` returns.

use crate::env::{Env, GoalEnv, StatefulEnv};
use crate::manipulation::EnvState;
use crate::obs::Observation;
use crate::primitive::PickPull;
use crate::space::{ObservationSpace, PickPullSpace};

/// A goal-conditioned pick-and-pull environment with RGB-D observations: every env an agent
/// can run on, simulated or real. Implemented for every type with these traits.
pub trait PickPullEnv:
    Env<
        Obs = Observation,
        Act = PickPull,
        ObsSpace = ObservationSpace,
        ActSpace = PickPullSpace,
        Frame = Observation,
    > + GoalEnv
{
}

impl<E> PickPullEnv for E where
    E: Env<
            Obs = Observation,
            Act = PickPull,
            ObsSpace = ObservationSpace,
            ActSpace = PickPullSpace,
            Frame = Observation,
        > + GoalEnv
        + ?Sized
{
}

/// A [`PickPullEnv`] whose state can be saved and restored exactly: the simulator (planners
/// that simulate candidates, the oracle, data collection and the diagnostics need it).
/// Implemented for every type with these traits.
pub trait SimPickPullEnv: PickPullEnv + StatefulEnv<State = EnvState> {}

impl<E> SimPickPullEnv for E where E: PickPullEnv + StatefulEnv<State = EnvState> + ?Sized {}

/// What [`make`](crate::make) returns: a simulated environment behind the standard wrappers.
pub type SimEnv = Box<dyn SimPickPullEnv>;
