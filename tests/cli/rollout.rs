//! `drape rollout`: GIFs, strips and summaries, on a short and a tracking task.

use crate::run_ok;

#[test]
fn rollout_writes_gif_strip_and_summary() {
    let dir = std::env::temp_dir().join(format!("drape-rollout-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/FlattenRope-v0",
            "--agent",
            "random",
            "--seed",
            "3",
            "--picture-size",
            "96",
            "--out",
        ],
        &dir,
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let steps = summary["steps"].as_u64().unwrap() as usize;
    let ious = summary["iou_per_step"].as_array().unwrap();
    assert_eq!(
        ious.len(),
        steps + 1,
        "one IoU for the reset and one per step"
    );
    assert_eq!(summary["final_iou"], *ious.last().unwrap());
    assert!(
        steps == 20 || summary["terminated"] == true,
        "the episode runs to the rope horizon unless it terminates"
    );
    let gif = std::fs::read(dir.join("episode.gif")).unwrap();
    assert_eq!(&gif[..6], b"GIF89a");
    let strip = image::open(dir.join("frames.png")).unwrap();
    assert!(strip.width() > 96 && strip.height() >= 96);
    // same seed, same episode
    let again = std::env::temp_dir().join(format!("drape-rollout-again-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/FlattenRope-v0",
            "--seed",
            "3",
            "--picture-size",
            "96",
            "--out",
        ],
        &again,
    );
    assert_eq!(
        std::fs::read(dir.join("summary.json")).unwrap(),
        std::fs::read(again.join("summary.json")).unwrap()
    );
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&again);
}

#[test]
fn rollout_runs_a_tracking_task() {
    let dir = std::env::temp_dir().join(format!("drape-rollout-track-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/RopeUnloop-v0",
            "--seed",
            "1",
            "--picture-size",
            "64",
            "--out",
        ],
        &dir,
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    // 4 sub-goals × 20 actions, unless the rope leaves the view
    let steps = summary["steps"].as_u64().unwrap();
    assert!(
        steps == 80 || summary["terminated"] == true,
        "{steps} steps"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
