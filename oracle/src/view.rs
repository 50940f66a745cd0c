//! From pixels to pick-and-pull actions: the camera model and the scene's pull parameters, the
//! only scene knowledge the oracle uses (both are known on the real robot too).

use drape_envs::camera::Vec3;
use drape_envs::scenes::{PullParams, SceneSpec};
use drape_envs::{Camera, Observation, PickPull};

use crate::keypoints::Keypoint;

/// What the oracle knows about the scene: how pixels map to the table and how far a pull goes.
#[derive(Debug, Clone)]
pub struct View {
    camera: Camera,
    pull: PullParams,
    radius: f64,
}

/// A planned pick-and-pull action with the points it was made from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannedPull {
    /// The action.
    pub action: PickPull,
    /// The pick pixel.
    pub pick: Keypoint,
    /// Where the grasped element will be put down (world x, y): the place point after the
    /// action's range and the workspace limits.
    pub place: [f64; 2],
}

impl View {
    /// The view of `scene` through its camera at `size`×`size` pixels.
    pub fn new(scene: &SceneSpec, size: usize) -> Self {
        Self {
            camera: scene.camera(size),
            pull: scene.pull.clone(),
            radius: scene.radius,
        }
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The world point seen at a keypoint (deprojected at its depth).
    pub fn point(&self, k: &Keypoint) -> Vec3 {
        let (u, v) = k.uv();
        self.camera.deproject(u, v, f64::from(k.depth))
    }

    /// The world point `(x, y)` on the object's rest height seen at image point `(u, v)`.
    pub fn table_xy(&self, u: f64, v: f64) -> [f64; 2] {
        let p = self
            .camera
            .deproject(u, v, self.camera.position[2] - self.radius);
        [p[0], p[1]]
    }

    /// Image coordinates of the world point `(x, y)` at the object's rest height.
    pub fn pixel_of(&self, xy: [f64; 2]) -> (f64, f64) {
        let (u, v, _) = self
            .camera
            .project([xy[0], xy[1], self.radius])
            .expect("table points are in front of the top-down camera");
        (u, v)
    }

    /// The top-most object pixel near image point `(u, v)`: among the object pixels within
    /// 1.5 px of the nearest one, the one nearest the camera. `None` on an empty mask. An element
    /// put down on top of the cloth is found again on the top layer, not on the layer below.
    pub fn snap(&self, obs: &Observation, (u, v): (f64, f64)) -> Option<Keypoint> {
        let pixels: Vec<Keypoint> = obs
            .mask
            .indexed_iter()
            .filter(|(_, m)| **m != 0)
            .map(|((r, c), _)| Keypoint {
                col: c,
                row: r,
                depth: obs.depth[[r, c]],
            })
            .collect();
        let nearest = pixels
            .iter()
            .map(|k| k.distance_to(u, v))
            .fold(f64::INFINITY, f64::min);
        pixels
            .into_iter()
            .filter(|k| k.distance_to(u, v) <= nearest + 1.5)
            .min_by(|a, b| {
                a.depth
                    .total_cmp(&b.depth)
                    .then(a.distance_to(u, v).total_cmp(&b.distance_to(u, v)))
            })
    }

    /// The action that grasps at `pick` (`layer` = the action's `d`) and pulls towards the
    /// world point `to` with lift `lift` (the action's `Δd`); pulls longer than the action's
    /// range γ stop short.
    pub fn pull(&self, pick: Keypoint, to: [f64; 2], layer: f32, lift: f32) -> PlannedPull {
        let from = self.point(&pick);
        let (right, down) = (
            self.camera.image_right_on_table(),
            self.camera.image_down_on_table(),
        );
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let g = self.pull.gamma;
        let du = ((dx * right[0] + dy * right[1]) / g).clamp(-1.0, 1.0) as f32;
        let dv = ((dx * down[0] + dy * down[1]) / g).clamp(-1.0, 1.0) as f32;
        let (u, v) =
            PickPull::normalised_pixel(pick.col, pick.row, self.camera.width, self.camera.height);
        let (du64, dv64) = (f64::from(du), f64::from(dv));
        let w = self.pull.workspace_half;
        let place = [
            (from[0] + g * (du64 * right[0] + dv64 * down[0])).clamp(-w, w),
            (from[1] + g * (du64 * right[1] + dv64 * down[1])).clamp(-w, w),
        ];
        PlannedPull {
            action: PickPull::new(u, v, layer, dv, du, lift),
            pick,
            place,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use drape_envs::scenes::SceneKind;

    /// A flat cloth-sized square mask at the table's depth.
    fn square_obs(size: usize, depth: f32) -> Observation {
        let mut obs = Observation::blank(size, size);
        for r in size / 4..3 * size / 4 {
            for c in size / 4..3 * size / 4 {
                obs.mask[[r, c]] = 1;
                obs.depth[[r, c]] = depth;
            }
        }
        obs
    }

    #[test]
    fn planned_place_is_where_the_env_puts_it() {
        for kind in [SceneKind::Rope, SceneKind::Cloth] {
            let scene = kind.spec();
            let view = View::new(&scene, 64);
            let depth = (scene.camera_height - scene.radius) as f32;
            let obs = square_obs(64, depth);
            let pick = view.snap(&obs, (20.0, 30.0)).unwrap();
            // one target within reach, one beyond it (the pull stops short), one outside the
            // workspace (clamped)
            for to in [[0.03, -0.02], [0.4, 0.1], [-0.5, 0.5]] {
                let plan = view.pull(pick, to, -1.0, 0.0);
                plan.action.validate().unwrap();
                let (_, place, (col, row)) =
                    drape_envs::primitive::targets(&plan.action, &obs, view.camera(), &scene.pull);
                assert_eq!((col, row), (pick.col, pick.row));
                assert!(
                    (place[0] - plan.place[0]).abs() < 1e-5
                        && (place[1] - plan.place[1]).abs() < 1e-5,
                    "{kind:?} to {to:?}: env places at {place:?}, the oracle expected {:?}",
                    plan.place
                );
            }
        }
    }

    #[test]
    fn snap_prefers_the_top_layer() {
        let scene = SceneKind::Cloth.spec();
        let view = View::new(&scene, 64);
        let mut obs = square_obs(64, 0.49);
        obs.depth[[30, 21]] = 0.48; // a layer on top, next to the nearest pixel
        let k = view.snap(&obs, (20.5, 30.5)).unwrap();
        assert_eq!((k.col, k.row), (21, 30));
    }
}
