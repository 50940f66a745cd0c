//! Demonstrations on disk, readable with numpy alone (format in `docs/demonstrations.md`).
//!
//! One directory per demonstration:
//! - `demo.json`: provenance, the start state's simulator part, the actions, the keypoints,
//!   which recorded observations are the sub-goals, and the SHA-256 of every array file;
//! - `recorded_rgb.npy` (M+1, H, W, 3) `uint8`, `recorded_depth.npy` (M+1, H, W) `float32`,
//!   `recorded_mask.npy` (M+1, H, W) `uint8`: the observations in recording order;
//! - `actions.npy` (A, 6) `float32`: the oracle's actions `[u, v, d, Δv, Δu, Δd]`.
//!
//! A set of demonstrations is a directory with a `manifest.json` naming them.

use std::fs;
use std::path::{Path, PathBuf};

use drape_envs::camera::Vec3;
use drape_envs::physics::PhysicsState;
use drape_envs::randomisation::DomainParams;
use drape_envs::tasks::{Direction, Tracking};
use drape_envs::{EnvState, Observation};
use ndarray::{Array1, Array2, Array3, Array4, Axis, s};
use ndarray_npy::{ReadNpyExt, WriteNpyExt};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::demo::{DemoMeta, Demonstration, FORMAT_VERSION};
use crate::error::{OracleError, Result};
use crate::keypoints::Keypoint;
use crate::machine::OracleAction;

/// The simulator part of a start state (the images are in the array files).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StoredStart {
    physics: PhysicsState,
    domain: DomainParams,
    goal_vertices: Vec<Vec3>,
    subgoal_vertices: Vec<Vec<Vec3>>,
    budget: usize,
}

/// `demo.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DemoFile {
    meta: DemoMeta,
    /// Index into the recorded observations of the one the episode starts from.
    start_index: usize,
    /// Indices into the recorded observations of the sub-goals, in order.
    subgoal_indices: Vec<usize>,
    start: StoredStart,
    recorded_vertices: Vec<Vec<Vec3>>,
    actions: Vec<OracleAction>,
    keypoints: Vec<Vec<Keypoint>>,
    /// SHA-256 (hex) of each array file.
    sha256: std::collections::BTreeMap<String, String>,
}

/// One entry of `manifest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManifestEntry {
    /// Directory of the demonstration, relative to the manifest.
    pub dir: String,
    /// Task name.
    pub task: String,
    /// Seed.
    pub seed: u64,
    /// Whether the oracle reached the task's intended configuration.
    pub reached: bool,
}

/// `manifest.json` of a set of demonstrations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Demonstration format version.
    pub format_version: u32,
    /// The demonstrations.
    pub demos: Vec<ManifestEntry>,
}

const ARRAYS: [&str; 4] = [
    "recorded_rgb.npy",
    "recorded_depth.npy",
    "recorded_mask.npy",
    "actions.npy",
];

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OracleError + '_ {
    move |source| OracleError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn corrupt(path: &Path, reason: impl Into<String>) -> OracleError {
    OracleError::Corrupt {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn npy<A: WriteNpyExt>(array: &A) -> Vec<u8> {
    let mut buf = Vec::new();
    array
        .write_npy(&mut buf)
        .expect("writing to memory cannot fail");
    buf
}

/// Writes `demo` into the directory `dir` (created if missing; files are replaced).
pub fn save(demo: &Demonstration, dir: &Path) -> Result<()> {
    fs::create_dir_all(dir).map_err(io(dir))?;
    let n = demo.recorded.len();
    let (h, w) = (demo.recorded[0].height(), demo.recorded[0].width());
    let mut rgb = Array4::<u8>::zeros((n, h, w, 3));
    let mut depth = Array3::<f32>::zeros((n, h, w));
    let mut mask = Array3::<u8>::zeros((n, h, w));
    for (i, o) in demo.recorded.iter().enumerate() {
        rgb.slice_mut(s![i, .., .., ..]).assign(&o.rgb);
        depth.slice_mut(s![i, .., ..]).assign(&o.depth);
        mask.slice_mut(s![i, .., ..]).assign(&o.mask);
    }
    let mut actions = Array2::<f32>::zeros((demo.actions.len(), 6));
    for (i, a) in demo.actions.iter().enumerate() {
        actions
            .row_mut(i)
            .assign(&Array1::from(a.action.0.to_vec()));
    }
    let files = [npy(&rgb), npy(&depth), npy(&mask), npy(&actions)];
    let mut sha256 = std::collections::BTreeMap::new();
    for (name, bytes) in ARRAYS.iter().zip(&files) {
        let path = dir.join(name);
        fs::write(&path, bytes).map_err(io(&path))?;
        sha256.insert(name.to_string(), hex(bytes));
    }
    let tracking = demo
        .start
        .tracking
        .as_ref()
        .expect("a demonstration's start carries its sub-goals");
    let m = demo.meta.stages;
    let (start_index, subgoal_indices) = match demo.meta.direction {
        Direction::Reverse => (m, (0..m).rev().collect()),
        Direction::Forward => (0, (1..=m).collect()),
    };
    let file = DemoFile {
        meta: demo.meta.clone(),
        start_index,
        subgoal_indices,
        start: StoredStart {
            physics: demo.start.physics.clone(),
            domain: demo.start.domain.clone(),
            goal_vertices: demo.start.goal_vertices.clone(),
            subgoal_vertices: tracking.subgoal_vertices.clone(),
            budget: tracking.budget,
        },
        recorded_vertices: demo.recorded_vertices.clone(),
        actions: demo.actions.clone(),
        keypoints: demo.keypoints.clone(),
        sha256,
    };
    let path = dir.join("demo.json");
    let text = serde_json::to_string_pretty(&file).expect("demonstrations serialise");
    fs::write(&path, text).map_err(io(&path))
}

fn read_checked<A: ReadNpyExt>(dir: &Path, name: &str, file: &DemoFile) -> Result<A> {
    let path = dir.join(name);
    let bytes = fs::read(&path).map_err(io(&path))?;
    let want = file
        .sha256
        .get(name)
        .ok_or_else(|| corrupt(&dir.join("demo.json"), format!("no checksum for {name}")))?;
    let got = hex(&bytes);
    if &got != want {
        return Err(corrupt(
            &path,
            format!(
                "checksum mismatch (demo.json says {want}, the file hashes to {got}): the file was changed or truncated; regenerate the demonstration with `drape oracle generate`"
            ),
        ));
    }
    A::read_npy(&bytes[..]).map_err(|e| {
        corrupt(
            &path,
            format!("not a readable .npy array of the expected type: {e}"),
        )
    })
}

/// Reads the demonstration in `dir`, checking every file against its checksum and shape.
pub fn load(dir: &Path) -> Result<Demonstration> {
    let json = dir.join("demo.json");
    let text = fs::read_to_string(&json).map_err(io(&json))?;
    let file: DemoFile = serde_json::from_str(&text).map_err(|e| {
        corrupt(
            &json,
            format!("not a drape demonstration ({e}); write one with `drape oracle generate`"),
        )
    })?;
    if file.meta.format_version != FORMAT_VERSION {
        return Err(corrupt(
            &json,
            format!(
                "format version {} is not supported (this drape reads version {FORMAT_VERSION}); regenerate with `drape oracle generate`",
                file.meta.format_version
            ),
        ));
    }
    let rgb: Array4<u8> = read_checked(dir, ARRAYS[0], &file)?;
    let depth: Array3<f32> = read_checked(dir, ARRAYS[1], &file)?;
    let mask: Array3<u8> = read_checked(dir, ARRAYS[2], &file)?;
    let actions: Array2<f32> = read_checked(dir, ARRAYS[3], &file)?;
    let m = file.meta.stages;
    let (n, h, w, c) = rgb.dim();
    let shape_err = |name: &str, got: String, want: String| {
        corrupt(
            &dir.join(name),
            format!("shape {got}, expected {want} for {m} stages"),
        )
    };
    if n != m + 1 || c != 3 {
        return Err(shape_err(
            ARRAYS[0],
            format!("{:?}", rgb.dim()),
            format!("({}, H, W, 3)", m + 1),
        ));
    }
    if depth.dim() != (n, h, w) {
        return Err(shape_err(
            ARRAYS[1],
            format!("{:?}", depth.dim()),
            format!("({n}, {h}, {w})"),
        ));
    }
    if mask.dim() != (n, h, w) {
        return Err(shape_err(
            ARRAYS[2],
            format!("{:?}", mask.dim()),
            format!("({n}, {h}, {w})"),
        ));
    }
    if actions.dim() != (file.actions.len(), 6) {
        return Err(shape_err(
            ARRAYS[3],
            format!("{:?}", actions.dim()),
            format!("({}, 6)", file.actions.len()),
        ));
    }
    let index_ok = file.start_index <= m
        && file.subgoal_indices.len() == m
        && file.subgoal_indices.iter().all(|&i| i <= m)
        && file.start.subgoal_vertices.len() == m
        && file.recorded_vertices.len() == n;
    if !index_ok {
        return Err(corrupt(
            &json,
            "the start/sub-goal indices or vertex lists do not match the number of stages",
        ));
    }
    let recorded: Vec<Observation> = (0..n)
        .map(|i| Observation {
            rgb: rgb.index_axis(Axis(0), i).to_owned(),
            depth: depth.index_axis(Axis(0), i).to_owned(),
            mask: mask.index_axis(Axis(0), i).to_owned(),
        })
        .collect();
    let mut oracle_actions = file.actions.clone();
    for (a, row) in oracle_actions.iter_mut().zip(actions.rows()) {
        let values: Vec<f32> = row.to_vec();
        if values != a.action.0 {
            return Err(corrupt(
                &json,
                "actions in demo.json and actions.npy differ",
            ));
        }
        a.action = drape_envs::PickPull::from_slice(&values)
            .map_err(|e| corrupt(&dir.join(ARRAYS[3]), e.to_string()))?;
    }
    let subgoals: Vec<Observation> = file
        .subgoal_indices
        .iter()
        .map(|&i| recorded[i].clone())
        .collect();
    let start = EnvState {
        physics: file.start.physics,
        domain: file.start.domain,
        goal_vertices: file.start.goal_vertices,
        goal: subgoals.last().expect("m ≥ 1").clone(),
        elapsed_steps: 0,
        tracking: Some(Tracking {
            subgoals,
            subgoal_vertices: file.start.subgoal_vertices,
            budget: file.start.budget,
        }),
    };
    Ok(Demonstration {
        meta: file.meta,
        start_obs: recorded[file.start_index].clone(),
        start,
        recorded,
        recorded_vertices: file.recorded_vertices,
        actions: oracle_actions,
        keypoints: file.keypoints,
    })
}

/// Writes `manifest.json` into `dir`.
pub fn save_manifest(manifest: &Manifest, dir: &Path) -> Result<()> {
    let path = dir.join("manifest.json");
    let text = serde_json::to_string_pretty(manifest).expect("manifests serialise");
    fs::write(&path, text).map_err(io(&path))
}

/// Reads the manifest of a demonstration set.
pub fn load_manifest(dir: &Path) -> Result<Manifest> {
    let path = dir.join("manifest.json");
    let text = fs::read_to_string(&path).map_err(io(&path))?;
    serde_json::from_str(&text).map_err(|e| {
        corrupt(
            &path,
            format!("not a demonstration manifest ({e}); write one with `drape oracle generate`"),
        )
    })
}

/// Reads every demonstration of the set in `dir`.
pub fn load_dir(dir: &Path) -> Result<Vec<Demonstration>> {
    let manifest = load_manifest(dir)?;
    if manifest.demos.is_empty() {
        return Err(corrupt(
            &dir.join("manifest.json"),
            "the manifest lists no demonstrations",
        ));
    }
    manifest
        .demos
        .iter()
        .map(|e| load(&dir.join(&e.dir)))
        .collect()
}

/// The directory name of the demonstration of `task` with `seed`.
pub fn demo_dir_name(task: &str, seed: u64) -> PathBuf {
    PathBuf::from(format!("{task}-{seed:04}"))
}
