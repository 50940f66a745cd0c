//! The simulated robot's camera: a native-resolution RGB-D camera at the pose of the
//! simulator's observation camera, whose configured crop sees exactly the simulator's view, with
//! an AprilTag printed on the table where the configuration's `base_t_tag` says (the walls of
//! the simulator are not drawn: a real table has none). Frames become `sensor_msgs/Image` and
//! `CameraInfo` messages.

use drape_envs::render::{Geometry, Shape};
use drape_envs::{Camera, Observation};

use crate::calibration::tag_pattern;
use crate::config::{RealConfig, Tag};
use crate::error::{RealError, Result};
use crate::geometry::{Intrinsics, Pose};
use crate::msgs::{CameraInfo, Header, Image, Time};

/// The native camera that sees, through the crop of `config`, what `scene_camera` (the
/// simulator's observation camera) sees: the same pose, intrinsics scaled by the crop's native
/// pixels per observation pixel, `width`×`height` pixels.
pub fn native_camera(
    config: &RealConfig,
    scene_camera: &Camera,
    width: u32,
    height: u32,
) -> Result<Camera> {
    let c = &config.crop;
    if c.x + c.size > width || c.y + c.size > height {
        return Err(RealError::Config(format!(
            "crop ({}, {}) size {} does not fit the simulated {width}×{height} camera; choose a crop inside it or a larger simulated image",
            c.x, c.y, c.size
        )));
    }
    let base = scene_camera.resized(config.image_size as usize, config.image_size as usize);
    let s = f64::from(c.size) / f64::from(config.image_size);
    Ok(Camera {
        width: width as usize,
        height: height as usize,
        fx: base.fx * s,
        fy: base.fy * s,
        cx: f64::from(c.x) + base.cx * s,
        cy: f64::from(c.y) + base.cy * s,
        ..base
    })
}

/// `sensor_msgs/CameraInfo` of a camera (no distortion).
pub fn camera_info(camera: &Camera, stamp: Time, frame_id: &str) -> CameraInfo {
    let k = Intrinsics::of_camera(camera);
    CameraInfo {
        header: Header {
            stamp,
            frame_id: frame_id.into(),
        },
        height: k.height,
        width: k.width,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [
            k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0,
        ],
        ..CameraInfo::default()
    }
}

/// The tag as the renderer draws it: white paper with a margin of two cells from the table up to
/// the printed surface, black cells 0.1 mm thick on top. `world_t_tag` must be flat on the table
/// with the tag's axes along the world's (the renderer's boxes are axis-aligned); its z is the
/// printed surface.
pub fn tag_shapes(tag: &Tag, world_t_tag: &Pose, table_z: f64) -> Result<Vec<Shape>> {
    let r = &world_t_tag.rotation;
    let aligned =
        (0..3).all(|i| (0..3).all(|j| (r[i][j] - f64::from(u8::from(i == j))).abs() < 1e-6));
    if !aligned {
        return Err(RealError::Config(
            "the simulated robot prints the tag flat with its axes along the base's; set base_t_tag.quaternion = [1.0, 0.0, 0.0, 0.0]".into(),
        ));
    }
    let [x0, y0, top] = world_t_tag.translation;
    let paper = top - table_z - 0.0001;
    if !(0.0..=0.01).contains(&paper) || paper == 0.0 {
        return Err(RealError::Config(format!(
            "base_t_tag lies {:.4} m above the table; the simulated tag is paper on the table: put base_t_tag's z 0.2 to 10 mm above workspace.table_z",
            top - table_z
        )));
    }
    let pattern = tag_pattern(&tag.family, tag.id)?;
    let n = pattern.len();
    let cell = tag.size / n as f64;
    let margin = tag.size / 2.0 + 2.0 * cell;
    let mut shapes = vec![Shape {
        geometry: Geometry::Cuboid {
            center: [x0, y0, table_z + paper / 2.0],
            half: [margin, margin, paper / 2.0],
        },
        color: [1.0, 1.0, 1.0],
        object: 0,
    }];
    for (row, cells) in pattern.iter().enumerate() {
        for (col, &black) in cells.iter().enumerate() {
            if black {
                shapes.push(Shape {
                    geometry: Geometry::Cuboid {
                        center: [
                            x0 - tag.size / 2.0 + (col as f64 + 0.5) * cell,
                            y0 + tag.size / 2.0 - (row as f64 + 0.5) * cell,
                            top - 0.00005,
                        ],
                        half: [cell / 2.0, cell / 2.0, 0.00005],
                    },
                    color: [0.02, 0.02, 0.02],
                    object: 0,
                });
            }
        }
    }
    Ok(shapes)
}

/// The colour image (`rgb8`) of a rendered frame.
pub fn color_image(frame: &Observation, stamp: Time, frame_id: &str) -> Image {
    let w = frame.width() as u32;
    let data = frame.rgb.iter().copied().collect();
    image(frame, stamp, frame_id, "rgb8", 3 * w, data)
}

/// An `Image` of `frame`'s size with the given pixel layout.
fn image(
    frame: &Observation,
    stamp: Time,
    frame_id: &str,
    encoding: &str,
    step: u32,
    data: Vec<u8>,
) -> Image {
    Image {
        header: Header {
            stamp,
            frame_id: frame_id.into(),
        },
        height: frame.height() as u32,
        width: frame.width() as u32,
        encoding: encoding.into(),
        is_bigendian: 0,
        step,
        data,
    }
}

/// The depth image of a rendered frame: `32FC1` metres when `depth_scale` is 1, else `16UC1`
/// in units of `depth_scale` metres (as a RealSense publishes millimetres).
pub fn depth_image(frame: &Observation, depth_scale: f64, stamp: Time, frame_id: &str) -> Image {
    let w = frame.width() as u32;
    let (encoding, step, data) = if depth_scale == 1.0 {
        (
            "32FC1",
            4 * w,
            frame.depth.iter().flat_map(|d| d.to_le_bytes()).collect(),
        )
    } else {
        (
            "16UC1",
            2 * w,
            frame
                .depth
                .iter()
                .flat_map(|&d| {
                    let units = (f64::from(d) / depth_scale).round().clamp(0.0, 65535.0) as u16;
                    units.to_le_bytes()
                })
                .collect(),
        )
    };
    image(frame, stamp, frame_id, encoding, step, data)
}
