//! Headless software renderer: RGB, depth and exact object masks, with no GPU, GL or display.
//!
//! Scenes describe themselves as [`Shape`]s; the renderer tessellates them into shaded triangles
//! and rasterises them ([`raster`]) from a [`Camera`]. The object mask comes from the id buffer,
//! so it is exact whatever the lighting or colours.

pub mod raster;
pub mod shapes;

pub use shapes::{Geometry, Lighting, Shape, object_shapes, table_shape};

use crate::camera::Camera;
use crate::obs::Observation;
use raster::{FrameBuffers, Triangle};

/// Object id of the deformable object in the id buffer.
pub const OBJECT_ID: u8 = 1;

/// Renders scenes into observations; keeps its triangle buffer between frames.
#[derive(Debug, Default, Clone)]
pub struct Renderer {
    triangles: Vec<Triangle>,
}

impl Renderer {
    /// A renderer with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Renders `shapes` as seen by `camera` (at the camera's resolution).
    pub fn render(&mut self, camera: &Camera, shapes: &[Shape], light: &Lighting) -> Observation {
        self.triangles.clear();
        for s in shapes {
            shapes::tessellate(s, light, &mut self.triangles);
        }
        let mut fb = FrameBuffers::new(camera.width, camera.height, [0.0; 3]);
        for t in &self.triangles {
            raster::draw(&mut fb, camera, t);
        }
        let mut obs = Observation::blank(camera.height, camera.width);
        for row in 0..camera.height {
            for col in 0..camera.width {
                let i = row * camera.width + col;
                for ch in 0..3 {
                    obs.rgb[[row, col, ch]] = (fb.color[i][ch] * 255.0).round() as u8;
                }
                obs.depth[[row, col]] = if fb.depth[i].is_finite() {
                    fb.depth[i]
                } else {
                    0.0
                };
                obs.mask[[row, col]] = u8::from(fb.object[i] == OBJECT_ID);
            }
        }
        obs
    }
}
