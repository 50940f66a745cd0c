//! The geometry between the simulated cell and the simulator: the native camera's crop sees the
//! simulator's view, and with the true calibration an action's pick and place in the base frame
//! are the simulator's points moved by the task frame.

use drape_envs::primitive::{PickPull, targets};
use drape_envs::scenes::SceneKind;
use drape_envs::{Env, EnvConfig, make};
use drape_sim2real::actions::{base_t_task, pick_place, task_camera};
use drape_sim2real::config::RealConfig;
use drape_sim2real::geometry::{Calibration, ImageMap, Intrinsics, Pose};
use drape_sim2real::sim_camera::native_camera;

const CONFIG: &str = include_str!("../config/sim.toml");

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() < tol)
}

#[test]
fn the_true_calibration_gives_the_simulators_pick_and_place() {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    let scene = SceneKind::Cloth.spec();
    let sim_camera = scene.camera(64);
    let native = native_camera(&config, &sim_camera, 640, 480).unwrap();
    let map = ImageMap {
        crop_x: config.crop.x,
        crop_y: config.crop.y,
        scale: 5.0,
    };
    // the crop sees what the simulator sees: a table point lands on the same observation pixel
    for p in [[0.0, 0.0, 0.0], [0.15, -0.1, 0.01], [-0.2, 0.18, 0.0]] {
        let (u, v, d) = sim_camera.project(p).unwrap();
        let (nu, nv, nd) = native.project(p).unwrap();
        // native is in drape's convention here; ImageMap::observation takes OpenCV's
        let (ou, ov) = map.observation(nu - 0.5, nv - 0.5);
        assert!((u - ou).abs() < 1e-9 && (v - ov).abs() < 1e-9 && (d - nd).abs() < 1e-12);
    }
    // the true tag pose in the camera frame
    let world_t_base = base_t_task(&config.workspace).inverse();
    let world_t_tag = world_t_base.compose(&config.base_t_tag.pose().unwrap());
    let world_t_camera = Pose {
        rotation: native.rotation,
        translation: native.position,
    };
    let cal = Calibration {
        intrinsics: Intrinsics::of_camera(&native),
        camera_t_tag: world_t_camera.inverse().compose(&world_t_tag),
        base_t_tag: config.base_t_tag.pose().unwrap(),
    };
    let camera = task_camera(&cal, &map, 64, &config.workspace);
    assert!((camera.fx - sim_camera.fx).abs() < 1e-9 && (camera.cx - sim_camera.cx).abs() < 1e-9);
    assert!(close(camera.position, sim_camera.position, 1e-9));
    let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default()).unwrap();
    let (obs, _) = env.reset(Some(2)).unwrap();
    let to_base = base_t_task(&config.workspace);
    for a in [
        PickPull::new(0.1, -0.2, -1.0, 0.3, 0.4, -0.5),
        PickPull::new(-0.6, 0.5, 1.0, -1.0, 1.0, 1.0),
    ] {
        let (pick, place, pixel) = targets(&a, &obs, &sim_camera, &scene.pull);
        let pp = pick_place(&a, &obs, &camera, &scene.pull, &config.workspace);
        assert_eq!(pp.pixel, pixel);
        assert!(close(pp.pick, to_base.apply(pick), 1e-9), "{pp:?}");
        assert!(close(pp.place, to_base.apply(place), 1e-9), "{pp:?}");
        let lift = scene.pull.lift_min
            + (scene.pull.lift_max - scene.pull.lift_min) * (f64::from(a.dd()) + 1.0) / 2.0;
        assert!((pp.lift - lift).abs() < 1e-12);
    }
}

#[test]
fn the_simulated_tag_must_lie_flat_and_the_crop_fit() {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    let sim_camera = SceneKind::Cloth.spec().camera(64);
    let e = native_camera(&config, &sim_camera, 400, 300)
        .unwrap_err()
        .to_string();
    assert!(e.contains("does not fit"), "{e}");
    let tilted = Pose::from_quaternion([0.99, 0.1, 0.0, 0.0], [0.3, 0.0, 0.001]).unwrap();
    let e = drape_sim2real::sim_camera::tag_shapes(&config.tag, &tilted, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("quaternion = [1.0, 0.0, 0.0, 0.0]"), "{e}");
}
