//! The dataset manifest (`manifest.json`): collection settings, array layout, finished shards
//! with sha256 checksums, and the train/test split by trajectory.
//!
//! The manifest is rewritten atomically (write to a temporary file, then rename) after every
//! finished shard, so an interrupted collection leaves a manifest that lists exactly the shards
//! that are complete on disk.

use std::collections::BTreeMap;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use drape_envs::scenes::{Dynamics, SceneKind};

use super::error::DatasetError;
use super::npy::DType;
use super::part::Part;

/// Version of the on-disk format described in `docs/dataset-format.md`.
pub const FORMAT_VERSION: u32 = 1;
/// Value of the manifest's `format` field.
pub const FORMAT_NAME: &str = "drape-dataset";
/// File name of the manifest inside a dataset folder.
pub const MANIFEST_FILE: &str = "manifest.json";

/// Which deformable object a dataset shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scene {
    /// The rope of `drape/FlattenRope-v0` (random bent starts).
    Rope,
    /// The cloth of `drape/SmoothCloth-v0` (random crumpled starts).
    Cloth,
}

impl Scene {
    /// The registered task whose random starts the dataset samples.
    pub fn task_name(self) -> &'static str {
        match self {
            Scene::Rope => "FlattenRope",
            Scene::Cloth => "SmoothCloth",
        }
    }

    /// The object, as the environments name it.
    pub fn kind(self) -> SceneKind {
        match self {
            Scene::Rope => SceneKind::Rope,
            Scene::Cloth => SceneKind::Cloth,
        }
    }
}

impl std::str::FromStr for Scene {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "rope" => Ok(Scene::Rope),
            "cloth" => Ok(Scene::Cloth),
            _ => Err(format!("unknown scene '{s}'; use rope or cloth")),
        }
    }
}

/// Everything that determines a dataset's content. Two collections with equal settings write
/// bit-identical shards, whatever the number of workers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CollectConfig {
    /// Rope or cloth.
    pub scene: Scene,
    /// Observations requested; the dataset holds `ceil(samples / (traj_len + 1))` trajectories.
    pub samples: usize,
    /// Actions per trajectory (each trajectory has `traj_len + 1` observations).
    pub traj_len: usize,
    /// Per-episode domain randomisation (lighting, colours, mass, friction, damping).
    pub domain_randomization: bool,
    /// Pick pixels uniform over the object mask (the thesis's random policy); `false` draws
    /// them uniformly over the whole image.
    pub picks_on_mask: bool,
    /// Base seed; shard `i` uses [`shard_seed`]`(seed, i)`.
    pub seed: u64,
    /// Square observation size in pixels.
    pub image_size: usize,
    /// Trajectories per shard file (the last shard may hold fewer).
    pub trajectories_per_shard: usize,
    /// Fraction of trajectories held out for testing.
    pub test_fraction: f64,
    /// The version of the scene's dynamics (v0 in manifests written before versions existed).
    #[serde(default)]
    pub dynamics: Dynamics,
    /// Share of trajectories that start from the flat object at rest instead of a random
    /// start (the goal of SmoothCloth and FlattenRope, which random starts never show).
    #[serde(default)]
    pub flat_start_share: f64,
    /// Share of actions whose pull is shrunk to a tenth (at most 0.1·γ per axis: 2.4 cm for
    /// the cloth), so fine corrections are in the data.
    #[serde(default)]
    pub small_pull_share: f64,
    /// Share of trajectories that start where an oracle demonstration of one of the scene's
    /// tracking tasks starts (a folded cloth of ClothUnfoldI/II, a looped rope of RopeUnloop),
    /// made afresh from the episode's seed.
    #[serde(default)]
    pub demo_start_share: f64,
    /// Hard negatives per recorded action (0 to 3): from the state before each action, this
    /// many other random actions are simulated and their outcomes stored (the `neg_*` arrays),
    /// so training can ask the model to tell pulls from the same state apart.
    #[serde(default)]
    pub hard_negatives: usize,
}

/// Most hard negatives per action.
pub const MAX_HARD_NEGATIVES: usize = 3;

impl CollectConfig {
    /// The thesis's settings for `scene`: 64 px, picks on the mask, 10 actions per trajectory,
    /// 20 % of trajectories held out.
    pub fn new(scene: Scene, samples: usize, seed: u64) -> Self {
        Self {
            scene,
            samples,
            traj_len: 10,
            domain_randomization: false,
            picks_on_mask: true,
            seed,
            image_size: 64,
            trajectories_per_shard: 32,
            test_fraction: 0.2,
            dynamics: Dynamics::V0,
            flat_start_share: 0.0,
            small_pull_share: 0.0,
            demo_start_share: 0.0,
            hard_negatives: 0,
        }
    }

    /// The registered environment whose random starts and dynamics the dataset samples
    /// (`drape/FlattenRope-v0`, `drape/SmoothCloth-v1`, …).
    pub fn env_id(&self) -> String {
        drape_envs::ids::env_id(self.scene.task_name(), self.dynamics)
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<(), DatasetError> {
        let bad = |m: String| Err(DatasetError::InvalidConfig(m));
        if self.traj_len == 0 {
            return bad("--traj-len must be at least 1".into());
        }
        if self.samples < 2 * (self.traj_len + 1) {
            return bad(format!(
                "--samples {} gives fewer than 2 trajectories of {} observations; ask for at least {}",
                self.samples,
                self.traj_len + 1,
                2 * (self.traj_len + 1)
            ));
        }
        if !self.dynamics.exists_for(self.scene.kind()) {
            let have: Vec<String> = Dynamics::of_scene(self.scene.kind())
                .iter()
                .map(|d| d.to_string())
                .collect();
            return bad(format!(
                "--dynamics {}: the {} scene has no such version; it has {}",
                self.dynamics,
                self.scene.kind().name(),
                have.join(", ")
            ));
        }
        if let Err(e) = self.dynamics.mujoco().require_linked(self.env_id()) {
            return bad(e.to_string());
        }
        for (flag, share) in [
            ("--flat-starts", self.flat_start_share),
            ("--small-pulls", self.small_pull_share),
            ("--demo-starts", self.demo_start_share),
        ] {
            if !(0.0..=1.0).contains(&share) {
                return bad(format!("{flag} {share} must be a share between 0 and 1"));
            }
        }
        if self.flat_start_share + self.demo_start_share > 1.0 {
            return bad(format!(
                "--flat-starts {} and --demo-starts {} add up to more than 1",
                self.flat_start_share, self.demo_start_share
            ));
        }
        if self.hard_negatives > MAX_HARD_NEGATIVES {
            return bad(format!(
                "--hard-negatives {} is too many; use 0 to {MAX_HARD_NEGATIVES} (each one costs a simulated pull per action)",
                self.hard_negatives
            ));
        }
        if self.trajectories_per_shard == 0 {
            return bad("trajectories per shard must be at least 1".into());
        }
        if !(self.test_fraction > 0.0 && self.test_fraction < 1.0) {
            return bad(format!(
                "test fraction {} must lie strictly between 0 and 1",
                self.test_fraction
            ));
        }
        if !(16..=1024).contains(&self.image_size) {
            return bad(format!("image size {} must be 16 to 1024", self.image_size));
        }
        Ok(())
    }

    /// Number of trajectories.
    pub fn trajectories(&self) -> usize {
        self.samples.div_ceil(self.traj_len + 1)
    }

    /// Number of shards.
    pub fn shards(&self) -> usize {
        self.trajectories().div_ceil(self.trajectories_per_shard)
    }

    /// Trajectories in shard `i`.
    pub fn shard_len(&self, i: usize) -> usize {
        let start = i * self.trajectories_per_shard;
        self.trajectories_per_shard
            .min(self.trajectories().saturating_sub(start))
    }

    /// The first difference to `other`, as `name: self vs other`.
    pub fn difference(&self, other: &Self) -> Option<String> {
        let a = serde_json::to_value(self).ok()?;
        let b = serde_json::to_value(other).ok()?;
        let (a, b) = (a.as_object()?, b.as_object()?);
        a.iter()
            .find(|(k, v)| b.get(*k) != Some(*v))
            .map(|(k, v)| format!("{k}: {v} in the folder vs {} now", b[k]))
    }
}

/// The seed of shard `shard` of a dataset with base seed `seed` (SplitMix64 of both).
pub fn shard_seed(seed: u64, shard: usize) -> u64 {
    splitmix(seed ^ splitmix(shard as u64 + 1))
}

/// SplitMix64: a bijective mixer that spreads nearby seeds apart.
pub(crate) fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// One `.npy` file of a shard.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileRecord {
    /// File name inside the dataset folder.
    pub file: String,
    /// Element type.
    pub dtype: DType,
    /// Array shape.
    pub shape: Vec<usize>,
    /// Hex sha256 of the whole file.
    pub sha256: String,
}

/// A finished shard.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardRecord {
    /// Shard number.
    pub index: usize,
    /// The seed it was collected with.
    pub seed: u64,
    /// Global index of its first trajectory.
    pub first_trajectory: usize,
    /// Number of trajectories.
    pub trajectories: usize,
    /// Episodes thrown away because the object left the view or the simulation diverged.
    pub discarded_episodes: usize,
    /// Its arrays by name: `rgb`, `depth`, `mask`, `actions`.
    pub files: BTreeMap<String, FileRecord>,
}

/// The train/test split, as sorted global trajectory indices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Split {
    /// Training trajectories.
    pub train: Vec<usize>,
    /// Held-out trajectories.
    pub test: Vec<usize>,
}

impl Split {
    /// The split of `config`: a seeded permutation of the trajectories, the first
    /// `round(test_fraction · n)` (at least one) held out.
    pub fn of(config: &CollectConfig) -> Self {
        let n = config.trajectories();
        let mut order: Vec<usize> = (0..n).collect();
        order.shuffle(&mut ChaCha8Rng::seed_from_u64(splitmix(
            config.seed ^ 0x5EED_5B17,
        )));
        let n_test = ((n as f64 * config.test_fraction).round() as usize).clamp(1, n - 1);
        let mut test = order[..n_test].to_vec();
        let mut train = order[n_test..].to_vec();
        test.sort_unstable();
        train.sort_unstable();
        Self { train, test }
    }
}

/// Versions of the software that wrote a dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Versions {
    /// `drape-agents` version.
    pub drape_agents: String,
    /// `drape-envs` version.
    pub drape_envs: String,
}

/// The content of `manifest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Always [`FORMAT_NAME`].
    pub format: String,
    /// [`FORMAT_VERSION`] of the writer.
    pub version: u32,
    /// Software versions.
    pub versions: Versions,
    /// The environment id the episodes ran in.
    pub env_id: String,
    /// Collection settings.
    pub config: CollectConfig,
    /// Total trajectories when complete.
    pub trajectories: usize,
    /// Total shards when complete.
    pub shards_total: usize,
    /// Finished shards, by index.
    pub shards: Vec<ShardRecord>,
    /// Train/test split by trajectory.
    pub split: Split,
    /// The part of the dataset this folder collects (`drape collect --part i/n`), absent for
    /// a whole dataset; merged folders are whole.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub part: Option<Part>,
}

impl Manifest {
    /// An empty manifest for a new collection.
    pub fn new(config: &CollectConfig) -> Self {
        Self {
            format: FORMAT_NAME.into(),
            version: FORMAT_VERSION,
            versions: Versions {
                drape_agents: env!("CARGO_PKG_VERSION").into(),
                // The workspace gives all its crates one version.
                drape_envs: env!("CARGO_PKG_VERSION").into(),
            },
            env_id: config.env_id(),
            config: config.clone(),
            trajectories: config.trajectories(),
            shards_total: config.shards(),
            shards: Vec::new(),
            split: Split::of(config),
            part: None,
        }
    }

    /// Whether every shard is finished.
    pub fn is_complete(&self) -> bool {
        self.shards.len() == self.shards_total
    }

    /// Reads and checks `DIR/manifest.json`.
    pub fn read(dir: &Path) -> Result<Self, DatasetError> {
        let path = dir.join(MANIFEST_FILE);
        let text = fs::read_to_string(&path).map_err(|e| DatasetError::io(&path, e))?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| DatasetError::Format {
            path: path.clone(),
            reason: format!("not a dataset manifest ({e})"),
        })?;
        if m.format != FORMAT_NAME {
            return Err(DatasetError::Format {
                path,
                reason: format!("format is '{}', expected '{FORMAT_NAME}'", m.format),
            });
        }
        if m.version != FORMAT_VERSION {
            return Err(DatasetError::Version {
                path,
                found: m.version,
                supported: FORMAT_VERSION,
            });
        }
        Ok(m)
    }

    /// Writes `DIR/manifest.json` atomically.
    pub fn write(&self, dir: &Path) -> Result<(), DatasetError> {
        let path = dir.join(MANIFEST_FILE);
        let tmp = dir.join(format!("{MANIFEST_FILE}.tmp"));
        let text = serde_json::to_string_pretty(self).map_err(|e| DatasetError::Format {
            path: path.clone(),
            reason: format!("cannot serialise the manifest: {e}"),
        })?;
        fs::write(&tmp, text).map_err(|e| DatasetError::io(&tmp, e))?;
        fs::rename(&tmp, &path).map_err(|e| DatasetError::io(&path, e))
    }

    /// Checks every file of `shard` against its record: existence, sha256, dtype and shape.
    pub fn verify_shard(dir: &Path, shard: &ShardRecord) -> Result<(), DatasetError> {
        for rec in shard.files.values() {
            let path = dir.join(&rec.file);
            let actual = sha256_file(&path)?;
            if actual != rec.sha256 {
                return Err(DatasetError::Checksum {
                    path,
                    expected: rec.sha256.clone(),
                    actual,
                });
            }
        }
        Ok(())
    }
}

/// Hex sha256 of a file.
pub fn sha256_file(path: &Path) -> Result<String, DatasetError> {
    let mut f = fs::File::open(path).map_err(|e| DatasetError::io(path, e))?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f.read(&mut buf).map_err(|e| DatasetError::io(path, e))?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// File name of array `name` of shard `index`.
pub fn shard_file(index: usize, name: &str) -> String {
    format!("shard-{index:05}.{name}.npy")
}

/// Path of array `name` of shard `index` in `dir`.
pub fn shard_path(dir: &Path, index: usize, name: &str) -> PathBuf {
    dir.join(shard_file(index, name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_is_disjoint_complete_and_about_80_20() {
        let c = CollectConfig::new(Scene::Rope, 11 * 100, 3);
        let s = Split::of(&c);
        assert_eq!(s.test.len(), 20);
        let mut all: Vec<usize> = s.train.iter().chain(&s.test).copied().collect();
        all.sort_unstable();
        assert_eq!(all, (0..100).collect::<Vec<_>>());
    }

    #[test]
    fn shard_seeds_differ() {
        assert_ne!(shard_seed(0, 0), shard_seed(0, 1));
        assert_ne!(shard_seed(0, 1), shard_seed(1, 0));
    }
}
