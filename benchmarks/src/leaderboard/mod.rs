//! `drape leaderboard`: merges the results files of runs and shards (duplicates of a trial
//! counted once), ranks the agents on each task by mean final IoU, and writes
//! `leaderboard.md`, `leaderboard.csv` and a static `index.html` with plots (IoU over the
//! episode per agent, the hybrids' model-switching histograms) and the runs' rollout GIFs.

mod calibration;
mod html;
mod paired;
mod plots;
pub mod publish;
mod stages;
mod stats;
mod tables;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::{BenchError, Result};
use crate::record::{TrialKey, TrialRecord};
use crate::runner::read_records;

pub use calibration::{Calibration, GainGroup, calibrate};
pub use paired::{Baseline, Paired, pair_against, pair_runs};
pub use stages::Stage;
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
    /// A tracking task's sub-goals, stage by stage (empty on short-horizon tasks).
    pub stages: Vec<Stage>,
}

/// The ranked agents of one task on one backend, best first.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskBoard {
    /// The env id.
    pub task: String,
    /// The robot cell the trials ran in (`None`: the simulator).
    pub cell: Option<String>,
    /// Entries ranked by mean final IoU (ties: by name).
    pub entries: Vec<Entry>,
}

impl TaskBoard {
    /// The heading: the task, and the cell for trials on a robot.
    pub fn title(&self) -> String {
        match &self.cell {
            None => self.task.clone(),
            Some(c) => format!("{} on the robot cell {c}", self.task),
        }
    }

    /// A file-name stem: the task's short name, and the cell's.
    pub fn slug(&self) -> String {
        slug(&self.task, self.cell.as_deref())
    }
}

/// The file-name stem of a task's trials on the simulator (`cell` `None`) or a cell: where
/// plots go and where the leaderboard looks for rollout GIFs (`rollouts/<slug>/`).
pub fn slug(task: &str, cell: Option<&str>) -> String {
    let short = plots::short(task);
    match cell {
        None => short,
        Some(c) => format!("{short}-cell-{}", crate::spec::file_stem(c)),
    }
}

/// One agent on one task, in the simulator and on a robot cell: the same agent's gain over
/// the start in both.
#[derive(Debug, Clone, PartialEq)]
pub struct SimVsReal {
    /// The env id.
    pub task: String,
    /// The agent spec.
    pub agent: String,
    /// The cell.
    pub cell: String,
    /// Mean start IoU in the simulator.
    pub sim_start: f64,
    /// Gain over the start in the simulator.
    pub sim: Summary,
    /// Mean start IoU on the cell.
    pub real_start: f64,
    /// Gain over the start on the cell.
    pub real: Summary,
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
    /// Every (task, agent) with trials both in the simulator and on a cell.
    pub sim_vs_real: Vec<SimVsReal>,
    /// Every agent against a baseline on the same starts (empty unless asked for with
    /// [`pair_against`] or [`pair_runs`]).
    pub paired: Vec<Paired>,
    /// Every learned agent's pulls by predicted gain beside what they did (empty unless asked
    /// for with [`calibrate`]).
    pub calibration: Vec<Calibration>,
}

/// Reads every `*.jsonl` (or gzipped `*.jsonl.gz`) file in `dirs` (or the files themselves)
/// and merges them: a trial found in several files (a resumed run, a shard copied twice)
/// counts once. Two records of one trial key with different outcomes come from different
/// runs (other models, other code) and are an error naming both files, never a silent pick.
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
    let mut seen: BTreeMap<TrialKey, (TrialRecord, &Path)> = BTreeMap::new();
    let mut duplicates = 0;
    for f in &files {
        for r in read_records(f)? {
            match seen.entry(r.key()) {
                std::collections::btree_map::Entry::Occupied(first) => {
                    let (kept, from) = first.get();
                    if !kept.outcome_eq(&r) {
                        return Err(conflict(kept, &r, from, f));
                    }
                    duplicates += 1;
                }
                std::collections::btree_map::Entry::Vacant(slot) => {
                    slot.insert((r, f.as_path()));
                }
            }
        }
    }
    Ok((seen.into_values().map(|(r, _)| r).collect(), duplicates))
}

/// The error for one trial recorded twice with different outcomes.
fn conflict(kept: &TrialRecord, other: &TrialRecord, first: &Path, second: &Path) -> BenchError {
    BenchError::Usage(format!(
        "{} and {} both hold trial {} of {} on {} (suite {}) but the records differ (final IoU {:.4} and {:.4}): they come from different runs, e.g. with other models; keep each run in its own folder and compare them with `drape leaderboard RUN --against-run OTHER`",
        first.display(),
        second.display(),
        kept.trial,
        kept.agent,
        kept.task,
        kept.suite,
        kept.final_iou,
        other.final_iou
    ))
}

/// The trials of each (task, cell) and agent: what one board's entries, and one paired
/// comparison, are made of.
type ByTaskAndAgent<'a> =
    BTreeMap<(&'a str, Option<&'a str>), BTreeMap<&'a str, Vec<&'a TrialRecord>>>;

/// `records` grouped by task and robot cell (`None`: the simulator), then by agent.
fn by_task_and_agent(records: &[TrialRecord]) -> ByTaskAndAgent<'_> {
    let mut by_task = ByTaskAndAgent::new();
    for r in records {
        by_task
            .entry((&r.task, r.cell.as_ref().map(|c| c.name.as_str())))
            .or_default()
            .entry(&r.agent)
            .or_default()
            .push(r);
    }
    by_task
}

/// Ranks `records` (already merged).
pub fn rank(records: &[TrialRecord], duplicates: usize) -> Leaderboard {
    let by_task = by_task_and_agent(records);
    let order = |t: &str| {
        drape_envs::registry()
            .iter()
            .position(|s| s.id == t)
            .unwrap_or(usize::MAX)
    };
    let mut tasks: Vec<TaskBoard> = by_task
        .into_iter()
        .map(|((task, cell), agents)| {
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
                cell: cell.map(str::to_string),
                entries,
            }
        })
        .collect();
    tasks.sort_by_key(|t| (order(&t.task), t.task.clone(), t.cell.clone()));
    let sim_vs_real = pair_sim_and_real(&tasks);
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
        sim_vs_real,
        paired: Vec::new(),
        calibration: Vec::new(),
    }
}

/// The entries of one agent on one task in the simulator and on each cell.
fn pair_sim_and_real(tasks: &[TaskBoard]) -> Vec<SimVsReal> {
    let mut pairs = Vec::new();
    for real in tasks.iter().filter(|t| t.cell.is_some()) {
        let Some(sim) = tasks
            .iter()
            .find(|t| t.task == real.task && t.cell.is_none())
        else {
            continue;
        };
        for r in &real.entries {
            if let Some(s) = sim.entries.iter().find(|s| s.agent == r.agent) {
                pairs.push(SimVsReal {
                    task: real.task.clone(),
                    agent: r.agent.clone(),
                    cell: real.cell.clone().expect("filtered"),
                    sim_start: s.start_iou,
                    sim: s.gain,
                    real_start: r.start_iou,
                    real: r.gain,
                });
            }
        }
    }
    pairs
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
        stay_fraction: stay_share(rs.iter().copied()),
        iou_curve,
        switching,
        latent_sizes,
        stages: stages::stages(rs),
    }
}

/// The share of the actions of `trials` in which the agent left the object alone.
fn stay_share<'a>(trials: impl Iterator<Item = &'a TrialRecord>) -> f64 {
    let (mut stays, mut actions) = (0usize, 0usize);
    for r in trials {
        stays += r.steps.iter().filter(|s| s.stay).count();
        actions += r.steps.len();
    }
    stays as f64 / actions.max(1) as f64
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

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::record::{Backend, CellRun, FORMAT_VERSION, Provenance, Timing};

    pub(super) fn record(
        agent: &str,
        trial: usize,
        start: f64,
        end: f64,
        cell: Option<&str>,
    ) -> TrialRecord {
        TrialRecord {
            format: FORMAT_VERSION,
            suite: "robot".into(),
            task: "drape/SmoothCloth-v0".into(),
            backend: if cell.is_some() {
                Backend::Real
            } else {
                Backend::Sim
            },
            cell: cell.map(|c| CellRun {
                name: c.into(),
                bag: None,
            }),
            agent: agent.into(),
            agent_name: agent.into(),
            agent_config: serde_json::json!({}),
            privileged: false,
            trial,
            split: None,
            protocol: None,
            weights: Default::default(),
            env_seed: trial as u64,
            agent_seed: 0,
            start_iou: start,
            final_iou: end,
            start_shape_distance: None,
            final_shape_distance: None,
            steps: Vec::new(),
            timing: Timing::default(),
            provenance: Provenance::default(),
        }
    }

    #[test]
    fn merging_counts_a_repeated_trial_once_and_refuses_two_outcomes_of_one_trial() {
        let dir =
            std::env::temp_dir().join(format!("drape-leaderboard-merge-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let write = |name: &str, records: &[TrialRecord]| {
            let lines: Vec<String> = records
                .iter()
                .map(|r| serde_json::to_string(r).unwrap())
                .collect();
            let path = dir.join(name);
            std::fs::write(&path, lines.join("\n") + "\n").unwrap();
            path
        };
        let mut resumed = record("mpc:8", 0, 0.5, 0.6, None);
        resumed.timing.trial_s = 9.0; // timing and provenance are not the outcome
        let a = write("a.jsonl", &[record("mpc:8", 0, 0.5, 0.6, None)]);
        let b = write("b.jsonl", &[resumed, record("mpc:8", 1, 0.5, 0.7, None)]);
        let (records, duplicates) = load(&[a.clone(), b]).unwrap();
        assert_eq!((records.len(), duplicates), (2, 1));

        // the same trial with another outcome: another run, never merged silently
        let other = write("other-models.jsonl", &[record("mpc:8", 0, 0.5, 0.9, None)]);
        let err = load(&[a, other]).unwrap_err().to_string();
        assert!(
            err.contains("a.jsonl")
                && err.contains("other-models.jsonl")
                && err.contains("trial 0 of mpc:8")
                && err.contains("0.6000 and 0.9000")
                && err.contains("--against-run"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn cell_trials_rank_apart_and_pair_with_the_simulators() {
        let records = [
            record("mpc:8", 0, 0.6, 0.7, None),
            record("mpc:8", 1, 0.6, 0.8, None),
            record("mpc:8", 0, 0.6, 0.5, Some("bench")),
            record("mpc:8", 1, 0.6, 0.6, Some("bench")),
            record("random", 0, 0.6, 0.4, Some("bench")),
        ];
        let board = rank(&records, 0);
        let titles: Vec<String> = board.tasks.iter().map(TaskBoard::title).collect();
        assert_eq!(
            titles,
            [
                "drape/SmoothCloth-v0",
                "drape/SmoothCloth-v0 on the robot cell bench"
            ]
        );
        assert_eq!(board.tasks[1].slug(), "SmoothCloth-cell-bench");
        // random ran only on the cell: no pair
        assert_eq!(board.sim_vs_real.len(), 1);
        let p = &board.sim_vs_real[0];
        assert_eq!((p.agent.as_str(), p.cell.as_str()), ("mpc:8", "bench"));
        assert!((p.sim.mean - 0.15).abs() < 1e-12 && (p.real.mean + 0.05).abs() < 1e-12);
        assert_eq!((p.sim.n, p.real.n), (2, 2));
        let md = to_markdown(&board);
        assert!(md.contains("## Sim vs real"), "{md}");
        assert!(
            md.contains("| drape/SmoothCloth-v0 | mpc:8 | bench | 0.600 | +0.150 ± "),
            "{md}"
        );
        assert!(md.contains("| -0.200 |"), "{md}");
        // the same trial index on the simulator and on the cell are different trials
        let keys: std::collections::BTreeSet<TrialKey> = records.iter().map(|r| r.key()).collect();
        assert_eq!(keys.len(), records.len());
    }
}
