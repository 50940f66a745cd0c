//! Where the trials of a tracking task start: by default each seeded reset starts from the
//! oracle's demonstration on that seed (its own placement and sub-goals), the same seed giving
//! the same start; `TrackingStarts::Single` starts every reset from the one reference.

use drape_envs::protocol::TrackingStarts;
use drape_envs::{EnvConfig, GoalEnv, StatefulEnv};
use drape_oracle::{make, make_with_starts};

const ID: &str = "drape/RopeUnloop-v0";

/// The start's mask and its first sub-goal's, after a reset with `seed`.
fn start(env: &mut drape_envs::SimEnv, seed: u64) -> (Vec<u8>, Vec<u8>) {
    let (obs, _) = env.reset(Some(seed)).unwrap();
    let goal = env.subgoals()[0].mask.iter().copied().collect();
    (obs.mask.iter().copied().collect(), goal)
}

#[test]
fn each_seed_starts_from_its_own_reference_and_single_keeps_one() {
    let config = EnvConfig::default();
    let mut per_seed = make(ID, &config).unwrap();
    let (a, b) = (start(&mut per_seed, 1), start(&mut per_seed, 2));
    assert_ne!(a.0, b.0, "two seeds, two starts");
    assert_ne!(a.1, b.1, "two seeds, two sub-goal sequences");
    assert_eq!(start(&mut per_seed, 1), a, "a seed gives its start again");
    let state = per_seed.get_state().unwrap();
    assert!(state.tracking.is_some());

    let mut single = make_with_starts(ID, &config, TrackingStarts::Single).unwrap();
    assert_eq!(
        start(&mut single, 1),
        start(&mut single, 2),
        "one reference"
    );
    // the single reference is the per-seed start of its seed
    assert_eq!(
        start(&mut single, 1),
        start(&mut per_seed, drape_oracle::make::REFERENCE_SEED)
    );
}
