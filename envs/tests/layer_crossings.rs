//! The layer gate of a cloth's dynamics, short enough for CI: one episode of random pick-pulls
//! on each cloth version neither diverges nor lets a layer of the cloth pass through another
//! (`drape perf stability` runs the long version: 10,000 pick-pulls).

use drape_envs::layer_crossings::{crossing_vertices, crossings_with, hop_distances};
use drape_envs::scenes::{Dynamics, SceneKind};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv, PickPullSpace};
use rand::SeedableRng;

fn no_layer_passes_through_another(dynamics: Dynamics, pulls: usize) {
    let task = TaskSpec::short(SceneKind::Cloth, Start::Random, Goal::Flat).with_dynamics(dynamics);
    let mut env = ManipulationEnv::new(task, EnvConfig::default()).unwrap();
    let triangles = env.scene().triangles();
    let hops = hop_distances(env.scene().n_vertices(), &triangles);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (mut obs, _) = env.reset(Some(3)).unwrap();
    let mut creases = 0;
    for k in 0..pulls {
        let step = env
            .step(&PickPullSpace.sample_on_mask(&obs, &mut rng))
            .unwrap();
        assert_eq!(
            step.info["diverged"], false,
            "{dynamics} pull {k}: {:?}",
            step.info
        );
        let found = crossings_with(&env.vertices(), &triangles, &hops);
        let layers: Vec<_> = found.iter().copied().filter(|c| c.is_layer()).collect();
        assert!(
            layers.is_empty(),
            "{dynamics} pull {k}: vertices {:?} passed through another layer",
            crossing_vertices(&layers)
        );
        creases += usize::from(!found.is_empty());
        obs = step.obs;
    }
    eprintln!(
        "{dynamics}: {pulls} pulls, no layer through another; a crease through its neighbourhood after {creases}"
    );
}

/// Every faster cloth version, so a version is checked as soon as it is registered.
#[test]
fn no_layer_of_any_faster_cloth_passes_through_another_in_40_random_pulls() {
    for dynamics in Dynamics::here(SceneKind::Cloth)
        .into_iter()
        .filter(|d| *d != Dynamics::V0)
    {
        no_layer_passes_through_another(dynamics, 40);
    }
}

#[test]
fn no_layer_of_the_v0_cloth_passes_through_another_in_20_random_pulls() {
    no_layer_passes_through_another(Dynamics::V0, 20);
}
