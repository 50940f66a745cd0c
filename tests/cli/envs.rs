//! `drape envs` and the errors of a misspelt env id.

use crate::{drape, refused};

#[test]
fn envs_lists_every_registered_id() {
    let out = drape().arg("envs").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for s in drape_envs::registry() {
        assert!(text.contains(&s.id), "{} missing from `drape envs`", s.id);
    }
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
