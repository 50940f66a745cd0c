//! A goal observation on disk, for a cell whose goal is captured rather than simulated
//! (`drape robot capture-goal` writes one, `drape robot run --goal DIR` reads it).
//!
//! One folder, readable with numpy alone: `goal_rgb.npy` (H, W, 3) `uint8`, `goal_depth.npy`
//! (H, W) `float32` metres, `goal_mask.npy` (H, W) `uint8` (0 or 1), and `goal.json` naming
//! where and when it was captured.

use std::path::Path;

use drape_envs::Observation;
use ndarray::{Array2, Array3};
use ndarray_npy::{ReadNpyExt, WriteNpyExt};
use serde::{Deserialize, Serialize};

use crate::error::{RealError, Result};

/// `goal.json`: where the goal came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalMeta {
    /// The cell it was captured in (its configuration file's stem, or a name given).
    pub cell: String,
    /// Stamp of the frames it was made from (s).
    pub stamp: f64,
    /// Side of the observation (pixels).
    pub image_size: usize,
    /// Object pixels in the mask.
    pub mask_area: usize,
}

const FILES: [&str; 3] = ["goal_rgb.npy", "goal_depth.npy", "goal_mask.npy"];

fn io_err(path: &Path, e: impl std::fmt::Display) -> RealError {
    RealError::Goal(format!("{}: {e}", path.display()))
}

/// Writes `goal` with its `meta` into `dir` (created if missing). Refuses an empty mask: a goal
/// with no object in view would score every observation 0.
pub fn save_goal(goal: &Observation, meta: &GoalMeta, dir: &Path) -> Result<()> {
    if goal.mask_area() == 0 {
        return Err(RealError::Config(
            "the captured goal shows no object (its mask is empty); lay the object out in the camera's crop and capture again".into(),
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    let write = |name: &str, f: &dyn Fn(&mut Vec<u8>) -> std::result::Result<(), String>| {
        let mut bytes = Vec::new();
        f(&mut bytes).map_err(|e| io_err(&dir.join(name), e))?;
        std::fs::write(dir.join(name), bytes).map_err(|e| io_err(&dir.join(name), e))
    };
    write(FILES[0], &|b| {
        goal.rgb.write_npy(b).map_err(|e| e.to_string())
    })?;
    write(FILES[1], &|b| {
        goal.depth.write_npy(b).map_err(|e| e.to_string())
    })?;
    write(FILES[2], &|b| {
        goal.mask.write_npy(b).map_err(|e| e.to_string())
    })?;
    let text = serde_json::to_string_pretty(meta).expect("goal metadata serialises");
    let path = dir.join("goal.json");
    std::fs::write(&path, text).map_err(|e| io_err(&path, e))
}

/// Reads a goal written by [`save_goal`], checking that its arrays agree in size with each
/// other and with `goal.json`.
pub fn load_goal(dir: &Path) -> Result<(Observation, GoalMeta)> {
    let missing = |name: &str, e: &dyn std::fmt::Display| {
        RealError::Goal(format!(
            "{}: {e}; a goal folder holds goal.json and {} (made by `drape robot capture-goal`)",
            dir.join(name).display(),
            FILES.join(", ")
        ))
    };
    let path = dir.join("goal.json");
    let text = std::fs::read_to_string(&path).map_err(|e| missing("goal.json", &e))?;
    let meta: GoalMeta = serde_json::from_str(&text).map_err(|e| missing("goal.json", &e))?;
    let open = |name: &str| std::fs::File::open(dir.join(name)).map_err(|e| missing(name, &e));
    let rgb = Array3::<u8>::read_npy(open(FILES[0])?).map_err(|e| missing(FILES[0], &e))?;
    let depth = Array2::<f32>::read_npy(open(FILES[1])?).map_err(|e| missing(FILES[1], &e))?;
    let mask = Array2::<u8>::read_npy(open(FILES[2])?).map_err(|e| missing(FILES[2], &e))?;
    let n = meta.image_size;
    if rgb.dim() != (n, n, 3) || depth.dim() != (n, n) || mask.dim() != (n, n) {
        return Err(RealError::Goal(format!(
            "{}: the arrays are {:?}, {:?} and {:?} but goal.json says {n}×{n}; capture the goal again",
            dir.display(),
            rgb.dim(),
            depth.dim(),
            mask.dim()
        )));
    }
    Ok((Observation { rgb, depth, mask }, meta))
}
