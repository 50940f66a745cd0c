//! `drape sim-robot`: the simulated cell serves for the given time, then stops.

use crate::{drape, run_ok};

#[test]
fn sim_robot_serves_for_the_given_seconds_then_stops() {
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sim2real/config/sim.toml");
    let domain = (std::process::id() % 200 + 15).to_string();
    let start = std::time::Instant::now();
    let out = run_ok(
        &[
            "sim-robot",
            "--scene",
            "cloth",
            "--seconds",
            "2",
            "--domain-id",
            &domain,
            "--config",
        ],
        &config,
    );
    assert!(start.elapsed().as_secs_f64() < 30.0, "it stops by itself");
    let report: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(report["motions"], 0);
    assert!(report["frames"].as_u64().unwrap() >= 2, "{report}");
    // a configuration whose crop the simulated camera cannot hold is refused by name
    let example =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sim2real/config/example.toml");
    let out = drape()
        .args(["sim-robot", "--scene", "rope", "--seconds", "1", "--config"])
        .arg(&example)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("does not fit the simulated 640×480 camera"),
        "{err}"
    );
}

#[test]
fn a_domain_without_ports_is_refused_with_the_range_by_both_robot_commands() {
    for command in [
        &["sim-robot", "--scene", "cloth", "--seconds", "1"][..],
        &["robot", "run", "--cell", "sim2real/config/sim.toml"],
    ] {
        let out = drape()
            .args(command)
            .args(["--domain-id", "233"])
            .output()
            .unwrap();
        assert!(!out.status.success(), "{command:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("233 is not in 0..=232"), "{command:?}: {err}");
    }
}
