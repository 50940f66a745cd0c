//! `drape oracle generate` and `drape oracle show`: reference demonstrations of the tracking
//! tasks and pictures of them.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use drape_envs::EnvConfig;
use drape_envs::scenes::Dynamics;
use drape_envs::tasks::TrackingTask;
use drape_oracle::check::{DISTINCT_IOU, judge};
use drape_oracle::demo::{demo_env, generate_in};
use drape_oracle::store::{Manifest, ManifestEntry, demo_dir_name, load, save, save_manifest};
use drape_oracle::view::View;
use image::Rgb;

use crate::pictures;

/// The oracle's commands.
#[derive(Debug, Subcommand)]
pub enum OracleCommand {
    /// Make N demonstrations of a tracking task (seeds S, S+1, …) and write them, with a
    /// manifest.json, to DIR; prints whether each reached the task's intended configuration.
    ///
    /// Example: drape oracle generate --task ClothUnfoldII --n 20 --seed 0 --out out/demos
    #[command(verbatim_doc_comment)]
    Generate(GenerateArgs),
    /// Draw a demonstration: the oracle's run (detected keypoints, action arrows) and the
    /// sub-goal sequence an episode gets.
    ///
    /// Example: drape oracle show --demo out/demos/ClothUnfoldII-0000 --out unfold2.png
    #[command(verbatim_doc_comment)]
    Show(ShowArgs),
}

/// Options of `drape oracle generate`.
#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// Tracking task: RopeUnloop, ClothUnfoldI, ClothUnfoldII, ClothFold or ClothCover (on
    /// the v0 dynamics), or its env id, which also picks the dynamics: drape/ClothFold-v1 makes
    /// demonstrations on the faster v1 cloth.
    #[arg(long, value_parser = parse_task)]
    pub task: TaskAt,
    /// Number of demonstrations.
    #[arg(long, default_value_t = 1)]
    pub n: u64,
    /// Seed of the first demonstration; demonstration i uses seed + i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output folder (created if missing); demonstrations go to <out>/<Task>-<seed>/.
    #[arg(long)]
    pub out: PathBuf,
    /// Randomise lighting, colours, mass, friction and damping per demonstration.
    #[arg(long)]
    pub dr: bool,
}

/// Options of `drape oracle show`.
#[derive(Debug, Args)]
pub struct ShowArgs {
    /// A demonstration folder written by `drape oracle generate`.
    #[arg(long)]
    pub demo: PathBuf,
    /// The PNG to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Magnification of the 64×64 observations.
    #[arg(long, default_value_t = 4)]
    pub scale: u32,
}

/// Runs an oracle command.
pub fn run(cmd: &OracleCommand) -> Result<()> {
    match cmd {
        OracleCommand::Generate(a) => generate(a),
        OracleCommand::Show(a) => show(a),
    }
}

/// A tracking task on one version of its dynamics.
#[derive(Debug, Clone, Copy)]
pub struct TaskAt {
    /// The task.
    pub task: TrackingTask,
    /// The dynamics version.
    pub dynamics: Dynamics,
}

fn parse_task(text: &str) -> Result<TaskAt> {
    if text.starts_with("drape/") || text.contains("-v") {
        let id = format!("drape/{}", text.trim_start_matches("drape/"));
        let spec = drape_envs::registry::spec(&id)?;
        let task = spec
            .task
            .tracking
            .ok_or_else(|| drape_oracle::OracleError::UnknownTask(text.into()))?;
        return Ok(TaskAt {
            task,
            dynamics: spec.task.dynamics,
        });
    }
    let task = TrackingTask::parse(text)
        .filter(|t| t.name() == text)
        .ok_or_else(|| drape_oracle::OracleError::UnknownTask(text.into()))?;
    Ok(TaskAt {
        task,
        dynamics: Dynamics::V0,
    })
}

fn generate(args: &GenerateArgs) -> Result<()> {
    let TaskAt { task, dynamics } = args.task;
    if args.n == 0 {
        bail!("--n 0 makes nothing; ask for at least 1 demonstration");
    }
    let config = EnvConfig {
        domain_randomization: args.dr,
        ..EnvConfig::default()
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut env = demo_env(task, dynamics, &config)?;
    let bar = indicatif::ProgressBar::new(args.n);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({eta} left)")
            .expect("a valid template"),
    );
    bar.set_message(format!("{} demonstrations", task.id_at(dynamics)));
    let mut demos = Vec::new();
    let mut distinct = 0;
    for seed in args.seed..args.seed + args.n {
        let demo = generate_in(&mut env, task, seed, &config)?;
        let verdict = judge(&demo);
        let dir = demo_dir_name(task.name(), seed);
        save(&demo, &args.out.join(&dir))?;
        distinct += usize::from(verdict.max_consecutive_iou < DISTINCT_IOU);
        let line = format!(
            "{}: {} ({}; {} actions; consecutive sub-goal IoU ≤ {:.2})",
            dir.display(),
            if verdict.reached { "reached" } else { "MISSED" },
            verdict.detail,
            demo.actions.len(),
            verdict.max_consecutive_iou
        );
        bar.suspend(|| println!("{line}"));
        demos.push(ManifestEntry {
            dir: dir.display().to_string(),
            task: task.name().into(),
            seed,
            reached: verdict.reached,
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    let reached = demos.iter().filter(|d| d.reached).count();
    save_manifest(
        &Manifest {
            format_version: drape_oracle::demo::FORMAT_VERSION,
            demos,
        },
        &args.out,
    )?;
    println!(
        "{}: intended configuration reached in {reached}/{} demonstrations; sub-goals distinct in {distinct}/{}; wrote {}",
        task.name(),
        args.n,
        args.n,
        args.out.join("manifest.json").display()
    );
    Ok(())
}

const KEYPOINT: Rgb<u8> = Rgb([255, 230, 0]);
const ARROW: Rgb<u8> = Rgb([255, 255, 255]);

fn show(args: &ShowArgs) -> Result<()> {
    if !(1..=16).contains(&args.scale) {
        bail!("--scale {} is not allowed; use 1 to 16", args.scale);
    }
    let demo = load(&args.demo)?;
    let task = demo.meta.task;
    let scene = drape_envs::registry::spec(&demo.meta.env_id)?
        .task
        .scene_spec();
    let view = View::new(&scene, demo.recorded[0].width());
    let k = f64::from(args.scale);
    let at = |(u, v): (f64, f64)| (u * k, v * k);
    // top row: the oracle's run, with its keypoints and the arrows of the actions that follow
    let mut run: Vec<_> = Vec::new();
    for (i, obs) in demo.recorded.iter().enumerate() {
        let mut img = pictures::scaled_rgb(obs, args.scale);
        for a in demo.actions.iter().filter(|a| a.stage == i) {
            let from = at(a.pick.uv());
            let to = at(view.pixel_of(a.place));
            pictures::draw_arrow(&mut img, from, to, 3.0 * k, ARROW);
        }
        for kp in &demo.keypoints[i] {
            pictures::draw_dot(&mut img, at(kp.uv()), args.scale as i64 / 2 + 1, KEYPOINT);
        }
        run.push(img);
    }
    // bottom row: what an episode gets: the start, then the sub-goals in order
    let mut episode = vec![pictures::scaled_rgb(&demo.start_obs, args.scale)];
    episode.extend(
        demo.subgoals()
            .iter()
            .map(|o| pictures::scaled_rgb(o, args.scale)),
    );
    let per_row = run.len().max(episode.len());
    let mut all = run;
    while all.len() < per_row {
        all.push(image::RgbImage::from_pixel(
            all[0].width(),
            all[0].height(),
            Rgb([255, 255, 255]),
        ));
    }
    all.extend(episode);
    pictures::save_png(&pictures::strip(&all, per_row), &args.out)?;
    println!(
        "{}: top row = the oracle's run ({:?}: keypoints yellow, actions as arrows), bottom row = episode start then sub-goals 1..{}; wrote {}",
        task.name(),
        demo.meta.direction,
        demo.subgoals().len(),
        args.out.display()
    );
    Ok(())
}
