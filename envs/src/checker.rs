//! `check_env` and `check_stateful_env`: the conformance tests every registered environment
//! passes, as library functions so that new environments (and the real robot's) can run them
//! too. Each checks one trait's contract: [`check_env`] the [`Env`] one, which any pick-pull
//! env can run; [`check_stateful_env`] adds the [`StatefulEnv`] one.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::env::{Env, StatefulEnv};
use crate::error::{EnvError, Result};
use crate::obs::Observation;
use crate::primitive::PickPull;
use crate::space::{PickPullSpace, Space};

/// What `check_env` should check.
#[derive(Debug, Clone)]
pub struct CheckOptions {
    /// Seed of the first episode.
    pub seed: u64,
    /// Actions per determinism run.
    pub steps: usize,
    /// Whether different seeds must give different initial states (false for fixed-start tasks).
    pub random_start: bool,
    /// The expected episode length, to check that `TimeLimit` truncates there and only there.
    pub horizon: Option<usize>,
}

impl Default for CheckOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            steps: 3,
            random_start: true,
            horizon: None,
        }
    }
}

fn fail(msg: String) -> EnvError {
    EnvError::Check(msg)
}

/// Runs `steps` random actions with picks on the object mask (so that steps change the scene).
fn rollout<E: Env<Obs = Observation, Act = PickPull>>(
    env: &mut E,
    seed: u64,
    steps: usize,
) -> Result<Vec<(Observation, f64, bool)>> {
    let (obs, _) = env.reset(Some(seed))?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = vec![(obs.clone(), 0.0, false)];
    let mut last = obs;
    for _ in 0..steps {
        let a = PickPullSpace.sample_on_mask(&last, &mut rng);
        let s = env.step(&a)?;
        out.push((s.obs.clone(), s.reward, s.terminated));
        let done = s.done();
        last = s.obs;
        if done {
            break;
        }
    }
    Ok(out)
}

/// Actions every env must reject: a NaN and an out-of-range component.
const BAD_ACTIONS: [[f32; 6]; 2] = [
    [f32::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 2.0, 0.0],
];

/// Checks the [`Env`] contract on a pick-pull env: determinism under a seed, observations inside
/// their space, non-constant observations, randomised (or fixed) initial states, rejection of
/// bad actions, and `TimeLimit` truncation. Envs that save states also run
/// [`check_stateful_env`].
pub fn check_env<E: Env<Obs = Observation, Act = PickPull>>(
    env: &mut E,
    opts: &CheckOptions,
) -> Result<()> {
    let space = env.observation_space();
    // determinism under a seed
    let a = rollout(env, opts.seed, opts.steps)?;
    let b = rollout(env, opts.seed, opts.steps)?;
    if a != b {
        return Err(fail(format!(
            "two runs with seed {} and the same actions differ",
            opts.seed
        )));
    }
    for (t, (obs, reward, _)) in a.iter().enumerate() {
        if !space.contains(obs) {
            return Err(fail(format!(
                "observation {t} is outside the observation space"
            )));
        }
        if !reward.is_finite() {
            return Err(fail(format!("reward {t} is {reward}")));
        }
    }
    let first = &a[0].0;
    if first.rgb.iter().all(|&x| x == first.rgb[[0, 0, 0]])
        || first.depth.iter().all(|&x| x == first.depth[[0, 0]])
    {
        return Err(fail("the reset observation is constant".into()));
    }
    if first.mask_area() == 0 {
        return Err(fail("the object is not visible after reset".into()));
    }
    if a.len() > 1 && a.windows(2).all(|w| w[0].0 == w[1].0) {
        return Err(fail(format!(
            "{} actions on the object left every observation unchanged",
            a.len() - 1
        )));
    }
    // randomised (or fixed) initial states
    let (other, _) = env.reset(Some(opts.seed + 1))?;
    if opts.random_start && other == *first {
        return Err(fail(format!(
            "seeds {} and {} gave the same initial observation",
            opts.seed,
            opts.seed + 1
        )));
    }
    if !opts.random_start && other.mask != first.mask {
        return Err(fail(
            "a fixed-start task gave different initial states for different seeds".into(),
        ));
    }
    // bad actions are rejected
    for bad in BAD_ACTIONS {
        if env.step(&PickPull(bad)).is_ok() {
            return Err(fail(format!("the action {bad:?} was accepted")));
        }
    }
    // TimeLimit truncates exactly at the horizon
    if let Some(h) = opts.horizon {
        let (obs, _) = env.reset(Some(opts.seed))?;
        // an action that picks off the object changes nothing, so only the time limit can end
        // the episode
        let (row, col) = obs
            .mask
            .indexed_iter()
            .find(|(_, m)| **m == 0)
            .map(|(ix, _)| ix)
            .ok_or_else(|| fail("the object covers the whole image".into()))?;
        let (u, v) = PickPull::normalised_pixel(col, row, obs.width(), obs.height());
        let idle = PickPull::new(u, v, 0.0, 0.0, 0.0, 0.0);
        for t in 1..=h {
            let s = env.step(&idle)?;
            if s.terminated {
                return Err(fail(format!(
                    "a pick off the object terminated the episode at step {t}"
                )));
            }
            if s.truncated != (t == h) {
                return Err(fail(format!(
                    "step {t} of a {h}-step episode has truncated = {}",
                    s.truncated
                )));
            }
        }
        if env.step(&idle).is_ok() {
            return Err(fail(
                "step() after truncation was accepted; it must ask for reset()".into(),
            ));
        }
    }
    Ok(())
}

/// Runs [`check_env`], then checks the [`StatefulEnv`] contract: a rejected action leaves the
/// state unchanged, a restored state gives bit-identical continuations, and an episode started
/// with [`StatefulEnv::reset_from`] from a saved start is the saved episode.
pub fn check_stateful_env<E>(env: &mut E, opts: &CheckOptions) -> Result<()>
where
    E: StatefulEnv + Env<Obs = Observation, Act = PickPull>,
    E::State: PartialEq,
{
    check_env(env, opts)?;
    let (start, _) = env.reset(Some(opts.seed + 1))?;
    let saved_start = env.get_state()?;
    // rejected actions change nothing
    for bad in BAD_ACTIONS {
        if env.step(&PickPull(bad)).is_ok() {
            return Err(fail(format!("the action {bad:?} was accepted")));
        }
    }
    if env.get_state()? != saved_start {
        return Err(fail("a rejected action changed the state".into()));
    }
    // save / restore gives bit-identical continuations
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed + 7);
    let actions: Vec<PickPull> = (0..2)
        .map(|_| PickPullSpace.sample_on_mask(&start, &mut rng))
        .collect();
    let run = |env: &mut E| -> Result<Vec<Observation>> {
        actions.iter().map(|a| env.step(a).map(|s| s.obs)).collect()
    };
    let first_run = run(env)?;
    env.set_state(&saved_start)?;
    if run(env)? != first_run {
        return Err(fail(
            "replaying the same actions from a restored state gave different observations".into(),
        ));
    }
    // an episode started from the saved start is the saved episode
    let (again, _) = env.reset_from(None, &saved_start)?;
    if again != start || env.elapsed_steps() != 0 {
        return Err(fail(
            "reset_from(the state saved right after a reset) did not give that reset's observation at step 0".into(),
        ));
    }
    if run(env)? != first_run {
        return Err(fail(
            "the same actions after reset_from gave different observations".into(),
        ));
    }
    Ok(())
}
