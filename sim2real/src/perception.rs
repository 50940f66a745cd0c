//! Perception of the real cell with OpenCV: a native colour + depth frame becomes the same
//! observation the simulator gives (`rgb`, `depth` in metres, `mask`), at the observation size.
//!
//! 1. Undistort colour (bilinear) and depth (nearest: depth values are never blended) with the
//!    camera's distortion model.
//! 2. Crop the configured square.
//! 3. Downsize with a Gaussian pyramid (`pyrDown`, halving) to the level at least
//!    [`SEGMENTATION_OVERSAMPLE`] times the observation size, and area-resize that to the
//!    observation size; depth follows by nearest-neighbour sampling. The native pixels per
//!    observation pixel are returned in an [`ImageMap`], so actions map back to native pixels.
//! 4. Segment the object on the pyramid level by watershed on the colour image (the mask is
//!    then reduced by area: an observation pixel is object when at least half of it is), so a
//!    thin rope survives the markers' erosion. Markers are the pixels clearly like the
//!    background (colour distance to the background colour, the most common colour of the crop,
//!    below [`Segmentation::background_distance`]) and those clearly unlike it (above
//!    [`Segmentation::object_distance`], eroded); watershed settles the rest.
//! 5. Remove the robot: object pixels standing higher above the table (its depth: the median of
//!    the background pixels) than [`Segmentation::robot_height`] are the arm or gripper, not the
//!    cloth or rope.

use drape_envs::Observation;
use ndarray::{Array2, Array3};
use opencv::core::{self, Mat, Rect, Scalar, Size, Vec3b};
use opencv::prelude::*;
use opencv::{calib3d, imgproc};

use crate::error::{RealError, Result};
use crate::geometry::{ImageMap, Intrinsics};

/// Thresholds of the segmentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segmentation {
    /// Colour distance (0–441, RGB Euclidean) below which a pixel is surely background.
    pub background_distance: f64,
    /// Colour distance above which a pixel is surely object.
    pub object_distance: f64,
    /// Height above the table (m) above which an object pixel is the robot.
    pub robot_height: f64,
}

impl Default for Segmentation {
    fn default() -> Self {
        Self {
            background_distance: 30.0,
            object_distance: 70.0,
            robot_height: 0.08,
        }
    }
}

/// A native camera frame: colour (`rgb8`, row-major) and depth (metres, registered to colour).
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Width (pixels).
    pub width: usize,
    /// Height (pixels).
    pub height: usize,
    /// `height × width × 3` bytes.
    pub rgb: Vec<u8>,
    /// `height × width` metres; 0 or NaN where the sensor has no reading.
    pub depth: Vec<f32>,
}

fn cv(e: opencv::Error) -> RealError {
    RealError::Perception(e.to_string())
}

/// Undistorts `mat` with intrinsics `k` and distortion `d` (OpenCV's model; empty = none).
fn undistort(mat: &Mat, k: &Intrinsics, d: &[f64], interpolation: i32) -> Result<Mat> {
    if d.iter().all(|c| *c == 0.0) {
        return mat.try_clone().map_err(cv);
    }
    let km =
        Mat::from_slice_2d(&[[k.fx, 0.0, k.cx], [0.0, k.fy, k.cy], [0.0, 0.0, 1.0]]).map_err(cv)?;
    let dm = Mat::from_slice(d).map_err(cv)?.try_clone().map_err(cv)?;
    let size = mat.size().map_err(cv)?;
    let (mut map1, mut map2) = (Mat::default(), Mat::default());
    calib3d::init_undistort_rectify_map(
        &km,
        &dm,
        &Mat::default(),
        &km,
        size,
        core::CV_32FC1,
        &mut map1,
        &mut map2,
    )
    .map_err(cv)?;
    let mut out = Mat::default();
    imgproc::remap(
        mat,
        &mut out,
        &map1,
        &map2,
        interpolation,
        core::BORDER_CONSTANT,
        Scalar::all(0.0),
    )
    .map_err(cv)?;
    Ok(out)
}

/// Halves with `pyrDown` while the image stays at least `floor` pixels wide.
fn pyramid_to(mut img: Mat, floor: i32) -> Result<Mat> {
    while img.cols() / 2 >= floor {
        let mut next = Mat::default();
        let half = Size::new((img.cols() + 1) / 2, (img.rows() + 1) / 2);
        imgproc::pyr_down(&img, &mut next, half, core::BORDER_DEFAULT).map_err(cv)?;
        img = next;
    }
    Ok(img)
}

/// Resizes to `n`×`n` with `interpolation`.
fn resized(img: &Mat, n: i32, interpolation: i32) -> Result<Mat> {
    let mut out = Mat::default();
    imgproc::resize(img, &mut out, Size::new(n, n), 0.0, 0.0, interpolation).map_err(cv)?;
    Ok(out)
}

/// Segmentation works at (at least) this many times the observation size, so that a rope a
/// pixel or two wide in the observation is many pixels wide where the markers are eroded and
/// the watershed draws its borders.
pub const SEGMENTATION_OVERSAMPLE: i32 = 8;

/// The background colour: the mean colour of the most common colour cell (16 levels per
/// channel). On an uncluttered table the table is most of the image.
fn background_colour(bytes: &[u8]) -> [f64; 3] {
    let mut counts = vec![(0usize, [0.0f64; 3]); 16 * 16 * 16];
    for p in bytes.chunks_exact(3) {
        let cell =
            (usize::from(p[0]) / 16) * 256 + (usize::from(p[1]) / 16) * 16 + usize::from(p[2]) / 16;
        let e = &mut counts[cell];
        e.0 += 1;
        for (acc, &x) in e.1.iter_mut().zip(p) {
            *acc += f64::from(x);
        }
    }
    let (n, sum) = counts.into_iter().max_by_key(|e| e.0).expect("4096 cells");
    sum.map(|x| x / n.max(1) as f64)
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Turns a native frame into an observation of `size`×`size` pixels (see the module docs).
pub fn observe(
    frame: &Frame,
    intrinsics: &Intrinsics,
    distortion: &[f64],
    crop: Rect,
    size: usize,
    seg: &Segmentation,
) -> Result<(Observation, ImageMap)> {
    let (w, h) = (frame.width as i32, frame.height as i32);
    if frame.rgb.len() != frame.width * frame.height * 3
        || frame.depth.len() != frame.width * frame.height
    {
        return Err(RealError::Perception(format!(
            "frame buffers do not match {}×{}: {} colour bytes, {} depth values",
            frame.width,
            frame.height,
            frame.rgb.len(),
            frame.depth.len()
        )));
    }
    if crop.x < 0
        || crop.y < 0
        || crop.width != crop.height
        || crop.x + crop.width > w
        || crop.y + crop.height > h
    {
        return Err(RealError::Perception(format!(
            "crop {crop:?} is not a square inside the {w}×{h} image"
        )));
    }
    let rgb = Mat::new_rows_cols_with_bytes::<Vec3b>(h, w, &frame.rgb)
        .and_then(|m| m.try_clone())
        .map_err(cv)?;
    let depth = Mat::new_rows_cols_with_data::<f32>(h, w, &frame.depth)
        .and_then(|m| m.try_clone())
        .map_err(cv)?;
    let rgb = undistort(&rgb, intrinsics, distortion, imgproc::INTER_LINEAR)?;
    let depth = undistort(&depth, intrinsics, distortion, imgproc::INTER_NEAREST)?;
    let rgb = Mat::roi(&rgb, crop).map_err(cv)?.try_clone().map_err(cv)?;
    let depth = Mat::roi(&depth, crop)
        .map_err(cv)?
        .try_clone()
        .map_err(cv)?;
    let n = size as i32;
    // the pyramid level at least 4× the observation size: segment there, then reduce
    let level = pyramid_to(rgb, SEGMENTATION_OVERSAMPLE * n)?;
    let m = level.cols();
    let level_depth = resized(&depth, m, imgproc::INTER_NEAREST)?;
    let level_bytes = level.data_bytes().map_err(cv)?.to_vec();
    let level_depth_vals: Vec<f32> = level_depth.data_typed::<f32>().map_err(cv)?.to_vec();
    let level_mask = segment(&level, &level_bytes, &level_depth_vals, m as usize, seg)?;
    let mask_f: Vec<f32> = level_mask.iter().map(|&x| f32::from(x)).collect();
    let mask_mat = Mat::new_rows_cols_with_data::<f32>(m, m, &mask_f)
        .and_then(|x| x.try_clone())
        .map_err(cv)?;
    let coverage = resized(&mask_mat, n, imgproc::INTER_AREA)?;
    let mask: Vec<u8> = coverage
        .data_typed::<f32>()
        .map_err(cv)?
        .iter()
        .map(|&c| u8::from(c >= 0.5))
        .collect();
    let small = resized(&level, n, imgproc::INTER_AREA)?;
    let small_depth = resized(&depth, n, imgproc::INTER_NEAREST)?;
    let map = ImageMap {
        crop_x: crop.x as u32,
        crop_y: crop.y as u32,
        scale: f64::from(crop.width) / size as f64,
    };
    let bytes = small.data_bytes().map_err(cv)?.to_vec();
    let depth_vals: Vec<f32> = small_depth.data_typed::<f32>().map_err(cv)?.to_vec();
    let mask = Array2::from_shape_vec((size, size), mask).expect("an n×n mask");
    let obs = Observation {
        rgb: Array3::from_shape_vec((size, size, 3), bytes).expect("an n×n×3 image"),
        depth: Array2::from_shape_vec((size, size), depth_vals).expect("an n×n depth image"),
        mask,
    };
    Ok((obs, map))
}

/// Watershed segmentation and robot removal (steps 4 and 5 of the module docs).
fn segment(
    img: &Mat,
    bytes: &[u8],
    depth: &[f32],
    size: usize,
    seg: &Segmentation,
) -> Result<Array2<u8>> {
    let px = |i: usize| {
        [
            f64::from(bytes[3 * i]),
            f64::from(bytes[3 * i + 1]),
            f64::from(bytes[3 * i + 2]),
        ]
    };
    let bg = background_colour(bytes);
    let dist: Vec<f64> = (0..size * size)
        .map(|i| {
            let p = px(i);
            ((p[0] - bg[0]).powi(2) + (p[1] - bg[1]).powi(2) + (p[2] - bg[2]).powi(2)).sqrt()
        })
        .collect();
    // markers: 1 = background, 2 = object, 0 = unknown
    let sure_object: Vec<u8> = dist
        .iter()
        .map(|d| u8::from(*d > seg.object_distance))
        .collect();
    let sure_object =
        Mat::new_rows_cols_with_data::<u8>(size as i32, size as i32, &sure_object).map_err(cv)?;
    let mut eroded = Mat::default();
    let kernel = imgproc::get_structuring_element(
        imgproc::MORPH_RECT,
        Size::new(3, 3),
        core::Point::new(-1, -1),
    )
    .map_err(cv)?;
    imgproc::erode(
        &sure_object,
        &mut eroded,
        &kernel,
        core::Point::new(-1, -1),
        1,
        core::BORDER_CONSTANT,
        Scalar::all(0.0),
    )
    .map_err(cv)?;
    let eroded = eroded.data_bytes().map_err(cv)?.to_vec();
    let mut markers: Vec<i32> = (0..size * size)
        .map(|i| {
            if eroded[i] != 0 {
                2
            } else if dist[i] < seg.background_distance {
                1
            } else {
                0
            }
        })
        .collect();
    {
        let mut m = Mat::new_rows_cols_with_data_mut::<i32>(size as i32, size as i32, &mut markers)
            .map_err(cv)?;
        imgproc::watershed(img, &mut m).map_err(cv)?;
    }
    let table: Vec<f64> = (0..size * size)
        .filter(|&i| markers[i] == 1 && depth[i].is_finite() && depth[i] > 0.0)
        .map(|i| f64::from(depth[i]))
        .collect();
    let table_depth = median(table);
    // watershed draws its region borders (-1) on pixels; give each to the side its colour is
    // nearer
    let middle = 0.5 * (seg.background_distance + seg.object_distance);
    let mask: Vec<u8> = (0..size * size)
        .map(|i| {
            let object = markers[i] == 2 || (markers[i] == -1 && dist[i] > middle);
            let robot = table_depth.is_finite()
                && depth[i].is_finite()
                && depth[i] > 0.0
                && table_depth - f64::from(depth[i]) > seg.robot_height;
            u8::from(object && !robot)
        })
        .collect();
    Ok(Array2::from_shape_vec((size, size), mask).expect("an n×n mask"))
}
