//! Perception on sim-rendered native frames gives the simulator's exact mask (IoU ≥ 0.9), and
//! the robot is removed by its height.

use drape_envs::metrics::iou;
use drape_envs::{Env, EnvConfig, Observation, make};
use drape_sim2real::geometry::Intrinsics;
use drape_sim2real::perception::{Frame, Segmentation, observe};
use opencv::core::Rect;

const NATIVE: usize = 512;
/// A crop inside the walls (the uncluttered background the segmentation assumes): 448 px =
/// 7 native pixels per observation pixel.
const CROP: (usize, usize) = (32, 448);

/// The exact native mask, cropped and reduced by area to 64 px (object where ≥ half is).
fn reference(native: &Observation) -> ndarray::Array2<u8> {
    let (o, side) = CROP;
    let k = side / 64;
    ndarray::Array2::from_shape_fn((64, 64), |(r, c)| {
        let mut n = 0;
        for dr in 0..k {
            for dc in 0..k {
                n += usize::from(native.mask[[o + r * k + dr, o + c * k + dc]] != 0);
            }
        }
        u8::from(2 * n >= k * k)
    })
}

fn crop() -> Rect {
    Rect::new(CROP.0 as i32, CROP.0 as i32, CROP.1 as i32, CROP.1 as i32)
}

fn frame(obs: &Observation) -> Frame {
    Frame {
        width: obs.width(),
        height: obs.height(),
        rgb: obs.rgb.iter().copied().collect(),
        depth: obs.depth.iter().copied().collect(),
    }
}

/// The render camera's intrinsics at the native size.
fn intrinsics(env: &drape_envs::SimEnv) -> Intrinsics {
    Intrinsics::of_camera(&env.spec().unwrap().task.scene_spec().camera(NATIVE))
}

#[test]
fn the_mask_from_native_frames_matches_the_simulator() {
    let config = EnvConfig {
        domain_randomization: true,
        ..EnvConfig::default()
    };
    let mut worst = 1.0f64;
    for id in ["drape/SmoothCloth-v0", "drape/FlattenRope-v0"] {
        let mut env = make(id, &config).unwrap();
        for seed in 0..10 {
            env.reset(Some(seed)).unwrap();
            let native = env.render(NATIVE).unwrap();
            let k = intrinsics(&env);
            let (seen, map) = observe(
                &frame(&native),
                &k,
                &[],
                crop(),
                64,
                &Segmentation::default(),
            )
            .unwrap();
            assert_eq!(map.scale, 7.0);
            let want = reference(&native);
            let score = iou(&seen.mask, &want);
            worst = worst.min(score);
            assert!(score >= 0.9, "{id} seed {seed}: mask IoU {score:.3}");
            // depth keeps metres: the observation pixel samples the native depth there
            let d = seen.depth[[32, 32]];
            let native_d = native.depth[[CROP.0 + 32 * 7, CROP.0 + 32 * 7]];
            assert!((d - native_d).abs() < 0.02, "{id}: depth {d} vs {native_d}");
        }
    }
    eprintln!(
        "perception on {NATIVE}-px sim frames with domain randomisation: worst mask IoU {worst:.3}"
    );
}

#[test]
fn the_robot_is_removed_by_its_height() {
    let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default()).unwrap();
    env.reset(Some(1)).unwrap();
    let native = env.render(NATIVE).unwrap();
    let mut f = frame(&native);
    // a grey gripper 20 cm above the table over part of the cloth
    let table = native.depth[[40, 40]];
    for r in 130..200 {
        for c in 130..190 {
            let i = r * NATIVE + c;
            f.rgb[3 * i..3 * i + 3].copy_from_slice(&[200, 200, 200]);
            f.depth[i] = table - 0.2;
        }
    }
    let k = intrinsics(&env);
    let (seen, _) = observe(&f, &k, &[], crop(), 64, &Segmentation::default()).unwrap();
    // native rows/cols 130..200 × 130..190 are observation rows 14..24, columns 14..23
    let gripper = |r: usize, c: usize| (14..24).contains(&r) && (14..23).contains(&c);
    for r in 15..23 {
        for c in 15..22 {
            assert_eq!(seen.mask[[r, c]], 0, "robot pixel ({c}, {r}) in the mask");
        }
    }
    // the cloth outside it is still found
    let mut expected = reference(&native);
    let mut outside = seen.mask.clone();
    for ((r, c), x) in expected.indexed_iter_mut() {
        if gripper(r, c) {
            *x = 0;
            outside[[r, c]] = 0;
        }
    }
    let score = iou(&outside, &expected);
    assert!(score >= 0.9, "IoU {score:.3}");
}

#[test]
fn malformed_frames_and_crops_are_refused() {
    let k = Intrinsics {
        fx: 500.0,
        fy: 500.0,
        cx: 32.0,
        cy: 32.0,
        width: 64,
        height: 64,
    };
    let f = Frame {
        width: 64,
        height: 64,
        rgb: vec![0; 10],
        depth: vec![0.0; 64 * 64],
    };
    let e = observe(
        &f,
        &k,
        &[],
        Rect::new(0, 0, 64, 64),
        64,
        &Segmentation::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("do not match"), "{e}");
    let f = Frame {
        width: 64,
        height: 64,
        rgb: vec![0; 64 * 64 * 3],
        depth: vec![0.0; 64 * 64],
    };
    let e = observe(
        &f,
        &k,
        &[],
        Rect::new(10, 0, 64, 64),
        32,
        &Segmentation::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("not a square inside"), "{e}");
}
