//! End to end over loopback DDS: the simulated robot cell serves the topic contract in a
//! thread, `RealEnv` runs a short cloth episode through it, and
//! - each observation's mask matches the direct simulator's (same seed, same actions) within
//!   [`MASK_IOU_TOLERANCE`];
//! - an unsafe action is refused and nothing is published;
//! - the episode's bag reads back in Rust and in Python `rosbags`, and replays through
//!   `BagReplayEnv` to the same observations.

use std::path::PathBuf;
use std::process::Command;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use drape_envs::metrics::iou;
use drape_envs::scenes::SceneKind;
use drape_envs::{Env, EnvConfig, EnvError, GoalEnv, Observation, PickPull, make};
use drape_sim2real::RealError;
use drape_sim2real::bag::read_topic;
use drape_sim2real::bag_replay::BagReplayEnv;
use drape_sim2real::config::RealConfig;
use drape_sim2real::msgs::{
    EpisodeEvent, GripperCommand, Image, MotionEnd, PoseStamped, RobotStatus,
};
use drape_sim2real::perception::Segmentation;
use drape_sim2real::real_env::{RealEnv, RealEnvOptions};
use drape_sim2real::recorder::EPISODE_TOPIC;
use drape_sim2real::ros::{LinkOptions, RosLink, command_qos, drain};
use drape_sim2real::sim_robot::{ServeReport, SimRobot, SimRobotOptions};

const CONFIG: &str = include_str!("../config/sim.toml");
const ROPE_CONFIG: &str = include_str!("../config/sim_rope.toml");
const ENV_ID: &str = "drape/SmoothCloth-v0";
const SEED: u64 = 3;

/// Smallest mask IoU between `RealEnv`'s observation (perception of the simulated cell's
/// 640×480 frames) and the direct simulator's, at reset and after each action. The cell plays
/// each motion on its own simulated clock, so the numbers are the same on every run on one
/// kind of CPU, idle or busy: measured 1.000, 0.897, 0.867 (see the test's output,
/// `e2e: mask IoU ...`). What remains is the arm's path (approach, lift, carry at height,
/// descend) differing from the simulator's (lift, diagonal descent), and perception (IoU ≥ 0.9
/// on still frames, tests/perception.rs); the bound leaves room for another CPU's rounding.
const MASK_IOU_TOLERANCE: f64 = 0.85;

/// The same for the rope, at reset and after one pull: measured 0.959, 0.785 (a thin mask: a
/// shift of a pixel costs much more IoU than on the cloth).
const ROPE_MASK_IOU_TOLERANCE: f64 = 0.75;

/// A domain per test process (DDS domains go up to 232 with the default ports).
fn domain() -> u16 {
    (std::process::id() % 200) as u16 + 15
}

fn link(name: &str) -> LinkOptions {
    LinkOptions {
        domain_id: domain(),
        loopback_only: true,
        node_name: name.into(),
    }
}

/// A pick on a mask pixel whose `(2 reach + 1)²` neighbourhood is object in both masks, the one
/// farthest from the mask's centre (a corner or an edge of the cloth, an end of the rope), pulled
/// `scale` outward from the centre.
fn scripted_action(a: &Observation, b: &Observation, reach: usize, scale: f32) -> PickPull {
    let n = a.mask.nrows();
    let inside = |r: usize, c: usize| {
        (r.saturating_sub(reach)..=(r + reach).min(n - 1)).all(|rr| {
            (c.saturating_sub(reach)..=(c + reach).min(n - 1))
                .all(|cc| a.mask[[rr, cc]] != 0 && b.mask[[rr, cc]] != 0)
        })
    };
    let (mut sr, mut sc, mut k) = (0.0, 0.0, 0.0);
    for ((r, c), &m) in a.mask.indexed_iter() {
        if m != 0 {
            sr += r as f64;
            sc += c as f64;
            k += 1.0;
        }
    }
    let (cr, cc) = (sr / k, sc / k);
    let (r, c) = (0..n)
        .flat_map(|r| (0..n).map(move |c| (r, c)))
        .filter(|&(r, c)| inside(r, c))
        .max_by(|&(r1, c1), &(r2, c2)| {
            let d = |r: usize, c: usize| (r as f64 - cr).powi(2) + (c as f64 - cc).powi(2);
            d(r1, c1).total_cmp(&d(r2, c2))
        })
        .expect("the cloth is seen");
    let (u, v) = PickPull::normalised_pixel(c, r, n, n);
    let len = ((r as f64 - cr).powi(2) + (c as f64 - cc).powi(2))
        .sqrt()
        .max(1e-9);
    let dv = (scale as f64 * (r as f64 - cr) / len) as f32;
    let du = (scale as f64 * (c as f64 - cc) / len) as f32;
    PickPull::new(u, v, -1.0, dv, du, -0.5)
}

fn python_counts(bag: &PathBuf) -> serde_json::Value {
    let python = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python");
    assert!(
        python.exists(),
        "no project venv at {}: run `bash scripts/setup.sh`",
        python.display()
    );
    let script = r#"
import sys, json
from pathlib import Path
from rosbags.highlevel import AnyReader
out = {'count': {}, 'types': {}}
with AnyReader([Path(sys.argv[1])]) as reader:
    for conn, t, raw in reader.messages():
        m = reader.deserialize(raw, conn.msgtype)
        out['count'][conn.topic] = out['count'].get(conn.topic, 0) + 1
        out['types'][conn.topic] = conn.msgtype
        if conn.msgtype == 'drape_msgs/msg/EpisodeEvent':
            out.setdefault('events', []).append([m.event, int(m.step), [float(x) for x in m.action]])
        if conn.msgtype == 'drape_msgs/msg/RobotStatus' and m.motion > 0 and m.targets > 0:
            out['last_status'] = [int(m.motion), int(m.targets), bool(m.grasped)]
print(json.dumps(out))
"#;
    let out = Command::new(&python)
        .arg("-c")
        .arg(script)
        .arg(bag)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "rosbags failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The simulated cell of `env_id` serving in a thread until `stop` (at most 300 s).
fn spawn_robot(
    config: &RealConfig,
    env_id: &str,
    link: LinkOptions,
    stop: &Arc<AtomicBool>,
) -> std::thread::JoinHandle<drape_sim2real::Result<ServeReport>> {
    let (config, stop, env_id) = (config.clone(), stop.clone(), env_id.to_string());
    std::thread::spawn(move || {
        let robot = SimRobot::new(
            &config,
            SimRobotOptions {
                env_id,
                seed: SEED,
                domain_randomization: false,
                width: 640,
                height: 480,
                frame_period: Duration::from_millis(500),
                run_for: Duration::from_secs(300),
                link,
            },
        )?;
        robot.serve(&stop)
    })
}

#[test]
fn a_real_env_episode_on_the_simulated_cell_matches_the_simulator() {
    // a 10 cm ceiling, below the top of the lift range (12 cm), so a high pull is unsafe
    let low_ceiling = CONFIG.replace("max = [0.80, 0.35, 0.20]", "max = [0.80, 0.35, 0.10]");
    let config = RealConfig::from_toml(&low_ceiling).unwrap();
    assert_eq!(config.workspace.max[2], 0.10);
    let stop = Arc::new(AtomicBool::new(false));
    let robot = spawn_robot(&config, ENV_ID, link("e2e_sim_robot"), &stop);
    let bag_dir = std::env::temp_dir().join(format!("drape-e2e-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&bag_dir);
    let mut direct = make(ENV_ID, &EnvConfig::default()).unwrap();
    let (sim_obs, _) = direct.reset(Some(SEED)).unwrap();
    let mut env = RealEnv::new(
        config.clone(),
        RealEnvOptions {
            link: link("e2e_agent"),
            scene: SceneKind::Cloth,
            bag_dir: bag_dir.clone(),
            goal: direct.goal().cloned(),
            segmentation: Segmentation::default(),
            stop: None,
            refuse_unsafe: false,
        },
    )
    .unwrap();
    // a listener on the command topics, to see that an unsafe action sends nothing
    let mut listener = RosLink::new(&link("e2e_listener")).unwrap();
    let t = &config.topics;
    let heard_targets = listener
        .subscription::<PoseStamped>(&t.ee_target, command_qos(4096))
        .unwrap();
    let heard_grippers = listener
        .subscription::<GripperCommand>(&t.gripper, command_qos(64))
        .unwrap();

    let start = Instant::now();
    let (mut real_obs, info) = env.reset(None).unwrap();
    let reset_s = start.elapsed().as_secs_f64();
    let mut ious = vec![iou(&real_obs.mask, &sim_obs.mask)];
    eprintln!("e2e: reset in {reset_s:.1} s, info {info:?}");
    let mut sim_obs = sim_obs;
    let mut actions = Vec::new();
    let mut step_s = Vec::new();
    for k in 0..2 {
        let action = scripted_action(&sim_obs, &real_obs, 1, 0.5);
        let t0 = Instant::now();
        let real = env.step(&action).unwrap();
        step_s.push(t0.elapsed().as_secs_f64());
        let sim = direct.step(&action).unwrap();
        eprintln!(
            "e2e: step {k} {:?}: real grasped {} (info {:?}), sim grasped {}",
            action.0, real.info["grasped"], real.info, sim.info["grasped"]
        );
        assert_eq!(
            real.info["grasped"], true,
            "the simulated arm grasped the cloth"
        );
        assert_eq!(sim.info["grasped"], true);
        assert!(real.reward > 0.0 && real.info.contains_key("iou"));
        ious.push(iou(&real.obs.mask, &sim.obs.mask));
        real_obs = real.obs;
        sim_obs = sim.obs;
        actions.push(action);
    }
    eprintln!(
        "e2e: mask IoU RealEnv vs simulator {ious:.3?} (tolerance {MASK_IOU_TOLERANCE}); step wall times {step_s:.1?} s"
    );
    for (k, s) in ious.iter().enumerate() {
        assert!(*s >= MASK_IOU_TOLERANCE, "observation {k}: mask IoU {s:.3}");
    }

    // an unsafe action: lifted to the top of its range it passes the 10 cm ceiling
    std::thread::sleep(Duration::from_millis(300));
    // positive control: the same listener, on the same domain and QoS, heard the legitimate
    // commands of the two pulls, so its silence below means nothing was sent
    let legit_targets = drain(&heard_targets, &t.ee_target).unwrap();
    let legit_grippers = drain(&heard_grippers, &t.gripper).unwrap();
    assert!(
        !legit_targets.is_empty() && !legit_grippers.is_empty(),
        "the listener heard {} targets and {} gripper commands of the two pulls: it cannot vouch for silence",
        legit_targets.len(),
        legit_grippers.len()
    );
    let unsafe_action = PickPull::new(actions[0].0[0], actions[0].0[1], -1.0, 0.0, 0.0, 1.0);
    let e = env.step(&unsafe_action).unwrap_err();
    let EnvError::Backend(source) = &e else {
        panic!("not a backend error: {e}")
    };
    let real_error = source.downcast_ref::<RealError>().expect("a RealError");
    assert!(
        matches!(real_error, RealError::Unsafe { .. }),
        "{real_error}"
    );
    assert!(e.to_string().contains("nothing was sent"), "{e}");
    std::thread::sleep(Duration::from_millis(500));
    assert!(drain(&heard_targets, &t.ee_target).unwrap().is_empty());
    assert!(drain(&heard_grippers, &t.gripper).unwrap().is_empty());

    let bag = env
        .finish_episode()
        .unwrap()
        .expect("an episode was recorded");
    stop.store(true, Ordering::Relaxed);
    let report = robot.join().unwrap().unwrap();
    assert_eq!(report.motions, 2, "{report:?}");
    assert_eq!(report.grasps, 2, "{report:?}");

    // the bag, read by drape
    let events = read_topic::<EpisodeEvent>(&bag, EPISODE_TOPIC).unwrap();
    assert_eq!(events.len(), 3);
    assert_eq!(events[1].1.action, actions[0].0);
    let targets = read_topic::<PoseStamped>(&bag, &t.ee_target).unwrap();
    let ends = read_topic::<MotionEnd>(&bag, &t.motion).unwrap();
    assert_eq!(ends.len(), 2);
    assert_eq!(
        targets.len(),
        ends.iter().map(|(_, e)| e.targets as usize).sum::<usize>(),
        "every target published is recorded"
    );
    assert_eq!(
        read_topic::<GripperCommand>(&bag, &t.gripper)
            .unwrap()
            .len(),
        6
    );
    let statuses = read_topic::<RobotStatus>(&bag, &t.status).unwrap();
    assert!(
        statuses
            .iter()
            .any(|(_, s)| s.motion == 2 && s.targets == ends[1].1.targets)
    );
    let colors = read_topic::<Image>(&bag, &t.color).unwrap();
    assert!(colors.len() >= 3 && colors[0].1.width == 640);

    // ... and by Python rosbags
    let py = python_counts(&bag);
    eprintln!("e2e: rosbags read {}", py["count"]);
    assert_eq!(py["count"][EPISODE_TOPIC], 3);
    assert_eq!(
        py["count"][&t.ee_target].as_u64().unwrap() as usize,
        targets.len()
    );
    assert_eq!(
        py["count"][&t.color].as_u64().unwrap() as usize,
        colors.len()
    );
    assert_eq!(py["types"][&t.status], "drape_msgs/msg/RobotStatus");
    assert_eq!(py["events"][2][0], "step");
    assert_eq!(
        py["events"][2][2][4].as_f64().unwrap() as f32,
        actions[1].0[4]
    );
    assert_eq!(py["last_status"][0], 2);

    // replayed offline through the same perception
    let mut replay = BagReplayEnv::open(&bag, &config, &Segmentation::default(), None).unwrap();
    assert_eq!(replay.recorded_actions(), &actions[..]);
    let (first, _) = replay.reset(None).unwrap();
    let mut replayed = vec![first];
    for a in &actions {
        replayed.push(replay.step(a).unwrap().obs);
    }
    assert_eq!(
        &replayed[2], &real_obs,
        "the replay recomputes the live observation"
    );
    let e = replay.step(&actions[0]).unwrap_err();
    assert!(e.to_string().contains("last step"), "{e}");
    let mut replay = BagReplayEnv::open(&bag, &config, &Segmentation::default(), None).unwrap();
    replay.reset(None).unwrap();
    let e = replay.step(&actions[1]).unwrap_err().to_string();
    assert!(e.contains("recorded with action"), "{e}");
    std::fs::remove_dir_all(&bag_dir).unwrap();
}

#[test]
fn a_missing_robot_is_a_timeout_naming_the_topic() {
    let mut config = RealConfig::from_toml(CONFIG).unwrap();
    config.timeouts.image = 0.3;
    config.timeouts.motion_slack = 0.2;
    let bag_dir = std::env::temp_dir().join(format!("drape-e2e-lonely-{}", std::process::id()));
    let mut env = RealEnv::new(
        config,
        RealEnvOptions {
            link: LinkOptions {
                domain_id: domain() + 1,
                loopback_only: true,
                node_name: "e2e_lonely".into(),
            },
            scene: SceneKind::Cloth,
            bag_dir: bag_dir.clone(),
            goal: None,
            segmentation: Segmentation::default(),
            stop: None,
            refuse_unsafe: false,
        },
    )
    .unwrap();
    let start = Instant::now();
    let e = env.reset(None).unwrap_err().to_string();
    assert!(
        start.elapsed() < Duration::from_secs(3),
        "the wait is bounded"
    );
    assert!(
        e.contains("/drape/robot_status") && e.contains("0.5 s"),
        "{e}"
    );
    let e = env
        .step(&PickPull::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
        .unwrap_err();
    assert!(e.to_string().contains("reset"), "{e}");
    drop(env);
    let _ = std::fs::remove_dir_all(&bag_dir);
}

#[test]
fn the_rope_cell_observes_and_pulls_like_the_simulator() {
    let config = RealConfig::from_toml(ROPE_CONFIG).unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    let rope_link = |name: &str| LinkOptions {
        domain_id: domain() + 2,
        ..link(name)
    };
    let robot = spawn_robot(
        &config,
        "drape/FlattenRope-v0",
        rope_link("e2e_rope_robot"),
        &stop,
    );
    let bag_dir = std::env::temp_dir().join(format!("drape-e2e-rope-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&bag_dir);
    let mut direct = make("drape/FlattenRope-v0", &EnvConfig::default()).unwrap();
    let (sim_obs, _) = direct.reset(Some(SEED)).unwrap();
    let mut env = RealEnv::new(
        config,
        RealEnvOptions {
            link: rope_link("e2e_rope_agent"),
            scene: SceneKind::Rope,
            bag_dir: bag_dir.clone(),
            goal: direct.goal().cloned(),
            segmentation: Segmentation::default(),
            stop: None,
            refuse_unsafe: false,
        },
    )
    .unwrap();
    let (real_obs, info) = env.reset(None).unwrap();
    eprintln!("e2e rope: camera_t_tag {}", info["camera_t_tag"]);
    let mut ious = vec![iou(&real_obs.mask, &sim_obs.mask)];
    let action = scripted_action(&sim_obs, &real_obs, 0, 1.0);
    let real = env.step(&action).unwrap();
    let sim = direct.step(&action).unwrap();
    assert_eq!(real.info["grasped"], true, "{:?}", real.info);
    assert_eq!(sim.info["grasped"], true);
    ious.push(iou(&real.obs.mask, &sim.obs.mask));
    eprintln!(
        "e2e rope: mask IoU RealEnv vs simulator {ious:.3?} (tolerance {ROPE_MASK_IOU_TOLERANCE})"
    );
    for (k, s) in ious.iter().enumerate() {
        assert!(
            *s >= ROPE_MASK_IOU_TOLERANCE,
            "observation {k}: mask IoU {s:.3}"
        );
    }
    env.finish_episode().unwrap();
    stop.store(true, Ordering::Relaxed);
    assert_eq!(robot.join().unwrap().unwrap().motions, 1);
    std::fs::remove_dir_all(&bag_dir).unwrap();
}
