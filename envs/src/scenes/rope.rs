//! The rope: 26 vertices, 25 segments of 2 cm (0.5 m), radius 8 mm, as in the original
//! `rope_dr.xml` (25 capsules of radius 8 mm, spacing 2 cm), in a 0.6 m walled arena seen from
//! 0.73 m with a 45° field of view.

use crate::mujoco_line::MujocoLine;

use super::{
    PullParams, PullPath, ResetSettle, SceneKind, SceneSpec, SettleMeasure, SolverOptions,
};

/// Number of rope vertices.
pub const VERTICES: usize = 26;
/// Distance between neighbouring vertices (metres).
pub const SPACING: f64 = 0.02;

/// The rope scene.
pub fn spec() -> SceneSpec {
    let radius = 0.008;
    let points = (0..VERTICES)
        .map(|i| {
            [
                (i as f64 - (VERTICES - 1) as f64 / 2.0) * SPACING,
                0.0,
                radius,
            ]
        })
        .collect();
    SceneSpec {
        kind: SceneKind::Rope,
        dim: 1,
        points,
        elements: (0..VERTICES - 1).map(|i| vec![i, i + 1]).collect(),
        radius,
        // 25 links of 5.63 g in the original's domain-randomisation baseline
        mass: 0.14,
        edge_damping: 0.001,
        friction: 1.0,
        timestep: 0.002,
        wall_half: 0.3,
        wall_height: 0.02,
        camera_height: 0.73,
        camera_fovy: 45.0,
        object_color: [1.0, 0.871, 0.678],
        pull: PullParams {
            gamma: 0.1,
            lift_min: 0.005,
            lift_max: 0.05,
            reach: 0.008,
            workspace_half: 0.25,
            grasp_radius: 0.02,
            speed: 0.5,
            settle_speed: 0.01,
            settle_min_steps: 20,
            settle_max_steps: 300,
            settle_check_every: 10,
            settle_measure: SettleMeasure::FastestVertex,
            path: PullPath::LiftThenCarry,
            settle_timestep: None,
            grasp_timeconst: 0.01,
        },
        solver: SolverOptions::default(),
        vertex_damping: 0.0,
        obstacle: None,
        reset_settle: ResetSettle::EveryPull,
        mujoco: MujocoLine::Mujoco3_17,
    }
}
