//! Long random runs never diverge (slow: ignored by default, run by CI with `--ignored`).
//! `DRAPE_ROPE_ACTIONS` and `DRAPE_CLOTH_ACTIONS` set the number of actions (default 10,000).
//! Divergence is what the env reports (`info["diverged"]`), which includes MuJoCo's own
//! blow-up warnings; every run prints how many it saw before it asserts there were none.

use drape_envs::{Env, EnvConfig, Space, make};
use rand::{Rng, SeedableRng};

fn long_run(id: &str, var: &str) {
    let n: usize = std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let mut env = make(
        id,
        &EnvConfig {
            max_episode_steps: Some(usize::MAX),
            ..EnvConfig::default()
        },
    )
    .unwrap();
    let (mut obs, _) = env.reset(Some(0)).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let mut divergences = Vec::new();
    for t in 0..n {
        // mostly picks on the object, sometimes anywhere
        let a = if rng.random_bool(0.9) {
            drape_envs::PickPullSpace.sample_on_mask(&obs, &mut rng)
        } else {
            drape_envs::PickPullSpace.sample(&mut rng)
        };
        let step = env.step(&a).unwrap();
        if step.info["diverged"] == true {
            divergences.push(format!("action {t}: {}", step.info["divergence"]));
        }
        assert!(step.obs.depth.iter().all(|d| d.is_finite()));
        obs = step.obs;
        if t % 1000 == 999 {
            eprintln!("{id}: {} actions, {} divergences", t + 1, divergences.len());
        }
        if step.terminated {
            obs = env.reset(None).unwrap().0;
        }
    }
    eprintln!(
        "{id}: {n} random actions, {} divergences",
        divergences.len()
    );
    assert!(divergences.is_empty(), "{id}: {divergences:#?}");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn rope_survives_a_long_random_run() {
    long_run("drape/RandomRope-v0", "DRAPE_ROPE_ACTIONS");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn cloth_survives_a_long_random_run() {
    long_run("drape/RandomCloth-v0", "DRAPE_CLOTH_ACTIONS");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn v1_cloth_survives_a_long_random_run() {
    long_run("drape/RandomCloth-v1", "DRAPE_CLOTH_ACTIONS");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn v2_cloth_survives_a_long_random_run() {
    long_run("drape/RandomCloth-v2", "DRAPE_CLOTH_ACTIONS");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn v3_cloth_survives_a_long_random_run() {
    long_run("drape/RandomCloth-v3", "DRAPE_CLOTH_ACTIONS");
}

#[test]
#[ignore = "slow: run with --ignored"]
fn v4_cloth_survives_a_long_random_run() {
    long_run("drape/RandomCloth-v4", "DRAPE_CLOTH_ACTIONS");
}
