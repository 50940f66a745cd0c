//! `drape envs` and the errors of a misspelt env id.

use crate::{drape, refused};

#[test]
fn envs_lists_each_tasks_current_and_reference_ids_and_all_of_them_with_all() {
    let listed = |args: &[&str]| {
        let out = drape().arg("envs").args(args).output().unwrap();
        assert!(out.status.success());
        String::from_utf8(out.stdout).unwrap()
    };
    let default = listed(&[]);
    let all = listed(&["--all"]);
    let shown = |text: &str, id: &str| {
        text.lines()
            .any(|l| l.split_whitespace().next() == Some(id))
    };
    for task in drape_envs::registry::tasks() {
        for s in task.listed() {
            assert!(shown(&default, &s.id), "{} missing from `drape envs`", s.id);
        }
        for s in task.deprecated() {
            assert!(
                !shown(&default, &s.id),
                "deprecated {} in `drape envs`",
                s.id
            );
            assert!(
                all.lines()
                    .any(|l| l.starts_with(&s.id) && l.contains("deprecated")),
                "{} not marked deprecated by `drape envs --all`",
                s.id
            );
        }
    }
    assert!(default.contains("drape envs --all"), "{default}");
    assert_eq!(
        all.lines().filter(|l| l.starts_with("drape/")).count(),
        drape_envs::registry().len()
    );
}

#[test]
fn a_misspelt_env_id_fails_and_lists_the_ids() {
    let err = refused(&[
        "rollout",
        "--env",
        "drape/FlatenRope-v0",
        "--out",
        "/tmp/drape-never",
    ]);
    assert!(
        err.contains("unknown environment id") && err.contains("drape/FlattenRope-v0"),
        "{err}"
    );
}

#[test]
fn envs_prints_the_scene_an_id_compiles_and_refuses_an_unknown_id() {
    let mjcf = |id: &str| {
        let out = drape().args(["envs", "--mjcf", id]).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    for id in [
        "drape/SmoothCloth-v4",
        "drape/SmoothCloth-v0",
        "drape/FlattenRope-v0",
    ] {
        let want = drape_envs::registry::spec(id)
            .unwrap()
            .task
            .scene_spec()
            .to_mjcf();
        assert_eq!(mjcf(id), want, "{id}");
    }
    // each version's own solver settings, not one scene for every id
    assert!(mjcf("drape/SmoothCloth-v4").contains(r#"iterations="25""#));
    assert!(mjcf("drape/SmoothCloth-v0").contains(r#"iterations="30""#));
    let err = refused(&["envs", "--mjcf", "drape/SmoothClot-v4"]);
    assert!(
        err.contains("unknown environment id") && err.contains("drape/SmoothCloth-v4"),
        "{err}"
    );
}

#[test]
fn a_version_of_another_mujoco_line_is_refused_before_anything_is_written() {
    use drape_envs::scenes::{Dynamics, SceneKind};
    let other = *Dynamics::of_scene(SceneKind::Cloth)
        .iter()
        .find(|d| !d.runs_here())
        .expect("every build has the other line's cloth version");
    let dir = std::env::temp_dir().join(format!("drape-other-line-{}", std::process::id()));
    let version = other.to_string();
    for (what, args) in [
        (
            "collect",
            vec!["collect", "--scene", "cloth", "--samples", "22"],
        ),
        ("bench", vec!["bench", "--suite", "quick", "--trials", "1"]),
    ] {
        let out = dir.join(what);
        let run = crate::drape()
            .args(&args)
            .args(["--dynamics", &version, "--out"])
            .arg(&out)
            .env_remove("RUST_BACKTRACE")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{what} ran {version}: {stderr}");
        assert!(
            stderr.contains(&format!("is defined on {}", other.mujoco()))
                && stderr.contains(other.mujoco().build_hint()),
            "{what}: {stderr}"
        );
        assert!(
            !out.exists(),
            "{what} wrote {} before refusing",
            out.display()
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
