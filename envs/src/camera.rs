//! The pinhole camera model shared by the simulator and the real robot.
//!
//! Conventions (OpenCV): image `u` grows along columns (right), `v` along rows (down); the camera
//! frame has x right, y down and z forward along the optical axis. Pixel `(col, row)` covers the
//! continuous square `[col, col+1) × [row, row+1)`, so its centre is at `(col + 0.5, row + 0.5)`.
//! Depth is the distance along the optical axis (camera z), in metres, as depth sensors report it.

use serde::{Deserialize, Serialize};

/// A 3-vector in metres.
pub type Vec3 = [f64; 3];

/// Intrinsics and pose of a pinhole camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Focal length along u, in pixels.
    pub fx: f64,
    /// Focal length along v, in pixels.
    pub fy: f64,
    /// Principal point u, in pixels.
    pub cx: f64,
    /// Principal point v, in pixels.
    pub cy: f64,
    /// Rotation world_from_camera, row-major: column `k` is camera axis `k` in world coordinates.
    pub rotation: [[f64; 3]; 3],
    /// Camera centre in world coordinates.
    pub position: Vec3,
}

impl Camera {
    /// A camera at height `height_m` above the world origin looking straight down, with vertical
    /// field of view `fovy_deg`, so that image right is world +x and image up is world +y (the
    /// orientation of MuJoCo's default top-down camera).
    pub fn top_down(height_m: f64, fovy_deg: f64, width: usize, height: usize) -> Self {
        let fy = 0.5 * height as f64 / (0.5 * fovy_deg.to_radians()).tan();
        Self {
            width,
            height,
            fx: fy,
            fy,
            cx: 0.5 * width as f64,
            cy: 0.5 * height as f64,
            // camera x = world +x, camera y = world -y, camera z = world -z
            rotation: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
            position: [0.0, 0.0, height_m],
        }
    }

    /// The same camera at another image resolution (intrinsics scaled, pose unchanged).
    pub fn resized(&self, width: usize, height: usize) -> Self {
        let sx = width as f64 / self.width as f64;
        let sy = height as f64 / self.height as f64;
        Self {
            width,
            height,
            fx: self.fx * sx,
            fy: self.fy * sy,
            cx: self.cx * sx,
            cy: self.cy * sy,
            ..self.clone()
        }
    }

    /// World point → camera-frame point.
    pub fn world_to_camera(&self, p: Vec3) -> Vec3 {
        let d = [
            p[0] - self.position[0],
            p[1] - self.position[1],
            p[2] - self.position[2],
        ];
        let r = &self.rotation;
        [
            r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
            r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
            r[0][2] * d[0] + r[1][2] * d[1] + r[2][2] * d[2],
        ]
    }

    /// Camera-frame point → world point.
    pub fn camera_to_world(&self, c: Vec3) -> Vec3 {
        let r = &self.rotation;
        let mut p = self.position;
        for (i, pi) in p.iter_mut().enumerate() {
            *pi += r[i][0] * c[0] + r[i][1] * c[1] + r[i][2] * c[2];
        }
        p
    }

    /// Projects a world point to continuous pixel coordinates `(u, v)` and its depth; `None`
    /// when the point is behind the camera.
    pub fn project(&self, p: Vec3) -> Option<(f64, f64, f64)> {
        let c = self.world_to_camera(p);
        (c[2] > 1e-9).then(|| {
            (
                self.fx * c[0] / c[2] + self.cx,
                self.fy * c[1] / c[2] + self.cy,
                c[2],
            )
        })
    }

    /// The world point seen at continuous pixel coordinates `(u, v)` with depth `depth`.
    pub fn deproject(&self, u: f64, v: f64, depth: f64) -> Vec3 {
        let c = [
            (u - self.cx) / self.fx * depth,
            (v - self.cy) / self.fy * depth,
            depth,
        ];
        self.camera_to_world(c)
    }

    /// Continuous pixel coordinates of a normalised image coordinate pair in `[-1, 1]²`
    /// (`-1` is the left/top image edge, `+1` the right/bottom edge).
    pub fn pixel_of_normalised(&self, u: f32, v: f32) -> (f64, f64) {
        (
            (f64::from(u) + 1.0) * 0.5 * self.width as f64,
            (f64::from(v) + 1.0) * 0.5 * self.height as f64,
        )
    }

    /// The integer pixel `(col, row)` that contains continuous coordinates `(u, v)`, clamped to
    /// the image.
    pub fn pixel_index(&self, u: f64, v: f64) -> (usize, usize) {
        let col = (u.floor().max(0.0) as usize).min(self.width - 1);
        let row = (v.floor().max(0.0) as usize).min(self.height - 1);
        (col, row)
    }

    /// The unit world direction in which image `u` (columns) grows, projected onto the
    /// horizontal plane; used to turn pixel-space displacements into world displacements.
    pub fn image_right_on_table(&self) -> [f64; 2] {
        normalise2([self.rotation[0][0], self.rotation[1][0]])
    }

    /// The unit world direction in which image `v` (rows) grows, on the horizontal plane.
    pub fn image_down_on_table(&self) -> [f64; 2] {
        normalise2([self.rotation[0][1], self.rotation[1][1]])
    }
}

fn normalise2(a: [f64; 2]) -> [f64; 2] {
    let n = (a[0] * a[0] + a[1] * a[1]).sqrt().max(1e-12);
    [a[0] / n, a[1] / n]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deproject_inverts_project() {
        let cam = Camera::top_down(0.73, 45.0, 64, 64);
        for p in [[0.1, -0.05, 0.0], [-0.2, 0.25, 0.03], [0.0, 0.0, 0.0]] {
            let (u, v, d) = cam.project(p).unwrap();
            let q = cam.deproject(u, v, d);
            for k in 0..3 {
                assert!((p[k] - q[k]).abs() < 1e-12, "{p:?} vs {q:?}");
            }
        }
    }

    #[test]
    fn top_down_orientation_matches_image_axes() {
        let cam = Camera::top_down(0.5, 45.0, 64, 64);
        let (u0, v0, _) = cam.project([0.0, 0.0, 0.0]).unwrap();
        assert!((u0 - 32.0).abs() < 1e-9 && (v0 - 32.0).abs() < 1e-9);
        let (u1, v1, _) = cam.project([0.1, 0.1, 0.0]).unwrap();
        assert!(u1 > u0, "world +x is image right");
        assert!(v1 < v0, "world +y is image up");
        assert_eq!(cam.image_right_on_table(), [1.0, 0.0]);
        assert_eq!(cam.image_down_on_table(), [0.0, -1.0]);
        // half-width of the view on the table ≈ h·tan(fovy/2)
        let edge = cam.deproject(64.0, 32.0, 0.5);
        assert!((edge[0] - 0.5 * (22.5f64).to_radians().tan()).abs() < 1e-9);
    }
}
