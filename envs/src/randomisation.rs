//! Domain randomisation: per-episode lighting, colours, mass, friction and damping.
//!
//! Drawn once per episode from the episode's RNG (not at every step, which the original code did
//! by default and which changes the dynamics within a trajectory), and saved in the episode
//! state so that a restored state reproduces the same physics and pictures.

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::physics::PhysicsScales;
use crate::render::Lighting;
use crate::scenes::{SceneSpec, TABLE_COLOR, WALL_COLOR};

/// Everything domain randomisation decides for one episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DomainParams {
    /// Physics multipliers.
    pub physics: PhysicsScales,
    /// Scene lighting.
    pub lighting: Lighting,
    /// Colour of the object.
    pub object_color: [f32; 3],
    /// Colour of the table.
    pub table_color: [f32; 3],
    /// Colour of the walls.
    pub wall_color: [f32; 3],
}

impl DomainParams {
    /// The nominal scene (no randomisation).
    pub fn nominal(spec: &SceneSpec) -> Self {
        Self {
            physics: PhysicsScales::default(),
            lighting: Lighting::default(),
            object_color: spec.object_color,
            table_color: TABLE_COLOR,
            wall_color: WALL_COLOR,
        }
    }

    /// A randomised scene: mass ×U(0.8, 1.2), friction ×U(0.5, 1.5), extra damping U(0, 1e-3),
    /// light direction tilted up to ~35° from vertical, ambient 0.45 ± 0.15, diffuse 0.6 ± 0.15,
    /// and each colour channel of object, table and walls shifted by up to ±0.1 (the object
    /// stays distinguishable from the table: its mask never depends on colour anyway).
    pub fn sample<R: Rng + ?Sized>(spec: &SceneSpec, rng: &mut R) -> Self {
        let jitter =
            |c: [f32; 3], r: &mut R| c.map(|x| (x + r.random_range(-0.1..=0.1)).clamp(0.0, 1.0));
        let physics = PhysicsScales {
            mass: rng.random_range(0.8..=1.2),
            friction: rng.random_range(0.5..=1.5),
            damping: rng.random_range(0.0..=1e-3),
        };
        let (tx, ty): (f64, f64) = (rng.random_range(-0.7..=0.7), rng.random_range(-0.7..=0.7));
        let n = (tx * tx + ty * ty + 1.0).sqrt();
        let lighting = Lighting {
            direction: [tx / n, ty / n, 1.0 / n],
            ambient: rng.random_range(0.3..=0.6),
            diffuse: rng.random_range(0.45..=0.75),
        };
        let object_color = jitter(spec.object_color, rng);
        let table_color = jitter(TABLE_COLOR, rng);
        let wall_color = jitter(WALL_COLOR, rng);
        Self {
            physics,
            lighting,
            object_color,
            table_color,
            wall_color,
        }
    }
}
