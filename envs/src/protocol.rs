//! The benchmark protocol: which tasks each benchmark suite runs and which seeds a trial uses.
//! The Rust runner (`drape-bench`) and the Python harness (`drape.bench`, through the
//! `drape._drape` module) both read it from here, so the two cannot drift apart.

use crate::ids::env_id;
use crate::registry::registry;
use crate::scenes::Dynamics;
use crate::tasks::{Start, TrackingTask};

/// The version of the protocol (suites, seed splits, how a trial's start is made). Records
/// carry it; a board of record takes records of the current version only.
pub const PROTOCOL_VERSION: u32 = 1;

/// The names of the benchmark suites, in the order help lists them.
pub const SUITE_NAMES: [&str; 4] = ["quick", "short", "tracking", "thesis"];

/// The dynamics version the suites run their tasks on unless told otherwise (`drape bench
/// --dynamics`, `drape.bench.run(..., dynamics=...)`): the current cloth, v4 (the shipped cloth
/// models, trained on v1 data, plan on it as on v1: docs/models.md). A scene without the
/// version asked for (the rope has only v0) keeps v0. Records made on older versions stay
/// reproducible with `--dynamics v0` or `v1`.
pub const SUITE_DYNAMICS: Dynamics = Dynamics::V4;

/// Where the trials of a tracking task start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TrackingStarts {
    /// Each trial from its own reference demonstration: the oracle run on the trial's env
    /// seed (its own placement and sub-goals), so a task's trials are distinct starts and a
    /// confidence interval over them is one over tasks.
    PerSeed,
    /// Every trial from the one reference of [`REFERENCE_SEED`], as in the thesis's tracking
    /// experiments (its trials differ only in the agent's seed).
    Single,
}

/// The env seed of the single reference demonstration of [`TrackingStarts::Single`].
pub const REFERENCE_SEED: u64 = 0;

/// How the tracking tasks of suite `name` start: the `thesis` suite keeps the thesis's single
/// reference, every other suite starts each trial from its own.
pub fn tracking_starts(name: &str) -> TrackingStarts {
    if name == "thesis" {
        TrackingStarts::Single
    } else {
        TrackingStarts::PerSeed
    }
}

/// The env ids a suite runs, in a stable order; `None` for an unknown suite name.
///
/// - `quick`: FlattenRope and SmoothCloth (the main job);
/// - `short`: every short-horizon task with a random start (FlattenRope, RandomRope,
///   SmoothCloth, RandomCloth);
/// - `tracking`: every tracking task;
/// - `thesis`: the tasks of the thesis's Tables 4.1, 4.3 and 4.4 (FlattenRope, SmoothCloth,
///   RopeUnloop, ClothUnfoldI, ClothUnfoldII).
pub fn suite_tasks(name: &str) -> Option<Vec<String>> {
    let id = |task: &str| env_id(task, Dynamics::V0);
    let tracking = |tasks: &[TrackingTask]| tasks.iter().map(|t| t.id()).collect::<Vec<_>>();
    Some(match name {
        "quick" => vec![id("FlattenRope"), id("SmoothCloth")],
        "short" => registry()
            .into_iter()
            .filter(|s| {
                s.task.tracking.is_none()
                    && s.task.start == Start::Random
                    && s.task.dynamics == Dynamics::V0
            })
            .map(|s| s.id)
            .collect(),
        "tracking" => tracking(&TrackingTask::ALL),
        "thesis" => {
            let mut ids = vec![id("FlattenRope"), id("SmoothCloth")];
            ids.extend(tracking(&[
                TrackingTask::RopeUnloop,
                TrackingTask::ClothUnfoldI,
                TrackingTask::ClothUnfoldII,
            ]));
            ids
        }
        _ => return None,
    })
}

/// [`suite_tasks`] with every task on `dynamics` where its scene has that version (the
/// others keep theirs); `None` for an unknown suite name.
pub fn suite_tasks_on(name: &str, dynamics: Dynamics) -> Option<Vec<String>> {
    suite_tasks(name).map(|ids| {
        ids.iter()
            .map(|id| crate::registry::on_dynamics(id, dynamics).expect("suite ids are registered"))
            .collect()
    })
}

/// A named, half-open range of env seeds, `start..end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SeedRange {
    /// What the seeds are for.
    pub name: &'static str,
    /// The first seed.
    pub start: u64,
    /// One past the last seed.
    pub end: u64,
}

impl SeedRange {
    /// Whether `seed` lies in the range.
    pub fn contains(&self, seed: u64) -> bool {
        (self.start..self.end).contains(&seed)
    }

    /// Whether the two ranges share a seed.
    pub fn overlaps(&self, other: &SeedRange) -> bool {
        self.start < other.end && other.start < self.end
    }
}

/// The starts of training data: every env seed `drape collect` resets with (its episode seeds
/// are hashes, moved into this range by [`training_seed`]). Everything at or above 2³².
pub const TRAINING_SEEDS: SeedRange = SeedRange {
    name: "training",
    start: 1 << 32,
    end: u64::MAX,
};

/// The **dev** split: every choice of settings, models, critics, margins and suite defaults is
/// made on benchmark runs from these starts. Base seed 0, so the records made before the
/// splits existed (trials 0, 1, ... from env seeds 0, 1, ...) are dev records.
pub const DEV_SEEDS: SeedRange = SeedRange {
    name: "dev",
    start: 0,
    end: 1_000_000,
};

/// The **test** split: the published board runs these starts once, with the settings chosen
/// on dev.
pub const TEST_SEEDS: SeedRange = SeedRange {
    name: "test",
    start: 1_000_000_000,
    end: 1_001_000_000,
};

/// The starts of `drape eval-model`'s plan sets (model diagnostics), apart from both
/// benchmark splits so a model is never chosen on the starts it is ranked on.
pub const PLAN_SET_SEEDS: SeedRange = SeedRange {
    name: "plan-set",
    start: 2_000_000_000,
    end: 2_001_000_000,
};

/// Every seed range of the protocol (one list for the disjointness test and the help).
pub const SEED_RANGES: [SeedRange; 4] = [TRAINING_SEEDS, DEV_SEEDS, TEST_SEEDS, PLAN_SET_SEEDS];

/// The env seed `drape collect` resets with for an episode whose hashed seed is `hash`: the
/// hash itself when it lies in [`TRAINING_SEEDS`] (all but one in 2³² of them, so the shipped
/// datasets are unchanged), else the hash moved up into it.
pub fn training_seed(hash: u64) -> u64 {
    if hash < TRAINING_SEEDS.start {
        hash + TRAINING_SEEDS.start
    } else {
        hash.min(TRAINING_SEEDS.end - 1)
    }
}

/// Which starts a benchmark run uses: its trial `t` starts from env seed `range().start + t`.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Where settings are chosen.
    Dev,
    /// The board of record.
    Test,
}

impl Split {
    /// Both splits, dev first.
    pub const ALL: [Split; 2] = [Split::Dev, Split::Test];

    /// The split's seed range.
    pub fn range(self) -> SeedRange {
        match self {
            Split::Dev => DEV_SEEDS,
            Split::Test => TEST_SEEDS,
        }
    }

    /// The split's name (`dev`, `test`).
    pub fn name(self) -> &'static str {
        self.range().name
    }

    /// The base seed of a run on this split.
    pub fn base_seed(self) -> u64 {
        self.range().start
    }

    /// The split whose range holds the env seeds `seed .. seed + trials`, if one does.
    pub fn of_seeds(seed: u64, trials: u64) -> Option<Split> {
        let last = seed.checked_add(trials.saturating_sub(1))?;
        Self::ALL
            .into_iter()
            .find(|s| s.range().contains(seed) && s.range().contains(last))
    }
}

/// The base seed of a run of `trials` trials on `split`: `seed` when given, else the split's
/// first seed. An error, naming the split's range, when the run's env seeds (`base` to
/// `base + trials - 1`) would leave it.
pub fn run_base_seed(split: Split, seed: Option<u64>, trials: u64) -> Result<u64, String> {
    let base = seed.unwrap_or_else(|| split.base_seed());
    if Split::of_seeds(base, trials) == Some(split) {
        return Ok(base);
    }
    let r = split.range();
    Err(format!(
        "the {} split's env seeds are {}..{}, but base seed {base} with {trials} trials uses {base}..{}; leave the base seed out (the split's first seed, {}) or pick one inside the range",
        r.name,
        r.start,
        r.end,
        base.saturating_add(trials),
        r.start
    ))
}

impl std::fmt::Display for Split {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Split {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|split| split.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown split '{s}'; allowed: dev (env seeds {}..{}: choose settings here) or test (env seeds {}..{}: the board of record)",
                    DEV_SEEDS.start, DEV_SEEDS.end, TEST_SEEDS.start, TEST_SEEDS.end
                )
            })
    }
}

/// The seeds of trial `trial` of a run with base seed `seed`: `(env, agent)`. The env's start
/// (`seed + trial`) is shared by every agent, so results are paired; the agent's seed is mixed
/// so that neighbouring trials draw unrelated streams.
pub fn trial_seeds(seed: u64, trial: u64) -> (u64, u64) {
    let env = seed.wrapping_add(trial);
    let agent = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(trial)
        .rotate_left(17);
    (env, agent)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_suite_names_registered_tasks_and_short_is_the_random_start_short_tasks() {
        let ids: Vec<String> = registry().into_iter().map(|s| s.id).collect();
        for name in SUITE_NAMES {
            let tasks = suite_tasks(name).unwrap();
            assert!(
                !tasks.is_empty() && tasks.iter().all(|t| ids.contains(t)),
                "{name}"
            );
        }
        assert_eq!(
            suite_tasks("short").unwrap(),
            [
                "drape/FlattenRope-v0",
                "drape/RandomRope-v0",
                "drape/SmoothCloth-v0",
                "drape/RandomCloth-v0"
            ]
        );
        assert_eq!(
            suite_tasks("tracking").unwrap().len(),
            TrackingTask::ALL.len()
        );
        assert!(suite_tasks("long").is_none());
    }

    #[test]
    fn the_suites_run_the_cloth_on_the_version_asked_for_and_the_rope_on_v0() {
        assert_eq!(
            suite_tasks_on("quick", Dynamics::V1).unwrap(),
            ["drape/FlattenRope-v0", "drape/SmoothCloth-v1"]
        );
        // the default is the current cloth
        assert_eq!(
            SUITE_DYNAMICS,
            Dynamics::current(crate::scenes::SceneKind::Cloth)
        );
        assert_eq!(
            suite_tasks_on("quick", SUITE_DYNAMICS).unwrap(),
            ["drape/FlattenRope-v0", "drape/SmoothCloth-v4"]
        );
        assert_eq!(
            suite_tasks_on("short", Dynamics::V0).unwrap(),
            suite_tasks("short").unwrap()
        );
        let tracking = suite_tasks_on("tracking", Dynamics::V1).unwrap();
        assert!(tracking.contains(&"drape/RopeUnloop-v0".to_string()));
        assert!(tracking.contains(&"drape/ClothUnfoldII-v1".to_string()));
        assert!(suite_tasks_on("long", Dynamics::V1).is_none());
    }

    #[test]
    fn the_seed_ranges_are_disjoint_and_collect_draws_only_training_seeds() {
        for (i, a) in SEED_RANGES.iter().enumerate() {
            assert!(a.start < a.end, "{}", a.name);
            for b in &SEED_RANGES[i + 1..] {
                assert!(!a.overlaps(b), "{} and {} overlap", a.name, b.name);
            }
        }
        // collect's seeds: every hash lands in the training range, hashes already there stay
        for hash in [
            0,
            1,
            999_999,
            TEST_SEEDS.start,
            PLAN_SET_SEEDS.start,
            (1 << 32) - 1,
        ] {
            let seed = training_seed(hash);
            assert!(TRAINING_SEEDS.contains(seed), "{hash} -> {seed}");
            assert!(SEED_RANGES[1..].iter().all(|r| !r.contains(seed)));
        }
        for hash in [1 << 32, 0x9E37_79B9_7F4A_7C15, u64::MAX - 1] {
            assert_eq!(training_seed(hash), hash);
        }
        assert!(TRAINING_SEEDS.contains(training_seed(u64::MAX)));
        // a run's trials lie in the split of its base seed, or in none
        assert_eq!(Split::of_seeds(0, 30), Some(Split::Dev));
        assert_eq!(Split::of_seeds(TEST_SEEDS.start, 30), Some(Split::Test));
        assert_eq!(Split::of_seeds(DEV_SEEDS.end - 1, 2), None);
        assert_eq!(Split::of_seeds(PLAN_SET_SEEDS.start, 1), None);
        assert_eq!(run_base_seed(Split::Test, None, 30), Ok(TEST_SEEDS.start));
        assert_eq!(run_base_seed(Split::Dev, Some(1000), 30), Ok(1000));
        let e = run_base_seed(Split::Test, Some(0), 30).unwrap_err();
        assert!(e.contains("1000000000..1001000000"), "{e}");
        assert_eq!("test".parse::<Split>(), Ok(Split::Test));
        let e = "train".parse::<Split>().unwrap_err();
        assert!(e.contains("allowed: dev") && e.contains("test"), "{e}");
    }

    #[test]
    fn trial_seeds_are_the_published_ones() {
        // golden values: trials 5 and 29 of base seed 0 are those of the records kept in
        // docs/records/2026-12-15-smoothcloth; changing the mixing breaks pairing with them
        assert_eq!(trial_seeds(0, 5), (5, 655_360));
        assert_eq!(trial_seeds(0, 29), (29, 3_801_088));
        assert_eq!(trial_seeds(7, 2), (9, 12_116_079_458_078_336_776));
    }
}
