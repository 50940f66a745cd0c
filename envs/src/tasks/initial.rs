//! Random configurations of the objects, made from the flat object by physical perturbation.
//!
//! - Rope (as the original `rope_dr` reset): random planar forces `U(-0.8, 0.8)` N on four random
//!   vertices for 130 physics steps, then the forces are removed and the rope settles.
//! - Cloth: two random grasp-and-pull actions of random vertices by the gripper (displacement
//!   `U(-γ/2, γ/2)` per axis, random lift, inside the workspace), then settling. The original pushed the
//!   corners with forces for 2.6 s, which mostly slid the cloth; pulls give real folds and
//!   crumples in a third of the simulated time. Each pull settles before the next is drawn
//!   unless the scene's [`ResetSettle`] says only the last one does.

use rand::Rng;

use crate::physics::Physics;
use crate::primitive;
use crate::scenes::{ResetSettle, SceneKind};

/// Physics steps the perturbing forces act on the rope.
pub const ROPE_PUSH_STEPS: usize = 130;
/// Random pulls that crumple the cloth.
pub const CLOTH_PULLS: usize = 2;

/// Resets `physics` to the flat object and perturbs it with draws from `rng`.
pub fn randomize<R: Rng + ?Sized>(physics: &mut Physics, rng: &mut R) {
    physics.reset_flat();
    let n = physics.spec().n_vertices();
    match physics.spec().kind {
        SceneKind::Rope => {
            for _ in 0..4 {
                let i = rng.random_range(0..n);
                let f = [
                    rng.random_range(-0.8..=0.8),
                    rng.random_range(-0.8..=0.8),
                    0.0,
                ];
                physics.set_vertex_force(i, f);
            }
            physics.step(ROPE_PUSH_STEPS);
            physics.clear_forces();
            let p = physics.spec().pull.clone();
            primitive::settle(physics, &p);
        }
        SceneKind::Cloth => {
            let p = physics.spec().pull.clone();
            let settle_each = physics.spec().reset_settle == ResetSettle::EveryPull;
            for k in 0..CLOTH_PULLS {
                let i = rng.random_range(0..n);
                let from = physics.vertices()[i];
                let lift = rng.random_range(p.lift_min..=p.lift_max);
                let w = p.workspace_half;
                let to = [
                    (from[0] + 0.5 * p.gamma * rng.random_range(-1.0..=1.0)).clamp(-w, w),
                    (from[1] + 0.5 * p.gamma * rng.random_range(-1.0..=1.0)).clamp(-w, w),
                    from[2],
                ];
                // each pull ends with the settle rule, or only the last one
                if settle_each || k + 1 == CLOTH_PULLS {
                    primitive::pull_vertex(physics, i, to, lift);
                } else {
                    primitive::carry_vertex(physics, i, to, lift);
                }
            }
        }
    }
}
