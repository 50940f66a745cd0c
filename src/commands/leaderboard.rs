//! `drape leaderboard`: merge results folders (runs and shards), rank, write the tables and
//! the HTML page, print the Markdown.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_bench::leaderboard;

/// Options of `drape leaderboard`.
#[derive(Debug, Args)]
#[command(after_help = "Examples:
  drape leaderboard out/shard-0 out/shard-1 --out out/leaderboard
  drape leaderboard out/short --against mpc:8 --out out/short/leaderboard
  drape leaderboard out/new-models --against-run out/old-models --out out/new-models/leaderboard
  drape leaderboard out/short-test out/tracking-test --publish --out out/board
  drape leaderboard out/tracking-test --publish --brief --out out/board     # without the stage tables
  drape leaderboard out/tracking-dev --calibration --out out/calibration   # are predicted gains real?
Each folder is a `drape bench --out` folder (all its *.jsonl files are read) or a results file.
A trial found in several places is counted once; the same trial with two different records
(runs with other models, say) is refused: give each run its own folder and use --against-run.")]
pub struct LeaderboardArgs {
    /// Results folders or files.
    #[arg(required = true)]
    pub results: Vec<PathBuf>,
    /// Where to write leaderboard.md, leaderboard.csv, index.html, plots/ and rollouts/.
    #[arg(long)]
    pub out: PathBuf,
    /// Also compare every agent with this one (an agent spec as the records name it, e.g.
    /// mpc:8) on the same starts: the paired difference of final IoU with its 95 % CI.
    #[arg(long, value_name = "AGENT", conflicts_with = "against_run")]
    pub against: Option<String>,
    /// Also compare every agent with the same agent in another run's results (a folder or
    /// file, e.g. the same suite with other models; repeat the option to merge several) on the
    /// same starts: the paired difference of final IoU with its 95 % CI. Only agents and tasks
    /// in both are compared.
    #[arg(long, value_name = "RESULTS")]
    pub against_run: Vec<PathBuf>,
    /// Build the board of record: refuse (naming each fix) any record from the dev split,
    /// from a build with uncommitted changes, from more than one agent-code commit, from
    /// another protocol version, or of a learned agent without the sha256 of its weights.
    #[arg(long)]
    pub publish: bool,
    /// Leave out the tracking tasks' stage-by-stage tables (in every output): the rankings,
    /// the paired comparisons and the plots stay. For a board that is read rather than
    /// diagnosed.
    #[arg(long)]
    pub brief: bool,
    /// Add a table of whether the planners' predicted gains are real: each learned agent's
    /// pulls in five groups by predicted gain (its hold's cost minus its pull's), beside what
    /// they did to the IoU with the sub-goal aimed at. The predicted gain above which pulls
    /// gain on average is the hold margin (`/hold=F`) the records call for.
    #[arg(long)]
    pub calibration: bool,
}

/// Builds the leaderboard and prints it.
pub fn run(args: &LeaderboardArgs) -> Result<()> {
    let (records, duplicates) = leaderboard::load(&args.results)?;
    anyhow::ensure!(
        !records.is_empty(),
        "no trial records in {:?}; run `drape bench` first",
        args.results
    );
    let mut splits: Vec<String> = records
        .iter()
        .map(|r| {
            r.split_of_start()
                .map_or("no split".into(), |s| s.to_string())
        })
        .collect();
    splits.sort();
    splits.dedup();
    anyhow::ensure!(
        splits.len() == 1,
        "the records in {:?} start on more than one split ({}): a board ranks one split; give each its own folder (`drape bench --split ... --out`)",
        args.results,
        splits.join(", ")
    );
    if args.publish {
        leaderboard::publish::check(&records)?;
    }
    let mut board = leaderboard::rank(&records, duplicates);
    if args.brief {
        board
            .tasks
            .iter_mut()
            .flat_map(|t| t.entries.iter_mut())
            .for_each(|e| e.stages.clear());
    }
    if args.calibration {
        board.calibration = leaderboard::calibrate(&records);
    }
    if let Some(baseline) = &args.against {
        board.paired = leaderboard::pair_against(&records, baseline)?;
    }
    if !args.against_run.is_empty() {
        let label: Vec<String> = args
            .against_run
            .iter()
            .map(|p| p.display().to_string())
            .collect();
        let label = label.join(" + ");
        let (base, _) = leaderboard::load(&args.against_run)?;
        anyhow::ensure!(
            !base.is_empty(),
            "--against-run {label}: no trial records there; give `drape bench --out` folders or their results files"
        );
        board.paired = leaderboard::pair_runs(&records, &base, &label)?;
    }
    let md = leaderboard::write(&board, &args.results, &args.out)?;
    println!("{md}");
    println!(
        "wrote {}/leaderboard.md, leaderboard.csv and index.html",
        args.out.display()
    );
    Ok(())
}
