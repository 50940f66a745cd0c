//! A simulated robot cell behind the real robot's ROS 2 topic contract (see
//! `docs/sim2real.md`): a drape rope or cloth scene in MuJoCo, seen by a native-resolution
//! RGB-D camera ([`sim_camera`](crate::sim_camera)) with an AprilTag on the table, driven by the
//! `PoseStamped` target stream and gripper commands that [`RealEnv`](crate::real_env::RealEnv)
//! sends to a real arm.
//!
//! Execution: the gripper point follows the received targets (robot base frame, mapped to the
//! scene through the task frame of [`actions`](crate::actions)). With `arm = "franka-panda"`
//! in the configuration, a Franka Panda stands at the base frame's origin: its joints follow
//! each target by differential inverse kinematics within their speed and position limits
//! ([`panda`](crate::panda)), the grasp happens at its fingertips, and the camera sees it
//! (white capsule links, a grey hand and fingers), occluding the object while it moves over
//! it. A close command grasps the cloth or rope vertex nearest the gripper if it lies within
//! the scene's grasp radius; an open command releases and lets the scene settle by the
//! simulator's rule. (Targets while nothing is held move the gripper without stepping the
//! physics, as the simulator's own pick-and-pull does.)
//!
//! Timing: the cell gathers a motion's targets, gripper commands and end mark, and plays the
//! motion once all have arrived (or 2 s after its end mark, with what came) on its own
//! simulated clock ([`play`]): each target runs from the physics step nearest its due stamp,
//! each gripper command after the targets its end mark names. The outcome is therefore a
//! function of the start and the commands alone, bit for bit, whatever the messages' arrival
//! times or the machine's load; [`SimRobot::play`] plays a trajectory the same way without ROS.
//! After the motion, a frame is published and then a done status stamped like it.
//! The camera streams a frame and the camera info every [`SimRobotOptions::frame_period`],
//! during motions too; whenever it has nothing to execute the node also publishes its status
//! (`done` is false while a motion's messages are still arriving). A `SceneReset` request on
//! `topics.scene_reset` lays out the start of its seed, drops any motion under way, and is
//! answered by a frame, a done status and a `SceneReset` on `topics.scene_ready` (the request's
//! seed), all with one stamp after the request.
//!
//! Everything is bounded: [`SimRobot::serve`] returns after [`SimRobotOptions::run_for`] or when
//! its stop flag is set.

pub mod play;
mod serve;

use std::time::Duration;

use drape_envs::physics::Physics;
use drape_envs::render::{Geometry, Renderer, Shape, object_shapes, table_shape};
use drape_envs::scenes::TABLE_HALF;
use drape_envs::{
    Camera, Env, EnvConfig, EnvState, Observation, SimEnv, StatefulEnv, make, primitive,
};

use crate::actions::base_t_task;
use crate::config::{ArmModel, RealConfig};
use crate::error::{RealError, Result};
use crate::geometry::{Pose, Vec3};
use crate::motion::Trajectory;
use crate::msgs::{GripperCommand, Header, Point, RobotStatus, Time};
use crate::panda::{Panda, Q_READY};
use crate::ros::{Endpoint, LinkOptions};
use crate::sim_camera::{native_camera, tag_shapes};

pub use play::{CellMotion, Played};

/// How the simulated cell runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SimRobotOptions {
    /// The drape environment whose scene and start state are simulated
    /// (`drape/SmoothCloth-v0`, `drape/FlattenRope-v0`, ...).
    pub env_id: String,
    /// Seed of the start state (as `Env::reset(Some(seed))` draws it).
    pub seed: u64,
    /// Randomise the domain (colours, lighting, physics) as the simulator does.
    pub domain_randomization: bool,
    /// Native image width (pixels).
    pub width: u32,
    /// Native image height (pixels).
    pub height: u32,
    /// How often an idle robot publishes a frame and its status.
    pub frame_period: Duration,
    /// Stop serving after this long.
    pub run_for: Duration,
    /// The ROS 2 link.
    pub link: LinkOptions,
}

/// What a [`SimRobot::serve`] run did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ServeReport {
    /// Motions finished.
    pub motions: u32,
    /// Targets executed.
    pub targets: u64,
    /// Grasps that took hold of the object.
    pub grasps: u32,
    /// Frames published.
    pub frames: u64,
    /// Scene resets done on request (`topics.scene_reset`).
    pub resets: u32,
    /// The publishers and subscriptions the cell served (the contract test checks them).
    pub endpoints: Vec<Endpoint>,
}

/// The simulated cell.
pub struct SimRobot {
    config: RealConfig,
    options: SimRobotOptions,
    env: SimEnv,
    physics: Physics,
    state: EnvState,
    camera: Camera,
    renderer: Renderer,
    tag: Vec<Shape>,
    world_t_base: Pose,
    gripper: Vec3,
    held: Option<(usize, Vec3)>,
    arm: Option<Panda>,
}

/// Radius of the arm's links as drawn (m): the Panda's links are about 12 cm thick.
const LINK_RADIUS: f64 = 0.06;

/// The Franka Panda's white.
const ARM_COLOR: [f32; 3] = [0.92, 0.92, 0.9];

/// The hand's and fingers' grey.
const HAND_COLOR: [f32; 3] = [0.35, 0.35, 0.37];

/// Parts of the arm nearer the camera than this (m, along the vertical) are not drawn: the
/// rasteriser needs geometry in front of its image plane.
const CAMERA_CLEARANCE: f64 = 0.1;

impl std::fmt::Debug for SimRobot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimRobot")
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

impl SimRobot {
    /// Builds the cell: the scene of `options.env_id` reset with `options.seed`, the native
    /// camera of `config`'s crop, the tag at `config.base_t_tag`.
    pub fn new(config: &RealConfig, options: SimRobotOptions) -> Result<Self> {
        let env_err = |e: drape_envs::EnvError| RealError::Config(format!("simulated scene: {e}"));
        let env_config = EnvConfig {
            domain_randomization: options.domain_randomization,
            image_size: config.image_size as usize,
            max_episode_steps: None,
        };
        let mut env = make(&options.env_id, &env_config).map_err(env_err)?;
        env.reset(Some(options.seed)).map_err(env_err)?;
        let state = env.get_state().map_err(env_err)?;
        let scene = env
            .spec()
            .ok_or_else(|| RealError::Config(format!("{} has no scene", options.env_id)))?
            .task
            .scene_spec();
        let scene_camera = scene.camera(config.image_size as usize);
        let mut physics = Physics::new(scene).map_err(env_err)?;
        physics.set_state(&state.physics).map_err(env_err)?;
        let camera = native_camera(config, &scene_camera, options.width, options.height)?;
        if let crate::config::CameraInfoSource::Inline { intrinsics } = &config.camera {
            let k = crate::geometry::Intrinsics::of_camera(&camera);
            let off = (intrinsics.fx - k.fx)
                .abs()
                .max((intrinsics.cx - k.cx).abs())
                .max((intrinsics.cy - k.cy).abs());
            if off > 0.5 || (intrinsics.width, intrinsics.height) != (k.width, k.height) {
                return Err(RealError::Config(format!(
                    "camera.intrinsics {intrinsics:?} differ from the simulated camera's {k:?}; set camera.source = \"topic\" (the simulated robot publishes its CameraInfo) or give those intrinsics"
                )));
            }
        }
        let base_t_world = base_t_task(&config.workspace);
        let world_t_base = base_t_world.inverse();
        let world_t_tag = world_t_base.compose(&config.base_t_tag.pose()?);
        let tag = tag_shapes(&config.tag, &world_t_tag, 0.0)?;
        let mut robot = Self {
            config: config.clone(),
            options,
            env,
            physics,
            state,
            camera,
            renderer: Renderer::new(),
            tag,
            world_t_base,
            gripper: [0.0; 3],
            held: None,
            arm: None,
        };
        robot.arm_home()?;
        Ok(robot)
    }

    /// Lays out the start the simulator's `reset(Some(seed))` draws (a `SceneReset` request):
    /// the gripper lets go and returns home, the scene and its colours are the new episode's.
    pub fn reset_scene(&mut self, seed: u64) -> Result<()> {
        let env_err = |e: drape_envs::EnvError| RealError::Config(format!("simulated scene: {e}"));
        self.env.reset(Some(seed)).map_err(env_err)?;
        self.state = self.env.get_state().map_err(env_err)?;
        if self.held.take().is_some() {
            self.physics.release();
        }
        self.physics
            .set_state(&self.state.physics)
            .map_err(env_err)?;
        self.arm_home()
    }

    /// Puts the gripper (and the arm, if the cell has one) at the home position.
    fn arm_home(&mut self) -> Result<()> {
        let home = self.home();
        if self.config.arm == Some(ArmModel::FrankaPanda) {
            let q = Panda::solve(home, &Q_READY).ok_or_else(|| {
                RealError::Config(format!(
                    "the simulated Franka Panda cannot reach its home {home:?} above the workspace centre; move the workspace box nearer the base"
                ))
            })?;
            self.arm = Some(Panda { q });
        }
        self.gripper = self.world_t_base.apply(home);
        Ok(())
    }

    /// The arm as drawn (world frame): capsules through the joints, the hand and two fingers,
    /// cut below the camera.
    fn arm_shapes(&self) -> Vec<Shape> {
        let Some(arm) = &self.arm else {
            return Vec::new();
        };
        let f = arm.frames();
        let world = |p: Vec3| self.world_t_base.apply(p);
        let ceiling = self.camera.position[2] - CAMERA_CLEARANCE;
        let mut links = vec![world([0.0; 3])];
        links.extend(
            [0, 2, 3, 4, 6]
                .iter()
                .map(|&i| world(f.joints[i].translation)),
        );
        links.push(world(f.flange.translation));
        let along = |pose: &Pose, x: f64, y: f64, z: f64| world(pose.apply([x, y, z]));
        // the hand: a block below the flange; the fingers: from its bottom to the fingertips
        let hand = vec![
            along(&f.tcp, 0.0, 0.0, -0.1034),
            along(&f.tcp, 0.0, 0.0, -0.045),
        ];
        let width = 0.02;
        let fingers = [-1.0, 1.0].map(|side| {
            vec![
                along(&f.tcp, 0.0, side * width, -0.045),
                along(&f.tcp, 0.0, side * width, 0.0),
            ]
        });
        let tube = |points: Vec<Vec3>, radius: f64, color: [f32; 3]| {
            clip_below(&points, ceiling)
                .into_iter()
                .map(move |points| Shape {
                    geometry: Geometry::Tube { points, radius },
                    color,
                    object: 0,
                })
        };
        let mut shapes: Vec<Shape> = tube(links, LINK_RADIUS, ARM_COLOR).collect();
        shapes.extend(tube(hand, 0.04, HAND_COLOR));
        for finger in fingers {
            shapes.extend(tube(finger, 0.009, HAND_COLOR));
        }
        shapes
    }

    /// Plays a trajectory without ROS, as the cell plays it streamed
    /// ([`play_motion`](Self::play_motion) of [`CellMotion::of_trajectory`]); every `every`-th
    /// sample the native frame is rendered twice, with the arm and without it (the same object
    /// state), and after the last sample. For measuring perception's robot removal on real
    /// occlusions, and as the reference the streamed cell must match bit for bit.
    pub fn play(&mut self, traj: &Trajectory, every: usize) -> Vec<(Observation, Observation)> {
        let mut pairs = Vec::new();
        let last = traj.samples.len().saturating_sub(1);
        let motion = CellMotion::of_trajectory(traj);
        let played = self.play_motion(&motion, |robot, k| {
            if every > 0 && (k % every == 0 || k == last) {
                let with_arm = robot.frame();
                let without = robot.render(false);
                pairs.push((with_arm, without));
            }
            Ok::<(), std::convert::Infallible>(())
        });
        let Ok(_) = played;
        pairs
    }

    /// Where the gripper waits (base frame): the park position, if the cell has one, else
    /// above the workspace centre.
    fn home(&self) -> Vec3 {
        let w = &self.config.workspace;
        self.config.motion.park.unwrap_or([
            0.5 * (w.min[0] + w.max[0]),
            0.5 * (w.min[1] + w.max[1]),
            (w.table_z + 0.25).min(w.max[2] - 0.01),
        ])
    }

    /// The object's vertices now, in the robot base frame.
    pub fn vertices_in_base(&mut self) -> Vec<Vec3> {
        self.physics.sync();
        let base_t_world = self.world_t_base.inverse();
        self.physics
            .vertices()
            .iter()
            .map(|v| base_t_world.apply(*v))
            .collect()
    }

    /// The arm, if the cell has one.
    pub fn arm(&self) -> Option<&Panda> {
        self.arm.as_ref()
    }

    /// The gripper's (fingertips') position now, in the robot base frame.
    pub fn gripper_position(&self) -> Vec3 {
        let p = self.gripper_in_base();
        [p.x, p.y, p.z]
    }

    /// The native camera (simulator world frame, drape's pixel convention).
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The simulator state the cell started from (as the direct simulator's `get_state`).
    pub fn start_state(&self) -> &EnvState {
        &self.state
    }

    /// The scene now: cloth or rope, obstacle, table, tag and (`with_arm`) the arm; no walls.
    fn shapes(&self, with_arm: bool) -> Vec<Shape> {
        let spec = self.physics.spec();
        let d = &self.state.domain;
        let mut shapes = vec![table_shape(TABLE_HALF, d.table_color)];
        shapes.extend(self.tag.iter().cloned());
        shapes.extend(object_shapes(spec, self.physics.vertices(), d.object_color));
        if with_arm {
            shapes.extend(self.arm_shapes());
        }
        shapes
    }

    /// Renders the native frame of the scene now, the arm included (if the cell has one).
    pub fn frame(&mut self) -> Observation {
        self.render(true)
    }

    fn render(&mut self, with_arm: bool) -> Observation {
        self.physics.sync();
        let shapes = self.shapes(with_arm);
        self.renderer
            .render(&self.camera, &shapes, &self.state.domain.lighting)
    }

    /// The gripper position in the base frame.
    /// The robot's status message at `stamp` (base frame, the gripper's current position).
    fn status(
        &self,
        stamp: Time,
        motion: u32,
        targets: u32,
        done: bool,
        grasped: bool,
    ) -> RobotStatus {
        RobotStatus {
            header: Header {
                stamp,
                frame_id: "base".into(),
            },
            motion,
            targets,
            done,
            grasped,
            position: self.gripper_in_base(),
        }
    }

    fn gripper_in_base(&self) -> Point {
        let p = self.world_t_base.inverse().apply(self.gripper);
        Point {
            x: p[0],
            y: p[1],
            z: p[2],
        }
    }

    /// Moves the gripper to a target (base frame), stepping the physics `steps` times while it
    /// holds the object (a free gripper moves without stepping, as the simulator's pick-pull).
    fn execute_target(&mut self, target: Vec3, steps: usize) {
        let mut reached = target;
        if let Some(arm) = self.arm.as_mut() {
            // a joint velocity controller: the fingertips go where the joints' speed allows in
            // the simulated time the target covers (a target due with its predecessor gets one
            // period of the stream)
            let period = if steps > 0 {
                steps as f64 * self.physics.spec().timestep
            } else {
                1.0 / self.config.motion.rate_hz
            };
            arm.follow(reached, period);
            reached = arm.tcp();
        }
        self.gripper = self.world_t_base.apply(reached);
        if let Some((_, offset)) = self.held {
            let g = self.gripper;
            self.physics
                .set_gripper([g[0] + offset[0], g[1] + offset[1], g[2] + offset[2]]);
            self.physics.step(steps);
        }
    }

    /// Closes (grasps the nearest vertex within the grasp radius) or opens (releases and lets
    /// the scene settle). Returns whether a grasp took hold.
    fn execute_gripper(&mut self, command: &GripperCommand) -> bool {
        let closing = command.position < 0.5 * self.config.gripper.open_width;
        if closing && self.held.is_none() {
            self.physics.sync();
            let g = self.gripper;
            let radius = self.physics.spec().pull.grasp_radius;
            let nearest = self
                .physics
                .vertices()
                .iter()
                .enumerate()
                .map(|(i, q)| {
                    let d = ((q[0] - g[0]).powi(2) + (q[1] - g[1]).powi(2) + (q[2] - g[2]).powi(2))
                        .sqrt();
                    (i, d, *q)
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((i, _, q)) = nearest.filter(|n| n.1 <= radius) {
                self.physics.grasp(i);
                self.held = Some((i, [q[0] - g[0], q[1] - g[1], q[2] - g[2]]));
                return true;
            }
        } else if !closing && self.held.is_some() {
            self.physics.release();
            self.held = None;
            let pull = self.physics.spec().pull.clone();
            primitive::settle(&mut self.physics, &pull);
        }
        false
    }
}

/// The parts of a polyline at or below height `ceiling`, each a polyline of at least two
/// points (segments crossing the height are cut there).
fn clip_below(points: &[Vec3], ceiling: f64) -> Vec<Vec<Vec3>> {
    let mut parts: Vec<Vec<Vec3>> = Vec::new();
    let mut current: Vec<Vec3> = Vec::new();
    let cut = |a: Vec3, b: Vec3| {
        let s = (ceiling - a[2]) / (b[2] - a[2]);
        [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), ceiling]
    };
    for (k, &p) in points.iter().enumerate() {
        let below = p[2] <= ceiling;
        if k > 0 {
            let a = points[k - 1];
            let was_below = a[2] <= ceiling;
            if was_below && !below {
                current.push(cut(a, p));
                parts.push(std::mem::take(&mut current));
            } else if !was_below && below {
                current.push(cut(a, p));
            }
        }
        if below {
            current.push(p);
        }
    }
    parts.push(current);
    parts.retain(|p| p.len() >= 2);
    parts
}

#[cfg(test)]
mod tests {
    use super::clip_below;

    #[test]
    fn polylines_are_cut_at_the_ceiling() {
        let line = [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];
        let parts = clip_below(&line, 0.5);
        assert_eq!(
            parts,
            vec![
                vec![[0.0, 0.0, 0.0], [0.0, 0.0, 0.5]],
                vec![[0.5, 0.0, 0.5], [1.0, 0.0, 0.0]]
            ]
        );
        assert!(clip_below(&[[0.0, 0.0, 2.0], [1.0, 0.0, 3.0]], 0.5).is_empty());
    }
}
