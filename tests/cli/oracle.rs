//! `drape oracle`: generating and showing demonstrations, and a misspelt task.

use crate::{drape, run_ok};

#[test]
fn oracle_generate_then_show() {
    let dir = std::env::temp_dir().join(format!("drape-oracle-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let text = run_ok(
        &[
            "oracle",
            "generate",
            "--task",
            "RopeUnloop",
            "--n",
            "2",
            "--seed",
            "7",
            "--out",
        ],
        &dir,
    );
    assert!(text.contains("reached in 2/2"), "{text}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["demos"].as_array().unwrap().len(), 2);
    let demo = dir.join("RopeUnloop-0008");
    for f in [
        "demo.json",
        "recorded_rgb.npy",
        "recorded_depth.npy",
        "recorded_mask.npy",
        "actions.npy",
    ] {
        assert!(demo.join(f).exists(), "{f} missing");
    }
    let png = dir.join("show.png");
    let mut show = drape();
    show.args(["oracle", "show", "--scale", "2", "--out"])
        .arg(&png);
    let out = show.arg("--demo").arg(&demo).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&png).unwrap();
    // two rows (the oracle's run, the episode's sub-goals) of five 128-px panels
    assert_eq!((img.width(), img.height()), (5 * 128 + 4 * 2, 2 * 128 + 2));
    // a damaged array file is refused with its name
    std::fs::write(demo.join("recorded_mask.npy"), b"not an array").unwrap();
    let out = drape()
        .args(["oracle", "show", "--demo"])
        .arg(&demo)
        .arg("--out")
        .arg(&png)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("recorded_mask.npy") && err.contains("checksum"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn oracle_names_the_tasks_on_a_typo() {
    let out = drape()
        .args([
            "oracle",
            "generate",
            "--task",
            "RopeUnlop",
            "--out",
            "unused",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("ClothUnfoldII") && err.contains("RopeUnloop"),
        "{err}"
    );
}
