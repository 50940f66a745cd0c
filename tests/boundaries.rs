//! Dependency boundaries anyone can check with `cargo tree`: the environments carry no agents,
//! burn or OpenCV, the figures crate nothing of drape or the simulator, and the CLI without its default `robot` feature carries neither OpenCV nor
//! ROS 2.

use std::process::Command;

/// The package names in `cargo tree -e normal` for `args`.
fn tree(args: &[&str]) -> Vec<String> {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree", "-e", "normal", "--prefix", "none", "--format", "{p}",
        ])
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

fn assert_none(packages: &[String], banned: &[&str], what: &str) {
    let found: Vec<&String> = packages
        .iter()
        .filter(|p| {
            banned
                .iter()
                .any(|b| p.as_str() == *b || p.starts_with(&format!("{b}-")))
        })
        .collect();
    assert!(found.is_empty(), "{what} depends on {found:?}");
}

#[test]
fn the_environments_carry_no_agents_burn_or_opencv() {
    let envs = tree(&["-p", "drape-envs"]);
    assert!(envs.iter().any(|p| p == "mujoco-rs"), "{envs:?}");
    assert_none(
        &envs,
        &["drape-agents", "burn", "opencv", "ros2-client"],
        "drape-envs",
    );
}

#[test]
fn the_figures_are_a_leaf_without_burn_or_mujoco() {
    let figures = tree(&["-p", "drape-figures"]);
    assert!(figures.iter().any(|p| p == "plotters"), "{figures:?}");
    assert_none(
        &figures,
        &["drape-envs", "drape-agents", "burn", "mujoco-rs", "opencv"],
        "drape-figures",
    );
}

#[test]
fn the_cli_without_robot_carries_no_opencv_or_ros() {
    let cli = tree(&["-p", "drape", "--no-default-features"]);
    assert!(cli.iter().any(|p| p == "drape-agents"), "{cli:?}");
    assert_none(
        &cli,
        &["opencv", "ros2-client", "rustdds", "drape-sim2real"],
        "drape --no-default-features",
    );
    let full = tree(&["-p", "drape"]);
    assert!(
        full.iter().any(|p| p == "opencv"),
        "the default build has the robot crate"
    );
}
