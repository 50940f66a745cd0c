//! Every shipped model in `models/` loads and retrieves next states far above chance on
//! trajectories it has never seen (freshly collected with the real env and another seed), and
//! the shipped cloth critic orders held-out pulls better than the latent cost does.

mod common;

use std::path::Path;

use burn::tensor::Device;
use common::{TempDir, collect_into, shipped_models};
use drape_agents::NoProgress;
use drape_agents::control::{CfmLatent, LatentModel};
use drape_agents::dataset::{CollectConfig, Dataset, Scene};
use drape_agents::diagnostics::{PlanSet, PlanSetConfig, spearman};
use drape_agents::train::TrainedModel;
use drape_agents::train::batch::eval_batches;
use drape_agents::train::metrics::evaluate;
use drape_envs::EnvConfig;
use drape_envs::ids::env_id;
use drape_envs::protocol::PLAN_SET_SEEDS;
use drape_envs::scenes::{Dynamics, SceneKind};

/// Fresh trajectories of `scene` on `dynamics` (3 actions each, seed 4242, unlike any
/// training set) and the retrieval batch size: one transition from each trajectory per batch.
/// Cloth collects at 2–4 pick-pulls/s per core, so it gets fewer trajectories.
fn unseen_data(scene: Scene, dynamics: Dynamics, dir: &Path) -> (Dataset, usize) {
    let trajectories = match scene {
        Scene::Rope => 24,
        Scene::Cloth => 10,
    };
    let config = CollectConfig {
        traj_len: 3,
        trajectories_per_shard: 12,
        dynamics,
        ..CollectConfig::new(scene, trajectories * 4, 4242)
    };
    collect_into(&config, dir, 2);
    (Dataset::load(dir).unwrap(), trajectories)
}

#[test]
fn every_shipped_model_beats_chance_on_unseen_trajectories() {
    let models = shipped_models();
    let names: Vec<String> = models
        .iter()
        .map(|d| d.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    for expected in ["rope-k8-c3", "cloth-k8-c4"] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} in {names:?}"
        );
    }
    let device = Device::flex();
    let loaded: Vec<TrainedModel> = models
        .iter()
        .map(|d| TrainedModel::load(d, &device).unwrap())
        .collect();

    // each model is checked on the scene and the dynamics it was trained on
    let mut groups: Vec<(Scene, Dynamics)> = loaded
        .iter()
        .map(|m| (m.dataset.scene, m.dataset.dynamics))
        .collect();
    groups.sort_by_key(|&(s, d)| (s == Scene::Cloth, d.to_string()));
    groups.dedup();
    for (scene, dynamics) in groups {
        let of_scene: Vec<usize> = (0..loaded.len())
            .filter(|&i| loaded[i].dataset.scene == scene && loaded[i].dataset.dynamics == dynamics)
            .collect();
        let data = TempDir::new("shipped");
        let (ds, batch) = unseen_data(scene, dynamics, data.path());
        let all: Vec<usize> = (0..ds.trajectories()).collect();
        let batches = eval_batches(&all, ds.traj_len(), batch, 3, 9);
        for i in of_scene {
            let model = &loaded[i];
            let m = evaluate(
                &model.cfm,
                model.trained_decoder(),
                &ds,
                &batches,
                model.model_config(),
                &device,
            );
            eprintln!(
                "{} on unseen {scene:?}-{dynamics} trajectories: {m:?}",
                names[i]
            );
            assert!(
                m.top1 > 4.0 * m.chance,
                "{}: top-1 {} vs chance {}",
                names[i],
                m.top1,
                m.chance
            );
            if model.trained_decoder().is_some() {
                assert!(m.recon_mse.is_some_and(|v| v < 0.1), "{}: {m:?}", names[i]);
            }
        }
    }
}

/// Per state of `set`: Spearman's correlation between `model`'s ordering of the candidate
/// pulls (its cost, lower first) and their simulated outcome IoUs, and whether its first
/// choice is the best pull.
fn ordering(model: &dyn LatentModel, set: &PlanSet) -> (Vec<f64>, Vec<f64>) {
    let (mut rho, mut top1) = (Vec::new(), Vec::new());
    for state in &set.states {
        let z = model.encode(&[&state.obs]).unwrap();
        let goal = model.encode(&[&state.goal]).unwrap();
        let next = model.predict(&z.repeat(state.actions.len()), &state.actions);
        let cost = model.cost(&z.repeat(state.actions.len()), &next, &state.actions, &goal);
        let score: Vec<f64> = cost.iter().map(|c| -f64::from(*c)).collect();
        rho.push(spearman(&score, &state.outcome_iou).unwrap_or(0.0));
        let pick = (0..score.len())
            .max_by(|&a, &b| score[a].total_cmp(&score[b]))
            .unwrap();
        let best = state.outcome_iou.iter().copied().fold(f64::MIN, f64::max);
        top1.push(f64::from(u8::from(state.outcome_iou[pick] == best)));
    }
    (rho, top1)
}

#[test]
fn the_shipped_cloth_critic_orders_held_out_pulls_better_than_the_latent_cost() {
    // states and pulls simulated fresh on the current cloth from the plan-set seeds, which
    // neither the model's nor the critic's data could draw; each state's pulls ranked by the
    // critic and by the latent distance of the same predictions, paired per state
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/cloth-k8-c4");
    let plain = CfmLatent::load(&dir).unwrap();
    let critic = CfmLatent::load_with_critic(&dir).unwrap();
    let set = PlanSet::simulate(
        &PlanSetConfig {
            task: env_id("SmoothCloth", Dynamics::current(SceneKind::Cloth)),
            states: 16,
            candidates: 10,
            seed: PLAN_SET_SEEDS.start,
        },
        &EnvConfig::default(),
        &NoProgress,
    )
    .unwrap();
    let (rho_latent, top1_latent) = ordering(&plain, &set);
    let (rho_critic, top1_critic) = ordering(&critic, &set);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let gap: Vec<f64> = rho_critic
        .iter()
        .zip(&rho_latent)
        .map(|(c, l)| c - l)
        .collect();
    let sd =
        (gap.iter().map(|g| (g - mean(&gap)).powi(2)).sum::<f64>() / (gap.len() - 1) as f64).sqrt();
    let half_width = 2.13 * sd / (gap.len() as f64).sqrt(); // t(0.975, 15)
    eprintln!(
        "16 states x 10 pulls: Spearman critic {:.3} latent {:.3} (paired gap {:+.3} ± {half_width:.3}); top-1 critic {:.3} latent {:.3}",
        mean(&rho_critic),
        mean(&rho_latent),
        mean(&gap),
        mean(&top1_critic),
        mean(&top1_latent)
    );
    assert!(
        mean(&gap) - half_width > 0.0,
        "the critic must order held-out pulls better than the latent cost: paired Spearman gap {:+.3} ± {half_width:.3}",
        mean(&gap)
    );
}
