//! Renders the README's pictures: rope and cloth episodes as PNG strips, and a cloth fold.
//!
//! `cargo run --release --example pictures -- docs/img`

use drape_envs::scenes::{SceneKind, cloth};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv, PickPull, make};
use rand::SeedableRng;

use drape::pictures;

fn main() -> anyhow::Result<()> {
    let out =
        std::path::PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "docs/img".into()));
    std::fs::create_dir_all(&out)?;
    for (id, name) in [
        ("drape/FlattenRope-v0", "rope"),
        ("drape/SmoothCloth-v0", "cloth"),
    ] {
        let mut env = make(id, &EnvConfig::default())?;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut frames = vec![];
        for seed in 0..3 {
            let (mut obs, _) = env.reset(Some(seed))?;
            frames.push(pictures::rgb_image(&env.render(128)?));
            for _ in 0..3 {
                let a = drape_envs::PickPullSpace.sample_on_mask(&obs, &mut rng);
                obs = env.step(&a)?.obs;
                frames.push(pictures::rgb_image(&env.render(128)?));
            }
        }
        pictures::save_png(
            &pictures::strip(&frames, 4),
            &out.join(format!("{name}.png")),
        )?;
        // the 64x64 observation triple: rgb, depth, mask
        let (obs, _) = env.reset(Some(0))?;
        let depth = image::RgbImage::from_fn(64, 64, |x, y| {
            let d = obs.depth[[y as usize, x as usize]];
            let g = (255.0 * (1.0 - (d - 0.4).clamp(0.0, 0.35) / 0.35)) as u8;
            image::Rgb([g, g, g])
        });
        let mask = image::RgbImage::from_fn(64, 64, |x, y| {
            let m = 255 * obs.mask[[y as usize, x as usize]];
            image::Rgb([m, m, m])
        });
        pictures::save_png(
            &pictures::strip(&[pictures::rgb_image(&obs), depth, mask], 3),
            &out.join(format!("{name}_obs64.png")),
        )?;
    }
    // a corner-to-corner fold in one action
    let task = TaskSpec::short(SceneKind::Cloth, Start::Flat, Goal::Flat);
    let mut env = ManipulationEnv::new(task, EnvConfig::default())?;
    let (obs, _) = env.reset(Some(0))?;
    let before = pictures::rgb_image(&env.render(192)?);
    let (u, v, _) = env
        .camera()
        .project(env.vertices()[cloth::vertex(0, 0)])
        .expect("visible");
    let (col, row) = env.camera().pixel_index(u, v);
    let (nu, nv) = PickPull::normalised_pixel(col + 1, row + 1, 64, 64);
    let _ = obs;
    env.step(&PickPull::new(nu, nv, -1.0, 1.0, 1.0, 1.0))?;
    let after = pictures::rgb_image(&env.render(192)?);
    pictures::save_png(
        &pictures::strip(&[before, after], 2),
        &out.join("cloth_fold.png"),
    )?;
    println!("wrote pictures to {}", out.display());
    Ok(())
}
