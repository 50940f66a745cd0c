//! AprilTag calibration: the tag's pose recovered from a rendered image of it matches the true
//! pose of the camera.

use drape_envs::Camera;
use drape_envs::render::{Geometry, Lighting, Renderer, Shape};
use drape_sim2real::calibration::{detect_tag, tag_pattern};
use drape_sim2real::config::Tag;
use drape_sim2real::geometry::{Intrinsics, Pose};

/// Height of the printed tag's surface (m).
const TAG_Z: f64 = 0.0011;

/// The tag lying on the table at the world origin (tag x = world x, tag y = world y), printed
/// with a white margin of two cells (with one, on a darker table, aruco does not find it).
fn tag_shapes(tag: &Tag) -> Vec<Shape> {
    let pattern = tag_pattern(&tag.family, tag.id).unwrap();
    let n = pattern.len();
    let cell = tag.size / n as f64;
    let mut shapes = vec![Shape {
        geometry: Geometry::Floor {
            half: [0.5, 0.5],
            z: 0.0,
        },
        color: [0.2, 0.5, 0.3],
        object: 0,
    }];
    let margin = tag.size / 2.0 + 2.0 * cell;
    // white paper 1 mm thick, the black cells printed 0.1 mm above it (TAG_Z is their top)
    shapes.push(Shape {
        geometry: Geometry::Cuboid {
            center: [0.0, 0.0, 0.0005],
            half: [margin, margin, 0.0005],
        },
        color: [1.0, 1.0, 1.0],
        object: 0,
    });
    for (r, row) in pattern.iter().enumerate() {
        for (c, &black) in row.iter().enumerate() {
            if black {
                let x = -tag.size / 2.0 + (c as f64 + 0.5) * cell;
                let y = tag.size / 2.0 - (r as f64 + 0.5) * cell;
                shapes.push(Shape {
                    geometry: Geometry::Cuboid {
                        center: [x, y, TAG_Z - 0.00005],
                        half: [cell / 2.0, cell / 2.0, 0.00005],
                    },
                    color: [0.02, 0.02, 0.02],
                    object: 0,
                });
            }
        }
    }
    shapes
}

/// A 640×480 camera 0.7 m above the table, turned and tilted: column k of `rotation` is camera
/// axis k in world coordinates.
fn camera(tilt: f64, turn: f64) -> Camera {
    let (st, ct) = tilt.sin_cos();
    let (sp, cp) = turn.sin_cos();
    // looking down (camera z = −world z), tilted about world x, then turned about world z
    let down = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
    let tilt_m = [[1.0, 0.0, 0.0], [0.0, ct, -st], [0.0, st, ct]];
    let turn_m = [[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]];
    let mul = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| {
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        m
    };
    let rotation = mul(turn_m, mul(tilt_m, down));
    // keep the tag (at the origin) on the optical axis
    let axis = [rotation[0][2], rotation[1][2], rotation[2][2]];
    let dist = 0.7;
    Camera {
        width: 640,
        height: 480,
        fx: 600.0,
        fy: 600.0,
        cx: 320.0,
        cy: 240.0,
        rotation,
        position: [
            -dist * axis[0] + 0.03,
            -dist * axis[1] - 0.02,
            -dist * axis[2],
        ],
    }
}

#[test]
fn the_tag_pose_is_recovered_from_a_rendered_image() {
    let tag = Tag {
        family: "36h11".into(),
        id: 3,
        size: 0.08,
    };
    let shapes = tag_shapes(&tag);
    let (mut worst_t, mut worst_r, mut worst_p) = (0.0f64, 0.0f64, 0.0f64);
    for (tilt, turn) in [(0.0, 0.0), (0.15, 0.4), (0.3, -1.0), (0.25, 2.5)] {
        let cam = camera(tilt, turn);
        let obs = Renderer::new().render(&cam, &shapes, &Lighting::default());
        let rgb: Vec<u8> = obs.rgb.iter().copied().collect();
        let intrinsics = Intrinsics::of_camera(&cam);
        let got = detect_tag(&rgb, 640, 480, &intrinsics, &[], &tag).unwrap();
        // truth: tag (= world) → camera
        let world_t_camera = Pose {
            rotation: cam.rotation,
            translation: cam.position,
        };
        let truth = world_t_camera.inverse();
        let dt = (0..3)
            .map(|k| (got.translation[k] - truth.translation[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        // angle of the rotation between them
        let rel = got.compose(&truth.inverse()).rotation;
        let angle = (((rel[0][0] + rel[1][1] + rel[2][2] - 1.0) / 2.0).clamp(-1.0, 1.0))
            .acos()
            .to_degrees();
        // what calibration is for: table points 15 cm from the tag, seen through the camera and
        // mapped back with the recovered pose, land within 5 mm of the truth
        for p in [[0.15, 0.0, 0.0], [0.0, -0.15, 0.0], [-0.1, 0.1, 0.0]] {
            let c = truth.apply([p[0], p[1], p[2] - TAG_Z]);
            let back = got.inverse().apply(c);
            let err = ((back[0] - p[0]).powi(2) + (back[1] - p[1]).powi(2)).sqrt();
            worst_p = worst_p.max(err);
        }
        worst_t = worst_t.max(dt);
        worst_r = worst_r.max(angle);
        assert!(
            dt < 0.005,
            "tilt {tilt} turn {turn}: translation off by {:.1} mm",
            dt * 1e3
        );
        assert!(
            angle < 3.0,
            "tilt {tilt} turn {turn}: rotation off by {angle:.2}°"
        );
    }
    assert!(
        worst_p < 0.005,
        "table points off by up to {:.1} mm",
        worst_p * 1e3
    );
    eprintln!(
        "tag pose from 640×480 renders at 0.7 m: worst translation error {:.2} mm, worst rotation error {worst_r:.2}°",
        worst_t * 1e3
    );
}

#[test]
fn a_missing_tag_is_a_clear_error() {
    let tag = Tag {
        family: "36h11".into(),
        id: 3,
        size: 0.08,
    };
    let other = Tag {
        family: "36h11".into(),
        id: 7,
        size: 0.08,
    };
    let cam = camera(0.0, 0.0);
    let obs = Renderer::new().render(&cam, &tag_shapes(&other), &Lighting::default());
    let rgb: Vec<u8> = obs.rgb.iter().copied().collect();
    let k = Intrinsics::of_camera(&cam);
    let e = detect_tag(&rgb, 640, 480, &k, &[], &tag)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("tag 36h11 3 not found") && e.contains("[7]"),
        "{e}"
    );
    let e = tag_pattern("36h12", 0).unwrap_err().to_string();
    assert!(e.contains("36h11"), "{e}");
}
