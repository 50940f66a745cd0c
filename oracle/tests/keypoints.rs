//! Keypoint detection on rendered frames: detected cloth corners and rope endpoints lie within
//! 2 px of the projections of the true corner / end vertices on at least 95 % of the frames.

use drape_envs::scenes::cloth::{GRID, vertex};
use drape_envs::scenes::{Dynamics, SceneKind};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv};
use drape_oracle::keypoints::{FrameCorner, cloth_corners, rope_endpoints};
use rand::{Rng, SeedableRng};

const FRAMES: u64 = 40;
const TOLERANCE_PX: f64 = 2.0;

fn env(scene: SceneKind, start: Start) -> ManipulationEnv {
    let config = EnvConfig {
        domain_randomization: true,
        ..EnvConfig::default()
    };
    ManipulationEnv::new(TaskSpec::short(scene, start, Goal::Flat), config).unwrap()
}

#[test]
fn cloth_corners_are_found_within_two_pixels() {
    let mut env = env(SceneKind::Cloth, Start::Flat);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let corners = [
        vertex(0, 0),
        vertex(0, GRID - 1),
        vertex(GRID - 1, GRID - 1),
        vertex(GRID - 1, 0),
    ];
    let (mut hits, mut worst) = (0, 0.0f64);
    for seed in 0..FRAMES {
        // the flat cloth moved up to 3 cm and turned up to 25°, with randomised colours and light
        let shift = [rng.random_range(-0.03..0.03), rng.random_range(-0.03..0.03)];
        let turn = rng.random_range(-25.0f64..25.0).to_radians();
        let obs = env.reset_placed(seed, shift, turn).unwrap();
        let found = cloth_corners(&obs).expect("the cloth is in view");
        let v = env.vertices();
        let mut all = true;
        for c in FrameCorner::ALL {
            let (u, w, _) = env.camera().project(v[corners[c.index()]]).unwrap();
            let err = found[c.index()].distance_to(u, w);

            worst = worst.max(err);
            all &= err <= TOLERANCE_PX;
        }
        hits += usize::from(all);
    }
    let rate = hits as f64 / FRAMES as f64;
    eprintln!(
        "cloth corners: all 4 within {TOLERANCE_PX} px on {hits}/{FRAMES} frames ({:.0} %), worst error {worst:.2} px",
        rate * 100.0
    );
    assert!(
        rate >= 0.95,
        "corners within {TOLERANCE_PX} px on only {:.0} % of frames",
        rate * 100.0
    );
}

/// Both endpoints' pixel error on `obs` (the better of the two pairings).
fn endpoint_error(env: &ManipulationEnv, obs: &drape_envs::Observation) -> f64 {
    let [a, b] = rope_endpoints(obs).expect("the rope is in view");
    let v = env.vertices();
    let (u0, v0, _) = env.camera().project(v[0]).unwrap();
    let (u1, v1, _) = env.camera().project(v[v.len() - 1]).unwrap();
    (a.distance_to(u0, v0).max(b.distance_to(u1, v1)))
        .min(a.distance_to(u1, v1).max(b.distance_to(u0, v0)))
}

/// Tally of endpoint errors.
#[derive(Default)]
struct Tally {
    frames: usize,
    hits: usize,
    worst: f64,
}

impl Tally {
    fn add(&mut self, err: f64) {
        self.frames += 1;
        self.hits += usize::from(err <= TOLERANCE_PX);
        self.worst = self.worst.max(err);
    }
    fn rate(&self) -> f64 {
        self.hits as f64 / self.frames.max(1) as f64
    }
    fn line(&self) -> String {
        format!(
            "{}/{} frames ({:.0} %), worst {:.2} px",
            self.hits,
            self.frames,
            self.rate() * 100.0,
            self.worst
        )
    }
}

/// Whether both rope ends show as ends in the image: at least 3 px inside it, and clear of the
/// rest of the rope (an end lying on or against the rope merges with it in the mask).
fn ends_visible(env: &ManipulationEnv) -> bool {
    let v = env.vertices();
    let size = env.camera().width as f64;
    let n = v.len();
    [0, n - 1].iter().all(|&e| {
        let (u, w, _) = env.camera().project(v[e]).unwrap();
        let clear = (0..n)
            .filter(|&j| j.abs_diff(e) > 3)
            .all(|j| ((v[j][0] - v[e][0]).powi(2) + (v[j][1] - v[e][1]).powi(2)).sqrt() >= 0.025);
        clear && (3.0..size - 3.0).contains(&u) && (3.0..size - 3.0).contains(&w)
    })
}

#[test]
fn rope_endpoints_are_found_within_two_pixels() {
    // the frames the oracle works on: every recorded frame of 20 RopeUnloop demonstrations
    // (straight, bent, looped), replayed to know the truth, plus random ropes, all with both
    // ends visible as ends; frames where the rope crosses itself are counted apart
    let config = EnvConfig::default();
    let task = drape_envs::tasks::TrackingTask::RopeUnloop;
    let mut replay = drape_oracle::demo::demo_env(task, Dynamics::V0, &config).unwrap();
    let (mut plain, mut crossed, mut hidden) = (Tally::default(), Tally::default(), 0);
    let mut tally = |env: &ManipulationEnv, obs: &drape_envs::Observation| {
        if !ends_visible(env) {
            hidden += 1;
        } else if drape_oracle::check::crossings(&env.vertices()) > 0 {
            crossed.add(endpoint_error(env, obs));
        } else {
            plain.add(endpoint_error(env, obs));
        }
    };
    for seed in 0..20 {
        let demo = drape_oracle::generate(task, Dynamics::V0, seed, &config).unwrap();
        let mut obs = replay
            .reset_placed(seed, demo.meta.shift, demo.meta.turn)
            .unwrap();
        tally(&replay, &obs);
        for a in &demo.actions {
            obs = replay.step(&a.action).unwrap().obs;
            tally(&replay, &obs);
        }
    }
    let mut random = env(SceneKind::Rope, Start::Random);
    for seed in 0..FRAMES {
        let (obs, _) = random.reset(Some(seed)).unwrap();
        tally(&random, &obs);
    }
    eprintln!(
        "rope endpoints within {TOLERANCE_PX} px: {} without a self-crossing; {} with one; {hidden} frames with an end on the rope or out of view left out",
        plain.line(),
        crossed.line()
    );
    assert!(
        plain.rate() >= 0.95,
        "endpoints within {TOLERANCE_PX} px on only {}",
        plain.line()
    );
}
