//! `drape leaderboard`: each agent paired with itself in another run, and the calibration of predicted gains.

use crate::{refused, run_ok};

#[test]
fn leaderboard_pairs_each_agent_with_itself_in_another_run() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let records = |set: &str| root.join("docs/records").join(set);
    let out = std::env::temp_dir().join(format!("drape-against-run-{}", std::process::id()));
    // mpc:8 on FlattenRope with the same model from the same 20 starts, in two suites' runs:
    // the paired difference is exactly 0 (bit-identical episodes)
    let (small, rope22k) = (records("2026-12-22-thesis"), records("2026-12-22-short"));
    let md = run_ok(
        &[
            "leaderboard",
            small.to_str().unwrap(),
            "--against-run",
            rope22k.to_str().unwrap(),
            "--out",
        ],
        &out,
    );
    assert!(
        md.contains("## Paired against the same agents in")
            && md.contains("| drape/FlattenRope-v0 | mpc:8 | +0.000 ± 0.000 | +0 pp | 20 |"),
        "{md}"
    );
    // runs that share no agent on a task are refused with what each holds
    let err = refused(&[
        "leaderboard",
        records("2026-12-15-smoothcloth").to_str().unwrap(),
        "--against-run",
        rope22k.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("no agent ran the same task") && err.contains("that run holds"),
        "{err}"
    );
    // one baseline at a time
    let err = refused(&[
        "leaderboard",
        rope22k.to_str().unwrap(),
        "--against",
        "mpc:8",
        "--against-run",
        rope22k.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(err.contains("cannot be used with"), "{err}");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn leaderboard_calibration_sets_each_planners_predicted_gains_beside_the_real_ones() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let records = root.join("docs/records/2026-12-24-judge");
    let out = std::env::temp_dir().join(format!("drape-calibration-{}", std::process::id()));
    let with = run_ok(
        &[
            "leaderboard",
            records.to_str().unwrap(),
            "--brief",
            "--calibration",
            "--out",
        ],
        &out,
    );
    // the critic planner's lowest fifth of pulls on ClothFold lost, its highest gained
    // (docs/experiments/2026-12-24-hold-calibration.md)
    assert!(
        with.contains("## Predicted against actual gains")
            && with.contains(
                "| drape/ClothFold-v4 | mpc:8/cost=critic | 0.001 to 0.042 | 155 | -0.0087 ± 0.0052 | 48 % | 2 |"
            )
            && with.contains("| 0.093 to 0.235 | 156 | +0.0060 ± 0.0047 | 56 % |"),
        "{with}"
    );
    let without = run_ok(
        &["leaderboard", records.to_str().unwrap(), "--brief", "--out"],
        &out,
    );
    assert!(!without.contains("Predicted against actual"), "{without}");
    std::fs::remove_dir_all(&out).ok();
}
