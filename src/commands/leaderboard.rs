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
Each folder is a `drape bench --out` folder (all its *.jsonl files are read) or a results file.
A trial found in several places is counted once.")]
pub struct LeaderboardArgs {
    /// Results folders or files.
    #[arg(required = true)]
    pub results: Vec<PathBuf>,
    /// Where to write leaderboard.md, leaderboard.csv, index.html, plots/ and rollouts/.
    #[arg(long)]
    pub out: PathBuf,
    /// Also compare every agent with this one (an agent spec as the records name it, e.g.
    /// mpc:8) on the same starts: the paired difference of final IoU with its 95 % CI.
    #[arg(long, value_name = "AGENT")]
    pub against: Option<String>,
}

/// Builds the leaderboard and prints it.
pub fn run(args: &LeaderboardArgs) -> Result<()> {
    let (records, duplicates) = leaderboard::load(&args.results)?;
    anyhow::ensure!(
        !records.is_empty(),
        "no trial records in {:?}; run `drape bench` first",
        args.results
    );
    let mut board = leaderboard::rank(&records, duplicates);
    if let Some(baseline) = &args.against {
        board.paired = leaderboard::pair_against(&records, baseline)?;
    }
    let md = leaderboard::write(&board, &args.results, &args.out)?;
    println!("{md}");
    println!(
        "wrote {}/leaderboard.md, leaderboard.csv and index.html",
        args.out.display()
    );
    Ok(())
}
