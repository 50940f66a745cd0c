//! Joining the parts of a dataset (`drape collect --part i/n` on several machines) into one
//! folder with one manifest.
//!
//! Every shard is verified against its part's checksums before it is copied, and again after;
//! the parts must have been collected with the same settings. Merging into a folder that
//! already holds shards of the same dataset adds to it (a shard present on both sides must have
//! the same checksums), so parts can be merged as they finish. Nothing is moved or deleted: the
//! parts stay as they were (on one file system the merged folder hard-links their files).

use std::fs;
use std::path::{Path, PathBuf};

use super::error::DatasetError;
use super::manifest::{MANIFEST_FILE, Manifest, ShardRecord};

/// What [`merge`] did.
#[derive(Debug, Clone)]
pub struct MergeReport {
    /// The merged manifest.
    pub manifest: Manifest,
    /// Shards copied by this call.
    pub copied: usize,
    /// Shards already in the output with the same checksums.
    pub already_there: usize,
    /// Indices of the shards the dataset still lacks (empty when it is complete).
    pub missing: Vec<usize>,
}

/// Merges the dataset parts in `parts` into `out` (created if missing).
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<MergeReport, DatasetError> {
    let Some(first) = parts.first() else {
        return Err(DatasetError::InvalidConfig(
            "give at least one part folder to merge".into(),
        ));
    };
    let reference = Manifest::read(first)?;
    fs::create_dir_all(out).map_err(|e| DatasetError::io(out, e))?;
    let mut merged = if out.join(MANIFEST_FILE).exists() {
        let m = Manifest::read(out)?;
        same_dataset(&m, &reference, out, first)?;
        m
    } else {
        Manifest {
            shards: Vec::new(),
            part: None,
            ..reference.clone()
        }
    };
    merged.part = None;
    let (mut copied, mut already_there) = (0, 0);
    for dir in parts {
        let m = Manifest::read(dir)?;
        same_dataset(&reference, &m, first, dir)?;
        for shard in &m.shards {
            Manifest::verify_shard(dir, shard)?;
            match merged.shards.iter().find(|s| s.index == shard.index) {
                Some(have) if have.files == shard.files => already_there += 1,
                Some(_) => {
                    return Err(DatasetError::ConfigMismatch {
                        path: dir.join(MANIFEST_FILE),
                        difference: format!(
                            "shard {} has other checksums than the one already in {}; the parts come from different collections",
                            shard.index,
                            out.display()
                        ),
                    });
                }
                None => {
                    copy_shard(dir, out, shard)?;
                    merged.shards.push(shard.clone());
                    copied += 1;
                }
            }
        }
    }
    merged.shards.sort_by_key(|s| s.index);
    merged.write(out)?;
    let missing = (0..merged.shards_total)
        .filter(|i| !merged.shards.iter().any(|s| s.index == *i))
        .collect();
    Ok(MergeReport {
        manifest: merged,
        copied,
        already_there,
        missing,
    })
}

/// Refuses `b` (from `b_dir`) unless it is a part of the same dataset as `a` (from `a_dir`).
fn same_dataset(
    a: &Manifest,
    b: &Manifest,
    a_dir: &Path,
    b_dir: &Path,
) -> Result<(), DatasetError> {
    let differs = |difference: String| DatasetError::ConfigMismatch {
        path: b_dir.join(MANIFEST_FILE),
        difference: format!("{difference} (against {})", a_dir.display()),
    };
    if let Some(d) = a.config.difference(&b.config) {
        return Err(differs(d));
    }
    if a.env_id != b.env_id || a.version != b.version {
        return Err(differs(format!(
            "{} format {} vs {} format {}",
            a.env_id, a.version, b.env_id, b.version
        )));
    }
    Ok(())
}

/// Copies the files of `shard` from `from` to `to` through temporary names and checks them.
/// On one file system a file is hard-linked instead of copied: shard files are never written
/// again once their manifest names them (collection writes a new file and renames it), so the
/// link is the copy without the disk space — a thesis-scale set is tens of GB, and a copy next
/// to its parts would need as much again. Elsewhere (another disk, a file system without links)
/// it is copied.
fn copy_shard(from: &Path, to: &Path, shard: &ShardRecord) -> Result<(), DatasetError> {
    for rec in shard.files.values() {
        let (src, dst) = (from.join(&rec.file), to.join(&rec.file));
        let tmp = to.join(format!("{}.tmp", rec.file));
        let _ = fs::remove_file(&tmp);
        if fs::hard_link(&src, &tmp).is_err() {
            fs::copy(&src, &tmp).map_err(|e| DatasetError::io(&src, e))?;
        }
        fs::rename(&tmp, &dst).map_err(|e| DatasetError::io(&dst, e))?;
    }
    Manifest::verify_shard(to, shard)
}
