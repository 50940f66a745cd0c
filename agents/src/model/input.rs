//! Observations → normalised network input: `[B, c, S, S]` in `[-1, 1]` (RGB as x/127.5 − 1,
//! depth mapped linearly from the model's depth range), and actions → `[B, 6]`.

use burn::tensor::{Device, Tensor, TensorData};

use super::config::{Channels, ModelConfig};

/// One observation as the network sees it: colour `S×S×3` (HWC) and depth `S×S` in metres.
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    /// Colour pixels, row-major, 3 bytes each.
    pub rgb: &'a [u8],
    /// Depth in metres, row-major.
    pub depth: &'a [f32],
}

/// Normalises frames into one `[B, c, S, S]` tensor.
pub fn frames_to_tensor(frames: &[Frame<'_>], config: &ModelConfig, device: &Device) -> Tensor<4> {
    let s = config.image_size;
    let n = s * s;
    let c = config.channels.count();
    let [lo, hi] = config.depth_range;
    let scale = 2.0 / (hi - lo);
    let mut out = Vec::with_capacity(frames.len() * c * n);
    for f in frames {
        // a dataset loaded without a plane the model reads hands out empty frames of it
        assert!(
            (config.channels == Channels::Depth || f.rgb.len() == 3 * n)
                && (config.channels == Channels::Rgb || f.depth.len() == n),
            "a frame lacks a plane the model's {:?} input reads ({} colour bytes, {} depths for {s}×{s}); load the dataset with the planes the model reads (planes_read_by)",
            config.channels,
            f.rgb.len(),
            f.depth.len()
        );
        if config.channels != Channels::Depth {
            for ch in 0..3 {
                out.extend((0..n).map(|p| f.rgb[p * 3 + ch] as f32 / 127.5 - 1.0));
            }
        }
        if config.channels != Channels::Rgb {
            out.extend(
                f.depth
                    .iter()
                    .map(|&d| ((d - lo) * scale - 1.0).clamp(-1.0, 1.0)),
            );
        }
    }
    Tensor::from_data(TensorData::new(out, [frames.len(), c, s, s]), device)
}

/// Stacks actions into a `[B, 6]` tensor.
pub fn actions_to_tensor(actions: &[&[f32]], device: &Device) -> Tensor<2> {
    let data: Vec<f32> = actions.iter().flat_map(|a| a.iter().copied()).collect();
    Tensor::from_data(TensorData::new(data, [actions.len(), 6]), device)
}
