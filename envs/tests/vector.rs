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
