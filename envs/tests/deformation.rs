//! The objects behave like rope and cloth: the cloth folds in layers that do not pass through
//! each other, the rope can be bent into a loop that lies over itself.

mod common;

use common::{flat_env, flat_env_at, pull_to};
use drape_envs::Env;
use drape_envs::scenes::{Dynamics, SceneKind, cloth};

/// Lifts cloth corner `from` over the opposite corner `to` in one action and checks the fold.
fn fold(from: (usize, usize), to: (usize, usize)) {
    fold_in(flat_env(SceneKind::Cloth), from, to);
}

/// [`fold`] in `env`; returns the folded mask area as a share of the flat one.
fn fold_in(mut env: drape_envs::ManipulationEnv, from: (usize, usize), to: (usize, usize)) -> f64 {
    let (flat, _) = env.reset(Some(0)).unwrap();
    let target = env.vertices()[cloth::vertex(to.0, to.1)];
    let a = pull_to(
        &env,
        &flat,
        cloth::vertex(from.0, from.1),
        [target[0], target[1]],
        1.0,
    );
    let step = env.step(&a).unwrap();
    assert_eq!(step.info["grasped"], true, "the corner is grasped");
    let ratio = step.obs.mask_area() as f64 / flat.mask_area() as f64;
    assert!(
        (0.4..0.65).contains(&ratio),
        "folded mask area is {ratio:.3} of flat; a fold halves it"
    );
    // depth shows a second layer: most of the folded mask is nearer the camera than the flat cloth
    let share = drape_envs::metrics::upper_layer_share(&flat, &step.obs, 0.004);
    eprintln!(
        "fold {from:?} -> {to:?}: folded area {ratio:.3} of flat, second layer over {share:.2} of it"
    );
    assert!(
        share > 0.6,
        "only {share:.2} of the folded cloth shows a second layer in depth"
    );
    // layers do not pass through: the folded-over half lies above the half it covers
    let v = env.vertices();
    let side = |i: usize, j: usize| -> f64 {
        // signed distance from the fold line, positive on the lifted corner's side
        let (fi, fj, ti, tj) = (from.0 as f64, from.1 as f64, to.0 as f64, to.1 as f64);
        (i as f64 - (fi + ti) / 2.0) * (fi - ti) + (j as f64 - (fj + tj) / 2.0) * (fj - tj)
    };
    let r = env.scene().radius;
    let grid: Vec<String> = (0..cloth::GRID)
        .map(|i| {
            (0..cloth::GRID)
                .map(|j| {
                    let p = v[cloth::vertex(i, j)];
                    format!("({:+.3},{:+.3},{:.1})", p[0], p[1], p[2] * 1e3)
                })
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    eprintln!(
        "vertex positions after the fold (x, y in m, z in mm):\n{}",
        grid.join("\n")
    );
    for i in 0..cloth::GRID {
        for j in 0..cloth::GRID {
            let z = v[cloth::vertex(i, j)][2];
            assert!(
                z < 5.0 * r,
                "vertex ({i},{j}) stands up at z = {z:.4}: the fold is not flat"
            );
            // away from the crease (which may shift by a vertex), each half is in its own layer
            if side(i, j) > 12.0 {
                assert!(
                    z > 2.0 * r,
                    "vertex ({i},{j}) of the top layer is at z = {z:.4}, not above the bottom layer"
                );
            } else if side(i, j) < -12.0 {
                assert!(
                    z < 2.0 * r,
                    "vertex ({i},{j}) of the bottom layer is at z = {z:.4}"
                );
            }
        }
    }
    ratio
}

#[test]
fn cloth_folds_corner_over_opposite_corner() {
    fold((0, 0), (8, 8));
}

#[test]
fn cloth_folds_along_the_other_diagonal_too() {
    fold((0, 8), (8, 0));
}

/// The fidelity gate of the faster cloths: their corner-to-corner folds cover 0.50 ± 0.02 of
/// the flat area in two layers, like the v0 cloth's.
#[test]
fn the_faster_cloths_fold_along_both_diagonals() {
    let faster = Dynamics::here(SceneKind::Cloth)
        .into_iter()
        .filter(|d| *d != Dynamics::V0);
    for dynamics in faster {
        for (from, to) in [((0, 0), (8, 8)), ((0, 8), (8, 0))] {
            let ratio = fold_in(flat_env_at(SceneKind::Cloth, dynamics), from, to);
            assert!(
                (ratio - 0.5).abs() <= 0.02,
                "{dynamics}: the fold covers {ratio:.3} of the flat area, not 0.50 ± 0.02"
            );
        }
    }
}

/// Whether segments ab and cd cross in the plane.
fn crosses(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> bool {
    let o = |p: [f64; 3], q: [f64; 3], r: [f64; 3]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    o(a, b, c) * o(a, b, d) < 0.0 && o(c, d, a) * o(c, d, b) < 0.0
}

#[test]
fn rope_bends_into_a_loop_that_lies_over_itself() {
    let mut env = flat_env(SceneKind::Rope);
    let (mut obs, _) = env.reset(Some(0)).unwrap();
    let end = drape_envs::scenes::rope::VERTICES - 1;
    // carry the free end up, around and back across the rope, in pulls of at most γ per axis
    let waypoints = [
        [0.2, 0.08],
        [0.12, 0.16],
        [0.02, 0.16],
        [-0.06, 0.08],
        [-0.06, -0.02],
        [-0.04, -0.1],
    ];
    for w in waypoints {
        let step = env.step(&pull_to(&env, &obs, end, w, 0.5)).unwrap();
        assert_eq!(step.info["grasped"], true, "the rope end is grasped");
        obs = step.obs;
    }
    let v = env.vertices();
    let mut crossing = None;
    for i in 0..v.len() - 1 {
        for j in i + 2..v.len() - 1 {
            if crosses(v[i], v[i + 1], v[j], v[j + 1]) {
                crossing = Some((i, j));
            }
        }
    }
    let (i, j) = crossing.expect("the rope crosses itself: a loop");
    let r = env.scene().radius;
    let (zi, zj) = ((v[i][2] + v[i + 1][2]) / 2.0, (v[j][2] + v[j + 1][2]) / 2.0);
    assert!(
        (zi - zj).abs() > r,
        "at the crossing one strand lies on the other (z {zi:.4} vs {zj:.4})"
    );
}
