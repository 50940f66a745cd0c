//! A blow-up of the simulation is reported, never passed off as physics.
//!
//! MuJoCo answers a bad acceleration by resetting the simulation to its initial state on its
//! own and carrying on; the positions and velocities it leaves are finite and small. These
//! tests force such blow-ups (absurd forces on a vertex) and expect `diverged` every time.

use drape_envs::physics::Physics;
use drape_envs::scenes::SceneKind;
use drape_envs::{Env, EnvConfig, EnvError, ManipulationEnv, PickPullSpace};
use rand::SeedableRng;

/// Pushes vertex `i` with `newtons` upwards and steps until MuJoCo gives up.
fn blow_up(physics: &mut Physics, i: usize, newtons: f64) {
    physics.set_vertex_force(i, [0.0, newtons, newtons]);
    physics.step(20);
    physics.clear_forces();
}

#[test]
fn every_forced_blow_up_is_reported() {
    for kind in [SceneKind::Cloth, SceneKind::Rope] {
        let mut physics = Physics::new(kind.spec()).unwrap();
        let n = kind.spec().n_vertices();
        let mut attempts = 0;
        for (k, newtons) in [1e12, 1e15, 1e20, 1e30, f64::INFINITY]
            .into_iter()
            .enumerate()
        {
            for i in [0, n / 2, n - 1] {
                physics.reset_flat();
                assert!(
                    !physics.diverged(),
                    "{kind:?}: diverged right after a reset"
                );
                let before = physics.total_steps();
                blow_up(&mut physics, i, newtons);
                attempts += 1;
                let what = physics.divergence().unwrap_or_else(|| {
                    panic!("{kind:?}: {newtons} N on vertex {i} (attempt {k}) was not reported")
                });
                assert!(what.contains("Nan, Inf or huge value"), "{what}");
                // MuJoCo reset the state itself: by positions alone this looks like physics
                physics.sync();
                assert!(
                    physics
                        .vertices()
                        .iter()
                        .flatten()
                        .all(|x| x.is_finite() && x.abs() < 1e3),
                    "{kind:?}: MuJoCo's auto-reset should leave finite positions"
                );
                // no step is taken once the state is gone
                physics.step(100);
                assert!(physics.total_steps() - before <= 20);
            }
        }
        assert_eq!(attempts, 15);
    }
}

#[test]
fn a_normal_pull_and_a_restore_are_not_divergence() {
    let mut physics = Physics::new(SceneKind::Cloth.spec()).unwrap();
    physics.reset_flat();
    let state = physics.get_state();
    physics.step(200);
    assert_eq!(physics.divergence(), None);
    blow_up(&mut physics, 3, 1e20);
    assert!(physics.diverged());
    physics.set_state(&state).unwrap();
    assert!(!physics.diverged(), "a restore starts a new watch");
    physics.step(50);
    assert!(!physics.diverged());
}

#[test]
fn the_env_terminates_a_diverged_step_and_says_why() {
    let task = drape_envs::registry::spec("drape/SmoothCloth-v0")
        .unwrap()
        .task;
    let mut env = ManipulationEnv::new(task, EnvConfig::default()).unwrap();
    let (obs, _) = env.reset(Some(3)).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    env.physics_mut().set_vertex_force(40, [0.0, 0.0, 1e25]);
    let action = PickPullSpace.sample_on_mask(&obs, &mut rng);
    let step = env.step(&action).unwrap();
    assert_eq!(step.info["diverged"], true, "{:?}", step.info);
    assert!(step.terminated);
    let why = step.info["divergence"].as_str().unwrap();
    assert!(
        why.contains("QACC") || why.contains("QVEL") || why.contains("QPOS"),
        "{why}"
    );
    assert!(matches!(env.step(&action), Err(EnvError::NeedsReset(_))));
    // a fresh episode is physics again
    env.physics_mut().clear_forces();
    let (obs, _) = env.reset(Some(3)).unwrap();
    let step = env
        .step(&PickPullSpace.sample_on_mask(&obs, &mut rng))
        .unwrap();
    assert_eq!(step.info["diverged"], false);
    assert!(step.info.get("divergence").is_none());
}

#[test]
fn mujoco_warnings_go_to_the_log_not_a_file() {
    let before = std::path::Path::new("MUJOCO_LOG.TXT").exists();
    let mut physics = Physics::new(SceneKind::Cloth.spec()).unwrap();
    physics.reset_flat();
    blow_up(&mut physics, 0, 1e20);
    assert!(physics.diverged());
    let log = drape_envs::mujoco_log::recent();
    assert!(
        log.iter().any(|m| m.contains("Nan, Inf or huge value")),
        "MuJoCo's warning missing from the in-process log: {log:?}"
    );
    assert!(
        before || !std::path::Path::new("MUJOCO_LOG.TXT").exists(),
        "MuJoCo wrote MUJOCO_LOG.TXT into the working directory"
    );
}
