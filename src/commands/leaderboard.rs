//! `drape leaderboard`: merge results folders (runs and shards), rank, write the tables and
//! the HTML page, print the Markdown.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_bench::leaderboard;

/// Options of `drape leaderboard`.
#[derive(Debug, Args)]
#[command(after_help = "Example:
  drape leaderboard out/shard-0 out/shard-1 --out out/leaderboard
Each folder is a `drape bench --out` folder (all its *.jsonl files are read) or a results file.
A trial found in several places is counted once.")]
pub struct LeaderboardArgs {
    /// Results folders or files.
    #[arg(required = true)]
    pub results: Vec<PathBuf>,
    /// Where to write leaderboard.md, leaderboard.csv, index.html, plots/ and rollouts/.
    #[arg(long)]
    pub out: PathBuf,
}

/// Builds the leaderboard and prints it.
pub fn run(args: &LeaderboardArgs) -> Result<()> {
    let (records, duplicates) = leaderboard::load(&args.results)?;
    anyhow::ensure!(
        !records.is_empty(),
        "no trial records in {:?}; run `drape bench` first",
        args.results
    );
    let board = leaderboard::rank(&records, duplicates);
    let md = leaderboard::write(&board, &args.results, &args.out)?;
    println!("{md}");
    println!(
        "wrote {}/leaderboard.md, leaderboard.csv and index.html",
        args.out.display()
    );
    Ok(())
}
