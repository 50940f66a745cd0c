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
