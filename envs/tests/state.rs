//! Exact state save/restore and reset-from-state.

mod common;

use drape_envs::{Env, EnvConfig, GoalEnv, PickPull, Space, StatefulEnv, make};
use rand::SeedableRng;

fn actions(n: usize, seed: u64) -> Vec<PickPull> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| drape_envs::PickPullSpace.sample(&mut rng))
        .collect()
}

fn on_object(obs: &drape_envs::Observation, a: PickPull) -> PickPull {
    let on: Vec<_> = obs
        .mask
        .indexed_iter()
        .filter(|(_, m)| **m != 0)
        .map(|(ix, _)| ix)
        .collect();
    let (r, c) = on[(a.0[0].abs() * 1000.0) as usize % on.len()];
    let (u, v) = PickPull::normalised_pixel(c, r, obs.width(), obs.height());
    PickPull([u, v, a.0[2], a.0[3], a.0[4], a.0[5]])
}

fn replay_is_bit_identical(id: &str) {
    let mut env = make(id, &EnvConfig::default()).unwrap();
    let (mut obs, _) = env.reset(Some(5)).unwrap();
    for a in actions(2, 1) {
        obs = env.step(&on_object(&obs, a)).unwrap().obs;
    }
    let saved = env.get_state().unwrap();
    let saved_obs = obs.clone();
    let run = |env: &mut drape_envs::SimEnv, mut obs: drape_envs::Observation| {
        let mut out = vec![];
        for a in actions(3, 2) {
            let s = env.step(&on_object(&obs, a)).unwrap();
            obs = s.obs.clone();
            out.push((s.obs, s.reward.to_bits(), s.info));
        }
        out
    };
    let first = run(&mut env, saved_obs.clone());
    // through JSON, as a state saved to disk would travel
    let text = serde_json::to_string(&saved).unwrap();
    let restored: drape_envs::EnvState = serde_json::from_str(&text).unwrap();
    env.set_state(&restored).unwrap();
    assert_eq!(
        env.render(64).unwrap(),
        saved_obs,
        "restored state renders the saved observation"
    );
    assert_eq!(
        run(&mut env, saved_obs.clone()),
        first,
        "{id}: replay after set_state differs"
    );
    // a fresh env reset from the state continues identically too
    let mut other = make(id, &EnvConfig::default()).unwrap();
    let (o, _) = other.reset_from(None, &restored).unwrap();
    assert_eq!(o, saved_obs);
    assert_eq!(
        run(&mut other, saved_obs),
        first,
        "{id}: replay in a new env differs"
    );
}

#[test]
fn rope_state_restore_is_exact() {
    replay_is_bit_identical("drape/FlattenRope-v0");
}

#[test]
fn cloth_state_restore_is_exact() {
    replay_is_bit_identical("drape/SmoothCloth-v0");
}

#[test]
fn a_rope_state_does_not_fit_the_cloth() {
    let mut rope = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    rope.reset(Some(0)).unwrap();
    let state = rope.get_state().unwrap();
    let mut cloth = make("drape/SmoothCloth-v0", &EnvConfig::default()).unwrap();
    let err = cloth.set_state(&state).unwrap_err().to_string();
    assert!(
        err.contains("state does not fit") && err.contains("cloth"),
        "{err}"
    );
}

#[test]
fn same_seed_same_episode_and_unseeded_reset_continues_the_stream() {
    let mut a = make("drape/RandomRope-v0", &EnvConfig::default()).unwrap();
    let mut b = make("drape/RandomRope-v0", &EnvConfig::default()).unwrap();
    let (a0, _) = a.reset(Some(9)).unwrap();
    let (b0, _) = b.reset(Some(9)).unwrap();
    assert_eq!(a0, b0);
    assert_eq!(a.goal(), b.goal());
    let (a1, _) = a.reset(None).unwrap();
    let (b1, _) = b.reset(None).unwrap();
    assert_eq!(a1, b1, "unseeded resets continue the same stream");
    assert_ne!(a1, a0);
}

#[test]
fn placed_reset_moves_and_turns_the_flat_object_exactly() {
    for scene in [
        drape_envs::scenes::SceneKind::Rope,
        drape_envs::scenes::SceneKind::Cloth,
    ] {
        let mut env = common::flat_env(scene);
        let (shift, turn) = ([0.013, -0.007], 0.2f64);
        let obs = env.reset_placed(4, shift, turn).unwrap();
        assert_eq!(
            env.goal(),
            Some(&obs),
            "the placed configuration is the goal"
        );
        let (s, c) = turn.sin_cos();
        for (p, q) in env.scene().points.clone().iter().zip(env.vertices()) {
            let want = [
                c * p[0] - s * p[1] + shift[0],
                s * p[0] + c * p[1] + shift[1],
                p[2],
            ];
            for k in 0..3 {
                assert!(
                    (want[k] - q[k]).abs() < 1e-9,
                    "{scene:?}: vertex at {q:?}, expected {want:?}"
                );
            }
        }
    }
}

#[test]
fn a_saved_motion_puts_a_fresh_scene_where_the_first_was_mid_pull() {
    // Mid-pull every part of a motion matters: the object moves, a vertex is grasped and the
    // gripper is away from rest. The motion goes through JSON, as `drape perf dynamics
    // --save-reference` carries it to another process.
    use drape_envs::physics::{Motion, Physics};
    use drape_envs::primitive::carry_vertex;
    use drape_envs::scenes::SceneKind;
    for kind in [SceneKind::Cloth, SceneKind::Rope] {
        let mut first = Physics::new(kind.spec()).unwrap();
        first.reset_flat();
        let i = kind.spec().n_vertices() / 2;
        // a pull, then a vertex held and the gripper jerked up and aside
        carry_vertex(&mut first, i, [0.08, 0.03, 0.0], 0.05);
        first.grasp(i);
        let at = first.vertices()[i];
        first.set_gripper([at[0] + 0.02, at[1], at[2] + 0.03]);
        first.step(30);
        let saved = first.motion();
        assert!(
            saved.grasps.iter().any(|&g| g),
            "{kind:?}: the carry holds a vertex"
        );
        assert!(
            saved.qvel.iter().any(|&v| v != 0.0),
            "{kind:?}: the object moves"
        );
        let json = serde_json::to_string(&saved).unwrap();
        let motion: Motion = serde_json::from_str(&json).unwrap();
        let mut fresh = Physics::new(kind.spec()).unwrap();
        fresh.reset_flat();
        fresh.set_motion(&motion).unwrap();
        assert_eq!(fresh.motion(), saved, "{kind:?}");
        // and it moves on as the first does, to the bit
        first.step(100);
        fresh.step(100);
        let gap = fresh
            .vertices()
            .iter()
            .zip(first.vertices())
            .flat_map(|(a, b)| (0..3).map(move |k| (a[k] - b[k]).abs()))
            .fold(0.0, f64::max);
        assert_eq!(
            gap, 0.0,
            "{kind:?}: 100 steps later the scenes are {gap} m apart"
        );
    }
}

#[test]
fn a_motion_of_another_scene_is_refused() {
    use drape_envs::physics::Physics;
    use drape_envs::scenes::SceneKind;
    let rope = Physics::new(SceneKind::Rope.spec()).unwrap();
    let mut cloth = Physics::new(SceneKind::Cloth.spec()).unwrap();
    let err = cloth.set_motion(&rope.motion()).unwrap_err().to_string();
    assert!(
        err.contains("the cloth scene has") && err.contains("the given motion"),
        "{err}"
    );
}
