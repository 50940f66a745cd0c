//! `drape`: the command line of the drape workspace.
//!
//! Run `drape --help` for the commands; every command has its own `--help`. The parser and the
//! commands live in the `drape` library ([`drape::cli`]).

use clap::Parser;

fn main() -> anyhow::Result<()> {
    drape::allocator::keep_freed_memory();
    // the ROS 2 link's DDS library logs through `log`: shown only when asked for
    #[cfg(feature = "robot")]
    if std::env::var_os("RUST_LOG").is_some() {
        env_logger::init();
    }
    drape::cli::run(drape::cli::Cli::parse())
}
