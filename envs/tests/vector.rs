//! Vector environments: threads, seeding and autoreset modes.

use drape_envs::{AutoReset, Env, EnvConfig, PickPull, VectorEnv, make};

fn config() -> EnvConfig {
    EnvConfig {
        max_episode_steps: Some(2),
        ..EnvConfig::default()
    }
}

fn vector(mode: AutoReset) -> VectorEnv<drape_envs::SimEnv> {
    VectorEnv::new(2, mode, |_| make("drape/FlattenRope-v0", &config())).unwrap()
}

#[test]
fn sub_envs_are_seeded_like_single_envs() {
    let mut venv = vector(AutoReset::NextStep);
    let (obs, _) = venv.reset(Some(100)).unwrap();
    for (i, o) in obs.iter().enumerate() {
        let mut single = make("drape/FlattenRope-v0", &config()).unwrap();
        let (s, _) = single.reset(Some(100 + i as u64)).unwrap();
        assert_eq!(
            *o, s,
            "sub-env {i} equals a single env seeded with seed + {i}"
        );
    }
    assert_ne!(obs[0], obs[1]);
}

#[test]
fn next_step_autoreset_resets_on_the_step_after_the_end() {
    let mut venv = vector(AutoReset::NextStep);
    venv.reset(Some(0)).unwrap();
    let a = vec![PickPull([0.0; 6]); 2];
    assert!(!venv.step(&a).unwrap().truncated[0]);
    let end = venv.step(&a).unwrap();
    assert!(
        end.truncated.iter().all(|&t| t),
        "2-step episodes end at step 2"
    );
    let after = venv.step(&a).unwrap();
    assert!(after.rewards.iter().all(|&r| r == 0.0) && after.truncated.iter().all(|&t| !t));
    assert!(
        !venv.step(&a).unwrap().truncated[0],
        "a new episode is running"
    );
}

#[test]
fn same_step_autoreset_returns_the_final_observation_separately() {
    let mut venv = vector(AutoReset::SameStep);
    venv.reset(Some(0)).unwrap();
    let a = vec![PickPull([0.0; 6]); 2];
    venv.step(&a).unwrap();
    let end = venv.step(&a).unwrap();
    assert!(end.truncated[0] && end.final_obs[0].is_some());
    assert_ne!(
        end.final_obs[0].as_ref(),
        Some(&end.obs[0]),
        "obs is the new episode's first frame"
    );
    // as Gymnasium's SyncVectorEnv: the info is the reset's, the ended step's is kept apart
    let step_info = end.final_infos[0].as_ref().expect("the ended step's info");
    assert!(step_info.contains_key("grasped") && step_info.contains_key("physics_steps"));
    assert!(!end.infos[0].contains_key("grasped"), "{:?}", end.infos[0]);
    assert!(end.infos[0].contains_key("iou"));
    assert!(
        end.final_infos
            .iter()
            .zip(&end.final_obs)
            .all(|(i, o)| i.is_some() == o.is_some())
    );
}

#[test]
fn disabled_autoreset_leaves_reset_to_the_caller() {
    let mut venv = vector(AutoReset::Disabled);
    venv.reset(Some(0)).unwrap();
    let a = vec![PickPull([0.0; 6]); 2];
    venv.step(&a).unwrap();
    venv.step(&a).unwrap();
    assert!(
        venv.step(&a).is_err(),
        "stepping a finished sub-env is an error"
    );
    venv.reset_one(0, Some(3)).unwrap();
    venv.reset_one(1, Some(4)).unwrap();
    assert!(venv.step(&a).is_ok());
}

/// The first steps of `n` rope trajectories (env seed `100 + i`, picks on the mask from stream
/// `7 + i`), stepped on a pool of `threads` threads: every observation and reward in order.
fn trajectories(
    n: usize,
    threads: usize,
    steps: usize,
) -> Vec<(Vec<drape_envs::Observation>, Vec<f64>)> {
    use rand::SeedableRng;
    let mut venv = VectorEnv::with_threads(n, threads, AutoReset::NextStep, |_| {
        make("drape/FlattenRope-v0", &config())
    })
    .unwrap();
    assert_eq!(venv.threads(), threads.min(n));
    let (mut obs, _) = venv.reset(Some(100)).unwrap();
    let mut rngs: Vec<_> = (0..n)
        .map(|i| rand_chacha::ChaCha8Rng::seed_from_u64(7 + i as u64))
        .collect();
    let mut seen = vec![(obs.clone(), vec![0.0; n])];
    for _ in 0..steps {
        let actions: Vec<_> = obs
            .iter()
            .zip(&mut rngs)
            .map(|(o, rng)| drape_envs::PickPullSpace.sample_on_mask(o, rng))
            .collect();
        let step = venv.step(&actions).unwrap();
        obs = step.obs;
        seen.push((obs.clone(), step.rewards));
    }
    seen
}

#[test]
fn which_thread_steps_a_sub_env_does_not_change_what_it_returns() {
    // 3 steps of 2-step episodes: a reset on the pool in the middle
    let one_each = trajectories(5, 5, 3);
    assert_eq!(trajectories(5, 2, 3), one_each, "5 sub-envs on 2 threads");
    assert_eq!(trajectories(5, 1, 3), one_each, "5 sub-envs on 1 thread");
}

#[test]
fn a_pool_needs_a_thread() {
    let err = VectorEnv::with_threads(2, 0, AutoReset::NextStep, |_| {
        make("drape/FlattenRope-v0", &config())
    })
    .err()
    .expect("0 threads is refused");
    assert!(err.to_string().contains("at least 1"), "{err}");
}

/// A rope env whose second step panics when `faulty`.
struct PanicsOnSecondStep {
    env: drape_envs::SimEnv,
    faulty: bool,
}

impl Env for PanicsOnSecondStep {
    type Obs = <drape_envs::SimEnv as Env>::Obs;
    type Act = <drape_envs::SimEnv as Env>::Act;
    type ObsSpace = <drape_envs::SimEnv as Env>::ObsSpace;
    type ActSpace = <drape_envs::SimEnv as Env>::ActSpace;
    type Frame = <drape_envs::SimEnv as Env>::Frame;
    fn reset(&mut self, seed: Option<u64>) -> drape_envs::Result<(Self::Obs, drape_envs::Info)> {
        self.env.reset(seed)
    }
    fn step(&mut self, action: &Self::Act) -> drape_envs::Result<drape_envs::Step<Self::Obs>> {
        assert!(
            !self.faulty || self.env.elapsed_steps() < 1,
            "a bug in this env's second step"
        );
        self.env.step(action)
    }
    fn observation_space(&self) -> Self::ObsSpace {
        self.env.observation_space()
    }
    fn action_space(&self) -> Self::ActSpace {
        self.env.action_space()
    }
    fn render(&mut self, size: usize) -> drape_envs::Result<Self::Frame> {
        self.env.render(size)
    }
    fn elapsed_steps(&self) -> usize {
        self.env.elapsed_steps()
    }
}

#[test]
fn a_panicking_sub_env_is_reported_and_the_others_are_kept() {
    let cfg = EnvConfig {
        max_episode_steps: Some(5),
        ..EnvConfig::default()
    };
    let mut venv = VectorEnv::with_threads(3, 2, AutoReset::Disabled, |i| {
        Ok(PanicsOnSecondStep {
            env: make("drape/FlattenRope-v0", &cfg)?,
            faulty: i == 1,
        })
    })
    .unwrap();
    venv.reset(Some(0)).unwrap();
    let a = vec![PickPull([0.0; 6]); 3];
    venv.step(&a).unwrap();
    let err = venv.step(&a).expect_err("sub-env 1 panicked");
    assert!(
        matches!(err, drape_envs::EnvError::WorkerLost(1)),
        "the lost sub-env is named: {err}"
    );
    assert!(err.to_string().contains("make a new vector env"), "{err}");
    // the pool still runs; the lost sub-env keeps failing every call that needs it
    assert!(matches!(
        venv.step(&a).err(),
        Some(drape_envs::EnvError::WorkerLost(1))
    ));
    assert!(venv.reset_one(0, Some(3)).is_ok(), "the others are kept");
    assert!(venv.reset_one(1, Some(3)).is_err());
    assert!(
        venv.reset_one(7, None)
            .unwrap_err()
            .to_string()
            .contains("0 to 2"),
        "an index out of range names the range"
    );
}
