//! The cloth: a 9×9 vertex grid with 3 cm spacing (0.24 m square), as the original
//! `cloth_dr.xml` (9×9 capsules, spacing 3 cm), seen from 0.5 m with a 45° field of view inside
//! walls at ±0.21 m.
//!
//! The grid is triangulated as a "union jack" (the diagonal of cell (i, j) alternates with
//! i + j), not with MuJoCo's `grid` flexcomp, whose diagonals all point one way. With
//! inextensible edges a cloth can only crease sharply along its edges, so with one-way diagonals
//! a fold along the other diagonal stands up as a tent about 5 cm high; with alternating
//! diagonals both diagonal folds lie flat (measured: folded area 50.3 % of flat, both ways).

use crate::mujoco_line::MujocoLine;

use super::{
    PullParams, PullPath, ResetSettle, SceneKind, SceneSpec, SettleMeasure, SolverOptions,
};

/// Vertices per side.
pub const GRID: usize = 9;
/// Distance between neighbouring vertices (metres).
pub const SPACING: f64 = 0.03;

/// Index of the vertex at grid row `i`, column `j`.
pub fn vertex(i: usize, j: usize) -> usize {
    i * GRID + j
}

/// The cloth scene.
pub fn spec() -> SceneSpec {
    let radius = 0.004;
    let half = (GRID - 1) as f64 / 2.0;
    let mut points = Vec::with_capacity(GRID * GRID);
    for i in 0..GRID {
        for j in 0..GRID {
            // row i runs along -y (image down), column j along +x (image right)
            points.push([
                (j as f64 - half) * SPACING,
                (half - i as f64) * SPACING,
                radius,
            ]);
        }
    }
    let mut elements = Vec::new();
    for i in 0..GRID - 1 {
        for j in 0..GRID - 1 {
            let (a, b, c, d) = (
                vertex(i, j),
                vertex(i, j + 1),
                vertex(i + 1, j),
                vertex(i + 1, j + 1),
            );
            if (i + j) % 2 == 0 {
                elements.push(vec![a, c, d]);
                elements.push(vec![a, d, b]);
            } else {
                elements.push(vec![a, c, b]);
                elements.push(vec![b, c, d]);
            }
        }
    }
    SceneSpec {
        kind: SceneKind::Cloth,
        dim: 2,
        points,
        elements,
        radius,
        // 81 nodes of 3.09 g in the original's domain-randomisation baseline
        mass: 0.25,
        edge_damping: 0.001,
        friction: 1.0,
        timestep: 0.002,
        wall_half: 0.21,
        wall_height: 0.05,
        camera_height: 0.5,
        camera_fovy: 45.0,
        object_color: [0.8, 0.2, 0.1],
        pull: PullParams {
            gamma: 0.24,
            lift_min: 0.01,
            lift_max: 0.12,
            reach: 0.008,
            workspace_half: 0.17,
            grasp_radius: 0.03,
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
