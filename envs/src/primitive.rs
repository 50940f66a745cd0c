//! The pick-and-pull action and how the simulator carries it out.
//!
//! An action is `[u, v, d, Δv, Δu, Δd] ∈ [-1, 1]^6`:
//! - `(u, v)`: the pick pixel in normalised image coordinates (`-1` = left/top edge, `+1` =
//!   right/bottom edge);
//! - `d`: how far below the visible surface at `(u, v)` the gripper reaches, from `0` (`d = -1`)
//!   to [`PullParams::reach`] (`d = +1`); it lets a gripper take a lower layer of folded cloth;
//! - `(Δu, Δv)`: the pull, in image directions, scaled by γ ([`PullParams::gamma`]) to metres on
//!   the table: `place = pick + γ·(Δu·right + Δv·down)` where `right`/`down` are the image axes
//!   on the table plane;
//!   The place point is clamped to the square workspace `|x|, |y| ≤`
//!   [`PullParams::workspace_half`] inside the walls (`info["place"]` shows where it went);
//! - `Δd`: the lift height of the path, from [`PullParams::lift_min`] (`Δd = -1`, a drag) to
//!   [`PullParams::lift_max`] (`Δd = +1`).
//!
//! Execution: the pick point is `deproject(u, v, depth(u, v) + reach·(d+1)/2)` through the same
//! [`Camera`] the real robot uses. If the pick pixel is not on the object mask, or no vertex lies
//! within [`PullParams::grasp_radius`] of the pick point, nothing is grasped, no physics step is
//! taken and the outcome says so. Otherwise a massless gripper point grasps the nearest vertex
//! (a `connect` constraint), rises by the lift height, travels at that height to above the
//! midpoint of pick and place (or rises while it travels there: [`PullParams::path`]),
//! descends on a straight line to the place point at the height it grasped at, and releases;
//! it moves in straight segments at [`PullParams::speed`], one position update per physics
//! step. After the release the scene settles: physics steps run until every vertex is slower
//! than [`PullParams::settle_speed`] (checked every [`PullParams::settle_check_every`] steps),
//! at least [`PullParams::settle_min_steps`] and at most [`PullParams::settle_max_steps`], at
//! [`PullParams::settle_timestep`] where one is set (the same durations in fewer steps).

use serde::{Deserialize, Serialize};

use crate::camera::{Camera, Vec3};
use crate::error::{EnvError, Result};
use crate::obs::Observation;
use crate::physics::Physics;
use crate::physics_profile::Phase;
use crate::scenes::{PullParams, PullPath, SettleMeasure, steps_lasting};

/// Names of the six action components, in order.
pub const COMPONENTS: [&str; 6] = ["u", "v", "d", "dv", "du", "dd"];

/// A pick-and-pull action `[u, v, d, Δv, Δu, Δd] ∈ [-1, 1]^6` (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PickPull(pub [f32; 6]);

impl PickPull {
    /// Builds an action from its named components.
    pub fn new(u: f32, v: f32, d: f32, dv: f32, du: f32, dd: f32) -> Self {
        Self([u, v, d, dv, du, dd])
    }

    /// Builds an action from a slice of six values, checking the length and every value.
    pub fn from_slice(values: &[f32]) -> Result<Self> {
        let arr: [f32; 6] = values.try_into().map_err(|_| EnvError::ActionLength {
            got: values.len(),
            expected: 6,
        })?;
        let a = Self(arr);
        a.validate()?;
        Ok(a)
    }

    /// Checks that every component is finite and in `[-1, 1]`.
    pub fn validate(&self) -> Result<()> {
        for (index, (&value, name)) in self.0.iter().zip(COMPONENTS).enumerate() {
            let reason = if value.is_nan() {
                "NaN"
            } else if value.is_infinite() {
                "infinite"
            } else if !(-1.0..=1.0).contains(&value) {
                "out of range"
            } else {
                continue;
            };
            return Err(EnvError::InvalidAction {
                index,
                name,
                value,
                reason,
            });
        }
        Ok(())
    }

    /// Normalised pick column.
    pub fn u(&self) -> f32 {
        self.0[0]
    }
    /// Normalised pick row.
    pub fn v(&self) -> f32 {
        self.0[1]
    }
    /// Grasp depth below the surface.
    pub fn d(&self) -> f32 {
        self.0[2]
    }
    /// Pull along image rows.
    pub fn dv(&self) -> f32 {
        self.0[3]
    }
    /// Pull along image columns.
    pub fn du(&self) -> f32 {
        self.0[4]
    }
    /// Lift height of the path.
    pub fn dd(&self) -> f32 {
        self.0[5]
    }

    /// Normalised coordinates of the centre of pixel `(col, row)` of a `width`×`height` image:
    /// the inverse of the pick-pixel mapping.
    pub fn normalised_pixel(col: usize, row: usize, width: usize, height: usize) -> (f32, f32) {
        (
            ((col as f32 + 0.5) / width as f32) * 2.0 - 1.0,
            ((row as f32 + 0.5) / height as f32) * 2.0 - 1.0,
        )
    }
}

/// What happened when an action was carried out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PullOutcome {
    /// The vertex grasped, or `None` when the pick missed the object.
    pub grasped: Option<usize>,
    /// Why nothing was grasped, when nothing was.
    pub miss_reason: Option<String>,
    /// The pick point in world coordinates.
    pub pick: Vec3,
    /// The place point in world coordinates.
    pub place: Vec3,
    /// Physics steps taken.
    pub physics_steps: usize,
}

/// The pick point and place point of `action` given the observation it was chosen on.
pub fn targets(
    action: &PickPull,
    obs: &Observation,
    camera: &Camera,
    p: &PullParams,
) -> (Vec3, Vec3, (usize, usize)) {
    let (pu, pv) = camera.pixel_of_normalised(action.u(), action.v());
    let (col, row) = camera.pixel_index(pu, pv);
    let depth = f64::from(obs.depth[[row, col]]) + p.reach * (f64::from(action.d()) + 1.0) * 0.5;
    let pick = camera.deproject(pu, pv, depth);
    let (right, down) = (camera.image_right_on_table(), camera.image_down_on_table());
    let (du, dv) = (f64::from(action.du()), f64::from(action.dv()));
    let limit = p.workspace_half;
    let place = [
        (pick[0] + p.gamma * (du * right[0] + dv * down[0])).clamp(-limit, limit),
        (pick[1] + p.gamma * (du * right[1] + dv * down[1])).clamp(-limit, limit),
        pick[2],
    ];
    (pick, place, (col, row))
}

/// Carries out `action`, chosen on `obs` seen through `camera`, in `physics`.
pub fn execute(
    physics: &mut Physics,
    camera: &Camera,
    obs: &Observation,
    action: &PickPull,
) -> PullOutcome {
    let p = physics.spec().pull.clone();
    let (pick, place, (col, row)) = targets(action, obs, camera, &p);
    let miss = |reason: String| PullOutcome {
        grasped: None,
        miss_reason: Some(reason),
        pick,
        place,
        physics_steps: 0,
    };
    if obs.mask[[row, col]] == 0 {
        return miss(format!(
            "pick pixel (col {col}, row {row}) is not on the object"
        ));
    }
    let vertices = physics.vertices();
    let (nearest, dist) = vertices
        .iter()
        .enumerate()
        .map(|(i, q)| (i, dist(*q, pick)))
        .fold(
            (0, f64::INFINITY),
            |best, c| if c.1 < best.1 { c } else { best },
        );
    if dist > p.grasp_radius {
        return miss(format!(
            "no vertex within {:.3} m of the pick point (nearest {dist:.3} m)",
            p.grasp_radius
        ));
    }
    let start = physics.total_steps();
    let lift = p.lift_min + (p.lift_max - p.lift_min) * (f64::from(action.dd()) + 1.0) * 0.5;
    pull_vertex(physics, nearest, place, lift);
    PullOutcome {
        grasped: Some(nearest),
        miss_reason: None,
        pick,
        place,
        physics_steps: (physics.total_steps() - start) as usize,
    }
}

/// Grasps vertex `i`, lifts it by `lift`, carries it at that height to above the midpoint
/// between pick and place (or rises while it carries: [`PullParams::path`]), then descends on
/// a straight line to the place point at the height it was grasped at, releases it and lets
/// the scene settle. The descent during the second half
/// lays the held part down as it goes, so a fold does not drag the rest of the cloth along (a
/// path that stays high until above the place point pulls the cloth about 5 cm with it).
pub fn pull_vertex(physics: &mut Physics, i: usize, place: Vec3, lift: f64) {
    carry_vertex(physics, i, place, lift);
    physics.set_phase(Phase::Settle);
    let p = physics.spec().pull.clone();
    settle(physics, &p);
}

/// [`pull_vertex`] up to the release, without the settle: the scene is left moving.
pub fn carry_vertex(physics: &mut Physics, i: usize, place: Vec3, lift: f64) {
    let p = physics.spec().pull.clone();
    let grasp_at = physics.vertices()[i];
    physics.grasp(i);
    let up = [grasp_at[0], grasp_at[1], grasp_at[2] + lift];
    let mid = [
        (grasp_at[0] + place[0]) / 2.0,
        (grasp_at[1] + place[1]) / 2.0,
        grasp_at[2] + lift,
    ];
    let down = [place[0], place[1], grasp_at[2]];
    let mut at = grasp_at;
    let path = match p.path {
        PullPath::LiftThenCarry => vec![
            (Phase::Lift, up),
            (Phase::Carry, mid),
            (Phase::Descend, down),
        ],
        PullPath::RiseWhileCarrying => vec![(Phase::Carry, mid), (Phase::Descend, down)],
    };
    for (phase, target) in path {
        physics.set_phase(phase);
        move_gripper(physics, &mut at, target, p.speed);
    }
    physics.release();
}

/// Moves the gripper from `at` to `target` in a straight line at `speed`, one physics step per
/// position update.
fn move_gripper(physics: &mut Physics, at: &mut Vec3, target: Vec3, speed: f64) {
    let n = (dist(*at, target) / (speed * physics.spec().timestep))
        .ceil()
        .max(1.0) as usize;
    let from = *at;
    for k in 1..=n {
        let s = k as f64 / n as f64;
        physics.set_gripper([
            from[0] + s * (target[0] - from[0]),
            from[1] + s * (target[1] - from[1]),
            from[2] + s * (target[2] - from[2]),
        ]);
        physics.step(1);
    }
    physics.sync();
    *at = target;
}

/// Runs the settle rule described in the module docs.
pub fn settle(physics: &mut Physics, p: &PullParams) {
    let scene_dt = physics.spec().timestep;
    let dt = p.settle_timestep.unwrap_or(scene_dt);
    // the rule's step counts are at the scene's timestep: the same durations at `dt`
    let at_dt = |n: usize| steps_lasting(n, scene_dt, dt);
    let (min_steps, max_steps, every) = (
        at_dt(p.settle_min_steps),
        at_dt(p.settle_max_steps),
        at_dt(p.settle_check_every.max(1)),
    );
    physics.set_timestep(dt);
    physics.step(min_steps);
    let mut done = min_steps;
    let speed = |physics: &Physics| match p.settle_measure {
        SettleMeasure::FastestVertex => physics.max_vertex_speed(),
        SettleMeasure::MeanVertex => physics.mean_vertex_speed(),
        SettleMeasure::NthFastest(n) => physics.nth_fastest_vertex_speed(n),
    };
    while done < max_steps && speed(physics) > p.settle_speed {
        let n = every.min(max_steps - done);
        physics.step(n);
        done += n;
    }
    physics.set_timestep(scene_dt);
    physics.sync();
}

fn dist(a: Vec3, b: Vec3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validate_names_the_bad_component() {
        let err = PickPull::new(0.0, 0.0, 0.0, f32::NAN, 0.0, 0.0)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("component 3 ('dv')") && err.contains("NaN") && err.contains("[-1, 1]"),
            "{err}"
        );
        let err = PickPull::new(0.0, 1.5, 0.0, 0.0, 0.0, 0.0)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(err.contains("'v'") && err.contains("out of range"), "{err}");
        let err = PickPull::new(0.0, 0.0, f32::INFINITY, 0.0, 0.0, 0.0)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(err.contains("infinite"), "{err}");
        assert!(
            PickPull::from_slice(&[0.0; 5])
                .unwrap_err()
                .to_string()
                .contains("5 components")
        );
        assert!(
            PickPull::new(-1.0, 1.0, 0.0, 0.0, 0.0, 0.0)
                .validate()
                .is_ok()
        );
    }

    #[test]
    fn normalised_pixel_round_trips_through_the_camera() {
        let cam = Camera::top_down(0.5, 45.0, 64, 64);
        for (col, row) in [(0, 0), (63, 0), (10, 40), (63, 63)] {
            let (u, v) = PickPull::normalised_pixel(col, row, 64, 64);
            let (pu, pv) = cam.pixel_of_normalised(u, v);
            assert_eq!(cam.pixel_index(pu, pv), (col, row));
        }
    }
}
