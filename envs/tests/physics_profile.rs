//! The physics profile (`drape perf env --profile`): every step of a pull lands in its phase,
//! a reset's steps (the random start's pulls included) count as the reset, and profiling does
//! not change what the env does.

use drape_envs::physics_profile::{Phase, enable_mujoco_timers};
use drape_envs::scenes::SceneKind;
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv, PickPullSpace};
use rand::SeedableRng;

fn cloth() -> ManipulationEnv {
    let task = TaskSpec::short(SceneKind::Cloth, Start::Random, Goal::Flat);
    ManipulationEnv::new(task, EnvConfig::default()).unwrap()
}

#[test]
fn pull_steps_land_in_their_phases_and_resets_in_the_reset() {
    enable_mujoco_timers();
    let mut env = cloth();
    env.physics_mut().start_profile();
    let (obs, _) = env.reset(Some(3)).unwrap();
    let profile = env.physics().profile().unwrap().clone();
    let reset = profile.get(Phase::Reset);
    assert!(reset.steps > 0, "the random start's pulls are the reset's");
    for phase in [Phase::Lift, Phase::Carry, Phase::Descend, Phase::Settle] {
        assert_eq!(profile.get(phase).steps, 0, "{phase:?} before any action");
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let action = PickPullSpace.sample_on_mask(&obs, &mut rng);
    let step = env.step(&action).unwrap();
    assert_eq!(step.info["grasped"], true);
    let after = env.physics().profile().unwrap();
    let pulled: u64 = [Phase::Lift, Phase::Carry, Phase::Descend, Phase::Settle]
        .iter()
        .map(|p| {
            assert!(after.get(*p).steps > 0, "{p:?} has steps");
            after.get(*p).steps
        })
        .sum();
    assert_eq!(pulled, step.info["physics_steps"].as_u64().unwrap());
    assert_eq!(
        after.get(Phase::Reset).steps,
        reset.steps,
        "the pull added no reset steps"
    );
    let settle = after.get(Phase::Settle);
    assert!(settle.contacts > 0 && settle.constraint_rows > 0 && settle.solver_iterations > 0);
    assert!(
        settle.mj_step_seconds > 0.0
            && settle.solve_seconds > 0.0
            && settle.solve_seconds + settle.collision_seconds <= settle.mj_step_seconds,
        "MuJoCo's timers run and nest: {settle:?}"
    );
}

#[test]
fn profiling_changes_nothing_the_env_does() {
    enable_mujoco_timers();
    let run = |profiled: bool| {
        let mut env = cloth();
        if profiled {
            env.physics_mut().start_profile();
        }
        let (mut obs, _) = env.reset(Some(5)).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut frames = vec![obs.clone()];
        for _ in 0..2 {
            obs = env
                .step(&PickPullSpace.sample_on_mask(&obs, &mut rng))
                .unwrap()
                .obs;
            frames.push(obs.clone());
        }
        frames
    };
    assert_eq!(run(true), run(false));
}
