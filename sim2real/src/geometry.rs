//! Rigid transforms and the camera model of the real robot: a pixel and its depth become a
//! point in the robot's base frame through the camera intrinsics, the camera's pose relative to
//! an AprilTag (`camera_T_tag`, from the tag's detection) and the tag's pose in the base frame
//! (`base_T_tag`, measured once).
//!
//! Notation: `a_T_b` maps coordinates in frame `b` to frame `a`; `a_T_b ∘ b_T_c = a_T_c`.

use serde::{Deserialize, Serialize};

use crate::error::{RealError, Result};

/// A 3-vector.
pub type Vec3 = [f64; 3];

/// A rigid transform: rotation (row-major 3×3) then translation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Rotation matrix, rows.
    pub rotation: [[f64; 3]; 3],
    /// Translation (metres).
    pub translation: Vec3,
}

impl Pose {
    /// The identity.
    pub const IDENTITY: Pose = Pose {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    /// The pose with rotation from the unit quaternion `(w, x, y, z)` (normalised here) and
    /// translation `t`. Errors on a zero quaternion.
    pub fn from_quaternion(q: [f64; 4], t: Vec3) -> Result<Self> {
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        if n.is_nan() || n <= 1e-9 || !n.is_finite() {
            return Err(RealError::Geometry(format!(
                "quaternion {q:?} has no direction; give (w, x, y, z) with a non-zero norm"
            )));
        }
        let [w, x, y, z] = q.map(|c| c / n);
        Ok(Self {
            rotation: [
                [
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y - w * z),
                    2.0 * (x * z + w * y),
                ],
                [
                    2.0 * (x * y + w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z - w * x),
                ],
                [
                    2.0 * (x * z - w * y),
                    2.0 * (y * z + w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ],
            ],
            translation: t,
        })
    }

    /// The unit quaternion `(w, x, y, z)` of the rotation (w ≥ 0).
    pub fn quaternion(&self) -> [f64; 4] {
        let r = &self.rotation;
        let trace = r[0][0] + r[1][1] + r[2][2];
        let q = if trace > 0.0 {
            let s = (trace + 1.0).sqrt() * 2.0;
            [
                0.25 * s,
                (r[2][1] - r[1][2]) / s,
                (r[0][2] - r[2][0]) / s,
                (r[1][0] - r[0][1]) / s,
            ]
        } else if r[0][0] > r[1][1] && r[0][0] > r[2][2] {
            let s = (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt() * 2.0;
            [
                (r[2][1] - r[1][2]) / s,
                0.25 * s,
                (r[0][1] + r[1][0]) / s,
                (r[0][2] + r[2][0]) / s,
            ]
        } else if r[1][1] > r[2][2] {
            let s = (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt() * 2.0;
            [
                (r[0][2] - r[2][0]) / s,
                (r[0][1] + r[1][0]) / s,
                0.25 * s,
                (r[1][2] + r[2][1]) / s,
            ]
        } else {
            let s = (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt() * 2.0;
            [
                (r[1][0] - r[0][1]) / s,
                (r[0][2] + r[2][0]) / s,
                (r[1][2] + r[2][1]) / s,
                0.25 * s,
            ]
        };
        if q[0] < 0.0 { q.map(|c| -c) } else { q }
    }

    /// Applies the transform to a point.
    pub fn apply(&self, p: Vec3) -> Vec3 {
        let r = &self.rotation;
        let t = &self.translation;
        [
            r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + t[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + t[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + t[2],
        ]
    }

    /// `self ∘ other`: first `other`, then `self`.
    pub fn compose(&self, other: &Pose) -> Pose {
        let (a, b) = (&self.rotation, &other.rotation);
        let mut rotation = [[0.0; 3]; 3];
        for (i, row) in rotation.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        Pose {
            rotation,
            translation: self.apply(other.translation),
        }
    }

    /// The inverse transform.
    pub fn inverse(&self) -> Pose {
        let r = &self.rotation;
        let rt = [
            [r[0][0], r[1][0], r[2][0]],
            [r[0][1], r[1][1], r[2][1]],
            [r[0][2], r[1][2], r[2][2]],
        ];
        let t = self.translation;
        let mt = [
            -(rt[0][0] * t[0] + rt[0][1] * t[1] + rt[0][2] * t[2]),
            -(rt[1][0] * t[0] + rt[1][1] * t[1] + rt[1][2] * t[2]),
            -(rt[2][0] * t[0] + rt[2][1] * t[1] + rt[2][2] * t[2]),
        ];
        Pose {
            rotation: rt,
            translation: mt,
        }
    }
}

/// Pinhole intrinsics of the (undistorted) camera image, as in `sensor_msgs/CameraInfo`'s `K`,
/// in OpenCV's pixel convention: pixel centres at integer coordinates. (drape's simulator
/// [`Camera`](drape_envs::Camera) puts them at `+0.5`; [`Calibration::observation_camera`] and
/// [`ImageMap`] convert.)
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

impl Intrinsics {
    /// The intrinsics of a drape [`Camera`](drape_envs::Camera) (the simulator's renderer) in
    /// OpenCV's convention: the principal point moves by half a pixel.
    pub fn of_camera(camera: &drape_envs::Camera) -> Self {
        Self {
            fx: camera.fx,
            fy: camera.fy,
            cx: camera.cx - 0.5,
            cy: camera.cy - 0.5,
            width: camera.width as u32,
            height: camera.height as u32,
        }
    }

    /// The camera-frame point (x right, y down, z forward; metres) seen at pixel `(u, v)` at
    /// depth `z` along the optical axis.
    pub fn deproject(&self, u: f64, v: f64, z: f64) -> Vec3 {
        [(u - self.cx) * z / self.fx, (v - self.cy) * z / self.fy, z]
    }

    /// The pixel `(u, v)` of a camera-frame point, or `None` behind the camera.
    pub fn project(&self, p: Vec3) -> Option<(f64, f64)> {
        (p[2] > 1e-9).then(|| {
            (
                self.fx * p[0] / p[2] + self.cx,
                self.fy * p[1] / p[2] + self.cy,
            )
        })
    }
}

/// How observation pixels relate to the native camera image: a square crop, then a downsize
/// by `scale` (native pixels per observation pixel). Observation coordinates follow drape's
/// convention (pixel `(c, r)` spans `[c, c+1) × [r, r+1)`), native ones OpenCV's (pixel centres
/// at integers).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImageMap {
    /// Left column of the crop in the native image.
    pub crop_x: u32,
    /// Top row of the crop in the native image.
    pub crop_y: u32,
    /// Native pixels per observation pixel.
    pub scale: f64,
}

impl ImageMap {
    /// The native image point (OpenCV convention) of observation point `(u, v)`.
    pub fn native(&self, u: f64, v: f64) -> (f64, f64) {
        (
            f64::from(self.crop_x) + u * self.scale - 0.5,
            f64::from(self.crop_y) + v * self.scale - 0.5,
        )
    }

    /// The observation point of native image point `(u, v)` (OpenCV convention).
    pub fn observation(&self, u: f64, v: f64) -> (f64, f64) {
        (
            (u + 0.5 - f64::from(self.crop_x)) / self.scale,
            (v + 0.5 - f64::from(self.crop_y)) / self.scale,
        )
    }
}

/// The calibration of the real cell: camera intrinsics, where the camera is relative to the
/// tag, and where the tag is in the robot base frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Calibration {
    /// Camera intrinsics.
    pub intrinsics: Intrinsics,
    /// The tag's pose in the camera frame (from its detection): maps tag → camera.
    pub camera_t_tag: Pose,
    /// The tag's pose in the robot base frame (measured once): maps tag → base.
    pub base_t_tag: Pose,
}

impl Calibration {
    /// The camera's pose in the base frame: maps camera → base.
    pub fn base_t_camera(&self) -> Pose {
        self.base_t_tag.compose(&self.camera_t_tag.inverse())
    }

    /// The base-frame point seen at native pixel `(u, v)` with depth `z` (metres, optical axis).
    pub fn pixel_to_base(&self, u: f64, v: f64, z: f64) -> Vec3 {
        self.base_t_camera()
            .apply(self.intrinsics.deproject(u, v, z))
    }

    /// The native pixel and depth of a base-frame point, or `None` behind the camera.
    pub fn base_to_pixel(&self, p: Vec3) -> Option<(f64, f64, f64)> {
        let c = self.base_t_camera().inverse().apply(p);
        self.intrinsics.project(c).map(|(u, v)| (u, v, c[2]))
    }

    /// The camera of the observation image (the crop of `map`, downsized to `size`×`size`) in
    /// the *tag frame*, as a [`drape_envs::Camera`]: the simulator's pick-and-pull code
    /// (`drape_envs::primitive::targets`) then turns an action into pick and place points on the
    /// real table exactly as it does in simulation, with the tag where the simulator has its
    /// table centre. [`Calibration::base_t_tag`] takes those points to the robot.
    pub fn observation_camera(&self, map: &ImageMap, size: usize) -> drape_envs::Camera {
        let i = &self.intrinsics;
        let tag_t_camera = self.camera_t_tag.inverse();
        drape_envs::Camera {
            width: size,
            height: size,
            fx: i.fx / map.scale,
            fy: i.fy / map.scale,
            cx: (i.cx + 0.5 - f64::from(map.crop_x)) / map.scale,
            cy: (i.cy + 0.5 - f64::from(map.crop_y)) / map.scale,
            rotation: tag_t_camera.rotation,
            position: tag_t_camera.translation,
        }
    }

    /// Where the ray through native pixel `(u, v)` meets the horizontal plane `z = height` of the
    /// base frame (the table, or a place height).
    pub fn pixel_on_plane(&self, u: f64, v: f64, height: f64) -> Result<Vec3> {
        let cam = self.base_t_camera();
        let origin = cam.translation;
        let through = cam.apply(self.intrinsics.deproject(u, v, 1.0));
        let dir = [
            through[0] - origin[0],
            through[1] - origin[1],
            through[2] - origin[2],
        ];
        if dir[2].abs() < 1e-9 {
            return Err(RealError::Geometry(format!(
                "the ray through pixel ({u:.1}, {v:.1}) runs parallel to the plane z = {height}"
            )));
        }
        let s = (height - origin[2]) / dir[2];
        if s <= 0.0 {
            return Err(RealError::Geometry(format!(
                "the plane z = {height} lies behind the camera along pixel ({u:.1}, {v:.1})"
            )));
        }
        Ok([origin[0] + s * dir[0], origin[1] + s * dir[1], height])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3, tol: f64) -> bool {
        (0..3).all(|k| (a[k] - b[k]).abs() < tol)
    }

    #[test]
    fn inverse_and_quaternion_round_trip() {
        let p = Pose::from_quaternion([0.9, 0.1, -0.3, 0.2], [0.4, -0.1, 0.7]).unwrap();
        let x = [0.05, 0.2, -0.3];
        assert!(close(p.inverse().apply(p.apply(x)), x, 1e-12));
        assert!(close(p.compose(&p.inverse()).translation, [0.0; 3], 1e-12));
        let q = p.quaternion();
        let back = Pose::from_quaternion(q, p.translation).unwrap();
        for i in 0..3 {
            assert!(close(back.rotation[i], p.rotation[i], 1e-12));
        }
        assert!(Pose::from_quaternion([0.0; 4], [0.0; 3]).is_err());
    }

    #[test]
    fn a_pixel_maps_to_the_base_frame_and_back() {
        // camera 0.8 m above the tag looking straight down (camera z = −tag z), tag at (0.5, 0, 0)
        let camera_t_tag = Pose {
            rotation: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
            translation: [0.0, 0.0, 0.8],
        };
        let base_t_tag = Pose {
            translation: [0.5, 0.0, 0.0],
            ..Pose::IDENTITY
        };
        let intrinsics = Intrinsics {
            fx: 600.0,
            fy: 600.0,
            cx: 320.0,
            cy: 240.0,
            width: 640,
            height: 480,
        };
        let cal = Calibration {
            intrinsics,
            camera_t_tag,
            base_t_tag,
        };
        // the principal point at 0.8 m is the tag's centre
        assert!(close(
            cal.pixel_to_base(320.0, 240.0, 0.8),
            [0.5, 0.0, 0.0],
            1e-12
        ));
        // 60 px right at 0.8 m is 8 cm along +x of the tag, i.e. of the base
        assert!(close(
            cal.pixel_to_base(380.0, 240.0, 0.8),
            [0.58, 0.0, 0.0],
            1e-12
        ));
        let p = [0.45, 0.1, 0.02];
        let (u, v, z) = cal.base_to_pixel(p).unwrap();
        assert!(close(cal.pixel_to_base(u, v, z), p, 1e-12));
        assert!(close(cal.pixel_on_plane(u, v, 0.02).unwrap(), p, 1e-12));
    }

    #[test]
    fn the_observation_camera_sees_what_the_native_camera_sees() {
        let camera_t_tag =
            Pose::from_quaternion([0.02, 0.99, 0.05, 0.01], [0.03, -0.02, 0.75]).unwrap();
        let base_t_tag = Pose::from_quaternion([0.9, 0.0, 0.0, 0.3], [0.55, 0.05, 0.0]).unwrap();
        let intrinsics = Intrinsics {
            fx: 607.0,
            fy: 605.0,
            cx: 639.5,
            cy: 359.5,
            width: 1280,
            height: 720,
        };
        let cal = Calibration {
            intrinsics,
            camera_t_tag,
            base_t_tag,
        };
        let map = ImageMap {
            crop_x: 320,
            crop_y: 40,
            scale: 10.0,
        };
        let cam = cal.observation_camera(&map, 64);
        for p_tag in [[0.0, 0.0, 0.0], [0.1, -0.07, 0.02], [-0.15, 0.12, 0.0]] {
            let (u, v, d) = cam.project(p_tag).unwrap();
            let p_base = base_t_tag.apply(p_tag);
            let (nu, nv, nd) = cal.base_to_pixel(p_base).unwrap();
            let (ou, ov) = map.observation(nu, nv);
            assert!(
                (u - ou).abs() < 1e-9 && (v - ov).abs() < 1e-9 && (d - nd).abs() < 1e-12,
                "{u} {ou} {v} {ov} {d} {nd}"
            );
            assert!(close(
                base_t_tag.apply(cam.deproject(u, v, d)),
                cal.pixel_to_base(nu, nv, nd),
                1e-12
            ));
        }
    }

    #[test]
    fn image_map_inverts() {
        let m = ImageMap {
            crop_x: 160,
            crop_y: 40,
            scale: 6.25,
        };
        let (u, v) = m.native(31.5, 10.25);
        let (a, b) = m.observation(u, v);
        assert!((a - 31.5).abs() < 1e-12 && (b - 10.25).abs() < 1e-12);
    }
}
