//! Every registered environment passes `check_stateful_env`: determinism under a seed, observations in
//! their space, non-constant observations, randomised (or fixed) initial states, rejected bad
//! actions, exact state restore, and `TimeLimit` truncation at the task's horizon.

use drape_envs::scenes::{Dynamics, SceneKind};
use drape_envs::tasks::Start;
use drape_envs::{CheckOptions, EnvConfig, EnvError, check_stateful_env, make, registry};

/// Checks `id`; an id of another MuJoCo line than this build's must instead be refused with
/// the build that runs it.
fn conform(id: &str) {
    let spec = registry()
        .into_iter()
        .find(|s| s.id == id)
        .expect("registered");
    if !spec.task.dynamics.runs_here() {
        let needs = spec.task.dynamics.mujoco();
        match make(id, &EnvConfig::default()) {
            Err(e @ EnvError::OtherMujoco { .. }) => {
                let text = e.to_string();
                assert!(
                    text.contains(id) && text.contains(needs.build_hint()),
                    "{text}"
                );
            }
            Err(e) => panic!("{id}: refused for another reason: {e}"),
            Ok(_) => {
                panic!("{id} is defined on {needs} and was made by a build that does not link it")
            }
        }
        return;
    }
    let mut env = make(id, &EnvConfig::default()).expect("makes");
    let opts = CheckOptions {
        seed: 11,
        steps: 3,
        random_start: spec.task.start == Start::Random,
        horizon: Some(spec.task.horizon),
    };
    check_stateful_env(&mut env, &opts).unwrap_or_else(|e| panic!("{id}: {e}"));
}

#[test]
fn flatten_rope_conforms() {
    conform("drape/FlattenRope-v0");
}
#[test]
fn random_rope_conforms() {
    conform("drape/RandomRope-v0");
}
#[test]
fn flatten_rope_x_conforms() {
    conform("drape/FlattenRopeX-v0");
}
#[test]
fn smooth_cloth_conforms() {
    conform("drape/SmoothCloth-v0");
}
#[test]
fn random_cloth_conforms() {
    conform("drape/RandomCloth-v0");
}
#[test]
fn smooth_cloth_x_conforms() {
    conform("drape/SmoothClothX-v0");
}

#[test]
fn smooth_cloth_v1_conforms() {
    conform("drape/SmoothCloth-v1");
}
#[test]
fn random_cloth_v1_conforms() {
    conform("drape/RandomCloth-v1");
}
#[test]
fn smooth_cloth_x_v1_conforms() {
    conform("drape/SmoothClothX-v1");
}

#[test]
fn smooth_cloth_v2_conforms() {
    conform("drape/SmoothCloth-v2");
}

#[test]
fn random_cloth_v2_conforms() {
    conform("drape/RandomCloth-v2");
}

#[test]
fn smooth_cloth_x_v2_conforms() {
    conform("drape/SmoothClothX-v2");
}

#[test]
fn smooth_cloth_v3_conforms() {
    conform("drape/SmoothCloth-v3");
}

#[test]
fn random_cloth_v3_conforms() {
    conform("drape/RandomCloth-v3");
}

#[test]
fn smooth_cloth_x_v3_conforms() {
    conform("drape/SmoothClothX-v3");
}

#[test]
fn smooth_cloth_v4_conforms() {
    conform("drape/SmoothCloth-v4");
}

#[test]
fn random_cloth_v4_conforms() {
    conform("drape/RandomCloth-v4");
}

#[test]
fn smooth_cloth_x_v4_conforms() {
    conform("drape/SmoothClothX-v4");
}

#[test]
fn flatten_rope_v5_conforms() {
    conform("drape/FlattenRope-v5");
}

#[test]
fn random_rope_v5_conforms() {
    conform("drape/RandomRope-v5");
}

#[test]
fn flatten_rope_x_v5_conforms() {
    conform("drape/FlattenRopeX-v5");
}

#[test]
fn smooth_cloth_v5_conforms() {
    conform("drape/SmoothCloth-v5");
}

#[test]
fn random_cloth_v5_conforms() {
    conform("drape/RandomCloth-v5");
}

#[test]
fn smooth_cloth_x_v5_conforms() {
    conform("drape/SmoothClothX-v5");
}

#[test]
fn every_registered_id_has_a_conformance_test() {
    let src = include_str!("conformance.rs");
    // tracking ids start from oracle demonstrations; drape-oracle's tests check them
    for s in registry().into_iter().filter(|s| s.task.tracking.is_none()) {
        assert!(
            src.contains(&format!("conform(\"{}\")", s.id)),
            "{} has no conformance test",
            s.id
        );
    }
}

#[test]
fn domain_randomisation_changes_pictures_but_not_the_mask_semantics() {
    let config = EnvConfig {
        domain_randomization: true,
        ..EnvConfig::default()
    };
    // the rope's first version this build runs (v0; v5 in a build linking MuJoCo 4.2)
    let rope = Dynamics::here(SceneKind::Rope)[0];
    let mut env = make(&format!("drape/FlattenRopeX-{rope}"), &config).unwrap();
    let (a, _) = env.reset(Some(1)).unwrap();
    let (b, _) = env.reset(Some(2)).unwrap();
    assert_ne!(
        a.rgb, b.rgb,
        "different seeds draw different lighting and colours"
    );
    let (a2, _) = env.reset(Some(1)).unwrap();
    assert_eq!(a, a2, "the same seed draws the same domain");
    let mut plain = make(&format!("drape/FlattenRopeX-{rope}"), &EnvConfig::default()).unwrap();
    let (p, _) = plain.reset(Some(1)).unwrap();
    assert_ne!(p.rgb, a.rgb);
    assert!(a.mask_area() > 0 && b.mask_area() > 0);
}
