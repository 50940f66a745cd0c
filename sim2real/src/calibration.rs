//! Camera calibration through an AprilTag: OpenCV's aruco module finds the tag in the colour
//! image and `solvePnP` (the IPPE method for squares) gives its pose in the camera frame,
//! `camera_T_tag`; with the measured `base_T_tag` that calibrates the camera against the robot
//! ([`Calibration`](crate::geometry::Calibration)).
//!
//! Print the tag with a white margin of at least two cells: with one, on a darker table, the
//! detector does not find it (measured).
//!
//! Tag frame (OpenCV's marker convention): origin at the tag's centre, x to the right and y up
//! as the tag is printed, z out of the tag towards the camera.

use opencv::core::{self, Mat, Point2f, Point3f, Vector};
use opencv::prelude::*;
use opencv::{aruco, calib3d, imgproc};

use crate::config::Tag;
use crate::error::{RealError, Result};
use crate::geometry::{Intrinsics, Pose};

fn cv(e: opencv::Error) -> RealError {
    RealError::Perception(e.to_string())
}

/// The aruco dictionary of a tag family, with the number of code cells per side.
fn dictionary(family: &str) -> Result<(core::Ptr<aruco::Dictionary>, i32)> {
    let (name, cells) = match family {
        "36h11" => (aruco::DICT_APRILTAG_36h11, 6),
        "25h9" => (aruco::DICT_APRILTAG_25h9, 5),
        "16h5" => (aruco::DICT_APRILTAG_16h5, 4),
        other => {
            return Err(RealError::Config(format!(
                "tag family '{other}' is not supported; use 36h11, 25h9 or 16h5"
            )));
        }
    };
    Ok((
        aruco::get_predefined_dictionary_i32(name).map_err(cv)?,
        cells,
    ))
}

/// The tag's cells, row by row from the top as printed, `true` = black, including the one-cell
/// black border (so 8×8 for 36h11). The simulated robot paints the tag from this.
pub fn tag_pattern(family: &str, id: u32) -> Result<Vec<Vec<bool>>> {
    let (dict, code) = dictionary(family)?;
    let cells = code + 2;
    let px = 10;
    let mut img = Mat::default();
    aruco::draw_marker(&dict, id as i32, cells * px, &mut img, 1).map_err(cv)?;
    let data = img.data_bytes().map_err(cv)?;
    let side = (cells * px) as usize;
    Ok((0..cells as usize)
        .map(|r| {
            (0..cells as usize)
                .map(|c| data[(r * 10 + 5) * side + c * 10 + 5] < 128)
                .collect()
        })
        .collect())
}

/// Finds `tag` in an `rgb8` image and returns `camera_T_tag` (tag frame → camera frame).
pub fn detect_tag(
    rgb: &[u8],
    width: usize,
    height: usize,
    intrinsics: &Intrinsics,
    distortion: &[f64],
    tag: &Tag,
) -> Result<Pose> {
    if rgb.len() != width * height * 3 {
        return Err(RealError::Perception(format!(
            "colour buffer has {} bytes, a {width}×{height} rgb8 image has {}",
            rgb.len(),
            width * height * 3
        )));
    }
    let (dict, _) = dictionary(&tag.family)?;
    let img = Mat::new_rows_cols_with_bytes::<core::Vec3b>(height as i32, width as i32, rgb)
        .and_then(|m| m.try_clone())
        .map_err(cv)?;
    let mut gray = Mat::default();
    imgproc::cvt_color_def(&img, &mut gray, imgproc::COLOR_RGB2GRAY).map_err(cv)?;
    let mut corners: Vector<Vector<Point2f>> = Vector::new();
    let mut ids: Vector<i32> = Vector::new();
    // sub-pixel corners: without them the tag's apparent size, and so its distance, is off by
    // up to a pixel (measured 6 mm at 0.7 m for an 8 cm tag)
    let mut params = aruco::DetectorParameters::create().map_err(cv)?;
    params.set_corner_refinement_method(aruco::CORNER_REFINE_SUBPIX);
    let mut rejected: Vector<Vector<Point2f>> = Vector::new();
    aruco::detect_markers(&gray, &dict, &mut corners, &mut ids, &params, &mut rejected)
        .map_err(cv)?;
    let found: Vec<i32> = ids.iter().collect();
    let k = found.iter().position(|&i| i == tag.id as i32).ok_or_else(|| {
        RealError::Perception(format!(
            "tag {} {} not found in the image (found ids {found:?}); check tag.family, tag.id and that the tag is in view and lit",
            tag.family, tag.id
        ))
    })?;
    let image_points = corners.get(k).map_err(cv)?;
    let h = (tag.size / 2.0) as f32;
    let object_points: Vector<Point3f> = Vector::from_iter([
        Point3f::new(-h, h, 0.0),
        Point3f::new(h, h, 0.0),
        Point3f::new(h, -h, 0.0),
        Point3f::new(-h, -h, 0.0),
    ]);
    let i = intrinsics;
    let km =
        Mat::from_slice_2d(&[[i.fx, 0.0, i.cx], [0.0, i.fy, i.cy], [0.0, 0.0, 1.0]]).map_err(cv)?;
    let dm = Mat::from_slice(distortion)
        .and_then(|m| m.try_clone())
        .map_err(cv)?;
    let (mut rvec, mut tvec) = (Mat::default(), Mat::default());
    let ok = calib3d::solve_pnp(
        &object_points,
        &image_points,
        &km,
        &dm,
        &mut rvec,
        &mut tvec,
        false,
        calib3d::SOLVEPNP_IPPE_SQUARE,
    )
    .map_err(cv)?;
    if !ok {
        return Err(RealError::Perception(
            "solvePnP found no pose for the tag's corners".into(),
        ));
    }
    let mut rot = Mat::default();
    calib3d::rodrigues_def(&rvec, &mut rot).map_err(cv)?;
    let r = rot.data_typed::<f64>().map_err(cv)?;
    let t = tvec.data_typed::<f64>().map_err(cv)?;
    Ok(Pose {
        rotation: [[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]],
        translation: [t[0], t[1], t[2]],
    })
}
