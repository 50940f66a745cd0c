//! From ROS camera messages to a perception [`Frame`] and [`Intrinsics`]: `sensor_msgs/Image`
//! colour (`rgb8`, `bgr8`) and registered depth (`16UC1` in depth units, `32FC1` in metres),
//! `sensor_msgs/CameraInfo` (`K` and the distortion coefficients). Unsupported encodings, sizes
//! that do not match their buffers, or colour and depth of different sizes are errors that say
//! what is allowed.

use crate::error::{RealError, Result};
use crate::geometry::Intrinsics;
use crate::msgs::{CameraInfo, Image};
use crate::perception::Frame;

fn bad(what: String) -> RealError {
    RealError::Perception(what)
}

fn check_size(img: &Image, bytes_per_pixel: usize) -> Result<()> {
    let (w, h) = (img.width as usize, img.height as usize);
    if (img.step as usize) < w * bytes_per_pixel || img.data.len() < img.step as usize * h {
        return Err(bad(format!(
            "{} image {w}×{h}: step {} and {} data bytes do not hold {bytes_per_pixel} bytes per pixel",
            img.encoding,
            img.step,
            img.data.len()
        )));
    }
    Ok(())
}

/// The colour image as `rgb8` bytes, row-major without padding.
pub fn color_bytes(img: &Image) -> Result<Vec<u8>> {
    let swap = match img.encoding.as_str() {
        "rgb8" => false,
        "bgr8" => true,
        other => {
            return Err(bad(format!(
                "colour encoding '{other}' is not supported; publish rgb8 or bgr8"
            )));
        }
    };
    check_size(img, 3)?;
    let (w, h, step) = (img.width as usize, img.height as usize, img.step as usize);
    let mut out = Vec::with_capacity(w * h * 3);
    for r in 0..h {
        for px in img.data[r * step..r * step + 3 * w].chunks_exact(3) {
            if swap {
                out.extend([px[2], px[1], px[0]]);
            } else {
                out.extend_from_slice(px);
            }
        }
    }
    Ok(out)
}

/// The depth image in metres (`16UC1` values times `depth_scale`, `32FC1` as is); 0 where the
/// sensor has no reading.
pub fn depth_metres(img: &Image, depth_scale: f64) -> Result<Vec<f32>> {
    let (w, h, step) = (img.width as usize, img.height as usize, img.step as usize);
    let big = img.is_bigendian != 0;
    match img.encoding.as_str() {
        "16UC1" | "mono16" => {
            check_size(img, 2)?;
            let mut out = Vec::with_capacity(w * h);
            for r in 0..h {
                for b in img.data[r * step..r * step + 2 * w].chunks_exact(2) {
                    let v = if big {
                        u16::from_be_bytes([b[0], b[1]])
                    } else {
                        u16::from_le_bytes([b[0], b[1]])
                    };
                    out.push((f64::from(v) * depth_scale) as f32);
                }
            }
            Ok(out)
        }
        "32FC1" => {
            check_size(img, 4)?;
            let mut out = Vec::with_capacity(w * h);
            for r in 0..h {
                for b in img.data[r * step..r * step + 4 * w].chunks_exact(4) {
                    let a = [b[0], b[1], b[2], b[3]];
                    let v = if big {
                        f32::from_be_bytes(a)
                    } else {
                        f32::from_le_bytes(a)
                    };
                    out.push(if v.is_finite() { v } else { 0.0 });
                }
            }
            Ok(out)
        }
        other => Err(bad(format!(
            "depth encoding '{other}' is not supported; publish 16UC1 (with depth_scale) or 32FC1 metres"
        ))),
    }
}

/// A perception frame from a colour image and the depth image registered to it.
pub fn frame(color: &Image, depth: &Image, depth_scale: f64) -> Result<Frame> {
    if (color.width, color.height) != (depth.width, depth.height) {
        return Err(bad(format!(
            "colour is {}×{} but depth is {}×{}; publish depth registered (aligned) to the colour image",
            color.width, color.height, depth.width, depth.height
        )));
    }
    Ok(Frame {
        width: color.width as usize,
        height: color.height as usize,
        rgb: color_bytes(color)?,
        depth: depth_metres(depth, depth_scale)?,
    })
}

/// Intrinsics and distortion coefficients from a `CameraInfo`.
pub fn intrinsics(info: &CameraInfo) -> Result<(Intrinsics, Vec<f64>)> {
    let k = info.k;
    if !(k[0] > 0.0 && k[4] > 0.0) || info.width == 0 || info.height == 0 {
        return Err(bad(format!(
            "camera_info has no calibration (K = {k:?}, {}×{}); calibrate the camera or give camera.intrinsics inline",
            info.width, info.height
        )));
    }
    match info.distortion_model.as_str() {
        "plumb_bob" | "rational_polynomial" | "" => {}
        other => {
            return Err(bad(format!(
                "distortion model '{other}' is not supported; use plumb_bob or rational_polynomial"
            )));
        }
    }
    Ok((
        Intrinsics {
            fx: k[0],
            fy: k[4],
            cx: k[2],
            cy: k[5],
            width: info.width,
            height: info.height,
        },
        info.d.clone(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(encoding: &str, w: u32, h: u32, bpp: u32, data: Vec<u8>) -> Image {
        Image {
            encoding: encoding.into(),
            width: w,
            height: h,
            step: w * bpp,
            data,
            ..Image::default()
        }
    }

    #[test]
    fn encodings_decode() {
        let bgr = img("bgr8", 2, 1, 3, vec![1, 2, 3, 4, 5, 6]);
        assert_eq!(color_bytes(&bgr).unwrap(), vec![3, 2, 1, 6, 5, 4]);
        let d16 = img(
            "16UC1",
            2,
            1,
            2,
            [700u16, 0].iter().flat_map(|v| v.to_le_bytes()).collect(),
        );
        assert_eq!(depth_metres(&d16, 0.001).unwrap(), vec![0.7, 0.0]);
        let d32 = img(
            "32FC1",
            2,
            1,
            4,
            [0.5f32, f32::NAN]
                .iter()
                .flat_map(|v| v.to_le_bytes())
                .collect(),
        );
        assert_eq!(depth_metres(&d32, 1.0).unwrap(), vec![0.5, 0.0]);
        // padded rows are read without the padding
        let mut padded = img("rgb8", 1, 2, 3, vec![9, 8, 7, 0, 6, 5, 4, 0]);
        padded.step = 4;
        assert_eq!(color_bytes(&padded).unwrap(), vec![9, 8, 7, 6, 5, 4]);
    }

    #[test]
    fn bad_messages_say_what_is_allowed() {
        let e = color_bytes(&img("yuv422", 1, 1, 2, vec![0, 0]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("rgb8 or bgr8"), "{e}");
        let e = depth_metres(&img("8UC1", 1, 1, 1, vec![0]), 0.001)
            .unwrap_err()
            .to_string();
        assert!(e.contains("16UC1") && e.contains("32FC1"), "{e}");
        let e = color_bytes(&img("rgb8", 4, 4, 3, vec![0; 10]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("do not hold"), "{e}");
        let e = frame(
            &img("rgb8", 2, 1, 3, vec![0; 6]),
            &img("32FC1", 1, 1, 4, vec![0; 4]),
            1.0,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("registered"), "{e}");
        let e = intrinsics(&CameraInfo::default()).unwrap_err().to_string();
        assert!(e.contains("no calibration"), "{e}");
    }
}
