//! Collection with the real rope env: deterministic for a seed whatever the worker count,
//! resumable after an interruption, and every kind of damage is a typed error naming the file.

mod common;

use common::{TempDir, collect_into, tiny_config};
use drape_agents::NoProgress;
use drape_agents::dataset::manifest::{Manifest, shard_path};
use drape_agents::dataset::{Dataset, DatasetError, Planes, collect};

fn checksums(m: &Manifest) -> Vec<String> {
    m.shards
        .iter()
        .flat_map(|s| s.files.values().map(|f| f.sha256.clone()))
        .collect()
}

#[test]
fn same_seed_gives_identical_files_with_one_or_two_workers() {
    let config = tiny_config(5, 3, 7);
    let (a, b) = (TempDir::new("det-a"), TempDir::new("det-b"));
    collect_into(&config, a.path(), 1);
    collect_into(&config, b.path(), 2);
    let (ma, mb) = (
        Manifest::read(a.path()).unwrap(),
        Manifest::read(b.path()).unwrap(),
    );
    assert_eq!(ma.shards.len(), 3);
    assert_eq!(checksums(&ma), checksums(&mb));
    assert_eq!(ma.split, mb.split);

    let other = TempDir::new("det-c");
    collect_into(&tiny_config(5, 3, 8), other.path(), 2);
    assert_ne!(
        checksums(&ma),
        checksums(&Manifest::read(other.path()).unwrap())
    );

    let ds = Dataset::load(a.path()).unwrap();
    assert_eq!(ds.trajectories(), 5);
    assert_eq!(ds.rgb(4, 3).len(), 16 * 16 * 3);
    assert!(ds.action(2, 1).iter().all(|v| (-1.0..=1.0).contains(v)));
    assert!(ds.mask(0, 0).contains(&1), "the rope is visible");
    assert_ne!(ds.rgb(0, 0), ds.rgb(0, 3), "actions change the picture");
    assert_eq!(
        ds.manifest.split.train.len() + ds.manifest.split.test.len(),
        5
    );
}

#[test]
fn interrupted_collection_resumes_to_the_same_files() {
    let config = tiny_config(5, 2, 11);
    let full = TempDir::new("resume-full");
    collect_into(&config, full.path(), 2);

    // Interrupt: the last shard never finished (its files may be half-written).
    let part = TempDir::new("resume-part");
    collect_into(&config, part.path(), 2);
    let mut m = Manifest::read(part.path()).unwrap();
    let lost = m.shards.pop().unwrap();
    m.write(part.path()).unwrap();
    std::fs::write(shard_path(part.path(), lost.index, "rgb"), b"half").unwrap();

    let report = collect(&config, part.path(), 2, &NoProgress).unwrap();
    assert_eq!((report.resumed_shards, report.collected_shards), (2, 1));
    assert_eq!(
        checksums(&report.manifest),
        checksums(&Manifest::read(full.path()).unwrap())
    );
}

#[test]
fn damaged_or_foreign_data_gives_errors_that_name_the_file() {
    let config = tiny_config(4, 2, 3);
    let dir = TempDir::new("corrupt");
    collect_into(&config, dir.path(), 2);

    // Another configuration in the same folder.
    let err = collect(&tiny_config(4, 2, 4), dir.path(), 1, &NoProgress).unwrap_err();
    assert!(matches!(err, DatasetError::ConfigMismatch { .. }), "{err}");
    assert!(err.to_string().contains("seed"), "{err}");
    assert!(err.to_string().contains("manifest.json"), "{err}");

    // A flipped byte.
    let victim = shard_path(dir.path(), 1, "depth");
    let mut bytes = std::fs::read(&victim).unwrap();
    let last = bytes.len() - 1;
    bytes[last] ^= 0xFF;
    std::fs::write(&victim, &bytes).unwrap();
    let err = Dataset::load(dir.path()).unwrap_err();
    assert!(matches!(err, DatasetError::Checksum { .. }), "{err}");
    let text = err.to_string();
    assert!(
        text.contains("shard-00001.depth.npy") && text.contains("drape collect"),
        "{text}"
    );
    let err = collect(&config, dir.path(), 1, &NoProgress).unwrap_err();
    assert!(matches!(err, DatasetError::Checksum { .. }), "{err}");

    // A well-formed file of the wrong shape whose checksum was updated in the manifest.
    bytes[last] ^= 0xFF;
    std::fs::write(&victim, &bytes).unwrap();
    let actions = shard_path(dir.path(), 0, "actions");
    drape_agents::dataset::npy::write_f32(&actions, &[2, 6], &[0.0; 12]).unwrap();
    let mut m = Manifest::read(dir.path()).unwrap();
    let rec = m.shards[0].files.get_mut("actions").unwrap();
    rec.sha256 = drape_agents::dataset::manifest::sha256_file(&actions).unwrap();
    m.write(dir.path()).unwrap();
    let err = Dataset::load(dir.path()).unwrap_err();
    assert!(matches!(err, DatasetError::Shape { .. }), "{err}");
    assert!(err.to_string().contains("shard-00000.actions.npy"), "{err}");

    // A manifest that is not one.
    std::fs::write(dir.path().join("manifest.json"), "{}").unwrap();
    let err = Dataset::load(dir.path()).unwrap_err();
    assert!(matches!(err, DatasetError::Format { .. }), "{err}");
}

/// The documented Python snippet (numpy alone) reads the arrays and the checksums match.
#[test]
fn numpy_reads_the_shards() {
    let python = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python");
    assert!(
        python.exists(),
        "no project venv at {}: run `bash scripts/setup.sh` (it creates .venv with numpy), then the tests again",
        python.display()
    );
    let config = tiny_config(3, 2, 5);
    let dir = TempDir::new("numpy");
    collect_into(&config, dir.path(), 1);
    let ds = Dataset::load(dir.path()).unwrap();
    let script = r#"
import hashlib, json, pathlib, sys
import numpy as np
root = pathlib.Path(sys.argv[1])
m = json.loads((root / "manifest.json").read_text())
for s in m["shards"]:
    for f in s["files"].values():
        assert hashlib.sha256((root / f["file"]).read_bytes()).hexdigest() == f["sha256"]
rgb = np.concatenate([np.load(root / s["files"]["rgb"]["file"]) for s in m["shards"]])
depth = np.concatenate([np.load(root / s["files"]["depth"]["file"]) for s in m["shards"]])
actions = np.concatenate([np.load(root / s["files"]["actions"]["file"]) for s in m["shards"]])
assert rgb.dtype == np.uint8 and depth.dtype == np.float32 and actions.dtype == np.float32
print(rgb.shape, depth.shape, actions.shape, int(rgb[2, 1].sum()), repr(float(depth[1, 2, 5, 7])), repr(float(actions[2, 1, 3])))
"#;
    let out = std::process::Command::new(&python)
        .args(["-c", script])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rgb_sum: u64 = ds.rgb(2, 1).iter().map(|&v| v as u64).sum();
    let expected = format!(
        "(3, 3, 16, 16, 3) (3, 3, 16, 16) (3, 2, 6) {rgb_sum} {:?} {:?}",
        ds.depth(1, 2)[5 * 16 + 7] as f64,
        ds.action(2, 1)[3] as f64
    );
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), expected);
}

#[test]
fn flat_starts_and_small_pulls_come_in_the_shares_asked_for() {
    // 64 px: at 16 or 32 px the straight rope falls between two rows of pixel centres and
    // shows no mask at all
    let base = drape_agents::dataset::CollectConfig {
        image_size: 64,
        ..tiny_config(12, 3, 21)
    };
    let all = drape_agents::dataset::CollectConfig {
        flat_start_share: 1.0,
        small_pull_share: 1.0,
        ..base.clone()
    };
    let dir = TempDir::new("coverage-all");
    collect_into(&all, dir.path(), 2);
    let ds = Dataset::load(dir.path()).unwrap();
    for t in 0..ds.trajectories() {
        assert_eq!(
            ds.rgb(t, 0),
            ds.rgb(0, 0),
            "trajectory {t} starts from the flat rope"
        );
        for s in 0..ds.traj_len() {
            let a = ds.action(t, s);
            assert!(
                a[3].abs() <= 0.1 && a[4].abs() <= 0.1,
                "{a:?} is not a small pull"
            );
        }
    }
    // half of each: some trajectories start flat, some do not; some pulls are small, some not
    let half = drape_agents::dataset::CollectConfig {
        flat_start_share: 0.5,
        small_pull_share: 0.5,
        ..base
    };
    let dir = TempDir::new("coverage-half");
    collect_into(&half, dir.path(), 2);
    let ds = Dataset::load(dir.path()).unwrap();
    let starts: Vec<&[u8]> = (0..ds.trajectories()).map(|t| ds.rgb(t, 0)).collect();
    let repeated = starts
        .iter()
        .filter(|s| starts.iter().filter(|o| o == s).count() > 1)
        .count();
    assert!(
        (2..ds.trajectories()).contains(&repeated),
        "{repeated} of {} trajectories share their start (the flat ones)",
        ds.trajectories()
    );
    let small = (0..ds.trajectories())
        .flat_map(|t| (0..ds.traj_len()).map(move |s| (t, s)))
        .filter(|&(t, s)| ds.action(t, s)[3].abs() <= 0.1 && ds.action(t, s)[4].abs() <= 0.1)
        .count();
    let n = ds.trajectories() * ds.traj_len();
    assert!(small > n / 4 && small < n, "{small} of {n} pulls are small");
    let err = drape_agents::dataset::CollectConfig {
        small_pull_share: 1.5,
        ..tiny_config(12, 3, 21)
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("--small-pulls 1.5") && err.contains("between 0 and 1"),
        "{err}"
    );
}

#[test]
fn hard_negatives_leave_the_recorded_trajectories_as_they_are() {
    let plain = tiny_config(4, 3, 33);
    let with = drape_agents::dataset::CollectConfig {
        hard_negatives: 2,
        ..plain.clone()
    };
    let (a, b) = (TempDir::new("hard-a"), TempDir::new("hard-b"));
    collect_into(&plain, a.path(), 1);
    collect_into(&with, b.path(), 2);
    let (da, db) = (
        Dataset::load(a.path()).unwrap(),
        Dataset::load(b.path()).unwrap(),
    );
    assert_eq!(db.hard_negatives(), 2);
    for tr in 0..4 {
        for t in 0..=3 {
            assert_eq!(da.rgb(tr, t), db.rgb(tr, t), "trajectory {tr}, frame {t}");
            assert_eq!(da.depth(tr, t), db.depth(tr, t));
        }
        for t in 0..3 {
            assert_eq!(da.action(tr, t), db.action(tr, t));
            for j in 0..2 {
                assert_ne!(db.negative_action(tr, t, j), db.action(tr, t));
                assert_eq!(db.negative_rgb(tr, t, j).len(), 16 * 16 * 3);
            }
        }
    }
    // the other pulls usually leave the rope elsewhere than the recorded one
    let differ = (0..4)
        .flat_map(|tr| (0..3).map(move |t| (tr, t)))
        .filter(|&(tr, t)| db.negative_depth(tr, t, 0) != db.depth(tr, t + 1))
        .count();
    assert!(
        differ >= 6,
        "only {differ} of 12 hard negatives differ from the outcome"
    );
    let m = Manifest::read(b.path()).unwrap();
    assert!(
        m.shards[0].files.contains_key("neg_rgb") && m.shards[0].files.contains_key("neg_actions")
    );
    let err = drape_agents::dataset::CollectConfig {
        hard_negatives: 4,
        ..plain
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("--hard-negatives 4") && err.contains("0 to 3"),
        "{err}"
    );
}

#[test]
fn a_load_without_depth_keeps_everything_else_and_the_depth_range() {
    let config = drape_agents::dataset::CollectConfig {
        hard_negatives: 1,
        ..tiny_config(4, 3, 41)
    };
    let dir = TempDir::new("planes");
    collect_into(&config, dir.path(), 1);
    let all = Dataset::load(dir.path()).unwrap();
    let colour = Dataset::load_planes(
        dir.path(),
        Planes {
            rgb: true,
            depth: false,
        },
    )
    .unwrap();
    let depth = Dataset::load_planes(
        dir.path(),
        Planes {
            rgb: false,
            depth: true,
        },
    )
    .unwrap();
    for tr in 0..4 {
        for t in 0..=3 {
            assert_eq!(colour.rgb(tr, t), all.rgb(tr, t));
            assert_eq!(colour.mask(tr, t), all.mask(tr, t));
            assert!(colour.depth(tr, t).is_empty());
            assert_eq!(depth.depth(tr, t), all.depth(tr, t));
            assert!(depth.rgb(tr, t).is_empty());
        }
        for t in 0..3 {
            assert_eq!(colour.action(tr, t), all.action(tr, t));
            assert_eq!(colour.negative_rgb(tr, t, 0), all.negative_rgb(tr, t, 0));
            assert!(colour.negative_depth(tr, t, 0).is_empty());
        }
    }
    // the range a model's depth input is normalised by, from the frames themselves
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    for t in 0..=3 {
        for &d in all.depth(1, t).iter().chain(all.depth(3, t)) {
            (lo, hi) = (lo.min(d), hi.max(d));
        }
    }
    assert!(lo < hi, "the rope lies above the floor");
    for ds in [&all, &colour, &depth] {
        assert_eq!(ds.depth_range(&[1, 3]), (lo, hi));
    }
}

#[test]
fn parts_collected_apart_merge_into_the_one_machine_dataset() {
    use drape_agents::dataset::{Part, collect_part, merge};
    let config = tiny_config(7, 2, 5); // 4 shards of 2 trajectories
    let whole = TempDir::new("parts-whole");
    collect_into(&config, whole.path(), 2);
    let (p0, p1, merged) = (
        TempDir::new("parts-0"),
        TempDir::new("parts-1"),
        TempDir::new("parts-merged"),
    );
    for (dir, part) in [(&p0, "0/2"), (&p1, "1/2")] {
        collect_part(
            &config,
            dir.path(),
            part.parse::<Part>().unwrap(),
            1,
            &NoProgress,
        )
        .unwrap();
    }
    let part0 = Manifest::read(p0.path()).unwrap();
    assert_eq!(
        part0.shards.iter().map(|s| s.index).collect::<Vec<_>>(),
        [0, 2]
    );
    let err = Dataset::load(p0.path()).unwrap_err().to_string();
    assert!(
        err.contains("part 0/2") && err.contains("drape collect-merge"),
        "{err}"
    );
    // the first part alone: merged, with the rest reported missing
    let first = merge(&[p0.path().to_path_buf()], merged.path()).unwrap();
    assert_eq!((first.copied, first.missing.clone()), (2, vec![1, 3]));
    // then both (the first again is recognised, not copied twice)
    let both = merge(
        &[p0.path().to_path_buf(), p1.path().to_path_buf()],
        merged.path(),
    )
    .unwrap();
    assert_eq!(
        (both.copied, both.already_there, both.missing.len()),
        (2, 2, 0)
    );
    let (m, w) = (
        Manifest::read(merged.path()).unwrap(),
        Manifest::read(whole.path()).unwrap(),
    );
    assert_eq!(
        checksums(&m),
        checksums(&w),
        "the same files as one machine's run"
    );
    assert_eq!(m.split, w.split);
    assert!(Dataset::load(merged.path()).is_ok());
    // on one file system the merged files are the parts' own, linked: no second copy on disk
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let file = &Manifest::read(p1.path()).unwrap().shards[0].files["rgb"].file;
        let inode = |dir: &std::path::Path| std::fs::metadata(dir.join(file)).unwrap().ino();
        assert_eq!(inode(merged.path()), inode(p1.path()), "{file}");
    }
    // a part of another dataset is refused
    let other = TempDir::new("parts-other");
    collect_part(
        &tiny_config(7, 2, 6),
        other.path(),
        "0/2".parse().unwrap(),
        1,
        &NoProgress,
    )
    .unwrap();
    let err = merge(&[other.path().to_path_buf()], merged.path())
        .unwrap_err()
        .to_string();
    assert!(err.contains("seed"), "{err}");
}

#[test]
fn demonstration_starts_begin_where_the_oracle_leaves_the_rope_and_are_reproducible() {
    let base = drape_agents::dataset::CollectConfig {
        image_size: 64,
        ..tiny_config(4, 2, 41)
    };
    let demo = drape_agents::dataset::CollectConfig {
        demo_start_share: 1.0,
        ..base.clone()
    };
    let (a, b, r) = (
        TempDir::new("demo-a"),
        TempDir::new("demo-b"),
        TempDir::new("demo-r"),
    );
    collect_into(&demo, a.path(), 1);
    collect_into(&demo, b.path(), 2);
    collect_into(&base, r.path(), 2);
    assert_eq!(
        checksums(&Manifest::read(a.path()).unwrap()),
        checksums(&Manifest::read(b.path()).unwrap()),
        "the same files with one or two workers"
    );
    let (da, dr) = (
        Dataset::load(a.path()).unwrap(),
        Dataset::load(r.path()).unwrap(),
    );
    for t in 0..4 {
        assert_ne!(
            da.rgb(t, 0),
            dr.rgb(t, 0),
            "trajectory {t} does not start at random"
        );
        for u in 0..t {
            assert_ne!(
                da.rgb(t, 0),
                da.rgb(u, 0),
                "each demonstration start is its own"
            );
        }
    }
    let err = drape_agents::dataset::CollectConfig {
        flat_start_share: 0.6,
        demo_start_share: 0.6,
        ..base
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(err.contains("add up to more than 1"), "{err}");
}
