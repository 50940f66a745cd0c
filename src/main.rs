//! `drape`: the command line of the drape workspace.
//!
//! Run `drape --help` for the commands; every command has its own `--help`. The parser and the
//! commands live in the `drape` library ([`drape::cli`]).

use clap::Parser;

fn main() -> anyhow::Result<()> {
    drape::allocator::keep_freed_memory();
    drape::cli::run(drape::cli::Cli::parse())
}
