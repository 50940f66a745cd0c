//! Pick-and-place trajectories: limits respected, gripper synchronised with rest, unsafe plans
//! refused before anything is produced.

use drape_sim2real::RealError;
use drape_sim2real::config::RealConfig;
use drape_sim2real::motion::{Trajectory, pick_and_place};
use drape_sim2real::safety::Envelope;

fn config() -> RealConfig {
    RealConfig::from_toml(include_str!("../config/example.toml")).unwrap()
}

fn plan(pick: [f64; 3], place: [f64; 3]) -> Result<Trajectory, RealError> {
    let c = config();
    pick_and_place(
        [0.5, 0.0, 0.4],
        pick,
        place,
        0.05,
        &c.motion,
        &c.gripper,
        &Envelope::new(c.workspace),
    )
}

#[test]
fn speed_and_acceleration_stay_within_the_limits() {
    let c = config();
    let t = plan([0.45, 0.1, 0.01], [0.6, -0.15, 0.01]).unwrap();
    let s = &t.samples;
    let (mut vmax, mut amax) = (0.0f64, 0.0f64);
    for w in s.windows(2) {
        let dt = w[1].t - w[0].t;
        if dt <= 0.0 {
            continue;
        }
        let d: f64 = (0..3)
            .map(|k| (w[1].position[k] - w[0].position[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        vmax = vmax.max(d / dt);
    }
    for w in s.windows(3) {
        let (d1, d2) = (w[1].t - w[0].t, w[2].t - w[1].t);
        if d1 <= 1e-12 || d2 <= 1e-12 {
            continue;
        }
        let acc: f64 = (0..3)
            .map(|k| {
                let v1 = (w[1].position[k] - w[0].position[k]) / d1;
                let v2 = (w[2].position[k] - w[1].position[k]) / d2;
                ((v2 - v1) / (0.5 * (d1 + d2))).powi(2)
            })
            .sum::<f64>()
            .sqrt();
        amax = amax.max(acc);
    }
    assert!(vmax <= c.motion.max_speed * 1.001, "speed {vmax:.3} m/s");
    // corners between segments are taken at rest, so finite differences stay near the limit
    assert!(
        amax <= c.motion.max_accel * 1.05,
        "acceleration {amax:.3} m/s²"
    );
    assert!(
        vmax > 0.9 * c.motion.max_speed,
        "long transfers reach cruise speed"
    );
    // times increase and the stream rate is kept
    assert!(
        s.windows(2)
            .all(|w| w[1].t >= w[0].t && w[1].t - w[0].t <= 1.0 / c.motion.rate_hz + 1e-9)
    );
}

#[test]
fn the_gripper_acts_only_at_rest_on_the_grasp_and_release_poses() {
    let c = config();
    let (pick, place) = ([0.45, 0.1, 0.01], [0.6, -0.15, 0.01]);
    let t = plan(pick, place).unwrap();
    let commands: Vec<_> = t
        .samples
        .iter()
        .enumerate()
        .filter(|(_, s)| s.gripper.is_some())
        .collect();
    assert_eq!(
        commands.len(),
        3,
        "open at the start, close at the grasp, open at the place"
    );
    let (i, close) = commands[1];
    assert_eq!(close.position, pick);
    assert_eq!(close.gripper.unwrap().width, c.gripper.grasp_width);
    // the arm has arrived: the previous sample is already at the pick point ...
    assert_eq!(t.samples[i - 1].position, pick);
    // ... and holds still for the dwell before lifting
    let hold = t.samples[i..]
        .iter()
        .take_while(|s| s.position == pick)
        .last()
        .unwrap();
    assert!(hold.t - close.t >= c.motion.gripper_dwell - 1e-9);
    let (_, release) = commands[2];
    assert_eq!(release.position, place);
    assert_eq!(release.gripper.unwrap().width, c.gripper.open_width);
    let names: Vec<_> = t.waypoints.iter().map(|w| w.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "start", "approach", "grasp", "lift", "transfer", "place", "retreat", "park"
        ]
    );
    // the arm ends the motion parked, out of the camera's crop
    let park = c.motion.park.expect("example.toml parks the arm");
    assert_eq!(t.samples.last().unwrap().position, park);
    let mut unparked = c.clone();
    unparked.motion.park = None;
    let t = pick_and_place(
        [0.5, 0.0, 0.4],
        pick,
        place,
        0.05,
        &unparked.motion,
        &unparked.gripper,
        &Envelope::new(unparked.workspace),
    )
    .unwrap();
    assert_eq!(t.waypoints.last().unwrap().name, "retreat");
}

#[test]
fn unsafe_targets_are_refused_before_anything_is_planned() {
    // below the table
    let e = plan([0.45, 0.1, -0.02], [0.6, 0.0, 0.01])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("below the table") && e.contains("nothing was sent"),
        "{e}"
    );
    // outside the box
    let e = plan([0.45, 0.1, 0.01], [0.95, 0.0, 0.01])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("x = 0.950") && e.contains("[0.250, 0.800]"),
        "{e}"
    );
    // not a number
    let e = plan([f64::NAN, 0.1, 0.01], [0.6, 0.0, 0.01])
        .unwrap_err()
        .to_string();
    assert!(e.contains("finite"), "{e}");
}
