//! `drape robot run` end to end over loopback DDS, as a user runs it: `drape sim-robot` in one
#![cfg(feature = "robot")]
//! process, the agents in another.
//! - random, then mpc:8 with the shipped model play 3 actions each on the simulated cell from
//!   the same start (the cell lays it out again); each of mpc:8's observations
//!   (recomputed from the episode's bag) matches the direct simulator's after the same actions
//!   from the same start within [`MASK_IOU_BOUND`], and the record ranks next to `drape bench`'s
//!   in a sim-vs-real table;
//! - Ctrl-C stops between actions, leaving every record and bag readable, and the same command
//!   continues the run; a cell that dies mid-episode is a timeout naming the topic.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use drape_bench::TrialRecord;
use drape_bench::record::Backend;
use drape_envs::metrics::iou;
use drape_envs::{Env, EnvConfig, PickPull, make};
use drape_sim2real::bag::read_topic;
use drape_sim2real::bag_replay::BagReplayEnv;
use drape_sim2real::config::RealConfig;
use drape_sim2real::msgs::EpisodeEvent;
use drape_sim2real::perception::Segmentation;
use drape_sim2real::recorder::EPISODE_TOPIC;

/// Smallest mask IoU between the cell's observation (perception of the simulated 640×480
/// frames, recomputed from the bag) and the direct simulator's after the same actions from the
/// same start. As in sim2real/tests/e2e.rs: the arm's path (approach, lift, carry at height,
/// descend) differs from the simulator's pick-pull, and perception's IoU on still frames is
/// ≥ 0.9. The cell plays each motion on its own simulated clock, so a run gives the same
/// numbers every time on one kind of CPU: measured (printed as `robot run: mask IoU ...`)
/// 0.998, 0.998, 0.956, 0.956.
const MASK_IOU_BOUND: f64 = 0.9;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn drape() -> Command {
    Command::new(env!("CARGO_BIN_EXE_drape"))
}

/// A DDS domain per test. The tests of this file run at once (a cell and an agent process each:
/// four busy processes on a 2-core machine); full-size frames keep crossing under that load
/// (`sim2real/tests/dds_load.rs`), and the old failures ("no answer to the scene reset ...
/// within 40 s") were a signal that ended the agent's DDS event loop
/// (`sim2real/tests/ros_loopback.rs`).
fn domain(offset: u32) -> String {
    (std::process::id() % 100 * 2 + 15 + offset).to_string()
}

/// `drape sim-robot --scene cloth` on `domain` for at most 300 s, killed when dropped.
struct Cell(Child);

impl Cell {
    fn start(config: &Path, domain: &str) -> Self {
        let child = drape()
            .args(["sim-robot", "--scene", "cloth", "--seconds", "300"])
            .args(["--domain-id", domain, "--config"])
            .arg(config)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        Self(child)
    }
}

impl Drop for Cell {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Runs `command` to its end and asserts it succeeded, showing its stderr if not.
fn succeed(command: &mut Command) {
    let out = command.output().unwrap();
    assert!(
        out.status.success(),
        "{command:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn records(out: &Path) -> Vec<TrialRecord> {
    drape_bench::runner::read_records(&out.join("results.jsonl")).unwrap()
}

fn robot_run(config: &Path, domain: &str, agents: &str, trials: &str, out: &Path) -> Command {
    let mut c = drape();
    c.args(["robot", "run", "--cell"])
        .arg(config)
        .args([
            "--domain-id",
            domain,
            "--agents",
            agents,
            "--trials",
            trials,
        ])
        .args(["--actions", "3", "--models"])
        .arg(root().join("models"))
        .arg("--out")
        .arg(out);
    c
}

#[test]
fn mpc_on_the_simulated_cell_matches_the_simulator_and_ranks_next_to_it() {
    let config_path = root().join("sim2real/config/sim.toml");
    let config = RealConfig::from_toml(&std::fs::read_to_string(&config_path).unwrap()).unwrap();
    let d = domain(0);
    let _cell = Cell::start(&config_path, &d);
    let dir = std::env::temp_dir().join(format!("drape-robot-run-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (real_out, sim_out) = (dir.join("robot"), dir.join("sim"));
    let started = Instant::now();
    succeed(&mut robot_run(
        &config_path,
        &d,
        "random,mpc:8",
        "1",
        &real_out,
    ));
    let run_s = started.elapsed().as_secs_f64();
    let recs = records(&real_out);
    assert_eq!(recs.len(), 2, "one trial of each agent");
    // the cell laid out trial 0's start for each agent: the same start
    assert!(
        (recs[0].start_iou - recs[1].start_iou).abs() < 1e-9,
        "both agents' trial 0 start from the same scene: {} vs {}",
        recs[0].start_iou,
        recs[1].start_iou
    );
    let rec = recs.iter().find(|r| r.agent == "mpc:8").unwrap();
    assert_eq!(rec.backend, Backend::Real);
    assert_eq!(rec.task, "drape/SmoothCloth-v0");
    assert_eq!(rec.steps.len(), 3);
    let cell = rec.cell.as_ref().expect("a real trial names its cell");
    assert_eq!(cell.name, "sim");
    let bag = PathBuf::from(cell.bag.as_ref().expect("and its bag"));

    // the direct simulator from the same start, with the same actions
    let mut direct = make(&rec.task, &EnvConfig::default()).unwrap();
    let (start, _) = direct.reset(Some(rec.env_seed)).unwrap();
    let mut sim = vec![start];
    for s in &rec.steps {
        sim.push(direct.step(&PickPull(s.action)).unwrap().obs);
    }
    let mut replay = BagReplayEnv::open(&bag, &config, &Segmentation::default(), None).unwrap();
    let (first, _) = replay.reset(None).unwrap();
    let mut real = vec![first];
    for s in &rec.steps {
        real.push(replay.step(&PickPull(s.action)).unwrap().obs);
    }
    let ious: Vec<f64> = sim
        .iter()
        .zip(&real)
        .map(|(a, b)| iou(&a.mask, &b.mask))
        .collect();
    eprintln!("robot run: mask IoU to the direct simulator {ious:.3?}; 3 actions in {run_s:.0} s");
    for (k, v) in ious.iter().enumerate() {
        assert!(
            *v >= MASK_IOU_BOUND,
            "observation {k}: IoU {v:.3} < {MASK_IOU_BOUND}"
        );
    }
    assert!(
        (rec.start_iou - iou(&sim[0].mask, &direct.goal().unwrap().mask)).abs() < 0.1,
        "the goal is the task's"
    );

    // a goal captured from the cell: what lies on the table now, as the env observes it
    let goal_dir = dir.join("goal");
    succeed(
        drape()
            .args(["robot", "capture-goal", "--cell"])
            .arg(&config_path)
            .args(["--domain-id", &d, "--out"])
            .arg(&goal_dir),
    );
    let (goal, meta) = drape_sim2real::goal::load_goal(&goal_dir).unwrap();
    assert_eq!((meta.cell.as_str(), meta.image_size), ("sim", 64));
    assert_eq!(goal.mask_area(), meta.mask_area);
    let last = real.last().unwrap();
    assert!(
        iou(&goal.mask, &last.mask) > 0.9,
        "the captured goal is the scene the episode left"
    );

    // the same trial in the simulator, and both in one leaderboard
    let status = drape()
        // the simulated cell runs the v0 cloth, so its twin in the simulator does too
        .args([
            "bench",
            "--suite",
            "short",
            "--tasks",
            "SmoothCloth",
            "--dynamics",
            "v0",
        ])
        .args(["--agents", "mpc:8", "--trials", "1", "--max-actions", "3"])
        .args(["--workers", "1", "--gifs", "0", "--models"])
        .arg(root().join("models"))
        .arg("--out")
        .arg(&sim_out)
        .status()
        .unwrap();
    assert!(status.success());
    let sim_rec = &records(&sim_out)[0];
    assert_eq!(sim_rec.env_seed, rec.env_seed, "paired starts");
    assert!(
        (sim_rec.start_iou - rec.start_iou).abs() < 0.1,
        "the same start, seen by two cameras"
    );
    let board = dir.join("board");
    succeed(
        drape()
            .arg("leaderboard")
            .args([&sim_out, &real_out])
            .arg("--out")
            .arg(&board),
    );
    let md = std::fs::read_to_string(board.join("leaderboard.md")).unwrap();
    assert!(
        md.contains("## drape/SmoothCloth-v0 on the robot cell sim"),
        "{md}"
    );
    assert!(md.contains("## Sim vs real"), "{md}");
    let row = md
        .lines()
        .find(|l| l.starts_with("| drape/SmoothCloth-v0 | mpc:8 | sim |"))
        .unwrap_or_else(|| panic!("a sim-vs-real row for mpc:8: {md}"));
    assert!(row.contains("(n = 1)"), "{row}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Starts `command` in the background, its stderr kept for [`stderr_of`].
fn spawn_run(mut command: Command) -> Child {
    command
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Everything `child` wrote to its (piped) stderr, once it has ended.
fn stderr_of(child: &mut Child) -> String {
    let mut err = String::new();
    for line in BufReader::new(child.stderr.take().unwrap()).lines() {
        err.push_str(&line.unwrap());
        err.push('\n');
    }
    err
}

/// Waits until `out/results.jsonl` holds `n` records (at most `limit`), failing at once with
/// its stderr if `run` ends first.
fn wait_for_records(run: &mut Child, out: &Path, n: usize, limit: Duration) {
    let start = Instant::now();
    while records(out).len() < n {
        if let Some(status) = run.try_wait().unwrap() {
            panic!(
                "the run ended ({status}) with {} records: {}",
                records(out).len(),
                stderr_of(run)
            );
        }
        assert!(start.elapsed() < limit, "no {n} records within {limit:?}");
        std::thread::sleep(Duration::from_millis(200));
    }
}

/// Every episode bag under `out/bags` opens, and those with an episode in them replay their
/// recorded actions.
fn bags_read_back(out: &Path, config: &RealConfig) -> usize {
    let mut n = 0;
    for e in std::fs::read_dir(out.join("bags")).unwrap() {
        let bag = e.unwrap().path();
        let events = read_topic::<EpisodeEvent>(&bag, EPISODE_TOPIC)
            .unwrap_or_else(|e| panic!("{}: {e}", bag.display()));
        n += 1;
        if events.is_empty() {
            continue; // stopped before the cell showed its start
        }
        let mut replay = BagReplayEnv::open(&bag, config, &Segmentation::default(), None)
            .unwrap_or_else(|e| panic!("{}: {e}", bag.display()));
        replay.reset(None).unwrap();
        for a in replay.recorded_actions().to_vec() {
            replay.step(&a).unwrap();
        }
    }
    n
}

#[test]
fn ctrl_c_stops_between_actions_and_a_dead_cell_is_a_timeout_naming_its_topic() {
    // the simulated cell with short time limits, so a dead cell is noticed in seconds
    let text = std::fs::read_to_string(root().join("sim2real/config/sim.toml"))
        .unwrap()
        .replace("motion_slack = 90.0", "motion_slack = 30.0")
        .replace("image = 20.0", "image = 10.0");
    let dir = std::env::temp_dir().join(format!("drape-robot-stop-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let config_path = dir.join("fast.toml");
    std::fs::write(&config_path, &text).unwrap();
    let config = RealConfig::from_toml(&text).unwrap();
    let out = dir.join("run");
    let d = domain(1);
    let cell = Cell::start(&config_path, &d);

    // Ctrl-C once the first trial is on file: the run stops between actions, exit status 130
    let mut run = spawn_run(robot_run(&config_path, &d, "random", "3", &out));
    wait_for_records(&mut run, &out, 1, Duration::from_secs(240));
    let pid = run.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let status = run.wait().unwrap();
    let err = stderr_of(&mut run);
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("stopped on request"), "{err}");
    let kept = records(&out);
    assert!((1..3).contains(&kept.len()), "{} records", kept.len());
    assert!(bags_read_back(&out, &config) > kept.len() - 1);

    // the same command continues with the trials not on file
    let status = robot_run(&config_path, &d, "random", "3", &out)
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let all = records(&out);
    assert_eq!(all.len(), 3);
    let mut trials: Vec<usize> = all.iter().map(|r| r.trial).collect();
    trials.sort_unstable();
    assert_eq!(trials, [0, 1, 2]);
    assert_eq!(
        all[..kept.len()],
        kept[..],
        "records on file are left as they were"
    );

    // the cell dies during a run: a timeout that names the topic, nothing on file lost
    let mut run = spawn_run(robot_run(&config_path, &d, "random", "5", &out));
    wait_for_records(&mut run, &out, 4, Duration::from_secs(240));
    let before = std::fs::read(out.join("results.jsonl")).unwrap();
    drop(cell);
    let status = run.wait().unwrap();
    let err = stderr_of(&mut run);
    assert!(!status.success());
    // whichever wait the cell died in (a motion's status, a frame, a reset's answer), it names
    // the topic
    let t = &config.topics;
    let ready = t.scene_ready.as_deref().unwrap();
    assert!(
        err.contains("within")
            && [t.status.as_str(), t.color.as_str(), ready]
                .iter()
                .any(|topic| err.contains(topic)),
        "{err}"
    );
    let after = std::fs::read(out.join("results.jsonl")).unwrap();
    assert_eq!(
        after, before,
        "the records on file when the cell died are kept byte for byte, and the trial it died in is not added"
    );
    assert_eq!(
        records(&out).len(),
        4,
        "the trial the cell died in is not on file"
    );
    assert!(bags_read_back(&out, &config) >= 5);
    let _ = std::fs::remove_dir_all(&dir);
}
