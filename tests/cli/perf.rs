//! `drape perf`: dynamics candidates, their resets, env throughput and the long stability run.

use crate::{drape, refused, run_ok};

/// The JSON report of `drape perf dynamics` for `variants` on `states` states (20 more physics
/// steps to measure drift, one oracle fold), written to a temporary file named after `tag`.
fn perf_dynamics(variants: &str, states: usize, tag: &str) -> serde_json::Value {
    let json = std::env::temp_dir().join(format!("drape-{tag}-{}.json", std::process::id()));
    let states = states.to_string();
    let args = [
        "perf",
        "dynamics",
        "--states",
        &states,
        "--variants",
        variants,
    ];
    run_ok(
        &[
            &args[..],
            &["--rest-steps", "20", "--fold-seeds", "1", "--json"],
        ]
        .concat(),
        &json,
    );
    let report = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    report
}

#[test]
fn perf_dynamics_compares_a_change_with_the_unchanged_cloth_from_the_same_states() {
    let report = perf_dynamics("tolerance-1e-6", 2, "dynamics");
    let variants = report["variants"].as_array().unwrap();
    // v0, the chaos floor (v0 from starts moved 0.1 mm), then the change
    assert_eq!(variants.len(), 3, "{report}");
    assert_eq!(variants[0]["speedup_vs_v0"], 1.0);
    assert_eq!(variants[0]["mean_mask_iou_to_v0"], 1.0);
    assert!(
        variants[1]["variant"]
            .as_str()
            .unwrap()
            .contains("chaos floor")
    );
    assert_eq!(variants[2]["variant"], "tolerance-1e-6");
    // the oracle's fold: v0 folds as itself, the chaos floor is not folded
    assert_eq!(variants[0]["folds_as_v0"], 1);
    assert!(variants[1]["folds_as_v0"].is_null());
    for v in &variants[1..] {
        let iou = v["mean_mask_iou_to_v0"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&iou), "{report}");
        assert_eq!(v["pulls"], 2);
        assert!(v["physics_steps_per_pull"].as_f64().unwrap() > 20.0);
    }
    let err = refused(&["perf", "dynamics", "--variants", "tolerance-1e-6+faster"]);
    assert!(
        err.contains("'faster'") && err.contains("timestep-4ms"),
        "{err}"
    );
    let err = refused(&["perf", "dynamics", "--scene", "ropes"]);
    assert!(
        err.contains("'ropes'") && err.contains("rope or cloth"),
        "{err}"
    );
}

/// `drape perf dynamics ARGS --json FILE`'s report.
fn perf_dynamics_report(args: &[&str], tag: &str) -> serde_json::Value {
    let json = std::env::temp_dir().join(format!("drape-{tag}-{}.json", std::process::id()));
    run_ok(&[&["perf", "dynamics"], args, &["--json"]].concat(), &json);
    let report = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    report
}

#[test]
fn perf_dynamics_measures_a_version_against_outcomes_saved_by_another_run() {
    // A saved reference carries v0's starts, pulls and outcomes to a run that cannot make
    // them itself (a build on another MuJoCo line); here both runs are this build, so a
    // version measured as the base against the file must give what the same changes gave
    // as a variant beside v0 in one process, and v0 must meet its own outcomes exactly.
    use drape_envs::scenes::{Dynamics, SceneKind};
    let reference = std::env::temp_dir().join(format!("drape-ref-{}.json", std::process::id()));
    let reference_arg = reference.to_str().unwrap();
    let v4 = Dynamics::V4
        .change_names(SceneKind::Cloth)
        .unwrap()
        .join("+");
    let common = ["--states", "2", "--rest-steps", "20", "--fold-seeds", "1"];
    let together = perf_dynamics_report(
        &[
            &common[..],
            &["--variants", &v4, "--save-reference", reference_arg],
        ]
        .concat(),
        "ref-save",
    );
    let against_v0 = perf_dynamics_report(
        &[
            &common[..],
            &["--variants", "tolerance-1e-6", "--reference", reference_arg],
        ]
        .concat(),
        "ref-v0",
    );
    let as_base = perf_dynamics_report(
        &[
            &common[..],
            &[
                "--base",
                "v4",
                "--variants",
                "tolerance-1e-6",
                "--reference",
                reference_arg,
            ],
        ]
        .concat(),
        "ref-v4",
    );
    let row = |report: &serde_json::Value, i: usize| report["variants"][i].clone();
    let same = |a: &serde_json::Value, b: &serde_json::Value| {
        for key in [
            "mean_mask_iou_to_v0",
            "min_mask_iou_to_v0",
            "mean_vertex_distance_to_v0_m",
            "folds_as_v0",
            "pulls",
        ] {
            assert_eq!(a[key], b[key], "{key}: {a} against {b}");
        }
    };
    // v0 from the saved starts with the saved pulls lands on the saved outcomes
    assert_eq!(row(&against_v0, 0)["variant"], "v0 (unchanged)");
    assert_eq!(row(&against_v0, 0)["mean_mask_iou_to_v0"], 1.0);
    assert_eq!(row(&against_v0, 0)["mean_vertex_distance_to_v0_m"], 0.0);
    assert_eq!(row(&against_v0, 0)["folds_as_v0"], 1);
    assert!(
        row(&together, 2)["mean_mask_iou_to_v0"].as_f64().unwrap() < 1.0,
        "v4 must land elsewhere than v0 for this test to tell anything: {together}"
    );
    // v4 as the base against the file = v4's changes as a variant beside v0
    assert_eq!(row(&as_base, 0)["variant"], "v4 (unchanged)");
    same(&row(&as_base, 0), &row(&together, 2));
    assert_eq!(as_base["base"], "v4");
    assert!(
        as_base["compared_with"]
            .as_str()
            .unwrap()
            .starts_with("cloth v0 on MuJoCo 3.17.0"),
        "{as_base}"
    );
    // a reference serves only its scene and as many states as it holds, and brings the starts
    let refusals: [(&[&str], &str); 3] = [
        (&["--scene", "rope"], "--scene cloth"),
        (&["--states", "3"], "--states 2 or fewer"),
        (
            &["--states", "2", "--fold-seeds", "1", "--resets", "1"],
            "--resets 0",
        ),
    ];
    for (args, fix) in refusals {
        let err = refused(
            &[
                &["perf", "dynamics"][..],
                args,
                &["--reference", reference_arg],
            ]
            .concat(),
        );
        assert!(err.contains(fix), "{args:?}: {err}");
    }
    std::fs::remove_file(&reference).unwrap();
    let err = refused(&["perf", "dynamics", "--scene", "rope", "--base", "v4"]);
    assert!(
        err.contains("no dynamics v4") && err.contains("v0"),
        "{err}"
    );
}

#[test]
fn perf_dynamics_resets_make_every_variants_starts_from_the_same_draws() {
    let json = std::env::temp_dir().join(format!("drape-perf-resets-{}.json", std::process::id()));
    run_ok(
        &[
            "perf",
            "dynamics",
            "--states",
            "0",
            "--resets",
            "2",
            "--variants",
            "reset-settle-last",
            "--json",
        ],
        &json,
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    // no pulls were asked for: only the resets of v0 and the change (no chaos floor)
    assert_eq!(report["variants"].as_array().unwrap().len(), 0, "{report}");
    let rows = report["reset_variants"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{report}");
    assert_eq!(rows[0]["mean_mask_iou_to_v0_start"], 1.0);
    assert_eq!(rows[0]["start_iou_minus_v0_mean"], 0.0);
    assert_eq!(rows[1]["variant"], "reset-settle-last");
    for r in rows {
        let starts = r["start_iou"].as_array().unwrap();
        assert_eq!(starts.len(), 2, "{report}");
        // a crumpled start covers part of the flat cloth, never none or all of it
        assert!(
            starts
                .iter()
                .all(|x| (0.05..0.99).contains(&x.as_f64().unwrap())),
            "{report}"
        );
    }
    let steps = |r: &serde_json::Value| r["physics_steps_per_reset"].as_f64().unwrap();
    assert!(steps(&rows[1]) < steps(&rows[0]), "{report}");
    let err = refused(&["perf", "dynamics", "--scene", "rope", "--resets", "3"]);
    assert!(
        err.contains("--scene cloth") && err.contains("--resets 0"),
        "{err}"
    );
    let err = refused(&["perf", "dynamics", "--states", "0"]);
    assert!(err.contains("--states 0 --resets 0"), "{err}");
}

#[test]
fn perf_env_measures_every_version_in_interleaved_rounds_against_its_v0() {
    let json = std::env::temp_dir().join(format!("drape-perf-env-{}.json", std::process::id()));
    let out = run_ok(
        &[
            "perf",
            "env",
            "--actions",
            "3",
            "--rounds",
            "2",
            "--renders",
            "1",
            "--raw-steps",
            "10",
            "--json",
        ],
        &json,
    );
    assert!(out.contains("in 2 rounds"), "{out}");
    let rows: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    let names: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{}-{}",
                r["scene"].as_str().unwrap(),
                r["dynamics"].as_str().unwrap()
            )
        })
        .collect();
    let cloth_versions = drape_envs::scenes::Dynamics::here(drape_envs::scenes::SceneKind::Cloth);
    assert_eq!(names.len(), 1 + cloth_versions.len(), "{names:?}");
    assert_eq!(names[0], "rope-v0");
    for (row, name) in rows.iter().zip(&names) {
        assert_eq!(row["rounds"], 2, "{name}");
        let ratio = row["pulls_per_s_vs_v0"].as_f64().unwrap();
        if name.ends_with("-v0") {
            assert_eq!(ratio, 1.0, "{name} is its own baseline");
        } else {
            assert!(ratio > 0.0, "{name}: {ratio}");
        }
        assert!(
            row["physics_steps_per_pull"].as_f64().unwrap() > 0.0,
            "{name}"
        );
    }
    let err = refused(&["perf", "env", "--actions", "3", "--rounds", "4"]);
    assert!(
        err.contains("--rounds 4") && err.contains("at most --actions"),
        "{err}"
    );
}

#[test]
fn perf_stability_checks_every_pull_and_resumes_from_its_episodes_file() {
    let dir = std::env::temp_dir().join(format!("drape-stability-{}", std::process::id()));
    let out = dir.join("v1.jsonl");
    let args = |o: &std::path::Path| {
        vec![
            "perf".to_string(),
            "stability".into(),
            "--env".into(),
            "drape/SmoothCloth-v1".into(),
            "--actions".into(),
            "40".into(),
            "--out".into(),
            o.display().to_string(),
        ]
    };
    // what a run prints, which must succeed; and what a refused one says
    let ok = |args: &[String]| {
        let run = drape().args(args).output().unwrap();
        let text = String::from_utf8_lossy(&run.stdout).into_owned();
        assert!(
            run.status.success(),
            "{text}{}",
            String::from_utf8_lossy(&run.stderr)
        );
        text
    };
    let refused = |args: &[String]| {
        let run = drape().args(args).output().unwrap();
        assert!(!run.status.success(), "{args:?} ran");
        String::from_utf8_lossy(&run.stderr).into_owned()
    };
    let text = ok(&args(&out));
    assert!(
        text.contains("1 episodes, 40 pick-pulls; diverged in 0 episodes"),
        "{text}"
    );
    assert!(
        text.contains("one layer through another (parts >= 3 edges apart) after 0 pick-pulls"),
        "{text}"
    );
    let lines = std::fs::read_to_string(&out).unwrap();
    let episode: serde_json::Value = serde_json::from_str(lines.trim()).unwrap();
    assert_eq!(
        (episode["episode"].as_u64(), episode["actions"].as_u64()),
        (Some(0), Some(40))
    );
    // a second run finds the episode done and plays nothing
    let text = ok(&args(&out));
    assert!(
        text.contains("1 already in") && text.contains("0 to play"),
        "{text}"
    );
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        lines,
        "nothing is appended"
    );
    // the file of another env is refused, and so is a tracking task
    let mut other = args(&out);
    other[3] = "drape/SmoothCloth-v0".into();
    let err = refused(&other);
    assert!(
        err.contains("holds episodes of drape/SmoothCloth-v1"),
        "{err}"
    );
    other[3] = "drape/ClothFold-v1".into();
    let err = refused(&other);
    assert!(err.contains("tracking task"), "{err}");
    // a candidate on top of the version is played with its changes, under its own label
    let steps = |line: &str| {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        (
            v["env"].as_str().unwrap().to_string(),
            v["physics_steps"].as_u64().unwrap(),
        )
    };
    let with_changes = |file: &str, changes: &str| {
        let mut a = args(&dir.join(file));
        a.extend(["--changes".into(), changes.into()]);
        a
    };
    let text = ok(&with_changes("capped.jsonl", "settle-cap-0.2s"));
    assert!(
        text.contains("drape/SmoothCloth-v1+settle-cap-0.2s: 1 episodes"),
        "{text}"
    );
    let (label, capped_steps) = steps(&std::fs::read_to_string(dir.join("capped.jsonl")).unwrap());
    let (_, plain_steps) = steps(lines.trim());
    assert_eq!(label, "drape/SmoothCloth-v1+settle-cap-0.2s");
    assert!(
        capped_steps < plain_steps * 4 / 5,
        "the cap settles in fewer steps: {capped_steps} vs {plain_steps}"
    );
    // the plain env's file refuses the candidate, and an unknown change names the known ones
    let err = refused(&with_changes("v1.jsonl", "settle-cap-0.2s"));
    assert!(
        err.contains("not drape/SmoothCloth-v1+settle-cap-0.2s"),
        "{err}"
    );
    let err = refused(&with_changes("unknown.jsonl", "faster"));
    assert!(
        err.contains("'faster'") && err.contains("timestep-4ms"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The current cloth, and -v1 that the shipped cloth models learned, leave the cloth where -v0
/// leaves it, from the same states with the same pulls, about as closely as -v0 agrees with
/// itself from starts moved 0.1 mm (the chaos floor, measured in the same run): the faster
/// versions change the speed, not the cloth.
#[test]
fn the_faster_cloths_agree_with_v0_about_as_well_as_v0_agrees_with_itself() {
    use drape_envs::scenes::{Dynamics, SceneKind};
    let versions = [Dynamics::V1, Dynamics::current(SceneKind::Cloth)];
    let variants: Vec<String> = versions
        .iter()
        .map(|d| d.change_names(SceneKind::Cloth).unwrap().join("+"))
        .collect();
    let report = perf_dynamics(&variants.join(","), 8, "agreement");
    let rows = report["variants"].as_array().unwrap();
    let iou = |row: &serde_json::Value| row["mean_mask_iou_to_v0"].as_f64().unwrap();
    let floor = iou(&rows[1]);
    eprintln!(
        "mean mask IoU to -v0 over 8 states: chaos floor {floor:.3}, {versions:?} {:?}",
        rows[2..].iter().map(iou).collect::<Vec<_>>()
    );
    assert!(floor > 0.85, "the chaos floor itself: {report}");
    for ((version, name), row) in versions.iter().zip(&variants).zip(&rows[2..]) {
        assert_eq!(row["variant"], name.as_str());
        assert!(
            iou(row) >= floor - AGREEMENT_MARGIN,
            "-{version}: mean mask IoU to -v0 {:.3} against the chaos floor's {floor:.3} over 8 states",
            iou(row)
        );
        assert_eq!(row["folds_as_v0"], 1, "-{version} folds as -v0: {report}");
    }
}

/// How far below the chaos floor a faster cloth's agreement with -v0 may fall over 8 states.
const AGREEMENT_MARGIN: f64 = 0.1;

#[test]
fn perf_vector_plays_the_same_trajectories_on_both_sides_for_every_row() {
    let json = std::env::temp_dir().join(format!("drape-vector-{}.json", std::process::id()));
    run_ok(
        &[
            "perf",
            "vector",
            "--threads",
            "2",
            "--envs",
            "1,3",
            "--steps",
            "2",
            "--rounds",
            "2",
            "--json",
        ],
        &json,
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    assert_eq!(report["threads"], 2);
    let rows = report["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{report}");
    for (row, envs) in rows.iter().zip([1, 3]) {
        assert_eq!(row["envs"], envs);
        assert_eq!(row["rounds"].as_array().unwrap().len(), 2);
        let bound = row["sync_bound"].as_f64().unwrap();
        // one sub-env cannot gain; three on two threads can, but not beyond 2
        assert!(bound > 0.0 && bound <= envs.min(2) as f64 + 1e-9, "{row}");
        assert!(row["scaling"].as_f64().unwrap() > 0.0, "{row}");
        // the speed-up splits exactly into busy threads and slower pulls:
        // scaling = threads used × (1 − idle share) / pull slowdown, round by round
        for r in row["rounds"].as_array().unwrap() {
            let f = |k: &str| r[k].as_f64().unwrap();
            let idle = f("idle_share");
            assert!((-1e-6..1.0).contains(&idle), "{r}");
            let split = envs.min(2) as f64 * (1.0 - idle) / f("pull_slowdown");
            let scaling = f("many_per_s") / f("one_per_s");
            assert!((split - scaling).abs() < 1e-9 * scaling, "{r}");
        }
    }
    let err = refused(&["perf", "vector", "--envs", "2,0"]);
    assert!(err.contains("at least 1 sub-environment"), "{err}");
}
