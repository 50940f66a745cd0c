//! The kept records of docs/records: they rebuild the published tables word for word, and a rerun
//! reproduces them bit for bit.

use crate::{drape, leaderboard_page};

#[test]
fn the_kept_records_rebuild_the_published_tables() {
    // docs/records/ keeps the raw records behind the tables of docs/leaderboard.md and of the
    // experiments in docs/experiments/; every row `drape leaderboard` makes of them must stand
    // in one of those pages, word for word
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages = vec![root.join("docs/leaderboard.md")];
    let mut experiments: Vec<_> = std::fs::read_dir(root.join("docs/experiments"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    experiments.sort();
    pages.extend(experiments);
    let published: String = pages
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
        .collect::<Vec<_>>()
        .join("\n");
    let records = root.join("docs/records");
    let mut sets: Vec<_> = std::fs::read_dir(&records)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    sets.sort();
    assert!(!sets.is_empty(), "no record sets in {}", records.display());
    for set in sets {
        let out = std::env::temp_dir().join(format!(
            "drape-kept-{}-{}",
            std::process::id(),
            set.file_name().unwrap().to_string_lossy()
        ));
        let board = leaderboard_page(&[set.as_os_str()], &out);
        let rows: Vec<&str> = board
            .lines()
            .filter(|l| {
                l.starts_with("| ref |")
                    || l.starts_with("| ") && l.chars().nth(2).is_some_and(|c| c.is_ascii_digit())
            })
            .collect();
        assert!(!rows.is_empty(), "{board}");
        // the page of the kept records (hybrids' switching plots among them) renders
        crate::browser::assert_page_renders(&out);
        for row in rows {
            // without the rank, which depends on which agents a table holds
            let cells = row.splitn(3, '|').nth(2).unwrap();
            assert!(
                published.contains(cells),
                "{}: the row `{row}` is not in docs/leaderboard.md or docs/experiments/; rebuild it with `drape leaderboard {}`",
                set.display(),
                set.display()
            );
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
}

#[test]
fn a_rerun_reproduces_the_kept_records_bit_for_bit() {
    // the kept SmoothCloth records (docs/records) were made before the Env trait split and the
    // table of agents, on the -v0 cloth with the first k = 8 cloth model (kept beside them);
    // the same seeds must give the same actions, IoUs and traces today
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let kept_models = root.join("docs/records/2026-12-15-smoothcloth/models");
    let kept = drape_bench::runner::read_records(
        &root.join("docs/records/2026-12-15-smoothcloth/zero.jsonl.gz"),
    )
    .unwrap();
    let out = std::env::temp_dir().join(format!("drape-rerun-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let run = drape()
        .args(["bench", "--suite", "short", "--tasks", "SmoothCloth"])
        .args(["--agents", "mpc:8,mpc:8/zero=relative", "--trials", "2"])
        .args(["--dynamics", "v0", "--models"])
        .arg(&kept_models)
        .args(["--workers", "2", "--gifs", "0", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let fresh = drape_bench::runner::read_records(&out.join("results.jsonl")).unwrap();
    assert_eq!(fresh.len(), 4);
    // The encoder's float kernels are chosen by the CPU's SIMD instruction set and their depth
    // blocks sized by its caches (which the machine names), so latents (and the costs made of
    // them) are bit-identical only on the same kind of CPU; elsewhere they agree to float
    // precision and everything the agent did must still be identical.
    let same_cpu = kept[0].provenance.machine == fresh[0].provenance.machine;
    if !same_cpu {
        eprintln!(
            "records kept on {}, rerun on {}: latents compared to 1e-5",
            kept[0].provenance.machine, fresh[0].provenance.machine
        );
    }
    for r in &fresh {
        let old = kept
            .iter()
            .find(|k| k.agent == r.agent && k.trial == r.trial)
            .unwrap_or_else(|| panic!("no kept record of {} trial {}", r.agent, r.trial));
        let what = format!("{} trial {}", r.agent, r.trial);
        assert_eq!(
            (r.env_seed, r.agent_seed),
            (old.env_seed, old.agent_seed),
            "{what}"
        );
        assert_eq!(
            (r.start_iou, r.final_iou),
            (old.start_iou, old.final_iou),
            "{what}"
        );
        assert_eq!(r.agent_config, old.agent_config, "{what}");
        assert_eq!(r.steps.len(), old.steps.len(), "{what}");
        for (t, (now, then)) in r.steps.iter().zip(&old.steps).enumerate() {
            let (now, then) = (
                serde_json::to_value(now).unwrap(),
                serde_json::to_value(then).unwrap(),
            );
            let (now, then) = (now.as_object().unwrap(), then.as_object().unwrap());
            for (key, value) in then {
                let got = now.get(key);
                if same_cpu || !LATENT_FIELDS.contains(&key.as_str()) {
                    assert_eq!(got, Some(value), "{what}, step {t}: {key} differs");
                } else {
                    assert_close(got.unwrap(), value, &format!("{what}, step {t}: {key}"));
                }
            }
            // the trace fields added after these records were made (the zero action's costs)
            for key in now.keys().filter(|k| !then.contains_key(*k)) {
                assert!(
                    ["hold_cost", "best_cost"].contains(&key.as_str()),
                    "{what}, step {t}: a new field {key}"
                );
            }
        }
    }
    std::fs::remove_dir_all(&out).unwrap();
}

/// The trace fields made of latents (floats from the encoder and the forward model).
const LATENT_FIELDS: [&str; 7] = [
    "distance",
    "selector_value",
    "hold_cost",
    "best_cost",
    "prediction_error",
    "predicted",
    "actual",
];

/// Two JSON numbers (or arrays of them, or nulls) agree to 1e-5 (relative beyond 1).
fn assert_close(a: &serde_json::Value, b: &serde_json::Value, what: &str) {
    match (a, b) {
        (serde_json::Value::Array(x), serde_json::Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what}: lengths");
            for (p, q) in x.iter().zip(y) {
                assert_close(p, q, what);
            }
        }
        (serde_json::Value::Number(x), serde_json::Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-5 * x.abs().max(y.abs()).max(1.0),
                "{what}: {x} vs {y}"
            );
        }
        _ => assert_eq!(a, b, "{what}"),
    }
}

/// Every agent spelling the kept records hold parses and prints back to itself, so the
/// planner-option table (`drape_bench::planner_options`) names every kept agent as it was run.
#[test]
fn every_agent_in_the_kept_records_parses_back_to_its_spelling() {
    let records = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/records");
    let mut spellings = std::collections::BTreeSet::new();
    for set in std::fs::read_dir(&records).unwrap() {
        let set = set.unwrap().path();
        if set.is_dir() {
            let (trials, _) = drape_bench::leaderboard::load(&[set]).unwrap();
            // a Python agent names itself (`py:...`); only the Rust runner's agents are specs
            spellings.extend(
                trials
                    .into_iter()
                    .filter(|t| t.provenance.runner != "python")
                    .map(|t| t.agent),
            );
        }
    }
    assert!(spellings.len() > 10, "{spellings:?}");
    for agent in &spellings {
        let spec: drape_bench::AgentSpec = agent
            .parse()
            .unwrap_or_else(|e| panic!("the kept agent {agent} no longer parses: {e}"));
        assert_eq!(&spec.to_string(), agent);
    }
}
