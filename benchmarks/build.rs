//! Embeds the git commit the benchmark was built from, and whether the tree had uncommitted
//! changes, so every record says which code produced it (not which checkout ran it).

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    // uncommitted changes to tracked files, or untracked files outside .gitignore
    let dirty = match git(&["status", "--porcelain", "--untracked-files=normal"]) {
        Some(s) => (!s.is_empty()).to_string(),
        None => "unknown".into(),
    };
    println!("cargo:rustc-env=DRAPE_BUILD_COMMIT={commit}");
    println!("cargo:rustc-env=DRAPE_BUILD_DIRTY={dirty}");
    // rebuild the facts when the commit moves or any source of the workspace changes
    for path in [
        "../.git/HEAD",
        "../.git/index",
        "../.git/refs/heads",
        "../src",
        "../envs/src",
        "../oracle/src",
        "../agents/src",
        "src",
        "../sim2real/src",
        "../Cargo.toml",
        "../Cargo.lock",
    ] {
        println!("cargo:rerun-if-changed={path}");
    }
}
