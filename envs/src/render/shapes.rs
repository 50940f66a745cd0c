//! Scene primitives and their tessellation into shaded triangles.

use crate::camera::Vec3;
use crate::render::raster::Triangle;

/// A primitive the renderer knows how to draw.
#[derive(Debug, Clone)]
pub enum Geometry {
    /// A horizontal rectangle at height `z`, centred on the origin.
    Floor {
        /// Half extents along x and y.
        half: [f64; 2],
        /// Height of the surface.
        z: f64,
    },
    /// An axis-aligned box.
    Cuboid {
        /// Centre.
        center: Vec3,
        /// Half extents.
        half: Vec3,
    },
    /// A chain of capsules of one radius through consecutive points (a rope).
    Tube {
        /// Points along the centre line.
        points: Vec<Vec3>,
        /// Tube radius.
        radius: f64,
    },
    /// A triangle mesh (a cloth surface), drawn two-sided.
    Mesh {
        /// Vertex positions.
        vertices: Vec<Vec3>,
        /// Vertex index triples.
        triangles: Vec<[usize; 3]>,
    },
}

/// A primitive with its colour and object id.
#[derive(Debug, Clone)]
pub struct Shape {
    /// What to draw.
    pub geometry: Geometry,
    /// Base colour (linear RGB in `[0, 1]`).
    pub color: [f32; 3],
    /// Object id for the id buffer (1 = the deformable object).
    pub object: u8,
}

/// Directional light plus ambient term; randomised per episode by domain randomisation.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Lighting {
    /// Unit vector pointing from the scene towards the light.
    pub direction: Vec3,
    /// Ambient intensity.
    pub ambient: f32,
    /// Diffuse intensity.
    pub diffuse: f32,
}

impl Default for Lighting {
    fn default() -> Self {
        let d = [0.3f64, 0.4, 1.0];
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        Self {
            direction: [d[0] / n, d[1] / n, d[2] / n],
            ambient: 0.45,
            diffuse: 0.6,
        }
    }
}

/// Number of segments around a tube or sphere.
const SEGMENTS: usize = 8;

/// Appends the shaded triangles of `shape` to `out`.
pub fn tessellate(shape: &Shape, light: &Lighting, out: &mut Vec<Triangle>) {
    let mut push = |corners: [Vec3; 3]| {
        let n = normal(corners);
        let lambert = (dot(n, light.direction).abs()) as f32;
        let k = light.ambient + light.diffuse * lambert;
        let color = shape.color.map(|c| (c * k).clamp(0.0, 1.0));
        out.push(Triangle {
            corners,
            color,
            object: shape.object,
        });
    };
    match &shape.geometry {
        Geometry::Floor { half, z } => {
            let (a, b, c, d) = (
                [-half[0], -half[1], *z],
                [half[0], -half[1], *z],
                [half[0], half[1], *z],
                [-half[0], half[1], *z],
            );
            push([a, b, c]);
            push([a, c, d]);
        }
        Geometry::Cuboid { center, half } => {
            let corner = |sx: f64, sy: f64, sz: f64| {
                [
                    center[0] + sx * half[0],
                    center[1] + sy * half[1],
                    center[2] + sz * half[2],
                ]
            };
            for axis in 0..3 {
                for side in [-1.0, 1.0] {
                    let mut q = [[0.0; 3]; 4];
                    for (k, (s1, s2)) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                        .into_iter()
                        .enumerate()
                    {
                        let mut s = [0.0; 3];
                        s[axis] = side;
                        s[(axis + 1) % 3] = s1;
                        s[(axis + 2) % 3] = s2;
                        q[k] = corner(s[0], s[1], s[2]);
                    }
                    push([q[0], q[1], q[2]]);
                    push([q[0], q[2], q[3]]);
                }
            }
        }
        Geometry::Tube { points, radius } => {
            for p in points {
                sphere(*p, *radius, &mut push);
            }
            for w in points.windows(2) {
                cylinder(w[0], w[1], *radius, &mut push);
            }
        }
        Geometry::Mesh {
            vertices,
            triangles,
        } => {
            for t in triangles {
                push([vertices[t[0]], vertices[t[1]], vertices[t[2]]]);
            }
        }
    }
}

fn sphere(c: Vec3, r: f64, push: &mut impl FnMut([Vec3; 3])) {
    let rings = SEGMENTS / 2;
    let at = |i: usize, j: usize| {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        let phi = 2.0 * std::f64::consts::PI * j as f64 / SEGMENTS as f64;
        [
            c[0] + r * theta.sin() * phi.cos(),
            c[1] + r * theta.sin() * phi.sin(),
            c[2] + r * theta.cos(),
        ]
    };
    // only the upper hemisphere (plus the equator band) can be seen from above
    for i in 0..rings / 2 + 1 {
        for j in 0..SEGMENTS {
            let (a, b, cc, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if i > 0 {
                push([a, b, cc]);
            }
            push([a, cc, d]);
        }
    }
}

fn cylinder(a: Vec3, b: Vec3, r: f64, push: &mut impl FnMut([Vec3; 3])) {
    let axis = sub(b, a);
    let len = norm(axis);
    if len < 1e-9 {
        return;
    }
    let w = axis.map(|x| x / len);
    let helper = if w[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let u = unit(cross(w, helper));
    let v = cross(w, u);
    let ring = |p: Vec3, j: usize| {
        let phi = 2.0 * std::f64::consts::PI * j as f64 / SEGMENTS as f64;
        let (s, c) = phi.sin_cos();
        [
            p[0] + r * (c * u[0] + s * v[0]),
            p[1] + r * (c * u[1] + s * v[1]),
            p[2] + r * (c * u[2] + s * v[2]),
        ]
    };
    for j in 0..SEGMENTS {
        let (p0, p1, p2, p3) = (ring(a, j), ring(b, j), ring(b, j + 1), ring(a, j + 1));
        push([p0, p1, p2]);
        push([p0, p2, p3]);
    }
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: Vec3) -> Vec3 {
    let n = norm(a).max(1e-12);
    a.map(|x| x / n)
}
fn normal(t: [Vec3; 3]) -> Vec3 {
    unit(cross(sub(t[1], t[0]), sub(t[2], t[0])))
}

/// The table of a scene: a floor of half side `half` at height 0.
pub fn table_shape(half: f64, color: [f32; 3]) -> Shape {
    Shape {
        geometry: Geometry::Floor {
            half: [half, half],
            z: 0.0,
        },
        color,
        object: 0,
    }
}

/// The scene's obstacle (if any) and its object with its vertices at `vertices`: the rope as
/// a tube, the cloth as the top surface of its collision thickness. The object carries
/// [`OBJECT_ID`](super::OBJECT_ID), so it is what the mask shows.
pub fn object_shapes(
    spec: &crate::scenes::SceneSpec,
    vertices: Vec<crate::camera::Vec3>,
    color: [f32; 3],
) -> Vec<Shape> {
    let mut shapes = Vec::with_capacity(2);
    if let Some(o) = &spec.obstacle {
        shapes.push(Shape {
            geometry: Geometry::Cuboid {
                center: o.center,
                half: o.half,
            },
            color: crate::scenes::OBSTACLE_COLOR,
            object: 3,
        });
    }
    let geometry = if spec.dim == 1 {
        Geometry::Tube {
            points: vertices,
            radius: spec.radius,
        }
    } else {
        let lifted = vertices
            .iter()
            .map(|p| [p[0], p[1], p[2] + spec.radius])
            .collect();
        let triangles = spec.elements.iter().map(|e| [e[0], e[1], e[2]]).collect();
        Geometry::Mesh {
            vertices: lifted,
            triangles,
        }
    };
    shapes.push(Shape {
        geometry,
        color,
        object: super::OBJECT_ID,
    });
    shapes
}
