//! The Python adapter (feature `python`) drives Gymnasium envs from Rust: a Gymnasium built-in
//! (CartPole, through the generic codec) and drape's own Python env, which must match the
//! native Rust env bit for bit. Needs the project venv with gymnasium and the `drape` package
//! (`bash scripts/setup.sh`).

use std::path::Path;
use std::sync::Once;

use drape_envs::gymnasium::{
    GymCodec, GymSpace, GymValue, ManipulationCodec, PythonEnv, activate_venv,
};
use drape_envs::{
    CheckOptions, Env, EnvConfig, EnvError, GoalEnv, PickPull, Space, check_stateful_env, make,
};
use rand::SeedableRng;

fn python() {
    static START: Once = Once::new();
    START.call_once(|| {
        pyo3::Python::initialize();
        activate_venv(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv"))
            .expect("the project venv exists: run bash scripts/setup.sh");
    });
}

#[test]
fn cartpole_runs_through_the_generic_codec() {
    python();
    let mut env = PythonEnv::<GymCodec>::make("CartPole-v1").unwrap();
    assert_eq!(env.action_space(), GymSpace::Discrete { n: 2, start: 0 });
    let space = env.observation_space();
    assert_eq!(space.shape(), vec![4]);
    let (a, _) = env.reset(Some(0)).unwrap();
    let (b, _) = env.reset(Some(0)).unwrap();
    assert_eq!(a, b, "same seed, same start");
    assert!(space.contains(&a));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let mut steps = 0;
    loop {
        let action = env.action_space().sample(&mut rng);
        assert!(env.action_space().contains(&action));
        let s = env.step(&action).unwrap();
        steps += 1;
        assert_eq!(s.reward, 1.0);
        assert!(matches!(&s.obs, GymValue::Array(x) if x.len() == 4));
        if s.done() {
            break;
        }
        assert!(steps < 500, "CartPole truncates at 500 steps");
    }
    assert_eq!(env.elapsed_steps(), steps);
}

#[test]
fn python_exceptions_become_typed_errors() {
    python();
    let err = PythonEnv::<GymCodec>::make("NoSuchEnv-v0").unwrap_err();
    assert!(
        matches!(&err, EnvError::Python(m) if m.contains("NoSuchEnv")),
        "{err}"
    );
    let mut env = PythonEnv::<ManipulationCodec>::make("drape:drape/FlattenRope-v0").unwrap();
    env.reset(Some(0)).unwrap();
    let err = env
        .step(&PickPull([0.0, 0.0, 0.0, 0.0, 0.0, f32::NAN]))
        .unwrap_err();
    assert!(
        matches!(&err, EnvError::Python(m) if m.contains("finite number in [-1, 1]")),
        "{err}"
    );
}

#[test]
fn drape_python_env_matches_the_native_env_bit_for_bit() {
    python();
    let mut py_env = PythonEnv::<ManipulationCodec>::make("drape:drape/FlattenRope-v0").unwrap();
    let mut native = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    let (a, info_a) = py_env.reset(Some(11)).unwrap();
    let (b, info_b) = native.reset(Some(11)).unwrap();
    assert_eq!(a, b);
    assert_eq!(info_a["iou"], info_b["iou"]);
    assert_eq!(py_env.goal(), native.goal());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut last = a;
    for _ in 0..3 {
        let action = py_env.action_space().sample_on_mask(&last, &mut rng);
        let s = py_env.step(&action).unwrap();
        let t = native.step(&action).unwrap();
        assert_eq!(s.obs, t.obs);
        assert_eq!(s.reward, t.reward);
        assert_eq!(s.info["grasped"], t.info["grasped"]);
        last = s.obs;
    }
}

#[test]
fn drape_check_env_passes_on_the_python_env() {
    python();
    let mut env = PythonEnv::<ManipulationCodec>::make("drape:drape/FlattenRope-v0").unwrap();
    check_stateful_env(&mut env, &CheckOptions::default()).unwrap();
}

#[test]
fn tracking_subgoals_cross_over() {
    python();
    let mut env = PythonEnv::<ManipulationCodec>::make("drape:drape/RopeUnloop-v0").unwrap();
    env.reset(Some(0)).unwrap();
    assert_eq!(env.subgoals().len(), 4);
    assert_eq!(env.goal(), Some(&env.subgoals()[0]));
    assert_eq!(env.stage_budget(), Some(20));
}

#[test]
fn render_returns_the_python_envs_rgb_frame_or_names_the_render_mode() {
    python();
    let mut plain = PythonEnv::<ManipulationCodec>::make("drape:drape/FlattenRope-v0").unwrap();
    plain.reset(Some(3)).unwrap();
    let err = plain.render(64).unwrap_err().to_string();
    assert!(err.contains("render_mode=\"rgb_array\""), "{err}");

    let kwargs = serde_json::json!({ "render_mode": "rgb_array" });
    let mut env = PythonEnv::<ManipulationCodec>::make_with(
        "drape:drape/FlattenRope-v0",
        kwargs.as_object().unwrap(),
    )
    .unwrap();
    env.reset(Some(3)).unwrap();
    let frame = env.render(64).unwrap();
    let (h, w, c) = frame.dim();
    assert_eq!((c, h), (3, w), "a square RGB frame");
    let mut native = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    native.reset(Some(3)).unwrap();
    assert_eq!(
        frame,
        native.render(h).unwrap().rgb,
        "the frame is the native env's render at the same size"
    );
}

#[test]
fn the_image_form_is_refused_with_the_form_to_use() {
    python();
    let kwargs = serde_json::json!({ "obs_type": "image" });
    let mut env = PythonEnv::<ManipulationCodec>::make_with(
        "drape:drape/FlattenRope-v0",
        kwargs.as_object().unwrap(),
    )
    .unwrap();
    let err = env.reset(Some(0)).unwrap_err().to_string();
    assert!(err.contains("obs_type=\"sensor\""), "{err}");
}
