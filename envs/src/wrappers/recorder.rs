//! `Recorder`: keeps every observation, action, reward and info of the current episode (and
//! optionally a larger picture per step), for GIFs, datasets and debugging.

use serde::Serialize;

use crate::env::{Env, Info, StatefulEnv, Step};
use crate::error::Result;

/// One recorded transition.
#[derive(Debug, Clone, Serialize)]
pub struct StepRecord<A> {
    /// The action taken.
    pub action: A,
    /// Reward received.
    pub reward: f64,
    /// Whether the episode terminated.
    pub terminated: bool,
    /// Whether it was truncated.
    pub truncated: bool,
    /// The step's info.
    pub info: Info,
}

/// A recorded episode: `frames[0]` is the reset observation, `frames[t+1]` follows `steps[t]`.
#[derive(Debug, Clone)]
pub struct EpisodeRecord<O, A, F = O> {
    /// Seed given to the reset, if any.
    pub seed: Option<u64>,
    /// Observations.
    pub frames: Vec<O>,
    /// Larger renders, one per frame, when a picture size was set.
    pub pictures: Vec<F>,
    /// Reset info.
    pub reset_info: Info,
    /// Transitions.
    pub steps: Vec<StepRecord<A>>,
}

/// Records the current episode; [`Recorder::episode`] returns it.
#[derive(Debug)]
pub struct Recorder<E: Env> {
    env: E,
    picture_size: Option<usize>,
    episode: EpisodeRecord<E::Obs, E::Act, E::Frame>,
}

impl<E: Env> Recorder<E> {
    /// Wraps `env`; with `picture_size` set, also renders a `size`×`size` picture per frame.
    pub fn new(env: E, picture_size: Option<usize>) -> Self {
        let episode = EpisodeRecord {
            seed: None,
            frames: vec![],
            pictures: vec![],
            reset_info: Info::new(),
            steps: vec![],
        };
        Self {
            env,
            picture_size,
            episode,
        }
    }

    /// The episode recorded so far.
    pub fn episode(&self) -> &EpisodeRecord<E::Obs, E::Act, E::Frame> {
        &self.episode
    }

    /// The wrapped environment.
    pub fn inner(&self) -> &E {
        &self.env
    }

    /// Starts a new record with the reset observation.
    fn start(&mut self, seed: Option<u64>, obs: &E::Obs, info: &Info) -> Result<()> {
        self.episode = EpisodeRecord {
            seed,
            frames: vec![obs.clone()],
            pictures: vec![],
            reset_info: info.clone(),
            steps: vec![],
        };
        self.picture()
    }

    fn picture(&mut self) -> Result<()> {
        if let Some(size) = self.picture_size {
            let p = self.env.render(size)?;
            self.episode.pictures.push(p);
        }
        Ok(())
    }
}

impl<E: Env> Env for Recorder<E> {
    super::wrapper_types!(E);

    fn reset(&mut self, seed: Option<u64>) -> Result<(E::Obs, Info)> {
        let (obs, info) = self.env.reset(seed)?;
        self.start(seed, &obs, &info)?;
        Ok((obs, info))
    }

    fn step(&mut self, action: &E::Act) -> Result<Step<E::Obs>> {
        let step = self.env.step(action)?;
        self.episode.frames.push(step.obs.clone());
        self.episode.steps.push(StepRecord {
            action: action.clone(),
            reward: step.reward,
            terminated: step.terminated,
            truncated: step.truncated,
            info: step.info.clone(),
        });
        self.picture()?;
        Ok(step)
    }

    super::forward_env!();
}

super::forward_goal_env!(Recorder);

impl<E: StatefulEnv> StatefulEnv for Recorder<E> {
    type State = E::State;

    // a restore goes on with the record: a restore in mid-episode is not a new episode
    super::forward_state!();

    fn reset_from(&mut self, seed: Option<u64>, state: &E::State) -> Result<(E::Obs, Info)> {
        let (obs, info) = self.env.reset_from(seed, state)?;
        self.start(seed, &obs, &info)?;
        Ok((obs, info))
    }
}
