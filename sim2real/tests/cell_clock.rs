//! The simulated cell's outcome does not depend on timing: one pick-and-place streamed over
//! loopback DDS by a sender that sleeps irregularly, bunches targets and sends every gripper
//! command *before* its target, to a cell serving beside CPU-burning threads, leaves exactly the
//! cloth that [`SimRobot::play`] leaves without ROS on an idle machine — the camera frame after
//! the motion is the same to the byte, colour and depth. (Discovery runs before the load: how
//! DDS discovery fares under load is the transport's question, not the cell's clock's.)

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use drape_sim2real::config::RealConfig;
use drape_sim2real::contract;
use drape_sim2real::motion::Trajectory;
use drape_sim2real::msgs::{GripperCommand, Header, Image, MotionEnd, PoseStamped, RobotStatus};
use drape_sim2real::real_env::{BASE_FRAME, ee_target};
use drape_sim2real::ros::{LinkOptions, RosLink, drain, now, publish};
use drape_sim2real::sim_camera::{color_image, depth_image};
use drape_sim2real::sim_robot::{SimRobot, SimRobotOptions};
use ros2_client::Publisher;

mod common;
use common::corner_pull;

const CONFIG: &str = include_str!("../config/sim.toml");
const ENV_ID: &str = "drape/SmoothCloth-v0";
const SEED: u64 = 3;

fn options(domain: u16) -> SimRobotOptions {
    SimRobotOptions {
        env_id: ENV_ID.into(),
        seed: SEED,
        domain_randomization: false,
        width: 640,
        height: 480,
        frame_period: Duration::from_millis(200),
        run_for: Duration::from_secs(300),
        link: link(domain, "clock_cell"),
    }
}

fn link(domain: u16, name: &str) -> LinkOptions {
    LinkOptions {
        domain_id: domain,
        loopback_only: true,
        node_name: name.into(),
    }
}

/// A small deterministic generator for the sender's irregular pauses.
fn jitter(state: &mut u64) -> Duration {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    // half the targets go at once (a bunch), the rest after 0-15 ms
    let r = (*state >> 33) % 32;
    Duration::from_millis(r.saturating_sub(16))
}

/// The agent's command writers.
struct Commands {
    targets: Publisher<PoseStamped>,
    grippers: Publisher<GripperCommand>,
    ends: Publisher<MotionEnd>,
}

impl Commands {
    fn new(link: &mut RosLink, config: &RealConfig) -> Self {
        let t = &config.topics;
        Self {
            targets: link
                .publisher(&t.ee_target, contract::EE_TARGET.qos)
                .unwrap(),
            grippers: link.publisher(&t.gripper, contract::GRIPPER.qos).unwrap(),
            ends: link.publisher(&t.motion, contract::MOTION.qos).unwrap(),
        }
    }
}

/// Streams `traj` as motion 1 the way a busy agent might: stamps are the due times the
/// contract asks for, but the sending is irregular and each gripper command goes first.
fn stream_irregularly(commands: &Commands, config: &RealConfig, traj: &Trajectory) {
    let t = &config.topics;
    let Commands {
        targets,
        grippers,
        ends,
    } = commands;
    let start = now();
    let mut state = 7u64;
    let mut places = Vec::new();
    for (k, s) in traj.samples.iter().enumerate() {
        std::thread::sleep(jitter(&mut state));
        if let Some(g) = s.gripper {
            let command = GripperCommand {
                position: g.width,
                max_effort: g.force,
            };
            publish(grippers, &t.gripper, command).unwrap();
            places.push(k as u32 + 1);
        }
        let target = ee_target(start.after_secs(s.t), s.position);
        publish(targets, &t.ee_target, target).unwrap();
    }
    let end = MotionEnd {
        header: Header {
            stamp: now(),
            frame_id: BASE_FRAME.into(),
        },
        motion: 1,
        targets: traj.samples.len() as u32,
        grippers: places,
    };
    publish(ends, &t.motion, end).unwrap();
}

#[test]
fn a_streamed_motion_under_load_leaves_the_cloth_the_direct_play_leaves_bit_for_bit() {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    let domain = (std::process::id() % 200) as u16 + 15;

    // the reference: the trajectory played without ROS, nothing else running
    let mut direct = SimRobot::new(&config, options(domain)).unwrap();
    let traj = corner_pull(&config, &mut direct);
    direct.play(&traj, 0);
    let frame = direct.frame();
    let stamp = Default::default();
    let want_color = color_image(&frame, stamp, "camera").data;
    let want_depth = depth_image(&frame, config.depth_scale, stamp, "camera").data;
    let start_frame = SimRobot::new(&config, options(domain)).unwrap().frame();
    assert_ne!(
        color_image(&start_frame, stamp, "camera").data,
        want_color,
        "the pull changes the frame (else the comparison below proves nothing)"
    );

    // the same motion streamed to a serving cell
    let stop = Arc::new(AtomicBool::new(false));
    let cell = {
        let (config, stop) = (config.clone(), stop.clone());
        std::thread::spawn(move || {
            SimRobot::new(&config, options(domain))
                .unwrap()
                .serve(&stop)
        })
    };
    let mut agent = RosLink::new(&link(domain, "clock_agent")).unwrap();
    let t = &config.topics;
    let status = agent
        .subscription::<RobotStatus>(&t.status, contract::STATUS.qos)
        .unwrap();
    let color = agent
        .subscription::<Image>(&t.color, contract::COLOR.qos)
        .unwrap();
    let depth = agent
        .subscription::<Image>(&t.depth, contract::DEPTH.qos)
        .unwrap();
    let commands = Commands::new(&mut agent, &config);
    // discovery runs on an idle machine (the cell is heard, and the command writers have had
    // time to match): the load is on the motion's streaming and playing, which is what the
    // cell's clock must be immune to
    let heard = Instant::now();
    while drain(&status, &t.status).unwrap().is_empty() {
        assert!(
            heard.elapsed() < Duration::from_secs(60),
            "no status from the cell within 60 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    eprintln!(
        "cell clock: cell heard after {:.1} s",
        heard.elapsed().as_secs_f64()
    );
    std::thread::sleep(Duration::from_secs(2));
    // two CPU-burning siblings on the 2 cores while the motion streams and plays
    let burners: Vec<_> = (0..2)
        .map(|_| {
            let stop = stop.clone();
            std::thread::spawn(move || {
                let mut x = 1u64;
                while !stop.load(Ordering::Relaxed) {
                    x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(7));
                }
            })
        })
        .collect();
    stream_irregularly(&commands, &config, &traj);

    // the done status of motion 1, then a frame pair stamped at or after it
    let deadline = Instant::now() + Duration::from_secs(240);
    let mut done = None;
    let (mut colors, mut depths) = (Vec::new(), Vec::new());
    let mut last_status = None;
    let frames = loop {
        assert!(
            Instant::now() < deadline,
            "no done status of motion 1 with frames after it within 240 s (last status {last_status:?}, {} colour frames)",
            colors.len()
        );
        if done.is_none() {
            let statuses = drain(&status, &t.status).unwrap();
            done = statuses.iter().find(|s| s.done && s.motion == 1).cloned();
            last_status = statuses.last().cloned().or(last_status);
        }
        colors.extend(drain(&color, &t.color).unwrap());
        depths.extend(drain(&depth, &t.depth).unwrap());
        if let Some(s) = &done {
            let after = |i: &&Image| i.header.stamp >= s.header.stamp;
            let c = colors.iter().find(after).cloned();
            let d = c
                .as_ref()
                .and_then(|c| depths.iter().find(|d| d.header.stamp == c.header.stamp));
            if let (Some(c), Some(d)) = (c.clone(), d) {
                break (s.clone(), c, d.clone());
            }
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    stop.store(true, Ordering::Relaxed);
    let report = cell.join().unwrap().unwrap();
    burners.into_iter().for_each(|b| b.join().unwrap());
    let (done, got_color, got_depth) = frames;
    eprintln!(
        "cell clock: {} targets, grasped {}, {} frames published",
        done.targets, done.grasped, report.frames
    );
    assert_eq!(done.targets as usize, traj.samples.len());
    assert!(done.grasped, "the cell grasped the corner");
    assert!(
        got_color.data == want_color,
        "the colour frame after the streamed motion differs from the direct play's in {} bytes",
        got_color
            .data
            .iter()
            .zip(&want_color)
            .filter(|(a, b)| a != b)
            .count()
    );
    assert!(got_depth.data == want_depth, "the depth frames differ");
}
