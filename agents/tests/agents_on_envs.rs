//! End to end on the real environments: with a shipped model, latent MPC beats the random
//! policy and holding still on SmoothCloth over seeded trials, and the privileged
//! true-dynamics CEM beats both. The oracle agent completes a tracking task.

use std::path::PathBuf;

use drape_agents::control::{
    Agent, CemConfig, CfmLatent, EpisodeSeeds, Judge, MpcAgent, MpcConfig, OracleAgent,
    OutcomeScore, RandomAgent, TrueDynamicsCem, run_episode,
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

#[test]
fn the_shape_score_follows_the_rope_where_no_mask_overlaps_and_never_moves_it_away() {
    // The simulator is deterministic, so the outcome the search chose is the one it gets: each
    // step's hold cost (the shape distance now) equals the cost planned the step before, and
    // can only fall or stay, also on starts where the rope's mask misses the goal's (IoU 0).
    let task = "drape/FlattenRope-v0";
    let sim = make(task, &EnvConfig::default()).unwrap();
    let mut agent = TrueDynamicsCem::new(sim, SMALL_CEM)
        .unwrap()
        .with_score(OutcomeScore::Shape)
        .unwrap();
    assert_eq!(agent.config()["score"], "shape");
    let mut env = make(task, &EnvConfig::default()).unwrap();
    let out = run_episode(
        &mut env,
        &mut agent,
        EpisodeSeeds { env: 3, agent: 3 },
        Some(4),
    )
    .unwrap();
    let traces: Vec<_> = out.steps.iter().map(|s| &s.trace).collect();
    let start = out.start_shape_distance.unwrap();
    assert!((traces[0].hold_cost.unwrap() as f64 - start).abs() < 1e-5);
    for (t, pair) in traces.windows(2).enumerate() {
        let (chosen, reached) = (pair[0].cost.unwrap(), pair[1].hold_cost.unwrap());
        assert!(
            (chosen - reached).abs() <= 1e-5,
            "step {t}: planned shape distance {chosen} but reached {reached}"
        );
        assert!(reached <= pair[0].hold_cost.unwrap() + 1e-6);
    }
    let end = out.final_shape_distance.unwrap();
    eprintln!(
        "{task} seed 3 by shape: {start:.4} → {end:.4} m, IoU {:.3} → {:.3}",
        out.start_iou, out.final_iou
    );
    assert!(end < start, "the shape distance {start} → {end} must fall");
    // an outcome score is the true-dynamics planner's: the latent oracle refuses one
    let model = CfmLatent::load(&model_dir("rope-k8-c3")).unwrap();
    let sim = make(task, &EnvConfig::default()).unwrap();
    let latent = TrueDynamicsCem::latent(sim, SMALL_CEM, Box::new(model)).unwrap();
    let err = latent
        .with_score(OutcomeScore::Shape)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("latent") && err.contains("shape"), "{err}");
}

#[test]
fn a_judge_decides_pull_or_hold_in_place_of_the_planning_model() {
    // The planner with its critic pulls on SmoothCloth; a judge (the k = 16 model and its
    // critic) that asks a pull to beat holding by 0.99 of IoU lets none through, and every
    // step's decision is the judge's verdict.
    let task = "drape/SmoothCloth-v4";
    let plan = || {
        let model = CfmLatent::load_with_critic(&model_dir("cloth-k8-c4")).unwrap();
        MpcAgent::new(Box::new(model), MpcConfig::default()).unwrap()
    };
    let run = |agent: &mut dyn Agent| {
        let mut env = make(task, &EnvConfig::default()).unwrap();
        run_episode(&mut env, agent, EpisodeSeeds { env: 2, agent: 2 }, Some(3)).unwrap()
    };
    let alone = run(&mut plan());
    assert!(alone.steps.iter().all(|s| s.trace.judge.is_none()));
    assert!(
        alone.steps.iter().any(|s| !s.trace.stay),
        "the planner alone never pulled"
    );
    for margin in [0.0f32, 0.99] {
        let judge = CfmLatent::load_with_critic(&model_dir("cloth-k16-c4")).unwrap();
        let mut judged = plan().with_judge(Judge::new(Box::new(judge), margin).unwrap());
        assert_eq!(judged.config()["judge"]["k"], 16);
        let out = run(&mut judged);
        for s in &out.steps {
            let [hold, pull] = s.trace.judge.expect("the judge weighed every step");
            assert_eq!(s.trace.stay, pull + margin >= hold, "{:?}", s.trace);
            assert!((0.0..=1.0).contains(&hold) && (0.0..=1.0).contains(&pull));
        }
        if margin > 0.9 {
            assert!(
                out.steps.iter().all(|s| s.trace.stay),
                "a pull passed a 0.99 margin"
            );
        }
    }
}
