//! The shipped rope model retrieves next states far above chance on trajectories it has never
//! seen (freshly collected with the real env and another seed).

mod common;

use burn::tensor::Device;
use common::{TempDir, collect_into};
use drape_agents::dataset::{CollectConfig, Dataset, Scene};
use drape_agents::train::TrainedModel;
use drape_agents::train::batch::eval_batches;
use drape_agents::train::metrics::evaluate;

#[test]
fn shipped_rope_model_beats_chance_on_unseen_trajectories() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/rope-k8-c3");
    let device = Device::flex();
    let model = TrainedModel::load(&dir, &device).unwrap();
    assert_eq!(model.dataset.scene, Scene::Rope);

    let data = TempDir::new("shipped");
    let config = CollectConfig {
        traj_len: 3,
        trajectories_per_shard: 12,
        ..CollectConfig::new(Scene::Rope, 24 * 4, 4242)
    };
    collect_into(&config, data.path(), 2);
    let ds = Dataset::load(data.path()).unwrap();
    let all: Vec<usize> = (0..ds.trajectories()).collect();
    let batches = eval_batches(&all, ds.traj_len(), 24, 3, 9);
    let m = evaluate(
        &model.cfm,
        Some(&model.decoder),
        &ds,
        &batches,
        model.model_config(),
        &device,
    );
    eprintln!("unseen rope trajectories: {m:?}");
    assert!(
        m.top1 > 8.0 * m.chance,
        "top-1 {} vs chance {}",
        m.top1,
        m.chance
    );
    assert!(m.recon_mse.is_some_and(|v| v < 0.1), "{m:?}");
}
