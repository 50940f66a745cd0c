//! A rigid box on the table (the object the cloth covers in `ClothCover`).

use serde::{Deserialize, Serialize};

/// A static box resting on the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Obstacle {
    /// Centre (metres); `center[2] = half[2]` puts it on the table.
    pub center: [f64; 3],
    /// Half extents (metres).
    pub half: [f64; 3],
}

/// Colour of the obstacle (linear RGB): a blue that the cloth's red never matches.
pub const OBSTACLE_COLOR: [f32; 3] = [0.15, 0.25, 0.75];

impl Obstacle {
    /// Height of the top face above the table (metres).
    pub fn top(&self) -> f64 {
        self.center[2] + self.half[2]
    }

    /// Whether the point `(x, y)` lies over the box's footprint.
    pub fn covers(&self, x: f64, y: f64) -> bool {
        (x - self.center[0]).abs() <= self.half[0] && (y - self.center[1]).abs() <= self.half[1]
    }
}
