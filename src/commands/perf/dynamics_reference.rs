//! The saved reference of `drape perf dynamics` (`--save-reference`, `--reference`): the
//! unchanged scene's starts, pulls and outcomes written by one run, so that another run —
//! another version, or the same version in a build that links another MuJoCo line, which no
//! single process can hold beside the first — measures how far its outcomes land from them.

use std::path::Path;

use anyhow::{Context, Result, bail};
use drape_envs::mujoco_line::MujocoLine;
use drape_envs::physics::Motion;
use drape_envs::scenes::{Dynamics, SceneKind};
use serde::{Deserialize, Serialize};

/// What a saved reference holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// The scene.
    pub scene: SceneKind,
    /// The version whose unchanged scene made the outcomes.
    pub dynamics: Dynamics,
    /// The MuJoCo release of the build that made them (`3.17.0`, `4.2.0`).
    pub mujoco: String,
    /// One start, pull and outcome per saved state.
    pub states: Vec<ReferenceState>,
    /// The oracle's two-pull ClothFold from seeds 0, 1, …: (pulls, folded share of the flat
    /// area); empty for the rope.
    pub folds: Vec<(usize, f64)>,
}

/// One saved state: where the object started, the pull, and where it ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReferenceState {
    /// The start (a random start of the scene's short tasks).
    pub start: Motion,
    /// The pulled vertex.
    pub vertex: usize,
    /// Where it was carried.
    pub place: [f64; 3],
    /// How high it was lifted.
    pub lift: f64,
    /// Every vertex after the pull.
    pub vertices: Vec<[f64; 3]>,
    /// The 64×64 object mask after the pull, row by row.
    pub mask: Vec<u8>,
}

/// The side of a mask saved in a reference.
pub const MASK_SIDE: usize = 64;

impl Reference {
    /// An empty reference of `dynamics`' unchanged `scene` made by this build.
    pub fn new(scene: SceneKind, dynamics: Dynamics) -> Self {
        Reference {
            scene,
            dynamics,
            mujoco: MujocoLine::linked().release().to_string(),
            states: Vec::new(),
            folds: Vec::new(),
        }
    }

    /// How the reports name it: `cloth v0 on MuJoCo 3.17.0`.
    pub fn label(&self) -> String {
        format!(
            "{} {} on MuJoCo {}",
            self.scene.name(),
            self.dynamics,
            self.mujoco
        )
    }

    /// Reads a reference and checks that it can serve `scene` with `states` states and
    /// `fold_seeds` fold seeds.
    pub fn read(path: &Path, scene: SceneKind, states: usize, fold_seeds: u64) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading the reference {}", path.display()))?;
        let reference: Reference = serde_json::from_str(&text).with_context(|| {
            format!(
                "{} is not a reference written by `drape perf dynamics --save-reference`",
                path.display()
            )
        })?;
        if reference.scene != scene {
            bail!(
                "{} is a reference of the {} scene, and --scene is {}: give --scene {}",
                path.display(),
                reference.scene.name(),
                scene.name(),
                reference.scene.name()
            );
        }
        if states > reference.states.len() {
            bail!(
                "{} holds {} states and --states asks for {states}: give --states {} or fewer",
                path.display(),
                reference.states.len(),
                reference.states.len()
            );
        }
        if let Some(i) = reference
            .states
            .iter()
            .position(|s| s.mask.len() != MASK_SIDE * MASK_SIDE)
        {
            bail!(
                "{}: the mask of state {i} has {} values, not {MASK_SIDE}×{MASK_SIDE}",
                path.display(),
                reference.states[i].mask.len()
            );
        }
        if scene == SceneKind::Cloth && fold_seeds as usize > reference.folds.len() {
            bail!(
                "{} holds the folds of {} seeds and --fold-seeds asks for {fold_seeds}: give --fold-seeds {} or fewer",
                path.display(),
                reference.folds.len(),
                reference.folds.len()
            );
        }
        Ok(reference)
    }

    /// Writes the reference as JSON.
    pub fn write(&self, path: &Path) -> Result<()> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(path, serde_json::to_string(self)?)
            .with_context(|| format!("writing the reference {}", path.display()))
    }
}
