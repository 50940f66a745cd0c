//! The MuJoCo scenes: a deformable object (a 1-D or 2-D `flexcomp`) on a table with low walls,
//! watched by a top-down camera and handled by a massless gripper point.
//!
//! MuJoCo 3 no longer loads the MuJoCo 2 `rope`/`cloth` composites the original environments
//! used, so both objects are `flexcomp type="direct"` elements with inextensible edges
//! (`edge equality`) and self-collision. Every flex vertex is a body, so the gripper grasps a
//! vertex through a `connect` equality to a mocap body: one inactive constraint per vertex,
//! switched on at the pick and off at the release.
//!
//! Solver: conjugate gradient with at most 30 iterations. On a folded cloth it gives the same
//! fold (area and layer heights within 1 %) as the default Newton solver at 3× the speed
//! (measured 1,180 vs 370 physics steps/s during a corner-to-corner fold).

pub mod changes;
pub mod cloth;
mod dynamics;
mod obstacle;
pub mod rope;

pub use dynamics::{Dynamics, Standing};
pub use obstacle::{OBSTACLE_COLOR, Obstacle};

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::mujoco_line::MujocoLine;

/// Which deformable object a scene holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SceneKind {
    /// A 0.5 m rope of 25 segments.
    Rope,
    /// A 0.24 m square cloth on a 9×9 vertex grid.
    Cloth,
}

impl SceneKind {
    /// The scene's parameters.
    pub fn spec(self) -> SceneSpec {
        match self {
            SceneKind::Rope => rope::spec(),
            SceneKind::Cloth => cloth::spec(),
        }
    }

    /// Every scene.
    pub const ALL: [SceneKind; 2] = [SceneKind::Rope, SceneKind::Cloth];

    /// Lower-case name (`rope` or `cloth`).
    pub fn name(self) -> &'static str {
        match self {
            SceneKind::Rope => "rope",
            SceneKind::Cloth => "cloth",
        }
    }
}

impl std::str::FromStr for SceneKind {
    type Err = String;

    /// Parses a [`SceneKind::name`]; anything else is an error naming the scenes.
    fn from_str(s: &str) -> Result<Self, String> {
        SceneKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| format!("unknown scene '{s}'; use rope or cloth"))
    }
}

/// How a pick-and-pull action is carried out in a scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PullParams {
    /// γ: world displacement (metres) of a full-scale `Δu` or `Δv` of ±1.
    pub gamma: f64,
    /// Lift height above the pick point for `Δd = -1` (metres).
    pub lift_min: f64,
    /// Lift height above the pick point for `Δd = +1` (metres).
    pub lift_max: f64,
    /// How far below the visible surface the gripper reaches for `d = +1` (metres); `d = -1`
    /// grasps at the surface.
    pub reach: f64,
    /// Half side of the square that place points are clamped to (metres).
    pub workspace_half: f64,
    /// Largest distance from the pick point to the grasped vertex (metres).
    pub grasp_radius: f64,
    /// Gripper speed along the path (m/s).
    pub speed: f64,
    /// Settling: stop once every vertex is slower than this (m/s) ...
    pub settle_speed: f64,
    /// ... but run at least this many physics steps after the release ...
    pub settle_min_steps: usize,
    /// ... and at most this many.
    pub settle_max_steps: usize,
    /// How often (physics steps) the settle rule checks the speed.
    #[serde(default = "ten")]
    pub settle_check_every: usize,
    /// Which speed the settle rule compares with `settle_speed`.
    #[serde(default)]
    pub settle_measure: SettleMeasure,
    /// The path of the gripper from the grasp to above the midpoint of pick and place.
    #[serde(default)]
    pub path: PullPath,
    /// The timestep of the settle phase (s), when it differs from the scene's: nothing is
    /// grasped then, so only the edges' and contacts' time constants bound it. The settle
    /// rule keeps its durations in seconds.
    #[serde(default)]
    pub settle_timestep: Option<f64>,
    /// The time constant of the grasp's connect constraint (s; its `solref`): how stiffly the
    /// grasped vertex follows the gripper. MuJoCo's modelling guide keeps it at least twice the
    /// timestep, so it bounds the step of the moving phases.
    #[serde(default = "grasp_timeconst")]
    pub grasp_timeconst: f64,
}

/// The grasp's time constant of every scene before it was a parameter (s).
fn grasp_timeconst() -> f64 {
    0.01
}

/// How the gripper gets from the grasp to above the midpoint of pick and place (the descent to
/// the place point follows in both).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PullPath {
    /// Straight up by the lift height, then across at that height (the -v0 path).
    #[default]
    LiftThenCarry,
    /// One straight segment that rises while it carries: shorter, at the same speed.
    RiseWhileCarrying,
}

/// The speed the settle rule watches.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SettleMeasure {
    /// The fastest vertex (the -v0 rule): one vertex that slips keeps the cloth settling.
    #[default]
    FastestVertex,
    /// The mean speed of the vertices: settling ends when the cloth as a whole has stopped.
    MeanVertex,
    /// The `n`-th fastest vertex (`n` ≥ 1; 1 is [`SettleMeasure::FastestVertex`]): settling
    /// ends when fewer than `n` vertices still move faster than the threshold, so a vertex or
    /// two that slip do not keep it going, while a falling flap (many vertices) does.
    NthFastest(usize),
}

/// Which of the reset's crumpling pulls end with the settle rule (the cloth's random start is
/// made by grasp-pulls: [`crate::tasks::initial`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ResetSettle {
    /// Every pull settles before the next one is drawn (every released version).
    #[default]
    EveryPull,
    /// Only the last pull settles: the next pull grasps the cloth as the previous one released
    /// it, still moving. Fewer physics steps per reset; another start distribution.
    LastPull,
}

fn ten() -> usize {
    10
}

/// How many steps of `to_dt` last as long as `steps` steps of `from_dt` (rounded, at least
/// one): how the settle rule keeps its durations in seconds at another timestep.
pub fn steps_lasting(steps: usize, from_dt: f64, to_dt: f64) -> usize {
    ((steps as f64 * from_dt / to_dt).round() as usize).max(1)
}

/// MuJoCo's integrator (`<option integrator>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// `implicitfast`: implicit in the velocity-dependent forces (the edge damping).
    ImplicitFast,
    /// `Euler`: semi-implicit Euler; damping implicit only in the joints.
    Euler,
    /// `discrete` (MuJoCo 3.13+, experimental): steps in the metric M + hD + h²K, so a flex's
    /// elasticity is implicit; the only integrator that takes [`EdgeEquality::Membrane`] at
    /// these timesteps (and it refuses edge damping).
    Discrete,
}

/// MuJoCo's friction cone (`<option cone>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Cone {
    /// Pyramidal: 2 (condim − 1) rows per contact.
    Pyramidal,
    /// Elliptic: condim rows per contact.
    Elliptic,
}

/// How the flex keeps its edges at rest length: constraint rows of the solver
/// (`<edge equality>`), or a passive stretch force (`<elasticity elastic2d="stretch">`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum EdgeEquality {
    /// One equality row per edge (`equality="true"`).
    PerEdge,
    /// MuJoCo's vertex-based formulation (`equality="vert"`, fewer rows).
    Vert,
    /// No edge rows (`equality="false"`): each triangle resists stretch as a linear-elastic
    /// membrane (MuJoCo's `elastic2d="stretch"`, Poisson ratio 0.3, 1 mm thick) whose Young
    /// modulus times thickness is `stiffness` N/m. The force is passive, so the solver sees
    /// only the contacts; the cloth stretches under load by about the load per width over
    /// `stiffness`. MuJoCo 3.13+ takes it only with [`Integrator::Discrete`] (or explicitly,
    /// with Euler at a small timestep), and `discrete` refuses edge damping.
    Membrane {
        /// Young modulus × thickness (N/m).
        stiffness: u32,
    },
}

impl EdgeEquality {
    /// The `<edge equality>` value.
    fn mjcf_equality(self) -> &'static str {
        match self {
            EdgeEquality::PerEdge => "true",
            EdgeEquality::Vert => "vert",
            EdgeEquality::Membrane { .. } => "false",
        }
    }

    /// The `<elasticity>` element of the flex, empty without a membrane.
    fn mjcf_elasticity(self) -> String {
        match self {
            EdgeEquality::Membrane { stiffness } => format!(
                r#"
      <elasticity young="{young}" poisson="0.3" thickness="{MEMBRANE_THICKNESS}" damping="{MEMBRANE_DAMPING}" elastic2d="stretch"/>"#,
                young = f64::from(stiffness) / MEMBRANE_THICKNESS
            ),
            _ => String::new(),
        }
    }
}

/// How the flex finds the pairs of its own elements that may touch (`<contact selfcollide>`):
/// MuJoCo's midphase for one flex's self-collisions. Every mode finds the same contacts; they
/// differ in the cost of finding them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SelfCollision {
    /// `auto`: MuJoCo chooses between a bounding-volume hierarchy and sweep-and-prune.
    #[default]
    Auto,
    /// `bvh`: a bounding-volume hierarchy over the elements.
    Bvh,
    /// `sap`: sweep-and-prune along the axis of largest spread.
    Sap,
    /// `narrow`: no midphase; every pair of elements that share no vertex goes to the
    /// narrowphase.
    Narrow,
}

impl SelfCollision {
    /// The `<contact selfcollide>` value.
    fn mjcf(self) -> &'static str {
        match self {
            SelfCollision::Auto => "auto",
            SelfCollision::Bvh => "bvh",
            SelfCollision::Sap => "sap",
            SelfCollision::Narrow => "narrow",
        }
    }
}

/// The thickness of the membrane of [`EdgeEquality::Membrane`] (metres).
const MEMBRANE_THICKNESS: f64 = 0.001;
/// The membrane's stiffness-proportional (Rayleigh) damping (seconds), in place of the edge
/// damping that the `discrete` integrator refuses.
const MEMBRANE_DAMPING: f64 = 0.001;

/// How MuJoCo steps and solves a scene: the `<option>` element and the flex's contact and
/// edge settings. [`SolverOptions::default`] is what the -v0 scenes use.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverOptions {
    /// The integrator.
    pub integrator: Integrator,
    /// The friction cone.
    pub cone: Cone,
    /// CG's tolerance (MuJoCo's default 1e-8).
    pub tolerance: f64,
    /// CG's iteration cap.
    pub iterations: usize,
    /// The tolerance of the convex collision search (`<option ccd_tolerance>`, MuJoCo's
    /// default 1e-6) that finds the flex's element contacts.
    #[serde(default = "default_ccd_tolerance")]
    pub ccd_tolerance: f64,
    /// Contact dimensionality of the flex (3: sliding friction; 1: frictionless).
    pub contact_condim: u8,
    /// The edge constraint.
    pub edge_equality: EdgeEquality,
    /// The midphase of the flex's self-collisions.
    #[serde(default)]
    pub self_collision: SelfCollision,
}

/// MuJoCo's default `ccd_tolerance`.
fn default_ccd_tolerance() -> f64 {
    1e-6
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            integrator: Integrator::ImplicitFast,
            cone: Cone::Pyramidal,
            tolerance: 1e-8,
            iterations: 30,
            ccd_tolerance: default_ccd_tolerance(),
            contact_condim: 3,
            edge_equality: EdgeEquality::PerEdge,
            self_collision: SelfCollision::Auto,
        }
    }
}

/// Everything that defines a scene: geometry, physics and camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneSpec {
    /// Which object.
    pub kind: SceneKind,
    /// Flex dimension: 1 for the rope (edges), 2 for the cloth (triangles).
    pub dim: usize,
    /// Rest positions of the vertices (metres, on the table).
    pub points: Vec<[f64; 3]>,
    /// Vertex indices of each element (pairs for dim 1, triples for dim 2).
    pub elements: Vec<Vec<usize>>,
    /// Collision and rendering radius around the elements (metres).
    pub radius: f64,
    /// Total mass of the object (kg).
    pub mass: f64,
    /// Edge damping.
    pub edge_damping: f64,
    /// Sliding friction of the object.
    pub friction: f64,
    /// Physics timestep (s).
    pub timestep: f64,
    /// Half side of the square region enclosed by the walls (metres).
    pub wall_half: f64,
    /// Height of the walls (metres).
    pub wall_height: f64,
    /// Camera height above the table (metres).
    pub camera_height: f64,
    /// Camera vertical field of view (degrees).
    pub camera_fovy: f64,
    /// Base colour of the object (linear RGB).
    pub object_color: [f32; 3],
    /// How actions are executed.
    pub pull: PullParams,
    /// How MuJoCo steps and solves the scene.
    #[serde(default)]
    pub solver: SolverOptions,
    /// Damping of every vertex's motion (N·s/m, like air drag; 0 in the -v0 scenes), added
    /// to the domain randomisation's extra damping.
    #[serde(default)]
    pub vertex_damping: f64,
    /// A rigid box on the table, if the task has one.
    #[serde(default)]
    pub obstacle: Option<Obstacle>,
    /// Which of the random start's crumpling pulls settle (cloth only).
    #[serde(default)]
    pub reset_settle: ResetSettle,
    /// The MuJoCo line these dynamics are defined on (3.17 unless a version moves them; left
    /// out of the JSON then, so the specs of the 3.17 versions read and write as before).
    #[serde(default, skip_serializing_if = "MujocoLine::is_default")]
    pub mujoco: MujocoLine,
}

/// Half side of the square table plane (metres).
pub const TABLE_HALF: f64 = 0.6;
/// Thickness of the walls (metres).
pub const WALL_THICKNESS: f64 = 0.01;

/// One wall: a box given by its name, centre and half extents.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wall {
    /// Compass name (`east`, `west`, `north`, `south`).
    pub name: &'static str,
    /// Centre (metres).
    pub center: [f64; 3],
    /// Half extents (metres).
    pub half: [f64; 3],
}

/// Colour of the table.
pub const TABLE_COLOR: [f32; 3] = [0.18, 0.545, 0.341];
/// Colour of the walls.
pub const WALL_COLOR: [f32; 3] = [0.9, 0.9, 0.9];

impl SceneSpec {
    /// Number of vertices of the object.
    pub fn n_vertices(&self) -> usize {
        self.points.len()
    }

    /// The triangles of a 2-D object (the cloth); empty for the rope.
    pub fn triangles(&self) -> Vec<[usize; 3]> {
        if self.dim != 2 {
            return Vec::new();
        }
        self.elements.iter().map(|e| [e[0], e[1], e[2]]).collect()
    }

    /// The top-down camera of this scene at `size`×`size` pixels.
    pub fn camera(&self, size: usize) -> Camera {
        Camera::top_down(self.camera_height, self.camera_fovy, size, size)
    }

    /// The four walls around the workspace; both the physics and the renderer use them.
    pub fn walls(&self) -> [Wall; 4] {
        let (h, t, z) = (self.wall_half, WALL_THICKNESS, self.wall_height / 2.0);
        let wall = |name, x, y, sx, sy| Wall {
            name,
            center: [x, y, z],
            half: [sx, sy, z],
        };
        [
            wall("east", h + t, 0.0, t, h + 2.0 * t),
            wall("west", -h - t, 0.0, t, h + 2.0 * t),
            wall("north", 0.0, h + t, h, t),
            wall("south", 0.0, -h - t, h, t),
        ]
    }

    /// This scene with `obstacle` on the table; the object's rest configuration is raised above
    /// the box, so a flat reset drops it over the box.
    pub fn with_obstacle(mut self, obstacle: Obstacle) -> Self {
        let z = obstacle.top() + self.radius + 0.002;
        for p in &mut self.points {
            p[2] = z;
        }
        self.obstacle = Some(obstacle);
        self
    }

    /// The MJCF model of this scene.
    pub fn to_mjcf(&self) -> String {
        let name = self.kind.name();
        let mut points = String::new();
        for p in &self.points {
            let _ = write!(points, "{:.6} {:.6} {:.6} ", p[0], p[1], p[2]);
        }
        let elements: Vec<String> = self
            .elements
            .iter()
            .flatten()
            .map(|i| i.to_string())
            .collect();
        let mut walls = String::new();
        for Wall {
            name: n,
            center: c,
            half: h,
        } in self.walls()
        {
            let _ = writeln!(
                walls,
                r#"    <geom name="wall_{n}" type="box" pos="{} {} {}" size="{} {} {}" rgba=".9 .9 .9 1"/>"#,
                c[0], c[1], c[2], h[0], h[1], h[2]
            );
        }
        if let Some(o) = &self.obstacle {
            let _ = writeln!(
                walls,
                r#"    <geom name="obstacle" type="box" pos="{} {} {}" size="{} {} {}" rgba=".15 .25 .75 1" friction="1 0.005 0.001"/>"#,
                o.center[0], o.center[1], o.center[2], o.half[0], o.half[1], o.half[2]
            );
        }
        let mut grasps = String::new();
        for i in 0..self.n_vertices() {
            let _ = writeln!(
                grasps,
                r#"    <connect name="grasp_{i}" body1="{name}_{i}" body2="gripper" anchor="0 0 0" active="false" solref="{} 1"/>"#,
                self.pull.grasp_timeconst
            );
        }
        format!(
            r#"<mujoco model="drape_{name}">
  <option timestep="{ts}" integrator="{integrator}" cone="{cone}" solver="CG" iterations="{iterations}" tolerance="{tolerance:e}" ccd_tolerance="{ccd_tolerance:e}"/>
  <size memory="32M"/>
  <worldbody>
    <geom name="table" type="plane" size="{table} {table} 0.05" rgba=".18 .545 .341 1" friction="1 0.005 0.001"/>
{walls}    <body name="gripper" mocap="true" pos="0 0 0.4"/>
    <flexcomp name="{name}" type="direct" dim="{dim}" point="{points}" element="{elements}" radius="{r}" mass="{mass}">
      <edge equality="{edge}" damping="{damp}"/>{elasticity}
      <contact selfcollide="{selfcollide}" condim="{condim}" friction="{mu} 0.005 0.001"/>
    </flexcomp>
  </worldbody>
  <equality>
{grasps}  </equality>
</mujoco>
"#,
            ts = self.timestep,
            integrator = match self.solver.integrator {
                Integrator::ImplicitFast => "implicitfast",
                Integrator::Euler => "Euler",
                Integrator::Discrete => "discrete",
            },
            cone = match self.solver.cone {
                Cone::Pyramidal => "pyramidal",
                Cone::Elliptic => "elliptic",
            },
            iterations = self.solver.iterations,
            tolerance = self.solver.tolerance,
            ccd_tolerance = self.solver.ccd_tolerance,
            edge = self.solver.edge_equality.mjcf_equality(),
            elasticity = self.solver.edge_equality.mjcf_elasticity(),
            condim = self.solver.contact_condim,
            selfcollide = self.solver.self_collision.mjcf(),
            table = TABLE_HALF,
            dim = self.dim,
            elements = elements.join(" "),
            r = self.radius,
            mass = self.mass,
            damp = self.edge_damping,
            mu = self.friction,
        )
    }
}
