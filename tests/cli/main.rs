//! End-to-end tests of the `drape` command line.

use std::process::Command;

#[path = "../browser/mod.rs"]
mod browser;

mod bench;
mod board;
mod collect;
mod envs;
mod eval_model;
mod kept_records;
mod leaderboard;
mod oracle;
mod perf;
mod rollout;
mod sim_robot;

fn drape() -> Command {
    Command::new(env!("CARGO_BIN_EXE_drape"))
}

/// Runs `drape` with `args` and `path` appended, asserts success and returns its stdout.
fn run_ok(args: &[&str], path: &std::path::Path) -> String {
    run_ok_with_stderr(args, path).0
}

/// [`run_ok`], returning what it wrote to stderr too (notes and progress).
fn run_ok_with_stderr(args: &[&str], path: &std::path::Path) -> (String, String) {
    let out = drape().args(args).arg(path).output().unwrap();
    assert!(
        out.status.success(),
        "drape {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `drape leaderboard ARGS --out OUT` from the repository root (`args` may name folders
/// relative to it), asserts success and returns the leaderboard.md it wrote; `out` is the
/// caller's to remove.
fn leaderboard_page(args: &[&std::ffi::OsStr], out: &std::path::Path) -> String {
    let _ = std::fs::remove_dir_all(out);
    let run = drape()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("leaderboard")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "drape leaderboard {args:?}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    std::fs::read_to_string(out.join("leaderboard.md"))
        .unwrap_or_else(|e| panic!("leaderboard of {args:?}: {e}"))
}

/// Runs `drape` with `args`, asserts that it fails and returns what it wrote to stderr.
fn refused(args: &[&str]) -> String {
    let out = drape().args(args).output().unwrap();
    assert!(
        !out.status.success(),
        "drape {args:?} should have been refused"
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}
