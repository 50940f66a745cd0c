//! The Franka Panda in the simulated cell: it follows a pick-and-place within its limits and
//! grasps at its fingertips; the camera sees it over the cloth, and perception's robot removal
//! keeps the cloth's mask close to the arm-free frame's (measured here, bound in
//! [`REMOVAL_IOU_MEAN`]); parked, it is out of the crop.

use drape_envs::Observation;
use drape_envs::metrics::iou;
use drape_sim2real::camera_msgs;
use drape_sim2real::config::RealConfig;
use drape_sim2real::geometry::Intrinsics;
use drape_sim2real::msgs::Time;
use drape_sim2real::panda::{JOINTS, Panda, Q_MAX, Q_MIN, Q_READY};
use drape_sim2real::perception::{Segmentation, observe};
use drape_sim2real::ros::LinkOptions;
use drape_sim2real::sim_camera::{color_image, depth_image};
use drape_sim2real::sim_robot::{SimRobot, SimRobotOptions};
use opencv::core::Rect;

mod common;

const CONFIG: &str = include_str!("../config/sim.toml");

/// Smallest mean mask IoU, over the frames of a pick-and-place in which the arm is in the
/// crop, between perception of the frame with the arm and of the same instant without it.
/// Measured: see the output (`arm: robot removal ...`).
const REMOVAL_IOU_MEAN: f64 = 0.9;

fn mask(config: &RealConfig, robot: &SimRobot, native: &Observation) -> ndarray::Array2<u8> {
    let t = Time::default();
    let color = color_image(native, t, "camera");
    let depth = depth_image(native, config.depth_scale, t, "camera");
    let frame = camera_msgs::frame(&color, &depth, config.depth_scale).unwrap();
    let c = &config.crop;
    let crop = Rect::new(c.x as i32, c.y as i32, c.size as i32, c.size as i32);
    let k = Intrinsics::of_camera(robot.camera());
    let (obs, _) = observe(&frame, &k, &[], crop, 64, &Segmentation::default()).unwrap();
    obs.mask
}

/// Whether two native frames differ inside the crop (the arm is in view).
fn differ_in_crop(config: &RealConfig, a: &Observation, b: &Observation) -> bool {
    let c = &config.crop;
    let (x0, y0, n) = (c.x as usize, c.y as usize, c.size as usize);
    (y0..y0 + n).any(|r| (x0..x0 + n).any(|col| a.rgb[[r, col, 0]] != b.rgb[[r, col, 0]]))
}

/// Writes a native frame and the two masks as PPM/PGM (for looking at a failure).
fn dump(
    stem: &str,
    native: &Observation,
    with_arm: &ndarray::Array2<u8>,
    without: &ndarray::Array2<u8>,
) {
    let (h, w) = (native.height(), native.width());
    let mut ppm = format!("P6 {w} {h} 255\n").into_bytes();
    ppm.extend(native.rgb.iter());
    std::fs::write(format!("{stem}.ppm"), ppm).unwrap();
    let n = with_arm.nrows();
    let mut pgm = format!("P5 {} {n} 255\n", 2 * n).into_bytes();
    for r in 0..n {
        pgm.extend((0..n).map(|c| with_arm[[r, c]] * 255));
        pgm.extend((0..n).map(|c| without[[r, c]] * 255));
    }
    std::fs::write(format!("{stem}-masks.pgm"), pgm).unwrap();
}

#[test]
fn the_arm_moves_the_cloth_within_its_limits_and_perception_removes_it() {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    let mut robot = SimRobot::new(
        &config,
        SimRobotOptions {
            env_id: "drape/SmoothCloth-v0".into(),
            seed: 3,
            domain_randomization: false,
            width: 640,
            height: 480,
            frame_period: std::time::Duration::from_millis(500),
            run_for: std::time::Duration::from_secs(1),
            link: LinkOptions {
                domain_id: 0,
                loopback_only: true,
                node_name: "unused".into(),
            },
        },
    )
    .unwrap();
    let arm = robot.arm().expect("sim.toml has a Franka Panda").clone();
    let home = robot.gripper_position();
    assert!(
        arm.tcp()
            .iter()
            .zip(home)
            .all(|(a, b)| (a - b).abs() < 1e-3),
        "fingertips at home"
    );

    // pick the vertex farthest from the cloth's centre, pull it 8 cm outward
    let traj = common::corner_pull(&config, &mut robot);
    let points: Vec<[f64; 3]> = traj.samples.iter().map(|s| s.position).collect();
    Panda::check_path(&points, &Q_READY).expect("the arm reaches the whole path");
    let before = robot.vertices_in_base();
    let pairs = robot.play(&traj, 5);
    let arm_after = robot.arm().unwrap().clone();
    assert!((0..JOINTS).all(|i| (Q_MIN[i]..=Q_MAX[i]).contains(&arm_after.q[i])));
    let parked = robot.gripper_position();
    let park = config.motion.park.unwrap();
    assert!(
        parked.iter().zip(park).all(|(a, b)| (a - b).abs() < 5e-3),
        "parked at {parked:?}, not {park:?}"
    );
    // the grasp was at the fingertips: the corner vertex moved outward with the place
    let after = robot.vertices_in_base();
    let moved = before
        .iter()
        .zip(&after)
        .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
        .fold(0.0f64, f64::max);
    assert!(moved > 0.04, "the cloth moved {moved:.3} m");

    // robot removal on the frames with the arm in the crop
    let mut ious = Vec::new();
    for (k, (with_arm, without)) in pairs.iter().enumerate() {
        if differ_in_crop(&config, with_arm, without) {
            let (a, b) = (
                mask(&config, &robot, with_arm),
                mask(&config, &robot, without),
            );
            ious.push(iou(&a, &b));
            if let Ok(dir) = std::env::var("DRAPE_ARM_FRAMES") {
                dump(&format!("{dir}/frame{k:03}"), with_arm, &a, &b);
                dump(&format!("{dir}/bare{k:03}"), without, &a, &b);
            }
        }
    }
    eprintln!("arm: per-frame IoU {ious:.2?}");
    assert!(
        ious.len() >= 10,
        "the arm is in view over the cloth ({} frames)",
        ious.len()
    );
    let mean = ious.iter().sum::<f64>() / ious.len() as f64;
    let min = ious.iter().copied().fold(1.0, f64::min);
    eprintln!(
        "arm: robot removal over {} frames with the arm in the crop (of {}): mask IoU to the arm-free frame mean {mean:.3}, min {min:.3}",
        ious.len(),
        pairs.len()
    );
    assert!(mean >= REMOVAL_IOU_MEAN, "mean IoU {mean:.3}");
    // parked, the arm is out of the crop
    let (with_arm, without) = pairs.last().unwrap();
    assert!(
        !differ_in_crop(&config, with_arm, without),
        "parked beside the crop"
    );
}
