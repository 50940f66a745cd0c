//! Bad input gets a clear error and changes nothing; misses say so.

mod common;

use drape_envs::{Env, EnvConfig, EnvError, PickPull, make};

#[test]
fn nan_inf_and_out_of_range_actions_are_rejected_without_a_state_change() {
    let mut env = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    env.reset(Some(0)).unwrap();
    let before = env.get_state().unwrap();
    let cases = [
        (
            PickPull::new(f32::NAN, 0.0, 0.0, 0.0, 0.0, 0.0),
            "'u'",
            "NaN",
        ),
        (
            PickPull::new(0.0, 0.0, 0.0, 0.0, 0.0, f32::NEG_INFINITY),
            "'dd'",
            "infinite",
        ),
        (
            PickPull::new(0.0, 0.0, 0.0, 1.0001, 0.0, 0.0),
            "'dv'",
            "out of range",
        ),
    ];
    for (a, name, reason) in cases {
        let err = env.step(&a).unwrap_err();
        assert!(matches!(err, EnvError::InvalidAction { .. }));
        let msg = err.to_string();
        assert!(
            msg.contains(name) && msg.contains(reason) && msg.contains("[-1, 1]"),
            "{msg}"
        );
    }
    assert_eq!(env.get_state().unwrap(), before);
    assert_eq!(env.elapsed_steps(), 0);
}

#[test]
fn step_before_reset_asks_for_reset() {
    let mut env = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    let msg = env.step(&PickPull([0.0; 6])).unwrap_err().to_string();
    assert!(msg.contains("reset()"), "{msg}");
}

#[test]
fn a_pick_off_the_object_grasps_nothing_and_says_so() {
    let mut env = make("drape/FlattenRopeX-v0", &EnvConfig::default()).unwrap();
    let (obs, _) = env.reset(Some(0)).unwrap();
    let (r, c) = obs
        .mask
        .indexed_iter()
        .find(|(_, m)| **m == 0)
        .map(|(ix, _)| ix)
        .unwrap();
    let (u, v) = PickPull::normalised_pixel(c, r, 64, 64);
    let before = env.get_state().unwrap();
    let step = env.step(&PickPull::new(u, v, 0.0, 1.0, 1.0, 0.0)).unwrap();
    assert_eq!(step.info["grasped"], false);
    assert!(
        step.info["miss_reason"]
            .as_str()
            .unwrap()
            .contains("not on the object")
    );
    assert_eq!(step.obs, obs, "a miss leaves the scene as it was");
    assert_eq!(env.get_state().unwrap().physics, before.physics);
}

#[test]
fn unknown_config_keys_and_bad_values_are_named() {
    let err = EnvConfig::from_toml("image_sise = 64")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("image_sise") && err.contains("image_size"),
        "{err}"
    );
    let err = EnvConfig::from_toml("image_size = 8")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("image_size = 8") && err.contains("16 to 1024"),
        "{err}"
    );
    assert_eq!(
        EnvConfig::from_toml("domain_randomization = true")
            .unwrap()
            .image_size,
        64
    );
}
