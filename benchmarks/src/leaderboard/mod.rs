//! `drape leaderboard`: merges the results files of runs and shards (duplicates of a trial
//! counted once), ranks the agents on each task by mean final IoU, and writes
//! `leaderboard.md`, `leaderboard.csv` and a static `index.html` with plots (IoU over the
//! episode per agent, the hybrids' model-switching histograms) and the runs' rollout GIFs.

mod html;
mod plots;
mod stats;
mod tables;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::{BenchError, Result};
use crate::record::{TrialKey, TrialRecord};
use crate::runner::read_records;

pub use stats::{Summary, summarise};
pub use tables::{to_csv, to_markdown};

/// One agent's line on one task.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// Agent spec.
    pub agent: String,
    /// Whether the agent saw the simulator state.
    pub privileged: bool,
    /// Final IoU statistics.
    pub final_iou: Summary,
    /// Final shape distance statistics (simulator only).
    pub final_shape_distance: Option<Summary>,
    /// Mean IoU with the final goal at the start (the same starts for every agent of a task
    /// with the same trials): what the final IoU has to beat to count as progress.
    pub start_iou: f64,
    /// Statistics of the per-trial gain, final IoU − start IoU (its 95 % CI says whether the
    /// agent beat the start).
    pub gain: Summary,
    /// Share of the actions in which the agent left the object alone (the zero action).
    pub stay_fraction: f64,
    /// IoU with the final goal after each step (step 0 = start) over the trials: mean and
    /// 95 % CI (a trial that ended early counts with its final IoU).
    pub iou_curve: Vec<Summary>,
    /// Per model index: how many steps were planned with it, by tenth of the episode.
    pub switching: Vec<[usize; 10]>,
    /// Latent sizes of the models, by index.
    pub latent_sizes: Vec<usize>,
}

/// The ranked agents of one task, best first.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskBoard {
    /// The env id.
    pub task: String,
    /// Entries ranked by mean final IoU (ties: by name).
    pub entries: Vec<Entry>,
}

/// The leaderboard of a set of records.
#[derive(Debug, Clone, PartialEq)]
pub struct Leaderboard {
    /// One board per task, in task order.
    pub tasks: Vec<TaskBoard>,
    /// Trials merged.
    pub trials: usize,
    /// Duplicate records dropped (a trial present in several files).
    pub duplicates: usize,
    /// Commits and machines the records came from.
    pub provenance: Vec<String>,
}

/// Reads every `*.jsonl` (or gzipped `*.jsonl.gz`) file in `dirs` (or the files themselves)
/// and merges them: the first record of each trial key wins.
pub fn load(dirs: &[PathBuf]) -> Result<(Vec<TrialRecord>, usize)> {
    let mut files = Vec::new();
    for d in dirs {
        if d.is_file() {
            files.push(d.clone());
            continue;
        }
        let rd = std::fs::read_dir(d).map_err(|e| BenchError::io(d, e))?;
        let mut found: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                let name = p
                    .file_name()
                    .map(|n| n.to_string_lossy())
                    .unwrap_or_default();
                name.ends_with(".jsonl") || name.ends_with(".jsonl.gz")
            })
            .collect();
        if found.is_empty() {
            return Err(BenchError::Usage(format!(
                "{} holds no results (*.jsonl or *.jsonl.gz); give the --out folder of a `drape bench` run",
                d.display()
            )));
        }
        found.sort();
        files.extend(found);
    }
    let mut seen: BTreeMap<TrialKey, TrialRecord> = BTreeMap::new();
    let mut duplicates = 0;
    for f in &files {
        for r in read_records(f)? {
            match seen.entry(r.key()) {
                std::collections::btree_map::Entry::Occupied(_) => duplicates += 1,
                std::collections::btree_map::Entry::Vacant(slot) => {
                    slot.insert(r);
                }
            }
        }
    }
    Ok((seen.into_values().collect(), duplicates))
}

/// Ranks `records` (already merged).
pub fn rank(records: &[TrialRecord], duplicates: usize) -> Leaderboard {
    let mut by_task: BTreeMap<&str, BTreeMap<&str, Vec<&TrialRecord>>> = BTreeMap::new();
    for r in records {
        by_task
            .entry(&r.task)
            .or_default()
            .entry(&r.agent)
            .or_default()
            .push(r);
    }
    let order = |t: &str| {
        drape_envs::registry()
            .iter()
            .position(|s| s.id == t)
            .unwrap_or(usize::MAX)
    };
    let mut tasks: Vec<TaskBoard> = by_task
        .into_iter()
        .map(|(task, agents)| {
            let mut entries: Vec<Entry> = agents
                .into_iter()
                .map(|(agent, rs)| entry(agent, &rs))
                .collect();
            entries.sort_by(|a, b| {
                b.final_iou
                    .mean
                    .total_cmp(&a.final_iou.mean)
                    .then(a.agent.cmp(&b.agent))
            });
            TaskBoard {
                task: task.to_string(),
                entries,
            }
        })
        .collect();
    tasks.sort_by_key(|t| (order(&t.task), t.task.clone()));
    let mut provenance: Vec<String> = records
        .iter()
        .map(|r| {
            let p = &r.provenance;
            let built = match (p.build_commit.as_str(), p.build_dirty.as_str()) {
                ("", _) => String::new(),
                (c, "true") => format!(", built from {c} with uncommitted changes"),
                (c, _) => format!(", built from {c}"),
            };
            format!(
                "commit {}{built} on {} ({} runner)",
                p.commit, p.machine, p.runner
            )
        })
        .collect();
    provenance.sort();
    provenance.dedup();
    Leaderboard {
        tasks,
        trials: records.len(),
        duplicates,
        provenance,
    }
}

fn entry(agent: &str, rs: &[&TrialRecord]) -> Entry {
    let finals: Vec<f64> = rs.iter().map(|r| r.final_iou).collect();
    let shapes: Option<Vec<f64>> = rs.iter().map(|r| r.final_shape_distance).collect();
    let len = rs.iter().map(|r| r.steps.len()).max().unwrap_or(0);
    let iou_curve = (0..=len)
        .map(|t| {
            let at = |r: &TrialRecord| match t {
                0 => r.start_iou,
                _ => r.steps.get(t - 1).map_or(r.final_iou, |s| s.iou),
            };
            summarise(&rs.iter().map(|r| at(r)).collect::<Vec<_>>())
        })
        .collect();
    let models = rs
        .iter()
        .flat_map(|r| r.steps.iter().filter_map(|s| s.model))
        .max()
        .map_or(0, |m| m + 1);
    let mut switching = vec![[0usize; 10]; models];
    let mut latent_sizes = vec![0; models];
    for r in rs {
        let n = r.steps.len().max(1);
        for (t, s) in r.steps.iter().enumerate() {
            if let Some(m) = s.model {
                switching[m][(t * 10 / n).min(9)] += 1;
                latent_sizes[m] = s.latent_size.unwrap_or(0);
            }
        }
    }
    let actions: usize = rs.iter().map(|r| r.steps.len()).sum();
    let stays = rs.iter().flat_map(|r| &r.steps).filter(|s| s.stay).count();
    Entry {
        agent: agent.to_string(),
        privileged: rs.iter().any(|r| r.privileged),
        final_iou: summarise(&finals),
        final_shape_distance: shapes.map(|s| summarise(&s)),
        start_iou: rs.iter().map(|r| r.start_iou).sum::<f64>() / rs.len().max(1) as f64,
        gain: summarise(
            &rs.iter()
                .map(|r| r.final_iou - r.start_iou)
                .collect::<Vec<_>>(),
        ),
        stay_fraction: stays as f64 / actions.max(1) as f64,
        iou_curve,
        switching,
        latent_sizes,
    }
}

/// Writes `leaderboard.md`, `leaderboard.csv`, `index.html`, the plots and copies of the
/// rollout GIFs found next to the results into `out`. Returns the Markdown.
pub fn write(board: &Leaderboard, sources: &[PathBuf], out: &Path) -> Result<String> {
    std::fs::create_dir_all(out).map_err(|e| BenchError::io(out, e))?;
    let md = to_markdown(board);
    let put = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| BenchError::io(&p, e))
    };
    put("leaderboard.md", &md)?;
    put("leaderboard.csv", &to_csv(board))?;
    let plots = plots::draw(board, out)?;
    let gifs = html::collect_gifs(sources, out)?;
    put("index.html", &html::page(board, &plots, &gifs))?;
    Ok(md)
}
