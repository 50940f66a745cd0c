//! End to end on the real environments: with a shipped model, latent MPC beats the random
//! policy and holding still on SmoothCloth over seeded trials, and the privileged
//! true-dynamics CEM beats both. The oracle agent completes a tracking task.

use std::path::PathBuf;

use drape_agents::control::{
    Agent, CemConfig, CfmLatent, EpisodeSeeds, MpcAgent, MpcConfig, OracleAgent, RandomAgent,
    TrueDynamicsCem, run_episode,
};
use drape_envs::{EnvConfig, make};

/// The dynamics the shipped cloth models were trained on (models/README.md).
const TASK: &str = "drape/SmoothCloth-v1";

/// A small true-dynamics search: 8 candidates × 2 rounds, one action.
const SMALL_CEM: CemConfig = CemConfig {
    population: 8,
    elites: 2,
    iterations: 2,
    horizon: 1,
};

fn model_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../models")
        .join(name)
}

/// Mean start and final IoU of `agent` over `seeds`, each episode cut to `actions` actions.
fn mean_start_and_final_iou(agent: &mut dyn Agent, seeds: &[u64], actions: usize) -> (f64, f64) {
    let mut env = make(TASK, &EnvConfig::default()).unwrap();
    let (mut start, mut total) = (0.0, 0.0);
    for &seed in seeds {
        let out = run_episode(
            &mut env,
            agent,
            EpisodeSeeds {
                env: seed,
                agent: seed,
            },
            Some(actions),
        )
        .unwrap();
        assert_eq!(out.steps.len(), actions);
        eprintln!(
            "{} seed {seed}: IoU {:.3} → {:.3}",
            agent.name(),
            out.start_iou,
            out.final_iou
        );
        start += out.start_iou;
        total += out.final_iou;
    }
    let n = seeds.len() as f64;
    (start / n, total / n)
}

#[test]
fn planners_against_random_and_against_holding_still_on_smooth_cloth() {
    let seeds = [11, 12, 13, 14];
    let actions = 8;
    let model = CfmLatent::load(&model_dir("cloth-k8-c4")).unwrap();
    let mut mpc = MpcAgent::new(Box::new(model), MpcConfig::default()).unwrap();
    let mut random = RandomAgent::new();
    let sim = make(TASK, &EnvConfig::default()).unwrap();
    let mut oracle_cem = TrueDynamicsCem::new(sim, SMALL_CEM).unwrap();
    let (start, r) = mean_start_and_final_iou(&mut random, &seeds, actions);
    let (_, m) = mean_start_and_final_iou(&mut mpc, &seeds, actions);
    let (_, t) = mean_start_and_final_iou(&mut oracle_cem, &seeds, actions);
    eprintln!(
        "SmoothCloth, {actions} actions, {} seeds: start {start:.3}, random {r:.3}, mpc {m:.3}, true-dynamics CEM {t:.3}",
        seeds.len()
    );
    // holding still keeps the start: the baseline every planner is measured against
    assert!(
        t > start + 0.05,
        "true-dynamics CEM {t:.3} must beat holding still ({start:.3}) by 0.05"
    );
    assert!(
        t > m && t > r,
        "true-dynamics CEM {t:.3} must beat MPC {m:.3} and random {r:.3}"
    );
    assert!(m > r + 0.05, "MPC {m:.3} must beat random {r:.3} by 0.05");
    // The shipped k = 8 cloth model (the 22k set, trained on the -v1 cloth) makes MPC beat
    // holding still: +0.090 ± 0.049 over 30 SmoothCloth-v1 trials
    // (docs/experiments/2026-12-18-cloth22k.md), and
    // 0.483 → 0.587 on these four seeds when it shipped. The first set could not (-0.012 ±
    // 0.046 on -v0).
    assert!(
        m > start,
        "MPC {m:.3} must end above holding still ({start:.3}) with the shipped model"
    );
}

#[test]
fn the_oracle_agent_tracks_the_sub_goals_of_cloth_fold() {
    let id = "drape/ClothFold-v0";
    let mut env = drape_oracle::make(id, &EnvConfig::default()).unwrap();
    let spec = env.spec().unwrap().clone();
    let mut agent = OracleAgent::for_env(&spec).unwrap();
    let out = run_episode(
        &mut env,
        &mut agent,
        EpisodeSeeds { env: 0, agent: 0 },
        None,
    )
    .unwrap();
    assert_eq!(out.steps.len(), spec.task.horizon);
    let acted = out.steps.iter().filter(|s| !s.trace.stay).count();
    eprintln!(
        "oracle on {id}: {acted} pulls, final IoU {:.3}",
        out.final_iou
    );
    assert!(acted <= 6, "at most 3 pulls per stage, got {acted}");
    assert!(out.final_iou > 0.8, "final IoU {}", out.final_iou);
    let short = make("drape/SmoothCloth-v0", &EnvConfig::default()).unwrap();
    assert!(OracleAgent::for_env(short.spec().unwrap()).is_err());
    // the unfolding tasks are made by folding the target: the oracle cannot play them
    let spec = drape_envs::registry::spec("drape/ClothUnfoldII-v0").unwrap();
    let err = OracleAgent::for_env(&spec).unwrap_err().to_string();
    assert!(
        err.contains("reverse") && err.contains("ClothFold"),
        "{err}"
    );
}

#[test]
fn the_latent_oracle_never_moves_away_from_the_goal_in_its_latent() {
    // It simulates its candidates from the exact state in a copy of the env, and the env is
    // deterministic: the outcome it chose is the outcome it gets, so its latent distance to
    // the goal (each step's hold cost) can only fall or stay.
    let task = "drape/FlattenRope-v0";
    let model = CfmLatent::load(&model_dir("rope-k8-c3")).unwrap();
    let sim = make(task, &EnvConfig::default()).unwrap();
    let mut agent = TrueDynamicsCem::latent(sim, SMALL_CEM, Box::new(model)).unwrap();
    assert_eq!(agent.name(), "latent-cem-k8");
    assert_eq!(agent.config()["score"], "latent");
    assert!(agent.privileged());
    let mut env = make(task, &EnvConfig::default()).unwrap();
    let out = run_episode(
        &mut env,
        &mut agent,
        EpisodeSeeds { env: 5, agent: 5 },
        Some(5),
    )
    .unwrap();
    let traces: Vec<_> = out.steps.iter().map(|s| &s.trace).collect();
    for (t, pair) in traces.windows(2).enumerate() {
        let (now, next) = (pair[0], pair[1]);
        let chosen = now.cost.unwrap();
        let reached = next.hold_cost.unwrap();
        assert!(
            (chosen - reached).abs() <= 1e-3 * chosen.abs().max(1e-3),
            "step {t}: planned latent cost {chosen} but reached {reached}"
        );
        assert!(reached <= now.hold_cost.unwrap() * (1.0 + 1e-4) + 1e-6);
    }
    assert!(traces.iter().any(|t| !t.stay), "it never acted: {traces:?}");
}
