//! Every CPU backend this build has — burn's flex always, libtorch and ndarray when the crate
//! features `libtorch` / `ndarray` are on (`cargo test -p drape-agents --features
//! libtorch,ndarray --test backends`, after `bash scripts/setup.sh --torch --openblas`) — loads
//! every shipped model unchanged and encodes as flex does, and trains deterministically for a
//! fixed seed.

mod common;

use burn::tensor::{Tensor, TensorData};
use common::{TempDir, collect_into, shipped_models, tiny_config, tiny_train_config};
use drape_agents::NoProgress;
use drape_agents::model::Channels;
use drape_agents::train::{DeviceKind, TrainedModel, train};
use rand::{Rng, SeedableRng};

/// The CPU devices of this build (CUDA needs a GPU, which CI does not have).
fn cpu_backends() -> Vec<DeviceKind> {
    DeviceKind::built()
        .into_iter()
        .filter(|k| *k != DeviceKind::Cuda)
        .collect()
}

/// The latents of `n` fixed pseudo-random images in [-1, 1] through `model`'s encoder.
fn encode(model: &TrainedModel, kind: DeviceKind, n: usize) -> Vec<f32> {
    let m = &model.config.model;
    let (c, s) = (m.channels.count(), m.image_size);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let pixels: Vec<f32> = (0..n * c * s * s)
        .map(|_| rng.random_range(-1.0f32..1.0))
        .collect();
    let device = kind.device().unwrap();
    let x = Tensor::<4>::from_data(TensorData::new(pixels, [n, c, s, s]), &device);
    model
        .cfm
        .encoder
        .forward(x)
        .into_data()
        .try_to_vec::<f32>()
        .unwrap()
}

#[test]
fn every_backend_loads_the_shipped_models_and_encodes_as_flex_does() {
    let models = shipped_models();
    assert!(models.len() >= 2, "{models:?}");
    for dir in &models {
        let on_flex = TrainedModel::load(dir, &DeviceKind::Cpu.device().unwrap()).unwrap();
        let reference = encode(&on_flex, DeviceKind::Cpu, 4);
        assert!(reference.iter().all(|v| v.is_finite()), "{}", dir.display());
        let scale = reference.iter().fold(1.0f32, |m, v| m.max(v.abs()));
        for kind in cpu_backends() {
            let model = TrainedModel::load(dir, &kind.device().unwrap()).unwrap();
            assert_eq!(model.step, on_flex.step);
            let z = encode(&model, kind, 4);
            assert_eq!(z.len(), reference.len());
            // float sums in another order (other kernels): equal to ~1e-6 of the latent scale
            let worst = z
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            eprintln!(
                "{} on {kind}: worst latent difference to flex {worst:.2e} (scale {scale:.2})",
                dir.display()
            );
            assert!(
                worst <= 1e-4 * scale,
                "{} on {kind}: latents differ from flex's by {worst} (scale {scale})",
                dir.display()
            );
            assert_eq!(z, encode(&model, kind, 4), "{kind} encodes twice alike");
        }
    }
}

#[test]
fn training_on_each_backend_is_deterministic_for_a_seed() {
    let data = TempDir::new("backends-data");
    collect_into(&tiny_config(8, 2, 2), data.path(), 2);
    for kind in cpu_backends() {
        let runs: Vec<Vec<f32>> = (0..2)
            .map(|run| {
                let out = TempDir::new(&format!("backends-{kind}-{run}"));
                let config = tiny_train_config(Channels::Depth, 6);
                train(data.path(), out.path(), config, kind, &NoProgress).unwrap();
                let model = TrainedModel::load(out.path(), &kind.device().unwrap()).unwrap();
                encode(&model, kind, 2)
            })
            .collect();
        assert_eq!(
            runs[0], runs[1],
            "{kind}: the same seed trains to the same weights"
        );
    }
}
