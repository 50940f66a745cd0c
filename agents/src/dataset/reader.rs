//! Loading a collected dataset into memory, with every shard checked against the manifest
//! (sha256, dtype, shape) before use.

use std::path::{Path, PathBuf};

use super::error::DatasetError;
use super::manifest::{Manifest, ShardRecord};
use super::npy::{self, NpyArray};

/// Which image planes a load keeps in memory. The masks and actions are always kept; a model
/// that reads colour alone needs no depth frames, which are half of a dataset's bytes (a 220k
/// rope set with three hard negatives holds 27 GB of frames, 13 GB of them depth).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Planes {
    /// Keep the colour frames.
    pub rgb: bool,
    /// Keep the depth frames.
    pub depth: bool,
}

impl Planes {
    /// Every plane.
    pub const ALL: Planes = Planes {
        rgb: true,
        depth: true,
    };
}

/// A dataset in memory: all trajectories of all shards, in global trajectory order.
#[derive(Debug, Clone)]
pub struct Dataset {
    /// The manifest it was read from.
    pub manifest: Manifest,
    /// The folder it was read from.
    pub dir: PathBuf,
    /// `[trajectories, traj_len + 1, size, size, 3]` colour frames.
    rgb: Vec<u8>,
    /// `[trajectories, traj_len + 1, size, size]` depth frames in metres.
    depth: Vec<f32>,
    /// The planes kept (the others' vectors are empty).
    planes: Planes,
    /// Each trajectory's smallest and largest depth over its frames, kept with or without the
    /// depth frames (the training split's range normalises a model's depth input and is part
    /// of its settings).
    depth_ranges: Vec<(f32, f32)>,
    /// `[trajectories, traj_len + 1, size, size]` object masks.
    mask: Vec<u8>,
    /// `[trajectories, traj_len, 6]` pick-pull actions.
    actions: Vec<f32>,
    /// `[trajectories, traj_len, hard_negatives, size, size, 3]` colour frames of the hard
    /// negatives (empty without them); depth, masks and actions alike.
    neg_rgb: Vec<u8>,
    neg_depth: Vec<f32>,
    neg_mask: Vec<u8>,
    neg_actions: Vec<f32>,
}

impl Dataset {
    /// Reads a complete dataset from `dir`, every plane.
    pub fn load(dir: &Path) -> Result<Self, DatasetError> {
        Self::load_planes(dir, Planes::ALL)
    }

    /// Reads a complete dataset from `dir`, keeping only the image planes in `planes`: every
    /// shard is still checked in full, and the depth ranges are kept either way.
    pub fn load_planes(dir: &Path, planes: Planes) -> Result<Self, DatasetError> {
        let manifest = Manifest::read(dir)?;
        if let Some(part) = manifest.part {
            return Err(DatasetError::Incomplete {
                path: dir.to_path_buf(),
                reason: format!(
                    "this folder holds part {part} of a dataset ({} of its {} shards); merge the parts into one folder with `drape collect-merge --out DIR PART_DIR...`",
                    manifest.shards.len(),
                    manifest.shards_total
                ),
            });
        }
        if !manifest.is_complete() {
            return Err(DatasetError::Incomplete {
                path: dir.to_path_buf(),
                reason: format!(
                    "only {} of {} shards are finished; run the same `drape collect` command again to finish it",
                    manifest.shards.len(),
                    manifest.shards_total
                ),
            });
        }
        let c = &manifest.config;
        let frame = c.image_size * c.image_size;
        let frames = manifest.trajectories * (c.traj_len + 1);
        let mut ds = Dataset {
            dir: dir.to_path_buf(),
            rgb: Vec::with_capacity(if planes.rgb { frames * frame * 3 } else { 0 }),
            depth: Vec::with_capacity(if planes.depth { frames * frame } else { 0 }),
            planes,
            depth_ranges: Vec::with_capacity(manifest.trajectories),
            mask: Vec::with_capacity(frames * frame),
            actions: Vec::with_capacity(manifest.trajectories * c.traj_len * 6),
            neg_rgb: Vec::new(),
            neg_depth: Vec::new(),
            neg_mask: Vec::new(),
            neg_actions: Vec::new(),
            manifest: manifest.clone(),
        };
        for (i, shard) in manifest.shards.iter().enumerate() {
            if shard.index != i || shard.trajectories != c.shard_len(i) {
                return Err(DatasetError::Incomplete {
                    path: dir.to_path_buf(),
                    reason: format!(
                        "the manifest's shard list is inconsistent at shard {i}; collect the dataset again"
                    ),
                });
            }
            Manifest::verify_shard(dir, shard)?;
            let rgb = read_checked(dir, shard, "rgb", c, 3)?;
            if planes.rgb {
                ds.rgb.extend_from_slice(rgb.as_u8().unwrap_or(&[]));
            }
            ds.mask.extend_from_slice(
                read_checked(dir, shard, "mask", c, 0)?
                    .as_u8()
                    .unwrap_or(&[]),
            );
            let depth = read_checked(dir, shard, "depth", c, 0)?
                .to_f32()
                .unwrap_or_default();
            ds.depth_ranges
                .extend(depth.chunks(frame * (c.traj_len + 1)).map(value_range));
            if planes.depth {
                ds.depth.extend(depth);
            }
            ds.actions.extend(
                read_checked(dir, shard, "actions", c, 0)?
                    .to_f32()
                    .unwrap_or_default(),
            );
            if c.hard_negatives > 0 {
                let rgb = read_checked(dir, shard, "neg_rgb", c, 3)?;
                if planes.rgb {
                    ds.neg_rgb.extend_from_slice(rgb.as_u8().unwrap_or(&[]));
                }
                let depth = read_checked(dir, shard, "neg_depth", c, 0)?;
                if planes.depth {
                    ds.neg_depth.extend(depth.to_f32().unwrap_or_default());
                }
                ds.neg_mask.extend_from_slice(
                    read_checked(dir, shard, "neg_mask", c, 0)?
                        .as_u8()
                        .unwrap_or(&[]),
                );
                ds.neg_actions.extend(
                    read_checked(dir, shard, "neg_actions", c, 0)?
                        .to_f32()
                        .unwrap_or_default(),
                );
            }
        }
        Ok(ds)
    }

    /// Number of trajectories.
    pub fn trajectories(&self) -> usize {
        self.manifest.trajectories
    }

    /// Actions per trajectory.
    pub fn traj_len(&self) -> usize {
        self.manifest.config.traj_len
    }

    /// Side of the square images in pixels.
    pub fn image_size(&self) -> usize {
        self.manifest.config.image_size
    }

    fn frame_index(&self, traj: usize, t: usize) -> usize {
        traj * (self.traj_len() + 1) + t
    }

    /// Colour frame `t` of trajectory `traj`, `size × size × 3`; empty when the load left the
    /// colour frames out ([`Dataset::load_planes`]).
    pub fn rgb(&self, traj: usize, t: usize) -> &[u8] {
        if !self.planes.rgb {
            return &[];
        }
        let n = self.image_size() * self.image_size() * 3;
        let i = self.frame_index(traj, t) * n;
        &self.rgb[i..i + n]
    }

    /// Depth frame `t` of trajectory `traj` in metres, `size × size`; empty when the load left
    /// the depth frames out ([`Dataset::load_planes`]).
    pub fn depth(&self, traj: usize, t: usize) -> &[f32] {
        if !self.planes.depth {
            return &[];
        }
        let n = self.image_size() * self.image_size();
        let i = self.frame_index(traj, t) * n;
        &self.depth[i..i + n]
    }

    /// Object mask `t` of trajectory `traj`, `size × size`.
    pub fn mask(&self, traj: usize, t: usize) -> &[u8] {
        let n = self.image_size() * self.image_size();
        let i = self.frame_index(traj, t) * n;
        &self.mask[i..i + n]
    }

    /// Action `t` (taken between frames `t` and `t + 1`) of trajectory `traj`.
    pub fn action(&self, traj: usize, t: usize) -> &[f32] {
        let i = (traj * self.traj_len() + t) * 6;
        &self.actions[i..i + 6]
    }

    /// Hard negatives per action (0 when the dataset has none).
    pub fn hard_negatives(&self) -> usize {
        self.manifest.config.hard_negatives
    }

    fn negative_index(&self, traj: usize, t: usize, j: usize) -> usize {
        (traj * self.traj_len() + t) * self.hard_negatives() + j
    }

    /// Colour frame of hard negative `j` of action `t` of trajectory `traj`: where another
    /// random action from frame `t` left the object; empty without the colour plane.
    pub fn negative_rgb(&self, traj: usize, t: usize, j: usize) -> &[u8] {
        if !self.planes.rgb {
            return &[];
        }
        let n = self.image_size() * self.image_size() * 3;
        let i = self.negative_index(traj, t, j) * n;
        &self.neg_rgb[i..i + n]
    }

    /// Depth frame of hard negative `j` of action `t` of trajectory `traj`, in metres; empty
    /// without the depth plane.
    pub fn negative_depth(&self, traj: usize, t: usize, j: usize) -> &[f32] {
        if !self.planes.depth {
            return &[];
        }
        let n = self.image_size() * self.image_size();
        let i = self.negative_index(traj, t, j) * n;
        &self.neg_depth[i..i + n]
    }

    /// Object mask of hard negative `j` of action `t` of trajectory `traj`.
    pub fn negative_mask(&self, traj: usize, t: usize, j: usize) -> &[u8] {
        let n = self.image_size() * self.image_size();
        let i = self.negative_index(traj, t, j) * n;
        &self.neg_mask[i..i + n]
    }

    /// The action of hard negative `j` of action `t` of trajectory `traj`.
    pub fn negative_action(&self, traj: usize, t: usize, j: usize) -> &[f32] {
        let i = self.negative_index(traj, t, j) * 6;
        &self.neg_actions[i..i + 6]
    }

    /// Smallest and largest depth over the frames of the given trajectories (for
    /// normalisation), with or without the depth plane in memory.
    pub fn depth_range(&self, trajectories: &[usize]) -> (f32, f32) {
        trajectories
            .iter()
            .map(|&tr| self.depth_ranges[tr])
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), (l, h)| {
                (lo.min(l), hi.max(h))
            })
    }
}

/// The smallest and largest of `values` (∞ and −∞ for none).
fn value_range(values: &[f32]) -> (f32, f32) {
    values
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &d| {
            (lo.min(d), hi.max(d))
        })
}

/// Reads one array of a shard and checks dtype and shape against the manifest and the
/// collection settings.
fn read_checked(
    dir: &Path,
    shard: &ShardRecord,
    name: &str,
    c: &super::manifest::CollectConfig,
    channels: usize,
) -> Result<NpyArray, DatasetError> {
    let missing = || DatasetError::Format {
        path: dir.join(super::manifest::MANIFEST_FILE),
        reason: format!("shard {} has no '{name}' array", shard.index),
    };
    let rec = shard.files.get(name).ok_or_else(missing)?;
    let path = dir.join(&rec.file);
    let a = npy::read(&path)?;
    let (n, t, s) = (shard.trajectories, c.traj_len, c.image_size);
    let m = c.hard_negatives;
    let mut expected = match name {
        "actions" => vec![n, t, 6],
        "neg_actions" => vec![n, t, m, 6],
        _ if name.starts_with("neg_") => vec![n, t, m, s, s],
        _ => vec![n, t + 1, s, s],
    };
    if channels > 0 {
        expected.push(channels);
    }
    if a.dtype != rec.dtype {
        return Err(DatasetError::Shape {
            path,
            what: "dtype",
            expected: format!("{:?}", rec.dtype),
            actual: format!("{:?}", a.dtype),
        });
    }
    if a.shape != expected || rec.shape != expected {
        return Err(DatasetError::Shape {
            path,
            what: "shape",
            expected: format!("{expected:?}"),
            actual: format!("{:?}", a.shape),
        });
    }
    Ok(a)
}
