//! The goal critic on a tiny rope dataset with hard negatives, collected with the real env: it
//! trains into a complete model folder, reloads as a planning cost, learns (held-out error
//! below an untrained one's), is reproducible from its seed, and refuses data without hard
//! negatives with the fix.

mod common;

use common::{TempDir, collect_into, tiny_config, tiny_train_config};
use drape_agents::NoProgress;
use drape_agents::control::{CfmLatent, LatentModel, ZERO_ACTION};
use drape_agents::dataset::CollectConfig;
use drape_agents::model::Channels;
use drape_agents::train::critic::{CRITIC_FILE, CRITIC_REPORT_FILE};
use drape_agents::train::{
    CriticTrainConfig, DeviceKind, RankAgainst, TrainError, train, train_critic,
};

fn tiny_critic(steps: usize) -> CriticTrainConfig {
    CriticTrainConfig {
        hidden: 32,
        steps,
        batch_size: 16,
        eval_examples: 200,
        ..CriticTrainConfig::default()
    }
}

#[test]
fn a_critic_trains_into_a_model_folder_that_plans_with_it() {
    let data = TempDir::new("critic-data");
    let hard = CollectConfig {
        hard_negatives: 2,
        ..tiny_config(10, 3, 4)
    };
    collect_into(&hard, data.path(), 2);
    let model = TempDir::new("critic-model");
    train(
        data.path(),
        model.path(),
        tiny_train_config(Channels::Rgbd, 10),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();

    let out = TempDir::new("critic-out");
    let trained = train_critic(
        model.path(),
        data.path(),
        out.path(),
        &tiny_critic(400),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!(
        trained.candidates, 4,
        "hold, the recorded pull, 2 hard negatives"
    );
    for file in [CRITIC_FILE, CRITIC_REPORT_FILE, "cfm.bpk", "config.json"] {
        assert!(out.path().join(file).is_file(), "{file} in the folder");
    }
    assert!(
        !out.path().join("optim-cfm.bpk").exists(),
        "optimiser states stay behind"
    );
    // the near-goal comparison: goals within two pulls, the state itself among them, so
    // holding still does far better there than on the whole goal mix
    let near = trained.near.expect("a near-goal report");
    assert!(
        near.hold_iou > trained.hold_iou && near.hold_is_best > 0.0,
        "{near:?} vs hold {}",
        trained.hold_iou
    );
    // the same seed gives the same critic, to the bit
    let again = TempDir::new("critic-again");
    let repeat = train_critic(
        model.path(),
        data.path(),
        again.path(),
        &tiny_critic(400),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!(repeat.mse.to_bits(), trained.mse.to_bits());
    assert_eq!(repeat.by_critic, trained.by_critic);
    // it learned: a critic of one step predicts the IoUs worse
    let untrained = train_critic(
        model.path(),
        data.path(),
        again.path(),
        &tiny_critic(1),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert!(
        trained.mse < 0.9 * untrained.mse,
        "{} vs {} ({:?})",
        trained.mse,
        untrained.mse,
        trained.by_critic
    );
    // the latent cost's report is the critic's baseline on the same examples
    assert_eq!(trained.by_latent, untrained.by_latent);
    // near goals and the hold as the within-state reference: kept in the report, and it
    // learns as well
    let toward_hold = TempDir::new("critic-hold");
    let hold_config = CriticTrainConfig {
        near_goals: 0.5,
        rank_against: RankAgainst::Hold,
        ..tiny_critic(400)
    };
    let relative = train_critic(
        model.path(),
        data.path(),
        toward_hold.path(),
        &hold_config,
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!(relative.train, hold_config);
    assert_eq!(
        relative.by_latent, trained.by_latent,
        "the same held-out examples"
    );
    assert!(relative.mse < 0.9 * untrained.mse, "{}", relative.mse);

    // planning with it: 1 − a predicted IoU, in [0, 1]; without it, ‖ẑ′ − z_g‖²
    let plain = CfmLatent::load(out.path()).unwrap();
    let critic = CfmLatent::load_with_critic(out.path()).unwrap();
    assert!(!plain.has_critic() && critic.has_critic());
    assert!(critic.label().ends_with("+critic"), "{}", critic.label());
    let z = [0.1f32; 8];
    let goal = [-0.3f32; 8];
    let next = plain.predict(
        &z.repeat(2),
        &[ZERO_ACTION, [0.2, 0.1, 0.0, 0.5, -0.5, 0.0]],
    );
    let costs = critic.cost(
        &z.repeat(2),
        &next,
        &[ZERO_ACTION, [0.2, 0.1, 0.0, 0.5, -0.5, 0.0]],
        &goal,
    );
    assert!(costs.iter().all(|c| (0.0..=1.0).contains(c)), "{costs:?}");
    let latent = plain.cost(&z.repeat(2), &next, &[ZERO_ACTION; 2], &goal);
    let d0: f32 = next[..8]
        .iter()
        .zip(&goal)
        .map(|(a, b)| (a - b) * (a - b))
        .sum();
    assert_eq!(latent[0], d0);
    // a folder without one says how to make one
    let err = CfmLatent::load_with_critic(model.path())
        .unwrap_err()
        .to_string();
    assert!(err.contains("drape critic --model"), "{err}");

    // another model's folder as --out is refused before any work, and left as it was
    let other = TempDir::new("critic-other");
    let mut seeded = tiny_train_config(Channels::Rgbd, 2);
    seeded.seed = 9;
    train(
        data.path(),
        other.path(),
        seeded,
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    let before = std::fs::read(other.path().join("cfm.bpk")).unwrap();
    let err = train_critic(
        model.path(),
        data.path(),
        other.path(),
        &tiny_critic(2),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("holds another model"), "{err}");
    assert_eq!(std::fs::read(other.path().join("cfm.bpk")).unwrap(), before);
    assert!(!other.path().join(CRITIC_FILE).exists());
}

#[test]
fn data_without_hard_negatives_is_refused_with_the_fix() {
    let data = TempDir::new("critic-plain");
    collect_into(&tiny_config(6, 2, 5), data.path(), 2);
    let model = TempDir::new("critic-plain-model");
    train(
        data.path(),
        model.path(),
        tiny_train_config(Channels::Rgbd, 2),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    let err = train_critic(
        model.path(),
        data.path(),
        model.path(),
        &tiny_critic(2),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap_err();
    assert!(matches!(err, TrainError::Config(_)), "{err:?}");
    assert!(err.to_string().contains("--hard-negatives"), "{err}");
    assert!(!model.path().join(CRITIC_FILE).exists(), "nothing written");
}
