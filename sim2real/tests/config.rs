//! The real cell's configuration: the example parses; bad files name what is wrong.

use drape_sim2real::config::RealConfig;

const EXAMPLE: &str = include_str!("../config/example.toml");

fn err(text: &str) -> String {
    RealConfig::from_toml(text).unwrap_err().to_string()
}

#[test]
fn the_example_parses() {
    let c = RealConfig::from_toml(EXAMPLE).unwrap();
    assert_eq!(c.tag.family, "36h11");
    assert_eq!(c.crop.size, 640);
    assert!(c.base_t_tag.pose().is_ok());
}

#[test]
fn unknown_keys_missing_fields_and_bad_values_are_named() {
    let e = err(&EXAMPLE.replace("max_speed = 0.25", "max_sped = 0.25"));
    assert!(e.contains("max_sped") && e.contains("example.toml"), "{e}");
    let e = err(&EXAMPLE.replace(
        "[tag]\nfamily = \"36h11\"\nid = 0\n",
        "[tag]\nfamily = \"36h11\"\n",
    ));
    assert!(e.contains("missing field") && e.contains("id"), "{e}");
    let e = err(&EXAMPLE.replace("family = \"36h11\"", "family = \"36h10\""));
    assert!(e.contains("36h10") && e.contains("25h9"), "{e}");
    let e = err(&EXAMPLE.replace("max_accel = 0.5", "max_accel = -0.5"));
    assert!(
        e.contains("motion.max_accel") && e.contains("positive"),
        "{e}"
    );
    let e = err(&EXAMPLE.replace("size = 640", "size = 32"));
    assert!(e.contains("crop.size"), "{e}");
    let e = err(&EXAMPLE.replace("min = [0.25, -0.35, 0.0]", "min = [0.9, -0.35, 0.0]"));
    assert!(e.contains("workspace.min[0]"), "{e}");
    let e = err(&EXAMPLE.replace(
        "quaternion = [1.0, 0.0, 0.0, 0.0]",
        "quaternion = [0.0, 0.0, 0.0, 0.0]",
    ));
    assert!(e.contains("base_t_tag") && e.contains("quaternion"), "{e}");
    let e = err(&EXAMPLE.replace("arm = \"franka-panda\"", "arm = \"ur5\""));
    assert!(e.contains("ur5") && e.contains("franka-panda"), "{e}");
    let e = err(&EXAMPLE.replace("park = [0.30, -0.30, 0.30]", "park = [0.30, -0.30, 0.60]"));
    assert!(
        e.contains("motion.park") && e.contains("workspace box"),
        "{e}"
    );
    // inside the box, but beyond the arm's reach with the fingertips down
    let far = EXAMPLE
        .replace("max = [0.80, 0.35, 0.45]", "max = [0.95, 0.35, 0.45]")
        .replace("park = [0.30, -0.30, 0.30]", "park = [0.93, 0.30, 0.0]");
    let e = err(&far);
    assert!(e.contains("motion.park") && e.contains("reach"), "{e}");
    let c = RealConfig::from_toml(&far.replace("arm = \"franka-panda\"\n", "")).unwrap();
    assert_eq!(
        c.arm, None,
        "without an arm model only the box bounds the targets"
    );
}
