//! Every shipped model in `models/` loads and retrieves next states far above chance on
//! trajectories it has never seen (freshly collected with the real env and another seed).

mod common;

use std::path::Path;

use burn::tensor::Device;
use common::{TempDir, collect_into, shipped_models};
use drape_agents::dataset::{CollectConfig, Dataset, Scene};
use drape_agents::train::TrainedModel;
use drape_agents::train::batch::eval_batches;
use drape_agents::train::metrics::evaluate;
use drape_envs::scenes::Dynamics;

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
