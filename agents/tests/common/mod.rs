//! Helpers shared by the integration tests: tiny datasets collected with the real envs.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use drape_agents::NoProgress;
use drape_agents::dataset::{CollectConfig, Scene, collect};
use drape_agents::model::{Channels, ModelConfig};
use drape_agents::train::{Preset, TrainConfig};

/// A fresh empty folder under the system temp dir, removed when dropped.
pub struct TempDir(pub PathBuf);

impl TempDir {
    pub fn new(name: &str) -> Self {
        let p = std::env::temp_dir().join(format!(
            "drape-agents-{name}-{}-{}",
            std::process::id(),
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos())
                .unwrap_or(0)
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A tiny rope dataset: `trajectories` trajectories of `traj_len` actions at 16 px, two per
/// shard.
pub fn tiny_config(trajectories: usize, traj_len: usize, seed: u64) -> CollectConfig {
    CollectConfig {
        traj_len,
        image_size: 16,
        trajectories_per_shard: 2,
        ..CollectConfig::new(Scene::Rope, trajectories * (traj_len + 1), seed)
    }
}

/// Collects `config` into `dir` with `workers` threads.
pub fn collect_into(config: &CollectConfig, dir: &Path, workers: usize) {
    collect(config, dir, workers, &NoProgress).expect("collection works");
}

/// A tiny training run: k = 8, 16 px, width 0.25, batch 8, `steps` contrastive steps and 3
/// decoder steps, evaluated and checkpointed every 5 steps.
pub fn tiny_train_config(channels: Channels, steps: usize) -> TrainConfig {
    let mut model = ModelConfig::new(8, channels);
    model.image_size = 16;
    let mut c = TrainConfig::preset(Preset::Cpu, model);
    c.model.width = 0.25;
    c.steps = steps;
    c.decoder_steps = 3;
    c.batch_size = 8;
    c.eval_every = 5;
    c.eval_batches = 1;
    c.checkpoint_every = 5;
    c
}

/// The shipped checkpoint folders (every folder of `models/` with a `config.json`), sorted.
pub fn shipped_models() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("config.json").is_file())
        .collect();
    dirs.sort();
    dirs
}
