//! What several of this crate's tests share.

use drape_sim2real::config::RealConfig;
use drape_sim2real::motion::{Trajectory, pick_and_place};
use drape_sim2real::safety::Envelope;
use drape_sim2real::sim_robot::SimRobot;

/// The pick-and-place from the gripper's position now of the cloth vertex farthest from the
/// cloth's centre, pulled 8 cm outward (lifted 4 cm).
pub fn corner_pull(config: &RealConfig, robot: &mut SimRobot) -> Trajectory {
    let vertices = robot.vertices_in_base();
    let n = vertices.len() as f64;
    let centre = [0, 1].map(|k| vertices.iter().map(|v| v[k]).sum::<f64>() / n);
    let d = |v: &[f64; 3]| (v[0] - centre[0]).powi(2) + (v[1] - centre[1]).powi(2);
    let corner = *vertices
        .iter()
        .max_by(|a, b| d(a).total_cmp(&d(b)))
        .unwrap();
    let out = [corner[0] - centre[0], corner[1] - centre[1]];
    let len = (out[0] * out[0] + out[1] * out[1]).sqrt();
    let place = [
        corner[0] + 0.08 * out[0] / len,
        corner[1] + 0.08 * out[1] / len,
        corner[2],
    ];
    let home = robot.gripper_position();
    let envelope = Envelope::new(config.workspace);
    pick_and_place(
        home,
        corner,
        place,
        0.04,
        &config.motion,
        &config.gripper,
        &envelope,
    )
    .unwrap()
}
