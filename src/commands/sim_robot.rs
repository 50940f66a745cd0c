//! `drape sim-robot`: a simulated robot cell on the real robot's ROS 2 topics (loopback only),
//! for running `RealEnv` and its tools without hardware.

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use drape_sim2real::config::RealConfig;
use drape_sim2real::ros::{LinkOptions, MAX_DOMAIN_ID};
use drape_sim2real::sim_robot::{SimRobot, SimRobotOptions};

/// The `--domain-id` parser of the robot commands: a ROS_DOMAIN_ID from 0 to
/// [`MAX_DOMAIN_ID`], so a domain DDS cannot map to ports is refused with the range.
pub(crate) fn domain_id() -> clap::builder::RangedI64ValueParser<u16> {
    clap::value_parser!(u16).range(0..=i64::from(MAX_DOMAIN_ID))
}

/// The simulated object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SimScene {
    /// A crumpled cloth (the start of drape/SmoothCloth-v0).
    Cloth,
    /// A bent rope (the start of drape/FlattenRope-v0).
    Rope,
}

/// Options of `drape sim-robot`.
#[derive(Debug, Args)]
pub struct SimRobotArgs {
    /// Which object lies on the simulated table.
    #[arg(long)]
    pub scene: SimScene,
    /// The cell's configuration (TOML, as sim2real/config/example.toml); its crop, image size,
    /// tag, workspace and topics define the simulated camera and robot.
    #[arg(long)]
    pub config: PathBuf,
    /// Serve for this many seconds, then stop.
    #[arg(long, default_value_t = 600.0)]
    pub seconds: f64,
    /// Seed of the start state (as the simulator's reset(seed)).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// ROS_DOMAIN_ID (the DDS traffic stays on 127.0.0.1).
    #[arg(long, default_value_t = 0, value_parser = domain_id())]
    pub domain_id: u16,
    /// Native image width (pixels).
    #[arg(long, default_value_t = 640)]
    pub width: u32,
    /// Native image height (pixels).
    #[arg(long, default_value_t = 480)]
    pub height: u32,
}

/// Serves until `--seconds` have passed and prints what the robot did.
pub fn run(args: &SimRobotArgs) -> Result<()> {
    if !(args.seconds > 0.0 && args.seconds.is_finite()) {
        anyhow::bail!(
            "--seconds {} is not allowed; give a positive number",
            args.seconds
        );
    }
    let text = std::fs::read_to_string(&args.config)
        .with_context(|| format!("reading {}", args.config.display()))?;
    let config = RealConfig::from_toml(&text)?;
    let env_id = match args.scene {
        SimScene::Cloth => "drape/SmoothCloth-v0",
        SimScene::Rope => "drape/FlattenRope-v0",
    };
    let robot = SimRobot::new(
        &config,
        SimRobotOptions {
            env_id: env_id.into(),
            seed: args.seed,
            domain_randomization: false,
            width: args.width,
            height: args.height,
            frame_period: Duration::from_millis(500),
            run_for: Duration::from_secs_f64(args.seconds),
            link: LinkOptions {
                domain_id: args.domain_id,
                loopback_only: true,
                node_name: "drape_sim_robot".into(),
            },
        },
    )?;
    eprintln!(
        "sim-robot: {env_id} seed {} on ROS domain {} (127.0.0.1) for {} s; camera {}x{}",
        args.seed, args.domain_id, args.seconds, args.width, args.height
    );
    let report = robot.serve(&AtomicBool::new(false))?;
    println!(
        "{{\"motions\": {}, \"targets\": {}, \"grasps\": {}, \"frames\": {}}}",
        report.motions, report.targets, report.grasps, report.frames
    );
    Ok(())
}
