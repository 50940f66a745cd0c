//! Writing observations as pictures: PNG frames, PNG strips and animated GIFs.

use std::fs::File;
use std::path::Path;

use anyhow::{Context, Result};
use drape_envs::Observation;
use image::{Rgb, RgbImage};

/// The RGB image of an observation.
pub fn rgb_image(obs: &Observation) -> RgbImage {
    RgbImage::from_fn(obs.width() as u32, obs.height() as u32, |x, y| {
        let (r, c) = (y as usize, x as usize);
        Rgb([obs.rgb[[r, c, 0]], obs.rgb[[r, c, 1]], obs.rgb[[r, c, 2]]])
    })
}

/// Frames side by side, separated by a 2-pixel white gap, wrapped after `per_row` frames.
pub fn strip(frames: &[RgbImage], per_row: usize) -> RgbImage {
    let (w, h) = frames.first().map(|f| f.dimensions()).unwrap_or((1, 1));
    let gap = 2;
    let cols = frames.len().clamp(1, per_row) as u32;
    let rows = frames.len().div_ceil(per_row).max(1) as u32;
    let mut out = RgbImage::from_pixel(
        cols * (w + gap) - gap,
        rows * (h + gap) - gap,
        Rgb([255, 255, 255]),
    );
    for (k, f) in frames.iter().enumerate() {
        let (c, r) = ((k % per_row) as u32, (k / per_row) as u32);
        image::imageops::replace(
            &mut out,
            f,
            i64::from(c * (w + gap)),
            i64::from(r * (h + gap)),
        );
    }
    out
}

/// Saves a PNG.
pub fn save_png(img: &RgbImage, path: &Path) -> Result<()> {
    img.save(path)
        .with_context(|| format!("writing {}", path.display()))
}

/// Saves frames as a looping animated GIF, `delay_cs` hundredths of a second per frame.
pub fn save_gif(frames: &[RgbImage], delay_cs: u16, path: &Path) -> Result<()> {
    let first = frames.first().context("no frames to write")?;
    let (w, h) = first.dimensions();
    let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut enc = gif::Encoder::new(file, w as u16, h as u16, &[]).context("starting the GIF")?;
    enc.set_repeat(gif::Repeat::Infinite)?;
    for f in frames {
        let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, f.as_raw(), 10);
        frame.delay = delay_cs;
        enc.write_frame(&frame).context("writing a GIF frame")?;
    }
    Ok(())
}

/// The RGB image of an observation, `scale` times larger (nearest neighbour).
pub fn scaled_rgb(obs: &Observation, scale: u32) -> RgbImage {
    let img = rgb_image(obs);
    image::imageops::resize(
        &img,
        img.width() * scale,
        img.height() * scale,
        image::imageops::FilterType::Nearest,
    )
}

/// Sets the pixel at `(x, y)` if it is inside the image.
fn put(img: &mut RgbImage, x: i64, y: i64, color: Rgb<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, color);
    }
}

/// A filled square of side `2·r + 1` centred on `(x, y)`, with a 1-pixel black outline.
pub fn draw_dot(img: &mut RgbImage, (x, y): (f64, f64), r: i64, color: Rgb<u8>) {
    let (cx, cy) = (x.round() as i64, y.round() as i64);
    for dy in -r - 1..=r + 1 {
        for dx in -r - 1..=r + 1 {
            let edge = dx.abs() > r || dy.abs() > r;
            put(
                img,
                cx + dx,
                cy + dy,
                if edge { Rgb([0, 0, 0]) } else { color },
            );
        }
    }
}

/// A line from `a` to `b`, `width` pixels wide.
pub fn draw_line(img: &mut RgbImage, a: (f64, f64), b: (f64, f64), width: i64, color: Rgb<u8>) {
    let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).max(1);
    let half = width / 2;
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        for dy in -half..=half {
            for dx in -half..=half {
                put(img, x.round() as i64 + dx, y.round() as i64 + dy, color);
            }
        }
    }
}

/// An arrow from `a` to `b` with a head of `head` pixels.
pub fn draw_arrow(img: &mut RgbImage, a: (f64, f64), b: (f64, f64), head: f64, color: Rgb<u8>) {
    draw_line(img, a, b, 3, color);
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-9);
    let (ux, uy) = (dx / len, dy / len);
    for side in [-1.0, 1.0] {
        // the head's sides at ±30° from the shaft
        let (c, s) = (0.866, 0.5 * side);
        let (hx, hy) = (-(ux * c - uy * s), -(ux * s + uy * c));
        draw_line(img, b, (b.0 + head * hx, b.1 + head * hy), 3, color);
    }
}
