//! A z-buffered triangle rasteriser on the CPU: colour, depth and object-id buffers.
//!
//! Coverage is decided at pixel centres (top-left fill rule), depth is interpolated
//! perspective-correctly (1/z is linear in screen space), and every pixel records the id of the
//! nearest triangle, which gives exact masks without colour thresholds.

use crate::camera::{Camera, Vec3};

/// One world-space triangle with a flat colour and the id of the object it belongs to.
#[derive(Debug, Clone, Copy)]
pub struct Triangle {
    /// Corners in world coordinates.
    pub corners: [Vec3; 3],
    /// Linear RGB colour in `[0, 1]` after shading.
    pub color: [f32; 3],
    /// Object id written to the id buffer (0 is reserved for "nothing").
    pub object: u8,
}

/// Colour, depth and id buffers of one frame.
#[derive(Debug, Clone)]
pub struct FrameBuffers {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Row-major RGB colour.
    pub color: Vec<[f32; 3]>,
    /// Row-major depth along the optical axis (metres); `f32::INFINITY` where nothing was drawn.
    pub depth: Vec<f32>,
    /// Row-major object ids; 0 where nothing was drawn.
    pub object: Vec<u8>,
}

impl FrameBuffers {
    /// Cleared buffers.
    pub fn new(width: usize, height: usize, clear: [f32; 3]) -> Self {
        let n = width * height;
        Self {
            width,
            height,
            color: vec![clear; n],
            depth: vec![f32::INFINITY; n],
            object: vec![0; n],
        }
    }
}

/// Nearest distance in front of the camera that is drawn (metres).
const NEAR: f64 = 1e-3;

/// Draws `tri` into `fb` as seen by `camera` (whose resolution must match `fb`).
pub fn draw(fb: &mut FrameBuffers, camera: &Camera, tri: &Triangle) {
    let mut p = [[0.0f64; 3]; 3];
    for (k, c) in tri.corners.iter().enumerate() {
        let cam = camera.world_to_camera(*c);
        if cam[2] <= NEAR {
            return; // the scenes never put geometry behind the camera; skip rather than clip
        }
        p[k] = [
            camera.fx * cam[0] / cam[2] + camera.cx,
            camera.fy * cam[1] / cam[2] + camera.cy,
            1.0 / cam[2],
        ];
    }
    let area = edge(p[0], p[1], p[2]);
    if area.abs() < 1e-12 {
        return;
    }
    // orient counter-clockwise in screen space so that the edge functions are positive inside
    if area < 0.0 {
        p.swap(1, 2);
    }
    let area = area.abs();
    let (Some((min_x, max_x)), Some((min_y, max_y))) =
        (span(&p, 0, fb.width), span(&p, 1, fb.height))
    else {
        return;
    };
    let top_left = [
        is_top_left(p[1], p[2]),
        is_top_left(p[2], p[0]),
        is_top_left(p[0], p[1]),
    ];
    for y in min_y..=max_y {
        let py = y as f64 + 0.5;
        for x in min_x..=max_x {
            let q = [x as f64 + 0.5, py, 0.0];
            let w = [
                edge(p[1], p[2], q),
                edge(p[2], p[0], q),
                edge(p[0], p[1], q),
            ];
            let inside = w
                .iter()
                .zip(&top_left)
                .all(|(&wi, &tl)| wi > 0.0 || (wi == 0.0 && tl));
            if !inside {
                continue;
            }
            let inv_z = (w[0] * p[0][2] + w[1] * p[1][2] + w[2] * p[2][2]) / area;
            let z = (1.0 / inv_z) as f32;
            let i = y * fb.width + x;
            if z < fb.depth[i] {
                fb.depth[i] = z;
                fb.color[i] = tri.color;
                fb.object[i] = tri.object;
            }
        }
    }
}

/// The pixel range a triangle's corners span along screen `axis` (0 = x, 1 = y), clamped to
/// `0..size`; `None` when it lies wholly outside.
fn span(p: &[[f64; 3]; 3], axis: usize, size: usize) -> Option<(usize, usize)> {
    let lo = p
        .iter()
        .map(|q| q[axis])
        .fold(f64::INFINITY, f64::min)
        .floor()
        .max(0.0);
    let hi = p
        .iter()
        .map(|q| q[axis])
        .fold(f64::NEG_INFINITY, f64::max)
        .ceil()
        .min(size as f64 - 1.0);
    (hi >= 0.0 && lo <= hi).then_some((lo as usize, hi as usize))
}

/// Twice the signed area of (a, b, c) in screen space (positive when counter-clockwise in a
/// y-down image).
fn edge(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn is_top_left(a: [f64; 3], b: [f64; 3]) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    (dy == 0.0 && dx < 0.0) || dy > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_of_a_square_cover_each_pixel_once_and_depth_is_exact() {
        let cam = Camera::top_down(1.0, 60.0, 32, 32);
        let mut fb = FrameBuffers::new(32, 32, [0.0; 3]);
        let s = 0.1;
        let (a, b, c, d) = ([-s, -s, 0.2], [s, -s, 0.2], [s, s, 0.2], [-s, s, 0.2]);
        draw(
            &mut fb,
            &cam,
            &Triangle {
                corners: [a, b, c],
                color: [1.0; 3],
                object: 1,
            },
        );
        draw(
            &mut fb,
            &cam,
            &Triangle {
                corners: [a, c, d],
                color: [1.0; 3],
                object: 2,
            },
        );
        let covered = fb.object.iter().filter(|&&o| o != 0).count();
        let side_px = 2.0 * s / (0.8 * (30f64).to_radians().tan()) * 16.0;
        assert!(
            (covered as f64 - side_px * side_px).abs() <= 4.0 * side_px,
            "{covered} vs {}",
            side_px * side_px
        );
        for (i, &o) in fb.object.iter().enumerate() {
            if o != 0 {
                assert!((fb.depth[i] - 0.8).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn nearer_triangle_wins() {
        let cam = Camera::top_down(1.0, 60.0, 16, 16);
        let mut fb = FrameBuffers::new(16, 16, [0.0; 3]);
        let big = |z| Triangle {
            corners: [[-1.0, -1.0, z], [1.0, -1.0, z], [0.0, 1.0, z]],
            color: [1.0; 3],
            object: 1,
        };
        draw(
            &mut fb,
            &cam,
            &Triangle {
                object: 2,
                ..big(0.5)
            },
        );
        draw(&mut fb, &cam, &big(0.0));
        assert!(fb.object[8 * 16 + 8] == 2 && (fb.depth[8 * 16 + 8] - 0.5).abs() < 1e-6);
    }
}
