//! `drape envs`: list the registered environment ids, or print one's MuJoCo scene.

use anyhow::Result;
use clap::Args;
use drape_envs::mujoco_line::MujocoLine;
use drape_envs::registry::{self, tasks};
use drape_envs::scenes::Dynamics;

/// Options of `drape envs`.
#[derive(Debug, Args)]
pub struct EnvsArgs {
    /// Also list the deprecated ids (older cloth dynamics, -v1 to -v3, that still load, so
    /// their records rerun, but that `make` warns about) and the previews (-v5, the dynamics on
    /// MuJoCo 4.2, which only a build linking it runs: `bash scripts/build-mujoco4.sh`).
    #[arg(long)]
    pub all: bool,
    /// Print the MuJoCo XML (MJCF) that this id's env compiles, before any domain
    /// randomisation, instead of the list: to open the scene in MuJoCo's own viewer
    /// (`drape envs --mjcf drape/SmoothCloth-v4 > cloth.xml`, then `python -m mujoco.viewer
    /// --mjcf cloth.xml`) or to time its physics with another MuJoCo build.
    #[arg(long, value_name = "ID", conflicts_with = "all")]
    pub mjcf: Option<String>,
}

/// Prints each task's current id (and the thesis's `-v0` reference where the task has a newer
/// version) with its horizon and a one-line description; with `all`, every id, the deprecated
/// ones marked; with `mjcf`, that id's scene instead.
pub fn run(args: &EnvsArgs) -> Result<()> {
    if let Some(id) = &args.mjcf {
        print!("{}", registry::spec(id)?.task.scene_spec().to_mjcf());
        return Ok(());
    }
    let all = args.all;
    println!(
        "{:<26} {:>7}  {:<17} description",
        "id", "horizon", "version"
    );
    let mut hidden = 0;
    let mut previews_hidden = 0;
    for task in tasks() {
        let shown = if all {
            task.versions.iter().collect()
        } else {
            task.listed()
        };
        hidden += task.deprecated().len();
        previews_hidden += task
            .previews()
            .iter()
            .filter(|s| !shown.contains(s))
            .count();
        for s in shown {
            println!(
                "{:<26} {:>7}  {:<17} {}",
                s.id,
                s.task.horizon,
                s.standing().name(),
                s.description
            );
        }
    }
    if !all && hidden > 0 {
        println!(
            "\n{hidden} deprecated ids (older cloth dynamics, kept so their records rerun) are not shown: `drape envs --all` lists them"
        );
    }
    let linked = MujocoLine::linked();
    if linked != MujocoLine::default() {
        println!(
            "\nthis build links {linked}: it makes the preview ids only (the others are {}'s dynamics)",
            MujocoLine::default()
        );
    }
    if !all && previews_hidden > 0 {
        println!(
            "{previews_hidden} preview ids (-v5: the dynamics on {}, which this build, linking {}, cannot run) are not shown: `drape envs --all` lists them",
            Dynamics::V5.mujoco(),
            MujocoLine::linked()
        );
    }
    Ok(())
}
