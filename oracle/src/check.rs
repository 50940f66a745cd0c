//! Whether a demonstration reached the configuration its task intends. These checks use the
//! simulator's ground truth (vertex positions) as well as the images: they judge the oracle,
//! they are not part of it.

use drape_envs::Observation;
use drape_envs::camera::Vec3;
use drape_envs::metrics::{iou, upper_layer_share};
use drape_envs::scenes::cloth::{GRID, vertex};
use drape_envs::tasks::TrackingTask;
use serde::{Deserialize, Serialize};

use crate::demo::Demonstration;
use crate::view::View;

/// The verdict on one demonstration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    /// Whether the intended configuration was reached.
    pub reached: bool,
    /// What was measured, in words.
    pub detail: String,
    /// Mask area of the configuration the oracle made, relative to the flat object.
    pub area_ratio: f64,
    /// Largest mask IoU between consecutive sub-goals (the start counted as the first):
    /// below [`DISTINCT_IOU`] they all differ.
    pub max_consecutive_iou: f64,
}

/// Most IoU two consecutive sub-goals may have to count as different.
pub const DISTINCT_IOU: f64 = 0.95;

/// Judges `demo`.
pub fn judge(demo: &Demonstration) -> Verdict {
    let task = demo.meta.task;
    // the configuration the oracle made: the start of a reverse task, the goal of a forward one
    let made = demo.recorded.len() - 1;
    let flat = &demo.recorded[0];
    let obs = &demo.recorded[made];
    let vertices = &demo.recorded_vertices[made];
    let area_ratio = obs.mask_area() as f64 / flat.mask_area().max(1) as f64;
    let subgoals = demo.subgoals();
    let max_consecutive_iou = subgoals
        .windows(2)
        .map(|w| iou(&w[0].mask, &w[1].mask))
        .chain(std::iter::once(iou(
            &demo.start_obs.mask,
            &subgoals[0].mask,
        )))
        .fold(0.0, f64::max);
    let (reached, detail) = match task {
        TrackingTask::RopeUnloop => {
            let c = crossings(vertices);
            (c >= 1, format!("{c} self-crossing(s)"))
        }
        TrackingTask::ClothUnfoldI => {
            let layers = depth_layers(obs, 0.006);
            (
                (0.08..=0.2).contains(&area_ratio) && layers >= 3,
                format!("area {area_ratio:.3} of flat (three folds: 1/8), {layers} depth layers"),
            )
        }
        TrackingTask::ClothUnfoldII => {
            let centre = mean(vertices);
            let far = [
                vertex(0, 0),
                vertex(0, GRID - 1),
                vertex(GRID - 1, 0),
                vertex(GRID - 1, GRID - 1),
            ]
            .iter()
            .map(|&i| dist2(vertices[i], centre))
            .fold(0.0, f64::max);
            (
                (0.4..=0.62).contains(&area_ratio) && far <= 0.05,
                format!(
                    "area {area_ratio:.3} of flat (1/2), corners within {:.1} cm of the centre",
                    far * 100.0
                ),
            )
        }
        TrackingTask::ClothFold => {
            let layers = upper_layer_share(flat, obs, 0.004);
            (
                (0.4..=0.62).contains(&area_ratio) && layers >= 0.6,
                format!(
                    "area {area_ratio:.3} of flat (1/2), {:.0} % shows two layers",
                    layers * 100.0
                ),
            )
        }
        TrackingTask::ClothCover => {
            let view = View::new(&demo_scene(task), flat.width());
            let hidden_at_target = box_hidden(&view, task, &demo.recorded[0]);
            let hidden_at_start = box_hidden(&view, task, obs);
            (
                hidden_at_target >= 0.9 && hidden_at_start <= 0.5,
                format!(
                    "box hidden {:.0} % under the target, {:.0} % at the start",
                    hidden_at_target * 100.0,
                    hidden_at_start * 100.0
                ),
            )
        }
    };
    Verdict {
        reached,
        detail,
        area_ratio,
        max_consecutive_iou,
    }
}

fn demo_scene(task: TrackingTask) -> drape_envs::scenes::SceneSpec {
    drape_envs::tasks::TaskSpec::tracking(task).scene_spec()
}

/// Share of the box's footprint pixels covered by the object's mask.
fn box_hidden(view: &View, task: TrackingTask, obs: &Observation) -> f64 {
    let o = task.obstacle().expect("the cover task has a box");
    let (mut inside, mut covered) = (0usize, 0usize);
    for ((r, c), m) in obs.mask.indexed_iter() {
        let [x, y] = view.table_xy(c as f64 + 0.5, r as f64 + 0.5);
        if o.covers(x, y) {
            inside += 1;
            covered += usize::from(*m != 0);
        }
    }
    covered as f64 / inside.max(1) as f64
}

/// Number of distinct depth levels (clusters `gap` apart) over the mask.
fn depth_layers(obs: &Observation, gap: f32) -> usize {
    let mut d: Vec<f32> = obs
        .depth
        .iter()
        .zip(&obs.mask)
        .filter(|(_, m)| **m != 0)
        .map(|(d, _)| *d)
        .collect();
    d.sort_by(f32::total_cmp);
    // a level needs at least 3 % of the pixels
    let min = (d.len() / 33).max(1);
    let (mut levels, mut run, mut last) = (0, 0, f32::NEG_INFINITY);
    for x in d {
        if x - last > gap {
            if run >= min {
                levels += 1;
            }
            run = 0;
        }
        run += 1;
        last = x;
    }
    levels + usize::from(run >= min)
}

/// Pairs of non-neighbouring rope segments that cross in the top view.
pub fn crossings(v: &[Vec3]) -> usize {
    let seg = |i: usize| (v[i], v[i + 1]);
    let mut n = 0;
    for i in 0..v.len() - 1 {
        for j in i + 2..v.len() - 1 {
            let (a, b) = seg(i);
            let (c, d) = seg(j);
            if segments_cross(a, b, c, d) {
                n += 1;
            }
        }
    }
    n
}

fn segments_cross(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> bool {
    let orient =
        |p: Vec3, q: Vec3, r: Vec3| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

fn mean(v: &[Vec3]) -> Vec3 {
    let n = v.len() as f64;
    let s = v
        .iter()
        .fold([0.0; 3], |s, p| [s[0] + p[0], s[1] + p[1], s[2] + p[2]]);
    [s[0] / n, s[1] / n, s[2] / n]
}

fn dist2(a: Vec3, b: Vec3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}
