//! Helpers shared by the integration tests.
#![allow(dead_code)]

use drape_envs::scenes::{Dynamics, SceneKind};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{EnvConfig, ManipulationEnv, PickPull};

/// An env whose episodes start from the flat object, on the scene's first version this build
/// runs (v0; v5 in a build that links MuJoCo 4.2).
pub fn flat_env(scene: SceneKind) -> ManipulationEnv {
    flat_env_at(scene, Dynamics::here(scene)[0])
}

/// The same, on the dynamics version `dynamics`.
pub fn flat_env_at(scene: SceneKind, dynamics: Dynamics) -> ManipulationEnv {
    let task = TaskSpec::short(scene, Start::Flat, Goal::Flat).with_dynamics(dynamics);
    ManipulationEnv::new(task, EnvConfig::default()).expect("scene builds")
}

/// The action that grasps vertex `i` at its pixel and pulls it to the world point `to` (x, y),
/// with lift `dd`. The pick pixel is the object pixel nearest to the vertex's projection.
pub fn pull_to(
    env: &ManipulationEnv,
    obs: &drape_envs::Observation,
    i: usize,
    to: [f64; 2],
    dd: f32,
) -> PickPull {
    let cam = env.camera();
    let p = env.vertices()[i];
    let (u, v, _) = cam.project(p).expect("vertex in front of the camera");
    let mut best = (f64::INFINITY, 0, 0);
    for ((r, c), m) in obs.mask.indexed_iter() {
        let d = (c as f64 + 0.5 - u).powi(2) + (r as f64 + 0.5 - v).powi(2);
        if *m != 0 && d < best.0 {
            best = (d, c, r);
        }
    }
    let (nu, nv) = PickPull::normalised_pixel(best.1, best.2, obs.width(), obs.height());
    let gamma = env.scene().pull.gamma;
    let (right, down) = (cam.image_right_on_table(), cam.image_down_on_table());
    let (dx, dy) = (to[0] - p[0], to[1] - p[1]);
    let du = (dx * right[0] + dy * right[1]) / gamma;
    let dv = (dx * down[0] + dy * down[1]) / gamma;
    PickPull::new(
        nu,
        nv,
        -1.0,
        dv.clamp(-1.0, 1.0) as f32,
        du.clamp(-1.0, 1.0) as f32,
        dd,
    )
}
