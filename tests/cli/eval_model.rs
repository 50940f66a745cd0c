//! `drape eval-model`: planning diagnostics without a dataset.

use crate::{drape, run_ok};

#[test]
fn eval_model_reports_planning_diagnostics_without_a_dataset() {
    let dir = std::env::temp_dir().join(format!("drape-eval-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("report.json");
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let (k8, k16) = (models.join("rope-k8-c3"), models.join("rope-k16-c3"));
    let text = run_ok(
        &[
            "eval-model",
            "--model",
            k8.to_str().unwrap(),
            k16.to_str().unwrap(),
            "--plan-states",
            "3",
            "--plan-candidates",
            "6",
            "--plan-tasks",
            "drape/FlattenRope-v0",
            "--json",
        ],
        &json,
    );
    assert!(
        text.contains("planning rank") && text.contains("top 10 %"),
        "{text}"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let reports = report.as_array().expect("two models: an array");
    assert_eq!(reports.len(), 2);
    for (r, k) in reports.iter().zip([8, 16]) {
        assert_eq!(r["planning"]["k"], k);
        let task = &r["planning"]["tasks"][0];
        assert_eq!(task["task"], "drape/FlattenRope-v0");
        assert_eq!(
            (task["states"].as_u64(), task["candidates"].as_u64()),
            (Some(3), Some(6))
        );
        let rho = task["rank_iou"]["mean"].as_f64().unwrap();
        assert!((-1.0..=1.0).contains(&rho), "{rho}");
        for share in [
            "top10_iou",
            "top10_latent",
            "beats_no_change",
            "shuffled_top1",
        ] {
            let v = task[share].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&v), "{share} = {v}");
        }
        // the best candidate is at least as good as the model's choice and a random one
        let best = task["best_iou"].as_f64().unwrap();
        assert!(best >= task["chosen_iou"].as_f64().unwrap());
        assert!(best >= task["random_iou"].as_f64().unwrap());
    }
    // both models were scored on the same simulated set
    let starts: Vec<_> = reports
        .iter()
        .map(|r| &r["planning"]["tasks"][0]["start_iou"])
        .collect();
    assert_eq!(starts[0], starts[1]);

    // nothing to do, and a tracking task, are refused with the fix
    let out = drape()
        .args(["eval-model", "--plan-states", "0", "--model"])
        .arg(models.join("rope-k8-c3"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--data DATASET"));
    let out = drape()
        .args([
            "eval-model",
            "--plan-tasks",
            "drape/RopeUnloop-v0",
            "--model",
        ])
        .arg(models.join("rope-k8-c3"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("drape/FlattenRope-v0"));
    std::fs::remove_dir_all(&dir).unwrap();
}
